/*
 * spline.c: RSL-style uniform cubic splines and palettes (see spline.h).
 *
 * The evaluation order below is part of the contract: the emitters write
 * the same arithmetic out in SL and SDL, so keep it literally:
 *   value clamped to [0,1]; nseg = (N - 4)/step + 1; u = nseg * value;
 *   seg = min(floor(u), nseg - 1); t = u - seg; i = seg * step;
 *   c_j = ((M[j][0]*k[i] + M[j][1]*k[i+1]) + M[j][2]*k[i+2]) + M[j][3]*k[i+3];
 *   result = ((c0*t + c1)*t + c2)*t + c3.
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "texanim/spline.h"
#include "internal.h"

struct basis_info {
    const char *name;
    int step;
    double m[16]; /* row-major; rows for t^3, t^2, t, 1 */
};

static const struct basis_info bases[TA_SPLINE_BASIS_COUNT] = {
    /* TA_SPLINE_CATMULL_ROM */
    { "catmull-rom", 1,
      { -0.5,  1.5, -1.5,  0.5,
         1.0, -2.5,  2.0, -0.5,
        -0.5,  0.0,  0.5,  0.0,
         0.0,  1.0,  0.0,  0.0 } },
    /* TA_SPLINE_LINEAR */
    { "linear", 1,
      {  0.0,  0.0,  0.0,  0.0,
         0.0,  0.0,  0.0,  0.0,
         0.0, -1.0,  1.0,  0.0,
         0.0,  1.0,  0.0,  0.0 } },
    /* TA_SPLINE_BSPLINE */
    { "bspline", 1,
      { -1.0 / 6.0,  1.0 / 2.0, -1.0 / 2.0,  1.0 / 6.0,
         1.0 / 2.0, -1.0,        1.0 / 2.0,  0.0,
        -1.0 / 2.0,  0.0,        1.0 / 2.0,  0.0,
         1.0 / 6.0,  2.0 / 3.0,  1.0 / 6.0,  0.0 } },
    /* TA_SPLINE_BEZIER */
    { "bezier", 3,
      { -1.0,  3.0, -3.0,  1.0,
         3.0, -6.0,  3.0,  0.0,
        -3.0,  3.0,  0.0,  0.0,
         1.0,  0.0,  0.0,  0.0 } },
    /* TA_SPLINE_HERMITE: geometry (P0, T0, P1, T1) */
    { "hermite", 2,
      {  2.0,  1.0, -2.0,  1.0,
        -3.0, -2.0,  3.0, -1.0,
         0.0,  1.0,  0.0,  0.0,
         1.0,  0.0,  0.0,  0.0 } },
};

static int basis_valid(enum ta_spline_basis b)
{
    return (int)b >= 0 && (int)b < (int)TA_SPLINE_BASIS_COUNT;
}

const char *ta_spline_basis_name(enum ta_spline_basis b)
{
    if (!basis_valid(b))
        return NULL;
    return bases[b].name;
}

int ta_spline_basis_from_name(const char *name, enum ta_spline_basis *out)
{
    int i;
    if (!name || !out)
        return TA_ERR_INVAL;
    for (i = 0; i < (int)TA_SPLINE_BASIS_COUNT; i++) {
        if (strcmp(name, bases[i].name) == 0) {
            *out = (enum ta_spline_basis)i;
            return 0;
        }
    }
    return TA_ERR_NOTFOUND;
}

int ta_spline_basis_matrix(enum ta_spline_basis b, double m[16], int *step)
{
    if (!basis_valid(b) || !m || !step)
        return TA_ERR_INVAL;
    memcpy(m, bases[b].m, sizeof(bases[b].m));
    *step = bases[b].step;
    return 0;
}

/* 0 when nknots is valid for basis b (b already known to be valid). */
static int knots_valid(enum ta_spline_basis b, size_t nknots)
{
    if (nknots < 4 || nknots > TA_SPLINE_MAX_KNOTS)
        return 0;
    switch (b) {
    case TA_SPLINE_HERMITE: return nknots % 2 == 0;
    case TA_SPLINE_BEZIER: return (nknots - 4) % 3 == 0;
    default: return 1;
    }
}

int ta_spline_check(enum ta_spline_basis b, size_t nknots, struct ta_error *err)
{
    if (!basis_valid(b))
        return ta_fail(err, NULL, TA_ERR_INVAL, "unknown spline basis %d", (int)b);
    if (knots_valid(b, nknots))
        return 0;
    switch (b) {
    case TA_SPLINE_HERMITE:
        return ta_fail(err, NULL, TA_ERR_INVAL,
                       "hermite spline needs an even number of knots from 4 to %d "
                       "(point, tangent, point, tangent, ...), got %zu",
                       TA_SPLINE_MAX_KNOTS, nknots);
    case TA_SPLINE_BEZIER:
        return ta_fail(err, NULL, TA_ERR_INVAL,
                       "bezier spline needs 3m + 4 knots (4, 7, 10, ..., %d), got %zu",
                       (TA_SPLINE_MAX_KNOTS - 4) / 3 * 3 + 4, nknots);
    default:
        return ta_fail(err, NULL, TA_ERR_INVAL, "%s spline needs 4 to %d knots, got %zu",
                       bases[b].name, TA_SPLINE_MAX_KNOTS, nknots);
    }
}

/*
 * The one evaluation path for float, colour and palette splines. Knot j is
 * at knots[j * stride]; the arguments are already validated.
 */
static double eval_core(const struct basis_info *bi, double value, size_t nknots,
                        const double *knots, size_t stride)
{
    const double *m = bi->m;
    size_t step = (size_t)bi->step;
    size_t nseg, seg, i;
    double v, u, fseg, t, c[4], k0, k1, k2, k3;
    int j;

    v = value < 0 ? 0 : (value > 1 ? 1 : value);
    nseg = (nknots - 4) / step + 1;
    u = (double)nseg * v;
    fseg = floor(u);
    if (fseg > (double)(nseg - 1))
        fseg = (double)(nseg - 1);
    seg = (size_t)fseg;
    t = u - fseg;
    i = seg * step;

    k0 = knots[(i + 0) * stride];
    k1 = knots[(i + 1) * stride];
    k2 = knots[(i + 2) * stride];
    k3 = knots[(i + 3) * stride];
    for (j = 0; j < 4; j++)
        c[j] = ((m[4 * j + 0] * k0 + m[4 * j + 1] * k1) + m[4 * j + 2] * k2) + m[4 * j + 3] * k3;
    return ((c[0] * t + c[1]) * t + c[2]) * t + c[3];
}

int ta_spline_eval(enum ta_spline_basis b, double value, size_t nknots, const double *knots,
                   double *result)
{
    if (!basis_valid(b) || !knots || !result || isnan(value) || !knots_valid(b, nknots))
        return TA_ERR_INVAL;
    *result = eval_core(&bases[b], value, nknots, knots, 1);
    return 0;
}

static void eval_color_core(const struct basis_info *bi, double value, size_t nknots,
                            const double (*knots)[3], double result[3])
{
    double r[3];
    int ch;
    for (ch = 0; ch < 3; ch++)
        r[ch] = eval_core(bi, value, nknots, &knots[0][ch], 3);
    /* Written last so that result may alias a knot. */
    result[0] = r[0];
    result[1] = r[1];
    result[2] = r[2];
}

int ta_spline_eval_color(enum ta_spline_basis b, double value, size_t nknots,
                         const double (*knots)[3], double result[3])
{
    if (!basis_valid(b) || !knots || !result || isnan(value) || !knots_valid(b, nknots))
        return TA_ERR_INVAL;
    eval_color_core(&bases[b], value, nknots, knots, result);
    return 0;
}

int ta_palette_eval(enum ta_palette_interp interp, double value, size_t n,
                    const double (*colors)[3], double result[3])
{
    double knots[TA_PALETTE_MAX + 2][3];
    enum ta_spline_basis b;
    size_t i;

    switch (interp) {
    case TA_PALETTE_CATMULL_ROM: b = TA_SPLINE_CATMULL_ROM; break;
    case TA_PALETTE_LINEAR: b = TA_SPLINE_LINEAR; break;
    default: return TA_ERR_INVAL;
    }
    if (!colors || !result || isnan(value) || n < 1 || n > TA_PALETTE_MAX)
        return TA_ERR_INVAL;
    if (n == 1) {
        double r0 = colors[0][0], r1 = colors[0][1], r2 = colors[0][2];
        result[0] = r0;
        result[1] = r1;
        result[2] = r2;
        return 0;
    }
    memcpy(knots[0], colors[0], sizeof(knots[0]));
    for (i = 0; i < n; i++)
        memcpy(knots[i + 1], colors[i], sizeof(knots[0]));
    memcpy(knots[n + 1], colors[n - 1], sizeof(knots[0]));
    eval_color_core(&bases[b], value, n + 2, (const double (*)[3])knots, result);
    return 0;
}
