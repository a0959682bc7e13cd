/*
 * noise.c: the noise study: the reference noise against a plain scalar
 * Perlin improved noise (perlin_ref.c): ns per sample over a 512x512 grid
 * at spacings 1/32 (coherent) and 1.618 (incoherent), and 8-octave fBm;
 * ratios against Perlin. Timed in 8-row blocks, methods interleaved, each
 * block its fastest run over two passes (the start and the end of the
 * run, so that a spell of load from other processes does not decide it
 * alone). Target 1.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "perlin_ref.h"

static const char *const method_name[M_COUNT] = {
    "ta_noise3",
    "ta_noise3_batch",
    "ta_noise3f_batch",
    "perlin_noise3",
    "ta_fbm3",
    "ta_fbm3_batch",
    "perlin_fbm3",
};

/* The Perlin method each one is compared with. */
static const enum noise_method method_base[M_COUNT] = {
    M_PERLIN_NOISE3, M_PERLIN_NOISE3, M_PERLIN_NOISE3, M_PERLIN_NOISE3,
    M_PERLIN_FBM3, M_PERLIN_FBM3, M_PERLIN_FBM3,
};

static const double spacing_value[NOISE_SPACINGS] = { 1.0 / 32.0, 1.618 };
static const char *const spacing_label[NOISE_SPACINGS] = { "1/32", "1.618" };
static const char *const spacing_kind[NOISE_SPACINGS] = { "coherent", "incoherent" };

#define X0 0.123
#define Y0 0.456
#define Z0 0.789

/* Everything one pass of the noise table needs. */
struct nbench {
    int n;                   /* grid side */
    double spacing;
    struct perlin_ref perlin;
    struct ta_fractal_params fp;
    double xrow[NOISE_GRID_MAX], yrow[NOISE_GRID_MAX], zrow[NOISE_GRID_MAX];
    double out[NOISE_GRID_MAX];
    float xrowf[NOISE_GRID_MAX], yrowf[NOISE_GRID_MAX], zrowf[NOISE_GRID_MAX];
    float outf[NOISE_GRID_MAX];
};

static void setup_spacing(struct nbench *b, double s)
{
    b->spacing = s;
    for (int i = 0; i < b->n; i++) {
        b->xrow[i] = (double)i * s + X0;
        b->zrow[i] = Z0;
        b->xrowf[i] = (float)b->xrow[i];
        b->zrowf[i] = (float)b->zrow[i];
    }
}

/* Runs one method over grid rows [j0, j1); returns the checksum of its
 * outputs. Batched methods are called once per grid row, filling the row's
 * y array inside the timed loop as a caller would. */
static double nrun(struct nbench *b, enum noise_method m, int j0, int j1)
{
    const int n = b->n;
    const double s = b->spacing;
    const struct perlin_ref *pr = &b->perlin;
    const struct ta_fractal_params *fp = &b->fp;
    double sum = 0.0;

    switch (m) {
    case M_TA_NOISE3:
        for (int j = j0; j < j1; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                sum += ta_noise3(b->xrow[i], y, b->zrow[i], 0);
        }
        break;
    case M_TA_NOISE3_BATCH:
        for (int j = j0; j < j1; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                b->yrow[i] = y;
            ta_noise3_batch((size_t)n, b->xrow, b->yrow, b->zrow, 0, b->out);
            for (int i = 0; i < n; i++)
                sum += b->out[i];
        }
        break;
    case M_TA_NOISE3F_BATCH:
        for (int j = j0; j < j1; j++) {
            float y = (float)((double)j * s + Y0);
            for (int i = 0; i < n; i++)
                b->yrowf[i] = y;
            ta_noise3f_batch((size_t)n, b->xrowf, b->yrowf, b->zrowf, 0, b->outf);
            for (int i = 0; i < n; i++)
                sum += (double)b->outf[i];
        }
        break;
    case M_PERLIN_NOISE3:
        for (int j = j0; j < j1; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                sum += perlin_ref_noise3(pr, b->xrow[i], y, b->zrow[i]);
        }
        break;
    case M_TA_FBM3:
        for (int j = j0; j < j1; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                sum += ta_fbm3(b->xrow[i], y, b->zrow[i], fp);
        }
        break;
    case M_TA_FBM3_BATCH:
        for (int j = j0; j < j1; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                b->yrow[i] = y;
            ta_fbm3_batch((size_t)n, b->xrow, b->yrow, b->zrow, fp, b->out);
            for (int i = 0; i < n; i++)
                sum += b->out[i];
        }
        break;
    case M_PERLIN_FBM3:
        for (int j = j0; j < j1; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                sum += perlin_ref_fbm3(pr, b->xrow[i], y, b->zrow[i], NOISE_OCTAVES,
                                       fp->lacunarity, fp->gain);
        }
        break;
    case M_COUNT:
        break;
    }
    return sum;
}

/* One pass over the grid, every method; `first` starts the table. */
int bench_noise_pass(struct bench *ctx, int first)
{
    const int quick = ctx->quick;
    struct noise_res *res = &ctx->noise;
    struct nbench *b;
    const int reps = quick ? 1 : 3;
    const int nblk = (NOISE_GRID_MAX + NOISE_BLOCK_ROWS - 1) / NOISE_BLOCK_ROWS;
    if (first) {
        res->n = quick ? 64 : NOISE_GRID_MAX;
        for (int si = 0; si < NOISE_SPACINGS; si++)
            for (int m = 0; m < M_COUNT; m++)
                for (int k = 0; k < nblk; k++)
                    res->best[si][m][k] = INFINITY;
        res->reps_done = 0;
    }
    b = bench_xmalloc(sizeof(*b));
    b->n = res->n;
    perlin_ref_init(&b->perlin, 0);
    ta_fractal_params_default(&b->fp);
    b->fp.octaves = NOISE_OCTAVES;
    b->fp.lacunarity = 2.0;
    b->fp.gain = 0.5;
    b->fp.seed = 0;
    if (ta_fractal_params_check(&b->fp, NULL) != 0) {
        fprintf(stderr, PROG ": fractal parameters rejected\n");
        free(b);
        return -1;
    }
    for (int si = 0; si < NOISE_SPACINGS; si++) {
        setup_spacing(b, spacing_value[si]);
        if (!quick)
            for (int m = 0; m < M_COUNT; m++)
                ctx->sink = ctx->sink + nrun(b, (enum noise_method)m, 0, b->n); /* warm-up */
        /* The grid in blocks of NOISE_BLOCK_ROWS rows; every method runs
         * each block in turn, `reps` times, and each block keeps its fastest
         * time (wall clock): other load on the machine then meets all the
         * methods alike, and a preempted run never counts. */
        for (int r = 0; r < reps; r++) {
            for (int k = 0; k * NOISE_BLOCK_ROWS < b->n; k++) {
                int j0 = k * NOISE_BLOCK_ROWS;
                int j1 = j0 + NOISE_BLOCK_ROWS < b->n ? j0 + NOISE_BLOCK_ROWS : b->n;
                for (int m = 0; m < M_COUNT; m++) {
                    double t0 = bench_wall_s();
                    double sum = nrun(b, (enum noise_method)m, j0, j1);
                    double t = bench_wall_s() - t0;
                    ctx->sink = ctx->sink + sum;
                    if (t < res->best[si][m][k])
                        res->best[si][m][k] = t;
                }
            }
        }
    }
    res->reps_done += reps;
    free(b);
    return 0;
}

void bench_noise_report(struct bench *ctx)
{
    struct noise_res *res = &ctx->noise;
    const int n = res->n;
    const double samples = (double)n * (double)n;
    for (int si = 0; si < NOISE_SPACINGS; si++)
        for (int m = 0; m < M_COUNT; m++) {
            double tot = 0;
            for (int k = 0; k * NOISE_BLOCK_ROWS < n; k++)
                tot += res->best[si][m][k];
            res->ns[m][si] = tot * 1e9 / samples;
        }
    printf("== noise: %dx%d grid, z = %g; %d-row blocks, each the fastest of %d runs in two "
           "passes\n   (start and end of the run; wall clock); %d-octave fBm (lacunarity 2, "
           "gain 0.5)\n",
           n, n, Z0, NOISE_BLOCK_ROWS, res->reps_done, NOISE_OCTAVES);
    printf("   ratio = ns / ns of the Perlin improved-noise method at the same spacing\n");
    printf("   %-18s %-18s %12s %10s\n", "method", "spacing", "ns/sample", "ratio");
    for (int si = 0; si < NOISE_SPACINGS; si++) {
        char sp[32], scene[24];
        snprintf(sp, sizeof sp, "%s (%s)", spacing_label[si], spacing_kind[si]);
        snprintf(scene, sizeof scene, "grid-%s", spacing_label[si]);
        for (int m = 0; m < M_COUNT; m++) {
            double ratio = res->ns[m][si] / res->ns[method_base[m]][si];
            struct row *r = bench_row(ctx, "noise", method_name[m], scene);
            printf("   %-18s %-18s %12.2f %10.3f\n", method_name[m], sp, res->ns[m][si], ratio);
            r->nsps = res->ns[m][si];
            r->spf = res->ns[m][si] * samples * 1e-9;
            r->ratio = ratio;
            r->w = r->h = n;
            r->frames = 1;
            snprintf(r->note, sizeof(r->note), "%s; ratio vs %s", spacing_kind[si],
                     method_name[method_base[m]]);
        }
    }
    printf("\n");
}

/* Target 1: the batched noise and 8-octave fBm at most as slow as Perlin's
 * improved noise. */
void bench_noise_targets(const struct bench *ctx)
{
    const struct noise_res *res = &ctx->noise;
    int ok = 1;
    for (int si = 0; si < NOISE_SPACINGS; si++) {
        double rn = res->ns[M_TA_NOISE3_BATCH][si] / res->ns[M_PERLIN_NOISE3][si];
        double rs = res->ns[M_TA_NOISE3][si] / res->ns[M_PERLIN_NOISE3][si];
        double rf = res->ns[M_TA_FBM3_BATCH][si] / res->ns[M_PERLIN_FBM3][si];
        double rfs = res->ns[M_TA_FBM3][si] / res->ns[M_PERLIN_FBM3][si];
        ok &= rn <= 1.0 && rf <= 1.0;
        printf("   (1) spacing %-5s noise batch %.3fx (scalar %.3fx), 8-octave fBm batch "
               "%.3fx (scalar %.3fx) of Perlin [<= 1.0]: %s\n",
               spacing_label[si], rn, rs, rf, rfs, bench_verdict(rn <= 1.0 && rf <= 1.0));
    }
    printf("   (1) overall: %s\n", bench_verdict(ok));
}
