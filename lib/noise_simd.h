/*
 * noise_simd.h: the batched noise kernels of one SIMD path (lib/cpu.h).
 *
 * lib/noise_simd_path.c is compiled once per x86 vector path (AVX2,
 * AVX-512) with that path's flags and fills one table; the portable path is
 * the scalar reference. noise.c holds the reference table and picks
 * the table of ta_simd_level() for the entry points of noise_int.h. Every
 * table gives the bits of the reference (tests/test_noise_simd.c compares
 * them with memcmp).
 *
 * seedm is a seed already reduced to 0..288, wp a w period in 1..289.
 */
#ifndef TA_NOISE_SIMD_H
#define TA_NOISE_SIMD_H

#include <stddef.h>

#include "cpu.h"

struct ta_noise_kernels {
    void (*snoise3_d)(size_t n, const double *x, const double *y, const double *z, int seedm,
                      double *out);
    void (*snoise3_f)(size_t n, const float *x, const float *y, const float *z, int seedm,
                      float *out);
    void (*snoise4_d)(size_t n, const double *x, const double *y, const double *z,
                      const double *w, int seedm, int wp, double *out);
    void (*snoise4_f)(size_t n, const float *x, const float *y, const float *z, const float *w,
                      int seedm, int wp, float *out);
    /* As ta_fractal_batch (seed not reduced, parameters checked). */
    void (*fractal_d)(size_t n, const double *x, const double *y, const double *z,
                      const double *w, int wp, double octaves, double lac, double gain,
                      int seed, int turb, double *out);
    void (*fractal_f)(size_t n, const float *x, const float *y, const float *z, const float *w,
                      int wp, float octaves, float lac, float gain, int seed, int turb,
                      float *out);
};

/* The scalar reference (noise_tmpl.h). */
const struct ta_noise_kernels *ta_noise_kernels_ref(void);
/* The table of a path; NULL when this build lacks the path or this CPU
 * cannot run it (ta_simd_supported). */
const struct ta_noise_kernels *ta_noise_kernels_for(enum ta_simd level);
/* The table of ta_simd_level(). */
const struct ta_noise_kernels *ta_noise_kernels(void);

/* The reference split of one coordinate (noise_tmpl.h), for the lanes the
 * vector kernels leave to it (huge, infinite or NaN coordinates). */
void ta_noise_split_d(double v, int seedm, int *cell, double *frac);
void ta_noise_split_f(float v, int seedm, int *cell, float *frac);
void ta_noise_split_w_d(double v, int seedm, int wp, int *cell, int *cell1, double *frac);
void ta_noise_split_w_f(float v, int seedm, int wp, int *cell, int *cell1, float *frac);

/* The tables of the vector paths (noise_simd_path.c, one object per
 * path). */
#if defined(TA_HAVE_X86_PATHS)
extern const struct ta_noise_kernels ta_noise_kernels_avx2;
extern const struct ta_noise_kernels ta_noise_kernels_avx512;
#endif

#endif /* TA_NOISE_SIMD_H */
