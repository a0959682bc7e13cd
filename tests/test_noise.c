/*
 * test_noise.c: the reference gradient noise and the fractal sums (noise.h).
 *
 * Checks the lattice hash (table and shading-language arithmetic), the
 * proven range bound (a certified numerical maximisation of the adversarial
 * bound over the cell), the lattice zeros, continuity, determinism and
 * batch/scalar identity, float/double agreement, periodicity and seeds,
 * statistics, non-finite input, the fractal sums, the vector noise, the
 * gradient sets and an independent reference model.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "texanim/noise.h"
#include "noise_int.h"
#include "noise_perm.h"
#include "test_common.h"

/* lo <= v <= hi (false for NaN), printing on failure. */
#define assert_between(v, lo, hi)                                                            \
    do {                                                                                     \
        double v_ = (v), lo_ = (lo), hi_ = (hi);                                             \
        if (!(v_ >= lo_ && v_ <= hi_)) {                                                     \
            print_error("%s = %.17g not in [%.17g, %.17g]\n", #v, v_, lo_, hi_);             \
            fail();                                                                          \
        }                                                                                    \
    } while (0)

/* Bit-identical doubles, printing both on failure. */
#define assert_bits(a, b)                                                                    \
    do {                                                                                     \
        double a_ = (a), b_ = (b);                                                           \
        if (memcmp(&a_, &b_, sizeof a_) != 0) {                                              \
            print_error("%s = %.17g and %s = %.17g are not bit-identical\n", #a, a_, #b,     \
                        b_);                                                                 \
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

/* An integer in lo..hi. */
static long rng_int(struct rng *r, long lo, long hi)
{
    long v = lo + (long)(rng_unit(r) * (double)(hi - lo + 1));
    return v > hi ? hi : v;
}

/* A multiple of 1/64 in [-10, 10]: exact under shifts by integers < 2^40. */
static double rng_dyadic(struct rng *r)
{
    return (double)rng_int(r, -640, 640) / 64.0;
}

/* ---- the test's own copies of the definitions ---- */

static int perm_int(int v)
{
    int64_t r = v % 289;
    return (int)(((34 * r + 10) * r) % 289);
}

static double fade_d(double t)
{
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

/* fade'(t) = 30 t^2 (1-t)^2, increasing on [0, 1/2], at most 1.875. */
static double dfade_d(double t)
{
    return 30.0 * t * t * (1.0 - t) * (1.0 - t);
}

/* Perlin's improved-noise gradients (Perlin 2002, grad()), by h & 15. */
static const int ref_grad3[16][3] = {
    { 1, 1, 0 },  { -1, 1, 0 }, { 1, -1, 0 }, { -1, -1, 0 }, { 1, 0, 1 },  { -1, 0, 1 },
    { 1, 0, -1 }, { -1, 0, -1 }, { 0, 1, 1 }, { 0, -1, 1 },  { 0, 1, -1 }, { 0, -1, -1 },
    { 1, 1, 0 },  { 0, -1, 1 }, { -1, 1, 0 }, { 0, -1, -1 },
};

/* The documented 4-D gradient g (0..31): zero on axis g >> 3; on the other
 * three axes, in increasing order, the signs of bits 0, 1, 2 (set = -1). */
static void ref_grad4(int g, int out[4])
{
    int zero = g >> 3, axis, bit = 0;
    for (axis = 0; axis < 4; axis++) {
        if (axis == zero) {
            out[axis] = 0;
        } else {
            out[axis] = (g >> bit) & 1 ? -1 : 1;
            bit++;
        }
    }
}

/* ---- 1. the permutation table ---- */

static void test_perm_table(void **state)
{
    int seen[289];
    int v;
    (void)state;
    assert_int_equal(sizeof ta_perm578 / sizeof ta_perm578[0], 578);
    for (v = 0; v < 578; v++) {
        uint64_t r = (uint64_t)(v % 289);
        uint64_t e = ((34 * r + 10) * r) % 289;
        if ((uint64_t)ta_perm578[v] != e) {
            print_error("ta_perm578[%d] = %u, expected %u\n", v, (unsigned)ta_perm578[v],
                        (unsigned)e);
            fail();
        }
    }
    memset(seen, 0, sizeof seen);
    for (v = 0; v < 289; v++) {
        assert_true(ta_perm578[v] < 289);
        if (seen[ta_perm578[v]]) {
            print_error("perm is not injective: value %u repeated at %d\n",
                        (unsigned)ta_perm578[v], v);
            fail();
        }
        seen[ta_perm578[v]] = 1;
    }
    for (v = 0; v < 289; v++)
        assert_true(seen[v]);
}

/* The constant-expression forms of noise_perm.h, from which the scalar
 * noise builds its combined hash-and-gradient table: every element of the
 * list, perm and the packed gradient components against the tables. */
static void test_perm_macros(void **state)
{
#define TA_TEST_PV(v) (v),
    static const int vs[578] = { TA_PERM578_LIST(TA_TEST_PV) };
#undef TA_TEST_PV
    int v, h;
    (void)state;
    for (v = 0; v < 578; v++) {
        assert_int_equal(vs[v], v);
        assert_int_equal(TA_PERM(v), ta_perm578[v]);
    }
    for (h = 0; h < 32; h++) {
        assert_int_equal(TA_GRAD3_X(h), ref_grad3[h & 15][0]);
        assert_int_equal(TA_GRAD3_Y(h), ref_grad3[h & 15][1]);
        assert_int_equal(TA_GRAD3_Z(h), ref_grad3[h & 15][2]);
    }
}

/* The one-point calls (their own split, the unreduced seed) against the
 * batched reference on cells far apart, signed zeros, the 2^31 and 2^62
 * boundaries, non-finite input and extreme seeds. */
static void test_scalar_matches_batch(void **state)
{
    static const double vals[] = {
        0.0, -0.0, 0.25, -0.25, 1e-300, -1e-300, 0.999999999999, -1e-17, 288.5, 289.0, -289.0,
        12345.678, -98765.4321, 2147482999.5, 2147483000.5, -2147483000.5, 2147483648.0,
        -2147483649.25, 4503599627370495.5, -4503599627370497.0, 4611686018427387904.0,
        -4611686018427387904.0, 4611686018427387903.0 * 0.999, 1e19, -1e19, 1e300, -1e300,
        INFINITY, -INFINITY, NAN,
    };
    static const int seeds[] = { 0, 1, -1, 288, 289, -289, 12345, INT_MAX, INT_MIN };
    const size_t nv = sizeof vals / sizeof vals[0];
    size_t i, j, k, s;
    (void)state;
    for (s = 0; s < sizeof seeds / sizeof seeds[0]; s++) {
        for (i = 0; i < nv; i++) {
            for (j = 0; j < nv; j++) {
                for (k = 0; k < nv; k += 3) {
                    double x = vals[i] + 0.37, y = vals[j] - 0.61, z = vals[k] * 0.5;
                    float xf = (float)x, yf = (float)y, zf = (float)z;
                    double bd, sd = ta_snoise3(x, y, z, seeds[s]);
                    float bf, sf = ta_snoise3f(xf, yf, zf, seeds[s]);
                    double nd = ta_noise3(x, y, z, seeds[s]);
                    float nf = ta_noise3f(xf, yf, zf, seeds[s]);
                    ta_snoise3_batch(1, &x, &y, &z, seeds[s], &bd);
                    ta_snoise3f_batch(1, &xf, &yf, &zf, seeds[s], &bf);
                    if (memcmp(&sd, &bd, sizeof sd) != 0 || memcmp(&sf, &bf, sizeof sf) != 0) {
                        print_error("snoise3(%.17g, %.17g, %.17g, %d) = %.17g / %.9g, batch "
                                    "%.17g / %.9g\n", x, y, z, seeds[s], sd, (double)sf, bd,
                                    (double)bf);
                        fail();
                    }
                    bd = 0.5 + 0.5 * bd;
                    bf = 0.5f + 0.5f * bf;
                    assert_memory_equal(&nd, &bd, sizeof nd);
                    assert_memory_equal(&nf, &bf, sizeof nf);
                }
            }
        }
    }
}

/* ---- 2. the hash in shading-language arithmetic ---- */

/* ((34 v + 10) v) mod 289 as x - 289 floor(x / 289) (or x * (1/289)). */
static float sl_perm_f(int v, int recip)
{
    volatile float fv = (float)v;
    volatile float a = 34.0f * fv;
    volatile float b = a + 10.0f;
    volatile float t = b * fv;
    volatile float q = recip ? t * (1.0f / 289.0f) : t / 289.0f;
    volatile float fl = floorf(q);
    volatile float m = 289.0f * fl;
    volatile float r = t - m;
    return r;
}

static double sl_perm_d(int v, int recip)
{
    volatile double dv = (double)v;
    volatile double a = 34.0 * dv;
    volatile double b = a + 10.0;
    volatile double t = b * dv;
    volatile double q = recip ? t * (1.0 / 289.0) : t / 289.0;
    volatile double fl = floor(q);
    volatile double m = 289.0 * fl;
    volatile double r = t - m;
    return r;
}

/* h - k floor(h / k) in float and double. */
static float sl_mod_f(int h, float k)
{
    volatile float fh = (float)h;
    volatile float q = fh / k;
    volatile float fl = floorf(q);
    volatile float m = k * fl;
    volatile float r = fh - m;
    return r;
}

static double sl_mod_d(int h, double k)
{
    volatile double dh = (double)h;
    volatile double q = dh / k;
    volatile double fl = floor(q);
    volatile double m = k * fl;
    volatile double r = dh - m;
    return r;
}

static void test_hash_exact_arith(void **state)
{
    int v, h, recip;
    (void)state;
    for (v = 0; v < 578; v++) {
        int e = perm_int(v);
        for (recip = 0; recip < 2; recip++) {
            float rf = sl_perm_f(v, recip);
            double rd = sl_perm_d(v, recip);
            if (!(rf == (float)e)) {
                print_error("float perm(%d) (%s) = %.9g, expected %d\n", v,
                            recip ? "t*(1/289)" : "t/289", (double)rf, e);
                fail();
            }
            if (!(rd == (double)e)) {
                print_error("double perm(%d) (%s) = %.17g, expected %d\n", v,
                            recip ? "t*(1/289)" : "t/289", rd, e);
                fail();
            }
        }
    }
    for (h = 0; h < 289; h++) {
        float m16f = sl_mod_f(h, 16.0f), m32f = sl_mod_f(h, 32.0f);
        double m16d = sl_mod_d(h, 16.0), m32d = sl_mod_d(h, 32.0);
        if (!(m16f == (float)(h & 15) && m32f == (float)(h & 31))) {
            print_error("float mod: h = %d: mod 16 = %.9g, mod 32 = %.9g\n", h, (double)m16f,
                        (double)m32f);
            fail();
        }
        if (!(m16d == (double)(h & 15) && m32d == (double)(h & 31))) {
            print_error("double mod: h = %d: mod 16 = %.17g, mod 32 = %.17g\n", h, m16d, m32d);
            fail();
        }
    }
}

/* ---- 3. ranges ---- */

static void test_range(void **state)
{
    struct rng r = { 0x9E3779B97F4A7C15ULL };
    struct ta_fractal_params pd, p2;
    double ad, a2, lo3 = 1, hi3 = 0, lo4 = 1, hi4 = 0;
    long i;
    (void)state;
    ta_fractal_params_default(&pd);
    p2.octaves = 5.5;
    p2.lacunarity = 1.9;
    p2.gain = 0.7;
    p2.seed = -12;
    ad = ta_fractal_amplitude(&pd);
    a2 = ta_fractal_amplitude(&p2);
    assert_true(ad > 0 && a2 > 0);
    for (i = 0; i < (long)test_count(2000000, 100000); i++) {
        double x = rng_range(&r, -300, 300), y = rng_range(&r, -300, 300);
        double z = rng_range(&r, -300, 300), w = rng_range(&r, -300, 300);
        int seed = (int)(i % 1000) - 500;
        double n3 = ta_noise3(x, y, z, seed);
        double n4 = ta_noise4(x, y, z, w, seed, (int)(i % 5) * 60);
        double s3 = ta_snoise3(x, y, z, seed);
        /* fBm and turbulence on alternate points (1e6 each), two parameter sets. */
        const struct ta_fractal_params *p = (i & 2) ? &p2 : &pd;
        double a = (i & 2) ? a2 : ad;
        assert_between(n3, 0, 1);
        assert_between(n4, 0, 1);
        assert_between(s3, -1, 1);
        if (i & 1)
            assert_between(ta_turbulence3(x, y, z, p), 0, a);
        else
            assert_between(ta_fbm3(x, y, z, p), -a, a);
        lo3 = fmin(lo3, n3);
        hi3 = fmax(hi3, n3);
        lo4 = fmin(lo4, n4);
        hi4 = fmax(hi4, n4);
    }
    printf("    range over %ld points: noise3 %.4f..%.4f, noise4 %.4f..%.4f\n", i, lo3, hi3, lo4,
           hi4);
}

/* ---- 4. the proven bound ---- */

/* The adversarial bound at p in the unit cell: sum over the 2^dim corners
 * of the fade weight times the sum of the (dim-1) largest |d| components
 * (the gradients have dim-1 components +-1 and one 0). */
static double bmax_at(int dim, const double *p)
{
    double f[4], s = 0;
    int a, c;
    for (a = 0; a < dim; a++)
        f[a] = fade_d(p[a]);
    for (c = 0; c < (1 << dim); c++) {
        double w = 1, sum = 0, mn = 2;
        for (a = 0; a < dim; a++) {
            int b = (c >> a) & 1;
            double d = b ? 1 - p[a] : p[a];
            w *= b ? f[a] : 1 - f[a];
            sum += d;
            mn = d < mn ? d : mn;
        }
        s += w * (sum - mn);
    }
    return s;
}

/* Certifies bmax < target on the box [lo, hi] (inside [0, 1/2]^dim): with
 * c the centre, |bmax(p) - bmax(c)| <= sum_i |p_i - c_i| (1 + max fade' on
 * the box's axis i), since along axis i the weights move by fade' times a
 * difference of two-largest sums of at most 1 and each sum moves by at most
 * |dp_i| with weights summing to 1. Subdivides up to `depth` times. */
static int bound_box(int dim, const double *lo, const double *hi, double target, int depth,
                     double *upper, long *boxes)
{
    double c[4], m = 0, f;
    int a, k, ok = 1;
    for (a = 0; a < dim; a++) {
        c[a] = 0.5 * (lo[a] + hi[a]);
        m += 0.5 * (hi[a] - lo[a]) * (1 + dfade_d(hi[a]));
    }
    f = bmax_at(dim, c) + m;
    ++*boxes;
    if (f < target || depth == 0) {
        *upper = fmax(*upper, f);
        return f < target;
    }
    for (k = 0; k < (1 << dim); k++) {
        double l2[4], h2[4];
        for (a = 0; a < dim; a++) {
            l2[a] = (k >> a) & 1 ? c[a] : lo[a];
            h2[a] = (k >> a) & 1 ? hi[a] : c[a];
        }
        ok &= bound_box(dim, l2, h2, target, depth - 1, upper, boxes);
    }
    return ok;
}

struct bound_result {
    double grid_max;  /* max of bmax over the grid */
    double uniform;   /* grid max + the uniform margin L h sqrt(dim) / 2 */
    double certified; /* an upper bound of bmax over the whole cell */
    long refined;     /* grid boxes that needed subdivision */
    long boxes;       /* sub-boxes evaluated */
    int ok;
};

/* Grid 0 <= p_0 <= ... <= p_{dim-1} <= 1/2 with spacing h = 1/(2N) (enough
 * by the symmetries u -> 1-u per axis and the axis permutations). Every
 * point of that region lies in the box of half-width h/2 (clipped to
 * [0,1/2]) around its nearest grid point, which is itself in the region;
 * each box is certified with its local Lipschitz margin, subdivided where
 * that margin is not enough.
 * The uniform margin (per-axis slope 1.875 + 1 everywhere) is too coarse at
 * these spacings: 3-D 1.03635 + 0.00539 = 1.04174 > 1/0.96, 4-D 1.5366 +
 * 0.0359 = 1.5725 > 1/0.64. Using fade' on the box instead of its maximum
 * certifies the 3-D grid as it is; in 4-D a few thousand boxes near the
 * maximum are subdivided. */
static struct bound_result bound_grid(int dim, int N, double target)
{
    struct bound_result res = { 0, 0, 0, 0, 0, 1 };
    double h = 0.5 / N, *F, *M;
    int i[4] = { 0, 0, 0, 0 }, a;
    F = malloc(sizeof(double) * (size_t)(N + 1));
    M = malloc(sizeof(double) * (size_t)(N + 1));
    assert_non_null(F);
    assert_non_null(M);
    for (a = 0; a <= N; a++) {
        F[a] = fade_d(a * h);
        M[a] = 0.5 * h * (1 + dfade_d(fmin(0.5, (a + 0.5) * h)));
    }
    for (i[0] = 0; i[0] <= N; i[0]++)
        for (i[1] = i[0]; i[1] <= N; i[1]++)
            for (i[2] = i[1]; i[2] <= N; i[2]++)
                for (i[3] = dim > 3 ? i[2] : 0; i[3] <= (dim > 3 ? N : 0); i[3]++) {
                    double s = 0, m = 0, wa[4][2], da[4][2];
                    int c;
                    for (a = 0; a < dim; a++) {
                        wa[a][0] = 1 - F[i[a]];
                        wa[a][1] = F[i[a]];
                        da[a][0] = i[a] * h;
                        da[a][1] = 1 - i[a] * h;
                    }
                    for (c = 0; c < (1 << dim); c++) {
                        double wt = 1, sum = 0, mn = 2;
                        for (a = 0; a < dim; a++) {
                            double d = da[a][(c >> a) & 1];
                            wt *= wa[a][(c >> a) & 1];
                            sum += d;
                            mn = d < mn ? d : mn;
                        }
                        s += wt * (sum - mn);
                    }
                    for (a = 0; a < dim; a++)
                        m += M[i[a]];
                    res.grid_max = fmax(res.grid_max, s);
                    if (s + m < target) {
                        res.certified = fmax(res.certified, s + m);
                    } else {
                        double lo[4], hi[4];
                        for (a = 0; a < dim; a++) {
                            lo[a] = fmax(0, (i[a] - 0.5) * h);
                            hi[a] = fmin(0.5, (i[a] + 0.5) * h);
                        }
                        res.refined++;
                        res.ok &= bound_box(dim, lo, hi, target, 6, &res.certified, &res.boxes);
                    }
                }
    res.uniform = res.grid_max + sqrt((double)dim) * (1.875 + 1) * h * sqrt((double)dim) / 2;
    free(F);
    free(M);
    return res;
}

static void test_bound(void **state)
{
    const double target3 = 1 / TA_SNOISE3_SCALE - 1e-9, target4 = 1 / TA_SNOISE4_SCALE - 1e-9;
    const double centre[4] = { 0.5, 0.5, 0.5, 0.5 }, corner[4] = { 0, 0, 0, 0 };
    struct rng r = { 0x243F6A8885A308D3ULL };
    struct bound_result b3, b4;
    double obs3 = 0, obs4 = 0;
    long i;
    (void)state;
    /* The checker itself: 1 at the centre (weights 1/2^dim, top sums
     * (dim-1)/2), 0 at a corner, and symmetric. */
    assert_near(bmax_at(3, centre), 1.0, 0);
    assert_near(bmax_at(4, centre), 1.5, 0);
    assert_near(bmax_at(3, corner), 0.0, 0);
    {
        /* A reflection plus a permutation, and a permutation. */
        const double p[3] = { 0.13, 0.71, 0.42 }, q[3] = { 1 - 0.42, 0.13, 1 - 0.71 };
        const double pq[3] = { 0.71, 0.42, 0.13 };
        assert_near(bmax_at(3, p), bmax_at(3, q), 0);
        assert_near(bmax_at(3, p), bmax_at(3, pq), 1e-15); /* measured 1.11e-16 */
    }

    b3 = bound_grid(3, 400, target3);
    printf("    3-D: grid max %.6f (h = 1/800); with the uniform margin %.6f; certified bound "
           "%.6f < 1/0.96 = %.6f (%ld boxes refined, %ld sub-boxes)\n",
           b3.grid_max, b3.uniform, b3.certified, 1 / TA_SNOISE3_SCALE, b3.refined, b3.boxes);
    assert_true(b3.ok);
    assert_between(b3.grid_max, 1.0, b3.certified);
    assert_true(b3.certified < target3);

    b4 = bound_grid(4, 80, target4);
    printf("    4-D: grid max %.6f (h = 1/160); with the uniform margin %.6f; certified bound "
           "%.6f < 1/0.64 = %.6f (%ld boxes refined, %ld sub-boxes)\n",
           b4.grid_max, b4.uniform, b4.certified, 1 / TA_SNOISE4_SCALE, b4.refined, b4.boxes);
    assert_true(b4.ok);
    assert_between(b4.grid_max, 1.5, b4.certified);
    assert_true(b4.certified < target4);

    /* The library's unscaled sums stay within the certified bound. */
    for (i = 0; i < (long)test_count(200000, 20000); i++) {
        double x = rng_range(&r, -300, 300), y = rng_range(&r, -300, 300);
        double z = rng_range(&r, -300, 300), w = rng_range(&r, -300, 300);
        double n3 = fabs(ta_snoise3(x, y, z, (int)i)) / TA_SNOISE3_SCALE;
        double n4 = fabs(ta_snoise4(x, y, z, w, (int)i, 0)) / TA_SNOISE4_SCALE;
        assert_between(n3, 0, b3.certified);
        assert_between(n4, 0, b4.certified);
        obs3 = fmax(obs3, n3);
        obs4 = fmax(obs4, n4);
    }
    printf("    observed max |n| over 2e5 points: 3-D %.4f, 4-D %.4f\n", obs3, obs4);
}

/* ---- 5. lattice points ---- */

static void test_lattice(void **state)
{
    static const double special[] = { 0,        1,           -1,           288,
                                      289,      -289,        1e6,          -1e6,
                                      2147482999, 2147483000, 2147483647, -2147483000,
                                      -2147483648.0, 4294967296.0, 1e15, -1e15,
                                      9007199254740992.0 };
    static const int seeds[] = { 0, 1, -1, 288, 289, 123456, INT_MAX, INT_MIN };
    const size_t ns = sizeof special / sizeof special[0];
    struct rng r = { 42 };
    size_t a, b, c, k;
    long i;
    (void)state;
    for (k = 0; k < sizeof seeds / sizeof seeds[0]; k++) {
        int seed = seeds[k];
        for (a = 0; a < ns; a++)
            for (b = 0; b < ns; b++) {
                c = (a + 3 * b) % ns;
                assert_true(ta_noise3(special[a], special[b], special[c], seed) == 0.5);
                assert_true(ta_snoise3(special[a], special[b], special[c], seed) == 0);
                assert_true(ta_noise4(special[a], special[b], special[c], special[(a + b) % ns],
                                      seed, (int)(a % 4) * 5) == 0.5);
            }
        for (i = 0; i < 20000; i++) {
            double x = (double)rng_int(&r, -1000000, 1000000);
            double y = (double)rng_int(&r, -1000000, 1000000);
            double z = (double)rng_int(&r, -1000000, 1000000);
            double w = (double)rng_int(&r, -1000000, 1000000);
            assert_true(ta_noise3(x, y, z, seed) == 0.5);
            assert_true(ta_noise3f((float)x, (float)y, (float)z, seed) == 0.5f);
            assert_true(ta_noise4(x, y, z, w, seed, (int)(i % 290)) == 0.5);
            assert_true(ta_noise4f((float)x, (float)y, (float)z, (float)w, seed, 0) == 0.5f);
        }
    }
}

/* ---- 6. continuity ---- */

/* |d noise / d axis| <= 0.5 * scale * (max fade' * max |f1 - f0| + 1):
 * each corner term g.d has |g.d| <= dim-1, so two opposite corners differ
 * by at most 2 (dim-1); the weights sum to 1 and |dg.d/du| <= 1. */
static double slope3(void)
{
    return 0.5 * TA_SNOISE3_SCALE * (1.875 * 4 + 1);
}

static double slope4(void)
{
    return 0.5 * TA_SNOISE4_SCALE * (1.875 * 6 + 1);
}

static void test_continuity(void **state)
{
    const double step = 1e-7;
    struct rng r = { 7 };
    double worst3 = 0, worst4 = 0;
    long i;
    int a;
    (void)state;
    for (i = 0; i < 100000; i++) {
        double p[4], q[4], v3, v4;
        int seed = (int)(i % 577) - 288;
        for (a = 0; a < 4; a++)
            p[a] = rng_range(&r, -300, 300);
        if (i % 10 == 0) /* straddle a cell boundary on one axis */
            p[i % 4] = floor(p[i % 4]) - 0.5 * step;
        v3 = ta_noise3(p[0], p[1], p[2], seed);
        v4 = ta_noise4(p[0], p[1], p[2], p[3], seed, 0);
        for (a = 0; a < 4; a++) {
            double dq, lim3, lim4;
            memcpy(q, p, sizeof q);
            q[a] = p[a] + step;
            dq = q[a] - p[a];
            lim3 = slope3() * dq + 1e-13;
            lim4 = slope4() * dq + 1e-13;
            assert_true(lim3 <= 1e-6 && lim4 <= 1e-6);
            if (a < 3) {
                double d3 = fabs(ta_noise3(q[0], q[1], q[2], seed) - v3);
                worst3 = fmax(worst3, d3);
                if (!(d3 <= lim3)) {
                    print_error("noise3 jumps by %.3g > %.3g at (%.17g, %.17g, %.17g) axis %d\n",
                                d3, lim3, p[0], p[1], p[2], a);
                    fail();
                }
            }
            {
                double d4 = fabs(ta_noise4(q[0], q[1], q[2], q[3], seed, 0) - v4);
                worst4 = fmax(worst4, d4);
                if (!(d4 <= lim4)) {
                    print_error("noise4 jumps by %.3g > %.3g at (%.17g, %.17g, %.17g, %.17g) "
                                "axis %d\n",
                                d4, lim4, p[0], p[1], p[2], p[3], a);
                    fail();
                }
            }
        }
    }
    /* Across the wrap of a w period (cell W-1 to cell 0). */
    for (i = 0; i < 20000; i++) {
        int wp = 1 + (int)(i % 40);
        double x = rng_range(&r, -50, 50), y = rng_range(&r, -50, 50);
        double z = rng_range(&r, -50, 50), w = (double)(wp * rng_int(&r, -3, 3));
        double d = fabs(ta_noise4(x, y, z, w - 0.5 * step, 3, wp)
                        - ta_noise4(x, y, z, w + 0.5 * step, 3, wp));
        assert_true(d <= slope4() * 1.01 * step + 1e-13);
    }
    printf("    largest change for a 1e-7 step: noise3 %.3g (bound %.3g), noise4 %.3g "
           "(bound %.3g)\n",
           worst3, slope3() * step, worst4, slope4() * step);
}

/* ---- 7. determinism and batch forms ---- */

#define NPTS 10000

struct pts {
    double x[NPTS + 1], y[NPTS + 1], z[NPTS + 1], w[NPTS + 1];
    float xf[NPTS + 1], yf[NPTS + 1], zf[NPTS + 1], wf[NPTS + 1];
    double ref[NPTS + 1], ref2[NPTS + 1], out[NPTS + 1];
    float reff[NPTS + 1], outf[NPTS + 1];
};

static void check_same_d(const double *a, const double *b, size_t n, const char *what)
{
    size_t i;
    if (memcmp(a, b, n * sizeof(double)) == 0)
        return;
    for (i = 0; i < n && memcmp(&a[i], &b[i], sizeof(double)) == 0; i++)
        ;
    print_error("%s (n = %zu): element %zu: %.17g vs %.17g\n", what, n, i, a[i], b[i]);
    fail();
}

static void check_same_f(const float *a, const float *b, size_t n, const char *what)
{
    size_t i;
    if (memcmp(a, b, n * sizeof(float)) == 0)
        return;
    for (i = 0; i < n && memcmp(&a[i], &b[i], sizeof(float)) == 0; i++)
        ;
    print_error("%s (n = %zu): element %zu: %.9g vs %.9g\n", what, n, i, (double)a[i],
                (double)b[i]);
    fail();
}

static void test_determinism_batch(void **state)
{
    static const size_t ns[] = { 1, 63, 64, 65, 1000, NPTS };
    const double sentinel = -12345.25;
    struct pts *P = calloc(1, sizeof *P);
    struct rng r = { 99 };
    struct ta_fractal_params fp[2];
    size_t i, k;
    int j;
    (void)state;
    assert_non_null(P);
    for (i = 0; i < NPTS; i++) {
        P->x[i] = rng_range(&r, -300, 300);
        P->y[i] = rng_range(&r, -300, 300);
        P->z[i] = rng_range(&r, -300, 300);
        P->w[i] = rng_range(&r, -300, 300);
        if (i % 97 == 0) /* some lattice and half-integer coordinates */
            P->x[i] = floor(P->x[i]) + (i % 2 ? 0.5 : 0);
        P->xf[i] = (float)P->x[i];
        P->yf[i] = (float)P->y[i];
        P->zf[i] = (float)P->z[i];
        P->wf[i] = (float)P->w[i];
    }
    ta_fractal_params_default(&fp[0]);
    fp[1].octaves = 2.5;
    fp[1].lacunarity = 2.1;
    fp[1].gain = 0.45;
    fp[1].seed = 17;

    /* Repeated scalar calls: bit-identical. */
    for (i = 0; i < NPTS; i++) {
        P->ref[i] = ta_noise3(P->x[i], P->y[i], P->z[i], 5);
        P->out[i] = ta_noise4(P->x[i], P->y[i], P->z[i], P->w[i], 5, 13);
    }
    for (i = 0; i < NPTS; i++) {
        P->ref2[i] = ta_noise3(P->x[i], P->y[i], P->z[i], 5);
        assert_bits(P->ref2[i], P->ref[i]);
        assert_bits(ta_noise4(P->x[i], P->y[i], P->z[i], P->w[i], 5, 13), P->out[i]);
        assert_bits(ta_fbm3(P->x[i], P->y[i], P->z[i], &fp[1]),
                    ta_fbm3(P->x[i], P->y[i], P->z[i], &fp[1]));
    }

    for (k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        size_t n = ns[k];
#define RUN_D(call, scalar, what)                                                            \
    do {                                                                                     \
        for (i = 0; i < n; i++)                                                              \
            P->ref[i] = (scalar);                                                            \
        for (i = 0; i <= n; i++)                                                             \
            P->out[i] = sentinel;                                                            \
        call;                                                                                \
        check_same_d(P->out, P->ref, n, what);                                               \
        assert_bits(P->out[n], sentinel);                                                    \
    } while (0)
#define RUN_F(call, scalar, what)                                                            \
    do {                                                                                     \
        for (i = 0; i < n; i++)                                                              \
            P->reff[i] = (scalar);                                                           \
        for (i = 0; i <= n; i++)                                                             \
            P->outf[i] = -12345.25f;                                                         \
        call;                                                                                \
        check_same_f(P->outf, P->reff, n, what);                                             \
        assert_true(P->outf[n] == -12345.25f);                                               \
    } while (0)
        for (j = -1; j <= 300; j += 150) {
            RUN_D(ta_noise3_batch(n, P->x, P->y, P->z, j, P->out),
                  ta_noise3(P->x[i], P->y[i], P->z[i], j), "ta_noise3_batch");
            RUN_D(ta_snoise3_batch(n, P->x, P->y, P->z, j, P->out),
                  ta_snoise3(P->x[i], P->y[i], P->z[i], j), "ta_snoise3_batch");
            RUN_D(ta_snoise4_batch(n, P->x, P->y, P->z, P->w, j, 0, P->out),
                  ta_snoise4(P->x[i], P->y[i], P->z[i], P->w[i], j, 0), "ta_snoise4_batch");
            RUN_D(ta_snoise4_batch(n, P->x, P->y, P->z, P->w, j, 7, P->out),
                  ta_snoise4(P->x[i], P->y[i], P->z[i], P->w[i], j, 7),
                  "ta_snoise4_batch wperiod 7");
            RUN_F(ta_noise3f_batch(n, P->xf, P->yf, P->zf, j, P->outf),
                  ta_noise3f(P->xf[i], P->yf[i], P->zf[i], j), "ta_noise3f_batch");
            RUN_F(ta_snoise3f_batch(n, P->xf, P->yf, P->zf, j, P->outf),
                  ta_snoise3f(P->xf[i], P->yf[i], P->zf[i], j), "ta_snoise3f_batch");
            RUN_F(ta_snoise4f_batch(n, P->xf, P->yf, P->zf, P->wf, j, 16, P->outf),
                  ta_snoise4f(P->xf[i], P->yf[i], P->zf[i], P->wf[i], j, 16),
                  "ta_snoise4f_batch");
        }
        for (j = 0; j < 2; j++) {
            const struct ta_fractal_params *p = &fp[j];
            RUN_D(ta_fbm3_batch(n, P->x, P->y, P->z, p, P->out),
                  ta_fbm3(P->x[i], P->y[i], P->z[i], p), "ta_fbm3_batch");
            RUN_D(ta_fractal_batch(n, P->x, P->y, P->z, NULL, 0, p->octaves, p->lacunarity,
                                   p->gain, p->seed, 0, P->out),
                  ta_fbm3(P->x[i], P->y[i], P->z[i], p), "ta_fractal_batch fbm");
            RUN_D(ta_fractal_batch(n, P->x, P->y, P->z, NULL, 0, p->octaves, p->lacunarity,
                                   p->gain, p->seed, 1, P->out),
                  ta_turbulence3(P->x[i], P->y[i], P->z[i], p), "ta_fractal_batch turbulence");
        }
#undef RUN_D
#undef RUN_F
    }
    /* n = 0 writes nothing. */
    P->out[0] = sentinel;
    ta_noise3_batch(0, P->x, P->y, P->z, 0, P->out);
    ta_snoise3_batch(0, P->x, P->y, P->z, 0, P->out);
    ta_snoise4_batch(0, P->x, P->y, P->z, P->w, 0, 0, P->out);
    ta_fbm3_batch(0, P->x, P->y, P->z, &fp[0], P->out);
    assert_bits(P->out[0], sentinel);
    free(P);
}

#undef NPTS

/* ---- 8. float vs double ---- */

static void test_float_double(void **state)
{
    struct rng r = { 2024 };
    double max3 = 0, max4 = 0;
    long i;
    (void)state;
    for (i = 0; i < 1000000; i++) {
        float x = (float)rng_range(&r, -999.9, 999.9), y = (float)rng_range(&r, -999.9, 999.9);
        float z = (float)rng_range(&r, -999.9, 999.9), w = (float)rng_range(&r, -999.9, 999.9);
        int seed = (int)(i % 601) - 300, wp = (int)(i % 3) * 7;
        double d3 = fabs((double)ta_noise3f(x, y, z, seed)
                         - ta_noise3((double)x, (double)y, (double)z, seed));
        double d4 = fabs((double)ta_noise4f(x, y, z, w, seed, wp)
                         - ta_noise4((double)x, (double)y, (double)z, (double)w, seed, wp));
        if (!(d3 <= 2e-6)) {
            print_error("noise3f - noise3 = %.3g at (%.9g, %.9g, %.9g) seed %d\n", d3,
                        (double)x, (double)y, (double)z, seed);
            fail();
        }
        if (!(d4 <= 2e-6)) {
            print_error("noise4f - noise4 = %.3g at (%.9g, %.9g, %.9g, %.9g) seed %d wp %d\n",
                        d4, (double)x, (double)y, (double)z, (double)w, seed, wp);
            fail();
        }
        max3 = fmax(max3, d3);
        max4 = fmax(max4, d4);
    }
    printf("    max |float - double| over 1e6 points: noise3 %.3g, noise4 %.3g\n", max3, max4);
}

/* ---- 9. period 289, seeds, w periods ---- */

static void test_period(void **state)
{
    static const int ks[] = { 1, -1, 3 };
    static const int wps[] = { 1, 2, 7, 16, 289 };
    struct rng r = { 31337 };
    long i, differ = 0;
    const long npts = 3000;
    (void)state;
    for (i = 0; i < npts; i++) {
        double p[4], q[4];
        int a, k, seed = (int)rng_int(&r, -1000, 1000);
        double v3, v4;
        for (a = 0; a < 4; a++)
            p[a] = rng_dyadic(&r);
        v3 = ta_noise3(p[0], p[1], p[2], seed);
        v4 = ta_noise4(p[0], p[1], p[2], p[3], seed, 0);
        for (a = 0; a < 4; a++)
            for (k = 0; k < 3; k++) {
                memcpy(q, p, sizeof q);
                q[a] += 289.0 * ks[k];
                if (a < 3)
                    assert_bits(ta_noise3(q[0], q[1], q[2], seed), v3);
                assert_bits(ta_noise4(q[0], q[1], q[2], q[3], seed, 0), v4);
            }
        /* Seeds modulo 289, and the seed as a lattice shift. */
        assert_bits(ta_noise3(p[0], p[1], p[2], seed + 289), v3);
        assert_bits(ta_noise3(p[0], p[1], p[2], seed - 578), v3);
        assert_bits(ta_noise3(p[0] + seed, p[1] + seed, p[2] + seed, 0), v3);
        assert_bits(ta_noise4(p[0], p[1], p[2], p[3], seed + 289, 0), v4);
        assert_bits(ta_noise4(p[0] + seed, p[1] + seed, p[2] + seed, p[3] + seed, 0, 0), v4);
        assert_bits(ta_noise4(p[0], p[1], p[2], p[3], seed, 289), v4);
        if (ta_noise3(p[0], p[1], p[2], 0) != ta_noise3(p[0], p[1], p[2], 1))
            differ++;
        /* w periods. */
        for (a = 0; a < 5; a++) {
            int wp = wps[a];
            double vw = ta_noise4(p[0], p[1], p[2], p[3], seed, wp);
            double w0 = fmod(fabs(p[3]), wp);
            for (k = 0; k < 3; k++)
                assert_bits(ta_noise4(p[0], p[1], p[2], p[3] + (double)wp * ks[k], seed, wp),
                            vw);
            assert_bits(ta_noise4(p[0], p[1], p[2], p[3], seed + 289, wp), vw);
            /* Inside [0, wp - 1) with seed 0 nothing wraps: same as 289. */
            if (w0 < wp - 1)
                assert_bits(ta_noise4(p[0], p[1], p[2], w0, 0, wp),
                            ta_noise4(p[0], p[1], p[2], w0, 0, 0));
        }
    }
    /* Lattice points are 0.5 for every seed; the rest should mostly differ. */
    printf("    seeds 0 and 1 differ at %ld of %ld dyadic points\n", differ, npts);
    assert_true(differ > npts * 8 / 10);
    /* Large seeds keep the period. */
    assert_bits(ta_noise3(0.3, 0.6, 0.9, INT_MIN), ta_noise3(0.3, 0.6, 0.9, INT_MIN + 289));
    assert_bits(ta_noise3(0.3, 0.6, 0.9, INT_MAX), ta_noise3(0.3, 0.6, 0.9, INT_MAX - 289));
}

/* ---- 10. statistics ---- */

static void test_statistics(void **state)
{
    struct rng r = { 123456789 };
    double s3 = 0, q3 = 0, s4 = 0, q4 = 0, m3, m4, sd3, sd4;
    const long n = 1000000;
    long i;
    (void)state;
    for (i = 0; i < n; i++) {
        double x = rng_range(&r, -300, 300), y = rng_range(&r, -300, 300);
        double z = rng_range(&r, -300, 300), w = rng_range(&r, -300, 300);
        double a = ta_noise3(x, y, z, 0) - 0.5, b = ta_noise4(x, y, z, w, 0, 0) - 0.5;
        s3 += a;
        q3 += a * a;
        s4 += b;
        q4 += b * b;
    }
    m3 = s3 / (double)n;
    m4 = s4 / (double)n;
    sd3 = sqrt(q3 / (double)n - m3 * m3);
    sd4 = sqrt(q4 / (double)n - m4 * m4);
    printf("    noise3 mean %.5f std %.4f; noise4 mean %.5f std %.4f (1e6 points)\n", 0.5 + m3,
           sd3, 0.5 + m4, sd4);
    assert_near(0.5 + m3, 0.5, 0.001); /* measured 0.000171 */
    assert_near(0.5 + m4, 0.5, 4e-4); /* measured 4.21e-05 */
    assert_between(sd3, 0.05, 0.3);
    assert_between(sd4, 0.05, 0.3);
}

/* ---- 11. non-finite and huge input ---- */

static void test_nonfinite(void **state)
{
    const double bad[3] = { NAN, INFINITY, -INFINITY };
    const double huge[] = { 1e12, -1e15, 1e300, -1e300, DBL_MAX, -DBL_MAX, 2147483000.25,
                            -2147483000.75, 2147483647.5, 4294967296.25, 9.5e15 };
    const double p[4] = { 0.37, -12.81, 140.2, 3.3 };
    struct ta_fractal_params fp;
    size_t a, k, j;
    (void)state;
    ta_fractal_params_default(&fp);
    for (k = 0; k < 3; k++) {
        for (a = 0; a < 4; a++) {
            double q[4], z0[4], v, ref;
            float qf[4], vf, reff;
            memcpy(q, p, sizeof q);
            memcpy(z0, p, sizeof z0);
            q[a] = bad[k];
            z0[a] = 0;
            for (j = 0; j < 4; j++)
                qf[j] = (float)q[j];
            /* Documented: treated as the lattice origin of its axis. */
            v = ta_noise4(q[0], q[1], q[2], q[3], 9, 0);
            ref = ta_noise4(z0[0], z0[1], z0[2], z0[3], 9, 0);
            assert_between(v, 0, 1);
            assert_bits(v, ref);
            v = ta_noise4(q[0], q[1], q[2], q[3], 9, 7);
            assert_between(v, 0, 1);
            assert_bits(v, ta_noise4(z0[0], z0[1], z0[2], z0[3], 9, 7));
            vf = ta_noise4f(qf[0], qf[1], qf[2], qf[3], 9, 5);
            reff = ta_noise4f((float)z0[0], (float)z0[1], (float)z0[2], (float)z0[3], 9, 5);
            assert_between((double)vf, 0, 1);
            assert_true(vf == reff);
            if (a < 3) {
                v = ta_noise3(q[0], q[1], q[2], -4);
                assert_between(v, 0, 1);
                assert_bits(v, ta_noise3(z0[0], z0[1], z0[2], -4));
                assert_between(ta_snoise3(q[0], q[1], q[2], -4), -1, 1);
                vf = ta_noise3f(qf[0], qf[1], qf[2], -4);
                assert_between((double)vf, 0, 1);
                assert_true(vf == ta_noise3f((float)z0[0], (float)z0[1], (float)z0[2], -4));
                v = ta_fbm3(q[0], q[1], q[2], &fp);
                assert_between(v, -1.875, 1.875);
                assert_between(ta_turbulence3(q[0], q[1], q[2], &fp), 0, 1.875);
            }
        }
        assert_between(ta_noise3(bad[k], bad[k], bad[k], 0), 0, 1);
        assert_between(ta_noise4(bad[k], bad[k], bad[k], bad[k], 0, 3), 0, 1);
    }
    for (k = 0; k < sizeof huge / sizeof huge[0]; k++) {
        double h = huge[k];
        float hf = fabs(h) <= (double)FLT_MAX ? (float)h : h > 0 ? INFINITY : -INFINITY;
        assert_between(ta_noise3(h, 0.5, 0.25, 1), 0, 1);
        assert_between(ta_noise3(0.5, h, -h, 1), 0, 1);
        assert_between(ta_noise4(h, 0.5, 0.25, h, 1, 0), 0, 1);
        assert_between(ta_noise4(0.5, h, 0.25, -h, 1, 11), 0, 1);
        assert_between((double)ta_noise3f(hf, 0.5f, 0.25f, 1), 0, 1);
        assert_between((double)ta_noise4f(0.5f, hf, 0.25f, -hf, 1, 11), 0, 1);
        assert_between(ta_fbm3(h, h, 0.3, &fp), -1.875, 1.875);
        /* Where the fraction survives (below 2^53), the period still holds. */
        if (fabs(h) < 9007199254740992.0) {
            double f = floor(h), frac = h - f;
            double red = fmod(f, 289.0);
            if (red < 0)
                red += 289;
            assert_bits(ta_noise3(h, 0.5, 0.25, 1), ta_noise3(red + frac, 0.5, 0.25, 1));
            assert_bits(ta_noise3(0.75, 0.5, h, 1), ta_noise3(0.75, 0.5, red + frac, 1));
            assert_bits(ta_noise4(0.75, 0.5, 0.1, h, 1, 0),
                        ta_noise4(0.75, 0.5, 0.1, red + frac, 1, 0));
        }
    }
}

/* ---- 12. fractal sums ---- */

static void test_fractal(void **state)
{
    struct rng r = { 5150 };
    struct ta_fractal_params p, q;
    struct ta_error err;
    long i;
    (void)state;
    ta_fractal_params_default(&p);
    assert_int_equal(ta_fractal_params_check(&p, NULL), 0);
    assert_true(p.octaves == 4 && p.lacunarity == 2 && p.gain == 0.5 && p.seed == 0);
    assert_true(ta_fractal_amplitude(&p) == 1.875);
    q = p;
    q.octaves = 2.5;
    assert_near(ta_fractal_amplitude(&q), 1 + 0.5 + 0.5 * 0.25, 0);
    q.octaves = 0;
    assert_int_equal(ta_fractal_params_check(&q, NULL), 0);
    assert_true(ta_fractal_amplitude(&q) == 0);
    q.octaves = TA_MAX_OCTAVES;
    assert_int_equal(ta_fractal_params_check(&q, NULL), 0);

    /* Rejections. */
    {
        struct ta_fractal_params badp[5];
        int k;
        for (k = 0; k < 5; k++)
            badp[k] = p;
        badp[0].octaves = -1;
        badp[1].octaves = 17;
        badp[2].octaves = NAN;
        badp[3].lacunarity = 0;
        badp[4].gain = -1;
        for (k = 0; k < 5; k++) {
            memset(&err, 0, sizeof err);
            assert_int_equal(ta_fractal_params_check(&badp[k], &err), TA_ERR_RANGE);
            assert_int_equal(err.code, TA_ERR_RANGE);
            assert_true(err.msg[0] != '\0');
            assert_int_equal(ta_fractal_params_check(&badp[k], NULL), TA_ERR_RANGE);
        }
    }

    for (i = 0; i < 20000; i++) {
        double x = rng_range(&r, -100, 100), y = rng_range(&r, -100, 100);
        double z = rng_range(&r, -100, 100);
        double f3, f4, f35, e;
        int k;
        q = p;
        q.seed = (int)(i % 2001) - 1000;
        q.lacunarity = 1.5 + (double)(i % 7) * 0.25;
        q.gain = 0.3 + (double)(i % 5) * 0.15;

        q.octaves = 0;
        assert_true(ta_fbm3(x, y, z, &q) == 0);
        assert_true(ta_turbulence3(x, y, z, &q) == 0);
        q.octaves = 1;
        assert_true(ta_fbm3(x, y, z, &q) == ta_snoise3(x, y, z, q.seed));
        assert_true(ta_turbulence3(x, y, z, &q) == fabs(ta_snoise3(x, y, z, q.seed)));

        /* The documented sum: octave k at P lac^k, seed + k, weight gain^k. */
        q.octaves = 3;
        f3 = ta_fbm3(x, y, z, &q);
        {
            double sum = 0, tsum = 0, a = 1, m = 1;
            for (k = 0; k < 3; k++) {
                double s = ta_snoise3(x * m, y * m, z * m, q.seed + k);
                sum += a * s;
                tsum += a * fabs(s);
                a *= q.gain;
                m *= q.lacunarity;
            }
            assert_near(f3, sum, 0);
            assert_near(ta_turbulence3(x, y, z, &q), tsum, 0);
            /* The fraction weights octave 3. */
            q.octaves = 4;
            f4 = ta_fbm3(x, y, z, &q);
            assert_near(f4, sum + a * ta_snoise3(x * m, y * m, z * m, q.seed + 3), 0);
            q.octaves = 3.5;
            f35 = ta_fbm3(x, y, z, &q);
            assert_near(f35, sum + 0.5 * a * ta_snoise3(x * m, y * m, z * m, q.seed + 3), 0);
            assert_between(f35, fmin(f3, f4), fmax(f3, f4));
            assert_near(f35, 0.5 * (f3 + f4), 2e-15); /* measured 2.22e-16 */
            /* Continuous in octaves at 3 from above and at 4 from below. */
            for (e = 1e-3; e > 1e-12; e *= 1e-3) {
                q.octaves = 3 + e;
                assert_near(ta_fbm3(x, y, z, &q), f3, e * a + 1e-15);
                q.octaves = 4 - e;
                assert_near(ta_fbm3(x, y, z, &q), f4, e * a + 1e-15);
            }
        }
    }
}

/* ---- 13. vector noise ---- */

static void test_vnoise(void **state)
{
    static const int seeds[] = { 0, 7, -300, 100000, -2000000 };
    struct rng r = { 777 };
    size_t k;
    long i;
    (void)state;
    for (k = 0; k < sizeof seeds / sizeof seeds[0]; k++)
        for (i = 0; i < 5000; i++) {
            double x = rng_range(&r, -300, 300), y = rng_range(&r, -300, 300);
            double z = rng_range(&r, -300, 300), v[3];
            int s = seeds[k];
            ta_vnoise3(x, y, z, s, v);
            assert_bits(v[0], ta_noise3(x, y, z, s));
            assert_bits(v[1], ta_noise3(x, y, z, s + 101));
            assert_bits(v[2], ta_noise3(x, y, z, s + 203));
            assert_true(v[0] != v[1] || v[1] != v[2] || v[0] == 0.5);
        }
    ta_vnoise3(0.5, 0.5, 0.5, 0, NULL); /* no crash */
}

/* ---- 14. the gradient sets ---- */

/* The gradient of the corner at a lattice point, from the noise just off it:
 * s(L + e axis) = scale e g_axis + O(e^3) (the fade of the far corners is
 * 10 e^3). */
static int probe(double v, double scale, double e)
{
    double q = v / (scale * e);
    int g = (int)lround(q);
    if (!(fabs(q - g) < 5e-6)) { /* measured 5.96e-7 */
        print_error("probe: %.17g / (scale e) = %.17g is not an integer\n", v, q);
        fail();
    }
    return g;
}

static void test_gradient_sets(void **state)
{
    const double e = 1.0 / 4096;
    int seen3[16] = { 0 }, seen4[32] = { 0 }, got4[32][4];
    struct rng r = { 4242 };
    long i;
    int g, a, distinct = 0;
    (void)state;
    for (i = 0; i < 4000; i++) {
        int X = (int)rng_int(&r, 0, 288), Y = (int)rng_int(&r, 0, 288);
        int Z = (int)rng_int(&r, 0, 288), W = (int)rng_int(&r, 0, 288);
        int h3 = perm_int(perm_int(perm_int(X) + Y) + Z);
        int h4 = perm_int(h3 + W);
        int m3[3], m4[4];
        double x = X, y = Y, z = Z, w = W;
        m3[0] = probe(ta_snoise3(x + e, y, z, 0), TA_SNOISE3_SCALE, e);
        m3[1] = probe(ta_snoise3(x, y + e, z, 0), TA_SNOISE3_SCALE, e);
        m3[2] = probe(ta_snoise3(x, y, z + e, 0), TA_SNOISE3_SCALE, e);
        m4[0] = probe(ta_snoise4(x + e, y, z, w, 0, 0), TA_SNOISE4_SCALE, e);
        m4[1] = probe(ta_snoise4(x, y + e, z, w, 0, 0), TA_SNOISE4_SCALE, e);
        m4[2] = probe(ta_snoise4(x, y, z + e, w, 0, 0), TA_SNOISE4_SCALE, e);
        m4[3] = probe(ta_snoise4(x, y, z, w + e, 0, 0), TA_SNOISE4_SCALE, e);
        g = h3 & 15;
        for (a = 0; a < 3; a++)
            if (m3[a] != ref_grad3[g][a]) {
                print_error("3-D corner (%d,%d,%d): h = %d, gradient (%d,%d,%d), Perlin's "
                            "entry %d is (%d,%d,%d)\n",
                            X, Y, Z, h3, m3[0], m3[1], m3[2], g, ref_grad3[g][0],
                            ref_grad3[g][1], ref_grad3[g][2]);
                fail();
            }
        seen3[g] = 1;
        g = h4 & 31;
        if (seen4[g]) {
            /* A function of h mod 32 only. */
            for (a = 0; a < 4; a++)
                assert_int_equal(m4[a], got4[g][a]);
        } else {
            int zeros = 0;
            for (a = 0; a < 4; a++) {
                got4[g][a] = m4[a];
                zeros += m4[a] == 0;
                assert_true(m4[a] >= -1 && m4[a] <= 1);
            }
            assert_int_equal(zeros, 1); /* an edge direction of the 4-cube */
            seen4[g] = 1;
        }
    }
    for (g = 0; g < 16; g++)
        assert_true(seen3[g]);
    for (g = 0; g < 32; g++)
        assert_true(seen4[g]);
    /* The 32 entries are the 32 distinct edge directions... */
    for (g = 0; g < 32; g++) {
        int h2, dup = 0;
        for (h2 = 0; h2 < g; h2++)
            dup |= memcmp(got4[g], got4[h2], sizeof got4[g]) == 0;
        distinct += !dup;
    }
    printf("    4-D: %d distinct gradients among the 32 entries\n", distinct);
    for (g = 0; g < 32; g++) {
        int ref[4];
        ref_grad4(g, ref);
        if (memcmp(ref, got4[g], sizeof ref) != 0)
            printf("    4-D entry %2d is (%2d,%2d,%2d,%2d), documented (%2d,%2d,%2d,%2d)\n", g,
                   got4[g][0], got4[g][1], got4[g][2], got4[g][3], ref[0], ref[1], ref[2],
                   ref[3]);
    }
    if (distinct != 32) {
        print_error("the 32 4-D gradient entries hold only %d distinct directions\n", distinct);
        fail();
    }
    /* ...in the documented order. */
    for (g = 0; g < 32; g++) {
        int ref[4];
        ref_grad4(g, ref);
        for (a = 0; a < 4; a++)
            assert_int_equal(got4[g][a], ref[a]);
    }
}

/* ---- 15. an independent reference model ---- */

/* One hash stage in shading-language double arithmetic (exact, test 2). */
static double sl_perm(double v)
{
    double t = (34.0 * v + 10.0) * v;
    return t - 289.0 * floor(t / 289.0);
}

/* floor(v) + seed reduced mod 289, and the fraction; non-finite -> 0. */
static int ref_cell(double v, int seed, double *frac)
{
    double f, c;
    if (!isfinite(v)) {
        *frac = 0;
        f = 0;
    } else {
        f = floor(v);
        *frac = v - f;
    }
    c = fmod(fmod(f, 289.0) + fmod((double)seed, 289.0), 289.0);
    if (c < 0)
        c += 289;
    return (int)c;
}

static double ref_lerp(double t, double a, double b)
{
    return a + t * (b - a);
}

static double ref_snoise3(double x, double y, double z, int seed)
{
    double fx, fy, fz, n[8], u, v, w;
    int X = ref_cell(x, seed, &fx), Y = ref_cell(y, seed, &fy), Z = ref_cell(z, seed, &fz);
    int c;
    for (c = 0; c < 8; c++) {
        int i = c & 1, j = (c >> 1) & 1, k = (c >> 2) & 1;
        double h = sl_perm(sl_perm(sl_perm(X + i) + (Y + j)) + (Z + k));
        int g = (int)(h - 16.0 * floor(h / 16.0));
        double dx = i ? fx - 1 : fx, dy = j ? fy - 1 : fy, dz = k ? fz - 1 : fz;
        n[c] = (double)ref_grad3[g][0] * dx + (double)ref_grad3[g][1] * dy
             + (double)ref_grad3[g][2] * dz;
    }
    u = fade_d(fx);
    v = fade_d(fy);
    w = fade_d(fz);
    return 0.96 * ref_lerp(w, ref_lerp(v, ref_lerp(u, n[0], n[1]), ref_lerp(u, n[2], n[3])),
                           ref_lerp(v, ref_lerp(u, n[4], n[5]), ref_lerp(u, n[6], n[7])));
}

static double ref_snoise4(double x, double y, double z, double w, int seed)
{
    double f[4], n[16], t[4], r2[2];
    int L[4], c, k;
    L[0] = ref_cell(x, seed, &f[0]);
    L[1] = ref_cell(y, seed, &f[1]);
    L[2] = ref_cell(z, seed, &f[2]);
    L[3] = ref_cell(w, seed, &f[3]);
    for (c = 0; c < 16; c++) {
        int b[4], gv[4], a;
        double h, d[4];
        for (a = 0; a < 4; a++) {
            b[a] = (c >> a) & 1;
            d[a] = b[a] ? f[a] - 1 : f[a];
        }
        h = sl_perm(sl_perm(sl_perm(sl_perm(L[0] + b[0]) + (L[1] + b[1])) + (L[2] + b[2]))
                    + (L[3] + b[3]));
        ref_grad4((int)(h - 32.0 * floor(h / 32.0)), gv);
        n[c] = (double)gv[0] * d[0] + (double)gv[1] * d[1] + (double)gv[2] * d[2]
             + (double)gv[3] * d[3];
    }
    for (k = 0; k < 4; k++)
        t[k] = fade_d(f[k]);
    for (k = 0; k < 2; k++) {
        const double *m = n + 8 * k;
        double y0 = ref_lerp(t[1], ref_lerp(t[0], m[0], m[1]), ref_lerp(t[0], m[2], m[3]));
        double y1 = ref_lerp(t[1], ref_lerp(t[0], m[4], m[5]), ref_lerp(t[0], m[6], m[7]));
        r2[k] = ref_lerp(t[2], y0, y1);
    }
    return 0.64 * ref_lerp(t[3], r2[0], r2[1]);
}

static void test_reference_model(void **state)
{
    struct rng r = { 1618033988 };
    long i, bad4 = 0;
    double first4[6] = { 0 };
    (void)state;
    for (i = 0; i < 100000; i++) {
        double span = i % 3 == 0 ? 1e6 : 300;
        double x = rng_range(&r, -span, span), y = rng_range(&r, -span, span);
        double z = rng_range(&r, -span, span), w = rng_range(&r, -span, span);
        int seed = (int)rng_int(&r, -100000, 100000);
        double s4, ref4;
        assert_bits(ta_snoise3(x, y, z, seed), ref_snoise3(x, y, z, seed));
        assert_bits(ta_noise3(x, y, z, seed), 0.5 + 0.5 * ref_snoise3(x, y, z, seed));
        s4 = ta_snoise4(x, y, z, w, seed, 0);
        ref4 = ref_snoise4(x, y, z, w, seed);
        if (memcmp(&s4, &ref4, sizeof s4) != 0) {
            if (!bad4++) {
                first4[0] = x;
                first4[1] = y;
                first4[2] = z;
                first4[3] = w;
                first4[4] = s4;
                first4[5] = ref4;
            }
        }
    }
    if (bad4) {
        print_error("ta_snoise4 differs from the documented model at %ld of 100000 points; "
                    "first: ta_snoise4(%.17g, %.17g, %.17g, %.17g) = %.17g, model %.17g\n",
                    bad4, first4[0], first4[1], first4[2], first4[3], first4[4], first4[5]);
        fail();
    }
}

/* The means of |s| that the footprint cut adds for cut turbulence octaves
 * (lib/noise_int.h), over 1e6 random points of a period (standard error
 * about 1.3e-4): within 1e-3. The mean of s itself is 0. */
static void test_mean_abs(void **state)
{
    struct rng r = { 0x3ea2u };
    double a3 = 0, a4 = 0, m3 = 0, m4 = 0;
    const long n = 1000000;
    long i;
    (void)state;
    for (i = 0; i < n; i++) {
        double x = rng_range(&r, 0, 289), y = rng_range(&r, 0, 289), z = rng_range(&r, 0, 289),
               w = rng_range(&r, 0, 289);
        double s3 = ta_snoise3(x, y, z, (int)(i % 7)), s4 = 2 * ta_noise4(x, y, z, w, 0, 0) - 1;
        a3 += fabs(s3);
        a4 += fabs(s4);
        m3 += s3;
        m4 += s4;
    }
    print_message("E|s3| %.5f (constant %.5f), E|s4| %.5f (constant %.5f), E s3 %.5f, E s4 %.5f\n",
                  a3 / n, TA_SNOISE3_MEAN_ABS, a4 / n, TA_SNOISE4_MEAN_ABS, m3 / n, m4 / n);
    assert_near(a3 / n, TA_SNOISE3_MEAN_ABS, 1e-3);
    assert_near(a4 / n, TA_SNOISE4_MEAN_ABS, 5e-4); /* measured 5.39e-05 */
    assert_near(m3 / n, 0, 1e-5); /* measured 1.28e-06 */
    assert_near(m4 / n, 0, 6e-5); /* measured 6.85e-06 */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_perm_table),
        cmocka_unit_test(test_perm_macros),
        cmocka_unit_test(test_scalar_matches_batch),
        cmocka_unit_test(test_hash_exact_arith),
        cmocka_unit_test(test_range),
        cmocka_unit_test(test_bound),
        cmocka_unit_test(test_lattice),
        cmocka_unit_test(test_continuity),
        cmocka_unit_test(test_determinism_batch),
        cmocka_unit_test(test_float_double),
        cmocka_unit_test(test_period),
        cmocka_unit_test(test_statistics),
        cmocka_unit_test(test_nonfinite),
        cmocka_unit_test(test_fractal),
        cmocka_unit_test(test_vnoise),
        cmocka_unit_test(test_gradient_sets),
        cmocka_unit_test(test_reference_model),
        cmocka_unit_test(test_mean_abs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
