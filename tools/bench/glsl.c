/*
 * glsl.c: the GLSL study, in texanim-bench where EGL and OpenGL ES 3 are
 * found (tests/gl/glrun.h: Mesa's llvmpipe on EGL's surfaceless platform;
 * skipped otherwise, and in `texanim bench`, which links no GL): each
 * scene's fragment shader (`emit --backend glsl`) at 256x256, 8 frames,
 * llvmpipe on one thread (LP_NUM_THREADS=1 unless the environment sets
 * it), the draw's wall time (the shortest of the repetitions, compiling
 * and reading back not counted) against the double C reference of the same
 * frames (thread CPU time), and the linear float framebuffer's error
 * against that reference.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

#include <math.h>

/* The geometric mean over the measured scenes (no target: reported). */
void bench_glsl_summary(const struct bench *ctx)
{
    double lr = 0, rms = 0, mx = 0;
    int n = 0;
    for (int si = 0; si < NSCENES; si++)
        if (ctx->glsl[si].ok) {
            lr += log(ctx->glsl[si].ns_glsl / ctx->glsl[si].ns_c);
            rms = ctx->glsl[si].rms > rms ? ctx->glsl[si].rms : rms;
            mx = ctx->glsl[si].max > mx ? ctx->glsl[si].max : mx;
            n++;
        }
    if (n)
        printf("   GLSL on llvmpipe, 1 thread, per pixel against the double C reference: %.2fx "
               "(geometric mean of %d scenes), rms error up to %.2g, max %.2g (reported)\n",
               exp(lr / n), n, rms, mx);
    else
        printf("   GLSL: not measured\n");
}

#ifdef TA_BENCH_GL
#include "glrun.h"

#define GW 256
#define GH 256
#define GF 8

static int glsl_scene(struct bench *ctx, struct gl_ctx *gc, int si, float *gpu, double *ref,
                      double *frgb)
{
    const char *name = bench_scene_names[si];
    const int W = ctx->quick ? 32 : GW, H = ctx->quick ? 32 : GH, FR = ctx->quick ? 2 : GF;
    const int reps = ctx->quick ? 2 : 4; /* the first draw compiles the shader (llvmpipe) */
    const size_t np = (size_t)W * H;
    struct ta_scene_settings st;
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error e;
    struct err_acc acc = { 0, 0, 0 };
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    double tg = 0, tc = 0;
    char err[4096];
    int ok = -1;
    if (bench_load_preset(&s, name, W, H, FR, &st) < 0)
        return -1;
    if (!(p = bench_make_prog(s, TA_DETAIL_FULL, name)))
        goto out;
    ta_emit_params_default(&ep);
    ep.backend = "glsl";
    ep.part = "fragment";
    ep.width = W;
    ep.height = H;
    if (ta_emit(p, &ep, &t, &e) < 0) {
        bench_note(ctx, "GLSL: %s: %s", name, e.msg);
        goto out;
    }
    for (int f = 0; f < FR; f++) {
        const double nt = ta_scene_frame_time(s, f);
        struct gl_uniform u = { "ntime", (float)nt };
        double best = 0, bc = 0;
        if (gl_render_timed(gc, t.data, W, H, &u, 1, reps, &best, gpu, err, sizeof(err)) != 0) {
            bench_note(ctx, "GLSL: %s: %s", name, err);
            ta_text_free(&t);
            goto out;
        }
        for (int r = 0; r < reps; r++) {
            double t0 = bench_cpu_s(), dt;
            ta_render_scene_rows(p, nt, &st, 0, H, ref);
            dt = bench_cpu_s() - t0;
            if (r == 0 || dt < bc)
                bc = dt;
        }
        for (size_t k = 0; k < 3 * np; k++)
            frgb[k] = gpu[4 * (k / 3) + k % 3];
        bench_err_add(&acc, frgb, ref, 3 * np);
        tg += best;
        tc += bc;
    }
    ta_text_free(&t);
    {
        struct row *rw = bench_row(ctx, "glsl", "glsl-llvmpipe", name);
        rw->spf = tg / FR;
        rw->nsps = rw->spf / (double)np * 1e9;
        rw->ratio = tg / tc;
        rw->has_err = 1;
        rw->e = acc;
        rw->w = W;
        rw->h = H;
        rw->frames = FR;
        rw->panel = PANEL_IMPL;
        snprintf(rw->errvs, sizeof(rw->errvs), "c-double");
        snprintf(rw->note, sizeof(rw->note),
                 "fragment shader on %s, LP_NUM_THREADS=%s, draw wall time; ratio vs c-double "
                 "at this size (thread CPU time)",
                 gl_renderer(gc), getenv("LP_NUM_THREADS") ? getenv("LP_NUM_THREADS") : "");
        rw = bench_row(ctx, "glsl", "c-double", name);
        rw->spf = tc / FR;
        rw->nsps = rw->spf / (double)np * 1e9;
        rw->ratio = 1;
        rw->w = W;
        rw->h = H;
        rw->frames = FR;
        snprintf(rw->note, sizeof(rw->note), "C reference at the GLSL size (CPU time)");
    }
    ctx->glsl[si].ok = 1;
    ctx->glsl[si].ns_glsl = tg / FR / (double)np * 1e9;
    ctx->glsl[si].ns_c = tc / FR / (double)np * 1e9;
    ctx->glsl[si].rms = bench_err_rms(&acc);
    ctx->glsl[si].max = acc.max;
    printf("   %-11s %10.1f %10.1f %7.2fx %10.2g %10.2g\n", name, ctx->glsl[si].ns_glsl,
           ctx->glsl[si].ns_c, tg / tc, ctx->glsl[si].rms, acc.max);
    ok = 0;
out:
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    return ok;
}

void bench_glsl(struct bench *ctx)
{
    char err[512] = "";
    struct gl_ctx *gc;
    float *gpu;
    double *ref, *frgb;
    setenv("LP_NUM_THREADS", "1", 0); /* before the driver starts its threads */
    gc = gl_open(err, sizeof(err));
    if (!gc) {
        bench_note(ctx, "GLSL study skipped: %s", err);
        return;
    }
    ctx->did_glsl = 1;
    printf("== GLSL: the fragment shader on %s (LP_NUM_THREADS=%s), %dx%d x %d frames, "
           "against the double C reference\n\n",
           gl_renderer(gc), getenv("LP_NUM_THREADS"), ctx->quick ? 32 : GW, ctx->quick ? 32 : GH,
           ctx->quick ? 2 : GF);
    printf("   %-11s %10s %10s %8s %10s %10s\n", "scene", "GLSL ns/px", "C ns/px", "ratio", "rms",
           "max");
    gpu = bench_xmalloc(sizeof(float) * 4 * GW * GH);
    ref = bench_xmalloc(sizeof(double) * 3 * GW * GH);
    frgb = bench_xmalloc(sizeof(double) * 3 * GW * GH);
    for (int si = 0; si < NSCENES; si++)
        if (glsl_scene(ctx, gc, si, gpu, ref, frgb) < 0)
            bench_note(ctx, "GLSL: %s not measured", bench_scene_names[si]);
    printf("\n");
    free(gpu);
    free(ref);
    free(frgb);
    gl_close(gc);
}
#else
void bench_glsl(struct bench *ctx)
{
    bench_note(ctx, "GLSL study: not in this build (texanim-bench has it where EGL and "
                    "OpenGL ES 3 are found)");
}
#endif
