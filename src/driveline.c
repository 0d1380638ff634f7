/*
 * driveline.c -- from the axles to the engine, doc/model.md section 6, (2.9),
 * and the power delivery efficiency as the engine sees it (2.22).
 */
#include <math.h>

#include "internal.h"

int drawbar_driveline(const drawbar_tractor *t, const drawbar_point *p,
                      double omega_e, double v, drawbar_engine_point *out)
{
    if (!t || !p || !out || !(t->tau_tr > 0.0) || !(t->eta_tr > 0.0))
        return DRAWBAR_EINVAL;
    int by_engine = omega_e > 0.0 && !(v > 0.0);
    int by_speed = v > 0.0 && !(omega_e > 0.0);
    if (!(by_engine || by_speed) || !isfinite(omega_e) || !isfinite(v))
        return DRAWBAR_EINVAL;
    double K_W = t->r_f / t->r_r, q = t->L + 1.0;
    double omega_r;
    if (by_engine) {
        omega_r = omega_e / t->tau_tr;
    } else {
        if (!(p->s_r < 1.0))
            return DRAWBAR_ERANGE; /* wheels spinning: no speed to reach */
        omega_r = v / (t->r_r * (1.0 - p->s_r));
    }
    out->omega_r = omega_r;
    out->omega_f = q / K_W * omega_r;                     /* (2.9) */
    out->M_tr = p->M_r + q / K_W * p->M_f;                /* (2.9) */
    out->M_e = out->M_tr / (t->tau_tr * t->eta_tr);       /* (2.9) */
    out->omega_e = t->tau_tr * omega_r;                   /* (2.9) */
    out->v = omega_r * t->r_r * (1.0 - p->s_r);           /* (2.24) */
    out->P_drawbar = p->F_DP * out->v;
    out->P_engine = out->M_e * out->omega_e;
    out->eta_T = (out->P_engine > 0.0) ? out->P_drawbar / out->P_engine : 0.0; /* (2.22) */
    return DRAWBAR_OK;
}
