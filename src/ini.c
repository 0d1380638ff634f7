/*
 * ini.c -- the one INI reader of drawbar: every tractor, soil, engine and
 * implement file goes through dbi_ini_parse (io_internal.h), so that one set
 * of rules holds for every section of every file kind.
 *
 * Why not inih: Debian's libinih keeps its settings (line buffer of 200
 * bytes, multi-line values, comment prefixes, stop on first error) in
 * process-wide variables that any code in the process may change, and its
 * buffer is far below DRAWBAR_IO_LINE_MAX.  A library with no global state
 * cannot depend on them, and once NUL bytes, UTF-8, long lines, comments,
 * headers and key = value lines are checked here there is nothing left for
 * inih to do.
 */
#define _POSIX_C_SOURCE 200809L /* stat(), S_ISDIR */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "io_internal.h"

/* ---- small text helpers ------------------------------------------------- */

/* Case-insensitive Levenshtein distance (short strings only). */
static size_t edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63)
        return 64;
    size_t row[64];
    for (size_t j = 0; j <= lb; j++)
        row[j] = j;
    for (size_t i = 1; i <= la; i++) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; j++) {
            size_t up = row[j];
            int same = tolower((unsigned char)a[i - 1]) ==
                       tolower((unsigned char)b[j - 1]);
            size_t best = diag + (same ? 0 : 1);
            if (up + 1 < best)
                best = up + 1;
            if (row[j - 1] + 1 < best)
                best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

const char *dbi_nearest(const char *word, const char *const *candidates,
                        size_t n)
{
    const char *best = NULL;
    size_t best_d = (size_t)-1;
    for (size_t i = 0; i < n; i++) {
        size_t d = edit_distance(word, candidates[i]);
        if (d < best_d) {
            best_d = d;
            best = candidates[i];
        }
    }
    size_t len = strlen(word);
    size_t limit = len <= 3 ? 1 : len / 3 + 1;
    return best && best_d <= limit ? best : NULL;
}

void dbi_join(const char *const *words, size_t n, char *buf, size_t len)
{
    buf[0] = '\0';
    size_t used = 0;
    for (size_t i = 0; i < n; i++) {
        int w = snprintf(buf + used, len - used, "%s%s", i ? ", " : "",
                         words[i]);
        if (w < 0 || (size_t)w >= len - used)
            break;
        used += (size_t)w;
    }
}

void dbi_format_exact(double x, char *buf, size_t len)
{
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, len, "%.*g", prec, x);
        if (strtod(buf, NULL) == x)
            return;
    }
    snprintf(buf, len, "%.17g", x);
}

void dbi_format_range(const drawbar_param *p, char *buf, size_t len)
{
    const char *unit = strcmp(p->unit, "-") == 0 ? "" : p->unit;
    snprintf(buf, len, "%c%g, %g%c%s%s", p->min_open ? '(' : '[', p->min,
             p->max, p->max_open ? ')' : ']', *unit ? " " : "", unit);
}

/* The value as written for an out-of-range message, with its SI value when
 * it was given in another unit ("-75 cm (= -0.75 m)"). */
static void shown_value(const drawbar_param *p, const char *text, double v,
                        char *shown, size_t len)
{
    const char *unit = strcmp(p->unit, "-") == 0 ? "" : p->unit;
    const char *t = text;
    while (*t == ' ' || *t == '\t')
        t++;
    size_t tl = strlen(t);
    while (tl > 0 && (t[tl - 1] == ' ' || t[tl - 1] == '\t'))
        tl--;
    if (tl > 64)
        tl = 64;
    char *endp = NULL;
    (void)strtod(t, &endp);
    size_t off = (size_t)(endp - t);
    while (off < tl && (t[off] == ' ' || t[off] == '\t'))
        off++;
    if (off > tl)
        off = tl;
    const char *rest = t + off; /* the unit as written, rl bytes */
    size_t rl = tl - off;
    if (rl == 0)
        snprintf(shown, len, "%.*s%s%s", (int)tl, t, *unit ? " " : "", unit);
    else if (rl == strlen(unit) && !strncmp(rest, unit, rl))
        snprintf(shown, len, "%.*s", (int)tl, t);
    else
        snprintf(shown, len, "%.*s (= %g%s%s)", (int)tl, t, v,
                 *unit ? " " : "", unit);
}

int dbi_param_value(const drawbar_param *p, const char *text, double *si,
                    char *msg, size_t msglen)
{
    double v;
    if (dbi_quantity_parse(text, p->dimension, &v, msg, msglen) != 0)
        return -1;
    if (!dbi_param_in_range(p, v)) {
        char range[96], shown[160];
        dbi_format_range(p, range, sizeof range);
        shown_value(p, text, v, shown, sizeof shown);
        snprintf(msg, msglen, "%s is out of range: allowed %s", shown, range);
        return -1;
    }
    *si = v;
    return 0;
}

/* ---- files -------------------------------------------------------------- */

FILE *dbi_io_open(const char *path, const char *what, const char *presets,
                  const char *suggest, drawbar_error *err)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        int e = errno;
        if ((e == ENOENT || e == ENOTDIR) && presets && suggest)
            dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, path,
                          "unknown %s '%s': not a preset (did you mean '%s'? "
                          "one of: %s) and no file of that name",
                          what, path, suggest, presets);
        else if ((e == ENOENT || e == ENOTDIR) && presets)
            dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, path,
                          "unknown %s '%s': not a preset (one of: %s) and no "
                          "file of that name", what, path, presets);
        else
            dbi_error_set(err, DRAWBAR_EINVAL, path, 0, NULL, NULL,
                          "cannot open %s file: %s", what, strerror(e));
        return NULL;
    }
    if (S_ISDIR(st.st_mode)) {
        dbi_error_set(err, DRAWBAR_EINVAL, path, 0, NULL, NULL,
                      "is a directory, not a %s file (give an INI file%s%s)",
                      what, presets ? " or a preset: " : "",
                      presets ? presets : "");
        return NULL;
    }
    FILE *f = fopen(path, "r");
    if (!f)
        dbi_error_set(err, DRAWBAR_EINVAL, path, 0, NULL, NULL,
                      "cannot read %s file: %s", what, strerror(errno));
    return f;
}

static int count_lines(const char *s, size_t n)
{
    int lines = 1;
    for (size_t i = 0; i < n; i++)
        lines += s[i] == '\n';
    return lines;
}

int dbi_io_slurp(FILE *f, const char *name, const char *what, char **buf,
                 size_t *len, drawbar_error *err)
{
    size_t cap = 4096, n = 0;
    char *b = malloc(cap);
    if (!b)
        return dbi_error_set(err, DRAWBAR_ENOMEM, name, 0, NULL, NULL,
                             "out of memory");
    for (;;) {
        if (n == cap) {
            if (cap > DRAWBAR_IO_FILE_MAX) {
                int line = count_lines(b, DRAWBAR_IO_FILE_MAX);
                free(b);
                return dbi_error_set(err, DRAWBAR_EINVAL, name, line, NULL,
                                     NULL, "file too large (more than %ld "
                                     "bytes): a %s file is a few hundred "
                                     "bytes of text",
                                     (long)DRAWBAR_IO_FILE_MAX, what);
            }
            char *nb = realloc(b, cap * 2);
            if (!nb) {
                free(b);
                return dbi_error_set(err, DRAWBAR_ENOMEM, name, 0, NULL, NULL,
                                     "out of memory");
            }
            b = nb;
            cap *= 2;
        }
        size_t got = fread(b + n, 1, cap - n, f);
        int nul = got > 0 && memchr(b + n, '\0', got) != NULL;
        n += got;
        if (got == 0 || nul)
            break; /* a NUL byte: the reader reports it at its line (an
                      endless /dev/zero is not read on) */
    }
    if (ferror(f)) {
        int line = count_lines(b, n);
        free(b);
        return dbi_error_set(err, DRAWBAR_EINVAL, name, line, NULL, NULL,
                             "read error: %s", strerror(errno));
    }
    if (n > DRAWBAR_IO_FILE_MAX) {
        int line = count_lines(b, DRAWBAR_IO_FILE_MAX);
        free(b);
        return dbi_error_set(err, DRAWBAR_EINVAL, name, line, NULL, NULL,
                             "file too large (more than %ld bytes): a %s file "
                             "is a few hundred bytes of text",
                             (long)DRAWBAR_IO_FILE_MAX, what);
    }
    *buf = b;
    *len = n;
    return DRAWBAR_OK;
}

/* ---- lines ---------------------------------------------------------------- */

/* 1 when s[0..n) is valid UTF-8; *bad gets the offset of the first bad byte. */
static int valid_utf8(const unsigned char *s, size_t n, size_t *bad)
{
    size_t i = 0;
    while (i < n) {
        unsigned char b = s[i];
        size_t len;
        unsigned min, cp;
        if (b < 0x80) {
            i++;
            continue;
        } else if ((b & 0xE0) == 0xC0) {
            len = 2; cp = b & 0x1F; min = 0x80;
        } else if ((b & 0xF0) == 0xE0) {
            len = 3; cp = b & 0x0F; min = 0x800;
        } else if ((b & 0xF8) == 0xF0) {
            len = 4; cp = b & 0x07; min = 0x10000;
        } else {
            *bad = i;
            return 0;
        }
        if (i + len > n) {
            *bad = i;
            return 0;
        }
        for (size_t k = 1; k < len; k++) {
            if ((s[i + k] & 0xC0) != 0x80) {
                *bad = i;
                return 0;
            }
            cp = (cp << 6) | (s[i + k] & 0x3F);
        }
        if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
            *bad = i;
            return 0;
        }
        i += len;
    }
    return 1;
}

char *dbi_ini_trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t'))
        s[--n] = '\0';
    return s;
}

/* One "[name]" header (s starts at '['). */
static int header_line(const dbi_ini_doc *d, char *s, int line,
                       drawbar_error *err)
{
    char *close = strchr(s, ']');
    if (!close)
        return dbi_error_set(err, DRAWBAR_EINVAL, d->file, line, NULL, s,
                             "section header without ']': write it as "
                             "[name], one of %s", d->allowed);
    const char *after = close + 1;
    while (*after == ' ' || *after == '\t')
        after++;
    if (*after && *after != ';' && *after != '#')
        return dbi_error_set(err, DRAWBAR_EINVAL, d->file, line, NULL, after,
                             "unexpected text '%.40s' after the section "
                             "header", after);
    *close = '\0';
    return d->section(d->user, dbi_ini_trim(s + 1), line, err);
}

/* One "key = value" line (or a syntax error). */
static int key_line(const dbi_ini_doc *d, char *s, int line, int in_section,
                    drawbar_error *err)
{
    char *eq = strchr(s, '=');
    if (!eq)
        return dbi_error_set(err, DRAWBAR_EINVAL, d->file, line, NULL, s,
                             "syntax error: expected 'key = value', "
                             "'[section]' or a comment starting with ; or #");
    *eq = '\0';
    char *key = dbi_ini_trim(s), *val = eq + 1;
    for (char *c = val; *c; c++) {
        if (*c == ';' && c > val && (c[-1] == ' ' || c[-1] == '\t')) {
            *c = '\0'; /* " ; comment" after the value */
            break;
        }
    }
    val = dbi_ini_trim(val);
    if (!*key)
        return dbi_error_set(err, DRAWBAR_EINVAL, d->file, line, NULL, val,
                             "missing key name before '='");
    if (!in_section)
        return dbi_error_set(err, DRAWBAR_EINVAL, d->file, line, key, val,
                             "key outside a section: put it under one of %s",
                             d->allowed);
    return d->key(d->user, key, val, line, err);
}

/* Check one physical line s[0..n) and copy it into buf without its CR. */
static int check_line(const dbi_ini_doc *d, const char *s, size_t n, int line,
                      char *buf, drawbar_error *err)
{
    buf[0] = '\0'; /* defined on every return */
    if (memchr(s, '\0', n))
        return dbi_error_set(err, DRAWBAR_EINVAL, d->file, line, NULL, NULL,
                             "NUL byte in the file: expected UTF-8 text (is "
                             "this a binary file?)");
    if (n > 0 && s[n - 1] == '\r')
        n--;
    if (n > DRAWBAR_IO_LINE_MAX) /* before the copy: buf has room for this */
        return dbi_error_set(err, DRAWBAR_EINVAL, d->file, line, NULL, NULL,
                             "line too long (%zu characters): at most %d are "
                             "allowed", n, DRAWBAR_IO_LINE_MAX);
    size_t bad;
    if (!valid_utf8((const unsigned char *)s, n, &bad))
        return dbi_error_set(err, DRAWBAR_EINVAL, d->file, line, NULL, NULL,
                             "invalid byte 0x%02x at column %zu: the file "
                             "must be UTF-8 text",
                             (unsigned)(unsigned char)s[bad], bad + 1);
    memcpy(buf, s, n);
    buf[n] = '\0';
    return DRAWBAR_OK;
}

int dbi_ini_parse(const dbi_ini_doc *d, int *nlines, drawbar_error *err)
{
    char *buf = calloc(1, DRAWBAR_IO_LINE_MAX + 2); /* zeroed: defined for the analyser */
    if (!buf)
        return dbi_error_set(err, DRAWBAR_ENOMEM, d->file, 0, NULL, NULL,
                             "out of memory while reading");
    size_t pos = 0;
    int line = 0, in_section = 0, st = DRAWBAR_OK;
    while (st == DRAWBAR_OK && pos < d->len) {
        const char *s = d->text + pos;
        const char *nl = memchr(s, '\n', d->len - pos);
        size_t n = nl ? (size_t)(nl - s) : d->len - pos;
        pos += n + (nl != NULL);
        line++;
        st = check_line(d, s, n, line, buf, err);
        if (st != DRAWBAR_OK)
            break;
        char *t = buf;
        if (line == 1 && strncmp(t, "\xEF\xBB\xBF", 3) == 0)
            t += 3; /* a byte order mark */
        t = dbi_ini_trim(t);
        if (!*t || *t == ';' || *t == '#')
            continue;
        if (*t == '[') {
            st = header_line(d, t, line, err);
            in_section = 1;
        } else {
            st = key_line(d, t, line, in_section, err);
        }
    }
    free(buf);
    if (st == DRAWBAR_OK && line == 0)
        st = dbi_error_set(err, DRAWBAR_EINVAL, d->file, 1, NULL, NULL,
                           "empty file: expected %s with their keys",
                           d->allowed);
    if (nlines)
        *nlines = line;
    return st;
}

/* ---- the whole-object checks: the one place the readers call them ---------- */

/* The check's status; its message (without file and line, which the readers
 * add) into msg. */
static int check_msg(int st, const drawbar_error *e, char *msg, size_t n)
{
    if (st != DRAWBAR_OK)
        dbi_copy_text(msg, n, e->message);
    else if (n)
        msg[0] = '\0';
    return st;
}

int dbi_io_tractor_check(const drawbar_tractor *t, char *msg, size_t n)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    return check_msg(drawbar_tractor_check(t, &e), &e, msg, n);
}

int dbi_io_soil_check(const drawbar_soil *s, char *msg, size_t n)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    return check_msg(drawbar_soil_check(s, &e), &e, msg, n);
}

int dbi_io_engine_check(const drawbar_engine *e, char *msg, size_t n)
{
    drawbar_error r = DRAWBAR_ERROR_INIT;
    return check_msg(drawbar_engine_check(e, &r), &r, msg, n);
}

int dbi_io_gearbox_check(const drawbar_gearbox *g, const drawbar_tractor *t,
                         char *msg, size_t n)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    return check_msg(drawbar_gearbox_check(g, t, &e), &e, msg, n);
}

int dbi_io_implement_check(const drawbar_implement *imp, char *msg, size_t n)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    return check_msg(drawbar_implement_check(imp, &e), &e, msg, n);
}
