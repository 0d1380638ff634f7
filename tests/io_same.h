/*
 * io_same.h -- exact (bit for bit) comparison of what the file readers fill,
 * for the round-trip tests and fuzzers: every double compared by its bytes
 * (so -0.0 != 0.0 and NaN == the same NaN), every int and string as is.
 */
#ifndef DRAWBAR_TEST_IO_SAME_H
#define DRAWBAR_TEST_IO_SAME_H

#include <string.h>

#include "drawbar_io.h"

static inline int io_same_doubles(const double *a, const double *b, size_t n)
{
    return n == 0 || memcmp(a, b, n * sizeof *a) == 0;
}

#define IO_SAME_D(x, y) io_same_doubles(&(x), &(y), 1)

static inline int io_same_tractor(const drawbar_tractor *a, const drawbar_tractor *b)
{
    size_t n;
    const drawbar_param *p = drawbar_tractor_params(&n);
    if (a->drive != b->drive || a->wheel_model != b->wheel_model)
        return 0;
    for (size_t i = 0; i < n; i++) {
        double x = 0, y = 0;
        if (p[i].kind != DRAWBAR_PARAM_PRIMARY)
            continue;
        if (drawbar_tractor_get(a, p[i].name, &x) != drawbar_tractor_get(b, p[i].name, &y)
            || !IO_SAME_D(x, y))
            return 0;
    }
    return 1;
}

static inline int io_same_soil(const drawbar_soil *a, const drawbar_soil *b)
{
    size_t n;
    const drawbar_param *p = drawbar_soil_params(&n);
    for (size_t i = 0; i < n; i++) {
        double x = 0, y = 0;
        if (p[i].kind != DRAWBAR_PARAM_PRIMARY)
            continue;
        if (drawbar_soil_get(a, p[i].name, &x) != drawbar_soil_get(b, p[i].name, &y)
            || !IO_SAME_D(x, y))
            return 0;
    }
    return 1;
}

static inline int io_same_engine(const drawbar_engine *a, const drawbar_engine *b)
{
    if (a->npoints != b->npoints || a->fuel_model != b->fuel_model
        || a->map_nomega != b->map_nomega || a->map_ntorque != b->map_ntorque)
        return 0;
    size_t np = (size_t)a->npoints, no = (size_t)a->map_nomega,
           nt = (size_t)a->map_ntorque;
    return io_same_doubles(a->omega, b->omega, np)
           && io_same_doubles(a->torque, b->torque, np)
           && IO_SAME_D(a->omega_rated, b->omega_rated)
           && IO_SAME_D(a->omega_high_idle, b->omega_high_idle)
           && IO_SAME_D(a->fuel_density, b->fuel_density)
           && io_same_doubles(a->map_omega, b->map_omega, no)
           && io_same_doubles(a->map_torque, b->map_torque, nt)
           && io_same_doubles(a->map_sfc, b->map_sfc, no * nt);
}

static inline int io_same_gearbox(const drawbar_gearbox *a, const drawbar_gearbox *b)
{
    if (a->ngears != b->ngears || !IO_SAME_D(a->tau_d, b->tau_d))
        return 0;
    for (int i = 0; i < a->ngears; i++)
        if (!IO_SAME_D(a->tau[i], b->tau[i]) || strcmp(a->name[i], b->name[i]))
            return 0;
    return 1;
}

static inline int io_same_table(const drawbar_tyre_load_table *a,
                                const drawbar_tyre_load_table *b)
{
    size_t n = (size_t)a->npoints;
    return a->npoints == b->npoints && io_same_doubles(a->pressure, b->pressure, n)
           && io_same_doubles(a->load, b->load, n);
}

static inline int io_same_ballast(const drawbar_ballast_file *a,
                                  const drawbar_ballast_file *b)
{
    if (a->has_front_carrier != b->has_front_carrier
        || a->has_rear_ballast != b->has_rear_ballast
        || a->has_max_mass != b->has_max_mass
        || a->has_min_front_share != b->has_min_front_share
        || a->has_profile != b->has_profile
        || (a->has_profile && a->profile != b->profile)
        || a->has_max_subsoil_stress != b->has_max_subsoil_stress
        || (a->has_max_subsoil_stress
            && !IO_SAME_D(a->max_subsoil_stress, b->max_subsoil_stress))
        || a->has_soil_strength != b->has_soil_strength)
        return 0;
    if (a->has_soil_strength) {
        const drawbar_soil_strength *x = &a->soil_strength, *y = &b->soil_strength;
        if (x->n != y->n)
            return 0;
        for (int i = 0; i < x->n; i++)
            if (!IO_SAME_D(x->h[i].bottom, y->h[i].bottom)
                || !IO_SAME_D(x->h[i].sigma_pc, y->h[i].sigma_pc)
                || x->h[i].texture != y->h[i].texture
                || (x->h[i].texture && (!IO_SAME_D(x->h[i].rho_d, y->h[i].rho_d)
                                        || !IO_SAME_D(x->h[i].w, y->h[i].w))))
                return 0;
    }
    if ((a->has_front_carrier && !IO_SAME_D(a->front_carrier, b->front_carrier))
        || (a->has_rear_ballast && !IO_SAME_D(a->rear_ballast, b->rear_ballast))
        || (a->has_max_mass && !IO_SAME_D(a->max_mass, b->max_mass))
        || (a->has_min_front_share
            && !IO_SAME_D(a->min_front_share, b->min_front_share)))
        return 0;
    for (int k = 0; k < 2; k++)
        if (a->has_tyre_table[k] != b->has_tyre_table[k]
            || (a->has_tyre_table[k] && !io_same_table(&a->tyre_table[k], &b->tyre_table[k])))
            return 0;
    return 1;
}

static inline int io_same_tractor_file(const drawbar_tractor_file *a,
                                       const drawbar_tractor_file *b)
{
    return io_same_tractor(&a->tractor, &b->tractor)
           && a->has_engine == b->has_engine
           && (!a->has_engine || (io_same_engine(&a->engine, &b->engine)
                                  && io_same_gearbox(&a->gearbox, &b->gearbox)))
           && a->has_ballast == b->has_ballast
           && (!a->has_ballast || io_same_ballast(&a->ballast, &b->ballast));
}

#endif
