/*
 * timefn.h: time functions f(t) that map [0,1] onto [0,1] (the paper's
 * eq. 2, 4 and 5). Every function clamps its argument to [0,1] first, so
 * f(t) for t outside [0,1] is f(0) or f(1).
 *
 *   identity      f(t) = t
 *   inverse       f(t) = 1 - t
 *   power         f(t) = t^p, p > 0
 *   smoothstep    f(t) = t^2 (3 - 2t)
 *   ease-in       f(t) = 1 - cos(t pi/2)
 *   ease-out      f(t) = sin(t pi/2)
 *   ease-in-out   f(t) = (1 - cos(t pi)) / 2
 *   piecewise     linear through points (t_0 = 0, y_0), ..., (t_m = 1, y_m)
 *                 with strictly increasing t and every y in [0,1]:
 *                 f(t) = y_0 + sum_k (y_{k+1} - y_k) clamp((t - t_k)/(t_{k+1} - t_k), 0, 1)
 *
 * All but piecewise are bijective on [0,1]; a piecewise function is
 * bijective when its y are strictly monotone from 0 to 1 or from 1 to 0.
 */
#ifndef TEXANIM_TIMEFN_H
#define TEXANIM_TIMEFN_H

#include "texanim/common.h"

#ifdef __cplusplus
extern "C" {
#endif

enum ta_timefn_kind {
    TA_TIMEFN_IDENTITY = 0,
    TA_TIMEFN_INVERSE,
    TA_TIMEFN_POWER,
    TA_TIMEFN_SMOOTHSTEP,
    TA_TIMEFN_EASE_IN,
    TA_TIMEFN_EASE_OUT,
    TA_TIMEFN_EASE_IN_OUT,
    TA_TIMEFN_PIECEWISE,
    TA_TIMEFN_KIND_COUNT
};

#define TA_TIMEFN_MAX_POINTS 16

struct ta_timefn {
    enum ta_timefn_kind kind;
    double p;                             /* exponent of power */
    int npoints;                          /* piecewise: 2..TA_TIMEFN_MAX_POINTS */
    double t[TA_TIMEFN_MAX_POINTS];       /* piecewise: t[0] = 0 < ... < t[n-1] = 1 */
    double y[TA_TIMEFN_MAX_POINTS];       /* piecewise: values in [0,1] */
};

/* Fills the identity function. */
TA_API void ta_timefn_default(struct ta_timefn *f);
/* The name of a kind ("identity", "inverse", "power", "smoothstep",
 * "ease-in", "ease-out", "ease-in-out", "piecewise") or NULL. */
TA_API const char *ta_timefn_kind_name(enum ta_timefn_kind k);
TA_API int ta_timefn_kind_from_name(const char *name, enum ta_timefn_kind *out);

/* Checks that f is well-formed and maps [0,1] into [0,1]; 0 or TA_ERR_RANGE. */
TA_API int ta_timefn_check(const struct ta_timefn *f, struct ta_error *err);
/* Checks, in addition, that f is a bijection of [0,1] (eq. 5); 0 or TA_ERR_RANGE. */
TA_API int ta_timefn_check_bijective(const struct ta_timefn *f, struct ta_error *err);

/* Evaluates f(t) (f must pass ta_timefn_check; otherwise NaN is returned). */
TA_API double ta_timefn_eval(const struct ta_timefn *f, double t);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_TIMEFN_H */
