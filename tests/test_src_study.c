/*
 * test_src_study.c -- options of the design study and its companions that
 * the thesis's default study does not use: custom varied parameters
 * (aliases, derived values applied after the primaries), configurations
 * that are not tractors, the progress callback, central differences at the
 * edge of a range, gradients that vanish (a parameter without influence on
 * the efficiencies), the regression's argument and rank checks, the 1-D
 * optimum's error paths and its parallel grid, and the ballast advice's
 * argument checks.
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

static void set_param(drawbar_study_param *p, const char *name, double lo, double hi,
                      int levels)
{
    memset(p, 0, sizeof *p);
    strcpy(p->name, name);
    p->min = lo;
    p->max = hi;
    p->levels = levels;
}

/* ---- custom varied parameters --------------------------------------------- */

typedef struct {
    size_t calls, last_done, total;
    int monotone;
} progress_log;

static void on_progress(void *user, size_t done, size_t total)
{
    progress_log *l = user;
    if (l->calls && done < l->last_done)
        l->monotone = 0;
    l->calls++;
    l->last_done = done;
    l->total = total;
}

static void test_custom_parameters(void **state)
{
    (void)state;
    drawbar_study_spec s;
    drawbar_study_default(&s);
    /* mass (alias of W), K_W (derived: r_f = K_W r_r with the final r_r)
     * listed before r_r (primary) */
    s.nparams = 3;
    set_param(&s.params[0], "mass", 7000.0, 9000.0, 2);
    set_param(&s.params[1], "K_W", 0.75, 0.95, 3);
    set_param(&s.params[2], "r_r", 0.85, 0.95, 2);
    progress_log log = {0, 0, 0, 1};
    s.progress = on_progress;
    s.progress_user = &log;
    s.threads = 0; /* the OpenMP default */
    s.F_DP = 2.0e4;
    assert_int_equal(drawbar_study_check(&s, NULL), DRAWBAR_OK);
    drawbar_study_result r = {0};
    assert_int_equal(drawbar_study_run(&s, &r, NULL), DRAWBAR_OK);
    assert_int_equal(r.n, 12);
    assert_int_equal(r.n_ok, 12);
    assert_int_equal(r.n_grad_ok, 12);
    assert_true(r.solves >= 12);
    for (size_t i = 0; i < r.n; i++) {
        drawbar_tractor t;
        double x[3];
        assert_int_equal(drawbar_study_config(&s, i, &t, x), DRAWBAR_OK);
        assert_memory_equal(x, r.x + 3 * i, sizeof x);
        assert_close(t.W, x[0] * DRAWBAR_G, 1e-9);
        assert_true(t.r_r == x[2]);
        assert_close(t.r_f, x[1] * x[2], 1e-15); /* K_W on the final r_r */
        /* the point is that tractor's equilibrium at the pull */
        drawbar_point p = r.points[i];
        assert_close(p.F_DP, s.F_DP, 1e-9 * s.F_DP);
        assert_true(fabs(p.H_f + p.H_r - s.F_DP) < 1e-9 * t.W);
        assert_true(fabs(p.V_f + p.V_r - t.W) < 1e-9 * t.W);
        for (int k = 0; k < 3; k++)
            assert_true(isfinite(r.grad[i * 9 + k]));
    }
    /* progress: from thread 0, never backwards, ends with total of total */
    assert_true(log.calls >= 2);
    assert_int_equal(log.monotone, 1);
    assert_int_equal(log.total, 24); /* sweep and gradients */
    assert_int_equal(log.last_done, 24);
    /* heavier at the same pull: less slip, so a higher slip efficiency */
    assert_true(r.points[6].eta_S > r.points[0].eta_S);
    /* two threads: the same bits, the same progress contract */
    progress_log log2 = {0, 0, 0, 1};
    s.progress_user = &log2;
    s.threads = 2;
    drawbar_study_result r2 = {0};
    assert_int_equal(drawbar_study_run(&s, &r2, NULL), DRAWBAR_OK);
    assert_memory_equal(r2.points, r.points, r.n * sizeof *r.points);
    assert_memory_equal(r2.grad, r.grad, r.n * 9 * sizeof *r.grad);
    assert_int_equal(log2.monotone, 1);
    assert_int_equal(log2.last_done, 24);
    drawbar_study_result_free(&r2);
    drawbar_study_result_free(&r);
}

/* Configurations that are not tractors are kept with EINVAL; central
 * differences need both neighbours in range; the cosines skip them. */
static void test_invalid_configurations(void **state)
{
    (void)state;
    drawbar_study_spec s;
    drawbar_study_default(&s);
    s.nparams = 2;
    /* the hitch up to the top of the rear tyres (h < 2 r_r = 1.8 m) */
    set_param(&s.params[0], "h", 0.4, 1.8, 3);
    /* eta_tr up to 1: the central difference steps beyond 1 */
    set_param(&s.params[1], "eta_tr", 0.9, 1.0, 2);
    s.gradient = DRAWBAR_GRADIENT_CENTRAL;
    s.delta = 0.05;
    s.threads = 1;
    drawbar_study_result r = {0};
    assert_int_equal(drawbar_study_run(&s, &r, NULL), DRAWBAR_OK);
    assert_int_equal(r.n, 6);
    size_t bad = 0;
    for (size_t i = 0; i < r.n; i++) {
        double h = r.x[2 * i], km = r.x[2 * i + 1];
        if (h >= 1.8) {
            bad++;
            assert_int_equal(r.status[i], DRAWBAR_EINVAL);
            assert_int_equal(r.grad_status[i], DRAWBAR_EINVAL);
            assert_true(isnan(r.grad[i * 6]));
            drawbar_point zero;
            memset(&zero, 0, sizeof zero);
            assert_memory_equal(&r.points[i], &zero, sizeof zero);
            continue;
        }
        assert_int_equal(r.status[i], DRAWBAR_OK);
        if (km == 1.0) {
            /* eta_tr + delta (1 - 0.9) / 2 > 1 is no tractor */
            assert_int_equal(r.grad_status[i], DRAWBAR_EINVAL);
            for (int k = 0; k < 6; k++)
                assert_true(isnan(r.grad[i * 6 + k]));
        } else {
            assert_int_equal(r.grad_status[i], DRAWBAR_OK);
            /* d eta_T / d eta_tr* = eta_S eta_M (1 - 0.9) / 2, exact for a
             * central difference of a linear function */
            assert_close(r.grad[i * 6 + 1], r.points[i].eta_S * r.points[i].eta_M * 0.05, 1e-8);
        }
    }
    assert_int_equal(bad, 2);
    assert_int_equal(r.n_ok, 4);
    assert_int_equal(r.n_grad_ok, 2);
    /* the cosines use the configurations with a gradient only */
    drawbar_cosine_summary c[6];
    assert_int_equal(drawbar_study_cosines(&r, c), DRAWBAR_OK);
    for (int i = 0; i < 6; i++) {
        assert_true(c[i].cos_min >= -1.0 - 1e-12 && c[i].cos_max <= 1.0 + 1e-12);
        assert_true(c[i].rank == 1 || c[i].rank == 2);
    }
    drawbar_study_result_free(&r);

    /* eta_tr up to 1: at eta_tr = 1 the implicit gradient has no central
     * difference in eta_tr (edge of its range) */
    drawbar_study_default(&s);
    s.nparams = 1;
    set_param(&s.params[0], "eta_tr", 0.9, 1.0, 2);
    assert_int_equal(drawbar_study_run(&s, &r, NULL), DRAWBAR_OK);
    assert_int_equal(r.n_ok, 2);
    assert_int_equal(r.grad_status[0], DRAWBAR_OK);
    assert_int_equal(r.grad_status[1], DRAWBAR_EINVAL);
    /* d eta_T / d eta_tr* = eta_S eta_M (max - min) / 2 */
    assert_close(r.grad[0], r.points[0].eta_S * r.points[0].eta_M * 0.05, 1e-8);
    drawbar_study_result_free(&r);
}

/* tau_tr scales the engine speed only (Table 2.2 note): no influence on
 * the efficiencies, so no direction cosine can be formed. */
static void test_zero_gradients(void **state)
{
    (void)state;
    drawbar_study_spec s;
    drawbar_study_default(&s);
    s.nparams = 1;
    set_param(&s.params[0], "tau_tr", 80.0, 120.0, 3);
    drawbar_study_result r = {0};
    assert_int_equal(drawbar_study_run(&s, &r, NULL), DRAWBAR_OK);
    assert_int_equal(r.n_grad_ok, 3);
    for (size_t i = 0; i < r.n; i++) {
        for (int k = 0; k < 3; k++)
            assert_true(fabs(r.grad[i * 3 + k]) < 1e-12);
        assert_close(r.points[i].eta_T, r.points[0].eta_T, 1e-9);
    }
    drawbar_cosine_summary c[3];
    assert_int_equal(drawbar_study_cosines(&r, c), DRAWBAR_EINVAL);
    drawbar_study_result_free(&r);
    /* no gradients at all */
    s.gradient = DRAWBAR_GRADIENT_NONE;
    assert_int_equal(drawbar_study_run(&s, &r, NULL), DRAWBAR_OK);
    assert_null(r.grad);
    assert_int_equal(r.n_grad_ok, 0);
    assert_int_equal(drawbar_study_cosines(&r, c), DRAWBAR_EINVAL);
    drawbar_study_result_free(&r);
    assert_int_equal(drawbar_study_cosines(NULL, c), DRAWBAR_EINVAL);
}

/* ---- regression ------------------------------------------------------------- */

static void test_regression_checks(void **state)
{
    (void)state;
    double A[27], B[27], C[27], y[27], a[9], R2;
    int use[27];
    const double a0[9] = {0.5, 0.3, -0.2, 0.1, -0.4, 0.05, 0.2, -0.1, 0.15};
    int n = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++, n++) {
                A[n] = 0.3 + 0.25 * i;
                B[n] = 0.035 * j;
                C[n] = 0.7 + 0.15 * k;
                y[n] = drawbar_regression_eval(a0, A[n], B[n], C[n]);
                use[n] = 1;
            }
    assert_int_equal(drawbar_regression_fit(27, A, B, C, y, use, a, &R2), DRAWBAR_OK);
    for (int j = 0; j < 9; j++)
        assert_close(a[j], a0[j], 1e-9);
    assert_close(R2, 1.0, 1e-12);
    /* points marked unused, or not finite, do not count: 8 left < 9 */
    for (int i = 0; i < 27; i++)
        use[i] = i < 8;
    assert_int_equal(drawbar_regression_fit(27, A, B, C, y, use, a, &R2), DRAWBAR_EINVAL);
    double yn[27];
    memcpy(yn, y, sizeof yn);
    for (int i = 8; i < 27; i++)
        yn[i] = NAN;
    assert_int_equal(drawbar_regression_fit(27, A, B, C, yn, NULL, a, &R2), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_regression_fit(27, NULL, B, C, y, NULL, a, &R2), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_regression_fit(27, A, B, C, y, NULL, NULL, &R2), DRAWBAR_EINVAL);
    /* the first regressor identically zero: the A columns vanish (rank 5) */
    double Z[27] = {0};
    assert_int_equal(drawbar_regression_fit(27, Z, B, C, y, NULL, a, &R2), DRAWBAR_EINVAL);
    /* a constant response: R2 = 1 by convention (no variance to explain) */
    double yc[27];
    for (int i = 0; i < 27; i++)
        yc[i] = 0.42;
    assert_int_equal(drawbar_regression_fit(27, A, B, C, yc, NULL, a, NULL), DRAWBAR_OK);
    assert_int_equal(drawbar_regression_fit(27, A, B, C, yc, NULL, a, &R2), DRAWBAR_OK);
    assert_true(R2 == 1.0);
    assert_close(a[0], 0.42, 1e-12);
    /* (3.2): d eta / dA = 0; NaN without the A^2 term */
    double opt = drawbar_regression_opt(a0, 0.03, 0.8);
    double h = 1e-6;
    double d = (drawbar_regression_eval(a0, opt + h, 0.03, 0.8)
                - drawbar_regression_eval(a0, opt - h, 0.03, 0.8)) / (2 * h);
    assert_true(fabs(d) < 1e-8);
    double a1[9];
    memcpy(a1, a0, sizeof a1);
    a1[4] = 0.0;
    assert_true(isnan(drawbar_regression_opt(a1, 0.03, 0.8)));
}

/* ---- 1-D optimum and ballast ------------------------------------------------- */

static void test_maximise_checks(void **state)
{
    (void)state;
    drawbar_tractor t;
    drawbar_soil s;
    assert_int_equal(drawbar_tractor_preset_get("standard", &t), DRAWBAR_OK);
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    double x;
    drawbar_point p;
    assert_int_equal(drawbar_maximise_eta(NULL, &t, &s, &s, 2e4, 0, "K_M", 0.3, 0.8, &x, &p),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_maximise_eta(ws, &t, &s, &s, 2e4, 0, NULL, 0.3, 0.8, &x, &p),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_maximise_eta(ws, &t, &s, &s, 2e4, 0, "K_M", 0.8, 0.3, &x, &p),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_maximise_eta(ws, &t, &s, &s, 2e4, 0, "K_M", NAN, 0.8, &x, &p),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_maximise_eta(ws, &t, &s, &s, 0.0, 0, "K_M", 0.3, 0.8, &x, &p),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_maximise_eta(ws, &t, &s, &s, 2e4, 0, "K_M", 0.3, 0.8, NULL, &p),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_maximise_eta(ws, &t, &s, &s, 2e4, 0, "spoiler", 0.3, 0.8, &x, &p),
                     DRAWBAR_EINVAL);
    /* a pull no tractor of the interval can carry: no equilibrium anywhere */
    assert_int_equal(drawbar_maximise_eta(ws, &t, &s, &s, 2.0 * t.W, 0, "K_M", 0.3, 0.8, &x,
                                          &p),
                     DRAWBAR_ENOEQUIL);
    /* best may be NULL; the maximiser is inside the interval */
    assert_int_equal(drawbar_maximise_eta(ws, &t, &s, &s, 2e4, 0, "h", 0.3, 0.7, &x, NULL),
                     DRAWBAR_OK);
    assert_true(x >= 0.3 && x <= 0.7);

    /* the grid: argument checks, a bad name per point, the default thread
     * count */
    const double v1[2] = {2.6, 3.2}, v2[1] = {0.02};
    double xo[2], eo[2];
    int st[2];
    assert_int_equal(drawbar_maximise_eta_grid(NULL, &s, &s, 2e4, 0, "K_M", 0.3, 0.8, "B", v1,
                                               2, "L", v2, 1, 0, NULL, xo, eo, st),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_maximise_eta_grid(&t, &s, &s, 2e4, 0, "K_M", 0.3, 0.8, "B", v1,
                                               2, "L", v2, 1, -1, NULL, xo, eo, st),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_maximise_eta_grid(&t, &s, &s, 2e4, 0, "K_M", 0.3, 0.8, "wing", v1,
                                               2, "L", v2, 1, 0, NULL, xo, eo, st),
                     DRAWBAR_OK);
    for (int i = 0; i < 2; i++) {
        assert_int_equal(st[i], DRAWBAR_EUNKNOWN);
        assert_true(isnan(xo[i]) && isnan(eo[i]));
    }
    drawbar_options bad;
    drawbar_options_default(&bad);
    bad.quad_nodes = 0;
    assert_int_equal(drawbar_maximise_eta_grid(&t, &s, &s, 2e4, 0, "K_M", 0.3, 0.8, "B", v1,
                                               2, "L", v2, 1, 1, &bad, xo, eo, st),
                     DRAWBAR_EINVAL);

    /* ballast advice: argument checks (no solve) */
    drawbar_ballast_result br;
    drawbar_ballast_options o;
    drawbar_ballast_options_default(&o);
    assert_int_equal(drawbar_ballast_advice(NULL, &t, &s, &s, 2e4, NULL, &br), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_ballast_advice(ws, &t, &s, &s, 2e4, &o, NULL), DRAWBAR_EINVAL);
    drawbar_ballast_options x2 = o;
    x2.min_front_share = 0.96; /* K_M <= 0.04 < K_M_lo: no split allowed */
    assert_int_equal(drawbar_ballast_advice(ws, &t, &s, &s, 2e4, &x2, &br), DRAWBAR_EINVAL);
    x2 = o;
    x2.front_arm = -1.0;
    assert_int_equal(drawbar_ballast_advice(ws, &t, &s, &s, 2e4, &x2, &br), DRAWBAR_EINVAL);
    x2 = o;
    x2.K_M_lo = 0.9;
    x2.K_M_hi = 0.8;
    assert_int_equal(drawbar_ballast_advice(ws, &t, &s, &s, 2e4, &x2, &br), DRAWBAR_EINVAL);
    drawbar_solver_free(ws);
}


/* Each trial tractor at its own sweet spot: the maximiser of eta_T over
 * K_M, every point a sweet spot (d eta_T / dF = 0), no neighbour better;
 * and ballast capped below the current mass: nothing can be added. */
static void test_sweet_optimum_and_capped_ballast(void **state)
{
    (void)state;
    drawbar_tractor t;
    drawbar_soil s;
    assert_int_equal(drawbar_tractor_preset_get("standard", &t), DRAWBAR_OK);
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    double x;
    drawbar_point best, p;
    assert_int_equal(drawbar_maximise_eta(ws, &t, &s, &s, 0.0, 1, "K_M", 0.4, 0.9, &x, &best),
                     DRAWBAR_OK);
    assert_true(x > 0.4 && x < 0.9);
    assert_true(fabs(best.deta_T_dF) * best.F_DP < 1e-6);
    for (int side = -1; side <= 1; side += 2) {
        drawbar_tractor u = t;
        u.K_M = x + side * 0.02;
        assert_int_equal(drawbar_sweet_spot(ws, &u, &s, &s, &p), DRAWBAR_OK);
        assert_true(p.eta_T <= best.eta_T + 1e-12);
    }

    drawbar_ballast_options o;
    drawbar_ballast_options_default(&o);
    o.max_mass = 0.9 * t.W / DRAWBAR_G; /* below the tractor's own mass */
    drawbar_ballast_result r;
    assert_int_equal(drawbar_ballast_advice(ws, &t, &s, &s, 27.5e3, &o, &r), DRAWBAR_OK);
    assert_int_equal(r.current_status, DRAWBAR_OK);
    /* the side that would help is capped at zero mass, the other useless */
    drawbar_ballast_move *help = t.K_M < r.K_M_opt ? &r.rear : &r.front;
    drawbar_ballast_move *other = t.K_M < r.K_M_opt ? &r.front : &r.rear;
    assert_int_equal(help->useful, 1);
    assert_int_equal(help->limited, 1);
    assert_true(help->mass == 0.0 && help->best_mass == 0.0);
    assert_true(help->tractor.W == t.W);
    assert_close(help->tractor.K_M, t.K_M, 1e-15);
    assert_close(help->point.eta_T, r.current.eta_T, 1e-12);
    assert_int_equal(other->useful, 0);
    assert_true(other->mass == 0.0);
    drawbar_solver_free(ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_custom_parameters),
        cmocka_unit_test(test_invalid_configurations),
        cmocka_unit_test(test_zero_gradients),
        cmocka_unit_test(test_regression_checks),
        cmocka_unit_test(test_maximise_checks),
        cmocka_unit_test(test_sweet_optimum_and_capped_ballast),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
