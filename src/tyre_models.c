/*
 * tyre_models.c -- the empirical (cone-index) tyre models of the thesis's
 * literature review, doc/model.md section 10, for comparison with the
 * Wong-Reece wheel: Brixius (ASAE/ASABE D497), Wismer & Luth, Zoz &
 * Brixius and Schreiber & Kutzbach.
 *
 * Every model gives, for one wheel of rolling radius r under the load V at
 * slip s, a gross traction ratio GT = T / (r V) and a net traction ratio
 * NT = D / V (their difference is the motion resistance ratio MR = R / V),
 * so that the wheel's forces are
 *
 *     H = V NT,    M = r V GT,
 *
 * and, since the load is the model's input, the equilibrium uses V itself
 * as the wheel's load coordinate (internal.h, wheel_spec).  The mobility
 * number N (B_n or C_n) is proportional to 1/V: N = K_N / V with K_N fixed
 * per wheel, so dN/dV = -N / V.
 *
 * Negative slip (a skidding wheel, e.g. the rear axle in the wind-up band)
 * is outside the published fits, which are for driven wheels.  The
 * saturating terms 1 - exp(-c s) are extended as odd functions of the slip,
 * sign(s) (1 - exp(-c |s|)), like the sign-symmetric shear law of
 * doc/model.md section 3: the traction of a braked tyre saturates instead
 * of growing exponentially, and the curve keeps a continuous slope at s = 0
 * (what Newton's method needs).  Terms linear in s are kept as published.  For
 * s >= 0 every formula is exactly the published one (drawbar_tyre_ratios).
 *
 * Sources:
 *  - W. W. Brixius (1987), "Traction prediction equations for bias ply
 *    tires", ASAE Paper 87-1622; ASAE/ASABE D497 (Agricultural machinery
 *    management data), section on tractive performance; thesis (1.15)-(1.18).
 *  - T. D. Wismer, H. J. Luth (1974), "Off-road traction prediction for
 *    wheeled vehicles", Transactions of the ASAE 17(1): 8-10, 14; thesis
 *    (1.5), (1.7), (1.8).
 *  - F. M. Zoz, W. W. Brixius (1979), "Traction prediction for agricultural
 *    tires on concrete", ASAE Paper 79-1046; thesis (1.11), (1.12).
 *  - M. Schreiber, H. D. Kutzbach (2008), "Influence of soil and tire
 *    parameters on traction", Research in Agricultural Engineering 54(2):
 *    43-49 (the four characteristic coefficients of the curve); thesis
 *    (1.27)-(1.45).
 */
#include <math.h>
#include <string.h>

#include "internal.h"
#include "params.h"

static const char *const model_names[DRAWBAR_WHEEL_NMODELS] = {
    "wong-reece", "brixius", "wismer-luth", "zoz", "schreiber"};

const char *drawbar_wheel_model_name(int model)
{
    if (model < 0 || model >= DRAWBAR_WHEEL_NMODELS)
        return NULL;
    return model_names[model];
}

int drawbar_wheel_model_index(const char *name)
{
    return dbi_name_index(model_names, DRAWBAR_WHEEL_NMODELS, name);
}

double dbi_tyre_static_load(const drawbar_tractor *t, int axle)
{
    /* K_M is the static share of W on the rear axle; two wheels per axle */
    return 0.5 * t->W * (axle == 0 ? 1.0 - t->K_M : t->K_M);
}

/*
 * Default geometry where the user gave none (0): the overall diameter twice
 * the rolling radius, the section height of a 65-series tyre of section
 * width b (both tyre series of the presets are 65-series but the T7-260's
 * 710/70R38), and the deflection 20 % of the section height, the typical
 * value of the data behind ASAE D497 (Brixius 1987).
 */
void dbi_tyre_geometry(const drawbar_tractor *t, int axle, double *d, double *h_s,
                   double *delta)
{
    double r = axle == 0 ? t->r_f : t->r_r;
    double b = axle == 0 ? t->b_f : t->b_r;
    double dd = axle == 0 ? t->d_f : t->d_r;
    double hh = axle == 0 ? t->h_s_f : t->h_s_r;
    double de = axle == 0 ? t->delta_f : t->delta_r;
    *d = dd > 0.0 ? dd : 2.0 * r;
    *h_s = hh > 0.0 ? hh : 0.65 * b;
    *delta = de > 0.0 ? de : 0.2 * *h_s;
}

/* Brixius mobility number (1.15): B_n = (CI b d / W)(1 + 5 delta/h)/(1 + 3 delta/h). */
double dbi_tyre_brixius_Bn(double CI, double b, double d, double h_s, double delta,
                       double V)
{
    double dh = delta / h_s;
    return CI * b * d / V * (1.0 + 5.0 * dh) / (1.0 + 3.0 * dh);
}

/* sign(s) (1 - exp(-c |s|)) and its derivative in s, c >= 0. */
static double sat(double c, double s, double *ds)
{
    double e = exp(-c * fabs(s));
    if (ds)
        *ds = c * e;
    return s >= 0.0 ? -expm1(-c * s) : expm1(c * s);
}

/* ---- Brixius (1.15)-(1.18) --------------------------------------------- */

/* GT, MR of Brixius at mobility N, slip s, with partials in N and s. */
static void brixius(double N, double s, double *GT, double *MR, double d[4])
{
    double eA = exp(-0.1 * N);
    double A = -expm1(-0.1 * N);                 /* 1 - exp(-0.1 B_n) */
    double Ss;
    double S = sat(7.5, s, &Ss);                 /* 1 - exp(-7.5 s)   */
    double rN = sqrt(N);
    *GT = 0.88 * A * S + 0.04;                   /* (1.16) T/(rW)     */
    *MR = 1.0 / N + 0.04 + 0.5 * s / rN;         /* (1.17) R/W        */
    if (d) {
        d[0] = 0.88 * 0.1 * eA * S;              /* dGT/dN */
        d[1] = 0.88 * A * Ss;                    /* dGT/ds */
        d[2] = -1.0 / (N * N) - 0.25 * s / (N * rN); /* dMR/dN */
        d[3] = 0.5 / rN;                         /* dMR/ds */
    }
}

/* ---- Wismer & Luth (1.5), (1.7), (1.8) --------------------------------- */

static void wismer_luth(double C, double s, double *GT, double *MR, double d[4])
{
    double e = exp(-0.3 * C * fabs(s));
    double S = s >= 0.0 ? -expm1(-0.3 * C * s) : expm1(0.3 * C * s);
    *GT = 0.75 * S;                              /* (1.8) T/(rW) */
    *MR = 1.2 / C + 0.04;                        /* (1.7) R/W    */
    if (d) {
        d[0] = 0.75 * 0.3 * s * e;               /* d/dC of sign(s)(1-e^{-0.3C|s|}) */
        d[1] = 0.75 * 0.3 * C * e;
        d[2] = -1.2 / (C * C);
        d[3] = 0.0;
    }
}

/* ---- Zoz & Brixius on concrete (1.11), (1.12) -----------------------------
 * D/W = 1.02 (1 - exp(-K (b d / W) s)), T/(rW) = D/W + 0.02.  The surface
 * constant K (Pa) is taken as the cone index of the soil, so that
 * K b d / W is the Wismer-Luth mobility number C_n: on concrete it is large
 * and the curve saturates within a few per cent of slip. */
static void zoz(double C, double s, double *GT, double *MR, double d[4])
{
    double e = exp(-C * fabs(s));
    double NT = 1.02 * (s >= 0.0 ? -expm1(-C * s) : expm1(C * s)); /* (1.11) */
    *GT = NT + 0.02;                                               /* (1.12) */
    *MR = 0.02;
    if (d) {
        d[0] = 1.02 * s * e;
        d[1] = 1.02 * C * e;
        d[2] = 0.0;
        d[3] = 0.0;
    }
}

int drawbar_tyre_ratios(int model, double N, double s, double *GT, double *NT,
                        double *MR)
{
    if (!(N > 0.0) || !isfinite(N) || !(s >= 0.0) || !isfinite(s) || !GT || !NT
        || !MR)
        return DRAWBAR_EINVAL;
    switch (model) {
    case DRAWBAR_WHEEL_BRIXIUS:
        brixius(N, s, GT, MR, NULL);
        break;
    case DRAWBAR_WHEEL_WISMER_LUTH:
        wismer_luth(N, s, GT, MR, NULL);
        break;
    case DRAWBAR_WHEEL_ZOZ:
        zoz(N, s, GT, MR, NULL);
        break;
    default:
        return DRAWBAR_EINVAL;
    }
    *NT = *GT - *MR; /* (1.18): D/W = T/(rW) - R/W */
    return DRAWBAR_OK;
}

/* ---- Schreiber & Kutzbach ------------------------------------------------
 *
 * Net traction ratio kappa(sigma) = a - b exp(-c sigma) - d sigma (1.27),
 * rolling resistance ratio rho(sigma) = rho_e + rho_slope sigma.  The
 * thesis's transcription of the chain from the factors to a, b, c, d
 * (1.35)-(1.41) is garbled (doc/model.md sections 10, 14), so a, b, c, d
 * are derived here from the four characteristic coefficients of the curve,
 * which fix them uniquely:
 *
 *   kappa(0)        = a - b                = -rho_e
 *   kappa'(0)       = b c - d              =  slope0
 *   kappa'(sig_m)   = b c e^{-c sig_m} - d = 0
 *   kappa(sig_m)    = kappa_max.
 *
 * With x = c sig_m and E = e^{-x}: d = b c E, b c (1 - E) = slope0, and
 * kappa_max + rho_e = b (1 - E) - b c E sig_m
 *                   = slope0 sig_m [1/x - 1/(e^x - 1)] = slope0 sig_m g(x).
 * g decreases from 1/2 (x -> 0) to 0 (x -> inf), so
 *   Q = (kappa_max + rho_e) / (slope0 sig_m)
 * must lie in (0, 1/2) (a curve can only peak below the tangent at the
 * origin), and x is the unique root of g(x) = Q (safeguarded Newton);
 * then c = x / sig_m, b c = slope0 / (1 - E), b = (b c) / c, d = (b c) E,
 * a = b - rho_e.
 *
 * The factors K_tyre ... K_pressure and the radial-tyre corrections
 * beta1..beta5 of (1.28)-(1.34), (1.42)-(1.45) map soil and tyre to the
 * four features; drawbar takes the features themselves (soil keys
 * schreiber_*), and when they are not given derives them from the Brixius
 * curve of the same tyre on the same cone index at its static load
 * (whose net traction ratio has exactly this form: a = 0.88 A - 1/B_n,
 * b = 0.88 A, c = 7.5, d = 0.5/sqrt(B_n), A = 1 - exp(-0.1 B_n)).
 */
/* g(x) = 1/x - 1/(e^x - 1) and g'(x).  For small x the two terms are
 * both about 1/x and cancel (at x = 1e-9 the difference 1/2 keeps only
 * ~1e-7 of its digits), so below x = 1e-3 the Taylor series
 * g = 1/2 - x/12 + x^3/720 - x^5/30240 (Bernoulli numbers; next term
 * x^7/1209600 < 1e-27) is used instead. */
#define G_SERIES_BELOW 1e-3

static double g_of(double x)
{
    if (x < G_SERIES_BELOW) {
        double x2 = x * x;
        return 0.5 - x / 12.0 + x * x2 / 720.0 - x * x2 * x2 / 30240.0;
    }
    return 1.0 / x - 1.0 / expm1(x);
}

static double g_prime(double x)
{
    if (x < G_SERIES_BELOW) {
        double x2 = x * x;
        return -1.0 / 12.0 + x2 / 240.0 - x2 * x2 / 6048.0;
    }
    double em = expm1(x);
    return -1.0 / (x * x) + (em + 1.0) / (em * em);
}

int dbi_tyre_schreiber_coefficients(double kappa_max, double sigma_max,
                                double slope0, double rho_e, double coef[4])
{
    if (!(sigma_max > 0.0 && slope0 > 0.0) || !isfinite(kappa_max)
        || !isfinite(rho_e) || !isfinite(sigma_max) || !isfinite(slope0))
        return -1;
    double Q = (kappa_max + rho_e) / (slope0 * sigma_max);
    if (!(Q > 0.0 && Q < 0.5))
        return -1;
    /* bracket: g(lo) > Q > g(hi) */
    double lo = 1e-9, hi = 1.0 / Q + 60.0;
    while (g_of(lo) <= Q && lo > 1e-300)
        lo *= 0.5;
    double x = fmin(fmax(1.0 / Q - 2.0, 0.5 * (lo + 1.0)), hi);
    for (int it = 0; it < 200; it++) {
        double f = g_of(x) - Q;
        if (f > 0.0)
            lo = x;
        else
            hi = x;
        double gp = g_prime(x);
        double nx = (gp < 0.0) ? x - f / gp : -1.0;
        if (!(nx > lo && nx < hi))
            nx = 0.5 * (lo + hi);
        if (fabs(nx - x) <= 1e-15 * x) {
            x = nx;
            break;
        }
        x = nx;
    }
    double c = x / sigma_max;
    double E = exp(-x);
    double bc = slope0 / (-expm1(-x));
    double b = bc / c;
    coef[0] = b - rho_e; /* a */
    coef[1] = b;
    coef[2] = c;
    coef[3] = bc * E;    /* d */
    return 0;
}

/* ---- one wheel ---------------------------------------------------------- */

void dbi_tyre_empirical_eval(const wheel_spec *w, double s, double V, int want_deriv,
                         wheel_eval *out)
{
    double GT, MR, NT, GT_N = 0.0, GT_s = 0.0, NT_N = 0.0, NT_s = 0.0, N;
    if (w->model == DRAWBAR_WHEEL_SCHREIBER) {
        /* kappa = -rho_e + sign(s)[b (1 - e^{-c|s|}) - d |s|], rho linear:
         * the odd extension of the driven branch about zero slip */
        const double *k = w->sch;
        double Ss;
        double S = sat(k[2], s, &Ss);
        NT = k[1] * S - k[3] * s - k[4];          /* (1.27) kappa */
        GT = NT + k[4] + k[5] * s;                /* kappa + rho  */
        NT_s = k[1] * Ss - k[3];
        GT_s = NT_s + k[5];
        N = 1.0; /* no mobility number: the features are load ratios */
    } else {
        double d[4];
        N = w->K_N / V;
        switch (w->model) {
        case DRAWBAR_WHEEL_BRIXIUS:
            brixius(N, s, &GT, &MR, d);
            break;
        case DRAWBAR_WHEEL_WISMER_LUTH:
            wismer_luth(N, s, &GT, &MR, d);
            break;
        default:
            zoz(N, s, &GT, &MR, d);
            break;
        }
        NT = GT - MR;
        GT_N = d[0];
        GT_s = d[1];
        NT_N = d[0] - d[2];
        NT_s = d[1] - d[3];
    }
    out->H = V * NT;
    out->V = V;
    out->M = w->r * V * GT;
    out->theta_m = NAN;
    out->theta_2 = NAN;
    out->sigma_m = NAN;
    if (want_deriv) {
        /* dN/dV = -N/V: d(V f(N))/dV = f - N f_N */
        out->H_s = V * NT_s;
        out->V_s = 0.0;
        out->M_s = w->r * V * GT_s;
        out->H_t = NT - N * NT_N;
        out->V_t = 1.0;
        out->M_t = w->r * (GT - N * GT_N);
    } else {
        out->H_s = out->V_s = out->M_s = 0.0;
        out->H_t = out->V_t = out->M_t = 0.0;
    }
}
