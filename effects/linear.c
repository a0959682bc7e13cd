/*
 * linear.c: a linear path. The point moves by
 *     P' = P + (speed * ntime) * direction
 * so the texture appears to move the opposite way, by -speed*direction
 * over the animation.
 */
#include "effect.h"

enum { DIRECTION, SPEED };

static const struct ta_param_def params[] = {
    [DIRECTION] = { "direction", TA_PARAM_VEC3, { 0, 1, 0 }, -1e6, 1e6, "direction of the point's move (the texture moves the other way)", NULL },
    [SPEED] = { "speed", TA_PARAM_FLOAT, { 1 }, -1e6, 1e6, "distance moved, in units of direction, from ntime 0 to 1", NULL },
};

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    uint32_t amount = ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, SPEED),
                                ta_ir_op(ir, TA_OP_NTIME, NULL, 0, 0, 0));
    *out = ta_ir_op2(ir, TA_OP_VADD, in,
                     ta_ir_op2(ir, TA_OP_VSCALE, ta_lower_vec3(L, e, DIRECTION), amount));
    return 0;
}

const struct ta_effect_def ta_effect_linear = {
    .info = {
        .name = "linear",
        .kind = TA_EFFECT_MOTION,
        .doc = "linear path: the point moves along a straight line as time goes on",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
