/*
 * cycloid.c: the cycloidal path of the paper's sample (sec. 2.1):
 *     angle = 2 pi periods ntime
 *     P'    = P - ( radius_x (1 - k cos(angle)) e1
 *                 + radius_y (phase_y - k sin(angle)) e2
 *                 - rise ntime a )
 * where a = axis / |axis| ((0,0,1) when axis is zero) and (e1, e2, a) is
 * the frame of helix.c (e1 the coordinate axis with the smallest |a_k|,
 * first on a tie, made perpendicular to a and normalised; e2 = a x e1).
 * For the default axis (0,0,1) the frame is x, y, z exactly, and the
 * defaults (periods 3, radius_x = radius_y = 0.05, k = 0.2, phase_y = 0,
 * rise 0.5) give the paper's code
 *     angle = 6 * PI * ntime;
 *     P2 -= (0.05 * (1 - 0.2 * cos(angle)), 0.05 * (fi - 0.2 * sin(angle)), -0.5 * ntime);
 * with fi = phase_y. The point circles across the axis on an ellipse of
 * semi-axes k radius_x and k radius_y, centred at -(radius_x e1 +
 * radius_y phase_y e2), while it moves along the axis (the paper calls the
 * path a cycloid). At ntime 0 the point is moved by -(radius_x (1 - k) e1
 * + radius_y phase_y e2).
 *
 * Loop mode: periods is rounded to the nearest integer (floor(periods +
 * 0.5)) and rise is ignored (taken as 0), so ntime 1 gives ntime 0 again.
 */
#include <math.h>

#include "effect.h"

enum { AXIS, PERIODS, RADIUS_X, RADIUS_Y, K, PHASE_Y, RISE };

static const struct ta_param_def params[] = {
    [AXIS] = { "axis", TA_PARAM_VEC3, { 0, 0, 1 }, -1e6, 1e6, "direction of the linear move (normalised; a zero vector means (0,0,1)); the loops lie across it", NULL },
    [PERIODS] = { "periods", TA_PARAM_FLOAT, { 3 }, -1e4, 1e4, "loops of the cycloid from ntime 0 to 1; rounded in loop mode", NULL },
    [RADIUS_X] = { "radius_x", TA_PARAM_FLOAT, { 0.05 }, 0, 1e6, "size of the path along e1 (x for the default axis)", NULL },
    [RADIUS_Y] = { "radius_y", TA_PARAM_FLOAT, { 0.05 }, 0, 1e6, "size of the path along e2 (y for the default axis)", NULL },
    [K] = { "k", TA_PARAM_FLOAT, { 0.2 }, -1e3, 1e3, "radius of the circling, in units of radius_x and radius_y", NULL },
    [PHASE_Y] = { "phase_y", TA_PARAM_FLOAT, { 0 }, -1e6, 1e6, "the paper's fi: a constant shift along e2, in units of radius_y", NULL },
    [RISE] = { "rise", TA_PARAM_FLOAT, { 0.5 }, -1e6, 1e6, "distance moved along the axis from ntime 0 to 1; ignored (0) in loop mode", NULL },
};



static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    static const double zaxis[3] = { 0, 0, 1 };
    struct ta_ir *ir = L->ir;
    double a[3], e1[3], e2[3];
    uint32_t t = ta_lower_ntime(L), periods, angle, k, u1, u2, v;
    ta_unit3(e->values[AXIS].v, zaxis, a);
    ta_frame3(a, e1, e2);
    periods = ta_lower_param(L, e, PERIODS);
    if (L->loop)
        periods = ta_ir_op1(ir, TA_OP_FLOOR, ta_ir_op2(ir, TA_OP_ADD, periods, ta_ir_const(ir, 0.5)));
    angle = ta_ir_op2(ir, TA_OP_MUL,
                      ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 6.283185307179586), periods), t);
    k = ta_lower_param(L, e, K);
    /* radius_x (1 - k cos(angle)), radius_y (phase_y - k sin(angle)) */
    u1 = ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, RADIUS_X),
                   ta_ir_op2(ir, TA_OP_SUB, ta_ir_const(ir, 1),
                             ta_ir_op2(ir, TA_OP_MUL, k, ta_ir_op1(ir, TA_OP_COS, angle))));
    u2 = ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, RADIUS_Y),
                   ta_ir_op2(ir, TA_OP_SUB, ta_lower_param(L, e, PHASE_Y),
                             ta_ir_op2(ir, TA_OP_MUL, k, ta_ir_op1(ir, TA_OP_SIN, angle))));
    v = ta_ir_op2(ir, TA_OP_VADD, ta_ir_op2(ir, TA_OP_VSCALE, ta_ir_constv(ir, e1[0], e1[1], e1[2]), u1),
                  ta_ir_op2(ir, TA_OP_VSCALE, ta_ir_constv(ir, e2[0], e2[1], e2[2]), u2));
    if (!L->loop)
        v = ta_ir_op2(ir, TA_OP_VADD, v,
                      ta_ir_op2(ir, TA_OP_VSCALE, ta_ir_constv(ir, a[0], a[1], a[2]),
                                ta_ir_op1(ir, TA_OP_NEG,
                                          ta_ir_op2(ir, TA_OP_MUL, ta_lower_param(L, e, RISE), t))));
    *out = ta_ir_op2(ir, TA_OP_VSUB, in, v);
    return 0;
}

const struct ta_effect_def ta_effect_cycloid = {
    .info = {
        .name = "cycloid",
        .kind = TA_EFFECT_MOTION,
        .doc = "cycloidal path: the point circles across an axis while it moves along it (the paper's flame)",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
