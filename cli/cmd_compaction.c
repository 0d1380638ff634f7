/*
 * cmd_compaction.c -- "drawbar compaction": the vertical stress below one
 * wheel of each axle at its static load, per depth, and the compaction
 * risk against the soil's precompression stress of each depth's horizon
 * as the compaction tools (Terranimo, SoilFlex) present it (doc/model.md
 * section 16, (S.9): drawbar_axle_compaction_profile for the stresses,
 * drawbar_compaction_risk against the drawbar_soil_strength).
 *
 * The pressures are those of the advice's stress (drawbar_axle_contact_input):
 * the tyre's given pressure, else its operating pressure, else the
 * recommended one; the recommended pressure from the tyre table
 * (--tyre-table-front/--tyre-table-rear, or the tractor file's [ballast]
 * tyre_table_front/tyre_table_rear) or the ETRTO rule of drawbar ballast.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "numfmt.h"
#include "output.h"
#include "plot.h"
#include "plot_compaction.h"

static const char compaction_usage[] =
    "Usage: drawbar compaction [--tractor NAME|FILE] [options]\n"
    "\n"
    "The vertical soil stress below the centre of one wheel of each axle at\n"
    "its static load, per depth: Keller's (2005) contact area and contact\n"
    "stress from the wheel load and the inflation pressure, propagated by\n"
    "Soehne/Froehlich (doc/model.md section 16).  With the soil's\n"
    "precompression stress S, the compaction risk per depth: risk = stress /\n"
    "S, above 1 (marked *) the stress exceeds the soil's strength.\n"
    "\n"
    "Options:\n"
    "%s"
    "  --depths LIST           depths: a list (0.1,0.3,0.5; units as 30cm) or\n"
    "                          FROM:TO:STEP (0.2:1.0:0.1); default 0.2:0.8:0.1\n"
    "                          (the range the compaction tools show)\n"
    "  --concentration V       Soehne's concentration factor, (1, 20]\n"
    "                          (default 4.5; 3 wet .. 6 dry soil)\n"
    "  --soil-strength LIST    the soil's strength per horizon, from the\n"
    "                          surface down: BOTTOM:S or BOTTOM:CLASS:D:W\n"
    "                          (estimated as below), ',' between horizons,\n"
    "                          the last without BOTTOM: reaching down, e.g.\n"
    "                          0.3m:40kPa,fine:1.5g/cm3:20%%; a depth on a\n"
    "                          boundary is the upper horizon's; the risk per\n"
    "                          depth = stress / that depth's strength\n"
    "                          (default: the tractor file's [ballast]\n"
    "                          soil_strength, else its max_subsoil_stress,\n"
    "                          else no risk)\n"
    "  --precompression-stress S  one strength at every depth (80kPa,\n"
    "                          0.8bar): the risk = stress / S per depth and\n"
    "                          axle; not with --soil-strength\n"
    "  --texture-eu CLASS      instead of S, estimate it (Saffih-Hdadi et al.\n"
    "                          2009): the texture class coarse, medium,\n"
    "                          'medium fine', fine, 'very fine' (European /\n"
    "                          FAO classes), with --bulk-density and\n"
    "                          --water-content\n"
    "  --clay P --sand P       the class from the clay (< 2 um) and sand\n"
    "                          (> 50 um) contents (25%%, 0.25), instead of\n"
    "                          --texture-eu\n"
    "  --bulk-density D        dry bulk density of the estimate (1.45g/cm3,\n"
    "                          1450kg/m3, 1.45Mg/m3; 1.10 .. 1.70 g/cm3)\n"
    "  --water-content W       gravimetric water content of the estimate\n"
    "                          (22%%, 0.22; 5 .. 40 %%)\n"
    "  --tyre-table-front T    load/inflation table of ONE front tyre,\n"
    "                          PRESSURE:LOAD pairs (0.8bar:3150kg,1.2bar:3900kg)\n"
    "                          for the recommended pressure (default: [ballast]\n"
    "                          tyre_table_front, else the ETRTO rule of\n"
    "                          'drawbar ballast', an assumption)\n"
    "  --tyre-table-rear T     the same for one rear tyre\n"
    "  --format text|csv       the report, or one CSV row per depth (default\n"
    "                          text)\n"
    "  --plot FILE             stress against depth, depth pointing down\n"
    "                          (.svg, .png, .pdf)\n"
    "  --help                  show this help\n"
    "\n"
    "The inflation pressure of each axle: tyre_pressure_front/rear when given\n"
    "(--set tyre_pressure_front=0.9bar), else the operating pressure, else\n"
    "the recommended one (the least that carries the wheel load), as the\n"
    "subsoil stress of 'drawbar ballast'.  The soil preset does not enter.\n"
    "\n"
    "The estimated strength of --texture-eu is one value, applied at every\n"
    "depth as S is (for a topsoil and a subsoil give --soil-strength):\n"
    "the relation was fitted on surface layers (doc/model.md (S.10)-(S.15)),\n"
    "so below them it is an extrapolation.\n"
    "\n"
    "Exit status: 0 ok, 2 bad input (also a tyre table that cannot carry the\n"
    "wheel load), 5 output cannot be written.\n";

/* Where the strength came from: none, --precompression-stress, the
 * estimate, [ballast] max_subsoil_stress, --soil-strength, [ballast]
 * soil_strength. */
enum pc_source { PC_NONE, PC_GIVEN, PC_ESTIMATE, PC_FILE, PC_LIST,
                 PC_FILE_LIST };

typedef struct {
    cli_args a;
    cli_setup setup;
    cli_common shared; /* --format, --plot */
    const char *depths_arg, *conc_arg, *pc_arg, *table_arg[2], *hz_arg;
    double z[CLI_MAX_DEPTHS];
    int nz;
    double v;           /* Soehne's factor */
    drawbar_soil_strength strength; /* per horizon (n 0: not known) */
    double S[CLI_MAX_DEPTHS]; /* the strength at each depth, Pa */
    cli_strength est;   /* --texture-eu ... : the strength estimated */
    int pc_from;        /* where the strength came from: enum pc_source */
    drawbar_tyre_load_table table[2];
    drawbar_contact_input in[2]; /* each axle's contact input as used */
    drawbar_contact c[2];
    double sigma[2][CLI_MAX_DEPTHS], ratio[2][CLI_MAX_DEPTHS];
} compaction_run;

static const cli_opt compaction_opts[] = {
    CLI_VALUE("--tyre-table-front", compaction_run, table_arg[0]),
    CLI_VALUE("--tyre-table-rear", compaction_run, table_arg[1]),
    CLI_VALUE("--depths", compaction_run, depths_arg),
    CLI_VALUE("--concentration", compaction_run, conc_arg),
    CLI_VALUE("--precompression-stress", compaction_run, pc_arg),
    CLI_VALUE("--soil-strength", compaction_run, hz_arg),
    CLI_VALUE("--texture-eu", compaction_run, est.texture_arg),
    CLI_VALUE("--clay", compaction_run, est.clay_arg),
    CLI_VALUE("--sand", compaction_run, est.sand_arg),
    CLI_VALUE("--bulk-density", compaction_run, est.rho_arg),
    CLI_VALUE("--water-content", compaction_run, est.w_arg),
};

/* --format text|csv, --plot, --depths, --concentration,
 * --precompression-stress: -1, else the exit status. */
static int check_compaction_args(void *state)
{
    compaction_run *R = state;
    int st = cli_shared_check(&R->a, &R->shared,
                              (1u << CLI_FORMAT_TEXT) | (1u << CLI_FORMAT_CSV),
                              0);
    if (st >= 0
        || (st = cli_depths_option(&R->a, R->depths_arg, R->z, &R->nz)) >= 0)
        return st;
    drawbar_stress_limit lim;
    drawbar_stress_limit_default(&lim);
    R->v = lim.v;
    if (R->conc_arg) {
        char *end;
        double v = strtod(R->conc_arg, &end);
        if (end == R->conc_arg || *end || !(v > 1.0 && v <= 20.0))
            return cli_usage_error(&R->a, "--concentration: '%s' is not a "
                                   "number in (1, 20] (3 wet .. 6 dry soil)",
                                   R->conc_arg);
        R->v = v;
    }
    drawbar_soil_strength_init(&R->strength);
    R->pc_from = PC_NONE;
    if (R->hz_arg && R->pc_arg)
        return cli_usage_error(&R->a, "--soil-strength and "
                               "--precompression-stress: give the strength "
                               "per horizon or one strength at every depth, "
                               "not both");
    if ((st = cli_strength_option(&R->a, &R->est,
                                  R->pc_arg   ? "--precompression-stress"
                                  : R->hz_arg ? "--soil-strength"
                                              : NULL)) >= 0)
        return st;
    /* the shorthands: one horizon reaching down */
    if (R->est.given) {
        R->pc_from = PC_ESTIMATE;
        return drawbar_soil_strength_add_estimate(&R->strength, 0.0,
                                                  R->est.cls, R->est.rho_d,
                                                  R->est.w, NULL)
                   ? CLI_EXIT_INTERNAL /* checked by cli_strength_option */
                   : -1;
    }
    if (R->pc_arg) {
        double S = 0.0;
        R->pc_from = PC_GIVEN;
        if ((st = cli_positive_option(&R->a, "--precompression-stress",
                                      R->pc_arg, "pressure", &S)) >= 0)
            return st;
        drawbar_error e = DRAWBAR_ERROR_INIT;
        if (drawbar_soil_strength_add(&R->strength, 0.0, S, &e))
            return cli_usage_error(&R->a, "--precompression-stress: %s",
                                   e.message);
        return -1;
    }
    if (R->hz_arg) {
        R->pc_from = PC_LIST;
        return cli_soil_strength_option(&R->a, R->hz_arg, &R->strength);
    }
    return -1;
}

/* The tyre tables: the tractor file's [ballast] ones, then the options;
 * without a strength option the file's [ballast] soil_strength, else its
 * max_subsoil_stress as the strength. */
static int compaction_tables(void *state)
{
    compaction_run *R = state;
    const drawbar_ballast_file *fb = &R->setup.ballast;
    if (R->pc_from == PC_NONE && R->setup.has_ballast
        && fb->has_soil_strength) {
        R->strength = fb->soil_strength;
        R->pc_from = PC_FILE_LIST;
    } else if (R->pc_from == PC_NONE && R->setup.has_ballast
               && fb->has_max_subsoil_stress
               && fb->max_subsoil_stress > 0.0) {
        drawbar_soil_strength_add(&R->strength, 0.0, fb->max_subsoil_stress,
                                  NULL);
        R->pc_from = PC_FILE;
    }
    drawbar_ballast_options bo;
    drawbar_tyre_pressure_options po;
    drawbar_ballast_file_options(R->setup.has_ballast ? &R->setup.ballast
                                                      : NULL, &bo, &po);
    for (int k = 0; k < 2; k++) {
        drawbar_error e = DRAWBAR_ERROR_INIT;
        R->table[k] = po.table[k];
        if (R->table_arg[k]
            && drawbar_tyre_table_parse(R->table_arg[k], &R->table[k], &e))
            return cli_usage_error(&R->a, "%s: %s", compaction_opts[k].name,
                                   e.message);
    }
    return -1;
}

/* The message of a tyre table that cannot carry axle k's wheel load. */
static int overloaded(const compaction_run *R, int k)
{
    const drawbar_tyre_load_table *tb = &R->table[k];
    const char *what = R->table_arg[k]
                           ? (k ? "--tyre-table-rear" : "--tyre-table-front")
                           : (k ? "tyre_table_rear" : "tyre_table_front");
    cli_error_msg("%s: one %s tyre carries at most %.0f kg (at %.2f bar), its "
                  "static wheel load is %.0f kg: the tyre is overloaded", what,
                  k ? "rear" : "front", tb->load[tb->npoints - 1] / DRAWBAR_G,
                  tb->pressure[tb->npoints - 1] * 1e-5,
                  R->in[k].F / DRAWBAR_G);
    return CLI_EXIT_USAGE;
}

/* The name of the strength's source in messages. */
static const char *strength_name(const compaction_run *R)
{
    return R->pc_from == PC_LIST ? "--soil-strength"
           : R->pc_from == PC_FILE_LIST
               ? "soil_strength ([ballast] of the tractor file)"
               : "the strength";
}

/* Each axle's profile (the stresses) and Keller contact, then the risk
 * against each depth's strength (drawbar_compaction_risk): -1, else the
 * exit status. */
static int compaction_compute(void *state)
{
    compaction_run *R = state;
    const drawbar_tractor *t = &R->setup.tractor;
    for (int i = 0; i < R->nz; i++) { /* every depth inside the horizons */
        drawbar_error e = DRAWBAR_ERROR_INIT;
        R->S[i] = NAN;
        if (R->strength.n > 0
            && drawbar_soil_strength_at(&R->strength, R->z[i], &R->S[i], &e))
            return cli_usage_error(&R->a, "%s: %s", strength_name(R),
                                   e.message + (strncmp(e.message, "z: ", 3)
                                                    ? 0 : 3));
    }
    for (int k = 0; k < 2; k++) {
        drawbar_error e = DRAWBAR_ERROR_INIT;
        int rc = drawbar_axle_compaction_profile(
            t, NULL, k, &R->table[k], 0.0, R->v, 0.0, R->z, R->nz,
            R->sigma[k], R->ratio[k], &R->in[k], &e);
        if (rc == DRAWBAR_OK || rc == DRAWBAR_ERANGE) {
            int rr = drawbar_compaction_risk(&R->strength, R->z, R->sigma[k],
                                             R->nz, R->ratio[k], &e);
            rc = rr ? rr : rc;
        }
        if (rc == DRAWBAR_ERANGE && R->table[k].npoints > 0)
            return overloaded(R, k);
        if (rc == DRAWBAR_OK)
            rc = drawbar_contact_keller(&R->in[k], &R->c[k], &e);
        if (rc != DRAWBAR_OK)
            return cli_status_exit_e(rc, k ? "compaction: rear axle"
                                           : "compaction: front axle", &e);
    }
    return -1;
}

/* Where axle k's inflation pressure came from (drawbar_axle_pressure_source,
 * with the key of a given one). */
static const char *pressure_source(const drawbar_tractor *t, int k)
{
    switch (drawbar_axle_pressure_source(t, k, 0.0)) {
    case DRAWBAR_PRESSURE_TYRE:
        return k ? "given, tyre_pressure_rear" : "given, tyre_pressure_front";
    case DRAWBAR_PRESSURE_RECOMMENDED:
        return "recommended: no pressure given";
    default:
        return drawbar_pressure_source_name(
            drawbar_axle_pressure_source(t, k, 0.0));
    }
}

/* The header lines of axle k: load, pressures, Keller's contact. */
static void axle_header(const compaction_run *R, int k)
{
    const drawbar_contact_input *in = &R->in[k];
    const drawbar_contact *c = &R->c[k];
    printf("  %s wheel: load %.0f kg (%.2f kN), inflation %.2f bar (%s), "
           "recommended %.2f bar (%s)\n", k ? "rear " : "front",
           in->F / DRAWBAR_G, in->F * 1e-3, in->p_i * 1e-5,
           pressure_source(&R->setup.tractor, k), in->p_r * 1e-5,
           R->table[k].npoints > 0 ? "tyre table"
                                   : "ETRTO rule, assumed: no tyre table");
    printf("               Keller contact: length %.3f m, width %.3f m, "
           "area %.3f m^2, sigma_max %.1f kPa (tyre b %.3f m, d %.3f m)\n",
           c->L, c->w, c->area, c->sigma_max * 1e-3, in->b, in->d);
}

/* One risk cell: the ratio, '*' above 1 (padded unless last). */
static void risk_cell(double ratio, int last)
{
    printf("  %6.2f%s", ratio, ratio > 1.0 ? " *" : last ? "" : "  ");
}

/* The strength's line: its value and where it came from; per horizon
 * the horizons. */
static void strength_line(const compaction_run *R)
{
    char src[256];
    if (R->pc_from == PC_LIST || R->pc_from == PC_FILE_LIST) {
        char hz[1024];
        cli_horizons_text(&R->strength, hz, sizeof hz);
        printf("  soil strength per horizon (%s): %s\n",
               R->pc_from == PC_LIST ? "--soil-strength"
                                     : "the tractor file's [ballast] "
                                       "soil_strength", hz);
        return;
    }
    switch (R->pc_from) {
    case PC_ESTIMATE:
        cli_strength_source(&R->est, src, sizeof src);
        break;
    case PC_FILE:
        snprintf(src, sizeof src, "the tractor file's [ballast] "
                 "max_subsoil_stress");
        break;
    default:
        snprintf(src, sizeof src, "given, --precompression-stress");
    }
    printf("  soil strength: precompression stress %.1f kPa (%s), the same at "
           "every depth%s\n", R->strength.h[0].sigma_pc * 1e-3, src,
           R->pc_from == PC_ESTIMATE ? ": below the surface layer an "
                                       "extrapolation" : "");
}

static void compaction_text(const compaction_run *R)
{
    int risk = R->strength.n > 0;
    int per = R->pc_from == PC_LIST || R->pc_from == PC_FILE_LIST;
    printf("drawbar compaction: tractor %s, one wheel of each axle at its "
           "static load\n\n", R->setup.tractor_arg);
    for (int k = 0; k < 2; k++)
        axle_header(R, k);
    if (risk)
        strength_line(R);
    printf("\n  %8s  %11s  %11s%s%s\n", "depth", "sigma_front", "sigma_rear",
           risk ? "  risk_f    risk_r" : "", per ? "    strength" : "");
    for (int i = 0; i < R->nz; i++) {
        printf("  %6.3f m  %7.1f kPa  %7.1f kPa", R->z[i],
               R->sigma[0][i] * 1e-3, R->sigma[1][i] * 1e-3);
        if (risk) {
            risk_cell(R->ratio[0][i], 0);
            risk_cell(R->ratio[1][i], !per);
        }
        if (per)
            printf("  %6.1f kPa", R->S[i] * 1e-3);
        printf("\n");
    }
    printf("  (sigma: vertical stress below the centre of one wheel, Keller "
           "2005 contact, Soehne v = %.2g", R->v);
    if (risk && per)
        printf("; risk = sigma / the strength of the depth's horizon (a depth "
               "on a boundary: the upper one's), *: above 1, the soil at that "
               "depth at risk of compaction");
    else if (risk)
        printf("; risk = sigma / precompression stress %.1f kPa, *: above 1, "
               "the soil at that depth at risk of compaction",
               R->strength.h[0].sigma_pc * 1e-3);
    printf("; doc/model.md section 16, (S.1)-(S.9))\n");
    if (!risk)
        printf("  (give --precompression-stress S, the soil's strength, "
               "--soil-strength per horizon, or --texture-eu, --bulk-density "
               "and --water-content to estimate it, for the risk per "
               "depth)\n");
}

/* One CSV cell: x as %.6g, or empty when not finite; then sep. */
static void csv_cell(double x, char sep)
{
    char buf[CLI_FMT_G_MAX];
    if (isfinite(x))
        cli_fmt_g(buf, x, 6);
    else
        buf[0] = '\0';
    printf("%s%c", buf, sep);
}

/* --format csv: one row per depth; risk and the depth's strength empty
 * without one. */
static void compaction_csv(const compaction_run *R)
{
    printf("z_m,sigma_front_kPa,sigma_rear_kPa,risk_front,risk_rear,"
           "strength_kPa\n");
    for (int i = 0; i < R->nz; i++) {
        csv_cell(R->z[i], ',');
        csv_cell(R->sigma[0][i] * 1e-3, ',');
        csv_cell(R->sigma[1][i] * 1e-3, ',');
        csv_cell(R->ratio[0][i], ',');
        csv_cell(R->ratio[1][i], ',');
        csv_cell(R->S[i] * 1e-3, '\n');
    }
}

/* --plot: the two profiles and the strength per horizon (a step line). */
static int compaction_plot(const compaction_run *R)
{
    char name[256], title[384], lbl[2][96], err[512];
    cli_plot_escape(name, sizeof name, R->setup.tractor_arg);
    snprintf(title, sizeof title, "soil stress: tractor %s, Soehne v = %.2g", name, R->v);
    for (int k = 0; k < 2; k++)
        snprintf(lbl[k], sizeof lbl[k], "%s wheel, %.0f kg, %.2f bar",
                 k ? "rear" : "front", R->in[k].F / DRAWBAR_G,
                 R->in[k].p_i * 1e-5);
    const double *const sigma[2] = {R->sigma[0], R->sigma[1]};
    const char *const labels[2] = {lbl[0], lbl[1]};
    fflush(stdout);
    if (cli_plot_compaction(R->shared.plot, R->z, R->nz, sigma, labels,
                            &R->strength, title, err, sizeof err) != 0) {
        cli_error_msg("%s", err);
        return CLI_EXIT_WRITE;
    }
    return CLI_EXIT_OK;
}

static int compaction_report(void *state)
{
    const compaction_run *R = state;
    if (R->shared.fmt == CLI_FORMAT_CSV)
        compaction_csv(R);
    else
        compaction_text(R);
    return R->shared.plot ? compaction_plot(R) : CLI_EXIT_OK;
}

const cli_command cli_cmd_compaction = {
    "drawbar compaction", sizeof(compaction_run),
    offsetof(compaction_run, setup),
    {compaction_usage, offsetof(compaction_run, shared),
     CLI_O_FORMAT | CLI_O_PLOT, compaction_opts, CLI_NOPTS(compaction_opts)},
    {check_compaction_args, CLI_LOAD_SETUP, compaction_tables,
     compaction_compute},
    compaction_report, NULL};
