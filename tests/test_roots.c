/*
 * test_roots.c -- the one-dimensional numerical methods of libdrawbar
 * (src/roots.c): the bracketed Illinois root finder and the golden-section
 * maximiser on analytic benchmarks, their stopping rules and status codes;
 * the thread-count picker (its caps); the parameter-descriptor engine
 * (src/params.c); Bekker's sinkage (1.48) against its own inverse.
 *
 * Expected values are analytic (2^(1/3), the Dottie number, the vertex of
 * a parabola), never program output.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "drawbar.h"
#include "internal.h"
#include "params.h"
#include "roots.h"

#include "test_util.h"

/* ---- root finder -------------------------------------------------------- */

typedef struct {
    int calls;
    int fail_at; /* > 0: fail (status 99) at this call */
    double last; /* the newest f */
} counter;

static int cube_minus_2(double x, void *ctx, double *f)
{
    ((counter *)ctx)->calls++;
    *f = x * x * x - 2.0;
    ((counter *)ctx)->last = *f;
    return 0;
}

static int cos_minus_x(double x, void *ctx, double *f)
{
    counter *c = ctx;
    c->calls++;
    if (c->fail_at > 0 && c->calls == c->fail_at)
        return 99;
    *f = cos(x) - x;
    return 0;
}

static int line_03(double x, void *ctx, double *f)
{
    ((counter *)ctx)->calls++;
    *f = x - 0.3;
    return 0;
}

static int x_minus_1(double x, void *ctx, double *f)
{
    ((counter *)ctx)->calls++;
    *f = x - 1.0;
    return 0;
}

static int square_plus_1(double x, void *ctx, double *f)
{
    (void)ctx;
    *f = x * x + 1.0;
    return 0;
}

static void test_root_cube(void **state)
{
    (void)state;
    const dbi_root_opts o = {1e-14, 0.0, 0.0, 100, 0};
    counter c = {0, 0, 0.0};
    double lo = 0.0, hi = 2.0, root = NAN;
    int it = -1;
    int rc = dbi_root_illinois(cube_minus_2, &c, &lo, &hi, -2.0, 6.0, &o,
                               &root, &it);
    assert_int_equal(rc, DRAWBAR_OK);
    assert_close(root, cbrt(2.0), 1e-14);
    /* the bracket still holds the root and met the tolerance (or f hit 0) */
    assert_true(lo <= cbrt(2.0) + 1e-15 && hi >= cbrt(2.0) - 1e-15);
    assert_true(hi - lo < 1e-14 || root * root * root - 2.0 == 0.0);
    assert_int_equal(it, c.calls);
    assert_true(it > 0 && it < 100);
    /* Illinois converges superlinearly: far fewer steps than bisection's
     * log2(2 / 1e-14) ~ 47 */
    assert_true(it < 30);
}

static void test_root_cos(void **state)
{
    (void)state;
    const dbi_root_opts o = {0.0, 1e-13, 0.0, 100, 0};
    counter c = {0, 0, 0.0};
    double lo = 0.0, hi = 1.0, root = NAN;
    int it = 0;
    int rc = dbi_root_illinois(cos_minus_x, &c, &lo, &hi, 1.0, cos(1.0) - 1.0,
                               &o, &root, &it);
    assert_int_equal(rc, DRAWBAR_OK);
    assert_close(root, 0.7390851332151607, 1e-12);
    assert_int_equal(it, c.calls);
}

static void test_root_at_bracket_end(void **state)
{
    (void)state;
    const dbi_root_opts o = {1e-12, 0.0, 0.0, 100, 0};
    counter c = {0, 0, 0.0};
    double lo = 1.0, hi = 3.0, root = NAN;
    int it = -1;
    assert_int_equal(dbi_root_illinois(x_minus_1, &c, &lo, &hi, 0.0, 2.0, &o,
                                       &root, &it),
                     DRAWBAR_OK);
    assert_true(root == 1.0);
    assert_int_equal(it, 0);
    assert_int_equal(c.calls, 0);
    lo = -1.0;
    hi = 1.0;
    assert_int_equal(dbi_root_illinois(x_minus_1, &c, &lo, &hi, -2.0, 0.0, &o,
                                       &root, &it),
                     DRAWBAR_OK);
    assert_true(root == 1.0);
    assert_int_equal(it, 0);
}

static void test_root_cap_enoconv(void **state)
{
    (void)state;
    const dbi_root_opts o = {0.0, 0.0, 0.0, 3, 0}; /* no tolerance: the cap */
    counter c = {0, 0, 0.0};
    double lo = 0.0, hi = 1.0, root = NAN;
    int it = 0;
    int rc = dbi_root_illinois(cos_minus_x, &c, &lo, &hi, 1.0, cos(1.0) - 1.0,
                               &o, &root, &it);
    assert_int_equal(rc, DRAWBAR_ENOCONV);
    assert_int_equal(it, 3);
    assert_int_equal(c.calls, 3);
    /* the estimate is still filled: the midpoint of a bracket of the root */
    assert_true(lo < 0.7390851332151607 && hi > 0.7390851332151607);
    assert_close(root, 0.5 * (lo + hi), 0.0);
}

static void test_root_not_a_bracket(void **state)
{
    (void)state;
    const dbi_root_opts o = {1e-12, 0.0, 0.0, 100, 0};
    double lo = -1.0, hi = 1.0, root = NAN;
    int it = -1;
    assert_int_equal(dbi_root_illinois(square_plus_1, NULL, &lo, &hi, 2.0, 2.0,
                                       &o, &root, &it),
                     DRAWBAR_EINVAL);
    assert_int_equal(it, 0);
    /* both ends not positive */
    assert_int_equal(dbi_root_illinois(square_plus_1, NULL, &lo, &hi, -2.0,
                                       -1.0, &o, &root, NULL),
                     DRAWBAR_EINVAL);
    /* NaN at an end, empty or reversed bracket */
    assert_int_equal(dbi_root_illinois(square_plus_1, NULL, &lo, &hi, NAN, 1.0,
                                       &o, &root, NULL),
                     DRAWBAR_EINVAL);
    lo = 1.0;
    hi = 1.0;
    assert_int_equal(dbi_root_illinois(square_plus_1, NULL, &lo, &hi, -1.0,
                                       1.0, &o, &root, NULL),
                     DRAWBAR_EINVAL);
    lo = 2.0;
    hi = 1.0;
    assert_int_equal(dbi_root_illinois(square_plus_1, NULL, &lo, &hi, -1.0,
                                       1.0, &o, &root, NULL),
                     DRAWBAR_EINVAL);
}

static void test_root_failure_passes_through(void **state)
{
    (void)state;
    const dbi_root_opts o = {1e-12, 0.0, 0.0, 100, 0};
    counter c = {0, 2, 0.0};
    double lo = 0.0, hi = 1.0, root = NAN;
    int it = 0;
    assert_int_equal(dbi_root_illinois(cos_minus_x, &c, &lo, &hi, 1.0,
                                       cos(1.0) - 1.0, &o, &root, &it),
                     99);
    assert_int_equal(it, 2);
}

static void test_root_bisect_every(void **state)
{
    (void)state;
    /* every step a bisection: the bracket halves each step, so the count is
     * the least k with 2^-k < 1e-6, k = 20 (0.3 is never a dyadic midpoint) */
    const dbi_root_opts o = {1e-6, 0.0, 0.0, 100, 1};
    counter c = {0, 0, 0.0};
    double lo = 0.0, hi = 1.0, root = NAN;
    int it = 0;
    assert_int_equal(dbi_root_illinois(line_03, &c, &lo, &hi, -0.3, 0.7, &o,
                                       &root, &it),
                     DRAWBAR_OK);
    assert_int_equal(it, 20);
    assert_true(hi - lo < 1e-6 && lo < 0.3 && hi > 0.3);
    /* the secant alone finds the root of a line at once */
    const dbi_root_opts s = {1e-6, 0.0, 0.0, 100, 0};
    lo = 0.0;
    hi = 1.0;
    assert_int_equal(dbi_root_illinois(line_03, &c, &lo, &hi, -0.3, 0.7, &s,
                                       &root, &it),
                     DRAWBAR_OK);
    assert_true(it <= 3);
    assert_close(root, 0.3, 1e-6);
}

static void test_root_fwtol(void **state)
{
    (void)state;
    /* |f(x)| (hi - lo) below fwtol stops long before the width tolerance */
    const dbi_root_opts o = {0.0, 0.0, 1e-6, 100, 0};
    counter c = {0, 0, 0.0};
    double lo = 0.0, hi = 2.0, root = NAN;
    int it = 0;
    assert_int_equal(dbi_root_illinois(cube_minus_2, &c, &lo, &hi, -2.0, 6.0,
                                       &o, &root, &it),
                     DRAWBAR_OK);
    assert_true(it > 0 && it < 100);
    assert_true(fabs(c.last) * (hi - lo) < 1e-6);
    assert_true(lo <= cbrt(2.0) && hi >= cbrt(2.0));
}

/* ---- golden section ----------------------------------------------------- */

typedef struct {
    double a, c;
    int calls;
} parabola;

/* -((x - a)^2 + c): maximum -c at x = a */
static double neg_parabola(double x, void *ctx)
{
    parabola *p = ctx;
    p->calls++;
    return -((x - p->a) * (x - p->a) + p->c);
}

static double neg_x(double x, void *ctx)
{
    (void)ctx;
    return -x;
}

static void test_golden_parabola(void **state)
{
    (void)state;
    parabola p = {0.37, 2.5, 0};
    double lo = -1.0, hi = 2.0, xb = NAN, fb = -INFINITY;
    int it = 0;
    /* (a tolerance above sqrt(DBL_EPSILON |c|), where f still resolves x) */
    int rc = dbi_golden_max(neg_parabola, &p, &lo, &hi, 1e-6, 0.0, 200, &xb,
                            &fb, &it);
    assert_int_equal(rc, DRAWBAR_OK);
    assert_true(hi - lo <= 1e-6);
    assert_true(lo <= 0.37 && hi >= 0.37);
    assert_close(xb, 0.37, 1e-6);
    assert_close(fb, -2.5, 1e-12);
    assert_int_equal(p.calls, it + 2);
    /* the bracket shrinks by the golden ratio each step */
    int expect = (int)ceil(log(1e-6 / 3.0) / log(0.6180339887498949));
    assert_true(abs(it - expect) <= 1);
}

static void test_golden_at_bound(void **state)
{
    (void)state;
    double lo = 0.0, hi = 1.0, xb = NAN, fb = -INFINITY;
    /* an absolute tolerance: a relative one shrinks with a bracket at 0 */
    assert_int_equal(dbi_golden_max(neg_x, NULL, &lo, &hi, 1e-9, 0.0, 200, &xb,
                                    &fb, NULL),
                     DRAWBAR_OK);
    assert_true(lo == 0.0);
    assert_true(xb >= 0.0 && xb < 1e-8);
    assert_close(fb, -xb, 0.0);
}

static void test_golden_keeps_known_point(void **state)
{
    (void)state;
    parabola p = {0.5, 0.0, 0};
    /* a known point better than anything in the bracket stays the best */
    double lo = 0.0, hi = 0.2, xb = 0.5, fb = 0.0;
    assert_int_equal(dbi_golden_max(neg_parabola, &p, &lo, &hi, 1e-6, 0.0, 200,
                                    &xb, &fb, NULL),
                     DRAWBAR_OK);
    assert_true(xb == 0.5 && fb == 0.0);
}

static void test_golden_cap_and_einval(void **state)
{
    (void)state;
    parabola p = {0.37, 0.0, 0};
    double lo = -1.0, hi = 2.0, xb = NAN, fb = -INFINITY;
    int it = 0;
    assert_int_equal(dbi_golden_max(neg_parabola, &p, &lo, &hi, 1e-12, 0.0, 5,
                                    &xb, &fb, &it),
                     DRAWBAR_ENOCONV);
    assert_int_equal(it, 5);
    assert_int_equal(p.calls, 7);
    lo = 1.0;
    hi = 1.0;
    assert_int_equal(dbi_golden_max(neg_parabola, &p, &lo, &hi, 1e-12, 0.0,
                                    100, &xb, &fb, NULL),
                     DRAWBAR_EINVAL);
}

/* ---- thread count ------------------------------------------------------- */

static void test_thread_count_caps(void **state)
{
    (void)state;
    assert_int_equal(drawbar_thread_count(100000, 1000000), DRAWBAR_MAX_THREADS);
    assert_int_equal(drawbar_thread_count(8, 3), 3);
    assert_int_equal(drawbar_thread_count(4, 0), 1);
    int d = drawbar_thread_count(0, 1000000);
    assert_true(d >= 1 && d <= DRAWBAR_MAX_THREADS);
    d = drawbar_thread_count(-3, 5);
    assert_true(d >= 1 && d <= 5);
#ifdef _OPENMP
    assert_int_equal(drawbar_thread_count(2, 1000), 2);
    /* what OMP_NUM_THREADS=100000 asks for */
    int before = omp_get_max_threads();
    omp_set_num_threads(100000);
    assert_int_equal(drawbar_thread_count(0, 1000000), DRAWBAR_MAX_THREADS);
    assert_int_equal(drawbar_thread_count(0, 7), 7);
    omp_set_num_threads(before);
#else
    assert_int_equal(drawbar_thread_count(2, 1000), 1);
#endif
}

/* ---- parameter tables --------------------------------------------------- */

typedef struct {
    double x, y;
} xy;

static void test_param_engine(void **state)
{
    (void)state;
    static const drawbar_param ps[] = {
        {"x", "m", "x", 0.0, 1.0, 1, 0, DRAWBAR_PARAM_PRIMARY, "length"},
        {"y", "-", "y", -1.0, 1.0, 0, 1, DRAWBAR_PARAM_PRIMARY, "ratio"},
        {"ex", "m", "alias of x", 0.0, 1.0, 1, 0, DRAWBAR_PARAM_ALIAS, "length"},
    };
    static const size_t off[] = {offsetof(xy, x), offsetof(xy, y)};
    const dbi_param_table t = {ps, 3, off, 2};
    xy v = {0.5, 0.0};
    size_t i = 99;
    assert_true(dbi_param_lookup(&t, "ex", &i) && i == 2);
    assert_false(dbi_param_lookup(&t, "z", &i));
    assert_null(dbi_param_find(ps, 3, NULL));
    assert_ptr_equal(dbi_param_find(ps, 3, "y"), &ps[1]);
    assert_int_equal(dbi_param_set(&t, &v, "y", -1.0), DRAWBAR_OK);
    assert_true(v.y == -1.0);
    /* open lower end of x, open upper end of y; the value is kept */
    assert_int_equal(dbi_param_set(&t, &v, "x", 0.0), DRAWBAR_EINVAL);
    assert_int_equal(dbi_param_set(&t, &v, "y", 1.0), DRAWBAR_EINVAL);
    assert_int_equal(dbi_param_set(&t, &v, "y", NAN), DRAWBAR_EINVAL);
    assert_true(v.x == 0.5 && v.y == -1.0);
    /* an alias is not a primary: its owner converts it */
    assert_int_equal(dbi_param_set(&t, &v, "ex", 0.5), DRAWBAR_EUNKNOWN);
    assert_int_equal(dbi_param_set(&t, &v, "z", 0.5), DRAWBAR_EUNKNOWN);
    double g = 0.0;
    assert_int_equal(dbi_param_get(&t, &v, "x", &g), DRAWBAR_OK);
    assert_true(g == 0.5);
    assert_int_equal(dbi_param_get(&t, &v, "x", NULL), DRAWBAR_EUNKNOWN);
    /* the public tables through the engine: an alias converts */
    drawbar_tractor tr;
    assert_int_equal(drawbar_tractor_preset_get("standard", &tr), DRAWBAR_OK);
    assert_int_equal(drawbar_tractor_set(&tr, "lead", 0.03), DRAWBAR_OK);
    assert_true(tr.L == 0.03);
    assert_int_equal(drawbar_tractor_set(&tr, "mass", 5000.0), DRAWBAR_OK);
    assert_close(tr.W, 5000.0 * DRAWBAR_G, 1e-9);
}

/* ---- Bekker's sinkage --------------------------------------------------- */

static void test_bekker_sinkage_inverse(void **state)
{
    (void)state;
    drawbar_soil s;
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    double b = 0.4, D = 1.6, V = 12e3;
    double k = dbi_bekker_modulus(&s, b);
    assert_close(k, s.k_c / b + s.k_phi, 1e-6 * k);
    double z = dbi_bekker_sinkage(&s, b, D, V);
    assert_true(z > 0.0 && z < 0.5 * D);
    /* (1.48) solved for the load: V = (3 - n) k b sqrt(D) z^((2n+1)/2) / 3 */
    double Vz = (3.0 - s.n) * k * b * sqrt(D) * pow(z, (2.0 * s.n + 1.0) / 2.0) / 3.0;
    assert_close(Vz, V, 1e-9 * V);
    /* more load sinks deeper, a wider wheel less */
    assert_true(dbi_bekker_sinkage(&s, b, D, 2.0 * V) > z);
    assert_true(dbi_bekker_sinkage(&s, 2.0 * b, D, V) < z);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_root_cube),
        cmocka_unit_test(test_root_cos),
        cmocka_unit_test(test_root_at_bracket_end),
        cmocka_unit_test(test_root_cap_enoconv),
        cmocka_unit_test(test_root_not_a_bracket),
        cmocka_unit_test(test_root_failure_passes_through),
        cmocka_unit_test(test_root_bisect_every),
        cmocka_unit_test(test_root_fwtol),
        cmocka_unit_test(test_golden_parabola),
        cmocka_unit_test(test_golden_at_bound),
        cmocka_unit_test(test_golden_keeps_known_point),
        cmocka_unit_test(test_golden_cap_and_einval),
        cmocka_unit_test(test_thread_count_caps),
        cmocka_unit_test(test_param_engine),
        cmocka_unit_test(test_bekker_sinkage_inverse),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
