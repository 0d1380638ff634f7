/*
 * test_src_field.c -- engine and field corner cases: Steffen's end-point
 * slopes (zero when the end parabola turns, limited to twice the secant),
 * the two-point curve (linear, its power peak in closed form), the
 * full-throttle inverse and the governor line, the ASABE fuel at zero
 * power, invalid fuel models; the field point of a pushed tractor, of
 * spinning wheels at an imposed speed, of an imposed engine speed on the
 * full-load curve below rated speed (full throttle), unknown modes, bad
 * engines, gearboxes and implements, and the best-gear objectives.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "drawbar.h"

#include "test_util.h"

/* 1 L/kWh in m^3/J */
#define L_PER_KWH (1e-3 / 3.6e6)

static drawbar_engine curve3(double T0, double T1, double T2)
{
    drawbar_engine e;
    drawbar_engine_init(&e);
    e.npoints = 3;
    e.omega[0] = 100.0;
    e.omega[1] = 200.0;
    e.omega[2] = 300.0;
    e.torque[0] = T0;
    e.torque[1] = T1;
    e.torque[2] = T2;
    e.omega_rated = 300.0;
    e.omega_high_idle = 330.0;
    assert_int_equal(drawbar_engine_check(&e, NULL), DRAWBAR_OK);
    return e;
}

static void test_steffen_end_slopes(void **state)
{
    (void)state;
    double d;
    /* Steffen (1990) eq. 26, 27 at the first node: the parabola through the
     * three end points has slope p = s1 (1 + h1/(h1+h2)) - s2 h1/(h1+h2);
     * 0 when p and the secant s1 differ in sign, 2 s1 when |p| > 2 |s1| */
    drawbar_engine e = curve3(500, 510, 700); /* s1 = 0.1, s2 = 1.9: p < 0 */
    assert_close(drawbar_engine_full_load(&e, 100.0, &d), 500.0, 1e-12);
    assert_close(d, 0.0, 1e-15);
    e = curve3(500, 700, 400); /* s1 = 2, s2 = -3: p = 4.5 > 4 */
    assert_close(drawbar_engine_full_load(&e, 100.0, &d), 500.0, 1e-12);
    assert_close(d, 4.0, 1e-12);
    /* at the last node, by symmetry: p = s_n-1 (1 + ...) - ...; with
     * (700, 400, 390): s = -3, -0.1 backwards the same rules */
    e = curve3(700, 510, 500);
    assert_close(drawbar_engine_full_load(&e, 300.0, &d), 500.0, 1e-12);
    assert_close(d, 0.0, 1e-15);
    e = curve3(400, 700, 500);
    assert_close(drawbar_engine_full_load(&e, 300.0, &d), 500.0, 1e-12);
    assert_close(d, -4.0, 1e-12);
    /* no overshoot anywhere: between the node values on every interval */
    for (double w = 100.0; w <= 300.0; w += 1.0) {
        double M = drawbar_engine_full_load(&e, w, NULL);
        int k = w <= 200.0 ? 0 : 1;
        double lo = fmin(e.torque[k], e.torque[k + 1]), hi = fmax(e.torque[k], e.torque[k + 1]);
        assert_true(M >= lo - 1e-9 && M <= hi + 1e-9);
    }
    /* outside the curve: NaN (and the slope too) */
    assert_true(isnan(drawbar_engine_full_load(&e, 99.0, &d)));
    assert_true(isnan(d));
    assert_true(isnan(drawbar_engine_full_load(&e, 301.0, NULL)));
    assert_true(isnan(drawbar_engine_full_load(NULL, 200.0, NULL)));
    assert_true(isnan(drawbar_engine_max_torque(&e, 50.0)));
    assert_true(isnan(drawbar_engine_max_torque(NULL, 200.0)));
}

static void test_two_point_engine(void **state)
{
    (void)state;
    /* a straight full-load line M = 1400 - 4 w from 100 to 200 rad/s: power
     * 1400 w - 4 w^2 peaks at w = 175 rad/s with 122.5 kW */
    drawbar_engine e;
    drawbar_engine_init(&e);
    e.npoints = 2;
    e.omega[0] = 100.0;
    e.omega[1] = 200.0;
    e.torque[0] = 1000.0;
    e.torque[1] = 600.0;
    e.omega_rated = 200.0;
    e.omega_high_idle = 220.0;
    assert_int_equal(drawbar_engine_check(&e, NULL), DRAWBAR_OK);
    double d;
    for (double w = 100.0; w <= 200.0; w += 12.5) {
        assert_close(drawbar_engine_full_load(&e, w, &d), 1400.0 - 4.0 * w, 1e-9);
        assert_close(d, -4.0, 1e-12);
    }
    double wp;
    double P = drawbar_engine_max_power(&e, &wp);
    assert_close(P, 122500.0, 1e-6);
    assert_close(wp, 175.0, 1e-4);
    assert_close(drawbar_engine_max_power(&e, NULL), P, 0.0);
    /* governor: rated torque to zero at high idle, 10 % droop */
    assert_close(drawbar_engine_droop(&e), 0.1, 1e-15);
    assert_close(drawbar_engine_max_torque(&e, 210.0), 300.0, 1e-9);
    assert_true(drawbar_engine_max_torque(&e, 220.0) == 0.0);
    assert_true(drawbar_engine_max_torque(&e, 400.0) == 0.0);
    /* the inverse: on the governor line exactly, then lugging down the
     * curve, then a stall */
    double w;
    int gov;
    assert_int_equal(drawbar_engine_speed_at(&e, 300.0, &w, &gov), DRAWBAR_OK);
    assert_close(w, 210.0, 1e-12);
    assert_int_equal(gov, 1);
    assert_int_equal(drawbar_engine_speed_at(&e, 0.0, &w, NULL), DRAWBAR_OK);
    assert_close(w, 220.0, 0.0);
    assert_int_equal(drawbar_engine_speed_at(&e, 800.0, &w, &gov), DRAWBAR_OK);
    assert_close(w, 150.0, 1e-9);
    assert_int_equal(gov, 0);
    assert_int_equal(drawbar_engine_speed_at(&e, 1000.0, &w, NULL), DRAWBAR_OK);
    assert_close(w, 100.0, 1e-9);
    assert_int_equal(drawbar_engine_speed_at(&e, 1000.1, &w, NULL), DRAWBAR_ERANGE);
    assert_int_equal(drawbar_engine_speed_at(&e, -1.0, &w, NULL), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_engine_speed_at(&e, NAN, &w, NULL), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_engine_speed_at(&e, 10.0, NULL, NULL), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_engine_speed_at(NULL, 10.0, &w, NULL), DRAWBAR_EINVAL);

    /* ASABE D497 fuel at zero load X = 0: 0.096 L/kWh times P_rated, with
     * the reduced-speed multiplier 1 - (N_pt/N_ft - 1)(0.45 X - 0.877),
     * N_ft = high idle (no power on the governor line) */
    double mdot, rho = DRAWBAR_DIESEL_DENSITY;
    for (double wq = 120.0; wq <= 220.0; wq += 25.0) {
        assert_int_equal(drawbar_engine_fuel(&e, wq, 0.0, &mdot, NULL), DRAWBAR_OK);
        double Q = 0.096 * L_PER_KWH * P * (1.0 - (wq / 220.0 - 1.0) * (-0.877));
        assert_close(mdot, Q * rho, 1e-12 * Q * rho);
    }
    /* a negative torque (engine braking) burns the no-load fuel */
    double m0;
    assert_int_equal(drawbar_engine_fuel(&e, 200.0, 0.0, &m0, NULL), DRAWBAR_OK);
    assert_int_equal(drawbar_engine_fuel(&e, 200.0, -50.0, &mdot, NULL), DRAWBAR_OK);
    assert_close(mdot, m0, 0.0);
    /* a given density scales the mass flow */
    e.fuel_density = 850.0;
    assert_int_equal(drawbar_engine_fuel(&e, 200.0, 0.0, &mdot, NULL), DRAWBAR_OK);
    assert_close(mdot, m0 * 850.0 / rho, 1e-15);
    /* invalid calls and an unknown fuel model */
    int cl = 7;
    assert_int_equal(drawbar_engine_fuel(&e, 0.0, 100.0, &mdot, &cl), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_engine_fuel(&e, 150.0, NAN, &mdot, &cl), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_engine_fuel(&e, 150.0, 100.0, NULL, &cl), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_engine_fuel(NULL, 150.0, 100.0, &mdot, &cl), DRAWBAR_EINVAL);
    e.fuel_model = 9;
    assert_int_equal(drawbar_engine_fuel(&e, 150.0, 100.0, &mdot, &cl), DRAWBAR_EINVAL);
}

/* ---- field ----------------------------------------------------------------- */

typedef struct {
    drawbar_tractor t;
    drawbar_soil s;
    drawbar_engine e;
    drawbar_gearbox g;
    drawbar_solver *ws;
} rig;

static void setup_rig(rig *r)
{
    assert_int_equal(drawbar_tractor_preset_get("t7-260", &r->t), DRAWBAR_OK);
    assert_int_equal(drawbar_soil_preset_get("light-tilled-loam", &r->s), DRAWBAR_OK);
    assert_int_equal(drawbar_engine_preset_get("t7-260", &r->e, &r->g), DRAWBAR_OK);
    r->ws = drawbar_solver_alloc(NULL);
    assert_non_null(r->ws);
}

static void test_field_engine_point_modes(void **state)
{
    (void)state;
    rig r;
    setup_rig(&r);
    drawbar_point p;
    assert_int_equal(drawbar_solve(r.ws, &r.t, &r.s, &r.s, 30000.0, NULL, &p), DRAWBAR_OK);
    drawbar_field_spec spec;
    memset(&spec, 0, sizeof spec);
    drawbar_field_point f;
    memset(&f, 0, sizeof f);
    /* a gear in which the engine can give the point at full throttle */
    double tau = 0.0;
    for (int k = 0; k < r.g.ngears && tau == 0.0; k++)
        if (drawbar_field_engine_point(&r.t, &r.e, r.g.tau[k], &p, &spec, &f) == DRAWBAR_OK)
            tau = r.g.tau[k];
    assert_true(tau > 0.0);
    /* invalid arguments */
    assert_int_equal(drawbar_field_engine_point(NULL, &r.e, tau, &p, &spec, &f), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, 0.0, &p, &spec, &f), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, NAN, &p, &spec, &f), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, NULL, &spec, &f), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &p, NULL, &f), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &p, &spec, NULL), DRAWBAR_EINVAL);
    drawbar_tractor t0 = r.t;
    t0.eta_tr = 0.0;
    assert_int_equal(drawbar_field_engine_point(&t0, &r.e, tau, &p, &spec, &f), DRAWBAR_EINVAL);
    /* an unknown mode */
    spec.mode = 7;
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &p, &spec, &f), DRAWBAR_EINVAL);
    /* imposed speeds must be positive */
    spec.mode = DRAWBAR_FIELD_ENGINE_SPEED;
    spec.omega_e = 0.0;
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &p, &spec, &f), DRAWBAR_EINVAL);
    spec.omega_e = NAN;
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &p, &spec, &f), DRAWBAR_EINVAL);
    spec.mode = DRAWBAR_FIELD_TRAVEL_SPEED;
    spec.v = -1.0;
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &p, &spec, &f), DRAWBAR_EINVAL);
    spec.v = INFINITY;
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &p, &spec, &f), DRAWBAR_EINVAL);

    /* full throttle: the point p copied into out, the engine on its curve */
    spec.mode = DRAWBAR_FIELD_FULL_THROTTLE;
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &p, &spec, &f), DRAWBAR_OK);
    assert_memory_equal(&f.point, &p, sizeof p);
    assert_true(fabs(f.residual_engine) < 1e-9);
    assert_close(f.omega_no_load, r.e.omega_high_idle, 0.0);
    assert_true(isnan(f.fuel_per_area)); /* no width */
    assert_true(f.width == 0.0);
    spec.width = 6.0;
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &p, &spec, &f), DRAWBAR_OK);
    assert_close(f.fuel_per_area, f.fuel_volume_rate / (f.engine.v * 6.0), 1e-18);
    double rho = r.e.fuel_density > 0.0 ? r.e.fuel_density : DRAWBAR_DIESEL_DENSITY;
    assert_close(f.fuel_volume_rate, f.fuel_rate / rho, 1e-18);
    assert_close(f.sfc_drawbar * f.engine.P_drawbar, f.fuel_rate, 1e-15);
    assert_close(f.sfc_engine * f.engine.P_engine, f.fuel_rate, 1e-15);
    spec.width = 0.0;

    /* an imposed engine speed below rated, with the engine torque between
     * the rated torque's governor line and the full-load curve: only full
     * throttle gives it, on the full-load curve (no governor) */
    drawbar_engine_point ep;
    drawbar_tractor tt = r.t;
    tt.tau_tr = 1.0;
    assert_int_equal(drawbar_driveline(&tt, &p, 1.0, -1.0, &ep), DRAWBAR_OK);
    double M_tr = ep.M_tr;
    /* a straight full-load line 1000 -> 600 N m over 100 .. 200 rad/s and a
     * 90 % governor droop: at 150 rad/s the curve (800 N m) lies above the
     * rated torque's governor line (767 N m) */
    drawbar_engine e2;
    drawbar_engine_init(&e2);
    e2.npoints = 2;
    e2.omega[0] = 100.0;
    e2.omega[1] = 200.0;
    e2.torque[0] = 1000.0;
    e2.torque[1] = 600.0;
    e2.omega_rated = 200.0;
    e2.omega_high_idle = 380.0;
    assert_int_equal(drawbar_engine_check(&e2, NULL), DRAWBAR_OK);
    double wr = e2.omega_rated, wh = e2.omega_high_idle, Mr = e2.torque[1];
    double w = 150.0;
    double Mmax = drawbar_engine_max_torque(&e2, w);
    assert_close(Mmax, 800.0, 1e-9);
    double Mgov = Mr * (wh - w) / (wh - wr);
    assert_true(Mmax > Mgov);
    double Me = 0.5 * (Mmax + Mgov);
    double tau2 = M_tr / (r.t.eta_tr * Me); /* (2.9): M_e = M_tr / (tau eta_tr) */
    spec.mode = DRAWBAR_FIELD_ENGINE_SPEED;
    spec.omega_e = w;
    assert_int_equal(drawbar_field_engine_point(&r.t, &e2, tau2, &p, &spec, &f), DRAWBAR_OK);
    assert_close(f.engine.M_e, Me, 1e-9 * Me);
    assert_close(f.engine.omega_e, w, 1e-12 * w);
    assert_int_equal(f.on_governor, 0);
    assert_close(f.omega_no_load, wh, 0.0);
    assert_true(f.torque_load > 0.0 && f.torque_load < 1.0);
    assert_close(f.torque_load, Me / Mmax, 1e-12);
    assert_true(fabs(f.residual_engine) < 1e-12);
    /* the same torque at a speed where it is on a governor line */
    double tau3 = M_tr / (r.t.eta_tr * 0.5 * Mgov);
    assert_int_equal(drawbar_field_engine_point(&r.t, &e2, tau3, &p, &spec, &f), DRAWBAR_OK);
    assert_int_equal(f.on_governor, 1);
    assert_true(f.omega_no_load < wh);
    /* above the full-load curve at that speed: the engine stalls */
    double tau4 = M_tr / (r.t.eta_tr * 1.01 * Mmax);
    assert_int_equal(drawbar_field_engine_point(&r.t, &e2, tau4, &p, &spec, &f),
                     DRAWBAR_ERANGE);
    assert_int_equal(f.limit, DRAWBAR_LIMIT_STALL);
    assert_int_equal(f.status, DRAWBAR_ERANGE);

    /* an engine with an unknown fuel model cannot give the fuel */
    drawbar_engine bad = r.e;
    bad.fuel_model = 9;
    spec.mode = DRAWBAR_FIELD_FULL_THROTTLE;
    assert_int_equal(drawbar_field_engine_point(&r.t, &bad, tau, &p, &spec, &f), DRAWBAR_EINVAL);

    /* a pushed tractor drives its engine: not a full-throttle point */
    drawbar_point push;
    assert_int_equal(drawbar_solve(r.ws, &r.t, &r.s, &r.s, -0.3 * r.t.W, NULL, &push),
                     DRAWBAR_OK);
    assert_true(push.M_r + push.M_f < 0.0);
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &push, &spec, &f),
                     DRAWBAR_EINVAL);
    memset(&spec, 0, sizeof spec);
    spec.F_DP = -0.3 * r.t.W;
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, 0, &spec, &f),
                     DRAWBAR_EINVAL);
    /* beyond what the tractor can brake: the solver's failure passes on */
    spec.F_DP = -2.0 * r.t.W;
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, 0, &spec, &f),
                     DRAWBAR_ENOCONV);

    /* spinning wheels (full slip at the loam's traction limit): no travel
     * speed can be imposed */
    drawbar_point lim;
    assert_int_equal(drawbar_traction_limit(r.ws, &r.t, &r.s, &r.s, &lim), DRAWBAR_OK);
    assert_true(lim.s_r >= 1.0);
    memset(&spec, 0, sizeof spec);
    spec.mode = DRAWBAR_FIELD_TRAVEL_SPEED;
    spec.v = 2.0;
    assert_int_equal(drawbar_field_engine_point(&r.t, &r.e, tau, &lim, &spec, &f),
                     DRAWBAR_ERANGE);
    assert_int_equal(f.limit, DRAWBAR_LIMIT_TRACTION);
    drawbar_solver_free(r.ws);
}

static void test_field_solve_checks(void **state)
{
    (void)state;
    rig r;
    setup_rig(&r);
    drawbar_field_spec spec;
    memset(&spec, 0, sizeof spec);
    spec.F_DP = 30000.0;
    drawbar_field_point f;
    int g0 = -1;
    for (int k = r.g.ngears - 1; k >= 0 && g0 < 0; k--)
        if (drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, k, &spec, &f) == DRAWBAR_OK)
            g0 = k;
    assert_true(g0 >= 0);
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, g0, &spec, &f),
                     DRAWBAR_OK);
    assert_int_equal(f.gear, g0);
    assert_int_equal(f.solves, 1);
    assert_int_equal(drawbar_field_solve(NULL, &r.t, &r.s, &r.s, &r.e, &r.g, 0, &spec, &f),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, -1, &spec, &f),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, r.g.ngears, &spec,
                                         &f),
                     DRAWBAR_EINVAL);
    drawbar_engine be = r.e;
    be.omega_high_idle = be.omega_rated;
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &be, &r.g, 0, &spec, &f),
                     DRAWBAR_EINVAL);
    drawbar_gearbox bg = r.g;
    bg.tau[0] = -1.0;
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &bg, 0, &spec, &f),
                     DRAWBAR_EINVAL);
    drawbar_implement bi;
    memset(&bi, 0, sizeof bi);
    spec.implement = &bi;
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, 0, &spec, &f),
                     DRAWBAR_EINVAL);
    spec.implement = NULL;
    spec.F_DP = NAN;
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, 0, &spec, &f),
                     DRAWBAR_EINVAL);
    /* above the traction limit in every gear: no gear can do it */
    spec.F_DP = 0.99 * r.t.W * 5.0;
    drawbar_field_point all[DRAWBAR_GEARS_MAX];
    int best = 5;
    assert_int_equal(drawbar_field_gears(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, &spec,
                                         DRAWBAR_BEST_POWER, all, &best),
                     DRAWBAR_ERANGE);
    assert_int_equal(best, -1);
    for (int k = 0; k < r.g.ngears; k++)
        assert_int_equal(all[k].limit, DRAWBAR_LIMIT_TRACTION);
    /* bad objective, bad engine: refused before or while solving */
    spec.F_DP = 30000.0;
    assert_int_equal(drawbar_field_gears(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, &spec, 2, all,
                                         &best),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_field_gears(r.ws, &r.t, &r.s, &r.s, &r.e, NULL, &spec,
                                         DRAWBAR_BEST_FUEL, all, &best),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_field_gears(r.ws, &r.t, &r.s, &r.s, &be, &r.g, &spec,
                                         DRAWBAR_BEST_FUEL, all, &best),
                     DRAWBAR_EINVAL);

    /* least fuel without a width: least fuel per unit of drawbar work */
    assert_int_equal(drawbar_field_gears(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, &spec,
                                         DRAWBAR_BEST_FUEL, all, &best),
                     DRAWBAR_OK);
    assert_true(best >= 0);
    for (int k = 0; k < r.g.ngears; k++) {
        if (all[k].status != DRAWBAR_OK)
            continue;
        assert_true(isnan(all[k].fuel_per_area));
        assert_true(all[best].sfc_drawbar <= all[k].sfc_drawbar);
    }
    /* at zero pull there is no drawbar work: no gear has a fuel per unit of
     * it, although every gear runs -- the least fuel per hour decides */
    spec.F_DP = 0.0;
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, g0, &spec, &f),
                     DRAWBAR_OK);
    assert_true(isnan(f.sfc_drawbar));
    assert_true(f.engine.P_drawbar == 0.0 && f.engine.P_engine > 0.0);
    assert_int_equal(drawbar_field_gears(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, &spec,
                                         DRAWBAR_BEST_FUEL, all, &best),
                     DRAWBAR_OK);
    assert_true(best >= 0);
    assert_int_equal(all[best].status, DRAWBAR_OK);
    for (int k = 0; k < r.g.ngears; k++)
        if (all[k].status == DRAWBAR_OK)
            assert_true(all[best].fuel_rate <= all[k].fuel_rate);
    /* the travel-speed mode with an implement: its draft at that speed */
    drawbar_implement imp;
    assert_int_equal(drawbar_implement_from_d497(1.0, 652, 0, 5.1, 1.5, 0.2, &imp),
                     DRAWBAR_OK);
    memset(&spec, 0, sizeof spec);
    spec.mode = DRAWBAR_FIELD_TRAVEL_SPEED;
    spec.implement = &imp;
    spec.v = 2.0;
    int g1 = -1;
    for (int k = 0; k < r.g.ngears && g1 < 0; k++)
        if (drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, k, &spec, &f) == DRAWBAR_OK)
            g1 = k;
    assert_true(g1 >= 0);
    assert_close(f.point.F_DP, drawbar_implement_draft(&imp, 2.0), 1e-9);
    assert_close(f.engine.v, 2.0, 0.0);
    assert_close(f.width, 1.5, 0.0); /* the implement's width */
    spec.v = INFINITY;
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, g1, &spec, &f),
                     DRAWBAR_EINVAL);
    /* an implement too heavy for any speed: reported at zero speed */
    drawbar_implement heavy;
    assert_int_equal(drawbar_implement_from_d497(1.0, 652, 0, 5.1, 20.0, 0.4, &heavy),
                     DRAWBAR_OK);
    memset(&spec, 0, sizeof spec);
    spec.implement = &heavy;
    assert_int_equal(drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, 0, &spec, &f),
                     DRAWBAR_ERANGE);
    assert_int_equal(f.limit, DRAWBAR_LIMIT_TRACTION);
    assert_int_equal(f.status, DRAWBAR_ERANGE);
    /* the point reported is the traction limit, below the draft */
    assert_true(f.point.F_DP < drawbar_implement_draft(&heavy, 0.0));
    drawbar_solver_free(r.ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_steffen_end_slopes),
        cmocka_unit_test(test_two_point_engine),
        cmocka_unit_test(test_field_engine_point_modes),
        cmocka_unit_test(test_field_solve_checks),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
