/*
 * marble.c: the classic marble solid texture (Perlin 1985): stripes across
 * `direction`, bent by turbulence,
 *     value = 0.5 + 0.5 * sin(frequency * (P . direction
 *                             + turbulence * turb(scale * P + offset)) + phase)
 * where turb is ta_turbulence3 with `octaves` octaves of lacunarity 2 and
 * gain 0.5 (op TURB). The value lies in [0,1]. Binding `phase` to time
 * makes the veins flow across the stripes (a phase of 2 pi is one stripe).
 * The sine's argument is clamped to +-1e15 first, so that no finite point
 * (however far, whose product could overflow) gives a NaN.
 */
#include "effect.h"
#include "texanim/noise.h"

enum { DIRECTION, FREQUENCY, TURBULENCE, SCALE, OFFSET, OCTAVES, SEED, PHASE, WEIGHT };

static const struct ta_param_def params[] = {
    [DIRECTION] = { "direction", TA_PARAM_VEC3, { 1, 0, 0 }, -1e6, 1e6, "the stripes run across it; its length scales the stripe frequency", NULL },
    [FREQUENCY] = { "frequency", TA_PARAM_FLOAT, { 8 }, 0, 1e4, "radians of the sine per unit along direction (2 pi: one stripe per unit)", NULL },
    [TURBULENCE] = { "turbulence", TA_PARAM_FLOAT, { 0.5 }, 0, 16, "amount of turbulence added to the position along direction", NULL },
    [SCALE] = { "scale", TA_PARAM_FLOAT, { 2 }, 1e-6, 1e6, "frequency of the turbulence: points are multiplied by it", NULL },
    [OFFSET] = { "offset", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "added to the scaled point of the turbulence", NULL },
    [OCTAVES] = { "octaves", TA_PARAM_FLOAT, { 4 }, 0, TA_MAX_OCTAVES, "octaves of the turbulence; a fraction fades the last one in", NULL },
    [SEED] = { "seed", TA_PARAM_INT, { 0 }, -1000000, 1000000, "integer lattice offset of the turbulence", NULL },
    [PHASE] = { "phase", TA_PARAM_FLOAT, { 0 }, -1e4, 1e4, "phase of the sine in radians (bind it to time to move the veins)", NULL },
    [WEIGHT] = { "weight", TA_PARAM_FLOAT, { 1 }, -16, 16, "weight of this term in the sum of base textures", NULL },
};

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    uint32_t q = ta_lower_point(L, e, in, SCALE, OFFSET);
    uint32_t oct = ta_lower_param(L, e, OCTAVES), lac = ta_ir_const(ir, 2), gain = ta_ir_const(ir, 0.5);
    uint32_t t = ta_lower_fractal(L, q, 0, 0, ta_effect_max_abs(e, SCALE), oct, lac, gain, (int32_t)ta_effect_value(e, SEED),
                                  TA_FRACTAL_TURB);
    uint32_t s = ta_ir_op2(ir, TA_OP_ADD, ta_ir_op2(ir, TA_OP_DOT, in, ta_lower_vec3(L, e, DIRECTION)),
                           ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, TURBULENCE), t));
    uint32_t a = ta_ir_op2(ir, TA_OP_ADD, ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, FREQUENCY), s),
                           ta_lower_param(L, e, PHASE));
    a = ta_ir_op3(ir, TA_OP_CLAMP, a, ta_ir_const(ir, -1e15), ta_ir_const(ir, 1e15));
    *out = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 0.5),
                     ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 0.5), ta_ir_op1(ir, TA_OP_SIN, a)));
    return 0;
}

const struct ta_effect_def ta_effect_marble = {
    .info = {
        .name = "marble",
        .kind = TA_EFFECT_BASE,
        .doc = "marble: sine stripes across a direction, bent by turbulence",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
