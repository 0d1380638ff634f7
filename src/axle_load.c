/*
 * axle_load.c -- the static load of one wheel of an axle, from the weight
 * and the static mass distribution K_M (share of the weight on the rear
 * axle, MODEL.md section 2), and which wheel models the soils allow.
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
