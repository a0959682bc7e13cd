/*
 * rsl.c: the RenderMan SL study, only with `aqsis` and `aqsl` on PATH
 * (skipped otherwise): 128x128, all 8 frames in one aqsis process (the
 * emitted RIB, ntime a uniform shader parameter of the full program),
 * exact against native mode and a constant shader under the same RIB;
 * aqsis's CPU time per pixel, and each mode's error against the C
 * reference of the scene's view (ta_render_scene_rows: the RIB renders the
 * view shader, the scene's camera; unclamped, as the shader writes Ci;
 * float TIFF output). Target 5 (reported as measured).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench.h"
#include "image.h"

/* Aqsis and aqsl in a private directory: it is the working directory and
 * HOME of every child, and the emitted RIB's shader search path starts
 * with ".". */
struct rslenv {
    char dir[512];
    int ready;
};

/* The shaders of one scene: exact, native and the constant one, each with
 * its own prefix (so its own shader name, .sl, .slx and RIB). */
#define RSL_NSHADERS 3
static const char *const rsl_prefix[RSL_NSHADERS] = { "tx", "tn", "tc" };
#define RSL_MAX_FRAMES 8
#define RSL_LOG "child.log"
#define RSL_IMAGE "f"

static int rsl_setup(struct rslenv *E)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(E->dir, sizeof(E->dir), "%s/texanim-bench-rsl-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(E->dir)) {
        fprintf(stderr, PROG ": cannot make a private directory: %s\n", strerror(errno));
        return -1;
    }
    E->ready = 1;
    return 0;
}

/* Removes the frames of the last render (they are read after each one). */
static void rsl_unlink_frames(const struct rslenv *E)
{
    char path[700];
    for (int f = 0; f < RSL_MAX_FRAMES; f++) {
        snprintf(path, sizeof(path), "%s/" RSL_IMAGE ".%04d.tif", E->dir, f);
        unlink(path);
    }
}

static void rsl_cleanup(struct bench *ctx, struct rslenv *E)
{
    static const char *const ext[] = { ".sl", ".rib", "_view.slx" };
    char path[700];
    if (!E->ready)
        return;
    for (int k = 0; k < RSL_NSHADERS; k++)
        for (size_t i = 0; i < sizeof(ext) / sizeof(ext[0]); i++) {
            snprintf(path, sizeof(path), "%s/%s%s", E->dir, rsl_prefix[k], ext[i]);
            unlink(path);
        }
    rsl_unlink_frames(E);
    snprintf(path, sizeof(path), "%s/" RSL_LOG, E->dir);
    unlink(path);
    if (rmdir(E->dir) != 0)
        bench_note(ctx, "RSL: cannot remove %s: %s", E->dir, strerror(errno));
    E->ready = 0;
}

static double tv_s(struct timeval tv)
{
    return (double)tv.tv_sec + 1e-6 * (double)tv.tv_usec;
}

/* Runs `exe a1 a2 a3` (a2, a3 may be NULL; exe looked up on PATH) in the
 * directory, stdout and stderr to RSL_LOG. Returns the exit status, or -1
 * when it could not be run or was killed; *cpu is the child's CPU time
 * (user + system), the growth of getrusage(RUSAGE_CHILDREN) over its wait
 * (POSIX has no wait4; the benchmark has no other children then). */
static int rsl_child(const struct rslenv *E, const char *exe, const char *a1, const char *a2,
                     const char *a3, double *cpu, char *err, size_t errsize)
{
    char logp[700];
    struct rusage r0, r1;
    int status;
    snprintf(logp, sizeof(logp), "%s/" RSL_LOG, E->dir);
    *cpu = -1;
    if (getrusage(RUSAGE_CHILDREN, &r0) != 0) {
        snprintf(err, errsize, "getrusage: %s", strerror(errno));
        return -1;
    }
    {
        const char *const av[] = { exe, a1, a2, a3, NULL };
        if (bench_run_logged(E->dir, logp, NULL, av, &status, err, errsize) < 0)
            return -1;
    }
    if (getrusage(RUSAGE_CHILDREN, &r1) == 0)
        *cpu = tv_s(r1.ru_utime) - tv_s(r0.ru_utime) + tv_s(r1.ru_stime) - tv_s(r0.ru_stime);
    if (!WIFEXITED(status)) {
        snprintf(err, errsize, "%s was killed (status %d)", exe, status);
        return -1;
    }
    if (WEXITSTATUS(status) == 126 || WEXITSTATUS(status) == 127) {
        snprintf(err, errsize, "%s could not be run", exe);
        return -1;
    }
    return WEXITSTATUS(status);
}

/* The first line of RSL_LOG containing `key`, from `key` on, into line;
 * returns whether there is one. With key NULL, the last non-empty line. */
static void copy_trunc(char *dst, size_t n, const char *src)
{
    size_t k = strlen(src);
    if (k >= n)
        k = n - 1;
    memcpy(dst, src, k);
    dst[k] = 0;
}

static int rsl_log_find(const struct rslenv *E, const char *key, char *line, size_t n)
{
    char path[700], buf[512];
    int found = 0;
    FILE *f;
    snprintf(path, sizeof(path), "%s/" RSL_LOG, E->dir);
    line[0] = 0;
    if (!(f = fopen(path, "r")))
        return 0;
    while (fgets(buf, sizeof(buf), f)) {
        const char *q;
        buf[strcspn(buf, "\r\n")] = 0;
        if (!key) {
            if (buf[0])
                copy_trunc(line, n, buf);
            continue;
        }
        if ((q = strstr(buf, key))) {
            copy_trunc(line, n, q);
            found = 1;
            break;
        }
    }
    fclose(f);
    return key ? found : line[0] != 0;
}

/* Writes PREFIX.sl and compiles it with aqsl to PREFIX_view.slx (the
 * shader name the RIB of that prefix asks for). An unresolved function is
 * a failure (aqsl only warns and exits 0). */
static int rsl_compile(const struct rslenv *E, const char *prefix, const char *text, char *err,
                       size_t errsize)
{
    char src[700], slx[700], srcname[64], slxname[64], line[300];
    double cpu;
    int st;
    snprintf(srcname, sizeof(srcname), "%s.sl", prefix);
    snprintf(slxname, sizeof(slxname), "%s_view.slx", prefix);
    snprintf(src, sizeof(src), "%s/%s", E->dir, srcname);
    snprintf(slx, sizeof(slx), "%s/%s", E->dir, slxname);
    unlink(slx);
    if (bench_write_file(src, text, strlen(text)) < 0) {
        snprintf(err, errsize, "cannot write %s", srcname);
        return -1;
    }
    st = rsl_child(E, "aqsl", "-o", slxname, srcname, &cpu, err, errsize);
    if (st < 0)
        return -1;
    if (st != 0) {
        if (!rsl_log_find(E, "ERROR", line, sizeof(line)))
            rsl_log_find(E, NULL, line, sizeof(line));
        snprintf(err, errsize, "aqsl %s: status %d: %s", srcname, st, line);
        return -1;
    }
    if (rsl_log_find(E, "WARNING: Unresolved function", line, sizeof(line))) {
        snprintf(err, errsize, "aqsl %s: %s", srcname, line);
        return -1;
    }
    if (access(slx, R_OK) != 0) {
        snprintf(err, errsize, "aqsl %s wrote no %s", srcname, slxname);
        return -1;
    }
    return 0;
}

/* Renders PREFIX.rib (written by the caller) with aqsis; *cpu is its CPU
 * time. Any ERROR in its output is a failure (aqsis exits 0 on a missing
 * shader or a broken RIB). */
static int rsl_render(const struct rslenv *E, const char *prefix, double *cpu, char *err,
                      size_t errsize)
{
    char rib[64], line[300];
    int st;
    snprintf(rib, sizeof(rib), "%s.rib", prefix);
    rsl_unlink_frames(E);
    st = rsl_child(E, "aqsis", rib, NULL, NULL, cpu, err, errsize);
    if (st < 0)
        return -1;
    if (rsl_log_find(E, "ERROR", line, sizeof(line))) {
        snprintf(err, errsize, "aqsis %s: %s", rib, line);
        return -1;
    }
    if (st != 0) {
        rsl_log_find(E, NULL, line, sizeof(line));
        snprintf(err, errsize, "aqsis %s: status %d: %s", rib, st, line);
        return -1;
    }
    if (*cpu < 0) {
        snprintf(err, errsize, "no CPU time for aqsis");
        return -1;
    }
    return 0;
}

/* Reads the nf frames of the last render and adds their RGB errors against
 * ref (nf frames of w x h interleaved RGB). */
static int rsl_compare(const struct rslenv *E, int w, int h, int nf, const double *ref,
                       struct err_acc *e, char *err, size_t errsize)
{
    const size_t np = (size_t)w * h;
    double *img = bench_xmalloc(np * 3 * sizeof(double));
    char path[700], ierr[300];
    int ret = 0;
    for (int f = 0; f < nf && ret == 0; f++) {
        float *px = NULL;
        int iw, ih;
        snprintf(path, sizeof(path), "%s/" RSL_IMAGE ".%04d.tif", E->dir, f);
        if (tai_read(path, 0, &iw, &ih, &px, NULL, ierr, sizeof(ierr)) < 0) {
            snprintf(err, errsize, "frame %d: %s", f, ierr);
            ret = -1;
        } else if (iw != w || ih != h) {
            snprintf(err, errsize, "frame %d is %dx%d, not %dx%d", f, iw, ih, w, h);
            ret = -1;
        } else {
            for (size_t q = 0; q < np * 3; q++)
                img[q] = (double)px[q];
            bench_err_add(e, img, ref + (size_t)f * np * 3, np * 3);
        }
        free(px);
    }
    free(img);
    return ret;
}

/* The constant shader: the cost of everything but the texture. */
static const char rsl_const_sl[] = "/* texanim-bench: a constant surface (the renderer's fixed cost) */\n"
                                   "surface tc_view(uniform float ntime = 0)\n"
                                   "{\n    Oi = 1;\n    Ci = color(0.5, 0.5, 0.5);\n}\n";

/* One scene. */
static int rsl_scene(struct bench *ctx, int si, struct rslenv *E)
{
    static const char *const mn[RSL_NSHADERS] = { "rsl-exact", "rsl-native", "rsl-constant" };
    const int quick = ctx->quick;
    const char *name = bench_scene_names[si];
    /* Every frame of the preset's 8 (the RIB renders frames 0..N-1 at the
     * preset's frame times); quick: 1 frame at ntime 0. */
    const int W = quick ? 16 : 128, H = W, NF = quick ? 1 : RSL_MAX_FRAMES, PR = quick ? 1 : 2;
    const size_t np = (size_t)W * H;
    struct ta_scene_settings st;
    ta_scene *s = NULL;
    ta_prog *full = NULL;
    double *ref = bench_xmalloc(np * 3 * NF * sizeof(double));
    double tc = 0, best[RSL_NSHADERS];
    struct err_acc e[2];
    struct ta_text sl[2] = { { NULL, 0 }, { NULL, 0 } };
    char err[512] = "", merr[RSL_NSHADERS][512], path[700];
    int ret = -1, m, f, plane, ok[RSL_NSHADERS];

    memset(e, 0, sizeof(e));
    for (m = 0; m < RSL_NSHADERS; m++) {
        best[m] = INFINITY;
        ok[m] = 1;
        merr[m][0] = 0;
    }
    if (bench_load_preset(&s, name, W, H, NF, &st) < 0 ||
        !(full = bench_make_prog(s, TA_DETAIL_FULL, name))) {
        snprintf(err, sizeof(err), "cannot load the preset");
        goto fail;
    }
    plane = st.camera.kind == TA_CAMERA_PLANE;
    /* The C reference of the scene's view (the view shader's camera, cast
     * from the RIB's micropolygon vertices at the pixel centres), every
     * frame; the fastest of PR runs. */
    for (f = 0; f < NF; f++) {
        double t = ta_scene_frame_time(s, f), b = INFINITY;
        for (int rep = 0; rep < PR; rep++) {
            double t0 = bench_cpu_s();
            if (ta_render_scene_rows(full, t, &st, 0, H, ref + (size_t)f * np * 3) < 0) {
                snprintf(err, sizeof(err), "ta_render_scene_rows failed");
                goto fail;
            }
            t0 = bench_cpu_s() - t0;
            if (t0 < b)
                b = t0;
        }
        tc += b;
    }
    /* The shaders (the full program: ntime is a uniform parameter) and a
     * RIB per prefix, all compiled before any render. A mode that fails
     * to emit, compile or render is left out (with a note); the others go
     * on. */
    for (m = 0; m < RSL_NSHADERS; m++) {
        struct ta_emit_params ep;
        struct ta_error te;
        struct ta_text rib = { NULL, 0 };
        ta_emit_params_default(&ep);
        ep.backend = "rsl";
        ep.prefix = rsl_prefix[m];
        ep.mode = m == 1 ? TA_EMIT_NATIVE : TA_EMIT_EXACT;
        ep.basename = RSL_IMAGE;
        ep.width = W;
        ep.height = H;
        ep.frames = NF;
        if (m < 2) {
            ep.part = "view";
            if (ta_emit(full, &ep, &sl[m], &te) < 0) {
                snprintf(merr[m], sizeof(merr[m]), "emit: %.400s", te.msg);
                ok[m] = 0;
                continue;
            }
        }
        ep.part = "rib";
        if (ta_emit(full, &ep, &rib, &te) < 0) {
            snprintf(merr[m], sizeof(merr[m]), "emit RIB: %.400s", te.msg);
            ok[m] = 0;
            continue;
        }
        snprintf(path, sizeof(path), "%s/%s.rib", E->dir, rsl_prefix[m]);
        if (bench_write_file(path, rib.data, rib.len) < 0) {
            snprintf(merr[m], sizeof(merr[m]), "cannot write %s.rib", rsl_prefix[m]);
            ok[m] = 0;
        }
        ta_text_free(&rib);
        if (ok[m] && rsl_compile(E, rsl_prefix[m], m < 2 ? sl[m].data : rsl_const_sl, merr[m],
                                 sizeof(merr[m])) < 0)
            ok[m] = 0;
    }
    /* Exact, native and constant in turn, PR times; the fastest of each;
     * the frames of the first run compared with the reference. */
    for (int rep = 0; rep < PR; rep++) {
        for (m = 0; m < RSL_NSHADERS; m++) {
            double cpu;
            if (!ok[m])
                continue;
            if (rsl_render(E, rsl_prefix[m], &cpu, merr[m], sizeof(merr[m])) < 0 ||
                (rep == 0 && m < 2 &&
                 rsl_compare(E, W, H, NF, ref, &e[m], merr[m], sizeof(merr[m])) < 0)) {
                ok[m] = 0;
                continue;
            }
            if (cpu < best[m])
                best[m] = cpu;
        }
    }
    for (m = 0; m < RSL_NSHADERS; m++)
        if (!ok[m])
            bench_note(ctx, "%s: %s failed: %s", name, mn[m], merr[m]);
    if (!ok[0] && !ok[1] && !ok[2])
        goto done;
    {
        const double cref = tc / NF;
        for (m = 0; m < RSL_NSHADERS; m++) {
            struct row *rw;
            if (!ok[m])
                continue;
            rw = bench_row_timed(ctx, "rsl", mn[m], name, best[m] / NF, W, H, NF);
            rw->ratio = rw->spf / cref;
            if (m < 2) {
                rw->has_err = 1;
                rw->e = e[m];
                rw->panel = PANEL_IMPL;
                snprintf(rw->errvs, sizeof(rw->errvs), "c-double (scene view)");
                snprintf(rw->note, sizeof(rw->note),
                         "aqsis CPU time, %d frames per process, ~4 shaded points/px (ShadingRate "
                         "0.25); ratio vs c-double at this size%s",
                         NF, plane ? "" : "; sphere preset: the RIB shades every pixel, the "
                                          "reference the sphere's");
            } else {
                snprintf(rw->note, sizeof(rw->note),
                         "the same RIB with a constant shader (aqsis start-up, grids, output)");
            }
        }
        {
            struct row *rw = bench_row_timed(ctx, "rsl", "c-double", name, cref, W, H, NF);
            rw->ratio = 1;
            snprintf(rw->note, sizeof(rw->note),
                     "C reference of the scene's view at the RSL size (ta_render_scene_rows, "
                     "CPU time)");
        }
        for (m = 0; m < RSL_NSHADERS; m++)
            best[m] = ok[m] ? best[m] / NF / (double)np * 1e9 : -1;
        ctx->rsl[si].ok = ok[0] && ok[1];
        ctx->rsl[si].ns_exact = best[0];
        ctx->rsl[si].ns_native = best[1];
        ctx->rsl[si].ns_const = best[2];
        printf("   %-10s exact %8.0f ns/px, native %6.0f ns/px, constant %5.0f ns/px: "
               "exact/native %.1fx; error vs C: exact %.2g, native %.2g (max)%s\n",
               name, best[0], best[1], best[2], ok[0] && ok[1] ? best[0] / best[1] : -1.0,
               ok[0] ? e[0].max : -1.0, ok[1] ? e[1].max : -1.0, plane ? "" : " (sphere view)");
        fflush(stdout);
    }
    ret = ok[0] && ok[1] ? 0 : -1;
    goto done;
fail:
    bench_note(ctx, "%s: RSL study failed: %s", name, err);
    ret = -1;
done:
    ta_text_free(&sl[0]);
    ta_text_free(&sl[1]);
    free(ref);
    ta_prog_destroy(&full);
    ta_scene_destroy(&s);
    return ret;
}

void bench_rsl(struct bench *ctx)
{
    const int quick = ctx->quick;
    struct rslenv E;
    if (!bench_on_path("aqsis") || !bench_on_path("aqsl")) {
        bench_note(ctx, "RSL exact vs native skipped: no aqsis on PATH");
        return;
    }
    memset(&E, 0, sizeof(E));
    printf("== rsl: %s, %d frame%s per aqsis process, aqsis CPU time (ShadingRate 0.25: "
           "~4 shaded points per pixel); the scene's view\n",
           quick ? "16x16" : "128x128", quick ? 1 : RSL_MAX_FRAMES, quick ? "" : "s");
    if (rsl_setup(&E) == 0) {
        for (int si = 0; si < NSCENES; si++)
            rsl_scene(ctx, si, &E);
    } else {
        bench_note(ctx, "RSL study skipped: no private directory");
    }
    rsl_cleanup(ctx, &E);
    printf("\n");
}

/* Target 5: RSL exact against native mode (no target is set: reported as
 * measured). */
void bench_rsl_targets(const struct bench *ctx)
{
    struct ratio_in r[NSCENES];
    for (int si = 0; si < NSCENES; si++) {
        r[si].ok = ctx->rsl[si].ok;
        r[si].ns_exact = ctx->rsl[si].ns_exact;
        r[si].ns_native = ctx->rsl[si].ns_native;
        r[si].ns_const = ctx->rsl[si].ns_const;
    }
    bench_print_exact_native("5", "RSL", "shader", r, NSCENES, 0);
}
