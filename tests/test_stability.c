/*
 * test_stability.c: stability where methods fail (issue 6).
 *
 *  1. Large coordinates: where the float noise stops matching the double
 *     noise, stage by stage (cell and hash, gradient choice, fraction and
 *     fade), the growth of the error with the magnitude, the period-289
 *     shift invariance and the re-centring that restores float accuracy.
 *  2. Degenerate motions: points at an attractor's centre or on its line,
 *     radius 0, strength 0; paths with 0 periods or radius.
 *  3. Spline overshoot of catmull-rom and hermite colour maps (not clamped),
 *     one-colour palettes and identical knots.
 *  4. ntime outside [0,1]: time functions clamp, paths extrapolate, every
 *     effect and preset stays finite.
 *  5. NaN and infinities rejected by every setter and by the loader.
 *  6. A deterministic sweep of random valid scenes over every effect: every
 *     output finite and within its documented range.
 *
 * Figures (the large-coordinate table, the sweep counts) are printed.
 */
#include <float.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "test_common.h"

#include <texanim/texanim.h>

/* The library's own noise kernels (split, fade, permutation), so that the
 * stages of the float and double noise can be compared one by one. */
#include "noise_int.h"
#include "noise_perm.h"
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#define REAL double
#define SFX _d
#define LIT(x) x
#include "noise_tmpl.h"
#undef REAL
#undef SFX
#undef LIT
#define REAL float
#define SFX _f
#define LIT(x) x##f
#include "noise_tmpl.h"
#undef REAL
#undef SFX
#undef LIT
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#define EPS24 (1.0 / 16777216.0) /* 2^-24: the relative rounding of float */

/* The bound on the L1 norm of the gradient of the noise value 0.5 + 0.5 s:
 * measured 2.43 over 3e6 random points (max partial 1.49); a crude proof
 * gives 0.48 * 3 * (1.875 * 4 + 1) = 12.24. The float noise of a rounded
 * point differs from the double noise by at most C |x| 2^-24 plus the
 * rounding of the float arithmetic. */
#define NOISE_LIP 3.0
#define FLOAT_ARITH 2e-6

/* ---- helpers ------------------------------------------------------------ */

static ta_effect *add(ta_scene *s, const char *name)
{
    ta_effect *e = NULL;
    struct ta_error err;
    memset(&err, 0, sizeof(err));
    if (ta_scene_add(s, name, &e, &err) < 0) {
        print_error("ta_scene_add(%s): %s\n", name, err.msg);
        fail();
    }
    return e;
}

static void setf(ta_effect *e, const char *key, double v)
{
    struct ta_error err;
    int r = ta_effect_set_float(e, key, v, &err);
    if (r < 0) {
        print_error("set %s = %g: %s\n", key, v, err.msg);
        fail();
    }
}

static void setv(ta_effect *e, const char *key, double x, double y, double z)
{
    double v[3] = { x, y, z };
    struct ta_error err;
    if (ta_effect_set_vec3(e, key, v, &err) < 0) {
        print_error("set %s: %s\n", key, err.msg);
        fail();
    }
}

static void sete(ta_effect *e, const char *key, const char *name)
{
    struct ta_error err;
    if (ta_effect_set_enum(e, key, name, &err) < 0) {
        print_error("set %s = %s: %s\n", key, name, err.msg);
        fail();
    }
}

static ta_prog *build(const ta_scene *s)
{
    ta_prog *p = NULL;
    struct ta_error err;
    memset(&err, 0, sizeof(err));
    if (ta_prog_create(&p, s, NULL, &err) < 0) {
        print_error("ta_prog_create: %s\n", err.msg);
        fail();
    }
    return p;
}

static void eval1(const ta_prog *p, double t, double x, double y, double z, double rgb[3],
                  double *v)
{
    assert_int_equal(ta_eval(p, t, 1, &x, &y, &z, &rgb[0], &rgb[1], &rgb[2], v), 0);
}

static double value1(const ta_prog *p, double t, double x, double y, double z)
{
    double rgb[3], v;
    eval1(p, t, x, y, z, rgb, &v);
    return v;
}

/* The probe base: noise at scale 1 and offset PROBE_O, so the value at a
 * point reveals the moved point: value = ta_noise3(P' + PROBE_O) bit for bit
 * (P' * 1 is P' exactly). */
static const double PROBE_O[3] = { 0.1, 0.2, 0.3 };

static void add_probe(ta_scene *s)
{
    ta_effect *b = add(s, "noise");
    setf(b, "scale", 1);
    setv(b, "offset", PROBE_O[0], PROBE_O[1], PROBE_O[2]);
}

static double probe(const double q[3])
{
    return ta_noise3(q[0] + PROBE_O[0], q[1] + PROBE_O[1], q[2] + PROBE_O[2], 0);
}

/* The re-centring the library does not offer (yet): x - 289 round(x/289),
 * in double. 289 k is an integer below 2^53 and the difference is exact, so
 * the double noise of the result equals that of x bit for bit, and the
 * result lies in [-289, 289]: small enough for float. */
static double recentre(double x)
{
    return x - 289.0 * floor(x / 289.0 + 0.5);
}

/* ---- 1. large coordinates ----------------------------------------------- */

struct stage {
    long npts, ncoord;
    long cell_miss;       /* coordinates whose float cell differs from the double one */
    long pt_cell_miss;    /* points with at least one such coordinate */
    long grad_miss;       /* points with at least one corner gradient differing */
    double frac_err;      /* max |frac_f - frac_d| where the cells agree */
    double fade_err;      /* max |fade_f - fade_d| where the cells agree */
    double noise_err;     /* max |noise3f((float)P) - noise3(P)| */
    double same_err;      /* max |noise3f(p) - noise3(p)| for the same float point p */
    double rec_err;       /* max |noise3f((float)recentre(P)) - noise3(P)| */
    double xmax;          /* max |coordinate| */
    long frac_zero;       /* float points with all three fractions 0 */
};

static void corner_grads(const int c[3], int g[8])
{
    const unsigned short *P = ta_perm578;
    int a = P[c[0]], b = P[c[0] + 1];
    int aa = P[a + c[1]], ab = P[a + c[1] + 1], ba = P[b + c[1]], bb = P[b + c[1] + 1];
    int Z = c[2];
    g[0] = P[aa + Z] & 15;
    g[1] = P[ba + Z] & 15;
    g[2] = P[ab + Z] & 15;
    g[3] = P[bb + Z] & 15;
    g[4] = P[aa + Z + 1] & 15;
    g[5] = P[ba + Z + 1] & 15;
    g[6] = P[ab + Z + 1] & 15;
    g[7] = P[bb + Z + 1] & 15;
}

static void stage_point(const double p[3], struct stage *st)
{
    float pf[3];
    int cd[3], cf[3], gd[8], gf[8], k, miss = 0;
    double fd[3], nd, pr[3];
    float ff[3], nf;
    for (k = 0; k < 3; k++) {
        int cs_d, cs_f;
        double fs_d;
        float fs_f;
        pf[k] = (float)p[k];
        if (fabs(p[k]) > st->xmax)
            st->xmax = fabs(p[k]);
        /* the same float coordinate split in double and in float: identical */
        split_d((double)pf[k], 0, &cs_d, &fs_d);
        split_f(pf[k], 0, &cs_f, &fs_f);
        /* the cell always; the fraction too, except that 1 + v for v in
         * (-1, 0) rounds in float (by at most 2^-25) */
        if (cs_d != cs_f || fabs(fs_d - (double)fs_f) > (pf[k] < 0 && pf[k] > -1 ? EPS24 / 2 : 0)) {
            print_error("split of the float %.9g: double cell %d frac %.17g, float cell %d "
                        "frac %.9g\n", (double)pf[k], cs_d, fs_d, cs_f, (double)fs_f);
            fail();
        }
        /* the double coordinate against its float rounding */
        split_d(p[k], 0, &cd[k], &fd[k]);
        split_f(pf[k], 0, &cf[k], &ff[k]);
        st->ncoord++;
        if (cd[k] != cf[k]) {
            st->cell_miss++;
            miss = 1;
            /* below 2^23 the float rounding crosses at most into the next cell,
             * and only from the top of a cell */
            if (fabs(p[k]) < 8388608.0) {
                if (!((cd[k] + 1) % 289 == cf[k] && fd[k] >= 1 - fabs(p[k]) * EPS24)) {
                    print_error("coordinate %.17g: double cell %d frac %.17g, float cell %d\n",
                                p[k], cd[k], fd[k], cf[k]);
                    fail();
                }
            }
        } else {
            double fe = fabs((double)ff[k] - fd[k]);
            double ge = fabs((double)fade_f(ff[k]) - fade_d(fd[k]));
            if (fe > st->frac_err)
                st->frac_err = fe;
            if (ge > st->fade_err)
                st->fade_err = ge;
        }
    }
    st->npts++;
    st->pt_cell_miss += miss;
    corner_grads(cd, gd);
    corner_grads(cf, gf);
    if (memcmp(gd, gf, sizeof(gd)) != 0) {
        st->grad_miss++;
        assert_true(miss); /* the gradient choice depends on the cells only */
    }
    if (ff[0] == 0 && ff[1] == 0 && ff[2] == 0)
        st->frac_zero++;
    nd = ta_noise3(p[0], p[1], p[2], 0);
    nf = ta_noise3f(pf[0], pf[1], pf[2], 0);
    if (fabs((double)nf - nd) > st->noise_err)
        st->noise_err = fabs((double)nf - nd);
    {
        double ns = ta_noise3((double)pf[0], (double)pf[1], (double)pf[2], 0);
        if (fabs((double)nf - ns) > st->same_err)
            st->same_err = fabs((double)nf - ns);
    }
    for (k = 0; k < 3; k++)
        pr[k] = recentre(p[k]);
    /* re-centring keeps the double noise bit for bit */
    if (ta_noise3(pr[0], pr[1], pr[2], 0) != nd) {
        print_error("re-centred (%.17g %.17g %.17g) -> (%.17g %.17g %.17g): %.17g != %.17g\n",
                    p[0], p[1], p[2], pr[0], pr[1], pr[2], ta_noise3(pr[0], pr[1], pr[2], 0), nd);
        fail();
    }
    {
        float nr = ta_noise3f((float)pr[0], (float)pr[1], (float)pr[2], 0);
        if (fabs((double)nr - nd) > st->rec_err)
            st->rec_err = fabs((double)nr - nd);
    }
}

static void test_large_coordinates(void **state)
{
    static const double mags[] = { 1, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 16777216.0, 1e8, 1e12 };
    uint64_t rng = 0x5eed0001u;
    size_t mi;
    (void)state;
    printf("[stability] float vs double noise at large coordinates (points M + [0,4) per "
           "axis, both signs, 8192 per row)\n");
    printf("[stability] %9s %8s %9s %9s %9s %9s %9s %9s %9s %9s\n", "M", "cell%", "frac_err",
           "M*2^-24", "grad%", "fade_err", "|f-d|", "bound", "same_pt", "recentred");
    for (mi = 0; mi < sizeof(mags) / sizeof(mags[0]); mi++) {
        double M = mags[mi], bound;
        struct stage st;
        int i;
        memset(&st, 0, sizeof(st));
        for (i = 0; i < 8192; i++) {
            double sgn = (i & 1) ? -1 : 1, p[3];
            int k;
            for (k = 0; k < 3; k++)
                p[k] = sgn * M + test_rng_range(&rng, 0, 4);
            stage_point(p, &st);
        }
        bound = NOISE_LIP * st.xmax * EPS24 + FLOAT_ARITH;
        printf("[stability] %9.3g %8.3f %9.2e %9.2e %9.3f %9.2e %9.2e %9.2e %9.2e %9.2e\n", M,
               100.0 * (double)st.cell_miss / (double)st.ncoord, st.frac_err, st.xmax * EPS24,
               100.0 * (double)st.grad_miss / (double)st.npts, st.fade_err, st.noise_err,
               bound < 1 ? bound : 1.0, st.same_err, st.rec_err);
        /* (a) fraction: loses |x| 2^-24 at most (the rounding of x to float) */
        assert_true(st.frac_err <= st.xmax * EPS24);
        /* (c) fade: Lipschitz 1.875 in the fraction, plus float rounding */
        assert_true(st.fade_err <= 1.875 * st.frac_err + 1e-6);
        /* (b) gradients differ only where the cells differ (asserted per point) */
        assert_true(st.grad_miss <= st.pt_cell_miss);
        /* the documented growth */
        assert_true(st.noise_err <= bound);
        /* the same float point in float and double: rounding only, at every M */
        assert_true(st.same_err <= FLOAT_ARITH);
        /* re-centred in double first: float accuracy at every magnitude */
        assert_true(st.rec_err <= NOISE_LIP * 293.0 * EPS24 + FLOAT_ARITH);
        if (M >= 8388608.0) {
            /* from 2^23 on every float is an integer: the fraction vanishes and
             * the float noise is 0.5 (a lattice point) everywhere */
            assert_int_equal(st.frac_zero, st.npts);
        }
        if (M <= 1e3)
            assert_true(st.noise_err <= 1e-4);
    }
    printf("[stability] float limit: cells exact below 2^24 = %.0f (floor of a float is "
           "exact; rounding moves a point at most one cell up); fractions vanish from 2^23 = "
           "%.0f; error ~ %.1f * |x| * 2^-24\n", 16777216.0, 8388608.0, NOISE_LIP);
}

/* Integers: every integer below 2^24 is a float and keeps its cell; above,
 * odd integers round to even ones and land in the wrong cell. */
static void test_float_cell_limit(void **state)
{
    long n, bad_below = 0, bad_above = 0;
    (void)state;
    for (n = 16777216L - 4096; n < 16777216L + 4096; n++) {
        int cd, cf;
        double fd;
        float ff;
        split_d((double)n, 0, &cd, &fd);
        split_f((float)n, 0, &cf, &ff);
        assert_true(fd == 0 && ff == 0);
        if (cd != cf) {
            if (n < 16777216L)
                bad_below++;
            else
                bad_above++;
        }
        /* negative side */
        split_d((double)-n, 0, &cd, &fd);
        split_f((float)-n, 0, &cf, &ff);
        if (cd != cf) {
            if (n <= 16777216L)
                bad_below++;
            else
                bad_above++;
        }
    }
    assert_int_equal(bad_below, 0);
    /* every odd integer above 2^24 (2048 of 2^24 + 1 .. 2^24 + 4095), both signs */
    assert_int_equal(bad_above, 2 * 2048);
}

/* Shifting by multiples of the period keeps the noise where the shifted
 * coordinate is exact: bit for bit in double for dyadic offsets, and in float
 * as long as the shifted coordinate is a float. */
static void test_period_shift(void **state)
{
    static const double ks[] = { 1, -1, 7, -13, 1000, -1000, 1048576, 1e6, -3e7, 1073741824.0,
                                 3e12 };
    long nd_exact = 0, nd_inexact = 0, nf_exact = 0, nf_inexact = 0, nf_inexact_diff = 0;
    size_t ki;
    int j;
    (void)state;
    for (ki = 0; ki < sizeof(ks) / sizeof(ks[0]); ki++) {
        double sh = 289.0 * ks[ki];
        for (j = -256; j <= 256; j += 3) {
            double d = j / 64.0, y = 0.40625 - j / 128.0, z = 1.75 + j / 32.0, w = 0.3125;
            int seed, exact = (d + sh) - sh == d && (y + sh) - sh == y && (z - sh) + sh == z &&
                              (w + sh) - sh == w;
            if (!exact) {
                /* the shifted coordinate is not a double: nothing to compare */
                assert_true(fabs(ks[ki]) > 1e9);
                nd_inexact++;
                continue;
            }
            nd_exact++;
            for (seed = -300; seed <= 300; seed += 150) {
                double n0 = ta_noise3(d, y, z, seed);
                assert_true(ta_noise3(d + sh, y, z, seed) == n0);
                assert_true(ta_noise3(d, y + sh, z, seed) == n0);
                assert_true(ta_noise3(d, y, z - sh, seed) == n0);
                assert_true(ta_noise4(d + sh, y, z, w, seed, 0) == ta_noise4(d, y, z, w, seed, 0));
                assert_true(ta_noise4(d, y, z, w + sh, seed, 0) == ta_noise4(d, y, z, w, seed, 0));
                /* seeds that differ by 289 k give the same noise */
                assert_true(ta_noise3(d, y, z, seed + 289 * 5) == n0);
            }
            {
                float xs = (float)(d + sh);
                float n0f = ta_noise3f((float)d, (float)y, (float)z, 0);
                float n1f = ta_noise3f(xs, (float)y, (float)z, 0);
                if ((double)xs == d + sh) {
                    nf_exact++;
                    assert_true(n1f == n0f);
                } else {
                    nf_inexact++;
                    nf_inexact_diff += n1f != n0f;
                }
            }
        }
    }
    printf("[stability] period-289 shifts of dyadic points: double exact %ld (all equal bit for "
           "bit), not representable %ld; float exact %ld (all equal), not representable %ld "
           "(%ld differ)\n", nd_exact, nd_inexact, nf_exact, nf_inexact, nf_inexact_diff);
    assert_true(nf_exact > 0 && nf_inexact > 0 && nf_inexact_diff > 0);
}

/* The same through a program: a noise texture with a large offset (within
 * the documented [-1e6, 1e6]) is the same texture in double as with the
 * offset re-centred, but not in float; re-centring the offset restores the
 * float evaluation. */
static void test_offset_recentring(void **state)
{
    static const double offs[] = { 0, 289.0 * 35, 289.0 * 346, 289.0 * 3460, 289.0 * 3460 + 0.3 };
    enum { N = 256 };
    double x[N], y[N], z[N], v0[N], v1[N];
    float xf[N], yf[N], zf[N], vf[N];
    size_t oi;
    int i;
    uint64_t rng = 77;
    (void)state;
    for (i = 0; i < N; i++) {
        x[i] = test_rng_range(&rng, -1, 1);
        y[i] = test_rng_range(&rng, -1, 1);
        z[i] = test_rng_range(&rng, -1, 1);
        xf[i] = (float)x[i];
        yf[i] = (float)y[i];
        zf[i] = (float)z[i];
        x[i] = (double)xf[i];
        y[i] = (double)yf[i];
        z[i] = (double)zf[i];
    }
    for (oi = 0; oi < sizeof(offs) / sizeof(offs[0]); oi++) {
        double off = offs[oi], err_raw = 0, err_rec = 0;
        int pass;
        for (pass = 0; pass < 2; pass++) {
            ta_scene *s = NULL;
            ta_effect *b;
            ta_prog *p;
            double o = pass ? recentre(off) : off;
            assert_int_equal(ta_scene_create(&s, NULL), 0);
            b = add(s, "noise");
            setf(b, "scale", 2);
            setv(b, "offset", o, 0.5, -o);
            p = build(s);
            assert_int_equal(ta_eval(p, 0, N, x, y, z, NULL, NULL, NULL, pass ? v1 : v0), 0);
            assert_int_equal(ta_evalf(p, 0, N, xf, yf, zf, NULL, NULL, NULL, vf), 0);
            for (i = 0; i < N; i++) {
                double e = fabs((double)vf[i] - (pass ? v1[i] : v0[i]));
                if (pass)
                    err_rec = e > err_rec ? e : err_rec;
                else
                    err_raw = e > err_raw ? e : err_raw;
            }
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
        }
        /* 2 P + off is exact in double whenever off is an integer (2P is) */
        if (off == floor(off)) {
            for (i = 0; i < N; i++)
                assert_true(v0[i] == v1[i]);
        } else {
            for (i = 0; i < N; i++)
                assert_near(v0[i], v1[i], 0);
        }
        printf("[stability] noise offset %-10.1f float error %.2e, re-centred to %6.1f: %.2e\n",
               off, err_raw, recentre(off), err_rec);
        assert_true(err_rec <= 1e-5);
        assert_true(err_raw <= NOISE_LIP * (fabs(off) + 3) * EPS24 * 2 + FLOAT_ARITH);
        if (fabs(off) > 1e5)
            assert_true(err_raw > 1e-3); /* the float loss is real at this magnitude */
    }
}

/* ---- 2. degenerate motions ---------------------------------------------- */

static void check_moves_to(const ta_prog *p, const double P[3], const double Pm[3], double tol,
                           const char *what)
{
    static const double ts[] = { 0, 0.25, 1 };
    size_t i;
    for (i = 0; i < 3; i++) {
        double v = value1(p, ts[i], P[0], P[1], P[2]), e = probe(Pm);
        assert_true(isfinite(v));
        if (!(fabs(v - e) <= tol)) {
            print_error("%s: at (%g %g %g) t %g: value %.17g, expected %.17g (point (%g %g %g))\n",
                        what, P[0], P[1], P[2], ts[i], v, e, Pm[0], Pm[1], Pm[2]);
            fail();
        }
    }
}

/* A scene of one motion (returned in *out) and the probe base. */
static void motion_prog(const char *name, ta_effect **out, ta_scene **ps)
{
    assert_int_equal(ta_scene_create(ps, NULL), 0);
    *out = add(*ps, name);
    add_probe(*ps);
}

static void test_attractor_degenerate(void **state)
{
    static const char *const falloffs[] = { "gaussian", "inverse", "constant" };
    static const double strengths[] = { 0.5, -100, 100, 0 };
    const double c[3] = { 0.3, -0.2, 0.5 };
    size_t fi, si;
    (void)state;
    for (fi = 0; fi < 3; fi++) {
        for (si = 0; si < 4; si++) {
            ta_scene *s;
            ta_effect *a;
            ta_prog *p;
            double P[3], Pm[3];
            int k;
            /* sphere of radius 0 (a point): the centre does not move */
            motion_prog("attractor", &a, &s);
            sete(a, "shape", "sphere");
            sete(a, "falloff", falloffs[fi]);
            setv(a, "center", c[0], c[1], c[2]);
            setf(a, "radius", 0);
            setf(a, "strength", strengths[si]);
            setf(a, "width", 1e-6);
            p = build(s);
            check_moves_to(p, c, c, 0, "sphere r=0 at centre");
            ta_prog_destroy(&p);
            /* a solid sphere: its inside does not move */
            setf(a, "radius", 0.25);
            setf(a, "width", 0.5);
            p = build(s);
            check_moves_to(p, c, c, 0, "sphere at centre");
            for (k = 0; k < 3; k++)
                P[k] = c[k] + (k == 1 ? 0.2 : 0.05);
            check_moves_to(p, P, P, 0, "inside the sphere");
            ta_prog_destroy(&p);
            /* line: points on it do not move */
            sete(a, "shape", "line");
            setv(a, "direction", 0, 2, 0);
            p = build(s);
            P[0] = c[0];
            P[1] = c[1] + 0.7;
            P[2] = c[2];
            check_moves_to(p, P, P, 0, "on the line");
            check_moves_to(p, c, c, 0, "line at centre");
            ta_prog_destroy(&p);
            /* segment: its start does not move; a zero direction is the point */
            sete(a, "shape", "segment");
            setv(a, "direction", 0.5, 0.25, 0);
            p = build(s);
            check_moves_to(p, c, c, 0, "segment start");
            for (k = 0; k < 3; k++)
                P[k] = c[k] + 0.5 * (k == 0 ? 0.5 : k == 1 ? 0.25 : 0);
            check_moves_to(p, P, P, 1e-15, "segment middle"); /* measured 1.11e-16 */
            ta_prog_destroy(&p);
            setv(a, "direction", 0, 0, 0);
            p = build(s);
            check_moves_to(p, c, c, 0, "zero segment at its point");
            ta_prog_destroy(&p);
            /* ring: the centre (on the axis) does not move; on the axis C = centre */
            sete(a, "shape", "ring");
            setv(a, "direction", 0, 0, 3);
            setf(a, "radius", 0.5);
            p = build(s);
            check_moves_to(p, c, c, 0, "ring centre");
            {
                double u[3] = { 0, 0, 0.4 }, d2, g;
                for (k = 0; k < 3; k++)
                    P[k] = c[k] + u[k];
                for (k = 0; k < 3; k++)
                    u[k] = P[k] - c[k];
                d2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
                g = strengths[si] * (fi == 0 ? exp(-d2 / 0.25) : fi == 1 ? 1 / (1 + d2 / 0.25) : 1);
                for (k = 0; k < 3; k++)
                    Pm[k] = P[k] + u[k] * g;
                check_moves_to(p, P, Pm, 0, "ring axis");
            }
            ta_prog_destroy(&p);
            /* ring of radius 0 is the point: its centre does not move */
            setf(a, "radius", 0);
            p = build(s);
            check_moves_to(p, c, c, 0, "ring r=0 centre");
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
        }
    }
    /* strength 0: nothing moves, whatever the shape, radius and point */
    {
        static const char *const shapes[] = { "sphere", "line", "segment", "ring" };
        uint64_t rng = 99;
        size_t sh;
        for (sh = 0; sh < 4; sh++) {
            ta_scene *s;
            ta_effect *a;
            ta_prog *p;
            int i;
            motion_prog("attractor", &a, &s);
            sete(a, "shape", shapes[sh]);
            setf(a, "strength", 0);
            setf(a, "radius", 0);
            setf(a, "width", 1e-6);
            setv(a, "direction", 1e-300, 0, 0);
            p = build(s);
            for (i = 0; i < 64; i++) {
                double P[3];
                int k;
                for (k = 0; k < 3; k++)
                    P[k] = i < 8 ? (double)((i >> k) & 1) : test_rng_range(&rng, -3, 3);
                check_moves_to(p, P, P, 0, "strength 0");
            }
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
        }
    }
}

static void test_paths_degenerate(void **state)
{
    uint64_t rng = 4242;
    int i;
    (void)state;
    for (i = 0; i < 32; i++) {
        double P[3], Pm[3];
        int k;
        ta_scene *s;
        ta_effect *m;
        ta_prog *p;
        for (k = 0; k < 3; k++)
            P[k] = i == 0 ? 0 : test_rng_range(&rng, -2, 2);
        /* helix of radius 0 and no rise: still */
        motion_prog("helix", &m, &s);
        setf(m, "radius", 0);
        setf(m, "rise", 0);
        p = build(s);
        check_moves_to(p, P, P, 0, "helix radius 0");
        ta_prog_destroy(&p);
        /* periods 0: only the rise moves it, along the (default) axis y */
        setf(m, "radius", 0.3);
        setf(m, "periods", 0);
        setf(m, "rise", 0.75);
        p = build(s);
        {
            double t = 0.25;
            double v = value1(p, t, P[0], P[1], P[2]);
            Pm[0] = P[0];
            Pm[1] = P[1] + 0.75 * t;
            Pm[2] = P[2];
            assert_true(v == probe(Pm));
        }
        ta_prog_destroy(&p);
        /* a zero axis is the default axis */
        {
            ta_prog *p0;
            double v0, v1;
            setf(m, "periods", 1.5);
            p0 = build(s);
            setv(m, "axis", 0, 0, 0);
            p = build(s);
            v0 = value1(p0, 0.6, P[0], P[1], P[2]);
            v1 = value1(p, 0.6, P[0], P[1], P[2]);
            assert_true(v0 == v1);
            ta_prog_destroy(&p0);
            ta_prog_destroy(&p);
        }
        ta_scene_destroy(&s);

        /* cycloid of radius 0 and no rise: still; periods 0: a constant shift */
        motion_prog("cycloid", &m, &s);
        setf(m, "radius_x", 0);
        setf(m, "radius_y", 0);
        setf(m, "rise", 0);
        p = build(s);
        check_moves_to(p, P, P, 0, "cycloid radius 0");
        ta_prog_destroy(&p);
        setf(m, "radius_x", 0.05);
        setf(m, "radius_y", 0.05);
        setf(m, "phase_y", 2);
        setf(m, "periods", 0);
        setf(m, "rise", 0);
        p = build(s);
        Pm[0] = P[0] - 0.05 * (1 - 0.2);
        Pm[1] = P[1] - 0.05 * 2;
        Pm[2] = P[2];
        check_moves_to(p, P, Pm, 0, "cycloid periods 0");
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);

        /* spiral: the centre stays put whatever the turns and drift; turns 0 and
         * drift 0 move nothing */
        motion_prog("spiral", &m, &s);
        setv(m, "center", 0.25, -0.5, 0.125);
        setf(m, "turns", 1000);
        setf(m, "drift", 10);
        setf(m, "radius", 1e-6);
        p = build(s);
        {
            double cc[3] = { 0.25, -0.5, 0.125 + P[2] };
            check_moves_to(p, cc, cc, 0, "spiral axis");
        }
        ta_prog_destroy(&p);
        setf(m, "turns", 0);
        setf(m, "drift", 0);
        p = build(s);
        check_moves_to(p, P, P, 0, "spiral turns 0");
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);

        /* lens: the centre stays, strength 0 moves nothing */
        motion_prog("lens", &m, &s);
        setv(m, "center", 0.5, 0.5, 0);
        setf(m, "strength", 100);
        p = build(s);
        {
            double cc[3] = { 0.5, 0.5, 0 };
            check_moves_to(p, cc, cc, 0, "lens centre");
        }
        ta_prog_destroy(&p);
        setf(m, "strength", 0);
        p = build(s);
        check_moves_to(p, P, P, 0, "lens strength 0");
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);

        /* linear: speed 0 or a zero direction move nothing */
        motion_prog("linear", &m, &s);
        setf(m, "speed", 0);
        p = build(s);
        check_moves_to(p, P, P, 0, "linear speed 0");
        ta_prog_destroy(&p);
        setf(m, "speed", 1e6);
        setv(m, "direction", 0, 0, 0);
        p = build(s);
        check_moves_to(p, P, P, 0, "linear direction 0");
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);

        /* perturb: amplitude 0 moves nothing, any noise kind */
        {
            static const char *const kinds[] = { "noise", "vector", "turbulence" };
            size_t ki;
            for (ki = 0; ki < 3; ki++) {
                motion_prog("perturb", &m, &s);
                sete(m, "noise", kinds[ki]);
                setf(m, "amplitude", 0);
                setf(m, "evolve", ki);
                p = build(s);
                check_moves_to(p, P, P, 0, "perturb amplitude 0");
                ta_prog_destroy(&p);
                ta_scene_destroy(&s);
            }
        }
    }
    /* radii that would divide by zero are out of range */
    {
        ta_scene *s;
        ta_effect *m;
        struct ta_error err;
        motion_prog("spiral", &m, &s);
        assert_int_equal(ta_effect_set_float(m, "radius", 0, &err), TA_ERR_RANGE);
        ta_scene_destroy(&s);
        motion_prog("lens", &m, &s);
        assert_int_equal(ta_effect_set_float(m, "radius", 0, &err), TA_ERR_RANGE);
        ta_scene_destroy(&s);
        motion_prog("attractor", &m, &s);
        assert_int_equal(ta_effect_set_float(m, "width", 0, &err), TA_ERR_RANGE);
        ta_scene_destroy(&s);
    }
}

/* ---- 3. spline overshoot ------------------------------------------------ */

static double grey_max(enum ta_palette_interp in, size_t n, const double (*c)[3], double *arg,
                       double *mn)
{
    double best = -1e300, lo = 1e300;
    int i;
    for (i = 0; i <= 30000; i++) {
        double v = i / 30000.0, r[3];
        assert_int_equal(ta_palette_eval(in, v, n, c, r), 0);
        if (r[0] > best) {
            best = r[0];
            *arg = v;
        }
        if (r[0] < lo)
            lo = r[0];
    }
    *mn = lo;
    return best;
}

static void test_spline_overshoot(void **state)
{
    static const double up[3][3] = { { 0, 0, 0 }, { 1, 1, 1 }, { 1, 1, 1 } };
    static const double down[3][3] = { { 1, 1, 1 }, { 0, 0, 0 }, { 0, 0, 0 } };
    static const double bump[4][3] = { { 0, 0, 0 }, { 1, 1, 1 }, { 1, 1, 1 }, { 0, 0, 0 } };
    double arg = 0, mn = 0, mx, r[3];
    uint64_t rng = 31337;
    int trial;
    (void)state;
    /* [0, 1, 1]: the tangent at the middle colour carries the curve above 1:
     * 1 + 2/27 at value 2/3 (t = 1/3 of the second segment) */
    mx = grey_max(TA_PALETTE_CATMULL_ROM, 3, up, &arg, &mn);
    assert_near(mx, 29.0 / 27.0, 2e-15); /* measured 2.22e-16 */
    assert_near(arg, 2.0 / 3.0, 0);
    assert_int_equal(ta_palette_eval(TA_PALETTE_CATMULL_ROM, 2.0 / 3.0, 3, up, r), 0);
    assert_near(r[0], 29.0 / 27.0, 1e-15);
    assert_true(mn >= 0);
    mx = grey_max(TA_PALETTE_CATMULL_ROM, 3, down, &arg, &mn);
    assert_near(mn, -2.0 / 27.0, 0);
    /* [0, 1, 1, 0]: both outer knots pull: the largest overshoot, 1/8 */
    mx = grey_max(TA_PALETTE_CATMULL_ROM, 4, bump, &arg, &mn);
    assert_true(mx == 1.125 && arg == 0.5);
    printf("[stability] catmull-rom overshoot: [0,1,1] max %.6f at %.4f (29/27), [0,1,1,0] "
           "max %.6f at %.4f (9/8); linear stays in the hull\n",
           29.0 / 27.0, 2.0 / 3.0, mx, arg);
    mx = grey_max(TA_PALETTE_LINEAR, 4, bump, &arg, &mn);
    assert_true(mx == 1 && mn == 0);
    /* the bound: catmull-rom stays within (hi - lo)/8 of the hull, per channel
     * (its negative weights sum to at most t(1-t)/2); linear within the hull */
    for (trial = 0; trial < 400; trial++) {
        double col[TA_PALETTE_MAX][3], lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
        size_t n = 1 + test_rng_next(&rng) % TA_PALETTE_MAX, k;
        int i, ch;
        for (k = 0; k < n; k++)
            for (ch = 0; ch < 3; ch++) {
                col[k][ch] = (test_rng_next(&rng) & 1) ? test_rng_range(&rng, 0, 64)
                                                      : (double)(test_rng_next(&rng) & 1);
                lo[ch] = col[k][ch] < lo[ch] ? col[k][ch] : lo[ch];
                hi[ch] = col[k][ch] > hi[ch] ? col[k][ch] : hi[ch];
            }
        for (i = 0; i <= 2000; i++) {
            double v = i / 2000.0, rc[3], rl[3];
            assert_int_equal(ta_palette_eval(TA_PALETTE_CATMULL_ROM, v, n,
                                             (const double (*)[3])col, rc), 0);
            assert_int_equal(ta_palette_eval(TA_PALETTE_LINEAR, v, n, (const double (*)[3])col, rl),
                             0);
            for (ch = 0; ch < 3; ch++) {
                /* no rounding slack: measured never beyond (catmull-rom
                 * reaches d/8 exactly) */
                double d = hi[ch] - lo[ch];
                assert_true(rc[ch] >= lo[ch] - d / 8 && rc[ch] <= hi[ch] + d / 8);
                assert_true(rl[ch] >= lo[ch] && rl[ch] <= hi[ch]);
            }
        }
    }
    /* The effects do not clamp colours: palette through a program */
    {
        ta_scene *s;
        ta_effect *sc, *pal;
        ta_prog *p;
        double rgb[3], v;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        add(s, "noise");
        sc = add(s, "scale");
        setf(sc, "factor", 0);
        setf(sc, "offset", 2.0 / 3.0);
        pal = add(s, "palette");
        assert_int_equal(ta_effect_set_colors(pal, "colors", 3, up, NULL), 0);
        p = build(s);
        eval1(p, 0.5, 0.3, 0.2, 0.1, rgb, &v);
        assert_near(rgb[0], 29.0 / 27.0, 1e-15);
        ta_prog_destroy(&p);
        /* a value above 1 is clamped by the spline (the last colour), the
         * colour itself is not */
        setf(sc, "offset", 7);
        p = build(s);
        eval1(p, 0.5, 0.3, 0.2, 0.1, rgb, &v);
        assert_true(v == 7 && rgb[0] == 1);
        ta_prog_destroy(&p);
        /* hermite: tension above 1 overshoots: [0,1,0] at tension 4 reaches
         * 28/27 at value 1/3 (t = 2/3 of the first segment) */
        pal = add(s, "hermite");
        {
            static const double tri[3][3] = { { 0, 0, 0 }, { 1, 1, 1 }, { 0, 0, 0 } };
            double best = -1;
            int i;
            assert_int_equal(ta_effect_set_colors(pal, "colors", 3, tri, NULL), 0);
            setf(pal, "tension", 4);
            for (i = 0; i <= 300; i++) {
                setf(sc, "offset", i / 300.0);
                p = build(s);
                eval1(p, 0, 0.3, 0.2, 0.1, rgb, &v);
                best = rgb[0] > best ? rgb[0] : best;
                ta_prog_destroy(&p);
            }
            assert_near(best, 28.0 / 27.0, 0);
            /* tension 0: flat tangents, no overshoot */
            setf(pal, "tension", 0);
            best = -1;
            for (i = 0; i <= 300; i++) {
                setf(sc, "offset", i / 300.0);
                p = build(s);
                eval1(p, 0, 0.3, 0.2, 0.1, rgb, &v);
                best = rgb[0] > best ? rgb[0] : best;
                ta_prog_destroy(&p);
            }
            assert_true(best <= 1);
        }
        ta_scene_destroy(&s);
    }
    /* palettes, `between: spline`: the catmull-rom over the palettes
     * overshoots over time the same way: 29/27 at ntime 2/3 for the one-colour
     * palettes 0, 1, 1; mix stays within them */
    {
        static const double k0[1][3] = { { 0, 0, 0 } }, k1[1][3] = { { 1, 1, 1 } };
        ta_scene *s;
        ta_effect *pal;
        ta_prog *p;
        double rgb[3], v, best = -1;
        int i;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        add(s, "noise");
        pal = add(s, "palettes");
        assert_int_equal(ta_effect_set_colors(pal, "palette1", 1, k0, NULL), 0);
        assert_int_equal(ta_effect_set_colors(pal, "palette2", 1, k1, NULL), 0);
        assert_int_equal(ta_effect_set_colors(pal, "palette3", 1, k1, NULL), 0);
        sete(pal, "between", "spline");
        p = build(s);
        eval1(p, 2.0 / 3.0, 0.3, 0.2, 0.1, rgb, &v);
        assert_near(rgb[0], 29.0 / 27.0, 1e-15);
        ta_prog_destroy(&p);
        sete(pal, "between", "mix");
        p = build(s);
        for (i = 0; i <= 300; i++) {
            eval1(p, i / 300.0, 0.3, 0.2, 0.1, rgb, &v);
            best = rgb[0] > best ? rgb[0] : best;
        }
        assert_true(best == 1);
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    printf("[stability] colour maps do not clamp: palette/palettes overshoot by up to 1/8 of "
           "the channel range (catmull-rom), hermite by up to tension/4 of it; values are "
           "clamped to [0,1] by the spline\n");
}

static void test_single_and_identical(void **state)
{
    static const double one[1][3] = { { 0.2, 0.4, 0.6 } };
    static const double vals[] = { -10, -0.5, 0, 0.3, 0.5, 1, 1.5, 10, 1e300, -1e300 };
    double same[9][3];
    size_t i, k;
    (void)state;
    for (k = 0; k < 9; k++) {
        same[k][0] = 0.2;
        same[k][1] = 0.4;
        same[k][2] = 0.6;
    }
    for (i = 0; i < sizeof(vals) / sizeof(vals[0]); i++) {
        double r[3];
        int ch;
        assert_int_equal(ta_palette_eval(TA_PALETTE_CATMULL_ROM, vals[i], 1, one, r), 0);
        for (ch = 0; ch < 3; ch++)
            assert_true(r[ch] == one[0][ch]);
        for (k = 2; k <= 9; k++) {
            assert_int_equal(ta_palette_eval(TA_PALETTE_CATMULL_ROM, vals[i], k,
                                             (const double (*)[3])same, r), 0);
            for (ch = 0; ch < 3; ch++)
                assert_near(r[ch], one[0][ch], 4 * DBL_EPSILON);
            assert_int_equal(ta_palette_eval(TA_PALETTE_LINEAR, vals[i], k,
                                             (const double (*)[3])same, r), 0);
            for (ch = 0; ch < 3; ch++)
                assert_near(r[ch], one[0][ch], 0);
        }
    }
    /* through the effects: palette of one colour, palettes of identical
     * palettes, hermite of identical colours: that colour everywhere, any time */
    {
        static const char *const maps[] = { "palette", "palettes", "hermite" };
        size_t mi;
        for (mi = 0; mi < 3; mi++) {
            ta_scene *s;
            ta_effect *c, *sc;
            ta_prog *p;
            size_t vi;
            assert_int_equal(ta_scene_create(&s, NULL), 0);
            add(s, "turbulence");
            sc = add(s, "scale");
            c = add(s, maps[mi]);
            if (mi == 0) {
                assert_int_equal(ta_effect_set_colors(c, "colors", 1, one, NULL), 0);
            } else if (mi == 1) {
                assert_int_equal(ta_effect_set_colors(c, "palette1", 5, (const double (*)[3])same, NULL), 0);
                assert_int_equal(ta_effect_set_colors(c, "palette2", 5, (const double (*)[3])same, NULL), 0);
                assert_int_equal(ta_effect_set_colors(c, "palette3", 5, (const double (*)[3])same, NULL), 0);
                sete(c, "between", "spline");
            } else {
                assert_int_equal(ta_effect_set_colors(c, "colors", 7, (const double (*)[3])same, NULL), 0);
                setf(c, "tension", 4);
            }
            for (vi = 0; vi < 6; vi++) {
                double rgb[3], v;
                int ch, ti;
                setf(sc, "factor", vals[vi]);
                setf(sc, "offset", vals[vi]);
                p = build(s);
                for (ti = 0; ti < 3; ti++) {
                    eval1(p, ti * 0.5, 0.3, -0.7, 0.1, rgb, &v);
                    for (ch = 0; ch < 3; ch++) {
                        if (mi == 0)
                            assert_true(rgb[ch] == one[0][ch]);
                        else
                            /* measured 1.11e-16 = DBL_EPSILON / 2 */
                            assert_near(rgb[ch], one[0][ch], 5 * DBL_EPSILON);
                    }
                }
                ta_prog_destroy(&p);
            }
            ta_scene_destroy(&s);
        }
    }
}

/* ---- 4. ntime outside [0,1] --------------------------------------------- */

static void make_timefn(int kind, struct ta_timefn *f)
{
    ta_timefn_default(f);
    f->kind = (enum ta_timefn_kind)kind;
    f->p = 2.5;
    if (kind == TA_TIMEFN_PIECEWISE) {
        f->npoints = 4;
        f->t[1] = 0.25;
        f->y[1] = 0.75;
        f->t[2] = 0.5;
        f->y[2] = 0.125;
        f->t[3] = 1;
        f->y[3] = 0.5;
    }
}

static int check_all_finite(const ta_prog *p, double t, const char *what)
{
    enum { G = 9, N = G * G * 2 };
    double x[N], y[N], z[N], r[N], g[N], b[N], v[N];
    int i, j, k, n = 0;
    for (k = 0; k < 2; k++)
        for (j = 0; j < G; j++)
            for (i = 0; i < G; i++, n++) {
                x[n] = -1 + i * 0.25;
                y[n] = -1 + j * 0.25;
                z[n] = k ? 0.37 : 0;
            }
    assert_int_equal(ta_eval(p, t, N, x, y, z, r, g, b, v), 0);
    for (i = 0; i < N; i++) {
        if (!(isfinite(r[i]) && isfinite(g[i]) && isfinite(b[i]) && isfinite(v[i]))) {
            print_error("%s: ntime %g point (%g %g %g): value %g colour %g %g %g\n", what, t,
                        x[i], y[i], z[i], v[i], r[i], g[i], b[i]);
            return 0;
        }
    }
    return 1;
}

static void test_ntime_outside(void **state)
{
    static const double outside[] = { -10, -0.5, 1.5, 10 };
    int kind;
    size_t i;
    (void)state;
    /* time functions clamp */
    for (kind = 0; kind < TA_TIMEFN_KIND_COUNT; kind++) {
        struct ta_timefn f;
        ta_scene *s;
        ta_effect *b;
        ta_prog *p;
        struct ta_binding bd;
        make_timefn(kind, &f);
        assert_int_equal(ta_timefn_check(&f, NULL), 0);
        for (i = 0; i < 4; i++) {
            double t = outside[i];
            assert_true(ta_timefn_eval(&f, t) == ta_timefn_eval(&f, t < 0 ? 0 : 1));
        }
        /* through a program: bound parameters freeze outside [0,1] */
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        b = add(s, "fbm");
        bd.a = 2;
        bd.b = 3;
        bd.f = f;
        assert_int_equal(ta_effect_bind(b, "scale", &bd, NULL), 0);
        bd.a = 0.5;
        bd.b = 0.25;
        assert_int_equal(ta_effect_bind(b, "gain", &bd, NULL), 0);
        p = build(s);
        for (i = 0; i < 4; i++) {
            double t = outside[i];
            assert_true(value1(p, t, 0.3, -0.6, 0.2) == value1(p, t < 0 ? 0 : 1, 0.3, -0.6, 0.2));
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    /* paths extrapolate: linear, helix; evolve extrapolates too */
    {
        ta_scene *s;
        ta_effect *m;
        ta_prog *p;
        motion_prog("linear", &m, &s);
        setv(m, "direction", 1, 0, 0);
        setf(m, "speed", 1);
        p = build(s);
        for (i = 0; i < 4; i++) {
            double t = outside[i], P[3] = { 0.3, -0.6, 0.2 }, Pm[3] = { 0.3 + t, -0.6, 0.2 };
            assert_true(value1(p, t, P[0], P[1], P[2]) == probe(Pm));
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);

        motion_prog("helix", &m, &s);
        setf(m, "radius", 0.1);
        setf(m, "periods", 1);
        setf(m, "rise", 1);
        p = build(s);
        for (i = 0; i < 4; i++) {
            double t = outside[i], th = 6.283185307179586 * t;
            /* e1 = x, e2 = -z for the axis y */
            double Pm[3] = { 0.3 + 0.1 * (cos(th) - 1), -0.6 + t, 0.2 - 0.1 * sin(th) };
            assert_near(value1(p, t, 0.3, -0.6, 0.2), probe(Pm), 0);
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);

        assert_int_equal(ta_scene_create(&s, NULL), 0);
        m = add(s, "noise");
        setf(m, "scale", 1);
        setf(m, "evolve", 3);
        p = build(s);
        for (i = 0; i < 4; i++) {
            double t = outside[i];
            assert_true(value1(p, t, 0.3, -0.6, 0.2) == ta_noise4(0.3, -0.6, 0.2, 3 * t, 0, 0));
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    /* looping scenes: everything is periodic in ntime with period 1 */
    {
        ta_scene *s;
        ta_effect *m;
        ta_prog *p;
        struct ta_scene_settings st;
        struct ta_binding bd;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        ta_scene_settings_default(&st);
        st.loop = 1;
        assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
        m = add(s, "helix");
        setf(m, "periods", 2);
        m = add(s, "fbm");
        setf(m, "evolve", 2);
        bd.a = 0.3;
        bd.b = 0.4;
        make_timefn(TA_TIMEFN_EASE_IN, &bd.f);
        assert_int_equal(ta_effect_bind(m, "gain", &bd, NULL), 0);
        p = build(s);
        for (i = 0; i < 4; i++) {
            double t = outside[i], t0 = t - floor(t);
            /* measured 5.55e-16 */
            assert_near(value1(p, t, 0.3, -0.6, 0.2), value1(p, t0, 0.3, -0.6, 0.2), 5e-15);
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    /* non-finite ntime is refused */
    {
        ta_scene *s;
        ta_prog *p, *q = NULL;
        double x = 0, r;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        add(s, "noise");
        p = build(s);
        assert_int_equal(ta_eval(p, (double)NAN, 1, &x, &x, &x, &r, &r, &r, NULL), TA_ERR_INVAL);
        assert_int_equal(ta_eval(p, (double)INFINITY, 1, &x, &x, &x, &r, &r, &r, NULL), TA_ERR_INVAL);
        assert_int_equal(ta_prog_fold(&q, p, -(double)INFINITY, NULL), TA_ERR_INVAL);
        assert_null(q);
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
}

/* Every effect at its defaults (with a base texture when it is not one),
 * looping or not, and every preset: finite at ntime outside [0,1], and the
 * program folded at that ntime agrees. */
static void test_ntime_outside_every_effect(void **state)
{
    static const double ts[] = { -10, -0.5, 0, 1, 1.5, 10 };
    size_t ei, pi, ti;
    int loop, bad = 0;
    (void)state;
    for (ei = 0; ei < ta_effect_count(); ei++) {
        const struct ta_effect_info *info = ta_effect_info_get(ei);
        for (loop = 0; loop < 2; loop++) {
            ta_scene *s;
            ta_prog *p;
            struct ta_scene_settings st;
            assert_int_equal(ta_scene_create(&s, NULL), 0);
            ta_scene_settings_default(&st);
            st.loop = loop;
            assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
            add(s, info->name);
            if (info->kind != TA_EFFECT_BASE)
                add(s, "fbm");
            p = build(s);
            for (ti = 0; ti < sizeof(ts) / sizeof(ts[0]); ti++) {
                ta_prog *q = NULL;
                double x = 0.3, y = -0.4, z = 0.5, v0, v1, rgb[3];
                char what[96];
                snprintf(what, sizeof(what), "effect %s%s", info->name, loop ? " (loop)" : "");
                bad += !check_all_finite(p, ts[ti], what);
                assert_int_equal(ta_prog_fold(&q, p, ts[ti], NULL), 0);
                eval1(p, ts[ti], x, y, z, rgb, &v0);
                eval1(q, 0.5, x, y, z, rgb, &v1);
                assert_near(v0, v1, 0);
                ta_prog_destroy(&q);
            }
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
        }
    }
    for (pi = 0; pi < ta_preset_count(); pi++) {
        ta_scene *s = NULL;
        ta_prog *p;
        struct ta_error err;
        assert_int_equal(ta_scene_load_preset(&s, ta_preset_name(pi), NULL, &err), 0);
        p = build(s);
        for (ti = 0; ti < sizeof(ts) / sizeof(ts[0]); ti++) {
            char what[96];
            snprintf(what, sizeof(what), "preset %s", ta_preset_name(pi));
            bad += !check_all_finite(p, ts[ti], what);
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    assert_int_equal(bad, 0);
}

/* ---- 5. NaN and infinities rejected ------------------------------------- */

static void test_nan_inf_setters(void **state)
{
    static const double bad[] = { (double)NAN, (double)INFINITY, -(double)INFINITY };
    size_t ei, pi, bi;
    long checked = 0;
    (void)state;
    for (ei = 0; ei < ta_effect_count(); ei++) {
        const struct ta_effect_info *info = ta_effect_info_get(ei);
        ta_scene *s;
        ta_effect *e;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        e = add(s, info->name);
        for (pi = 0; pi < info->nparams; pi++) {
            const struct ta_param_def *pd = &info->params[pi];
            for (bi = 0; bi < 3; bi++) {
                struct ta_error err;
                double before[3], after[3];
                memset(&err, 0, sizeof(err));
                switch (pd->type) {
                case TA_PARAM_FLOAT:
                case TA_PARAM_INT:
                case TA_PARAM_BOOL:
                    assert_int_equal(ta_effect_get_float(e, pd->key, &before[0]), 0);
                    assert_int_equal(ta_effect_set_float(e, pd->key, bad[bi], &err), TA_ERR_RANGE);
                    assert_int_equal(err.code, TA_ERR_RANGE);
                    assert_non_null(strstr(err.msg, pd->key));
                    assert_int_equal(ta_effect_get_float(e, pd->key, &after[0]), 0);
                    assert_memory_equal(before, after, sizeof(double));
                    checked++;
                    if (pd->type == TA_PARAM_FLOAT) {
                        struct ta_binding b;
                        b.a = pd->def[0];
                        b.b = 0;
                        ta_timefn_default(&b.f);
                        b.a = bad[bi];
                        assert_int_equal(ta_effect_bind(e, pd->key, &b, &err), TA_ERR_RANGE);
                        b.a = pd->def[0];
                        b.b = bad[bi];
                        assert_int_equal(ta_effect_bind(e, pd->key, &b, &err), TA_ERR_RANGE);
                        /* a + b overflowing to infinity */
                        b.a = DBL_MAX;
                        b.b = DBL_MAX;
                        assert_int_equal(ta_effect_bind(e, pd->key, &b, &err), TA_ERR_RANGE);
                        b.a = pd->def[0];
                        b.b = 0;
                        b.f.kind = TA_TIMEFN_POWER;
                        b.f.p = bad[bi];
                        assert_int_equal(ta_effect_bind(e, pd->key, &b, &err), TA_ERR_RANGE);
                        b.f.kind = TA_TIMEFN_PIECEWISE;
                        b.f.p = 1;
                        b.f.y[1] = bad[bi];
                        assert_int_equal(ta_effect_bind(e, pd->key, &b, &err), TA_ERR_RANGE);
                        b.f.y[1] = 1;
                        b.f.t[1] = bad[bi];
                        assert_int_equal(ta_effect_bind(e, pd->key, &b, &err), TA_ERR_RANGE);
                        assert_int_equal(ta_effect_get_float(e, pd->key, &after[0]), 0);
                        assert_memory_equal(before, after, sizeof(double));
                        checked += 6;
                    }
                    break;
                case TA_PARAM_VEC3: {
                    int k;
                    assert_int_equal(ta_effect_get_vec3(e, pd->key, before), 0);
                    for (k = 0; k < 3; k++) {
                        double v[3];
                        memcpy(v, before, sizeof(v));
                        v[k] = bad[bi];
                        assert_int_equal(ta_effect_set_vec3(e, pd->key, v, &err), TA_ERR_RANGE);
                        assert_int_equal(ta_effect_get_vec3(e, pd->key, after), 0);
                        assert_memory_equal(before, after, sizeof(before));
                        checked++;
                    }
                    break;
                }
                case TA_PARAM_COLORS: {
                    double c[2][3] = { { 0.5, 0.5, 0.5 }, { 1, 1, 1 } };
                    size_t n = pd->max >= 2 ? 2 : 1;
                    c[n - 1][1] = bad[bi];
                    assert_int_equal(ta_effect_set_colors(e, pd->key, n, (const double (*)[3])c, &err),
                                     TA_ERR_RANGE);
                    checked++;
                    break;
                }
                case TA_PARAM_FLOATS: {
                    double l[2] = { 0.5, bad[bi] };
                    assert_int_equal(ta_effect_set_floats(e, pd->key, 2, l, &err), TA_ERR_RANGE);
                    checked++;
                    break;
                }
                case TA_PARAM_TIMEFN:
                case TA_PARAM_TIMEFNS: {
                    struct ta_timefn f;
                    ta_timefn_default(&f);
                    f.kind = TA_TIMEFN_POWER;
                    f.p = bad[bi];
                    if (pd->type == TA_PARAM_TIMEFN)
                        assert_int_equal(ta_effect_set_timefn(e, pd->key, &f, &err), TA_ERR_RANGE);
                    else
                        assert_int_equal(ta_effect_set_timefns(e, pd->key, 1, &f, &err), TA_ERR_RANGE);
                    checked++;
                    break;
                }
                default:
                    break;
                }
            }
        }
        ta_scene_destroy(&s);
    }
    printf("[stability] NaN/Inf through the setters: %ld calls, all TA_ERR_RANGE\n", checked);
}

static const char *section_of(enum ta_effect_kind k)
{
    switch (k) {
    case TA_EFFECT_BASE: return "base";
    case TA_EFFECT_MOTION: return "motions";
    case TA_EFFECT_SHAPE: return "shapes";
    default: return "color";
    }
}

/* Loads `line` as the parameter line of `effect`; checks the error code and
 * that the location is the column where `at` starts in the line. */
static void load_expect(const struct ta_effect_info *info, const char *line, const char *at,
                        int code)
{
    char text[512];
    ta_scene *s = (ta_scene *)1;
    struct ta_error err;
    int r, col;
    snprintf(text, sizeof(text), "texanim: 1\n%s:\n  - %s:\n      %s\n", section_of(info->kind),
             info->name, line);
    memset(&err, 0, sizeof(err));
    r = ta_scene_load_string(&s, text, strlen(text), "nan.yaml", NULL, &err);
    col = 6 + (int)(strstr(line, at) - line) + 1;
    if (r != code || err.line != 4 || err.col != col || strcmp(err.file, "nan.yaml") != 0 ||
        s != NULL) {
        print_error("%s: got %d at %s:%d:%d (%s), expected %d at line 4 col %d\n", line, r,
                    err.file, err.line, err.col, err.msg, code, col);
        fail();
    }
}

static void test_nan_inf_loader(void **state)
{
    static const char *const spell[] = { ".nan", ".NaN", ".NAN", ".inf", ".Inf", "-.inf",
                                         "+.inf", "-.Inf", "nan", "inf", "1e999", "-1e999" };
    size_t ei, pi, si;
    long checked = 0;
    (void)state;
    for (ei = 0; ei < ta_effect_count(); ei++) {
        const struct ta_effect_info *info = ta_effect_info_get(ei);
        for (pi = 0; pi < info->nparams; pi++) {
            const struct ta_param_def *pd = &info->params[pi];
            for (si = 0; si < sizeof(spell) / sizeof(spell[0]); si++) {
                char line[256];
                const char *v = spell[si];
                switch (pd->type) {
                case TA_PARAM_FLOAT:
                    snprintf(line, sizeof(line), "%s: {a: %s, b: 0}", pd->key, v);
                    load_expect(info, line, v, TA_ERR_RANGE);
                    snprintf(line, sizeof(line), "%s: {a: 0, b: %s, f: smoothstep}", pd->key, v);
                    load_expect(info, line, v, TA_ERR_RANGE);
                    snprintf(line, sizeof(line), "%s: {f: {kind: power, p: %s}}", pd->key, v);
                    load_expect(info, line, v, TA_ERR_RANGE);
                    checked += 3;
                    /* fall through */
                case TA_PARAM_INT:
                    snprintf(line, sizeof(line), "%s: %s", pd->key, v);
                    load_expect(info, line, v, TA_ERR_RANGE);
                    checked++;
                    break;
                case TA_PARAM_BOOL:
                    /* a boolean is true or false: a number-like text is a type error */
                    snprintf(line, sizeof(line), "%s: %s", pd->key, v);
                    load_expect(info, line, v, TA_ERR_TYPE);
                    checked++;
                    break;
                case TA_PARAM_VEC3: {
                    int k;
                    for (k = 0; k < 3; k++) {
                        snprintf(line, sizeof(line), "%s: [%s, %s, %s]", pd->key, k == 0 ? v : "0",
                                 k == 1 ? v : "0.5", k == 2 ? v : "1");
                        load_expect(info, line, v, TA_ERR_RANGE);
                        checked++;
                    }
                    break;
                }
                case TA_PARAM_COLORS:
                    snprintf(line, sizeof(line), "%s: [[0, 0, 0], [1, %s, 1]]", pd->key, v);
                    load_expect(info, line, v, TA_ERR_RANGE);
                    checked++;
                    break;
                case TA_PARAM_FLOATS:
                    snprintf(line, sizeof(line), "%s: [0.5, %s]", pd->key, v);
                    load_expect(info, line, v, TA_ERR_RANGE);
                    checked++;
                    break;
                case TA_PARAM_TIMEFNS:
                    snprintf(line, sizeof(line), "%s: [{kind: piecewise, points: [[0, 0], [1, %s]]}]",
                             pd->key, v);
                    load_expect(info, line, v, TA_ERR_RANGE);
                    checked++;
                    break;
                default:
                    break;
                }
            }
        }
    }
    printf("[stability] NaN/Inf through the loader: %ld scene files, all rejected with "
           "file:line:col of the value\n", checked);
}

/* ---- 6. the random sweep ------------------------------------------------ */

#define SW_MAXP 16

struct pval {
    int set;          /* recorded */
    double v[3];
    int bound;
    double a, b;
    int fkind;
    size_t ncol;
    double clo[3], chi[3]; /* per channel over the colours */
    double c0[3];          /* the first colour */
    size_t nlist;
};

struct inst {
    const struct ta_effect_info *info;
    struct pval p[SW_MAXP];
};

struct sweep_scene {
    int loop;
    size_t nm, nb, ns;
    int has_color;
    struct inst m[3], b[2], s[2], c;
};

static int pidx(const struct inst *in, const char *key)
{
    size_t i;
    for (i = 0; i < in->info->nparams; i++)
        if (!strcmp(in->info->params[i].key, key))
            return (int)i;
    return -1;
}

/* The interval a FLOAT parameter covers over time. */
static void prange(const struct inst *in, const char *key, double *lo, double *hi)
{
    int i = pidx(in, key);
    const struct pval *pv;
    assert_true(i >= 0);
    pv = &in->p[i];
    if (pv->bound) {
        *lo = pv->a < pv->a + pv->b ? pv->a : pv->a + pv->b;
        *hi = pv->a > pv->a + pv->b ? pv->a : pv->a + pv->b;
    } else {
        *lo = *hi = pv->v[0];
    }
}

static double rhi(const struct inst *in, const char *key)
{
    double lo, hi;
    prange(in, key, &lo, &hi);
    return hi;
}

static void imul(double alo, double ahi, double blo, double bhi, double *lo, double *hi)
{
    double c[4] = { alo * blo, alo * bhi, ahi * blo, ahi * bhi };
    int k;
    *lo = *hi = c[0];
    for (k = 1; k < 4; k++) {
        *lo = c[k] < *lo ? c[k] : *lo;
        *hi = c[k] > *hi ? c[k] : *hi;
    }
}

static double amp_of(double octaves, double gain)
{
    struct ta_fractal_params fp;
    ta_fractal_params_default(&fp);
    fp.octaves = octaves;
    fp.gain = gain;
    return ta_fractal_amplitude(&fp);
}

/* The documented range of a base term (before its weight). */
static void base_range(const struct inst *in, double *lo, double *hi)
{
    const char *n = in->info->name;
    *lo = 0;
    *hi = 1;
    if (!strcmp(n, "fbm")) {
        double h = 0.5 * rhi(in, "amplitude") * amp_of(rhi(in, "octaves"), rhi(in, "gain"));
        *lo = 0.5 - h;
        *hi = 0.5 + h;
    } else if (!strcmp(n, "turbulence")) {
        *hi = rhi(in, "amplitude") * amp_of(rhi(in, "octaves"), rhi(in, "gain"));
    } else if (!strcmp(n, "terrain")) {
        double sl, sh, h;
        prange(in, "sea_level", &sl, &sh);
        h = 0.5 * rhi(in, "altitude") *
            (amp_of(rhi(in, "octaves"), rhi(in, "gain")) + (fabs(sl) > fabs(sh) ? fabs(sl) : fabs(sh)));
        *lo = 0.5 - h;
        *hi = 0.5 + h;
    }
}

static void value_range(const struct sweep_scene *sc, double *lo, double *hi)
{
    size_t i;
    *lo = *hi = 0;
    for (i = 0; i < sc->nb; i++) {
        double bl, bh, wl, wh, tl, th;
        base_range(&sc->b[i], &bl, &bh);
        prange(&sc->b[i], "weight", &wl, &wh);
        imul(bl, bh, wl, wh, &tl, &th);
        *lo += tl;
        *hi += th;
    }
    for (i = 0; i < sc->ns; i++) {
        const char *n = sc->s[i].info->name;
        if (!strcmp(n, "scale")) {
            double fl, fh, ol, oh, tl, th;
            prange(&sc->s[i], "factor", &fl, &fh);
            prange(&sc->s[i], "offset", &ol, &oh);
            imul(*lo, *hi, fl, fh, &tl, &th);
            *lo = tl + ol;
            *hi = th + oh;
        } else {
            *lo = 0;
            *hi = 1;
        }
    }
}

static void color_range(const struct sweep_scene *sc, double vlo, double vhi, double lo[3],
                        double hi[3])
{
    const struct inst *c = &sc->c;
    int ch;
    for (ch = 0; ch < 3; ch++) {
        lo[ch] = vlo;
        hi[ch] = vhi;
    }
    if (!sc->has_color)
        return;
    if (!strcmp(c->info->name, "palette")) {
        const struct pval *pv = &c->p[pidx(c, "colors")];
        int cr = c->p[pidx(c, "interp")].v[0] == 0;
        for (ch = 0; ch < 3; ch++) {
            double d = pv->chi[ch] - pv->clo[ch];
            if (pv->ncol == 1) {
                lo[ch] = hi[ch] = pv->c0[ch];
            } else {
                lo[ch] = pv->clo[ch] - (cr ? d / 8 : 0);
                hi[ch] = pv->chi[ch] + (cr ? d / 8 : 0);
            }
        }
    } else if (!strcmp(c->info->name, "hermite")) {
        const struct pval *pv = &c->p[pidx(c, "colors")];
        double tn = rhi(c, "tension");
        for (ch = 0; ch < 3; ch++) {
            double d = pv->chi[ch] - pv->clo[ch];
            lo[ch] = pv->clo[ch] - tn * d / 4;
            hi[ch] = pv->chi[ch] + tn * d / 4;
        }
    } else { /* palettes */
        int between = (int)c->p[pidx(c, "between")].v[0];
        int cr = c->p[pidx(c, "interp")].v[0] == 0;
        size_t n = c->p[pidx(c, "palette1")].ncol;
        for (ch = 0; ch < 3; ch++) {
            double l = 1e300, h = -1e300, d, d1;
            int k;
            for (k = 0; k < 4; k++) {
                const struct pval *pv = &c->p[pidx(c, k == 0 ? "palette1" : k == 1 ? "palette2"
                                                     : k == 2 ? "palette3" : "palette4")];
                if (!pv->ncol)
                    continue;
                l = pv->clo[ch] < l ? pv->clo[ch] : l;
                h = pv->chi[ch] > h ? pv->chi[ch] : h;
            }
            d = h - l;
            d1 = between == 2 ? d / 8 : 0; /* the spline over the palettes */
            lo[ch] = l - d1;
            hi[ch] = h + d1;
            if (n > 1 && cr) {
                double d2 = (d + 2 * d1) / 8; /* the spline over the colours */
                lo[ch] -= d2;
                hi[ch] += d2;
            }
        }
    }
}

static double gen_real(uint64_t *s, double lo, double hi, double def)
{
    unsigned m = (unsigned)(test_rng_next(s) % 20);
    double v;
    if (m == 0)
        return lo;
    if (m == 1)
        return hi;
    if (m == 2)
        return def;
    if (m == 3)
        return lo <= 0 && hi >= 0 ? 0 : lo;
    if (m < 12) {
        v = test_rng_range(s, lo, hi);
    } else {
        /* a log-uniform magnitude, of a sign the range allows */
        int neg = hi <= 0 ? 1 : lo >= 0 ? 0 : (int)(test_rng_next(s) & 1);
        double mlo = neg ? (hi < 0 ? -hi : 0) : (lo > 0 ? lo : 0);
        double mhi = neg ? -lo : hi;
        if (mlo < 1e-6)
            mlo = mhi < 1e-6 ? mhi : 1e-6;
        if (!(mhi > mlo))
            v = neg ? -mhi : mhi;
        else
            v = exp(test_rng_range(s, log(mlo), log(mhi)));
        if (neg)
            v = -v;
    }
    return v < lo ? lo : v > hi ? hi : v;
}

static void gen_timefn(uint64_t *s, struct ta_timefn *f, int bijective)
{
    int kind = (int)(test_rng_next(s) % TA_TIMEFN_KIND_COUNT), k;
    ta_timefn_default(f);
    f->kind = (enum ta_timefn_kind)kind;
    if (kind == TA_TIMEFN_POWER)
        f->p = exp(test_rng_range(s, log(0.05), log(20)));
    if (kind == TA_TIMEFN_PIECEWISE) {
        int n = 2 + (int)(test_rng_next(s) % (TA_TIMEFN_MAX_POINTS - 1));
        double acc = 0, inc[TA_TIMEFN_MAX_POINTS];
        int down = (int)(test_rng_next(s) & 1);
        f->npoints = n;
        for (k = 0; k < n; k++)
            f->t[k] = k == n - 1 ? 1 : (k + (k ? test_rng_range(s, -0.4, 0.4) : 0)) / (n - 1);
        for (k = 1; k < n; k++) {
            inc[k] = test_rng_range(s, 0.1, 1);
            acc += inc[k];
        }
        f->y[0] = 0;
        for (k = 1; k < n; k++)
            f->y[k] = k == n - 1 ? 1 : f->y[k - 1] + inc[k] / acc;
        for (k = 0; k < n; k++) {
            if (!bijective)
                f->y[k] = test_rng_range(s, 0, 1);
            else if (down)
                f->y[k] = 1 - f->y[k];
        }
        if (bijective && down) {
            f->y[0] = 1;
            f->y[n - 1] = 0;
        }
    }
}

static void gen_colors(uint64_t *s, size_t n, double (*c)[3])
{
    unsigned mode = (unsigned)(test_rng_next(s) % 8);
    size_t k;
    int ch;
    for (k = 0; k < n; k++)
        for (ch = 0; ch < 3; ch++) {
            if (mode == 0 && k > 0)
                c[k][ch] = c[0][ch]; /* identical knots */
            else if (mode == 1)
                c[k][ch] = test_rng_range(s, 0, 64);
            else if (mode == 2)
                c[k][ch] = (double)(test_rng_next(s) % 2); /* extremes: most overshoot */
            else
                c[k][ch] = test_rng_range(s, 0, 1);
        }
}

static void record_colors(struct pval *pv, size_t n, const double (*c)[3])
{
    size_t k;
    int ch;
    pv->set = 1;
    pv->ncol = n;
    for (ch = 0; ch < 3; ch++) {
        pv->clo[ch] = 1e300;
        pv->chi[ch] = -1e300;
        pv->c0[ch] = n ? c[0][ch] : 0;
        for (k = 0; k < n; k++) {
            pv->clo[ch] = c[k][ch] < pv->clo[ch] ? c[k][ch] : pv->clo[ch];
            pv->chi[ch] = c[k][ch] > pv->chi[ch] ? c[k][ch] : pv->chi[ch];
        }
    }
}

static size_t count_enums(const struct ta_param_def *pd)
{
    size_t n = 0;
    while (pd->enums[n])
        n++;
    return n;
}

/* Random parameters for one instance, recorded in `in`. */
static void gen_effect(uint64_t *s, ta_effect *e, struct inst *in)
{
    const struct ta_effect_info *info = in->info;
    size_t i, ncolors = 0;
    double cols[TA_PALETTE_MAX][3];
    int is_palettes = !strcmp(info->name, "palettes");
    assert_true(info->nparams <= SW_MAXP);
    if (is_palettes)
        ncolors = 1 + test_rng_next(s) % (test_rng_next(s) % 4 ? 8 : TA_PALETTE_MAX);
    for (i = 0; i < info->nparams; i++) {
        const struct ta_param_def *pd = &info->params[i];
        struct pval *pv = &in->p[i];
        struct ta_error err;
        memset(pv, 0, sizeof(*pv));
        pv->set = 1;
        switch (pd->type) {
        case TA_PARAM_FLOAT:
            if (test_rng_next(s) % 6 == 0) {
                struct ta_binding b;
                double a = gen_real(s, pd->min, pd->max, pd->def[0]);
                double c = gen_real(s, pd->min, pd->max, pd->def[0]);
                b.a = a;
                b.b = c - a;
                gen_timefn(s, &b.f, 0);
                if (ta_effect_bind(e, pd->key, &b, &err) == 0) {
                    pv->bound = 1;
                    pv->a = b.a;
                    pv->b = b.b;
                    pv->fkind = (int)b.f.kind;
                    pv->v[0] = a;
                    break;
                }
            }
            pv->v[0] = gen_real(s, pd->min, pd->max, pd->def[0]);
            assert_int_equal(ta_effect_set_float(e, pd->key, pv->v[0], NULL), 0);
            break;
        case TA_PARAM_INT:
            pv->v[0] = floor(gen_real(s, pd->min, pd->max, pd->def[0]));
            assert_int_equal(ta_effect_set_float(e, pd->key, pv->v[0], NULL), 0);
            break;
        case TA_PARAM_BOOL:
            pv->v[0] = (double)(test_rng_next(s) & 1);
            assert_int_equal(ta_effect_set_float(e, pd->key, pv->v[0], NULL), 0);
            break;
        case TA_PARAM_ENUM:
            pv->v[0] = (double)(test_rng_next(s) % count_enums(pd));
            sete(e, pd->key, pd->enums[(size_t)pv->v[0]]);
            break;
        case TA_PARAM_VEC3: {
            unsigned mode = (unsigned)(test_rng_next(s) % 8);
            int k;
            for (k = 0; k < 3; k++) {
                if (mode == 0)
                    pv->v[k] = 0;
                else if (mode == 1)
                    pv->v[k] = k == (int)(test_rng_next(s) % 3) ? 1 : 0;
                else if (mode == 2)
                    pv->v[k] = test_rng_range(s, -1, 1);
                else
                    pv->v[k] = gen_real(s, pd->min, pd->max, pd->def[k]);
                pv->v[k] = pv->v[k] < pd->min ? pd->min : pv->v[k] > pd->max ? pd->max : pv->v[k];
            }
            setv(e, pd->key, pv->v[0], pv->v[1], pv->v[2]);
            break;
        }
        case TA_PARAM_COLORS: {
            size_t n;
            if (is_palettes) {
                /* palette3 and palette4 may be empty (4 only after 3) */
                n = ncolors;
                if (pd->min == 0 && (test_rng_next(s) % 2 ||
                                     (!strcmp(pd->key, "palette4") && !in->p[i - 1].ncol)))
                    n = 0;
            } else {
                size_t lo = (size_t)pd->min, hi = (size_t)pd->max;
                n = lo + test_rng_next(s) % (test_rng_next(s) % 4 ? (hi - lo < 8 ? hi - lo + 1 : 8)
                                                                  : hi - lo + 1);
            }
            gen_colors(s, n, cols);
            assert_int_equal(ta_effect_set_colors(e, pd->key, n, (const double (*)[3])cols, &err), 0);
            record_colors(pv, n, (const double (*)[3])cols);
            break;
        }
        case TA_PARAM_FLOATS: {
            double l[TA_LIST_MAX];
            size_t n = test_rng_next(s) % 2 ? ncolors : 0, k;
            for (k = 0; k < n; k++)
                l[k] = gen_real(s, pd->min, pd->max, 1);
            assert_int_equal(ta_effect_set_floats(e, pd->key, n, l, &err), 0);
            pv->nlist = n;
            break;
        }
        case TA_PARAM_TIMEFNS: {
            struct ta_timefn f[TA_LIST_MAX];
            size_t n = test_rng_next(s) % 2 ? ncolors : 0, k;
            for (k = 0; k < n; k++)
                gen_timefn(s, &f[k], 1);
            assert_int_equal(ta_effect_set_timefns(e, pd->key, n, f, &err), 0);
            pv->nlist = n;
            break;
        }
        case TA_PARAM_TIMEFN: {
            struct ta_timefn f;
            gen_timefn(s, &f, 0);
            assert_int_equal(ta_effect_set_timefn(e, pd->key, &f, &err), 0);
            break;
        }
        default:
            break;
        }
    }
    /* remap: lo below hi (when both are plain values) */
    if (!strcmp(info->name, "remap")) {
        struct pval *lo = &in->p[pidx(in, "lo")], *hi = &in->p[pidx(in, "hi")];
        if (!lo->bound && !hi->bound && !(lo->v[0] < hi->v[0])) {
            double t = lo->v[0];
            lo->v[0] = hi->v[0];
            hi->v[0] = t;
            if (lo->v[0] == hi->v[0])
                lo->v[0] = hi->v[0] > -1e3 ? -1e3 : (hi->v[0] = 1e3, -1e3);
            assert_int_equal(ta_effect_set_float(e, "lo", lo->v[0], NULL), 0);
            assert_int_equal(ta_effect_set_float(e, "hi", hi->v[0], NULL), 0);
        }
    }
}

static void describe(const struct inst *in)
{
    size_t i;
    fprintf(stderr, "    %s %s:", ta_effect_kind_name(in->info->kind), in->info->name);
    for (i = 0; i < in->info->nparams; i++) {
        const struct ta_param_def *pd = &in->info->params[i];
        const struct pval *pv = &in->p[i];
        switch (pd->type) {
        case TA_PARAM_FLOAT:
            if (pv->bound)
                fprintf(stderr, " %s={a %.17g b %.17g f %s}", pd->key, pv->a, pv->b,
                        ta_timefn_kind_name((enum ta_timefn_kind)pv->fkind));
            else
                fprintf(stderr, " %s=%.17g", pd->key, pv->v[0]);
            break;
        case TA_PARAM_INT:
        case TA_PARAM_BOOL:
            fprintf(stderr, " %s=%.17g", pd->key, pv->v[0]);
            break;
        case TA_PARAM_ENUM:
            fprintf(stderr, " %s=%s", pd->key, pd->enums[(size_t)pv->v[0]]);
            break;
        case TA_PARAM_VEC3:
            fprintf(stderr, " %s=[%.17g %.17g %.17g]", pd->key, pv->v[0], pv->v[1], pv->v[2]);
            break;
        case TA_PARAM_COLORS:
            fprintf(stderr, " %s=<%zu colours, r %g..%g>", pd->key, pv->ncol, pv->clo[0],
                    pv->chi[0]);
            break;
        case TA_PARAM_FLOATS:
        case TA_PARAM_TIMEFNS:
            fprintf(stderr, " %s=<%zu>", pd->key, pv->nlist);
            break;
        default:
            break;
        }
    }
    fprintf(stderr, "\n");
}

static void describe_scene(const struct sweep_scene *sc)
{
    size_t i;
    fprintf(stderr, "  scene (loop %d):\n", sc->loop);
    for (i = 0; i < sc->nm; i++)
        describe(&sc->m[i]);
    for (i = 0; i < sc->nb; i++)
        describe(&sc->b[i]);
    for (i = 0; i < sc->ns; i++)
        describe(&sc->s[i]);
    if (sc->has_color)
        describe(&sc->c);
}

struct kinds {
    const struct ta_effect_info *by[TA_EFFECT_KIND_COUNT][32];
    size_t n[TA_EFFECT_KIND_COUNT];
};

static const struct ta_effect_info *pick(uint64_t *s, const struct kinds *K, enum ta_effect_kind k)
{
    return K->by[k][test_rng_next(s) % K->n[k]];
}

static void add_inst(ta_scene *s, uint64_t *rng, struct inst *in)
{
    gen_effect(rng, add(s, in->info->name), in);
}

/* A centre of a motion (a degenerate point to evaluate at), if any. */
static int motion_center(const struct sweep_scene *sc, double c[3])
{
    size_t i;
    for (i = 0; i < sc->nm; i++) {
        int k = pidx(&sc->m[i], "center");
        if (k >= 0) {
            memcpy(c, sc->m[i].p[k].v, 3 * sizeof(double));
            return 1;
        }
    }
    return 0;
}

static void test_random_sweep(void **state)
{
    enum { NSETS = 100000, NPT = 8 };
    struct kinds K;
    uint64_t rng = 0x9e3779b97f4a7c15ull;
    long sets = 0, evals = 0, fevals = 0, refused_loop = 0, refused_remap = 0, refused_wood = 0, failures = 0;
    double used_eff_max_value = 0;
    long covered[64];
    size_t i, nmin;
    clock_t t0 = clock();
    (void)state;
    memset(&K, 0, sizeof(K));
    memset(covered, 0, sizeof(covered));
    assert_true(ta_effect_count() <= 64);
    for (i = 0; i < ta_effect_count(); i++) {
        const struct ta_effect_info *info = ta_effect_info_get(i);
        K.by[info->kind][K.n[info->kind]++] = info;
    }
    for (i = 0; i < TA_EFFECT_KIND_COUNT; i++)
        assert_true(K.n[i] > 0);
    while (sets - refused_loop - refused_remap - refused_wood < NSETS && failures < 5) {
        struct sweep_scene sc;
        ta_scene *s;
        ta_prog *p = NULL;
        struct ta_error err;
        struct ta_scene_settings st;
        double x[NPT], y[NPT], z[NPT], r[NPT], g[NPT], b[NPT], v[NPT], ts[3], c[3];
        float xf[NPT], yf[NPT], zf[NPT], rf[NPT], gf[NPT], bf[NPT], vf[NPT];
        double vlo, vhi, clo[3], chi[3];
        int k, ti, rc, nt;
        memset(&sc, 0, sizeof(sc));
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        ta_scene_settings_default(&st);
        sc.loop = st.loop = test_rng_next(&rng) % 4 == 0;
        assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
        sc.nm = test_rng_next(&rng) % 4;
        sc.nb = 1 + test_rng_next(&rng) % 2;
        sc.ns = test_rng_next(&rng) % 3;
        sc.has_color = (int)(test_rng_next(&rng) % 3 != 0);
        for (i = 0; i < sc.nm; i++) {
            sc.m[i].info = pick(&rng, &K, TA_EFFECT_MOTION);
            add_inst(s, &rng, &sc.m[i]);
        }
        for (i = 0; i < sc.nb; i++) {
            sc.b[i].info = pick(&rng, &K, TA_EFFECT_BASE);
            add_inst(s, &rng, &sc.b[i]);
        }
        for (i = 0; i < sc.ns; i++) {
            sc.s[i].info = pick(&rng, &K, TA_EFFECT_SHAPE);
            add_inst(s, &rng, &sc.s[i]);
        }
        if (sc.has_color) {
            sc.c.info = pick(&rng, &K, TA_EFFECT_COLOR);
            add_inst(s, &rng, &sc.c);
        }
        memset(&err, 0, sizeof(err));
        rc = ta_prog_create(&p, s, NULL, &err);
        if (rc < 0) {
            /* the documented refusals of valid parameter sets */
            if (rc == TA_ERR_UNSUPPORTED && sc.loop && strstr(err.msg, "looping"))
                refused_loop++;
            else if (rc == TA_ERR_RANGE && strstr(err.msg, "remap: lo must be below hi"))
                refused_remap++;
            else if (rc == TA_ERR_RANGE && strstr(err.msg, "wood: axis"))
                refused_wood++;
            else {
                print_error("set %ld: ta_prog_create failed (%d): %s\n", sets, rc, err.msg);
                describe_scene(&sc);
                failures++;
            }
            ta_scene_destroy(&s);
            sets++;
            continue;
        }
        {
            const struct inst *all[8];
            size_t na = 0, q;
            for (i = 0; i < sc.nm; i++)
                all[na++] = &sc.m[i];
            for (i = 0; i < sc.nb; i++)
                all[na++] = &sc.b[i];
            for (i = 0; i < sc.ns; i++)
                all[na++] = &sc.s[i];
            if (sc.has_color)
                all[na++] = &sc.c;
            for (q = 0; q < na; q++)
                for (i = 0; i < ta_effect_count(); i++)
                    if (ta_effect_info_get(i) == all[q]->info)
                        covered[i]++;
        }
        /* points: the origin, the axes, a motion's centre, the diagonal, random */
        for (k = 0; k < NPT; k++) {
            x[k] = y[k] = z[k] = 0;
            if (k == 1)
                x[k] = 1;
            else if (k == 2)
                y[k] = -1;
            else if (k == 3)
                z[k] = 0.5;
            else if (k == 4 && motion_center(&sc, c)) {
                x[k] = c[0];
                y[k] = c[1];
                z[k] = c[2];
            } else if (k == 5 || k == 4) {
                x[k] = y[k] = z[k] = test_rng_range(&rng, -2, 2);
            } else if (k >= 6) {
                double sc_ = k == 7 ? 100 : 2;
                x[k] = test_rng_range(&rng, -sc_, sc_);
                y[k] = test_rng_range(&rng, -sc_, sc_);
                z[k] = test_rng_range(&rng, -sc_, sc_);
            }
        }
        ts[0] = test_rng_range(&rng, 0, 1);
        switch (test_rng_next(&rng) % 4) {
        case 0: ts[1] = 0; break;
        case 1: ts[1] = 1; break;
        case 2: ts[1] = 0.5; break;
        default: ts[1] = test_rng_range(&rng, 0, 1); break;
        }
        /* one set in four also outside [0,1]: parameters clamp (the ranges
         * still hold), paths extrapolate */
        nt = 2;
        if (test_rng_next(&rng) % 4 == 0) {
            static const double out[] = { -10, -0.5, 1.5, 10 };
            ts[nt++] = out[test_rng_next(&rng) % 4];
        }
        for (k = 0; k < NPT; k++) {
            xf[k] = (float)x[k];
            yf[k] = (float)y[k];
            zf[k] = (float)z[k];
        }
        value_range(&sc, &vlo, &vhi);
        color_range(&sc, vlo, vhi, clo, chi);
        for (ti = 0; ti < nt; ti++) {
            assert_int_equal(ta_eval(p, ts[ti], NPT, x, y, z, r, g, b, v), 0);
            assert_int_equal(ta_evalf(p, (float)ts[ti], NPT, xf, yf, zf, rf, gf, bf, vf), 0);
            evals += NPT;
            fevals += NPT;
            for (k = 0; k < NPT; k++) {
                double rgb[3] = { r[k], g[k], b[k] };
                double vt = 1e-9 * (1 + fabs(vlo) + fabs(vhi));
                int ch, ok = isfinite(v[k]) && v[k] >= vlo - vt && v[k] <= vhi + vt;
                for (ch = 0; ch < 3; ch++) {
                    double ct = 1e-9 * (1 + fabs(clo[ch]) + fabs(chi[ch]));
                    ok &= isfinite(rgb[ch]) && rgb[ch] >= clo[ch] - ct && rgb[ch] <= chi[ch] + ct;
                }
                if (fabs(v[k]) > used_eff_max_value && isfinite(v[k]))
                    used_eff_max_value = fabs(v[k]);
                /* the float evaluation is finite wherever the double one is well
                 * within the float range */
                if (ok && fabs(v[k]) < 1e30 && fabs(rgb[0]) < 1e30 && fabs(rgb[1]) < 1e30 &&
                    fabs(rgb[2]) < 1e30 && !(isfinite(vf[k]) && isfinite(rf[k]) &&
                                             isfinite(gf[k]) && isfinite(bf[k]))) {
                    print_error("set %ld: float evaluation not finite: value %g colour %g %g %g "
                                "(double %g)\n", sets, (double)vf[k], (double)rf[k],
                                (double)gf[k], (double)bf[k], v[k]);
                    ok = 0;
                }
                if (!ok) {
                    print_error("set %ld: point (%.17g %.17g %.17g) ntime %.17g: value %.17g "
                                "(range %g..%g), colour %.17g %.17g %.17g (range %g..%g %g..%g "
                                "%g..%g)\n", sets, x[k], y[k], z[k], ts[ti], v[k], vlo, vhi,
                                rgb[0], rgb[1], rgb[2], clo[0], chi[0], clo[1], chi[1], clo[2],
                                chi[2]);
                    describe_scene(&sc);
                    failures++;
                    break;
                }
            }
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
        sets++;
    }
    printf("[stability] sweep: %ld parameter sets built, %ld evaluated, %ld refused at "
           "ta_prog_create as documented (%ld bound evolve in a loop, %ld remap lo >= hi, %ld "
           "wood zero axis); %ld point evaluations in double and %ld in float, %.2f s CPU; "
           "largest |value| %.3g\n", sets, sets - refused_loop - refused_remap - refused_wood,
           refused_loop + refused_remap + refused_wood, refused_loop, refused_remap,
           refused_wood, evals, fevals, (double)(clock() - t0) / CLOCKS_PER_SEC,
           used_eff_max_value);
    nmin = 0;
    for (i = 1; i < ta_effect_count(); i++)
        nmin = covered[i] < covered[nmin] ? i : nmin;
    printf("[stability] sweep: every one of the %zu effects evaluated, the least used (%s) in "
           "%ld sets\n", ta_effect_count(), ta_effect_info_get(nmin)->name, covered[nmin]);
    assert_int_equal(failures, 0);
    assert_true(covered[nmin] > 1000);
    assert_true(sets - refused_loop - refused_remap - refused_wood >= NSETS);
    assert_true(evals >= 1000000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_large_coordinates),
        cmocka_unit_test(test_float_cell_limit),
        cmocka_unit_test(test_period_shift),
        cmocka_unit_test(test_offset_recentring),
        cmocka_unit_test(test_attractor_degenerate),
        cmocka_unit_test(test_paths_degenerate),
        cmocka_unit_test(test_spline_overshoot),
        cmocka_unit_test(test_single_and_identical),
        cmocka_unit_test(test_ntime_outside),
        cmocka_unit_test(test_ntime_outside_every_effect),
        cmocka_unit_test(test_nan_inf_setters),
        cmocka_unit_test(test_nan_inf_loader),
        cmocka_unit_test(test_random_sweep),
    };
    return cmocka_run_group_tests_name("stability", tests, NULL, NULL);
}
