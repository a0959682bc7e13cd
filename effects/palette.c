/*
 * palette.c: a colour map through one palette. Value 0 gives the first
 * colour and 1 the last; the spline runs over the palette with its end
 * colours doubled (see ta_palette_eval). Colours are linear RGB.
 */
#include "effect.h"

enum { COLORS, INTERP };

static const char *const interp_names[] = { "catmull-rom", "linear", NULL };

static const struct ta_param_def params[] = {
    [COLORS] = { "colors", TA_PARAM_COLORS, { 0 }, 1, TA_PALETTE_MAX, "the palette, linear RGB, first colour at value 0", NULL },
    [INTERP] = { "interp", TA_PARAM_ENUM, { 0 }, 0, 1, "interpolation between colours", interp_names },
};

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    const struct ta_pvalue *pv = &e->values[COLORS];
    uint32_t args[TA_PALETTE_MAX + 3];
    size_t n = pv->ncolors, k;
    int basis = ta_effect_value(e, INTERP) == 1 ? TA_SPLINE_LINEAR : TA_SPLINE_CATMULL_ROM;
    if (n == 1) {
        *out = ta_ir_constv(ir, pv->colors[0][0], pv->colors[0][1], pv->colors[0][2]);
        return 0;
    }
    args[0] = in;
    args[1] = ta_ir_constv(ir, pv->colors[0][0], pv->colors[0][1], pv->colors[0][2]);
    for (k = 0; k < n; k++)
        args[k + 2] = ta_ir_constv(ir, pv->colors[k][0], pv->colors[k][1], pv->colors[k][2]);
    args[n + 2] = args[n + 1];
    *out = ta_ir_op(ir, TA_OP_SPLINEV, args, (uint32_t)n + 3, basis, 0);
    return 0;
}

const struct ta_effect_def ta_effect_palette = {
    .info = {
        .name = "palette",
        .kind = TA_EFFECT_COLOR,
        .doc = "colour map: a catmull-rom or linear spline through one palette",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
