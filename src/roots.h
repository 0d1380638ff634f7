/*
 * roots.h -- the one-dimensional numerical methods of libdrawbar (private):
 * a bracketed root finder (Illinois false position) and a golden-section
 * maximiser.  Every module that finds a root or a maximum in one variable
 * calls these; the callers keep their own state (warm starts, the points
 * at the bracket ends) in the context they pass.
 */
#ifndef DRAWBAR_ROOTS_H
#define DRAWBAR_ROOTS_H

/* f(x) into *fx; returns 0, or a nonzero status that stops the search (the
 * root finder then returns that status unchanged). */
typedef int (*dbi_root_fn)(double x, void *ctx, double *fx);

/* f(x) of a maximisation; -INFINITY where f is undefined. */
typedef double (*dbi_max_fn)(double x, void *ctx);

/* Stopping rules of dbi_root_illinois.  The search stops (DRAWBAR_OK) as
 * soon as one holds, tested after every step:
 *   - the bracket is narrow: hi - lo < fmax(xtol_abs, xtol_rel * |hi|),
 *     tested before the first step too;
 *   - f(x) == 0 at the newest x;
 *   - fwtol > 0 and |f(x)| (hi - lo) < fwtol (for f the derivative of a
 *     quantity being maximised: what is left to gain in the bracket);
 * and it gives up (DRAWBAR_ENOCONV) after max_iter evaluations of f. */
typedef struct {
    double xtol_abs, xtol_rel, fwtol;
    int max_iter;
    int bisect_every; /* > 0: every bisect_every-th step bisects (for an f
                         with jumps, where the secant can stall); 0: never */
} dbi_root_opts;

/*
 * Root of f on the bracket [*lo, *hi] by Illinois false position: the
 * secant point x = (lo f(hi) - hi f(lo)) / (f(hi) - f(lo)), the midpoint
 * when x is not strictly inside; x replaces the end whose f has the same
 * sign ("positive" or "not positive") as f(x), and when the same end is
 * replaced twice in a row the f of the other end is halved.  flo, fhi:
 * f(*lo), f(*hi) (the caller has them).  On return *lo, *hi hold the final
 * bracket, *root the x with f(x) == 0 when one was met, else the midpoint
 * of the bracket, *iters (may be NULL) the evaluations of f.
 * Returns DRAWBAR_OK; DRAWBAR_ENOCONV at the iteration cap (*root, *lo,
 * *hi still filled); DRAWBAR_EINVAL when the ends do not bracket a sign
 * change (one f positive, the other not; NaN) or lo >= hi; f's status
 * when f fails.  A zero f at an end is the root at once (0 iterations).
 */
int dbi_root_illinois(dbi_root_fn f, void *ctx, double *lo, double *hi,
                      double flo, double fhi, const dbi_root_opts *opts,
                      double *root, int *iters);

/*
 * Maximum of f on [*lo, *hi] by golden-section search: the interior points
 * c = hi - g (hi - lo), d = lo + g (hi - lo), g = (sqrt 5 - 1) / 2; when
 * f(c) >= f(d) the bracket becomes [lo, d], else [c, hi].  It stops when
 * hi - lo <= fmax(xtol_abs, xtol_rel * fmax(|lo|, |hi|)) (DRAWBAR_OK) or
 * after max_iter steps (DRAWBAR_ENOCONV; two evaluations before the first
 * step, one per step).  *x_best, *f_best: in, a point already known (e.g.
 * the best of a scan; *f_best = -INFINITY for none); out, the best point
 * evaluated (a strictly higher f replaces it, in the order of evaluation).
 * *lo, *hi: out, the final bracket.  *iters (may be NULL): the steps.
 * DRAWBAR_EINVAL when !(lo < hi).
 */
int dbi_golden_max(dbi_max_fn f, void *ctx, double *lo, double *hi,
                   double xtol_abs, double xtol_rel, int max_iter,
                   double *x_best, double *f_best, int *iters);

#endif
