/*
 * noise.c: the reference noise as a base texture,
 *     value = noise(scale * P + offset)
 * with the 3-D noise of include/texanim/noise.h (op NOISE3), in [0,1] and
 * 0.5 at lattice points.
 *
 * With `evolve` non-zero the value is the 4-D noise (op NOISE4) at
 * w = evolve * ntime: the pattern changes in place, passing through evolve
 * lattice cells of w from ntime 0 to 1. evolve = 0 is the 3-D noise (the
 * 4-D noise at w = 0 is a different pattern). In a looping scene evolve is
 * rounded to a whole number E >= 1, w = E * ntime and the noise is periodic
 * in w with period E, so ntime 0 and 1 give the same texture; a bound evolve
 * is then refused (it must set a constant period).
 */
#include "effect.h"
#include "texanim/noise.h"

enum { SCALE, OFFSET, SEED, EVOLVE, WEIGHT };

static const struct ta_param_def params[] = {
    [SCALE] = { "scale", TA_PARAM_FLOAT, { 4 }, 1e-6, 1e6, "frequency: points are multiplied by it", NULL },
    [OFFSET] = { "offset", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "added to the scaled point", NULL },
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
    int32_t seed = (int32_t)ta_effect_value(e, SEED);
    uint32_t w = 0;
    int wp = 0, r = ta_lower_evolve(L, e, EVOLVE, &w, &wp);
    if (r < 0)
        return r;
    if (r) {
        uint32_t args[2] = { q, w };
        *out = ta_ir_op(ir, TA_OP_NOISE4, args, 2, seed, wp);
    } else {
        *out = ta_ir_op(ir, TA_OP_NOISE3, &q, 1, seed, 0);
    }
    return 0;
}

const struct ta_effect_def ta_effect_noise = {
    .info = {
        .name = "noise",
        .kind = TA_EFFECT_BASE,
        .doc = "gradient noise in [0,1], optionally evolving in place (4-D)",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
