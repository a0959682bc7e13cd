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
 *
 * The paper shapes the curve by "changing tangent vectors in all points":
 * `tangents` gives each knot its own scale s_k in place of the one tension
 * (which stays as the shorthand for s_k = tension at every knot), and each
 * s_k is bound to time on its own, as a FLOAT parameter is:
 *     s_k(t) = a_k + (e_k - a_k) f_k(u)
 * with a_k from `tangents`, e_k from `tangents_end` (empty: e_k = a_k, no
 * change) and f_k from `tangent_functions` (empty: identity), u the clamped
 * (or, looping, cosine-wrapped) ntime of ta_lower_timefn. T_k = s_k D_k,
 * D_k the tension-free tangent above. With `tangents` empty the IR is the
 * one-tension IR exactly (same nodes, same bits).
 */
#include "effect.h"

enum { COLORS, TENSION, TANGENTS, TANGENTS_END, TANGENT_FUNCTIONS };

/* 2N knots must fit a spline (TA_SPLINE_MAX_KNOTS = 80). */
#define HERMITE_MAX_COLORS 32

static const struct ta_param_def params[] = {
    [COLORS] = { "colors", TA_PARAM_COLORS, { 0 }, 2, HERMITE_MAX_COLORS, "colours c_k at values k/(N-1), linear RGB", NULL },
    [TENSION] = { "tension", TA_PARAM_FLOAT, { 1 }, 0, 4, "tangent scale: 0 flat (ease), 1 catmull-rom-like, above 1 overshoots; bind to time to animate", NULL },
    [TANGENTS] = { "tangents", TA_PARAM_FLOATS, { 0 }, -4, 4, "tangent scale s_k per colour at ntime 0, in place of tension; empty = tension at every colour, else one per colour", NULL },
    [TANGENTS_END] = { "tangents_end", TA_PARAM_FLOATS, { 0 }, -4, 4, "tangent scale per colour at ntime 1 (needs tangents); empty = no change over time, else one per colour", NULL },
    [TANGENT_FUNCTIONS] = { "tangent_functions", TA_PARAM_TIMEFNS, { 0 }, 0, 0, "time function f_k per colour from tangents to tangents_end; empty = all identity, else one per colour", NULL },
};

static int check(struct ta_lower *L, const struct ta_effect *e, int *param)
{
    size_t n = e->values[COLORS].ncolors;
    size_t na = e->values[TANGENTS].nlist, ne = e->values[TANGENTS_END].nlist;
    size_t nf = e->values[TANGENT_FUNCTIONS].nlist;
    *param = COLORS;
    if (n < 2 || n > HERMITE_MAX_COLORS)
        return ta_lower_fail(L, TA_ERR_RANGE, "hermite.colors needs 2 to %d colours (got %zu)",
                             HERMITE_MAX_COLORS, n);
    *param = TANGENTS;
    if (na != 0 && na != n)
        return ta_lower_fail(L, TA_ERR_RANGE, "hermite.tangents holds %zu numbers: it must be "
                             "empty or hold one per colour (%zu)", na, n);
    *param = TANGENTS_END;
    if (ne != 0 && ne != n)
        return ta_lower_fail(L, TA_ERR_RANGE, "hermite.tangents_end holds %zu numbers: it must "
                             "be empty or hold one per colour (%zu)", ne, n);
    if (ne && !na)
        return ta_lower_fail(L, TA_ERR_RANGE, "hermite.tangents_end is set but tangents is "
                             "empty: give the scales at ntime 0 too");
    *param = TANGENT_FUNCTIONS;
    if (nf != 0 && nf != n)
        return ta_lower_fail(L, TA_ERR_RANGE, "hermite.tangent_functions holds %zu time "
                             "functions: it must be empty or hold one per colour (%zu)", nf, n);
    if (nf && !ne)
        return ta_lower_fail(L, TA_ERR_RANGE, "hermite.tangent_functions is set but "
                             "tangents_end is empty: nothing changes over time");
    *param = -1;
    return 0;
}

/* The tangent scale of knot k: tension, or s_k(t) = a_k + (e_k - a_k) f_k(u). */
static uint32_t knot_scale(struct ta_lower *L, const struct ta_effect *e, size_t k,
                           uint32_t tension)
{
    const struct ta_pvalue *av = &e->values[TANGENTS], *ev = &e->values[TANGENTS_END];
    const struct ta_pvalue *fv = &e->values[TANGENT_FUNCTIONS];
    struct ta_timefn ident;
    double a, b;
    if (!av->nlist)
        return tension;
    a = av->list[k];
    b = ev->nlist ? ev->list[k] - a : 0;
    if (b == 0)
        return ta_ir_const(L->ir, a);
    ta_timefn_default(&ident);
    return ta_ir_op2(L->ir, TA_OP_ADD, ta_ir_const(L->ir, a),
                     ta_ir_op2(L->ir, TA_OP_MUL, ta_ir_const(L->ir, b),
                               ta_lower_timefn(L, fv->nlist ? &fv->fns[k] : &ident)));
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
        args[2 * k + 2] = ta_ir_op2(ir, TA_OP_VSCALE, d, knot_scale(L, e, k, tension));
    }
    *out = ta_ir_op(ir, TA_OP_SPLINEV, args, 2 * (uint32_t)n + 1, TA_SPLINE_HERMITE, 0);
    return 0;
}

const struct ta_effect_def ta_effect_hermite = {
    .info = {
        .name = "hermite",
        .kind = TA_EFFECT_COLOR,
        .doc = "colour map: a Hermite curve through the colours whose tangents scale with a time-bindable tension, or per colour",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
