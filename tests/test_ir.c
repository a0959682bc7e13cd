/*
 * test_ir.c: the IR builder, folding and pruning, the batched evaluator
 * against a scalar node-by-node evaluation, and the IR dump.
 */
#include <ctype.h>
#include <stdlib.h>
#include <string.h>

#include "test_common.h"
#include "test_prog.h"

#include "ir.h"
#include "prog_int.h"
#include "ir_walk.h"
#include <texanim/texanim.h>

static void compare_batch_scalar(struct ta_prog *p, uint64_t seed, int exact)
{
    enum { N = 777 };
    static double x[N], y[N], z[N], r[N], g[N], b[N], v[N];
    static float xf[N], yf[N], zf[N], rf[N], gf[N], bf[N], vf[N];
    int trial, i;
    for (trial = 0; trial < 4; trial++) {
        double t = test_rng_range(&seed, 0, 1);
        for (i = 0; i < N; i++) {
            x[i] = test_rng_range(&seed, -4, 4);
            y[i] = test_rng_range(&seed, -4, 4);
            z[i] = test_rng_range(&seed, -4, 4);
            xf[i] = (float)x[i];
            yf[i] = (float)y[i];
            zf[i] = (float)z[i];
        }
        assert_int_equal(ta_eval(p, t, N, x, y, z, r, g, b, v), 0);
        assert_int_equal(ta_evalf(p, (float)t, N, xf, yf, zf, rf, gf, bf, vf), 0);
        for (i = 0; i < N; i++) {
            double rgb[3], val;
            ir_walk(p, x[i], y[i], z[i], t, rgb, &val);
            if (exact) {
                assert_true(memcmp(&rgb[0], &r[i], sizeof(double)) == 0 || (rgb[0] != rgb[0] && r[i] != r[i]));
                assert_true(memcmp(&rgb[1], &g[i], sizeof(double)) == 0 || (rgb[1] != rgb[1] && g[i] != g[i]));
                assert_true(memcmp(&rgb[2], &b[i], sizeof(double)) == 0 || (rgb[2] != rgb[2] && b[i] != b[i]));
                assert_true(memcmp(&val, &v[i], sizeof(double)) == 0 || (val != val && v[i] != v[i]));
            }
        }
    }
}

/* Every op, fed by varying inputs, evaluated in blocks equals the scalar
 * node evaluator bit for bit (double). */
static void test_ops_batch_equals_scalar(void **state)
{
    int op;
    (void)state;
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++) {
        if (op == TA_OP_CALL) /* only in expanded programs */
            continue;
        struct ta_prog *p = prog_new();
        struct ta_ir *ir = &p->ir;
        const struct ta_opinfo *oi = &ta_opinfo[op];
        uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
        uint32_t X = ta_ir_op1(ir, TA_OP_VX, P), Y = ta_ir_op1(ir, TA_OP_VY, P);
        uint32_t Z = ta_ir_op1(ir, TA_OP_VZ, P);
        uint32_t T = ta_ir_op(ir, TA_OP_NTIME, NULL, 0, 0, 0);
        uint32_t fargs[5] = { X, Y, Z, ta_ir_op2(ir, TA_OP_ADD, X, Y), T };
        uint32_t args[8], res, color, value;
        int nargs = oi->nargs, k;
        if (op == TA_OP_VX || op == TA_OP_VY || op == TA_OP_VZ) {
            /* covered by every other test */
        }
        if (op == TA_OP_SPLINE || op == TA_OP_SPLINEV)
            nargs = 7;
        for (k = 0; k < nargs; k++) {
            char want = (char)toupper((unsigned char)(oi->nargs >= 0 ? oi->args[k] : oi->args[k ? 1 : 0]));
            if (want == 'V')
                args[k] = k == 0 ? P : ta_ir_op3(ir, TA_OP_VEC, fargs[(k + 1) % 4], fargs[k % 4], T);
            else
                args[k] = fargs[k % 5];
        }
        if (op == TA_OP_FBM || op == TA_OP_TURB) {
            args[1] = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 2.5), T);
            args[2] = ta_ir_const(ir, 2);
            args[3] = ta_ir_const(ir, 0.5);
        }
        if (op == TA_OP_FBM4 || op == TA_OP_TURB4) {
            args[2] = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 2.5), T);
            args[3] = ta_ir_const(ir, 2);
            args[4] = ta_ir_const(ir, 0.5);
        }
        if (op == TA_OP_SPLINE || op == TA_OP_SPLINEV)
            args[0] = ta_ir_op1(ir, TA_OP_NOISE3, P);
        if (op == TA_OP_SQRT || op == TA_OP_POW)
            args[0] = ta_ir_op1(ir, TA_OP_ABS, args[0]);
        res = ta_ir_op(ir, (enum ta_op)op, args, (uint32_t)nargs,
                       op == TA_OP_SPLINE || op == TA_OP_SPLINEV ? TA_SPLINE_CATMULL_ROM : 3,
                       op == TA_OP_NOISE4 || op == TA_OP_FBM4 || op == TA_OP_TURB4 ? 5 : 0);
        assert_int_not_equal(res, 0);
        if (oi->result == TA_T_V) {
            color = res;
            value = ta_ir_op1(ir, TA_OP_VX, res);
        } else {
            color = ta_ir_op3(ir, TA_OP_VEC, res, X, res);
            value = res;
        }
        prog_finish(p, color, value);
        compare_batch_scalar(p, 0x1234567u + (uint64_t)op, 1);
        ta_prog_destroy(&p);
    }
}

static void test_builder_folds_and_shares(void **state)
{
    struct ta_ir ir;
    uint32_t a, b, c, d, P;
    (void)state;
    assert_int_equal(ta_ir_init(&ir), 0);
    a = ta_ir_const(&ir, 2);
    b = ta_ir_const(&ir, 3);
    c = ta_ir_op2(&ir, TA_OP_MUL, a, b);
    assert_int_equal(ir.nodes[c].op, TA_OP_CONST);
    assert_true(ir.nodes[c].imm[0] == 6);
    P = ta_ir_op(&ir, TA_OP_P, NULL, 0, 0, 0);
    d = ta_ir_op1(&ir, TA_OP_VX, P);
    /* identical nodes are shared */
    assert_int_equal(ta_ir_op1(&ir, TA_OP_VX, P), d);
    assert_int_equal(ta_ir_op(&ir, TA_OP_P, NULL, 0, 0, 0), P);
    assert_false(ir.nodes[d].uniform);
    /* identities */
    assert_int_equal(ta_ir_op2(&ir, TA_OP_MUL, d, ta_ir_const(&ir, 1)), d);
    assert_int_equal(ta_ir_op2(&ir, TA_OP_ADD, ta_ir_const(&ir, 0), d), d);
    /* uniform typing */
    assert_true(ir.nodes[ta_ir_op(&ir, TA_OP_NTIME, NULL, 0, 0, 0)].uniform);
    /* type errors make the builder fail, stickily */
    assert_int_equal(ta_ir_op2(&ir, TA_OP_ADD, P, d), 0);
    assert_int_not_equal(ir.failed, 0);
    assert_int_equal(ta_ir_const(&ir, 5), 0);
    ta_ir_free(&ir);
}

static void test_deep_chain_is_linear(void **state)
{
    struct ta_ir ir;
    uint32_t P, v;
    int i;
    (void)state;
    assert_int_equal(ta_ir_init(&ir), 0);
    P = ta_ir_op(&ir, TA_OP_P, NULL, 0, 0, 0);
    v = ta_ir_op1(&ir, TA_OP_VX, P);
    for (i = 0; i < 10000; i++) {
        /* each step uses v twice; shared, so one node per step */
        v = ta_ir_op2(&ir, TA_OP_ADD, ta_ir_op1(&ir, TA_OP_SIN, v), ta_ir_op1(&ir, TA_OP_SIN, v));
    }
    assert_int_equal(ir.failed, 0);
    assert_true(ir.nnodes < 3 + 2 * 10000 + 2);
    ta_ir_free(&ir);
}

static void build_scene(ta_scene *s, int with_bindings)
{
    static const double pal[4][3] = { { 0, 0, 0.2 }, { 0.1, 0.5, 0.9 }, { 0.9, 0.9, 0.3 }, { 1, 1, 1 } };
    const double dir[3] = { 0.3, 1, -0.2 };
    struct ta_binding bind;
    struct ta_error err;
    ta_effect *e;
    assert_int_equal(ta_scene_add(s, "linear", &e, &err), 0);
    assert_int_equal(ta_effect_set_vec3(e, "direction", dir, &err), 0);
    assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
    if (with_bindings) {
        memset(&bind, 0, sizeof(bind));
        ta_timefn_default(&bind.f);
        bind.a = 3;
        bind.b = 2.5;
        bind.f.kind = TA_TIMEFN_SMOOTHSTEP;
        assert_int_equal(ta_effect_bind(e, "octaves", &bind, &err), 0);
        bind.a = 0.4;
        bind.b = 0.2;
        bind.f.kind = TA_TIMEFN_IDENTITY;
        assert_int_equal(ta_effect_bind(e, "gain", &bind, &err), 0);
        bind.a = 1;
        bind.b = -0.5;
        bind.f.kind = TA_TIMEFN_POWER;
        bind.f.p = 2;
        assert_int_equal(ta_effect_bind(e, "amplitude", &bind, &err), 0);
    }
    assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
    assert_int_equal(ta_effect_set_colors(e, "colors", 4, pal, &err), 0);
}

/* Folded and unfolded programs give the same values for many random points
 * and times; folding removes every trace of time. */
static void test_fold_equals_unfolded(void **state)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    uint64_t seed = 99;
    int trial;
    (void)state;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    build_scene(s, 1);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    assert_true(ta_prog_uses_time(p));
    compare_batch_scalar((struct ta_prog *)p, 7, 1);
    for (trial = 0; trial < 20; trial++) {
        enum { N = 300 };
        double x[N], y[N], z[N], r1[N], g1[N], b1[N], v1[N], r2[N], g2[N], b2[N], v2[N];
        double t = trial < 2 ? trial : test_rng_range(&seed, 0, 1);
        ta_prog *f = NULL;
        int i;
        for (i = 0; i < N; i++) {
            x[i] = test_rng_range(&seed, -3, 3);
            y[i] = test_rng_range(&seed, -3, 3);
            z[i] = test_rng_range(&seed, -3, 3);
        }
        assert_int_equal(ta_prog_fold(&f, p, t, &err), 0);
        assert_false(ta_prog_uses_time(f));
        assert_true(ta_prog_size(f) <= ta_prog_size(p));
        assert_int_equal(ta_eval(p, t, N, x, y, z, r1, g1, b1, v1), 0);
        /* the folded program ignores the ntime it is given */
        assert_int_equal(ta_eval(f, 0.123, N, x, y, z, r2, g2, b2, v2), 0);
        assert_memory_equal(r1, r2, sizeof(r1));
        assert_memory_equal(g1, g2, sizeof(g1));
        assert_memory_equal(b1, b2, sizeof(b1));
        assert_memory_equal(v1, v2, sizeof(v1));
        ta_prog_destroy(&f);
        assert_null(f);
    }
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

/* Nodes that do not reach an output are pruned; a static scene has no time. */
static void test_pruning(void **state)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL, *f = NULL;
    struct ta_error err;
    (void)state;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    build_scene(s, 1);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    assert_int_equal(ta_prog_fold(&f, p, 0.5, &err), 0);
    /* after folding, no op depends on time: every uniform node is a constant */
    {
        const struct ta_ir *ir = &((struct ta_prog *)f)->ir;
        size_t i;
        for (i = 1; i < ir->nnodes; i++)
            if (ir->nodes[i].uniform)
                assert_true(ir->nodes[i].op == TA_OP_CONST || ir->nodes[i].op == TA_OP_CONSTV);
    }
    ta_prog_destroy(&f);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    /* a rebuild keeps only what reaches the roots */
    {
        struct ta_ir in, out;
        uint32_t P, keep, drop, roots[1];
        assert_int_equal(ta_ir_init(&in), 0);
        P = ta_ir_op(&in, TA_OP_P, NULL, 0, 0, 0);
        keep = ta_ir_op1(&in, TA_OP_NOISE3, P);
        drop = ta_ir_op1(&in, TA_OP_SNOISE3, P);
        (void)drop;
        roots[0] = keep;
        assert_int_equal(ta_ir_rebuild(&out, &in, roots, 1, 0, 0, 0, NULL), 0);
        assert_int_equal(out.nnodes, 3); /* none, P, noise3 */
        assert_int_equal(out.nodes[roots[0]].op, TA_OP_NOISE3);
        ta_ir_free(&in);
        ta_ir_free(&out);
    }
}

static void test_float_close_to_double(void **state)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    enum { N = 4096 };
    static double x[N], y[N], z[N], r[N], v[N];
    static float xf[N], yf[N], zf[N], rf[N], vf[N];
    double maxd = 0;
    uint64_t seed = 5;
    int i;
    (void)state;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    build_scene(s, 1);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    for (i = 0; i < N; i++) {
        xf[i] = (float)test_rng_range(&seed, -2, 2);
        yf[i] = (float)test_rng_range(&seed, -2, 2);
        zf[i] = (float)test_rng_range(&seed, -2, 2);
        x[i] = xf[i];
        y[i] = yf[i];
        z[i] = zf[i];
    }
    assert_int_equal(ta_eval(p, 0.25, N, x, y, z, r, NULL, NULL, v), 0);
    assert_int_equal(ta_evalf(p, 0.25f, N, xf, yf, zf, rf, NULL, NULL, vf), 0);
    for (i = 0; i < N; i++) {
        double d = fabs(v[i] - (double)vf[i]);
        maxd = d > maxd ? d : maxd;
    }
    printf("float vs double texture value: max |diff| %.3g\n", maxd);
    assert_true(maxd < 8e-6); /* measured 8.55e-7 */
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

static void test_ir_dump(void **state)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_emit_params ep;
    struct ta_text a, b;
    struct ta_error err;
    (void)state;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    build_scene(s, 1);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    ta_emit_params_default(&ep);
    ep.backend = "ir";
    assert_int_equal(ta_emit(p, &ep, &a, &err), 0);
    assert_int_equal(ta_emit(p, &ep, &b, &err), 0);
    assert_int_equal(a.len, b.len);
    assert_memory_equal(a.data, b.data, a.len);
    assert_non_null(strstr(a.data, "= fbm "));
    assert_non_null(strstr(a.data, "= ntime"));
    assert_non_null(strstr(a.data, "basis=catmull-rom"));
    assert_non_null(strstr(a.data, "out color %"));
    assert_true(strlen(a.data) == a.len);
    ta_text_free(&a);
    ta_text_free(&b);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_builder_folds_and_shares),
        cmocka_unit_test(test_deep_chain_is_linear),
        cmocka_unit_test(test_ops_batch_equals_scalar),
        cmocka_unit_test(test_fold_equals_unfolded),
        cmocka_unit_test(test_pruning),
        cmocka_unit_test(test_float_close_to_double),
        cmocka_unit_test(test_ir_dump),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
