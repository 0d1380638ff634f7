/*
 * error.c -- filling drawbar_error reports (see drawbar.h).
 */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "internal.h"

void drawbar_error_init(drawbar_error *err)
{
    if (err == NULL)
        return;
    memset(err, 0, sizeof *err);
    err->status = DRAWBAR_OK;
}

/* Copy src into dst (size n), cut at a UTF-8 character boundary. */
void dbi_copy_text(char *dst, size_t n, const char *src)
{
    size_t len;
    if (n == 0)
        return;
    if (src == NULL)
        src = "";
    len = strlen(src);
    if (len >= n) {
        len = n - 1;
        /* do not end inside a multi-byte character */
        while (len > 0 && ((unsigned char)src[len] & 0xC0) == 0x80)
            len--;
    }
    memcpy(dst, src, len);
    dst[len] = '\0';
}

int dbi_error_vset(drawbar_error *err, int status, const char *file, int line,
                   const char *key, const char *value, const char *fmt,
                   va_list ap)
{
    char what[DRAWBAR_ERROR_MESSAGE_MAX];
    char *m;
    size_t n, used = 0;
    int k;

    if (err == NULL)
        return status;
    err->status = status;
    dbi_copy_text(err->file, sizeof err->file, file);
    err->line = line;
    dbi_copy_text(err->key, sizeof err->key, key);
    dbi_copy_text(err->value, sizeof err->value, value);
    (void)vsnprintf(what, sizeof what, fmt, ap);

    m = err->message;
    n = sizeof err->message;
    m[0] = '\0';
    if (file != NULL && file[0] != '\0') {
        k = line > 0 ? snprintf(m, n, "%s:%d: ", file, line)
                     : snprintf(m, n, "%s: ", file);
        used = k > 0 && (size_t)k < n ? (size_t)k : n - 1;
    }
    if (key != NULL && key[0] != '\0' && used < n - 1) {
        k = snprintf(m + used, n - used, "%s: ", key);
        used += k > 0 && (size_t)k < n - used ? (size_t)k : n - used - 1;
    }
    if (used < n - 1)
        dbi_copy_text(m + used, n - used, what);
    return status;
}

int dbi_error_set(drawbar_error *err, int status, const char *file, int line,
                  const char *key, const char *value, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    status = dbi_error_vset(err, status, file, line, key, value, fmt, ap);
    va_end(ap);
    return status;
}
