/*
 * palettes.c: a colour map whose palette changes over time (paper sec. 2.3,
 * eq. 5). K = 2..4 palettes of the same N colours; knot i of the active
 * palette follows
 *     s_i = w_i * f_i(ntime)                    (w_i in [0,1], f_i bijective)
 * and, with K = 2 and `between` mix, exactly eq. 5:
 *     C_i = (1 - s_i) C_i^0 + s_i C_i^1.
 * With more palettes s_i in [0,1] is split into K-1 equal segments:
 *     j = min(floor(s_i (K-1)), K-2), u = s_i (K-1) - j,
 *     C_i = (1 - u) P_j + u P_{j+1}             (mix)
 * with u replaced by u^2 (3 - 2u) for smoothstep; `spline` runs a
 * catmull-rom spline through the K palettes' i-th colours (ends doubled)
 * at s_i. The colour is then the palette spline over the active palette,
 * ends doubled, like `palette`: SPLINEV(interp, value, C_0, C_0, ...,
 * C_{N-1}, C_{N-1}). Everything but the outer spline's value is uniform
 * (it depends on time only), so a per-frame fold makes the knots
 * constants.
 */
#include <string.h>

#include "effect.h"

enum { PALETTE1, PALETTE2, PALETTE3, PALETTE4, BETWEEN, INTERP, WEIGHTS, FUNCTIONS };
enum { BETWEEN_MIX, BETWEEN_SMOOTHSTEP, BETWEEN_SPLINE };

static const char *const between_names[] = { "mix", "smoothstep", "spline", NULL };
static const char *const interp_names[] = { "catmull-rom", "linear", NULL };

static const struct ta_param_def params[] = {
    [PALETTE1] = { "palette1", TA_PARAM_COLORS, { 0 }, 1, TA_PALETTE_MAX, "the palette at s = 0 (first frame), linear RGB, first colour at value 0", NULL },
    [PALETTE2] = { "palette2", TA_PARAM_COLORS, { 0 }, 1, TA_PALETTE_MAX, "the second palette (the last one when palette3 is empty), same size as palette1", NULL },
    [PALETTE3] = { "palette3", TA_PARAM_COLORS, { 0 }, 0, TA_PALETTE_MAX, "optional third palette (empty = absent), same size as palette1", NULL },
    [PALETTE4] = { "palette4", TA_PARAM_COLORS, { 0 }, 0, TA_PALETTE_MAX, "optional fourth palette (empty = absent; needs palette3), same size as palette1", NULL },
    [BETWEEN] = { "between", TA_PARAM_ENUM, { 0 }, 0, 2, "interpolation between palettes over time", between_names },
    [INTERP] = { "interp", TA_PARAM_ENUM, { 0 }, 0, 1, "interpolation between the colours of the active palette", interp_names },
    [WEIGHTS] = { "weights", TA_PARAM_FLOATS, { 0 }, 0, 1, "weight w_i per colour (eq. 5), in [0,1]; empty = all 1, else one per colour", NULL },
    [FUNCTIONS] = { "functions", TA_PARAM_TIMEFNS, { 0 }, 0, 0, "bijective time function f_i per colour (eq. 5); empty = all identity, else one per colour", NULL },
};

static uint32_t color_node(struct ta_ir *ir, const double c[3])
{
    return ta_ir_constv(ir, c[0], c[1], c[2]);
}

/* The colour c[j] for a uniform segment index j in 0..m-1 (an integral
 * float), chosen per component with SELLT. */
static uint32_t select_color(struct ta_ir *ir, uint32_t j, const uint32_t *c, size_t m)
{
    uint32_t comp[3];
    int ch;
    for (ch = 0; ch < 3; ch++) {
        enum ta_op get = ch == 0 ? TA_OP_VX : (ch == 1 ? TA_OP_VY : TA_OP_VZ);
        uint32_t r = ta_ir_op1(ir, get, c[m - 1]);
        size_t q;
        for (q = m - 1; q-- > 0;) {
            uint32_t sel[4] = { j, ta_ir_const(ir, (double)q + 0.5), ta_ir_op1(ir, get, c[q]), r };
            r = ta_ir_op(ir, TA_OP_SELLT, sel, 4, 0, 0);
        }
        comp[ch] = r;
    }
    return ta_ir_op3(ir, TA_OP_VEC, comp[0], comp[1], comp[2]);
}

/* Colour i of the active palette for the uniform blend parameter s. */
static uint32_t blend(struct ta_ir *ir, const struct ta_pvalue *const *pal, size_t np, size_t i,
                      uint32_t s, int between)
{
    uint32_t c[4], a, b, u;
    size_t k;
    for (k = 0; k < np; k++)
        c[k] = color_node(ir, pal[k]->colors[i]);
    if (between == BETWEEN_SPLINE) {
        uint32_t args[4 + 3];
        args[0] = s;
        args[1] = c[0];
        for (k = 0; k < np; k++)
            args[k + 2] = c[k];
        args[np + 2] = c[np - 1];
        return ta_ir_op(ir, TA_OP_SPLINEV, args, (uint32_t)np + 3, TA_SPLINE_CATMULL_ROM, 0);
    }
    if (np == 2) {
        a = c[0];
        b = c[1];
        u = s;
    } else {
        uint32_t x = ta_ir_op2(ir, TA_OP_MUL, s, ta_ir_const(ir, (double)(np - 1)));
        uint32_t j = ta_ir_op3(ir, TA_OP_CLAMP, ta_ir_op1(ir, TA_OP_FLOOR, x), ta_ir_const(ir, 0),
                               ta_ir_const(ir, (double)(np - 2)));
        u = ta_ir_op2(ir, TA_OP_SUB, x, j);
        a = select_color(ir, j, c, np - 1);
        b = select_color(ir, j, c + 1, np - 1);
    }
    if (between == BETWEEN_SMOOTHSTEP)
        u = ta_ir_op2(ir, TA_OP_MUL, ta_ir_op2(ir, TA_OP_MUL, u, u),
                      ta_ir_op2(ir, TA_OP_SUB, ta_ir_const(ir, 3),
                                ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 2), u)));
    /* VMIX is a*(1-u) + b*u: exactly (1-u)*a + u*b, i.e. eq. 5. */
    return ta_ir_op3(ir, TA_OP_VMIX, a, b, u);
}

static int check(struct ta_lower *L, const struct ta_effect *e, int *param)
{
    const struct ta_pvalue *pal[4];
    const struct ta_pvalue *wv = &e->values[WEIGHTS], *fv = &e->values[FUNCTIONS];
    size_t n, np, k, i;

    for (k = 0; k < 4; k++)
        pal[k] = &e->values[PALETTE1 + k];
    n = pal[0]->ncolors;
    *param = PALETTE1;
    if (n < 1 || n > TA_PALETTE_MAX)
        return ta_lower_fail(L, TA_ERR_RANGE, "palettes.palette1 needs 1 to %d colours (got %zu)",
                             TA_PALETTE_MAX, n);
    *param = PALETTE4;
    if (pal[3]->ncolors && !pal[2]->ncolors)
        return ta_lower_fail(L, TA_ERR_RANGE,
                             "palettes.palette4 is set but palette3 is empty: palettes are "
                             "used in order");
    np = pal[2]->ncolors ? (pal[3]->ncolors ? 4 : 3) : 2;
    for (k = 1; k < np; k++) {
        *param = (int)(PALETTE1 + k);
        if (pal[k]->ncolors != n)
            return ta_lower_fail(L, TA_ERR_RANGE,
                                 "palettes.palette%zu has %zu colours but palette1 has %zu: "
                                 "every palette needs the same number of colours",
                                 k + 1, pal[k]->ncolors, n);
    }
    *param = WEIGHTS;
    if (wv->nlist != 0 && wv->nlist != n)
        return ta_lower_fail(L, TA_ERR_RANGE,
                             "palettes.weights holds %zu numbers: it must be empty or hold one "
                             "per colour (%zu)", wv->nlist, n);
    *param = FUNCTIONS;
    if (fv->nlist != 0 && fv->nlist != n)
        return ta_lower_fail(L, TA_ERR_RANGE,
                             "palettes.functions holds %zu time functions: it must be empty or "
                             "hold one per colour (%zu)", fv->nlist, n);
    for (i = 0; i < fv->nlist; i++) {
        struct ta_error e2;
        memset(&e2, 0, sizeof(e2));
        if (ta_timefn_check_bijective(&fv->fns[i], &e2) < 0)
            return ta_lower_fail(L, TA_ERR_RANGE,
                                 "palettes.functions[%zu]: the time function of knot %zu must "
                                 "be a bijection of [0,1] (eq. 5): %s", i, i, e2.msg);
    }
    *param = -1;
    return 0;
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    const struct ta_pvalue *pal[4];
    const struct ta_pvalue *wv = &e->values[WEIGHTS], *fv = &e->values[FUNCTIONS];
    uint32_t args[TA_PALETTE_MAX + 3];
    struct ta_timefn ident;
    size_t n, np, k, i;
    int between = (int)ta_effect_value(e, BETWEEN);
    int basis = ta_effect_value(e, INTERP) == 1 ? TA_SPLINE_LINEAR : TA_SPLINE_CATMULL_ROM;

    for (k = 0; k < 4; k++)
        pal[k] = &e->values[PALETTE1 + k];
    n = pal[0]->ncolors;
    np = pal[2]->ncolors ? (pal[3]->ncolors ? 4 : 3) : 2;
    ta_timefn_default(&ident);
    for (i = 0; i < n; i++) {
        uint32_t s = ta_lower_timefn(L, fv->nlist ? &fv->fns[i] : &ident);
        if (wv->nlist)
            s = ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, wv->list[i]), s);
        args[i + 2] = blend(ir, pal, np, i, s, between);
    }
    if (n == 1) {
        *out = args[2];
        return 0;
    }
    args[0] = in;
    args[1] = args[2];
    args[n + 2] = args[n + 1];
    *out = ta_ir_op(ir, TA_OP_SPLINEV, args, (uint32_t)n + 3, basis, 0);
    return 0;
}

const struct ta_effect_def ta_effect_palettes = {
    .info = {
        .name = "palettes",
        .kind = TA_EFFECT_COLOR,
        .doc = "colour map: animation between 2 to 4 palettes (eq. 5), mixed, smoothstepped or splined over time",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
