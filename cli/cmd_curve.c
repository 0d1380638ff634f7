/*
 * cmd_curve.c -- "drawbar curve": the efficiency curve eta_T(F_DP/W), its
 * traction limit, sweet spot and wind-up band, as CSV, text and a plot.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "outfile.h"
#include "output.h"
#include "plot.h"

static const char curve_usage[] =
    "Usage: drawbar curve [--tractor NAME|FILE] [--soil NAME|FILE] [options]\n"
    "\n"
    "Solve the tractor at equally spaced pulls from 0 to the traction limit\n"
    "and report the efficiency curve (eta_T, eta_S, eta_M, slips, K_T against\n"
    "F_DP/W), the traction limit, the sweet operating spot (where eta_T\n"
    "peaks) and the wind-up band.\n"
    "\n"
    "Options:\n"
    "%s"
    "  --points N              number of points (default 51, at least 2)\n"
    "  --max-pull F            last pull instead of the traction limit\n"
    "                          (27kN, 0.3W)\n"
    "  --output FILE           write the points as CSV to FILE ('-': stdout)\n"
    "                          and a summary to standard output\n"
    "  --plot FILE             draw the curve (like thesis Fig. 2.5) into\n"
    "                          FILE.svg, FILE.png or FILE.pdf\n"
    "  --format text|csv       what goes to standard output without --output:\n"
    "                          csv (default; the summary when only --plot is\n"
    "                          given) or text (a table and the summary)\n"
    "  --help                  show this help\n"
    "\n"
    "Exit status: 0 ok, 2 bad input, 3 --max-pull above the traction limit,\n"
    "4 the solver did not converge, 5 an output file cannot be written.\n";

int cmd_curve(int argc, char **argv)
{
    cli_args a;
    cli_setup setup;
    const char *points_arg = NULL, *max_arg = NULL, *output_arg = NULL;
    const char *plot_arg = NULL, *format_arg = NULL;
    cli_args_init(&a, argc, argv, "drawbar curve");
    cli_setup_init(&setup);

    const cli_opt opts[] = {
        CLI_VALUE("--points", &points_arg),
        CLI_VALUE("--max-pull", &max_arg),
        CLI_VALUE("--output", &output_arg),
        CLI_VALUE("--plot", &plot_arg),
        CLI_VALUE("--format", &format_arg),
        CLI_END,
    };
    int pr = cli_setup_parse(&a, &setup, curve_usage, opts);
    if (pr >= 0)
        return pr;

    long npoints;
    int format = CLI_FORMAT_CSV;
    if (format_arg && cli_parse_format(format_arg, 3u, &format) != 0)
        return cli_usage_error(&a, "--format: '%s' is not one of text, csv",
                               format_arg);
    if ((pr = cli_points_option(&a, points_arg, &npoints)) >= 0)
        return pr;
    if (plot_arg && !cli_plot_device(plot_arg))
        return cli_usage_error(&a, "--plot: '%s': the file name must end in "
                               ".svg, .png or .pdf", plot_arg);

    int status = cli_setup_load(&setup);
    if (status != CLI_EXIT_OK)
        return status;
    const drawbar_tractor *t = &setup.tractor;

    char err[512];
    double F_max;
    if ((pr = cli_max_pull_option(&a, "--max-pull", max_arg, t->W, &F_max)) >= 0)
        return pr;

    drawbar_solver *solver = drawbar_solver_alloc(NULL);
    drawbar_point *pts = calloc((size_t)npoints, sizeof *pts);
    if (!solver || !pts) {
        drawbar_solver_free(solver);
        free(pts);
        cli_error_msg("out of memory");
        return CLI_EXIT_INTERNAL;
    }
    drawbar_curve_info info;
    memset(&info, 0, sizeof info);
    int rc = drawbar_curve(solver, t, &setup.soil_front, &setup.soil_rear,
                           (int)npoints, F_max, pts, &info);
    if (rc == DRAWBAR_ENOEQUIL && F_max > 0) {
        drawbar_point lim;
        int rl = drawbar_traction_limit(solver, t, &setup.soil_front,
                                        &setup.soil_rear, &lim);
        drawbar_solver_free(solver);
        free(pts);
        if (rl != DRAWBAR_OK)
            return cli_status_exit(rc, "curve");
        cli_no_equilibrium(t, F_max, &lim);
        return CLI_EXIT_NOEQUIL;
    }
    drawbar_solver_free(solver);
    if (rc != DRAWBAR_OK) {
        free(pts);
        return cli_status_exit(rc, "curve");
    }

    cli_point_context ctx = {setup.tractor_arg, setup.soil_front_name,
                             setup.soil_rear_name, t};
    double last = pts[npoints - 1].F_DP;
    status = CLI_EXIT_OK;

    /* The CSV is written to its temporary file now and committed only after
     * the figure: a command that fails leaves no output file at all. */
    cli_outfile o;
    if (output_arg) {
        if (cli_outfile_open(&o, output_arg, CLI_OUTFILE_STREAM, err,
                             sizeof err) != 0) {
            cli_error_msg("%s", err);
            free(pts);
            return CLI_EXIT_WRITE;
        }
        cli_point_csv_header(o.f, 0);
        for (long i = 0; i < npoints; i++)
            cli_point_csv_row(o.f, &pts[i], NULL);
    }

    if (!output_arg && format == CLI_FORMAT_CSV && (format_arg || !plot_arg)) {
        cli_point_csv_header(stdout, 0);
        for (long i = 0; i < npoints; i++)
            cli_point_csv_row(stdout, &pts[i], NULL);
    } else if (!output_arg && format == CLI_FORMAT_TEXT) {
        cli_curve_text_table(stdout, pts, (size_t)npoints);
        fputc('\n', stdout);
        cli_curve_summary(stdout, &info, (size_t)npoints, last, &ctx);
    } else if (!(output_arg && strcmp(output_arg, "-") == 0)) {
        cli_curve_summary(stdout, &info, (size_t)npoints, last, &ctx);
    }

    if (plot_arg) {
        char title[512];
        cli_setup_title(&setup, "", title, sizeof title);
        fflush(stdout);
        if (cli_plot_curve(plot_arg, pts, (size_t)npoints, &info, t->W, title,
                           err, sizeof err) != 0) {
            cli_error_msg("%s", err);
            status = CLI_EXIT_WRITE;
        }
    }
    if (output_arg)
        status = cli_output_finish(&o, status);
    free(pts);
    return cli_finish_stdout(status);
}
