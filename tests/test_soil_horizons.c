/*
 * test_soil_horizons.c -- the soil's strength per horizon (src/
 * soil_horizons.c, doc/model.md section 16): which horizon holds a depth
 * (a depth on a boundary belongs to the horizon above; below the last
 * bottom the strength is not known), the text form read and written back
 * bit for bit, every parse error naming its bad part, the estimated
 * horizons against Saffih-Hdadi et al. (2009) by hand, and the compaction
 * risk (S.9) per depth against each depth's own strength.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "drawbar.h"
#include "drawbar_io.h"
#include "test_util.h"

/* text parsed; the call must succeed. */
static drawbar_soil_strength parsed(const char *text)
{
    drawbar_soil_strength s;
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (drawbar_soil_strength_parse(text, &s, &e) != DRAWBAR_OK)
        fail_msg("'%s': %s", text, e.message);
    return s;
}

/* Bit for bit the same horizons. */
static int same(const drawbar_soil_strength *a, const drawbar_soil_strength *b)
{
    if (a->n != b->n)
        return 0;
    for (int i = 0; i < a->n; i++) {
        const drawbar_horizon *x = &a->h[i], *y = &b->h[i];
        if (memcmp(&x->bottom, &y->bottom, sizeof x->bottom)
            || memcmp(&x->sigma_pc, &y->sigma_pc, sizeof x->sigma_pc)
            || x->texture != y->texture
            || memcmp(&x->rho_d, &y->rho_d, sizeof x->rho_d)
            || memcmp(&x->w, &y->w, sizeof x->w))
            return 0;
    }
    return 1;
}

/* Horizons 40 kPa to 0.3 m, 60 kPa to 0.6 m, 90 kPa below: a depth on a
 * boundary is the horizon above's, just below it the next one's. */
static void test_boundaries(void **state)
{
    (void)state;
    drawbar_soil_strength s = parsed("0.3m:40kPa, 0.6m:60kPa, 90kPa");
    assert_int_equal(s.n, 3);
    static const struct { double z; int i; double pc; } rows[] = {
        {0.01, 0, 40e3},  {0.3, 0, 40e3},   {0.3000001, 1, 60e3},
        {0.2 + 0.1, 0, 40e3}, /* 0.30000000000000004: on the boundary */
        {0.3 + 0.9e-9, 0, 40e3}, {0.3 + 1.1e-9, 1, 60e3}, /* the 1 nm */
        {0.45, 1, 60e3},  {0.6, 1, 60e3},   {0.6000001, 2, 90e3},
        {2.0, 2, 90e3},   {1000.0, 2, 90e3}, /* the last has no bottom */
    };
    for (size_t k = 0; k < sizeof rows / sizeof rows[0]; k++) {
        double pc = -1.0;
        assert_int_equal(drawbar_soil_strength_horizon(&s, rows[k].z), rows[k].i);
        assert_int_equal(drawbar_soil_strength_at(&s, rows[k].z, &pc, NULL),
                         DRAWBAR_OK);
        assert_true(pc == rows[k].pc);
    }
    /* no depth at or above the surface, no NaN, no strength without
     * horizons */
    assert_int_equal(drawbar_soil_strength_horizon(&s, 0.0), -1);
    assert_int_equal(drawbar_soil_strength_horizon(&s, -0.1), -1);
    assert_int_equal(drawbar_soil_strength_horizon(&s, NAN), -1);
    drawbar_soil_strength none;
    drawbar_soil_strength_init(&none);
    assert_int_equal(drawbar_soil_strength_horizon(&none, 0.5), -1);
    assert_int_equal(drawbar_soil_strength_horizon(NULL, 0.5), -1);
    drawbar_error e = DRAWBAR_ERROR_INIT;
    double pc = -1.0;
    assert_int_equal(drawbar_soil_strength_at(&s, 0.0, &pc, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "z");
    assert_true(pc == -1.0);
}

/* The last horizon with a bottom: its bottom still belongs to it, a depth
 * below is refused by name (z), and the risk leaves ratio untouched. */
static void test_below_last(void **state)
{
    (void)state;
    drawbar_soil_strength s = parsed("0.3m:40kPa,0.8m:90kPa");
    double pc = -1.0;
    assert_int_equal(drawbar_soil_strength_at(&s, 0.8, &pc, NULL), DRAWBAR_OK);
    assert_true(pc == 90e3);
    assert_int_equal(drawbar_soil_strength_horizon(&s, 0.81), -1);
    drawbar_error e = DRAWBAR_ERROR_INIT;
    pc = -1.0;
    assert_int_equal(drawbar_soil_strength_at(&s, 0.81, &pc, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "z");
    assert_non_null(strstr(e.message, "below the last horizon's bottom 0.8 m"));
    assert_true(pc == -1.0);
    double z[3] = {0.2, 0.5, 0.9}, sz[3] = {1e5, 1e5, 1e5}, r[3] = {7, 7, 7};
    e = (drawbar_error)DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_compaction_risk(&s, z, sz, 3, r, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "z");
    assert_true(r[0] == 7 && r[1] == 7 && r[2] == 7);
    /* the advice's limit at 0.5 m is fine, at 1 m refused */
    drawbar_stress_limit lim;
    drawbar_stress_limit_default(&lim);
    assert_int_equal(drawbar_stress_limit_from_strength(&lim, &s, NULL), DRAWBAR_OK);
    assert_true(lim.sigma_max == 90e3);
    lim.z = 1.0;
    lim.sigma_max = 5.0;
    assert_int_equal(drawbar_stress_limit_from_strength(&lim, &s, NULL),
                     DRAWBAR_EINVAL);
    assert_true(lim.sigma_max == 5.0);
}

/* Parse, format, parse: the same horizons bit for bit, and the text of the
 * second format the same as the first's; where the digits are plain the
 * text is the shortest one, class names with '-'. */
static void test_round_trip(void **state)
{
    (void)state;
    static const struct { const char *in, *out; } specs[] = {
        {"40kPa", "40kPa"},
        {" 0.3m : 40kPa , 90kPa ", "0.3m:40kPa,90kPa"},
        {"0.25m:medium:1.4g/cm3:20%, 0.5m:60kPa, fine:1.5g/cm3:15%",
         "0.25m:medium:1.4g/cm3:20%,0.5m:60kPa,fine:1.5g/cm3:15%"},
        {"0.3m:40kPa,0.6m:Very Fine:1.45g/cm3:30%,medium_fine:1.3g/cm3:15%",
         "0.3m:40kPa,0.6m:very-fine:1.45g/cm3:30%,medium-fine:1.3g/cm3:15%"},
        {"0.2:35000,1.0:coarse:1500:0.1", "0.2m:35kPa,1m:coarse:1.5g/cm3:10%"},
        {"300mm:0.4bar, 0.65m:0.8bar, 1.2m:123.456789kPa", NULL},
        {"0.1m:10kPa,0.2m:20kPa,0.3m:30kPa,0.4m:40kPa,0.5m:50kPa,0.6m:60kPa,"
         "0.7m:70kPa,80kPa", NULL}, /* DRAWBAR_HORIZONS_MAX */
        /* no kPa text of 6.2e-61 Pa reads back (6.2000000000000005e-64 kPa
         * times 1e3 is not it): the SI unit (a fuzz find) */
        {"62e-62", "6.2e-61Pa"},
    };
    for (size_t k = 0; k < sizeof specs / sizeof specs[0]; k++) {
        drawbar_soil_strength a = parsed(specs[k].in), b;
        char t1[DRAWBAR_SOIL_STRENGTH_TEXT_MAX], t2[DRAWBAR_SOIL_STRENGTH_TEXT_MAX];
        int n1 = drawbar_soil_strength_format(&a, t1, sizeof t1);
        assert_true(n1 > 0 && (size_t)n1 == strlen(t1));
        if (specs[k].out)
            assert_string_equal(t1, specs[k].out);
        b = parsed(t1);
        if (!same(&a, &b))
            fail_msg("'%s' -> '%s' reads back other values", specs[k].in, t1);
        assert_int_equal(drawbar_soil_strength_format(&b, t2, sizeof t2), n1);
        assert_string_equal(t1, t2);
        /* too small a buffer: -1 and "" */
        char small[8];
        assert_int_equal(drawbar_soil_strength_format(&a, small, (size_t)n1 < 8
                                                                 ? (size_t)n1
                                                                 : 8), -1);
        assert_string_equal(small, "");
        assert_int_equal(drawbar_soil_strength_format(&a, small, 0), -1);
        assert_int_equal(drawbar_soil_strength_format(&a, NULL, 8), -1);
    }
    drawbar_soil_strength none;
    drawbar_soil_strength_init(&none);
    char t[64] = "x";
    assert_int_equal(drawbar_soil_strength_format(&none, t, sizeof t), -1);
    assert_string_equal(t, "");
}

/* text refused: EINVAL, err->value the bad part, the message naming the
 * horizon and saying piece; *s untouched. */
static void refused(const char *text, const char *value, const char *piece)
{
    drawbar_soil_strength s;
    s.n = -7;
    drawbar_error e = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_soil_strength_parse(text, &s, &e), DRAWBAR_EINVAL);
    assert_int_equal(e.status, DRAWBAR_EINVAL);
    assert_int_equal(s.n, -7);
    if (strcmp(e.value, value))
        fail_msg("'%s': value '%s', expected '%s' (%s)", text, e.value, value,
                 e.message);
    if (!strstr(e.message, piece))
        fail_msg("'%s': '%s' lacks '%s'", text, e.message, piece);
}

static void test_parse_errors(void **state)
{
    (void)state;
    refused("", "", "horizon 1 is empty");
    refused("0.3m:40kPa,,90kPa", "0.3m:40kPa,,90kPa", "horizon 2 is empty");
    refused("0.3m:40kPa,", "0.3m:40kPa,", "horizon 2 is empty");
    refused("40kPa,90kPa", "40kPa", "horizon 1 ('40kPa'): no BOTTOM");
    refused("fine:1.5g/cm3:15%,90kPa", "fine:1.5g/cm3:15%", "no BOTTOM");
    refused("0.3x:40kPa", "0.3x", "horizon 1 ('0.3x:40kPa'): bottom '0.3x'");
    refused("0m:40kPa", "0m", "bottom: allowed (0, 10] m");
    refused("-0.2m:40kPa", "-0.2m", "allowed (0, 10] m");
    refused("20m:40kPa", "20m", "allowed (0, 10] m");
    refused("0.3m:40kPa,0.2m:60kPa,90kPa", "0.2m",
            "horizon 2 ('0.2m:60kPa'): bottom: '0.2' m is out of range: "
            "allowed (0.3, 10] m");
    refused("0.3m:40kPa,0.3m:60kPa", "0.3m", "allowed (0.3, 10] m");
    refused("0.3m:0kPa", "0kPa", "sigma_pc: '0' Pa is out of range: allowed (0,");
    refused("0.3m:-40kPa", "-40kPa", "allowed (0, 1e+07] Pa");
    refused("0.3m:40kg", "40kg", "strength '40kg'");
    refused("loam:1.4g/cm3:20%", "loam", "horizon 1 ('loam:1.4g/cm3:20%'): "
            "texture class");
    refused("0.3m:fine:1.8g/cm3:20%", "1.8g/cm3",
            "bulk_density: '1800' kg/m^3 is out of range: allowed [1100, 1700]");
    refused("fine:1.5g/cm3:50%", "50%", "water_content: '0.5' is out of range");
    refused("fine:1.5g/cm3:20kg", "20kg", "water content '20kg'");
    refused("fine:1.5kg:20%", "1.5kg", "bulk density '1.5kg'");
    /* fine 1.20 g/cm3, 35 %: 4.19 + 243.048 - 382.2 = -134.962 kPa */
    refused("fine:1.2g/cm3:35%", "1.2g/cm3", "no positive precompression");
    refused("0.1m:1:2:3:4", "0.1m:1:2:3:4", "more than 4 fields");
    refused("0.3m::40kPa", "0.3m::40kPa", "an empty or too long field");
    refused("0.1m:1kPa,0.2m:1kPa,0.3m:1kPa,0.4m:1kPa,0.5m:1kPa,0.6m:1kPa,"
            "0.7m:1kPa,0.8m:1kPa,1kPa", "1kPa", "horizon 9 ('1kPa'): more than 8");
    drawbar_error e = DRAWBAR_ERROR_INIT;
    drawbar_soil_strength s;
    assert_int_equal(drawbar_soil_strength_parse(NULL, &s, &e), DRAWBAR_EINVAL);
    assert_int_equal(drawbar_soil_strength_parse("40kPa", NULL, &e), DRAWBAR_EINVAL);
}

/* The estimated horizons by hand, Saffih-Hdadi et al. (2009) (S.11)-(S.14)
 * (kPa, BD in g/cm3, w in %):
 *   medium 1.40:          -136 + 155 * 1.4            = 81.0
 *   fine 1.50, w 15:      4.19 + 202.54 * 1.5 - 10.92 * 15
 *                       = 4.19 + 303.81 - 163.8       = 144.2
 *   coarse 1.50, w 10:    -220 + 191 * 1.5 + 2.77 * 10
 *                       = -220 + 286.5 + 27.7         = 94.2 */
static void test_estimates(void **state)
{
    (void)state;
    drawbar_soil_strength s =
        parsed("0.3m:medium:1.40g/cm3:20%, 0.6m:fine:1.5g/cm3:15%, "
               "coarse:1500kg/m3:0.10");
    assert_int_equal(s.n, 3);
    assert_close(s.h[0].sigma_pc, 81.0e3, 1e-9);
    assert_close(s.h[1].sigma_pc, 144.2e3, 1e-9);
    assert_close(s.h[2].sigma_pc, 94.2e3, 1e-9);
    assert_int_equal(s.h[0].texture, DRAWBAR_TEXTURE_EU_MEDIUM);
    assert_int_equal(s.h[1].texture, DRAWBAR_TEXTURE_EU_FINE);
    assert_int_equal(s.h[2].texture, DRAWBAR_TEXTURE_EU_COARSE);
    assert_true(s.h[1].rho_d == 1500.0 && s.h[1].w == 0.15);
    assert_true(s.h[0].bottom == 0.3 && s.h[1].bottom == 0.6 && s.h[2].bottom == 0.0);
    /* the same by the call */
    drawbar_soil_strength t;
    drawbar_soil_strength_init(&t);
    assert_int_equal(drawbar_soil_strength_add_estimate(&t, 0.0,
                         DRAWBAR_TEXTURE_EU_MEDIUM, 1400.0, 0.20, NULL), DRAWBAR_OK);
    assert_close(t.h[0].sigma_pc, 81.0e3, 1e-9);
    assert_int_equal(drawbar_soil_strength_check(&t, NULL), DRAWBAR_OK);
    /* an estimate outside the domain: the relation's key, s unchanged */
    drawbar_error e = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_soil_strength_add_estimate(&t, 0.0,
                         DRAWBAR_TEXTURE_EU_FINE, 2000.0, 0.2, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "bulk_density");
    assert_int_equal(t.n, 1);
}

/* drawbar_soil_strength_add's rules, each by its key; s unchanged. */
static void test_add_errors(void **state)
{
    (void)state;
    drawbar_soil_strength s;
    drawbar_soil_strength_init(&s);
    drawbar_error e = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_soil_strength_check(&s, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "horizons");
    assert_int_equal(drawbar_soil_strength_add(&s, 0.4, 50e3, NULL), DRAWBAR_OK);
    assert_int_equal(drawbar_soil_strength_add(&s, 0.4, 60e3, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "bottom");
    assert_non_null(strstr(e.message, "allowed (0.4, 10] m"));
    assert_int_equal(drawbar_soil_strength_add(&s, 0.5, NAN, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "sigma_pc");
    assert_int_equal(drawbar_soil_strength_add(&s, 0.5, 2e7, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "sigma_pc");
    assert_int_equal(s.n, 1);
    assert_int_equal(drawbar_soil_strength_add(&s, 0.0, 90e3, NULL), DRAWBAR_OK);
    /* below a horizon without end: nothing */
    assert_int_equal(drawbar_soil_strength_add(&s, 0.0, 90e3, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "bottom");
    assert_non_null(strstr(e.message, "only the last horizon"));
    assert_int_equal(s.n, 2);
    /* DRAWBAR_HORIZONS_MAX, then no more */
    drawbar_soil_strength_init(&s);
    for (int i = 0; i < DRAWBAR_HORIZONS_MAX; i++)
        assert_int_equal(drawbar_soil_strength_add(&s, 0.1 * (i + 1), 1e3, NULL),
                         DRAWBAR_OK);
    assert_int_equal(drawbar_soil_strength_add(&s, 5.0, 1e3, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "horizons");
    /* a struct filled by hand, checked */
    s.n = 2;
    s.h[1].bottom = 0.05; /* above h[0]'s 0.1 */
    assert_int_equal(drawbar_soil_strength_check(&s, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "bottom");
    s.h[1].bottom = 0.2;
    s.h[1].texture = 9;
    assert_int_equal(drawbar_soil_strength_check(&s, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.key, "texture");
    assert_int_equal(drawbar_soil_strength_add(NULL, 0.0, 1e3, &e), DRAWBAR_EINVAL);
}

/* One horizon without end: the risk is sigma / S at every depth, as
 * drawbar_compaction_profile's ratio; two horizons, each depth its own:
 * 40 kPa down to 0.4 m, 120 kPa below, stresses 100, 80, 60, 50, 40 kPa
 * at 0.2 .. 0.6 m:
 *   0.2 m: 100 / 40 = 2.5      0.3 m: 80 / 40 = 2.0
 *   0.4 m (the boundary, the topsoil's): 60 / 40 = 1.5
 *   0.5 m: 50 / 120 = 0.41667  0.6 m: 40 / 120 = 0.33333 */
static void test_risk(void **state)
{
    (void)state;
    double z[5] = {0.2, 0.3, 0.4, 0.5, 0.6};
    double sz[5] = {100e3, 80e3, 60e3, 50e3, 40e3}, r[5];
    drawbar_soil_strength one = parsed("80kPa");
    assert_int_equal(drawbar_compaction_risk(&one, z, sz, 5, r, NULL), DRAWBAR_OK);
    for (int i = 0; i < 5; i++)
        assert_true(r[i] == sz[i] / 80e3);
    drawbar_soil_strength two = parsed("0.4m:40kPa, 120kPa");
    assert_int_equal(drawbar_compaction_risk(&two, z, sz, 5, r, NULL), DRAWBAR_OK);
    const double want[5] = {2.5, 2.0, 1.5, 50.0 / 120.0, 40.0 / 120.0};
    for (int i = 0; i < 5; i++)
        assert_close(r[i], want[i], 1e-15);
    /* no strength: NAN; nz 0 fine; NULL refused */
    assert_int_equal(drawbar_compaction_risk(NULL, z, sz, 5, r, NULL), DRAWBAR_OK);
    for (int i = 0; i < 5; i++)
        assert_true(isnan(r[i]));
    assert_int_equal(drawbar_compaction_risk(&two, NULL, NULL, 0, NULL, NULL),
                     DRAWBAR_OK);
    assert_int_equal(drawbar_compaction_risk(&two, z, NULL, 5, r, NULL),
                     DRAWBAR_EINVAL);

    /* drawbar_compaction_profile's ratio is the one-horizon risk, bit for
     * bit, on a real tyre's stresses (a 650/65R38 rear tyre, 30 kN,
     * 1.2 bar, recommended 1.2 bar) */
    drawbar_contact_input in = {30e3, 1.2e5, 1.2e5, 0.65, 1.85};
    drawbar_contact c;
    assert_int_equal(drawbar_contact_keller(&in, &c, NULL), DRAWBAR_OK);
    double s[5], q[5], rr[5];
    assert_int_equal(drawbar_compaction_profile(&c, 4.5, 80e3, z, 5, 48, s, q,
                                                NULL), DRAWBAR_OK);
    assert_int_equal(drawbar_compaction_risk(&one, z, s, 5, rr, NULL), DRAWBAR_OK);
    assert_memory_equal(q, rr, sizeof q);
    /* and with two horizons: the stresses of the profile, each depth its
     * own strength (the profile with sigma_pc 0 gives the stresses) */
    assert_int_equal(drawbar_compaction_profile(&c, 4.5, 0.0, z, 5, 48, s, q,
                                                NULL), DRAWBAR_OK);
    assert_true(isnan(q[0]));
    assert_int_equal(drawbar_compaction_risk(&two, z, s, 5, rr, NULL), DRAWBAR_OK);
    for (int i = 0; i < 5; i++)
        assert_true(rr[i] == s[i] / (z[i] <= 0.4 ? 40e3 : 120e3));
}

/* The advice's limit: the strength at the limit's depth. */
static void test_limit(void **state)
{
    (void)state;
    drawbar_soil_strength s = parsed("0.3m:40kPa,0.6m:70kPa,110kPa");
    drawbar_stress_limit lim;
    drawbar_stress_limit_default(&lim); /* z = 0.5 m */
    assert_int_equal(drawbar_stress_limit_from_strength(&lim, &s, NULL), DRAWBAR_OK);
    assert_true(lim.sigma_max == 70e3);
    lim.z = 0.6; /* the boundary: the horizon above */
    assert_int_equal(drawbar_stress_limit_from_strength(&lim, &s, NULL), DRAWBAR_OK);
    assert_true(lim.sigma_max == 70e3);
    lim.z = 0.7;
    assert_int_equal(drawbar_stress_limit_from_strength(&lim, &s, NULL), DRAWBAR_OK);
    assert_true(lim.sigma_max == 110e3);
    assert_int_equal(drawbar_stress_limit_from_strength(&lim, NULL, NULL), DRAWBAR_OK);
    assert_true(lim.sigma_max == 0.0);
    assert_int_equal(drawbar_stress_limit_from_strength(NULL, &s, NULL),
                     DRAWBAR_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_boundaries),
        cmocka_unit_test(test_below_last),
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_parse_errors),
        cmocka_unit_test(test_estimates),
        cmocka_unit_test(test_add_errors),
        cmocka_unit_test(test_risk),
        cmocka_unit_test(test_limit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
