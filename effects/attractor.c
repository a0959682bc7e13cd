/*
 * attractor.c: attractors and repulsors (paper sec. 2.1). "Each rendered
 * point is moved in direction away from the closest point on the attractor,
 * so that the visual effect is opposite": with a positive strength the
 * point moves away from the attractor and the texture appears pulled
 * towards it; a negative strength makes a repulsor. With C the closest
 * point of the attractor to P and d = P - C:
 *     P' = P + strength g(d.d) d
 *     g  = exp(-d.d / width^2)          falloff "gaussian"
 *          1 / (1 + d.d / width^2)      falloff "inverse"
 *          1                            falloff "constant"
 * |d| is never divided by. With u = P - center, the shapes are
 *     sphere   the solid ball of `radius` about center (radius 0: a point):
 *              d = u (1 - radius / sqrt(max(u.u, radius^2, 1e-30))),
 *              0 inside the ball
 *     line     the infinite line through center along a = direction/|direction|:
 *              d = u - (u.a) a
 *     segment  from center to center + direction:
 *              s = clamp(u.direction / direction.direction, 0, 1),
 *              d = u - s direction  (a direction with direction.direction
 *              < 1e-30 makes the segment the point center: d = u)
 *     ring     the circle of `radius` about center in the plane normal to a:
 *              p = u - (u.a) a,
 *              d = u - radius p / sqrt(p.p + 1e-24 radius^2 + 1e-30)
 *              On the ring's axis p = 0 and C = center (the mean of the
 *              closest ring points); within ~1e-12 radius of the axis C
 *              slides from the ring to center, so the move stays finite.
 * A zero direction means (0,1,0) for the line and the ring. Strength and
 * width may be bound to time: that is how an attractor grows, shrinks or
 * turns into a repulsor over the animation; several attractors combine by
 * stacking motions (each moves the output of the one before).
 */
#include <math.h>

#include "effect.h"

enum { SHAPE, CENTER, DIRECTION, RADIUS, STRENGTH, WIDTH, FALLOFF };

enum { S_SPHERE, S_LINE, S_SEGMENT, S_RING };
enum { F_GAUSSIAN, F_INVERSE, F_CONSTANT };

static const char *const shape_names[] = { "sphere", "line", "segment", "ring", NULL };
static const char *const falloff_names[] = { "gaussian", "inverse", "constant", NULL };

static const struct ta_param_def params[] = {
    [SHAPE] = { "shape", TA_PARAM_ENUM, { S_SPHERE }, 0, 3, "the attractor: a solid sphere, an infinite line, a segment or a ring", shape_names },
    [CENTER] = { "center", TA_PARAM_VEC3, { 0, 0, 0 }, -1e6, 1e6, "centre of the sphere or ring; a point of the line; the start of the segment", NULL },
    [DIRECTION] = { "direction", TA_PARAM_VEC3, { 0, 1, 0 }, -1e6, 1e6, "line: its direction; segment: from its start to its end; ring: the normal of its plane", NULL },
    [RADIUS] = { "radius", TA_PARAM_FLOAT, { 0.25 }, 0, 1e6, "radius of the sphere or ring (line and segment: unused)", NULL },
    [STRENGTH] = { "strength", TA_PARAM_FLOAT, { 0.5 }, -100, 100, "move as a fraction of the distance to the attractor: > 0 away (attractor), < 0 towards (repulsor)", NULL },
    [WIDTH] = { "width", TA_PARAM_FLOAT, { 0.5 }, 1e-6, 1e6, "distance from the attractor over which the move falls off", NULL },
    [FALLOFF] = { "falloff", TA_PARAM_ENUM, { F_GAUSSIAN }, 0, 2, "how the move falls off with the distance: gaussian, inverse (quadratic) or constant", falloff_names },
};


/* u - (u.a) a, the part of u across the unit vector a. */
static uint32_t across(struct ta_ir *ir, uint32_t u, const double a[3])
{
    uint32_t va = ta_ir_constv(ir, a[0], a[1], a[2]);
    return ta_ir_op2(ir, TA_OP_VSUB, u, ta_ir_op2(ir, TA_OP_VSCALE, va, ta_ir_op2(ir, TA_OP_DOT, u, va)));
}

static int lower(struct ta_lower *L, const struct ta_effect *e, uint32_t in, uint32_t *out)
{
    static const double yaxis[3] = { 0, 1, 0 };
    struct ta_ir *ir = L->ir;
    const double *dir = e->values[DIRECTION].v;
    double a[3];
    uint32_t u, d, d2, g, w2, rad;
    u = ta_ir_op2(ir, TA_OP_VSUB, in, ta_lower_vec3(L, e, CENTER));
    switch ((int)ta_effect_value(e, SHAPE)) {
    case S_LINE:
        ta_unit3(dir, yaxis, a);
        d = across(ir, u, a);
        break;
    case S_SEGMENT: {
        double dd = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
        if (!(dd >= 1e-30)) {
            d = u;
        } else {
            uint32_t s = ta_ir_op3(ir, TA_OP_CLAMP,
                                   ta_ir_op2(ir, TA_OP_DOT, u,
                                             ta_ir_constv(ir, dir[0] / dd, dir[1] / dd, dir[2] / dd)),
                                   ta_ir_const(ir, 0), ta_ir_const(ir, 1));
            d = ta_ir_op2(ir, TA_OP_VSUB, u,
                          ta_ir_op2(ir, TA_OP_VSCALE, ta_lower_vec3(L, e, DIRECTION), s));
        }
        break;
    }
    case S_RING: {
        uint32_t p, den;
        ta_unit3(dir, yaxis, a);
        rad = ta_lower_param(L, e, RADIUS);
        p = across(ir, u, a);
        den = ta_ir_op1(ir, TA_OP_SQRT,
                        ta_ir_op2(ir, TA_OP_ADD, ta_ir_op2(ir, TA_OP_DOT, p, p),
                                  ta_ir_op2(ir, TA_OP_ADD,
                                            ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 1e-24),
                                                      ta_ir_op2(ir, TA_OP_MUL, rad, rad)),
                                            ta_ir_const(ir, 1e-30))));
        d = ta_ir_op2(ir, TA_OP_VSUB, u,
                      ta_ir_op2(ir, TA_OP_VSCALE, p, ta_ir_op2(ir, TA_OP_DIV, rad, den)));
        break;
    }
    default: { /* sphere */
        uint32_t l2 = ta_ir_op2(ir, TA_OP_DOT, u, u), m;
        rad = ta_lower_param(L, e, RADIUS);
        m = ta_ir_op2(ir, TA_OP_MAX, ta_ir_op2(ir, TA_OP_MAX, l2, ta_ir_op2(ir, TA_OP_MUL, rad, rad)),
                      ta_ir_const(ir, 1e-30));
        d = ta_ir_op2(ir, TA_OP_VSCALE, u,
                      ta_ir_op2(ir, TA_OP_SUB, ta_ir_const(ir, 1),
                                ta_ir_op2(ir, TA_OP_DIV, rad, ta_ir_op1(ir, TA_OP_SQRT, m))));
        break;
    }
    }
    g = ta_lower_param(L, e, STRENGTH);
    if ((int)ta_effect_value(e, FALLOFF) != F_CONSTANT) {
        uint32_t wd = ta_lower_param(L, e, WIDTH), x;
        d2 = ta_ir_op2(ir, TA_OP_DOT, d, d);
        w2 = ta_ir_op2(ir, TA_OP_MUL, wd, wd);
        x = ta_ir_op2(ir, TA_OP_DIV, d2, w2);
        if ((int)ta_effect_value(e, FALLOFF) == F_INVERSE)
            x = ta_ir_op2(ir, TA_OP_DIV, ta_ir_const(ir, 1), ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 1), x));
        else
            x = ta_ir_op1(ir, TA_OP_EXP, ta_ir_op1(ir, TA_OP_NEG, x));
        g = ta_ir_op2(ir, TA_OP_MUL, g, x);
    }
    *out = ta_ir_op2(ir, TA_OP_VADD, in, ta_ir_op2(ir, TA_OP_VSCALE, d, g));
    return 0;
}

const struct ta_effect_def ta_effect_attractor = {
    .info = {
        .name = "attractor",
        .kind = TA_EFFECT_MOTION,
        .doc = "attractor or repulsor: a sphere, line, segment or ring that pulls or pushes the texture",
        .nparams = sizeof(params) / sizeof(params[0]),
        .params = params,
    },
    .lower = lower,
};
