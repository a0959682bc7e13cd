/*
 * perturb.c: turbulent perturbation of the point (paper sec. 2.1: "small-
 * scale deviations are inserted by means of a turbulent distortion"; the
 * paper's sample ends with P2 += 0.05 * noise(P2)). Applied after a path:
 *     Q  = frequency P + offset
 *     P' = P + amplitude D(Q)
 * where D is chosen by `noise`:
 *     noise       s(Q) (1,1,1), s the signed noise ta_snoise3 (seed), in
 *                 [-1,1]: the paper's noise(P2), centred so the mean move
 *                 is 0
 *     vector      (s(Q, seed), s(Q, seed+101), s(Q, seed+203)): three
 *                 independent signed noises, 2 vnoise3(Q) - 1
 *     turbulence  turb(Q) (1,1,1), turb = sum over octaves i of
 *                 0.5^i |s(2^i Q, seed+i)| (ta_turbulence3 with
 *                 lacunarity 2 and gain 0.5), in [0, ~2]; the move is
 *                 never negative along (1,1,1)
 * With evolve != 0 the noise evolves in place: every s(...) above becomes
 * the 4-D signed noise with w = evolve ntime (octave i at 2^i w), so the
 * pattern of deviations changes over time instead of standing still. In
 * loop mode w = n ntime with n = evolve rounded to a whole number in
 * 1..256, and n is the noise's w period (the NOISE4/TURB4 immediate), so
 * ntime 1 gives ntime 0 again; a time binding of evolve is then rejected
 * (TA_ERR_UNSUPPORTED), since the period must be a constant.
 */
#include "effect.h"
#include "texanim/noise.h"

enum { NOISE, AMPLITUDE, FREQUENCY, OFFSET, OCTAVES, SEED, EVOLVE };

enum { D_NOISE, D_VECTOR, D_TURBULENCE };

static const char *const noise_names[] = { "noise", "vector", "turbulence", NULL };

static const struct ta_param_def params[] = {
    [NOISE] = { "noise", TA_PARAM_ENUM, { D_NOISE }, 0, 2, "noise: one signed noise along (1,1,1); vector: three signed noises; turbulence: sum of |signed noise| along (1,1,1)", noise_names },
    [AMPLITUDE] = { "amplitude", TA_PARAM_FLOAT, { 0.05 }, -1e3, 1e3, "length of the largest move, in units of the point", NULL },
    [FREQUENCY] = { "frequency", TA_PARAM_FLOAT, { 1 }, 0, 1e6, "the noise is sampled at frequency * P + offset", NULL },
    [OFFSET] = { "offset", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "added to the scaled point before the noise", NULL },
    [OCTAVES] = { "octaves", TA_PARAM_FLOAT, { 4 }, 0, TA_MAX_OCTAVES, "octaves of turbulence (lacunarity 2, gain 0.5); a fraction fades the last one in", NULL },
    [SEED] = { "seed", TA_PARAM_INT, { 0 }, -1000000, 1000000, "integer lattice offset of the noise", NULL },
    [EVOLVE] = { "evolve", TA_PARAM_FLOAT, { 0 }, 0, 256, "lattice units the noise travels along a 4th axis from ntime 0 to 1 (0: static); rounded to a whole number >= 1 in loop mode", NULL },
};

/* 2 x - 1 */
static uint32_t signed_of(struct ta_ir *ir, uint32_t x)
{
    return ta_ir_op2(ir, TA_OP_SUB, ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 2), x),
                     ta_ir_const(ir, 1));
}

static int check(struct ta_lower *L, const struct ta_effect *e, int *param)
{
    return ta_check_evolve(L, e, EVOLVE, param);
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    int kind = (int)ta_effect_value(e, NOISE);
    int seed = (int)ta_effect_value(e, SEED);
    int wperiod = 0, evolve;
    uint32_t q, w = 0, d, s;
    q = ta_lower_point(L, e, in, FREQUENCY, OFFSET);
    if ((evolve = ta_lower_evolve(L, e, EVOLVE, &w, &wperiod)) < 0)
        return evolve;
    switch (kind) {
    case D_VECTOR:
        if (evolve) {
            uint32_t c[3], a2[2] = { q, w };
            int k;
            for (k = 0; k < 3; k++)
                c[k] = signed_of(ir, ta_ir_op(ir, TA_OP_NOISE4, a2, 2,
                                              seed + (k == 0 ? 0 : k == 1 ? 101 : 203), wperiod));
            d = ta_ir_op3(ir, TA_OP_VEC, c[0], c[1], c[2]);
        } else {
            d = ta_ir_op2(ir, TA_OP_VSUB,
                          ta_ir_op2(ir, TA_OP_VSCALE, ta_ir_op(ir, TA_OP_VNOISE3, &q, 1, seed, 0),
                                    ta_ir_const(ir, 2)),
                          ta_ir_constv(ir, 1, 1, 1));
        }
        break;
    case D_TURBULENCE: {
        uint32_t oct = ta_lower_param(L, e, OCTAVES), lac = ta_ir_const(ir, 2);
        uint32_t gain = ta_ir_const(ir, 0.5);
        s = ta_lower_fractal(L, q, w, wperiod, ta_effect_max_abs(e, FREQUENCY), oct, lac, gain, seed,
                             TA_FRACTAL_TURB | TA_FRACTAL_WHOLE_LAC);
        d = ta_ir_op3(ir, TA_OP_VEC, s, s, s);
        break;
    }
    default:
        if (evolve) {
            uint32_t a2[2] = { q, w };
            s = signed_of(ir, ta_ir_op(ir, TA_OP_NOISE4, a2, 2, seed, wperiod));
        } else {
            s = ta_ir_op(ir, TA_OP_SNOISE3, &q, 1, seed, 0);
        }
        d = ta_ir_op3(ir, TA_OP_VEC, s, s, s);
        break;
    }
    *out = ta_ir_op2(ir, TA_OP_VADD, in, ta_ir_op2(ir, TA_OP_VSCALE, d, ta_lower_param(L, e, AMPLITUDE)));
    return 0;
}

const struct ta_effect_def ta_effect_perturb = {
    .info = {
        .name = "perturb",
        .kind = TA_EFFECT_MOTION,
        .doc = "turbulent perturbation: the point is pushed by noise, for natural-looking paths",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
