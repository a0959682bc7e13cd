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
 * The scalar forms return their value and cannot fail: a fractal sum with
 * NULL or out-of-range parameters is NaN, and ta_vnoise3() with a NULL
 * `out` writes nothing (it stays void: its only failure is a programming
 * error that an error code would not make safer). The batched calls, which
 * take pointers, counts and strides, return 0 or a TA_ERR_* code.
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

/* More scalar forms, for the kinds the batched calls below cover; each is
 * bit-identical to the batched call of its kind at the same point. */

/* Signed 4-D noise 2*noise4 - 1, in [-1,1]; wperiod as in ta_noise4. */
TA_API double ta_snoise4(double x, double y, double z, double w, int seed, int wperiod);
/* Single-precision signed noises. */
TA_API float ta_snoise3f(float x, float y, float z, int seed);
TA_API float ta_snoise4f(float x, float y, float z, float w, int seed, int wperiod);
/* Single-precision vector noise (the seeds of ta_vnoise3). Writes nothing
 * when out is NULL. */
TA_API void ta_vnoise3f(float x, float y, float z, int seed, float out[3]);

/* 4-D fractal sums: octave i samples the 4-D noise at (x,y,z,w) * lacunarity^i
 * with seed + i, the w period `wperiod` as in ta_noise4 (so the loop stays
 * seamless only for the octaves whose lacunarity^i * wperiod is whole). */
TA_API double ta_fbm4(double x, double y, double z, double w, int wperiod,
                      const struct ta_fractal_params *p);
TA_API double ta_turbulence4(double x, double y, double z, double w, int wperiod,
                             const struct ta_fractal_params *p);

/* Single-precision fractal sums. The parameters stay double; the sums use
 * them rounded to float. NaN when p is NULL or fails ta_fractal_params_check,
 * like the double forms. */
TA_API float ta_fbm3f(float x, float y, float z, const struct ta_fractal_params *p);
TA_API float ta_turbulence3f(float x, float y, float z, const struct ta_fractal_params *p);
TA_API float ta_fbm4f(float x, float y, float z, float w, int wperiod,
                      const struct ta_fractal_params *p);
TA_API float ta_turbulence4f(float x, float y, float z, float w, int wperiod,
                             const struct ta_fractal_params *p);

/*
 * Batched evaluation.
 *
 * The batched calls evaluate many points in one call, through the same
 * kernels as the scalar forms: every result is bit-identical to the scalar
 * form of its kind at the same point (tested), whatever the layout, the
 * count or the block boundaries. They return 0 or a negative TA_ERR_* code
 * and check every argument before writing anything, so on failure `out` is
 * untouched:
 *   TA_ERR_INVAL  a NULL pointer (params, points, or, with n > 0, a
 *                 coordinate array the kind reads or out), an unknown kind,
 *                 a zero output stride, a vector output stride below 3 in
 *                 magnitude, a stride or count whose extent overflows
 *                 ptrdiff_t, or an output that overwrites an input it still
 *                 needs (below);
 *   TA_ERR_RANGE  fractal parameters that fail ta_fractal_params_check, or
 *                 wperiod outside 0..289 (the scalar forms map such a
 *                 wperiod to 289; the batched ones refuse it).
 * With n = 0 nothing is read or written and the arrays may be NULL; the
 * parameters and strides are still checked.
 *
 * Aliasing: the output may share storage with the inputs as long as no
 * result overwrites the input of a later point. In place (out == x with
 * x's stride) and a value member of the records holding x, y and z (e.g.
 * records {x, y, z, v}, out = &rec[0].v, all strides 4) are accepted; so is
 * a vector noise written over the x, y, z it came from. The check is exact
 * when the output and the input have the same stride; an input with another
 * stride (a broadcast one included) must not overlap the output's address
 * range at all. Anything else returns TA_ERR_INVAL.
 *
 * Like the scalar forms these are pure, thread-safe and allocation-free
 * (blocks of 64 points on the stack).
 */

/* What a batched call evaluates at each point: the scalar form named. */
enum ta_noise_kind {
    TA_NOISE_3D = 0,          /* ta_noise3: in [0,1]; reads x, y, z */
    TA_NOISE_4D,              /* ta_noise4: in [0,1]; reads x, y, z, w; wperiod */
    TA_NOISE_SIGNED_3D,       /* ta_snoise3: in [-1,1] */
    TA_NOISE_SIGNED_4D,       /* ta_snoise4: in [-1,1]; wperiod */
    TA_NOISE_VECTOR_3D,       /* ta_vnoise3: three values per point, see out_stride */
    TA_NOISE_FBM_3D,          /* ta_fbm3: uses `fractal` */
    TA_NOISE_FBM_4D,          /* ta_fbm4: uses `fractal` and wperiod */
    TA_NOISE_TURBULENCE_3D,   /* ta_turbulence3: uses `fractal` */
    TA_NOISE_TURBULENCE_4D,   /* ta_turbulence4: uses `fractal` and wperiod */
    TA_NOISE_KIND_COUNT       /* the number of kinds; not a kind */
};

/* What to evaluate. Fill with ta_noise_params_default(), then set what the
 * kind uses; the rest is ignored except for the range checks. */
struct ta_noise_params {
    enum ta_noise_kind kind;   /* default TA_NOISE_3D */
    int seed;                  /* the seed of the non-fractal kinds; default 0
                                * (the fractal kinds use fractal.seed) */
    int wperiod;               /* the w period of the 4-D kinds, 0..289, 0 meaning
                                * 289 (see ta_noise4); checked for every kind;
                                * default 0 */
    struct ta_fractal_params fractal; /* the fractal kinds' octaves, lacunarity,
                                       * gain and seed; checked only for them;
                                       * default ta_fractal_params_default() */
};
/* Fills p with the defaults above; does nothing when p is NULL. */
TA_API void ta_noise_params_default(struct ta_noise_params *p);

/* Where the points are: coordinate c of point i (0 <= i < n) is
 * c[i * c_stride]. Strides count elements, not bytes; they may differ per
 * coordinate and be negative. Separate arrays (SoA): every stride 1.
 * Interleaved xyz records (AoS): x = &rec[0].x, y = &rec[0].y, ...,
 * every stride sizeof rec[0] / sizeof(double). A zero stride repeats one
 * value for every point (a fixed w for a 4-D slice, say); it does NOT mean
 * "packed" as in OpenGL, so a zero-filled struct reads point 0 n times. */
struct ta_points {
    size_t n;                  /* the number of points */
    const double *x;           /* point 0's x */
    const double *y;           /* point 0's y */
    const double *z;           /* point 0's z */
    const double *w;           /* point 0's w; read by the 4-D kinds only
                                * (may be NULL for the others) */
    ptrdiff_t x_stride;        /* elements from one point's x to the next's */
    ptrdiff_t y_stride;        /* likewise for y */
    ptrdiff_t z_stride;        /* likewise for z */
    ptrdiff_t w_stride;        /* likewise for w (ignored by the 3-D kinds) */
};

/* The same in single precision. */
struct ta_pointsf {
    size_t n;                  /* the number of points */
    const float *x;            /* point 0's x */
    const float *y;            /* point 0's y */
    const float *z;            /* point 0's z */
    const float *w;            /* point 0's w; 4-D kinds only */
    ptrdiff_t x_stride;        /* elements from one point's x to the next's */
    ptrdiff_t y_stride;        /* likewise for y */
    ptrdiff_t z_stride;        /* likewise for z */
    ptrdiff_t w_stride;        /* likewise for w */
};

/* Evaluates the kind p->kind at the n points of pts: the result of point i
 * goes to out[i * out_stride] (out_stride in elements, nonzero, may be
 * negative). The vector kind writes its three components to
 * out[i * out_stride + 0, 1, 2], so |out_stride| >= 3 (3: packed xyz
 * triples); for three separate arrays, run TA_NOISE_3D with the seeds s,
 * s + 101 and s + 203 (s = seed reduced to 0..288), which is the same noise.
 * Returns 0 or a TA_ERR_* code (see "Batched evaluation"). The double form
 * matches the double scalar forms, the float form the float ones
 * (ta_noise3f, ta_noise4f, ta_snoise3f, ta_snoise4f, ta_vnoise3f, ta_fbm3f,
 * ta_fbm4f, ta_turbulence3f, ta_turbulence4f). */
TA_API int ta_noise_points(const struct ta_noise_params *p, const struct ta_points *pts,
                           double *out, ptrdiff_t out_stride);
TA_API int ta_noise_pointsf(const struct ta_noise_params *p, const struct ta_pointsf *pts,
                            float *out, ptrdiff_t out_stride);

/* Shorthands for separate contiguous arrays (all strides 1): out[i] for
 * point (x[i], y[i], z[i][, w[i]]). Same checks and codes as
 * ta_noise_points; they equal ta_noise3, ta_noise3f, ta_noise4, ta_noise4f,
 * ta_fbm3 and ta_fbm3f. The fBm forms take the seed from p->seed. */
TA_API int ta_noise3_batch(size_t n, const double *x, const double *y, const double *z,
                           int seed, double *out);
TA_API int ta_noise3f_batch(size_t n, const float *x, const float *y, const float *z,
                            int seed, float *out);
TA_API int ta_noise4_batch(size_t n, const double *x, const double *y, const double *z,
                           const double *w, int seed, int wperiod, double *out);
TA_API int ta_noise4f_batch(size_t n, const float *x, const float *y, const float *z,
                            const float *w, int seed, int wperiod, float *out);
TA_API int ta_fbm3_batch(size_t n, const double *x, const double *y, const double *z,
                         const struct ta_fractal_params *p, double *out);
TA_API int ta_fbm3f_batch(size_t n, const float *x, const float *y, const float *z,
                          const struct ta_fractal_params *p, float *out);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_NOISE_H */
