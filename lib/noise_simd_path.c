/*
 * noise_simd_path.c: the batched noise kernels of one SIMD path, built once
 * per x86 vector path (meson.build) with TA_SIMD_PATH (avx2, avx512) and
 * that path's compiler flags, and always with -ffp-contract=off: a fused
 * multiply-add would round differently from the reference. The kernels are
 * written with the path's intrinsics (noise_avx2_tmpl.h,
 * noise_avx512_tmpl.h), which fuse only where the product is exact, so that
 * the one rounding is the reference's; the fractal sums over them are the
 * reference's (noise_fractal_tmpl.h).
 */
#include <stdint.h>
#include <string.h>

#include "noise_int.h"
#include "noise_simd.h"

#define TA_PCAT2(a, b) a##b
#define TA_PCAT(a, b) TA_PCAT2(a, b)

/* The path's hand-written kernels: the batched 3-D and 4-D signed noise
 * (a5_* or a2_* snoise3_b_d, snoise3_b_f, snoise4_b_d, snoise4_b_f). */
#if defined(__AVX512F__) && defined(__AVX512DQ__)
#include "noise_avx512_tmpl.h"
#define KN(name) TA_PCAT(a5_, name)
#elif defined(__AVX2__) && defined(__FMA__)
#include "noise_avx2_tmpl.h"
#define KN(name) TA_PCAT(a2_, name)
#else
#error "noise_simd_path.c: built for a path without hand-written kernels (meson.build)"
#endif

/* The fractal sums over those kernels, in the reference's order. */
#define TA_NB 64
#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)

#define REAL double
#define FN(name) CAT(name, _d)
#define TA_FRACTAL_N3 KN(snoise3_b_d)
#define TA_FRACTAL_N4 KN(snoise4_b_d)
#include "noise_fractal_tmpl.h"
#undef TA_FRACTAL_N3
#undef TA_FRACTAL_N4
#undef FN
#undef REAL

#define REAL float
#define FN(name) CAT(name, _f)
#define TA_FRACTAL_N3 KN(snoise3_b_f)
#define TA_FRACTAL_N4 KN(snoise4_b_f)
#include "noise_fractal_tmpl.h"
#undef TA_FRACTAL_N3
#undef TA_FRACTAL_N4
#undef FN
#undef REAL

const struct ta_noise_kernels TA_PCAT(ta_noise_kernels_, TA_SIMD_PATH) = {
    KN(snoise3_b_d), KN(snoise3_b_f), KN(snoise4_b_d), KN(snoise4_b_f), fractal_b_d, fractal_b_f,
};
