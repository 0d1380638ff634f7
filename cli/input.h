/*
 * input.h -- the CLI's thin glue over the library's readers
 * (drawbar_io.h): a message buffer and calls that copy the library's
 * drawbar_error message into it.  The formats, defaults and messages are
 * the library's; nothing is read here.
 */
#ifndef DRAWBAR_CLI_INPUT_H
#define DRAWBAR_CLI_INPUT_H

#include <stdio.h>

#include "drawbar.h"
#include "drawbar_io.h"
#include "units.h"

typedef struct {
    char msg[DRAWBAR_ERROR_MESSAGE_MAX]; /* the full message, ready to print */
} cli_error;

/* 0 when st is DRAWBAR_OK, else -1 with the message copied into err. */
static inline int cli_io_result(int st, const drawbar_error *e, cli_error *err)
{
    if (st == DRAWBAR_OK)
        return 0;
    if (err)
        cli_copy_msg(err->msg, sizeof err->msg, e->message);
    return -1;
}

static inline int cli_load_tractor(const char *name_or_file, drawbar_tractor *t,
                                   cli_error *err)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    drawbar_tractor_file tf;
    int st = drawbar_tractor_file_load(name_or_file, &tf, &e);
    if (st == DRAWBAR_OK)
        *t = tf.tractor;
    return cli_io_result(st, &e, err);
}

static inline int cli_load_soil(const char *name_or_file, drawbar_soil *s,
                                cli_error *err)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    return cli_io_result(drawbar_soil_load(name_or_file, s, &e), &e, err);
}

static inline int cli_apply_set(const char *assignment, drawbar_tractor *t,
                                drawbar_soil *front, drawbar_soil *rear,
                                cli_error *err)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    return cli_io_result(drawbar_apply_set(assignment, t, front, rear, &e), &e,
                         err);
}

static inline int cli_write_soil_ini(FILE *f, const drawbar_soil *s,
                                     const drawbar_soil_preset *preset)
{
    return drawbar_soil_write(f, s, preset, NULL) == DRAWBAR_OK ? 0 : -1;
}

#endif
