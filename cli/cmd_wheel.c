/*
 * cmd_wheel.c -- "drawbar wheel": the single-wheel test rig
 * (drawbar_wheel_solve_load): forces on one rigid wheel carrying a given
 * load at one slip or over a range of slips.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "output.h"
#include "units.h"

static const char wheel_usage[] =
    "Usage: drawbar wheel --radius R --width B --load V --slip S\n"
    "                     [--soil NAME|FILE] [--set KEY=VALUE] [options]\n"
    "\n"
    "One rigid wheel on deformable soil (MODEL.md section 3): find the entry\n"
    "angle at which the wheel carries the vertical load V at slip s, and\n"
    "print the angles, sinkage, horizontal force, vertical force and torque.\n"
    "\n"
    "Options:\n"
    "  --radius R              wheel radius (0.1m, 900 mm)\n"
    "  --width B               contact width (0.1m)\n"
    "  --load V                vertical load on the wheel (40N, 20kN)\n"
    "  --slip S                slip (0.2, 20%%), or START:STOP:COUNT for a\n"
    "                          table of COUNT equally spaced slips (0:0.6:13)\n"
    "  --soil NAME|FILE        soil preset or INI file (default: lete-sand)\n"
    "  --set KEY=VALUE         override a soil parameter (repeatable)\n"
    "  --format text|csv|json  output format (default: text); columns\n"
    "                          s,theta_1,theta_m,theta_2,z,H,V,M (SI units)\n"
    "  --help                  show this help\n"
    "\n"
    "Exit status: 0 ok, 2 bad input, 3 no entry angle below 90 deg carries\n"
    "the load, 4 the solver did not converge, 5 output cannot be written.\n";

/* 1 when key (without a front./rear. prefix) is a soil parameter. */
static int is_soil_key(const char *assignment)
{
    const char *eq = strchr(assignment, '=');
    size_t len = eq ? (size_t)(eq - assignment) : strlen(assignment);
    while (len > 0 && assignment[len - 1] == ' ')
        len--;
    size_t n = 0;
    const drawbar_param *p = drawbar_soil_params(&n);
    for (size_t i = 0; p && i < n; i++)
        if (strlen(p[i].name) == len && strncmp(p[i].name, assignment, len) == 0)
            return 1;
    return 0;
}

/* Parse "S" or "START:STOP:COUNT" into a freshly allocated array. */
static int parse_slips(cli_args *a, const char *text, double **slips,
                       size_t *count)
{
    char err[256];
    const char *c1 = strchr(text, ':');
    if (!c1) {
        double s;
        if (cli_parse_quantity(text, "ratio", &s, err, sizeof err) != 0) {
            cli_usage_error(a, "--slip: %s", err);
            return -1;
        }
        *slips = malloc(sizeof **slips);
        if (!*slips) {
            cli_error_msg("out of memory");
            return -1;
        }
        (*slips)[0] = s;
        *count = 1;
        return 0;
    }
    const char *c2 = strchr(c1 + 1, ':');
    if (!c2 || strchr(c2 + 1, ':')) {
        cli_usage_error(a, "--slip: '%s' is neither a slip nor START:STOP:COUNT",
                        text);
        return -1;
    }
    char part[2][128];
    size_t l0 = (size_t)(c1 - text), l1 = (size_t)(c2 - c1 - 1);
    if (l0 >= sizeof part[0] || l1 >= sizeof part[1]) {
        cli_usage_error(a, "--slip: '%s' is too long", text);
        return -1;
    }
    memcpy(part[0], text, l0);
    part[0][l0] = '\0';
    memcpy(part[1], c1 + 1, l1);
    part[1][l1] = '\0';
    double lo, hi;
    if (cli_parse_quantity(part[0], "ratio", &lo, err, sizeof err) != 0
        || cli_parse_quantity(part[1], "ratio", &hi, err, sizeof err) != 0) {
        cli_usage_error(a, "--slip: %s", err);
        return -1;
    }
    long n;
    strcpy(a->name, "--slip COUNT");
    if (cli_args_int(a, c2 + 1, 1, 100000, &n) != 0)
        return -1;
    *slips = malloc((size_t)n * sizeof **slips);
    if (!*slips) {
        cli_error_msg("out of memory");
        return -1;
    }
    for (long i = 0; i < n; i++)
        (*slips)[i] = n == 1 ? lo : lo + (hi - lo) * (double)i / (double)(n - 1);
    *count = (size_t)n;
    return 0;
}

int cmd_wheel(int argc, char **argv)
{
    cli_args a;
    const char *radius_arg = NULL, *width_arg = NULL, *load_arg = NULL;
    const char *slip_arg = NULL, *soil_arg = "lete-sand", *format_arg = "text";
    const char *sets[CLI_MAX_SETS];
    int nsets = 0;
    cli_args_init(&a, argc, argv, "drawbar wheel");

    while (cli_args_next(&a)) {
        const char **slot = NULL;
        if (cli_args_is(&a, "--help") || cli_args_is(&a, "-h")) {
            if (cli_args_flag(&a))
                return CLI_EXIT_USAGE;
            fputs(wheel_usage, stdout);
            return cli_finish_stdout(CLI_EXIT_OK);
        } else if (cli_args_is(&a, "--radius"))
            slot = &radius_arg;
        else if (cli_args_is(&a, "--width"))
            slot = &width_arg;
        else if (cli_args_is(&a, "--load"))
            slot = &load_arg;
        else if (cli_args_is(&a, "--slip"))
            slot = &slip_arg;
        else if (cli_args_is(&a, "--soil"))
            slot = &soil_arg;
        else if (cli_args_is(&a, "--format"))
            slot = &format_arg;
        else if (cli_args_is(&a, "--set")) {
            if (nsets >= CLI_MAX_SETS)
                return cli_usage_error(&a, "too many --set options");
            slot = &sets[nsets++];
        } else
            return cli_args_unknown(&a);
        if (!(*slot = cli_args_value(&a)))
            return CLI_EXIT_USAGE;
    }

    int format;
    if (cli_parse_format(format_arg, 7u, &format) != 0)
        return cli_usage_error(&a, "--format: '%s' is not one of text, csv, json",
                               format_arg);
    const char *missing = !radius_arg ? "--radius" : !width_arg ? "--width"
                        : !load_arg   ? "--load"   : !slip_arg  ? "--slip"
                        : NULL;
    if (missing)
        return cli_usage_error(&a, "%s is required (see 'drawbar wheel --help')",
                               missing);
    char err[256];
    double r, b, V;
    if (cli_parse_quantity(radius_arg, "length", &r, err, sizeof err) != 0)
        return cli_usage_error(&a, "--radius: %s", err);
    if (cli_parse_quantity(width_arg, "length", &b, err, sizeof err) != 0)
        return cli_usage_error(&a, "--width: %s", err);
    if (cli_parse_quantity(load_arg, "force", &V, err, sizeof err) != 0)
        return cli_usage_error(&a, "--load: %s", err);
    if (!(r > 0))
        return cli_usage_error(&a, "--radius: must be positive");
    if (!(b > 0))
        return cli_usage_error(&a, "--width: must be positive");
    if (!(V > 0))
        return cli_usage_error(&a, "--load: must be positive");

    drawbar_soil soil, scratch_soil;
    drawbar_tractor scratch_tractor;
    drawbar_error cerr = DRAWBAR_ERROR_INIT;
    memset(&scratch_tractor, 0, sizeof scratch_tractor);
    if (drawbar_soil_load(soil_arg, &soil, &cerr) != DRAWBAR_OK) {
        cli_error_msg("%s", cerr.message);
        return CLI_EXIT_USAGE;
    }
    (void)drawbar_tractor_preset_get("standard", &scratch_tractor);
    for (int i = 0; i < nsets; i++) {
        if (!is_soil_key(sets[i]))
            return cli_usage_error(&a, "--set: '%s': only soil parameters can "
                                   "be set here (see 'drawbar show soil "
                                   "lete-sand')", sets[i]);
        scratch_soil = soil;
        if (drawbar_apply_set(sets[i], &scratch_tractor, &soil, &scratch_soil,
                              &cerr) != DRAWBAR_OK) {
            cli_error_msg("%s", cerr.message);
            return CLI_EXIT_USAGE;
        }
    }
    drawbar_error cerr_;
    if (drawbar_soil_check(&soil, &cerr_) != DRAWBAR_OK) {
        cli_error_msg("soil %s: %s", soil_arg, cerr_.message);
        return CLI_EXIT_USAGE;
    }

    double *slips = NULL;
    size_t n = 0;
    if (parse_slips(&a, slip_arg, &slips, &n) != 0)
        return CLI_EXIT_USAGE;
    for (size_t i = 0; i < n; i++) {
        if (!(slips[i] > -1.0 && slips[i] <= 1.0)) {
            free(slips);
            return cli_usage_error(&a, "--slip: %g is outside -1 < s <= 1",
                                   slips[i]);
        }
    }

    drawbar_wheel *w = calloc(n, sizeof *w);
    drawbar_solver *solver = drawbar_solver_alloc(NULL);
    if (!w || !solver) {
        free(w);
        free(slips);
        drawbar_solver_free(solver);
        cli_error_msg("out of memory");
        return CLI_EXIT_INTERNAL;
    }
    int status = CLI_EXIT_OK;
    for (size_t i = 0; i < n; i++) {
        int rc = drawbar_wheel_solve_load(solver, r, b, &soil, slips[i], V, &w[i]);
        if (rc == DRAWBAR_ERANGE) {
            cli_error_msg("no equilibrium: no entry angle below 90 deg carries "
                          "%g N at slip %g on this soil", V, slips[i]);
            status = CLI_EXIT_NOEQUIL;
            break;
        }
        if (rc != DRAWBAR_OK) {
            char what[64];
            snprintf(what, sizeof what, "wheel at slip %g", slips[i]);
            status = cli_status_exit_e(rc, what, drawbar_solver_error(solver));
            break;
        }
    }
    drawbar_solver_free(solver);
    if (status == CLI_EXIT_OK) {
        if (format == CLI_FORMAT_CSV) {
            cli_wheel_csv_header(stdout);
            for (size_t i = 0; i < n; i++)
                cli_wheel_csv_row(stdout, &w[i]);
        } else if (format == CLI_FORMAT_JSON) {
            cli_wheel_json(stdout, w, n);
        } else {
            cli_wheel_text(stdout, w, n, r, b, V, soil_arg);
        }
    }
    free(w);
    free(slips);
    return cli_finish_stdout(status);
}
