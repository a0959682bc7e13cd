/*
 * noise.h: the reference gradient noise and the fractal sums built on it.
 *
 * The noise is lattice gradient noise (Perlin's improved-noise gradients and
 * quintic fade) whose lattice hash is the permutation polynomial
 *     perm(v) = ((34 v + 10) v) mod 289
 * chained over the lattice coordinates reduced mod 289:
 *     h = perm(perm(perm(ix) + iy) + iz)          (4-D: ... + iw)
 * Every hash stage receives an integer in 0..577, so the hash is computed
 * exactly in IEEE single precision, in double, and with integers; the C code
 * uses integers (same values, fewer instructions). The gradient of a corner
 * is entry (h mod 16) of Perlin's 16-entry set (3-D) or (h mod 32) of the
 * 32 edge directions of the 4-cube (4-D): exact small-integer arithmetic, no
 * `fract(h/7)` ties.
 *
 * Ranges (proven, no clamp): the unscaled 3-D sum n satisfies |n| <= B3 with
 * B3 < 1.0417 and the 4-D one |n| <= B4 < 1.5625 (the tests check the bound
 * over every gradient assignment in the library's tests). The signed noise is
 * s = 0.96 n (3-D) or s = 0.64 n (4-D), in [-1,1], and the noise is
 * 0.5 + 0.5 s, in [0,1]; it is exactly 0.5 at every lattice point. Observed
 * over a million random points: 3-D noise 0.04..0.97, 4-D 0.17..0.85, mean 0.5
 * (the bound needs an adversarial hash). A NaN or infinite coordinate is
 * treated as the lattice origin of its axis.
 *
 * The seed is an integer added to every lattice coordinate before the
 * reduction: seeds that differ by a multiple of 289 give the same noise.
 * The noise has period 289 along every axis.
 *
 * All functions are pure, thread-safe and allocation-free. The float forms
 * run the same operations in single precision; their hash and gradient
 * choices equal the double forms' exactly (tested), the rest differs by
 * rounding only (below 2e-6 for |coordinates| < 1000).
 */
#ifndef TEXANIM_NOISE_H
#define TEXANIM_NOISE_H

#include <stddef.h>

#include "texanim/common.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The period of the lattice hash, along every axis. */
#define TA_NOISE_PERIOD 289
/* The largest octave count the fractal sums accept. */
#define TA_MAX_OCTAVES 16

/* 3-D noise in [0,1]; 0.5 at integer points. */
TA_API double ta_noise3(double x, double y, double z, int seed);
TA_API float ta_noise3f(float x, float y, float z, int seed);

/* 4-D noise in [0,1], for a 3-D texture that evolves in place along w.
 * `wperiod` in 1..289 makes the noise periodic in w with that integer period
 * (0 means the lattice period 289); used for seamless loops. */
TA_API double ta_noise4(double x, double y, double z, double w, int seed, int wperiod);
TA_API float ta_noise4f(float x, float y, float z, float w, int seed, int wperiod);

/* Lattice-aligned re-centring: x - 289 round(x / 289), in [-144.5, 144.5].
 * The noise has period 289 along every axis, so for |x| < 2^52 (where the
 * subtraction is exact) the noise at the re-centred coordinate equals the
 * noise at x exactly, while a float evaluation of it keeps its precision.
 * For fractal sums it applies to the constant offset when the lacunarity is
 * a whole number (octave i sees lacunarity^i times it). */
TA_API double ta_noise_recentre(double x);

/* Signed noise 2*noise - 1, in [-1,1]; 0 at integer points. */
TA_API double ta_snoise3(double x, double y, double z, int seed);

/* Vector noise: three independent noises in [0,1] (seeds s, s+101, s+203
 * with s the seed reduced to 0..288), one per component. */
TA_API void ta_vnoise3(double x, double y, double z, int seed, double out[3]);

/* Parameters of a fractal sum. Octave i (0-based) samples the noise at
 * P * lacunarity^i with seed + i and weight gain^i; a fractional octave
 * count adds the last octave with weight scaled by the fraction, so the sum
 * is continuous in `octaves`. */
struct ta_fractal_params {
    double octaves;    /* 0..TA_MAX_OCTAVES, fractional allowed; default 4 */
    double lacunarity; /* > 0; default 2 */
    double gain;       /* >= 0; default 0.5 */
    int seed;          /* default 0 */
};
TA_API void ta_fractal_params_default(struct ta_fractal_params *p);
/* Checks a parameter set; returns 0 or TA_ERR_RANGE (and fills err). */
TA_API int ta_fractal_params_check(const struct ta_fractal_params *p, struct ta_error *err);

/* The largest value the sums below can reach: sum of the octave weights. */
TA_API double ta_fractal_amplitude(const struct ta_fractal_params *p);

/* fBm: sum of weighted signed noise, in [-A, A] with A = ta_fractal_amplitude(). */
TA_API double ta_fbm3(double x, double y, double z, const struct ta_fractal_params *p);
/* Turbulence: sum of weighted |signed noise|, in [0, A]. */
TA_API double ta_turbulence3(double x, double y, double z, const struct ta_fractal_params *p);

/* Batched forms: evaluate n points given as separate coordinate arrays
 * (structure of arrays) into out[0..n-1]. Bit-identical to the scalar forms.
 * Arrays must not overlap `out`. */
TA_API void ta_noise3_batch(size_t n, const double *x, const double *y, const double *z,
                            int seed, double *out);
TA_API void ta_noise3f_batch(size_t n, const float *x, const float *y, const float *z,
                             int seed, float *out);
TA_API void ta_fbm3_batch(size_t n, const double *x, const double *y, const double *z,
                          const struct ta_fractal_params *p, double *out);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_NOISE_H */
