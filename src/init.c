/*
 * init.c -- the initialisers of the public structs that have no default
 * values of their own (drawbar.h, "Initialisers"): each zeroes its struct.
 * Zero is every enum's first value and DRAWBAR_OK, so a zeroed struct is a
 * valid empty one.
 */
#include <string.h>

#include "internal.h"

#define DBI_ZERO_INIT(fn, type)                                            \
    void fn(type *x) /* NOLINT(bugprone-macro-parentheses): a type */     \
    {                                                                      \
        if (x)                                                             \
            memset(x, 0, sizeof *x);                                       \
    }

DBI_ZERO_INIT(drawbar_soil_init, drawbar_soil)
DBI_ZERO_INIT(drawbar_tractor_init, drawbar_tractor)
DBI_ZERO_INIT(drawbar_gearbox_init, drawbar_gearbox)
DBI_ZERO_INIT(drawbar_implement_init, drawbar_implement)
DBI_ZERO_INIT(drawbar_field_spec_init, drawbar_field_spec)
DBI_ZERO_INIT(drawbar_point_init, drawbar_point)
DBI_ZERO_INIT(drawbar_wheel_init, drawbar_wheel)
DBI_ZERO_INIT(drawbar_engine_point_init, drawbar_engine_point)
DBI_ZERO_INIT(drawbar_curve_info_init, drawbar_curve_info)
DBI_ZERO_INIT(drawbar_flexible_tyre_init, drawbar_flexible_tyre)
DBI_ZERO_INIT(drawbar_field_point_init, drawbar_field_point)
DBI_ZERO_INIT(drawbar_circulation_init, drawbar_circulation)
DBI_ZERO_INIT(drawbar_cosine_summary_init, drawbar_cosine_summary)
DBI_ZERO_INIT(drawbar_ballast_result_init, drawbar_ballast_result)
DBI_ZERO_INIT(drawbar_tyre_pressure_result_init, drawbar_tyre_pressure_result)
DBI_ZERO_INIT(drawbar_study_result_init, drawbar_study_result)
DBI_ZERO_INIT(drawbar_calib_result_init, drawbar_calib_result)
