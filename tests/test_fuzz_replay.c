/*
 * test_fuzz_replay.c -- every fuzz target (fuzz/fuzz_*.c) run once on its
 * seed corpus (fuzz/corpus/TARGET/) and on the inputs that once crashed it
 * (fuzz/regress/TARGET/), in the normal build, under ASan + UBSan and
 * under valgrind.  A fuzz crash becomes a regression test by saving the
 * crashing input under fuzz/regress/TARGET/ with a name that says what it
 * was; the property checks of the targets (FUZZ_ASSERT) abort, which fails
 * this test.
 *
 * The targets are compiled into this file with their entry point renamed,
 * so no clang or libFuzzer is needed here.
 */
#define _POSIX_C_SOURCE 200809L /* opendir, readdir */

#include <dirent.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#define LLVMFuzzerTestOneInput fuzz_ini_tractor_one
#include "../fuzz/fuzz_ini_tractor.c"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput fuzz_ini_soil_one
#include "../fuzz/fuzz_ini_soil.c"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput fuzz_units_one
#include "../fuzz/fuzz_units.c"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput fuzz_args_one
#include "../fuzz/fuzz_args.c"
#undef LLVMFuzzerTestOneInput
#define LLVMFuzzerTestOneInput fuzz_testdata_one
#include "../fuzz/fuzz_testdata.c"
#undef LLVMFuzzerTestOneInput

typedef int (*fuzz_fn)(const uint8_t *, size_t);

/* The source tree: $DRAWBAR_SOURCE_DIR (set by CTest), else the parent of
 * this file's directory. */
static void source_dir(char *buf, size_t len)
{
    const char *env = getenv("DRAWBAR_SOURCE_DIR");
    if (env && *env) {
        snprintf(buf, len, "%s", env);
        return;
    }
    snprintf(buf, len, "%s", __FILE__);
    for (int k = 0; k < 2; k++) {
        char *slash = strrchr(buf, '/');
        if (slash)
            *slash = '\0';
        else
            snprintf(buf, len, "..");
    }
}

static uint8_t *read_all(const char *path, size_t *size)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    size_t cap = 4096, n = 0;
    uint8_t *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n == cap) {
            uint8_t *bigger = realloc(buf, cap * 2);
            if (!bigger) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = bigger;
            cap *= 2;
        }
    }
    fclose(f);
    *size = n;
    return buf;
}

/* Run fn on every regular file of dir; returns how many, -1 if the folder
 * cannot be read. */
static int replay_dir(const char *dir, fuzz_fn fn)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int count = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (e->d_name[0] == '.' || !strcmp(e->d_name, "README.md"))
            continue;
        char path[4096];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        size_t size = 0;
        uint8_t *data = read_all(path, &size);
        if (!data)
            continue; /* a subfolder */
        fn(data, size);
        free(data);
        count++;
    }
    closedir(d);
    return count;
}

static void replay(const char *target, fuzz_fn fn)
{
    char root[3000], dir[4096];
    source_dir(root, sizeof root);
    snprintf(dir, sizeof dir, "%s/fuzz/corpus/%s", root, target);
    int seeds = replay_dir(dir, fn);
    if (seeds <= 0) {
        print_error("%s: no seed corpus in %s\n", target, dir);
        fail();
    }
    snprintf(dir, sizeof dir, "%s/fuzz/regress/%s", root, target);
    int regress = replay_dir(dir, fn); /* -1: no regressions yet */
    print_message("%s: %d seeds, %d regression inputs\n", target, seeds,
                  regress > 0 ? regress : 0);
}

static void test_ini_tractor(void **state)
{
    (void)state;
    replay("fuzz_ini_tractor", fuzz_ini_tractor_one);
}

static void test_ini_soil(void **state)
{
    (void)state;
    replay("fuzz_ini_soil", fuzz_ini_soil_one);
}

static void test_units(void **state)
{
    (void)state;
    replay("fuzz_units", fuzz_units_one);
}

static void test_args(void **state)
{
    (void)state;
    replay("fuzz_args", fuzz_args_one);
}

static void test_testdata(void **state)
{
    (void)state;
    replay("fuzz_testdata", fuzz_testdata_one);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ini_tractor),
        cmocka_unit_test(test_ini_soil),
        cmocka_unit_test(test_units),
        cmocka_unit_test(test_args),
        cmocka_unit_test(test_testdata),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
