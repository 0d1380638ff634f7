/*
 * io_engine.c -- the [engine], [gearbox] and [fuel] sections of a tractor
 * file or of an engine file, and implement files (see drawbar_io.h).  The
 * keys are collected as text while the one INI reader (ini.c) scans the
 * file, and parsed at its end, when every key of a section is known.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "io_internal.h"

#define LINE_MAX_ 4096 /* the longest list of values */
#define MAX_ITEMS 64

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

struct dbi_engine_raw {
    const char *file;
    int sec;                    /* the current section */
    int sec_line[NS];
    int line[NKEYS];
    char *value[NKEYS];
    int sfc_line[MAX_SFC_ROWS];
    char *sfc[MAX_SFC_ROWS];
};
typedef struct dbi_engine_raw parsed;

int dbi_io_ferr(drawbar_error *err, const char *file, int line,
                const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int st = dbi_error_vset(err, DRAWBAR_EINVAL, file, line, key, NULL, fmt, ap);
    va_end(ap);
    return st;
}

static char *dup_text(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

dbi_engine_raw *dbi_engine_raw_new(const char *file)
{
    dbi_engine_raw *r = calloc(1, sizeof *r);
    if (r) {
        r->file = file;
        r->sec = S_NONE;
    }
    return r;
}

void dbi_engine_raw_free(dbi_engine_raw *r)
{
    if (!r)
        return;
    for (size_t i = 0; i < NKEYS; i++)
        free(r->value[i]);
    for (int i = 0; i < MAX_SFC_ROWS; i++)
        free(r->sfc[i]);
    free(r);
}

int dbi_engine_raw_any(const dbi_engine_raw *r)
{
    return r && (r->sec_line[S_ENGINE] || r->sec_line[S_GEARBOX]
                 || r->sec_line[S_FUEL]);
}

int dbi_engine_raw_section(dbi_engine_raw *r, const char *name, int line,
                           unsigned mask, drawbar_error *err, int *status)
{
    int sec = S_NONE;
    for (int i = 0; i < NS; i++)
        if (strcmp(name, sec_names[i]) == 0)
            sec = i;
    if (sec == S_NONE || !(mask & (sec == S_IMPLEMENT ? 2u : 1u)))
        return 0;
    *status = DRAWBAR_OK;
    if (r->sec_line[sec])
        *status = dbi_io_ferr(err, r->file, line, NULL, "[%s]: duplicated section "
                              "(first at line %d): give each section once", name,
                              r->sec_line[sec]);
    r->sec_line[sec] = line;
    r->sec = sec;
    return 1;
}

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

/* sfc_N of [fuel]: one row of the fuel map. */
static int sfc_key(dbi_engine_raw *p, const char *key, const char *val,
                   int line, int row, drawbar_error *err)
{
    char tail[16];
    if (snprintf(tail, sizeof tail, "sfc_%d", row) < 0
        || strcmp(tail, key) != 0 || row < 1 || row > MAX_SFC_ROWS)
        return dbi_io_ferr(err, p->file, line, key, "a map row is sfc_1 .. sfc_%d, "
                           "one per speed", MAX_SFC_ROWS);
    if (p->sfc_line[row - 1])
        return dbi_io_ferr(err, p->file, line, key, "duplicated key (first given at "
                           "line %d): give each key once", p->sfc_line[row - 1]);
    if (!(p->sfc[row - 1] = dup_text(val)))
        return dbi_error_set(err, DRAWBAR_ENOMEM, p->file, line, key, NULL,
                             "out of memory");
    p->sfc_line[row - 1] = line;
    return DRAWBAR_OK;
}

int dbi_engine_raw_key(dbi_engine_raw *p, const char *key, const char *val,
                       int line, drawbar_error *err)
{
    int sec = p->sec;
    if (sec == S_SKIP)
        return DRAWBAR_OK;
    if (!*val)
        return dbi_io_ferr(err, p->file, line, key, "missing value");
    int row = 0;
    if (sec == S_FUEL && sscanf(key, "sfc_%d", &row) == 1)
        return sfc_key(p, key, val, line, row, err);
    int idx = -1;
    for (size_t i = 0; i < NKEYS; i++)
        if (keys[i].sec == sec && strcmp(keys[i].key, key) == 0)
            idx = (int)i;
    if (idx < 0) {
        char list[512];
        key_list(sec, list, sizeof list);
        return dbi_io_ferr(err, p->file, line, key, "unknown key in [%s]: allowed %s",
                           sec_names[sec], list);
    }
    if (p->line[idx])
        return dbi_io_ferr(err, p->file, line, key, "duplicated key (first given at "
                           "line %d): give each key once", p->line[idx]);
    if (!(p->value[idx] = dup_text(val)))
        return dbi_error_set(err, DRAWBAR_ENOMEM, p->file, line, key, NULL,
                             "out of memory");
    p->line[idx] = line;
    return DRAWBAR_OK;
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
    if (strlen(text) >= buflen)
        return -1;
    snprintf(buf, buflen, "%s", text);
    int n = 0;
    char *s = buf;
    for (;;) {
        char *comma = strchr(s, ',');
        if (comma)
            *comma = '\0';
        if (n >= max)
            return -1;
        items[n++] = dbi_ini_trim(s);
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
    return end != text && *dbi_ini_trim(end) == '\0';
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
                      int max, drawbar_error *err)
{
    char buf[LINE_MAX_];
    char *items[MAX_ITEMS + 1];
    int n = split(text, buf, sizeof buf, items, max);
    if (n < 0) {
        dbi_io_ferr(err, p->file, line, key, "more than %d values", max);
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
            dbi_io_ferr(err, p->file, line, key, "value %d is empty: give a comma-separated list", i + 1);
            return -1;
        }
        if (shared && i < n - 1)
            snprintf(one, sizeof one, "%s %s", items[i], shared);
        else
            snprintf(one, sizeof one, "%s", items[i]);
        if (dbi_quantity_parse(one, dimension, &out[i], msg, sizeof msg) != 0) {
            dbi_io_ferr(err, p->file, line, key, "value %d: %s", i + 1, msg);
            return -1;
        }
    }
    return n;
}

/* The lists "speeds" (vs, at line ls; rad/s) and "torques" (vt, line lt;
 * N m) of a section, at most max values each, into omega (*n) and torque
 * (*m); -1 with err filled on failure. */
static int parse_speeds_torques(const parsed *p, int ls, const char *vs,
                                double *omega, int lt, const char *vt,
                                double *torque, int max, int *n, int *m,
                                drawbar_error *err)
{
    *n = parse_list(p, ls, "speeds", vs, "angular_speed", omega, max, err);
    if (*n < 0)
        return -1;
    *m = parse_list(p, lt, "torques", vt, "torque", torque, max, err);
    return *m < 0 ? -1 : 0;
}

static int parse_one(const parsed *p, int line, const char *key,
                     const char *text, const char *dimension, double *out,
                     drawbar_error *err)
{
    char msg[256];
    if (dbi_quantity_parse(text, dimension, out, msg, sizeof msg) != 0) {
        dbi_io_ferr(err, p->file, line, key, "%s", msg);
        return -1;
    }
    return 0;
}

/* Specific consumption items: "240 g/kWh" or "0.29 L/kWh" (with a
 * shared trailing unit as for other lists), to kg/J. */
static int parse_sfc_row(const parsed *p, int line, const char *key,
                         const char *text, double rho, double *out, int want,
                         drawbar_error *err)
{
    char buf[LINE_MAX_];
    char *items[MAX_ITEMS + 1];
    int n = split(text, buf, sizeof buf, items, MAX_ITEMS);
    if (n != want) {
        dbi_io_ferr(err, p->file, line, key, "%d values for %d torques: give one value per torque of [fuel] torques", n < 0 ? MAX_ITEMS : n, want);
        return -1;
    }
    const char *shared = unit_part(items[n - 1]);
    for (int i = 0; i < n; i++) {
        const char *u = bare_number(items[i]) ? shared : unit_part(items[i]);
        char *end;
        errno = 0;
        double x = strtod(items[i], &end);
        double k;
        if (strcmp(u, "kg/J") == 0)
            k = 1.0; /* SI: what drawbar_tractor_file_write writes */
        else if (strcmp(u, "g/kWh") == 0)
            k = 1e-3 / 3.6e6;
        else if (strcmp(u, "L/kWh") == 0 || strcmp(u, "l/kWh") == 0)
            k = 1e-3 / 3.6e6 * rho;
        else {
            dbi_io_ferr(err, p->file, line, key, "value %d: unit '%s': give g/kWh or L/kWh (or kg/J)", i + 1, u);
            return -1;
        }
        if (end == items[i] || errno != 0 || !isfinite(x) || !(x > 0)) {
            dbi_io_ferr(err, p->file, line, key, "value %d: '%s' is not a positive number", i + 1, items[i]);
            return -1;
        }
        out[i] = x * k;
    }
    return 0;
}

static int parse_density(const parsed *p, int line, const char *text,
                         double *rho, drawbar_error *err)
{
    char *end;
    errno = 0;
    double x = strtod(text, &end);
    const char *u = dbi_ini_trim(end);
    double k = 0;
    if (!strcmp(u, "kg/m^3") || !strcmp(u, "kg/m3") || !*u)
        k = 1.0;
    else if (!strcmp(u, "kg/L") || !strcmp(u, "kg/l") || !strcmp(u, "g/cm^3"))
        k = 1000.0;
    if (end == text || errno || !isfinite(x) || k == 0) {
        dbi_io_ferr(err, p->file, line, "density", "'%s': give a density in kg/m^3 or kg/L", text);
        return -1;
    }
    *rho = x * k;
    if (!(*rho > 500.0 && *rho < 1200.0)) {
        dbi_io_ferr(err, p->file, line, "density", "%.6g kg/m^3 is not a liquid fuel's: allowed 500 to 1200 kg/m^3", *rho);
        return -1;
    }
    return 0;
}

/* ---- engine, gearbox, fuel --------------------------------------------- */

/* [engine]: the full-load curve and the governor. */
static int read_curve(const parsed *p, drawbar_engine *e, drawbar_error *err)
{
    const char *f = p->file;
    for (int s = S_ENGINE; s <= S_GEARBOX; s++) {
        if (!p->sec_line[s]) {
            dbi_io_ferr(err, f, 1, NULL, "[%s]: missing section: the field operating point needs [engine] (full-load curve) and [gearbox] (gear ratios)", sec_names[s]);
            return -1;
        }
    }
    int ls, lt, l;
    const char *vs = val_of(p, S_ENGINE, "speeds", &ls);
    const char *vt = val_of(p, S_ENGINE, "torques", &lt);
    if (!vs || !vt) {
        dbi_io_ferr(err, f, p->sec_line[S_ENGINE], vs ? "torques" : "speeds", "missing key in [engine]: the full-load curve needs speeds and torques");
        return -1;
    }
    int n, m;
    if (parse_speeds_torques(p, ls, vs, e->omega, lt, vt, e->torque,
                             DRAWBAR_ENGINE_MAX_POINTS, &n, &m, err))
        return -1;
    if (n != m || n < 2) {
        dbi_io_ferr(err, f, lt, "torques", "%d values for %d speeds: give one torque per speed, at least 2", m, n);
        return -1;
    }
    e->npoints = n;
    for (int i = 1; i < n; i++) {
        if (!(e->omega[i] > e->omega[i - 1]) || !(e->omega[0] > 0)) {
            dbi_io_ferr(err, f, ls, "speeds", "value %d is not above the previous one: give the curve's speeds increasing", i + 1);
            return -1;
        }
    }
    for (int i = 0; i < n; i++) {
        if (!(e->torque[i] > 0)) {
            dbi_io_ferr(err, f, lt, "torques", "value %d must be positive", i + 1);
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
            dbi_io_ferr(err, f, l, "rated_speed", "%.6g rpm is not the last speed of the curve (%.6g rpm): the full-load curve ends at the rated speed, the governor line (to high_idle) follows", w * 30 / 3.14159265358979323846, e->omega_rated * 30 / 3.14159265358979323846);
            return -1;
        }
    }
    int lh, ld;
    const char *vh = val_of(p, S_ENGINE, "high_idle", &lh);
    const char *vd = val_of(p, S_ENGINE, "droop", &ld);
    if (vh && vd) {
        dbi_io_ferr(err, f, ld, "droop", "conflicts with 'high_idle' at line %d: give only one of high_idle, droop", lh);
        return -1;
    }
    if (!vh && !vd) {
        dbi_io_ferr(err, f, p->sec_line[S_ENGINE], "high_idle", "missing key in [engine]: give high_idle or droop (the governor's speed regulation)");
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
            dbi_io_ferr(err, f, ld, "droop", "%.6g is not a governor droop: allowed above 0 and below 100 %%", d);
            return -1;
        }
        e->omega_high_idle = e->omega_rated * (1.0 + d);
    }
    char msg[512];
    if (dbi_io_engine_check(e, msg, sizeof msg) != DRAWBAR_OK) {
        dbi_io_ferr(err, f, p->sec_line[S_ENGINE], NULL, "[engine] %s", msg);
        return -1;
    }
    return 0;
}

/* [gearbox]: ratios, names, tau_d (checked against the tractor t). */
static int read_gears(const parsed *p, const drawbar_tractor *t,
                      drawbar_gearbox *g, drawbar_error *err)
{
    const char *f = p->file;
    char msg[512];
    int l;
    const char *vg = val_of(p, S_GEARBOX, "ratios", &l);
    if (!vg) {
        dbi_io_ferr(err, f, p->sec_line[S_GEARBOX], "ratios", "missing key in [gearbox]: give the gear ratios engine speed / rear axle speed, lowest gear first");
        return -1;
    }
    int ng = parse_list(p, l, "ratios", vg, "none", g->tau, DRAWBAR_GEARS_MAX,
                        err);
    if (ng < 0)
        return -1;
    g->ngears = ng;
    for (int i = 0; i < ng; i++) {
        if (!(g->tau[i] > 0) || !(g->tau[i] < 1e4)) {
            dbi_io_ferr(err, f, l, "ratios", "value %d (%.6g) must be a ratio above 0 and below 10000", i + 1, g->tau[i]);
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
            dbi_io_ferr(err, f, lnm, "names", "%d names for %d ratios: give one name per gear", nn < 0 ? MAX_ITEMS : nn, ng);
            return -1;
        }
        for (int i = 0; i < nn; i++) {
            size_t len = strlen(items[i]);
            if (len == 0 || len >= DRAWBAR_GEAR_NAME || strchr(items[i], ' ')) {
                dbi_io_ferr(err, f, lnm, "names", "name %d '%s': give 1 to %d characters without blanks", i + 1, items[i], DRAWBAR_GEAR_NAME - 1);
                return -1;
            }
            for (int j = 0; j < i; j++) {
                if (strcmp(g->name[j], items[i]) == 0) {
                    dbi_io_ferr(err, f, lnm, "names", "'%s' names two gears", items[i]);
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
        if (dbi_io_gearbox_check(g, t, msg, sizeof msg) != DRAWBAR_OK) {
            dbi_io_ferr(err, f, l, NULL, "%s", msg);
            return -1;
        }
    }

    return 0;
}

/* [fuel]: the fuel model, density and map (optional). */
static int read_fuel(const parsed *p, drawbar_engine *e, drawbar_error *err)
{
    const char *f = p->file;
    char msg[512];
    int l;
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
                dbi_io_ferr(err, f, l, "model", "asabe-d497 takes no map: remove speeds, torques and sfc_* or say model = map");
                return -1;
            }
        } else {
            dbi_io_ferr(err, f, l, "model", "'%s' is not a fuel model: allowed map, asabe-d497", vm);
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
        dbi_io_ferr(err, f, p->sec_line[S_FUEL], vfs ? "torques" : "speeds", "missing key in [fuel]: a fuel map needs speeds, torques and one sfc_N row per speed");
        return -1;
    }
    int ns, nt;
    if (parse_speeds_torques(p, lfs, vfs, e->map_omega, lft, vft,
                             e->map_torque, DRAWBAR_FUEL_MAP_MAX, &ns, &nt,
                             err))
        return -1;
    e->map_nomega = ns;
    e->map_ntorque = nt;
    for (int r = 0; r < MAX_SFC_ROWS; r++) {
        char key[16];
        snprintf(key, sizeof key, "sfc_%d", r + 1);
        if (r < ns && !p->sfc_line[r]) {
            dbi_io_ferr(err, f, p->sec_line[S_FUEL], key, "missing key in [fuel]: give one row sfc_1 .. sfc_%d per speed", ns);
            return -1;
        }
        if (r >= ns && p->sfc_line[r]) {
            dbi_io_ferr(err, f, p->sfc_line[r], key, "there are only %d speeds: rows sfc_1 .. sfc_%d", ns, ns);
            return -1;
        }
        if (r < ns
            && parse_sfc_row(p, p->sfc_line[r], key, p->sfc[r],
                             e->fuel_density, e->map_sfc + r * nt, nt, err))
            return -1;
    }
    if (dbi_io_engine_check(e, msg, sizeof msg) != DRAWBAR_OK) {
        dbi_io_ferr(err, f, p->sec_line[S_FUEL], NULL, "[fuel] %s", msg);
        return -1;
    }
    return 0;
}

static int read_engine(const parsed *p, const drawbar_tractor *t,
                       drawbar_engine *e, drawbar_gearbox *g, drawbar_error *err)
{
    drawbar_engine_init(e);
    memset(g, 0, sizeof *g);
    if (read_curve(p, e, err) != 0 || read_gears(p, t, g, err) != 0)
        return -1;
    return read_fuel(p, e, err);
}

int dbi_engine_raw_finish(const dbi_engine_raw *r, const drawbar_tractor *t,
                          drawbar_engine *e, drawbar_gearbox *g,
                          drawbar_error *err)
{
    return read_engine(r, t, e, g, err) == 0 ? DRAWBAR_OK : DRAWBAR_EINVAL;
}

int dbi_engine_raw_implement(const dbi_engine_raw *p, drawbar_implement_file *out,
                             drawbar_error *err)
{
    const char *file = p->file;
    int l = 0, la, lw, lt;
    double F_i = 1.0, A = 0, B = 0, C = 0, w = 0, d = 0.01, ww = 0;
    const char *v;
    if (!p->sec_line[S_IMPLEMENT])
        return dbi_io_ferr(err, file, 1, NULL, "[implement]: missing section");
    v = val_of(p, S_IMPLEMENT, "name", &l);
    dbi_copy_text(out->name, sizeof out->name, v ? v : file);
    if ((v = val_of(p, S_IMPLEMENT, "F_i", &l))
        && parse_one(p, l, "F_i", v, "none", &F_i, err))
        return DRAWBAR_EINVAL;
    if (!(v = val_of(p, S_IMPLEMENT, "A", &la))) {
        dbi_io_ferr(err, file, p->sec_line[S_IMPLEMENT], "A", "missing key in [implement]: give the ASABE D497 coefficients A (and B, C) in N/(m cm), N h/(m cm km), N h^2/(m cm km^2)");
        return DRAWBAR_EINVAL;
    }
    if (parse_one(p, la, "A", v, "none", &A, err))
        return DRAWBAR_EINVAL;
    if ((v = val_of(p, S_IMPLEMENT, "B", &l))
        && parse_one(p, l, "B", v, "none", &B, err))
        return DRAWBAR_EINVAL;
    if ((v = val_of(p, S_IMPLEMENT, "C", &l))
        && parse_one(p, l, "C", v, "none", &C, err))
        return DRAWBAR_EINVAL;
    const char *vw = val_of(p, S_IMPLEMENT, "width", &lw);
    const char *vt = val_of(p, S_IMPLEMENT, "tools", &lt);
    if (vw && vt) {
        dbi_io_ferr(err, file, lt, "tools", "conflicts with 'width' at line %d: give only one of width, tools", lw);
        return DRAWBAR_EINVAL;
    }
    if (!vw && !vt) {
        dbi_io_ferr(err, file, p->sec_line[S_IMPLEMENT], "width", "missing key in [implement]: give width (m) or tools (a count, for the D497 rows given per tool)");
        return DRAWBAR_EINVAL;
    }
    if (vw && parse_one(p, lw, "width", vw, "length", &w, err))
        return DRAWBAR_EINVAL;
    if (vt && parse_one(p, lt, "tools", vt, "none", &w, err))
        return DRAWBAR_EINVAL;
    if ((v = val_of(p, S_IMPLEMENT, "depth", &l))
        && parse_one(p, l, "depth", v, "length", &d, err))
        return DRAWBAR_EINVAL;
    ww = vw ? w : 0.0;
    if ((v = val_of(p, S_IMPLEMENT, "working_width", &l))
        && parse_one(p, l, "working_width", v, "length", &ww, err))
        return DRAWBAR_EINVAL;
    if (vt && !(ww > 0)) {
        dbi_io_ferr(err, file, p->sec_line[S_IMPLEMENT], "working_width", "missing key in [implement]: with tools, give the working width for per-hectare figures");
        return DRAWBAR_EINVAL;
    }
    if (drawbar_implement_from_d497(F_i, A, B, C, w, d, &out->implement) != DRAWBAR_OK) {
        drawbar_implement x = {F_i, A, B, C, w, d};
        char msg[256];
        if (dbi_io_implement_check(&x, msg, sizeof msg) == DRAWBAR_OK)
            snprintf(msg, sizeof msg, "rejected by the library");
        dbi_io_ferr(err, file, p->sec_line[S_IMPLEMENT], NULL, "%s", msg);
        return DRAWBAR_EINVAL;
    }
    if (!(ww > 0 && ww < 100)) {
        dbi_io_ferr(err, file, l, "working_width", "%.6g m: allowed above 0 and below 100 m", ww);
        return DRAWBAR_EINVAL;
    }
    out->working_width = ww;
    return DRAWBAR_OK;
}

void dbi_engine_raw_skip(dbi_engine_raw *r)
{
    r->sec = S_SKIP;
}
