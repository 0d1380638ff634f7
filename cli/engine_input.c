/*
 * engine_input.c -- [engine], [gearbox], [fuel] sections and implement
 * files (see engine_input.h).
 *
 * A small line reader of its own (not inih) so that every message carries
 * the line: "[section]" headers, "key = value" lines, comments starting
 * with ';' or '#' at the start of a line or " ;" after a value.  A tractor
 * file's own sections ([tractor], [front_tyres], [rear_tyres]) have been
 * checked by input.c, which skips these sections (cli_input_delegated_
 * section); here they are skipped in turn.
 */
#include "engine_input.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "units.h"

#define LINE_MAX_ 4096
#define MAX_ITEMS 64

#if defined(__GNUC__)
#define PRINTF_LIKE(a, b) __attribute__((format(printf, a, b)))
#else
#define PRINTF_LIKE(a, b)
#endif

static void set_err(cli_error *err, const char *fmt, ...) PRINTF_LIKE(2, 3);
static void set_err(cli_error *err, const char *fmt, ...)
{
    if (!err)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
}

/* ---- keys ------------------------------------------------------------ */

enum { S_SKIP = -2, S_NONE = -1, S_ENGINE, S_GEARBOX, S_FUEL, S_IMPLEMENT, NS };
static const char *const sec_names[NS] = {"engine", "gearbox", "fuel",
                                          "implement"};

typedef struct {
    int sec;
    const char *key;
} keydef;

static const keydef keys[] = {
    {S_ENGINE, "speeds"},     {S_ENGINE, "torques"},
    {S_ENGINE, "high_idle"},  {S_ENGINE, "droop"},
    {S_ENGINE, "rated_speed"},
    {S_GEARBOX, "ratios"},    {S_GEARBOX, "names"},
    {S_GEARBOX, "tau_d"},
    {S_FUEL, "model"},        {S_FUEL, "density"},
    {S_FUEL, "speeds"},       {S_FUEL, "torques"},
    {S_IMPLEMENT, "name"},    {S_IMPLEMENT, "F_i"},
    {S_IMPLEMENT, "A"},       {S_IMPLEMENT, "B"},
    {S_IMPLEMENT, "C"},       {S_IMPLEMENT, "width"},
    {S_IMPLEMENT, "tools"},   {S_IMPLEMENT, "depth"},
    {S_IMPLEMENT, "working_width"},
};
#define NKEYS (sizeof keys / sizeof keys[0])
#define MAX_SFC_ROWS DRAWBAR_FUEL_MAP_MAX

typedef struct {
    const char *file;
    int sec_line[NS];
    int line[NKEYS];
    char value[NKEYS][LINE_MAX_];
    int sfc_line[MAX_SFC_ROWS];
    char sfc[MAX_SFC_ROWS][LINE_MAX_];
} parsed;

static void key_list(int sec, char *buf, size_t len)
{
    buf[0] = '\0';
    size_t o = 0;
    for (size_t i = 0; i < NKEYS; i++) {
        if (keys[i].sec != sec)
            continue;
        int w = snprintf(buf + o, len - o, "%s%s", o ? ", " : "", keys[i].key);
        if (w < 0 || (size_t)w >= len - o)
            break;
        o += (size_t)w;
    }
    if (sec == S_FUEL && o + 30 < len)
        snprintf(buf + o, len - o, ", sfc_1 .. sfc_%d", MAX_SFC_ROWS);
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t'))
        s[--n] = '\0';
    return s;
}

/* Parse the file into p.  allow_tractor: skip [tractor], [front_tyres],
 * [rear_tyres], [ballast] (a tractor file); allowed: mask of sections. */
static int parse_file(const char *path, parsed *p, unsigned allowed,
                      int allow_tractor, cli_error *err)
{
    memset(p, 0, sizeof *p);
    p->file = path;
    FILE *f = fopen(path, "r");
    if (!f) {
        set_err(err, "%s: cannot read file: %s", path, strerror(errno));
        return -1;
    }
    static const char *const tractor_secs[] = {"tractor", "front_tyres",
                                               "rear_tyres", "ballast"};
    char buf[LINE_MAX_ + 2];
    int lineno = 0, sec = S_NONE, rc = 0, any = 0;
    while (fgets(buf, sizeof buf, f)) {
        lineno++;
        size_t n = strlen(buf);
        if (n == sizeof buf - 1 && buf[n - 1] != '\n') {
            set_err(err, "%s:%d: line too long: at most %d characters", path,
                    lineno, LINE_MAX_);
            rc = -1;
            break;
        }
        /* fgets stops at a newline or a full buffer: a line that ends
         * before either, short of the end of the file, held a NUL byte */
        if (n < sizeof buf - 1 && (n == 0 || buf[n - 1] != '\n') && !feof(f)) {
            set_err(err, "%s:%d: NUL byte: expected text", path, lineno);
            rc = -1;
            break;
        }
        while (n > 0 && (buf[n - 1] == '\n' || buf[n - 1] == '\r'))
            buf[--n] = '\0';
        char *s = trim(buf);
        if (lineno == 1 && strncmp(s, "\xEF\xBB\xBF", 3) == 0)
            s += 3;
        if (!*s || *s == ';' || *s == '#')
            continue;
        any = 1;
        if (*s == '[') {
            char *close = strchr(s, ']');
            if (!close) {
                set_err(err, "%s:%d: section header without ']'", path, lineno);
                rc = -1;
                break;
            }
            *close = '\0';
            char *name = trim(s + 1);
            sec = S_NONE;
            for (int i = 0; i < NS; i++)
                if (strcmp(name, sec_names[i]) == 0 && (allowed & (1u << i)))
                    sec = i;
            if (sec == S_NONE && allow_tractor) {
                for (size_t i = 0; i < 4; i++)
                    if (strcmp(name, tractor_secs[i]) == 0)
                        sec = S_SKIP;
            }
            if (sec == S_NONE) {
                char list[128] = "";
                size_t o = 0;
                for (int i = 0; i < NS; i++)
                    if (allowed & (1u << i))
                        o += (size_t)snprintf(list + o, sizeof list - o,
                                              "%s[%s]", o ? ", " : "",
                                              sec_names[i]);
                set_err(err, "%s:%d: [%s]: unknown section: allowed %s%s",
                        path, lineno, name, list,
                        allow_tractor ? " and the tractor's sections" : "");
                rc = -1;
                break;
            }
            if (sec >= 0) {
                if (p->sec_line[sec]) {
                    set_err(err, "%s:%d: [%s]: duplicated section (first at "
                            "line %d): give each section once",
                            path, lineno, name, p->sec_line[sec]);
                    rc = -1;
                    break;
                }
                p->sec_line[sec] = lineno;
            }
            continue;
        }
        if (sec == S_SKIP)
            continue;
        char *eq = strchr(s, '=');
        if (!eq) {
            set_err(err, "%s:%d: syntax error: expected 'key = value', "
                    "'[section]' or a comment starting with ; or #",
                    path, lineno);
            rc = -1;
            break;
        }
        *eq = '\0';
        char *key = trim(s), *val = eq + 1;
        for (char *c = val; *c; c++) {
            if (*c == ';' && c > val && (c[-1] == ' ' || c[-1] == '\t')) {
                *c = '\0';
                break;
            }
        }
        val = trim(val);
        if (sec == S_NONE) {
            set_err(err, "%s:%d: %s: key outside a section", path, lineno, key);
            rc = -1;
            break;
        }
        if (!*val) {
            set_err(err, "%s:%d: %s: missing value", path, lineno, key);
            rc = -1;
            break;
        }
        int row = 0;
        if (sec == S_FUEL && sscanf(key, "sfc_%d", &row) == 1) {
            char tail[8];
            if (snprintf(tail, sizeof tail, "sfc_%d", row) < 0
                || strcmp(tail, key) != 0 || row < 1 || row > MAX_SFC_ROWS) {
                set_err(err, "%s:%d: %s: a map row is sfc_1 .. sfc_%d, one "
                        "per speed", path, lineno, key, MAX_SFC_ROWS);
                rc = -1;
                break;
            }
            if (p->sfc_line[row - 1]) {
                set_err(err, "%s:%d: %s: duplicated key (first given at line "
                        "%d): give each key once", path, lineno, key,
                        p->sfc_line[row - 1]);
                rc = -1;
                break;
            }
            p->sfc_line[row - 1] = lineno;
            snprintf(p->sfc[row - 1], LINE_MAX_, "%s", val);
            continue;
        }
        int idx = -1;
        for (size_t i = 0; i < NKEYS; i++)
            if (keys[i].sec == sec && strcmp(keys[i].key, key) == 0)
                idx = (int)i;
        if (idx < 0) {
            char list[512];
            key_list(sec, list, sizeof list);
            set_err(err, "%s:%d: %s: unknown key in [%s]: allowed %s", path,
                    lineno, key, sec_names[sec], list);
            rc = -1;
            break;
        }
        if (p->line[idx]) {
            set_err(err, "%s:%d: %s: duplicated key (first given at line %d): "
                    "give each key once", path, lineno, key, p->line[idx]);
            rc = -1;
            break;
        }
        p->line[idx] = lineno;
        snprintf(p->value[idx], LINE_MAX_, "%s", val);
    }
    if (rc == 0 && ferror(f)) {
        set_err(err, "%s: read error", path);
        rc = -1;
    }
    if (rc == 0 && !any) {
        set_err(err, "%s:1: empty file", path);
        rc = -1;
    }
    fclose(f);
    return rc;
}

static int kidx(int sec, const char *key)
{
    for (size_t i = 0; i < NKEYS; i++)
        if (keys[i].sec == sec && strcmp(keys[i].key, key) == 0)
            return (int)i;
    return -1;
}

static const char *val_of(const parsed *p, int sec, const char *key, int *line)
{
    int i = kidx(sec, key);
    *line = i >= 0 ? p->line[i] : 0;
    return (i >= 0 && p->line[i]) ? p->value[i] : NULL;
}

/* Split a comma-separated list into items (trimmed, in place in buf). */
static int split(const char *text, char *buf, size_t buflen, char **items,
                 int max)
{
    snprintf(buf, buflen, "%s", text);
    int n = 0;
    char *s = buf;
    for (;;) {
        char *comma = strchr(s, ',');
        if (comma)
            *comma = '\0';
        if (n >= max)
            return -1;
        items[n++] = trim(s);
        if (!comma)
            break;
        s = comma + 1;
    }
    return n;
}

/* 1 when text is a bare number (no unit). */
static int bare_number(const char *text)
{
    char *end;
    errno = 0;
    (void)strtod(text, &end);
    return end != text && *trim(end) == '\0';
}

/* The unit part of "1400 rpm" ("rpm"), or "" for a bare number. */
static const char *unit_part(const char *item)
{
    char *end;
    (void)strtod(item, &end);
    while (*end == ' ' || *end == '\t')
        end++;
    return end;
}

/* A list of quantities of one dimension.  Returns the count or -1. */
static int parse_list(const parsed *p, int line, const char *key,
                      const char *text, const char *dimension, double *out,
                      int max, cli_error *err)
{
    char buf[LINE_MAX_];
    char *items[MAX_ITEMS + 1];
    int n = split(text, buf, sizeof buf, items, max);
    if (n < 0) {
        set_err(err, "%s:%d: %s: more than %d values", p->file, line, key, max);
        return -1;
    }
    /* Only the last item carries a unit: it applies to all. */
    const char *shared = NULL;
    if (n > 1 && !bare_number(items[n - 1])) {
        int others_bare = 1;
        for (int i = 0; i < n - 1; i++)
            if (!bare_number(items[i]))
                others_bare = 0;
        if (others_bare)
            shared = unit_part(items[n - 1]);
    }
    for (int i = 0; i < n; i++) {
        char one[256], msg[256];
        if (!*items[i]) {
            set_err(err, "%s:%d: %s: value %d is empty: give a comma-separated "
                    "list", p->file, line, key, i + 1);
            return -1;
        }
        if (shared && i < n - 1)
            snprintf(one, sizeof one, "%s %s", items[i], shared);
        else
            snprintf(one, sizeof one, "%s", items[i]);
        if (cli_parse_quantity(one, dimension, &out[i], msg, sizeof msg) != 0) {
            set_err(err, "%s:%d: %s: value %d: %s", p->file, line, key, i + 1,
                    msg);
            return -1;
        }
    }
    return n;
}

static int parse_one(const parsed *p, int line, const char *key,
                     const char *text, const char *dimension, double *out,
                     cli_error *err)
{
    char msg[256];
    if (cli_parse_quantity(text, dimension, out, msg, sizeof msg) != 0) {
        set_err(err, "%s:%d: %s: %s", p->file, line, key, msg);
        return -1;
    }
    return 0;
}

/* Specific consumption items: "240 g/kWh" or "0.29 L/kWh" (with a
 * shared trailing unit as for other lists), to kg/J. */
static int parse_sfc_row(const parsed *p, int line, const char *key,
                         const char *text, double rho, double *out, int want,
                         cli_error *err)
{
    char buf[LINE_MAX_];
    char *items[MAX_ITEMS + 1];
    int n = split(text, buf, sizeof buf, items, MAX_ITEMS);
    if (n != want) {
        set_err(err, "%s:%d: %s: %d values for %d torques: give one value per "
                "torque of [fuel] torques", p->file, line, key, n < 0 ? MAX_ITEMS : n,
                want);
        return -1;
    }
    const char *shared = unit_part(items[n - 1]);
    for (int i = 0; i < n; i++) {
        const char *u = bare_number(items[i]) ? shared : unit_part(items[i]);
        char *end;
        errno = 0;
        double x = strtod(items[i], &end);
        double k;
        if (strcmp(u, "g/kWh") == 0)
            k = 1e-3 / 3.6e6;
        else if (strcmp(u, "L/kWh") == 0 || strcmp(u, "l/kWh") == 0)
            k = 1e-3 / 3.6e6 * rho;
        else {
            set_err(err, "%s:%d: %s: value %d: unit '%s': give g/kWh or L/kWh",
                    p->file, line, key, i + 1, u);
            return -1;
        }
        if (end == items[i] || errno != 0 || !isfinite(x) || !(x > 0)) {
            set_err(err, "%s:%d: %s: value %d: '%s' is not a positive number",
                    p->file, line, key, i + 1, items[i]);
            return -1;
        }
        out[i] = x * k;
    }
    return 0;
}

static int parse_density(const parsed *p, int line, const char *text,
                         double *rho, cli_error *err)
{
    char *end;
    errno = 0;
    double x = strtod(text, &end);
    const char *u = trim(end);
    double k = 0;
    if (!strcmp(u, "kg/m^3") || !strcmp(u, "kg/m3") || !*u)
        k = 1.0;
    else if (!strcmp(u, "kg/L") || !strcmp(u, "kg/l") || !strcmp(u, "g/cm^3"))
        k = 1000.0;
    if (end == text || errno || !isfinite(x) || k == 0) {
        set_err(err, "%s:%d: density: '%s': give a density in kg/m^3 or kg/L",
                p->file, line, text);
        return -1;
    }
    *rho = x * k;
    if (!(*rho > 500.0 && *rho < 1200.0)) {
        set_err(err, "%s:%d: density: %.6g kg/m^3 is not a liquid fuel's: "
                "allowed 500 to 1200 kg/m^3", p->file, line, *rho);
        return -1;
    }
    return 0;
}

/* ---- engine, gearbox, fuel --------------------------------------------- */

static int read_engine(const parsed *p, const drawbar_tractor *t,
                       drawbar_engine *e, drawbar_gearbox *g, cli_error *err)
{
    drawbar_engine_init(e);
    memset(g, 0, sizeof *g);
    const char *f = p->file;
    for (int s = S_ENGINE; s <= S_GEARBOX; s++) {
        if (!p->sec_line[s]) {
            set_err(err, "%s:1: [%s]: missing section: the field operating "
                    "point needs [engine] (full-load curve) and [gearbox] "
                    "(gear ratios)", f, sec_names[s]);
            return -1;
        }
    }
    int ls, lt, l;
    const char *vs = val_of(p, S_ENGINE, "speeds", &ls);
    const char *vt = val_of(p, S_ENGINE, "torques", &lt);
    if (!vs || !vt) {
        set_err(err, "%s:%d: %s: missing key in [engine]: the full-load curve "
                "needs speeds and torques", f, p->sec_line[S_ENGINE],
                vs ? "torques" : "speeds");
        return -1;
    }
    int n = parse_list(p, ls, "speeds", vs, "angular_speed", e->omega,
                       DRAWBAR_ENGINE_MAX_POINTS, err);
    if (n < 0)
        return -1;
    int m = parse_list(p, lt, "torques", vt, "torque", e->torque,
                       DRAWBAR_ENGINE_MAX_POINTS, err);
    if (m < 0)
        return -1;
    if (n != m || n < 2) {
        set_err(err, "%s:%d: torques: %d values for %d speeds: give one "
                "torque per speed, at least 2", f, lt, m, n);
        return -1;
    }
    e->npoints = n;
    for (int i = 1; i < n; i++) {
        if (!(e->omega[i] > e->omega[i - 1]) || !(e->omega[0] > 0)) {
            set_err(err, "%s:%d: speeds: value %d is not above the previous "
                    "one: give the curve's speeds increasing", f, ls, i + 1);
            return -1;
        }
    }
    for (int i = 0; i < n; i++) {
        if (!(e->torque[i] > 0)) {
            set_err(err, "%s:%d: torques: value %d must be positive", f, lt,
                    i + 1);
            return -1;
        }
    }
    e->omega_rated = e->omega[n - 1];
    const char *vr = val_of(p, S_ENGINE, "rated_speed", &l);
    if (vr) {
        double w;
        if (parse_one(p, l, "rated_speed", vr, "angular_speed", &w, err))
            return -1;
        if (!(fabs(w - e->omega_rated) <= 1e-9 * e->omega_rated)) {
            set_err(err, "%s:%d: rated_speed: %.6g rpm is not the last speed "
                    "of the curve (%.6g rpm): the full-load curve ends at the "
                    "rated speed, the governor line (to high_idle) follows",
                    f, l, w * 30 / 3.14159265358979323846,
                    e->omega_rated * 30 / 3.14159265358979323846);
            return -1;
        }
    }
    int lh, ld;
    const char *vh = val_of(p, S_ENGINE, "high_idle", &lh);
    const char *vd = val_of(p, S_ENGINE, "droop", &ld);
    if (vh && vd) {
        set_err(err, "%s:%d: droop: conflicts with 'high_idle' at line %d: "
                "give only one of high_idle, droop", f, ld, lh);
        return -1;
    }
    if (!vh && !vd) {
        set_err(err, "%s:%d: high_idle: missing key in [engine]: give "
                "high_idle or droop (the governor's speed regulation)", f,
                p->sec_line[S_ENGINE]);
        return -1;
    }
    if (vh) {
        if (parse_one(p, lh, "high_idle", vh, "angular_speed",
                      &e->omega_high_idle, err))
            return -1;
    } else {
        double d;
        if (parse_one(p, ld, "droop", vd, "ratio", &d, err))
            return -1;
        if (!(d > 0 && d < 1)) {
            set_err(err, "%s:%d: droop: %.6g is not a governor droop: allowed "
                    "above 0 and below 100 %%", f, ld, d);
            return -1;
        }
        e->omega_high_idle = e->omega_rated * (1.0 + d);
    }
    char msg[512];
    drawbar_error cerr_;
    if (cli_check_msg(drawbar_engine_check(e, &cerr_), &cerr_, msg, sizeof msg) != DRAWBAR_OK) {
        set_err(err, "%s:%d: [engine] %s", f, p->sec_line[S_ENGINE], msg);
        return -1;
    }

    /* [gearbox] */
    const char *vg = val_of(p, S_GEARBOX, "ratios", &l);
    if (!vg) {
        set_err(err, "%s:%d: ratios: missing key in [gearbox]: give the gear "
                "ratios engine speed / rear axle speed, lowest gear first", f,
                p->sec_line[S_GEARBOX]);
        return -1;
    }
    int ng = parse_list(p, l, "ratios", vg, "none", g->tau, DRAWBAR_GEARS_MAX,
                        err);
    if (ng < 0)
        return -1;
    g->ngears = ng;
    for (int i = 0; i < ng; i++) {
        if (!(g->tau[i] > 0) || !(g->tau[i] < 1e4)) {
            set_err(err, "%s:%d: ratios: value %d (%.6g) must be a ratio above "
                    "0 and below 10000", f, l, i + 1, g->tau[i]);
            return -1;
        }
        snprintf(g->name[i], DRAWBAR_GEAR_NAME, "%d", (i + 1) % 100000);
    }
    int lnm;
    const char *vn = val_of(p, S_GEARBOX, "names", &lnm);
    if (vn) {
        char buf[LINE_MAX_];
        char *items[MAX_ITEMS + 1];
        int nn = split(vn, buf, sizeof buf, items, MAX_ITEMS);
        if (nn != ng) {
            set_err(err, "%s:%d: names: %d names for %d ratios: give one name "
                    "per gear", f, lnm, nn < 0 ? MAX_ITEMS : nn, ng);
            return -1;
        }
        for (int i = 0; i < nn; i++) {
            size_t len = strlen(items[i]);
            if (len == 0 || len >= DRAWBAR_GEAR_NAME || strchr(items[i], ' ')) {
                set_err(err, "%s:%d: names: name %d '%s': give 1 to %d "
                        "characters without blanks", f, lnm, i + 1, items[i],
                        DRAWBAR_GEAR_NAME - 1);
                return -1;
            }
            for (int j = 0; j < i; j++) {
                if (strcmp(g->name[j], items[i]) == 0) {
                    set_err(err, "%s:%d: names: '%s' names two gears", f, lnm,
                            items[i]);
                    return -1;
                }
            }
            snprintf(g->name[i], DRAWBAR_GEAR_NAME, "%s", items[i]);
        }
    }
    const char *vtd = val_of(p, S_GEARBOX, "tau_d", &l);
    if (vtd) {
        if (parse_one(p, l, "tau_d", vtd, "none", &g->tau_d, err))
            return -1;
        if (cli_check_msg(drawbar_gearbox_check(g, t, &cerr_), &cerr_, msg, sizeof msg) != DRAWBAR_OK) {
            set_err(err, "%s:%d: %s", f, l, msg);
            return -1;
        }
    }

    /* [fuel] */
    if (!p->sec_line[S_FUEL])
        return 0;
    const char *vm = val_of(p, S_FUEL, "model", &l);
    int any_map = 0;
    for (int r = 0; r < MAX_SFC_ROWS; r++)
        any_map |= p->sfc_line[r] != 0;
    int lfs, lft;
    const char *vfs = val_of(p, S_FUEL, "speeds", &lfs);
    const char *vft = val_of(p, S_FUEL, "torques", &lft);
    int want_map = any_map || vfs || vft;
    if (vm) {
        if (strcmp(vm, "map") == 0)
            want_map = 1;
        else if (strcmp(vm, "asabe-d497") == 0) {
            if (want_map) {
                set_err(err, "%s:%d: model: asabe-d497 takes no map: remove "
                        "speeds, torques and sfc_* or say model = map", f, l);
                return -1;
            }
        } else {
            set_err(err, "%s:%d: model: '%s' is not a fuel model: allowed "
                    "map, asabe-d497", f, l, vm);
            return -1;
        }
    }
    const char *vden = val_of(p, S_FUEL, "density", &l);
    if (vden && parse_density(p, l, vden, &e->fuel_density, err))
        return -1;
    if (!want_map)
        return 0;
    e->fuel_model = DRAWBAR_FUEL_MAP;
    if (!vfs || !vft) {
        set_err(err, "%s:%d: %s: missing key in [fuel]: a fuel map needs "
                "speeds, torques and one sfc_N row per speed", f,
                p->sec_line[S_FUEL], vfs ? "torques" : "speeds");
        return -1;
    }
    int ns = parse_list(p, lfs, "speeds", vfs, "angular_speed", e->map_omega,
                        DRAWBAR_FUEL_MAP_MAX, err);
    if (ns < 0)
        return -1;
    int nt = parse_list(p, lft, "torques", vft, "torque", e->map_torque,
                        DRAWBAR_FUEL_MAP_MAX, err);
    if (nt < 0)
        return -1;
    e->map_nomega = ns;
    e->map_ntorque = nt;
    for (int r = 0; r < MAX_SFC_ROWS; r++) {
        char key[16];
        snprintf(key, sizeof key, "sfc_%d", r + 1);
        if (r < ns && !p->sfc_line[r]) {
            set_err(err, "%s:%d: %s: missing key in [fuel]: give one row "
                    "sfc_1 .. sfc_%d per speed", f, p->sec_line[S_FUEL], key,
                    ns);
            return -1;
        }
        if (r >= ns && p->sfc_line[r]) {
            set_err(err, "%s:%d: %s: there are only %d speeds: rows sfc_1 .. "
                    "sfc_%d", f, p->sfc_line[r], key, ns, ns);
            return -1;
        }
        if (r < ns
            && parse_sfc_row(p, p->sfc_line[r], key, p->sfc[r],
                             e->fuel_density, e->map_sfc + r * nt, nt, err))
            return -1;
    }
    if (cli_check_msg(drawbar_engine_check(e, &cerr_), &cerr_, msg, sizeof msg) != DRAWBAR_OK) {
        set_err(err, "%s:%d: [fuel] %s", f, p->sec_line[S_FUEL], msg);
        return -1;
    }
    return 0;
}

int cli_load_engine(const char *tractor_arg, const char *engine_file,
                    const drawbar_tractor *t, drawbar_engine *e,
                    drawbar_gearbox *g, const char *const **notes,
                    cli_error *err)
{
    if (notes)
        *notes = NULL;
    const char *file = engine_file;
    if (!file) {
        size_t n = 0;
        const drawbar_engine_preset *ps = drawbar_engine_presets(&n);
        for (size_t i = 0; i < n; i++) {
            if (strcmp(ps[i].tractor, tractor_arg) == 0) {
                *e = ps[i].engine;
                *g = ps[i].gearbox;
                if (notes)
                    *notes = ps[i].notes;
                return 0;
            }
        }
        if (cli_find_tractor_preset(tractor_arg)) {
            set_err(err, "tractor preset '%s' has no engine data: give "
                    "--engine FILE with [engine] and [gearbox] sections, or "
                    "use maxxum-115 or t7-260", tractor_arg);
            return -1;
        }
        file = tractor_arg;
    }
    parsed *p = calloc(1, sizeof *p);
    if (!p) {
        set_err(err, "out of memory");
        return -1;
    }
    int rc = parse_file(file, p, (1u << S_ENGINE) | (1u << S_GEARBOX)
                                     | (1u << S_FUEL),
                        1, err);
    if (rc == 0)
        rc = read_engine(p, t, e, g, err);
    free(p);
    return rc;
}

/* ---- implement ----------------------------------------------------------- */

int cli_load_implement(const char *file, drawbar_implement *imp, char *name,
                       size_t namelen, double *working_width, cli_error *err)
{
    parsed *p = calloc(1, sizeof *p);
    if (!p) {
        set_err(err, "out of memory");
        return -1;
    }
    int rc = parse_file(file, p, 1u << S_IMPLEMENT, 0, err);
    if (rc != 0) {
        free(p);
        return -1;
    }
    rc = -1;
    int l, la, lw, lt;
    double F_i = 1.0, A = 0, B = 0, C = 0, w = 0, d = 0.01, ww = 0;
    const char *v;
    if (!p->sec_line[S_IMPLEMENT]) {
        set_err(err, "%s:1: [implement]: missing section", file);
        goto out;
    }
    if (name && namelen) {
        v = val_of(p, S_IMPLEMENT, "name", &l);
        snprintf(name, namelen, "%s", v ? v : file);
    }
    if ((v = val_of(p, S_IMPLEMENT, "F_i", &l))
        && parse_one(p, l, "F_i", v, "none", &F_i, err))
        goto out;
    if (!(v = val_of(p, S_IMPLEMENT, "A", &la))) {
        set_err(err, "%s:%d: A: missing key in [implement]: give the ASABE "
                "D497 coefficients A (and B, C) in N/(m cm), N h/(m cm km), "
                "N h^2/(m cm km^2)", file, p->sec_line[S_IMPLEMENT]);
        goto out;
    }
    if (parse_one(p, la, "A", v, "none", &A, err))
        goto out;
    if ((v = val_of(p, S_IMPLEMENT, "B", &l))
        && parse_one(p, l, "B", v, "none", &B, err))
        goto out;
    if ((v = val_of(p, S_IMPLEMENT, "C", &l))
        && parse_one(p, l, "C", v, "none", &C, err))
        goto out;
    const char *vw = val_of(p, S_IMPLEMENT, "width", &lw);
    const char *vt = val_of(p, S_IMPLEMENT, "tools", &lt);
    if (vw && vt) {
        set_err(err, "%s:%d: tools: conflicts with 'width' at line %d: give "
                "only one of width, tools", file, lt, lw);
        goto out;
    }
    if (!vw && !vt) {
        set_err(err, "%s:%d: width: missing key in [implement]: give width "
                "(m) or tools (a count, for the D497 rows given per tool)",
                file, p->sec_line[S_IMPLEMENT]);
        goto out;
    }
    if (vw && parse_one(p, lw, "width", vw, "length", &w, err))
        goto out;
    if (vt && parse_one(p, lt, "tools", vt, "none", &w, err))
        goto out;
    if ((v = val_of(p, S_IMPLEMENT, "depth", &l))
        && parse_one(p, l, "depth", v, "length", &d, err))
        goto out;
    ww = vw ? w : 0.0;
    if ((v = val_of(p, S_IMPLEMENT, "working_width", &l))
        && parse_one(p, l, "working_width", v, "length", &ww, err))
        goto out;
    if (vt && !(ww > 0)) {
        set_err(err, "%s:%d: working_width: missing key in [implement]: with "
                "tools, give the working width for per-hectare figures",
                file, p->sec_line[S_IMPLEMENT]);
        goto out;
    }
    if (drawbar_implement_from_d497(F_i, A, B, C, w, d, imp) != DRAWBAR_OK) {
        drawbar_implement x = {F_i, A, B, C, w, d};
        char msg[256];
        drawbar_error cerr_;
        cli_check_msg(drawbar_implement_check(&x, &cerr_), &cerr_, msg, sizeof msg);
        set_err(err, "%s:%d: %s", file, p->sec_line[S_IMPLEMENT], msg);
        goto out;
    }
    if (!(ww > 0 && ww < 100)) {
        set_err(err, "%s:%d: working_width: %.6g m: allowed above 0 and below "
                "100 m", file, l, ww);
        goto out;
    }
    if (working_width)
        *working_width = ww;
    rc = 0;
out:
    free(p);
    return rc;
}
