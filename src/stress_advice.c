/*
 * stress_advice.c -- the subsoil stress of the advice: below one wheel of
 * each axle of a tractor at its static load (doc/model.md section 16,
 * (S.1)-(S.9)), and the limit on it that constrains drawbar_ballast_advice
 * and drawbar_tyre_pressure_advice.
 */
#include <math.h>
#include <string.h>

#include "internal.h"

void drawbar_stress_limit_default(drawbar_stress_limit *l)
{
    if (!l)
        return;
    l->sigma_max = 0.0;
    l->z = 0.5;
    l->v = 4.5;
}

/* The pressure given, else the tyre's, else the operating one (the
 * calibrated rigid wheel is the tyre at it, doc/model.md section 11),
 * else the recommended one. */
int drawbar_axle_pressure_source(const drawbar_tractor *t, int axle, double p)
{
    if (!t || (axle != 0 && axle != 1))
        return -1;
    if (p > 0.0)
        return DRAWBAR_PRESSURE_GIVEN;
    if ((axle ? t->tyre_pressure_rear : t->tyre_pressure_front) > 0.0)
        return DRAWBAR_PRESSURE_TYRE;
    if ((axle ? t->operating_pressure_rear : t->operating_pressure_front) > 0.0)
        return DRAWBAR_PRESSURE_OPERATING;
    return DRAWBAR_PRESSURE_RECOMMENDED;
}

const char *drawbar_pressure_source_name(int source)
{
    static const char *const name[] = {"given", "tyre pressure",
                                       "operating pressure", "recommended"};
    return source >= 0 && source <= DRAWBAR_PRESSURE_RECOMMENDED ? name[source]
                                                                 : NULL;
}

int drawbar_axle_contact_input(const drawbar_tractor *t,
                               const drawbar_tractor *ref, int axle,
                               const drawbar_tyre_load_table *tb, double p,
                               drawbar_contact_input *in, drawbar_error *err)
{
    if (!t || !in || (axle != 0 && axle != 1))
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_axle_contact_input: NULL argument or "
                             "axle not 0 (front) or 1 (rear)");
    drawbar_tyre_pressure_options po;
    drawbar_tyre_pressure_options_default(&po);
    if (tb)
        po.table[axle] = *tb;
    double p_r, p_hi;
    int rc = drawbar_tyre_pressure_range(t, ref, axle, &po, &p_r, &p_hi, NULL);
    if (rc == DRAWBAR_EINVAL)
        return dbi_error_set(err, rc, NULL, 0, NULL, NULL,
                             "drawbar_axle_contact_input: the tractor or the "
                             "tyre table is not valid");
    double p_i;
    switch (drawbar_axle_pressure_source(t, axle, p)) {
    case DRAWBAR_PRESSURE_GIVEN:
        p_i = p;
        break;
    case DRAWBAR_PRESSURE_TYRE:
        p_i = axle ? t->tyre_pressure_rear : t->tyre_pressure_front;
        break;
    case DRAWBAR_PRESSURE_OPERATING:
        p_i = axle ? t->operating_pressure_rear : t->operating_pressure_front;
        break;
    default:
        p_i = p_r;
    }
    double d = axle ? t->d_r : t->d_f;
    if (!(d > 0.0))
        d = 2.0 * (axle ? t->r_r : t->r_f);
    in->F = drawbar_static_wheel_load(t, axle);
    in->p_i = p_i;
    in->p_r = p_r;
    in->b = axle ? t->b_r : t->b_f;
    in->d = d;
    return rc;
}

int drawbar_axle_subsoil_stress(const drawbar_tractor *t,
                                const drawbar_tractor *ref, int axle,
                                const drawbar_tyre_load_table *tb, double p,
                                const drawbar_stress_limit *lim, double *sigma,
                                drawbar_error *err)
{
    if (!lim || !sigma)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "drawbar_axle_subsoil_stress: NULL argument");
    drawbar_contact_input in = {0.0, 0.0, 0.0, 0.0, 0.0};
    int rc = drawbar_axle_contact_input(t, ref, axle, tb, p, &in, err);
    if (rc == DRAWBAR_EINVAL)
        return rc;
    int rs = drawbar_tyre_subsoil_stress(in.F, in.p_i, in.p_r, in.b, in.d,
                                         lim->v, lim->z, sigma, err);
    return rs ? rs : rc;
}

int drawbar_compaction_depths_default(double *z, int max)
{
    if (!z || max < DRAWBAR_COMPACTION_DEPTHS)
        return -1;
    for (int i = 0; i < DRAWBAR_COMPACTION_DEPTHS; i++)
        z[i] = 0.2 + 0.1 * i; /* 0.2 .. 0.8 m, as Terranimo shows it */
    return DRAWBAR_COMPACTION_DEPTHS;
}

int drawbar_axle_compaction_profile(const drawbar_tractor *t,
                                    const drawbar_tractor *ref, int axle,
                                    const drawbar_tyre_load_table *tb,
                                    double p, double v, double sigma_pc,
                                    const double *z, int nz, double *sigma_z,
                                    double *ratio, drawbar_contact_input *used,
                                    drawbar_error *err)
{
    drawbar_contact_input in = {0.0, 0.0, 0.0, 0.0, 0.0};
    int rc = drawbar_axle_contact_input(t, ref, axle, tb, p, &in, err);
    if (rc == DRAWBAR_EINVAL)
        return rc;
    if (used)
        *used = in;
    drawbar_contact c;
    int rs = drawbar_contact_keller(&in, &c, err);
    if (!rs)
        rs = drawbar_compaction_profile(&c, v, sigma_pc, z, nz, 48, sigma_z,
                                        ratio, err);
    return rs ? rs : rc;
}

void dbi_stress_pair(const drawbar_tractor *t, const drawbar_tractor *ref,
                     const drawbar_tyre_load_table tb[2], const double p[2],
                     const drawbar_stress_limit *lim, double sigma[2])
{
    for (int k = 0; k < 2; k++)
        if (drawbar_axle_subsoil_stress(t, ref, k, tb ? &tb[k] : NULL,
                                        p ? p[k] : 0.0, lim, &sigma[k], NULL)
            == DRAWBAR_EINVAL)
            sigma[k] = NAN;
}

int dbi_stress_over(const drawbar_stress_limit *lim, const double sigma[2])
{
    return lim->sigma_max > 0.0
           && (sigma[0] > lim->sigma_max || sigma[1] > lim->sigma_max);
}

int dbi_stress_limit_ok(const drawbar_stress_limit *l)
{
    return l->sigma_max >= 0.0 && isfinite(l->sigma_max) && l->z > 0.0
           && isfinite(l->z) && l->v > 1.0 && l->v <= 20.0;
}
