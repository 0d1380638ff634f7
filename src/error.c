/*
 * error.c -- filling drawbar_error reports (see drawbar.h).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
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
void dbi_free_each(void *const *p, size_t n)
{
    for (size_t i = 0; i < n; i++)
        free(p[i]);
}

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

int dbi_error_num(drawbar_error *err, int status, const char *key,
                  double value, const char *fmt, ...)
{
    char v[64];
    va_list ap;
    if (err == NULL)
        return status;
    (void)snprintf(v, sizeof v, "%.15g", value);
    va_start(ap, fmt);
    status = dbi_error_vset(err, status, NULL, 0, key, v, fmt, ap);
    va_end(ap);
    return status;
}

int dbi_error_prefix(drawbar_error *err, int status, const char *fmt, ...)
{
    char all[2 * DRAWBAR_ERROR_MESSAGE_MAX];
    va_list ap;
    size_t n;
    if (err == NULL)
        return status;
    va_start(ap, fmt);
    (void)vsnprintf(all, DRAWBAR_ERROR_MESSAGE_MAX, fmt, ap);
    va_end(ap);
    n = strlen(all);
    memcpy(all + n, err->message, strlen(err->message) + 1);
    dbi_copy_text(err->message, sizeof err->message, all);
    err->status = status;
    return status;
}

const drawbar_error *drawbar_solver_error(const drawbar_solver *solver)
{
    return solver ? &solver->err : NULL;
}

void dbi_solver_begin(struct drawbar_solver *ws)
{
    ws->err.status = DRAWBAR_OK;
    ws->err.file[0] = ws->err.key[0] = ws->err.value[0] = '\0';
    ws->err.message[0] = '\0';
    ws->err.line = 0;
}

int dbi_solver_end(struct drawbar_solver *ws, int status, const char *call)
{
    if (status == DRAWBAR_OK) {
        dbi_solver_begin(ws);
        return status;
    }
    /* keep the report of the failure that caused this one (filled by the
     * failing path itself or by an inner call with the same status) */
    if (ws->err.status != status)
        dbi_error_set(&ws->err, status, NULL, 0, NULL, NULL, "%s: %s", call,
                      drawbar_strerror(status));
    return status;
}
