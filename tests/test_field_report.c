/*
 * test_field_report.c -- what src/field_report.c derives from the gears'
 * operating points: the independent residual of a field point (small at a
 * solved point, large at a corrupted one), gears found by name and number,
 * the runner-up and lowest feasible gear, the fuel basis, and the
 * pull-speed chart (higher gears are faster at the same pull; every curve
 * stays below the traction limit).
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

#include "test_util.h"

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

static void test_residual(void **state)
{
    (void)state;
    rig r;
    setup_rig(&r);
    drawbar_field_spec spec;
    memset(&spec, 0, sizeof spec);
    spec.F_DP = 30000.0;
    int modes[2] = {DRAWBAR_FIELD_FULL_THROTTLE, DRAWBAR_FIELD_TRAVEL_SPEED};
    int solved = 0;
    for (int m = 0; m < 2; m++) {
        spec.mode = modes[m];
        spec.v = 6.0 / 3.6;
        drawbar_field_point f;
        int gear = r.g.ngears / 2;
        if (drawbar_field_solve(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, gear, &spec, &f)
            != DRAWBAR_OK)
            continue;
        solved++;
        /* a solved point satisfies (2.9), (2.24) and the engine curve */
        assert_true(drawbar_field_point_residual(&r.t, &r.e, &spec, &f) < 1e-9);
        /* a wrong engine torque is caught */
        drawbar_field_point bad = f;
        bad.engine.M_e *= 1.01;
        assert_true(drawbar_field_point_residual(&r.t, &r.e, &spec, &bad) > 5e-3);
        bad = f;
        bad.engine.v *= 0.98;
        assert_true(drawbar_field_point_residual(&r.t, &r.e, &spec, &bad) > 1e-2);
    }
    assert_true(solved >= 1);
    drawbar_solver_free(r.ws);
}

static void test_gear_find(void **state)
{
    (void)state;
    rig r;
    setup_rig(&r);
    for (int k = 0; k < r.g.ngears; k++) {
        assert_int_equal(drawbar_gearbox_find(&r.g, r.g.name[k]), k);
        char num[16];
        snprintf(num, sizeof num, "%d", k + 1);
        int found = drawbar_gearbox_find(&r.g, num);
        /* a number is the gear of that number unless a gear has that name */
        assert_true(found == k || strcmp(r.g.name[found], num) == 0);
    }
    char over[16];
    snprintf(over, sizeof over, "%d", r.g.ngears + 1);
    assert_int_equal(drawbar_gearbox_find(&r.g, over), -1);
    assert_int_equal(drawbar_gearbox_find(&r.g, "0"), -1);
    assert_int_equal(drawbar_gearbox_find(&r.g, "no such gear"), -1);
    assert_int_equal(drawbar_gearbox_find(NULL, "1"), -1);
    drawbar_solver_free(r.ws);
}

static void test_ranking(void **state)
{
    (void)state;
    drawbar_field_point p[5];
    memset(p, 0, sizeof p);
    double P[5] = {30e3, 50e3, 45e3, 50e3, 10e3};
    for (int k = 0; k < 5; k++) {
        p[k].status = k == 0 ? DRAWBAR_ERANGE : DRAWBAR_OK;
        p[k].engine.P_drawbar = P[k];
    }
    /* the runner-up is never the best, never infeasible, and no feasible
     * gear has more power */
    for (int best = 0; best < 5; best++) {
        int s = drawbar_field_runner_up(p, 5, best);
        assert_true(s != best && s > 0);
        for (int k = 1; k < 5; k++)
            if (k != best)
                assert_true(p[k].engine.P_drawbar <= p[s].engine.P_drawbar);
    }
    assert_int_equal(drawbar_field_runner_up(p, 5, 1), 3); /* the equal one */
    assert_int_equal(drawbar_field_lowest_feasible(p, 5), 1);
    p[1].status = p[2].status = p[3].status = p[4].status = DRAWBAR_ERANGE;
    assert_int_equal(drawbar_field_lowest_feasible(p, 5), -1);
    assert_int_equal(drawbar_field_runner_up(p, 5, 1), -1);

    drawbar_field_point b;
    memset(&b, 0, sizeof b);
    b.fuel_per_area = 2e-6;
    b.fuel_volume_rate = 5e-6;
    b.sfc_drawbar = 9e-8;
    assert_int_equal(drawbar_field_fuel_basis(&b), DRAWBAR_FUEL_PER_AREA);
    b.fuel_per_area = NAN; /* no working width */
    assert_int_equal(drawbar_field_fuel_basis(&b), DRAWBAR_FUEL_PER_DRAWBAR_WORK);
    b.sfc_drawbar = NAN; /* zero pull */
    assert_int_equal(drawbar_field_fuel_basis(&b), DRAWBAR_FUEL_PER_HOUR);
    assert_true(drawbar_field_fuel_figure(&b, DRAWBAR_FUEL_PER_HOUR) == 5e-6);
}

static void test_pull_speed(void **state)
{
    (void)state;
    rig r;
    setup_rig(&r);
    enum { NP = 21 };
    int ng = r.g.ngears;
    double *v = calloc((size_t)ng * NP, sizeof *v);
    double *F = calloc((size_t)ng * NP, sizeof *F);
    size_t *n = calloc((size_t)ng, sizeof *n);
    assert_non_null(v);
    assert_non_null(F);
    assert_non_null(n);
    assert_int_equal(drawbar_field_pull_speed(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, NP,
                                              v, F, n), DRAWBAR_OK);
    drawbar_point lim;
    assert_int_equal(drawbar_traction_limit(r.ws, &r.t, &r.s, &r.s, &lim), DRAWBAR_OK);
    size_t total = 0;
    for (int k = 0; k < ng; k++) {
        assert_true(n[k] <= NP);
        total += n[k];
        for (size_t i = 0; i < n[k]; i++) {
            double vi = v[(size_t)k * NP + i], Fi = F[(size_t)k * NP + i];
            assert_true(vi >= 0.0); /* 0 at full slip */
            assert_true(Fi <= lim.F_DP * (1 + 1e-9));
            if (i > 0) /* more pull, more slip, less speed */
                assert_true(Fi > F[(size_t)k * NP + i - 1]);
        }
        /* a higher gear (smaller ratio) is faster at the same pull */
        if (k > 0 && n[k] > 0 && n[k - 1] > 0 && r.g.tau[k] < r.g.tau[k - 1])
            assert_true(v[(size_t)k * NP] > v[(size_t)(k - 1) * NP]);
    }
    assert_true(total > 0);
    assert_int_equal(drawbar_field_pull_speed(r.ws, &r.t, &r.s, &r.s, &r.e, &r.g, 1,
                                              v, F, n), DRAWBAR_EINVAL);
    free(v);
    free(F);
    free(n);
    drawbar_solver_free(r.ws);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_residual),
        cmocka_unit_test(test_gear_find),
        cmocka_unit_test(test_ranking),
        cmocka_unit_test(test_pull_speed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
