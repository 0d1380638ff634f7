/*
 * args.h -- command-line option parsing for the drawbar subcommands.
 *
 * Every subcommand accepts long options in both forms "--opt value" and
 * "--opt=value", flags without a value ("--help"), and positional
 * arguments.  A subcommand loops over cli_args_next() and asks
 * cli_args_is() which option it has; the value is fetched with
 * cli_args_value(), which reports a missing value itself.
 *
 * Example:
 *   cli_args a;
 *   cli_args_init(&a, argc, argv, "drawbar solve");
 *   while (cli_args_next(&a)) {
 *       if (cli_args_is(&a, "--pull")) { if (!(pull = cli_args_value(&a))) return 2; }
 *       else return cli_args_unknown(&a);
 *   }
 */
#ifndef DRAWBAR_CLI_ARGS_H
#define DRAWBAR_CLI_ARGS_H

#include <stddef.h>

/* Exit statuses of the drawbar program (see doc/drawbar.1). */
enum cli_exit {
    CLI_EXIT_OK = 0,       /* success */
    CLI_EXIT_INTERNAL = 1, /* out of memory or an unexpected library status */
    CLI_EXIT_USAGE = 2,    /* bad input or usage */
    CLI_EXIT_NOEQUIL = 3,  /* no equilibrium (pull above the traction limit,
                              wheel load that no entry angle carries) */
    CLI_EXIT_NOCONV = 4,   /* the solver did not converge */
    CLI_EXIT_WRITE = 5     /* an output file (or stdout) cannot be written */
};

/* The state of one pass over a subcommand's arguments. */
typedef struct {
    int argc;            /* the subcommand's argc (argv[0] is its name) */
    char **argv;         /* the subcommand's argv */
    int i;               /* index of the current argument */
    const char *cmd;     /* message prefix, e.g. "drawbar solve" */
    const char *arg;     /* the current argument as given */
    const char *inline_value; /* the part after '=' of "--opt=value", or NULL */
    int positional;      /* 1 when the current argument is not an option */
    int options_done;    /* 1 after "--": everything else is positional */
    char name[64];       /* the option name without "=value" ("--pull") */
} cli_args;

/* Start parsing: argv[0] is the subcommand name and is skipped; cmd is the
 * prefix of messages ("drawbar solve"). */
void cli_args_init(cli_args *a, int argc, char **argv, const char *cmd);

/* Advance to the next argument.  Returns 1 when there is one (then
 * a->positional tells whether it is an option), 0 at the end. */
int cli_args_next(cli_args *a);

/* 1 when the current argument is the option name (e.g. "--pull"), in
 * either form "--pull X" or "--pull=X"; 0 otherwise (or when positional). */
int cli_args_is(const cli_args *a, const char *name);

/* The value of the current option: the inline "=value" or the next
 * argument (which is then consumed).  When there is none, prints
 * "CMD: --pull: missing value" to stderr and returns NULL; so it does when
 * the next argument looks like an option ("--" and a letter, "--", "-h":
 * "CMD: --tractor: missing value (got the option --pull; ...)") -- a value
 * that really starts so is given inline, "--tractor=--odd-name".  Negative
 * numbers ("--slip -0.1") and "-" are values. */
const char *cli_args_value(cli_args *a);

/* For a flag that takes no value: returns 0, or prints
 * "CMD: option --help takes no value" and returns -1 if "=value" was given. */
int cli_args_flag(const cli_args *a);

/* Print "CMD: unknown option '--foo' (see 'CMD --help')" (or "unexpected
 * argument 'foo'" for a positional one) and return CLI_EXIT_USAGE. */
int cli_args_unknown(const cli_args *a);

/* Print "CMD: " followed by the formatted message and a newline to stderr.
 * Returns CLI_EXIT_USAGE so that callers can write
 * "return cli_usage_error(&a, ...)". */
int cli_usage_error(const cli_args *a, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Print "drawbar: " followed by the formatted message and a newline to
 * stderr (errors that are not about the command line). */
void cli_error_msg(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;

/* Parse a positive integer option value (e.g. --points) into *out; on
 * failure prints "CMD: --points: 'x' is not an integer from MIN to MAX"
 * and returns -1. */
int cli_args_int(const cli_args *a, const char *text, long min, long max,
                 long *out);

#endif
