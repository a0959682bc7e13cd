/*
 * test_eval_paths.c: every SIMD path of the block evaluator (lib/cpu.h,
 * lib/eval_kern.c) gives the portable path's bits, for ta_eval and
 * ta_evalf: every preset and one program per op (tests/test_prog.h), on
 * point counts that fill, split and under-fill a block, at several times.
 * Under valgrind, which hides AVX-512, fewer paths run.
 */
#include "test_common.h"
#include "test_prog.h"

#include "cpu.h"
#include "eval_int.h"
#include "texanim/presets.h"
#include "texanim/prog.h"
#include "texanim/scene.h"

#define NPTS 300

struct pts {
    double x[NPTS], y[NPTS], z[NPTS];
    float xf[NPTS], yf[NPTS], zf[NPTS];
};

static void pts_make(struct pts *p, uint64_t seed, double span)
{
    uint64_t s = seed;
    size_t i;
    for (i = 0; i < NPTS; i++) {
        p->x[i] = test_rng_range(&s, -span, span);
        p->y[i] = test_rng_range(&s, -span, span);
        p->z[i] = test_rng_range(&s, -span / 4, span / 4);
        /* a few exact lattice points, zeros and half-integers */
        if (i % 37 == 0)
            p->x[i] = floor(p->x[i]);
        if (i % 41 == 0)
            p->y[i] = 0;
        if (i % 43 == 0)
            p->z[i] = floor(p->z[i]) + 0.5;
        p->xf[i] = (float)p->x[i];
        p->yf[i] = (float)p->y[i];
        p->zf[i] = (float)p->z[i];
    }
}

/* The point counts: one, a partial block, a block, a block and a bit. */
static const size_t counts[] = { 1, 7, 128, 129, NPTS };
static const double times[] = { 0, 0.375, 0.9 };

static int paths_checked;

/* Evaluates p on every supported path and compares with the portable one. */
static void check_prog(const ta_prog *p, const char *what, const struct pts *pt)
{
    static double ref[4][NPTS], got[4][NPTS];
    static float reff[4][NPTS], gotf[4][NPTS];
    size_t ci, ti, k;
    int path;
    for (ci = 0; ci < sizeof(counts) / sizeof(counts[0]); ci++) {
        size_t n = counts[ci];
        for (ti = 0; ti < sizeof(times) / sizeof(times[0]); ti++) {
            double t = times[ti];
            memset(ref, 0, sizeof(ref));
            memset(reff, 0, sizeof(reff));
            assert_int_equal(ta_eval_path(p, TA_SIMD_PORTABLE, t, n, pt->x, pt->y, pt->z,
                                          ref[0], ref[1], ref[2], ref[3]), 0);
            assert_int_equal(ta_evalf_path(p, TA_SIMD_PORTABLE, (float)t, n, pt->xf, pt->yf,
                                           pt->zf, reff[0], reff[1], reff[2], reff[3]), 0);
            /* the public calls agree with the portable path too */
            assert_int_equal(ta_eval(p, t, n, pt->x, pt->y, pt->z, got[0], got[1], got[2],
                                     got[3]), 0);
            for (k = 0; k < 4; k++)
                if (memcmp(ref[k], got[k], n * sizeof(double))) {
                    print_error("%s: ta_eval differs from the portable path (n %zu, t %g)\n",
                                what, n, t);
                    fail();
                }
            for (path = TA_SIMD_PORTABLE + 1; path < TA_SIMD_COUNT; path++) {
                if (!ta_simd_supported((enum ta_simd)path))
                    continue;
                paths_checked |= 1 << path;
                memset(got, 0x5a, sizeof(got));
                memset(gotf, 0x5a, sizeof(gotf));
                assert_int_equal(ta_eval_path(p, (enum ta_simd)path, t, n, pt->x, pt->y, pt->z,
                                              got[0], got[1], got[2], got[3]), 0);
                assert_int_equal(ta_evalf_path(p, (enum ta_simd)path, (float)t, n, pt->xf,
                                               pt->yf, pt->zf, gotf[0], gotf[1], gotf[2],
                                               gotf[3]), 0);
                for (k = 0; k < 4; k++) {
                    if (memcmp(ref[k], got[k], n * sizeof(double))) {
                        print_error("%s: double, path %s, output %zu differs (n %zu, t %g)\n",
                                    what, ta_simd_name((enum ta_simd)path), k, n, t);
                        fail();
                    }
                    if (memcmp(reff[k], gotf[k], n * sizeof(float))) {
                        print_error("%s: float, path %s, output %zu differs (n %zu, t %g)\n",
                                    what, ta_simd_name((enum ta_simd)path), k, n, t);
                        fail();
                    }
                }
            }
        }
    }
}

static void test_presets_every_path(void **state)
{
    static struct pts pt;
    size_t i;
    (void)state;
    pts_make(&pt, 0x5eedu, 3);
    for (i = 0; i < ta_preset_count(); i++) {
        const char *name = ta_preset_name(i);
        struct ta_error err;
        ta_scene *s = NULL;
        ta_prog *p = NULL;
        assert_int_equal(ta_scene_load_preset(&s, name, NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        check_prog(p, name, &pt);
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
}

static void test_ops_every_path(void **state)
{
    static struct pts pt;
    int op, variant;
    (void)state;
    pts_make(&pt, 0x0b5u, 2.5);
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++) {
        if (op == TA_OP_CALL)
            continue;
        for (variant = 0; variant < (op == TA_OP_SPLINE || op == TA_OP_SPLINEV
                                         ? (int)TA_SPLINE_BASIS_COUNT : 2); variant++) {
            struct ta_prog *p = ir_op_prog(op, variant);
            char what[64];
            snprintf(what, sizeof(what), "op %s variant %d", ta_opinfo[op].name, variant);
            check_prog(p, what, &pt);
            ta_prog_destroy(&p);
        }
    }
}

/* Constant knots, for every basis: the vectorised uniform-knot spline, and
 * values outside [0,1] and NaN. */
static void test_uniform_splines(void **state)
{
    static struct pts pt;
    int b, v;
    (void)state;
    pts_make(&pt, 0x77u, 1.5);
    for (b = 0; b < (int)TA_SPLINE_BASIS_COUNT; b++) {
        for (v = 0; v < 2; v++) {
            struct ta_prog *p = prog_new();
            struct ta_ir *ir = &p->ir;
            uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
            uint32_t X = ta_ir_op1(ir, TA_OP_VX, P), Y = ta_ir_op1(ir, TA_OP_VY, P);
            uint32_t args[TA_SPLINE_MAX_KNOTS + 1], res, col, val;
            uint32_t nk = b == TA_SPLINE_HERMITE ? 10 : b == TA_SPLINE_BEZIER ? 13 : 11, k;
            /* x in [-1.5, 1.5] covers both clamps; x/y is NaN at 0/0 */
            args[0] = v ? ta_ir_op2(ir, TA_OP_DIV, X, ta_ir_op2(ir, TA_OP_MUL, Y,
                                                                 ta_ir_const(ir, 0)))
                        : X;
            for (k = 1; k <= nk; k++)
                args[k] = ta_ir_constv(ir, k * 0.37 - 1, 1 - k * 0.11, k % 3 ? 0.5 : -0.25);
            res = ta_ir_op(ir, TA_OP_SPLINEV, args, nk + 1, b, 0);
            for (k = 1; k <= nk; k++)
                args[k] = ta_ir_const(ir, k * k * 0.01 - 0.3);
            val = ta_ir_op(ir, TA_OP_SPLINE, args, nk + 1, b, 0);
            col = ta_ir_op2(ir, TA_OP_VSCALE, res, val);
            prog_finish(p, col, val);
            check_prog(p, "uniform-knot spline", &pt);
            ta_prog_destroy(&p);
        }
    }
}

/* A colour that is a constant and one that is noise of P: the plan's
 * constant outputs and a single-node program (the fixed-cost cases). */
static void test_small_programs(void **state)
{
    static struct pts pt;
    struct ta_prog *p;
    double r[NPTS], g[NPTS], b[NPTS], v[NPTS];
    size_t i;
    (void)state;
    pts_make(&pt, 0x99u, 4);
    p = prog_new();
    {
        uint32_t c = ta_ir_constv(&p->ir, 0.25, 0.5, 0.75);
        prog_finish(p, c, ta_ir_const(&p->ir, 2));
    }
    check_prog(p, "constant colour", &pt);
    assert_int_equal(ta_eval(p, 0.5, NPTS, pt.x, pt.y, pt.z, r, g, b, v), 0);
    for (i = 0; i < NPTS; i++) {
        assert_true(r[i] == 0.25 && g[i] == 0.5 && b[i] == 0.75 && v[i] == 2);
    }
    ta_prog_destroy(&p);
    p = prog_new();
    {
        uint32_t P = ta_ir_op(&p->ir, TA_OP_P, NULL, 0, 0, 0);
        uint32_t nz = ta_ir_op(&p->ir, TA_OP_NOISE3, &P, 1, 0, 0);
        prog_finish(p, ta_ir_op3(&p->ir, TA_OP_VEC, nz, nz, nz), nz);
    }
    check_prog(p, "noise of P", &pt);
    /* in place: the outputs may be the point arrays */
    {
        static double x[NPTS], y[NPTS], z[NPTS], want[NPTS];
        memcpy(x, pt.x, sizeof(x));
        memcpy(y, pt.y, sizeof(y));
        memcpy(z, pt.z, sizeof(z));
        assert_int_equal(ta_eval(p, 0, NPTS, pt.x, pt.y, pt.z, NULL, NULL, NULL, want), 0);
        assert_int_equal(ta_eval(p, 0, NPTS, x, y, z, NULL, NULL, NULL, x), 0);
        assert_memory_equal(x, want, sizeof(want));
    }
    ta_prog_destroy(&p);
}

static void test_paths_reported(void **state)
{
    (void)state;
    /* the paths the other tests compared (printed: valgrind hides some) */
    fprintf(stderr, "# paths compared with portable:%s%s\n",
            paths_checked & (1 << TA_SIMD_AVX2) ? " avx2" : "",
            paths_checked & (1 << TA_SIMD_AVX512) ? " avx512" : "");
    /* a path the CPU or the build lacks is refused */
    {
        struct ta_prog *p = prog_new();
        double x = 0, r;
        int path;
        prog_finish(p, ta_ir_constv(&p->ir, 1, 2, 3), ta_ir_const(&p->ir, 4));
        for (path = 0; path <= TA_SIMD_COUNT; path++)
            assert_int_equal(ta_eval_path(p, (enum ta_simd)path, 0, 1, &x, &x, &x, &r, &r, &r,
                                          NULL),
                             ta_simd_supported((enum ta_simd)path) ? 0 : TA_ERR_INVAL);
        ta_prog_destroy(&p);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_presets_every_path),
        cmocka_unit_test(test_ops_every_path),
        cmocka_unit_test(test_uniform_splines),
        cmocka_unit_test(test_small_programs),
        cmocka_unit_test(test_paths_reported),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
