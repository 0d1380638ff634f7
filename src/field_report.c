/*
 * field_report.c -- what is derived from the field operating points of
 * every gear once they are solved: an independent check of a point's
 * driveline and engine equations, the gear called by a name or number, the
 * runner-up and the lowest feasible gear, the fuel figure the best gear
 * was chosen by, and the pull-speed chart of a tractor test (each gear's
 * full-throttle curve).  Nothing here prints.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

double drawbar_field_point_residual(const drawbar_tractor *t,
                                    const drawbar_engine *e,
                                    const drawbar_field_spec *spec,
                                    const drawbar_field_point *f)
{
    const drawbar_point *p = &f->point;
    double q = (t->L + 1.0) / (t->r_f / t->r_r);
    double M_tr = p->M_r + q * p->M_f;                   /* (2.9) */
    double M_e = M_tr / (f->tau * t->eta_tr);            /* (2.9) */
    double w_r = f->engine.omega_e / f->tau;             /* (2.9) */
    double v = w_r * t->r_r * (1.0 - p->s_r);            /* (2.24) */
    double r = fabs(M_e - f->engine.M_e) / fabs(M_e);
    r = fmax(r, fabs(v - f->engine.v) / fabs(v));
    if (spec->mode == DRAWBAR_FIELD_FULL_THROTTLE) {
        double Mc = drawbar_engine_max_torque(e, f->engine.omega_e);
        r = fmax(r, fabs(Mc - M_e) / M_e);
    } else if (spec->mode == DRAWBAR_FIELD_ENGINE_SPEED) {
        r = fmax(r, fabs(f->engine.omega_e - spec->omega_e) / spec->omega_e);
    }
    if (spec->implement) {
        double D = drawbar_implement_draft(spec->implement, f->engine.v);
        r = fmax(r, fabs(D - p->F_DP) / p->F_DP);
    }
    return r;
}

int drawbar_gearbox_find(const drawbar_gearbox *g, const char *name)
{
    if (!g || !name)
        return -1;
    for (int k = 0; k < g->ngears; k++)
        if (strcmp(g->name[k], name) == 0)
            return k;
    char *end;
    long n = strtol(name, &end, 10);
    if (end != name && *end == '\0' && n >= 1 && n <= g->ngears)
        return (int)n - 1;
    return -1;
}

int drawbar_field_runner_up(const drawbar_field_point *pts, int ngears,
                            int best)
{
    int second = -1;
    for (int k = 0; k < ngears; k++)
        if (k != best && pts[k].status == DRAWBAR_OK
            && (second < 0
                || pts[k].engine.P_drawbar > pts[second].engine.P_drawbar))
            second = k;
    return second;
}

int drawbar_field_lowest_feasible(const drawbar_field_point *pts, int ngears)
{
    for (int k = 0; k < ngears; k++)
        if (pts[k].status == DRAWBAR_OK)
            return k;
    return -1;
}

int drawbar_field_fuel_basis(const drawbar_field_point *best)
{
    if (isfinite(best->fuel_per_area))
        return DRAWBAR_FUEL_PER_AREA;
    if (!isfinite(best->sfc_drawbar))
        return DRAWBAR_FUEL_PER_HOUR;
    return DRAWBAR_FUEL_PER_DRAWBAR_WORK;
}

double drawbar_field_fuel_figure(const drawbar_field_point *p, int basis)
{
    switch (basis) {
    case DRAWBAR_FUEL_PER_AREA: return p->fuel_per_area;
    case DRAWBAR_FUEL_PER_HOUR: return p->fuel_volume_rate;
    default: return p->sfc_drawbar;
    }
}

/* Gear k's full-throttle points along the traction curve: how many. */
static size_t gear_curve(const drawbar_tractor *t, const drawbar_engine *e,
                         double tau, const drawbar_point *curve, int npoints,
                         double *v, double *F)
{
    drawbar_field_spec full;
    memset(&full, 0, sizeof full);
    full.mode = DRAWBAR_FIELD_FULL_THROTTLE;
    size_t m = 0;
    for (int i = 0; i < npoints; i++) {
        drawbar_field_point fp;
        memset(&fp, 0, sizeof fp);
        fp.point = curve[i];
        if (drawbar_field_engine_point(t, e, tau, &fp.point, &full, &fp)
            != DRAWBAR_OK)
            break;
        v[m] = fp.engine.v;
        F[m] = curve[i].F_DP;
        m++;
    }
    return m;
}

int drawbar_field_pull_speed(drawbar_solver *solver, const drawbar_tractor *t,
                             const drawbar_soil *soil_front,
                             const drawbar_soil *soil_rear,
                             const drawbar_engine *e, const drawbar_gearbox *g,
                             int npoints, double *v, double *F, size_t *n)
{
    if (!solver || !t || !soil_front || !soil_rear || !e || !g || !v || !F
        || !n || npoints < 2)
        return DRAWBAR_EINVAL;
    drawbar_point *curve = calloc((size_t)npoints, sizeof *curve);
    if (!curve)
        return DRAWBAR_ENOMEM;
    int rc = drawbar_curve(solver, t, soil_front, soil_rear, npoints, 0.0,
                           curve, NULL);
    for (int k = 0; rc == DRAWBAR_OK && k < g->ngears; k++) {
        size_t off = (size_t)k * (size_t)npoints;
        n[k] = gear_curve(t, e, g->tau[k], curve, npoints, v + off, F + off);
    }
    free(curve);
    return rc;
}
