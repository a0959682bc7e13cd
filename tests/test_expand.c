/*
 * test_expand.c: the expansion of composite ops into primitive IR
 * (lib/expand.c), which every backend prints.
 *
 *   - in double, the expanded program of every op, every effect and every
 *     preset gives exactly the values of ta_eval (the C kernels), for each
 *     way a backend can ask for it (scalar or vector, helpers as functions
 *     or inline, gradients as select trees or sign bits);
 *   - in float (every node in float, as a float shading language computes
 *     it), the expanded noises and fractal sums equal ta_evalf (the float
 *     kernels, ta_noise3f and friends) bit for bit, over every lattice cell;
 *     splines, which the float evaluator computes in double, stay within
 *     the bound stated below;
 *   - expanded programs hold primitive ops only (and the composite ops a
 *     target keeps), and every backend has a template for every primitive
 *     op.
 * Values are compared with == (so -0 equals 0: the expansion leaves out
 * the zero terms of gradients and spline coefficients, x + 0 y, which can
 * only change the sign of a zero), NaN equal to NaN.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test_common.h"
#include "test_prog.h"

#include "emitter.h"
#include "expand.h"
#include "ir.h"
#include "prog_int.h"
#include <texanim/texanim.h>

#define ALLFN ((1u << TA_XF_COUNT) - 1)
#define NOISEFN ((1u << TA_XF_SNOISE3) | (1u << TA_XF_SNOISE4))

struct cfg {
    const char *name;
    struct ta_expand_params p;
};

/* Double targets and double evaluations of every form. */
static const struct cfg dcfg[] = {
    { "scalar, select gradients, noise functions (POV-Ray)", { 0, 1, 1, NOISEFN, 0, 0, { 0, 0, 0 }, 0, 1, 0, 0, 0 } },
    { "vector, bit gradients, every helper a function", { 0, 0, 0, ALLFN, 0, 0, { 0, 0, 0 }, 0, 1, 0, 0, 0 } },
    { "vector, bit gradients, inline", { 0, 0, 0, 0, 0, 0, { 0, 0, 0 }, 0, 0, 0, 0, 0 } },
    { "scalar, bit gradients, every helper a function", { 0, 0, 1, ALLFN, 0, 0, { 0, 0, 0 }, 0, 0, 0, 0, 0 } },
};

/* Float targets. */
static const struct cfg fcfg[] = {
    { "float: vector, bit gradients, every helper a function (RSL)", { 1, 0, 0, ALLFN, 0, 0, { 0, 0, 0 }, 0, 0, 0, 0, 0 } },
    { "float: scalar, select gradients, inline", { 1, 1, 1, 0, 0, 0, { 0, 0, 0 }, 0, 0, 0, 0, 0 } },
    { "float: vector, every helper a function, atan2, sin, cos, exp, pow as helpers (GLSL)",
      { 1, 0, 0, ALLFN, 0, 0, { 0, 0, 0 }, 0, 0, 1, 1, 1 } },
};

static int same(double a, double b)
{
    return a == b || (a != a && b != b);
}

struct pts {
    size_t n;
    double *x, *y, *z;
};

static uint32_t rng(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

/* Random points in [-span, span], lattice points, points next to lattice
 * planes, and a few large coordinates (below `big`). */
static void pts_make(struct pts *p, size_t n, uint32_t seed, double span, double big)
{
    size_t i;
    p->n = n;
    p->x = malloc(n * sizeof(double));
    p->y = malloc(n * sizeof(double));
    p->z = malloc(n * sizeof(double));
    assert_true(p->x && p->y && p->z);
    for (i = 0; i < n; i++) {
        double v[3];
        int k;
        for (k = 0; k < 3; k++) {
            double u = (rng(&seed) & 0xffffff) / 16777216.0;
            switch ((i + (size_t)k) % 8) {
            case 0: v[k] = floor((u - 0.5) * 2 * span); break;             /* a lattice point */
            case 1: v[k] = floor((u - 0.5) * 2 * span) - 1e-9; break;      /* just below one */
            case 2: v[k] = (u - 0.5) * 2 * big; break;                     /* large */
            case 3: v[k] = floor((u - 0.5) * 578) + 0.5; break;            /* a cell centre */
            default: v[k] = (u - 0.5) * 2 * span; break;
            }
        }
        p->x[i] = v[0];
        p->y[i] = v[1];
        p->z[i] = v[2];
    }
}

static void pts_free(struct pts *p)
{
    free(p->x);
    free(p->y);
    free(p->z);
}

/* ta_eval against the expanded program in double at `t`; returns the
 * number of values compared. */
static size_t check_double(const ta_prog *p, const struct cfg *c, const struct pts *pt, double t,
                           const char *what)
{
    struct ta_xprog x;
    struct ta_error err;
    double *ref = malloc(8 * pt->n * sizeof(double)), *got = ref + 4 * pt->n;
    size_t i, k;
    int r;
    assert_non_null(ref);
    r = ta_expand(&x, p, &c->p, &err);
    if (r < 0)
        fail_msg("%s, %s: %s", what, c->name, err.msg);
    assert_int_equal(ta_eval(p, t, pt->n, pt->x, pt->y, pt->z, ref, ref + pt->n, ref + 2 * pt->n,
                             ref + 3 * pt->n), 0);
    assert_int_equal(ta_xeval(&x, t, pt->n, pt->x, pt->y, pt->z, got, got + pt->n,
                              got + 2 * pt->n, got + 3 * pt->n), 0);
    for (k = 0; k < 4; k++)
        for (i = 0; i < pt->n; i++)
            if (!same(ref[k * pt->n + i], got[k * pt->n + i]))
                fail_msg("%s, %s, t = %g: output %zu at (%.17g, %.17g, %.17g): %.17g != %.17g",
                         what, c->name, t, k, pt->x[i], pt->y[i], pt->z[i], ref[k * pt->n + i],
                         got[k * pt->n + i]);
    ta_xprog_free(&x);
    free(ref);
    return 4 * pt->n;
}

/* Every op of ops.h that a program can hold. */
static void test_ops_double(void **state)
{
    static const double times[3] = { 0, 0.37, 1 };
    struct pts pt;
    size_t nval = 0, c;
    int op, v, k;
    (void)state;
    pts_make(&pt, test_count(600, 150), 7u, 40, 3e9);
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++) {
        int nv = op == TA_OP_SPLINE || op == TA_OP_SPLINEV ? TA_SPLINE_BASIS_COUNT : 2;
        if (op == TA_OP_CALL)
            continue;
        for (v = 0; v < nv; v++) {
            struct ta_prog *p = ir_op_prog(op, v);
            for (c = 0; c < TA_ARRAY_SIZE(dcfg); c++)
                for (k = 0; k < 3; k++)
                    nval += check_double(p, &dcfg[c], &pt, times[k], ta_opinfo[op].name);
            ta_prog_destroy(&p);
        }
    }
    print_message("ops: %zu values equal in double\n", nval);
    pts_free(&pt);
}

static void bind(ta_effect *e, const char *key, double a, double b, enum ta_timefn_kind f)
{
    struct ta_binding bd;
    struct ta_error err;
    memset(&bd, 0, sizeof(bd));
    bd.a = a;
    bd.b = b;
    bd.f.kind = f;
    bd.f.p = 2;
    assert_int_equal(ta_effect_bind(e, key, &bd, &err), 0);
}

/* A scene of each registered effect with default parameters: a base alone,
 * a motion or a shape with fbm, a colour map after fbm; and fbm with time
 * bound octaves (not a constant: the guarded octaves) and a 4-D fbm. */
static ta_prog *effect_prog(size_t i, int bound)
{
    const struct ta_effect_info *ei = ta_effect_info_get(i);
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    ta_effect *e;
    struct ta_error err;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    if (ei->kind == TA_EFFECT_MOTION) {
        assert_int_equal(ta_scene_add(s, ei->name, &e, &err), 0);
        assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
    } else if (ei->kind == TA_EFFECT_BASE) {
        assert_int_equal(ta_scene_add(s, ei->name, &e, &err), 0);
    } else {
        assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
        if (bound) {
            bind(e, "octaves", 3, 2.5, TA_TIMEFN_SMOOTHSTEP);
            bind(e, "gain", 0.4, 0.2, TA_TIMEFN_IDENTITY);
            assert_int_equal(ta_effect_set_float(e, "evolve", 2, &err), 0);
        }
        assert_int_equal(ta_scene_add(s, ei->name, &e, &err), 0);
    }
    if (ta_prog_create(&p, s, NULL, &err) < 0)
        fail_msg("%s: %s", ei->name, err.msg);
    ta_scene_destroy(&s);
    return p;
}

static void test_effects_double(void **state)
{
    static const double times[3] = { 0, 0.41, 0.93 };
    struct pts pt;
    size_t nval = 0, i, c;
    int k, bound;
    (void)state;
    pts_make(&pt, test_count(300, 150), 11u, 3, 1e6);
    for (i = 0; i < ta_effect_count(); i++)
        for (bound = 0; bound < 2; bound++) {
            ta_prog *p = effect_prog(i, bound);
            for (c = 0; c < TA_ARRAY_SIZE(dcfg); c++)
                for (k = 0; k < 3; k++)
                    nval += check_double(p, &dcfg[c], &pt, times[k], ta_effect_info_get(i)->name);
            ta_prog_destroy(&p);
        }
    print_message("effects: %zu values equal in double\n", nval);
    pts_free(&pt);
}

static void test_presets_double(void **state)
{
    static const double times[3] = { 0, 0.23, 0.8 };
    struct pts pt;
    size_t nval = 0, i, c;
    int k, fold;
    (void)state;
    pts_make(&pt, test_count(400, 150), 13u, 2, 100);
    for (i = 0; i < ta_preset_count(); i++) {
        ta_scene *s = NULL;
        ta_prog *p = NULL, *f = NULL;
        struct ta_error err;
        assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(i), NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        for (fold = 0; fold < 2; fold++)
            for (k = 0; k < 3; k++) {
                if (fold)
                    assert_int_equal(ta_prog_fold(&f, p, times[k], &err), 0);
                for (c = 0; c < TA_ARRAY_SIZE(dcfg); c++)
                    nval += check_double(fold ? f : p, &dcfg[c], &pt, times[k], ta_preset_name(i));
                ta_prog_destroy(&f);
            }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    print_message("presets: %zu values equal in double\n", nval);
    pts_free(&pt);
}

/* ------------------------------------------------------------------ */
/* Float. */

/* value = op(P) (or op(P, x + y) in 4-D) with constant fractal parameters. */
static struct ta_prog *noise_op_prog(int op, int32_t seed, int32_t wp, double oct, double lac,
                                     double gain)
{
    struct ta_prog *p = prog_new();
    struct ta_ir *ir = &p->ir;
    uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
    uint32_t X = ta_ir_op1(ir, TA_OP_VX, P), Y = ta_ir_op1(ir, TA_OP_VY, P);
    uint32_t W = ta_ir_op2(ir, TA_OP_ADD, X, Y), a[5], res;
    const struct ta_opinfo *oi = &ta_opinfo[op];
    a[0] = P;
    a[1] = W;
    if (op == TA_OP_FBM || op == TA_OP_TURB) {
        a[1] = ta_ir_const(ir, oct);
        a[2] = ta_ir_const(ir, lac);
        a[3] = ta_ir_const(ir, gain);
    } else if (op == TA_OP_FBM4 || op == TA_OP_TURB4) {
        a[2] = ta_ir_const(ir, oct);
        a[3] = ta_ir_const(ir, lac);
        a[4] = ta_ir_const(ir, gain);
    }
    res = ta_ir_op(ir, (enum ta_op)op, a, (uint32_t)oi->nargs, seed, wp);
    if (oi->result == TA_T_V)
        prog_finish(p, res, ta_ir_op1(ir, TA_OP_VZ, res));
    else
        prog_finish(p, ta_ir_op3(ir, TA_OP_VEC, res, res, res), res);
    return p;
}

struct fpts {
    size_t n;
    float *x, *y, *z;
};

static void fpts_make(struct fpts *f, const struct pts *p)
{
    size_t i;
    f->n = p->n;
    f->x = malloc(p->n * sizeof(float));
    f->y = malloc(p->n * sizeof(float));
    f->z = malloc(p->n * sizeof(float));
    assert_true(f->x && f->y && f->z);
    for (i = 0; i < p->n; i++) {
        f->x[i] = (float)p->x[i];
        f->y[i] = (float)p->y[i];
        f->z[i] = (float)p->z[i];
    }
}

static void fpts_free(struct fpts *f)
{
    free(f->x);
    free(f->y);
    free(f->z);
}

/* The float kernels against the expanded program in float: returns the
 * largest difference (0 when bit-identical everywhere), and the number of
 * values compared in *nval. */
static double diff_float(const ta_prog *p, const struct cfg *c, const struct fpts *pt,
                         size_t *nval)
{
    struct ta_xprog x;
    struct ta_error err;
    float *ref = malloc(8 * pt->n * sizeof(float)), *got = ref + 4 * pt->n;
    size_t i;
    double worst = 0;
    assert_non_null(ref);
    if (ta_expand(&x, p, &c->p, &err) < 0)
        fail_msg("%s: %s", c->name, err.msg);
    assert_int_equal(ta_evalf(p, 0.5f, pt->n, pt->x, pt->y, pt->z, ref, ref + pt->n,
                              ref + 2 * pt->n, ref + 3 * pt->n), 0);
    assert_int_equal(ta_xevalf(&x, 0.5f, pt->n, pt->x, pt->y, pt->z, got, got + pt->n,
                               got + 2 * pt->n, got + 3 * pt->n), 0);
    for (i = 0; i < 4 * pt->n; i++) {
        double d = fabs((double)ref[i] - (double)got[i]);
        if (!same((double)ref[i], (double)got[i]))
            worst = d != d ? (double)INFINITY : d > worst ? d : worst;
    }
    *nval += 4 * pt->n;
    ta_xprog_free(&x);
    free(ref);
    return worst;
}

/* Noises and fractal sums in float: bit for bit. */
static void test_noise_float(void **state)
{
    static const int ops[] = { TA_OP_NOISE3, TA_OP_SNOISE3, TA_OP_NOISE4, TA_OP_VNOISE3,
                               TA_OP_FBM, TA_OP_TURB, TA_OP_FBM4, TA_OP_TURB4 };
    static const struct { double oct, lac, gain; } fp[] = {
        { 4, 2, 0.5 }, { 4.6, 1.93, 0.47 }, { 0.4, 2.7, 0.61 }, { 7.25, 2.113, 0.5 },
    };
    static const int32_t seeds[] = { 0, -5, 300 };
    static const int32_t wps[] = { 0, 7, 1 };
    struct pts pn, pf;
    struct fpts fn, ff;
    size_t nval = 0, c, o, j, s;
    (void)state;
    /* noise: coordinates up to 1.6e7 (below 2^24 - 289); fractal sums: up
     * to 40 (their octaves reach 40 * 2.7^7 < 2^24) */
    pts_make(&pn, test_count(700, 150), 21u, 300, 1.6e7);
    pts_make(&pf, test_count(500, 150), 23u, 20, 40);
    fpts_make(&fn, &pn);
    fpts_make(&ff, &pf);
    for (o = 0; o < TA_ARRAY_SIZE(ops); o++) {
        int frac = ops[o] >= TA_OP_FBM && ops[o] <= TA_OP_TURB4;
        for (s = 0; s < TA_ARRAY_SIZE(seeds); s++)
            for (j = 0; j < (frac ? TA_ARRAY_SIZE(fp) : TA_ARRAY_SIZE(wps)); j++) {
                struct ta_prog *p = noise_op_prog(ops[o], seeds[s], frac ? wps[s] : wps[j],
                                                  frac ? fp[j].oct : 0, frac ? fp[j].lac : 0,
                                                  frac ? fp[j].gain : 0);
                for (c = 0; c < TA_ARRAY_SIZE(fcfg); c++) {
                    double d = diff_float(p, &fcfg[c], frac ? &ff : &fn, &nval);
                    if (d != 0)
                        fail_msg("%s seed %d: %s differs from the float kernel by %g",
                                 ta_opinfo[ops[o]].name, (int)seeds[s], fcfg[c].name, d);
                }
                ta_prog_destroy(&p);
            }
    }
    print_message("noise: %zu float values equal\n", nval);
    pts_free(&pn);
    pts_free(&pf);
    fpts_free(&fn);
    fpts_free(&ff);
}

/* Every lattice cell (x and y over 0..288, three z planes, two seeds): the
 * hash stages, cells and gradients of every corner, in double and float. */
static void test_every_cell(void **state)
{
    const size_t ny = test_count(289, 17), n = 289 * ny * 3; /* light: 17 rows of cells */
    struct pts pt;
    struct fpts fp;
    size_t i, nval = 0;
    int seed;
    (void)state;
    pt.n = n;
    pt.x = malloc(n * sizeof(double));
    pt.y = malloc(n * sizeof(double));
    pt.z = malloc(n * sizeof(double));
    assert_true(pt.x && pt.y && pt.z);
    for (i = 0; i < n; i++) {
        pt.x[i] = (double)(i % 289) + 0.3;
        pt.y[i] = (double)((i / 289) % ny) - 289 + 0.75;
        pt.z[i] = (double)(i / (289 * ny)) * 144.5 + 0.125;
    }
    fpts_make(&fp, &pt);
    for (seed = 0; seed < 2; seed++) {
        struct ta_prog *p3 = noise_op_prog(TA_OP_SNOISE3, seed * 200, 0, 0, 0, 0);
        struct ta_prog *p4 = noise_op_prog(TA_OP_NOISE4, seed * 200 + 3, seed ? 0 : 11, 0, 0, 0);
        assert_true(check_double(p3, &dcfg[0], &pt, 0, "every cell, 3-D") > 0);
        assert_true(check_double(p4, &dcfg[0], &pt, 0, "every cell, 4-D") > 0);
        assert_true(diff_float(p3, &fcfg[0], &fp, &nval) == 0);
        assert_true(diff_float(p4, &fcfg[0], &fp, &nval) == 0);
        ta_prog_destroy(&p3);
        ta_prog_destroy(&p4);
    }
    print_message("every cell: %zu float values equal\n", nval);
    pts_free(&pt);
    fpts_free(&fp);
}

/* Splines in float against the float evaluator, which computes them in
 * double and rounds the result. The bound is in units of 2^-24 S, S the
 * largest |knot|: measured 6.8 (the coefficients reach a few S, and
 * Horner's rule in float rounds at each of its six steps); asserted at
 * 16. */
static void test_splines_float(void **state)
{
    struct pts pt;
    struct fpts fp;
    size_t nval = 0, c, i;
    double worst = 0, S = 1.25; /* |sin(t) + 0.25|, the uniform knot */
    int op, bs;
    (void)state;
    pts_make(&pt, test_count(800, 150), 31u, 3, 10);
    fpts_make(&fp, &pt);
    /* the knots of ir_op_prog are x, y, z, x + y and that uniform */
    for (i = 0; i < pt.n; i++) {
        double m = fmax(fmax(fabs(pt.x[i]), fabs(pt.y[i])), fmax(fabs(pt.z[i]), fabs(pt.x[i] + pt.y[i])));
        S = m > S ? m : S;
    }
    for (op = TA_OP_SPLINE; op <= TA_OP_SPLINEV; op++)
        for (bs = 0; bs < TA_SPLINE_BASIS_COUNT; bs++) {
            struct ta_prog *p = ir_op_prog(op, bs);
            for (c = 0; c < TA_ARRAY_SIZE(fcfg); c++) {
                double d = diff_float(p, &fcfg[c], &fp, &nval) / (S * 0x1p-24);
                worst = d > worst ? d : worst;
            }
            ta_prog_destroy(&p);
        }
    print_message("splines: %zu float values, largest difference %.1f x 2^-24 of the knot scale %g\n",
                  nval, worst, S);
    assert_true(worst <= 16);
    pts_free(&pt);
    fpts_free(&fp);
}

/* ------------------------------------------------------------------ */
/* Structure. */

static void check_primitive(const struct ta_ir *ir, uint64_t keep)
{
    size_t i;
    for (i = 1; i < ir->nnodes; i++) {
        unsigned op = ir->nodes[i].op;
        if ((ta_opinfo[op].flags & TA_OPF_COMP) && !((keep >> op) & 1))
            fail_msg("composite op %s left in an expanded program", ta_opinfo[op].name);
    }
}

/* Stage marks: asked for, they name nodes of the helper's body that its
 * root reads (pruning renumbers them), and a noise has one per layer at
 * least (fractions, cells, hash levels, gradients, lerps). */
static void check_marks(const struct ta_xfn *f, int h, int asked)
{
    unsigned char *seen;
    uint32_t *stack;
    size_t sp = 0, i;
    if (!asked) {
        assert_int_equal(f->nmarks, 0);
        return;
    }
    if (h == TA_XF_SNOISE3)
        assert_true(f->nmarks >= 3 + 3 + 3 + 2 + 4 + 8 + 4 + 2); /* f X u aY/bY h2+Z n lerps */
    if (h == TA_XF_SNOISE4)
        assert_true(f->nmarks >= 4 + 3 + 4 + 2 + 2 + 4 + 8 + 2 * (8 + 4 + 2) + 2); /* and W, h3 */
    seen = calloc(f->ir.nnodes, 1);
    stack = malloc(f->ir.nnodes * sizeof(*stack));
    assert_non_null(seen);
    assert_non_null(stack);
    seen[f->root] = 1;
    stack[sp++] = f->root;
    while (sp) {
        const struct ta_node *n = &f->ir.nodes[stack[--sp]];
        uint32_t k;
        for (k = 0; k < n->nargs; k++) {
            uint32_t a = ta_ir_args(&f->ir, n)[k];
            if (!seen[a]) {
                seen[a] = 1;
                stack[sp++] = a;
            }
        }
    }
    for (i = 0; i < f->nmarks; i++) {
        assert_true(f->marks[i] > 0 && f->marks[i] < f->ir.nnodes);
        assert_true(seen[f->marks[i]]);
    }
    free(seen);
    free(stack);
}

static void test_only_primitives(void **state)
{
    size_t i, c;
    int h;
    (void)state;
    for (i = 0; i < ta_preset_count(); i++) {
        ta_scene *s = NULL;
        ta_prog *p = NULL;
        struct ta_error err;
        assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(i), NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        for (c = 0; c < TA_ARRAY_SIZE(dcfg) + TA_ARRAY_SIZE(fcfg); c++) {
            const struct cfg *cf = c < TA_ARRAY_SIZE(dcfg) ? &dcfg[c] : &fcfg[c - TA_ARRAY_SIZE(dcfg)];
            struct ta_xprog x;
            assert_int_equal(ta_expand(&x, p, &cf->p, &err), 0);
            check_primitive(&x.ir, 0);
            for (h = 0; h < TA_XF_COUNT; h++) {
                /* a helper exists exactly when it is called, and only as asked */
                assert_int_equal(x.fn[h].built, (x.used >> h) & 1);
                if (x.fn[h].built) {
                    assert_true((cf->p.functions >> h) & 1);
                    check_primitive(&x.fn[h].ir, 0);
                    check_marks(&x.fn[h], h, cf->p.stage_marks);
                }
            }
            /* a scalar target holds no vector op but VEC, VX/VY/VZ of P */
            if (cf->p.scalar) {
                size_t k;
                for (k = 1; k < x.ir.nnodes; k++) {
                    const struct ta_node *n = &x.ir.nodes[k];
                    if (n->type == TA_T_V)
                        assert_true(n->op == TA_OP_VEC || n->op == TA_OP_P ||
                                    n->op == TA_OP_CONSTV);
                    if (n->op == TA_OP_VX || n->op == TA_OP_VY || n->op == TA_OP_VZ)
                        assert_int_equal(x.ir.nodes[ta_ir_args(&x.ir, n)[0]].op, TA_OP_P);
                    assert_true(n->op != TA_OP_MIX && n->op != TA_OP_CLAMP && n->op != TA_OP_MOD &&
                                n->op != TA_OP_SMOOTHSTEP && n->op != TA_OP_STEP &&
                                n->op != TA_OP_DOT && n->op != TA_OP_LENGTH);
                }
            }
            ta_xprog_free(&x);
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
}

/* Kept composite ops stay (native mode); the rest is expanded. */
static void test_keep(void **state)
{
    struct ta_prog *p = ir_op_prog(TA_OP_FBM4, 0);
    struct ta_expand_params ep;
    struct ta_xprog x;
    struct ta_error err;
    size_t i, n3 = 0;
    (void)state;
    memset(&ep, 0, sizeof(ep));
    ep.scalar = 1;
    ep.keep = 1ull << TA_OP_NOISE3;
    ep.seed_offset[0] = 1.7;
    ep.seed_offset[1] = 3.1;
    ep.seed_offset[2] = 2.3;
    assert_int_equal(ta_expand(&x, p, &ep, &err), 0);
    check_primitive(&x.ir, ep.keep);
    for (i = 1; i < x.ir.nnodes; i++)
        n3 += x.ir.nodes[i].op == TA_OP_NOISE3;
    /* 16 guarded octaves (the count depends on time), two 3-D slices each */
    assert_int_equal(n3, 2 * TA_MAX_OCTAVES);
    ta_xprog_free(&x);
    ta_prog_destroy(&p);
}

/* The values of op(x) (op(y, x) for atan2) at n points (x, y, 0) from
 * the op's helper (atan2_poly and trig_poly on), expanded for a float
 * target and run in float. */
static void helper_values(int op, size_t n, const float *px, const float *py, float *out)
{
    struct ta_prog *p = prog_new();
    struct ta_ir *ir = &p->ir;
    uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0), a[2], v;
    struct ta_expand_params xp;
    struct ta_xprog x;
    struct ta_error err;
    float *pz = calloc(n ? n : 1, sizeof(*pz));
    int two = op == TA_OP_ATAN2 || op == TA_OP_POW;
    int h = op == TA_OP_ATAN2 ? TA_XF_ATAN2 : op == TA_OP_POW ? TA_XF_POW
          : op == TA_OP_SIN ? TA_XF_SIN : op == TA_OP_COS ? TA_XF_COS : TA_XF_EXP;
    assert_non_null(pz);
    a[0] = ta_ir_op1(ir, op == TA_OP_ATAN2 ? TA_OP_VY : TA_OP_VX, P);
    a[1] = ta_ir_op1(ir, TA_OP_VX, P);
    if (op == TA_OP_POW) { /* pow(x, y) */
        a[0] = ta_ir_op1(ir, TA_OP_VX, P);
        a[1] = ta_ir_op1(ir, TA_OP_VY, P);
    }
    v = ta_ir_op(ir, (enum ta_op)op, a, two ? 2 : 1, 0, 0);
    prog_finish(p, ta_ir_op3(ir, TA_OP_VEC, v, v, v), v);
    memset(&xp, 0, sizeof(xp));
    xp.single = 1;
    xp.functions = (1u << TA_XF_COUNT) - 1;
    xp.atan2_poly = 1;
    xp.trig_poly = 1;
    xp.pow_poly = 1;
    assert_int_equal(ta_expand(&x, p, &xp, &err), 0);
    assert_true((x.used >> h) & 1);
    assert_int_equal(ta_xevalf(&x, 0, n, px, py ? py : pz, pz, NULL, NULL, NULL, out), 0);
    free(pz);
    ta_xprog_free(&x);
    ta_prog_destroy(&p);
}

/* The sin and cos helpers of targets whose own are approximations (OSL),
 * run in float over |x| <= 1000: within SINCOS_ABS of the exact value (the
 * C float evaluator's sinf and cosf are as far from it as one float
 * rounding, about 6e-8); exp over [-80, 80] within 4 ulp. */
#define SINCOS_ABS 1.2e-7
static void test_sincos(void **state)
{
    enum { N = 200001 };
    static float px[N], got[N];
    double worst[3] = { 0, 0, 0 };
    int f, i;
    (void)state;
    for (i = 0; i < N; i++)
        px[i] = (float)((i - N / 2) * 0.01);
    for (f = 0; f < 2; f++) {
        helper_values(f ? TA_OP_COS : TA_OP_SIN, N, px, NULL, got);
        for (i = 0; i < N; i++) {
            double want = f ? cos((double)px[i]) : sin((double)px[i]);
            double e = fabs((double)got[i] - want);
            if (!(e <= SINCOS_ABS))
                fail_msg("%s(%.9g) = %.9g, exact %.9g", f ? "cos" : "sin", (double)px[i],
                         (double)got[i], want);
            worst[f] = e > worst[f] ? e : worst[f];
        }
    }
    print_message("sin, cos: %d float values each over |x| <= 1000, largest error %.3g, %.3g\n",
                  N, worst[0], worst[1]);
    for (i = 0; i < N; i++)
        px[i] = (float)((i - N / 2) * 0.0008);
    helper_values(TA_OP_EXP, N, px, NULL, got);
    for (i = 0; i < N; i++) {
        double want = exp((double)px[i]);
        double e = fabs((double)got[i] - want) / ldexp(1, ilogb(want) - 23);
        if (!(e <= 4))
            fail_msg("exp(%.9g) = %.9g, exact %.9g: %.1f ulp", (double)px[i], (double)got[i],
                     want, e);
        worst[2] = e > worst[2] ? e : worst[2];
    }
    print_message("exp: %d float values over [-80, 80], largest error %.2f ulp\n", N, worst[2]);
}

/* The atan2 helper of targets whose own atan is inaccurate (GLSL: llvmpipe
 * is 50 ulp off near 45 degrees), run in float: within 4 ulp of the exact
 * atan2 on a grid of every octant, the axes and the diagonals, at
 * magnitudes 1e-3..1e3. */
static void test_atan2(void **state)
{
    enum { N = 41 };
    static float px[N * N * 7], py[N * N * 7], got[N * N * 7];
    double worst = 0;
    size_t n = 0, i;
    int j, k, m;
    (void)state;
    for (m = -3; m <= 3; m++)
        for (j = 0; j < N; j++)
            for (k = 0; k < N; k++) {
                px[n] = (float)((j - N / 2) * pow(10, m) / (N / 2));
                py[n++] = (float)((k - N / 2) * pow(10, m) / (N / 2));
            }
    helper_values(TA_OP_ATAN2, n, px, py, got);
    for (i = 0; i < n; i++) {
        double want = atan2((double)py[i], (double)px[i]);
        double ulp = want == 0 ? ldexp(1, -149) : ldexp(1, ilogb(want) - 23);
        double e = fabs((double)got[i] - want) / ulp;
        if (!(e <= 4))
            fail_msg("atan2(%.9g, %.9g) = %.9g, exact %.9g: %.1f ulp", (double)py[i],
                     (double)px[i], (double)got[i], want, e);
        worst = e > worst ? e : worst;
    }
    print_message("atan2: %zu float values, largest error %.2f ulp\n", n, worst);
}

/* The pow helper of targets whose own pow is exp2(y log2 x) in float
 * (GLSL on llvmpipe and SwiftShader), run in float against the exact
 * value: within 4 ulp for |y| <= 4 at every size of x (its error grows
 * with |y log2 m|, m the mantissa of x in [sqrt 1/2, sqrt 2], not with
 * the exponent of x: 5.8 ulp at |y| <= 8), on x = 2^(k/16 + i/64) (k/16
 * in [-148, 127], i in 0..3) times y in [-4, 4] where the result is a normal
 * float, and on the time functions' range, x in [0, 1] in steps of
 * 2^-12, y in (0, 4] (power: t^p); the
 * edges: x = 0 (0, 1, infinity), x < 0 with an integer y (the sign),
 * overflow to infinity and underflow to 0. */
static void test_pow(void **state)
{
    enum { NX = 275 * 16 + 1, NY = 65, NT = 4097, NT_Y = 64 };
    static float px[NX * NY + NT * NT_Y], py[NX * NY + NT * NT_Y];
    static float got[NX * NY + NT * NT_Y];
    static const float ex[][3] = {
        { 0, 2, 0 }, { 0, 0, 1 }, { 0, -1, INFINITY }, { -2, 3, -8 }, { -2, 2, 4 },
        { -0.5f, -3, -8 }, { 2, 128, INFINITY }, { 4, 64.5f, INFINITY }, { 2, -150, 0 },
        { 1, 1e30f, 1 }, { 0.5f, 127, 0x1p-127f }, { 2, -149, 0x1p-149f },
    };
    float ax[TA_ARRAY_SIZE(ex)], ay[TA_ARRAY_SIZE(ex)], ag[TA_ARRAY_SIZE(ex)];
    double worst = 0, worst_t = 0;
    size_t n = 0, i;
    int j, k;
    (void)state;
    for (k = 0; k < NX; k++)
        for (j = 0; j < NY; j++) {
            px[n] = (float)exp2((k - 148 * 16) / 16.0 + 1.0 / 64 * (j % 4));
            py[n++] = (float)((j - NY / 2) * 0.125);
        }
    for (k = 0; k < NT; k++)
        for (j = 1; j <= NT_Y; j++) {
            px[n] = (float)(k / 4096.0);
            py[n++] = (float)(j * 0.0625);
        }
    helper_values(TA_OP_POW, n, px, py, got);
    for (i = 0; i < n; i++) {
        double want = pow((double)px[i], (double)py[i]), e;
        if (!(fabs(want) >= 0x1p-126 && fabs(want) <= 0x1.fffffep127))
            continue; /* subnormal, 0 or infinite: the edges below */
        e = fabs((double)got[i] - want) / ldexp(1, ilogb(want) - 23);
        if (!(e <= 4))
            fail_msg("pow(%.9g, %.9g) = %.9g, exact %.9g: %.1f ulp", (double)px[i],
                     (double)py[i], (double)got[i], want, e);
        if (i < (size_t)NX * NY)
            worst = e > worst ? e : worst;
        else
            worst_t = e > worst_t ? e : worst_t;
    }
    for (i = 0; i < TA_ARRAY_SIZE(ex); i++) {
        ax[i] = ex[i][0];
        ay[i] = ex[i][1];
    }
    helper_values(TA_OP_POW, TA_ARRAY_SIZE(ex), ax, ay, ag);
    for (i = 0; i < TA_ARRAY_SIZE(ex); i++)
        if (!(ag[i] == ex[i][2]))
            fail_msg("pow(%.9g, %.9g) = %.9g, not %.9g", (double)ax[i], (double)ay[i],
                     (double)ag[i], (double)ex[i][2]);
    print_message("pow: %d float values, x = 2^-148..2^127, |y| <= 4: largest error %.2f ulp; "
                  "%d on x in [0, 1], y in (0, 4]: %.2f ulp\n",
                  NX * NY, worst, NT * NT_Y, worst_t);
}

/* Every backend has a template for every primitive op. */
static void test_templates(void **state)
{
    size_t b;
    unsigned op;
    (void)state;
    for (b = 0; b < ta_nemitters; b++) {
        const struct ta_emitter *e = ta_emitters[b];
        if (!strcmp(e->name, "ir"))
            continue; /* the text dump names every op */
        if (!e->tmpl)
            fail_msg("the %s backend has no op templates", e->name);
        for (op = 0; op < TA_OP_COUNT; op++)
            if (ta_op_primitive(op) && !ta_emitter_tmpl(e, op))
                fail_msg("the %s backend has no template for %s", e->name, ta_opinfo[op].name);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ops_double),
        cmocka_unit_test(test_effects_double),
        cmocka_unit_test(test_presets_double),
        cmocka_unit_test(test_noise_float),
        cmocka_unit_test(test_every_cell),
        cmocka_unit_test(test_splines_float),
        cmocka_unit_test(test_only_primitives),
        cmocka_unit_test(test_keep),
        cmocka_unit_test(test_atan2),
        cmocka_unit_test(test_pow),
        cmocka_unit_test(test_sincos),
        cmocka_unit_test(test_templates),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
