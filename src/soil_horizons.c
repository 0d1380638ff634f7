/*
 * soil_horizons.c -- the soil's strength per horizon (doc/model.md section
 * 16, "Soil strength per horizon"): a loose topsoil and a firm subsoil
 * each with its own precompression stress, so that the compaction risk
 * (S.9) compares the stress at each depth with that depth's strength, as
 * Terranimo does per layer; and its text form "0.3m:40kPa,
 * fine:1.5g/cm3:20%" (drawbar_io.h).
 *
 * A depth on a boundary belongs to the horizon above: horizon i holds
 * bottom[i-1] < z <= bottom[i].  The strength of a horizon is given, or
 * estimated from texture, dry bulk density and water content by
 * drawbar_precompression_stress (Saffih-Hdadi et al. 2009, src/
 * soil_strength.c); the units are those of the units module.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "io_internal.h"

void drawbar_soil_strength_init(drawbar_soil_strength *s)
{
    if (s)
        memset(s, 0, sizeof *s);
}

/* Horizon h (index i of s) as a next horizon below s->h[0 .. i-1]: its
 * bottom and strength.  DRAWBAR_OK or DRAWBAR_EINVAL naming the field. */
static int check_horizon(const drawbar_soil_strength *s, int i,
                         const drawbar_horizon *h, drawbar_error *err)
{
    if (i >= DRAWBAR_HORIZONS_MAX)
        return dbi_error_num(err, DRAWBAR_EINVAL, "horizons", i + 1,
                             "%d horizons are too many: allowed [1, %d]",
                             i + 1, DRAWBAR_HORIZONS_MAX);
    double above = i > 0 ? s->h[i - 1].bottom : 0.0;
    if (i > 0 && above == 0.0)
        return dbi_error_num(err, DRAWBAR_EINVAL, "bottom", h->bottom,
                             "horizon %d lies below horizon %d, which has no "
                             "bottom (reaches down without end): only the "
                             "last horizon may leave out its bottom", i + 1,
                             i);
    if (!(isfinite(h->bottom) && h->bottom >= 0.0
          && h->bottom <= DRAWBAR_HORIZON_BOTTOM_MAX))
        return dbi_error_num(err, DRAWBAR_EINVAL, "bottom", h->bottom,
                             "'%g' m is out of range: allowed (0, %g] m (the "
                             "horizon's bottom below the surface; 0: none)",
                             h->bottom, DRAWBAR_HORIZON_BOTTOM_MAX);
    if (h->bottom > 0.0 && !(h->bottom > above))
        return dbi_error_num(err, DRAWBAR_EINVAL, "bottom", h->bottom,
                             "'%g' m is out of range: allowed (%g, %g] m "
                             "(horizon %d's bottom, below horizon %d's)",
                             h->bottom, above, DRAWBAR_HORIZON_BOTTOM_MAX,
                             i + 1, i);
    if (!(isfinite(h->sigma_pc) && h->sigma_pc > 0.0
          && h->sigma_pc <= DRAWBAR_HORIZON_PC_MAX))
        return dbi_error_num(err, DRAWBAR_EINVAL, "sigma_pc", h->sigma_pc,
                             "'%g' Pa is out of range: allowed (0, %g] Pa "
                             "(horizon %d's precompression stress)",
                             h->sigma_pc, DRAWBAR_HORIZON_PC_MAX, i + 1);
    if (h->texture != 0 && !drawbar_texture_eu_name(h->texture))
        return dbi_error_num(err, DRAWBAR_EINVAL, "texture", h->texture,
                             "%d is not a texture class: allowed [0, %d] (0: "
                             "strength given)", h->texture,
                             DRAWBAR_TEXTURES_EU);
    return DRAWBAR_OK;
}

static int append(drawbar_soil_strength *s, const drawbar_horizon *h,
                  drawbar_error *err)
{
    if (!s)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_soil_strength_add: NULL argument");
    int i = s->n < 0 ? 0 : s->n;
    int rc = check_horizon(s, i, h, err);
    if (rc)
        return rc;
    s->h[i] = *h;
    s->n = i + 1;
    return DRAWBAR_OK;
}

int drawbar_soil_strength_add(drawbar_soil_strength *s, double bottom,
                              double sigma_pc, drawbar_error *err)
{
    drawbar_horizon h = {bottom, sigma_pc, 0, 0.0, 0.0};
    return append(s, &h, err);
}

int drawbar_soil_strength_add_estimate(drawbar_soil_strength *s, double bottom,
                                       int cls, double rho_d, double w,
                                       drawbar_error *err)
{
    drawbar_horizon h = {bottom, 0.0, cls, rho_d, w};
    int rc = drawbar_precompression_stress(cls, rho_d, w, &h.sigma_pc, err);
    return rc ? rc : append(s, &h, err);
}

int drawbar_soil_strength_check(const drawbar_soil_strength *s,
                                drawbar_error *err)
{
    if (!s)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_soil_strength_check: NULL argument");
    if (s->n < 1 || s->n > DRAWBAR_HORIZONS_MAX)
        return dbi_error_num(err, DRAWBAR_EINVAL, "horizons", s->n,
                             "%d horizons: allowed [1, %d]", s->n,
                             DRAWBAR_HORIZONS_MAX);
    for (int i = 0; i < s->n; i++) {
        int rc = check_horizon(s, i, &s->h[i], err);
        if (rc)
            return rc;
    }
    return DRAWBAR_OK;
}

int drawbar_soil_strength_horizon(const drawbar_soil_strength *s, double z)
{
    if (!s || s->n < 1 || s->n > DRAWBAR_HORIZONS_MAX
        || !(isfinite(z) && z > 0.0))
        return -1;
    /* on a boundary (to DRAWBAR_HORIZON_BOUNDARY_TOL, so that a depth
     * summed as 0.2 + 0.1 m = 0.30000000000000004 is on 0.3 m): the
     * horizon above */
    for (int i = 0; i < s->n; i++)
        if (s->h[i].bottom == 0.0
            || z <= s->h[i].bottom + DRAWBAR_HORIZON_BOUNDARY_TOL)
            return i;
    return -1;
}

int drawbar_soil_strength_at(const drawbar_soil_strength *s, double z,
                             double *sigma_pc, drawbar_error *err)
{
    if (!sigma_pc)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_soil_strength_at: NULL argument");
    int rc = drawbar_soil_strength_check(s, err);
    if (rc)
        return rc;
    if (!(isfinite(z) && z > 0.0))
        return dbi_error_num(err, DRAWBAR_EINVAL, "z", z,
                             "depth '%g' m is not a positive finite value",
                             z);
    int i = drawbar_soil_strength_horizon(s, z);
    if (i < 0)
        return dbi_error_num(err, DRAWBAR_EINVAL, "z", z,
                             "depth %g m is below the last horizon's bottom "
                             "%g m: the soil's strength is not known there "
                             "(allowed (0, %g] m; leave out the last bottom "
                             "to extend that horizon down)", z,
                             s->h[s->n - 1].bottom, s->h[s->n - 1].bottom);
    *sigma_pc = s->h[i].sigma_pc;
    return DRAWBAR_OK;
}

int drawbar_compaction_risk(const drawbar_soil_strength *s, const double *z,
                            const double *sigma_z, int nz, double *ratio,
                            drawbar_error *err)
{
    if ((nz > 0 && (!z || !sigma_z || !ratio)) || nz < 0)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_compaction_risk: NULL argument or "
                             "nz < 0");
    if (!s || s->n == 0) { /* the strength not known: no risk */
        for (int i = 0; i < nz; i++)
            ratio[i] = NAN;
        return DRAWBAR_OK;
    }
    for (int i = 0; i < nz; i++) { /* every depth first: ratio untouched */
        double S = 0.0;
        int rc = drawbar_soil_strength_at(s, z[i], &S, err);
        if (rc)
            return rc;
    }
    for (int i = 0; i < nz; i++) {
        double S = s->h[drawbar_soil_strength_horizon(s, z[i])].sigma_pc;
        ratio[i] = sigma_z[i] / S; /* (S.9) with this depth's strength */
    }
    return DRAWBAR_OK;
}

int drawbar_stress_limit_from_strength(drawbar_stress_limit *lim,
                                       const drawbar_soil_strength *s,
                                       drawbar_error *err)
{
    if (!lim)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_stress_limit_from_strength: NULL "
                             "argument");
    if (!s || s->n == 0) {
        lim->sigma_max = 0.0;
        return DRAWBAR_OK;
    }
    double S = 0.0;
    int rc = drawbar_soil_strength_at(s, lim->z, &S, err);
    if (!rc)
        lim->sigma_max = S;
    return rc;
}

/* ---- the text form (drawbar_io.h) ---------------------------------------- */

enum { FIELDS_MAX = 4, PART_MAX = 128 };

/* [p, p + n) without blanks at either end into buf (PART_MAX); 0 when it
 * does not fit. */
static int trimmed(const char *p, size_t n, char *buf)
{
    while (n > 0 && (*p == ' ' || *p == '\t'))
        p++, n--;
    while (n > 0 && (p[n - 1] == ' ' || p[n - 1] == '\t'))
        n--;
    if (n >= PART_MAX)
        return 0;
    memcpy(buf, p, n);
    buf[n] = '\0';
    return 1;
}

/* An error about part of horizon i (text hz): "horizon I ('HZ'): what". */
static int part_error(drawbar_error *err, int i, const char *hz,
                      const char *part, const char *what)
{
    return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, part,
                         "horizon %d ('%.100s'): %s", i + 1, hz, what);
}

/* A quantity field of horizon i; -1 on failure (err filled). */
static int quantity(drawbar_error *err, int i, const char *hz,
                    const char *field, const char *name, const char *dim,
                    double *v)
{
    char e[256], what[400];
    if (dbi_quantity_parse(field, dim, v, e, sizeof e) == 0)
        return 0;
    snprintf(what, sizeof what, "%s '%.60s': %s", name, field, e);
    part_error(err, i, hz, field, what);
    return -1;
}

/* Horizon i from its text hz, the last one when last, onto *s. */
static int horizon(const char *hz, int i, int last, drawbar_soil_strength *s,
                   drawbar_error *err)
{
    char f[FIELDS_MAX][PART_MAX];
    int nf = 0;
    for (const char *p = hz;;) {
        const char *colon = strchr(p, ':');
        size_t n = colon ? (size_t)(colon - p) : strlen(p);
        if (nf == FIELDS_MAX)
            return part_error(err, i, hz, hz,
                              "more than 4 fields: give BOTTOM:STRENGTH or "
                              "BOTTOM:CLASS:DENSITY:WATER (e.g. 0.3m:40kPa, "
                              "0.3m:fine:1.5g/cm3:20%)");
        if (!trimmed(p, n, f[nf]) || !f[nf][0])
            return part_error(err, i, hz, hz,
                              "an empty or too long field: give "
                              "BOTTOM:STRENGTH or BOTTOM:CLASS:DENSITY:WATER");
        nf++;
        if (!colon)
            break;
        p = colon + 1;
    }
    int has_bottom = nf == 2 || nf == 4, k = 0;
    double bottom = 0.0;
    if (!has_bottom && !last)
        return part_error(err, i, hz, hz,
                          "no BOTTOM: every horizon but the last needs its "
                          "bottom (e.g. 0.3m:40kPa)");
    if (has_bottom) {
        if (quantity(err, i, hz, f[0], "bottom", "length", &bottom))
            return DRAWBAR_EINVAL;
        if (!(bottom > 0.0)) /* 0 means "none" in the struct: say so here */
            return part_error(err, i, hz, f[0],
                              "bottom: allowed (0, 10] m (leave out BOTTOM: "
                              "for a last horizon without end)");
        k = 1;
    }
    drawbar_error e = DRAWBAR_ERROR_INIT;
    int rc;
    const char *bad = hz;
    if (nf - k == 1) {
        double pc;
        if (quantity(err, i, hz, f[k], "strength", "pressure", &pc))
            return DRAWBAR_EINVAL;
        rc = drawbar_soil_strength_add(s, bottom, pc, &e);
        if (rc && !strcmp(e.key, "sigma_pc"))
            bad = f[k];
    } else {
        int cls = drawbar_texture_eu_index(f[k]);
        double rho, w;
        if (cls < 0)
            return part_error(err, i, hz, f[k],
                              "texture class: not coarse, medium, "
                              "medium-fine, fine or very-fine (the European "
                              "/ FAO classes)");
        if (quantity(err, i, hz, f[k + 1], "bulk density", "density", &rho)
            || quantity(err, i, hz, f[k + 2], "water content", "ratio", &w))
            return DRAWBAR_EINVAL;
        rc = drawbar_soil_strength_add_estimate(s, bottom, cls, rho, w, &e);
        if (rc && !strcmp(e.key, "bulk_density"))
            bad = f[k + 1];
        else if (rc && !strcmp(e.key, "water_content"))
            bad = f[k + 2];
    }
    if (rc && !strcmp(e.key, "bottom") && has_bottom)
        bad = f[0];
    if (rc)
        return part_error(err, i, hz, bad, e.message);
    return DRAWBAR_OK;
}

int drawbar_soil_strength_parse(const char *text, drawbar_soil_strength *s,
                                drawbar_error *err)
{
    if (!text || !s)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "missing strength: give horizons "
                             "BOTTOM:STRENGTH, ... (e.g. 0.3m:40kPa, 90kPa)");
    drawbar_soil_strength out;
    drawbar_soil_strength_init(&out);
    char hz[PART_MAX];
    int i = 0;
    for (const char *p = text;; i++) {
        const char *comma = strchr(p, ',');
        size_t n = comma ? (size_t)(comma - p) : strlen(p);
        if (!trimmed(p, n, hz))
            return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, text,
                                 "horizon %d is too long (more than %d "
                                 "characters)", i + 1, PART_MAX - 1);
        if (!hz[0])
            return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, text,
                                 "horizon %d is empty: give BOTTOM:STRENGTH, "
                                 "... (e.g. 0.3m:40kPa, 90kPa)", i + 1);
        if (i >= DRAWBAR_HORIZONS_MAX)
            return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, hz,
                                 "horizon %d ('%.100s'): more than %d "
                                 "horizons: allowed [1, %d]", i + 1, hz,
                                 DRAWBAR_HORIZONS_MAX, DRAWBAR_HORIZONS_MAX);
        int rc = horizon(hz, i, !comma, &out, err);
        if (rc)
            return rc;
        if (!comma)
            break;
        p = comma + 1;
    }
    *s = out;
    return DRAWBAR_OK;
}

/* The shortest "%.*g" + unit text of x / scale that the units module
 * reads back to x, bit for bit, into t (plain decimals before exponents);
 * 0 when none does (the division by scale need not be exact). */
static int shortest(char *t, size_t n, double x, double scale,
                    const char *unit, const char *dim)
{
    for (int any = 0; any < 2; any++)
        for (int p = 1; p <= 17; p++) {
            double y;
            snprintf(t, n, "%.*g%s", p, x / scale, unit);
            if ((any || !strchr(t, 'e'))
                && dbi_quantity_parse(t, dim, &y, NULL, 0) == 0 && y == x)
                return 1;
        }
    return 0;
}

/* x (SI) in unit (scale: SI per unit) with the fewest digits that read
 * back to x, else in the SI unit si_unit (scale 1: %.17g reads back),
 * appended to buf at *k. */
static void exact(char *buf, size_t len, size_t *k, double x, double scale,
                  const char *unit, const char *si_unit, const char *dim)
{
    char t[64];
    if (!shortest(t, sizeof t, x, scale, unit, dim)
        && !shortest(t, sizeof t, x, 1.0, si_unit, dim))
        snprintf(t, sizeof t, "%.17g%s", x, si_unit);
    int w = snprintf(buf + *k, *k < len ? len - *k : 0, "%s", t);
    *k += (size_t)(w > 0 ? w : 0);
}

/* The literal text s appended to buf at *k. */
static void lit(char *buf, size_t len, size_t *k, const char *s)
{
    int w = snprintf(buf + *k, *k < len ? len - *k : 0, "%s", s);
    *k += (size_t)(w > 0 ? w : 0);
}

int drawbar_soil_strength_format(const drawbar_soil_strength *s, char *buf,
                                 size_t len)
{
    if (buf && len)
        buf[0] = '\0';
    if (!buf || !len || drawbar_soil_strength_check(s, NULL))
        return -1;
    size_t k = 0;
    for (int i = 0; i < s->n; i++) {
        const drawbar_horizon *h = &s->h[i];
        if (i)
            lit(buf, len, &k, ",");
        if (h->bottom > 0.0) {
            exact(buf, len, &k, h->bottom, 1.0, "m", "m", "length");
            lit(buf, len, &k, ":");
        }
        if (!h->texture) {
            exact(buf, len, &k, h->sigma_pc, 1e3, "kPa", "Pa", "pressure");
            continue;
        }
        char name[32];
        snprintf(name, sizeof name, "%s", drawbar_texture_eu_name(h->texture));
        for (char *c = name; *c; c++)
            if (*c == ' ')
                *c = '-';
        lit(buf, len, &k, name);
        lit(buf, len, &k, ":");
        exact(buf, len, &k, h->rho_d, 1e3, "g/cm3", "kg/m3", "density");
        lit(buf, len, &k, ":");
        exact(buf, len, &k, h->w, 0.01, "%", "", "ratio");
    }
    if (k >= len) {
        if (len)
            buf[0] = '\0';
        return -1;
    }
    return (int)k;
}
