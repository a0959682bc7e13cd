/*
 * wood.c: wood rings about an axis. The point is jittered by vector noise
 * and its distance r from the axis line (through `center` along `axis`) is
 * measured:
 *     Q = P + turbulence * (2 * vnoise(scale * P + offset) - 1) - center
 *     r = | Q - (Q . a) a |,  a = axis / |axis|
 * and mapped through a ring profile:
 *     sine: value = 0.5 + 0.5 * sin(2 pi * rings * r + phase)
 *     saw:  value = mod(rings * r + phase / (2 pi), 1)
 * (saw grows across each ring and drops at its edge: late wood, early wood).
 * vnoise is ta_vnoise3 (op VNOISE3, three noises in [0,1]). The value lies in
 * [0,1]. r is the length of a vector (the square root of a sum of squares,
 * never of a difference), the axis is normalised once when the program is
 * built (a zero axis is refused with TA_ERR_RANGE), and the ring phase is
 * clamped to +-1e15 so that no finite point gives a NaN.
 */
#include <math.h>

#include "effect.h"
#include "texanim/noise.h"

enum { AXIS, CENTER, RINGS, TURBULENCE, SCALE, OFFSET, SEED, PHASE, PROFILE, WEIGHT };

static const char *const profile_names[] = { "sine", "saw", NULL };

static const struct ta_param_def params[] = {
    [AXIS] = { "axis", TA_PARAM_VEC3, { 0, 0, 1 }, -1e6, 1e6, "direction of the trunk (any non-zero length)", NULL },
    [CENTER] = { "center", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "a point on the axis of the trunk", NULL },
    [RINGS] = { "rings", TA_PARAM_FLOAT, { 8 }, 0, 1e4, "rings per unit of distance from the axis", NULL },
    [TURBULENCE] = { "turbulence", TA_PARAM_FLOAT, { 0.1 }, 0, 16, "largest jitter of the point by vector noise, per component", NULL },
    [SCALE] = { "scale", TA_PARAM_FLOAT, { 2 }, 1e-6, 1e6, "frequency of the jitter noise: points are multiplied by it", NULL },
    [OFFSET] = { "offset", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "added to the scaled point of the jitter noise", NULL },
    [SEED] = { "seed", TA_PARAM_INT, { 0 }, -1000000, 1000000, "integer lattice offset of the jitter noise", NULL },
    [PHASE] = { "phase", TA_PARAM_FLOAT, { 0 }, -1e4, 1e4, "ring phase in radians (2 pi: one ring; bind it to time to grow the rings)", NULL },
    [PROFILE] = { "profile", TA_PARAM_ENUM, { 0 }, 0, 1, "ring profile: a sine or a sawtooth", profile_names },
    [WEIGHT] = { "weight", TA_PARAM_FLOAT, { 1 }, -16, 16, "weight of this term in the sum of base textures", NULL },
};

#define TWO_PI 6.283185307179586

static int check(struct ta_lower *L, const struct ta_effect *e, int *param)
{
    const double *ax = e->values[AXIS].v;
    if (ax[0] == 0 && ax[1] == 0 && ax[2] == 0) {
        *param = AXIS;
        return ta_lower_fail(L, TA_ERR_RANGE, "wood: axis must not be the zero vector");
    }
    return 0;
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    const double *ax = e->values[AXIS].v;
    double m = 0, a[3], len;
    uint32_t jit, q, d, r, ph;
    int k;
    for (k = 0; k < 3; k++)
        m = fabs(ax[k]) > m ? fabs(ax[k]) : m;
    /* scale by the largest component first: no overflow or underflow */
    for (k = 0; k < 3; k++)
        a[k] = ax[k] / m;
    len = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (k = 0; k < 3; k++)
        a[k] /= len;
    q = ta_lower_point(L, e, in, SCALE, OFFSET);
    jit = ta_ir_op(ir, TA_OP_VNOISE3, &q, 1, (int32_t)ta_effect_value(e, SEED), 0);
    jit = ta_ir_op2(ir, TA_OP_VSUB, ta_ir_op2(ir, TA_OP_VSCALE, jit, ta_ir_const(ir, 2)),
                    ta_ir_constv(ir, 1, 1, 1));
    q = ta_ir_op2(ir, TA_OP_VSUB,
                  ta_ir_op2(ir, TA_OP_VADD, in,
                            ta_ir_op2(ir, TA_OP_VSCALE, jit, ta_lower_param(L, e, TURBULENCE))),
                  ta_lower_vec3(L, e, CENTER));
    {
        uint32_t av = ta_ir_constv(ir, a[0], a[1], a[2]);
        d = ta_ir_op2(ir, TA_OP_VSUB, q, ta_ir_op2(ir, TA_OP_VSCALE, av, ta_ir_op2(ir, TA_OP_DOT, q, av)));
    }
    r = ta_ir_op1(ir, TA_OP_LENGTH, d);
    if (ta_effect_value(e, PROFILE) == 1) {
        ph = ta_ir_op2(ir, TA_OP_ADD, ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, RINGS), r),
                       ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, PHASE), ta_ir_const(ir, 1 / TWO_PI)));
        ph = ta_ir_op3(ir, TA_OP_CLAMP, ph, ta_ir_const(ir, -1e15), ta_ir_const(ir, 1e15));
        *out = ta_ir_op2(ir, TA_OP_MOD, ph, ta_ir_const(ir, 1));
    } else {
        ph = ta_ir_op2(ir, TA_OP_ADD,
                       ta_ir_op2(ir, TA_OP_MUL,
                                 ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, TWO_PI), ta_lower_param(L, e, RINGS)),
                                 r),
                       ta_lower_param(L, e, PHASE));
        ph = ta_ir_op3(ir, TA_OP_CLAMP, ph, ta_ir_const(ir, -1e15), ta_ir_const(ir, 1e15));
        *out = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 0.5),
                         ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 0.5), ta_ir_op1(ir, TA_OP_SIN, ph)));
    }
    return 0;
}

const struct ta_effect_def ta_effect_wood = {
    .info = {
        .name = "wood",
        .kind = TA_EFFECT_BASE,
        .doc = "wood: rings about an axis, jittered by vector noise",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
