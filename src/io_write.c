/*
 * io_write.c -- writing tractor and soil files that the readers read back
 * bit for bit (the shortest round-trip decimal of every SI value), with a
 * comment per key.  The [tractor], [front_tyres], [rear_tyres] and [soil]
 * parts are what `drawbar show` has always printed; drive, [engine],
 * [gearbox], [fuel] and [ballast] follow when the tractor has them.
 */
#include <stdlib.h>
#include <string.h>

#include "io_keys.h"

/* The names of the wheel models, "wong-reece, brixius, ..." */
static void wheel_model_list(char *buf, size_t len)
{
    const char *names[DRAWBAR_WHEEL_NMODELS];
    for (int i = 0; i < DRAWBAR_WHEEL_NMODELS; i++)
        names[i] = drawbar_wheel_model_name(i);
    dbi_join(names, DRAWBAR_WHEEL_NMODELS, buf, len);
}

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
    dbi_format_exact(value, num, sizeof num);
    fprintf(f, "%s = %s\n", key, num);
}

/* The head of a written file: its intro comment, then for a preset (name
 * not NULL) "# preset NAME: DESCRIPTION", "# source: SOURCE" (when given)
 * and the line extra (when not ""), wrapped. */
static void write_head(FILE *f, const char *intro, const char *name,
                       const char *description, const char *source,
                       const char *extra)
{
    fputs(intro, f);
    if (!name)
        return;
    char line[512];
    snprintf(line, sizeof line, "preset %s: %s", name,
             description ? description : "");
    write_wrapped(f, "# ", line);
    if (source) {
        snprintf(line, sizeof line, "source: %s", source);
        write_wrapped(f, "# ", line);
    }
    if (extra[0])
        write_wrapped(f, "# ", extra);
}

/* The notes of a preset that belong to no written key, for the header. */
static void write_header_notes(FILE *f, const char *const *notes,
                               size_t nnotes)
{
    static const char *const written[] = {
        "W", "B", "K_M", "h", "L", "eta_tr", "tau_tr", "r_f", "b_f", "r_r",
        "b_r", "d_f", "d_r", "h_s_f", "h_s_r", "delta_f", "delta_r",
        "tyre_pressure_front", "tyre_pressure_rear",
        "operating_pressure_front", "operating_pressure_rear"};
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
}

/* The designation of one axle and what it gave, as comments, then the
 * designation key (a reader derives the same values from it). */
static void write_designation(FILE *f, const drawbar_tractor_file *tf, int axle)
{
    const drawbar_tyre_size *z = &tf->tyre_size[axle];
    char line[512];
    const char *kind = drawbar_tyre_kind_name(z->kind);
    snprintf(line, sizeof line,
             "tyre designation: %s%s%s, section width %.6g m, aspect ratio "
             "%.4g%s, rim %.6g m", kind ? kind : "?",
             z->prefix[0] ? ", " : "", z->prefix, z->width, z->aspect,
             z->aspect_assumed ? " (assumed: an inch size, 85 series)" : "",
             z->rim);
    write_wrapped(f, "# ", line);
    if (z->load_index) {
        snprintf(line, sizeof line, "service description: load index %d, "
                 "speed symbol %s", z->load_index, z->speed_symbol);
        write_wrapped(f, "# ", line);
    }
    static const struct {
        unsigned bit;
        const char *key, *what;
    } d[] = {{DRAWBAR_DERIVED_R, "r", " (estimate d / 2 - 0.2 h_s: give r "
              "when measured)"},
             {DRAWBAR_DERIVED_B, "b", " (section width)"},
             {DRAWBAR_DERIVED_D, "d", " (rim + 2 h_s)"},
             {DRAWBAR_DERIVED_H_S, "h_s", " (aspect x width)"}};
    double v[4] = {z->rolling_radius, z->width, z->diameter, z->section_height};
    for (size_t k = 0; k < 4; k++)
        if (tf->derived[axle] & d[k].bit) {
            snprintf(line, sizeof line, "derived from the designation: %s = "
                     "%.6g m%s", d[k].key, v[k], d[k].what);
            write_wrapped(f, "# ", line);
        }
    fprintf(f, "designation = %s\n", tf->designation[axle]);
}

/* 1 when tyre key k of the axle was derived from its designation. */
static int derived_key(const drawbar_tractor_file *tf, int axle, size_t k)
{
    static const unsigned bits[] = {DRAWBAR_DERIVED_R, DRAWBAR_DERIVED_B,
                                    DRAWBAR_DERIVED_D, DRAWBAR_DERIVED_H_S};
    return tf && tf->has_designation[axle] && k < 4
           && (tf->derived[axle] & bits[k]);
}

static int write_tractor(FILE *f, const drawbar_tractor *t,
                         const drawbar_tractor_preset *preset,
                         const drawbar_tractor_file *tf)
{
    if (!f || !t)
        return -1;
    const char *const *notes = preset ? preset->notes : NULL;
    size_t nnotes = 0;
    while (notes && notes[nnotes])
        nnotes++;
    int *used = nnotes ? calloc(nnotes, sizeof *used) : NULL;
    if (nnotes && !used)
        return -1;

    char soil[512] = "";
    if (preset && preset->default_soil)
        snprintf(soil, sizeof soil, "tested on soil: %s", preset->default_soil);
    write_head(f, "# drawbar tractor file (INI).  Values are SI (N, m) unless "
                  "a unit is given,\n# e.g. \"W = 87.2 kN\", \"h = 560 mm\", "
                  "\"L = 6.59 %\".  Comments start with ; or #.\n",
               preset ? preset->name : NULL, preset ? preset->description : NULL,
               preset ? preset->source : NULL, soil);
    write_header_notes(f, notes, nnotes);
    size_t n;
    const drawbar_param *table = drawbar_tractor_params(&n);

    fprintf(f, "\n[tractor]\n");
    static const char *const tractor_keys[] = {"W", "B", "K_M", "h", "L",
                                               "eta_tr", "tau_tr"};
    for (size_t k = 0; k < sizeof tractor_keys / sizeof tractor_keys[0]; k++) {
        const drawbar_param *p = dbi_param_find(table, n, tractor_keys[k]);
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
    if (t->drive != DRAWBAR_DRIVE_MFWD && drawbar_drive_name(t->drive)) {
        fprintf(f, "# drive mode: mfwd (front axle driven through the lead) "
                   "or 2wd (front wheels towed)\n");
        fprintf(f, "drive = %s\n", drawbar_drive_name(t->drive));
    }
    if (t->tyre_contact != DRAWBAR_TYRE_CONTACT_KELLER
        && drawbar_tyre_contact_name(t->tyre_contact)) {
        fprintf(f, "# flexible tyre's contact (doc/model.md section 11): "
                   "keller (default) or wong\n");
        fprintf(f, "tyre_contact = %s\n",
                drawbar_tyre_contact_name(t->tyre_contact));
    }
    for (int axle = 0; axle < 2; axle++) {
        fprintf(f, "\n[%s]\n", axle == 0 ? "front_tyres" : "rear_tyres");
        if (tf && tf->has_designation[axle])
            write_designation(f, tf, axle);
        for (size_t k = 0; k < DBI_N_TYRE_KEYS; k++) {
            if (derived_key(tf, axle, k))
                continue;
            const char *pn = axle == 0 ? dbi_tyre_keys[k].front : dbi_tyre_keys[k].rear;
            double v;
            drawbar_tractor_get(t, pn, &v);
            /* the optional tyre keys only when given (0: derived) */
            if (k >= 2 && v == 0.0)
                continue;
            write_key(f, dbi_param_find(table, n, pn), dbi_tyre_keys[k].key, v, notes,
                      used);
        }
    }
    free(used);
    return ferror(f) ? -1 : 0;
}

/* 1 when key is one of the names of a preset's assumed list
 * ("j_0, c_1, c_2 (where from), c_3 (where from)"). */
static int listed(const char *list, const char *key)
{
    size_t kl = strlen(key);
    for (const char *p = list; p && (p = strstr(p, key)) != NULL; p += kl) {
        int start = p == list || p[-1] == ' ' || p[-1] == ',';
        int end = !p[kl] || p[kl] == ',' || p[kl] == ' ';
        if (start && end)
            return 1;
    }
    return 0;
}

/* The head's line about the transmission efficiency eta_tr fitted
 * together with a soil preset ("" when none). */
static void fitted_eta_line(const drawbar_soil_preset *preset, char *line,
                            size_t len)
{
    line[0] = '\0';
    if (!preset || !(preset->eta_tr > 0))
        return;
    char num[40];
    dbi_format_exact(preset->eta_tr, num, sizeof num);
    snprintf(line, len, "fitted together with the transmission efficiency "
             "eta_tr = %s (a tractor value, not read from this file)", num);
}

static int write_soil(FILE *f, const drawbar_soil *s,
                      const drawbar_soil_preset *preset)
{
    if (!f || !s)
        return -1;
    char fitted[512];
    fitted_eta_line(preset, fitted, sizeof fitted);
    write_head(f, "# drawbar soil file (INI).  Values are SI (Pa, m, rad) "
                  "unless a unit is given,\n# e.g. \"c = 0.9 kPa\", \"phi = "
                  "31.5 deg\"; k_c and k_phi are SI only.\n",
               preset ? preset->name : NULL, preset ? preset->description : NULL,
               preset ? preset->source : NULL, fitted);
    if (preset && preset->assumed) {
        char line[512];
        snprintf(line, sizeof line, "assumed (not in the source): %s",
                 preset->assumed);
        write_wrapped(f, "# ", line);
    }
    size_t n;
    const drawbar_param *table = drawbar_soil_params(&n);
    fprintf(f, "\n[soil]\n");
    for (size_t i = 0; i < n; i++) {
        if (table[i].kind != DRAWBAR_PARAM_PRIMARY)
            continue;
        double v;
        drawbar_soil_get(s, table[i].name, &v);
        if (v == 0.0 && (!strcmp(table[i].name, "CI")
                         || !strncmp(table[i].name, "schreiber_", 10)))
            continue; /* optional, not given */
        if (i < 8 && dbi_soil_ci_only(s))
            continue; /* a cone-index-only soil: no Wong-Reece inputs */
        if (preset && preset->assumed && listed(preset->assumed, table[i].name))
            fprintf(f, "# ASSUMED (not in the source; see the header)\n");
        write_key(f, &table[i], table[i].name, v, NULL, NULL);
    }
    if (drawbar_texture_name(s->texture))
        fprintf(f, "# USDA texture class (describes the soil; no model reads "
                   "it)\ntexture = %s\n", drawbar_texture_name(s->texture));
    if (s->moisture > 0.0) {
        char num[40];
        dbi_format_exact(100.0 * s->moisture, num, sizeof num);
        fprintf(f, "# moisture content, of the dry mass\nmoisture = %s %%\n", num);
    }
    return ferror(f) ? -1 : 0;
}

/* "key = v1, v2, ... unit" with exact values. */
static void write_list(FILE *f, const char *key, const double *v, int n,
                       const char *unit)
{
    char num[40];
    fprintf(f, "%s = ", key);
    for (int i = 0; i < n; i++) {
        dbi_format_exact(v[i], num, sizeof num);
        fprintf(f, "%s%s", i ? ", " : "", num);
    }
    fprintf(f, "%s%s\n", unit && *unit ? " " : "", unit ? unit : "");
}

static void write_exact(FILE *f, const char *key, double v)
{
    char num[40];
    dbi_format_exact(v, num, sizeof num);
    fprintf(f, "%s = %s\n", key, num);
}

static void write_engine(FILE *f, const drawbar_engine *e,
                         const drawbar_gearbox *g)
{
    fprintf(f, "\n[engine]\n# full-load curve: engine speed, rad/s; torque, "
               "N m\n");
    write_list(f, "speeds", e->omega, e->npoints, NULL);
    write_list(f, "torques", e->torque, e->npoints, NULL);
    fprintf(f, "# no-load speed at full throttle, rad/s\n");
    write_exact(f, "high_idle", e->omega_high_idle);
    fprintf(f, "\n[gearbox]\n# engine speed / rear axle speed, lowest gear "
               "first\n");
    write_list(f, "ratios", g->tau, g->ngears, NULL);
    fprintf(f, "names = ");
    for (int i = 0; i < g->ngears; i++)
        fprintf(f, "%s%s", i ? ", " : "", g->name[i]);
    fprintf(f, "\n");
    if (g->tau_d > 0)
        write_exact(f, "tau_d", g->tau_d);
    fprintf(f, "\n[fuel]\n");
    fprintf(f, "model = %s\n",
            e->fuel_model == DRAWBAR_FUEL_MAP ? "map" : "asabe-d497");
    if (e->fuel_density > 0)
        write_exact(f, "density", e->fuel_density);
    if (e->fuel_model != DRAWBAR_FUEL_MAP)
        return;
    fprintf(f, "# specific consumption map: rows by speed (rad/s), columns "
               "by torque (N m)\n");
    write_list(f, "speeds", e->map_omega, e->map_nomega, NULL);
    write_list(f, "torques", e->map_torque, e->map_ntorque, NULL);
    for (int r = 0; r < e->map_nomega; r++) {
        char key[16];
        snprintf(key, sizeof key, "sfc_%d", r + 1);
        write_list(f, key, e->map_sfc + r * e->map_ntorque, e->map_ntorque,
                   "kg/J");
    }
}

static void write_ballast(FILE *f, const drawbar_ballast_file *b)
{
    fprintf(f, "\n[ballast]\n");
    if (b->has_front_carrier)
        write_exact(f, "front_carrier", b->front_carrier);
    if (b->has_rear_ballast)
        write_exact(f, "rear_ballast", b->rear_ballast);
    if (b->has_max_mass)
        write_exact(f, "max_mass", b->max_mass);
    if (b->has_min_front_share)
        write_exact(f, "min_front_share", b->min_front_share);
    if (b->has_max_subsoil_stress)
        write_exact(f, "max_subsoil_stress", b->max_subsoil_stress);
    if (b->has_profile)
        fprintf(f, "profile = %s\n", b->profile ? "true" : "false");
    char hz[DRAWBAR_SOIL_STRENGTH_TEXT_MAX];
    if (b->has_soil_strength
        && drawbar_soil_strength_format(&b->soil_strength, hz, sizeof hz) > 0)
        fprintf(f, "soil_strength = %s\n", hz);
    for (int k = 0; k < 2; k++) {
        const drawbar_tyre_load_table *t = &b->tyre_table[k];
        if (!b->has_tyre_table[k])
            continue;
        fprintf(f, "tyre_table_%s = ", k ? "rear" : "front");
        for (int i = 0; i < t->npoints; i++) {
            char p[40], l[40];
            dbi_format_exact(t->pressure[i], p, sizeof p);
            dbi_format_exact(t->load[i], l, sizeof l);
            fprintf(f, "%s%s:%sN", i ? ", " : "", p, l);
        }
        fprintf(f, "\n");
    }
}

int drawbar_tractor_file_write(FILE *f, const drawbar_tractor_file *tf,
                               const drawbar_tractor_preset *preset,
                               drawbar_error *err)
{
    if (!f || !tf)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "nothing to write");
    if (write_tractor(f, &tf->tractor, preset, tf) != 0)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "write error");
    if (tf->has_engine)
        write_engine(f, &tf->engine, &tf->gearbox);
    if (tf->has_ballast)
        write_ballast(f, &tf->ballast);
    if (ferror(f))
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "write error");
    return DRAWBAR_OK;
}

int drawbar_soil_write(FILE *f, const drawbar_soil *s,
                       const drawbar_soil_preset *preset, drawbar_error *err)
{
    if (!f || !s || write_soil(f, s, preset) != 0)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "write error");
    return DRAWBAR_OK;
}
