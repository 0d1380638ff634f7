/*
 * fuzz_units.c -- quantities with units (drawbar_quantity_parse) and pulls
 * (drawbar_pull_parse: a force or a fraction of the weight such as "0.3W") on
 * arbitrary text.
 *
 * Input layout: byte 0 picks the dimension (one of the twelve, or an
 * unknown one), byte 1 the size of the message buffer (0: none, otherwise
 * a heap buffer of exactly that size, so that ASan sees any write past
 * it), the rest is the text.
 *
 * The same text is also read as a soil strength per horizon
 * (drawbar_soil_strength_parse, "0.3m:40kPa,fine:1.5g/cm3:20%").
 *
 * Properties: a value accepted is finite; a rejected one leaves a
 * NUL-terminated message inside the buffer, non-empty when there is room;
 * a strength accepted passes drawbar_soil_strength_check, and its text
 * (drawbar_soil_strength_format) reads back to the same horizons, bit for
 * bit.
 */
#include "fuzz_common.h"

#include "drawbar_io.h"

static const char *const fuzz_dimensions[] = {
    "length", "force",  "mass",          "pressure", "angle",
    "ratio",  "speed",  "angular_speed", "torque",   "power",
    "none",   "modulus", "density", "no-such-dimension"};
#define FUZZ_NDIM (sizeof fuzz_dimensions / sizeof fuzz_dimensions[0])

static void check_message(int rc, const drawbar_error *err)
{
    if (rc == DRAWBAR_OK)
        return;
    FUZZ_ASSERT(err->status == rc);
    FUZZ_ASSERT(fuzz_message_ok(err->message, sizeof err->message));
}

/* The text as a soil strength per horizon: accepted ones are valid and
 * round-trip through their text. */
static void check_strength(const char *text, drawbar_error *err)
{
    drawbar_soil_strength s, back;
    int rc = drawbar_soil_strength_parse(text, &s, err);
    FUZZ_ASSERT(rc == DRAWBAR_OK || rc == DRAWBAR_EINVAL);
    if (err)
        check_message(rc, err);
    if (rc != DRAWBAR_OK)
        return;
    FUZZ_ASSERT(drawbar_soil_strength_check(&s, NULL) == DRAWBAR_OK);
    char buf[DRAWBAR_SOIL_STRENGTH_TEXT_MAX];
    int n = drawbar_soil_strength_format(&s, buf, sizeof buf);
    FUZZ_ASSERT(n > 0 && (size_t)n < sizeof buf);
    FUZZ_ASSERT(drawbar_soil_strength_parse(buf, &back, NULL) == DRAWBAR_OK);
    FUZZ_ASSERT(back.n == s.n);
    for (int i = 0; i < s.n; i++)
        FUZZ_ASSERT(back.h[i].bottom == s.h[i].bottom
                    && back.h[i].sigma_pc == s.h[i].sigma_pc
                    && back.h[i].texture == s.h[i].texture
                    && back.h[i].rho_d == s.h[i].rho_d
                    && back.h[i].w == s.h[i].w);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2)
        return 0;
    const char *dim = fuzz_dimensions[data[0] % FUZZ_NDIM];
    int with_err = data[1] & 1; /* also without a report (NULL) */
    char *text = fuzz_strndup(data + 2, size - 2);
    drawbar_error e = DRAWBAR_ERROR_INIT;
    drawbar_error *err = with_err ? &e : NULL;

    double si = NAN;
    int rc = drawbar_quantity_parse(text, dim, &si, err);
    FUZZ_ASSERT(rc == DRAWBAR_OK || rc == DRAWBAR_EINVAL);
    if (rc == DRAWBAR_OK)
        FUZZ_ASSERT(isfinite(si));
    if (err)
        check_message(rc, err);
    FUZZ_ASSERT(drawbar_units_for(dim) != NULL);

    /* The same text as a pull of the standard tractor (W = 87.2 kN). */
    double F = NAN;
    rc = drawbar_pull_parse(text, 87.2e3, &F, err);
    FUZZ_ASSERT(rc == DRAWBAR_OK || rc == DRAWBAR_EINVAL);
    if (rc == DRAWBAR_OK)
        FUZZ_ASSERT(isfinite(F));
    if (err)
        check_message(rc, err);
    check_strength(text, err);
    free(text);
    return 0;
}
