/*
 * internal.h: helpers shared by the library's own files (not installed).
 */
#ifndef TA_INTERNAL_H
#define TA_INTERNAL_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "texanim/common.h"

#if defined(__GNUC__)
#  define TA_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#  define TA_PRINTF(a, b)
#endif

#define TA_ARRAY_SIZE(a) (sizeof(a) / sizeof((a)[0]))

/* Fills `err` (when not NULL) with code and message, sends the message to
 * `log` (when set) at TA_LOG_ERROR, and returns `code`. */
int ta_fail(struct ta_error *err, const struct ta_logger *log, int code,
            const char *fmt, ...) TA_PRINTF(4, 5);
/* Same with a file location (file may be NULL; line/col 1-based or 0). */
int ta_fail_at(struct ta_error *err, const struct ta_logger *log, int code,
               const char *file, int line, int col, const char *fmt, ...) TA_PRINTF(7, 8);
/* Sends a message to a logger at a level (no-op when log or log->fn is NULL). */
void ta_log(const struct ta_logger *log, enum ta_log_level level, const char *fmt, ...)
    TA_PRINTF(3, 4);

/* Locale-independent number formatting and parsing. ta_fmt_double writes
 * the shortest of %.15g/%.16g/%.17g that reads back to the same double,
 * always with '.' as decimal point; returns the length. ta_parse_double
 * reads a number the way strtod does in the "C" locale; returns 0 and sets
 * *end, or TA_ERR_INVAL if nothing was read. */
int ta_fmt_double(char *buf, size_t size, double v);
int ta_parse_double(const char *s, double *out, const char **end);

/* 1 when s is an identifier of 1 to max characters: a letter, then
 * letters, digits or '_' (identifier prefixes, exposed parameter names). */
int ta_is_ident(const char *s, size_t max);

/* Hash mixing for the hash-consing tables (IR builder, POV-Ray scalar
 * DAG): one step, and the bits of a double (so that -0 and 0 differ). */
static inline uint64_t ta_hash_mix(uint64_t h, uint64_t v)
{
    h ^= v + 0x9e3779b97f4a7c15u + (h << 6) + (h >> 2);
    return h;
}

static inline uint64_t ta_hash_dbits(double d)
{
    uint64_t u;
    memcpy(&u, &d, sizeof(u));
    return u;
}

/* smoothstep(lo, hi, x) as the evaluator computes it: 0 below lo, 1 from
 * hi on, v^2 (3 - 2 v) with v = (x - lo) / (hi - lo) between (folding in
 * the IR builder and in the POV-Ray emitter). */
static inline double ta_smoothstep(double lo, double hi, double x)
{
    double v;
    if (x < lo)
        return 0;
    if (x >= hi)
        return 1;
    v = (x - lo) / (hi - lo);
    return v * v * (3 - 2 * v);
}

/* Names for suggestions: name i of a list of n is at(ctx, i). */
typedef const char *(*ta_name_at_fn)(const void *ctx, size_t i);
/* The closest of the n names to `word`: within edit distance 2, or one a
 * prefix of the other; NULL when none is (or word is NULL or empty). */
const char *ta_suggest(ta_name_at_fn at, const void *ctx, size_t n, const char *word);
/* Writes "; did you mean 'x'?" (the ta_suggest() name), or else
 * "; expected one of: a, b, c" (truncated to size), into buf. */
void ta_suggest_hint(ta_name_at_fn at, const void *ctx, size_t n, const char *word, char *buf,
                     size_t size);

/* True when v is neither NaN nor infinite. */
int ta_isfinite(double v);

#endif /* TA_INTERNAL_H */
