/*
 * buf.c: text buffers and fresh names.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "buf.h"

void ta_buf_init(struct ta_buf *b)
{
    memset(b, 0, sizeof(*b));
}

void ta_buf_free(struct ta_buf *b)
{
    free(b->data);
    memset(b, 0, sizeof(*b));
}

static int reserve(struct ta_buf *b, size_t extra)
{
    size_t need;
    char *nd;
    if (b->failed)
        return -1;
    need = b->len + extra + 1;
    if (need <= b->cap)
        return 0;
    if (need < b->cap * 2)
        need = b->cap * 2;
    if (need < 256)
        need = 256;
    nd = realloc(b->data, need);
    if (!nd) {
        b->failed = TA_ERR_NOMEM;
        return -1;
    }
    b->data = nd;
    b->cap = need;
    return 0;
}

void ta_buf_printf(struct ta_buf *b, const char *fmt, ...)
{
    va_list ap;
    size_t room;
    int n;
    /* one pass when the text fits the room left (most calls print a few
     * words), a second after growing the buffer when it does not */
    if (reserve(b, 64) < 0)
        return;
    room = b->cap - b->len;
    va_start(ap, fmt);
    n = vsnprintf(b->data + b->len, room, fmt, ap);
    va_end(ap);
    if (n < 0) {
        b->data[b->len] = 0;
        b->failed = TA_ERR_INVAL;
        return;
    }
    if ((size_t)n >= room) {
        b->data[b->len] = 0;
        if (reserve(b, (size_t)n) < 0)
            return;
        va_start(ap, fmt);
        vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
        va_end(ap);
    }
    b->len += (size_t)n;
}

void ta_buf_puts(struct ta_buf *b, const char *s)
{
    size_t n = strlen(s);
    if (reserve(b, n) < 0)
        return;
    memcpy(b->data + b->len, s, n + 1);
    b->len += n;
}

void ta_buf_num(struct ta_buf *b, double v)
{
    char tmp[40];
    ta_fmt_double(tmp, sizeof(tmp), v);
    ta_buf_puts(b, tmp);
}

void ta_buf_putn(struct ta_buf *b, const char *s, size_t n)
{
    if (reserve(b, n) < 0)
        return;
    memcpy(b->data + b->len, s, n);
    b->len += n;
    b->data[b->len] = 0;
}

void ta_buf_putc(struct ta_buf *b, char c)
{
    if (reserve(b, 1) < 0)
        return;
    b->data[b->len++] = c;
    b->data[b->len] = 0;
}

void ta_buf_append(struct ta_buf *b, const struct ta_buf *src)
{
    if (src->failed) {
        b->failed = src->failed;
        return;
    }
    if (!src->len || reserve(b, src->len) < 0)
        return;
    memcpy(b->data + b->len, src->data, src->len);
    b->len += src->len;
    b->data[b->len] = 0;
}

void ta_names_init(struct ta_names *n, const char *prefix)
{
    snprintf(n->prefix, sizeof(n->prefix), "%s", prefix ? prefix : "ta");
    n->counter = 0;
}

void ta_names_fresh(struct ta_names *n, const char *stem, char *out, size_t size)
{
    snprintf(out, size, "%s_%s%u", n->prefix, stem, n->counter++);
}
