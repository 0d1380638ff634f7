/*
 * soil_strength.c -- the soil's strength, its precompression stress, from
 * texture, dry bulk density and water content (doc/model.md section 16,
 * (S.10)-(S.15)): the strength the compaction risk (S.9) compares the
 * subsoil stress with.
 *
 * Relation: Saffih-Hdadi, K., Defossez, P., Richard, G., Cui, Y.-J.,
 * Tang, A.-M. & Chaplain, V. (2009), "A method for predicting soil
 * susceptibility to the compaction of surface layers as a function of
 * water content and bulk density", Soil & Tillage Research 105, 96-103:
 * one linear pedotransfer function per texture class of the European /
 * FAO classification, in kPa with the bulk density in Mg/m^3 and the
 * gravimetric water content in %.  The paper's tables were not available
 * to this project; the coefficients are those the R package soilphysics
 * (function soilStrength3) documents for the paper.  Classes: the surface
 * texture classes of the European Soil Database (JRC, attribute
 * TEXT-SRF-DOM).  The bulk density and water content domain is assumed
 * (see doc/model.md): the paper's ranges were not reachable.
 */
#include <ctype.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "internal.h"

static const char *const eu_names[DRAWBAR_TEXTURES_EU + 1] = {
    NULL, "coarse", "medium", "medium fine", "fine", "very fine"};

const char *drawbar_texture_eu_name(int cls)
{
    return cls >= DRAWBAR_TEXTURE_EU_COARSE && cls <= DRAWBAR_TEXTURE_EU_VERY_FINE
               ? eu_names[cls]
               : NULL;
}

/* s lower-cased without '-', '_' and ' ' into buf (size n); 0 when it
 * does not fit. */
static int squeeze(const char *s, char *buf, size_t n)
{
    size_t k = 0;
    for (; *s; s++) {
        if (*s == '-' || *s == '_' || *s == ' ')
            continue;
        if (k + 1 >= n)
            return 0;
        buf[k++] = (char)tolower((unsigned char)*s);
    }
    buf[k] = '\0';
    return 1;
}

int drawbar_texture_eu_index(const char *name)
{
    char want[32], have[32];
    if (!name || !squeeze(name, want, sizeof want) || !want[0])
        return -1;
    for (int k = DRAWBAR_TEXTURE_EU_COARSE; k <= DRAWBAR_TEXTURE_EU_VERY_FINE;
         k++)
        if (squeeze(eu_names[k], have, sizeof have) && !strcmp(want, have))
            return k;
    return -1;
}

/* A mass fraction in [0, 1], else DRAWBAR_EINVAL naming key. */
static int fraction(drawbar_error *err, const char *key, double v)
{
    if (isfinite(v) && v >= 0.0 && v <= 1.0)
        return DRAWBAR_OK;
    return dbi_error_num(err, DRAWBAR_EINVAL, key, v,
                         "'%g' is out of range: allowed [0, 1] (the %s mass "
                         "fraction of the fine earth)", v, key);
}

/* (S.10): the European Soil Database's surface texture classes by the
 * clay and sand fractions of the fine earth. */
int drawbar_texture_eu_class(double clay, double sand, int *cls,
                             drawbar_error *err)
{
    if (cls == NULL)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_texture_eu_class: NULL argument");
    int rc = fraction(err, "clay", clay);
    if (!rc)
        rc = fraction(err, "sand", sand);
    if (!rc && clay + sand > 1.0 + 1e-12)
        rc = dbi_error_num(err, DRAWBAR_EINVAL, "sand", sand,
                           "clay %g and sand %g add up to more than the whole "
                           "(clay + sand <= 1)", clay, sand);
    if (rc)
        return rc;
    /* compared as fractions: "35%" parses to 35 / 100, the literal 0.35 */
    if (clay >= 0.60)
        *cls = DRAWBAR_TEXTURE_EU_VERY_FINE;
    else if (clay >= 0.35)
        *cls = DRAWBAR_TEXTURE_EU_FINE;
    else if (sand < 0.15)
        *cls = DRAWBAR_TEXTURE_EU_MEDIUM_FINE;
    else if (clay < 0.18 && sand > 0.65)
        *cls = DRAWBAR_TEXTURE_EU_COARSE;
    else
        *cls = DRAWBAR_TEXTURE_EU_MEDIUM;
    return DRAWBAR_OK;
}

/* The five pedotransfer functions, kPa; bd Mg/m^3, w %. */
static double pc_coarse(double bd, double w)
{
    return -220.0 + 191.0 * bd + 2.77 * w; /* (S.11) */
}

static double pc_medium(double bd, double w)
{
    (void)w; /* the paper's medium class: no water content term */
    return -136.0 + 155.0 * bd; /* (S.12) */
}

static double pc_medium_fine(double bd, double w)
{
    return -223.0 + 347.0 * bd - 7.93 * w; /* (S.13) */
}

static double pc_fine(double bd, double w)
{
    return 4.19 + 202.54 * bd - 10.92 * w; /* (S.14) */
}

static double pc_very_fine(double bd, double w)
{
    return 7.71 + 112.21 * bd - 2.81 * w; /* (S.15) */
}

int drawbar_precompression_stress(int cls, double rho_d, double w,
                                  double *sigma_pc, drawbar_error *err)
{
    static double (*const pc[DRAWBAR_TEXTURES_EU + 1])(double, double) = {
        NULL, pc_coarse, pc_medium, pc_medium_fine, pc_fine, pc_very_fine};
    if (sigma_pc == NULL)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_precompression_stress: NULL argument");
    if (!drawbar_texture_eu_name(cls))
        return dbi_error_num(err, DRAWBAR_EINVAL, "texture", cls,
                             "%d is not a texture class of the European "
                             "classification (enum drawbar_texture_eu 1 .. %d: "
                             "coarse, medium, medium fine, fine, very fine)",
                             cls, DRAWBAR_TEXTURES_EU);
    if (!(isfinite(rho_d) && rho_d >= DRAWBAR_PC_RHO_MIN
          && rho_d <= DRAWBAR_PC_RHO_MAX))
        return dbi_error_num(err, DRAWBAR_EINVAL, "bulk_density", rho_d,
                             "'%g' kg/m^3 is out of range: allowed [%g, %g] "
                             "kg/m^3 (the dry bulk density domain assumed for "
                             "Saffih-Hdadi et al. 2009)", rho_d,
                             DRAWBAR_PC_RHO_MIN, DRAWBAR_PC_RHO_MAX);
    if (!(isfinite(w) && w >= DRAWBAR_PC_W_MIN && w <= DRAWBAR_PC_W_MAX))
        return dbi_error_num(err, DRAWBAR_EINVAL, "water_content", w,
                             "'%g' is out of range: allowed [%g, %g] (the "
                             "gravimetric water content, kg/kg, domain "
                             "assumed for Saffih-Hdadi et al. 2009)", w,
                             DRAWBAR_PC_W_MIN, DRAWBAR_PC_W_MAX);
    double kpa = pc[cls](rho_d * 1e-3, 100.0 * w);
    if (!(kpa > 0.0))
        return dbi_error_num(err, DRAWBAR_EINVAL, "bulk_density", rho_d,
                             "Saffih-Hdadi et al. (2009) give no positive "
                             "precompression stress for a %s soil at %g "
                             "kg/m^3 and %g %% water (%.3g kPa): the soil is "
                             "too loose or too wet for the relation",
                             eu_names[cls], rho_d, 100.0 * w, kpa);
    *sigma_pc = 1e3 * kpa;
    return DRAWBAR_OK;
}
