/*
 * units.h -- the CLI's thin glue over drawbar_quantity_parse and
 * drawbar_units_for (drawbar_io.h): the message into a char buffer.
 */
#ifndef DRAWBAR_CLI_UNITS_H
#define DRAWBAR_CLI_UNITS_H

#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "drawbar_io.h"

/* Copy a library message into a caller's buffer of n bytes (cut). */
static inline void cli_copy_msg(char *dst, size_t n, const char *src)
{
    size_t len = strlen(src);
    if (n == 0)
        return;
    if (len >= n)
        len = n - 1;
    memcpy(dst, src, len);
    dst[len] = '\0';
}

static inline int cli_parse_quantity(const char *text, const char *dimension,
                                     double *si, char *err, size_t errlen)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (drawbar_quantity_parse(text, dimension, si, &e) == DRAWBAR_OK)
        return 0;
    if (err && errlen)
        cli_copy_msg(err, errlen, e.message);
    return -1;
}

static inline const char *cli_units_for(const char *dimension)
{
    return drawbar_units_for(dimension);
}

#endif
