/*
 * noise_avx512_tmpl.h: the batched signed 3-D noise written with AVX-512
 * intrinsics, in double and in float, 16 points per step. Included by
 * noise_simd_path.c on the AVX-512 path only (it needs AVX-512 F and DQ);
 * the generic vector code of noise_simd_tmpl.h keeps the other kernels.
 *
 * Why by hand: with GCC's vector extensions, 16 double lanes are two
 * registers per value, and GCC 12 spills most of them; here each step is
 * the instruction the path has (floor by roundscale, the gradient by a
 * 16-entry register permute, masked loads for the tail).
 *
 * Bit identity with the reference (noise_tmpl.h), step by step:
 * - split: floor(v) by roundscale, frac = v - (floor(v) + 0); the + 0 turns
 *   the -0 that floor gives for v = -0 into +0, so that frac is v - 0 = -0
 *   as in the reference (v - (REAL)0). For |v| < 2^31 (double) or < 2^23
 *   (float) every step is exact; other lanes (huge, infinite, NaN) go to
 *   the reference split.
 * - cells: not reduced to 0..288 but to some c = floor(v) + seed - 289 q
 *   with q = round((floor(v) + seed) / 289) from one multiply: exact in
 *   double, at most one off in float, so c lies in [-145, 145]. The hash is
 *   a polynomial mod 289, so any representative of the cell gives the same
 *   hash.
 * - the hash: perm(v) = ((34 v + 10) v) mod 289 in float. Every input here
 *   lies in [-291, 578] (a cell or a hash in [-145, 145], plus a cell and
 *   1; a reference cell is 0..288), where t = (34 v + 10) v <= 11366372 <
 *   2^24 is exact; q = round(t * fl(1/289)) is within 0.0043 of t / 289, so
 *   at most one off round(t / 289), and r = t - 289 q (exact, so a fused
 *   multiply-add is exact too) lies in [-145, 145] and is congruent to t.
 *   Only the last stage needs the value mod 16 of r mod 289: r + 289 when
 *   r < 0, and 289 = 1 mod 16, so the table index is r + 1 there (the
 *   permutes read the low 4 bits of a two's-complement integer).
 * - gradients: grad3_tab[h & 15] read from registers (the components +-1
 *   and +0 as in the reference). g0 x + g1 y + g2 z as
 *   fma(g2, z, fma(g1, y, g0 * x)): every product is exact (g is +-1 or +0),
 *   so each fused step rounds the same sum the reference rounds, with the
 *   same sign of zero.
 * - fade, lerp and the final scale: the reference's operations in its
 *   order, unfused.
 *
 * Double lanes: the 16 points are two vectors of 8 doubles (points 0..7,
 * 8..15); the float hash vector holds them interleaved (lane 2k point k,
 * lane 2k + 1 point 8 + k), so that the hash as 64-bit lanes has point k's
 * index in its low bits and, shifted right by 32, point 8 + k's.
 */
#include <immintrin.h>

#define A5_RN (_MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)
#define A5_FLOOR (_MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)

/* perm(v) up to a multiple of 289, in [-145, 145] (see the top). */
static inline __attribute__((always_inline)) __m512 a5_perm(__m512 v)
{
    __m512 t = _mm512_mul_ps(_mm512_fmadd_ps(v, _mm512_set1_ps(34.0f), _mm512_set1_ps(10.0f)), v);
    __m512 q = _mm512_roundscale_ps(_mm512_mul_ps(t, _mm512_set1_ps(1.0f / 289.0f)), A5_RN);
    return _mm512_fnmadd_ps(q, _mm512_set1_ps(289.0f), t);
}

/* The gradient table index of the last stage: perm(v) mod 289 mod 16 in
 * the low 4 bits. */
static inline __attribute__((always_inline)) __m512i a5_perm_idx(__m512 v)
{
    __m512i r = _mm512_cvtps_epi32(a5_perm(v));
    return _mm512_sub_epi32(r, _mm512_srai_epi32(r, 31));
}

/* The eight last-stage indices of a cell (X, Y, Z as floats). */
struct a5_hash {
    __m512i h[8]; /* corners 000 100 010 110 001 101 011 111 */
};

static inline __attribute__((always_inline)) void a5_hash3(__m512 X, __m512 Y, __m512 Z,
                                                           struct a5_hash *o)
{
    const __m512 one = _mm512_set1_ps(1.0f);
    __m512 Y1 = _mm512_add_ps(Y, one), Z1 = _mm512_add_ps(Z, one);
    __m512 a = a5_perm(X), b = a5_perm(_mm512_add_ps(X, one));
    __m512 aa = a5_perm(_mm512_add_ps(a, Y)), ab = a5_perm(_mm512_add_ps(a, Y1));
    __m512 ba = a5_perm(_mm512_add_ps(b, Y)), bb = a5_perm(_mm512_add_ps(b, Y1));
    o->h[0] = a5_perm_idx(_mm512_add_ps(aa, Z));
    o->h[1] = a5_perm_idx(_mm512_add_ps(ba, Z));
    o->h[2] = a5_perm_idx(_mm512_add_ps(ab, Z));
    o->h[3] = a5_perm_idx(_mm512_add_ps(bb, Z));
    o->h[4] = a5_perm_idx(_mm512_add_ps(aa, Z1));
    o->h[5] = a5_perm_idx(_mm512_add_ps(ba, Z1));
    o->h[6] = a5_perm_idx(_mm512_add_ps(ab, Z1));
    o->h[7] = a5_perm_idx(_mm512_add_ps(bb, Z1));
}

/* The components of grad3_tab (noise_tmpl.h), entry k in lane k. */
#define A5_GX 1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 1, 0, -1, 0
#define A5_GY 1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1
#define A5_GZ 0, 0, 0, 0, 1, 1, -1, -1, 1, 1, -1, -1, 0, 1, 0, -1

/* ---- double ---- */

struct a5_gtab_d {
    __m512d x0, x1, y0, y1, z0, z1; /* entries 0..7 and 8..15 */
};

static inline __attribute__((always_inline)) __m512d a5_dot_d(const struct a5_gtab_d *g,
                                                             __m512i idx, __m512d x, __m512d y,
                                                             __m512d z)
{
    __m512d gx = _mm512_permutex2var_pd(g->x0, idx, g->x1);
    __m512d gy = _mm512_permutex2var_pd(g->y0, idx, g->y1);
    __m512d gz = _mm512_permutex2var_pd(g->z0, idx, g->z1);
    return _mm512_fmadd_pd(gz, z, _mm512_fmadd_pd(gy, y, _mm512_mul_pd(gx, x)));
}

static inline __attribute__((always_inline)) __m512d a5_fade_d(__m512d t)
{
    __m512d p = _mm512_sub_pd(_mm512_mul_pd(t, _mm512_set1_pd(6.0)), _mm512_set1_pd(15.0));
    p = _mm512_add_pd(_mm512_mul_pd(t, p), _mm512_set1_pd(10.0));
    return _mm512_mul_pd(_mm512_mul_pd(_mm512_mul_pd(t, t), t), p);
}

static inline __attribute__((always_inline)) __m512d a5_lerp_d(__m512d t, __m512d a, __m512d b)
{
    return _mm512_add_pd(a, _mm512_mul_pd(t, _mm512_sub_pd(b, a)));
}

/* Splits 8 coordinates: the fraction, and the cell (any representative,
 * see the top) as floats in a 256-bit vector. */
static inline __attribute__((always_inline)) __m256 a5_split8_d(__m512d v, double seedm,
                                                               __m512d *frac, __mmask8 *in)
{
    __m512d fl = _mm512_roundscale_pd(v, A5_FLOOR);
    __m512d c = _mm512_add_pd(fl, _mm512_set1_pd(seedm));
    __m512d q = _mm512_roundscale_pd(_mm512_mul_pd(c, _mm512_set1_pd(1.0 / 289.0)), A5_RN);
    *in = _mm512_cmp_pd_mask(_mm512_abs_pd(v), _mm512_set1_pd(2147483648.0), _CMP_LT_OQ);
    *frac = _mm512_sub_pd(v, _mm512_add_pd(fl, _mm512_setzero_pd()));
    return _mm512_cvtpd_ps(_mm512_fnmadd_pd(q, _mm512_set1_pd(289.0), c));
}

/* The lanes a5_split8_d left (mask bit clear) from the reference split. */
static __attribute__((noinline)) void a5_split_fix_d(__m512d v, __mmask8 in, int seedm,
                                                     __m512d *frac, __m256 *cell)
{
    double vv[8], ff[8];
    float cc[8];
    int k;
    _mm512_storeu_pd(vv, v);
    _mm512_storeu_pd(ff, *frac);
    _mm256_storeu_ps(cc, *cell);
    for (k = 0; k < 8; k++) {
        if (!((in >> k) & 1)) {
            int c;
            ta_noise_split_d(vv[k], seedm, &c, &ff[k]);
            cc[k] = (float)c;
        }
    }
    *frac = _mm512_loadu_pd(ff);
    *cell = _mm256_loadu_ps(cc);
}

/* Two 8-lane cell vectors interleaved into one 16-lane vector. */
static inline __attribute__((always_inline)) __m512 a5_weave(__m256 lo, __m256 hi)
{
    const __m512i ix = _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
    return _mm512_permutex2var_ps(_mm512_castps256_ps512(lo), ix, _mm512_castps256_ps512(hi));
}

/* The noise of 8 points from their fractions and the 8 corner indices. */
static inline __attribute__((always_inline)) __m512d a5_blend_d(const struct a5_gtab_d *g,
                                                               const __m512i *h, __m512d fx,
                                                               __m512d fy, __m512d fz)
{
    const __m512d one = _mm512_set1_pd(1.0);
    __m512d gx = _mm512_sub_pd(fx, one), gy = _mm512_sub_pd(fy, one), gz = _mm512_sub_pd(fz, one);
    __m512d u = a5_fade_d(fx), v = a5_fade_d(fy), w = a5_fade_d(fz);
    __m512d n000 = a5_dot_d(g, h[0], fx, fy, fz);
    __m512d n100 = a5_dot_d(g, h[1], gx, fy, fz);
    __m512d n010 = a5_dot_d(g, h[2], fx, gy, fz);
    __m512d n110 = a5_dot_d(g, h[3], gx, gy, fz);
    __m512d y0 = a5_lerp_d(v, a5_lerp_d(u, n000, n100), a5_lerp_d(u, n010, n110));
    __m512d n001 = a5_dot_d(g, h[4], fx, fy, gz);
    __m512d n101 = a5_dot_d(g, h[5], gx, fy, gz);
    __m512d n011 = a5_dot_d(g, h[6], fx, gy, gz);
    __m512d n111 = a5_dot_d(g, h[7], gx, gy, gz);
    __m512d y1 = a5_lerp_d(v, a5_lerp_d(u, n001, n101), a5_lerp_d(u, n011, n111));
    return _mm512_mul_pd(_mm512_set1_pd(0.96), a5_lerp_d(w, y0, y1));
}

static void a5_snoise3_b_d(size_t n, const double *x, const double *y, const double *z,
                           int seedm, double *out)
{
    static const double tx[16] = { A5_GX }, ty[16] = { A5_GY }, tz[16] = { A5_GZ };
    struct a5_gtab_d g;
    size_t i;
    g.x0 = _mm512_loadu_pd(tx);
    g.x1 = _mm512_loadu_pd(tx + 8);
    g.y0 = _mm512_loadu_pd(ty);
    g.y1 = _mm512_loadu_pd(ty + 8);
    g.z0 = _mm512_loadu_pd(tz);
    g.z1 = _mm512_loadu_pd(tz + 8);
    for (i = 0; i < n; i += 16) {
        size_t m = n - i;
        if (m <= 4) {
            /* A few points: one 16-point step costs about 6 one-point
             * calls (ta_eval with n = 1 lands here). */
            for (; i < n; i++)
                out[i] = ta_snoise3(x[i], y[i], z[i], seedm);
            break;
        }
        __mmask8 m0 = m >= 8 ? 0xff : (__mmask8)((1u << m) - 1);
        __mmask8 m1 = m >= 16 ? 0xff : m <= 8 ? 0 : (__mmask8)((1u << (m - 8)) - 1);
        __m512d vx0 = _mm512_maskz_loadu_pd(m0, x + i), vx1 = _mm512_maskz_loadu_pd(m1, x + i + 8);
        __m512d vy0 = _mm512_maskz_loadu_pd(m0, y + i), vy1 = _mm512_maskz_loadu_pd(m1, y + i + 8);
        __m512d vz0 = _mm512_maskz_loadu_pd(m0, z + i), vz1 = _mm512_maskz_loadu_pd(m1, z + i + 8);
        __m512d fx0, fx1, fy0, fy1, fz0, fz1;
        __mmask8 ix0, ix1, iy0, iy1, iz0, iz1;
        __m256 cx0 = a5_split8_d(vx0, seedm, &fx0, &ix0), cx1 = a5_split8_d(vx1, seedm, &fx1, &ix1);
        __m256 cy0 = a5_split8_d(vy0, seedm, &fy0, &iy0), cy1 = a5_split8_d(vy1, seedm, &fy1, &iy1);
        __m256 cz0 = a5_split8_d(vz0, seedm, &fz0, &iz0), cz1 = a5_split8_d(vz1, seedm, &fz1, &iz1);
        struct a5_hash hs;
        __m512i h1[8];
        int k;
        if ((ix0 & ix1 & iy0 & iy1 & iz0 & iz1) != 0xff) {
            if (ix0 != 0xff)
                a5_split_fix_d(vx0, ix0, seedm, &fx0, &cx0);
            if (ix1 != 0xff)
                a5_split_fix_d(vx1, ix1, seedm, &fx1, &cx1);
            if (iy0 != 0xff)
                a5_split_fix_d(vy0, iy0, seedm, &fy0, &cy0);
            if (iy1 != 0xff)
                a5_split_fix_d(vy1, iy1, seedm, &fy1, &cy1);
            if (iz0 != 0xff)
                a5_split_fix_d(vz0, iz0, seedm, &fz0, &cz0);
            if (iz1 != 0xff)
                a5_split_fix_d(vz1, iz1, seedm, &fz1, &cz1);
        }
        a5_hash3(a5_weave(cx0, cx1), a5_weave(cy0, cy1), a5_weave(cz0, cz1), &hs);
        for (k = 0; k < 8; k++)
            h1[k] = _mm512_srli_epi64(hs.h[k], 32);
        _mm512_mask_storeu_pd(out + i, m0, a5_blend_d(&g, hs.h, fx0, fy0, fz0));
        _mm512_mask_storeu_pd(out + i + 8, m1, a5_blend_d(&g, h1, fx1, fy1, fz1));
    }
}

/* ---- float ---- */

struct a5_gtab_f {
    __m512 x, y, z;
};

static inline __attribute__((always_inline)) __m512 a5_dot_f(const struct a5_gtab_f *g,
                                                            __m512i idx, __m512 x, __m512 y,
                                                            __m512 z)
{
    __m512 gx = _mm512_permutexvar_ps(idx, g->x);
    __m512 gy = _mm512_permutexvar_ps(idx, g->y);
    __m512 gz = _mm512_permutexvar_ps(idx, g->z);
    return _mm512_fmadd_ps(gz, z, _mm512_fmadd_ps(gy, y, _mm512_mul_ps(gx, x)));
}

static inline __attribute__((always_inline)) __m512 a5_fade_f(__m512 t)
{
    __m512 p = _mm512_sub_ps(_mm512_mul_ps(t, _mm512_set1_ps(6.0f)), _mm512_set1_ps(15.0f));
    p = _mm512_add_ps(_mm512_mul_ps(t, p), _mm512_set1_ps(10.0f));
    return _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(t, t), t), p);
}

static inline __attribute__((always_inline)) __m512 a5_lerp_f(__m512 t, __m512 a, __m512 b)
{
    return _mm512_add_ps(a, _mm512_mul_ps(t, _mm512_sub_ps(b, a)));
}

/* Splits 16 float coordinates as a5_split8_d; exact for |v| < 2^23, where
 * floor(v) + seed < 2^24. */
static inline __attribute__((always_inline)) __m512 a5_split16_f(__m512 v, float seedm,
                                                                __m512 *frac, __mmask16 *in)
{
    __m512 fl = _mm512_roundscale_ps(v, A5_FLOOR);
    __m512 c = _mm512_add_ps(fl, _mm512_set1_ps(seedm));
    __m512 q = _mm512_roundscale_ps(_mm512_mul_ps(c, _mm512_set1_ps(1.0f / 289.0f)), A5_RN);
    *in = _mm512_cmp_ps_mask(_mm512_abs_ps(v), _mm512_set1_ps(8388608.0f), _CMP_LT_OQ);
    *frac = _mm512_sub_ps(v, _mm512_add_ps(fl, _mm512_setzero_ps()));
    return _mm512_fnmadd_ps(q, _mm512_set1_ps(289.0f), c);
}

static __attribute__((noinline)) void a5_split_fix_f(__m512 v, __mmask16 in, int seedm,
                                                     __m512 *frac, __m512 *cell)
{
    float vv[16], ff[16], cc[16];
    int k;
    _mm512_storeu_ps(vv, v);
    _mm512_storeu_ps(ff, *frac);
    _mm512_storeu_ps(cc, *cell);
    for (k = 0; k < 16; k++) {
        if (!((in >> k) & 1)) {
            int c;
            ta_noise_split_f(vv[k], seedm, &c, &ff[k]);
            cc[k] = (float)c;
        }
    }
    *frac = _mm512_loadu_ps(ff);
    *cell = _mm512_loadu_ps(cc);
}

static void a5_snoise3_b_f(size_t n, const float *x, const float *y, const float *z, int seedm,
                           float *out)
{
    static const float tx[16] = { A5_GX }, ty[16] = { A5_GY }, tz[16] = { A5_GZ };
    struct a5_gtab_f g;
    size_t i;
    g.x = _mm512_loadu_ps(tx);
    g.y = _mm512_loadu_ps(ty);
    g.z = _mm512_loadu_ps(tz);
    for (i = 0; i < n; i += 16) {
        size_t m = n - i;
        if (m <= 4) {
            for (; i < n; i++)
                out[i] = ta_snoise3f(x[i], y[i], z[i], seedm);
            break;
        }
        __mmask16 mk = m >= 16 ? 0xffff : (__mmask16)((1u << m) - 1);
        __m512 vx = _mm512_maskz_loadu_ps(mk, x + i);
        __m512 vy = _mm512_maskz_loadu_ps(mk, y + i);
        __m512 vz = _mm512_maskz_loadu_ps(mk, z + i);
        __m512 fx, fy, fz;
        __mmask16 ix, iy, iz;
        __m512 X = a5_split16_f(vx, (float)seedm, &fx, &ix);
        __m512 Y = a5_split16_f(vy, (float)seedm, &fy, &iy);
        __m512 Z = a5_split16_f(vz, (float)seedm, &fz, &iz);
        struct a5_hash hs;
        const __m512 one = _mm512_set1_ps(1.0f);
        __m512 gx, gy, gz, u, v, w, y0, y1;
        if ((__mmask16)(ix & iy & iz) != 0xffff) {
            if (ix != 0xffff)
                a5_split_fix_f(vx, ix, seedm, &fx, &X);
            if (iy != 0xffff)
                a5_split_fix_f(vy, iy, seedm, &fy, &Y);
            if (iz != 0xffff)
                a5_split_fix_f(vz, iz, seedm, &fz, &Z);
        }
        a5_hash3(X, Y, Z, &hs);
        gx = _mm512_sub_ps(fx, one);
        gy = _mm512_sub_ps(fy, one);
        gz = _mm512_sub_ps(fz, one);
        u = a5_fade_f(fx);
        v = a5_fade_f(fy);
        w = a5_fade_f(fz);
        y0 = a5_lerp_f(v, a5_lerp_f(u, a5_dot_f(&g, hs.h[0], fx, fy, fz),
                                    a5_dot_f(&g, hs.h[1], gx, fy, fz)),
                       a5_lerp_f(u, a5_dot_f(&g, hs.h[2], fx, gy, fz),
                                 a5_dot_f(&g, hs.h[3], gx, gy, fz)));
        y1 = a5_lerp_f(v, a5_lerp_f(u, a5_dot_f(&g, hs.h[4], fx, fy, gz),
                                    a5_dot_f(&g, hs.h[5], gx, fy, gz)),
                       a5_lerp_f(u, a5_dot_f(&g, hs.h[6], fx, gy, gz),
                                 a5_dot_f(&g, hs.h[7], gx, gy, gz)));
        _mm512_mask_storeu_ps(out + i, mk, _mm512_mul_ps(_mm512_set1_ps(0.96f),
                                                         a5_lerp_f(w, y0, y1)));
    }
}

#undef A5_GX
#undef A5_GY
#undef A5_GZ
#undef A5_RN
#undef A5_FLOOR
