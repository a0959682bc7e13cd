/*
 * loader.c: YAML scene files (libfyaml document API).
 *
 * The format, version 1. A scene file is one YAML document whose top level
 * is a mapping; every key is optional except `texanim`:
 *
 *   texanim: 1                 # format version, required, must be 1
 *   frames: 16                 # integer, 1..TA_MAX_FRAMES
 *   size: [256, 256]           # width, height: integers, 1..TA_MAX_IMAGE_SIZE
 *   loop: false                # true or false
 *   view: {x: [-1, 1], y: [-1, 1], z: 0}      # window x0 < x1, y0 < y1; plane z
 *   camera:                    # the reference renderer's camera (scene.h)
 *     type: plane              # plane | sphere
 *     projection: orthographic # orthographic | perspective
 *     fov: 40                  # degrees, (0, 170)
 *     distance: 4              # (0, 1e6)
 *     radius: 1                # (0, 1e6)
 *     lit: false               # true or false
 *     light: [-1, 1, 1]        # direction, non-zero when lit
 *     ambient: 0.1             # [0, 1]
 *     background: [0, 0, 0]    # linear RGB, components >= 0
 *   motions:                   # applied in order to the point
 *     - linear: {direction: [1, 0, 0], speed: 2}
 *   base:                      # the terms of the sum
 *     - fbm: {scale: 4, octaves: 6, weight: 1}
 *   shapes:                    # applied in order to the sum
 *     - ...
 *   color:                     # the colour map (at most one)
 *     palette: {colors: [[0, 0, 0], [1, 0.5, 0], [1, 1, 1]], interp: catmull-rom}
 *
 * Sections. `motions`, `base`, `shapes` and `color` each hold one item or a
 * sequence of items (empty or absent: none). An item is an effect: a
 * one-key mapping `name: {parameters}` (the parameters may be empty or
 * absent), or just the effect's name. The effect must exist in the
 * registry and be of the section's kind (motion, base, shape, color).
 *
 * Parameters, by the type of the effect's parameter table (scene.h):
 *   FLOAT    a number, or a binding {a: A, b: B, f: TIMEFN} meaning
 *            value(t) = A + B * f(t); a defaults to 0, b to 1, f to identity
 *   INT      an integer
 *   BOOL     true or false (or 0 or 1)
 *   VEC3     [x, y, z]
 *   ENUM     one of the parameter's names
 *   COLORS   [[r, g, b], ...] (linear RGB)
 *   FLOATS   [v, ...]
 *   TIMEFN   a name (identity, inverse, power, smoothstep, ease-in, ease-out,
 *            ease-in-out, piecewise), or {kind: power, p: P}, or
 *            {kind: piecewise, points: [[t, y], ...]} (t from 0 to 1, strictly
 *            increasing; y in [0, 1]); p only for power, points only for
 *            piecewise
 *   TIMEFNS  [TIMEFN, ...]
 *
 * Scalars. Numbers are plain (unquoted) scalars read as strtod reads them
 * in the C locale (so 2, -0.5, 1e-3 and 0x10 are numbers, whatever the
 * program's locale); the whole scalar must be a number, and NaN and
 * infinities (.nan, .inf, nan, 1e999) are rejected; integers must have no
 * fraction. Booleans are `true` or `false` (0 and 1 are accepted too).
 * Names (keys, effects, choices) may be quoted, but not written with
 * escapes or over several lines (such scalars are read as written, see
 * scalar_text()). Positions in messages are
 * 1-based line:column of the offending key or value; an empty value is
 * reported at its key.
 *
 * Rejected: unknown keys anywhere (with the closest known key suggested),
 * duplicate keys, YAML anchors, aliases and tags (anchors and aliases from
 * the parser's events, before a document is built), more than one
 * document, an empty
 * file, files larger than TA_MAX_SCENE_FILE bytes; parameters that do not
 * go together (each effect's check hook, effect.h: remap's lo above hi,
 * palettes of different sizes...), at the parameter at fault; and a scene
 * with no base texture. These would otherwise fail only at ta_prog_create,
 * with no place in the file.
 *
 * libfyaml notes (0.7.12): there is no fy_node_get_start_mark, so node
 * positions come from fy_token_start_mark of the scalar token, and for
 * collections from a report collected through our own fy_diag (which knows
 * the node's first token), falling back to the first child. libfyaml would
 * print errors to stderr even with FYPCF_QUIET, so every parse runs with a
 * private diag in collect mode whose output callback only records text.
 * Duplicate keys are allowed in the parser (FYPCF_ALLOW_DUPLICATE_KEYS) and
 * detected here, so the message can name the key and its first use.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <libfyaml.h>

#include "texanim/loader.h"
#include "texanim/prog.h"
#include "texanim/spline.h"
#include "effect.h"
#include "fy_util.h"
#include "internal.h"

#define LD_MAXKEYS 64     /* keys of one mapping we track (effect parameters and more) */
#define LD_NAME 64        /* longest key or name we compare */
#define LD_MAXIDS 64      /* effect ids and exposed parameters of one scene */
#define LD_IDLEN 15       /* longest effect id */
#define LD_MAXDEPTH 256   /* nesting guard of the alias/tag walk */
#define LD_MAXEFFECTS 256 /* effects of one kind listed in a suggestion */

/* ---- context and errors ------------------------------------------------ */

struct ld {
    const char *file;
    const struct ta_logger *log;
    struct ta_error *err;
    const char *text;     /* the YAML source */
    size_t len;
    struct fy_diag *diag;
    ta_scene *scene;
    int loop;             /* the scene loops (the effects' checks depend on it) */
    char diag_text[256];  /* the last text libfyaml wanted to print */
    /* the effects' ids and the exposed parameters' names so far */
    char ids[LD_MAXIDS][LD_IDLEN + 1];
    int nids;
    char exposed[LD_MAXIDS][LD_NAME];
    int nexposed;
    /* where the view's and the camera's numbers were given (NULL: not
     * given), for the checks of what the renderers derive from them */
    struct fy_node *at_view, *at_x, *at_y, *at_z;
    struct fy_node *at_camera, *at_distance, *at_radius;
};

static void diag_output(struct fy_diag *diag, void *user, const char *buf, size_t len)
{
    struct ld *L = user;
    size_t n = len < sizeof(L->diag_text) - 1 ? len : sizeof(L->diag_text) - 1;
    (void)diag;
    memcpy(L->diag_text, buf, n);
    while (n && (L->diag_text[n - 1] == '\n' || L->diag_text[n - 1] == ' '))
        n--;
    L->diag_text[n] = 0;
}

/* The event pass's diag: its syntax errors are the document pass's. */
static void diag_discard(struct fy_diag *diag, void *user, const char *buf, size_t len)
{
    (void)diag;
    (void)user;
    (void)buf;
    (void)len;
}

static int tok_loc(struct fy_token *t, int *line, int *col)
{
    const struct fy_mark *m = t ? fy_token_start_mark(t) : NULL;
    if (!m || m->line < 0 || m->column < 0)
        return 0;
    *line = m->line + 1;
    *col = m->column + 1;
    return 1;
}

/* The 1-based position of a node, or 0 when it has none (absent or empty). */
static int node_loc(struct ld *L, struct fy_node *n, int *line, int *col, int depth)
{
    if (!n || depth > LD_MAXDEPTH)
        return 0;
    if (fy_node_get_type(n) == FYNT_SCALAR) {
        struct fy_token *t = fy_node_get_scalar_token(n);
        const struct fy_mark *m = t ? fy_token_start_mark(t) : NULL;
        enum fy_node_style st = fy_node_get_style(n);
        if (!tok_loc(t, line, col))
            return 0;
        /* Alias and quoted scalar tokens start after their '*' or quote:
         * point at that character instead. */
        if ((st == FYNS_ALIAS || st == FYNS_SINGLE_QUOTED || st == FYNS_DOUBLE_QUOTED) && m &&
            *col > 1 && m->input_pos > 0 && m->input_pos <= L->len) {
            char c = L->text[m->input_pos - 1];
            if ((st == FYNS_ALIAS && c == '*') || (st == FYNS_SINGLE_QUOTED && c == '\'') ||
                (st == FYNS_DOUBLE_QUOTED && c == '"'))
                (*col)--;
        }
        return 1;
    }
    if (L->diag && ta_fy_report_pos(L->diag, n, line, col))
        return 1;
    /* Fallback: the position of the first child. */
    if (fy_node_get_type(n) == FYNT_MAPPING) {
        struct fy_node_pair *p = fy_node_mapping_get_by_index(n, 0);
        return p && node_loc(L, fy_node_pair_key(p), line, col, depth + 1);
    }
    return node_loc(L, fy_node_sequence_get_by_index(n, 0), line, col, depth + 1);
}

static int vfail_loc(struct ld *L, int code, int line, int col, const char *fmt, va_list ap)
    TA_PRINTF(5, 0);
static int vfail_loc(struct ld *L, int code, int line, int col, const char *fmt, va_list ap)
{
    char msg[512];
    vsnprintf(msg, sizeof(msg), fmt, ap);
    return ta_fail_at(L->err, L->log, code, L->file, line, col, "%s", msg);
}

static int fail_loc(struct ld *L, int code, int line, int col, const char *fmt, ...)
    TA_PRINTF(5, 6);
static int fail_loc(struct ld *L, int code, int line, int col, const char *fmt, ...)
{
    va_list ap;
    int r;
    va_start(ap, fmt);
    r = vfail_loc(L, code, line, col, fmt, ap);
    va_end(ap);
    return r;
}

/* Fails at node n, or at `alt` when n has no position (e.g. an empty value:
 * then the key), or with no position. */
static int fail(struct ld *L, int code, struct fy_node *n, struct fy_node *alt, const char *fmt, ...)
    TA_PRINTF(5, 6);
static int fail(struct ld *L, int code, struct fy_node *n, struct fy_node *alt, const char *fmt, ...)
{
    va_list ap;
    int r, line = 0, col = 0;
    if (!node_loc(L, n, &line, &col, 0) && !node_loc(L, alt, &line, &col, 0))
        line = col = 0;
    va_start(ap, fmt);
    r = vfail_loc(L, code, line, col, fmt, ap);
    va_end(ap);
    return r;
}

/* ---- node helpers -------------------------------------------------------- */

/* The text of a scalar node. libfyaml 0.7.12 builds the text of a scalar
 * that needs unescaping or line folding through an iterator that can leak
 * (512 bytes for '''''''''''''''*', 1024 for a longer quoted text) and that
 * got that one wrong as well (eight quotes, no '*'). A scene file holds
 * only numbers, names and words, none of which needs an escape, a second
 * line or a block scalar; so such a scalar is taken as written (its source
 * text without the quotes: it matches no name, reads as no number and shows
 * in messages as written), and libfyaml is asked only for text it returns
 * as it stands. Every scalar the loader reads goes through here. */
static const char *scalar_text(struct ld *L, struct fy_node *n, size_t *len)
{
    struct fy_token *t = fy_node_get_scalar_token(n);
    const struct fy_mark *m0 = t ? fy_token_start_mark(t) : NULL;
    const struct fy_mark *m1 = t ? fy_token_end_mark(t) : NULL;
    enum fy_node_style st = fy_node_get_style(n);
    const char *raw;
    size_t rlen, i;
    int as_is = st != FYNS_LITERAL && st != FYNS_FOLDED;
    *len = 0;
    if (!m0 || !m1 || m0->input_pos > m1->input_pos || m1->input_pos > L->len)
        return st == FYNS_ALIAS ? fy_node_get_scalar(n, len) : NULL;
    raw = L->text + m0->input_pos;
    rlen = m1->input_pos - m0->input_pos;
    for (i = 0; i < rlen && as_is; i++)
        if (raw[i] == '\n' || raw[i] == '\r' || (st == FYNS_SINGLE_QUOTED && raw[i] == '\'') ||
            (st == FYNS_DOUBLE_QUOTED && raw[i] == '\\'))
            as_is = 0;
    if (as_is)
        return fy_node_get_scalar(n, len);
    *len = rlen;
    return raw;
}

static int is_empty(struct ld *L, struct fy_node *n)
{
    size_t len = 0;
    if (!n)
        return 1;
    if (fy_node_get_type(n) != FYNT_SCALAR || fy_node_get_style(n) != FYNS_PLAIN)
        return 0;
    return !scalar_text(L, n, &len) || len == 0;
}

static int is_map(struct fy_node *n)
{
    return n && fy_node_get_type(n) == FYNT_MAPPING;
}

static int is_seq(struct fy_node *n)
{
    return n && fy_node_get_type(n) == FYNT_SEQUENCE;
}

static int is_scalar(struct ld *L, struct fy_node *n)
{
    return !is_empty(L, n) && fy_node_get_type(n) == FYNT_SCALAR;
}

/* Copies text for a message: printable, at most 40 characters. */
static void quote_text(const char *s, size_t len, char *buf, size_t size)
{
    size_t i, o = 0, max = 40;
    for (i = 0; i < len && i < max && o + 1 < size; i++) {
        unsigned char c = (unsigned char)s[i];
        buf[o++] = (c < 0x20 || c == 0x7f) ? '?' : (char)c;
    }
    if (i < len && o + 4 < size) {
        memcpy(buf + o, "...", 3);
        o += 3;
    }
    buf[o] = 0;
}

/* Describes a node for "got ..." in messages. */
static const char *describe(struct ld *L, struct fy_node *n, char *buf, size_t size)
{
    char t[48];
    const char *s;
    size_t len = 0;
    if (is_empty(L, n))
        return "nothing";
    switch (fy_node_get_type(n)) {
    case FYNT_MAPPING: return "a mapping";
    case FYNT_SEQUENCE: return "a sequence";
    default: break;
    }
    s = scalar_text(L, n, &len);
    quote_text(s ? s : "", s ? len : 0, t, sizeof(t));
    if (fy_node_get_style(n) == FYNS_SINGLE_QUOTED || fy_node_get_style(n) == FYNS_DOUBLE_QUOTED)
        snprintf(buf, size, "the quoted string '%s'", t);
    else if (fy_node_get_style(n) == FYNS_LITERAL || fy_node_get_style(n) == FYNS_FOLDED)
        snprintf(buf, size, "the block string '%s'", t);
    else
        snprintf(buf, size, "'%s'", t);
    return buf;
}

/* The text of a scalar as a C string, when it has no NUL byte and fits. */
static int scalar_name(struct ld *L, struct fy_node *n, char *buf, size_t size)
{
    const char *s;
    size_t len = 0;
    if (!n || fy_node_get_type(n) != FYNT_SCALAR || fy_node_get_style(n) == FYNS_ALIAS)
        return -1;
    s = scalar_text(L, n, &len);
    if (!s || len == 0 || len >= size || memchr(s, 0, len))
        return -1;
    memcpy(buf, s, len);
    buf[len] = 0;
    return 0;
}

/* ---- names and suggestions ----------------------------------------------- */

typedef const char *(*name_at_fn)(const void *ctx, size_t i);

struct names {
    name_at_fn at;
    const void *ctx;
    size_t n;
};

static const char *strv_at(const void *ctx, size_t i)
{
    return ((const char *const *)ctx)[i];
}

static const char *param_at(const void *ctx, size_t i)
{
    return ((const struct ta_param_def *)ctx)[i].key;
}

static const char *effect_at(const void *ctx, size_t i)
{
    (void)ctx;
    return ta_effect_info_get(i)->name;
}

static const char *timefn_at(const void *ctx, size_t i)
{
    (void)ctx;
    return ta_timefn_kind_name((enum ta_timefn_kind)i);
}

static struct names strv_names(const char *const *v)
{
    struct names nm;
    nm.at = strv_at;
    nm.ctx = v;
    for (nm.n = 0; v[nm.n]; nm.n++)
        ;
    return nm;
}

static int find_name(const struct names *nm, const char *s, size_t len)
{
    size_t i;
    for (i = 0; i < nm->n; i++) {
        const char *k = nm->at(nm->ctx, i);
        if (strlen(k) == len && !memcmp(k, s, len))
            return (int)i;
    }
    return -1;
}

/* The closest name (lib/suggest.c, shared with the C API). */
static const char *suggest(const struct names *nm, const char *word)
{
    return ta_suggest(nm->at, nm->ctx, nm->n, word);
}

/* "; did you mean 'x'?" or "; expected one of: a, b, c". */
static void hint(const struct names *nm, const char *word, char *buf, size_t size)
{
    ta_suggest_hint(nm->at, nm->ctx, nm->n, word, buf, size);
}

/* Checks one key of a mapping against the known names. Returns its index,
 * or fails (unknown key, duplicate, not a name). `seen` holds the key node
 * of each name met so far. */
static int match_key(struct ld *L, struct fy_node *k, const char *where, const struct names *nm,
                     struct fy_node **seen)
{
    char name[LD_NAME], t[128], h[320];
    const char *s;
    size_t len = 0;
    int i, line = 0, col = 0;
    if (!k || fy_node_get_type(k) != FYNT_SCALAR || is_empty(L, k))
        return fail(L, TA_ERR_PARSE, k, NULL, "keys in %s must be names, got %s", where,
                    describe(L, k, t, sizeof(t)));
    s = scalar_text(L, k, &len);
    i = s ? find_name(nm, s, len) : -1;
    if (i < 0) {
        quote_text(s ? s : "", s ? len : 0, t, sizeof(t));
        if (scalar_name(L, k, name, sizeof(name)) < 0)
            name[0] = 0;
        hint(nm, name[0] ? name : NULL, h, sizeof(h));
        return fail(L, TA_ERR_PARSE, k, NULL, "unknown key '%s' in %s%s", t, where, h);
    }
    if (seen[i]) {
        if (!node_loc(L, seen[i], &line, &col, 0))
            line = col = 0;
        return fail(L, TA_ERR_PARSE, k, NULL,
                    "duplicate key '%s' in %s (first given at line %d, column %d)",
                    nm->at(nm->ctx, (size_t)i), where, line, col);
    }
    seen[i] = k;
    return i;
}

static int need_map(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what)
{
    char t[128];
    if (is_map(v))
        return 0;
    return fail(L, TA_ERR_TYPE, v, k, "%s: expected a mapping, got %s", what,
                describe(L, v, t, sizeof(t)));
}

/* ---- scalars ------------------------------------------------------------- */

static int yaml_special(const char *s)
{
    static const char *const sp[] = { ".nan", ".inf" };
    size_t i, k;
    if (*s == '+' || *s == '-')
        s++;
    for (k = 0; k < TA_ARRAY_SIZE(sp); k++) {
        for (i = 0; sp[k][i] && s[i] && (s[i] | 0x20) == sp[k][i]; i++)
            ;
        if (!sp[k][i] && !s[i])
            return 1;
    }
    return 0;
}

static int get_number(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what,
                      double *out)
{
    char buf[128], t[80];
    const char *s, *end = NULL;
    size_t len = 0;
    double x;
    if (!is_scalar(L, v) || fy_node_get_style(v) != FYNS_PLAIN)
        return fail(L, TA_ERR_TYPE, v, k, "%s: expected a number, got %s", what,
                    describe(L, v, t, sizeof(t)));
    s = scalar_text(L, v, &len);
    quote_text(s, len, t, sizeof(t));
    if (len >= sizeof(buf) || memchr(s, 0, len))
        return fail(L, TA_ERR_TYPE, v, k, "%s: expected a number, got '%s'", what, t);
    memcpy(buf, s, len);
    buf[len] = 0;
    if (yaml_special(buf))
        return fail(L, TA_ERR_RANGE, v, k, "%s: expected a finite number, got '%s'", what, t);
    if (buf[0] == ' ' || buf[0] == '\t' || ta_parse_double(buf, &x, &end) < 0 || !end ||
        end != buf + len)
        return fail(L, TA_ERR_TYPE, v, k, "%s: expected a number, got '%s'", what, t);
    if (!ta_isfinite(x))
        return fail(L, TA_ERR_RANGE, v, k, "%s: expected a finite number, got '%s'", what, t);
    *out = x;
    return 0;
}

static int get_integer(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what,
                       double *out)
{
    char t[128];
    int r = get_number(L, v, k, what, out);
    if (r < 0)
        return r;
    if (*out != floor(*out))
        return fail(L, TA_ERR_TYPE, v, k, "%s: expected an integer, got %s", what,
                    describe(L, v, t, sizeof(t)));
    return 0;
}

/* An integer in [lo, hi]. */
static int get_int_in(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what,
                      long lo, long hi, int *out)
{
    double x;
    int r = get_integer(L, v, k, what, &x);
    if (r < 0)
        return r;
    if (x < (double)lo || x > (double)hi)
        return fail(L, TA_ERR_RANGE, v, k, "%s must lie in %ld..%ld, got %.17g", what, lo, hi, x);
    *out = (int)x;
    return 0;
}

/* true/false (or the integers 0 and 1). */
static int get_bool(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what, int *out)
{
    char t[128];
    const char *s;
    size_t len = 0;
    if (is_scalar(L, v) && fy_node_get_style(v) == FYNS_PLAIN) {
        s = scalar_text(L, v, &len);
        if ((len == 4 && !memcmp(s, "true", 4)) || (len == 1 && s[0] == '1')) {
            *out = 1;
            return 0;
        }
        if ((len == 5 && !memcmp(s, "false", 5)) || (len == 1 && s[0] == '0')) {
            *out = 0;
            return 0;
        }
    }
    return fail(L, TA_ERR_TYPE, v, k, "%s: expected true or false, got %s", what,
                describe(L, v, t, sizeof(t)));
}

/* A name out of `nm`, with a suggestion when unknown. */
static int get_choice(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what,
                      const char *noun, const struct names *nm, int *out)
{
    char name[LD_NAME], t[128], h[320];
    const char *s;
    size_t len = 0;
    int i;
    if (!is_scalar(L, v) || fy_node_get_style(v) == FYNS_ALIAS) {
        hint(nm, NULL, h, sizeof(h));
        return fail(L, TA_ERR_TYPE, v, k, "%s: expected the name of a %s, got %s%s", what, noun,
                    describe(L, v, t, sizeof(t)), h);
    }
    s = scalar_text(L, v, &len);
    if ((i = find_name(nm, s, len)) >= 0) {
        *out = i;
        return 0;
    }
    quote_text(s, len, t, sizeof(t));
    hint(nm, scalar_name(L, v, name, sizeof(name)) == 0 ? name : NULL, h, sizeof(h));
    return fail(L, TA_ERR_NOTFOUND, v, k, "unknown %s '%s' for %s%s", noun, t, what, h);
}

/* A sequence of exactly n numbers. */
static int get_numbers(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what,
                       const char *shape, int n, double *out)
{
    char t[128], w[200];
    struct fy_node *c;
    void *it = NULL;
    int i = 0, r;
    if (!is_seq(v))
        return fail(L, TA_ERR_TYPE, v, k, "%s: expected %s, got %s", what, shape,
                    describe(L, v, t, sizeof(t)));
    if (fy_node_sequence_item_count(v) != n)
        return fail(L, TA_ERR_TYPE, v, k, "%s: expected %s (%d numbers), got %d", what, shape, n,
                    fy_node_sequence_item_count(v));
    while ((c = fy_node_sequence_iterate(v, &it)) != NULL) {
        snprintf(w, sizeof(w), "%s[%d]", what, i);
        if ((r = get_number(L, c, v, w, &out[i])) < 0)
            return r;
        i++;
    }
    return 0;
}

static int get_vec3(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what,
                    double out[3])
{
    return get_numbers(L, v, k, what, "[x, y, z]", 3, out);
}

/* ---- time functions and bindings ----------------------------------------- */

enum { TF_KIND, TF_P, TF_POINTS, TF_NKEYS };
static const char *const tf_keys[] = { "kind", "p", "points", NULL };

static int get_timefn(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what,
                      struct ta_timefn *f)
{
    struct names kinds = { timefn_at, NULL, TA_TIMEFN_KIND_COUNT };
    struct names keys = strv_names(tf_keys);
    struct fy_node *seen[TF_NKEYS] = { NULL }, *val[TF_NKEYS] = { NULL };
    struct fy_node_pair *pr;
    struct ta_error lerr;
    char t[128], w[200];
    void *it = NULL;
    int kind, r, i;

    ta_timefn_default(f);
    if (is_scalar(L, v)) {
        if ((r = get_choice(L, v, k, what, "time function", &kinds, &kind)) < 0)
            return r;
        f->kind = (enum ta_timefn_kind)kind;
        return 0;
    }
    if (!is_map(v))
        return fail(L, TA_ERR_TYPE, v, k,
                    "%s: expected a time function (a name such as smoothstep, {kind: power, "
                    "p: 2} or {kind: piecewise, points: [[t, y], ...]}), got %s",
                    what, describe(L, v, t, sizeof(t)));
    snprintf(w, sizeof(w), "time function of %s", what);
    while ((pr = fy_node_mapping_iterate(v, &it)) != NULL) {
        if ((i = match_key(L, fy_node_pair_key(pr), w, &keys, seen)) < 0)
            return i;
        val[i] = fy_node_pair_value(pr);
    }
    if (!seen[TF_KIND])
        return fail(L, TA_ERR_PARSE, v, k, "%s: a time function mapping needs a 'kind'", what);
    snprintf(w, sizeof(w), "%s.kind", what);
    if ((r = get_choice(L, val[TF_KIND], seen[TF_KIND], w, "time function", &kinds, &kind)) < 0)
        return r;
    f->kind = (enum ta_timefn_kind)kind;
    if (seen[TF_P] && f->kind != TA_TIMEFN_POWER)
        return fail(L, TA_ERR_PARSE, seen[TF_P], NULL,
                    "%s: key 'p' applies only to time functions of kind power", what);
    if (seen[TF_POINTS] && f->kind != TA_TIMEFN_PIECEWISE)
        return fail(L, TA_ERR_PARSE, seen[TF_POINTS], NULL,
                    "%s: key 'points' applies only to time functions of kind piecewise", what);
    if (f->kind == TA_TIMEFN_PIECEWISE && !seen[TF_POINTS])
        return fail(L, TA_ERR_PARSE, v, k, "%s: a piecewise time function needs 'points'", what);
    if (seen[TF_P]) {
        snprintf(w, sizeof(w), "%s.p", what);
        if ((r = get_number(L, val[TF_P], seen[TF_P], w, &f->p)) < 0)
            return r;
    }
    if (seen[TF_POINTS]) {
        struct fy_node *pts = val[TF_POINTS], *c;
        int n;
        it = NULL;
        if (!is_seq(pts))
            return fail(L, TA_ERR_TYPE, pts, seen[TF_POINTS],
                        "%s.points: expected [[t, y], ...], got %s", what,
                        describe(L, pts, t, sizeof(t)));
        n = fy_node_sequence_item_count(pts);
        if (n < 2 || n > TA_TIMEFN_MAX_POINTS)
            return fail(L, TA_ERR_RANGE, pts, seen[TF_POINTS],
                        "%s.points: a piecewise time function needs 2 to %d points, got %d",
                        what, TA_TIMEFN_MAX_POINTS, n);
        f->npoints = n;
        i = 0;
        while ((c = fy_node_sequence_iterate(pts, &it)) != NULL) {
            double ty[2];
            snprintf(w, sizeof(w), "%s.points[%d]", what, i);
            if ((r = get_numbers(L, c, pts, w, "[t, y]", 2, ty)) < 0)
                return r;
            f->t[i] = ty[0];
            f->y[i] = ty[1];
            i++;
        }
    }
    if ((r = ta_timefn_check(f, &lerr)) < 0)
        return fail(L, r, v, k, "%s: %s", what, lerr.msg);
    return 0;
}

enum { BD_A, BD_B, BD_F, BD_NKEYS };
static const char *const bind_keys[] = { "a", "b", "f", NULL };

static int set_binding(struct ld *L, ta_effect *e, const char *key, struct fy_node *v,
                       struct fy_node *k, const char *what)
{
    struct names keys = strv_names(bind_keys);
    struct fy_node *seen[BD_NKEYS] = { NULL };
    struct fy_node_pair *pr;
    struct ta_binding b;
    struct ta_error lerr;
    char w[200];
    void *it = NULL;
    int i, r = 0;

    b.a = 0;
    b.b = 1;
    ta_timefn_default(&b.f);
    snprintf(w, sizeof(w), "binding of %s", what);
    while ((pr = fy_node_mapping_iterate(v, &it)) != NULL) {
        struct fy_node *kn = fy_node_pair_key(pr), *vn = fy_node_pair_value(pr);
        char wk[200];
        if ((i = match_key(L, kn, w, &keys, seen)) < 0)
            return i;
        snprintf(wk, sizeof(wk), "%s.%s", what, bind_keys[i]);
        switch (i) {
        case BD_A: r = get_number(L, vn, kn, wk, &b.a); break;
        case BD_B: r = get_number(L, vn, kn, wk, &b.b); break;
        default: r = get_timefn(L, vn, kn, wk, &b.f); break;
        }
        if (r < 0)
            return r;
    }
    if ((r = ta_effect_bind(e, key, &b, &lerr)) < 0)
        return fail(L, r, v, k, "%s", lerr.msg);
    return 0;
}

/* ---- effect parameters --------------------------------------------------- */

static int set_param(struct ld *L, ta_effect *e, const struct ta_param_def *pd,
                     struct fy_node *v, struct fy_node *k)
{
    const struct ta_effect_info *info = ta_effect_info_of(e);
    struct ta_error lerr;
    char what[160], t[80];
    double x, vec[3];
    int r = 0, b;

    memset(&lerr, 0, sizeof(lerr));
    snprintf(what, sizeof(what), "%s.%s", info->name, pd->key);
    switch (pd->type) {
    case TA_PARAM_FLOAT:
        if (is_map(v))
            return set_binding(L, e, pd->key, v, k, what);
        if ((r = get_number(L, v, k, what, &x)) < 0)
            return r;
        r = ta_effect_set_float(e, pd->key, x, &lerr);
        break;
    case TA_PARAM_INT:
        if ((r = get_integer(L, v, k, what, &x)) < 0)
            return r;
        r = ta_effect_set_float(e, pd->key, x, &lerr);
        break;
    case TA_PARAM_BOOL:
        if ((r = get_bool(L, v, k, what, &b)) < 0)
            return r;
        r = ta_effect_set_int(e, pd->key, b, &lerr);
        break;
    case TA_PARAM_VEC3:
        if ((r = get_vec3(L, v, k, what, vec)) < 0)
            return r;
        r = ta_effect_set_vec3(e, pd->key, vec, &lerr);
        break;
    case TA_PARAM_ENUM: {
        struct names nm = strv_names(pd->enums);
        int idx;
        if ((r = get_choice(L, v, k, what, "choice", &nm, &idx)) < 0)
            return r;
        r = ta_effect_set_enum(e, pd->key, pd->enums[idx], &lerr);
        break;
    }
    case TA_PARAM_COLORS:
    case TA_PARAM_FLOATS: {
        double cols[TA_PALETTE_MAX][3], list[TA_LIST_MAX];
        int max = pd->type == TA_PARAM_COLORS ? TA_PALETTE_MAX : TA_LIST_MAX, n, i = 0;
        struct fy_node *c;
        void *it = NULL;
        const char *shape = pd->type == TA_PARAM_COLORS ? "[[r, g, b], ...]" : "[v, ...]";
        if (!is_seq(v))
            return fail(L, TA_ERR_TYPE, v, k, "%s: expected %s, got %s", what, shape,
                        describe(L, v, t, sizeof(t)));
        n = fy_node_sequence_item_count(v);
        if (n > max)
            return fail(L, TA_ERR_RANGE, v, k, "%s holds at most %d %s, got %d", what, max,
                        pd->type == TA_PARAM_COLORS ? "colours" : "numbers", n);
        while ((c = fy_node_sequence_iterate(v, &it)) != NULL) {
            char w[200];
            snprintf(w, sizeof(w), "%s[%d]", what, i);
            if (pd->type == TA_PARAM_COLORS)
                r = get_numbers(L, c, v, w, "[r, g, b]", 3, cols[i]);
            else
                r = get_number(L, c, v, w, &list[i]);
            if (r < 0)
                return r;
            i++;
        }
        if (pd->type == TA_PARAM_COLORS)
            r = ta_effect_set_colors(e, pd->key, (size_t)n, (const double(*)[3])cols, &lerr);
        else
            r = ta_effect_set_floats(e, pd->key, (size_t)n, list, &lerr);
        break;
    }
    case TA_PARAM_TIMEFN: {
        struct ta_timefn f;
        if ((r = get_timefn(L, v, k, what, &f)) < 0)
            return r;
        r = ta_effect_set_timefn(e, pd->key, &f, &lerr);
        break;
    }
    case TA_PARAM_TIMEFNS: {
        struct ta_timefn *fs;
        struct fy_node *c;
        void *it = NULL;
        int n, i = 0;
        if (!is_seq(v))
            return fail(L, TA_ERR_TYPE, v, k, "%s: expected a list of time functions, got %s",
                        what, describe(L, v, t, sizeof(t)));
        n = fy_node_sequence_item_count(v);
        if (n > TA_LIST_MAX)
            return fail(L, TA_ERR_RANGE, v, k, "%s holds at most %d time functions, got %d", what,
                        TA_LIST_MAX, n);
        fs = malloc((size_t)(n ? n : 1) * sizeof(*fs));
        if (!fs)
            return fail(L, TA_ERR_NOMEM, v, k, "%s: out of memory", what);
        while ((c = fy_node_sequence_iterate(v, &it)) != NULL) {
            char w[200];
            snprintf(w, sizeof(w), "%s[%d]", what, i);
            if ((r = get_timefn(L, c, v, w, &fs[i])) < 0) {
                free(fs);
                return r; /* reported */
            }
            i++;
        }
        r = ta_effect_set_timefns(e, pd->key, (size_t)n, fs, &lerr);
        free(fs);
        break;
    }
    default:
        return fail(L, TA_ERR_TYPE, k, NULL, "%s: parameter type not supported by scene files",
                    what);
    }
    if (r < 0)
        return fail(L, r, v, k, "%s", lerr.msg);
    return 0;
}

/* ---- effects and sections ------------------------------------------------ */

static const char *const section_names[TA_EFFECT_KIND_COUNT] = {
    [TA_EFFECT_BASE] = "base",
    [TA_EFFECT_MOTION] = "motions",
    [TA_EFFECT_SHAPE] = "shapes",
    [TA_EFFECT_COLOR] = "color",
};

static const int section_max[TA_EFFECT_KIND_COUNT] = {
    [TA_EFFECT_BASE] = TA_MAX_TERMS,
    [TA_EFFECT_MOTION] = TA_MAX_MOTIONS,
    [TA_EFFECT_SHAPE] = TA_MAX_SHAPES,
    [TA_EFFECT_COLOR] = 1,
};

/* An effect's id: [a-z][a-z0-9]*, at most LD_IDLEN characters, unique in
 * the scene (it names the effect's exposed parameters). */
static int load_id(struct ld *L, struct fy_node *v, const char *effect, char *id)
{
    size_t n, k;
    int j;
    if (scalar_name(L, v, id, LD_IDLEN + 1) < 0)
        return fail(L, TA_ERR_PARSE, v, NULL, "%s: an id is a name of 1 to %d lower-case letters "
                    "and digits, a letter first", effect, LD_IDLEN);
    n = strlen(id);
    for (k = 0; k < n; k++)
        if (!((id[k] >= 'a' && id[k] <= 'z') || (k && id[k] >= '0' && id[k] <= '9')))
            return fail(L, TA_ERR_PARSE, v, NULL, "%s: an id is a name of 1 to %d lower-case "
                        "letters and digits, a letter first, not '%s'", effect, LD_IDLEN, id);
    for (j = 0; j < L->nids; j++)
        if (!strcmp(L->ids[j], id))
            return fail(L, TA_ERR_PARSE, v, NULL, "%s: the id '%s' is already used by another "
                        "effect", effect, id);
    if (L->nids == LD_MAXIDS)
        return fail(L, TA_ERR_LIMIT, v, NULL, "a scene holds at most %d ids", LD_MAXIDS);
    snprintf(L->ids[L->nids++], LD_IDLEN + 1, "%s", id);
    return 0;
}

/* expose: [key, ...] (or one key): each a number parameter of the effect,
 * exposed as STEM_key (STEM: the id, else the effect's name). */
static int load_expose(struct ld *L, ta_effect *e, const struct ta_effect_info *info,
                       struct fy_node *v, struct fy_node *k, const char *stem)
{
    struct fy_node *list[LD_MAXIDS], *c;
    void *it = NULL;
    int r, j, n = 0, m;
    if (is_scalar(L, v)) {
        list[n++] = v;
    } else if (!is_seq(v)) {
        return fail(L, TA_ERR_TYPE, v, k, "%s: expose takes a parameter name or a list of them",
                    info->name);
    } else {
        while ((c = fy_node_sequence_iterate(v, &it)) != NULL) {
            if (n == LD_MAXIDS)
                return fail(L, TA_ERR_LIMIT, c, v, "a scene exposes at most %d parameters",
                            LD_MAXIDS);
            list[n++] = c;
        }
    }
    for (m = 0; m < n; m++) {
        char key[LD_NAME], name[2 * LD_NAME], t[128];
        struct ta_error lerr;
        size_t q;
        c = list[m];
        if (scalar_name(L, c, key, sizeof(key)) < 0)
            return fail(L, TA_ERR_PARSE, c, v, "%s: expose lists parameter names, got %s",
                        info->name, describe(L, c, t, sizeof(t)));
        for (q = 0; q < info->nparams; q++)
            if (!strcmp(info->params[q].key, key))
                break;
        if (q == info->nparams)
            return fail(L, TA_ERR_NOTFOUND, c, NULL, "%s has no parameter '%s' to expose",
                        info->name, key);
        if (info->params[q].type != TA_PARAM_FLOAT)
            return fail(L, TA_ERR_TYPE, c, NULL, "%s.%s is not a number parameter: only those "
                        "can be exposed", info->name, key);
        snprintf(name, sizeof(name), "%s_%s", stem, key);
        if (strlen(name) > 31)
            return fail(L, TA_ERR_RANGE, c, NULL, "the exposed name '%s' is longer than 31 "
                        "characters: give %s a shorter id", name, info->name);
        for (j = 0; j < L->nexposed; j++)
            if (!strcmp(L->exposed[j], name))
                return fail(L, TA_ERR_PARSE, c, NULL, "'%s' is exposed twice: give one of the "
                            "%s effects an id (id: NAME)", name, info->name);
        if (L->nexposed == LD_MAXIDS)
            return fail(L, TA_ERR_LIMIT, c, NULL, "a scene exposes at most %d parameters",
                        LD_MAXIDS);
        memset(&lerr, 0, sizeof(lerr));
        if ((r = ta_effect_expose(e, key, name, &lerr)) < 0)
            return fail(L, r, c, NULL, "%s", lerr.msg);
        snprintf(L->exposed[L->nexposed++], LD_NAME, "%s", name);
    }
    return 0;
}

static int load_effect(struct ld *L, struct fy_node *item, enum ta_effect_kind kind)
{
    const char *section = section_names[kind];
    struct names effects = { effect_at, NULL, ta_effect_count() };
    const struct ta_effect_info *info;
    struct fy_node *namen, *params = NULL, *seen[LD_MAXKEYS] = { NULL };
    struct fy_node *vals[LD_MAXKEYS] = { NULL };
    struct fy_node_pair *pr;
    struct ta_error lerr;
    struct names pn;
    ta_effect *e = NULL;
    char name[LD_NAME], t[128], h[320], w[160], id[LD_IDLEN + 1] = "";
    struct fy_node *idn = NULL, *expn = NULL, *expk = NULL;
    const char *s;
    size_t len = 0;
    void *it = NULL;
    int r, i;

    if (is_map(item)) {
        int n = fy_node_mapping_item_count(item);
        if (n != 1) {
            struct fy_node_pair *second = n > 1 ? fy_node_mapping_get_by_index(item, 1) : NULL;
            if (second)
                return fail(L, TA_ERR_PARSE, fy_node_pair_key(second), item,
                            "each item of %s is one effect, 'name: {parameters}'; "
                            "found a second key %s (indent parameters under the effect)",
                            section, describe(L, fy_node_pair_key(second), t, sizeof(t)));
            return fail(L, TA_ERR_PARSE, item, NULL,
                        "each item of %s is one effect, 'name: {parameters}'; got an empty "
                        "mapping", section);
        }
        pr = fy_node_mapping_get_by_index(item, 0);
        namen = fy_node_pair_key(pr);
        params = fy_node_pair_value(pr);
    } else if (is_scalar(L, item)) {
        namen = item;
    } else {
        return fail(L, TA_ERR_TYPE, item, NULL,
                    "each item of %s is an effect, 'name: {parameters}', got %s", section,
                    describe(L, item, t, sizeof(t)));
    }
    if (!is_scalar(L, namen))
        return fail(L, TA_ERR_PARSE, namen, item, "an effect name in %s must be a name, got %s",
                    section, describe(L, namen, t, sizeof(t)));
    s = scalar_text(L, namen, &len);
    if (scalar_name(L, namen, name, sizeof(name)) < 0 || !(info = ta_effect_info_find(name))) {
        /* Suggest an effect of this section's kind, else any effect. */
        const char *kinded[LD_MAXEFFECTS], *any;
        struct names kn = { strv_at, kinded, 0 };
        int named = scalar_name(L, namen, name, sizeof(name)) == 0;
        for (i = 0; (size_t)i < effects.n && kn.n < LD_MAXEFFECTS; i++)
            if (ta_effect_info_get((size_t)i)->kind == kind)
                kinded[kn.n++] = ta_effect_info_get((size_t)i)->name;
        quote_text(s, len, t, sizeof(t));
        if (named && !suggest(&kn, name) && (any = suggest(&effects, name)) != NULL)
            snprintf(h, sizeof(h), "; did you mean '%s' (a %s effect)?", any,
                     ta_effect_kind_name(ta_effect_info_find(any)->kind));
        else
            hint(&kn, named ? name : NULL, h, sizeof(h));
        return fail(L, TA_ERR_NOTFOUND, namen, NULL, "unknown effect '%s' in %s%s", t, section, h);
    }
    if (info->kind != kind)
        return fail(L, TA_ERR_PARSE, namen, NULL,
                    "effect '%s' is a %s effect and cannot be used in %s (it belongs under %s)",
                    info->name, ta_effect_kind_name(info->kind), section,
                    section_names[info->kind]);
    if (info->nparams > LD_MAXKEYS)
        return fail(L, TA_ERR_LIMIT, namen, NULL, "effect '%s' has more parameters than the "
                    "loader handles (%d)", info->name, LD_MAXKEYS);
    memset(&lerr, 0, sizeof(lerr));
    if ((r = ta_scene_add(L->scene, info->name, &e, &lerr)) < 0)
        return fail(L, r, namen, NULL, "%s", lerr.msg);
    if (is_empty(L, params))
        goto check;
    snprintf(w, sizeof(w), "parameters of %s", info->name);
    if ((r = need_map(L, params, namen, w)) < 0)
        return r;
    pn.at = param_at;
    pn.ctx = info->params;
    pn.n = info->nparams;
    while ((pr = fy_node_mapping_iterate(params, &it)) != NULL) {
        struct fy_node *kn = fy_node_pair_key(pr);
        char key[LD_NAME];
        if (scalar_name(L, kn, key, sizeof(key)) == 0 && !strcmp(key, "id")) {
            if (idn)
                return fail(L, TA_ERR_PARSE, kn, NULL, "%s: 'id' is given twice", info->name);
            idn = fy_node_pair_value(pr);
            continue;
        }
        if (scalar_name(L, kn, key, sizeof(key)) == 0 && !strcmp(key, "expose")) {
            if (expn)
                return fail(L, TA_ERR_PARSE, kn, NULL, "%s: 'expose' is given twice", info->name);
            expn = fy_node_pair_value(pr);
            expk = kn;
            continue;
        }
        if ((i = match_key(L, kn, info->name, &pn, seen)) < 0)
            return i;
        vals[i] = fy_node_pair_value(pr);
        if ((r = set_param(L, e, &info->params[i], vals[i], kn)) < 0)
            return r;
    }
    if (idn && (r = load_id(L, idn, info->name, id)) < 0)
        return r;
    if (expn && (r = load_expose(L, e, info, expn, expk, idn ? id : info->name)) < 0)
        return r;
check:
    /* What the parameters' ranges cannot say (remap's lo below hi, palettes
     * of one size...), here rather than at ta_prog_create, so that the
     * message has a place: the parameter at fault, or the effect's name when
     * it was not given. */
    memset(&lerr, 0, sizeof(lerr));
    if ((r = ta_effect_check(e, L->loop, &lerr, NULL, &i)) < 0)
        return fail(L, r, i >= 0 && (size_t)i < info->nparams ? vals[i] : NULL,
                    i >= 0 && (size_t)i < info->nparams && seen[i] ? seen[i] : namen, "%s",
                    lerr.msg);
    return 0;
}

static int load_section(struct ld *L, struct fy_node *v, enum ta_effect_kind kind)
{
    const char *section = section_names[kind];
    struct fy_node *c;
    void *it = NULL;
    int r, i = 0, max = section_max[kind];
    if (is_empty(L, v))
        return 0;
    if (!is_seq(v))
        return load_effect(L, v, kind);
    while ((c = fy_node_sequence_iterate(v, &it)) != NULL) {
        if (i >= max)
            return fail(L, TA_ERR_LIMIT, c, v, "%s holds at most %d effect%s", section, max,
                        max == 1 ? "" : "s");
        if ((r = load_effect(L, c, kind)) < 0)
            return r;
        i++;
    }
    return 0;
}

/* ---- settings ------------------------------------------------------------ */

enum { V_X, V_Y, V_Z, V_NKEYS };
static const char *const view_keys[] = { "x", "y", "z", NULL };

static int load_view(struct ld *L, struct fy_node *v, struct fy_node *k, struct ta_view *view)
{
    struct names keys = strv_names(view_keys);
    struct fy_node *seen[V_NKEYS] = { NULL };
    struct fy_node_pair *pr;
    void *it = NULL;
    int i, r;
    if ((r = need_map(L, v, k, "view")) < 0)
        return r;
    while ((pr = fy_node_mapping_iterate(v, &it)) != NULL) {
        struct fy_node *kn = fy_node_pair_key(pr), *vn = fy_node_pair_value(pr);
        double w[2];
        if ((i = match_key(L, kn, "view", &keys, seen)) < 0)
            return i;
        if (i == V_Z) {
            if ((r = get_number(L, vn, kn, "view.z", &view->z)) < 0)
                return r;
            L->at_z = vn;
            continue;
        }
        if (i == V_X)
            L->at_x = vn;
        else
            L->at_y = vn;
        if ((r = get_numbers(L, vn, kn, i == V_X ? "view.x" : "view.y",
                             i == V_X ? "[x0, x1]" : "[y0, y1]", 2, w)) < 0)
            return r;
        if (!(w[1] > w[0]))
            return fail(L, TA_ERR_RANGE, vn, kn, "view.%s: the window needs %s0 < %s1, got [%g, %g]",
                        view_keys[i], view_keys[i], view_keys[i], w[0], w[1]);
        if (i == V_X) {
            view->x0 = w[0];
            view->x1 = w[1];
        } else {
            view->y0 = w[0];
            view->y1 = w[1];
        }
    }
    return 0;
}

enum { C_TYPE, C_PROJECTION, C_FOV, C_DISTANCE, C_RADIUS, C_LIT, C_LIGHT, C_AMBIENT,
       C_BACKGROUND, C_NKEYS };
static const char *const camera_keys[] = { "type", "projection", "fov", "distance", "radius",
                                           "lit", "light", "ambient", "background", NULL };
static const char *const camera_types[] = { "plane", "sphere", NULL };
static const char *const camera_projections[] = { "orthographic", "perspective", NULL };

/* A number in (lo, hi) (open) or [lo, hi] (closed). */
static int get_real_in(struct ld *L, struct fy_node *v, struct fy_node *k, const char *what,
                       double lo, double hi, int open, double *out)
{
    double x;
    int r = get_number(L, v, k, what, &x);
    if (r < 0)
        return r;
    if (open ? !(x > lo && x < hi) : !(x >= lo && x <= hi))
        return fail(L, TA_ERR_RANGE, v, k, "%s must lie in %c%g, %g%c, got %.17g", what,
                    open ? '(' : '[', lo, hi, open ? ')' : ']', x);
    *out = x;
    return 0;
}

static int load_camera(struct ld *L, struct fy_node *v, struct fy_node *k, struct ta_camera *c)
{
    struct names keys = strv_names(camera_keys);
    struct names types = strv_names(camera_types), projs = strv_names(camera_projections);
    struct fy_node *seen[C_NKEYS] = { NULL };
    struct fy_node_pair *pr;
    void *it = NULL;
    int i, r = 0, x;
    if ((r = need_map(L, v, k, "camera")) < 0)
        return r;
    while ((pr = fy_node_mapping_iterate(v, &it)) != NULL) {
        struct fy_node *kn = fy_node_pair_key(pr), *vn = fy_node_pair_value(pr);
        char what[64];
        if ((i = match_key(L, kn, "camera", &keys, seen)) < 0)
            return i;
        snprintf(what, sizeof(what), "camera.%s", camera_keys[i]);
        switch (i) {
        case C_TYPE:
            if ((r = get_choice(L, vn, kn, what, "camera type", &types, &x)) == 0)
                c->kind = (enum ta_camera_kind)x;
            break;
        case C_PROJECTION:
            if ((r = get_choice(L, vn, kn, what, "projection", &projs, &x)) == 0)
                c->projection = (enum ta_projection)x;
            break;
        case C_FOV: r = get_real_in(L, vn, kn, what, 0, 170, 1, &c->fov); break;
        case C_DISTANCE:
            r = get_real_in(L, vn, kn, what, 0, 1e6, 1, &c->distance);
            L->at_distance = vn;
            break;
        case C_RADIUS:
            r = get_real_in(L, vn, kn, what, 0, 1e6, 1, &c->radius);
            L->at_radius = vn;
            break;
        case C_LIT: r = get_bool(L, vn, kn, what, &c->lit); break;
        case C_LIGHT: r = get_vec3(L, vn, kn, what, c->light); break;
        case C_AMBIENT: r = get_real_in(L, vn, kn, what, 0, 1, 0, &c->ambient); break;
        default:
            if ((r = get_vec3(L, vn, kn, what, c->background)) == 0 &&
                (c->background[0] < 0 || c->background[1] < 0 || c->background[2] < 0))
                r = fail(L, TA_ERR_RANGE, vn, kn, "%s: colour components must be >= 0", what);
            break;
        }
        if (r < 0)
            return r;
    }
    return 0;
}

/* ---- the top level ------------------------------------------------------- */

enum { K_TEXANIM, K_FRAMES, K_SIZE, K_LOOP, K_VIEW, K_CAMERA, K_MOTIONS, K_BASE, K_SHAPES,
       K_COLOR, K_NKEYS };
static const char *const top_keys[] = { "texanim", "frames", "size", "loop", "view", "camera",
                                        "motions", "base", "shapes", "color", NULL };

static int load_root(struct ld *L, struct fy_node *root)
{
    struct names keys = strv_names(top_keys);
    struct fy_node *seen[K_NKEYS] = { NULL }, *val[K_NKEYS] = { NULL };
    struct fy_node_pair *pr;
    struct ta_scene_settings st;
    struct ta_error lerr;
    ta_scene *scratch = NULL;
    char t[128];
    void *it = NULL;
    double version;
    int i, r;

    if (!is_map(root))
        return fail(L, TA_ERR_PARSE, root, NULL,
                    "a scene file is a mapping that starts with 'texanim: 1', got %s",
                    describe(L, root, t, sizeof(t)));
    while ((pr = fy_node_mapping_iterate(root, &it)) != NULL) {
        if ((i = match_key(L, fy_node_pair_key(pr), "the scene (top level)", &keys, seen)) < 0)
            return i;
        val[i] = fy_node_pair_value(pr);
    }
    if (!seen[K_TEXANIM])
        return fail(L, TA_ERR_PARSE, root, NULL,
                    "missing format version: a scene file needs 'texanim: 1'");
    if ((r = get_number(L, val[K_TEXANIM], seen[K_TEXANIM], "texanim (the format version)",
                        &version)) < 0)
        return r;
    if (version != 1)
        return fail(L, TA_ERR_PARSE, val[K_TEXANIM], seen[K_TEXANIM],
                    "unsupported format version %g: this library reads texanim: 1", version);

    ta_scene_settings_default(&st);
    if (seen[K_FRAMES] &&
        (r = get_int_in(L, val[K_FRAMES], seen[K_FRAMES], "frames", 1, TA_MAX_FRAMES,
                        &st.frames)) < 0)
        return r;
    if (seen[K_SIZE]) {
        struct fy_node *v = val[K_SIZE];
        if (!is_seq(v) || fy_node_sequence_item_count(v) != 2)
            return fail(L, TA_ERR_TYPE, v, seen[K_SIZE],
                        "size: expected [width, height], got %s", describe(L, v, t, sizeof(t)));
        if ((r = get_int_in(L, fy_node_sequence_get_by_index(v, 0), v, "size (width)", 1,
                            TA_MAX_IMAGE_SIZE, &st.width)) < 0 ||
            (r = get_int_in(L, fy_node_sequence_get_by_index(v, 1), v, "size (height)", 1,
                            TA_MAX_IMAGE_SIZE, &st.height)) < 0)
            return r;
    }
    if (seen[K_LOOP] && (r = get_bool(L, val[K_LOOP], seen[K_LOOP], "loop", &st.loop)) < 0)
        return r;
    if (seen[K_VIEW] && (r = load_view(L, val[K_VIEW], seen[K_VIEW], &st.view)) < 0)
        return r;
    if (seen[K_CAMERA] && (r = load_camera(L, val[K_CAMERA], seen[K_CAMERA], &st.camera)) < 0)
        return r;
    /* What the renderers derive from the view and the camera, reported at
     * the number at fault (or the section that left it at its default). */
    L->at_view = seen[K_VIEW] ? val[K_VIEW] : NULL;
    L->at_camera = seen[K_CAMERA] ? val[K_CAMERA] : NULL;
    {
        enum ta_settings_field f;
        char msg[300];
        if (ta_settings_check_camera(&st, &f, msg, sizeof(msg)) < 0) {
            struct fy_node *at = f == TA_SF_VIEW_X     ? L->at_x
                                 : f == TA_SF_VIEW_Y   ? L->at_y
                                 : f == TA_SF_VIEW_Z   ? L->at_z
                                 : f == TA_SF_DISTANCE ? L->at_distance
                                                       : L->at_radius;
            struct fy_node *sect = f <= TA_SF_VIEW_Z ? L->at_view : L->at_camera;
            /* a camera left at its defaults: the distance is the view's z */
            if (!at && f == TA_SF_DISTANCE)
                at = L->at_z ? L->at_z : L->at_radius;
            if (!at)
                at = sect ? sect : (L->at_camera ? L->at_camera : L->at_view);
            return fail(L, TA_ERR_RANGE, at ? at : root, NULL, "%s", msg);
        }
    }
    /* Validate on a scratch scene without a logger, so that a failure is
     * logged once, with its location. */
    memset(&lerr, 0, sizeof(lerr));
    if ((r = ta_scene_create(&scratch, NULL)) < 0)
        return fail(L, r, root, NULL, "out of memory");
    r = ta_scene_set_settings(scratch, &st, &lerr);
    ta_scene_destroy(&scratch);
    if (r < 0)
        return fail(L, r, root, NULL, "%s", lerr.msg);
    if ((r = ta_scene_set_settings(L->scene, &st, &lerr)) < 0)
        return fail(L, r, root, NULL, "%s", lerr.msg);

    L->loop = st.loop;
    if ((r = load_section(L, val[K_MOTIONS], TA_EFFECT_MOTION)) < 0 ||
        (r = load_section(L, val[K_BASE], TA_EFFECT_BASE)) < 0 ||
        (r = load_section(L, val[K_SHAPES], TA_EFFECT_SHAPE)) < 0 ||
        (r = load_section(L, val[K_COLOR], TA_EFFECT_COLOR)) < 0)
        return r;
    /* ta_prog_create needs a base texture: say so here, at the empty base
     * section (its key) or at the top of the file. */
    if (!ta_scene_count(L->scene, TA_EFFECT_BASE))
        return fail(L, TA_ERR_STATE, seen[K_BASE] ? val[K_BASE] : root, seen[K_BASE],
                    "the scene has no base texture: give at least one under 'base' "
                    "(e.g. 'base: fbm')");
    /* A view so far out that the noise's coordinates overflow is known
     * only once the scene is lowered (the scales multiply it): lowered
     * here, silently, to report it at the view's largest number. Any other
     * failure is ta_prog_create's to report to the caller. */
    if (seen[K_VIEW]) {
        ta_prog *lowered = NULL;
        r = ta_prog_create(&lowered, L->scene, NULL, &lerr);
        ta_prog_destroy(&lowered);
        if (r == TA_ERR_RANGE &&
            !strncmp(lerr.msg, TA_MSG_COORD_OVERFLOW, strlen(TA_MSG_COORD_OVERFLOW))) {
            const struct ta_view *w = &st.view;
            double X = fabs(w->x0) > fabs(w->x1) ? fabs(w->x0) : fabs(w->x1);
            double Y = fabs(w->y0) > fabs(w->y1) ? fabs(w->y0) : fabs(w->y1);
            struct fy_node *at = fabs(w->z) >= X && fabs(w->z) >= Y ? L->at_z
                                 : X >= Y                           ? L->at_x
                                                                    : L->at_y;
            return fail(L, TA_ERR_RANGE, at ? at : val[K_VIEW], seen[K_VIEW], "view: %s",
                        lerr.msg);
        }
    }
    return 0;
}

/* Rejects aliases (no alias bombs, no shared structure) and tags. */
static int check_tree(struct ld *L, struct fy_node *n, int depth)
{
    struct fy_node_pair *pr;
    struct fy_node *c;
    void *it = NULL;
    size_t len = 0;
    char t[128];
    int r, line = 0, col = 0;
    if (!n)
        return 0;
    if (depth > LD_MAXDEPTH)
        return fail(L, TA_ERR_LIMIT, n, NULL, "nesting deeper than %d levels", LD_MAXDEPTH);
    if (fy_node_get_type(n) == FYNT_SCALAR && fy_node_get_style(n) == FYNS_ALIAS) {
        const char *s = scalar_text(L, n, &len);
        quote_text(s ? s : "", s ? len : 0, t, sizeof(t));
        return fail(L, TA_ERR_PARSE, n, NULL,
                    "YAML aliases (here *%s) are not allowed in scene files; write the value out",
                    t);
    }
    if (fy_node_get_tag(n, &len)) {
        struct fy_token *tt = fy_node_get_tag_token(n);
        const struct fy_mark *m0 = tt ? fy_token_start_mark(tt) : NULL;
        const struct fy_mark *m1 = tt ? fy_token_end_mark(tt) : NULL;
        const char *s = fy_node_get_tag(n, &len);
        /* The tag as written (fy_node_get_tag gives it resolved). */
        if (m0 && m1 && m0->input_pos < m1->input_pos && m1->input_pos <= L->len) {
            s = L->text + m0->input_pos;
            len = m1->input_pos - m0->input_pos;
        }
        quote_text(s, len, t, sizeof(t));
        if (tok_loc(fy_node_get_tag_token(n), &line, &col))
            return fail_loc(L, TA_ERR_PARSE, line, col,
                            "YAML tags (here %s) are not allowed in scene files", t);
        return fail(L, TA_ERR_PARSE, n, NULL, "YAML tags (here %s) are not allowed in scene files",
                    t);
    }
    if (fy_node_get_type(n) == FYNT_MAPPING) {
        while ((pr = fy_node_mapping_iterate(n, &it)) != NULL)
            if ((r = check_tree(L, fy_node_pair_key(pr), depth + 1)) < 0 ||
                (r = check_tree(L, fy_node_pair_value(pr), depth + 1)) < 0)
                return r;
    } else if (fy_node_get_type(n) == FYNT_SEQUENCE) {
        while ((c = fy_node_sequence_iterate(n, &it)) != NULL)
            if ((r = check_tree(L, c, depth + 1)) < 0)
                return r;
    }
    return 0;
}

/* Refuses YAML anchors (and aliases) from the parser's event stream,
 * before any document is built. libfyaml's documents keep their anchors in
 * a list that each node's release searches, so building and freeing a
 * document costs the square of its anchors (45,000 anchors in a 1 MiB file:
 * 10-48 s, most of it in fy_node_free) however soon the loader then rejects
 * it. Events cost nothing per anchor: the first one ends the pass, and the
 * message gives its place. A syntax error ends the pass too, without a
 * message: the document pass reports it. 0 or a located error. */
static int check_events(struct ld *L, const struct fy_parse_cfg *cfg)
{
    struct fy_parse_cfg pc = *cfg;
    struct fy_diag *quiet = ta_fy_diag_create(diag_discard, NULL);
    struct fy_parser *fyp = NULL;
    struct fy_event *ev;
    int r = 0;
    if (!quiet)
        return fail_loc(L, TA_ERR_NOMEM, 0, 0, "out of memory (YAML diagnostics)");
    pc.diag = quiet;
    fyp = fy_parser_create(&pc);
    if (!fyp || fy_parser_set_string(fyp, L->text, L->len) != 0) {
        r = fail_loc(L, TA_ERR_NOMEM, 0, 0, "out of memory (YAML parser)");
        goto done;
    }
    while (r == 0 && (ev = fy_parser_parse(fyp)) != NULL) {
        struct fy_token *a = NULL, *alias = NULL;
        switch (ev->type) {
        case FYET_SCALAR: a = ev->scalar.anchor; break;
        case FYET_SEQUENCE_START: a = ev->sequence_start.anchor; break;
        case FYET_MAPPING_START: a = ev->mapping_start.anchor; break;
        case FYET_ALIAS: alias = ev->alias.anchor; break;
        default: break;
        }
        if (a || alias) {
            struct fy_token *t = a ? a : alias;
            const struct fy_mark *m0 = fy_token_start_mark(t), *m1 = fy_token_end_mark(t);
            const char *s = "";
            size_t len = 0;
            char q[128];
            int line = 0, col = 0;
            if (m0 && m1 && m0->input_pos <= m1->input_pos && m1->input_pos <= L->len) {
                s = L->text + m0->input_pos;
                len = m1->input_pos - m0->input_pos;
                if (len && (*s == '&' || *s == '*')) {
                    s++;
                    len--;
                }
            }
            quote_text(s, len, q, sizeof(q));
            /* the place of the '&' or '*' (the token starts at the name) */
            if (tok_loc(t, &line, &col) && col > 1 && m0 && m0->input_pos > 0 &&
                (L->text[m0->input_pos - 1] == '&' || L->text[m0->input_pos - 1] == '*'))
                col--;
            r = a ? fail_loc(L, TA_ERR_PARSE, line, col,
                             "YAML anchors (here &%s) are not allowed in scene files; write "
                             "each value out",
                             q)
                  : fail_loc(L, TA_ERR_PARSE, line, col,
                             "YAML aliases (here *%s) are not allowed in scene files; write the "
                             "value out",
                             q);
        }
        fy_parser_event_free(fyp, ev);
    }
done:
    if (fyp)
        fy_parser_destroy(fyp);
    fy_diag_destroy(quiet);
    return r;
}

/* The first error libfyaml collected, as a located parse error. */
static int syntax_error(struct ld *L)
{
    struct fy_diag_error *e;
    void *it = NULL;
    while ((e = fy_diag_errors_iterate(L->diag, &it)) != NULL) {
        if (e->type >= FYET_ERROR)
            return fail_loc(L, TA_ERR_PARSE, e->line > 0 ? e->line : 0,
                            e->line > 0 && e->column > 0 ? e->column : 0, "YAML syntax error: %s",
                            e->msg ? e->msg : "(no message)");
    }
    return fail_loc(L, TA_ERR_PARSE, 0, 0, "YAML syntax error%s%s", L->diag_text[0] ? ": " : "",
                    L->diag_text);
}

static int only_comments(const char *s, size_t len)
{
    size_t i = 0;
    while (i < len) {
        if (s[i] == '#') {
            while (i < len && s[i] != '\n')
                i++;
        } else if (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r') {
            i++;
        } else {
            return 0;
        }
    }
    return 1;
}

/* Finds the first NUL byte or byte that is not part of well-formed UTF-8
 * (RFC 3629: no overlong forms, surrogates or code points past U+10FFFF)
 * and its 1-based line and column (in characters, as libfyaml counts
 * them). Returns 1 when there is one. libfyaml 0.7.12 loops forever on some
 * malformed sequences (e.g. "%\xff", a directive name) and silently ends
 * the stream at a NUL byte (dropping the rest of the file), so the loader
 * checks before parsing. */
static int utf8_bad(const char *s, size_t len, size_t *at, int *line, int *col)
{
    size_t i = 0, n, k;
    int ln = 1, c = 1;
    if (len >= 3 && !memcmp(s, "\xef\xbb\xbf", 3))
        i = 3; /* a byte-order mark takes no column */
    while (i < len) {
        unsigned char b = (unsigned char)s[i];
        unsigned long cp, min;
        if (b == 0)
            break;
        if (b < 0x80) {
            if (b == '\n' || b == '\r') {
                if (b == '\r' && i + 1 < len && s[i + 1] == '\n')
                    i++;
                ln++;
                c = 1;
            } else {
                c++;
            }
            i++;
            continue;
        }
        if (b >= 0xc2 && b <= 0xdf) {
            n = 1;
            cp = b & 0x1fu;
            min = 0x80;
        } else if (b >= 0xe0 && b <= 0xef) {
            n = 2;
            cp = b & 0x0fu;
            min = 0x800;
        } else if (b >= 0xf0 && b <= 0xf4) {
            n = 3;
            cp = b & 0x07u;
            min = 0x10000;
        } else {
            break;
        }
        if (len - i <= n)
            break;
        for (k = 1; k <= n && ((unsigned char)s[i + k] & 0xc0) == 0x80; k++)
            cp = (cp << 6) | ((unsigned char)s[i + k] & 0x3fu);
        if (k <= n || cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff))
            break;
        i += n + 1;
        c++;
    }
    *at = i;
    *line = ln;
    *col = c;
    return i < len;
}

static int load_text(ta_scene **out, const char *text, size_t len, const char *file,
                     const struct ta_scene_params *p, struct ta_error *err)
{
    struct ld L;
    struct fy_parse_cfg pc;
    struct fy_parser *fyp = NULL;
    struct fy_document *doc = NULL, *doc2 = NULL;
    struct fy_node *root;
    size_t bad;
    int r, line, col;

    memset(&L, 0, sizeof(L));
    L.file = file;
    L.log = p ? &p->log : NULL;
    L.err = err;
    L.text = text;
    L.len = len;
    if (len > TA_MAX_SCENE_FILE)
        return fail_loc(&L, TA_ERR_LIMIT, 0, 0,
                        "scene file too large: %zu bytes (at most %d)", len, TA_MAX_SCENE_FILE);
    if (utf8_bad(text, len, &bad, &line, &col))
        return text[bad] ? fail_loc(&L, TA_ERR_PARSE, line, col,
                                    "not UTF-8 text: byte 0x%02x starts no valid UTF-8 "
                                    "character (scene files are UTF-8 text)",
                                    (unsigned)(unsigned char)text[bad])
                         : fail_loc(&L, TA_ERR_PARSE, line, col,
                                    "not text: a NUL byte (scene files are UTF-8 text)");
    if (len == 0 || only_comments(text, len))
        return fail_loc(&L, TA_ERR_PARSE, 1, 1, "empty scene file");

    L.diag = ta_fy_diag_create(diag_output, &L);
    if (!L.diag)
        return fail_loc(&L, TA_ERR_NOMEM, 0, 0, "out of memory (YAML diagnostics)");

    memset(&pc, 0, sizeof(pc));
    pc.flags = (enum fy_parse_cfg_flags)(FYPCF_QUIET | FYPCF_ALLOW_DUPLICATE_KEYS |
                                         FYPCF_JSON_NONE | FYPCF_DISABLE_MMAP_OPT);
    pc.diag = L.diag;
    fyp = fy_parser_create(&pc);
    if (!fyp || fy_parser_set_string(fyp, text, len) != 0) {
        r = fail_loc(&L, TA_ERR_NOMEM, 0, 0, "out of memory (YAML parser)");
        goto done;
    }
    if ((r = check_events(&L, &pc)) < 0)
        goto done;
    doc = fy_parse_load_document(fyp);
    if (!doc) {
        r = syntax_error(&L);
        goto done;
    }
    doc2 = fy_parse_load_document(fyp);
    if (doc2) {
        const struct fy_mark *m = fy_document_state_start_mark(fy_document_get_document_state(doc2));
        r = fail_loc(&L, TA_ERR_PARSE, m ? m->line + 1 : 0, m ? m->column + 1 : 0,
                     "a scene file holds one YAML document; found a second one");
        goto done;
    }
    if (fy_parser_get_stream_error(fyp) || fy_diag_got_error(L.diag)) {
        r = syntax_error(&L);
        goto done;
    }
    root = fy_document_root(doc);
    if (is_empty(&L, root)) {
        r = fail_loc(&L, TA_ERR_PARSE, 1, 1, "empty scene file");
        goto done;
    }
    if ((r = check_tree(&L, root, 0)) < 0)
        goto done;
    if ((r = ta_scene_create(&L.scene, p)) < 0) {
        r = fail_loc(&L, r, 0, 0, "out of memory (scene)");
        goto done;
    }
    if ((r = load_root(&L, root)) < 0)
        goto done;
    *out = L.scene;
    L.scene = NULL;
    r = 0;
done:
    ta_scene_destroy(&L.scene);
    if (doc2)
        fy_parse_document_destroy(fyp, doc2);
    if (doc)
        fy_parse_document_destroy(fyp, doc);
    if (fyp)
        fy_parser_destroy(fyp);
    fy_diag_destroy(L.diag);
    return r;
}

int ta_scene_load_string(ta_scene **out, const char *text, size_t len, const char *name,
                         const struct ta_scene_params *p, struct ta_error *err)
{
    const struct ta_logger *log = p ? &p->log : NULL;
    if (!name)
        name = "<string>";
    if (!out)
        return ta_fail_at(err, log, TA_ERR_INVAL, name, 0, 0, "ta_scene_load_string: NULL out");
    *out = NULL;
    if (!text && len)
        return ta_fail_at(err, log, TA_ERR_INVAL, name, 0, 0, "ta_scene_load_string: NULL text");
    return load_text(out, text ? text : "", len, name, p, err);
}

int ta_scene_load_file(ta_scene **out, const char *path, const struct ta_scene_params *p,
                       struct ta_error *err)
{
    const struct ta_logger *log = p ? &p->log : NULL;
    struct stat sb;
    FILE *f;
    char *buf = NULL, *nb;
    size_t cap, len = 0, got;
    int r, e;

    if (!out)
        return ta_fail_at(err, log, TA_ERR_INVAL, path, 0, 0, "ta_scene_load_file: NULL out");
    *out = NULL;
    if (!path)
        return ta_fail(err, log, TA_ERR_INVAL, "ta_scene_load_file: NULL path");
    f = fopen(path, "rb");
    if (!f) {
        e = errno;
        return ta_fail_at(err, log, TA_ERR_IO, path, 0, 0, "cannot open scene file: %s",
                          strerror(e));
    }
    if (fstat(fileno(f), &sb) == 0 && S_ISREG(sb.st_mode) && sb.st_size > TA_MAX_SCENE_FILE) {
        fclose(f);
        return ta_fail_at(err, log, TA_ERR_LIMIT, path, 0, 0,
                          "scene file too large: %lld bytes (at most %d)", (long long)sb.st_size,
                          TA_MAX_SCENE_FILE);
    }
    /* Read at most TA_MAX_SCENE_FILE + 1 bytes (pipes have no size). */
    cap = 4096;
    if (fstat(fileno(f), &sb) == 0 && S_ISREG(sb.st_mode) && sb.st_size > 0)
        cap = (size_t)sb.st_size + 1;
    buf = malloc(cap);
    for (;;) {
        if (buf && len == cap) {
            size_t ncap = cap > ((size_t)TA_MAX_SCENE_FILE + 1) / 2 ? (size_t)TA_MAX_SCENE_FILE + 1
                                                                    : cap * 2;
            if (ncap <= cap)
                break; /* TA_MAX_SCENE_FILE + 1 bytes read: too large */
            nb = realloc(buf, ncap);
            if (!nb) {
                free(buf);
                buf = NULL;
            } else {
                buf = nb;
                cap = ncap;
            }
        }
        if (!buf) {
            fclose(f);
            return ta_fail_at(err, log, TA_ERR_NOMEM, path, 0, 0,
                              "out of memory reading scene file");
        }
        got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0)
            break;
    }
    if (ferror(f)) {
        e = errno;
        free(buf);
        fclose(f);
        return ta_fail_at(err, log, TA_ERR_IO, path, 0, 0, "cannot read scene file: %s",
                          strerror(e));
    }
    fclose(f);
    if (len > TA_MAX_SCENE_FILE) {
        free(buf);
        return ta_fail_at(err, log, TA_ERR_LIMIT, path, 0, 0,
                          "scene file too large: more than %d bytes", TA_MAX_SCENE_FILE);
    }
    r = load_text(out, buf, len, path, p, err);
    free(buf);
    return r;
}
