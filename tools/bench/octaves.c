/*
 * octaves.c: the octave study, 128x128, 8 frames: the base term's octave
 * count 1..10, the preset's own count and the footprint cut, each against
 * an 8x8-supersampled render of the full-octave double program (rendered
 * at 1024x1024 and box-filtered).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

#define MAX_OCT_SWEEP 10

/* One scene. */
static int octaves_scene(struct bench *ctx, int si)
{
    const int quick = ctx->quick;
    const char *name = bench_scene_names[si];
    const int W = quick ? 32 : 128, H = W, SS = quick ? 2 : 8, F = quick ? 2 : 8,
              reps = quick ? 1 : 3;
    const size_t np = (size_t)W * H;
    struct ta_scene_settings st, stss;
    ta_scene *s = NULL;
    ta_effect *base;
    ta_prog *pv[MAX_OCT_SWEEP + 2]; /* octaves 1..10, full, footprint */
    char mname[MAX_OCT_SWEEP + 2][32];
    int nv = 0, ret = -1, f, v, r;
    double own_oct = -1, t_ss = 0;
    double *ref = NULL, *big = NULL, *img = NULL;
    double tsum[MAX_OCT_SWEEP + 2];
    struct err_acc e[MAX_OCT_SWEEP + 2];

    memset(pv, 0, sizeof(pv));
    memset(tsum, 0, sizeof(tsum));
    memset(e, 0, sizeof(e));
    if (bench_load_preset(&s, name, W, H, F, &st) < 0)
        return -1;
    base = ta_scene_get(s, TA_EFFECT_BASE, 0);
    if (!base || ta_effect_get_float(base, "octaves", &own_oct) < 0) {
        bench_note(ctx, "%s: the base term has no octaves parameter: octave sweep skipped", name);
        ta_scene_destroy(&s);
        return 0;
    }
    for (int k = 1; k <= MAX_OCT_SWEEP; k++) {
        if (ta_effect_set_float(base, "octaves", k, NULL) < 0) {
            bench_note(ctx, "%s: octaves = %d rejected", name, k);
            continue;
        }
        snprintf(mname[nv], sizeof(mname[0]), "octaves-%02d", k);
        if (!(pv[nv++] = bench_make_prog(s, TA_DETAIL_FULL, name)))
            goto done;
    }
    ta_effect_set_float(base, "octaves", own_oct, NULL);
    snprintf(mname[nv], sizeof(mname[0]), "full");
    if (!(pv[nv++] = bench_make_prog(s, TA_DETAIL_FULL, name)))
        goto done;
    snprintf(mname[nv], sizeof(mname[0]), "footprint");
    if (!(pv[nv++] = bench_make_prog(s, TA_DETAIL_FOOTPRINT, name)))
        goto done;

    stss = st;
    stss.width = W * SS;
    stss.height = H * SS;
    ref = bench_xmalloc(np * 3 * F * sizeof(double));
    big = bench_xmalloc((size_t)stss.width * stss.height * 3 * sizeof(double));
    img = bench_xmalloc(np * 3 * sizeof(double));

    /* The reference: the full program at SS x SS samples per pixel (pixel
     * centres of a W*SS image), box-filtered; two threads, untimed study. */
    for (f = 0; f < F; f++) {
        double t = ta_scene_frame_time(s, f), t0 = bench_wall_s();
        double *rf = ref + (size_t)f * np * 3;
        if (bench_render_threads(pv[nv - 2], t, &stss, big, 2, NULL) < 0)
            goto done;
        t_ss += bench_wall_s() - t0;
        memset(rf, 0, np * 3 * sizeof(double));
        for (int j = 0; j < stss.height; j++)
            for (int i = 0; i < stss.width; i++)
                for (int c = 0; c < 3; c++)
                    rf[((size_t)(j / SS) * W + (size_t)(i / SS)) * 3 + c] +=
                        big[((size_t)j * stss.width + i) * 3 + c];
        for (size_t q = 0; q < np * 3; q++)
            rf[q] /= (double)(SS * SS);
    }
    free(big);
    big = NULL;

    for (f = 0; f < F; f++) {
        double t = ta_scene_frame_time(s, f);
        double best[MAX_OCT_SWEEP + 2];
        for (v = 0; v < nv; v++)
            best[v] = INFINITY;
        for (r = 0; r < reps; r++) {
            for (v = 0; v < nv; v++) {
                double t0 = bench_cpu_s();
                if (ta_render_scene_rows(pv[v], t, &st, 0, H, img) < 0)
                    goto done;
                t0 = bench_cpu_s() - t0;
                if (t0 < best[v])
                    best[v] = t0;
                if (r == 0)
                    bench_err_add(&e[v], img, ref + (size_t)f * np * 3, np * 3);
            }
        }
        for (v = 0; v < nv; v++)
            tsum[v] += best[v];
    }

    {
        char errvs[40];
        snprintf(errvs, sizeof(errvs), "supersampled-%dx%d", SS, SS);
        for (v = 0; v < nv; v++) {
            struct row *rw = bench_row_timed(ctx, "octaves", mname[v], name, tsum[v] / F, W, H, F);
            rw->ratio = tsum[v] / tsum[nv - 2];
            rw->has_err = 1;
            rw->e = e[v];
            rw->panel = PANEL_DETAIL;
            snprintf(rw->errvs, sizeof(rw->errvs), "%s", errvs);
            if (v == nv - 2)
                snprintf(rw->note, sizeof(rw->note),
                         "the preset's own %g octaves, full detail (time baseline)", own_oct);
            else if (v == nv - 1)
                snprintf(rw->note, sizeof(rw->note),
                         "TA_DETAIL_FOOTPRINT from the preset's %g octaves", own_oct);
            else
                snprintf(rw->note, sizeof(rw->note), "base term 0 octaves = %d", v + 1);
        }
        {
            struct row *rw = bench_row(ctx, "octaves", errvs, name);
            rw->spf = t_ss / F;
            rw->nsps = rw->spf / ((double)np * SS * SS) * 1e9;
            rw->ratio = rw->spf / (tsum[nv - 2] / F);
            rw->w = W;
            rw->h = H;
            rw->frames = F;
            snprintf(rw->note, sizeof(rw->note),
                     "the reference: full program at %dx%d, box-filtered; wall time, 2 threads",
                     W * SS, H * SS);
        }
        printf("   %-10s own %g octaves: full %.2f ms/frame rms %.4f; footprint %.2fx time, "
               "rms %.4f\n",
               name, own_oct, tsum[nv - 2] / F * 1e3, bench_err_rms(&e[nv - 2]),
               tsum[nv - 1] / tsum[nv - 2], bench_err_rms(&e[nv - 1]));
        fflush(stdout);
    }
    ret = 0;
done:
    for (v = 0; v < nv; v++)
        ta_prog_destroy(&pv[v]);
    free(ref);
    free(big);
    free(img);
    ta_scene_destroy(&s);
    return ret;
}

int bench_octaves(struct bench *ctx)
{
    const int quick = ctx->quick;
    int fails = 0;
    printf("== octaves: %s, %d frames; error against the full program supersampled %s\n",
           quick ? "32x32" : "128x128", quick ? 2 : 8, quick ? "2x2" : "8x8");
    for (int si = 0; si < NSCENES; si++)
        if (octaves_scene(ctx, si) < 0) {
            bench_note(ctx, "%s: octave study failed", bench_scene_names[si]);
            fails++;
        }
    printf("\n");
    return fails;
}
