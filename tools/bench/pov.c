/*
 * pov.c: the POV-Ray study, 128x128, 2 frames, one POV-Ray thread: exact
 * against native mode, POV-Ray's own "Trace Time" per pixel (its
 * CPU-seconds figure), and a constant-pigment scene; each mode's error
 * against the C reference (clamped to [0,1] as POV-Ray clamps its colours;
 * 16-bit PPM output). Also exact noise with option color-map (the value
 * once per point under a color_map) and its largest 8-bit sRGB level
 * difference from the reference. Targets 4 and 4b.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench.h"
#include "povsandbox.h"

/* POV-Ray's private directory (pov_setup). */
struct povenv {
    char dir[512];
    int ready;
};

/* POV-Ray in a private directory: HOME and the working directory are the
 * directory, POVINI our INI, and the user povray.conf forbids shell-outs
 * and restricts file I/O (as `texanim pov` does). */
static int pov_setup(struct povenv *P)
{
    static const char ini[] = "; texanim-bench: POV-Ray settings\nDisplay=Off\nVerbose=Off\n"
                              "Pause_When_Done=Off\n";
    char err[512];
    if (pov_sandbox_make(P->dir, sizeof(P->dir), "texanim-bench", ini, err, sizeof(err)) < 0) {
        fprintf(stderr, PROG ": %s\n", err);
        return -1;
    }
    P->ready = 1;
    return 0;
}

static void pov_cleanup(struct povenv *P)
{
    static const char *const files[] = { "f.pov", "f.ppm", "f.log", "povray.ini",
                                         ".povray/3.7/povray.conf" };
    static const char *const dirs[] = { ".povray/3.7", ".povray", "" };
    char path[700];
    if (!P->ready)
        return;
    for (size_t i = 0; i < sizeof(files) / sizeof(files[0]); i++) {
        if (cli_fmt(path, sizeof(path), "%s/%s", P->dir, files[i]) == 0)
            unlink(path);
    }
    for (size_t i = 0; i < sizeof(dirs) / sizeof(dirs[0]); i++) {
        if (cli_fmt(path, sizeof(path), "%s/%s", P->dir, dirs[i]) == 0)
            rmdir(path);
    }
    P->ready = 0;
}

/* Reads a binary PPM (8 or 16 bits) into linear RGB doubles. */
static int read_ppm(const char *path, int w, int h, double *rgb)
{
    FILE *f = fopen(path, "rb");
    int vals[3], nv = 0, c;
    size_t np = (size_t)w * h, i;
    if (!f)
        return -1;
    if (fgetc(f) != 'P' || fgetc(f) != '6') {
        fclose(f);
        return -1;
    }
    while (nv < 3) {
        c = fgetc(f);
        if (c == EOF) {
            fclose(f);
            return -1;
        }
        if (c == '#') {
            while (c != '\n' && c != EOF)
                c = fgetc(f);
            continue;
        }
        if (c >= '0' && c <= '9') {
            int v = 0;
            while (c >= '0' && c <= '9') {
                v = v * 10 + (c - '0');
                c = fgetc(f);
            }
            vals[nv++] = v;
        }
    }
    if (vals[0] != w || vals[1] != h || vals[2] < 1 || vals[2] > 65535) {
        fclose(f);
        return -1;
    }
    for (i = 0; i < np * 3; i++) {
        int a = fgetc(f), v;
        if (a == EOF) {
            fclose(f);
            return -1;
        }
        v = a;
        if (vals[2] > 255) {
            int b = fgetc(f);
            if (b == EOF) {
                fclose(f);
                return -1;
            }
            v = (a << 8) | b;
        }
        rgb[i] = (double)v / vals[2];
    }
    fclose(f);
    return 0;
}

/* Runs POV-Ray on the scene text; returns 0 and POV-Ray's Trace Time in
 * seconds (its CPU-seconds figure; the elapsed one when that is missing),
 * and reads the image when rgb is not NULL. */
static int pov_run(struct povenv *P, const char *text, int w, int h, double *trace, double *rgb,
                   char *err, size_t errsize)
{
    char scene[700], img[700], logp[700], wopt[32], hopt[32], inopt[720], outopt[720], ini[700],
        line[512];
    int status;
    FILE *lf;
    if (cli_fmt(scene, sizeof(scene), "%s/f.pov", P->dir) < 0 ||
        cli_fmt(img, sizeof(img), "%s/f.ppm", P->dir) < 0 ||
        cli_fmt(logp, sizeof(logp), "%s/f.log", P->dir) < 0 ||
        cli_fmt(ini, sizeof(ini), "%s/povray.ini", P->dir) < 0 ||
        cli_fmt(wopt, sizeof(wopt), "+W%d", w) < 0 ||
        cli_fmt(hopt, sizeof(hopt), "+H%d", h) < 0 ||
        cli_fmt(inopt, sizeof(inopt), "+I%s", scene) < 0 ||
        cli_fmt(outopt, sizeof(outopt), "+O%s", img) < 0) {
        snprintf(err, errsize, "the private directory's path is too long");
        return -1;
    }
    unlink(img);
    if (bench_write_file(scene, text, strlen(text)) < 0) {
        snprintf(err, errsize, "cannot write the scene file");
        return -1;
    }
    {
        const char *const av[] = { "povray", inopt, outopt, wopt, hopt, "+FP16", "-D", "+WT1",
                                   "+L/usr/share/povray-3.7/include", "Antialias=Off",
                                   "File_Gamma=1.0", "Verbose=Off", NULL };
        if (bench_run_logged(P->dir, logp, ini, av, &status, err, errsize) < 0)
            return -1;
    }
    *trace = -1;
    lf = fopen(logp, "r");
    if (lf) {
        char last[512] = "";
        int after_trace = 0;
        double wall = -1;
        while (fgets(line, sizeof(line), lf)) {
            const char *q = strstr(line, "Trace Time:");
            if (q && (q = strchr(q, '('))) {
                wall = strtod(q + 1, NULL);
                after_trace = 1;
                continue;
            }
            /* "using 1 thread(s) with 0.018 CPU-seconds total": the trace's
             * CPU time, robust against other load on the machine. */
            if (after_trace && (q = strstr(line, " with ")) && strstr(line, "CPU-seconds"))
                *trace = strtod(q + 6, NULL);
            after_trace = 0;
            if (strstr(line, "Error") || strstr(line, "error"))
                snprintf(last, sizeof(last), "%s", line);
        }
        fclose(lf);
        last[strcspn(last, "\n")] = 0;
        if (*trace < 0)
            *trace = wall;
        if (*trace < 0)
            snprintf(err, errsize, "%s", last[0] ? last : "no Trace Time in POV-Ray's output");
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
            snprintf(err, errsize, "povray could not be run");
        else if (*trace >= 0 || !err[0])
            snprintf(err, errsize, "POV-Ray failed (status %d)", status);
        return -1;
    }
    if (*trace < 0)
        return -1;
    if (rgb && read_ppm(img, w, h, rgb) < 0) {
        snprintf(err, errsize, "cannot read POV-Ray's image");
        return -1;
    }
    return 0;
}

/* The 8-bit sRGB level of a linear value, as `texanim render` writes an
 * 8-bit PNG (tools/image.cc). */
static int bench_srgb_level(double v)
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    v = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
    return (int)floor(v * 255 + 0.5);
}

/* One scene. */
static int pov_scene(struct bench *ctx, int si, struct povenv *P)
{
    const int quick = ctx->quick;
    const char *name = bench_scene_names[si];
    const int W = quick ? 16 : 128, H = W, FR = quick ? 1 : 2, NF = 8, PR = quick ? 1 : 2;
    const int frames[2] = { 2, 5 };
    const size_t np = (size_t)W * H;
    struct ta_scene_settings st;
    ta_scene *s = NULL;
    ta_prog *full = NULL;
    double *ref = bench_xmalloc(np * 3 * sizeof(double));
    double *img = bench_xmalloc(np * 3 * sizeof(double));
    double *img0 = bench_xmalloc(np * 3 * sizeof(double));
    double tr[4] = { 0, 0, 0, 0 }, tconst = 0, tc = 0;
    struct err_acc e[4], esp;
    int levels = 0;
    char err[512] = "";
    int ret = -1, m, fi;
    memset(e, 0, sizeof(e));
    memset(&esp, 0, sizeof(esp));
    if (bench_load_preset(&s, name, W, H, NF, &st) < 0 ||
        !(full = bench_make_prog(s, TA_DETAIL_FULL, name)))
        goto done;
    for (fi = 0; fi < FR; fi++) {
        double t = ta_scene_frame_time(s, frames[fi]), t0;
        ta_prog *fold = NULL;
        t0 = bench_cpu_s();
        if (ta_render_scene_rows(full, t, &st, 0, H, ref) < 0)
            goto done;
        tc += bench_cpu_s() - t0;
        for (size_t q = 0; q < np * 3; q++)
            ref[q] = ref[q] < 0 ? 0 : ref[q] > 1 ? 1 : ref[q];
        if (ta_prog_fold(&fold, full, t, NULL) < 0)
            goto done;
        {
            /* exact, native, exact with POV-Ray's own splines, and exact
             * with the colour map */
            struct ta_text text[4] = { { NULL, 0 }, { NULL, 0 }, { NULL, 0 }, { NULL, 0 } };
            double best[4] = { INFINITY, INFINITY, INFINITY, INFINITY }, trace;
            int bad = 0;
            for (m = 0; m < 4 && !bad; m++) {
                struct ta_emit_params ep;
                struct ta_error te;
                ta_emit_params_default(&ep);
                ep.backend = "pov";
                ep.mode = m == 1 ? TA_EMIT_NATIVE : TA_EMIT_EXACT;
                ep.part = "scene";
                ep.options = m == 2 ? "native-splines" : m == 3 ? "color-map" : NULL;
                ep.width = W;
                ep.height = H;
                if (ta_emit(fold, &ep, &text[m], &te) < 0) {
                    snprintf(err, sizeof(err), "emit: %.400s", te.msg);
                    bad = 1;
                }
            }
            /* The modes in turn, PR times; the fastest of each. */
            /* native traces are short (~0.05 s a frame here): three times
             * as many runs of it, for a steadier denominator */
            for (int rep = 0; rep < 3 * PR && !bad; rep++) {
                for (m = 0; m < 4 && !bad; m++) {
                    if (m != 1 && rep >= PR)
                        continue;
                    if (pov_run(P, text[m].data, W, H, &trace, rep == 0 ? img : NULL, err,
                                sizeof(err)) < 0) {
                        bad = 1;
                        break;
                    }
                    if (trace < best[m])
                        best[m] = trace;
                    if (rep == 0) {
                        bench_err_add(&e[m], img, ref, np * 3);
                        if (m == 0)
                            memcpy(img0, img, np * 3 * sizeof(double));
                        else if (m == 2)
                            bench_err_add(&esp, img, img0, np * 3);
                        else if (m == 3)
                            for (size_t q = 0; q < np * 3; q++) {
                                int d = abs(bench_srgb_level(img[q]) - bench_srgb_level(ref[q]));
                                levels = d > levels ? d : levels;
                            }
                    }
                }
            }
            /* Once per scene: the same scene with a constant pigment, for
             * the cost of everything but the texture. */
            if (!bad && fi == 0) {
                /* the object's pigment line (the header's examples are
                 * comments): "    pigment { PREFIX_pigment(T) }" */
                char *c = strstr(text[0].data, "\n    pigment { ");
                char *eol = c ? strchr(c + 1, '\n') : NULL;
                tconst = -1;
                if (c && eol) {
                    size_t pre = (size_t)(c + 1 - text[0].data);
                    const char *rep = "    pigment { rgb 0.5 }";
                    const char *post = eol;
                    char *t2 = bench_xmalloc(strlen(text[0].data) + 32);
                    memcpy(t2, text[0].data, pre);
                    strcpy(t2 + pre, rep);
                    strcat(t2, post);
                    for (int rep2 = 0; rep2 < PR; rep2++)
                        if (pov_run(P, t2, W, H, &trace, NULL, err, sizeof(err)) == 0 &&
                            (tconst < 0 || trace < tconst))
                            tconst = trace;
                    free(t2);
                }
            }
            for (m = 0; m < 4; m++)
                ta_text_free(&text[m]);
            if (bad) {
                ta_prog_destroy(&fold);
                goto fail;
            }
            for (m = 0; m < 4; m++)
                tr[m] += best[m];
        }
        ta_prog_destroy(&fold);
    }
    {
        static const char *const mn[4] = { "pov-exact", "pov-native", "pov-exact-splines",
                                           "pov-colormap" };
        const double cref = tc / FR;
        for (m = 0; m < 4; m++) {
            struct row *rw = bench_row_timed(ctx, "pov", mn[m], name, tr[m] / FR, W, H, FR);
            rw->ratio = rw->spf / cref;
            rw->has_err = 1;
            rw->e = e[m];
            rw->panel = PANEL_IMPL;
            snprintf(rw->errvs, sizeof(rw->errvs), "c-double (clamped)");
            snprintf(rw->note, sizeof(rw->note),
                     "POV-Ray Trace Time (CPU-seconds), 1 thread, frames 2 and 5 of 8; ratio vs "
                     "c-double at this size%s",
                     m == 2 ? "; catmull-rom/linear colour maps as POV-Ray's cubic_spline/"
                              "linear_spline instead of the expanded polynomial"
                     : m == 3 ? "; option color-map: the value once per point under a color_map "
                                "within 0.5/255 of the palette"
                              : "");
        }
        {
            struct row *rw = bench_row_timed(ctx, "pov", "c-double", name, cref, W, H, FR);
            rw->ratio = 1;
            snprintf(rw->note, sizeof(rw->note), "C reference at the POV size (CPU time)");
        }
        if (tconst >= 0) {
            struct row *rw = bench_row_timed(ctx, "pov", "pov-constant", name, tconst, W, H, 1);
            rw->ratio = tconst / cref;
            snprintf(rw->note, sizeof(rw->note),
                     "the same scene with a constant pigment (everything but the texture)");
        }
        ctx->pov[si].ok = 1;
        ctx->pov[si].ns_exact = tr[0] / FR / (double)np * 1e9;
        ctx->pov[si].ns_native = tr[1] / FR / (double)np * 1e9;
        ctx->pov[si].ns_const = tconst >= 0 ? tconst / (double)np * 1e9 : -1;
        ctx->pov[si].ns_spline = tr[2] / FR / (double)np * 1e9;
        ctx->pov[si].spline_max = esp.max;
        ctx->pov[si].ns_cmap = tr[3] / FR / (double)np * 1e9;
        ctx->pov[si].cmap_levels = levels;
        printf("   %-10s exact %8.0f ns/px, native %6.0f ns/px, constant %5.0f ns/px: "
               "exact/native %.1fx; error vs C: exact %.2g, native %.2g (max)\n",
               name, ctx->pov[si].ns_exact, ctx->pov[si].ns_native, ctx->pov[si].ns_const,
               tr[0] / tr[1], e[0].max, e[1].max);
        printf("   %-10s POV-Ray's splines %8.0f ns/px: %.2fx the polynomial; image difference "
               "%.2g (max), error vs C %.2g\n",
               name, ctx->pov[si].ns_spline, tr[2] / tr[0], esp.max, e[2].max);
        printf("   %-10s color-map %8.0f ns/px: %.2fx native, %.2fx exact; error vs C %.2g (max), "
               "%d 8-bit sRGB level%s at most\n",
               name, ctx->pov[si].ns_cmap, tr[3] / tr[1], tr[3] / tr[0], e[3].max, levels,
               levels == 1 ? "" : "s");
        fflush(stdout);
    }
    ret = 0;
    goto done;
fail:
    bench_note(ctx, "%s: POV-Ray study failed: %s", name, err);
    ret = -1;
done:
    free(ref);
    free(img);
    free(img0);
    ta_prog_destroy(&full);
    ta_scene_destroy(&s);
    return ret;
}

void bench_pov(struct bench *ctx)
{
    const int quick = ctx->quick;
    struct povenv P;
    if (ctx->no_pov) {
        bench_note(ctx, "POV-Ray study skipped (--no-pov)");
        return;
    }
    if (!bench_on_path("povray")) {
        bench_note(ctx, "POV-Ray study skipped: no povray on PATH");
        return;
    }
    memset(&P, 0, sizeof(P));
    printf("== pov: %s, %d frame%s, POV-Ray Trace Time (CPU-seconds) with +WT1\n",
           quick ? "16x16" : "128x128", quick ? 1 : 2, quick ? "" : "s");
    if (pov_setup(&P) == 0) {
        for (int si = 0; si < NSCENES; si++)
            if (pov_scene(ctx, si, &P) == 0)
                ctx->did_pov = 1;
    } else {
        bench_note(ctx, "POV-Ray study skipped: no private directory");
    }
    pov_cleanup(&P);
    printf("\n");
}

/* Target 4: exact mode at most 10 times native mode's time per pixel;
 * 4b: exact noise with option color-map at most 5 times native mode, and no
 * 8-bit sRGB level more than one from the reference; and
 * POV-Ray's own splines against the expanded polynomial (reported). */
void bench_pov_targets(const struct bench *ctx)
{
    if (ctx->did_pov) {
        struct ratio_in r[NSCENES];
        for (int si = 0; si < NSCENES; si++) {
            r[si].ok = ctx->pov[si].ok;
            r[si].ns_exact = ctx->pov[si].ns_exact;
            r[si].ns_native = ctx->pov[si].ns_native;
            r[si].ns_const = ctx->pov[si].ns_const;
        }
        bench_print_exact_native("4", "POV", "pigment", r, NSCENES, 10);
        /* 4b: option color-map with exact noise at most 5 times native mode */
        {
            int worst = 0;
            for (int si = 0; si < NSCENES; si++) {
                r[si].ns_exact = ctx->pov[si].ns_cmap;
                if (r[si].ok && ctx->pov[si].cmap_levels > worst)
                    worst = ctx->pov[si].cmap_levels;
            }
            bench_print_exact_native("4b", "POV color-map", "pigment", r, NSCENES, 5);
            printf("   (4b) color-map: at most %d 8-bit sRGB level%s from the C reference [<= 1]: "
                   "%s\n",
                   worst, worst == 1 ? "" : "s", bench_verdict(worst <= 1));
        }
        /* SDL splines: POV-Ray's cubic_spline against the expanded polynomial */
        {
            double ls = 0, mx = 0;
            int ns = 0;
            for (int si = 0; si < NSCENES; si++) {
                const struct pov_res *p = &ctx->pov[si];
                if (!p->ok || !(p->ns_spline > 0))
                    continue;
                ls += log(p->ns_spline / p->ns_exact);
                if (p->spline_max > mx)
                    mx = p->spline_max;
                ns++;
            }
            if (ns)
                printf("   (reported) POV-Ray's cubic_spline colour maps against the expanded "
                       "polynomial: %.2fx the time per pixel (geometric mean), images differ by "
                       "at most %.2g\n",
                       exp(ls / ns), mx);
        }
    } else {
        printf("   (4) POV-Ray: not measured\n");
    }
}
