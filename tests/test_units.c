/*
 * test_units.c -- parse_q() against hand-derived conversions,
 * and every error path (unknown unit, junk, NaN, Inf, empty, overflow);
 * drawbar_strerror() and drawbar_version().
 */
#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "drawbar.h"
#include "drawbar_io.h"

/* drawbar_quantity_parse with the message copied into err (may be NULL). */
static int parse_q(const char *text, const char *dim, double *v, char *err,
                   size_t errlen)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    int st = drawbar_quantity_parse(text, dim, v, err ? &e : NULL);
    if (st != DRAWBAR_OK && err && errlen) {
        snprintf(err, errlen, "%.*s", (int)(errlen - 1), e.message);
        assert_int_equal(e.status, st);
        if (text)
            assert_int_equal(strncmp(e.value, text, sizeof e.value - 1), 0);
    }
    return st == DRAWBAR_OK ? 0 : -1;
}

/* Parse text as dimension; the value must equal want to within tol
 * relative (0: exactly). */
static void ok(const char *text, const char *dim, double want, double tol)
{
    char err[256] = "";
    double v = -12345.0;
    int r = parse_q(text, dim, &v, err, sizeof err);
    if (r != 0)
        fail_msg("'%s' as %s: unexpected error: %s", text, dim, err);
    if (tol == 0.0) {
        if (v != want)
            fail_msg("'%s' as %s: got %.17g, want %.17g", text, dim, v, want);
    } else if (fabs(v - want) > tol * fabs(want)) {
        fail_msg("'%s' as %s: got %.17g, want %.17g (rel tol %g)", text, dim,
                 v, want, tol);
    }
}

/* Parse must fail with a message containing each of the given pieces. */
static void bad(const char *text, const char *dim, const char *piece1,
                const char *piece2)
{
    char err[256] = "";
    double v = 42.0;
    int r = parse_q(text, dim, &v, err, sizeof err);
    if (r != -1)
        fail_msg("'%s' as %s: accepted (%.17g), should fail", text, dim, v);
    assert_true(v == 42.0); /* output untouched */
    if (piece1 && !strstr(err, piece1))
        fail_msg("'%s' as %s: message '%s' lacks '%s'", text, dim, err, piece1);
    if (piece2 && !strstr(err, piece2))
        fail_msg("'%s' as %s: message '%s' lacks '%s'", text, dim, err, piece2);
}

#define TOL (4 * DBL_EPSILON)

static void test_length(void **state)
{
    (void)state;
    ok("0.56", "length", 0.56, 0);
    ok("0.56m", "length", 0.56, 0);
    ok("0.56 m", "length", 0.56, 0);
    ok("  0.56\tm  ", "length", 0.56, 0);
    ok("600 mm", "length", 0.6, 0);   /* 600 / 1000, correctly rounded */
    ok("60cm", "length", 0.6, 0);     /* 60 / 100 */
    ok("1.5 km", "length", 1500.0, 0);
    ok("38 in", "length", 0.9652, TOL); /* 38 * 0.0254 */
    ok("-2.5e-1 m", "length", -0.25, 0);
    ok("+.5", "length", 0.5, 0);
    ok("5.", "length", 5.0, 0);
    ok("1E3mm", "length", 1.0, 0);
}

static void test_force_mass_pressure(void **state)
{
    (void)state;
    ok("27.5kN", "force", 27500.0, 0);
    ok("27500 N", "force", 27500.0, 0);
    ok("0.0872 MN", "force", 87200.0, TOL);
    ok("1 lbf", "force", 4.4482216152605, 0); /* 0.45359237 kg * g */
    ok("7380 kg", "mass", 7380.0, 0);
    ok("9.59 t", "mass", 9590.0, TOL);
    ok("1 lb", "mass", 0.45359237, 0);
    ok("900", "pressure", 900.0, 0);
    ok("0.9 kPa", "pressure", 900.0, TOL);
    ok("1.2bar", "pressure", 120000.0, TOL);
    ok("1 MPa", "pressure", 1e6, 0);
    /* 1 psi = 4.4482216152605 N / (0.0254 m)^2 = 6894.757293168361 Pa */
    ok("1 psi", "pressure", 6894.757293168361, TOL);
}

static void test_angle_ratio(void **state)
{
    (void)state;
    ok("0.55", "angle", 0.55, 0);
    ok("0.55 rad", "angle", 0.55, 0);
    ok("30 deg", "angle", 0.5235987755982988, TOL); /* pi / 6 */
    ok("30\xc2\xb0", "angle", 0.5235987755982988, TOL);
    ok("180 deg", "angle", 3.14159265358979323846, TOL);
    ok("0.44", "ratio", 0.44, 0);
    ok("44%", "ratio", 0.44, 0);      /* 44 / 100, correctly rounded */
    ok("6.59 %", "ratio", 0.0659, 0);
    ok("-12.5 %", "ratio", -0.125, 0);
}

static void test_speed_power_torque(void **state)
{
    (void)state;
    ok("2 m/s", "speed", 2.0, 0);
    ok("36 km/h", "speed", 10.0, 0);
    ok("100 km/h", "speed", 27.77777777777778, TOL);
    ok("10 mph", "speed", 4.4704, TOL); /* 1 mph = 0.44704 m/s exactly */
    ok("1 rad/s", "angular_speed", 1.0, 0);
    ok("2200 rpm", "angular_speed", 230.3834612632515, TOL); /* 2200*2pi/60 */
    ok("1349 N m", "torque", 1349.0, 0);
    ok("1349 Nm", "torque", 1349.0, 0);
    ok("1349 N\xc2\xb7m", "torque", 1349.0, 0);
    ok("1.349 kNm", "torque", 1349.0, TOL);
    ok("85 kW", "power", 85000.0, 0);
    ok("194000 W", "power", 194000.0, 0);
    /* mechanical hp: 550 ft lbf/s = 550 * 0.3048 * 4.4482216152605 W */
    ok("1 hp", "power", 745.6998715822702, TOL);
    /* density: 1 g/cm^3 = 1e-3 kg / 1e-6 m^3 = 1000 kg/m^3 = 1 Mg/m^3 */
    ok("1450 kg/m3", "density", 1450.0, 0);
    ok("1450 kg/m^3", "density", 1450.0, 0);
    ok("1.45g/cm3", "density", 1450.0, TOL);
    ok("1.45 g/cm^3", "density", 1450.0, TOL);
    ok("1.45 Mg/m3", "density", 1450.0, TOL);
    ok("1.45 t/m^3", "density", 1450.0, TOL);
    bad("1.45 g/cc", "density", "unknown unit", "g/cm3");
}

static void test_none_modulus(void **state)
{
    (void)state;
    ok("100", "none", 100.0, 0);
    ok("1.56e5", "modulus", 1.56e5, 0);
    ok("-2.3e4", "modulus", -2.3e4, 0);
    bad("100 m", "none", "no unit allowed", "bare number");
    bad("1.56e5 kPa", "modulus", "no unit allowed", "SI");
}

static void test_unknown_unit(void **state)
{
    (void)state;
    bad("27.5 kgf", "force", "unknown unit 'kgf'", "N, kN, MN, lbf");
    bad("27.5 kn", "force", "unknown unit 'kn'", "kN");   /* case matters */
    bad("5 ft", "length", "unknown unit 'ft'", "m, cm, mm, km, in");
    bad("1 atm", "pressure", "unknown unit 'atm'", "bar");
    bad("30 degrees", "angle", "unknown unit 'degrees'", "deg");
    bad("44 pct", "ratio", "unknown unit 'pct'", "%");
    bad("3 kg", "force", "unknown unit 'kg'", "a force");
    bad("5 m", "speed", "unknown unit 'm'", "km/h");
}

static void test_junk(void **state)
{
    (void)state;
    bad("abc", "length", "'abc' is not a number", NULL);
    bad("m", "length", "is not a number", NULL);
    bad("0.5 m m", "length", "unknown unit 'm m'", NULL);
    bad("0.5m;", "length", "unknown unit 'm;'", NULL);
    bad("1,5 m", "length", "unknown unit ',5 m'", NULL);
    bad("0x10", "length", "unknown unit 'x10'", NULL); /* no hex floats */
    bad("1e", "length", "unknown unit 'e'", NULL);
    bad("1e+", "length", "unknown unit 'e+'", NULL);
    bad("--1", "length", "is not a number", NULL);
    bad(".", "length", "is not a number", NULL);
    bad("1 2", "length", "unknown unit '2'", NULL);
}

static void test_nan_inf_empty_overflow(void **state)
{
    (void)state;
    bad("nan", "length", "NaN and infinity are not allowed", NULL);
    bad("NaN", "ratio", "NaN and infinity", NULL);
    bad("-nan", "length", "NaN and infinity", NULL);
    bad("inf", "force", "NaN and infinity", NULL);
    bad("-Infinity", "force", "NaN and infinity", NULL);
    bad("INF kN", "force", "NaN and infinity", NULL);
    bad("", "length", "empty value", "m, cm");
    bad("   ", "length", "empty value", NULL);
    bad("1e999", "force", "out of the range of a double", NULL);
    bad("-1e400 N", "force", "out of the range of a double", NULL);
    bad("1e-400", "force", "out of the range of a double", NULL);
    bad("1e308 MN", "force", "overflows a double", NULL);
    /* a very long input is rejected, not overflowing any buffer */
    char longtext[600];
    memset(longtext, '1', sizeof longtext - 1);
    longtext[sizeof longtext - 1] = '\0';
    bad(longtext, "length", "too long", NULL);
}

static void test_bad_calls(void **state)
{
    (void)state;
    double v = 1.0;
    char err[128];
    assert_int_equal(parse_q("1", "volume", &v, err, sizeof err), -1);
    assert_non_null(strstr(err, "unknown dimension"));
    assert_int_equal(parse_q(NULL, "length", &v, err, sizeof err), -1);
    /* a NULL / zero-size message buffer is allowed */
    assert_int_equal(parse_q("x", "length", &v, NULL, 0), -1);
    /* a tiny buffer truncates the message, never overflows */
    char tiny[8];
    assert_int_equal(parse_q("1 zz", "length", &v, tiny, sizeof tiny), -1);
    assert_int_equal(strlen(tiny), sizeof tiny - 1);
    assert_string_equal(drawbar_units_for("force"), "N, kN, MN, lbf");
    assert_string_equal(drawbar_units_for("nonsense"), "");
}

static void test_status(void **state)
{
    (void)state;
    int codes[] = {DRAWBAR_OK, DRAWBAR_EINVAL, DRAWBAR_ENOEQUIL,
                   DRAWBAR_ENOCONV, DRAWBAR_ENOMEM, DRAWBAR_EUNKNOWN,
                   DRAWBAR_ERANGE};
    for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++) {
        const char *s = drawbar_strerror(codes[i]);
        assert_non_null(s);
        assert_true(strlen(s) > 0);
        assert_string_not_equal(s, "unknown status");
        for (size_t j = 0; j < i; j++)
            assert_string_not_equal(s, drawbar_strerror(codes[j]));
    }
    assert_non_null(strstr(drawbar_strerror(DRAWBAR_ENOEQUIL), "no equilibrium"));
    assert_string_equal(drawbar_strerror(-1), "unknown status");
    assert_string_equal(drawbar_strerror(999), "unknown status");
    assert_string_equal(drawbar_version(), DRAWBAR_VERSION);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_length),
        cmocka_unit_test(test_force_mass_pressure),
        cmocka_unit_test(test_angle_ratio),
        cmocka_unit_test(test_speed_power_torque),
        cmocka_unit_test(test_none_modulus),
        cmocka_unit_test(test_unknown_unit),
        cmocka_unit_test(test_junk),
        cmocka_unit_test(test_nan_inf_empty_overflow),
        cmocka_unit_test(test_bad_calls),
        cmocka_unit_test(test_status),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
