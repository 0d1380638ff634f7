/*
 * soil_stress.c -- the vertical stress in the soil under a tyre and the
 * compaction risk it carries (doc/model.md, "Soil stress and compaction
 * risk", (S.1)-(S.9)).
 *
 * Contact area and contact stress: Keller, T. (2005), "A model for the
 * prediction of the contact area and the distribution of vertical stress
 * below agricultural tyres from readily available tyre parameters",
 * Biosystems Engineering 92(1), 85-96.  The paper's text was not
 * available to this project; the equations (S.2)-(S.6) are taken as the R
 * package soilphysics (de Lima, da Silva & da Silva; function
 * stressTraffic, which cites Keller 2005
 * and SoilFlex, Keller et al. 2007, Soil Till. Res. 93, 391-411) states
 * them; doc/model.md lists where this reading is unchecked.
 *
 * Propagation: Soehne (1953), Froehlich's (1934) point-load solution with
 * a concentration factor v, integrated over the contact area (S.7).
 */
#include <math.h>
#include <string.h>

#include "internal.h"

#define DBI_PI 3.14159265358979323846
#define DBI_ALPHA_MAX 16.0 /* largest alpha soilphysics searches (1..16) */

/* Half length X(y) of the super-ellipse |2x/L|^n + |2y/w|^n = 1 (S.1). */
static double half_length(const drawbar_contact *c, double y)
{
    double u = fabs(2.0 * y / c->w);
    if (u >= 1.0)
        return 0.0;
    return 0.5 * c->L * pow(1.0 - pow(u, c->n), 1.0 / c->n);
}

/* The lateral profile C u e^(-delta u), u = w/2 - |y|, maximum 1 (S.5). */
static double lateral(const drawbar_contact *c, double y)
{
    double u = 0.5 * c->w - fabs(y);
    return u > 0.0 ? c->C * u * exp(-c->delta * u) : 0.0;
}

/* C: 1 / max of u e^(-delta u) on 0 <= u <= w/2 (the maximum at
 * u = 1/delta when that is inside, else at the centre u = w/2). */
static double lateral_norm(double delta, double w)
{
    double u = delta > 2.0 / w ? 1.0 / delta : 0.5 * w;
    return 1.0 / (u * exp(-delta * u));
}

double drawbar_contact_stress(const drawbar_contact *c, double x, double y)
{
    if (c == NULL)
        return NAN;
    double X = half_length(c, y);
    if (!(fabs(x) < X))
        return 0.0;
    return c->scale * c->sigma_max * (1.0 - pow(fabs(x) / X, c->alpha)) *
           lateral(c, y);
}

static double contact_q(double x, double y, const void *ctx)
{
    return drawbar_contact_stress(ctx, x, y);
}

static double contact_x(double y, const void *ctx)
{
    return half_length(ctx, y);
}

/* The Gauss-Legendre quadrature over one quadrant, times 4 by symmetry:
 * y = h (1 - (1 - t)^2), x = X(y) s (S.8). */
double dbi_stress_z_integrate(const dbi_surface_load *s, double v, double z,
                              int nodes, int want_force)
{
    double t[DRAWBAR_QUAD_MAX], w[DRAWBAR_QUAD_MAX], sum = 0.0;
    dbi_quad_gauss_legendre01(nodes, t, w);
    for (int i = 0; i < nodes; i++) {
        double om = 1.0 - t[i];
        double y = s->h * (1.0 - om * om), dy = 2.0 * s->h * om * w[i];
        double X = s->x_fn(y, s->ctx);
        for (int j = 0; j < nodes; j++) {
            double x = X * t[j];
            double q = s->q_fn(x, y, s->ctx) * X * w[j] * dy;
            if (want_force) {
                sum += q;
                continue;
            }
            double R2 = x * x + y * y + z * z;
            /* (S.7): v q dA / (2 pi R^2) cos^v(theta), cos = z / R */
            sum += q * v / (2.0 * DBI_PI * R2) * pow(z * z / R2, 0.5 * v);
        }
    }
    return 4.0 * sum;
}

static int positive(drawbar_error *err, const char *key, double v,
                    const char *unit)
{
    if (isfinite(v) && v > 0.0)
        return DRAWBAR_OK;
    return dbi_error_num(err, DRAWBAR_EINVAL, key, v,
                         "'%g' is not a valid %s: give a positive finite "
                         "value in %s", v, key, unit);
}

static int check_input(const drawbar_contact_input *in, drawbar_error *err)
{
    int rc = positive(err, "F", in->F, "N");
    if (!rc)
        rc = positive(err, "p_i", in->p_i, "Pa");
    if (!rc)
        rc = positive(err, "p_r", in->p_r, "Pa");
    if (!rc)
        rc = positive(err, "b", in->b, "m");
    if (!rc)
        rc = positive(err, "d", in->d, "m");
    return rc;
}

int dbi_contact_keller_shape(const drawbar_contact_input *in,
                             drawbar_contact *c, drawbar_error *err)
{
    int rc = check_input(in, err);
    if (rc)
        return rc;
    double lr = log(in->p_i / in->p_r);
    memset(c, 0, sizeof *c);
    c->w = in->b;
    c->L = 0.47 + 0.11 * in->d * in->d - 0.16 * lr;                 /* (S.2) */
    c->n = 2.1 * pow(in->b * in->d, 2.0) + 2.0;                     /* (S.3) */
    if (!(c->L > 0.0))
        return dbi_error_num(err, DRAWBAR_EINVAL, "p_i", in->p_i,
                             "inflation pressure %g Pa is so far above the "
                             "recommended %g Pa that Keller's contact length "
                             "(S.2) is not positive", in->p_i, in->p_r);
    c->area = c->L * c->w * pow(tgamma(1.0 + 1.0 / c->n), 2.0) /
              tgamma(1.0 + 2.0 / c->n);                             /* (S.1) */
    return DRAWBAR_OK;
}

int drawbar_contact_keller(const drawbar_contact_input *in,
                           drawbar_contact *out, drawbar_error *err)
{
    if (in == NULL || out == NULL)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_contact_keller: NULL argument");
    drawbar_contact c;
    int rc = dbi_contact_keller_shape(in, &c, err);
    if (rc)
        return rc;
    /* Keller's regressions are in kPa, kN and m */
    double pk = in->p_i / 1000.0, Fk = in->F / 1000.0;
    double lr = log(in->p_i / in->p_r);
    c.sigma_max =
        1000.0 * (34.4 + 1.13 * pk + 0.72 * Fk - 33.4 * lr);        /* (S.4) */
    if (!(c.sigma_max > 0.0))
        return dbi_error_num(err, DRAWBAR_EINVAL, "p_i", in->p_i,
                             "Keller's stress scale (S.4) is not positive at "
                             "p_i = %g Pa, p_r = %g Pa", in->p_i, in->p_r);
    c.delta = 9.3 - 7.3 * in->b;                                    /* (S.5) */
    if (!(c.delta > 0.0)) /* beyond the regression: no lateral peak */
        return dbi_error_num(err, DRAWBAR_EINVAL, "b", in->b,
                             "section width %g m is beyond Keller's lateral "
                             "distribution (S.5): 9.3 - 7.3 b must be "
                             "positive, b below 1.27 m", in->b);
    c.C = lateral_norm(c.delta, c.w);
    c.F = in->F;
    /* (S.6): the x-integral of 1 - (x/X)^alpha is X alpha / (alpha + 1), so
     * the load carried is alpha / (alpha + 1) times that of alpha = inf */
    c.alpha = 1.0;
    c.scale = 1.0;
    dbi_surface_load s = {contact_q, contact_x, &c, 0.5 * c.w};
    double F1 = dbi_stress_z_integrate(&s, 0.0, 0.0, 64, 1);
    double r = in->F / (2.0 * F1); /* F(alpha = 1) = F_inf / 2 */
    if (r < DBI_ALPHA_MAX / (DBI_ALPHA_MAX + 1.0)) {
        c.alpha = r / (1.0 - r);
    } else {
        c.alpha = DBI_ALPHA_MAX;
        c.scale = r * (DBI_ALPHA_MAX + 1.0) / DBI_ALPHA_MAX;
    }
    *out = c;
    return DRAWBAR_OK;
}

int drawbar_subsoil_stress(const drawbar_contact *c, double v, double z,
                           int nodes, double *sigma_z, drawbar_error *err)
{
    if (c == NULL || sigma_z == NULL)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_subsoil_stress: NULL argument");
    if (!(v > 1.0 && v <= 20.0))
        return dbi_error_num(err, DRAWBAR_EINVAL, "v", v,
                             "concentration factor '%g' is outside (1, 20] "
                             "(3: Boussinesq; 3-6 for agricultural soils, "
                             "wet to dry)", v);
    if (!(isfinite(z) && z > 0.0))
        return dbi_error_num(err, DRAWBAR_EINVAL, "z", z,
                             "depth '%g' is not a positive finite value in m",
                             z);
    if (nodes < 2 || nodes > DRAWBAR_QUAD_MAX)
        return dbi_error_num(err, DRAWBAR_EINVAL, "nodes", nodes,
                             "'%d' quadrature nodes: give 2..%d", nodes,
                             DRAWBAR_QUAD_MAX);
    dbi_surface_load s = {contact_q, contact_x, c, 0.5 * c->w};
    *sigma_z = dbi_stress_z_integrate(&s, v, z, nodes, 0);
    return DRAWBAR_OK;
}

int drawbar_compaction_profile(const drawbar_contact *c, double v,
                               double sigma_pc, const double *z, int nz,
                               int nodes, double *sigma_z, double *ratio,
                               drawbar_error *err)
{
    if (z == NULL || sigma_z == NULL || ratio == NULL || nz < 0)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_compaction_profile: NULL argument");
    /* sigma_pc 0: no strength given, the stresses alone (ratio NAN); else
     * one horizon without end, the same strength at every depth */
    drawbar_soil_strength S;
    drawbar_soil_strength_init(&S);
    int rc = sigma_pc == 0.0 ? DRAWBAR_OK
                             : positive(err, "sigma_pc", sigma_pc, "Pa");
    if (!rc && sigma_pc > 0.0)
        rc = drawbar_soil_strength_add(&S, 0.0, sigma_pc, err);
    for (int i = 0; !rc && i < nz; i++)
        rc = drawbar_subsoil_stress(c, v, z[i], nodes, &sigma_z[i], err);
    if (!rc)
        rc = drawbar_compaction_risk(&S, z, sigma_z, nz, ratio, err); /* (S.9) */
    return rc;
}

int drawbar_tyre_subsoil_stress(double V, double p_i, double p_r, double b,
                                double d, double v, double z, double *sigma_z,
                                drawbar_error *err)
{
    drawbar_contact_input in = {V, p_i, p_r, b, d};
    drawbar_contact c;
    int rc = drawbar_contact_keller(&in, &c, err);
    if (!rc)
        rc = drawbar_subsoil_stress(&c, v, z, 48, sigma_z, err);
    return rc;
}
