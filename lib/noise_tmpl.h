/*
 * noise_tmpl.h: the noise kernels, written once for double and once for
 * float. Included by noise.c with REAL (double or float), SFX (a name
 * suffix) and LIT(x) (a literal of type REAL) defined.
 *
 * Every operation and its order is part of the definition of the noise:
 * the RSL and POV-Ray emitters print the same sequence.
 */

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(name, SFX)

/* Splits a coordinate into the lattice cell reduced mod 289 (plus the
 * reduced seed, reduced again: 0..288) and the fraction in [0,1). */
static inline void FN(split)(REAL v, int seedm, int *cell, REAL *frac)
{
    int c;
    if (v > LIT(-2147483000.0) && v < LIT(2147483000.0)) {
        int i = (int)v;
        i -= (v < (REAL)i);
        *frac = v - (REAL)i;
        c = i % 289;
    } else if (v == v && v - v == 0) {
        /* Large but finite: floor and fmod are exact. */
        REAL f = (REAL)floor((double)v);
        *frac = v - f;
        c = (int)fmod((double)f, 289.0);
    } else {
        /* NaN or infinite: the lattice origin, which gives noise 0.5. */
        *frac = 0;
        c = 0;
    }
    if (c < 0)
        c += 289;
    c += seedm;
    if (c >= 289)
        c -= 289;
    *cell = c;
}

/* The gradient sets of noise.c in REAL, so the dot products need no
 * integer conversions. */
static const REAL FN(grad3_tab)[16][4] = {
#define G(a, b, c) { (REAL)(a), (REAL)(b), (REAL)(c), 0 }
    G(1, 1, 0), G(-1, 1, 0), G(1, -1, 0), G(-1, -1, 0),
    G(1, 0, 1), G(-1, 0, 1), G(1, 0, -1), G(-1, 0, -1),
    G(0, 1, 1), G(0, -1, 1), G(0, 1, -1), G(0, -1, -1),
    G(1, 1, 0), G(0, -1, 1), G(-1, 1, 0), G(0, -1, -1),
#undef G
};

static const REAL FN(grad4_tab)[32][4] = {
#define G4(z, s) { (z) == 0 ? 0 : ((s) & 1 ? -1 : 1), \
                   (z) == 1 ? 0 : (((s) >> ((z) < 1 ? 0 : 1)) & 1 ? -1 : 1), \
                   (z) == 2 ? 0 : (((s) >> ((z) < 2 ? 1 : 2)) & 1 ? -1 : 1), \
                   (z) == 3 ? 0 : (((s) >> 2) & 1 ? -1 : 1) }
    G4(0, 0), G4(0, 1), G4(0, 2), G4(0, 3), G4(0, 4), G4(0, 5), G4(0, 6), G4(0, 7),
    G4(1, 0), G4(1, 1), G4(1, 2), G4(1, 3), G4(1, 4), G4(1, 5), G4(1, 6), G4(1, 7),
    G4(2, 0), G4(2, 1), G4(2, 2), G4(2, 3), G4(2, 4), G4(2, 5), G4(2, 6), G4(2, 7),
    G4(3, 0), G4(3, 1), G4(3, 2), G4(3, 3), G4(3, 4), G4(3, 5), G4(3, 6), G4(3, 7),
#undef G4
};

/* The last hash stage and the gradient lookup in one load: entry v is
 * grad3_tab[ta_perm578[v] & 15], which takes a dependent load and the index
 * arithmetic off every corner of the scalar noise. */
static const REAL FN(pgrad3_tab)[578][4] = {
#define PG(v) { (REAL)TA_GRAD3_X(TA_PERM(v)), (REAL)TA_GRAD3_Y(TA_PERM(v)), \
                (REAL)TA_GRAD3_Z(TA_PERM(v)), 0 },
    TA_PERM578_LIST(PG)
#undef PG
};

static inline REAL FN(fade)(REAL t)
{
    return t * t * t * (t * (t * LIT(6.0) - LIT(15.0)) + LIT(10.0));
}

static inline REAL FN(lerp)(REAL t, REAL a, REAL b)
{
    return a + t * (b - a);
}

static inline REAL FN(grad3)(int h, REAL x, REAL y, REAL z)
{
    const REAL *g = FN(grad3_tab)[h & 15];
    return g[0] * x + g[1] * y + g[2] * z;
}

static inline REAL FN(grad4)(int h, REAL x, REAL y, REAL z, REAL w)
{
    const REAL *g = FN(grad4_tab)[h & 31];
    return g[0] * x + g[1] * y + g[2] * z + g[3] * w;
}

static inline REAL FN(gdot3)(const REAL *g, REAL x, REAL y, REAL z)
{
    return g[0] * x + g[1] * y + g[2] * z;
}

/* The unscaled 3-D sum n from split coordinates. */
static inline REAL FN(core3)(unsigned X, unsigned Y, unsigned Z, REAL fx, REAL fy, REAL fz)
{
    /* Unsigned indices: no sign extension before each table address. */
    const unsigned short *P = ta_perm578;
    const REAL(*G)[4] = FN(pgrad3_tab);
    unsigned a = P[X], b = P[X + 1];
    unsigned aa = P[a + Y], ab = P[a + Y + 1], ba = P[b + Y], bb = P[b + Y + 1];
    REAL gx = fx - 1, gy = fy - 1, gz = fz - 1;
    REAL u = FN(fade)(fx), v = FN(fade)(fy), w = FN(fade)(fz);
    REAL n000 = FN(gdot3)(G[aa + Z], fx, fy, fz);
    REAL n100 = FN(gdot3)(G[ba + Z], gx, fy, fz);
    REAL n010 = FN(gdot3)(G[ab + Z], fx, gy, fz);
    REAL n110 = FN(gdot3)(G[bb + Z], gx, gy, fz);
    REAL n001 = FN(gdot3)(G[aa + Z + 1], fx, fy, gz);
    REAL n101 = FN(gdot3)(G[ba + Z + 1], gx, fy, gz);
    REAL n011 = FN(gdot3)(G[ab + Z + 1], fx, gy, gz);
    REAL n111 = FN(gdot3)(G[bb + Z + 1], gx, gy, gz);
    REAL y0 = FN(lerp)(v, FN(lerp)(u, n000, n100), FN(lerp)(u, n010, n110));
    REAL y1 = FN(lerp)(v, FN(lerp)(u, n001, n101), FN(lerp)(u, n011, n111));
    return FN(lerp)(w, y0, y1);
}

static inline REAL FN(core4)(int X, int Y, int Z, int W, int W1, REAL fx, REAL fy, REAL fz,
                             REAL fw)
{
    const unsigned short *P = ta_perm578;
    int a = P[X], b = P[X + 1];
    int aa = P[a + Y], ab = P[a + Y + 1], ba = P[b + Y], bb = P[b + Y + 1];
    int aaa = P[aa + Z], aba = P[ab + Z], baa = P[ba + Z], bba = P[bb + Z];
    int aab = P[aa + Z + 1], abb = P[ab + Z + 1], bab = P[ba + Z + 1], bbb = P[bb + Z + 1];
    REAL gx = fx - 1, gy = fy - 1, gz = fz - 1, gw = fw - 1;
    REAL u = FN(fade)(fx), v = FN(fade)(fy), s = FN(fade)(fz), t = FN(fade)(fw);
    REAL r[2];
    int k;
    for (k = 0; k < 2; k++) {
        int Wk = k ? W1 : W;
        REAL dw = k ? gw : fw;
        REAL n000 = FN(grad4)(P[aaa + Wk], fx, fy, fz, dw);
        REAL n100 = FN(grad4)(P[baa + Wk], gx, fy, fz, dw);
        REAL n010 = FN(grad4)(P[aba + Wk], fx, gy, fz, dw);
        REAL n110 = FN(grad4)(P[bba + Wk], gx, gy, fz, dw);
        REAL n001 = FN(grad4)(P[aab + Wk], fx, fy, gz, dw);
        REAL n101 = FN(grad4)(P[bab + Wk], gx, fy, gz, dw);
        REAL n011 = FN(grad4)(P[abb + Wk], fx, gy, gz, dw);
        REAL n111 = FN(grad4)(P[bbb + Wk], gx, gy, gz, dw);
        REAL y0 = FN(lerp)(v, FN(lerp)(u, n000, n100), FN(lerp)(u, n010, n110));
        REAL y1 = FN(lerp)(v, FN(lerp)(u, n001, n101), FN(lerp)(u, n011, n111));
        r[k] = FN(lerp)(s, y0, y1);
    }
    return FN(lerp)(t, r[0], r[1]);
}

/* The w lattice cell for a period wp in 1..289 (its successor wraps). */
static inline void FN(split_w)(REAL v, int seedm, int wp, int *cell, int *cell1, REAL *frac)
{
    int c;
    FN(split)(v, 0, &c, frac);
    /* c is floor(v) mod 289; reduce it mod wp instead when wp < 289. */
    if (wp < 289) {
        /* floor(v) mod wp from floor(v) mod 289 is not possible in general:
         * recompute from the coordinate. */
        double f = floor((double)v);
        if (!(f == f) || f - f != 0)
            f = 0;
        c = (int)fmod(f, (double)wp);
        if (c < 0)
            c += wp;
    }
    c += seedm % wp;
    if (c >= wp)
        c -= wp;
    *cell = c;
    *cell1 = c + 1 == wp ? 0 : c + 1;
}

/* split() for one point per call, with the unreduced seed: the same cell
 * and fraction in fewer operations. One range test covers |v| < 2^62, where
 * the 64-bit truncation is exact (beyond 2^31, as beyond 2^24 in float, v is
 * either an integer or a double whose floor is exact, so this equals the
 * floor/fmod branch of split()), and one unsigned remainder by a constant
 * gives (floor(v) + seed) mod 289 = ((floor(v) mod 289) + (seed mod 289))
 * mod 289: the offset 289 * 2^55 makes the sum positive and stays below
 * 2^64 for |floor(v) + seed| < 2^62 + 2^31. */
static inline unsigned FN(split_s)(REAL v, int seed, REAL *frac)
{
    long long i;
    if (fabs((double)v) < 4611686018427387904.0) {
        /* The remainder of the truncation starts before the floor test, and
         * the test then steps the cell back: the hash waits less. */
        unsigned c;
        int below;
        i = (long long)v;
        c = (unsigned)(((unsigned long long)(i + seed) + 289ull * (1ull << 55)) % 289u);
        below = v < (REAL)i;
        *frac = v - (REAL)(i - below);
        return below ? (c == 0 ? 288u : c - 1) : c;
    } else if (v == v && v - v == 0) {
        REAL f = (REAL)floor((double)v);
        *frac = v - f;
        i = (long long)fmod((double)f, 289.0);
    } else {
        *frac = 0;
        i = 0;
    }
    return (unsigned)(((unsigned long long)(i + seed) + 289ull * (1ull << 55)) % 289u);
}

static inline REAL FN(snoise3_s)(REAL x, REAL y, REAL z, int seed)
{
    REAL fx, fy, fz;
    unsigned X = FN(split_s)(x, seed, &fx);
    unsigned Y = FN(split_s)(y, seed, &fy);
    unsigned Z = FN(split_s)(z, seed, &fz);
    return LIT(0.96) * FN(core3)(X, Y, Z, fx, fy, fz);
}

static REAL FN(snoise4_s)(REAL x, REAL y, REAL z, REAL w, int seedm, int wp)
{
    int X, Y, Z, W, W1;
    REAL fx, fy, fz, fw;
    FN(split)(x, seedm, &X, &fx);
    FN(split)(y, seedm, &Y, &fy);
    FN(split)(z, seedm, &Z, &fz);
    FN(split_w)(w, seedm, wp, &W, &W1, &fw);
    return LIT(0.64) * FN(core4)(X, Y, Z, W, W1, fx, fy, fz, fw);
}

#define TA_NB 64

/* Batched signed 3-D noise: split in one loop, hash and blend in another. */
static void FN(snoise3_b)(size_t n, const REAL *x, const REAL *y, const REAL *z, int seedm,
                          REAL *out)
{
    int X[TA_NB], Y[TA_NB], Z[TA_NB];
    REAL fx[TA_NB], fy[TA_NB], fz[TA_NB];
    size_t base;
    for (base = 0; base < n; base += TA_NB) {
        size_t m = n - base < TA_NB ? n - base : TA_NB, i;
        for (i = 0; i < m; i++) {
            FN(split)(x[base + i], seedm, &X[i], &fx[i]);
            FN(split)(y[base + i], seedm, &Y[i], &fy[i]);
            FN(split)(z[base + i], seedm, &Z[i], &fz[i]);
        }
        for (i = 0; i < m; i++)
            out[base + i] = LIT(0.96) * FN(core3)(X[i], Y[i], Z[i], fx[i], fy[i], fz[i]);
    }
}

static void FN(snoise4_b)(size_t n, const REAL *x, const REAL *y, const REAL *z, const REAL *w,
                          int seedm, int wp, REAL *out)
{
    size_t i;
    for (i = 0; i < n; i++)
        out[i] = FN(snoise4_s)(x[i], y[i], z[i], w[i], seedm, wp);
}

#define TA_FRACTAL_N3 FN(snoise3_b)
#define TA_FRACTAL_N4 FN(snoise4_b)
#include "noise_fractal_tmpl.h"
#undef TA_FRACTAL_N3
#undef TA_FRACTAL_N4

#undef TA_NB
#undef FN
#undef CAT
#undef CAT2
