/*
 * bound.c: interval bounds over a program, and the precision checks built
 * on them.
 *
 * Every node gets an interval per component, from P in the box the camera
 * sees and ntime in [0,1] (or the program's folded time). The largest
 * |coordinate| that reaches a noise lattice (the argument of a noise op,
 * times lacunarity^(octaves-1) for fractal sums) tells how many fraction
 * bits a float evaluation has left: the float noise differs from the
 * double one by up to about 3 R 2^-24 (tests/test_stability.c measures
 * it), and from R = 2^23 on every float coordinate is an integer.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "prog_int.h"
#include "texanim/noise.h"
#include "texanim/spline.h"

struct iv {
    double lo[3], hi[3];
};

static void set1(struct iv *o, double lo, double hi)
{
    int k;
    for (k = 0; k < 3; k++) {
        o->lo[k] = lo;
        o->hi[k] = hi;
    }
}

static double amax(const struct iv *a, int nc)
{
    double m = 0;
    int k;
    for (k = 0; k < nc; k++) {
        double v = fabs(a->lo[k]) > fabs(a->hi[k]) ? fabs(a->lo[k]) : fabs(a->hi[k]);
        if (!(v == v))
            v = INFINITY;
        m = v > m ? v : m;
    }
    return m;
}

static void mul1(double alo, double ahi, double blo, double bhi, double *lo, double *hi)
{
    double c[4] = { alo * blo, alo * bhi, ahi * blo, ahi * bhi };
    int k;
    *lo = *hi = c[0];
    for (k = 1; k < 4; k++) {
        double v = c[k] == c[k] ? c[k] : 0; /* 0 * inf */
        *lo = v < *lo ? v : *lo;
        *hi = v > *hi ? v : *hi;
    }
}

static void hull(struct iv *o, const struct iv *a, const struct iv *b)
{
    int k;
    for (k = 0; k < 3; k++) {
        o->lo[k] = a->lo[k] < b->lo[k] ? a->lo[k] : b->lo[k];
        o->hi[k] = a->hi[k] > b->hi[k] ? a->hi[k] : b->hi[k];
    }
}

int ta_prog_coord_bound(const ta_prog *p, double *bound)
{
    const struct ta_ir *ir;
    const struct ta_scene_settings *st;
    struct iv *v;
    double R = 0;
    size_t i;
    if (!p || !bound)
        return TA_ERR_INVAL;
    ir = &p->ir;
    st = &p->settings;
    v = calloc(ir->nnodes, sizeof(*v));
    if (!v)
        return TA_ERR_NOMEM;
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *n = &ir->nodes[i];
        const uint32_t *a = ta_ir_args(ir, n);
        struct iv *o = &v[i];
        const struct iv *A = n->nargs > 0 ? &v[a[0]] : NULL, *B = n->nargs > 1 ? &v[a[1]] : NULL;
        int k;
        switch ((enum ta_op)n->op) {
        case TA_OP_CONST:
            set1(o, n->imm[0], n->imm[0]);
            break;
        case TA_OP_CONSTV:
            for (k = 0; k < 3; k++)
                o->lo[k] = o->hi[k] = n->imm[k];
            break;
        case TA_OP_P:
            if (st->camera.kind == TA_CAMERA_SPHERE) {
                set1(o, -st->camera.radius, st->camera.radius);
            } else if (st->camera.projection == TA_PROJ_PERSPECTIVE) {
                /* rays from the eye through the plane: bounded by the image
                 * of the frustum at the plane, which a perspective view can
                 * make arbitrarily wide near the horizon; fov < 170 keeps it
                 * finite here (the plane is perpendicular to the view) */
                double t = tan(st->camera.fov * 3.141592653589793 / 360) * st->camera.distance;
                o->lo[0] = -t;
                o->hi[0] = t;
                o->lo[1] = -t * st->height / st->width;
                o->hi[1] = t * st->height / st->width;
                o->lo[2] = o->hi[2] = st->view.z;
            } else {
                o->lo[0] = st->view.x0;
                o->hi[0] = st->view.x1;
                o->lo[1] = st->view.y0;
                o->hi[1] = st->view.y1;
                o->lo[2] = o->hi[2] = st->view.z;
            }
            break;
        case TA_OP_NTIME:
            if (p->time_folded)
                set1(o, p->folded_ntime, p->folded_ntime);
            else
                set1(o, 0, 1);
            break;
        case TA_OP_PARAM:
            set1(o, p->params[n->i0].min, p->params[n->i0].max);
            break;
        case TA_OP_ADD:
        case TA_OP_VADD:
            for (k = 0; k < 3; k++) {
                o->lo[k] = A->lo[k] + B->lo[k];
                o->hi[k] = A->hi[k] + B->hi[k];
            }
            break;
        case TA_OP_SUB:
        case TA_OP_VSUB:
            for (k = 0; k < 3; k++) {
                o->lo[k] = A->lo[k] - B->hi[k];
                o->hi[k] = A->hi[k] - B->lo[k];
            }
            break;
        case TA_OP_MUL:
        case TA_OP_VMUL:
            for (k = 0; k < 3; k++)
                mul1(A->lo[k], A->hi[k], B->lo[k], B->hi[k], &o->lo[k], &o->hi[k]);
            break;
        case TA_OP_VSCALE:
            for (k = 0; k < 3; k++)
                mul1(A->lo[k], A->hi[k], B->lo[0], B->hi[0], &o->lo[k], &o->hi[k]);
            break;
        case TA_OP_DIV:
            if (B->lo[0] > 0 || B->hi[0] < 0)
                mul1(A->lo[0], A->hi[0], 1 / B->hi[0], 1 / B->lo[0], &o->lo[0], &o->hi[0]);
            else
                set1(o, -INFINITY, INFINITY);
            break;
        case TA_OP_NEG:
            set1(o, -A->hi[0], -A->lo[0]);
            break;
        case TA_OP_MIN:
            set1(o, A->lo[0] < B->lo[0] ? A->lo[0] : B->lo[0], A->hi[0] < B->hi[0] ? A->hi[0] : B->hi[0]);
            break;
        case TA_OP_MAX:
            set1(o, A->lo[0] > B->lo[0] ? A->lo[0] : B->lo[0], A->hi[0] > B->hi[0] ? A->hi[0] : B->hi[0]);
            break;
        case TA_OP_ABS:
            set1(o, A->lo[0] > 0 ? A->lo[0] : (A->hi[0] < 0 ? -A->hi[0] : 0), amax(A, 1));
            break;
        case TA_OP_FLOOR:
            set1(o, floor(A->lo[0]), floor(A->hi[0]));
            break;
        case TA_OP_MOD:
            set1(o, -amax(B, 1), amax(B, 1));
            break;
        case TA_OP_SQRT:
            set1(o, A->lo[0] > 0 ? sqrt(A->lo[0]) : 0, A->hi[0] > 0 ? sqrt(A->hi[0]) : 0);
            break;
        case TA_OP_EXP:
            set1(o, exp(A->lo[0]), exp(A->hi[0]));
            break;
        case TA_OP_POW:
            if (A->lo[0] >= 0 && B->lo[0] >= 0) {
                double c[4] = { pow(A->lo[0], B->lo[0]), pow(A->lo[0], B->hi[0]),
                                pow(A->hi[0], B->lo[0]), pow(A->hi[0], B->hi[0]) };
                set1(o, c[0], c[0]);
                for (k = 1; k < 4; k++) {
                    o->lo[0] = c[k] < o->lo[0] ? c[k] : o->lo[0];
                    o->hi[0] = c[k] > o->hi[0] ? c[k] : o->hi[0];
                }
                set1(o, o->lo[0] < 0 ? 0 : (A->lo[0] < 1 && A->hi[0] > 1 ? 0 : o->lo[0]), o->hi[0]);
                if (A->lo[0] < 1 && A->hi[0] > 1)
                    set1(o, 0, o->hi[0] > 1 ? o->hi[0] : 1);
            } else {
                set1(o, -INFINITY, INFINITY);
            }
            break;
        case TA_OP_SIN:
        case TA_OP_COS:
        case TA_OP_SNOISE3:
            set1(o, -1, 1);
            break;
        case TA_OP_ATAN2:
            set1(o, -3.15, 3.15);
            break;
        case TA_OP_CLAMP:
            set1(o, A->lo[0] > v[a[1]].lo[0] ? (A->lo[0] < v[a[2]].hi[0] ? A->lo[0] : v[a[2]].hi[0]) : v[a[1]].lo[0],
                 A->hi[0] < v[a[2]].hi[0] ? (A->hi[0] > v[a[1]].lo[0] ? A->hi[0] : v[a[1]].lo[0]) : v[a[2]].hi[0]);
            break;
        case TA_OP_VCLAMP:
            for (k = 0; k < 3; k++) {
                o->lo[k] = v[a[1]].lo[0];
                o->hi[k] = v[a[2]].hi[0];
            }
            break;
        case TA_OP_MIX:
        case TA_OP_VMIX: {
            /* a (1 - t) + b t over t's interval: within the hull of a and b
             * when t in [0,1]; otherwise widen by the extrapolation */
            const struct iv *T = &v[a[2]];
            double tl = T->lo[0] < 0 ? T->lo[0] : 0, th = T->hi[0] > 1 ? T->hi[0] : 1;
            hull(o, A, B);
            for (k = 0; k < 3; k++) {
                double w = o->hi[k] - o->lo[k];
                o->lo[k] -= w * (th - 1 - tl);
                o->hi[k] += w * (th - 1 - tl);
            }
            break;
        }
        case TA_OP_STEP:
        case TA_OP_SMOOTHSTEP:
        case TA_OP_NOISE3:
        case TA_OP_NOISE4:
        case TA_OP_VNOISE3:
            set1(o, 0, 1);
            break;
        case TA_OP_SELLT:
        case TA_OP_VSELLT:
            hull(o, &v[a[2]], &v[a[3]]);
            break;
        case TA_OP_SEL3:
            hull(o, &v[a[2]], &v[a[3]]);
            hull(o, o, &v[a[4]]);
            break;
        case TA_OP_IMOD:
            set1(o, 0, B->hi[0]);
            break;
        case TA_OP_REM:
            set1(o, A->lo[0] >= 0 ? 0 : -B->hi[0], A->hi[0] <= 0 ? 0 : B->hi[0]);
            break;
        case TA_OP_WMUL:
            mul1(A->lo[0], A->hi[0], B->lo[0], B->hi[0], &o->lo[0], &o->hi[0]);
            set1(o, o->lo[0], o->hi[0]);
            break;
        case TA_OP_ARG:
        case TA_OP_CALL:
            /* only in expanded programs, which are not bounded here */
            set1(o, -INFINITY, INFINITY);
            break;
        case TA_OP_VEC:
            for (k = 0; k < 3; k++) {
                o->lo[k] = v[a[k]].lo[0];
                o->hi[k] = v[a[k]].hi[0];
            }
            break;
        case TA_OP_VX:
        case TA_OP_VY:
        case TA_OP_VZ:
            k = n->op - TA_OP_VX;
            set1(o, A->lo[k], A->hi[k]);
            break;
        case TA_OP_DOT: {
            double lo = 0, hi = 0, l, h;
            for (k = 0; k < 3; k++) {
                mul1(A->lo[k], A->hi[k], B->lo[k], B->hi[k], &l, &h);
                lo += l;
                hi += h;
            }
            set1(o, lo, hi);
            break;
        }
        case TA_OP_LENGTH:
            set1(o, 0, sqrt(3) * amax(A, 3));
            break;
        case TA_OP_FBM:
        case TA_OP_TURB:
        case TA_OP_FBM4:
        case TA_OP_TURB4: {
            int four = n->op == TA_OP_FBM4 || n->op == TA_OP_TURB4;
            const struct iv *oc = &v[a[four ? 2 : 1]], *lc = &v[a[four ? 3 : 2]],
                            *gc = &v[a[four ? 4 : 3]];
            double oct = oc->hi[0] > TA_MAX_OCTAVES ? TA_MAX_OCTAVES : oc->hi[0];
            double lac = lc->hi[0], g = gc->hi[0], amp = 0, w = 1, f = 1;
            int j;
            for (j = 0; j < (int)ceil(oct); j++) {
                amp += w;
                w *= g;
                if (j > 0)
                    f *= lac;
            }
            R = amax(A, 3) * f > R ? amax(A, 3) * f : R;
            if (four)
                R = amax(B, 1) * f > R ? amax(B, 1) * f : R;
            if (n->op == TA_OP_TURB || n->op == TA_OP_TURB4)
                set1(o, 0, amp);
            else
                set1(o, -amp, amp);
            break;
        }
        case TA_OP_SPLINE:
        case TA_OP_SPLINEV: {
            uint32_t j;
            int nc = n->op == TA_OP_SPLINEV ? 3 : 1;
            *o = v[a[1]];
            for (j = 2; j < n->nargs; j++)
                hull(o, o, &v[a[j]]);
            /* cubic bases can overshoot their knots: widen by the span */
            for (k = 0; k < nc; k++) {
                double wdt = o->hi[k] - o->lo[k];
                o->lo[k] -= wdt;
                o->hi[k] += wdt;
            }
            break;
        }
        case TA_OP_COUNT:
            break;
        }
        if (n->op == TA_OP_NOISE3 || n->op == TA_OP_SNOISE3 || n->op == TA_OP_VNOISE3 ||
            n->op == TA_OP_NOISE4) {
            R = amax(A, 3) > R ? amax(A, 3) : R;
            if (n->op == TA_OP_NOISE4)
                R = amax(B, 1) > R ? amax(B, 1) : R;
        }
    }
    free(v);
    *bound = R;
    return 0;
}
