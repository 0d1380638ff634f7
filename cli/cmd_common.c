/*
 * cmd_common.c -- what the subcommands share: selecting the tractor and
 * soils (--tractor, --soil, --soil-front, --soil-rear, --set), mapping
 * library statuses to exit statuses, parsing pulls.
 */
#define _POSIX_C_SOURCE 200809L
#include "commands.h"

#include <ctype.h>
#include <stddef.h>
#include <errno.h>
#include <signal.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "drawbar_io.h"
#include "output.h"
#include "plot.h"

const char cli_setup_help[] =
    "  --tractor NAME|FILE     tractor preset or INI file (default: standard)\n"
    "  --soil NAME|FILE        soil under all tyres (default: the tractor\n"
    "                          preset's test soil, else lete-sand)\n"
    "  --soil-front NAME|FILE  soil under the front tyres (overrides --soil)\n"
    "  --soil-rear NAME|FILE   soil under the rear tyres (overrides --soil)\n"
    "  --set KEY=VALUE         override one parameter after loading, e.g.\n"
    "                          --set K_M=0.6 --set h=500mm --set front.c=1kPa\n"
    "                          (repeatable; see 'drawbar show tractor standard')\n"
    "  --drive mfwd|2wd        drive mode: mfwd (default, front axle driven\n"
    "                          through the lead) or 2wd (front axle disengaged,\n"
    "                          its wheels towed: M_f = 0)\n"
    "  --wheel-model NAME      tyre model: wong-reece (default), brixius,\n"
    "                          wismer-luth, zoz or schreiber (cone-index models:\n"
    "                          the soil needs CI, e.g. --set CI=800kPa);\n"
    "                          overrides the tractor file's wheel_model key\n";

/* --drive MODE is kept among the --set overrides as the pseudo-key
 * "drive=MODE" (so that it applies in command-line order, and --set
 * drive=2wd works too); cli_setup_load applies it to the tractor. */
static const char drive_mfwd[] = "drive=mfwd";
static const char drive_2wd[] = "drive=2wd";

void cli_setup_init(cli_setup *s)
{
    memset(s, 0, sizeof *s);
    s->tractor_arg = "standard";
}

/* --drive MODE, kept as a --set "drive=MODE": 1 taken or -1 (printed). */
static int drive_option(cli_setup *s, cli_args *a)
{
    const char *v = cli_args_value(a);
    if (!v)
        return -1;
    int d = drawbar_drive_index(v);
    if (d < 0) {
        cli_usage_error(a, "--drive: '%s' is not a drive mode: allowed "
                        "mfwd, 2wd", v);
        return -1;
    }
    if (s->nsets >= CLI_MAX_SETS) {
        cli_usage_error(a, "too many --set and --drive options (at most "
                        "%d)", CLI_MAX_SETS);
        return -1;
    }
    s->sets[s->nsets++] = d == DRAWBAR_DRIVE_2WD ? drive_2wd : drive_mfwd;
    return 1;
}

/* An option that takes one value, and where it goes: the const char * at
 * offset in its struct; bit selects it (see find_slot). */
typedef struct {
    const char *name;
    unsigned bit;
    size_t offset;
} value_option;

/* The slot in base of the entry of t[0..n-1] named as the current option
 * of a, among those whose bit is in mask; NULL when there is none. */
static const char **find_slot(const cli_args *a, void *base,
                              const value_option *t, size_t n, unsigned mask)
{
    for (size_t i = 0; base && i < n; i++)
        if ((mask & t[i].bit) && cli_args_is(a, t[i].name))
            return (const char **)(void *)((char *)base + t[i].offset);
    return NULL;
}

/* Take the value of the current option into *slot (when not NULL): 1
 * taken, 0 no slot, -1 a missing value (printed). */
static int take_value(cli_args *a, const char **slot)
{
    if (!slot)
        return 0;
    return (*slot = cli_args_value(a)) ? 1 : -1;
}

/* The setup options that take one value. */
static const value_option setup_values[] = {
    {"--tractor", 1u, offsetof(cli_setup, tractor_arg)},
    {"--soil", 1u, offsetof(cli_setup, soil_arg)},
    {"--soil-front", 1u, offsetof(cli_setup, soil_front_arg)},
    {"--soil-rear", 1u, offsetof(cli_setup, soil_rear_arg)},
    {"--wheel-model", 1u, offsetof(cli_setup, wheel_model_arg)},
};

int cli_setup_option(cli_setup *s, cli_args *a)
{
    const char **slot = find_slot(a, s, setup_values,
                                  sizeof setup_values / sizeof setup_values[0],
                                  1u);
    if (slot)
        return take_value(a, slot);
    if (cli_args_is(a, "--drive"))
        return drive_option(s, a);
    if (!cli_args_is(a, "--set"))
        return 0;
    if (s->nsets >= CLI_MAX_SETS) {
        cli_usage_error(a, "too many --set options (at most %d)", CLI_MAX_SETS);
        return -1;
    }
    return (s->sets[s->nsets++] = cli_args_value(a)) ? 1 : -1;
}

/* The record called name in a table of n records of size bytes whose
 * first member is their name (the preset tables), or NULL. */
static const void *find_named(const void *table, size_t n, size_t size,
                              const char *name)
{
    for (size_t i = 0; table && i < n; i++) {
        const char *rec = (const char *)table + i * size;
        const char *rname;
        memcpy(&rname, rec, sizeof rname);
        if (rname && strcmp(rname, name) == 0)
            return rec;
    }
    return NULL;
}

const drawbar_tractor_preset *cli_find_tractor_preset(const char *name)
{
    size_t n = 0;
    const drawbar_tractor_preset *p = drawbar_tractor_presets(&n);
    return find_named(p, n, sizeof *p, name);
}

const drawbar_soil_preset *cli_find_soil_preset(const char *name)
{
    return drawbar_soil_preset_find(name);
}

/* Print an input error; the library's messages are complete already, we
 * only add the program prefix when they lack it. */
static void print_input_error(const drawbar_error *err)
{
    if (strncmp(err->message, "drawbar", 7) == 0)
        fprintf(stderr, "%s\n", err->message);
    else
        fprintf(stderr, "drawbar: %s\n", err->message);
}

/* The soils of s: --soil-front / --soil-rear, else --soil, else the
 * library's default soil of --tractor (drawbar_tractor_default_soil: the
 * preset's test soil, else lete-sand, also for a tractor file). */
static int load_soils(cli_setup *s, drawbar_error *err)
{
    const char *both = s->soil_arg ? s->soil_arg
                                   : drawbar_tractor_default_soil(s->tractor_arg);
    s->soil_front_name = s->soil_front_arg ? s->soil_front_arg : both;
    s->soil_rear_name = s->soil_rear_arg ? s->soil_rear_arg : both;
    if (drawbar_soil_load(s->soil_front_name, &s->soil_front, err) != DRAWBAR_OK
        || drawbar_soil_load(s->soil_rear_name, &s->soil_rear, err) != DRAWBAR_OK) {
        print_input_error(err);
        return CLI_EXIT_USAGE;
    }
    return CLI_EXIT_OK;
}

/* The whole-object checks after the overrides. */
static int check_setup(const cli_setup *s)
{
    drawbar_error cerr_ = DRAWBAR_ERROR_INIT;
    if (drawbar_tractor_check(&s->tractor, &cerr_) != DRAWBAR_OK) {
        cli_error_msg("tractor %s: %s", s->tractor_arg, cerr_.message);
        return CLI_EXIT_USAGE;
    }
    if (drawbar_soil_check(&s->soil_front, &cerr_) != DRAWBAR_OK) {
        cli_error_msg("front soil %s: %s", s->soil_front_name, cerr_.message);
        return CLI_EXIT_USAGE;
    }
    if (drawbar_soil_check(&s->soil_rear, &cerr_) != DRAWBAR_OK) {
        cli_error_msg("rear soil %s: %s", s->soil_rear_name, cerr_.message);
        return CLI_EXIT_USAGE;
    }
    /* the Wong-Reece wheel needs the Bekker parameters under every tyre */
    if (s->tractor.wheel_model == DRAWBAR_WHEEL_WONG_REECE) {
        const drawbar_soil *so[2] = {&s->soil_front, &s->soil_rear};
        const char *nm[2] = {s->soil_front_name, s->soil_rear_name};
        for (int i = 0; i < 2; i++)
            if (drawbar_soil_model_check(so[i], DRAWBAR_WHEEL_WONG_REECE,
                                         &cerr_) != DRAWBAR_OK) {
                cli_error_msg("%s soil %s: %s", i ? "rear" : "front", nm[i],
                              cerr_.message);
                return CLI_EXIT_USAGE;
            }
    }
    /* the empirical tyre models need a cone index under every tyre */
    if (s->tractor.wheel_model != DRAWBAR_WHEEL_WONG_REECE) {
        const drawbar_soil *so[2] = {&s->soil_front, &s->soil_rear};
        const char *nm[2] = {s->soil_front_name, s->soil_rear_name};
        for (int i = 0; i < 2; i++) {
            if (!(so[i]->CI > 0.0)) {
                cli_error_msg("%s soil %s: CI: the %s tyre model needs a cone "
                              "index: add CI to the soil file or --set "
                              "CI=800kPa", i ? "rear" : "front", nm[i],
                              drawbar_wheel_model_name(s->tractor.wheel_model));
                return CLI_EXIT_USAGE;
            }
        }
    }
    if (s->tractor.wheel_model == DRAWBAR_WHEEL_ZOZ)
        fprintf(stderr, "drawbar: warning: the zoz model (Zoz & Brixius 1979) "
                        "is fitted to tyres on concrete, not on soil\n");
    return CLI_EXIT_OK;
}

int cli_setup_step(cli_setup *s)
{
    int status = cli_setup_load(s);
    return status == CLI_EXIT_OK ? -1 : status;
}

int cli_setup_load(cli_setup *s)
{
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_tractor_file tf;
    if (drawbar_tractor_file_load(s->tractor_arg, &tf, &err) != DRAWBAR_OK) {
        print_input_error(&err);
        return CLI_EXIT_USAGE;
    }
    s->tractor = tf.tractor;
    s->has_ballast = tf.has_ballast;
    s->ballast = tf.ballast;
    s->tractor_preset = cli_find_tractor_preset(s->tractor_arg);
    if (s->wheel_model_arg) {
        int m = drawbar_wheel_model_index(s->wheel_model_arg);
        if (m < 0) {
            cli_error_msg("--wheel-model: '%s' is not a wheel model: one of "
                          "wong-reece, brixius, wismer-luth, zoz, schreiber",
                          s->wheel_model_arg);
            return CLI_EXIT_USAGE;
        }
        s->tractor.wheel_model = m;
    }
    int rc = load_soils(s, &err);
    if (rc != CLI_EXIT_OK)
        return rc;
    if (drawbar_apply_sets(s->sets, (size_t)s->nsets, &s->tractor,
                           &s->soil_front, &s->soil_rear, &err) != DRAWBAR_OK) {
        print_input_error(&err);
        return CLI_EXIT_USAGE;
    }
    return check_setup(s);
}

int cli_status_exit(int status, const char *what)
{
    return cli_status_exit_e(status, what, NULL);
}

int cli_status_exit_e(int status, const char *what, const drawbar_error *e)
{
    if (e && e->status == status && e->message[0])
        cli_error_msg("%s: %s", what, e->message);
    else
        cli_error_msg("%s: %s", what, drawbar_strerror(status));
    switch (status) {
    case DRAWBAR_OK:
        return CLI_EXIT_OK;
    case DRAWBAR_EINVAL:
    case DRAWBAR_EUNKNOWN:
        return CLI_EXIT_USAGE;
    case DRAWBAR_ENOEQUIL:
    case DRAWBAR_ERANGE:
        return CLI_EXIT_NOEQUIL;
    case DRAWBAR_ENOCONV:
    case DRAWBAR_EPHYS:
        return CLI_EXIT_NOCONV;
    default:
        return CLI_EXIT_INTERNAL;
    }
}

int cli_finish_stdout(int status)
{
    errno = 0;
    int bad = ferror(stdout);
    int e = errno;
    if (fflush(stdout) != 0) {
        bad = 1;
        e = errno;
    }
    if (bad) {
        cli_error_msg("cannot write to standard output: %s",
                      e ? strerror(e) : "write error");
        return CLI_EXIT_WRITE;
    }
    return status;
}

/* Format a force in kN with the fewest decimals (1..4) at which a and b
 * differ, so that a message never reads "33.1 kN is above 33.1 kN". */
static int kn_decimals(double a, double b)
{
    for (int d = 1; d < 9; d++) {
        char sa[64], sb[64];
        snprintf(sa, sizeof sa, "%.*f", d, a * 1e-3);
        snprintf(sb, sizeof sb, "%.*f", d, b * 1e-3);
        if (strcmp(sa, sb) != 0)
            return d;
    }
    return 9;
}

void cli_no_equilibrium(const drawbar_tractor *t, double F,
                        const drawbar_point *lim)
{
    if (F > lim->F_DP) {
        int d = kn_decimals(F, lim->F_DP);
        cli_error_msg("no equilibrium: %.*f kN is above the traction limit of "
                      "%.*f kN (F_DP/W = %.3f) for this tractor on this soil%s",
                      d, F * 1e-3, d, lim->F_DP * 1e-3, lim->F_DP_over_W,
                      drawbar_front_unloaded(t, lim)
                          ? ": there the front axle is unloaded (the tractor "
                            "would rear up) -- move mass forward (lower K_M) "
                            "or hitch lower"
                          : "");
    } else {
        cli_error_msg("no equilibrium at a pull of %.3f kN for this tractor "
                      "on this soil (traction limit %.3f kN)",
                      F * 1e-3, lim->F_DP * 1e-3);
    }
}

/* The shared options: their names, bits and where their values go. */
static const value_option shared_opts[] = {
    {"--pull", CLI_O_PULL, offsetof(cli_common, pull)},
    {"--format", CLI_O_FORMAT, offsetof(cli_common, format)},
    {"--points", CLI_O_POINTS, offsetof(cli_common, points)},
    {"--max-pull", CLI_O_MAX_PULL, offsetof(cli_common, max_pull)},
    {"--output", CLI_O_OUTPUT, offsetof(cli_common, output)},
    {"--plot", CLI_O_PLOT, offsetof(cli_common, plot)},
    {"--speed", CLI_O_SPEED, offsetof(cli_common, speed)},
    {"--engine-speed", CLI_O_ENGINE_SPEED, offsetof(cli_common, engine_speed)},
};

/* Take the current argument if it is one of opts[0..n-1], into the state
 * at base: 1 taken, 0 not one of them, -1 a usage error (printed). */
static int take_option(cli_args *a, char *base, const cli_opt *opts,
                       size_t n)
{
    size_t i = 0;
    while (i < n && (a->positional ? opts[i].kind != CLI_OPT_POSITIONAL
                                   : !cli_args_is(a, opts[i].name)))
        i++;
    if (i == n)
        return 0;
    const cli_opt *o = &opts[i];
    const char **values = (const char **)(void *)(base + o->at);
    int *count = (int *)(void *)(base + o->count);
    switch (o->kind) {
    case CLI_OPT_POSITIONAL:
        if (*count >= o->max)
            return 0;
        values[(*count)++] = a->arg;
        return 1;
    case CLI_OPT_FLAG:
        if (cli_args_flag(a))
            return -1;
        *(int *)(void *)(base + o->at) = 1;
        return 1;
    case CLI_OPT_LIST:
        if (*count >= o->max) {
            cli_usage_error(a, o->full, o->max);
            return -1;
        }
        return take_value(a, &values[(*count)++]);
    default:
        return take_value(a, values);
    }
}

int cli_parse(const cli_syntax *syn, void *state, cli_setup *s)
{
    cli_args *a = state;
    cli_common *c = syn->shared ? (cli_common *)(void *)((char *)state
                                                         + syn->shared_at)
                                : NULL;
    while (cli_args_next(a)) {
        int r = s ? cli_setup_option(s, a) : 0;
        if (r == 0)
            r = take_value(a, find_slot(a, c, shared_opts,
                                        CLI_NOPTS(shared_opts), syn->shared));
        if (r == 0)
            r = take_option(a, state, syn->opts, syn->nopts);
        if (r < 0)
            return CLI_EXIT_USAGE;
        if (r > 0)
            continue;
        if (cli_args_is(a, "--help") || cli_args_is(a, "-h")) {
            if (cli_args_flag(a))
                return CLI_EXIT_USAGE;
            if (s)
                printf(syn->usage, cli_setup_help);
            else
                fputs(syn->usage, stdout);
            return cli_finish_stdout(CLI_EXIT_OK);
        }
        return cli_args_unknown(a);
    }
    return -1;
}

int cli_one_speed(cli_args *a, const cli_common *c)
{
    if (c->engine_speed && c->speed)
        return cli_usage_error(a, "give either --engine-speed or --speed, "
                               "not both");
    return -1;
}

drawbar_solver *cli_solver_new(int ok)
{
    drawbar_solver *solver = ok ? drawbar_solver_alloc(NULL) : NULL;
    if (!solver)
        cli_error_msg("out of memory");
    return solver;
}

int cli_solver_end(drawbar_solver *solver, int rc, const char *what)
{
    int status = -1;
    if (rc != DRAWBAR_OK)
        status = cli_status_exit_e(rc, what, drawbar_solver_error(solver));
    drawbar_solver_free(solver);
    return status;
}

void *cli_alloc_run(size_t size)
{
    void *p = calloc(1, size);
    if (!p)
        cli_error_msg("out of memory");
    return p;
}

int cli_load_setup(void *state)
{
    (void)state; /* a mark in a list of steps: cli_run_steps loads the setup */
    cli_error_msg("internal error: CLI_LOAD_SETUP without a setup");
    return CLI_EXIT_INTERNAL;
}

int cli_run_steps(const cli_step *steps, size_t n, void *state,
                  cli_setup *setup)
{
    int status = -1;
    for (size_t i = 0; status < 0 && i < n && steps[i]; i++)
        status = steps[i] == CLI_LOAD_SETUP && setup ? cli_setup_step(setup)
                                                     : steps[i](state);
    return status;
}

/* The steps of c before its last (every step when alone), then rank 0's
 * verdict for every rank (stream_drive.h), then the last step. */
static int run_steps_comm(const cli_command *c, void *state, cli_setup *setup,
                          int status, const cli_comm *comm)
{
    size_t n = 0;
    while (n < CLI_MAX_STEPS && c->steps[n])
        n++;
    size_t before = comm && comm->size > 1 && n > 0 ? n - 1 : n;
    if (status < 0)
        status = cli_run_steps(c->steps, before, state, setup);
    if (before == n)
        return status;
    int go = status;
    if (cli_comm_bcast(comm, &go) != 0)
        go = CLI_EXIT_INTERNAL;
    if (cli_comm_rank(comm) != 0 && go >= 0 && status < 0)
        status = go;
    if (status < 0)
        status = c->steps[n - 1](state);
    return status;
}

int cli_run_command_comm(const cli_command *c, int argc, char **argv,
                         const cli_comm *comm, size_t comm_at)
{
    char *state = cli_alloc_run(c->size);
    if (!state)
        return CLI_EXIT_INTERNAL;
    cli_args_init((cli_args *)(void *)state, argc, argv, c->name);
    if (comm)
        *(const cli_comm **)(void *)(state + comm_at) = comm;
    cli_setup *setup = NULL;
    if (c->setup != CLI_NO_SETUP) {
        setup = (cli_setup *)(void *)(state + c->setup);
        cli_setup_init(setup);
    }
    int status = cli_parse(&c->syntax, state, setup);
    status = run_steps_comm(c, state, setup, status, comm);
    if (status < 0 && cli_comm_rank(comm) != 0)
        status = CLI_EXIT_OK;
    if (status < 0)
        status = cli_finish_stdout(c->output ? c->output(state) : CLI_EXIT_OK);
    if (c->cleanup)
        c->cleanup(state);
    free(state);
    return status;
}

int cli_run_command(const cli_command *c, int argc, char **argv)
{
    return cli_run_command_comm(c, argc, argv, NULL, 0);
}

int cli_quantity_option(cli_args *a, const char *name, const char *text,
                        const char *dimension, double *value)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (drawbar_quantity_parse(text, dimension, value, &e) != DRAWBAR_OK)
        return cli_usage_error(a, "%s: %s", name, e.message);
    return -1;
}

int cli_pull_option(cli_args *a, const char *name, const char *text, double W,
                    double *F)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (drawbar_pull_parse(text, W, F, &e) != DRAWBAR_OK)
        return cli_usage_error(a, "%s: %s", name, e.message);
    return -1;
}

/* pr, the status of parsing option name into v; when that went on (-1),
 * v must be positive. */
static int must_be_positive(cli_args *a, const char *name, int pr, double v)
{
    if (pr < 0 && !(v > 0))
        return cli_usage_error(a, "%s: must be positive", name);
    return pr;
}

int cli_positive_option(cli_args *a, const char *name, const char *text,
                        const char *dimension, double *value)
{
    int pr = cli_quantity_option(a, name, text, dimension, value);
    return must_be_positive(a, name, pr, *value);
}

int cli_width_option(cli_args *a, const char *text, double *width)
{
    int pr = cli_quantity_option(a, "--working-width", text, "length", width);
    if (pr >= 0)
        return pr;
    if (!(*width > 0 && *width < 100))
        return cli_usage_error(a, "--working-width: must be above 0 and "
                               "below 100 m");
    return -1;
}

/* ---- --depths (drawbar compaction, drawbar ballast --profile) ---- */

/* The field of *p up to sep (or the end), terminated; *p past it, NULL
 * after the last field. */
static char *next_field(char **p, char sep)
{
    char *f = *p, *e = strchr(f, sep);
    if (e) {
        *e = '\0';
        *p = e + 1;
    } else {
        *p = NULL;
    }
    return f;
}

/* One depth of --depths (a length, a bare number in m) into *z: -1, else
 * the exit status. */
static int depth_value(cli_args *a, const char *field, double *z)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (!*field)
        return cli_usage_error(a, "--depths: an empty depth (give a list "
                               "0.1,0.3,0.5 or FROM:TO:STEP 0.2:1.0:0.1)");
    if (drawbar_quantity_parse(field, "length", z, &e) != DRAWBAR_OK)
        return cli_usage_error(a, "--depths: %s", e.message);
    return -1;
}

/* FROM:TO:STEP in buf into z[0 .. *nz - 1]: -1, else the exit status. */
static int depth_range(cli_args *a, char *buf, double *z, int *nz)
{
    double v[3] = {0.0, 0.0, 0.0};
    char *p = buf;
    int n = 0, st;
    while (p && n < 3)
        if ((st = depth_value(a, next_field(&p, ':'), &v[n++])) >= 0)
            return st;
    if (p || n != 3)
        return cli_usage_error(a, "--depths: a range is FROM:TO:STEP, "
                               "e.g. 0.2:1.0:0.1");
    if (!(v[2] > 0.0) || !(v[1] >= v[0]))
        return cli_usage_error(a, "--depths: the range needs STEP > 0 "
                               "and TO >= FROM");
    double count = floor((v[1] - v[0]) / v[2] + 1e-9) + 1.0;
    if (count > CLI_MAX_DEPTHS)
        return cli_usage_error(a, "--depths: %.0f depths, at most %d",
                               count, CLI_MAX_DEPTHS);
    *nz = (int)count;
    for (int i = 0; i < *nz; i++)
        z[i] = v[0] + i * v[2];
    return -1;
}

/* A list 0.1,0.3,0.5 in buf into z[0 .. *nz - 1]: -1, else the exit
 * status. */
static int depth_list(cli_args *a, char *buf, double *z, int *nz)
{
    char *p = buf;
    int st;
    *nz = 0;
    while (p) {
        if (*nz == CLI_MAX_DEPTHS)
            return cli_usage_error(a, "--depths: at most %d depths",
                                   CLI_MAX_DEPTHS);
        if ((st = depth_value(a, next_field(&p, ','), &z[(*nz)++])) >= 0)
            return st;
    }
    return -1;
}

int cli_depths_option(cli_args *a, const char *text, double *z, int *nz)
{
    if (!text) {
        *nz = drawbar_compaction_depths_default(z, CLI_MAX_DEPTHS);
        return -1;
    }
    char buf[1024];
    if (strlen(text) >= sizeof buf)
        return cli_usage_error(a, "--depths: the list is too long");
    strcpy(buf, text);
    int st = strchr(buf, ':') ? depth_range(a, buf, z, nz)
                              : depth_list(a, buf, z, nz);
    if (st >= 0)
        return st;
    for (int i = 0; i < *nz; i++)
        if (!(z[i] > 0.0) || (i > 0 && !(z[i] > z[i - 1])))
            return cli_usage_error(a, "--depths: '%s': the depths must be "
                                   "positive and increasing", text);
    return -1;
}

int cli_points_option(cli_args *a, const char *points_arg, long *npoints)
{
    *npoints = 51;
    if (points_arg) {
        strcpy(a->name, "--points");
        if (cli_args_int(a, points_arg, 2, 1000000, npoints) != 0)
            return CLI_EXIT_USAGE;
    }
    return -1;
}

int cli_max_pull_option(cli_args *a, const char *name, const char *max_arg,
                        double W, double *F_max)
{
    *F_max = 0.0;
    if (!max_arg)
        return -1;
    int pr = cli_pull_option(a, name, max_arg, W, F_max);
    return must_be_positive(a, name, pr, *F_max);
}

void cli_setup_title(const cli_setup *s, const char *prefix, char *buf,
                     size_t n)
{
    if (strcmp(s->soil_front_name, s->soil_rear_name) == 0)
        snprintf(buf, n, "%stractor %s on %s", prefix, s->tractor_arg,
                 s->soil_front_name);
    else
        snprintf(buf, n, "%stractor %s on %s (front), %s (rear)", prefix,
                 s->tractor_arg, s->soil_front_name, s->soil_rear_name);
}

int cli_write_outputs(const cli_common *c, const void *state,
                      void (*csv)(FILE *f, const void *state),
                      void (*to_stdout)(const void *state),
                      int (*plot)(const void *state))
{
    drawbar_outfile o;
    if (c->output) {
        if (cli_out_stream(&o, c->output) != 0)
            return CLI_EXIT_WRITE;
        csv(o.f, state);
    }
    to_stdout(state);
    int status = c->plot ? plot(state) : CLI_EXIT_OK;
    return c->output ? cli_output_finish(&o, status) : status;
}

int cli_output_finish(drawbar_outfile *o, int status)
{
    char err[512];
    if (status != CLI_EXIT_OK) {
        cli_out_abort(o);
        return status;
    }
    if (cli_out_commit(o, err, sizeof err) != 0) {
        cli_error_msg("%s", err);
        return CLI_EXIT_WRITE;
    }
    return status;
}

/* ---- output files and sets ------------------------------------------------ */

drawbar_outset *volatile cli_active_set;
volatile sig_atomic_t cli_pending_signal;

static int copy_err(const drawbar_error *e, char *err, size_t errlen)
{
    const char *m = e->message[0] ? e->message : "cannot write the output";
    if (err && errlen) {
        size_t n = strlen(m);
        if (n >= errlen)
            n = errlen - 1;
        memcpy(err, m, n);
        err[n] = '\0';
    }
    return -1;
}

/* The temporary files of the single output files being written, for
 * cli_out_signal_cleanup (a slot is in use while used[i] is 1). */
enum { TEMP_SLOTS = 4 };
static char temp_path[TEMP_SLOTS][DRAWBAR_OUTPUT_PATH_MAX];
static volatile sig_atomic_t temp_used[TEMP_SLOTS];

static void temp_register(const drawbar_outfile *o)
{
    if (!o->active || o->direct || o->is_stdout)
        return;
    for (int i = 0; i < TEMP_SLOTS; i++)
        if (!temp_used[i]) {
            memcpy(temp_path[i], o->write_path, sizeof temp_path[i]);
            temp_used[i] = 1;
            return;
        }
}

/* After the commit or abort: forget the slot of o's temporary file. */
static void temp_release(const char *write_path)
{
    for (int i = 0; i < TEMP_SLOTS; i++)
        if (temp_used[i] && strcmp(temp_path[i], write_path) == 0)
            temp_used[i] = 0;
}

void cli_out_signal_cleanup(void)
{
    for (int i = 0; i < TEMP_SLOTS; i++)
        if (temp_used[i]) {
            unlink(temp_path[i]); /* async-signal-safe */
            temp_used[i] = 0;
        }
}

int cli_out_open(drawbar_outfile *o, const char *path, int mode, char *err,
                 size_t errlen)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    /* no SIGINT/SIGTERM between the temporary file's creation and its
     * registration for the handler's clean-up */
    sigset_t block, old;
    sigemptyset(&block);
    sigaddset(&block, SIGINT);
    sigaddset(&block, SIGTERM);
    sigprocmask(SIG_BLOCK, &block, &old);
    int rc = drawbar_outfile_open(o, path, mode, &e);
    if (rc == DRAWBAR_OK)
        temp_register(o);
    sigprocmask(SIG_SETMASK, &old, NULL);
    return rc != DRAWBAR_OK ? copy_err(&e, err, errlen) : 0;
}

int cli_out_stream(drawbar_outfile *o, const char *path)
{
    char err[512];
    if (cli_out_open(o, path, DRAWBAR_OUTFILE_STREAM, err, sizeof err) == 0)
        return 0;
    cli_error_msg("%s", err);
    return -1;
}

int cli_out_commit(drawbar_outfile *o, char *err, size_t errlen)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    char wp[DRAWBAR_OUTPUT_PATH_MAX];
    memcpy(wp, o->write_path, sizeof wp);
    int rc = drawbar_outfile_commit(o, &e);
    temp_release(wp);
    return rc != DRAWBAR_OK ? copy_err(&e, err, errlen) : 0;
}

void cli_out_abort(drawbar_outfile *o)
{
    if (!o->active)
        return;
    drawbar_outfile_abort(o);
    temp_release(o->write_path);
}

int cli_set_note(drawbar_outset *set, const char *key, const char *value)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (drawbar_outset_note(set, key, value, &e) != DRAWBAR_OK) {
        cli_error_msg("%s", e.message);
        return -1;
    }
    return 0;
}

/* The command line as one text: "drawbar ARGV0 ARGV1 ...". */
static char *command_line(int argc, char **argv)
{
    size_t len = sizeof "drawbar";
    for (int i = 0; i < argc; i++)
        len += strlen(argv[i]) + 1;
    char *s = malloc(len);
    if (!s)
        return NULL;
    strcpy(s, "drawbar");
    for (int i = 0; i < argc; i++) {
        strcat(s, " ");
        strcat(s, argv[i]);
    }
    return s;
}

int cli_set_begin(drawbar_outset **set, const char *dir, int argc,
                  char **argv)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (drawbar_outset_begin(set, dir, 0, &e) != DRAWBAR_OK) {
        cli_error_msg("%s", e.message);
        return -1;
    }
    cli_active_set = *set;
    char *cmd = command_line(argc, argv);
    int bad = !cmd || cli_set_note(*set, "command", cmd) != 0;
    free(cmd);
    for (int i = 0; i < argc && !bad; i++)
        bad = cli_set_note(*set, "arg", argv[i]) != 0;
    if (bad) {
        cli_set_finish(*set, CLI_EXIT_WRITE);
        *set = NULL;
        return -1;
    }
    return 0;
}

int cli_set_finish(drawbar_outset *set, int status)
{
    if (!set)
        return status;
    if (status != CLI_EXIT_OK) {
        drawbar_outset_abort(set);
        cli_active_set = NULL;
        return status;
    }
    drawbar_error e = DRAWBAR_ERROR_INIT;
    int rc = drawbar_outset_commit(set, &e);
    cli_active_set = NULL;
    if (cli_pending_signal) {
        int sig = cli_pending_signal;
        signal(sig, SIG_DFL);
        raise(sig);
    }
    if (rc != DRAWBAR_OK) {
        cli_error_msg("%s", e.message);
        return CLI_EXIT_WRITE;
    }
    return status;
}

/* ---- the soil's strength from texture, bulk density and water content
 * (drawbar compaction, drawbar ballast; drawbar_precompression_stress) ---- */

/* The option of a library key of the estimate. */
static const char *strength_option_of(const char *key)
{
    static const char *const map[][2] = {
        {"texture", "--texture-eu"}, {"clay", "--clay"}, {"sand", "--sand"},
        {"bulk_density", "--bulk-density"},
        {"water_content", "--water-content"}};
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (!strcmp(key, map[i][0]))
            return map[i][1];
    return "--texture-eu";
}

/* e's message without its "key: " head, after the key's option. */
static int strength_error(cli_args *a, const drawbar_error *e)
{
    const char *m = e->message;
    size_t k = strlen(e->key);
    if (k && !strncmp(m, e->key, k) && !strncmp(m + k, ": ", 2))
        m += k + 2;
    return cli_usage_error(a, "%s: %s", strength_option_of(e->key), m);
}

int cli_strength_option(cli_args *a, cli_strength *s,
                        const char *strength_name)
{
    static const char *const texture_hint =
        "coarse, medium, medium fine, fine, very fine (the European / FAO "
        "classes), or --clay P --sand P";
    int st;
    s->given = s->texture_arg || s->clay_arg || s->sand_arg || s->rho_arg
               || s->w_arg;
    s->clay = s->sand = NAN;
    if (!s->given)
        return -1;
    const char *first = s->texture_arg ? "--texture-eu"
                        : s->clay_arg  ? "--clay"
                        : s->sand_arg  ? "--sand"
                        : s->rho_arg   ? "--bulk-density"
                                       : "--water-content";
    if (strength_name)
        return cli_usage_error(a, "%s and %s: give the soil's strength or the "
                               "texture, bulk density and water content it is "
                               "estimated from, not both", strength_name,
                               first);
    if (s->texture_arg && (s->clay_arg || s->sand_arg))
        return cli_usage_error(a, "--texture-eu and %s: give the class or the "
                               "clay and sand it follows from, not both",
                               s->clay_arg ? "--clay" : "--sand");
    if (!s->texture_arg && !s->clay_arg && !s->sand_arg)
        return cli_usage_error(a, "%s: the strength estimate needs the "
                               "texture too: give --texture-eu CLASS (%s)",
                               first, texture_hint);
    if (!s->clay_arg != !s->sand_arg)
        return cli_usage_error(a, "%s: give %s too (the texture class follows "
                               "from clay and sand)",
                               s->clay_arg ? "--clay" : "--sand",
                               s->clay_arg ? "--sand" : "--clay");
    if (!s->rho_arg)
        return cli_usage_error(a, "%s: the strength estimate needs "
                               "--bulk-density D too (the dry bulk density, "
                               "e.g. 1.45g/cm3)", first);
    if (!s->w_arg)
        return cli_usage_error(a, "%s: the strength estimate needs "
                               "--water-content W too (gravimetric, e.g. 22%% "
                               "or 0.22)", first);
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (s->texture_arg) {
        s->cls = drawbar_texture_eu_index(s->texture_arg);
        if (s->cls < 0)
            return cli_usage_error(a, "--texture-eu: '%.40s' is not a texture "
                                   "class: %s", s->texture_arg, texture_hint);
    } else {
        if ((st = cli_quantity_option(a, "--clay", s->clay_arg, "ratio",
                                      &s->clay)) >= 0
            || (st = cli_quantity_option(a, "--sand", s->sand_arg, "ratio",
                                         &s->sand)) >= 0)
            return st;
        if (drawbar_texture_eu_class(s->clay, s->sand, &s->cls, &e))
            return strength_error(a, &e);
    }
    if ((st = cli_quantity_option(a, "--bulk-density", s->rho_arg, "density",
                                  &s->rho_d)) >= 0
        || (st = cli_quantity_option(a, "--water-content", s->w_arg, "ratio",
                                     &s->w)) >= 0)
        return st;
    if (drawbar_precompression_stress(s->cls, s->rho_d, s->w, &s->sigma_pc, &e))
        return strength_error(a, &e);
    return -1;
}

void cli_strength_source(const cli_strength *s, char *text, size_t n)
{
    char soil[96] = "";
    if (isfinite(s->clay))
        snprintf(soil, sizeof soil, " (clay %.3g %%, sand %.3g %%)",
                 100.0 * s->clay, 100.0 * s->sand);
    snprintf(text, n, "Saffih-Hdadi et al. 2009, %s texture%s, %.2f g/cm3, "
             "%.3g %% water; a surface-layer relation",
             drawbar_texture_eu_name(s->cls), soil, s->rho_d * 1e-3,
             100.0 * s->w);
}

int cli_soil_strength_option(cli_args *a, const char *text,
                             drawbar_soil_strength *s)
{
    drawbar_error e = DRAWBAR_ERROR_INIT;
    if (drawbar_soil_strength_parse(text, s, &e) != DRAWBAR_OK)
        return cli_usage_error(a, "--soil-strength: %s (give horizons "
                               "BOTTOM:STRENGTH or BOTTOM:CLASS:DENSITY:WATER, "
                               "the last without BOTTOM: to reach down, e.g. "
                               "0.3m:40kPa,fine:1.5g/cm3:20%%)", e.message);
    return -1;
}

void cli_horizons_text(const drawbar_soil_strength *s, char *text, size_t n)
{
    size_t k = 0;
    text[0] = '\0';
    for (int i = 0; i < s->n && k < n; i++) {
        const drawbar_horizon *h = &s->h[i];
        double top = i ? s->h[i - 1].bottom : 0.0;
        char where[64], src[160];
        if (h->bottom > 0.0 && i == 0)
            snprintf(where, sizeof where, "0-%.2f m", h->bottom);
        else if (h->bottom > 0.0)
            snprintf(where, sizeof where, "%.2f-%.2f m", top, h->bottom);
        else if (i == 0)
            snprintf(where, sizeof where, "every depth");
        else
            snprintf(where, sizeof where, "below %.2f m", top);
        if (h->texture)
            snprintf(src, sizeof src, "Saffih-Hdadi et al. 2009, %s, %.2f "
                     "g/cm3, %.3g %% water; a surface-layer relation",
                     drawbar_texture_eu_name(h->texture), h->rho_d * 1e-3,
                     100.0 * h->w);
        else
            snprintf(src, sizeof src, "given");
        int w = snprintf(text + k, n - k, "%s%s: %.1f kPa (%s)", i ? "; " : "",
                         where, h->sigma_pc * 1e-3, src);
        k += w > 0 ? (size_t)w : 0;
    }
}
