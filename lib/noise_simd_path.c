/*
 * noise_simd_path.c: the batched noise kernels of one SIMD path, built once
 * per x86 vector path (meson.build) with TA_SIMD_PATH (avx2, avx512) and
 * that path's compiler flags, and always with -ffp-contract=off: a fused
 * multiply-add would round differently from the reference. (The
 * hand-written kernels of noise_avx2_tmpl.h and noise_avx512_tmpl.h fuse
 * only where the product is exact, so that the one rounding is the
 * reference's.)
 */
#include <stdint.h>
#include <string.h>

#include "noise_int.h"
#include "noise_simd.h"

#define TA_PCAT2(a, b) a##b
#define TA_PCAT(a, b) TA_PCAT2(a, b)

/* The widest vector of the path, in bytes. */
#if defined(__AVX512F__)
#define TA_VBYTES 64
#elif defined(__AVX__)
#define TA_VBYTES 32
#else
#define TA_VBYTES 16
#endif

#ifndef TA_LANES_D
#define TA_LANES_D (TA_VBYTES / 4)
#endif

/* AVX-512 has hand-written 3-D and 4-D kernels (noise_avx512_tmpl.h); the
 * templates below then use them for the fractal sums too. */
#if defined(__AVX512F__) && defined(__AVX512DQ__)
#include "noise_avx512_tmpl.h"
#define SNOISE3_B_D a5_snoise3_b_d
#define SNOISE3_B_F a5_snoise3_b_f
#define SNOISE4_B_D a5_snoise4_b_d
#define SNOISE4_B_F a5_snoise4_b_f
#elif defined(__AVX2__) && defined(__FMA__)
/* AVX2 has hand-written 3-D and 4-D kernels (noise_avx2_tmpl.h). */
#include "noise_avx2_tmpl.h"
#define SNOISE3_B_D a2_snoise3_b_d
#define SNOISE3_B_F a2_snoise3_b_f
#define SNOISE4_B_D a2_snoise4_b_d
#define SNOISE4_B_F a2_snoise4_b_f
#endif

#define REAL double
#define RINT int64_t
#define RUINT uint64_t
#define SFX _d
#define LIT(x) x
#define L TA_LANES_D
#define SPLIT_REF ta_noise_split_d
#define SPLIT_W_REF ta_noise_split_w_d
/* (a seed in 0..288 and a period in 1..289 pass through unchanged) */
#define SNOISE3_REF ta_snoise3
#define SNOISE4_REF ta_snoise4
#ifdef SNOISE3_B_D
#define SNOISE3_B_FAST SNOISE3_B_D
#endif
#ifdef SNOISE4_B_D
#define SNOISE4_B_FAST SNOISE4_B_D
#endif
#include "noise_simd_tmpl.h"
#undef SNOISE3_B_FAST
#undef SNOISE4_B_FAST
#undef REAL
#undef RINT
#undef RUINT
#undef SFX
#undef LIT
#undef L
#undef SPLIT_REF
#undef SPLIT_W_REF
#undef SNOISE3_REF
#undef SNOISE4_REF

#define REAL float
#define RINT int32_t
#define RUINT uint32_t
#define SFX _f
#define LIT(x) x##f
#define L (TA_VBYTES / 4)
#define SPLIT_REF ta_noise_split_f
#define SPLIT_W_REF ta_noise_split_w_f
#define SNOISE3_REF ta_snoise3f
#define SNOISE4_REF ta_snoise4f
#ifdef SNOISE3_B_F
#define SNOISE3_B_FAST SNOISE3_B_F
#endif
#ifdef SNOISE4_B_F
#define SNOISE4_B_FAST SNOISE4_B_F
#endif
#include "noise_simd_tmpl.h"
#undef SNOISE3_B_FAST
#undef SNOISE4_B_FAST
#undef REAL
#undef RINT
#undef RUINT
#undef SFX
#undef LIT
#undef L
#undef SPLIT_REF
#undef SPLIT_W_REF
#undef SNOISE3_REF
#undef SNOISE4_REF

#ifndef SNOISE3_B_D
#define SNOISE3_B_D snoise3_b_d
#define SNOISE3_B_F snoise3_b_f
#endif
#ifndef SNOISE4_B_D
#define SNOISE4_B_D snoise4_b_d
#define SNOISE4_B_F snoise4_b_f
#endif

const struct ta_noise_kernels TA_PCAT(ta_noise_kernels_, TA_SIMD_PATH) = {
    SNOISE3_B_D, SNOISE3_B_F, SNOISE4_B_D, SNOISE4_B_F, fractal_b_d, fractal_b_f,
};
