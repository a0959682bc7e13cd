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

/* The numbers the renderers derive from a view and a camera (the window's
 * width and centre, the eye, the rays' starts and their squares), checked
 * before anything renders, and the cameras too near degenerate for the
 * renderers to agree: a perspective plane camera nearer than 1e-3 of the
 * view's extent (or whose distance is lost in view.z's rounding), an eye
 * (or, orthographic, the plane the rays start from) on, inside or within
 * 1e-3 of the radius of the sphere. 0, or TA_ERR_RANGE with a message and
 * *field set to the setting at fault. struct ta_scene_settings of
 * texanim/scene.h. */
enum ta_settings_field {
    TA_SF_VIEW_X = 1,
    TA_SF_VIEW_Y,
    TA_SF_VIEW_Z,
    TA_SF_DISTANCE,
    TA_SF_RADIUS
};
struct ta_scene_settings;
int ta_settings_check_camera(const struct ta_scene_settings *st, enum ta_settings_field *field,
                             char *msg, size_t size);

/* The start of ta_prog_create()'s message when the view, times the scales,
 * makes the noise's coordinates overflow (the loader then gives it the
 * view's place). */
#define TA_MSG_COORD_OVERFLOW "the noise would be sampled at coordinates that overflow"

#endif /* TA_INTERNAL_H */
