/*
 * plot_study.c -- the figures of the design study (see plot_study.h).
 *
 * Like plot.c, every figure goes to a temporary file renamed over the
 * target when complete; PLplot's fatal errors come through plexit(), whose
 * handler (which needs the temporary name in a static variable: the
 * plotting code is CLI-only and single-threaded) removes the temporary
 * file.
 */
#include "plot_study.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "args.h"
#include "drawbar_output.h"
#include "plot.h"

enum { C_BG = 0, C_FG = 1, C_BAR = 2, C_MED = 3, C_GRID = 4, C_LINE = 5,
       C_PT = 6, C_N = 7 };

static void colours(void)
{
    plscmap0n(C_N + 4);
    plscol0(C_BG, 255, 255, 255);
    plscol0(C_FG, 0, 0, 0);
    plscol0(C_BAR, 120, 160, 210);
    plscol0(C_MED, 180, 30, 30);
    plscol0(C_GRID, 215, 215, 215);
    plscol0(C_LINE, 255, 255, 255);
    plscol0(C_PT, 31, 119, 180);
}

/* Start a figure of w x h into path; 0 or -1 with err. */
static int begin(const char *path, drawbar_outfile *o, int w, int h, char *err,
                 size_t errlen)
{
    if (cli_plot_begin(path, o, w, h, colours, err, errlen) != 0)
        return -1;
    pladv(0);
    return 0;
}

static int end(drawbar_outfile *o, char *err, size_t errlen)
{
    return cli_plot_end(o, err, errlen);
}

/* PLplot text for a parameter name: K_M -> K#dM#u, eta_T -> #gy#dT#u. */
static void label(char *out, size_t len, const char *name)
{
    const char *us = strchr(name, '_');
    if (!us || !us[1]) {
        snprintf(out, len, "%s", name);
        return;
    }
    if (strncmp(name, "eta", (size_t)(us - name)) == 0)
        snprintf(out, len, "#gy#d%s#u", us + 1);
    else
        snprintf(out, len, "%.*s#d%s#u", (int)(us - name), name, us + 1);
}

static void frame(const char *xopt, const char *yopt)
{
    cli_plot_frame(C_GRID, C_FG, 1.2, xopt, yopt);
}

/* ---- direction cosines -------------------------------------------------- */

int cli_plot_cosines(const char *path, const char *const *names, int np,
                     const drawbar_cosine_summary *cs, const char *title,
                     char *err, size_t errlen)
{
    static const char *const eff[3] = {"#gy#dT#u power delivery",
                                       "#gy#dS#u slip", "#gy#dM#u motion"};
    drawbar_outfile o;
    if (begin(path, &o, 1200, 520, err, errlen) != 0)
        return -1;
    plschr(0.0, 1.0);
    for (int e = 0; e < 3; e++) {
        double x0 = 0.07 + e * 0.31;
        plvpor(x0, x0 + 0.26, 0.19, 0.82);
        plwind(0.4, np + 0.6, -1.05, 1.05);
        frame("bc", e == 0 ? "bcnstv" : "bcstv");
        PLFLT zx[2] = {0.4, np + 0.6}, zy[2] = {0.0, 0.0};
        plcol0(C_FG);
        plwidth(1.0);
        plline(2, zx, zy);
        for (int k = 0; k < np; k++) {
            const drawbar_cosine_summary *s = &cs[e * np + k];
            double xc = k + 1.0, hw = 0.28;
            PLFLT bx[4] = {xc - hw, xc + hw, xc + hw, xc - hw};
            PLFLT by[4] = {s->cos_min, s->cos_min, s->cos_max, s->cos_max};
            plcol0(C_BAR);
            plfill(4, bx, by);
            plcol0(C_FG);
            plwidth(1.0);
            PLFLT ox[5] = {bx[0], bx[1], bx[2], bx[3], bx[0]};
            PLFLT oy[5] = {by[0], by[1], by[2], by[3], by[0]};
            plline(5, ox, oy);
            PLFLT mx[2] = {xc - hw * 1.3, xc + hw * 1.3};
            PLFLT my[2] = {s->cos_median, s->cos_median};
            plcol0(C_MED);
            plwidth(3.0);
            plline(2, mx, my);
            char lb[64];
            label(lb, sizeof lb, names[k]);
            plcol0(C_FG);
            plmtex("b", 1.6, (xc - 0.4) / (np + 0.2), 0.5, lb);
        }
        plcol0(C_FG);
        plmtex("t", 1.2, 0.5, 0.5, eff[e]);
        if (e == 0)
            plmtex("l", 4.0, 0.5, 0.5, "direction cosine  [-]");
    }
    plvpor(0.07, 0.91, 0.19, 0.82);
    plwind(0.0, 1.0, 0.0, 1.0);
    plschr(0.0, 1.15);
    plmtex("t", 3.4, 0.5, 0.5, title);
    plschr(0.0, 0.85);
    plmtex("b", 4.6, 0.5, 0.5,
           "bars: min to max over all configurations; red line: median");
    return end(&o, err, errlen);
}

/* ---- regression surfaces ------------------------------------------------ */

enum { SURF_NG = 40, SURF_NL = 120, SURF_NCOL = 24 };

/* One surface figure: the fit a (a_T: the eta_T fit, for the optimum
 * line) over A in [a_lo, a_hi], B in [b_lo, b_hi], its colour range. */
typedef struct {
    const double *a, *a_T;
    double a_lo, a_hi, b_lo, b_hi;
    double zmin, zmax;
} surface;

/* The common colour range over all panels. */
static void surface_range(surface *S, const double *c, int nc)
{
    enum { NG = SURF_NG };
    double zmin = INFINITY, zmax = -INFINITY;
    for (int p = 0; p < nc; p++)
        for (int i = 0; i < NG; i++)
            for (int j = 0; j < NG; j++) {
                double B = S->b_lo + (S->b_hi - S->b_lo) * (i + 0.5) / NG;
                double A = S->a_lo + (S->a_hi - S->a_lo) * (j + 0.5) / NG;
                double v = drawbar_regression_eval(S->a, A, B, c[p]);
                zmin = fmin(zmin, v);
                zmax = fmax(zmax, v);
            }
    if (!(zmax > zmin))
        zmax = zmin + 1e-6;
    S->zmin = zmin;
    S->zmax = zmax;
}

/* The colour of the surface at (A, B, C), 0 .. NCOL-1. */
static int surface_colour(const surface *S, double A, double B, double C)
{
    double v = drawbar_regression_eval(S->a, A, B, C);
    int ci = (int)((v - S->zmin) / (S->zmax - S->zmin) * SURF_NCOL);
    if (ci >= SURF_NCOL)
        ci = SURF_NCOL - 1;
    if (ci < 0)
        ci = 0;
    return ci;
}

/* NG x NG cells quantised to NCOL colours; runs of equal colour along B
 * are merged into one rectangle (a vector file of a few hundred
 * rectangles instead of thousands of cells). */
static void surface_cells(const surface *S, double C)
{
    enum { NG = SURF_NG, NCOL = SURF_NCOL };
    double a_lo = S->a_lo, a_hi = S->a_hi, b_lo = S->b_lo, b_hi = S->b_hi;
    for (int j = 0; j < NG; j++) {
        double A0 = a_lo + (a_hi - a_lo) * j / NG;
        double A1 = a_lo + (a_hi - a_lo) * (j + 1) / NG;
        double Am = 0.5 * (A0 + A1);
        int run_c = -1, run_i = 0;
        for (int i = 0; i <= NG; i++) {
            int ci = i < NG ? surface_colour(S, Am, b_lo + (b_hi - b_lo)
                                                     * (i + 0.5) / NG, C)
                            : -2;
            if (ci == run_c)
                continue;
            if (run_c >= 0) {
                double B0 = b_lo + (b_hi - b_lo) * run_i / NG;
                double B1 = b_lo + (b_hi - b_lo) * i / NG;
                PLFLT rx[4] = {B0, B1, B1, B0}, ry[4] = {A0, A0, A1, A1};
                plcol1((run_c + 0.5) / NCOL);
                plfill(4, rx, ry);
            }
            run_c = ci;
            run_i = i;
        }
    }
}

/* The optimum line A_opt(B) of (3.2), from the eta_T fit. */
static void optimum_line(const surface *S, double C)
{
    enum { NL = SURF_NL };
    PLFLT lx[NL], ly[NL];
    int m = 0;
    for (int i = 0; i < NL; i++) {
        double B = S->b_lo + (S->b_hi - S->b_lo) * i / (NL - 1);
        double A = drawbar_regression_opt(S->a_T, B, C);
        if (isfinite(A) && A >= S->a_lo && A <= S->a_hi) {
            lx[m] = B;
            ly[m] = A;
            m++;
        }
    }
    if (m >= 2) {
        plcol0(C_LINE);
        plwidth(2.5);
        pllsty(2);
        plline(m, lx, ly);
        pllsty(1);
    }
}

static void colour_bar(const surface *S, const char *eff_label, double x0,
                       double y0, double y1)
{
    enum { NCOL = SURF_NCOL };
    double zmin = S->zmin, zmax = S->zmax;
    plvpor(x0 + 0.04, x0 + 0.065, y0 + 0.06, y1 - 0.03);
    plwind(0.0, 1.0, 100.0 * zmin, 100.0 * zmax);
    for (int j = 0; j < NCOL; j++) {
        double z0 = 100.0 * (zmin + (zmax - zmin) * j / NCOL);
        double z1 = 100.0 * (zmin + (zmax - zmin) * (j + 1) / NCOL);
        PLFLT rx[4] = {0.0, 1.0, 1.0, 0.0}, ry[4] = {z0, z0, z1, z1};
        plcol1((j + 0.5) / NCOL);
        plfill(4, rx, ry);
    }
    plcol0(C_FG);
    plbox("bc", 0.0, 0, "bcmstv", 0.0, 0);
    char zl[96];
    snprintf(zl, sizeof zl, "%s  [%%]", eff_label);
    plmtex("r", 4.2, 0.5, 0.5, zl);
}

static void surface_titles(const char *eff_label, const char *first,
                           const char *title)
{
    plschr(0.0, 1.1);
    char head[800];
    snprintf(head, sizeof head, "regression surface (3.1) of %s: %s", eff_label,
             title);
    plmtex("t", 2.6, 0.5, 0.5, head);
    plschr(0.0, 0.8);
    char sub[200];
    const char *us = strchr(first, '_');
    if (us && us[1])
        snprintf(sub, sizeof sub, "dashed: %.*s#d%s,opt#u of #gy#dT#u (3.2)",
                 (int)(us - first), first, us + 1);
    else
        snprintf(sub, sizeof sub, "dashed: %s#dopt#u of #gy#dT#u (3.2)", first);
    plmtex("t", 1.2, 0.5, 0.5, sub);
}

int cli_plot_surface(const char *path, const char *eff_label, const double *a,
                     const double *a_T, const char *const *names, double a_lo,
                     double a_hi, double b_lo, double b_hi, const double *c,
                     int nc, const char *title, char *err, size_t errlen)
{
    int ncol = nc <= 4 ? nc : 4;
    int nrow = (nc + ncol - 1) / ncol;
    surface S = {a, a_T, a_lo, a_hi, b_lo, b_hi, 0.0, 0.0};
    surface_range(&S, c, nc);
    drawbar_outfile o;
    if (begin(path, &o, 300 * ncol + 160, 300 * nrow + 110, err, errlen) != 0)
        return -1;
    /* cmap1: a perceptual-ish blue -> yellow ramp */
    PLFLT pos[4] = {0.0, 0.35, 0.7, 1.0};
    PLFLT rr[4] = {0.16, 0.13, 0.48, 0.99}, gg[4] = {0.07, 0.45, 0.77, 0.91},
          bb[4] = {0.40, 0.56, 0.38, 0.14};
    plscmap1n(256);
    plscmap1l(1, 4, pos, rr, gg, bb, NULL);
    char la[64], lb[64], lc[64];
    label(la, sizeof la, names[0]);
    label(lb, sizeof lb, names[1]);
    label(lc, sizeof lc, names[2]);
    double left = 0.06, right = 0.86, top = 0.88, bottom = 0.06;
    double pw = (right - left) / ncol, ph = (top - bottom) / nrow;
    plschr(0.0, 0.8);
    for (int p = 0; p < nc; p++) {
        int r = p / ncol, q = p % ncol;
        double x0 = left + q * pw, y1 = top - r * ph;
        plvpor(x0 + 0.045, x0 + pw - 0.012, y1 - ph + 0.085, y1 - 0.05);
        plwind(b_lo, b_hi, a_lo, a_hi);
        surface_cells(&S, c[p]);
        optimum_line(&S, c[p]);
        plcol0(C_FG);
        plwidth(1.0);
        plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
        char t[96];
        snprintf(t, sizeof t, "%s = %.4g", lc, c[p]);
        plmtex("t", 0.9, 0.5, 0.5, t);
        if (q == 0)
            plmtex("l", 3.6, 0.5, 0.5, la);
        if (r == nrow - 1)
            plmtex("b", 2.6, 0.5, 0.5, lb);
    }
    colour_bar(&S, eff_label, right, bottom, top);
    plvpor(left, right, bottom, top);
    surface_titles(eff_label, names[0], title);
    return end(&o, err, errlen);
}

/* ---- regression against model ------------------------------------------- */

int cli_plot_scatter(const char *path, const double *const *model,
                     const double *const *fit, const int *const *use, size_t n,
                     const double *R2, const char *title, char *err,
                     size_t errlen)
{
    static const char *const eff[3] = {"#gy#dT#u", "#gy#dS#u", "#gy#dM#u"};
    enum { GRID = 200 };
    PLFLT *x = malloc((n + 1) * sizeof *x), *y = malloc((n + 1) * sizeof *y);
    unsigned char *occ = malloc(GRID * GRID);
    if (!x || !y || !occ) {
        free(x);
        free(y);
        free(occ);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    drawbar_outfile o;
    if (begin(path, &o, 1200, 460, err, errlen) != 0) {
        free(x);
        free(y);
        free(occ);
        return -1;
    }
    plschr(0.0, 0.95);
    for (int e = 0; e < 3; e++) {
        size_t m = 0;
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < n; i++) {
            if (!use[e][i] || !isfinite(model[e][i]) || !isfinite(fit[e][i]))
                continue;
            lo = fmin(lo, 100.0 * fmin(model[e][i], fit[e][i]));
            hi = fmax(hi, 100.0 * fmax(model[e][i], fit[e][i]));
        }
        if (!(hi > lo)) {
            lo = 0.0;
            hi = 100.0;
        }
        /* Tens of thousands of points would make a huge vector file that
         * looks the same as one dot per occupied cell of a fine raster
         * (GRID x GRID over the panel, well below the symbol size): keep
         * the first point of each cell. */
        memset(occ, 0, GRID * GRID);
        for (size_t i = 0; i < n; i++) {
            if (!use[e][i] || !isfinite(model[e][i]) || !isfinite(fit[e][i]))
                continue;
            double u = 100.0 * model[e][i], v = 100.0 * fit[e][i];
            int cu = (int)((u - lo) / (hi - lo) * (GRID - 1) + 0.5);
            int cv = (int)((v - lo) / (hi - lo) * (GRID - 1) + 0.5);
            if (cu < 0 || cu >= GRID || cv < 0 || cv >= GRID
                || occ[cu * GRID + cv])
                continue;
            occ[cu * GRID + cv] = 1;
            x[m] = u;
            y[m] = v;
            m++;
        }
        double pad = 0.03 * (hi - lo);
        double x0 = 0.07 + e * 0.32;
        plvpor(x0, x0 + 0.25, 0.15, 0.82);
        plwind(lo - pad, hi + pad, lo - pad, hi + pad);
        frame("bcnst", "bcnstv");
        plcol0(C_PT);
        plssym(0.0, 0.6);
        if (m)
            plpoin((PLINT)m, x, y, 1);
        plssym(0.0, 1.0);
        PLFLT dx[2] = {lo - pad, hi + pad};
        plcol0(C_FG);
        plwidth(1.5);
        plline(2, dx, dx);
        char t[128], xl[96], yl[96];
        snprintf(t, sizeof t, "%s   R#u2#d = %.4f", eff[e], R2[e]);
        plmtex("t", 1.0, 0.5, 0.5, t);
        snprintf(xl, sizeof xl, "model %s  [%%]", eff[e]);
        snprintf(yl, sizeof yl, "regression (3.1) %s  [%%]", eff[e]);
        plmtex("b", 2.8, 0.5, 0.5, xl);
        plmtex("l", 3.2, 0.5, 0.5, yl);
    }
    plvpor(0.07, 0.89, 0.15, 0.82);
    plwind(0.0, 1.0, 0.0, 1.0);
    plschr(0.0, 1.1);
    plmtex("t", 3.2, 0.5, 0.5, title);
    free(x);
    free(y);
    free(occ);
    return end(&o, err, errlen);
}
