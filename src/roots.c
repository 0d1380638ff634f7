/*
 * roots.c -- the one-dimensional numerical methods (see roots.h): the
 * bracketed Illinois root finder and the golden-section maximiser.  Both
 * are written once here; the wheel (zeros of the shear displacement), the
 * curve (the sweet spot), the traction limit, the field operating point,
 * the ballast advice, the engine's maximum power and the design-study
 * optimiser call them.
 */
#include <math.h>

#include "drawbar.h"
#include "roots.h"

/* The golden ratio's fractional part, (sqrt 5 - 1) / 2. */
#define GOLDEN 0.6180339887498949

/* 1 when the bracket meets the width tolerance of o. */
static int root_narrow(const dbi_root_opts *o, double lo, double hi)
{
    return hi - lo < fmax(o->xtol_abs, o->xtol_rel * fabs(hi));
}

int dbi_root_illinois(dbi_root_fn f, void *ctx, double *lo, double *hi,
                      double flo, double fhi, const dbi_root_opts *o,
                      double *root, int *iters)
{
    double a = *lo, b = *hi;
    int it = 0, side = 0, rc = DRAWBAR_ENOCONV;
    if (iters)
        *iters = 0;
    if (!(a < b) || isnan(flo) || isnan(fhi))
        return DRAWBAR_EINVAL;
    if (flo == 0.0 || fhi == 0.0) {
        *root = flo == 0.0 ? a : b;
        return DRAWBAR_OK;
    }
    if ((flo > 0.0) == (fhi > 0.0))
        return DRAWBAR_EINVAL;
    double x = 0.5 * (a + b), fx = NAN;
    for (;;) {
        if (root_narrow(o, a, b)) {
            rc = DRAWBAR_OK;
            break;
        }
        if (it >= o->max_iter)
            break;
        x = (a * fhi - b * flo) / (fhi - flo);
        if (!(x > a && x < b))
            x = 0.5 * (a + b);
        if (o->bisect_every > 0 && it % o->bisect_every == o->bisect_every - 1)
            x = 0.5 * (a + b);
        int frc = f(x, ctx, &fx);
        it++;
        if (frc) {
            if (iters)
                *iters = it;
            return frc;
        }
        if ((fx > 0.0) == (fhi > 0.0)) {
            b = x;
            fhi = fx;
            if (side == -1)
                flo *= 0.5;
            side = -1;
        } else {
            a = x;
            flo = fx;
            if (side == 1)
                fhi *= 0.5;
            side = 1;
        }
        if (fx == 0.0 || (o->fwtol > 0.0 && fabs(fx) * (b - a) < o->fwtol)) {
            rc = DRAWBAR_OK;
            break;
        }
    }
    *lo = a;
    *hi = b;
    *root = fx == 0.0 ? x : 0.5 * (a + b);
    if (iters)
        *iters = it;
    return rc;
}

/* f at x, kept in *x_best, *f_best when strictly better. */
static double golden_eval(dbi_max_fn f, void *ctx, double x, double *x_best,
                          double *f_best)
{
    double fx = f(x, ctx);
    if (fx > *f_best) {
        *f_best = fx;
        *x_best = x;
    }
    return fx;
}

int dbi_golden_max(dbi_max_fn f, void *ctx, double *lo, double *hi,
                   double xtol_abs, double xtol_rel, int max_iter,
                   double *x_best, double *f_best, int *iters)
{
    double a = *lo, b = *hi;
    if (iters)
        *iters = 0;
    if (!(a < b))
        return DRAWBAR_EINVAL;
    double c = b - GOLDEN * (b - a), d = a + GOLDEN * (b - a);
    double fc = golden_eval(f, ctx, c, x_best, f_best);
    double fd = golden_eval(f, ctx, d, x_best, f_best);
    int it = 0;
    for (; it < max_iter
           && b - a > fmax(xtol_abs, xtol_rel * fmax(fabs(a), fabs(b)));
         it++) {
        if (fc >= fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - GOLDEN * (b - a);
            fc = golden_eval(f, ctx, c, x_best, f_best);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + GOLDEN * (b - a);
            fd = golden_eval(f, ctx, d, x_best, f_best);
        }
    }
    *lo = a;
    *hi = b;
    if (iters)
        *iters = it;
    return b - a > fmax(xtol_abs, xtol_rel * fmax(fabs(a), fabs(b)))
               ? DRAWBAR_ENOCONV
               : DRAWBAR_OK;
}
