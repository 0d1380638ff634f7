/*
 * plot_study.h -- the figures of the design study (drawbar study), drawn
 * with PLplot's cairo drivers and written atomically (drawbar_output.h):
 *
 *  - the direction-cosine bar chart (thesis Fig. 3.8): one bar per
 *    parameter spanning min..max of its direction cosine, the median
 *    marked, one panel per efficiency;
 *  - heat maps of a regression surface (3.1) over (B, A) = (L, K_M), one
 *    panel per level of C = K_W, with the optimum line A_opt(B) of (3.2);
 *  - the scatter of regression against model values with the 45-degree
 *    line, one panel per efficiency.
 *
 * Each function returns 0, or -1 with a message in err (no partial file is
 * left; exit status 5).  Not thread-safe: PLplot has global state.
 */
#ifndef DRAWBAR_CLI_PLOT_STUDY_H
#define DRAWBAR_CLI_PLOT_STUDY_H

#include <stddef.h>
#include "drawbar.h"

/* cs[e*np + k] for efficiency e (eta_T, eta_S, eta_M) and parameter k. */
int cli_plot_cosines(const char *path, const char *const *names, int np,
                     const drawbar_cosine_summary *cs, const char *title,
                     char *err, size_t errlen);

/* One regression surface: eta(A, B, C) with coefficients a[9] (eff_label
 * names it, e.g. "#gy#dT#u"), A on the y axis over [a_lo, a_hi], B on the
 * x axis over [b_lo, b_hi], one panel per value c[0..nc-1]; the line of
 * A_opt(B) from the eta_T coefficients a_T (3.2) is drawn where it lies in
 * the panel.  names[0..2] are the names of A, B, C. */
int cli_plot_surface(const char *path, const char *eff_label, const double *a,
                     const double *a_T, const char *const *names,
                     double a_lo, double a_hi, double b_lo, double b_hi,
                     const double *c, int nc, const char *title, char *err,
                     size_t errlen);

/* model[e][i] against fit[e][i] for i < n where use[e][i] != 0, one panel
 * per efficiency with R2[e] in the panel title. */
int cli_plot_scatter(const char *path, const double *const *model,
                     const double *const *fit, const int *const *use, size_t n,
                     const double *R2, const char *title, char *err,
                     size_t errlen);

#endif
