/*
 * helix.c: a helical path (paper sec. 2.1, after Ebert et al.). Every point
 * moves by the same offset, which runs along a helix about `axis`:
 *     a        = axis / |axis|                 ((0,1,0) when axis is zero)
 *     theta(t) = 2 pi periods t + phase
 *     c(th)    = cos(th) e1 + sin(th) e2
 *     P'       = P + rise t a + radius (c(theta(t)) - c(phase))
 * with t = ntime, so the offset is exactly zero at ntime 0. (e1, e2, a) is
 * a right-handed orthonormal frame fixed when the scene is lowered: e1 is
 * the coordinate axis x, y or z (the first on a tie) along which |a| has
 * its smallest component, made perpendicular to a and normalised, and
 * e2 = a x e1. For the default axis (0,1,0): e1 = (1,0,0), e2 = (0,0,-1).
 * The texture appears to move along the opposite helix.
 *
 * The offset is the same for every point, so the helix has no centre: only
 * its direction, radius, pitch and phase matter.
 *
 * Loop mode: periods is rounded to the nearest integer (floor(periods +
 * 0.5)) and rise is ignored (taken as 0), so ntime 1 gives the offset of
 * ntime 0 again.
 */
#include <math.h>

#include "effect.h"

enum { AXIS, RADIUS, PERIODS, RISE, PHASE };

static const struct ta_param_def params[] = {
    [AXIS] = { "axis", TA_PARAM_VEC3, { 0, 1, 0 }, -1e6, 1e6, "direction of the helix axis (normalised; a zero vector means (0,1,0))", NULL },
    [RADIUS] = { "radius", TA_PARAM_FLOAT, { 0.1 }, 0, 1e6, "radius of the helix", NULL },
    [PERIODS] = { "periods", TA_PARAM_FLOAT, { 1 }, -1e4, 1e4, "turns about the axis from ntime 0 to 1 (negative: the other way); rounded in loop mode", NULL },
    [RISE] = { "rise", TA_PARAM_FLOAT, { 1 }, -1e6, 1e6, "distance moved along the axis from ntime 0 to 1; ignored (0) in loop mode", NULL },
    [PHASE] = { "phase", TA_PARAM_FLOAT, { 0 }, -1e3, 1e3, "angle on the helix at ntime 0, in radians", NULL },
};



/* cos(th) e1 + sin(th) e2 */
static uint32_t circle(struct ta_ir *ir, uint32_t e1, uint32_t e2, uint32_t th)
{
    return ta_ir_op2(ir, TA_OP_VADD, ta_ir_op2(ir, TA_OP_VSCALE, e1, ta_ir_op1(ir, TA_OP_COS, th)),
                     ta_ir_op2(ir, TA_OP_VSCALE, e2, ta_ir_op1(ir, TA_OP_SIN, th)));
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    static const double yaxis[3] = { 0, 1, 0 };
    struct ta_ir *ir = L->ir;
    double a[3], e1[3], e2[3];
    uint32_t t = ta_lower_ntime(L), ve1, ve2, periods, phase, theta, off;
    ta_unit3(e->values[AXIS].v, yaxis, a);
    ta_frame3(a, e1, e2);
    ve1 = ta_ir_constv(ir, e1[0], e1[1], e1[2]);
    ve2 = ta_ir_constv(ir, e2[0], e2[1], e2[2]);
    periods = ta_lower_param(L, e, PERIODS);
    if (L->loop)
        periods = ta_ir_op1(ir, TA_OP_FLOOR, ta_ir_op2(ir, TA_OP_ADD, periods, ta_ir_const(ir, 0.5)));
    phase = ta_lower_param(L, e, PHASE);
    theta = ta_ir_op2(ir, TA_OP_ADD,
                      ta_ir_op2(ir, TA_OP_MUL,
                                ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 6.283185307179586), periods),
                                t),
                      phase);
    off = ta_ir_op2(ir, TA_OP_VSCALE,
                    ta_ir_op2(ir, TA_OP_VSUB, circle(ir, ve1, ve2, theta), circle(ir, ve1, ve2, phase)),
                    ta_lower_param(L, e, RADIUS));
    if (!L->loop)
        off = ta_ir_op2(ir, TA_OP_VADD, off,
                        ta_ir_op2(ir, TA_OP_VSCALE, ta_ir_constv(ir, a[0], a[1], a[2]),
                                  ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, RISE), t)));
    *out = ta_ir_op2(ir, TA_OP_VADD, in, off);
    return 0;
}

const struct ta_effect_def ta_effect_helix = {
    .info = {
        .name = "helix",
        .kind = TA_EFFECT_MOTION,
        .doc = "helical path: the point circles an axis while it moves along it",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
