/*
 * args.c -- long-option parsing shared by the drawbar subcommands.
 */
#include "args.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void cli_args_init(cli_args *a, int argc, char **argv, const char *cmd)
{
    memset(a, 0, sizeof *a);
    a->argc = argc;
    a->argv = argv;
    a->i = 0;
    a->cmd = cmd;
}

int cli_args_next(cli_args *a)
{
    a->i++;
    if (a->i >= a->argc)
        return 0;
    a->arg = a->argv[a->i];
    a->inline_value = NULL;
    a->name[0] = '\0';
    if (!a->options_done && strcmp(a->arg, "--") == 0) {
        a->options_done = 1;
        return cli_args_next(a);
    }
    /* "-" alone is a positional argument (stdout / stdin by convention). */
    a->positional = a->options_done || a->arg[0] != '-' || a->arg[1] == '\0';
    if (a->positional)
        return 1;
    const char *eq = strchr(a->arg, '=');
    size_t len = eq ? (size_t)(eq - a->arg) : strlen(a->arg);
    if (len >= sizeof a->name)
        len = sizeof a->name - 1;
    memcpy(a->name, a->arg, len);
    a->name[len] = '\0';
    if (eq)
        a->inline_value = eq + 1;
    return 1;
}

int cli_args_is(const cli_args *a, const char *name)
{
    return !a->positional && strcmp(a->name, name) == 0;
}

/* 1 when an argument in a value's place looks like an option itself: "--"
 * and a letter ("--pull"), "--" or "-h".  Negative numbers ("-0.1",
 * "-5kN") and "-" (standard input/output) do not. */
static int looks_like_option(const char *v)
{
    return (v[0] == '-' && v[1] == '-' && isalpha((unsigned char)v[2]))
           || strcmp(v, "--") == 0 || strcmp(v, "-h") == 0;
}

const char *cli_args_value(cli_args *a)
{
    if (a->inline_value)
        return a->inline_value;
    if (a->i + 1 >= a->argc) {
        fprintf(stderr, "%s: %s: missing value (see '%s --help')\n",
                a->cmd, a->name, a->cmd);
        return NULL;
    }
    const char *v = a->argv[a->i + 1];
    if (looks_like_option(v)) {
        fprintf(stderr, "%s: %s: missing value (got the option %s; write "
                "%s=%s if that is the value)\n", a->cmd, a->name, v, a->name,
                v);
        return NULL;
    }
    a->i++;
    return v;
}

int cli_args_flag(const cli_args *a)
{
    if (a->inline_value) {
        fprintf(stderr, "%s: option %s takes no value\n", a->cmd, a->name);
        return -1;
    }
    return 0;
}

int cli_args_unknown(const cli_args *a)
{
    if (a->positional)
        fprintf(stderr, "%s: unexpected argument '%s' (see '%s --help')\n",
                a->cmd, a->arg, a->cmd);
    else
        fprintf(stderr, "%s: unknown option '%s' (see '%s --help')\n",
                a->cmd, a->name, a->cmd);
    return CLI_EXIT_USAGE;
}

int cli_usage_error(const cli_args *a, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "%s: ", a->cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return CLI_EXIT_USAGE;
}

void cli_error_msg(const char *fmt, ...)
{
    va_list ap;
    fputs("drawbar: ", stderr);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

int cli_args_int(const cli_args *a, const char *text, long min, long max,
                 long *out)
{
    char *end;
    errno = 0;
    long v = strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno != 0 || v < min || v > max) {
        fprintf(stderr, "%s: %s: '%s' is not an integer from %ld to %ld\n",
                a->cmd, a->name, text, min, max);
        return -1;
    }
    *out = v;
    return 0;
}
