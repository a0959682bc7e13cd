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
 *
 * Against the GLSL noise users pick, when $TEXANIM_BENCH_WEBGL_NOISE names
 * the src folder of Stefan Gustavson's webgl-noise (classicnoise3D.glsl,
 * noise3D.glsl; read at run time, never part of texanim): one noise and an
 * 8-octave fBm per pixel on a 512x512 grid at the noise study's spacings
 * (1/32 and 1.618, z = 0.3125), texanim's exact noise (the `value` of a
 * scene with one noise or fbm term) against `cnoise` (classic Perlin) and
 * `snoise` (simplex) summed the same way, draw wall times in one process.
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
        struct row *rw = bench_row_timed(ctx, "glsl", "glsl-llvmpipe", name, tg / FR, W, H, FR);
        rw->ratio = tg / tc;
        rw->has_err = 1;
        rw->e = acc;
        rw->panel = PANEL_IMPL;
        ctx->glsl[si].ns_glsl = rw->nsps;
        snprintf(rw->errvs, sizeof(rw->errvs), "c-double");
        snprintf(rw->note, sizeof(rw->note),
                 "fragment shader on %s, LP_NUM_THREADS=%s, draw wall time; ratio vs c-double "
                 "at this size (thread CPU time)",
                 gl_renderer(gc), getenv("LP_NUM_THREADS") ? getenv("LP_NUM_THREADS") : "");
        rw = bench_row_timed(ctx, "glsl", "c-double", name, tc / FR, W, H, FR);
        rw->ratio = 1;
        snprintf(rw->note, sizeof(rw->note), "C reference at the GLSL size (CPU time)");
        ctx->glsl[si].ns_c = rw->nsps;
    }
    ctx->glsl[si].ok = 1;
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

/* The webgl-noise comparison (see the top of the file). */
#define PW 512

static char *read_text(const char *dir, const char *file)
{
    char path[1024];
    FILE *f;
    long n;
    char *b;
    if (cli_fmt(path, sizeof(path), "%s/%s", dir, file) < 0 || !(f = fopen(path, "rb")))
        return NULL;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || n > (1 << 20) ||
        fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return NULL;
    }
    b = bench_xmalloc((size_t)n + 1);
    if (fread(b, 1, (size_t)n, f) != (size_t)n) {
        fclose(f);
        free(b);
        return NULL;
    }
    b[n] = 0;
    fclose(f);
    return b;
}

/* Our snippet of a one-term scene ("noise: {scale: 1}" or "fbm: {scale:
 * 1, octaves: 8}"); NULL on failure (noted). */
static char *own_snippet(struct bench *ctx, const char *term)
{
    char text[512];
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error e;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    char *out = NULL;
    snprintf(text, sizeof(text),
             "texanim: 1\nframes: 2\nsize: [64, 64]\nbase:\n  - %s\ncolor:\n  palette:\n"
             "    colors: [[0, 0, 0], [1, 1, 1]]\n",
             term);
    if (bench_load_text(&s, text, "glsl-peer", NULL) < 0)
        return NULL;
    if ((p = bench_make_prog(s, TA_DETAIL_FULL, "glsl-peer"))) {
        ta_emit_params_default(&ep);
        ep.backend = "glsl";
        ep.part = "snippet";
        ep.prefix = "ta";
        if (ta_emit(p, &ep, &t, &e) == 0) {
            out = bench_xmalloc(strlen(t.data) + 1);
            strcpy(out, t.data);
            ta_text_free(&t);
        } else {
            bench_note(ctx, "GLSL peer: %s", e.msg);
        }
    }
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    return out;
}

/* Draws body + main() evaluating expr at P over the PW x PW grid; the
 * shortest draw in ns per pixel, or -1. */
static double peer_draw(struct bench *ctx, struct gl_ctx *gc, const char *body, const char *expr,
                        const char *spacing, float *px)
{
    size_t n = strlen(body) + 1024;
    char *src = bench_xmalloc(n), err[4096];
    struct gl_uniform u = { "ntime", 0.0f };
    double best = -1;
    snprintf(src, n,
             "#version 300 es\nprecision highp float;\nuniform highp float ntime;\n"
             "out vec4 t_out;\n%s\nvoid main() {\n"
             "    highp vec3 P = vec3((gl_FragCoord.x - 0.5) * %s, (gl_FragCoord.y - 0.5) * %s, "
             "0.3125);\n    highp float v = %s;\n    t_out = vec4(v, v, v, 1.0);\n}\n",
             body, spacing, spacing, expr);
    if (gl_render_timed(gc, src, PW, PW, &u, 1, ctx->quick ? 2 : 7, &best, px, err,
                        sizeof(err)) != 0) {
        bench_note(ctx, "GLSL peer: %s", err);
        best = -1;
    } else {
        best *= 1e9 / ((double)PW * PW);
    }
    free(src);
    return best;
}

static void glsl_peer(struct bench *ctx, struct gl_ctx *gc, float *px)
{
    static const char *const spacing[2] = { "0.03125", "1.618" };
    const char *dir = getenv("TEXANIM_BENCH_WEBGL_NOISE");
    char *cn, *sn, *own1, *own8, *fb;
    if (!dir || !*dir) {
        bench_note(ctx, "GLSL against webgl-noise: not run (set TEXANIM_BENCH_WEBGL_NOISE to "
                        "the src folder of github.com/stegu/webgl-noise)");
        return;
    }
    cn = read_text(dir, "classicnoise3D.glsl");
    sn = read_text(dir, "noise3D.glsl");
    own1 = own_snippet(ctx, "noise: {scale: 1}");
    own8 = own_snippet(ctx, "fbm: {scale: 1, octaves: 8}");
    if (!cn || !sn || !own1 || !own8) {
        if (!cn || !sn)
            bench_note(ctx, "GLSL against webgl-noise: %s has no classicnoise3D.glsl and "
                            "noise3D.glsl",
                       dir);
        goto out;
    }
    printf("== GLSL noise against webgl-noise (%s), %dx%d, z = 0.3125, draw wall time\n\n",
           dir, PW, PW);
    printf("   %-8s %-36s %10s %10s\n", "spacing", "call", "ns/px", "x texanim");
    for (int sp = 0; sp < 2; sp++) {
        double own[2], peer[2][2];
        size_t n = strlen(cn) + strlen(sn) + 512;
        own[0] = peer_draw(ctx, gc, own1, "ta_value(P, ntime)", spacing[sp], px);
        own[1] = peer_draw(ctx, gc, own8, "ta_value(P, ntime)", spacing[sp], px);
        peer[0][0] = peer_draw(ctx, gc, cn, "0.5 + 0.5 * cnoise(P)", spacing[sp], px);
        peer[1][0] = peer_draw(ctx, gc, sn, "0.5 + 0.5 * snoise(P)", spacing[sp], px);
        for (int k = 0; k < 2; k++) {
            fb = bench_xmalloc(n);
            snprintf(fb, n,
                     "%s\nhighp float t_fbm(highp vec3 p) {\n    highp float s = 0.0, a = 1.0;\n"
                     "    for (int i = 0; i < 8; i++) {\n        s += a * %s(p);\n"
                     "        p *= 2.0;\n        a *= 0.5;\n    }\n    return s;\n}\n",
                     k ? sn : cn, k ? "snoise" : "cnoise");
            peer[k][1] = peer_draw(ctx, gc, fb, "t_fbm(P)", spacing[sp], px);
            free(fb);
        }
        for (int o = 0; o < 2; o++) {
            static const char *const what[2] = { "one noise", "fBm, 8 octaves" };
            char lab[64];
            snprintf(lab, sizeof(lab), "texanim exact, %s", what[o]);
            printf("   %-8s %-36s %10.1f %10s\n", spacing[sp], lab, own[o], "1");
            for (int k = 0; k < 2; k++) {
                snprintf(lab, sizeof(lab), "webgl-noise %s, %s", k ? "snoise" : "cnoise", what[o]);
                printf("   %-8s %-36s %10.1f %9.2fx\n", spacing[sp], lab, peer[k][o],
                       peer[k][o] > 0 && own[o] > 0 ? peer[k][o] / own[o] : -1);
            }
            {
                struct row *rw = bench_row(ctx, "webgl", o ? "texanim-fbm8" : "texanim-noise",
                                           sp ? "spacing 1.618" : "spacing 1/32");
                rw->spf = -1;
                rw->nsps = own[o];
                rw->ratio = 1;
                snprintf(rw->note, sizeof(rw->note), "ns per pixel on %s, one thread",
                         gl_renderer(gc));
                for (int k = 0; k < 2; k++) {
                    char m[40];
                    snprintf(m, sizeof(m), "webgl-%s-%s", k ? "snoise" : "cnoise",
                             o ? "fbm8" : "noise");
                    rw = bench_row(ctx, "webgl", m, sp ? "spacing 1.618" : "spacing 1/32");
                    rw->spf = -1;
                    rw->nsps = peer[k][o];
                    rw->ratio = own[o] > 0 ? peer[k][o] / own[o] : -1;
                    snprintf(rw->note, sizeof(rw->note), "ratio: time against texanim's");
                }
            }
        }
    }
    printf("\n");
out:
    free(cn);
    free(sn);
    free(own1);
    free(own8);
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
    gpu = bench_xmalloc(sizeof(float) * 4 * PW * PW);
    glsl_peer(ctx, gc, gpu);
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
