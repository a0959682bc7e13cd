/*
 * emit.c: the public emitter entry points: validation, then dispatch.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

#include "emitter.h"
#include "internal.h"

void ta_emit_params_default(struct ta_emit_params *p)
{
    if (!p)
        return;
    memset(p, 0, sizeof(*p));
    p->backend = "ir";
    p->prefix = "ta";
    p->mode = TA_EMIT_EXACT;
    p->basename = "texanim";
}

/* What is wrong with a file base name, in `why` (empty when it is good). */
static void basename_check(const char *s, char *why, size_t size)
{
    size_t n = strlen(s), i;
    why[0] = 0;
    if (n < 1) {
        snprintf(why, size, "is empty");
        return;
    }
    if (n > 64) {
        snprintf(why, size, "has %zu characters, more than 64 (ta_emit_default_basename() "
                            "shortens a longer name)", n);
        return;
    }
    if (s[0] == '.' || s[0] == '-') {
        snprintf(why, size, "starts with '%c'", s[0]);
        return;
    }
    for (i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == '.')) {
            if (c >= 32 && c < 127)
                snprintf(why, size, "has '%c' at character %zu", c, i + 1);
            else
                snprintf(why, size, "has byte 0x%02x at character %zu", c, i + 1);
            return;
        }
    }
}

void ta_text_free(struct ta_text *t)
{
    if (!t)
        return;
    free(t->data);
    t->data = NULL;
    t->len = 0;
}

size_t ta_emitter_count(void)
{
    return ta_nemitters;
}

const char *ta_emitter_name(size_t index)
{
    return index < ta_nemitters ? ta_emitters[index]->name : NULL;
}

static const struct ta_emitter *find(const char *name)
{
    size_t i;
    if (!name)
        return NULL;
    for (i = 0; i < ta_nemitters; i++)
        if (!strcmp(ta_emitters[i]->name, name))
            return ta_emitters[i];
    return NULL;
}

const char *ta_emitter_extension(const char *name)
{
    const struct ta_emitter *e = find(name);
    return e ? e->ext : NULL;
}

unsigned ta_emitter_modes(const char *name)
{
    const struct ta_emitter *e = find(name);
    return e ? e->modes : 0;
}

size_t ta_emitter_part_count(const char *name)
{
    const struct ta_emitter *e = find(name);
    return e ? e->nparts : 0;
}

const struct ta_emit_part_info *ta_emitter_part(const char *name, size_t index)
{
    const struct ta_emitter *e = find(name);
    return e && index < e->nparts ? &e->parts[index] : NULL;
}

size_t ta_emitter_option_count(const char *name)
{
    const struct ta_emitter *e = find(name);
    return e ? e->noptions : 0;
}

const struct ta_emit_option_info *ta_emitter_option(const char *name, size_t index)
{
    const struct ta_emitter *e = find(name);
    return e && index < e->noptions ? &e->options[index] : NULL;
}

/* Whether `word` is one of the space-separated words of `list`. */
static int in_words(const char *list, const char *word, size_t len)
{
    const char *s = list;
    while (s && *s) {
        size_t n = strcspn(s, " ");
        if (n == len && !strncmp(s, word, len))
            return 1;
        s += n;
        s += strspn(s, " ");
    }
    return 0;
}

const char *ta_emitter_tmpl(const struct ta_emitter *e, unsigned op)
{
    size_t i;
    for (i = 0; i < e->nover; i++)
        if (e->over[i].op == op)
            return e->over[i].fmt;
    return e->tmpl && op < TA_OP_COUNT ? e->tmpl[op] : NULL;
}

int ta_emit_has(const struct ta_emitter *e, const struct ta_emit_req *rq, const char *name)
{
    size_t i;
    for (i = 0; i < e->noptions; i++)
        if (!strcmp(e->options[i].name, name))
            return (rq->opts >> i) & 1;
    return 0;
}

/* Parses ep->options into a bit mask of the backend's options, checking
 * that each applies to the part. */
static int parse_options(const struct ta_emitter *e, const struct ta_prog *p, const char *s,
                         const struct ta_emit_part_info *part, unsigned *opts,
                         struct ta_error *err)
{
    *opts = 0;
    while (s && *s) {
        size_t n, i;
        s += strspn(s, ", ");
        n = strcspn(s, ", ");
        if (!n)
            break;
        for (i = 0; i < e->noptions; i++)
            if (strlen(e->options[i].name) == n && !strncmp(e->options[i].name, s, n))
                break;
        if (i == e->noptions)
            return ta_fail(err, &p->log, TA_ERR_INVAL, "the %s backend has no option '%.*s'",
                           e->name, (int)(n > 32 ? 32 : n), s);
        if (!in_words(part->options, s, n))
            return ta_fail(err, &p->log, TA_ERR_INVAL,
                           "option '%s' does not apply to the %s part of the %s backend",
                           e->options[i].name, part->name, e->name);
        *opts |= 1u << i;
        s += n;
    }
    return 0;
}

static int prefix_ok(const char *s)
{
    return ta_is_ident(s, 16);
}

/* ------------------------------------------------------------------------
 * Default names from a scene's or preset's name: one rule for every
 * backend, so that the outputs of two scenes never share identifiers or
 * files unless the caller asks for it.
 */

/* FNV-1a (32 bits) of the whole name, as 5 base-36 digits: a long name is
 * cut and ends with these, so two long names that agree on the kept part
 * still differ (36^5 is about 6e7 values). */
static void name_hash(const char *name, char out[6])
{
    static const char digits[] = "0123456789abcdefghijklmnopqrstuvwxyz";
    uint32_t h = 2166136261u;
    const unsigned char *s;
    int k;
    for (s = (const unsigned char *)name; *s; s++) {
        h ^= *s;
        h *= 16777619u;
    }
    for (k = 4; k >= 0; k--) {
        out[k] = digits[h % 36];
        h /= 36;
    }
    out[5] = 0;
}

static int reserved_anywhere(const char *s)
{
    size_t i, k;
    for (i = 0; i < ta_nemitters; i++)
        for (k = 0; ta_emitters[i]->reserved && ta_emitters[i]->reserved[k]; k++)
            if (!strcmp(ta_emitters[i]->reserved[k], s))
                return 1;
    return 0;
}

#define PREFIX_MAX 16 /* a letter and up to 15 more (prefix_ok) */

static int is_letter(char c)
{
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

int ta_emit_default_prefix(const char *name, char *buf, size_t size)
{
    char t[PREFIX_MAX + 4], h[6];
    const char *s;
    size_t n = 0;
    int longer = 0;
    if (!name || !buf || !size)
        return TA_ERR_INVAL;
    /* [A-Za-z0-9_] only, a letter first, runs of '_' as one and none at
     * the end: GLSL reserves names with "__", which a prefix ending in '_'
     * makes */
    for (s = name; *s; s++) {
        char c = *s;
        if (!is_letter(c) && !(c >= '0' && c <= '9') && c != '_')
            continue;
        if (!n && !is_letter(c))
            t[n++] = 't';
        if (c == '_' && t[n - 1] == '_')
            continue;
        if (n == sizeof(t) - 1) {
            longer = 1;
            break;
        }
        t[n++] = c;
    }
    while (!longer && n && t[n - 1] == '_')
        n--;
    if (!n)
        t[n++] = 't';
    t[n] = 0;
    if (!longer && n <= PREFIX_MAX && reserved_anywhere(t)) {
        /* a word some backend reserves: "_t" after it */
        if (n + 2 <= PREFIX_MAX) {
            memcpy(t + n, "_t", 3);
            n += 2;
        } else {
            longer = 1;
        }
    }
    if (longer || n > PREFIX_MAX) {
        /* the first 10 characters, '_' and the hash of the whole name */
        n = 10;
        while (t[n - 1] == '_')
            n--;
        name_hash(name, h);
        t[n] = '_';
        memcpy(t + n + 1, h, 6);
        n += 6;
    }
    if (n + 1 > size)
        return TA_ERR_RANGE;
    memcpy(buf, t, n + 1);
    return 0;
}

#define BASENAME_MAX 64

int ta_emit_default_basename(const char *name, char *buf, size_t size)
{
    size_t len, n, i;
    char h[6];
    if (!name || !buf || !size)
        return TA_ERR_INVAL;
    len = strlen(name);
    if (!len || name[0] == '-' || name[0] == '.') {
        if (size < 6)
            return TA_ERR_RANGE;
        memcpy(buf, "scene", 6);
        return 0;
    }
    /* longer than a base name may be: cut, then '_' and the hash */
    n = len > BASENAME_MAX ? BASENAME_MAX - 6 : len;
    if ((len > BASENAME_MAX ? BASENAME_MAX : len) + 1 > size)
        return TA_ERR_RANGE;
    for (i = 0; i < n; i++) {
        char c = name[i];
        buf[i] = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                         c == '_' || c == '-' || c == '.'
                     ? c
                     : '_';
    }
    if (len > BASENAME_MAX) {
        name_hash(name, h);
        buf[n] = '_';
        memcpy(buf + n + 1, h, 6);
    } else {
        buf[n] = 0;
    }
    return 0;
}

void ta_emit_ident(const char *prefix, const char *name, char *out, size_t size)
{
    snprintf(out, size, "%s_%s%s", prefix, name, strchr(name, '_') ? "" : "_");
}

void ta_emit_param_lines(const struct ta_prog *p, const char *prefix, const char *lead,
                         struct ta_buf *b)
{
    size_t i;
    char id[80];
    if (!p->nparams)
        return;
    ta_buf_printf(b, "%sexposed parameters (identifier, default, range):\n", lead);
    for (i = 0; i < p->nparams; i++) {
        ta_emit_ident(prefix, p->params[i].name, id, sizeof(id));
        ta_buf_printf(b, "%s  %s = ", lead, id);
        ta_buf_num(b, p->params[i].def);
        ta_buf_puts(b, " in [");
        ta_buf_num(b, p->params[i].min);
        ta_buf_puts(b, ", ");
        ta_buf_num(b, p->params[i].max);
        ta_buf_puts(b, "]\n");
    }
}

int ta_emit_param_ident(const ta_prog *p, const struct ta_emit_params *ep, size_t index,
                        char *buf, size_t size)
{
    const char *prefix = ep && ep->prefix ? ep->prefix : "ta";
    if (!p || !buf || index >= p->nparams || !prefix_ok(prefix))
        return TA_ERR_INVAL;
    if (strlen(prefix) + strlen(p->params[index].name) + 3 > size)
        return TA_ERR_RANGE;
    ta_emit_ident(prefix, p->params[index].name, buf, size);
    return 0;
}

/* Name lists for the suggestions of an unknown backend or part. */
static const char *emitter_name_at(const void *ctx, size_t i)
{
    (void)ctx;
    return ta_emitters[i]->name;
}

static const char *part_name_at(const void *ctx, size_t i)
{
    return ((const struct ta_emitter *)ctx)->parts[i].name;
}

int ta_emit(const ta_prog *p, const struct ta_emit_params *ep, struct ta_text *out,
            struct ta_error *err)
{
    const struct ta_emitter *e;
    struct ta_emit_req rq;
    struct ta_names names;
    struct ta_buf b;
    const char *prefix;
    size_t k;
    int r;
    if (out) {
        out->data = NULL;
        out->len = 0;
    }
    if (!p || !out)
        return ta_fail(err, p ? &p->log : NULL, TA_ERR_INVAL, "ta_emit: NULL %s",
                       p ? "output text" : "program");
    /* No default backend: a NULL ep or backend is a mistake, not a request
     * for the "ir" dump (emit.h). */
    if (!ep)
        return ta_fail(err, &p->log, TA_ERR_INVAL,
                       "ta_emit: NULL emit parameters (fill them with ta_emit_params_default() "
                       "and set the backend)");
    if (!ep->backend)
        return ta_fail(err, &p->log, TA_ERR_INVAL, "ta_emit: no backend given (backend is NULL)");
    memset(&rq, 0, sizeof(rq));
    e = find(ep->backend);
    if (!e) {
        char h[320];
        ta_suggest_hint(emitter_name_at, NULL, ta_nemitters, ep->backend, h, sizeof(h));
        return ta_fail(err, &p->log, TA_ERR_NOTFOUND, "no emitter named '%.64s'%s", ep->backend,
                       h);
    }
    if (ep->mode != TA_EMIT_EXACT && ep->mode != TA_EMIT_NATIVE)
        return ta_fail(err, &p->log, TA_ERR_INVAL, "emit mode must be exact or native");
    if (!((e->modes >> ep->mode) & 1))
        return ta_fail(err, &p->log, TA_ERR_UNSUPPORTED, "the %s backend has no %s mode",
                       e->name, ep->mode == TA_EMIT_NATIVE ? "native" : "exact");
    rq.part = 0;
    if (ep->part) {
        size_t i;
        for (i = 0; i < e->nparts; i++)
            if (!strcmp(e->parts[i].name, ep->part))
                break;
        if (i == e->nparts) {
            char h[320];
            ta_suggest_hint(part_name_at, e, e->nparts, ep->part, h, sizeof(h));
            return ta_fail(err, &p->log, TA_ERR_NOTFOUND, "the %s backend has no part '%.64s'%s",
                           e->name, ep->part, h);
        }
        rq.part = (int)i;
    }
    if ((r = parse_options(e, p, ep->options, &e->parts[rq.part], &rq.opts, err)) < 0)
        return r;
    if (ep->basename) {
        char why[160];
        basename_check(ep->basename, why, sizeof(why));
        if (why[0])
            return ta_fail(err, &p->log, TA_ERR_INVAL,
                           "the file base name %s: it must be 1..64 letters, digits, '_', '-' "
                           "or '.', not starting with '.' or '-'", why);
    }
    if (ep->width < 0 || ep->height < 0 || ep->width > TA_MAX_IMAGE_SIZE ||
        ep->height > TA_MAX_IMAGE_SIZE || ep->frames < 0 || ep->frames > TA_MAX_FRAMES)
        return ta_fail(err, &p->log, TA_ERR_RANGE, "image size or frame count out of range");
    prefix = ep->prefix ? ep->prefix : "ta";
    if (!prefix_ok(prefix))
        return ta_fail(err, &p->log, TA_ERR_INVAL,
                       "identifier prefix must be a letter followed by up to 15 letters, "
                       "digits or '_'");
    if (e->reserved) {
        size_t i;
        for (i = 0; e->reserved[i]; i++)
            if (!strcmp(e->reserved[i], prefix))
                return ta_fail(err, &p->log, TA_ERR_INVAL,
                               "identifier prefix '%s' is a reserved word of %s", prefix,
                               e->name);
    }
    /* exposed parameters name identifiers (ta_effect_expose checks them;
     * a program built otherwise is refused rather than printed) */
    for (k = 0; k < p->nparams; k++)
        if (!ta_is_ident(p->params[k].name, 31))
            return ta_fail(err, &p->log, TA_ERR_INVAL,
                           "exposed parameter %zu has no identifier for a name", k);
    if (e->single_precision) {
        /* Half an 8-bit step of noise error: 3 R 2^-24 = 1/512. */
        double R;
        /* (an infinite bound says only that some op has no finite one) */
        if (ta_prog_coord_bound(p, &R) == 0 && ta_isfinite(R) && R > 16777216.0 / (3.0 * 512.0))
            ta_log(&p->log, TA_LOG_WARN,
                   "%s: the noise is sampled at coordinates up to %.3g, where 32-bit floats keep "
                   "about %d fraction bits: expect the %s noise to differ from the reference by up "
                   "to %.2g; bring the texture toward the origin (offsets moved by multiples of "
                   "289 give the same noise)",
                   e->name, R, R < 8388608.0 ? 23 - (int)floor(log2(R)) : 0, e->name,
                   R < 8388608.0 ? 3 * R / 16777216.0 : 1.0);
    }
    ta_names_init(&names, prefix);
    ta_buf_init(&b);
    rq.p = p;
    rq.ep = ep;
    rq.native = ep->mode == TA_EMIT_NATIVE;
    rq.names = &names;
    rq.err = err;
    r = e->emit(&rq, &b);
    if (r == 0 && b.failed)
        r = ta_fail(err, &p->log, b.failed, "emitting %s failed: %s", e->name,
                    ta_strerror(b.failed));
    if (r < 0) {
        ta_buf_free(&b);
        return r;
    }
    if (!b.data) {
        b.data = calloc(1, 1);
        if (!b.data)
            return ta_fail(err, &p->log, TA_ERR_NOMEM, "out of memory");
    }
    out->data = b.data;
    out->len = b.len;
    return 0;
}
