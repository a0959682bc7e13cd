/*
 * fbm.c: fractional Brownian motion, the base texture
 *     value = 0.5 + 0.5 * amplitude * fbm(scale * P + offset)
 * where fbm is the sum of ta_fbm3 (include/texanim/noise.h). |fbm| is at
 * most the sum of the octave weights A, so the value lies within
 * 0.5 +- 0.5 * amplitude * A; colour maps clamp their argument to [0,1].
 *
 * With `evolve` non-zero the sum runs over 4-D noise instead (op FBM4) at
 * w = evolve * ntime: the clouds change in place as time goes on, evolve
 * lattice cells of w from ntime 0 to 1 (octave i samples w * lacunarity^i,
 * like the point). evolve = 0 is the 3-D texture (the 4-D noise at w = 0 is
 * a different noise). In a looping scene evolve is rounded to a whole
 * number E >= 1, w = E * ntime and the noise is made periodic in w with
 * period E; the lacunarity is rounded to a whole number too (so every
 * octave's w, E * lacunarity^i at ntime 1, is a whole number of periods):
 * ntime 0 and 1 then give the same texture. A bound evolve is not allowed
 * in a looping scene (it must set a constant period).
 */
#include "effect.h"
#include "texanim/noise.h"

enum { SCALE, OFFSET, OCTAVES, LACUNARITY, GAIN, AMPLITUDE, SEED, EVOLVE, WEIGHT };

static const struct ta_param_def params[] = {
    [SCALE] = { "scale", TA_PARAM_FLOAT, { 4 }, 1e-6, 1e6, "frequency: points are multiplied by it", NULL },
    [OFFSET] = { "offset", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "added to the scaled point", NULL },
    [OCTAVES] = { "octaves", TA_PARAM_FLOAT, { 6 }, 0, TA_MAX_OCTAVES, "number of octaves; a fraction fades the last one in", NULL },
    [LACUNARITY] = { "lacunarity", TA_PARAM_FLOAT, { 2 }, 1, 8, "frequency ratio of successive octaves", NULL },
    [GAIN] = { "gain", TA_PARAM_FLOAT, { 0.5 }, 0, 1, "amplitude ratio of successive octaves", NULL },
    [AMPLITUDE] = { "amplitude", TA_PARAM_FLOAT, { 1 }, 0, 16, "contrast of the value around 0.5", NULL },
    [SEED] = { "seed", TA_PARAM_INT, { 0 }, -1000000, 1000000, "integer lattice offset", NULL },
    [EVOLVE] = { "evolve", TA_PARAM_FLOAT, { 0 }, 0, 256, "noise cells the texture evolves through in place from ntime 0 to 1 (0: static 3-D noise)", NULL },
    [WEIGHT] = { "weight", TA_PARAM_FLOAT, { 1 }, -16, 16, "weight of this term in the sum of base textures", NULL },
};

static int check(struct ta_lower *L, const struct ta_effect *e, int *param)
{
    return ta_check_evolve(L, e, EVOLVE, param);
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    uint32_t q = ta_lower_point(L, e, in, SCALE, OFFSET);
    uint32_t oct = ta_lower_param(L, e, OCTAVES), lac = ta_lower_param(L, e, LACUNARITY);
    uint32_t gain = ta_lower_param(L, e, GAIN), w = 0, f;
    int32_t seed = (int32_t)ta_effect_value(e, SEED);
    int wp = 0, r = ta_lower_evolve(L, e, EVOLVE, &w, &wp);
    if (r < 0)
        return r;
    f = ta_lower_fractal(L, q, w, wp, ta_effect_max_abs(e, SCALE), oct, lac, gain, seed, 0);
    *out = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 0.5),
                     ta_ir_op2(ir, TA_OP_MUL,
                               ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 0.5),
                                         ta_lower_param(L, e, AMPLITUDE)),
                               f));
    return 0;
}

const struct ta_effect_def ta_effect_fbm = {
    .info = {
        .name = "fbm",
        .kind = TA_EFFECT_BASE,
        .doc = "fractional Brownian motion: a sum of noise octaves",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
