/*
 * test_engine.c -- the engine at full throttle (Steffen's monotone cubic
 * through the full-load curve, the governor line, the inverse used for the
 * operating point), the fuel models, the presets and the implement draft.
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

#define PI_ 3.14159265358979323846
#define RPM (PI_ / 30.0)
#define G_PER_KWH (1e-3 / 3.6e6)

#include "test_util.h"
#include "test_errmsg.h"

static drawbar_engine preset_engine(const char *name, drawbar_gearbox *g)
{
    drawbar_engine e;
    drawbar_gearbox gg;
    assert_int_equal(drawbar_engine_preset_get(name, &e, g ? g : &gg), DRAWBAR_OK);
    return e;
}

/* A bumpy curve: rises, peaks, dips, rises again, falls to rated. */
static drawbar_engine bumpy(void)
{
    drawbar_engine e;
    drawbar_engine_init(&e);
    const double rpm[] = {800, 1000, 1300, 1500, 1700, 2000, 2100};
    const double Nm[] = {300, 520, 600, 560, 575, 430, 400};
    e.npoints = 7;
    for (int i = 0; i < 7; i++) {
        e.omega[i] = rpm[i] * RPM;
        e.torque[i] = Nm[i];
    }
    e.omega_rated = e.omega[6];
    e.omega_high_idle = 2250 * RPM;
    assert_int_equal(drawbar_engine_check(&e, NULL), DRAWBAR_OK);
    return e;
}

/* Steffen: the data at the nodes, each interval monotone and between its
 * end values (no overshoot), continuous slope at the nodes. */
static void test_steffen_monotone(void **state)
{
    (void)state;
    drawbar_engine cases[3] = {bumpy(), preset_engine("t7-260", NULL),
                               preset_engine("maxxum-115", NULL)};
    for (int c = 0; c < 3; c++) {
        const drawbar_engine *e = &cases[c];
        for (int i = 0; i < e->npoints; i++)
            assert_close(drawbar_engine_full_load(e, e->omega[i], NULL),
                         e->torque[i], 1e-12 * e->torque[i]);
        for (int k = 0; k + 1 < e->npoints; k++) {
            double lo = fmin(e->torque[k], e->torque[k + 1]);
            double hi = fmax(e->torque[k], e->torque[k + 1]);
            double dir = e->torque[k + 1] - e->torque[k], prev = e->torque[k];
            for (int j = 1; j <= 200; j++) {
                double w = e->omega[k] + (e->omega[k + 1] - e->omega[k]) * j / 200.0;
                double M = drawbar_engine_full_load(e, w, NULL);
                assert_true(M >= lo - 1e-9 && M <= hi + 1e-9);
                assert_true((M - prev) * dir >= -1e-9);
                prev = M;
            }
            if (k > 0) { /* C1 at node k */
                double d1, d2, h = 1e-7 * e->omega[k];
                drawbar_engine_full_load(e, e->omega[k] - h, &d1);
                drawbar_engine_full_load(e, e->omega[k] + h, &d2);
                assert_close(d1, d2, 1e-4 * (fabs(d1) + 1.0));
            }
        }
        assert_true(isnan(drawbar_engine_full_load(e, 0.99 * e->omega[0], NULL)));
    }
}

/* The governor line: rated torque at rated speed, zero at high idle,
 * linear in between; the inverse is exact to rounding everywhere. */
static void test_governor_and_inverse(void **state)
{
    (void)state;
    drawbar_engine cases[3] = {bumpy(), preset_engine("t7-260", NULL),
                               preset_engine("maxxum-115", NULL)};
    for (int c = 0; c < 3; c++) {
        const drawbar_engine *e = &cases[c];
        double Mr = e->torque[e->npoints - 1];
        assert_close(drawbar_engine_max_torque(e, e->omega_rated), Mr, 1e-12 * Mr);
        assert_close(drawbar_engine_max_torque(e, e->omega_high_idle), 0.0, 1e-9);
        double mid = 0.5 * (e->omega_rated + e->omega_high_idle);
        assert_close(drawbar_engine_max_torque(e, mid), 0.5 * Mr, 1e-12 * Mr);
        double peak = 0.0;
        for (int i = 0; i < e->npoints; i++)
            peak = fmax(peak, e->torque[i]);
        for (int j = 0; j <= 400; j++) {
            double M = peak * j / 400.0;
            double w;
            int gov;
            assert_int_equal(drawbar_engine_speed_at(e, M, &w, &gov), DRAWBAR_OK);
            assert_int_equal(gov, M <= Mr);
            assert_close(drawbar_engine_max_torque(e, w), M, 1e-12 * fmax(M, 1.0));
            /* stable: the highest speed giving M, torque falling with speed */
            for (double x = w * 1.0001; x < e->omega_high_idle; x *= 1.01)
                assert_true(drawbar_engine_max_torque(e, x) <= M + 1e-9);
        }
        double w;
        assert_int_equal(drawbar_engine_speed_at(e, 1.001 * peak, &w, NULL),
                         DRAWBAR_ERANGE);
        assert_int_equal(drawbar_engine_speed_at(e, -1.0, &w, NULL), DRAWBAR_EINVAL);
    }
}

static void test_engine_check(void **state)
{
    (void)state;
    char msg[256];
    drawbar_engine e = bumpy(), x;
    x = e;
    x.omega[3] = x.omega[2];
    assert_int_equal(test_msg(drawbar_engine_check(&x, TEST_ERR), msg, sizeof msg), DRAWBAR_EINVAL);
    assert_non_null(strstr(msg, "speeds"));
    x = e;
    x.omega_rated = 2000 * RPM;
    assert_int_equal(test_msg(drawbar_engine_check(&x, TEST_ERR), msg, sizeof msg), DRAWBAR_EINVAL);
    assert_non_null(strstr(msg, "rated_speed"));
    x = e;
    x.omega_high_idle = x.omega_rated;
    assert_int_equal(test_msg(drawbar_engine_check(&x, TEST_ERR), msg, sizeof msg), DRAWBAR_EINVAL);
    assert_non_null(strstr(msg, "high_idle"));
    x = e;
    x.torque[2] = NAN;
    assert_int_equal(test_msg(drawbar_engine_check(&x, TEST_ERR), msg, sizeof msg), DRAWBAR_EINVAL);
    x = e;
    x.npoints = 1;
    assert_int_equal(test_msg(drawbar_engine_check(&x, TEST_ERR), msg, sizeof msg), DRAWBAR_EINVAL);
    x = e;
    x.fuel_model = DRAWBAR_FUEL_MAP; /* no map */
    assert_int_equal(test_msg(drawbar_engine_check(&x, TEST_ERR), msg, sizeof msg), DRAWBAR_EINVAL);
}

/* ASABE D497 as published: (0.22 X + 0.096) L/kWh times P_rated at full
 * throttle; the reduced-speed multiplier 1 - (N_pt/N_ft - 1)(0.45X - 0.877)
 * lowers the fuel at the same power and a lower engine speed. */
static void test_fuel_asabe(void **state)
{
    (void)state;
    drawbar_engine e = preset_engine("t7-260", NULL);
    double Pmax = drawbar_engine_max_power(&e, NULL);
    double rho = DRAWBAR_DIESEL_DENSITY;
    /* on the governor line (full throttle): no multiplier */
    for (int j = 1; j <= 9; j++) {
        double w = e.omega_rated + (e.omega_high_idle - e.omega_rated) * j / 10.0;
        double M = drawbar_engine_max_torque(&e, w), mdot;
        assert_int_equal(drawbar_engine_fuel(&e, w, M, &mdot, NULL), DRAWBAR_OK);
        double X = M * w / Pmax;
        double L_per_h = (0.22 * X + 0.096) * Pmax * 1e-3;
        assert_close(mdot / rho * 3.6e6, L_per_h, 1e-12 * L_per_h);
    }
    /* same power, reduced speed: less fuel, by the multiplier */
    double P = 100e3;
    double w_ft = 0, M_ft;
    for (double w = e.omega_rated; w < e.omega_high_idle; w += 1e-4) {
        if (drawbar_engine_max_torque(&e, w) * w < P) {
            w_ft = w;
            break;
        }
    }
    M_ft = P / w_ft;
    double m_ft, m_pt;
    drawbar_engine_fuel(&e, w_ft, M_ft, &m_ft, NULL);
    double w_pt = 1500 * RPM;
    drawbar_engine_fuel(&e, w_pt, P / w_pt, &m_pt, NULL);
    double X = P / Pmax;
    double mult = 1.0 - (w_pt / w_ft - 1.0) * (0.45 * X - 0.877);
    assert_true(mult < 1.0);
    assert_close(m_pt / m_ft, mult, 1e-4);
    assert_true(m_pt < m_ft);
}

static void test_fuel_map(void **state)
{
    (void)state;
    drawbar_engine e = bumpy();
    e.fuel_model = DRAWBAR_FUEL_MAP;
    e.map_nomega = 3;
    e.map_ntorque = 2;
    const double ws[] = {1000 * RPM, 1500 * RPM, 2000 * RPM}, Ms[] = {100, 500};
    const double g[] = {300, 230, 260, 210, 280, 220}; /* g/kWh, row-major */
    for (int i = 0; i < 3; i++)
        e.map_omega[i] = ws[i];
    for (int j = 0; j < 2; j++)
        e.map_torque[j] = Ms[j];
    for (int k = 0; k < 6; k++)
        e.map_sfc[k] = g[k] * G_PER_KWH;
    assert_int_equal(drawbar_engine_check(&e, NULL), DRAWBAR_OK);
    double mdot;
    int cl;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 2; j++) {
            drawbar_engine_fuel(&e, ws[i], Ms[j], &mdot, &cl);
            assert_int_equal(cl, 0);
            assert_close(mdot / (ws[i] * Ms[j]) / G_PER_KWH, g[i * 2 + j], 1e-9);
        }
    /* bilinear at the centre of a cell: mean of its corners, no overshoot */
    drawbar_engine_fuel(&e, 1250 * RPM, 300, &mdot, &cl);
    assert_close(mdot / (1250 * RPM * 300) / G_PER_KWH, (300 + 230 + 260 + 210) / 4.0, 1e-9);
    /* outside: clamped and flagged */
    drawbar_engine_fuel(&e, 2500 * RPM, 600, &mdot, &cl);
    assert_int_equal(cl, 1);
    assert_close(mdot / (2500 * RPM * 600) / G_PER_KWH, 220, 1e-9);
    e.map_sfc[3] = 1.0 * G_PER_KWH; /* a unit mistake */
    assert_int_equal(drawbar_engine_check(&e, NULL), DRAWBAR_EINVAL);
}

/* Presets: the published numbers hold (T7-260 194 kW and 1349 N m, Maxxum
 * 115 85 kW at rated speed), every assumption is noted, gears valid and
 * ordered, the standard tractor has none. */
static void test_presets(void **state)
{
    (void)state;
    drawbar_gearbox g;
    drawbar_engine t7 = preset_engine("t7-260", &g);
    double peak = 0;
    for (int i = 0; i < t7.npoints; i++)
        peak = fmax(peak, t7.torque[i]);
    assert_close(peak, 1349.0, 1e-9);
    double P = drawbar_engine_max_power(&t7, NULL);
    assert_true(fabs(P - 194e3) < 0.01 * 194e3);
    assert_int_equal(g.ngears, 18);
    for (int k = 1; k < g.ngears; k++)
        assert_true(g.tau[k] < g.tau[k - 1]);
    drawbar_tractor t;
    drawbar_tractor_preset_get("t7-260", &t);
    assert_int_equal(drawbar_gearbox_check(&g, &t, NULL), DRAWBAR_OK);

    drawbar_engine mx = preset_engine("maxxum-115", &g);
    assert_close(mx.torque[mx.npoints - 1] * mx.omega_rated, 85e3, 0.01 * 85e3);
    assert_int_equal(g.ngears, 16);

    size_t n;
    const drawbar_engine_preset *ps = drawbar_engine_presets(&n);
    assert_true(n >= 2);
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(drawbar_engine_check(&ps[i].engine, NULL), DRAWBAR_OK);
        assert_int_equal(drawbar_gearbox_check(&ps[i].gearbox, NULL, NULL), DRAWBAR_OK);
        int assumed = 0;
        for (int k = 0; ps[i].notes[k]; k++)
            assumed += strstr(ps[i].notes[k], "assumed") != NULL;
        assert_true(assumed >= 2);
        assert_int_equal(drawbar_tractor_preset_get(ps[i].tractor, &t), DRAWBAR_OK);
    }
    drawbar_engine e;
    assert_int_equal(drawbar_engine_preset_get("standard", &e, &g), DRAWBAR_EUNKNOWN);
    assert_int_equal(drawbar_engine_preset_get(NULL, &e, &g), DRAWBAR_EUNKNOWN);

    /* tau_d must agree with the tractor's lead */
    drawbar_engine_preset_get("t7-260", NULL, &g);
    drawbar_tractor_preset_get("t7-260", &t);
    g.tau_d = drawbar_tractor_tau_d(&t);
    assert_int_equal(drawbar_gearbox_check(&g, &t, NULL), DRAWBAR_OK);
    g.tau_d *= 1.01;
    char msg[256];
    assert_int_equal(test_msg(drawbar_gearbox_check(&g, &t, TEST_ERR), msg, sizeof msg), DRAWBAR_EINVAL);
    assert_non_null(strstr(msg, "tau_d"));
    g.tau_d = 0;
    g.tau[3] = -1;
    assert_int_equal(test_msg(drawbar_gearbox_check(&g, &t, TEST_ERR), msg, sizeof msg), DRAWBAR_EINVAL);
}

/* D497 units to SI: D = F_i (A + B S + C S^2) w d with S in km/h, d in cm. */
static void test_implement(void **state)
{
    (void)state;
    drawbar_implement imp;
    assert_int_equal(drawbar_implement_from_d497(0.7, 652, 3.0, 5.1, 2.0, 0.25, &imp),
                     DRAWBAR_OK);
    for (double S = 0; S <= 15; S += 2.5) {
        double D = 0.7 * (652 + 3.0 * S + 5.1 * S * S) * 2.0 * 25.0;
        assert_close(drawbar_implement_draft(&imp, S / 3.6), D, 1e-9 * D);
    }
    assert_int_equal(drawbar_implement_from_d497(1, -1, 0, 0, 2, 0.2, &imp), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_implement_from_d497(1, 100, -1, 0, 2, 0.2, &imp), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_implement_from_d497(1, 100, 0, 0, 0, 0.2, &imp), DRAWBAR_EINVAL);
    char msg[128];
    drawbar_implement bad = {1, 1, 0, 0, 1, NAN};
    assert_int_equal(test_msg(drawbar_implement_check(&bad, TEST_ERR), msg, sizeof msg), DRAWBAR_EINVAL);
    assert_non_null(strstr(msg, "depth"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_steffen_monotone),
        cmocka_unit_test(test_governor_and_inverse),
        cmocka_unit_test(test_engine_check),
        cmocka_unit_test(test_fuel_asabe),
        cmocka_unit_test(test_fuel_map),
        cmocka_unit_test(test_presets),
        cmocka_unit_test(test_implement),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
