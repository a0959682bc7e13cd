/*
 * cpu.h: the SIMD paths the library has and which one this CPU runs.
 *
 * The kernels that vectorise are built once per path (compiler flags per
 * path, see meson.build) and chosen at run time. The environment variable
 * TEXANIM_SIMD (portable, avx2, avx512) lowers the choice; a path the CPU
 * lacks is never chosen. Every path gives the same bits.
 */
#ifndef TA_CPU_H
#define TA_CPU_H

enum ta_simd {
    TA_SIMD_PORTABLE = 0, /* the baseline of the build target (SSE2 on x86-64) */
    TA_SIMD_AVX2,         /* AVX2 + FMA (x86-64-v3) */
    TA_SIMD_AVX512,       /* AVX-512 F, DQ, BW, VL (x86-64-v4) */
    TA_SIMD_COUNT,
};

/* Whether this build has the path and this CPU can run it. */
int ta_simd_supported(enum ta_simd level);
/* The path evaluation uses: the best supported one, lowered by
 * TEXANIM_SIMD. Read once per process (thread-safe). */
enum ta_simd ta_simd_level(void);
/* "portable", "avx2", "avx512"; NULL past the end. */
const char *ta_simd_name(enum ta_simd level);

#endif /* TA_CPU_H */
