/*
 * noise.c: the noise study: the reference noise against a plain scalar
 * Perlin improved noise (perlin_ref.c): ns per sample over a 512x512 grid
 * at spacings 1/32 (coherent) and 1.618 (incoherent), and 8-octave fBm;
 * ratios against Perlin. Timed in 8-row blocks, methods interleaved, each
 * block its fastest run over two passes (the start and the end of the
 * run, so that a spell of load from other processes does not decide it
 * alone). Target 1.
 *
 * Rows: the noise one point per call and batched (double, float), the 4-D
 * noise one point per call and batched, the 8-octave fBm scalar and batched
 * (double, float), ta_eval and ta_evalf of an
 * 8-octave fBm scene, and the fixed cost of one ta_eval call: n = 1, one
 * call per sample, on a constant program (2 nodes, nothing varying) and on
 * the smallest varying one (P -> noise3 -> colour, 3 nodes); the target is
 * on the second less one ta_noise3 sample, the cost a renderer's program
 * pays per call on top of its per-point work.
 *
 * The targets are stated against what users would otherwise pick,
 * FastNoiseLite (FNL, github.com/Auburn/FastNoiseLite, 1.1.1: 3-D Perlin,
 * frequency 1, and its 8-octave fBm), but FNL is not part of this project,
 * so the bench measures against perlin_ref and converts each target by the
 * ratio perlin_ref / FNL measured once, outside the repository, with FNL
 * fetched separately and timed in one process with perlin_ref on the same
 * grid (gcc 12 -O3, the 2-core AVX-512 machine of the README figures, min
 * of 21 passes of thread CPU time):
 *     perlin_ref_noise3 = 1.41x FNL Perlin 3-D  (20.3 against 14.4 ns)
 *     perlin_ref_fbm3   = 1.47x FNL 8-octave fBm (175 against 119 ns)
 * (1.40..1.42 and 1.47..1.52 over five runs at both spacings), so, e.g.,
 * 0.5x FNL is 0.5 / 1.41 = 0.355x perlin_ref_noise3. On another
 * machine or compiler the ratio can move; the verdicts are only as good as
 * that calibration.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "perlin_ref.h"

/* perlin_ref / FNL, measured as said at the top. */
#define REF_PER_FNL_NOISE 1.41
#define REF_PER_FNL_FBM 1.47
/* perlin_ref_noise3's ns per sample in that calibration run: converts the
 * absolute fixed-cost target into perlin_ref calls. */
#define REF_NOISE3_NS 20.3
/* The fixed cost of one ta_eval call, target in ns (on the calibration
 * machine); judged as REF_N1_TARGET_NS / REF_NOISE3_NS perlin_ref_noise3
 * calls so that a slower or faster machine moves both alike. */
#define REF_N1_TARGET_NS 50.0
/* n = 1 calls per grid point are too many: the fixed-cost row runs this
 * many calls per grid row. */
#define N1_CALLS_PER_ROW 64

static const char *const method_name[M_COUNT] = {
    "ta_noise3",
    "ta_noise3_batch",
    "ta_noise3f_batch",
    "ta_noise4",
    "ta_noise4_batch",
    "perlin_noise3",
    "ta_fbm3",
    "ta_fbm3_batch",
    "ta_fbm3f_batch",
    "ta_eval_fbm8",
    "ta_evalf_fbm8",
    "perlin_fbm3",
    "ta_eval_n1",
    "ta_eval_n1_noise",
};

/* The Perlin method each one is compared with. */
static const enum noise_method method_base[M_COUNT] = {
    [M_TA_NOISE3] = M_PERLIN_NOISE3,
    [M_TA_NOISE3_BATCH] = M_PERLIN_NOISE3,
    [M_TA_NOISE3F_BATCH] = M_PERLIN_NOISE3,
    [M_TA_NOISE4] = M_PERLIN_NOISE3,
    [M_TA_NOISE4_BATCH] = M_PERLIN_NOISE3,
    [M_PERLIN_NOISE3] = M_PERLIN_NOISE3,
    [M_TA_FBM3] = M_PERLIN_FBM3,
    [M_TA_FBM3_BATCH] = M_PERLIN_FBM3,
    [M_TA_FBM3F_BATCH] = M_PERLIN_FBM3,
    [M_TA_EVAL_FBM] = M_PERLIN_FBM3,
    [M_TA_EVALF_FBM] = M_PERLIN_FBM3,
    [M_PERLIN_FBM3] = M_PERLIN_FBM3,
    [M_TA_EVAL_N1] = M_PERLIN_NOISE3, /* ns per call against ns per perlin_ref sample */
    [M_TA_EVAL_N1_NOISE] = M_PERLIN_NOISE3,
};

/* The targets as ratios to FNL, each against the FNL method of its
 * base (Perlin 3-D for the noise rows, 8-octave fBm for the fBm rows);
 * M_TA_EVAL_N1_NOISE's is absolute (REF_N1_TARGET_NS, less ta_noise3). */
static const struct noise_target {
    enum noise_method m;
    double vs_fnl;
    const char *what;
} noise_targets[] = {
    { M_TA_NOISE3, 1.2, "one point per call" },
    { M_TA_NOISE3_BATCH, 0.5, "batched 3-D" },
    { M_TA_NOISE3F_BATCH, 0.35, "batched 3-D float" },
    { M_TA_NOISE4_BATCH, 1.0, "batched 4-D (vs FNL 3-D)" },
    { M_TA_FBM3_BATCH, 0.5, "batched 8-octave fBm" },
    { M_TA_EVAL_FBM, 0.55, "ta_eval, 8-octave fBm scene" },
    { M_TA_EVAL_N1_NOISE, 0, "ta_eval fixed cost, n = 1" },
};

/* An 8-octave fBm over the point itself (scale 1: the same lattice cells as
 * the ta_fbm3 rows); for the fixed cost of a call, a scene whose program is
 * a constant (weight 0 folds the texture away) and one noise of the point
 * (the smallest program with a varying node). */
static const char fbm_scene[] =
    "texanim: 1\nbase:\n  - fbm: {scale: 1, octaves: 8, lacunarity: 2, gain: 0.5}\n";
static const char const_scene[] = "texanim: 1\nbase:\n  - fbm: {weight: 0}\n";
static const char noise_scene[] = "texanim: 1\nbase:\n  - noise: {scale: 1}\n";

static const double spacing_value[NOISE_SPACINGS] = { 1.0 / 32.0, 1.618 };
static const char *const spacing_label[NOISE_SPACINGS] = { "1/32", "1.618" };
static const char *const spacing_kind[NOISE_SPACINGS] = { "coherent", "incoherent" };

#define X0 0.123
#define Y0 0.456
#define Z0 0.789
#define W0 0.25

/* Everything one pass of the noise table needs. */
struct nbench {
    int n;                   /* grid side */
    double spacing;
    struct perlin_ref perlin;
    struct ta_fractal_params fp;
    double xrow[NOISE_GRID_MAX], yrow[NOISE_GRID_MAX], zrow[NOISE_GRID_MAX];
    double wrow[NOISE_GRID_MAX];
    double out[NOISE_GRID_MAX];
    float xrowf[NOISE_GRID_MAX], yrowf[NOISE_GRID_MAX], zrowf[NOISE_GRID_MAX];
    float outf[NOISE_GRID_MAX];
    double r[NOISE_GRID_MAX], g[NOISE_GRID_MAX], bl[NOISE_GRID_MAX];
    float rf[NOISE_GRID_MAX], gf[NOISE_GRID_MAX], blf[NOISE_GRID_MAX];
    ta_prog *fbm_prog, *const_prog, *noise_prog;
};

static void setup_spacing(struct nbench *b, double s)
{
    b->spacing = s;
    for (int i = 0; i < b->n; i++) {
        b->xrow[i] = (double)i * s + X0;
        b->zrow[i] = Z0;
        b->wrow[i] = W0;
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
    case M_TA_NOISE4:
        for (int j = j0; j < j1; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                sum += ta_noise4(b->xrow[i], y, b->zrow[i], b->wrow[i], 0, 0);
        }
        break;
    case M_TA_NOISE4_BATCH:
        for (int j = j0; j < j1; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                b->yrow[i] = y;
            ta_noise4_batch((size_t)n, b->xrow, b->yrow, b->zrow, b->wrow, 0, 0, b->out);
            for (int i = 0; i < n; i++)
                sum += b->out[i];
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
    case M_TA_FBM3F_BATCH:
        for (int j = j0; j < j1; j++) {
            float y = (float)((double)j * s + Y0);
            for (int i = 0; i < n; i++)
                b->yrowf[i] = y;
            ta_fbm3f_batch((size_t)n, b->xrowf, b->yrowf, b->zrowf, fp, b->outf);
            for (int i = 0; i < n; i++)
                sum += (double)b->outf[i];
        }
        break;
    case M_TA_EVAL_FBM:
        /* Colour and value, as a renderer asks for them. */
        for (int j = j0; j < j1; j++) {
            double y = (double)j * s + Y0;
            for (int i = 0; i < n; i++)
                b->yrow[i] = y;
            ta_eval(b->fbm_prog, 0.5, (size_t)n, b->xrow, b->yrow, b->zrow, b->r, b->g, b->bl,
                    b->out);
            for (int i = 0; i < n; i++)
                sum += b->out[i] + b->r[i];
        }
        break;
    case M_TA_EVALF_FBM:
        for (int j = j0; j < j1; j++) {
            float y = (float)((double)j * s + Y0);
            for (int i = 0; i < n; i++)
                b->yrowf[i] = y;
            ta_evalf(b->fbm_prog, 0.5f, (size_t)n, b->xrowf, b->yrowf, b->zrowf, b->rf, b->gf,
                     b->blf, b->outf);
            for (int i = 0; i < n; i++)
                sum += (double)b->outf[i] + (double)b->rf[i];
        }
        break;
    case M_TA_EVAL_N1:
        for (int j = j0; j < j1; j++)
            for (int i = 0; i < N1_CALLS_PER_ROW; i++) {
                ta_eval(b->const_prog, 0.5, 1, b->xrow + i, b->xrow + j % n, b->zrow, b->r,
                        b->g, b->bl, b->out);
                sum += b->out[0];
            }
        break;
    case M_TA_EVAL_N1_NOISE:
        for (int j = j0; j < j1; j++)
            for (int i = 0; i < N1_CALLS_PER_ROW; i++) {
                ta_eval(b->noise_prog, 0.5, 1, b->xrow + i, b->xrow + j % n, b->zrow, b->r,
                        b->g, b->bl, b->out);
                sum += b->out[0];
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
    b->fbm_prog = b->const_prog = b->noise_prog = NULL;
    {
        ta_scene *sc = NULL;
        int bad = bench_load_text(&sc, fbm_scene, "noise-fbm8", NULL) < 0 ||
                  !(b->fbm_prog = bench_make_prog(sc, TA_DETAIL_FULL, "noise-fbm8"));
        ta_scene_destroy(&sc);
        bad = bad || bench_load_text(&sc, const_scene, "noise-const", NULL) < 0 ||
              !(b->const_prog = bench_make_prog(sc, TA_DETAIL_FULL, "noise-const"));
        ta_scene_destroy(&sc);
        bad = bad || bench_load_text(&sc, noise_scene, "noise-noise", NULL) < 0 ||
              !(b->noise_prog = bench_make_prog(sc, TA_DETAIL_FULL, "noise-noise"));
        ta_scene_destroy(&sc);
        if (bad) {
            ta_prog_destroy(&b->fbm_prog);
            ta_prog_destroy(&b->const_prog);
            ta_prog_destroy(&b->noise_prog);
            free(b);
            return -1;
        }
        res->n1_nodes = ta_prog_size(b->const_prog);
        res->n1_noise_nodes = ta_prog_size(b->noise_prog);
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
    ta_prog_destroy(&b->fbm_prog);
    ta_prog_destroy(&b->const_prog);
    ta_prog_destroy(&b->noise_prog);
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
            /* The n = 1 rows make N1_CALLS_PER_ROW calls per grid row. */
            int n1 = m == M_TA_EVAL_N1 || m == M_TA_EVAL_N1_NOISE;
            res->ns[m][si] = tot * 1e9 / (n1 ? (double)n * N1_CALLS_PER_ROW : samples);
        }
    printf("== noise: %dx%d grid, z = %g; %d-row blocks, each the fastest of %d runs in two "
           "passes\n   (start and end of the run; wall clock); %d-octave fBm (lacunarity 2, "
           "gain 0.5)\n",
           n, n, Z0, NOISE_BLOCK_ROWS, res->reps_done, NOISE_OCTAVES);
    printf("   ratio = ns / ns of the Perlin improved-noise method at the same spacing; "
           "ta_eval_n1*: ns per\n   call (n = 1; a %zu-node constant program, and %zu nodes "
           "P -> noise3 -> colour) against\n   perlin_noise3's ns per sample\n",
           res->n1_nodes, res->n1_noise_nodes);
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

/* Target 1: the targets against FastNoiseLite, each converted to
 * perlin_ref by the calibration at the top; every target at both spacings. */
void bench_noise_targets(const struct bench *ctx)
{
    const struct noise_res *res = &ctx->noise;
    int ok = 1;
    printf("   (1) against FastNoiseLite (FNL), through perlin_ref = %.2fx FNL noise, %.2fx "
           "FNL fBm\n       (measured once outside the repository, see tools/bench/noise.c)\n",
           REF_PER_FNL_NOISE, REF_PER_FNL_FBM);
    for (size_t t = 0; t < sizeof(noise_targets) / sizeof(noise_targets[0]); t++) {
        const struct noise_target *nt = &noise_targets[t];
        const int fbm = method_base[nt->m] == M_PERLIN_FBM3;
        const double cal = fbm ? REF_PER_FNL_FBM : REF_PER_FNL_NOISE;
        /* vs perlin_ref: the FNL target over the calibration; the fixed
         * cost in perlin_ref_noise3 calls. */
        const double lim = nt->m == M_TA_EVAL_N1_NOISE ? REF_N1_TARGET_NS / REF_NOISE3_NS
                                                       : nt->vs_fnl / cal;
        for (int si = 0; si < NOISE_SPACINGS; si++) {
            double ns = res->ns[nt->m][si];
            double r, fixed = 0;
            int hit;
            if (nt->m == M_TA_EVAL_N1_NOISE) {
                /* The call less its one noise: what every call costs. */
                fixed = ns - res->ns[M_TA_NOISE3][si];
                ns = fixed;
            }
            r = ns / res->ns[method_base[nt->m]][si];
            hit = r <= lim;
            ok &= hit;
            if (nt->m == M_TA_EVAL_N1_NOISE)
                printf("   (1) %-28s spacing %-5s %.1f ns per call less ta_noise3 = %.2f "
                       "perlin_ref calls\n       [<= %.2f, i.e. %.0f ns at the calibration; "
                       "constant program %.1f ns]: %s\n",
                       nt->what, spacing_label[si], fixed, r, lim, REF_N1_TARGET_NS,
                       res->ns[M_TA_EVAL_N1][si], bench_verdict(hit));
            else
                printf("   (1) %-28s spacing %-5s %.3fx perlin_ref = %.2fx FNL [<= %.2fx FNL = "
                       "%.3fx perlin_ref]: %s\n",
                       nt->what, spacing_label[si], r, r * cal, nt->vs_fnl, lim,
                       bench_verdict(hit));
        }
    }
    printf("   (1) overall: %s\n", bench_verdict(ok));
}
