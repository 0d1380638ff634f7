/*
 * test_calib_setup.c -- the calibration's defaults by kind of data and the
 * derived quantities of src/calib_setup.c: the start soil is a soil
 * preset, the wheel fit is the soil's five parameters, the measured
 * efficiency is drawbar power over engine power (the library's own eta_T
 * at a field point), and the model curves of the figures have the shape
 * the figures rely on; and the single-wheel sweep (src/wheel_sweep.c).
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "drawbar.h"

#include "test_util.h"

static void test_defaults(void **state)
{
    (void)state;
    drawbar_soil s;
    const char *names[4] = {
        drawbar_calib_default_soil(DRAWBAR_CALIB_WHEEL, "tilled-loam"),
        drawbar_calib_default_soil(DRAWBAR_CALIB_TRACTOR, "light-tilled-loam"),
        drawbar_calib_default_soil(DRAWBAR_CALIB_TRACTOR, ""),
        drawbar_calib_default_soil(DRAWBAR_CALIB_TRACTOR, NULL)};
    for (int i = 0; i < 4; i++)
        assert_int_equal(drawbar_soil_preset_get(names[i], &s), DRAWBAR_OK);
    assert_string_equal(names[0], "lete-sand"); /* the rig's soil, not the tractor's */
    assert_string_equal(names[1], "light-tilled-loam");
    assert_string_equal(names[2], names[3]);

    unsigned wheel = drawbar_calib_default_fit(DRAWBAR_CALIB_WHEEL);
    const int soil_params[5] = {DRAWBAR_CALIB_N, DRAWBAR_CALIB_K_PHI, DRAWBAR_CALIB_C,
                                DRAWBAR_CALIB_PHI, DRAWBAR_CALIB_J_0};
    unsigned want = 0u;
    for (int k = 0; k < 5; k++)
        want |= 1u << soil_params[k];
    assert_int_equal(wheel, want);
    assert_false(wheel >> DRAWBAR_CALIB_ETA_TR & 1u); /* a rig has no driveline */
    drawbar_calib_spec sp;
    drawbar_calib_default(&sp);
    assert_int_equal(drawbar_calib_default_fit(DRAWBAR_CALIB_TRACTOR), sp.fit);
}

static void test_eta_measured(void **state)
{
    (void)state;
    drawbar_tractor t;
    drawbar_soil s;
    drawbar_engine e;
    drawbar_gearbox g;
    assert_int_equal(drawbar_tractor_preset_get("t7-260", &t), DRAWBAR_OK);
    assert_int_equal(drawbar_soil_preset_get("light-tilled-loam", &s), DRAWBAR_OK);
    assert_int_equal(drawbar_engine_preset_get("t7-260", &e, &g), DRAWBAR_OK);
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    assert_non_null(ws);
    drawbar_field_spec spec;
    memset(&spec, 0, sizeof spec);
    spec.F_DP = 30000.0;
    int checked = 0;
    for (int k = 0; k < g.ngears; k++) {
        drawbar_field_point f;
        if (drawbar_field_solve(ws, &t, &s, &s, &e, &g, k, &spec, &f) != DRAWBAR_OK)
            continue;
        double eta = drawbar_calib_eta_measured(f.point.F_DP, f.engine.v, f.engine.M_e,
                                                f.engine.omega_e);
        assert_close(eta, f.engine.eta_T, 1e-9);
        assert_close(eta, f.engine.P_drawbar / f.engine.P_engine, 1e-12);
        checked++;
    }
    assert_true(checked > 0);
    drawbar_solver_free(ws);
}

static void test_model_curve_tractor(void **state)
{
    (void)state;
    drawbar_tractor t;
    assert_int_equal(drawbar_tractor_preset_get("standard", &t), DRAWBAR_OK);
    drawbar_calib_spec sp;
    drawbar_calib_default(&sp);
    sp.kind = DRAWBAR_CALIB_TRACTOR;
    sp.ntests = 1;
    sp.tractors = &t;
    sp.fit = 0u;
    drawbar_calib_result res;
    memset(&res, 0, sizeof res);
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &res.soil), DRAWBAR_OK);
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    assert_non_null(ws);
    double cx[200], cy[200];
    size_t n = drawbar_calib_model_curve(ws, &sp, &res, 0, DRAWBAR_CH_ETA_T, cx, cy, 200);
    assert_true(n > 10 && n <= 81);
    for (size_t i = 0; i < n; i++) {
        assert_true(cx[i] > 0.0); /* eta_T only where the tractor pulls */
        assert_true(cy[i] > 0.0 && cy[i] < 1.0);
        if (i)
            assert_true(cx[i] > cx[i - 1]);
    }
    size_t ns = drawbar_calib_model_curve(ws, &sp, &res, 0, DRAWBAR_CH_S_R, cx, cy, 200);
    assert_true(ns >= n); /* the slip also at zero pull */
    assert_true(cy[ns - 1] > cy[0]);
    drawbar_solver_free(ws);
}

static void test_model_curve_wheel(void **state)
{
    (void)state;
    drawbar_calib_obs obs[6];
    memset(obs, 0, sizeof obs);
    for (int i = 0; i < 6; i++) {
        obs[i].V = i < 3 ? 1000.0 : 2000.0;
        obs[i].s = 0.1 + 0.2 * (i % 3);
        obs[i].test = 0;
    }
    drawbar_calib_spec sp;
    drawbar_calib_default(&sp);
    sp.kind = DRAWBAR_CALIB_WHEEL;
    sp.ntests = 1;
    sp.r = 0.157;
    sp.b = 0.165;
    sp.obs = obs;
    sp.nobs = 6;
    drawbar_calib_result res;
    memset(&res, 0, sizeof res);
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &res.soil), DRAWBAR_OK);
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    assert_non_null(ws);
    double cx[200], cy[200];
    size_t n = drawbar_calib_model_curve(ws, &sp, &res, 0, DRAWBAR_CH_Z, cx, cy, 200);
    assert_int_equal(n, 2 * 42); /* one curve per load, each with a break */
    for (int c = 0; c < 2; c++) {
        const double *x = cx + 42 * c, *y = cy + 42 * c;
        assert_true(x[0] == 0.0 && x[40] == 0.5); /* from 0 to the largest slip */
        assert_true(isnan(x[41]) && isnan(y[41]));
    }
    /* the heavier load sinks deeper */
    assert_true(cy[42 + 20] > cy[20]);
    /* too little room for one curve: none */
    assert_int_equal(drawbar_calib_model_curve(ws, &sp, &res, 0, DRAWBAR_CH_Z, cx, cy, 41),
                     0);
    drawbar_solver_free(ws);
}

/* The rig's sweep: every slip carries the load, more slip more pull; a
 * load no entry angle carries stops it at the first slip. */
static void test_wheel_sweep(void **state)
{
    (void)state;
    drawbar_soil s;
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    assert_non_null(ws);
    double slips[5] = {0.05, 0.1, 0.2, 0.3, 0.5};
    drawbar_wheel w[5];
    size_t failed = 99;
    assert_int_equal(drawbar_wheel_sweep(ws, 0.5, 0.3, &s, slips, 5, 5000.0, w, &failed),
                     DRAWBAR_OK);
    assert_int_equal(failed, 99); /* untouched on success */
    for (int i = 0; i < 5; i++) {
        assert_true(w[i].s == slips[i]);
        assert_close(w[i].V, 5000.0, 1e-6 * 5000.0);
        if (i)
            assert_true(w[i].H > w[i - 1].H);
    }
    assert_int_equal(drawbar_wheel_sweep(ws, 0.5, 0.3, &s, slips, 5, 5e7, w, &failed),
                     DRAWBAR_ERANGE);
    assert_int_equal(failed, 0);
    assert_int_equal(drawbar_wheel_sweep(ws, 0.5, 0.3, &s, NULL, 5, 5000.0, w, &failed),
                     DRAWBAR_EINVAL);
    drawbar_solver_free(ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_eta_measured),
        cmocka_unit_test(test_model_curve_tractor),
        cmocka_unit_test(test_model_curve_wheel),
        cmocka_unit_test(test_wheel_sweep),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
