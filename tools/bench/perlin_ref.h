/*
 * perlin_ref.h: a plain scalar implementation of Ken Perlin's improved noise
 * (SIGGRAPH 2002), used by texanim-bench as the speed baseline.
 *
 * Written from the published description: a 512-entry permutation table
 * (a 256-permutation repeated), the quintic fade 6t^5 - 15t^4 + 10t^3,
 * linear interpolation, and Perlin's 16 gradient directions chosen by
 * hash & 15. Unlike the paper's grad(), the gradient is read from small
 * constant component tables, so there is no data-dependent branch and
 * scattered points cost the same as coherent ones.
 *
 * The permutation is generated (not Perlin's published one) by a
 * Fisher-Yates shuffle driven by a xorshift32 generator seeded from `seed`:
 * the same seed always gives the same table. No global mutable state; a
 * filled struct may be shared read-only between threads.
 *
 * Not part of the library, not installed.
 */
#ifndef TEXANIM_TOOLS_PERLIN_REF_H
#define TEXANIM_TOOLS_PERLIN_REF_H

struct perlin_ref {
    unsigned char perm[512]; /* perm[i] == perm[i + 256] for i < 256 */
};

/* Fills the permutation table deterministically from `seed`. */
void perlin_ref_init(struct perlin_ref *p, unsigned seed);

/* Signed improved noise, in about [-1,1]; 0 at every integer lattice point.
 * Coordinates must satisfy |x|,|y|,|z| < 2^31 - 1 (int-cast floor). */
double perlin_ref_noise3(const struct perlin_ref *p, double x, double y, double z);

/* fBm: sum over i in 0..octaves-1 of gain^i * noise(lacunarity^i * P). */
double perlin_ref_fbm3(const struct perlin_ref *p, double x, double y, double z,
                       int octaves, double lacunarity, double gain);

#endif /* TEXANIM_TOOLS_PERLIN_REF_H */
