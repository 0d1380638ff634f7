/*
 * wheel_sweep.c -- the single-wheel test rig over a list of slips: one
 * wheel at one load, drawbar_wheel_solve_load at each slip in order,
 * stopping at the first slip without a solution.
 */
#include "internal.h"

int drawbar_wheel_sweep(drawbar_solver *solver, double r, double b,
                        const drawbar_soil *soil, const double *slips,
                        size_t n, double V, drawbar_wheel *out, size_t *failed)
{
    if (!solver || !soil || (n && (!slips || !out)) || !failed)
        return DRAWBAR_EINVAL;
    for (size_t i = 0; i < n; i++) {
        int rc = drawbar_wheel_solve_load(solver, r, b, soil, slips[i], V,
                                          &out[i]);
        if (rc != DRAWBAR_OK) {
            *failed = i;
            return rc;
        }
    }
    return DRAWBAR_OK;
}
