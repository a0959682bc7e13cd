/*
 * eval_kern.c: the op kernels and the block loop of the evaluator, for
 * double and float (eval_kern_tmpl.h). meson.build compiles this file once
 * per SIMD path (lib/cpu.h) with TA_EVAL_PATH set to the path's name and
 * the path's instruction set; every build uses -ffp-contract=off, so no
 * path fuses a multiply and an add that the reference rounds twice, and
 * the calls to exp, sin, cos, pow and atan2 stay scalar libm calls (no
 * vector libm: its results differ in the last bits). Floor, sqrt, min,
 * max and selects vectorise only to instructions that round exactly as
 * the scalar code does, so every path gives the same bits.
 * -fno-trapping-math is what lets GCC vectorise floor (a rounding
 * instruction that raises no flag) and if-convert the spline loop; no
 * result depends on the floating-point flags.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "eval_int.h"
#include "noise_int.h"
#include "texanim/spline.h"

#ifndef TA_EVAL_PATH
#error "TA_EVAL_PATH must name the SIMD path (portable, avx2, avx512)"
#endif

#define EV_CAT2(a, b) a##b
#define EV_CAT(a, b) EV_CAT2(a, b)
#define EV_PATH(name) EV_CAT(name, TA_EVAL_PATH)

/* Whether nknots is valid for basis b (as lib/spline.c requires). */
static int spline_knots_ok(int b, size_t nk)
{
    if (b < 0 || b >= (int)TA_SPLINE_BASIS_COUNT || nk < 4 || nk > TA_SPLINE_MAX_KNOTS)
        return 0;
    if (b == TA_SPLINE_HERMITE)
        return nk % 2 == 0;
    if (b == TA_SPLINE_BEZIER)
        return (nk - 4) % 3 == 0;
    return 1;
}

#define REAL double
#define SFX _d
#define LIT(x) x
#define M_FLOOR floor
#define M_SQRT sqrt
#define M_POW pow
#define M_EXP exp
#define M_SIN sin
#define M_COS cos
#define M_ATAN2 atan2
#define SNOISE3_B ta_snoise3_batch
#define SNOISE4_B ta_snoise4_batch
#define FRACTAL_B ta_fractal_batch
#define ECALL struct ta_ecall_d
#include "eval_kern_tmpl.h"
#undef REAL
#undef SFX
#undef LIT
#undef M_FLOOR
#undef M_SQRT
#undef M_POW
#undef M_EXP
#undef M_SIN
#undef M_COS
#undef M_ATAN2
#undef SNOISE3_B
#undef SNOISE4_B
#undef FRACTAL_B
#undef ECALL

#define REAL float
#define SFX _f
#define LIT(x) x##f
#define M_FLOOR floorf
#define M_SQRT sqrtf
#define M_POW powf
#define M_EXP expf
#define M_SIN sinf
#define M_COS cosf
#define M_ATAN2 atan2f
#define SNOISE3_B ta_snoise3f_batch
#define SNOISE4_B ta_snoise4f_batch
#define FRACTAL_B ta_fractalf_batch
#define ECALL struct ta_ecall_f
#include "eval_kern_tmpl.h"
