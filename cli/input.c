/*
 * input.c -- tractors and soils from preset names or INI files, --set
 * overrides, and writing INI files that read back bit for bit.
 *
 * Parsing uses inih's ini_parse_stream() with our own fgets-style reader.
 * The reader counts lines (the handler of this inih build gets no line
 * number), rejects what inih would silently mangle (NUL bytes, invalid
 * UTF-8, lines longer than inih's buffer, which inih would split into two
 * "lines") and tracks [section] headers itself so that unknown, duplicated
 * and empty sections are reported with their line.  Every message has the
 * form "FILE:LINE: KEY: what is wrong and what is allowed".
 *
 * inih is configured through its runtime globals (ini_allow_multiline and
 * friends) before every parse: this file is CLI code, not library code, and
 * the CLI is single-threaded.
 */
#define _POSIX_C_SOURCE 200809L /* stat(), S_ISDIR */
#include "input.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <ini.h>

#include "units.h"

/* ---- small helpers -------------------------------------------------- */

#if defined(__GNUC__)
#define PRINTF_LIKE(a, b) __attribute__((format(printf, a, b)))
#else
#define PRINTF_LIKE(a, b)
#endif

static void set_error(cli_error *err, const char *fmt, ...) PRINTF_LIKE(2, 3);
static void set_error(cli_error *err, const char *fmt, ...)
{
    if (!err)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
}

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

/* The candidate closest to word, if it is close enough to be a plausible
 * typo; NULL otherwise. */
static const char *nearest(const char *word, const char *const *candidates,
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

/* "%c%g, %g%c unit" for the range of p, e.g. "(0, 5] m". */
static void format_range(const drawbar_param *p, char *buf, size_t len)
{
    const char *unit = strcmp(p->unit, "-") == 0 ? "" : p->unit;
    snprintf(buf, len, "%c%g, %g%c%s%s", p->min_open ? '(' : '[', p->min,
             p->max, p->max_open ? ')' : ']', *unit ? " " : "", unit);
}

static int in_range(const drawbar_param *p, double v)
{
    if (!isfinite(v))
        return 0;
    if (p->min_open ? !(v > p->min) : !(v >= p->min))
        return 0;
    if (p->max_open ? !(v < p->max) : !(v <= p->max))
        return 0;
    return 1;
}

static const drawbar_param *find_param(const drawbar_param *table, size_t n,
                                       const char *name)
{
    for (size_t i = 0; i < n; i++)
        if (strcmp(table[i].name, name) == 0)
            return &table[i];
    return NULL;
}

/*
 * Parse text as a value of parameter p and check its range.  On failure
 * writes "what is wrong and what is allowed" (without the KEY: prefix) into
 * msg and returns -1.
 */
static int parse_value(const drawbar_param *p, const char *text, double *si,
                       char *msg, size_t msglen)
{
    char perr[256];
    double v;
    if (cli_parse_quantity(text, p->dimension, &v, perr, sizeof perr) != 0) {
        snprintf(msg, msglen, "%s", perr);
        return -1;
    }
    if (!in_range(p, v)) {
        char range[96];
        format_range(p, range, sizeof range);
        /* Quote the value as written; add the SI value when it was given
         * in another unit ("-75 cm (= -0.75 m)"). */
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
        char shown[160];
        if (rl == 0)
            snprintf(shown, sizeof shown, "%.*s%s%s", (int)tl, t,
                     *unit ? " " : "", unit);
        else if (rl == strlen(unit) && !strncmp(rest, unit, rl))
            snprintf(shown, sizeof shown, "%.*s", (int)tl, t);
        else
            snprintf(shown, sizeof shown, "%.*s (= %g%s%s)", (int)tl, t, v,
                     *unit ? " " : "", unit);
        snprintf(msg, msglen, "%s is out of range: allowed %s", shown, range);
        return -1;
    }
    *si = v;
    return 0;
}

/* Shortest "%.Ng" representation of x that strtod reads back exactly. */
static void format_exact(double x, char *buf, size_t len)
{
    for (int prec = 15; prec <= 17; prec++) {
        snprintf(buf, len, "%.*g", prec, x);
        if (strtod(buf, NULL) == x)
            return;
    }
    snprintf(buf, len, "%.17g", x);
}

/* ---- the parse context ---------------------------------------------- */

enum file_kind { KIND_TRACTOR, KIND_SOIL };
enum section_id { SEC_NONE = -1, SEC_TRACTOR, SEC_FRONT, SEC_REAR, SEC_SOIL,
                  N_SECTIONS, SEC_DELEGATED = 100 };

/* Sections of a tractor file that other readers own (engine_input.h reads
 * [engine], [gearbox], [fuel]; [ballast] is reserved): this reader skips
 * their keys. */
int cli_input_delegated_section(const char *name)
{
    static const char *const delegated[] = {"engine", "gearbox", "fuel",
                                            "ballast"};
    for (size_t i = 0; i < sizeof delegated / sizeof delegated[0]; i++)
        if (strcmp(name, delegated[i]) == 0)
            return 1;
    return 0;
}

static const char *const section_names[N_SECTIONS] = {
    "tractor", "front_tyres", "rear_tyres", "soil"};

#define MAX_KEYS 48
#define LINE_BUF 4096
/* A tractor or soil file is a few hundred bytes: reading stops with an
 * error beyond this, so that an endless stream (/dev/zero, a pipe without
 * newlines) cannot hang the reader. */
#define FILE_MAX (1L << 20)

typedef struct {
    const char *file; /* name for messages */
    FILE *fp;
    enum file_kind kind;
    int lineno;       /* the line last handed to inih */
    int eof;
    long bytes;       /* bytes read so far, at most FILE_MAX + 1 */
    cli_error *err;
    int error_line;   /* line of the first error (0: none) */
    int section;      /* enum section_id of the current section */
    int section_line[N_SECTIONS];
    int nkeys;        /* key = value lines seen */
    /* Values by parameter index: tractor table (tyre keys map to r_f, b_f,
     * r_r, b_r), or soil table. */
    const drawbar_param *table;
    size_t ntable;
    double value[MAX_KEYS];
    int line[MAX_KEYS];
    /* "designation = 600/65R38" of [front_tyres] (0) and [rear_tyres] (1):
     * section width (m), aspect ratio (-), rim diameter (m), line */
    double des_width[2], des_aspect[2], des_rim[2];
    int des_line[2];
    /* "wheel_model = brixius" of [tractor]: enum drawbar_wheel_model and
     * its line (0: not given, the Wong-Reece wheel) */
    int wheel_model;
    int wheel_model_line;
    char buf[LINE_BUF];
} parse_ctx;

static void ctx_error(parse_ctx *c, int line, const char *fmt, ...)
    PRINTF_LIKE(3, 4);
static void ctx_error(parse_ctx *c, int line, const char *fmt, ...)
{
    if (c->error_line)
        return; /* keep the first */
    c->error_line = line > 0 ? line : 1;
    char body[900];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    set_error(c->err, "%s:%d: %s", c->file, c->error_line, body);
}

static int param_index(const parse_ctx *c, const char *name)
{
    for (size_t i = 0; i < c->ntable; i++)
        if (strcmp(c->table[i].name, name) == 0)
            return (int)i;
    return -1;
}

/* 1 when the UTF-8 sequence s[0..n) is valid; *bad gets the offset of the
 * first invalid byte. */
static int valid_utf8(const unsigned char *s, size_t n, size_t *bad)
{
    size_t i = 0;
    while (i < n) {
        unsigned char b = s[i];
        size_t len;
        unsigned min;
        unsigned cp;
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

/* Which sections a file of this kind may have. */
static int section_allowed(const parse_ctx *c, int id)
{
    if (c->kind == KIND_SOIL)
        return id == SEC_SOIL;
    return id == SEC_TRACTOR || id == SEC_FRONT || id == SEC_REAR;
}

static const char *allowed_sections(const parse_ctx *c)
{
    return c->kind == KIND_SOIL ? "[soil]"
                                : "[tractor], [front_tyres], [rear_tyres]";
}

/* Track a [section] header line (already stripped of blanks). */
static void section_header(parse_ctx *c, const char *s)
{
    const char *close = strchr(s, ']');
    if (!close) {
        ctx_error(c, c->lineno,
                  "section header without ']': write it as [name], one of %s",
                  allowed_sections(c));
        return;
    }
    const char *after = close + 1;
    while (*after == ' ' || *after == '\t')
        after++;
    if (*after && *after != ';' && *after != '#') {
        ctx_error(c, c->lineno,
                  "unexpected text '%.40s' after the section header", after);
        return;
    }
    const char *name = s + 1;
    while (*name == ' ' || *name == '\t')
        name++;
    size_t len = (size_t)(close - name);
    while (len > 0 && (name[len - 1] == ' ' || name[len - 1] == '\t'))
        len--;
    char sec[64];
    if (len >= sizeof sec)
        len = sizeof sec - 1;
    memcpy(sec, name, len);
    sec[len] = '\0';
    int id = SEC_NONE;
    for (int i = 0; i < N_SECTIONS; i++)
        if (strcmp(sec, section_names[i]) == 0)
            id = i;
    if (id == SEC_NONE && c->kind == KIND_TRACTOR
        && cli_input_delegated_section(sec)) {
        c->section = SEC_DELEGATED; /* read by its own reader: skip here */
        return;
    }
    if (id == SEC_NONE || !section_allowed(c, id)) {
        const char *hint = "";
        if (id == SEC_TRACTOR || id == SEC_FRONT || id == SEC_REAR)
            hint = " (this looks like a tractor file, not a soil file)";
        else if (id == SEC_SOIL)
            hint = " (this looks like a soil file, not a tractor file)";
        const char *cands[N_SECTIONS];
        size_t nc = 0;
        for (int i = 0; i < N_SECTIONS; i++)
            if (section_allowed(c, i))
                cands[nc++] = section_names[i];
        const char *near = id == SEC_NONE ? nearest(sec, cands, nc) : NULL;
        if (near)
            ctx_error(c, c->lineno,
                      "[%s]: unknown section (did you mean [%s]?): allowed %s",
                      sec, near, allowed_sections(c));
        else
            ctx_error(c, c->lineno, "[%s]: unknown section%s: allowed %s",
                      sec, hint, allowed_sections(c));
        return;
    }
    if (c->section_line[id]) {
        ctx_error(c, c->lineno,
                  "[%s]: duplicated section (first at line %d): give each "
                  "section once",
                  sec, c->section_line[id]);
        return;
    }
    c->section_line[id] = c->lineno;
    c->section = id;
}

/*
 * The fgets-style reader given to inih: one physical line per call, with
 * its terminating newline.  Returns NULL at the end of the file or once an
 * error has been recorded (which ends the parse).
 */
static char *reader(char *str, int num, void *stream)
{
    parse_ctx *c = stream;
    if (c->error_line || c->eof || num < 4)
        return NULL;
    size_t len = 0, total = 0;
    int ch, nul = 0;
    while ((ch = getc(c->fp)) != EOF) {
        if (++c->bytes > FILE_MAX) {
            ctx_error(c, c->lineno + 1,
                      "file too large (more than %ld bytes): a %s file is a "
                      "few hundred bytes of text",
                      FILE_MAX, c->kind == KIND_SOIL ? "soil" : "tractor");
            return NULL;
        }
        if (ch == '\n')
            break;
        if (ch == '\0') {
            nul = 1; /* an error: no need to read the rest of the line */
            break;
        }
        if (len < sizeof c->buf - 1)
            c->buf[len++] = (char)ch;
        total++;
    }
    if (ch == EOF) {
        c->eof = 1;
        if (ferror(c->fp)) {
            ctx_error(c, c->lineno + 1, "read error: %s", strerror(errno));
            return NULL;
        }
        if (total == 0)
            return NULL;
    }
    c->buf[len] = '\0';
    c->lineno++;
    if (len > 0 && c->buf[len - 1] == '\r') { /* CRLF files */
        c->buf[--len] = '\0';
        total--;
    }
    if (nul) {
        ctx_error(c, c->lineno,
                  "NUL byte in the file: expected UTF-8 text (is this a "
                  "binary file?)");
        return NULL;
    }
    /* inih's buffer holds num bytes including "\r\n\0". */
    if (total > (size_t)num - 3) {
        ctx_error(c, c->lineno,
                  "line too long (%zu characters): at most %d are allowed",
                  total, num - 3);
        return NULL;
    }
    size_t bad;
    if (!valid_utf8((const unsigned char *)c->buf, len, &bad)) {
        ctx_error(c, c->lineno,
                  "invalid byte 0x%02x at column %zu: the file must be UTF-8 "
                  "text",
                  (unsigned)(unsigned char)c->buf[bad], bad + 1);
        return NULL;
    }
    const char *s = c->buf;
    if (c->lineno == 1 && strncmp(s, "\xEF\xBB\xBF", 3) == 0)
        s += 3; /* a BOM, which inih skips too */
    while (*s == ' ' || *s == '\t')
        s++;
    if (*s == '[') {
        section_header(c, s);
        if (c->error_line)
            return NULL;
    }
    memcpy(str, c->buf, len);
    str[len] = '\n';
    str[len + 1] = '\0';
    return str;
}

/* The keys of a tyre section and the tractor parameters they set. */
static const struct {
    const char *key, *front, *rear;
} tyre_keys[] = {
    {"r", "r_f", "r_r"},
    {"b", "b_f", "b_r"},
    {"d", "d_f", "d_r"},
    {"h_s", "h_s_f", "h_s_r"},
    {"delta", "delta_f", "delta_r"},
    {"pressure", "tyre_pressure_front", "tyre_pressure_rear"},
    {"carcass_stiffness", "carcass_stiffness_front", "carcass_stiffness_rear"},
};
#define N_TYRE_KEYS (sizeof tyre_keys / sizeof tyre_keys[0])

/* The tyre-section key of a tractor parameter ("d" for d_f), or NULL;
 * *axle gets 0 (front) or 1 (rear) when axle != NULL. */
static const char *tyre_key_axle(const char *param, int *axle)
{
    for (size_t i = 0; i < N_TYRE_KEYS; i++) {
        if (!strcmp(param, tyre_keys[i].front)) {
            if (axle)
                *axle = 0;
            return tyre_keys[i].key;
        }
        if (!strcmp(param, tyre_keys[i].rear)) {
            if (axle)
                *axle = 1;
            return tyre_keys[i].key;
        }
    }
    return NULL;
}

static const char *tyre_key_of(const char *param)
{
    return tyre_key_axle(param, NULL);
}

/* The tractor parameter of tyre key in section sec, or NULL. */
static const char *tyre_param(const char *key, int sec)
{
    for (size_t i = 0; i < N_TYRE_KEYS; i++)
        if (!strcmp(key, tyre_keys[i].key))
            return sec == SEC_FRONT ? tyre_keys[i].front : tyre_keys[i].rear;
    return NULL;
}

/*
 * Parse a tyre designation WIDTH/ASPECT R RIM as on the sidewall of
 * agricultural radial tyres, e.g. "600/65R38": section width 600 mm,
 * aspect ratio 65 %, rim diameter 38 in.  Returns 0 or -1.
 */
static int parse_designation(const char *text, double *width, double *aspect,
                             double *rim)
{
    while (*text == ' ' || *text == '\t')
        text++;
    char *end;
    errno = 0;
    double w = strtod(text, &end);
    if (end == text || *end != '/')
        return -1;
    const char *q = end + 1;
    double a = strtod(q, &end);
    if (end == q || (*end != 'R' && *end != 'r' && *end != '-'))
        return -1;
    q = end + 1;
    double rr = strtod(q, &end);
    if (end == q)
        return -1;
    while (*end == ' ' || *end == '\t')
        end++;
    if (*end || errno || !(w >= 50 && w <= 2000) || !(a >= 10 && a <= 120)
        || !(rr >= 8 && rr <= 60))
        return -1;
    *width = w * 1e-3;
    *aspect = a * 1e-2;
    *rim = rr * 0.0254;
    return 0;
}

/* The keys of a section, for suggestions and messages. */
static size_t section_keys(const parse_ctx *c, int sec, const char **keys)
{
    size_t n = 0;
    if (sec == SEC_FRONT || sec == SEC_REAR) {
        for (size_t i = 0; i < N_TYRE_KEYS; i++)
            keys[n++] = tyre_keys[i].key;
        keys[n++] = "designation";
        return n;
    }
    for (size_t i = 0; i < c->ntable && n < MAX_KEYS - 1; i++) {
        const char *k = c->table[i].name;
        if (sec == SEC_TRACTOR && tyre_key_of(k))
            continue;
        keys[n++] = k;
    }
    if (sec == SEC_TRACTOR)
        keys[n++] = "wheel_model";
    return n;
}

static void join_keys(const char **keys, size_t n, char *buf, size_t len)
{
    buf[0] = '\0';
    size_t used = 0;
    for (size_t i = 0; i < n; i++) {
        int w = snprintf(buf + used, len - used, "%s%s", i ? ", " : "",
                         keys[i]);
        if (w < 0 || (size_t)w >= len - used)
            break;
        used += (size_t)w;
    }
}

/* Groups of keys that give the same value: only one of each may appear. */
static const char *const tractor_groups[][5] = {
    {"W", "mass", NULL},
    {"K_M", "front_axle_share", "l1", "l2", NULL},
    {"L", "lead", "tau_d", NULL},
    {"r_f", "K_W", NULL},
};

static int group_of(const char *name)
{
    for (size_t g = 0; g < sizeof tractor_groups / sizeof tractor_groups[0];
         g++)
        for (size_t k = 0; tractor_groups[g][k]; k++)
            if (!strcmp(tractor_groups[g][k], name))
                return (int)g;
    return -1;
}

/* The name a parameter is written under in a file ("r" for r_f). */
static const char *file_key(const char *param)
{
    const char *k = tyre_key_of(param);
    return k ? k : param;
}

static const char *file_section_of(const char *param)
{
    int axle;
    if (!tyre_key_axle(param, &axle))
        return NULL;
    return axle == 0 ? "[front_tyres]" : "[rear_tyres]";
}

/* The names of the wheel models, "wong-reece, brixius, ..." */
static void wheel_model_list(char *buf, size_t len)
{
    const char *names[DRAWBAR_WHEEL_NMODELS];
    for (int i = 0; i < DRAWBAR_WHEEL_NMODELS; i++)
        names[i] = drawbar_wheel_model_name(i);
    join_keys(names, DRAWBAR_WHEEL_NMODELS, buf, len);
}

/* "wheel_model = NAME" in [tractor]: the tyre model (MODEL.md section 10),
 * a name of drawbar_wheel_model_index; --wheel-model overrides it. */
static int wheel_model_key(parse_ctx *c, const char *value)
{
    if (c->wheel_model_line) {
        ctx_error(c, c->lineno,
                  "wheel_model: duplicated key (first given at line %d): give "
                  "each key once", c->wheel_model_line);
        return 0;
    }
    int m = drawbar_wheel_model_index(value);
    if (m < 0) {
        char list[160];
        wheel_model_list(list, sizeof list);
        const char *names[DRAWBAR_WHEEL_NMODELS];
        for (int i = 0; i < DRAWBAR_WHEEL_NMODELS; i++)
            names[i] = drawbar_wheel_model_name(i);
        const char *near = nearest(value, names, DRAWBAR_WHEEL_NMODELS);
        if (near)
            ctx_error(c, c->lineno,
                      "wheel_model: '%.40s' is not a wheel model (did you mean "
                      "'%s'?): allowed %s", value, near, list);
        else
            ctx_error(c, c->lineno,
                      "wheel_model: '%.40s' is not a wheel model: allowed %s",
                      value, list);
        return 0;
    }
    c->wheel_model = m;
    c->wheel_model_line = c->lineno;
    return 1;
}

/* The inih handler: one key = value of the current section. */
static int handler(void *user, const char *section, const char *name,
                   const char *value)
{
    parse_ctx *c = user;
    (void)section; /* sections are tracked by the reader */
    if (c->error_line)
        return 0;
    if (c->section == SEC_DELEGATED)
        return 1; /* another reader's section */
    c->nkeys++;
    if (!name || !*name) {
        ctx_error(c, c->lineno, "missing key name before '='");
        return 0;
    }
    if (c->section == SEC_NONE) {
        ctx_error(c, c->lineno,
                  "%s: key outside a section: put it under one of %s", name,
                  allowed_sections(c));
        return 0;
    }
    /* Map the file key to a table parameter. */
    const char *pname = name;
    if (c->section == SEC_FRONT || c->section == SEC_REAR) {
        int axle = c->section == SEC_FRONT ? 0 : 1;
        if (!strcmp(name, "designation")) {
            if (c->des_line[axle]) {
                ctx_error(c, c->lineno,
                          "designation: duplicated key (first given at line "
                          "%d): give each key once", c->des_line[axle]);
                return 0;
            }
            if (parse_designation(value, &c->des_width[axle],
                                  &c->des_aspect[axle], &c->des_rim[axle])) {
                ctx_error(c, c->lineno,
                          "designation: '%.40s' is not a tyre designation: "
                          "write WIDTH/ASPECT R RIM, e.g. 600/65R38 (width "
                          "in mm, aspect ratio in %%, rim in inches)", value);
                return 0;
            }
            c->des_line[axle] = c->lineno;
            return 1;
        }
        pname = tyre_param(name, c->section);
    } else if (c->section == SEC_TRACTOR && !strcmp(name, "wheel_model")) {
        return wheel_model_key(c, value);
    } else if (c->section == SEC_TRACTOR && file_section_of(name)) {
        ctx_error(c, c->lineno,
                  "%s: give it as '%s' in %s, not in [tractor]", name,
                  file_key(name), file_section_of(name));
        return 0;
    }
    int idx = pname ? param_index(c, pname) : -1;
    if (idx < 0) {
        const char *keys[MAX_KEYS];
        size_t nk = section_keys(c, c->section, keys);
        char list[512];
        join_keys(keys, nk, list, sizeof list);
        const char *near = nearest(name, keys, nk);
        const char *where = section_names[c->section];
        /* A tyre key in [tractor] or a tractor key in a tyre section. */
        if (c->section == SEC_TRACTOR && (!strcmp(name, "r") || !strcmp(name, "b")))
            ctx_error(c, c->lineno,
                      "%s: unknown key in [tractor]: tyre radius and width go "
                      "in [front_tyres] and [rear_tyres]",
                      name);
        else if (near)
            ctx_error(c, c->lineno,
                      "%s: unknown key in [%s] (did you mean '%s'?): allowed %s",
                      name, where, near, list);
        else
            ctx_error(c, c->lineno, "%s: unknown key in [%s]: allowed %s",
                      name, where, list);
        return 0;
    }
    if (c->line[idx]) {
        ctx_error(c, c->lineno,
                  "%s: duplicated key (first given at line %d): give each key "
                  "once",
                  name, c->line[idx]);
        return 0;
    }
    if (c->kind == KIND_TRACTOR) {
        int g = group_of(pname);
        for (size_t k = 0; g >= 0 && tractor_groups[g][k]; k++) {
            int j = param_index(c, tractor_groups[g][k]);
            if (j >= 0 && j != idx && c->line[j]) {
                char list[128];
                size_t nk = 0;
                const char *keys[5];
                for (; tractor_groups[g][nk]; nk++)
                    keys[nk] = tractor_groups[g][nk][0] == 'r'
                                   ? "[front_tyres] r"
                                   : tractor_groups[g][nk];
                join_keys(keys, nk, list, sizeof list);
                ctx_error(c, c->lineno,
                          "%s: conflicts with '%s' at line %d: give only one "
                          "of %s",
                          name, file_key(tractor_groups[g][k]), c->line[j],
                          list);
                return 0;
            }
        }
    }
    char msg[512];
    double v;
    if (parse_value(&c->table[idx], value, &v, msg, sizeof msg) != 0) {
        ctx_error(c, c->lineno, "%s: %s", name, msg);
        return 0;
    }
    c->value[idx] = v;
    c->line[idx] = c->lineno;
    return 1;
}

/* Set up inih and parse c->fp.  Returns 0 or -1 (message in c->err). */
static int run_parse(parse_ctx *c)
{
    /* Continuation lines would silently glue a mistyped line onto the
     * previous value: off.  Stop at the first error; no key without '='. */
    ini_allow_multiline = false;
    ini_stop_on_first_error = true;
    ini_allow_no_value = false;
    ini_allow_inline_comments = true;
    ini_allow_bom = true;
    int r = ini_parse_stream(reader, c, handler, c);
    if (c->error_line && (r <= 0 || c->error_line <= r))
        return -1;
    if (r == -2) {
        set_error(c->err, "%s: out of memory while reading", c->file);
        return -1;
    }
    if (r != 0) {
        int line = r > 0 ? r : 1;
        ctx_error(c, line,
                  "syntax error: expected 'key = value', '[section]' or a "
                  "comment starting with ; or #");
        return -1;
    }
    if (c->lineno == 0) {
        ctx_error(c, 1, "empty file: expected %s with their keys",
                  allowed_sections(c));
        return -1;
    }
    return 0;
}

/* Open name_or_file as a file for reading, with a clear message for the
 * usual failures.  what is "tractor" or "soil". */
static FILE *open_input(const char *path, const char *what,
                        const char *presets, const char *suggest,
                        cli_error *err)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR) {
            if (suggest)
                set_error(err,
                          "unknown %s '%s': not a preset (did you mean '%s'? "
                          "one of: %s) and no file of that name",
                          what, path, suggest, presets);
            else
                set_error(err,
                          "unknown %s '%s': not a preset (one of: %s) and no "
                          "file of that name",
                          what, path, presets);
        } else {
            set_error(err, "%s: cannot open %s file: %s", path, what,
                      strerror(errno));
        }
        return NULL;
    }
    if (S_ISDIR(st.st_mode)) {
        set_error(err,
                  "%s: is a directory, not a %s file (give an INI file or a "
                  "preset: %s)",
                  path, what, presets);
        return NULL;
    }
    FILE *f = fopen(path, "r");
    if (!f) {
        set_error(err, "%s: cannot read %s file: %s", path, what,
                  strerror(errno));
        return NULL;
    }
    return f;
}

/* ---- tractors -------------------------------------------------------- */

static void tractor_preset_list(char *buf, size_t len, const char **names,
                                size_t *n)
{
    size_t count;
    const drawbar_tractor_preset *p = drawbar_tractor_presets(&count);
    *n = 0;
    for (size_t i = 0; i < count && i < 16; i++)
        names[(*n)++] = p[i].name;
    join_keys(names, *n, buf, len);
}

static void soil_preset_list(char *buf, size_t len, const char **names,
                             size_t *n)
{
    size_t count;
    const drawbar_soil_preset *p = drawbar_soil_presets(&count);
    *n = 0;
    for (size_t i = 0; i < count && i < 16; i++)
        names[(*n)++] = p[i].name;
    join_keys(names, *n, buf, len);
}

/* Line of the key that gave tractor field name (for check messages). */
static int tractor_field_line(const parse_ctx *c, const char *field)
{
    int i = param_index(c, field);
    if (i >= 0 && c->line[i])
        return c->line[i];
    for (int g = group_of(field), k = 0; g >= 0 && tractor_groups[g][k]; k++) {
        int j = param_index(c, tractor_groups[g][k]);
        if (j >= 0 && c->line[j])
            return c->line[j];
    }
    return 0;
}

/*
 * Why drawbar_tractor_set(t, name, value) failed for an alias or derived
 * name whose own range was fine: "gives r_f = 6, out of range: allowed
 * (0, 5] m" into msg.
 */
static void derived_message(const drawbar_tractor *t, const char *name,
                            double value, char *msg, size_t msglen)
{
    const char *target = NULL;
    double would = NAN;
    if (!strcmp(name, "K_W")) {
        target = "r_f";
        would = value * t->r_r;
    } else if (!strcmp(name, "tau_d")) {
        target = "L";
        would = drawbar_tractor_K_W(t) * value - 1.0;
    } else if (!strcmp(name, "l1")) {
        target = "K_M";
        would = value / t->B;
    } else if (!strcmp(name, "l2")) {
        target = "K_M";
        would = 1.0 - value / t->B;
    } else if (!strcmp(name, "mass")) {
        target = "W";
        would = value * DRAWBAR_G;
    } else if (!strcmp(name, "front_axle_share")) {
        target = "K_M";
        would = 1.0 - value;
    }
    size_t n;
    const drawbar_param *table = drawbar_tractor_params(&n);
    const drawbar_param *tp = target ? find_param(table, n, target) : NULL;
    if (!tp) {
        snprintf(msg, msglen, "%g cannot be applied to this tractor", value);
        return;
    }
    char range[96];
    format_range(tp, range, sizeof range);
    snprintf(msg, msglen, "gives %s = %g, out of range: allowed %s", target,
             would, range);
}

/* Set key idx of c into t, with a message on failure. */
static int apply_tractor_key(parse_ctx *c, drawbar_tractor *t, int idx)
{
    const drawbar_param *p = &c->table[idx];
    if (drawbar_tractor_set(t, p->name, c->value[idx]) == DRAWBAR_OK)
        return 0;
    /* Only aliases and derived keys can fail here (the key's own range
     * was checked when it was read): say what they would have produced. */
    char msg[256];
    derived_message(t, p->name, c->value[idx], msg, sizeof msg);
    ctx_error(c, c->line[idx], "%s: %s", file_key(p->name), msg);
    return -1;
}

static int finish_tractor(parse_ctx *c, drawbar_tractor *out)
{
    /* Required sections. */
    static const int needed[] = {SEC_TRACTOR, SEC_FRONT, SEC_REAR};
    for (size_t i = 0; i < 3; i++) {
        int s = needed[i];
        if (!c->section_line[s]) {
            ctx_error(c, c->lineno,
                      "[%s]: missing section: a tractor file needs [tractor], "
                      "[front_tyres] and [rear_tyres]",
                      section_names[s]);
            return -1;
        }
    }
    /* A designation gives the width b (when not given), the overall
     * diameter d = rim + 2 aspect width and the section height
     * h_s = aspect width (when not given). */
    for (int axle = 0; axle < 2; axle++) {
        if (!c->des_line[axle])
            continue;
        double w = c->des_width[axle], a = c->des_aspect[axle];
        const char *names[3] = {axle ? "b_r" : "b_f", axle ? "d_r" : "d_f",
                                axle ? "h_s_r" : "h_s_f"};
        double vals[3] = {w, c->des_rim[axle] + 2.0 * a * w, a * w};
        for (int k = 0; k < 3; k++) {
            int j = param_index(c, names[k]);
            if (j >= 0 && !c->line[j]) {
                c->value[j] = vals[k];
                c->line[j] = c->des_line[axle];
            }
        }
    }
    /* Required keys: one of each group. */
    static const struct {
        const char *keys[5];
        int section;
        const char *what;
    } required[] = {
        {{"W", "mass", NULL}, SEC_TRACTOR, "W (weight, N) or mass (kg)"},
        {{"B", NULL}, SEC_TRACTOR, "B (wheelbase, m)"},
        {{"K_M", "front_axle_share", "l1", "l2", NULL}, SEC_TRACTOR,
         "K_M (rear share of the weight), front_axle_share, l1 or l2"},
        {{"h", NULL}, SEC_TRACTOR, "h (drawbar height, m)"},
        {{"L", "lead", "tau_d", NULL}, SEC_TRACTOR,
         "L (front wheel lead, e.g. 6.59 %), lead or tau_d"},
        {{"eta_tr", NULL}, SEC_TRACTOR, "eta_tr (transmission efficiency)"},
        {{"r_f", "K_W", NULL}, SEC_FRONT,
         "r (rolling radius, m), or K_W in [tractor]"},
        {{"b_f", NULL}, SEC_FRONT, "b (contact width of one tyre, m)"},
        {{"r_r", NULL}, SEC_REAR, "r (rolling radius, m)"},
        {{"b_r", NULL}, SEC_REAR, "b (contact width of one tyre, m)"},
    };
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++) {
        int found = 0;
        for (size_t k = 0; required[i].keys[k]; k++) {
            int j = param_index(c, required[i].keys[k]);
            if (j >= 0 && c->line[j])
                found = 1;
        }
        if (!found) {
            int s = required[i].section;
            ctx_error(c, c->section_line[s],
                      "%s: missing in [%s]: give %s",
                      file_key(required[i].keys[0]), section_names[s],
                      required[i].what);
            return -1;
        }
    }
    drawbar_tractor t;
    memset(&t, 0, sizeof t);
    t.tau_tr = 100.0; /* default when not given: see input.h */
    /* Primaries and aliases first (table order), derived values after. */
    for (int pass = 0; pass < 2; pass++) {
        for (size_t i = 0; i < c->ntable; i++) {
            if (!c->line[i])
                continue;
            int derived = c->table[i].kind == DRAWBAR_PARAM_DERIVED;
            if (derived != pass)
                continue;
            if (apply_tractor_key(c, &t, (int)i) != 0)
                return -1;
        }
    }
    t.wheel_model = c->wheel_model;
    char msg[512];
    drawbar_error cerr_;
    if (cli_check_msg(drawbar_tractor_check(&t, &cerr_), &cerr_, msg, sizeof msg) != DRAWBAR_OK) {
        char field[32] = "";
        size_t k = strcspn(msg, ":");
        if (k < sizeof field) {
            memcpy(field, msg, k);
            field[k] = '\0';
        }
        int line = tractor_field_line(c, field);
        if (line)
            ctx_error(c, line, "%s", msg);
        else
            set_error(c->err, "%s: %s", c->file, msg);
        return -1;
    }
    *out = t;
    return 0;
}

int cli_load_tractor(const char *name_or_file, drawbar_tractor *t,
                     cli_error *err)
{
    if (!name_or_file || !*name_or_file) {
        set_error(err, "tractor: empty name: give a preset name or a file");
        return -1;
    }
    if (drawbar_tractor_preset_get(name_or_file, t) == DRAWBAR_OK)
        return 0;
    const char *names[16];
    size_t n;
    char list[512];
    tractor_preset_list(list, sizeof list, names, &n);
    FILE *f = open_input(name_or_file, "tractor", list,
                         nearest(name_or_file, names, n), err);
    if (!f)
        return -1;
    parse_ctx *c = calloc(1, sizeof *c);
    if (!c) {
        fclose(f);
        set_error(err, "%s: out of memory", name_or_file);
        return -1;
    }
    c->file = name_or_file;
    c->fp = f;
    c->kind = KIND_TRACTOR;
    c->err = err;
    c->section = SEC_NONE;
    c->table = drawbar_tractor_params(&c->ntable);
    int rc = -1;
    if (c->ntable <= MAX_KEYS && run_parse(c) == 0 && finish_tractor(c, t) == 0)
        rc = 0;
    fclose(f);
    free(c);
    return rc;
}

/* ---- soils ----------------------------------------------------------- */

static int finish_soil(parse_ctx *c, drawbar_soil *out)
{
    if (!c->section_line[SEC_SOIL]) {
        ctx_error(c, c->lineno,
                  "[soil]: missing section: a soil file has one [soil] section");
        return -1;
    }
    drawbar_soil s;
    memset(&s, 0, sizeof s);
    s.c_3 = -0.125; /* the thesis's value when not given (section 2.1.2) */
    for (size_t i = 0; i < c->ntable; i++) {
        const char *k = c->table[i].name;
        if (!c->line[i]) {
            /* optional: c_3 (the thesis's -0.125), the cone index and
             * Schreiber's features of the empirical tyre models (0: not
             * given) */
            if (!strcmp(k, "c_3") || !strcmp(k, "CI")
                || !strncmp(k, "schreiber_", 10))
                continue;
            char range[96];
            format_range(&c->table[i], range, sizeof range);
            ctx_error(c, c->section_line[SEC_SOIL],
                      "%s: missing in [soil]: give %s (%s), allowed %s", k, k,
                      c->table[i].description, range);
            return -1;
        }
        if (drawbar_soil_set(&s, k, c->value[i]) != DRAWBAR_OK) {
            ctx_error(c, c->line[i], "%s: rejected by the library", k);
            return -1;
        }
    }
    char msg[512];
    drawbar_error cerr_;
    if (cli_check_msg(drawbar_soil_check(&s, &cerr_), &cerr_, msg, sizeof msg) != DRAWBAR_OK) {
        char field[32] = "";
        size_t k = strcspn(msg, ":");
        if (k < sizeof field) {
            memcpy(field, msg, k);
            field[k] = '\0';
        }
        int i = param_index(c, field);
        if (i >= 0 && c->line[i])
            ctx_error(c, c->line[i], "%s", msg);
        else
            set_error(c->err, "%s: %s", c->file, msg);
        return -1;
    }
    *out = s;
    return 0;
}

int cli_load_soil(const char *name_or_file, drawbar_soil *s, cli_error *err)
{
    if (!name_or_file || !*name_or_file) {
        set_error(err, "soil: empty name: give a preset name or a file");
        return -1;
    }
    if (drawbar_soil_preset_get(name_or_file, s) == DRAWBAR_OK)
        return 0;
    const char *names[16];
    size_t n;
    char list[512];
    soil_preset_list(list, sizeof list, names, &n);
    FILE *f = open_input(name_or_file, "soil", list,
                         nearest(name_or_file, names, n), err);
    if (!f)
        return -1;
    parse_ctx *c = calloc(1, sizeof *c);
    if (!c) {
        fclose(f);
        set_error(err, "%s: out of memory", name_or_file);
        return -1;
    }
    c->file = name_or_file;
    c->fp = f;
    c->kind = KIND_SOIL;
    c->err = err;
    c->section = SEC_NONE;
    c->table = drawbar_soil_params(&c->ntable);
    int rc = -1;
    if (c->ntable <= MAX_KEYS && run_parse(c) == 0 && finish_soil(c, s) == 0)
        rc = 0;
    fclose(f);
    free(c);
    return rc;
}

/* ---- --set ------------------------------------------------------------ */

static void trim_copy(const char *s, size_t len, char *out, size_t outlen)
{
    while (len > 0 && isspace((unsigned char)*s)) {
        s++;
        len--;
    }
    while (len > 0 && isspace((unsigned char)s[len - 1]))
        len--;
    if (len >= outlen)
        len = outlen - 1;
    memcpy(out, s, len);
    out[len] = '\0';
}

/* "--set: KEY: msg" for a failed whole-object check, without repeating
 * KEY when msg already starts with the field name ("h: ..."). */
static void set_check_error(cli_error *err, const char *key, const char *msg)
{
    const char *field = strchr(key, '.') ? strchr(key, '.') + 1 : key;
    size_t fl = strlen(field);
    if (!strncmp(msg, field, fl) && msg[fl] == ':')
        set_error(err, "--set: %.*s%s", (int)(field - key), key, msg);
    else
        set_error(err, "--set: %s: %s", key, msg);
}

/* Set soil key on *soil; message on failure. */
static int set_soil_key(const char *key, const drawbar_param *p,
                        const char *value, drawbar_soil *soil,
                        cli_error *err)
{
    char msg[512];
    double v;
    if (parse_value(p, value, &v, msg, sizeof msg) != 0) {
        set_error(err, "--set: %s: %s", key, msg);
        return -1;
    }
    drawbar_soil trial = *soil;
    drawbar_soil_set(&trial, p->name, v);
    drawbar_error cerr_;
    if (cli_check_msg(drawbar_soil_check(&trial, &cerr_), &cerr_, msg, sizeof msg) != DRAWBAR_OK) {
        set_check_error(err, key, msg);
        return -1;
    }
    *soil = trial;
    return 0;
}

int cli_apply_set(const char *assignment, drawbar_tractor *t,
                  drawbar_soil *front, drawbar_soil *rear, cli_error *err)
{
    if (!assignment || !t || !front || !rear) {
        set_error(err, "--set: missing KEY=VALUE");
        return -1;
    }
    const char *eq = strchr(assignment, '=');
    if (!eq) {
        set_error(err,
                  "--set: '%.60s': expected KEY=VALUE, e.g. --set K_M=0.6 or "
                  "--set front.c=1kPa",
                  assignment);
        return -1;
    }
    char key[64], value[256];
    trim_copy(assignment, (size_t)(eq - assignment), key, sizeof key);
    trim_copy(eq + 1, strlen(eq + 1), value, sizeof value);
    if (!*key) {
        set_error(err, "--set: '%.60s': missing KEY before '='", assignment);
        return -1;
    }
    size_t nt, ns;
    const drawbar_param *tp = drawbar_tractor_params(&nt);
    const drawbar_param *sp = drawbar_soil_params(&ns);

    /* front.KEY / rear.KEY: one axle's soil. */
    drawbar_soil *only = NULL;
    const char *skey = key;
    if (!strncmp(key, "front.", 6)) {
        only = front;
        skey = key + 6;
    } else if (!strncmp(key, "rear.", 5)) {
        only = rear;
        skey = key + 5;
    }
    const drawbar_param *p = find_param(sp, ns, skey);
    if (only || (p && !find_param(tp, nt, key))) {
        if (!p) {
            const char *names[MAX_KEYS];
            for (size_t i = 0; i < ns && i < MAX_KEYS; i++)
                names[i] = sp[i].name;
            char list[256];
            join_keys(names, ns < MAX_KEYS ? ns : MAX_KEYS, list, sizeof list);
            const char *near = nearest(skey, names, ns);
            if (near)
                set_error(err,
                          "--set: %s: unknown soil key (did you mean '%.*s%s'?): "
                          "allowed %s",
                          key, (int)(skey - key), key, near, list);
            else
                set_error(err, "--set: %s: unknown soil key: allowed %s", key,
                          list);
            return -1;
        }
        if (only)
            return set_soil_key(key, p, value, only, err);
        drawbar_soil f2 = *front, r2 = *rear;
        if (set_soil_key(key, p, value, &f2, err) != 0 ||
            set_soil_key(key, p, value, &r2, err) != 0)
            return -1;
        *front = f2;
        *rear = r2;
        return 0;
    }
    p = find_param(tp, nt, key);
    if (!p) {
        const char *names[2 * MAX_KEYS];
        size_t n = 0;
        for (size_t i = 0; i < nt && n < MAX_KEYS; i++)
            names[n++] = tp[i].name;
        char tlist[512];
        join_keys(names, n, tlist, sizeof tlist);
        for (size_t i = 0; i < ns && n < 2 * MAX_KEYS; i++)
            names[n++] = sp[i].name;
        const char *near = nearest(key, names, n);
        if (near)
            set_error(err,
                      "--set: %s: unknown key (did you mean '%s'?): allowed "
                      "tractor keys %s, soil keys (both axles, or front.KEY / "
                      "rear.KEY)",
                      key, near, tlist);
        else
            set_error(err,
                      "--set: %s: unknown key: allowed tractor keys %s, soil "
                      "keys (both axles, or front.KEY / rear.KEY)",
                      key, tlist);
        return -1;
    }
    char msg[512];
    double v;
    if (parse_value(p, value, &v, msg, sizeof msg) != 0) {
        set_error(err, "--set: %s: %s", key, msg);
        return -1;
    }
    drawbar_tractor trial = *t;
    if (drawbar_tractor_set(&trial, key, v) != DRAWBAR_OK) {
        derived_message(t, key, v, msg, sizeof msg);
        set_error(err, "--set: %s: %s", key, msg);
        return -1;
    }
    drawbar_error cerr_;
    if (cli_check_msg(drawbar_tractor_check(&trial, &cerr_), &cerr_, msg, sizeof msg) != DRAWBAR_OK) {
        set_check_error(err, key, msg);
        return -1;
    }
    *t = trial;
    return 0;
}

/* ---- writing ------------------------------------------------------------ */

/* Write text as '#' comment lines of at most ~76 columns: the first
 * prefixed by lead (e.g. "#   note: "), the others by "#" and blanks to the
 * same column. */
static void write_wrapped(FILE *f, const char *lead, const char *text)
{
    const size_t width = 76;
    size_t leadlen = strlen(lead);
    char cont[40] = "#";
    for (size_t i = 1; i < leadlen && i < sizeof cont - 1; i++)
        cont[i] = ' ';
    cont[leadlen < sizeof cont - 1 ? leadlen : sizeof cont - 1] = '\0';
    const char *s = text;
    int first = 1;
    while (*s) {
        while (*s == ' ')
            s++;
        if (!*s)
            break;
        size_t room = width > leadlen ? width - leadlen : 20;
        size_t len = strlen(s);
        size_t take = len;
        if (len > room) {
            take = room;
            while (take > 0 && s[take] != ' ')
                take--;
            if (take == 0) { /* one long word: break it at the next space */
                take = room;
                while (take < len && s[take] != ' ')
                    take++;
            }
        }
        fprintf(f, "%s%.*s\n", first ? lead : cont, (int)take, s);
        first = 0;
        s += take;
    }
}

/* Notes of a preset whose key is key ("key: note"), written as comments;
 * marks them in used[]. */
static void write_notes_for(FILE *f, const char *const *notes,
                            const char *key, int *used)
{
    if (!notes)
        return;
    size_t klen = strlen(key);
    for (size_t i = 0; notes[i]; i++) {
        if (!strncmp(notes[i], key, klen) && notes[i][klen] == ':') {
            write_wrapped(f, "#   note: ", notes[i] + klen + 1);
            if (used)
                used[i] = 1;
        }
    }
}

static void write_key(FILE *f, const drawbar_param *p, const char *key,
                      double value, const char *const *notes, int *used)
{
    char num[40];
    char line[256];
    snprintf(line, sizeof line, "%s, %s", p->description,
             strcmp(p->unit, "-") == 0 ? "dimensionless" : p->unit);
    write_wrapped(f, "# ", line);
    write_notes_for(f, notes, p->name, used);
    format_exact(value, num, sizeof num);
    fprintf(f, "%s = %s\n", key, num);
}

int cli_write_tractor_ini(FILE *f, const drawbar_tractor *t,
                          const drawbar_tractor_preset *preset)
{
    if (!f || !t)
        return -1;
    size_t n;
    const drawbar_param *table = drawbar_tractor_params(&n);
    const char *const *notes = preset ? preset->notes : NULL;
    size_t nnotes = 0;
    while (notes && notes[nnotes])
        nnotes++;
    int *used = nnotes ? calloc(nnotes, sizeof *used) : NULL;
    if (nnotes && !used)
        return -1;

    fprintf(f, "# drawbar tractor file (INI).  Values are SI (N, m) unless a "
               "unit is given,\n# e.g. \"W = 87.2 kN\", \"h = 560 mm\", "
               "\"L = 6.59 %%\".  Comments start with ; or #.\n");
    if (preset) {
        char line[512];
        snprintf(line, sizeof line, "preset %s: %s", preset->name,
                 preset->description ? preset->description : "");
        write_wrapped(f, "# ", line);
        if (preset->source) {
            snprintf(line, sizeof line, "source: %s", preset->source);
            write_wrapped(f, "# ", line);
        }
        if (preset->default_soil) {
            snprintf(line, sizeof line, "tested on soil: %s",
                     preset->default_soil);
            write_wrapped(f, "# ", line);
        }
    }
    /* Notes that belong to no written key go in the header. */
    static const char *const written[] = {
        "W", "B", "K_M", "h", "L", "eta_tr", "tau_tr", "r_f", "b_f", "r_r",
        "b_r", "d_f", "d_r", "h_s_f", "h_s_r", "delta_f", "delta_r",
        "tyre_pressure_front", "tyre_pressure_rear"};
    for (size_t i = 0; i < nnotes; i++) {
        int match = 0;
        for (size_t k = 0; k < sizeof written / sizeof written[0]; k++) {
            size_t kl = strlen(written[k]);
            if (!strncmp(notes[i], written[k], kl) && notes[i][kl] == ':')
                match = 1;
        }
        if (!match)
            write_wrapped(f, "# note: ", notes[i]);
    }

    fprintf(f, "\n[tractor]\n");
    static const char *const tractor_keys[] = {"W", "B", "K_M", "h", "L",
                                               "eta_tr", "tau_tr"};
    for (size_t k = 0; k < sizeof tractor_keys / sizeof tractor_keys[0]; k++) {
        const drawbar_param *p = find_param(table, n, tractor_keys[k]);
        double v;
        drawbar_tractor_get(t, tractor_keys[k], &v);
        write_key(f, p, tractor_keys[k], v, notes, used);
    }
    if (t->wheel_model != DRAWBAR_WHEEL_WONG_REECE
        && drawbar_wheel_model_name(t->wheel_model)) {
        char list[160];
        wheel_model_list(list, sizeof list);
        fprintf(f, "# tyre model (MODEL.md section 10): one of %s\n", list);
        fprintf(f, "wheel_model = %s\n",
                drawbar_wheel_model_name(t->wheel_model));
    }
    for (int axle = 0; axle < 2; axle++) {
        fprintf(f, "\n[%s]\n", axle == 0 ? "front_tyres" : "rear_tyres");
        for (size_t k = 0; k < N_TYRE_KEYS; k++) {
            const char *pn = axle == 0 ? tyre_keys[k].front : tyre_keys[k].rear;
            double v;
            drawbar_tractor_get(t, pn, &v);
            /* the optional tyre keys only when given (0: derived) */
            if (k >= 2 && v == 0.0)
                continue;
            write_key(f, find_param(table, n, pn), tyre_keys[k].key, v, notes,
                      used);
        }
    }
    free(used);
    return ferror(f) ? -1 : 0;
}

int cli_write_soil_ini(FILE *f, const drawbar_soil *s,
                       const drawbar_soil_preset *preset)
{
    if (!f || !s)
        return -1;
    size_t n;
    const drawbar_param *table = drawbar_soil_params(&n);
    fprintf(f, "# drawbar soil file (INI).  Values are SI (Pa, m, rad) unless "
               "a unit is given,\n# e.g. \"c = 0.9 kPa\", \"phi = 31.5 deg\"; "
               "k_c and k_phi are SI only.\n");
    if (preset) {
        char line[512];
        snprintf(line, sizeof line, "preset %s: %s", preset->name,
                 preset->description ? preset->description : "");
        write_wrapped(f, "# ", line);
        if (preset->source) {
            snprintf(line, sizeof line, "source: %s", preset->source);
            write_wrapped(f, "# ", line);
        }
        if (preset->eta_tr > 0) {
            char num[40];
            format_exact(preset->eta_tr, num, sizeof num);
            snprintf(line, sizeof line,
                     "fitted together with the transmission efficiency "
                     "eta_tr = %s (a tractor value, not read from this file)",
                     num);
            write_wrapped(f, "# ", line);
        }
    }
    fprintf(f, "\n[soil]\n");
    for (size_t i = 0; i < n; i++) {
        if (table[i].kind != DRAWBAR_PARAM_PRIMARY)
            continue;
        double v;
        drawbar_soil_get(s, table[i].name, &v);
        if (v == 0.0 && (!strcmp(table[i].name, "CI")
                         || !strncmp(table[i].name, "schreiber_", 10)))
            continue; /* optional, not given */
        write_key(f, &table[i], table[i].name, v, NULL, NULL);
    }
    return ferror(f) ? -1 : 0;
}
