/*
 * cmd_show.c -- "drawbar show tractor|soil NAME|FILE": print an input,
 * after any --set overrides, as an INI file that the loaders read back.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "outfile.h"

static const char show_usage[] =
    "Usage: drawbar show tractor NAME|FILE [--set KEY=VALUE ...] [--output FILE]\n"
    "       drawbar show soil NAME|FILE [--set KEY=VALUE ...] [--output FILE]\n"
    "\n"
    "Print a tractor or soil (a preset or an INI file) as an INI file with a\n"
    "comment per key, after applying the --set overrides: a starting point\n"
    "for an input file of your own.\n"
    "\n"
    "Options:\n"
    "  --set KEY=VALUE   override one parameter (repeatable)\n"
    "  --output FILE     write to FILE instead of standard output\n"
    "  --help            show this help\n";

/* Equal inputs, parameter by parameter (the structs have padding, so
 * memcmp would compare indeterminate bytes). */
static int soil_same(const drawbar_soil *a, const drawbar_soil *b)
{
    size_t n;
    const drawbar_param *p = drawbar_soil_params(&n);
    for (size_t i = 0; i < n; i++) {
        double x, y;
        if (p[i].kind != DRAWBAR_PARAM_PRIMARY)
            continue;
        if (drawbar_soil_get(a, p[i].name, &x) || drawbar_soil_get(b, p[i].name, &y)
            || !(x == y || (isnan(x) && isnan(y))))
            return 0;
    }
    return 1;
}

static int tractor_same(const drawbar_tractor *a, const drawbar_tractor *b)
{
    size_t n;
    const drawbar_param *p = drawbar_tractor_params(&n);
    if (a->drive != b->drive || a->wheel_model != b->wheel_model)
        return 0;
    for (size_t i = 0; i < n; i++) {
        double x, y;
        if (p[i].kind != DRAWBAR_PARAM_PRIMARY)
            continue;
        if (drawbar_tractor_get(a, p[i].name, &x) || drawbar_tractor_get(b, p[i].name, &y)
            || !(x == y || (isnan(x) && isnan(y))))
            return 0;
    }
    return 1;
}

int cmd_show(int argc, char **argv)
{
    cli_args a;
    const char *what = NULL, *name = NULL, *output_arg = NULL;
    const char *sets[CLI_MAX_SETS];
    int nsets = 0;
    cli_args_init(&a, argc, argv, "drawbar show");

    while (cli_args_next(&a)) {
        if (a.positional) {
            if (!what)
                what = a.arg;
            else if (!name)
                name = a.arg;
            else
                return cli_args_unknown(&a);
        } else if (cli_args_is(&a, "--help") || cli_args_is(&a, "-h")) {
            if (cli_args_flag(&a))
                return CLI_EXIT_USAGE;
            fputs(show_usage, stdout);
            return cli_finish_stdout(CLI_EXIT_OK);
        } else if (cli_args_is(&a, "--set")) {
            if (nsets >= CLI_MAX_SETS)
                return cli_usage_error(&a, "too many --set options");
            if (!(sets[nsets++] = cli_args_value(&a)))
                return CLI_EXIT_USAGE;
        } else if (cli_args_is(&a, "--output")) {
            if (!(output_arg = cli_args_value(&a)))
                return CLI_EXIT_USAGE;
        } else {
            return cli_args_unknown(&a);
        }
    }
    int is_tractor = what && strcmp(what, "tractor") == 0;
    int is_soil = what && strcmp(what, "soil") == 0;
    if (!is_tractor && !is_soil)
        return cli_usage_error(&a, "say what to show: 'drawbar show tractor "
                               "NAME|FILE' or 'drawbar show soil NAME|FILE'");
    if (!name)
        return cli_usage_error(&a, "which %s? e.g. 'drawbar show %s %s' "
                               "(see 'drawbar presets')", what, what,
                               is_tractor ? "standard" : "lete-sand");

    drawbar_tractor_file tf;
    drawbar_soil front, rear;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_tractor_file_init(&tf);
    int rc = is_tractor ? drawbar_tractor_file_load(name, &tf, &err)
                        : drawbar_soil_load(name, &front, &err);
    if (rc != DRAWBAR_OK) {
        cli_error_msg("%s", err.message);
        return CLI_EXIT_USAGE;
    }
    drawbar_tractor t = tf.tractor;
    if (is_tractor) {
        (void)drawbar_soil_preset_get("lete-sand", &front);
    } else {
        (void)drawbar_tractor_preset_get("standard", &t);
    }
    drawbar_tractor t0 = t, all_t = t;
    drawbar_soil s0 = front, all_f = front, all_r = front;
    /* the whole list first: conflicts, and derived keys after the rest */
    if (drawbar_apply_sets(sets, (size_t)nsets, &all_t, &all_f, &all_r, &err)
        != DRAWBAR_OK) {
        cli_error_msg("%s", err.message);
        return CLI_EXIT_USAGE;
    }
    for (int i = 0; i < nsets; i++) {
        drawbar_soil before = front;
        rear = front;
        if (drawbar_apply_set(sets[i], &t, &front, &rear, &err) != DRAWBAR_OK) {
            cli_error_msg("%s", err.message);
            return CLI_EXIT_USAGE;
        }
        /* A --set of the other kind of input (or of the rear soil only)
         * would be silently lost: refuse it. */
        int rear_only = soil_same(&before, &front) && !soil_same(&before, &rear);
        if (is_tractor ? !soil_same(&s0, &front) || rear_only
                       : !tractor_same(&t0, &t) || rear_only)
            return cli_usage_error(&a, "--set %s: not a %s parameter", sets[i],
                                   what);
    }
    t = all_t; /* the values of the whole list (derived keys last) */
    front = all_f;
    drawbar_error cerr_;
    if (is_tractor ? drawbar_tractor_check(&t, &cerr_)
                   : drawbar_soil_check(&front, &cerr_)) {
        cli_error_msg("%s %s: %s", what, name, cerr_.message);
        return CLI_EXIT_USAGE;
    }

    cli_outfile o;
    char werr[512];
    FILE *f = stdout;
    if (output_arg) {
        if (cli_outfile_open(&o, output_arg, CLI_OUTFILE_STREAM, werr,
                             sizeof werr) != 0) {
            cli_error_msg("%s", werr);
            return CLI_EXIT_WRITE;
        }
        f = o.f;
    }
    if (nsets > 0) {
        fprintf(f, "; %s %s with", what, name);
        for (int i = 0; i < nsets; i++)
            fprintf(f, " --set %s", sets[i]);
        fputc('\n', f);
    }
    /* The preset's notes on derived values hold only without overrides. */
    tf.tractor = t;
    if (is_tractor)
        rc = drawbar_tractor_file_write(f, &tf, nsets ? NULL
                                        : cli_find_tractor_preset(name), NULL);
    else
        rc = drawbar_soil_write(f, &front, nsets ? NULL
                                : cli_find_soil_preset(name), NULL);
    if (output_arg) {
        if (rc != 0) {
            cli_outfile_abort(&o);
            cli_error_msg("cannot write '%s'", output_arg);
            return CLI_EXIT_WRITE;
        }
        if (cli_outfile_commit(&o, werr, sizeof werr) != 0) {
            cli_error_msg("%s", werr);
            return CLI_EXIT_WRITE;
        }
        return CLI_EXIT_OK;
    }
    if (rc != 0) {
        cli_error_msg("cannot write to standard output");
        return CLI_EXIT_WRITE;
    }
    return cli_finish_stdout(CLI_EXIT_OK);
}
