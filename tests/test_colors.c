/*
 * test_colors.c: the colour-map effects of paper section 2.3, "palettes"
 * (animation between 2 to 4 palettes, eq. 5) and "hermite" (a Hermite
 * curve whose tangents change over time), against formulas written out
 * again here.
 *
 * The texture value comes from an fBm base term: with amplitude 3 it
 * spreads over roughly [-2, 3] (a cloud of values read back through
 * ta_eval's `value`); with 0 octaves the fBm is exactly 0, the term is
 * exactly 0.5 and its weight 2v sets the value to exactly v.
 */
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

#include <texanim/texanim.h>

#define NPTS 256
#define MAXC TA_PALETTE_MAX

struct fx {
    ta_scene *s;
    ta_effect *base;
    ta_effect *col;
};

struct cloud {
    double x[NPTS], y[NPTS], z[NPTS];
    double r[NPTS], g[NPTS], b[NPTS], v[NPTS];
};

static void fx_new(struct fx *f, const char *color, int loop)
{
    struct ta_scene_settings st;
    assert_int_equal(ta_scene_create(&f->s, NULL), 0);
    if (loop) {
        assert_int_equal(ta_scene_get_settings(f->s, &st), 0);
        st.loop = 1;
        assert_int_equal(ta_scene_set_settings(f->s, &st, NULL), 0);
    }
    assert_int_equal(ta_scene_add(f->s, "fbm", &f->base, NULL), 0);
    assert_int_equal(ta_effect_set_float(f->base, "amplitude", 3, NULL), 0);
    assert_int_equal(ta_effect_set_float(f->base, "octaves", 2, NULL), 0);
    assert_int_equal(ta_scene_add(f->s, color, &f->col, NULL), 0);
}

static void fx_free(struct fx *f)
{
    ta_scene_destroy(&f->s);
    assert_null(f->s);
}

/* Makes the texture value exactly v (v in [-8, 8]). */
static void fx_value(struct fx *f, double v)
{
    assert_int_equal(ta_effect_set_float(f->base, "octaves", 0, NULL), 0);
    assert_int_equal(ta_effect_set_float(f->base, "amplitude", 1, NULL), 0);
    assert_int_equal(ta_effect_set_float(f->base, "weight", 2 * v, NULL), 0);
}

static ta_prog *fx_prog(const struct fx *f)
{
    struct ta_error err;
    ta_prog *p = NULL;
    memset(&err, 0, sizeof(err));
    if (ta_prog_create(&p, f->s, NULL, &err) != 0)
        print_error("ta_prog_create: %s\n", err.msg);
    assert_non_null(p);
    return p;
}

/* The error code of ta_prog_create (which must fail), message in err. */
static int fx_prog_fails(const struct fx *f, struct ta_error *err)
{
    ta_prog *p = NULL;
    int r;
    memset(err, 0, sizeof(*err));
    r = ta_prog_create(&p, f->s, NULL, err);
    assert_null(p);
    assert_true(r < 0);
    assert_int_equal(err->code, r);
    return r;
}

static void cloud_init(struct cloud *c, uint64_t seed)
{
    int i;
    for (i = 0; i < NPTS; i++) {
        c->x[i] = test_rng_range(&seed, -2, 2);
        c->y[i] = test_rng_range(&seed, -2, 2);
        c->z[i] = test_rng_range(&seed, -2, 2);
    }
}

static void cloud_eval(const ta_prog *p, double t, struct cloud *c)
{
    assert_int_equal(ta_eval(p, t, NPTS, c->x, c->y, c->z, c->r, c->g, c->b, c->v), 0);
}

/* The colour at one point (for value-controlled programs). */
static void eval1(const ta_prog *p, double t, double rgb[3])
{
    double x = 0.25, y = -0.5, z = 0.125, v;
    assert_int_equal(ta_eval(p, t, 1, &x, &y, &z, &rgb[0], &rgb[1], &rgb[2], &v), 0);
}

static void random_colors(uint64_t *seed, size_t n, double (*c)[3], double lo, double hi)
{
    size_t i;
    int k;
    for (i = 0; i < n; i++)
        for (k = 0; k < 3; k++)
            c[i][k] = test_rng_range(seed, lo, hi);
}

static struct ta_timefn fn_make(enum ta_timefn_kind kind, double p)
{
    struct ta_timefn f;
    ta_timefn_default(&f);
    f.kind = kind;
    f.p = p;
    return f;
}

/* The time functions used here, written out (argument already in [0,1]). */
static double fn_value(const struct ta_timefn *f, double t)
{
    switch (f->kind) {
    case TA_TIMEFN_IDENTITY: return t;
    case TA_TIMEFN_INVERSE: return 1 - t;
    case TA_TIMEFN_POWER: return pow(t, f->p);
    case TA_TIMEFN_SMOOTHSTEP: return t * t * (3 - 2 * t);
    case TA_TIMEFN_EASE_IN_OUT: return 0.5 * (1 - cos(3.141592653589793 * t));
    default: fail(); return 0;
    }
}

static double max_diff3(const double a[3], const double b[3])
{
    double d = 0;
    int k;
    for (k = 0; k < 3; k++)
        d = fabs(a[k] - b[k]) > d ? fabs(a[k] - b[k]) : d;
    return d;
}

/* ---- palettes --------------------------------------------------------- */

static const char *const between_names[] = { "mix", "smoothstep", "spline" };
static const char *const interp_names[] = { "catmull-rom", "linear" };

struct pal_setup {
    size_t k, n;                 /* palettes, colours */
    double pal[4][MAXC][3];
    size_t nw, nf;
    double w[MAXC];
    struct ta_timefn f[MAXC];
    int between, interp;
};

static void pal_apply(const struct fx *fx, const struct pal_setup *ps)
{
    static const char *const keys[] = { "palette1", "palette2", "palette3", "palette4" };
    size_t k;
    for (k = 0; k < ps->k; k++)
        assert_int_equal(ta_effect_set_colors(fx->col, keys[k], ps->n,
                                              (const double (*)[3])ps->pal[k], NULL), 0);
    assert_int_equal(ta_effect_set_enum(fx->col, "between", between_names[ps->between], NULL), 0);
    assert_int_equal(ta_effect_set_enum(fx->col, "interp", interp_names[ps->interp], NULL), 0);
    assert_int_equal(ta_effect_set_floats(fx->col, "weights", ps->nw, ps->w, NULL), 0);
    assert_int_equal(ta_effect_set_timefns(fx->col, "functions", ps->nf, ps->f, NULL), 0);
}

/* The active palette at time t (t in [0,1], no loop), computed
 * independently of the library's lowering. */
static void pal_active(const struct pal_setup *ps, double t, double (*c)[3])
{
    size_t i, K = ps->k;
    int ch;
    for (i = 0; i < ps->n; i++) {
        double f = ps->nf ? fn_value(&ps->f[i], t) : t;
        double s = ps->nw ? ps->w[i] * f : f;
        if (ps->between == 2) {
            double knots[6][3];
            size_t q;
            memcpy(knots[0], ps->pal[0][i], sizeof(knots[0]));
            for (q = 0; q < K; q++)
                memcpy(knots[q + 1], ps->pal[q][i], sizeof(knots[0]));
            memcpy(knots[K + 1], ps->pal[K - 1][i], sizeof(knots[0]));
            assert_int_equal(ta_spline_eval_color(TA_SPLINE_CATMULL_ROM, s, K + 2,
                                                  (const double (*)[3])knots, c[i]), 0);
        } else {
            double x = s * (double)(K - 1), j = floor(x), u;
            size_t js;
            if (j > (double)(K - 2))
                j = (double)(K - 2);
            if (j < 0)
                j = 0;
            u = x - j;
            if (ps->between == 1)
                u = u * u * (3 - 2 * u);
            js = (size_t)j;
            for (ch = 0; ch < 3; ch++)
                c[i][ch] = (1 - u) * ps->pal[js][i][ch] + u * ps->pal[js + 1][i][ch];
        }
    }
}

/* Eq. 5, bit for bit: K = 2, C_i = (1 - s_i) C_i^0 + s_i C_i^1 with
 * s_i = w_i f_i(t), then the palette spline of the blended palette. */
static void test_palettes_eq5_exact(void **state)
{
    static const double times[] = { 0, 0.1, 1.0 / 3.0, 0.5, 0.77, 0.999, 1 };
    struct pal_setup ps;
    struct cloud c;
    uint64_t seed = 0x5eed0001u;
    int interp;
    size_t ti, i;
    (void)state;
    memset(&ps, 0, sizeof(ps));
    ps.k = 2;
    ps.n = 6;
    random_colors(&seed, ps.n, ps.pal[0], 0, 1);
    random_colors(&seed, ps.n, ps.pal[1], 0, 2);
    ps.nw = ps.nf = ps.n;
    ps.w[0] = 1; ps.w[1] = 0.3; ps.w[2] = 0.5; ps.w[3] = 0.7; ps.w[4] = 0; ps.w[5] = 1;
    ps.f[0] = fn_make(TA_TIMEFN_IDENTITY, 1);
    ps.f[1] = fn_make(TA_TIMEFN_POWER, 2);
    ps.f[2] = fn_make(TA_TIMEFN_POWER, 0.5);
    ps.f[3] = fn_make(TA_TIMEFN_INVERSE, 1);
    ps.f[4] = fn_make(TA_TIMEFN_IDENTITY, 1);
    ps.f[5] = fn_make(TA_TIMEFN_POWER, 3.7);
    cloud_init(&c, 11);
    for (interp = 0; interp < 2; interp++) {
        struct fx fx;
        ta_prog *p;
        ps.interp = interp;
        fx_new(&fx, "palettes", 0);
        pal_apply(&fx, &ps);
        p = fx_prog(&fx);
        for (ti = 0; ti < sizeof(times) / sizeof(times[0]); ti++) {
            double t = times[ti], act[MAXC][3];
            ta_prog *pf = NULL;
            struct cloud cf = c;
            for (i = 0; i < ps.n; i++) {
                double f, s;
                int ch;
                switch (i) {
                case 0: case 4: f = t; break;
                case 1: f = pow(t, 2); break;
                case 2: f = pow(t, 0.5); break;
                case 3: f = 1 - t; break;
                default: f = pow(t, 3.7); break;
                }
                s = ps.w[i] * f;
                for (ch = 0; ch < 3; ch++)
                    act[i][ch] = (1 - s) * ps.pal[0][i][ch] + s * ps.pal[1][i][ch];
            }
            cloud_eval(p, t, &c);
            assert_int_equal(ta_prog_fold(&pf, p, t, NULL), 0);
            assert_int_equal(ta_prog_uses_time(pf), 0);
            cloud_eval(pf, 0.5, &cf);
            ta_prog_destroy(&pf);
            for (i = 0; i < NPTS; i++) {
                double ref[3], got[3] = { c.r[i], c.g[i], c.b[i] };
                double gotf[3] = { cf.r[i], cf.g[i], cf.b[i] };
                assert_int_equal(ta_palette_eval((enum ta_palette_interp)interp, c.v[i], ps.n,
                                                 (const double (*)[3])act, ref), 0);
                assert_memory_equal(ref, got, sizeof(ref));
                assert_memory_equal(ref, gotf, sizeof(ref));
            }
        }
        assert_int_equal(ta_prog_uses_time(p), 1);
        ta_prog_destroy(&p);
        fx_free(&fx);
    }
}

/* K = 3 and 4 with mix, smoothstep and spline between palettes. */
static void test_palettes_many(void **state)
{
    static const double times[] = { 0, 0.05, 0.2, 0.3, 0.5, 0.61, 0.8, 0.95, 1 };
    struct pal_setup ps;
    struct cloud c;
    uint64_t seed = 0x5eed0002u;
    size_t K, ti, i;
    (void)state;
    cloud_init(&c, 12);
    for (K = 2; K <= 4; K++) {
        int between, interp;
        for (between = 0; between < 3; between++) {
            for (interp = 0; interp < 2; interp++) {
                struct fx fx;
                ta_prog *p;
                size_t q;
                memset(&ps, 0, sizeof(ps));
                ps.k = K;
                ps.n = 7;
                for (q = 0; q < K; q++)
                    random_colors(&seed, ps.n, ps.pal[q], 0, 1.5);
                ps.between = between;
                ps.interp = interp;
                ps.nw = ps.nf = ps.n;
                ps.w[0] = 1; ps.w[1] = 0.9; ps.w[2] = 0.5; ps.w[3] = 0.3;
                ps.w[4] = 1; ps.w[5] = 0.1; ps.w[6] = 0.75;
                ps.f[0] = fn_make(TA_TIMEFN_IDENTITY, 1);
                ps.f[1] = fn_make(TA_TIMEFN_POWER, 1.7);
                ps.f[2] = fn_make(TA_TIMEFN_SMOOTHSTEP, 1);
                ps.f[3] = fn_make(TA_TIMEFN_INVERSE, 1);
                ps.f[4] = fn_make(TA_TIMEFN_EASE_IN_OUT, 1);
                ps.f[5] = fn_make(TA_TIMEFN_IDENTITY, 1);
                ps.f[6] = fn_make(TA_TIMEFN_POWER, 0.4);
                fx_new(&fx, "palettes", 0);
                pal_apply(&fx, &ps);
                p = fx_prog(&fx);
                for (ti = 0; ti < sizeof(times) / sizeof(times[0]); ti++) {
                    double act[MAXC][3];
                    pal_active(&ps, times[ti], act);
                    cloud_eval(p, times[ti], &c);
                    for (i = 0; i < NPTS; i++) {
                        double ref[3], got[3] = { c.r[i], c.g[i], c.b[i] };
                        assert_int_equal(ta_palette_eval((enum ta_palette_interp)interp, c.v[i],
                                                         ps.n, (const double (*)[3])act, ref), 0);
                        assert_near(max_diff3(ref, got), 0, 0);
                    }
                }
                ta_prog_destroy(&p);
                fx_free(&fx);
            }
        }
    }
}

/* t = 0 gives palette1 and t = 1 the last palette (weights 1, identity). */
static void test_palettes_ends(void **state)
{
    struct pal_setup ps;
    struct cloud c;
    uint64_t seed = 0x5eed0003u;
    size_t K, i, q;
    int between;
    (void)state;
    cloud_init(&c, 13);
    for (K = 2; K <= 4; K++) {
        for (between = 0; between < 3; between++) {
            struct fx fx;
            ta_prog *p;
            int end;
            memset(&ps, 0, sizeof(ps));
            ps.k = K;
            ps.n = 5;
            ps.between = between;
            for (q = 0; q < K; q++)
                random_colors(&seed, ps.n, ps.pal[q], 0, 1);
            fx_new(&fx, "palettes", 0);
            pal_apply(&fx, &ps);
            p = fx_prog(&fx);
            for (end = 0; end < 2; end++) {
                const double (*want)[3] = (const double (*)[3])ps.pal[end ? K - 1 : 0];
                cloud_eval(p, end, &c);
                for (i = 0; i < NPTS; i++) {
                    double ref[3], got[3] = { c.r[i], c.g[i], c.b[i] };
                    assert_int_equal(ta_palette_eval(TA_PALETTE_CATMULL_ROM, c.v[i], ps.n, want,
                                                     ref), 0);
                    if (between == 2)
                        assert_near(max_diff3(ref, got), 0, 6e-15); /* measured 6.66e-16 */
                    else
                        assert_memory_equal(ref, got, sizeof(ref));
                }
            }
            ta_prog_destroy(&p);
            fx_free(&fx);
        }
    }
}

/* One colour per palette: the colour is eq. 5 everywhere. */
static void test_palettes_single_color(void **state)
{
    double c0[1][3] = { { 0.1, 0.2, 0.9 } }, c1[1][3] = { { 0.8, 0.4, 0.0 } };
    double w = 0.6;
    struct fx fx;
    struct cloud c;
    ta_prog *p;
    int ti, i, ch;
    (void)state;
    cloud_init(&c, 14);
    fx_new(&fx, "palettes", 0);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette1", 1, (const double (*)[3])c0, NULL), 0);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette2", 1, (const double (*)[3])c1, NULL), 0);
    assert_int_equal(ta_effect_set_floats(fx.col, "weights", 1, &w, NULL), 0);
    p = fx_prog(&fx);
    for (ti = 0; ti <= 4; ti++) {
        double t = ti / 4.0, s = w * t, want[3];
        cloud_eval(p, t, &c);
        for (ch = 0; ch < 3; ch++)
            want[ch] = (1 - s) * c0[0][ch] + s * c1[0][ch];
        for (i = 0; i < NPTS; i++) {
            double got[3] = { c.r[i], c.g[i], c.b[i] };
            assert_memory_equal(want, got, sizeof(want));
        }
    }
    ta_prog_destroy(&p);
    fx_free(&fx);
}

/* The parameter table and its ranges. */
static void test_palettes_params(void **state)
{
    const struct ta_effect_info *info = ta_effect_info_find("palettes");
    double cols[MAXC + 1][3], w[3];
    struct fx fx;
    struct ta_error err;
    ta_prog *p;
    size_t i;
    (void)state;
    assert_non_null(info);
    assert_int_equal(info->kind, TA_EFFECT_COLOR);
    for (i = 0; i < info->nparams; i++) {
        assert_non_null(info->params[i].doc);
        assert_true(strlen(info->params[i].doc) > 0);
    }
    memset(cols, 0, sizeof(cols));
    fx_new(&fx, "palettes", 0);
    /* The defaults build: palette3 and palette4 are empty (two palettes). */
    p = fx_prog(&fx);
    ta_prog_destroy(&p);
    /* ... and stay empty when palette1/2 get another size. */
    assert_int_equal(ta_effect_set_colors(fx.col, "palette1", 3, (const double (*)[3])cols, NULL), 0);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette2", 3, (const double (*)[3])cols, NULL), 0);
    p = fx_prog(&fx);
    ta_prog_destroy(&p);
    /* colour counts */
    assert_int_equal(ta_effect_set_colors(fx.col, "palette1", 0, (const double (*)[3])cols, &err),
                     TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette2", MAXC + 1, (const double (*)[3])cols,
                                          &err), TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette3", MAXC + 1, (const double (*)[3])cols,
                                          &err), TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette3", 0, (const double (*)[3])cols, NULL), 0);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette4", 0, (const double (*)[3])cols, NULL), 0);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette1", MAXC, (const double (*)[3])cols,
                                          NULL), 0);
    /* weights in [0,1] */
    w[0] = 0.5; w[1] = 1 + 1e-9; w[2] = 0;
    memset(&err, 0, sizeof(err));
    assert_int_equal(ta_effect_set_floats(fx.col, "weights", 3, w, &err), TA_ERR_RANGE);
    assert_int_equal(err.code, TA_ERR_RANGE);
    w[1] = -1e-9;
    assert_int_equal(ta_effect_set_floats(fx.col, "weights", 3, w, &err), TA_ERR_RANGE);
    w[1] = 1;
    assert_int_equal(ta_effect_set_floats(fx.col, "weights", 3, w, NULL), 0);
    w[1] = 0;
    assert_int_equal(ta_effect_set_floats(fx.col, "weights", 3, w, NULL), 0);
    /* enums */
    assert_int_equal(ta_effect_set_enum(fx.col, "between", "cubic", &err), TA_ERR_NOTFOUND);
    assert_int_equal(ta_effect_set_enum(fx.col, "interp", "bspline", &err), TA_ERR_NOTFOUND);
    for (i = 0; i < 3; i++)
        assert_int_equal(ta_effect_set_enum(fx.col, "between", between_names[i], NULL), 0);
    for (i = 0; i < 2; i++)
        assert_int_equal(ta_effect_set_enum(fx.col, "interp", interp_names[i], NULL), 0);
    fx_free(&fx);
}

/* Errors found when the scene is lowered. */
static void test_palettes_lower_errors(void **state)
{
    double cols[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, w[3] = { 1, 1, 1 };
    struct ta_timefn f[3];
    struct ta_error err;
    struct fx fx;
    ta_prog *p;
    (void)state;
    fx_new(&fx, "palettes", 0);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette1", 3, (const double (*)[3])cols, NULL), 0);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette2", 3, (const double (*)[3])cols + 1, NULL), 0);
    p = fx_prog(&fx);
    ta_prog_destroy(&p);

    /* A non-bijective function at knot 2 (accepted as a time function). */
    f[0] = fn_make(TA_TIMEFN_IDENTITY, 1);
    f[1] = fn_make(TA_TIMEFN_POWER, 2);
    f[2] = fn_make(TA_TIMEFN_PIECEWISE, 1);
    f[2].npoints = 3;
    f[2].t[0] = 0; f[2].t[1] = 0.5; f[2].t[2] = 1;
    f[2].y[0] = 0; f[2].y[1] = 1; f[2].y[2] = 0;
    assert_int_equal(ta_effect_set_timefns(fx.col, "functions", 3, f, NULL), 0);
    assert_int_equal(fx_prog_fails(&fx, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "knot 2"));
    assert_non_null(strstr(err.msg, "bijection"));
    /* A decreasing piecewise bijection is fine. */
    f[2].y[0] = 1; f[2].y[1] = 0.25; f[2].y[2] = 0;
    assert_int_equal(ta_effect_set_timefns(fx.col, "functions", 3, f, NULL), 0);
    p = fx_prog(&fx);
    ta_prog_destroy(&p);
    /* functions: neither 0 nor N entries */
    assert_int_equal(ta_effect_set_timefns(fx.col, "functions", 2, f, NULL), 0);
    assert_int_equal(fx_prog_fails(&fx, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "functions"));
    assert_int_equal(ta_effect_set_timefns(fx.col, "functions", 0, f, NULL), 0);
    /* weights: neither 0 nor N entries */
    assert_int_equal(ta_effect_set_floats(fx.col, "weights", 2, w, NULL), 0);
    assert_int_equal(fx_prog_fails(&fx, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "weights"));
    assert_int_equal(ta_effect_set_floats(fx.col, "weights", 3, w, NULL), 0);
    p = fx_prog(&fx);
    ta_prog_destroy(&p);
    /* palettes of different sizes */
    assert_int_equal(ta_effect_set_colors(fx.col, "palette2", 4, (const double (*)[3])cols, NULL), 0);
    assert_int_equal(fx_prog_fails(&fx, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "palette2"));
    assert_int_equal(ta_effect_set_colors(fx.col, "palette2", 3, (const double (*)[3])cols, NULL), 0);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette3", 2, (const double (*)[3])cols, NULL), 0);
    assert_int_equal(fx_prog_fails(&fx, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "palette3"));
    assert_int_equal(ta_effect_set_colors(fx.col, "palette3", 3, (const double (*)[3])cols, NULL), 0);
    p = fx_prog(&fx);
    ta_prog_destroy(&p);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette4", 4, (const double (*)[3])cols, NULL), 0);
    assert_int_equal(fx_prog_fails(&fx, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "palette4"));
    /* palette4 without palette3 */
    assert_int_equal(ta_effect_set_colors(fx.col, "palette4", 3, (const double (*)[3])cols, NULL), 0);
    p = fx_prog(&fx);
    ta_prog_destroy(&p);
    assert_int_equal(ta_effect_set_colors(fx.col, "palette3", 0, (const double (*)[3])cols, NULL), 0);
    assert_int_equal(fx_prog_fails(&fx, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "palette3"));
    fx_free(&fx);
}

/* A small dt gives a small change of colour. */
static void test_palettes_smooth(void **state)
{
    struct pal_setup ps;
    uint64_t seed = 0x5eed0005u;
    size_t q;
    int between;
    (void)state;
    for (between = 0; between < 3; between++) {
        struct fx fx;
        struct cloud c0, c1;
        ta_prog *p;
        int ti, i;
        memset(&ps, 0, sizeof(ps));
        ps.k = 4;
        ps.n = 6;
        ps.between = between;
        for (q = 0; q < ps.k; q++)
            random_colors(&seed, ps.n, ps.pal[q], 0, 1);
        ps.nf = ps.n;
        for (q = 0; q < ps.n; q++)
            ps.f[q] = fn_make(q % 2 ? TA_TIMEFN_SMOOTHSTEP : TA_TIMEFN_IDENTITY, 1);
        fx_new(&fx, "palettes", 0);
        pal_apply(&fx, &ps);
        p = fx_prog(&fx);
        cloud_init(&c0, 15);
        cloud_init(&c1, 15);
        for (ti = 0; ti < 20; ti++) {
            double t = ti / 19.0 * (1 - 1e-6), dt = 1e-6;
            cloud_eval(p, t, &c0);
            cloud_eval(p, t + dt, &c1);
            for (i = 0; i < NPTS; i++) {
                assert_true(fabs(c1.r[i] - c0.r[i]) <= 50 * dt);
                assert_true(fabs(c1.g[i] - c0.g[i]) <= 50 * dt);
                assert_true(fabs(c1.b[i] - c0.b[i]) <= 50 * dt);
            }
        }
        ta_prog_destroy(&p);
        fx_free(&fx);
    }
}

static void check_finite_cloud(const struct cloud *c)
{
    int i;
    for (i = 0; i < NPTS; i++)
        assert_true(isfinite(c->r[i]) && isfinite(c->g[i]) && isfinite(c->b[i]) &&
                    isfinite(c->v[i]));
}

/* Extreme palettes, weights and functions: no NaN/Inf for values in
 * [-0.5, 1.5] (and beyond) and times in [0,1]. */
static void test_palettes_finite(void **state)
{
    static const double values[] = { -0.5, -1e-9, 0, 0.25, 0.5, 1, 1 + 1e-9, 1.5 };
    struct pal_setup ps;
    uint64_t seed = 0x5eed0006u;
    size_t q, i;
    int between, interp;
    (void)state;
    memset(&ps, 0, sizeof(ps));
    ps.k = 4;
    ps.n = MAXC;
    for (q = 0; q < ps.k; q++)
        for (i = 0; i < ps.n; i++)
            ps.pal[q][i][0] = ps.pal[q][i][1] = ps.pal[q][i][2] = (i + q) % 2 ? 64 : 0;
    ps.nw = ps.nf = ps.n;
    for (i = 0; i < ps.n; i++) {
        static const double pw[] = { 1e-3, 1, 1e3 };
        ps.w[i] = i % 3 == 0 ? 0 : (i % 3 == 1 ? 1 : test_rng_range(&seed, 0, 1));
        ps.f[i] = fn_make(i % 4 == 3 ? TA_TIMEFN_EASE_IN_OUT : TA_TIMEFN_POWER, pw[i % 3]);
    }
    for (between = 0; between < 3; between++) {
        for (interp = 0; interp < 2; interp++) {
            struct fx fx;
            struct cloud c;
            double vmin = INFINITY, vmax = -INFINITY;
            ta_prog *p;
            int ti, k;
            ps.between = between;
            ps.interp = interp;
            fx_new(&fx, "palettes", 0);
            pal_apply(&fx, &ps);
            p = fx_prog(&fx);
            cloud_init(&c, 16);
            for (ti = 0; ti <= 10; ti++) {
                cloud_eval(p, ti / 10.0, &c);
                check_finite_cloud(&c);
                for (k = 0; k < NPTS; k++) {
                    vmin = c.v[k] < vmin ? c.v[k] : vmin;
                    vmax = c.v[k] > vmax ? c.v[k] : vmax;
                }
            }
            assert_true(vmin < -0.5 && vmax > 1.5);
            ta_prog_destroy(&p);
            for (k = 0; k < (int)(sizeof(values) / sizeof(values[0])); k++) {
                fx_value(&fx, values[k]);
                p = fx_prog(&fx);
                for (ti = 0; ti <= 10; ti++) {
                    double rgb[3];
                    eval1(p, ti / 10.0, rgb);
                    assert_true(isfinite(rgb[0]) && isfinite(rgb[1]) && isfinite(rgb[2]));
                }
                ta_prog_destroy(&p);
            }
            fx_free(&fx);
        }
    }
}

/* A looping scene gives the same colours at ntime 0 and 1. */
static void test_palettes_loop(void **state)
{
    struct pal_setup ps;
    uint64_t seed = 0x5eed0007u;
    size_t q;
    int between;
    (void)state;
    for (between = 0; between < 3; between++) {
        struct fx fx;
        struct cloud c0, c1, ch;
        double moved = 0;
        ta_prog *p;
        int i;
        memset(&ps, 0, sizeof(ps));
        ps.k = 3;
        ps.n = 5;
        ps.between = between;
        for (q = 0; q < ps.k; q++)
            random_colors(&seed, ps.n, ps.pal[q], 0, 1);
        ps.nf = ps.nw = ps.n;
        for (q = 0; q < ps.n; q++) {
            ps.w[q] = 0.2 + 0.2 * (double)q;
            ps.f[q] = fn_make(q % 2 ? TA_TIMEFN_POWER : TA_TIMEFN_EASE_IN_OUT, 2.5);
        }
        fx_new(&fx, "palettes", 1);
        pal_apply(&fx, &ps);
        p = fx_prog(&fx);
        cloud_init(&c0, 17);
        cloud_init(&c1, 17);
        cloud_init(&ch, 17);
        cloud_eval(p, 0, &c0);
        cloud_eval(p, 1, &c1);
        cloud_eval(p, 0.5, &ch);
        for (i = 0; i < NPTS; i++) {
            assert_near(c0.r[i], c1.r[i], 0);
            assert_near(c0.g[i], c1.g[i], 0);
            assert_near(c0.b[i], c1.b[i], 0);
            moved = fmax(moved, fabs(ch.r[i] - c0.r[i]));
        }
        assert_true(moved > 1e-3); /* it does animate */
        ta_prog_destroy(&p);
        fx_free(&fx);
    }
}

/* ---- hermite ---------------------------------------------------------- */

/* The cubic Hermite curve through c_k at k/(n-1), written out: tangents
 * per unit value m_k = tension (c_hi - c_lo) / (v_hi - v_lo) with
 * one-sided differences at the ends; on segment k with local parameter
 * t = v (n-1) - k the tangents scale by the segment length 1/(n-1). */
static void hermite_ref(size_t n, const double (*c)[3], double tension, double v, double out[3])
{
    double vc = v < 0 ? 0 : (v > 1 ? 1 : v), u = vc * (double)(n - 1), h = 1.0 / (double)(n - 1);
    double t, h00, h10, h01, h11;
    size_t seg = (size_t)floor(u), e[2], q;
    int ch;
    if (seg > n - 2)
        seg = n - 2;
    t = u - (double)seg;
    h00 = 2 * t * t * t - 3 * t * t + 1;
    h10 = t * t * t - 2 * t * t + t;
    h01 = -2 * t * t * t + 3 * t * t;
    h11 = t * t * t - t * t;
    e[0] = seg;
    e[1] = seg + 1;
    for (ch = 0; ch < 3; ch++) {
        double m[2];
        for (q = 0; q < 2; q++) {
            size_t k = e[q], lo = k == 0 ? 0 : k - 1, hi = k == n - 1 ? n - 1 : k + 1;
            m[q] = tension * (c[hi][ch] - c[lo][ch]) / ((double)(hi - lo) * h);
        }
        out[ch] = h00 * c[seg][ch] + h10 * h * m[0] + h01 * c[seg + 1][ch] + h11 * h * m[1];
    }
}

static void hermite_new(struct fx *fx, size_t n, const double (*c)[3], int loop)
{
    fx_new(fx, "hermite", loop);
    assert_int_equal(ta_effect_set_colors(fx->col, "colors", n, c, NULL), 0);
}

/* The curve passes through every colour at k/(N-1), for constant and
 * time-bound tensions. */
static void test_hermite_knots(void **state)
{
    static const size_t sizes[] = { 2, 3, 5, 32 };
    static const double tensions[] = { 0, 1, 4 };
    uint64_t seed = 0x5eed0101u;
    size_t si, k;
    (void)state;
    for (si = 0; si < sizeof(sizes) / sizeof(sizes[0]); si++) {
        size_t n = sizes[si];
        double c[32][3];
        struct fx fx;
        int tk;
        random_colors(&seed, n, c, 0, 1);
        hermite_new(&fx, n, (const double (*)[3])c, 0);
        for (tk = 0; tk <= 3; tk++) {
            struct ta_binding b;
            if (tk < 3) {
                assert_int_equal(ta_effect_set_float(fx.col, "tension", tensions[tk], NULL), 0);
            } else {
                b.a = 0;
                b.b = 4;
                ta_timefn_default(&b.f);
                assert_int_equal(ta_effect_bind(fx.col, "tension", &b, NULL), 0);
            }
            for (k = 0; k < n; k++) {
                ta_prog *p;
                int ti;
                fx_value(&fx, (double)k / (double)(n - 1));
                p = fx_prog(&fx);
                for (ti = 0; ti <= 4; ti++) {
                    double rgb[3];
                    eval1(p, ti / 4.0, rgb);
                    assert_near(max_diff3(rgb, c[k]), 0, 3e-15); /* measured 3.33e-16 */
                }
                ta_prog_destroy(&p);
            }
        }
        fx_free(&fx);
    }
}

/* The curve equals the Hermite curve written out, over a cloud of values
 * (inside and outside [0,1]), for several tensions and sizes. */
static void test_hermite_formula(void **state)
{
    static const size_t sizes[] = { 2, 3, 4, 7, 16, 32 };
    static const double tensions[] = { 0, 0.3, 1, 2.2, 4 };
    uint64_t seed = 0x5eed0102u;
    struct cloud c;
    size_t si, ti;
    (void)state;
    cloud_init(&c, 21);
    for (si = 0; si < sizeof(sizes) / sizeof(sizes[0]); si++) {
        size_t n = sizes[si];
        double col[32][3];
        struct fx fx;
        random_colors(&seed, n, col, 0, 2);
        hermite_new(&fx, n, (const double (*)[3])col, 0);
        for (ti = 0; ti < sizeof(tensions) / sizeof(tensions[0]); ti++) {
            ta_prog *p;
            int i;
            assert_int_equal(ta_effect_set_float(fx.col, "tension", tensions[ti], NULL), 0);
            p = fx_prog(&fx);
            assert_int_equal(ta_prog_uses_time(p), 0);
            cloud_eval(p, 0.3, &c);
            for (i = 0; i < NPTS; i++) {
                double ref[3], got[3] = { c.r[i], c.g[i], c.b[i] };
                hermite_ref(n, (const double (*)[3])col, tensions[ti], c.v[i], ref);
                assert_near(max_diff3(ref, got), 0, 2e-14); /* measured 2.44e-15 */
            }
            ta_prog_destroy(&p);
        }
        fx_free(&fx);
    }
}

/* Special tensions: 0 is a smoothstep ease between neighbours, 1 with two
 * colours a straight line. */
static void test_hermite_special(void **state)
{
    double c[2][3] = { { 0.1, 0.9, 0.3 }, { 0.7, 0.2, 1.0 } };
    struct fx fx;
    struct cloud cl;
    int pass, i, ch;
    (void)state;
    cloud_init(&cl, 22);
    hermite_new(&fx, 2, (const double (*)[3])c, 0);
    for (pass = 0; pass < 2; pass++) {
        ta_prog *p;
        assert_int_equal(ta_effect_set_float(fx.col, "tension", pass ? 1 : 0, NULL), 0);
        p = fx_prog(&fx);
        cloud_eval(p, 0, &cl);
        for (i = 0; i < NPTS; i++) {
            double v = cl.v[i] < 0 ? 0 : (cl.v[i] > 1 ? 1 : cl.v[i]);
            double s = pass ? v : v * v * (3 - 2 * v);
            double got[3] = { cl.r[i], cl.g[i], cl.b[i] }, want[3];
            for (ch = 0; ch < 3; ch++)
                want[ch] = c[0][ch] + (c[1][ch] - c[0][ch]) * s;
            assert_near(max_diff3(want, got), 0, 4e-15); /* measured 4.44e-16 */
        }
        ta_prog_destroy(&p);
    }
    fx_free(&fx);
}

/* Tension bound to time: the colour between knots changes, at the knots it
 * does not, and it is the written-out curve at tension(t) = a + b f(t). */
static void test_hermite_bound(void **state)
{
    double c[5][3] = { { 0, 0, 0 }, { 0.9, 0.1, 0.2 }, { 0.3, 0.8, 0.1 }, { 1, 1, 0.5 },
                       { 0.2, 0.4, 1 } };
    size_t n = 5, k;
    struct ta_binding b;
    struct fx fx;
    struct cloud cl;
    ta_prog *p;
    int ti, i;
    (void)state;
    hermite_new(&fx, n, (const double (*)[3])c, 0);
    b.a = 0.5;
    b.b = 3;
    b.f = fn_make(TA_TIMEFN_SMOOTHSTEP, 1);
    assert_int_equal(ta_effect_bind(fx.col, "tension", &b, NULL), 0);
    p = fx_prog(&fx);
    assert_int_equal(ta_prog_uses_time(p), 1);
    cloud_init(&cl, 23);
    for (ti = 0; ti <= 8; ti++) {
        double t = ti / 8.0, tension = b.a + b.b * (t * t * (3 - 2 * t));
        cloud_eval(p, t, &cl);
        for (i = 0; i < NPTS; i++) {
            double ref[3], got[3] = { cl.r[i], cl.g[i], cl.b[i] };
            hermite_ref(n, (const double (*)[3])c, tension, cl.v[i], ref);
            assert_near(max_diff3(ref, got), 0, 1e-14); /* measured 1.11e-15 */
        }
    }
    ta_prog_destroy(&p);
    for (k = 0; k < n; k++) {
        double a0[3], a1[3], m0[3], m1[3];
        fx_value(&fx, (double)k / (double)(n - 1));
        p = fx_prog(&fx);
        eval1(p, 0, a0);
        eval1(p, 1, a1);
        ta_prog_destroy(&p);
        assert_near(max_diff3(a0, c[k]), 0, 2e-15); /* measured 2.22e-16 */
        assert_near(max_diff3(a1, c[k]), 0, 2e-15); /* measured 2.22e-16 */
        if (k + 1 == n)
            break;
        fx_value(&fx, ((double)k + 0.3) / (double)(n - 1));
        p = fx_prog(&fx);
        eval1(p, 0, m0);
        eval1(p, 1, m1);
        ta_prog_destroy(&p);
        assert_true(max_diff3(m0, m1) > 1e-2);
    }
    fx_free(&fx);
}

static void test_hermite_params(void **state)
{
    const struct ta_effect_info *info = ta_effect_info_find("hermite");
    double cols[33][3];
    struct ta_binding b;
    struct ta_error err;
    struct fx fx;
    ta_prog *p;
    double v;
    size_t i;
    (void)state;
    assert_non_null(info);
    assert_int_equal(info->kind, TA_EFFECT_COLOR);
    for (i = 0; i < info->nparams; i++)
        assert_true(info->params[i].doc && strlen(info->params[i].doc) > 0);
    memset(cols, 0, sizeof(cols));
    fx_new(&fx, "hermite", 0);
    assert_int_equal(ta_effect_get_float(fx.col, "tension", &v), 0);
    assert_true(v == 1);
    p = fx_prog(&fx); /* the default black-to-white curve builds */
    ta_prog_destroy(&p);
    assert_int_equal(ta_effect_set_float(fx.col, "tension", 4 + 1e-9, &err), TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_float(fx.col, "tension", -1e-9, &err), TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_float(fx.col, "tension", 4, NULL), 0);
    assert_int_equal(ta_effect_set_float(fx.col, "tension", 0, NULL), 0);
    b.a = 0;
    b.b = 4.5;
    ta_timefn_default(&b.f);
    assert_int_equal(ta_effect_bind(fx.col, "tension", &b, &err), TA_ERR_RANGE);
    b.b = 4;
    assert_int_equal(ta_effect_bind(fx.col, "tension", &b, NULL), 0);
    assert_int_equal(ta_effect_set_colors(fx.col, "colors", 1, (const double (*)[3])cols, &err),
                     TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_colors(fx.col, "colors", 33, (const double (*)[3])cols, &err),
                     TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_colors(fx.col, "colors", 32, (const double (*)[3])cols, NULL), 0);
    p = fx_prog(&fx);
    ta_prog_destroy(&p);
    fx_free(&fx);
}

/* Smooth in time, finite everywhere (extreme colours and tension), and
 * periodic in a looping scene. */
static void test_hermite_time(void **state)
{
    static const double values[] = { -0.5, 0, 1.0 / 62, 0.5, 1, 1.5 };
    double c[32][3];
    struct ta_binding b;
    size_t n, k;
    (void)state;
    for (k = 0; k < 32; k++)
        c[k][0] = c[k][1] = c[k][2] = k % 2 ? 64 : 0;
    for (n = 2; n <= 32; n += 30) {
        struct fx fx;
        struct cloud c0, c1;
        ta_prog *p;
        int ti, i, loop;
        for (loop = 0; loop < 2; loop++) {
            hermite_new(&fx, n, (const double (*)[3])c, loop);
            b.a = 0;
            b.b = 4;
            b.f = fn_make(TA_TIMEFN_POWER, 2);
            assert_int_equal(ta_effect_bind(fx.col, "tension", &b, NULL), 0);
            p = fx_prog(&fx);
            cloud_init(&c0, 31);
            cloud_init(&c1, 31);
            for (ti = 0; ti <= 10; ti++) {
                double t = ti / 10.0 * (1 - 1e-6), dt = 1e-6;
                cloud_eval(p, t, &c0);
                cloud_eval(p, t + dt, &c1);
                check_finite_cloud(&c0);
                for (i = 0; i < NPTS; i++) {
                    /* |d colour / d tension| <= 64 * 2 * (|h10| + |h11|) and
                     * |d tension / dt| <= 8 (<= 8 pi with the loop) */
                    assert_true(fabs(c1.r[i] - c0.r[i]) <= 64 * 2 * 0.3 * 8 * 3.2 * dt);
                    assert_true(fabs(c1.b[i] - c0.b[i]) <= 64 * 2 * 0.3 * 8 * 3.2 * dt);
                }
            }
            if (loop) {
                cloud_eval(p, 0, &c0);
                cloud_eval(p, 1, &c1);
                for (i = 0; i < NPTS; i++) {
                    assert_near(c0.r[i], c1.r[i], 0);
                    assert_near(c0.g[i], c1.g[i], 0);
                    assert_near(c0.b[i], c1.b[i], 0);
                }
            }
            ta_prog_destroy(&p);
            for (k = 0; k < sizeof(values) / sizeof(values[0]); k++) {
                fx_value(&fx, values[k]);
                p = fx_prog(&fx);
                for (ti = 0; ti <= 10; ti++) {
                    double rgb[3];
                    eval1(p, ti / 10.0, rgb);
                    assert_true(isfinite(rgb[0]) && isfinite(rgb[1]) && isfinite(rgb[2]));
                }
                ta_prog_destroy(&p);
            }
            fx_free(&fx);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_palettes_eq5_exact),
        cmocka_unit_test(test_palettes_many),
        cmocka_unit_test(test_palettes_ends),
        cmocka_unit_test(test_palettes_single_color),
        cmocka_unit_test(test_palettes_params),
        cmocka_unit_test(test_palettes_lower_errors),
        cmocka_unit_test(test_palettes_smooth),
        cmocka_unit_test(test_palettes_finite),
        cmocka_unit_test(test_palettes_loop),
        cmocka_unit_test(test_hermite_knots),
        cmocka_unit_test(test_hermite_formula),
        cmocka_unit_test(test_hermite_special),
        cmocka_unit_test(test_hermite_bound),
        cmocka_unit_test(test_hermite_params),
        cmocka_unit_test(test_hermite_time),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
