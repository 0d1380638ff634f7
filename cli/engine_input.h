/*
 * engine_input.h -- the CLI's thin glue over the library's engine and
 * implement readers (drawbar_io.h).
 */
#ifndef DRAWBAR_CLI_ENGINE_INPUT_H
#define DRAWBAR_CLI_ENGINE_INPUT_H

#include "input.h"

static inline int cli_load_engine(const char *tractor_arg,
                                  const char *engine_file,
                                  const drawbar_tractor *t, drawbar_engine *e,
                                  drawbar_gearbox *g,
                                  const char *const **notes, cli_error *err)
{
    drawbar_error de = DRAWBAR_ERROR_INIT;
    return cli_io_result(drawbar_engine_load(tractor_arg, engine_file, t, e, g,
                                             notes, &de), &de, err);
}

static inline int cli_load_implement(const char *file, drawbar_implement *imp,
                                     char *name, size_t namelen,
                                     double *working_width, cli_error *err)
{
    drawbar_error de = DRAWBAR_ERROR_INIT;
    drawbar_implement_file f;
    int st = drawbar_implement_read_path(file, &f, &de);
    if (st == DRAWBAR_OK) {
        *imp = f.implement;
        if (name && namelen)
            snprintf(name, namelen, "%s", f.name);
        if (working_width)
            *working_width = f.working_width;
    }
    return cli_io_result(st, &de, err);
}

#endif
