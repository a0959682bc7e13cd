/*
 * noise.c: the reference gradient noise (see include/texanim/noise.h).
 */
#include <math.h>

#include "internal.h"
#include "noise_int.h"
#include "noise_perm.h"
#include "noise_simd.h"

/* Gradients: Perlin's improved-noise set indexed by h mod 16 (3-D), and
 * the 32 edge directions of the 4-cube indexed by h mod 32, entry g having
 * a zero on axis g >> 3 and, on the other three axes in order, the signs of
 * bits 0, 1 and 2 of g (set = negative). The tables are in noise_tmpl.h. */

#define REAL double
#define SFX _d
#define LIT(x) x
#include "noise_tmpl.h"
#undef REAL
#undef SFX
#undef LIT

#define REAL float
#define SFX _f
#define LIT(x) x##f
#include "noise_tmpl.h"
#undef REAL
#undef SFX
#undef LIT

void ta_noise_split_d(double v, int seedm, int *cell, double *frac)
{
    split_d(v, seedm, cell, frac);
}

void ta_noise_split_f(float v, int seedm, int *cell, float *frac)
{
    split_f(v, seedm, cell, frac);
}

void ta_noise_split_w_d(double v, int seedm, int wp, int *cell, int *cell1, double *frac)
{
    split_w_d(v, seedm, wp, cell, cell1, frac);
}

void ta_noise_split_w_f(float v, int seedm, int wp, int *cell, int *cell1, float *frac)
{
    split_w_f(v, seedm, wp, cell, cell1, frac);
}

static const struct ta_noise_kernels kernels_ref = {
    snoise3_b_d, snoise3_b_f, snoise4_b_d, snoise4_b_f, fractal_b_d, fractal_b_f,
};

const struct ta_noise_kernels *ta_noise_kernels_ref(void)
{
    return &kernels_ref;
}

const struct ta_noise_kernels *ta_noise_kernels_for(enum ta_simd level)
{
    if (!ta_simd_supported(level))
        return NULL;
    switch (level) {
    case TA_SIMD_PORTABLE:
        /* The scalar code: 128-bit lanes (SSE2) measured slower than it. */
        return &kernels_ref;
#if defined(TA_HAVE_X86_PATHS)
    case TA_SIMD_AVX2:
        return &ta_noise_kernels_avx2;
    case TA_SIMD_AVX512:
        return &ta_noise_kernels_avx512;
#endif
    default:
        return NULL;
    }
}

const struct ta_noise_kernels *ta_noise_kernels(void)
{
    /* ta_simd_level() is cached; the lookup is a switch. */
    return ta_noise_kernels_for(ta_simd_level());
}

double ta_noise_recentre(double x)
{
    if (!(x == x) || x - x != 0)
        return x;
    return x - 289.0 * floor(x / 289.0 + 0.5);
}

int ta_seed_reduce(int seed)
{
    int s = seed % 289;
    return s < 0 ? s + 289 : s;
}

static int wperiod_ok(int wp)
{
    return wp <= 0 || wp > 289 ? 289 : wp;
}

double ta_noise3(double x, double y, double z, int seed)
{
    return 0.5 + 0.5 * snoise3_s_d(x, y, z, seed);
}

float ta_noise3f(float x, float y, float z, int seed)
{
    return 0.5f + 0.5f * snoise3_s_f(x, y, z, seed);
}

double ta_snoise3(double x, double y, double z, int seed)
{
    return snoise3_s_d(x, y, z, seed);
}

float ta_snoise3f(float x, float y, float z, int seed)
{
    return snoise3_s_f(x, y, z, seed);
}

double ta_snoise4(double x, double y, double z, double w, int seed, int wperiod)
{
    return snoise4_s_d(x, y, z, w, ta_seed_reduce(seed), wperiod_ok(wperiod));
}

float ta_snoise4f(float x, float y, float z, float w, int seed, int wperiod)
{
    return snoise4_s_f(x, y, z, w, ta_seed_reduce(seed), wperiod_ok(wperiod));
}

double ta_noise4(double x, double y, double z, double w, int seed, int wperiod)
{
    return 0.5 + 0.5 * ta_snoise4(x, y, z, w, seed, wperiod);
}

float ta_noise4f(float x, float y, float z, float w, int seed, int wperiod)
{
    return 0.5f + 0.5f * ta_snoise4f(x, y, z, w, seed, wperiod);
}

void ta_vnoise3(double x, double y, double z, int seed, double out[3])
{
    if (!out)
        return;
    seed = ta_seed_reduce(seed);
    out[0] = ta_noise3(x, y, z, seed);
    out[1] = ta_noise3(x, y, z, seed + 101);
    out[2] = ta_noise3(x, y, z, seed + 203);
}

void ta_fractal_params_default(struct ta_fractal_params *p)
{
    if (!p)
        return;
    p->octaves = 4;
    p->lacunarity = 2;
    p->gain = 0.5;
    p->seed = 0;
}

int ta_fractal_params_check(const struct ta_fractal_params *p, struct ta_error *err)
{
    if (!p)
        return ta_fail(err, NULL, TA_ERR_INVAL, "fractal parameters: NULL pointer");
    if (!(p->octaves >= 0 && p->octaves <= TA_MAX_OCTAVES))
        return ta_fail(err, NULL, TA_ERR_RANGE, "octaves must lie in [0, %d] (got %g)",
                       TA_MAX_OCTAVES, p->octaves);
    if (!(p->lacunarity > 0 && p->lacunarity <= 16))
        return ta_fail(err, NULL, TA_ERR_RANGE, "lacunarity must lie in (0, 16] (got %g)",
                       p->lacunarity);
    if (!(p->gain >= 0 && p->gain <= 4))
        return ta_fail(err, NULL, TA_ERR_RANGE, "gain must lie in [0, 4] (got %g)", p->gain);
    return 0;
}

double ta_fractal_amplitude(const struct ta_fractal_params *p)
{
    double sum = 0, a = 1;
    int full, k;
    if (ta_fractal_params_check(p, NULL) < 0)
        return NAN;
    full = (int)p->octaves;
    for (k = 0; k < full; k++) {
        sum += a;
        a *= p->gain;
    }
    return sum + (p->octaves - full) * a;
}

static double fractal1(double x, double y, double z, const struct ta_fractal_params *p, int turb)
{
    double out;
    if (ta_fractal_params_check(p, NULL) < 0)
        return NAN;
    fractal_b_d(1, &x, &y, &z, NULL, 289, p->octaves, p->lacunarity, p->gain, p->seed, turb,
                &out);
    return out;
}

double ta_fbm3(double x, double y, double z, const struct ta_fractal_params *p)
{
    return fractal1(x, y, z, p, 0);
}

double ta_turbulence3(double x, double y, double z, const struct ta_fractal_params *p)
{
    return fractal1(x, y, z, p, 1);
}

void ta_snoise3_batch(size_t n, const double *x, const double *y, const double *z, int seed,
                      double *out)
{
    ta_noise_kernels()->snoise3_d(n, x, y, z, ta_seed_reduce(seed), out);
}

void ta_snoise3f_batch(size_t n, const float *x, const float *y, const float *z, int seed,
                       float *out)
{
    ta_noise_kernels()->snoise3_f(n, x, y, z, ta_seed_reduce(seed), out);
}

void ta_snoise4_batch(size_t n, const double *x, const double *y, const double *z,
                      const double *w, int seed, int wperiod, double *out)
{
    ta_noise_kernels()->snoise4_d(n, x, y, z, w, ta_seed_reduce(seed), wperiod_ok(wperiod), out);
}

void ta_snoise4f_batch(size_t n, const float *x, const float *y, const float *z,
                       const float *w, int seed, int wperiod, float *out)
{
    ta_noise_kernels()->snoise4_f(n, x, y, z, w, ta_seed_reduce(seed), wperiod_ok(wperiod), out);
}

void ta_fractal_batch(size_t n, const double *x, const double *y, const double *z,
                      const double *w, int wperiod, double octaves, double lacunarity,
                      double gain, int seed, int turb, double *out)
{
    ta_noise_kernels()->fractal_d(n, x, y, z, w, wperiod_ok(wperiod), octaves, lacunarity, gain,
                                  seed, turb, out);
}

void ta_fractalf_batch(size_t n, const float *x, const float *y, const float *z,
                       const float *w, int wperiod, float octaves, float lacunarity,
                       float gain, int seed, int turb, float *out)
{
    ta_noise_kernels()->fractal_f(n, x, y, z, w, wperiod_ok(wperiod), octaves, lacunarity, gain,
                                  seed, turb, out);
}
