/*
 * test_noise_api.c: the batched public noise calls (noise.h, "Batched
 * evaluation"): every kind in double and float, through separate,
 * interleaved, gapped, reversed, broadcast and in-place layouts, at counts
 * around the 64-point block, bit-identical to the scalar forms; the
 * contiguous shorthands; the added scalar forms; and every error path,
 * which must return its documented code and leave the output untouched.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_common.h"
#include "texanim/noise.h"

static void check_same_d(const double *a, const double *b, size_t n, const char *what)
{
    size_t i;
    if (n == 0 || memcmp(a, b, n * sizeof(double)) == 0)
        return;
    for (i = 0; i < n && memcmp(&a[i], &b[i], sizeof(double)) == 0; i++)
        ;
    print_error("%s: element %zu: %.17g vs %.17g\n", what, i, a[i], b[i]);
    fail();
}

static void check_same_f(const float *a, const float *b, size_t n, const char *what)
{
    size_t i;
    if (n == 0 || memcmp(a, b, n * sizeof(float)) == 0)
        return;
    for (i = 0; i < n && memcmp(&a[i], &b[i], sizeof(float)) == 0; i++)
        ;
    print_error("%s: element %zu: %.9g vs %.9g\n", what, i, (double)a[i], (double)b[i]);
    fail();
}

/* The scalar form of each kind: the reference of the batched calls. */
static void ref_d(const struct ta_noise_params *p, double x, double y, double z, double w,
                  double *o)
{
    const struct ta_fractal_params *f = &p->fractal;
    switch (p->kind) {
    case TA_NOISE_3D: o[0] = ta_noise3(x, y, z, p->seed); break;
    case TA_NOISE_4D: o[0] = ta_noise4(x, y, z, w, p->seed, p->wperiod); break;
    case TA_NOISE_SIGNED_3D: o[0] = ta_snoise3(x, y, z, p->seed); break;
    case TA_NOISE_SIGNED_4D: o[0] = ta_snoise4(x, y, z, w, p->seed, p->wperiod); break;
    case TA_NOISE_VECTOR_3D: ta_vnoise3(x, y, z, p->seed, o); break;
    case TA_NOISE_FBM_3D: o[0] = ta_fbm3(x, y, z, f); break;
    case TA_NOISE_FBM_4D: o[0] = ta_fbm4(x, y, z, w, p->wperiod, f); break;
    case TA_NOISE_TURBULENCE_3D: o[0] = ta_turbulence3(x, y, z, f); break;
    case TA_NOISE_TURBULENCE_4D: o[0] = ta_turbulence4(x, y, z, w, p->wperiod, f); break;
    default: fail();
    }
}

static void ref_f(const struct ta_noise_params *p, float x, float y, float z, float w,
                  float *o)
{
    const struct ta_fractal_params *f = &p->fractal;
    switch (p->kind) {
    case TA_NOISE_3D: o[0] = ta_noise3f(x, y, z, p->seed); break;
    case TA_NOISE_4D: o[0] = ta_noise4f(x, y, z, w, p->seed, p->wperiod); break;
    case TA_NOISE_SIGNED_3D: o[0] = ta_snoise3f(x, y, z, p->seed); break;
    case TA_NOISE_SIGNED_4D: o[0] = ta_snoise4f(x, y, z, w, p->seed, p->wperiod); break;
    case TA_NOISE_VECTOR_3D: ta_vnoise3f(x, y, z, p->seed, o); break;
    case TA_NOISE_FBM_3D: o[0] = ta_fbm3f(x, y, z, f); break;
    case TA_NOISE_FBM_4D: o[0] = ta_fbm4f(x, y, z, w, p->wperiod, f); break;
    case TA_NOISE_TURBULENCE_3D: o[0] = ta_turbulence3f(x, y, z, f); break;
    case TA_NOISE_TURBULENCE_4D: o[0] = ta_turbulence4f(x, y, z, w, p->wperiod, f); break;
    default: fail();
    }
}

/* The layouts every kind is run through. */
enum {
    L_SOA,      /* separate arrays, stride 1, separate output: the direct path */
    L_RECORDS,  /* records {x, y, z, w, v}, stride 5, out = &rec[0].v (vector:
                 * a separate packed xyz output) */
    L_GAPS,     /* records {x, y, z, w}, output stride 2 (vector 4) with gaps */
    L_REVERSE,  /* every input and the output read backwards (negative strides) */
    L_BCAST,    /* w from one value (stride 0), x, y, z separate */
    L_INPLACE,  /* out over x (vector: over x, y, z of packed triples) */
    L_COUNT
};

static const char *const layout_name[L_COUNT] = {
    "SoA", "records", "gapped output", "reversed", "broadcast w", "in place",
};

#define REAL double
#define SFX _d
#define PTS struct ta_points
#define RUN ta_noise_points
#define REF ref_d
#define CHECK_SAME check_same_d
#include "test_noise_api_tmpl.h"
#undef REAL
#undef SFX
#undef PTS
#undef RUN
#undef REF
#undef CHECK_SAME

#define REAL float
#define SFX _f
#define PTS struct ta_pointsf
#define RUN ta_noise_pointsf
#define REF ref_f
#define CHECK_SAME check_same_f
#include "test_noise_api_tmpl.h"
#undef REAL
#undef SFX
#undef PTS
#undef RUN
#undef REF
#undef CHECK_SAME

/* ---- the points: random, with lattice, half-integer, large and
 * non-finite coordinates mixed in ---- */

#define NMAX 4099

struct pts {
    double x[NMAX], y[NMAX], z[NMAX], w[NMAX];
    float xf[NMAX], yf[NMAX], zf[NMAX], wf[NMAX];
};

static struct pts *make_points(void)
{
    struct pts *P = malloc(sizeof *P);
    uint64_t r = 2027;
    size_t i;
    assert_non_null(P);
    for (i = 0; i < NMAX; i++) {
        P->x[i] = test_rng_range(&r, -300, 300);
        P->y[i] = test_rng_range(&r, -300, 300);
        P->z[i] = test_rng_range(&r, -300, 300);
        P->w[i] = test_rng_range(&r, -300, 300);
        if (i % 53 == 0)
            P->x[i] = floor(P->x[i]) + (i % 2 ? 0.5 : 0);
        if (i % 211 == 7)
            P->y[i] = 3e9 + (double)i;
        if (i == 1000)
            P->z[i] = NAN;
        if (i == 1001)
            P->w[i] = -INFINITY;
        P->xf[i] = (float)P->x[i];
        P->yf[i] = (float)P->y[i];
        P->zf[i] = (float)P->z[i];
        P->wf[i] = (float)P->w[i];
    }
    return P;
}

/* Parameter sets: seeds (negative, beyond the period), w periods and two
 * fractal sets (the default; a fractional octave count, odd lacunarity). */
static void params_for(struct ta_noise_params *p, enum ta_noise_kind kind, int variant)
{
    ta_noise_params_default(p);
    p->kind = kind;
    if (variant == 1) {
        p->seed = -7;
        p->wperiod = 7;
        p->fractal.octaves = 2.5;
        p->fractal.lacunarity = 2.1;
        p->fractal.gain = 0.45;
        p->fractal.seed = 300;
    } else if (variant == 2) {
        p->seed = 1000;
        p->wperiod = 289;
        p->fractal.octaves = 1;
        p->fractal.seed = -3;
    }
}

/* Every kind, every layout, n = 0, 1, odd and around the block size. */
static void test_kinds_layouts(void **state)
{
    static const size_t ns[] = { 0, 1, 2, 7, 63, 64, 65, 129, 1001 };
    struct pts *P = make_points();
    size_t k;
    int kind, v, L;
    (void)state;
    for (kind = 0; kind < TA_NOISE_KIND_COUNT; kind++)
        for (v = 0; v < 3; v++)
            for (k = 0; k < sizeof ns / sizeof ns[0]; k++)
                for (L = 0; L < L_COUNT; L++) {
                    struct ta_noise_params p;
                    params_for(&p, (enum ta_noise_kind)kind, v);
                    check_layout_d(&p, ns[k], P->x, P->y, P->z, P->w, L);
                    check_layout_f(&p, ns[k], P->xf, P->yf, P->zf, P->wf, L);
                }
    free(P);
}

/* A large count, through the direct path and the gathered one. */
static void test_large(void **state)
{
    struct pts *P = make_points();
    int kind, L;
    (void)state;
    for (kind = 0; kind < TA_NOISE_KIND_COUNT; kind++)
        for (L = 0; L < L_COUNT; L++) {
            struct ta_noise_params p;
            params_for(&p, (enum ta_noise_kind)kind, 1);
            check_layout_d(&p, NMAX, P->x, P->y, P->z, P->w, L);
            check_layout_f(&p, NMAX, P->xf, P->yf, P->zf, P->wf, L);
        }
    free(P);
}

/* The contiguous shorthands (the prototypes the benchmarks use). */
static void test_shorthands(void **state)
{
    static const size_t ns[] = { 0, 1, 63, 64, 65, 1001, NMAX };
    struct pts *P = make_points();
    double *out = malloc((NMAX + 1) * sizeof *out), *ref = malloc(NMAX * sizeof *ref);
    float *outf = malloc((NMAX + 1) * sizeof *outf), *reff = malloc(NMAX * sizeof *reff);
    struct ta_fractal_params fp;
    size_t k, i;
    (void)state;
    assert_true(out && ref && outf && reff);
    ta_fractal_params_default(&fp);
    fp.octaves = 5.25;
    fp.seed = 11;
    for (k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        size_t n = ns[k];
#define SHORT(T, outv, refv, call, scalar, check, what)                                      \
    do {                                                                                     \
        for (i = 0; i < n; i++)                                                              \
            refv[i] = (scalar);                                                              \
        for (i = 0; i <= n; i++)                                                             \
            outv[i] = (T)-12345.25;                                                          \
        assert_int_equal(call, 0);                                                           \
        check(outv, refv, n, what);                                                          \
        assert_true(outv[n] == (T)-12345.25);                                                \
    } while (0)
        SHORT(double, out, ref, ta_noise3_batch(n, P->x, P->y, P->z, -5, out),
              ta_noise3(P->x[i], P->y[i], P->z[i], -5), check_same_d, "ta_noise3_batch");
        SHORT(float, outf, reff, ta_noise3f_batch(n, P->xf, P->yf, P->zf, 290, outf),
              ta_noise3f(P->xf[i], P->yf[i], P->zf[i], 290), check_same_f, "ta_noise3f_batch");
        SHORT(double, out, ref, ta_noise4_batch(n, P->x, P->y, P->z, P->w, 3, 0, out),
              ta_noise4(P->x[i], P->y[i], P->z[i], P->w[i], 3, 0), check_same_d,
              "ta_noise4_batch");
        SHORT(double, out, ref, ta_noise4_batch(n, P->x, P->y, P->z, P->w, 3, 12, out),
              ta_noise4(P->x[i], P->y[i], P->z[i], P->w[i], 3, 12), check_same_d,
              "ta_noise4_batch wperiod 12");
        SHORT(float, outf, reff, ta_noise4f_batch(n, P->xf, P->yf, P->zf, P->wf, 3, 5, outf),
              ta_noise4f(P->xf[i], P->yf[i], P->zf[i], P->wf[i], 3, 5), check_same_f,
              "ta_noise4f_batch");
        SHORT(double, out, ref, ta_fbm3_batch(n, P->x, P->y, P->z, &fp, out),
              ta_fbm3(P->x[i], P->y[i], P->z[i], &fp), check_same_d, "ta_fbm3_batch");
        SHORT(float, outf, reff, ta_fbm3f_batch(n, P->xf, P->yf, P->zf, &fp, outf),
              ta_fbm3f(P->xf[i], P->yf[i], P->zf[i], &fp), check_same_f, "ta_fbm3f_batch");
#undef SHORT
    }
    free(out);
    free(ref);
    free(outf);
    free(reff);
    free(P);
}

/* The added scalar forms against the existing ones: one octave of fBm is
 * the signed noise and of turbulence its magnitude (octave 0 has weight 1
 * and factor 1, so the sums are exact), signed = 2 noise - 1 in the
 * noise's own arithmetic, the vector components are noises with the
 * documented seeds, and the float forms agree with the double ones. */
static void test_scalar_forms(void **state)
{
    struct pts *P = make_points();
    struct ta_fractal_params one, fp, bad;
    size_t i;
    (void)state;
    ta_fractal_params_default(&one);
    one.octaves = 1;
    one.seed = 40;
    ta_fractal_params_default(&fp);
    fp.octaves = 6;
    bad = fp;
    bad.octaves = 17;
    for (i = 0; i < NMAX; i++) {
        double x = P->x[i], y = P->y[i], z = P->z[i], w = P->w[i];
        float xf = P->xf[i], yf = P->yf[i], zf = P->zf[i], wf = P->wf[i];
        double s4 = ta_snoise4(x, y, z, w, 40, 9), v[3], d, a;
        float s4f = ta_snoise4f(xf, yf, zf, wf, 40, 9), vf[3];
        double t = ta_fbm4(x, y, z, w, 9, &one);
        assert_memory_equal(&t, &s4, sizeof t);
        t = ta_turbulence4(x, y, z, w, 9, &one);
        d = fabs(s4);
        assert_memory_equal(&t, &d, sizeof t);
        t = 0.5 + 0.5 * s4;
        d = ta_noise4(x, y, z, w, 40, 9);
        assert_memory_equal(&t, &d, sizeof t);
        {
            float tf = ta_fbm4f(xf, yf, zf, wf, 9, &one), uf;
            assert_memory_equal(&tf, &s4f, sizeof tf);
            tf = ta_turbulence4f(xf, yf, zf, wf, 9, &one);
            uf = fabsf(s4f);
            assert_memory_equal(&tf, &uf, sizeof tf);
            tf = ta_fbm3f(xf, yf, zf, &one);
            uf = ta_snoise3f(xf, yf, zf, 40);
            assert_memory_equal(&tf, &uf, sizeof tf);
            tf = ta_turbulence3f(xf, yf, zf, &one);
            uf = fabsf(uf);
            assert_memory_equal(&tf, &uf, sizeof tf);
        }
        ta_vnoise3f(xf, yf, zf, -1, vf);
        assert_true(vf[0] == ta_noise3f(xf, yf, zf, 288));
        assert_true(vf[1] == ta_noise3f(xf, yf, zf, 288 + 101));
        assert_true(vf[2] == ta_noise3f(xf, yf, zf, 288 + 203));
        /* Float against double where the float coordinates are the double
         * ones: rounding only (the y of some points is 3e9, where float
         * keeps no fraction; skip those and the non-finite ones). */
        if (fabs(y) < 1000 && isfinite(z) && isfinite(w) && (double)xf == x &&
            (double)yf == y && (double)zf == z && (double)wf == w) {
            a = ta_fractal_amplitude(&fp);
            assert_true(fabs((double)ta_fbm3f(xf, yf, zf, &fp) - ta_fbm3(x, y, z, &fp)) <
                        1e-5 * a);
            ta_vnoise3(x, y, z, 5, v);
            ta_vnoise3f(xf, yf, zf, 5, vf);
            assert_true(fabs((double)vf[2] - v[2]) < 1e-5);
        }
        if (fabs(x) < 1000 && fabs(y) < 1000 && isfinite(z) && isfinite(w)) {
            /* Float coordinates rounded from double: the fBm moves by at
             * most its gradient times the rounding; loose but real. */
            a = ta_fractal_amplitude(&fp);
            assert_true(fabs((double)ta_fbm4f(xf, yf, zf, wf, 0, &fp) -
                             ta_fbm4(xf, yf, zf, wf, 0, &fp)) < 1e-4 * a);
            assert_true(fabs((double)ta_turbulence3f(xf, yf, zf, &fp) -
                             ta_turbulence3(xf, yf, zf, &fp)) < 1e-4 * a);
        }
    }
    /* Bad or missing parameters: NaN, as ta_fbm3 gives. */
    assert_true(isnan(ta_fbm4(0.3, 0.2, 0.1, 0, 0, &bad)));
    assert_true(isnan(ta_turbulence4(0.3, 0.2, 0.1, 0, 0, NULL)));
    assert_true(isnan(ta_fbm3f(0.3f, 0.2f, 0.1f, &bad)));
    assert_true(isnan(ta_turbulence3f(0.3f, 0.2f, 0.1f, NULL)));
    assert_true(isnan(ta_fbm4f(0.3f, 0.2f, 0.1f, 0, 0, NULL)));
    assert_true(isnan(ta_turbulence4f(0.3f, 0.2f, 0.1f, 0, 0, &bad)));
    ta_vnoise3f(0, 0, 0, 0, NULL); /* no crash, nothing written */
    free(P);
}

/* ---- error paths: each returns its code and leaves out untouched ---- */

#define SENT (-12345.25)

static void fill(double *o, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        o[i] = SENT;
}

static void assert_untouched(const double *o, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        assert_true(o[i] == SENT);
}

static void fillf(float *o, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        o[i] = (float)SENT;
}

static void assert_untouchedf(const float *o, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        assert_true(o[i] == (float)SENT);
}

/* Runs ta_noise_points and checks the code and that out (size 64) kept
 * its sentinels. */
#define EXPECT(code, p, pts, o, os)                                                          \
    do {                                                                                     \
        fill(o, 64);                                                                         \
        assert_int_equal(ta_noise_points(p, pts, o, os), code);                              \
        assert_untouched(o, 64);                                                             \
    } while (0)

static void soa(struct ta_points *pts, size_t n, const double *x, const double *y,
                const double *z, const double *w)
{
    memset(pts, 0, sizeof *pts);
    pts->n = n;
    pts->x = x, pts->y = y, pts->z = z, pts->w = w;
    pts->x_stride = pts->y_stride = pts->z_stride = pts->w_stride = 1;
}

static void test_errors(void **state)
{
    double x[16], y[16], z[16], w[16], out[64], buf[64];
    float xf[16], outf[64];
    struct ta_noise_params p, q;
    struct ta_points pts;
    struct ta_pointsf ptsf;
    struct ta_fractal_params fp;
    int i;
    (void)state;
    for (i = 0; i < 16; i++) {
        x[i] = 0.1 * i, y[i] = 0.2 * i, z[i] = 0.3 * i, w[i] = 0.4 * i;
        xf[i] = (float)x[i];
    }
    ta_noise_params_default(&p);
    soa(&pts, 16, x, y, z, w);

    /* NULL params or points: INVAL, whatever n. */
    EXPECT(TA_ERR_INVAL, NULL, &pts, out, 1);
    EXPECT(TA_ERR_INVAL, &p, NULL, out, 1);
    /* NULL arrays with n > 0. */
    assert_int_equal(ta_noise_points(&p, &pts, NULL, 1), TA_ERR_INVAL);
    soa(&pts, 16, NULL, y, z, w);
    EXPECT(TA_ERR_INVAL, &p, &pts, out, 1);
    soa(&pts, 16, x, NULL, z, w);
    EXPECT(TA_ERR_INVAL, &p, &pts, out, 1);
    soa(&pts, 16, x, y, NULL, w);
    EXPECT(TA_ERR_INVAL, &p, &pts, out, 1);
    /* w: required by the 4-D kinds only. */
    soa(&pts, 16, x, y, z, NULL);
    assert_int_equal(ta_noise_points(&p, &pts, out, 1), 0);
    for (i = TA_NOISE_3D; i < TA_NOISE_KIND_COUNT; i++) {
        q = p;
        q.kind = (enum ta_noise_kind)i;
        if (i == TA_NOISE_4D || i == TA_NOISE_SIGNED_4D || i == TA_NOISE_FBM_4D ||
            i == TA_NOISE_TURBULENCE_4D)
            EXPECT(TA_ERR_INVAL, &q, &pts, out, 1);
        else
            assert_int_equal(ta_noise_points(&q, &pts, out, 3), 0);
    }
    /* n = 0: nothing is read, NULL arrays are fine, but the parameters and
     * the output stride are still checked. */
    soa(&pts, 0, NULL, NULL, NULL, NULL);
    assert_int_equal(ta_noise_points(&p, &pts, NULL, 1), 0);
    EXPECT(TA_ERR_INVAL, &p, &pts, out, 0);
    q = p;
    q.wperiod = 290;
    EXPECT(TA_ERR_RANGE, &q, &pts, out, 1);
    assert_int_equal(ta_noise3_batch(0, NULL, NULL, NULL, 0, NULL), 0);
    assert_int_equal(ta_noise4_batch(0, NULL, NULL, NULL, NULL, 0, 0, NULL), 0);
    assert_int_equal(ta_noise3f_batch(0, NULL, NULL, NULL, 0, NULL), 0);
    assert_int_equal(ta_noise4f_batch(0, NULL, NULL, NULL, NULL, 0, 0, NULL), 0);

    /* Unknown kinds. */
    soa(&pts, 16, x, y, z, w);
    q = p;
    q.kind = TA_NOISE_KIND_COUNT;
    EXPECT(TA_ERR_INVAL, &q, &pts, out, 1);
    q.kind = (enum ta_noise_kind)-1;
    EXPECT(TA_ERR_INVAL, &q, &pts, out, 1);

    /* wperiod: 0..289 accepted, outside refused for every kind. */
    for (i = TA_NOISE_3D; i < TA_NOISE_KIND_COUNT; i++) {
        q = p;
        q.kind = (enum ta_noise_kind)i;
        q.wperiod = -1;
        EXPECT(TA_ERR_RANGE, &q, &pts, out, 3);
        q.wperiod = 290;
        EXPECT(TA_ERR_RANGE, &q, &pts, out, 3);
        q.wperiod = 289;
        assert_int_equal(ta_noise_points(&q, &pts, out, 3), 0);
    }
    fill(out, 64);
    assert_int_equal(ta_noise4_batch(16, x, y, z, w, 0, 290, out), TA_ERR_RANGE);
    assert_int_equal(ta_noise4_batch(16, x, y, z, w, 0, -5, out), TA_ERR_RANGE);
    assert_untouched(out, 64);
    fillf(outf, 64);
    assert_int_equal(ta_noise4f_batch(16, xf, xf, xf, xf, 0, 1000, outf), TA_ERR_RANGE);
    assert_untouchedf(outf, 64);

    /* Fractal parameters: RANGE for the fractal kinds, ignored by the rest. */
    for (i = 0; i < 5; i++) {
        int kind;
        q = p;
        if (i == 0)
            q.fractal.octaves = 16.5;
        else if (i == 1)
            q.fractal.lacunarity = 0;
        else if (i == 2)
            q.fractal.gain = -1;
        else if (i == 3)
            q.fractal.octaves = NAN;
        else
            q.fractal.lacunarity = INFINITY;
        for (kind = TA_NOISE_3D; kind < TA_NOISE_KIND_COUNT; kind++) {
            q.kind = (enum ta_noise_kind)kind;
            if (kind >= TA_NOISE_FBM_3D)
                EXPECT(TA_ERR_RANGE, &q, &pts, out, 1);
            else
                assert_int_equal(ta_noise_points(&q, &pts, out, 3), 0);
        }
        fill(out, 64);
        assert_int_equal(ta_fbm3_batch(16, x, y, z, &q.fractal, out), TA_ERR_RANGE);
        assert_untouched(out, 64);
        fillf(outf, 64);
        assert_int_equal(ta_fbm3f_batch(16, xf, xf, xf, &q.fractal, outf), TA_ERR_RANGE);
        assert_untouchedf(outf, 64);
    }
    ta_fractal_params_default(&fp);
    fill(out, 64);
    assert_int_equal(ta_fbm3_batch(16, x, y, z, NULL, out), TA_ERR_INVAL);
    assert_int_equal(ta_fbm3_batch(16, NULL, y, z, &fp, out), TA_ERR_INVAL);
    assert_int_equal(ta_fbm3_batch(0, NULL, NULL, NULL, NULL, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_fbm3_batch(0, NULL, NULL, NULL, &fp, NULL), 0);
    assert_int_equal(ta_noise3_batch(16, x, y, NULL, 0, out), TA_ERR_INVAL);
    assert_int_equal(ta_noise4_batch(16, x, y, z, NULL, 0, 0, out), TA_ERR_INVAL);
    assert_int_equal(ta_noise3_batch(16, x, y, z, 0, NULL), TA_ERR_INVAL);
    assert_untouched(out, 64);
    fillf(outf, 64);
    assert_int_equal(ta_fbm3f_batch(16, xf, xf, xf, NULL, outf), TA_ERR_INVAL);
    assert_int_equal(ta_noise3f_batch(16, NULL, xf, xf, 0, outf), TA_ERR_INVAL);
    assert_untouchedf(outf, 64);

    /* Output strides: zero refused; the vector kind needs |stride| >= 3. */
    EXPECT(TA_ERR_INVAL, &p, &pts, out, 0);
    q = p;
    q.kind = TA_NOISE_VECTOR_3D;
    soa(&pts, 4, x, y, z, w);
    EXPECT(TA_ERR_INVAL, &q, &pts, out, 1);
    EXPECT(TA_ERR_INVAL, &q, &pts, out, 2);
    fill(out, 64);
    assert_int_equal(ta_noise_points(&q, &pts, out + 60, -2), TA_ERR_INVAL);
    assert_untouched(out, 64);
    fill(out, 64);
    assert_int_equal(ta_noise_points(&q, &pts, out + 9, -3), 0);
    assert_true(out[12] == SENT && out[0] != SENT && out[11] != SENT);
    /* Extents that overflow: refused before any address is formed. */
    soa(&pts, 3, x, y, z, w);
    pts.x_stride = PTRDIFF_MAX;
    EXPECT(TA_ERR_INVAL, &p, &pts, out, 1);
    pts.x_stride = -PTRDIFF_MAX - 1;
    EXPECT(TA_ERR_INVAL, &p, &pts, out, 1);
    soa(&pts, 3, x, y, z, w);
    EXPECT(TA_ERR_INVAL, &p, &pts, out, PTRDIFF_MAX / 4);
    EXPECT(TA_ERR_INVAL, &p, &pts, out, -PTRDIFF_MAX - 1);
    soa(&pts, (size_t)-1, x, y, z, w);
    EXPECT(TA_ERR_INVAL, &p, &pts, out, 1);

    /* Aliasing. An output one element ahead of its input overwrites the
     * next point's x before it is read: refused. */
    for (i = 0; i < 64; i++)
        buf[i] = 0.37 * i;
    soa(&pts, 16, buf, y, z, w);
    fill(out, 64);
    memcpy(out, buf, sizeof buf);
    assert_int_equal(ta_noise_points(&p, &pts, buf + 1, 1), TA_ERR_INVAL);
    assert_memory_equal(out, buf, sizeof buf);
    /* ... but one behind (each result over the previous point's x) is fine
     * and gives the same values as separate storage. */
    soa(&pts, 16, buf + 1, y, z, w);
    assert_int_equal(ta_noise_points(&p, &pts, out, 1), 0);
    assert_int_equal(ta_noise_points(&p, &pts, buf, 1), 0);
    assert_memory_equal(out, buf, 16 * sizeof(double));
    /* A different stride overlapping the output's range: refused. */
    for (i = 0; i < 64; i++)
        buf[i] = 0.37 * i;
    soa(&pts, 16, buf, y, z, w);
    pts.x_stride = 2;
    memcpy(out, buf, sizeof buf);
    assert_int_equal(ta_noise_points(&p, &pts, buf + 31, -1), TA_ERR_INVAL);
    assert_memory_equal(out, buf, sizeof buf);
    /* A broadcast input inside the output: refused. */
    soa(&pts, 16, x, y, z, buf + 5);
    pts.w_stride = 0;
    q = p;
    q.kind = TA_NOISE_4D;
    assert_int_equal(ta_noise_points(&q, &pts, buf, 1), TA_ERR_INVAL);
    assert_memory_equal(out, buf, sizeof buf);
    /* The same broadcast input outside the output: fine. */
    assert_int_equal(ta_noise_points(&q, &pts, buf + 6, 1), 0);
    /* The float form has the same checks. */
    memset(&ptsf, 0, sizeof ptsf);
    ptsf.n = 16;
    ptsf.x = ptsf.y = ptsf.z = xf;
    ptsf.x_stride = ptsf.y_stride = ptsf.z_stride = 1;
    fillf(outf, 64);
    assert_int_equal(ta_noise_pointsf(NULL, &ptsf, outf, 1), TA_ERR_INVAL);
    assert_int_equal(ta_noise_pointsf(&p, NULL, outf, 1), TA_ERR_INVAL);
    assert_int_equal(ta_noise_pointsf(&p, &ptsf, outf, 0), TA_ERR_INVAL);
    q = p;
    q.kind = TA_NOISE_4D;
    assert_int_equal(ta_noise_pointsf(&q, &ptsf, outf, 1), TA_ERR_INVAL);
    q.kind = TA_NOISE_VECTOR_3D;
    assert_int_equal(ta_noise_pointsf(&q, &ptsf, outf, 2), TA_ERR_INVAL);
    q = p;
    q.wperiod = 300;
    assert_int_equal(ta_noise_pointsf(&q, &ptsf, outf, 1), TA_ERR_RANGE);
    q = p;
    q.kind = TA_NOISE_TURBULENCE_3D;
    q.fractal.gain = 5;
    assert_int_equal(ta_noise_pointsf(&q, &ptsf, outf, 1), TA_ERR_RANGE);
    assert_untouchedf(outf, 64);
    {
        float fb[32];
        for (i = 0; i < 32; i++)
            fb[i] = 0.25f * (float)i;
        ptsf.x = fb;
        assert_int_equal(ta_noise_pointsf(&p, &ptsf, fb + 1, 1), TA_ERR_INVAL);
        assert_true(fb[1] == 0.25f);
        assert_int_equal(ta_noise_pointsf(&p, &ptsf, fb, 1), 0);
    }
}

/* The defaults, and NULL accepted by ta_noise_params_default. */
static void test_defaults(void **state)
{
    struct ta_noise_params p;
    struct ta_fractal_params f;
    (void)state;
    memset(&p, 0x55, sizeof p);
    ta_noise_params_default(&p);
    ta_fractal_params_default(&f);
    assert_int_equal(p.kind, TA_NOISE_3D);
    assert_int_equal(p.seed, 0);
    assert_int_equal(p.wperiod, 0);
    assert_true(p.fractal.octaves == f.octaves && p.fractal.lacunarity == f.lacunarity &&
                p.fractal.gain == f.gain && p.fractal.seed == f.seed);
    ta_noise_params_default(NULL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_kinds_layouts),
        cmocka_unit_test(test_large),
        cmocka_unit_test(test_shorthands),
        cmocka_unit_test(test_scalar_forms),
        cmocka_unit_test(test_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
