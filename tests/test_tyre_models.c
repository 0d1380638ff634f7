/*
 * test_tyre_models.c -- the empirical tyre models (MODEL.md section 10)
 * behind the wheel-model interface: published closed forms, Schreiber's
 * coefficients from the curve features, the derivatives the equilibrium
 * uses, and every model on the reference point, on curves and through the
 * default design study.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "drawbar.h"
#include "internal.h"

static void assert_close(double a, double b, double tol)
{
    if (!(fabs(a - b) <= tol))
        fail_msg("%.17g != %.17g (tol %g)", a, b, tol);
}

/* Brixius (1.16)-(1.18) at B_n = 40 and four slips, against the closed
 * forms written out here. */
static void test_brixius_closed_form(void **state)
{
    (void)state;
    const double Bn = 40.0, slips[4] = {0.05, 0.10, 0.15, 0.20};
    for (int i = 0; i < 4; i++) {
        double s = slips[i], GT, NT, MR;
        assert_int_equal(drawbar_tyre_ratios(DRAWBAR_WHEEL_BRIXIUS, Bn, s, &GT, &NT, &MR), 0);
        double gt = 0.88 * (1.0 - exp(-0.1 * Bn)) * (1.0 - exp(-7.5 * s)) + 0.04;
        double mr = 1.0 / Bn + 0.04 + 0.5 * s / sqrt(Bn);
        assert_close(GT, gt, 1e-12);
        assert_close(NT, gt - mr, 1e-12);
        assert_close(MR, mr, 1e-12);
    }
    /* Wismer-Luth and Zoz at C_n = 30 */
    double GT, NT, MR;
    assert_int_equal(drawbar_tyre_ratios(DRAWBAR_WHEEL_WISMER_LUTH, 30.0, 0.1, &GT, &NT, &MR), 0);
    assert_close(GT, 0.75 * (1.0 - exp(-0.3 * 30.0 * 0.1)), 1e-15);
    assert_close(MR, 1.2 / 30.0 + 0.04, 1e-15);
    assert_int_equal(drawbar_tyre_ratios(DRAWBAR_WHEEL_ZOZ, 30.0, 0.1, &GT, &NT, &MR), 0);
    assert_close(NT, 1.02 * (1.0 - exp(-30.0 * 0.1)), 1e-15);
    assert_close(GT, NT + 0.02, 1e-15);
    assert_int_equal(drawbar_tyre_ratios(DRAWBAR_WHEEL_BRIXIUS, -1.0, 0.1, &GT, &NT, &MR),
                     DRAWBAR_EINVAL);
    assert_int_equal(drawbar_tyre_ratios(DRAWBAR_WHEEL_SCHREIBER, 1.0, 0.1, &GT, &NT, &MR),
                     DRAWBAR_EINVAL);
}

/* Schreiber's a, b, c, d from the four features: the curve has them, and
 * from the features of the Brixius curve it is the Brixius curve. */
static void test_schreiber_coefficients(void **state)
{
    (void)state;
    double k[4];
    assert_int_equal(dbi_tyre_schreiber_coefficients(0.55, 0.25, 6.0, 0.08, k), 0);
    double a = k[0], b = k[1], c = k[2], d = k[3];
    assert_close(a - b, -0.08, 1e-14);                              /* kappa(0) */
    assert_close(b * c - d, 6.0, 1e-12);                            /* kappa'(0) */
    assert_close(b * c * exp(-c * 0.25) - d, 0.0, 1e-12);           /* peak */
    assert_close(a - b * exp(-c * 0.25) - d * 0.25, 0.55, 1e-13);   /* kappa_max */
    /* no curve peaks above its tangent at the origin */
    assert_int_equal(dbi_tyre_schreiber_coefficients(0.9, 0.3, 2.0, 0.1, k), -1);
    for (double Bn = 10.0; Bn <= 80.0; Bn += 10.0) {
        double A = 1.0 - exp(-0.1 * Bn), rB = sqrt(Bn);
        double sm = log(13.2 * A * rB) / 7.5; /* kappa'(sm) = 0 */
        double km = 0.88 * A * (1.0 - exp(-7.5 * sm)) - 1.0 / Bn - 0.5 * sm / rB;
        assert_int_equal(dbi_tyre_schreiber_coefficients(km, sm, 0.88 * A * 7.5 - 0.5 / rB,
                                                     1.0 / Bn, k), 0);
        assert_close(k[0], 0.88 * A - 1.0 / Bn, 1e-12);
        assert_close(k[1], 0.88 * A, 1e-12);
        assert_close(k[2], 7.5, 1e-10);
        assert_close(k[3], 0.5 / rB, 1e-12);
    }
}

/* Close to the limit Q = (kappa_max + rho_e) / (slope0 sigma_max) -> 1/2
 * the curve tends to the parabola slope0 s (1 - s / (2 sigma_max)), x = c
 * sigma_max -> 0, and g(x) = 1/x - 1/(e^x - 1) loses its digits to
 * cancellation unless taken from its series: the rebuilt curve must still
 * have its features.  b c and d grow like 1/x, so kappa itself is
 * evaluated to about 1e-16 / x: the tolerance follows that. */
static void test_schreiber_near_parabola(void **state)
{
    (void)state;
    const double sm = 0.2, k0 = 6.0, re = 0.05;
    const double gap[] = {1e-2, 1e-4, 1e-6, 1e-8, 1e-10};
    for (size_t i = 0; i < sizeof gap / sizeof gap[0]; i++) {
        double Q = 0.5 - gap[i], km = Q * k0 * sm - re, k[4];
        assert_int_equal(dbi_tyre_schreiber_coefficients(km, sm, k0, re, k), 0);
        double x = k[2] * sm, E = exp(-x);
        assert_true(x > 0.0 && isfinite(x));
        /* g(x) ~ 1/2 - x/12: x ~ 12 gap */
        assert_close(x / (12.0 * gap[i]), 1.0, 1e-3);
        double tol = 1e-14 / x + 1e-12;
        /* in the form the wheel evaluates (dbi_tyre_empirical_eval):
         * kappa = b (1 - e^{-c s}) - d s - rho_e, kappa(0) = -rho_e */
        double kmax = k[1] * -expm1(-x) - k[3] * sm - re;
        assert_close(kmax, km, tol * k0 * sm);
        assert_close(k[1] * k[2] - k[3], k0, tol * k0);
        assert_close(k[1] * k[2] * E - k[3], 0.0, tol * k0);
    }
}

/* The partials of every empirical wheel against central differences. */
static void test_empirical_derivatives(void **state)
{
    (void)state;
    drawbar_tractor t;
    drawbar_soil soil;
    drawbar_tractor_preset_get("standard", &t);
    drawbar_soil_preset_get("lete-sand", &soil);
    for (int m = 1; m < DRAWBAR_WHEEL_NMODELS; m++) {
        t.wheel_model = m;
        wheel_spec w;
        assert_int_equal(dbi_wheel_spec_init(&w, &t, &soil, &soil, 1), 0);
        const double sl[] = {-0.2, -0.01, 0.03, 0.2, 0.7};
        for (size_t i = 0; i < sizeof sl / sizeof sl[0]; i++) {
            double s = sl[i], V = 23000.0;
            wheel_eval e, p, q;
            dbi_wheel_spec_eval(NULL, &w, s, V, 1, &e);
            double hs = 1e-6, hv = 1e-3;
            dbi_wheel_spec_eval(NULL, &w, s + hs, V, 0, &p);
            dbi_wheel_spec_eval(NULL, &w, s - hs, V, 0, &q);
            assert_close(e.H_s, (p.H - q.H) / (2 * hs), 1e-5 * V);
            assert_close(e.M_s, (p.M - q.M) / (2 * hs), 1e-5 * V);
            dbi_wheel_spec_eval(NULL, &w, s, V + hv, 0, &p);
            dbi_wheel_spec_eval(NULL, &w, s, V - hv, 0, &q);
            assert_close(e.H_t, (p.H - q.H) / (2 * hv), 1e-7);
            assert_close(e.M_t, (p.M - q.M) / (2 * hv), 1e-7);
            assert_close(e.V_t, 1.0, 0.0);
            assert_true(isnan(e.theta_m));
        }
    }
}

/* Every model: the reference pull solves with verified residuals, the
 * eta_T identity holds, the geometry is undefined (NaN, flagged), a curve
 * to the traction limit runs, and an empirical model without a cone index
 * is rejected. */
static void test_models_solve(void **state)
{
    (void)state;
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    drawbar_tractor t;
    drawbar_soil soil;
    drawbar_tractor_preset_get("standard", &t);
    drawbar_soil_preset_get("lete-sand", &soil);
    enum { N = 41 };
    static drawbar_point pts[N];
    for (int m = 0; m < DRAWBAR_WHEEL_NMODELS; m++) {
        t.wheel_model = m;
        drawbar_point p;
        assert_int_equal(drawbar_solve(ws, &t, &soil, &soil, 27.5e3, NULL, &p), 0);
        for (int k = 0; k < 3; k++)
            assert_true(fabs(p.residual[k]) < 1e-10);
        assert_close(p.eta_T, p.eta_T_direct, 1e-9);
        assert_int_equal(p.geometry_defined, m == 0);
        assert_int_equal(isnan(p.z_f) && isnan(p.theta_1r), m != 0);
        assert_true(p.eta_T > 0.3 && p.eta_T < 0.9);
        drawbar_curve_info info;
        assert_int_equal(drawbar_curve(ws, &t, &soil, &soil, N, 0.0, pts, &info), 0);
        for (int k = 1; k < N; k++) {
            for (int q = 0; q < 3; q++)
                assert_true(fabs(pts[k].residual[q]) < 1e-9);
            assert_true(pts[k].s_f > pts[k - 1].s_f);
        }
        /* a warm start from the previous point gives the same point */
        drawbar_point w;
        assert_int_equal(drawbar_solve(ws, &t, &soil, &soil, 27.0e3, &p, &w), 0);
        drawbar_point c;
        assert_int_equal(drawbar_solve(ws, &t, &soil, &soil, 27.0e3, NULL, &c), 0);
        assert_close(w.s_f, c.s_f, 1e-9);
        /* implicit gradient against central differences of re-solved points */
        const char *names[2] = {"K_M", "h"};
        double g[6];
        assert_int_equal(drawbar_gradient(ws, &t, &soil, &soil, &p, 2, names, g), 0);
        for (int k = 0; k < 2; k++) {
            drawbar_tractor tp = t, tm = t;
            double v, h = 1e-5;
            drawbar_tractor_get(&t, names[k], &v);
            drawbar_tractor_set(&tp, names[k], v + h);
            drawbar_tractor_set(&tm, names[k], v - h);
            drawbar_point a, b;
            assert_int_equal(drawbar_solve(ws, &tp, &soil, &soil, 27.5e3, &p, &a), 0);
            assert_int_equal(drawbar_solve(ws, &tm, &soil, &soil, 27.5e3, &p, &b), 0);
            assert_close(g[3 * k], (a.eta_T - b.eta_T) / (2 * h), 1e-5);
        }
    }
    drawbar_soil no_ci = soil;
    no_ci.CI = 0.0;
    t.wheel_model = DRAWBAR_WHEEL_BRIXIUS;
    drawbar_point p;
    assert_int_equal(drawbar_solve(ws, &t, &no_ci, &no_ci, 27.5e3, NULL, &p), DRAWBAR_EINVAL);
    t.wheel_model = 99;
    assert_int_equal(drawbar_tractor_check(&t, NULL), DRAWBAR_EINVAL);
    assert_string_equal(drawbar_wheel_model_name(DRAWBAR_WHEEL_ZOZ), "zoz");
    assert_int_equal(drawbar_wheel_model_index("wismer-luth"), DRAWBAR_WHEEL_WISMER_LUTH);
    assert_int_equal(drawbar_wheel_model_index("nope"), -1);
    drawbar_solver_free(ws);
}

/* Brixius multipass: the rear tyres on the front's ruts see a higher cone
 * index, CI_r = CI (1 + 1.8 exp(-0.11 B_n,f)) with the front's static B_n. */
static void test_brixius_multipass(void **state)
{
    (void)state;
    drawbar_tractor t;
    drawbar_soil soil;
    drawbar_tractor_preset_get("standard", &t);
    drawbar_soil_preset_get("lete-sand", &soil);
    t.wheel_model = DRAWBAR_WHEEL_BRIXIUS;
    wheel_spec w;
    assert_int_equal(dbi_wheel_spec_init(&w, &t, &soil, &soil, 1), 0);
    double d, h, de, df, hf, def;
    dbi_tyre_geometry(&t, 1, &d, &h, &de);
    dbi_tyre_geometry(&t, 0, &df, &hf, &def);
    double Bnf = dbi_tyre_brixius_Bn(soil.CI, t.b_f, df, hf, def, dbi_tyre_static_load(&t, 0));
    double Bnr = dbi_tyre_brixius_Bn(soil.CI * (1.0 + 1.8 * exp(-0.11 * Bnf)), t.b_r, d, h, de,
                                 23000.0);
    assert_close(w.K_N / 23000.0, Bnr, 1e-12 * Bnr);
    /* the standard rear tyre at its static load on LETE sand (CI 600 kPa)
     * has B_n = 40 before the multipass */
    double Bn0 = dbi_tyre_brixius_Bn(soil.CI, t.b_r, d, h, de, dbi_tyre_static_load(&t, 1));
    assert_close(Bn0, 40.0, 0.1);
}

/* Every model runs the default design study (32768 configurations) to
 * completion, every configuration solved and its gradient available. */
static void test_models_default_study(void **state)
{
    (void)state;
    for (int m = 1; m < DRAWBAR_WHEEL_NMODELS; m++) {
        drawbar_study_spec spec;
        drawbar_study_default(&spec);
        spec.tractor.wheel_model = m;
        drawbar_study_result res = {0};
        memset(&res, 0, sizeof res);
        assert_int_equal(drawbar_study_run(&spec, &res, NULL), DRAWBAR_OK);
        printf("study %-12s %zu of %zu solved, %zu gradients, max residual %.1e, %.2f s\n",
               drawbar_wheel_model_name(m), res.n_ok, res.n, res.n_grad_ok,
               res.max_residual, res.sweep_seconds + res.gradient_seconds);
        assert_int_equal(res.n, 32768);
        assert_int_equal(res.n_ok, res.n);
        assert_int_equal(res.n_grad_ok, res.n);
        assert_true(res.max_residual < 1e-9);
        drawbar_study_result_free(&res);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_brixius_closed_form),
        cmocka_unit_test(test_schreiber_coefficients),
        cmocka_unit_test(test_schreiber_near_parabola),
        cmocka_unit_test(test_empirical_derivatives),
        cmocka_unit_test(test_models_solve),
        cmocka_unit_test(test_brixius_multipass),
        cmocka_unit_test(test_models_default_study),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
