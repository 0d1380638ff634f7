/*
 * efficiency.c -- power delivery efficiency of the tractor, doc/model.md
 * section 5: K_P (2.27), K_T, eta_S and eta_M (2.29), eta_T (2.23), and the
 * driveline form of eta_T that checks them.
 *
 * At zero pull K_P = H_r / F_DP is undefined (as F_DP -> 0+ it grows without
 * bound and eta_S -> 0): both are NaN with K_P_defined = 0, and eta_T is 0
 * (no drawbar power).  eta_M stays finite when L != 0.
 */
#include <math.h>

#include "internal.h"

/* eta_S (2.29) from the slips and the pull distribution factor. */
static double eta_slip(double s_f, double s_r, double K_P)
{
    return 1.0 - ((1.0 - s_r) * s_f - (s_f - s_r) * K_P)
                     / ((1.0 - s_r) - (s_f - s_r) * K_P);
}

/* eta_M (2.29): useful horizontal force over the axle torques at the rims. */
static double eta_motion(const drawbar_tractor *t, const drawbar_point *p)
{
    double q = t->L + 1.0;
    return (p->H_f * q + p->H_r) / (p->M_f * q / t->r_f + p->M_r / t->r_r);
}

/*
 * 2WD: the front wheels are towed (M_f = 0) and only the rear axle turns
 * engine power into thrust, so the slip efficiency is that of the rear
 * wheels, eta_S = 1 - s_r, and the motion efficiency is the net pull over
 * the rear axle's gross thrust M_r / r_r.  Their product is again the
 * driveline form F_DP (1 - s_r) / (M_r / r_r).
 */
static void efficiencies_2wd(const drawbar_tractor *t, drawbar_point *p)
{
    p->K_T = 1.0;
    p->windup = 0;
    double thrust = p->M_r / t->r_r;
    p->eta_M = (thrust != 0.0) ? p->F_DP / thrust : NAN;
    p->eta_T_direct = t->eta_tr * p->F_DP * (1.0 - p->s_r) / thrust;
    if (p->F_DP != 0.0) {
        p->K_P = p->H_r / p->F_DP;
        p->K_P_defined = 1;
        p->eta_S = 1.0 - p->s_r;
        p->eta_T = t->eta_tr * p->eta_S * p->eta_M;
    } else {
        p->K_P = NAN;
        p->K_P_defined = 0;
        p->eta_S = NAN;
        p->eta_T = 0.0;
    }
}

void drawbar_efficiencies(const drawbar_tractor *t, drawbar_point *p)
{
    if (t->drive == DRAWBAR_DRIVE_2WD) {
        efficiencies_2wd(t, p);
        return;
    }
    double q = t->L + 1.0;
    double Mt = p->M_r + p->M_f;
    p->K_T = (Mt != 0.0) ? p->M_r / Mt : NAN;
    p->eta_M = eta_motion(t, p);
    /* doc/model.md section 5:
     * eta_T = eta_tr F (1 - s_r) / (M_r/r_r + M_f (L+1)/r_f) */
    p->eta_T_direct = t->eta_tr * p->F_DP * (1.0 - p->s_r)
                      / (p->M_r / t->r_r + p->M_f * q / t->r_f);
    p->windup = (p->s_f > 0.0 && p->s_r < 0.0);
    if (p->F_DP != 0.0) {
        p->K_P = p->H_r / p->F_DP;                          /* (2.27) */
        p->K_P_defined = 1;
        /* at full slip (s_f = s_r = 1, wheels spinning, no travel) (2.29)
         * is 0/0; its limit, from the kinematics (2.8), is 0 */
        p->eta_S = (p->s_f >= 1.0 && p->s_r >= 1.0) ? 0.0
                                                     : eta_slip(p->s_f, p->s_r, p->K_P); /* (2.29) */
        p->eta_T = t->eta_tr * p->eta_S * p->eta_M;         /* (2.23) */
    } else {
        p->K_P = NAN;
        p->K_P_defined = 0;
        p->eta_S = NAN;
        p->eta_T = 0.0;
    }
}
