/*
 * units.c -- quantities with units at the edges of drawbar (input files,
 * command-line flags, form fields): "27.5kN",
 * "600 mm", "44%", "30 deg" to SI values.
 *
 * The number must be a plain decimal ([+-]digits[.digits][e[+-]digits]);
 * hexadecimal floats, "nan", "inf", an empty string, trailing junk and
 * values that overflow a double are rejected.  An optional run of blanks
 * may separate the number from its unit.  Units are case-sensitive (mN and
 * MN are different things).
 */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "drawbar_io.h"
#include "io_internal.h"

#define PI_ 3.14159265358979323846

/* value_SI = number * mul / div (division keeps "600 mm" = 0.6 exactly
 * rounded). */
typedef struct {
    const char *name;
    double mul, div;
} unit_def;

typedef struct {
    const char *dimension;
    const char *noun;      /* "a force", for messages */
    const char *list;      /* accepted units, for messages */
    const unit_def *units; /* terminated by a NULL name */
} dimension_def;

/* 1 lbf = 0.45359237 kg * 9.80665 m/s^2 (exact by definition). */
#define LBF_N 4.4482216152605
/* Mechanical horsepower: 550 ft lbf / s = 550 * 0.3048 * LBF_N W. */
#define HP_W 745.69987158227022

static const unit_def length_units[] = {
    {"m", 1, 1}, {"cm", 1, 100}, {"mm", 1, 1000}, {"km", 1000, 1},
    {"in", 0.0254, 1}, {NULL, 0, 0}};
static const unit_def force_units[] = {
    {"N", 1, 1}, {"kN", 1000, 1}, {"MN", 1e6, 1}, {"lbf", LBF_N, 1},
    {NULL, 0, 0}};
static const unit_def mass_units[] = {
    {"kg", 1, 1}, {"t", 1000, 1}, {"lb", 0.45359237, 1}, {NULL, 0, 0}};
static const unit_def pressure_units[] = {
    {"Pa", 1, 1}, {"kPa", 1000, 1}, {"MPa", 1e6, 1}, {"bar", 1e5, 1},
    {"psi", LBF_N, 0.0254 * 0.0254}, {NULL, 0, 0}};
static const unit_def angle_units[] = {
    {"rad", 1, 1}, {"deg", PI_, 180}, {"\xc2\xb0", PI_, 180}, {NULL, 0, 0}};
static const unit_def ratio_units[] = {{"%", 1, 100}, {NULL, 0, 0}};
static const unit_def speed_units[] = {
    {"m/s", 1, 1}, {"km/h", 1, 3.6}, {"mph", 0.44704, 1}, {NULL, 0, 0}};
static const unit_def angular_speed_units[] = {
    {"rad/s", 1, 1}, {"rpm", 2 * PI_, 60}, {NULL, 0, 0}};
static const unit_def torque_units[] = {
    {"N m", 1, 1}, {"Nm", 1, 1}, {"N\xc2\xb7m", 1, 1}, {"kNm", 1000, 1},
    {"kN m", 1000, 1}, {NULL, 0, 0}};
static const unit_def power_units[] = {
    {"W", 1, 1}, {"kW", 1000, 1}, {"hp", HP_W, 1}, {NULL, 0, 0}};
/* Bulk density: g/cm^3 = Mg/m^3 = t/m^3 = 1000 kg/m^3. */
static const unit_def density_units[] = {
    {"kg/m3", 1, 1},      {"kg/m^3", 1, 1},      {"g/cm3", 1000, 1},
    {"g/cm^3", 1000, 1},  {"Mg/m3", 1000, 1},    {"Mg/m^3", 1000, 1},
    {"t/m3", 1000, 1},    {"t/m^3", 1000, 1},    {NULL, 0, 0}};
static const unit_def no_units[] = {{NULL, 0, 0}};

static const dimension_def dimensions[] = {
    {"length", "a length", "m, cm, mm, km, in", length_units},
    {"force", "a force", "N, kN, MN, lbf", force_units},
    {"mass", "a mass", "kg, t, lb", mass_units},
    {"pressure", "a pressure", "Pa, kPa, MPa, bar, psi", pressure_units},
    {"angle", "an angle", "rad, deg, \xc2\xb0", angle_units},
    {"ratio", "a ratio", "a bare fraction, or %", ratio_units},
    {"speed", "a speed", "m/s, km/h, mph", speed_units},
    {"angular_speed", "an angular speed", "rad/s, rpm",
     angular_speed_units},
    {"torque", "a torque", "N m, Nm, N\xc2\xb7m, kNm, kN m", torque_units},
    {"power", "a power", "W, kW, hp", power_units},
    {"density", "a density", "kg/m3, g/cm3, Mg/m3, t/m3 (or with ^3)",
     density_units},
    {"none", "a dimensionless number", "a bare number only", no_units},
    {"modulus", "a Bekker modulus",
     "a bare SI number only (N m^-(n+1) or N m^-(n+2))", no_units},
};

static const dimension_def *find_dimension(const char *dimension)
{
    if (!dimension)
        return NULL;
    for (size_t i = 0; i < sizeof dimensions / sizeof dimensions[0]; i++)
        if (strcmp(dimensions[i].dimension, dimension) == 0)
            return &dimensions[i];
    return NULL;
}

const char *drawbar_units_for(const char *dimension)
{
    const dimension_def *d = find_dimension(dimension);
    return d ? d->list : "";
}

static int is_blank(char c)
{
    return c == ' ' || c == '\t';
}

/* Length of the plain decimal number at the start of s, 0 if none. */
static size_t scan_decimal(const char *s)
{
    size_t i = 0, digits = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (isdigit((unsigned char)s[i])) {
        i++;
        digits++;
    }
    if (s[i] == '.') {
        i++;
        while (isdigit((unsigned char)s[i])) {
            i++;
            digits++;
        }
    }
    if (digits == 0)
        return 0;
    if (s[i] == 'e' || s[i] == 'E') {
        size_t j = i + 1, exp_digits = 0;
        if (s[j] == '+' || s[j] == '-')
            j++;
        while (isdigit((unsigned char)s[j])) {
            j++;
            exp_digits++;
        }
        if (exp_digits > 0)
            i = j; /* else "e" is the start of the unit and is rejected there */
    }
    return i;
}

/* Copy at most 40 bytes of s into buf for a message, marking truncation. */
static const char *quote(const char *s, char *buf, size_t len)
{
    size_t n = strlen(s);
    if (n < len) {
        memcpy(buf, s, n + 1);
    } else {
        memcpy(buf, s, len - 4);
        memcpy(buf + len - 4, "...", 4);
    }
    return buf;
}

int dbi_quantity_parse(const char *text, const char *dimension, double *si,
                       char *err, size_t errlen)
{
    char q[48];
    char dummy[1];
    if (!err || errlen == 0) {
        err = dummy;
        errlen = sizeof dummy;
    }
    err[0] = '\0';
    const dimension_def *d = find_dimension(dimension);
    if (!d) {
        snprintf(err, errlen, "internal error: unknown dimension '%s'",
                 dimension ? dimension : "(null)");
        return -1;
    }
    if (!text) {
        snprintf(err, errlen, "missing value (expected %s: %s)", d->noun,
                 d->list);
        return -1;
    }
    const char *s = text;
    while (is_blank(*s))
        s++;
    size_t end = strlen(s);
    while (end > 0 && (is_blank(s[end - 1]) || s[end - 1] == '\r' ||
                       s[end - 1] == '\n'))
        end--;
    if (end == 0) {
        snprintf(err, errlen, "empty value (expected %s: %s)", d->noun,
                 d->list);
        return -1;
    }
    if (end >= 256) {
        snprintf(err, errlen, "'%s' is too long to be a number (expected %s)",
                 quote(s, q, sizeof q), d->noun);
        return -1;
    }
    char buf[256];
    memcpy(buf, s, end);
    buf[end] = '\0';

    size_t nlen = scan_decimal(buf);
    if (nlen == 0) {
        const char *p = buf;
        if (*p == '+' || *p == '-')
            p++;
        if (strncmp(p, "nan", 3) == 0 || strncmp(p, "NaN", 3) == 0 ||
            strncmp(p, "NAN", 3) == 0 || strncmp(p, "inf", 3) == 0 ||
            strncmp(p, "Inf", 3) == 0 || strncmp(p, "INF", 3) == 0)
            snprintf(err, errlen,
                     "'%s': NaN and infinity are not allowed (expected a "
                     "finite number)",
                     quote(buf, q, sizeof q));
        else
            snprintf(err, errlen,
                     "'%s' is not a number (expected %s, e.g. 0.5 or 2.5e3, "
                     "with unit: %s)",
                     quote(buf, q, sizeof q), d->noun, d->list);
        return -1;
    }
    char num[256];
    memcpy(num, buf, nlen);
    num[nlen] = '\0';
    errno = 0;
    char *stop = NULL;
    double x = strtod(num, &stop);
    if (stop != num + nlen) {
        snprintf(err, errlen, "'%s' is not a number", quote(buf, q, sizeof q));
        return -1;
    }
    if (errno == ERANGE || !isfinite(x)) {
        snprintf(err, errlen,
                 "'%s' is out of the range of a double (about 1e-308 to "
                 "1e308 in magnitude)",
                 quote(num, q, sizeof q));
        return -1;
    }

    const char *u = buf + nlen;
    while (is_blank(*u))
        u++;
    if (*u == '\0') {
        *si = x; /* bare number: SI */
        return 0;
    }
    for (const unit_def *k = d->units; k->name; k++) {
        if (strcmp(u, k->name) == 0) {
            double v = x * k->mul / k->div;
            if (!isfinite(v)) {
                snprintf(err, errlen, "'%s' overflows a double in SI units",
                         quote(buf, q, sizeof q));
                return -1;
            }
            *si = v;
            return 0;
        }
    }
    if (d->units[0].name == NULL)
        snprintf(err, errlen, "'%s': no unit allowed for %s (%s)",
                 quote(buf, q, sizeof q), d->noun, d->list);
    else
        snprintf(err, errlen, "unknown unit '%s' (allowed for %s: %s)",
                 quote(u, q, sizeof q), d->noun, d->list);
    return -1;
}

int drawbar_quantity_parse(const char *text, const char *dimension, double *si,
                           drawbar_error *err)
{
    char msg[512];
    double v;
    if (si == NULL)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "no place for the value");
    if (dbi_quantity_parse(text, dimension, &v, msg, sizeof msg) != 0)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, text, "%s",
                             msg);
    *si = v;
    return DRAWBAR_OK;
}

/* "0.3W", "0.3 W", "0.3*W": a fraction of the weight; else a force. */
int drawbar_pull_parse(const char *text, double W, double *F,
                       drawbar_error *err)
{
    char msg[512];
    if (text == NULL || F == NULL)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, NULL,
                             "missing value (expected a force: %s, or a "
                             "fraction of the weight such as 0.3W)",
                             drawbar_units_for("force"));
    size_t len = strlen(text);
    while (len > 0 && isspace((unsigned char)text[len - 1]))
        len--;
    if (len > 1 && text[len - 1] == 'W') {
        char buf[128];
        size_t m = len - 1;
        while (m > 0 && (isspace((unsigned char)text[m - 1]) || text[m - 1] == '*'))
            m--;
        if (m > 0 && m < sizeof buf) {
            memcpy(buf, text, m);
            buf[m] = '\0';
            /* the same number syntax as everywhere (no hex, NaN, Inf), and
             * a product that stays finite ("2e307W" would overflow) */
            double x;
            if (dbi_quantity_parse(buf, "none", &x, NULL, 0) == 0 &&
                isfinite(x * W)) {
                *F = x * W;
                return DRAWBAR_OK;
            }
        }
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, text,
                             "'%s' is not a fraction of the weight such as 0.3W",
                             text);
    }
    double v;
    if (dbi_quantity_parse(text, "force", &v, msg, sizeof msg) != 0)
        return dbi_error_set(err, DRAWBAR_EINVAL, NULL, 0, NULL, text, "%s",
                             msg);
    *F = v;
    return DRAWBAR_OK;
}
