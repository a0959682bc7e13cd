/*
 * fuzz_input.h: what the fuzz targets share: the contract check and the
 * check of a library error record (all three), and reading decisions from
 * the input's bytes (the structured ones, fuzz_emit.c and fuzz_preview.c).
 *
 * The input is read front to back; past its end every byte reads as 0, so
 * a short input is a valid one (it takes the first choice everywhere) and
 * the same input always takes the same path.
 */
#ifndef TA_FUZZ_INPUT_H
#define TA_FUZZ_INPUT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <texanim/texanim.h>

#ifndef FUZZ_NAME
#error "define FUZZ_NAME (the target's name in contract messages) first"
#endif

/* A broken contract: what it was and where, then abort() (libFuzzer and
 * the replay both report the input). */
#define CHECK(cond)                                                                         \
    do {                                                                                    \
        if (!(cond)) {                                                                      \
            fprintf(stderr, "%s: contract broken at %s:%d: %s\n", FUZZ_NAME, __FILE__,      \
                    __LINE__, #cond);                                                       \
            abort();                                                                        \
        }                                                                                   \
    } while (0)

struct fz_in {
    const uint8_t *d;
    size_t n, at;
};

static inline unsigned fz_u8(struct fz_in *in)
{
    return in->at < in->n ? in->d[in->at++] : 0u;
}

static inline unsigned fz_u16(struct fz_in *in)
{
    unsigned hi = fz_u8(in);
    return hi << 8 | fz_u8(in);
}

/* A string: a length byte (modulo max + 1), then that many bytes (fewer
 * at the end of the input), NUL-terminated in buf (size > max). A NUL
 * among the bytes ends the C string early, as it would for a caller. */
static inline const char *fz_str(struct fz_in *in, char *buf, size_t size, size_t max)
{
    size_t n = fz_u8(in) % (max + 1), k = 0;
    if (n >= size)
        n = size - 1;
    while (k < n && in->at < in->n)
        buf[k++] = (char)in->d[in->at++];
    buf[k] = 0;
    return buf;
}

/* The bytes left, at most max of them (consumed). */
static inline const uint8_t *fz_rest(struct fz_in *in, size_t max, size_t *len)
{
    const uint8_t *p = in->d + in->at;
    size_t n = in->n - in->at;
    if (n > max)
        n = max;
    in->at += n;
    *len = n;
    return p;
}

/* A failure's error record: the code returned, a message, a NUL-terminated
 * file, positions that are not negative (a column only with a line). */
static inline void fz_check_error(int r, const struct ta_error *err)
{
    CHECK(r < 0 && r >= TA_ERR_UNSUPPORTED);
    CHECK(err->code == r);
    CHECK(memchr(err->msg, 0, sizeof(err->msg)) != NULL);
    CHECK(memchr(err->file, 0, sizeof(err->file)) != NULL);
    CHECK(err->msg[0] != 0);
    CHECK(err->line >= 0 && err->col >= 0);
    CHECK(err->line > 0 || err->col == 0);
}

/* [A-Za-z][A-Za-z0-9_]*, 1..max characters: what emit.h documents for
 * prefixes and exposed names. */
static inline int fz_is_ident(const char *s, size_t max)
{
    size_t i, n = strlen(s);
    if (n < 1 || n > max)
        return 0;
    for (i = 0; i < n; i++) {
        char c = s[i];
        int alpha = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
        if (!alpha && (i == 0 || !((c >= '0' && c <= '9') || c == '_')))
            return 0;
    }
    return 1;
}

#endif /* TA_FUZZ_INPUT_H */
