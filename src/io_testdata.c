/*
 * io_testdata.c -- the CSV reader of test data (drawbar calibrate /
 * validate; see drawbar_io.h).  The input is read one line at a time
 * (memory: the rows and one line); libcsv parses each line (strict mode: a
 * stray quote is an error); this file checks names, counts, numbers, ranges
 * and the DRAWBAR_TESTDATA_* limits and keeps the line number of every row
 * for the messages.  A test id is stored once, the rows hold its index.
 */
#define _POSIX_C_SOURCE 200809L /* getline() */
#include "io_internal.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <csv.h>

static const char *const col_names[DRAWBAR_NCOLS] = {
    "F_DP", "F_DP_over_W", "eta_T", "v", "M_e", "omega_e", "s_f", "s_r",
    "K_T", "M_f", "M_r", "W", "s", "H", "M", "z"};

/* Which kind each column belongs to. */
static const int col_kind[DRAWBAR_NCOLS] = {
    DRAWBAR_DATA_TRACTOR, DRAWBAR_DATA_TRACTOR, DRAWBAR_DATA_TRACTOR, DRAWBAR_DATA_TRACTOR,
    DRAWBAR_DATA_TRACTOR, DRAWBAR_DATA_TRACTOR, DRAWBAR_DATA_TRACTOR, DRAWBAR_DATA_TRACTOR,
    DRAWBAR_DATA_TRACTOR, DRAWBAR_DATA_TRACTOR, DRAWBAR_DATA_TRACTOR, DRAWBAR_DATA_WHEEL,
    DRAWBAR_DATA_WHEEL, DRAWBAR_DATA_WHEEL, DRAWBAR_DATA_WHEEL, DRAWBAR_DATA_WHEEL};

const char *drawbar_data_col_name(int c)
{
    return c >= 0 && c < DRAWBAR_NCOLS ? col_names[c] : NULL;
}

#define MAX_FIELDS DRAWBAR_TESTDATA_FIELDS_MAX
#define MAX_FILE ((size_t)DRAWBAR_IO_CSV_MAX)

/* Fields of the line being parsed. */
typedef struct {
    char *field[MAX_FIELDS];
    int nfields;
    int too_many;
    int nomem;
} line_fields;

static void on_field(void *s, size_t len, void *data)
{
    line_fields *lf = data;
    if (lf->nfields >= MAX_FIELDS) {
        lf->too_many = 1;
        return;
    }
    char *f = malloc(len + 1);
    if (!f) {
        lf->nomem = 1;
        return;
    }
    if (len)
        memcpy(f, s, len);
    f[len] = '\0';
    lf->field[lf->nfields++] = f;
}

static void on_record(int c, void *data)
{
    (void)c;
    (void)data;
}

static void fields_clear(line_fields *lf)
{
    for (int i = 0; i < lf->nfields; i++)
        free(lf->field[i]);
    memset(lf, 0, sizeof *lf);
}

static int errf(char *err, size_t len, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static int errf(char *err, size_t len, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, len, fmt, ap);
    va_end(ap);
    return -1;
}

/* Trim leading and trailing white space in place. */
static char *trim(char *s)
{
    while (*s && isspace((unsigned char)*s))
        s++;
    size_t n = strlen(s);
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        s[--n] = '\0';
    return s;
}

static int col_index(const char *name)
{
    for (int c = 0; c < DRAWBAR_NCOLS; c++)
        if (strcmp(name, col_names[c]) == 0)
            return c;
    return -1;
}

static const char *valid_columns(int kind)
{
    return kind == DRAWBAR_DATA_TRACTOR
               ? "test, F_DP or F_DP_over_W, eta_T or v+M_e+omega_e, s_f, s_r, "
                 "K_T, M_f, M_r"
               : "test, W, s, H, M, z";
}

/* Range check of one value; NULL when fine, else what is allowed. */
static const char *range_error(int c, double x)
{
    switch (c) {
    case DRAWBAR_COL_F_DP:
    case DRAWBAR_COL_F_DP_OVER_W:
        return x > 0 ? NULL : "a drawbar test point needs a positive pull";
    case DRAWBAR_COL_ETA_T:
        return x > 0 && x <= 1 ? NULL : "eta_T must be in (0, 1]";
    case DRAWBAR_COL_V:
    case DRAWBAR_COL_M_E:
    case DRAWBAR_COL_OMEGA_E:
        return x > 0 ? NULL : "must be positive";
    case DRAWBAR_COL_S_F:
    case DRAWBAR_COL_S_R:
    case DRAWBAR_COL_S:
        return x > -1 && x <= 1 ? NULL : "a slip must be in (-1, 1] (a fraction, not %)";
    case DRAWBAR_COL_K_T:
        return NULL;
    case DRAWBAR_COL_W:
        return x > 0 ? NULL : "the wheel load must be positive";
    case DRAWBAR_COL_Z:
        return x >= 0 ? NULL : "a sinkage cannot be negative";
    default:
        return NULL;
    }
}

/* 1 when the column must have a value at every row. */
static int required(const drawbar_testdata *d, int c)
{
    if (d->kind == DRAWBAR_DATA_TRACTOR)
        return c == DRAWBAR_COL_F_DP || c == DRAWBAR_COL_F_DP_OVER_W || c == DRAWBAR_COL_ETA_T
            || c == DRAWBAR_COL_V || c == DRAWBAR_COL_M_E || c == DRAWBAR_COL_OMEGA_E;
    return c == DRAWBAR_COL_W || c == DRAWBAR_COL_S;
}

int drawbar_testdata_test_index(const drawbar_testdata *d, const char *id)
{
    for (int i = 0; i < d->ntests; i++)
        if (strcmp(d->tests[i], id) == 0)
            return i;
    return -1;
}

void drawbar_testdata_free(drawbar_testdata *d)
{
    if (!d)
        return;
    free(d->rows);
    free(d->tests);
    memset(d, 0, sizeof *d);
}

/* Check the header: names, duplicates, kind, required columns. */
static int header(drawbar_testdata *d, line_fields *lf, int *map, int *test_col,
                  int hl, char *err, size_t len)
{
    char p[1100];
    snprintf(p, sizeof p, "%s:%d", d->path, hl);
    *test_col = -1;
    for (int i = 0; i < lf->nfields; i++) {
        char *name = trim(lf->field[i]);
        if (i == 0 && (unsigned char)name[0] == 0xEF
            && (unsigned char)name[1] == 0xBB && (unsigned char)name[2] == 0xBF)
            name = trim(name + 3); /* UTF-8 byte order mark */
        for (int j = 0; j < i; j++) {
            const char *prev = map[j] >= 0 ? col_names[map[j]]
                             : map[j] == -2 ? "test" : "";
            if (strcmp(prev, name) == 0)
                return errf(err, len, "%s: column %s appears twice (columns "
                            "%d and %d): every column name may appear once",
                            p, name, j + 1, i + 1);
        }
        if (strcmp(name, "test") == 0) {
            map[i] = -2;
            *test_col = i;
            d->has_test = 1;
            continue;
        }
        if (name[0] == '\0')
            return errf(err, len, "%s: column %d has no name (valid: %s)", p,
                        i + 1, valid_columns(d->kind));
        int c = col_index(name);
        if (c < 0)
            return errf(err, len, "%s: column %d: unknown column '%s' "
                        "(valid: %s; values in SI units, no unit in the name)",
                        p, i + 1, name, valid_columns(d->kind));
        if (col_kind[c] != d->kind)
            return errf(err, len, "%s: column %s: %s", p, name,
                        d->kind == DRAWBAR_DATA_TRACTOR
                            ? "is a single-wheel column: for single-wheel data "
                              "give --radius and --width"
                            : "is a tractor-test column: single-wheel data "
                              "have columns W, s, H, M, z");
        map[i] = c;
        d->has[c] = 1;
    }
    if (d->kind == DRAWBAR_DATA_TRACTOR) {
        if (d->has[DRAWBAR_COL_F_DP] && d->has[DRAWBAR_COL_F_DP_OVER_W])
            return errf(err, len, "%s: columns F_DP and F_DP_over_W: give "
                        "one of them, not both", p);
        if (!d->has[DRAWBAR_COL_F_DP] && !d->has[DRAWBAR_COL_F_DP_OVER_W])
            return errf(err, len, "%s: missing column F_DP (drawbar pull, N) "
                        "or F_DP_over_W", p);
        int raw = d->has[DRAWBAR_COL_V] + d->has[DRAWBAR_COL_M_E] + d->has[DRAWBAR_COL_OMEGA_E];
        if (d->has[DRAWBAR_COL_ETA_T] && raw)
            return errf(err, len, "%s: columns eta_T and v/M_e/omega_e: give "
                        "eta_T or the raw channels it is computed from, not both",
                        p);
        if (!d->has[DRAWBAR_COL_ETA_T] && raw == 0)
            return errf(err, len, "%s: missing column eta_T (or the raw "
                        "channels v, M_e and omega_e)", p);
        if (!d->has[DRAWBAR_COL_ETA_T] && raw < 3)
            return errf(err, len, "%s: missing column %s: eta_T = F_DP v / "
                        "(M_e omega_e) needs v, M_e and omega_e", p,
                        !d->has[DRAWBAR_COL_V] ? "v" : !d->has[DRAWBAR_COL_M_E] ? "M_e"
                                                                        : "omega_e");
    } else {
        if (!d->has[DRAWBAR_COL_W])
            return errf(err, len, "%s: missing column W (vertical load on the "
                        "wheel, N)", p);
        if (!d->has[DRAWBAR_COL_S])
            return errf(err, len, "%s: missing column s (slip)", p);
        if (!d->has[DRAWBAR_COL_H] && !d->has[DRAWBAR_COL_M] && !d->has[DRAWBAR_COL_Z])
            return errf(err, len, "%s: missing measured column: give at least "
                        "one of H (N), M (N m), z (m)", p);
    }
    return 0;
}

/* The index of test id text in d->tests, added when new (the rows hold
 * the index: an id is stored once).  Rows of one test usually follow each
 * other, so the last id is tried first. */
static int test_id(drawbar_testdata *d, const char *text, int line, char *err,
                   size_t len)
{
    if (d->ntests > 0 && strcmp(d->tests[d->ntests - 1], text) == 0)
        return d->ntests - 1;
    int k = drawbar_testdata_test_index(d, text);
    if (k >= 0)
        return k;
    if (d->ntests >= DRAWBAR_TESTDATA_TESTS_MAX)
        return errf(err, len, "%s:%d: column test: test limit reached: at "
                    "most %d distinct test ids (DRAWBAR_TESTDATA_TESTS_MAX)",
                    d->path, line, DRAWBAR_TESTDATA_TESTS_MAX);
    char(*t)[DRAWBAR_TEST_ID_MAX] =
        realloc(d->tests, (size_t)(d->ntests + 1) * sizeof *t);
    if (!t)
        return errf(err, len, "out of memory");
    d->tests = t;
    strcpy(d->tests[d->ntests], text);
    return d->ntests++;
}

static int data_row(drawbar_testdata *d, line_fields *lf, const int *map,
                    int ncols, int line, char *err, size_t len)
{
    const char *p = d->path;
    if (lf->nfields != ncols)
        return errf(err, len, "%s:%d: the row has %d fields, the header %d", p,
                    line, lf->nfields, ncols);
    drawbar_data_row *r = &d->rows[d->n];
    memset(r, 0, sizeof *r);
    r->line = line;
    r->test = -1;
    for (int c = 0; c < DRAWBAR_NCOLS; c++)
        r->v[c] = NAN;
    for (int i = 0; i < ncols; i++) {
        char *text = trim(lf->field[i]);
        if (map[i] == -2) {
            if (text[0] == '\0')
                return errf(err, len, "%s:%d: column test: empty test id", p,
                            line);
            if (strlen(text) >= DRAWBAR_TEST_ID_MAX)
                return errf(err, len, "%s:%d: column test: id longer than %d "
                            "characters", p, line, DRAWBAR_TEST_ID_MAX - 1);
            for (const char *q = text; *q; q++)
                if (!isalnum((unsigned char)*q) && *q != '-' && *q != '_'
                    && *q != '.')
                    return errf(err, len, "%s:%d: column test: '%s': a test id "
                                "may hold letters, digits, '-', '_' and '.'",
                                p, line, text);
            if ((r->test = test_id(d, text, line, err, len)) < 0)
                return -1;
            continue;
        }
        int c = map[i];
        const char *name = col_names[c];
        if (text[0] == '\0') {
            if (required(d, c))
                return errf(err, len, "%s:%d: column %s: empty cell: %s is "
                            "needed at every row", p, line, name, name);
            continue;
        }
        char *end;
        errno = 0;
        double x = strtod(text, &end);
        if (end == text || *end != '\0')
            return errf(err, len, "%s:%d: column %s: '%s' is not a number "
                        "(plain SI value, e.g. 27500 or 2.75e4)", p, line,
                        name, text);
        if (!isfinite(x))
            return errf(err, len, "%s:%d: column %s: '%s': NaN and infinity "
                        "are not allowed (leave the cell empty when not "
                        "measured)", p, line, name, text);
        if (errno == ERANGE && fabs(x) > 1.0)
            return errf(err, len, "%s:%d: column %s: '%s' is out of range", p,
                        line, name, text);
        const char *why = range_error(c, x);
        if (why)
            return errf(err, len, "%s:%d: column %s: %g: %s", p, line, name, x,
                        why);
        r->v[c] = x;
    }
    d->n++;
    return 0;
}

/* The state of one read: the parser, the header's column map, the line
 * being parsed.  Lines are handed over one at a time (read_line), so the
 * memory is the rows and one line, never the whole file. */
typedef struct {
    drawbar_testdata *d;
    struct csv_parser parser;
    line_fields lf;
    int map[MAX_FIELDS], ncols, have_header, line;
    size_t cap; /* rows allocated */
} reader;

static int reader_start(reader *R, const char *path, int kind,
                        drawbar_testdata *d, char *err, size_t errlen)
{
    memset(R, 0, sizeof *R);
    memset(d, 0, sizeof *d);
    R->d = d;
    d->kind = kind;
    snprintf(d->path, sizeof d->path, "%s", path);
    if (csv_init(&R->parser, CSV_STRICT | CSV_STRICT_FINI | CSV_APPEND_NULL) != 0)
        return errf(err, errlen, "out of memory");
    return 0;
}

/* Room for one more row: the array doubles (memory ~ the rows read). */
static int grow_rows(reader *R, char *err, size_t errlen)
{
    drawbar_testdata *d = R->d;
    if (d->n < R->cap)
        return 0;
    if (d->n >= DRAWBAR_TESTDATA_ROWS_MAX)
        return errf(err, errlen, "%s:%d: row limit reached: at most %ld data "
                    "rows (DRAWBAR_TESTDATA_ROWS_MAX)", d->path, R->line,
                    (long)DRAWBAR_TESTDATA_ROWS_MAX);
    size_t cap = R->cap ? 2 * R->cap : 256;
    drawbar_data_row *r = realloc(d->rows, cap * sizeof *r);
    if (!r)
        return errf(err, errlen, "out of memory");
    d->rows = r;
    R->cap = cap;
    return 0;
}

/* One line (l bytes at s, no line end; s[l] may be overwritten). */
static int read_line(reader *R, char *s, size_t l, char *err, size_t errlen)
{
    drawbar_testdata *d = R->d;
    R->line++;
    if (l > 0 && s[l - 1] == '\r')
        l--;
    if (l > DRAWBAR_TESTDATA_LINE_MAX)
        return errf(err, errlen, "%s:%d: line too long: more than %d "
                    "characters (DRAWBAR_TESTDATA_LINE_MAX)", d->path, R->line,
                    DRAWBAR_TESTDATA_LINE_MAX);
    if (memchr(s, '\0', l))
        return errf(err, errlen, "%s: holds a NUL byte: not a text CSV file",
                    d->path);
    s[l] = '\0';
    const char *t = s;
    while (*t && isspace((unsigned char)*t))
        t++;
    if (*t == '\0' || *t == '#')
        return 0;
    fields_clear(&R->lf);
    if (csv_parse(&R->parser, s, l, on_field, on_record, &R->lf) != l
        || csv_fini(&R->parser, on_field, on_record, &R->lf) != 0)
        return errf(err, errlen, "%s:%d: bad CSV: %s (a quoted field must be "
                    "closed on the same line)", d->path, R->line,
                    csv_strerror(csv_error(&R->parser)));
    if (R->lf.nomem)
        return errf(err, errlen, "out of memory");
    if (R->lf.too_many)
        return errf(err, errlen, "%s:%d: more than %d fields (DRAWBAR_TESTDATA_FIELDS_MAX)",
                    d->path, R->line, MAX_FIELDS);
    if (!R->have_header) {
        int test_col;
        R->ncols = R->lf.nfields;
        R->have_header = 1;
        return header(d, &R->lf, R->map, &test_col, R->line, err, errlen);
    }
    if (grow_rows(R, err, errlen) != 0)
        return -1;
    return data_row(d, &R->lf, R->map, R->ncols, R->line, err, errlen);
}

/* The end of a read: the final checks; on failure *d is released. */
static int reader_finish(reader *R, int rc, char *err, size_t errlen)
{
    drawbar_testdata *d = R->d;
    fields_clear(&R->lf);
    csv_free(&R->parser);
    if (rc == 0 && !R->have_header)
        rc = errf(err, errlen, "%s: empty file: need a header row such as %s",
                  d->path, d->kind == DRAWBAR_DATA_TRACTOR ? "F_DP,eta_T"
                                                           : "W,s,H,M,z");
    if (rc == 0 && d->n == 0)
        rc = errf(err, errlen, "%s: no data rows after the header", d->path);
    if (rc != 0) {
        drawbar_testdata_free(d);
        return -1;
    }
    if (d->n < R->cap) { /* give back the unused part of the last doubling */
        drawbar_data_row *r = realloc(d->rows, d->n * sizeof *r);
        if (r)
            d->rows = r;
    }
    return 0;
}

/* The lines of buf (len bytes), each copied into one reused line buffer. */
static int read_buffer_lines(reader *R, const char *buf, size_t len,
                             char *err, size_t errlen)
{
    char *line = NULL;
    size_t cap = 0, pos = 0;
    int rc = 0;
    while (rc == 0 && pos < len) {
        const char *nl = memchr(buf + pos, '\n', len - pos);
        size_t l = nl ? (size_t)(nl - (buf + pos)) : len - pos;
        size_t keep = l > DRAWBAR_TESTDATA_LINE_MAX + 1
                          ? DRAWBAR_TESTDATA_LINE_MAX + 2 : l;
        if (keep + 1 > cap) {
            char *nb = realloc(line, keep + 1);
            if (!nb) {
                rc = errf(err, errlen, "out of memory");
                break;
            }
            line = nb;
            cap = keep + 1;
        }
        memcpy(line, buf + pos, keep);
        rc = read_line(R, line, keep, err, errlen);
        pos += l + (nl != NULL);
    }
    free(line);
    return rc;
}

/* The lines of f, read one at a time (getline: the buffer grows to the
 * longest line, which read_line bounds). */
static int read_file_lines(reader *R, FILE *f, char *err, size_t errlen)
{
    char *line = NULL;
    size_t cap = 0, total = 0;
    ssize_t got;
    int rc = 0;
    while (rc == 0 && (got = getline(&line, &cap, f)) >= 0) {
        total += (size_t)got;
        if (total > (size_t)DRAWBAR_IO_CSV_MAX) {
            rc = errf(err, errlen, "%s: file too large: more than %ld MB "
                      "(DRAWBAR_IO_CSV_MAX)", R->d->path,
                      (long)(DRAWBAR_IO_CSV_MAX >> 20));
            break;
        }
        size_t l = (size_t)got;
        if (l > 0 && line[l - 1] == '\n')
            l--;
        rc = read_line(R, line, l, err, errlen);
    }
    if (rc == 0 && ferror(f))
        rc = errf(err, errlen, "%s: read error: %s", R->d->path,
                  strerror(errno));
    if (rc == 0 && !line && !feof(f))
        rc = errf(err, errlen, "out of memory");
    free(line);
    return rc;
}

/* The message "PATH:LINE: column KEY: what" into err, with its parts. */
static int fill_error(drawbar_error *err, const char *path, const char *msg)
{
    const char *m = msg;
    int line = 0;
    char key[DRAWBAR_ERROR_KEY_MAX] = "";
    size_t pl = strlen(path);
    int has_file = strncmp(m, path, pl) == 0 && m[pl] == ':';
    if (has_file) {
        m += pl + 1;
        char *end;
        long l = strtol(m, &end, 10);
        if (end != m && *end == ':' && l > 0 && l < 1000000000) {
            line = (int)l;
            m = end + 1;
        }
        while (*m == ' ')
            m++;
    }
    if (!strncmp(m, "column ", 7)) {
        size_t k = strcspn(m + 7, ":");
        if (k < sizeof key) {
            memcpy(key, m + 7, k);
            key[k] = '\0';
        }
    }
    /* the offending cell, where the message quotes it: ": 'abc' ..." */
    char value[DRAWBAR_ERROR_VALUE_MAX] = "";
    const char *q = strstr(m, ": '");
    if (key[0] && q) {
        const char *close = strchr(q + 3, '\'');
        size_t k = close ? (size_t)(close - (q + 3)) : 0;
        if (close && k < sizeof value) {
            memcpy(value, q + 3, k);
            value[k] = '\0';
        }
    }
    dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, value, "%s", msg);
    if (err) {
        if (!strcmp(msg, "out of memory"))
            err->status = DRAWBAR_ENOMEM;
        dbi_copy_text(err->file, sizeof err->file, has_file ? path : "");
        err->line = line;
        dbi_copy_text(err->key, sizeof err->key, key);
    }
    return err ? err->status : DRAWBAR_EINVAL;
}

int drawbar_testdata_read_buffer(const char *buf, size_t len, const char *name,
                                 int kind, drawbar_testdata *d,
                                 drawbar_error *err)
{
    char msg[1024];
    if (!name)
        name = "(memory)";
    if (!d)
        return dbi_error_set(err, DRAWBAR_EINVAL, name, 0, NULL, NULL,
                             "no test data to fill");
    if (len > MAX_FILE)
        return dbi_error_set(err, DRAWBAR_EINVAL, name, 0, NULL, NULL,
                             "file too large: more than %ld MB "
                             "(DRAWBAR_IO_CSV_MAX)",
                             (long)(DRAWBAR_IO_CSV_MAX >> 20));
    if (len && !buf)
        return dbi_error_set(err, DRAWBAR_EINVAL, name, 0, NULL, NULL,
                             "no buffer");
    reader R;
    int rc = reader_start(&R, name, kind, d, msg, sizeof msg);
    if (rc == 0)
        rc = reader_finish(&R, read_buffer_lines(&R, buf, len, msg, sizeof msg),
                           msg, sizeof msg);
    return rc == 0 ? DRAWBAR_OK : fill_error(err, name, msg);
}

int drawbar_testdata_read_path(const char *path, int kind, drawbar_testdata *d,
                               drawbar_error *err)
{
    char msg[1024];
    if (!path || !d)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "no test data file");
    memset(d, 0, sizeof *d);
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(msg, sizeof msg, "%s: cannot open: %s", path, strerror(errno));
        return fill_error(err, path, msg);
    }
    reader R;
    int rc = reader_start(&R, path, kind, d, msg, sizeof msg);
    if (rc == 0)
        rc = reader_finish(&R, read_file_lines(&R, f, msg, sizeof msg), msg,
                           sizeof msg);
    fclose(f);
    return rc == 0 ? DRAWBAR_OK : fill_error(err, path, msg);
}

int drawbar_testdata_eta_T(const drawbar_testdata *d, const drawbar_data_row *r,
                           double W, double *eta_T, drawbar_error *err)
{
    if (!d || !r || !eta_T)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "no test data row");
    if (d->has[DRAWBAR_COL_ETA_T]) {
        *eta_T = r->v[DRAWBAR_COL_ETA_T];
        return DRAWBAR_OK;
    }
    double F = d->has[DRAWBAR_COL_F_DP] ? r->v[DRAWBAR_COL_F_DP]
                                        : r->v[DRAWBAR_COL_F_DP_OVER_W] * W;
    double eta = F * r->v[DRAWBAR_COL_V]
               / (r->v[DRAWBAR_COL_M_E] * r->v[DRAWBAR_COL_OMEGA_E]);
    if (!(eta > 0 && eta <= 1))
        return dbi_error_set(err, DRAWBAR_EINVAL, d->path, r->line,
                             "columns v, M_e, omega_e", NULL,
                             "eta_T = F_DP v / (M_e omega_e) = %.4g is outside "
                             "(0, 1]: check the units (SI: m/s, N m, rad/s)",
                             eta);
    *eta_T = eta;
    return DRAWBAR_OK;
}
