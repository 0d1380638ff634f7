/*
 * test_src_calib.c -- calibration options on single-wheel data (cheap to
 * evaluate): given measurement scales, an observation whose load no entry
 * angle carries, duplicate observations, a one-parameter fit with its
 * profile-likelihood interval (no other parameter to re-optimise), and a
 * parameter whose optimum lies on a bound (flagged, one-sided
 * differences, an open profile interval).
 *
 * The data are made here by drawbar_wheel_solve_load from known soils with
 * a fixed-seed noise; nothing is copied from program output.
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
#include "test_errmsg.h"

#define R_WHEEL 0.157
#define B_WHEEL 0.165
#define NW 12

static double urand(unsigned long long *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return ((double)(*s >> 11) + 0.5) / 9007199254740992.0;
}

/* NW observations H, M (and z) of the wheel on soil s, relative noise
 * `noise` (uniform, +-) */
static void wheel_data(const drawbar_soil *s, double noise, drawbar_calib_obs *obs)
{
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    assert_non_null(ws);
    unsigned long long seed = 12345;
    for (int i = 0; i < NW; i++) {
        double V = i < NW / 2 ? 100.0 : 250.0, sl = 0.05 + 0.1 * (i % (NW / 2));
        drawbar_wheel w;
        assert_int_equal(drawbar_wheel_solve_load(ws, R_WHEEL, B_WHEEL, s, sl, V, &w),
                         DRAWBAR_OK);
        memset(&obs[i], 0, sizeof obs[i]);
        for (int c = 0; c < DRAWBAR_NCHANNELS; c++)
            obs[i].y[c] = NAN;
        obs[i].test = i < NW / 2 ? 0 : 1;
        obs[i].V = V;
        obs[i].s = sl;
        obs[i].y[DRAWBAR_CH_H] = w.H * (1.0 + noise * (2.0 * urand(&seed) - 1.0));
        obs[i].y[DRAWBAR_CH_M] = w.M * (1.0 + noise * (2.0 * urand(&seed) - 1.0));
        obs[i].y[DRAWBAR_CH_Z] = w.z * (1.0 + noise * (2.0 * urand(&seed) - 1.0));
    }
    drawbar_solver_free(ws);
}

static void wheel_spec(drawbar_calib_spec *sp, const drawbar_soil *start,
                       const drawbar_calib_obs *obs, size_t n)
{
    drawbar_calib_default(sp);
    sp->kind = DRAWBAR_CALIB_WHEEL;
    sp->ntests = 2;
    sp->r = R_WHEEL;
    sp->b = B_WHEEL;
    sp->nobs = n;
    sp->obs = obs;
    sp->soil = *start;
    sp->channels = 1u << DRAWBAR_CH_H | 1u << DRAWBAR_CH_M;
    sp->starts = 1;
    sp->threads = 1;
}

/* Validation: the model at the given soil, statistics per channel and per
 * test, given and automatic scales, an observation the wheel cannot carry,
 * duplicates. */
static void test_validate_wheel(void **state)
{
    (void)state;
    drawbar_soil s;
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    drawbar_calib_obs obs[NW + 2];
    wheel_data(&s, 0.0, obs);
    /* a duplicate of observation 3, and a load far above what the wheel
     * carries at theta_1 = 1.4 rad */
    obs[NW] = obs[3];
    obs[NW + 1] = obs[0];
    obs[NW + 1].V = 1e6;
    drawbar_calib_spec sp;
    wheel_spec(&sp, &s, obs, NW + 2);
    sp.channels |= 1u << DRAWBAR_CH_Z;
    sp.scale[DRAWBAR_CH_H] = 5.0; /* N: given */
    drawbar_calib_result r = {0};
    memset(&r, 0, sizeof r);
    char msg[256];
    assert_int_equal(test_msg(drawbar_calib_validate(&sp, &r, TEST_ERR), msg, sizeof msg), DRAWBAR_OK);
    assert_int_equal(r.fit, 0);
    assert_true(isnan(r.eta_tr)); /* wheel data */
    assert_true(isnan(r.std_error[DRAWBAR_CALIB_PHI]));
    assert_int_equal(r.best_start, -1);
    /* the scales: given for H, RMS of the measured values for M */
    assert_true(r.scale[DRAWBAR_CH_H] == 5.0);
    double s2 = 0.0;
    for (int i = 0; i < NW + 2; i++)
        s2 += obs[i].y[DRAWBAR_CH_M] * obs[i].y[DRAWBAR_CH_M];
    assert_true(fabs(r.scale[DRAWBAR_CH_M] - sqrt(s2 / (NW + 2))) < 1e-12 * r.scale[DRAWBAR_CH_M]);
    /* exact data at the true soil: the model reproduces them */
    for (int i = 0; i <= NW; i++) {
        assert_int_equal(r.status[i], DRAWBAR_OK);
        for (int ch = DRAWBAR_CH_H; ch <= DRAWBAR_CH_Z; ch++)
            assert_true(fabs(r.model[i * DRAWBAR_NCHANNELS + ch] - obs[i].y[ch])
                        <= 1e-9 * fabs(obs[i].y[ch]));
    }
    /* the load no entry angle carries: out of range, no model values, not
     * in the statistics */
    assert_int_equal(r.status[NW + 1], DRAWBAR_ERANGE);
    assert_true(isnan(r.model[(NW + 1) * DRAWBAR_NCHANNELS + DRAWBAR_CH_H]));
    assert_int_equal(r.count[DRAWBAR_CH_H], NW + 1);
    assert_int_equal(r.count_test[0 * DRAWBAR_NCHANNELS + DRAWBAR_CH_H], NW / 2 + 1);
    assert_int_equal(r.n_above_limit, 0);
    assert_true(r.R2[DRAWBAR_CH_M] > 1.0 - 1e-12);
    assert_true(r.rmse[DRAWBAR_CH_Z] < 1e-9);
    /* eta_T was not measured: no statistics for it */
    assert_int_equal(r.count[DRAWBAR_CH_ETA_T], 0);
    assert_true(isnan(r.R2[DRAWBAR_CH_ETA_T]) && isnan(r.rmse[DRAWBAR_CH_ETA_T]));
    /* the failed observation costs FAIL residuals: sigma > 0 */
    assert_true(r.cost > 0.0 && r.sigma > 0.0);
    drawbar_calib_result_free(&r);
    assert_null(r.model);
}

/* One fitted parameter: the profile walks it alone (nothing else to
 * re-optimise); the interval holds the estimate, the truth is near. */
static void test_one_parameter_profile(void **state)
{
    (void)state;
    drawbar_soil s;
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    drawbar_calib_obs obs[NW];
    wheel_data(&s, 0.01, obs);
    drawbar_soil start = s;
    start.phi = 0.45;
    drawbar_calib_spec sp;
    wheel_spec(&sp, &start, obs, NW);
    sp.fit = 1u << DRAWBAR_CALIB_PHI;
    sp.profile = 1;
    drawbar_calib_result r = {0};
    memset(&r, 0, sizeof r);
    char msg[256];
    assert_int_equal(test_msg(drawbar_calib_fit(&sp, &r, TEST_ERR), msg, sizeof msg), DRAWBAR_OK);
    double x = r.x[DRAWBAR_CALIB_PHI], se = r.std_error[DRAWBAR_CALIB_PHI];
    assert_true(r.lm_info >= 1 && r.lm_info <= 4);
    assert_int_equal(r.rank, 1);
    assert_true(se > 0.0 && isfinite(se));
    assert_true(fabs(x - s.phi) < 4.0 * se + 1e-6);
    /* the profile interval brackets the estimate; std_error is at least its
     * longer side and at least the local value */
    double lo = r.profile_lo[DRAWBAR_CALIB_PHI], hi = r.profile_hi[DRAWBAR_CALIB_PHI];
    assert_true(lo < x && x < hi);
    assert_true(se >= fmax(x - lo, hi - x) - 1e-15);
    assert_true(se >= r.std_error_local[DRAWBAR_CALIB_PHI]);
    assert_int_equal(r.profile_open, 0);
    /* one parameter: its own correlation is 1, the others NaN */
    assert_true(r.corr[DRAWBAR_CALIB_PHI * DRAWBAR_CALIB_NPARAMS + DRAWBAR_CALIB_PHI] == 1.0);
    assert_true(isnan(r.corr[DRAWBAR_CALIB_C_1 * DRAWBAR_CALIB_NPARAMS + DRAWBAR_CALIB_PHI]));
    assert_int_equal(r.confounded, 0);
    /* the fixed parameters stay at the start soil */
    assert_true(r.soil.j_0 == start.j_0 && r.soil.n == start.n);
    assert_true(isnan(r.std_error[DRAWBAR_CALIB_J_0]));
    drawbar_calib_result_free(&r);
}

/* Data of a soil without cohesion, c fitted with its lower bound 0: the
 * optimum sits on the bound (flagged), the covariance takes one-sided
 * differences there and the profile interval is open at the bound. */
static void test_optimum_on_bound(void **state)
{
    (void)state;
    drawbar_soil s;
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    s.c = 0.0;
    drawbar_calib_obs obs[NW];
    wheel_data(&s, 0.0, obs);
    drawbar_soil start = s;
    start.c = 3000.0;
    drawbar_calib_spec sp;
    wheel_spec(&sp, &start, obs, NW);
    sp.fit = 1u << DRAWBAR_CALIB_C | 1u << DRAWBAR_CALIB_PHI;
    sp.lower[DRAWBAR_CALIB_C] = 0.0;
    sp.upper[DRAWBAR_CALIB_C] = 2e4;
    sp.profile = 1;
    drawbar_calib_result r = {0};
    memset(&r, 0, sizeof r);
    assert_int_equal(drawbar_calib_fit(&sp, &r, NULL), DRAWBAR_OK);
    double range = sp.upper[DRAWBAR_CALIB_C] - sp.lower[DRAWBAR_CALIB_C];
    assert_true(r.x[DRAWBAR_CALIB_C] - sp.lower[DRAWBAR_CALIB_C] < 1e-6 * range);
    assert_true(r.at_bound >> DRAWBAR_CALIB_C & 1u);
    assert_false(r.at_bound >> DRAWBAR_CALIB_PHI & 1u);
    assert_true(fabs(r.x[DRAWBAR_CALIB_PHI] - s.phi) < 1e-4);
    assert_true(r.cost < 1e-8);
    /* c's standard error exists (a one-sided difference, not a failed
     * one) */
    assert_true(r.std_error_local[DRAWBAR_CALIB_C] > 0.0);
    if (isfinite(r.profile_lo[DRAWBAR_CALIB_C])) {
        assert_true(r.profile_lo[DRAWBAR_CALIB_C] >= sp.lower[DRAWBAR_CALIB_C]);
        assert_true(r.profile_open >> DRAWBAR_CALIB_C & 1u);
    }
    drawbar_calib_result_free(&r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_validate_wheel),
        cmocka_unit_test(test_one_parameter_profile),
        cmocka_unit_test(test_optimum_on_bound),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
