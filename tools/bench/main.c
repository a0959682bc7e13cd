/*
 * main.c: texanim-bench's options and the order of the studies (see
 * bench.h). The noise table is measured in two passes, at the start and
 * the end of the run.
 *
 * Usage: texanim-bench [--quick] [--csv FILE] [--chart DIR] [--no-pov]
 *                      [--no-glsl] [--only STUDY] [--help]
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "../bench.h"
#include "bench.h"

/* The names --only takes. */
static const char *const studies[] = { "noise", "main", "octaves", "pov", "rsl", "glsl" };

static void usage(FILE *f, const char *argv0)
{
    fprintf(f,
            "usage: %s [--quick] [--csv FILE] [--chart DIR] [--no-pov] [--no-glsl]\n"
            "          [--only STUDY] [--help]\n"
            "The speed-against-accuracy benchmark (issue 6). For the presets flame, lens,\n"
            "planet, absorption and apple it measures, in one run: the noise against a\n"
            "scalar Perlin improved noise (%dx%d grid, spacings 1/32 and 1.618, %d-octave\n"
            "fBm); at 512x512 x 8 frames the double C reference against float, one point\n"
            "per call, colour-map lookups (16..1024 entries), a linear palette, the\n"
            "footprint octave cut, the static scene and 2 threads; at 128x128 the octave\n"
            "count 1..10 and the footprint cut against an 8x8-supersampled reference;\n"
            "POV-Ray exact against native mode (128x128 x 2 frames, 1 thread, POV-Ray's\n"
            "Trace Time); when `aqsis` and `aqsl` are on PATH, RSL exact against native\n"
            "mode and a constant shader (128x128 x 8 frames per aqsis process, its CPU\n"
            "time, errors against the C reference of the scene's view); the GLSL fragment\n"
            "shader on Mesa's llvmpipe, one thread (256x256 x 8 frames; texanim-bench only);\n"
            "and the noise's error against coordinate magnitude (1..1e9) in float and\n"
            "double. Prints every figure, the aggregated chart points and the targets. A\n"
            "full run takes a few minutes.\n"
            "  --quick      tiny sizes, 1 repetition (a smoke test; figures meaningless)\n"
            "  --csv FILE   write one row per method x scene as CSV to FILE\n"
            "  --chart DIR  write DIR/bench.csv, bench-chart.dat, precision.csv and, with\n"
            "               gnuplot, bench.svg, bench.png, precision.svg, precision.png\n"
            "               (script: tools/bench-chart.gp, or $TEXANIM_BENCH_CHART_GP)\n"
            "  --no-pov     skip the POV-Ray study\n"
            "  --no-glsl    skip the GLSL study (it opens the GL driver)\n"
            "  --only STUDY run one study (exit 77 for glsl without a GL driver):\n"
            "               noise (with the precision study), main,\n"
            "               octaves, pov, rsl or glsl (no targets are printed,\n"
            "               but the noise study's)\n"
            "  --help       this text\n",
            argv0, NOISE_GRID_MAX, NOISE_GRID_MAX, NOISE_OCTAVES);
}

int ta_bench_main(int argc, char **argv)
{
    struct bench *ctx;
    int only_ok, fails = 0, ret = 1;
    const char *csv = NULL, *chart = NULL, *only = NULL;
    double t_start = bench_wall_s();

    ctx = calloc(1, sizeof(*ctx));
    if (!ctx) {
        fprintf(stderr, PROG ": out of memory\n");
        return 1;
    }
    ctx->rng = 0x9e3779b97f4a7c15ULL;
    for (int a = 1; a < argc; a++) {
        if (strcmp(argv[a], "--quick") == 0) {
            ctx->quick = 1;
        } else if (strcmp(argv[a], "--no-pov") == 0) {
            ctx->no_pov = 1;
        } else if (strcmp(argv[a], "--no-glsl") == 0) {
            ctx->no_glsl = 1;
        } else if (strcmp(argv[a], "--only") == 0 && a + 1 < argc) {
            only = argv[++a];
            only_ok = 0;
            for (size_t k = 0; k < sizeof(studies) / sizeof(studies[0]); k++)
                only_ok |= !strcmp(only, studies[k]);
            if (!only_ok) {
                fprintf(stderr, PROG ": --only takes noise, main, octaves, pov, rsl or glsl, not '%s'\n",
                        only);
                ret = 2;
                goto done;
            }
        } else if (strcmp(argv[a], "--csv") == 0 && a + 1 < argc) {
            csv = argv[++a];
        } else if (strcmp(argv[a], "--chart") == 0 && a + 1 < argc) {
            chart = argv[++a];
        } else if (strcmp(argv[a], "--help") == 0 || strcmp(argv[a], "-h") == 0) {
            usage(stdout, argv[0]);
            ret = 0;
            goto done;
        } else {
            fprintf(stderr, PROG ": unknown or incomplete option '%s'\n", argv[a]);
            usage(stderr, argv[0]);
            ret = 2;
            goto done;
        }
    }
    if (chart) {
        struct stat sb;
        if (stat(chart, &sb) != 0 && mkdir(chart, 0777) != 0) {
            fprintf(stderr, PROG ": cannot make %s: %s\n", chart, strerror(errno));
            goto done;
        }
        if (stat(chart, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
            fprintf(stderr, PROG ": %s is not a directory\n", chart);
            goto done;
        }
    }

    printf(PROG ": texanim %s%s; single-thread times are thread CPU time, min over "
           "repetitions; load average %.2f\n\n",
           ta_version_string(), ctx->quick ? ", --quick (tiny sizes: figures meaningless)" : "",
           bench_load_average());
#define RUN(study) (!only || !strcmp(only, study))
    if (RUN("noise")) {
        printf("== noise: first pass (reported at the end)\n\n");
        fflush(stdout);
        if (bench_noise_pass(ctx, 1) < 0)
            goto done;
        bench_precision(ctx);
    }
    if (RUN("main"))
        fails += bench_main_study(ctx);
    if (RUN("octaves"))
        fails += bench_octaves(ctx);
    if (RUN("pov"))
        bench_pov(ctx);
    if (RUN("noise")) {
        if (bench_noise_pass(ctx, 0) < 0)
            goto done;
        bench_noise_report(ctx);
    }
    if (RUN("rsl"))
        bench_rsl(ctx);
    if (RUN("glsl") && !ctx->no_glsl)
        bench_glsl(ctx);
#undef RUN

    bench_report(ctx, only != NULL);
    if (only && !strcmp(only, "noise")) {
        /* The noise targets need no other study: print them alone too. */
        printf("== targets\n");
        bench_noise_targets(ctx);
        printf("\n");
    }
    if (ctx->nnotes) {
        printf("== notes\n");
        for (int i = 0; i < ctx->nnotes; i++)
            printf("   - %s\n", ctx->notes[i]);
        printf("\n");
    }
    fails += bench_write_outputs(ctx, csv, chart);
    printf(PROG ": done in %.1f s (load average now %.2f)\n", bench_wall_s() - t_start,
           bench_load_average());
    ret = fails ? 1 : 0;
    if (!ret && only && !strcmp(only, "glsl") && !ctx->did_glsl)
        ret = 77; /* the study alone, and no GL driver: a test's skip */
done:
    free(ctx->rows);
    free(ctx);
    return ret;
}

#ifndef TA_BENCH_NO_MAIN
int main(int argc, char **argv)
{
    int r = ta_bench_main(argc, argv), e;
    /* The report must have reached stdout (a full disk is a failure), as
     * texanim checks for `texanim bench`. */
    errno = 0;
    e = ferror(stdout) || fflush(stdout) != 0;
    if (fclose(stdout) != 0 && errno != EBADF)
        e = 1;
    if (e) {
        fprintf(stderr, PROG ": write error on standard output%s%s\n", errno ? ": " : "",
                errno ? strerror(errno) : "");
        if (!r)
            r = 1;
    }
    return r;
}
#endif
