/*
 * remap.c: a shape stage that stretches the band [lo, hi] onto [0,1],
 *     linear: v' = clamp((v - lo) / (hi - lo), 0, 1)
 *     smooth: v' = smoothstep(lo, hi, v)   (3u^2 - 2u^3 of the linear u)
 * Values below lo give 0 and above hi give 1. lo must lie below hi at every
 * time: a range check is per parameter, so the pair is checked by the
 * effect's check hook (the loader, with the place in the file, and
 * ta_prog_create fail with TA_ERR_RANGE otherwise). For
 * bound parameters (a + b f(t), f in [0,1]) the check is exact when at most
 * one is bound or both use the same time function (hi - lo is then linear
 * in f, so its values at f = 0 and f = 1 decide), and otherwise requires
 * every value hi can take to exceed every value lo can take.
 */
#include "effect.h"

enum { LO, HI, CURVE };

static const char *const curve_names[] = { "linear", "smooth", NULL };

static const struct ta_param_def params[] = {
    [LO] = { "lo", TA_PARAM_FLOAT, { 0 }, -1e3, 1e3, "value mapped to 0 (must be below hi)", NULL },
    [HI] = { "hi", TA_PARAM_FLOAT, { 1 }, -1e3, 1e3, "value mapped to 1 (must be above lo)", NULL },
    [CURVE] = { "curve", TA_PARAM_ENUM, { 0 }, 0, 1, "the ramp between lo and hi: linear or smoothstep", curve_names },
};

static int same_fn(const struct ta_timefn *f, const struct ta_timefn *g)
{
    int k;
    if (f->kind != g->kind)
        return 0;
    if (f->kind == TA_TIMEFN_POWER)
        return f->p == g->p;
    if (f->kind != TA_TIMEFN_PIECEWISE)
        return 1;
    if (f->npoints != g->npoints)
        return 0;
    for (k = 0; k < f->npoints; k++)
        if (f->t[k] != g->t[k] || f->y[k] != g->y[k])
            return 0;
    return 1;
}

/* The value of a parameter at f = 0 (*v0) and f = 1 (*v1). */
static void ends(const struct ta_pvalue *pv, double *v0, double *v1)
{
    if (pv->bound) {
        *v0 = pv->bind.a;
        *v1 = pv->bind.a + pv->bind.b;
    } else {
        *v0 = *v1 = pv->v[0];
    }
}

static int check(struct ta_lower *L, const struct ta_effect *e, int *param)
{
    const struct ta_pvalue *pl = &e->values[LO], *ph = &e->values[HI];
    double l0, l1, h0, h1;
    int ok;
    ends(pl, &l0, &l1);
    ends(ph, &h0, &h1);
    if (!pl->bound || !ph->bound || same_fn(&pl->bind.f, &ph->bind.f))
        ok = h0 > l0 && h1 > l1;
    else
        ok = (h0 < h1 ? h0 : h1) > (l0 > l1 ? l0 : l1);
    if (ok)
        return 0;
    *param = HI;
    return ta_lower_fail(L, TA_ERR_RANGE,
                         "remap: lo must be below hi at every time (lo %g..%g, hi %g..%g)",
                         l0 < l1 ? l0 : l1, l0 > l1 ? l0 : l1, h0 < h1 ? h0 : h1,
                         h0 > h1 ? h0 : h1);
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    uint32_t lo, hi;
    lo = ta_lower_param(L, e, LO);
    hi = ta_lower_param(L, e, HI);
    if (ta_effect_value(e, CURVE) == 1)
        *out = ta_ir_op3(ir, TA_OP_SMOOTHSTEP, lo, hi, in);
    else
        *out = ta_ir_op3(ir, TA_OP_CLAMP,
                         ta_ir_op2(ir, TA_OP_DIV, ta_ir_op2(ir, TA_OP_SUB, in, lo),
                                   ta_ir_op2(ir, TA_OP_SUB, hi, lo)),
                         ta_ir_const(ir, 0), ta_ir_const(ir, 1));
    return 0;
}

const struct ta_effect_def ta_effect_remap = {
    .info = {
        .name = "remap",
        .kind = TA_EFFECT_SHAPE,
        .doc = "remap: stretch [lo, hi] onto [0,1], linearly or by smoothstep",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
