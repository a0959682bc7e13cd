/*
 * eval.c: evaluation of programs over blocks of points, and the C
 * reference renderer.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cpu.h"
#include "eval_int.h"
#include "expand.h"
#include "internal.h"
#include "noise_int.h"
#include "prog_int.h"
#include "texanim/spline.h"

#define REAL double
#define SFX _d
#include "eval_tmpl.h"
#undef REAL
#undef SFX

#define REAL float
#define SFX _f
#include "eval_tmpl.h"
#undef REAL
#undef SFX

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
    return eval_d(p, ta_simd_level(), ntime, n, x, y, z, r, g, b, value);
}

int ta_evalf(const ta_prog *p, float ntime, size_t n, const float *x, const float *y,
             const float *z, float *r, float *g, float *b, float *value)
{
    int ret = check_eval(p, ntime, n, x, y, z);
    if (ret < 0)
        return ret;
    return eval_f(p, ta_simd_level(), ntime, n, x, y, z, r, g, b, value);
}

int ta_eval_path(const ta_prog *p, enum ta_simd path, double ntime, size_t n, const double *x,
                 const double *y, const double *z, double *r, double *g, double *b,
                 double *value)
{
    int ret = check_eval(p, ntime, n, x, y, z);
    if (ret < 0)
        return ret;
    if (!ta_simd_supported(path))
        return TA_ERR_INVAL;
    return eval_d(p, path, ntime, n, x, y, z, r, g, b, value);
}

int ta_evalf_path(const ta_prog *p, enum ta_simd path, float ntime, size_t n, const float *x,
                  const float *y, const float *z, float *r, float *g, float *b, float *value)
{
    int ret = check_eval(p, ntime, n, x, y, z);
    if (ret < 0)
        return ret;
    if (!ta_simd_supported(path))
        return TA_ERR_INVAL;
    return eval_f(p, path, ntime, n, x, y, z, r, g, b, value);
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

int ta_camera_ray(const struct ta_scene_settings *st, int i, int j, double hit[3], double nrm[3])
{
    const struct ta_camera *c = &st->camera;
    const struct ta_view *v = &st->view;
    double px = v->x0 + (i + 0.5) * (v->x1 - v->x0) / st->width;
    double py = v->y1 - (j + 0.5) * (v->y1 - v->y0) / st->height;
    double o[3], d[3];
    if (c->projection == TA_PROJ_ORTHOGRAPHIC) {
        o[0] = px;
        o[1] = py;
        o[2] = v->z + c->distance;
        d[0] = 0;
        d[1] = 0;
        d[2] = -1;
    } else {
        double tx = tan(c->fov * 3.141592653589793 / 360.0);
        double sx = (2.0 * (i + 0.5) / st->width - 1.0) * tx;
        double sy = (1.0 - 2.0 * (j + 0.5) / st->height) * tx * st->height / st->width;
        double len = sqrt(sx * sx + sy * sy + 1.0);
        o[0] = 0;
        o[1] = 0;
        o[2] = (c->kind == TA_CAMERA_PLANE ? v->z : 0) + c->distance;
        d[0] = sx / len;
        d[1] = sy / len;
        d[2] = -1.0 / len;
    }
    if (c->kind == TA_CAMERA_PLANE) {
        double t = (v->z - o[2]) / d[2];
        hit[0] = o[0] + t * d[0];
        hit[1] = o[1] + t * d[1];
        hit[2] = v->z;
        nrm[0] = 0;
        nrm[1] = 0;
        nrm[2] = 1;
        return 1;
    } else {
        /* |o + t d|^2 = r^2, nearest t */
        double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
        double cc = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - c->radius * c->radius;
        double disc = b * b - cc, t;
        int k;
        if (disc < 0)
            return 0;
        /* the nearest intersection in front of the eye */
        t = -b - sqrt(disc);
        if (t < 0)
            t = -b + sqrt(disc);
        if (t < 0)
            return 0;
        for (k = 0; k < 3; k++) {
            hit[k] = o[k] + t * d[k];
            nrm[k] = hit[k] / c->radius;
        }
        return 1;
    }
}

int ta_render_scene_rows(const ta_prog *p, double ntime, const struct ta_scene_settings *st,
                         int row0, int row1, double *rgb)
{
    const struct ta_camera *c;
    double *buf, light[3] = { 0, 0, 0 }, ll;
    unsigned char *hitmask;
    int w, j, i, k, ret = 0;
    if (!p || !st || !rgb || !ta_isfinite(ntime) || st->width < 1 || st->height < 1 ||
        st->width > TA_MAX_IMAGE_SIZE || st->height > TA_MAX_IMAGE_SIZE || row0 < 0 ||
        row1 > st->height || row0 > row1)
        return TA_ERR_INVAL;
    c = &st->camera;
    w = st->width;
    ll = sqrt(c->light[0] * c->light[0] + c->light[1] * c->light[1] + c->light[2] * c->light[2]);
    if (c->lit && !(ll > 0))
        return TA_ERR_INVAL;
    for (k = 0; k < 3 && c->lit; k++)
        light[k] = c->light[k] / ll;
    buf = malloc((size_t)w * 9 * sizeof(*buf));
    hitmask = malloc((size_t)w);
    if (!buf || !hitmask) {
        free(buf);
        free(hitmask);
        return TA_ERR_NOMEM;
    }
    for (j = row0; j < row1 && ret == 0; j++) {
        double *out = rgb + (size_t)(j - row0) * 3 * w;
        size_t n = 0, m;
        for (i = 0; i < w; i++) {
            double hit[3], nrm[3];
            hitmask[i] = (unsigned char)ta_camera_ray(st, i, j, hit, nrm);
            if (!hitmask[i])
                continue;
            buf[n] = hit[0];
            buf[w + n] = hit[1];
            buf[2 * w + n] = hit[2];
            buf[6 * w + n] = nrm[0] * light[0] + nrm[1] * light[1] + nrm[2] * light[2];
            n++;
        }
        ret = ta_eval(p, ntime, n, buf, buf + w, buf + 2 * w, buf + 3 * w, buf + 4 * w,
                      buf + 5 * w, NULL);
        for (i = 0, m = 0; i < w; i++) {
            if (!hitmask[i]) {
                for (k = 0; k < 3; k++)
                    out[3 * i + k] = c->background[k];
                continue;
            }
            for (k = 0; k < 3; k++) {
                double col = buf[(3 + k) * w + m];
                if (c->lit) {
                    double ndl = buf[6 * w + m] > 0 ? buf[6 * w + m] : 0;
                    col *= c->ambient + (1 - c->ambient) * ndl;
                }
                out[3 * i + k] = col;
            }
            m++;
        }
    }
    free(buf);
    free(hitmask);
    return ret;
}

int ta_xeval(const struct ta_xprog *x, double ntime, size_t n, const double *px,
             const double *py, const double *pz, double *r, double *g, double *b, double *value)
{
    if (!x || !x->src || (n && (!px || !py || !pz)))
        return TA_ERR_INVAL;
    return xeval_d(x, ntime, n, px, py, pz, r, g, b, value);
}

int ta_xevalf(const struct ta_xprog *x, float ntime, size_t n, const float *px, const float *py,
              const float *pz, float *r, float *g, float *b, float *value)
{
    if (!x || !x->src || (n && (!px || !py || !pz)))
        return TA_ERR_INVAL;
    return xeval_f(x, ntime, n, px, py, pz, r, g, b, value);
}
