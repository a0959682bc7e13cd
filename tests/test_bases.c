/*
 * test_bases.c: the base textures (noise, fbm, turbulence, terrain, flame,
 * marble, wood) and the shape stages (scale, power, remap).
 *
 * Every formula is checked at many points and times against the same
 * formula written out again here in plain C over the public noise API
 * (ta_noise3, ta_noise4, ta_fbm3, ta_turbulence3, ta_vnoise3); the 4-D
 * fractal sums are written out octave by octave. Also: the parameter
 * ranges, the time behaviour of bound parameters, smoothness in time and
 * in octaves, finiteness at extreme parameters and points, looping scenes,
 * the weighted sum of terms (eq. 1-2) and the nested shape stack (eq. 3-4).
 */
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

#include <texanim/texanim.h>

#define TWO_PI 6.283185307179586
#define NPTS 64

static const char *const base_names[] = { "noise", "fbm", "turbulence", "terrain", "flame",
                                          "marble", "wood" };
static const char *const shape_names[] = { "scale", "power", "remap" };
static const double times[] = { 0, 0.3, 0.77, 1 };

/* ---- helpers ------------------------------------------------------------ */

struct pts {
    double x[NPTS], y[NPTS], z[NPTS];
};

static void make_pts(struct pts *p, uint64_t seed, double lo, double hi)
{
    int i;
    for (i = 0; i < NPTS; i++) {
        p->x[i] = test_rng_range(&seed, lo, hi);
        p->y[i] = test_rng_range(&seed, lo, hi);
        p->z[i] = test_rng_range(&seed, lo, hi);
    }
}

static ta_scene *scene_new(int loop)
{
    ta_scene *s = NULL;
    struct ta_scene_settings st;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    ta_scene_settings_default(&st);
    st.loop = loop;
    assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
    return s;
}

static ta_effect *add(ta_scene *s, const char *name)
{
    ta_effect *e = NULL;
    struct ta_error err;
    int r = ta_scene_add(s, name, &e, &err);
    if (r != 0)
        print_error("adding %s: %s\n", name, err.msg);
    assert_int_equal(r, 0);
    return e;
}

static void setf(ta_effect *e, const char *key, double v)
{
    struct ta_error err;
    int r = ta_effect_set_float(e, key, v, &err);
    if (r != 0)
        print_error("%s\n", err.msg);
    assert_int_equal(r, 0);
}

static void setv(ta_effect *e, const char *key, double x, double y, double z)
{
    const double v[3] = { x, y, z };
    assert_int_equal(ta_effect_set_vec3(e, key, v, NULL), 0);
}

static void bind(ta_effect *e, const char *key, double a, double b, enum ta_timefn_kind k, double p)
{
    struct ta_binding bd;
    struct ta_error err;
    int r;
    memset(&bd, 0, sizeof(bd));
    ta_timefn_default(&bd.f);
    bd.a = a;
    bd.b = b;
    bd.f.kind = k;
    bd.f.p = p;
    r = ta_effect_bind(e, key, &bd, &err);
    if (r != 0)
        print_error("%s\n", err.msg);
    assert_int_equal(r, 0);
}

static ta_prog *prog(const ta_scene *s)
{
    ta_prog *p = NULL;
    struct ta_error err;
    int r = ta_prog_create(&p, s, NULL, &err);
    if (r != 0)
        print_error("ta_prog_create: %s\n", err.msg);
    assert_int_equal(r, 0);
    return p;
}

/* The scene's value at the points at time t. */
static void values(const ta_scene *s, double t, const struct pts *p, double *v)
{
    ta_prog *pr = prog(s);
    assert_int_equal(ta_eval(pr, t, NPTS, p->x, p->y, p->z, NULL, NULL, NULL, v), 0);
    ta_prog_destroy(&pr);
}

static double value1(const ta_prog *pr, double t, double x, double y, double z)
{
    double v;
    assert_int_equal(ta_eval(pr, t, 1, &x, &y, &z, NULL, NULL, NULL, &v), 0);
    return v;
}

static struct ta_fractal_params fp(double oct, double lac, double gain, int seed)
{
    struct ta_fractal_params f;
    f.octaves = oct;
    f.lacunarity = lac;
    f.gain = gain;
    f.seed = seed;
    return f;
}

/* The 4-D fractal sum, octave by octave: octave i at (P, w) * lac^i (the
 * factor by repeated multiplication), seed + i, weight gain^i, the last
 * octave weighted by the fraction of `oct`; signed noise 2 noise4 - 1. */
static double fractal4(double x, double y, double z, double w, double oct, double lac,
                       double gain, int seed, int wp, int turb)
{
    int full = (int)oct, k;
    double frac = oct - full, f = 1, a = 1, sum = 0;
    for (k = 0; k < full + (frac > 0); k++) {
        double s = 2 * ta_noise4(x * f, y * f, z * f, w * f, seed + k, wp) - 1;
        double wk = k < full ? a : frac * a;
        sum += wk * (turb ? fabs(s) : s);
        f *= lac;
        a *= gain;
    }
    return sum;
}

static double clamp01(double v)
{
    return v < 0 ? 0 : v > 1 ? 1 : v;
}

/* ---- registry ----------------------------------------------------------- */

static void test_registry(void **state)
{
    size_t i, k;
    (void)state;
    for (i = 0; i < sizeof(base_names) / sizeof(base_names[0]); i++) {
        const struct ta_effect_info *ei = ta_effect_info_find(base_names[i]);
        int found = 0;
        assert_non_null(ei);
        assert_int_equal(ei->kind, TA_EFFECT_BASE);
        for (k = 0; k < ei->nparams; k++) {
            const struct ta_param_def *pd = &ei->params[k];
            assert_non_null(pd->doc);
            assert_true(pd->min <= pd->max);
            if (strcmp(pd->key, "weight"))
                continue;
            found = 1;
            assert_int_equal(pd->type, TA_PARAM_FLOAT);
            assert_true(pd->def[0] == 1 && pd->min == -16 && pd->max == 16);
            assert_string_equal(pd->doc, "weight of this term in the sum of base textures");
        }
        assert_true(found);
    }
    for (i = 0; i < sizeof(shape_names) / sizeof(shape_names[0]); i++) {
        const struct ta_effect_info *ei = ta_effect_info_find(shape_names[i]);
        assert_non_null(ei);
        assert_int_equal(ei->kind, TA_EFFECT_SHAPE);
    }
}

/* A value just outside [min, max] of every number parameter (and every
 * component of a vector) is refused with TA_ERR_RANGE; the ends are taken. */
static void test_ranges(void **state)
{
    size_t i, k;
    (void)state;
    for (i = 0; i < 10; i++) {
        const char *name = i < 7 ? base_names[i] : shape_names[i - 7];
        const struct ta_effect_info *ei = ta_effect_info_find(name);
        ta_scene *s = scene_new(0);
        ta_effect *e = add(s, name);
        for (k = 0; k < ei->nparams; k++) {
            const struct ta_param_def *pd = &ei->params[k];
            double dlo = fabs(pd->min) * 1e-9 + 1e-9, dhi = fabs(pd->max) * 1e-9 + 1e-9;
            if (pd->type == TA_PARAM_INT) {
                dlo = dhi = 1;
            }
            if (pd->type == TA_PARAM_FLOAT || pd->type == TA_PARAM_INT || pd->type == TA_PARAM_BOOL) {
                if (pd->type == TA_PARAM_BOOL)
                    dlo = dhi = 1;
                assert_int_equal(ta_effect_set_float(e, pd->key, pd->min - dlo, NULL), TA_ERR_RANGE);
                assert_int_equal(ta_effect_set_float(e, pd->key, pd->max + dhi, NULL), TA_ERR_RANGE);
                assert_int_equal(ta_effect_set_float(e, pd->key, pd->min, NULL), 0);
                assert_int_equal(ta_effect_set_float(e, pd->key, pd->max, NULL), 0);
                assert_int_equal(ta_effect_set_float(e, pd->key, pd->def[0], NULL), 0);
            } else if (pd->type == TA_PARAM_VEC3) {
                int c;
                for (c = 0; c < 3; c++) {
                    double v[3];
                    memcpy(v, pd->def, sizeof(v));
                    v[c] = pd->min - dlo;
                    assert_int_equal(ta_effect_set_vec3(e, pd->key, v, NULL), TA_ERR_RANGE);
                    v[c] = pd->max + dhi;
                    assert_int_equal(ta_effect_set_vec3(e, pd->key, v, NULL), TA_ERR_RANGE);
                }
            } else if (pd->type == TA_PARAM_ENUM) {
                assert_int_equal(ta_effect_set_enum(e, pd->key, "no-such-choice", NULL),
                                 TA_ERR_NOTFOUND);
            }
        }
        /* a binding that leaves the range at either end is refused */
        {
            struct ta_binding bd;
            int wi = -1;
            memset(&bd, 0, sizeof(bd));
            ta_timefn_default(&bd.f);
            for (k = 0; k < ei->nparams; k++)
                if (ei->params[k].type == TA_PARAM_FLOAT) {
                    wi = (int)k;
                    break;
                }
            assert_true(wi >= 0);
            bd.a = ei->params[wi].min;
            bd.b = ei->params[wi].max - ei->params[wi].min + 1;
            assert_int_equal(ta_effect_bind(e, ei->params[wi].key, &bd, NULL), TA_ERR_RANGE);
            bd.b = ei->params[wi].max - ei->params[wi].min;
            assert_int_equal(ta_effect_bind(e, ei->params[wi].key, &bd, NULL), 0);
        }
        ta_scene_destroy(&s);
    }
}

/* ---- formulas ----------------------------------------------------------- */

static void test_noise_formula(void **state)
{
    struct pts p;
    double v[NPTS];
    size_t ti;
    int i, pass;
    (void)state;
    make_pts(&p, 11, -3, 3);
    for (pass = 0; pass < 2; pass++) {
        ta_scene *s = scene_new(0);
        ta_effect *e = add(s, "noise");
        double sc = pass ? 2.7 : 4, ox = pass ? 0.3 : 0, oy = pass ? -1.2 : 0, oz = pass ? 5.5 : 0;
        int seed = pass ? -17 : 0;
        if (pass) {
            setf(e, "scale", sc);
            setv(e, "offset", ox, oy, oz);
            setf(e, "seed", seed);
        }
        for (ti = 0; ti < 4; ti++) {
            values(s, times[ti], &p, v);
            for (i = 0; i < NPTS; i++)
                assert_near(v[i],
                            ta_noise3(sc * p.x[i] + ox, sc * p.y[i] + oy, sc * p.z[i] + oz, seed), 0);
        }
        /* evolving: 4-D noise at w = evolve * ntime */
        setf(e, "evolve", 1.7);
        for (ti = 0; ti < 4; ti++) {
            double t = times[ti];
            values(s, t, &p, v);
            for (i = 0; i < NPTS; i++)
                assert_near(v[i], ta_noise4(sc * p.x[i] + ox, sc * p.y[i] + oy, sc * p.z[i] + oz,
                                            1.7 * t, seed, 0), 0);
        }
        ta_scene_destroy(&s);
    }
}

static void test_fbm_turbulence_formula(void **state)
{
    struct pts p;
    double v[NPTS];
    size_t ti;
    int i, turb;
    (void)state;
    make_pts(&p, 12, -2, 2);
    for (turb = 0; turb < 2; turb++) {
        ta_scene *s = scene_new(0);
        ta_effect *e = add(s, turb ? "turbulence" : "fbm");
        struct ta_fractal_params f = fp(4.6, 2.3, 0.55, 9);
        double amp = 1.3, sc = 3.1;
        setf(e, "scale", sc);
        setv(e, "offset", 0.25, -0.5, 0.37);
        setf(e, "octaves", f.octaves);
        setf(e, "lacunarity", f.lacunarity);
        setf(e, "gain", f.gain);
        setf(e, "amplitude", amp);
        setf(e, "seed", f.seed);
        for (ti = 0; ti < 4; ti++) {
            values(s, times[ti], &p, v);
            for (i = 0; i < NPTS; i++) {
                double x = sc * p.x[i] + 0.25, y = sc * p.y[i] - 0.5, z = sc * p.z[i] + 0.37;
                double want = turb ? amp * ta_turbulence3(x, y, z, &f)
                                   : 0.5 + 0.5 * amp * ta_fbm3(x, y, z, &f);
                assert_near(v[i], want, 0);
                if (turb)
                    assert_true(v[i] >= 0 && v[i] <= amp * ta_fractal_amplitude(&f));
            }
        }
        setf(e, "evolve", 2.5);
        for (ti = 0; ti < 4; ti++) {
            double t = times[ti];
            values(s, t, &p, v);
            for (i = 0; i < NPTS; i++) {
                double x = sc * p.x[i] + 0.25, y = sc * p.y[i] - 0.5, z = sc * p.z[i] + 0.37;
                double sum = fractal4(x, y, z, 2.5 * t, f.octaves, f.lacunarity, f.gain, f.seed, 0, turb);
                /* measured 3.33e-16 */
                assert_near(v[i], turb ? amp * sum : 0.5 + 0.5 * amp * sum, 3e-15);
            }
        }
        ta_scene_destroy(&s);
    }
}

/* The planet of fig. 3: alt = (1 - t^2/2) * fractal(P, 8, 2, 0.5 + 0.2 t). */
static void test_terrain_planet(void **state)
{
    struct pts p;
    double v[NPTS];
    size_t ti;
    int i;
    ta_scene *s = scene_new(0);
    ta_effect *e = add(s, "terrain");
    (void)state;
    make_pts(&p, 13, -1, 1);
    /* static first, with a sea level */
    setf(e, "sea_level", 0.1);
    setf(e, "altitude", 1.5);
    values(s, 0.5, &p, v);
    for (i = 0; i < NPTS; i++) {
        struct ta_fractal_params f = fp(8, 2, 0.5, 0);
        double h = ta_fbm3(2 * p.x[i], 2 * p.y[i], 2 * p.z[i], &f);
        assert_near(v[i], 0.5 + 0.5 * 1.5 * (h - 0.1), 0);
    }
    setf(e, "sea_level", 0);
    bind(e, "gain", 0.5, 0.2, TA_TIMEFN_IDENTITY, 0);
    bind(e, "altitude", 1, -0.5, TA_TIMEFN_POWER, 2);
    for (ti = 0; ti < 4; ti++) {
        double t = times[ti];
        struct ta_fractal_params f = fp(8, 2, 0.5 + 0.2 * t, 0);
        double alt = 1 - t * t / 2;
        values(s, t, &p, v);
        for (i = 0; i < NPTS; i++)
            assert_near(v[i], 0.5 + 0.5 * alt * ta_fbm3(2 * p.x[i], 2 * p.y[i], 2 * p.z[i], &f), 0);
    }
    /* the ends: gain 0.5, altitude 1 at t = 0; gain 0.7, altitude 0.5 at t = 1;
     * outside [0,1] the bound values stay at the ends */
    {
        double v0[NPTS], v1[NPTS], vm[NPTS], vp[NPTS];
        struct ta_fractal_params f0 = fp(8, 2, 0.5, 0), f1 = fp(8, 2, 0.7, 0);
        values(s, 0, &p, v0);
        values(s, 1, &p, v1);
        values(s, -0.5, &p, vm);
        values(s, 1.5, &p, vp);
        for (i = 0; i < NPTS; i++) {
            assert_near(v0[i], 0.5 + 0.5 * ta_fbm3(2 * p.x[i], 2 * p.y[i], 2 * p.z[i], &f0), 0);
            assert_near(v1[i], 0.5 + 0.25 * ta_fbm3(2 * p.x[i], 2 * p.y[i], 2 * p.z[i], &f1), 0);
            assert_near(vm[i], v0[i], 0);
            assert_near(vp[i], v1[i], 0);
        }
    }
    ta_scene_destroy(&s);
}

static double flame_ref(double x, double y, double z, double px, double py, double base,
                        double height, double width, double center, double amp, double sc,
                        double stretch, double oct, int seed)
{
    struct ta_fractal_params f = fp(oct, 2, 0.5, seed);
    double h = (py - base) / height, env = 1 - h, u;
    if (width > 0) {
        u = (px - center) / width;
        env -= u * u;
    }
    return clamp01(env - amp * ta_turbulence3(x * sc, (y * sc) * (1 / stretch), z * sc, &f));
}

static void test_flame_formula(void **state)
{
    struct pts p;
    double v[NPTS];
    size_t ti;
    int i, anchored, n01 = 0;
    (void)state;
    make_pts(&p, 14, -1.5, 1.5);
    /* defaults, no motion */
    {
        ta_scene *s = scene_new(0);
        add(s, "flame");
        for (ti = 0; ti < 4; ti++) {
            values(s, times[ti], &p, v);
            for (i = 0; i < NPTS; i++) {
                assert_near(v[i], flame_ref(p.x[i], p.y[i], p.z[i], p.x[i], p.y[i], -1, 2, 0.6, 0,
                                            0.8, 3, 2, 5, 0), 0);
                n01 += v[i] > 0 && v[i] < 1;
            }
        }
        assert_true(n01 > 10); /* not all clamped */
        ta_scene_destroy(&s);
    }
    /* with a linear motion: the envelope stays (anchored) or moves along */
    for (anchored = 0; anchored < 2; anchored++) {
        ta_scene *s = scene_new(0);
        ta_effect *m = add(s, "linear"), *e = add(s, "flame");
        setv(m, "direction", 0.1, -1, 0.2);
        setf(m, "speed", 1.5);
        setf(e, "anchored", anchored);
        setf(e, "base", -0.7);
        setf(e, "height", 1.6);
        setf(e, "width", anchored ? 0.8 : 0);
        setf(e, "center", 0.1);
        setf(e, "amplitude", 0.6);
        setf(e, "scale", 2.5);
        setf(e, "stretch", 3);
        setf(e, "octaves", 3.5);
        setf(e, "seed", 4);
        for (ti = 0; ti < 4; ti++) {
            double t = times[ti], d = 1.5 * t;
            values(s, t, &p, v);
            for (i = 0; i < NPTS; i++) {
                double x = p.x[i] + 0.1 * d, y = p.y[i] - d, z = p.z[i] + 0.2 * d;
                double ax = anchored ? p.x[i] : x, ay = anchored ? p.y[i] : y;
                assert_near(v[i], flame_ref(x, y, z, ax, ay, -0.7, 1.6, anchored ? 0.8 : 0, 0.1,
                                            0.6, 2.5, 3, 3.5, 4), 0);
            }
        }
        ta_scene_destroy(&s);
    }
    /* flames are brighter at the bottom: the mean falls with height */
    {
        ta_scene *s = scene_new(0);
        ta_prog *pr;
        double lo = 0, hi = 0;
        add(s, "flame");
        pr = prog(s);
        for (i = 0; i < 200; i++) {
            double x = -0.3 + 0.003 * i;
            lo += value1(pr, 0, x, -0.8, 0.1);
            hi += value1(pr, 0, x, 0.6, 0.1);
        }
        assert_true(lo > hi + 20);
        ta_prog_destroy(&pr);
        ta_scene_destroy(&s);
    }
}

static void test_marble_formula(void **state)
{
    struct pts p;
    double v[NPTS];
    size_t ti;
    int i;
    ta_scene *s = scene_new(0);
    ta_effect *e = add(s, "marble");
    struct ta_fractal_params f = fp(3.3, 2, 0.5, 21);
    (void)state;
    make_pts(&p, 15, -2, 2);
    setv(e, "direction", 0.6, -0.3, 1.1);
    setf(e, "frequency", 7.5);
    setf(e, "turbulence", 0.8);
    setf(e, "scale", 2.2);
    setv(e, "offset", 0, 0, 0.37);
    setf(e, "octaves", f.octaves);
    setf(e, "seed", f.seed);
    bind(e, "phase", 0, TWO_PI, TA_TIMEFN_IDENTITY, 0);
    for (ti = 0; ti < 4; ti++) {
        double t = times[ti];
        values(s, t, &p, v);
        for (i = 0; i < NPTS; i++) {
            double tu = ta_turbulence3(2.2 * p.x[i], 2.2 * p.y[i], 2.2 * p.z[i] + 0.37, &f);
            double d = p.x[i] * 0.6 + p.y[i] * -0.3 + p.z[i] * 1.1;
            assert_near(v[i], 0.5 + 0.5 * sin(7.5 * (d + 0.8 * tu) + TWO_PI * t), 0);
            assert_true(v[i] >= 0 && v[i] <= 1);
        }
    }
    /* a phase of 2 pi at t = 1 gives the t = 0 texture again */
    {
        double v0[NPTS], v1[NPTS];
        values(s, 0, &p, v0);
        values(s, 1, &p, v1);
        for (i = 0; i < NPTS; i++)
            assert_near(v0[i], v1[i], 7e-15); /* measured 7.77e-16 */
    }
    ta_scene_destroy(&s);
}

static double wood_ref(double x, double y, double z, const double axis[3], const double c[3],
                       double rings, double turb, double sc, const double off[3], int seed,
                       double phase, int saw)
{
    double j[3], q[3], a[3], m = 0, len, d, r2 = 0, ph;
    int k;
    ta_vnoise3(sc * x + off[0], sc * y + off[1], sc * z + off[2], seed, j);
    q[0] = x + turb * (2 * j[0] - 1) - c[0];
    q[1] = y + turb * (2 * j[1] - 1) - c[1];
    q[2] = z + turb * (2 * j[2] - 1) - c[2];
    for (k = 0; k < 3; k++)
        m = fmax(m, fabs(axis[k]));
    for (k = 0; k < 3; k++)
        a[k] = axis[k] / m;
    len = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (k = 0; k < 3; k++)
        a[k] /= len;
    d = q[0] * a[0] + q[1] * a[1] + q[2] * a[2];
    for (k = 0; k < 3; k++) {
        double pk = q[k] - a[k] * d;
        r2 += pk * pk;
    }
    if (saw) {
        ph = rings * sqrt(r2) + phase * (1 / TWO_PI);
        return ph - floor(ph);
    }
    return 0.5 + 0.5 * sin(TWO_PI * rings * sqrt(r2) + phase);
}

static void test_wood_formula(void **state)
{
    struct pts p;
    double v[NPTS];
    size_t ti;
    int i, saw;
    (void)state;
    make_pts(&p, 16, -2, 2);
    for (saw = 0; saw < 2; saw++) {
        ta_scene *s = scene_new(0);
        ta_effect *e = add(s, "wood");
        const double axis[3] = { 0.3, 2, -0.4 }, c[3] = { 0.2, -0.1, 0.5 }, off[3] = { 1, 2, 0.37 };
        setv(e, "axis", axis[0], axis[1], axis[2]);
        setv(e, "center", c[0], c[1], c[2]);
        setf(e, "rings", 5.5);
        setf(e, "turbulence", 0.15);
        setf(e, "scale", 1.7);
        setv(e, "offset", off[0], off[1], off[2]);
        setf(e, "seed", 3);
        assert_int_equal(ta_effect_set_enum(e, "profile", saw ? "saw" : "sine", NULL), 0);
        bind(e, "phase", 1, 3, TA_TIMEFN_SMOOTHSTEP, 0);
        for (ti = 0; ti < 4; ti++) {
            double t = times[ti], ph = 1 + 3 * t * t * (3 - 2 * t);
            values(s, t, &p, v);
            for (i = 0; i < NPTS; i++) {
                assert_near(v[i], wood_ref(p.x[i], p.y[i], p.z[i], axis, c, 5.5, 0.15, 1.7, off, 3,
                                           ph, saw), 7e-14); /* measured 7.11e-15 */
                assert_true(v[i] >= 0 && v[i] <= 1);
            }
        }
        ta_scene_destroy(&s);
    }
    /* points on the axis (r = 0) with no jitter: 0.5 + 0.5 sin(phase) */
    {
        ta_scene *s = scene_new(0);
        ta_effect *e = add(s, "wood");
        ta_prog *pr;
        setf(e, "turbulence", 0);
        setf(e, "phase", 0.7);
        setv(e, "center", 1, 2, 3);
        pr = prog(s);
        for (i = -5; i <= 5; i++)
            assert_near(value1(pr, 0.5, 1, 2, 3 + i * 0.37), 0.5 + 0.5 * sin(0.7), 0);
        /* concentric rings: the value depends only on the distance from the axis */
        /* measured 5.33e-15 */
        assert_near(value1(pr, 0, 1.3, 2, 0), value1(pr, 0, 1, 2.3, 7), 5e-14);
        ta_prog_destroy(&pr);
        /* a zero axis is refused when the program is built */
        setv(e, "axis", 0, 0, 0);
        assert_int_equal(ta_prog_create(&pr, s, NULL, NULL), TA_ERR_RANGE);
        assert_null(pr);
        /* tiny and huge axes are normalised without under- or overflow */
        setv(e, "axis", 0, 0, 1e-300);
        pr = prog(s);
        assert_near(value1(pr, 0.5, 1, 2, 9), 0.5 + 0.5 * sin(0.7), 0);
        ta_prog_destroy(&pr);
        setv(e, "axis", 1e6, 1e6, 1e6);
        pr = prog(s);
        assert_near(value1(pr, 0.5, 2, 3, 4), 0.5 + 0.5 * sin(0.7), 7e-14); /* measured 7.33e-15 */
        ta_prog_destroy(&pr);
        ta_scene_destroy(&s);
    }
}

/* ---- shapes ------------------------------------------------------------- */

static void test_shapes_formula(void **state)
{
    struct pts p;
    double v[NPTS];
    size_t ti;
    int i, k;
    (void)state;
    make_pts(&p, 17, -3, 3);
    /* scale (bound factor and offset), power (bound exponent), remap */
    for (k = 0; k < 4; k++) {
        ta_scene *s = scene_new(0);
        ta_effect *b = add(s, "turbulence"), *e;
        struct ta_fractal_params f = fp(6, 2, 0.5, 0);
        setf(b, "amplitude", 1.4);
        switch (k) {
        case 0:
            e = add(s, "scale");
            bind(e, "factor", 1, -0.5, TA_TIMEFN_POWER, 2);
            bind(e, "offset", 0, 0.25, TA_TIMEFN_POWER, 2);
            break;
        case 1:
            e = add(s, "power");
            bind(e, "exponent", 0.5, 2, TA_TIMEFN_IDENTITY, 0);
            break;
        case 2:
            e = add(s, "remap");
            setf(e, "lo", 0.2);
            setf(e, "hi", 0.9);
            break;
        default:
            e = add(s, "remap");
            setf(e, "lo", 0.2);
            bind(e, "hi", 0.5, 0.6, TA_TIMEFN_IDENTITY, 0);
            assert_int_equal(ta_effect_set_enum(e, "curve", "smooth", NULL), 0);
            break;
        }
        for (ti = 0; ti < 4; ti++) {
            double t = times[ti];
            values(s, t, &p, v);
            for (i = 0; i < NPTS; i++) {
                double q = 1.4 * ta_turbulence3(4 * p.x[i], 4 * p.y[i], 4 * p.z[i], &f), want, u;
                switch (k) {
                case 0: want = 0.25 * t * t + (1 - 0.5 * t * t) * q; break;
                case 1: want = pow(clamp01(q), 0.5 + 2 * t); break;
                case 2: want = clamp01((q - 0.2) / 0.7); break;
                default:
                    u = clamp01((q - 0.2) / (0.5 + 0.6 * t - 0.2));
                    want = u * u * (3 - 2 * u);
                    break;
                }
                assert_near(v[i], want, 0);
            }
        }
        ta_scene_destroy(&s);
    }
}

/* A stack of shapes is the nested composition in order (eq. 3-4):
 * v = g3(g2(g1(q))), and another order gives another composition. */
static void test_shape_stack_order(void **state)
{
    struct pts p;
    double v[NPTS], w[NPTS];
    size_t ti;
    int i;
    ta_scene *s = scene_new(0), *s2 = scene_new(0);
    ta_effect *e;
    (void)state;
    make_pts(&p, 18, -2, 2);
    add(s, "noise");
    e = add(s, "scale");
    setf(e, "factor", 2);
    setf(e, "offset", -0.4);
    e = add(s, "power");
    bind(e, "exponent", 1.5, 1, TA_TIMEFN_EASE_IN, 0);
    e = add(s, "remap");
    setf(e, "lo", 0.1);
    setf(e, "hi", 0.8);
    assert_int_equal(ta_effect_set_enum(e, "curve", "smooth", NULL), 0);
    /* the same stages in the reverse order */
    add(s2, "noise");
    e = add(s2, "remap");
    setf(e, "lo", 0.1);
    setf(e, "hi", 0.8);
    assert_int_equal(ta_effect_set_enum(e, "curve", "smooth", NULL), 0);
    e = add(s2, "power");
    bind(e, "exponent", 1.5, 1, TA_TIMEFN_EASE_IN, 0);
    e = add(s2, "scale");
    setf(e, "factor", 2);
    setf(e, "offset", -0.4);
    for (ti = 0; ti < 4; ti++) {
        double t = times[ti], ex = 1.5 + (1 - cos(t * 1.5707963267948966));
        int differ = 0;
        values(s, t, &p, v);
        values(s2, t, &p, w);
        for (i = 0; i < NPTS; i++) {
            double q = ta_noise3(4 * p.x[i], 4 * p.y[i], 4 * p.z[i], 0), g, u;
            g = pow(clamp01(-0.4 + 2 * q), ex);
            u = clamp01((g - 0.1) / 0.7);
            assert_near(v[i], u * u * (3 - 2 * u), 3e-15); /* measured 3.33e-16 */
            u = clamp01((q - 0.1) / 0.7);
            g = -0.4 + 2 * pow(u * u * (3 - 2 * u), ex);
            assert_near(w[i], g, 8e-15); /* measured 8.88e-16 */
            differ += fabs(v[i] - w[i]) > 1e-3;
        }
        assert_true(differ > 0);
    }
    ta_scene_destroy(&s);
    ta_scene_destroy(&s2);
}

/* remap needs lo < hi at every time; the check runs in ta_prog_create. */
static void test_remap_order_check(void **state)
{
    struct {
        int lo_bound, hi_bound;
        double la, lb, ha, hb;
        enum ta_timefn_kind lf, hf;
        int ok;
    } cases[] = {
        { 0, 0, 0.5, 0, 0.5, 0, 0, 0, 0 },      /* lo == hi */
        { 0, 0, 0.7, 0, 0.2, 0, 0, 0, 0 },      /* lo > hi */
        { 0, 0, 0.2, 0, 0.7, 0, 0, 0, 1 },
        { 1, 0, 0, 1, 0.5, 0, TA_TIMEFN_IDENTITY, 0, 0 },   /* lo crosses hi */
        { 0, 1, 0.25, 0, 0.75, -0.5, 0, TA_TIMEFN_IDENTITY, 0 }, /* hi reaches lo */
        { 0, 1, 0.25, 0, 0.75, -0.25, 0, TA_TIMEFN_IDENTITY, 1 },
        /* the same time function: hi - lo = 0.1 throughout */
        { 1, 1, 0, 0.5, 0.1, 0.5, TA_TIMEFN_SMOOTHSTEP, TA_TIMEFN_SMOOTHSTEP, 1 },
        /* different functions with overlapping ranges: refused */
        { 1, 1, 0, 0.5, 0.1, 0.5, TA_TIMEFN_SMOOTHSTEP, TA_TIMEFN_IDENTITY, 0 },
        /* different functions with separate ranges */
        { 1, 1, 0, 0.3, 0.4, 0.5, TA_TIMEFN_SMOOTHSTEP, TA_TIMEFN_IDENTITY, 1 },
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
        ta_scene *s = scene_new(0);
        ta_effect *e;
        ta_prog *pr = NULL;
        struct ta_error err;
        int c;
        add(s, "noise");
        e = add(s, "remap");
        for (c = 0; c < 2; c++) {
            if (cases[i].lo_bound)
                bind(e, "lo", cases[i].la, cases[i].lb, cases[i].lf, 0);
            else
                setf(e, "lo", cases[i].la);
            if (cases[i].hi_bound)
                bind(e, "hi", cases[i].ha, cases[i].hb, cases[i].hf, 0);
            else
                setf(e, "hi", cases[i].ha);
            assert_int_equal(ta_effect_set_enum(e, "curve", c ? "smooth" : "linear", NULL), 0);
            memset(&err, 0, sizeof(err));
            if (cases[i].ok) {
                assert_int_equal(ta_prog_create(&pr, s, NULL, &err), 0);
                ta_prog_destroy(&pr);
            } else {
                assert_int_equal(ta_prog_create(&pr, s, NULL, &err), TA_ERR_RANGE);
                assert_null(pr);
                assert_int_equal(err.code, TA_ERR_RANGE);
                assert_non_null(strstr(err.msg, "remap: lo must be below hi"));
            }
        }
        ta_scene_destroy(&s);
    }
}

/* ---- sums of terms ------------------------------------------------------ */

/* eq. 1: a sum of weighted terms is the weighted sum of each term alone;
 * eq. 2: a weight bound to a + b f(t) with a = 0 gives w f(t) q. */
static void test_weighted_sum(void **state)
{
    struct pts p;
    double v[NPTS], a[NPTS], b[NPTS];
    size_t ti;
    int i;
    ta_scene *s = scene_new(0), *sa = scene_new(0), *sb = scene_new(0), *sw = scene_new(0);
    ta_effect *e;
    (void)state;
    make_pts(&p, 19, -2, 2);
    e = add(s, "marble");
    setf(e, "weight", 0.7);
    e = add(s, "wood");
    setf(e, "weight", -0.45);
    add(sa, "marble");
    add(sb, "wood");
    e = add(sw, "terrain");
    bind(e, "weight", 0, 0.8, TA_TIMEFN_EASE_OUT, 0);
    for (ti = 0; ti < 4; ti++) {
        double t = times[ti], ft = sin(t * 1.5707963267948966);
        values(s, t, &p, v);
        values(sa, t, &p, a);
        values(sb, t, &p, b);
        for (i = 0; i < NPTS; i++)
            assert_near(v[i], 0.7 * a[i] - 0.45 * b[i], 0);
        values(sw, t, &p, v);
        for (i = 0; i < NPTS; i++) {
            struct ta_fractal_params f = fp(8, 2, 0.5, 0);
            double q = 0.5 + 0.5 * ta_fbm3(2 * p.x[i], 2 * p.y[i], 2 * p.z[i], &f);
            assert_near(v[i], 0.8 * ft * q, 0);
            if (t == 0)
                assert_true(v[i] == 0);
        }
    }
    ta_scene_destroy(&s);
    ta_scene_destroy(&sa);
    ta_scene_destroy(&sb);
    ta_scene_destroy(&sw);
}

/* ---- time, octaves, loops ----------------------------------------------- */

/* A small change of time gives a small change of value, for evolving
 * noise and bound parameters alike. */
static void test_smooth_in_time(void **state)
{
    const char *names[] = { "noise", "fbm", "turbulence", "flame", "terrain", "marble", "wood" };
    struct pts p;
    size_t n;
    int i;
    (void)state;
    make_pts(&p, 20, -1, 1);
    for (n = 0; n < sizeof(names) / sizeof(names[0]); n++) {
        ta_scene *s = scene_new(0);
        ta_effect *e = add(s, names[n]);
        ta_prog *pr;
        double t;
        if (n < 4)
            setf(e, "evolve", 3);
        if (n == 4)
            bind(e, "gain", 0.5, 0.2, TA_TIMEFN_IDENTITY, 0);
        if (n >= 5)
            bind(e, "phase", 0, 6, TA_TIMEFN_IDENTITY, 0);
        pr = prog(s);
        assert_true(ta_prog_uses_time(pr));
        for (t = 0; t < 1; t += 0.125) {
            double v0[NPTS], v1[NPTS];
            int moved = 0;
            assert_int_equal(ta_eval(pr, t, NPTS, p.x, p.y, p.z, NULL, NULL, NULL, v0), 0);
            assert_int_equal(ta_eval(pr, t + 1e-7, NPTS, p.x, p.y, p.z, NULL, NULL, NULL, v1), 0);
            for (i = 0; i < NPTS; i++) {
                assert_near(v0[i], v1[i], 9e-6); /* measured 9.66e-07 */
                moved += v0[i] != v1[i];
            }
            assert_true(moved > 0);
        }
        ta_prog_destroy(&pr);
        ta_scene_destroy(&s);
    }
}

/* Octaves are continuous: 3.999 and 4 octaves give nearly the same value. */
static void test_smooth_in_octaves(void **state)
{
    const char *names[] = { "fbm", "turbulence", "terrain", "flame", "marble" };
    struct pts p;
    size_t n;
    int i, ev;
    (void)state;
    make_pts(&p, 21, -2, 2);
    for (ev = 0; ev < 2; ev++)
        for (n = 0; n < sizeof(names) / sizeof(names[0]); n++) {
            ta_scene *s = scene_new(0);
            ta_effect *e = add(s, names[n]);
            double a[NPTS], b[NPTS], c[NPTS];
            if (ev && (n == 0 || n == 1 || n == 3))
                setf(e, "evolve", 2);
            setf(e, "octaves", 3.999);
            values(s, 0.4, &p, a);
            setf(e, "octaves", 4);
            values(s, 0.4, &p, b);
            setf(e, "octaves", 4.001);
            values(s, 0.4, &p, c);
            for (i = 0; i < NPTS; i++) {
                assert_near(a[i], b[i], 1e-3);
                assert_near(c[i], b[i], 5e-4); /* measured 5.73e-05 */
            }
            ta_scene_destroy(&s);
        }
}

/* In a looping scene an evolving texture gives the same values at ntime 0
 * and 1: evolve is rounded to a whole period (2.6 -> 3) and so is the
 * lacunarity (2.3 -> 2). Between the ends it is the 4-D sum with that
 * period. A bound evolve is refused there. */
static void test_loop(void **state)
{
    const char *names[] = { "noise", "fbm", "turbulence", "flame" };
    struct pts p;
    size_t n;
    int i;
    (void)state;
    make_pts(&p, 22, -2, 2);
    for (n = 0; n < sizeof(names) / sizeof(names[0]); n++) {
        ta_scene *s = scene_new(1);
        ta_effect *e = add(s, names[n]);
        double v0[NPTS], v1[NPTS], vm[NPTS];
        setf(e, "evolve", 2.6);
        if (n == 1 || n == 2)
            setf(e, "lacunarity", 2.3);
        values(s, 0, &p, v0);
        values(s, 1, &p, v1);
        values(s, 0.37, &p, vm);
        for (i = 0; i < NPTS; i++) {
            double x = 4 * p.x[i], y = 4 * p.y[i], z = 4 * p.z[i], want;
            assert_near(v0[i], v1[i], 0);
            switch (n) {
            case 0: want = ta_noise4(x, y, z, 3 * 0.37, 0, 3); break;
            case 1: want = 0.5 + 0.5 * fractal4(x, y, z, 3 * 0.37, 6, 2, 0.5, 0, 3, 0); break;
            case 2: want = fractal4(x, y, z, 3 * 0.37, 6, 2, 0.5, 0, 3, 1); break;
            default: {
                double h = (p.y[i] + 1) / 2, u = p.x[i] / 0.6;
                want = clamp01(1 - h - u * u - 0.8 * fractal4(3 * p.x[i], (3 * p.y[i]) * 0.5, 3 * p.z[i],
                                                               3 * 0.37, 5, 2, 0.5, 0, 3, 1));
                break;
            }
            }
            assert_near(vm[i], want, 1e-15); /* measured 1.67e-16 */
        }
        /* a small evolve still loops (period 1) */
        setf(e, "evolve", 0.2);
        values(s, 0, &p, v0);
        values(s, 1, &p, v1);
        for (i = 0; i < NPTS; i++)
            assert_near(v0[i], v1[i], 0);
        /* a bound evolve cannot set a period */
        bind(e, "evolve", 1, 2, TA_TIMEFN_IDENTITY, 0);
        {
            ta_prog *pr = NULL;
            assert_int_equal(ta_prog_create(&pr, s, NULL, NULL), TA_ERR_UNSUPPORTED);
            assert_null(pr);
        }
        ta_scene_destroy(&s);
    }
    /* without loop, evolve is not rounded: 2.6 cells, no w period */
    {
        ta_scene *s = scene_new(0);
        ta_effect *e = add(s, "noise");
        double v1[NPTS];
        setf(e, "evolve", 2.6);
        values(s, 1, &p, v1);
        for (i = 0; i < NPTS; i++)
            assert_near(v1[i], ta_noise4(4 * p.x[i], 4 * p.y[i], 4 * p.z[i], 2.6, 0, 0), 0);
        ta_scene_destroy(&s);
    }
}

/* ---- stability ---------------------------------------------------------- */

/* No NaN or infinity for extreme in-range parameters (each at its minimum,
 * maximum or default), at lattice points, the origin, far points and times
 * outside [0,1]. */
static void test_finite(void **state)
{
    static const double coords[] = { 0, 1, -1, 0.5, 1e-300, 288, 289, 1e6, -1e6, 1e12, -1e15,
                                     1e300, -1e300, 1.7976931348623157e308 };
    static const double ts[] = { -2, 0, 0.5, 1, 3 };
    enum { NC = sizeof(coords) / sizeof(coords[0]), N = NC * NC };
    static double x[N], y[N], z[N], v[N], r[N], g[N], b[N];
    uint64_t seed = 77;
    size_t n, k, ti;
    int i, trial, loop;
    (void)state;
    for (i = 0; i < N; i++) {
        x[i] = coords[i % NC];
        y[i] = coords[i / NC];
        z[i] = coords[(i * 7 + 3) % NC];
    }
    for (n = 0; n < 10; n++) {
        const char *name = n < 7 ? base_names[n] : shape_names[n - 7];
        const struct ta_effect_info *ei = ta_effect_info_find(name);
        for (trial = 0; trial < 12; trial++) {
            for (loop = 0; loop < 2; loop++) {
                ta_scene *s = scene_new(loop);
                ta_effect *e;
                ta_prog *pr = NULL;
                int rc;
                if (n >= 7) {
                    ta_effect *bt = add(s, "turbulence");
                    setf(bt, "amplitude", 16);
                    setf(bt, "gain", 1);
                    setf(bt, "octaves", 16);
                    setf(bt, "weight", trial & 1 ? 16 : -16);
                }
                e = add(s, name);
                for (k = 0; k < ei->nparams; k++) {
                    const struct ta_param_def *pd = &ei->params[k];
                    uint64_t pick = trial < 2 ? (uint64_t)trial : test_rng_next(&seed) % 3;
                    double val = pick == 0 ? pd->min : pick == 1 ? pd->max : pd->def[0];
                    if (pd->type == TA_PARAM_FLOAT || pd->type == TA_PARAM_INT || pd->type == TA_PARAM_BOOL) {
                        if (trial >= 6 && pd->type == TA_PARAM_FLOAT && pick != 2 && !loop) {
                            /* a binding over the whole range */
                            bind(e, pd->key, pd->min, pd->max - pd->min,
                                 trial & 1 ? TA_TIMEFN_IDENTITY : TA_TIMEFN_INVERSE, 0);
                        } else {
                            setf(e, pd->key, val);
                        }
                    } else if (pd->type == TA_PARAM_VEC3) {
                        if (pick == 2)
                            setv(e, pd->key, pd->def[0], pd->def[1], pd->def[2]);
                        else
                            setv(e, pd->key, val, pick == 1 ? pd->min : val, val);
                    }
                }
                rc = ta_prog_create(&pr, s, NULL, NULL);
                if (rc != 0) {
                    /* only an empty remap band is a legal refusal */
                    assert_string_equal(name, "remap");
                    assert_int_equal(rc, TA_ERR_RANGE);
                    ta_scene_destroy(&s);
                    continue;
                }
                for (ti = 0; ti < sizeof(ts) / sizeof(ts[0]); ti++) {
                    assert_int_equal(ta_eval(pr, ts[ti], N, x, y, z, r, g, b, v), 0);
                    for (i = 0; i < N; i++) {
                        if (!isfinite(v[i]) || !isfinite(r[i]))
                            print_error("%s trial %d loop %d t %g at (%g, %g, %g): %g\n", name, trial,
                                        loop, ts[ti], x[i], y[i], z[i], v[i]);
                        assert_true(isfinite(v[i]) && isfinite(r[i]) && isfinite(g[i]) && isfinite(b[i]));
                    }
                }
                ta_prog_destroy(&pr);
                ta_scene_destroy(&s);
            }
        }
    }
}

/* The float evaluator stays close to the double one for moderate input. */
static void test_float_close(void **state)
{
    struct pts p;
    size_t n;
    int i;
    (void)state;
    make_pts(&p, 23, -1.5, 1.5);
    for (n = 0; n < 10; n++) {
        const char *name = n < 7 ? base_names[n] : shape_names[n - 7];
        ta_scene *s = scene_new(0);
        ta_prog *pr;
        float xf[NPTS], yf[NPTS], zf[NPTS], vf[NPTS];
        double xd[NPTS], yd[NPTS], zd[NPTS], vd[NPTS];
        if (n >= 7)
            add(s, "fbm");
        add(s, name);
        pr = prog(s);
        for (i = 0; i < NPTS; i++) {
            xf[i] = (float)p.x[i];
            yf[i] = (float)p.y[i];
            zf[i] = (float)p.z[i];
            xd[i] = xf[i];
            yd[i] = yf[i];
            zd[i] = zf[i];
        }
        assert_int_equal(ta_eval(pr, 0.25, NPTS, xd, yd, zd, NULL, NULL, NULL, vd), 0);
        assert_int_equal(ta_evalf(pr, 0.25f, NPTS, xf, yf, zf, NULL, NULL, NULL, vf), 0);
        for (i = 0; i < NPTS; i++)
            assert_near(vf[i], vd[i], 3e-5); /* measured 3.2e-06 */
        ta_prog_destroy(&pr);
        ta_scene_destroy(&s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_registry),
        cmocka_unit_test(test_ranges),
        cmocka_unit_test(test_noise_formula),
        cmocka_unit_test(test_fbm_turbulence_formula),
        cmocka_unit_test(test_terrain_planet),
        cmocka_unit_test(test_flame_formula),
        cmocka_unit_test(test_marble_formula),
        cmocka_unit_test(test_wood_formula),
        cmocka_unit_test(test_shapes_formula),
        cmocka_unit_test(test_shape_stack_order),
        cmocka_unit_test(test_remap_order_check),
        cmocka_unit_test(test_weighted_sum),
        cmocka_unit_test(test_smooth_in_time),
        cmocka_unit_test(test_smooth_in_octaves),
        cmocka_unit_test(test_loop),
        cmocka_unit_test(test_finite),
        cmocka_unit_test(test_float_close),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
