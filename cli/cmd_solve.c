/*
 * cmd_solve.c -- "drawbar solve": one operating point of the tractor.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "output.h"
#include "units.h"

static const char solve_usage[] =
    "Usage: drawbar solve [--tractor NAME|FILE] [--soil NAME|FILE]\n"
    "                     --pull FORCE|FRACTIONW|sweet [options]\n"
    "\n"
    "Solve the equilibrium of the tractor (MODEL.md section 4) at one drawbar\n"
    "pull and print slips, entry angles, sinkages, axle forces and torques,\n"
    "K_P, K_T and the efficiencies eta_S, eta_M, eta_T.\n"
    "\n"
    "Options:\n"
    "%s"
    "  --pull F                drawbar pull: a force (27.5kN, 27500 N), a\n"
    "                          fraction of the weight (0.3W), or 'sweet' for\n"
    "                          the pull at which eta_T peaks\n"
    "  --engine-speed N        also compute the engine point at this engine\n"
    "                          speed (2100rpm, 220 rad/s); needs tau_tr > 0\n"
    "  --speed V               ... or at this travel speed (7km/h, 2 m/s)\n"
    "  --format text|csv|json  output format (default: text)\n"
    "  --help                  show this help\n"
    "\n"
    "Exit status: 0 ok, 2 bad input, 3 pull above the traction limit,\n"
    "4 the solver did not converge, 5 output cannot be written.\n";

int cmd_solve(int argc, char **argv)
{
    cli_args a;
    cli_setup setup;
    const char *pull_arg = NULL, *format_arg = "text";
    const char *engine_arg = NULL, *speed_arg = NULL;
    cli_args_init(&a, argc, argv, "drawbar solve");
    cli_setup_init(&setup);

    const cli_opt opts[] = {
        CLI_VALUE("--pull", &pull_arg),
        CLI_VALUE("--format", &format_arg),
        CLI_VALUE("--engine-speed", &engine_arg),
        CLI_VALUE("--speed", &speed_arg),
        CLI_END,
    };
    int pr = cli_setup_parse(&a, &setup, solve_usage, opts);
    if (pr >= 0)
        return pr;

    int format;
    if (cli_parse_format(format_arg, 7u, &format) != 0)
        return cli_usage_error(&a, "--format: '%s' is not one of text, csv, json",
                               format_arg);
    if (!pull_arg)
        return cli_usage_error(&a, "--pull is required, e.g. --pull 27.5kN "
                               "(see 'drawbar solve --help')");
    if (engine_arg && speed_arg)
        return cli_usage_error(&a, "give either --engine-speed or --speed, "
                               "not both");

    int status = cli_setup_load(&setup);
    if (status != CLI_EXIT_OK)
        return status;
    const drawbar_tractor *t = &setup.tractor;

    char err[256];
    int sweet = strcmp(pull_arg, "sweet") == 0;
    double F = 0.0;
    if (!sweet && cli_parse_pull(pull_arg, t->W, &F, err, sizeof err) != 0)
        return cli_usage_error(&a, "--pull: %s", err);
    double omega_e = -1.0, v = -1.0;
    if (engine_arg) {
        if (cli_parse_quantity(engine_arg, "angular_speed", &omega_e, err,
                               sizeof err) != 0)
            return cli_usage_error(&a, "--engine-speed: %s", err);
        if (!(omega_e > 0))
            return cli_usage_error(&a, "--engine-speed: must be positive");
    }
    if (speed_arg) {
        if (cli_parse_quantity(speed_arg, "speed", &v, err, sizeof err) != 0)
            return cli_usage_error(&a, "--speed: %s", err);
        if (!(v > 0))
            return cli_usage_error(&a, "--speed: must be positive");
    }
    if ((engine_arg || speed_arg) && !(t->tau_tr > 0))
        return cli_usage_error(&a, "the engine point needs the gearbox ratio:"
                               " add --set tau_tr=VALUE");

    drawbar_solver *solver = drawbar_solver_alloc(NULL);
    if (!solver) {
        cli_error_msg("out of memory");
        return CLI_EXIT_INTERNAL;
    }
    drawbar_point p;
    memset(&p, 0, sizeof p);
    int rc = sweet ? drawbar_sweet_spot(solver, t, &setup.soil_front,
                                        &setup.soil_rear, &p)
                   : drawbar_solve(solver, t, &setup.soil_front,
                                   &setup.soil_rear, F, NULL, &p);
    drawbar_solver_free(solver);
    if (rc == DRAWBAR_ENOEQUIL && !sweet) {
        cli_no_equilibrium(t, F, &p);
        return CLI_EXIT_NOEQUIL;
    }
    if (rc != DRAWBAR_OK)
        return cli_status_exit(rc, sweet ? "sweet spot" : "solve");

    drawbar_engine_point e, *ep = NULL;
    if (engine_arg || speed_arg) {
        rc = drawbar_driveline(t, &p, omega_e, v, &e);
        if (rc != DRAWBAR_OK)
            return cli_status_exit(rc, "engine point");
        ep = &e;
    }

    cli_point_context ctx = {setup.tractor_arg, setup.soil_front_name,
                             setup.soil_rear_name, t};
    switch (format) {
    case CLI_FORMAT_CSV:
        cli_point_csv_header(stdout, ep != NULL);
        cli_point_csv_row(stdout, &p, ep);
        break;
    case CLI_FORMAT_JSON:
        cli_point_json(stdout, &p, ep);
        break;
    default:
        cli_point_text(stdout, &p, ep, &ctx);
        if (sweet)
            printf("\n  (the pull of the sweet operating spot, where eta_T "
                   "peaks)\n");
        break;
    }
    return cli_finish_stdout(CLI_EXIT_OK);
}
