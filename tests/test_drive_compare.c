/*
 * test_drive_compare.c -- drawbar_drive_compare (src/drive_compare.c): the
 * two drive modes' curves, the light pulls equally spaced over a range
 * that covers the wind-up band and stays below both traction limits, and
 * the circulation pull: circulating power on one side of it, none on the
 * other.  And the rear axle speed at a travel speed.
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

static double circ_at(drawbar_solver *ws, const drawbar_tractor *t,
                      const drawbar_soil *s, double F)
{
    drawbar_point p;
    assert_int_equal(drawbar_solve(ws, t, s, s, F, NULL, &p), DRAWBAR_OK);
    drawbar_circulation c;
    assert_int_equal(drawbar_circulation_get(t, &p, &c), DRAWBAR_OK);
    return c.P_circ;
}

static void test_drive_compare(void **state)
{
    (void)state;
    drawbar_tractor t;
    drawbar_soil s;
    assert_int_equal(drawbar_tractor_preset_get("standard", &t), DRAWBAR_OK);
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    t.drive = DRAWBAR_DRIVE_2WD; /* the input's mode does not matter */
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    assert_non_null(ws);
    enum { N = 21 };
    drawbar_point pm[N], p2[N];
    drawbar_drive_comparison c;
    assert_int_equal(drawbar_drive_compare(ws, &t, &s, &s, N, pm, p2, &c), DRAWBAR_OK);
    assert_int_equal(c.tractor_mfwd.drive, DRAWBAR_DRIVE_MFWD);
    assert_int_equal(c.tractor_2wd.drive, DRAWBAR_DRIVE_2WD);
    /* 2WD: the front wheels are towed */
    for (int i = 0; i < N; i++)
        assert_true(fabs(p2[i].M_f) < 1e-9 * t.W * t.r_f);
    /* the curves end at their traction limits; MFWD pulls more */
    assert_close(pm[N - 1].F_DP, c.mfwd.traction_limit, 1e-6 * t.W);
    assert_true(c.mfwd.traction_limit > c.twowd.traction_limit);
    /* the light pulls: equally spaced from F_light_lo to F_light_hi */
    double lim = fmin(c.mfwd.traction_limit, c.twowd.traction_limit);
    assert_true(c.F_light_lo <= 0.0 && c.F_light_lo >= -0.25 * t.W);
    assert_true(c.F_light_hi >= fmin(0.1 * t.W, 0.9 * lim) - 1e-9);
    assert_true(c.F_light_hi <= 0.9 * lim);
    if (c.mfwd.has_windup && 1.25 * c.mfwd.windup_F_hi < 0.9 * lim)
        assert_true(c.F_light_hi > c.mfwd.windup_F_hi);
    for (int i = 0; i < DRAWBAR_DRIVE_LIGHT_PULLS; i++) {
        double F = c.F_light_lo + (c.F_light_hi - c.F_light_lo) * i
                                      / (DRAWBAR_DRIVE_LIGHT_PULLS - 1);
        assert_close(c.light_mfwd[i].F_DP, F, 1e-6 * t.W);
        if (c.light_2wd_ok[i])
            assert_close(c.light_2wd[i].F_DP, F, 1e-6 * t.W);
    }
    /* the circulation pull separates circulating power from none */
    if (isfinite(c.F_circ)) {
        assert_true(c.F_circ > c.F_light_lo && c.F_circ < c.F_light_hi);
        double d = 1e-3 * t.W;
        assert_true(circ_at(ws, &c.tractor_mfwd, &s, c.F_circ - d) > 0.0);
        assert_true(circ_at(ws, &c.tractor_mfwd, &s, c.F_circ + d) == 0.0);
    }
    /* the rear axle speed gives back the travel speed */
    double v = 2.0, w = drawbar_rear_axle_speed(&t, &pm[5], v);
    assert_close(w * t.r_r * (1.0 - pm[5].s_r), v, 1e-12);
    assert_int_equal(drawbar_drive_compare(ws, &t, &s, &s, 1, pm, p2, &c), DRAWBAR_EINVAL);
    drawbar_solver_free(ws);
}

/* The static wheel loads carry the weight, in the split K_M. */
static void test_static_wheel_load(void **state)
{
    (void)state;
    drawbar_tractor t;
    assert_int_equal(drawbar_tractor_preset_get("standard", &t), DRAWBAR_OK);
    for (double K_M = 0.3; K_M < 0.81; K_M += 0.1) {
        t.K_M = K_M;
        double f = drawbar_static_wheel_load(&t, 0), r = drawbar_static_wheel_load(&t, 1);
        assert_true(f > 0.0 && r > 0.0);
        assert_close(2.0 * (f + r), t.W, 1e-9 * t.W);
        assert_close(r / (f + r), K_M, 1e-12);
    }
}

/* The cone-index models need CI under both axles; Wong-Reece never does. */
static void test_wheel_model_usable(void **state)
{
    (void)state;
    drawbar_soil with, without;
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &without), DRAWBAR_OK);
    without.CI = 0.0;
    with = without;
    with.CI = 800e3;
    for (int m = 0; m < DRAWBAR_WHEEL_NMODELS; m++) {
        int needs_ci = m != DRAWBAR_WHEEL_WONG_REECE;
        assert_int_equal(drawbar_wheel_model_usable(m, &with, &with), 1);
        assert_int_equal(drawbar_wheel_model_usable(m, &without, &with), !needs_ci);
        assert_int_equal(drawbar_wheel_model_usable(m, &with, &without), !needs_ci);
    }
}

/* One curve per wheel model, each to its own traction limit; a pull above
 * one model's limit names that model. */
static void test_curves_by_model(void **state)
{
    (void)state;
    drawbar_tractor t;
    drawbar_soil s;
    assert_int_equal(drawbar_tractor_preset_get("standard", &t), DRAWBAR_OK);
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    s.CI = 800e3;
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    assert_non_null(ws);
    enum { N = 9 };
    drawbar_point a[N], b[N];
    drawbar_point *pts[2] = {a, b};
    drawbar_curve_info info[2];
    const int models[2] = {DRAWBAR_WHEEL_WONG_REECE, DRAWBAR_WHEEL_BRIXIUS};
    int failed = 7;
    assert_int_equal(drawbar_curves_by_model(ws, &t, &s, &s, models, 2, N, 0.0, pts,
                                             info, &failed), DRAWBAR_OK);
    assert_int_equal(failed, -1);
    assert_int_equal(t.wheel_model, DRAWBAR_WHEEL_WONG_REECE); /* t is not changed */
    for (int m = 0; m < 2; m++) {
        assert_close(pts[m][N - 1].F_DP, info[m].traction_limit, 1e-6 * t.W);
        assert_close(pts[m][0].F_DP, 0.0, 1e-6 * t.W);
        assert_true(info[m].sweet.eta_T > 0.0 && info[m].sweet.eta_T < 1.0);
    }
    /* the models are really different */
    assert_true(fabs(info[0].traction_limit - info[1].traction_limit) > 1e-3 * t.W);
    double F = 0.5 * (info[0].traction_limit + info[1].traction_limit);
    int lower = info[0].traction_limit < info[1].traction_limit ? 0 : 1;
    assert_int_equal(drawbar_curves_by_model(ws, &t, &s, &s, models, 2, N, F, pts,
                                             info, &failed), DRAWBAR_ENOEQUIL);
    assert_int_equal(failed, lower);
    drawbar_solver_free(ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_drive_compare),
        cmocka_unit_test(test_static_wheel_load),
        cmocka_unit_test(test_wheel_model_usable),
        cmocka_unit_test(test_curves_by_model),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
