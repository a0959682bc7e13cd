/*
 * power.c: a gamma-like shape stage,
 *     v' = pow(clamp(v, 0, 1), exponent)
 * The value is clamped to [0,1] first, so the power is never of a negative
 * number; exponent > 1 darkens the midtones and sharpens bright features,
 * exponent < 1 brightens them. The result lies in [0,1] (0 stays 0, 1
 * stays 1). `exponent` may be bound to time.
 */
#include "effect.h"

enum { EXPONENT };

static const struct ta_param_def params[] = {
    [EXPONENT] = { "exponent", TA_PARAM_FLOAT, { 1 }, 0.001, 1000, "power the clamped value is raised to (> 0)", NULL },
};

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    uint32_t c = ta_ir_op3(ir, TA_OP_CLAMP, in, ta_ir_const(ir, 0), ta_ir_const(ir, 1));
    *out = ta_ir_op2(ir, TA_OP_POW, c, ta_lower_param(L, e, EXPONENT));
    return 0;
}

const struct ta_effect_def ta_effect_power = {
    .info = {
        .name = "power",
        .kind = TA_EFFECT_SHAPE,
        .doc = "power shape: v' = pow(clamp(v, 0, 1), exponent)",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
