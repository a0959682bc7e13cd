/*
 * noise_simd_tmpl.h: the batched noise of noise_tmpl.h in vector lanes
 * (GCC vector extensions), written once for double and once for float.
 * Included by noise_simd_path.c with REAL, RINT and RUINT (the signed and
 * unsigned integers of REAL's width), SFX, LIT(x), L (lanes), the reference
 * split functions SPLIT_REF / SPLIT_W_REF and the reference one-point
 * noises SNOISE3_REF / SNOISE4_REF defined.
 *
 * Bit identity with the reference, step by step:
 * - split: the same truncation, floor correction and i % 289 per lane;
 *   lanes with |v| >= 2e9 (huge, infinite, NaN) go to the reference split
 *   itself.
 * - the hash: perm(v) = ((34 v + 10) v) mod 289 computed in float instead of
 *   read from ta_perm578. For v <= 577, (34 v + 10) v <= 11325356 < 2^24, so
 *   the product is exact; q = round(t / 289) from a float multiply is at
 *   most one off floor(t / 289) (the relative error 2^-23 is 0.0027 at
 *   most, under 1/289 = 0.0035), so t - 289 q lies in [-289, 289) and one
 *   conditional + 289 gives the exact remainder.
 * - gradients: the reference multiplies the table's components (+-1 or +0)
 *   and adds them left to right. The components are built here from the
 *   hash bits (Perlin's u/v selection for 3-D, the zero axis h >> 3 and the
 *   sign bits for 4-D) as the same float values +-1.0 / +0.0, and the same
 *   products are summed in the same order, so even the sign of a zero
 *   result matches.
 * - fade and lerp: the same expressions, compiled with -ffp-contract=off.
 */

/* Everything inlines into the batch loops: vectors wider than the target's
 * registers would otherwise pass through memory. */
#ifndef TA_VINLINE
#define TA_VINLINE inline __attribute__((always_inline))
#endif

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(name, SFX)

#define VR FN(vr)
#define VRI FN(vri)
#define VH FN(vh)
#define VHI FN(vhi)
#define VHU FN(vhu)
#define VD FN(vd)
#define VDI FN(vdi)

typedef REAL VR __attribute__((vector_size(L * sizeof(REAL))));
typedef RINT VRI __attribute__((vector_size(L * sizeof(REAL))));
typedef float VH __attribute__((vector_size(L * 4)));
typedef int32_t VHI __attribute__((vector_size(L * 4)));
typedef uint32_t VHU __attribute__((vector_size(L * 4)));
typedef double VD __attribute__((vector_size(L * 8)));
typedef int64_t VDI __attribute__((vector_size(L * 8)));

/* Whether every lane of a comparison mask is set. */
static TA_VINLINE int FN(all_set)(VHI m)
{
    int32_t acc = -1;
    int k;
    for (k = 0; k < L; k++)
        acc &= m[k];
    return acc != 0;
}

#define SHIFT_SIGN ((int)(8 * sizeof(REAL) - 1))

/* The lanes where a REAL is negative (sign bit set), as a mask: a shift
 * and a negation instead of a comparison, which GCC splits into scalar
 * code when REAL vectors are wider than the registers (double on AVX2). */
static TA_VINLINE VRI FN(neg_mask)(VR v)
{
    typedef RUINT FN(vru) __attribute__((vector_size(L * sizeof(REAL))));
    return -(VRI)((FN(vru))v >> SHIFT_SIGN);
}

/* The fast split of split() in noise_tmpl.h; returns the mask of the lanes
 * it handled (|v| < 2e9 in float, inside the reference's fast range; the
 * other lanes are left to the reference).
 * With i = trunc(v), d = v - i is exact (i is a multiple of ulp(v) within
 * 1 of v), so v < i exactly when d < 0, which is the sign of d + 0 (that
 * makes the d = -0 of v = -0 positive, as v < i is false there); then
 * v - (i - 1) = d + 1 exactly before rounding, so frac = fl(d + 1) is the
 * reference's v - (REAL)(i - 1). */
static TA_VINLINE VHI FN(split_fast)(VR v, VR *frac, VHI *ifl)
{
    VH vf = __builtin_convertvector(v, VH);
    VHI in = (vf > -2.0e9f) & (vf < 2.0e9f);
    VR vs = (VR)((VRI)v & __builtin_convertvector(in, VRI));
    VHI i = __builtin_convertvector(vs, VHI);
    VR d = vs - __builtin_convertvector(i, VR);
    VRI neg = FN(neg_mask)(d + LIT(0.0));
    i += __builtin_convertvector(neg, VHI);
    *frac = (VR)(((VRI)(d + LIT(1.0)) & neg) | ((VRI)d & ~neg));
    *ifl = i;
    return in;
}

static TA_VINLINE VHI FN(split_v)(VR v, int seedm, VHI *cell, VR *frac)
{
    VHI i, c;
    VHI in = FN(split_fast)(v, frac, &i);
    c = i % 289;
    c += (c < 0) & 289;
    c += seedm;
    c -= (c >= 289) & 289;
    *cell = c;
    return in;
}

static TA_VINLINE void FN(split_fix)(VR v, VHI in, int seedm, VHI *cell, VR *frac)
{
    int k;
    for (k = 0; k < L; k++) {
        if (!in[k]) {
            int c;
            REAL f;
            SPLIT_REF(v[k], seedm, &c, &f);
            (*cell)[k] = c;
            (*frac)[k] = f;
        }
    }
}

/* split_w() of noise_tmpl.h: floor(v) mod wp plus seedm mod wp, and the
 * successor cell. For wp < 289 the remainder comes from a double multiply
 * by 1/wp rounded to the nearest integer: for |i| < 2^31 its error (2^-21)
 * is far below the distance 1/(2 wp) of i / wp to a non-tie half integer,
 * so i - wp q lies in [-wp/2, wp/2] (never -0) and one conditional + wp is
 * exact. */
static TA_VINLINE VHI FN(split_wv)(VR v, int seedm, int wp, VHI *cell, VHI *cell1, VR *frac)
{
    VHI i, c, c1;
    VHI in = FN(split_fast)(v, frac, &i);
    if (wp == 289) {
        c = i % 289;
        c += (c < 0) & 289;
    } else {
        typedef uint64_t FN(vdu) __attribute__((vector_size(L * 8)));
        const double magic = 6755399441055744.0; /* 1.5 * 2^52 */
        VD di = __builtin_convertvector(i, VD), q, r;
        VD wpv = (VD){ 0 } + (double)wp;
        q = (di * (1.0 / wp) + magic) - magic;
        r = di - q * wpv;
        r += (VD)((VDI)wpv & -(VDI)((FN(vdu))r >> 63));
        c = __builtin_convertvector(r, VHI);
    }
    c += seedm % wp;
    c -= (c >= wp) & wp;
    c1 = c + 1;
    c1 &= ~(c1 == wp);
    *cell = c;
    *cell1 = c1;
    return in;
}

static TA_VINLINE void FN(split_w_fix)(VR v, VHI in, int seedm, int wp, VHI *cell, VHI *cell1,
                                       VR *frac)
{
    int k;
    for (k = 0; k < L; k++) {
        if (!in[k]) {
            int c, c1;
            REAL f;
            SPLIT_W_REF(v[k], seedm, wp, &c, &c1, &f);
            (*cell)[k] = c;
            (*cell1)[k] = c1;
            (*frac)[k] = f;
        }
    }
}

/* perm(v) for integral v in 0..577, exactly (see the top of the file). */
static TA_VINLINE VH FN(perm)(VH v)
{
    const float magic = 8388608.0f; /* 2^23: adding it rounds to an integer */
    VH t = (v * 34.0f + 10.0f) * v;
    VH q = (t * (1.0f / 289.0f) + magic) - magic;
    VH r = t - q * 289.0f;
    return r + (VH)((VHI)((VH){ 0 } + 289.0f) & (r < 0.0f));
}

static TA_VINLINE VR FN(fade_v)(VR t)
{
    return t * t * t * (t * (t * LIT(6.0) - LIT(15.0)) + LIT(10.0));
}

static TA_VINLINE VR FN(lerp_v)(VR t, VR a, VR b)
{
    return a + t * (b - a);
}

#define ONE_BITS 0x3f800000
#define SIGN_BITS ((int32_t)0x80000000u)

/* g0 x + g1 y + g2 z with the gradient of hash h (grad3_tab[h & 15]). */
static TA_VINLINE VR FN(grad3_v)(VH hf, VR x, VR y, VR z)
{
    VHI h = __builtin_convertvector(hf, VHI) & 15;
    VHU hu = (VHU)h;
    VHI lt8 = h < 8, lt4 = h < 4, e1214 = (h | 2) == 14;
    VHI s0 = ONE_BITS | (VHI)(hu << 31);
    VHI s1 = ONE_BITS | ((VHI)(hu << 30) & SIGN_BITS);
    VHI b0 = (lt8 & s0) | (~lt8 & e1214 & s1);
    VHI b1 = (~lt8 & s0) | (lt4 & s1);
    VHI b2 = ~lt4 & ~e1214 & s1;
    VR g0 = __builtin_convertvector((VH)b0, VR);
    VR g1 = __builtin_convertvector((VH)b1, VR);
    VR g2 = __builtin_convertvector((VH)b2, VR);
    return g0 * x + g1 * y + g2 * z;
}

/* The same for grad4_tab[h & 31]: zero on axis (h >> 3) & 3, the signs of
 * bits 0, 1, 2 on the other axes in order. */
static TA_VINLINE VR FN(grad4_v)(VH hf, VR x, VR y, VR z, VR w)
{
    VHI h = __builtin_convertvector(hf, VHI) & 31;
    VHU hu = (VHU)h;
    VHI za = h >> 3;
    VHI s0 = ONE_BITS | (VHI)(hu << 31);
    VHI s1 = ONE_BITS | ((VHI)(hu << 30) & SIGN_BITS);
    VHI s2 = ONE_BITS | ((VHI)(hu << 29) & SIGN_BITS);
    VHI z0 = za == 0, z1 = za == 1, z2 = za == 2, z3 = za == 3;
    VHI b0 = ~z0 & s0;
    VHI b1 = (z0 & s0) | ((z2 | z3) & s1);
    VHI b2 = ((z0 | z1) & s1) | (z3 & s2);
    VHI b3 = ~z3 & s2;
    VR g0 = __builtin_convertvector((VH)b0, VR);
    VR g1 = __builtin_convertvector((VH)b1, VR);
    VR g2 = __builtin_convertvector((VH)b2, VR);
    VR g3 = __builtin_convertvector((VH)b3, VR);
    return g0 * x + g1 * y + g2 * z + g3 * w;
}

static TA_VINLINE VR FN(core3_v)(VHI Xi, VHI Yi, VHI Zi, VR fx, VR fy, VR fz)
{
    VH X = __builtin_convertvector(Xi, VH), Y = __builtin_convertvector(Yi, VH);
    VH Z = __builtin_convertvector(Zi, VH), Z1 = Z + 1.0f;
    VH a = FN(perm)(X), b = FN(perm)(X + 1.0f);
    VH aa = FN(perm)(a + Y), ab = FN(perm)(a + Y + 1.0f);
    VH ba = FN(perm)(b + Y), bb = FN(perm)(b + Y + 1.0f);
    VR gx = fx - 1, gy = fy - 1, gz = fz - 1;
    VR u = FN(fade_v)(fx), v = FN(fade_v)(fy), w = FN(fade_v)(fz);
    VR n000 = FN(grad3_v)(FN(perm)(aa + Z), fx, fy, fz);
    VR n100 = FN(grad3_v)(FN(perm)(ba + Z), gx, fy, fz);
    VR n010 = FN(grad3_v)(FN(perm)(ab + Z), fx, gy, fz);
    VR n110 = FN(grad3_v)(FN(perm)(bb + Z), gx, gy, fz);
    VR n001 = FN(grad3_v)(FN(perm)(aa + Z1), fx, fy, gz);
    VR n101 = FN(grad3_v)(FN(perm)(ba + Z1), gx, fy, gz);
    VR n011 = FN(grad3_v)(FN(perm)(ab + Z1), fx, gy, gz);
    VR n111 = FN(grad3_v)(FN(perm)(bb + Z1), gx, gy, gz);
    VR y0 = FN(lerp_v)(v, FN(lerp_v)(u, n000, n100), FN(lerp_v)(u, n010, n110));
    VR y1 = FN(lerp_v)(v, FN(lerp_v)(u, n001, n101), FN(lerp_v)(u, n011, n111));
    return FN(lerp_v)(w, y0, y1);
}

static TA_VINLINE VR FN(core4_v)(VHI Xi, VHI Yi, VHI Zi, VHI Wi, VHI W1i, VR fx, VR fy, VR fz,
                             VR fw)
{
    VH X = __builtin_convertvector(Xi, VH), Y = __builtin_convertvector(Yi, VH);
    VH Z = __builtin_convertvector(Zi, VH), Z1 = Z + 1.0f;
    VH Wv[2];
    VH a = FN(perm)(X), b = FN(perm)(X + 1.0f);
    VH aa = FN(perm)(a + Y), ab = FN(perm)(a + Y + 1.0f);
    VH ba = FN(perm)(b + Y), bb = FN(perm)(b + Y + 1.0f);
    VH aaa = FN(perm)(aa + Z), aba = FN(perm)(ab + Z), baa = FN(perm)(ba + Z);
    VH bba = FN(perm)(bb + Z);
    VH aab = FN(perm)(aa + Z1), abb = FN(perm)(ab + Z1), bab = FN(perm)(ba + Z1);
    VH bbb = FN(perm)(bb + Z1);
    VR gx = fx - 1, gy = fy - 1, gz = fz - 1, gw = fw - 1;
    VR u = FN(fade_v)(fx), v = FN(fade_v)(fy), s = FN(fade_v)(fz), t = FN(fade_v)(fw);
    VR r[2];
    int k;
    Wv[0] = __builtin_convertvector(Wi, VH);
    Wv[1] = __builtin_convertvector(W1i, VH);
    for (k = 0; k < 2; k++) {
        VH Wk = Wv[k];
        VR dw = k ? gw : fw;
        VR n000 = FN(grad4_v)(FN(perm)(aaa + Wk), fx, fy, fz, dw);
        VR n100 = FN(grad4_v)(FN(perm)(baa + Wk), gx, fy, fz, dw);
        VR n010 = FN(grad4_v)(FN(perm)(aba + Wk), fx, gy, fz, dw);
        VR n110 = FN(grad4_v)(FN(perm)(bba + Wk), gx, gy, fz, dw);
        VR n001 = FN(grad4_v)(FN(perm)(aab + Wk), fx, fy, gz, dw);
        VR n101 = FN(grad4_v)(FN(perm)(bab + Wk), gx, fy, gz, dw);
        VR n011 = FN(grad4_v)(FN(perm)(abb + Wk), fx, gy, gz, dw);
        VR n111 = FN(grad4_v)(FN(perm)(bbb + Wk), gx, gy, gz, dw);
        VR y0 = FN(lerp_v)(v, FN(lerp_v)(u, n000, n100), FN(lerp_v)(u, n010, n110));
        VR y1 = FN(lerp_v)(v, FN(lerp_v)(u, n001, n101), FN(lerp_v)(u, n011, n111));
        r[k] = FN(lerp_v)(s, y0, y1);
    }
    return FN(lerp_v)(t, r[0], r[1]);
}

static TA_VINLINE VR FN(snoise3_v)(VR x, VR y, VR z, int seedm)
{
    VHI X, Y, Z;
    VR fx, fy, fz;
    VHI ix = FN(split_v)(x, seedm, &X, &fx);
    VHI iy = FN(split_v)(y, seedm, &Y, &fy);
    VHI iz = FN(split_v)(z, seedm, &Z, &fz);
    if (!FN(all_set)(ix & iy & iz)) {
        FN(split_fix)(x, ix, seedm, &X, &fx);
        FN(split_fix)(y, iy, seedm, &Y, &fy);
        FN(split_fix)(z, iz, seedm, &Z, &fz);
    }
    return LIT(0.96) * FN(core3_v)(X, Y, Z, fx, fy, fz);
}

static TA_VINLINE VR FN(snoise4_v)(VR x, VR y, VR z, VR w, int seedm, int wp)
{
    VHI X, Y, Z, W, W1;
    VR fx, fy, fz, fw;
    VHI ix = FN(split_v)(x, seedm, &X, &fx);
    VHI iy = FN(split_v)(y, seedm, &Y, &fy);
    VHI iz = FN(split_v)(z, seedm, &Z, &fz);
    VHI iw = FN(split_wv)(w, seedm, wp, &W, &W1, &fw);
    if (!FN(all_set)(ix & iy & iz & iw)) {
        FN(split_fix)(x, ix, seedm, &X, &fx);
        FN(split_fix)(y, iy, seedm, &Y, &fy);
        FN(split_fix)(z, iz, seedm, &Z, &fz);
        FN(split_w_fix)(w, iw, seedm, wp, &W, &W1, &fw);
    }
    return LIT(0.64) * FN(core4_v)(X, Y, Z, W, W1, fx, fy, fz, fw);
}

/* Loads m <= L values, the rest of the lanes 0. */
static TA_VINLINE VR FN(load_part)(const REAL *p, size_t m)
{
    REAL t[L];
    VR v;
    size_t k;
    for (k = 0; k < L; k++)
        t[k] = k < m ? p[k] : 0;
    memcpy(&v, t, sizeof v);
    return v;
}

/* Unless the path has a hand-written kernel (SNOISE3_B_FAST and
 * SNOISE4_B_FAST, see noise_simd_path.c). */
#ifndef SNOISE3_B_FAST
static void FN(snoise3_b)(size_t n, const REAL *x, const REAL *y, const REAL *z, int seedm,
                          REAL *out)
{
    size_t i;
    for (i = 0; i + L <= n; i += L) {
        VR vx, vy, vz, r;
        memcpy(&vx, x + i, sizeof vx);
        memcpy(&vy, y + i, sizeof vy);
        memcpy(&vz, z + i, sizeof vz);
        r = FN(snoise3_v)(vx, vy, vz, seedm);
        memcpy(out + i, &r, sizeof r);
    }
    if (i < n && (n - i) * 4 <= L) {
        /* A few points: one vector pass costs about L reference calls. */
        for (; i < n; i++)
            out[i] = SNOISE3_REF(x[i], y[i], z[i], seedm);
    } else if (i < n) {
        size_t m = n - i;
        VR r = FN(snoise3_v)(FN(load_part)(x + i, m), FN(load_part)(y + i, m),
                             FN(load_part)(z + i, m), seedm);
        REAL t[L];
        memcpy(t, &r, sizeof r);
        memcpy(out + i, t, m * sizeof *t);
    }
}
#endif

#ifndef SNOISE4_B_FAST
static void FN(snoise4_b)(size_t n, const REAL *x, const REAL *y, const REAL *z, const REAL *w,
                          int seedm, int wp, REAL *out)
{
    size_t i;
    for (i = 0; i + L <= n; i += L) {
        VR vx, vy, vz, vw, r;
        memcpy(&vx, x + i, sizeof vx);
        memcpy(&vy, y + i, sizeof vy);
        memcpy(&vz, z + i, sizeof vz);
        memcpy(&vw, w + i, sizeof vw);
        r = FN(snoise4_v)(vx, vy, vz, vw, seedm, wp);
        memcpy(out + i, &r, sizeof r);
    }
    if (i < n && (n - i) * 4 <= L) {
        for (; i < n; i++)
            out[i] = SNOISE4_REF(x[i], y[i], z[i], w[i], seedm, wp);
    } else if (i < n) {
        size_t m = n - i;
        VR r = FN(snoise4_v)(FN(load_part)(x + i, m), FN(load_part)(y + i, m),
                             FN(load_part)(z + i, m), FN(load_part)(w + i, m), seedm, wp);
        REAL t[L];
        memcpy(t, &r, sizeof r);
        memcpy(out + i, t, m * sizeof *t);
    }
}
#endif

#define TA_NB 64
#ifdef SNOISE3_B_FAST
#define TA_FRACTAL_N3 SNOISE3_B_FAST
#else
#define TA_FRACTAL_N3 FN(snoise3_b)
#endif
#ifdef SNOISE4_B_FAST
#define TA_FRACTAL_N4 SNOISE4_B_FAST
#else
#define TA_FRACTAL_N4 FN(snoise4_b)
#endif
#include "noise_fractal_tmpl.h"
#undef TA_FRACTAL_N3
#undef TA_FRACTAL_N4
#undef TA_NB

#undef ONE_BITS
#undef SHIFT_SIGN
#undef SIGN_BITS
#undef VR
#undef VRI
#undef VH
#undef VHI
#undef VHU
#undef VD
#undef VDI
#undef FN
#undef CAT
#undef CAT2
