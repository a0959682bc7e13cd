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
#include <math.h>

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

/* The fourth coordinate of an evolving texture: returns 0 when the texture
 * is 3-D (evolve 0), 1 with *w (w = evolve * ntime) and *wp (the w period,
 * 0 for the lattice's) set, or a negative error. */
static int evolve_w(struct ta_lower *L, const struct ta_effect *e, uint32_t *w, int *wp)
{
    const struct ta_pvalue *pv = &e->values[EVOLVE];
    double r;
    if (!pv->bound && pv->v[0] == 0)
        return 0;
    if (!L->loop) {
        *wp = 0;
        *w = ta_ir_op2(L->ir, TA_OP_MUL, ta_lower_param(L, e, EVOLVE), ta_lower_ntime(L));
        return 1;
    }
    if (pv->bound)
        return ta_lower_fail(L, TA_ERR_UNSUPPORTED,
                             "turbulence: evolve cannot be bound to time in a looping scene "
                             "(it sets the period of the noise in w)");
    r = floor(pv->v[0] + 0.5);
    if (r < 1)
        r = 1;
    *wp = (int)r;
    *w = ta_ir_op2(L->ir, TA_OP_MUL, ta_ir_const(L->ir, r), ta_lower_ntime(L));
    return 1;
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    uint32_t q = ta_ir_op2(ir, TA_OP_VADD, ta_ir_op2(ir, TA_OP_VSCALE, in, ta_lower_param(L, e, SCALE)),
                           ta_lower_vec3(L, e, OFFSET));
    uint32_t oct = ta_lower_param(L, e, OCTAVES), lac = ta_lower_param(L, e, LACUNARITY);
    uint32_t gain = ta_lower_param(L, e, GAIN), w = 0, t;
    int32_t seed = (int32_t)ta_effect_value(e, SEED);
    int wp = 0, r = evolve_w(L, e, &w, &wp);
    if (r < 0)
        return r;
    if (r) {
        uint32_t args[5];
        if (L->loop)
            lac = ta_ir_op1(ir, TA_OP_FLOOR, ta_ir_op2(ir, TA_OP_ADD, lac, ta_ir_const(ir, 0.5)));
        args[0] = q;
        args[1] = w;
        args[2] = oct;
        args[3] = lac;
        args[4] = gain;
        t = ta_ir_op(ir, TA_OP_TURB4, args, 5, seed, wp);
    } else {
        uint32_t args[4] = { q, oct, lac, gain };
        t = ta_ir_op(ir, TA_OP_TURB, args, 4, seed, 0);
    }
    *out = ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, AMPLITUDE), t);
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
};
