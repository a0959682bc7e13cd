/*
 * lens.c: the paper's circular attractor/repulsor (sec. 2.1, fig. 2, the
 * "wide-angle objective effect"), as the paper writes it:
 *     away = P - center;
 *     l = length(away);
 *     if (l < radius) away *= 2;
 *     P2 = P + T * strength * away;
 * with T = ntime. With the default strength 1 this is the paper's
 * P2 += ntime*away. Points inside the radius move out twice as fast, so
 * the texture inside shrinks towards the centre faster than outside; the
 * move jumps at l = radius (as in the paper). strength may be bound to
 * time; a negative strength makes the points move in (the texture swells).
 *
 * Loop mode: T = (1 - cos(2 pi ntime)) / 2, so the lens strengthens until
 * ntime 0.5 and relaxes back to rest at ntime 1.
 */
#include "effect.h"

enum { CENTER, RADIUS, STRENGTH };

static const struct ta_param_def params[] = {
    [CENTER] = { "center", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "centre of the circle", NULL },
    [RADIUS] = { "radius", TA_PARAM_FLOAT, { 0.5 }, 1e-6, 1e6, "radius inside which the move is doubled", NULL },
    [STRENGTH] = { "strength", TA_PARAM_FLOAT, { 1 }, -100, 100, "move at ntime 1 as a fraction of the distance from the centre (doubled inside)", NULL },
};

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    struct ta_ir *ir = L->ir;
    uint32_t t, away, twice, sel[4];
    if (L->loop) {
        struct ta_timefn id;
        ta_timefn_default(&id);
        t = ta_lower_timefn(L, &id); /* (1 - cos(2 pi ntime)) / 2 */
    } else {
        t = ta_lower_ntime(L);
    }
    away = ta_ir_op2(ir, TA_OP_VSUB, in, ta_lower_vec3(L, e, CENTER));
    sel[0] = ta_ir_op1(ir, TA_OP_LENGTH, away);
    sel[1] = ta_lower_param(L, e, RADIUS);
    sel[2] = ta_ir_const(ir, 2);
    sel[3] = ta_ir_const(ir, 1);
    twice = ta_ir_op(ir, TA_OP_SELLT, sel, 4, 0, 0); /* l < radius ? 2 : 1 */
    away = ta_ir_op2(ir, TA_OP_VSCALE, away, twice);
    *out = ta_ir_op2(ir, TA_OP_VADD, in,
                     ta_ir_op2(ir, TA_OP_VSCALE, away,
                               ta_ir_op2(ir, TA_OP_MUL, t, ta_lower_param(L, e, STRENGTH))));
    return 0;
}

const struct ta_effect_def ta_effect_lens = {
    .info = {
        .name = "lens",
        .kind = TA_EFFECT_MOTION,
        .doc = "the paper's circular attractor/repulsor: a wide-angle lens that strengthens over time",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
