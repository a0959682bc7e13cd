/*
 * hermite.c: a colour map through a Hermite curve whose tangents change
 * over time (paper sec. 2.3, the second technique: "changing the
 * interpolating function"). Colours c_0..c_{N-1} sit at values
 * v_k = k/(N-1); between neighbours each channel follows the cubic
 * Hermite curve through them with the tangents (per unit value)
 *     m_k = tension * (c_{k+1} - c_{k-1}) / (v_{k+1} - v_{k-1})
 * one-sided at the ends (m_0 = tension (c_1 - c_0)/(v_1 - v_0), likewise
 * m_{N-1}). tension 0 gives flat tangents (a smoothstep ease between
 * neighbouring colours), 1 catmull-rom tangents inside (and a straight
 * line for N = 2); binding tension to time animates the curve while it
 * keeps passing through every colour.
 *
 * Lowered to the RSL hermite spline, knots (c_0, T_0, c_1, T_1, ...), whose
 * segment k runs over [v_k, v_{k+1}] with a local parameter of unit
 * length: the knot tangents are m_k scaled by the segment length 1/(N-1),
 *     T_k = tension * (c_{k+1} - c_{k-1}) / 2,   T_0 = tension (c_1 - c_0),
 *     T_{N-1} = tension (c_{N-1} - c_{N-2}).
 */
#include "effect.h"

enum { COLORS, TENSION };

/* 2N knots must fit a spline (TA_SPLINE_MAX_KNOTS = 80). */
#define HERMITE_MAX_COLORS 32

static const struct ta_param_def params[] = {
    [COLORS] = { "colors", TA_PARAM_COLORS, { 0 }, 2, HERMITE_MAX_COLORS, "colours c_k at values k/(N-1), linear RGB", NULL },
    [TENSION] = { "tension", TA_PARAM_FLOAT, { 1 }, 0, 4, "tangent scale: 0 flat (ease), 1 catmull-rom-like, above 1 overshoots; bind to time to animate", NULL },
};

static int check(struct ta_lower *L, const struct ta_effect *e, int *param)
{
    size_t n = e->values[COLORS].ncolors;
    *param = COLORS;
    if (n < 2 || n > HERMITE_MAX_COLORS)
        return ta_lower_fail(L, TA_ERR_RANGE, "hermite.colors needs 2 to %d colours (got %zu)",
                             HERMITE_MAX_COLORS, n);
    *param = -1;
    return 0;
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    const struct ta_pvalue *pv = &e->values[COLORS];
    uint32_t args[2 * HERMITE_MAX_COLORS + 1], c[HERMITE_MAX_COLORS];
    uint32_t tension = ta_lower_param(L, e, TENSION);
    size_t n = pv->ncolors, k;

    for (k = 0; k < n; k++)
        c[k] = ta_ir_constv(ir, pv->colors[k][0], pv->colors[k][1], pv->colors[k][2]);
    args[0] = in;
    for (k = 0; k < n; k++) {
        size_t lo = k ? k - 1 : 0, hi = k + 1 < n ? k + 1 : n - 1;
        /* (c_hi - c_lo) / (hi - lo): a constant colour, then scaled by tension. */
        uint32_t d = ta_ir_op2(ir, TA_OP_VSCALE, ta_ir_op2(ir, TA_OP_VSUB, c[hi], c[lo]),
                               ta_ir_const(ir, hi - lo == 2 ? 0.5 : 1.0));
        args[2 * k + 1] = c[k];
        args[2 * k + 2] = ta_ir_op2(ir, TA_OP_VSCALE, d, tension);
    }
    *out = ta_ir_op(ir, TA_OP_SPLINEV, args, 2 * (uint32_t)n + 1, TA_SPLINE_HERMITE, 0);
    return 0;
}

const struct ta_effect_def ta_effect_hermite = {
    .info = {
        .name = "hermite",
        .kind = TA_EFFECT_COLOR,
        .doc = "colour map: a Hermite curve through the colours whose tangents scale with a time-bindable tension",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
