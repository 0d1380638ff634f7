/*
 * calib_setup.c -- the defaults of a calibration that depend on the kind
 * of test data (the starting soil, the parameters fitted) and the tractive
 * efficiency of a drawbar test from its measured powers.  Nothing here
 * prints.
 */
#include "internal.h"

const char *drawbar_calib_default_soil(int kind, const char *preset_soil)
{
    if (kind == DRAWBAR_CALIB_WHEEL)
        return "lete-sand";
    if (preset_soil && preset_soil[0])
        return preset_soil;
    return "tilled-loam";
}

unsigned drawbar_calib_default_fit(int kind)
{
    if (kind == DRAWBAR_CALIB_WHEEL)
        return 1u << DRAWBAR_CALIB_N | 1u << DRAWBAR_CALIB_K_PHI
               | 1u << DRAWBAR_CALIB_C | 1u << DRAWBAR_CALIB_PHI
               | 1u << DRAWBAR_CALIB_J_0;
    drawbar_calib_spec spec;
    drawbar_calib_default(&spec);
    return spec.fit;
}

double drawbar_calib_eta_measured(double F_DP, double v, double M_e,
                                  double omega_e)
{
    return F_DP * v / (M_e * omega_e);
}
