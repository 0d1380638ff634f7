/*
 * drawbar_io.h -- the file formats, units and defaults of drawbar: what the
 * `drawbar` command reads, for any front end (a C program, the Python
 * package, a web page).  Everything here is part of libdrawbar; nothing
 * prints, nothing exits, there is no global state: every function is safe
 * to call from several threads on distinct arguments.
 *
 * Errors on user input fill a caller-owned drawbar_error (drawbar.h): the
 * status, the file (the name given for a FILE * or a buffer), the 1-based
 * line, the key, the offending value and the whole message
 *   FILE:LINE: KEY: what is wrong (what is valid)
 * Every function returns DRAWBAR_OK or that status (DRAWBAR_EINVAL for bad
 * input, DRAWBAR_ENOMEM when memory ran out).
 *
 * ---- INI files (tractor, soil, engine, implement) --------------------------
 *
 * One reader and one set of rules for every file kind and section:
 *   - UTF-8 text (a byte order mark is skipped, CRLF line ends accepted);
 *     NUL bytes and invalid UTF-8 are errors;
 *   - a file holds at most DRAWBAR_IO_FILE_MAX bytes, a line at most
 *     DRAWBAR_IO_LINE_MAX characters (long comments, e.g. a data path in a
 *     calibrated soil file, read back);
 *   - "[section]" headers, "key = value" lines (the first '=' splits),
 *     comments starting with ';' or '#' at the start of a line or with " ;"
 *     after a value; anything else is a syntax error;
 *   - unknown, duplicated or missing sections and keys, keys outside a
 *     section, bad numbers, NaN and Inf, unknown units and out-of-range
 *     values are errors that name the line and the key.
 * A value may carry a unit of its parameter's dimension
 * (drawbar_quantity_parse); a bare number is SI.
 *
 * Tractor file ("drawbar show tractor standard" prints one):
 *   [tractor]      W = 87.2 kN (or mass = 8890 kg), B, K_M (or
 *                  front_axle_share, l1, l2), h, L (or lead, or tau_d),
 *                  eta_tr, tau_tr (optional, default 100: it scales only the
 *                  engine speed and torque), K_W (instead of [front_tyres]
 *                  r), wheel_model = wong-reece (default) | brixius |
 *                  wismer-luth | zoz | schreiber, drive = mfwd (default) |
 *                  2wd, tyre_contact = keller (default) | wong (the
 *                  flexible tyre's contact, doc/model.md section 11)
 *   [front_tyres]  r, b, and optionally d, h_s, delta, pressure,
 *   [rear_tyres]   carcass_stiffness, designation = 600/65R38, 18.4-38,
 *                  VF 650/65R38 166D ... (drawbar_tyre_designation_parse;
 *                  gives b, d, h_s and the rolling radius r -- rear, and
 *                  front when K_W is not given -- when those are not given)
 *   [engine]       optional (for `drawbar field`), see drawbar_engine_load
 *   [gearbox]
 *   [fuel]
 *   [ballast]      optional: front_carrier, rear_ballast (m), max_mass (kg),
 *                  min_front_share, tyre_table_front, tyre_table_rear,
 *                  max_subsoil_stress or soil_strength (per horizon,
 *                  drawbar_soil_strength_parse), profile
 *                  (drawbar_tyre_table_parse)
 * Derived keys (K_W, tau_d, l1, l2) are applied after all primary values.
 *
 * Soil file: one [soil] section with every key of drawbar_soil_params()
 * except c_3 (default -0.125, thesis section 2.1.2), CI and schreiber_*
 * (optional, 0: not given).
 *
 * Engine sections (of a tractor file or a separate engine file):
 *   [engine]   speeds = 1000, 1400, 2200 rpm ; full-load curve
 *              torques = 400, 510, 369 N m
 *              high_idle = 2350 rpm           ; or droop = 6.8 %
 *              rated_speed = 2200 rpm         ; optional: the last speed
 *   [gearbox]  ratios = 345.4, 282.9          ; engine / rear axle speed
 *              names = L1, L2                 ; optional (default 1, 2, ...)
 *              tau_d = 1.40                   ; optional, checked against L
 *   [fuel]     model = map | asabe-d497 (default, when there is no map)
 *              density = 0.835 kg/L           ; default 835 kg/m^3
 *              speeds, torques                ; the map's rows and columns
 *              sfc_1 .. sfc_N = 320, 240 g/kWh ; one row per speed (g/kWh
 *                                             ; or L/kWh)
 * A list is comma-separated; each item may carry a unit, or only the last,
 * which then applies to all.
 *
 * Implement file (ASABE D497 draft D = F_i (A + B S + C S^2) w d):
 *   [implement] name (optional), F_i (default 1), A (N/(m cm)), B, C,
 *               width (m) or tools (a count), depth (omit for minor tools),
 *               working_width (default width; required with tools)
 *
 * ---- CSV test data ---------------------------------------------------------
 *
 * A header row of column names, then one row per measured point; plain SI
 * numbers (no units, no %); fields may be quoted; blank lines are ignored,
 * lines starting with '#' are comments.  Columns: see drawbar_data_col.
 */
#ifndef DRAWBAR_IO_H
#define DRAWBAR_IO_H

#include <stdio.h>

#include "drawbar.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The largest input file, bytes (an INI file is a few hundred bytes; CSV
 * test data may be larger: DRAWBAR_IO_CSV_MAX). */
#define DRAWBAR_IO_FILE_MAX (1L << 20)
/* The longest line of an INI file, characters (without the line end). */
#define DRAWBAR_IO_LINE_MAX 65536
/* The largest CSV test-data file, bytes.  The test-data reader streams:
 * its memory is the rows read (sizeof (drawbar_data_row) each, ~140 bytes)
 * and one line, not the file. */
#define DRAWBAR_IO_CSV_MAX (1L << 30)
/* The other limits of a test-data file; each is reported by name when
 * reached ("tests.csv:7: line too long: more than 65536 characters
 * (DRAWBAR_TESTDATA_LINE_MAX)"): data rows, distinct test ids, columns,
 * characters of a line (without its end), characters of a test id
 * (DRAWBAR_TEST_ID_MAX - 1). */
#define DRAWBAR_TESTDATA_ROWS_MAX 10000000L
#define DRAWBAR_TESTDATA_TESTS_MAX 10000
#define DRAWBAR_TESTDATA_FIELDS_MAX 64
#define DRAWBAR_TESTDATA_LINE_MAX 65536

/* ------------------------------------------------------------------------ */
/* Quantities with units                                                     */
/* ------------------------------------------------------------------------ */

/*
 * Parse "27.5kN", "27500 N", "0.56m", "600 mm", "44%", "46 deg", "0.9 kPa",
 * "1.2bar", "7380 kg" into an SI value.  dimension is a drawbar_param
 * dimension: "length", "force", "mass", "pressure", "angle", "ratio",
 * "none", "modulus", "speed", "angular_speed", "torque", "power",
 * "density" (kg/m3, g/cm3, Mg/m3, t/m3; "1.45g/cm3" = 1450 kg/m^3).  A bare
 * number is SI; the number is a plain decimal (no hex, NaN or Inf); units
 * are case-sensitive.  err->message e.g. "unknown unit 'kgf' (allowed for a
 * force: N, kN, MN, lbf)", err->value the text.
 */
DRAWBAR_API int drawbar_quantity_parse(const char *text, const char *dimension,
                                       double *si, drawbar_error *err);

/* The units accepted for a dimension, as a list ("N, kN, MN, lbf"); "" for
 * an unknown dimension. */
DRAWBAR_API const char *drawbar_units_for(const char *dimension);

/* A drawbar pull: a force ("27.5kN") or a fraction of the weight W (N):
 * "0.35W", "0.35 W", "0.35*W" gives 0.35 W.  *F in N. */
DRAWBAR_API int drawbar_pull_parse(const char *text, double W, double *F,
                                   drawbar_error *err);

/* "mfwd" / "MFWD" or "2wd" / "2WD" to enum drawbar_drive; -1 otherwise. */
DRAWBAR_API int drawbar_drive_index(const char *name);
/* "mfwd" or "2wd"; NULL for an unknown value. */
DRAWBAR_API const char *drawbar_drive_name(int drive);
/* "keller" or "wong" to enum drawbar_tyre_contact (the flexible tyre's
 * contact, doc/model.md section 11); -1 otherwise. */
DRAWBAR_API int drawbar_tyre_contact_index(const char *name);
/* "keller" or "wong"; NULL for an unknown value. */
DRAWBAR_API const char *drawbar_tyre_contact_name(int contact);

/*
 * A tyre load/inflation table "PRESSURE:LOAD, PRESSURE:LOAD, ..." from the
 * maker's data book (a pressure with its unit, a bare number Pa; a load as
 * a mass, kg or t, or a force, N or kN; loads are stored in N): 2 to
 * DRAWBAR_TYRE_TABLE_MAX rows, pressures increasing, loads not decreasing.
 * err->message without file or key, e.g. "'1.2bar' is not PRESSURE:LOAD".
 */
DRAWBAR_API int drawbar_tyre_table_parse(const char *text,
                                         drawbar_tyre_load_table *table,
                                         drawbar_error *err);

/*
 * The soil's strength per horizon (drawbar_soil_strength), as
 * `drawbar compaction --soil-strength` and [ballast] soil_strength take it:
 * horizons from the surface down, separated by ',', each
 *     BOTTOM:STRENGTH           0.3m:40kPa
 *     BOTTOM:CLASS:DENSITY:WATER  0.3m:fine:1.5g/cm3:20%   (estimated,
 *                               drawbar_precompression_stress)
 * where the last horizon may leave out "BOTTOM:" and then reaches down
 * without end ("0.3m:40kPa, fine:1.5g/cm3:20%": 40 kPa down to 0.30 m,
 * the estimate below).  Units as drawbar_quantity_parse (a bare number is
 * SI: m, Pa, kg/m^3, kg/kg); CLASS as drawbar_texture_eu_index
 * ("medium-fine").  A depth on a boundary belongs to the horizon above.
 * DRAWBAR_OK; DRAWBAR_EINVAL with err->value the bad part (a horizon or
 * one of its fields) and err->message naming it and its horizon, e.g.
 * "horizon 2 ('fine:1.8g/cm3:20%'): bulk_density: ..."; *s untouched.
 */
DRAWBAR_API int drawbar_soil_strength_parse(const char *text,
                                            drawbar_soil_strength *s,
                                            drawbar_error *err);

/* The text of a strength that drawbar_soil_strength_parse reads back to
 * the same values, bit for bit: "0.3m:40kPa,fine:1.5g/cm3:20%" (the
 * shortest digits that do; class names with '-').  Into buf (len bytes,
 * DRAWBAR_SOIL_STRENGTH_TEXT_MAX always suffices); returns the length
 * written, or -1 when *s is not valid (drawbar_soil_strength_check) or
 * buf too small (buf then ""). */
#define DRAWBAR_SOIL_STRENGTH_TEXT_MAX 1024
DRAWBAR_API int drawbar_soil_strength_format(const drawbar_soil_strength *s,
                                             char *buf, size_t len);

/* A tyre designation as on the sidewall and the nominal geometry it gives
 * (src/tyre_designation.c cites the rules).  Kinds: */
enum drawbar_tyre_kind {
    DRAWBAR_TYRE_METRIC_RADIAL, /* 600/65R38     */
    DRAWBAR_TYRE_METRIC_BIAS,   /* 500/60-22.5   */
    DRAWBAR_TYRE_INCH_RADIAL,   /* 18.4R38       */
    DRAWBAR_TYRE_INCH_BIAS      /* 14.9-30       */
};
typedef struct {
    int kind;               /* enum drawbar_tyre_kind */
    char prefix[3];         /* "IF", "VF" or ""                          */
    double width;           /* nominal section width, m                  */
    double aspect;          /* aspect ratio h_s / width, -               */
    int aspect_assumed;     /* 1: an inch size, 0.85 (85 series) assumed */
    double rim;             /* rim diameter, m                           */
    double section_height;  /* h_s = aspect width, m                     */
    double diameter;        /* overall diameter rim + 2 h_s, m           */
    double rolling_radius;  /* estimate d / 2 - 0.2 h_s, m               */
    int load_index;         /* 0: none given                             */
    char speed_symbol[3];   /* "D", "A8", ... or ""                      */
} drawbar_tyre_size;

/* Parse a designation ([IF|VF] WIDTH/ASPECT R|-|B|D RIM, [IF|VF] INCH R|-
 * RIM, INCH/OLD-RIM, each optionally with "LOAD SPEED", e.g. 154D).
 * DRAWBAR_EINVAL with a message listing the accepted forms otherwise. */
DRAWBAR_API int drawbar_tyre_designation_parse(const char *text,
                                               drawbar_tyre_size *out,
                                               drawbar_error *err);

/* "metric radial", "metric bias", "inch radial", "inch bias"; NULL else. */
DRAWBAR_API const char *drawbar_tyre_kind_name(int kind);

/* ------------------------------------------------------------------------ */
/* Tractor files                                                              */
/* ------------------------------------------------------------------------ */

/* [ballast] of a tractor file: the defaults of `drawbar ballast`. */
typedef struct {
    int has_front_carrier;  double front_carrier;   /* m ahead of the front axle */
    int has_rear_ballast;   double rear_ballast;    /* m behind the rear axle    */
    int has_max_mass;       double max_mass;        /* kg                        */
    int has_min_front_share; double min_front_share; /* fraction of the weight   */
    int has_tyre_table[2];                          /* 0 front, 1 rear           */
    drawbar_tyre_load_table tyre_table[2];
    int has_max_subsoil_stress; double max_subsoil_stress; /* Pa: the limit of
                                  drawbar_stress_limit (doc/model.md 16)  */
    int has_profile; int profile; /* profile = true|false: 1 shows the
                                  compaction risk per depth of each option
                                  (drawbar ballast --profile)             */
    int has_soil_strength;      /* soil_strength = 0.3m:40kPa, 90kPa: the
                                  strength per horizon
                                  (drawbar_soil_strength_parse); not with
                                  max_subsoil_stress                      */
    drawbar_soil_strength soil_strength;
} drawbar_ballast_file;

/* The options of `drawbar ballast` for a tractor file's [ballast] section
 * b (NULL: a file without one): the defaults of
 * drawbar_ballast_options_default and drawbar_tyre_pressure_options_default
 * with the keys b gives put over them -- front_carrier, rear_ballast,
 * max_mass, min_front_share into *bo; tyre_table_front/_rear into po->table
 * and bo->tyre_table; max_subsoil_stress into the sigma_max of both
 * (depth and concentration keep their defaults), or soil_strength's
 * strength at the limit's default depth (drawbar_stress_limit_from_strength;
 * the reader refuses horizons that end above that depth).  The caller's own
 * settings (command-line options) go over these. */
DRAWBAR_API void drawbar_ballast_file_options(const drawbar_ballast_file *b,
                                              drawbar_ballast_options *bo,
                                              drawbar_tyre_pressure_options *po);

/* Everything a tractor file holds.  tractor includes wheel_model and drive;
 * engine and gearbox are valid when has_engine ([engine] and [gearbox]
 * given; [fuel] fills engine's fuel fields); ballast's own flags say which
 * of its keys were given (has_ballast: the section was there). */
typedef struct {
    drawbar_tractor tractor;
    int has_engine;
    drawbar_engine engine;
    drawbar_gearbox gearbox;
    int has_ballast;
    drawbar_ballast_file ballast;
    /* the designation of [front_tyres] (0) and [rear_tyres] (1), when
     * given, and which keys it gave (DRAWBAR_DERIVED_* bits) */
    int has_designation[2];
    char designation[2][48];
    drawbar_tyre_size tyre_size[2];
    unsigned derived[2];
} drawbar_tractor_file;
#define DRAWBAR_DERIVED_B 1u   /* b   */
#define DRAWBAR_DERIVED_D 2u   /* d   */
#define DRAWBAR_DERIVED_H_S 4u /* h_s */
#define DRAWBAR_DERIVED_R 8u   /* r   */

/* Zero everything (no engine, no ballast), tractor defaults tau_tr = 100. */
DRAWBAR_API void drawbar_tractor_file_init(drawbar_tractor_file *tf);

/* Read a tractor file from a path, an open FILE * (name for messages; read
 * to its end, not closed) or a memory buffer of len bytes (need not end in
 * NUL).  The defaults are applied (tau_tr = 100, tyre geometry from a
 * designation) and the result is checked (drawbar_tractor_check). */
DRAWBAR_API int drawbar_tractor_file_read_path(const char *path,
                                               drawbar_tractor_file *tf,
                                               drawbar_error *err);
DRAWBAR_API int drawbar_tractor_file_read_file(FILE *f, const char *name,
                                               drawbar_tractor_file *tf,
                                               drawbar_error *err);
DRAWBAR_API int drawbar_tractor_file_read_buffer(const char *buf, size_t len,
                                                 const char *name,
                                                 drawbar_tractor_file *tf,
                                                 drawbar_error *err);

/* A preset name (drawbar_tractor_presets; its engine preset too, when there
 * is one) or else a file path.  An unknown name that is no file gives
 * "unknown tractor 'x': not a preset (did you mean ...) and no file". */
DRAWBAR_API int drawbar_tractor_file_load(const char *name_or_path,
                                          drawbar_tractor_file *tf,
                                          drawbar_error *err);

/* Write tf as a tractor file that the readers read back bit for bit
 * (shortest round-trip decimal of every SI value), a comment per key
 * (description, unit, and the preset's notes when preset != NULL).  The
 * [tractor], [front_tyres], [rear_tyres] part is what `drawbar show
 * tractor` prints; drive (when 2wd), [engine], [gearbox], [fuel] (when a
 * map) and [ballast] follow when present.  Returns DRAWBAR_OK or
 * DRAWBAR_EINVAL on a write error. */
DRAWBAR_API int drawbar_tractor_file_write(FILE *f, const drawbar_tractor_file *tf,
                                           const drawbar_tractor_preset *preset,
                                           drawbar_error *err);

/* ------------------------------------------------------------------------ */
/* Soil files                                                                 */
/* ------------------------------------------------------------------------ */

/* Read one [soil] section; c_3 defaults to -0.125, CI and schreiber_* to 0
 * (not given); the soil is checked (drawbar_soil_check). */
DRAWBAR_API int drawbar_soil_read_path(const char *path, drawbar_soil *s,
                                       drawbar_error *err);
DRAWBAR_API int drawbar_soil_read_file(FILE *f, const char *name, drawbar_soil *s,
                                       drawbar_error *err);
DRAWBAR_API int drawbar_soil_read_buffer(const char *buf, size_t len,
                                         const char *name, drawbar_soil *s,
                                         drawbar_error *err);
/* A preset name (drawbar_soil_presets) or else a file path. */
DRAWBAR_API int drawbar_soil_load(const char *name_or_path, drawbar_soil *s,
                                  drawbar_error *err);
/* Write a soil file that reads back bit for bit (what `drawbar show soil`
 * prints); preset (may be NULL) adds its description and source. */
DRAWBAR_API int drawbar_soil_write(FILE *f, const drawbar_soil *s,
                                   const drawbar_soil_preset *preset,
                                   drawbar_error *err);

/* ------------------------------------------------------------------------ */
/* Overrides                                                                  */
/* ------------------------------------------------------------------------ */

/*
 * Apply one "KEY=VALUE" (the CLI's --set): KEY is a tractor key of
 * drawbar_tractor_params() (aliases and derived keys included), "drive"
 * (mfwd, 2wd), a soil key (then both soils), or front.KEY / rear.KEY for one
 * axle's soil.  VALUE may carry a unit.  Nothing changes on failure; the
 * error's file is "--set".
 */
DRAWBAR_API int drawbar_apply_set(const char *assignment, drawbar_tractor *t,
                                  drawbar_soil *front, drawbar_soil *rear,
                                  drawbar_error *err);

/*
 * Apply a list of n assignments (one command line's --set options) as a
 * tractor file gives its keys: two that set one value are an error naming
 * both, as the file reader rejects a key given twice or a key with its
 * alias ("--set K_M=0.6 --set front_axle_share=0.3", "K_M" twice, "l1" with
 * "K_M", "c" with "front.c"; see drawbar_tractor_param_primary); primary
 * and alias keys are applied first and derived keys (K_W, tau_d, l1, l2)
 * after, in list order within each group, so "K_W=1 r_r=0.8" gives
 * r_f = 0.8 m whatever their order.  The overrides apply over the loaded
 * files' values (a --set of front_axle_share replaces the file's K_M).
 * Nothing changes on failure.
 */
DRAWBAR_API int drawbar_apply_sets(const char *const *assignments, size_t n,
                                   drawbar_tractor *t, drawbar_soil *front,
                                   drawbar_soil *rear, drawbar_error *err);

/* ------------------------------------------------------------------------ */
/* Engine files and implement files                                          */
/* ------------------------------------------------------------------------ */

/*
 * The engine and gearbox for `drawbar field`: from engine_path when it is not
 * NULL (its [engine], [gearbox], [fuel]; the tractor's own sections of a
 * tractor file are read and ignored), else from the engine preset of the
 * tractor preset tractor_arg, else from the tractor file tractor_arg.  t is
 * used to check [gearbox] tau_d.  *notes (may be NULL) gets the preset's
 * notes, or NULL.
 */
DRAWBAR_API int drawbar_engine_load(const char *tractor_arg, const char *engine_path,
                                    const drawbar_tractor *t, drawbar_engine *e,
                                    drawbar_gearbox *g, const char *const **notes,
                                    drawbar_error *err);
/* The engine sections of a buffer (a tractor file or an engine file). */
DRAWBAR_API int drawbar_engine_read_buffer(const char *buf, size_t len,
                                           const char *name,
                                           const drawbar_tractor *t,
                                           drawbar_engine *e, drawbar_gearbox *g,
                                           drawbar_error *err);

#define DRAWBAR_IMPLEMENT_NAME_MAX 128

/* An implement file: the draft model and the figures around it. */
typedef struct {
    drawbar_implement implement;           /* from drawbar_implement_from_d497 */
    char name[DRAWBAR_IMPLEMENT_NAME_MAX]; /* name = ..., else the file name   */
    double working_width;                  /* m, for per-area figures          */
} drawbar_implement_file;

DRAWBAR_API int drawbar_implement_read_path(const char *path,
                                            drawbar_implement_file *f,
                                            drawbar_error *err);
DRAWBAR_API int drawbar_implement_read_buffer(const char *buf, size_t len,
                                              const char *name,
                                              drawbar_implement_file *f,
                                              drawbar_error *err);

/* ------------------------------------------------------------------------ */
/* Test data (CSV)                                                            */
/* ------------------------------------------------------------------------ */

enum drawbar_data_kind { DRAWBAR_DATA_TRACTOR = 0, DRAWBAR_DATA_WHEEL = 1 };

/*
 * The numeric columns (MODEL.md's symbols; SI: N, m, rad, N m, m/s, rad/s,
 * fractions).  Drawbar tests (DRAWBAR_DATA_TRACTOR): F_DP (N) or F_DP_over_W,
 * > 0, required; eta_T (0, 1], or all of v (m/s), M_e (N m) and omega_e
 * (rad/s), from which eta_T = F_DP v / (M_e omega_e) (2.22) is derived;
 * optional s_f, s_r, K_T, M_f, M_r.  Single-wheel tests
 * (DRAWBAR_DATA_WHEEL): W (N, > 0) and s (-1 < s <= 1) required, at least
 * one of H (N), M (N m), z (m, >= 0).  Both: an optional text column
 * "test" (several tests in one file).  An empty cell in an optional column
 * means "not measured here" (NaN).
 */
enum drawbar_data_col {
    DRAWBAR_COL_F_DP = 0, DRAWBAR_COL_F_DP_OVER_W, DRAWBAR_COL_ETA_T,
    DRAWBAR_COL_V, DRAWBAR_COL_M_E, DRAWBAR_COL_OMEGA_E, DRAWBAR_COL_S_F,
    DRAWBAR_COL_S_R, DRAWBAR_COL_K_T, DRAWBAR_COL_M_F, DRAWBAR_COL_M_R,
    DRAWBAR_COL_W, DRAWBAR_COL_S, DRAWBAR_COL_H, DRAWBAR_COL_M, DRAWBAR_COL_Z,
    DRAWBAR_NCOLS
};

#define DRAWBAR_TEST_ID_MAX 64

typedef struct {
    int line;                       /* line in the file (the header is 1) */
    int test;                       /* index of the row's test id in the
                                       tests of drawbar_testdata, -1
                                       without a test column              */
    double v[DRAWBAR_NCOLS];        /* values; NaN where absent or empty  */
} drawbar_data_row;

/* Test data: caller-owned struct, rows and tests allocated by the reader,
 * released by drawbar_testdata_free. */
typedef struct {
    int kind;                        /* enum drawbar_data_kind              */
    char path[1024];                 /* the name given                      */
    int has[DRAWBAR_NCOLS];          /* 1 when the column is in the header  */
    int has_test;
    size_t n;                        /* rows                                */
    drawbar_data_row *rows;
    int ntests;                      /* distinct test ids, in order         */
    char (*tests)[DRAWBAR_TEST_ID_MAX];
} drawbar_testdata;

/* Name of column c ("F_DP", ...), NULL out of range. */
DRAWBAR_API const char *drawbar_data_col_name(int c);

/* Read test data of the given kind.  Values are checked for range; every
 * error names the file, the line and the column ("tests.csv:5: column
 * eta_T: 'abc' is not a number").  On failure *d holds nothing to free. */
DRAWBAR_API int drawbar_testdata_read_path(const char *path, int kind,
                                           drawbar_testdata *d,
                                           drawbar_error *err);
DRAWBAR_API int drawbar_testdata_read_buffer(const char *buf, size_t len,
                                             const char *name, int kind,
                                             drawbar_testdata *d,
                                             drawbar_error *err);
/*
 * The measured efficiency of drawbar-test row r of d: its eta_T column, or
 * else (2.22) eta_T = F_DP v / (M_e omega_e) from the raw channels, where
 * F_DP is the row's F_DP or F_DP_over_W times W (the tractor's weight, N).
 * DRAWBAR_EINVAL when the result is outside (0, 1] ("FILE:LINE: columns v,
 * M_e, omega_e: eta_T = ... is outside (0, 1]: check the units").
 */
DRAWBAR_API int drawbar_testdata_eta_T(const drawbar_testdata *d,
                                       const drawbar_data_row *r, double W,
                                       double *eta_T, drawbar_error *err);

/* Index of test id in d->tests, -1 when absent. */
DRAWBAR_API int drawbar_testdata_test_index(const drawbar_testdata *d,
                                            const char *id);
/* Release the rows; accepts NULL and a zeroed struct. */
DRAWBAR_API void drawbar_testdata_free(drawbar_testdata *d);

/*
 * The observations of a calibration (drawbar_calib_spec.obs) from test
 * data: obs[i] (d->n entries, caller-owned) from row i, with test = the
 * row's test index (0 without a test column).  Drawbar tests
 * (DRAWBAR_DATA_TRACTOR): F_DP from its column or F_DP_over_W times the
 * weight of tractors[test] (tractors has max(1, d->ntests) entries),
 * eta_T by drawbar_testdata_eta_T, s_f, s_r, K_T, M_f, M_r as measured;
 * single-wheel data: V = W, s and H, M, z.  Channels not measured are NaN.
 * Returns DRAWBAR_OK or the error of drawbar_testdata_eta_T (a row whose
 * eta_T is outside (0, 1]), DRAWBAR_EINVAL for NULL arguments.
 */
DRAWBAR_API int drawbar_calib_obs_from_data(const drawbar_testdata *d,
                                            const drawbar_tractor *tractors,
                                            drawbar_calib_obs *obs,
                                            drawbar_error *err);

#ifdef __cplusplus
}
#endif

#endif
