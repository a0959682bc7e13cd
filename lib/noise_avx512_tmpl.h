/*
 * noise_avx512_tmpl.h: the batched signed 3-D noise written with AVX-512
 * intrinsics, in double and in float, 16 points per step. Included by
 * noise_simd_path.c on the AVX-512 path only (it needs AVX-512 F and DQ).
 *
 * Why by hand: written with GCC's vector extensions (before these
 * kernels), 16 double lanes were two registers per value and GCC 12 spilled
 * most of them, at 0.68x FastNoiseLite's time against 0.28x here; here each
 * step is the instruction the path has (floor by roundscale, the gradient
 * by a 16-entry register permute, masked loads for the tail).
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


/* ---- 4-D ----
 * The same hash with one more stage; the w cell is reduced mod the period
 * wp exactly (it is not a representative mod 289 when wp < 289), in
 * double: q = round(c / wp) from one multiply is exact for |c| < 2^31 but
 * at a tie (even wp), where either choice gives r = +-wp / 2, so
 * r = c - wp q in [-wp / 2, wp / 2] plus wp when negative is c mod wp.
 * The gradients are grad4_tab[h & 31] read by 32-entry permutes of float
 * components (+-1, +0; exact in double), and 289 = 1 mod 32 as it is mod 16.
 * The 16 points are in natural lane order (no interleave): the double
 * kernel widens each float component to its two halves. */

/* The w cells of 8 coordinates (floor fl, already exact) as floats:
 * floor mod wp plus seedm mod wp (cell), and its successor mod wp. */
static inline __attribute__((always_inline)) void a5_wcell8(__m512d fl, int seedm, int wp,
                                                           __m256 *cell, __m256 *cell1)
{
    const __m512d wpv = _mm512_set1_pd((double)wp);
    __m512d q = _mm512_roundscale_pd(_mm512_mul_pd(fl, _mm512_set1_pd(1.0 / wp)), A5_RN);
    __m512d r = _mm512_fnmadd_pd(q, wpv, fl), r1;
    r = _mm512_mask_add_pd(r, _mm512_cmp_pd_mask(r, _mm512_setzero_pd(), _CMP_LT_OQ), r, wpv);
    r = _mm512_add_pd(r, _mm512_set1_pd((double)(seedm % wp)));
    r = _mm512_mask_sub_pd(r, _mm512_cmp_pd_mask(r, wpv, _CMP_GE_OQ), r, wpv);
    r1 = _mm512_add_pd(r, _mm512_set1_pd(1.0));
    r1 = _mm512_mask_mov_pd(r1, _mm512_cmp_pd_mask(r1, wpv, _CMP_EQ_OQ), _mm512_setzero_pd());
    *cell = _mm512_cvtpd_ps(r);
    *cell1 = _mm512_cvtpd_ps(r1);
}

static inline __attribute__((always_inline)) __m512 a5_cat(__m256 lo, __m256 hi)
{
    return _mm512_insertf32x8(_mm512_castps256_ps512(lo), hi, 1);
}

/* The 16 last-stage indices (corner xyz bits, then w: h[8 k + c]). */
static inline __attribute__((always_inline)) void a5_hash4(__m512 X, __m512 Y, __m512 Z,
                                                           __m512 W, __m512 W1, __m512i *h)
{
    const __m512 one = _mm512_set1_ps(1.0f);
    __m512 Y1 = _mm512_add_ps(Y, one), Z1 = _mm512_add_ps(Z, one);
    __m512 a = a5_perm(X), b = a5_perm(_mm512_add_ps(X, one));
    __m512 aa = a5_perm(_mm512_add_ps(a, Y)), ab = a5_perm(_mm512_add_ps(a, Y1));
    __m512 ba = a5_perm(_mm512_add_ps(b, Y)), bb = a5_perm(_mm512_add_ps(b, Y1));
    __m512 c[8];
    int k, j;
    c[0] = a5_perm(_mm512_add_ps(aa, Z));
    c[1] = a5_perm(_mm512_add_ps(ba, Z));
    c[2] = a5_perm(_mm512_add_ps(ab, Z));
    c[3] = a5_perm(_mm512_add_ps(bb, Z));
    c[4] = a5_perm(_mm512_add_ps(aa, Z1));
    c[5] = a5_perm(_mm512_add_ps(ba, Z1));
    c[6] = a5_perm(_mm512_add_ps(ab, Z1));
    c[7] = a5_perm(_mm512_add_ps(bb, Z1));
    for (k = 0; k < 2; k++)
        for (j = 0; j < 8; j++)
            h[8 * k + j] = a5_perm_idx(_mm512_add_ps(c[j], k ? W1 : W));
}

/* grad4_tab (noise_tmpl.h) by component, entries 0..15 and 16..31. */
#define A5_G4X0 0, 0, 0, 0, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1
#define A5_G4X1 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1
#define A5_G4Y0 1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0
#define A5_G4Y1 1, 1, -1, -1, 1, 1, -1, -1, 1, 1, -1, -1, 1, 1, -1, -1
#define A5_G4Z0 1, 1, -1, -1, 1, 1, -1, -1, 1, 1, -1, -1, 1, 1, -1, -1
#define A5_G4Z1 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, -1, -1, -1, -1
#define A5_G4W0 1, 1, 1, 1, -1, -1, -1, -1, 1, 1, 1, 1, -1, -1, -1, -1
#define A5_G4W1 1, 1, 1, 1, -1, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0

struct a5_g4tab {
    __m512 t[4][2];
};

static inline __attribute__((always_inline)) void a5_g4tab_load(struct a5_g4tab *g)
{
    static const float tab[4][2][16] = {
        { { A5_G4X0 }, { A5_G4X1 } }, { { A5_G4Y0 }, { A5_G4Y1 } },
        { { A5_G4Z0 }, { A5_G4Z1 } }, { { A5_G4W0 }, { A5_G4W1 } },
    };
    int a;
    for (a = 0; a < 4; a++) {
        g->t[a][0] = _mm512_loadu_ps(tab[a][0]);
        g->t[a][1] = _mm512_loadu_ps(tab[a][1]);
    }
}

static inline __attribute__((always_inline)) __m512 a5_g4(const struct a5_g4tab *g, int a,
                                                         __m512i idx)
{
    return _mm512_permutex2var_ps(g->t[a][0], idx, g->t[a][1]);
}

static inline __attribute__((always_inline)) __m512 a5_dot4_f(const struct a5_g4tab *g,
                                                             __m512i idx, __m512 x, __m512 y,
                                                             __m512 z, __m512 w)
{
    __m512 d = _mm512_mul_ps(a5_g4(g, 0, idx), x);
    d = _mm512_fmadd_ps(a5_g4(g, 1, idx), y, d);
    d = _mm512_fmadd_ps(a5_g4(g, 2, idx), z, d);
    return _mm512_fmadd_ps(a5_g4(g, 3, idx), w, d);
}

/* The double dot products of the 16 points of one corner: out[0] points
 * 0..7, out[1] 8..15. */
static inline __attribute__((always_inline)) void a5_dot4_d(const struct a5_g4tab *g,
                                                           __m512i idx, const __m512d *x,
                                                           const __m512d *y, const __m512d *z,
                                                           const __m512d *w, __m512d *out)
{
    __m512 c[4];
    int a, k;
    for (a = 0; a < 4; a++)
        c[a] = a5_g4(g, a, idx);
    for (k = 0; k < 2; k++) {
        __m512d g0, g1, g2, g3, d;
        if (k == 0) {
            g0 = _mm512_cvtps_pd(_mm512_castps512_ps256(c[0]));
            g1 = _mm512_cvtps_pd(_mm512_castps512_ps256(c[1]));
            g2 = _mm512_cvtps_pd(_mm512_castps512_ps256(c[2]));
            g3 = _mm512_cvtps_pd(_mm512_castps512_ps256(c[3]));
        } else {
            g0 = _mm512_cvtps_pd(_mm512_extractf32x8_ps(c[0], 1));
            g1 = _mm512_cvtps_pd(_mm512_extractf32x8_ps(c[1], 1));
            g2 = _mm512_cvtps_pd(_mm512_extractf32x8_ps(c[2], 1));
            g3 = _mm512_cvtps_pd(_mm512_extractf32x8_ps(c[3], 1));
        }
        d = _mm512_mul_pd(g0, x[k]);
        d = _mm512_fmadd_pd(g1, y[k], d);
        d = _mm512_fmadd_pd(g2, z[k], d);
        out[k] = _mm512_fmadd_pd(g3, w[k], d);
    }
}

static __attribute__((noinline)) void a5_split_w_fix_d(__m512d v, __mmask8 in, int seedm, int wp,
                                                       __m512d *frac, __m256 *cell,
                                                       __m256 *cell1)
{
    double vv[8], ff[8];
    float cc[8], c1[8];
    int k;
    _mm512_storeu_pd(vv, v);
    _mm512_storeu_pd(ff, *frac);
    _mm256_storeu_ps(cc, *cell);
    _mm256_storeu_ps(c1, *cell1);
    for (k = 0; k < 8; k++) {
        if (!((in >> k) & 1)) {
            int c, d;
            ta_noise_split_w_d(vv[k], seedm, wp, &c, &d, &ff[k]);
            cc[k] = (float)c;
            c1[k] = (float)d;
        }
    }
    *frac = _mm512_loadu_pd(ff);
    *cell = _mm256_loadu_ps(cc);
    *cell1 = _mm256_loadu_ps(c1);
}

static void a5_snoise4_b_d(size_t n, const double *x, const double *y, const double *z,
                           const double *w, int seedm, int wp, double *out)
{
    struct a5_g4tab g;
    size_t i;
    a5_g4tab_load(&g);
    for (i = 0; i < n; i += 16) {
        size_t m = n - i;
        __mmask8 mk[2];
        __m512d v[4][2], f[4][2], gm[4][2], fd[4][2], r[2][2];
        __m256 c[3][2], cw[2], cw1[2];
        __mmask8 in[4][2], all = 0xff;
        __m512i h[16];
        int a, k, j;
        if (m <= 4) {
            for (; i < n; i++)
                out[i] = ta_snoise4(x[i], y[i], z[i], w[i], seedm, wp);
            break;
        }
        mk[0] = m >= 8 ? 0xff : (__mmask8)((1u << m) - 1);
        mk[1] = m >= 16 ? 0xff : m <= 8 ? 0 : (__mmask8)((1u << (m - 8)) - 1);
        for (k = 0; k < 2; k++) {
            v[0][k] = _mm512_maskz_loadu_pd(mk[k], x + i + 8 * k);
            v[1][k] = _mm512_maskz_loadu_pd(mk[k], y + i + 8 * k);
            v[2][k] = _mm512_maskz_loadu_pd(mk[k], z + i + 8 * k);
            v[3][k] = _mm512_maskz_loadu_pd(mk[k], w + i + 8 * k);
            for (a = 0; a < 3; a++) {
                c[a][k] = a5_split8_d(v[a][k], seedm, &f[a][k], &in[a][k]);
                all &= in[a][k];
            }
            {
                __m512d fl = _mm512_roundscale_pd(v[3][k], A5_FLOOR);
                in[3][k] = _mm512_cmp_pd_mask(_mm512_abs_pd(v[3][k]),
                                              _mm512_set1_pd(2147483648.0), _CMP_LT_OQ);
                f[3][k] = _mm512_sub_pd(v[3][k], _mm512_add_pd(fl, _mm512_setzero_pd()));
                a5_wcell8(fl, seedm, wp, &cw[k], &cw1[k]);
                all &= in[3][k];
            }
        }
        if (all != 0xff) {
            for (k = 0; k < 2; k++) {
                for (a = 0; a < 3; a++)
                    if (in[a][k] != 0xff)
                        a5_split_fix_d(v[a][k], in[a][k], seedm, &f[a][k], &c[a][k]);
                if (in[3][k] != 0xff)
                    a5_split_w_fix_d(v[3][k], in[3][k], seedm, wp, &f[3][k], &cw[k], &cw1[k]);
            }
        }
        a5_hash4(a5_cat(c[0][0], c[0][1]), a5_cat(c[1][0], c[1][1]), a5_cat(c[2][0], c[2][1]),
                 a5_cat(cw[0], cw[1]), a5_cat(cw1[0], cw1[1]), h);
        for (a = 0; a < 4; a++)
            for (k = 0; k < 2; k++) {
                gm[a][k] = _mm512_sub_pd(f[a][k], _mm512_set1_pd(1.0));
                fd[a][k] = a5_fade_d(f[a][k]);
            }
        for (j = 0; j < 2; j++) {
            const __m512d *dw = j ? gm[3] : f[3];
            __m512d n0[2], n1[2], n2[2], n3[2], y0[2], y1[2];
            a5_dot4_d(&g, h[8 * j + 0], f[0], f[1], f[2], dw, n0);
            a5_dot4_d(&g, h[8 * j + 1], gm[0], f[1], f[2], dw, n1);
            a5_dot4_d(&g, h[8 * j + 2], f[0], gm[1], f[2], dw, n2);
            a5_dot4_d(&g, h[8 * j + 3], gm[0], gm[1], f[2], dw, n3);
            for (k = 0; k < 2; k++)
                y0[k] = a5_lerp_d(fd[1][k], a5_lerp_d(fd[0][k], n0[k], n1[k]),
                                  a5_lerp_d(fd[0][k], n2[k], n3[k]));
            a5_dot4_d(&g, h[8 * j + 4], f[0], f[1], gm[2], dw, n0);
            a5_dot4_d(&g, h[8 * j + 5], gm[0], f[1], gm[2], dw, n1);
            a5_dot4_d(&g, h[8 * j + 6], f[0], gm[1], gm[2], dw, n2);
            a5_dot4_d(&g, h[8 * j + 7], gm[0], gm[1], gm[2], dw, n3);
            for (k = 0; k < 2; k++) {
                y1[k] = a5_lerp_d(fd[1][k], a5_lerp_d(fd[0][k], n0[k], n1[k]),
                                  a5_lerp_d(fd[0][k], n2[k], n3[k]));
                r[j][k] = a5_lerp_d(fd[2][k], y0[k], y1[k]);
            }
        }
        for (k = 0; k < 2; k++)
            _mm512_mask_storeu_pd(out + i + 8 * k, mk[k],
                                  _mm512_mul_pd(_mm512_set1_pd(0.64),
                                                a5_lerp_d(fd[3][k], r[0][k], r[1][k])));
    }
}

static __attribute__((noinline)) void a5_split_w_fix_f(__m512 v, __mmask16 in, int seedm, int wp,
                                                       __m512 *frac, __m512 *cell,
                                                       __m512 *cell1)
{
    float vv[16], ff[16], cc[16], c1[16];
    int k;
    _mm512_storeu_ps(vv, v);
    _mm512_storeu_ps(ff, *frac);
    _mm512_storeu_ps(cc, *cell);
    _mm512_storeu_ps(c1, *cell1);
    for (k = 0; k < 16; k++) {
        if (!((in >> k) & 1)) {
            int c, d;
            ta_noise_split_w_f(vv[k], seedm, wp, &c, &d, &ff[k]);
            cc[k] = (float)c;
            c1[k] = (float)d;
        }
    }
    *frac = _mm512_loadu_ps(ff);
    *cell = _mm512_loadu_ps(cc);
    *cell1 = _mm512_loadu_ps(c1);
}

static void a5_snoise4_b_f(size_t n, const float *x, const float *y, const float *z,
                           const float *w, int seedm, int wp, float *out)
{
    struct a5_g4tab g;
    size_t i;
    a5_g4tab_load(&g);
    for (i = 0; i < n; i += 16) {
        size_t m = n - i;
        __mmask16 mk, in[4];
        __m512 v[4], f[4], gm[4], fd[4], c[3], W, W1, r[2];
        __m256 wl, wh, wl1, wh1;
        __m512i h[16];
        int a, j;
        if (m <= 4) {
            for (; i < n; i++)
                out[i] = ta_snoise4f(x[i], y[i], z[i], w[i], seedm, wp);
            break;
        }
        mk = m >= 16 ? 0xffff : (__mmask16)((1u << m) - 1);
        v[0] = _mm512_maskz_loadu_ps(mk, x + i);
        v[1] = _mm512_maskz_loadu_ps(mk, y + i);
        v[2] = _mm512_maskz_loadu_ps(mk, z + i);
        v[3] = _mm512_maskz_loadu_ps(mk, w + i);
        for (a = 0; a < 3; a++)
            c[a] = a5_split16_f(v[a], (float)seedm, &f[a], &in[a]);
        {
            __m512 fl = _mm512_roundscale_ps(v[3], A5_FLOOR);
            in[3] = _mm512_cmp_ps_mask(_mm512_abs_ps(v[3]), _mm512_set1_ps(8388608.0f),
                                       _CMP_LT_OQ);
            f[3] = _mm512_sub_ps(v[3], _mm512_add_ps(fl, _mm512_setzero_ps()));
            a5_wcell8(_mm512_cvtps_pd(_mm512_castps512_ps256(fl)), seedm, wp, &wl, &wl1);
            a5_wcell8(_mm512_cvtps_pd(_mm512_extractf32x8_ps(fl, 1)), seedm, wp, &wh, &wh1);
            W = a5_cat(wl, wh);
            W1 = a5_cat(wl1, wh1);
        }
        if ((__mmask16)(in[0] & in[1] & in[2] & in[3]) != 0xffff) {
            for (a = 0; a < 3; a++)
                if (in[a] != 0xffff)
                    a5_split_fix_f(v[a], in[a], seedm, &f[a], &c[a]);
            if (in[3] != 0xffff)
                a5_split_w_fix_f(v[3], in[3], seedm, wp, &f[3], &W, &W1);
        }
        a5_hash4(c[0], c[1], c[2], W, W1, h);
        for (a = 0; a < 4; a++) {
            gm[a] = _mm512_sub_ps(f[a], _mm512_set1_ps(1.0f));
            fd[a] = a5_fade_f(f[a]);
        }
        for (j = 0; j < 2; j++) {
            __m512 dw = j ? gm[3] : f[3], y0, y1;
            y0 = a5_lerp_f(fd[1], a5_lerp_f(fd[0], a5_dot4_f(&g, h[8 * j + 0], f[0], f[1], f[2], dw),
                                            a5_dot4_f(&g, h[8 * j + 1], gm[0], f[1], f[2], dw)),
                           a5_lerp_f(fd[0], a5_dot4_f(&g, h[8 * j + 2], f[0], gm[1], f[2], dw),
                                     a5_dot4_f(&g, h[8 * j + 3], gm[0], gm[1], f[2], dw)));
            y1 = a5_lerp_f(fd[1], a5_lerp_f(fd[0], a5_dot4_f(&g, h[8 * j + 4], f[0], f[1], gm[2], dw),
                                            a5_dot4_f(&g, h[8 * j + 5], gm[0], f[1], gm[2], dw)),
                           a5_lerp_f(fd[0], a5_dot4_f(&g, h[8 * j + 6], f[0], gm[1], gm[2], dw),
                                     a5_dot4_f(&g, h[8 * j + 7], gm[0], gm[1], gm[2], dw)));
            r[j] = a5_lerp_f(fd[2], y0, y1);
        }
        _mm512_mask_storeu_ps(out + i, mk, _mm512_mul_ps(_mm512_set1_ps(0.64f),
                                                         a5_lerp_f(fd[3], r[0], r[1])));
    }
}

#undef A5_G4X0
#undef A5_G4X1
#undef A5_G4Y0
#undef A5_G4Y1
#undef A5_G4Z0
#undef A5_G4Z1
#undef A5_G4W0
#undef A5_G4W1

#undef A5_GX
#undef A5_GY
#undef A5_GZ
#undef A5_RN
#undef A5_FLOOR
