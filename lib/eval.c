/*
 * eval.c: evaluation of programs over blocks of points, and the C
 * reference renderer.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "noise_int.h"
#include "prog_int.h"
#include "texanim/spline.h"

/* Points per block: large enough to amortise the per-node dispatch, small
 * enough for the live slots to stay in cache. */
#define TA_BLOCK 128

/* Computes every uniform node once (scalar, double) into uval[3*i..]. */
static int ta_eval_uniforms(const struct ta_prog *p, double ntime, double *uval)
{
    const struct ta_ir *ir = &p->ir;
    double params[TA_MAX_PARAMS], argv[TA_SPLINE_MAX_KNOTS + 1][3];
    size_t i;
    for (i = 0; i < p->nparams; i++)
        params[i] = p->params[i].def;
    memset(uval, 0, 3 * sizeof(*uval));
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *n = &ir->nodes[i];
        uint32_t k;
        if (!n->uniform) {
            uval[3 * i] = uval[3 * i + 1] = uval[3 * i + 2] = 0;
            continue;
        }
        for (k = 0; k < n->nargs; k++)
            memcpy(argv[k], uval + 3 * ta_ir_args(ir, n)[k], sizeof(argv[k]));
        ta_ir_eval_node(ir, n, (const double (*)[3])argv, ntime, params, uval + 3 * i);
    }
    return 0;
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
#include "eval_tmpl.h"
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
#include "eval_tmpl.h"

static int check_eval(const ta_prog *p, double ntime, size_t n, const void *x, const void *y,
                      const void *z)
{
    if (!p || !ta_isfinite(ntime) || (n && (!x || !y || !z)))
        return TA_ERR_INVAL;
    return 0;
}

int ta_eval(const ta_prog *p, double ntime, size_t n, const double *x, const double *y,
            const double *z, double *r, double *g, double *b, double *value)
{
    int ret = check_eval(p, ntime, n, x, y, z);
    if (ret < 0)
        return ret;
    return eval_d(p, ntime, n, x, y, z, r, g, b, value);
}

int ta_evalf(const ta_prog *p, float ntime, size_t n, const float *x, const float *y,
             const float *z, float *r, float *g, float *b, float *value)
{
    int ret = check_eval(p, ntime, n, x, y, z);
    if (ret < 0)
        return ret;
    return eval_f(p, ntime, n, x, y, z, r, g, b, value);
}

static int check_render(const ta_prog *p, double ntime, const struct ta_view *v, int w, int h,
                        int row0, int row1, const void *rgb)
{
    if (!p || !v || !rgb || !ta_isfinite(ntime) || w < 1 || h < 1 || w > TA_MAX_IMAGE_SIZE ||
        h > TA_MAX_IMAGE_SIZE || row0 < 0 || row1 > h || row0 > row1)
        return TA_ERR_INVAL;
    if (!ta_isfinite(v->x0) || !ta_isfinite(v->x1) || !ta_isfinite(v->y0) ||
        !ta_isfinite(v->y1) || !ta_isfinite(v->z))
        return TA_ERR_INVAL;
    return 0;
}

int ta_render_rows(const ta_prog *p, double ntime, const struct ta_view *v, int w, int h,
                   int row0, int row1, double *rgb)
{
    double *buf;
    int ret = check_render(p, ntime, v, w, h, row0, row1, rgb), j, i;
    if (ret < 0)
        return ret;
    buf = malloc((size_t)w * 6 * sizeof(*buf));
    if (!buf)
        return TA_ERR_NOMEM;
    for (i = 0; i < w; i++)
        buf[i] = v->x0 + (i + 0.5) * (v->x1 - v->x0) / w;
    for (i = 0; i < w; i++)
        buf[2 * w + i] = v->z;
    for (j = row0; j < row1 && ret == 0; j++) {
        double yy = v->y1 - (j + 0.5) * (v->y1 - v->y0) / h;
        double *out = rgb + (size_t)(j - row0) * 3 * w;
        for (i = 0; i < w; i++)
            buf[w + i] = yy;
        ret = ta_eval(p, ntime, (size_t)w, buf, buf + w, buf + 2 * w, buf + 3 * w, buf + 4 * w,
                      buf + 5 * w, NULL);
        for (i = 0; i < w; i++) {
            out[3 * i] = buf[3 * w + i];
            out[3 * i + 1] = buf[4 * w + i];
            out[3 * i + 2] = buf[5 * w + i];
        }
    }
    free(buf);
    return ret;
}

int ta_render_rowsf(const ta_prog *p, double ntime, const struct ta_view *v, int w, int h,
                    int row0, int row1, float *rgb)
{
    float *buf;
    int ret = check_render(p, ntime, v, w, h, row0, row1, rgb), j, i;
    if (ret < 0)
        return ret;
    buf = malloc((size_t)w * 6 * sizeof(*buf));
    if (!buf)
        return TA_ERR_NOMEM;
    for (i = 0; i < w; i++)
        buf[i] = (float)(v->x0 + (i + 0.5) * (v->x1 - v->x0) / w);
    for (i = 0; i < w; i++)
        buf[2 * w + i] = (float)v->z;
    for (j = row0; j < row1 && ret == 0; j++) {
        float yy = (float)(v->y1 - (j + 0.5) * (v->y1 - v->y0) / h);
        float *out = rgb + (size_t)(j - row0) * 3 * w;
        for (i = 0; i < w; i++)
            buf[w + i] = yy;
        ret = ta_evalf(p, (float)ntime, (size_t)w, buf, buf + w, buf + 2 * w, buf + 3 * w,
                       buf + 4 * w, buf + 5 * w, NULL);
        for (i = 0; i < w; i++) {
            out[3 * i] = buf[3 * w + i];
            out[3 * i + 1] = buf[4 * w + i];
            out[3 * i + 2] = buf[5 * w + i];
        }
    }
    free(buf);
    return ret;
}
