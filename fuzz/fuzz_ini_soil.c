/*
 * fuzz_ini_soil.c -- the soil INI reader (cli_load_soil) on arbitrary
 * bytes.
 *
 * Properties checked beyond "no crash, no hang, no sanitizer report":
 *  - a rejected file has a message;
 *  - an accepted soil passes drawbar_soil_check, is written by
 *    cli_write_soil_ini and read back bit for bit;
 *  - the standard tractor solves on it at 0.25 W to a documented status
 *    (verified, finite point when OK): the solver on soils nobody chose.
 */
#include "fuzz_common.h"

#include "input.h"

static int same_soil(const drawbar_soil *a, const drawbar_soil *b)
{
    return a->n == b->n && a->k_c == b->k_c && a->k_phi == b->k_phi &&
           a->c == b->c && a->phi == b->phi && a->j_0 == b->j_0 &&
           a->c_1 == b->c_1 && a->c_2 == b->c_2 && a->c_3 == b->c_3;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_write_file(0, data, size);
    drawbar_soil s;
    cli_error err;
    memset(&s, 0, sizeof s);
    memset(&err, 0, sizeof err);
    if (cli_load_soil(path, &s, &err) != 0) {
        FUZZ_ASSERT(fuzz_message_ok(err.msg, sizeof err.msg));
        return 0;
    }
    FUZZ_ASSERT(drawbar_soil_check(&s, NULL) == DRAWBAR_OK);

    const char *copy = fuzz_path(1);
    FILE *f = fopen(copy, "w");
    FUZZ_ASSERT(f != NULL);
    FUZZ_ASSERT(cli_write_soil_ini(f, &s, NULL) == 0);
    FUZZ_ASSERT(fclose(f) == 0);
    drawbar_soil back;
    memset(&back, 0, sizeof back);
    FUZZ_ASSERT(cli_load_soil(copy, &back, &err) == 0);
    FUZZ_ASSERT(same_soil(&s, &back));

    drawbar_tractor t;
    FUZZ_ASSERT(drawbar_tractor_preset_get("standard", &t) == DRAWBAR_OK);
    fuzz_check_solve(&t, &s, 0.25 * t.W);
    return 0;
}
