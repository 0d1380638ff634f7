/*
 * io_internal.h -- private helpers of the file readers and writers
 * (units.c, ini.c, io_*.c).  Nothing here is published API; see
 * include/drawbar_io.h.
 */
#ifndef DRAWBAR_IO_INTERNAL_H
#define DRAWBAR_IO_INTERNAL_H

#include <stdio.h>

#include "drawbar_io.h"
#include "internal.h"
#include "params.h"

/* ---- units.c ------------------------------------------------------------ */

/* Parse text as a quantity of dimension into *si; on failure returns -1 and
 * writes "what is wrong (what is allowed)" into err (may be NULL). */
int dbi_quantity_parse(const char *text, const char *dimension, double *si,
                       char *err, size_t errlen);

/* ---- ini.c: the one INI reader -------------------------------------------- */

/* A [section] header: return DRAWBAR_OK, or a status with err filled (the
 * reader stops).  A key = value line of the current section likewise. */
typedef int (*dbi_ini_section_fn)(void *user, const char *name, int line,
                                  drawbar_error *err);
typedef int (*dbi_ini_key_fn)(void *user, const char *key, const char *value,
                              int line, drawbar_error *err);

typedef struct {
    const char *file;     /* name for messages */
    const char *text;     /* the whole file, len bytes (need not end in NUL) */
    size_t len;
    const char *allowed;  /* the allowed sections, for messages */
    dbi_ini_section_fn section;
    dbi_ini_key_fn key;
    void *user;
} dbi_ini_doc;

/*
 * Scan d->text line by line and call d->section / d->key.  The rules shared
 * by every file kind are enforced here: NUL bytes, invalid UTF-8, lines
 * longer than DRAWBAR_IO_LINE_MAX, a header without ']' or with text after
 * it, a line that is neither blank, comment, header nor key = value, a key
 * before the first header, an empty key, an empty file.  Comments start with
 * ';' or '#' at the start of a line, or with " ;" after a value.  A UTF-8
 * BOM and CRLF line ends are accepted.  *nlines gets the number of lines.
 */
int dbi_ini_parse(const dbi_ini_doc *d, int *nlines, drawbar_error *err);

/* s without its leading and trailing blanks and tabs (the end is cut in
 * place). */
char *dbi_ini_trim(char *s);

/* Read a whole file into a malloc'ed buffer (at most DRAWBAR_IO_FILE_MAX
 * bytes; *len gets its size).  what ("tractor", "soil") names the file kind
 * in messages.  Returns DRAWBAR_OK or a status with err filled. */
int dbi_io_slurp(FILE *f, const char *name, const char *what, char **buf,
                 size_t *len, drawbar_error *err);

/* Open path for reading with the messages of the CLI ("cannot open", "is a
 * directory"); presets (may be NULL) is the list of preset names and suggest
 * a close one, for "unknown tractor 'x': not a preset ..." */
FILE *dbi_io_open(const char *path, const char *what, const char *presets,
                  const char *suggest, drawbar_error *err);

/* The candidate closest to word when it is a plausible typo, else NULL. */
const char *dbi_nearest(const char *word, const char *const *candidates,
                        size_t n);

/* "a, b, c" into buf. */
void dbi_join(const char *const *words, size_t n, char *buf, size_t len);

/* Shortest "%.Ng" of x that strtod reads back exactly. */
void dbi_format_exact(double x, char *buf, size_t len);

/* "(0, 5] m" for the range of p. */
void dbi_format_range(const drawbar_param *p, char *buf, size_t len);

/* Parse text as a value of p and check its range; on failure -1 and "what
 * is wrong and what is allowed" in msg. */
int dbi_param_value(const drawbar_param *p, const char *text, double *si,
                    char *msg, size_t msglen);

/* The drawbar_*_check functions, called by the readers only through these
 * (ini.c): "FIELD: what is wrong (what is allowed)" into msg. */
int dbi_io_tractor_check(const drawbar_tractor *t, char *msg, size_t n);
int dbi_io_soil_check(const drawbar_soil *s, char *msg, size_t n);
int dbi_io_engine_check(const drawbar_engine *e, char *msg, size_t n);
int dbi_io_gearbox_check(const drawbar_gearbox *g, const drawbar_tractor *t,
                         char *msg, size_t n);
int dbi_io_implement_check(const drawbar_implement *imp, char *msg, size_t n);

/* ---- io_engine.c: [engine], [gearbox], [fuel] and [implement] ------------- */

/* dbi_error_set with DRAWBAR_EINVAL and no value. */
int dbi_io_ferr(drawbar_error *err, const char *file, int line,
                const char *key, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

typedef struct dbi_engine_raw dbi_engine_raw;

/* Keys of the engine sections (and implement files), collected as text while
 * a file is scanned and parsed at its end. */
dbi_engine_raw *dbi_engine_raw_new(const char *file);
void dbi_engine_raw_free(dbi_engine_raw *r);
/* 1 when name is one of engine, gearbox, fuel (mask bit 1u) or implement
 * (bit 2u); then the current section becomes it (*status: DRAWBAR_OK, or
 * an error for a duplicated section). */
int dbi_engine_raw_section(dbi_engine_raw *r, const char *name, int line,
                           unsigned mask, drawbar_error *err, int *status);
int dbi_engine_raw_key(dbi_engine_raw *r, const char *key, const char *value,
                       int line, drawbar_error *err);
/* Skip the keys of the current section (another reader's). */
void dbi_engine_raw_skip(dbi_engine_raw *r);
/* 1 when any of [engine], [gearbox], [fuel] was given. */
int dbi_engine_raw_any(const dbi_engine_raw *r);
int dbi_engine_raw_finish(const dbi_engine_raw *r, const drawbar_tractor *t,
                          drawbar_engine *e, drawbar_gearbox *g,
                          drawbar_error *err);
int dbi_engine_raw_implement(const dbi_engine_raw *r, drawbar_implement_file *f,
                             drawbar_error *err);

/* ---- io_ballast.c: [ballast] ------------------------------------------------- */

int dbi_ballast_key(drawbar_ballast_file *b, const char *file,
                    const char *key, const char *value, int line,
                    drawbar_error *err);

#endif
