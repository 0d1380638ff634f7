/*
 * fuzz_ini_tractor.c -- the library's tractor-file reader
 * (drawbar_tractor_file_read_buffer) on arbitrary bytes.
 *
 * Properties checked beyond "no crash, no hang, no sanitizer report":
 *  - a rejected file has a message and a status;
 *  - an accepted tractor passes drawbar_tractor_check, is written by
 *    drawbar_tractor_file_write and read back bit for bit (every section);
 *  - it solves at 0.25 W on LETE sand to a documented status (verified,
 *    finite point when OK).
 */
#include "fuzz_common.h"

#include "drawbar_io.h"
#include "../tests/io_same.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    drawbar_tractor_file tf;
    drawbar_error err = DRAWBAR_ERROR_INIT;
    if (drawbar_tractor_file_read_buffer((const char *)data, size, "fuzz.ini",
                                         &tf, &err) != DRAWBAR_OK) {
        FUZZ_ASSERT(err.status != DRAWBAR_OK);
        FUZZ_ASSERT(fuzz_message_ok(err.message, sizeof err.message));
        return 0;
    }
    FUZZ_ASSERT(drawbar_tractor_check(&tf.tractor, NULL) == DRAWBAR_OK);

    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    FUZZ_ASSERT(f != NULL);
    FUZZ_ASSERT(drawbar_tractor_file_write(f, &tf, NULL, &err) == DRAWBAR_OK);
    FUZZ_ASSERT(fclose(f) == 0);
    drawbar_tractor_file back;
    int rc = drawbar_tractor_file_read_buffer(text, len, "copy.ini", &back, &err);
    if (rc != DRAWBAR_OK)
        fprintf(stderr, "%s\n", err.message);
    FUZZ_ASSERT(rc == DRAWBAR_OK);
    FUZZ_ASSERT(io_same_tractor_file(&tf, &back));
    free(text);

    drawbar_soil sand;
    FUZZ_ASSERT(drawbar_soil_preset_get("lete-sand", &sand) == DRAWBAR_OK);
    fuzz_check_solve(&tf.tractor, &sand, 0.25 * tf.tractor.W);
    return 0;
}
