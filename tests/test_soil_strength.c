/*
 * test_soil_strength.c -- the precompression stress of Saffih-Hdadi et al.
 * (2009), Soil & Tillage Research 105, 96-103 (src/soil_strength.c,
 * doc/model.md (S.10)-(S.15)): each class at two points against values
 * worked by hand from the published coefficients, the signs of its slopes
 * in bulk density and water content, the European Soil Database's class
 * boundaries from clay and sand, the class names, and every error naming
 * its key and value.
 */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "drawbar.h"
#include "test_util.h"

/* sigma_pc (kPa) of class cls at rho (kg/m^3) and w (kg/kg); the call
 * must succeed. */
static double pc_kpa(int cls, double rho, double w)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    double s = -1.0;
    int rc = drawbar_precompression_stress(cls, rho, w, &s, &e);
    if (rc != DRAWBAR_OK)
        fail_msg("class %d at %g kg/m^3, %g: %s", cls, rho, w, e.message);
    return s * 1e-3;
}

/* Each class at two points, by hand from the coefficients (kPa; BD in
 * Mg/m^3, w in %):
 *   coarse (S.11)   -220 + 191 BD + 2.77 w
 *     BD 1.50, w 10: -220 + 286.5 + 27.7            = 94.2
 *     BD 1.30, w 20: -220 + 248.3 + 55.4            = 83.7
 *   medium (S.12)   -136 + 155 BD
 *     BD 1.40:       -136 + 217                     = 81.0
 *     BD 1.60:       -136 + 248                     = 112.0
 *   medium fine (S.13)  -223 + 347 BD - 7.93 w
 *     BD 1.30, w 15: -223 + 451.1 - 118.95          = 109.15
 *     BD 1.50, w 25: -223 + 520.5 - 198.25          = 99.25
 *   fine (S.14)     4.19 + 202.54 BD - 10.92 w
 *     BD 1.20, w 20: 4.19 + 243.048 - 218.4         = 28.838
 *     BD 1.50, w 15: 4.19 + 303.81 - 163.8          = 144.2
 *   very fine (S.15)  7.71 + 112.21 BD - 2.81 w
 *     BD 1.10, w 40: 7.71 + 123.431 - 112.4         = 18.741
 *     BD 1.40, w 30: 7.71 + 157.094 - 84.3          = 80.504 */
static void test_hand_values(void **state)
{
    (void)state;
    static const struct { int cls; double rho, w, kpa; } rows[] = {
        {DRAWBAR_TEXTURE_EU_COARSE, 1500, 0.10, 94.2},
        {DRAWBAR_TEXTURE_EU_COARSE, 1300, 0.20, 83.7},
        {DRAWBAR_TEXTURE_EU_MEDIUM, 1400, 0.18, 81.0},
        {DRAWBAR_TEXTURE_EU_MEDIUM, 1600, 0.25, 112.0},
        {DRAWBAR_TEXTURE_EU_MEDIUM_FINE, 1300, 0.15, 109.15},
        {DRAWBAR_TEXTURE_EU_MEDIUM_FINE, 1500, 0.25, 99.25},
        {DRAWBAR_TEXTURE_EU_FINE, 1200, 0.20, 28.838},
        {DRAWBAR_TEXTURE_EU_FINE, 1500, 0.15, 144.2},
        {DRAWBAR_TEXTURE_EU_VERY_FINE, 1100, 0.40, 18.741},
        {DRAWBAR_TEXTURE_EU_VERY_FINE, 1400, 0.30, 80.504},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
        assert_close(pc_kpa(rows[i].cls, rows[i].rho, rows[i].w), rows[i].kpa,
                     1e-10 * rows[i].kpa);
}

/* Rising in bulk density for every class; in water content falling for
 * very fine, fine and medium fine, flat for medium, rising for coarse (the
 * signs of the published coefficients).  Points where the relation gives
 * no positive stress are refused and skipped; enough remain. */
static void test_monotonic(void **state)
{
    (void)state;
    static const int wsign[DRAWBAR_TEXTURES_EU + 1] = {0, +1, 0, -1, -1, -1};
    for (int c = 1; c <= DRAWBAR_TEXTURES_EU; c++) {
        int pairs_rho = 0, pairs_w = 0;
        for (int j = 0; j <= 7; j++) {
            double w = 0.05 + 0.05 * j, prev = NAN;
            for (int i = 0; i <= 12; i++) {
                double rho = 1100.0 + 50.0 * i, s = NAN;
                if (drawbar_precompression_stress(c, rho, w, &s, NULL))
                    continue;
                if (isfinite(prev)) {
                    assert_true(s > prev);
                    pairs_rho++;
                }
                prev = s;
            }
        }
        for (int i = 0; i <= 12; i++) {
            double rho = 1100.0 + 50.0 * i, prev = NAN;
            for (int j = 0; j <= 7; j++) {
                double w = 0.05 + 0.05 * j, s = NAN;
                if (drawbar_precompression_stress(c, rho, w, &s, NULL))
                    continue;
                if (isfinite(prev)) {
                    if (wsign[c] > 0)
                        assert_true(s > prev);
                    else if (wsign[c] < 0)
                        assert_true(s < prev);
                    else
                        assert_close(s, prev, 1e-9 * prev);
                    pairs_w++;
                }
                prev = s;
            }
        }
        if (pairs_rho < 20 || pairs_w < 10)
            fail_msg("class %d: only %d / %d pairs compared", c, pairs_rho,
                     pairs_w);
    }
}

/* The class of (clay, sand) into the return value (-1 on error). */
static int eu_class(double clay, double sand)
{
    int cls = -1;
    return drawbar_texture_eu_class(clay, sand, &cls, NULL) ? -1 : cls;
}

/* The European Soil Database's surface texture classes (TEXT-SRF-DOM):
 * coarse clay < 18 % and sand > 65 %; medium 18 <= clay < 35 % and
 * sand >= 15 %, or clay < 18 % and 15 <= sand <= 65 %; medium fine
 * clay < 35 % and sand < 15 %; fine 35 <= clay < 60 %; very fine
 * clay >= 60 %.  Each boundary from both sides. */
static void test_class_boundaries(void **state)
{
    (void)state;
    assert_int_equal(eu_class(0.10, 0.80), DRAWBAR_TEXTURE_EU_COARSE);
    assert_int_equal(eu_class(0.1799, 0.66), DRAWBAR_TEXTURE_EU_COARSE);
    assert_int_equal(eu_class(0.18, 0.70), DRAWBAR_TEXTURE_EU_MEDIUM);
    assert_int_equal(eu_class(0.10, 0.6501), DRAWBAR_TEXTURE_EU_COARSE);
    assert_int_equal(eu_class(0.10, 0.65), DRAWBAR_TEXTURE_EU_MEDIUM);
    assert_int_equal(eu_class(0.10, 0.15), DRAWBAR_TEXTURE_EU_MEDIUM);
    assert_int_equal(eu_class(0.10, 0.1499), DRAWBAR_TEXTURE_EU_MEDIUM_FINE);
    assert_int_equal(eu_class(0.25, 0.15), DRAWBAR_TEXTURE_EU_MEDIUM);
    assert_int_equal(eu_class(0.25, 0.1499), DRAWBAR_TEXTURE_EU_MEDIUM_FINE);
    assert_int_equal(eu_class(0.0, 0.0), DRAWBAR_TEXTURE_EU_MEDIUM_FINE);
    assert_int_equal(eu_class(0.3499, 0.20), DRAWBAR_TEXTURE_EU_MEDIUM);
    assert_int_equal(eu_class(0.3499, 0.10), DRAWBAR_TEXTURE_EU_MEDIUM_FINE);
    assert_int_equal(eu_class(0.35, 0.10), DRAWBAR_TEXTURE_EU_FINE);
    assert_int_equal(eu_class(0.35, 0.50), DRAWBAR_TEXTURE_EU_FINE);
    assert_int_equal(eu_class(0.5999, 0.05), DRAWBAR_TEXTURE_EU_FINE);
    assert_int_equal(eu_class(0.60, 0.0), DRAWBAR_TEXTURE_EU_VERY_FINE);
    assert_int_equal(eu_class(1.0, 0.0), DRAWBAR_TEXTURE_EU_VERY_FINE);
    /* "35%" as the unit parser reads it: 35 / 100 */
    assert_int_equal(eu_class(35.0 / 100.0, 10.0 / 100.0),
                     DRAWBAR_TEXTURE_EU_FINE);
    assert_int_equal(eu_class(18.0 / 100.0, 70.0 / 100.0),
                     DRAWBAR_TEXTURE_EU_MEDIUM);
}

static void test_names(void **state)
{
    (void)state;
    for (int k = 1; k <= DRAWBAR_TEXTURES_EU; k++)
        assert_int_equal(drawbar_texture_eu_index(drawbar_texture_eu_name(k)),
                         k);
    assert_string_equal(drawbar_texture_eu_name(DRAWBAR_TEXTURE_EU_COARSE),
                        "coarse");
    assert_string_equal(drawbar_texture_eu_name(DRAWBAR_TEXTURE_EU_MEDIUM_FINE),
                        "medium fine");
    assert_string_equal(drawbar_texture_eu_name(DRAWBAR_TEXTURE_EU_VERY_FINE),
                        "very fine");
    assert_null(drawbar_texture_eu_name(0));
    assert_null(drawbar_texture_eu_name(DRAWBAR_TEXTURES_EU + 1));
    assert_int_equal(drawbar_texture_eu_index("Medium-Fine"),
                     DRAWBAR_TEXTURE_EU_MEDIUM_FINE);
    assert_int_equal(drawbar_texture_eu_index("very_fine"),
                     DRAWBAR_TEXTURE_EU_VERY_FINE);
    assert_int_equal(drawbar_texture_eu_index("VeryFine"),
                     DRAWBAR_TEXTURE_EU_VERY_FINE);
    assert_int_equal(drawbar_texture_eu_index("COARSE"),
                     DRAWBAR_TEXTURE_EU_COARSE);
    assert_int_equal(drawbar_texture_eu_index("loam"), -1);
    assert_int_equal(drawbar_texture_eu_index(""), -1);
    assert_int_equal(drawbar_texture_eu_index(" - "), -1);
    assert_int_equal(drawbar_texture_eu_index(NULL), -1);
}

/* A failing call: the status, the key, the value and a piece of the
 * message; the output untouched. */
static void refused(int cls, double rho, double w, const char *key,
                    const char *value, const char *piece)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    double s = 42.0;
    int rc = drawbar_precompression_stress(cls, rho, w, &s, &e);
    assert_int_equal(rc, DRAWBAR_EINVAL);
    assert_int_equal(e.status, DRAWBAR_EINVAL);
    assert_true(s == 42.0);
    assert_string_equal(e.key, key);
    assert_string_equal(e.value, value);
    if (!strstr(e.message, piece))
        fail_msg("message '%s' lacks '%s'", e.message, piece);
}

static void test_errors(void **state)
{
    (void)state;
    refused(0, 1400, 0.2, "texture", "0", "not a texture class");
    refused(6, 1400, 0.2, "texture", "6", "1 .. 5");
    refused(DRAWBAR_TEXTURE_EU_MEDIUM, 1900, 0.2, "bulk_density", "1900",
            "allowed [1100, 1700] kg/m^3");
    refused(DRAWBAR_TEXTURE_EU_MEDIUM, 1.4, 0.2, "bulk_density", "1.4",
            "allowed [1100, 1700] kg/m^3"); /* g/cm^3 given as kg/m^3 */
    refused(DRAWBAR_TEXTURE_EU_MEDIUM, NAN, 0.2, "bulk_density", "nan",
            "out of range");
    refused(DRAWBAR_TEXTURE_EU_FINE, 1400, 0.5, "water_content", "0.5",
            "allowed [0.05, 0.4]");
    refused(DRAWBAR_TEXTURE_EU_FINE, 1400, 22.0, "water_content", "22",
            "allowed [0.05, 0.4]"); /* % given as kg/kg */
    refused(DRAWBAR_TEXTURE_EU_FINE, 1400, 0.01, "water_content", "0.01",
            "allowed [0.05, 0.4]");
    /* medium fine, BD 1.10, w 30: -223 + 381.7 - 237.9 = -79.2 kPa */
    refused(DRAWBAR_TEXTURE_EU_MEDIUM_FINE, 1100, 0.30, "bulk_density",
            "1100", "-79.2 kPa");
    /* fine, BD 1.10, w 40: 4.19 + 222.794 - 436.8 = -209.816 kPa */
    refused(DRAWBAR_TEXTURE_EU_FINE, 1100, 0.40, "bulk_density", "1100",
            "no positive precompression stress");
    drawbar_error e = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_precompression_stress(2, 1400, 0.2, NULL, &e),
                     DRAWBAR_EINVAL);
    assert_non_null(strstr(e.message, "NULL"));
}

static void class_refused(double clay, double sand, const char *key,
                          const char *value, const char *piece)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    int cls = 42;
    assert_int_equal(drawbar_texture_eu_class(clay, sand, &cls, &e),
                     DRAWBAR_EINVAL);
    assert_int_equal(cls, 42);
    assert_string_equal(e.key, key);
    assert_string_equal(e.value, value);
    if (!strstr(e.message, piece))
        fail_msg("message '%s' lacks '%s'", e.message, piece);
}

static void test_class_errors(void **state)
{
    (void)state;
    class_refused(-0.1, 0.5, "clay", "-0.1", "allowed [0, 1]");
    class_refused(25.0, 0.5, "clay", "25", "allowed [0, 1]");
    class_refused(0.2, 1.2, "sand", "1.2", "allowed [0, 1]");
    class_refused(0.2, NAN, "sand", "nan", "allowed [0, 1]");
    class_refused(0.5, 0.6, "sand", "0.6", "more than the whole");
    assert_int_equal(drawbar_texture_eu_class(0.2, 0.2, NULL, NULL),
                     DRAWBAR_EINVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hand_values),
        cmocka_unit_test(test_monotonic),
        cmocka_unit_test(test_class_boundaries),
        cmocka_unit_test(test_names),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_class_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
