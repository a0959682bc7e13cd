/*
 * perlin_ref.c: Ken Perlin's improved noise (2002), scalar, branch-free
 * gradient selection. See perlin_ref.h.
 */
#include "perlin_ref.h"

#include <stdint.h>

/* Perlin's 16 gradients (the 12 cube-edge directions, with (1,1,0),
 * (-1,1,0), (0,-1,1) and (0,-1,-1) repeated to fill 16), as components:
 * entry h is the gradient for hash & 15 == h. */
static const signed char grad_x[16] = { 1, -1,  1, -1,  1, -1,  1, -1,  0,  0,  0,  0,  1,  0, -1,  0 };
static const signed char grad_y[16] = { 1,  1, -1, -1,  0,  0,  0,  0,  1, -1,  1, -1,  1, -1,  1, -1 };
static const signed char grad_z[16] = { 0,  0,  0,  0,  1,  1, -1, -1,  1,  1, -1, -1,  0,  1,  0, -1 };

static uint32_t xorshift32(uint32_t *s)
{
    uint32_t v = *s;
    v ^= v << 13;
    v ^= v >> 17;
    v ^= v << 5;
    *s = v;
    return v;
}

void perlin_ref_init(struct perlin_ref *p, unsigned seed)
{
    /* Spread the seed so that small seeds give unrelated streams; the
     * xorshift state must not be zero. */
    uint32_t s = (uint32_t)seed * UINT32_C(2654435761) + UINT32_C(0x6a09e667);
    if (s == 0)
        s = UINT32_C(0x9e3779b9);
    for (int i = 0; i < 8; i++)
        (void)xorshift32(&s);

    unsigned char t[256];
    for (int i = 0; i < 256; i++)
        t[i] = (unsigned char)i;
    for (int i = 255; i > 0; i--) {
        /* Index in 0..i by multiply-high (bias < 2^-24, irrelevant here). */
        uint32_t j = (uint32_t)(((uint64_t)xorshift32(&s) * (uint64_t)(i + 1)) >> 32);
        unsigned char tmp = t[i];
        t[i] = t[j];
        t[j] = tmp;
    }
    for (int i = 0; i < 256; i++) {
        p->perm[i] = t[i];
        p->perm[i + 256] = t[i];
    }
}

/* floor() for |v| < 2^31 - 1 without a libm call: truncate, then step down
 * for negative non-integers (the comparison is a setcc, not a branch). */
static inline int fast_floor(double v)
{
    int i = (int)v;
    return i - (v < (double)i);
}

static inline double fade(double t)
{
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

static inline double lerp(double t, double a, double b)
{
    return a + t * (b - a);
}

static inline double grad(int hash, double x, double y, double z)
{
    int h = hash & 15;
    return (double)grad_x[h] * x + (double)grad_y[h] * y + (double)grad_z[h] * z;
}

double perlin_ref_noise3(const struct perlin_ref *p, double x, double y, double z)
{
    const unsigned char *perm = p->perm;
    int fx = fast_floor(x), fy = fast_floor(y), fz = fast_floor(z);
    int X = fx & 255, Y = fy & 255, Z = fz & 255;
    x -= (double)fx;
    y -= (double)fy;
    z -= (double)fz;
    double u = fade(x), v = fade(y), w = fade(z);

    /* Corner hashes; every index stays below 512. */
    int A = perm[X] + Y, AA = perm[A] + Z, AB = perm[A + 1] + Z;
    int B = perm[X + 1] + Y, BA = perm[B] + Z, BB = perm[B + 1] + Z;

    double x1 = x - 1.0, y1 = y - 1.0, z1 = z - 1.0;
    return lerp(w,
                lerp(v,
                     lerp(u, grad(perm[AA], x, y, z), grad(perm[BA], x1, y, z)),
                     lerp(u, grad(perm[AB], x, y1, z), grad(perm[BB], x1, y1, z))),
                lerp(v,
                     lerp(u, grad(perm[AA + 1], x, y, z1), grad(perm[BA + 1], x1, y, z1)),
                     lerp(u, grad(perm[AB + 1], x, y1, z1), grad(perm[BB + 1], x1, y1, z1))));
}

double perlin_ref_fbm3(const struct perlin_ref *p, double x, double y, double z,
                       int octaves, double lacunarity, double gain)
{
    double sum = 0.0, amp = 1.0, freq = 1.0;
    for (int i = 0; i < octaves; i++) {
        sum += amp * perlin_ref_noise3(p, x * freq, y * freq, z * freq);
        freq *= lacunarity;
        amp *= gain;
    }
    return sum;
}
