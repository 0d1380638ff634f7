/*
 * test_errmsg.h -- for the tests written before drawbar_error: a report
 * the checks can fill, and its message copied into the test's own buffer.
 *   test_msg(drawbar_soil_check(&s, TEST_ERR), msg, sizeof msg)
 * returns the status and leaves the message in msg ("" on success).  The
 * tests are single-threaded, so one static report is enough.
 */
#ifndef DRAWBAR_TEST_ERRMSG_H
#define DRAWBAR_TEST_ERRMSG_H

#include <string.h>

#include "drawbar.h"

static drawbar_error test_err_;

#define TEST_ERR (drawbar_error_init(&test_err_), &test_err_)

static inline int test_msg(int status, char *msg, size_t n)
{
    if (n == 0)
        return status;
    const char *m = status != DRAWBAR_OK ? test_err_.message : "";
    size_t len = strlen(m);
    len = len < n ? len : n - 1;
    memcpy(msg, m, len);
    msg[len] = '\0';
    return status;
}

#endif
