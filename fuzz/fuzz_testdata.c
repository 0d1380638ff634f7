/*
 * fuzz_testdata.c -- the drawbar-test / single-wheel-test CSV reader
 * of the library (drawbar_testdata_read_buffer, libcsv underneath) on arbitrary bytes.
 *
 * Input layout: bit 0 of byte 0 picks the kind (tractor tests or wheel
 * tests), the rest is the file.
 *
 * Properties: a rejected file has a message; an accepted one has rows whose
 * values are NaN (absent) or finite and inside the ranges drawbar_io.h
 * documents, NUL-terminated test ids that drawbar_testdata_test_index finds,
 * and it is freed without leaks (LeakSanitizer).
 */
#include "fuzz_common.h"

#include "drawbar_io.h"

static int nan_or_in(double v, double lo, int lo_open, double hi)
{
    if (isnan(v))
        return 1;
    if (!isfinite(v))
        return 0;
    return (lo_open ? v > lo : v >= lo) && v <= hi;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1)
        return 0;
    int kind = (data[0] & 1) ? DRAWBAR_DATA_WHEEL : DRAWBAR_DATA_TRACTOR;
    drawbar_testdata d;
    memset(&d, 0, sizeof d);
    drawbar_error err = DRAWBAR_ERROR_INIT;
    if (drawbar_testdata_read_buffer((const char *)data + 1, size - 1,
                                     "fuzz.csv", kind, &d, &err) != DRAWBAR_OK) {
        FUZZ_ASSERT(fuzz_message_ok(err.message, sizeof err.message));
        return 0;
    }
    FUZZ_ASSERT(d.kind == kind);
    FUZZ_ASSERT(d.n == 0 || d.rows != NULL);
    for (size_t i = 0; i < d.n; i++) {
        const drawbar_data_row *r = &d.rows[i];
        FUZZ_ASSERT(r->line >= 2);
        if (d.has_test)
            FUZZ_ASSERT(r->test >= 0 && r->test < d.ntests
                        && drawbar_testdata_test_index(&d, d.tests[r->test])
                               == r->test);
        else
            FUZZ_ASSERT(r->test == -1);
        for (int c = 0; c < DRAWBAR_NCOLS; c++)
            FUZZ_ASSERT(isnan(r->v[c]) || isfinite(r->v[c]));
        FUZZ_ASSERT(nan_or_in(r->v[DRAWBAR_COL_F_DP], 0.0, 1, INFINITY));
        FUZZ_ASSERT(nan_or_in(r->v[DRAWBAR_COL_ETA_T], 0.0, 1, 1.0));
        FUZZ_ASSERT(nan_or_in(r->v[DRAWBAR_COL_S], -1.0, 1, 1.0));
        FUZZ_ASSERT(nan_or_in(r->v[DRAWBAR_COL_W], 0.0, 1, INFINITY));
        FUZZ_ASSERT(nan_or_in(r->v[DRAWBAR_COL_Z], 0.0, 0, INFINITY));
    }
    for (int k = 0; k < d.ntests; k++)
        FUZZ_ASSERT(memchr(d.tests[k], '\0', DRAWBAR_TEST_ID_MAX) != NULL);
    FUZZ_ASSERT(drawbar_data_col_name(0) != NULL);
    drawbar_testdata_free(&d);
    return 0;
}
