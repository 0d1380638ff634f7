/*
 * plot_field.h -- the figures of the tractor at work, with PLplot's cairo
 * drivers, written atomically (drawbar_output.h):
 *
 *  - the pull-speed chart of a tractor test: drawbar pull against travel
 *    speed at full throttle, one curve per gear, the traction limit drawn
 *    in, an implement's draft curve and the operating points;
 *  - eta_T against F_DP/W for MFWD and 2WD on one plot.
 *
 * Each returns 0, or -1 with a message in err (no partial file; exit
 * status 5).  Not thread-safe: PLplot has global state.
 */
#ifndef DRAWBAR_CLI_PLOT_FIELD_H
#define DRAWBAR_CLI_PLOT_FIELD_H

#include <stddef.h>
#include "drawbar.h"

/* One gear's full-throttle curve: n points (v[i] m/s, F[i] N). */
typedef struct {
    const char *name;
    const double *v, *F;
    size_t n;
} cli_gear_curve;

/* The chart.  limit_F: traction limit, N; draft (may be NULL): the
 * implement; ops[nops] (may be NULL): operating points to mark (v, F);
 * best: index into ops of the best gear, or -1. */
int cli_plot_pull_speed(const char *path, const cli_gear_curve *gears,
                        int ngears, double limit_F,
                        const drawbar_implement *draft, const double *op_v,
                        const double *op_F, int nops, int best,
                        const char *title, char *err, size_t errlen);

/* eta_T (%) against F_DP/W of the two curves a (MFWD) and b (2WD); the
 * wind-up band of a (F_DP/W from w0 to w1, skipped when w1 <= w0). */
int cli_plot_drive_compare(const char *path, const drawbar_point *a,
                           size_t na, const drawbar_point *b, size_t nb,
                           double w0, double w1, const char *title, char *err,
                           size_t errlen);

#endif
