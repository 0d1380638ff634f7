/*
 * cmd_study.c -- "drawbar study": the design study of MODEL.md section 7
 * (thesis sections 2.2, 2.3, 3.3).  A full-factorial sweep of tractor
 * parameters at constant pull, the direction cosines of the gradients of
 * eta_T, eta_S, eta_M, the reduced regression model (3.1), the optimal mass
 * distribution (3.2) against the full model, figures, and a summary.
 *
 * With no arguments it reproduces the thesis: tractor "standard" on
 * "lete-sand", F_DP = 27.5 kN, K_M, B, K_W, L, h on 8 levels.
 *
 * Files written into --out DIR (each atomically, outfile.h):
 *   sweep.csv        varied parameters, the solve columns, status
 *   sensitivity.csv  efficiency,parameter,cos_min,cos_median,cos_max,
 *                    influence,rank
 *   regression.csv   efficiency,a1..a9,R2
 *   kmopt.csv        C,B,A_opt_regression,A_opt_model,eta_T_opt_model
 *                    (K_W,L,K_M_opt_... with the default regressors)
 *   cosines.EXT, surface_eta_T.EXT, surface_eta_S.EXT, surface_eta_M.EXT,
 *   scatter.EXT      the figures
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "cmd_study.h"
#include "commands.h"
#include "outfile.h"
#include "output.h"
#include "plot.h"
#include "plot_study.h"
#include "units.h"

static const char study_usage[] =
    "Usage: drawbar study [--tractor NAME|FILE] [--soil NAME|FILE] [options]\n"
    "\n"
    "The design study of the thesis (MODEL.md section 7): solve every\n"
    "combination of the varied parameters at one pull, differentiate eta_T,\n"
    "eta_S, eta_M with respect to the scaled parameters, rank the parameters\n"
    "by their direction cosines, fit the reduced regression model (3.1),\n"
    "compare its optimal mass distribution (3.2) with the full model's, and\n"
    "draw the figures.  Without options it reproduces the thesis: tractor\n"
    "standard on lete-sand, F_DP = 27.5 kN, K_M 0.3-0.8, B 2.5-3.5 m,\n"
    "K_W 0.7-1.0, L 0-0.07, h 0.3-0.7 m on 8 levels (32768 configurations).\n"
    "\n"
    "Options:\n"
    "%s"
    "  --pull F|sweet          drawbar pull (27.5kN, 0.3W; default 27.5kN), or\n"
    "                          'sweet': each configuration at its own sweet spot\n"
    "  --vary NAME[=MIN:MAX[:N]]  vary a tractor parameter (any numeric input,\n"
    "                          e.g. K_M, B, K_W, L, h, b_f, b_r, r_r, W, mass)\n"
    "                          over N levels (default --levels) from MIN to MAX\n"
    "                          (units allowed: h=300mm:700mm:8); the thesis\n"
    "                          parameters have default ranges.  Repeatable; the\n"
    "                          first given varies slowest.  Replaces the\n"
    "                          default set of five\n"
    "  --levels N              levels of every --vary without :N (default 8)\n"
    "  --regressors A,B,C      the three regressors of (3.1) (default\n"
    "                          K_M,L,K_W): eta = a1 + a2 A + a3 B + a4 C\n"
    "                          + a5 A^2 + a6 B^2 + a7 A C + a8 A B + a9 C B;\n"
    "                          each must be varied; A is optimised in kmopt.csv\n"
    "  --kmopt-levels N        grid of kmopt.csv: N levels of C and of B over\n"
    "                          their ranges (default: their study levels)\n"
    "  --gradient implicit|central  implicit differentiation (default) or\n"
    "                          central differences of re-solved points\n"
    "  --delta X               central-difference step in scaled units\n"
    "                          (default 1e-4)\n"
    "  --threads N             OpenMP threads (default: OMP_NUM_THREADS or all\n"
    "                          cores); the results do not depend on it\n"
    "  --out DIR               output directory (default: study; created)\n"
    "  --plot-format svg|png|pdf  figure format (default svg)\n"
    "  --no-plots              write no figures\n"
    "  --quiet                 no progress bar and no summary\n"
    "  --help                  show this help\n"
    "\n"
    "Exit status: 0 ok, 2 bad input, 4 a fit or the optimum failed,\n"
    "5 an output file cannot be written.  A configuration without an\n"
    "equilibrium is kept in sweep.csv with its status.\n";

/* Default ranges of the thesis parameters (MODEL.md section 7). */
static const struct {
    const char *name;
    double min, max;
} thesis_ranges[] = {
    {"K_M", 0.3, 0.8}, {"B", 2.5, 3.5}, {"K_W", 0.7, 1.0},
    {"L", 0.0, 0.07},  {"h", 0.3, 0.7},
};

static const char *const eff_names[3] = {"eta_T", "eta_S", "eta_M"};
static const char *const eff_labels[3] = {"#gy#dT#u", "#gy#dS#u", "#gy#dM#u"};

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const drawbar_param *tractor_param(const char *name)
{
    size_t n = 0;
    const drawbar_param *p = drawbar_tractor_params(&n);
    for (size_t i = 0; i < n; i++)
        if (strcmp(p[i].name, name) == 0)
            return &p[i];
    return NULL;
}

/* Parse one --vary value into *sp.  Returns 0 or -1 with err. */
static int parse_vary(const char *text, long levels, drawbar_study_param *sp,
                      char *err, size_t errlen)
{
    char buf[256];
    if (strlen(text) >= sizeof buf) {
        snprintf(err, errlen, "'%.40s...' is too long", text);
        return -1;
    }
    strcpy(buf, text);
    char *eq = strchr(buf, '=');
    if (eq)
        *eq = '\0';
    const drawbar_param *p = tractor_param(buf);
    if (!p) {
        snprintf(err, errlen, "'%s' is not a tractor parameter (see 'drawbar "
                 "show tractor standard')", buf);
        return -1;
    }
    if (strlen(buf) >= sizeof sp->name) {
        snprintf(err, errlen, "'%s': name too long", buf);
        return -1;
    }
    memset(sp, 0, sizeof *sp);
    strcpy(sp->name, buf);
    sp->levels = (int)levels;
    if (!eq) {
        for (size_t i = 0; i < sizeof thesis_ranges / sizeof thesis_ranges[0]; i++) {
            if (strcmp(thesis_ranges[i].name, buf) == 0) {
                sp->min = thesis_ranges[i].min;
                sp->max = thesis_ranges[i].max;
                return 0;
            }
        }
        snprintf(err, errlen, "%s: give a range, e.g. %s=MIN:MAX:N (only K_M, "
                 "B, K_W, L, h have default ranges)", buf, buf);
        return -1;
    }
    char *parts[4] = {NULL, NULL, NULL, NULL};
    int np = 0;
    char *s = eq + 1;
    while (np < 4) {
        parts[np++] = s;
        char *c = strchr(s, ':');
        if (!c)
            break;
        *c = '\0';
        s = c + 1;
    }
    if (np < 2 || np > 3) {
        snprintf(err, errlen, "%s: '%s' is not MIN:MAX or MIN:MAX:N", buf,
                 text + (eq - buf) + 1);
        return -1;
    }
    char qerr[256];
    if (cli_parse_quantity(parts[0], p->dimension, &sp->min, qerr, sizeof qerr)
        != 0) {
        snprintf(err, errlen, "%s: minimum: %s", buf, qerr);
        return -1;
    }
    if (cli_parse_quantity(parts[1], p->dimension, &sp->max, qerr, sizeof qerr)
        != 0) {
        snprintf(err, errlen, "%s: maximum: %s", buf, qerr);
        return -1;
    }
    if (np == 3) {
        char *end;
        errno = 0;
        long n = strtol(parts[2], &end, 10);
        if (end == parts[2] || *end != '\0' || errno || n < 2
            || n > DRAWBAR_STUDY_MAX_LEVELS) {
            snprintf(err, errlen, "%s: levels '%s' is not an integer from 2 to "
                     "%d", buf, parts[2], DRAWBAR_STUDY_MAX_LEVELS);
            return -1;
        }
        sp->levels = (int)n;
    }
    if (!(sp->max > sp->min)) {
        snprintf(err, errlen, "%s: the maximum must be above the minimum", buf);
        return -1;
    }
    return 0;
}

/* ---- progress bar ------------------------------------------------------- */

typedef struct {
    int last; /* last percentage drawn */
} progress_state;

static void progress_bar(void *user, size_t done, size_t total)
{
    progress_state *ps = user;
    if (total == 0)
        return;
    if (done > total)
        done = total;
    int pct = (int)(100.0 * (double)done / (double)total);
    if (pct == ps->last)
        return;
    ps->last = pct;
    char bar[41];
    int fill = pct * 40 / 100;
    for (int i = 0; i < 40; i++)
        bar[i] = i < fill ? '#' : '.';
    bar[40] = '\0';
    fprintf(stderr, "\rdrawbar study: [%s] %3d%%", bar, pct);
    if (done == total)
        fputs("\r\033[K", stderr);
    fflush(stderr);
}

/* ---- CSV writers --------------------------------------------------------- */

static const char *status_token(int status)
{
    switch (status) {
    case DRAWBAR_OK: return "ok";
    case DRAWBAR_EINVAL: return "invalid";
    case DRAWBAR_ENOEQUIL: return "no_equilibrium";
    case DRAWBAR_ENOCONV: return "no_convergence";
    case DRAWBAR_ERANGE: return "out_of_range";
    default: return "error";
    }
}

typedef struct {
    const char *dir;
    char err[1024];
    int nfiles;
    char files[16][64];
} outdir;

static int join(char *out, size_t len, const char *dir, const char *name)
{
    int n = snprintf(out, len, "%s/%s", dir, name);
    return (n < 0 || (size_t)n >= len) ? -1 : 0;
}

static int open_out(outdir *od, const char *name, cli_outfile *o)
{
    char path[CLI_OUTFILE_PATH_MAX];
    if (join(path, sizeof path, od->dir, name) != 0) {
        snprintf(od->err, sizeof od->err, "output path too long");
        return -1;
    }
    return cli_outfile_open(o, path, CLI_OUTFILE_STREAM, od->err,
                            sizeof od->err);
}

static int commit_out(outdir *od, const char *name, cli_outfile *o)
{
    if (cli_outfile_commit(o, od->err, sizeof od->err) != 0)
        return -1;
    if (od->nfiles < 16)
        snprintf(od->files[od->nfiles++], sizeof od->files[0], "%s", name);
    return 0;
}

/* Rows first..last-1 of sweep.csv into f.  line is a scratch stream over
 * buf (size len) for the solve columns, whose line ends in '\n'. */
static void sweep_rows(FILE *f, const drawbar_study_spec *spec,
                       const drawbar_study_result *res, size_t first,
                       size_t last, FILE *line, const char *buf)
{
    size_t ncol = cli_point_csv_columns(0);
    int np = spec->nparams;
    for (size_t i = first; i < last; i++) {
        for (int k = 0; k < np; k++)
            fprintf(f, "%.10g,", res->x[i * (size_t)np + (size_t)k]);
        if (res->status[i] == DRAWBAR_OK) {
            rewind(line);
            cli_point_csv_row(line, &res->points[i], NULL);
            fflush(line);
            long len = ftell(line);
            if (len > 0 && buf[len - 1] == '\n')
                len--;
            fwrite(buf, 1, (size_t)len, f);
        } else {
            /* no operating point: empty cells, never a number */
            for (size_t c = 1; c < ncol; c++)
                fputc(',', f);
        }
        fprintf(f, ",%s\n", status_token(res->status[i]));
    }
}

static int write_sweep(outdir *od, const drawbar_study_spec *spec,
                       const drawbar_study_result *res)
{
    enum { CHUNKS = 8, LINE = 8192 };
    cli_outfile o;
    if (open_out(od, "sweep.csv", &o) != 0)
        return -1;
    /* The rows are formatted in parallel into CHUNKS memory streams (a
     * fixed split, whatever the thread count) and written in order. */
    char *mem[CHUNKS] = {NULL};
    size_t memlen[CHUNKS] = {0};
    int fail = 0;
    char head[LINE];
    FILE *h = fmemopen(head, sizeof head, "w");
    if (!h) {
        cli_outfile_abort(&o);
        snprintf(od->err, sizeof od->err, "out of memory");
        return -1;
    }
    for (int k = 0; k < spec->nparams; k++)
        fprintf(o.f, "%s,", spec->params[k].name);
    cli_point_csv_header(h, 0);
    fflush(h);
    long hl = ftell(h);
    if (hl > 0 && head[hl - 1] == '\n')
        hl--;
    fwrite(head, 1, (size_t)hl, o.f);
    fputs(",status\n", o.f);
    fclose(h);
#ifdef _OPENMP
#pragma omp parallel for schedule(static) num_threads(drawbar_thread_count(spec->threads, CHUNKS))
#endif
    for (int c = 0; c < CHUNKS; c++) {
        char buf[LINE];
        FILE *line = fmemopen(buf, sizeof buf, "w");
        FILE *m = open_memstream(&mem[c], &memlen[c]);
        if (!line || !m) {
#ifdef _OPENMP
#pragma omp atomic write
#endif
            fail = 1;
        } else {
            size_t first = res->n * (size_t)c / CHUNKS;
            size_t last = res->n * (size_t)(c + 1) / CHUNKS;
            sweep_rows(m, spec, res, first, last, line, buf);
        }
        if (line)
            fclose(line);
        if (m)
            fclose(m);
    }
    for (int c = 0; c < CHUNKS; c++) {
        if (!fail && mem[c])
            fwrite(mem[c], 1, memlen[c], o.f);
        free(mem[c]);
    }
    if (fail) {
        cli_outfile_abort(&o);
        snprintf(od->err, sizeof od->err, "out of memory");
        return -1;
    }
    return commit_out(od, "sweep.csv", &o);
}

static int write_sensitivity(outdir *od, const drawbar_study_spec *spec,
                             const drawbar_cosine_summary *cs)
{
    cli_outfile o;
    if (open_out(od, "sensitivity.csv", &o) != 0)
        return -1;
    fputs("efficiency,parameter,cos_min,cos_median,cos_max,influence,rank\n",
          o.f);
    int np = spec->nparams;
    for (int e = 0; e < 3; e++)
        for (int k = 0; k < np; k++) {
            const drawbar_cosine_summary *s = &cs[e * np + k];
            fprintf(o.f, "%s,%s,%.10g,%.10g,%.10g,%.10g,%d\n", eff_names[e],
                    spec->params[k].name, s->cos_min, s->cos_median,
                    s->cos_max, s->influence, s->rank);
        }
    return commit_out(od, "sensitivity.csv", &o);
}

static int write_regression(outdir *od, const double a[3][9], const double *R2)
{
    cli_outfile o;
    if (open_out(od, "regression.csv", &o) != 0)
        return -1;
    fputs("efficiency,a1,a2,a3,a4,a5,a6,a7,a8,a9,R2\n", o.f);
    for (int e = 0; e < 3; e++) {
        fprintf(o.f, "%s", eff_names[e]);
        for (int j = 0; j < 9; j++)
            fprintf(o.f, ",%.12g", a[e][j]);
        fprintf(o.f, ",%.10g\n", R2[e]);
    }
    return commit_out(od, "regression.csv", &o);
}

/* ---- the study ----------------------------------------------------------- */

typedef struct {
    const char *pull_arg, *levels_arg, *regressors_arg, *kmopt_arg;
    const char *gradient_arg, *delta_arg, *threads_arg, *out_arg, *format_arg;
    const char *vary[DRAWBAR_STUDY_MAX_PARAMS + 1];
    int nvary;
    int no_plots, quiet;
} study_args;

static int find_varied(const drawbar_study_spec *spec, const char *name)
{
    for (int k = 0; k < spec->nparams; k++)
        if (strcmp(spec->params[k].name, name) == 0)
            return k;
    return -1;
}

static void fmt_kn(char *buf, size_t len, double F)
{
    snprintf(buf, len, "%.4g kN", F * 1e-3);
}

int cli_study_run(int argc, char **argv, FILE *out)
{
    double t_start = now_seconds();
    cli_args a;
    cli_setup setup;
    study_args sa;
    memset(&sa, 0, sizeof sa);
    cli_args_init(&a, argc, argv, "drawbar study");
    cli_setup_init(&setup);

    while (cli_args_next(&a)) {
        int r = cli_setup_option(&setup, &a);
        if (r < 0)
            return CLI_EXIT_USAGE;
        if (r > 0)
            continue;
        const char **slot = NULL;
        if (cli_args_is(&a, "--help") || cli_args_is(&a, "-h")) {
            if (cli_args_flag(&a))
                return CLI_EXIT_USAGE;
            printf(study_usage, cli_setup_help);
            return cli_finish_stdout(CLI_EXIT_OK);
        } else if (cli_args_is(&a, "--no-plots")) {
            if (cli_args_flag(&a))
                return CLI_EXIT_USAGE;
            sa.no_plots = 1;
            continue;
        } else if (cli_args_is(&a, "--quiet")) {
            if (cli_args_flag(&a))
                return CLI_EXIT_USAGE;
            sa.quiet = 1;
            continue;
        } else if (cli_args_is(&a, "--vary")) {
            if (sa.nvary >= DRAWBAR_STUDY_MAX_PARAMS)
                return cli_usage_error(&a, "--vary: at most %d parameters",
                                       DRAWBAR_STUDY_MAX_PARAMS);
            slot = &sa.vary[sa.nvary++];
        } else if (cli_args_is(&a, "--pull"))
            slot = &sa.pull_arg;
        else if (cli_args_is(&a, "--levels"))
            slot = &sa.levels_arg;
        else if (cli_args_is(&a, "--regressors"))
            slot = &sa.regressors_arg;
        else if (cli_args_is(&a, "--kmopt-levels"))
            slot = &sa.kmopt_arg;
        else if (cli_args_is(&a, "--gradient"))
            slot = &sa.gradient_arg;
        else if (cli_args_is(&a, "--delta"))
            slot = &sa.delta_arg;
        else if (cli_args_is(&a, "--threads"))
            slot = &sa.threads_arg;
        else if (cli_args_is(&a, "--out"))
            slot = &sa.out_arg;
        else if (cli_args_is(&a, "--plot-format"))
            slot = &sa.format_arg;
        else
            return cli_args_unknown(&a);
        if (!(*slot = cli_args_value(&a)))
            return CLI_EXIT_USAGE;
    }

    drawbar_study_spec spec;
    drawbar_study_default(&spec);
    char err[1024];

    long levels = 8, kmopt_levels = 0, threads = 0;
    if (sa.levels_arg) {
        strcpy(a.name, "--levels");
        if (cli_args_int(&a, sa.levels_arg, 2, DRAWBAR_STUDY_MAX_LEVELS, &levels))
            return CLI_EXIT_USAGE;
        for (int k = 0; k < spec.nparams; k++)
            spec.params[k].levels = (int)levels;
    }
    if (sa.kmopt_arg) {
        strcpy(a.name, "--kmopt-levels");
        if (cli_args_int(&a, sa.kmopt_arg, 2, 1000, &kmopt_levels))
            return CLI_EXIT_USAGE;
    }
    if (sa.threads_arg) {
        strcpy(a.name, "--threads");
        if (cli_args_int(&a, sa.threads_arg, 1, 1024, &threads))
            return CLI_EXIT_USAGE;
        spec.threads = (int)threads;
    }
    if (sa.nvary > 0) {
        spec.nparams = sa.nvary;
        for (int k = 0; k < sa.nvary; k++)
            if (parse_vary(sa.vary[k], levels, &spec.params[k], err, sizeof err))
                return cli_usage_error(&a, "--vary: %s", err);
    }
    if (sa.gradient_arg) {
        if (strcmp(sa.gradient_arg, "implicit") == 0)
            spec.gradient = DRAWBAR_GRADIENT_IMPLICIT;
        else if (strcmp(sa.gradient_arg, "central") == 0)
            spec.gradient = DRAWBAR_GRADIENT_CENTRAL;
        else
            return cli_usage_error(&a, "--gradient: '%s' is not one of "
                                   "implicit, central", sa.gradient_arg);
    }
    if (sa.delta_arg) {
        char *end;
        errno = 0;
        spec.delta = strtod(sa.delta_arg, &end);
        if (end == sa.delta_arg || *end || errno || !(spec.delta > 0.0)
            || !(spec.delta <= 0.1))
            return cli_usage_error(&a, "--delta: '%s' is not a number in "
                                   "(0, 0.1]", sa.delta_arg);
    }
    const char *ext = "svg";
    if (sa.format_arg) {
        if (strcmp(sa.format_arg, "svg") && strcmp(sa.format_arg, "png")
            && strcmp(sa.format_arg, "pdf"))
            return cli_usage_error(&a, "--plot-format: '%s' is not one of svg, "
                                   "png, pdf", sa.format_arg);
        ext = sa.format_arg;
    }
    /* Regressors A, B, C (default: the thesis's K_M, L, K_W). */
    char regbuf[3][32] = {"K_M", "L", "K_W"};
    if (sa.regressors_arg) {
        const char *s = sa.regressors_arg;
        for (int j = 0; j < 3; j++) {
            const char *c = strchr(s, ',');
            size_t len = c ? (size_t)(c - s) : strlen(s);
            if ((j < 2 && !c) || (j == 2 && c) || len == 0 || len >= 32)
                return cli_usage_error(&a, "--regressors: '%s' is not three "
                                       "names A,B,C", sa.regressors_arg);
            memcpy(regbuf[j], s, len);
            regbuf[j][len] = '\0';
            s = c ? c + 1 : s;
        }
        if (!strcmp(regbuf[0], regbuf[1]) || !strcmp(regbuf[0], regbuf[2])
            || !strcmp(regbuf[1], regbuf[2]))
            return cli_usage_error(&a, "--regressors: give three different "
                                   "parameters");
    }
    const char *reg[3] = {regbuf[0], regbuf[1], regbuf[2]};
    int reg_k[3];
    int do_regression = 1;
    for (int j = 0; j < 3; j++) {
        reg_k[j] = find_varied(&spec, reg[j]);
        if (reg_k[j] < 0) {
            if (sa.regressors_arg)
                return cli_usage_error(&a, "--regressors: %s is not varied "
                                       "(add --vary %s=MIN:MAX:N)", reg[j],
                                       reg[j]);
            do_regression = 0; /* the default regressors are not all varied */
        }
    }
    if (do_regression && (spec.params[reg_k[0]].levels < 3
                          || spec.params[reg_k[1]].levels < 3))
        return cli_usage_error(&a, "--regressors: %s and %s enter squared: "
                               "vary them on at least 3 levels", reg[0], reg[1]);

    int status = cli_setup_load(&setup);
    if (status != CLI_EXIT_OK)
        return status;
    spec.tractor = setup.tractor;
    spec.soil_front = setup.soil_front;
    spec.soil_rear = setup.soil_rear;
    if (sa.pull_arg && strcmp(sa.pull_arg, "sweet") == 0) {
        spec.pull_sweet = 1;
    } else if (sa.pull_arg) {
        if (cli_parse_pull(sa.pull_arg, spec.tractor.W, &spec.F_DP, err,
                           sizeof err) != 0)
            return cli_usage_error(&a, "--pull: %s", err);
        if (!(spec.F_DP > 0.0))
            return cli_usage_error(&a, "--pull: must be positive (eta_S is "
                                   "undefined at zero pull)");
    }
    drawbar_error cerr_;
    int rc = drawbar_study_check(&spec, &cerr_);
    if (rc != DRAWBAR_OK)
        return cli_usage_error(&a, "%s", cerr_.message);

    /* The output directory. */
    outdir od;
    memset(&od, 0, sizeof od);
    od.dir = sa.out_arg ? sa.out_arg : "study";
    if (mkdir(od.dir, 0777) != 0 && errno != EEXIST) {
        cli_error_msg("cannot create the directory '%s': %s", od.dir,
                      strerror(errno));
        return CLI_EXIT_WRITE;
    }
    struct stat st;
    if (stat(od.dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        cli_error_msg("'%s' is not a directory", od.dir);
        return CLI_EXIT_WRITE;
    }
    if (!sa.no_plots) {
        char probe[64];
        snprintf(probe, sizeof probe, "x.%s", ext);
        if (!cli_plot_device(probe)) {
            cli_error_msg("no PLplot driver for %s figures is installed "
                          "(use --plot-format or --no-plots)", ext);
            return CLI_EXIT_USAGE;
        }
    }

    /* ---- sweep and gradients ---- */
    progress_state ps = {-1};
    if (!sa.quiet && isatty(STDERR_FILENO)) {
        spec.progress = progress_bar;
        spec.progress_user = &ps;
    }
    drawbar_study_result res = {0};
    memset(&res, 0, sizeof res);
    rc = drawbar_study_run(&spec, &res, &cerr_);
    if (rc != DRAWBAR_OK)
        return cli_status_exit_e(rc, "study", &cerr_);
    int np = spec.nparams;
    double t_sweep = now_seconds();

    status = CLI_EXIT_OK;
    if (write_sweep(&od, &spec, &res) != 0) {
        cli_error_msg("%s", od.err);
        drawbar_study_result_free(&res);
        return CLI_EXIT_WRITE;
    }

    /* ---- direction cosines ---- */
    drawbar_cosine_summary cs[3 * DRAWBAR_STUDY_MAX_PARAMS];
    int have_cos = 0;
    if (res.grad && drawbar_study_cosines(&res, cs) == DRAWBAR_OK) {
        have_cos = 1;
        if (write_sensitivity(&od, &spec, cs) != 0) {
            cli_error_msg("%s", od.err);
            drawbar_study_result_free(&res);
            return CLI_EXIT_WRITE;
        }
    } else {
        cli_error_msg("study: no gradient could be computed: "
                      "sensitivity.csv not written");
        status = CLI_EXIT_NOCONV;
    }

    /* ---- regression (3.1) ---- */
    double coef[3][9], R2[3] = {NAN, NAN, NAN};
    double *col[3] = {NULL, NULL, NULL}, *y[3] = {NULL, NULL, NULL};
    double *fit[3] = {NULL, NULL, NULL};
    int *use[3] = {NULL, NULL, NULL};
    int have_reg = 0;
    size_t n = res.n;
    if (do_regression) {
        int okm = 1;
        for (int j = 0; j < 3; j++) {
            col[j] = malloc(n * sizeof *col[j]);
            y[j] = malloc(n * sizeof *y[j]);
            fit[j] = malloc(n * sizeof *fit[j]);
            use[j] = malloc(n * sizeof *use[j]);
            okm = okm && col[j] && y[j] && fit[j] && use[j];
        }
        if (okm) {
            for (size_t i = 0; i < n; i++) {
                const drawbar_point *p = &res.points[i];
                for (int j = 0; j < 3; j++)
                    col[j][i] = res.x[i * (size_t)np + (size_t)reg_k[j]];
                int ok = res.status[i] == DRAWBAR_OK;
                y[0][i] = p->eta_T;
                y[1][i] = p->eta_S;
                y[2][i] = p->eta_M;
                use[0][i] = ok;
                use[1][i] = ok && p->K_P_defined;
                use[2][i] = ok;
            }
            have_reg = 1;
            for (int e = 0; e < 3; e++) {
                int r = drawbar_regression_fit(n, col[0], col[1], col[2], y[e],
                                               use[e], coef[e], &R2[e]);
                if (r != DRAWBAR_OK) {
                    have_reg = 0;
                    break;
                }
                for (size_t i = 0; i < n; i++)
                    fit[e][i] = drawbar_regression_eval(coef[e], col[0][i],
                                                        col[1][i], col[2][i]);
            }
            if (!have_reg) {
                cli_error_msg("study: the regression (3.1) failed: the "
                              "regressors %s, %s, %s do not vary enough",
                              reg[0], reg[1], reg[2]);
                status = CLI_EXIT_NOCONV;
            } else if (write_regression(&od, (const double(*)[9])coef, R2) != 0) {
                cli_error_msg("%s", od.err);
                status = CLI_EXIT_WRITE;
            }
        } else {
            cli_error_msg("out of memory");
            status = CLI_EXIT_INTERNAL;
        }
    }

    /* ---- optimum of A over the (C, B) grid: (3.2) and the full model ---- */
    int have_kmopt = 0;
    size_t nc = 0, nb = 0;
    double *cv = NULL, *bv = NULL, *xo = NULL, *eo = NULL;
    int *so = NULL;
    double corner_model[2] = {NAN, NAN}, corner_eta[2] = {NAN, NAN};
    int corners = have_reg && !strcmp(reg[1], "L") && !strcmp(reg[2], "K_W");
    static const double corner_C[2] = {1.0, 0.7}, corner_B[2] = {0.0, 0.03};
    const drawbar_study_param *pA = have_reg ? &spec.params[reg_k[0]] : NULL;
    const drawbar_study_param *pB = have_reg ? &spec.params[reg_k[1]] : NULL;
    const drawbar_study_param *pC = have_reg ? &spec.params[reg_k[2]] : NULL;
    if (have_reg && status == CLI_EXIT_OK) {
        drawbar_study_param gc = *pC, gb = *pB;
        if (kmopt_levels) {
            gc.levels = (int)kmopt_levels;
            gb.levels = (int)kmopt_levels;
        }
        nc = (size_t)gc.levels;
        nb = (size_t)gb.levels;
        cv = malloc(nc * sizeof *cv);
        bv = malloc(nb * sizeof *bv);
        xo = malloc((nc * nb + 2) * sizeof *xo);
        eo = malloc((nc * nb + 2) * sizeof *eo);
        so = malloc((nc * nb + 2) * sizeof *so);
        if (cv && bv && xo && eo && so) {
            for (size_t i = 0; i < nc; i++)
                cv[i] = drawbar_study_level(&gc, (int)i);
            for (size_t j = 0; j < nb; j++)
                bv[j] = drawbar_study_level(&gb, (int)j);
            rc = drawbar_maximise_eta_grid(&spec.tractor, &spec.soil_front,
                                           &spec.soil_rear, spec.F_DP,
                                           spec.pull_sweet, pA->name, pA->min,
                                           pA->max, pC->name, cv, nc, pB->name,
                                           bv, nb, spec.threads,
                                           &spec.options, xo, eo, so);
            if (rc == DRAWBAR_OK && corners) {
                /* the two layouts of the summary (2 x 1 "grid" each) */
                for (int q = 0; q < 2; q++) {
                    int sq;
                    drawbar_maximise_eta_grid(&spec.tractor, &spec.soil_front,
                                              &spec.soil_rear, spec.F_DP,
                                              spec.pull_sweet, pA->name,
                                              pA->min, pA->max, pC->name,
                                              &corner_C[q], 1, pB->name,
                                              &corner_B[q], 1, spec.threads,
                                              &spec.options, &corner_model[q],
                                              &corner_eta[q], &sq);
                }
            }
            if (rc == DRAWBAR_OK) {
                cli_outfile o;
                if (open_out(&od, "kmopt.csv", &o) != 0) {
                    cli_error_msg("%s", od.err);
                    status = CLI_EXIT_WRITE;
                } else {
                    fprintf(o.f, "%s,%s,%s_opt_regression,%s_opt_model,"
                            "eta_T_opt_model\n", pC->name, pB->name, pA->name,
                            pA->name);
                    for (size_t i = 0; i < nc; i++)
                        for (size_t j = 0; j < nb; j++) {
                            size_t q = i * nb + j;
                            fprintf(o.f, "%.10g,%.10g,%.10g,", cv[i], bv[j],
                                    drawbar_regression_opt(coef[0], bv[j], cv[i]));
                            if (so[q] == DRAWBAR_OK)
                                fprintf(o.f, "%.10g,%.10g\n", xo[q], eo[q]);
                            else
                                fputs(",\n", o.f);
                        }
                    if (commit_out(&od, "kmopt.csv", &o) != 0) {
                        cli_error_msg("%s", od.err);
                        status = CLI_EXIT_WRITE;
                    } else {
                        have_kmopt = 1;
                    }
                }
            } else {
                cli_error_msg("study: optimum over %s: %s", pA->name,
                              drawbar_strerror(rc));
                status = CLI_EXIT_NOCONV;
            }
        } else {
            cli_error_msg("out of memory");
            status = CLI_EXIT_INTERNAL;
        }
    }

    /* ---- figures ---- */
    char title[600];
    cli_setup_title(&setup, "", title, sizeof title);
    if (!sa.no_plots && status == CLI_EXIT_OK) {
        char path[CLI_OUTFILE_PATH_MAX], name[64], perr[1024];
        const char *names[DRAWBAR_STUDY_MAX_PARAMS];
        for (int k = 0; k < np; k++)
            names[k] = spec.params[k].name;
        int bad = 0;
        if (have_cos) {
            snprintf(name, sizeof name, "cosines.%s", ext);
            join(path, sizeof path, od.dir, name);
            if (cli_plot_cosines(path, names, np, cs, title, perr, sizeof perr))
                bad = 1;
            else if (od.nfiles < 16)
                snprintf(od.files[od.nfiles++], sizeof od.files[0], "%s", name);
        }
        if (have_reg && !bad) {
            for (int e = 0; e < 3 && !bad; e++) {
                snprintf(name, sizeof name, "surface_%s.%s", eff_names[e], ext);
                join(path, sizeof path, od.dir, name);
                const double *cl = cv ? cv : NULL;
                double cl_study[DRAWBAR_STUDY_MAX_LEVELS];
                int ncl = pC->levels;
                if (!cl || ncl > 12) {
                    /* at most 12 panels: spread over the range */
                    if (ncl > 12)
                        ncl = 12;
                    drawbar_study_param g = *pC;
                    g.levels = ncl;
                    for (int i = 0; i < ncl; i++)
                        cl_study[i] = drawbar_study_level(&g, i);
                    cl = cl_study;
                } else {
                    for (int i = 0; i < ncl; i++)
                        cl_study[i] = drawbar_study_level(pC, i);
                    cl = cl_study;
                }
                if (cli_plot_surface(path, eff_labels[e], coef[e], coef[0], reg,
                                     pA->min, pA->max, pB->min, pB->max, cl,
                                     ncl, title, perr, sizeof perr))
                    bad = 1;
                else if (od.nfiles < 16)
                    snprintf(od.files[od.nfiles++], sizeof od.files[0], "%s",
                             name);
            }
            if (!bad) {
                snprintf(name, sizeof name, "scatter.%s", ext);
                join(path, sizeof path, od.dir, name);
                const double *mm[3] = {y[0], y[1], y[2]};
                const double *ff[3] = {fit[0], fit[1], fit[2]};
                const int *uu[3] = {use[0], use[1], use[2]};
                if (cli_plot_scatter(path, mm, ff, uu, n, R2, title, perr,
                                     sizeof perr))
                    bad = 1;
                else if (od.nfiles < 16)
                    snprintf(od.files[od.nfiles++], sizeof od.files[0], "%s",
                             name);
            }
        }
        if (bad) {
            cli_error_msg("%s", perr);
            status = CLI_EXIT_WRITE;
        }
    }
    double t_end = now_seconds();

    /* ---- summary ---- */
    if (out && !sa.quiet) {
        char fb[64];
        size_t n_noeq = 0, n_other = 0;
        double lo[3] = {INFINITY, INFINITY, INFINITY};
        double hi[3] = {-INFINITY, -INFINITY, -INFINITY};
        for (size_t i = 0; i < n; i++) {
            if (res.status[i] == DRAWBAR_ENOEQUIL)
                n_noeq++;
            else if (res.status[i] != DRAWBAR_OK)
                n_other++;
            if (res.status[i] != DRAWBAR_OK)
                continue;
            const drawbar_point *p = &res.points[i];
            double v[3] = {p->eta_T, p->eta_S, p->eta_M};
            for (int e = 0; e < 3; e++) {
                if (e == 1 && !p->K_P_defined)
                    continue;
                lo[e] = fmin(lo[e], v[e]);
                hi[e] = fmax(hi[e], v[e]);
            }
        }
        fprintf(out, "drawbar study: %s\n", title);
        if (spec.pull_sweet) {
            fprintf(out, "  pull: each configuration at its own sweet spot\n");
        } else {
            fmt_kn(fb, sizeof fb, spec.F_DP);
            fprintf(out, "  pull: F_DP = %s (F_DP/W = %.4f for the base "
                    "tractor)\n", fb, spec.F_DP / spec.tractor.W);
        }
        fprintf(out, "  varied:");
        for (int k = 0; k < np; k++)
            fprintf(out, "%s %s %.6g..%.6g (%d)", k ? "," : "",
                    spec.params[k].name, spec.params[k].min,
                    spec.params[k].max, spec.params[k].levels);
        fprintf(out, "\n");
        fprintf(out, "  configurations: %zu, solved %zu", n, res.n_ok);
        if (n_noeq)
            fprintf(out, ", no equilibrium %zu", n_noeq);
        if (n_other)
            fprintf(out, ", failed %zu", n_other);
        fprintf(out, "; largest residual %.2g (relative to W)\n",
                res.max_residual);
        if (res.n_ok) {
            for (int e = 0; e < 3; e++)
                fprintf(out, "  %-6s %.2f .. %.2f %%\n", eff_names[e],
                        100.0 * lo[e], 100.0 * hi[e]);
        }
        if (have_cos) {
            int order[DRAWBAR_STUDY_MAX_PARAMS];
            for (int k = 0; k < np; k++)
                order[cs[k].rank - 1] = k;
            fprintf(out, "  most influential on eta_T (median |direction "
                    "cosine|):");
            for (int r = 0; r < np && r < 3; r++)
                fprintf(out, "%s %s (%.3f)", r ? "," : "",
                        spec.params[order[r]].name,
                        cs[order[r]].influence);
            fprintf(out, "\n");
        }
        if (have_reg) {
            fprintf(out, "  regression (3.1): eta = a1 + a2 %s + a3 %s + a4 %s"
                    " + a5 %s^2 + a6 %s^2\n"
                    "                    + a7 %s*%s + a8 %s*%s + a9 %s*%s\n",
                    reg[0], reg[1], reg[2], reg[0], reg[1], reg[0], reg[2],
                    reg[0], reg[1], reg[2], reg[1]);
            fprintf(out, "    %-6s", "");
            for (int j = 0; j < 9; j++)
                fprintf(out, " %10s%d", "a", j + 1);
            fprintf(out, " %8s\n", "R2");
            for (int e = 0; e < 3; e++) {
                fprintf(out, "    %-6s", eff_names[e]);
                for (int j = 0; j < 9; j++)
                    fprintf(out, " %11.4g", coef[e][j]);
                fprintf(out, " %8.5f\n", R2[e]);
            }
        }
        if (have_kmopt && corners) {
            static const char *const lay[2] = {
                "isodiametric, no lead (K_W = 1, L = 0)",
                "row-crop layout (K_W = 0.7, L = 0.03)"};
            for (int q = 0; q < 2; q++)
                fprintf(out, "  %s_opt at %s: %.4f (3.2), %.4f full model "
                        "(eta_T %.2f %%)\n", reg[0], lay[q],
                        drawbar_regression_opt(coef[0], corner_B[q],
                                               corner_C[q]),
                        corner_model[q], 100.0 * corner_eta[q]);
        }
        fprintf(out, "  files in %s/:", od.dir);
        for (int f = 0; f < od.nfiles; f++)
            fprintf(out, " %s", od.files[f]);
        fprintf(out, "\n");
        fprintf(out, "  wall time: %.3f s (sweep %.3f s, gradients %.3f s, "
                "files, fit, optimum and figures %.3f s); %llu solves\n",
                t_end - t_start, res.sweep_seconds, res.gradient_seconds,
                t_end - t_sweep, res.solves);
    }

    for (int j = 0; j < 3; j++) {
        free(col[j]);
        free(y[j]);
        free(fit[j]);
        free(use[j]);
    }
    free(cv);
    free(bv);
    free(xo);
    free(eo);
    free(so);
    drawbar_study_result_free(&res);
    return status;
}

int cmd_study(int argc, char **argv)
{
    int status = cli_study_run(argc, argv, stdout);
    return cli_finish_stdout(status);
}
