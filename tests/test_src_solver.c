/*
 * test_src_solver.c -- the paths of the wheel, the equilibrium, the curve
 * and the gradient that the physics tests do not reach: a skidding wheel
 * whose shear displacement changes sign twice (against an independent
 * quadrature of MODEL.md section 3), cminpack's hybrj against Newton in
 * MFWD and 2WD, an iteration cap equal to the iterations needed, pushes
 * beyond what a skidding tractor can brake, the traction limit of a
 * rear-heavy tractor whose front axle unloads before the tyres' traction
 * peaks, the sweet spot from any sampling of the curve, the wind-up band,
 * and the argument checks of the public calls.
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
#include "internal.h"

#include "test_util.h"

static drawbar_tractor preset_tractor(const char *name)
{
    drawbar_tractor t;
    assert_int_equal(drawbar_tractor_preset_get(name, &t), DRAWBAR_OK);
    return t;
}

static drawbar_soil preset_soil(const char *name)
{
    drawbar_soil s;
    assert_int_equal(drawbar_soil_preset_get(name, &s), DRAWBAR_OK);
    return s;
}

/* The equilibrium (2.1) on the reported axle forces, and (2.8) in MFWD. */
static void assert_equilibrium(const drawbar_tractor *t, const drawbar_point *p, double tol)
{
    assert_true(fabs(p->H_f + p->H_r - p->F_DP) <= tol * t->W);
    assert_true(fabs(p->V_f + p->V_r - t->W) <= tol * t->W);
    if (t->drive == DRAWBAR_DRIVE_MFWD)
        assert_close(p->s_r, (1.0 + t->L) * p->s_f - t->L, 1e-14);
    else
        assert_true(fabs(p->M_f) <= tol * t->W * t->r_f); /* towed front wheels */
    for (int i = 0; i < (t->drive == DRAWBAR_DRIVE_2WD ? 4 : 3); i++)
        assert_true(fabs(p->residual[i]) <= tol);
}

/* ---- one wheel: an independent quadrature of MODEL.md section 3 --------- */

/* sigma, tau at theta; front/rear regions and theta_eq as MODEL.md writes
 * them. */
static void ref_stress(double r, double b, const drawbar_soil *so, double s, double th1,
                       double th, double *sig, double *tau)
{
    double k = so->k_c / b + so->k_phi;
    double thm = (so->c_1 + so->c_2 * fabs(s)) * th1, th2 = so->c_3 * th1;
    double teq = th >= thm ? th : th1 - (th - th2) / (thm - th2) * (th1 - thm);
    double d = cos(teq) - cos(th1);
    *sig = d > 0 ? k * pow(r, so->n) * pow(d, so->n) : 0.0;
    double j = r * ((th1 - th) - (1.0 - s) * (sin(th1) - sin(th)));
    double sg = (j > 0) - (j < 0);
    *tau = (so->c + *sig * tan(so->phi)) * sg * (1.0 - exp(-fabs(j) / so->j_0));
}

/* H, V, M by composite Simpson on [theta_2, theta_m] and [theta_m, theta_1]
 * in v with theta = end +- length v^2 (smooth at the singular ends). */
static void ref_wheel(double r, double b, const drawbar_soil *so, double s, double th1,
                      double out[3])
{
    double thm = (so->c_1 + so->c_2 * fabs(s)) * th1, th2 = so->c_3 * th1;
    const int n = 40000;
    double sum[3] = {0, 0, 0};
    for (int piece = 0; piece < 2; piece++) {
        double len = piece == 0 ? th1 - thm : thm - th2;
        for (int i = 0; i <= n; i++) {
            double v = (double)i / n, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
            double th = piece == 0 ? th1 - len * v * v : th2 + len * v * v;
            double dth = 2.0 * len * v / n / 3.0 * w;
            double sig, tau;
            ref_stress(r, b, so, s, th1, th, &sig, &tau);
            sum[0] += dth * (tau * cos(th) - sig * sin(th));
            sum[1] += dth * (tau * sin(th) + sig * cos(th));
            sum[2] += dth * tau;
        }
    }
    out[0] = b * r * sum[0];
    out[1] = b * r * sum[1];
    out[2] = b * r * r * sum[2];
}

static void test_skidding_wheel(void **state)
{
    (void)state;
    drawbar_soil so = preset_soil("lete-sand");
    drawbar_options o;
    drawbar_options_default(&o);
    o.quad_nodes = 40;
    drawbar_solver *ws = drawbar_solver_alloc(&o);
    assert_non_null(ws);
    /* c_3 = -0.9, s = -0.3, theta_1 = 1.3: j > 0 at theta_2, < 0 at
     * -theta_c, > 0 at theta_c (two sign changes inside the arc); then one
     * sign change; then none (driving wheel) */
    struct {
        double c3, s, th1;
    } cases[] = {{-0.9, -0.3, 1.3}, {-0.125, -0.3, 1.3}, {-0.125, -0.05, 0.4},
                 {-0.9, -0.6, 0.5}, {-0.5, 0.25, 0.6}};
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        drawbar_soil x = so;
        x.c_3 = cases[i].c3;
        drawbar_wheel w;
        assert_int_equal(drawbar_wheel_forces(ws, 0.5, 0.3, &x, cases[i].s, cases[i].th1, &w),
                         DRAWBAR_OK);
        double ref[3];
        ref_wheel(0.5, 0.3, &x, cases[i].s, cases[i].th1, ref);
        double scale = fabs(ref[1]);
        assert_close(w.H, ref[0], 1e-6 * scale);
        assert_close(w.V, ref[1], 1e-6 * scale);
        assert_close(w.M, ref[2], 1e-6 * scale * 0.5);
        assert_close(w.theta_2, cases[i].c3 * cases[i].th1, 1e-15);
        assert_close(w.z, 0.5 * (1.0 - cos(cases[i].th1)), 1e-15);
        /* the derivatives Newton uses are those of the same sum: compare
         * with central differences of the values */
        struct drawbar_solver *sv = ws;
        wheel_eval e, ep, em;
        dbi_wheel_evaluate(sv, 0.5, 0.3, &x, cases[i].s, cases[i].th1, 1, &e);
        double h = 1e-6;
        dbi_wheel_evaluate(sv, 0.5, 0.3, &x, cases[i].s + h, cases[i].th1, 0, &ep);
        dbi_wheel_evaluate(sv, 0.5, 0.3, &x, cases[i].s - h, cases[i].th1, 0, &em);
        assert_close(e.V_s, (ep.V - em.V) / (2 * h), 1e-5 * scale);
        assert_close(e.H_s, (ep.H - em.H) / (2 * h), 1e-5 * scale);
        dbi_wheel_evaluate(sv, 0.5, 0.3, &x, cases[i].s, cases[i].th1 + h, 0, &ep);
        dbi_wheel_evaluate(sv, 0.5, 0.3, &x, cases[i].s, cases[i].th1 - h, 0, &em);
        assert_close(e.V_t, (ep.V - em.V) / (2 * h), 1e-5 * scale);
        assert_close(e.M_t, (ep.M - em.M) / (2 * h), 1e-5 * scale);
    }
    drawbar_solver_free(ws);
}

static void test_wheel_arguments(void **state)
{
    (void)state;
    drawbar_soil so = preset_soil("lete-sand");
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    drawbar_wheel w;
    assert_int_equal(drawbar_wheel_forces(NULL, 0.5, 0.3, &so, 0.1, 0.3, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 0.3, &so, 0.1, 0.3, NULL), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_forces(ws, 0.0, 0.3, &so, 0.1, 0.3, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 10.5, &so, 0.1, 0.3, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 0.3, NULL, 0.1, 0.3, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 0.3, &so, -1.0, 0.3, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 0.3, &so, 1.01, 0.3, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 0.3, &so, 0.1, 0.0, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 0.3, &so, 0.1, WHEEL_THETA_MAX + 1e-9, &w),
                     DRAWBAR_EINVAL);
    drawbar_soil bad = so;
    bad.phi = -0.1;
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 0.3, &bad, 0.1, 0.3, &w), DRAWBAR_EINVAL);
    /* k = k_c / b + k_phi must be positive for the width (k_c < 0 allowed) */
    bad = so;
    bad.k_c = -2.0e6;
    bad.k_phi = 1.0e6;
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 0.3, &bad, 0.1, 0.3, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_forces(ws, 0.5, 4.0, &bad, 0.1, 0.3, &w), DRAWBAR_OK);
    assert_int_equal(drawbar_wheel_solve_load(ws, 0.5, 0.3, &bad, 0.1, 1000.0, &w),
                     DRAWBAR_EINVAL);

    /* a load: V(theta_1) rises, so the entry angle found carries it; a load
     * above what theta_1 = WHEEL_THETA_MAX carries is out of range */
    drawbar_wheel top;
    assert_int_equal(drawbar_wheel_forces(ws, 0.3, 0.2, &so, 0.1, WHEEL_THETA_MAX, &top),
                     DRAWBAR_OK);
    assert_int_equal(drawbar_wheel_solve_load(ws, 0.3, 0.2, &so, 0.1, 1.01 * top.V, &w),
                     DRAWBAR_ERANGE);
    assert_int_equal(drawbar_wheel_solve_load(ws, 0.3, 0.2, &so, 0.1, 0.99 * top.V, &w),
                     DRAWBAR_OK);
    assert_close(w.V, 0.99 * top.V, 1e-12 * top.V);
    assert_true(w.theta_1 < WHEEL_THETA_MAX);
    /* a very light load: a very small entry angle */
    assert_int_equal(drawbar_wheel_solve_load(ws, 0.3, 0.2, &so, 0.1, 1e-6, &w), DRAWBAR_OK);
    assert_close(w.V, 1e-6, 1e-18);
    assert_true(w.theta_1 > 0.0 && w.theta_1 < 1e-3);
    assert_int_equal(drawbar_wheel_solve_load(ws, 0.3, 0.2, &so, 0.1, 0.0, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_solve_load(ws, 0.3, 0.2, &so, 0.1, 2e9, &w), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_wheel_solve_load(NULL, 0.3, 0.2, &so, 0.1, 10.0, &w),
                     DRAWBAR_EINVAL);
    drawbar_solver_free(ws);
}

/* ---- the equilibrium ---------------------------------------------------- */

static void test_hybrj_matches_newton(void **state)
{
    (void)state;
    drawbar_options o;
    drawbar_options_default(&o);
    o.method = DRAWBAR_METHOD_HYBRJ;
    drawbar_solver *wh = drawbar_solver_alloc(&o), *wn = drawbar_solver_alloc(NULL);
    assert_non_null(wh);
    struct {
        const char *t, *s;
        int drive;
    } cases[] = {{"standard", "lete-sand", DRAWBAR_DRIVE_MFWD},
                 {"standard", "lete-sand", DRAWBAR_DRIVE_2WD},
                 {"maxxum-115", "tilled-loam", DRAWBAR_DRIVE_MFWD},
                 {"t7-260", "light-tilled-loam", DRAWBAR_DRIVE_2WD}};
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        drawbar_tractor t = preset_tractor(cases[c].t);
        t.drive = cases[c].drive;
        drawbar_soil s = preset_soil(cases[c].s);
        drawbar_point lim, p, q;
        assert_int_equal(drawbar_traction_limit(wn, &t, &s, &s, &lim), DRAWBAR_OK);
        for (int k = 0; k <= 9; k++) {
            double F = lim.F_DP * k / 10.0;
            assert_int_equal(drawbar_solve(wn, &t, &s, &s, F, NULL, &p), DRAWBAR_OK);
            assert_int_equal(drawbar_solve(wh, &t, &s, &s, F, NULL, &q), DRAWBAR_OK);
            assert_equilibrium(&t, &q, 1e-10);
            /* the same (stable-branch) root */
            assert_close(q.s_f, p.s_f, 1e-9);
            assert_close(q.s_r, p.s_r, 1e-9);
            assert_close(q.theta_1f, p.theta_1f, 1e-9);
            assert_close(q.eta_T, p.eta_T, 1e-9);
        }
        /* above the limit both report it */
        assert_int_equal(drawbar_solve(wh, &t, &s, &s, 1.05 * lim.F_DP, NULL, &q),
                         DRAWBAR_ENOEQUIL);
        assert_close(q.F_DP, lim.F_DP, 1e-6 * lim.F_DP);
    }
    drawbar_solver_free(wh);
    drawbar_solver_free(wn);
}

static void test_iteration_cap(void **state)
{
    (void)state;
    drawbar_tractor t = preset_tractor("standard");
    drawbar_soil s = preset_soil("lete-sand");
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    drawbar_point p, q;
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, 27500.0, NULL, &p), DRAWBAR_OK);
    int n = p.iterations;
    assert_true(n >= 3 && n < 50);
    drawbar_options o;
    drawbar_options_default(&o);
    /* exactly the iterations needed: converged on the last allowed one */
    o.max_iter = n;
    drawbar_solver *w1 = drawbar_solver_alloc(&o);
    assert_int_equal(drawbar_solve(w1, &t, &s, &s, 27500.0, NULL, &q), DRAWBAR_OK);
    assert_int_equal(q.iterations, n);
    assert_memory_equal(&q, &p, sizeof q);
    drawbar_solver_free(w1);
    /* fewer: Newton gives up and the bracketing method finds the same root */
    o.max_iter = n - 1;
    w1 = drawbar_solver_alloc(&o);
    assert_int_equal(drawbar_solve(w1, &t, &s, &s, 27500.0, NULL, &q), DRAWBAR_OK);
    assert_true(q.iterations > n);
    assert_close(q.s_f, p.s_f, 1e-9);
    assert_close(q.eta_T, p.eta_T, 1e-9);
    assert_equilibrium(&t, &q, 1e-10);
    drawbar_solver_free(w1);
    /* one iteration per attempt cannot reach the tolerance from a cold
     * start: no verified solution */
    o.max_iter = 1;
    w1 = drawbar_solver_alloc(&o);
    assert_int_equal(drawbar_solve(w1, &t, &s, &s, 27500.0, NULL, &q), DRAWBAR_ENOCONV);
    drawbar_solver_free(w1);
    drawbar_solver_free(ws);
}

static void test_pushed_tractor(void **state)
{
    (void)state;
    drawbar_tractor t = preset_tractor("standard");
    drawbar_soil s = preset_soil("lete-sand");
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    drawbar_point p;
    /* a moderate push: the wheels skid (negative slips), the equilibrium
     * holds, no drawbar power */
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, -0.3 * t.W, NULL, &p), DRAWBAR_OK);
    assert_true(p.s_r < 0.0 && p.s_f < 0.0);
    assert_equilibrium(&t, &p, 1e-10);
    /* twice the tractor's weight: more than a skidding tractor on sand can
     * brake (tan(phi) < 1): no equilibrium is verified */
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, -2.0 * t.W, NULL, &p), DRAWBAR_ENOCONV);
    drawbar_tractor t2 = t;
    t2.drive = DRAWBAR_DRIVE_2WD;
    assert_int_equal(drawbar_solve(ws, &t2, &s, &s, -2.0 * t.W, NULL, &p), DRAWBAR_ENOCONV);
    drawbar_solver_free(ws);
}

static void test_front_axle_unloads(void **state)
{
    (void)state;
    drawbar_tractor t0 = preset_tractor("maxxum-115");
    drawbar_soil s = preset_soil("untilled-loam");
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    for (int k = 0; k < 3; k++) {
        /* rear-heavy, high hitch: the pull's moment lifts the front axle
         * off the ground before the tyres' traction peaks */
        drawbar_tractor t = t0;
        t.K_M = 0.8;
        t.h = 1.0;
        if (k == 0) {
            t.wheel_model = DRAWBAR_WHEEL_BRIXIUS;
        } else if (k == 1) {
            t.tyre_pressure_front = t.tyre_pressure_rear = 0.8e5; /* flexible tyres */
        } else {
            /* the thesis's rigid wheels, more rear-heavy still */
            t.K_M = 0.9;
            t.h = 1.2;
        }
        drawbar_point lim, p;
        assert_int_equal(drawbar_traction_limit(ws, &t, &s, &s, &lim), DRAWBAR_OK);
        assert_int_equal(drawbar_front_unloaded(&t, &lim), 1);
        /* at the limit the front axle carries (almost) nothing, the rear
         * all of W */
        assert_true(lim.V_f / t.W < 1e-6);
        assert_close(lim.V_r / t.W, 1.0, 1e-6);
        assert_true(lim.s_f < 1.0);
        assert_equilibrium(&t, &lim, 1e-9);
        /* below it a point with a loaded front axle; above it none */
        assert_int_equal(drawbar_solve(ws, &t, &s, &s, 0.98 * lim.F_DP, NULL, &p), DRAWBAR_OK);
        assert_true(p.V_f > 0.0);
        assert_int_equal(drawbar_front_unloaded(&t, &p), 0);
        assert_equilibrium(&t, &p, 1e-10);
        assert_int_equal(drawbar_solve(ws, &t, &s, &s, 1.02 * lim.F_DP, NULL, &p),
                         DRAWBAR_ENOEQUIL);
        assert_close(p.F_DP, lim.F_DP, 1e-6 * lim.F_DP);
        /* past the limit slip the chassis has no equilibrium at all */
        assert_true(drawbar_solve_slip(ws, &t, &s, &s, fmin(1.0, lim.s_f + 0.05), &lim, &p)
                    != DRAWBAR_OK);
    }
    /* a limit set by the tyres, not by lift-off (the thesis's reference) */
    drawbar_tractor ts = preset_tractor("standard");
    drawbar_soil sand = preset_soil("lete-sand");
    drawbar_point ls;
    assert_int_equal(drawbar_traction_limit(ws, &ts, &sand, &sand, &ls), DRAWBAR_OK);
    assert_int_equal(drawbar_front_unloaded(&ts, &ls), 0);
    assert_int_equal(drawbar_front_unloaded(NULL, &ls), 0);
    drawbar_solver_free(ws);
}

static void test_equilibrium_arguments(void **state)
{
    (void)state;
    drawbar_tractor t = preset_tractor("standard");
    drawbar_soil s = preset_soil("lete-sand");
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    drawbar_point p;
    assert_int_equal(drawbar_solve(NULL, &t, &s, &s, 1e4, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, 1e4, NULL, NULL), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve(ws, NULL, &s, &s, 1e4, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve(ws, &t, NULL, &s, 1e4, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, NAN, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, 10.0 * t.W, NULL, &p), DRAWBAR_EINVAL);
    drawbar_soil neg = s;
    neg.k_c = -1e6; /* k_c / b_f + k_phi < 0 for the 0.6 m front tyre */
    neg.k_phi = 1e5;
    assert_int_equal(drawbar_solve(ws, &t, &neg, &s, 1e4, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve(ws, &t, &s, &neg, 1e4, NULL, &p), DRAWBAR_EINVAL);
    /* an empirical tyre model needs a cone index */
    drawbar_tractor e = t;
    e.wheel_model = DRAWBAR_WHEEL_ZOZ;
    drawbar_soil noci = s;
    noci.CI = 0.0;
    assert_int_equal(drawbar_solve(ws, &e, &noci, &noci, 1e4, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve(ws, &e, &s, &s, 1e4, NULL, &p), DRAWBAR_OK);

    /* the imposed-slip problem */
    assert_int_equal(drawbar_solve_slip(ws, &t, &s, &s, 1.01, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve_slip(ws, &t, &s, &s, -0.95, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve_slip(NULL, &t, &s, &s, 0.1, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve_slip(ws, &t, &neg, &s, 0.1, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve_slip(ws, &t, &s, &s, 0.1, NULL, NULL), DRAWBAR_EINVAL);
    /* F(s_f) there is the pull whose equilibrium has that slip */
    drawbar_point q;
    assert_int_equal(drawbar_solve_slip(ws, &t, &s, &s, 0.12, NULL, &p), DRAWBAR_OK);
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, p.F_DP, NULL, &q), DRAWBAR_OK);
    assert_close(q.s_f, 0.12, 1e-9);
    /* a guess with an unusable load coordinate: a cold start instead */
    drawbar_point g = p;
    g.theta_1f = -1.0;
    assert_int_equal(drawbar_solve_slip(ws, &t, &s, &s, 0.12, &g, &q), DRAWBAR_OK);
    assert_close(q.F_DP, p.F_DP, 1e-6);
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, p.F_DP, &g, &q), DRAWBAR_OK);
    assert_close(q.s_f, 0.12, 1e-9);

    assert_int_equal(drawbar_traction_limit(NULL, &t, &s, &s, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_traction_limit(ws, &t, &s, &s, NULL), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_traction_limit(ws, &t, &neg, &neg, &p), DRAWBAR_EINVAL);

    /* the residual of (2.31) at a solved point is below the tolerance and
     * outside the model's domain there is none */
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, 2e4, NULL, &p), DRAWBAR_OK);
    double u[4] = {p.s_f, p.theta_1f, p.theta_1r, p.s_r}, R[4], J[16], RF[4];
    assert_int_equal(dbi_eq_eval(ws, &t, &s, &s, 2e4, u, R, J, RF, NULL, NULL), DRAWBAR_OK);
    for (int i = 0; i < 3; i++)
        assert_true(fabs(R[i]) < 1e-10);
    assert_close(RF[0], -1.0 / t.W, 1e-20); /* dR1/dF = -1/W */
    assert_int_equal(dbi_eq_unknowns(&t), 3);
    double v[4] = {p.s_f, 0.0, p.theta_1r, p.s_r};
    assert_int_equal(dbi_eq_eval(ws, &t, &s, &s, 2e4, v, R, NULL, NULL, NULL, NULL),
                     DRAWBAR_EINVAL);
    v[1] = WHEEL_THETA_MAX + 0.01;
    assert_int_equal(dbi_eq_eval(ws, &t, &s, &s, 2e4, v, R, NULL, NULL, NULL, NULL),
                     DRAWBAR_EINVAL);
    double w[4] = {1.01, p.theta_1f, p.theta_1r, 1.0};
    assert_int_equal(dbi_eq_eval(ws, &t, &s, &s, 2e4, w, R, NULL, NULL, NULL, NULL),
                     DRAWBAR_EINVAL);
    drawbar_tractor t2 = t;
    t2.drive = DRAWBAR_DRIVE_2WD;
    assert_int_equal(dbi_eq_unknowns(&t2), 4);

    /* a very light tractor on a hard soil: tiny entry angles */
    drawbar_tractor light = t;
    light.W = 500.0;
    drawbar_soil hard = s;
    hard.k_phi = 1e10;
    drawbar_point llim;
    assert_int_equal(drawbar_traction_limit(ws, &light, &hard, &hard, &llim), DRAWBAR_OK);
    assert_true(llim.F_DP > 0.0);
    assert_int_equal(drawbar_solve(ws, &light, &hard, &hard, 0.5 * llim.F_DP, NULL, &p),
                     DRAWBAR_OK);
    assert_equilibrium(&light, &p, 1e-10);
    assert_true(p.theta_1f < 0.05 && p.theta_1r < 0.05);
    drawbar_solver_free(ws);
}

/* ---- curve and sweet spot -------------------------------------------------- */

static void test_sweet_spot_any_sampling(void **state)
{
    (void)state;
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    const char *tn[] = {"standard", "maxxum-115"};
    const char *sn[] = {"lete-sand", "tilled-loam"};
    for (int c = 0; c < 2; c++) {
        drawbar_tractor t = preset_tractor(tn[c]);
        drawbar_soil s = preset_soil(sn[c]);
        drawbar_point sw, a, b, pts[5];
        assert_int_equal(drawbar_sweet_spot(ws, &t, &s, &s, &sw), DRAWBAR_OK);
        /* a maximum: d eta_T / dF = 0 there and eta_T lower on both sides */
        assert_true(fabs(sw.deta_T_dF) * sw.F_DP < 1e-6);
        assert_int_equal(drawbar_solve(ws, &t, &s, &s, 0.99 * sw.F_DP, NULL, &a), DRAWBAR_OK);
        assert_int_equal(drawbar_solve(ws, &t, &s, &s, 1.01 * sw.F_DP, NULL, &b), DRAWBAR_OK);
        assert_true(a.eta_T < sw.eta_T && b.eta_T < sw.eta_T);
        /* any sampling of the curve, to the limit or to a pull below the
         * sweet spot, gives the same maximum (drawbar.h: a 1-D maximisation
         * of eta_T over the pull) */
        const double Fmax[] = {0.0, 0.1 * sw.F_DP, 0.7 * sw.F_DP};
        for (int f = 0; f < 3; f++)
            for (int n = 2; n <= 5; n++) {
                drawbar_curve_info info;
                assert_int_equal(drawbar_curve(ws, &t, &s, &s, n, Fmax[f], pts, &info),
                                 DRAWBAR_OK);
                assert_close(info.sweet.eta_T, sw.eta_T, 1e-10);
                assert_close(info.sweet.F_DP, sw.F_DP, 1e-4 * sw.F_DP);
                assert_true(pts[0].F_DP == 0.0);
                if (Fmax[f] > 0.0)
                    assert_true(pts[n - 1].F_DP == Fmax[f]);
                else
                    assert_true(pts[n - 1].F_DP == info.traction_limit);
            }
    }
    drawbar_solver_free(ws);
}

static void test_curve_limits_and_windup(void **state)
{
    (void)state;
    drawbar_tractor t = preset_tractor("standard");
    drawbar_soil s = preset_soil("lete-sand");
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    drawbar_point pts[4], lim, p;
    drawbar_curve_info info;
    assert_int_equal(drawbar_traction_limit(ws, &t, &s, &s, &lim), DRAWBAR_OK);
    /* a curve beyond the traction limit: ENOEQUIL, the limit reported */
    memset(&info, 0, sizeof info);
    assert_int_equal(drawbar_curve(ws, &t, &s, &s, 4, 1.1 * lim.F_DP, pts, &info),
                     DRAWBAR_ENOEQUIL);
    assert_close(info.traction_limit, lim.F_DP, 1e-9 * lim.F_DP);
    assert_int_equal(drawbar_curve(ws, &t, &s, &s, 4, 1.1 * lim.F_DP, pts, NULL),
                     DRAWBAR_ENOEQUIL);
    /* without info: the points only */
    assert_int_equal(drawbar_curve(ws, &t, &s, &s, 4, 0.0, pts, NULL), DRAWBAR_OK);
    assert_true(pts[3].F_DP == lim.F_DP);
    for (int i = 1; i < 3; i++)
        assert_close(pts[i].F_DP, lim.F_DP * i / 3.0, 1e-9 * lim.F_DP);
    assert_int_equal(drawbar_curve(ws, &t, &s, &s, 1, 0.0, pts, &info), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_curve(ws, &t, &s, &s, 4, NAN, pts, &info), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_curve(ws, &t, &s, &s, 4, 0.0, NULL, &info), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_curve(NULL, &t, &s, &s, 4, 0.0, pts, &info), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_sweet_spot(ws, &t, &s, &s, NULL), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_sweet_spot(NULL, &t, &s, &s, &p), DRAWBAR_EINVAL);

    /* wind-up band: s_f > 0 > s_r for 0 < s_f < L / (1 + L) */
    assert_int_equal(drawbar_curve(ws, &t, &s, &s, 3, 0.0, pts, &info), DRAWBAR_OK);
    assert_int_equal(info.has_windup, 1);
    assert_true(info.windup_F_lo < info.windup_F_hi);
    double mid = 0.5 * (info.windup_F_lo + info.windup_F_hi);
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, mid, NULL, &p), DRAWBAR_OK);
    assert_int_equal(p.windup, 1);
    assert_true(p.s_f > 0.0 && p.s_r < 0.0);
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, info.windup_F_hi, NULL, &p), DRAWBAR_OK);
    assert_true(fabs(p.s_r) < 1e-8); /* the upper end: s_r = 0 */
    /* no lead, or no front drive: no wind-up */
    drawbar_tractor u = t;
    u.L = 0.0;
    assert_int_equal(drawbar_curve(ws, &u, &s, &s, 3, 0.0, pts, &info), DRAWBAR_OK);
    assert_int_equal(info.has_windup, 0);
    assert_true(info.windup_F_lo == 0.0 && info.windup_F_hi == 0.0);
    u = t;
    u.drive = DRAWBAR_DRIVE_2WD;
    assert_int_equal(drawbar_curve(ws, &u, &s, &s, 3, 0.0, pts, &info), DRAWBAR_OK);
    assert_int_equal(info.has_windup, 0);
    assert_int_equal(pts[1].windup, 0);
    assert_true(pts[1].K_T == 1.0); /* all the torque at the rear */

    /* the driveline (2.9): speeds from a point; at full slip (the loam's
     * traction limit) the wheels spin and no travel speed can be reached */
    drawbar_engine_point ep;
    assert_int_equal(drawbar_driveline(&t, &pts[1], 200.0, -1.0, &ep), DRAWBAR_OK);
    assert_close(ep.omega_r, 200.0 / t.tau_tr, 1e-12);
    assert_int_equal(drawbar_driveline(&t, &pts[1], -1.0, 2.0, &ep), DRAWBAR_OK);
    assert_close(ep.v, 2.0, 1e-12);
    assert_int_equal(drawbar_driveline(&t, &pts[1], 200.0, 2.0, &ep), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_driveline(&t, &pts[1], -1.0, -1.0, &ep), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_driveline(&t, &pts[1], INFINITY, -1.0, &ep), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_driveline(&t, NULL, 200.0, -1.0, &ep), DRAWBAR_EINVAL);
    u = t;
    u.tau_tr = 0.0;
    assert_int_equal(drawbar_driveline(&u, &pts[1], 200.0, -1.0, &ep), DRAWBAR_EINVAL);
    drawbar_tractor m = preset_tractor("maxxum-115");
    drawbar_soil l = preset_soil("tilled-loam");
    assert_int_equal(drawbar_traction_limit(ws, &m, &l, &l, &lim), DRAWBAR_OK);
    assert_true(lim.s_r >= 1.0); /* the loams: the pull rises up to full slip */
    assert_true(lim.eta_S == 0.0);
    assert_int_equal(drawbar_driveline(&m, &lim, -1.0, 1.0, &ep), DRAWBAR_ERANGE);
    assert_int_equal(drawbar_driveline(&m, &lim, 150.0, -1.0, &ep), DRAWBAR_OK);
    assert_true(ep.v == 0.0 && ep.P_drawbar == 0.0);
    drawbar_solver_free(ws);
}

/* ---- gradient ---------------------------------------------------------------- */

static void test_gradient_paths(void **state)
{
    (void)state;
    drawbar_tractor t = preset_tractor("standard");
    drawbar_soil s = preset_soil("lete-sand");
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    drawbar_point p, z;
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, 27500.0, NULL, &p), DRAWBAR_OK);
    const char *names[] = {"K_M", "W"};
    double d[6];
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, &p, 2, names, d), DRAWBAR_OK);
    assert_int_equal(drawbar_gradient(NULL, &t, &s, &s, &p, 2, names, d), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, NULL, 2, names, d), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, &p, 2, names, NULL), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, &p, -1, names, d), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, &p, 2, NULL, d), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, &p, 0, NULL, d), DRAWBAR_OK);
    const char *unknown[] = {"K_M", "wheelbase"};
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, &p, 2, unknown, d), DRAWBAR_EINVAL);
    const char *null_name[] = {NULL};
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, &p, 1, null_name, d), DRAWBAR_EINVAL);
    drawbar_soil neg = s;
    neg.k_c = -1e6;
    neg.k_phi = 1e5;
    assert_int_equal(drawbar_gradient(ws, &t, &neg, &s, &p, 2, names, d), DRAWBAR_EINVAL);
    /* zero pull: eta_S undefined */
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, 0.0, NULL, &z), DRAWBAR_OK);
    assert_int_equal(z.K_P_defined, 0);
    assert_true(isnan(z.eta_S) && z.eta_T == 0.0);
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, &z, 2, names, d), DRAWBAR_EINVAL);
    /* a point outside the model's domain */
    drawbar_point bad = p;
    bad.theta_1f = 0.0;
    assert_int_equal(drawbar_gradient(ws, &t, &s, &s, &bad, 2, names, d), DRAWBAR_EINVAL);
    /* at the edge of a parameter's range no central difference */
    drawbar_tractor e = t;
    e.eta_tr = 1.0;
    assert_int_equal(drawbar_solve(ws, &e, &s, &s, 27500.0, NULL, &p), DRAWBAR_OK);
    const char *eta[] = {"eta_tr"};
    assert_int_equal(drawbar_gradient(ws, &e, &s, &s, &p, 1, eta, d), DRAWBAR_EINVAL);
    /* away from it: eta_T = eta_tr eta_S eta_M, d eta_T / d eta_tr = eta_S eta_M */
    e.eta_tr = 0.9;
    assert_int_equal(drawbar_solve(ws, &e, &s, &s, 27500.0, NULL, &p), DRAWBAR_OK);
    assert_int_equal(drawbar_gradient(ws, &e, &s, &s, &p, 1, eta, d), DRAWBAR_OK);
    assert_close(d[0], p.eta_S * p.eta_M, 1e-8);
    assert_close(d[1], 0.0, 1e-8);
    assert_close(d[2], 0.0, 1e-8);
    drawbar_solver_free(ws);
}


/* ---- tyre-model inputs ----------------------------------------------------- */

static void test_tyre_model_inputs(void **state)
{
    (void)state;
    drawbar_tractor t = preset_tractor("standard");
    drawbar_soil s = preset_soil("lete-sand");
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    drawbar_point p;
    /* Schreiber's curve kappa = a - b exp(-c s) - d s from its features:
     * kappa(0) = -rho_e, kappa'(0) = slope0, kappa'(sigma_max) = 0,
     * kappa(sigma_max) = kappa_max */
    double k[4];
    const double km = 0.5, sm = 0.2, k0 = 6.0, re = 0.05;
    assert_int_equal(dbi_tyre_schreiber_coefficients(km, sm, k0, re, k), 0);
    assert_close(k[0] - k[1], -re, 1e-12);
    assert_close(k[1] * k[2] - k[3], k0, 1e-9);
    assert_close(k[1] * k[2] * exp(-k[2] * sm) - k[3], 0.0, 1e-9);
    assert_close(k[0] - k[1] * exp(-k[2] * sm) - k[3] * sm, km, 1e-12);
    /* a curve can only peak below its tangent at the origin:
     * (kappa_max + rho_e) / (slope0 sigma_max) < 1/2 */
    assert_int_equal(dbi_tyre_schreiber_coefficients(0.6, 0.2, 6.0, 0.1, k), -1);
    assert_int_equal(dbi_tyre_schreiber_coefficients(-0.2, 0.2, 6.0, 0.1, k), -1);
    assert_int_equal(dbi_tyre_schreiber_coefficients(0.5, 0.0, 6.0, 0.1, k), -1);
    drawbar_tractor ts = t;
    ts.wheel_model = DRAWBAR_WHEEL_SCHREIBER;
    drawbar_soil f = s;
    f.schreiber_kappa_max = km;
    f.schreiber_sigma_max = sm;
    f.schreiber_slope0 = k0;
    f.schreiber_rho_e = re;
    assert_int_equal(drawbar_solve(ws, &ts, &f, &f, 2e4, NULL, &p), DRAWBAR_OK);
    assert_int_equal(p.geometry_defined, 0);
    assert_true(isnan(p.theta_1f) && isnan(p.z_r));
    assert_equilibrium(&ts, &p, 1e-10);
    f.schreiber_kappa_max = 0.7; /* Q = 0.625: no such curve */
    assert_int_equal(drawbar_solve(ws, &ts, &f, &f, 2e4, NULL, &p), DRAWBAR_EINVAL);
    /* derived from the Brixius curve: on a very weak soil (B_n < 1) the
     * Brixius curve has no peak to take the features from */
    drawbar_soil weak = s;
    weak.CI = 5e3;
    assert_int_equal(drawbar_solve(ws, &ts, &weak, &weak, 2e4, NULL, &p), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_solve(ws, &ts, &s, &s, 2e4, NULL, &p), DRAWBAR_OK);
    /* an axle's wheel set up directly: an unknown model, or the Brixius
     * multipass rear wheel without the front soil's cone index */
    wheel_spec w;
    drawbar_tractor tb = t;
    tb.wheel_model = DRAWBAR_WHEEL_NMODELS;
    assert_int_equal(dbi_wheel_spec_init(&w, &tb, &s, &s, 1), DRAWBAR_EINVAL);
    tb.wheel_model = DRAWBAR_WHEEL_BRIXIUS;
    drawbar_soil noci = s;
    noci.CI = 0.0;
    assert_int_equal(dbi_wheel_spec_init(&w, &tb, &s, &noci, 1), DRAWBAR_EINVAL);
    assert_int_equal(dbi_wheel_spec_init(&w, &tb, &s, &s, 1), DRAWBAR_OK);
    /* multipass: the rear tyres run on soil compacted by the front ones,
     * CI_r = CI (1 + 1.8 exp(-0.11 B_n,f)) > CI */
    wheel_spec w0;
    assert_int_equal(dbi_wheel_spec_init(&w0, &tb, &s, NULL, 1), DRAWBAR_OK);
    assert_true(w.K_N > w0.K_N);

    /* the flexible tyre's inputs */
    drawbar_flexible_tyre fi;
    drawbar_tractor tf = t;
    tf.tyre_pressure_rear = 0.8e5;
    assert_int_equal(drawbar_flexible_tyre_info(&tf, &s, 1, &fi), DRAWBAR_OK);
    assert_close(fi.V0, 0.5 * t.W * t.K_M, 1e-9 * t.W); /* static load of one rear wheel */
    assert_int_equal(drawbar_flexible_tyre_info(&tf, &s, 2, &fi), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_flexible_tyre_info(NULL, &s, 1, &fi), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_flexible_tyre_info(&tf, &s, 1, NULL), DRAWBAR_EINVAL);
    drawbar_tractor tbad = tf;
    tbad.B = -1.0;
    assert_int_equal(drawbar_flexible_tyre_info(&tbad, &s, 1, &fi), DRAWBAR_EINVAL);
    drawbar_soil sbad = s;
    sbad.n = 0.0;
    assert_int_equal(drawbar_flexible_tyre_info(&tf, &sbad, 1, &fi), DRAWBAR_EINVAL);
    drawbar_soil neg = s;
    neg.k_c = -1e6; /* k_c / b_r + k_phi < 0 for the 0.75 m rear tyre */
    neg.k_phi = 1e5;
    assert_int_equal(drawbar_flexible_tyre_info(&tf, &neg, 1, &fi), DRAWBAR_EINVAL);
    drawbar_solver_free(ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_skidding_wheel),
        cmocka_unit_test(test_wheel_arguments),
        cmocka_unit_test(test_hybrj_matches_newton),
        cmocka_unit_test(test_iteration_cap),
        cmocka_unit_test(test_pushed_tractor),
        cmocka_unit_test(test_front_axle_unloads),
        cmocka_unit_test(test_equilibrium_arguments),
        cmocka_unit_test(test_sweet_spot_any_sampling),
        cmocka_unit_test(test_curve_limits_and_windup),
        cmocka_unit_test(test_gradient_paths),
        cmocka_unit_test(test_tyre_model_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
