/*
 * spline.h: splines with the semantics of the RenderMan Shading Language
 * `spline()` function, and palettes built on them.
 *
 * A spline of basis B over N knots k[0..N-1] has nseg = (N - 4)/step + 1
 * uniform segments (step 1 for catmull-rom, bspline and linear, 2 for
 * hermite, 3 for bezier). The parameter is clamped to [0,1], then
 *     u = nseg * value, seg = min(floor(u), nseg - 1), t = u - seg,
 *     result = [t^3 t^2 t 1] . M_B . [k[i] k[i+1] k[i+2] k[i+3]]^T, i = seg*step.
 * For catmull-rom the first and last knots only shape the end tangents:
 * value 0 gives k[1] and value 1 gives k[N-2]. The clamped parameter keeps
 * every basis continuous at the ends (unlike renderers that snap to a knot).
 *
 * Valid knot counts: catmull-rom, bspline, linear: N >= 4; hermite: N >= 4
 * and even (knots are point, tangent, point, tangent, ...); bezier:
 * N = 3m + 4 for m >= 0. Anything else is TA_ERR_INVAL.
 *
 * Polynomial evaluation order (reproduced by every emitter): the four
 * coefficients c_j = sum_k M[j][k] * k[i+k] (k = 0..3 in order), then
 * ((c0 * t + c1) * t + c2) * t + c3.
 */
#ifndef TEXANIM_SPLINE_H
#define TEXANIM_SPLINE_H

#include <stddef.h>

#include "texanim/common.h"

#ifdef __cplusplus
extern "C" {
#endif

enum ta_spline_basis {
    TA_SPLINE_CATMULL_ROM = 0, /* RSL "catmull-rom" (the default) */
    TA_SPLINE_LINEAR,          /* RSL "linear" */
    TA_SPLINE_BSPLINE,         /* RSL "bspline" */
    TA_SPLINE_BEZIER,          /* RSL "bezier" */
    TA_SPLINE_HERMITE,         /* RSL "hermite" */
    TA_SPLINE_BASIS_COUNT
};

/* The largest knot count a spline accepts (a 64-colour palette plus its
 * doubled ends fits). */
#define TA_SPLINE_MAX_KNOTS 80
/* Palettes hold 1..TA_PALETTE_MAX colours. */
#define TA_PALETTE_MAX 64

/* The RSL name of a basis ("catmull-rom", ...), or NULL if out of range. */
TA_API const char *ta_spline_basis_name(enum ta_spline_basis b);
/* Looks up a basis by its RSL name; returns 0 or TA_ERR_NOTFOUND. */
TA_API int ta_spline_basis_from_name(const char *name, enum ta_spline_basis *out);
/* The basis matrix M (row-major, rows for t^3, t^2, t, 1) and the step. */
TA_API int ta_spline_basis_matrix(enum ta_spline_basis b, double m[16], int *step);

/* Checks that `nknots` is valid for basis `b`; 0 or TA_ERR_INVAL. */
TA_API int ta_spline_check(enum ta_spline_basis b, size_t nknots, struct ta_error *err);

/* Evaluates a float spline; returns 0 or a negative error (result untouched). */
TA_API int ta_spline_eval(enum ta_spline_basis b, double value, size_t nknots,
                          const double *knots, double *result);
/* Evaluates a colour spline: `knots` holds nknots RGB triples. */
TA_API int ta_spline_eval_color(enum ta_spline_basis b, double value, size_t nknots,
                                const double (*knots)[3], double result[3]);

/* Interpolation of a palette. */
enum ta_palette_interp {
    TA_PALETTE_CATMULL_ROM = 0, /* catmull-rom colour spline (the paper's choice) */
    TA_PALETTE_LINEAR,          /* piecewise-linear between colours */
};

/* Maps a texture value through a palette of n colours (1..TA_PALETTE_MAX):
 * value 0 gives colours[0], value 1 gives colours[n-1], value k/(n-1) gives
 * colours[k]. The palette is the spline over the knots
 * (c0, c0, c1, ..., c[n-1], c[n-1]): the end colours are doubled. A palette
 * of one colour is that colour everywhere. The catmull-rom curve can leave
 * the hull of the colours between knots (overshoot); it is not clamped here. */
TA_API int ta_palette_eval(enum ta_palette_interp interp, double value, size_t n,
                           const double (*colors)[3], double result[3]);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_SPLINE_H */
