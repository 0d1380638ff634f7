/*
 * commands.h -- the drawbar subcommands and what they share.
 *
 * Each subcommand is a function taking the subcommand's own argc/argv
 * (argv[0] is the subcommand name) and returning the program's exit status
 * (enum cli_exit in args.h).  cli/main.c dispatches to them.
 */
#ifndef DRAWBAR_CLI_COMMANDS_H
#define DRAWBAR_CLI_COMMANDS_H

#include "args.h"
#include "drawbar.h"
#include "drawbar_io.h"
#include "drawbar_output.h"
#include "stream_drive.h"

#include <signal.h>
#include <stddef.h>

/* The subcommands that cli_run_command runs (cli_command below), each in
 * its cmd_NAME.c: drawbar solve (one operating point), curve (the
 * efficiency curve, its summary and plot), wheel (the single-wheel test
 * rig), show tractor|soil (an input as an INI file), compare (one
 * tractor's efficiency curve with several tyre models), compare-drive
 * (MFWD against 2WD), field (the tractor at work) and ballast (where to put
 * how much ballast). */
typedef struct cli_command cli_command;
extern const cli_command cli_cmd_solve, cli_cmd_curve, cli_cmd_wheel,
    cli_cmd_show, cli_cmd_compare, cli_cmd_compare_drive, cli_cmd_field,
    cli_cmd_ballast, cli_cmd_presets;
/* drawbar compaction (cmd_compaction.c): the soil stress below one wheel
 * of each axle per depth and the compaction risk. */
extern const cli_command cli_cmd_compaction;
/* drawbar uncertainty (cmd_uncertainty.c): percentile bands by Monte Carlo. */
extern const cli_command cli_cmd_uncertainty;
/* drawbar uncertainty on a process group (stream_drive.h; NULL: alone):
 * the samples divided by index among the ranks, rank 0 reduces and writes
 * (drawbar-mpi).  The exit status. */
int cli_uncertainty_run_comm(int argc, char **argv, const cli_comm *comm);

/* One model's curve of drawbar compare. */
typedef struct {
    int model;                 /* enum drawbar_wheel_model */
    drawbar_point *pts;        /* npoints points, owned (cli_compare_free) */
    drawbar_curve_info info;
} cli_compare_run;

/*
 * The curves of compare: for each models[i], drawbar_curve(solver, t with
 * wheel_model = models[i], sf, sr, npoints, F_max) into runs[i] (pts
 * allocated here).  Returns DRAWBAR_OK, or the first failing model's
 * status with *failed = its index (every runs[].pts then freed).
 */
int cli_compare_curves(drawbar_solver *solver, const drawbar_tractor *t,
                       const drawbar_soil *sf, const drawbar_soil *sr,
                       const int *models, int nmodels, int npoints,
                       double F_max, cli_compare_run *runs, int *failed);

/* Free the points of runs[0..n-1] (NULL-safe). */
void cli_compare_free(cli_compare_run *runs, int n);

/* ---------------------------------------------------------------------- */
/* Tractor and soil selection shared by solve and curve (cmd_common.c).   */
/* ---------------------------------------------------------------------- */

/* The fuel's SI units at the edge: m^3/m^2 -> L/ha, m^3/s -> L/h (drawbar
 * field, drawbar ballast). */
#define L_PER_HA_FROM_SI 1e7
#define L_PER_H_FROM_SI 3.6e6

#define CLI_MAX_SETS 64

/* The --tractor, --soil, --soil-front, --soil-rear and --set options, and
 * the inputs they select once loaded. */
typedef struct {
    const char *tractor_arg;    /* --tractor (default "standard") */
    const char *soil_arg;       /* --soil (default: the tractor preset's
                                   default_soil, else "lete-sand") */
    const char *soil_front_arg; /* --soil-front, overrides --soil */
    const char *soil_rear_arg;  /* --soil-rear, overrides --soil */
    const char *sets[CLI_MAX_SETS]; /* --set KEY=VALUE, in order */
    int nsets;
    /* Filled by cli_setup_load: */
    const char *soil_front_name; /* what the front soil was loaded from */
    const char *soil_rear_name;  /* what the rear soil was loaded from */
    const drawbar_tractor_preset *tractor_preset; /* NULL for a file */
    drawbar_tractor tractor;
    drawbar_soil soil_front, soil_rear;
    int has_ballast;              /* the tractor file's [ballast] */
    drawbar_ballast_file ballast;
    const char *wheel_model_arg; /* --wheel-model NAME (NULL: the tractor's,
                                    i.e. the file's wheel_model key, else
                                    wong-reece) */
} cli_setup;

/* Zero *s and set the defaults. */
void cli_setup_init(cli_setup *s);

/* If the current argument of a is one of the setup options, consume it
 * (and its value) and return 1; on a missing value or too many --set
 * return -1 (message printed); otherwise return 0. */
int cli_setup_option(cli_setup *s, cli_args *a);

/* Load the tractor and soils, apply the --set overrides in order and check
 * the result.  Returns CLI_EXIT_OK, or CLI_EXIT_USAGE after printing the
 * message. */
int cli_setup_load(cli_setup *s);

/* cli_setup_load as a command step: -1 to go on, else the exit status. */
int cli_setup_step(cli_setup *s);

/* The help text lines of the setup options, for the --help of solve and
 * curve. */
extern const char cli_setup_help[];

/* The value options that several subcommands share, as given (NULL when
 * absent).  A subcommand takes those of its mask of CLI_O_* bits; the one
 * table of their names is in cmd_common.c. */
typedef struct {
    const char *pull;         /* --pull */
    const char *format;       /* --format */
    const char *points;       /* --points */
    const char *max_pull;     /* --max-pull */
    const char *output;       /* --output */
    const char *plot;         /* --plot */
    const char *speed;        /* --speed */
    const char *engine_speed; /* --engine-speed */
    /* Parsed by cli_shared_check: */
    int fmt;                  /* --format: enum cli_format (text when not
                                 given, unless preset) */
    long npoints;             /* --points */
} cli_common;

enum {
    CLI_O_PULL = 1u << 0,
    CLI_O_FORMAT = 1u << 1,
    CLI_O_POINTS = 1u << 2,
    CLI_O_MAX_PULL = 1u << 3,
    CLI_O_OUTPUT = 1u << 4,
    CLI_O_PLOT = 1u << 5,
    CLI_O_SPEED = 1u << 6,
    CLI_O_ENGINE_SPEED = 1u << 7
};

/* One option of a subcommand's own, e.g. "--models", and where it goes in
 * the command's state (offsets, see cli_syntax): a value option sets the
 * const char * at `at`; a flag sets the int at `at` to 1; a repeatable
 * option sets the array at `at` [(count)++] (count: the offset of an int),
 * at most max times (then "CMD: " full, a printf format with one %d for
 * max, is the message); the positional arguments go so into the entry
 * named "".  Write them with the CLI_* macros below. */
enum { CLI_OPT_VALUE, CLI_OPT_FLAG, CLI_OPT_LIST, CLI_OPT_POSITIONAL };
typedef struct {
    const char *name;
    size_t at, count;
    const char *full;
    int kind, max;
} cli_opt;

#define CLI_VALUE(name, type, field)                                           \
    {(name), offsetof(type, field), 0, NULL, CLI_OPT_VALUE, 0}
#define CLI_FLAG(name, type, field)                                            \
    {(name), offsetof(type, field), 0, NULL, CLI_OPT_FLAG, 0}
#define CLI_LIST(name, type, array, count, max, full)                          \
    {(name), offsetof(type, array), offsetof(type, count), (full),             \
     CLI_OPT_LIST, (max)}
/* The repeatable --set KEY=VALUE of a command without a setup. */
#define CLI_SETS(type, array, count)                                           \
    CLI_LIST("--set", type, array, count, CLI_MAX_SETS, "too many --set options")
/* The positional arguments (at most max; one more is an "unexpected
 * argument"). */
#define CLI_POSITIONAL(type, array, count, max)                                \
    {"", offsetof(type, array), offsetof(type, count), NULL,                  \
     CLI_OPT_POSITIONAL, (max)}
/* The number of entries of an array. */
#define CLI_NOPTS(opts) (sizeof(opts) / sizeof *(opts))

/* What a subcommand's command line may hold: the --help text usage (a
 * printf format whose one %s is cli_setup_help when the command has a
 * setup), the shared options of the mask shared (into the cli_common at
 * offset shared_at of the state) and the nopts options of opts (may be
 * NULL when nopts is 0). */
typedef struct {
    const char *usage;
    size_t shared_at;
    unsigned shared;
    const cli_opt *opts;
    size_t nopts;
} cli_syntax;

/*
 * Parse the arguments of a subcommand whose state (beginning with its
 * cli_args) is state: the setup options above (none when s is NULL),
 * --help / -h (prints the usage) and the options of syn, values as
 * --opt VALUE or --opt=VALUE.  Returns -1 when every argument was taken
 * (go on), otherwise the exit status the command should return at once.
 */
int cli_parse(const cli_syntax *syn, void *state, cli_setup *s);

/* The shared --format (into c->fmt, cli_format_option with the allowed
 * formats; unchanged when not given), --points (when points: into
 * c->npoints, cli_points_option) and --plot (cli_plot_option) of c,
 * checked in this order: -1 to go on, else the exit status (the message
 * printed). */
int cli_shared_check(cli_args *a, cli_common *c, unsigned formats,
                     int points);

/* "give either --engine-speed or --speed, not both" when c has both:
 * -1 to go on, else the exit status (the message printed). */
int cli_one_speed(cli_args *a, const cli_common *c);

/* The preset called name, or NULL. */
const drawbar_tractor_preset *cli_find_tractor_preset(const char *name);
const drawbar_soil_preset *cli_find_soil_preset(const char *name);

/* Map a library status other than DRAWBAR_OK to an exit status, printing
 * "drawbar: WHAT: drawbar_strerror(status)" first. */
int cli_status_exit(int status, const char *what);

/* The same, printing "drawbar: WHAT: MESSAGE" with the message of the
 * library's report e when it has one for this status (e may be NULL). */
int cli_status_exit_e(int status, const char *what, const drawbar_error *e);

/* A figure title naming the tractor and soil(s) of s: "PREFIXtractor T on
 * S", or "... on F (front), R (rear)" when the axles have different soils;
 * prefix may be "". */
void cli_setup_title(const cli_setup *s, const char *prefix, char *buf,
                     size_t n);

/* ---------------------------------------------------------------------- */
/* Output files and output sets (the library's writers, drawbar_output.h) */
/* ---------------------------------------------------------------------- */

/* drawbar_outfile_open / _commit with the message copied into err (size
 * errlen); 0 or -1.  A failure of either is CLI_EXIT_WRITE. */
int cli_out_open(drawbar_outfile *o, const char *path, int mode, char *err,
                 size_t errlen);
int cli_out_commit(drawbar_outfile *o, char *err, size_t errlen);
/* cli_out_open of path as a stream (DRAWBAR_OUTFILE_STREAM), its message
 * printed when it fails: 0, or -1 (exit with CLI_EXIT_WRITE). */
int cli_out_stream(drawbar_outfile *o, const char *path);
/* drawbar_outfile_abort for a file of cli_out_open (safe when inactive). */
void cli_out_abort(drawbar_outfile *o);
/* For a signal handler (async-signal-safe: unlink only): remove the
 * temporary files of the output files still open with cli_out_open, so
 * that an interrupted command leaves no ".NAME.XXXXXX" behind; the
 * targets are not touched. */
void cli_out_signal_cleanup(void);

/* The output set being written, for the SIGINT/SIGTERM handler of main.c
 * (NULL when none), and a signal that arrived during its commit, to be
 * re-raised once the set is whole. */
extern drawbar_outset *volatile cli_active_set;
extern volatile sig_atomic_t cli_pending_signal;

/*
 * Start the output set of a run into dir (drawbar_outset_begin without
 * waiting: a folder another run holds fails with the library's lock
 * message) and note the command line ("command", and one "arg" per
 * argument, argv[0] being the subcommand) in its manifest; the version is
 * the manifest's own.  The set becomes cli_active_set.  Returns 0, or -1
 * after printing why (exit with CLI_EXIT_WRITE).
 */
int cli_set_begin(drawbar_outset **set, const char *dir, int argc,
                  char **argv);
/* Add "key = value" to the manifest; 0 or -1 after printing why. */
int cli_set_note(drawbar_outset *set, const char *key, const char *value);
/* Commit the set when status is CLI_EXIT_OK (a failed commit prints why
 * and gives CLI_EXIT_WRITE), otherwise abort it: the folder is then as it
 * was.  Clears cli_active_set and re-raises a signal that arrived during
 * the commit.  Returns the status to exit with; NULL set: status. */
int cli_set_finish(drawbar_outset *set, int status);

/* Finish an output file opened with cli_out_open: commit it when status
 * is CLI_EXIT_OK (a failed commit prints why and gives CLI_EXIT_WRITE),
 * otherwise remove it, so that a failed command leaves no partial file.
 * Returns the status to exit with. */
int cli_output_finish(drawbar_outfile *o, int status);

/* The outputs of a curve command: csv(f, state) into the --output file of
 * c (when given), then what goes to standard output (to_stdout(state)),
 * then the plot (plot(state), when --plot was given); the file is
 * committed only when all went well (cli_output_finish), so that a failed
 * command leaves none.  Returns the exit status. */
int cli_write_outputs(const cli_common *c, const void *state,
                      void (*csv)(FILE *f, const void *state),
                      void (*to_stdout)(const void *state),
                      int (*plot)(const void *state));

/* A solver (drawbar_solver_alloc(NULL)) when ok (the command's own
 * allocations succeeded); otherwise, or when it cannot be allocated, NULL
 * after printing "out of memory" (exit with CLI_EXIT_INTERNAL). */
drawbar_solver *cli_solver_new(int ok);

/* Free solver after its last call returned rc: -1 (go on) for DRAWBAR_OK,
 * else the exit status of cli_status_exit_e(rc, what, the solver's
 * report), its message printed. */
int cli_solver_end(drawbar_solver *solver, int rc, const char *what);

/* One step of a command over its state: -1 to go on, else the exit
 * status. */
typedef int (*cli_step)(void *state);

/* The step that loads the command's tractor and soils (cli_setup_step on
 * the setup that cli_run_steps is given); only cli_run_steps runs it. */
int cli_load_setup(void *state);
#define CLI_LOAD_SETUP cli_load_setup

/* steps[0..n-1] (up to the first NULL) in turn over state while each
 * returns -1: the first other value (an exit status), or -1 when all went
 * on.  CLI_LOAD_SETUP loads setup. */
int cli_run_steps(const cli_step *steps, size_t n, void *state,
                  cli_setup *setup);

#define CLI_MAX_STEPS 8

/* A subcommand as cli_run_command runs it: a zeroed state of size bytes
 * that begins with its cli_args (initialised for name, e.g. "drawbar
 * solve"), with a cli_setup (cli_setup_init) at offset setup unless that
 * is CLI_NO_SETUP; then cli_parse with syntax and the steps in order (the
 * unused ones NULL); when every step went on, output (NULL: nothing) gives
 * the exit status, and standard output is checked (cli_finish_stdout);
 * last, cleanup (NULL: nothing) frees what the state holds. */
struct cli_command {
    const char *name;
    size_t size, setup;
    cli_syntax syntax;
    cli_step steps[CLI_MAX_STEPS];
    int (*output)(void *state);
    void (*cleanup)(void *state);
};
#define CLI_NO_SETUP 0

/* Run the subcommand c with the subcommand's argc/argv: its exit status
 * (CLI_EXIT_INTERNAL when the state cannot be allocated). */
int cli_run_command(const cli_command *c, int argc, char **argv);

/* cli_run_command on a process group (stream_drive.h; NULL: alone): the
 * steps before the last on every rank, then rank 0's verdict broadcast to
 * every rank, then the last step on every rank (it divides the work; comm
 * is stored as a const cli_comm * at offset comm_at of the state first),
 * and the output on rank 0 only. */
int cli_run_command_comm(const cli_command *c, int argc, char **argv,
                         const cli_comm *comm, size_t comm_at);

/* A zeroed block of size bytes for a command's state, or NULL after
 * printing "out of memory". */
void *cli_alloc_run(size_t size);

/* --format TEXT into *format (cli_parse_format with the allowed formats:
 * 1 text, 2 csv, 4 json; *format unchanged when text is NULL).  Returns -1
 * to go on, else the exit status (a usage message naming the allowed
 * formats printed). */
int cli_format_option(cli_args *a, const char *text, unsigned allowed,
                      int *format);

/* --plot FILE (may be NULL): its extension must name a PLplot device.
 * Returns -1 to go on, else the exit status (a usage message printed). */
int cli_plot_option(cli_args *a, const char *plot_arg);

/* A quantity option `name` (e.g. "--radius") of the given dimension
 * (drawbar_quantity_parse, e.g. "length") into *value.  Returns -1 to go
 * on, else the exit status (a usage message "NAME: why" printed). */
int cli_quantity_option(cli_args *a, const char *name, const char *text,
                        const char *dimension, double *value);

/* A pull option `name` (e.g. "--pull"): a force with a unit ("27.5kN") or
 * a fraction of the weight W ("0.3W"), drawbar_pull_parse, into *F.
 * Returns -1 to go on, else the exit status (a usage message printed). */
int cli_pull_option(cli_args *a, const char *name, const char *text, double W,
                    double *F);

/* cli_quantity_option, and the value must be positive (else the usage
 * message "NAME: must be positive"). */
int cli_positive_option(cli_args *a, const char *name, const char *text,
                        const char *dimension, double *value);

/* --working-width (drawbar field, drawbar ballast): a length above 0 and
 * below 100 m into *width.  Returns -1 to go on, else the exit status (a
 * usage message printed). */
int cli_width_option(cli_args *a, const char *text, double *width);

/* The most depths of a soil-stress profile (--depths). */
#define CLI_MAX_DEPTHS 200

/* --depths (drawbar compaction, drawbar ballast --profile): a list
 * 0.1,0.3,0.5 (lengths, a bare number in m) or FROM:TO:STEP, positive and
 * increasing, at most CLI_MAX_DEPTHS, into z[0 .. *nz - 1]; text NULL: the
 * default depths (drawbar_compaction_depths_default).  Returns -1 to go
 * on, else the exit status (a usage message "--depths: why" printed). */
int cli_depths_option(cli_args *a, const char *text, double *z, int *nz);

/* The soil's strength estimated from texture, bulk density and water
 * content (drawbar compaction, drawbar ballast): the options
 * --texture-eu CLASS (or --clay P --sand P), --bulk-density D,
 * --water-content W, and the precompression stress they give
 * (drawbar_precompression_stress, Saffih-Hdadi et al. 2009); each command
 * lists the five options (CLI_VALUE) into its own cli_strength. */
typedef struct {
    const char *texture_arg, *clay_arg, *sand_arg, *rho_arg, *w_arg;
    int given;       /* 1: the strength is the estimate (sigma_pc set)   */
    int cls;         /* enum drawbar_texture_eu                          */
    double clay, sand; /* mass fractions when given, else NAN            */
    double rho_d, w; /* dry bulk density kg/m^3, water content kg/kg     */
    double sigma_pc; /* Pa                                               */
} cli_strength;

/* The estimate of *s from its options (none given: s->given = 0); given
 * the option strength_name (e.g. "--precompression-stress", NULL when not
 * given) too, the usage error that both were given; a partial set, the
 * usage error naming the missing option; a value outside the relation's
 * domain, the usage error naming the option.  Returns -1 to go on, else
 * the exit status. */
int cli_strength_option(cli_args *a, cli_strength *s,
                        const char *strength_name);

/* Where the estimate's strength came from, for the report: "Saffih-Hdadi
 * et al. 2009, medium texture, 1.40 g/cm3, 18 % water; a surface-layer
 * relation" (with the clay and sand when the class came from them). */
void cli_strength_source(const cli_strength *s, char *text, size_t n);

/* --soil-strength LIST (drawbar compaction, drawbar ballast): the soil's
 * strength per horizon (drawbar_soil_strength_parse) into *s.  Returns -1
 * to go on, else the exit status (the usage message "--soil-strength:
 * why" printed). */
int cli_soil_strength_option(cli_args *a, const char *text,
                             drawbar_soil_strength *s);

/* The horizons of *s for the report: "0-0.30 m: 40.0 kPa (given); below
 * 0.30 m: 144.2 kPa (Saffih-Hdadi et al. 2009, fine, 1.50 g/cm3, 15 %
 * water; a surface-layer relation)"; one horizon without a bottom "every
 * depth: 80.0 kPa (given)". */
void cli_horizons_text(const drawbar_soil_strength *s, char *text, size_t n);

/* The curve commands' --points (2..1e6; default 51 when points_arg is
 * NULL) into *npoints.  Returns -1 to go on, else the exit status (a usage
 * message printed). */
int cli_points_option(cli_args *a, const char *points_arg, long *npoints);

/* The largest pull of a curve, option `name` (e.g. "--max-pull"), parsed by
 * cli_pull_option; *F_max = 0 (to the traction limit) when max_arg is NULL.
 * Returns -1 to go on, else the exit status (a usage message printed). */
int cli_max_pull_option(cli_args *a, const char *name, const char *max_arg,
                        double W, double *F_max);

/* Print the no-equilibrium message for a pull F (N) and the point at the
 * traction limit lim (what drawbar_solve returns with DRAWBAR_ENOEQUIL):
 * "drawbar: no equilibrium: 40.0 kN is above the traction limit of
 * 33.1 kN (F_DP/W = 0.380) for this tractor on this soil", saying so
 * when the limit is the front axle lifting off (drawbar_front_unloaded). */
void cli_no_equilibrium(const drawbar_tractor *t, double F,
                        const drawbar_point *lim);

/* Finish writing standard output: returns CLI_EXIT_WRITE (after a message)
 * if anything written to stdout was lost (e.g. stdout is /dev/full),
 * otherwise status unchanged. */
int cli_finish_stdout(int status);

#endif
