/*
 * test_testdata.c -- the library's CSV reader of test data (drawbar
 * calibrate):
 * good files (tractor tests with eta_T or raw channels, test ids, comments,
 * blank lines, quotes, CRLF; single-wheel data) and every bad-data path,
 * whose message must name the file, the row and the column.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "drawbar_io.h"

/* drawbar_testdata_read_path, 0 or -1 with the message in err. */
static int read_data(const char *path, int kind, drawbar_testdata *d,
                     char *err, size_t errlen)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    int st = drawbar_testdata_read_path(path, kind, d, &e);
    if (st != DRAWBAR_OK)
        snprintf(err, errlen, "%.*s", (int)(errlen - 1), e.message);
    return st == DRAWBAR_OK ? 0 : -1;
}

static char tmpdir[256];

static const char *put(const char *name, const char *content)
{
    static char path[8][512];
    static int k;
    char *p = path[k++ % 8];
    snprintf(p, 512, "%s/%s", tmpdir, name);
    FILE *f = fopen(p, "wb");
    assert_non_null(f);
    fputs(content, f);
    assert_int_equal(fclose(f), 0);
    return p;
}

static int setup(void **state)
{
    (void)state;
    snprintf(tmpdir, sizeof tmpdir, "/tmp/drawbar_test_testdata_XXXXXX");
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    return system(cmd) == 0 ? 0 : -1;
}

static void test_good_tractor_file(void **state)
{
    (void)state;
    const char *p = put("good.csv", "# a comment\n"
                                    "F_DP,eta_T,s_r\n"
                                    "\n"
                                    "10000,0.5,0.05\n"
                                    "\"20000\", 0.6 ,\n");
    drawbar_testdata d;
    char err[512];
    assert_int_equal(read_data(p, DRAWBAR_DATA_TRACTOR, &d, err, sizeof err), 0);
    assert_int_equal(d.n, 2);
    assert_int_equal(d.rows[0].line, 4);
    assert_int_equal(d.rows[1].line, 5);
    assert_true(d.rows[1].v[DRAWBAR_COL_F_DP] == 20000.0);
    assert_true(d.rows[1].v[DRAWBAR_COL_ETA_T] == 0.6);
    assert_true(isnan(d.rows[1].v[DRAWBAR_COL_S_R])); /* empty: not measured */
    assert_true(isnan(d.rows[0].v[DRAWBAR_COL_S_F])); /* no column */
    assert_false(d.has_test);
    assert_int_equal(d.rows[0].test, -1); /* no test column */
    drawbar_testdata_free(&d);
}

static void test_raw_channels_and_tests(void **state)
{
    (void)state;
    const char *p = put("raw.csv", "test,F_DP_over_W,v,M_e,omega_e\r\n"
                                   "A,0.3,2.0,300,200\r\n"
                                   "B,0.4,1.8,350,200\r\n"
                                   "A,0.5,1.5,400,200\r\n");
    drawbar_testdata d;
    char err[512];
    assert_int_equal(read_data(p, DRAWBAR_DATA_TRACTOR, &d, err, sizeof err), 0);
    assert_int_equal(d.n, 3);
    assert_int_equal(d.ntests, 2);
    assert_string_equal(d.tests[0], "A");
    assert_string_equal(d.tests[1], "B");
    assert_int_equal(drawbar_testdata_test_index(&d, "B"), 1);
    assert_int_equal(drawbar_testdata_test_index(&d, "C"), -1);
    assert_true(d.rows[2].v[DRAWBAR_COL_M_E] == 400.0);
    /* the rows hold the index of their test id, stored once */
    assert_int_equal(d.rows[0].test, 0);
    assert_int_equal(d.rows[1].test, 1);
    assert_int_equal(d.rows[2].test, 0);
    drawbar_testdata_free(&d);
}

static void test_good_wheel_file(void **state)
{
    (void)state;
    const char *p = put("wheel.csv", "W,s,H,z\n100,0.1,20,0.002\n100,0.2,,0.003\n");
    drawbar_testdata d;
    char err[512];
    assert_int_equal(read_data(p, DRAWBAR_DATA_WHEEL, &d, err, sizeof err), 0);
    assert_int_equal(d.n, 2);
    assert_true(isnan(d.rows[1].v[DRAWBAR_COL_H]));
    assert_true(d.rows[1].v[DRAWBAR_COL_Z] == 0.003);
    drawbar_testdata_free(&d);
}

/* A bad file must fail with all the given substrings in the message. */
static void bad(const char *content, int kind, const char *s1, const char *s2)
{
    const char *p = put("bad.csv", content);
    drawbar_testdata d;
    char err[1024] = "";
    assert_int_equal(read_data(p, kind, &d, err, sizeof err), -1);
    assert_null(d.rows);
    if (!strstr(err, s1) || (s2 && !strstr(err, s2)))
        fail_msg("message '%s' lacks '%s' / '%s'", err, s1, s2 ? s2 : "");
    assert_non_null(strstr(err, "bad.csv"));
}

static void test_bad_files(void **state)
{
    (void)state;
    const int T = DRAWBAR_DATA_TRACTOR, Wk = DRAWBAR_DATA_WHEEL;
    bad("", T, "empty file", NULL);
    bad("# only a comment\n\n", T, "empty file", NULL);
    bad("F_DP,eta_T\n", T, "no data rows", NULL);
    bad("F_DP\n1000\n", T, "bad.csv:1: missing column eta_T", NULL);
    bad("eta_T\n0.5\n", T, ":1: missing column F_DP", NULL);
    bad("F_DP,v,M_e\n1,2,3\n", T, ":1: missing column omega_e", NULL);
    bad("F_DP,eta_T,v,M_e,omega_e\n1,0.5,2,3,4\n", T, "not both", NULL);
    bad("F_DP,F_DP_over_W,eta_T\n1,0.1,0.5\n", T, "F_DP and F_DP_over_W", NULL);
    bad("F_DP,eta_T,eta_T\n1,0.5,0.5\n", T, ":1: column eta_T appears twice",
        "columns 2 and 3");
    bad("F_DP,eta_T,slip\n1,0.5,0.1\n", T, "unknown column 'slip'", "valid:");
    bad("F_DP,eta_T,H\n1,0.5,0.1\n", T, "column H", "--radius");
    bad("F_DP,eta_T\n1000,0.5\n2000,abc\n", T, "bad.csv:3: column eta_T",
        "'abc' is not a number");
    bad("F_DP,eta_T\n1000,nan\n", T, ":2: column eta_T", "NaN");
    bad("F_DP,eta_T\n1000,0.5\n\n-500,0.4\n", T, ":4: column F_DP", "positive pull");
    bad("F_DP,eta_T\n1000,1.5\n", T, ":2: column eta_T", "(0, 1]");
    bad("F_DP,eta_T\n1000,\n", T, ":2: column eta_T", "empty cell");
    bad("F_DP,eta_T\n1000,0.5,7\n", T, ":2: the row has 3 fields", NULL);
    bad("F_DP,eta_T\n1000,\"0.5\n", T, ":2: bad CSV", NULL);
    bad("F_DP,eta_T,s_r\n1000,0.5,20\n", T, ":2: column s_r", "(-1, 1]");
    bad("test,F_DP,eta_T\n,1000,0.5\n", T, ":2: column test", "empty");
    bad("W,s\n100,0.1\n", Wk, ":1: missing measured column", NULL);
    bad("s,H\n0.1,3\n", Wk, ":1: missing column W", NULL);
    bad("W,s,z\n100,0.1,-0.001\n", Wk, ":2: column z", "negative");
    bad("W,s,H,eta_T\n100,0.1,3,0.5\n", Wk, "column eta_T", "tractor-test");
}

static void test_missing_file(void **state)
{
    (void)state;
    drawbar_testdata d;
    char err[512];
    assert_int_equal(read_data("/nonexistent/x.csv", DRAWBAR_DATA_TRACTOR, &d,
                                       err, sizeof err), -1);
    assert_non_null(strstr(err, "/nonexistent/x.csv: cannot open"));
    assert_string_equal(drawbar_data_col_name(DRAWBAR_COL_OMEGA_E), "omega_e");
    assert_null(drawbar_data_col_name(DRAWBAR_NCOLS));
}

/* eta_T from the raw channels by (2.22), from a memory buffer. */
static void test_eta_T_derived(void **state)
{
    (void)state;
    const char csv[] = "F_DP_over_W,v,M_e,omega_e\n0.3,1.5,400,200\n0.3,1.5,1,2\n";
    drawbar_testdata d;
    drawbar_error e = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_testdata_read_buffer(csv, sizeof csv - 1, "raw.csv",
                                                  DRAWBAR_DATA_TRACTOR, &d, &e),
                     DRAWBAR_OK);
    assert_int_equal((int)d.n, 2);
    double W = 80e3, eta = 0;
    assert_int_equal(drawbar_testdata_eta_T(&d, &d.rows[0], W, &eta, &e), DRAWBAR_OK);
    assert_true(eta == 0.3 * W * 1.5 / (400.0 * 200.0));
    assert_int_equal(drawbar_testdata_eta_T(&d, &d.rows[1], W, &eta, &e), DRAWBAR_EINVAL);
    assert_string_equal(e.file, "raw.csv");
    assert_int_equal(e.line, 3);
    assert_string_equal(e.key, "columns v, M_e, omega_e");
    assert_non_null(strstr(e.message, "raw.csv:3: columns v, M_e, omega_e: eta_T = F_DP v"));
    drawbar_testdata_free(&d);
    /* a bad cell: file, line, column and the cell in the report */
    const char bad[] = "F_DP,eta_T\n20000,0.6\n21000,abc\n";
    assert_int_equal(drawbar_testdata_read_buffer(bad, sizeof bad - 1, "bad.csv",
                                                  DRAWBAR_DATA_TRACTOR, &d, &e),
                     DRAWBAR_EINVAL);
    assert_string_equal(e.file, "bad.csv");
    assert_int_equal(e.line, 3);
    assert_string_equal(e.key, "eta_T");
    assert_string_equal(e.value, "abc");
    assert_non_null(strstr(e.message, "bad.csv:3: column eta_T: 'abc' is not a number"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eta_T_derived),
        cmocka_unit_test(test_good_tractor_file),
        cmocka_unit_test(test_raw_channels_and_tests),
        cmocka_unit_test(test_good_wheel_file),
        cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_missing_file),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
