/*
 * invariants.c -- the physical invariants every operating point the library
 * returns satisfies (the list, with the reason for each, is in drawbar.h at
 * drawbar_point_check).  drawbar_solve, drawbar_solve_slip and
 * drawbar_traction_limit check each point they return here, so every caller
 * built on them (curves, sweet spot, field, ballast and tyre-pressure
 * advice, studies, calibration) gets only points that pass, or
 * DRAWBAR_EPHYS with the invariant and its values named.
 */
#include <math.h>

#include "internal.h"

/* Rounding allowance of the identities between reported numbers. */
#define ROUND_REL 1e-9

static int is_2wd(const drawbar_tractor *t)
{
    return t->drive == DRAWBAR_DRIVE_2WD;
}

/* a == b to rounding, plus slack (relative); efficiencies are of order
 * one, so 1e-12 absolute (e.g. eta_T = 0 at full slip, where the driveline
 * form is 1 - s_r = 1e-17 instead of 0) */
static int close_rel(double a, double b, double slack)
{
    return fabs(a - b) <= (ROUND_REL + slack) * (fabs(a) + fabs(b)) + 1e-12;
}

/* 1: every number of p finite, except the documented NaNs. */
static int check_finite(const drawbar_point *p, drawbar_error *err)
{
    const struct { const char *key; double v; } f[] = {
        {"F_DP", p->F_DP}, {"s_f", p->s_f}, {"s_r", p->s_r},
        {"H_f", p->H_f}, {"V_f", p->V_f}, {"M_f", p->M_f},
        {"H_r", p->H_r}, {"V_r", p->V_r}, {"M_r", p->M_r},
        {"eta_M", p->eta_M}, {"eta_T", p->eta_T},
        {"eta_T_direct", p->eta_T_direct}, {"deta_T_dF", p->deta_T_dF}};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (!isfinite(f[i].v))
            return dbi_error_num(err, DRAWBAR_EPHYS, f[i].key, f[i].v,
                                 "%g is not finite at the operating point "
                                 "(F_DP = %g kN)", f[i].v, p->F_DP * 1e-3);
    if (p->K_P_defined && !(isfinite(p->K_P) && isfinite(p->eta_S)))
        return dbi_error_num(err, DRAWBAR_EPHYS, "eta_S", p->eta_S,
                             "K_P = %g, eta_S = %g are not finite at F_DP = "
                             "%g kN != 0", p->K_P, p->eta_S, p->F_DP * 1e-3);
    if (!isfinite(p->K_T) && p->M_f + p->M_r != 0.0)
        return dbi_error_num(err, DRAWBAR_EPHYS, "K_T", p->K_T,
                             "%g is not finite with M_f + M_r = %g N m",
                             p->K_T, p->M_f + p->M_r);
    for (int i = 0; i < 4; i++)
        if (!isfinite(p->residual[i]) || !isfinite(p->dx_dF[i])
            || !isfinite(p->d2x_dF2[i]))
            return dbi_error_num(err, DRAWBAR_EPHYS, "residual", p->residual[i],
                                 "residual, tangent or curvature entry %d is "
                                 "not finite", i);
    return DRAWBAR_OK;
}

/* 2: slips inside (-1, 1] and, in MFWD, tied by the lead (2.8). */
static int check_kinematics(const drawbar_tractor *t, const drawbar_point *p,
                            drawbar_error *err)
{
    if (!(p->s_f > -1.0 && p->s_f <= 1.0) || !(p->s_r > -1.0 && p->s_r <= 1.0))
        return dbi_error_num(err, DRAWBAR_EPHYS, p->s_f > -1.0 && p->s_f <= 1.0
                             ? "s_r" : "s_f", p->s_f > -1.0 && p->s_f <= 1.0
                             ? p->s_r : p->s_f, "slips s_f = %g, s_r = %g: a "
                             "slip lies in -1 < s <= 1 (below, the wheel would "
                             "turn backwards)", p->s_f, p->s_r);
    double s_r = (1.0 + t->L) * p->s_f - t->L;
    if (!is_2wd(t) && !(fabs(p->s_r - s_r) <= 1e-12 + ROUND_REL * fabs(s_r)))
        return dbi_error_num(err, DRAWBAR_EPHYS, "s_r", p->s_r,
                             "%g differs from (1 + L) s_f - L = %g (2.8): the "
                             "axles of a rigid frame travel at one speed",
                             p->s_r, s_r);
    return DRAWBAR_OK;
}

/* 3: loads carried in compression, the balance (2.1) of the chassis at the
 * reported forces (and M_f = 0 for towed wheels) to the tolerance. */
static int check_balance(const drawbar_tractor *t, const drawbar_point *p,
                         double tol, drawbar_error *err)
{
    double W = t->W, lim = 2.0 * tol + 1e-12;
    if (!(p->V_f >= -lim * W) || !(p->V_r >= -lim * W))
        return dbi_error_num(err, DRAWBAR_EPHYS, p->V_f >= -lim * W ? "V_r" : "V_f",
                             p->V_f >= -lim * W ? p->V_r : p->V_f,
                             "wheel loads V_f = %g kN, V_r = %g kN: the soil "
                             "carries a wheel only in compression (V >= 0)",
                             p->V_f * 1e-3, p->V_r * 1e-3);
    double R[4];
    R[0] = (p->H_f + p->H_r - p->F_DP) / W;
    R[1] = (p->V_f + p->V_r - W) / W;
    R[2] = (p->V_f * t->B - W * t->B * (1.0 - t->K_M) + p->H_f * (t->r_r - t->r_f)
            + p->M_f + p->M_r + p->F_DP * (t->h - t->r_r)) / (W * t->r_r);
    R[3] = is_2wd(t) ? p->M_f / (W * t->r_f) : 0.0;
    static const char *const what[4] = {
        "H_f + H_r - F_DP", "V_f + V_r - W", "the moment about the rear hub (2.1)",
        "M_f of the towed front wheels"};
    static const char *const key[4] = {"H_f", "V_f", "M_r", "M_f"};
    for (int i = 0; i < 4; i++)
        if (!(fabs(R[i]) <= lim))
            return dbi_error_num(err, DRAWBAR_EPHYS, key[i], R[i],
                                 "%s is %g of W (allowed %g): the forces "
                                 "reported do not balance the chassis",
                                 what[i], R[i], lim);
    return DRAWBAR_OK;
}

/* 4: the soil is passive: no axle gives out (H v) more power than its
 * torque puts in (M omega); per unit rim speed omega r,
 * D = M / r - H (1 - s) >= 0. */
static int check_energy(const drawbar_tractor *t, const drawbar_point *p,
                        double tol, drawbar_error *err)
{
    double D[2] = {p->M_f / t->r_f - p->H_f * (1.0 - p->s_f),
                   p->M_r / t->r_r - p->H_r * (1.0 - p->s_r)};
    double lim = -(2.0 * tol + 1e-12) * t->W;
    for (int i = 0; i < 2; i++)
        if (!(D[i] >= lim))
            return dbi_error_num(err, DRAWBAR_EPHYS, i ? "M_r" : "M_f",
                                 i ? p->M_r : p->M_f,
                                 "the %s axle gives out more power than it takes "
                                 "in: M/r - H (1 - s) = %g kN < 0 (M = %g N m, "
                                 "H = %g kN, s = %g): the soil would drive it",
                                 i ? "rear" : "front", D[i] * 1e-3,
                                 i ? p->M_r : p->M_f, (i ? p->H_r : p->H_f) * 1e-3,
                                 i ? p->s_r : p->s_f);
    return DRAWBAR_OK;
}

/* 5: a positive pull needs a slipping axle (2WD: the driven rear one). */
static int check_slip_signs(const drawbar_tractor *t, const drawbar_point *p,
                            drawbar_error *err)
{
    if (!(p->F_DP > 0.0))
        return DRAWBAR_OK;
    int slipping = is_2wd(t) ? p->s_r > 0.0 : (p->s_f > 0.0 || p->s_r > 0.0);
    if (slipping)
        return DRAWBAR_OK;
    return dbi_error_num(err, DRAWBAR_EPHYS, "F_DP", p->F_DP,
                         "%.4g kN > 0 with no %saxle slipping (s_f = %.3g %%, "
                         "s_r = %.3g %%; eta_S = %.5g%s): the wheels would be "
                         "pushed by the soil; no physical operating point at "
                         "this pull", p->F_DP * 1e-3,
                         is_2wd(t) ? "driven " : "", 100.0 * p->s_f,
                         100.0 * p->s_r, p->eta_S, p->eta_S > 1.0 ? " > 1" : "");
}

/* 6: eta_T = eta_tr eta_S eta_M (2.23) = eta_T_direct; for a positive pull
 * eta_T in [0, eta_tr], and eta_S, eta_M in [0, 1] unless an axle's force
 * opposes its slip (H s < 0: wind-up band, rolling resistance above thrust). */
static int check_efficiencies(const drawbar_tractor *t, const drawbar_point *p,
                              double tol, drawbar_error *err)
{
    if (p->F_DP == 0.0)
        return p->eta_T == 0.0 ? DRAWBAR_OK
               : dbi_error_num(err, DRAWBAR_EPHYS, "eta_T", p->eta_T,
                               "%g at zero pull (no drawbar power: 0)", p->eta_T);
    /* the product uses H_f = F_DP - H_r (through K_P), the driveline form
     * neither: they differ by the horizontal residual, below tol W / F_DP */
    double prod = t->eta_tr * p->eta_S * p->eta_M;
    double slack = (2.0 * tol + 1e-12) * t->W / fabs(p->F_DP);
    if (!close_rel(p->eta_T, prod, 0.0) || !close_rel(p->eta_T, p->eta_T_direct, slack))
        return dbi_error_num(err, DRAWBAR_EPHYS, "eta_T", p->eta_T,
                             "%.12g differs from eta_tr eta_S eta_M = %.12g "
                             "(2.23) or from the driveline form %.12g",
                             p->eta_T, prod, p->eta_T_direct);
    if (!(p->F_DP > 0.0))
        return DRAWBAR_OK; /* pushed: power flows from the hitch */
    if (!(p->eta_T >= 0.0 && p->eta_T <= t->eta_tr * (1.0 + ROUND_REL)))
        return dbi_error_num(err, DRAWBAR_EPHYS, "eta_T", p->eta_T,
                             "%g is outside 0 <= eta_T <= eta_tr = %g at F_DP = "
                             "%g kN", p->eta_T, t->eta_tr, p->F_DP * 1e-3);
    int opposed = p->H_f * p->s_f < 0.0 || p->H_r * p->s_r < 0.0;
    if (opposed)
        return DRAWBAR_OK;
    double hi = 1.0 + ROUND_REL;
    if (!(p->eta_S >= 0.0 && p->eta_S <= hi) || !(p->eta_M >= 0.0 && p->eta_M <= hi))
        return dbi_error_num(err, DRAWBAR_EPHYS, p->eta_S >= 0.0 && p->eta_S <= hi
                             ? "eta_M" : "eta_S", p->eta_S >= 0.0 && p->eta_S <= hi
                             ? p->eta_M : p->eta_S, "eta_S = %g, eta_M = %g: "
                             "outside [0, 1] although every axle's force goes "
                             "with its slip (F_DP = %g kN)", p->eta_S, p->eta_M,
                             p->F_DP * 1e-3);
    return DRAWBAR_OK;
}

int dbi_point_invariants(const drawbar_tractor *t, const drawbar_point *p,
                         double tol, drawbar_error *err)
{
    int rc = check_finite(p, err);
    if (!rc)
        rc = check_kinematics(t, p, err);
    if (!rc)
        rc = check_balance(t, p, tol, err);
    if (!rc)
        rc = check_energy(t, p, tol, err);
    if (!rc)
        rc = check_slip_signs(t, p, err);
    if (!rc)
        rc = check_efficiencies(t, p, tol, err);
    return rc;
}

int drawbar_point_check(const drawbar_tractor *t, const drawbar_point *p,
                        double tol, drawbar_error *err)
{
    drawbar_error_init(err);
    if (!t || !p)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL, "%s",
                             t ? "no operating point given" : "no tractor given");
    if (!(tol >= 1e-15 && tol <= 1e-3))
        return dbi_error_num(err, DRAWBAR_EINVAL, "tol", tol, "%g is outside "
                             "1e-15 <= tol <= 1e-3 (the residual tolerance the "
                             "point was solved to)", tol);
    if (drawbar_tractor_check(t, err))
        return DRAWBAR_EINVAL;
    return dbi_point_invariants(t, p, tol, err);
}
