/*
 * yedit.c: edits of a scene file's text in place (yedit.h).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libfyaml.h>

#include "fy_util.h"
#include "yedit.h"

#define YE_MAXDEPTH 64

struct ye {
    const char *text;
    size_t len;
    struct fy_diag *diag;
    struct fy_document *doc;
    char *err;
    size_t errsize;
};

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static int fail(struct ye *Y, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(Y->err, Y->errsize, fmt, ap);
    va_end(ap);
    return -1;
}

static void diag_quiet(struct fy_diag *diag, void *user, const char *buf, size_t len)
{
    (void)diag;
    (void)user;
    (void)buf;
    (void)len;
}

/* A private diag (libfyaml would print to stderr) that collects reports. */
static struct fy_diag *make_diag(void)
{
    return ta_fy_diag_create(diag_quiet, NULL);
}

static struct fy_document *parse(struct fy_diag *diag, const char *text, size_t len)
{
    struct fy_parse_cfg pc;
    memset(&pc, 0, sizeof(pc));
    pc.flags = (enum fy_parse_cfg_flags)(FYPCF_QUIET | FYPCF_JSON_NONE | FYPCF_DISABLE_MMAP_OPT);
    pc.diag = diag;
    return fy_document_build_from_string(&pc, text, len);
}

/* The byte offset of 1-based line:col (col in characters), or -1. */
static long offset_of(const struct ye *Y, int line, int col)
{
    size_t i = 0;
    int l = 1, c = 1;
    while (i < Y->len && l < line)
        if (Y->text[i++] == '\n')
            l++;
    if (l != line)
        return -1;
    while (i < Y->len && c < col && Y->text[i] != '\n') {
        i++;
        while (i < Y->len && ((unsigned char)Y->text[i] & 0xc0) == 0x80)
            i++; /* a UTF-8 continuation byte */
        c++;
    }
    return c == col ? (long)i : -1;
}

static int span(struct ye *Y, struct fy_node *n, long *b, long *e, int depth);
static long dash_of(const struct ye *Y, long b);

/* Where a collection starts: its first token ('[', '{', '-' or first
 * key), from a report about the node that our diag collects; when there
 * is none (libfyaml gives none for a block mapping whose only value is
 * empty), the first child's start, or the dash before it. */
static long coll_start(struct ye *Y, struct fy_node *n, int depth)
{
    int line, col;
    if (ta_fy_report_pos(Y->diag, n, &line, &col))
        return offset_of(Y, line, col);
    {
        long b, end, d;
        if (fy_node_get_type(n) == FYNT_MAPPING) {
            struct fy_node_pair *p = fy_node_mapping_get_by_index(n, 0);
            return p && span(Y, fy_node_pair_key(p), &b, &end, depth + 1) == 0 ? b : -1;
        }
        if (span(Y, fy_node_sequence_get_by_index(n, 0), &b, &end, depth + 1) < 0)
            return -1;
        d = dash_of(Y, b);
        return d >= 0 ? d : b;
    }
}

/* Past the end of a quoted scalar starting at i (at its quote). */
static size_t skip_quoted(const struct ye *Y, size_t i)
{
    char q = Y->text[i++];
    while (i < Y->len) {
        if (q == '"' && Y->text[i] == '\\' && i + 1 < Y->len) {
            i += 2;
            continue;
        }
        if (Y->text[i] == q) {
            if (q == '\'' && i + 1 < Y->len && Y->text[i + 1] == '\'') {
                i += 2;
                continue;
            }
            return i + 1;
        }
        i++;
    }
    return i;
}

/* A '#' at i starts a comment when it is first on its line or follows
 * white space. */
static int comment_at(const struct ye *Y, size_t i, size_t from)
{
    return Y->text[i] == '#' &&
           (i == from || Y->text[i - 1] == ' ' || Y->text[i - 1] == '\t' || Y->text[i - 1] == '\n');
}

/* Past the bracket matching the one at i ('[' or '{'): flow context, so
 * plain scalars hold no brackets; quotes and comments are skipped. */
static long flow_end(const struct ye *Y, size_t i)
{
    int depth = 0;
    size_t from = i;
    while (i < Y->len) {
        char c = Y->text[i];
        if (c == '\'' || c == '"') {
            i = skip_quoted(Y, i);
            continue;
        }
        if (comment_at(Y, i, from)) {
            while (i < Y->len && Y->text[i] != '\n')
                i++;
            continue;
        }
        if (c == '[' || c == '{')
            depth++;
        else if ((c == ']' || c == '}') && --depth == 0)
            return (long)i + 1;
        i++;
    }
    return -1;
}

/* The bytes [*b, *e) of node n in the text. An empty (null) value has
 * none: -1. */
static int span(struct ye *Y, struct fy_node *n, long *b, long *e, int depth)
{
    if (!n || depth > YE_MAXDEPTH)
        return -1;
    if (fy_node_get_type(n) == FYNT_SCALAR) {
        struct fy_token *t = fy_node_get_scalar_token(n);
        const struct fy_mark *m0 = t ? fy_token_start_mark(t) : NULL;
        const struct fy_mark *m1 = t ? fy_token_end_mark(t) : NULL;
        enum fy_node_style st = fy_node_get_style(n);
        if (!m0 || !m1 || m1->input_pos < m0->input_pos || m1->input_pos > Y->len)
            return -1;
        if (m1->input_pos == m0->input_pos && st == FYNS_PLAIN)
            return -1; /* empty */
        *b = (long)m0->input_pos;
        *e = (long)m1->input_pos;
        if (st == FYNS_SINGLE_QUOTED || st == FYNS_DOUBLE_QUOTED) {
            char q = st == FYNS_SINGLE_QUOTED ? '\'' : '"';
            /* the token may start after the quote: take both quotes */
            if (*b > 0 && Y->text[*b] != q && Y->text[*b - 1] == q)
                (*b)--;
            if (Y->text[*b] == q)
                *e = (long)skip_quoted(Y, (size_t)*b);
        }
        return 0;
    }
    if ((*b = coll_start(Y, n, depth)) < 0)
        return -1;
    if (Y->text[*b] == '[' || Y->text[*b] == '{')
        return (*e = flow_end(Y, (size_t)*b)) < 0 ? -1 : 0;
    /* a block collection ends with its last child */
    {
        long cb, ce;
        if (fy_node_get_type(n) == FYNT_MAPPING) {
            int cnt = fy_node_mapping_item_count(n);
            struct fy_node_pair *p = cnt > 0 ? fy_node_mapping_get_by_index(n, cnt - 1) : NULL;
            if (!p)
                return -1;
            if (span(Y, fy_node_pair_value(p), &cb, &ce, depth + 1) < 0 &&
                span(Y, fy_node_pair_key(p), &cb, &ce, depth + 1) < 0)
                return -1;
        } else {
            int cnt = fy_node_sequence_item_count(n);
            if (cnt <= 0 || span(Y, fy_node_sequence_get_by_index(n, cnt - 1), &cb, &ce,
                                 depth + 1) < 0)
                return -1;
        }
        *e = ce;
    }
    return 0;
}

static int count_comments(const struct ye *Y, long b, long e)
{
    size_t i = (size_t)b;
    int n = 0;
    while (i < (size_t)e) {
        char c = Y->text[i];
        if (c == '\'' || c == '"') {
            i = skip_quoted(Y, i);
            continue;
        }
        if (comment_at(Y, i, (size_t)b)) {
            n++;
            while (i < (size_t)e && Y->text[i] != '\n')
                i++;
            continue;
        }
        i++;
    }
    return n;
}

/* The text with [b, e) replaced by pre + mid + post; out->at and span
 * cover mid. */
static int splice(struct ye *Y, long b, long e, const char *pre, const char *mid,
                  const char *post, struct ye_result *out)
{
    size_t np = strlen(pre), nm = strlen(mid), nq = strlen(post);
    size_t n = Y->len - (size_t)(e - b) + np + nm + nq;
    char *t = malloc(n + 1);
    if (!t)
        return fail(Y, "out of memory");
    memcpy(t, Y->text, (size_t)b);
    memcpy(t + b, pre, np);
    memcpy(t + b + np, mid, nm);
    memcpy(t + b + np + nm, post, nq);
    memcpy(t + b + np + nm + nq, Y->text + e, Y->len - (size_t)e);
    t[n] = 0;
    out->text = t;
    out->len = n;
    out->at = (size_t)b + np;
    out->span = nm;
    return 0;
}

/* Whether s (libfyaml's flow writing, which leaves flow indicators in
 * plain scalars as they are) is one node in any context: one bracketed
 * collection, one quoted scalar, or a plain scalar with no flow
 * indicator, comment or ': '. */
static int one_node(const char *s, size_t n)
{
    struct ye V;
    size_t i;
    memset(&V, 0, sizeof(V));
    V.text = s;
    V.len = n;
    if (s[0] == '[' || s[0] == '{')
        return flow_end(&V, 0) == (long)n;
    if (s[0] == '"' || s[0] == '\'')
        return skip_quoted(&V, 0) == n;
    for (i = 0; i < n; i++)
        if (strchr(",[]{}#", s[i]) || (s[i] == ':' && (i + 1 == n || s[i + 1] == ' ')))
            return 0;
    return 1;
}

/* The value as one line of flow YAML (libfyaml's own writing), or NULL. */
static char *flow_value(struct ye *Y, const char *value)
{
    struct fy_document *d;
    struct fy_diag *diag;
    char *s = NULL;
    size_t i, n = strlen(value);
    for (i = 0; i < n; i++)
        if ((unsigned char)value[i] < 0x20 && value[i] != '\t') {
            fail(Y, "a value is one line of YAML");
            return NULL;
        }
    if (!(diag = make_diag())) {
        fail(Y, "out of memory");
        return NULL;
    }
    d = parse(diag, value, n);
    if (!d || !fy_document_root(d) || fy_diag_got_error(diag)) {
        fail(Y, "'%.60s' is not a YAML value", value);
    } else {
        s = fy_emit_node_to_string(fy_document_root(d), (enum fy_emitter_cfg_flags)(
                                       FYECF_MODE_FLOW_ONELINE | FYECF_NO_ENDING_NEWLINE |
                                       FYECF_WIDTH_INF));
        if (!s)
            fail(Y, "out of memory");
        else if (!s[0]) {
            free(s);
            s = NULL;
            fail(Y, "an empty value");
        } else {
            /* libfyaml may end the line with spaces */
            size_t m = strlen(s);
            while (m && (s[m - 1] == ' ' || s[m - 1] == '\n'))
                s[--m] = 0;
            if (!one_node(s, m)) {
                fail(Y, "'%.60s' is not one value: quote a text with , [ ] { } or #", value);
                free(s);
                s = NULL;
            }
        }
    }
    fy_document_destroy(d);
    fy_diag_destroy(diag);
    return s;
}

static struct fy_node_pair *lookup(struct fy_node *map, const char *key)
{
    return map && fy_node_get_type(map) == FYNT_MAPPING
               ? fy_node_mapping_lookup_pair_by_string(map, key, FY_NT)
               : NULL;
}

static int is_null(struct fy_node *n)
{
    size_t len = 0;
    return !n || (fy_node_get_type(n) == FYNT_SCALAR && fy_node_get_style(n) == FYNS_PLAIN &&
                  (!fy_node_get_scalar(n, &len) || len == 0));
}

/* After the ':' that follows a key ending at e. */
static long after_colon(const struct ye *Y, long e)
{
    size_t i = (size_t)e;
    while (i < Y->len && (Y->text[i] == ' ' || Y->text[i] == '\t'))
        i++;
    return i < Y->len && Y->text[i] == ':' ? (long)i + 1 : -1;
}

/* The effect item at a->section, a->index. */
static struct fy_node *find_item(struct ye *Y, const char *section, size_t index)
{
    struct fy_node *root = fy_document_root(Y->doc), *sec;
    struct fy_node_pair *p = lookup(root, section);
    if (!p || is_null(sec = fy_node_pair_value(p))) {
        fail(Y, "the scene has no section '%s'", section);
        return NULL;
    }
    if (fy_node_get_type(sec) == FYNT_SEQUENCE) {
        int cnt = fy_node_sequence_item_count(sec);
        if (index < 1 || index > (size_t)cnt) {
            fail(Y, "%s holds %d effects, not %zu", section, cnt, index);
            return NULL;
        }
        return fy_node_sequence_get_by_index(sec, (int)index - 1);
    }
    if (index != 1) {
        fail(Y, "%s holds one effect, not %zu", section, index);
        return NULL;
    }
    return sec;
}

/* Sets up Y over text: parsed, diag ready. */
static int ye_open(struct ye *Y, const char *text, size_t len, char *err, size_t errsize)
{
    memset(Y, 0, sizeof(*Y));
    Y->text = text;
    Y->len = len;
    Y->err = err;
    Y->errsize = errsize;
    if (!(Y->diag = make_diag()))
        return fail(Y, "out of memory");
    if (!(Y->doc = parse(Y->diag, text, len)) || fy_diag_got_error(Y->diag))
        return fail(Y, "the scene is not well-formed YAML");
    return 0;
}

static void ye_close(struct ye *Y)
{
    if (Y->doc)
        fy_document_destroy(Y->doc);
    if (Y->diag)
        fy_diag_destroy(Y->diag);
}

int ye_set_param(const char *text, size_t len, const struct ye_addr *a, const char *value,
                 struct ye_result *out, char *err, size_t errsize)
{
    struct ye Y;
    struct fy_node *item, *params = NULL, *v;
    struct fy_node_pair *ep = NULL, *kp;
    char *val = NULL, *ins = NULL;
    long b, e;
    int r = -1;
    memset(out, 0, sizeof(*out));
    if (ye_open(&Y, text, len, err, errsize) < 0)
        goto done;
    if (!(val = flow_value(&Y, value)) || !(item = find_item(&Y, a->section, a->index)))
        goto done;
    if (fy_node_get_type(item) == FYNT_MAPPING && fy_node_mapping_item_count(item) == 1) {
        ep = fy_node_mapping_get_by_index(item, 0);
        params = fy_node_pair_value(ep);
    } else if (fy_node_get_type(item) != FYNT_SCALAR || is_null(item)) {
        fail(&Y, "%s %zu is not an effect", a->section, a->index);
        goto done;
    }
    if ((kp = lookup(params, a->key)) != NULL) {
        /* replace the value, or fill an empty one */
        v = fy_node_pair_value(kp);
        if (span(&Y, v, &b, &e, 0) == 0) {
            out->dropped_comments = count_comments(&Y, b, e);
            r = splice(&Y, b, e, "", val, "", out);
        } else if (span(&Y, fy_node_pair_key(kp), &b, &e, 0) == 0 &&
                   (b = after_colon(&Y, e)) >= 0) {
            r = splice(&Y, b, b, " ", val, "", out);
        } else {
            fail(&Y, "cannot find the value of %s in the text", a->key);
        }
        goto done;
    }
    if (!(ins = malloc(strlen(a->key) + strlen(val) + 8))) {
        fail(&Y, "out of memory");
        goto done;
    }
    if (params && !is_null(params) && fy_node_get_type(params) == FYNT_MAPPING) {
        int cnt = fy_node_mapping_item_count(params);
        struct fy_node_pair *last = cnt > 0 ? fy_node_mapping_get_by_index(params, cnt - 1) : NULL;
        long pb, pe, lb, le;
        if (span(&Y, params, &pb, &pe, 0) < 0) {
            fail(&Y, "cannot find the parameters of %s %zu in the text", a->section, a->index);
            goto done;
        }
        if (text[pb] == '{') {
            /* flow: after the last pair, or inside the empty braces */
            if (!last) {
                sprintf(ins, "%s: ", a->key);
                r = splice(&Y, pb + 1, pb + 1, ins, val, "", out);
            } else if (span(&Y, fy_node_pair_value(last), &lb, &le, 0) == 0 ||
                       span(&Y, fy_node_pair_key(last), &lb, &le, 0) == 0) {
                sprintf(ins, ", %s: ", a->key);
                r = splice(&Y, le, le, ins, val, "", out);
            } else {
                fail(&Y, "cannot find the parameters of %s %zu in the text", a->section,
                     a->index);
            }
        } else {
            /* block: a new line after the last pair's line, at the first
             * key's indentation */
            long lstart = pb, eol = pe, indent;
            char *pre;
            while (lstart > 0 && text[lstart - 1] != '\n')
                lstart--;
            indent = pb - lstart;
            while ((size_t)eol < len && text[eol] != '\n')
                eol++;
            if (!(pre = malloc((size_t)indent + strlen(a->key) + 8))) {
                fail(&Y, "out of memory");
                goto done;
            }
            sprintf(pre, "%s%*s%s: ", (size_t)eol < len ? "" : "\n", (int)indent, "", a->key);
            if ((size_t)eol < len)
                eol++;
            r = splice(&Y, eol, eol, pre, val, "\n", out);
            free(pre);
        }
    } else if (ep) {
        /* `name:` with no parameters: after its colon */
        long kb, ke;
        if (span(&Y, fy_node_pair_key(ep), &kb, &ke, 0) == 0 && (b = after_colon(&Y, ke)) >= 0) {
            if (!is_null(params) && span(&Y, params, &kb, &ke, 0) == 0) {
                fail(&Y, "the parameters of %s %zu are not a mapping", a->section, a->index);
                goto done;
            }
            sprintf(ins, " {%s: ", a->key);
            r = splice(&Y, b, b, ins, val, "}", out);
        } else {
            fail(&Y, "cannot find %s %zu in the text", a->section, a->index);
        }
    } else if (span(&Y, item, &b, &e, 0) == 0) {
        /* just the effect's name: {name: {key: value}} */
        char *pre = malloc((size_t)(e - b) + strlen(a->key) + 8);
        if (!pre) {
            fail(&Y, "out of memory");
            goto done;
        }
        sprintf(pre, "{%.*s: {%s: ", (int)(e - b), text + b, a->key);
        r = splice(&Y, b, e, pre, val, "}}", out);
        free(pre);
    } else {
        fail(&Y, "cannot find %s %zu in the text", a->section, a->index);
    }
done:
    free(ins);
    free(val);
    ye_close(&Y);
    return r;
}

static long line_start(const struct ye *Y, long i)
{
    while (i > 0 && Y->text[i - 1] != '\n')
        i--;
    return i;
}

/* Past the newline ending the line of byte i (or the end of the text). */
static long line_end(const struct ye *Y, long i)
{
    while ((size_t)i < Y->len && Y->text[i] != '\n')
        i++;
    return (size_t)i < Y->len ? i + 1 : i;
}

/* The '-' before a block sequence item starting at b, or -1. */
static long dash_of(const struct ye *Y, long b)
{
    long i = b - 1;
    while (i >= 0 && (Y->text[i] == ' ' || Y->text[i] == '\t' || Y->text[i] == '\n'))
        i--;
    return i >= 0 && Y->text[i] == '-' ? i : -1;
}

int ye_add_effect(const char *text, size_t len, const char *section, const char *item,
                  struct ye_result *out, char *err, size_t errsize)
{
    struct ye Y;
    struct fy_node *sec;
    struct fy_node_pair *p;
    char *val = NULL, *pre = NULL;
    long b, e;
    int r = -1;
    memset(out, 0, sizeof(*out));
    if (ye_open(&Y, text, len, err, errsize) < 0)
        goto done;
    if (!(val = flow_value(&Y, item)))
        goto done;
    p = lookup(fy_document_root(Y.doc), section);
    if (!p) {
        /* a new section at the end */
        const char *nl = len && text[len - 1] != '\n' ? "\n" : "";
        if (!(pre = malloc(strlen(section) + 16))) {
            fail(&Y, "out of memory");
            goto done;
        }
        sprintf(pre, "%s%s:\n  - ", nl, section);
        r = splice(&Y, (long)len, (long)len, pre, val, "\n", out);
        goto done;
    }
    sec = fy_node_pair_value(p);
    if (is_null(sec)) {
        long kb, ke;
        if (span(&Y, fy_node_pair_key(p), &kb, &ke, 0) < 0 || (b = after_colon(&Y, ke)) < 0) {
            fail(&Y, "cannot find the section %s in the text", section);
            goto done;
        }
        r = splice(&Y, b, b, " [", val, "]", out);
        goto done;
    }
    if (fy_node_get_type(sec) != FYNT_SEQUENCE || !strcmp(section, "color")) {
        /* one effect: the colour map is replaced; others become a list */
        if (span(&Y, sec, &b, &e, 0) < 0) {
            fail(&Y, "cannot find the section %s in the text", section);
            goto done;
        }
        if (!strcmp(section, "color")) {
            out->dropped_comments = count_comments(&Y, b, e);
            r = splice(&Y, b, e, "", val, "", out);
        } else if (text[b] == '{' || fy_node_get_type(sec) == FYNT_SCALAR) {
            if (!(pre = malloc((size_t)(e - b) + 8))) {
                fail(&Y, "out of memory");
                goto done;
            }
            sprintf(pre, "[%.*s, ", (int)(e - b), text + b);
            r = splice(&Y, b, e, pre, val, "]", out);
        } else {
            fail(&Y, "%s holds one effect written as a block: write it as a list item "
                 "(- ...) to add another", section);
        }
        goto done;
    }
    if (span(&Y, sec, &b, &e, 0) < 0) {
        fail(&Y, "cannot find the section %s in the text", section);
        goto done;
    }
    if (text[b] == '[') {
        int cnt = fy_node_sequence_item_count(sec);
        r = splice(&Y, e - 1, e - 1, cnt ? ", " : "", val, "", out);
    } else {
        /* block: a line after the last item's, at the first dash's column */
        long eol = line_end(&Y, e), indent = b - line_start(&Y, b);
        if (!(pre = malloc((size_t)indent + 8))) {
            fail(&Y, "out of memory");
            goto done;
        }
        sprintf(pre, "%s%*s- ", (size_t)eol == len && len && text[len - 1] != '\n' ? "\n" : "",
                (int)indent, "");
        r = splice(&Y, eol, eol, pre, val, "\n", out);
    }
done:
    free(pre);
    free(val);
    ye_close(&Y);
    return r;
}

int ye_remove_effect(const char *text, size_t len, const char *section, size_t index,
                     struct ye_result *out, char *err, size_t errsize)
{
    struct ye Y;
    struct fy_node *sec, *item;
    long b, e, sb, se;
    int r = -1, cnt;
    memset(out, 0, sizeof(*out));
    if (ye_open(&Y, text, len, err, errsize) < 0 || !(item = find_item(&Y, section, index)))
        goto done;
    sec = fy_node_pair_value(lookup(fy_document_root(Y.doc), section));
    cnt = fy_node_get_type(sec) == FYNT_SEQUENCE ? fy_node_sequence_item_count(sec) : 1;
    if (span(&Y, sec, &sb, &se, 0) < 0 || span(&Y, item, &b, &e, 0) < 0) {
        fail(&Y, "cannot find %s %zu in the text", section, index);
        goto done;
    }
    if (cnt == 1) {
        /* the section becomes empty */
        out->dropped_comments = count_comments(&Y, sb, se);
        r = splice(&Y, sb, se, "", "[]", "", out);
    } else if (text[sb] == '[') {
        /* flow: the item and the comma after it (before it, for the last) */
        long i;
        if ((size_t)index < (size_t)cnt) {
            struct fy_node *next = fy_node_sequence_get_by_index(sec, (int)index);
            long nb, ne;
            if (span(&Y, next, &nb, &ne, 0) < 0) {
                fail(&Y, "cannot find %s %zu in the text", section, index + 1);
                goto done;
            }
            e = nb;
        } else {
            for (i = b - 1; i > sb && text[i] != ','; i--)
                ;
            b = i;
        }
        out->dropped_comments = count_comments(&Y, b, e);
        r = splice(&Y, b, e, "", "", "", out);
    } else {
        /* block: the item's lines, from its dash to the end of its last line */
        long d = dash_of(&Y, b);
        if (d < 0) {
            fail(&Y, "cannot find %s %zu in the text", section, index);
            goto done;
        }
        b = line_start(&Y, d);
        e = line_end(&Y, e);
        out->dropped_comments = count_comments(&Y, b, e);
        r = splice(&Y, b, e, "", "", "", out);
    }
done:
    ye_close(&Y);
    return r;
}
