/*
 * drive_compare.c -- the same tractor in MFWD and in 2WD (front axle
 * disengaged): both efficiency curves, the MFWD driveline at light pulls
 * through its wind-up band, and the pull below which an axle's power is
 * negative so that power circulates (drawbar_circulation_get).  Nothing
 * here prints.
 */
#include <math.h>
#include <string.h>

#include "internal.h"

/* The light pulls: from 0 (or down into the wind-up band at negative
 * pulls, the tractor pushed, e.g. by a trailer downhill, where power
 * circulates) to past the wind-up band, at least 0.1 W, below 0.9 of
 * either traction limit. */
static void light_range(const drawbar_tractor *t, drawbar_drive_comparison *c)
{
    const drawbar_curve_info *im = &c->mfwd;
    double Fl = fmax(0.10 * t->W, im->has_windup ? 1.25 * im->windup_F_hi : 0.0);
    c->F_light_hi = fmin(Fl, 0.9 * fmin(im->traction_limit,
                                        c->twowd.traction_limit));
    c->F_light_lo = (im->has_windup && im->windup_F_lo < 0.0)
                        ? fmax(im->windup_F_lo, -0.25 * t->W) : 0.0;
}

static int light_pulls(drawbar_solver *ws, const drawbar_tractor *tm,
                       const drawbar_tractor *t2, const drawbar_soil *sf,
                       const drawbar_soil *sr, drawbar_drive_comparison *c)
{
    int rc = DRAWBAR_OK;
    double F0 = c->F_light_lo, Fl = c->F_light_hi;
    for (int i = 0; rc == DRAWBAR_OK && i < DRAWBAR_DRIVE_LIGHT_PULLS; i++) {
        double F = F0 + (Fl - F0) * i / (DRAWBAR_DRIVE_LIGHT_PULLS - 1);
        rc = drawbar_solve(ws, tm, sf, sr, F, i ? &c->light_mfwd[i - 1] : NULL,
                           &c->light_mfwd[i]);
        /* 2WD at a negative pull: the rear axle brakes; may have no
         * equilibrium */
        c->light_2wd_ok[i] = drawbar_solve(ws, t2, sf, sr, F, NULL,
                                           &c->light_2wd[i]) == DRAWBAR_OK;
    }
    return rc;
}

/* The pull below which an axle's power is negative, by bisection on the
 * sign of the circulating power along the MFWD equilibrium. */
static int circulation_pull(drawbar_solver *ws, const drawbar_tractor *tm,
                            const drawbar_soil *sf, const drawbar_soil *sr,
                            drawbar_drive_comparison *c)
{
    const drawbar_point *lm = c->light_mfwd;
    drawbar_circulation c0, c1;
    c->F_circ = NAN;
    drawbar_circulation_get(tm, &lm[0], &c0);
    drawbar_circulation_get(tm, &lm[DRAWBAR_DRIVE_LIGHT_PULLS - 1], &c1);
    if (!(c0.P_circ > 0.0 && c1.P_circ == 0.0))
        return DRAWBAR_OK;
    double a0 = lm[0].F_DP, b0 = lm[DRAWBAR_DRIVE_LIGHT_PULLS - 1].F_DP;
    drawbar_point q = lm[0];
    int rc = DRAWBAR_OK;
    for (int it = 0; it < 60 && rc == DRAWBAR_OK; it++) {
        double m = 0.5 * (a0 + b0);
        rc = drawbar_solve(ws, tm, sf, sr, m, &q, &q);
        drawbar_circulation cm;
        drawbar_circulation_get(tm, &q, &cm);
        if (cm.P_circ > 0.0)
            a0 = m;
        else
            b0 = m;
    }
    c->F_circ = 0.5 * (a0 + b0);
    return rc;
}

int drawbar_drive_compare(drawbar_solver *ws, const drawbar_tractor *t,
                          const drawbar_soil *sf, const drawbar_soil *sr,
                          int npoints, drawbar_point *pm, drawbar_point *p2,
                          drawbar_drive_comparison *c)
{
    if (!ws || !t || !sf || !sr || !pm || !p2 || !c || npoints < 2)
        return DRAWBAR_EINVAL;
    memset(c, 0, sizeof *c);
    c->F_circ = NAN;
    c->tractor_mfwd = *t;
    c->tractor_2wd = *t;
    c->tractor_mfwd.drive = DRAWBAR_DRIVE_MFWD;
    c->tractor_2wd.drive = DRAWBAR_DRIVE_2WD;
    const drawbar_tractor *tm = &c->tractor_mfwd, *t2 = &c->tractor_2wd;
    int rc = drawbar_curve(ws, tm, sf, sr, npoints, 0.0, pm, &c->mfwd);
    if (rc == DRAWBAR_OK)
        rc = drawbar_curve(ws, t2, sf, sr, npoints, 0.0, p2, &c->twowd);
    if (rc != DRAWBAR_OK)
        return rc;
    light_range(tm, c);
    rc = light_pulls(ws, tm, t2, sf, sr, c);
    if (rc == DRAWBAR_OK)
        rc = circulation_pull(ws, tm, sf, sr, c);
    return rc;
}

double drawbar_rear_axle_speed(const drawbar_tractor *t, const drawbar_point *p,
                               double v)
{
    return v / (t->r_r * (1.0 - p->s_r));
}
