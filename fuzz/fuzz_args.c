/*
 * fuzz_args.c -- the option parser (cli_args_*), the shared tractor and
 * soil options (cli_setup_option, --set through drawbar_apply_set) and the
 * value parsers the subcommands use, on an arbitrary argument vector.
 *
 * Input layout: the arguments separated by NUL bytes (at most 64); the
 * subcommand name "fuzz" is prepended as argv[0].  Every option of the
 * subcommands is recognised and its value parsed the way the subcommand
 * parses it; files are never opened (a --tractor or --soil that is not a
 * preset is not loaded), so no input can make the target read or write
 * outside its own memory.
 *
 * Properties: the parser never reads past argv; a loaded setup passes the
 * library's checks; every parsed number is finite.
 */
#include "fuzz_common.h"

#include "args.h"
#include "commands.h"

#define FUZZ_MAX_ARGS 64

/* Options taking a quantity, and the dimension of their value. */
static const struct {
    const char *name, *dimension;
} quantity_opts[] = {
    {"--engine-speed", "angular_speed"}, {"--speed", "speed"},
    {"--radius", "length"},              {"--width", "length"},
    {"--load", "force"},                 {"--max-pull", "force"},
    {"--max-mass", "mass"},              {"--front-carrier", "length"},
    {"--rear-ballast", "length"},        {"--min-front-share", "ratio"},
    {"--delta", "none"},
};
/* Options taking an integer. */
static const char *const int_opts[] = {"--points", "--levels", "--threads",
                                       "--kmopt-levels"};
/* Options taking a string the subcommand interprets itself. */
static const char *const string_opts[] = {
    "--format", "--output", "--out", "--plot", "--plot-format", "--slip",
    "--vary",   "--gradient", "--regressors"};
/* Flags. */
static const char *const flag_opts[] = {"--help", "-h", "--quiet",
                                        "--no-plots"};

#define N_OF(a) (sizeof(a) / sizeof((a)[0]))

/* One pass over the arguments; returns 0 or the exit status of an error. */
static int parse(int argc, char **argv, cli_setup *setup)
{
    cli_args a;
    cli_args_init(&a, argc, argv, "drawbar fuzz");
    while (cli_args_next(&a)) {
        FUZZ_ASSERT(a.i >= 1 && a.i < argc);
        FUZZ_ASSERT(memchr(a.name, '\0', sizeof a.name) != NULL);
        int r = cli_setup_option(setup, &a);
        if (r < 0)
            return CLI_EXIT_USAGE;
        if (r > 0)
            continue;
        if (a.positional)
            continue; /* e.g. "show tractor NAME" */
        int done = 0;
        for (size_t k = 0; k < N_OF(flag_opts) && !done; k++)
            if (cli_args_is(&a, flag_opts[k])) {
                if (cli_args_flag(&a))
                    return CLI_EXIT_USAGE;
                done = 1;
            }
        for (size_t k = 0; k < N_OF(int_opts) && !done; k++)
            if (cli_args_is(&a, int_opts[k])) {
                const char *v = cli_args_value(&a);
                long n;
                if (!v || cli_args_int(&a, v, 1, 100000, &n))
                    return CLI_EXIT_USAGE;
                FUZZ_ASSERT(n >= 1 && n <= 100000);
                done = 1;
            }
        for (size_t k = 0; k < N_OF(quantity_opts) && !done; k++)
            if (cli_args_is(&a, quantity_opts[k].name)) {
                const char *v = cli_args_value(&a);
                double x;
                if (!v || cli_quantity_option(&a, quantity_opts[k].name, v,
                                              quantity_opts[k].dimension, &x)
                              >= 0)
                    return CLI_EXIT_USAGE;
                FUZZ_ASSERT(isfinite(x));
                done = 1;
            }
        for (size_t k = 0; k < N_OF(string_opts) && !done; k++)
            if (cli_args_is(&a, string_opts[k])) {
                if (!cli_args_value(&a))
                    return CLI_EXIT_USAGE;
                done = 1;
            }
        if (!done && cli_args_is(&a, "--pull")) {
            const char *v = cli_args_value(&a);
            double F;
            if (!v || cli_pull_option(&a, "--pull", v, 87.2e3, &F) >= 0)
                return CLI_EXIT_USAGE;
            FUZZ_ASSERT(isfinite(F));
            done = 1;
        }
        if (!done)
            return cli_args_unknown(&a);
    }
    return 0;
}

static int is_preset_or_null(const char *name, int tractor)
{
    if (!name)
        return 1;
    return tractor ? cli_find_tractor_preset(name) != NULL
                   : cli_find_soil_preset(name) != NULL;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = fuzz_strndup(data, size);
    char *argv[FUZZ_MAX_ARGS + 2];
    int argc = 0;
    char name[] = "fuzz";
    argv[argc++] = name;
    /* Split at NUL bytes: the last piece ends at the NUL fuzz_strndup adds. */
    size_t start = 0;
    for (size_t i = 0; i <= size && argc <= FUZZ_MAX_ARGS; i++)
        if (buf[i] == '\0') {
            argv[argc++] = buf + start;
            start = i + 1;
        }
    argv[argc] = NULL;

    cli_setup setup;
    cli_setup_init(&setup);
    if (parse(argc, argv, &setup) == 0 &&
        is_preset_or_null(setup.tractor_arg, 1) &&
        is_preset_or_null(setup.soil_arg, 0) &&
        is_preset_or_null(setup.soil_front_arg, 0) &&
        is_preset_or_null(setup.soil_rear_arg, 0) &&
        cli_setup_load(&setup) == CLI_EXIT_OK) {
        FUZZ_ASSERT(drawbar_tractor_check(&setup.tractor, NULL) == DRAWBAR_OK);
        FUZZ_ASSERT(drawbar_soil_check(&setup.soil_front, NULL) == DRAWBAR_OK);
        FUZZ_ASSERT(drawbar_soil_check(&setup.soil_rear, NULL) == DRAWBAR_OK);
    }
    free(buf);
    return 0;
}
