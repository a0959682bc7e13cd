/*
 * test_spline.c: RSL-style splines and palettes (spline.h).
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "texanim/spline.h"

/* |a - b| <= tol, printing both values on failure. */
#define assert_near(a, b, tol)                                                               \
    do {                                                                                     \
        double a_ = (a), b_ = (b), tol_ = (tol);                                             \
        if (!(fabs(a_ - b_) <= tol_)) {                                                      \
            print_error("%s = %.17g, %s = %.17g, |diff| = %.3g > %.3g\n", #a, a_, #b, b_,    \
                        fabs(a_ - b_), tol_);                                                \
            fail();                                                                          \
        }                                                                                    \
    } while (0)

/* Bitwise-equal doubles (same value, NaN never equal), printing on failure. */
#define assert_same(a, b)                                                                    \
    do {                                                                                     \
        double a_ = (a), b_ = (b);                                                           \
        if (!(a_ == b_)) {                                                                   \
            print_error("%s = %.17g != %s = %.17g\n", #a, a_, #b, b_);                       \
            fail();                                                                          \
        }                                                                                    \
    } while (0)

/* ---- a small deterministic generator (xorshift64*) ---- */

struct rng {
    uint64_t s;
};

static double rng_unit(struct rng *r)
{
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return (double)((r->s * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

static double rng_range(struct rng *r, double lo, double hi)
{
    return lo + (hi - lo) * rng_unit(r);
}

/* ---- the test's own copy of the bases (written out independently) ---- */

static const double ref_m[TA_SPLINE_BASIS_COUNT][4][4] = {
    /* catmull-rom */
    { { -0.5, 1.5, -1.5, 0.5 }, { 1, -2.5, 2, -0.5 }, { -0.5, 0, 0.5, 0 }, { 0, 1, 0, 0 } },
    /* linear */
    { { 0, 0, 0, 0 }, { 0, 0, 0, 0 }, { 0, -1, 1, 0 }, { 0, 1, 0, 0 } },
    /* bspline */
    { { -1.0 / 6, 1.0 / 2, -1.0 / 2, 1.0 / 6 },
      { 1.0 / 2, -1, 1.0 / 2, 0 },
      { -1.0 / 2, 0, 1.0 / 2, 0 },
      { 1.0 / 6, 2.0 / 3, 1.0 / 6, 0 } },
    /* bezier */
    { { -1, 3, -3, 1 }, { 3, -6, 3, 0 }, { -3, 3, 0, 0 }, { 1, 0, 0, 0 } },
    /* hermite (P0, T0, P1, T1) */
    { { 2, 1, -2, 1 }, { -3, -2, 3, -1 }, { 0, 1, 0, 0 }, { 1, 0, 0, 0 } },
};

static const int ref_step[TA_SPLINE_BASIS_COUNT] = { 1, 1, 1, 3, 2 };

static const char *const ref_name[TA_SPLINE_BASIS_COUNT] = {
    "catmull-rom", "linear", "bspline", "bezier", "hermite",
};

/* A valid knot count for each basis with a few segments. */
static const size_t some_count[TA_SPLINE_BASIS_COUNT] = { 7, 7, 7, 10, 8 };

static size_t ref_nseg(enum ta_spline_basis b, size_t n)
{
    return (n - 4) / (size_t)ref_step[b] + 1;
}

/* Reference evaluation: segment lookup, then the power row vector times M
 * (w = [t^3 t^2 t 1] . M), then w dotted with the knots. A different
 * association from the library's, so agreement is to rounding only. */
static double ref_eval_stride(enum ta_spline_basis b, double value, size_t n, const double *k,
                              size_t stride)
{
    size_t nseg = ref_nseg(b, n), seg, i;
    double v = value, u, t, pw[4], w[4], sum = 0;
    int row, col;

    if (v < 0)
        v = 0;
    if (v > 1)
        v = 1;
    u = v * (double)nseg;
    seg = (size_t)u;
    if (seg >= nseg)
        seg = nseg - 1;
    t = u - (double)seg;
    i = seg * (size_t)ref_step[b];
    pw[3] = 1;
    pw[2] = t;
    pw[1] = t * t;
    pw[0] = t * t * t;
    for (col = 0; col < 4; col++) {
        w[col] = 0;
        for (row = 0; row < 4; row++)
            w[col] += pw[row] * ref_m[b][row][col];
    }
    for (col = 0; col < 4; col++)
        sum += w[col] * k[(i + (size_t)col) * stride];
    return sum;
}

static double ref_eval(enum ta_spline_basis b, double value, size_t n, const double *k)
{
    return ref_eval_stride(b, value, n, k, 1);
}

static double eval(enum ta_spline_basis b, double value, size_t n, const double *k)
{
    double r = -12345;
    assert_int_equal(ta_spline_eval(b, value, n, k, &r), 0);
    return r;
}

static void random_knots(struct rng *r, double *k, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        k[i] = rng_range(r, -10, 10);
}

/* ---- tests ---- */

static void test_rsl_example(void **state)
{
    static const double k[6] = { 10, 0, 1, 4, 9, -10 };
    double r;
    (void)state;
    assert_near(eval(TA_SPLINE_CATMULL_ROM, 0.0, 6, k), 0.0, 0);
    assert_near(eval(TA_SPLINE_CATMULL_ROM, 1.0 / 3.0, 6, k), 1.0, 0);
    assert_near(eval(TA_SPLINE_CATMULL_ROM, 2.0 / 3.0, 6, k), 4.0, 0);
    assert_near(eval(TA_SPLINE_CATMULL_ROM, 1.0, 6, k), 9.0, 0);
    r = eval(TA_SPLINE_CATMULL_ROM, 0.1, 6, k);
    assert_near(floor(r * 10000 + 0.5) / 10000, -0.5715, 0);
    /* exact value: 0.5 * (-2.7 + 1.8 - 0.243); measured 1.11e-16 */
    assert_near(r, -0.5715, 1e-15);
}

static void test_clamping(void **state)
{
    struct rng r = { 0x9e3779b97f4a7c15ULL };
    double k[TA_SPLINE_MAX_KNOTS];
    int b, rep;
    (void)state;
    for (b = 0; b < TA_SPLINE_BASIS_COUNT; b++) {
        for (rep = 0; rep < 3; rep++) {
            size_t n = some_count[b] + (size_t)rep * (size_t)ref_step[b];
            enum ta_spline_basis bb = (enum ta_spline_basis)b;
            double v0, v1;
            random_knots(&r, k, n);
            v0 = eval(bb, 0.0, n, k);
            v1 = eval(bb, 1.0, n, k);
            assert_same(eval(bb, -1e-300, n, k), v0);
            assert_same(eval(bb, -0.25, n, k), v0);
            assert_same(eval(bb, -7.0, n, k), v0);
            assert_same(eval(bb, -HUGE_VAL, n, k), v0);
            assert_same(eval(bb, 1.0 + 1e-15, n, k), v1);
            assert_same(eval(bb, 1.5, n, k), v1);
            assert_same(eval(bb, 1e300, n, k), v1);
            assert_same(eval(bb, HUGE_VAL, n, k), v1);
            /* continuous at the ends: no snapping to a knot */
            assert_near(eval(bb, 1e-9, n, k), v0, 1e-6);
            assert_near(eval(bb, 1.0 - 1e-9, n, k), v1, 1e-6);
            assert_near(v0, ref_eval(bb, 0.0, n, k), 0);
            assert_near(v1, ref_eval(bb, 1.0, n, k), 4e-14); /* measured 4.44e-15 */
        }
    }
    /* catmull-rom: value 0 gives k[1], value 1 gives k[N-2] */
    random_knots(&r, k, 9);
    assert_near(eval(TA_SPLINE_CATMULL_ROM, -3.0, 9, k), k[1], 0);
    assert_near(eval(TA_SPLINE_CATMULL_ROM, 3.0, 9, k), k[7], 2e-14); /* measured 2.66e-15 */
}

static void test_knot_interpolation(void **state)
{
    struct rng r = { 12345 };
    double k[TA_SPLINE_MAX_KNOTS];
    static const enum ta_spline_basis bs[2] = { TA_SPLINE_CATMULL_ROM, TA_SPLINE_LINEAR };
    size_t n, j;
    int bi;
    (void)state;
    for (bi = 0; bi < 2; bi++) {
        for (n = 4; n <= TA_SPLINE_MAX_KNOTS; n++) {
            size_t nseg = n - 3;
            random_knots(&r, k, n);
            for (j = 0; j <= nseg; j++) {
                double v = (double)j / (double)nseg;
                assert_near(eval(bs[bi], v, n, k), k[j + 1], 1e-12);
            }
        }
    }
}

static void test_basis_matrix(void **state)
{
    double m[16];
    int b, step, j;
    (void)state;
    for (b = 0; b < TA_SPLINE_BASIS_COUNT; b++) {
        step = -1;
        assert_int_equal(ta_spline_basis_matrix((enum ta_spline_basis)b, m, &step), 0);
        assert_int_equal(step, ref_step[b]);
        for (j = 0; j < 16; j++)
            assert_same(m[j], ref_m[b][j / 4][j % 4]);
    }
    assert_int_equal(ta_spline_basis_matrix(TA_SPLINE_BASIS_COUNT, m, &step), TA_ERR_INVAL);
    assert_int_equal(ta_spline_basis_matrix((enum ta_spline_basis)-1, m, &step), TA_ERR_INVAL);
    assert_int_equal(ta_spline_basis_matrix(TA_SPLINE_BEZIER, NULL, &step), TA_ERR_INVAL);
    assert_int_equal(ta_spline_basis_matrix(TA_SPLINE_BEZIER, m, NULL), TA_ERR_INVAL);
}

static void test_basis_independent(void **state)
{
    struct rng r = { 777 };
    double k[TA_SPLINE_MAX_KNOTS];
    int b, rep, s;
    (void)state;
    for (b = 0; b < TA_SPLINE_BASIS_COUNT; b++) {
        enum ta_spline_basis bb = (enum ta_spline_basis)b;
        for (rep = 0; rep < 20; rep++) {
            size_t n = 4 + (size_t)ref_step[b] * (size_t)(rep % 8);
            random_knots(&r, k, n);
            for (s = 0; s < 200; s++) {
                double v = rng_range(&r, -0.1, 1.1);
                /* measured 1.78e-14 */
                assert_near(eval(bb, v, n, k), ref_eval(bb, v, n, k), 1e-13);
            }
            /* segment boundaries */
            for (s = 0; s <= (int)ref_nseg(bb, n); s++) {
                double v = (double)s / (double)ref_nseg(bb, n);
                /* measured 7.11e-15 */
                assert_near(eval(bb, v, n, k), ref_eval(bb, v, n, k), 7e-14);
            }
        }
    }
}

/* The header's operation order, written literally: results must be
 * bit-identical (the emitters reproduce this order). */
static void test_op_order_exact(void **state)
{
    struct rng r = { 4242 };
    double k[TA_SPLINE_MAX_KNOTS];
    int b, rep, s, j;
    (void)state;
    for (b = 0; b < TA_SPLINE_BASIS_COUNT; b++) {
        enum ta_spline_basis bb = (enum ta_spline_basis)b;
        for (rep = 0; rep < 10; rep++) {
            size_t n = 4 + (size_t)ref_step[b] * (size_t)rep, nseg = ref_nseg(bb, n), i;
            random_knots(&r, k, n);
            for (s = 0; s < 100; s++) {
                double value = rng_range(&r, -0.2, 1.2), v, u, sg, t, c[4], want;
                v = value < 0 ? 0 : (value > 1 ? 1 : value);
                u = (double)nseg * v;
                sg = floor(u);
                if (sg > (double)(nseg - 1))
                    sg = (double)(nseg - 1);
                t = u - sg;
                i = (size_t)sg * (size_t)ref_step[b];
                for (j = 0; j < 4; j++)
                    c[j] = ((ref_m[b][j][0] * k[i] + ref_m[b][j][1] * k[i + 1]) +
                            ref_m[b][j][2] * k[i + 2]) +
                           ref_m[b][j][3] * k[i + 3];
                want = ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
                assert_same(eval(bb, value, n, k), want);
            }
        }
    }
}

static void test_bezier_endpoints(void **state)
{
    struct rng r = { 99 };
    double k[TA_SPLINE_MAX_KNOTS];
    size_t n, s;
    (void)state;
    for (n = 4; n <= TA_SPLINE_MAX_KNOTS; n += 3) {
        size_t nseg = (n - 4) / 3 + 1;
        random_knots(&r, k, n);
        assert_near(eval(TA_SPLINE_BEZIER, 0.0, n, k), k[0], 0);
        assert_near(eval(TA_SPLINE_BEZIER, 1.0, n, k), k[n - 1], 7e-14); /* measured 7.11e-15 */
        /* every segment starts at its first and ends at its last control point */
        for (s = 0; s <= nseg; s++) {
            double v = (double)s / (double)nseg;
            assert_near(eval(TA_SPLINE_BEZIER, v, n, k), k[3 * s], 7e-13); /* measured 7.64e-14 */
        }
    }
    {
        /* a single cubic: at t = 1/2, (P0 + 3P1 + 3P2 + P3)/8 */
        static const double c[4] = { 1, 2, 4, 8 };
        assert_near(eval(TA_SPLINE_BEZIER, 0.5, 4, c), (1 + 6 + 12 + 8) / 8.0, 0);
    }
}

static void test_hermite(void **state)
{
    struct rng r = { 31337 };
    double k[TA_SPLINE_MAX_KNOTS];
    const double h = 1e-6;
    size_t n, s;
    (void)state;
    for (n = 4; n <= 12; n += 2) {
        size_t nseg = (n - 4) / 2 + 1;
        random_knots(&r, k, n);
        for (s = 0; s <= nseg; s++) {
            double v = (double)s / (double)nseg, d;
            /* the curve passes through P_s = k[2s] ... */
            assert_near(eval(TA_SPLINE_HERMITE, v, n, k), k[2 * s], 3e-14); /* measured 3.55e-15 */
            /* ... with d/dt = T_s = k[2s+1], i.e. d/dvalue = nseg * T_s */
            if (s == 0)
                d = (eval(TA_SPLINE_HERMITE, v + h, n, k) - eval(TA_SPLINE_HERMITE, v, n, k)) / h;
            else if (s == nseg)
                d = (eval(TA_SPLINE_HERMITE, v, n, k) - eval(TA_SPLINE_HERMITE, v - h, n, k)) / h;
            else
                d = (eval(TA_SPLINE_HERMITE, v + h, n, k) - eval(TA_SPLINE_HERMITE, v - h, n, k)) /
                    (2 * h);
            /* measured: 0.0339 of a 1e-3 * (1 + |T|) * nseg bound (4.26e-4) */
            assert_near(d, (double)nseg * k[2 * s + 1],
                        3e-4 * (1 + fabs(k[2 * s + 1])) * (double)nseg);
        }
    }
    {
        /* P0 = 0, T0 = 0, P1 = 1, T1 = 0 is smoothstep */
        static const double c[4] = { 0, 0, 1, 0 };
        double t;
        for (t = 0; t <= 1; t += 0.125)
            assert_near(eval(TA_SPLINE_HERMITE, t, 4, c), t * t * (3 - 2 * t), 0);
    }
}

static void check_bad_count(enum ta_spline_basis b, size_t n)
{
    struct ta_error err;
    double k[TA_SPLINE_MAX_KNOTS + 8] = { 0 };
    double c[TA_SPLINE_MAX_KNOTS + 8][3];
    double res = 42, cres[3] = { 1, 2, 3 };
    memset(&err, 0, sizeof(err));
    memset(c, 0, sizeof(c));
    assert_int_equal(ta_spline_check(b, n, &err), TA_ERR_INVAL);
    assert_int_equal(err.code, TA_ERR_INVAL);
    assert_true(err.msg[0] != '\0');
    assert_non_null(strstr(err.msg, ref_name[b]));
    assert_int_equal(ta_spline_check(b, n, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_spline_eval(b, 0.5, n, k, &res), TA_ERR_INVAL);
    assert_same(res, 42);
    assert_int_equal(ta_spline_eval_color(b, 0.5, n, (const double (*)[3])c, cres), TA_ERR_INVAL);
    assert_same(cres[0], 1);
    assert_same(cres[1], 2);
    assert_same(cres[2], 3);
}

static void check_good_count(enum ta_spline_basis b, size_t n)
{
    struct ta_error err;
    double k[TA_SPLINE_MAX_KNOTS] = { 0 };
    double res = 42;
    memset(&err, 0, sizeof(err));
    assert_int_equal(ta_spline_check(b, n, &err), 0);
    assert_int_equal(ta_spline_check(b, n, NULL), 0);
    assert_int_equal(ta_spline_eval(b, 0.5, n, k, &res), 0);
    assert_same(res, 0);
}

static void test_knot_count_errors(void **state)
{
    static const size_t small[] = { 0, 1, 2, 3 };
    size_t i, n;
    int b;
    (void)state;
    for (b = 0; b < TA_SPLINE_BASIS_COUNT; b++) {
        enum ta_spline_basis bb = (enum ta_spline_basis)b;
        for (i = 0; i < sizeof(small) / sizeof(small[0]); i++)
            check_bad_count(bb, small[i]);
        check_bad_count(bb, TA_SPLINE_MAX_KNOTS + 1);
        check_bad_count(bb, TA_SPLINE_MAX_KNOTS + 3);
        check_bad_count(bb, (size_t)-1);
        check_good_count(bb, 4);
    }
    for (n = 4; n <= TA_SPLINE_MAX_KNOTS; n++) {
        check_good_count(TA_SPLINE_CATMULL_ROM, n);
        check_good_count(TA_SPLINE_LINEAR, n);
        check_good_count(TA_SPLINE_BSPLINE, n);
        if (n % 2 == 0)
            check_good_count(TA_SPLINE_HERMITE, n);
        else
            check_bad_count(TA_SPLINE_HERMITE, n);
        if ((n - 4) % 3 == 0)
            check_good_count(TA_SPLINE_BEZIER, n);
        else
            check_bad_count(TA_SPLINE_BEZIER, n);
    }
    check_bad_count(TA_SPLINE_HERMITE, 5);
    check_bad_count(TA_SPLINE_BEZIER, 5);
    check_bad_count(TA_SPLINE_BEZIER, 6);
    check_good_count(TA_SPLINE_BEZIER, 79);
    check_bad_count(TA_SPLINE_BEZIER, 82);
    check_good_count(TA_SPLINE_HERMITE, 80);
    check_bad_count(TA_SPLINE_HERMITE, 82);
    {
        struct ta_error err;
        memset(&err, 0, sizeof(err));
        assert_int_equal(ta_spline_check(TA_SPLINE_BASIS_COUNT, 4, &err), TA_ERR_INVAL);
        assert_true(err.msg[0] != '\0');
        assert_int_equal(ta_spline_check((enum ta_spline_basis)-1, 4, NULL), TA_ERR_INVAL);
    }
}

static void test_invalid_args(void **state)
{
    static const double k[4] = { 0, 1, 2, 3 };
    static const double c[4][3] = { { 0, 0, 0 }, { 1, 1, 1 }, { 2, 2, 2 }, { 3, 3, 3 } };
    double res = 42, cres[3] = { 7, 7, 7 };
    enum ta_spline_basis out = TA_SPLINE_HERMITE;
    (void)state;
    assert_int_equal(ta_spline_eval(TA_SPLINE_CATMULL_ROM, 0.5, 4, NULL, &res), TA_ERR_INVAL);
    assert_int_equal(ta_spline_eval(TA_SPLINE_CATMULL_ROM, 0.5, 4, k, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_spline_eval(TA_SPLINE_CATMULL_ROM, NAN, 4, k, &res), TA_ERR_INVAL);
    assert_int_equal(ta_spline_eval(TA_SPLINE_BASIS_COUNT, 0.5, 4, k, &res), TA_ERR_INVAL);
    assert_int_equal(ta_spline_eval((enum ta_spline_basis)-1, 0.5, 4, k, &res), TA_ERR_INVAL);
    assert_same(res, 42);

    assert_int_equal(ta_spline_eval_color(TA_SPLINE_LINEAR, 0.5, 4, NULL, cres), TA_ERR_INVAL);
    assert_int_equal(ta_spline_eval_color(TA_SPLINE_LINEAR, 0.5, 4, c, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_spline_eval_color(TA_SPLINE_LINEAR, NAN, 4, c, cres), TA_ERR_INVAL);
    assert_int_equal(ta_spline_eval_color(TA_SPLINE_BASIS_COUNT, 0.5, 4, c, cres), TA_ERR_INVAL);
    assert_same(cres[0], 7);
    assert_same(cres[1], 7);
    assert_same(cres[2], 7);

    assert_int_equal(ta_palette_eval(TA_PALETTE_LINEAR, 0.5, 4, NULL, cres), TA_ERR_INVAL);
    assert_int_equal(ta_palette_eval(TA_PALETTE_LINEAR, 0.5, 4, c, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_palette_eval(TA_PALETTE_LINEAR, NAN, 4, c, cres), TA_ERR_INVAL);
    assert_int_equal(ta_palette_eval(TA_PALETTE_LINEAR, NAN, 1, c, cres), TA_ERR_INVAL);
    assert_int_equal(ta_palette_eval(TA_PALETTE_LINEAR, 0.5, 0, c, cres), TA_ERR_INVAL);
    assert_int_equal(ta_palette_eval(TA_PALETTE_CATMULL_ROM, 0.5, TA_PALETTE_MAX + 1, c, cres),
                     TA_ERR_INVAL);
    assert_int_equal(ta_palette_eval((enum ta_palette_interp)2, 0.5, 4, c, cres), TA_ERR_INVAL);
    assert_int_equal(ta_palette_eval((enum ta_palette_interp)-1, 0.5, 4, c, cres), TA_ERR_INVAL);
    assert_same(cres[0], 7);
    assert_same(cres[1], 7);
    assert_same(cres[2], 7);

    assert_int_equal(ta_spline_basis_from_name(NULL, &out), TA_ERR_INVAL);
    assert_int_equal(ta_spline_basis_from_name("linear", NULL), TA_ERR_INVAL);
    assert_int_equal(out, TA_SPLINE_HERMITE);
}

static void test_color_per_channel(void **state)
{
    struct rng r = { 2024 };
    double c[TA_SPLINE_MAX_KNOTS][3], ch[3][TA_SPLINE_MAX_KNOTS];
    int b, rep, s, j;
    size_t i;
    (void)state;
    for (b = 0; b < TA_SPLINE_BASIS_COUNT; b++) {
        enum ta_spline_basis bb = (enum ta_spline_basis)b;
        for (rep = 0; rep < 10; rep++) {
            size_t n = 4 + (size_t)ref_step[b] * (size_t)rep;
            for (i = 0; i < n; i++)
                for (j = 0; j < 3; j++)
                    ch[j][i] = c[i][j] = rng_range(&r, -1, 2);
            for (s = 0; s < 50; s++) {
                double v = rng_range(&r, -0.1, 1.1), res[3];
                assert_int_equal(ta_spline_eval_color(bb, v, n, (const double (*)[3])c, res), 0);
                for (j = 0; j < 3; j++) {
                    assert_same(res[j], eval(bb, v, n, ch[j]));
                    /* measured 2.28e-15 */
                    assert_near(res[j], ref_eval_stride(bb, v, n, &c[0][j], 3), 2e-14);
                }
            }
        }
    }
}

static void random_colors(struct rng *r, double (*c)[3], size_t n)
{
    size_t i;
    int j;
    for (i = 0; i < n; i++)
        for (j = 0; j < 3; j++)
            c[i][j] = rng_unit(r);
}

static void test_palette_knots(void **state)
{
    struct rng r = { 55 };
    double c[TA_PALETTE_MAX][3], res[3];
    size_t n, i;
    int interp, j;
    (void)state;
    for (interp = 0; interp < 2; interp++) {
        enum ta_palette_interp pi = (enum ta_palette_interp)interp;
        for (n = 2; n <= TA_PALETTE_MAX; n++) {
            random_colors(&r, c, n);
            assert_int_equal(ta_palette_eval(pi, 0.0, n, (const double (*)[3])c, res), 0);
            for (j = 0; j < 3; j++)
                assert_same(res[j], c[0][j]);
            assert_int_equal(ta_palette_eval(pi, 1.0, n, (const double (*)[3])c, res), 0);
            for (j = 0; j < 3; j++)
                assert_near(res[j], c[n - 1][j], 4e-15); /* measured 4.44e-16 */
            for (i = 0; i < n; i++) {
                double v = (double)i / (double)(n - 1);
                assert_int_equal(ta_palette_eval(pi, v, n, (const double (*)[3])c, res), 0);
                for (j = 0; j < 3; j++)
                    assert_near(res[j], c[i][j], 3e-14); /* measured 3.22e-15 */
            }
            /* outside [0,1]: the end colours */
            assert_int_equal(ta_palette_eval(pi, -0.5, n, (const double (*)[3])c, res), 0);
            for (j = 0; j < 3; j++)
                assert_same(res[j], c[0][j]);
            assert_int_equal(ta_palette_eval(pi, 2.0, n, (const double (*)[3])c, res), 0);
            for (j = 0; j < 3; j++)
                assert_near(res[j], c[n - 1][j], 4e-15); /* measured 4.44e-16 */
        }
    }
}

static void test_palette_is_spline(void **state)
{
    struct rng r = { 808 };
    double c[TA_PALETTE_MAX][3], k[TA_PALETTE_MAX + 2][3], res[3], want[3];
    size_t n, i;
    int interp, s, j;
    (void)state;
    for (interp = 0; interp < 2; interp++) {
        enum ta_spline_basis b = interp == 0 ? TA_SPLINE_CATMULL_ROM : TA_SPLINE_LINEAR;
        for (n = 2; n <= TA_PALETTE_MAX; n += 7) {
            random_colors(&r, c, n);
            memcpy(k[0], c[0], sizeof(k[0]));
            for (i = 0; i < n; i++)
                memcpy(k[i + 1], c[i], sizeof(k[0]));
            memcpy(k[n + 1], c[n - 1], sizeof(k[0]));
            for (s = 0; s < 50; s++) {
                double v = rng_range(&r, -0.1, 1.1);
                assert_int_equal(ta_palette_eval((enum ta_palette_interp)interp, v, n,
                                                 (const double (*)[3])c, res),
                                 0);
                assert_int_equal(ta_spline_eval_color(b, v, n + 2, (const double (*)[3])k, want), 0);
                for (j = 0; j < 3; j++)
                    assert_same(res[j], want[j]);
            }
        }
    }
}

static void test_palette_single(void **state)
{
    static const double c[1][3] = { { 0.25, 0.5, 0.75 } };
    static const double vs[] = { -1, 0, 0.3, 0.5, 1, 2 };
    double res[3];
    size_t i;
    int interp;
    (void)state;
    for (interp = 0; interp < 2; interp++) {
        for (i = 0; i < sizeof(vs) / sizeof(vs[0]); i++) {
            res[0] = res[1] = res[2] = -1;
            assert_int_equal(ta_palette_eval((enum ta_palette_interp)interp, vs[i], 1, c, res), 0);
            assert_same(res[0], 0.25);
            assert_same(res[1], 0.5);
            assert_same(res[2], 0.75);
        }
    }
}

static void test_palette_linear_midpoints(void **state)
{
    struct rng r = { 1 };
    double c[TA_PALETTE_MAX][3], res[3];
    size_t n, i;
    int j;
    (void)state;
    for (n = 2; n <= TA_PALETTE_MAX; n++) {
        random_colors(&r, c, n);
        for (i = 0; i + 1 < n; i++) {
            double v = ((double)i + 0.5) / (double)(n - 1);
            assert_int_equal(ta_palette_eval(TA_PALETTE_LINEAR, v, n, (const double (*)[3])c, res), 0);
            for (j = 0; j < 3; j++)
                assert_near(res[j], (c[i][j] + c[i + 1][j]) / 2, 3e-14); /* measured 3.16e-15 */
        }
    }
    {
        /* catmull-rom overshoots (not clamped): 0, 0, 1, 1 around a step */
        static const double s[4][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 1, 1, 1 }, { 1, 1, 1 } };
        assert_int_equal(ta_palette_eval(TA_PALETTE_CATMULL_ROM, 1.0 / 6.0, 4, s, res), 0);
        assert_true(res[0] < 0);
    }
}

static void test_basis_names(void **state)
{
    static const char *const unknown[] = { "", "b-spline", "Catmull-Rom", "catmull", "power",
                                           "linear ", "BEZIER" };
    enum ta_spline_basis out;
    size_t i;
    int b;
    (void)state;
    for (b = 0; b < TA_SPLINE_BASIS_COUNT; b++) {
        const char *name = ta_spline_basis_name((enum ta_spline_basis)b);
        assert_non_null(name);
        assert_string_equal(name, ref_name[b]);
        out = TA_SPLINE_BASIS_COUNT;
        assert_int_equal(ta_spline_basis_from_name(name, &out), 0);
        assert_int_equal(out, b);
    }
    assert_null(ta_spline_basis_name(TA_SPLINE_BASIS_COUNT));
    assert_null(ta_spline_basis_name((enum ta_spline_basis)-1));
    for (i = 0; i < sizeof(unknown) / sizeof(unknown[0]); i++) {
        out = TA_SPLINE_LINEAR;
        assert_int_equal(ta_spline_basis_from_name(unknown[i], &out), TA_ERR_NOTFOUND);
        assert_int_equal(out, TA_SPLINE_LINEAR);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rsl_example),
        cmocka_unit_test(test_clamping),
        cmocka_unit_test(test_knot_interpolation),
        cmocka_unit_test(test_basis_matrix),
        cmocka_unit_test(test_basis_independent),
        cmocka_unit_test(test_op_order_exact),
        cmocka_unit_test(test_bezier_endpoints),
        cmocka_unit_test(test_hermite),
        cmocka_unit_test(test_knot_count_errors),
        cmocka_unit_test(test_invalid_args),
        cmocka_unit_test(test_color_per_channel),
        cmocka_unit_test(test_palette_knots),
        cmocka_unit_test(test_palette_is_spline),
        cmocka_unit_test(test_palette_single),
        cmocka_unit_test(test_palette_linear_midpoints),
        cmocka_unit_test(test_basis_names),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
