/*
 * io_soil.c -- reading soil files (see drawbar_io.h): one [soil] section
 * with every primary key of drawbar_soil_params() except the optional c_3
 * (default -0.125, thesis section 2.1.2), CI and schreiber_* (0: not
 * given).
 */
#include <stdlib.h>
#include <string.h>

#include "io_keys.h"

static int optional_key(const char *k)
{
    return !strcmp(k, "c_3") || !strcmp(k, "CI") || !strncmp(k, "schreiber_", 10);
}

static int finish_soil(const dbi_keys *c, drawbar_soil *out, drawbar_error *err)
{
    if (!c->section_line[DBI_SEC_SOIL])
        return dbi_error_set(err, DRAWBAR_EINVAL, c->file, c->nlines, NULL,
                             NULL, "[soil]: missing section: a soil file has "
                             "one [soil] section");
    drawbar_soil s;
    memset(&s, 0, sizeof s);
    s.c_3 = -0.125; /* the thesis's value when not given (section 2.1.2) */
    for (size_t i = 0; i < c->ntable; i++) {
        const char *k = c->table[i].name;
        if (!c->line[i]) {
            if (optional_key(k))
                continue;
            char range[96];
            dbi_format_range(&c->table[i], range, sizeof range);
            return dbi_error_set(err, DRAWBAR_EINVAL, c->file,
                                 c->section_line[DBI_SEC_SOIL], k, NULL,
                                 "missing in [soil]: give %s (%s), allowed %s",
                                 k, c->table[i].description, range);
        }
        if (drawbar_soil_set(&s, k, c->value[i]) != DRAWBAR_OK)
            return dbi_error_set(err, DRAWBAR_EINVAL, c->file, c->line[i], k,
                                 NULL, "rejected by the library");
    }
    char msg[512];
    if (dbi_io_soil_check(&s, msg, sizeof msg) != DRAWBAR_OK) {
        char field[32] = "";
        size_t k = strcspn(msg, ":");
        if (k < sizeof field) {
            memcpy(field, msg, k);
            field[k] = '\0';
        }
        int i = dbi_keys_index(c, field);
        return dbi_error_set(err, DRAWBAR_EINVAL, c->file,
                             i >= 0 ? c->line[i] : 0, NULL, NULL, "%s", msg);
    }
    *out = s;
    return DRAWBAR_OK;
}

static int read_soil(FILE *f, const char *buf, size_t len, const char *name,
                     drawbar_soil *s, drawbar_error *err)
{
    if (!s)
        return dbi_error_set(err, DRAWBAR_EINVAL, name, 0, NULL, NULL,
                             "no soil to fill");
    dbi_keys *c = malloc(sizeof *c);
    if (!c)
        return dbi_error_set(err, DRAWBAR_ENOMEM, name, 0, NULL, NULL,
                             "out of memory");
    int st = dbi_keys_init(c, name ? name : "(memory)", DBI_KIND_SOIL, err);
    if (st == DRAWBAR_OK)
        st = f ? dbi_keys_read_file(c, f, err)
               : dbi_keys_scan(c, buf ? buf : "", buf ? len : 0, err);
    if (st == DRAWBAR_OK)
        st = finish_soil(c, s, err);
    dbi_keys_done(c);
    free(c);
    return st;
}

int drawbar_soil_read_file(FILE *f, const char *name, drawbar_soil *s,
                           drawbar_error *err)
{
    if (!f)
        return dbi_error_set(err, DRAWBAR_EINVAL, name, 0, NULL, NULL,
                             "no file to read");
    return read_soil(f, NULL, 0, name, s, err);
}

int drawbar_soil_read_buffer(const char *buf, size_t len, const char *name,
                             drawbar_soil *s, drawbar_error *err)
{
    if (len > DRAWBAR_IO_FILE_MAX)
        return dbi_error_set(err, DRAWBAR_EINVAL, name ? name : "(memory)", 0,
                             NULL, NULL, "file too large (more than %ld "
                             "bytes): a soil file is a few hundred bytes of "
                             "text", (long)DRAWBAR_IO_FILE_MAX);
    return read_soil(NULL, buf, len, name, s, err);
}

static int read_path(const char *path, const char *presets, const char *near,
                     drawbar_soil *s, drawbar_error *err)
{
    FILE *f = dbi_io_open(path, "soil", presets, near, err);
    if (!f)
        return err ? err->status : DRAWBAR_EINVAL;
    int st = read_soil(f, NULL, 0, path, s, err);
    fclose(f);
    return st;
}

int drawbar_soil_read_path(const char *path, drawbar_soil *s, drawbar_error *err)
{
    if (!path || !*path)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "soil: empty file name");
    return read_path(path, NULL, NULL, s, err);
}

int drawbar_soil_load(const char *name_or_path, drawbar_soil *s,
                      drawbar_error *err)
{
    if (!name_or_path || !*name_or_path)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "soil: empty name: give a preset name or a file");
    if (!s)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "no soil to fill");
    if (drawbar_soil_preset_get(name_or_path, s) == DRAWBAR_OK)
        return DRAWBAR_OK;
    size_t count;
    const drawbar_soil_preset *p = drawbar_soil_presets(&count);
    const char *names[16];
    size_t n = 0;
    for (size_t i = 0; i < count && i < 16; i++)
        names[n++] = p[i].name;
    char list[512];
    dbi_join(names, n, list, sizeof list);
    return read_path(name_or_path, list, dbi_nearest(name_or_path, names, n),
                     s, err);
}
