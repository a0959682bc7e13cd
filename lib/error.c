/*
 * error.c: error records, logging and error strings.
 */
#include <stdio.h>
#include <string.h>

#include "internal.h"

const char *ta_strerror(int code)
{
    switch (code) {
    case TA_OK: return "success";
    case TA_ERR_INVAL: return "invalid argument";
    case TA_ERR_NOMEM: return "out of memory";
    case TA_ERR_RANGE: return "value out of range";
    case TA_ERR_NOTFOUND: return "not found";
    case TA_ERR_TYPE: return "wrong type";
    case TA_ERR_PARSE: return "parse error";
    case TA_ERR_IO: return "input/output error";
    case TA_ERR_LIMIT: return "resource limit exceeded";
    case TA_ERR_STATE: return "invalid state";
    case TA_ERR_UNSUPPORTED: return "not supported";
    default: return "unknown error";
    }
}

unsigned ta_version(void)
{
    return TA_VERSION_INT;
}

#define TA_STR2(x) #x
#define TA_STR(x) TA_STR2(x)

const char *ta_version_string(void)
{
    return TA_STR(TA_VERSION_MAJOR) "." TA_STR(TA_VERSION_MINOR) "." TA_STR(TA_VERSION_PATCH);
}

/* Messages are one line (common.h): a control character that came with a
 * quoted name (a newline in a backend or part name, say) becomes '?'. */
static void one_line(char *s)
{
    for (; *s; s++)
        if ((unsigned char)*s < 0x20 || *s == 0x7f)
            *s = '?';
}

static void vlog(const struct ta_logger *log, enum ta_log_level level, const char *fmt, va_list ap)
{
    char line[768];
    if (!log || !log->fn || level > log->max_level)
        return;
    vsnprintf(line, sizeof(line), fmt, ap);
    one_line(line);
    log->fn(log->priv, level, line);
}

void ta_log(const struct ta_logger *log, enum ta_log_level level, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vlog(log, level, fmt, ap);
    va_end(ap);
}

static int vfail(struct ta_error *err, const struct ta_logger *log, int code, const char *file,
                 int line, int col, const char *fmt, va_list ap)
{
    char msg[512];
    vsnprintf(msg, sizeof(msg), fmt, ap);
    one_line(msg);
    if (err) {
        memset(err, 0, sizeof(*err));
        err->code = code;
        if (file)
            snprintf(err->file, sizeof(err->file), "%s", file);
        err->line = line;
        err->col = col;
        snprintf(err->msg, sizeof(err->msg), "%s", msg);
    }
    if (log && log->fn) {
        if (file && line > 0)
            ta_log(log, TA_LOG_ERROR, "%s:%d:%d: %s", file, line, col, msg);
        else
            ta_log(log, TA_LOG_ERROR, "%s", msg);
    }
    return code;
}

int ta_fail(struct ta_error *err, const struct ta_logger *log, int code, const char *fmt, ...)
{
    va_list ap;
    int r;
    va_start(ap, fmt);
    r = vfail(err, log, code, NULL, 0, 0, fmt, ap);
    va_end(ap);
    return r;
}

int ta_fail_at(struct ta_error *err, const struct ta_logger *log, int code, const char *file,
               int line, int col, const char *fmt, ...)
{
    va_list ap;
    int r;
    va_start(ap, fmt);
    r = vfail(err, log, code, file, line, col, fmt, ap);
    va_end(ap);
    return r;
}
