/*
 * io_engine_load.c -- engine files, implement files and the engine of a
 * tractor preset or file (see drawbar_io.h): the files are scanned by the
 * one INI reader (ini.c) into io_engine.c's collector and finished there.
 */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "io_internal.h"

/* ---- files ---------------------------------------------------------------- */

typedef struct {
    dbi_engine_raw *raw;
    const char *file;
    unsigned mask;       /* 1: engine sections, 2: [implement] */
} raw_doc;

static int raw_section(void *user, const char *name, int line,
                       drawbar_error *err)
{
    raw_doc *d = user;
    static const char *const tractor_secs[] = {"tractor", "front_tyres",
                                               "rear_tyres", "ballast"};
    int st = DRAWBAR_OK;
    if (dbi_engine_raw_section(d->raw, name, line, d->mask, err, &st))
        return st;
    for (size_t i = 0; d->mask == 1u && i < 4; i++) {
        if (strcmp(name, tractor_secs[i]) == 0) {
            dbi_engine_raw_skip(d->raw); /* the tractor reader's */
            return DRAWBAR_OK;
        }
    }
    return dbi_io_ferr(err, d->file, line, NULL,
                       "[%s]: unknown section: allowed %s", name,
                       d->mask == 1u ? "[engine], [gearbox], [fuel] and the "
                                       "tractor's sections"
                                     : "[implement]");
}

static int raw_key(void *user, const char *key, const char *value, int line,
                   drawbar_error *err)
{
    raw_doc *d = user;
    return dbi_engine_raw_key(d->raw, key, value, line, err);
}

/* Scan buf (or the file path when buf is NULL) into a new raw reader. */
static int raw_read(const char *path, const char *buf, size_t len,
                    const char *name, unsigned mask, dbi_engine_raw **out,
                    drawbar_error *err)
{
    char *text = NULL;
    int st = DRAWBAR_OK;
    const char *what = mask == 1u ? "engine" : "implement";
    if (!name)
        name = path ? path : "(memory)";
    if (!buf) {
        FILE *f = dbi_io_open(path, what, NULL, NULL, err);
        if (!f)
            return err ? err->status : DRAWBAR_EINVAL;
        st = dbi_io_slurp(f, name, what, &text, &len, err);
        fclose(f);
        if (st != DRAWBAR_OK)
            return st;
        buf = text;
    } else if (len > DRAWBAR_IO_FILE_MAX) {
        return dbi_io_ferr(err, name, 0, NULL, "file too large (more than %ld "
                           "bytes): a %s file is a few hundred bytes of text",
                           (long)DRAWBAR_IO_FILE_MAX, what);
    }
    raw_doc d = {dbi_engine_raw_new(name), name, mask};
    if (!d.raw)
        st = dbi_error_set(err, DRAWBAR_ENOMEM, name, 0, NULL, NULL,
                           "out of memory");
    dbi_ini_doc doc = {name, buf, len,
                       mask == 1u ? "[engine], [gearbox], [fuel]"
                                  : "[implement]",
                       raw_section, raw_key, &d};
    if (st == DRAWBAR_OK)
        st = dbi_ini_parse(&doc, NULL, err);
    free(text);
    if (st != DRAWBAR_OK) {
        dbi_engine_raw_free(d.raw);
        return st;
    }
    *out = d.raw;
    return DRAWBAR_OK;
}

static int engine_read(const char *path, const char *buf, size_t len,
                       const char *name, const drawbar_tractor *t,
                       drawbar_engine *e, drawbar_gearbox *g,
                       drawbar_error *err)
{
    dbi_engine_raw *r = NULL;
    if (!e || !g)
        return dbi_io_ferr(err, name, 0, NULL, "no engine or gearbox to fill");
    int st = raw_read(path, buf, len, name, 1u, &r, err);
    if (st != DRAWBAR_OK)
        return st;
    st = dbi_engine_raw_finish(r, t, e, g, err);
    dbi_engine_raw_free(r);
    return st;
}

int drawbar_engine_read_buffer(const char *buf, size_t len, const char *name,
                               const drawbar_tractor *t, drawbar_engine *e,
                               drawbar_gearbox *g, drawbar_error *err)
{
    return engine_read(NULL, buf ? buf : "", buf ? len : 0, name, t, e, g,
                       err);
}

int drawbar_engine_load(const char *tractor_arg, const char *engine_path,
                        const drawbar_tractor *t, drawbar_engine *e,
                        drawbar_gearbox *g, const char *const **notes,
                        drawbar_error *err)
{
    if (notes)
        *notes = NULL;
    if (engine_path)
        return engine_read(engine_path, NULL, 0, engine_path, t, e, g, err);
    if (!tractor_arg || !*tractor_arg)
        return dbi_io_ferr(err, NULL, 0, NULL, "tractor: empty name: give a preset "
                           "name or a file");
    size_t n = 0;
    const drawbar_engine_preset *ps = drawbar_engine_presets(&n);
    for (size_t i = 0; i < n; i++) {
        if (strcmp(ps[i].tractor, tractor_arg) == 0) {
            *e = ps[i].engine;
            *g = ps[i].gearbox;
            if (notes)
                *notes = ps[i].notes;
            return DRAWBAR_OK;
        }
    }
    drawbar_tractor probe;
    if (drawbar_tractor_preset_get(tractor_arg, &probe) == DRAWBAR_OK)
        return dbi_io_ferr(err, NULL, 0, NULL, "tractor preset '%s' has no engine "
                           "data: give --engine FILE with [engine] and [gearbox] "
                           "sections, or use maxxum-115 or t7-260", tractor_arg);
    return engine_read(tractor_arg, NULL, 0, tractor_arg, t, e, g, err);
}

static int implement_read(const char *path, const char *buf, size_t len,
                          const char *name, drawbar_implement_file *f,
                          drawbar_error *err)
{
    dbi_engine_raw *r = NULL;
    if (!f)
        return dbi_io_ferr(err, name, 0, NULL, "no implement to fill");
    int st = raw_read(path, buf, len, name, 2u, &r, err);
    if (st != DRAWBAR_OK)
        return st;
    drawbar_implement_file tmp;
    memset(&tmp, 0, sizeof tmp);
    st = dbi_engine_raw_implement(r, &tmp, err);
    dbi_engine_raw_free(r);
    if (st == DRAWBAR_OK)
        *f = tmp;
    return st;
}

int drawbar_implement_read_path(const char *path, drawbar_implement_file *f,
                                drawbar_error *err)
{
    if (!path || !*path)
        return dbi_io_ferr(err, NULL, 0, NULL, "implement: empty file name");
    return implement_read(path, NULL, 0, path, f, err);
}

int drawbar_implement_read_buffer(const char *buf, size_t len,
                                  const char *name, drawbar_implement_file *f,
                                  drawbar_error *err)
{
    return implement_read(NULL, buf ? buf : "", buf ? len : 0, name, f, err);
}
