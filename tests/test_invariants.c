/*
 * test_invariants.c -- property test: every operating point the library
 * returns as a success satisfies every physical invariant documented at
 * drawbar_point_check (include/drawbar.h), re-checked here from the
 * point's own numbers and the model's equations, not by the library's
 * check alone.
 *
 * With a fixed seed (splitmix64, below) each sample draws a new tractor, a
 * new soil and a new pull:
 *  - tractors, half of them "plausible" (weight 10 kN - 1.5 MN, wheelbase
 *    1.5-4 m, K_W 0.5-1.1, lead -0.1..0.2), half over the documented
 *    ranges of the parameter table (drawbar_tractor_params: weight 1 kN -
 *    10 MN, wheelbase 0.5-20 m, radii 0.1-5 m, widths 0.05-5 m, K_M, L,
 *    eta_tr, hitch 0 .. 2 r_r), both drive modes (one in four 2WD), every
 *    wheel model (Wong-Reece in half, rigid or flexible tyre; the four
 *    cone-index models in the other half, the soil then given a cone
 *    index);
 *  - soils: a preset perturbed by up to +-30 % per parameter, or a random
 *    soil over plausible ranges (as test_domain.c), one in five with a
 *    different soil under the rear axle;
 *  - pulls uniform in 0 .. 1.2 W, solved from a cold start; one sample in
 *    ten is an imposed-slip solve (drawbar_solve_slip, slip -0.3 .. 1)
 *    instead, one in fifty a traction limit.
 *
 * Every DRAWBAR_OK point, and the limit point of every DRAWBAR_ENOEQUIL,
 * must pass the independent checks (check_point); every DRAWBAR_EPHYS must
 * come with a report naming it and a point the independent checks reject
 * too.  The outcomes are counted per status and printed in one line.  The
 * sample size is $DRAWBAR_INVARIANT_POINTS, by default 100000 (10000 under
 * AddressSanitizer).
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

#include "drawbar.h"
#include "internal.h"

#if defined(__SANITIZE_ADDRESS__)
#define DEFAULT_POINTS 10000L
#else
#define DEFAULT_POINTS 100000L
#endif

/* Tolerances of the independent checks: the balance to 1e-9 W (what
 * MODEL.md asks for; the solver's default tol is 1e-10), identities
 * between reported numbers to 1e-9 relative. */
#define BAL_TOL 1e-9
#define REL_TOL 1e-9

/* ---- splitmix64 ---------------------------------------------------------- */

typedef struct {
    uint64_t s;
} rng;

static uint64_t rng_next(rng *r)
{
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

static double unit(rng *r)
{
    return (double)(rng_next(r) >> 11) * 0x1.0p-53;
}

static double uni(rng *r, double lo, double hi)
{
    return lo + (hi - lo) * unit(r);
}

static double logu(rng *r, double lo, double hi)
{
    return exp(uni(r, log(lo), log(hi)));
}

/* ---- random inputs ------------------------------------------------------- */

static void plausible_tractor(rng *r, drawbar_tractor *t)
{
    t->W = logu(r, 10e3, 1.5e6);
    t->B = uni(r, 1.5, 4.0);
    t->K_M = uni(r, 0.15, 0.9);
    t->r_r = uni(r, 0.4, 1.1);
    t->r_f = uni(r, 0.5, 1.1) * t->r_r;
    t->b_r = uni(r, 0.2, 0.9);
    t->b_f = uni(r, 0.15, 0.8);
    t->h = uni(r, 0.2, 0.9);
    t->L = uni(r, -0.1, 0.2);
    t->eta_tr = uni(r, 0.7, 1.0);
}

/* Over the parameter table's documented ranges (drawbar_tractor_params). */
static void documented_tractor(rng *r, drawbar_tractor *t)
{
    t->W = logu(r, 1e3, 1e7);
    t->B = logu(r, 0.5, 20.0);
    t->K_M = uni(r, 0.01, 0.99);
    t->r_r = logu(r, 0.1, 5.0);
    t->r_f = fmin(5.0, logu(r, 0.1, 5.0));
    t->b_r = logu(r, 0.05, 5.0);
    t->b_f = logu(r, 0.05, 5.0);
    t->h = uni(r, 0.0, 1.999) * t->r_r;
    t->L = uni(r, -0.49, 0.49);
    t->eta_tr = uni(r, 0.05, 1.0);
}

static void random_tractor(rng *r, drawbar_tractor *t)
{
    drawbar_tractor_init(t);
    if (unit(r) < 0.5)
        plausible_tractor(r, t);
    else
        documented_tractor(r, t);
    t->tau_tr = logu(r, 10.0, 300.0);
    t->drive = unit(r) < 0.25 ? DRAWBAR_DRIVE_2WD : DRAWBAR_DRIVE_MFWD;
    if (unit(r) < 0.5) {
        t->wheel_model = DRAWBAR_WHEEL_WONG_REECE;
        if (unit(r) < 0.3) { /* flexible tyres */
            t->tyre_pressure_front = uni(r, 40e3, 300e3);
            t->tyre_pressure_rear = uni(r, 40e3, 300e3);
            t->carcass_stiffness_front = uni(r, 0.0, 60e3);
            t->carcass_stiffness_rear = uni(r, 0.0, 60e3);
        }
    } else {
        t->wheel_model = (enum drawbar_wheel_model)(1 + (int)(unit(r) * 4.0));
    }
}

static double perturb(rng *r, double v)
{
    return v * uni(r, 0.7, 1.3);
}

static void random_soil(rng *r, drawbar_soil *s, const drawbar_soil_preset *ps,
                        size_t np)
{
    if (unit(r) < 0.5) {
        *s = ps[(size_t)(unit(r) * (double)np) % np].soil;
        s->n = fmin(2.5, perturb(r, s->n));
        s->k_c = perturb(r, s->k_c);
        s->k_phi = perturb(r, s->k_phi);
        s->c = perturb(r, s->c);
        s->phi = fmin(1.4, perturb(r, s->phi));
        s->j_0 = fmin(1.0, perturb(r, s->j_0));
        s->c_1 = fmin(0.9, perturb(r, s->c_1));
        s->c_2 = fmin(0.97 - s->c_1, perturb(r, s->c_2));
        if (s->c_2 < 0.0)
            s->c_2 = 0.0;
        s->c_3 = fmax(-1.0, perturb(r, s->c_3));
    } else {
        drawbar_soil_init(s);
        s->n = uni(r, 0.3, 1.6);
        s->k_phi = logu(r, 1e5, 3e7);
        s->k_c = unit(r) < 0.25 ? -uni(r, 0.0, 0.05) * s->k_phi : logu(r, 1e2, 5e6);
        s->c = unit(r) < 0.2 ? 0.0 : uni(r, 0.0, 80e3);
        s->phi = uni(r, 0.15, 0.9);
        s->j_0 = logu(r, 2e-3, 0.15);
        s->c_1 = uni(r, 0.05, 0.6);
        s->c_2 = uni(r, 0.0, fmin(0.5, 0.97 - s->c_1));
        s->c_3 = uni(r, -0.5, 0.0);
    }
    s->CI = logu(r, 100e3, 3e6); /* used by the cone-index models only */
}

/* ---- the independent checks ---------------------------------------------- */

typedef struct {
    const char *what; /* the first invariant that failed, NULL if none */
    double value;
} verdict;

static int fail_v(verdict *v, const char *what, double value)
{
    if (!v->what) {
        v->what = what;
        v->value = value;
    }
    return 0;
}

static int close_to(double a, double b, double rel, double abs_tol)
{
    return fabs(a - b) <= rel * (fabs(a) + fabs(b)) + abs_tol;
}

static int check_finite(const drawbar_point *p, verdict *v)
{
    const double f[] = {p->F_DP, p->F_DP_over_W, p->s_f, p->s_r, p->H_f, p->V_f,
                        p->M_f, p->H_r, p->V_r, p->M_r, p->eta_M, p->eta_T,
                        p->eta_T_direct, p->deta_T_dF};
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (!isfinite(f[i]))
            return fail_v(v, "a field is not finite", f[i]);
    if (p->K_P_defined != (p->F_DP != 0.0))
        return fail_v(v, "K_P_defined != (F_DP != 0)", p->F_DP);
    if (p->K_P_defined && !(isfinite(p->K_P) && isfinite(p->eta_S)))
        return fail_v(v, "K_P or eta_S not finite", p->eta_S);
    if (p->geometry_defined && !(isfinite(p->theta_1f) && isfinite(p->theta_1r)
                                 && isfinite(p->z_f) && isfinite(p->z_r)))
        return fail_v(v, "geometry not finite", p->theta_1f);
    return 1;
}

/* Slips, the lead (2.8), the balance (2.1) from the reported forces, the
 * residual recomputed from the unknowns, and the loads. */
static int check_statics(drawbar_solver *ws, const drawbar_tractor *t,
                         const drawbar_soil *sf, const drawbar_soil *sr,
                         const drawbar_point *p, verdict *v)
{
    int twd = t->drive == DRAWBAR_DRIVE_2WD;
    if (!(p->s_f > -1.0 && p->s_f <= 1.0 && p->s_r > -1.0 && p->s_r <= 1.0))
        return fail_v(v, "slip outside (-1, 1]", p->s_r);
    if (!twd && !close_to(p->s_r, (1.0 + t->L) * p->s_f - t->L, REL_TOL, 1e-13))
        return fail_v(v, "s_r != (1 + L) s_f - L", p->s_r);
    if (p->windup != (!twd && p->s_f > 0.0 && p->s_r < 0.0))
        return fail_v(v, "windup flag != (s_f > 0 > s_r)", p->windup);
    double W = t->W;
    if (!(p->V_f >= -BAL_TOL * W && p->V_r >= -BAL_TOL * W))
        return fail_v(v, "a wheel load is negative", fmin(p->V_f, p->V_r));
    if (!(fabs(p->V_f + p->V_r - W) <= BAL_TOL * W))
        return fail_v(v, "V_f + V_r != W", p->V_f + p->V_r - W);
    if (!(fabs(p->H_f + p->H_r - p->F_DP) <= BAL_TOL * W))
        return fail_v(v, "H_f + H_r != F_DP", p->H_f + p->H_r - p->F_DP);
    double moment = p->V_f * t->B - W * t->B * (1.0 - t->K_M)
                    + p->H_f * (t->r_r - t->r_f) + p->M_f + p->M_r
                    + p->F_DP * (t->h - t->r_r);
    if (!(fabs(moment) <= BAL_TOL * W * t->r_r))
        return fail_v(v, "moment balance (2.1)", moment);
    if (twd && !(fabs(p->M_f) <= BAL_TOL * W * t->r_f))
        return fail_v(v, "towed front wheels carry a torque", p->M_f);
    double u[4], R[4];
    dbi_eq_point_unknowns(t, p, u);
    if (dbi_eq_eval(ws, t, sf, sr, p->F_DP, u, R, NULL, NULL, NULL, NULL))
        return fail_v(v, "unknowns outside the model's domain", p->s_f);
    for (int i = 0; i < dbi_eq_unknowns(t); i++)
        if (!(fabs(R[i]) <= BAL_TOL))
            return fail_v(v, "recomputed residual above 1e-9", R[i]);
    return 1;
}

/* The soil is passive: per axle M / r - H (1 - s) >= 0. */
static int check_energy(const drawbar_tractor *t, const drawbar_point *p, verdict *v)
{
    double Df = p->M_f / t->r_f - p->H_f * (1.0 - p->s_f);
    double Dr = p->M_r / t->r_r - p->H_r * (1.0 - p->s_r);
    if (!(Df >= -BAL_TOL * t->W && Dr >= -BAL_TOL * t->W))
        return fail_v(v, "an axle gives out more power than it takes in", fmin(Df, Dr));
    return 1;
}

/* eta_S (2.29), eta_M (2.29), eta_T (2.23) recomputed from the forces. */
static int check_efficiencies(const drawbar_tractor *t, const drawbar_point *p,
                              verdict *v)
{
    int twd = t->drive == DRAWBAR_DRIVE_2WD;
    double F = p->F_DP, q = 1.0 + t->L;
    if (F == 0.0)
        return p->eta_T == 0.0 ? 1 : fail_v(v, "eta_T != 0 at zero pull", p->eta_T);
    double K_P = p->H_r / F, eta_S, eta_M, Q;
    if (twd) {
        eta_S = 1.0 - p->s_r;
        Q = p->M_r / t->r_r;
        eta_M = F / Q;
    } else {
        eta_S = (p->s_f >= 1.0 && p->s_r >= 1.0)
                    ? 0.0 : (1.0 - p->s_f) * (1.0 - p->s_r)
                                / ((1.0 - p->s_r) - (p->s_f - p->s_r) * K_P);
        Q = p->M_f * q / t->r_f + p->M_r / t->r_r;
        eta_M = (p->H_f * q + p->H_r) / Q;
    }
    if (!close_to(p->eta_S, eta_S, REL_TOL, 1e-12) || !close_to(p->eta_M, eta_M, REL_TOL, 1e-12))
        return fail_v(v, "eta_S or eta_M differ from (2.29)", p->eta_S - eta_S);
    double prod = t->eta_tr * eta_S * eta_M;
    double direct = t->eta_tr * F * (1.0 - p->s_r) / Q;
    double slack = 2.0 * BAL_TOL * t->W / fabs(F);
    if (!close_to(p->eta_T, prod, REL_TOL, 1e-12) || !close_to(p->eta_T, direct, REL_TOL + slack, 1e-12))
        return fail_v(v, "eta_T != eta_tr eta_S eta_M or the driveline form", p->eta_T - prod);
    if (!(F > 0.0))
        return 1;
    if (!(p->eta_T >= 0.0 && p->eta_T <= t->eta_tr * (1.0 + REL_TOL)))
        return fail_v(v, "eta_T outside [0, eta_tr]", p->eta_T);
    if (!(twd ? p->s_r > 0.0 : (p->s_f > 0.0 || p->s_r > 0.0)))
        return fail_v(v, "positive pull with no axle slipping", fmax(p->s_f, p->s_r));
    if (p->H_f * p->s_f >= 0.0 && p->H_r * p->s_r >= 0.0
        && !(eta_S >= 0.0 && eta_S <= 1.0 + REL_TOL && eta_M >= 0.0 && eta_M <= 1.0 + REL_TOL))
        return fail_v(v, "eta_S or eta_M outside [0, 1] with every H s >= 0", eta_S);
    return 1;
}

static verdict check_point(drawbar_solver *ws, const drawbar_tractor *t,
                           const drawbar_soil *sf, const drawbar_soil *sr,
                           const drawbar_point *p)
{
    verdict v = {NULL, 0.0};
    if (check_finite(p, &v) && check_statics(ws, t, sf, sr, p, &v)
        && check_energy(t, p, &v))
        (void)check_efficiencies(t, p, &v);
    return v;
}

/* ---- the run --------------------------------------------------------------- */

typedef struct {
    long status[DRAWBAR_EPHYS + 2]; /* last: undocumented statuses */
    long points, configs, rejected, bad, printed;
    long ephys_unconfirmed;         /* EPHYS the independent checks accept */
    long ephys_why[4];              /* EPHYS by the invariant that fails */
} tally;

/* The invariant behind an EPHYS: 0 slip signs, 1 energy, 2 efficiency
 * ranges, 3 any other. */
static int ephys_class(const char *what)
{
    if (strcmp(what, "positive pull with no axle slipping") == 0)
        return 0;
    if (strcmp(what, "an axle gives out more power than it takes in") == 0)
        return 1;
    if (strncmp(what, "eta_", 4) == 0)
        return 2;
    return 3;
}

static long points_wanted(void)
{
    const char *env = getenv("DRAWBAR_INVARIANT_POINTS");
    if (env && *env) {
        char *end;
        long n = strtol(env, &end, 10);
        if (*end == '\0' && n > 0)
            return n;
    }
    return DEFAULT_POINTS;
}

static void report_bad(tally *ty, const char *what, const verdict *v,
                       const drawbar_tractor *t, const drawbar_point *p, int rc)
{
    ty->bad++;
    if (ty->printed++ >= 10)
        return;
    print_message("status %d: %s (%.17g) at F_DP = %.17g: W=%.17g B=%.17g K_M=%.17g "
                  "r_f=%.17g r_r=%.17g b_f=%.17g b_r=%.17g h=%.17g L=%.17g eta_tr=%.17g "
                  "drive=%d model=%d s_f=%.17g s_r=%.17g (%s)\n",
                  rc, v->what ? v->what : "-", v->value, p->F_DP, t->W, t->B, t->K_M, t->r_f,
                  t->r_r, t->b_f, t->b_r, t->h, t->L, t->eta_tr, t->drive,
                  t->wheel_model, p->s_f, p->s_r, what);
}

/* Solve one sample k and check what comes back. */
static void one_sample(drawbar_solver *ws, rng *r, long k, const drawbar_tractor *t,
                       const drawbar_soil *sf, const drawbar_soil *sr, tally *ty)
{
    drawbar_point p;
    memset(&p, 0, sizeof p);
    int rc;
    if (k % 50 == 49)
        rc = drawbar_traction_limit(ws, t, sf, sr, &p);
    else if (k % 10 == 9)
        rc = drawbar_solve_slip(ws, t, sf, sr, uni(r, -0.3, 1.0), NULL, &p);
    else
        rc = drawbar_solve(ws, t, sf, sr, uni(r, 0.0, 1.2) * t->W, NULL, &p);
    ty->status[rc >= 0 && rc <= DRAWBAR_EPHYS ? rc : DRAWBAR_EPHYS + 1]++;
    if (rc == DRAWBAR_OK || rc == DRAWBAR_ENOEQUIL) {
        verdict v = check_point(ws, t, sf, sr, &p);
        drawbar_error e;
        if (v.what)
            report_bad(ty, "a returned point fails an invariant", &v, t, &p, rc);
        else if (drawbar_point_check(t, &p, 1e-10, &e) != DRAWBAR_OK)
            report_bad(ty, e.message, &v, t, &p, rc);
    } else if (rc == DRAWBAR_EPHYS) {
        const drawbar_error *e = drawbar_solver_error(ws);
        verdict v = check_point(ws, t, sf, sr, &p);
        if (e->status != DRAWBAR_EPHYS || !e->message[0] || !e->key[0])
            report_bad(ty, "EPHYS without a report", &v, t, &p, rc);
        if (!v.what) {
            ty->ephys_unconfirmed++;
            if (ty->printed++ < 10)
                print_message("EPHYS the independent checks accept: %s\n", e->message);
        } else {
            ty->ephys_why[ephys_class(v.what)]++;
        }
    } else if (rc > DRAWBAR_EPHYS || rc < 0) {
        verdict v = {"undocumented status", rc};
        report_bad(ty, "undocumented status", &v, t, &p, rc);
    }
}

static void test_every_success_is_physical(void **state)
{
    (void)state;
    long wanted = points_wanted();
    size_t np;
    const drawbar_soil_preset *ps = drawbar_soil_presets(&np);
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    assert_non_null(ws);
    rng r = {0x12d2b1e5u}; /* fixed seed: the same samples in every run */
    tally ty;
    memset(&ty, 0, sizeof ty);
    while (ty.points < wanted) {
        drawbar_tractor t;
        drawbar_soil sf, sr;
        random_tractor(&r, &t);
        random_soil(&r, &sf, ps, np);
        sr = sf;
        if (unit(&r) < 0.2)
            random_soil(&r, &sr, ps, np);
        ty.configs++;
        if (drawbar_tractor_check(&t, NULL) || drawbar_soil_check(&sf, NULL)
            || drawbar_soil_check(&sr, NULL)) {
            ty.rejected++; /* outside the library's ranges: drawn again */
            continue;
        }
        one_sample(ws, &r, ty.points, &t, &sf, &sr, &ty);
        ty.points++;
    }
    drawbar_solver_free(ws);
    print_message("invariants: %ld samples (%ld draws outside the ranges redrawn): "
                  "OK %ld, EINVAL %ld, ENOEQUIL %ld, ENOCONV %ld, ERANGE %ld, "
                  "EPHYS %ld (no axle slipping %ld, energy %ld, efficiency "
                  "ranges %ld, other %ld; %ld not confirmed by the independent "
                  "checks), other %ld; failing a check: %ld\n",
                  ty.points, ty.rejected, ty.status[DRAWBAR_OK],
                  ty.status[DRAWBAR_EINVAL], ty.status[DRAWBAR_ENOEQUIL],
                  ty.status[DRAWBAR_ENOCONV], ty.status[DRAWBAR_ERANGE],
                  ty.status[DRAWBAR_EPHYS], ty.ephys_why[0], ty.ephys_why[1],
                  ty.ephys_why[2], ty.ephys_why[3], ty.ephys_unconfirmed,
                  ty.status[DRAWBAR_EPHYS + 1] + ty.status[DRAWBAR_ENOMEM]
                      + ty.status[DRAWBAR_EUNKNOWN], ty.bad);
    assert_int_equal(ty.points, wanted);
    assert_true(ty.status[DRAWBAR_OK] > wanted / 10);
    assert_int_equal(ty.bad, 0);
    assert_int_equal(ty.ephys_unconfirmed, 0);
}

/* drawbar_point_check on a good point and on points broken one invariant
 * at a time: each is named by its key. */
static void expect_ephys(const drawbar_tractor *t, const drawbar_point *p,
                         const char *key)
{
    drawbar_error e;
    assert_int_equal(drawbar_point_check(t, p, 1e-10, &e), DRAWBAR_EPHYS);
    assert_int_equal(e.status, DRAWBAR_EPHYS);
    assert_string_equal(e.key, key);
    assert_true(e.message[0] != '\0');
}

static void test_point_check(void **state)
{
    (void)state;
    drawbar_tractor t;
    drawbar_soil s;
    drawbar_point p, q;
    drawbar_error e;
    assert_int_equal(drawbar_tractor_preset_get("standard", &t), DRAWBAR_OK);
    assert_int_equal(drawbar_soil_preset_get("lete-sand", &s), DRAWBAR_OK);
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    assert_non_null(ws);
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, 27.5e3, NULL, &p), DRAWBAR_OK);
    assert_int_equal(drawbar_point_check(&t, &p, 1e-10, &e), DRAWBAR_OK);
    assert_int_equal(e.status, DRAWBAR_OK);
    assert_null(check_point(ws, &t, &s, &s, &p).what);
    q = p; q.eta_M = NAN;
    expect_ephys(&t, &q, "eta_M");
    q = p; q.s_f = -1.5;
    expect_ephys(&t, &q, "s_f");
    q = p; q.s_r += 1e-3; /* off the lead relation (2.8) */
    expect_ephys(&t, &q, "s_r");
    q = p; q.V_r = -1.0; q.V_f = t.W + 1.0;
    expect_ephys(&t, &q, "V_r");
    q = p; q.V_f += 1.0; /* the loads no longer add up to W */
    expect_ephys(&t, &q, "V_f");
    q = p; q.M_r *= 0.1; /* the rear axle would give out more than it takes */
    expect_ephys(&t, &q, "M_r");
    q = p; q.eta_T *= 1.01; /* no longer eta_tr eta_S eta_M */
    expect_ephys(&t, &q, "eta_T");
    assert_int_equal(drawbar_point_check(NULL, &p, 1e-10, &e), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_point_check(&t, NULL, 1e-10, &e), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_point_check(&t, &p, 0.0, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "tol");
    assert_int_equal(drawbar_point_check(&t, &p, 1e-10, NULL), DRAWBAR_OK);
    /* the example: 127 t at 0.167 W, both slips negative */
    t.W = 1.24924e6;
    assert_int_equal(drawbar_solve(ws, &t, &s, &s, 0.167 * t.W, NULL, &p), DRAWBAR_EPHYS);
    const drawbar_error *se = drawbar_solver_error(ws);
    assert_int_equal(se->status, DRAWBAR_EPHYS);
    assert_string_equal(se->key, "F_DP");
    assert_non_null(strstr(se->message, "no axle slipping"));
    assert_true(p.s_f < 0.0 && p.s_r < 0.0 && p.eta_S > 1.0);
    expect_ephys(&t, &p, "F_DP");
    assert_string_equal(check_point(ws, &t, &s, &s, &p).what,
                        "positive pull with no axle slipping");
    drawbar_solver_free(ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_point_check),
        cmocka_unit_test(test_every_success_is_physical),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
