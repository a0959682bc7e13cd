/*
 * noise_api.c: the batched public noise calls and the scalar forms that
 * are written on the internal batched kernels (see include/texanim/noise.h).
 *
 * Every public batched call checks its arguments, then runs the kernels of
 * noise_int.h: directly on the caller's arrays when they are separate,
 * contiguous and apart from the output, else over blocks of BLOCK points
 * gathered on the stack, so a strided or interleaved layout still reaches
 * the same (vectorised) kernels and gives the same bits.
 */
#include <math.h>
#include <stdint.h>

#include "internal.h"
#include "noise_int.h"

/* Points per gathered block: 64 points of four coordinates and three
 * results are under 4 KiB of stack in double. */
#define BLOCK 64

static int kind_is_4d(enum ta_noise_kind kind)
{
    return kind == TA_NOISE_4D || kind == TA_NOISE_SIGNED_4D || kind == TA_NOISE_FBM_4D ||
           kind == TA_NOISE_TURBULENCE_4D;
}

static int kind_is_fractal(enum ta_noise_kind kind)
{
    return kind == TA_NOISE_FBM_3D || kind == TA_NOISE_FBM_4D ||
           kind == TA_NOISE_TURBULENCE_3D || kind == TA_NOISE_TURBULENCE_4D;
}

static int check_params(const struct ta_noise_params *p)
{
    if (!p)
        return TA_ERR_INVAL;
    /* The enum's type is implementation-defined: compare as unsigned so a
     * negative value is refused too. */
    if ((unsigned)p->kind >= (unsigned)TA_NOISE_KIND_COUNT)
        return TA_ERR_INVAL;
    if (p->wperiod < 0 || p->wperiod > TA_NOISE_PERIOD)
        return TA_ERR_RANGE;
    if (kind_is_fractal(p->kind) && ta_fractal_params_check(&p->fractal, NULL) < 0)
        return TA_ERR_RANGE;
    return 0;
}

/* The output stride: nonzero, and the vector kind's three components of a
 * point must not run into the next point. */
static int check_out_stride(ptrdiff_t os, int nv)
{
    if (os == 0 || os < -PTRDIFF_MAX)
        return TA_ERR_INVAL;
    if (nv > 1 && os > -nv && os < nv)
        return TA_ERR_INVAL;
    return 0;
}

/* The n points of stride s (nv elements each) must span fewer than
 * PTRDIFF_MAX bytes, so that every index and byte offset below is exact. */
static int check_extent(size_t n, ptrdiff_t s, int nv, size_t esz)
{
    size_t as = s < 0 ? (size_t)-s : (size_t)s;
    size_t lim = (size_t)PTRDIFF_MAX / esz - (size_t)nv;
    if (as && n - 1 > lim / as)
        return TA_ERR_INVAL;
    return 0;
}

/* Whether writing the output (n points of nv elements, stride sout, from
 * address out) can overwrite the input (stride sin, from in) of a point not
 * yet evaluated. Sets *overlap when the address ranges meet at all.
 * Same strides: output component c of point i lands on the input of point
 * j exactly when d + c = (j - i) s, d the distance in elements; j <= i is
 * harmless since a block's inputs are read before its results are stored.
 * Different strides: any overlap is refused (no exact test is needed for
 * the layouts in use). */
static int check_alias(uintptr_t in, ptrdiff_t sin, uintptr_t out, ptrdiff_t sout, int nv,
                       size_t n, size_t esz, int *overlap)
{
    ptrdiff_t span_in = (ptrdiff_t)(n - 1) * sin, span_out = (ptrdiff_t)(n - 1) * sout;
    uintptr_t in_lo = in - (uintptr_t)(span_in < 0 ? -span_in : 0) * esz;
    uintptr_t in_hi = in + ((uintptr_t)(span_in > 0 ? span_in : 0) + 1) * esz;
    uintptr_t out_lo = out - (uintptr_t)(span_out < 0 ? -span_out : 0) * esz;
    uintptr_t out_hi = out + ((uintptr_t)(span_out > 0 ? span_out : 0) + (uintptr_t)nv) * esz;
    ptrdiff_t diff, d;
    int c;
    if (in_hi <= out_lo || out_hi <= in_lo)
        return 0;
    *overlap = 1;
    if (sin != sout)
        return TA_ERR_INVAL;
    diff = out >= in ? (ptrdiff_t)(out - in) : -(ptrdiff_t)(in - out);
    if (diff % (ptrdiff_t)esz != 0)
        return TA_ERR_INVAL;
    d = diff / (ptrdiff_t)esz;
    for (c = 0; c < nv; c++) {
        ptrdiff_t t = d + c, k;
        if (t % sin != 0)
            continue;
        k = t / sin;
        if (k > 0 && (size_t)k < n)
            return TA_ERR_INVAL;
    }
    return 0;
}

#define REAL double
#define SFX _d
#define LIT(x) x
#define PTS struct ta_points
#define SN3B ta_snoise3_batch
#define SN4B ta_snoise4_batch
#define FRACB ta_fractal_batch
#include "noise_api_tmpl.h"
#undef REAL
#undef SFX
#undef LIT
#undef PTS
#undef SN3B
#undef SN4B
#undef FRACB

#define REAL float
#define SFX _f
#define LIT(x) x##f
#define PTS struct ta_pointsf
#define SN3B ta_snoise3f_batch
#define SN4B ta_snoise4f_batch
#define FRACB ta_fractalf_batch
#include "noise_api_tmpl.h"
#undef REAL
#undef SFX
#undef LIT
#undef PTS
#undef SN3B
#undef SN4B
#undef FRACB

void ta_noise_params_default(struct ta_noise_params *p)
{
    if (!p)
        return;
    p->kind = TA_NOISE_3D;
    p->seed = 0;
    p->wperiod = 0;
    ta_fractal_params_default(&p->fractal);
}

int ta_noise_points(const struct ta_noise_params *p, const struct ta_points *pts, double *out,
                    ptrdiff_t out_stride)
{
    return run_d(p, pts, out, out_stride);
}

int ta_noise_pointsf(const struct ta_noise_params *p, const struct ta_pointsf *pts,
                     float *out, ptrdiff_t out_stride)
{
    return run_f(p, pts, out, out_stride);
}

/* ---- the contiguous shorthands ---- */

static void soa_d(struct ta_points *pts, size_t n, const double *x, const double *y,
                  const double *z, const double *w)
{
    pts->n = n;
    pts->x = x, pts->y = y, pts->z = z, pts->w = w;
    pts->x_stride = pts->y_stride = pts->z_stride = pts->w_stride = 1;
}

static void soa_f(struct ta_pointsf *pts, size_t n, const float *x, const float *y,
                  const float *z, const float *w)
{
    pts->n = n;
    pts->x = x, pts->y = y, pts->z = z, pts->w = w;
    pts->x_stride = pts->y_stride = pts->z_stride = pts->w_stride = 1;
}

int ta_noise3_batch(size_t n, const double *x, const double *y, const double *z, int seed,
                    double *out)
{
    struct ta_noise_params p;
    struct ta_points pts;
    ta_noise_params_default(&p);
    p.seed = seed;
    soa_d(&pts, n, x, y, z, NULL);
    return run_d(&p, &pts, out, 1);
}

int ta_noise3f_batch(size_t n, const float *x, const float *y, const float *z, int seed,
                     float *out)
{
    struct ta_noise_params p;
    struct ta_pointsf pts;
    ta_noise_params_default(&p);
    p.seed = seed;
    soa_f(&pts, n, x, y, z, NULL);
    return run_f(&p, &pts, out, 1);
}

int ta_noise4_batch(size_t n, const double *x, const double *y, const double *z,
                    const double *w, int seed, int wperiod, double *out)
{
    struct ta_noise_params p;
    struct ta_points pts;
    ta_noise_params_default(&p);
    p.kind = TA_NOISE_4D;
    p.seed = seed;
    p.wperiod = wperiod;
    soa_d(&pts, n, x, y, z, w);
    return run_d(&p, &pts, out, 1);
}

int ta_noise4f_batch(size_t n, const float *x, const float *y, const float *z, const float *w,
                     int seed, int wperiod, float *out)
{
    struct ta_noise_params p;
    struct ta_pointsf pts;
    ta_noise_params_default(&p);
    p.kind = TA_NOISE_4D;
    p.seed = seed;
    p.wperiod = wperiod;
    soa_f(&pts, n, x, y, z, w);
    return run_f(&p, &pts, out, 1);
}

int ta_fbm3_batch(size_t n, const double *x, const double *y, const double *z,
                  const struct ta_fractal_params *fp, double *out)
{
    struct ta_noise_params p;
    struct ta_points pts;
    if (!fp)
        return TA_ERR_INVAL;
    ta_noise_params_default(&p);
    p.kind = TA_NOISE_FBM_3D;
    p.fractal = *fp;
    soa_d(&pts, n, x, y, z, NULL);
    return run_d(&p, &pts, out, 1);
}

int ta_fbm3f_batch(size_t n, const float *x, const float *y, const float *z,
                   const struct ta_fractal_params *fp, float *out)
{
    struct ta_noise_params p;
    struct ta_pointsf pts;
    if (!fp)
        return TA_ERR_INVAL;
    ta_noise_params_default(&p);
    p.kind = TA_NOISE_FBM_3D;
    p.fractal = *fp;
    soa_f(&pts, n, x, y, z, NULL);
    return run_f(&p, &pts, out, 1);
}

/* ---- scalar forms on the batched kernels (one point), so scalar and
 * batched results are the same code ---- */

void ta_vnoise3f(float x, float y, float z, int seed, float out[3])
{
    if (!out)
        return;
    seed = ta_seed_reduce(seed);
    out[0] = ta_noise3f(x, y, z, seed);
    out[1] = ta_noise3f(x, y, z, seed + 101);
    out[2] = ta_noise3f(x, y, z, seed + 203);
}

static double fractal1(double x, double y, double z, const double *w, int wperiod,
                       const struct ta_fractal_params *p, int turb)
{
    double out;
    if (ta_fractal_params_check(p, NULL) < 0)
        return NAN;
    ta_fractal_batch(1, &x, &y, &z, w, wperiod, p->octaves, p->lacunarity, p->gain, p->seed,
                     turb, &out);
    return out;
}

static float fractal1f(float x, float y, float z, const float *w, int wperiod,
                       const struct ta_fractal_params *p, int turb)
{
    float out;
    if (ta_fractal_params_check(p, NULL) < 0)
        return NAN;
    ta_fractalf_batch(1, &x, &y, &z, w, wperiod, (float)p->octaves, (float)p->lacunarity,
                      (float)p->gain, p->seed, turb, &out);
    return out;
}

double ta_fbm4(double x, double y, double z, double w, int wperiod,
               const struct ta_fractal_params *p)
{
    return fractal1(x, y, z, &w, wperiod, p, 0);
}

double ta_turbulence4(double x, double y, double z, double w, int wperiod,
                      const struct ta_fractal_params *p)
{
    return fractal1(x, y, z, &w, wperiod, p, 1);
}

float ta_fbm3f(float x, float y, float z, const struct ta_fractal_params *p)
{
    return fractal1f(x, y, z, NULL, 0, p, 0);
}

float ta_turbulence3f(float x, float y, float z, const struct ta_fractal_params *p)
{
    return fractal1f(x, y, z, NULL, 0, p, 1);
}

float ta_fbm4f(float x, float y, float z, float w, int wperiod,
               const struct ta_fractal_params *p)
{
    return fractal1f(x, y, z, &w, wperiod, p, 0);
}

float ta_turbulence4f(float x, float y, float z, float w, int wperiod,
                      const struct ta_fractal_params *p)
{
    return fractal1f(x, y, z, &w, wperiod, p, 1);
}
