/*
 * main_study.c: the main study, 512x512, 8 frames per preset, one thread:
 * the reference (ta_render_scene_rows, double, batched) against float
 * evaluation (ta_evalf), one point per ta_eval call (n = 1; every 8th row),
 * the colour map as a sampled lookup of 16..1024 entries (value-only
 * program + LUT) and as a linear palette, the pixel-footprint octave cut,
 * the static scene (no motions, shapes or bindings: the animation
 * overhead) and 2 threads against 1 (wall time, and the larger thread's
 * CPU time: the frame time on idle cores). Targets 2 (animation overhead)
 * and 3 (threads).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

/* Replaces every time binding of the scene's base terms and colour map by
 * its value at ntime 0 (ta_effect_set_float unbinds). */
static void unbind_all(ta_scene *s)
{
    static const enum ta_effect_kind kinds[] = { TA_EFFECT_BASE, TA_EFFECT_COLOR };
    for (size_t k = 0; k < 2; k++) {
        for (size_t i = 0; i < ta_scene_count(s, kinds[k]); i++) {
            ta_effect *e = ta_scene_get(s, kinds[k], i);
            const struct ta_effect_info *in = ta_effect_info_of(e);
            for (size_t j = 0; j < in->nparams; j++) {
                double v;
                if (in->params[j].type != TA_PARAM_FLOAT)
                    continue;
                if (ta_effect_get_float(e, in->params[j].key, &v) == 0)
                    ta_effect_set_float(e, in->params[j].key, v, NULL);
            }
        }
    }
}

/* The colour map as knots of a spline over the value, when the program's
 * colour is one spline with constant knots applied to the value (read
 * from a program folded at the frame's ntime: knots may be bound to
 * time). */
struct cmap {
    int ok;
    enum ta_spline_basis basis;
    size_t nknots;
    double knots[TA_SPLINE_MAX_KNOTS][3];
};

/* The colour map of p (cm->ok 0 when there is none of that form). */
static void colour_map_of(const ta_prog *p, struct cmap *cm)
{
    struct ta_prog_stats ps;
    cm->ok = 0;
    if (ta_prog_stats(p, &ps) < 0 || ps.color_map < 0 || ps.color_nknots < 4)
        return;
    cm->basis = (enum ta_spline_basis)ps.color_map;
    cm->nknots = ps.color_nknots;
    memcpy(cm->knots, ps.color_knots, ps.color_nknots * sizeof(cm->knots[0]));
    cm->ok = 1;
}

/* Noise calls per point (ta_prog_stats: 1 per 3-D/4-D noise, 3 per vector
 * noise, one per started octave of a fractal sum), from the program folded
 * at one ntime so that octave counts are constants. */
static double prog_noise_calls(const ta_prog *p, double ntime)
{
    ta_prog *f = NULL;
    struct ta_prog_stats ps;
    double calls = -1;
    if (ta_prog_fold(&f, p, ntime, NULL) < 0)
        return -1;
    if (ta_prog_stats(f, &ps) == 0)
        calls = (double)ps.noise_calls;
    ta_prog_destroy(&f);
    return calls;
}

/* Whether the library's float row renderer draws this camera (an unlit
 * orthographic plane). */
static int is_plain_plane(const struct ta_scene_settings *st)
{
    return st->camera.kind == TA_CAMERA_PLANE && st->camera.projection == TA_PROJ_ORTHOGRAPHIC &&
           !st->camera.lit;
}

/* The bench's own row renderer, with the reference renderer's camera and
 * lighting, for the methods the library has no renderer for. */
enum rmode {
    RM_DOUBLE, /* ta_eval over the row (checks the camera against the library) */
    RM_N1,     /* ta_eval with n = 1 per pixel */
    RM_FLOAT,  /* ta_evalf over the row, shading in float */
    RM_VALUE,  /* ta_eval's value output only: writes value, N.L and the hit mask */
};

struct rbuf {
    int w;
    double *x, *y, *z, *r, *g, *b, *v, *ndl;
    float *xf, *yf, *zf, *rf, *gf, *bf;
    unsigned char *hit;
};

static void rbuf_init(struct rbuf *B, int w)
{
    B->w = w;
    B->x = bench_xmalloc((size_t)w * 8 * sizeof(double));
    B->y = B->x + w;
    B->z = B->y + w;
    B->r = B->z + w;
    B->g = B->r + w;
    B->b = B->g + w;
    B->v = B->b + w;
    B->ndl = B->v + w;
    B->xf = bench_xmalloc((size_t)w * 6 * sizeof(float));
    B->yf = B->xf + w;
    B->zf = B->yf + w;
    B->rf = B->zf + w;
    B->gf = B->rf + w;
    B->bf = B->gf + w;
    B->hit = bench_xmalloc((size_t)w);
}

static void rbuf_free(struct rbuf *B)
{
    free(B->x);
    free(B->xf);
    free(B->hit);
}

static void unit_light(const struct ta_scene_settings *st, double light[3])
{
    const struct ta_camera *c = &st->camera;
    double ll = sqrt(c->light[0] * c->light[0] + c->light[1] * c->light[1] +
                     c->light[2] * c->light[2]);
    for (int k = 0; k < 3; k++)
        light[k] = c->lit && ll > 0 ? c->light[k] / ll : 0;
}

/* Renders row j. For RM_VALUE, `out` receives w values (0 where the ray
 * misses), `ndl` the lighting term and `hit` the mask; otherwise `out` gets
 * 3 w interleaved RGB doubles. */
static int my_render_row(enum rmode mode, const ta_prog *p, double t,
                         const struct ta_scene_settings *st, int j, struct rbuf *B, double *out,
                         double *ndl_out, unsigned char *hit_out)
{
    const struct ta_camera *c = &st->camera;
    const int w = st->width;
    double light[3];
    size_t n = 0, m;
    int i, k, ret = 0;
    unit_light(st, light);
    for (i = 0; i < w; i++) {
        double hit[3] = { 0, 0, 0 }, nrm[3] = { 0, 0, 0 };
        B->hit[i] = (unsigned char)ta_camera_ray(st, i, j, hit, nrm);
        if (!B->hit[i])
            continue;
        B->x[n] = hit[0];
        B->y[n] = hit[1];
        B->z[n] = hit[2];
        B->ndl[n] = nrm[0] * light[0] + nrm[1] * light[1] + nrm[2] * light[2];
        n++;
    }
    switch (mode) {
    case RM_DOUBLE:
        ret = ta_eval(p, t, n, B->x, B->y, B->z, B->r, B->g, B->b, NULL);
        break;
    case RM_N1:
        for (m = 0; m < n && ret == 0; m++)
            ret = ta_eval(p, t, 1, B->x + m, B->y + m, B->z + m, B->r + m, B->g + m, B->b + m,
                          NULL);
        break;
    case RM_FLOAT:
        for (m = 0; m < n; m++) {
            B->xf[m] = (float)B->x[m];
            B->yf[m] = (float)B->y[m];
            B->zf[m] = (float)B->z[m];
        }
        ret = ta_evalf(p, (float)t, n, B->xf, B->yf, B->zf, B->rf, B->gf, B->bf, NULL);
        break;
    case RM_VALUE:
        ret = ta_eval(p, t, n, B->x, B->y, B->z, NULL, NULL, NULL, B->v);
        for (i = 0, m = 0; i < w; i++) {
            hit_out[i] = B->hit[i];
            if (!B->hit[i]) {
                out[i] = 0;
                ndl_out[i] = 0;
                continue;
            }
            out[i] = B->v[m];
            ndl_out[i] = B->ndl[m];
            m++;
        }
        return ret;
    }
    for (i = 0, m = 0; i < w; i++) {
        if (!B->hit[i]) {
            for (k = 0; k < 3; k++)
                out[3 * i + k] = c->background[k];
            continue;
        }
        if (mode == RM_FLOAT) {
            float col[3] = { B->rf[m], B->gf[m], B->bf[m] };
            float amb = (float)c->ambient, ndl = (float)B->ndl[m];
            for (k = 0; k < 3; k++) {
                if (c->lit)
                    col[k] *= amb + (1 - amb) * (ndl > 0 ? ndl : 0);
                out[3 * i + k] = (double)col[k];
            }
        } else {
            double col[3] = { B->r[m], B->g[m], B->b[m] };
            for (k = 0; k < 3; k++) {
                if (c->lit) {
                    double ndl = B->ndl[m] > 0 ? B->ndl[m] : 0;
                    col[k] *= c->ambient + (1 - c->ambient) * ndl;
                }
                out[3 * i + k] = col[k];
            }
        }
        m++;
    }
    return ret;
}

/* A whole frame through the float path: the library's float row renderer
 * for plain plane views, the bench's row renderer otherwise. */
static int render_float(const ta_prog *p, double t, const struct ta_scene_settings *st,
                        struct rbuf *B, float *fbuf, double *out)
{
    size_t np = (size_t)st->width * st->height;
    if (is_plain_plane(st)) {
        int r = ta_render_rowsf(p, t, &st->view, st->width, st->height, 0, st->height, fbuf);
        for (size_t i = 0; i < 3 * np; i++)
            out[i] = (double)fbuf[i];
        return r;
    }
    for (int j = 0; j < st->height; j++) {
        int r = my_render_row(RM_FLOAT, p, t, st, j, B, out + (size_t)j * 3 * st->width, NULL,
                              NULL);
        if (r < 0)
            return r;
    }
    return 0;
}

/* The colour-map lookup: `n` entries sampled at k/(n-1), linear in between. */
static void lut_build(const struct cmap *cm, int n, double (*lut)[3])
{
    for (int k = 0; k < n; k++)
        if (ta_spline_eval_color(cm->basis, (double)k / (n - 1), cm->nknots,
                                 (const double (*)[3])cm->knots, lut[k]) < 0)
            lut[k][0] = lut[k][1] = lut[k][2] = NAN;
}

static void lut_apply(const struct ta_scene_settings *st, const double (*lut)[3], int n,
                      size_t np, const double *val, const double *ndl, const unsigned char *hit,
                      double *out)
{
    const struct ta_camera *c = &st->camera;
    const double top = (double)(n - 1);
    for (size_t i = 0; i < np; i++) {
        double u = val[i], f, s = 1;
        int k, q;
        if (!hit[i]) {
            for (q = 0; q < 3; q++)
                out[3 * i + q] = c->background[q];
            continue;
        }
        if (!(u > 0))
            u = 0;
        if (u > 1)
            u = 1;
        u *= top;
        k = (int)u;
        if (k > n - 2)
            k = n - 2;
        f = u - k;
        if (c->lit)
            s = c->ambient + (1 - c->ambient) * (ndl[i] > 0 ? ndl[i] : 0);
        for (q = 0; q < 3; q++)
            out[3 * i + q] = (lut[k][q] + f * (lut[k + 1][q] - lut[k][q])) * s;
    }
}

/* The lookup table sizes. */
static const int lut_sizes[] = { 16, 64, 256, 1024 };
#define NLUT 4

/* The methods' slots in the per-frame timing and error arrays. */
enum mm {
    MM_REF,
    MM_FLOAT,
    MM_N1,
    MM_VALUE,   /* the value-only program (part of every LUT method) */
    MM_LUT0,    /* .. MM_LUT0 + NLUT - 1 */
    MM_LINEAR = MM_LUT0 + NLUT,
    MM_FOOT,
    MM_STATIC,
    MM_WALL1,
    MM_WALL2,
    MM_CPU2,    /* 2 threads: the larger thread CPU time (critical path) */
    MM_COUNT
};

/* Renders a frame of p into img with one thread, keeps the CPU time in
 * *best when lower, and adds the error against ref to e (when not NULL). */
static int timed_scene(const ta_prog *p, double t, const struct ta_scene_settings *st,
                       double *img, const double *ref, double *best, struct err_acc *e)
{
    double t0 = bench_cpu_s();
    if (ta_render_scene_rows(p, t, st, 0, st->height, img) < 0)
        return -1;
    t0 = bench_cpu_s() - t0;
    if (t0 < *best)
        *best = t0;
    if (e)
        bench_err_add(e, img, ref, 3 * (size_t)st->width * st->height);
    return 0;
}

/* One scene. */
static int main_scene(struct bench *ctx, int si)
{
    const int quick = ctx->quick;
    const char *name = bench_scene_names[si];
    const int W = quick ? 64 : 512, H = W, F = quick ? 2 : 8, reps = quick ? 1 : 3;
    const size_t np = (size_t)W * H;
    struct ta_scene_settings st;
    ta_scene *s = NULL, *sv = NULL, *ss = NULL, *sl = NULL;
    ta_prog *full = NULL, *pval = NULL, *pstat = NULL, *plin = NULL, *pfoot = NULL;
    struct rbuf B;
    double *ref, *img, *val, *ndl;
    float *fbuf;
    unsigned char *hit;
    double tbest[MM_COUNT];
    double tsum[MM_COUNT];
    struct err_acc e[MM_COUNT];
    double (*lut)[3] = bench_xmalloc(1024 * sizeof(*lut));
    int linear_differs = 1, lut_ok = 1, ret = -1, f, r, k;
    double n1_rows = 0;
    char *text;

    memset(tsum, 0, sizeof(tsum));
    memset(e, 0, sizeof(e));
    if (bench_load_preset(&s, name, W, H, F, &st) < 0)
        return -1;
    /* The value-only scene: the preset without its colour map. */
    {
        static const char *const k_color[] = { "color" };
        text = bench_strip_sections(ta_preset_text(name), k_color, 1);
        if (bench_load_text(&sv, text, name, &st) < 0) {
            free(text);
            goto done;
        }
        free(text);
    }
    /* The static scene: base terms and colour map only, unbound. */
    {
        static const char *const k_anim[] = { "motions", "shapes" };
        text = bench_strip_sections(ta_preset_text(name), k_anim, 2);
        if (bench_load_text(&ss, text, name, &st) < 0) {
            free(text);
            goto done;
        }
        free(text);
        unbind_all(ss);
    }
    /* The linear palette: the same colour map with interp = linear. */
    if (bench_load_preset(&sl, name, W, H, F, NULL) < 0)
        goto done;
    {
        ta_effect *c = ta_scene_get(sl, TA_EFFECT_COLOR, 0);
        double interp = -1;
        if (!c || ta_effect_get_float(c, "interp", &interp) < 0) {
            linear_differs = 0;
            bench_note(ctx, "%s: the colour map has no interp parameter: no linear-palette row",
                       name);
        } else if (interp != 0) {
            linear_differs = 0;
        } else if (ta_effect_set_enum(c, "interp", "linear", NULL) < 0) {
            linear_differs = 0;
        }
    }
    full = bench_make_prog(s, TA_DETAIL_FULL, name);
    pval = bench_make_prog(sv, TA_DETAIL_FULL, name);
    pstat = bench_make_prog(ss, TA_DETAIL_FULL, name);
    plin = bench_make_prog(sl, TA_DETAIL_FULL, name);
    pfoot = bench_make_prog(s, TA_DETAIL_FOOTPRINT, name);
    if (!full || !pval || !pstat || !plin || !pfoot)
        goto done;

    rbuf_init(&B, W);
    ref = bench_xmalloc(np * 3 * sizeof(double));
    img = bench_xmalloc(np * 3 * sizeof(double));
    val = bench_xmalloc(np * sizeof(double));
    ndl = bench_xmalloc(np * sizeof(double));
    hit = bench_xmalloc(np);
    fbuf = bench_xmalloc(np * 3 * sizeof(float));

    /* Sanity (untimed): the bench's camera equals the library's, and the
     * value-only program's value equals the full program's. */
    {
        double t0 = ta_scene_frame_time(s, F / 2);
        double *row = bench_xmalloc((size_t)W * 3 * sizeof(double));
        double *v2 = bench_xmalloc((size_t)W * sizeof(double));
        double *n2 = bench_xmalloc((size_t)W * sizeof(double));
        unsigned char *h2 = bench_xmalloc((size_t)W);
        int bad_cam = 0, bad_val = 0;
        for (int j = 0; j < H; j += H / 8 > 0 ? H / 8 : 1) {
            ta_render_scene_rows(full, t0, &st, j, j + 1, ref);
            my_render_row(RM_DOUBLE, full, t0, &st, j, &B, row, NULL, NULL);
            for (int i = 0; i < 3 * W; i++)
                bad_cam |= row[i] != ref[i];
            my_render_row(RM_VALUE, full, t0, &st, j, &B, val, ndl, hit);
            my_render_row(RM_VALUE, pval, t0, &st, j, &B, v2, n2, h2);
            for (int i = 0; i < W; i++)
                bad_val |= v2[i] != val[i];
        }
        if (bad_cam)
            bench_note(ctx, "%s: the bench's camera differs from ta_render_scene_rows", name);
        if (bad_val)
            bench_note(ctx, "%s: the value-only program's value differs from the full program's",
                       name);
        free(row);
        free(v2);
        free(n2);
        free(h2);
    }

    ctx->main[si].calls_anim = prog_noise_calls(full, 0.5);
    ctx->main[si].calls_static = prog_noise_calls(pstat, 0.5);
    ctx->main[si].has_static = 1;
    if (ta_prog_uses_time(pstat))
        snprintf(ctx->main[si].stat_note, sizeof(ctx->main[si].stat_note),
                 "the colour map itself changes over time (kept)");

    for (f = 0; f < F; f++) {
        double t = ta_scene_frame_time(s, f), t0, dt;
        struct cmap cm;
        cm.ok = 0;
        {
            ta_prog *fold = NULL;
            if (ta_prog_fold(&fold, full, t, NULL) == 0)
                colour_map_of(fold, &cm);
            ta_prog_destroy(&fold);
        }
        if (!cm.ok)
            lut_ok = 0;
        for (k = 0; k < MM_COUNT; k++)
            tbest[k] = INFINITY;
        for (r = 0; r < reps; r++) {
            const int first = r == 0;
            /* Reference: double, batched, one thread. */
            t0 = bench_cpu_s();
            dt = bench_wall_s();
            if (ta_render_scene_rows(full, t, &st, 0, H, ref) < 0)
                goto done_bufs;
            dt = bench_wall_s() - dt;
            t0 = bench_cpu_s() - t0;
            if (t0 < tbest[MM_REF])
                tbest[MM_REF] = t0;
            if (dt < tbest[MM_WALL1])
                tbest[MM_WALL1] = dt;
            /* Float. */
            t0 = bench_cpu_s();
            if (render_float(full, t, &st, &B, fbuf, img) < 0)
                goto done_bufs;
            t0 = bench_cpu_s() - t0;
            if (t0 < tbest[MM_FLOAT])
                tbest[MM_FLOAT] = t0;
            if (first)
                bench_err_add(&e[MM_FLOAT], img, ref, 3 * np);
            /* One point per call, every 8th row. */
            {
                int nr = 0;
                t0 = bench_cpu_s();
                for (int j = 0; j < H; j += 8, nr++)
                    if (my_render_row(RM_N1, full, t, &st, j, &B, img + (size_t)j * 3 * W, NULL,
                                      NULL) < 0)
                        goto done_bufs;
                t0 = (bench_cpu_s() - t0) * (double)H / nr;
                if (t0 < tbest[MM_N1])
                    tbest[MM_N1] = t0;
                if (first)
                    for (int j = 0; j < H; j += 8)
                        bench_err_add(&e[MM_N1], img + (size_t)j * 3 * W,
                                      ref + (size_t)j * 3 * W, 3 * (size_t)W);
                if (f == 0 && r == 0)
                    n1_rows = nr;
            }
            /* Value-only program, then each lookup. */
            t0 = bench_cpu_s();
            for (int j = 0; j < H; j++)
                if (my_render_row(RM_VALUE, pval, t, &st, j, &B, val + (size_t)j * W,
                                  ndl + (size_t)j * W, hit + (size_t)j * W) < 0)
                    goto done_bufs;
            t0 = bench_cpu_s() - t0;
            if (t0 < tbest[MM_VALUE])
                tbest[MM_VALUE] = t0;
            if (cm.ok) {
                for (k = 0; k < NLUT; k++) {
                    t0 = bench_cpu_s();
                    lut_build(&cm, lut_sizes[k], lut);
                    lut_apply(&st, (const double (*)[3])lut, lut_sizes[k], np, val, ndl, hit, img);
                    t0 = bench_cpu_s() - t0;
                    if (t0 < tbest[MM_LUT0 + k])
                        tbest[MM_LUT0 + k] = t0;
                    if (first)
                        bench_err_add(&e[MM_LUT0 + k], img, ref, 3 * np);
                }
            }
            /* Linear palette, footprint octave cut at this size, static
             * scene. */
            if (linear_differs && timed_scene(plin, t, &st, img, ref, &tbest[MM_LINEAR],
                                              first ? &e[MM_LINEAR] : NULL) < 0)
                goto done_bufs;
            if (timed_scene(pfoot, t, &st, img, ref, &tbest[MM_FOOT],
                            first ? &e[MM_FOOT] : NULL) < 0 ||
                timed_scene(pstat, t, &st, img, ref, &tbest[MM_STATIC],
                            first ? &e[MM_STATIC] : NULL) < 0)
                goto done_bufs;
            /* Two threads (wall time). */
            dt = bench_wall_s();
            if (bench_render_threads(full, t, &st, img, 2, &t0) < 0)
                goto done_bufs;
            dt = bench_wall_s() - dt;
            if (dt < tbest[MM_WALL2])
                tbest[MM_WALL2] = dt;
            if (t0 < tbest[MM_CPU2])
                tbest[MM_CPU2] = t0;
            if (first)
                bench_err_add(&e[MM_WALL2], img, ref, 3 * np);
        }
        for (k = 0; k < MM_COUNT; k++)
            tsum[k] += tbest[k];
    }

    {
        char errvs[40];
        const double ref_spf = tsum[MM_REF] / F;
        snprintf(errvs, sizeof(errvs), "c-double");
        struct {
            const char *method;
            int mm, has_err, ok;
            double spf;
            enum panel panel;
            const char *note;
        } out[] = {
            { "c-double", MM_REF, 1, 1, tsum[MM_REF] / F, PANEL_IMPL,
              "reference: ta_render_scene_rows, double, batched, 1 thread" },
            { "c-float", MM_FLOAT, 1, 1, tsum[MM_FLOAT] / F, PANEL_IMPL,
              is_plain_plane(&st) ? "ta_render_rowsf" : "ta_evalf rows, bench camera" },
            { "c-double-n1", MM_N1, 1, 1, tsum[MM_N1] / F, PANEL_IMPL,
              "ta_eval with n = 1 per pixel; every 8th row, time scaled to the frame" },
            { "lut-16", MM_LUT0, 1, lut_ok, (tsum[MM_VALUE] + tsum[MM_LUT0]) / F, PANEL_IMPL,
              "value-only program + 16-entry lookup (linear between entries)" },
            { "lut-64", MM_LUT0 + 1, 1, lut_ok, (tsum[MM_VALUE] + tsum[MM_LUT0 + 1]) / F,
              PANEL_IMPL, "value-only program + 64-entry lookup" },
            { "lut-256", MM_LUT0 + 2, 1, lut_ok, (tsum[MM_VALUE] + tsum[MM_LUT0 + 2]) / F,
              PANEL_IMPL, "value-only program + 256-entry lookup" },
            { "lut-1024", MM_LUT0 + 3, 1, lut_ok, (tsum[MM_VALUE] + tsum[MM_LUT0 + 3]) / F,
              PANEL_IMPL, "value-only program + 1024-entry lookup" },
            { "palette-linear", MM_LINEAR, 1, linear_differs, tsum[MM_LINEAR] / F, PANEL_IMPL,
              "the colour map with interp: linear" },
            { "footprint", MM_FOOT, 1, 1, tsum[MM_FOOT] / F, PANEL_NONE,
              "TA_DETAIL_FOOTPRINT at this size (error = removed detail)" },
            { "static", MM_STATIC, 1, 1, tsum[MM_STATIC] / F, PANEL_NONE,
              "no motions, shapes or bindings (animation overhead baseline)" },
            { "threads-1", MM_WALL1, 0, 1, tsum[MM_WALL1] / F, PANEL_NONE,
              "reference renderer, wall time, 1 thread" },
            { "threads-2", MM_WALL2, 1, 1, tsum[MM_WALL2] / F, PANEL_NONE,
              "reference renderer, wall time, 2 threads (8-row chunks dealt in turn)" },
            { "threads-2-cpu", MM_CPU2, 0, 1, tsum[MM_CPU2] / F, PANEL_NONE,
              "2 threads: the larger thread CPU time (frame time on idle cores); ratio vs "
              "c-double" },
        };
        for (size_t q = 0; q < sizeof(out) / sizeof(out[0]); q++) {
            struct row *rw;
            if (!out[q].ok) {
                if (out[q].mm == MM_LINEAR)
                    bench_note(ctx, "%s: palette-linear skipped: the colour map is already linear",
                               name);
                else if (out[q].mm == MM_LUT0)
                    bench_note(ctx,
                               "%s: lookup rows skipped: the colour map is not one spline of "
                               "constant knots",
                               name);
                continue;
            }
            rw = bench_row(ctx, "main", out[q].method, name);
            rw->spf = out[q].spf;
            rw->nsps = out[q].spf / (double)np * 1e9;
            rw->ratio = out[q].mm == MM_WALL1 || out[q].mm == MM_WALL2
                            ? out[q].spf / (tsum[MM_WALL1] / F)
                            : out[q].spf / ref_spf;
            rw->has_err = out[q].has_err;
            if (out[q].mm != MM_REF)
                rw->e = e[out[q].mm];
            else
                rw->e.n = 3.0 * (double)np * F;
            rw->w = W;
            rw->h = H;
            rw->frames = F;
            snprintf(rw->errvs, sizeof(rw->errvs), "%s", errvs);
            snprintf(rw->note, sizeof(rw->note), "%s", out[q].note);
            if (out[q].mm == MM_STATIC && ctx->main[si].stat_note[0])
                snprintf(rw->note + strlen(rw->note), sizeof(rw->note) - strlen(rw->note),
                         "; %s", ctx->main[si].stat_note);
            rw->panel = out[q].panel;
        }
        ctx->main[si].ref_cpu = tsum[MM_REF] / F;
        ctx->main[si].stat_cpu = tsum[MM_STATIC] / F;
        ctx->main[si].wall1 = tsum[MM_WALL1] / F;
        ctx->main[si].wall2 = tsum[MM_WALL2] / F;
        ctx->main[si].cpu2 = tsum[MM_CPU2] / F;
        printf("   %-10s ref %7.1f ms/frame (%5.0f ns/px), float %.2fx, n=1 %.2fx (%g rows), "
               "lut-256 %.2fx, static %.2fx, 2 threads %.2fx\n",
               name, ref_spf * 1e3, ref_spf / (double)np * 1e9, tsum[MM_FLOAT] / tsum[MM_REF],
               tsum[MM_N1] / tsum[MM_REF], n1_rows,
               (tsum[MM_VALUE] + tsum[MM_LUT0 + 2]) / tsum[MM_REF],
               tsum[MM_REF] / tsum[MM_STATIC], tsum[MM_WALL1] / tsum[MM_WALL2]);
        fflush(stdout);
    }
    ret = 0;
done_bufs:
    rbuf_free(&B);
    free(ref);
    free(img);
    free(val);
    free(ndl);
    free(hit);
    free(fbuf);
done:
    free(lut);
    ta_prog_destroy(&full);
    ta_prog_destroy(&pval);
    ta_prog_destroy(&pstat);
    ta_prog_destroy(&plin);
    ta_prog_destroy(&pfoot);
    ta_scene_destroy(&s);
    ta_scene_destroy(&sv);
    ta_scene_destroy(&ss);
    ta_scene_destroy(&sl);
    return ret;
}

int bench_main_study(struct bench *ctx)
{
    const int quick = ctx->quick;
    int fails = 0;
    printf("== main: %s, %d frames, 1 thread; ratios against c-double "
           "(ta_render_scene_rows)\n",
           quick ? "64x64" : "512x512", quick ? 2 : 8);
    for (int si = 0; si < NSCENES; si++)
        if (main_scene(ctx, si) < 0) {
            bench_note(ctx, "%s: main study failed", bench_scene_names[si]);
            fails++;
        }
    printf("\n");
    return fails;
}

/* Targets 2 (the animated scene costs at most its added noise calls, plus
 * 5 %, or 10 % more than the static one) and 3 (two threads 1.8 times as
 * fast as one). */
void bench_main_targets(const struct bench *ctx)
{
    /* 2: animation overhead. */
    {
        int ok = 1;
        for (int si = 0; si < NSCENES; si++) {
            const struct main_res *r = &ctx->main[si];
            double ov, target;
            const char *why;
            if (!r->has_static || r->stat_cpu <= 0)
                continue;
            ov = r->ref_cpu / r->stat_cpu;
            if (r->calls_static > 0 && r->calls_anim > r->calls_static) {
                target = 1.05 * r->calls_anim / r->calls_static;
                why = "noise calls";
            } else {
                target = 1.10;
                why = "no added noise";
            }
            ok &= ov <= target;
            printf("   (2) %-10s animated/static %.3fx; noise calls %g/%g; target <= %.3fx "
                   "(%s): %s\n",
                   bench_scene_names[si], ov, r->calls_anim, r->calls_static, target, why,
                   bench_verdict(ov <= target));
        }
        printf("   (2) overall: %s\n", bench_verdict(ok));
    }
    /* 3: threads. */
    {
        double w1 = 0, w2 = 0, c1 = 0, c2 = 0;
        for (int si = 0; si < NSCENES; si++) {
            const struct main_res *r = &ctx->main[si];
            if (r->wall2 <= 0 || r->cpu2 <= 0)
                continue;
            w1 += r->wall1;
            w2 += r->wall2;
            c1 += r->ref_cpu;
            c2 += r->cpu2;
            printf("   (3) %-10s 2 threads vs 1: wall %.2fx, CPU critical path %.2fx\n",
                   bench_scene_names[si], r->wall1 / r->wall2, r->ref_cpu / r->cpu2);
        }
        if (w2 > 0) {
            printf("   (3) overall, wall time: %.2fx [>= 1.8]: %s (as measured; load from other "
                   "processes lowers it)\n",
                   w1 / w2, bench_verdict(w1 / w2 >= 1.8));
            printf("   (3) overall, CPU critical path (1-thread CPU time / larger thread's CPU "
                   "time): %.2fx [>= 1.8]: %s\n",
                   c1 / c2, bench_verdict(c1 / c2 >= 1.8));
        }
    }
}
