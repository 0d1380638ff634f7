/*
 * drawbar_web.c -- the page's door into libdrawbar (web/index.html): plain
 * strings in, one JSON text out.  No physics here: the inputs are read by
 * the library's own readers (a tractor file built from the form, a soil
 * preset, a pull or an implement file) and checked by its own checks; the
 * results are the library's drawbar_curve, drawbar_solve,
 * drawbar_ballast_advice and drawbar_tyre_pressure_advice, as `drawbar
 * curve`, `drawbar solve` and `drawbar ballast` call them, and each
 * option's fuel per hectare (drawbar_field_best_fuel, with the engine and
 * gearbox of a tractor preset as drawbar_engine_load gives them), and the
 * compaction risk per depth below the wheels of the current and the
 * advised tractors (drawbar_axle_compaction_profile), each depth against
 * its horizon's strength (drawbar_compaction_risk): one soil, or a topsoil
 * and the subsoil below it (drawbar_soil_strength), each strength given or
 * estimated from the soil (drawbar_soil_strength_add_estimate).
 *
 * A front end keeps state of its own: the one output buffer below and the
 * last wheels' compaction profiles (the page is single-threaded; the
 * library itself keeps none).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <emscripten/emscripten.h>

#include "drawbar.h"
#include "drawbar_io.h"

#define OUT_MAX (1 << 18)
#define CURVE_MAX 201

static char out[OUT_MAX];
static size_t used;

static void put(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(out + used, OUT_MAX - used, fmt, ap);
    va_end(ap);
    if (n > 0)
        used = used + (size_t)n < OUT_MAX ? used + (size_t)n : OUT_MAX - 1;
}

static void put_str(const char *s)
{
    put("\"");
    for (; *s; s++) {
        unsigned char ch = (unsigned char)*s;
        if (ch == '"' || ch == '\\')
            put("\\%c", ch);
        else if (ch < 0x20)
            put("\\u%04x", ch);
        else
            put("%c", ch);
    }
    put("\"");
}

/* A number as JSON: shortest round trip, null when not finite. */
static void put_num(const char *key, double v)
{
    if (isfinite(v))
        put("\"%s\":%.17g,", key, v);
    else
        put("\"%s\":null,", key);
}

static void put_point(const char *key, int status, const drawbar_point *p)
{
    put("\"%s\":{\"status\":%d,", key, status);
    put_num("F_DP", p->F_DP);
    put_num("s_f", p->s_f);
    put_num("s_r", p->s_r);
    put_num("eta_S", p->eta_S);
    put_num("eta_M", p->eta_M);
    put_num("V_f", p->V_f);
    put_num("V_r", p->V_r);
    put_num("eta_T", p->eta_T);
    put("\"windup\":%d},", p->windup);
}

/* "name":{where, status, line, key, value, message} */
static void put_error_as(const char *name, const char *where, const drawbar_error *e)
{
    put("\"%s\":{\"where\":", name);
    put_str(where);
    put(",\"status\":%d,\"line\":%d,\"key\":", e->status, e->line);
    put_str(e->key);
    put(",\"value\":");
    put_str(e->value);
    put(",\"message\":");
    put_str(e->message);
    put("},");
}

static void put_error(const char *where, const drawbar_error *e)
{
    put_error_as("error", where, e);
}

static const char *finish(void)
{
    if (used > 1 && out[used - 1] == ',')
        used--;
    put("}");
    return out;
}

/* The presets the form offers: tractors as the fields of the form; the
 * soils, wheel models and the flexible tyre's contacts by name. */
EMSCRIPTEN_KEEPALIVE const char *dbw_presets(void)
{
    used = 0;
    put("{\"version\":");
    put_str(drawbar_version());
    put(",\"tractors\":[");
    size_t n;
    const drawbar_tractor_preset *tp = drawbar_tractor_presets(&n);
    for (size_t i = 0; i < n; i++) {
        const drawbar_tractor *t = &tp[i].tractor;
        put("%s{\"name\":", i ? "," : "");
        put_str(tp[i].name);
        put(",\"description\":");
        put_str(tp[i].description);
        put(",\"soil\":");
        put_str(drawbar_tractor_default_soil(tp[i].name));
        put(",");
        put_num("mass", t->W / DRAWBAR_G);
        put_num("front_share", 1.0 - t->K_M);
        put_num("B", t->B);
        put_num("h", t->h);
        put_num("L", t->L);
        put_num("eta_tr", t->eta_tr);
        put_num("r_f", t->r_f);
        put_num("b_f", t->b_f);
        put_num("r_r", t->r_r);
        put_num("b_r", t->b_r);
        put_num("d_f", t->d_f);
        put_num("h_s_f", t->h_s_f);
        put_num("d_r", t->d_r);
        put_num("h_s_r", t->h_s_r);
        put_num("p_f", t->tyre_pressure_front);
        put_num("p_r", t->tyre_pressure_rear);
        put_num("po_f", t->operating_pressure_front);
        put_num("po_r", t->operating_pressure_rear);
        put("\"drive\":");
        put_str(drawbar_drive_name(t->drive));
        put(",\"tyre_contact\":");
        put_str(drawbar_tyre_contact_name(t->tyre_contact));
        put(",\"engine\":%d}",
            drawbar_engine_preset_get(tp[i].name, NULL, NULL) == DRAWBAR_OK);
    }
    put("],\"soils\":[");
    const drawbar_soil_preset *sp = drawbar_soil_presets(&n);
    for (size_t i = 0; i < n; i++) {
        put("%s{\"name\":", i ? "," : "");
        put_str(sp[i].name);
        put(",\"description\":");
        put_str(sp[i].description);
        put("}");
    }
    put("],\"wheel_models\":[");
    for (int k = 0; k < DRAWBAR_WHEEL_NMODELS; k++) {
        put(k ? "," : "");
        put_str(drawbar_wheel_model_name(k));
    }
    put("],\"tyre_contacts\":[");
    for (int k = 0; drawbar_tyre_contact_name(k); k++) {
        put(k ? "," : "");
        put_str(drawbar_tyre_contact_name(k));
    }
    put("],\"textures_eu\":[");
    for (int k = DRAWBAR_TEXTURE_EU_COARSE; k <= DRAWBAR_TEXTURE_EU_VERY_FINE; k++) {
        put(k > DRAWBAR_TEXTURE_EU_COARSE ? "," : "");
        put_str(drawbar_texture_eu_name(k));
    }
    put("]}");
    return out;
}

typedef struct {
    drawbar_tractor_file tf;
    drawbar_soil soil;
    double F;
    drawbar_ballast_options bo;
    drawbar_tyre_pressure_options po;
    /* the fuel: engine and gearbox, throttle and width; fuel_on when both
     * an engine and a width are known; no_engine: why there is no engine */
    drawbar_engine eng;
    drawbar_gearbox gb;
    drawbar_field_spec fspec;
    int have_engine, fuel_on;
    drawbar_error no_engine;
    /* the soil's strength per horizon (read_strength): ss (n 0: not
     * known), the topsoil's estimated when asked for, layered: a topsoil
     * and a subsoil; est_rc the status (est_err: why it failed,
     * est_horizon: in which horizon, 0 topsoil, 1 subsoil) */
    drawbar_soil_strength ss;
    int estimated, layered, est_rc, est_horizon;
    drawbar_error est_err;
} inputs;

/* The form's soil strength, as text: the topsoil's (or the one soil's)
 * texture ("" = given), dry bulk density and water content; layered: a
 * topsoil down to top_depth ("0.3 m") of strength top_given ("40 kPa"; or
 * estimated) on a subsoil estimated from sub_texture ("" = given),
 * sub_rho and sub_w, or of strength sub_given. */
typedef struct {
    const char *texture, *rho, *w;
    int layered;
    const char *top_depth, *top_given, *sub_texture, *sub_rho, *sub_w, *sub_given;
} strength_text;

/* A quantity of the soil's strength into *v: the library's reader, the
 * error keyed by the horizon's field. */
static int strength_quantity(const char *text, const char *dimension, const char *key,
                             double *v, drawbar_error *e)
{
    if (drawbar_quantity_parse(text ? text : "", dimension, v, e) == DRAWBAR_OK)
        return 0;
    snprintf(e->key, sizeof e->key, "%s", key);
    return 1;
}

/* One horizon down to bottom (m; 0: to any depth) appended to in->ss:
 * estimated from texture (a class name; "" = given), rho and w
 * (drawbar_soil_strength_add_estimate), or of the strength given (its
 * text; NULL: the ballast section's max_subsoil_stress, where 0 = not
 * known adds none).  0, else 1 with e filled. */
static int add_horizon(inputs *in, double bottom, const char *texture, const char *rho,
                       const char *w, const char *given, drawbar_error *e)
{
    if (texture && *texture) {
        double r, x;
        if (strength_quantity(rho, "density", "bulk_density", &r, e)
            || strength_quantity(w, "ratio", "water_content", &x, e))
            return 1;
        return drawbar_soil_strength_add_estimate(&in->ss, bottom,
                                                  drawbar_texture_eu_index(texture), r, x, e)
               != DRAWBAR_OK;
    }
    double S = in->bo.stress.sigma_max;
    if (given) {
        if (strength_quantity(given, "pressure", "sigma_pc", &S, e))
            return 1;
    } else if (!(S > 0.0)) {
        return 0;
    }
    return drawbar_soil_strength_add(&in->ss, bottom, S, e) != DRAWBAR_OK;
}

/* The soil's strength per horizon, as `drawbar ballast --soil-strength`
 * takes it: one soil (given: the ballast section's max_subsoil_stress;
 * or estimated, --texture-eu) or a topsoil on a subsoil, each horizon
 * added and checked by the library; its strength at the limit's depth
 * (drawbar_stress_limit_from_strength) becomes the stress limit of the
 * advice.  A bad value leaves no strength and the section's limit, and
 * fills in->est_err (its key) and in->est_horizon. */
static void read_strength(const strength_text *st, inputs *in)
{
    drawbar_error *e = &in->est_err;
    *e = (drawbar_error)DRAWBAR_ERROR_INIT;
    in->estimated = st->texture && *st->texture;
    in->layered = st->layered;
    in->est_rc = DRAWBAR_OK;
    in->est_horizon = 0;
    drawbar_soil_strength_init(&in->ss);
    double bottom = 0.0;
    int bad = in->layered && strength_quantity(st->top_depth, "length", "bottom", &bottom, e);
    bad = bad || add_horizon(in, bottom, st->texture, st->rho, st->w,
                             in->layered ? st->top_given : NULL, e);
    if (!bad && in->layered) {
        in->est_horizon = 1;
        bad = add_horizon(in, 0.0, st->sub_texture, st->sub_rho, st->sub_w,
                          st->sub_texture && *st->sub_texture ? NULL : st->sub_given, e);
    }
    if (!bad && in->ss.n > 0) {
        drawbar_stress_limit lim = in->bo.stress;
        bad = drawbar_stress_limit_from_strength(&lim, &in->ss, e) != DRAWBAR_OK;
        if (!bad)
            in->bo.stress.sigma_max = in->po.stress.sigma_max = lim.sigma_max;
    }
    if (bad) {
        in->est_rc = e->status ? e->status : DRAWBAR_EINVAL;
        drawbar_soil_strength_init(&in->ss);
    }
}

/* "horizons":[{"bottom" (m, null: to any depth), "sigma_pc" Pa, "texture"
 * ("" = given), "bulk_density" kg/m^3, "water_content" kg/kg}] of in->ss. */
static void put_horizons(const inputs *in)
{
    put("\"horizons\":[");
    for (int i = 0; i < in->ss.n; i++) {
        const drawbar_horizon *h = &in->ss.h[i];
        put("%s{", i ? "," : "");
        put_num("bottom", h->bottom > 0.0 ? h->bottom : NAN);
        put_num("sigma_pc", h->sigma_pc);
        put("\"texture\":");
        put_str(h->texture > 0 ? drawbar_texture_eu_name(h->texture) : "");
        put(",");
        put_num("bulk_density", h->texture > 0 ? h->rho_d : NAN);
        put_num("water_content", h->texture > 0 ? h->w : NAN);
        used--;
        put("}");
    }
    put("],");
}

/* "strength": where S comes from ("given": the ballast section's limit;
 * "estimate": the one soil's class, bulk density, water content;
 * "horizons": a topsoil and a subsoil), the horizons and "sigma_pc" the
 * advice's limit (the strength at its depth); or "strength_error" (the
 * library's key and message) and "strength_horizon" (0 topsoil, 1
 * subsoil). */
static void put_strength(const inputs *in)
{
    if (in->est_rc) {
        put_error_as("strength_error", "strength", &in->est_err);
        put("\"strength_horizon\":%d,", in->est_horizon);
        return;
    }
    put("\"strength\":{\"source\":");
    put_str(in->layered ? "horizons" : in->estimated ? "estimate" : "given");
    put(",\"layered\":%d,", in->layered);
    if (in->estimated && !in->layered && in->ss.n == 1) {
        const drawbar_horizon *h = &in->ss.h[0];
        put("\"texture\":");
        put_str(drawbar_texture_eu_name(h->texture));
        put(",");
        put_num("bulk_density", h->rho_d);
        put_num("water_content", h->w);
    }
    put_horizons(in);
    put_num("sigma_pc", in->bo.stress.sigma_max);
    used--;
    put("},");
}

/* The soil: a preset, its cone index replaced when ci is not empty (the
 * library's --set reader: "CI=800kPa"). */
static int read_soil(const char *soil, const char *ci, inputs *in, drawbar_error *e)
{
    if (drawbar_soil_load(soil, &in->soil, e))
        return 1;
    if (ci && *ci) {
        char set[320];
        snprintf(set, sizeof set, "CI=%s", ci);
        drawbar_soil rear = in->soil;
        if (drawbar_apply_set(set, &in->tf.tractor, &in->soil, &rear, e))
            return 1;
    }
    return 0;
}

/* The pull: given ("27.5kN", "0.3W"), or the draft of an implement file
 * at the speed. */
static int read_pull(const char *pull, const char *implement, const char *speed,
                     inputs *in, drawbar_error *e)
{
    if (!implement || !*implement)
        return drawbar_pull_parse(pull, in->tf.tractor.W, &in->F, e) != DRAWBAR_OK;
    drawbar_implement_file f;
    double v;
    if (drawbar_implement_read_buffer(implement, strlen(implement), "implement", &f, e))
        return 1;
    if (drawbar_quantity_parse(speed, "speed", &v, e)) {
        snprintf(e->key, sizeof e->key, "speed");
        return 1;
    }
    in->F = drawbar_implement_draft(&f.implement, v);
    return 0;
}

/* A positive quantity of the fuel's inputs ("" = not given: 0), below hi;
 * in an error key names the form's field, what the quantity. */
static int fuel_quantity(const char *text, const char *dimension, const char *key,
                         const char *what, double hi, const char *range, double *v,
                         drawbar_error *e)
{
    *v = 0.0;
    if (!text || !*text)
        return 0;
    int bad = drawbar_quantity_parse(text, dimension, v, e) != DRAWBAR_OK;
    if (!bad && !(*v > 0.0 && *v < hi)) {
        e->status = DRAWBAR_EINVAL;
        snprintf(e->value, sizeof e->value, "%s", text);
        snprintf(e->message, sizeof e->message, "%s: must be %s", what, range);
        bad = 1;
    }
    if (bad)
        snprintf(e->key, sizeof e->key, "%s", key);
    return bad;
}

/* The fuel's inputs, as `drawbar ballast` reads --working-width, --speed
 * and the tractor's engine: width ("" = none), speed ("" = full
 * throttle), the engine and gearbox of the tractor preset engine ("" =
 * none; checked against the tractor).  0, else 1 with e filled. */
static int read_fuel(const char *engine, const char *width, const char *speed,
                     inputs *in, drawbar_error *e)
{
    drawbar_field_spec *spec = &in->fspec;
    drawbar_field_spec_init(spec);
    spec->mode = DRAWBAR_FIELD_FULL_THROTTLE;
    in->fuel_on = in->have_engine = 0;
    if (fuel_quantity(width, "length", "working_width", "working width", 100.0,
                      "above 0 and below 100 m", &spec->width, e)
        || fuel_quantity(speed, "speed", "fuel_speed", "travel speed", HUGE_VAL,
                         "positive", &spec->v, e))
        return 1;
    if (spec->v > 0.0)
        spec->mode = DRAWBAR_FIELD_TRAVEL_SPEED;
    const drawbar_tractor *t = &in->tf.tractor;
    drawbar_error *ne = &in->no_engine;
    *ne = (drawbar_error)DRAWBAR_ERROR_INIT;
    if (!engine || !*engine)
        snprintf(ne->message, sizeof ne->message, "no tractor preset loaded, "
                 "so no engine and gearbox");
    else
        in->have_engine =
            drawbar_engine_load(engine, NULL, t, &in->eng, &in->gb, NULL, ne)
                == DRAWBAR_OK
            && drawbar_gearbox_check(&in->gb, t, ne) == DRAWBAR_OK;
    in->fuel_on = in->have_engine && spec->width > 0.0;
    return 0;
}

static void put_fuel_point(const char *key, const inputs *in,
                           const drawbar_field_point *f)
{
    put("\"%s\":{\"gear\":%d,\"gear_name\":", key, f->gear);
    put_str(f->gear >= 0 ? in->gb.name[f->gear] : "");
    put(",\"limit\":");
    put_str(drawbar_field_limit_str(f->limit));
    put(",");
    put_num("v", f->engine.v);
    put_num("fuel_volume_rate", f->fuel_volume_rate);
    put_num("fuel_per_area", f->fuel_per_area);
    used--;
    put("},");
}

/* "fuel": what is known, and with an engine and a width each option's
 * best-fuel point (SI: v m/s, fuel_volume_rate m^3/s, fuel_per_area
 * m^3/m^2), drawbar_advice_fuel as `drawbar ballast --working-width`: the
 * current tractor, the optimum split, the useful ballast moves and the
 * advised tyre pressures (pr, NULL: no pressure advice). */
static void fuel_options(drawbar_solver *ws, const inputs *in,
                         const drawbar_ballast_result *r,
                         const drawbar_tyre_pressure_result *pr)
{
    put("\"fuel\":{\"have_engine\":%d,\"on\":%d,\"travel_speed\":%d,",
        in->have_engine, in->fuel_on, in->fspec.mode == DRAWBAR_FIELD_TRAVEL_SPEED);
    put_num("width", in->fspec.width);
    put_num("v", in->fspec.v);
    if (!in->have_engine) {
        put("\"no_engine\":");
        put_str(in->no_engine.message);
        put(",");
    }
    static drawbar_advice_fuel_result of;
    if (in->fuel_on && drawbar_advice_fuel(ws, &in->tf.tractor, &in->soil, &in->soil,
                                           &in->eng, &in->gb, in->F, &in->fspec, r, pr,
                                           &of) != DRAWBAR_OK)
        put_error("fuel", drawbar_solver_error(ws));
    else if (in->fuel_on) {
        put_fuel_point("current", in, &of.current.fuel);
        put_fuel_point("optimum", in, &of.optimum.fuel);
        for (int k = 0; k < 2; k++)
            if (of.move[k].computed)
                put_fuel_point(k ? "rear" : "front", in, &of.move[k].fuel);
        if (of.pressure.computed)
            put_fuel_point("pressure", in, &of.pressure.fuel);
    }
    used--;
    put("},");
}

static void put_pressure(const drawbar_tyre_pressure_result *pr)
{
    put("\"pressure\":{\"axle\":[");
    for (int k = 0; k < 2; k++) {
        const drawbar_tyre_pressure_axle *ax = &pr->axle[k];
        put("%s{", k ? "," : "");
        put_num("V0", ax->V0);
        put_num("p_min", ax->p_min);
        put_num("p_max", ax->p_max);
        put_num("p_current", ax->p_current);
        put_num("p_best", ax->p_best);
        put_num("p_gcr", ax->p_gcr);
        put_num("sigma_current", ax->sigma_current);
        put_num("sigma_best", ax->sigma_best);
        put_num("sigma_unconstrained", ax->sigma_unconstrained);
        put_num("p_unconstrained", ax->p_unconstrained);
        put("\"from_table\":%d,\"flexible\":%d,", ax->from_table, ax->flexible);
        put_point("alone", ax->alone_status, &ax->alone);
        used--;
        put("}");
    }
    put("],\"within_limit\":%d,\"limit_binds\":%d,", pr->within_limit,
        pr->limit_binds);
    put_point("unconstrained", DRAWBAR_OK, &pr->unconstrained);
    put_point("current", pr->current_status, &pr->current);
    put_point("best", DRAWBAR_OK, &pr->best);
    used--;
    put("},");
}

/* "key":[v[0], .. v[n-1]]; null where not finite. */
static void put_array(const char *key, const double *v, int n)
{
    put("\"%s\":[", key);
    for (int k = 0; k < n; k++)
        if (isfinite(v[k]))
            put("%s%.17g", k ? "," : "", v[k]);
        else
            put("%snull", k ? "," : "");
    put("],");
}

/* "key":[front, rear]: stresses (Pa), pressures (Pa); null where not finite. */
static void put_sigma(const char *key, const double s[2])
{
    put_array(key, s, 2);
}

static void put_move(const char *key, const drawbar_ballast_move *m)
{
    put("\"%s\":{\"useful\":%d,\"limited\":%d,\"within_limit\":%d,", key,
        m->useful, m->limited, m->within_limit);
    put_sigma("sigma", m->sigma);
    put_num("unconstrained_mass", m->unconstrained_mass);
    put_num("mass", m->mass);
    put_num("K_M", m->tractor.K_M);
    put_num("K_M_target", m->K_M_target);
    put_num("best_mass", m->best_mass);
    put("\"best_status\":%d,", m->best_status);
    put_num("best_eta_T", m->best_point.eta_T);
    put_num("best_K_M", m->best_tractor.K_M);
    put_point("point", m->status, &m->point);
    used--;
    put("},");
}

/* The tyre-pressure advice (Wong-Reece wheel only), after the ranges are
 * checked as `drawbar ballast` checks them: 1 when *pr holds it. */
static int pressure_advice(drawbar_solver *ws, inputs *in,
                           drawbar_tyre_pressure_result *pr)
{
    const drawbar_tractor *t = &in->tf.tractor;
    if (t->wheel_model != DRAWBAR_WHEEL_WONG_REECE)
        return 0;
    for (int k = 0; k < 2; k++) {
        double lo, hi;
        int from;
        if (drawbar_tyre_pressure_range(t, NULL, k, &in->po, &lo, &hi, &from)
            == DRAWBAR_ERANGE) {
            put("\"pressure_range\":{\"axle\":%d,\"from_table\":%d,", k, from);
            put_num("p_min", lo);
            put_num("p_max", hi);
            put_num("V0", drawbar_static_wheel_load(t, k));
            const drawbar_tyre_load_table *tb = &in->po.table[k];
            if (tb->npoints > 0) {
                put_num("load_max", tb->load[tb->npoints - 1]);
                put_num("p_table_max", tb->pressure[tb->npoints - 1]);
            }
            used--;
            put("},");
            return 0;
        }
    }
    int rc = drawbar_tyre_pressure_advice(ws, t, &in->soil, &in->soil, in->F, &in->po, pr);
    put("\"pressure_status\":%d,", rc);
    if (rc == DRAWBAR_OK)
        put_pressure(pr);
    else if (rc != DRAWBAR_ENOEQUIL)
        put_error("pressure", drawbar_solver_error(ws));
    return rc == DRAWBAR_OK;
}

/* ---- the compaction risk per depth (doc/model.md (S.9)) -------------- */

/* One option's profile below one front and one rear wheel at their static
 * loads, at the nz depths z: drawbar_axle_compaction_profile (t; ref the
 * tractor as given, NULL: t itself) with the advice's tyre tables,
 * concentration factor and stress limit as the soil's precompression
 * stress (given, or estimated: read_strength).  {"name", "mass" (ballast added, kg), "axle":[{"status", the
 * contact's "F" N, "p_i" and "p_r" Pa, "b" and "d" m, "sigma" Pa and
 * "ratio" per depth (null: not known), "message" when not computable}]} */
/* One wheel's profile, as drawbar_axle_compaction_profile returns it. */
typedef struct {
    drawbar_contact_input in; /* the contact it is of (the cache's key)  */
    double v;                 /* with the key                           */
    int status;
    drawbar_error e;
    double sigma[DRAWBAR_COMPACTION_DEPTHS], ratio[DRAWBAR_COMPACTION_DEPTHS];
} wheel_profile;

/* The profiles of the last updates: an update that changes only the pull
 * keeps the current tractor's wheels (and often the advised ones), so
 * their quadratures are not done again (the page's update time). */
#define PROFILE_CACHE 12
static wheel_profile profile_cache[PROFILE_CACHE];
static int profile_cached, profile_next;

/* The profile below one wheel of axle k of t (ref as
 * drawbar_axle_compaction_profile's) at the default depths z[0..nz-1]:
 * from the cache when its contact and v are the same; its stresses only
 * (the ratio against the strength: put_profile). */
static const wheel_profile *wheel_profile_get(const inputs *in,
                                              const drawbar_tractor *t,
                                              const drawbar_tractor *ref, int k,
                                              const double *z, int nz)
{
    const drawbar_tyre_load_table *tb = &in->bo.tyre_table[k];
    double v = in->bo.stress.v;
    drawbar_contact_input ci = {NAN, NAN, NAN, NAN, NAN};
    if (drawbar_axle_contact_input(t, ref, k, tb, 0.0, &ci, NULL) != DRAWBAR_EINVAL)
        for (int i = 0; i < profile_cached; i++) {
            const wheel_profile *w = &profile_cache[i];
            if (memcmp(&w->in, &ci, sizeof ci) == 0 && w->v == v)
                return w;
        }
    wheel_profile *w = &profile_cache[profile_next];
    profile_next = (profile_next + 1) % PROFILE_CACHE;
    if (profile_cached < PROFILE_CACHE)
        profile_cached++;
    for (int i = 0; i < nz; i++)
        w->sigma[i] = w->ratio[i] = NAN;
    w->e = (drawbar_error)DRAWBAR_ERROR_INIT;
    w->in = (drawbar_contact_input){NAN, NAN, NAN, NAN, NAN};
    w->v = v;
    w->status = drawbar_axle_compaction_profile(t, ref, k, tb, 0.0, v, 0.0, z, nz,
                                                w->sigma, w->ratio, &w->in, &w->e);
    return w;
}

static void put_profile(const char *name, double mass, const inputs *in,
                        const drawbar_tractor *t, const drawbar_tractor *ref,
                        const double *z, int nz)
{
    put("{\"name\":");
    put_str(name);
    put(",");
    put_num("mass", mass);
    put("\"axle\":[");
    for (int k = 0; k < 2; k++) {
        const wheel_profile *w = wheel_profile_get(in, t, ref, k, z, nz);
        put("%s{\"status\":%d,", k ? "," : "", w->status);
        if (w->status == DRAWBAR_EINVAL) {
            put("\"message\":");
            put_str(w->e.message);
            put(",");
        }
        put_num("F", w->in.F);
        put_num("p_i", w->in.p_i);
        put_num("p_r", w->in.p_r);
        put_num("b", w->in.b);
        put_num("d", w->in.d);
        put_array("sigma", w->sigma, nz);
        /* each depth against its horizon's strength (S.9); NAN: not known */
        double ratio[DRAWBAR_COMPACTION_DEPTHS];
        if (drawbar_compaction_risk(&in->ss, z, w->sigma, nz, ratio, NULL) != DRAWBAR_OK)
            for (int i = 0; i < nz; i++)
                ratio[i] = NAN;
        put_array("ratio", ratio, nz);
        used--;
        put("}");
    }
    put("]}");
}

/* "compaction": the profiles per depth of the current tractor, the advised
 * tyre pressures (pr->best_tractor; pr NULL: no pressure advice) and each
 * useful ballast move of r, at the library's default depths ("z", m),
 * with the soil's strength at each depth ("strength", Pa; null: not
 * known), its horizons and the advice's limit ("sigma_pc", Pa; 0: none). */
static void compaction(const inputs *in, const drawbar_ballast_result *r,
                       const drawbar_tyre_pressure_result *pr)
{
    double z[DRAWBAR_COMPACTION_DEPTHS];
    int nz = drawbar_compaction_depths_default(z, DRAWBAR_COMPACTION_DEPTHS);
    put("\"compaction\":{");
    put_array("z", z, nz);
    double S[DRAWBAR_COMPACTION_DEPTHS];
    for (int i = 0; i < nz; i++)
        if (drawbar_soil_strength_at(&in->ss, z[i], &S[i], NULL) != DRAWBAR_OK)
            S[i] = NAN;
    put_array("strength", S, nz);
    put_horizons(in);
    put_num("sigma_pc", in->bo.stress.sigma_max);
    put_num("concentration", in->bo.stress.v);
    put("\"options\":[");
    static const int shown[] = {DRAWBAR_OPTION_CURRENT, DRAWBAR_OPTION_PRESSURE,
                                DRAWBAR_OPTION_FRONT, DRAWBAR_OPTION_REAR};
    static const char *const name[] = {"current", "pressure", "front", "rear"};
    const drawbar_tractor *t = &in->tf.tractor;
    int first = 1;
    for (int j = 0; j < 4; j++) {
        drawbar_tractor ot;
        int ballasted;
        if (!drawbar_advice_option(t, r, pr, shown[j], &ot, &ballasted))
            continue;
        double m = !ballasted ? 0.0
                   : shown[j] == DRAWBAR_OPTION_REAR ? r->rear.mass : r->front.mass;
        if (!first)
            put(",");
        first = 0;
        put_profile(name[j], m, in, &ot, ballasted ? t : NULL, z, nz);
    }
    put("]},");
}

static void ballast_advice(drawbar_solver *ws, inputs *in)
{
    drawbar_ballast_result r;
    int rc = drawbar_ballast_advice(ws, &in->tf.tractor, &in->soil, &in->soil, in->F,
                                    &in->bo, &r);
    put("\"ballast_status\":%d,", rc);
    put("\"ballast_options\":{");
    put_num("front_arm", in->bo.front_arm);
    put_num("rear_arm", in->bo.rear_arm);
    put_num("max_mass", in->bo.max_mass);
    put_num("min_front_share", in->bo.min_front_share);
    put_num("max_subsoil_stress", in->bo.stress.sigma_max);
    put_num("stress_depth", in->bo.stress.z);
    put_num("concentration", in->bo.stress.v);
    used--;
    put("},");
    if (rc != DRAWBAR_OK) {
        if (rc != DRAWBAR_ENOEQUIL)
            put_error("ballast", drawbar_solver_error(ws));
        return;
    }
    put("\"ballast\":{");
    put_point("current", r.current_status, &r.current);
    put_num("K_M_opt", r.K_M_opt);
    put_point("optimum", r.optimum_status, &r.optimum);
    put_sigma("current_sigma", r.current_sigma);
    put_sigma("optimum_sigma", r.optimum_sigma);
    put_move("front", &r.front);
    put_move("rear", &r.rear);
    used--;
    put("},");
    static drawbar_tyre_pressure_result pr;
    int have_pr = pressure_advice(ws, in, &pr);
    fuel_options(ws, in, &r, have_pr ? &pr : NULL);

    compaction(in, &r, have_pr ? &pr : NULL);
}

static void curve(drawbar_solver *ws, inputs *in, int npoints)
{
    static drawbar_point pts[CURVE_MAX];
    drawbar_curve_info info;
    const drawbar_tractor *t = &in->tf.tractor;
    int rc = drawbar_curve(ws, t, &in->soil, &in->soil, npoints, 0.0, pts, &info);
    put("\"curve_status\":%d,", rc);
    if (rc != DRAWBAR_OK) {
        put_error("curve", drawbar_solver_error(ws));
        return;
    }
    put_num("traction_limit", info.traction_limit);
    put_point("limit", DRAWBAR_OK, &info.limit);
    put_point("sweet", DRAWBAR_OK, &info.sweet);
    put("\"curve\":[");
    for (int i = 0; i < npoints; i++)
        put("%s[%.17g,%.17g,%.17g,%.17g,%.17g,%.17g]", i ? "," : "", pts[i].F_DP,
            isfinite(pts[i].eta_T) ? pts[i].eta_T : 0.0,
            isfinite(pts[i].eta_S) ? pts[i].eta_S : 1.0,
            isfinite(pts[i].eta_M) ? pts[i].eta_M : 0.0, pts[i].s_f, pts[i].s_r);
    put("],");
}

/* The form's tractor, soil and job into *in (the job: the pull and the
 * ballast section's options, the soil's strength per horizon:
 * read_strength); NULL, or where the error is (e filled). */
static const char *read_inputs(const char *tractor, const char *soil, const char *ci,
                               const char *pull, const char *implement,
                               const char *speed, const strength_text *st, inputs *in,
                               drawbar_error *e)
{
    drawbar_tractor_file_init(&in->tf);
    if (drawbar_tractor_file_read_buffer(tractor, strlen(tractor), "tractor", &in->tf, e))
        return "tractor";
    if (read_soil(soil, ci, in, e))
        return "soil";
    if (read_pull(pull, implement, speed, in, e))
        return "pull";
    if (!(in->F > 0.0)) {
        e->status = DRAWBAR_EINVAL;
        snprintf(e->key, sizeof e->key, "pull");
        snprintf(e->message, sizeof e->message, "pull: must be positive");
        return "pull";
    }
    drawbar_ballast_file_options(in->tf.has_ballast ? &in->tf.ballast : NULL, &in->bo,
                                 &in->po);
    read_strength(st, in);
    return NULL;
}

/* Start a reply: the output emptied, *n set to def when not in 2..CURVE_MAX. */
static void begin(int *n, int def)
{
    used = 0;
    put("{");
    if (*n < 2 || *n > CURVE_MAX)
        *n = def;
}

static const char *out_of_memory(void)
{
    put("\"error\":{\"where\":\"memory\",\"message\":\"out of memory\"}");
    return finish();
}

/*
 * One update of the page.  tractor: a tractor file's text (the form's
 * fields); soil: a soil preset name; ci: a cone index ("" = the preset's);
 * pull: a pull ("27.5kN", "0.3W"), used when implement is empty; implement:
 * an implement file's text, speed its travel speed ("7 km/h"); engine: the
 * tractor preset whose engine and gearbox give the fuel ("" = none),
 * width: the working width for L/ha ("" = none), fuel_speed: the imposed
 * travel speed of the fuel ("" = full throttle); texture, bulk_density,
 * water_content: the soil the soil's strength (the stress limit and the
 * compaction risk's strength) is estimated from (texture "" = the ballast
 * section's max_subsoil_stress); layered 1: that is the topsoil's, down to
 * top_depth, of strength top_given when not estimated, on a subsoil
 * estimated from sub_texture, sub_bulk_density, sub_water_content
 * (sub_texture "" = of strength sub_given): read_strength.  The JSON holds an
 * "error" (where: tractor, soil, pull, ...; line, key, message) or the
 * curve, its sweet spot and limit, the working point, the ballast and the
 * tyre-pressure advice and each option's fuel ("fuel"; a bad width or
 * speed: "fuel_error").
 */
EMSCRIPTEN_KEEPALIVE const char *dbw_update(const char *tractor, const char *soil,
                                            const char *ci, const char *pull,
                                            const char *implement, const char *speed,
                                            int npoints, const char *engine,
                                            const char *width, const char *fuel_speed,
                                            const char *texture, const char *bulk_density,
                                            const char *water_content, int layered,
                                            const char *top_depth, const char *top_given,
                                            const char *sub_texture,
                                            const char *sub_bulk_density,
                                            const char *sub_water_content,
                                            const char *sub_given)
{
    static inputs in;
    drawbar_error e = DRAWBAR_ERROR_INIT;
    begin(&npoints, 51);
    const strength_text st = {texture, bulk_density, water_content, layered, top_depth,
                              top_given, sub_texture, sub_bulk_density, sub_water_content,
                              sub_given};
    const char *where = read_inputs(tractor, soil, ci, pull, implement, speed, &st, &in, &e);
    if (where && strcmp(where, "pull") != 0) {
        put_error(where, &e);
        return finish();
    }
    put_num("W", in.tf.tractor.W);
    put_num("K_M", in.tf.tractor.K_M);
    drawbar_error fe = DRAWBAR_ERROR_INIT;
    if (!where && read_fuel(engine, width, fuel_speed, &in, &fe))
        put_error_as("fuel_error", "fuel", &fe);
    if (!where)
        put_strength(&in);
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    if (!ws)
        return out_of_memory();
    curve(ws, &in, npoints);
    if (where) {
        put_error(where, &e);
    } else {
        drawbar_point p;
        put_num("F", in.F);
        int rc = drawbar_solve(ws, &in.tf.tractor, &in.soil, &in.soil, in.F, NULL, &p);
        put_point("point", rc, &p);
        if (rc != DRAWBAR_OK)
            put_error("point", drawbar_solver_error(ws));
        if (rc == DRAWBAR_OK || rc == DRAWBAR_ENOEQUIL)
            ballast_advice(ws, &in);
    }
    drawbar_solver_free(ws);
    return finish();
}

/*
 * The traction / compaction trade-off of `drawbar ballast --plot`: the
 * inputs as dbw_update's, the options as its ballast and tyre-pressure
 * advice (the ballast section: stress depth, concentration, limit, tyre
 * tables; the soil's strength per horizon as dbw_update's: texture ..
 * sub_given); n (2..201) options of each kind by
 * drawbar_ballast_tradeoff.
 * The JSON: "status" and "points" (kind 0 front ballast, 1 rear ballast,
 * 2 both tyre pressures; mass kg, p Pa, status, eta_T, sigma Pa), or an
 * "error" as dbw_update's.
 */
EMSCRIPTEN_KEEPALIVE const char *dbw_tradeoff(const char *tractor, const char *soil,
                                              const char *ci, const char *pull,
                                              const char *implement, const char *speed,
                                              int n, const char *texture,
                                              const char *bulk_density,
                                              const char *water_content, int layered,
                                              const char *top_depth, const char *top_given,
                                              const char *sub_texture,
                                              const char *sub_bulk_density,
                                              const char *sub_water_content,
                                              const char *sub_given)
{
    static inputs in;
    static drawbar_tradeoff_point pts[3 * CURVE_MAX];
    drawbar_error e = DRAWBAR_ERROR_INIT;
    begin(&n, 11);
    const strength_text st = {texture, bulk_density, water_content, layered, top_depth,
                              top_given, sub_texture, sub_bulk_density, sub_water_content,
                              sub_given};
    const char *where = read_inputs(tractor, soil, ci, pull, implement, speed, &st, &in, &e);
    if (where) {
        put_error(where, &e);
        return finish();
    }
    drawbar_solver *ws = drawbar_solver_alloc(NULL);
    if (!ws)
        return out_of_memory();
    int rc = drawbar_ballast_tradeoff(ws, &in.tf.tractor, &in.soil, &in.soil, in.F,
                                      &in.bo, &in.po, n, pts);
    put("\"status\":%d,\"n\":%d,", rc, n);
    put_num("F", in.F);
    put_num("max_subsoil_stress", in.bo.stress.sigma_max);
    put_num("stress_depth", in.bo.stress.z);
    put_num("concentration", in.bo.stress.v);
    if (rc != DRAWBAR_OK) {
        put_error("tradeoff", drawbar_solver_error(ws));
    } else {
        put("\"points\":[");
        for (int i = 0; i < 3 * n; i++) {
            put("%s{\"kind\":%d,\"status\":%d,", i ? "," : "", pts[i].kind,
                pts[i].status);
            put_num("mass", pts[i].mass);
            put_num("eta_T", pts[i].eta_T);
            put_sigma("p", pts[i].p);
            put_sigma("sigma", pts[i].sigma);
            used--;
            put("}");
        }
        put("],");
    }
    drawbar_solver_free(ws);
    return finish();
}
