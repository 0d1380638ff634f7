/*
 * drawbar.h -- the one public header of libdrawbar.
 *
 * libdrawbar predicts the power delivery efficiency of a mechanical front
 * wheel drive (MFWD) tractor on deformable soil: a Wong-Reece rigid wheel on
 * Bekker / Janosi-Hanamoto soil for each axle, the equilibrium of the chassis,
 * the driveline up to the engine and eta_T = eta_tr * eta_S * eta_M.  The
 * physics is described in doc/model.md (N. Regazzi, PhD thesis, Bologna 2019);
 * equation numbers such as (2.31) are the thesis's.
 *
 * If a function or type does not appear in this file it is not part of the
 * published API.
 *
 * Conventions
 *  - SI units everywhere: N, m, rad, Pa, s.  Field names carry doc/model.md's
 *    symbols; the unit of every field is given beside it.
 *  - Every function returns a status (DRAWBAR_OK == 0 on success) and fills
 *    caller-owned structs.  The library never prints, never exits and has no
 *    global or static mutable state: every function is safe to call from
 *    several threads at once as long as each thread uses its own
 *    drawbar_solver (the read-only inputs may be shared).
 *  - A number is returned only after it has been verified (the equilibrium
 *    residuals are checked).  Quantities that are undefined at a point (K_P
 *    and eta_S at zero pull) are NaN and flagged as such; a caller that
 *    prints must test the flag, not print the NaN.
 *  - Errors: every call that can fail on user input says what was wrong in
 *    a drawbar_error report (which key, which value, its limit and why).
 *    Checks, readers, drawbar_study_run and the calibration calls take a
 *    trailing `drawbar_error *err` (NULL allowed); the calls that take a
 *    drawbar_solver record it in the solver instead, read it with
 *    drawbar_solver_error (SQLite's sqlite3_errmsg(db) style).
 *  - Structs that may gain fields have an initialiser: drawbar_X_init (or,
 *    where it fills useful values, drawbar_X_default).  Initialise before
 *    setting fields, so that a later version's new fields get their
 *    defaults.  Every result struct has an _init too.
 *  - Ownership of results that hold memory (drawbar_study_result,
 *    drawbar_calib_result): the result must have been _init'ed (or zeroed,
 *    or _free'd) before its first use.  A call that fills it frees what it
 *    holds first, so one result can be filled again and again without
 *    freeing in between; on failure the call leaves it empty (no arrays),
 *    safe to _free.  _free releases the arrays and leaves the result
 *    _init'ed; it accepts NULL and may be called twice.
 *  - Checks and _free functions accept NULL (a check reports
 *    DRAWBAR_EINVAL, "no soil given" etc.).
 */
#ifndef DRAWBAR_H
#define DRAWBAR_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#include "drawbar_version.h" /* DRAWBAR_VERSION, _MAJOR, _MINOR, _PATCH, _NUMBER */

/* DRAWBAR_API marks the functions the shared library exports; the library
 * is built with -fvisibility=hidden, so nothing else is visible outside. */
#if defined(__GNUC__) && __GNUC__ >= 4
#define DRAWBAR_API __attribute__((visibility("default")))
#else
#define DRAWBAR_API
#endif

/* Standard acceleration of gravity, used to convert mass (kg) to weight (N). */
#define DRAWBAR_G 9.80665

/* ------------------------------------------------------------------------ */
/* Status codes.  Append only: never renumber or remove one.                 */
/* ------------------------------------------------------------------------ */

enum drawbar_status {
    DRAWBAR_OK = 0,
    DRAWBAR_EINVAL = 1,   /* an input is out of its physical range or not finite */
    DRAWBAR_ENOEQUIL = 2, /* no equilibrium: the pull exceeds the traction limit */
    DRAWBAR_ENOCONV = 3,  /* the solver did not reach the residual tolerance */
    DRAWBAR_ENOMEM = 4,   /* an allocation failed */
    DRAWBAR_EUNKNOWN = 5, /* unknown name (parameter, preset) */
    DRAWBAR_ERANGE = 6,   /* a requested point is outside the computable range
                             (e.g. a wheel load no entry angle up to the
                             model's largest, 1.4 rad = 80 deg, can carry) */
    DRAWBAR_EPHYS = 7,    /* the equilibrium found violates a physical
                             invariant of drawbar_point (see
                             drawbar_point_check): no physical operating
                             point; the report names the invariant */
    /* 8..15 are reserved for the physics and numerics */
    DRAWBAR_EIO = 16,     /* a file could not be created, written, synced,
                             renamed or removed (the message gives errno's
                             text), or a set on disk is not complete */
    DRAWBAR_EBUSY = 17    /* an output folder is locked by another run */
};

/* A short English description of a status code ("no equilibrium: ...").
 * Never NULL; unknown codes give "unknown status". */
DRAWBAR_API const char *drawbar_strerror(int status);

/* The library version string, DRAWBAR_VERSION of the build. */
DRAWBAR_API const char *drawbar_version(void);

/* ------------------------------------------------------------------------ */
/* Error reports                                                             */
/* ------------------------------------------------------------------------ */

/*
 * What went wrong with an input, filled by every call that can fail on user
 * input (readers, checks, studies, calibration) when the caller passes one
 * (a NULL report is always allowed); the calls that take a drawbar_solver
 * (solves, curves, field calls, advice) keep theirs in the solver, see
 * drawbar_solver_error.  The caller owns
 * it; initialise it with drawbar_error_init() (or DRAWBAR_ERROR_INIT).  On
 * success a call leaves the report as it was; on failure it overwrites it.
 *
 * message is the complete sentence, ready to print, in the CLI's form
 *   FILE:LINE: KEY: 'VALUE' is ... (what would be valid)
 * with the parts that do not apply left out; the other fields hold the parts
 * on their own for a front end that lays them out differently.  Texts longer
 * than a field are cut at a UTF-8 character boundary.
 */
#define DRAWBAR_ERROR_FILE_MAX 1024
#define DRAWBAR_ERROR_KEY_MAX 128
#define DRAWBAR_ERROR_VALUE_MAX 256
#define DRAWBAR_ERROR_MESSAGE_MAX 2048

typedef struct {
    int status;                           /* enum drawbar_status; DRAWBAR_OK: no error */
    char file[DRAWBAR_ERROR_FILE_MAX];    /* input file, "" when none (e.g. "--set" for
                                             an override, "(memory)" for a buffer) */
    int line;                             /* 1-based line in file, 0 when none */
    char key[DRAWBAR_ERROR_KEY_MAX];      /* parameter, column or option, "" when none */
    char value[DRAWBAR_ERROR_VALUE_MAX];  /* the offending value as given, "" when none */
    char message[DRAWBAR_ERROR_MESSAGE_MAX]; /* the whole message */
} drawbar_error;

#define DRAWBAR_ERROR_INIT { DRAWBAR_OK, "", 0, "", "", "" }

/* Clear a report (status DRAWBAR_OK, every text empty).  Accepts NULL. */
DRAWBAR_API void drawbar_error_init(drawbar_error *err);

/* ------------------------------------------------------------------------ */
/* Parameter descriptors                                                     */
/* ------------------------------------------------------------------------ */

/*
 * Every numeric input of a soil or a tractor is described by one entry of a
 * constant table: its name (doc/model.md's symbol, or an alias), SI unit,
 * physical range, and a one-line description.  Input-file readers, --set
 * style overrides and parameter sweeps use these tables so that names, units
 * and ranges are defined in one place.
 *
 * Aliases (kind DRAWBAR_PARAM_ALIAS) are set through drawbar_*_set() and are
 * converted there (e.g. "mass" in kg sets W = mass * DRAWBAR_G; "lead" is L;
 * "front_axle_share" sets K_M = 1 - share).  Derived parameters (kind
 * DRAWBAR_PARAM_DERIVED) depend on other values (K_W sets r_f = K_W * r_r;
 * tau_d sets L = K_W * tau_d - 1): a reader should apply them after all
 * primary values are known.
 */
enum drawbar_param_kind {
    DRAWBAR_PARAM_PRIMARY = 0, /* stored as such in the struct */
    DRAWBAR_PARAM_ALIAS = 1,   /* another name/unit for a primary value */
    DRAWBAR_PARAM_DERIVED = 2  /* computed from and stored into others */
};

typedef struct {
    const char *name;        /* key, e.g. "k_c" */
    const char *unit;        /* SI unit of the value, "-" when dimensionless */
    const char *description; /* one line, for help and for file comments */
    double min, max;         /* physical range of the SI value */
    int min_open, max_open;  /* 1: the bound itself is not allowed */
    enum drawbar_param_kind kind; /* primary, alias or derived */
    const char *dimension;   /* unit family accepted on input: "length",
                                "force", "mass", "pressure", "angle",
                                "ratio" (accepts %), "none", "modulus"
                                (Bekker k_c / k_phi: SI only) */
} drawbar_param;

/* ------------------------------------------------------------------------ */
/* Soil (doc/model.md sections 2 and 9)                                      */
/* ------------------------------------------------------------------------ */

typedef struct {
    double n;     /* Bekker sinkage exponent, -                              */
    double k_c;   /* cohesive modulus of deformation, N m^-(n+1)             */
    double k_phi; /* frictional modulus of deformation, N m^-(n+2)           */
    double c;     /* cohesion, Pa                                            */
    double phi;   /* angle of internal friction, rad                         */
    double j_0;   /* shear deformation modulus, m                            */
    double c_1;   /* theta_m = (c_1 + c_2 |s|) theta_1, (2.18), -            */
    double c_2;   /* see c_1, -                                              */
    double c_3;   /* rut recovery theta_2 = c_3 theta_1, (2.20), -, <= 0     */
    /* Inputs of the empirical (cone-index) tyre models, doc/model.md 10;
     * ignored by the Wong-Reece wheel.  0 means "not given". */
    double CI;    /* cone index, Pa; required > 0 by the empirical models
                     (drawbar_solve checks it when one is selected)         */
    /* Schreiber's curve features (net traction ratio kappa against slip
     * sigma): all four 0 = derive them from the Brixius curve of the same
     * tyre on the same cone index (see DRAWBAR_WHEEL_SCHREIBER).           */
    double schreiber_kappa_max;  /* peak net traction ratio, -           */
    double schreiber_sigma_max;  /* slip at the peak, -                  */
    double schreiber_slope0;     /* d kappa / d sigma at zero slip, -    */
    double schreiber_rho_e;      /* rolling resistance ratio at zero slip,
                                    kappa(0) = -rho_e, -                 */
    double schreiber_rho_slope;  /* d rho / d sigma, -: rho = rho_e +
                                    rho_slope sigma (derived with the
                                    features when those are derived)    */
    /* What a user knows of a soil besides its cone index (soil file keys
     * texture, moisture; optional, 0 = not given): used only to name the
     * nearest presets when the Wong-Reece wheel rejects a cone-index-only
     * soil (drawbar_soil_model_check); no model reads them.             */
    int texture;      /* enum drawbar_texture, the USDA texture class   */
    double moisture;  /* moisture content, fraction of dry mass, - (as
                         in Wong's table of terrain values: 0.23 = 23 %) */
} drawbar_soil;

/* USDA soil texture classes (drawbar_soil.texture). */
enum drawbar_texture {
    DRAWBAR_TEXTURE_NONE = 0, /* not given */
    DRAWBAR_TEXTURE_SAND, DRAWBAR_TEXTURE_LOAMY_SAND, DRAWBAR_TEXTURE_SANDY_LOAM,
    DRAWBAR_TEXTURE_LOAM, DRAWBAR_TEXTURE_SILT_LOAM, DRAWBAR_TEXTURE_SILT,
    DRAWBAR_TEXTURE_SANDY_CLAY_LOAM, DRAWBAR_TEXTURE_CLAY_LOAM,
    DRAWBAR_TEXTURE_SILTY_CLAY_LOAM, DRAWBAR_TEXTURE_SANDY_CLAY,
    DRAWBAR_TEXTURE_SILTY_CLAY, DRAWBAR_TEXTURE_CLAY,
    DRAWBAR_TEXTURE_N
};

/* Name of a texture class ("sand", "loamy sand", "sandy loam", "loam",
 * "silt loam", "silt", "sandy clay loam", "clay loam", "silty clay loam",
 * "sandy clay", "silty clay", "clay"), NULL for NONE or out of range;
 * drawbar_texture_index: the class of a name (case, '-' and '_' for the
 * spaces ignored), -1 when unknown.  drawbar_soil_preset_texture: the
 * class and moisture content of a preset (from the name of its source
 * row: heavy clay, lean clay and clayey soil are "clay"; clayey loam is
 * "clay loam"; snow has none), 0 when not known. */
DRAWBAR_API const char *drawbar_texture_name(int texture);
DRAWBAR_API int drawbar_texture_index(const char *name);
DRAWBAR_API int drawbar_soil_preset_texture(const char *preset, double *moisture);

/* The soil parameter table (n, k_c, k_phi, c, phi, j_0, c_1, c_2, c_3 and
 * aliases); *count receives its length. */
DRAWBAR_API const drawbar_param *drawbar_soil_params(size_t *count);

/* Set / get one soil parameter by name (SI value).  Returns DRAWBAR_EUNKNOWN
 * for an unknown name and DRAWBAR_EINVAL for a value outside the table's
 * range (the soil is then unchanged). */
DRAWBAR_API int drawbar_soil_set(drawbar_soil *soil, const char *name, double value);
DRAWBAR_API int drawbar_soil_get(const drawbar_soil *soil, const char *name, double *value);

/* Check a whole soil: every value finite and within range, and the
 * combinations the model needs (c_1 + c_2 < 1 so that theta_m < theta_1 up to
 * full slip).  On failure returns DRAWBAR_EINVAL and, when err != NULL,
 * fills it: key = the field, value = its value, message "field: what is
 * wrong and what is allowed (what the field is)".  soil == NULL:
 * DRAWBAR_EINVAL, "no soil given". */
DRAWBAR_API int drawbar_soil_check(const drawbar_soil *soil, drawbar_error *err);

/* A cone-index-only soil gives only CI > 0 (and optionally c_3 and the
 * Schreiber features): n, k_c, k_phi, c, phi, j_0, c_1 and c_2 are all 0.
 * drawbar_soil_check accepts it; the cone-index tyre models run on it, the
 * Wong-Reece wheel rejects it.  drawbar_soil_has_bekker is 1 when the soil
 * gives the Wong-Reece inputs (it is not cone-index-only), 0 otherwise or
 * for NULL. */
DRAWBAR_API int drawbar_soil_has_bekker(const drawbar_soil *soil);

/* drawbar_soil_check, then whether the wheel model (enum
 * drawbar_wheel_model) can run on the soil: Wong-Reece needs the Bekker
 * parameters (message naming them and the nearest presets: of the soil's
 * texture class, nearest in moisture when given; else nearest in cone
 * index among the presets that carry one; else the texture classes of the
 * library),
 * the cone-index models CI > 0.  DRAWBAR_OK or DRAWBAR_EINVAL (err filled). */
DRAWBAR_API int drawbar_soil_model_check(const drawbar_soil *soil, int wheel_model,
                                         drawbar_error *err);

/* Zero every field of *soil (0 = "not given" for the optional inputs):
 * call before filling a soil field by field. */
DRAWBAR_API void drawbar_soil_init(drawbar_soil *soil);

/* Soil presets of the thesis: "lete-sand" (Table 2.1), "tilled-clayey-loam",
 * "tilled-loam", "untilled-loam" (Table 3.1), "light-tilled-loam"
 * (Table 3.3).  The loam presets carry c_3 = -0.125 (thesis section 2.1.2).
 * The soil library (drawbar_soil_library) holds the named published soils of
 * J. Y. Wong, Theory of Ground Vehicles (src/soil_library.c): "dry-sand-lll", "sandy-loam-michigan-23",
 * "heavy-clay-wes-25", "upland-sandy-loam-51", "snow-sweden", ...: name,
 * origin and moisture content; their Wong-Reece j_0, c_1, c_2, c_3 are
 * assumed (field assumed). */
typedef struct {
    const char *name;        /* preset name, e.g. "lete-sand" */
    const char *description; /* one line */
    const char *source;      /* where the values come from */
    double eta_tr;           /* transmission efficiency fitted together with
                                the soil (Tables 3.1, 3.3); 0 if none */
    drawbar_soil soil;
    const char *assumed;     /* the parameters not in the source, assumed,
                                with where their values come from (e.g.
                                "j_0, c_1, c_2 (...), c_3 (...)"); NULL:
                                see source */
} drawbar_soil_preset;

/* The preset table of the thesis; *count receives its length. */
DRAWBAR_API const drawbar_soil_preset *drawbar_soil_presets(size_t *count);

/* The soil library: the named published soils of Wong's table (see
 * above); *count receives its length.  drawbar_soil_preset_get finds them
 * too. */
DRAWBAR_API const drawbar_soil_preset *drawbar_soil_library(size_t *count);

/* The preset (thesis or library) called name, or NULL. */
DRAWBAR_API const drawbar_soil_preset *drawbar_soil_preset_find(const char *name);

/* Copy the preset called name into *soil.  DRAWBAR_EUNKNOWN if there is none. */
DRAWBAR_API int drawbar_soil_preset_get(const char *name, drawbar_soil *soil);

/* ------------------------------------------------------------------------ */
/* Tractor (doc/model.md sections 2, 4, 7, 9)                                */
/* ------------------------------------------------------------------------ */

/* Wheel (tyre) model of a tractor (drawbar_tractor.wheel_model).  Every
 * model gives, per wheel and for a slip s, the horizontal force H,
 * vertical force V and torque M; the equilibrium, efficiencies, curves,
 * studies and calibration use any of them unchanged.  Wong-Reece
 * integrates the stresses over the contact arc (entry angle and sinkage
 * defined); the empirical models give H = V * NT and M = r V * GT from
 * the net and gross traction ratios NT, GT of a mobility number (entry
 * angles and sinkage undefined: drawbar_point.geometry_defined == 0). */
enum drawbar_wheel_model {
    DRAWBAR_WHEEL_WONG_REECE = 0, /* rigid or flexible wheel, doc/model.md 3 */
    DRAWBAR_WHEEL_BRIXIUS = 1,    /* Brixius / ASABE D497, (1.15)-(1.18),
                                     rear tyres on the front's ruts
                                     (multipass cone index)                */
    DRAWBAR_WHEEL_WISMER_LUTH = 2,/* Wismer & Luth 1974, (1.5)-(1.8)      */
    DRAWBAR_WHEEL_ZOZ = 3,        /* Zoz & Brixius, (1.11), (1.12)         */
    DRAWBAR_WHEEL_SCHREIBER = 4,  /* Schreiber & Kutzbach, (1.27)-(1.45)   */
    DRAWBAR_WHEEL_NMODELS = 5
};

/* Drive mode of a tractor (drawbar_tractor.drive). */
enum drawbar_drive {
    DRAWBAR_DRIVE_MFWD = 0, /* front axle driven through the lead gear (2.4) */
    DRAWBAR_DRIVE_2WD = 1   /* rear axle only; the front wheels are towed   */
};

typedef struct {
    double W;      /* tractor weight (total vertical load), N                 */
    double B;      /* wheelbase l1 + l2, m                                   */
    double K_M;    /* static fraction of W on the rear axle, l1 / B, -       */
    double r_f;    /* front tyre kinetic rolling radius, m                   */
    double r_r;    /* rear tyre kinetic rolling radius, m                    */
    double b_f;    /* contact width of one front tyre, m                     */
    double b_r;    /* contact width of one rear tyre, m                      */
    double h;      /* drawbar (hitch point) height above ground, m           */
    double L;      /* front wheel lead L = K_W tau_d - 1, (2.7), -           */
    double eta_tr; /* transmission efficiency engine -> gearbox output, -    */
    double tau_tr; /* gearbox ratio, engine speed / rear axle speed, -       */
    enum drawbar_drive drive; /* DRAWBAR_DRIVE_MFWD (0, default)
                      or DRAWBAR_DRIVE_2WD (front axle disengaged, its
                      wheels towed: M_f = 0 and s_f free)                   */
    /* ---- tyre models (doc/model.md section 10 and the flexible tyre) ---- */
    enum drawbar_wheel_model wheel_model; /* DRAWBAR_WHEEL_WONG_REECE
                        (0, default), or an empirical cone-index model     */
    /* Tyre geometry per axle (front _f, rear _r), used by the empirical
     * models and the flexible tyre; 0 = not given, derived: d = 2 r,
     * h_s = 0.65 b (the 65-series of the presets), delta = 0.2 h_s (the
     * typical deflection of the ASAE D497 data).                          */
    double d_f, d_r;         /* overall (unloaded) tyre diameter, m         */
    double h_s_f, h_s_r;     /* tyre section height, m                      */
    double delta_f, delta_r; /* tyre deflection under load, m               */
    /* Flexible tyre (Wong-Reece model only): inflation pressure p_i and
     * carcass stiffness p_c of each axle's tyres.  0 pressure (or p_i equal
     * to the operating pressure below) = the rigid wheel of the thesis's
     * model.  Otherwise the tyre's contact is bounded by its construction
     * and it rolls as an equivalent rigid wheel relative to the operating
     * pressure (src/tyre_flexible.c, doc/model.md section 11).            */
    double tyre_pressure_front; /* p_i, Pa                                  */
    double tyre_pressure_rear;  /* p_i, Pa                                  */
    double carcass_stiffness_front; /* p_c, Pa (ground pressure p_i + p_c)  */
    double carcass_stiffness_rear;  /* p_c, Pa                              */
    /* Operating (tested) inflation pressure of each axle's tyres: the
     * pressure at which the rolling radii and the soil's fitted parameters
     * describe the tyre, so that tyre_pressure_* = operating pressure gives
     * exactly the rigid-wheel (calibrated) result and other pressures act
     * relative to it (src/tyre_flexible.c).  0 = not known: the flexible
     * tyre is then taken relative to the undeflected tyre.                */
    double operating_pressure_front; /* Pa                                   */
    double operating_pressure_rear;  /* Pa                                   */
    /* The flexible tyre's contact (doc/model.md section 11): Keller's (2005)
     * contact length (S.2), the one the soil-stress model uses (default), or
     * the flat at the ground pressure of Bekker and Wong (11.3). */
    enum drawbar_tyre_contact {
        DRAWBAR_TYRE_CONTACT_KELLER = 0, /* "keller": (11.8)-(11.10)        */
        DRAWBAR_TYRE_CONTACT_WONG = 1    /* "wong": (11.3)-(11.5)           */
    } tyre_contact;
} drawbar_tractor;

/* The tractor parameter table (W, B, K_M, r_f, r_r, b_f, b_r, h, L, eta_tr,
 * tau_tr; aliases mass, front_axle_share, lead; derived K_W, tau_d, l1, l2). */
DRAWBAR_API const drawbar_param *drawbar_tractor_params(size_t *count);

/* Set / get one tractor parameter by name, SI value (mass in kg).  Derived
 * and alias names are converted (see drawbar_param).  Returns
 * DRAWBAR_EUNKNOWN or DRAWBAR_EINVAL (tractor unchanged) on failure. */
DRAWBAR_API int drawbar_tractor_set(drawbar_tractor *t, const char *name, double value);
DRAWBAR_API int drawbar_tractor_get(const drawbar_tractor *t, const char *name, double *value);

/* The primary parameter that the tractor parameter name stores into: name
 * itself for a primary, "W" for mass, "K_M" for front_axle_share, l1 and
 * l2, "L" for lead and tau_d, "r_f" for K_W; NULL for an unknown name.  Two
 * names with the same primary give one value: a tractor file, --set list or
 * study gives only one of them. */
DRAWBAR_API const char *drawbar_tractor_param_primary(const char *name);

/* Check a whole tractor: every field finite and within its range, the hitch
 * below the top of the rear tyres (h < 2 r_r, so that the moment arm h - r_r
 * of (2.1) lies within the wheel), and a known drive mode.  Same message
 * convention as drawbar_soil_check. */
DRAWBAR_API int drawbar_tractor_check(const drawbar_tractor *t, drawbar_error *err);

/* Zero every field of *t: drive DRAWBAR_DRIVE_MFWD, the Wong-Reece wheel,
 * rigid tyres, tyre geometry derived (0 = not given). */
DRAWBAR_API void drawbar_tractor_init(drawbar_tractor *t);

/* K_W = r_f / r_r and tau_d = (1 + L) / K_W of a tractor. */
DRAWBAR_API double drawbar_tractor_K_W(const drawbar_tractor *t);
DRAWBAR_API double drawbar_tractor_tau_d(const drawbar_tractor *t);

/* Tractor presets: "standard" (Table 2.2), "maxxum-115" (Table 2.4),
 * "t7-260" and its ballast settings "t7-260-front-closed",
 * "t7-260-front-open", "t7-260-rear" (Table 2.5). */
typedef struct {
    const char *name;
    const char *description;
    const char *source;       /* table of the thesis */
    const char *default_soil; /* soil preset the tractor was tested on */
    /* Which values are derived or assumed, and how: one string per note,
     * "key: note", terminated by NULL. */
    const char *const *notes;
    drawbar_tractor tractor;
} drawbar_tractor_preset;

DRAWBAR_API const drawbar_tractor_preset *drawbar_tractor_presets(size_t *count);
DRAWBAR_API int drawbar_tractor_preset_get(const char *name, drawbar_tractor *t);

/* The default soil of a run with the tractor tractor_name, as every front
 * end picks it when no soil is given (the CLI's --soil, the Python
 * package's soil=None): the default_soil of the tractor preset of that
 * name (its test soil, e.g. "light-tilled-loam" for "t7-260"), else
 * "lete-sand" -- also for NULL, "" and a name that is not a preset (a
 * tractor file: its runs default to lete-sand, whatever preset the file
 * was written from).  A soil preset name, never NULL; static storage. */
DRAWBAR_API const char *drawbar_tractor_default_soil(const char *tractor_name);

/* ------------------------------------------------------------------------ */
/* Solver options and workspace                                              */
/* ------------------------------------------------------------------------ */

enum drawbar_method {
    DRAWBAR_METHOD_NEWTON = 0, /* damped Newton with the analytic Jacobian,
                                  bracketing fallback (default) */
    DRAWBAR_METHOD_HYBRJ = 1   /* cminpack's Powell dogleg hybrj (the thesis's
                                  trust-region dogleg), same fallback */
};

typedef struct {
    int quad_nodes;     /* Gauss-Legendre nodes per smooth piece of the
                           contact arc; default 14, range 2..DRAWBAR_QUAD_MAX */
    int quad_power;     /* end-point substitution exponent p (u = t^p), 1..8;
                           default 3 (1 = plain Gauss-Legendre).  With the
                           defaults the wheel integrals are accurate to
                           ~1e-11 relative for entry angles up to 0.5 rad,
                           ~1e-8 at 0.9 rad and ~4e-7 at 1.4 rad (worst
                           over slips -0.3..1, doc/model.md section 3);
                           raise quad_nodes for such extreme sinkage */
    double tol;         /* residual tolerance: |R1|/W, |R2|/W, |R3|/(W r_r)
                           must all be below it; default 1e-10 (doc/model.md
                           asks for 1e-9) */
    int max_iter;       /* Newton iterations per attempt; default 50 */
    enum drawbar_method method; /* default DRAWBAR_METHOD_NEWTON */
} drawbar_options;

#define DRAWBAR_QUAD_MAX 256

/* Fill *opts with the defaults above. */
DRAWBAR_API void drawbar_options_default(drawbar_options *opts);

/* A solver workspace (quadrature nodes, counters).  One per thread. */
typedef struct drawbar_solver drawbar_solver;

/* Allocate a workspace; opts == NULL means defaults.  Returns NULL when out
 * of memory or when opts is invalid (check with drawbar_options_check). */
DRAWBAR_API drawbar_solver *drawbar_solver_alloc(const drawbar_options *opts);
DRAWBAR_API void drawbar_solver_free(drawbar_solver *solver); /* accepts NULL */
DRAWBAR_API int drawbar_options_check(const drawbar_options *opts, drawbar_error *err);

/* The report of the last call made with this solver (drawbar_solve,
 * drawbar_curve, drawbar_field_solve, ...): status DRAWBAR_OK and an empty
 * message when it succeeded; otherwise its status, the key and value at
 * fault (e.g. key "F_DP", value "1000000") and a message saying which value
 * is wrong, its limit and why.  Valid until the next call on the solver;
 * NULL for a NULL solver.  Like the solver, one per thread. */
DRAWBAR_API const drawbar_error *drawbar_solver_error(const drawbar_solver *solver);

/* Number of integrand (quadrature node) evaluations made by this workspace
 * since it was allocated or last reset; for benchmarks. */
DRAWBAR_API unsigned long long drawbar_solver_evaluations(const drawbar_solver *solver);
DRAWBAR_API void drawbar_solver_reset_counters(drawbar_solver *solver);

/* ------------------------------------------------------------------------ */
/* One rigid wheel (doc/model.md section 3)                                  */
/* ------------------------------------------------------------------------ */

/* Forces on ONE wheel (not an axle). */
typedef struct {
    double s;        /* slip, (2.3), -                                       */
    double theta_1;  /* entry angle, rad                                     */
    double theta_m;  /* angle of maximum normal stress, (2.18), rad          */
    double theta_2;  /* exit angle, (2.20), rad (<= 0)                       */
    double z;        /* sinkage r (1 - cos theta_1), m                       */
    double H;        /* horizontal force (the wheel's drawbar pull), N       */
    double V;        /* vertical force, N                                    */
    double M;        /* torque, N m                                          */
    double sigma_m;  /* normal stress at theta_m, Pa                         */
} drawbar_wheel;

/* Integrate (2.10), (2.11) for one wheel of radius r and contact width b at
 * slip s (-1 < s <= 1) and entry angle theta_1 (0 < theta_1 <= 1.4 rad, the
 * model's largest entry angle; DRAWBAR_EINVAL outside). */
DRAWBAR_API int drawbar_wheel_forces(drawbar_solver *solver, double r, double b,
                         const drawbar_soil *soil, double s, double theta_1,
                         drawbar_wheel *out);

/* Single-wheel test rig: find the entry angle at which the wheel carries
 * the vertical load V (N) at slip s, then fill *out.  DRAWBAR_ERANGE when no
 * entry angle up to 1.4 rad (80 degrees) carries that load. */
DRAWBAR_API int drawbar_wheel_solve_load(drawbar_solver *solver, double r, double b,
                             const drawbar_soil *soil, double s, double V,
                             drawbar_wheel *out);

/* ------------------------------------------------------------------------ */
/* Operating point of the tractor (doc/model.md sections 4, 5)               */
/* ------------------------------------------------------------------------ */

typedef struct {
    double F_DP;         /* drawbar pull, N                                  */
    double F_DP_over_W;  /* F_DP / W, -                                      */
    double s_f, s_r;     /* slips (2.3), (2.8), -                            */
    double theta_1f, theta_1r; /* entry angles, rad                          */
    double theta_mf, theta_mr; /* angles of maximum normal stress, rad      */
    double theta_2f, theta_2r; /* exit angles, rad                           */
    double z_f, z_r;     /* sinkages, m                                      */
    double H_f, V_f, M_f; /* front AXLE horizontal force N, vertical N, torque N m */
    double H_r, V_r, M_r; /* rear AXLE totals                                */
    double K_P;          /* H_r / F_DP (2.27); NaN when F_DP == 0            */
    double K_T;          /* M_r / (M_r + M_f)                                */
    double eta_S;        /* slip efficiency (2.29); NaN when F_DP == 0       */
    double eta_M;        /* motion efficiency (2.29)                         */
    double eta_T;        /* eta_tr * eta_S * eta_M (2.23); 0 at F_DP == 0    */
    double eta_T_direct; /* eta_tr F_DP (1 - s_r) / (M_r/r_r + M_f (L+1)/r_f),
                            the driveline form; equals eta_T to rounding     */
    int K_P_defined;     /* 0 when F_DP == 0 (K_P, eta_S are NaN)            */
    int windup;          /* 1 when s_f > 0 > s_r: power circulates           */
    double residual[4];  /* R1/W, R2/W, R3/(W r_r) at the solution; in 2WD
                            also R4 = M_f/(W r_f) (towed front wheels), else 0 */
    double dx_dF[4];     /* d(s_f, theta_1f, theta_1r, s_r)/dF_DP along the
                            equilibrium, 1/N; the driven slip rises with the
                            pull (ds_r/dF > 0) on the stable low-slip branch;
                            0 at the traction limit, where the equilibrium
                            turns back                                       */
    double d2x_dF2[4];   /* curvature of that path, 1/N^2, estimated from the
                            guess the point was started from (the cubic
                            Hermite interpolant of both points' values and
                            dx_dF; 0 after a cold start); with dx_dF it
                            gives the next warm start to O(dF^3)            */
    double deta_T_dF;    /* d eta_T / dF_DP along the equilibrium, 1/N; zero
                            at the sweet spot; 0 at the traction limit       */
    int iterations;      /* solver iterations used                           */
    int geometry_defined; /* 1 (Wong-Reece): entry, exit and maximum-stress
                             angles and sinkages are defined; 0 (empirical
                             tyre models): they are NaN and must be printed
                             as undefined.  In dx_dF, d2x_dF2 the entries 1
                             and 2 are then d(V_f/2, V_r/2) (wheel loads,
                             the models' load coordinate) instead of the
                             entry angles                                   */
} drawbar_point;

/*
 * The physical invariants of an operating point.  Every point the library
 * returns with DRAWBAR_OK (drawbar_solve, drawbar_solve_slip,
 * drawbar_traction_limit and all that build on them: drawbar_curve points,
 * the sweet spot and the limit of drawbar_curve_info, drawbar_sweet_spot,
 * field, ballast and tyre-pressure points, study and calibration points),
 * and the limit point returned with DRAWBAR_ENOEQUIL, satisfies all of
 * them; when the equilibrium found violates one the call returns
 * DRAWBAR_EPHYS instead, and the solver's report (drawbar_solver_error)
 * names the invariant and its values.  W is the weight, tol the residual
 * tolerance (drawbar_options.tol), s the slip of an axle, r its rolling
 * radius, omega its speed and v the travel speed.
 *
 *  1. Finite: every number is finite except the documented NaNs (K_P and
 *     eta_S when K_P_defined == 0, i.e. F_DP == 0; the angles and sinkages
 *     when geometry_defined == 0; K_T when M_f + M_r == 0).
 *  2. Kinematics: -1 < s_f, s_r <= 1 (below -1 the wheel turns backwards,
 *     (2.3) has no meaning), and in MFWD s_r = (1 + L) s_f - L (2.8) to
 *     rounding: both axles of the rigid frame travel at one speed.
 *  3. Balance: V_f, V_r >= 0 (the soil carries a wheel in compression
 *     only), and the chassis balance (2.1) holds at the reported forces:
 *     |H_f + H_r - F_DP|, |V_f + V_r - W| <= (2 tol + 1e-12) W, the moment
 *     about the rear hub to the same tolerance times W r_r, and in 2WD
 *     |M_f| (towed wheels) to it times W r_f.
 *  4. Energy: the soil is passive, so no axle gives out more power (H v)
 *     than its torque puts in (M omega): per unit rim speed omega r,
 *     M / r - H (1 - s) >= 0 (to (2 tol + 1e-12) W) on each axle.  Summed
 *     over the axles this is F_DP v <= the power into the axles.
 *  5. Slip signs: a positive pull needs a slipping axle (s > 0; in 2WD the
 *     driven rear one).  A skidding wheel (s < 0) runs with its rim slower
 *     than the ground, so the soil's shear on the rim opposes it and, with
 *     the compaction resistance, brakes the tractor: with no axle slipping
 *     a forward pull would have the wheels pushed by the soil (eta_S > 1
 *     with both H > 0).  Per axle the model allows a small skid with H > 0
 *     (Wong-Reece gives a sunk wheel forward shear at zero slip): inside
 *     the wind-up band (windup == 1, s_f > 0 > s_r) that is the documented
 *     circulating-power state.  Negative pulls (a pushed tractor) are
 *     documented for drawbar_solve (|F_DP| < 10 W) and drawbar_solve_slip;
 *     the efficiency ranges below apply to positive pulls only.
 *  6. Efficiencies: eta_T = eta_tr eta_S eta_M (2.23) = eta_T_direct to
 *     rounding (1e-9 relative), eta_T = 0 at F_DP == 0; for F_DP > 0,
 *     0 <= eta_T <= eta_tr (from 4: the drawbar power is at most what the
 *     axles take in), and eta_S, eta_M in [0, 1] unless an axle's net force
 *     opposes its slip (H s < 0: the wind-up band, or a slipping axle whose
 *     rolling resistance exceeds its thrust), where (2.23) splits the same
 *     power differently (eta_S > 1 with eta_M below eta_T / eta_tr, or both
 *     negative); with every H s >= 0, eta_S <= 1 follows from
 *     eta_S = F_DP v / (sum of H omega r).
 *
 * drawbar_point_check re-checks a point p of tractor t (e.g. one read back
 * or built by a front end) against the list, tol being the residual
 * tolerance it was solved to (1e-15 .. 1e-3; drawbar_options.tol, default
 * 1e-10).  Returns DRAWBAR_OK, DRAWBAR_EPHYS (err names the invariant: key
 * the field at fault, its value, and a message with the values involved)
 * or DRAWBAR_EINVAL for a NULL argument, a bad tol or a tractor that fails
 * drawbar_tractor_check.  err may be NULL.
 */
DRAWBAR_API int drawbar_point_check(const drawbar_tractor *t, const drawbar_point *p,
                        double tol, drawbar_error *err);

/*
 * Solve the MFWD equilibrium (2.31) for the drawbar pull F_DP (N): the slips,
 * entry angles, forces and efficiencies of both axles.  soil_rear may equal
 * soil_front.  guess == NULL is a cold start; otherwise the s_f, theta_1f,
 * theta_1r (and dx_dF with guess->F_DP, for a tangent predictor) of a nearby
 * solved point are used to start (with its dx_dF and d2x_dF2 as a
 * predictor: pass the previous point of a chain of pulls).  The low-slip
 * (stable) branch is returned.
 *
 * Returns DRAWBAR_OK, DRAWBAR_EINVAL (bad input; out untouched),
 * DRAWBAR_ENOEQUIL (F_DP is above the traction limit: out holds the point at
 * the traction limit instead, out->F_DP being the limit), or
 * DRAWBAR_ENOCONV (no verified solution: *out is unspecified and must not
 * be used), or DRAWBAR_EPHYS (the equilibrium found violates an invariant
 * of drawbar_point_check, e.g. a positive pull with both slips negative:
 * *out holds it, for diagnosis only).  On failure drawbar_solver_error(solver) names the value at
 * fault (key "F_DP" for a pull beyond |F_DP| < 10 W or above the traction
 * limit, else the tractor's or soil's field), its limit and why.
 */
DRAWBAR_API int drawbar_solve(drawbar_solver *solver, const drawbar_tractor *t,
                  const drawbar_soil *soil_front, const drawbar_soil *soil_rear,
                  double F_DP, const drawbar_point *guess, drawbar_point *out);

/* The same equilibrium with the driven slip imposed and the pull left free:
 * F_DP(slip) along the equilibrium.  The imposed slip is s_f in MFWD (s_r
 * follows from (2.8)) and s_r in 2WD (s_f of the towed wheels is solved
 * for); -0.9 < slip <= 1, and in MFWD also s_r > -0.9 (DRAWBAR_EINVAL
 * below: a wheel turning backwards is outside the model).  The pull found
 * may be negative.  Returns DRAWBAR_OK, DRAWBAR_EINVAL, DRAWBAR_ENOCONV or
 * DRAWBAR_EPHYS (see drawbar_point_check). */
DRAWBAR_API int drawbar_solve_slip(drawbar_solver *solver, const drawbar_tractor *t,
                       const drawbar_soil *soil_front,
                       const drawbar_soil *soil_rear, double s_f,
                       const drawbar_point *guess, drawbar_point *out);

/* The traction limit: the largest pull over driven slips up to full slip
 * (s_f = s_r = 1 in MFWD, s_r = 1 in 2WD).  *out is the operating point at
 * the limit.  When the pull's moment unloads the front axle completely
 * before the tyres' traction peaks (a rear-heavy tractor pulling from a
 * high hitch would rear up: beyond that slip the chassis has no
 * equilibrium), the limit is the last pull with an equilibrium, found by
 * bisection on the slip; there V_f is ~0 (drawbar_front_unloaded says
 * so).  Returns DRAWBAR_OK, DRAWBAR_EINVAL, DRAWBAR_ENOCONV or
 * DRAWBAR_EPHYS (the point at the limit violates an invariant of
 * drawbar_point_check). */
DRAWBAR_API int drawbar_traction_limit(drawbar_solver *solver, const drawbar_tractor *t,
                           const drawbar_soil *soil_front,
                           const drawbar_soil *soil_rear, drawbar_point *out);

/* 1 when the solved point p of tractor t has (almost) no load left on the
 * front axle -- V_f below 1e-3 of its static share W (1 - K_M) -- i.e. the
 * traction limit is set by the front axle lifting off rather than by the
 * tyres; else 0 (also for NULL arguments). */
DRAWBAR_API int drawbar_front_unloaded(const drawbar_tractor *t, const drawbar_point *p);

/* Efficiencies (2.23), (2.27), (2.29) and the driveline identity of
 * doc/model.md section 5, from a point whose slips and axle forces are
 * filled.  Used by drawbar_solve; public so that users can check measured
 * data. */
DRAWBAR_API void drawbar_efficiencies(const drawbar_tractor *t, drawbar_point *p);

/* ------------------------------------------------------------------------ */
/* Driveline and engine (doc/model.md section 6, (2.9), (2.22))              */
/* ------------------------------------------------------------------------ */

typedef struct {
    double M_tr;      /* torque at the gearbox output, N m                   */
    double omega_r;   /* rear axle speed, rad/s                              */
    double omega_f;   /* front axle speed, rad/s                             */
    double M_e;       /* engine torque, N m                                  */
    double omega_e;   /* engine speed, rad/s                                 */
    double v;         /* travel speed, m/s                                   */
    double P_drawbar; /* F_DP v, W                                           */
    double P_engine;  /* M_e omega_e, W                                      */
    double eta_T;     /* P_drawbar / P_engine (2.22)                         */
} drawbar_engine_point;

/* Engine operating point for a solved point p, given either the engine speed
 * omega_e (rad/s, > 0) with v < 0, or the travel speed v (m/s, > 0) with
 * omega_e < 0.  Needs t->tau_tr > 0. */
DRAWBAR_API int drawbar_driveline(const drawbar_tractor *t, const drawbar_point *p,
                      double omega_e, double v, drawbar_engine_point *out);

/* ------------------------------------------------------------------------ */
/* Efficiency curve and sweet operating spot                                 */
/* ------------------------------------------------------------------------ */

typedef struct {
    double traction_limit;   /* largest pull, N                              */
    drawbar_point limit;     /* the point at the traction limit              */
    drawbar_point sweet;     /* the point where eta_T peaks (sweet spot)     */
    /* Wind-up band: pulls with s_f > 0 > s_r, i.e. 0 < s_f < L/(1+L).
     * windup_F_lo .. windup_F_hi in N (may be negative: tractor pushed);
     * has_windup = 0 when L <= 0. */
    int has_windup;
    double windup_F_lo, windup_F_hi;
} drawbar_curve_info;

/*
 * The efficiency curve: npoints (>= 2) operating points with pulls equally
 * spaced from 0 to F_max (F_max <= 0: to the traction limit), warm-started
 * one from the next, into the caller's array points[npoints]; *info gets the
 * traction limit, sweet spot (a 1-D maximisation of eta_T over the pull,
 * to 1e-9 relative) and wind-up band.  info may be NULL.
 */
DRAWBAR_API int drawbar_curve(drawbar_solver *solver, const drawbar_tractor *t,
                  const drawbar_soil *soil_front, const drawbar_soil *soil_rear,
                  int npoints, double F_max, drawbar_point *points,
                  drawbar_curve_info *info);

/* The sweet operating spot alone (pull where eta_T peaks). */
DRAWBAR_API int drawbar_sweet_spot(drawbar_solver *solver, const drawbar_tractor *t,
                       const drawbar_soil *soil_front,
                       const drawbar_soil *soil_rear, drawbar_point *out);

/* ------------------------------------------------------------------------ */
/* Sensitivities at constant pull                                           */
/* ------------------------------------------------------------------------ */

/*
 * Derivatives of eta_T, eta_S and eta_M at a solved point p (from
 * drawbar_solve with the same tractor and soils) with respect to tractor
 * parameters, the pull held constant: implicit differentiation of (2.31),
 * d eta/dq = d eta/dq|_x - d eta/dx J^-1 dR/dq, with no extra solves.
 * names[i] are parameter names of drawbar_tractor_params (primary, alias or
 * derived, e.g. "K_M", "B", "K_W", "L", "h"; a derived name is varied with
 * its inputs held, e.g. K_W moves r_f at fixed r_r).  On success
 * d_eta[3*i + 0, 1, 2] = d eta_T, d eta_S, d eta_M / d names[i], per SI unit
 * of the parameter.  DRAWBAR_EINVAL at zero pull (eta_S undefined) or for
 * an unknown name.
 */
DRAWBAR_API int drawbar_gradient(drawbar_solver *solver, const drawbar_tractor *t,
                     const drawbar_soil *soil_front, const drawbar_soil *soil_rear,
                     const drawbar_point *p, int nparams,
                     const char *const *names, double *d_eta);

/* ------------------------------------------------------------------------ */
/* Tyre models (doc/model.md section 10) and the flexible tyre               */
/* ------------------------------------------------------------------------ */

/* Name of a wheel model ("wong-reece", "brixius", "wismer-luth", "zoz",
 * "schreiber"), NULL out of range; drawbar_wheel_model_index: the enum
 * value of a name, -1 when unknown. */
DRAWBAR_API const char *drawbar_wheel_model_name(int model);
DRAWBAR_API int drawbar_wheel_model_index(const char *name);

/* The traction ratios of one empirical tyre at the mobility number N
 * (Brixius: B_n; Wismer-Luth and Zoz: C_n = CI b d / W) and slip s,
 * s >= 0, as published: *GT = T/(rW) (gross traction ratio), *NT = D/W
 * (net traction ratio) and *MR = R/W (motion resistance ratio, GT - NT).
 * Schreiber is not a function of a mobility number: use the features.
 * DRAWBAR_EINVAL for a bad model, N <= 0 or s < 0. */
DRAWBAR_API int drawbar_tyre_ratios(int model, double N, double s, double *GT,
                        double *NT, double *MR);

/* The flexible tyre of one axle (front: axle 0, rear: 1) of a tractor at
 * its static wheel load, on a soil: Bekker's critical ground pressure
 * p_gcr (1.50) of the rigid wheel, whether the flat contact is below it,
 * the radius of the equivalent rigid wheel, the sinkage, the deflection
 * and the contact with their bounds (src/tyre_flexible.c).  With
 * tyre_pressure 0 only V0, p_gcr and r_e = r are filled. */
typedef struct {
    double V0;       /* static load of one wheel, N                        */
    double p_gcr;    /* Bekker's critical ground pressure (1.50), Pa        */
    double p_g;      /* ground pressure p_i + p_c, Pa (0: rigid wheel)      */
    int flexible;    /* 1 when the contact pressure is below p_gcr          */
    double r_e;      /* radius of the equivalent rigid wheel, m (r when
                        rigid)                                              */
    double z_flat;   /* sinkage of the flat section min((p/k)^(1/n), z_0), m */
    double deflection; /* tyre deflection (11.4), m                         */
    double flex_ratio; /* flexing resistance / wheel load, -               */
    /* the bounded contact of src/tyre_flexible.c (11.1)-(11.5)             */
    double contact_length;     /* flat contact length, m                   */
    double contact_length_max; /* what the construction allows, m          */
    double deflection_max;     /* maximum deflection ratio x h_s, m        */
    double contact_pressure;   /* mean pressure on the flat contact, Pa    */
    double p_ref;      /* the operating pressure it is relative to, Pa (0:
                          relative to the undeflected tyre)                */
    double contact_area; /* area carrying V at contact_pressure, m^2 (b L
                          of (11.3), or Keller's super-ellipse (S.1))      */
} drawbar_flexible_tyre;

DRAWBAR_API int drawbar_flexible_tyre_info(const drawbar_tractor *t, const drawbar_soil *soil,
                               int axle, drawbar_flexible_tyre *out);

/* ---- calibration (doc/model.md section 8): declarations below ----------- */

/*
 * Calibration and validation against drawbar tests and single-wheel tests
 * (doc/model.md section 8, thesis section 2.4).
 *
 * The ten calibration parameters are the eight soil parameters c_1, c_2,
 * n, k_c, k_phi, c, phi, j_0 (one soil under all tyres), the tractor's
 * transmission efficiency eta_tr and the cone index CI.  The soil
 * parameters fitted must be inputs of the tractors' wheel model
 * (drawbar_tractor.wheel_model): the eight Wong-Reece ones for
 * DRAWBAR_WHEEL_WONG_REECE, CI for the empirical models (brixius,
 * wismer-luth, zoz, schreiber; doc/model.md 10.5); drawbar_calib_check
 * rejects the others.  Single-wheel data use the Wong-Reece rigid wheel.  Any subset is fitted by bounded
 * nonlinear least squares (cminpack lmder, Levenberg-Marquardt) from
 * several starts; the others stay at their given values.
 *
 * Objective.  For every observation i and every channel ch in use that
 * was measured there, one residual (model - measured) / scale[ch], where
 * scale[ch] is the channel's measurement scale (given, or by default the
 * RMS of the channel's measured values: a relative weighting).  Model
 * values at measured pulls come from drawbar_solve, warm-started along the
 * pulls of each test sorted in increasing order (one drawbar_solver per
 * start).  Two more kinds of residual keep the fit well defined:
 *  - traction limit: a pull above the model's traction limit does not
 *    stop the fit; the model values there are those at the traction limit
 *    (what drawbar_solve returns) and one extra residual
 *    (F_DP - F_limit) / (0.01 W) pushes the parameters towards soils that
 *    can carry the pull.  For wheel data a load no entry angle carries
 *    (DRAWBAR_ERANGE) or a failed solve gives residuals of 10 scales.
 *  - c_1 + c_2 < 1 (drawbar_soil_check): beyond 0.995 the model is
 *    evaluated with c_2 = 0.995 - c_1 and a residual 100 (c_1 + c_2 - 0.995)
 *    is added.
 * Both are zero at any acceptable solution and are not counted in the
 * degrees of freedom.
 *
 * Bounds are enforced by the transform x = lo + (hi - lo)(1 + sin u)/2 in
 * the unconstrained variable u, applied to log x for the positive moduli
 * k_c, k_phi and j_0 when their lower bound is positive.  Standard errors
 * are reported in the original parameters: the Jacobian of the weighted
 * residuals with respect to x is taken by central differences at the
 * optimum (one-sided at a bound), factorised by cminpack qrfac and
 * inverted by cminpack covar; cov = sigma^2 (J^T J)^-1 with
 * sigma^2 = cost / (m - p) (m residuals of observations, p fitted
 * parameters).  A parameter in the null space of J (rank deficiency) gets
 * an infinite standard error.
 *
 * Starts: start 0 is the given soil and eta_tr; start k > 0 places every
 * fitted parameter at a Halton-sequence point (bases 2, 3, 5, ...) between
 * 5 % and 95 % of its (transformed) bounds.  Starts run in parallel with
 * OpenMP; the best cost wins, ties to the lower start index, so the result
 * does not depend on the thread count.
 *
 * eta_tr: fitted, one value replaces the eta_tr of every test's tractor
 * (several ballast settings of one tractor share a transmission); fixed,
 * every tractor keeps its own.  It cannot be fitted to wheel data.
 */

/* Number of calibration parameters. */
#define DRAWBAR_CALIB_NPARAMS 10

/* The calibration parameters, in this order everywhere (arrays of
 * DRAWBAR_CALIB_NPARAMS, bit masks 1u << k). */
enum drawbar_calib_param {
    DRAWBAR_CALIB_C_1 = 0,   /* -                                           */
    DRAWBAR_CALIB_C_2 = 1,   /* -                                           */
    DRAWBAR_CALIB_N = 2,     /* -                                           */
    DRAWBAR_CALIB_K_C = 3,   /* N m^-(n+1)                                  */
    DRAWBAR_CALIB_K_PHI = 4, /* N m^-(n+2)                                  */
    DRAWBAR_CALIB_C = 5,     /* Pa                                          */
    DRAWBAR_CALIB_PHI = 6,   /* rad                                         */
    DRAWBAR_CALIB_J_0 = 7,   /* m                                           */
    DRAWBAR_CALIB_ETA_TR = 8, /* -                                          */
    DRAWBAR_CALIB_CI = 9     /* cone index, Pa: the input of the empirical
                                tyre models (brixius, wismer-luth, zoz,
                                schreiber); fitted when the tractors use one */
};

/* Name of parameter k ("c_1", "c_2", "n", "k_c", "k_phi", "c", "phi",
 * "j_0", "eta_tr", "CI"), NULL when k is out of range. */
DRAWBAR_API const char *drawbar_calib_param_name(int k);

/* Index of a parameter name, -1 when unknown. */
DRAWBAR_API int drawbar_calib_param_index(const char *name);

/* Measured channels.  Tractor tests: eta_T (-), s_f, s_r (-), K_T (-),
 * M_f, M_r (axle torques, N m).  Single-wheel tests: H (N), M (N m),
 * z (m), of one wheel. */
enum drawbar_channel {
    DRAWBAR_CH_ETA_T = 0,
    DRAWBAR_CH_S_F = 1,
    DRAWBAR_CH_S_R = 2,
    DRAWBAR_CH_K_T = 3,
    DRAWBAR_CH_M_F = 4,
    DRAWBAR_CH_M_R = 5,
    DRAWBAR_CH_H = 6,
    DRAWBAR_CH_M = 7,
    DRAWBAR_CH_Z = 8,
    DRAWBAR_NCHANNELS = 9
};

/* Name of channel ch ("eta_T", "s_f", "s_r", "K_T", "M_f", "M_r", "H",
 * "M", "z"), NULL out of range; drawbar_channel_index: -1 when unknown. */
DRAWBAR_API const char *drawbar_channel_name(int ch);
DRAWBAR_API int drawbar_channel_index(const char *name);

/* Bit mask of the channels of tractor tests (eta_T .. M_r) and of wheel
 * tests (H, M, z). */
#define DRAWBAR_CH_TRACTOR_MASK 0x3fu
#define DRAWBAR_CH_WHEEL_MASK 0x1c0u

/* Kind of test data. */
enum drawbar_calib_kind {
    DRAWBAR_CALIB_TRACTOR = 0, /* drawbar tests of whole tractors          */
    DRAWBAR_CALIB_WHEEL = 1    /* a rigid wheel on a single-wheel test rig  */
};

/* One observation (one row of a test file). */
typedef struct {
    int test;    /* test index, 0 .. ntests-1 (tractor data: the tractor is
                    tractors[test]; wheel data: only groups the statistics) */
    double F_DP; /* tractor data: drawbar pull, N, > 0                     */
    double V;    /* wheel data: vertical load on the wheel, N, > 0         */
    double s;    /* wheel data: slip, -1 < s <= 1                          */
    double y[DRAWBAR_NCHANNELS]; /* measured values (channel units above);
                                    NaN where not measured               */
} drawbar_calib_obs;

/* What to fit.  Fill with drawbar_calib_default, then change fields. */
typedef struct {
    enum drawbar_calib_kind kind; /* tractor or wheel data                  */
    int ntests;               /* number of tests, >= 1                      */
    const drawbar_tractor *tractors; /* tractor data: tractors[ntests]      */
    double r, b;              /* wheel data: radius and contact width, m    */
    size_t nobs;              /* number of observations                     */
    const drawbar_calib_obs *obs; /* obs[nobs]                              */
    drawbar_soil soil;        /* start values (fit) or the soil (validate)  */
    double eta_tr;            /* start value of eta_tr when fitted; <= 0:
                                 tractors[0].eta_tr                         */
    unsigned fit;             /* mask (1u << enum drawbar_calib_param) of
                                 the fitted parameters                      */
    double lower[DRAWBAR_CALIB_NPARAMS]; /* bounds of fitted parameters, SI */
    double upper[DRAWBAR_CALIB_NPARAMS];
    unsigned channels;        /* mask (1u << enum drawbar_channel) of the
                                 channels in the objective                  */
    double scale[DRAWBAR_NCHANNELS]; /* measurement scale per channel, in
                                 its unit; <= 0: RMS of its measured values */
    int starts;               /* number of starts, 1 .. 256; default 8      */
    int threads;              /* OpenMP threads; 0: the OpenMP default      */
    int max_fev;              /* model evaluations per start; default 150   */
    int profile;              /* 1 (default): profile-likelihood intervals
                                 of every fitted parameter (see
                                 drawbar_calib_result.profile_lo); 0: off   */
    drawbar_options options;  /* solver options                             */
    /* Progress (may be NULL, the default): progress(progress_user, done,
     * total) with done of total steps finished, the steps being the
     * starts and then the statistics (total = starts + 1; a validation has
     * one step); called only from the thread that called drawbar_calib_fit
     * or drawbar_calib_validate, done increasing, the last call with
     * done == total.  The signature of drawbar_progress_fn.              */
    void (*progress)(void *user, size_t done, size_t total);
    void *progress_user;
} drawbar_calib_spec;

/* Defaults: tractor data, no observations, fit c_1, c_2, j_0, eta_tr,
 * channel eta_T, automatic scales, 8 starts, and the physical bounds
 * c_1 0.05..0.8, c_2 0..0.6, n 0.3..2, k_c 1e3..1e8, k_phi 1e4..1e9,
 * c 0..200 kPa, phi 0.05..1.2 rad, j_0 1 mm..0.5 m, eta_tr 0.5..0.99,
 * CI 50 kPa..10 MPa. */
DRAWBAR_API void drawbar_calib_default(drawbar_calib_spec *spec);

/* Check a spec: kind, tests, tractors, wheel size, observations (finite
 * inputs, test indices, at least one measured value per channel in use),
 * fitted mask (eta_tr not with wheel data), bounds inside the parameters'
 * ranges with the start inside them, channels of the data's kind, more
 * residuals than fitted parameters.  DRAWBAR_EINVAL with
 * a report in *err (key, value, "key: why"; err may be NULL). */
DRAWBAR_API int drawbar_calib_check(const drawbar_calib_spec *spec, drawbar_error *err);

/* Correlation above which two fitted parameters are reported as not
 * separable by the data (drawbar_calib_result.confounded). */
#define DRAWBAR_CALIB_CORR_WARN 0.95

/* Result of a fit or a validation.  The arrays are owned by the struct:
 * free with drawbar_calib_result_free. */
typedef struct {
    drawbar_soil soil;        /* the fitted (or validated) soil             */
    double eta_tr;            /* the eta_tr used: fitted, or tractors[0]'s;
                                 NaN for wheel data                         */
    unsigned fit;             /* copy of spec->fit (0 for a validation)     */
    double x[DRAWBAR_CALIB_NPARAMS];         /* all nine values, SI         */
    double std_error[DRAWBAR_CALIB_NPARAMS]; /* standard errors of the
                                 fitted ones, SI: the largest of
                                 std_error_local, the longer side of the
                                 profile interval and half the range
                                 alt_hi - alt_lo (a curved valley or a
                                 second optimum that fits as well makes the
                                 local value too small); NaN for fixed ones;
                                 INFINITY when the data do not determine
                                 the parameter (rank-deficient Jacobian)    */
    double std_error_local[DRAWBAR_CALIB_NPARAMS]; /* the delta-method
                                 standard errors at the optimum, SI        */
    double alt_lo[DRAWBAR_CALIB_NPARAMS]; /* range of each fitted value    */
    double alt_hi[DRAWBAR_CALIB_NPARAMS]; /* over the starts whose optimum
                                 fits the data as well as the best: cost
                                 within chi2_p(0.95) sigma^2 of the best
                                 cost (inside the joint 95 % likelihood
                                 region); NaN for fixed ones               */
    int n_equivalent;         /* starts whose optimum is in that region, >=1 */
    double profile_lo[DRAWBAR_CALIB_NPARAMS]; /* profile-likelihood      */
    double profile_hi[DRAWBAR_CALIB_NPARAMS]; /* interval of each fitted
                                 parameter: where the cost, the other
                                 fitted parameters re-optimised, stays
                                 within sigma^2 of the best (the 1-D 68 %
                                 likelihood-ratio level; honest along
                                 curved valleys where the local Jacobian
                                 is not), clipped at the bounds; NaN when
                                 not computed                              */
    unsigned profile_open;    /* mask: profile interval reaches a bound    */
    unsigned multimodal;      /* mask: fitted parameters whose range over
                                 those optima exceeds 2 std_error_local    */
    double corr[DRAWBAR_CALIB_NPARAMS * DRAWBAR_CALIB_NPARAMS];
                              /* correlation matrix corr[j*9 + k] of the
                                 fitted parameters; NaN elsewhere           */
    unsigned at_bound;        /* mask of fitted parameters within 1e-6 of
                                 the bound range of a bound                 */
    unsigned poorly_determined; /* mask: standard error > |value|, or
                                 infinite                                   */
    unsigned confounded;      /* mask: |correlation| > DRAWBAR_CALIB_CORR_WARN
                                 with another fitted parameter              */
    int rank;                 /* rank of the Jacobian (of p fitted)         */
    size_t m;                 /* residuals of observations                  */
    double cost;              /* sum of squared weighted residuals (with the
                                 penalties), -                              */
    double sigma;             /* sqrt(cost / (m - p)), -                    */
    double scale[DRAWBAR_NCHANNELS]; /* the scales used                     */
    /* Statistics per channel in channel units, over the observations that
     * measured it: R2 = 1 - SS_res / SS_tot, RMSE = sqrt(SS_res / count);
     * NaN when count == 0 (R2 also when SS_tot == 0). */
    double R2[DRAWBAR_NCHANNELS], rmse[DRAWBAR_NCHANNELS];
    size_t count[DRAWBAR_NCHANNELS];
    int ntests;
    double *R2_test, *rmse_test; /* [test * DRAWBAR_NCHANNELS + ch]         */
    size_t *count_test;
    size_t nobs;
    double *model;            /* [i * DRAWBAR_NCHANNELS + ch]: model value
                                 at observation i (NaN when not computed)   */
    int *status;              /* [i]: DRAWBAR_OK; DRAWBAR_ENOEQUIL (pull
                                 above the traction limit: model values at
                                 the limit); DRAWBAR_ERANGE, DRAWBAR_ENOCONV */
    double *limit;            /* [i]: the traction limit, N, where status is
                                 DRAWBAR_ENOEQUIL; NaN elsewhere            */
    size_t n_above_limit;     /* observations above the traction limit      */
    int starts;               /* starts run                                 */
    int best_start;           /* index of the start that won                */
    int lm_info;              /* lmder's info of the winning start (1..4:
                                 converged; 5: max_fev reached)             */
    int nfev;                 /* model evaluations, all starts together     */
    double seconds;           /* wall time, s                               */
} drawbar_calib_result;

/*
 * Fit the parameters in spec->fit to the observations.  *res follows the
 * ownership rule of the Conventions (drawbar_calib_result_init before its
 * first use; what it holds is freed first; empty on failure).  Returns
 * DRAWBAR_OK (then read lm_info and the penalties: observations above the
 * limit are counted in n_above_limit), DRAWBAR_EINVAL (bad spec, report in
 * *err), DRAWBAR_ENOMEM, or the status of the model at every start when no
 * start could be evaluated at all (also reported in *err; err may be NULL).
 */
DRAWBAR_API int drawbar_calib_fit(const drawbar_calib_spec *spec,
                      drawbar_calib_result *res, drawbar_error *err);

/*
 * Validation: the same model values and statistics with spec->soil and
 * the tractors' own eta_tr (or spec->eta_tr when > 0), no fitting; the
 * standard errors and correlations are NaN and fit is 0.
 */
DRAWBAR_API int drawbar_calib_validate(const drawbar_calib_spec *spec,
                           drawbar_calib_result *res, drawbar_error *err);

/* Free the arrays of a result and zero it; accepts NULL. */
DRAWBAR_API void drawbar_calib_result_free(drawbar_calib_result *res);

/* Zero a result (no arrays held): before its first use. */
DRAWBAR_API void drawbar_calib_result_init(drawbar_calib_result *res);

/* ---- end of calibration declarations ------------------------------------ */

/* ---- the tractor at work (engine, gearbox, fuel, implement): below ------ */

/*
 * The tractor at work: an engine with a full-load torque curve and a
 * governor, a gearbox with a list of gears, a fuel model, and an implement
 * whose draft depends on the travel speed.  Together with the equilibrium
 * (drawbar_solve) and the driveline (2.9) they give the field operating
 * point: engine speed, travel speed, drawbar and engine power, fuel per
 * hour, per hectare and per kWh of drawbar work, in any gear, and the best
 * gear for a job.  SI everywhere (rad/s, N m, W, m/s, kg/s, m^3/s, kg/J).
 */

#define DRAWBAR_ENGINE_MAX_POINTS 64 /* full-load curve points at most     */
#define DRAWBAR_FUEL_MAP_MAX 32      /* fuel map speeds (and torques) at most */
#define DRAWBAR_GEARS_MAX 64         /* gears of a gearbox at most          */
#define DRAWBAR_GEAR_NAME 8          /* bytes of a gear name, with the NUL  */

/* Diesel density assumed when none is given, kg/m^3 (EN 590 allows
 * 820-845 kg/m^3 at 15 degC; 835 is a typical value). */
#define DRAWBAR_DIESEL_DENSITY 835.0

/* How the engine's fuel consumption is modelled (drawbar_engine.fuel_model). */
enum drawbar_fuel_model {
    /* The generic model for diesel tractors of ASABE D497 (from D497.5,
     * 2006; Grisso, Kocher & Vaughan 2004, Applied Engineering in
     * Agriculture 20(5):553-561): at full throttle
     *   Q = (0.22 X + 0.096) P_rated      L/h, P_rated in kW,
     * X = P / P_rated the engine load; at a reduced engine speed N_pt
     * (part throttle) the multiplier
     *   1 - (N_pt / N_ft - 1) (0.45 X - 0.877),
     * N_ft the full-throttle speed at the same power.  The standard states
     * it for PTO power; here it is applied to the engine power, with
     * P_rated the largest power of the full-throttle curve. */
    DRAWBAR_FUEL_ASABE = 0,
    /* Specific fuel consumption map over engine speed x torque, bilinear
     * between the nodes (no overshoot), clamped at the edges. */
    DRAWBAR_FUEL_MAP = 1
};

/*
 * An engine at full throttle: the full-load torque curve omega[i] ->
 * torque[i] (any number of points from 2, speeds strictly increasing,
 * interpolated with Steffen's monotone cubic, which never overshoots the
 * data: M. Steffen, Astron. Astrophys. 239 (1990) 443-450), ending at the
 * rated speed; above it the governor line falls linearly from the rated
 * torque to zero at the high-idle speed.  Below omega[0] the engine
 * stalls.  Fill with drawbar_engine_init, a preset or an input file.
 */
typedef struct {
    int npoints;                              /* curve points, 2..MAX        */
    double omega[DRAWBAR_ENGINE_MAX_POINTS];  /* engine speed, rad/s         */
    double torque[DRAWBAR_ENGINE_MAX_POINTS]; /* full-load torque, N m, > 0  */
    double omega_rated;      /* rated speed = omega[npoints-1], rad/s: the
                                governor takes over above it             */
    double omega_high_idle;  /* no-load speed at full throttle, rad/s, >
                                omega_rated; governor droop
                                (omega_high_idle - omega_rated)/omega_rated */
    double fuel_density;     /* kg/m^3 (0: DRAWBAR_DIESEL_DENSITY)          */
    enum drawbar_fuel_model fuel_model; /* ASABE or map                     */
    /* DRAWBAR_FUEL_MAP only: specific consumption sfc[i*map_ntorque + j]
     * (kg/J; 1 g/kWh = 2.7778e-10 kg/J) at (map_omega[i], map_torque[j]),
     * both axes strictly increasing, 2..DRAWBAR_FUEL_MAP_MAX nodes. */
    int map_nomega, map_ntorque;
    double map_omega[DRAWBAR_FUEL_MAP_MAX];   /* rad/s                      */
    double map_torque[DRAWBAR_FUEL_MAP_MAX];  /* N m                        */
    double map_sfc[DRAWBAR_FUEL_MAP_MAX * DRAWBAR_FUEL_MAP_MAX]; /* kg/J    */
} drawbar_engine;

/* The gears: tau[i] = engine speed / rear axle speed in gear i (lowest
 * gear, largest ratio, first), named name[i] ("1", "A3", ...). */
typedef struct {
    int ngears;                                    /* 1..DRAWBAR_GEARS_MAX */
    double tau[DRAWBAR_GEARS_MAX];                 /* -, > 0               */
    char name[DRAWBAR_GEARS_MAX][DRAWBAR_GEAR_NAME];
    double tau_d; /* front axle ratio omega_f / omega_r as specified, -;
                     0: not given.  The equilibrium uses the tractor's lead
                     L = K_W tau_d - 1; drawbar_gearbox_check tests that
                     the two agree. */
} drawbar_gearbox;

/* Zero *e and set fuel_model = DRAWBAR_FUEL_ASABE and the diesel density. */
DRAWBAR_API void drawbar_engine_init(drawbar_engine *e);

/* Check an engine: point count, finite positive increasing speeds,
 * positive torques, rated speed = last speed, high idle above it, a valid
 * fuel model and map (positive finite sfc).  DRAWBAR_EINVAL with
 * a report in *err: key = the field, value, "field: what is wrong and what
 * is allowed". */
DRAWBAR_API int drawbar_engine_check(const drawbar_engine *e, drawbar_error *err);

/* Check a gearbox (1..MAX gears, finite positive ratios, non-empty names)
 * and, when t != NULL and g->tau_d > 0, that tau_d agrees with the
 * tractor's (1 + L) / K_W to 1e-9 relative. */
DRAWBAR_API int drawbar_gearbox_check(const drawbar_gearbox *g, const drawbar_tractor *t,
                          drawbar_error *err);

/* Zero *g (no gears, tau_d not given). */
DRAWBAR_API void drawbar_gearbox_init(drawbar_gearbox *g);

/* Full-load torque curve alone (Steffen interpolation), N m, at omega
 * (rad/s) in [omega[0], omega_rated]; NaN outside.  *dM_domega (may be
 * NULL) gets its slope, N m s. */
DRAWBAR_API double drawbar_engine_full_load(const drawbar_engine *e, double omega,
                                double *dM_domega);

/* The full-throttle torque: the full-load curve up to the rated speed,
 * then the governor line M_r (omega_hi - omega)/(omega_hi - omega_r) to
 * zero at high idle, N m; 0 above high idle, NaN below omega[0]. */
DRAWBAR_API double drawbar_engine_max_torque(const drawbar_engine *e, double omega);

/* The largest power of the full-throttle curve, W (the P_rated of the
 * ASABE fuel model), and the speed where it is reached (may be NULL). */
DRAWBAR_API double drawbar_engine_max_power(const drawbar_engine *e, double *omega);

/* Governor droop (omega_high_idle - omega_rated) / omega_rated, -. */
DRAWBAR_API double drawbar_engine_droop(const drawbar_engine *e);

/*
 * Full throttle: the engine speed at which the engine gives the torque M
 * (N m).  On the governor line (M <= rated torque) it is exact:
 * omega = omega_hi - M (omega_hi - omega_r) / M_rated; above the rated
 * torque the engine lugs down the full-load curve to the highest speed
 * where the curve reaches M (a stable point: the torque rises as the speed
 * falls), found by safeguarded Newton to 1e-15 relative.  *on_governor
 * (may be NULL) tells which.  DRAWBAR_ERANGE when M is above every torque
 * the curve reaches below the rated speed (the engine stalls); M < 0 is
 * DRAWBAR_EINVAL.
 */
DRAWBAR_API int drawbar_engine_speed_at(const drawbar_engine *e, double M, double *omega,
                            int *on_governor);

/*
 * Fuel mass flow (kg/s) of the engine at speed omega (rad/s) and torque M
 * (N m), by its fuel model.  *clamped (may be NULL) is set to 1 when the
 * point is outside the fuel map and the map's edge value was used.
 */
DRAWBAR_API int drawbar_engine_fuel(const drawbar_engine *e, double omega, double M,
                        double *mass_rate, int *clamped);

/* Engine and gearbox data for a tractor preset: "maxxum-115", "t7-260"
 * and its ballast settings. */
typedef struct {
    const char *tractor;     /* the tractor preset it belongs to           */
    const char *description; /* one line                                  */
    const char *source;      /* where the numbers come from               */
    /* What is assumed, and from what: "key: note", NULL-terminated. */
    const char *const *notes;
    drawbar_engine engine;
    drawbar_gearbox gearbox;
} drawbar_engine_preset;

DRAWBAR_API const drawbar_engine_preset *drawbar_engine_presets(size_t *count);

/* Copy the engine and gearbox of the tractor preset tractor_name into *e
 * and *g (either may be NULL).  DRAWBAR_EUNKNOWN when that tractor has no
 * engine data (e.g. "standard", whose thesis table gives none). */
DRAWBAR_API int drawbar_engine_preset_get(const char *tractor_name, drawbar_engine *e,
                              drawbar_gearbox *g);

/*
 * An implement whose draft depends on the travel speed, ASABE D497's
 *   D = F_i (A + B S + C S^2) w d
 * (S speed, w width, d depth), held here in SI: D in N, v in m/s.
 */
typedef struct {
    double F_i;   /* soil texture adjustment, - (D497: fine, medium, coarse) */
    double A;     /* N m^-2: draft per metre of width and of depth         */
    double B;     /* N s m^-3                                             */
    double C;     /* N s^2 m^-4                                           */
    double width; /* working width w, m                                    */
    double depth; /* working depth d, m (0.01 m for D497's minor tools, whose
                     table values are per unit of width only)              */
} drawbar_implement;

/* Fill *imp from coefficients in the units of the ASABE D497 tables: A in
 * N/(m cm), B in N h/(m cm km), C in N h^2/(m cm km^2), for S in km/h,
 * width in m and depth in cm: A_SI = 100 A, B_SI = 360 B, C_SI = 1296 C.
 * width_m and depth_m in metres.  DRAWBAR_EINVAL for a bad value. */
DRAWBAR_API int drawbar_implement_from_d497(double F_i, double A, double B, double C,
                                double width_m, double depth_m,
                                drawbar_implement *imp);

/* Check: F_i > 0, A > 0, B >= 0, C >= 0 (the draft never falls with
 * speed), width and depth positive, all finite. */
DRAWBAR_API int drawbar_implement_check(const drawbar_implement *imp, drawbar_error *err);

/* Zero *imp (fill it with drawbar_implement_from_d497 or field by field). */
DRAWBAR_API void drawbar_implement_init(drawbar_implement *imp);

/* The draft D(v), N, at travel speed v >= 0 (m/s). */
DRAWBAR_API double drawbar_implement_draft(const drawbar_implement *imp, double v);

/* How the field operating point is fixed (drawbar_field_spec.mode). */
enum drawbar_field_mode {
    DRAWBAR_FIELD_FULL_THROTTLE = 0, /* engine on its full-throttle curve   */
    DRAWBAR_FIELD_ENGINE_SPEED = 1,  /* engine speed imposed (governor set
                                        so that it runs at omega_e)         */
    DRAWBAR_FIELD_TRAVEL_SPEED = 2   /* travel speed imposed; the engine
                                        speed follows from the gear        */
};

/* Why a gear has no operating point (drawbar_field_point.limit). */
enum drawbar_field_limit {
    DRAWBAR_LIMIT_NONE = 0,       /* it has one                           */
    DRAWBAR_LIMIT_TRACTION = 1,   /* the pull is above the traction limit */
    DRAWBAR_LIMIT_STALL = 2,      /* the engine torque needed is above the
                                     full-throttle curve: the engine lugs
                                     down and stalls                      */
    DRAWBAR_LIMIT_OVERSPEED = 3,  /* the speed needs the engine above high
                                     idle                                 */
    DRAWBAR_LIMIT_UNDERSPEED = 4  /* the speed needs the engine below the
                                     lowest speed of its curve            */
};

/* A short English description of a drawbar_field_limit ("engine stalls:
 * ..."); never NULL. */
DRAWBAR_API const char *drawbar_field_limit_str(int limit);

/* What the tractor is asked to do. */
typedef struct {
    enum drawbar_field_mode mode; /* what fixes the operating point       */
    double omega_e;    /* DRAWBAR_FIELD_ENGINE_SPEED: engine speed, rad/s  */
    double v;          /* DRAWBAR_FIELD_TRAVEL_SPEED: travel speed, m/s    */
    double F_DP;       /* drawbar pull, N, when implement == NULL          */
    const drawbar_implement *implement; /* speed-dependent draft, or NULL  */
    double width;      /* working width for the per-area figures, m; <= 0:
                          the implement's width, or none                   */
} drawbar_field_spec;

/* One gear's operating point. */
typedef struct {
    int status;        /* DRAWBAR_OK; DRAWBAR_ERANGE when limit != 0 (no
                          point in this gear); or the solver's failure     */
    enum drawbar_field_limit limit; /* why there is no point (or none)    */
    int gear;          /* index into the gearbox                           */
    double tau;        /* its ratio, engine speed / rear axle speed, -     */
    drawbar_point point;         /* the equilibrium at the pull (with
                                    DRAWBAR_LIMIT_TRACTION: at the limit)  */
    drawbar_engine_point engine; /* (2.9): M_tr, omega_r, omega_f, M_e,
                                    omega_e, v, P_drawbar, P_engine, eta_T */
    double M_max;      /* full-throttle torque at omega_e, N m             */
    double load;       /* P_engine / drawbar_engine_max_power, - (X)       */
    double torque_load; /* M_e / M_max, -: 1 at full throttle              */
    double omega_no_load; /* no-load speed of the governor setting that
                             gives this point (the throttle), rad/s: high
                             idle at full throttle                         */
    int on_governor;   /* 1: on a governor line; 0: on the full-load curve */
    double fuel_rate;  /* fuel mass flow, kg/s                             */
    double fuel_volume_rate; /* m^3/s                                      */
    double width;      /* working width used, m; 0: none                   */
    double fuel_per_area; /* m^3 per m^2 worked (1e-7 of L/ha); NaN
                             without a width                              */
    double sfc_engine; /* kg per J of engine work                          */
    double sfc_drawbar; /* kg per J of drawbar work; NaN at zero pull      */
    int fuel_clamped;  /* 1 when the fuel map was left and clamped         */
    double residual_engine; /* (M_max(omega_e) - M_e) / M_e at full
                               throttle, (omega_e - set)/set at an imposed
                               engine speed, 0 at an imposed travel speed  */
    double residual_draft;  /* (D(v) - F_DP) / F_DP with an implement, 0
                               otherwise                                   */
    int solves;        /* equilibrium solves used                          */
} drawbar_field_point;

/*
 * The engine side of an operating point, without solving: the equilibrium
 * p (from drawbar_solve at the pull) put in a gear of ratio tau, at full
 * throttle or at the engine or travel speed of spec (spec->F_DP and
 * spec->implement are not used).  (2.9) gives M_e = M_tr / (tau eta_tr);
 * at full throttle omega_e = drawbar_engine_speed_at(M_e); then
 * v = omega_e / tau r_r (1 - s_r), the powers and the fuel.  Per-area
 * figures use spec->width.  Returns DRAWBAR_OK, DRAWBAR_ERANGE with
 * out->limit set, or DRAWBAR_EINVAL.
 */
DRAWBAR_API int drawbar_field_engine_point(const drawbar_tractor *t,
                               const drawbar_engine *e, double tau,
                               const drawbar_point *p,
                               const drawbar_field_spec *spec,
                               drawbar_field_point *out);

/*
 * The operating point in gear `gear` of g: tractor, soil, engine and (with
 * an implement) the speed-dependent draft meet at one point.  With a
 * fixed pull: one equilibrium solve, then drawbar_field_engine_point.
 * With an implement at full throttle or an imposed engine speed, the
 * travel speed is the root of
 *   r(v) = v_engine(D(v)) - v,
 * v_engine(F) the travel speed the engine gives in that gear at pull F (0
 * where it cannot pull F).  D rises with v and v_engine falls with F, so
 * r falls and the root is unique, bracketed by [0, v_engine(D(0))]; it is
 * found by the Illinois variant of regula falsi (warm-started solves) to
 * 1e-13 relative in v, then verified: |D(v) - F_DP| / F_DP below 1e-9 and
 * the engine residual below 1e-9.  When the bracket closes on a jump of
 * v_engine (the engine stalls, or the pull passes the traction limit on a
 * soil whose pull peaks before full slip) there is no operating point:
 * DRAWBAR_ERANGE with the limit.  At an imposed travel speed the draft is
 * D(v) directly.
 */
DRAWBAR_API int drawbar_field_solve(drawbar_solver *solver, const drawbar_tractor *t,
                        const drawbar_soil *soil_front,
                        const drawbar_soil *soil_rear, const drawbar_engine *e,
                        const drawbar_gearbox *g, int gear,
                        const drawbar_field_spec *spec,
                        drawbar_field_point *out);

/* What the best gear is best at. */
enum drawbar_best_gear {
    DRAWBAR_BEST_POWER = 0, /* largest drawbar power (within 0.1 % a tie,
                               won by the lower fuel per hour)            */
    DRAWBAR_BEST_FUEL = 1   /* least fuel per hectare (with a width), else
                               least fuel per kWh of drawbar work, and at
                               zero pull (no drawbar work) least fuel per
                               hour                                       */
};

/*
 * Every gear's operating point for the same job (out[g->ngears]) and the
 * best of the feasible ones by objective into *best (-1 when no gear can
 * do the job).  "Gear up and throttle back": at an imposed travel speed
 * the drawbar power is the same in every gear that can reach it, and the
 * higher gears do it at a lower engine speed and, where the engine's
 * specific consumption falls with speed, with less fuel per hectare.
 * Returns DRAWBAR_OK when some gear has a point, DRAWBAR_ERANGE when none
 * has, or a solver failure.
 */
DRAWBAR_API int drawbar_field_gears(drawbar_solver *solver, const drawbar_tractor *t,
                        const drawbar_soil *soil_front,
                        const drawbar_soil *soil_rear, const drawbar_engine *e,
                        const drawbar_gearbox *g,
                        const drawbar_field_spec *spec, int objective,
                        drawbar_field_point *out, int *best);

/*
 * The fuel of one advice option (doc/model.md sections 12, 13): the
 * tractor t as the option configures it (the ballasted tractor of
 * drawbar_ballast_move.tractor, the current one with K_M = K_M_opt, or the
 * tyre-pressure advice's best_tractor), with its engine e and gearbox g, at
 * the option's pull F_DP (N), in the gear with the least fuel per hectare:
 * drawbar_field_gears with DRAWBAR_BEST_FUEL, and *out is that gear's
 * point -- out->gear the gear (index into g), out->engine.v the travel
 * speed (m/s), out->fuel_volume_rate the fuel per hour (m^3/s),
 * out->fuel_per_area the fuel per hectare (m^3/m^2, 1e-7 of L/ha; =
 * fuel_volume_rate / (v width)), out->point the equilibrium (the option's
 * own eta_T and slips).  spec (NULL: full throttle, no width) gives the
 * throttle (mode, omega_e or an imposed travel speed v) and the working
 * width (m); its F_DP and implement are not used (the option is at the
 * fixed pull F_DP).  Without a width the gear is the least fuel per kWh of
 * drawbar work and fuel_per_area is NaN.
 * e == NULL or g == NULL (engine not known): no fuel, no error -- returns
 * DRAWBAR_OK with out->gear = -1 and the fuel figures NaN.  DRAWBAR_ERANGE
 * when no gear can do the job at this pull (out->gear = -1, out->status
 * DRAWBAR_ERANGE, out->limit DRAWBAR_LIMIT_TRACTION above the traction
 * limit, else DRAWBAR_LIMIT_STALL when some gear stalls, else the lowest
 * gear's limit); DRAWBAR_EINVAL for bad input,
 * DRAWBAR_ENOMEM, or a solver failure.  Every option of an advice at once:
 * drawbar_advice_fuel (after the tyre-pressure advice, whose result it
 * takes).
 */
DRAWBAR_API int drawbar_field_best_fuel(drawbar_solver *solver,
                                        const drawbar_tractor *t,
                                        const drawbar_soil *soil_front,
                                        const drawbar_soil *soil_rear,
                                        const drawbar_engine *e,
                                        const drawbar_gearbox *g, double F_DP,
                                        const drawbar_field_spec *spec,
                                        drawbar_field_point *out);

/*
 * Power flows in the driveline at a solved point (from (2.9)), per unit
 * of rear-axle speed so that they do not depend on the gear: the power
 * into the front axle is P_f = M_f omega_f = M_f (L+1)/K_W omega_r, into
 * the rear axle P_r = M_r omega_r, and P_f + P_r = M_tr omega_r leaves
 * the gearbox.  When one axle's power is negative (in the wind-up band the
 * rear axle skids, s_r < 0, and the ground drives it: M_r < 0), that power
 * flows back into the driveline and round through the other axle: the
 * circulating power is P_circ = max(0, -P_f, -P_r).
 */
typedef struct {
    double P_f;      /* front axle power / omega_r, N m (= W per rad/s)    */
    double P_r;      /* rear axle power / omega_r, N m                     */
    double P_tr;     /* gearbox output power / omega_r = M_tr, N m         */
    double P_circ;   /* circulating power / omega_r, N m (>= 0)            */
    double fraction; /* P_circ / P_tr, -: circulating power as a share of
                        the power the gearbox delivers (0 when none)      */
} drawbar_circulation;

DRAWBAR_API int drawbar_circulation_get(const drawbar_tractor *t, const drawbar_point *p,
                            drawbar_circulation *out);

/* ---- end of the tractor-at-work declarations ---------------------------- */

/* ---- design study (doc/model.md section 7): declarations below ---------- */

/*
 * The design study of doc/model.md section 7: a full-factorial sweep of
 * tractor parameters at constant pull (or each configuration at its own sweet
 * spot), the gradient of eta_T, eta_S, eta_M with respect to the scaled
 * parameters x* = (x - x_mid) / ((x_max - x_min) / 2) at every
 * configuration, its direction cosines (2.33)-(2.36), the reduced
 * regression model (3.1) and the optimal mass distribution (3.2).
 *
 * The sweep runs in parallel (OpenMP, one drawbar_solver per thread) and its
 * results do not depend on the number of threads: every configuration is
 * solved from the same deterministic guess (see drawbar_study_run), results
 * are stored by index and every reduction is done afterwards in index order.
 */

#define DRAWBAR_STUDY_MAX_PARAMS 8 /* varied parameters at most */
#define DRAWBAR_STUDY_MAX_LEVELS 1000

/* Efficiencies reported by the study, in this order everywhere. */
enum drawbar_efficiency {
    DRAWBAR_ETA_T = 0,
    DRAWBAR_ETA_S = 1,
    DRAWBAR_ETA_M = 2
};

/* How the study differentiates eta w.r.t. the parameters. */
enum drawbar_gradient_method {
    DRAWBAR_GRADIENT_IMPLICIT = 0, /* drawbar_gradient: no extra solves     */
    DRAWBAR_GRADIENT_CENTRAL = 1,  /* central differences of re-solved
                                      points at x* +- delta (doc/model.md 7) */
    DRAWBAR_GRADIENT_NONE = 2      /* no gradients                         */
};

/* One varied parameter: levels equally spaced values from min to max, both
 * end points included (MATLAB's linspace). */
typedef struct {
    char name[32];  /* a numeric tractor parameter (drawbar_tractor_params):
                       primary, alias or derived, e.g. "K_M", "K_W", "b_r" */
    double min;     /* first level, SI unit of the parameter              */
    double max;     /* last level, SI unit, > min                          */
    int levels;     /* 2 .. DRAWBAR_STUDY_MAX_LEVELS                        */
} drawbar_study_param;

/* Progress callback: done of total configurations finished.  Called only
 * from the thread that called drawbar_study_run. */
typedef void (*drawbar_progress_fn)(void *user, size_t done, size_t total);

/* What to study.  Fill with drawbar_study_default, then change fields. */
typedef struct {
    drawbar_tractor tractor;   /* base tractor: parameters not varied keep
                                  these values                             */
    drawbar_soil soil_front;   /* soil under the front tyres               */
    drawbar_soil soil_rear;    /* soil under the rear tyres                */
    double F_DP;               /* imposed drawbar pull, N (pull_sweet == 0) */
    int pull_sweet;            /* 1: each configuration at its own sweet
                                  spot (drawbar_sweet_spot) instead        */
    int nparams;               /* varied parameters, 1..MAX_PARAMS         */
    drawbar_study_param params[DRAWBAR_STUDY_MAX_PARAMS];
                               /* params[nparams-1] varies fastest         */
    enum drawbar_gradient_method gradient; /* how eta is differentiated   */
    double delta;              /* central-difference step in x*, default
                                  1e-4                                     */
    int threads;               /* OpenMP threads; 0: the OpenMP default    */
    drawbar_options options;   /* solver options                           */
    drawbar_progress_fn progress; /* may be NULL; drawbar_study_run calls it
                                  with done = 0 at the start, from thread 0
                                  after each unit of work (a solve and a
                                  gradient count one each) and with
                                  done = total at the end                  */
    void *progress_user;
} drawbar_study_spec;

/*
 * The thesis's study (doc/model.md section 7): tractor preset "standard", soil
 * "lete-sand" front and rear, F_DP = 27.5 kN, K_M 0.3-0.8, B 2.5-3.5 m,
 * K_W 0.7-1.0, L 0-0.07, h 0.3-0.7 m on 8 levels each (32768
 * configurations), implicit gradients, default solver options.
 */
DRAWBAR_API void drawbar_study_default(drawbar_study_spec *spec);

/* Check a spec: known, distinct, numeric parameter names (no two that set
 * the same primary, such as K_M and its alias front_axle_share: see
 * drawbar_tractor_param_primary), ranges inside the parameters' physical
 * ranges, level counts, pull, delta, soils, tractor.
 * DRAWBAR_EINVAL / DRAWBAR_EUNKNOWN with a report in *err (key, value,
 * "key: why"; err may be NULL). */
DRAWBAR_API int drawbar_study_check(const drawbar_study_spec *spec, drawbar_error *err);

/* Number of configurations of a spec (product of the level counts), 0 for
 * an invalid count. */
DRAWBAR_API size_t drawbar_study_size(const drawbar_study_spec *spec);

/* Value of parameter k at level j (0 <= j < levels): min + j (max-min) /
 * (levels-1), with the last level exactly max. */
DRAWBAR_API double drawbar_study_level(const drawbar_study_param *p, int j);

/* The tractor of configuration index (0 <= index < size): the base tractor
 * with the varied parameters set (primary and alias names first, then
 * derived names such as K_W, in spec order) and x[k] = their values (x may
 * be NULL).  DRAWBAR_EINVAL when a value cannot be set. */
DRAWBAR_API int drawbar_study_config(const drawbar_study_spec *spec, size_t index,
                         drawbar_tractor *t, double *x);

/* Results of a study: arrays of length n (configurations) owned by the
 * struct; free with drawbar_study_result_free. */
typedef struct {
    size_t n;              /* configurations                                */
    int nparams;           /* varied parameters (copy of spec->nparams)     */
    double *x;             /* x[i*nparams + k]: value of parameter k in
                              configuration i, SI                           */
    int *status;           /* drawbar_status of the operating point; a
                              configuration without an equilibrium is kept
                              with DRAWBAR_ENOEQUIL                         */
    drawbar_point *points; /* the operating point (meaningful when
                              status[i] == DRAWBAR_OK)                      */
    double *grad;          /* grad[(i*3 + e)*nparams + k] = d eta_e / d x*_k
                              (e: enum drawbar_efficiency), per unit of the
                              scaled parameter; NaN where not available;
                              NULL with DRAWBAR_GRADIENT_NONE               */
    int *grad_status;      /* status of the gradient of configuration i    */
    size_t n_ok;           /* configurations with status DRAWBAR_OK        */
    size_t n_grad_ok;      /* ... whose gradient is available too          */
    double max_residual;   /* largest |residual| over solved points, -     */
    double sweep_seconds;  /* wall time of the sweep, s                    */
    double gradient_seconds; /* wall time of the gradients, s              */
    unsigned long long solves; /* drawbar_solve calls made by the sweep    */
} drawbar_study_result;

/*
 * Run the sweep and the gradients.  The configurations are solved in
 * units (drawbar_study_unit): the first configuration of a unit cold, the
 * heads of its rows along the second-innermost parameter and then every
 * row along the innermost parameter each from the solution of its
 * predecessor (a configuration whose predecessor has no solution starts
 * cold), the unknowns extrapolated along the chain through up to three
 * predecessors.  This tree is fixed by the spec, so the
 * results are identical for any thread count.  With pull_sweet each configuration is at
 * its own sweet spot (cold).  Gradients are computed at every solved point.
 *
 * Returns DRAWBAR_OK when the study ran (individual configurations may
 * still have failed: see status[]), DRAWBAR_EINVAL for a bad spec (the
 * report of drawbar_study_check in *err, which may be NULL),
 * DRAWBAR_ENOMEM.  *res follows the ownership rule of the Conventions
 * (drawbar_study_result_init before its first use; what it holds is freed
 * first; empty on failure).
 */
DRAWBAR_API int drawbar_study_run(const drawbar_study_spec *spec, drawbar_study_result *res,
                      drawbar_error *err);

/*
 * The unit of work of a study: the configurations of one plane of the two
 * innermost varied parameters (one row for a single parameter).  The first
 * configuration of a unit is solved cold, the others warm-started along
 * the unit (see drawbar_study_run), so units are independent: threads and
 * processes may solve them in any order with identical results.  0 for an
 * invalid spec.
 */
DRAWBAR_API size_t drawbar_study_unit(const drawbar_study_spec *spec);

/* Caller-owned buffers for configurations first .. first+count-1 of a
 * study, indexed from first, laid out as in drawbar_study_result. */
typedef struct {
    double *x;             /* count * nparams                               */
    int *status;           /* count                                         */
    drawbar_point *points; /* count                                         */
    double *grad;          /* count * 3 * nparams; NULL with
                              DRAWBAR_GRADIENT_NONE                         */
    int *grad_status;      /* count; NULL with DRAWBAR_GRADIENT_NONE        */
} drawbar_study_block;

/*
 * Solve configurations [first, first + count) of the study (and their
 * gradients) into *out, in parallel with spec->threads; no progress calls.
 * Every configuration gets the same result as in drawbar_study_run, for
 * any range (a unit that the range covers in part is solved whole into
 * scratch memory).  *solves (may be NULL): drawbar_solve calls made.
 * DRAWBAR_EINVAL for a bad spec or range, DRAWBAR_ENOMEM.
 */
DRAWBAR_API int drawbar_study_range(const drawbar_study_spec *spec, size_t first,
                                    size_t count, const drawbar_study_block *out,
                                    unsigned long long *solves,
                                    drawbar_error *err);

/* Free the arrays of a result and zero it; accepts NULL. */
DRAWBAR_API void drawbar_study_result_free(drawbar_study_result *res);

/* Zero a result (no arrays held): before its first use. */
DRAWBAR_API void drawbar_study_result_init(drawbar_study_result *res);

/* Summary of the direction cosines of one parameter for one efficiency. */
typedef struct {
    double cos_min, cos_median, cos_max; /* over the configurations, -     */
    double influence;  /* median of |cos| over the configurations, -       */
    int rank;          /* 1 = most influential parameter for this
                          efficiency (by influence, ties by spec order)    */
} drawbar_cosine_summary;

/*
 * Direction cosines (2.36) cos_k = (d eta/d x*_k) / |grad eta| at every
 * configuration with a gradient, summarised per efficiency e and parameter
 * k into out[e*nparams + k] (3*nparams entries).  The median of an even
 * count is the mean of the two middle values.  A zero gradient contributes
 * no cosines.  DRAWBAR_EINVAL when no gradient is available,
 * DRAWBAR_ENOMEM.
 */
DRAWBAR_API int drawbar_study_cosines(const drawbar_study_result *res,
                          drawbar_cosine_summary *out);

/* Number of coefficients of the reduced regression model (3.1). */
#define DRAWBAR_REGRESSION_TERMS 9

/*
 * The terms of (3.1) with regressors A, B, C in place of K_M, L, K_W:
 *   1, A, B, C, A^2, B^2, A*C, A*B, C*B
 * into term[0..8].  eta = sum a[j] term[j].
 */
DRAWBAR_API void drawbar_regression_terms(double A, double B, double C, double *term);

/* eta of the fitted surface at (A, B, C). */
DRAWBAR_API double drawbar_regression_eval(const double *a, double A, double B, double C);

/*
 * Least-squares fit of (3.1) (LAPACKE dgels, a QR factorisation: no normal
 * equations) over the n points A[i], B[i], C[i] -> y[i] whose use[i] != 0
 * (use may be NULL: all).  a[0..8] receive the coefficients, *R2 the
 * coefficient of determination 1 - SS_res / SS_tot.  DRAWBAR_EINVAL when
 * fewer than 9 points are used or the regressors do not vary enough for
 * the nine terms to be independent (rank deficient), DRAWBAR_ENOMEM.
 */
DRAWBAR_API int drawbar_regression_fit(size_t n, const double *A, const double *B,
                           const double *C, const double *y,
                           const int *use, double *a, double *R2);

/* (3.2) generalised: the A that makes d eta/dA = 0 on the surface a at
 * (B, C): (-a[1] - a[6] C - a[7] B) / (2 a[4]); NaN when a[4] == 0. */
DRAWBAR_API double drawbar_regression_opt(const double *a, double B, double C);

/*
 * Maximise eta_T over one tractor parameter name (e.g. "K_M") in [lo, hi]
 * on the full model, the other parameters as in *t, at the pull F_DP (N)
 * or, when pull_sweet, each trial tractor at its own sweet spot.  A scan of
 * 41 warm-started points brackets the best one, golden-section search then
 * refines it to 1e-9 in the parameter.  Points without an equilibrium
 * count as eta_T = -inf.  *x_opt gets the maximiser, *best the operating
 * point there (may be NULL).  DRAWBAR_ENOEQUIL when no point of the scan
 * has an equilibrium, DRAWBAR_EINVAL for a bad name or interval.
 */
DRAWBAR_API int drawbar_maximise_eta(drawbar_solver *solver, const drawbar_tractor *t,
                         const drawbar_soil *soil_front,
                         const drawbar_soil *soil_rear, double F_DP,
                         int pull_sweet, const char *name, double lo,
                         double hi, double *x_opt, drawbar_point *best);

/*
 * drawbar_maximise_eta on a grid, in parallel (threads as in
 * drawbar_study_spec): for every pair (v1[i], v2[j]) of the parameters p1
 * and p2 set on *t, the maximiser of eta_T over name in [lo, hi].  Results
 * by index i*n2 + j: x_opt, eta_opt (the eta_T there) and status; identical
 * for any thread count.
 */
DRAWBAR_API int drawbar_maximise_eta_grid(const drawbar_tractor *t,
                              const drawbar_soil *soil_front,
                              const drawbar_soil *soil_rear, double F_DP,
                              int pull_sweet, const char *name, double lo,
                              double hi, const char *p1, const double *v1,
                              size_t n1, const char *p2, const double *v2,
                              size_t n2, int threads,
                              const drawbar_options *opts, double *x_opt,
                              double *eta_opt, int *status);

/* ------------------------------------------------------------------------ */
/* Ballast advice                                                           */
/* ------------------------------------------------------------------------ */

#define DRAWBAR_TYRE_TABLE_MAX 16 /* rows of a load/inflation table at most */

/* Load/inflation table of one axle's tyres (from the tyre maker's data
 * book).  npoints == 0: none. */
typedef struct {
    int npoints;                              /* 0, or 2..MAX              */
    double pressure[DRAWBAR_TYRE_TABLE_MAX];  /* inflation pressure, Pa,
                                                 strictly increasing, > 0 */
    double load[DRAWBAR_TYRE_TABLE_MAX];      /* load capacity of ONE tyre
                                                 at that pressure, N,
                                                 increasing, > 0          */
} drawbar_tyre_load_table;

/* A limit on the subsoil stress of the advice (doc/model.md section 16):
 * the vertical stress at depth z below the centre of one wheel at its
 * static load (Keller's contact, Soehne's propagation with factor v,
 * drawbar_axle_subsoil_stress).  sigma_max == 0: no limit (the stresses
 * are still reported). */
typedef struct {
    double sigma_max; /* limit, Pa (e.g. the precompression stress); 0: none */
    double z;         /* depth, m; default 0.5                               */
    double v;         /* concentration factor, (1, 20]; default 4.5          */
} drawbar_stress_limit;

/* z = 0.5 m, v = 4.5, no limit. */
DRAWBAR_API void drawbar_stress_limit_default(drawbar_stress_limit *l);

/* Where ballast can go and the limits on it. */
typedef struct {
    double front_arm;       /* front weight carrier: horizontal distance
                               ahead of the front axle, m; default 1.0     */
    double rear_arm;        /* rear ballast: horizontal distance behind the
                               rear axle, m; default 0 (wheel weights)     */
    double max_mass;        /* cap on the total static mass, kg; 0: none   */
    double min_front_share; /* smallest front-axle share of the static
                               weight for steering, 1 - K_M; default 0.20  */
    double K_M_lo;          /* search interval of the optimum K_M, -;      */
    double K_M_hi;          /* default 0.05 .. 0.95 (and K_M <= 1 - min
                               front share)                                */
    drawbar_stress_limit stress; /* subsoil stress reported per option and,
                               when stress.sigma_max > 0, a cap on the
                               ballast (limited = 3)                       */
    drawbar_tyre_load_table tyre_table[2]; /* the tyres' load/inflation
                               tables (front, rear; npoints 0: none), for
                               the recommended pressure of the stress      */
} drawbar_ballast_options;

DRAWBAR_API void drawbar_ballast_options_default(drawbar_ballast_options *o);

/* One way of ballasting (front carrier or rear). */
typedef struct {
    int useful;        /* 1 when ballast here moves K_M towards the optimum */
    int limited;       /* 0: reaches the optimum; 1: capped by max_mass;
                          2: capped by min_front_share; 3: capped by the
                          subsoil stress limit (opts->stress.sigma_max);
                          4: capped where the ballasted tractor last has
                          an equilibrium at the pull (heavier: none at any
                          split; to 1 kg)                                 */
    double mass;       /* ballast to add, kg (0 when not useful)           */
    drawbar_tractor tractor; /* the ballasted tractor (W and K_M changed)  */
    double K_M_target; /* optimum K_M of the ballasted tractor (its W), -  */
    int status;        /* status of point                                  */
    drawbar_point point; /* operating point of the ballasted tractor       */
    /* The mass in the allowed range (0 .. the caps) that maximises eta_T
     * along this path, whatever the split: heavier is not always better at
     * a given pull (motion losses grow with W). */
    double best_mass;  /* kg                                               */
    drawbar_tractor best_tractor; /* the tractor ballasted with best_mass   */
    int best_status;
    drawbar_point best_point;
    double sigma[2];   /* subsoil stress below one front (0) and one rear
                          (1) wheel of tractor, Pa (NAN: not computable)  */
    double best_sigma[2]; /* the same for best_tractor                     */
    int within_limit;  /* 1: no limit, or sigma[] within it; 0: even no
                          ballast on this side keeps within the limit      */
    double unconstrained_mass; /* the advice without the stress limit, kg
                          (= mass unless limited == 3)                     */
} drawbar_ballast_move;

typedef struct {
    int current_status;     /* status of the current tractor's point       */
    drawbar_point current;  /* at the current split                        */
    double K_M_opt;         /* optimum static split at the current W, -    */
    int optimum_status;
    drawbar_point optimum;  /* operating point at K_M_opt, current W       */
    drawbar_ballast_move front; /* ballast on the front weight carrier     */
    drawbar_ballast_move rear;  /* ballast at the rear                     */
    double current_sigma[2]; /* subsoil stress per wheel, current tractor, Pa */
    double optimum_sigma[2]; /* the same at K_M_opt, current mass, Pa       */
} drawbar_ballast_result;

/*
 * The farmer's question: how much ballast, where, for the best eta_T at the
 * pull F_DP (N, held in newtons while ballast is added).  Adding a mass m
 * at a distance d ahead of the front axle (front: d = front_arm) or behind
 * the rear axle (rear: d = -(B + rear_arm) measured forward from the front
 * axle) gives W' = W + m g and K_M' = (K_M B W - d m g) / (B W').  Since the
 * optimum split depends on W too, the ballast mass is the root of
 * K_M'(m) = K_M_opt(W'(m)), each K_M_opt a drawbar_maximise_eta over K_M.
 * When that mass exceeds a cap (max_mass, or min_front_share for rear
 * ballast), the advice is the best reachable split: all the mass the cap
 * allows (limited says which cap).  best_mass is, in addition, the mass in
 * the allowed range that maximises eta_T along the path.  DRAWBAR_ENOEQUIL
 * when no split has an equilibrium at F_DP, DRAWBAR_EINVAL for bad input.
 */
DRAWBAR_API int drawbar_ballast_advice(drawbar_solver *solver, const drawbar_tractor *t,
                           const drawbar_soil *soil_front,
                           const drawbar_soil *soil_rear, double F_DP,
                           const drawbar_ballast_options *opts,
                           drawbar_ballast_result *out);

/* ------------------------------------------------------------------------ */
/* Tyre inflation pressure advice (the flexible tyre)                        */
/* ------------------------------------------------------------------------ */

/*
 * Which inflation pressure of each axle's tyres gives the best eta_T at a
 * working pull, within the range the tyres allow for their load.  The
 * effect of the pressure is that of the flexible tyre (drawbar_tractor
 * tyre_pressure_front/rear, src/tyre_flexible.c): a contact bounded by
 * the tyre's construction and an equivalent rigid wheel with flexing
 * losses, relative to the operating pressure, where it is the thesis's
 * rigid wheel.  The current pressure (p_current, the comparison's
 * baseline) is tyre_pressure if given, else operating_pressure.  Only the
 * Wong-Reece wheel model has a flexible tyre.
 *
 * The allowed range for an axle comes from a load/inflation table of its
 * tyres when one is given: the least pressure whose load capacity (linear
 * between the rows) carries the static wheel load, up to the table's
 * largest pressure.  Without a table it follows from the scaling of the
 * ETRTO load/inflation tables, load capacity proportional to p^0.8, i.e.
 *     p_min = p_ref (V_0 / L_ref)^1.25,       p_max = max_pressure,
 * (the form the tyre standards use for loads below the rated one; the
 * models are reviewed by J. W. Daws, "Inflation pressures at
 * less-than-maximum tire loads", Tire Society meeting, 2009), with the
 * ASSUMPTION that the tyres carry L_ref = capacity_reserve x the static
 * wheel load of the tractor as given at the reference pressure p_ref: a
 * tyre's load index is not part of drawbar_tractor.  With the defaults
 * (p_ref = 1.6 bar, the reference pressure of agricultural radial tractor
 * tyres; reserve 1.5; max 2.4 bar) the least pressure at the tractor's own
 * static load is 0.96 bar, as the 1.0 and 1.2 bar of the thesis's tests
 * (Tables 2.4, 2.5).  These are approximations: the tyre maker's table,
 * when given, takes precedence, and so does its maximum pressure.
 */

/* (DRAWBAR_TYRE_TABLE_MAX and drawbar_tyre_load_table: with the ballast
 * options above.) */

/* How the range is found and swept.  Fill with
 * drawbar_tyre_pressure_options_default, then change fields. */
typedef struct {
    drawbar_tyre_load_table table[2]; /* front (0), rear (1); none by
                                         default                         */
    double reference_pressure; /* p_ref of the rule, Pa; default 1.6e5    */
    double max_pressure;       /* p_max of the rule, Pa; default 2.4e5    */
    double capacity_reserve;   /* L_ref / static wheel load of the tractor
                                  as given, -, >= 1; default 1.5          */
    int npoints;               /* sweep points per axle over its range,
                                  3..201; default 21                      */
    drawbar_stress_limit stress; /* subsoil stress per axle; when
                                  stress.sigma_max > 0 the advised
                                  pressures are the best eta_T among those
                                  whose stress is within it               */
} drawbar_tyre_pressure_options;

DRAWBAR_API void drawbar_tyre_pressure_options_default(drawbar_tyre_pressure_options *o);

/* The advice for one axle. */
typedef struct {
    double V0;          /* static load of one wheel, N                     */
    double p_min;       /* allowed inflation pressure range for V0, Pa     */
    double p_max;
    int from_table;     /* 1: the range is from the load/inflation table;
                           0: from the rule                               */
    double p_current;   /* tyre or else operating pressure, Pa (0: none) */
    double p_best;      /* recommended pressure, Pa, in [p_min, p_max]     */
    double p_gcr;       /* Bekker's critical ground pressure (1.50) of the
                           rigid wheel on this axle's soil, Pa; the tyre
                           deflects when p_best + p_c < p_gcr             */
    int flexible;       /* 1 when the tyre deflects at p_best              */
    int alone_status;   /* status of alone                                 */
    drawbar_point alone; /* p_best on this axle, the other axle at its
                            current pressure: this axle's own effect       */
    double sigma_current; /* subsoil stress below one wheel at p_current
                             (Pa; NAN for a rigid wheel)                   */
    double sigma_best;    /* the same at p_best, Pa                        */
    double sigma_unconstrained; /* at the best pressure without the limit */
    double p_unconstrained; /* the best pressure without the stress limit,
                             Pa (= p_best when the limit does not bind)    */
} drawbar_tyre_pressure_axle;

typedef struct {
    drawbar_tyre_pressure_axle axle[2]; /* front (0), rear (1)             */
    int current_status;       /* status of current                         */
    drawbar_point current;    /* at the tractor's own pressures            */
    drawbar_point best;       /* at the recommended pressures (both axles) */
    drawbar_tractor best_tractor; /* the tractor with them                 */
    int solves;               /* equilibrium solves used                   */
    int within_limit;         /* 1: no limit, or best within it; 0: no
                                 allowed pressure keeps the stress within
                                 opts->stress.sigma_max (best is then the
                                 unconstrained optimum)                    */
    int limit_binds;          /* 1: the limit moved the advice             */
    drawbar_point unconstrained; /* eta_T optimum without the limit        */
} drawbar_tyre_pressure_result;

/*
 * The allowed inflation pressure range of one axle's tyres (axle 0 front,
 * 1 rear) for the static wheel load of *t, by the table of opts or the
 * rule above (opts == NULL: the defaults).  ref (may be NULL, else a
 * tractor with the same tyres) is the tractor as given whose static loads
 * fix L_ref of the rule: the range of a ballasted tractor is then found
 * for its heavier load on the same tyres; NULL: t itself.
 * DRAWBAR_EINVAL for bad input, DRAWBAR_ERANGE when the tyre cannot carry
 * the load within its table (or p_min > p_max by the rule): *p_min and
 * *p_max are then still set to what was found.
 */
DRAWBAR_API int drawbar_tyre_pressure_range(const drawbar_tractor *t,
                                const drawbar_tractor *ref, int axle,
                                const drawbar_tyre_pressure_options *opts,
                                double *p_min, double *p_max,
                                int *from_table);

/*
 * Recommend the inflation pressure of each axle at the working pull F_DP
 * (N): eta_T on a grid of npoints x npoints pressures over the two
 * allowed ranges (each point a drawbar_solve of the flexible tyre), then
 * each axle refined in turn by golden-section search to 1e-4 of its range
 * around the best grid point; points without an equilibrium count as
 * eta_T = -inf, and among equal eta_T the lower pressure is kept.  The
 * carcass stiffness p_c of the tractor is kept.  out->best is the point
 * at the recommended pressures, never worse than any point of the grid.
 * DRAWBAR_EINVAL for bad input or a wheel model other than Wong-Reece,
 * DRAWBAR_ERANGE when an axle's tyres cannot carry their load,
 * DRAWBAR_ENOEQUIL when no pressure pair has an equilibrium at F_DP
 * (then out->current holds the current point's status).
 */
DRAWBAR_API int drawbar_tyre_pressure_advice(drawbar_solver *solver,
                                 const drawbar_tractor *t,
                                 const drawbar_soil *soil_front,
                                 const drawbar_soil *soil_rear, double F_DP,
                                 const drawbar_tyre_pressure_options *opts,
                                 drawbar_tyre_pressure_result *out);

/* ------------------------------------------------------------------------ */
/* The fuel of each advice option                                            */
/* ------------------------------------------------------------------------ */

/* The options of the ballast and tyre-pressure advice, in their order. */
enum drawbar_advice_option_kind {
    DRAWBAR_OPTION_CURRENT = 0,      /* the tractor as given                */
    DRAWBAR_OPTION_OPTIMUM = 1,      /* K_M = K_M_opt, the same mass        */
    DRAWBAR_OPTION_FRONT = 2,        /* the useful front ballast move       */
    DRAWBAR_OPTION_REAR = 3,         /* the useful rear ballast move        */
    DRAWBAR_OPTION_PRESSURE = 4,     /* the advised tyre pressures          */
    DRAWBAR_OPTION_UNCONSTRAINED = 5 /* the traction optimum's pressures,
                                        when the stress limit binds        */
};
#define DRAWBAR_OPTIONS 6

/* Which tractor advice option `option` (enum drawbar_advice_option_kind)
 * is, for the tractor t as given, its ballast advice b and tyre-pressure
 * advice pr (either may be NULL: no such options), into *out: 1 when the
 * advice has the option, else 0 (*out untouched; also for NULL t or out or
 * an unknown option).  *ballasted (may be NULL) is 1 for a ballast move,
 * whose subsoil stress takes t as its reference (drawbar_axle_subsoil_stress). */
DRAWBAR_API int drawbar_advice_option(const drawbar_tractor *t,
                                      const drawbar_ballast_result *b,
                                      const drawbar_tyre_pressure_result *pr,
                                      int option, drawbar_tractor *out,
                                      int *ballasted);

/* One option of the ballast and tyre-pressure advice and its fuel. */
typedef struct {
    int computed;      /* 1: the option is in the advice and fuel holds its
                          drawbar_field_best_fuel; 0: not an option here
                          (tractor cleared, fuel.gear = -1, figures NaN)   */
    int status;        /* drawbar_field_best_fuel's status: DRAWBAR_OK, or
                          DRAWBAR_ERANGE when no gear can do the job
                          (fuel.limit says why)                            */
    drawbar_tractor tractor; /* the tractor as the option configures it   */
    drawbar_field_point fuel; /* its point in the gear with the least fuel
                          per hectare (gear -1: none, or no engine)        */
} drawbar_advice_fuel_option;

typedef struct {
    drawbar_advice_fuel_option current;  /* the tractor as given          */
    drawbar_advice_fuel_option optimum;  /* K_M = K_M_opt, the same mass  */
    drawbar_advice_fuel_option move[2];  /* front (0), rear (1) ballast:
                                            drawbar_ballast_move.tractor,
                                            when the move is useful       */
    drawbar_advice_fuel_option pressure; /* the advised tyre pressures:
                                            best_tractor                  */
    drawbar_advice_fuel_option unconstrained; /* the traction optimum's
                                            pressures (p_unconstrained),
                                            when the stress limit binds   */
} drawbar_advice_fuel_result;

/*
 * The fuel of every option of the ballast and tyre-pressure advice
 * (doc/model.md section 13), each drawbar_field_best_fuel of the option's
 * tractor with the engine e and gearbox g at the advice's pull F_DP (N)
 * with spec, in this order: out->current the tractor t as given; with
 * ballast (the drawbar_ballast_advice of t at F_DP; may be NULL: no
 * ballast options) out->optimum t at K_M = ballast->K_M_opt and
 * out->move[k] the ballasted tractor of ballast->front / rear when that
 * move is useful; with pressure (the drawbar_tyre_pressure_advice of t at
 * F_DP; may be NULL) out->pressure its best_tractor and, when
 * pressure->limit_binds, out->unconstrained t at the tyre pressures
 * axle[k].p_unconstrained.  An option the advice does not have is left
 * with computed = 0.  e == NULL or g == NULL: no fuel (each option
 * computed with fuel.gear = -1), as drawbar_field_best_fuel.  An option
 * no gear can carry is no error (its status DRAWBAR_ERANGE).  Returns
 * DRAWBAR_OK, DRAWBAR_EINVAL for bad input, or the first option's failure
 * (the solver's error names the option).
 */
DRAWBAR_API int drawbar_advice_fuel(drawbar_solver *solver, const drawbar_tractor *t,
                        const drawbar_soil *soil_front, const drawbar_soil *soil_rear,
                        const drawbar_engine *e, const drawbar_gearbox *g, double F_DP,
                        const drawbar_field_spec *spec, const drawbar_ballast_result *ballast,
                        const drawbar_tyre_pressure_result *pressure,
                        drawbar_advice_fuel_result *out);

/* ------------------------------------------------------------------------ */
/* Threads                                                                   */
/* ------------------------------------------------------------------------ */

/* The most threads a parallel loop of drawbar starts. */
#define DRAWBAR_MAX_THREADS 256

/* Threads for a parallel loop over work_items items: requested when > 0,
 * else OpenMP's default (OMP_NUM_THREADS, or one per processor); never more
 * than DRAWBAR_MAX_THREADS or work_items, at least 1 (always 1 in a build
 * without OpenMP).  Every parallel loop of drawbar takes its count here. */
DRAWBAR_API int drawbar_thread_count(int requested, size_t work_items);

/* ------------------------------------------------------------------------ */
/* Initialisers of the other structs                                        */
/* ------------------------------------------------------------------------ */

/* Each zeroes its struct (statuses DRAWBAR_OK, enums their 0 value, no
 * pointers held) and accepts NULL.  The input structs: initialise, then set
 * the fields you need.  The result structs: the calls fill them completely
 * on success; initialising them keeps a result read after a failure
 * defined. */
DRAWBAR_API void drawbar_field_spec_init(drawbar_field_spec *spec);
DRAWBAR_API void drawbar_point_init(drawbar_point *p);
DRAWBAR_API void drawbar_wheel_init(drawbar_wheel *w);
DRAWBAR_API void drawbar_engine_point_init(drawbar_engine_point *p);
DRAWBAR_API void drawbar_curve_info_init(drawbar_curve_info *info);
DRAWBAR_API void drawbar_flexible_tyre_init(drawbar_flexible_tyre *f);
DRAWBAR_API void drawbar_field_point_init(drawbar_field_point *p);
DRAWBAR_API void drawbar_circulation_init(drawbar_circulation *c);
DRAWBAR_API void drawbar_cosine_summary_init(drawbar_cosine_summary *c);
DRAWBAR_API void drawbar_ballast_result_init(drawbar_ballast_result *r);
DRAWBAR_API void drawbar_tyre_pressure_result_init(drawbar_tyre_pressure_result *r);

/* ------------------------------------------------------------------------ */
/* Study analyses: what the design study derives from a sweep               */
/* (MODEL.md section 7); nothing prints, results in caller-owned structs.   */
/* ------------------------------------------------------------------------ */

/* Index of the varied parameter called name in spec->params, or -1 when
 * spec does not vary it. */
DRAWBAR_API int drawbar_study_param_index(const drawbar_study_spec *spec,
                                          const char *name);

/* The thesis's range of a study parameter (the one drawbar_study_default
 * gives it: K_M, B, K_W, L, h), SI units of the parameter, into *min <
 * *max.  DRAWBAR_EUNKNOWN for a parameter without a default range,
 * DRAWBAR_EINVAL for NULL arguments. */
DRAWBAR_API int drawbar_study_default_range(const char *name, double *min,
                                            double *max);

/* levels (>= 2) values equally spaced from p->min to p->max, both included
 * (drawbar_study_level with p->levels replaced by levels), SI, into
 * v[0..levels-1].  DRAWBAR_EINVAL for levels < 2 or NULL arguments. */
DRAWBAR_API int drawbar_study_linspace(const drawbar_study_param *p,
                                       int levels, double *v);

/* The data, masks and fits of the reduced regression model (3.1) over a
 * study's configurations, for the three regressors A, B, C.  Arrays of
 * length n owned by the struct: free with drawbar_study_regression_free. */
typedef struct {
    int k[3];          /* indices of A, B, C in the spec's params           */
    size_t n;          /* configurations                                    */
    double *x[3];      /* x[j][i]: regressor j of configuration i, SI       */
    double *eta[3];    /* eta[e][i]: efficiency e (enum drawbar_efficiency)
                          of configuration i, - (meaningless where unused)  */
    int *use[3];       /* use[e][i] != 0: configuration i enters the fit of
                          efficiency e: it is solved, and for eta_S its slip
                          efficiency is defined (K_P_defined)               */
    double *fit[3];    /* fit[e][i]: the fitted surface of e at i, -         */
    double a[3][DRAWBAR_REGRESSION_TERMS]; /* coefficients a1..a9 of e     */
    double R2[3];      /* coefficient of determination of e; NaN unfitted   */
    int fitted;        /* 1 when all three fits succeeded                   */
} drawbar_study_regression;

/*
 * Fill *reg from the result of drawbar_study_run with regressors k[0..2]
 * (indices of varied parameters, as drawbar_study_param_index gives) and
 * fit (3.1) to eta_T, eta_S, eta_M in this order (drawbar_regression_fit).
 * Returns DRAWBAR_OK, DRAWBAR_ENOMEM (nothing kept), or the status of the
 * first failing fit (DRAWBAR_EINVAL: the regressors do not vary enough);
 * then the data and masks are kept and reg->fitted is 0.  Free *reg with
 * drawbar_study_regression_free in every case.
 */
DRAWBAR_API int drawbar_study_regress(const drawbar_study_result *res,
                                      const int k[3],
                                      drawbar_study_regression *reg);

/* Free the arrays of *reg and zero it; accepts NULL. */
DRAWBAR_API void drawbar_study_regression_free(drawbar_study_regression *reg);

/* The optimum of regressor A over a grid of C and B: the full model's
 * maximiser of eta_T against (3.2).  Arrays owned by the struct: free with
 * drawbar_study_optimum_free. */
typedef struct {
    size_t nc, nb;         /* levels of C and of B                         */
    double *C, *B;         /* C[i] (nc values), B[j] (nb values), SI         */
    double *x_model;       /* [i*nb + j]: maximiser of eta_T over A on the
                              full model at C[i], B[j], SI; NaN on failure  */
    double *eta_model;     /* [i*nb + j]: eta_T there, -; NaN on failure    */
    int *status;           /* [i*nb + j]: drawbar_status of the optimum     */
    double *x_regression;  /* [i*nb + j]: drawbar_regression_opt of the
                              eta_T surface at (B[j], C[i]), SI            */
} drawbar_study_optimum;

/*
 * The optimum of A = spec->params[k[0]] over its study range on the full
 * model (drawbar_maximise_eta_grid, in parallel with spec->threads) at
 * every pair of levels of C = params[k[2]] and B = params[k[1]] (levels of
 * each, 0: their study levels), with a the eta_T coefficients of (3.1)
 * for the regression's optimum.  Returns DRAWBAR_OK, DRAWBAR_ENOMEM,
 * DRAWBAR_EINVAL, or the status of drawbar_maximise_eta_grid.  Free *opt
 * with drawbar_study_optimum_free in every case.
 */
DRAWBAR_API int drawbar_study_optimum_grid(const drawbar_study_spec *spec,
                                           const int k[3], const double *a,
                                           int levels,
                                           drawbar_study_optimum *opt);

/* Free the arrays of *opt and zero it; accepts NULL. */
DRAWBAR_API void drawbar_study_optimum_free(drawbar_study_optimum *opt);

/*
 * drawbar_study_optimum_grid in three steps, so that the full model's
 * optimum (the costly part, independent of the regression) can be solved
 * elsewhere, e.g. on another MPI rank while the regression is still being
 * accumulated: _prepare allocates *opt and fills C and B (the arguments
 * as drawbar_study_optimum_grid's; x_model, eta_model, x_regression NaN,
 * status DRAWBAR_EINVAL); _solve fills x_model, eta_model and status (its
 * return value as drawbar_study_optimum_grid's); _fit fills x_regression
 * from the eta_T coefficients a of (3.1).  DRAWBAR_OK, DRAWBAR_ENOMEM or
 * DRAWBAR_EINVAL (no prepared *opt).  Free *opt with
 * drawbar_study_optimum_free in every case.
 */
DRAWBAR_API int drawbar_study_optimum_prepare(const drawbar_study_spec *spec,
                                              const int k[3], int levels,
                                              drawbar_study_optimum *opt);
DRAWBAR_API int drawbar_study_optimum_solve(const drawbar_study_spec *spec,
                                            const int k[3],
                                            drawbar_study_optimum *opt);
DRAWBAR_API int drawbar_study_optimum_fit(drawbar_study_optimum *opt,
                                          const double *a);

/* The thesis's two tractor layouts of MODEL.md section 7. */
#define DRAWBAR_STUDY_LAYOUTS 2

/* The optimum of A at one tractor layout. */
typedef struct {
    const char *name;    /* "isodiametric, no lead", "row-crop layout"     */
    double C, B;         /* the layout's K_W and L, -                      */
    double x_regression; /* (3.2): drawbar_regression_opt at (B, C), SI    */
    double x_model;      /* the full model's maximiser of eta_T, SI; NaN
                            when status != DRAWBAR_OK                      */
    double eta_model;    /* eta_T there, -                                 */
    int status;          /* drawbar_status of the full model's optimum     */
} drawbar_study_layout;

/*
 * The optimum of A = spec->params[k[0]] at the two layouts of the thesis:
 * isodiametric without lead (K_W = 1, L = 0) and row-crop (K_W = 0.7,
 * L = 0.03), on the regression a (eta_T coefficients of (3.1)) and on the
 * full model.  The regressors B and C must be L and K_W (DRAWBAR_EINVAL
 * otherwise).  Returns DRAWBAR_OK when both were attempted; each layout's
 * status says whether its full-model optimum was found.
 */
DRAWBAR_API int drawbar_study_layouts(const drawbar_study_spec *spec,
                                      const int k[3], const double *a,
                                      drawbar_study_layout out[DRAWBAR_STUDY_LAYOUTS]);

/* Counts and efficiency ranges of a study's configurations. */
typedef struct {
    size_t n_ok;        /* solved (status DRAWBAR_OK)                       */
    size_t n_noequil;   /* without an equilibrium (DRAWBAR_ENOEQUIL)        */
    size_t n_failed;    /* any other status                                 */
    double eta_min[3];  /* smallest eta_e over the solved configurations,
                           eta_S only where defined; +inf when none, -      */
    double eta_max[3];  /* largest, -inf when none, -                       */
} drawbar_study_stats;

/* Summarise a study's result into *s (n_ok + n_noequil + n_failed ==
 * res->n). */
DRAWBAR_API void drawbar_study_summarise(const drawbar_study_result *res,
                                         drawbar_study_stats *s);

/* ---- streamed studies (study_stream.c) ---------------------------------- */

/* The fixed blocks of a streamed study: block b holds configurations
 * b * DRAWBAR_STUDY_BLOCK .. (b + 1) * DRAWBAR_STUDY_BLOCK - 1 (the last
 * fewer).  Every reduction over all configurations is made block by block
 * in this order, so its bits do not depend on who computed which block. */
#define DRAWBAR_STUDY_BLOCK 4096
#define DRAWBAR_STUDY_QR_COLS (DRAWBAR_REGRESSION_TERMS + 1)

/* What the study's reductions need from one block (plain data: may be
 * copied between processes as bytes). */
typedef struct {
    size_t first, count;     /* the block's configurations                */
    size_t n_ok, n_noequil, n_failed, n_grad_ok;
    double max_residual;     /* largest |residual| of its solved points   */
    double eta_min[3], eta_max[3]; /* as drawbar_study_stats              */
    int have_regression;     /* R below is filled                          */
    int qr_rows[3];          /* rows of R[e]                               */
    double R[3][DRAWBAR_STUDY_QR_COLS * DRAWBAR_STUDY_QR_COLS];
                             /* R factor of [terms of (3.1), eta_e] of the
                                block's fitted rows, column-major          */
} drawbar_study_digest;

/*
 * The digest of block [first, first + count) of a study (first a multiple
 * of DRAWBAR_STUDY_BLOCK, count the block's size) computed into blk by
 * drawbar_study_range, with regressors k[0..2] (NULL: no regression), and,
 * when cos is not NULL and the block has gradients, its direction cosines
 * cos[(e*nparams + q)*count + i] (NaN where a configuration has none).
 * DRAWBAR_OK, DRAWBAR_EINVAL (bad block or regressors), DRAWBAR_ENOMEM.
 */
DRAWBAR_API int drawbar_study_digest_block(const drawbar_study_spec *spec,
                                           const int *k, size_t first,
                                           size_t count,
                                           const drawbar_study_block *blk,
                                           drawbar_study_digest *d, double *cos);

/* Everything a streamed study derives from all its configurations. */
typedef struct {
    size_t n, n_ok, n_grad_ok;
    double max_residual;
    drawbar_study_stats stats;
    int have_cosines;      /* cosines[] filled (gradients were available)  */
    drawbar_cosine_summary cosines[3 * DRAWBAR_STUDY_MAX_PARAMS];
                           /* as drawbar_study_cosines                      */
    int fitted;            /* a[] and R2[] filled                           */
    int regression_status; /* DRAWBAR_OK, or why the regression failed      */
    double a[3][DRAWBAR_REGRESSION_TERMS]; /* as drawbar_study_regress      */
    double R2[3];
} drawbar_study_summary;

/* A streamed study's accumulator (opaque): memory independent of the
 * number of configurations (the direction cosines go to a temporary file,
 * tmpfile, removed when the stream is closed). */
typedef struct drawbar_study_stream drawbar_study_stream;

/* Open a stream for spec with regressors k[0..2] (NULL: no regression)
 * into *s.  DRAWBAR_EINVAL (report in *err), DRAWBAR_ENOMEM. */
DRAWBAR_API int drawbar_study_stream_open(const drawbar_study_spec *spec,
                                          const int *k, drawbar_study_stream **s,
                                          drawbar_error *err);

/* Add the next block's digest and cosines (NULL without gradients), in
 * block order.  DRAWBAR_EINVAL for a block out of order. */
DRAWBAR_API int drawbar_study_stream_add(drawbar_study_stream *s,
                                         const drawbar_study_digest *d,
                                         const double *cos);

/* After the last block: the summary into *out (the same cosine summary as
 * drawbar_study_cosines and coefficients as drawbar_study_regress of the
 * in-memory study).  DRAWBAR_EINVAL when blocks are missing. */
DRAWBAR_API int drawbar_study_stream_finish(drawbar_study_stream *s,
                                            drawbar_study_summary *out);

/* Close a stream; accepts NULL. */
DRAWBAR_API void drawbar_study_stream_close(drawbar_study_stream *s);

/* One task of drawbar_parallel_tasks: must be safe to run concurrently with
 * the other tasks. */
typedef void (*drawbar_task_fn)(void *user, int task);

/*
 * Run fn(user, 0), ..., fn(user, ntasks - 1) in parallel on threads OpenMP
 * threads (0: the OpenMP default), each task exactly once, and return when
 * all have finished.  The split over threads is static, so results stored
 * by task index do not depend on the thread count.  DRAWBAR_EINVAL for
 * ntasks < 0, threads < 0 or no fn.
 */
DRAWBAR_API int drawbar_parallel_tasks(int ntasks, int threads,
                                       drawbar_task_fn fn, void *user);

/* ------------------------------------------------------------------------ */
/* Field reports: what follows from the gears' operating points            */
/* ------------------------------------------------------------------------ */

/* The largest relative residual at a solved field point f, recomputed from
 * its axle torques (an independent check of drawbar_field_solve): the
 * engine torque and travel speed of (2.9) and (2.24), the full-throttle
 * curve (spec->mode FULL_THROTTLE) or the imposed engine speed (ENGINE_SPEED),
 * and with spec->implement the draft at the travel speed; -. */
DRAWBAR_API double drawbar_field_point_residual(const drawbar_tractor *t,
                                                const drawbar_engine *e,
                                                const drawbar_field_spec *spec,
                                                const drawbar_field_point *f);

/* The index of the gear of g called name, or given by its number 1 ..
 * ngears ("3" is the third gear unless a gear is named "3"); -1 when none. */
DRAWBAR_API int drawbar_gearbox_find(const drawbar_gearbox *g, const char *name);

/* Among pts[0..ngears-1], the feasible gear other than best with the
 * largest drawbar power (the first of equals); -1 when there is none. */
DRAWBAR_API int drawbar_field_runner_up(const drawbar_field_point *pts,
                                        int ngears, int best);

/* The lowest feasible gear of pts[0..ngears-1] (it runs the engine
 * fastest), -1 when none is feasible. */
DRAWBAR_API int drawbar_field_lowest_feasible(const drawbar_field_point *pts,
                                              int ngears);

/* What DRAWBAR_BEST_FUEL ranks the gears by. */
enum drawbar_fuel_basis {
    DRAWBAR_FUEL_PER_AREA = 0,        /* fuel_per_area, m^3/m^2         */
    DRAWBAR_FUEL_PER_HOUR = 1,        /* fuel_volume_rate, m^3/s        */
    DRAWBAR_FUEL_PER_DRAWBAR_WORK = 2 /* sfc_drawbar, kg/J              */
};

/* The fuel figure of the best gear's point best: per area with a working
 * width, else per drawbar work, and at zero pull (no drawbar work) per
 * hour (enum drawbar_fuel_basis). */
DRAWBAR_API int drawbar_field_fuel_basis(const drawbar_field_point *best);

/* The fuel figure of p on a basis (enum drawbar_fuel_basis), SI unit of
 * that basis. */
DRAWBAR_API double drawbar_field_fuel_figure(const drawbar_field_point *p,
                                             int basis);

/*
 * The pull-speed chart of a tractor test: the traction curve
 * (drawbar_curve, npoints >= 2 points up to the traction limit) put in
 * every gear of g at full throttle (drawbar_field_engine_point).  Gear k's
 * curve is v[k*npoints + i] (m/s), F[k*npoints + i] (N) for i < n[k]: its
 * points up to the first the engine cannot give.  v and F hold ngears *
 * npoints values, n ngears.  Returns DRAWBAR_OK, DRAWBAR_EINVAL,
 * DRAWBAR_ENOMEM or drawbar_curve's failure.
 */
DRAWBAR_API int drawbar_field_pull_speed(drawbar_solver *solver,
                                         const drawbar_tractor *t,
                                         const drawbar_soil *soil_front,
                                         const drawbar_soil *soil_rear,
                                         const drawbar_engine *e,
                                         const drawbar_gearbox *g, int npoints,
                                         double *v, double *F, size_t *n);

/* ------------------------------------------------------------------------ */
/* Drive modes compared: MFWD against 2WD                                   */
/* ------------------------------------------------------------------------ */

/* Light pulls of drawbar_drive_compare. */
#define DRAWBAR_DRIVE_LIGHT_PULLS 9

/* The same tractor in MFWD and in 2WD (front axle disengaged, M_f = 0). */
typedef struct {
    drawbar_tractor tractor_mfwd, tractor_2wd; /* the tractor in each mode */
    drawbar_curve_info mfwd, twowd; /* their curves' summaries            */
    double F_light_lo, F_light_hi;  /* range of the light pulls, N: from 0
                                       (or from inside the wind-up band at
                                       negative pulls, at least -0.25 W) to
                                       past the wind-up band, at least
                                       0.1 W, at most 0.9 of either
                                       traction limit                      */
    drawbar_point light_mfwd[DRAWBAR_DRIVE_LIGHT_PULLS]; /* MFWD at the
                                       light pulls, equally spaced          */
    drawbar_point light_2wd[DRAWBAR_DRIVE_LIGHT_PULLS];  /* 2WD there       */
    int light_2wd_ok[DRAWBAR_DRIVE_LIGHT_PULLS]; /* 1: light_2wd[i] has an
                                       equilibrium (a braking rear axle at
                                       a negative pull may have none)      */
    double F_circ;                  /* the pull below which an MFWD axle's
                                       power is negative (power
                                       circulates), N, by bisection to
                                       2^-60 of the range; NaN when the
                                       light pulls do not cross it          */
} drawbar_drive_comparison;

/*
 * Compare the drive modes of *t on the soils: the efficiency curves
 * (drawbar_curve, npoints >= 2, up to each traction limit) into pm (MFWD)
 * and p2 (2WD), npoints each, the light pulls and the circulation pull
 * into *c.  Returns DRAWBAR_OK, DRAWBAR_EINVAL, or the first failing
 * solve's status.
 */
DRAWBAR_API int drawbar_drive_compare(drawbar_solver *ws, const drawbar_tractor *t,
                                      const drawbar_soil *sf,
                                      const drawbar_soil *sr, int npoints,
                                      drawbar_point *pm, drawbar_point *p2,
                                      drawbar_drive_comparison *c);

/* The rear axle's angular speed at travel speed v (m/s) at the point p:
 * v / (r_r (1 - s_r)), rad/s. */
DRAWBAR_API double drawbar_rear_axle_speed(const drawbar_tractor *t,
                                           const drawbar_point *p, double v);

/* The static load of one wheel of an axle (0 front, 1 rear) of *t at
 * rest on level ground: half the axle's share of the weight,
 * 0.5 W (1 - K_M) front, 0.5 W K_M rear, N. */
DRAWBAR_API double drawbar_static_wheel_load(const drawbar_tractor *t, int axle);

/* 1 when the wheel model (enum drawbar_wheel_model) can run on both soils:
 * the Wong-Reece wheel always, the cone-index models only where both soils
 * give a cone index CI > 0; 0 otherwise. */
DRAWBAR_API int drawbar_wheel_model_usable(int model,
                                           const drawbar_soil *soil_front,
                                           const drawbar_soil *soil_rear);

/* ------------------------------------------------------------------------ */
/* Calibration defaults by kind of test data                                */
/* ------------------------------------------------------------------------ */

/* The soil a calibration starts from when none is given: for single-wheel
 * data "lete-sand"; for tractor tests preset_soil (the test soil of the
 * first tractor's preset; may be NULL or "") or else "tilled-loam".  A
 * soil preset name, never NULL. */
DRAWBAR_API const char *drawbar_calib_default_soil(int kind,
                                                   const char *preset_soil);

/* The parameters fitted when none are chosen (bit mask of enum
 * drawbar_calib_param): for single-wheel data the soil's n, k_phi, c, phi
 * and J_0; for tractor tests those of drawbar_calib_default. */
DRAWBAR_API unsigned drawbar_calib_default_fit(int kind);

/* The default fitted parameters for tractor tests whose tractors use the
 * wheel model wheel_model (enum drawbar_wheel_model): CI and eta_tr for the
 * empirical models, drawbar_calib_default_fit(kind) for Wong-Reece and for
 * single-wheel data. */
DRAWBAR_API unsigned drawbar_calib_default_fit_model(int kind, int wheel_model);

/* The parameters (mask of enum drawbar_calib_param) that the wheel model
 * can fit on data of kind: the eight soil parameters (and eta_tr for
 * tractor tests) for Wong-Reece, CI (and eta_tr) for the empirical models
 * (tractor tests only); 0 for an empirical model on single-wheel data. */
DRAWBAR_API unsigned drawbar_calib_model_params(int kind, int wheel_model);

/* The tractive efficiency of a drawbar test from its measured powers:
 * drawbar power over engine power, F_DP v / (M_e omega_e), with F_DP in N,
 * v in m/s, M_e in N m, omega_e in rad/s; -.  (In (0, 1] for consistent
 * data; the caller checks.) */
DRAWBAR_API double drawbar_calib_eta_measured(double F_DP, double v,
                                              double M_e, double omega_e);

/*
 * The calibrated model's curve of test `test` (0 .. spec->ntests-1) in
 * channel ch, for drawing against the data: tractor tests the curve of
 * tractors[test] (with the fitted eta_tr when it was fitted) on res->soil,
 * up to 81 points (cx = F_DP/W, -; cy = the channel in its unit; eta_T
 * only at positive pulls); single-wheel data one curve of 41 slips over
 * the test's slip range (cx = s, -) per distinct wheel load of the test
 * (at most 8), each followed by a NaN point (a break), cy = H, M or z (N,
 * N m, m; NaN where the wheel has no solution).  At most cap points;
 * returns how many (0 when the tractor's curve fails).
 */
DRAWBAR_API size_t drawbar_calib_model_curve(drawbar_solver *ws,
                                             const drawbar_calib_spec *spec,
                                             const drawbar_calib_result *res,
                                             int test, int ch, double *cx,
                                             double *cy, size_t cap);

/* The single-wheel rig over slips[0..n-1] (-1 < s <= 1): the wheel of
 * radius r and width b (m) carrying V (N) on *soil at each slip
 * (drawbar_wheel_solve_load) into out[i], in order.  Returns DRAWBAR_OK,
 * or the status of the first slip without a solution (DRAWBAR_ERANGE: no
 * entry angle carries V) with *failed = its index; DRAWBAR_EINVAL for
 * NULL arguments. */
DRAWBAR_API int drawbar_wheel_sweep(drawbar_solver *solver, double r, double b,
                                    const drawbar_soil *soil,
                                    const double *slips, size_t n, double V,
                                    drawbar_wheel *out, size_t *failed);

/*
 * The efficiency curve of *t (drawbar_curve: npoints points, up to F_max
 * N, or to the traction limit when F_max <= 0) with each wheel model
 * models[i] (enum drawbar_wheel_model) in place of t->wheel_model, into
 * pts[i][0..npoints-1] and info[i], in order.  Returns DRAWBAR_OK with
 * *failed = -1, or the first failing model's status with *failed = its
 * index (e.g. DRAWBAR_ENOEQUIL: F_max above that model's traction limit).
 */
DRAWBAR_API int drawbar_curves_by_model(drawbar_solver *solver,
                                        const drawbar_tractor *t,
                                        const drawbar_soil *soil_front,
                                        const drawbar_soil *soil_rear,
                                        const int *models, int nmodels,
                                        int npoints, double F_max,
                                        drawbar_point *const *pts,
                                        drawbar_curve_info *info, int *failed);

/* drawbar_curve with progress: progress(user, done, npoints) after each
 * point is solved (done = 1 .. npoints, in order, from the calling
 * thread); progress may be NULL.  The same points and info as
 * drawbar_curve. */
DRAWBAR_API int drawbar_curve_progress(drawbar_solver *solver,
                                       const drawbar_tractor *t,
                                       const drawbar_soil *soil_front,
                                       const drawbar_soil *soil_rear,
                                       int npoints, double F_max,
                                       drawbar_point *points,
                                       drawbar_curve_info *info,
                                       drawbar_progress_fn progress, void *user);
/* ------------------------------------------------------------------------ */
/* Soil stress under a tyre and compaction risk (doc/model.md, section      */
/* "Soil stress and compaction risk", (S.1)-(S.9))                          */
/* ------------------------------------------------------------------------ */

/* A tyre on the soil surface, the inputs of Keller's (2005) contact model. */
typedef struct {
    double F;   /* wheel load, N (> 0) */
    double p_i; /* inflation pressure, Pa (> 0) */
    double p_r; /* recommended inflation pressure at this load, Pa (> 0);
                   p_i = p_r when unknown (the model's ln(p_i / p_r) = 0) */
    double b;   /* tyre section width, m (> 0) */
    double d;   /* overall unloaded tyre diameter, m (> 0) */
} drawbar_contact_input;

/* The contact area and its vertical stress distribution (S.1)-(S.6):
 * sigma(x, y) = scale * sigma_max * (1 - (|x| / X(y))^alpha) * C u e^(-delta u),
 * u = b/2 - |y|, on the super-ellipse |2x / L|^n + |2y / b|^n <= 1 whose half
 * length at y is X(y); x along the driving direction, y across. */
typedef struct {
    double L;         /* contact length, m (S.2) */
    double w;         /* contact width, m (= b) */
    double n;         /* super-ellipse exponent, - (S.3) */
    double area;      /* contact area, m^2 (S.1) */
    double sigma_max; /* stress scale from load and pressures, Pa (S.4) */
    double delta;     /* lateral decay, 1/m (S.5) */
    double C;         /* normalises the lateral profile's maximum to 1, 1/m */
    double alpha;     /* driving-direction exponent carrying F, - (S.6) */
    double scale;     /* 1, or the factor that makes the stress carry F when
                         no alpha <= 16 does (see doc/model.md) */
    double F;         /* the load carried, N */
} drawbar_contact;

/* The contact of tyre *in (Keller 2005, see doc/model.md) into *out.
 * DRAWBAR_OK, or DRAWBAR_EINVAL with err naming the input that is not
 * positive and finite, or a contact length L <= 0 (p_i far above p_r). */
DRAWBAR_API int drawbar_contact_keller(const drawbar_contact_input *in,
                                       drawbar_contact *out,
                                       drawbar_error *err);

/* The contact stress sigma(x, y) of *c at (x, y), m; Pa (0 outside). */
DRAWBAR_API double drawbar_contact_stress(const drawbar_contact *c, double x,
                                          double y);

/* The vertical stress sigma_z at depth z (m, > 0) below the centre of the
 * contact *c by Soehne's (1953) form of Froehlich's point-load solution
 * with concentration factor v (1 < v <= 20; 3: Boussinesq) integrated over
 * the contact area with nodes x nodes Gauss-Legendre points per quadrant
 * (2 .. DRAWBAR_QUAD_MAX; 48 is ample, see the tests) (S.7); Pa.
 * DRAWBAR_OK or DRAWBAR_EINVAL (err names the argument). */
DRAWBAR_API int drawbar_subsoil_stress(const drawbar_contact *c, double v,
                                       double z, int nodes, double *sigma_z,
                                       drawbar_error *err);

/* Compaction risk at depth z[i] (i < nz): sigma_z[i] (Pa, as
 * drawbar_subsoil_stress) and ratio[i] = sigma_z[i] / sigma_pc (S.9),
 * sigma_pc the soil's precompression stress (Pa, > 0, given by the user;
 * 0: not known, ratio[i] = NAN); ratio > 1: the stress exceeds the soil's
 * strength, compaction risk.  One strength at every depth: the ratio is
 * drawbar_compaction_risk's with one horizon; for a strength per horizon
 * pass sigma_pc 0 and call drawbar_compaction_risk on sigma_z. */
DRAWBAR_API int drawbar_compaction_profile(const drawbar_contact *c, double v,
                                           double sigma_pc, const double *z,
                                           int nz, int nodes, double *sigma_z,
                                           double *ratio, drawbar_error *err);

/* The vertical stress at depth z (m) below one tyre (drawbar_contact_keller
 * and drawbar_subsoil_stress with 48 nodes): wheel load V (N), inflation
 * pressure p_i and recommended pressure p_r for that load (Pa), section
 * width b and overall diameter d (m), concentration factor v; Pa into
 * *sigma_z.  Errors as those two calls. */
/* One option of the traction / compaction trade-off. */
typedef struct {
    int kind;        /* 0: front ballast, 1: rear ballast, 2: tyre pressure */
    double mass;     /* ballast added, kg (kind 0, 1; else 0)               */
    double p[2];     /* inflation pressures front, rear, Pa (kind 2; else
                        the tractor's own, 0: rigid)                        */
    int status;      /* of the equilibrium at the pull                      */
    double eta_T;    /* tractive efficiency, - (NAN without equilibrium)    */
    double sigma[2]; /* subsoil stress below one front / rear wheel, Pa     */
} drawbar_tradeoff_point;

/*
 * The trade-off between eta_T at the pull F_DP (N) and the subsoil stress
 * (bo->stress, bo->tyre_table as in drawbar_ballast_advice) over n (2..201)
 * options of each kind: out[0..n-1] front ballast, out[n..2n-1] rear
 * ballast, mass 0 .. m_span (kg; the cap max_mass - mass when given, else
 * half the tractor's mass) in equal steps; out[2n..3n-1] both axles'
 * pressures from their least to their largest allowed (po, as
 * drawbar_tyre_pressure_advice; Wong-Reece wheel only, else those points
 * have status DRAWBAR_EINVAL).  DRAWBAR_OK, or DRAWBAR_EINVAL for bad
 * input.  Each point's own status says whether it has an equilibrium.
 */
DRAWBAR_API int drawbar_ballast_tradeoff(drawbar_solver *solver,
                                         const drawbar_tractor *t,
                                         const drawbar_soil *soil_front,
                                         const drawbar_soil *soil_rear,
                                         double F_DP,
                                         const drawbar_ballast_options *bo,
                                         const drawbar_tyre_pressure_options *po,
                                         int n, drawbar_tradeoff_point *out);

/* The subsoil stress (Pa) at lim->z with factor lim->v below one wheel of
 * axle 0 (front) or 1 (rear) of *t at its static load
 * (drawbar_static_wheel_load): width b_f/b_r, diameter d_f/d_r (2 r when
 * 0); the recommended pressure p_r is the least that carries that load
 * (drawbar_tyre_pressure_range with the table tb, may be NULL or empty,
 * else the rule; ref as there, may be NULL); the inflation pressure is p
 * when p > 0, else the tractor's tyre_pressure_front/rear, else its
 * operating_pressure_front/rear, else p_r.
 * DRAWBAR_OK, DRAWBAR_EINVAL (err says why) or DRAWBAR_ERANGE (the tyre
 * cannot carry the load within its table: p_r is its largest pressure). */
/* Where the inflation pressure of the advice's stress comes from
 * (drawbar_axle_contact_input): the pressure p given (> 0), else the tyre's
 * (tyre_pressure_front/rear), else its operating pressure, else the
 * recommended one (the least that carries the load). */
enum drawbar_pressure_source {
    DRAWBAR_PRESSURE_GIVEN = 0,      /* "given"               */
    DRAWBAR_PRESSURE_TYRE = 1,       /* "tyre pressure"       */
    DRAWBAR_PRESSURE_OPERATING = 2,  /* "operating pressure"  */
    DRAWBAR_PRESSURE_RECOMMENDED = 3 /* "recommended"         */
};

/* The source (enum drawbar_pressure_source) of the inflation pressure of
 * axle 0 (front) or 1 (rear) of *t with p as drawbar_axle_contact_input
 * takes it; -1 when t is NULL or the axle is not 0 or 1. */
DRAWBAR_API int drawbar_axle_pressure_source(const drawbar_tractor *t,
                                             int axle, double p);

/* The name of a pressure source (the comments of the enum), or NULL. */
DRAWBAR_API const char *drawbar_pressure_source_name(int source);

/* Keller's contact input of one wheel of axle 0 (front) or 1 (rear) of *t
 * at its static load, as drawbar_axle_subsoil_stress uses it (the load,
 * the inflation and recommended pressures, b and d) into *in.  Statuses
 * as drawbar_axle_subsoil_stress. */
DRAWBAR_API int drawbar_axle_contact_input(const drawbar_tractor *t,
                                           const drawbar_tractor *ref,
                                           int axle,
                                           const drawbar_tyre_load_table *tb,
                                           double p, drawbar_contact_input *in,
                                           drawbar_error *err);

/* The number of default depths of a compaction profile. */
#define DRAWBAR_COMPACTION_DEPTHS 7

/* The default depths of a compaction profile, 0.2, 0.3, .. 0.8 m (the
 * range the compaction tools show, doc/model.md (S.9)), into z[0 ..
 * DRAWBAR_COMPACTION_DEPTHS - 1]; returns their number, or -1 when z is
 * NULL or max < DRAWBAR_COMPACTION_DEPTHS. */
DRAWBAR_API int drawbar_compaction_depths_default(double *z, int max);

/* The compaction profile below one wheel of axle 0 (front) or 1 (rear) of
 * *t at its static load: the contact of drawbar_axle_contact_input (t,
 * ref, tb, p as there; *used receives it when not NULL), then
 * drawbar_compaction_profile at the nz depths z with factor v and the
 * soil's precompression stress sigma_pc (0: not known).  Statuses as
 * drawbar_axle_subsoil_stress. */
DRAWBAR_API int drawbar_axle_compaction_profile(
    const drawbar_tractor *t, const drawbar_tractor *ref, int axle,
    const drawbar_tyre_load_table *tb, double p, double v, double sigma_pc,
    const double *z, int nz, double *sigma_z, double *ratio,
    drawbar_contact_input *used, drawbar_error *err);

DRAWBAR_API int drawbar_axle_subsoil_stress(const drawbar_tractor *t,
                                            const drawbar_tractor *ref,
                                            int axle,
                                            const drawbar_tyre_load_table *tb,
                                            double p,
                                            const drawbar_stress_limit *lim,
                                            double *sigma, drawbar_error *err);

DRAWBAR_API int drawbar_tyre_subsoil_stress(double V, double p_i, double p_r,
                                            double b, double d, double v,
                                            double z, double *sigma_z,
                                            drawbar_error *err);

/* ---- The soil's strength from texture, bulk density and water content
 * (doc/model.md section 16, (S.10)-(S.15)) ----------------------------- */

/* Texture classes of the European / FAO classification (the soil strength
 * relation): the surface texture classes of the European Soil Database by
 * the clay (< 2 um) and sand (> 50 um) mass fractions, see
 * drawbar_texture_eu_class. */
enum drawbar_texture_eu {
    DRAWBAR_TEXTURE_EU_COARSE = 1,  /* clay < 18 %, sand > 65 %            */
    DRAWBAR_TEXTURE_EU_MEDIUM,      /* 18 <= clay < 35 % and sand >= 15 %,
                                       or clay < 18 % and 15 <= sand <= 65 % */
    DRAWBAR_TEXTURE_EU_MEDIUM_FINE, /* clay < 35 %, sand < 15 %            */
    DRAWBAR_TEXTURE_EU_FINE,        /* 35 <= clay < 60 %                   */
    DRAWBAR_TEXTURE_EU_VERY_FINE    /* clay >= 60 %                        */
};
#define DRAWBAR_TEXTURES_EU 5

/* The name of class cls: "coarse", "medium", "medium fine", "fine",
 * "very fine"; NULL if cls is not a class. */
DRAWBAR_API const char *drawbar_texture_eu_name(int cls);

/* The class of a name, -1 when unknown; case, '-', '_' and ' ' are
 * ignored as in drawbar_texture_index ("Medium-Fine", "medium_fine",
 * "mediumfine" are DRAWBAR_TEXTURE_EU_MEDIUM_FINE). */
DRAWBAR_API int drawbar_texture_eu_index(const char *name);

/* The class of a soil from its clay and sand mass fractions (0..1 each,
 * clay + sand <= 1) into *cls (S.10).  DRAWBAR_OK, or DRAWBAR_EINVAL with
 * err naming "clay" or "sand" and the allowed range. */
DRAWBAR_API int drawbar_texture_eu_class(double clay, double sand, int *cls,
                                         drawbar_error *err);

/* The bulk density and water content the relation is used on (an assumed
 * domain, doc/model.md (S.15): the paper's ranges were not available). */
#define DRAWBAR_PC_RHO_MIN 1100.0 /* dry bulk density, kg/m^3 (1.10 g/cm^3) */
#define DRAWBAR_PC_RHO_MAX 1700.0 /* kg/m^3 (1.70 g/cm^3)                 */
#define DRAWBAR_PC_W_MIN 0.05     /* gravimetric water content, kg/kg      */
#define DRAWBAR_PC_W_MAX 0.40     /* kg/kg                                  */

/* Precompression stress (Pa) of a surface layer by the linear
 * pedotransfer functions of Saffih-Hdadi, Defossez, Richard, Cui, Tang &
 * Chaplain (2009), Soil & Tillage Research 105, 96-103, per texture class
 * (S.11)-(S.15): cls an enum drawbar_texture_eu, rho_d the dry bulk
 * density (kg/m^3), w the gravimetric water content (kg/kg).  E.g. medium,
 * 1400 kg/m^3: -136 + 155 * 1.40 = 81.0 kPa, *sigma_pc = 81000.
 * DRAWBAR_OK; DRAWBAR_EINVAL with err naming "texture" (not a class),
 * "bulk_density" or "water_content" (outside DRAWBAR_PC_RHO_MIN ..
 * DRAWBAR_PC_RHO_MAX, DRAWBAR_PC_W_MIN .. DRAWBAR_PC_W_MAX: "allowed
 * [lo, hi] unit"), or "bulk_density" when the relation gives a stress that
 * is not positive there (*sigma_pc untouched on failure).  The relation
 * was fitted on surface layers: below them it is an extrapolation. */
DRAWBAR_API int drawbar_precompression_stress(int cls, double rho_d, double w,
                                              double *sigma_pc,
                                              drawbar_error *err);

/* ---- The soil's strength per horizon (doc/model.md section 16, "Soil
 * strength per horizon") ---------------------------------------------- */

/* The most horizons of a soil's strength. */
#define DRAWBAR_HORIZONS_MAX 8
/* The deepest horizon boundary accepted, m, and the largest strength, Pa
 * (a soil's precompression stress is far below it: a check on units). */
#define DRAWBAR_HORIZON_BOTTOM_MAX 10.0
#define DRAWBAR_HORIZON_PC_MAX 1.0e7
/* A depth within this of a boundary, m, is on it (1 nm: depths summed in
 * floating point, 0.2 + 0.1 = 0.30000000000000004, are on 0.3 m). */
#define DRAWBAR_HORIZON_BOUNDARY_TOL 1.0e-9

/* One horizon (layer) of the soil, from the bottom of the one above (the
 * surface for the first) down to its own bottom. */
typedef struct {
    double bottom;   /* lower boundary, m below the surface, above the
                        horizon above's, <= DRAWBAR_HORIZON_BOTTOM_MAX;
                        0: none, the horizon reaches down without end
                        (the last horizon only)                         */
    double sigma_pc; /* precompression stress, Pa, (0, DRAWBAR_HORIZON_PC_MAX] */
    int texture;     /* 0: sigma_pc given; else the enum drawbar_texture_eu
                        it was estimated for (drawbar_precompression_stress
                        at rho_d, w)                                    */
    double rho_d;    /* the estimate's dry bulk density, kg/m^3 (texture > 0) */
    double w;        /* the estimate's gravimetric water content, kg/kg    */
} drawbar_horizon;

/* The soil's strength per depth: n horizons from the surface down.  A
 * depth z on a boundary (to DRAWBAR_HORIZON_BOUNDARY_TOL) belongs to the
 * horizon above it: horizon i holds h[i-1].bottom < z <= h[i].bottom (0 <
 * z for the first).  n == 0: the
 * strength is not known.  Caller-owned; fill with
 * drawbar_soil_strength_init and drawbar_soil_strength_add /
 * _add_estimate, or drawbar_soil_strength_parse (drawbar_io.h). */
typedef struct {
    int n;                                   /* 0 .. DRAWBAR_HORIZONS_MAX */
    drawbar_horizon h[DRAWBAR_HORIZONS_MAX]; /* from the surface down     */
} drawbar_soil_strength;

/* No horizon (n = 0, the strength not known). */
DRAWBAR_API void drawbar_soil_strength_init(drawbar_soil_strength *s);

/* Append a horizon of strength sigma_pc (Pa) reaching down to bottom (m;
 * 0: without end).  DRAWBAR_OK; DRAWBAR_EINVAL (*s unchanged) with err
 * naming "sigma_pc" or "bottom" ("allowed [lo, hi] unit"; a bottom not
 * below the one above, or a horizon below one without a bottom), or
 * "horizons" when s already holds DRAWBAR_HORIZONS_MAX. */
DRAWBAR_API int drawbar_soil_strength_add(drawbar_soil_strength *s,
                                          double bottom, double sigma_pc,
                                          drawbar_error *err);

/* drawbar_soil_strength_add with the strength estimated by
 * drawbar_precompression_stress(cls, rho_d, w) (its errors too). */
DRAWBAR_API int drawbar_soil_strength_add_estimate(drawbar_soil_strength *s,
                                                   double bottom, int cls,
                                                   double rho_d, double w,
                                                   drawbar_error *err);

/* DRAWBAR_OK when *s is a valid strength with at least one horizon (the
 * rules of drawbar_soil_strength_add), else DRAWBAR_EINVAL with err
 * naming the bad field. */
DRAWBAR_API int drawbar_soil_strength_check(const drawbar_soil_strength *s,
                                            drawbar_error *err);

/* The index of the horizon holding depth z (m), or -1: s NULL or empty,
 * z not positive and finite, or below the last horizon's bottom. */
DRAWBAR_API int drawbar_soil_strength_horizon(const drawbar_soil_strength *s,
                                              double z);

/* The strength (Pa) at depth z (m) into *sigma_pc.  DRAWBAR_OK, or
 * DRAWBAR_EINVAL with err naming "z" (not positive, or below the last
 * bottom: the strength is not known there) or the invalid field of *s. */
DRAWBAR_API int drawbar_soil_strength_at(const drawbar_soil_strength *s,
                                         double z, double *sigma_pc,
                                         drawbar_error *err);

/* The compaction risk (S.9) per depth against each depth's own strength:
 * ratio[i] = sigma_z[i] / S(z[i]) for i < nz, S from *s (drawbar_soil_
 * strength_at); s NULL or s->n == 0: the strength is not known, every
 * ratio[i] = NAN.  With one horizon without a bottom it is sigma_z / S at
 * every depth, drawbar_compaction_profile's ratio.  DRAWBAR_OK, or
 * DRAWBAR_EINVAL as drawbar_soil_strength_at (ratio untouched). */
DRAWBAR_API int drawbar_compaction_risk(const drawbar_soil_strength *s,
                                        const double *z, const double *sigma_z,
                                        int nz, double *ratio,
                                        drawbar_error *err);

/* The advice's stress limit from the soil's strength: lim->sigma_max =
 * the strength at the limit's depth lim->z (drawbar_soil_strength_at; the
 * default z 0.5 m); s NULL or empty: 0, no limit.  Statuses as
 * drawbar_soil_strength_at (lim untouched on failure). */
DRAWBAR_API int drawbar_stress_limit_from_strength(drawbar_stress_limit *lim,
                                                   const drawbar_soil_strength *s,
                                                   drawbar_error *err);

#ifdef __cplusplus
}
#endif

#endif /* DRAWBAR_H */
