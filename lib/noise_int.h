/*
 * noise_int.h: internal noise entry points used by the evaluator.
 */
#ifndef TA_NOISE_INT_H
#define TA_NOISE_INT_H

#include <stddef.h>

#include "texanim/noise.h"

/* Signed noise s in [-1,1] (s = TA_SNOISE*_SCALE * n; noise = 0.5 + 0.5 s). */
#define TA_SNOISE3_SCALE 0.96
#define TA_SNOISE4_SCALE 0.64

/* The mean of |s| over space, for turbulence octaves cut at the pixel
 * footprint (their average over a pixel): measured over 2e7 random points
 * of one period for seeds 0, 1, 2 (0.21143 and 0.15252, standard error
 * 3e-5; tests/test_noise.c checks them). The mean of s is 0 (|mean| < 2e-4). */
#define TA_SNOISE3_MEAN_ABS 0.21143
#define TA_SNOISE4_MEAN_ABS 0.15252

/* Batched signed noises (out = s). wperiod as in ta_noise4 (0 = 289). */
void ta_snoise3_batch(size_t n, const double *x, const double *y, const double *z, int seed,
                      double *out);
void ta_snoise3f_batch(size_t n, const float *x, const float *y, const float *z, int seed,
                       float *out);
void ta_snoise4_batch(size_t n, const double *x, const double *y, const double *z,
                      const double *w, int seed, int wperiod, double *out);
void ta_snoise4f_batch(size_t n, const float *x, const float *y, const float *z,
                       const float *w, int seed, int wperiod, float *out);

/* Batched fractal sums; `turb` selects |s| per octave. The parameters are
 * assumed checked. `w` may be NULL for the 3-D form. */
void ta_fractal_batch(size_t n, const double *x, const double *y, const double *z,
                      const double *w, int wperiod, double octaves, double lacunarity,
                      double gain, int seed, int turb, double *out);
void ta_fractalf_batch(size_t n, const float *x, const float *y, const float *z,
                       const float *w, int wperiod, float octaves, float lacunarity,
                       float gain, int seed, int turb, float *out);

/* Scalar signed noises. */
double ta_snoise4(double x, double y, double z, double w, int seed, int wperiod);
float ta_snoise3f(float x, float y, float z, int seed);
float ta_snoise4f(float x, float y, float z, float w, int seed, int wperiod);

/* Reduces a seed to 0..288. */
int ta_seed_reduce(int seed);

#endif /* TA_NOISE_INT_H */
