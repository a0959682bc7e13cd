/*
 * timefn.c: time functions f: [0,1] -> [0,1] (see timefn.h).
 *
 * The arithmetic of ta_timefn_eval is part of the contract (the emitters
 * write the same expressions out), so keep the operation order literally.
 */
#include <math.h>
#include <string.h>

#include "texanim/timefn.h"
#include "internal.h"

#define TF_PI 3.141592653589793
#define TF_HALF_PI 1.5707963267948966

static const char *const kind_names[TA_TIMEFN_KIND_COUNT] = {
    "identity", "inverse", "power", "smoothstep",
    "ease-in", "ease-out", "ease-in-out", "piecewise",
};

static int kind_valid(enum ta_timefn_kind k)
{
    return (int)k >= 0 && (int)k < (int)TA_TIMEFN_KIND_COUNT;
}

void ta_timefn_default(struct ta_timefn *f)
{
    if (!f)
        return;
    memset(f, 0, sizeof(*f));
    f->kind = TA_TIMEFN_IDENTITY;
    /* Identity in every parameterisation, so switching kind stays valid. */
    f->p = 1.0;
    f->npoints = 2;
    f->t[0] = 0.0;
    f->t[1] = 1.0;
    f->y[0] = 0.0;
    f->y[1] = 1.0;
}

const char *ta_timefn_kind_name(enum ta_timefn_kind k)
{
    if (!kind_valid(k))
        return NULL;
    return kind_names[k];
}

int ta_timefn_kind_from_name(const char *name, enum ta_timefn_kind *out)
{
    int i;
    if (!name || !out)
        return TA_ERR_INVAL;
    for (i = 0; i < (int)TA_TIMEFN_KIND_COUNT; i++) {
        if (strcmp(name, kind_names[i]) == 0) {
            *out = (enum ta_timefn_kind)i;
            return 0;
        }
    }
    return TA_ERR_NOTFOUND;
}

static int check_piecewise(const struct ta_timefn *f, struct ta_error *err)
{
    int n = f->npoints, k;

    if (n < 2 || n > TA_TIMEFN_MAX_POINTS)
        return ta_fail(err, NULL, TA_ERR_RANGE,
                       "piecewise time function: needs 2 to %d points, got %d",
                       TA_TIMEFN_MAX_POINTS, n);
    for (k = 0; k < n; k++) {
        if (!isfinite(f->t[k]))
            return ta_fail(err, NULL, TA_ERR_RANGE,
                           "piecewise time function: t[%d] = %g is not finite", k, f->t[k]);
        if (!isfinite(f->y[k]))
            return ta_fail(err, NULL, TA_ERR_RANGE,
                           "piecewise time function: y[%d] = %g is not finite", k, f->y[k]);
        if (f->y[k] < 0 || f->y[k] > 1)
            return ta_fail(err, NULL, TA_ERR_RANGE,
                           "piecewise time function: y[%d] = %g is outside [0,1]", k, f->y[k]);
    }
    if (f->t[0] != 0)
        return ta_fail(err, NULL, TA_ERR_RANGE,
                       "piecewise time function: t[0] must be 0, got %g", f->t[0]);
    for (k = 1; k < n; k++) {
        if (!(f->t[k] > f->t[k - 1]))
            return ta_fail(err, NULL, TA_ERR_RANGE,
                           "piecewise time function: t must increase strictly "
                           "(t[%d] = %g after t[%d] = %g)",
                           k, f->t[k], k - 1, f->t[k - 1]);
    }
    if (f->t[n - 1] != 1)
        return ta_fail(err, NULL, TA_ERR_RANGE,
                       "piecewise time function: t[%d] (the last) must be 1, got %g", n - 1,
                       f->t[n - 1]);
    return 0;
}

int ta_timefn_check(const struct ta_timefn *f, struct ta_error *err)
{
    if (!f)
        return ta_fail(err, NULL, TA_ERR_INVAL, "time function is NULL");
    if (!kind_valid(f->kind))
        return ta_fail(err, NULL, TA_ERR_RANGE, "unknown time function kind %d", (int)f->kind);
    switch (f->kind) {
    case TA_TIMEFN_POWER:
        if (!isfinite(f->p) || !(f->p > 0))
            return ta_fail(err, NULL, TA_ERR_RANGE,
                           "power time function: exponent p = %g must be finite and > 0", f->p);
        return 0;
    case TA_TIMEFN_PIECEWISE:
        return check_piecewise(f, err);
    default:
        return 0;
    }
}

int ta_timefn_check_bijective(const struct ta_timefn *f, struct ta_error *err)
{
    int r = ta_timefn_check(f, err);
    int n, k, up;

    if (r != 0 || f->kind != TA_TIMEFN_PIECEWISE)
        return r;
    n = f->npoints;
    if (!((f->y[0] == 0 && f->y[n - 1] == 1) || (f->y[0] == 1 && f->y[n - 1] == 0)))
        return ta_fail(err, NULL, TA_ERR_RANGE,
                       "piecewise time function is not a bijection of [0,1]: its ends "
                       "y[0] = %g and y[%d] = %g must be 0 and 1 (or 1 and 0)",
                       f->y[0], n - 1, f->y[n - 1]);
    up = f->y[n - 1] > f->y[0];
    for (k = 1; k < n; k++) {
        if (up ? !(f->y[k] > f->y[k - 1]) : !(f->y[k] < f->y[k - 1]))
            return ta_fail(err, NULL, TA_ERR_RANGE,
                           "piecewise time function is not a bijection of [0,1]: y must %s "
                           "strictly (y[%d] = %g after y[%d] = %g)",
                           up ? "increase" : "decrease", k, f->y[k], k - 1, f->y[k - 1]);
    }
    return 0;
}

static double clampf(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

double ta_timefn_eval(const struct ta_timefn *f, double t)
{
    double r;
    int k;

    if (ta_timefn_check(f, NULL) != 0)
        return NAN;
    t = t < 0 ? 0 : (t > 1 ? 1 : t);
    switch (f->kind) {
    case TA_TIMEFN_IDENTITY: return t;
    case TA_TIMEFN_INVERSE: return 1 - t;
    case TA_TIMEFN_POWER: return pow(t, f->p);
    case TA_TIMEFN_SMOOTHSTEP: return t * t * (3 - 2 * t);
    case TA_TIMEFN_EASE_IN: return 1 - cos(t * TF_HALF_PI);
    case TA_TIMEFN_EASE_OUT: return sin(t * TF_HALF_PI);
    case TA_TIMEFN_EASE_IN_OUT: return (1 - cos(t * TF_PI)) * 0.5;
    case TA_TIMEFN_PIECEWISE:
        r = f->y[0];
        for (k = 0; k + 1 < f->npoints; k++)
            r = r + (f->y[k + 1] - f->y[k]) *
                        clampf((t - f->t[k]) / (f->t[k + 1] - f->t[k]), 0, 1);
        return r;
    default:
        return NAN;
    }
}
