/*
 * flame.c: flame tongues for fig. 1 of the paper. A vertical envelope,
 * brightest at the foot of the flame and narrowing upward, is eaten into by
 * turbulence:
 *     h     = (A.y - base) / height           0 at the foot, 1 at the tip
 *     u     = (A.x - center) / max(width, 1e-9)
 *                                             (no u term when width is 0, unbound)
 *     env   = 1 - h - u^2                     a parabolic envelope
 *     value = clamp(env - amplitude * turb(Q), 0, 1)
 *     Q     = scale * (P'.x, P'.y / stretch, P'.z) + offset
 * where turb is ta_turbulence3 with `octaves` octaves of lacunarity 2 and
 * gain 0.5 (op TURB; with `evolve` non-zero the 4-D TURB4 at
 * w = evolve * ntime, as in the turbulence effect). P' is the moved point
 * (after the motions) and A is the point the envelope is drawn at: the
 * unmoved point P when `anchored` is 1 (the default), so that a motion
 * moves the turbulence through a flame that stays put, or P' when 0.
 * The turbulence's creases (where it is near 0) stay bright and reach above
 * the envelope's midline, its ridges cut dark gaps: tongues. Map the value
 * through a black-red-orange-yellow-white palette and move the point down
 * (e.g. a cycloid path with a downward drift, or linear with direction
 * (0,-1,0)): the texture moves up, the tongues rise and flicker.
 * The value lies in [0,1]; CLAMP also maps the overflow of far points.
 *
 * In a looping scene evolve is rounded to a whole number E >= 1 and the
 * noise made periodic in w with period E (ntime 0 and 1 agree); a bound
 * evolve is then refused.
 */
#include "effect.h"
#include "texanim/noise.h"

enum { BASE, HEIGHT, WIDTH, CENTER, AMPLITUDE, SCALE, STRETCH, OFFSET, OCTAVES, SEED, EVOLVE,
       ANCHORED, WEIGHT };

static const struct ta_param_def params[] = {
    [BASE] = { "base", TA_PARAM_FLOAT, { -1 }, -1e6, 1e6, "y of the flame's foot, where the envelope is brightest", NULL },
    [HEIGHT] = { "height", TA_PARAM_FLOAT, { 2 }, 1e-3, 1e6, "distance above the foot at which the envelope falls to 0", NULL },
    [WIDTH] = { "width", TA_PARAM_FLOAT, { 0.6 }, 0, 1e6, "half-width of the envelope at the foot (0, unbound: a sheet of fire across x)", NULL },
    [CENTER] = { "center", TA_PARAM_FLOAT, { 0 }, -1e6, 1e6, "x of the flame's axis", NULL },
    [AMPLITUDE] = { "amplitude", TA_PARAM_FLOAT, { 0.8 }, 0, 16, "how deep the turbulence cuts into the envelope", NULL },
    [SCALE] = { "scale", TA_PARAM_FLOAT, { 3 }, 1e-6, 1e6, "frequency of the turbulence: points are multiplied by it", NULL },
    [STRETCH] = { "stretch", TA_PARAM_FLOAT, { 2 }, 0.01, 100, "vertical elongation of the turbulence (its y frequency is divided by it)", NULL },
    [OFFSET] = { "offset", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "added to the scaled point of the turbulence", NULL },
    [OCTAVES] = { "octaves", TA_PARAM_FLOAT, { 5 }, 0, TA_MAX_OCTAVES, "octaves of the turbulence; a fraction fades the last one in", NULL },
    [SEED] = { "seed", TA_PARAM_INT, { 0 }, -1000000, 1000000, "integer lattice offset of the turbulence", NULL },
    [EVOLVE] = { "evolve", TA_PARAM_FLOAT, { 0 }, 0, 256, "noise cells the turbulence evolves through in place from ntime 0 to 1 (0: static 3-D)", NULL },
    [ANCHORED] = { "anchored", TA_PARAM_BOOL, { 1 }, 0, 1, "1: the envelope stays at the unmoved point, only the turbulence follows the motions", NULL },
    [WEIGHT] = { "weight", TA_PARAM_FLOAT, { 1 }, -16, 16, "weight of this term in the sum of base textures", NULL },
};

static int check(struct ta_lower *L, const struct ta_effect *e, int *param)
{
    return ta_check_evolve(L, e, EVOLVE, param);
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    uint32_t a = ta_effect_value(e, ANCHORED) != 0 ? ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0) : in;
    uint32_t h, env, q, t, w = 0;
    uint32_t oct = ta_lower_param(L, e, OCTAVES), lac = ta_ir_const(ir, 2), gain = ta_ir_const(ir, 0.5);
    int32_t seed = (int32_t)ta_effect_value(e, SEED);
    int wp = 0, r;
    h = ta_ir_op2(ir, TA_OP_DIV, ta_ir_op2(ir, TA_OP_SUB, ta_ir_op1(ir, TA_OP_VY, a), ta_lower_param(L, e, BASE)),
                  ta_lower_param(L, e, HEIGHT));
    env = ta_ir_op2(ir, TA_OP_SUB, ta_ir_const(ir, 1), h);
    if (e->values[WIDTH].bound || ta_effect_value(e, WIDTH) > 0) {
        /* a bound width may reach 0: keep the divisor positive */
        uint32_t wd = ta_ir_op2(ir, TA_OP_MAX, ta_lower_param(L, e, WIDTH), ta_ir_const(ir, 1e-9));
        uint32_t u = ta_ir_op2(ir, TA_OP_DIV,
                               ta_ir_op2(ir, TA_OP_SUB, ta_ir_op1(ir, TA_OP_VX, a), ta_lower_param(L, e, CENTER)),
                               wd);
        env = ta_ir_op2(ir, TA_OP_SUB, env, ta_ir_op2(ir, TA_OP_MUL, u, u));
    }
    q = ta_ir_op2(ir, TA_OP_VMUL, ta_ir_op2(ir, TA_OP_VSCALE, in, ta_lower_param(L, e, SCALE)),
                  ta_ir_op3(ir, TA_OP_VEC, ta_ir_const(ir, 1),
                            ta_ir_op2(ir, TA_OP_DIV, ta_ir_const(ir, 1), ta_lower_param(L, e, STRETCH)),
                            ta_ir_const(ir, 1)));
    q = ta_ir_op2(ir, TA_OP_VADD, q, ta_lower_vec3(L, e, OFFSET));
    if ((r = ta_lower_evolve(L, e, EVOLVE, &w, &wp)) < 0)
        return r;
    t = ta_lower_fractal(L, q, w, wp, ta_effect_max_abs(e, SCALE) * (ta_effect_max_abs(e, STRETCH) < 1 ? 1 / ta_effect_max_abs(e, STRETCH) : 1), oct, lac, gain, seed, TA_FRACTAL_TURB | TA_FRACTAL_WHOLE_LAC);
    *out = ta_ir_op3(ir, TA_OP_CLAMP,
                     ta_ir_op2(ir, TA_OP_SUB, env, ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, AMPLITUDE), t)),
                     ta_ir_const(ir, 0), ta_ir_const(ir, 1));
    return 0;
}

const struct ta_effect_def ta_effect_flame = {
    .info = {
        .name = "flame",
        .kind = TA_EFFECT_BASE,
        .doc = "flame: a narrowing vertical glow eaten into by turbulence (tongues of fire)",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
    .check = check,
};
