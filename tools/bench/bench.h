/*
 * bench.h: the inside of texanim-bench (also `texanim bench`), the
 * speed-against-accuracy benchmark of issue 6; tools/bench.h is its entry
 * point. In one run, for a fixed set of scenes (the five paper presets
 * flame, lens, planet, absorption and apple), it measures what each method
 * choice costs and how far its frames are from the double-precision C
 * reference of the same frames. One file per study:
 *
 *   noise.c      the reference noise against a plain scalar Perlin
 *                improved noise (perlin_ref.c), in two passes
 *   precision.c  noise error against coordinate magnitude
 *   main_study.c 512x512, 8 frames per preset: float, n = 1, colour-map
 *                lookups, linear palette, footprint cut, static scene,
 *                threads
 *   octaves.c    octave count and the footprint cut against a supersampled
 *                reference
 *   pov.c        POV-Ray exact against native mode
 *   rsl.c        RenderMan SL exact against native mode (Aqsis)
 *   glsl.c       the GLSL fragment shader on llvmpipe (texanim-bench only)
 *
 * and main.c (options, the order of the studies), report.c (the tables,
 * the targets, CSV and chart output), scene.c (presets, programs, the
 * threaded reference render) and util.c (timing, errors, result rows,
 * notes, files and child processes).
 *
 * Single-thread render costs are thread CPU time (robust against other load
 * on the machine), the minimum over repetitions interleaved across methods;
 * the noise table uses the wall clock on short blocks (a CPU-time read costs
 * microseconds in a VM); thread speed-ups are given in wall time and as the
 * CPU-time critical path. Figures are ratios against the baseline of the
 * same run; absolute times are printed, never asserted.
 *
 * Everything a run measures and writes lives in one struct bench, which
 * main.c allocates and passes to every study: the files have no mutable
 * state of their own.
 */
#ifndef TA_TOOLS_BENCH_BENCH_H
#define TA_TOOLS_BENCH_BENCH_H

#include <stddef.h>
#include <stdio.h>

#include <texanim/texanim.h>

#include "../cli.h" /* cli_fmt: names and paths never cut short */

#define PROG "texanim-bench"

#if defined(__GNUC__)
#  define BENCH_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#  define BENCH_PRINTF(a, b)
#endif

/* The scenes of the main, octave, POV-Ray and RSL studies. */
#define NSCENES 5
extern const char *const bench_scene_names[NSCENES];

/* Error statistics of an image against its reference. */
struct err_acc {
    double max, sumsq, n;
};

/* The chart panel a result row is drawn in. */
enum panel { PANEL_NONE = 0, PANEL_IMPL, PANEL_DETAIL };

/* One result: a method on a scene (one CSV row). */
struct row {
    char study[16], method[40], scene[24];
    double spf;          /* seconds per frame (< 0: none) */
    double nsps;         /* ns per sample */
    int has_err;
    struct err_acc e;
    double ratio;        /* time against the study's baseline (< 0: none) */
    int w, h, frames;
    char errvs[40];      /* what the error is measured against */
    char note[256];
    enum panel panel;
};

/* The noise study (noise.c). */
#define NOISE_GRID_MAX 512
#define NOISE_OCTAVES 8
#define NOISE_SPACINGS 2
#define NOISE_BLOCK_ROWS 8 /* rows per timed block */

enum noise_method {
    M_TA_NOISE3,
    M_TA_NOISE3_BATCH,
    M_TA_NOISE3F_BATCH,
    M_TA_NOISE4,
    M_TA_NOISE4_BATCH,
    M_PERLIN_NOISE3,
    M_TA_FBM3,
    M_TA_FBM3_BATCH,
    M_TA_FBM3F_BATCH,
    M_TA_EVAL_FBM,       /* ta_eval of an 8-octave fBm scene, one grid row per call */
    M_TA_EVALF_FBM,      /* the same through ta_evalf */
    M_PERLIN_FBM3,
    M_TA_EVAL_N1,        /* one ta_eval call per sample, n = 1, constant program */
    M_TA_EVAL_N1_NOISE,  /* the same on the 3-node program P -> noise3 -> colour */
    M_COUNT
};

struct noise_res {
    int n;               /* grid side */
    int reps_done;
    size_t n1_nodes;     /* IR nodes of the M_TA_EVAL_N1 program */
    size_t n1_noise_nodes; /* and of the M_TA_EVAL_N1_NOISE one */
    /* per block, its fastest time over both passes */
    double best[NOISE_SPACINGS][M_COUNT][NOISE_GRID_MAX / NOISE_BLOCK_ROWS + 1];
    double ns[M_COUNT][NOISE_SPACINGS]; /* ns per sample (bench_noise_report) */
};

/* The precision study (precision.c). */
#define NMAG 19 /* 10^0, 10^0.5, ..., 10^9 */

struct prec {
    double mag, fmax, fevmax, dmax;
    int samples;
};

/* The main study, per scene: what the targets need (main_study.c). */
struct main_res {
    double ref_cpu, stat_cpu, calls_anim, calls_static;
    double wall1, wall2, cpu2;
    int has_static;
    char stat_note[128];
};

/* The POV-Ray study, per scene (pov.c). */
struct pov_res {
    int ok;
    double ns_exact, ns_native, ns_const, ns_spline;
    double spline_max; /* POV-Ray's splines against the polynomial, max |diff| */
    double ns_cmap;    /* option color-map (exact noise) */
    int cmap_levels;   /* its largest 8-bit sRGB level difference from the C reference */
};

/* The RSL study, per scene (rsl.c). */
struct rsl_res {
    int ok;
    double ns_exact, ns_native, ns_const;
};

/* The GLSL study, per scene (glsl.c). */
struct glsl_res {
    int ok;
    double ns_glsl, ns_c, rms, max;
};

#define BENCH_MAX_NOTES 64

/* The run's context. */
struct bench {
    /* options */
    int quick;           /* tiny sizes, 1 repetition */
    int no_pov;          /* skip the POV-Ray study */
    int no_glsl;         /* skip the GLSL study */
    /* output */
    struct row *rows;
    size_t nrows, caprows;
    char notes[BENCH_MAX_NOTES][256]; /* printed at the end: skips, substitutions */
    int nnotes;
    /* state */
    unsigned long long rng;  /* xorshift64* state (precision study) */
    volatile double sink;    /* checksums of timed loops, so that they are not optimised away */
    /* results the targets and the charts read */
    struct noise_res noise;
    struct prec precision[NMAG];
    struct main_res main[NSCENES];
    struct pov_res pov[NSCENES];
    int did_pov;
    struct rsl_res rsl[NSCENES];
    struct glsl_res glsl[NSCENES];
    int did_glsl;
};

/* util.c */
double bench_wall_s(void);
double bench_cpu_s(void); /* CPU time of the calling thread (falls back to wall time) */
void *bench_xmalloc(size_t n); /* exits on failure */
double bench_load_average(void); /* the 1-minute load average, or -1 */
int bench_on_path(const char *exe);
void bench_err_add(struct err_acc *e, const double *a, const double *ref, size_t n);
double bench_err_rms(const struct err_acc *e);
struct row *bench_row(struct bench *ctx, const char *study, const char *method, const char *scene);
/* A row with its time: seconds per frame spf of w x h pixels (ns per
 * sample from it), w, h and frames set. */
struct row *bench_row_timed(struct bench *ctx, const char *study, const char *method,
                            const char *scene, double spf, int w, int h, int frames);
void bench_note(struct bench *ctx, const char *fmt, ...) BENCH_PRINTF(2, 3);
int bench_write_file(const char *path, const char *text, size_t len);
int bench_run_logged(const char *dir, const char *logp, const char *povini,
                     const char *const argv[], int *status, char *err, size_t errsize);

/* scene.c */
char *bench_strip_sections(const char *text, const char *const *keys, size_t nkeys);
int bench_load_text(ta_scene **s, const char *text, const char *name,
                    const struct ta_scene_settings *st);
int bench_load_preset(ta_scene **s, const char *name, int w, int h, int frames,
                      struct ta_scene_settings *st);
ta_prog *bench_make_prog(const ta_scene *s, enum ta_detail detail, const char *what);
int bench_render_threads(const ta_prog *p, double t, const struct ta_scene_settings *st,
                         double *rgb, int nthreads, double *cpu_max);

/* The studies. Each prints its lines and adds its rows and notes. */
int bench_noise_pass(struct bench *ctx, int first); /* 0 or -1 */
void bench_noise_report(struct bench *ctx);
void bench_noise_targets(const struct bench *ctx);
void bench_precision(struct bench *ctx);
int bench_main_study(struct bench *ctx);            /* the number of failed scenes */
void bench_main_targets(const struct bench *ctx);
int bench_octaves(struct bench *ctx);               /* the number of failed scenes */
void bench_pov(struct bench *ctx);                  /* sets ctx->did_pov */
void bench_pov_targets(const struct bench *ctx);
void bench_rsl(struct bench *ctx);
void bench_rsl_targets(const struct bench *ctx);
void bench_glsl(struct bench *ctx);
void bench_glsl_summary(const struct bench *ctx);

/* report.c */
const char *bench_verdict(int ok);
/* One renderer's exact/native per-pixel ratios (target <= 0: none). */
struct ratio_in {
    int ok;
    double ns_exact, ns_native, ns_const;
};
void bench_print_exact_native(const char *num, const char *renderer, const char *constant,
                              const struct ratio_in *r, int nscenes, double target);
/* The tables, the chart points and (unless `only`) the targets. */
void bench_report(struct bench *ctx, int only);
/* CSV, chart data and charts; returns the number of failures. */
int bench_write_outputs(struct bench *ctx, const char *csv, const char *chart);

#endif /* TA_TOOLS_BENCH_BENCH_H */
