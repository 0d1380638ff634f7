/*
 * fuzz_ini_tractor.c -- the tractor INI reader (cli_load_tractor) on
 * arbitrary bytes.
 *
 * Properties checked beyond "no crash, no hang, no sanitizer report":
 *  - a rejected file has a message;
 *  - an accepted tractor passes drawbar_tractor_check, is written by
 *    cli_write_tractor_ini and read back bit for bit;
 *  - it solves at 0.25 W on LETE sand to a documented status (verified,
 *    finite point when OK).
 */
#include "fuzz_common.h"

#include "input.h"

static int same_tractor(const drawbar_tractor *a, const drawbar_tractor *b)
{
    return a->W == b->W && a->B == b->B && a->K_M == b->K_M &&
           a->r_f == b->r_f && a->r_r == b->r_r && a->b_f == b->b_f &&
           a->b_r == b->b_r && a->h == b->h && a->L == b->L &&
           a->eta_tr == b->eta_tr && a->tau_tr == b->tau_tr &&
           a->drive == b->drive;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write_file(0, data, size);
    drawbar_tractor t;
    cli_error err;
    memset(&t, 0, sizeof t);
    memset(&err, 0, sizeof err);
    if (cli_load_tractor(path, &t, &err) != 0) {
        FUZZ_ASSERT(fuzz_message_ok(err.msg, sizeof err.msg));
        return 0;
    }
    FUZZ_ASSERT(drawbar_tractor_check(&t, NULL) == DRAWBAR_OK);

    const char *copy = fuzz_path(1);
    FILE *f = fopen(copy, "w");
    FUZZ_ASSERT(f != NULL);
    FUZZ_ASSERT(cli_write_tractor_ini(f, &t, NULL) == 0);
    FUZZ_ASSERT(fclose(f) == 0);
    drawbar_tractor back;
    memset(&back, 0, sizeof back);
    FUZZ_ASSERT(cli_load_tractor(copy, &back, &err) == 0);
    FUZZ_ASSERT(same_tractor(&t, &back));

    drawbar_soil sand;
    FUZZ_ASSERT(drawbar_soil_preset_get("lete-sand", &sand) == DRAWBAR_OK);
    fuzz_check_solve(&t, &sand, 0.25 * t.W);
    return 0;
}
