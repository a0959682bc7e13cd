/*
 * turbulence.c: Perlin's turbulence as a base texture,
 *     value = amplitude * turb(scale * P + offset)
 * where turb is the sum over octaves i of gain^i * |snoise(P * lacunarity^i)|
 * (ta_turbulence3, include/texanim/noise.h). The value is not clamped: it
 * lies in [0, amplitude * A], A the sum of the octave weights
 * (ta_fractal_amplitude; 1.96875 for the default 6 octaves of gain 0.5),
 * and it is 0 on the zero set of every octave's noise (the creases).
 *
 * With `evolve` non-zero the sum runs over 4-D noise (op TURB4) at
 * w = evolve * ntime, so the texture changes in place; octave i samples
 * w * lacunarity^i. evolve = 0 is the 3-D texture. In a looping scene
 * evolve is rounded to a whole number E >= 1, w = E * ntime, the noise is
 * periodic in w with period E and the lacunarity is rounded to a whole
 * number, so ntime 0 and 1 give the same texture; a bound evolve is then
 * refused (it must set a constant period).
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
    [AMPLITUDE] = { "amplitude", TA_PARAM_FLOAT, { 1 }, 0, 16, "factor of the sum: the value lies in [0, amplitude * sum of octave weights]", NULL },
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
    uint32_t q = ta_lower_point(L, e, in, SCALE, OFFSET);
    uint32_t oct = ta_lower_param(L, e, OCTAVES), lac = ta_lower_param(L, e, LACUNARITY);
    uint32_t gain = ta_lower_param(L, e, GAIN), w = 0, t;
    int32_t seed = (int32_t)ta_effect_value(e, SEED);
    int wp = 0, r = ta_lower_evolve(L, e, EVOLVE, &w, &wp);
    if (r < 0)
        return r;
    t = ta_lower_fractal(L, q, w, wp, ta_effect_max_abs(e, SCALE), oct, lac, gain, seed, TA_FRACTAL_TURB);
    *out = ta_ir_op2(L->ir, TA_OP_MUL, ta_lower_param(L, e, AMPLITUDE), t);
    return 0;
}

const struct ta_effect_def ta_effect_turbulence = {
    .info = {
        .name = "turbulence",
        .kind = TA_EFFECT_BASE,
        .doc = "turbulence: a sum of the absolute values of noise octaves, in [0, amplitude * A]",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
