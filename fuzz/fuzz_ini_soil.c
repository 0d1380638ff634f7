/*
 * fuzz_ini_soil.c -- the library's soil-file reader
 * (drawbar_soil_read_buffer) on arbitrary bytes.
 *
 * Properties checked beyond "no crash, no hang, no sanitizer report":
 *  - a rejected file has a message and a status;
 *  - an accepted soil passes drawbar_soil_check, is written by
 *    drawbar_soil_write and read back bit for bit;
 *  - the standard tractor solves on it at 0.25 W to a documented status.
 */
#include "fuzz_common.h"

#include "drawbar_io.h"
#include "../tests/io_same.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    drawbar_soil s;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    if (drawbar_soil_read_buffer((const char *)data, size, "fuzz.ini", &s,
                                 &err) != DRAWBAR_OK) {
        FUZZ_ASSERT(err.status != DRAWBAR_OK);
        FUZZ_ASSERT(fuzz_message_ok(err.message, sizeof err.message));
        return 0;
    }
    FUZZ_ASSERT(drawbar_soil_check(&s, NULL) == DRAWBAR_OK);

    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    FUZZ_ASSERT(f != NULL);
    FUZZ_ASSERT(drawbar_soil_write(f, &s, NULL, &err) == DRAWBAR_OK);
    FUZZ_ASSERT(fclose(f) == 0);
    drawbar_soil back;
    FUZZ_ASSERT(drawbar_soil_read_buffer(text, len, "copy.ini", &back, &err)
                == DRAWBAR_OK);
    FUZZ_ASSERT(io_same_soil(&s, &back));
    free(text);

    drawbar_tractor t;
    FUZZ_ASSERT(drawbar_tractor_preset_get("standard", &t) == DRAWBAR_OK);
    fuzz_check_solve(&t, &s, 0.25 * t.W);
    return 0;
}
