/*
 * terrain.c: a fractal terrain in the manner of Musgrave et al. (1989), the
 * planet of the paper's fig. 3 (sec. 2.2):
 *     value = 0.5 + 0.5 * altitude * (fbm(scale * P + offset) - sea_level)
 * where fbm is the fractal sum of ta_fbm3 (octave i at P * lacunarity^i
 * with weight gain^i; op FBM). `gain` is the paper's "amplitude multiplier
 * in the fractal loop" and `altitude` its factor of the altitude; both may
 * be bound to time (gain must be uniform, which a binding is). The value
 * lies within 0.5 +- 0.5 * altitude * (A + |sea_level|), A the sum of the
 * octave weights; 0.5 is the coastline (fbm = sea_level), so a palette that
 * turns from blue to green at 0.5 draws seas and land.
 *
 * The paper's code is
 *     alt = (1 - ntime*ntime/2) * fractal(P, 8, 2, 0.5 + ntime*0.2);
 * the `planet` preset reproduces it with octaves 8, lacunarity 2, gain bound
 * to 0.5 + 0.2 * ntime (a = 0.5, b = 0.2, f = identity: islands appear and
 * the coastline reshapes) and altitude bound to 1 - 0.5 * ntime^2 (a = 1,
 * b = -0.5, f = power with p = 2: the terrain evens out, the vegetation
 * dies), mapped through a sea-to-mountain palette on a sphere.
 */
#include "effect.h"
#include "texanim/noise.h"

enum { SCALE, OFFSET, OCTAVES, LACUNARITY, GAIN, ALTITUDE, SEA_LEVEL, SEED, WEIGHT };

static const struct ta_param_def params[] = {
    [SCALE] = { "scale", TA_PARAM_FLOAT, { 2 }, 1e-6, 1e6, "frequency: points are multiplied by it", NULL },
    [OFFSET] = { "offset", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "added to the scaled point", NULL },
    [OCTAVES] = { "octaves", TA_PARAM_FLOAT, { 8 }, 0, TA_MAX_OCTAVES, "number of octaves; a fraction fades the last one in", NULL },
    [LACUNARITY] = { "lacunarity", TA_PARAM_FLOAT, { 2 }, 1, 8, "frequency ratio of successive octaves", NULL },
    [GAIN] = { "gain", TA_PARAM_FLOAT, { 0.5 }, 0, 1, "amplitude multiplier of successive octaves (roughness)", NULL },
    [ALTITUDE] = { "altitude", TA_PARAM_FLOAT, { 1 }, 0, 16, "factor of the height above and below the sea level", NULL },
    [SEA_LEVEL] = { "sea_level", TA_PARAM_FLOAT, { 0 }, -16, 16, "fractal height that maps to 0.5 (the coastline)", NULL },
    [SEED] = { "seed", TA_PARAM_INT, { 0 }, -1000000, 1000000, "integer lattice offset", NULL },
    [WEIGHT] = { "weight", TA_PARAM_FLOAT, { 1 }, -16, 16, "weight of this term in the sum of base textures", NULL },
};

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    uint32_t q = ta_lower_point(L, e, in, SCALE, OFFSET);
    uint32_t oct = ta_lower_param(L, e, OCTAVES), lac = ta_lower_param(L, e, LACUNARITY);
    uint32_t gain = ta_lower_param(L, e, GAIN);
    uint32_t f = ta_lower_fractal(L, q, 0, 0, ta_effect_max_abs(e, SCALE), oct, lac, gain, (int32_t)ta_effect_value(e, SEED), 0);
    uint32_t h = ta_ir_op2(ir, TA_OP_SUB, f, ta_lower_param(L, e, SEA_LEVEL));
    *out = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 0.5),
                     ta_ir_op2(ir, TA_OP_MUL,
                               ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 0.5),
                                         ta_lower_param(L, e, ALTITUDE)),
                               h));
    return 0;
}

const struct ta_effect_def ta_effect_terrain = {
    .info = {
        .name = "terrain",
        .kind = TA_EFFECT_BASE,
        .doc = "fractal terrain (Musgrave): 0.5 + 0.5 * altitude * (fbm - sea_level)",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
