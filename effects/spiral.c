/*
 * spiral.c: a spiral (vortex) path (paper sec. 2.1). Points turn about an
 * axis through `center` by an angle that is largest on the axis and falls
 * off with the distance r from it, and may drift in or out:
 *     a        = axis / |axis|                ((0,0,1) when axis is zero)
 *     d        = P - center
 *     x1 = d.e1, x2 = d.e2,   r^2 = x1^2 + x2^2
 *     fall     = 1 / (1 + r^2 / radius^2)        (1 on the axis, 1/2 at r = radius)
 *     angle    = 2 pi turns T fall
 *     k        = exp(drift T fall)
 *     x1' = k (x1 cos(angle) + x2 sin(angle))
 *     x2' = k (x2 cos(angle) - x1 sin(angle))
 *     P'       = P + (x1' - x1) e1 + (x2' - x2) e2
 * that is, the point turns by -angle about a (right-handed) so the texture
 * appears to swirl by +angle, counter-clockwise seen from the tip of a.
 * With drift > 0 points move outward, so the texture is drawn in towards
 * the axis (a draining whirlpool); drift < 0 pushes it out. The distance
 * along the axis is kept. No division by r: the axis is a regular point.
 * (e1, e2, a) is the frame of helix.c: e1 is the coordinate axis (x, y, z,
 * first on a tie) with the smallest |component| of a, made perpendicular
 * to a and normalised, e2 = a x e1; for the default axis e1 = x, e2 = y.
 *
 * Time: T = ntime. In loop mode a whole number of turns brings back only
 * the points where fall = 1, so the vortex instead winds up and unwinds:
 * T = (1 - cos(2 pi ntime)) / 2, which is 0 at ntime 0 and 1 and 1 at
 * ntime 0.5 (turns is not rounded).
 */
#include <math.h>

#include "effect.h"

enum { AXIS, CENTER, TURNS, RADIUS, DRIFT };

static const struct ta_param_def params[] = {
    [AXIS] = { "axis", TA_PARAM_VEC3, { 0, 0, 1 }, -1e6, 1e6, "direction of the vortex axis (normalised; a zero vector means (0,0,1))", NULL },
    [CENTER] = { "center", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "a point on the vortex axis", NULL },
    [TURNS] = { "turns", TA_PARAM_FLOAT, { 1 }, -1e3, 1e3, "turns of the texture on the axis from ntime 0 to 1 (loop mode: at ntime 0.5)", NULL },
    [RADIUS] = { "radius", TA_PARAM_FLOAT, { 0.5 }, 1e-6, 1e6, "distance from the axis where the swirl is half as strong", NULL },
    [DRIFT] = { "drift", TA_PARAM_FLOAT, { 0 }, -10, 10, "radial drift: points move out by the factor exp(drift*T*fall), in when negative", NULL },
};



static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    static const double zaxis[3] = { 0, 0, 1 };
    struct ta_ir *ir = L->ir;
    struct ta_timefn id;
    double a[3], e1[3], e2[3];
    uint32_t t, ve1, ve2, d, x1, x2, r2, rad, fall, ang, c, s, n1, n2;
    ta_unit3(e->values[AXIS].v, zaxis, a);
    ta_frame3(a, e1, e2);
    ve1 = ta_ir_constv(ir, e1[0], e1[1], e1[2]);
    ve2 = ta_ir_constv(ir, e2[0], e2[1], e2[2]);
    if (L->loop) {
        ta_timefn_default(&id);
        t = ta_lower_timefn(L, &id); /* (1 - cos(2 pi ntime)) / 2 */
    } else {
        t = ta_lower_ntime(L);
    }
    d = ta_ir_op2(ir, TA_OP_VSUB, in, ta_lower_vec3(L, e, CENTER));
    x1 = ta_ir_op2(ir, TA_OP_DOT, d, ve1);
    x2 = ta_ir_op2(ir, TA_OP_DOT, d, ve2);
    r2 = ta_ir_op2(ir, TA_OP_ADD, ta_ir_op2(ir, TA_OP_MUL, x1, x1), ta_ir_op2(ir, TA_OP_MUL, x2, x2));
    rad = ta_lower_param(L, e, RADIUS);
    fall = ta_ir_op2(ir, TA_OP_DIV, ta_ir_const(ir, 1),
                     ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 1),
                               ta_ir_op2(ir, TA_OP_DIV, r2, ta_ir_op2(ir, TA_OP_MUL, rad, rad))));
    ang = ta_ir_op2(ir, TA_OP_MUL,
                    ta_ir_op2(ir, TA_OP_MUL,
                              ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 6.283185307179586),
                                        ta_lower_param(L, e, TURNS)),
                              t),
                    fall);
    c = ta_ir_op1(ir, TA_OP_COS, ang);
    s = ta_ir_op1(ir, TA_OP_SIN, ang);
    n1 = ta_ir_op2(ir, TA_OP_ADD, ta_ir_op2(ir, TA_OP_MUL, x1, c), ta_ir_op2(ir, TA_OP_MUL, x2, s));
    n2 = ta_ir_op2(ir, TA_OP_SUB, ta_ir_op2(ir, TA_OP_MUL, x2, c), ta_ir_op2(ir, TA_OP_MUL, x1, s));
    if (e->values[DRIFT].bound || ta_effect_value(e, DRIFT) != 0) {
        uint32_t k = ta_ir_op1(ir, TA_OP_EXP,
                               ta_ir_op2(ir, TA_OP_MUL,
                                         ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, DRIFT), t),
                                         fall));
        n1 = ta_ir_op2(ir, TA_OP_MUL, k, n1);
        n2 = ta_ir_op2(ir, TA_OP_MUL, k, n2);
    }
    *out = ta_ir_op2(ir, TA_OP_VADD, in,
                     ta_ir_op2(ir, TA_OP_VADD,
                               ta_ir_op2(ir, TA_OP_VSCALE, ve1, ta_ir_op2(ir, TA_OP_SUB, n1, x1)),
                               ta_ir_op2(ir, TA_OP_VSCALE, ve2, ta_ir_op2(ir, TA_OP_SUB, n2, x2))));
    return 0;
}

const struct ta_effect_def ta_effect_spiral = {
    .info = {
        .name = "spiral",
        .kind = TA_EFFECT_MOTION,
        .doc = "spiral (vortex) path: points turn about an axis, fastest near it",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
