/*
 * test_io_roundtrip.c -- the library's file readers and writers
 * (drawbar_io.h): every tractor, soil and engine preset is written, read
 * back from a memory buffer, a FILE * and a path, and compared field by
 * field bit for bit (doubles by their bytes, strings and flags exactly);
 * the same for drive, [ballast] and a fuel map; and the shared rules of
 * the one INI reader, each asserting the error's status, file, line, key
 * and value.
 */
#define _POSIX_C_SOURCE 200809L /* open_memstream, mkdtemp */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "drawbar_io.h"
#include "io_same.h"

static char tmpdir[256];

/* tf written to a malloc'ed text (*len bytes). */
static char *write_tf(const drawbar_tractor_file *tf,
                      const drawbar_tractor_preset *preset, size_t *len)
{
    char *text = NULL;
    FILE *f = open_memstream(&text, len);
    assert_non_null(f);
    drawbar_error err = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_tractor_file_write(f, tf, preset, &err), DRAWBAR_OK);
    assert_int_equal(fclose(f), 0);
    return text;
}

/* Read text back three ways (buffer, FILE *, path) and compare with tf. */
static void read_back_tractor(const drawbar_tractor_file *tf, const char *text,
                              size_t len, const char *what)
{
    drawbar_error err = DRAWBAR_ERROR_INIT;
    drawbar_tractor_file back;
    if (drawbar_tractor_file_read_buffer(text, len, what, &back, &err) != DRAWBAR_OK)
        fail_msg("%s: %s\n%s", what, err.message, text);
    if (!io_same_tractor_file(tf, &back))
        fail_msg("%s: not the same after a round trip through a buffer", what);

    FILE *f = tmpfile();
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, len, f), len);
    rewind(f);
    memset(&back, 0, sizeof back);
    assert_int_equal(drawbar_tractor_file_read_file(f, what, &back, &err), DRAWBAR_OK);
    fclose(f);
    assert_true(io_same_tractor_file(tf, &back));

    char path[512];
    snprintf(path, sizeof path, "%s/t.ini", tmpdir);
    f = fopen(path, "wb");
    assert_non_null(f);
    assert_int_equal(fwrite(text, 1, len, f), len);
    assert_int_equal(fclose(f), 0);
    memset(&back, 0, sizeof back);
    assert_int_equal(drawbar_tractor_file_read_path(path, &back, &err), DRAWBAR_OK);
    assert_true(io_same_tractor_file(tf, &back));
    memset(&back, 0, sizeof back);
    assert_int_equal(drawbar_tractor_file_load(path, &back, &err), DRAWBAR_OK);
    assert_true(io_same_tractor_file(tf, &back));
}

static void roundtrip_tractor(const drawbar_tractor_file *tf,
                              const drawbar_tractor_preset *preset,
                              const char *what)
{
    size_t len = 0;
    char *text = write_tf(tf, preset, &len);
    read_back_tractor(tf, text, len, what);
    /* and a second generation writes the same text (no preset comments) */
    if (!preset) {
        drawbar_tractor_file back;
        drawbar_error err = DRAWBAR_ERROR_INIT;
        assert_int_equal(drawbar_tractor_file_read_buffer(text, len, what, &back, &err),
                         DRAWBAR_OK);
        size_t len2 = 0;
        char *text2 = write_tf(&back, NULL, &len2);
        assert_int_equal(len, len2);
        assert_memory_equal(text, text2, len);
        free(text2);
    }
    free(text);
}

static void test_tractor_presets(void **state)
{
    (void)state;
    size_t n;
    const drawbar_tractor_preset *p = drawbar_tractor_presets(&n);
    assert_true(n > 0);
    int engines = 0;
    for (size_t i = 0; i < n; i++) {
        drawbar_tractor_file tf;
        drawbar_error err = DRAWBAR_ERROR_INIT;
        assert_int_equal(drawbar_tractor_file_load(p[i].name, &tf, &err), DRAWBAR_OK);
        assert_true(io_same_tractor(&tf.tractor, &p[i].tractor));
        engines += tf.has_engine;
        roundtrip_tractor(&tf, &p[i], p[i].name);
        roundtrip_tractor(&tf, NULL, p[i].name);
    }
    assert_true(engines >= 2); /* maxxum-115 and t7-260 carry engine data */
}

static void test_engine_presets(void **state)
{
    (void)state;
    size_t n;
    const drawbar_engine_preset *e = drawbar_engine_presets(&n);
    assert_true(n > 0);
    for (size_t i = 0; i < n; i++) {
        drawbar_tractor_file tf;
        drawbar_tractor_file_init(&tf);
        assert_int_equal(drawbar_tractor_preset_get(e[i].tractor, &tf.tractor), DRAWBAR_OK);
        tf.has_engine = 1;
        tf.engine = e[i].engine;
        tf.gearbox = e[i].gearbox;
        roundtrip_tractor(&tf, NULL, e[i].tractor);
        /* the same engine with a fuel map, and with 2wd, a wheel model and
         * every [ballast] key */
        drawbar_engine *m = &tf.engine;
        m->fuel_model = DRAWBAR_FUEL_MAP;
        m->map_nomega = 3;
        m->map_ntorque = 2;
        const double om[3] = {100.0, 150.0, 230.0}, tq[2] = {200.0, 900.0};
        for (int r = 0; r < 3; r++) {
            m->map_omega[r] = om[r];
            for (int c = 0; c < 2; c++)
                m->map_sfc[r * 2 + c] = (230.0 + 7.0 * r + 3.0 * c) / 3.6e9;
        }
        memcpy(m->map_torque, tq, sizeof tq);
        m->fuel_density = 0.8351e3;
        tf.tractor.drive = DRAWBAR_DRIVE_2WD;
        tf.tractor.wheel_model = DRAWBAR_WHEEL_BRIXIUS;
        tf.has_ballast = 1;
        drawbar_ballast_file *b = &tf.ballast;
        b->has_front_carrier = b->has_rear_ballast = 1;
        b->has_max_mass = b->has_min_front_share = 1;
        b->front_carrier = 1.1;
        b->rear_ballast = 0.3;
        b->max_mass = 12345.6;
        b->min_front_share = 0.2;
        b->has_profile = b->profile = 1;
        b->has_tyre_table[1] = 1;
        b->tyre_table[1].npoints = 3;
        for (int k = 0; k < 3; k++) {
            b->tyre_table[1].pressure[k] = 0.8e5 + 0.4e5 * k;
            b->tyre_table[1].load[k] = (3150.0 + 700.0 * k) * DRAWBAR_G;
        }
        /* the strength per horizon: a given topsoil, an estimated subsoil
         * (fine, 1.5 g/cm3, 15 %), a deep one without end; then instead
         * the one strength max_subsoil_stress (the two exclude each other) */
        drawbar_soil_strength_init(&b->soil_strength);
        assert_int_equal(drawbar_soil_strength_add(&b->soil_strength, 0.3, 41.25e3, NULL),
                         DRAWBAR_OK);
        assert_int_equal(drawbar_soil_strength_add_estimate(&b->soil_strength, 0.65,
                             DRAWBAR_TEXTURE_EU_FINE, 1500.0, 0.15, NULL), DRAWBAR_OK);
        assert_int_equal(drawbar_soil_strength_add(&b->soil_strength, 0.0, 123456.7, NULL),
                         DRAWBAR_OK);
        b->has_soil_strength = 1;
        roundtrip_tractor(&tf, NULL, "map");
        b->has_soil_strength = 0;
        b->has_max_subsoil_stress = 1;
        b->max_subsoil_stress = 81.3e3;
        roundtrip_tractor(&tf, NULL, "map");
    }
}

static void test_soil_presets(void **state)
{
    (void)state;
    size_t n;
    const drawbar_soil_preset *p = drawbar_soil_presets(&n);
    for (size_t i = 0; i < n; i++) {
        drawbar_soil s, back;
        drawbar_error err = DRAWBAR_ERROR_INIT;
        assert_int_equal(drawbar_soil_load(p[i].name, &s, &err), DRAWBAR_OK);
        for (int with_preset = 0; with_preset < 2; with_preset++) {
            char *text = NULL;
            size_t len = 0;
            FILE *f = open_memstream(&text, &len);
            assert_non_null(f);
            assert_int_equal(drawbar_soil_write(f, &s, with_preset ? &p[i] : NULL, &err),
                             DRAWBAR_OK);
            assert_int_equal(fclose(f), 0);
            memset(&back, 0, sizeof back);
            assert_int_equal(drawbar_soil_read_buffer(text, len, "s.ini", &back, &err),
                             DRAWBAR_OK);
            assert_true(io_same_soil(&s, &back));
            f = tmpfile();
            assert_non_null(f);
            fwrite(text, 1, len, f);
            rewind(f);
            memset(&back, 0, sizeof back);
            assert_int_equal(drawbar_soil_read_file(f, "s.ini", &back, &err), DRAWBAR_OK);
            fclose(f);
            assert_true(io_same_soil(&s, &back));
            free(text);
        }
    }
}

/* A valid tractor without [ballast] (14 lines). */
#define GOOD_TRACTOR_B                                                        \
    "[tractor]\nW = 87.2 kN\nB = 2.88 m\nK_M = 0.58\nh = 0.56 m\n"         \
    "L = 6.59 %\neta_tr = 0.867\n[front_tyres]\nr = 0.702 m\n"             \
    "b = 0.6 m\n[rear_tyres]\nr = 0.85 m\nb = 0.75 m\n"

/* drawbar_ballast_file_options: no section gives the two defaults; each
 * key of a section lands in its option, the rest keep their defaults, and
 * the tyre tables and stress limit are the same in both outputs. */
static void test_ballast_file_options(void **state)
{
    (void)state;
    drawbar_ballast_options bo, bo_def;
    drawbar_tyre_pressure_options po, po_def;
    drawbar_ballast_options_default(&bo_def);
    drawbar_tyre_pressure_options_default(&po_def);
    drawbar_ballast_file_options(NULL, &bo, &po);
    assert_memory_equal(&bo, &bo_def, sizeof bo);
    assert_memory_equal(&po, &po_def, sizeof po);
    const char t[] = "[tractor]\nW = 87.2 kN\nB = 2.88 m\nK_M = 0.58\nh = 0.56 m\n"
                     "L = 6.59 %\neta_tr = 0.867\n[front_tyres]\nr = 0.702 m\n"
                     "b = 0.6 m\n[rear_tyres]\nr = 0.85 m\nb = 0.75 m\n"
                     "[ballast]\nrear_ballast = 0.4 m\nmax_mass = 11000 kg\n"
                     "tyre_table_rear = 0.8bar:3150kg, 1.6bar:4500kg\n"
                     "max_subsoil_stress = 80 kPa\n";
    drawbar_tractor_file tf;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_tractor_file_read_buffer(t, sizeof t - 1, "b", &tf, &err),
                     DRAWBAR_OK);
    assert_true(tf.has_ballast);
    drawbar_ballast_file_options(&tf.ballast, &bo, &po);
    assert_true(bo.rear_arm == 0.4);
    assert_true(bo.max_mass == 11000.0);
    assert_true(bo.front_arm == bo_def.front_arm);
    assert_true(bo.min_front_share == bo_def.min_front_share);
    assert_true(bo.stress.sigma_max == 80e3 && po.stress.sigma_max == 80e3);
    assert_true(bo.stress.z == bo_def.stress.z && bo.stress.v == bo_def.stress.v);
    assert_int_equal(po.table[1].npoints, 2);
    assert_true(po.table[1].pressure[1] == 1.6e5);
    assert_memory_equal(&po.table[0], &po_def.table[0], sizeof po.table[0]);
    for (int k = 0; k < 2; k++)
        assert_memory_equal(&bo.tyre_table[k], &po.table[k], sizeof po.table[k]);

    /* soil_strength: the limit is the strength at the default depth 0.5 m
     * (the horizon 0.3 .. 0.6 m, 70 kPa: on neither boundary); horizons
     * ending above 0.5 m (no limit there), with max_subsoil_stress, or out
     * of order: errors */
    static const char *const strength[] = {
        "soil_strength = 0.3m:40kPa, 0.6m:70kPa, 110kPa\n",
        "max_subsoil_stress = 80 kPa\nsoil_strength = 40kPa\n",
        "soil_strength = 40kPa\nmax_subsoil_stress = 80 kPa\n",
        "soil_strength = 0.3m:40kPa,0.2m:60kPa\n",
        "soil_strength = 0.3m:40kPa\n"};
    static const char *const why[5] = {
        NULL, "not both", "not both", "horizon 2 ('0.2m:60kPa')",
        "the horizons end above the advice's stress depth 0.5 m"};
    for (int i = 0; i < 5; i++) {
        char text[1024];
        snprintf(text, sizeof text, "%s[ballast]\n%s", GOOD_TRACTOR_B, strength[i]);
        drawbar_error e = DRAWBAR_ERROR_INIT;
        int rc = drawbar_tractor_file_read_buffer(text, strlen(text), "s.ini", &tf, &e);
        if (i >= 1) {
            assert_int_equal(rc, DRAWBAR_EINVAL);
            assert_int_equal(e.line, i >= 3 ? 15 : 16);
            assert_string_equal(e.key, i == 2 ? "max_subsoil_stress" : "soil_strength");
            assert_non_null(strstr(e.message, why[i]));
            continue;
        }
        assert_int_equal(rc, DRAWBAR_OK);
        assert_true(tf.ballast.has_soil_strength);
        drawbar_ballast_file_options(&tf.ballast, &bo, &po);
        assert_true(bo.stress.sigma_max == 70e3 && po.stress.sigma_max == 70e3);
    }
}

/* ---- the rules of the INI reader, with every field of the error ---------- */

#define GOOD_TRACTOR                                                          \
    "[tractor]\nW = 87.2 kN\nB = 2.88 m\nK_M = 0.58\nh = 0.56 m\n"         \
    "L = 6.59 %\neta_tr = 0.867\n"                                          \
    "[front_tyres]\nr = 0.702 m\nb = 0.600 m\n"                            \
    "[rear_tyres]\nr = 0.900 m\nb = 0.750 m\n"

static void expect(const char *text, size_t len, int line, const char *key,
                   const char *value, const char *piece)
{
    drawbar_tractor_file tf;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    int st = drawbar_tractor_file_read_buffer(text, len, "x.ini", &tf, &err);
    assert_int_equal(st, DRAWBAR_EINVAL);
    assert_int_equal(err.status, DRAWBAR_EINVAL);
    assert_string_equal(err.file, "x.ini");
    assert_int_equal(err.line, line);
    assert_string_equal(err.key, key);
    assert_string_equal(err.value, value);
    if (!strstr(err.message, piece))
        fail_msg("'%s' lacks '%s'", err.message, piece);
    char prefix[64];
    snprintf(prefix, sizeof prefix, "x.ini:%d: ", line);
    assert_int_equal(strncmp(err.message, prefix, strlen(prefix)), 0);
}

static void test_rules(void **state)
{
    (void)state;
    const char dup[] = GOOD_TRACTOR "[tractor]\n";
    expect(dup, sizeof dup - 1, 14, "", "",
           "[tractor]: duplicated section (first at line 1)");
    const char dupkey[] = "[tractor]\nW = 87.2 kN\nW = 80 kN\n";
    expect(dupkey, sizeof dupkey - 1, 3, "W", "80 kN",
           "W: duplicated key (first given at line 2)");
    const char unk[] = GOOD_TRACTOR "[tractr]\n";
    expect(unk, sizeof unk - 1, 14, "", "[tractr]",
           "[tractr]: unknown section (did you mean [tractor]?)");
    const char utf[] = "[tractor]\nW = 87.2 k\xc3N\n";
    expect(utf, sizeof utf - 1, 2, "", "", "invalid byte 0xc3 at column 11");
    const char nul[] = "[tractor]\n; x\nW = 8\0 kN\n";
    expect(nul, sizeof nul - 1, 3, "", "", "NUL byte in the file");
    const char nan[] = "[tractor]\nW = nan\n";
    expect(nan, sizeof nan - 1, 2, "W", "nan", "NaN and infinity are not allowed");
    const char drv[] = "[tractor]\ndrive = 4wd\n";
    expect(drv, sizeof drv - 1, 2, "drive", "4wd", "'4wd' is not a drive mode");
    const char eng[] = GOOD_TRACTOR "[engine]\nspeeds = 1000, 2000 rpm\nspedes = 1\n";
    expect(eng, sizeof eng - 1, 16, "spedes", "", "unknown key in [engine]");
    const char bal[] = GOOD_TRACTOR "[ballast]\nmax_mass = 12 kN\n";
    expect(bal, sizeof bal - 1, 15, "max_mass", "12 kN", "unknown unit 'kN' (allowed for a mass");
    /* over-size: one byte above DRAWBAR_IO_FILE_MAX */
    size_t big = (size_t)DRAWBAR_IO_FILE_MAX + 1;
    char *huge = malloc(big);
    assert_non_null(huge);
    memset(huge, '\n', big);
    drawbar_tractor_file tf;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_tractor_file_read_buffer(huge, big, "x.ini", &tf, &err),
                     DRAWBAR_EINVAL);
    assert_string_equal(err.file, "x.ini");
    assert_non_null(strstr(err.message, "file too large (more than 1048576 bytes)"));
    /* the same through a FILE *: reading stops after the cap */
    FILE *f = tmpfile();
    assert_non_null(f);
    assert_int_equal(fwrite(huge, 1, big, f), big);
    rewind(f);
    assert_int_equal(drawbar_tractor_file_read_file(f, "x.ini", &tf, &err), DRAWBAR_EINVAL);
    assert_non_null(strstr(err.message, "file too large"));
    assert_true(err.line > 1);
    fclose(f);
    free(huge);
}

/* A calibrated soil file with a long data path in a comment reads back, and
 * so does a tractor file with a comment line of DRAWBAR_IO_LINE_MAX
 * characters; one character more is an error on that line. */
static void test_long_lines(void **state)
{
    (void)state;
    drawbar_soil s, back;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_soil_load("tilled-loam", &s, &err), DRAWBAR_OK);
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    assert_non_null(f);
    fprintf(f, "# calibrated from /");
    for (int i = 0; i < 400; i++)
        fprintf(f, "field-campaign-%03d/", i);
    fprintf(f, "tests.csv\n");
    assert_int_equal(drawbar_soil_write(f, &s, NULL, &err), DRAWBAR_OK);
    assert_int_equal(fclose(f), 0);
    assert_true(len > 8000);
    assert_int_equal(drawbar_soil_read_buffer(text, len, "cal.ini", &back, &err), DRAWBAR_OK);
    assert_true(io_same_soil(&s, &back));
    free(text);

    size_t n = DRAWBAR_IO_LINE_MAX;
    size_t good = sizeof GOOD_TRACTOR - 1;
    char *buf = malloc(good + n + 3);
    assert_non_null(buf);
    memcpy(buf, GOOD_TRACTOR, good);
    buf[good] = '#';
    memset(buf + good + 1, 'x', n - 1);
    buf[good + n] = '\n';
    drawbar_tractor_file tf;
    assert_int_equal(drawbar_tractor_file_read_buffer(buf, good + n + 1, "l.ini", &tf, &err),
                     DRAWBAR_OK);
    buf[good + n] = 'x';
    buf[good + n + 1] = '\r';
    buf[good + n + 2] = '\n';
    assert_int_equal(drawbar_tractor_file_read_buffer(buf, good + n + 3, "l.ini", &tf, &err),
                     DRAWBAR_EINVAL);
    assert_int_equal(err.line, 14);
    assert_non_null(strstr(err.message, "line too long (65537 characters): at most 65536"));
    free(buf);
}

/* drive: read, written, read back; --set drive; the default is mfwd. */
static void test_drive(void **state)
{
    (void)state;
    const char text[] = GOOD_TRACTOR;
    char with[sizeof text + 32];
    snprintf(with, sizeof with, "[tractor]\ndrive = 2wd\n%s", text + 10);
    drawbar_tractor_file tf, back;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    assert_int_equal(drawbar_tractor_file_read_buffer(text, sizeof text - 1, "a", &tf, &err),
                     DRAWBAR_OK);
    assert_int_equal(tf.tractor.drive, DRAWBAR_DRIVE_MFWD);
    assert_int_equal(drawbar_tractor_file_read_buffer(with, strlen(with), "b", &tf, &err),
                     DRAWBAR_OK);
    assert_int_equal(tf.tractor.drive, DRAWBAR_DRIVE_2WD);
    size_t len = 0;
    char *out = write_tf(&tf, NULL, &len);
    assert_non_null(strstr(out, "\ndrive = 2wd\n"));
    assert_int_equal(drawbar_tractor_file_read_buffer(out, len, "c", &back, &err), DRAWBAR_OK);
    assert_int_equal(back.tractor.drive, DRAWBAR_DRIVE_2WD);
    assert_true(io_same_tractor_file(&tf, &back));
    free(out);
    drawbar_soil f1, r1;
    assert_int_equal(drawbar_soil_load("lete-sand", &f1, &err), DRAWBAR_OK);
    r1 = f1;
    assert_int_equal(drawbar_apply_set("drive=mfwd", &back.tractor, &f1, &r1, &err),
                     DRAWBAR_OK);
    assert_int_equal(back.tractor.drive, DRAWBAR_DRIVE_MFWD);
    assert_int_equal(drawbar_apply_set("drive=awd", &back.tractor, &f1, &r1, &err),
                     DRAWBAR_EINVAL);
    assert_string_equal(err.file, "--set");
    assert_string_equal(err.key, "drive");
    assert_string_equal(err.value, "awd");
    assert_string_equal(err.message,
                        "--set: drive: 'awd' is not a drive mode: allowed mfwd, 2wd");
    assert_string_equal(drawbar_drive_name(DRAWBAR_DRIVE_2WD), "2wd");
    assert_int_equal(drawbar_drive_index("MFWD"), DRAWBAR_DRIVE_MFWD);
    assert_int_equal(drawbar_drive_index("4wd"), -1);
}

/* The defaults the readers apply: tau_tr = 100, c_3 = -0.125, tyre geometry
 * from a designation. */
static void test_defaults(void **state)
{
    (void)state;
    drawbar_tractor_file tf;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    const char t[] = "[tractor]\nW = 87.2 kN\nB = 2.88 m\nK_M = 0.58\nh = 0.56 m\n"
                     "L = 6.59 %\neta_tr = 0.867\n[front_tyres]\nr = 0.702 m\n"
                     "b = 0.6 m\n[rear_tyres]\nr = 0.85 m\ndesignation = 600/65R38\n";
    assert_int_equal(drawbar_tractor_file_read_buffer(t, sizeof t - 1, "d", &tf, &err),
                     DRAWBAR_OK);
    assert_true(tf.tractor.tau_tr == 100.0);
    assert_true(tf.tractor.b_r == 0.6);
    assert_true(tf.tractor.d_r == 38 * 0.0254 + 2.0 * (65 * 1e-2) * (600 * 1e-3));
    assert_false(tf.has_engine);
    assert_false(tf.has_ballast);
    drawbar_soil s;
    const char so[] = "[soil]\nn = 0.8\nk_c = 1e5\nk_phi = 1e6\nc = 1 kPa\n"
                      "phi = 30 deg\nj_0 = 10 mm\nc_1 = 0.2\nc_2 = 0.3\n";
    assert_int_equal(drawbar_soil_read_buffer(so, sizeof so - 1, "s", &s, &err), DRAWBAR_OK);
    assert_true(s.c_3 == -0.125);
}

static int setup(void **state)
{
    (void)state;
    snprintf(tmpdir, sizeof tmpdir, "/tmp/drawbar_test_io_XXXXXX");
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    char path[512];
    snprintf(path, sizeof path, "%s/t.ini", tmpdir);
    remove(path);
    return rmdir(tmpdir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tractor_presets),
        cmocka_unit_test(test_engine_presets),
        cmocka_unit_test(test_soil_presets),
        cmocka_unit_test(test_ballast_file_options),
        cmocka_unit_test(test_rules),
        cmocka_unit_test(test_long_lines),
        cmocka_unit_test(test_drive),
        cmocka_unit_test(test_defaults),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
