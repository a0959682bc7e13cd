/*
 * cpu.c: run-time choice of the SIMD path (see cpu.h).
 */
#include <stdlib.h>
#include <string.h>

#include "cpu.h"

static const char *const simd_names[TA_SIMD_COUNT] = { "portable", "avx2", "avx512" };

const char *ta_simd_name(enum ta_simd level)
{
    return (unsigned)level < TA_SIMD_COUNT ? simd_names[level] : NULL;
}

int ta_simd_supported(enum ta_simd level)
{
    switch (level) {
    case TA_SIMD_PORTABLE:
        return 1;
#if defined(TA_HAVE_X86_PATHS)
    case TA_SIMD_AVX2:
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case TA_SIMD_AVX512:
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
               __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl");
#endif
    default:
        return 0;
    }
}

static enum ta_simd simd_choose(void)
{
    const char *env = getenv("TEXANIM_SIMD");
    int best = TA_SIMD_PORTABLE, cap = TA_SIMD_COUNT - 1, k;
    if (env && *env) {
        for (k = 0; k < TA_SIMD_COUNT; k++)
            if (!strcmp(env, simd_names[k]))
                cap = k;
    }
    for (k = 1; k <= cap; k++)
        if (ta_simd_supported((enum ta_simd)k))
            best = k;
    return (enum ta_simd)best;
}

enum ta_simd ta_simd_level(void)
{
    /* 0 = not chosen yet; otherwise level + 1. Racing first calls compute
     * the same value. */
    static int cached;
    int v = __atomic_load_n(&cached, __ATOMIC_ACQUIRE);
    if (!v) {
        v = (int)simd_choose() + 1;
        __atomic_store_n(&cached, v, __ATOMIC_RELEASE);
    }
    return (enum ta_simd)(v - 1);
}
