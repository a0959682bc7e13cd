/*
 * buf.h: growable text buffers with sticky failure, and the fresh-name
 * allocator used by emitters.
 */
#ifndef TA_BUF_H
#define TA_BUF_H

#include <stddef.h>

#include "internal.h"

struct ta_buf {
    char *data;
    size_t len, cap;
    int failed; /* sticky: the first allocation failure */
};

void ta_buf_init(struct ta_buf *b);
void ta_buf_free(struct ta_buf *b);
/* printf into the buffer; never use %f/%g/%e here (locale): use ta_buf_num. */
void ta_buf_printf(struct ta_buf *b, const char *fmt, ...) TA_PRINTF(2, 3);
void ta_buf_puts(struct ta_buf *b, const char *s);
/* The n bytes at s (no terminator needed), and one character. */
void ta_buf_putn(struct ta_buf *b, const char *s, size_t n);
void ta_buf_putc(struct ta_buf *b, char c);
/* A double printed so that it reads back to the same value, with '.'. */
void ta_buf_num(struct ta_buf *b, double v);
/* Appends another buffer. */
void ta_buf_append(struct ta_buf *b, const struct ta_buf *src);

/* Fresh names: prefix + "_" + stem + counter, unique within one allocator. */
struct ta_names {
    char prefix[24];
    unsigned counter;
};
void ta_names_init(struct ta_names *n, const char *prefix);
/* Writes a fresh identifier into out (size >= 48). `stem` must be a short
 * literal of letters chosen by the emitter, never user text. */
void ta_names_fresh(struct ta_names *n, const char *stem, char *out, size_t size);

#endif /* TA_BUF_H */
