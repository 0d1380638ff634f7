/*
 * axle_load.c -- the static load of one wheel of an axle, from the weight
 * and the static mass distribution K_M (share of the weight on the rear
 * axle, MODEL.md section 2).
 */
#include "internal.h"

double drawbar_static_wheel_load(const drawbar_tractor *t, int axle)
{
    return 0.5 * t->W * (axle ? t->K_M : 1.0 - t->K_M);
}
