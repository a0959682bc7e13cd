/*
 * bench.c: texanim-bench (also `texanim bench`), the speed-against-accuracy
 * benchmark of issue 6. In one run, for a fixed set of scenes (the five
 * paper presets flame, lens, planet, absorption and apple), it measures what
 * each method choice costs and how far its frames are from the
 * double-precision C reference of the same frames:
 *
 *   noise      the reference noise against a plain scalar Perlin improved
 *              noise (tools/perlin_ref.c): ns per sample over a 512x512 grid
 *              at spacings 1/32 (coherent) and 1.618 (incoherent), and
 *              8-octave fBm; ratios against Perlin. Timed in 8-row blocks,
 *              methods interleaved, each block its fastest run over two
 *              passes (the start and the end of the run).
 *   main       512x512, 8 frames per preset, one thread: the reference
 *              (ta_render_scene_rows, double, batched) against float
 *              evaluation (ta_evalf), one point per ta_eval call (n = 1;
 *              every 8th row), the colour map as a sampled lookup of 16..1024
 *              entries (value-only program + LUT) and as a linear palette,
 *              the pixel-footprint octave cut, the static scene (no motions,
 *              shapes or bindings: the animation overhead) and 2 threads
 *              against 1 (wall time, and the larger thread's CPU time: the
 *              frame time on idle cores).
 *   octaves    128x128, 8 frames: the base term's octave count 1..10, the
 *              preset's own count and the footprint cut, each against an
 *              8x8-supersampled render of the full-octave double program
 *              (rendered at 1024x1024 and box-filtered).
 *   pov        128x128, 2 frames, one POV-Ray thread: exact against native
 *              mode, POV-Ray's own "Trace Time" per pixel (its CPU-seconds
 *              figure), and a constant-pigment scene; each mode's
 *              error against the C reference (clamped to [0,1] as POV-Ray
 *              clamps its colours; 16-bit PPM output).
 *   rsl        only with `aqsis` and `aqsl` on PATH (skipped otherwise):
 *              128x128, all 8 frames in one aqsis process (the emitted RIB,
 *              ntime a uniform shader parameter of the full program), exact
 *              against native mode and a constant shader under the same
 *              RIB; aqsis's CPU time per pixel, and each mode's error
 *              against the C reference of the scene's view
 *              (ta_render_scene_rows: the RIB renders the view shader, the
 *              scene's camera; unclamped, as the shader writes Ci; float
 *              TIFF output).
 *   precision  max |noise error| against coordinate magnitude 1..1e9 for
 *              float and double (errors against the re-centred double
 *              evaluation: the noise has period 289).
 *
 * Single-thread render costs are thread CPU time (robust against other load
 * on the machine), the minimum over repetitions interleaved across methods;
 * the noise table uses the wall clock on short blocks (a CPU-time read costs
 * microseconds in a VM); thread speed-ups are given in wall time and as the
 * CPU-time critical path. Figures are ratios against the baseline of the
 * same run; absolute times are printed, never asserted.
 *
 * Usage: texanim-bench [--quick] [--csv FILE] [--chart DIR] [--no-pov] [--help]
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <texanim/texanim.h>

#include "bench.h"
#include "image.h"
#include "povsandbox.h"
#include "perlin_ref.h"

#define PROG "texanim-bench"

/* ------------------------------------------------------------------------
 * Small utilities
 * ------------------------------------------------------------------------ */

static volatile double sink;

static double wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU time of the calling thread (falls back to wall time). */
static double cpu_s(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0)
        return wall_s();
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) {
        fprintf(stderr, PROG ": out of memory\n");
        exit(1);
    }
    return p;
}

static void *xcalloc(size_t n, size_t m)
{
    void *p = calloc(n ? n : 1, m ? m : 1);
    if (!p) {
        fprintf(stderr, PROG ": out of memory\n");
        exit(1);
    }
    return p;
}

/* xorshift64*: deterministic random numbers in [0,1). */
static unsigned long long rng_state = 0x9e3779b97f4a7c15ULL;
static double rnd(void)
{
    rng_state ^= rng_state >> 12;
    rng_state ^= rng_state << 25;
    rng_state ^= rng_state >> 27;
    return (double)((rng_state * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

/* The 1-minute load average (Linux /proc/loadavg), or -1. */
static double load_average(void)
{
    FILE *f = fopen("/proc/loadavg", "r");
    double v = -1;
    if (f) {
        if (fscanf(f, "%lf", &v) != 1)
            v = -1;
        fclose(f);
    }
    return v;
}

static int on_path(const char *exe)
{
    const char *path = getenv("PATH");
    char buf[4096];
    if (!path)
        return 0;
    while (*path) {
        size_t n = strcspn(path, ":");
        if (n > 0 && n + strlen(exe) + 2 < sizeof(buf)) {
            memcpy(buf, path, n);
            buf[n] = '/';
            strcpy(buf + n + 1, exe);
            if (access(buf, X_OK) == 0)
                return 1;
        }
        path += n;
        if (*path == ':')
            path++;
    }
    return 0;
}

/* Error statistics of an image against its reference. */
struct err_acc {
    double max, sumsq, n;
};

static void err_add(struct err_acc *e, const double *a, const double *ref, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        double d = fabs(a[i] - ref[i]);
        if (d != d)
            d = INFINITY;
        if (d > e->max)
            e->max = d;
        e->sumsq += d * d;
    }
    e->n += (double)n;
}

static double err_rms(const struct err_acc *e)
{
    return e->n > 0 ? sqrt(e->sumsq / e->n) : 0.0;
}

/* ------------------------------------------------------------------------
 * Result rows
 * ------------------------------------------------------------------------ */

enum panel { PANEL_NONE = 0, PANEL_IMPL, PANEL_DETAIL };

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

static struct row *rows;
static size_t nrows, caprows;

static struct row *row_new(const char *study, const char *method, const char *scene)
{
    struct row *r;
    if (nrows == caprows) {
        caprows = caprows ? 2 * caprows : 64;
        rows = realloc(rows, caprows * sizeof(*rows));
        if (!rows) {
            fprintf(stderr, PROG ": out of memory\n");
            exit(1);
        }
    }
    r = &rows[nrows++];
    memset(r, 0, sizeof(*r));
    snprintf(r->study, sizeof(r->study), "%s", study);
    snprintf(r->method, sizeof(r->method), "%s", method);
    snprintf(r->scene, sizeof(r->scene), "%s", scene);
    r->spf = r->nsps = r->ratio = -1.0;
    return r;
}

/* Notes printed at the end (skips, substitutions). */
static char notes[64][256];
static int nnotes;

#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
static void note(const char *fmt, ...)
{
    va_list ap;
    if (nnotes >= 64)
        return;
    va_start(ap, fmt);
    vsnprintf(notes[nnotes++], sizeof(notes[0]), fmt, ap);
    va_end(ap);
}

/* ------------------------------------------------------------------------
 * Study 1: the noise table (reference noise against Perlin)
 * ------------------------------------------------------------------------ */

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

/* Rows per timed block of the noise table. */
#define NBLOCK_ROWS 8

#define X0 0.123
#define Y0 0.456
#define Z0 0.789

/* Everything one noise measurement needs. */
struct nbench {
    int n;                   /* grid side */
    double spacing;
    struct perlin_ref perlin;
    struct ta_fractal_params fp;
    double xrow[GRID_MAX], yrow[GRID_MAX], zrow[GRID_MAX], out[GRID_MAX];
    float xrowf[GRID_MAX], yrowf[GRID_MAX], zrowf[GRID_MAX], outf[GRID_MAX];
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
static double nrun(struct nbench *b, enum method m, int j0, int j1)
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
                sum += perlin_ref_fbm3(pr, b->xrow[i], y, b->zrow[i], OCTAVES,
                                       fp->lacunarity, fp->gain);
        }
        break;
    case M_COUNT:
        break;
    }
    return sum;
}

static double noise_ns[M_COUNT][N_SPACINGS];

/* The noise table is measured in two passes, one at the start of the run
 * and one at the end, so that a spell of load from other processes does not
 * decide it alone; each block keeps its fastest time over both. */
static struct nbench noise_b;
static double noise_best[N_SPACINGS][M_COUNT][GRID_MAX / NBLOCK_ROWS + 1];
static int noise_reps_done;

static int noise_measure(int quick, int first)
{
    struct nbench *b = &noise_b;
    const int reps = quick ? 1 : 3;
    const int nblk = (GRID_MAX + NBLOCK_ROWS - 1) / NBLOCK_ROWS;
    if (first) {
        b->n = quick ? 64 : GRID_MAX;
        perlin_ref_init(&b->perlin, 0);
        ta_fractal_params_default(&b->fp);
        b->fp.octaves = OCTAVES;
        b->fp.lacunarity = 2.0;
        b->fp.gain = 0.5;
        b->fp.seed = 0;
        if (ta_fractal_params_check(&b->fp, NULL) != 0) {
            fprintf(stderr, PROG ": fractal parameters rejected\n");
            return -1;
        }
        for (int si = 0; si < N_SPACINGS; si++)
            for (int m = 0; m < M_COUNT; m++)
                for (int k = 0; k < nblk; k++)
                    noise_best[si][m][k] = INFINITY;
        noise_reps_done = 0;
    }
    for (int si = 0; si < N_SPACINGS; si++) {
        setup_spacing(b, spacing_value[si]);
        if (!quick)
            for (int m = 0; m < M_COUNT; m++)
                sink = sink + nrun(b, (enum method)m, 0, b->n); /* warm-up */
        /* The grid in blocks of NBLOCK_ROWS rows; every method runs each
         * block in turn, `reps` times, and each block keeps its fastest
         * time (wall clock): other load on the machine then meets all the
         * methods alike, and a preempted run never counts. */
        for (int r = 0; r < reps; r++) {
            for (int k = 0; k * NBLOCK_ROWS < b->n; k++) {
                int j0 = k * NBLOCK_ROWS, j1 = j0 + NBLOCK_ROWS < b->n ? j0 + NBLOCK_ROWS : b->n;
                for (int m = 0; m < M_COUNT; m++) {
                    double t0 = wall_s();
                    double sum = nrun(b, (enum method)m, j0, j1);
                    double t = wall_s() - t0;
                    sink = sink + sum;
                    if (t < noise_best[si][m][k])
                        noise_best[si][m][k] = t;
                }
            }
        }
    }
    noise_reps_done += reps;
    return 0;
}

static void noise_report(void)
{
    const struct nbench *b = &noise_b;
    const double samples = (double)b->n * (double)b->n;
    for (int si = 0; si < N_SPACINGS; si++)
        for (int m = 0; m < M_COUNT; m++) {
            double tot = 0;
            for (int k = 0; k * NBLOCK_ROWS < b->n; k++)
                tot += noise_best[si][m][k];
            noise_ns[m][si] = tot * 1e9 / samples;
        }
    printf("== noise: %dx%d grid, z = %g; %d-row blocks, each the fastest of %d runs in two "
           "passes\n   (start and end of the run; wall clock); %d-octave fBm (lacunarity 2, "
           "gain 0.5)\n",
           b->n, b->n, Z0, NBLOCK_ROWS, noise_reps_done, OCTAVES);
    printf("   ratio = ns / ns of the Perlin improved-noise method at the same spacing\n");
    printf("   %-18s %-18s %12s %10s\n", "method", "spacing", "ns/sample", "ratio");
    for (int si = 0; si < N_SPACINGS; si++) {
        char sp[32], scene[24];
        snprintf(sp, sizeof sp, "%s (%s)", spacing_label[si], spacing_kind[si]);
        snprintf(scene, sizeof scene, "grid-%s", spacing_label[si]);
        for (int m = 0; m < M_COUNT; m++) {
            double ratio = noise_ns[m][si] / noise_ns[method_base[m]][si];
            struct row *r = row_new("noise", method_name[m], scene);
            printf("   %-18s %-18s %12.2f %10.3f\n", method_name[m], sp, noise_ns[m][si], ratio);
            r->nsps = noise_ns[m][si];
            r->spf = noise_ns[m][si] * samples * 1e-9;
            r->ratio = ratio;
            r->w = r->h = b->n;
            r->frames = 1;
            snprintf(r->note, sizeof(r->note), "%s; ratio vs %s", spacing_kind[si],
                     method_name[method_base[m]]);
        }
    }
    printf("\n");
}

/* ------------------------------------------------------------------------
 * Study 2: precision against coordinate magnitude
 * ------------------------------------------------------------------------ */

#define NMAG 19 /* 10^0, 10^0.5, ..., 10^9 */

struct prec {
    double mag, fmax, fevmax, dmax;
    int samples;
};
static struct prec precision[NMAG];

/* One coordinate at magnitude m: the true value is 289 k + r (exactly, as a
 * real number); `c` is the re-centred coordinate the reference uses. */
static void prec_coord(double m, double *xd, float *xf, double *c)
{
    double sgn = rnd() < 0.5 ? -1.0 : 1.0;
    if (m < (double)TA_NOISE_PERIOD) {
        double x = sgn * m * (1.0 + rnd());
        *xd = x;
        *c = x;
    } else {
        double k = floor(m * (1.0 + rnd()) / TA_NOISE_PERIOD);
        double r = (double)TA_NOISE_PERIOD * rnd();
        *xd = sgn * (double)TA_NOISE_PERIOD * k + r; /* one rounding */
        *c = r;
    }
    *xf = (float)*xd;
}

static void study_precision(int quick)
{
    const int ns = quick ? 500 : 100000;
    for (int k = 0; k < NMAG; k++) {
        struct prec *p = &precision[k];
        p->mag = pow(10.0, 0.5 * k);
        p->samples = ns;
        p->fmax = p->fevmax = p->dmax = 0.0;
        for (int s = 0; s < ns; s++) {
            double xd, yd, zd, cx, cy, cz, ref, vd, vf, vfd;
            float xf, yf, zf;
            prec_coord(p->mag, &xd, &xf, &cx);
            prec_coord(p->mag, &yd, &yf, &cy);
            prec_coord(p->mag, &zd, &zf, &cz);
            ref = ta_noise3(cx, cy, cz, 0);
            vd = ta_noise3(xd, yd, zd, 0);
            vf = (double)ta_noise3f(xf, yf, zf, 0);
            vfd = ta_noise3((double)xf, (double)yf, (double)zf, 0);
            if (fabs(vd - ref) > p->dmax)
                p->dmax = fabs(vd - ref);
            if (fabs(vf - ref) > p->fmax)
                p->fmax = fabs(vf - ref);
            if (fabs(vf - vfd) > p->fevmax)
                p->fevmax = fabs(vf - vfd);
        }
    }
    printf("== precision: max |noise error| at coordinate magnitude M (%d random points each;\n"
           "   reference: the double noise at the point re-centred by whole periods of 289)\n",
           ns);
    printf("   %10s %14s %14s %14s\n", "M", "float", "float (eval)", "double");
    for (int k = 0; k < NMAG; k += 2)
        printf("   %10.0e %14.3g %14.3g %14.3g\n", precision[k].mag, precision[k].fmax,
               precision[k].fevmax, precision[k].dmax);
    printf("   float: ta_noise3f at the point rounded to float; float (eval): against ta_noise3 "
           "at that\n   same float point; double: ta_noise3 at the point rounded to double "
           "(0 below M = 289:\n   the point is its own reference there)\n\n");
}

/* ------------------------------------------------------------------------
 * Scene helpers: preset text surgery, IR parsing, camera
 * ------------------------------------------------------------------------ */

static const char *const scene_names[] = { "flame", "lens", "planet", "absorption", "apple" };
#define NSCENES 5

/* A copy of YAML text without the named top-level sections (a section runs
 * from its key at column 0 to the next key at column 0). */
static char *strip_sections(const char *text, const char *const *keys, size_t nkeys)
{
    size_t len = strlen(text), o = 0;
    char *out = xmalloc(len + 1);
    const char *p = text;
    int skipping = 0;
    while (*p) {
        const char *eol = strchr(p, '\n');
        size_t n = eol ? (size_t)(eol - p) + 1 : strlen(p);
        if ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || *p == '_') {
            size_t k, kl = strcspn(p, ":\n");
            skipping = 0;
            for (k = 0; k < nkeys; k++)
                if (kl == strlen(keys[k]) && !strncmp(p, keys[k], kl))
                    skipping = 1;
        }
        if (!skipping) {
            memcpy(out + o, p, n);
            o += n;
        }
        p += n;
    }
    out[o] = 0;
    return out;
}

static int load_text(ta_scene **s, const char *text, const char *name,
                     const struct ta_scene_settings *st)
{
    struct ta_error err;
    if (ta_scene_load_string(s, text, strlen(text), name, NULL, &err) < 0) {
        fprintf(stderr, PROG ": %s: %s\n", name, err.msg);
        return -1;
    }
    if (st && ta_scene_set_settings(*s, st, &err) < 0) {
        fprintf(stderr, PROG ": %s: %s\n", name, err.msg);
        ta_scene_destroy(s);
        return -1;
    }
    return 0;
}

/* Loads a preset with its size and frame count replaced. */
static int load_preset(ta_scene **s, const char *name, int w, int h, int frames,
                       struct ta_scene_settings *st)
{
    struct ta_error err;
    struct ta_scene_settings tmp;
    if (!st)
        st = &tmp;
    if (ta_scene_load_preset(s, name, NULL, &err) < 0) {
        fprintf(stderr, PROG ": preset %s: %s\n", name, err.msg);
        return -1;
    }
    ta_scene_get_settings(*s, st);
    st->width = w;
    st->height = h;
    st->frames = frames;
    if (ta_scene_set_settings(*s, st, &err) < 0) {
        fprintf(stderr, PROG ": preset %s: %s\n", name, err.msg);
        ta_scene_destroy(s);
        return -1;
    }
    return 0;
}

static ta_prog *make_prog(const ta_scene *s, enum ta_detail detail, const char *what)
{
    struct ta_prog_params pp;
    struct ta_error err;
    ta_prog *p = NULL;
    ta_prog_params_default(&pp);
    pp.detail = detail;
    if (ta_prog_create(&p, s, &pp, &err) < 0) {
        fprintf(stderr, PROG ": %s: %s\n", what, err.msg);
        return NULL;
    }
    return p;
}

/* Replaces every time binding of the scene's base terms and colour map by
 * its value at ntime 0 (ta_effect_set_float unbinds). */
static void unbind_all(ta_scene *s)
{
    static const enum ta_effect_kind kinds[] = { TA_EFFECT_BASE, TA_EFFECT_COLOR };
    for (size_t k = 0; k < 2; k++) {
        for (size_t i = 0; i < ta_scene_count(s, kinds[k]); i++) {
            ta_effect *e = ta_scene_get(s, kinds[k], i);
            const struct ta_effect_info *in = ta_effect_info_of(e);
            for (size_t j = 0; j < in->nparams; j++) {
                double v;
                if (in->params[j].type != TA_PARAM_FLOAT)
                    continue;
                if (ta_effect_get_float(e, in->params[j].key, &v) == 0)
                    ta_effect_set_float(e, in->params[j].key, v, NULL);
            }
        }
    }
}

/* A parsed IR dump (the "ir" emitter): enough to read the colour map's
 * knots and to count noise calls. */
struct irnode {
    char op[16];
    int nargs;
    int args[TA_SPLINE_MAX_KNOTS + 4];
    double imm[3];
    char basis[24];
    int uniform;
};
struct irprog {
    struct irnode *n;
    int count, out_color, out_value;
};

static void ir_free(struct irprog *ir)
{
    free(ir->n);
    memset(ir, 0, sizeof(*ir));
}

static int ir_parse(const ta_prog *p, struct irprog *ir)
{
    struct ta_emit_params ep;
    struct ta_text t = { NULL, 0 };
    struct ta_error err;
    const char *s;
    int cap;
    memset(ir, 0, sizeof(*ir));
    ta_emit_params_default(&ep);
    ep.backend = "ir";
    if (ta_emit(p, &ep, &t, &err) < 0) {
        fprintf(stderr, PROG ": ir dump: %s\n", err.msg);
        return -1;
    }
    cap = (int)ta_prog_size(p) + 2;
    ir->n = xcalloc((size_t)cap + 1, sizeof(*ir->n));
    ir->count = cap;
    for (s = t.data; *s;) {
        const char *eol = strchr(s, '\n');
        char line[4096];
        size_t n = eol ? (size_t)(eol - s) : strlen(s);
        if (n >= sizeof(line))
            n = sizeof(line) - 1;
        memcpy(line, s, n);
        line[n] = 0;
        s += eol ? n + 1 : n;
        if (line[0] == '%') {
            int id = atoi(line + 1);
            char *q = strchr(line, '='), *tok, *save = NULL, *semi;
            struct irnode *nd;
            int nimm = 0;
            if (id <= 0 || id >= cap || !q)
                continue;
            nd = &ir->n[id];
            semi = strchr(q, ';');
            if (semi) {
                nd->uniform = strstr(semi, "uniform") != NULL;
                *semi = 0;
            }
            tok = strtok_r(q + 1, " ", &save);
            if (!tok)
                continue;
            snprintf(nd->op, sizeof(nd->op), "%s", tok);
            while ((tok = strtok_r(NULL, " ", &save))) {
                if (tok[0] == '%') {
                    if (nd->nargs < (int)(sizeof(nd->args) / sizeof(nd->args[0])))
                        nd->args[nd->nargs++] = atoi(tok + 1);
                } else if (!strncmp(tok, "basis=", 6)) {
                    snprintf(nd->basis, sizeof(nd->basis), "%s", tok + 6);
                } else if (strchr(tok, '=')) {
                    continue;
                } else if (nimm < 3) {
                    nd->imm[nimm++] = strtod(tok, NULL);
                }
            }
        } else if (!strncmp(line, "out color %", 11)) {
            ir->out_color = atoi(line + 11);
        } else if (!strncmp(line, "out value %", 11)) {
            ir->out_value = atoi(line + 11);
        }
    }
    ta_text_free(&t);
    return 0;
}

/* The colour map as knots of a spline over the value, when the program's
 * colour is one spline with constant knots applied to the value. */
struct cmap {
    int ok;
    enum ta_spline_basis basis;
    size_t nknots;
    double knots[TA_SPLINE_MAX_KNOTS][3];
};

static void ir_colour_map(const struct irprog *ir, struct cmap *cm)
{
    const struct irnode *c;
    int k;
    cm->ok = 0;
    if (ir->out_color <= 0 || ir->out_color >= ir->count)
        return;
    c = &ir->n[ir->out_color];
    if (strcmp(c->op, "splinev") || c->nargs < 5 || c->args[0] != ir->out_value)
        return;
    if (ta_spline_basis_from_name(c->basis, &cm->basis) < 0)
        return;
    for (k = 1; k < c->nargs; k++) {
        const struct irnode *a = &ir->n[c->args[k]];
        if (c->args[k] <= 0 || c->args[k] >= ir->count || strcmp(a->op, "constv"))
            return;
        memcpy(cm->knots[k - 1], a->imm, sizeof(cm->knots[0]));
    }
    cm->nknots = (size_t)c->nargs - 1;
    cm->ok = 1;
}

/* Noise calls per point: 1 per 3-D/4-D noise, 3 per vector noise, one per
 * (started) octave of a fractal sum. Read from a program folded at one
 * ntime so that octave counts are constants. */
static double ir_noise_calls(const struct irprog *ir)
{
    double calls = 0;
    for (int i = 1; i < ir->count; i++) {
        const struct irnode *n = &ir->n[i];
        int oarg = -1;
        if (n->uniform || !n->op[0])
            continue;
        if (!strcmp(n->op, "noise3") || !strcmp(n->op, "snoise3") || !strcmp(n->op, "noise4"))
            calls += 1;
        else if (!strcmp(n->op, "vnoise3"))
            calls += 3;
        else if (!strcmp(n->op, "fbm") || !strcmp(n->op, "turb"))
            oarg = 1;
        else if (!strcmp(n->op, "fbm4") || !strcmp(n->op, "turb4"))
            oarg = 2;
        if (oarg >= 0 && n->nargs > oarg) {
            const struct irnode *o = &ir->n[n->args[oarg]];
            calls += !strcmp(o->op, "const") ? ceil(o->imm[0]) : 0;
        }
    }
    return calls;
}

static double prog_noise_calls(const ta_prog *p, double ntime)
{
    ta_prog *f = NULL;
    struct irprog ir;
    double calls = -1;
    if (ta_prog_fold(&f, p, ntime, NULL) < 0)
        return -1;
    if (ir_parse(f, &ir) == 0) {
        calls = ir_noise_calls(&ir);
        ir_free(&ir);
    }
    ta_prog_destroy(&f);
    return calls;
}


static int is_plain_plane(const struct ta_scene_settings *st)
{
    return st->camera.kind == TA_CAMERA_PLANE && st->camera.projection == TA_PROJ_ORTHOGRAPHIC &&
           !st->camera.lit;
}

/* The bench's own row renderer, with the reference renderer's camera and
 * lighting, for the methods the library has no renderer for. */
enum rmode {
    RM_DOUBLE, /* ta_eval over the row (checks the camera against the library) */
    RM_N1,     /* ta_eval with n = 1 per pixel */
    RM_FLOAT,  /* ta_evalf over the row, shading in float */
    RM_VALUE,  /* ta_eval's value output only: writes value, N.L and the hit mask */
};

struct rbuf {
    int w;
    double *x, *y, *z, *r, *g, *b, *v, *ndl;
    float *xf, *yf, *zf, *rf, *gf, *bf;
    unsigned char *hit;
};

static void rbuf_init(struct rbuf *B, int w)
{
    B->w = w;
    B->x = xmalloc((size_t)w * 8 * sizeof(double));
    B->y = B->x + w;
    B->z = B->y + w;
    B->r = B->z + w;
    B->g = B->r + w;
    B->b = B->g + w;
    B->v = B->b + w;
    B->ndl = B->v + w;
    B->xf = xmalloc((size_t)w * 6 * sizeof(float));
    B->yf = B->xf + w;
    B->zf = B->yf + w;
    B->rf = B->zf + w;
    B->gf = B->rf + w;
    B->bf = B->gf + w;
    B->hit = xmalloc((size_t)w);
}

static void rbuf_free(struct rbuf *B)
{
    free(B->x);
    free(B->xf);
    free(B->hit);
}

static void unit_light(const struct ta_scene_settings *st, double light[3])
{
    const struct ta_camera *c = &st->camera;
    double ll = sqrt(c->light[0] * c->light[0] + c->light[1] * c->light[1] +
                     c->light[2] * c->light[2]);
    for (int k = 0; k < 3; k++)
        light[k] = c->lit && ll > 0 ? c->light[k] / ll : 0;
}

/* Renders row j. For RM_VALUE, `out` receives w values (0 where the ray
 * misses), `ndl` the lighting term and `hit` the mask; otherwise `out` gets
 * 3 w interleaved RGB doubles. */
static int my_render_row(enum rmode mode, const ta_prog *p, double t,
                         const struct ta_scene_settings *st, int j, struct rbuf *B, double *out,
                         double *ndl_out, unsigned char *hit_out)
{
    const struct ta_camera *c = &st->camera;
    const int w = st->width;
    double light[3];
    size_t n = 0, m;
    int i, k, ret = 0;
    unit_light(st, light);
    for (i = 0; i < w; i++) {
        double hit[3] = { 0, 0, 0 }, nrm[3] = { 0, 0, 0 };
        B->hit[i] = (unsigned char)ta_camera_ray(st, i, j, hit, nrm);
        if (!B->hit[i])
            continue;
        B->x[n] = hit[0];
        B->y[n] = hit[1];
        B->z[n] = hit[2];
        B->ndl[n] = nrm[0] * light[0] + nrm[1] * light[1] + nrm[2] * light[2];
        n++;
    }
    switch (mode) {
    case RM_DOUBLE:
        ret = ta_eval(p, t, n, B->x, B->y, B->z, B->r, B->g, B->b, NULL);
        break;
    case RM_N1:
        for (m = 0; m < n && ret == 0; m++)
            ret = ta_eval(p, t, 1, B->x + m, B->y + m, B->z + m, B->r + m, B->g + m, B->b + m,
                          NULL);
        break;
    case RM_FLOAT:
        for (m = 0; m < n; m++) {
            B->xf[m] = (float)B->x[m];
            B->yf[m] = (float)B->y[m];
            B->zf[m] = (float)B->z[m];
        }
        ret = ta_evalf(p, (float)t, n, B->xf, B->yf, B->zf, B->rf, B->gf, B->bf, NULL);
        break;
    case RM_VALUE:
        ret = ta_eval(p, t, n, B->x, B->y, B->z, NULL, NULL, NULL, B->v);
        for (i = 0, m = 0; i < w; i++) {
            hit_out[i] = B->hit[i];
            if (!B->hit[i]) {
                out[i] = 0;
                ndl_out[i] = 0;
                continue;
            }
            out[i] = B->v[m];
            ndl_out[i] = B->ndl[m];
            m++;
        }
        return ret;
    }
    for (i = 0, m = 0; i < w; i++) {
        if (!B->hit[i]) {
            for (k = 0; k < 3; k++)
                out[3 * i + k] = c->background[k];
            continue;
        }
        if (mode == RM_FLOAT) {
            float col[3] = { B->rf[m], B->gf[m], B->bf[m] };
            float amb = (float)c->ambient, ndl = (float)B->ndl[m];
            for (k = 0; k < 3; k++) {
                if (c->lit)
                    col[k] *= amb + (1 - amb) * (ndl > 0 ? ndl : 0);
                out[3 * i + k] = (double)col[k];
            }
        } else {
            double col[3] = { B->r[m], B->g[m], B->b[m] };
            for (k = 0; k < 3; k++) {
                if (c->lit) {
                    double ndl = B->ndl[m] > 0 ? B->ndl[m] : 0;
                    col[k] *= c->ambient + (1 - c->ambient) * ndl;
                }
                out[3 * i + k] = col[k];
            }
        }
        m++;
    }
    return ret;
}

/* A whole frame through the float path: the library's float row renderer
 * for plain plane views, the bench's row renderer otherwise. */
static int render_float(const ta_prog *p, double t, const struct ta_scene_settings *st,
                        struct rbuf *B, float *fbuf, double *out)
{
    size_t np = (size_t)st->width * st->height;
    if (is_plain_plane(st)) {
        int r = ta_render_rowsf(p, t, &st->view, st->width, st->height, 0, st->height, fbuf);
        for (size_t i = 0; i < 3 * np; i++)
            out[i] = (double)fbuf[i];
        return r;
    }
    for (int j = 0; j < st->height; j++) {
        int r = my_render_row(RM_FLOAT, p, t, st, j, B, out + (size_t)j * 3 * st->width, NULL,
                              NULL);
        if (r < 0)
            return r;
    }
    return 0;
}

/* Multi-threaded frame rendering: rows in chunks of 8, dealt out in turn.
 * Each thread's CPU time is recorded: the largest is the critical path, the
 * frame's time on otherwise idle cores. */
#define MAX_THREADS 16

struct tjob {
    const ta_prog *p;
    double t;
    const struct ta_scene_settings *st;
    double *rgb;
    int failed;
    double cpu[MAX_THREADS];
    pthread_mutex_t mu;
};

struct targ {
    struct tjob *J;
    int idx, n;
};

#define ROW_CHUNK 8

static void *tworker(void *arg)
{
    struct targ *A = arg;
    struct tjob *J = A->J;
    const int h = J->st->height;
    double c0 = cpu_s();
    /* A fixed share: chunks idx, idx + n, ... (interleaved, so that sphere
     * views split evenly), so that each thread's CPU time does not depend
     * on how the system schedules the threads. */
    for (int r0 = A->idx * ROW_CHUNK; r0 < h; r0 += A->n * ROW_CHUNK) {
        int r1 = r0 + ROW_CHUNK < h ? r0 + ROW_CHUNK : h;
        if (ta_render_scene_rows(J->p, J->t, J->st, r0, r1,
                                 J->rgb + (size_t)r0 * 3 * J->st->width) < 0) {
            pthread_mutex_lock(&J->mu);
            J->failed = 1;
            pthread_mutex_unlock(&J->mu);
        }
    }
    J->cpu[A->idx] = cpu_s() - c0;
    return NULL;
}

/* Renders a frame with `nthreads` threads (the caller's included); returns
 * 0 or -1, and the largest per-thread CPU time in *cpu_max (may be NULL). */
static int render_threads(const ta_prog *p, double t, const struct ta_scene_settings *st,
                          double *rgb, int nthreads, double *cpu_max)
{
    struct tjob J;
    struct targ args[MAX_THREADS];
    pthread_t th[MAX_THREADS];
    int started[MAX_THREADS], i;
    if (nthreads > MAX_THREADS)
        nthreads = MAX_THREADS;
    if (nthreads <= 1) {
        double c0 = cpu_s();
        int r = ta_render_scene_rows(p, t, st, 0, st->height, rgb);
        if (cpu_max)
            *cpu_max = cpu_s() - c0;
        return r;
    }
    memset(&J, 0, sizeof(J));
    J.p = p;
    J.t = t;
    J.st = st;
    J.rgb = rgb;
    pthread_mutex_init(&J.mu, NULL);
    for (i = 0; i < nthreads; i++) {
        args[i].J = &J;
        args[i].idx = i;
        args[i].n = nthreads;
        started[i] = 0;
    }
    for (i = 1; i < nthreads; i++)
        started[i] = pthread_create(&th[i], NULL, tworker, &args[i]) == 0;
    tworker(&args[0]);
    for (i = 1; i < nthreads; i++) {
        if (started[i])
            pthread_join(th[i], NULL);
        else
            tworker(&args[i]); /* no thread: its share in this one */
    }
    pthread_mutex_destroy(&J.mu);
    if (cpu_max) {
        *cpu_max = 0;
        for (i = 0; i < nthreads; i++)
            if (J.cpu[i] > *cpu_max)
                *cpu_max = J.cpu[i];
    }
    return J.failed ? -1 : 0;
}

/* The colour-map lookup: `n` entries sampled at k/(n-1), linear in between. */
static void lut_build(const struct cmap *cm, int n, double (*lut)[3])
{
    for (int k = 0; k < n; k++)
        if (ta_spline_eval_color(cm->basis, (double)k / (n - 1), cm->nknots,
                                 (const double (*)[3])cm->knots, lut[k]) < 0)
            lut[k][0] = lut[k][1] = lut[k][2] = NAN;
}

static void lut_apply(const struct ta_scene_settings *st, const double (*lut)[3], int n,
                      size_t np, const double *val, const double *ndl, const unsigned char *hit,
                      double *out)
{
    const struct ta_camera *c = &st->camera;
    const double top = (double)(n - 1);
    for (size_t i = 0; i < np; i++) {
        double u = val[i], f, s = 1;
        int k, q;
        if (!hit[i]) {
            for (q = 0; q < 3; q++)
                out[3 * i + q] = c->background[q];
            continue;
        }
        if (!(u > 0))
            u = 0;
        if (u > 1)
            u = 1;
        u *= top;
        k = (int)u;
        if (k > n - 2)
            k = n - 2;
        f = u - k;
        if (c->lit)
            s = c->ambient + (1 - c->ambient) * (ndl[i] > 0 ? ndl[i] : 0);
        for (q = 0; q < 3; q++)
            out[3 * i + q] = (lut[k][q] + f * (lut[k + 1][q] - lut[k][q])) * s;
    }
}

/* ------------------------------------------------------------------------
 * Study 3: the main study (512x512, 8 frames)
 * ------------------------------------------------------------------------ */

static const int lut_sizes[] = { 16, 64, 256, 1024 };
#define NLUT 4

/* Target 2 and 3 bookkeeping, per scene. */
struct scene_res {
    double ref_cpu, stat_cpu, calls_anim, calls_static;
    double wall1, wall2, cpu2;
    int has_static;
    char stat_note[128];
};
static struct scene_res scene_res[NSCENES];

enum mm {
    MM_REF,
    MM_FLOAT,
    MM_N1,
    MM_VALUE,   /* the value-only program (part of every LUT method) */
    MM_LUT0,    /* .. MM_LUT0 + NLUT - 1 */
    MM_LINEAR = MM_LUT0 + NLUT,
    MM_FOOT,
    MM_STATIC,
    MM_WALL1,
    MM_WALL2,
    MM_CPU2,    /* 2 threads: the larger thread CPU time (critical path) */
    MM_COUNT
};

/* Renders a frame of p into img with one thread, keeps the CPU time in
 * *best when lower, and adds the error against ref to e (when not NULL). */
static int timed_scene(const ta_prog *p, double t, const struct ta_scene_settings *st,
                       double *img, const double *ref, double *best, struct err_acc *e)
{
    double t0 = cpu_s();
    if (ta_render_scene_rows(p, t, st, 0, st->height, img) < 0)
        return -1;
    t0 = cpu_s() - t0;
    if (t0 < *best)
        *best = t0;
    if (e)
        err_add(e, img, ref, 3 * (size_t)st->width * st->height);
    return 0;
}

static int study_main(int quick, int si)
{
    const char *name = scene_names[si];
    const int W = quick ? 64 : 512, H = W, F = quick ? 2 : 8, reps = quick ? 1 : 3;
    const size_t np = (size_t)W * H;
    struct ta_scene_settings st;
    ta_scene *s = NULL, *sv = NULL, *ss = NULL, *sl = NULL;
    ta_prog *full = NULL, *pval = NULL, *pstat = NULL, *plin = NULL, *pfoot = NULL;
    struct rbuf B;
    double *ref, *img, *val, *ndl;
    float *fbuf;
    unsigned char *hit;
    double tbest[MM_COUNT];
    double tsum[MM_COUNT];
    struct err_acc e[MM_COUNT];
    double (*lut)[3] = xmalloc(1024 * sizeof(*lut));
    int linear_differs = 1, lut_ok = 1, ret = -1, f, r, k;
    double n1_rows = 0;
    char *text;

    memset(tsum, 0, sizeof(tsum));
    memset(e, 0, sizeof(e));
    if (load_preset(&s, name, W, H, F, &st) < 0)
        return -1;
    /* The value-only scene: the preset without its colour map. */
    {
        static const char *const k_color[] = { "color" };
        text = strip_sections(ta_preset_text(name), k_color, 1);
        if (load_text(&sv, text, name, &st) < 0) {
            free(text);
            goto done;
        }
        free(text);
    }
    /* The static scene: base terms and colour map only, unbound. */
    {
        static const char *const k_anim[] = { "motions", "shapes" };
        text = strip_sections(ta_preset_text(name), k_anim, 2);
        if (load_text(&ss, text, name, &st) < 0) {
            free(text);
            goto done;
        }
        free(text);
        unbind_all(ss);
    }
    /* The linear palette: the same colour map with interp = linear. */
    if (load_preset(&sl, name, W, H, F, NULL) < 0)
        goto done;
    {
        ta_effect *c = ta_scene_get(sl, TA_EFFECT_COLOR, 0);
        double interp = -1;
        if (!c || ta_effect_get_float(c, "interp", &interp) < 0) {
            linear_differs = 0;
            note("%s: the colour map has no interp parameter: no linear-palette row", name);
        } else if (interp != 0) {
            linear_differs = 0;
        } else if (ta_effect_set_enum(c, "interp", "linear", NULL) < 0) {
            linear_differs = 0;
        }
    }
    full = make_prog(s, TA_DETAIL_FULL, name);
    pval = make_prog(sv, TA_DETAIL_FULL, name);
    pstat = make_prog(ss, TA_DETAIL_FULL, name);
    plin = make_prog(sl, TA_DETAIL_FULL, name);
    pfoot = make_prog(s, TA_DETAIL_FOOTPRINT, name);
    if (!full || !pval || !pstat || !plin || !pfoot)
        goto done;

    rbuf_init(&B, W);
    ref = xmalloc(np * 3 * sizeof(double));
    img = xmalloc(np * 3 * sizeof(double));
    val = xmalloc(np * sizeof(double));
    ndl = xmalloc(np * sizeof(double));
    hit = xmalloc(np);
    fbuf = xmalloc(np * 3 * sizeof(float));

    /* Sanity (untimed): the bench's camera equals the library's, and the
     * value-only program's value equals the full program's. */
    {
        double t0 = ta_scene_frame_time(s, F / 2);
        double *row = xmalloc((size_t)W * 3 * sizeof(double));
        double *v2 = xmalloc((size_t)W * sizeof(double)), *n2 = xmalloc((size_t)W * sizeof(double));
        unsigned char *h2 = xmalloc((size_t)W);
        int bad_cam = 0, bad_val = 0;
        for (int j = 0; j < H; j += H / 8 > 0 ? H / 8 : 1) {
            ta_render_scene_rows(full, t0, &st, j, j + 1, ref);
            my_render_row(RM_DOUBLE, full, t0, &st, j, &B, row, NULL, NULL);
            for (int i = 0; i < 3 * W; i++)
                bad_cam |= row[i] != ref[i];
            my_render_row(RM_VALUE, full, t0, &st, j, &B, val, ndl, hit);
            my_render_row(RM_VALUE, pval, t0, &st, j, &B, v2, n2, h2);
            for (int i = 0; i < W; i++)
                bad_val |= v2[i] != val[i];
        }
        if (bad_cam)
            note("%s: the bench's camera differs from ta_render_scene_rows", name);
        if (bad_val)
            note("%s: the value-only program's value differs from the full program's", name);
        free(row);
        free(v2);
        free(n2);
        free(h2);
    }

    scene_res[si].calls_anim = prog_noise_calls(full, 0.5);
    scene_res[si].calls_static = prog_noise_calls(pstat, 0.5);
    scene_res[si].has_static = 1;
    if (ta_prog_uses_time(pstat))
        snprintf(scene_res[si].stat_note, sizeof(scene_res[si].stat_note),
                 "the colour map itself changes over time (kept)");

    for (f = 0; f < F; f++) {
        double t = ta_scene_frame_time(s, f), t0, dt;
        struct cmap cm;
        cm.ok = 0;
        {
            ta_prog *fold = NULL;
            struct irprog ir;
            if (ta_prog_fold(&fold, full, t, NULL) == 0 && ir_parse(fold, &ir) == 0) {
                ir_colour_map(&ir, &cm);
                ir_free(&ir);
            }
            ta_prog_destroy(&fold);
        }
        if (!cm.ok)
            lut_ok = 0;
        for (k = 0; k < MM_COUNT; k++)
            tbest[k] = INFINITY;
        for (r = 0; r < reps; r++) {
            const int first = r == 0;
            /* Reference: double, batched, one thread. */
            t0 = cpu_s();
            dt = wall_s();
            if (ta_render_scene_rows(full, t, &st, 0, H, ref) < 0)
                goto done_bufs;
            dt = wall_s() - dt;
            t0 = cpu_s() - t0;
            if (t0 < tbest[MM_REF])
                tbest[MM_REF] = t0;
            if (dt < tbest[MM_WALL1])
                tbest[MM_WALL1] = dt;
            /* Float. */
            t0 = cpu_s();
            if (render_float(full, t, &st, &B, fbuf, img) < 0)
                goto done_bufs;
            t0 = cpu_s() - t0;
            if (t0 < tbest[MM_FLOAT])
                tbest[MM_FLOAT] = t0;
            if (first)
                err_add(&e[MM_FLOAT], img, ref, 3 * np);
            /* One point per call, every 8th row. */
            {
                int nr = 0;
                t0 = cpu_s();
                for (int j = 0; j < H; j += 8, nr++)
                    if (my_render_row(RM_N1, full, t, &st, j, &B, img + (size_t)j * 3 * W, NULL,
                                      NULL) < 0)
                        goto done_bufs;
                t0 = (cpu_s() - t0) * (double)H / nr;
                if (t0 < tbest[MM_N1])
                    tbest[MM_N1] = t0;
                if (first)
                    for (int j = 0; j < H; j += 8)
                        err_add(&e[MM_N1], img + (size_t)j * 3 * W, ref + (size_t)j * 3 * W,
                                3 * (size_t)W);
                if (f == 0 && r == 0)
                    n1_rows = nr;
            }
            /* Value-only program, then each lookup. */
            t0 = cpu_s();
            for (int j = 0; j < H; j++)
                if (my_render_row(RM_VALUE, pval, t, &st, j, &B, val + (size_t)j * W,
                                  ndl + (size_t)j * W, hit + (size_t)j * W) < 0)
                    goto done_bufs;
            t0 = cpu_s() - t0;
            if (t0 < tbest[MM_VALUE])
                tbest[MM_VALUE] = t0;
            if (cm.ok) {
                for (k = 0; k < NLUT; k++) {
                    t0 = cpu_s();
                    lut_build(&cm, lut_sizes[k], lut);
                    lut_apply(&st, (const double (*)[3])lut, lut_sizes[k], np, val, ndl, hit, img);
                    t0 = cpu_s() - t0;
                    if (t0 < tbest[MM_LUT0 + k])
                        tbest[MM_LUT0 + k] = t0;
                    if (first)
                        err_add(&e[MM_LUT0 + k], img, ref, 3 * np);
                }
            }
            /* Linear palette, footprint octave cut at this size, static
             * scene. */
            if (linear_differs && timed_scene(plin, t, &st, img, ref, &tbest[MM_LINEAR],
                                              first ? &e[MM_LINEAR] : NULL) < 0)
                goto done_bufs;
            if (timed_scene(pfoot, t, &st, img, ref, &tbest[MM_FOOT],
                            first ? &e[MM_FOOT] : NULL) < 0 ||
                timed_scene(pstat, t, &st, img, ref, &tbest[MM_STATIC],
                            first ? &e[MM_STATIC] : NULL) < 0)
                goto done_bufs;
            /* Two threads (wall time). */
            dt = wall_s();
            if (render_threads(full, t, &st, img, 2, &t0) < 0)
                goto done_bufs;
            dt = wall_s() - dt;
            if (dt < tbest[MM_WALL2])
                tbest[MM_WALL2] = dt;
            if (t0 < tbest[MM_CPU2])
                tbest[MM_CPU2] = t0;
            if (first)
                err_add(&e[MM_WALL2], img, ref, 3 * np);
        }
        for (k = 0; k < MM_COUNT; k++)
            tsum[k] += tbest[k];
    }

    {
        char errvs[40];
        const double ref_spf = tsum[MM_REF] / F;
        snprintf(errvs, sizeof(errvs), "c-double");
        struct {
            const char *method;
            int mm, has_err, ok;
            double spf;
            enum panel panel;
            const char *note;
        } out[] = {
            { "c-double", MM_REF, 1, 1, tsum[MM_REF] / F, PANEL_IMPL,
              "reference: ta_render_scene_rows, double, batched, 1 thread" },
            { "c-float", MM_FLOAT, 1, 1, tsum[MM_FLOAT] / F, PANEL_IMPL,
              is_plain_plane(&st) ? "ta_render_rowsf" : "ta_evalf rows, bench camera" },
            { "c-double-n1", MM_N1, 1, 1, tsum[MM_N1] / F, PANEL_IMPL,
              "ta_eval with n = 1 per pixel; every 8th row, time scaled to the frame" },
            { "lut-16", MM_LUT0, 1, lut_ok, (tsum[MM_VALUE] + tsum[MM_LUT0]) / F, PANEL_IMPL,
              "value-only program + 16-entry lookup (linear between entries)" },
            { "lut-64", MM_LUT0 + 1, 1, lut_ok, (tsum[MM_VALUE] + tsum[MM_LUT0 + 1]) / F,
              PANEL_IMPL, "value-only program + 64-entry lookup" },
            { "lut-256", MM_LUT0 + 2, 1, lut_ok, (tsum[MM_VALUE] + tsum[MM_LUT0 + 2]) / F,
              PANEL_IMPL, "value-only program + 256-entry lookup" },
            { "lut-1024", MM_LUT0 + 3, 1, lut_ok, (tsum[MM_VALUE] + tsum[MM_LUT0 + 3]) / F,
              PANEL_IMPL, "value-only program + 1024-entry lookup" },
            { "palette-linear", MM_LINEAR, 1, linear_differs, tsum[MM_LINEAR] / F, PANEL_IMPL,
              "the colour map with interp: linear" },
            { "footprint", MM_FOOT, 1, 1, tsum[MM_FOOT] / F, PANEL_NONE,
              "TA_DETAIL_FOOTPRINT at this size (error = removed detail)" },
            { "static", MM_STATIC, 1, 1, tsum[MM_STATIC] / F, PANEL_NONE,
              "no motions, shapes or bindings (animation overhead baseline)" },
            { "threads-1", MM_WALL1, 0, 1, tsum[MM_WALL1] / F, PANEL_NONE,
              "reference renderer, wall time, 1 thread" },
            { "threads-2", MM_WALL2, 1, 1, tsum[MM_WALL2] / F, PANEL_NONE,
              "reference renderer, wall time, 2 threads (8-row chunks dealt in turn)" },
            { "threads-2-cpu", MM_CPU2, 0, 1, tsum[MM_CPU2] / F, PANEL_NONE,
              "2 threads: the larger thread CPU time (frame time on idle cores); ratio vs "
              "c-double" },
        };
        for (size_t q = 0; q < sizeof(out) / sizeof(out[0]); q++) {
            struct row *rw;
            if (!out[q].ok) {
                if (out[q].mm == MM_LINEAR)
                    note("%s: palette-linear skipped: the colour map is already linear", name);
                else if (out[q].mm == MM_LUT0)
                    note("%s: lookup rows skipped: the colour map is not one spline of constant "
                         "knots",
                         name);
                continue;
            }
            rw = row_new("main", out[q].method, name);
            rw->spf = out[q].spf;
            rw->nsps = out[q].spf / (double)np * 1e9;
            rw->ratio = out[q].mm == MM_WALL1 || out[q].mm == MM_WALL2
                            ? out[q].spf / (tsum[MM_WALL1] / F)
                            : out[q].spf / ref_spf;
            rw->has_err = out[q].has_err;
            if (out[q].mm != MM_REF)
                rw->e = e[out[q].mm];
            else
                rw->e.n = 3.0 * (double)np * F;
            rw->w = W;
            rw->h = H;
            rw->frames = F;
            snprintf(rw->errvs, sizeof(rw->errvs), "%s", errvs);
            snprintf(rw->note, sizeof(rw->note), "%s", out[q].note);
            if (out[q].mm == MM_STATIC && scene_res[si].stat_note[0])
                snprintf(rw->note + strlen(rw->note), sizeof(rw->note) - strlen(rw->note),
                         "; %s", scene_res[si].stat_note);
            rw->panel = out[q].panel;
        }
        scene_res[si].ref_cpu = tsum[MM_REF] / F;
        scene_res[si].stat_cpu = tsum[MM_STATIC] / F;
        scene_res[si].wall1 = tsum[MM_WALL1] / F;
        scene_res[si].wall2 = tsum[MM_WALL2] / F;
        scene_res[si].cpu2 = tsum[MM_CPU2] / F;
        printf("   %-10s ref %7.1f ms/frame (%5.0f ns/px), float %.2fx, n=1 %.2fx (%g rows), "
               "lut-256 %.2fx, static %.2fx, 2 threads %.2fx\n",
               name, ref_spf * 1e3, ref_spf / (double)np * 1e9, tsum[MM_FLOAT] / tsum[MM_REF],
               tsum[MM_N1] / tsum[MM_REF], n1_rows,
               (tsum[MM_VALUE] + tsum[MM_LUT0 + 2]) / tsum[MM_REF],
               tsum[MM_REF] / tsum[MM_STATIC], tsum[MM_WALL1] / tsum[MM_WALL2]);
        fflush(stdout);
    }
    ret = 0;
done_bufs:
    rbuf_free(&B);
    free(ref);
    free(img);
    free(val);
    free(ndl);
    free(hit);
    free(fbuf);
done:
    free(lut);
    ta_prog_destroy(&full);
    ta_prog_destroy(&pval);
    ta_prog_destroy(&pstat);
    ta_prog_destroy(&plin);
    ta_prog_destroy(&pfoot);
    ta_scene_destroy(&s);
    ta_scene_destroy(&sv);
    ta_scene_destroy(&ss);
    ta_scene_destroy(&sl);
    return ret;
}

/* ------------------------------------------------------------------------
 * Study 4: octave count and the footprint cut against a supersampled
 * reference
 * ------------------------------------------------------------------------ */

#define MAX_OCT_SWEEP 10

static int study_octaves(int quick, int si)
{
    const char *name = scene_names[si];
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
    if (load_preset(&s, name, W, H, F, &st) < 0)
        return -1;
    base = ta_scene_get(s, TA_EFFECT_BASE, 0);
    if (!base || ta_effect_get_float(base, "octaves", &own_oct) < 0) {
        note("%s: the base term has no octaves parameter: octave sweep skipped", name);
        ta_scene_destroy(&s);
        return 0;
    }
    for (int k = 1; k <= MAX_OCT_SWEEP; k++) {
        if (ta_effect_set_float(base, "octaves", k, NULL) < 0) {
            note("%s: octaves = %d rejected", name, k);
            continue;
        }
        snprintf(mname[nv], sizeof(mname[0]), "octaves-%02d", k);
        if (!(pv[nv++] = make_prog(s, TA_DETAIL_FULL, name)))
            goto done;
    }
    ta_effect_set_float(base, "octaves", own_oct, NULL);
    snprintf(mname[nv], sizeof(mname[0]), "full");
    if (!(pv[nv++] = make_prog(s, TA_DETAIL_FULL, name)))
        goto done;
    snprintf(mname[nv], sizeof(mname[0]), "footprint");
    if (!(pv[nv++] = make_prog(s, TA_DETAIL_FOOTPRINT, name)))
        goto done;

    stss = st;
    stss.width = W * SS;
    stss.height = H * SS;
    ref = xmalloc(np * 3 * F * sizeof(double));
    big = xmalloc((size_t)stss.width * stss.height * 3 * sizeof(double));
    img = xmalloc(np * 3 * sizeof(double));

    /* The reference: the full program at SS x SS samples per pixel (pixel
     * centres of a W*SS image), box-filtered; two threads, untimed study. */
    for (f = 0; f < F; f++) {
        double t = ta_scene_frame_time(s, f), t0 = wall_s();
        double *rf = ref + (size_t)f * np * 3;
        if (render_threads(pv[nv - 2], t, &stss, big, 2, NULL) < 0)
            goto done;
        t_ss += wall_s() - t0;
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
                double t0 = cpu_s();
                if (ta_render_scene_rows(pv[v], t, &st, 0, H, img) < 0)
                    goto done;
                t0 = cpu_s() - t0;
                if (t0 < best[v])
                    best[v] = t0;
                if (r == 0)
                    err_add(&e[v], img, ref + (size_t)f * np * 3, np * 3);
            }
        }
        for (v = 0; v < nv; v++)
            tsum[v] += best[v];
    }

    {
        char errvs[40];
        snprintf(errvs, sizeof(errvs), "supersampled-%dx%d", SS, SS);
        for (v = 0; v < nv; v++) {
            struct row *rw = row_new("octaves", mname[v], name);
            rw->spf = tsum[v] / F;
            rw->nsps = rw->spf / (double)np * 1e9;
            rw->ratio = tsum[v] / tsum[nv - 2];
            rw->has_err = 1;
            rw->e = e[v];
            rw->w = W;
            rw->h = H;
            rw->frames = F;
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
            struct row *rw = row_new("octaves", errvs, name);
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
               name, own_oct, tsum[nv - 2] / F * 1e3, err_rms(&e[nv - 2]),
               tsum[nv - 1] / tsum[nv - 2], err_rms(&e[nv - 1]));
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

/* ------------------------------------------------------------------------
 * Study 5: POV-Ray exact against native mode
 * ------------------------------------------------------------------------ */

struct pov_res {
    int ok;
    double ns_exact, ns_native, ns_const, ns_spline;
    double spline_max; /* POV-Ray's splines against the polynomial, max |diff| */
};
static struct pov_res pov_res[NSCENES];

struct povenv {
    char dir[512];
    int ready;
};

static int write_file(const char *path, const char *text, size_t len)
{
    FILE *f = fopen(path, "wb");
    int bad;
    if (!f)
        return -1;
    bad = fwrite(text, 1, len, f) != len;
    if (fclose(f) != 0)
        bad = 1;
    return bad ? -1 : 0;
}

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
        snprintf(path, sizeof(path), "%s/%s", P->dir, files[i]);
        unlink(path);
    }
    for (size_t i = 0; i < sizeof(dirs) / sizeof(dirs[0]); i++) {
        snprintf(path, sizeof(path), "%s/%s", P->dir, dirs[i]);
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

/* Runs argv[0] (from PATH) in dir with HOME = dir (and POVINI = povini when
 * set), its stdout and stderr into logp, and waits for it. Returns 0 and
 * its wait status, or -1 with a message. A child that cannot open the log
 * or enter dir exits 126, one that cannot run argv[0] 127. */
static int run_logged(const char *dir, const char *logp, const char *povini,
                      const char *const argv[], int *status, char *err, size_t errsize)
{
    pid_t pid = fork();
    if (pid < 0) {
        snprintf(err, errsize, "fork: %s", strerror(errno));
        return -1;
    }
    if (pid == 0) {
        int fd = open(logp, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fd < 0)
            _exit(126);
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
        if (chdir(dir) != 0)
            _exit(126);
        setenv("HOME", dir, 1);
        if (povini)
            setenv("POVINI", povini, 1);
        /* execvp does not write to argv; its prototype predates const */
        execvp(argv[0], (char *const *)argv);
        _exit(127);
    }
    while (waitpid(pid, status, 0) < 0)
        if (errno != EINTR) {
            snprintf(err, errsize, "waitpid: %s", strerror(errno));
            return -1;
        }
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
    snprintf(scene, sizeof(scene), "%s/f.pov", P->dir);
    snprintf(img, sizeof(img), "%s/f.ppm", P->dir);
    snprintf(logp, sizeof(logp), "%s/f.log", P->dir);
    snprintf(ini, sizeof(ini), "%s/povray.ini", P->dir);
    snprintf(wopt, sizeof(wopt), "+W%d", w);
    snprintf(hopt, sizeof(hopt), "+H%d", h);
    snprintf(inopt, sizeof(inopt), "+I%s", scene);
    snprintf(outopt, sizeof(outopt), "+O%s", img);
    unlink(img);
    if (write_file(scene, text, strlen(text)) < 0) {
        snprintf(err, errsize, "cannot write the scene file");
        return -1;
    }
    {
        const char *const av[] = { "povray", inopt, outopt, wopt, hopt, "+FP16", "-D", "+WT1",
                                   "+L/usr/share/povray-3.7/include", "Antialias=Off",
                                   "File_Gamma=1.0", "Verbose=Off", NULL };
        if (run_logged(P->dir, logp, ini, av, &status, err, errsize) < 0)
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

static int study_pov(int quick, int si, struct povenv *P)
{
    const char *name = scene_names[si];
    const int W = quick ? 16 : 128, H = W, FR = quick ? 1 : 2, NF = 8, PR = quick ? 1 : 2;
    const int frames[2] = { 2, 5 };
    const size_t np = (size_t)W * H;
    struct ta_scene_settings st;
    ta_scene *s = NULL;
    ta_prog *full = NULL;
    double *ref = xmalloc(np * 3 * sizeof(double)), *img = xmalloc(np * 3 * sizeof(double));
    double *img0 = xmalloc(np * 3 * sizeof(double));
    double tr[3] = { 0, 0, 0 }, tconst = 0, tc = 0;
    struct err_acc e[3], esp;
    char err[512] = "";
    int ret = -1, m, fi;
    memset(e, 0, sizeof(e));
    memset(&esp, 0, sizeof(esp));
    if (load_preset(&s, name, W, H, NF, &st) < 0 || !(full = make_prog(s, TA_DETAIL_FULL, name)))
        goto done;
    for (fi = 0; fi < FR; fi++) {
        double t = ta_scene_frame_time(s, frames[fi]), t0;
        ta_prog *fold = NULL;
        t0 = cpu_s();
        if (ta_render_scene_rows(full, t, &st, 0, H, ref) < 0)
            goto done;
        tc += cpu_s() - t0;
        for (size_t q = 0; q < np * 3; q++)
            ref[q] = ref[q] < 0 ? 0 : ref[q] > 1 ? 1 : ref[q];
        if (ta_prog_fold(&fold, full, t, NULL) < 0)
            goto done;
        {
            /* exact, native, and exact with POV-Ray's own splines */
            struct ta_text text[3] = { { NULL, 0 }, { NULL, 0 }, { NULL, 0 } };
            double best[3] = { INFINITY, INFINITY, INFINITY }, trace;
            int bad = 0;
            for (m = 0; m < 3 && !bad; m++) {
                struct ta_emit_params ep;
                struct ta_error te;
                ta_emit_params_default(&ep);
                ep.backend = "pov";
                ep.mode = m == 1 ? TA_EMIT_NATIVE : TA_EMIT_EXACT;
                ep.part = "scene";
                ep.options = m == 2 ? "native-splines" : NULL;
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
                for (m = 0; m < 3 && !bad; m++) {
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
                        err_add(&e[m], img, ref, np * 3);
                        if (m == 0)
                            memcpy(img0, img, np * 3 * sizeof(double));
                        else if (m == 2)
                            err_add(&esp, img, img0, np * 3);
                    }
                }
            }
            /* Once per scene: the same scene with a constant pigment, for
             * the cost of everything but the texture. */
            if (!bad && fi == 0) {
                char *c = strstr(text[0].data, "pigment { ta_pigment }");
                tconst = -1;
                if (c) {
                    size_t pre = (size_t)(c - text[0].data);
                    const char *rep = "pigment { rgb 0.5 }";
                    const char *post = c + strlen("pigment { ta_pigment }");
                    char *t2 = xmalloc(strlen(text[0].data) + 32);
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
            for (m = 0; m < 3; m++)
                ta_text_free(&text[m]);
            if (bad) {
                ta_prog_destroy(&fold);
                goto fail;
            }
            for (m = 0; m < 3; m++)
                tr[m] += best[m];
        }
        ta_prog_destroy(&fold);
    }
    {
        static const char *const mn[3] = { "pov-exact", "pov-native", "pov-exact-splines" };
        const double cref = tc / FR;
        for (m = 0; m < 3; m++) {
            struct row *rw = row_new("pov", mn[m], name);
            rw->spf = tr[m] / FR;
            rw->nsps = rw->spf / (double)np * 1e9;
            rw->ratio = rw->spf / cref;
            rw->has_err = 1;
            rw->e = e[m];
            rw->w = W;
            rw->h = H;
            rw->frames = FR;
            rw->panel = PANEL_IMPL;
            snprintf(rw->errvs, sizeof(rw->errvs), "c-double (clamped)");
            snprintf(rw->note, sizeof(rw->note),
                     "POV-Ray Trace Time (CPU-seconds), 1 thread, frames 2 and 5 of 8; ratio vs "
                     "c-double at this size%s",
                     m == 2 ? "; catmull-rom/linear colour maps as POV-Ray's cubic_spline/"
                              "linear_spline instead of the expanded polynomial"
                            : "");
        }
        {
            struct row *rw = row_new("pov", "c-double", name);
            rw->spf = cref;
            rw->nsps = cref / (double)np * 1e9;
            rw->ratio = 1;
            rw->w = W;
            rw->h = H;
            rw->frames = FR;
            snprintf(rw->note, sizeof(rw->note), "C reference at the POV size (CPU time)");
        }
        if (tconst >= 0) {
            struct row *rw = row_new("pov", "pov-constant", name);
            rw->spf = tconst;
            rw->nsps = tconst / (double)np * 1e9;
            rw->ratio = tconst / cref;
            rw->w = W;
            rw->h = H;
            rw->frames = 1;
            snprintf(rw->note, sizeof(rw->note),
                     "the same scene with a constant pigment (everything but the texture)");
        }
        pov_res[si].ok = 1;
        pov_res[si].ns_exact = tr[0] / FR / (double)np * 1e9;
        pov_res[si].ns_native = tr[1] / FR / (double)np * 1e9;
        pov_res[si].ns_const = tconst >= 0 ? tconst / (double)np * 1e9 : -1;
        pov_res[si].ns_spline = tr[2] / FR / (double)np * 1e9;
        pov_res[si].spline_max = esp.max;
        printf("   %-10s exact %8.0f ns/px, native %6.0f ns/px, constant %5.0f ns/px: "
               "exact/native %.1fx; error vs C: exact %.2g, native %.2g (max)\n",
               name, pov_res[si].ns_exact, pov_res[si].ns_native, pov_res[si].ns_const,
               tr[0] / tr[1], e[0].max, e[1].max);
        printf("   %-10s POV-Ray's splines %8.0f ns/px: %.2fx the polynomial; image difference "
               "%.2g (max), error vs C %.2g\n",
               name, pov_res[si].ns_spline, tr[2] / tr[0], esp.max, e[2].max);
        fflush(stdout);
    }
    ret = 0;
    goto done;
fail:
    note("%s: POV-Ray study failed: %s", name, err);
    ret = -1;
done:
    free(ref);
    free(img);
    free(img0);
    ta_prog_destroy(&full);
    ta_scene_destroy(&s);
    return ret;
}

/* ------------------------------------------------------------------------
 * Study 6: RenderMan SL exact against native mode (Aqsis)
 * ------------------------------------------------------------------------ */

struct rsl_res {
    int ok;
    double ns_exact, ns_native, ns_const;
};
static struct rsl_res rsl_res[NSCENES];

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

static void rsl_cleanup(struct rslenv *E)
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
        note("RSL: cannot remove %s: %s", E->dir, strerror(errno));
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
        if (run_logged(E->dir, logp, NULL, av, &status, err, errsize) < 0)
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
    if (write_file(src, text, strlen(text)) < 0) {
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
    double *img = xmalloc(np * 3 * sizeof(double));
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
            err_add(e, img, ref + (size_t)f * np * 3, np * 3);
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

static int study_rsl(int quick, int si, struct rslenv *E)
{
    static const char *const mn[RSL_NSHADERS] = { "rsl-exact", "rsl-native", "rsl-constant" };
    const char *name = scene_names[si];
    /* Every frame of the preset's 8 (the RIB renders frames 0..N-1 at the
     * preset's frame times); quick: 1 frame at ntime 0. */
    const int W = quick ? 16 : 128, H = W, NF = quick ? 1 : RSL_MAX_FRAMES, PR = quick ? 1 : 2;
    const size_t np = (size_t)W * H;
    struct ta_scene_settings st;
    ta_scene *s = NULL;
    ta_prog *full = NULL;
    double *ref = xmalloc(np * 3 * NF * sizeof(double));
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
    if (load_preset(&s, name, W, H, NF, &st) < 0 || !(full = make_prog(s, TA_DETAIL_FULL, name))) {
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
            double t0 = cpu_s();
            if (ta_render_scene_rows(full, t, &st, 0, H, ref + (size_t)f * np * 3) < 0) {
                snprintf(err, sizeof(err), "ta_render_scene_rows failed");
                goto fail;
            }
            t0 = cpu_s() - t0;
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
        if (write_file(path, rib.data, rib.len) < 0) {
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
            note("%s: %s failed: %s", name, mn[m], merr[m]);
    if (!ok[0] && !ok[1] && !ok[2])
        goto done;
    {
        const double cref = tc / NF;
        for (m = 0; m < RSL_NSHADERS; m++) {
            struct row *rw;
            if (!ok[m])
                continue;
            rw = row_new("rsl", mn[m], name);
            rw->spf = best[m] / NF;
            rw->nsps = rw->spf / (double)np * 1e9;
            rw->ratio = rw->spf / cref;
            rw->w = W;
            rw->h = H;
            rw->frames = NF;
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
            struct row *rw = row_new("rsl", "c-double", name);
            rw->spf = cref;
            rw->nsps = cref / (double)np * 1e9;
            rw->ratio = 1;
            rw->w = W;
            rw->h = H;
            rw->frames = NF;
            snprintf(rw->note, sizeof(rw->note),
                     "C reference of the scene's view at the RSL size (ta_render_scene_rows, "
                     "CPU time)");
        }
        for (m = 0; m < RSL_NSHADERS; m++)
            best[m] = ok[m] ? best[m] / NF / (double)np * 1e9 : -1;
        rsl_res[si].ok = ok[0] && ok[1];
        rsl_res[si].ns_exact = best[0];
        rsl_res[si].ns_native = best[1];
        rsl_res[si].ns_const = best[2];
        printf("   %-10s exact %8.0f ns/px, native %6.0f ns/px, constant %5.0f ns/px: "
               "exact/native %.1fx; error vs C: exact %.2g, native %.2g (max)%s\n",
               name, best[0], best[1], best[2], ok[0] && ok[1] ? best[0] / best[1] : -1.0,
               ok[0] ? e[0].max : -1.0, ok[1] ? e[1].max : -1.0, plane ? "" : " (sphere view)");
        fflush(stdout);
    }
    ret = ok[0] && ok[1] ? 0 : -1;
    goto done;
fail:
    note("%s: RSL study failed: %s", name, err);
    ret = -1;
done:
    ta_text_free(&sl[0]);
    ta_text_free(&sl[1]);
    free(ref);
    ta_prog_destroy(&full);
    ta_scene_destroy(&s);
    return ret;
}

static const char *verdict(int ok)
{
    return ok ? "holds" : "MISSED";
}

/* One renderer's exact/native per-pixel ratios for the targets: per scene
 * and the geometric mean, also beyond the constant pigment or shader
 * (target <= 0: none set, reported as measured). */
struct ratio_in {
    int ok;
    double ns_exact, ns_native, ns_const;
};

static void print_exact_native(const char *num, const char *renderer, const char *constant,
                               const struct ratio_in *r, int nscenes, double target)
{
    double lr = 0, lb = 0;
    int n = 0, nb = 0;
    char tg[48];
    if (target > 0)
        snprintf(tg, sizeof(tg), "<= %g", target);
    else
        snprintf(tg, sizeof(tg), "no target");
    for (int si = 0; si < nscenes; si++) {
        const struct ratio_in *p = &r[si];
        double rb = -1, q;
        if (!p->ok)
            continue;
        if (p->ns_const >= 0 && p->ns_native > p->ns_const)
            rb = (p->ns_exact - p->ns_const) / (p->ns_native - p->ns_const);
        q = p->ns_exact / p->ns_native;
        lr += log(q);
        n++;
        if (rb > 0) {
            lb += log(rb);
            nb++;
        }
        printf("   (%s) %-10s %s exact/native per pixel %.1fx (beyond a constant %s %.1fx) "
               "[%s]: %s\n",
               num, scene_names[si], renderer, q, constant, rb, tg,
               target > 0 ? verdict(q <= target) : "as measured");
    }
    if (n)
        printf("   (%s) overall (geometric mean) %.1fx (beyond constant %.1fx) [%s]: %s\n", num,
               exp(lr / n), nb ? exp(lb / nb) : -1.0, tg,
               target > 0 ? verdict(exp(lr / n) <= target) : "as measured");
    else
        printf("   (%s) %s: not measured\n", num, renderer);
}

/* The RSL line of the targets (no target is set: reported as measured). */
static void print_rsl_targets(int nscenes)
{
    struct ratio_in r[NSCENES];
    for (int si = 0; si < nscenes; si++) {
        r[si].ok = rsl_res[si].ok;
        r[si].ns_exact = rsl_res[si].ns_exact;
        r[si].ns_native = rsl_res[si].ns_native;
        r[si].ns_const = rsl_res[si].ns_const;
    }
    print_exact_native("5", "RSL", "shader", r, nscenes, 0);
}

/* ------------------------------------------------------------------------
 * Output: CSV, chart data, gnuplot
 * ------------------------------------------------------------------------ */

/* A CSV number: empty when there is none (negative or NaN). `prec` digits,
 * %g style, or %f style when `fixed`. */
static void fmt_num(char *buf, size_t n, double v, int prec, int fixed)
{
    if (v < 0 || v != v)
        buf[0] = 0;
    else if (isinf(v))
        snprintf(buf, n, "inf");
    else if (fixed)
        snprintf(buf, n, "%.*f", prec, v);
    else
        snprintf(buf, n, "%.*g", prec, v);
}

static double row_psnr(const struct row *r)
{
    double rms = err_rms(&r->e);
    return rms > 0 ? 20.0 * log10(1.0 / rms) : (double)INFINITY;
}

static FILE *open_tmp(const char *path, char **tmp)
{
    size_t len = strlen(path) + 32;
    FILE *f;
    *tmp = xmalloc(len);
    snprintf(*tmp, len, "%s.tmp%ld", path, (long)getpid());
    f = fopen(*tmp, "w");
    if (!f) {
        fprintf(stderr, PROG ": cannot write %s: %s\n", *tmp, strerror(errno));
        free(*tmp);
        *tmp = NULL;
    }
    return f;
}

static int close_tmp(FILE *f, char *tmp, const char *path)
{
    int bad = ferror(f);
    if (fclose(f) != 0)
        bad = 1;
    if (bad || rename(tmp, path) != 0) {
        fprintf(stderr, PROG ": cannot write %s: %s\n", path, strerror(errno));
        remove(tmp);
        free(tmp);
        return -1;
    }
    free(tmp);
    return 0;
}

static int write_csv(const char *path)
{
    char *tmp;
    FILE *f = open_tmp(path, &tmp);
    if (!f)
        return -1;
    fprintf(f, "method,scene,seconds_per_frame,ns_per_sample,max_error,rms_error,psnr,"
               "time_ratio,study,width,height,frames,error_vs,note\n");
    for (size_t i = 0; i < nrows; i++) {
        const struct row *r = &rows[i];
        char spf[32], ns[32], mx[32], rms[32], ps[32], ra[32];
        fmt_num(spf, sizeof(spf), r->spf, 6, 0);
        fmt_num(ns, sizeof(ns), r->nsps, 4, 0);
        fmt_num(ra, sizeof(ra), r->ratio, 4, 1);
        mx[0] = rms[0] = ps[0] = 0;
        if (r->has_err) {
            fmt_num(mx, sizeof(mx), r->e.max, 4, 0);
            fmt_num(rms, sizeof(rms), err_rms(&r->e), 4, 0);
            fmt_num(ps, sizeof(ps), row_psnr(r), 2, 1);
        }
        fprintf(f, "%s,%s,%s,%s,%s,%s,%s,%s,%s,%d,%d,%d,%s,\"%s\"\n", r->method, r->scene, spf,
                ns, mx, rms, ps, ra, r->study, r->w, r->h, r->frames, r->errvs, r->note);
    }
    return close_tmp(f, tmp, path);
}

/* One chart point: a method aggregated over the scenes it ran on. */
struct agg {
    char study[16], method[40];
    enum panel panel;
    double ratio;   /* geometric mean of the time ratios */
    double rms;     /* sqrt of the mean of the scenes' mean squared errors */
    double max;
    int nscenes, pareto;
};

static size_t aggregate(struct agg *a, size_t cap)
{
    size_t na = 0;
    for (size_t i = 0; i < nrows; i++) {
        const struct row *r = &rows[i];
        size_t k;
        if (r->panel == PANEL_NONE || r->ratio <= 0)
            continue;
        for (k = 0; k < na; k++)
            if (!strcmp(a[k].study, r->study) && !strcmp(a[k].method, r->method))
                break;
        if (k == na) {
            if (na == cap)
                continue;
            memset(&a[na], 0, sizeof(a[na]));
            snprintf(a[na].study, sizeof(a[na].study), "%s", r->study);
            snprintf(a[na].method, sizeof(a[na].method), "%s", r->method);
            a[na].panel = r->panel;
            na++;
        }
        a[k].ratio += log(r->ratio);
        a[k].rms += err_rms(&r->e) * err_rms(&r->e);
        if (r->e.max > a[k].max)
            a[k].max = r->e.max;
        a[k].nscenes++;
    }
    for (size_t k = 0; k < na; k++) {
        a[k].ratio = exp(a[k].ratio / a[k].nscenes);
        a[k].rms = sqrt(a[k].rms / a[k].nscenes);
    }
    return na;
}

#define ERR_FLOOR 1e-9

static double plot_err(const struct agg *a)
{
    return a->rms > ERR_FLOOR ? a->rms : ERR_FLOOR;
}

static void mark_pareto(struct agg *a, size_t na, enum panel panel)
{
    size_t idx[64], n = 0;
    double best = INFINITY;
    for (size_t k = 0; k < na && n < 64; k++)
        if (a[k].panel == panel)
            idx[n++] = k;
    for (size_t i = 1; i < n; i++)
        for (size_t j = i; j > 0 && a[idx[j]].ratio < a[idx[j - 1]].ratio; j--) {
            size_t t = idx[j];
            idx[j] = idx[j - 1];
            idx[j - 1] = t;
        }
    for (size_t i = 0; i < n; i++) {
        double e = plot_err(&a[idx[i]]);
        if (e < best) {
            a[idx[i]].pareto = 1;
            best = e;
        }
    }
}

static const char *chart_label(const char *method, char *buf, size_t n)
{
    if (!strncmp(method, "octaves-", 8))
        snprintf(buf, n, "%d", atoi(method + 8));
    else if (!strcmp(method, "full"))
        snprintf(buf, n, "own count");
    else
        snprintf(buf, n, "%s", method);
    return buf;
}

static int close_points(const struct agg *p, const struct agg *q)
{
    double rx = p->ratio / q->ratio, ry = plot_err(p) / plot_err(q);
    return rx > 1 / 1.1 && rx < 1.1 && ry > 1 / 1.1 && ry < 1.1;
}

static int write_chart_data(const char *dir, struct agg *a, size_t na)
{
    char path[1024], *tmp, lab[128];
    FILE *f;
    snprintf(path, sizeof(path), "%s/bench-chart.dat", dir);
    if (!(f = open_tmp(path, &tmp)))
        return -1;
    mark_pareto(a, na, PANEL_IMPL);
    mark_pareto(a, na, PANEL_DETAIL);
    fprintf(f, "# texanim-bench chart data (read by tools/bench-chart.gp), comma-separated.\n"
               "# Blocks (gnuplot index): 0 implementation points, 1 octave-count points,\n"
               "# 2 and 3 the Pareto fronts of the two panels, 4 the preset's own octave\n"
               "# count (full detail), 5 the footprint cut.\n"
               "# label,time_ratio,plot_error,rms_error,max_error,scenes\n"
               "# plot_error is rms_error with a floor of %g (exact methods).\n",
            ERR_FLOOR);
    for (int blk = 0; blk < 6; blk++) {
        size_t idx[64], n = 0;
        for (size_t k = 0; k < na && n < 64; k++) {
            const struct agg *p = &a[k];
            int in;
            switch (blk) {
            case 0: in = p->panel == PANEL_IMPL; break;
            case 1: in = p->panel == PANEL_DETAIL && !strncmp(p->method, "octaves-", 8); break;
            case 2: in = p->panel == PANEL_IMPL && p->pareto; break;
            case 3: in = p->panel == PANEL_DETAIL && p->pareto; break;
            case 4: in = p->panel == PANEL_DETAIL && !strcmp(p->method, "full"); break;
            default: in = p->panel == PANEL_DETAIL && !strcmp(p->method, "footprint"); break;
            }
            if (in)
                idx[n++] = k;
        }
        for (size_t i = 1; i < n; i++)
            for (size_t j = i; j > 0 && a[idx[j]].ratio < a[idx[j - 1]].ratio; j--) {
                size_t t = idx[j];
                idx[j] = idx[j - 1];
                idx[j - 1] = t;
            }
        if (blk)
            fprintf(f, "\n\n");
        fprintf(f, "# block %d\n", blk);
        for (size_t i = 0; i < n; i++) {
            const struct agg *p = &a[idx[i]];
            int dup = 0;
            /* points within 10% of an earlier one in both axes share its
             * entry, labelled "a = b", so that labels do not overprint */
            for (size_t j = 0; j < i && !dup; j++)
                dup = blk == 0 && close_points(&a[idx[j]], p);
            if (dup)
                continue;
            chart_label(p->method, lab, sizeof(lab));
            for (size_t j = i + 1; j < n; j++) {
                char l2[64];
                if (blk == 0 && close_points(p, &a[idx[j]]) &&
                    strlen(lab) + 3 + strlen(chart_label(a[idx[j]].method, l2, sizeof(l2))) <
                        sizeof(lab)) {
                    strcat(lab, " = ");
                    strcat(lab, l2);
                }
            }
            fprintf(f, "%s,%.6g,%.6g,%.6g,%.6g,%d\n", lab, p->ratio, plot_err(p), p->rms, p->max,
                    p->nscenes);
        }
    }
    return close_tmp(f, tmp, path);
}

static int write_precision_csv(const char *dir)
{
    char path[1024], *tmp;
    FILE *f;
    snprintf(path, sizeof(path), "%s/precision.csv", dir);
    if (!(f = open_tmp(path, &tmp)))
        return -1;
    fprintf(f, "magnitude,float_max_error,float_eval_max_error,double_max_error,samples\n");
    for (int k = 0; k < NMAG; k++)
        fprintf(f, "%.6g,%.4g,%.4g,%.4g,%d\n", precision[k].mag, precision[k].fmax,
                precision[k].fevmax, precision[k].dmax, precision[k].samples);
    return close_tmp(f, tmp, path);
}

/* The gnuplot script: $TEXANIM_BENCH_CHART_GP, TA_BENCH_CHART_GP (a path
 * the build may define), or tools/bench-chart.gp found from the executable
 * (build/tools/ -> ../../tools/) or the working directory. */
static int find_chart_script(char *out, size_t n)
{
    const char *env = getenv("TEXANIM_BENCH_CHART_GP");
    char exe[1024];
    ssize_t len;
    if (env && *env && access(env, R_OK) == 0) {
        snprintf(out, n, "%s", env);
        return 0;
    }
#ifdef TA_BENCH_CHART_GP
    if (access(TA_BENCH_CHART_GP, R_OK) == 0) {
        snprintf(out, n, "%s", TA_BENCH_CHART_GP);
        return 0;
    }
#endif
    len = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
    if (len > 0) {
        static const char *const rel[] = { "/../../tools/bench-chart.gp", "/../tools/bench-chart.gp",
                                           "/bench-chart.gp" };
        char *slash;
        exe[len] = 0;
        slash = strrchr(exe, '/');
        if (slash) {
            *slash = 0;
            for (size_t i = 0; i < sizeof(rel) / sizeof(rel[0]); i++) {
                snprintf(out, n, "%s%s", exe, rel[i]);
                if (access(out, R_OK) == 0)
                    return 0;
            }
        }
    }
    snprintf(out, n, "tools/bench-chart.gp");
    if (access(out, R_OK) == 0)
        return 0;
    return -1;
}

static int run_gnuplot(const char *dir)
{
    char script[1100], var[1200];
    pid_t pid;
    int status;
    if (strchr(dir, '\'') || strchr(dir, '\\')) {
        note("chart: the directory name has a quote or backslash: gnuplot not run");
        return -1;
    }
    if (find_chart_script(script, sizeof(script)) < 0) {
        note("chart: tools/bench-chart.gp not found (set TEXANIM_BENCH_CHART_GP): no SVG/PNG");
        return -1;
    }
    snprintf(var, sizeof(var), "dir='%s'", dir);
    pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        execlp("gnuplot", "gnuplot", "-e", var, script, (char *)NULL);
        _exit(127);
    }
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        note("chart: gnuplot %s (status %d)",
             WIFEXITED(status) && WEXITSTATUS(status) == 127 ? "is not installed" : "failed",
             status);
        return -1;
    }
    return 0;
}

/* ------------------------------------------------------------------------
 * Summary and targets
 * ------------------------------------------------------------------------ */

static void print_table(void)
{
    printf("== results by method and scene (time ratio against the study's baseline; errors "
           "in linear RGB)\n");
    printf("   %-8s %-22s %-10s %11s %9s %8s %10s %10s %8s\n", "study", "method", "scene",
           "s/frame", "ns/sample", "ratio", "max err", "rms err", "psnr");
    for (size_t i = 0; i < nrows; i++) {
        const struct row *r = &rows[i];
        char mx[24] = "", rms[24] = "", ps[24] = "";
        if (!strcmp(r->study, "noise"))
            continue;
        if (r->has_err) {
            snprintf(mx, sizeof(mx), "%.3g", r->e.max);
            snprintf(rms, sizeof(rms), "%.3g", err_rms(&r->e));
            if (isinf(row_psnr(r)))
                snprintf(ps, sizeof(ps), "inf");
            else
                snprintf(ps, sizeof(ps), "%.1f", row_psnr(r));
        }
        printf("   %-8s %-22s %-10s %11.4g %9.0f %8.3f %10s %10s %8s\n", r->study, r->method,
               r->scene, r->spf, r->nsps, r->ratio, mx, rms, ps);
    }
    printf("\n");
}

static void print_aggregates(const struct agg *a, size_t na)
{
    printf("== chart points (aggregated over scenes: geometric-mean time ratio, rms of rms)\n");
    printf("   %-8s %-18s %8s %10s %10s %7s\n", "study", "method", "ratio", "rms err", "max err",
           "scenes");
    for (size_t k = 0; k < na; k++)
        printf("   %-8s %-18s %8.3f %10.3g %10.3g %7d%s\n", a[k].study, a[k].method, a[k].ratio,
               a[k].rms, a[k].max, a[k].nscenes, a[k].pareto ? "  (Pareto)" : "");
    printf("\n");
}

static void print_targets(int did_pov, int nscenes)
{
    printf("== targets\n");
    /* 1: noise against Perlin. */
    {
        int ok = 1;
        for (int si = 0; si < N_SPACINGS; si++) {
            double rn = noise_ns[M_TA_NOISE3_BATCH][si] / noise_ns[M_PERLIN_NOISE3][si];
            double rs = noise_ns[M_TA_NOISE3][si] / noise_ns[M_PERLIN_NOISE3][si];
            double rf = noise_ns[M_TA_FBM3_BATCH][si] / noise_ns[M_PERLIN_FBM3][si];
            double rfs = noise_ns[M_TA_FBM3][si] / noise_ns[M_PERLIN_FBM3][si];
            ok &= rn <= 1.0 && rf <= 1.0;
            printf("   (1) spacing %-5s noise batch %.3fx (scalar %.3fx), 8-octave fBm batch "
                   "%.3fx (scalar %.3fx) of Perlin [<= 1.0]: %s\n",
                   spacing_label[si], rn, rs, rf, rfs, verdict(rn <= 1.0 && rf <= 1.0));
        }
        printf("   (1) overall: %s\n", verdict(ok));
    }
    /* 2: animation overhead. */
    {
        int ok = 1;
        for (int si = 0; si < nscenes; si++) {
            const struct scene_res *r = &scene_res[si];
            double ov, target;
            const char *why;
            if (!r->has_static || r->stat_cpu <= 0)
                continue;
            ov = r->ref_cpu / r->stat_cpu;
            if (r->calls_static > 0 && r->calls_anim > r->calls_static) {
                target = 1.05 * r->calls_anim / r->calls_static;
                why = "noise calls";
            } else {
                target = 1.10;
                why = "no added noise";
            }
            ok &= ov <= target;
            printf("   (2) %-10s animated/static %.3fx; noise calls %g/%g; target <= %.3fx "
                   "(%s): %s\n",
                   scene_names[si], ov, r->calls_anim, r->calls_static, target, why,
                   verdict(ov <= target));
        }
        printf("   (2) overall: %s\n", verdict(ok));
    }
    /* 3: threads. */
    {
        double w1 = 0, w2 = 0, c1 = 0, c2 = 0;
        for (int si = 0; si < nscenes; si++) {
            const struct scene_res *r = &scene_res[si];
            if (r->wall2 <= 0 || r->cpu2 <= 0)
                continue;
            w1 += r->wall1;
            w2 += r->wall2;
            c1 += r->ref_cpu;
            c2 += r->cpu2;
            printf("   (3) %-10s 2 threads vs 1: wall %.2fx, CPU critical path %.2fx\n",
                   scene_names[si], r->wall1 / r->wall2, r->ref_cpu / r->cpu2);
        }
        if (w2 > 0) {
            printf("   (3) overall, wall time: %.2fx [>= 1.8]: %s (as measured; load from other "
                   "processes lowers it)\n",
                   w1 / w2, verdict(w1 / w2 >= 1.8));
            printf("   (3) overall, CPU critical path (1-thread CPU time / larger thread's CPU "
                   "time): %.2fx [>= 1.8]: %s\n",
                   c1 / c2, verdict(c1 / c2 >= 1.8));
        }
    }
    /* 4: POV-Ray exact against native. */
    if (did_pov) {
        struct ratio_in r[NSCENES];
        for (int si = 0; si < nscenes; si++) {
            r[si].ok = pov_res[si].ok;
            r[si].ns_exact = pov_res[si].ns_exact;
            r[si].ns_native = pov_res[si].ns_native;
            r[si].ns_const = pov_res[si].ns_const;
        }
        print_exact_native("4", "POV", "pigment", r, nscenes, 10);
        /* SDL splines: POV-Ray's cubic_spline against the expanded polynomial */
        {
            double ls = 0, mx = 0;
            int ns = 0;
            for (int si = 0; si < nscenes; si++) {
                const struct pov_res *p = &pov_res[si];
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
    print_rsl_targets(nscenes);
    printf("\n");
}

/* ------------------------------------------------------------------------
 * Main
 * ------------------------------------------------------------------------ */

static void usage(FILE *f, const char *argv0)
{
    fprintf(f,
            "usage: %s [--quick] [--csv FILE] [--chart DIR] [--no-pov] [--only STUDY] [--help]\n"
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
            "time, errors against the C reference of the scene's view); and the noise's\n"
            "error against coordinate magnitude (1..1e9) in float and double. Prints every\n"
            "figure, the aggregated chart points and the targets. A full run takes a few\n"
            "minutes.\n"
            "  --quick      tiny sizes, 1 repetition (a smoke test; figures meaningless)\n"
            "  --csv FILE   write one row per method x scene as CSV to FILE\n"
            "  --chart DIR  write DIR/bench.csv, bench-chart.dat, precision.csv and, with\n"
            "               gnuplot, bench.svg, bench.png, precision.svg, precision.png\n"
            "               (script: tools/bench-chart.gp, or $TEXANIM_BENCH_CHART_GP)\n"
            "  --no-pov     skip the POV-Ray study\n"
            "  --only STUDY run one study: noise (with the precision study), main,\n"
            "               octaves, pov or rsl (no targets are printed)\n"
            "  --help       this text\n",
            argv0, GRID_MAX, GRID_MAX, OCTAVES);
}

int ta_bench_main(int argc, char **argv)
{
    int quick = 0, no_pov = 0, did_pov = 0, fails = 0;
    const char *csv = NULL, *chart = NULL, *only = NULL;
    double t_start = wall_s();
    struct agg aggs[64];
    size_t na;

    for (int a = 1; a < argc; a++) {
        if (strcmp(argv[a], "--quick") == 0) {
            quick = 1;
        } else if (strcmp(argv[a], "--no-pov") == 0) {
            no_pov = 1;
        } else if (strcmp(argv[a], "--only") == 0 && a + 1 < argc) {
            only = argv[++a];
            if (strcmp(only, "noise") && strcmp(only, "main") && strcmp(only, "octaves") &&
                strcmp(only, "pov") && strcmp(only, "rsl")) {
                fprintf(stderr, PROG ": --only takes noise, main, octaves, pov or rsl, not '%s'\n",
                        only);
                return 2;
            }
        } else if (strcmp(argv[a], "--csv") == 0 && a + 1 < argc) {
            csv = argv[++a];
        } else if (strcmp(argv[a], "--chart") == 0 && a + 1 < argc) {
            chart = argv[++a];
        } else if (strcmp(argv[a], "--help") == 0 || strcmp(argv[a], "-h") == 0) {
            usage(stdout, argv[0]);
            return 0;
        } else {
            fprintf(stderr, PROG ": unknown or incomplete option '%s'\n", argv[a]);
            usage(stderr, argv[0]);
            return 2;
        }
    }
    if (chart) {
        struct stat sb;
        if (stat(chart, &sb) != 0 && mkdir(chart, 0777) != 0) {
            fprintf(stderr, PROG ": cannot make %s: %s\n", chart, strerror(errno));
            return 1;
        }
        if (stat(chart, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
            fprintf(stderr, PROG ": %s is not a directory\n", chart);
            return 1;
        }
    }

    printf(PROG ": texanim %s%s; single-thread times are thread CPU time, min over "
           "repetitions; load average %.2f\n\n",
           ta_version_string(), quick ? ", --quick (tiny sizes: figures meaningless)" : "",
           load_average());
#define RUN(study) (!only || !strcmp(only, study))
    if (RUN("noise")) {
        printf("== noise: first pass (reported at the end)\n\n");
        fflush(stdout);
        if (noise_measure(quick, 1) < 0)
            return 1;
        study_precision(quick);
    }
    if (RUN("main")) {
        printf("== main: %s, %d frames, 1 thread; ratios against c-double "
               "(ta_render_scene_rows)\n",
               quick ? "64x64" : "512x512", quick ? 2 : 8);
        for (int si = 0; si < NSCENES; si++)
            if (study_main(quick, si) < 0) {
                note("%s: main study failed", scene_names[si]);
                fails++;
            }
        printf("\n");
    }
    if (RUN("octaves")) {
        printf("== octaves: %s, %d frames; error against the full program supersampled %s\n",
               quick ? "32x32" : "128x128", quick ? 2 : 8, quick ? "2x2" : "8x8");
        for (int si = 0; si < NSCENES; si++)
            if (study_octaves(quick, si) < 0) {
                note("%s: octave study failed", scene_names[si]);
                fails++;
            }
        printf("\n");
    }

    if (!RUN("pov")) {
    } else if (no_pov) {
        note("POV-Ray study skipped (--no-pov)");
    } else if (!on_path("povray")) {
        note("POV-Ray study skipped: no povray on PATH");
    } else {
        struct povenv P;
        memset(&P, 0, sizeof(P));
        printf("== pov: %s, %d frame%s, POV-Ray Trace Time (CPU-seconds) with +WT1\n",
               quick ? "16x16" : "128x128", quick ? 1 : 2, quick ? "" : "s");
        if (pov_setup(&P) == 0) {
            for (int si = 0; si < NSCENES; si++)
                if (study_pov(quick, si, &P) == 0)
                    did_pov = 1;
        } else {
            note("POV-Ray study skipped: no private directory");
        }
        pov_cleanup(&P);
        printf("\n");
    }
    if (RUN("noise")) {
        if (noise_measure(quick, 0) < 0)
            return 1;
        noise_report();
    }
    if (!RUN("rsl")) {
    } else if (on_path("aqsis") && on_path("aqsl")) {
        struct rslenv E;
        memset(&E, 0, sizeof(E));
        printf("== rsl: %s, %d frame%s per aqsis process, aqsis CPU time (ShadingRate 0.25: "
               "~4 shaded points per pixel); the scene's view\n",
               quick ? "16x16" : "128x128", quick ? 1 : RSL_MAX_FRAMES, quick ? "" : "s");
        if (rsl_setup(&E) == 0) {
            for (int si = 0; si < NSCENES; si++)
                study_rsl(quick, si, &E);
        } else {
            note("RSL study skipped: no private directory");
        }
        rsl_cleanup(&E);
        printf("\n");
    } else {
        note("RSL exact vs native skipped: no aqsis on PATH");
    }

    print_table();
    na = aggregate(aggs, sizeof(aggs) / sizeof(aggs[0]));
    mark_pareto(aggs, na, PANEL_IMPL);
    mark_pareto(aggs, na, PANEL_DETAIL);
    print_aggregates(aggs, na);
    if (!only)
        print_targets(did_pov, NSCENES);
#undef RUN

    if (nnotes) {
        printf("== notes\n");
        for (int i = 0; i < nnotes; i++)
            printf("   - %s\n", notes[i]);
        printf("\n");
    }

    if (csv && write_csv(csv) != 0)
        fails++;
    if (chart) {
        char path[1024];
        snprintf(path, sizeof(path), "%s/bench.csv", chart);
        if (write_csv(path) != 0 || write_chart_data(chart, aggs, na) != 0 ||
            write_precision_csv(chart) != 0)
            fails++;
        else if (run_gnuplot(chart) == 0)
            printf("charts: %s/bench.svg, bench.png, precision.svg, precision.png\n", chart);
        else
            printf("charts: data in %s, gnuplot not run (%s)\n", chart,
                   nnotes ? notes[nnotes - 1] : "see notes");
    }
    printf(PROG ": done in %.1f s (load average now %.2f)\n", wall_s() - t_start,
           load_average());
    free(rows);
    rows = NULL;
    nrows = caprows = 0;
    nnotes = 0;
    return fails ? 1 : 0;
}

#ifndef TA_BENCH_NO_MAIN
int main(int argc, char **argv)
{
    return ta_bench_main(argc, argv);
}
#endif
