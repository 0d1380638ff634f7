/*
 * cmd_ballast.c -- "drawbar ballast": the farmer's question.  At a given
 * pull, what is the current static split worth, which split is optimal on
 * the full model, and how many kilograms at the front weight carrier or at
 * the rear wheels turn the one into the other (drawbar_ballast_advice).
 *
 * Ballast positions come from the [ballast] section of a tractor file
 *   [ballast]
 *   front_carrier = 1.0 m   ; ahead of the front axle (default 1.0 m)
 *   rear_ballast = 0 m      ; behind the rear axle (default 0: wheel weights)
 *   max_mass = 10000 kg     ; optional cap on the total mass
 *   min_front_share = 20 %  ; optional steering limit (default 20 %)
 *   tyre_table_front = 0.8bar:3150kg, 1.2bar:3900kg, 1.6bar:4500kg
 *   tyre_table_rear = ...   ; optional load/inflation tables (one tyre)
 *   max_subsoil_stress = 80 kPa ; optional limit (--max-subsoil-stress)
 *   soil_strength = 0.3m:40kPa, 90kPa ; or the strength per horizon
 *                           ; (--soil-strength): the limit at its depth
 *   profile = true          ; optional: the compaction profile (--profile)
 * and may be overridden by the options of the same names.
 *
 * --profile adds the compaction risk per depth of each option
 * (drawbar_axle_compaction_profile, as the web page shows it).
 *
 * After the ballast advice comes the tyre-pressure advice
 * (drawbar_tyre_pressure_advice): per axle the inflation pressure, within
 * the range the tyres allow for their static load, that gives the best
 * eta_T at the pull with the flexible tyre.  The range is the tyre
 * table's, or without one the ETRTO scaling with the assumption stated in
 * drawbar.h and in the help text.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd_study.h"
#include "commands.h"
#include "output.h"
#include "plot_tradeoff.h"

enum { TRADE_N = 11 }; /* options of each kind on the trade-off figure */

static const char ballast_usage[] =
    "Usage: drawbar ballast [--tractor NAME|FILE] [--soil NAME|FILE]\n"
    "                       --pull FORCE|FRACTIONW [options]\n"
    "\n"
    "At the given drawbar pull: the current static weight split, the optimal\n"
    "one on the full model, efficiency and slips at each, and how much\n"
    "ballast at the front weight carrier or at the rear turns the current\n"
    "split into the optimum (the optimum of the ballasted, heavier tractor),\n"
    "or the best reachable one under a mass cap or the steering limit.  The\n"
    "pull is held in newtons while ballast is added.\n"
    "\n"
    "Options:\n"
    "%s"
    "  --pull F                drawbar pull (27.5kN, 0.3W of the current weight)\n"
    "  --front-carrier D       front weight carrier, distance ahead of the front\n"
    "                          axle (default: the tractor file's [ballast]\n"
    "                          front_carrier, else 1.0 m; 0 .. 10 m)\n"
    "  --rear-ballast D        rear ballast, distance behind the rear axle\n"
    "                          (default: [ballast] rear_ballast, else 0 m;\n"
    "                          0 .. 10 m)\n"
    "  --max-mass M            cap on the total static mass (12t, 12000kg)\n"
    "  --min-front-share X     smallest front-axle share of the static weight\n"
    "                          for steering (default 20%%)\n"
    "  --tyre-pressure on|off  the tyre-pressure advice after the ballast\n"
    "                          advice (default on; Wong-Reece wheel only)\n"
    "  --tyre-table-front T    load/inflation table of ONE front tyre from the\n"
    "                          maker's data book: PRESSURE:LOAD pairs, e.g.\n"
    "                          0.8bar:3150kg,1.2bar:3900kg,1.6bar:4500kg\n"
    "                          (default: [ballast] tyre_table_front)\n"
    "  --tyre-table-rear T     the same for one rear tyre\n"
    "  --stress-depth Z        depth of the subsoil stress column (default\n"
    "                          0.5 m; doc/model.md section 16)\n"
    "  --concentration V       Soehne's concentration factor (default 4.5, the\n"
    "                          middle of the 3 (wet) .. 6 (dry) range)\n"
    "  --max-subsoil-stress S  a limit on the subsoil stress below each wheel\n"
    "                          (e.g. the soil's precompression stress, 80kPa):\n"
    "                          the advised ballast and pressures are the best\n"
    "                          eta_T among those within it; risk = stress / S\n"
    "  --soil-strength LIST    instead of S, the soil's strength per horizon\n"
    "                          (as 'drawbar compaction --soil-strength', e.g.\n"
    "                          0.3m:40kPa,fine:1.5g/cm3:20%%): the limit S is\n"
    "                          the strength at --stress-depth, --profile's risk\n"
    "                          each depth's own (default: [ballast]\n"
    "                          soil_strength of the tractor file)\n"
    "  --texture-eu CLASS      instead of S, estimate the soil's strength\n"
    "                          (precompression stress, Saffih-Hdadi et al.\n"
    "                          2009, a surface-layer relation) as S: the\n"
    "                          class coarse, medium, 'medium fine', fine,\n"
    "                          'very fine' (European / FAO), with\n"
    "                          --bulk-density and --water-content\n"
    "  --clay P --sand P       the class from clay and sand (25%%, 0.25)\n"
    "  --bulk-density D        dry bulk density of the estimate (1.45g/cm3,\n"
    "                          1450kg/m3; 1.10 .. 1.70 g/cm3)\n"
    "  --water-content W       gravimetric water content of the estimate\n"
    "                          (22%%, 0.22; 5 .. 40 %%)\n"
    "  --working-width W       working width for L/ha: each option's fuel per\n"
    "                          hectare in the gear with the least (the engine\n"
    "                          and gearbox of the tractor preset or file, as\n"
    "                          'drawbar field')\n"
    "  --engine FILE           engine, gearbox and fuel from FILE\n"
    "  --speed V               required travel speed (8km/h) for the fuel:\n"
    "                          the engine speed follows in each gear (default:\n"
    "                          full throttle)\n"
    "  --profile               after the stress parts, the compaction risk per\n"
    "                          depth (as 'drawbar compaction'): the stress below\n"
    "                          one front and one rear wheel of the current\n"
    "                          tractor, the advised pressures and the advised\n"
    "                          ballast, * above --max-subsoil-stress (the soil\n"
    "                          strength), and down to which depth each wheel is\n"
    "                          at risk (text only)\n"
    "  --depths LIST           depths of --profile: a list (0.1,0.3,0.5; units\n"
    "                          as 30cm) or FROM:TO:STEP; default 0.2:0.8:0.1\n"
    "  --format text|csv       the report, or one CSV row per option (default\n"
    "                          text)\n"
    "  --plot FILE             the trade-off: eta_T against the subsoil stress\n"
    "                          over ballast and pressure (.svg, .png, .pdf)\n"
    "  --help                  show this help\n"
    "\n"
    "Tyre pressure: for each axle the inflation pressure, within the range the\n"
    "tyres allow for their static load, with the best eta_T at the pull: the\n"
    "flexible tyre (a tyre below Bekker's critical ground pressure deflects\n"
    "and rolls as a larger equivalent rigid wheel, with flexing losses)\n"
    "swept over both ranges.  The range: from the tyre table (the least\n"
    "pressure whose load carries the wheel load, up to the table's largest\n"
    "pressure), or without one from the ETRTO load/inflation scaling\n"
    "L ~ p^0.8, p_min = 1.6 bar (V0 / L_ref)^1.25 up to 2.4 bar, with the\n"
    "ASSUMPTION that the tyres carry L_ref = 1.5 times the static wheel load\n"
    "of the tractor as given at 1.6 bar (0.96 bar at its own load).  Give\n"
    "the maker's table when you have it.\n"
    "\n"
    "Exit status: 0 ok, 2 bad input (also a tyre table that cannot carry the\n"
    "wheel load), 3 no equilibrium at any split, 4 the solver did not\n"
    "converge.\n";

/* The stress columns of one option: sigma per axle (kPa), the risk
 * (largest / limit) and '*' over the limit. */
static void stress_cols(const double sigma[2], double limit)
{
    for (int k = 0; k < 2; k++)
        if (isfinite(sigma[k]))
            printf("  %5.1f kPa", sigma[k] * 1e-3);
        else
            printf("  %9s", "-");
    double m = fmax(sigma[0], sigma[1]);
    if (limit > 0.0 && isfinite(m))
        printf("  %5.2f%s", m / limit, m > limit ? " *" : "");
}

/* f's fuel per hectare into text ("-": no gear can do the job). */
static void fuel_text(const drawbar_field_point *f, char *text, size_t n)
{
    if (f->gear >= 0 && isfinite(f->fuel_per_area))
        snprintf(text, n, "%.2f", f->fuel_per_area * L_PER_HA_FROM_SI);
    else
        snprintf(text, n, "-");
}

/* One option's row; f its best-fuel point, NULL: no fuel column. */
static void row(const char *what, const drawbar_tractor *t, int status,
                const drawbar_point *p, const double sigma[2], double limit,
                const drawbar_field_point *f)
{
    printf("  %-24s %7.0f kg  %6.1f %%  %6.3f", what, t->W / DRAWBAR_G,
           100.0 * (1.0 - t->K_M), t->K_M);
    if (status == DRAWBAR_OK)
        printf("  %6.2f %%  %6.2f %%  %6.2f %%", 100.0 * p->s_f,
               100.0 * p->s_r, 100.0 * p->eta_T);
    else
        printf("  %-28s", status == DRAWBAR_ENOEQUIL ? "no equilibrium"
                                                     : drawbar_strerror(status));
    if (f) {
        char ft[32];
        fuel_text(f, ft, sizeof ft);
        printf("  %9s", ft);
    }
    stress_cols(sigma, limit);
    printf("\n");
}

static void advise(const char *where, const char *pos,
                   const drawbar_ballast_move *mv, const drawbar_ballast_result *r,
                   const drawbar_ballast_options *o)
{
    const drawbar_tractor *t = &mv->tractor;
    printf("\n%s (%s):\n", where, pos);
    /* a move that lowers eta_T at this pull is said so first (as the web
     * page says it): the advice is the optimum split, not the best eta_T */
    double gain = mv->status == DRAWBAR_OK && r->current_status == DRAWBAR_OK
                      ? 100.0 * (mv->point.eta_T - r->current.eta_T) : 0.0;
    int loss = gain < 0.0 || (gain > 0.0 && gain < 0.005);
    const char *lead = !loss ? ""
                       : gain > -0.005 ? "no gain at this pull: "
                                       : "not worth it at this pull: ";
    if (mv->limited == 0 && loss)
        printf("  %sadding %.0f kg would give the optimum split at the new "
               "weight, K_M %.3f (front share %.1f %%), but:\n", lead,
               mv->mass, t->K_M, 100.0 * (1.0 - t->K_M));
    else if (mv->limited == 0)
        printf("  add %.0f kg: K_M becomes %.3f (front share %.1f %%), the "
               "optimum split at the new weight\n",
               mv->mass, t->K_M, 100.0 * (1.0 - t->K_M));
    else if (mv->limited == 1)
        printf("  %sthe optimum needs more than the total mass cap of %.0f kg "
               "allows; the best reachable split takes all of it, %.0f kg: "
               "K_M %.3f (front share %.1f %%; the optimum at that weight "
               "would be %.3f)\n", lead,
               o->max_mass, mv->mass, t->K_M, 100.0 * (1.0 - t->K_M),
               mv->K_M_target);
    else if (mv->limited == 2)
        printf("  %sthe steering limit (front share >= %.0f %%) caps the "
               "split: the best reachable is %.0f kg: K_M %.3f (front share "
               "%.1f %%)\n", lead, 100.0 * o->min_front_share, mv->mass, t->K_M,
               100.0 * (1.0 - t->K_M));
    else if (mv->limited == 4)
        printf("  %swith more than %.0f kg here the tractor has no equilibrium "
               "at this pull (at any split): the best reachable split takes "
               "%.0f kg: K_M %.3f (front share %.1f %%)\n", lead,
               mv->mass, mv->mass, t->K_M, 100.0 * (1.0 - t->K_M));
    else
        printf("  %sthe traction optimum, %.0f kg, is rejected by the subsoil "
               "stress limit of %.1f kPa: the most ballast within it is %.0f "
               "kg: K_M %.3f (front share %.1f %%)\n", lead,
               mv->unconstrained_mass,
               o->stress.sigma_max * 1e-3, mv->mass, t->K_M,
               100.0 * (1.0 - t->K_M));
    if (!mv->within_limit)
        printf("  no ballast here keeps the subsoil stress within %.1f kPa: "
               "%.1f / %.1f kPa below the front / rear wheels (the advice "
               "ignores the limit)\n", o->stress.sigma_max * 1e-3,
               mv->sigma[0] * 1e-3, mv->sigma[1] * 1e-3);
    if (mv->status == DRAWBAR_OK && r->current_status == DRAWBAR_OK) {
        double d = 100.0 * (mv->point.eta_T - r->current.eta_T);
        printf("  eta_T %.2f %% -> %.2f %% (%+.2f points), slip s_r %.2f %% -> "
               "%.2f %%\n", 100.0 * r->current.eta_T, 100.0 * mv->point.eta_T,
               d, 100.0 * r->current.s_r, 100.0 * mv->point.s_r);
        if (d < 0.0)
            printf("  at this pull the extra weight costs more in motion "
                   "losses than the better split gains\n");
    } else if (mv->status == DRAWBAR_OK) {
        printf("  eta_T %.2f %% (the current tractor has no equilibrium at "
               "this pull)\n", 100.0 * mv->point.eta_T);
    }
    if (mv->best_status == DRAWBAR_OK && fabs(mv->best_mass - mv->mass) > 0.5)
        printf("  the highest eta_T along this path is with %.0f kg: eta_T "
               "%.2f %%, K_M %.3f\n", mv->best_mass,
               100.0 * mv->best_point.eta_T, mv->best_tractor.K_M);
}

/* The tyre-pressure section of the report. */
static void pressure_report(const drawbar_tyre_pressure_result *pr,
                            const drawbar_tyre_pressure_options *po,
                            const char *fuel_line)
{
    printf("\nTyre pressure (flexible tyre, at this pull):\n");
    printf("  %-12s %10s  %15s  %9s  %9s  %9s  %9s\n", "", "wheel load",
           "allowed", "current", "advised", "critical", "eta_T");
    for (int k = 0; k < 2; k++) {
        const drawbar_tyre_pressure_axle *ax = &pr->axle[k];
        char cur[32], eta[32];
        if (ax->p_current > 0.0)
            snprintf(cur, sizeof cur, "%.2f bar", ax->p_current * 1e-5);
        else
            snprintf(cur, sizeof cur, "rigid");
        if (ax->alone_status == DRAWBAR_OK)
            snprintf(eta, sizeof eta, "%.2f %%", 100.0 * ax->alone.eta_T);
        else
            snprintf(eta, sizeof eta, "-");
        printf("  %-12s %7.0f kg  %4.2f..%4.2f bar  %9s  %5.2f bar  %5.2f bar"
               "  %9s\n", k ? "rear tyres" : "front tyres",
               ax->V0 / DRAWBAR_G, ax->p_min * 1e-5, ax->p_max * 1e-5, cur,
               ax->p_best * 1e-5, ax->p_gcr * 1e-5, eta);
    }
    printf("  (eta_T: with the advised pressure on that axle alone; "
           "critical: Bekker's (1.50), the tyre deflects while its contact "
           "pressure is below it: for the keller contact the mean stress on "
           "Keller's area, often below the inflation pressure; for wong the "
           "inflation + carcass pressure)\n");
    if (pr->current_status == DRAWBAR_OK)
        printf("  both advised: eta_T %.2f %% -> %.2f %% (%+.2f points), "
               "slip s_r %.2f %% -> %.2f %%\n", 100.0 * pr->current.eta_T,
               100.0 * pr->best.eta_T,
               100.0 * (pr->best.eta_T - pr->current.eta_T),
               100.0 * pr->current.s_r, 100.0 * pr->best.s_r);
    else
        printf("  both advised: eta_T %.2f %% (no equilibrium at the current "
               "pressures)\n", 100.0 * pr->best.eta_T);
    if (fuel_line)
        printf("%s\n", fuel_line);
    for (int k = 0; k < 2; k++)
        if (!pr->axle[k].flexible)
            printf("  the %s tyres at the advised pressure are at or above the "
                   "critical pressure on this soil: they sink as the rigid "
                   "wheel, deflected only on their flat contact\n",
                   k ? "rear" : "front");
    for (int k = 0; k < 2; k++) {
        const drawbar_tyre_pressure_axle *ax = &pr->axle[k];
        if (ax->p_best <= ax->p_min * (1.0 + 1e-9)
            && ax->p_max > ax->p_min)
            printf("  the %s tyres do best at their least allowed pressure: "
                   "lower would not carry the wheel load\n",
                   k ? "rear" : "front");
    }
    int rule = !pr->axle[0].from_table + !pr->axle[1].from_table;
    if (rule)
        printf("  %s: assumed (no tyre table): ETRTO scaling p_min = %.1f bar "
               "(V0 / L_ref)^1.25, L_ref = %.1f x the static wheel load of "
               "the tractor as given, up to %.1f bar; give %s from the tyre "
               "maker's data book\n",
               rule == 2 ? "ranges" : pr->axle[0].from_table ? "rear range"
                                                             : "front range",
               po->reference_pressure * 1e-5, po->capacity_reserve,
               po->max_pressure * 1e-5,
               rule == 2 ? "--tyre-table-front/--tyre-table-rear"
               : pr->axle[0].from_table ? "--tyre-table-rear"
                                        : "--tyre-table-front");
    /* Say what the gain is relative to and how far to trust it: the
     * current pressure is the tractor's operating pressure (the pressure
     * its soil was fitted at, tested or assumed), and the model was checked
     * against three published tests at several pressures (doc/model.md
     * section 11). */
    printf("  current: the tyre pressure given, else the operating pressure "
           "(operating_pressure_front/rear; 'drawbar show tractor' says "
           "whether it is tested or assumed)\n");
    printf("  caution: the flexible tyre (src/tyre_flexible.c) is an "
           "equivalent rigid wheel relative to the operating pressure; against "
           "three published field tests it over-predicts the gain of a lower "
           "pressure (by 1 to 2 %% of travel speed at the pull on a 165 -> 110 "
           "kPa step on tilled soil) and under-predicts the loss from 140 to "
           "190 kPa on a disc harrow (by up to 1.5 points of work capacity; "
           "doc/model.md section 11)\n");
}

/* The ballast options that are quantities (the first NQUANTITIES of
 * ballast_opts, in this order): their dimensions and where they go in the
 * drawbar_ballast_options. */
enum { Q_FRONT, Q_REAR, Q_MASS, Q_SHARE, NQUANTITIES };
static const struct {
    const char *dimension;
    size_t offset;
} quantities[NQUANTITIES] = {
    {"length", offsetof(drawbar_ballast_options, front_arm)},
    {"length", offsetof(drawbar_ballast_options, rear_arm)},
    {"mass", offsetof(drawbar_ballast_options, max_mass)},
    {"ratio", offsetof(drawbar_ballast_options, min_front_share)},
};

/* Where the advice's stress limit came from. */
enum limit_source { LIM_NONE, LIM_OPTION, LIM_FILE, LIM_ESTIMATE, LIM_LIST,
                    LIM_FILE_LIST };

/* The options a compaction profile is shown for (--profile): the current
 * tractor, the advised pressures, the front and the rear ballast move. */
enum { PROFILE_OPTIONS = 4 };

/* One option's compaction profile below one front and one rear wheel
 * (drawbar_axle_compaction_profile). */
typedef struct {
    char what[48];               /* "current", "advised pressures", ...  */
    char head[16];               /* its column head                       */
    drawbar_contact_input in[2]; /* each wheel's contact input (p_i)      */
    double sigma[2][CLI_MAX_DEPTHS], ratio[2][CLI_MAX_DEPTHS]; /* Pa, - */
} ballast_profile;

typedef struct {
    cli_args a;
    cli_setup setup;
    cli_common shared;                  /* --pull */
    const char *qty_arg[NQUANTITIES];     /* the quantities' values */
    const char *press_arg, *table_arg[2]; /* --tyre-pressure, the tables */
    const char *depth_arg, *conc_arg, *smax_arg; /* the subsoil stress */
    const char *hz_arg; /* --soil-strength */
    cli_strength est; /* --texture-eu ...: the limit S estimated */
    double z, v, sigma_max; /* subsoil stress depth, m; factor; limit, Pa */
    int lim_from;       /* where sigma_max came from: enum limit_source */
    drawbar_soil_strength strength; /* --profile's strength per depth: the
                           horizons, or one horizon of sigma_max (n 0: none) */
    int want_pressure;
    drawbar_tyre_pressure_options po;
    drawbar_ballast_options o;
    double F;
    drawbar_ballast_result r;
    drawbar_tyre_pressure_result pres;
    int have_pres;
    drawbar_tradeoff_point trade[3 * TRADE_N]; /* --plot */
    const char *width_arg;        /* --working-width */
    const char *engine_file;      /* --engine */
    drawbar_field_spec fspec;     /* throttle and width of the fuel */
    drawbar_engine eng;           /* the tractor's engine and gearbox */
    drawbar_gearbox gb;
    int have_engine, fuel_on;     /* engine known; and a width: L/ha */
    drawbar_error no_engine;      /* why there is no engine */
    drawbar_advice_fuel_result fuel; /* each option's best-fuel point */
    int profile;                  /* --profile */
    const char *depths_arg;       /* --depths */
    double pz[CLI_MAX_DEPTHS];    /* the profile's depths, m */
    int nz;
    ballast_profile prof[PROFILE_OPTIONS]; /* --profile: each option's */
    int nprof;
} ballast_run;

/* The options (and the shared --pull): the quantities, then the tyre load
 * tables of the front and rear axle (from TABLE_OPTS on), --tyre-pressure. */
#define TABLE_OPTS NQUANTITIES
static const cli_opt ballast_opts[] = {
    CLI_VALUE("--front-carrier", ballast_run, qty_arg[Q_FRONT]),
    CLI_VALUE("--rear-ballast", ballast_run, qty_arg[Q_REAR]),
    CLI_VALUE("--max-mass", ballast_run, qty_arg[Q_MASS]),
    CLI_VALUE("--min-front-share", ballast_run, qty_arg[Q_SHARE]),
    CLI_VALUE("--tyre-table-front", ballast_run, table_arg[0]),
    CLI_VALUE("--tyre-table-rear", ballast_run, table_arg[1]),
    CLI_VALUE("--tyre-pressure", ballast_run, press_arg),
    CLI_VALUE("--stress-depth", ballast_run, depth_arg),
    CLI_VALUE("--concentration", ballast_run, conc_arg),
    CLI_VALUE("--max-subsoil-stress", ballast_run, smax_arg),
    CLI_VALUE("--soil-strength", ballast_run, hz_arg),
    CLI_VALUE("--texture-eu", ballast_run, est.texture_arg),
    CLI_VALUE("--clay", ballast_run, est.clay_arg),
    CLI_VALUE("--sand", ballast_run, est.sand_arg),
    CLI_VALUE("--bulk-density", ballast_run, est.rho_arg),
    CLI_VALUE("--water-content", ballast_run, est.w_arg),
    CLI_VALUE("--working-width", ballast_run, width_arg),
    CLI_VALUE("--engine", ballast_run, engine_file),
    CLI_FLAG("--profile", ballast_run, profile),
    CLI_VALUE("--depths", ballast_run, depths_arg),
};

/* Where the strength per horizon came from, for its errors. */
static const char *strength_source(const ballast_run *R)
{
    return R->lim_from == LIM_LIST ? "--soil-strength"
                                   : "[ballast] soil_strength";
}

/* The library's message of a depth outside the horizons, without its
 * "z: " key prefix (the option names the depth). */
static const char *depth_message(const drawbar_error *e)
{
    return e->message + (strncmp(e->message, "z: ", 3) ? 0 : 3);
}

/* --profile (or [ballast] profile = true; text only) and its --depths:
 * -1, else the exit status. */
static int profile_options(void *state)
{
    ballast_run *R = state;
    const cli_setup *su = &R->setup;
    if (!R->profile && su->has_ballast && su->ballast.has_profile)
        R->profile = su->ballast.profile; /* [ballast] profile = true */
    if (R->depths_arg && !R->profile)
        return cli_usage_error(&R->a, "--depths: the depths of --profile: "
                               "give --profile too");
    if (!R->profile)
        return -1;
    if (R->shared.fmt == CLI_FORMAT_CSV)
        return cli_usage_error(&R->a, "--profile: text only (the CSV is one "
                               "row per option; 'drawbar compaction --format "
                               "csv' gives a profile per depth)");
    int st = cli_depths_option(&R->a, R->depths_arg, R->pz, &R->nz);
    for (int i = 0; st < 0 && R->strength.n > 0 && i < R->nz; i++) {
        drawbar_error e = DRAWBAR_ERROR_INIT;
        double S;
        if (drawbar_soil_strength_at(&R->strength, R->pz[i], &S, &e))
            return cli_usage_error(&R->a, "--depths: %s: %s",
                                   strength_source(R), depth_message(&e));
    }
    return st;
}

/* --pull given, --tyre-pressure on or off. */
static int check_ballast_args(void *state)
{
    ballast_run *R = state;
    if (!R->shared.pull)
        return cli_usage_error(&R->a, "--pull is required, e.g. --pull 27.5kN "
                               "(see 'drawbar ballast --help')");
    int st = cli_shared_check(&R->a, &R->shared,
                              (1u << CLI_FORMAT_TEXT) | (1u << CLI_FORMAT_CSV),
                              0);
    if (st >= 0)
        return st;
    R->want_pressure = 1;
    if (R->press_arg) {
        if (!strcmp(R->press_arg, "on"))
            R->want_pressure = 1;
        else if (!strcmp(R->press_arg, "off"))
            R->want_pressure = 0;
        else
            return cli_usage_error(&R->a, "--tyre-pressure: '%s' is not one "
                                   "of on, off", R->press_arg);
    }
    return -1;
}

/* The ballast and tyre-table options over the file's and the defaults. */
static int ballast_options(void *state)
{
    ballast_run *R = state;
    cli_args *a = &R->a;
    drawbar_ballast_options *o = &R->o;
    int status;
    /* the [ballast] section of a tractor file (a preset has none), read
     * with the tractor by cli_setup_load */
    drawbar_ballast_file_options(R->setup.has_ballast ? &R->setup.ballast
                                                      : NULL, o, &R->po);
    for (int k = 0; k < 2; k++) {
        drawbar_error e = DRAWBAR_ERROR_INIT;
        if (R->table_arg[k]
            && drawbar_tyre_table_parse(R->table_arg[k], &R->po.table[k], &e))
            return cli_usage_error(a, "%s: %s", ballast_opts[TABLE_OPTS + k].name,
                                   e.message);
    }
    for (size_t i = 0; i < NQUANTITIES; i++) {
        double *value = (double *)(void *)((char *)o + quantities[i].offset);
        if (R->qty_arg[i]
            && (status = cli_quantity_option(a, ballast_opts[i].name,
                                             R->qty_arg[i],
                                             quantities[i].dimension,
                                             value)) >= 0)
            return status;
    }
    if (!(o->front_arm >= 0.0) || !(o->rear_arm >= 0.0))
        return cli_usage_error(a, "ballast positions must be distances >= 0 "
                               "(ahead of the front axle, behind the rear)");
    if (!(o->max_mass >= 0.0))
        return cli_usage_error(a, "--max-mass: must be positive");
    if (!(o->min_front_share >= 0.0 && o->min_front_share < 0.95))
        return cli_usage_error(a, "--min-front-share: must be from 0 to 95 %%");
    return -1;
}

/* --pull and --max-mass against the tractor. */
static int load_ballast_inputs(void *state)
{
    ballast_run *R = state;
    const drawbar_tractor *t = &R->setup.tractor;
    int pr = cli_pull_option(&R->a, "--pull", R->shared.pull, t->W, &R->F);
    if (pr >= 0)
        return pr;
    if (!(R->F > 0.0))
        return cli_usage_error(&R->a, "--pull: must be positive");
    if (R->o.max_mass > 0.0 && R->o.max_mass < t->W / DRAWBAR_G - 1e-9)
        return cli_usage_error(&R->a, "--max-mass: %.0f kg is below the "
                               "tractor's %.0f kg", R->o.max_mass,
                               t->W / DRAWBAR_G);
    return -1;
}

/* Each axle's pressure range exists: -1, else the exit status. */
static int check_pressure_ranges(const ballast_run *R)
{
    const drawbar_tractor *t = &R->setup.tractor;
    for (int k = 0; k < 2; k++) {
        double lo, hi;
        int from;
        if (drawbar_tyre_pressure_range(t, NULL, k, &R->po, &lo, &hi, &from)
            != DRAWBAR_ERANGE)
            continue;
        const drawbar_tyre_load_table *tb = &R->po.table[k];
        if (from)
            cli_error_msg("%s: one %s tyre carries at most %.0f kg (at %.2f "
                          "bar), its static wheel load is %.0f kg: the tyre "
                          "is overloaded",
                          k ? "--tyre-table-rear" : "--tyre-table-front",
                          k ? "rear" : "front",
                          tb->load[tb->npoints - 1] / DRAWBAR_G,
                          tb->pressure[tb->npoints - 1] * 1e-5,
                          drawbar_static_wheel_load(t, k) / DRAWBAR_G);
        else
            cli_error_msg("tyre pressure: the %s tyres' least pressure %.2f "
                          "bar is above the maximum %.2f bar",
                          k ? "rear" : "front", lo * 1e-5, hi * 1e-5);
        return CLI_EXIT_USAGE;
    }
    return -1;
}

/* The ballast advice, then the tyre-pressure advice, before anything is
 * printed: an error leaves no partial report. */
static int advise_all(ballast_run *R, drawbar_solver *ws)
{
    const cli_setup *su = &R->setup;
    const drawbar_tractor *t = &su->tractor;
    int rc = drawbar_ballast_advice(ws, t, &su->soil_front, &su->soil_rear,
                                    R->F, &R->o, &R->r);
    if (rc == DRAWBAR_ENOEQUIL) {
        cli_error_msg("no equilibrium: the pull of %.1f kN is above the "
                      "traction limit at every static split", R->F * 1e-3);
        return CLI_EXIT_NOEQUIL;
    }
    if (rc != DRAWBAR_OK)
        return cli_status_exit_e(rc, "ballast", drawbar_solver_error(ws));
    if (!R->want_pressure || t->wheel_model != DRAWBAR_WHEEL_WONG_REECE)
        return -1;
    int pr = check_pressure_ranges(R);
    if (pr >= 0)
        return pr;
    rc = drawbar_tyre_pressure_advice(ws, t, &su->soil_front, &su->soil_rear,
                                      R->F, &R->po, &R->pres);
    if (rc == DRAWBAR_OK)
        R->have_pres = 1;
    else if (rc != DRAWBAR_ENOEQUIL)
        return cli_status_exit_e(rc, "ballast: tyre pressure",
                                 drawbar_solver_error(ws));
    return -1;
}

static void ballast_text(const ballast_run *R);

/* The gear, speed and fuel per hour of one option's fuel into text. */
static void gear_text(const ballast_run *R, const char *what,
                      const drawbar_field_point *f, char *text, size_t n)
{
    if (f->gear >= 0)
        snprintf(text, n, "%s gear %s, %.2f km/h, %.2f L/h", what,
                 R->gb.name[f->gear], 3.6 * f->engine.v,
                 f->fuel_volume_rate * L_PER_H_FROM_SI);
    else
        snprintf(text, n, "%s: no gear can do the job (%s)", what,
                 drawbar_field_limit_str(f->limit));
}

/* What the fuel column is, or how to get it: one line. */
static void fuel_note(const ballast_run *R)
{
    const drawbar_advice_fuel_result *F = &R->fuel;
    const drawbar_ballast_result *r = &R->r;
    if (!R->have_engine) {
        printf("  (fuel: no L/ha: %s)\n", R->no_engine.message);
        return;
    }
    if (!R->fuel_on) {
        printf("  (fuel: working width none given: no L/ha (use "
               "--working-width))\n");
        return;
    }
    char speed[48] = "full throttle";
    if (R->fspec.mode == DRAWBAR_FIELD_TRAVEL_SPEED)
        snprintf(speed, sizeof speed, "at %.2f km/h", 3.6 * R->fspec.v);
    char g[4][128];
    gear_text(R, "current", &F->current.fuel, g[0], sizeof g[0]);
    gear_text(R, "optimum split", &F->optimum.fuel, g[1], sizeof g[1]);
    gear_text(R, "front ballast", &F->move[0].fuel, g[2], sizeof g[2]);
    gear_text(R, "rear ballast", &F->move[1].fuel, g[3], sizeof g[3]);
    printf("  (fuel L/ha: in the gear with the least fuel per hectare, %s, "
           "working width %.2f m (drawbar field --best fuel): %s; %s",
           speed, R->fspec.width, g[0], g[1]);
    for (int k = 0; k < 2; k++)
        if (k ? r->rear.useful : r->front.useful)
            printf("; %s", g[2 + k]);
    printf(")\n");
}

/* The tyre-pressure advice's fuel: current and advised pressures. */
static void pressure_fuel(const ballast_run *R, char *text, size_t n)
{
    char cur[32], adv[32], gc[160], ga[160];
    fuel_text(&R->fuel.current.fuel, cur, sizeof cur);
    fuel_text(&R->fuel.pressure.fuel, adv, sizeof adv);
    gear_text(R, "current", &R->fuel.current.fuel, gc, sizeof gc);
    gear_text(R, "advised", &R->fuel.pressure.fuel, ga, sizeof ga);
    snprintf(text, n, "  both advised: fuel %s L/ha -> %s L/ha (%s; %s)", cur,
             adv, gc, ga);
}

/* Where the limit S came from, for the reports. */
static const char *limit_source(const ballast_run *R)
{
    switch (R->lim_from) {
    case LIM_ESTIMATE:
        return "the estimated soil strength";
    case LIM_FILE:
        return "[ballast] max_subsoil_stress";
    case LIM_LIST:
        return "the --soil-strength at the stress depth";
    case LIM_FILE_LIST:
        return "[ballast] soil_strength at the stress depth";
    default:
        return "--max-subsoil-stress";
    }
}

/* 1 when the strength is per horizon (--soil-strength, [ballast]
 * soil_strength). */
static int per_horizon(const ballast_run *R)
{
    return R->lim_from == LIM_LIST || R->lim_from == LIM_FILE_LIST;
}

/* The estimate's line: "soil strength: precompression stress 81.0 kPa
 * (Saffih-Hdadi et al. 2009, ...)". */
static void estimate_line(const ballast_run *R)
{
    char src[256];
    if (per_horizon(R)) {
        char hz[1024];
        cli_horizons_text(&R->strength, hz, sizeof hz);
        printf("  soil strength per horizon (%s): %s; the advice's limit is "
               "the strength at the stress depth %.2f m, %.1f kPa (and with "
               "--profile each depth's own)\n",
               R->lim_from == LIM_LIST ? "--soil-strength"
                                       : "the tractor file's [ballast] "
                                         "soil_strength", hz, R->z,
               R->sigma_max * 1e-3);
        return;
    }
    if (!R->est.given)
        return;
    cli_strength_source(&R->est, src, sizeof src);
    printf("  soil strength: precompression stress %.1f kPa (%s), used as "
           "--max-subsoil-stress (and with --profile at every depth): below "
           "the surface layer an extrapolation\n", R->est.sigma_pc * 1e-3,
           src);
}

static void ballast_table(const ballast_run *R)
{
    const drawbar_tractor *t = &R->setup.tractor;
    const drawbar_ballast_result *r = &R->r;
    const drawbar_advice_fuel_result *F = &R->fuel;
    int fu = R->fuel_on;
    printf("drawbar ballast: tractor %s on %s, F_DP = %.2f kN (%.3f W)\n",
           R->setup.tractor_arg, R->setup.soil_front_name, R->F * 1e-3,
           R->F / t->W);
    double lim = R->o.stress.sigma_max;
    printf("\n  %-24s %10s  %8s  %6s  %8s  %8s  %8s%s  %9s  %9s%s\n", "",
           "mass", "front", "K_M", "s_f", "s_r", "eta_T",
           fu ? "  fuel L/ha" : "", "sigma_f", "sigma_r",
           lim > 0.0 ? "   risk" : "");
    row("current", t, r->current_status, &r->current, r->current_sigma, lim,
        fu ? &F->current.fuel : NULL);
    row("optimum split, same mass", &F->optimum.tractor, r->optimum_status,
        &r->optimum, r->optimum_sigma, lim, fu ? &F->optimum.fuel : NULL);
    char lbl[64];
    const drawbar_ballast_move *mv[2] = {&r->front, &r->rear};
    for (int k = 0; k < 2; k++) {
        if (!mv[k]->useful)
            continue;
        snprintf(lbl, sizeof lbl, "%s ballast +%.0f kg", k ? "rear" : "front",
                 mv[k]->mass);
        row(lbl, &mv[k]->tractor, mv[k]->status, &mv[k]->point,
            mv[k]->sigma, lim, fu ? &F->move[k].fuel : NULL);
    }
    printf("  (sigma: vertical stress at %.2f m below one wheel at its static "
           "load and the tyres' current pressure, Keller 2005 contact, Soehne "
           "v = %.2g, doc/model.md section 16%s)\n", R->z, R->v,
           lim > 0.0 ? per_horizon(R)
                           ? "; risk: the larger / the soil strength at that "
                             "depth, *: above"
                       : R->est.given ? "; risk: the larger / the estimated soil "
                                      "strength, *: above"
                                    : "; risk: the larger / --max-subsoil-stress, "
                                      "*: above"
                     : "");
    estimate_line(R);
    fuel_note(R);
}

/* --stress-depth, --concentration, --max-subsoil-stress (defaults 0.5 m,
 * 4.5, none). */
static int stress_options(void *state)
{
    ballast_run *R = state;
    int st;
    R->z = 0.5;
    R->v = 4.5;
    R->sigma_max = R->setup.has_ballast
                       && R->setup.ballast.has_max_subsoil_stress
                   ? R->setup.ballast.max_subsoil_stress
                   : 0.0;
    if (R->depth_arg && (st = cli_positive_option(&R->a, "--stress-depth",
                                                  R->depth_arg, "length",
                                                  &R->z)) >= 0)
        return st;
    if (R->conc_arg) {
        char *end;
        R->v = strtod(R->conc_arg, &end);
        if (end == R->conc_arg || *end || !(R->v > 1.0 && R->v <= 20.0))
            return cli_usage_error(&R->a, "--concentration: '%s' is not a "
                                   "number in (1, 20] (3 wet .. 6 dry soil)",
                                   R->conc_arg);
    }
    R->lim_from = R->sigma_max > 0.0 ? LIM_FILE : LIM_NONE;
    if (R->hz_arg && R->smax_arg)
        return cli_usage_error(&R->a, "--soil-strength and "
                               "--max-subsoil-stress: give the strength per "
                               "horizon (the limit is its strength at the "
                               "stress depth) or the limit, not both");
    if (R->smax_arg && (st = cli_positive_option(&R->a, "--max-subsoil-stress",
                                                 R->smax_arg, "pressure",
                                                 &R->sigma_max)) >= 0)
        return st;
    if (R->smax_arg)
        R->lim_from = LIM_OPTION;
    if ((st = cli_strength_option(&R->a, &R->est,
                                  R->smax_arg ? "--max-subsoil-stress"
                                  : R->hz_arg ? "--soil-strength"
                                              : NULL)) >= 0)
        return st;
    if (R->est.given) { /* over the file's max_subsoil_stress */
        R->sigma_max = R->est.sigma_pc;
        R->lim_from = LIM_ESTIMATE;
    }
    drawbar_soil_strength_init(&R->strength);
    const drawbar_ballast_file *fb = &R->setup.ballast;
    if (R->hz_arg) {
        if ((st = cli_soil_strength_option(&R->a, R->hz_arg, &R->strength))
            >= 0)
            return st;
        R->lim_from = LIM_LIST;
    } else if (!R->smax_arg && !R->est.given && R->setup.has_ballast
               && fb->has_soil_strength) {
        R->strength = fb->soil_strength;
        R->lim_from = LIM_FILE_LIST;
    }
    drawbar_stress_limit lim = {R->sigma_max, R->z, R->v};
    if (per_horizon(R)) { /* the limit: the strength at the limit's depth */
        drawbar_error e = DRAWBAR_ERROR_INIT;
        if (drawbar_stress_limit_from_strength(&lim, &R->strength, &e))
            return cli_usage_error(&R->a, "%s: the advice's limit at the "
                                   "stress depth: %s",
                                   strength_source(R), depth_message(&e));
        R->sigma_max = lim.sigma_max;
    } else if (R->sigma_max > 0.0) { /* one strength at every depth */
        drawbar_error e = DRAWBAR_ERROR_INIT;
        if (drawbar_soil_strength_add(&R->strength, 0.0, R->sigma_max, &e))
            return cli_usage_error(&R->a, "%s: %s", limit_source(R),
                                   e.message);
    }
    R->o.stress = lim;
    R->po.stress = lim;
    for (int k = 0; k < 2; k++)
        R->o.tyre_table[k] = R->po.table[k];
    return -1;
}

/* sigma (Pa) into text: kPa, "-" when not computable (a rigid wheel),
 * " *" when above the limit. */
static void stress_text(double sigma, double limit, char *text, size_t n)
{
    if (!isfinite(sigma))
        snprintf(text, n, "-");
    else
        snprintf(text, n, "%.1f kPa%s", sigma * 1e-3,
                 limit > 0.0 && sigma > limit ? " *" : "");
}

/* Subsoil stress per axle at the current and the advised pressure, and
 * what the limit did to the advice. */
static void stress_report(const ballast_run *R)
{
    const drawbar_tyre_pressure_result *pr = &R->pres;
    double lim = R->sigma_max;
    printf("\nSubsoil stress at %.2f m below one wheel at its static load "
           "(Keller 2005 contact, Soehne v = %.2g, doc/model.md section 16):\n",
           R->z, R->v);
    printf("  %-12s %14s  %14s  %14s\n", "", "current", "advised",
           pr->limit_binds ? "traction opt." : "");
    for (int k = 0; k < 2; k++) {
        const drawbar_tyre_pressure_axle *ax = &pr->axle[k];
        char cur[40], adv[40], un[48] = "";
        stress_text(ax->sigma_current, lim, cur, sizeof cur);
        stress_text(ax->sigma_best, lim, adv, sizeof adv);
        if (pr->limit_binds)
            stress_text(ax->sigma_unconstrained, lim, un, sizeof un);
        printf("  %-12s %14s  %14s  %14s\n", k ? "rear tyres" : "front tyres",
               cur, adv, un);
    }
    printf("  (recommended pressure: the least allowed one; '-': rigid wheel, "
           "no inflation pressure");
    if (lim > 0.0)
        printf("; *: above %s %.1f kPa", limit_source(R), lim * 1e-3);
    printf(")\n");
    if (pr->limit_binds)
        printf("  the traction optimum %.2f / %.2f bar (eta_T %.2f %%) is "
               "rejected by the stress limit: the advised pressures are the "
               "best eta_T within it\n", pr->axle[0].p_unconstrained * 1e-5,
               pr->axle[1].p_unconstrained * 1e-5,
               100.0 * pr->unconstrained.eta_T);
    if (!pr->within_limit)
        printf("  no allowed pressure keeps the subsoil stress within %.1f kPa "
               "(the advice ignores the limit): lighten the wheels\n",
               lim * 1e-3);
}

/* --working-width and --speed, and the tractor's engine and gearbox when
 * it has them (none is no error: the report says how to get the fuel). */
static int fuel_inputs(void *state)
{
    ballast_run *R = state;
    cli_args *a = &R->a;
    drawbar_field_spec *spec = &R->fspec;
    int pr;
    drawbar_field_spec_init(spec);
    spec->mode = DRAWBAR_FIELD_FULL_THROTTLE;
    if (R->width_arg && (pr = cli_width_option(a, R->width_arg,
                                               &spec->width)) >= 0)
        return pr;
    if (R->shared.speed) {
        if ((pr = cli_positive_option(a, "--speed", R->shared.speed, "speed",
                                      &spec->v)) >= 0)
            return pr;
        spec->mode = DRAWBAR_FIELD_TRAVEL_SPEED;
    }
    const drawbar_tractor *t = &R->setup.tractor;
    drawbar_error *e = &R->no_engine;
    *e = (drawbar_error)DRAWBAR_ERROR_INIT;
    R->have_engine = drawbar_engine_load(R->setup.tractor_arg, R->engine_file,
                                         t, &R->eng, &R->gb, NULL, e)
                         == DRAWBAR_OK
                     && drawbar_gearbox_check(&R->gb, t, e) == DRAWBAR_OK;
    /* an engine file asked for must be read: its errors are bad input */
    if (R->engine_file && !R->have_engine) {
        cli_error_msg("%s", e->message);
        return CLI_EXIT_USAGE;
    }
    R->fuel_on = R->have_engine && spec->width > 0.0;
    return -1;
}

/* Every option's fuel (drawbar_advice_fuel; without an engine or a
 * width none, each option's tractor all the same): -1, else the exit
 * status. */
static int fuel_all(ballast_run *R, drawbar_solver *ws)
{
    const cli_setup *su = &R->setup;
    int on = R->fuel_on;
    int rc = drawbar_advice_fuel(ws, &su->tractor, &su->soil_front,
                                 &su->soil_rear, on ? &R->eng : NULL,
                                 on ? &R->gb : NULL, R->F, &R->fspec, &R->r,
                                 R->have_pres ? &R->pres : NULL, &R->fuel);
    if (rc == DRAWBAR_OK)
        return -1;
    return cli_status_exit_e(rc, "ballast: fuel", drawbar_solver_error(ws));
}

/* Option t's profile (ref as drawbar_axle_compaction_profile's) into the
 * next of R->prof: the advice's tyre tables, concentration factor and
 * limit (the soil's strength); a wheel whose contact is not computable
 * keeps NAN. */
static void profile_one(ballast_run *R, const char *what, const char *head,
                        const drawbar_tractor *t, const drawbar_tractor *ref)
{
    ballast_profile *P = &R->prof[R->nprof++];
    snprintf(P->what, sizeof P->what, "%s", what);
    snprintf(P->head, sizeof P->head, "%s", head);
    for (int k = 0; k < 2; k++) {
        P->in[k] = (drawbar_contact_input){NAN, NAN, NAN, NAN, NAN};
        for (int i = 0; i < R->nz; i++)
            P->sigma[k][i] = P->ratio[k][i] = NAN;
        if (drawbar_axle_compaction_profile(t, ref, k, &R->o.tyre_table[k],
                                            0.0, R->v, 0.0, R->pz, R->nz,
                                            P->sigma[k], P->ratio[k],
                                            &P->in[k], NULL)
            != DRAWBAR_EINVAL) /* each depth against its own strength */
            drawbar_compaction_risk(&R->strength, R->pz, P->sigma[k], R->nz,
                                    P->ratio[k], NULL);
    }
}

/* --profile: the current tractor, the advised pressures (when advised)
 * and each useful ballast move (the tractor as given its ref), as the web
 * page shows them. */
static void profiles_all(ballast_run *R)
{
    static const int shown[] = {DRAWBAR_OPTION_CURRENT, DRAWBAR_OPTION_PRESSURE,
                                DRAWBAR_OPTION_FRONT, DRAWBAR_OPTION_REAR};
    const drawbar_tractor *t = &R->setup.tractor;
    R->nprof = 0;
    for (size_t j = 0; j < sizeof shown / sizeof shown[0]; j++) {
        drawbar_tractor ot;
        int ballasted;
        if (!drawbar_advice_option(t, &R->r, R->have_pres ? &R->pres : NULL,
                                   shown[j], &ot, &ballasted))
            continue;
        char what[48] = "current", head[16] = "current";
        if (shown[j] == DRAWBAR_OPTION_PRESSURE) {
            snprintf(what, sizeof what, "advised pressures");
            snprintf(head, sizeof head, "advised p.");
        } else if (ballasted) {
            const char *end = shown[j] == DRAWBAR_OPTION_REAR ? "rear" : "front";
            double m = shown[j] == DRAWBAR_OPTION_REAR ? R->r.rear.mass
                                                       : R->r.front.mass;
            snprintf(what, sizeof what, "%s ballast +%.0f kg", end, m);
            snprintf(head, sizeof head, "%s +%.0fkg", end, m);
        }
        profile_one(R, what, head, &ot, ballasted ? t : NULL);
    }
}

/* advise_all with a solver of its own. */
static int advise_run(void *state)
{
    ballast_run *R = state;
    drawbar_solver *ws = cli_solver_new(1);
    if (!ws)
        return CLI_EXIT_INTERNAL;
    int status = advise_all(R, ws);
    if (status < 0)
        status = fuel_all(R, ws);
    if (status < 0 && R->profile)
        profiles_all(R);
    const cli_setup *su = &R->setup;
    if (status < 0 && R->shared.plot) {
        int rc = drawbar_ballast_tradeoff(ws, &su->tractor, &su->soil_front,
                                          &su->soil_rear, R->F, &R->o, &R->po,
                                          TRADE_N, R->trade);
        if (rc != DRAWBAR_OK)
            status = cli_status_exit_e(rc, "ballast: trade-off",
                                       drawbar_solver_error(ws));
    }
    drawbar_solver_free(ws);
    return status;
}

/* One CSV row: the option, its ballast, split, pressures, point and
 * stresses (kPa); risk = the larger stress / --max-subsoil-stress. */
static void csv_row(const ballast_run *R, const char *what, double mass,
                    const drawbar_tractor *t, int status,
                    const drawbar_point *p, const double sigma[2],
                    const drawbar_field_point *f)
{
    double lim = R->sigma_max, m = fmax(sigma[0], sigma[1]);
    printf("%s,%.6g,%.6g,%.6g,%.6g,", what, mass, t->K_M,
           t->tyre_pressure_front * 1e-5, t->tyre_pressure_rear * 1e-5);
    if (status == DRAWBAR_OK)
        printf("%.6g,%.6g,%.6g,", p->s_f, p->s_r, p->eta_T);
    else
        printf(",,,");
    printf("%.6g,%.6g,", sigma[0] * 1e-3, sigma[1] * 1e-3);
    if (lim > 0.0)
        printf("%.6g,%d,", m / lim, !(m > lim));
    else
        printf(",1,");
    /* the fuel: L/ha, L/h, the gear, its travel speed (m/s); empty when
     * not known (no engine or width) or no gear can do the job */
    if (R->fuel_on && f->gear >= 0)
        printf("%.6g,%.6g,%s,%.6g\n", f->fuel_per_area * L_PER_HA_FROM_SI,
               f->fuel_volume_rate * L_PER_H_FROM_SI, R->gb.name[f->gear],
               f->engine.v);
    else
        printf(",,,\n");
}

/* --format csv: one row per option. */
static void ballast_csv(const ballast_run *R)
{
    const drawbar_ballast_result *r = &R->r;
    const drawbar_tractor *t = &R->setup.tractor;
    printf("option,mass_added_kg,K_M,p_front_bar,p_rear_bar,s_f,s_r,eta_T,"
           "sigma_front_kPa,sigma_rear_kPa,risk,within_limit,fuel_L_per_ha,"
           "fuel_L_per_h,fuel_gear,fuel_v\n");
    const drawbar_advice_fuel_result *F = &R->fuel;
    csv_row(R, "current", 0.0, t, r->current_status, &r->current,
            r->current_sigma, &F->current.fuel);
    csv_row(R, "optimum_split", 0.0, &F->optimum.tractor, r->optimum_status,
            &r->optimum, r->optimum_sigma, &F->optimum.fuel);
    const drawbar_ballast_move *mv[2] = {&r->front, &r->rear};
    static const char *const name[2] = {"front_ballast", "rear_ballast"};
    for (int k = 0; k < 2; k++)
        if (mv[k]->useful)
            csv_row(R, name[k], mv[k]->mass, &mv[k]->tractor, mv[k]->status,
                    &mv[k]->point, mv[k]->sigma, &F->move[k].fuel);
    if (!R->have_pres)
        return;
    const drawbar_tyre_pressure_result *pr = &R->pres;
    double sb[2] = {pr->axle[0].sigma_best, pr->axle[1].sigma_best};
    csv_row(R, "tyre_pressure", 0.0, &pr->best_tractor, DRAWBAR_OK, &pr->best,
            sb, &F->pressure.fuel);
    if (pr->limit_binds) {
        double su[2] = {pr->axle[0].sigma_unconstrained,
                        pr->axle[1].sigma_unconstrained};
        csv_row(R, "tyre_pressure_traction_optimum", 0.0,
                &F->unconstrained.tractor, DRAWBAR_OK, &pr->unconstrained, su,
                &F->unconstrained.fuel);
    }
}

/* --plot: the trade-off, the advised options marked. */
static int ballast_plot(const ballast_run *R)
{
    const drawbar_ballast_result *r = &R->r;
    cli_tradeoff_mark mk[3];
    int n = 0;
    const drawbar_ballast_move *mv[2] = {&r->front, &r->rear};
    static const char *const name[2] = {"front advised", "rear advised"};
    for (int k = 0; k < 2; k++)
        if (mv[k]->useful && mv[k]->status == DRAWBAR_OK)
            mk[n++] = (cli_tradeoff_mark){fmax(mv[k]->sigma[0],
                                               mv[k]->sigma[1]),
                                          mv[k]->point.eta_T, name[k]};
    if (R->have_pres)
        mk[n++] = (cli_tradeoff_mark){fmax(R->pres.axle[0].sigma_best,
                                           R->pres.axle[1].sigma_best),
                                      R->pres.best.eta_T, "pressure advised"};
    char title[512], err[512];
    cli_setup_title(&R->setup, "traction and subsoil stress: ", title,
                    sizeof title);
    fflush(stdout);
    if (cli_plot_tradeoff(R->shared.plot, R->trade, TRADE_N, mk, n,
                          R->sigma_max, title, err, sizeof err) != 0) {
        cli_error_msg("%s", err);
        return CLI_EXIT_WRITE;
    }
    return CLI_EXIT_OK;
}

static int ballast_report(void *state)
{
    const ballast_run *R0 = state;
    if (R0->shared.fmt == CLI_FORMAT_CSV)
        ballast_csv(R0);
    else
        ballast_text(R0);
    return R0->shared.plot ? ballast_plot(R0) : CLI_EXIT_OK;
}

/* A line of the profile table, built by line_add and printed by
 * line_put without its trailing blanks. */
typedef struct {
    char s[512];
    size_t n;
} table_line;

static void line_add(table_line *l, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void line_add(table_line *l, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int w = vsnprintf(l->s + l->n, sizeof l->s - l->n, fmt, ap);
    va_end(ap);
    if (w > 0)
        l->n = l->n + (size_t)w < sizeof l->s ? l->n + (size_t)w
                                              : sizeof l->s - 1;
}

static void line_put(table_line *l)
{
    while (l->n > 0 && l->s[l->n - 1] == ' ')
        l->n--;
    l->s[l->n] = '\0';
    puts(l->s);
    l->n = 0;
}

/* The profile table's heads: the wheel, each option, its inflation
 * pressure. */
static void profile_heads(const ballast_run *R)
{
    int n = R->nprof;
    table_line l = {{0}, 0};
    line_add(&l, "  %8s", "");
    for (int k = 0; k < 2; k++)
        line_add(&l, "  %-*s", 14 * n, k ? " rear wheel, kPa" : " front wheel, kPa");
    line_put(&l);
    line_add(&l, "  %8s", "depth");
    for (int k = 0; k < 2; k++) {
        line_add(&l, "  ");
        for (int j = 0; j < n; j++)
            line_add(&l, " %13s", R->prof[j].head);
    }
    line_put(&l);
    line_add(&l, "  %8s", "");
    for (int k = 0; k < 2; k++) {
        line_add(&l, "  ");
        for (int j = 0; j < n; j++) {
            char p[32] = "-";
            if (isfinite(R->prof[j].in[k].p_i))
                snprintf(p, sizeof p, "%.2f bar", R->prof[j].in[k].p_i * 1e-5);
            line_add(&l, " %13s", p);
        }
    }
    line_put(&l);
}

/* A row per depth: each option's stress (kPa), '*' above the limit. */
static void profile_rows(const ballast_run *R)
{
    table_line l = {{0}, 0};
    for (int i = 0; i < R->nz; i++) {
        line_add(&l, "  %6.3f m", R->pz[i]);
        for (int k = 0; k < 2; k++) {
            line_add(&l, "  ");
            for (int j = 0; j < R->nprof; j++) {
                double s = R->prof[j].sigma[k][i], q = R->prof[j].ratio[k][i];
                if (isfinite(s))
                    line_add(&l, " %11.1f%s", s * 1e-3, q > 1.0 ? " *" : "  ");
                else
                    line_add(&l, " %11s  ", "-");
            }
        }
        line_put(&l);
    }
}

/* Per option, down to which depth each wheel is at risk (the deepest
 * depth with stress / limit > 1, as the web page lists it). */
static void profile_risk(const ballast_run *R)
{
    if (per_horizon(R))
        printf("  compaction risk, the stress above the soil strength of "
               "its depth's horizon (%s), from %.3g m down to:\n",
               R->lim_from == LIM_LIST ? "--soil-strength"
                                       : "[ballast] soil_strength",
               R->pz[0]);
    else
        printf("  compaction risk, the stress above the soil strength "
               "(%s) of %.1f kPa, from %.3g m down to:\n",
               R->est.given ? "estimated, Saffih-Hdadi et al. 2009"
                            : "--max-subsoil-stress",
               R->sigma_max * 1e-3, R->pz[0]);
    for (int j = 0; j < R->nprof; j++) {
        const ballast_profile *P = &R->prof[j];
        int deep[2] = {-1, -1};
        for (int k = 0; k < 2; k++)
            for (int i = 0; i < R->nz; i++)
                if (P->ratio[k][i] > 1.0)
                    deep[k] = i;
        printf("    %s: ", P->what);
        if (deep[0] < 0 && deep[1] < 0) {
            printf("no depth at risk\n");
            continue;
        }
        for (int k = 0; k < 2; k++) {
            printf("%s wheel ", k ? ", rear" : "front");
            if (deep[k] < 0)
                printf("none");
            else
                printf("%.3g m", R->pz[deep[k]]);
        }
        printf("\n");
    }
}

/* --profile: "Compaction risk per depth" of each option. */
static void profile_report(const ballast_run *R)
{
    printf("\nCompaction risk per depth below one wheel at its static load "
           "(Keller 2005 contact at the inflation pressure in the head, "
           "Soehne v = %.2g, doc/model.md (S.9)):\n", R->v);
    profile_heads(R);
    profile_rows(R);
    printf("  (current: the tractor as given%s%s; '-': not computable",
           R->have_pres ? "; advised p.: the advised tyre pressures" : "",
           R->r.front.useful || R->r.rear.useful
               ? "; front/rear +M kg: the advised ballast move" : "");
    if (per_horizon(R))
        printf("; *: stress / the strength of the depth's horizon above 1, "
               "at risk");
    else if (R->sigma_max > 0.0)
        printf("; *: stress / %.1f kPa above 1, at risk", R->sigma_max * 1e-3);
    printf(")\n");
    if (R->sigma_max > 0.0)
        profile_risk(R);
    else
        printf("  (give --max-subsoil-stress S, the soil's strength "
               "(precompression stress, e.g. 80kPa), --soil-strength per "
               "horizon, or --texture-eu, --bulk-density and --water-content "
               "to estimate it, for the risk per depth)\n");
}

static void ballast_text(const ballast_run *R)
{
    const drawbar_tractor *t = &R->setup.tractor;
    const drawbar_ballast_result *r = &R->r;
    const drawbar_ballast_options *o = &R->o;
    ballast_table(R);
    if (1.0 - t->K_M < o->min_front_share)
        printf("\n  note: the current front share %.1f %% is below the "
               "steering limit of %.0f %%\n", 100.0 * (1.0 - t->K_M),
               100.0 * o->min_front_share);
    if (!r->front.useful && !r->rear.useful)
        printf("\nThe current split is the optimum: no ballast needed.\n");
    char pos[96];
    if (r->front.useful) {
        snprintf(pos, sizeof pos, "%.2f m ahead of the front axle",
                 o->front_arm);
        advise("Front weight carrier", pos, &r->front, r, o);
    }
    if (r->rear.useful) {
        if (o->rear_arm > 0.0)
            snprintf(pos, sizeof pos, "%.2f m behind the rear axle",
                     o->rear_arm);
        else
            snprintf(pos, sizeof pos, "at the rear axle");
        advise("Rear ballast", pos, &r->rear, r, o);
    }
    if (R->have_pres) {
        char fl[512];
        pressure_fuel(R, fl, sizeof fl);
        pressure_report(&R->pres, &R->po, R->fuel_on ? fl : NULL);
        stress_report(R);
    }
    else if (R->want_pressure && t->wheel_model != DRAWBAR_WHEEL_WONG_REECE)
        printf("\nTyre pressure: no advice with the %s tyre model: the "
               "inflation pressure acts through the flexible tyre of the "
               "Wong-Reece wheel (--wheel-model wong-reece)\n",
               drawbar_wheel_model_name(t->wheel_model));
    else if (R->want_pressure)
        printf("\nTyre pressure: no pressure in the allowed ranges gives an "
               "equilibrium at this pull\n");
    if (R->profile)
        profile_report(R);
}

const cli_command cli_cmd_ballast = {
    "drawbar ballast", sizeof(ballast_run), offsetof(ballast_run, setup),
    {ballast_usage, offsetof(ballast_run, shared),
     CLI_O_PULL | CLI_O_FORMAT | CLI_O_PLOT | CLI_O_SPEED, ballast_opts,
     CLI_NOPTS(ballast_opts)},
    {check_ballast_args, CLI_LOAD_SETUP, ballast_options, stress_options,
     profile_options, load_ballast_inputs, fuel_inputs, advise_run},
    ballast_report, NULL};
