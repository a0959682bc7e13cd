/*
 * json.h: a small JSON writer for the preview server's answers.
 *
 * Values go into one growing buffer; commas and nesting are tracked, so
 * callers only say what comes next. Failure (out of memory, nesting past
 * JSON_MAX_DEPTH, a key outside an object) is sticky and reported once by
 * json_finish(). Strings are escaped for JSON and made valid UTF-8 (an
 * invalid byte becomes U+FFFD); numbers are printed so that they read back
 * to the same double, always with '.', whatever the locale; NaN and
 * infinities, which JSON lacks, are written as null.
 */
#ifndef TA_PREVIEW_JSON_H
#define TA_PREVIEW_JSON_H

#include <stddef.h>

#define JSON_MAX_DEPTH 32

struct json {
    char *buf;
    size_t len, cap;
    int failed;
    int depth;
    /* per level: 'o' object or 'a' array, and whether a value came first */
    char kind[JSON_MAX_DEPTH];
    unsigned char count[JSON_MAX_DEPTH];
    int after_key;
};

void json_init(struct json *j);
void json_free(struct json *j);

void json_object(struct json *j);
void json_array(struct json *j);
void json_end(struct json *j); /* closes the innermost object or array */

void json_key(struct json *j, const char *key);
void json_str(struct json *j, const char *s);
void json_strn(struct json *j, const char *s, size_t n);
void json_num(struct json *j, double v);
void json_int(struct json *j, long long v);
void json_bool(struct json *j, int v);
void json_null(struct json *j);

/* Shorthands for a key and its value. */
void json_kstr(struct json *j, const char *key, const char *s);
void json_knum(struct json *j, const char *key, double v);
void json_kint(struct json *j, const char *key, long long v);
void json_kbool(struct json *j, const char *key, int v);

/* The text (NUL-terminated, owned by the caller: free()) and its length,
 * or NULL when anything failed or a container is still open; the writer
 * is empty afterwards either way. */
char *json_finish(struct json *j, size_t *len);

#endif /* TA_PREVIEW_JSON_H */
