/*
 * rsl.c: the RenderMan Shading Language backend (RISpec 3.2).
 *
 * Parts:
 *   MAIN          a surface shader PREFIX_surface(float ntime = 0; params...;
 *                 [lighting params]) whose colour is the program's colour
 *                 (unlit: Ci = Os * colour; lit: the plastic model);
 *                 with `snippet`, only the helper functions and a block
 *                 that computes PREFIX_value and PREFIX_color from the inputs
 *                 PREFIX_P (point) and ntime (float), to paste into a shader
 *   DISPLACEMENT  PREFIX_displace(float ntime = 0; float Km = 0.1; params...)
 *                 moving P along N by Km * (value - 0.5)
 *   VIEW          PREFIX_view(float ntime = 0; params...): the scene's view
 *                 as the reference renderer draws it (plane or sphere,
 *                 orthographic or perspective, Lambert light, background),
 *                 for the patch of the RIB (backends/rsl_view.c)
 *   RIB           the scene's view, one frame block per frame, binding ntime
 *                 on the Surface line (backends/rsl_view.c)
 *
 * The body is SSA: one local per IR node (constants are printed inline),
 * `uniform` for nodes that depend only on ntime and parameters, points for
 * IR vectors (the colour is converted at the end).
 *
 * Exact mode prints the reference noise of lib/noise_tmpl.h as RSL
 * functions, every operation in the same order, so that a renderer working
 * in IEEE single precision computes what ta_noise3f computes:
 *   - lattice cell c = floor(v) - 289 floor(floor(v) / 289), corrected into
 *     0..288 (exact for |v| < 2^24 - 289), plus the reduced seed, reduced;
 *   - the hash stage perm(v) for v in 0..577: r = v mod 289, then
 *     ((34 r + 10) r) mod 289, each remainder as x - 289 floor((x + 0.5) / 289)
 *     (every intermediate is an integer below 2^23: exact in float);
 *   - gradients selected from h mod 16 (h mod 32) with ?: on relations;
 *   - quintic fade, lerp a + t (b - a), s = 0.96 n (0.64 n), 0.5 + 0.5 s;
 *   - fractal sums: octave k at P * lac^k (repeated multiplication), seed
 *     + k, weight gain^k, the fraction of the octave count weighting a last
 *     octave.
 * Catmull-rom and linear splines use the built-in spline() (same end
 * behaviour as ours); bspline, bezier and hermite are written out (the
 * built-in snaps to a knot at the ends).
 *
 * Native mode uses the renderer's noise(): NOISE3 = noise(p), SNOISE3 =
 * 2 noise(p) - 1, NOISE4 = noise(p, w) (pnoise with a w period when one is
 * asked for), VNOISE3 = point noise(p), seeds as point offsets, fractal sums
 * in a loop with the same octave weights.
 *
 * RSL rules kept: booleans only from relations (every ?: condition is a
 * relation), exactly one return per function, no recursion, no arrays.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "emitter.h"
#include "internal.h"
#include "noise_int.h"
#include "rsl_view.h"
#include "texanim/spline.h"

/* Helper functions, in their fixed print order. */
enum {
    H_PERM,
    H_FADE,
    H_LERP,
    H_CELL,
    H_CELLW,
    H_GRAD3,
    H_GRAD4,
    H_SNOISE3,
    H_SNOISE4,
    H_FRAC3,
    H_FRAC4,
    H_NFRAC3,
    H_NFRAC4,
    H_NFRAC4P,
    H_COUNT
};

static const char *const helper_stem[H_COUNT] = {
    "perm", "fade", "lerp", "cell", "cellw", "grad", "gradw", "snoise", "snoisew",
    "fractal", "fractalw", "nfractal", "nfractalw", "nfractalwp",
};

#define NAME_SIZE 48

/* The parts, in the order of rsl_parts[]. */
enum { TA_PART_MAIN, TA_PART_DISPLACEMENT, TA_PART_VIEW, TA_PART_RIB, TA_PART_SNIPPET };

struct rsl {
    const struct ta_prog *p;
    const struct ta_emit_params *ep;
    struct ta_names *names;
    int native, lit, snippet;
    unsigned char *live;   /* per node: reaches a wanted output */
    unsigned char *udecl;  /* per node: declared uniform */
    char (*name)[NAME_SIZE];
    char param[TA_MAX_PARAMS][NAME_SIZE];
    unsigned need;         /* bit per helper */
    char hn[H_COUNT][NAME_SIZE];
    char pname[NAME_SIZE]; /* PREFIX_P */
};

extern const struct ta_emitter ta_emitter_rsl;

/* Native-mode seed offsets: seed s moves the point by s * these. */
static const double seed_offset[3] = { 1.731, 2.337, 3.119 };
/* pnoise's period along the point axes (native NOISE4 with a w period). */
#define NATIVE_PPERIOD 256

static void fresh(struct rsl *r, const char *stem, char *out)
{
    ta_names_fresh(r->names, stem, out, NAME_SIZE);
}

/* A literal: negative numbers in parentheses, so a literal is an atom. */
static void lit(struct ta_buf *b, double v)
{
    if (v < 0) {
        ta_buf_puts(b, "(");
        ta_buf_num(b, v);
        ta_buf_puts(b, ")");
    } else {
        ta_buf_num(b, v == 0 ? 0.0 : v); /* no "-0" */
    }
}

static int seedm(int32_t seed)
{
    return ta_seed_reduce(seed);
}

static int seedm_plus(int32_t seed, int k)
{
    long long s = ((long long)seed + k) % 289;
    return (int)(s < 0 ? s + 289 : s);
}

static int wperiod(int32_t i1)
{
    return i1 <= 0 || i1 > 289 ? 289 : (int)i1;
}

/* ------------------------------------------------------------------ */
/* Which helpers the live nodes need. */

static void need(struct rsl *r, int h)
{
    r->need |= 1u << h;
    switch (h) {
    case H_SNOISE3:
        need(r, H_PERM);
        need(r, H_FADE);
        need(r, H_LERP);
        need(r, H_CELL);
        need(r, H_GRAD3);
        break;
    case H_SNOISE4:
        need(r, H_PERM);
        need(r, H_FADE);
        need(r, H_LERP);
        need(r, H_CELL);
        need(r, H_CELLW);
        need(r, H_GRAD4);
        break;
    case H_FRAC3:
        need(r, H_SNOISE3);
        break;
    case H_FRAC4:
        need(r, H_SNOISE4);
        break;
    default:
        break;
    }
}

static void scan_needs(struct rsl *r)
{
    const struct ta_ir *ir = &r->p->ir;
    size_t i;
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *n = &ir->nodes[i];
        if (!r->live[i])
            continue;
        switch (n->op) {
        case TA_OP_NOISE3: case TA_OP_SNOISE3: case TA_OP_VNOISE3:
            if (!r->native)
                need(r, H_SNOISE3);
            break;
        case TA_OP_NOISE4:
            if (!r->native)
                need(r, H_SNOISE4);
            break;
        case TA_OP_FBM: case TA_OP_TURB:
            need(r, r->native ? H_NFRAC3 : H_FRAC3);
            break;
        case TA_OP_FBM4: case TA_OP_TURB4:
            if (!r->native)
                need(r, H_FRAC4);
            else
                need(r, wperiod(n->i1) < 289 ? H_NFRAC4P : H_NFRAC4);
            break;
        default:
            break;
        }
    }
}

/* ------------------------------------------------------------------ */
/* Helper functions. Every local and parameter is a fresh name. */

struct loc {
    char s[NAME_SIZE];
};

static void print_perm(struct rsl *r, struct ta_buf *b)
{
    struct loc v, m, x, h;
    fresh(r, "v", v.s);
    fresh(r, "r", m.s);
    fresh(r, "x", x.s);
    fresh(r, "h", h.s);
    ta_buf_printf(b,
                  "/* One hash stage: ((34 r + 10) r) mod 289 with r = v mod 289, v in 0..577;\n"
                  " * every intermediate is an integer below 2^23, exact in float. */\n"
                  "float %s(float %s)\n{\n"
                  "    float %s = %s - 289 * floor((%s + 0.5) / 289);\n"
                  "    float %s = (34 * %s + 10) * %s;\n"
                  "    float %s = %s - 289 * floor((%s + 0.5) / 289);\n"
                  "    return %s;\n}\n\n",
                  r->hn[H_PERM], v.s, m.s, v.s, v.s, x.s, m.s, m.s, h.s, x.s, x.s, h.s);
}

static void print_fade(struct rsl *r, struct ta_buf *b)
{
    struct loc t, f;
    fresh(r, "t", t.s);
    fresh(r, "f", f.s);
    ta_buf_printf(b,
                  "float %s(float %s)\n{\n"
                  "    float %s = %s * %s * %s * (%s * (%s * 6 - 15) + 10);\n"
                  "    return %s;\n}\n\n",
                  r->hn[H_FADE], t.s, f.s, t.s, t.s, t.s, t.s, t.s, f.s);
}

static void print_lerp(struct rsl *r, struct ta_buf *b)
{
    struct loc t, a, c, o;
    fresh(r, "t", t.s);
    fresh(r, "a", a.s);
    fresh(r, "b", c.s);
    fresh(r, "l", o.s);
    ta_buf_printf(b,
                  "float %s(float %s; float %s; float %s)\n{\n"
                  "    float %s = %s + %s * (%s - %s);\n"
                  "    return %s;\n}\n\n",
                  r->hn[H_LERP], t.s, a.s, c.s, o.s, a.s, t.s, c.s, a.s, o.s);
}

static void print_cell(struct rsl *r, struct ta_buf *b)
{
    struct loc v, sm, fl, c;
    fresh(r, "v", v.s);
    fresh(r, "sm", sm.s);
    fresh(r, "fl", fl.s);
    fresh(r, "c", c.s);
    ta_buf_printf(b,
                  "/* The lattice cell of v mod 289 plus the reduced seed sm, in 0..288. */\n"
                  "float %s(float %s; float %s)\n{\n"
                  "    float %s = floor(%s);\n"
                  "    float %s = %s - 289 * floor(%s / 289);\n"
                  "    %s = %s < 0 ? %s + 289 : %s;\n"
                  "    %s = %s > 288.5 ? %s - 289 : %s;\n"
                  "    %s = %s + %s;\n"
                  "    %s = %s > 288.5 ? %s - 289 : %s;\n"
                  "    return %s;\n}\n\n",
                  r->hn[H_CELL], v.s, sm.s, fl.s, v.s, c.s, fl.s, fl.s, c.s, c.s, c.s, c.s,
                  c.s, c.s, c.s, c.s, c.s, c.s, sm.s, c.s, c.s, c.s, c.s, c.s);
}

static void print_cellw(struct rsl *r, struct ta_buf *b)
{
    struct loc v, sm, wp, fl, c, sw;
    fresh(r, "v", v.s);
    fresh(r, "sm", sm.s);
    fresh(r, "wp", wp.s);
    fresh(r, "fl", fl.s);
    fresh(r, "c", c.s);
    fresh(r, "sw", sw.s);
    ta_buf_printf(b,
                  "/* The w lattice cell of v mod wp (1..289) plus sm mod wp. */\n"
                  "float %s(float %s; float %s; float %s)\n{\n"
                  "    float %s = floor(%s);\n"
                  "    float %s = %s - %s * floor(%s / %s);\n"
                  "    float %s = %s - %s * floor(%s / %s);\n"
                  "    %s = %s < 0 ? %s + %s : %s;\n"
                  "    %s = %s > %s - 0.5 ? %s - %s : %s;\n"
                  "    %s = %s + %s;\n"
                  "    %s = %s > %s - 0.5 ? %s - %s : %s;\n"
                  "    return %s;\n}\n\n",
                  r->hn[H_CELLW], v.s, sm.s, wp.s,
                  fl.s, v.s,
                  c.s, fl.s, wp.s, fl.s, wp.s,
                  sw.s, sm.s, wp.s, sm.s, wp.s,
                  c.s, c.s, c.s, wp.s, c.s,
                  c.s, c.s, wp.s, c.s, wp.s, c.s,
                  c.s, c.s, sw.s,
                  c.s, c.s, wp.s, c.s, wp.s, c.s,
                  c.s);
}

static void print_grad3(struct rsl *r, struct ta_buf *b)
{
    struct loc h, x, y, z, h16, b0, b1, u, v, g;
    fresh(r, "h", h.s);
    fresh(r, "x", x.s);
    fresh(r, "y", y.s);
    fresh(r, "z", z.s);
    fresh(r, "hs", h16.s);
    fresh(r, "b", b0.s);
    fresh(r, "b", b1.s);
    fresh(r, "u", u.s);
    fresh(r, "v", v.s);
    fresh(r, "g", g.s);
    ta_buf_printf(b,
                  "/* Perlin's improved-noise gradient (h mod 16) dotted with (x, y, z). */\n"
                  "float %s(float %s; float %s; float %s; float %s)\n{\n"
                  "    float %s = %s - 16 * floor(%s / 16);\n"
                  "    float %s = %s - 2 * floor(%s / 2);\n"
                  "    float %s = floor(%s / 2) - 2 * floor(%s / 4);\n"
                  "    float %s = %s < 7.5 ? %s : %s;\n"
                  "    float %s = %s < 3.5 ? %s : (%s < 11.5 ? %s : (%s < 0.5 ? %s : %s));\n"
                  "    float %s = (%s < 0.5 ? %s : -%s) + (%s < 0.5 ? %s : -%s);\n"
                  "    return %s;\n}\n\n",
                  r->hn[H_GRAD3], h.s, x.s, y.s, z.s,
                  h16.s, h.s, h.s,
                  b0.s, h16.s, h16.s,
                  b1.s, h16.s, h16.s,
                  u.s, h16.s, x.s, y.s,
                  v.s, h16.s, y.s, h16.s, z.s, b0.s, x.s, z.s,
                  g.s, b0.s, u.s, u.s, b1.s, v.s, v.s,
                  g.s);
}

static void print_grad4(struct rsl *r, struct ta_buf *b)
{
    struct loc h, x, y, z, w, h32, ax, s, b0, b1, b2, a, bb, c, g;
    fresh(r, "h", h.s);
    fresh(r, "x", x.s);
    fresh(r, "y", y.s);
    fresh(r, "z", z.s);
    fresh(r, "w", w.s);
    fresh(r, "hs", h32.s);
    fresh(r, "ax", ax.s);
    fresh(r, "s", s.s);
    fresh(r, "b", b0.s);
    fresh(r, "b", b1.s);
    fresh(r, "b", b2.s);
    fresh(r, "a", a.s);
    fresh(r, "a", bb.s);
    fresh(r, "a", c.s);
    fresh(r, "g", g.s);
    ta_buf_printf(b,
                  "/* The 4-D gradient of entry h mod 32: zero on axis (h mod 32) / 8, and on\n"
                  " * the other three axes, in order, the signs of bits 0, 1, 2 (set = -). */\n"
                  "float %s(float %s; float %s; float %s; float %s; float %s)\n{\n"
                  "    float %s = %s - 32 * floor(%s / 32);\n"
                  "    float %s = floor(%s / 8);\n"
                  "    float %s = %s - 8 * %s;\n"
                  "    float %s = %s - 2 * floor(%s / 2);\n"
                  "    float %s = floor(%s / 2) - 2 * floor(%s / 4);\n"
                  "    float %s = floor(%s / 4);\n"
                  "    float %s = %s < 0.5 ? %s : %s;\n"
                  "    float %s = %s < 1.5 ? %s : %s;\n"
                  "    float %s = %s < 2.5 ? %s : %s;\n"
                  "    float %s = (%s < 0.5 ? %s : -%s) + (%s < 0.5 ? %s : -%s)"
                  " + (%s < 0.5 ? %s : -%s);\n"
                  "    return %s;\n}\n\n",
                  r->hn[H_GRAD4], h.s, x.s, y.s, z.s, w.s,
                  h32.s, h.s, h.s,
                  ax.s, h32.s,
                  s.s, h32.s, ax.s,
                  b0.s, s.s, s.s,
                  b1.s, s.s, s.s,
                  b2.s, s.s,
                  a.s, ax.s, y.s, x.s,
                  bb.s, ax.s, z.s, y.s,
                  c.s, ax.s, w.s, z.s,
                  g.s, b0.s, a.s, a.s, b1.s, bb.s, bb.s, b2.s, c.s, c.s,
                  g.s);
}

/* The shared start of both noises: coordinates, cells, fractions, fades
 * and the first two hash levels. */
struct nz {
    struct loc p, sm, x[3], X[3], f[3], g[3], u[3], a, b, aa, ab, ba, bb;
};

static void print_noise_head(struct rsl *r, struct ta_buf *b, struct nz *z)
{
    static const char *const comp[3] = { "xcomp", "ycomp", "zcomp" };
    int k;
    for (k = 0; k < 3; k++) {
        fresh(r, "c", z->x[k].s);
        ta_buf_printf(b, "    float %s = %s(%s);\n", z->x[k].s, comp[k], z->p.s);
    }
    for (k = 0; k < 3; k++) {
        fresh(r, "i", z->X[k].s);
        ta_buf_printf(b, "    float %s = %s(%s, %s);\n", z->X[k].s, r->hn[H_CELL], z->x[k].s,
                      z->sm.s);
    }
    for (k = 0; k < 3; k++) {
        fresh(r, "f", z->f[k].s);
        ta_buf_printf(b, "    float %s = %s - floor(%s);\n", z->f[k].s, z->x[k].s, z->x[k].s);
    }
    for (k = 0; k < 3; k++) {
        fresh(r, "g", z->g[k].s);
        ta_buf_printf(b, "    float %s = %s - 1;\n", z->g[k].s, z->f[k].s);
    }
    for (k = 0; k < 3; k++) {
        fresh(r, "u", z->u[k].s);
        ta_buf_printf(b, "    float %s = %s(%s);\n", z->u[k].s, r->hn[H_FADE], z->f[k].s);
    }
    fresh(r, "ha", z->a.s);
    fresh(r, "hb", z->b.s);
    fresh(r, "haa", z->aa.s);
    fresh(r, "hab", z->ab.s);
    fresh(r, "hba", z->ba.s);
    fresh(r, "hbb", z->bb.s);
    ta_buf_printf(b, "    float %s = %s(%s);\n", z->a.s, r->hn[H_PERM], z->X[0].s);
    ta_buf_printf(b, "    float %s = %s(%s + 1);\n", z->b.s, r->hn[H_PERM], z->X[0].s);
    ta_buf_printf(b, "    float %s = %s(%s + %s);\n", z->aa.s, r->hn[H_PERM], z->a.s, z->X[1].s);
    ta_buf_printf(b, "    float %s = %s(%s + %s + 1);\n", z->ab.s, r->hn[H_PERM], z->a.s,
                  z->X[1].s);
    ta_buf_printf(b, "    float %s = %s(%s + %s);\n", z->ba.s, r->hn[H_PERM], z->b.s, z->X[1].s);
    ta_buf_printf(b, "    float %s = %s(%s + %s + 1);\n", z->bb.s, r->hn[H_PERM], z->b.s,
                  z->X[1].s);
}

/* The eight corners of a cube, trilinearly blended: corner (i, j, k) reads
 * hash[i + 2 j] + zc (+1 for k) and the offsets f or g per axis; the 4-D
 * form passes its w offset `dw` as a fifth gradient argument. */
static void print_corners(struct rsl *r, struct ta_buf *b, const struct nz *z,
                          const char *const hash[4], const char *zc, const char *dw, int grad,
                          char *out)
{
    struct loc n[8], y0, y1;
    int c;
    for (c = 0; c < 8; c++) {
        int i = c & 1, j = (c >> 1) & 1, k = (c >> 2) & 1;
        fresh(r, "n", n[c].s);
        ta_buf_printf(b, "    float %s = %s(%s(%s + %s%s), %s, %s, %s", n[c].s, r->hn[grad],
                      r->hn[H_PERM], hash[i + 2 * j], zc, k ? " + 1" : "",
                      i ? z->g[0].s : z->f[0].s, j ? z->g[1].s : z->f[1].s,
                      k ? z->g[2].s : z->f[2].s);
        if (dw)
            ta_buf_printf(b, ", %s", dw);
        ta_buf_puts(b, ");\n");
    }
    fresh(r, "y", y0.s);
    fresh(r, "y", y1.s);
    ta_buf_printf(b, "    float %s = %s(%s, %s(%s, %s, %s), %s(%s, %s, %s));\n", y0.s,
                  r->hn[H_LERP], z->u[1].s, r->hn[H_LERP], z->u[0].s, n[0].s, n[1].s,
                  r->hn[H_LERP], z->u[0].s, n[2].s, n[3].s);
    ta_buf_printf(b, "    float %s = %s(%s, %s(%s, %s, %s), %s(%s, %s, %s));\n", y1.s,
                  r->hn[H_LERP], z->u[1].s, r->hn[H_LERP], z->u[0].s, n[4].s, n[5].s,
                  r->hn[H_LERP], z->u[0].s, n[6].s, n[7].s);
    fresh(r, "z", out);
    ta_buf_printf(b, "    float %s = %s(%s, %s, %s);\n", out, r->hn[H_LERP], z->u[2].s, y0.s,
                  y1.s);
}

static void print_snoise3(struct rsl *r, struct ta_buf *b)
{
    struct nz z;
    struct loc n, s;
    const char *hash[4];
    fresh(r, "p", z.p.s);
    fresh(r, "sm", z.sm.s);
    ta_buf_printf(b,
                  "/* Signed 3-D reference noise 0.96 n in [-1,1]; sm is the seed mod 289. */\n"
                  "float %s(point %s; float %s)\n{\n",
                  r->hn[H_SNOISE3], z.p.s, z.sm.s);
    print_noise_head(r, b, &z);
    /* corner (i, j): hash aa, ba, ab, bb */
    hash[0] = z.aa.s;
    hash[1] = z.ba.s;
    hash[2] = z.ab.s;
    hash[3] = z.bb.s;
    print_corners(r, b, &z, hash, z.X[2].s, NULL, H_GRAD3, n.s);
    fresh(r, "s", s.s);
    ta_buf_printf(b, "    float %s = 0.96 * %s;\n    return %s;\n}\n\n", s.s, n.s, s.s);
}

static void print_snoise4(struct rsl *r, struct ta_buf *b)
{
    struct nz z;
    struct loc w, wp, W[2], fw, gw, uw, h3[8], n[2], s;
    int k;
    fresh(r, "p", z.p.s);
    fresh(r, "w", w.s);
    fresh(r, "sm", z.sm.s);
    fresh(r, "wp", wp.s);
    ta_buf_printf(b,
                  "/* Signed 4-D reference noise 0.64 n in [-1,1]; periodic in w with the\n"
                  " * integer period wp (1..289). */\n"
                  "float %s(point %s; float %s; float %s; float %s)\n{\n",
                  r->hn[H_SNOISE4], z.p.s, w.s, z.sm.s, wp.s);
    print_noise_head(r, b, &z);
    fresh(r, "iw", W[0].s);
    fresh(r, "iw", W[1].s);
    fresh(r, "fw", fw.s);
    fresh(r, "gw", gw.s);
    fresh(r, "uw", uw.s);
    ta_buf_printf(b, "    float %s = %s(%s, %s, %s);\n", W[0].s, r->hn[H_CELLW], w.s, z.sm.s,
                  wp.s);
    ta_buf_printf(b, "    float %s = %s + 1 > %s - 0.5 ? 0 : %s + 1;\n", W[1].s, W[0].s, wp.s,
                  W[0].s);
    ta_buf_printf(b, "    float %s = %s - floor(%s);\n", fw.s, w.s, w.s);
    ta_buf_printf(b, "    float %s = %s - 1;\n", gw.s, fw.s);
    ta_buf_printf(b, "    float %s = %s(%s);\n", uw.s, r->hn[H_FADE], fw.s);
    /* third level: aaa aba baa bba (z) and aab abb bab bbb (z + 1), stored
     * as h3[i + 2 j + 4 k] for corner (i, j, k) */
    for (k = 0; k < 8; k++) {
        static const char *const stem[8] = { "haaa", "hbaa", "haba", "hbba",
                                             "haab", "hbab", "habb", "hbbb" };
        const char *src[4] = { z.aa.s, z.ba.s, z.ab.s, z.bb.s };
        fresh(r, stem[k], h3[k].s);
        ta_buf_printf(b, "    float %s = %s(%s + %s%s);\n", h3[k].s, r->hn[H_PERM], src[k & 3],
                      z.X[2].s, k >= 4 ? " + 1" : "");
    }
    for (k = 0; k < 2; k++) {
        struct loc c[8], y0, y1;
        int q;
        for (q = 0; q < 8; q++) {
            int i = q & 1, j = (q >> 1) & 1, l = (q >> 2) & 1;
            fresh(r, "n", c[q].s);
            ta_buf_printf(b, "    float %s = %s(%s(%s + %s), %s, %s, %s, %s);\n", c[q].s,
                          r->hn[H_GRAD4], r->hn[H_PERM], h3[q].s, W[k].s,
                          i ? z.g[0].s : z.f[0].s, j ? z.g[1].s : z.f[1].s,
                          l ? z.g[2].s : z.f[2].s, k ? gw.s : fw.s);
        }
        fresh(r, "y", y0.s);
        fresh(r, "y", y1.s);
        ta_buf_printf(b, "    float %s = %s(%s, %s(%s, %s, %s), %s(%s, %s, %s));\n", y0.s,
                      r->hn[H_LERP], z.u[1].s, r->hn[H_LERP], z.u[0].s, c[0].s, c[1].s,
                      r->hn[H_LERP], z.u[0].s, c[2].s, c[3].s);
        ta_buf_printf(b, "    float %s = %s(%s, %s(%s, %s, %s), %s(%s, %s, %s));\n", y1.s,
                      r->hn[H_LERP], z.u[1].s, r->hn[H_LERP], z.u[0].s, c[4].s, c[5].s,
                      r->hn[H_LERP], z.u[0].s, c[6].s, c[7].s);
        fresh(r, "r", n[k].s);
        ta_buf_printf(b, "    float %s = %s(%s, %s, %s);\n", n[k].s, r->hn[H_LERP], z.u[2].s,
                      y0.s, y1.s);
    }
    fresh(r, "s", s.s);
    ta_buf_printf(b, "    float %s = 0.64 * %s(%s, %s, %s);\n    return %s;\n}\n\n", s.s,
                  r->hn[H_LERP], uw.s, n[0].s, n[1].s, s.s);
}

/* Fractal sums. kind: 0 exact 3-D, 1 exact 4-D, 2 native 3-D, 3 native
 * 4-D, 4 native 4-D periodic in w. */
static void print_fractal(struct rsl *r, struct ta_buf *b, int h, int kind)
{
    struct loc p, w, oct, lac, gain, sm0, wp, turb, full, fr, nb, f, a, sum, sm, k, wk, s;
    int four = kind == 1 || kind == 3 || kind == 4;
    fresh(r, "p", p.s);
    if (four)
        fresh(r, "w", w.s);
    fresh(r, "oct", oct.s);
    fresh(r, "lac", lac.s);
    fresh(r, "gain", gain.s);
    if (kind < 2)
        fresh(r, "sm", sm0.s);
    if (kind == 1 || kind == 4)
        fresh(r, "wp", wp.s);
    fresh(r, "turb", turb.s);
    ta_buf_printf(b,
                  "/* %s fractal sum: octave k at p * lac^k%s, weight gain^k (|noise| when\n"
                  " * turb > 0.5); a fractional octave count weights one more octave. */\n"
                  "float %s(point %s; ",
                  kind < 2 ? "Reference" : "Native", kind < 2 ? " with seed + k" : "",
                  r->hn[h], p.s);
    if (four)
        ta_buf_printf(b, "float %s; ", w.s);
    ta_buf_printf(b, "float %s; float %s; float %s; ", oct.s, lac.s, gain.s);
    if (kind < 2)
        ta_buf_printf(b, "float %s; ", sm0.s);
    if (kind == 1 || kind == 4)
        ta_buf_printf(b, "float %s; ", wp.s);
    ta_buf_printf(b, "float %s)\n{\n", turb.s);
    fresh(r, "full", full.s);
    fresh(r, "fr", fr.s);
    fresh(r, "nb", nb.s);
    fresh(r, "f", f.s);
    fresh(r, "a", a.s);
    fresh(r, "sum", sum.s);
    if (kind < 2)
        fresh(r, "sm", sm.s);
    fresh(r, "k", k.s);
    fresh(r, "wk", wk.s);
    fresh(r, "s", s.s);
    ta_buf_printf(b, "    float %s = floor(%s);\n", full.s, oct.s);
    ta_buf_printf(b, "    float %s = %s - %s;\n", fr.s, oct.s, full.s);
    ta_buf_printf(b, "    float %s = %s > 0 ? %s + 1 : %s;\n", nb.s, fr.s, full.s, full.s);
    ta_buf_printf(b, "    float %s = 1;\n    float %s = 1;\n    float %s = 0;\n", f.s, a.s,
                  sum.s);
    if (kind < 2)
        ta_buf_printf(b, "    float %s = %s;\n", sm.s, sm0.s);
    ta_buf_printf(b, "    float %s;\n    float %s;\n    float %s;\n", k.s, wk.s, s.s);
    ta_buf_printf(b, "    for (%s = 0; %s < %s; %s = %s + 1) {\n", k.s, k.s, nb.s, k.s, k.s);
    ta_buf_printf(b, "        %s = %s < %s ? %s : %s * %s;\n", wk.s, k.s, full.s, a.s, fr.s,
                  a.s);
    switch (kind) {
    case 0:
        ta_buf_printf(b, "        %s = %s(%s * %s, %s);\n", s.s, r->hn[H_SNOISE3], p.s, f.s,
                      sm.s);
        break;
    case 1:
        ta_buf_printf(b, "        %s = %s(%s * %s, %s * %s, %s, %s);\n", s.s, r->hn[H_SNOISE4],
                      p.s, f.s, w.s, f.s, sm.s, wp.s);
        break;
    case 2:
        ta_buf_printf(b, "        %s = 2 * (float noise(%s * %s)) - 1;\n", s.s, p.s, f.s);
        break;
    case 3:
        ta_buf_printf(b, "        %s = 2 * (float noise(%s * %s, %s * %s)) - 1;\n", s.s, p.s,
                      f.s, w.s, f.s);
        break;
    default:
        ta_buf_printf(b,
                      "        %s = 2 * (float pnoise(%s * %s, %s * %s, point(%d, %d, %d), %s))"
                      " - 1;\n",
                      s.s, p.s, f.s, w.s, f.s, NATIVE_PPERIOD, NATIVE_PPERIOD, NATIVE_PPERIOD,
                      wp.s);
        break;
    }
    ta_buf_printf(b, "        %s = %s + %s * (%s > 0.5 ? abs(%s) : %s);\n", sum.s, sum.s, wk.s,
                  turb.s, s.s, s.s);
    ta_buf_printf(b, "        %s = %s * %s;\n        %s = %s * %s;\n", f.s, f.s, lac.s, a.s, a.s,
                  gain.s);
    if (kind < 2) {
        ta_buf_printf(b, "        %s = %s + 1;\n", sm.s, sm.s);
        ta_buf_printf(b, "        %s = %s > 288.5 ? %s - 289 : %s;\n", sm.s, sm.s, sm.s, sm.s);
    }
    ta_buf_printf(b, "    }\n    return %s;\n}\n\n", sum.s);
}

static void print_helpers(struct rsl *r, struct ta_buf *b)
{
    int h;
    for (h = 0; h < H_COUNT; h++)
        if (r->need & (1u << h))
            fresh(r, helper_stem[h], r->hn[h]);
    for (h = 0; h < H_COUNT; h++) {
        if (!(r->need & (1u << h)))
            continue;
        switch (h) {
        case H_PERM: print_perm(r, b); break;
        case H_FADE: print_fade(r, b); break;
        case H_LERP: print_lerp(r, b); break;
        case H_CELL: print_cell(r, b); break;
        case H_CELLW: print_cellw(r, b); break;
        case H_GRAD3: print_grad3(r, b); break;
        case H_GRAD4: print_grad4(r, b); break;
        case H_SNOISE3: print_snoise3(r, b); break;
        case H_SNOISE4: print_snoise4(r, b); break;
        case H_FRAC3: print_fractal(r, b, h, 0); break;
        case H_FRAC4: print_fractal(r, b, h, 1); break;
        case H_NFRAC3: print_fractal(r, b, h, 2); break;
        case H_NFRAC4: print_fractal(r, b, h, 3); break;
        default: print_fractal(r, b, h, 4); break;
        }
    }
}

/* ------------------------------------------------------------------ */
/* The body. */

/* An argument reference: always an atom. */
static void ref(struct rsl *r, struct ta_buf *b, uint32_t a)
{
    const struct ta_node *n = &r->p->ir.nodes[a];
    switch (n->op) {
    case TA_OP_CONST:
        lit(b, n->imm[0]);
        break;
    case TA_OP_CONSTV:
        ta_buf_puts(b, "point(");
        lit(b, n->imm[0]);
        ta_buf_puts(b, ", ");
        lit(b, n->imm[1]);
        ta_buf_puts(b, ", ");
        lit(b, n->imm[2]);
        ta_buf_puts(b, ")");
        break;
    case TA_OP_P:
        ta_buf_puts(b, r->pname);
        break;
    case TA_OP_NTIME:
        ta_buf_puts(b, "ntime");
        break;
    case TA_OP_PARAM:
        ta_buf_puts(b, r->param[n->i0]);
        break;
    default:
        ta_buf_puts(b, r->name[a]);
        break;
    }
}

/* Prints fmt with %0..%9 replaced by argument references (and %% by %). */
static void fmt_args(struct rsl *r, struct ta_buf *b, const uint32_t *args, const char *fmt)
{
    const char *s;
    for (s = fmt; *s; s++) {
        if (*s == '%' && s[1] >= '0' && s[1] <= '9') {
            ref(r, b, args[s[1] - '0']);
            s++;
        } else {
            char c[2] = { *s, 0 };
            ta_buf_puts(b, c);
        }
    }
}

/* Whether a node's expression is a plain built-in computation that RSL
 * keeps uniform for uniform operands (helper calls, noise and splines are
 * declared varying: a value computed inside a function is varying). */
static int op_can_be_uniform(int op)
{
    switch (op) {
    case TA_OP_NOISE3: case TA_OP_SNOISE3: case TA_OP_NOISE4: case TA_OP_VNOISE3:
    case TA_OP_FBM: case TA_OP_TURB: case TA_OP_FBM4: case TA_OP_TURB4:
    case TA_OP_SPLINE: case TA_OP_SPLINEV:
        return 0;
    default:
        return 1;
    }
}

static int is_leaf(int op)
{
    return op == TA_OP_CONST || op == TA_OP_CONSTV || op == TA_OP_P || op == TA_OP_NTIME ||
           op == TA_OP_PARAM;
}

/* point + seed offset (native mode), as an atom. */
static void native_point(struct rsl *r, struct ta_buf *b, uint32_t a, int sm)
{
    int k;
    if (!sm) {
        ref(r, b, a);
        return;
    }
    ta_buf_puts(b, "(");
    ref(r, b, a);
    ta_buf_puts(b, " + point(");
    for (k = 0; k < 3; k++) {
        if (k)
            ta_buf_puts(b, ", ");
        ta_buf_num(b, sm * seed_offset[k]);
    }
    ta_buf_puts(b, "))");
}

/* One spline term m * k (sign folded into the joiner). */
static void spline_term(struct ta_buf *b, double m, const char *k, int first)
{
    double am = m < 0 ? -m : m;
    if (first)
        ta_buf_puts(b, m < 0 ? "-" : "");
    else
        ta_buf_puts(b, m < 0 ? " - " : " + ");
    if (am != 1) {
        ta_buf_num(b, am);
        ta_buf_puts(b, " * ");
    }
    ta_buf_puts(b, k);
}

/* A spline written out (bspline, bezier, hermite): the value clamped to
 * [0,1], the segment chosen by relations, the four coefficients in the
 * order of lib/spline.c, Horner in t. */
static void print_own_spline(struct rsl *r, struct ta_buf *b, uint32_t i, const char *type)
{
    const struct ta_node *n = &r->p->ir.nodes[i];
    const uint32_t *args = ta_ir_args(&r->p->ir, n);
    size_t nk = n->nargs - 1, nseg, seg, j, q;
    double m[16];
    int step;
    struct loc v, u, s, t, k[4], c[4];
    ta_spline_basis_matrix((enum ta_spline_basis)n->i0, m, &step);
    nseg = (nk - 4) / (size_t)step + 1;
    fresh(r, "sv", v.s);
    fresh(r, "su", u.s);
    fresh(r, "ss", s.s);
    fresh(r, "st", t.s);
    ta_buf_printf(b, "    /* %s spline over %zu knots */\n    float %s = clamp(",
                  ta_spline_basis_name((enum ta_spline_basis)n->i0), nk, v.s);
    ref(r, b, args[0]);
    ta_buf_printf(b, ", 0, 1);\n    float %s = %zu * %s;\n", u.s, nseg, v.s);
    ta_buf_printf(b, "    float %s = min(floor(%s), %zu);\n", s.s, u.s, nseg - 1);
    ta_buf_printf(b, "    float %s = %s - %s;\n", t.s, u.s, s.s);
    for (q = 0; q < 4; q++) {
        fresh(r, "sk", k[q].s);
        ta_buf_printf(b, "    %s %s = ", type, k[q].s);
        ref(r, b, args[1 + q]);
        ta_buf_puts(b, ";\n");
    }
    for (seg = 1; seg < nseg; seg++) {
        ta_buf_printf(b, "    if (%s > %zu - 0.5) {\n", s.s, seg);
        for (q = 0; q < 4; q++) {
            ta_buf_printf(b, "        %s = ", k[q].s);
            ref(r, b, args[1 + seg * (size_t)step + q]);
            ta_buf_puts(b, ";\n");
        }
        ta_buf_puts(b, "    }\n");
    }
    for (j = 0; j < 4; j++) {
        int first = 1;
        fresh(r, "sc", c[j].s);
        ta_buf_printf(b, "    %s %s = ", type, c[j].s);
        for (q = 0; q < 4; q++) {
            if (m[4 * j + q] == 0)
                continue;
            spline_term(b, m[4 * j + q], k[q].s, first);
            first = 0;
        }
        if (first)
            ta_buf_puts(b, "0");
        ta_buf_puts(b, ";\n");
    }
    ta_buf_printf(b, "    %s %s = ((%s * %s + %s) * %s + %s) * %s + %s;\n", type, r->name[i],
                  c[0].s, t.s, c[1].s, t.s, c[2].s, t.s, c[3].s);
}

static void print_node(struct rsl *r, struct ta_buf *b, uint32_t i)
{
    const struct ta_node *n = &r->p->ir.nodes[i];
    const uint32_t *a = ta_ir_args(&r->p->ir, n);
    const char *type = n->type == TA_T_V ? "point" : "float";
    const char *cls = r->udecl[i] ? "uniform " : "";
    int k;
    if (n->op == TA_OP_SPLINE || n->op == TA_OP_SPLINEV) {
        enum ta_spline_basis bs = (enum ta_spline_basis)n->i0;
        if (bs != TA_SPLINE_CATMULL_ROM && bs != TA_SPLINE_LINEAR) {
            print_own_spline(r, b, i, type);
            return;
        }
    }
    ta_buf_printf(b, "    %s%s %s = ", cls, type, r->name[i]);
    switch ((enum ta_op)n->op) {
    case TA_OP_ADD: fmt_args(r, b, a, "%0 + %1"); break;
    case TA_OP_SUB: fmt_args(r, b, a, "%0 - %1"); break;
    case TA_OP_MUL: fmt_args(r, b, a, "%0 * %1"); break;
    case TA_OP_DIV: fmt_args(r, b, a, "%0 / %1"); break;
    case TA_OP_NEG: fmt_args(r, b, a, "-%0"); break;
    case TA_OP_MIN: fmt_args(r, b, a, "min(%0, %1)"); break;
    case TA_OP_MAX: fmt_args(r, b, a, "max(%0, %1)"); break;
    case TA_OP_ABS: fmt_args(r, b, a, "abs(%0)"); break;
    case TA_OP_FLOOR: fmt_args(r, b, a, "floor(%0)"); break;
    case TA_OP_MOD: fmt_args(r, b, a, "%0 - %1 * floor(%0 / %1)"); break;
    case TA_OP_SQRT: fmt_args(r, b, a, "sqrt(%0)"); break;
    case TA_OP_POW: fmt_args(r, b, a, "pow(%0, %1)"); break;
    case TA_OP_EXP: fmt_args(r, b, a, "exp(%0)"); break;
    case TA_OP_SIN: fmt_args(r, b, a, "sin(%0)"); break;
    case TA_OP_COS: fmt_args(r, b, a, "cos(%0)"); break;
    case TA_OP_ATAN2: fmt_args(r, b, a, "atan(%0, %1)"); break;
    /* min(max(a, lo), hi) as the reference (aqsis's clamp() gives lo when lo > hi) */
    case TA_OP_CLAMP: fmt_args(r, b, a, "min(max(%0, %1), %2)"); break;
    case TA_OP_MIX: fmt_args(r, b, a, "%0 * (1 - %2) + %1 * %2"); break;
    case TA_OP_STEP: fmt_args(r, b, a, "step(%0, %1)"); break;
    case TA_OP_SMOOTHSTEP: fmt_args(r, b, a, "smoothstep(%0, %1, %2)"); break;
    case TA_OP_SELLT: fmt_args(r, b, a, "%0 < %1 ? %2 : %3"); break;
    case TA_OP_VEC: fmt_args(r, b, a, "point(%0, %1, %2)"); break;
    case TA_OP_VX: fmt_args(r, b, a, "xcomp(%0)"); break;
    case TA_OP_VY: fmt_args(r, b, a, "ycomp(%0)"); break;
    case TA_OP_VZ: fmt_args(r, b, a, "zcomp(%0)"); break;
    case TA_OP_VADD: fmt_args(r, b, a, "%0 + %1"); break;
    case TA_OP_VSUB: fmt_args(r, b, a, "%0 - %1"); break;
    case TA_OP_VMUL:
        fmt_args(r, b, a,
                 "point(xcomp(%0) * xcomp(%1), ycomp(%0) * ycomp(%1), zcomp(%0) * zcomp(%1))");
        break;
    case TA_OP_VSCALE: fmt_args(r, b, a, "%0 * %1"); break;
    case TA_OP_VMIX: fmt_args(r, b, a, "%0 * (1 - %2) + %1 * %2"); break;
    case TA_OP_VCLAMP:
        fmt_args(r, b, a,
                 "point(min(max(xcomp(%0), %1), %2), min(max(ycomp(%0), %1), %2), "
                 "min(max(zcomp(%0), %1), %2))");
        break;
    case TA_OP_DOT:
        fmt_args(r, b, a, "xcomp(%0) * xcomp(%1) + ycomp(%0) * ycomp(%1) + zcomp(%0) * zcomp(%1)");
        break;
    case TA_OP_LENGTH:
        fmt_args(r, b, a, "sqrt(xcomp(%0) * xcomp(%0) + ycomp(%0) * ycomp(%0) + "
                          "zcomp(%0) * zcomp(%0))");
        break;
    case TA_OP_NOISE3:
        if (r->native) {
            ta_buf_puts(b, "float noise(");
            native_point(r, b, a[0], seedm(n->i0));
            ta_buf_puts(b, ")");
        } else {
            ta_buf_printf(b, "0.5 + 0.5 * %s(", r->hn[H_SNOISE3]);
            ref(r, b, a[0]);
            ta_buf_printf(b, ", %d)", seedm(n->i0));
        }
        break;
    case TA_OP_SNOISE3:
        if (r->native) {
            ta_buf_puts(b, "2 * (float noise(");
            native_point(r, b, a[0], seedm(n->i0));
            ta_buf_puts(b, ")) - 1");
        } else {
            ta_buf_printf(b, "%s(", r->hn[H_SNOISE3]);
            ref(r, b, a[0]);
            ta_buf_printf(b, ", %d)", seedm(n->i0));
        }
        break;
    case TA_OP_NOISE4:
        if (r->native) {
            int wp = wperiod(n->i1);
            ta_buf_puts(b, wp < 289 ? "float pnoise(" : "float noise(");
            native_point(r, b, a[0], seedm(n->i0));
            ta_buf_puts(b, ", ");
            ref(r, b, a[1]);
            if (wp < 289)
                ta_buf_printf(b, ", point(%d, %d, %d), %d", NATIVE_PPERIOD, NATIVE_PPERIOD,
                              NATIVE_PPERIOD, wp);
            ta_buf_puts(b, ")");
        } else {
            ta_buf_printf(b, "0.5 + 0.5 * %s(", r->hn[H_SNOISE4]);
            ref(r, b, a[0]);
            ta_buf_puts(b, ", ");
            ref(r, b, a[1]);
            ta_buf_printf(b, ", %d, %d)", seedm(n->i0), wperiod(n->i1));
        }
        break;
    case TA_OP_VNOISE3:
        if (r->native) {
            ta_buf_puts(b, "point noise(");
            native_point(r, b, a[0], seedm(n->i0));
            ta_buf_puts(b, ")");
        } else {
            static const int off[3] = { 0, 101, 203 };
            ta_buf_puts(b, "point(");
            for (k = 0; k < 3; k++) {
                ta_buf_printf(b, "%s0.5 + 0.5 * %s(", k ? ", " : "", r->hn[H_SNOISE3]);
                ref(r, b, a[0]);
                ta_buf_printf(b, ", %d)", seedm_plus(n->i0, off[k]));
            }
            ta_buf_puts(b, ")");
        }
        break;
    case TA_OP_FBM:
    case TA_OP_TURB: {
        int turb = n->op == TA_OP_TURB;
        if (r->native) {
            ta_buf_printf(b, "%s(", r->hn[H_NFRAC3]);
            native_point(r, b, a[0], seedm(n->i0));
            fmt_args(r, b, a, ", %1, %2, %3");
            ta_buf_printf(b, ", %d)", turb);
        } else {
            ta_buf_printf(b, "%s(", r->hn[H_FRAC3]);
            fmt_args(r, b, a, "%0, %1, %2, %3");
            ta_buf_printf(b, ", %d, %d)", seedm(n->i0), turb);
        }
        break;
    }
    case TA_OP_FBM4:
    case TA_OP_TURB4: {
        int turb = n->op == TA_OP_TURB4, wp = wperiod(n->i1);
        if (r->native) {
            ta_buf_printf(b, "%s(", r->hn[wp < 289 ? H_NFRAC4P : H_NFRAC4]);
            native_point(r, b, a[0], seedm(n->i0));
            fmt_args(r, b, a, ", %1, %2, %3, %4");
            if (wp < 289)
                ta_buf_printf(b, ", %d", wp);
            ta_buf_printf(b, ", %d)", turb);
        } else {
            ta_buf_printf(b, "%s(", r->hn[H_FRAC4]);
            fmt_args(r, b, a, "%0, %1, %2, %3, %4");
            ta_buf_printf(b, ", %d, %d, %d)", seedm(n->i0), wp, turb);
        }
        break;
    }
    case TA_OP_SPLINE:
    case TA_OP_SPLINEV: {
        uint32_t q;
        ta_buf_printf(b, "spline(\"%s\", ", ta_spline_basis_name((enum ta_spline_basis)n->i0));
        for (q = 0; q < n->nargs; q++) {
            if (q)
                ta_buf_puts(b, ", ");
            ref(r, b, a[q]);
        }
        ta_buf_puts(b, ")");
        break;
    }
    default:
        /* leaves are never printed as statements */
        ta_buf_puts(b, "0");
        break;
    }
    ta_buf_puts(b, ";\n");
}

/* Marks the nodes that reach the wanted roots and decides the class of
 * each declaration. */
static int prepare(struct rsl *r, int want_color, int want_value, struct ta_error *err)
{
    const struct ta_ir *ir = &r->p->ir;
    size_t nn = ir->nnodes, i;
    r->live = calloc(nn, 1);
    r->udecl = calloc(nn, 1);
    r->name = calloc(nn, sizeof(*r->name));
    if (!r->live || !r->udecl || !r->name)
        return ta_fail(err, &r->p->log, TA_ERR_NOMEM, "out of memory");
    if (want_color && r->p->out_color < nn)
        r->live[r->p->out_color] = 1;
    if (want_value && r->p->out_value < nn)
        r->live[r->p->out_value] = 1;
    for (i = nn; i-- > 1;) {
        const struct ta_node *n = &ir->nodes[i];
        uint32_t k;
        if (!r->live[i])
            continue;
        for (k = 0; k < n->nargs; k++)
            r->live[ta_ir_args(ir, n)[k]] = 1;
    }
    for (i = 1; i < nn; i++) {
        const struct ta_node *n = &ir->nodes[i];
        uint32_t k;
        int u = n->uniform && op_can_be_uniform(n->op);
        if (!r->live[i])
            continue;
        if (n->op == TA_OP_CONST && !ta_isfinite(n->imm[0]))
            return ta_fail(err, &r->p->log, TA_ERR_INVAL,
                           "the program has a non-finite constant (node %zu)", i);
        if (n->op == TA_OP_CONSTV &&
            (!ta_isfinite(n->imm[0]) || !ta_isfinite(n->imm[1]) || !ta_isfinite(n->imm[2])))
            return ta_fail(err, &r->p->log, TA_ERR_INVAL,
                           "the program has a non-finite constant (node %zu)", i);
        if (n->op == TA_OP_PARAM && (n->i0 < 0 || (size_t)n->i0 >= r->p->nparams))
            return ta_fail(err, &r->p->log, TA_ERR_INVAL,
                           "the program reads parameter %d of %zu", (int)n->i0, r->p->nparams);
        if ((n->op == TA_OP_SPLINE || n->op == TA_OP_SPLINEV) &&
            ta_spline_check((enum ta_spline_basis)n->i0, n->nargs - 1, NULL) < 0)
            return ta_fail(err, &r->p->log, TA_ERR_INVAL,
                           "the program has an invalid spline (node %zu)", i);
        for (k = 0; k < n->nargs && u; k++) {
            uint32_t a = ta_ir_args(ir, n)[k];
            if (!is_leaf(ir->nodes[a].op) && !r->udecl[a])
                u = 0;
            if (ir->nodes[a].op == TA_OP_P)
                u = 0;
        }
        r->udecl[i] = (unsigned char)(u && !is_leaf(n->op));
    }
    return 0;
}

static void name_nodes(struct rsl *r)
{
    const struct ta_ir *ir = &r->p->ir;
    size_t i;
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *n = &ir->nodes[i];
        char stem[16];
        const char *s = ta_opinfo[n->op].name;
        size_t j = 0;
        if (!r->live[i] || is_leaf(n->op))
            continue;
        for (; *s && j + 1 < sizeof(stem); s++)
            if ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z'))
                stem[j++] = *s;
        stem[j] = 0;
        fresh(r, j ? stem : "t", r->name[i]);
    }
}

static void print_body(struct rsl *r, struct ta_buf *b)
{
    const struct ta_ir *ir = &r->p->ir;
    size_t i;
    for (i = 1; i < ir->nnodes; i++)
        if (r->live[i] && !is_leaf(ir->nodes[i].op))
            print_node(r, b, (uint32_t)i);
}

/* A parameter's original name for a comment: only safe characters. */
static void comment_text(struct ta_buf *b, const char *s)
{
    char tmp[64];
    size_t j = 0;
    for (; *s && j + 1 < sizeof(tmp); s++) {
        char c = *s;
        int ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                 c == '_' || c == '.' || c == '-' || c == ' ';
        tmp[j++] = ok ? c : '?';
    }
    tmp[j] = 0;
    ta_buf_puts(b, tmp);
}

static void print_color_out(struct rsl *r, struct ta_buf *b, const char *name)
{
    ta_buf_printf(b, "    color %s = color(xcomp(", name);
    ref(r, b, r->p->out_color);
    ta_buf_puts(b, "), ycomp(");
    ref(r, b, r->p->out_color);
    ta_buf_puts(b, "), zcomp(");
    ref(r, b, r->p->out_color);
    ta_buf_puts(b, "));\n");
}

static void print_value_out(struct rsl *r, struct ta_buf *b, const char *name)
{
    ta_buf_printf(b, "    float %s = ", name);
    ref(r, b, r->p->out_value);
    ta_buf_puts(b, ";\n");
}

static void print_params(struct rsl *r, struct ta_buf *b)
{
    size_t i;
    for (i = 0; i < r->p->nparams; i++) {
        ta_buf_printf(b, ";\n    float %s = ", r->param[i]);
        ta_buf_num(b, r->p->params[i].def);
        ta_buf_puts(b, " /* ");
        comment_text(b, r->p->params[i].name);
        ta_buf_puts(b, " */");
    }
}

static void print_header(struct rsl *r, struct ta_buf *b, const char *what)
{
    ta_buf_printf(b,
                  "/* texanim %s (%s): generated, do not edit.\n"
                  " * ntime is the normalised time in [0,1]; IR vectors are points. */\n\n",
                  what,
                  r->native ? "native mode: the renderer's noise" : "exact mode: the reference noise");
}

static int emit_shader(struct rsl *r, struct ta_buf *out, int part)
{
    const char *prefix = r->names->prefix;
    size_t i;
    char nm[NAME_SIZE];
    int snippet = part == TA_PART_MAIN && r->snippet;
    snprintf(r->pname, sizeof(r->pname), "%s_P", prefix);
    for (i = 0; i < r->p->nparams; i++)
        fresh(r, "param", r->param[i]);
    scan_needs(r);
    if (snippet) {
        ta_buf_printf(out,
                      "/* texanim snippet %s (%s): generated, do not edit.\n"
                      " * 1. Paste the helper functions below at file scope, before your shader.\n"
                      " * 2. Paste the block between the BEGIN and END lines into the shader\n"
                      " *    body, where these are defined:\n"
                      " *      point %s   the texture-space point, e.g. transform(\"shader\", P)\n"
                      " *      float ntime  the normalised time in [0,1] (a uniform shader parameter)\n"
                      " *    The block declares float %s_value (the texture value) and\n"
                      " *    color %s_color (its colour), and only names starting with %s_. */\n\n",
                      prefix,
                      r->native ? "native mode: the renderer's noise" : "exact mode: the reference noise",
                      r->pname, prefix, prefix, prefix);
    } else {
        print_header(r, out,
                     part == TA_PART_MAIN ? "surface shader" : "displacement shader");
    }
    print_helpers(r, out);
    name_nodes(r);
    if (snippet) {
        ta_buf_printf(out, "/* ---- BEGIN %s block ---- */\n", prefix);
        for (i = 0; i < r->p->nparams; i++) {
            ta_buf_printf(out, "    uniform float %s = ", r->param[i]);
            ta_buf_num(out, r->p->params[i].def);
            ta_buf_puts(out, "; /* ");
            comment_text(out, r->p->params[i].name);
            ta_buf_puts(out, " */\n");
        }
        print_body(r, out);
        snprintf(nm, sizeof(nm), "%s_value", prefix);
        print_value_out(r, out, nm);
        snprintf(nm, sizeof(nm), "%s_color", prefix);
        print_color_out(r, out, nm);
        ta_buf_printf(out, "/* ---- END %s block ---- */\n", prefix);
        return 0;
    }
    if (part == TA_PART_MAIN) {
        ta_buf_printf(out, "surface %s_surface(\n    float ntime = 0", prefix);
        print_params(r, out);
        if (r->lit)
            ta_buf_puts(out, ";\n    float Ka = 1;\n    float Kd = 0.5;\n    float Ks = 0.5;\n"
                             "    float roughness = 0.1;\n    color specularcolor = 1");
        ta_buf_printf(out, ")\n{\n    point %s = transform(\"shader\", P);\n", r->pname);
        print_body(r, out);
        snprintf(nm, sizeof(nm), "%s_color", prefix);
        print_color_out(r, out, nm);
        if (r->lit) {
            char nf[NAME_SIZE];
            fresh(r, "Nf", nf);
            ta_buf_printf(out,
                          "    normal %s = faceforward(normalize(N), I);\n"
                          "    Oi = Os;\n"
                          "    Ci = Os * (%s * (Ka * ambient() + Kd * diffuse(%s))\n"
                          "               + specularcolor * Ks * specular(%s, -normalize(I), "
                          "roughness));\n",
                          nf, nm, nf, nf);
        } else {
            ta_buf_printf(out, "    Oi = Os;\n    Ci = Os * %s;\n", nm);
        }
        ta_buf_puts(out, "}\n");
    } else {
        ta_buf_printf(out, "displacement %s_displace(\n    float ntime = 0;\n    float Km = 0.1",
                      prefix);
        print_params(r, out);
        ta_buf_printf(out, ")\n{\n    point %s = transform(\"shader\", P);\n", r->pname);
        print_body(r, out);
        snprintf(nm, sizeof(nm), "%s_value", prefix);
        print_value_out(r, out, nm);
        ta_buf_printf(out,
                      "    P = P + Km * (%s - 0.5) * normalize(N);\n"
                      "    N = calculatenormal(P);\n}\n",
                      nm);
    }
    return 0;
}

/* ------------------------------------------------------------------ */
/* The view shader: the texture at the reference camera's hit, lit and
 * backed as the reference renderer does (backends/rsl_view.c); the body
 * is the surface shader's. */

static int emit_view(struct rsl *r, struct ta_buf *out, struct ta_error *err)
{
    const char *prefix = r->names->prefix;
    struct ta_rsl_view view;
    char nm[NAME_SIZE];
    size_t i;
    int res;
    snprintf(r->pname, sizeof(r->pname), "%s_P", prefix);
    for (i = 0; i < r->p->nparams; i++)
        fresh(r, "param", r->param[i]);
    scan_needs(r);
    print_header(r, out, "view shader");
    print_helpers(r, out);
    name_nodes(r);
    ta_buf_printf(out, "surface %s_view(\n    float ntime = 0", prefix);
    print_params(r, out);
    ta_buf_puts(out, ")\n{\n");
    res = ta_rsl_view_begin(out, r->p, r->names, r->pname, &view, err);
    if (res < 0)
        return res;
    print_body(r, out);
    snprintf(nm, sizeof(nm), "%s_color", prefix);
    print_color_out(r, out, nm);
    ta_rsl_view_end(out, r->p, &view, nm);
    ta_buf_puts(out, "}\n");
    return 0;
}

/* ------------------------------------------------------------------ */

static int emit_rsl(const struct ta_emit_req *rq, struct ta_buf *out)
{
    const struct ta_prog *p = rq->p;
    struct ta_error *err = rq->err;
    struct rsl r;
    int res;
    memset(&r, 0, sizeof(r));
    r.p = p;
    r.ep = rq->ep;
    r.names = rq->names;
    r.native = rq->native;
    r.lit = ta_emit_has(&ta_emitter_rsl, rq, "lit");
    r.snippet = rq->part == TA_PART_SNIPPET;
    if (p->nparams > TA_MAX_PARAMS)
        return ta_fail(err, &p->log, TA_ERR_INVAL, "too many program parameters");
    switch (rq->part) {
    case TA_PART_MAIN:
    case TA_PART_SNIPPET:
        res = prepare(&r, 1, r.snippet, err);
        if (res == 0)
            res = emit_shader(&r, out, TA_PART_MAIN);
        break;
    case TA_PART_DISPLACEMENT:
        res = prepare(&r, 0, 1, err);
        if (res == 0)
            res = emit_shader(&r, out, TA_PART_DISPLACEMENT);
        break;
    case TA_PART_VIEW:
        res = prepare(&r, 1, 0, err);
        if (res == 0)
            res = emit_view(&r, out, err);
        break;
    default:
        res = ta_rsl_view_rib(out, p, r.ep, r.names->prefix, err);
        break;
    }
    free(r.live);
    free(r.udecl);
    free(r.name);
    return res;
}

/* The aqsis lexer's keywords, the predefined variables and the built-in
 * functions a generated name could meet. */
static const char *const rsl_reserved[] = {
    /* keywords (aqsis scanner.ll) */
    "break", "continue", "else", "float", "point", "vector", "normal", "string", "void",
    "matrix", "color", "for", "if", "return", "while", "uniform", "varying", "output",
    "extern", "atmosphere", "surface", "volume", "displacement", "imager", "attribute",
    "option", "rendererinfo", "incident", "opposite", "transformation", "light",
    "lightsource", "illuminate", "illuminance", "solar", "gather", "texture", "environment",
    "bump", "shadow", "occlusion", "textureinfo", "rayinfo",
    /* predefined variables */
    "Cs", "Os", "P", "dPdu", "dPdv", "N", "Ng", "u", "v", "du", "dv", "s", "t", "L", "Cl",
    "Ol", "E", "I", "ncomps", "time", "dtime", "dPdtime", "Ci", "Oi", "PI", "Ps", "alpha",
    /* built-in functions */
    "radians", "degrees", "sin", "asin", "cos", "acos", "tan", "atan", "pow", "exp", "sqrt",
    "inversesqrt", "log", "mod", "abs", "sign", "min", "max", "clamp", "mix", "floor", "ceil",
    "round", "step", "smoothstep", "filterstep", "spline", "Du", "Dv", "Deriv", "random",
    "noise", "pnoise", "cellnoise", "xcomp", "ycomp", "zcomp", "setxcomp", "setycomp",
    "setzcomp", "length", "normalize", "distance", "ptlined", "rotate", "area", "faceforward",
    "reflect", "refract", "fresnel", "transform", "vtransform", "ntransform", "ctransform",
    "depth", "calculatenormal", "comp", "setcomp", "concat", "printf", "format", "match",
    "ambient", "diffuse", "specular", "specularbrdf", "phong", "trace", "determinant",
    "translate", "scale", "textureinfo", "atmosphere", "displacement", "lightsource",
    /* the generated shaders' own fixed names */
    "ntime", "Ka", "Kd", "Ks", "Km", "roughness", "specularcolor",
    NULL,
};

static const struct ta_emit_part_info rsl_parts[] = {
    { "surface", ".sl", "default", 0, "lit native-splines",
      "the surface shader PREFIX_surface(float ntime; ...): the texture's colour, unlit or lit" },
    { "displacement", "_displace.sl", "default", 0, "native-splines",
      "the displacement shader PREFIX_displace(float ntime; float Km; ...): P moved along N by "
      "Km (value - 0.5)" },
    { "view", "_view.sl", "default", 0, "native-splines",
      "the view shader PREFIX_view(float ntime; ...): the scene's camera (plane or sphere, "
      "orthographic or perspective), light and background as the reference renderer draws "
      "them, for the RIB's patch" },
    { "rib", ".rib", "default", 0, "",
      "a RIB that renders the scene's view with PREFIX_view, one frame block per frame" },
    { "snippet", "_snippet.sl", "snippet", 0, "native-splines",
      "the helper functions and a block computing PREFIX_value and PREFIX_color, to paste into "
      "one's own shader" },
};

static const struct ta_emit_option_info rsl_options[] = {
    { "lit", "the surface shader lights the texture (the plastic model)" },
    { "native-splines", "catmull-rom and linear splines through the built-in spline()" },
};

const struct ta_emitter ta_emitter_rsl = {
    .name = "rsl",
    .ext = ".sl",
    .single_precision = 1,
    .reserved = rsl_reserved,
    .modes = 1u << TA_EMIT_EXACT | 1u << TA_EMIT_NATIVE,
    .parts = rsl_parts,
    .nparts = TA_ARRAY_SIZE(rsl_parts),
    .options = rsl_options,
    .noptions = TA_ARRAY_SIZE(rsl_options),
    .emit = emit_rsl,
};
