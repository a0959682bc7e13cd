/*
 * pov_func.c: the texture as POV-Ray 3.7 SDL functions.
 *
 * The program is the scalar expansion of lib/expand.c (vectors split into
 * components, gradients as select() trees, which POV-Ray evaluates one
 * branch of), printed through the op templates below: C and POV-Ray
 * compute the same doubles, so the values are ta_eval's bit for bit.
 *
 * Values that depend only on time and parameters are #local floats of the
 * include's macro PREFIX__at(T, K), computed from its argument T
 * (POV-Ray copies them into a function when it parses the function, so
 * the functions that read them are #local there too, made anew by each
 * call: one call is one time; the noise helpers read no uniform value and
 * are declared once). SDL functions
 * are single expressions without local variables: a value read more than
 * once (or a very deep one) is computed once and passed on as a
 * parameter, so each output becomes a chain of functions, each stage
 * computing from its parameters the values the next stage needs:
 *     #local ta__c75 = function(ta__a0, ta__a1) { select((ta__a0-1), ...ta__a1..., ...) }
 *     #local ta__c74 = function(ta__a0, ta__a1) { ta__c75(ta__a1, (ta__a0-ta__a1)) }
 *     #local ta__r = function(x, y, z) { ta__c74((3*min(max(...,0),1)), ...) }
 * (every internal name has the infix PREFIX__, so no name a user gives,
 * PREFIX_radius say, meets one).
 * A single operation on passed values (x + 1, f - 1) is recomputed where
 * it is read instead. The signed noises are helper functions, chains of
 * their own over their arguments, called from the outputs' chains.
 * Parameter names come from the allocator, so they never equal a keyword
 * or a #declare'd name. When more than 56 values would be live at once,
 * the cheapest are recomputed where they are read (TA_ERR_LIMIT if that is
 * not enough).
 *
 * POV-Ray's function compiler turns a division by a constant into a
 * multiplication by its reciprocal and pow(x, 2..8) into products, which
 * round differently; inside a function a uniform divisor or exponent is
 * therefore written max(c, c) (%g in the templates), which it does not
 * fold.
 *
 * What POV-Ray's function VM costs (3.7, counted with callgrind over its
 * dispatch loop; about 15 x86 instructions per VM op): the
 * compiler keeps no values in registers, so each operand list of one
 * precedence costs two register moves beyond its operations, and two more
 * (or a stack store and load) when it is nested; a constant right operand
 * is folded into the op (addi, muli), a left one is loaded; a unary minus
 * costs as much as a binary op; a call of a declared function costs about
 * 13 ops plus 2 per argument; mod() calls fmod, whose loop runs once per
 * bit of the quotient. One exact 3-D noise call runs about 1,200 VM ops:
 * 40% register moves, 26% stack loads and stores, 14 hashes of about 30
 * ops, 8 gradient trees of about 27, 8 stage calls. fmod's loop and the
 * trees branch on the hash: where neighbouring pixels fall in different
 * cells they are mispredicted and a call costs 1.7x as much. The exact
 * branch-free remainder (floor, its operand bound by one more stage per
 * hash level) is 8% cheaper there and 20% dearer in coherent octaves
 * (README, target 4b).
 *
 * Native mode keeps POV-Ray's f_noise_generator(x, y, z, 2) for 3-D noise
 * (seeds offset the point; 4-D noise blends two 3-D slices over the w
 * cell); option native-splines keeps catmull-rom and linear colour maps as
 * POV-Ray's own cubic_spline / linear_spline over knots at (j - 1)/(n - 3).
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "memo.h"
#include "pov.h"
#include "texanim/prog.h"
#include "texanim/spline.h"

/* %N an argument, %gN an argument guarded against constant folding, %*N
 * the arguments from N on, %f the called function's name. SDL functions
 * have floats only: the vector templates serve SDL expressions outside
 * them (the scalar expansion leaves no vector op inside). */
const char *const ta_pov_tmpl[TA_OP_COUNT] = {
    [TA_OP_ADD] = "(%0+%1)",
    [TA_OP_SUB] = "(%0-%1)",
    [TA_OP_MUL] = "(%0*%1)",
    [TA_OP_DIV] = "(%0/%g1)",
    [TA_OP_NEG] = "(-%0)",
    [TA_OP_MIN] = "min(%0,%1)",
    [TA_OP_MAX] = "max(%0,%1)",
    [TA_OP_ABS] = "abs(%0)",
    [TA_OP_FLOOR] = "floor(%0)",
    [TA_OP_MOD] = "(%0-(%1*floor((%0/%g1))))",
    /* fmod is exact; the second one brings a negative remainder into [0, b) */
    [TA_OP_IMOD] = "mod((mod(%0,%1)+%1),%1)",
    [TA_OP_REM] = "mod(%0,%1)",
    [TA_OP_SQRT] = "sqrt(%0)",
    [TA_OP_POW] = "pow(%0,%g1)",
    [TA_OP_EXP] = "exp(%0)",
    [TA_OP_SIN] = "sin(%0)",
    [TA_OP_COS] = "cos(%0)",
    [TA_OP_ATAN2] = "atan2(%0,%1)",
    [TA_OP_CLAMP] = "min(max(%0,%1),%2)",
    [TA_OP_MIX] = "((%0*(1-%2))+(%1*%2))",
    [TA_OP_STEP] = "select((%1-%0),0,1)",
    [TA_OP_SMOOTHSTEP] = "select((%2-%0),0,select((%2-%1),((((%2-%0)/(%1-%0))*((%2-%0)/(%1-%0)))"
                         "*(3-(2*((%2-%0)/(%1-%0))))),1))",
    [TA_OP_SELLT] = "select((%0-%1),%2,%3)",
    [TA_OP_SEL3] = "select((%0-%1),%2,%3,%4)",
    [TA_OP_WMUL] = "select((-abs(%0)),(%0*%1),0)",
    [TA_OP_VEC] = "<%0,%1,%2>",
    [TA_OP_VX] = "%0.x",
    [TA_OP_VY] = "%0.y",
    [TA_OP_VZ] = "%0.z",
    [TA_OP_VADD] = "(%0+%1)",
    [TA_OP_VSUB] = "(%0-%1)",
    [TA_OP_VMUL] = "(%0*%1)",
    [TA_OP_VSCALE] = "(%0*%1)",
    [TA_OP_VMIX] = "((%0*(1-%2))+(%1*%2))",
    [TA_OP_VCLAMP] = "<min(max(%0.x,%1),%2),min(max(%0.y,%1),%2),min(max(%0.z,%1),%2)>",
    [TA_OP_DOT] = "vdot(%0,%1)",
    [TA_OP_LENGTH] = "vlength(%0)",
    [TA_OP_VSELLT] = "<select((%0-%1),%2.x,%3.x),select((%0-%1),%2.y,%3.y),select((%0-%1),%2.z,%3.z)>",
    [TA_OP_CALL] = "%f(%*0)",
};

int pov_fail(struct pov *P, int code, const char *msg)
{
    if (!P->failed) {
        P->failed = code;
        ta_fail(P->err, &P->p->log, code, "pov: %s", msg);
    }
    return code;
}

void pov_lit(struct pov *P, struct ta_buf *b, double v)
{
    if (!ta_isfinite(v)) {
        pov_fail(P, TA_ERR_UNSUPPORTED, "a constant is not finite");
        ta_buf_puts(b, "0");
        return;
    }
    if (v < 0 || (v == 0 && signbit(v))) {
        ta_buf_puts(b, "(");
        ta_buf_num(b, v);
        ta_buf_puts(b, ")");
    } else {
        ta_buf_num(b, v);
    }
}

/* Text of a uniform value: a literal, the time, a parameter or its name. */
void pov_uref(struct pov *P, struct ta_buf *b, uint32_t id)
{
    const struct ta_node *n = N(P, id);
    if (n->op == TA_OP_CONST)
        pov_lit(P, b, n->imm[0]);
    else if (n->op == TA_OP_NTIME)
        ta_buf_puts(b, P->tname);
    else if (P->ir == &P->x.ir && P->uname[id][0])
        ta_buf_puts(b, P->uname[id]);
    else
        pov_fail(P, TA_ERR_INVAL, "internal: undeclared uniform value");
}

static void arg_text(struct pov *P, struct ta_buf *b, uint32_t id, const struct pov_ectx *c)
{
    if (N(P, id)->uniform)
        pov_uref(P, b, id);
    else if (c->pname && c->pname[id])
        ta_buf_puts(b, c->pname[id]);
    else if (c->mat && c->mat[id])
        pov_fail(P, TA_ERR_INVAL, "internal: value not passed to its stage");
    else
        pov_expr(P, b, id, c);
}

/* Component k of a vector argument of a kept op. */
static void comp_text(struct pov *P, struct ta_buf *b, uint32_t v, int k, const struct pov_ectx *c)
{
    static const char *const xyz[3] = { "x", "y", "z" };
    if (N(P, v)->op == TA_OP_VEC)
        arg_text(P, b, A(P, v, (uint32_t)k), c);
    else if (N(P, v)->op == TA_OP_P)
        ta_buf_puts(b, c->pname ? xyz[k] : "0");
    else
        pov_fail(P, TA_ERR_INVAL, "internal: a vector that is not built from components");
}

/* POV-Ray's own noise and splines (native mode, native-splines). */
static void native(struct pov *P, struct ta_buf *b, uint32_t id, const struct pov_ectx *c)
{
    const struct ta_node *n = N(P, id);
    int k;
    if (n->op == TA_OP_NOISE3) {
        ta_buf_puts(b, "f_noise_generator(");
        for (k = 0; k < 3; k++) {
            comp_text(P, b, A(P, id, 0), k, c);
            ta_buf_puts(b, ",");
        }
        ta_buf_puts(b, "2)");
    } else if (n->op == TA_OP_SPLINE || n->op == TA_OP_SPLINEV) {
        ta_buf_puts(b, P->uname[id]);
        ta_buf_putc(b, '(');
        arg_text(P, b, A(P, id, 0), c);
        ta_buf_puts(b, n->op == TA_OP_SPLINE ? ").x" : ")");
    } else {
        pov_fail(P, TA_ERR_UNSUPPORTED, "an op POV-Ray cannot express");
    }
}

/* The expression of a node through its template. */
void pov_expr(struct pov *P, struct ta_buf *b, uint32_t id, const struct pov_ectx *c)
{
    const struct ta_node *n = N(P, id);
    const char *t = ta_pov_tmpl[n->op], *s;
    int swap;
    if (is_point(P, id)) {
        pov_fail(P, TA_ERR_INVAL, "internal: point not passed to its stage");
        return;
    }
    if (is_call(P, id, c->self)) {
        ta_buf_puts(b, P->shared[id]);
        ta_buf_puts(b, "(x,y,z)");
        return;
    }
    if (ta_opinfo[n->op].flags & TA_OPF_COMP) {
        native(P, b, id, c);
        return;
    }
    if (ta_opinfo[n->op].flags & TA_OPF_LEAF) {
        pov_uref(P, b, id);
        return;
    }
    if (!t) {
        pov_fail(P, TA_ERR_UNSUPPORTED, "the program uses an op with no POV-Ray template");
        return;
    }
    /* c + e and c * e are printed e + c and e * c (the same double):
     * POV-Ray's compiler folds a constant right operand into the
     * instruction (addi, muli) but loads a left one into a register */
    swap = (n->op == TA_OP_ADD || n->op == TA_OP_MUL) && N(P, A(P, id, 0))->uniform &&
           !N(P, A(P, id, 1))->uniform;
    for (s = t; *s; s++) {
        if (s[0] == '%' && s[1] >= '0' && s[1] <= '9') {
            uint32_t k = (uint32_t)(s[1] - '0');
            arg_text(P, b, A(P, id, swap && k < 2 ? k ^ 1 : k), c);
            s++;
        } else if (s[0] == '%' && s[1] == 'g') {
            uint32_t a = A(P, id, (uint32_t)(s[2] - '0'));
            if (c->fn && N(P, a)->uniform) {
                ta_buf_puts(b, "max(");
                pov_uref(P, b, a);
                ta_buf_puts(b, ",");
                pov_uref(P, b, a);
                ta_buf_puts(b, ")");
            } else {
                arg_text(P, b, a, c);
            }
            s += 2;
        } else if (s[0] == '%' && s[1] == '*') {
            uint32_t k;
            for (k = (uint32_t)(s[2] - '0'); k < n->nargs; k++) {
                if (k > (uint32_t)(s[2] - '0'))
                    ta_buf_puts(b, ",");
                arg_text(P, b, A(P, id, k), c);
            }
            s += 2;
        } else if (s[0] == '%' && s[1] == 'f') {
            ta_buf_puts(b, P->fname[n->i0]);
            s++;
        } else {
            ta_buf_putc(b, *s);
        }
    }
}

/* ------------------------------------------------------------------------
 * The include text.
 */

int pov_prepare(struct pov *P)
{
    struct ta_expand_params xp;
    const struct ta_ir *ir;
    uint32_t roots[2];
    size_t i;
    int k;
    memset(&xp, 0, sizeof(xp));
    xp.grad_select = 1;
    xp.scalar = 1;
    xp.functions = 1u << TA_XF_SNOISE3 | 1u << TA_XF_SNOISE4 | 1u << TA_XF_SLICE4;
    xp.keep = P->native ? 1ull << TA_OP_NOISE3 : 0;
    xp.keep_splines = P->splines;
    xp.stage_marks = 1;
    /* binary fractions: s times them prints short */
    xp.seed_offset[0] = 1.75;
    xp.seed_offset[1] = 3.125;
    xp.seed_offset[2] = 2.25;
    if ((k = ta_expand(&P->x, P->p, &xp, P->err)) < 0)
        return P->failed = k;
    ir = &P->x.ir;
    P->live = calloc(ir->nnodes, 1);
    P->uname = calloc(ir->nnodes, sizeof(*P->uname));
    P->shared = calloc(ir->nnodes, sizeof(*P->shared));
    if (!P->live || !P->uname || !P->shared)
        return pov_fail(P, TA_ERR_NOMEM, "out of memory");
    roots[0] = P->x.out_color;
    roots[1] = P->x.out_value;
    for (k = 0; k < 2; k++)
        P->live[roots[k]] = 1;
    for (i = ir->nnodes; i-- > 1;)
        if (P->live[i]) {
            uint32_t q;
            for (q = 0; q < ir->nodes[i].nargs; q++)
                P->live[ta_ir_args(ir, &ir->nodes[i])[q]] = 1;
        }
    for (k = 0; k < TA_XF_COUNT; k++)
        if ((P->x.used >> k) & 1)
            ta_names_fresh(P->names, "_sn", P->fname[k], sizeof(P->fname[k]));
    for (k = 0; k < 64; k++)
        ta_names_fresh(P->names, "_a", P->pool[k], sizeof(P->pool[k]));
    snprintf(P->tname, sizeof(P->tname), "%s__t", P->names->prefix);
    P->decl = "#declare";
    return 0;
}

int pov_uses_time(const struct pov *P)
{
    size_t i;
    for (i = 1; i < P->x.ir.nnodes; i++)
        if (P->live[i] && P->x.ir.nodes[i].op == TA_OP_NTIME)
            return 1;
    return 0;
}

/* A kept spline as a function of one parameter returning a vector. */
static void emit_spline(struct pov *P, struct ta_buf *b, uint32_t id)
{
    const struct ta_node *n = N(P, id);
    uint32_t j, nk = n->nargs - 1;
    int ch;
    ta_names_fresh(P->names, "_sp", P->uname[id], sizeof(P->uname[id]));
    ta_buf_printf(b, "// %s spline over %u knots (POV-Ray's own)\n",
                  n->i0 == TA_SPLINE_LINEAR ? "linear" : "catmull-rom", (unsigned)nk);
    ta_buf_printf(b, "%s %s = function { spline { %s\n", P->decl, P->uname[id],
                  n->i0 == TA_SPLINE_LINEAR ? "linear_spline" : "cubic_spline");
    for (j = 0; j < nk; j++) {
        uint32_t k = A(P, id, j + 1);
        ta_buf_puts(b, "  ");
        pov_lit(P, b, ((double)j - 1) / ((double)nk - 3));
        ta_buf_puts(b, ", <");
        for (ch = 0; ch < 3; ch++) {
            if (ch)
                ta_buf_puts(b, ", ");
            if (n->op == TA_OP_SPLINE)
                ch ? ta_buf_puts(b, "0") : pov_uref(P, b, k);
            else if (N(P, k)->op == TA_OP_CONSTV)
                pov_lit(P, b, N(P, k)->imm[ch]);
            else
                pov_uref(P, b, A(P, k, (uint32_t)ch));
        }
        ta_buf_puts(b, ">\n");
    }
    ta_buf_puts(b, "} }\n");
}

static const char *const out_names[4] = { "value", "r", "g", "b" };

/* Values read by more than one output (the texture value under its colour
 * map) become functions of their own, which the outputs' chains call, as
 * large as they can be: a value is shared when its readers are not all
 * shared by the same outputs. A shared output keeps its own name when
 * only later outputs read it. */
static int share(struct pov *P, struct ta_buf *b, const uint32_t *roots)
{
    const struct ta_ir *ir = &P->x.ir;
    size_t nn = ir->nnodes, i;
    unsigned char *mask = calloc(nn, 1), *notop = calloc(nn, 1);
    uint32_t *weight = calloc(nn, sizeof(*weight));
    int k;
    if (!mask || !notop || !weight) {
        free(mask);
        free(notop);
        free(weight);
        return pov_fail(P, TA_ERR_NOMEM, "out of memory");
    }
    for (k = 0; k < 4; k++)
        if (roots[k])
            mask[roots[k]] |= (unsigned char)(1u << k);
    for (i = nn; i-- > 1;) {
        uint32_t q;
        for (q = 0; q < ir->nodes[i].nargs; q++)
            mask[ta_ir_args(ir, &ir->nodes[i])[q]] |= mask[i];
    }
    for (i = 1; i < nn; i++) {
        uint32_t q;
        for (q = 0; q < ir->nodes[i].nargs; q++) {
            uint32_t a = ta_ir_args(ir, &ir->nodes[i])[q];
            if (mask[a] == mask[i])
                notop[a] = 1;
        }
    }
    P->ir = ir;
    for (i = 1; i < nn && !P->failed; i++) {
        const struct ta_node *n = &ir->nodes[i];
        int bits = (mask[i] & 1) + (mask[i] >> 1 & 1) + (mask[i] >> 2 & 1) + (mask[i] >> 3 & 1);
        uint32_t q, w = 1;
        /* its own work: what a shared value it reads costs is not repeated */
        for (q = 0; q < n->nargs; q++) {
            uint32_t a = ta_ir_args(ir, n)[q];
            w += P->shared[a][0] ? 1 : weight[a];
        }
        weight[i] = w > 100000 ? 100000 : w;
        if (n->uniform || n->type != TA_T_F || bits < 2 || notop[i] || weight[i] < 24 ||
            is_point(P, (uint32_t)i))
            continue;
        /* an output read only by later outputs is itself the function */
        for (k = 0; k < 4; k++)
            if (roots[k] == i && !(mask[i] & ((1u << k) - 1)))
                break;
        if (k < 4) {
            snprintf(P->shared[i], POV_NAME, "%s__%s", P->names->prefix, out_names[k]);
            ta_buf_printf(b, "// %s\n", k ? "colour channel" : "texture value");
        } else {
            ta_names_fresh(P->names, "_s", P->shared[i], POV_NAME);
            ta_buf_puts(b, "// a value the outputs share\n");
        }
        pov_chain(P, b, (uint32_t)i, P->shared[i], 0, NULL, 0);
    }
    free(mask);
    free(notop);
    free(weight);
    return P->failed;
}

/* ------------------------------------------------------------------------
 * Option color-map: the texture value once per point, its colour from a
 * POV-Ray color_map placed along the palette spline.
 *
 * The exact pigment evaluates the texture three times (a function per
 * channel). When the colour is one colour spline of the value over
 * constant knots (ta_prog_stats(): a palette; per-frame scenes are folded,
 * so a palette animated in time is constant within a frame), the pigment
 * is instead the value clamped to [0,1], as the spline clamps its
 * parameter (POV-Ray would wrap it), under a color_map of at most 256
 * entries (POV-Ray's documented limit): the clamped spline colour at
 * positions chosen so that the map's linear interpolation stays within
 * CMAP_BOUND of the spline in every channel, in linear RGB and after sRGB
 * encoding (what an 8-bit PNG stores), so no 8-bit level is off by more
 * than one. Otherwise (a colour that is not such a spline, e.g. a palette
 * that changes with time in a clock-driven include, or one needing more
 * than 256 entries) the pigment is the per-channel one, with a comment
 * saying why.
 *
 * Placement: candidate positions are a grid of about 4096 steps that
 * contains the spline's segment ends (where it bends abruptly: a linear
 * palette is then exact); the error is checked at CMAP_SUB points per
 * step against the clamped spline (ta_spline_eval_color). From each entry
 * the next is the farthest grid position whose chord stays within
 * CMAP_TOL (found by doubling, then bisection; every accepted chord is
 * checked in full). CMAP_TOL leaves CMAP_BOUND - CMAP_TOL for what lies
 * between the checked points and for POV-Ray's single-precision colours.
 * The sRGB error is bounded through the encoding's slope: sRGB is concave,
 * so between two linear values it moves by at most its slope at the
 * smaller one times their difference, and that slope is at most
 * min(12.92, 0.4396 v^-3/4) (the true one is 0.4396 v^-7/12 above
 * v = 0.0031308): only sqrt and arithmetic, so the placement is the same
 * bytes on every machine.
 */
#define CMAP_MAX 256
#define CMAP_BOUND (0.5 / 255)
#define CMAP_TOL (0.4 / 255)
#define CMAP_SUB 16
#define CMAP_GRID 4096

/* An upper bound on the slope of sRGB encoding at linear v in [0,1]. */
static double srgb_slope(double v)
{
    double s;
    if (v <= 0.0031308)
        return 12.92;
    s = 1.055 / 2.4 / (sqrt(v) * sqrt(sqrt(v)));
    return s < 12.92 ? s : 12.92;
}

/* Whether the chord from grid position a to b of the samples c (CMAP_SUB
 * per grid step) stays within CMAP_TOL. */
static int cmap_chord_ok(const double (*c)[3], size_t a, size_t b)
{
    size_t m, m0 = a * CMAP_SUB, m1 = b * CMAP_SUB;
    int ch;
    for (m = m0 + 1; m < m1; m++) {
        double t = (double)(m - m0) / (double)(m1 - m0);
        for (ch = 0; ch < 3; ch++) {
            double l = c[m0][ch] + t * (c[m1][ch] - c[m0][ch]), e = fabs(l - c[m][ch]);
            double lo = l < c[m][ch] ? l : c[m][ch], s = srgb_slope(lo);
            if (e * (s > 1 ? s : 1) > CMAP_TOL)
                return 0;
        }
    }
    return 1;
}

/* The color_map entries (grid positions in pos[], n of them, grid of g
 * steps): 0 when more than CMAP_MAX would be needed. */
static size_t cmap_place(const double (*c)[3], size_t g, size_t *pos)
{
    size_t n = 0, a = 0;
    pos[n++] = 0;
    while (a < g) {
        size_t good = a, bad = 0, step = 1;
        for (;;) {
            size_t t = a + step > g ? g : a + step;
            if (!cmap_chord_ok(c, a, t)) {
                bad = t;
                break;
            }
            good = t;
            if (t == g)
                break;
            step *= 2;
        }
        while (bad && bad - good > 1) {
            size_t mid = good + (bad - good) / 2;
            if (cmap_chord_ok(c, a, mid))
                good = mid;
            else
                bad = mid;
        }
        if (good == a || n == CMAP_MAX)
            return 0;
        pos[n++] = good;
        a = good;
    }
    return n;
}

/* The pigment, transmit and density bodies of the macro (its cases 0, 2
 * and 3). */
struct bodies {
    struct ta_buf pig, tr, den;
};

/* The colour-map bodies: 1 when written, 0 when the per-channel ones are
 * to be written instead (a comment in b says why), or a TA_ERR_*. */
static int cmap_bodies(struct pov *P, struct ta_buf *b, struct bodies *o)
{
    const char *pre = P->names->prefix;
    struct ta_prog_stats *st = malloc(sizeof(*st));
    double m[16], (*c)[3] = NULL;
    size_t pos[CMAP_MAX], g = 0, ns, i, n = 0, nseg;
    int step, ch, r = 0;
    if (!st)
        return pov_fail(P, TA_ERR_NOMEM, "out of memory");
    if (ta_prog_stats(P->p, st) < 0 || st->color_map < 0 ||
        ta_spline_basis_matrix((enum ta_spline_basis)st->color_map, m, &step) < 0) {
        ta_buf_puts(b, "// color-map: the colour is not one colour spline of the value over constant\n"
                       "// knots (a palette that changes with time is constant only in a per-frame\n"
                       "// scene), so each channel evaluates the texture on its own\n");
        free(st);
        return 0;
    }
    nseg = (st->color_nknots - 4) / (size_t)step + 1;
    g = nseg * ((CMAP_GRID + nseg - 1) / nseg);
    ns = g * CMAP_SUB + 1;
    c = malloc(ns * sizeof(*c));
    if (!c) {
        free(st);
        return pov_fail(P, TA_ERR_NOMEM, "out of memory");
    }
    for (i = 0; i < ns; i++) {
        ta_spline_eval_color((enum ta_spline_basis)st->color_map, (double)i / (double)(ns - 1),
                             st->color_nknots, (const double (*)[3])st->color_knots, c[i]);
        for (ch = 0; ch < 3; ch++)
            c[i][ch] = c[i][ch] <= 0 ? 0 : c[i][ch] > 1 ? 1 : c[i][ch]; /* no -0 */
    }
    n = cmap_place((const double (*)[3])c, g, pos);
    if (!n) {
        ta_buf_printf(b, "// color-map: the palette needs more than %d colour map entries, so each\n"
                         "// channel evaluates the texture on its own\n", CMAP_MAX);
    } else {
        int k;
        ta_buf_printf(b,
                      "// the colour: the texture value once, clamped to [0,1] as the colour\n"
                      "// spline clamps it (a function pattern wraps values outside [0,1]),\n"
                      "// under %zu colour map entries along the %s spline: within 0.5/255\n"
                      "// of it in every channel, linear and sRGB-encoded\n",
                      n, ta_spline_basis_name((enum ta_spline_basis)st->color_map));
        /* the pigment and the density the same; transmit 1 - value */
        for (k = 0; k < 2; k++) {
            struct ta_buf *t = k ? &o->tr : &o->pig;
            ta_buf_printf(t, "function { max(0, min(1, %s__value(x, y, z))) }\n  color_map {\n", pre);
            for (i = 0; i < n; i++) {
                const double *e = c[pos[i] * CMAP_SUB];
                double at = (double)pos[i] / (double)g;
                ta_buf_puts(t, "    [");
                ta_buf_num(t, at);
                ta_buf_puts(t, k ? " rgbt <" : " rgb <");
                for (ch = 0; ch < 3; ch++) {
                    if (ch)
                        ta_buf_puts(t, ", ");
                    ta_buf_num(t, e[ch]);
                }
                if (k) {
                    ta_buf_puts(t, ", ");
                    ta_buf_num(t, 1 - at);
                }
                ta_buf_puts(t, ">]\n");
            }
            ta_buf_puts(t, "  }\n");
        }
        ta_buf_append(&o->den, &o->pig);
        r = 1;
    }
    free(c);
    free(st);
    return r;
}

/* The exact bodies: each channel clamped inside its function, the three
 * averaged from colour maps scaled by their number (a channel of 0 or 1
 * comes out exactly); transmit adds the value's complement as a fourth
 * (or, grey, second) entry. */
static void exact_bodies(struct pov *P, struct ta_buf *b, int grey, struct bodies *o)
{
    static const char *const ch3[3] = { "<3, 0, 0>", "<0, 3, 0>", "<0, 0, 3>" };
    static const char *const ch4[3] = { "<4, 0, 0, 0>", "<0, 4, 0, 0>", "<0, 0, 4, 0>" };
    static const char *const fn[3] = { "r", "g", "b" };
    const char *pre = P->names->prefix;
    int k;
    if (grey) {
        ta_buf_puts(b, "// the colour, exactly: grey, clamped to [0,1] inside the function\n"
                       "// (a function pattern wraps values outside [0,1])\n");
        ta_buf_printf(&o->pig, "function { max(0, min(1, %s__r(x, y, z))) }\n"
                               "  color_map { [0 rgb 0] [1 rgb 1] }\n", pre);
        ta_buf_append(&o->den, &o->pig);
        ta_buf_printf(&o->tr,
                      "average\n  pigment_map {\n"
                      "    [1 function { max(0, min(1, %s__r(x, y, z))) }\n"
                      "      color_map { [0 rgbt 0] [1 rgbt <2, 2, 2, 0>] }]\n"
                      "    [1 function { max(0, min(1, %s__value(x, y, z))) }\n"
                      "      color_map { [0 rgbt <0, 0, 0, 2>] [1 rgbt 0] }]\n"
                      "  }\n", pre, pre);
        return;
    }
    ta_buf_puts(b, "// the colour, exactly: each channel clamped to [0,1] inside its function\n"
                   "// (a function pattern wraps values outside [0,1])\n");
    ta_buf_puts(&o->pig, "average\n  pigment_map {\n");
    ta_buf_puts(&o->den, "average\n  density_map {\n");
    ta_buf_puts(&o->tr, "average\n  pigment_map {\n");
    for (k = 0; k < 3; k++) {
        ta_buf_printf(&o->pig, "    [1 function { max(0, min(1, %s__%s(x, y, z))) }\n"
                               "      color_map { [0 rgb 0] [1 rgb %s] }]\n", pre, fn[k], ch3[k]);
        ta_buf_printf(&o->den, "    [1 function { max(0, min(1, %s__%s(x, y, z))) }\n"
                               "      color_map { [0 rgb 0] [1 rgb %s] }]\n", pre, fn[k], ch3[k]);
        ta_buf_printf(&o->tr, "    [1 function { max(0, min(1, %s__%s(x, y, z))) }\n"
                              "      color_map { [0 rgbt 0] [1 rgbt %s] }]\n", pre, fn[k], ch4[k]);
    }
    ta_buf_printf(&o->tr, "    [1 function { max(0, min(1, %s__value(x, y, z))) }\n"
                          "      color_map { [0 rgbt <0, 0, 0, 4>] [1 rgbt 0] }]\n", pre);
    ta_buf_puts(&o->pig, "  }\n");
    ta_buf_puts(&o->den, "  }\n");
    ta_buf_puts(&o->tr, "  }\n");
}

/* The header comment: what a user of the include needs. */
static void pov_header(struct pov *P, struct ta_buf *b)
{
    const char *pre = P->names->prefix;
    const struct ta_view *v = &P->p->settings.view;
    const struct ta_camera *cam = &P->p->settings.camera;
    ta_buf_printf(b, "// texanim: a texture for POV-Ray 3.7 (%s noise)\n",
                  P->native ? "native" : "exact");
    if (P->p->time_folded) {
        ta_buf_puts(b, "// time folded: the frame at t = ");
        ta_buf_num(b, P->p->folded_ntime);
        ta_buf_puts(b, " whatever T is\n");
    }
    if (P->native)
        ta_buf_puts(b, "// native mode: POV-Ray's noise; values differ from texanim's reference\n");
    ta_buf_puts(b, "// Colours are linear: use global_settings { assumed_gamma 1.0 }.\n");
    ta_buf_puts(b, "// The scene shows it ");
    if (cam->kind == TA_CAMERA_SPHERE) {
        ta_buf_puts(b, "on a sphere of radius ");
        ta_buf_num(b, cam->radius);
        ta_buf_puts(b, " at the origin");
    } else {
        ta_buf_puts(b, "over x in [");
        ta_buf_num(b, v->x0);
        ta_buf_puts(b, ", ");
        ta_buf_num(b, v->x1);
        ta_buf_puts(b, "], y in [");
        ta_buf_num(b, v->y0);
        ta_buf_puts(b, ", ");
        ta_buf_num(b, v->y1);
        ta_buf_puts(b, "] at z = ");
        ta_buf_num(b, v->z);
    }
    ta_buf_puts(b, ", in the\n// object's coordinates (scale or translate the texture to fit it).\n");
    ta_buf_printf(b,
                  "// Public identifiers (all others begin with %s__). T is the animation's\n"
                  "// time ntime, 0 to 1; the macros read it when they are called.\n"
                  "//   %s_pigment(T): macro, the colour as a pigment:\n"
                  "//       pigment { %s_pigment(0.5) }\n"
                  "//   %s_transmit(T): macro, the colour with transmit 1 - value, to lay it\n"
                  "//       over other objects (fire): pigment { %s_transmit(0.5) }\n"
                  "//   %s_normal(T): macro, the value as bumps:\n"
                  "//       normal { %s_normal(0.5) 0.5 }\n"
                  "//   %s_density(T): macro, the colour as a media density:\n"
                  "//       interior { media { emission 1 density { %s_density(0.5) } } }\n"
                  "//       in a hollow object with pigment { rgbt 1 }\n"
                  "//   %s_function(T, C): macro, a function(x, y, z) of the value (C = 0) or\n"
                  "//       of the red, green or blue channel (C = 1, 2, 3), unclamped:\n"
                  "//       #declare F = %s_function(0.5, 0);\n"
                  "//   %s_value(x, y, z), %s_r(x, y, z),\n"
                  "//   %s_g(x, y, z), %s_b(x, y, z): those functions at the time when the\n"
                  "//       file is included: %s\n"
                  "//   %s__inc: declared by the file, which may be included more than once\n"
                  "// (Earlier includes declared %s_pigment and %s_normal as objects at the\n"
                  "// ntime when the file was included; write %s_pigment(ntime) for those now.)\n",
                  pre, pre, pre, pre, pre, pre, pre, pre, pre, pre, pre, pre, pre, pre, pre,
                  !pov_uses_time(P) ? "any (the texture does not change)"
                  : P->clock ? "clock"
                             : "ntime if declared by then, else 0 (the\n"
                               "//       only names for which that order matters)",
                  pre, pre, pre, pre);
    ta_buf_printf(b,
                  "// Media: density { %s_pigment(T) } fails (a density is not a pigment); use\n"
                  "// %s_density(T) or the value under a colour map of one's own:\n"
                  "//   #declare F = %s_function(0.5, 0);\n"
                  "//   ... density { function { max(0, min(1, F(x, y, z))) }\n"
                  "//                 color_map { [0 rgb 0] [1 rgb <1, 0.5, 0.1>] } }\n",
                  pre, pre, pre);
    ta_emit_param_lines(P->p, pre, "// ", b);
    if (P->p->nparams)
        ta_buf_puts(b, "//   (#declare one before a macro call, before or after including the\n"
                       "//   file, to change what that call draws)\n");
}

/* ------------------------------------------------------------------------
 * The noise helpers' text. It depends on the helpers' IRs (the same in
 * every frame: they are built from the expansion's options alone), their
 * names and the counter of fresh names, so the frames of an animation
 * write it once and copy it after (lib/memo.h). The key holds all of that,
 * written field by field (no padding bytes); the value is the text and the
 * counter after it.
 */

/* The key is built in a text buffer (its growth and failure flag); its
 * bytes are binary. */
static void key_put(struct ta_buf *k, const void *p, size_t n)
{
    if (n) /* (p may be NULL otherwise: no marks, no arguments) */
        ta_buf_putn(k, p, n);
}

static void key_u32(struct ta_buf *k, uint32_t v)
{
    key_put(k, &v, sizeof(v));
}

static void key_str(struct ta_buf *k, const char *str)
{
    size_t n = strlen(str);
    key_u32(k, (uint32_t)n);
    key_put(k, str, n);
}

static void key_ir(struct ta_buf *k, const struct ta_ir *ir)
{
    size_t i;
    key_u32(k, (uint32_t)ir->nnodes);
    key_u32(k, (uint32_t)ir->nargs);
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *n = &ir->nodes[i];
        uint32_t w[5];
        w[0] = (uint32_t)n->op | (uint32_t)n->type << 16 | (uint32_t)n->uniform << 24;
        w[1] = n->nargs;
        w[2] = n->args;
        w[3] = (uint32_t)n->i0;
        w[4] = (uint32_t)n->i1;
        key_put(k, w, sizeof(w));
        key_put(k, n->imm, sizeof(n->imm));
    }
    key_put(k, ir->args, ir->nargs * sizeof(*ir->args));
}

static void helpers_text(struct pov *P, struct ta_buf *b)
{
    int h;
    for (h = 0; h < TA_XF_COUNT && !P->failed; h++) {
        if (!((P->x.used >> h) & 1))
            continue;
        P->ir = &P->x.fn[h].ir;
        ta_buf_printf(b, "// %s\n", ta_xhelper_doc((enum ta_xhelper)h));
        pov_chain(P, b, P->x.fn[h].root, P->fname[h], P->x.fn[h].nargs, P->x.fn[h].marks,
                  P->x.fn[h].nmarks);
    }
}

static void helpers(struct pov *P, struct ta_buf *b)
{
    struct ta_memo *m = P->p->memo;
    struct ta_buf k;
    size_t i, from = b->len, vlen;
    unsigned char *v;
    unsigned after;
    int h;
    if (!m || !P->x.used) {
        helpers_text(P, b);
        return;
    }
    ta_buf_init(&k);
    key_u32(&k, 1);
    key_str(&k, P->names->prefix);
    key_u32(&k, P->names->counter);
    key_u32(&k, P->x.used);
    key_u32(&k, (uint32_t)(P->native | P->clock << 1 | P->splines << 2 | P->colormap << 3));
    key_str(&k, P->decl);
    key_str(&k, P->tname);
    for (i = 0; i < 64; i++)
        key_str(&k, P->pool[i]);
    for (h = 0; h < TA_XF_COUNT; h++) {
        const struct ta_xfn *f = &P->x.fn[h];
        if (!((P->x.used >> h) & 1))
            continue;
        key_str(&k, P->fname[h]);
        key_u32(&k, f->root);
        key_u32(&k, f->nargs);
        key_u32(&k, (uint32_t)f->nmarks);
        key_put(&k, f->marks, f->nmarks * sizeof(*f->marks));
        key_ir(&k, &f->ir);
    }
    if (k.failed) {
        ta_buf_free(&k);
        helpers_text(P, b);
        return;
    }
    /* the value: the counter after the text, then the text */
    if (ta_memo_get_copy(m, TA_MEMO_POV_HELPERS, k.data, k.len, (void **)&v, &vlen) &&
        vlen >= sizeof(after)) {
        memcpy(&after, v, sizeof(after));
        if (!ta_memo_verify(m)) {
            ta_buf_putn(b, (const char *)v + sizeof(after), vlen - sizeof(after));
            P->names->counter = after;
        } else {
            /* verifying (tests): the text reused must be the text made */
            helpers_text(P, b);
            if (!P->failed && !b->failed &&
                (b->len - from != vlen - sizeof(after) ||
                 memcmp(b->data + from, v + sizeof(after), vlen - sizeof(after)) ||
                 P->names->counter != after))
                pov_fail(P, TA_ERR_INVAL, "internal: reused noise helper text differs from the "
                                          "text made (its memo key misses an input)");
        }
        free(v);
        ta_buf_free(&k);
        return;
    }
    helpers_text(P, b);
    if (!P->failed && !b->failed) {
        size_t n = b->len - from;
        if ((v = malloc(sizeof(after) + n))) {
            after = P->names->counter;
            memcpy(v, &after, sizeof(after));
            memcpy(v + sizeof(after), b->data + from, n);
            ta_memo_put(m, TA_MEMO_POV_HELPERS, k.data, k.len, v, sizeof(after) + n);
            free(v);
        }
    }
    ta_buf_free(&k);
}

int pov_include(struct pov *P, struct ta_buf *b)
{
    const char *pre = P->names->prefix;
    const struct ta_ir *ir = &P->x.ir;
    const struct ta_node *col = &ir->nodes[P->x.out_color];
    struct pov_ectx ec = { NULL, NULL, 0, 0 };
    struct bodies bo;
    uint32_t roots[4];
    size_t i;
    int h, k;
    pov_header(P, b);
    ta_buf_printf(b, "#ifndef (%s__inc)\n#declare %s__inc = 1;\n", pre, pre);
    if (P->native) {
        for (i = 1; i < ir->nnodes; i++)
            if (P->live[i] && ir->nodes[i].op == TA_OP_NOISE3)
                break;
        if (i < ir->nnodes || (P->x.used >> TA_XF_SLICE4) & 1)
            ta_buf_puts(b, "#include \"functions.inc\"\n");
    }
    P->ir = ir;
    /* the exposed parameters' defaults; the macro reads them when called */
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *n = &ir->nodes[i];
        if (!P->live[i] || n->op != TA_OP_PARAM)
            continue;
        ta_emit_ident(P->names->prefix, P->p->params[n->i0].name, P->uname[i],
                      sizeof(P->uname[i]));
        ta_buf_printf(b, "#ifndef (%s) #declare %s = ", P->uname[i], P->uname[i]);
        pov_lit(P, b, P->p->params[n->i0].def);
        ta_buf_puts(b, "; #end\n");
    }
    /* the noise helpers, each a chain over its arguments, declared once */
    P->decl = "#declare";
    helpers(P, b);
    P->ir = ir;
    /* the rest at the macro's time: POV-Ray copies a float into a function
     * when it compiles the function, so the functions are #local, made
     * anew by every call from the uniform values of its time */
    ta_buf_printf(b,
                  "// the texture at time %s, K: 0 pigment, 1 normal, 2 transmit, 3 density,\n"
                  "// 4..7 the value's and the channels' functions, 8 the file's own functions\n"
                  "#macro %s__at(%s, %s__k)\n",
                  P->tname, pre, P->tname, pre);
    P->decl = "#local";
    /* uniform values and kept splines, in dependency order */
    for (i = 1; i < ir->nnodes && !P->failed; i++) {
        const struct ta_node *n = &ir->nodes[i];
        if (!P->live[i])
            continue;
        if (n->op == TA_OP_SPLINE || n->op == TA_OP_SPLINEV) {
            emit_spline(P, b, (uint32_t)i);
            continue;
        }
        if (!n->uniform || (ta_opinfo[n->op].flags & TA_OPF_LEAF))
            continue;
        ta_names_fresh(P->names, "_u", P->uname[i], sizeof(P->uname[i]));
        ta_buf_printf(b, "#local %s = ", P->uname[i]);
        pov_expr(P, b, (uint32_t)i, &ec);
        ta_buf_puts(b, ";\n");
    }
    /* the outputs: value, then the colour's components */
    roots[0] = P->x.out_value;
    for (k = 0; k < 3; k++)
        roots[1 + k] = col->op == TA_OP_VEC ? ta_ir_args(ir, col)[k] : 0;
    if (share(P, b, roots) < 0)
        return P->failed;
    for (k = 0; k < 4 && !P->failed; k++) {
        char name[POV_NAME];
        int j;
        snprintf(name, sizeof(name), "%s__%s", pre, out_names[k]);
        for (j = 0; j < k; j++)
            if (roots[j] && roots[j] == roots[k])
                break;
        if (j < k) {
            ta_buf_printf(b, "#local %s = function(x, y, z) { %s__%s(x, y, z) }\n", name, pre,
                          out_names[j]);
            continue;
        }
        if (roots[k] && P->shared[roots[k]][0])
            continue; /* written with the shared values */
        ta_buf_printf(b, "// %s\n", k ? "colour channel" : "texture value");
        if (!roots[k]) {
            /* a constant colour */
            if (col->op != TA_OP_CONSTV)
                return pov_fail(P, TA_ERR_INVAL, "internal: the colour has no components");
            ta_buf_printf(b, "#local %s = function(x, y, z) { ", name);
            pov_lit(P, b, col->imm[k - 1]);
            ta_buf_puts(b, " }\n");
            continue;
        }
        pov_chain(P, b, roots[k], name, 0, NULL, 0);
    }
    if (P->failed)
        return P->failed;
    ta_buf_init(&bo.pig);
    ta_buf_init(&bo.tr);
    ta_buf_init(&bo.den);
    h = P->colormap ? cmap_bodies(P, b, &bo) : 0;
    if (h == 0)
        exact_bodies(P, b, roots[1] && roots[1] == roots[2] && roots[2] == roots[3], &bo);
    if (h >= 0) {
        ta_buf_printf(b, "#switch (%s__k)\n#case (0)\n  ", pre);
        ta_buf_append(b, &bo.pig);
        ta_buf_printf(b, "#break\n#case (1)\n  function { max(0, min(1, %s__value(x, y, z))) }\n"
                         "#break\n#case (2)\n  ", pre);
        ta_buf_append(b, &bo.tr);
        ta_buf_puts(b, "#break\n#case (3)\n  ");
        ta_buf_append(b, &bo.den);
        ta_buf_puts(b, "#break\n");
        /* a function the caller's #declare copies (the function must be the
         * last thing of PREFIX_function, or a ';' after it would not parse) */
        for (k = 0; k < 4; k++)
            ta_buf_printf(b,
                          "#case (%d)\n  #ifdef (%s__fn) #undef %s__fn #end\n"
                          "  #declare %s__fn = function(x, y, z) { %s__%s(x, y, z) }\n#break\n",
                          4 + k, pre, pre, pre, pre, out_names[k]);
        ta_buf_puts(b, "#case (8)\n");
        for (k = 0; k < 4; k++)
            ta_buf_printf(b, "  #declare %s_%s = function(x, y, z) { %s__%s(x, y, z) }\n", pre,
                          out_names[k], pre, out_names[k]);
        ta_buf_puts(b, "#break\n#end\n#end\n");
        ta_buf_printf(b,
                      "#macro %s_pigment(%s) %s__at(%s, 0) #end\n"
                      "#macro %s_normal(%s) %s__at(%s, 1) #end\n"
                      "#macro %s_transmit(%s) %s__at(%s, 2) #end\n"
                      "#macro %s_density(%s) %s__at(%s, 3) #end\n",
                      pre, P->tname, pre, P->tname, pre, P->tname, pre, P->tname, pre, P->tname,
                      pre, P->tname, pre, P->tname, pre, P->tname);
        ta_buf_printf(b,
                      "#macro %s_function(%s, %s__c)\n"
                      "  #if (%s__c < 0 | %s__c > 3 | %s__c != int(%s__c))\n"
                      "    #error \"%s_function: its second argument is 0 (the value), 1, 2 or 3 (red, green, "
                      "blue)\"\n"
                      "  #end\n"
                      "  %s__at(%s, 4 + %s__c)\n"
                      "  function(x, y, z) { %s__fn(x, y, z) }\n"
                      "#end\n",
                      pre, P->tname, pre, pre, pre, pre, pre, pre, pre, P->tname, pre, pre);
        /* the functions of the file itself, at the time of the #include */
        ta_buf_puts(b, "// the functions at the time the file is included\n");
        if (!pov_uses_time(P))
            ta_buf_printf(b, "%s__at(0, 8)\n", pre);
        else if (P->clock)
            ta_buf_printf(b, "%s__at(clock, 8)\n", pre);
        else
            ta_buf_printf(b, "#ifdef (ntime) %s__at(ntime, 8) #else %s__at(0, 8) #end\n", pre, pre);
        ta_buf_puts(b, "#end\n");
    }
    if (bo.pig.failed || bo.tr.failed || bo.den.failed)
        pov_fail(P, TA_ERR_NOMEM, "out of memory");
    ta_buf_free(&bo.pig);
    ta_buf_free(&bo.tr);
    ta_buf_free(&bo.den);
    return h < 0 ? h : P->failed;
}
