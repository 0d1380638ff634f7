/*
 * cmd_drive.c -- "drawbar compare-drive": the same tractor in MFWD and in
 * 2WD (front axle disengaged, its wheels towed: M_f = 0, s_f free), eta_T
 * against F_DP/W on one plot, and the wind-up of the MFWD driveline at
 * light pulls with the power that circulates through it.
 *
 * Circulating power (drawbar_circulation_get): from (2.9) the gearbox
 * output power M_tr omega_r splits into P_f = M_f omega_f and
 * P_r = M_r omega_r; when one of them is negative (in the wind-up band the
 * rear axle skids, s_r < 0, and the ground drives it, M_r < 0) that power
 * flows back into the driveline and round through the other axle:
 * P_circ = max(0, -P_f, -P_r).  It is reported as a share of the gearbox
 * output and in kW at a travel speed.
 */
#include "cmd_field.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "outfile.h"
#include "output.h"
#include "plot.h"
#include "plot_field.h"
#include "units.h"

static const char drive_usage[] =
    "Usage: drawbar compare-drive [--tractor NAME|FILE] [--soil NAME|FILE]\n"
    "                             [options]\n"
    "\n"
    "The tractor in MFWD and in 2WD (front axle disengaged, its wheels\n"
    "towed): efficiency curves, traction limits and sweet spots side by\n"
    "side, and at light pulls the wind-up of the MFWD driveline and the\n"
    "power circulating through it.\n"
    "\n"
    "Options:\n"
    "%s"
    "  --points N              points per curve (default 51)\n"
    "  --speed V               travel speed for circulating power in kW\n"
    "                          (default 7km/h)\n"
    "  --plot FILE             eta_T against F_DP/W, both modes (.svg, .png,\n"
    "                          .pdf)\n"
    "  --format text|csv       text (default) or the curves as CSV\n"
    "  --help                  show this help\n"
    "\n"
    "(--drive is ignored here: both modes are computed.)\n"
    "Exit status: 0 ok, 2 bad input, 4 the solver did not converge, 5 an\n"
    "output file cannot be written.\n";

#define NLIGHT 9

int cmd_compare_drive(int argc, char **argv)
{
    cli_args a;
    cli_setup setup;
    const char *points_arg = NULL, *plot_arg = NULL, *format_arg = "text";
    const char *speed_arg = NULL;
    cli_args_init(&a, argc, argv, "drawbar compare-drive");
    cli_setup_init(&setup);
    const cli_opt opts[] = {
        CLI_VALUE("--points", &points_arg),
        CLI_VALUE("--plot", &plot_arg),
        CLI_VALUE("--format", &format_arg),
        CLI_VALUE("--speed", &speed_arg),
        CLI_END,
    };
    int pr = cli_setup_parse(&a, &setup, drive_usage, opts);
    if (pr >= 0)
        return pr;
    long npoints = 51;
    if (points_arg) {
        strcpy(a.name, "--points");
        if (cli_args_int(&a, points_arg, 2, 100000, &npoints) != 0)
            return CLI_EXIT_USAGE;
    }
    int format;
    if (cli_parse_format(format_arg, 3u, &format) != 0)
        return cli_usage_error(&a, "--format: '%s' is not one of text, csv",
                               format_arg);
    if (plot_arg && !cli_plot_device(plot_arg))
        return cli_usage_error(&a, "--plot: '%s': the file name must end in "
                               ".svg, .png or .pdf", plot_arg);
    char err[512];
    double v = 7.0 / 3.6;
    if (speed_arg) {
        if (cli_parse_quantity(speed_arg, "speed", &v, err, sizeof err) != 0)
            return cli_usage_error(&a, "--speed: %s", err);
        if (!(v > 0))
            return cli_usage_error(&a, "--speed: must be positive");
    }
    int status = cli_setup_load(&setup);
    if (status != CLI_EXIT_OK)
        return status;

    drawbar_tractor tm = setup.tractor, t2 = setup.tractor;
    tm.drive = DRAWBAR_DRIVE_MFWD;
    t2.drive = DRAWBAR_DRIVE_2WD;
    const drawbar_soil *sf = &setup.soil_front, *sr = &setup.soil_rear;
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    drawbar_point *pm = calloc((size_t)npoints, sizeof *pm);
    drawbar_point *p2 = calloc((size_t)npoints, sizeof *p2);
    if (!ws || !pm || !p2) {
        drawbar_solver_free(ws);
        free(pm);
        free(p2);
        cli_error_msg("out of memory");
        return CLI_EXIT_INTERNAL;
    }
    drawbar_curve_info im, i2;
    memset(&im, 0, sizeof im);
    memset(&i2, 0, sizeof i2);
    int rc = drawbar_curve(ws, &tm, sf, sr, (int)npoints, 0.0, pm, &im);
    if (rc == DRAWBAR_OK)
        rc = drawbar_curve(ws, &t2, sf, sr, (int)npoints, 0.0, p2, &i2);

    /* Light pulls: from 0 to past the wind-up band (at least 0.1 W). */
    double Fl = fmax(0.10 * tm.W, im.has_windup ? 1.25 * im.windup_F_hi : 0.0);
    Fl = fmin(Fl, 0.9 * fmin(im.traction_limit, i2.traction_limit));
    /* ... and down into the wind-up band at negative pulls (the tractor
     * pushed, e.g. by a trailer downhill), where power circulates. */
    double F0 = (im.has_windup && im.windup_F_lo < 0.0)
                    ? fmax(im.windup_F_lo, -0.25 * tm.W) : 0.0;
    drawbar_point lm[NLIGHT], l2[NLIGHT];
    int ok2[NLIGHT];
    for (int i = 0; rc == DRAWBAR_OK && i < NLIGHT; i++) {
        double F = F0 + (Fl - F0) * i / (NLIGHT - 1);
        rc = drawbar_solve(ws, &tm, sf, sr, F, i ? &lm[i - 1] : NULL, &lm[i]);
        /* 2WD at a negative pull: the rear axle brakes; may have no
         * equilibrium */
        ok2[i] = drawbar_solve(ws, &t2, sf, sr, F, NULL, &l2[i]) == DRAWBAR_OK;
    }
    /* The pull below which an axle's power is negative (circulation), by
     * bisection on the sign of min(P_f, P_r) along the MFWD equilibrium. */
    double F_circ = NAN;
    if (rc == DRAWBAR_OK) {
        drawbar_circulation c0, c1;
        drawbar_circulation_get(&tm, &lm[0], &c0);
        drawbar_circulation_get(&tm, &lm[NLIGHT - 1], &c1);
        if (c0.P_circ > 0.0 && c1.P_circ == 0.0) {
            double a0 = lm[0].F_DP, b0 = lm[NLIGHT - 1].F_DP;
            drawbar_point q = lm[0];
            for (int it = 0; it < 60 && rc == DRAWBAR_OK; it++) {
                double m = 0.5 * (a0 + b0);
                rc = drawbar_solve(ws, &tm, sf, sr, m, &q, &q);
                drawbar_circulation cm;
                drawbar_circulation_get(&tm, &q, &cm);
                if (cm.P_circ > 0.0)
                    a0 = m;
                else
                    b0 = m;
            }
            F_circ = 0.5 * (a0 + b0);
        }
    }
    drawbar_solver_free(ws);
    if (rc != DRAWBAR_OK) {
        free(pm);
        free(p2);
        return cli_status_exit(rc, "compare-drive");
    }

    if (format == CLI_FORMAT_CSV) {
        printf("drive,F_DP,F_DP_over_W,s_f,s_r,M_f,M_r,eta_T,windup,"
               "P_circ_fraction\n");
        for (int d = 0; d < 2; d++) {
            const drawbar_point *p = d ? p2 : pm;
            for (long i = 0; i < npoints; i++) {
                drawbar_circulation c;
                drawbar_circulation_get(d ? &t2 : &tm, &p[i], &c);
                printf("%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%.10g\n",
                       d ? "2wd" : "mfwd", p[i].F_DP, p[i].F_DP_over_W,
                       p[i].s_f, p[i].s_r, p[i].M_f, p[i].M_r, p[i].eta_T,
                       p[i].windup, c.fraction);
            }
        }
    } else {
        printf("Drive modes: tractor %s on %s\n", setup.tractor_arg,
               setup.soil_front_name);
        printf("                                   MFWD          2WD\n");
        printf("  traction limit             %8.2f kN  %8.2f kN\n",
               im.traction_limit * 1e-3, i2.traction_limit * 1e-3);
        printf("  sweet spot F_DP/W          %8.4f     %8.4f\n",
               im.sweet.F_DP_over_W, i2.sweet.F_DP_over_W);
        printf("  eta_T at the sweet spot    %8.2f %%   %8.2f %%\n",
               100.0 * im.sweet.eta_T, 100.0 * i2.sweet.eta_T);
        printf("  at zero pull: s_f          %8.3f %%   %8.3f %%\n",
               100.0 * pm[0].s_f, 100.0 * p2[0].s_f);
        printf("                s_r          %8.3f %%   %8.3f %%\n",
               100.0 * pm[0].s_r, 100.0 * p2[0].s_r);
        printf("                M_f          %8.1f N·m %8.2g N·m\n",
               pm[0].M_f, p2[0].M_f);
        printf("                M_r          %8.1f N·m %8.1f N·m\n",
               pm[0].M_r, p2[0].M_r);
        if (im.has_windup)
            printf("  MFWD wind-up band          %.2f .. %.2f kN (F_DP/W "
                   "%.4f .. %.4f): the front axle slips while the rear "
                   "skids\n", im.windup_F_lo * 1e-3, im.windup_F_hi * 1e-3,
                   im.windup_F_lo / tm.W, im.windup_F_hi / tm.W);
        else
            printf("  MFWD wind-up band          none (no front wheel lead)\n");
        printf("\n  Light pulls: MFWD wind-up and circulating power (kW at "
               "%.1f km/h)\n", v * 3.6);
        printf("     F_DP  F_DP/W |     MFWD: s_f     s_r      M_f      M_r "
               " P_circ  circ  eta_T |  2WD: s_r   eta_T\n");
        printf("       kN       - |             %%       %%      N·m      N·m "
               "     kW     %%      %% |        %%       %%\n");
        for (int i = 0; i < NLIGHT; i++) {
            drawbar_circulation c;
            drawbar_circulation_get(&tm, &lm[i], &c);
            double w_r = v / (tm.r_r * (1.0 - lm[i].s_r));
            /* eta_T and the share of the gearbox output mean something
             * only when the tractor pulls and the gearbox delivers */
            char eta[16] = "     -", share[16] = "    -", eta2[16] = "      -";
            if (lm[i].F_DP > 0.0) {
                snprintf(eta, sizeof eta, "%6.2f", 100.0 * lm[i].eta_T);
                snprintf(eta2, sizeof eta2, "%7.2f", 100.0 * l2[i].eta_T);
            }
            if (c.P_tr > 0.0)
                snprintf(share, sizeof share, "%5.1f", 100.0 * c.fraction);
            printf("  %7.2f %7.4f | %13.3f %7.3f %8.1f %8.1f %7.2f %s "
                   "%s |", lm[i].F_DP * 1e-3, lm[i].F_DP_over_W,
                   100.0 * lm[i].s_f, 100.0 * lm[i].s_r, lm[i].M_f,
                   lm[i].M_r, c.P_circ * w_r * 1e-3, share, eta);
            if (ok2[i])
                printf(" %8.3f %s", 100.0 * l2[i].s_r, eta2);
            else
                printf(" %16s", "no equilibrium");
            printf("%s\n", lm[i].windup ? "  wind-up" : "");
        }
        if (isfinite(F_circ))
            printf("\n  In MFWD an axle's power is negative (it is driven by "
                   "the ground and\n  power circulates) below a pull of "
                   "%.2f kN (F_DP/W = %.4f).\n", F_circ * 1e-3,
                   F_circ / tm.W);
        else if (im.has_windup)
            printf("\n  No axle's power is negative in this range: the "
                   "skidding axle still carries\n  a driving torque, so "
                   "the wind-up strains the driveline without power "
                   "flowing back.\n");
        printf("\n  Circulating power: the power of the axle whose torque "
               "opposes its rotation\n  (P_circ = max(0, -M_f omega_f, "
               "-M_r omega_r), from (2.9)), which flows back\n  into the "
               "driveline and round through the other axle.\n");
    }
    status = CLI_EXIT_OK;
    if (plot_arg) {
        char title[512];
        snprintf(title, sizeof title, "tractor %s on %s: MFWD and 2WD",
                 setup.tractor_arg, setup.soil_front_name);
        fflush(stdout);
        double w0 = im.has_windup ? im.windup_F_lo / tm.W : 0.0;
        double w1 = im.has_windup ? im.windup_F_hi / tm.W : 0.0;
        if (cli_plot_drive_compare(plot_arg, pm, (size_t)npoints, p2,
                                   (size_t)npoints, w0, w1, title, err,
                                   sizeof err) != 0) {
            cli_error_msg("%s", err);
            status = CLI_EXIT_WRITE;
        }
    }
    free(pm);
    free(p2);
    return cli_finish_stdout(status);
}
