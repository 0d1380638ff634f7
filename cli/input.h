/*
 * input.h -- reading tractors and soils: preset names or INI files (inih),
 * and --set KEY=VALUE overrides.  All messages have the form
 *   FILE:LINE: KEY: what is wrong and what is allowed
 * (or "--set: KEY: ..." for command-line overrides).
 *
 * Tractor file:                      Soil file:
 *   [tractor]                          [soil]
 *   W = 87.2 kN   (or mass = 8890 kg)  n = 0.806
 *   B = 2.88 m                         k_c = 1.56e5
 *   K_M = 0.58    (or front_axle_share)  ...
 *   h = 0.56 m
 *   L = 6.59 %    (or lead, or tau_d)
 *   eta_tr = 0.867
 *   tau_tr = 100
 *   [front_tyres]
 *   r = 0.702 m   (or K_W = 0.78 in [tractor])
 *   b = 0.600 m
 *   [rear_tyres]
 *   r = 0.900 m
 *   b = 0.750 m
 *
 * Keys are the names of drawbar_tractor_params() / drawbar_soil_params();
 * a value may carry a unit of its parameter's dimension (cli_parse_quantity).
 * Of each group W|mass, K_M|front_axle_share|l1|l2, L|lead|tau_d and
 * [front_tyres] r|K_W exactly one is required; B, h, eta_tr and the tyre
 * widths are required; tau_tr is optional (default 100, an assumption: it
 * scales only the engine speed and torque).  [tractor] may also give
 * wheel_model = NAME (a drawbar_wheel_model_name: wong-reece, the default,
 * brixius, wismer-luth, zoz, schreiber), which --wheel-model overrides; an
 * unknown name is "FILE:LINE: wheel_model: 'x' is not a wheel model ...".  In a soil file every key is
 * required except c_3 (default -0.125, thesis section 2.1.2).  Derived keys
 * (K_W, tau_d, l1, l2) are applied after all primary values.  Unknown,
 * duplicated or conflicting keys and sections, bad numbers, NaN, unknown
 * units, out-of-range values, empty files, NUL bytes, invalid UTF-8 and
 * lines longer than inih's buffer are all errors.  Comments start with ';'
 * or '#' at the start of a line, or ' ;' after a value.
 *
 * The reader sets inih's runtime globals (ini_allow_multiline = false, ...)
 * before each parse: not thread-safe, meant for the single-threaded CLI.
 */
#ifndef DRAWBAR_CLI_INPUT_H
#define DRAWBAR_CLI_INPUT_H

#include <stdio.h>
#include <string.h>
#include "drawbar.h"

/* The status of a library check; on failure the message of its report e
 * copied into msg (size n), for the messages built around it. */
static inline int cli_check_msg(int status, const drawbar_error *e, char *msg,
                                size_t n)
{
    if (status != DRAWBAR_OK && n > 0) {
        size_t len = strlen(e->message);
        len = len < n ? len : n - 1;
        memcpy(msg, e->message, len);
        msg[len] = '\0';
    }
    return status;
}

typedef struct {
    char msg[1024]; /* the full message, ready to print */
} cli_error;

/* Load a tractor: a preset name (drawbar_tractor_presets) or an INI file
 * path.  Returns 0, or -1 with err filled (exit status 2 in the CLI). */
int cli_load_tractor(const char *name_or_file, drawbar_tractor *t, cli_error *err);

/* Load a soil: a preset name or an INI file with one [soil] section. */
int cli_load_soil(const char *name_or_file, drawbar_soil *s, cli_error *err);

/*
 * Apply one --set KEY=VALUE.  KEY is any tractor key (W, B, K_M, r_f, r_r,
 * b_f, b_r, h, L, eta_tr, tau_tr and aliases mass, front_axle_share, lead,
 * K_W, tau_d), or a soil key (n, k_c, ...), which applies to both axles'
 * soils, or front.KEY / rear.KEY for one axle's soil.  VALUE may carry a
 * unit.  Returns 0, or -1 with err filled.
 */
int cli_apply_set(const char *assignment, drawbar_tractor *t,
                  drawbar_soil *front, drawbar_soil *rear, cli_error *err);

/* Write a tractor / soil as an INI file that cli_load_* reads back bit for
 * bit (shortest round-trip decimal of every SI value), with a comment per
 * key (description, unit, and the preset's notes on derived or assumed
 * values when preset != NULL).  Returns 0, or -1 on a write error. */
int cli_write_tractor_ini(FILE *f, const drawbar_tractor *t,
                          const drawbar_tractor_preset *preset);
int cli_write_soil_ini(FILE *f, const drawbar_soil *s,
                       const drawbar_soil_preset *preset);

/* 1 when [name] is a section of a tractor file that another reader owns
 * and cli_load_tractor skips: "engine", "gearbox", "fuel" (read by
 * engine_input.h) and "ballast". */
int cli_input_delegated_section(const char *name);

#endif
