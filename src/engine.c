/*
 * engine.c -- the engine at full throttle (full-load torque curve and
 * governor line), its fuel consumption, and the engine and gearbox data of
 * the tractor presets.
 *
 * The full-load curve is interpolated with Steffen's monotone cubic
 * (M. Steffen, "A simple method for monotonic interpolation in one
 * dimension", Astron. Astrophys. 239 (1990) 443-450): a piecewise cubic
 * Hermite interpolant whose slopes are limited so that on every interval
 * it stays between the two data values (no overshoot, no spurious bump of
 * the torque between test points), with extrema only at data points.
 *
 * The generic fuel model is that of ASABE D497 (D497.5, 2006, and later
 * editions; derived in R. D. Grisso, M. F. Kocher, D. H. Vaughan,
 * "Predicting tractor fuel consumption", Applied Engineering in
 * Agriculture 20(5) (2004) 553-561, from Nebraska Tractor Test data):
 *   Q_full = (0.22 X + 0.096) P_rated                  [L/h, P in kW]
 *   Q      = Q_full [1 - (N_pt / N_ft - 1)(0.45 X - 0.877)]   (reduced speed)
 * X = P / P_rated, N_pt the (part-throttle) engine speed and N_ft the
 * full-throttle speed at the same power.
 *
 * Constant data and pure functions only: no global or static mutable state.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "internal.h"
#include "drawbar.h"
#include "roots.h"

#define PI_ 3.14159265358979323846
#define RPM (2.0 * PI_ / 60.0)
/* 1 g/kWh in kg/J, and 1 L/kWh in m^3/J. */
#define G_PER_KWH 2.7777777777777777e-10
#define L_PER_KWH 2.7777777777777777e-10


void drawbar_engine_init(drawbar_engine *e)
{
    if (!e)
        return;
    memset(e, 0, sizeof *e);
    e->fuel_model = DRAWBAR_FUEL_ASABE;
    e->fuel_density = DRAWBAR_DIESEL_DENSITY;
}

static int strictly_increasing(const double *x, int n, int *bad)
{
    for (int i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !(x[i] > 0.0) || (i > 0 && !(x[i] > x[i - 1]))) {
            *bad = i;
            return 0;
        }
    }
    return 1;
}

/* The fuel map part of drawbar_engine_check. */
static int fuel_map_check(const drawbar_engine *e, drawbar_error *err)
{
    int bad = 0;
    if (e->map_nomega < 2 || e->map_nomega > DRAWBAR_FUEL_MAP_MAX
        || e->map_ntorque < 2 || e->map_ntorque > DRAWBAR_FUEL_MAP_MAX)
        return dbi_error_num(err, DRAWBAR_EINVAL, "fuel map",
                             e->map_nomega < 2 || e->map_nomega > DRAWBAR_FUEL_MAP_MAX
                                 ? e->map_nomega : e->map_ntorque,
                             "%d speeds x %d torques: give 2 to %d of each",
                             e->map_nomega, e->map_ntorque, DRAWBAR_FUEL_MAP_MAX);
    if (!strictly_increasing(e->map_omega, e->map_nomega, &bad))
        return dbi_error_num(err, DRAWBAR_EINVAL, "fuel map speeds", e->map_omega[bad],
                             "node %d (%.6g rad/s) must be positive and above "
                             "the previous one", bad + 1, e->map_omega[bad]);
    if (!strictly_increasing(e->map_torque, e->map_ntorque, &bad))
        return dbi_error_num(err, DRAWBAR_EINVAL, "fuel map torques", e->map_torque[bad],
                             "node %d (%.6g N m) must be positive and above "
                             "the previous one", bad + 1, e->map_torque[bad]);
    for (int i = 0; i < e->map_nomega * e->map_ntorque; i++) {
        double s = e->map_sfc[i];
        /* 50 .. 5000 g/kWh: anything else is a unit mistake */
        if (!isfinite(s) || !(s > 50.0 * G_PER_KWH) || !(s < 5000.0 * G_PER_KWH))
            return dbi_error_num(err, DRAWBAR_EINVAL, "fuel map", s / G_PER_KWH,
                                 "value %d of speed row %d (%.6g g/kWh) is not a "
                                 "specific consumption: allowed 50 to 5000 g/kWh",
                                 i % e->map_ntorque + 1, i / e->map_ntorque + 1,
                                 s / G_PER_KWH);
    }
    return DRAWBAR_OK;
}

int drawbar_engine_check(const drawbar_engine *e, drawbar_error *err)
{
    if (!e)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, "engine", NULL,
                             "no engine given (NULL pointer)");
    if (e->npoints < 2 || e->npoints > DRAWBAR_ENGINE_MAX_POINTS)
        return dbi_error_num(err, DRAWBAR_EINVAL, "speeds", e->npoints,
                             "the full-load curve has %d points: give 2 to %d",
                             e->npoints, DRAWBAR_ENGINE_MAX_POINTS);
    int bad = 0;
    if (!strictly_increasing(e->omega, e->npoints, &bad))
        return dbi_error_num(err, DRAWBAR_EINVAL, "speeds", e->omega[bad],
                             "point %d (%.6g rad/s) is not a positive speed above "
                             "the previous one: speeds must be strictly increasing",
                             bad + 1, e->omega[bad]);
    for (int i = 0; i < e->npoints; i++)
        if (!isfinite(e->torque[i]) || !(e->torque[i] > 0.0))
            return dbi_error_num(err, DRAWBAR_EINVAL, "torques", e->torque[i],
                                 "point %d (%.6g N m) must be a positive torque",
                                 i + 1, e->torque[i]);
    double last = e->omega[e->npoints - 1];
    if (!(fabs(e->omega_rated - last) <= 1e-12 * last))
        return dbi_error_num(err, DRAWBAR_EINVAL, "rated_speed", e->omega_rated,
                             "%.6g rad/s is not the last speed of the full-load "
                             "curve (%.6g rad/s): the curve ends at the rated speed, "
                             "above it the governor line applies", e->omega_rated, last);
    if (!isfinite(e->omega_high_idle) || !(e->omega_high_idle > e->omega_rated)
        || !(e->omega_high_idle < 2.0 * e->omega_rated))
        return dbi_error_num(err, DRAWBAR_EINVAL, "high_idle", e->omega_high_idle,
                             "%.6g rad/s must lie above the rated speed (%.6g "
                             "rad/s) and below twice it (a governor droop above 0 "
                             "and below 100 %%)", e->omega_high_idle, e->omega_rated);
    if (!(e->fuel_density == 0.0
          || (isfinite(e->fuel_density) && e->fuel_density > 500.0
              && e->fuel_density < 1200.0)))
        return dbi_error_num(err, DRAWBAR_EINVAL, "density", e->fuel_density,
                             "%.6g kg/m^3 is not a liquid fuel's: allowed 500 to "
                             "1200 kg/m^3", e->fuel_density);
    if (e->fuel_model == DRAWBAR_FUEL_ASABE)
        return DRAWBAR_OK;
    if (e->fuel_model != DRAWBAR_FUEL_MAP)
        return dbi_error_num(err, DRAWBAR_EINVAL, "fuel model", (int)e->fuel_model,
                             "%d is not one: allowed DRAWBAR_FUEL_ASABE (0) or "
                             "DRAWBAR_FUEL_MAP (1)", (int)e->fuel_model);
    return fuel_map_check(e, err);
}

int drawbar_gearbox_check(const drawbar_gearbox *g, const drawbar_tractor *t,
                          drawbar_error *err)
{
    if (!g)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, "gearbox", NULL,
                             "no gearbox given (NULL pointer)");
    if (g->ngears < 1 || g->ngears > DRAWBAR_GEARS_MAX)
        return dbi_error_num(err, DRAWBAR_EINVAL, "ratios", g->ngears,
                             "%d gears: give 1 to %d", g->ngears, DRAWBAR_GEARS_MAX);
    for (int i = 0; i < g->ngears; i++) {
        if (!isfinite(g->tau[i]) || !(g->tau[i] > 0.0) || !(g->tau[i] < 1e4))
            return dbi_error_num(err, DRAWBAR_EINVAL, "ratios", g->tau[i],
                                 "gear %d (%.6g) must be a ratio engine speed / "
                                 "rear axle speed above 0 and below 10000",
                                 i + 1, g->tau[i]);
        if (!g->name[i][0] || !memchr(g->name[i], '\0', DRAWBAR_GEAR_NAME))
            return dbi_error_num(err, DRAWBAR_EINVAL, "names", i + 1,
                                 "gear %d has no name (1 to %d characters)",
                                 i + 1, DRAWBAR_GEAR_NAME - 1);
    }
    if (!(g->tau_d == 0.0 || (isfinite(g->tau_d) && g->tau_d > 0.0)))
        return dbi_error_num(err, DRAWBAR_EINVAL, "tau_d", g->tau_d,
                             "%.6g must be a positive ratio", g->tau_d);
    if (t && g->tau_d > 0.0) {
        double td = drawbar_tractor_tau_d(t);
        if (!(fabs(g->tau_d - td) <= 1e-9 * td))
            return dbi_error_num(err, DRAWBAR_EINVAL, "tau_d", g->tau_d,
                                 "%.10g does not match the tractor's lead: "
                                 "(1 + L) / K_W = %.10g; give the lead once",
                                 g->tau_d, td);
    }
    return DRAWBAR_OK;
}

/* ---- the full-load curve: Steffen's monotone cubic ------------------- */

static double sgn(double x) { return (x > 0.0) - (x < 0.0); }

/* Slope of Steffen's interpolant at node i (Steffen 1990, eqs. 11, 26, 27). */
static double steffen_slope(const double *x, const double *y, int n, int i)
{
    if (n == 2)
        return (y[1] - y[0]) / (x[1] - x[0]);
    if (i == 0 || i == n - 1) {
        /* One-sided: the parabola through the three end points, limited. */
        int a = i == 0 ? 0 : n - 1, b = i == 0 ? 1 : n - 2,
            c = i == 0 ? 2 : n - 3;
        double h1 = x[b] - x[a], h2 = x[c] - x[b];
        double s1 = (y[b] - y[a]) / h1, s2 = (y[c] - y[b]) / h2;
        if (i == n - 1) {
            h1 = -h1;
            h2 = -h2;
        }
        double p = s1 * (1.0 + h1 / (h1 + h2)) - s2 * h1 / (h1 + h2);
        if (p * s1 <= 0.0)
            return 0.0;
        if (fabs(p) > 2.0 * fabs(s1))
            return 2.0 * s1;
        return p;
    }
    double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    double s0 = (y[i] - y[i - 1]) / h0, s1 = (y[i + 1] - y[i]) / h1;
    double p = (s0 * h1 + s1 * h0) / (h0 + h1);
    return (sgn(s0) + sgn(s1)) * fmin(fmin(fabs(s0), fabs(s1)), 0.5 * fabs(p));
}

/* Cubic Hermite on [x[k], x[k+1]] at xx, with slope into *dy. */
static double hermite(const double *x, const double *y, int n, int k,
                      double xx, double *dy)
{
    double h = x[k + 1] - x[k], t = (xx - x[k]) / h;
    double m0 = steffen_slope(x, y, n, k) * h;
    double m1 = steffen_slope(x, y, n, k + 1) * h;
    double t2 = t * t, t3 = t2 * t;
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
    double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    if (dy) {
        double d00 = 6 * t2 - 6 * t, d10 = 3 * t2 - 4 * t + 1;
        double d01 = -6 * t2 + 6 * t, d11 = 3 * t2 - 2 * t;
        *dy = (d00 * y[k] + d10 * m0 + d01 * y[k + 1] + d11 * m1) / h;
    }
    return h00 * y[k] + h10 * m0 + h01 * y[k + 1] + h11 * m1;
}

double drawbar_engine_full_load(const drawbar_engine *e, double omega,
                                double *dM_domega)
{
    if (dM_domega)
        *dM_domega = NAN;
    if (!e || e->npoints < 2 || !(omega >= e->omega[0])
        || !(omega <= e->omega[e->npoints - 1]))
        return NAN;
    int k = 0;
    while (k < e->npoints - 2 && omega > e->omega[k + 1])
        k++;
    return hermite(e->omega, e->torque, e->npoints, k, omega, dM_domega);
}

double drawbar_engine_max_torque(const drawbar_engine *e, double omega)
{
    if (!e || e->npoints < 2 || !(omega >= e->omega[0]))
        return NAN;
    double wr = e->omega_rated, wh = e->omega_high_idle;
    if (omega <= wr)
        return drawbar_engine_full_load(e, omega, NULL);
    if (omega >= wh)
        return 0.0;
    return e->torque[e->npoints - 1] * (wh - omega) / (wh - wr);
}

double drawbar_engine_droop(const drawbar_engine *e)
{
    return (e->omega_high_idle - e->omega_rated) / e->omega_rated;
}

/* P = M omega on interval k of the full-load curve. */
typedef struct {
    const drawbar_engine *e;
    int k;
} power_ctx;

static double power_at(double w, void *ctx)
{
    const power_ctx *c = ctx;
    return hermite(c->e->omega, c->e->torque, c->e->npoints, c->k, w, NULL) * w;
}

double drawbar_engine_max_power(const drawbar_engine *e, double *omega_at)
{
    /* P = M omega is smooth on each interval of the curve: scan each one
     * finely, then refine the best by golden section.  The governor line's
     * power M_r (wh - w) w / (wh - wr) falls from the rated point when
     * wh < 2 wr (checked), so the maximum lies on the full-load curve. */
    double best = -1.0, wbest = e->omega_rated;
    int kbest = 0;
    for (int k = 0; k + 1 < e->npoints; k++) {
        for (int j = 0; j <= 32; j++) {
            double w = e->omega[k] + (e->omega[k + 1] - e->omega[k]) * j / 32.0;
            double P = hermite(e->omega, e->torque, e->npoints, k, w, NULL) * w;
            if (P > best) {
                best = P;
                wbest = w;
                kbest = k;
            }
        }
    }
    double h = (e->omega[kbest + 1] - e->omega[kbest]) / 32.0;
    double a = fmax(wbest - h, e->omega[kbest]);
    double b = fmin(wbest + h, e->omega[kbest + 1]);
    power_ctx pc = {e, kbest};
    double xb = wbest, fb = best;
    dbi_golden_max(power_at, &pc, &a, &b, 0.0, 1e-12, 80, &xb, &fb, NULL);
    double wm = 0.5 * (a + b), Pm = power_at(wm, &pc);
    if (Pm > best) {
        best = Pm;
        wbest = wm;
    }
    if (omega_at)
        *omega_at = wbest;
    return best;
}

int drawbar_engine_speed_at(const drawbar_engine *e, double M, double *omega,
                            int *on_governor)
{
    if (!e || !omega || !isfinite(M) || M < 0.0 || e->npoints < 2)
        return DRAWBAR_EINVAL;
    int n = e->npoints;
    double Mr = e->torque[n - 1], wr = e->omega_rated, wh = e->omega_high_idle;
    if (M <= Mr) {
        *omega = wh - M * (wh - wr) / Mr; /* the governor line, exactly */
        if (on_governor)
            *on_governor = 1;
        return DRAWBAR_OK;
    }
    /* Lugging: from the rated speed down, the first interval whose torques
     * reach M holds the highest speed where the curve gives M.  Steffen's
     * interpolant is monotone on each interval, so the root there is
     * unique. */
    for (int k = n - 2; k >= 0; k--) {
        double lo = e->omega[k], hi = e->omega[k + 1];
        double Tlo = e->torque[k], Thi = e->torque[k + 1];
        if (!(fmax(Tlo, Thi) >= M))
            continue;
        /* T(hi) < M <= T(lo): Thi = T[k+1] < M always here, since M > M_r =
         * T[n-1] and an interval above with T[k+1] >= M would have been
         * taken first.  Safeguarded Newton on T(w) - M. */
        double a = lo, b = hi, w = lo + (hi - lo) * (Tlo - M) / (Tlo - Thi);
        for (int it = 0; it < 100; it++) {
            double d, f = hermite(e->omega, e->torque, n, k, w, &d) - M;
            if (f == 0.0)
                break;
            if (f > 0.0)
                a = w; /* torque above M: the root is at a higher speed */
            else
                b = w;
            double wn = (d < 0.0) ? w - f / d : 0.5 * (a + b);
            if (!(wn > a && wn < b))
                wn = 0.5 * (a + b);
            if (fabs(wn - w) <= 1e-15 * w || b - a <= 4.0 * DBL_EPSILON * b) {
                w = wn;
                break;
            }
            w = wn;
        }
        *omega = w;
        if (on_governor)
            *on_governor = 0;
        return DRAWBAR_OK;
    }
    return DRAWBAR_ERANGE; /* above every torque of the curve: stall */
}

/* ---- fuel --------------------------------------------------------------- */

static int bracket(const double *x, int n, double v, int *k, double *t)
{
    int clamped = 0;
    if (v <= x[0]) {
        clamped = v < x[0];
        *k = 0;
        *t = 0.0;
        return clamped;
    }
    if (v >= x[n - 1]) {
        clamped = v > x[n - 1];
        *k = n - 2;
        *t = 1.0;
        return clamped;
    }
    int i = 0;
    while (i < n - 2 && v > x[i + 1])
        i++;
    *k = i;
    *t = (v - x[i]) / (x[i + 1] - x[i]);
    return 0;
}

/* Full-throttle speed at which the engine gives the power P on its
 * governor line (N_ft of the ASABE model), rad/s; the rated speed when P
 * is above the rated power. */
static double full_throttle_speed_at_power(const drawbar_engine *e, double P)
{
    double Mr = e->torque[e->npoints - 1], wr = e->omega_rated,
           wh = e->omega_high_idle;
    if (P >= Mr * wr)
        return wr;
    if (P <= 0.0)
        return wh;
    /* Mr (wh - w) w / (wh - wr) = P, the root above wr (the power falls
     * along the governor line since wh < 2 wr):
     * w^2 - wh w + P (wh - wr) / Mr = 0. */
    double q = P * (wh - wr) / Mr, disc = wh * wh - 4.0 * q;
    return 0.5 * (wh + sqrt(fmax(disc, 0.0)));
}

int drawbar_engine_fuel(const drawbar_engine *e, double omega, double M,
                        double *mass_rate, int *clamped)
{
    if (!e || !mass_rate || !isfinite(omega) || !isfinite(M) || omega <= 0.0)
        return DRAWBAR_EINVAL;
    if (clamped)
        *clamped = 0;
    double rho = e->fuel_density > 0.0 ? e->fuel_density : DRAWBAR_DIESEL_DENSITY;
    double P = fmax(M, 0.0) * omega;
    if (e->fuel_model == DRAWBAR_FUEL_MAP) {
        int i, j;
        double ti, tj;
        int c1 = bracket(e->map_omega, e->map_nomega, omega, &i, &ti);
        int c2 = bracket(e->map_torque, e->map_ntorque, M, &j, &tj);
        int nt = e->map_ntorque;
        const double *s = e->map_sfc;
        double sfc = (1 - ti) * (1 - tj) * s[i * nt + j]
                     + ti * (1 - tj) * s[(i + 1) * nt + j]
                     + (1 - ti) * tj * s[i * nt + j + 1]
                     + ti * tj * s[(i + 1) * nt + j + 1];
        if (clamped)
            *clamped = c1 || c2;
        *mass_rate = sfc * P;
        return DRAWBAR_OK;
    }
    if (e->fuel_model != DRAWBAR_FUEL_ASABE)
        return DRAWBAR_EINVAL;
    double Prated = drawbar_engine_max_power(e, NULL);
    double X = P / Prated;
    /* (0.22 X + 0.096) L/kWh times P_rated: m^3/s */
    double Q = (0.22 * X + 0.096) * L_PER_KWH * Prated;
    double wft = full_throttle_speed_at_power(e, P);
    if (omega < wft) /* part throttle at a reduced engine speed */
        Q *= 1.0 - (omega / wft - 1.0) * (0.45 * X - 0.877);
    *mass_rate = Q * rho;
    return DRAWBAR_OK;
}

/* ---- presets ------------------------------------------------------------ */

/*
 * New Holland T7-260 (Regazzi 2019, Table 2.5: 194 kW, 1349 N m).  The
 * curve's shape is assumed: peak torque 1349 N m at 1300 rpm, constant
 * power 194 kW from 1400 to 2000 rpm (the torque 194 kW / omega there),
 * rated speed 2200 rpm at 182 kW, high idle 2350 rpm.  Eighteen powershift
 * gears in a geometric series from 2.0 to 40 km/h at rated speed on the
 * 0.925 m rolling radius.
 */
#define T7_PM(rpm) (194000.0 / ((rpm) * RPM))
static const char *const notes_t7[] = {
    "max power: 194 kW and peak torque 1349 N m, Regazzi 2019 Table 2.5 "
    "(MODEL.md section 9)",
    "rated_speed: assumed 2200 rpm (typical of the FPT NEF 6.7 l engine of "
    "the T7 series; not in the thesis)",
    "high_idle: assumed 2350 rpm (governor droop 6.8 %)",
    "torques: shape assumed: 900 N m at 900 rpm rising to the peak 1349 N m "
    "at 1300 rpm, then constant power 194 kW (M = P / omega, every 100 rpm) "
    "from 1400 to 2000 rpm, 860 N m at 2100 rpm and 790 N m (182 kW) at the "
    "rated 2200 rpm",
    "ratios: assumed, 18 forward powershift gears in a geometric series "
    "giving 2.0 to 40 km/h at 2200 rpm without slip on the 0.925 m rear "
    "rolling radius, 19 % steps (the thesis does not give the gearbox)",
    "fuel: no map published: the ASABE D497 generic diesel model",
    NULL,
};

/*
 * Case IH Maxxum 115 (Table 2.4: 85 kW, 16x16 powershift).  Curve assumed:
 * peak 510 N m at 1400 rpm, rated 2200 rpm at 85 kW (369 N m), high idle
 * 2350 rpm; sixteen gears from 2.0 to 40 km/h on the 0.833 m radius.
 */
static const char *const notes_maxxum[] = {
    "rated power: 85 kW, Regazzi 2019 Table 2.4 (MODEL.md section 9), taken "
    "at the assumed rated speed",
    "rated_speed: assumed 2200 rpm; high_idle: assumed 2350 rpm (droop 6.8 %)",
    "torques: shape assumed: peak 510 N m at 1400 rpm (a 38 % torque rise "
    "over the rated 369 N m), 400 N m at 1000 rpm",
    "ratios: assumed, 16 forward gears (the 16x16 powershift of Table 2.4) "
    "in a geometric series giving 2.0 to 40 km/h at 2200 rpm without slip "
    "on the 0.833 m rear rolling radius",
    "fuel: no map published: the ASABE D497 generic diesel model",
    NULL,
};

#define RPMS(a) ((a) * RPM)
#define GEAR_NAMES_18                                                      \
    {"1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12", "13",   \
     "14", "15", "16", "17", "18"}

/* A T7-260 ballast setting shares the engine and gearbox. */
#define T7_ENGINE_PRESET(tname)                                             \
    {tname, "New Holland T7-260: 194 kW, 1349 N m, 18 gears (assumed)",     \
     "Regazzi 2019, Table 2.5; curve shape and gears assumed", notes_t7,   \
     {.npoints = 14,                                                       \
      .omega = {RPMS(900), RPMS(1000), RPMS(1100), RPMS(1200), RPMS(1300), \
                RPMS(1400), RPMS(1500), RPMS(1600), RPMS(1700), RPMS(1800), \
                RPMS(1900), RPMS(2000), RPMS(2100), RPMS(2200)},           \
      .torque = {900, 1050, 1200, 1310, 1349, T7_PM(1400), T7_PM(1500),    \
                 T7_PM(1600), T7_PM(1700), T7_PM(1800), T7_PM(1900),       \
                 T7_PM(2000), 860, 790},                                   \
      .omega_rated = RPMS(2200), .omega_high_idle = RPMS(2350),            \
      .fuel_density = DRAWBAR_DIESEL_DENSITY,                              \
      .fuel_model = DRAWBAR_FUEL_ASABE},                                   \
     {.ngears = 18,                                                        \
      .tau = {383.5885, 321.6136, 269.6517, 226.0851, 189.5574, 158.9314,  \
              133.2535, 111.7242, 93.6734, 78.5389, 65.8497, 55.2106,      \
              46.2905, 38.8115, 32.5409, 27.2834, 22.8753, 19.1794},       \
      .name = GEAR_NAMES_18}}

static const drawbar_engine_preset engine_presets[] = {
    {"maxxum-115", "Case IH Maxxum 115: 85 kW, 16x16 powershift (assumed)",
     "Regazzi 2019, Table 2.4; curve shape and gears assumed", notes_maxxum,
     {.npoints = 7,
      .omega = {RPMS(1000), RPMS(1200), RPMS(1400), RPMS(1600), RPMS(1800),
                RPMS(2000), RPMS(2200)},
      .torque = {400, 470, 510, 495, 460, 415, 369},
      .omega_rated = RPMS(2200), .omega_high_idle = RPMS(2350),
      .fuel_density = DRAWBAR_DIESEL_DENSITY,
      .fuel_model = DRAWBAR_FUEL_ASABE},
     {.ngears = 16,
      .tau = {345.4370, 282.9003, 231.6851, 189.7417, 155.3916, 127.2601,
              104.2214, 85.3535, 69.9014, 57.2467, 46.8830, 38.3955, 31.4445,
              25.7519, 21.0899, 17.2718},
      .name = {"1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12",
               "13", "14", "15", "16"}}},
    T7_ENGINE_PRESET("t7-260"),
    T7_ENGINE_PRESET("t7-260-front-closed"),
    T7_ENGINE_PRESET("t7-260-front-open"),
    T7_ENGINE_PRESET("t7-260-rear"),
};

const drawbar_engine_preset *drawbar_engine_presets(size_t *count)
{
    if (count)
        *count = sizeof engine_presets / sizeof engine_presets[0];
    return engine_presets;
}

int drawbar_engine_preset_get(const char *tractor_name, drawbar_engine *e,
                              drawbar_gearbox *g)
{
    if (!tractor_name)
        return DRAWBAR_EUNKNOWN;
    for (size_t i = 0; i < sizeof engine_presets / sizeof engine_presets[0];
         i++) {
        if (strcmp(engine_presets[i].tractor, tractor_name) == 0) {
            if (e)
                *e = engine_presets[i].engine;
            if (g)
                *g = engine_presets[i].gearbox;
            return DRAWBAR_OK;
        }
    }
    return DRAWBAR_EUNKNOWN;
}
