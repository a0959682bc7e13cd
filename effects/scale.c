/*
 * scale.c: a linear shape stage (one g_i of eq. 3-4),
 *     v' = offset + factor * v
 * Binding `factor` to a time function is eq. 4's f(t) g_i(...): e.g. the
 * planet's altitude factor (1 - ntime^2/2) is factor bound to a = 1,
 * b = -0.5, f = power with p = 2, applied after a terrain term with
 * altitude 1; binding offset as well, to 0.5 - 0.5 * factor = 0.25 ntime^2
 * (a = 0, b = 0.25, f = power with p = 2), keeps the coastline at 0.5.
 */
#include "effect.h"

enum { FACTOR, OFFSET };

static const struct ta_param_def params[] = {
    [FACTOR] = { "factor", TA_PARAM_FLOAT, { 1 }, -1e3, 1e3, "multiplies the value", NULL },
    [OFFSET] = { "offset", TA_PARAM_FLOAT, { 0 }, -1e3, 1e3, "added after the multiplication", NULL },
};

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    *out = ta_ir_op2(ir, TA_OP_ADD, ta_lower_param(L, e, OFFSET),
                     ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, FACTOR), in));
    return 0;
}

const struct ta_effect_def ta_effect_scale = {
    .info = {
        .name = "scale",
        .kind = TA_EFFECT_SHAPE,
        .doc = "linear shape: v' = offset + factor * v",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
