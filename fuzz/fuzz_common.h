/*
 * fuzz_common.h -- what the fuzz targets share: turning the fuzzer's bytes
 * into a file (the INI readers take a path), a NUL-terminated string, and
 * an assertion that aborts (libFuzzer reports an abort as a crash, and the
 * corpus replay test tests/test_fuzz_replay.c fails on it).
 *
 * Every target is an ordinary C11 file defining LLVMFuzzerTestOneInput: it
 * links with -fsanitize=fuzzer (fuzz/build.sh) and is also compiled into
 * tests/test_fuzz_replay.c, which runs the seed corpora and the regression
 * inputs under every build (normal, ASan + UBSan, valgrind).
 */
#ifndef DRAWBAR_FUZZ_COMMON_H
#define DRAWBAR_FUZZ_COMMON_H

#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* mkstemp, access */
#endif

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "drawbar.h"

#define FUZZ_ASSERT(cond)                                                     \
    do {                                                                      \
        if (!(cond)) {                                                        \
            fprintf(stderr, "%s:%d: fuzz property violated: %s\n", __FILE__,  \
                    __LINE__, #cond);                                         \
            abort();                                                          \
        }                                                                     \
    } while (0)

/* A scratch file of our own, created once per process and slot (0, 1) and
 * removed at exit; its name never matches a preset. */
static char fuzz_paths[2][64];

static inline void fuzz_remove_files(void)
{
    for (int i = 0; i < 2; i++)
        if (fuzz_paths[i][0])
            remove(fuzz_paths[i]);
}

static inline const char *fuzz_path(int slot)
{
    if (!fuzz_paths[slot][0]) {
        const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        snprintf(fuzz_paths[slot], sizeof fuzz_paths[slot],
                 "%s/drawbar-fuzz-XXXXXX", dir);
        int fd = mkstemp(fuzz_paths[slot]);
        FUZZ_ASSERT(fd >= 0);
        close(fd);
        static int registered;
        if (!registered) {
            registered = 1;
            atexit(fuzz_remove_files);
        }
    }
    return fuzz_paths[slot];
}

/* Write the bytes into scratch file slot and return its path. */
static inline const char *fuzz_write_file(int slot, const uint8_t *data, size_t size)
{
    const char *path = fuzz_path(slot);
    FILE *f = fopen(path, "wb");
    FUZZ_ASSERT(f != NULL);
    FUZZ_ASSERT(size == 0 || fwrite(data, 1, size, f) == size);
    FUZZ_ASSERT(fclose(f) == 0);
    return path;
}

/* A heap copy of the bytes with a terminating NUL (ASan sees overreads). */
static inline char *fuzz_strndup(const uint8_t *data, size_t size)
{
    char *s = malloc(size + 1);
    FUZZ_ASSERT(s != NULL);
    if (size)
        memcpy(s, data, size);
    s[size] = '\0';
    return s;
}

/* 1 when every double of the array is finite. */
static inline int fuzz_all_finite(const double *x, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

/* The message of a failed read: non-empty and NUL-terminated in its
 * buffer. */
static inline int fuzz_message_ok(const char *msg, size_t size)
{
    return msg[0] != '\0' && memchr(msg, '\0', size) != NULL;
}

/*
 * Solve the tractor on the soil at the pull F (N) and check the library's
 * promise: a documented status, and a point that is verified (residuals
 * below the tolerance) and free of NaN and Inf when the status is OK, or a
 * finite traction limit below F with DRAWBAR_ENOEQUIL.
 */
static inline void fuzz_check_solve(const drawbar_tractor *t, const drawbar_soil *s,
                             double F)
{
    static drawbar_solver *ws;
    if (!ws) {
        ws = drawbar_solver_alloc(NULL);
        FUZZ_ASSERT(ws != NULL);
    }
    drawbar_point p;
    memset(&p, 0, sizeof p);
    int rc = drawbar_solve(ws, t, s, s, F, NULL, &p);
    FUZZ_ASSERT(rc == DRAWBAR_OK || rc == DRAWBAR_EINVAL ||
                rc == DRAWBAR_ENOEQUIL || rc == DRAWBAR_ENOCONV ||
                rc == DRAWBAR_ERANGE || rc == DRAWBAR_EPHYS);
    if (rc == DRAWBAR_OK) {
        double v[] = {p.F_DP, p.s_f, p.s_r, p.theta_1f, p.theta_1r,
                      p.theta_mf, p.theta_mr, p.theta_2f, p.theta_2r,
                      p.z_f, p.z_r, p.H_f, p.V_f, p.M_f, p.H_r, p.V_r,
                      p.M_r, p.K_T, p.eta_M, p.eta_T};
        FUZZ_ASSERT(fuzz_all_finite(v, sizeof v / sizeof v[0]));
        FUZZ_ASSERT(!p.K_P_defined || (isfinite(p.K_P) && isfinite(p.eta_S)));
        for (int i = 0; i < 3; i++)
            FUZZ_ASSERT(fabs(p.residual[i]) < 1e-10);
    } else if (rc == DRAWBAR_ENOEQUIL) {
        FUZZ_ASSERT(isfinite(p.F_DP) && p.F_DP < F);
    }
}

#endif
