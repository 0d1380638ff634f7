/*
 * testdata.h -- the CLI's names for the library's test-data reader
 * (drawbar_io.h: drawbar_testdata, DRAWBAR_COL_*).
 */
#ifndef DRAWBAR_CLI_TESTDATA_H
#define DRAWBAR_CLI_TESTDATA_H

#include <stdio.h>

#include "drawbar_io.h"
#include "units.h"

typedef drawbar_testdata cli_testdata;
typedef drawbar_data_row cli_data_row;
#define CLI_DATA_TRACTOR DRAWBAR_DATA_TRACTOR
#define CLI_DATA_WHEEL DRAWBAR_DATA_WHEEL
#define CLI_NCOLS DRAWBAR_NCOLS
#define CLI_TEST_ID_MAX DRAWBAR_TEST_ID_MAX
#define CLI_COL_F_DP DRAWBAR_COL_F_DP
#define CLI_COL_F_DP_OVER_W DRAWBAR_COL_F_DP_OVER_W
#define CLI_COL_ETA_T DRAWBAR_COL_ETA_T
#define CLI_COL_V DRAWBAR_COL_V
#define CLI_COL_M_E DRAWBAR_COL_M_E
#define CLI_COL_OMEGA_E DRAWBAR_COL_OMEGA_E
#define CLI_COL_S_F DRAWBAR_COL_S_F
#define CLI_COL_S_R DRAWBAR_COL_S_R
#define CLI_COL_K_T DRAWBAR_COL_K_T
#define CLI_COL_M_F DRAWBAR_COL_M_F
#define CLI_COL_M_R DRAWBAR_COL_M_R
#define CLI_COL_W DRAWBAR_COL_W
#define CLI_COL_S DRAWBAR_COL_S
#define CLI_COL_H DRAWBAR_COL_H
#define CLI_COL_M DRAWBAR_COL_M
#define CLI_COL_Z DRAWBAR_COL_Z
#define cli_data_col_name drawbar_data_col_name
#define cli_testdata_test_index drawbar_testdata_test_index
#define cli_testdata_free drawbar_testdata_free

static inline int cli_testdata_read(const char *path, int kind,
                                    cli_testdata *d, char *err, size_t errlen)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (drawbar_testdata_read_path(path, kind, d, &e) == DRAWBAR_OK)
        return 0;
    if (err && errlen)
        cli_copy_msg(err, errlen, e.message);
    return -1;
}

#endif
