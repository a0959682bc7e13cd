/*
 * json.c: the JSON writer of json.h.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json.h"

void json_init(struct json *j)
{
    memset(j, 0, sizeof(*j));
}

void json_free(struct json *j)
{
    free(j->buf);
    json_init(j);
}

static void put(struct json *j, const char *s, size_t n)
{
    if (j->failed)
        return;
    if (j->len + n + 1 > j->cap) {
        size_t cap = j->cap ? j->cap : 256;
        char *nb;
        while (cap < j->len + n + 1) {
            if (cap > ((size_t)-1) / 2) {
                j->failed = 1;
                return;
            }
            cap *= 2;
        }
        if (!(nb = realloc(j->buf, cap))) {
            j->failed = 1;
            return;
        }
        j->buf = nb;
        j->cap = cap;
    }
    memcpy(j->buf + j->len, s, n);
    j->len += n;
    j->buf[j->len] = 0;
}

static void puts_(struct json *j, const char *s)
{
    put(j, s, strlen(s));
}

/* Before a value: the comma, and the check that a key came in an object. */
static void value_start(struct json *j)
{
    if (j->depth > 0) {
        int d = j->depth - 1;
        if (j->kind[d] == 'o') {
            if (!j->after_key)
                j->failed = 1;
        } else if (j->count[d]) {
            put(j, ",", 1);
        }
        j->count[d] = 1;
    } else if (j->len) {
        j->failed = 1; /* a second top-level value */
    }
    j->after_key = 0;
}

static void open_(struct json *j, char kind, const char *c)
{
    value_start(j);
    if (j->depth == JSON_MAX_DEPTH) {
        j->failed = 1;
        return;
    }
    j->kind[j->depth] = kind;
    j->count[j->depth] = 0;
    j->depth++;
    put(j, c, 1);
}

void json_object(struct json *j)
{
    open_(j, 'o', "{");
}

void json_array(struct json *j)
{
    open_(j, 'a', "[");
}

void json_end(struct json *j)
{
    if (j->depth == 0 || j->after_key) {
        j->failed = 1;
        return;
    }
    j->depth--;
    put(j, j->kind[j->depth] == 'o' ? "}" : "]", 1);
}

/* The length of the valid UTF-8 sequence at s (at most n bytes), or 0. */
static size_t utf8_len(const unsigned char *s, size_t n)
{
    size_t len, k;
    unsigned cp;
    if (s[0] < 0x80)
        return 1;
    if (s[0] >= 0xc2 && s[0] <= 0xdf)
        len = 2, cp = s[0] & 0x1fu;
    else if (s[0] >= 0xe0 && s[0] <= 0xef)
        len = 3, cp = s[0] & 0x0fu;
    else if (s[0] >= 0xf0 && s[0] <= 0xf4)
        len = 4, cp = s[0] & 0x07u;
    else
        return 0;
    if (len > n)
        return 0;
    for (k = 1; k < len; k++) {
        if ((s[k] & 0xc0) != 0x80)
            return 0;
        cp = cp << 6 | (s[k] & 0x3fu);
    }
    /* overlong forms, surrogates, past U+10FFFF */
    if ((len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) || cp > 0x10ffff ||
        (cp >= 0xd800 && cp <= 0xdfff))
        return 0;
    return len;
}

static void string_body(struct json *j, const char *str, size_t n)
{
    const unsigned char *s = (const unsigned char *)str;
    size_t i = 0, run = 0;
    put(j, "\"", 1);
    while (i < n) {
        unsigned char c = s[i];
        const char *esc = NULL;
        char ubuf[8];
        size_t u;
        switch (c) {
        case '"': esc = "\\\""; break;
        case '\\': esc = "\\\\"; break;
        case '\n': esc = "\\n"; break;
        case '\r': esc = "\\r"; break;
        case '\t': esc = "\\t"; break;
        case '\b': esc = "\\b"; break;
        case '\f': esc = "\\f"; break;
        default:
            if (c < 0x20 || c == 0x7f) {
                snprintf(ubuf, sizeof(ubuf), "\\u%04x", c);
                esc = ubuf;
            }
            break;
        }
        if (esc) {
            put(j, str + i - run, run);
            run = 0;
            puts_(j, esc);
            i++;
            continue;
        }
        u = utf8_len(s + i, n - i);
        if (!u) {
            put(j, str + i - run, run);
            run = 0;
            puts_(j, "\xef\xbf\xbd"); /* U+FFFD */
            i++;
            continue;
        }
        run += u;
        i += u;
    }
    put(j, str + i - run, run);
    put(j, "\"", 1);
}

void json_strn(struct json *j, const char *s, size_t n)
{
    value_start(j);
    string_body(j, s ? s : "", s ? n : 0);
}

void json_str(struct json *j, const char *s)
{
    json_strn(j, s, s ? strlen(s) : 0);
}

void json_key(struct json *j, const char *key)
{
    int d = j->depth - 1;
    if (d < 0 || j->kind[d] != 'o' || j->after_key) {
        j->failed = 1;
        return;
    }
    if (j->count[d])
        put(j, ",", 1);
    j->count[d] = 1;
    string_body(j, key, strlen(key));
    put(j, ":", 1);
    j->after_key = 1;
}

/* printf's %g text made locale-free: whatever a locale puts for the
 * decimal point (one or more bytes that are no digit, sign or exponent)
 * becomes '.'. */
static void clean_number(const char *in, char *out, size_t size)
{
    size_t o = 0;
    int dot = 0;
    for (; *in && o + 1 < size; in++) {
        char c = *in;
        if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == 'e') {
            out[o++] = c;
            dot = 0;
        } else if (!dot) {
            out[o++] = '.';
            dot = 1;
        }
    }
    out[o] = 0;
}

void json_num(struct json *j, double v)
{
    char raw[48], txt[48];
    int prec;
    if (!isfinite(v)) {
        json_null(j);
        return;
    }
    value_start(j);
    if (v == 0) {
        put(j, "0", 1); /* and -0 as 0 */
        return;
    }
    /* the shortest of %.15g .. %.17g that reads back to v (printed and
     * read in the same locale, so the choice does not depend on it) */
    for (prec = 15; prec < 17; prec++) {
        snprintf(raw, sizeof(raw), "%.*g", prec, v);
        if (strtod(raw, NULL) == v)
            break;
    }
    snprintf(raw, sizeof(raw), "%.*g", prec, v);
    clean_number(raw, txt, sizeof(txt));
    puts_(j, txt);
}

void json_int(struct json *j, long long v)
{
    char txt[32];
    value_start(j);
    snprintf(txt, sizeof(txt), "%lld", v);
    puts_(j, txt);
}

void json_bool(struct json *j, int v)
{
    value_start(j);
    puts_(j, v ? "true" : "false");
}

void json_null(struct json *j)
{
    value_start(j);
    puts_(j, "null");
}

void json_kstr(struct json *j, const char *key, const char *s)
{
    json_key(j, key);
    json_str(j, s);
}

void json_knum(struct json *j, const char *key, double v)
{
    json_key(j, key);
    json_num(j, v);
}

void json_kint(struct json *j, const char *key, long long v)
{
    json_key(j, key);
    json_int(j, v);
}

void json_kbool(struct json *j, const char *key, int v)
{
    json_key(j, key);
    json_bool(j, v);
}

char *json_finish(struct json *j, size_t *len)
{
    char *out = j->buf;
    size_t n = j->len;
    if (j->failed || j->depth != 0 || !out) {
        json_free(j);
        return NULL;
    }
    json_init(j);
    if (len)
        *len = n;
    return out;
}
