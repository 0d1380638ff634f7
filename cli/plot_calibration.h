/*
 * plot_calibration.h -- the three figures of a calibration or validation
 * per test (thesis section 2.4 / Figs. 3.1-3.6), drawn with PLplot's cairo
 * drivers, one panel per channel:
 *   CLI_CALIB_FIG_CURVE      measured points and the model curve over
 *                            F_DP/W (tractor) or s (wheel);
 *   CLI_CALIB_FIG_PARITY     model against measured with the 45-degree line;
 *   CLI_CALIB_FIG_RESIDUALS  residuals (measured - model) over F_DP/W or s,
 *                            with the zero line.
 * The caller reserves the file (drawbar_outfile, DRAWBAR_OUTFILE_NAME) and commits
 * it: these functions only draw into write_path.  Not thread-safe: PLplot
 * has global state.
 */
#ifndef DRAWBAR_CLI_PLOT_CALIBRATION_H
#define DRAWBAR_CLI_PLOT_CALIBRATION_H

#include <stddef.h>

enum {
    CLI_CALIB_FIG_CURVE = 0,
    CLI_CALIB_FIG_PARITY = 1,
    CLI_CALIB_FIG_RESIDUALS = 2
};

/* One panel: one channel of one test. */
typedef struct {
    const char *label;      /* axis label of the channel, PLplot escapes */
    double factor;          /* plotted value = factor * SI value (100: %) */
    const double *x;        /* abscissa of the points (F_DP/W or s) [n] */
    const double *measured; /* [n] */
    const double *model;    /* [n], NaN where not computed */
    size_t n;
    const double *cx, *cy;  /* the model curve [nc]; NaN breaks the line */
    size_t nc;
    double R2;              /* shown in the panel title (NaN: not shown) */
} cli_calib_panel;

/* Draw figure (CLI_CALIB_FIG_*) with npanels (1..6) panels into
 * write_path with PLplot device dev (cli_plot_device).  xlabel names the
 * abscissa, title the test.  Returns 0, or -1 with a message in err. */
int cli_plot_calibration(const char *write_path, const char *dev, int figure,
                         const cli_calib_panel *panels, int npanels,
                         const char *xlabel, const char *title, char *err,
                         size_t errlen);

#endif
