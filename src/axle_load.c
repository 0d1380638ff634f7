/*
 * axle_load.c -- the static load of one wheel of an axle, from the weight
 * and the static mass distribution K_M (share of the weight on the rear
 * axle, MODEL.md section 2), which wheel models the soils allow, and
 * one tractor's efficiency curve with each of several wheel models.
 */
#include "internal.h"

double drawbar_static_wheel_load(const drawbar_tractor *t, int axle)
{
    return 0.5 * t->W * (axle ? t->K_M : 1.0 - t->K_M);
}

int drawbar_wheel_model_usable(int model, const drawbar_soil *soil_front,
                               const drawbar_soil *soil_rear)
{
    return model == DRAWBAR_WHEEL_WONG_REECE
           || (soil_front->CI > 0.0 && soil_rear->CI > 0.0);
}

int drawbar_curves_by_model(drawbar_solver *solver, const drawbar_tractor *t,
                            const drawbar_soil *soil_front,
                            const drawbar_soil *soil_rear, const int *models,
                            int nmodels, int npoints, double F_max,
                            drawbar_point *const *pts, drawbar_curve_info *info,
                            int *failed)
{
    if (!failed)
        return DRAWBAR_EINVAL;
    *failed = -1;
    if (!solver || !t || !models || !pts || !info || nmodels < 0)
        return DRAWBAR_EINVAL;
    for (int i = 0; i < nmodels; i++) {
        drawbar_tractor tm = *t;
        tm.wheel_model = models[i];
        int rc = drawbar_curve(solver, &tm, soil_front, soil_rear, npoints,
                               F_max, pts[i], &info[i]);
        if (rc != DRAWBAR_OK) {
            *failed = i;
            return rc;
        }
    }
    return DRAWBAR_OK;
}
