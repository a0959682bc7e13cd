/*
 * noise_avx2_tmpl.h: the batched signed 3-D and 4-D noise written with AVX2 + FMA
 * intrinsics, in double and in float, 8 points per step. Included by
 * noise_simd_path.c on the AVX2 path only; the method and the argument for
 * bit identity are those of noise_avx512_tmpl.h (read its top first), with
 * AVX2's instructions:
 * - floor by round (SSE4.1), the cells any representative mod 289 in
 *   [-145, 145], the hash in float without the correction before the last
 *   stage, the index r + 1 for a negative last-stage r.
 * - gradients: AVX2 permutes 8 entries (vpermps, low 3 bits of the index),
 *   so a component of grad3_tab[h & 15] is one of two permutes, picked by
 *   bit 3 moved into the sign bit (blendv). The double kernel widens the
 *   float components (+-1, +0) to double. The dot products are the
 *   reference's, unfused: the fused form of the AVX-512 kernel gives the
 *   same bits on the hardware, but valgrind (which runs this path, not
 *   AVX-512) rounds an exact zero of fma(1, -0, -0) to +0.
 * - tails of fewer than 8 points go through a zero-padded copy; 4 points
 *   or fewer through the one-point reference.
 */
#include <immintrin.h>

#define A2_RN (_MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)
#define A2_FLOOR (_MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)
#define A2_INLINE inline __attribute__((always_inline))

/* perm(v) up to a multiple of 289, in [-145, 145]. */
static A2_INLINE __m256 a2_perm(__m256 v)
{
    __m256 t = _mm256_mul_ps(_mm256_fmadd_ps(v, _mm256_set1_ps(34.0f), _mm256_set1_ps(10.0f)), v);
    __m256 q = _mm256_round_ps(_mm256_mul_ps(t, _mm256_set1_ps(1.0f / 289.0f)), A2_RN);
    return _mm256_fnmadd_ps(q, _mm256_set1_ps(289.0f), t);
}

static A2_INLINE __m256i a2_perm_idx(__m256 v)
{
    __m256i r = _mm256_cvtps_epi32(a2_perm(v));
    return _mm256_sub_epi32(r, _mm256_srai_epi32(r, 31));
}

static A2_INLINE void a2_hash3(__m256 X, __m256 Y, __m256 Z, __m256i *h)
{
    const __m256 one = _mm256_set1_ps(1.0f);
    __m256 Y1 = _mm256_add_ps(Y, one), Z1 = _mm256_add_ps(Z, one);
    __m256 a = a2_perm(X), b = a2_perm(_mm256_add_ps(X, one));
    __m256 aa = a2_perm(_mm256_add_ps(a, Y)), ab = a2_perm(_mm256_add_ps(a, Y1));
    __m256 ba = a2_perm(_mm256_add_ps(b, Y)), bb = a2_perm(_mm256_add_ps(b, Y1));
    h[0] = a2_perm_idx(_mm256_add_ps(aa, Z));
    h[1] = a2_perm_idx(_mm256_add_ps(ba, Z));
    h[2] = a2_perm_idx(_mm256_add_ps(ab, Z));
    h[3] = a2_perm_idx(_mm256_add_ps(bb, Z));
    h[4] = a2_perm_idx(_mm256_add_ps(aa, Z1));
    h[5] = a2_perm_idx(_mm256_add_ps(ba, Z1));
    h[6] = a2_perm_idx(_mm256_add_ps(ab, Z1));
    h[7] = a2_perm_idx(_mm256_add_ps(bb, Z1));
}

#define A2_GX 1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 1, 0, -1, 0
#define A2_GY 1, 1, -1, -1, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1
#define A2_GZ 0, 0, 0, 0, 1, 1, -1, -1, 1, 1, -1, -1, 0, 1, 0, -1

/* grad3_tab by component, entries 0..7 and 8..15. */
struct a2_gtab {
    __m256 t[3][2];
};

static A2_INLINE void a2_gtab_load(struct a2_gtab *g)
{
    static const float tab[3][16] = { { A2_GX }, { A2_GY }, { A2_GZ } };
    int a;
    for (a = 0; a < 3; a++) {
        g->t[a][0] = _mm256_loadu_ps(tab[a]);
        g->t[a][1] = _mm256_loadu_ps(tab[a] + 8);
    }
}

/* Component a of the gradients of idx; sel is idx << 28 (bit 3 as sign). */
static A2_INLINE __m256 a2_g(const struct a2_gtab *g, int a, __m256i idx, __m256 sel)
{
    return _mm256_blendv_ps(_mm256_permutevar8x32_ps(g->t[a][0], idx),
                            _mm256_permutevar8x32_ps(g->t[a][1], idx), sel);
}

/* ---- float ---- */

static A2_INLINE __m256 a2_fade_f(__m256 t)
{
    __m256 p = _mm256_sub_ps(_mm256_mul_ps(t, _mm256_set1_ps(6.0f)), _mm256_set1_ps(15.0f));
    p = _mm256_add_ps(_mm256_mul_ps(t, p), _mm256_set1_ps(10.0f));
    return _mm256_mul_ps(_mm256_mul_ps(_mm256_mul_ps(t, t), t), p);
}

static A2_INLINE __m256 a2_lerp_f(__m256 t, __m256 a, __m256 b)
{
    return _mm256_add_ps(a, _mm256_mul_ps(t, _mm256_sub_ps(b, a)));
}

static A2_INLINE __m256 a2_dot_f(const struct a2_gtab *g, __m256i idx, __m256 x, __m256 y,
                                 __m256 z)
{
    __m256 sel = _mm256_castsi256_ps(_mm256_slli_epi32(idx, 28));
    __m256 d = _mm256_add_ps(_mm256_mul_ps(a2_g(g, 0, idx, sel), x),
                             _mm256_mul_ps(a2_g(g, 1, idx, sel), y));
    return _mm256_add_ps(d, _mm256_mul_ps(a2_g(g, 2, idx, sel), z));
}

/* Splits 8 float coordinates (exact for |v| < 2^23); *in gets the lanes
 * it handled as a movemask. */
static A2_INLINE __m256 a2_split8_f(__m256 v, float seedm, __m256 *frac, int *in)
{
    __m256 fl = _mm256_round_ps(v, A2_FLOOR);
    __m256 c = _mm256_add_ps(fl, _mm256_set1_ps(seedm));
    __m256 q = _mm256_round_ps(_mm256_mul_ps(c, _mm256_set1_ps(1.0f / 289.0f)), A2_RN);
    __m256 av = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), v);
    *in = _mm256_movemask_ps(_mm256_cmp_ps(av, _mm256_set1_ps(8388608.0f), _CMP_LT_OQ));
    *frac = _mm256_sub_ps(v, _mm256_add_ps(fl, _mm256_setzero_ps()));
    return _mm256_fnmadd_ps(q, _mm256_set1_ps(289.0f), c);
}

static __attribute__((noinline)) void a2_split_fix_f(__m256 v, int in, int seedm, __m256 *frac,
                                                     __m256 *cell)
{
    float vv[8], ff[8], cc[8];
    int k;
    _mm256_storeu_ps(vv, v);
    _mm256_storeu_ps(ff, *frac);
    _mm256_storeu_ps(cc, *cell);
    for (k = 0; k < 8; k++) {
        if (!((in >> k) & 1)) {
            int c;
            ta_noise_split_f(vv[k], seedm, &c, &ff[k]);
            cc[k] = (float)c;
        }
    }
    *frac = _mm256_loadu_ps(ff);
    *cell = _mm256_loadu_ps(cc);
}

static A2_INLINE __m256 a2_snoise3_v_f(const struct a2_gtab *g, __m256 vx, __m256 vy,
                                       __m256 vz, int seedm)
{
    const __m256 one = _mm256_set1_ps(1.0f);
    __m256 fx, fy, fz, gx, gy, gz, u, v, w, y0, y1;
    int ix, iy, iz;
    __m256 X = a2_split8_f(vx, (float)seedm, &fx, &ix);
    __m256 Y = a2_split8_f(vy, (float)seedm, &fy, &iy);
    __m256 Z = a2_split8_f(vz, (float)seedm, &fz, &iz);
    __m256i h[8];
    if ((ix & iy & iz) != 0xff) {
        if (ix != 0xff)
            a2_split_fix_f(vx, ix, seedm, &fx, &X);
        if (iy != 0xff)
            a2_split_fix_f(vy, iy, seedm, &fy, &Y);
        if (iz != 0xff)
            a2_split_fix_f(vz, iz, seedm, &fz, &Z);
    }
    a2_hash3(X, Y, Z, h);
    gx = _mm256_sub_ps(fx, one);
    gy = _mm256_sub_ps(fy, one);
    gz = _mm256_sub_ps(fz, one);
    u = a2_fade_f(fx);
    v = a2_fade_f(fy);
    w = a2_fade_f(fz);
    y0 = a2_lerp_f(v, a2_lerp_f(u, a2_dot_f(g, h[0], fx, fy, fz), a2_dot_f(g, h[1], gx, fy, fz)),
                   a2_lerp_f(u, a2_dot_f(g, h[2], fx, gy, fz), a2_dot_f(g, h[3], gx, gy, fz)));
    y1 = a2_lerp_f(v, a2_lerp_f(u, a2_dot_f(g, h[4], fx, fy, gz), a2_dot_f(g, h[5], gx, fy, gz)),
                   a2_lerp_f(u, a2_dot_f(g, h[6], fx, gy, gz), a2_dot_f(g, h[7], gx, gy, gz)));
    return _mm256_mul_ps(_mm256_set1_ps(0.96f), a2_lerp_f(w, y0, y1));
}

static void a2_snoise3_b_f(size_t n, const float *x, const float *y, const float *z, int seedm,
                           float *out)
{
    struct a2_gtab g;
    size_t i;
    a2_gtab_load(&g);
    for (i = 0; i + 8 <= n; i += 8)
        _mm256_storeu_ps(out + i, a2_snoise3_v_f(&g, _mm256_loadu_ps(x + i),
                                                 _mm256_loadu_ps(y + i),
                                                 _mm256_loadu_ps(z + i), seedm));
    if (n - i > 4) {
        float tx[8] = { 0 }, ty[8] = { 0 }, tz[8] = { 0 }, to[8];
        size_t m = n - i;
        memcpy(tx, x + i, m * sizeof *tx);
        memcpy(ty, y + i, m * sizeof *ty);
        memcpy(tz, z + i, m * sizeof *tz);
        _mm256_storeu_ps(to, a2_snoise3_v_f(&g, _mm256_loadu_ps(tx), _mm256_loadu_ps(ty),
                                            _mm256_loadu_ps(tz), seedm));
        memcpy(out + i, to, m * sizeof *to);
    } else {
        for (; i < n; i++)
            out[i] = ta_snoise3f(x[i], y[i], z[i], seedm);
    }
}

/* ---- double: 8 points as two vectors of 4 (points 0..3, 4..7) ---- */

static A2_INLINE __m256d a2_fade_d(__m256d t)
{
    __m256d p = _mm256_sub_pd(_mm256_mul_pd(t, _mm256_set1_pd(6.0)), _mm256_set1_pd(15.0));
    p = _mm256_add_pd(_mm256_mul_pd(t, p), _mm256_set1_pd(10.0));
    return _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(t, t), t), p);
}

static A2_INLINE __m256d a2_lerp_d(__m256d t, __m256d a, __m256d b)
{
    return _mm256_add_pd(a, _mm256_mul_pd(t, _mm256_sub_pd(b, a)));
}

/* Splits 4 coordinates (exact for |v| < 2^31): the cell as 4 floats. */
static A2_INLINE __m128 a2_split4_d(__m256d v, double seedm, __m256d *frac, int *in)
{
    __m256d fl = _mm256_round_pd(v, A2_FLOOR);
    __m256d c = _mm256_add_pd(fl, _mm256_set1_pd(seedm));
    __m256d q = _mm256_round_pd(_mm256_mul_pd(c, _mm256_set1_pd(1.0 / 289.0)), A2_RN);
    __m256d av = _mm256_andnot_pd(_mm256_set1_pd(-0.0), v);
    *in = _mm256_movemask_pd(_mm256_cmp_pd(av, _mm256_set1_pd(2147483648.0), _CMP_LT_OQ));
    *frac = _mm256_sub_pd(v, _mm256_add_pd(fl, _mm256_setzero_pd()));
    return _mm256_cvtpd_ps(_mm256_fnmadd_pd(q, _mm256_set1_pd(289.0), c));
}

static __attribute__((noinline)) void a2_split_fix_d(__m256d v, int in, int seedm, __m256d *frac,
                                                     __m128 *cell)
{
    double vv[4], ff[4];
    float cc[4];
    int k;
    _mm256_storeu_pd(vv, v);
    _mm256_storeu_pd(ff, *frac);
    _mm_storeu_ps(cc, *cell);
    for (k = 0; k < 4; k++) {
        if (!((in >> k) & 1)) {
            int c;
            ta_noise_split_d(vv[k], seedm, &c, &ff[k]);
            cc[k] = (float)c;
        }
    }
    *frac = _mm256_loadu_pd(ff);
    *cell = _mm_loadu_ps(cc);
}

/* The dot products of one corner for points 0..3 (out[0]) and 4..7. */
static A2_INLINE void a2_dot_d(const struct a2_gtab *g, __m256i idx, const __m256d *x,
                               const __m256d *y, const __m256d *z, __m256d *out)
{
    __m256 sel = _mm256_castsi256_ps(_mm256_slli_epi32(idx, 28));
    __m256 c0 = a2_g(g, 0, idx, sel), c1 = a2_g(g, 1, idx, sel), c2 = a2_g(g, 2, idx, sel);
    __m256d d;
    d = _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(c0)), x[0]),
                      _mm256_mul_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(c1)), y[0]));
    out[0] = _mm256_add_pd(d, _mm256_mul_pd(_mm256_cvtps_pd(_mm256_castps256_ps128(c2)), z[0]));
    d = _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(_mm256_extractf128_ps(c0, 1)), x[1]),
                      _mm256_mul_pd(_mm256_cvtps_pd(_mm256_extractf128_ps(c1, 1)), y[1]));
    out[1] = _mm256_add_pd(d, _mm256_mul_pd(_mm256_cvtps_pd(_mm256_extractf128_ps(c2, 1)), z[1]));
}

static A2_INLINE void a2_snoise3_v_d(const struct a2_gtab *g, const double *px,
                                     const double *py, const double *pz, int seedm, double *out)
{
    const __m256d one = _mm256_set1_pd(1.0);
    __m256d v[3][2], f[3][2], gm[3][2], fd[3][2];
    __m128 c[3][2];
    int in[3][2], all = 0xf, a, k;
    const double *p[3];
    __m256i h[8];
    p[0] = px;
    p[1] = py;
    p[2] = pz;
    for (a = 0; a < 3; a++)
        for (k = 0; k < 2; k++) {
            v[a][k] = _mm256_loadu_pd(p[a] + 4 * k);
            c[a][k] = a2_split4_d(v[a][k], seedm, &f[a][k], &in[a][k]);
            all &= in[a][k];
        }
    if (all != 0xf) {
        for (a = 0; a < 3; a++)
            for (k = 0; k < 2; k++)
                if (in[a][k] != 0xf)
                    a2_split_fix_d(v[a][k], in[a][k], seedm, &f[a][k], &c[a][k]);
    }
    a2_hash3(_mm256_set_m128(c[0][1], c[0][0]), _mm256_set_m128(c[1][1], c[1][0]),
             _mm256_set_m128(c[2][1], c[2][0]), h);
    for (a = 0; a < 3; a++)
        for (k = 0; k < 2; k++) {
            gm[a][k] = _mm256_sub_pd(f[a][k], one);
            fd[a][k] = a2_fade_d(f[a][k]);
        }
    {
        __m256d n0[2], n1[2], n2[2], n3[2], y0[2], y1[2];
        a2_dot_d(g, h[0], f[0], f[1], f[2], n0);
        a2_dot_d(g, h[1], gm[0], f[1], f[2], n1);
        a2_dot_d(g, h[2], f[0], gm[1], f[2], n2);
        a2_dot_d(g, h[3], gm[0], gm[1], f[2], n3);
        for (k = 0; k < 2; k++)
            y0[k] = a2_lerp_d(fd[1][k], a2_lerp_d(fd[0][k], n0[k], n1[k]),
                              a2_lerp_d(fd[0][k], n2[k], n3[k]));
        a2_dot_d(g, h[4], f[0], f[1], gm[2], n0);
        a2_dot_d(g, h[5], gm[0], f[1], gm[2], n1);
        a2_dot_d(g, h[6], f[0], gm[1], gm[2], n2);
        a2_dot_d(g, h[7], gm[0], gm[1], gm[2], n3);
        for (k = 0; k < 2; k++) {
            y1[k] = a2_lerp_d(fd[1][k], a2_lerp_d(fd[0][k], n0[k], n1[k]),
                              a2_lerp_d(fd[0][k], n2[k], n3[k]));
            _mm256_storeu_pd(out + 4 * k, _mm256_mul_pd(_mm256_set1_pd(0.96),
                                                        a2_lerp_d(fd[2][k], y0[k], y1[k])));
        }
    }
}

static void a2_snoise3_b_d(size_t n, const double *x, const double *y, const double *z,
                           int seedm, double *out)
{
    struct a2_gtab g;
    size_t i;
    a2_gtab_load(&g);
    for (i = 0; i + 8 <= n; i += 8)
        a2_snoise3_v_d(&g, x + i, y + i, z + i, seedm, out + i);
    if (n - i > 4) {
        double tx[8] = { 0 }, ty[8] = { 0 }, tz[8] = { 0 }, to[8];
        size_t m = n - i;
        memcpy(tx, x + i, m * sizeof *tx);
        memcpy(ty, y + i, m * sizeof *ty);
        memcpy(tz, z + i, m * sizeof *tz);
        a2_snoise3_v_d(&g, tx, ty, tz, seedm, to);
        memcpy(out + i, to, m * sizeof *to);
    } else {
        for (; i < n; i++)
            out[i] = ta_snoise3(x[i], y[i], z[i], seedm);
    }
}


/* ---- 4-D (see the 4-D part of noise_avx512_tmpl.h) ----
 * grad4_tab[h & 31]: a component is one of four 8-entry permutes, picked
 * by bits 3 and 4 moved into the sign bit. */

#define A2_G4X 0, 0, 0, 0, 0, 0, 0, 0, 1, -1, 1, -1, 1, -1, 1, -1, \
               1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1, 1, -1
#define A2_G4Y 1, -1, 1, -1, 1, -1, 1, -1, 0, 0, 0, 0, 0, 0, 0, 0, \
               1, 1, -1, -1, 1, 1, -1, -1, 1, 1, -1, -1, 1, 1, -1, -1
#define A2_G4Z 1, 1, -1, -1, 1, 1, -1, -1, 1, 1, -1, -1, 1, 1, -1, -1, \
               0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, -1, -1, -1, -1
#define A2_G4W 1, 1, 1, 1, -1, -1, -1, -1, 1, 1, 1, 1, -1, -1, -1, -1, \
               1, 1, 1, 1, -1, -1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0

struct a2_g4tab {
    __m256 t[4][4];
};

static A2_INLINE void a2_g4tab_load(struct a2_g4tab *g)
{
    static const float tab[4][32] = { { A2_G4X }, { A2_G4Y }, { A2_G4Z }, { A2_G4W } };
    int a, j;
    for (a = 0; a < 4; a++)
        for (j = 0; j < 4; j++)
            g->t[a][j] = _mm256_loadu_ps(tab[a] + 8 * j);
}

/* The four components of the gradients of idx. */
static A2_INLINE void a2_g4(const struct a2_g4tab *g, __m256i idx, __m256 *c)
{
    __m256 s3 = _mm256_castsi256_ps(_mm256_slli_epi32(idx, 28));
    __m256 s4 = _mm256_castsi256_ps(_mm256_slli_epi32(idx, 27));
    int a;
    for (a = 0; a < 4; a++) {
        __m256 lo = _mm256_blendv_ps(_mm256_permutevar8x32_ps(g->t[a][0], idx),
                                     _mm256_permutevar8x32_ps(g->t[a][1], idx), s3);
        __m256 hi = _mm256_blendv_ps(_mm256_permutevar8x32_ps(g->t[a][2], idx),
                                     _mm256_permutevar8x32_ps(g->t[a][3], idx), s3);
        c[a] = _mm256_blendv_ps(lo, hi, s4);
    }
}

/* The w cells of 4 coordinates (floor fl, exact) as floats: floor mod wp
 * plus seedm mod wp, and its successor. */
static A2_INLINE void a2_wcell4(__m256d fl, int seedm, int wp, __m128 *cell, __m128 *cell1)
{
    const __m256d wpv = _mm256_set1_pd((double)wp), zero = _mm256_setzero_pd();
    __m256d q = _mm256_round_pd(_mm256_mul_pd(fl, _mm256_set1_pd(1.0 / wp)), A2_RN);
    __m256d r = _mm256_fnmadd_pd(q, wpv, fl), r1;
    r = _mm256_add_pd(r, _mm256_and_pd(_mm256_cmp_pd(r, zero, _CMP_LT_OQ), wpv));
    r = _mm256_add_pd(r, _mm256_set1_pd((double)(seedm % wp)));
    r = _mm256_sub_pd(r, _mm256_and_pd(_mm256_cmp_pd(r, wpv, _CMP_GE_OQ), wpv));
    r1 = _mm256_add_pd(r, _mm256_set1_pd(1.0));
    r1 = _mm256_andnot_pd(_mm256_cmp_pd(r1, wpv, _CMP_EQ_OQ), r1);
    *cell = _mm256_cvtpd_ps(r);
    *cell1 = _mm256_cvtpd_ps(r1);
}

static A2_INLINE void a2_hash4(__m256 X, __m256 Y, __m256 Z, __m256 W, __m256 W1, __m256i *h)
{
    const __m256 one = _mm256_set1_ps(1.0f);
    __m256 Y1 = _mm256_add_ps(Y, one), Z1 = _mm256_add_ps(Z, one);
    __m256 a = a2_perm(X), b = a2_perm(_mm256_add_ps(X, one));
    __m256 aa = a2_perm(_mm256_add_ps(a, Y)), ab = a2_perm(_mm256_add_ps(a, Y1));
    __m256 ba = a2_perm(_mm256_add_ps(b, Y)), bb = a2_perm(_mm256_add_ps(b, Y1));
    __m256 c[8];
    int k, j;
    c[0] = a2_perm(_mm256_add_ps(aa, Z));
    c[1] = a2_perm(_mm256_add_ps(ba, Z));
    c[2] = a2_perm(_mm256_add_ps(ab, Z));
    c[3] = a2_perm(_mm256_add_ps(bb, Z));
    c[4] = a2_perm(_mm256_add_ps(aa, Z1));
    c[5] = a2_perm(_mm256_add_ps(ba, Z1));
    c[6] = a2_perm(_mm256_add_ps(ab, Z1));
    c[7] = a2_perm(_mm256_add_ps(bb, Z1));
    for (k = 0; k < 2; k++)
        for (j = 0; j < 8; j++)
            h[8 * k + j] = a2_perm_idx(_mm256_add_ps(c[j], k ? W1 : W));
}

static A2_INLINE __m256 a2_dot4_f(const struct a2_g4tab *g, __m256i idx, __m256 x, __m256 y,
                                  __m256 z, __m256 w)
{
    __m256 c[4], d;
    a2_g4(g, idx, c);
    d = _mm256_add_ps(_mm256_mul_ps(c[0], x), _mm256_mul_ps(c[1], y));
    d = _mm256_add_ps(d, _mm256_mul_ps(c[2], z));
    return _mm256_add_ps(d, _mm256_mul_ps(c[3], w));
}

static __attribute__((noinline)) void a2_split_w_fix_f(__m256 v, int in, int seedm, int wp,
                                                       __m256 *frac, __m256 *cell,
                                                       __m256 *cell1)
{
    float vv[8], ff[8], cc[8], c1[8];
    int k;
    _mm256_storeu_ps(vv, v);
    _mm256_storeu_ps(ff, *frac);
    _mm256_storeu_ps(cc, *cell);
    _mm256_storeu_ps(c1, *cell1);
    for (k = 0; k < 8; k++) {
        if (!((in >> k) & 1)) {
            int c, d;
            ta_noise_split_w_f(vv[k], seedm, wp, &c, &d, &ff[k]);
            cc[k] = (float)c;
            c1[k] = (float)d;
        }
    }
    *frac = _mm256_loadu_ps(ff);
    *cell = _mm256_loadu_ps(cc);
    *cell1 = _mm256_loadu_ps(c1);
}

static A2_INLINE __m256 a2_snoise4_v_f(const struct a2_g4tab *g, const float *px,
                                       const float *py, const float *pz, const float *pw,
                                       int seedm, int wp)
{
    __m256 v[4], f[4], gm[4], fd[4], c[3], W, W1, r[2];
    __m128 wl, wh, wl1, wh1;
    __m256i h[16];
    int in[4], a, j;
    v[0] = _mm256_loadu_ps(px);
    v[1] = _mm256_loadu_ps(py);
    v[2] = _mm256_loadu_ps(pz);
    v[3] = _mm256_loadu_ps(pw);
    for (a = 0; a < 3; a++)
        c[a] = a2_split8_f(v[a], (float)seedm, &f[a], &in[a]);
    {
        __m256 fl = _mm256_round_ps(v[3], A2_FLOOR);
        __m256 av = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), v[3]);
        in[3] = _mm256_movemask_ps(_mm256_cmp_ps(av, _mm256_set1_ps(8388608.0f), _CMP_LT_OQ));
        f[3] = _mm256_sub_ps(v[3], _mm256_add_ps(fl, _mm256_setzero_ps()));
        a2_wcell4(_mm256_cvtps_pd(_mm256_castps256_ps128(fl)), seedm, wp, &wl, &wl1);
        a2_wcell4(_mm256_cvtps_pd(_mm256_extractf128_ps(fl, 1)), seedm, wp, &wh, &wh1);
        W = _mm256_set_m128(wh, wl);
        W1 = _mm256_set_m128(wh1, wl1);
    }
    if ((in[0] & in[1] & in[2] & in[3]) != 0xff) {
        for (a = 0; a < 3; a++)
            if (in[a] != 0xff)
                a2_split_fix_f(v[a], in[a], seedm, &f[a], &c[a]);
        if (in[3] != 0xff)
            a2_split_w_fix_f(v[3], in[3], seedm, wp, &f[3], &W, &W1);
    }
    a2_hash4(c[0], c[1], c[2], W, W1, h);
    for (a = 0; a < 4; a++) {
        gm[a] = _mm256_sub_ps(f[a], _mm256_set1_ps(1.0f));
        fd[a] = a2_fade_f(f[a]);
    }
    for (j = 0; j < 2; j++) {
        __m256 dw = j ? gm[3] : f[3], y0, y1;
        y0 = a2_lerp_f(fd[1], a2_lerp_f(fd[0], a2_dot4_f(g, h[8 * j + 0], f[0], f[1], f[2], dw),
                                        a2_dot4_f(g, h[8 * j + 1], gm[0], f[1], f[2], dw)),
                       a2_lerp_f(fd[0], a2_dot4_f(g, h[8 * j + 2], f[0], gm[1], f[2], dw),
                                 a2_dot4_f(g, h[8 * j + 3], gm[0], gm[1], f[2], dw)));
        y1 = a2_lerp_f(fd[1], a2_lerp_f(fd[0], a2_dot4_f(g, h[8 * j + 4], f[0], f[1], gm[2], dw),
                                        a2_dot4_f(g, h[8 * j + 5], gm[0], f[1], gm[2], dw)),
                       a2_lerp_f(fd[0], a2_dot4_f(g, h[8 * j + 6], f[0], gm[1], gm[2], dw),
                                 a2_dot4_f(g, h[8 * j + 7], gm[0], gm[1], gm[2], dw)));
        r[j] = a2_lerp_f(fd[2], y0, y1);
    }
    return _mm256_mul_ps(_mm256_set1_ps(0.64f), a2_lerp_f(fd[3], r[0], r[1]));
}

static void a2_snoise4_b_f(size_t n, const float *x, const float *y, const float *z,
                           const float *w, int seedm, int wp, float *out)
{
    struct a2_g4tab g;
    size_t i;
    a2_g4tab_load(&g);
    for (i = 0; i + 8 <= n; i += 8)
        _mm256_storeu_ps(out + i, a2_snoise4_v_f(&g, x + i, y + i, z + i, w + i, seedm, wp));
    if (n - i > 4) {
        float tx[8] = { 0 }, ty[8] = { 0 }, tz[8] = { 0 }, tw[8] = { 0 }, to[8];
        size_t m = n - i;
        memcpy(tx, x + i, m * sizeof *tx);
        memcpy(ty, y + i, m * sizeof *ty);
        memcpy(tz, z + i, m * sizeof *tz);
        memcpy(tw, w + i, m * sizeof *tw);
        _mm256_storeu_ps(to, a2_snoise4_v_f(&g, tx, ty, tz, tw, seedm, wp));
        memcpy(out + i, to, m * sizeof *to);
    } else {
        for (; i < n; i++)
            out[i] = ta_snoise4f(x[i], y[i], z[i], w[i], seedm, wp);
    }
}

static __attribute__((noinline)) void a2_split_w_fix_d(__m256d v, int in, int seedm, int wp,
                                                       __m256d *frac, __m128 *cell,
                                                       __m128 *cell1)
{
    double vv[4], ff[4];
    float cc[4], c1[4];
    int k;
    _mm256_storeu_pd(vv, v);
    _mm256_storeu_pd(ff, *frac);
    _mm_storeu_ps(cc, *cell);
    _mm_storeu_ps(c1, *cell1);
    for (k = 0; k < 4; k++) {
        if (!((in >> k) & 1)) {
            int c, d;
            ta_noise_split_w_d(vv[k], seedm, wp, &c, &d, &ff[k]);
            cc[k] = (float)c;
            c1[k] = (float)d;
        }
    }
    *frac = _mm256_loadu_pd(ff);
    *cell = _mm_loadu_ps(cc);
    *cell1 = _mm_loadu_ps(c1);
}

/* One corner's double dot products, points 0..3 (out[0]) and 4..7. */
static A2_INLINE void a2_dot4_d(const struct a2_g4tab *g, __m256i idx, const __m256d *x,
                                const __m256d *y, const __m256d *z, const __m256d *w,
                                __m256d *out)
{
    __m256 c[4];
    int k;
    a2_g4(g, idx, c);
    for (k = 0; k < 2; k++) {
        __m128 c0 = k ? _mm256_extractf128_ps(c[0], 1) : _mm256_castps256_ps128(c[0]);
        __m128 c1 = k ? _mm256_extractf128_ps(c[1], 1) : _mm256_castps256_ps128(c[1]);
        __m128 c2 = k ? _mm256_extractf128_ps(c[2], 1) : _mm256_castps256_ps128(c[2]);
        __m128 c3 = k ? _mm256_extractf128_ps(c[3], 1) : _mm256_castps256_ps128(c[3]);
        __m256d d = _mm256_add_pd(_mm256_mul_pd(_mm256_cvtps_pd(c0), x[k]),
                                  _mm256_mul_pd(_mm256_cvtps_pd(c1), y[k]));
        d = _mm256_add_pd(d, _mm256_mul_pd(_mm256_cvtps_pd(c2), z[k]));
        out[k] = _mm256_add_pd(d, _mm256_mul_pd(_mm256_cvtps_pd(c3), w[k]));
    }
}

static A2_INLINE void a2_snoise4_v_d(const struct a2_g4tab *g, const double *px,
                                     const double *py, const double *pz, const double *pw,
                                     int seedm, int wp, double *out)
{
    __m256d v[4][2], f[4][2], gm[4][2], fd[4][2], r[2][2];
    __m128 c[3][2], cw[2], cw1[2];
    int in[4][2], all = 0xf, a, k, j;
    const double *p[4];
    __m256i h[16];
    p[0] = px;
    p[1] = py;
    p[2] = pz;
    p[3] = pw;
    for (k = 0; k < 2; k++) {
        __m256d fl, av;
        for (a = 0; a < 3; a++) {
            v[a][k] = _mm256_loadu_pd(p[a] + 4 * k);
            c[a][k] = a2_split4_d(v[a][k], seedm, &f[a][k], &in[a][k]);
            all &= in[a][k];
        }
        v[3][k] = _mm256_loadu_pd(p[3] + 4 * k);
        fl = _mm256_round_pd(v[3][k], A2_FLOOR);
        av = _mm256_andnot_pd(_mm256_set1_pd(-0.0), v[3][k]);
        in[3][k] = _mm256_movemask_pd(_mm256_cmp_pd(av, _mm256_set1_pd(2147483648.0),
                                                    _CMP_LT_OQ));
        f[3][k] = _mm256_sub_pd(v[3][k], _mm256_add_pd(fl, _mm256_setzero_pd()));
        a2_wcell4(fl, seedm, wp, &cw[k], &cw1[k]);
        all &= in[3][k];
    }
    if (all != 0xf) {
        for (k = 0; k < 2; k++) {
            for (a = 0; a < 3; a++)
                if (in[a][k] != 0xf)
                    a2_split_fix_d(v[a][k], in[a][k], seedm, &f[a][k], &c[a][k]);
            if (in[3][k] != 0xf)
                a2_split_w_fix_d(v[3][k], in[3][k], seedm, wp, &f[3][k], &cw[k], &cw1[k]);
        }
    }
    a2_hash4(_mm256_set_m128(c[0][1], c[0][0]), _mm256_set_m128(c[1][1], c[1][0]),
             _mm256_set_m128(c[2][1], c[2][0]), _mm256_set_m128(cw[1], cw[0]),
             _mm256_set_m128(cw1[1], cw1[0]), h);
    for (a = 0; a < 4; a++)
        for (k = 0; k < 2; k++) {
            gm[a][k] = _mm256_sub_pd(f[a][k], _mm256_set1_pd(1.0));
            fd[a][k] = a2_fade_d(f[a][k]);
        }
    for (j = 0; j < 2; j++) {
        const __m256d *dw = j ? gm[3] : f[3];
        __m256d n0[2], n1[2], n2[2], n3[2], y0[2], y1[2];
        a2_dot4_d(g, h[8 * j + 0], f[0], f[1], f[2], dw, n0);
        a2_dot4_d(g, h[8 * j + 1], gm[0], f[1], f[2], dw, n1);
        a2_dot4_d(g, h[8 * j + 2], f[0], gm[1], f[2], dw, n2);
        a2_dot4_d(g, h[8 * j + 3], gm[0], gm[1], f[2], dw, n3);
        for (k = 0; k < 2; k++)
            y0[k] = a2_lerp_d(fd[1][k], a2_lerp_d(fd[0][k], n0[k], n1[k]),
                              a2_lerp_d(fd[0][k], n2[k], n3[k]));
        a2_dot4_d(g, h[8 * j + 4], f[0], f[1], gm[2], dw, n0);
        a2_dot4_d(g, h[8 * j + 5], gm[0], f[1], gm[2], dw, n1);
        a2_dot4_d(g, h[8 * j + 6], f[0], gm[1], gm[2], dw, n2);
        a2_dot4_d(g, h[8 * j + 7], gm[0], gm[1], gm[2], dw, n3);
        for (k = 0; k < 2; k++) {
            y1[k] = a2_lerp_d(fd[1][k], a2_lerp_d(fd[0][k], n0[k], n1[k]),
                              a2_lerp_d(fd[0][k], n2[k], n3[k]));
            r[j][k] = a2_lerp_d(fd[2][k], y0[k], y1[k]);
        }
    }
    for (k = 0; k < 2; k++)
        _mm256_storeu_pd(out + 4 * k, _mm256_mul_pd(_mm256_set1_pd(0.64),
                                                    a2_lerp_d(fd[3][k], r[0][k], r[1][k])));
}

static void a2_snoise4_b_d(size_t n, const double *x, const double *y, const double *z,
                           const double *w, int seedm, int wp, double *out)
{
    struct a2_g4tab g;
    size_t i;
    a2_g4tab_load(&g);
    for (i = 0; i + 8 <= n; i += 8)
        a2_snoise4_v_d(&g, x + i, y + i, z + i, w + i, seedm, wp, out + i);
    if (n - i > 4) {
        double tx[8] = { 0 }, ty[8] = { 0 }, tz[8] = { 0 }, tw[8] = { 0 }, to[8];
        size_t m = n - i;
        memcpy(tx, x + i, m * sizeof *tx);
        memcpy(ty, y + i, m * sizeof *ty);
        memcpy(tz, z + i, m * sizeof *tz);
        memcpy(tw, w + i, m * sizeof *tw);
        a2_snoise4_v_d(&g, tx, ty, tz, tw, seedm, wp, to);
        memcpy(out + i, to, m * sizeof *to);
    } else {
        for (; i < n; i++)
            out[i] = ta_snoise4(x[i], y[i], z[i], w[i], seedm, wp);
    }
}

#undef A2_G4X
#undef A2_G4Y
#undef A2_G4Z
#undef A2_G4W

#undef A2_GX
#undef A2_GY
#undef A2_GZ
#undef A2_RN
#undef A2_FLOOR
#undef A2_INLINE
