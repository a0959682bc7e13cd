/*
 * expand.c: the reference algorithms as primitive IR (see expand.h).
 *
 * Every operation and its order is part of the definition: the C kernels
 * of lib/noise_tmpl.h and lib/spline.c compute the same sequence, and
 * tests/test_expand.c checks that both give the same values.
 *
 *   noise     a coordinate v splits into the fraction v - floor(v) and
 *             the lattice cell floor(v) mod 289 plus the reduced seed (mod
 *             289); the hash stage perm(v) = ((34 v + 10) v) mod 289 for v
 *             in 0..577 (a float target reduces v mod 289 first, so every
 *             intermediate stays below 2^23); Perlin's improved-noise
 *             gradients by h mod 16 (the 32 edge directions of the 4-cube
 *             by h mod 32 in 4-D), dotted with the corner offsets; the
 *             quintic fade; lerps a + t (b - a); s = 0.96 n (0.64 n in
 *             4-D) and noise = 0.5 + 0.5 s.
 *   fractals  octave k samples the point times lacunarity^k (repeated
 *             multiplication) with the reduced seed + k, weighted gain^k;
 *             the fraction of a non-integral octave count weights one more
 *             octave; summed in order. An octave count that is not a
 *             constant writes TA_MAX_OCTAVES octaves behind weights that
 *             are 0 past the count (WMUL: a target need not compute them).
 *   splines   the value clamped to [0,1], the segment min(floor(n v), n -
 *             1), t = n v - segment, each segment's coefficients
 *             ((m0 k0 + m1 k1) + m2 k2) + m3 k3 and Horner's rule in t,
 *             the segment chosen by a select tree.
 *
 * Constants are folded in double as the C reference computes them; for a
 * float target the octave factors and weights, which the float kernels
 * compute in float, are folded in float.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "expand.h"
#include "internal.h"
#include "noise_int.h"
#include "prog_int.h"
#include "texanim/spline.h"

static const struct {
    const char *stem, *doc;
    uint32_t nargs;
    const char *args[7];
} helpers[TA_XF_COUNT] = {
    [TA_XF_PERM] = { "perm", "one hash stage: ((34 v + 10) v) mod 289 for an integer v", 1,
                     { "v" } },
    [TA_XF_FADE] = { "fade", "the quintic fade t^3 (t (6 t - 15) + 10)", 1, { "t" } },
    [TA_XF_LERP] = { "lerp", "a + t (b - a)", 3, { "t", "a", "b" } },
    [TA_XF_CELL] = { "cell", "the lattice cell of v plus the reduced seed sm, mod 289",
                     2, { "v", "sm" } },
    [TA_XF_CELLW] = { "cellw", "the w cell of v mod the period wp plus sw = seed mod wp", 3,
                      { "v", "sw", "wp" } },
    [TA_XF_GRAD3] = { "grad", "Perlin's improved-noise gradient h mod 16 dotted with (x, y, z)",
                      4, { "h", "x", "y", "z" } },
    [TA_XF_GRAD4] = { "gradw", "the 4-D gradient h mod 32 (zero on axis h mod 32 / 8, signs "
                               "from bits 0, 1, 2) dotted with (x, y, z, w)",
                      5, { "h", "x", "y", "z", "w" } },
    [TA_XF_SNOISE3] = { "snoise", "signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed "
                                  "mod 289",
                        4, { "x", "y", "z", "sm" } },
    [TA_XF_SNOISE4] = { "snoisew", "signed 4-D reference noise 0.64 n in [-1,1], periodic in w "
                                   "with the integer period wp; sm the seed mod 289, sw the seed "
                                   "mod wp",
                        7, { "x", "y", "z", "w", "sm", "wp", "sw" } },
    [TA_XF_SLICE4] = { "nnoisew", "native 4-D noise in [0,1]: the renderer's 3-D noise at the w "
                                  "cell and the next (seed sw mod the period wp), faded over w",
                       6, { "x", "y", "z", "w", "sw", "wp" } },
    [TA_XF_SIN] = { "sin", "sin(x): x less k pi/2 in three parts (k the nearest integer to x "
                           "2/pi), then the sine or cosine polynomial by k mod 4",
                     1, { "x" } },
    [TA_XF_COS] = { "cos", "cos(x) as sin(x) one quadrant on", 1, { "x" } },
    [TA_XF_EXP] = { "exp", "exp(x): k the nearest integer to x / ln 2, the polynomial of x - k ln 2 "
                           "(ln 2 in two parts) times 2^k built from the bits of k",
                    1, { "x" } },
    [TA_XF_POW] = { "pow", "pow(x, y) = 2^(y log2 x): x = m 2^e exactly (m in [sqrt 1/2, sqrt 2]), "
                    "y e in exact parts, log2 m by the atanh series, 2^w by a polynomial", 2,
                    { "x", "y" } },
    [TA_XF_ATAN2] = { "atan2", "atan2(y, x): the octant's atan(min / max) as an odd polynomial of "
                               "degree 17, then reflected",
                      2, { "y", "x" } },
};

const char *ta_xhelper_stem(enum ta_xhelper h)
{
    return (unsigned)h < TA_XF_COUNT ? helpers[h].stem : NULL;
}

const char *ta_xhelper_doc(enum ta_xhelper h)
{
    return (unsigned)h < TA_XF_COUNT ? helpers[h].doc : NULL;
}

const char *ta_xhelper_arg(enum ta_xhelper h, unsigned k)
{
    return (unsigned)h < TA_XF_COUNT && k < helpers[h].nargs ? helpers[h].args[k] : NULL;
}

/* A builder: the program being built, the IR the nodes go to. */
struct xb {
    struct ta_xprog *x;
    struct ta_ir *ir;
    const struct ta_expand_params *o;
    struct ta_xfn *fn; /* the helper being built, or NULL */
};

/* Records that `v` ends a layer of the helper being built (see struct
 * ta_xfn); returns v. */
static uint32_t mark(struct xb *b, uint32_t v)
{
    struct ta_xfn *f = b->fn;
    uint32_t *m;
    if (!b->o->stage_marks || !f || b->ir->failed)
        return v;
    m = realloc(f->marks, (f->nmarks + 1) * sizeof(*m));
    if (!m) {
        b->ir->failed = TA_ERR_NOMEM;
        return v;
    }
    f->marks = m;
    f->marks[f->nmarks++] = v;
    return v;
}

static uint32_t K(struct xb *b, double v)
{
    return ta_ir_const(b->ir, v);
}

static uint32_t op1(struct xb *b, enum ta_op op, uint32_t a)
{
    return ta_ir_op1(b->ir, op, a);
}

static uint32_t op2(struct xb *b, enum ta_op op, uint32_t a, uint32_t c)
{
    return ta_ir_op2(b->ir, op, a, c);
}

static uint32_t op3(struct xb *b, enum ta_op op, uint32_t a, uint32_t c, uint32_t d)
{
    return ta_ir_op3(b->ir, op, a, c, d);
}

static uint32_t sel(struct xb *b, uint32_t a, uint32_t c, uint32_t t, uint32_t f)
{
    uint32_t v[4] = { a, c, t, f };
    return ta_ir_op(b->ir, TA_OP_SELLT, v, 4, 0, 0);
}

static const struct ta_node *node(const struct xb *b, uint32_t a)
{
    return &b->ir->nodes[a];
}

static int is_k(const struct xb *b, uint32_t a)
{
    return a && node(b, a)->op == TA_OP_CONST;
}

/* A product of two constants as the target computes it (in float for a
 * float target), otherwise the operation. */
static uint32_t kmul(struct xb *b, uint32_t a, uint32_t c)
{
    if (b->o->single && is_k(b, a) && is_k(b, c))
        return K(b, (double)((float)node(b, a)->imm[0] * (float)node(b, c)->imm[0]));
    return op2(b, TA_OP_MUL, a, c);
}

/* Component k of a vector: through VEC and CONSTV, else VX/VY/VZ. */
static uint32_t comp(struct xb *b, uint32_t v, int k)
{
    const struct ta_node *n = node(b, v);
    static const enum ta_op cop[3] = { TA_OP_VX, TA_OP_VY, TA_OP_VZ };
    if (n->op == TA_OP_VEC)
        return ta_ir_args(b->ir, n)[k];
    if (n->op == TA_OP_CONSTV)
        return K(b, n->imm[k]);
    return op1(b, cop[k], v);
}

static uint32_t vec(struct xb *b, uint32_t x, uint32_t y, uint32_t z)
{
    return op3(b, TA_OP_VEC, x, y, z);
}

/* x mod n for an integer-valued x and a constant n: x - n floor(x * (1/n)),
 * whose quotient's rounding can make the result n too large or too small,
 * corrected by two selects. */
static uint32_t rem_k(struct xb *b, uint32_t x, double n)
{
    uint32_t q, r;
    q = op1(b, TA_OP_FLOOR, op2(b, TA_OP_MUL, x, K(b, 1 / n)));
    r = op2(b, TA_OP_SUB, x, op2(b, TA_OP_MUL, K(b, n), q));
    r = sel(b, r, K(b, 0), op2(b, TA_OP_ADD, r, K(b, n)), r);
    return sel(b, r, K(b, n - 0.5), r, op2(b, TA_OP_SUB, r, K(b, n)));
}

/* x mod n for a non-negative integer x (below 2^22) and a constant n. A
 * double target takes it as REM, which for x >= 0 is the same number and
 * has the cheaper form (POV-Ray's one fmod; IMOD of a value not known to
 * be non-negative takes two). */
static uint32_t imod(struct xb *b, uint32_t x, double n)
{
    return op2(b, b->o->single ? TA_OP_IMOD : TA_OP_REM, x, K(b, n));
}

/* ------------------------------------------------------------------ */
/* Helper bodies. */

static uint32_t helper(struct xb *b, enum ta_xhelper h, const uint32_t *args);

static uint32_t perm_body(struct xb *b, uint32_t v)
{
    const struct ta_node *n = node(b, v);
    uint32_t x, u, a = 0;
    int plus1 = 0;
    if (b->o->single)
        v = imod(b, v, 289); /* v mod 289 first: (34 r + 10) r < 2^22 */
    else if (n->op == TA_OP_ADD && is_k(b, ta_ir_args(b->ir, n)[1]) &&
             node(b, ta_ir_args(b->ir, n)[1])->imm[0] == 1) {
        /* read before anything is added: adding may move the nodes */
        a = ta_ir_args(b->ir, n)[0];
        plus1 = 1;
    }
    if (plus1) /* v = a + 1: 34 v + 10 = 34 a + 44, the same integer */
        u = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, K(b, 34), a), K(b, 44));
    else
        u = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, K(b, 34), v), K(b, 10));
    x = op2(b, TA_OP_MUL, u, v);
    return imod(b, x, 289);
}

static uint32_t fade_body(struct xb *b, uint32_t t)
{
    uint32_t t3 = op2(b, TA_OP_MUL, op2(b, TA_OP_MUL, t, t), t);
    uint32_t in = op2(b, TA_OP_SUB, op2(b, TA_OP_MUL, t, K(b, 6)), K(b, 15));
    return op2(b, TA_OP_MUL, t3, op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, t, in), K(b, 10)));
}

static uint32_t lerp_body(struct xb *b, uint32_t t, uint32_t a, uint32_t c)
{
    return op2(b, TA_OP_ADD, a, op2(b, TA_OP_MUL, t, op2(b, TA_OP_SUB, c, a)));
}

/* (floor(v) + s) mod n, the lattice cell plus a seed, for integer-valued
 * n >= 1 and 0 <= s < n (n a constant or an argument). In double it is
 * exact as IMOD; the cells mod 289 are taken as REM, in (-289, 289),
 * congruent to the cell: the hash is a polynomial mod 289 (perm(v) =
 * (34 v + 10) v mod 289, whose product is >= 0 for every integer v), so a
 * congruent cell hashes to the same values, and REM is one fmod where
 * IMOD of a value of either sign is two. A float target (whose division
 * may be a * (1/b), one ulp off) takes the quotient by the reciprocal and
 * corrects the remainder by n. */
static uint32_t cell_mod(struct xb *b, uint32_t v, uint32_t n, uint32_t s)
{
    uint32_t t = op2(b, TA_OP_ADD, op1(b, TA_OP_FLOOR, v), s), c;
    if (!b->o->single)
        return op2(b, is_k(b, n) && node(b, n)->imm[0] == 289 ? TA_OP_REM : TA_OP_IMOD, t, n);
    if (is_k(b, n))
        return rem_k(b, t, node(b, n)->imm[0]);
    c = op2(b, TA_OP_SUB, t, op2(b, TA_OP_MUL, n,
                                 op1(b, TA_OP_FLOOR, op2(b, TA_OP_MUL, t, op2(b, TA_OP_DIV, K(b, 1), n)))));
    c = sel(b, c, K(b, 0), op2(b, TA_OP_ADD, c, n), c);
    return sel(b, c, op2(b, TA_OP_SUB, n, K(b, 0.5)), c, op2(b, TA_OP_SUB, c, n));
}

/* Perlin's 16 gradients (h mod 16) and the 32 edges of the 4-cube. */
static const signed char grad3_tab[16][3] = {
    { 1, 1, 0 }, { -1, 1, 0 }, { 1, -1, 0 }, { -1, -1, 0 },
    { 1, 0, 1 }, { -1, 0, 1 }, { 1, 0, -1 }, { -1, 0, -1 },
    { 0, 1, 1 }, { 0, -1, 1 }, { 0, 1, -1 }, { 0, -1, -1 },
    { 1, 1, 0 }, { 0, -1, 1 }, { -1, 1, 0 }, { 0, -1, -1 },
};

static void grad4_entry(int g, signed char out[4])
{
    int z = g >> 3, s = g & 7, k, bit = 0;
    for (k = 0; k < 4; k++)
        out[k] = (signed char)(k == z ? 0 : ((s >> bit++) & 1) ? -1 : 1);
}

/* The dot product with a gradient of +-1/0 components in axis order, the
 * zero terms left out (x + 0 y = x). A negative first term followed by a
 * positive one is written b - a, which is (-a) + b to the bit (IEEE
 * subtraction adds the negation), and POV-Ray's VM runs it in half the
 * instructions. */
static uint32_t dot_leaf(struct xb *b, const signed char *g, const uint32_t *d, int dim)
{
    uint32_t acc = 0;
    int k, neg = -1;
    for (k = 0; k < dim; k++) {
        if (!g[k])
            continue;
        if (!acc && neg < 0 && g[k] < 0)
            neg = k;
        else if (!acc && neg < 0)
            acc = d[k];
        else if (!acc)
            acc = g[k] > 0 ? op2(b, TA_OP_SUB, d[k], d[neg])
                           : op2(b, TA_OP_SUB, op1(b, TA_OP_NEG, d[neg]), d[k]);
        else
            acc = op2(b, g[k] > 0 ? TA_OP_ADD : TA_OP_SUB, acc, d[k]);
    }
    if (!acc && neg >= 0)
        acc = op1(b, TA_OP_NEG, d[neg]);
    return acc ? acc : K(b, 0);
}

/* The gradient of h in [lo, hi] as a binary tree of two-way selects. POV-Ray
 * runs one branch of a select, and h is random, so each test is a branch
 * the CPU mispredicts about half the time: halving the range with one test
 * a level (4 tests for 16 gradients, 5 for 32) traces 2-6% faster than
 * three-way select(h - mid, below, at, above) trees (two tests a level),
 * though POV-Ray's VM runs about 3% more instructions. */
static uint32_t grad_tree(struct xb *b, uint32_t h, int lo, int hi, const uint32_t *d, int dim)
{
    signed char e[4];
    int mid;
    if (lo == hi) {
        if (dim == 3)
            memcpy(e, grad3_tab[lo], 3);
        else
            grad4_entry(lo, e);
        return dot_leaf(b, e, d, dim);
    }
    mid = (lo + hi + 1) / 2;
    return sel(b, h, K(b, mid), grad_tree(b, h, lo, mid - 1, d, dim), grad_tree(b, h, mid, hi, d, dim));
}

/* Bit k (0, 1, 2) of an integer 0..7 as 0/1: floor(s / 2^k) mod 2. */
static uint32_t bit(struct xb *b, uint32_t s, int k)
{
    uint32_t q = k ? op1(b, TA_OP_FLOOR, op2(b, TA_OP_MUL, s, K(b, 1.0 / (1 << k)))) : s;
    return k == 2 ? q : imod(b, q, 2);
}

static uint32_t signed_by(struct xb *b, uint32_t bitv, uint32_t v)
{
    return sel(b, bitv, K(b, 0.5), v, op1(b, TA_OP_NEG, v));
}

static uint32_t grad3_body(struct xb *b, uint32_t h, const uint32_t *d)
{
    uint32_t hs = mark(b, imod(b, h, 16)), b0, u, v;
    if (b->o->grad_select)
        return grad_tree(b, hs, 0, 15, d, 3);
    /* u = h < 8 ? x : y; v = h < 4 ? y : (h is 12 or 14 ? x : z); signs from bits 0, 1 */
    b0 = bit(b, hs, 0);
    u = sel(b, hs, K(b, 7.5), d[0], d[1]);
    v = sel(b, hs, K(b, 3.5), d[1], sel(b, hs, K(b, 11.5), d[2], sel(b, b0, K(b, 0.5), d[0], d[2])));
    return op2(b, TA_OP_ADD, signed_by(b, b0, u), signed_by(b, bit(b, hs, 1), v));
}

static uint32_t grad4_body(struct xb *b, uint32_t h, const uint32_t *d)
{
    uint32_t h32 = mark(b, imod(b, h, 32)), ax, s, t0, t1, t2;
    if (b->o->grad_select)
        return grad_tree(b, h32, 0, 31, d, 4);
    /* the zero axis h / 8; the others in order take the signs of bits 0, 1, 2 */
    ax = op1(b, TA_OP_FLOOR, op2(b, TA_OP_MUL, h32, K(b, 0.125)));
    s = op2(b, TA_OP_SUB, h32, op2(b, TA_OP_MUL, K(b, 8), ax));
    t0 = signed_by(b, bit(b, s, 0), sel(b, ax, K(b, 0.5), d[1], d[0]));
    t1 = signed_by(b, bit(b, s, 1), sel(b, ax, K(b, 1.5), d[2], d[1]));
    t2 = signed_by(b, bit(b, s, 2), sel(b, ax, K(b, 2.5), d[3], d[2]));
    return op2(b, TA_OP_ADD, op2(b, TA_OP_ADD, t0, t1), t2);
}

static uint32_t perm(struct xb *b, uint32_t v)
{
    return helper(b, TA_XF_PERM, &v);
}

static uint32_t fade(struct xb *b, uint32_t t)
{
    return helper(b, TA_XF_FADE, &t);
}

static uint32_t lerp(struct xb *b, uint32_t t, uint32_t a, uint32_t c)
{
    uint32_t v[3] = { t, a, c };
    return helper(b, TA_XF_LERP, v);
}

static uint32_t plus1(struct xb *b, uint32_t a)
{
    return op2(b, TA_OP_ADD, a, K(b, 1));
}

/* The noise's shared start: fractions, offsets, fades, the three cells
 * and the first two hash levels (aa, ba, ab, bb in corner order). */
struct nhead {
    uint32_t f[4], g[4], u[4], X[3], h2[4];
};

static void noise_head(struct xb *b, const uint32_t *p, uint32_t sm, struct nhead *z)
{
    uint32_t a, c, aY, bY;
    int k;
    for (k = 0; k < 3; k++) {
        uint32_t cv[2] = { p[k], sm };
        z->f[k] = mark(b, op2(b, TA_OP_SUB, p[k], op1(b, TA_OP_FLOOR, p[k])));
        z->X[k] = mark(b, helper(b, TA_XF_CELL, cv));
    }
    /* marked: the gradient trees read f - 1 in many leaves, and POV-Ray
     * runs a passed value faster than the subtraction in each leaf taken */
    for (k = 0; k < 3; k++)
        z->g[k] = mark(b, op2(b, TA_OP_SUB, z->f[k], K(b, 1)));
    for (k = 0; k < 3; k++)
        z->u[k] = mark(b, fade(b, z->f[k]));
    a = perm(b, z->X[0]);
    c = perm(b, plus1(b, z->X[0]));
    aY = mark(b, op2(b, TA_OP_ADD, a, z->X[1]));
    bY = mark(b, op2(b, TA_OP_ADD, c, z->X[1]));
    z->h2[0] = perm(b, aY);           /* aa */
    z->h2[1] = perm(b, bY);           /* ba */
    z->h2[2] = perm(b, plus1(b, aY)); /* ab */
    z->h2[3] = perm(b, plus1(b, bY)); /* bb */
}

/* The eight corners (i, j, k) of a cube blended trilinearly: corner reads
 * hash[i + 2 j + 4 k] and the offsets f or g per axis (and `dw` as the 4-D
 * gradient's fourth). */
static uint32_t cube(struct xb *b, const struct nhead *z, const uint32_t *hash, uint32_t dw,
                     int four)
{
    uint32_t n[8], y0, y1;
    int c;
    for (c = 0; c < 8; c++) {
        uint32_t a[5];
        a[0] = hash[c];
        a[1] = c & 1 ? z->g[0] : z->f[0];
        a[2] = c & 2 ? z->g[1] : z->f[1];
        a[3] = c & 4 ? z->g[2] : z->f[2];
        a[4] = dw;
        n[c] = mark(b, helper(b, four ? TA_XF_GRAD4 : TA_XF_GRAD3, a));
    }
    for (c = 0; c < 4; c++)
        n[c] = mark(b, lerp(b, z->u[0], n[2 * c], n[2 * c + 1]));
    y0 = mark(b, lerp(b, z->u[1], n[0], n[1]));
    y1 = mark(b, lerp(b, z->u[1], n[2], n[3]));
    return lerp(b, z->u[2], y0, y1);
}

static uint32_t snoise3_body(struct xb *b, const uint32_t *a)
{
    struct nhead z;
    uint32_t hash[8];
    int c;
    noise_head(b, a, a[3], &z);
    for (c = 0; c < 8; c++) {
        uint32_t v = mark(b, op2(b, TA_OP_ADD, z.h2[c & 3], z.X[2]));
        hash[c] = perm(b, c & 4 ? plus1(b, v) : v);
    }
    return op2(b, TA_OP_MUL, K(b, TA_SNOISE3_SCALE), cube(b, &z, hash, 0, 0));
}

/* a: x, y, z, w, sm (seed mod 289), wp (w period), sw (seed mod wp) */
static uint32_t snoise4_body(struct xb *b, const uint32_t *a)
{
    struct nhead z;
    uint32_t h3[8], W[2], r[2], cw[3];
    int c, k;
    noise_head(b, a, a[4], &z);
    cw[0] = a[3];
    cw[1] = a[6];
    cw[2] = a[5];
    W[0] = mark(b, helper(b, TA_XF_CELLW, cw));
    W[1] = mark(b, sel(b, plus1(b, W[0]), op2(b, TA_OP_SUB, a[5], K(b, 0.5)), plus1(b, W[0]),
                       K(b, 0)));
    z.f[3] = mark(b, op2(b, TA_OP_SUB, a[3], op1(b, TA_OP_FLOOR, a[3])));
    z.g[3] = mark(b, op2(b, TA_OP_SUB, z.f[3], K(b, 1)));
    z.u[3] = mark(b, fade(b, z.f[3]));
    /* third level: corner (i, j, k) hashes h2[i + 2 j] + Z (+1 for k) */
    for (c = 0; c < 8; c++) {
        uint32_t v = mark(b, op2(b, TA_OP_ADD, z.h2[c & 3], z.X[2]));
        h3[c] = mark(b, perm(b, c & 4 ? plus1(b, v) : v));
    }
    for (k = 0; k < 2; k++) {
        uint32_t hash[8];
        for (c = 0; c < 8; c++)
            hash[c] = perm(b, op2(b, TA_OP_ADD, h3[c], W[k]));
        r[k] = mark(b, cube(b, &z, hash, k ? z.g[3] : z.f[3], 1));
    }
    return op2(b, TA_OP_MUL, K(b, TA_SNOISE4_SCALE), lerp(b, z.u[3], r[0], r[1]));
}

static uint32_t slice4_body(struct xb *b, const uint32_t *a);

/* A constant as the target holds it. */
static uint32_t kt(struct xb *b, double v)
{
    return K(b, b->o->single ? (double)(float)v : v);
}

/* atan2(y, x) from arithmetic and selects: a = min(|x|, |y|) / max(|x|,
 * |y|) in [0, 1], atan(a) = a P(a^2) with the coefficients below (fitted
 * here to the minimax error: 5.8e-9 on [0, 1] in exact arithmetic, a few
 * float roundings more in float), then pi/2 - r when |y| > |x|, pi - r
 * when x < 0, -r when y < 0. atan2(0, 0) = 0; the sign of a zero y is not
 * kept (atan2(-0, -1) gives +pi). */
static uint32_t atan2_body(struct xb *b, const uint32_t *a)
{
    static const double c[9] = { 0.999999887, -0.333326017, 0.199859706, -0.141616252,
                                 0.105002521, -0.0723730618, 0.0398074126, -0.0144162364,
                                 0.0024602082 };
    const double pi = 3.141592653589793;
    uint32_t y = a[0], x = a[1], ax, ay, mx, mn, t, s, r;
    int k;
    ax = op1(b, TA_OP_ABS, x);
    ay = op1(b, TA_OP_ABS, y);
    mx = op2(b, TA_OP_MAX, ax, ay);
    mn = op2(b, TA_OP_MIN, ax, ay);
    /* max(mx, the smallest normal float): 0 / that is 0 at the origin */
    t = op2(b, TA_OP_DIV, mn, op2(b, TA_OP_MAX, mx, K(b, 1.1754943508222875e-38)));
    s = op2(b, TA_OP_MUL, t, t);
    r = kt(b, c[8]);
    for (k = 7; k >= 0; k--)
        r = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, r, s), kt(b, c[k]));
    r = op2(b, TA_OP_MUL, t, r);
    r = sel(b, ax, ay, op2(b, TA_OP_SUB, kt(b, pi / 2), r), r);
    r = sel(b, x, K(b, 0), op2(b, TA_OP_SUB, kt(b, pi), r), r);
    return sel(b, y, K(b, 0), op1(b, TA_OP_NEG, r), r);
}

/* sin(x) (cos: quad = 1): k = floor(x 2/pi + 1/2), r = x - k pi/2 with pi/2
 * in three parts (the first of 8 bits, so k times it is exact for |k| <
 * 2^16), then on r in [-pi/4, pi/4] the odd polynomial for the sine or the
 * even one for the cosine, chosen and signed by (k + quad) mod 4. The
 * coefficients and the parts of pi/2 are the single-precision ones of the
 * Cephes library's sinf and cosf. */
static uint32_t sincos_body(struct xb *b, uint32_t x, int quad)
{
    uint32_t k, r, z, sp, cp, q;
    k = op1(b, TA_OP_FLOOR, op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, x, kt(b, 0.63661977236758134)),
                               K(b, 0.5)));
    r = op2(b, TA_OP_SUB, x, op2(b, TA_OP_MUL, k, K(b, 1.5703125)));
    r = op2(b, TA_OP_SUB, r, op2(b, TA_OP_MUL, k, kt(b, 4.837512969970703125e-4)));
    r = op2(b, TA_OP_SUB, r, op2(b, TA_OP_MUL, k, kt(b, 7.54978995489188216e-8)));
    z = op2(b, TA_OP_MUL, r, r);
    /* r + r z (s1 + z (s2 + z s3)) */
    sp = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, z, kt(b, -1.9515295891e-4)), kt(b, 8.3321608736e-3));
    sp = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, z, sp), kt(b, -1.6666654611e-1));
    sp = op2(b, TA_OP_ADD, r, op2(b, TA_OP_MUL, op2(b, TA_OP_MUL, r, z), sp));
    /* 1 - z / 2 + z^2 (c1 + z (c2 + z c3)) */
    cp = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, z, kt(b, 2.443315711809948e-5)),
             kt(b, -1.388731625493765e-3));
    cp = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, z, cp), kt(b, 4.166664568298827e-2));
    cp = op2(b, TA_OP_ADD, op2(b, TA_OP_SUB, K(b, 1), op2(b, TA_OP_MUL, z, K(b, 0.5))),
             op2(b, TA_OP_MUL, op2(b, TA_OP_MUL, z, z), cp));
    /* q = (k + quad) mod 4, exact: 0.25 is a power of two */
    if (quad)
        k = op2(b, TA_OP_ADD, k, K(b, quad));
    q = op2(b, TA_OP_SUB, k, op2(b, TA_OP_MUL, K(b, 4), op1(b, TA_OP_FLOOR,
                                                           op2(b, TA_OP_MUL, k, K(b, 0.25)))));
    /* 0: s, 1: c, 2: -s, 3: -c */
    return sel(b, q, K(b, 0.5), sp,
               sel(b, q, K(b, 1.5), cp,
                   sel(b, q, K(b, 2.5), op1(b, TA_OP_NEG, sp), op1(b, TA_OP_NEG, cp))));
}

/* s 2^k for an integer k with -2^nbits < k <= 127 (nbits <= 8): the
 * product over the bits j of |k| of 2^(2^j) or, for k < 0, 2^-(2^j), each
 * exact, the smaller factors first, so that a subnormal result is rounded
 * once. */
static uint32_t times_pow2(struct xb *b, uint32_t s, uint32_t k, int nbits)
{
    uint32_t a = op1(b, TA_OP_ABS, k);
    int j;
    for (j = 0; j < nbits; j++) {
        /* bit j of |k|: floor(|k| 2^-j) mod 2, exact */
        uint32_t aj = op1(b, TA_OP_FLOOR, op2(b, TA_OP_MUL, a, K(b, ldexp(1, -j))));
        uint32_t bj = op2(b, TA_OP_SUB, aj, op2(b, TA_OP_MUL, K(b, 2),
                                               op1(b, TA_OP_FLOOR,
                                                   op2(b, TA_OP_MUL, aj, K(b, 0.5)))));
        /* k <= 127: bit 7 is set for negative k only (2^128 is no float) */
        uint32_t fj = sel(b, k, K(b, 0), K(b, ldexp(1, -(1 << j))),
                          K(b, j < 7 ? ldexp(1, 1 << j) : 1));
        s = op2(b, TA_OP_MUL, s, sel(b, bj, K(b, 0.5), K(b, 1), fj));
    }
    return s;
}

/* exp(x) for x clamped to [-87, 88] (a float's normal range): k =
 * floor(x / ln 2 + 1/2), r = x - k ln 2 (ln 2 in two parts, the first of 9
 * bits), exp(r) = 1 + r + r^2 P(r) with the coefficients of the Cephes
 * library's expf, times 2^k (times_pow2, |k| <= 127). */
static uint32_t exp_body(struct xb *b, uint32_t x)
{
    static const double pc[6] = { 1.9875691500e-4, 1.3981999507e-3, 8.3334519073e-3,
                                  4.1665795894e-2, 1.6666665459e-1, 5.0000001201e-1 };
    uint32_t k, r, p;
    int j;
    x = op2(b, TA_OP_MIN, op2(b, TA_OP_MAX, x, K(b, -87)), K(b, 88));
    k = op1(b, TA_OP_FLOOR, op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, x, kt(b, 1.4426950408889634)),
                               K(b, 0.5)));
    r = op2(b, TA_OP_SUB, x, op2(b, TA_OP_MUL, k, K(b, 0.693359375)));
    r = op2(b, TA_OP_SUB, r, op2(b, TA_OP_MUL, k, kt(b, -2.12194440e-4)));
    p = kt(b, pc[0]);
    for (j = 1; j < 6; j++)
        p = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, p, r), kt(b, pc[j]));
    p = op2(b, TA_OP_ADD, op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, op2(b, TA_OP_MUL, r, r), p), r),
            K(b, 1));
    return times_pow2(b, p, k, 7);
}

/* pow(x, y) = 2^t, t = y log2 |x|, for a target whose own pow loses the
 * exponent of x in float. x = m 2^e by exact scalings (selects over the
 * bits of e, down to the smallest subnormal), m in [sqrt(1/2), sqrt(2)];
 * y = yh + yl with yh = y rounded to a multiple of 2^-8, so that yh e is
 * exact for |y| < 256 (beyond, 2^t is 0 or infinite unless e = 0, and
 * then nothing is lost); log2 m = 2/ln 2 atanh(s), s = (m - 1) / (m + 1),
 * |s| <= 0.1716, by its series to s^9. t = n + w with n an integer (the
 * integer parts of yh e and of the rest taken off exactly) and w in
 * [-1/2, 1/2]; 2^w by its Taylor polynomial to w^7, times 2^n (clamped to
 * [-151, 129]: 0 and infinity) over the bits of n. The error grows with
 * |y log2 m| <= |y| / 2 only, not with the size of e. x = 0 gives 0 for
 * y > 0, 1 for y = 0, infinity for y < 0; x < 0 gives |x|^y, negated
 * for an odd integer y (C's pow is NaN for x < 0 and non-integer y). */
static uint32_t pow_body(struct xb *b, uint32_t x, uint32_t y)
{
    static const double ln2 = 0.6931471805599453;
    uint32_t ax = op1(b, TA_OP_ABS, x), m = ax, e = K(b, 0), f, s, z, q, lm;
    uint32_t yh, yl, A, nA, C, nC, u, n, w, p, r, yi, odd;
    static const int up[8] = { 64, 64, 32, 16, 8, 4, 2, 1 };
    double c;
    int j;
    for (j = 6; j >= 0; j--) { /* m >= 2^(2^j): m 2^-(2^j), e + 2^j; then m < 2 */
        int k = 1 << j;
        uint32_t lt = K(b, ldexp(1, k));
        e = sel(b, m, lt, e, op2(b, TA_OP_ADD, e, K(b, k)));
        m = sel(b, m, lt, m, op2(b, TA_OP_MUL, m, K(b, ldexp(1, -k))));
    }
    for (j = 0; j < 8; j++) { /* m < 2^(1 - 2^j): m 2^(2^j), e - 2^j; then m >= 1 */
        int k = up[j];
        uint32_t lt = K(b, ldexp(1, 1 - k));
        e = sel(b, m, lt, op2(b, TA_OP_SUB, e, K(b, k)), e);
        m = sel(b, m, lt, op2(b, TA_OP_MUL, m, K(b, ldexp(1, k))), m);
    }
    c = (double)(float)1.4142135623730951;
    e = sel(b, K(b, c), m, op2(b, TA_OP_ADD, e, K(b, 1)), e);
    m = sel(b, K(b, c), m, op2(b, TA_OP_MUL, m, K(b, 0.5)), m);
    /* x = 0: m 1 (log2 m = 0) and e -1000, so that 2^t is 0, 1 or infinite */
    e = sel(b, K(b, 0), ax, e, K(b, -1000));
    m = sel(b, K(b, 0), ax, m, K(b, 1));
    f = op2(b, TA_OP_SUB, m, K(b, 1)); /* exact: m in [1/2, 2] */
    s = op2(b, TA_OP_DIV, f, op2(b, TA_OP_ADD, m, K(b, 1)));
    z = op2(b, TA_OP_MUL, s, s);
    q = kt(b, 1.0 / 9);
    q = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, q, z), kt(b, 1.0 / 7));
    q = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, q, z), kt(b, 1.0 / 5));
    q = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, q, z), kt(b, 1.0 / 3));
    q = op2(b, TA_OP_MUL, op2(b, TA_OP_MUL, s, z), q);
    lm = op2(b, TA_OP_MUL, op2(b, TA_OP_ADD, s, q), kt(b, 2 / ln2));
    /* t = yh e + (yl e + y log2 m), yh e exact, its integer part taken off */
    yh = op2(b, TA_OP_MUL, op1(b, TA_OP_FLOOR, op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, y, K(b, 256)),
                                                   K(b, 0.5))),
             K(b, 1.0 / 256));
    yl = op2(b, TA_OP_SUB, y, yh);
    A = op2(b, TA_OP_MUL, yh, e);
    nA = op1(b, TA_OP_FLOOR, A);
    C = op2(b, TA_OP_MUL, y, lm);
    nC = op1(b, TA_OP_FLOOR, op2(b, TA_OP_ADD, C, K(b, 0.5)));
    u = op2(b, TA_OP_ADD, op2(b, TA_OP_ADD, op2(b, TA_OP_SUB, A, nA), op2(b, TA_OP_MUL, yl, e)),
            op2(b, TA_OP_SUB, C, nC));
    n = op1(b, TA_OP_FLOOR, op2(b, TA_OP_ADD, u, K(b, 0.5)));
    w = op2(b, TA_OP_SUB, u, n);
    n = op2(b, TA_OP_ADD, op2(b, TA_OP_ADD, n, nA), nC);
    n = op2(b, TA_OP_MIN, op2(b, TA_OP_MAX, n, K(b, -151)), K(b, 129));
    /* 2^w = sum (w ln 2)^k / k!, k <= 7 */
    p = kt(b, pow(ln2, 7) / 5040);
    for (j = 6; j >= 1; j--) {
        double fact = 1;
        int i;
        for (i = 2; i <= j; i++)
            fact *= i;
        p = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, p, w), kt(b, pow(ln2, j) / fact));
    }
    p = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, p, w), K(b, 1));
    /* n in 128..129: 2^(n - 127) into p, then n = 127 */
    p = op2(b, TA_OP_MUL, p, sel(b, K(b, 127), n, sel(b, K(b, 128), n, K(b, 4), K(b, 2)), K(b, 1)));
    n = op2(b, TA_OP_MIN, n, K(b, 127));
    r = times_pow2(b, p, n, 8);
    /* x < 0 and y an odd integer: -|x|^y */
    yi = op1(b, TA_OP_FLOOR, y);
    odd = op2(b, TA_OP_SUB, yi, op2(b, TA_OP_MUL, K(b, 2),
                                    op1(b, TA_OP_FLOOR, op2(b, TA_OP_MUL, yi, K(b, 0.5)))));
    odd = sel(b, yi, y, K(b, 0), odd); /* y not an integer: 0 */
    return sel(b, x, K(b, 0), sel(b, odd, K(b, 0.5), r, op1(b, TA_OP_NEG, r)), r);
}

static uint32_t helper_body(struct xb *b, enum ta_xhelper h, const uint32_t *a)
{
    switch (h) {
    case TA_XF_POW: return pow_body(b, a[0], a[1]);
    case TA_XF_EXP: return exp_body(b, a[0]);
    case TA_XF_SIN: return sincos_body(b, a[0], 0);
    case TA_XF_COS: return sincos_body(b, a[0], 1);
    case TA_XF_ATAN2: return atan2_body(b, a);
    case TA_XF_SLICE4: return slice4_body(b, a);
    case TA_XF_PERM: return perm_body(b, a[0]);
    case TA_XF_FADE: return fade_body(b, a[0]);
    case TA_XF_LERP: return lerp_body(b, a[0], a[1], a[2]);
    case TA_XF_CELL: return cell_mod(b, a[0], K(b, 289), a[1]);
    case TA_XF_CELLW: return cell_mod(b, a[0], a[2], a[1]);
    case TA_XF_GRAD3: return grad3_body(b, a[0], a + 1);
    case TA_XF_GRAD4: return grad4_body(b, a[0], a + 1);
    case TA_XF_SNOISE3: return snoise3_body(b, a);
    case TA_XF_SNOISE4: return snoise4_body(b, a);
    case TA_XF_COUNT: break;
    }
    b->ir->failed = TA_ERR_INVAL;
    return 0;
}

/* ------------------------------------------------------------------ */
/* Helper bodies kept in the program's memo (lib/memo.h): a body depends
 * only on the helper and the expansion's options, so the frames of an
 * animation, and the parts of one output set, build each once. The key is
 * the helper and every field of struct ta_expand_params; the value the
 * body as built (before pruning): its root, argument count, layer marks
 * and IR arrays. The helpers it calls are made sure of after a load as
 * building would have made them. */

struct fnkey {
    uint32_t w[16];
    double seed[3];
};

static void fn_key(enum ta_xhelper h, const struct ta_expand_params *o, struct fnkey *k)
{
    memset(k, 0, sizeof(*k));
    k->w[0] = 1; /* layout version */
    k->w[1] = (uint32_t)h;
    k->w[2] = (uint32_t)o->single;
    k->w[3] = (uint32_t)o->grad_select;
    k->w[4] = (uint32_t)o->scalar;
    k->w[5] = o->functions;
    k->w[6] = (uint32_t)o->keep;
    k->w[7] = (uint32_t)(o->keep >> 32);
    k->w[8] = (uint32_t)o->keep_splines;
    k->w[9] = (uint32_t)o->outputs;
    k->w[10] = (uint32_t)o->stage_marks;
    k->w[11] = (uint32_t)o->atan2_poly;
    k->w[12] = (uint32_t)o->trig_poly;
    k->w[13] = (uint32_t)o->pow_poly;
    memcpy(k->seed, o->seed_offset, sizeof(k->seed));
}

/* The value: a header, the marks, the nodes, the arguments, the table. */
static unsigned char *fn_pack(const struct ta_xfn *f, size_t *len)
{
    const struct ta_ir *ir = &f->ir;
    uint64_t hd[6];
    unsigned char *v, *q;
    hd[0] = f->root;
    hd[1] = f->nargs;
    hd[2] = f->nmarks;
    hd[3] = ir->nnodes;
    hd[4] = ir->nargs;
    hd[5] = ir->hcap;
    *len = sizeof(hd) + f->nmarks * sizeof(*f->marks) + ir->nnodes * sizeof(*ir->nodes) +
           ir->nargs * sizeof(*ir->args) + ir->hcap * sizeof(*ir->hash);
    if (!(v = malloc(*len)))
        return NULL;
    q = v;
    memcpy(q, hd, sizeof(hd));
    q += sizeof(hd);
    if (f->nmarks)
        memcpy(q, f->marks, f->nmarks * sizeof(*f->marks));
    q += f->nmarks * sizeof(*f->marks);
    memcpy(q, ir->nodes, ir->nnodes * sizeof(*ir->nodes));
    q += ir->nnodes * sizeof(*ir->nodes);
    if (ir->nargs)
        memcpy(q, ir->args, ir->nargs * sizeof(*ir->args));
    q += ir->nargs * sizeof(*ir->args);
    memcpy(q, ir->hash, ir->hcap * sizeof(*ir->hash));
    return v;
}

/* Loads a packed body into f (built); 0, or -1 (nothing changed). */
static int fn_unpack(struct ta_xfn *f, const unsigned char *v, size_t len)
{
    struct ta_ir *ir = &f->ir;
    uint64_t hd[6];
    size_t need;
    if (len < sizeof(hd))
        return -1;
    memcpy(hd, v, sizeof(hd));
    need = sizeof(hd) + hd[2] * sizeof(*f->marks) + hd[3] * sizeof(*ir->nodes) +
           hd[4] * sizeof(*ir->args) + hd[5] * sizeof(*ir->hash);
    if (need != len || hd[3] < 1 || hd[5] < 1)
        return -1;
    memset(ir, 0, sizeof(*ir));
    ir->nodes = malloc(hd[3] * sizeof(*ir->nodes));
    ir->args = malloc((hd[4] ? hd[4] : 1) * sizeof(*ir->args));
    ir->hash = malloc(hd[5] * sizeof(*ir->hash));
    f->marks = hd[2] ? malloc(hd[2] * sizeof(*f->marks)) : NULL;
    if (!ir->nodes || !ir->args || !ir->hash || (hd[2] && !f->marks)) {
        ta_ir_free(ir);
        free(f->marks);
        f->marks = NULL;
        return -1;
    }
    v += sizeof(hd);
    if (hd[2])
        memcpy(f->marks, v, hd[2] * sizeof(*f->marks));
    v += hd[2] * sizeof(*f->marks);
    memcpy(ir->nodes, v, hd[3] * sizeof(*ir->nodes));
    v += hd[3] * sizeof(*ir->nodes);
    if (hd[4])
        memcpy(ir->args, v, hd[4] * sizeof(*ir->args));
    v += hd[4] * sizeof(*ir->args);
    memcpy(ir->hash, v, hd[5] * sizeof(*ir->hash));
    ir->nnodes = ir->cap = (size_t)hd[3];
    ir->nargs = (size_t)hd[4];
    ir->acap = hd[4] ? (size_t)hd[4] : 1;
    ir->hcap = (size_t)hd[5];
    f->root = (uint32_t)hd[0];
    f->nargs = (uint32_t)hd[1];
    f->nmarks = (size_t)hd[2];
    f->built = 1;
    return 0;
}

static void fn_build(struct ta_xprog *x, const struct ta_expand_params *o, enum ta_xhelper h,
                     struct ta_ir *caller);

/* Builds helper h's body into x->fn[h] from its definition. */
static void fn_make(struct ta_xprog *x, const struct ta_expand_params *o, enum ta_xhelper h,
                    struct ta_ir *caller)
{
    struct ta_xfn *f = &x->fn[h];
    struct xb fb = { x, &f->ir, o, f };
    uint32_t a[8], n = helpers[h].nargs, k;
    f->built = 1;
    if (ta_ir_init(&f->ir) < 0) {
        caller->failed = TA_ERR_NOMEM;
        return;
    }
    for (k = 0; k < n; k++)
        a[k] = ta_ir_op(&f->ir, TA_OP_ARG, NULL, 0, (int32_t)k, 0);
    f->nargs = n;
    f->root = helper_body(&fb, h, a);
    if (f->ir.failed)
        caller->failed = f->ir.failed;
}

/* Makes sure helper h's body is built: from the memo when it holds it
 * (and then the helpers it calls), else from its definition, kept. */
static void fn_build(struct ta_xprog *x, const struct ta_expand_params *o, enum ta_xhelper h,
                     struct ta_ir *caller)
{
    struct ta_memo *m = x->src ? x->src->memo : NULL;
    struct ta_xfn *f = &x->fn[h];
    struct fnkey key;
    unsigned char *v = NULL, *mine;
    size_t vlen = 0, mlen, i;
    if (f->built)
        return;
    fn_key(h, o, &key);
    if (ta_memo_get_copy(m, TA_MEMO_EXPAND_FN, &key, sizeof(key), (void **)&v, &vlen) &&
        !ta_memo_verify(m) && fn_unpack(f, v, vlen) == 0) {
        free(v);
        for (i = 1; i < f->ir.nnodes; i++)
            if (f->ir.nodes[i].op == TA_OP_CALL)
                fn_build(x, o, (enum ta_xhelper)f->ir.nodes[i].i0, caller);
        return;
    }
    fn_make(x, o, h, caller);
    if (f->ir.failed || !(mine = fn_pack(f, &mlen))) {
        free(v);
        return;
    }
    if (v) {
        /* verifying (tests): the body kept must be the body built */
        if (vlen != mlen || memcmp(v, mine, mlen))
            caller->failed = TA_ERR_INVAL;
    } else {
        ta_memo_put(m, TA_MEMO_EXPAND_FN, &key, sizeof(key), mine, mlen);
    }
    free(v);
    free(mine);
}

/* A helper: called when the target prints it as a function (its body
 * built once, on first use), inlined otherwise. */
static uint32_t helper(struct xb *b, enum ta_xhelper h, const uint32_t *args)
{
    uint32_t n = helpers[h].nargs;
    if (!(b->o->functions & (1u << h)))
        return helper_body(b, h, args);
    fn_build(b->x, b->o, h, b->ir);
    b->x->used |= 1u << h;
    return ta_ir_op(b->ir, TA_OP_CALL, args, n, (int32_t)h, 0);
}

/* ------------------------------------------------------------------ */
/* Noise ops. */

static int keeps(const struct xb *b, enum ta_op op)
{
    return (b->o->keep >> op) & 1;
}

static int seed_plus(int32_t seed, int k)
{
    long long s = ((long long)ta_seed_reduce(seed) + k) % 289;
    return (int)(s < 0 ? s + 289 : s);
}

static int wperiod(int32_t i1)
{
    return i1 <= 0 || i1 > 289 ? 289 : (int)i1;
}

/* p moved by s * seed_offset (native noise takes its seed this way). */
static uint32_t seeded_point(struct xb *b, uint32_t p, uint32_t s)
{
    uint32_t o[3];
    int k;
    if (is_k(b, s) && node(b, s)->imm[0] == 0)
        return b->o->scalar ? vec(b, comp(b, p, 0), comp(b, p, 1), comp(b, p, 2)) : p;
    for (k = 0; k < 3; k++)
        o[k] = op2(b, TA_OP_MUL, s, K(b, b->o->seed_offset[k]));
    if (b->o->scalar)
        return vec(b, op2(b, TA_OP_ADD, comp(b, p, 0), o[0]), op2(b, TA_OP_ADD, comp(b, p, 1), o[1]),
                   op2(b, TA_OP_ADD, comp(b, p, 2), o[2]));
    return op2(b, TA_OP_VADD, p, vec(b, o[0], o[1], o[2]));
}

/* Signed 3-D noise of the point p with the reduced seed sm. */
static uint32_t snoise3(struct xb *b, uint32_t p, int sm)
{
    uint32_t a[4];
    if (keeps(b, TA_OP_SNOISE3))
        return ta_ir_op(b->ir, TA_OP_SNOISE3, &(uint32_t){ seeded_point(b, p, K(b, sm)) }, 1, 0, 0);
    if (keeps(b, TA_OP_NOISE3)) {
        uint32_t q = seeded_point(b, p, K(b, sm));
        uint32_t n = ta_ir_op(b->ir, TA_OP_NOISE3, &q, 1, 0, 0);
        return op2(b, TA_OP_SUB, op2(b, TA_OP_MUL, K(b, 2), n), K(b, 1));
    }
    a[0] = comp(b, p, 0);
    a[1] = comp(b, p, 1);
    a[2] = comp(b, p, 2);
    a[3] = K(b, sm);
    return helper(b, TA_XF_SNOISE3, a);
}

static uint32_t noise3(struct xb *b, uint32_t p, int sm)
{
    if (keeps(b, TA_OP_NOISE3)) {
        uint32_t q = seeded_point(b, p, K(b, sm));
        return ta_ir_op(b->ir, TA_OP_NOISE3, &q, 1, 0, 0);
    }
    return op2(b, TA_OP_ADD, K(b, 0.5), op2(b, TA_OP_MUL, K(b, 0.5), snoise3(b, p, sm)));
}

/* Native 3-D noise in [0,1] of p + W * seed_offset (a target without 4-D
 * noise blends two such slices). */
static uint32_t native_slice(struct xb *b, uint32_t p, uint32_t W)
{
    uint32_t q = seeded_point(b, p, W);
    return ta_ir_op(b->ir, TA_OP_NOISE3, &q, 1, 0, 0);
}

/* a: x, y, z, w, sw, wp: two 3-D slices at the w cell and the next,
 * faded over w. */
static uint32_t slice4_body(struct xb *b, const uint32_t *a)
{
    uint32_t cw[3] = { a[3], a[4], a[5] }, p = vec(b, a[0], a[1], a[2]), W0, W1, fw;
    W0 = helper(b, TA_XF_CELLW, cw);
    W1 = sel(b, plus1(b, W0), op2(b, TA_OP_SUB, a[5], K(b, 0.5)), plus1(b, W0), K(b, 0));
    fw = op2(b, TA_OP_SUB, a[3], op1(b, TA_OP_FLOOR, a[3]));
    return lerp(b, fade(b, fw), native_slice(b, p, W0), native_slice(b, p, W1));
}

/* Signed 4-D noise; `unit` gives the [0,1] form instead. */
static uint32_t noise4(struct xb *b, uint32_t p, uint32_t w, int sm, int wp, int unit)
{
    uint32_t a[7], s;
    if (keeps(b, TA_OP_NOISE4)) {
        uint32_t v[2] = { seeded_point(b, p, K(b, sm)), w };
        uint32_t n = ta_ir_op(b->ir, TA_OP_NOISE4, v, 2, 0, wp);
        return unit ? n : op2(b, TA_OP_SUB, op2(b, TA_OP_MUL, K(b, 2), n), K(b, 1));
    }
    if (keeps(b, TA_OP_NOISE3)) {
        uint32_t v[6] = { comp(b, p, 0), comp(b, p, 1), comp(b, p, 2), w, K(b, sm % wp), K(b, wp) };
        uint32_t n = helper(b, TA_XF_SLICE4, v);
        return unit ? n : op2(b, TA_OP_SUB, op2(b, TA_OP_MUL, K(b, 2), n), K(b, 1));
    }
    a[0] = comp(b, p, 0);
    a[1] = comp(b, p, 1);
    a[2] = comp(b, p, 2);
    a[3] = w;
    a[4] = K(b, sm);
    a[5] = K(b, wp);
    a[6] = K(b, sm % wp);
    s = helper(b, TA_XF_SNOISE4, a);
    return unit ? op2(b, TA_OP_ADD, K(b, 0.5), op2(b, TA_OP_MUL, K(b, 0.5), s)) : s;
}

/* A fractal sum over the point p (and w): see the top of the file. */
static uint32_t fractal(struct xb *b, uint32_t p, uint32_t w, uint32_t oct, uint32_t lac,
                        uint32_t gain, int32_t seed, int wp, int turb)
{
    uint32_t sum = K(b, 0), f = K(b, 1), a = K(b, 1), full, frac;
    int n, k, fixed;
    if (!node(b, oct)->uniform || !node(b, lac)->uniform || !node(b, gain)->uniform) {
        b->ir->failed = TA_ERR_UNSUPPORTED;
        return 0;
    }
    fixed = is_k(b, oct);
    if (fixed) {
        double o = node(b, oct)->imm[0], fl;
        if (!(o >= 0 && o <= TA_MAX_OCTAVES)) {
            b->ir->failed = TA_ERR_RANGE;
            return 0;
        }
        fl = (double)(int)o;
        full = K(b, fl);
        /* frac = octaves - full, in the target's precision */
        frac = K(b, b->o->single ? (double)((float)o - (float)fl) : o - fl);
        n = (int)fl + (o - fl > 0);
    } else {
        full = op1(b, TA_OP_FLOOR, oct);
        frac = op2(b, TA_OP_SUB, oct, full);
        n = TA_MAX_OCTAVES;
    }
    if (b->o->single) {
        lac = is_k(b, lac) ? K(b, (double)(float)node(b, lac)->imm[0]) : lac;
        gain = is_k(b, gain) ? K(b, (double)(float)node(b, gain)->imm[0]) : gain;
    }
    for (k = 0; k < n; k++) {
        uint32_t wk, q, s;
        int sm = seed_plus(seed, k);
        if (fixed)
            wk = k < (int)node(b, full)->imm[0] ? a : kmul(b, frac, a);
        else
            wk = sel(b, K(b, k), full, a, sel(b, K(b, k), plus1(b, full), kmul(b, frac, a), K(b, 0)));
        if (b->o->scalar)
            q = vec(b, op2(b, TA_OP_MUL, comp(b, p, 0), f), op2(b, TA_OP_MUL, comp(b, p, 1), f),
                    op2(b, TA_OP_MUL, comp(b, p, 2), f));
        else
            q = op2(b, TA_OP_VSCALE, p, f);
        s = w ? noise4(b, q, op2(b, TA_OP_MUL, w, f), sm, wp, 0) : snoise3(b, q, sm);
        if (turb)
            s = op1(b, TA_OP_ABS, s);
        sum = op2(b, TA_OP_ADD, sum, op2(b, fixed ? TA_OP_MUL : TA_OP_WMUL, wk, s));
        f = kmul(b, f, lac);
        a = kmul(b, a, gain);
    }
    return sum;
}

/* ------------------------------------------------------------------ */
/* Splines. */

/* Whether leaves lo..hi are one value (a clamped end knot read twice):
 * no select is needed among them. */
static int same_leaves(const uint32_t *leaf, int lo, int hi)
{
    int k;
    for (k = lo + 1; k <= hi; k++)
        if (leaf[k] != leaf[lo])
            return 0;
    return 1;
}

static uint32_t spline_tree(struct xb *b, uint32_t s, const uint32_t *leaf, int lo, int hi)
{
    int mid;
    if (same_leaves(leaf, lo, hi))
        return leaf[lo];
    mid = (lo + hi + 1) / 2;
    return sel(b, s, K(b, mid), spline_tree(b, s, leaf, lo, mid - 1),
               spline_tree(b, s, leaf, mid, hi));
}

static uint32_t vspline_tree(struct xb *b, uint32_t s, const uint32_t *leaf, int lo, int hi)
{
    uint32_t v[4];
    int mid;
    if (same_leaves(leaf, lo, hi))
        return leaf[lo];
    mid = (lo + hi + 1) / 2;
    v[0] = s;
    v[1] = K(b, mid);
    v[2] = vspline_tree(b, s, leaf, lo, mid - 1);
    v[3] = vspline_tree(b, s, leaf, mid, hi);
    return ta_ir_op(b->ir, TA_OP_VSELLT, v, 4, 0, 0);
}

/* One channel of a spline: `knots` are scalar nodes. */
static uint32_t spline1(struct xb *b, const double *m, int step, int nseg, uint32_t s, uint32_t t,
                        const uint32_t *knots)
{
    uint32_t leaf[TA_SPLINE_MAX_KNOTS];
    int g, j, q;
    for (g = 0; g < nseg; g++) {
        uint32_t c[4], acc;
        for (j = 0; j < 4; j++) {
            c[j] = 0;
            for (q = 0; q < 4; q++) {
                /* m k, with 0 k = 0 (left out), 1 k = k, -1 k = -k */
                double mq = m[4 * j + q];
                uint32_t kq = knots[g * step + q], term;
                if (mq == 0)
                    continue;
                term = mq == 1 ? kq : mq == -1 ? op1(b, TA_OP_NEG, kq) : op2(b, TA_OP_MUL, K(b, mq), kq);
                c[j] = c[j] ? op2(b, TA_OP_ADD, c[j], term) : term;
            }
            if (!c[j])
                c[j] = K(b, 0);
        }
        acc = c[0];
        for (j = 1; j < 4; j++)
            acc = op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, acc, t), c[j]);
        leaf[g] = acc;
    }
    return spline_tree(b, s, leaf, 0, nseg - 1);
}

/* A spline for a target with vectors and locals: the segment's four
 * knots chosen by select trees, then one set of coefficients and one
 * Horner evaluation (points at once for colours, k m written as k * m).
 * The same arithmetic as the C reference, which also picks the knots
 * first; shorter text than a polynomial per segment, and the knots print
 * as they were given. */
static uint32_t spline_knots(struct xb *b, const double *m, int step, int nseg, uint32_t s,
                             uint32_t t, const uint32_t *knots, int vector)
{
    uint32_t k[4], c[4], acc, leaf[TA_SPLINE_MAX_KNOTS];
    enum ta_op mul = vector ? TA_OP_VSCALE : TA_OP_MUL, add = vector ? TA_OP_VADD : TA_OP_ADD;
    int g, j, q;
    for (q = 0; q < 4; q++) {
        for (g = 0; g < nseg; g++)
            leaf[g] = knots[g * step + q];
        k[q] = vector ? vspline_tree(b, s, leaf, 0, nseg - 1) : spline_tree(b, s, leaf, 0, nseg - 1);
    }
    for (j = 0; j < 4; j++) {
        c[j] = 0;
        for (q = 0; q < 4; q++) {
            double mq = m[4 * j + q];
            uint32_t term;
            if (mq == 0)
                continue;
            term = mq == 1 ? k[q] : vector ? op2(b, mul, k[q], K(b, mq)) : op2(b, mul, K(b, mq), k[q]);
            c[j] = c[j] ? op2(b, add, c[j], term) : term;
        }
        if (!c[j])
            c[j] = vector ? ta_ir_constv(b->ir, 0, 0, 0) : K(b, 0);
    }
    acc = c[0];
    for (j = 1; j < 4; j++)
        acc = op2(b, add, op2(b, mul, acc, t), c[j]);
    return acc;
}

static uint32_t spline(struct xb *b, const struct ta_node *n, const uint32_t *a, int vector)
{
    double m[16];
    int step, nseg, nk = (int)n->nargs - 1, ch, k;
    uint32_t v, u, s, t, out[3], kn[TA_SPLINE_MAX_KNOTS];
    if (ta_spline_basis_matrix((enum ta_spline_basis)n->i0, m, &step) < 0 ||
        ta_spline_check((enum ta_spline_basis)n->i0, (size_t)nk, NULL) < 0) {
        b->ir->failed = TA_ERR_INVAL;
        return 0;
    }
    nseg = (nk - 4) / step + 1;
    v = op2(b, TA_OP_MIN, op2(b, TA_OP_MAX, a[0], K(b, 0)), K(b, 1));
    if (b->o->keep_splines &&
        (n->i0 == TA_SPLINE_CATMULL_ROM || n->i0 == TA_SPLINE_LINEAR)) {
        int uni = 1;
        for (k = 1; k <= nk; k++)
            uni &= node(b, a[k])->uniform;
        if (uni) {
            uint32_t args[TA_SPLINE_MAX_KNOTS + 1], r;
            args[0] = v;
            memcpy(args + 1, a + 1, (size_t)nk * sizeof(*args));
            r = ta_ir_op(b->ir, vector ? TA_OP_SPLINEV : TA_OP_SPLINE, args, (uint32_t)nk + 1,
                         n->i0, 0);
            /* a scalar target reads the channels */
            return vector && b->o->scalar ? vec(b, comp(b, r, 0), comp(b, r, 1), comp(b, r, 2)) : r;
        }
    }
    u = op2(b, TA_OP_MUL, K(b, nseg), v);
    s = op2(b, TA_OP_MIN, op1(b, TA_OP_FLOOR, u), K(b, nseg - 1));
    t = op2(b, TA_OP_SUB, u, s);
    if (!b->o->scalar)
        return spline_knots(b, m, step, nseg, s, t, a + 1, vector);
    for (ch = 0; ch < (vector ? 3 : 1); ch++) {
        for (k = 0; k < nk; k++)
            kn[k] = vector ? comp(b, a[1 + k], ch) : a[1 + k];
        out[ch] = spline1(b, m, step, nseg, s, t, kn);
    }
    return vector ? vec(b, out[0], out[1], out[2]) : out[0];
}

/* ------------------------------------------------------------------ */
/* The program. */

/* Component-wise vector ops for a scalar target. */
static uint32_t vmap2(struct xb *b, enum ta_op op, uint32_t x, uint32_t y, int ybcast)
{
    uint32_t c[3];
    int k;
    for (k = 0; k < 3; k++)
        c[k] = op2(b, op, comp(b, x, k), ybcast ? y : comp(b, y, k));
    return vec(b, c[0], c[1], c[2]);
}

static uint32_t mix1(struct xb *b, uint32_t x, uint32_t y, uint32_t t)
{
    return op2(b, TA_OP_ADD, op2(b, TA_OP_MUL, x, op2(b, TA_OP_SUB, K(b, 1), t)),
               op2(b, TA_OP_MUL, y, t));
}

static uint32_t clamp1(struct xb *b, uint32_t x, uint32_t lo, uint32_t hi)
{
    return op2(b, TA_OP_MIN, op2(b, TA_OP_MAX, x, lo), hi);
}

static uint32_t dot3(struct xb *b, uint32_t x, uint32_t y)
{
    uint32_t s = op2(b, TA_OP_MUL, comp(b, x, 0), comp(b, y, 0));
    s = op2(b, TA_OP_ADD, s, op2(b, TA_OP_MUL, comp(b, x, 1), comp(b, y, 1)));
    return op2(b, TA_OP_ADD, s, op2(b, TA_OP_MUL, comp(b, x, 2), comp(b, y, 2)));
}

/* The scalar form of a compound op, or 0 when the op is primitive. */
static uint32_t scalar_form(struct xb *b, const struct ta_node *n, const uint32_t *a)
{
    uint32_t c[3], v, poly;
    int k;
    switch ((enum ta_op)n->op) {
    case TA_OP_MOD:
        return op2(b, TA_OP_SUB, a[0],
                   op2(b, TA_OP_MUL, a[1], op1(b, TA_OP_FLOOR, op2(b, TA_OP_DIV, a[0], a[1]))));
    case TA_OP_CLAMP: return clamp1(b, a[0], a[1], a[2]);
    case TA_OP_MIX: return mix1(b, a[0], a[1], a[2]);
    case TA_OP_STEP: return sel(b, a[1], a[0], K(b, 0), K(b, 1));
    case TA_OP_SMOOTHSTEP:
        v = op2(b, TA_OP_DIV, op2(b, TA_OP_SUB, a[2], a[0]), op2(b, TA_OP_SUB, a[1], a[0]));
        poly = op2(b, TA_OP_MUL, op2(b, TA_OP_MUL, v, v),
                   op2(b, TA_OP_SUB, K(b, 3), op2(b, TA_OP_MUL, K(b, 2), v)));
        return sel(b, a[2], a[0], K(b, 0), sel(b, a[2], a[1], poly, K(b, 1)));
    case TA_OP_VX: return comp(b, a[0], 0);
    case TA_OP_VY: return comp(b, a[0], 1);
    case TA_OP_VZ: return comp(b, a[0], 2);
    case TA_OP_VADD: return vmap2(b, TA_OP_ADD, a[0], a[1], 0);
    case TA_OP_VSUB: return vmap2(b, TA_OP_SUB, a[0], a[1], 0);
    case TA_OP_VMUL: return vmap2(b, TA_OP_MUL, a[0], a[1], 0);
    case TA_OP_VSCALE: return vmap2(b, TA_OP_MUL, a[0], a[1], 1);
    case TA_OP_VMIX:
        for (k = 0; k < 3; k++)
            c[k] = mix1(b, comp(b, a[0], k), comp(b, a[1], k), a[2]);
        return vec(b, c[0], c[1], c[2]);
    case TA_OP_VCLAMP:
        for (k = 0; k < 3; k++)
            c[k] = clamp1(b, comp(b, a[0], k), a[1], a[2]);
        return vec(b, c[0], c[1], c[2]);
    case TA_OP_DOT: return dot3(b, a[0], a[1]);
    case TA_OP_LENGTH: return op1(b, TA_OP_SQRT, dot3(b, a[0], a[0]));
    case TA_OP_VSELLT:
        for (k = 0; k < 3; k++)
            c[k] = sel(b, a[0], a[1], comp(b, a[2], k), comp(b, a[3], k));
        return vec(b, c[0], c[1], c[2]);
    case TA_OP_CONST: case TA_OP_CONSTV: case TA_OP_P: case TA_OP_NTIME: case TA_OP_PARAM:
    case TA_OP_ARG: case TA_OP_ADD: case TA_OP_SUB: case TA_OP_MUL: case TA_OP_DIV:
    case TA_OP_NEG: case TA_OP_MIN: case TA_OP_MAX: case TA_OP_ABS: case TA_OP_FLOOR: case TA_OP_IMOD: case TA_OP_REM:
    case TA_OP_SQRT: case TA_OP_POW: case TA_OP_EXP: case TA_OP_SIN: case TA_OP_COS:
    case TA_OP_ATAN2: case TA_OP_SELLT: case TA_OP_SEL3: case TA_OP_WMUL: case TA_OP_VEC: case TA_OP_CALL:
    case TA_OP_NOISE3: case TA_OP_SNOISE3: case TA_OP_NOISE4: case TA_OP_VNOISE3:
    case TA_OP_FBM: case TA_OP_TURB: case TA_OP_FBM4: case TA_OP_TURB4:
    case TA_OP_SPLINE: case TA_OP_SPLINEV: case TA_OP_COUNT:
        break;
    }
    return 0; /* primitive for a scalar target, or composite */
}

/* The expansion of one source node (its arguments already mapped). */
static uint32_t expand_node(struct xb *b, const struct ta_node *n, const uint32_t *a)
{
    uint32_t r;
    int sm = ta_seed_reduce(n->i0), k;
    if (b->o->scalar && (r = scalar_form(b, n, a)) != 0)
        return r;
    switch ((enum ta_op)n->op) {
    case TA_OP_VX: return comp(b, a[0], 0);
    case TA_OP_VY: return comp(b, a[0], 1);
    case TA_OP_VZ: return comp(b, a[0], 2);
    case TA_OP_CONST: return K(b, n->imm[0]);
    case TA_OP_CONSTV: return ta_ir_constv(b->ir, n->imm[0], n->imm[1], n->imm[2]);
    case TA_OP_NOISE3: return noise3(b, a[0], sm);
    case TA_OP_SNOISE3: return snoise3(b, a[0], sm);
    case TA_OP_NOISE4: return noise4(b, a[0], a[1], sm, wperiod(n->i1), 1);
    case TA_OP_VNOISE3:
        if (keeps(b, TA_OP_VNOISE3)) {
            uint32_t q = seeded_point(b, a[0], K(b, sm));
            return ta_ir_op(b->ir, TA_OP_VNOISE3, &q, 1, 0, 0);
        }
        {
            uint32_t c[3];
            static const int off[3] = { 0, 101, 203 };
            for (k = 0; k < 3; k++)
                c[k] = noise3(b, a[0], seed_plus(sm, off[k]));
            return vec(b, c[0], c[1], c[2]);
        }
    case TA_OP_FBM:
    case TA_OP_TURB:
        return fractal(b, a[0], 0, a[1], a[2], a[3], n->i0, 289, n->op == TA_OP_TURB);
    case TA_OP_FBM4:
    case TA_OP_TURB4:
        return fractal(b, a[0], a[1], a[2], a[3], a[4], n->i0, wperiod(n->i1),
                       n->op == TA_OP_TURB4);
    case TA_OP_SPLINE: return spline(b, n, a, 0);
    case TA_OP_SPLINEV: return spline(b, n, a, 1);
    case TA_OP_ATAN2:
        if (b->o->atan2_poly)
            return helper(b, TA_XF_ATAN2, a);
        break;
    case TA_OP_POW:
        if (b->o->pow_poly)
            return helper(b, TA_XF_POW, a);
        break;
    case TA_OP_SIN:
    case TA_OP_COS:
    case TA_OP_EXP:
        if (b->o->trig_poly)
            return helper(b, n->op == TA_OP_SIN ? TA_XF_SIN
                             : n->op == TA_OP_COS ? TA_XF_COS : TA_XF_EXP, a);
        break;
    case TA_OP_ARG:
    case TA_OP_CALL:
    case TA_OP_COUNT:
        b->ir->failed = TA_ERR_INVAL; /* not in a program from ta_prog_create */
        return 0;
    case TA_OP_P: case TA_OP_NTIME: case TA_OP_PARAM:
    case TA_OP_ADD: case TA_OP_SUB: case TA_OP_MUL: case TA_OP_DIV: case TA_OP_NEG:
    case TA_OP_MIN: case TA_OP_MAX: case TA_OP_ABS: case TA_OP_FLOOR: case TA_OP_MOD: case TA_OP_IMOD: case TA_OP_REM:
    case TA_OP_SQRT:
    case TA_OP_CLAMP: case TA_OP_MIX: case TA_OP_STEP: case TA_OP_SMOOTHSTEP:
    case TA_OP_SELLT: case TA_OP_SEL3: case TA_OP_WMUL: case TA_OP_VEC:
    case TA_OP_VADD: case TA_OP_VSUB: case TA_OP_VMUL: case TA_OP_VSCALE:
    case TA_OP_VMIX: case TA_OP_VCLAMP: case TA_OP_DOT: case TA_OP_LENGTH: case TA_OP_VSELLT:
        break;
    }
    /* a primitive op: itself */
    return ta_ir_op(b->ir, (enum ta_op)n->op, a, n->nargs, n->i0, n->i1);
}

void ta_xprog_free(struct ta_xprog *x)
{
    int h;
    if (!x)
        return;
    ta_ir_free(&x->ir);
    for (h = 0; h < TA_XF_COUNT; h++)
        if (x->fn[h].built) {
            ta_ir_free(&x->fn[h].ir);
            free(x->fn[h].marks);
        }
    memset(x, 0, sizeof(*x));
}

/* The helpers an IR calls. */
static unsigned calls(const struct ta_ir *ir)
{
    unsigned u = 0;
    size_t i;
    for (i = 1; i < ir->nnodes; i++)
        if (ir->nodes[i].op == TA_OP_CALL)
            u |= 1u << ir->nodes[i].i0;
    return u;
}

/* Keeps only what reaches the roots. */
static int prune(struct ta_ir *ir, uint32_t *roots, size_t nroots)
{
    struct ta_ir out;
    int r = ta_ir_rebuild(&out, ir, roots, nroots, 0, 0, 0, NULL);
    if (r < 0)
        return r;
    ta_ir_free(ir);
    *ir = out;
    return 0;
}

/* Prunes a helper's body, its marks kept (as roots, which the rebuild
 * renumbers). */
static int prune_fn(struct ta_xfn *f)
{
    uint32_t *roots = malloc((f->nmarks + 1) * sizeof(*roots));
    int r;
    if (!roots)
        return TA_ERR_NOMEM;
    roots[0] = f->root;
    if (f->nmarks)
        memcpy(roots + 1, f->marks, f->nmarks * sizeof(*roots));
    r = prune(&f->ir, roots, f->nmarks + 1);
    f->root = roots[0];
    if (f->nmarks)
        memcpy(f->marks, roots + 1, f->nmarks * sizeof(*roots));
    free(roots);
    return r;
}

int ta_expand(struct ta_xprog *x, const struct ta_prog *p, const struct ta_expand_params *o,
              struct ta_error *err)
{
    const struct ta_ir *src = &p->ir;
    struct xb b;
    uint32_t *map, roots[2];
    size_t i;
    int r, h;
    memset(x, 0, sizeof(*x));
    x->src = p;
    if ((r = ta_ir_init(&x->ir)) < 0)
        return ta_fail(err, &p->log, r, "out of memory");
    map = calloc(src->nnodes, sizeof(*map));
    if (!map)
        return ta_fail(err, &p->log, TA_ERR_NOMEM, "out of memory");
    b.x = x;
    b.ir = &x->ir;
    b.o = o;
    b.fn = NULL;
    for (i = 1; i < src->nnodes && !x->ir.failed; i++) {
        const struct ta_node *n = &src->nodes[i];
        uint32_t a[TA_SPLINE_MAX_KNOTS + 1], k;
        for (k = 0; k < n->nargs; k++)
            a[k] = map[ta_ir_args(src, n)[k]];
        map[i] = expand_node(&b, n, a);
    }
    roots[0] = p->out_color < src->nnodes && (o->outputs & TA_XOUT_COLOR || !o->outputs)
                   ? map[p->out_color] : 0;
    roots[1] = p->out_value < src->nnodes && (o->outputs & TA_XOUT_VALUE || !o->outputs)
                   ? map[p->out_value] : 0;
    free(map);
    /* a scalar target reads the colour's components */
    if (o->scalar && roots[0])
        roots[0] = vec(&b, comp(&b, roots[0], 0), comp(&b, roots[0], 1), comp(&b, roots[0], 2));
    r = x->ir.failed;
    if (r == 0)
        r = prune(&x->ir, roots, 2);
    for (h = 0; h < TA_XF_COUNT && r == 0; h++)
        if (x->fn[h].built)
            r = x->fn[h].ir.failed ? x->fn[h].ir.failed : prune_fn(&x->fn[h]);
    /* the helpers still called after pruning: callers come after callees */
    x->used = calls(&x->ir);
    for (h = TA_XF_COUNT; h-- > 0 && r == 0;)
        if ((x->used >> h) & 1)
            x->used |= calls(&x->fn[h].ir);
    for (h = 0; h < TA_XF_COUNT; h++)
        if (x->fn[h].built && !((x->used >> h) & 1)) {
            ta_ir_free(&x->fn[h].ir);
            free(x->fn[h].marks);
            memset(&x->fn[h], 0, sizeof(x->fn[h]));
        }
    if (r < 0)
        return ta_fail(err, &p->log, r, "expanding the program failed: %s",
                       r == TA_ERR_UNSUPPORTED
                           ? "fractal octaves, lacunarity and gain must not depend on the point"
                           : ta_strerror(r));
    x->out_color = roots[0];
    x->out_value = roots[1];
    return 0;
}
