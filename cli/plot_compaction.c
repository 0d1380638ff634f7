/*
 * plot_compaction.c -- the stress-against-depth figure of drawbar
 * compaction (see plot_compaction.h).
 */
#include "plot_compaction.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <plplot.h>

#include "drawbar_output.h"
#include "plot.h"

enum { C_BG = 0, C_FG = 1, C_GRID = 2, C_FRONT = 3, C_REAR = 4, C_LIMIT = 5,
       C_N = 6 };

static void set_colours(void)
{
    static const unsigned char rgb[C_N][3] = {
        [C_BG] = {255, 255, 255}, [C_FG] = {0, 0, 0},
        [C_GRID] = {215, 215, 215}, [C_FRONT] = {31, 119, 180},
        [C_REAR] = {214, 39, 40}, [C_LIMIT] = {120, 120, 120}};
    cli_plot_palette(rgb, C_N, C_N);
}

/* The number of horizons of the strength (0: not known). */
static int horizons(const drawbar_soil_strength *s)
{
    return s && s->n > 0 ? s->n : 0;
}

/* The stress axis' upper end (kPa): the largest stress or strength. */
static double stress_extent(const double *const sigma[2], int nz,
                            const drawbar_soil_strength *s)
{
    double m = 0.0;
    for (int i = 0; i < horizons(s); i++)
        m = fmax(m, 1e-3 * s->h[i].sigma_pc);
    for (int k = 0; k < 2; k++)
        for (int i = 0; i < nz; i++)
            if (isfinite(sigma[k][i]))
                m = fmax(m, 1e-3 * sigma[k][i]);
    return cli_plot_nice_ceil(m * 1.05);
}

/* One axle's curve in kPa against depth, its depths marked. */
static void curve(const double *z, const double *sigma, int nz, int colour,
                  PLFLT *x, PLFLT *y)
{
    int m = 0;
    for (int i = 0; i < nz; i++)
        if (isfinite(sigma[i])) {
            x[m] = 1e-3 * sigma[i];
            y[m++] = z[i];
        }
    cli_plot_line(x, y, m, colour, 2.5, 1);
    plcol0(colour);
    plpoin(m, x, y, 17);
}

/* The strength's step line from the surface to zhi (or the last bottom):
 * each horizon's stress from its top to its bottom, joined at the
 * boundaries. */
static void strength_steps(const drawbar_soil_strength *s, double zhi)
{
    PLFLT x[2 * DRAWBAR_HORIZONS_MAX], y[2 * DRAWBAR_HORIZONS_MAX];
    int m = 0;
    double top = 0.0;
    for (int i = 0; i < horizons(s) && top < zhi; i++) {
        double bot = s->h[i].bottom > 0.0 ? fmin(s->h[i].bottom, zhi) : zhi;
        x[m] = x[m + 1] = 1e-3 * s->h[i].sigma_pc;
        y[m] = top;
        y[m + 1] = bot;
        m += 2;
        top = bot;
    }
    cli_plot_line(x, y, m, C_LIMIT, 2.0, 2);
}

/* The legend below the frame (the stress axis is on top): the two axles
 * side by side, the strength's entry under them when known. */
static void legend(const char *const labels[2], const drawbar_soil_strength *s)
{
    char pc[96];
    if (horizons(s) == 1)
        snprintf(pc, sizeof pc, "precompression stress %.0f kPa",
                 1e-3 * s->h[0].sigma_pc);
    else
        snprintf(pc, sizeof pc, "precompression stress per horizon, "
                 "%d horizons", horizons(s));
    const char *const text[3] = {labels[0], labels[1], pc};
    static const int col[3] = {C_FRONT, C_REAR, C_LIMIT};
    static const int sty[3] = {1, 1, 2};
    static const double at[3][2] = {{0.0, 1.5}, {0.5, 1.5}, {0.0, 0.5}};
    plvpor(0.11, 0.99, 0.02, 0.09);
    plwind(0.0, 1.0, 0.0, 2.0);
    plschr(0.0, 0.85);
    for (int i = 0; i < (horizons(s) ? 3 : 2); i++) {
        PLFLT lx[2] = {at[i][0], at[i][0] + 0.06}, ly[2] = {at[i][1], at[i][1]};
        cli_plot_line(lx, ly, 2, col[i], 2.5, sty[i]);
        plcol0(C_FG);
        plptex(at[i][0] + 0.08, at[i][1], 1.0, 0.0, 0.0, text[i]);
    }
    plschr(0.0, 1.05);
}

/* The frame of stress (x, kPa, labelled on top) against depth (y, m,
 * pointing down: the window's bottom is the deepest, zhi), the title above. */
static void frame(double xhi, double zhi, const char *title)
{
    pladv(0);
    plvpor(0.11, 0.95, 0.14, 0.80);
    plwind(0.0, xhi, zhi, 0.0);
    plschr(0.0, 1.1);
    plmtex("t", 5.8, 0.5, 0.5, title);
    plschr(0.0, 1.05);
    cli_plot_frame(C_GRID, C_FG, 1.5, "bcmst", "bcnstv");
    plmtex("t", 3.4, 0.5, 0.5,
           "vertical stress below one wheel  #gs#dz#u  [kPa]");
    plmtex("l", 3.6, 0.5, 0.5, "depth below the surface  z  [m]");
}

static void draw(const double *z, int nz, const double *const sigma[2],
                 const char *const labels[2], const drawbar_soil_strength *s,
                 const char *title, PLFLT *x, PLFLT *y)
{
    double zhi = ceil(z[nz - 1] * 10.0 + 0.5) / 10.0;
    frame(stress_extent(sigma, nz, s), zhi, title);
    for (int k = 0; k < 2; k++)
        curve(z, sigma[k], nz, k ? C_REAR : C_FRONT, x, y);
    if (horizons(s))
        strength_steps(s, zhi);
    legend(labels, s);
}

int cli_plot_compaction(const char *path, const double *z, int nz,
                        const double *const sigma[2],
                        const char *const labels[2],
                        const drawbar_soil_strength *strength,
                        const char *title, char *err, size_t errlen)
{
    PLFLT *x = cli_plot_arrays((size_t)nz, 2, err, errlen);
    if (!x)
        return -1;
    drawbar_outfile o;
    if (cli_plot_begin(path, &o, 900, 900, set_colours, err, errlen) != 0) {
        free(x);
        return -1;
    }
    draw(z, nz, sigma, labels, strength, title, x, x + nz);
    free(x);
    return cli_plot_end(&o, err, errlen);
}
