/*
 * test_noise_simd.c: every SIMD path's noise kernels (lib/noise_simd.h)
 * against the scalar reference, bit for bit (memcmp, so the sign of zero
 * counts), for every path this build has and this CPU runs (under valgrind,
 * which hides AVX-512, fewer paths), and the TEXANIM_SIMD override.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_common.h"
#include "cpu.h"
#include "noise_int.h"
#include "noise_simd.h"

#define NMAX 1000

/* The random stream (tests/test_common.h), seeded per test. */
static uint64_t rng_state;

/* Uniform in [0, 1), from the shared generator. */
static double rng_unit(void)
{
    return test_rng_range(&rng_state, 0, 1);
}

/* The kinds of coordinates: random in (-r, r) for several r, lattice
 * points, exact halves, and a mix of the special values. */
enum { K_RANGE, K_LATTICE, K_HALF, K_SPECIAL };

static const double specials[] = {
    0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 288.0, 289.0, -289.0, 289.5, 577.0, 578.0,
    2147482999.0, -2147482999.0, 2147482999.5, -2147482999.5, 2147483000.0, -2147483000.0,
    2147483001.0, 2147483648.0, -2147483648.0, 4294967296.5, 1e10, -1e10, 1e20, -1e300,
    8388607.5, 8388608.0, 16777215.0, 16777216.0, -16777217.0, 0x1p-30, -0x1p-1074,
    1.0 - 0x1p-53, -0x1p-60, HUGE_VAL, -HUGE_VAL, NAN, -NAN, 1e38, 3.5e38,
};

static void fill(double *v, size_t n, int kind, double r)
{
    size_t i;
    for (i = 0; i < n; i++) {
        double u = rng_unit() * 2 - 1;
        switch (kind) {
        case K_RANGE:
            v[i] = u * r;
            break;
        case K_LATTICE:
            v[i] = floor(u * r);
            break;
        case K_HALF:
            v[i] = floor(u * r) + 0.5;
            break;
        default:
            v[i] = rng_unit() < 0.5 ? specials[(size_t)(rng_unit() * 1e6) %
                                               (sizeof specials / sizeof *specials)]
                                    : u * 600;
            break;
        }
    }
}

struct pts {
    double x[NMAX], y[NMAX], z[NMAX], w[NMAX];
    float xf[NMAX], yf[NMAX], zf[NMAX], wf[NMAX];
    double o_ref[NMAX], o_simd[NMAX];
    float of_ref[NMAX], of_simd[NMAX];
};

static struct pts P;

static void make_points(int kind, double r)
{
    size_t i;
    fill(P.x, NMAX, kind, r);
    fill(P.y, NMAX, kind, r);
    fill(P.z, NMAX, kind, r);
    fill(P.w, NMAX, kind, r);
    for (i = 0; i < NMAX; i++) {
        P.xf[i] = (float)P.x[i];
        P.yf[i] = (float)P.y[i];
        P.zf[i] = (float)P.z[i];
        P.wf[i] = (float)P.w[i];
    }
}

/* Poisons the outputs so a kernel that leaves a value unwritten (or writes
 * past n) fails. */
static void poison(void)
{
    memset(P.o_ref, 0x5a, sizeof P.o_ref);
    memset(P.o_simd, 0x5a, sizeof P.o_simd);
    memset(P.of_ref, 0x5a, sizeof P.of_ref);
    memset(P.of_simd, 0x5a, sizeof P.of_simd);
}

/* Failures printed so far (the first few are enough). */
static int n_printed;

static int check(const char *what, enum ta_simd level, size_t n, int seed, int wp)
{
    size_t i;
    for (i = 0; i < NMAX; i++) {
        if (n_printed > 20 && (memcmp(&P.o_ref[i], &P.o_simd[i], sizeof P.o_ref[i]) != 0 ||
                               memcmp(&P.of_ref[i], &P.of_simd[i], sizeof P.of_ref[i]) != 0))
            return 1;
        if (memcmp(&P.o_ref[i], &P.o_simd[i], sizeof P.o_ref[i]) != 0) {
            print_error("%s %s n=%zu seed=%d wp=%d: i=%zu (%.17g %.17g %.17g %.17g): "
                        "ref %.17g simd %.17g\n",
                        ta_simd_name(level), what, n, seed, wp, i, P.x[i], P.y[i], P.z[i],
                        P.w[i], P.o_ref[i], P.o_simd[i]);
            n_printed++;
            return 1;
        }
        if (memcmp(&P.of_ref[i], &P.of_simd[i], sizeof P.of_ref[i]) != 0) {
            print_error("%s %s (float) n=%zu seed=%d wp=%d: i=%zu (%.9g %.9g %.9g %.9g): "
                        "ref %.9g simd %.9g\n",
                        ta_simd_name(level), what, n, seed, wp, i, (double)P.xf[i],
                        (double)P.yf[i], (double)P.zf[i], (double)P.wf[i],
                        (double)P.of_ref[i], (double)P.of_simd[i]);
            n_printed++;
            return 1;
        }
    }
    return 0;
}

static int run3(const struct ta_noise_kernels *k, enum ta_simd level, size_t n, int seedm)
{
    const struct ta_noise_kernels *ref = ta_noise_kernels_ref();
    poison();
    ref->snoise3_d(n, P.x, P.y, P.z, seedm, P.o_ref);
    k->snoise3_d(n, P.x, P.y, P.z, seedm, P.o_simd);
    ref->snoise3_f(n, P.xf, P.yf, P.zf, seedm, P.of_ref);
    k->snoise3_f(n, P.xf, P.yf, P.zf, seedm, P.of_simd);
    return check("snoise3", level, n, seedm, 0);
}

static int run4(const struct ta_noise_kernels *k, enum ta_simd level, size_t n, int seedm,
                int wp)
{
    const struct ta_noise_kernels *ref = ta_noise_kernels_ref();
    poison();
    ref->snoise4_d(n, P.x, P.y, P.z, P.w, seedm, wp, P.o_ref);
    k->snoise4_d(n, P.x, P.y, P.z, P.w, seedm, wp, P.o_simd);
    ref->snoise4_f(n, P.xf, P.yf, P.zf, P.wf, seedm, wp, P.of_ref);
    k->snoise4_f(n, P.xf, P.yf, P.zf, P.wf, seedm, wp, P.of_simd);
    return check("snoise4", level, n, seedm, wp);
}

static int runfr(const struct ta_noise_kernels *k, enum ta_simd level, size_t n, int four,
                 int wp, double oct, double lac, double gain, int seed, int turb)
{
    const struct ta_noise_kernels *ref = ta_noise_kernels_ref();
    const double *w = four ? P.w : NULL;
    const float *wf = four ? P.wf : NULL;
    poison();
    ref->fractal_d(n, P.x, P.y, P.z, w, wp, oct, lac, gain, seed, turb, P.o_ref);
    k->fractal_d(n, P.x, P.y, P.z, w, wp, oct, lac, gain, seed, turb, P.o_simd);
    ref->fractal_f(n, P.xf, P.yf, P.zf, wf, wp, (float)oct, (float)lac, (float)gain, seed, turb,
                   P.of_ref);
    k->fractal_f(n, P.xf, P.yf, P.zf, wf, wp, (float)oct, (float)lac, (float)gain, seed, turb,
                 P.of_simd);
    return check(four ? "fractal4" : "fractal3", level, n, seed, wp);
}

/* (6, 13, 30: tails of 5 to 15 points, the padded and masked steps of the
 * 8- and 16-point kernels) */
static const size_t sizes[] = { 0, 1, 3, 6, 13, 17, 30, 64, 65, 1000 };
static const double ranges[] = { 1, 300, 1e6, 2147483648.0, 1e12 };
static const int wperiods[] = { 1, 2, 3, 7, 16, 255, 288, 289 };

/* The paths to test: every one this build and CPU have. */
static int paths_run;

static void test_snoise3(void **state)
{
    int lv, kind, ri, si, seed, bad = 0;
    (void)state;
    for (lv = 0; lv < TA_SIMD_COUNT; lv++) {
        const struct ta_noise_kernels *k = ta_noise_kernels_for((enum ta_simd)lv);
        if (!k) {
            printf("# snoise3: path %s not available here\n", ta_simd_name((enum ta_simd)lv));
            continue;
        }
        paths_run++;
        rng_state = 0x9e3779b97f4a7c15ULL;
        for (kind = K_RANGE; kind <= K_SPECIAL; kind++) {
            for (ri = 0; ri < (int)(sizeof ranges / sizeof *ranges); ri++) {
                make_points(kind, ranges[ri]);
                for (si = 0; si < (int)(sizeof sizes / sizeof *sizes); si++)
                    bad |= run3(k, (enum ta_simd)lv, sizes[si], (si * 37 + ri) % 289);
            }
        }
        /* Every reduced seed. */
        make_points(K_RANGE, 300);
        for (seed = 0; seed < 289; seed++)
            bad |= run3(k, (enum ta_simd)lv, 67, seed);
        make_points(K_SPECIAL, 0);
        for (seed = 0; seed < 289; seed += 16)
            bad |= run3(k, (enum ta_simd)lv, NMAX, seed);
    }
    assert_int_equal(bad, 0);
    assert_true(paths_run >= 1);
}

static void test_snoise4(void **state)
{
    int lv, kind, ri, si, wi, seed, bad = 0;
    (void)state;
    for (lv = 0; lv < TA_SIMD_COUNT; lv++) {
        const struct ta_noise_kernels *k = ta_noise_kernels_for((enum ta_simd)lv);
        if (!k)
            continue;
        rng_state = 0x243f6a8885a308d3ULL;
        for (kind = K_RANGE; kind <= K_SPECIAL; kind++) {
            for (ri = 0; ri < (int)(sizeof ranges / sizeof *ranges); ri++) {
                make_points(kind, ranges[ri]);
                for (wi = 0; wi < (int)(sizeof wperiods / sizeof *wperiods); wi++)
                    for (si = 0; si < (int)(sizeof sizes / sizeof *sizes); si++)
                        bad |= run4(k, (enum ta_simd)lv, sizes[si], (si * 53 + wi) % 289,
                                    wperiods[wi]);
            }
        }
        /* Every reduced seed and every w period. */
        make_points(K_RANGE, 1000);
        for (seed = 0; seed < 289; seed++)
            bad |= run4(k, (enum ta_simd)lv, 33, seed, 1 + (seed * 7) % 289);
        for (wi = 1; wi <= 289; wi++)
            bad |= run4(k, (enum ta_simd)lv, 33, (wi * 11) % 289, wi);
    }
    assert_int_equal(bad, 0);
}

static void test_fractal(void **state)
{
    static const double octs[] = { 0, 1, 2.5, 8, 8.7, 3.25 };
    static const double lacs[] = { 2, 1.618 };
    int lv, oi, li, turb, four, bad = 0;
    (void)state;
    for (lv = 0; lv < TA_SIMD_COUNT; lv++) {
        const struct ta_noise_kernels *k = ta_noise_kernels_for((enum ta_simd)lv);
        if (!k)
            continue;
        rng_state = 0x13198a2e03707344ULL;
        make_points(K_RANGE, 50);
        for (oi = 0; oi < (int)(sizeof octs / sizeof *octs); oi++)
            for (li = 0; li < 2; li++)
                for (turb = 0; turb < 2; turb++)
                    for (four = 0; four < 2; four++)
                        bad |= runfr(k, (enum ta_simd)lv, oi & 1 ? 130 : 1000, four,
                                     four ? 16 + 50 * oi : 289, octs[oi], lacs[li], 0.5,
                                     oi * 100 - 150, turb);
        make_points(K_SPECIAL, 0);
        for (turb = 0; turb < 2; turb++)
            for (four = 0; four < 2; four++)
                bad |= runfr(k, (enum ta_simd)lv, 65, four, 289, 4.5, 2, 0.5, 7, turb);
    }
    assert_int_equal(bad, 0);
}

/* TEXANIM_SIMD=portable lowers the choice: set before the first
 * ta_simd_level() of the process (this test runs first). */
static void test_env_override(void **state)
{
    size_t i;
    (void)state;
    assert_int_equal(setenv("TEXANIM_SIMD", "portable", 1), 0);
    assert_int_equal(ta_simd_level(), TA_SIMD_PORTABLE);
    assert_ptr_equal(ta_noise_kernels(), ta_noise_kernels_for(TA_SIMD_PORTABLE));
    /* The entry points use it and still give the reference's bits. */
    rng_state = 1;
    make_points(K_RANGE, 300);
    poison();
    ta_noise_kernels_ref()->snoise3_d(NMAX, P.x, P.y, P.z, ta_seed_reduce(-3), P.o_ref);
    ta_snoise3_batch(NMAX, P.x, P.y, P.z, -3, P.o_simd);
    for (i = 0; i < NMAX; i++)
        assert_memory_equal(&P.o_ref[i], &P.o_simd[i], sizeof P.o_ref[i]);
    /* A path the build lacks is never offered. */
    assert_null(ta_noise_kernels_for(TA_SIMD_COUNT));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_env_override),
        cmocka_unit_test(test_snoise3),
        cmocka_unit_test(test_snoise4),
        cmocka_unit_test(test_fractal),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
