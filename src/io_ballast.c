/*
 * io_ballast.c -- the [ballast] section of a tractor file (the defaults of
 * `drawbar ballast`), the options it gives, and tyre load/inflation
 * tables (see drawbar_io.h).
 */
#include <stdio.h>
#include <string.h>

#include "io_internal.h"

/* Parse "PRESSURE:LOAD, ..." into *tb; -1 with a message on failure. */
static int tyre_table(const char *text, drawbar_tyre_load_table *tb,
                            char *err, size_t errlen)
{
    memset(tb, 0, sizeof *tb);
    const char *p = text;
    for (;;) {
        const char *comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        char row[128], e[256];
        if (len >= sizeof row) {
            snprintf(err, errlen, "a row is too long");
            return -1;
        }
        memcpy(row, p, len);
        row[len] = '\0';
        char *colon = strchr(row, ':');
        if (!colon) {
            snprintf(err, errlen, "'%.100s' is not PRESSURE:LOAD (e.g. "
                     "1.2bar:3900kg)", row);
            return -1;
        }
        *colon = '\0';
        if (tb->npoints >= DRAWBAR_TYRE_TABLE_MAX) {
            snprintf(err, errlen, "more than %d rows", DRAWBAR_TYRE_TABLE_MAX);
            return -1;
        }
        double pr, ld;
        if (dbi_quantity_parse(row, "pressure", &pr, e, sizeof e) != 0) {
            snprintf(err, errlen, "pressure '%.60s': %.150s", row, e);
            return -1;
        }
        if (dbi_quantity_parse(colon + 1, "mass", &ld, e, sizeof e) == 0)
            ld *= DRAWBAR_G;
        else if (dbi_quantity_parse(colon + 1, "force", &ld, e, sizeof e)
                 != 0) {
            snprintf(err, errlen, "load '%.60s': not a mass (kg, t) or a force "
                     "(N, kN)", colon + 1);
            return -1;
        }
        if (!(pr > 0.0) || !(ld > 0.0)) {
            snprintf(err, errlen, "'%.60s:%.60s': pressure and load must be "
                     "positive", row, colon + 1);
            return -1;
        }
        int i = tb->npoints;
        if (i > 0 && !(pr > tb->pressure[i - 1] && ld >= tb->load[i - 1])) {
            snprintf(err, errlen, "'%.60s:%.60s': the pressures must increase and "
                     "the loads must not fall from row to row", row,
                     colon + 1);
            return -1;
        }
        tb->pressure[i] = pr;
        tb->load[i] = ld;
        tb->npoints++;
        if (!comma)
            break;
        p = comma + 1;
    }
    if (tb->npoints < 2) {
        snprintf(err, errlen, "give at least two PRESSURE:LOAD rows");
        return -1;
    }
    return 0;
}

int drawbar_tyre_table_parse(const char *text, drawbar_tyre_load_table *table,
                             drawbar_error *err)
{
    char msg[512];
    drawbar_tyre_load_table tb;
    if (!text || !table)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "missing table: give PRESSURE:LOAD rows");
    if (tyre_table(text, &tb, msg, sizeof msg) != 0)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, text, "%s",
                             msg);
    *table = tb;
    return DRAWBAR_OK;
}

/* The keys of [ballast]: dimension, or NULL for a tyre table. */
static const struct {
    const char *key, *dimension;
} ballast_keys[] = {
    {"front_carrier", "length"}, {"rear_ballast", "length"},
    {"max_mass", "mass"},        {"min_front_share", "ratio"},
    {"tyre_table_front", NULL},  {"tyre_table_rear", NULL},
    {"max_subsoil_stress", "pressure"},
    {"profile", NULL},           {"soil_strength", NULL},
};
enum { KEY_PROFILE = 7 };  /* a flag, true or false */
enum { KEY_STRENGTH = 8 }; /* horizons, drawbar_soil_strength_parse */
enum { NKEYS = sizeof ballast_keys / sizeof *ballast_keys };

static int ballast_error(drawbar_error *err, const char *file, int line,
                         const char *key, const char *value, const char *msg)
{
    return dbi_error_set(err, DRAWBAR_EINVAL, file, line, key, value, "%s",
                         msg);
}

/* profile = true|false into b->profile. */
static int profile_key(drawbar_ballast_file *b, const char *file,
                       const char *key, const char *value, int line,
                       drawbar_error *err)
{
    if (strcmp(value, "true") && strcmp(value, "false")) {
        char msg[256];
        snprintf(msg, sizeof msg, "'%.200s' is not a flag: give true or "
                 "false", value);
        return ballast_error(err, file, line, key, value, msg);
    }
    b->profile = !strcmp(value, "true");
    b->has_profile = 1;
    return DRAWBAR_OK;
}

/* soil_strength = horizons into b->soil_strength. */
static int strength_key(drawbar_ballast_file *b, const char *file,
                        const char *key, const char *value, int line,
                        drawbar_error *err)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (drawbar_soil_strength_parse(value, &b->soil_strength, &e))
        return ballast_error(err, file, line, key, value, e.message);
    /* the advice's limit is the strength at its depth: the horizons must
     * reach it (drawbar_ballast_file_options would otherwise have none) */
    drawbar_stress_limit lim;
    drawbar_stress_limit_default(&lim);
    if (drawbar_stress_limit_from_strength(&lim, &b->soil_strength, &e)) {
        char msg[sizeof e.message + 80];
        snprintf(msg, sizeof msg,
                 "the horizons end above the advice's stress depth %g m: %s",
                 lim.z, e.message);
        return ballast_error(err, file, line, key, value, msg);
    }
    b->has_soil_strength = 1;
    return DRAWBAR_OK;
}

int dbi_ballast_key(drawbar_ballast_file *b, const char *file,
                    const char *key, const char *value, int line,
                    drawbar_error *err)
{
    int k = -1;
    for (int i = 0; i < NKEYS; i++)
        if (!strcmp(key, ballast_keys[i].key))
            k = i;
    if (k < 0)
        return ballast_error(err, file, line, key, value,
                             "unknown key in [ballast]: allowed "
                             "front_carrier, rear_ballast, max_mass, "
                             "min_front_share, tyre_table_front, "
                             "tyre_table_rear, max_subsoil_stress, "
                             "profile, soil_strength");
    int *have[NKEYS] = {&b->has_front_carrier, &b->has_rear_ballast,
                        &b->has_max_mass, &b->has_min_front_share,
                        &b->has_tyre_table[0], &b->has_tyre_table[1],
                        &b->has_max_subsoil_stress, &b->has_profile,
                        &b->has_soil_strength};
    double *slot[4] = {&b->front_carrier, &b->rear_ballast, &b->max_mass,
                       &b->min_front_share};
    if (*have[k])
        return ballast_error(err, file, line, key, value,
                             "duplicated key in [ballast]: give each key "
                             "once");
    if (k == KEY_PROFILE)
        return profile_key(b, file, key, value, line, err);
    if ((k == KEY_STRENGTH && b->has_max_subsoil_stress)
        || (k == 6 && b->has_soil_strength))
        return ballast_error(err, file, line, key, value,
                             "give max_subsoil_stress (one strength) or "
                             "soil_strength (per horizon), not both");
    if (k == KEY_STRENGTH)
        return strength_key(b, file, key, value, line, err);
    char msg[512];
    double *to = k == 6 ? &b->max_subsoil_stress : k < 4 ? slot[k] : NULL;
    int bad = !to ? tyre_table(value, &b->tyre_table[k - 4], msg, sizeof msg)
                  : dbi_quantity_parse(value, ballast_keys[k].dimension, to,
                                       msg, sizeof msg);
    if (!bad && k == 6 && !(*to >= 0.0)) {
        snprintf(msg, sizeof msg, "'%s' is negative: give a stress >= 0 "
                 "(e.g. 80 kPa; 0: no limit)", value);
        bad = 1;
    }
    if (bad)
        return ballast_error(err, file, line, key, value, msg);
    *have[k] = 1;
    return DRAWBAR_OK;
}

void drawbar_ballast_file_options(const drawbar_ballast_file *b,
                                  drawbar_ballast_options *bo,
                                  drawbar_tyre_pressure_options *po)
{
    drawbar_ballast_options_default(bo);
    drawbar_tyre_pressure_options_default(po);
    if (!b)
        return;
    if (b->has_front_carrier)
        bo->front_arm = b->front_carrier;
    if (b->has_rear_ballast)
        bo->rear_arm = b->rear_ballast;
    if (b->has_max_mass)
        bo->max_mass = b->max_mass;
    if (b->has_min_front_share)
        bo->min_front_share = b->min_front_share;
    for (int k = 0; k < 2; k++)
        if (b->has_tyre_table[k])
            po->table[k] = b->tyre_table[k];
    if (b->has_max_subsoil_stress)
        bo->stress.sigma_max = po->stress.sigma_max = b->max_subsoil_stress;
    /* the strength at the limit's depth (the reader checked that the
     * horizons reach it) */
    if (b->has_soil_strength
        && drawbar_stress_limit_from_strength(&bo->stress, &b->soil_strength,
                                              NULL) == DRAWBAR_OK)
        po->stress.sigma_max = bo->stress.sigma_max;
    for (int k = 0; k < 2; k++)
        bo->tyre_table[k] = po->table[k];
}
