/*
 * bench.c: texanim-bench, the speed of the library's noise against a plain
 * scalar implementation of Perlin's improved noise (tools/perlin_ref.c).
 *
 * Every method samples the same 512x512 grid of points
 *     x = i*s + 0.123, y = j*s + 0.456, z = 0.789     (i, j in 0..511)
 * at two spacings: s = 1/32 (coherent: neighbours share lattice cells) and
 * s = 1.618 (incoherent: nearly every sample lands in a new cell). Batched
 * methods are called once per grid row (512 points); filling the row's y
 * array is inside the timed loop, as a caller would have to do it. Each
 * measurement runs several times, interleaved with the other methods, and
 * the minimum is kept. A checksum of every output goes to a volatile sink.
 *
 * Usage: texanim-bench [--quick] [--csv FILE] [--help]
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <texanim/texanim.h>

#include "bench.h"
#include "perlin_ref.h"

#define GRID_MAX 512
#define OCTAVES 8

enum method {
    M_TA_NOISE3,
    M_TA_NOISE3_BATCH,
    M_TA_NOISE3F_BATCH,
    M_PERLIN_NOISE3,
    M_TA_FBM3,
    M_TA_FBM3_BATCH,
    M_PERLIN_FBM3,
    M_COUNT
};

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
static const enum method method_base[M_COUNT] = {
    M_PERLIN_NOISE3, M_PERLIN_NOISE3, M_PERLIN_NOISE3, M_PERLIN_NOISE3,
    M_PERLIN_FBM3, M_PERLIN_FBM3, M_PERLIN_FBM3,
};

#define N_SPACINGS 2
static const double spacing_value[N_SPACINGS] = { 1.0 / 32.0, 1.618 };
static const char *const spacing_label[N_SPACINGS] = { "1/32", "1.618" };
static const char *const spacing_kind[N_SPACINGS] = { "coherent", "incoherent" };

#define X0 0.123
#define Y0 0.456
#define Z0 0.789

/* Everything one measurement needs. */
struct bench {
    int n;                   /* grid side */
    double spacing;
    struct perlin_ref perlin;
    struct ta_fractal_params fp;
    double xrow[GRID_MAX], yrow[GRID_MAX], zrow[GRID_MAX], out[GRID_MAX];
    float xrowf[GRID_MAX], yrowf[GRID_MAX], zrowf[GRID_MAX], outf[GRID_MAX];
};

static volatile double sink;

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static void setup_spacing(struct bench *b, double s)
{
    b->spacing = s;
    for (int i = 0; i < b->n; i++) {
        b->xrow[i] = (double)i * s + X0;
        b->zrow[i] = Z0;
        b->xrowf[i] = (float)b->xrow[i];
        b->zrowf[i] = (float)b->zrow[i];
    }
}

/* Runs one method over the whole grid; returns the checksum of its outputs. */
static double run(struct bench *b, enum method m)
{
    const int n = b->n;
    const double s = b->spacing;
    const struct perlin_ref *pr = &b->perlin;
    const struct ta_fractal_params *fp = &b->fp;
    double sum = 0.0;

    switch (m) {
    case M_TA_NOISE3:
        for (int j = 0; j < n; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                sum += ta_noise3(b->xrow[i], y, b->zrow[i], 0);
        }
        break;
    case M_TA_NOISE3_BATCH:
        for (int j = 0; j < n; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                b->yrow[i] = y;
            ta_noise3_batch((size_t)n, b->xrow, b->yrow, b->zrow, 0, b->out);
            for (int i = 0; i < n; i++)
                sum += b->out[i];
        }
        break;
    case M_TA_NOISE3F_BATCH:
        for (int j = 0; j < n; j++) {
            float y = (float)((double)j * s + Y0);
            for (int i = 0; i < n; i++)
                b->yrowf[i] = y;
            ta_noise3f_batch((size_t)n, b->xrowf, b->yrowf, b->zrowf, 0, b->outf);
            for (int i = 0; i < n; i++)
                sum += (double)b->outf[i];
        }
        break;
    case M_PERLIN_NOISE3:
        for (int j = 0; j < n; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                sum += perlin_ref_noise3(pr, b->xrow[i], y, b->zrow[i]);
        }
        break;
    case M_TA_FBM3:
        for (int j = 0; j < n; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                sum += ta_fbm3(b->xrow[i], y, b->zrow[i], fp);
        }
        break;
    case M_TA_FBM3_BATCH:
        for (int j = 0; j < n; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                b->yrow[i] = y;
            ta_fbm3_batch((size_t)n, b->xrow, b->yrow, b->zrow, fp, b->out);
            for (int i = 0; i < n; i++)
                sum += b->out[i];
        }
        break;
    case M_PERLIN_FBM3:
        for (int j = 0; j < n; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                sum += perlin_ref_fbm3(pr, b->xrow[i], y, b->zrow[i], OCTAVES,
                                       fp->lacunarity, fp->gain);
        }
        break;
    case M_COUNT:
        break;
    }
    return sum;
}

static void usage(FILE *f, const char *argv0)
{
    fprintf(f,
            "usage: %s [--quick] [--csv FILE] [--help]\n"
            "Measures ns per sample of the texanim noise (scalar, batched, float batched,\n"
            "%d-octave fBm) against a scalar Perlin improved noise, over a %dx%d grid at\n"
            "spacings 1/32 (coherent) and 1.618 (incoherent); minimum of 5 runs.\n"
            "  --quick     64x64 grid, 1 run (smoke test)\n"
            "  --csv FILE  also write the results as CSV to FILE\n"
            "  --help      this text\n",
            argv0, OCTAVES, GRID_MAX, GRID_MAX);
}

static int write_csv(const char *path, double ns[M_COUNT][N_SPACINGS])
{
    size_t len = strlen(path) + 32;
    char *tmp = malloc(len);
    if (!tmp) {
        fprintf(stderr, "texanim-bench: out of memory\n");
        return -1;
    }
    snprintf(tmp, len, "%s.tmp%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "w");
    if (!f) {
        fprintf(stderr, "texanim-bench: cannot write %s: %s\n", tmp, strerror(errno));
        free(tmp);
        return -1;
    }
    fprintf(f, "method,spacing,ns_per_sample,ratio_vs_perlin\n");
    for (int si = 0; si < N_SPACINGS; si++)
        for (int m = 0; m < M_COUNT; m++)
            fprintf(f, "%s,%.6g,%.3f,%.4f\n", method_name[m], spacing_value[si], ns[m][si],
                    ns[m][si] / ns[method_base[m]][si]);
    int bad = ferror(f);
    if (fclose(f) != 0)
        bad = 1;
    if (bad || rename(tmp, path) != 0) {
        fprintf(stderr, "texanim-bench: cannot write %s: %s\n", path, strerror(errno));
        remove(tmp);
        free(tmp);
        return -1;
    }
    free(tmp);
    return 0;
}

int ta_bench_main(int argc, char **argv)
{
    int quick = 0;
    const char *csv = NULL;

    for (int a = 1; a < argc; a++) {
        if (strcmp(argv[a], "--quick") == 0) {
            quick = 1;
        } else if (strcmp(argv[a], "--csv") == 0 && a + 1 < argc) {
            csv = argv[++a];
        } else if (strcmp(argv[a], "--help") == 0 || strcmp(argv[a], "-h") == 0) {
            usage(stdout, argv[0]);
            return 0;
        } else {
            fprintf(stderr, "texanim-bench: unknown or incomplete option '%s'\n", argv[a]);
            usage(stderr, argv[0]);
            return 2;
        }
    }

    static struct bench b;
    b.n = quick ? 64 : GRID_MAX;
    const int reps = quick ? 1 : 5;
    perlin_ref_init(&b.perlin, 0);
    ta_fractal_params_default(&b.fp);
    b.fp.octaves = OCTAVES;
    b.fp.lacunarity = 2.0;
    b.fp.gain = 0.5;
    b.fp.seed = 0;
    if (ta_fractal_params_check(&b.fp, NULL) != 0) {
        fprintf(stderr, "texanim-bench: fractal parameters rejected\n");
        return 1;
    }

    double ns[M_COUNT][N_SPACINGS];
    const double samples = (double)b.n * (double)b.n;

    for (int si = 0; si < N_SPACINGS; si++) {
        setup_spacing(&b, spacing_value[si]);
        for (int m = 0; m < M_COUNT; m++) {
            ns[m][si] = -1.0;
            if (!quick)
                sink = sink + run(&b, (enum method)m); /* warm-up */
        }
        /* Interleave the methods across repetitions so that clock-speed
         * drift affects them alike; keep each one's fastest run. */
        for (int r = 0; r < reps; r++) {
            for (int m = 0; m < M_COUNT; m++) {
                double t0 = now_ns();
                double sum = run(&b, (enum method)m);
                double t = (now_ns() - t0) / samples;
                sink = sink + sum;
                if (ns[m][si] < 0.0 || t < ns[m][si])
                    ns[m][si] = t;
            }
        }
    }

    printf("texanim-bench: %dx%d grid, z = %g, min of %d run%s; %d-octave fBm "
           "(lacunarity 2, gain 0.5)\n",
           b.n, b.n, Z0, reps, reps == 1 ? "" : "s", OCTAVES);
    printf("ratio = ns / ns of the Perlin improved-noise method at the same spacing "
           "(<= 1 is as fast or faster)\n\n");
    printf("%-18s %-18s %12s %10s\n", "method", "spacing", "ns/sample", "ratio");
    for (int si = 0; si < N_SPACINGS; si++) {
        char sp[32];
        snprintf(sp, sizeof sp, "%s (%s)", spacing_label[si], spacing_kind[si]);
        for (int m = 0; m < M_COUNT; m++)
            printf("%-18s %-18s %12.2f %10.3f\n", method_name[m], sp, ns[m][si],
                   ns[m][si] / ns[method_base[m]][si]);
    }

    if (csv && write_csv(csv, ns) != 0)
        return 1;
    return 0;
}

#ifndef TA_BENCH_NO_MAIN
int main(int argc, char **argv)
{
    return ta_bench_main(argc, argv);
}
#endif
