/*
 * test_motions.c: the point motions of paper sec. 2.1 (helix, spiral,
 * cycloid, perturb, attractor, lens). Each is checked against the formula
 * written out again here in plain C (an independent computation), through
 * a program whose colour is the moved point itself and through a whole
 * scene with the "fbm" base (value = 0.5 + 0.5 fbm(4 P')); also the
 * parameter ranges, the time behaviour (ntime 0 and 1, smoothness, loop
 * periodicity), finiteness at degenerate points and extreme parameters,
 * stacking order, and the paper's own code for the cycloid and the lens.
 */
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

#include "effect.h"
#include "prog_int.h"
#include <texanim/texanim.h>

#define PI 3.14159265358979323846

enum { M_HELIX, M_SPIRAL, M_CYCLOID, M_PERTURB, M_ATTRACTOR, M_LENS, M_COUNT };
static const char *const mnames[M_COUNT] = { "helix", "spiral", "cycloid",
                                             "perturb", "attractor", "lens" };

/* The parameters of one motion instance (the union of every effect's). */
struct mp {
    int kind;
    double axis[3], center[3], direction[3], offset[3];
    double radius, periods, rise, phase, turns, drift;
    double radius_x, radius_y, k, phase_y;
    double amplitude, frequency, octaves, evolve;
    double strength, width;
    int seed;
    const char *noise, *shape, *falloff;
    const char *bkey;          /* one optional time binding: key, or NULL */
    struct ta_binding bind;    /* identity, inverse or smoothstep only */
};

static void set3(double v[3], double x, double y, double z)
{
    v[0] = x;
    v[1] = y;
    v[2] = z;
}

/* The documented defaults, written out (not read from the table). */
static struct mp mp_default(int kind)
{
    struct mp m;
    memset(&m, 0, sizeof(m));
    m.kind = kind;
    switch (kind) {
    case M_HELIX:
        set3(m.axis, 0, 1, 0);
        m.radius = 0.1;
        m.periods = 1;
        m.rise = 1;
        m.phase = 0;
        break;
    case M_SPIRAL:
        set3(m.axis, 0, 0, 1);
        m.turns = 1;
        m.radius = 0.5;
        m.drift = 0;
        break;
    case M_CYCLOID:
        set3(m.axis, 0, 0, 1);
        m.periods = 3;
        m.radius_x = m.radius_y = 0.05;
        m.k = 0.2;
        m.phase_y = 0;
        m.rise = 0.5;
        break;
    case M_PERTURB:
        m.noise = "noise";
        m.amplitude = 0.05;
        m.frequency = 1;
        m.octaves = 4;
        m.seed = 0;
        m.evolve = 0;
        break;
    case M_ATTRACTOR:
        m.shape = "sphere";
        set3(m.direction, 0, 1, 0);
        m.radius = 0.25;
        m.strength = 0.5;
        m.width = 0.5;
        m.falloff = "gaussian";
        break;
    case M_LENS:
        m.radius = 0.5;
        m.strength = 1;
        break;
    }
    return m;
}

static double *mp_field(struct mp *m, const char *key)
{
    static const char *const keys[] = { "radius", "periods", "rise", "phase", "turns", "drift",
                                        "radius_x", "radius_y", "k", "phase_y", "amplitude",
                                        "frequency", "octaves", "evolve", "strength", "width" };
    double *f[] = { &m->radius, &m->periods, &m->rise, &m->phase, &m->turns, &m->drift,
                    &m->radius_x, &m->radius_y, &m->k, &m->phase_y, &m->amplitude,
                    &m->frequency, &m->octaves, &m->evolve, &m->strength, &m->width };
    size_t i;
    for (i = 0; i < sizeof(keys) / sizeof(keys[0]); i++)
        if (!strcmp(keys[i], key))
            return f[i];
    fail_msg("no field %s", key);
    return NULL;
}

static void setf(ta_effect *e, const char *key, double v)
{
    struct ta_error err;
    int r = ta_effect_set_float(e, key, v, &err);
    if (r)
        fail_msg("%s = %g: %s", key, v, err.msg);
}

static void setv(ta_effect *e, const char *key, const double v[3])
{
    struct ta_error err;
    int r = ta_effect_set_vec3(e, key, v, &err);
    if (r)
        fail_msg("%s: %s", key, err.msg);
}

static void sete(ta_effect *e, const char *key, const char *name)
{
    struct ta_error err;
    int r = ta_effect_set_enum(e, key, name, &err);
    if (r)
        fail_msg("%s = %s: %s", key, name, err.msg);
}

/* Adds the motion to a scene and sets every one of its parameters. */
static void add_motion(ta_scene *s, const struct mp *m)
{
    struct ta_error err;
    ta_effect *e = NULL;
    assert_int_equal(ta_scene_add(s, mnames[m->kind], &e, &err), 0);
    switch (m->kind) {
    case M_HELIX:
        setv(e, "axis", m->axis);
        setf(e, "radius", m->radius);
        setf(e, "periods", m->periods);
        setf(e, "rise", m->rise);
        setf(e, "phase", m->phase);
        break;
    case M_SPIRAL:
        setv(e, "axis", m->axis);
        setv(e, "center", m->center);
        setf(e, "turns", m->turns);
        setf(e, "radius", m->radius);
        setf(e, "drift", m->drift);
        break;
    case M_CYCLOID:
        setv(e, "axis", m->axis);
        setf(e, "periods", m->periods);
        setf(e, "radius_x", m->radius_x);
        setf(e, "radius_y", m->radius_y);
        setf(e, "k", m->k);
        setf(e, "phase_y", m->phase_y);
        setf(e, "rise", m->rise);
        break;
    case M_PERTURB:
        sete(e, "noise", m->noise);
        setf(e, "amplitude", m->amplitude);
        setf(e, "frequency", m->frequency);
        setv(e, "offset", m->offset);
        setf(e, "octaves", m->octaves);
        setf(e, "seed", m->seed);
        setf(e, "evolve", m->evolve);
        break;
    case M_ATTRACTOR:
        sete(e, "shape", m->shape);
        setv(e, "center", m->center);
        setv(e, "direction", m->direction);
        setf(e, "radius", m->radius);
        setf(e, "strength", m->strength);
        setf(e, "width", m->width);
        sete(e, "falloff", m->falloff);
        break;
    case M_LENS:
        setv(e, "center", m->center);
        setf(e, "radius", m->radius);
        setf(e, "strength", m->strength);
        break;
    }
    if (m->bkey)
        assert_int_equal(ta_effect_bind(e, m->bkey, &m->bind, &err), 0);
}

/* ---- the independent computations ---- */

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static void normalize3(const double v[3], const double fb[3], double u[3])
{
    double l = sqrt(dot3(v, v));
    int k;
    for (k = 0; k < 3; k++)
        u[k] = l > 0 ? v[k] / l : fb[k];
}

/* The documented frame: c = the coordinate axis with the smallest |a_k|
 * (first on a tie), e1 = a x (c x a) normalised, e2 = a x e1. */
static void ref_frame(const double a[3], double e1[3], double e2[3])
{
    double c[3] = { 0, 0, 0 }, t[3], e[3];
    int j;
    if (fabs(a[0]) <= fabs(a[1]) && fabs(a[0]) <= fabs(a[2]))
        j = 0;
    else if (fabs(a[1]) <= fabs(a[2]))
        j = 1;
    else
        j = 2;
    c[j] = 1;
    cross3(c, a, t);
    cross3(a, t, e);
    normalize3(e, c, e1);
    cross3(a, e1, e2);
}

/* The looping time: the ping-pong (1 - cos(2 pi t)) / 2. */
static double pingpong(double t)
{
    return 0.5 - 0.5 * cos(2 * PI * t);
}

static double bound_value(const struct ta_binding *b, int loop, double t)
{
    double u = loop ? pingpong(t) : t < 0 ? 0 : t > 1 ? 1 : t, f;
    switch (b->f.kind) {
    case TA_TIMEFN_INVERSE: f = 1 - u; break;
    case TA_TIMEFN_SMOOTHSTEP: f = u * u * (3 - 2 * u); break;
    default: f = u; break;
    }
    return b->a + b->b * f;
}

static double round_half_up(double x)
{
    return floor(x + 0.5);
}

static void ref_helix(const struct mp *m, int loop, double t, const double P[3], double out[3])
{
    static const double y[3] = { 0, 1, 0 };
    double a[3], e1[3], e2[3], p, rise, th;
    int k;
    normalize3(m->axis, y, a);
    ref_frame(a, e1, e2);
    p = loop ? round_half_up(m->periods) : m->periods;
    rise = loop ? 0 : m->rise;
    th = 2 * PI * p * t + m->phase;
    for (k = 0; k < 3; k++)
        out[k] = P[k] + rise * t * a[k] +
                 m->radius * ((cos(th) - cos(m->phase)) * e1[k] + (sin(th) - sin(m->phase)) * e2[k]);
}

/* Rodrigues' rotation about the axis (no frame), radial part scaled. */
static void ref_spiral(const struct mp *m, int loop, double t, const double P[3], double out[3])
{
    static const double z[3] = { 0, 0, 1 };
    double a[3], d[3], ad[3], h, r2 = 0, T, fall, phi, k, rot[3];
    int i;
    normalize3(m->axis, z, a);
    for (i = 0; i < 3; i++)
        d[i] = P[i] - m->center[i];
    h = dot3(d, a);
    for (i = 0; i < 3; i++)
        r2 += (d[i] - h * a[i]) * (d[i] - h * a[i]);
    T = loop ? pingpong(t) : t;
    fall = 1 / (1 + r2 / (m->radius * m->radius));
    phi = -2 * PI * m->turns * T * fall; /* the point turns by -angle */
    k = exp(m->drift * T * fall);
    cross3(a, d, ad);
    for (i = 0; i < 3; i++) {
        rot[i] = d[i] * cos(phi) + ad[i] * sin(phi) + a[i] * h * (1 - cos(phi));
        out[i] = m->center[i] + h * a[i] + k * (rot[i] - h * a[i]);
    }
}

static void ref_cycloid(const struct mp *m, int loop, double t, const double P[3], double out[3])
{
    static const double z[3] = { 0, 0, 1 };
    double a[3], e1[3], e2[3], p, rise, ang, u1, u2;
    int k;
    normalize3(m->axis, z, a);
    ref_frame(a, e1, e2);
    p = loop ? round_half_up(m->periods) : m->periods;
    rise = loop ? 0 : m->rise;
    ang = 2 * PI * p * t;
    u1 = m->radius_x * (1 - m->k * cos(ang));
    u2 = m->radius_y * (m->phase_y - m->k * sin(ang));
    for (k = 0; k < 3; k++)
        out[k] = P[k] - (u1 * e1[k] + u2 * e2[k] - rise * t * a[k]);
}

static double snoise4_ref(const double q[3], double w, int seed, int wp)
{
    return 2 * ta_noise4(q[0], q[1], q[2], w, seed, wp) - 1;
}

static void ref_perturb(const struct mp *m, int loop, double t, const double P[3], double out[3])
{
    double q[3], D[3], w = 0;
    int i, wp = 0, evolve = m->evolve != 0 || (m->bkey && !strcmp(m->bkey, "evolve"));
    for (i = 0; i < 3; i++)
        q[i] = m->frequency * P[i] + m->offset[i];
    if (evolve) {
        if (loop) {
            double n = round_half_up(m->evolve);
            n = n < 1 ? 1 : n;
            wp = (int)n;
            w = n * t;
        } else {
            w = m->evolve * t;
        }
    }
    if (!strcmp(m->noise, "vector")) {
        static const int off[3] = { 0, 101, 203 };
        for (i = 0; i < 3; i++)
            D[i] = evolve ? snoise4_ref(q, w, m->seed + off[i], wp)
                          : ta_snoise3(q[0], q[1], q[2], m->seed + off[i]);
    } else if (!strcmp(m->noise, "turbulence")) {
        int full = (int)m->octaves, o;
        double frac = m->octaves - full, sum = 0, f = 1, g = 1;
        for (o = 0; o < full + (frac > 0); o++) {
            double qo[3] = { q[0] * f, q[1] * f, q[2] * f };
            double s = evolve ? snoise4_ref(qo, w * f, m->seed + o, wp)
                              : ta_snoise3(qo[0], qo[1], qo[2], m->seed + o);
            sum += (o < full ? g : frac * g) * fabs(s);
            f *= 2;
            g *= 0.5;
        }
        D[0] = D[1] = D[2] = sum;
    } else {
        D[0] = D[1] = D[2] = evolve ? snoise4_ref(q, w, m->seed, wp)
                                    : ta_snoise3(q[0], q[1], q[2], m->seed);
    }
    for (i = 0; i < 3; i++)
        out[i] = P[i] + m->amplitude * D[i];
}

static void ref_attractor(const struct mp *m, int loop, double t, const double P[3], double out[3])
{
    static const double y[3] = { 0, 1, 0 };
    double u[3], d[3], a[3], d2, g;
    int i;
    (void)loop;
    (void)t;
    for (i = 0; i < 3; i++)
        u[i] = P[i] - m->center[i];
    if (!strcmp(m->shape, "line")) {
        double h;
        normalize3(m->direction, y, a);
        h = dot3(u, a);
        for (i = 0; i < 3; i++)
            d[i] = u[i] - h * a[i];
    } else if (!strcmp(m->shape, "segment")) {
        double dd = dot3(m->direction, m->direction), s = 0;
        if (dd >= 1e-30) {
            s = dot3(u, m->direction) / dd;
            if (s < 0)
                s = 0;
            if (s > 1)
                s = 1;
        }
        for (i = 0; i < 3; i++)
            d[i] = u[i] - s * m->direction[i];
    } else if (!strcmp(m->shape, "ring")) {
        double p[3], h, pl;
        normalize3(m->direction, y, a);
        h = dot3(u, a);
        for (i = 0; i < 3; i++)
            p[i] = u[i] - h * a[i];
        /* C = centre + radius p / |p|, softened as documented within
         * ~1e-12 radius of the axis (where C becomes the centre) */
        pl = sqrt(dot3(p, p) + 1e-24 * m->radius * m->radius + 1e-30);
        for (i = 0; i < 3; i++)
            d[i] = u[i] - m->radius * p[i] / pl;
    } else { /* solid sphere */
        double l = sqrt(dot3(u, u));
        for (i = 0; i < 3; i++)
            d[i] = l <= m->radius ? 0 : u[i] * (1 - m->radius / l);
    }
    d2 = dot3(d, d);
    if (!strcmp(m->falloff, "gaussian"))
        g = exp(-d2 / (m->width * m->width));
    else if (!strcmp(m->falloff, "inverse"))
        g = 1 / (1 + d2 / (m->width * m->width));
    else
        g = 1;
    for (i = 0; i < 3; i++)
        out[i] = P[i] + m->strength * g * d[i];
}

static void ref_lens(const struct mp *m, int loop, double t, const double P[3], double out[3])
{
    double away[3], l, T = loop ? pingpong(t) : t;
    int i;
    for (i = 0; i < 3; i++)
        away[i] = P[i] - m->center[i];
    l = sqrt(dot3(away, away));
    for (i = 0; i < 3; i++)
        out[i] = P[i] + T * m->strength * (l < m->radius ? 2 : 1) * away[i];
}

static void ref_motion(const struct mp *m0, int loop, double t, const double P[3], double out[3])
{
    struct mp m = *m0;
    if (m.bkey)
        *mp_field(&m, m.bkey) = bound_value(&m.bind, loop, t);
    switch (m.kind) {
    case M_HELIX: ref_helix(&m, loop, t, P, out); break;
    case M_SPIRAL: ref_spiral(&m, loop, t, P, out); break;
    case M_CYCLOID: ref_cycloid(&m, loop, t, P, out); break;
    case M_PERTURB: ref_perturb(&m, loop, t, P, out); break;
    case M_ATTRACTOR: ref_attractor(&m, loop, t, P, out); break;
    default: ref_lens(&m, loop, t, P, out); break;
    }
}

/* The stack m[0], m[1], ... applied in order. */
static void ref_stack(const struct mp *m, int nm, int loop, double t, const double P[3],
                      double out[3])
{
    double q[3];
    int i;
    memcpy(q, P, sizeof(q));
    for (i = 0; i < nm; i++) {
        ref_motion(&m[i], loop, t, q, out);
        memcpy(q, out, sizeof(q));
    }
}

/* ---- programs ---- */

/* A program whose colour is the moved point: the scene's motions lowered
 * in order onto P (value: the x of the moved point). */
static struct ta_prog *moved_prog(const ta_scene *s)
{
    struct ta_prog *p = calloc(1, sizeof(*p));
    struct ta_scene_settings st;
    struct ta_error err;
    struct ta_lower L;
    uint32_t pt;
    size_t i;
    assert_non_null(p);
    assert_int_equal(ta_ir_init(&p->ir), 0);
    ta_scene_get_settings(s, &st);
    p->settings = st;
    memset(&L, 0, sizeof(L));
    L.ir = &p->ir;
    L.err = &err;
    L.log = NULL;
    L.loop = st.loop;
    pt = ta_ir_op(&p->ir, TA_OP_P, NULL, 0, 0, 0);
    for (i = 0; i < ta_scene_count(s, TA_EFFECT_MOTION); i++) {
        const struct ta_effect *m = ta_scene_get(s, TA_EFFECT_MOTION, i);
        assert_int_equal(m->def->lower(&L, m, pt, &pt), 0);
    }
    assert_int_equal(p->ir.failed, 0);
    p->out_color = pt;
    p->out_value = ta_ir_op1(&p->ir, TA_OP_VX, pt);
    assert_int_equal(p->ir.failed, 0);
    assert_int_equal(ta_prog_plan(p), 0);
    return p;
}

enum { NMAX = 1024 };

struct pts {
    size_t n;
    double x[NMAX], y[NMAX], z[NMAX];
};

static void pts_add(struct pts *p, double x, double y, double z)
{
    assert_true(p->n < NMAX);
    p->x[p->n] = x;
    p->y[p->n] = y;
    p->z[p->n] = z;
    p->n++;
}

static void pts_random(struct pts *p, size_t n, uint64_t seed, double lo, double hi)
{
    size_t i;
    for (i = 0; i < n; i++) {
        double x = test_rng_range(&seed, lo, hi), y = test_rng_range(&seed, lo, hi);
        pts_add(p, x, y, test_rng_range(&seed, lo, hi));
    }
}

static void eval_moved(const struct ta_prog *p, double t, const struct pts *q, double *ox,
                       double *oy, double *oz)
{
    assert_int_equal(ta_eval(p, t, q->n, q->x, q->y, q->z, ox, oy, oz, NULL), 0);
}

/* Relative to the point's largest coordinate (at least 1): measured 2.47e-15. */
static double tol_of(const double r[3])
{
    double m = fmax(fabs(r[0]), fmax(fabs(r[1]), fabs(r[2])));
    return 2e-14 * (m > 1 ? m : 1);
}

/* Checks a stack of motions against the independent formulas at the points
 * and times, through the moved-point program and through the fbm scene. */
static void check_stack(const struct mp *m, int nm, int loop, const struct pts *q,
                        const double *times, int ntimes)
{
    static double ox[NMAX], oy[NMAX], oz[NMAX], v[NMAX];
    struct ta_scene_settings st;
    struct ta_fractal_params fp;
    struct ta_error err;
    ta_scene *s = NULL;
    struct ta_prog *mp = NULL;
    ta_prog *sp = NULL;
    int i, ti;
    size_t j;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    ta_scene_settings_default(&st);
    st.loop = loop;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
    for (i = 0; i < nm; i++)
        add_motion(s, &m[i]);
    mp = moved_prog(s);
    assert_int_equal(ta_scene_add(s, "fbm", NULL, &err), 0);
    assert_int_equal(ta_prog_create(&sp, s, NULL, &err), 0);
    ta_fractal_params_default(&fp);
    fp.octaves = 6;
    for (ti = 0; ti < ntimes; ti++) {
        double t = times[ti];
        eval_moved(mp, t, q, ox, oy, oz);
        assert_int_equal(ta_eval(sp, t, q->n, q->x, q->y, q->z, NULL, NULL, NULL, v), 0);
        for (j = 0; j < q->n; j++) {
            double P[3] = { q->x[j], q->y[j], q->z[j] }, r[3], tol = 0;
            ref_stack(m, nm, loop, t, P, r);
            tol = tol_of(r);
            assert_near(ox[j], r[0], tol);
            assert_near(oy[j], r[1], tol);
            assert_near(oz[j], r[2], tol);
            /* measured 1.09e-14 */
            assert_near(v[j], 0.5 + 0.5 * ta_fbm3(4 * r[0], 4 * r[1], 4 * r[2], &fp), 1e-13);
        }
    }
    ta_prog_destroy(&sp);
    ta_prog_destroy(&mp);
    ta_scene_destroy(&s);
}

static void check_one(const struct mp *m, const struct pts *q)
{
    static const double times[] = { 0, 0.1, 0.37, 0.5, 0.81, 1 };
    check_stack(m, 1, 0, q, times, 6);
    check_stack(m, 1, 1, q, times, 6);
}

/* 64 random points in [-2,2]^3 plus the special ones given. */
static void sample_points(struct pts *q, uint64_t seed)
{
    q->n = 0;
    pts_random(q, 64, seed, -2, 2);
    pts_add(q, 0, 0, 0);
}

/* ---- formula tests ---- */

static void test_helix_formula(void **state)
{
    struct pts *q = calloc(1, sizeof(*q));
    struct mp m = mp_default(M_HELIX);
    (void)state;
    assert_non_null(q);
    sample_points(q, 11);
    check_one(&m, q);
    set3(m.axis, 1, 2, -0.5);
    m.radius = 0.3;
    m.periods = 2.4;
    m.rise = -0.7;
    m.phase = 0.4;
    check_one(&m, q);
    set3(m.axis, 0, 0, -3);
    m.periods = 0;
    check_one(&m, q);
    /* a zero axis means (0,1,0) */
    m = mp_default(M_HELIX);
    set3(m.axis, 0, 0, 0);
    m.radius = 0.2;
    check_one(&m, q);
    /* radius bound to time */
    m = mp_default(M_HELIX);
    m.bkey = "radius";
    ta_timefn_default(&m.bind.f);
    m.bind.a = 0.05;
    m.bind.b = 0.3;
    m.bind.f.kind = TA_TIMEFN_SMOOTHSTEP;
    check_one(&m, q);
    free(q);
}

static void test_spiral_formula(void **state)
{
    struct pts *q = calloc(1, sizeof(*q));
    struct mp m = mp_default(M_SPIRAL);
    (void)state;
    assert_non_null(q);
    sample_points(q, 12);
    pts_add(q, 0, 0, 1.5); /* on the default axis */
    check_one(&m, q);
    set3(m.axis, 0.3, -1, 0.2);
    set3(m.center, 0.2, 0.1, -0.3);
    pts_add(q, 0.2, 0.1, -0.3);
    m.turns = -1.7;
    m.radius = 0.8;
    m.drift = 0.6;
    check_one(&m, q);
    m.drift = -1.2;
    m.turns = 3;
    m.radius = 0.05;
    check_one(&m, q);
    m.bkey = "turns";
    ta_timefn_default(&m.bind.f);
    m.bind.a = 2;
    m.bind.b = -1;
    check_one(&m, q);
    free(q);
}

static void test_cycloid_formula(void **state)
{
    struct pts *q = calloc(1, sizeof(*q));
    struct mp m = mp_default(M_CYCLOID);
    (void)state;
    assert_non_null(q);
    sample_points(q, 13);
    check_one(&m, q);
    set3(m.axis, 1, 1, 1);
    m.periods = 1.3;
    m.radius_x = 0.2;
    m.radius_y = 0.1;
    m.k = 1;
    m.phase_y = 0.7;
    m.rise = -0.4;
    check_one(&m, q);
    set3(m.axis, 0, -2, 0);
    m.periods = 0;
    check_one(&m, q);
    free(q);
}

static void test_perturb_formula(void **state)
{
    static const char *const kinds[] = { "noise", "vector", "turbulence" };
    struct pts *q = calloc(1, sizeof(*q));
    int k;
    (void)state;
    assert_non_null(q);
    sample_points(q, 14);
    pts_add(q, 1, 2, 3); /* a lattice point */
    check_one((struct mp[]){ mp_default(M_PERTURB) }, q);
    for (k = 0; k < 3; k++) {
        struct mp m = mp_default(M_PERTURB);
        m.noise = kinds[k];
        m.amplitude = 0.3;
        m.frequency = 2.5;
        set3(m.offset, 0.1, -3.2, 7);
        m.octaves = 2.6;
        m.seed = 17 + k;
        check_one(&m, q);
        m.evolve = 2.3;
        check_one(&m, q);
        m.evolve = 0.2; /* loop: at least one period */
        m.octaves = 3;
        check_one(&m, q);
    }
    free(q);
}

static void test_attractor_formula(void **state)
{
    static const char *const shapes[] = { "sphere", "line", "segment", "ring" };
    static const char *const falloffs[] = { "gaussian", "inverse", "constant" };
    struct pts *q = calloc(1, sizeof(*q));
    int s, f;
    (void)state;
    assert_non_null(q);
    sample_points(q, 15);
    /* the centre, on the line/segment/ring, on the ring's axis, in the ball */
    pts_add(q, 0.1, -0.2, 0.3);
    pts_add(q, 0.1 + 0.5 * 0.6, -0.2 + 0.5 * 0.8, 0.3);
    pts_add(q, 0.1 + 0.6, -0.2 + 0.8, 0.3);
    pts_add(q, 0.1 + 0.7 * 0.8, -0.2 - 0.7 * 0.6, 0.3);
    pts_add(q, 0.1, -0.2, 1.3);
    pts_add(q, 0.15, -0.2, 0.35);
    check_one((struct mp[]){ mp_default(M_ATTRACTOR) }, q);
    for (s = 0; s < 4; s++) {
        for (f = 0; f < 3; f++) {
            struct mp m = mp_default(M_ATTRACTOR);
            m.shape = shapes[s];
            m.falloff = falloffs[f];
            set3(m.center, 0.1, -0.2, 0.3);
            set3(m.direction, s == 3 ? 0 : 0.6, s == 3 ? 0 : 0.8, s == 3 ? 1 : 0);
            m.radius = 0.7;
            m.strength = f == 2 ? 0.3 : -0.8;
            m.width = 0.6;
            check_one(&m, q);
            /* strength growing over time */
            m.bkey = "strength";
            ta_timefn_default(&m.bind.f);
            m.bind.a = 0;
            m.bind.b = 1.5;
            check_one(&m, q);
            m.bkey = "width";
            m.bind.a = 0.2;
            m.bind.b = 0.5;
            m.bind.f.kind = TA_TIMEFN_INVERSE;
            check_one(&m, q);
        }
    }
    free(q);
}

static void test_lens_formula(void **state)
{
    struct pts *q = calloc(1, sizeof(*q));
    struct mp m = mp_default(M_LENS);
    (void)state;
    assert_non_null(q);
    sample_points(q, 16);
    check_one(&m, q);
    set3(m.center, 0.3, -0.1, 0.2);
    m.radius = 1.1;
    m.strength = -0.6;
    check_one(&m, q);
    m.bkey = "strength";
    ta_timefn_default(&m.bind.f);
    m.bind.a = 1;
    m.bind.b = -2;
    m.bind.f.kind = TA_TIMEFN_SMOOTHSTEP;
    check_one(&m, q);
    free(q);
}

/* The default cycloid is the paper's sample code, literally (fi = 0). */
static void test_cycloid_is_papers(void **state)
{
    struct pts *q = calloc(1, sizeof(*q));
    static double ox[NMAX], oy[NMAX], oz[NMAX];
    struct mp m = mp_default(M_CYCLOID);
    ta_scene *s = NULL;
    struct ta_prog *p;
    int ti;
    size_t j;
    (void)state;
    assert_non_null(q);
    sample_points(q, 17);
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    assert_int_equal(ta_scene_add(s, "cycloid", NULL, NULL), 0); /* untouched defaults */
    p = moved_prog(s);
    for (ti = 0; ti <= 8; ti++) {
        double ntime = ti / 8.0, fi = 0, angle;
        eval_moved(p, ntime, q, ox, oy, oz);
        for (j = 0; j < q->n; j++) {
            double P2[3] = { q->x[j], q->y[j], q->z[j] };
            /* 6p are three periods of cycloid */
            angle = 6 * PI * ntime;
            P2[0] -= 0.05 * (1 - 0.2 * cos(angle));
            P2[1] -= 0.05 * (fi - 0.2 * sin(angle));
            P2[2] -= -0.5 * ntime;
            assert_near(ox[j], P2[0], 0);
            assert_near(oy[j], P2[1], 0);
            assert_near(oz[j], P2[2], 0);
        }
    }
    /* and fi = phase_y shifts y by -0.05 fi */
    m.phase_y = 0.8;
    check_one(&m, q);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    free(q);
}

/* The default lens is the paper's circular attractor/repulsor, literally:
 * the displacement field at chosen points inside and outside the radius. */
static void test_lens_is_papers(void **state)
{
    static const double chosen[][3] = {
        { 0, 0, 0 }, { 0.1, 0.2, 0 }, { -0.3, 0.2, 0.1 }, { 0.49, 0, 0 }, { 0.51, 0, 0 },
        { 0, -0.6, 0 }, { 1, 1, 1 }, { -2, 0.5, 0 }, { 0.3, 0.3, 0.3 }, { 0, 0, -0.2 },
    };
    struct pts q;
    static double ox[NMAX], oy[NMAX], oz[NMAX];
    ta_scene *s = NULL;
    struct ta_prog *p;
    size_t j, n = sizeof(chosen) / sizeof(chosen[0]);
    int ti, inside = 0, outside = 0;
    (void)state;
    q.n = 0;
    for (j = 0; j < n; j++)
        pts_add(&q, chosen[j][0], chosen[j][1], chosen[j][2]);
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    assert_int_equal(ta_scene_add(s, "lens", NULL, NULL), 0);
    p = moved_prog(s);
    for (ti = 0; ti <= 4; ti++) {
        double ntime = ti / 4.0;
        eval_moved(p, ntime, &q, ox, oy, oz);
        for (j = 0; j < n; j++) {
            const double *P = chosen[j], centre[3] = { 0, 0, 0 }, radius = 0.5;
            double away[3], l, P2[3];
            int k;
            for (k = 0; k < 3; k++)
                away[k] = P[k] - centre[k];
            l = sqrt(away[0] * away[0] + away[1] * away[1] + away[2] * away[2]);
            if (l < radius) {
                for (k = 0; k < 3; k++)
                    away[k] *= 2;
                inside += ti == 0;
            } else {
                outside += ti == 0;
            }
            for (k = 0; k < 3; k++)
                P2[k] = P[k] + ntime * away[k];
            /* the displacement field P2 - P */
            assert_near(ox[j] - P[0], P2[0] - P[0], 0);
            assert_near(oy[j] - P[1], P2[1] - P[1], 0);
            assert_near(oz[j] - P[2], P2[2] - P[2], 0);
        }
    }
    assert_true(inside >= 4 && outside >= 4);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

/* The instances' defaults are the documented ones. */
static void test_defaults(void **state)
{
    struct pts *q = calloc(1, sizeof(*q));
    static double ox[NMAX], oy[NMAX], oz[NMAX];
    int k;
    (void)state;
    assert_non_null(q);
    sample_points(q, 18);
    for (k = 0; k < M_COUNT; k++) {
        struct mp m = mp_default(k);
        ta_scene *s = NULL;
        struct ta_prog *p;
        double t;
        size_t j;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        assert_int_equal(ta_scene_add(s, mnames[k], NULL, NULL), 0);
        p = moved_prog(s);
        for (t = 0; t <= 1; t += 0.25) {
            eval_moved(p, t, q, ox, oy, oz);
            for (j = 0; j < q->n; j++) {
                double P[3] = { q->x[j], q->y[j], q->z[j] }, r[3];
                ref_motion(&m, 0, t, P, r);
                assert_near(ox[j], r[0], 1e-15); /* measured 1.11e-16 */
                assert_near(oy[j], r[1], 1e-15); /* measured 1.11e-16 */
                assert_near(oz[j], r[2], 2e-15); /* measured 2.22e-16 */
            }
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    free(q);
}

/* ---- ranges ---- */

static void test_ranges(void **state)
{
    int k;
    (void)state;
    for (k = 0; k < M_COUNT; k++) {
        const struct ta_effect_info *info = ta_effect_info_find(mnames[k]);
        ta_scene *s = NULL;
        ta_effect *e = NULL;
        size_t i;
        assert_non_null(info);
        assert_int_equal(info->kind, TA_EFFECT_MOTION);
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        assert_int_equal(ta_scene_add(s, mnames[k], &e, NULL), 0);
        for (i = 0; i < info->nparams; i++) {
            const struct ta_param_def *pd = &info->params[i];
            double lo = pd->min, hi = pd->max, v3[3];
            double dlo = pd->type == TA_PARAM_INT ? 1 : 1e-6 * fmax(1, fabs(lo));
            double dhi = pd->type == TA_PARAM_INT ? 1 : 1e-6 * fmax(1, fabs(hi));
            struct ta_binding b;
            assert_non_null(pd->doc);
            assert_true(strlen(pd->doc) > 10);
            assert_true(pd->min <= pd->def[0] && pd->def[0] <= pd->max);
            switch (pd->type) {
            case TA_PARAM_FLOAT:
            case TA_PARAM_INT:
                assert_int_equal(ta_effect_set_float(e, pd->key, lo, NULL), 0);
                assert_int_equal(ta_effect_set_float(e, pd->key, hi, NULL), 0);
                assert_int_equal(ta_effect_set_float(e, pd->key, lo - dlo, NULL), TA_ERR_RANGE);
                assert_int_equal(ta_effect_set_float(e, pd->key, hi + dhi, NULL), TA_ERR_RANGE);
                assert_int_equal(ta_effect_set_float(e, pd->key, NAN, NULL), TA_ERR_RANGE);
                assert_int_equal(ta_effect_set_float(e, pd->key, pd->def[0], NULL), 0);
                if (pd->type == TA_PARAM_FLOAT) {
                    memset(&b, 0, sizeof(b));
                    ta_timefn_default(&b.f);
                    b.a = lo;
                    b.b = hi - lo;
                    assert_int_equal(ta_effect_bind(e, pd->key, &b, NULL), 0);
                    b.b = hi - lo + dhi;
                    assert_int_equal(ta_effect_bind(e, pd->key, &b, NULL), TA_ERR_RANGE);
                    b.a = lo - dlo;
                    b.b = 0;
                    assert_int_equal(ta_effect_bind(e, pd->key, &b, NULL), TA_ERR_RANGE);
                    assert_int_equal(ta_effect_set_float(e, pd->key, pd->def[0], NULL), 0);
                }
                break;
            case TA_PARAM_VEC3: {
                int c;
                for (c = 0; c < 3; c++) {
                    memcpy(v3, pd->def, sizeof(v3));
                    v3[c] = lo;
                    assert_int_equal(ta_effect_set_vec3(e, pd->key, v3, NULL), 0);
                    v3[c] = hi;
                    assert_int_equal(ta_effect_set_vec3(e, pd->key, v3, NULL), 0);
                    v3[c] = lo - dlo;
                    assert_int_equal(ta_effect_set_vec3(e, pd->key, v3, NULL), TA_ERR_RANGE);
                    v3[c] = hi + dhi;
                    assert_int_equal(ta_effect_set_vec3(e, pd->key, v3, NULL), TA_ERR_RANGE);
                }
                assert_int_equal(ta_effect_set_vec3(e, pd->key, pd->def, NULL), 0);
                break;
            }
            case TA_PARAM_ENUM: {
                int c;
                for (c = 0; pd->enums[c]; c++)
                    assert_int_equal(ta_effect_set_enum(e, pd->key, pd->enums[c], NULL), 0);
                assert_int_equal(c, (int)pd->max + 1);
                assert_int_equal(ta_effect_set_enum(e, pd->key, "no-such-choice", NULL),
                                 TA_ERR_NOTFOUND);
                assert_int_equal(ta_effect_set_enum(e, pd->key, pd->enums[(int)pd->def[0]], NULL), 0);
                break;
            }
            default:
                fail_msg("unexpected parameter type for %s.%s", mnames[k], pd->key);
            }
        }
        ta_scene_destroy(&s);
    }
    /* the specific bounds the formulas rely on */
    {
        ta_scene *s = NULL;
        ta_effect *h, *sp, *a, *l, *pe;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        assert_int_equal(ta_scene_add(s, "helix", &h, NULL), 0);
        assert_int_equal(ta_scene_add(s, "spiral", &sp, NULL), 0);
        assert_int_equal(ta_scene_add(s, "attractor", &a, NULL), 0);
        assert_int_equal(ta_scene_add(s, "lens", &l, NULL), 0);
        assert_int_equal(ta_scene_add(s, "perturb", &pe, NULL), 0);
        assert_int_equal(ta_effect_set_float(h, "radius", -1e-9, NULL), TA_ERR_RANGE);
        assert_int_equal(ta_effect_set_float(h, "periods", 0, NULL), 0);
        assert_int_equal(ta_effect_set_float(sp, "radius", 0, NULL), TA_ERR_RANGE);
        assert_int_equal(ta_effect_set_float(a, "width", 0, NULL), TA_ERR_RANGE);
        assert_int_equal(ta_effect_set_float(a, "radius", 0, NULL), 0);
        assert_int_equal(ta_effect_set_float(a, "strength", -1, NULL), 0);
        assert_int_equal(ta_effect_set_float(l, "radius", 0, NULL), TA_ERR_RANGE);
        assert_int_equal(ta_effect_set_float(pe, "octaves", TA_MAX_OCTAVES + 1e-9, NULL), TA_ERR_RANGE);
        assert_int_equal(ta_effect_set_float(pe, "evolve", 256.001, NULL), TA_ERR_RANGE);
        assert_int_equal(ta_effect_set_float(pe, "seed", 0.5, NULL), TA_ERR_TYPE);
        ta_scene_destroy(&s);
    }
}

/* ---- time ---- */

/* ntime 0: the helix, spiral, lens and a strength-from-0 attractor leave
 * the point exactly where it is; the cycloid moves it by
 * -(radius_x (1 - k), radius_y phase_y, 0); perturb (static) is the same
 * at every time. ntime 1 is covered by the formula tests. */
static void test_time_zero(void **state)
{
    struct pts *q = calloc(1, sizeof(*q));
    static double ox[NMAX], oy[NMAX], oz[NMAX], px[NMAX], py[NMAX], pz[NMAX];
    struct mp ms[5];
    int k, loop;
    size_t j;
    (void)state;
    assert_non_null(q);
    sample_points(q, 19);
    ms[0] = mp_default(M_HELIX);
    set3(ms[0].axis, 1, -2, 0.3);
    ms[0].phase = 1.1;
    ms[0].radius = 0.4;
    ms[1] = mp_default(M_SPIRAL);
    ms[1].drift = 0.7;
    ms[2] = mp_default(M_LENS);
    ms[3] = mp_default(M_ATTRACTOR);
    ms[3].shape = "ring";
    ms[3].bkey = "strength";
    ta_timefn_default(&ms[3].bind.f);
    ms[3].bind.a = 0;
    ms[3].bind.b = 2;
    ms[4] = mp_default(M_HELIX);
    ms[4].bkey = "phase";
    ta_timefn_default(&ms[4].bind.f);
    ms[4].bind.a = 0.3;
    ms[4].bind.b = 2;
    for (loop = 0; loop < 2; loop++) {
        for (k = 0; k < 5; k++) {
            ta_scene *s = NULL;
            struct ta_scene_settings st;
            struct ta_prog *p;
            assert_int_equal(ta_scene_create(&s, NULL), 0);
            ta_scene_settings_default(&st);
            st.loop = loop;
            assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
            add_motion(s, &ms[k]);
            p = moved_prog(s);
            eval_moved(p, 0, q, ox, oy, oz);
            for (j = 0; j < q->n; j++) {
                assert_true(ox[j] == q->x[j]);
                assert_true(oy[j] == q->y[j]);
                assert_true(oz[j] == q->z[j]);
            }
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
        }
    }
    {
        struct mp m = mp_default(M_CYCLOID);
        ta_scene *s = NULL;
        struct ta_prog *p;
        set3(m.axis, 0, 0, 1);
        m.radius_x = 0.3;
        m.radius_y = 0.2;
        m.k = 0.6;
        m.phase_y = 1.5;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        add_motion(s, &m);
        p = moved_prog(s);
        eval_moved(p, 0, q, ox, oy, oz);
        for (j = 0; j < q->n; j++) {
            assert_near(ox[j], q->x[j] - 0.3 * (1 - 0.6), 0);
            assert_near(oy[j], q->y[j] - 0.2 * 1.5, 0);
            assert_true(oz[j] == q->z[j]);
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    {
        struct mp m = mp_default(M_PERTURB);
        ta_scene *s = NULL;
        struct ta_prog *p;
        m.noise = "vector";
        m.amplitude = 0.4;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        add_motion(s, &m);
        p = moved_prog(s);
        assert_false(ta_prog_uses_time((ta_prog *)p));
        eval_moved(p, 0, q, ox, oy, oz);
        eval_moved(p, 1, q, px, py, pz);
        assert_memory_equal(ox, px, q->n * sizeof(double));
        assert_memory_equal(oy, py, q->n * sizeof(double));
        assert_memory_equal(oz, pz, q->n * sizeof(double));
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    free(q);
}

/* Parameter sets with every kind of time dependence. */
static int timed_variant(int i, struct mp *m)
{
    switch (i) {
    case 0: *m = mp_default(M_HELIX); m->periods = 2.4; m->rise = 0.7; m->phase = 0.3; break;
    case 1: *m = mp_default(M_SPIRAL); m->turns = 1.3; m->drift = 0.5; break;
    case 2: *m = mp_default(M_CYCLOID); m->periods = 2.6; break;
    case 3: *m = mp_default(M_PERTURB); m->evolve = 2.6; m->amplitude = 0.3; break;
    case 4: *m = mp_default(M_PERTURB); m->evolve = 1.2; m->noise = "vector"; m->amplitude = 0.3; break;
    case 5: *m = mp_default(M_PERTURB); m->evolve = 0.4; m->noise = "turbulence"; m->octaves = 3.5; break;
    case 6:
        *m = mp_default(M_ATTRACTOR);
        m->shape = "segment";
        m->bkey = "strength";
        ta_timefn_default(&m->bind.f);
        m->bind.a = -0.5;
        m->bind.b = 1.5;
        m->bind.f.kind = TA_TIMEFN_SMOOTHSTEP;
        break;
    case 7: *m = mp_default(M_LENS); m->strength = 0.8; break;
    case 8:
        *m = mp_default(M_PERTURB);
        m->amplitude = 0;
        m->bkey = "amplitude";
        ta_timefn_default(&m->bind.f);
        m->bind.a = 0;
        m->bind.b = 0.2;
        break;
    default: return 0;
    }
    return 1;
}

/* Small steps in time give small moves. */
static void test_smooth_in_time(void **state)
{
    struct pts *q = calloc(1, sizeof(*q));
    static double ax[NMAX], ay[NMAX], az[NMAX], bx[NMAX], by[NMAX], bz[NMAX];
    struct mp m;
    int i, loop;
    (void)state;
    assert_non_null(q);
    sample_points(q, 20);
    for (loop = 0; loop < 2; loop++) {
        for (i = 0; timed_variant(i, &m); i++) {
            ta_scene *s = NULL;
            struct ta_scene_settings st;
            struct ta_prog *p;
            double t;
            size_t j;
            assert_int_equal(ta_scene_create(&s, NULL), 0);
            ta_scene_settings_default(&st);
            st.loop = loop;
            assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
            add_motion(s, &m);
            p = moved_prog(s);
            for (t = 0; t < 1; t += 0.125) {
                eval_moved(p, t, q, ax, ay, az);
                eval_moved(p, t + 1e-6, q, bx, by, bz);
                for (j = 0; j < q->n; j++) {
                    double dl = fabs(ax[j] - bx[j]) + fabs(ay[j] - by[j]) + fabs(az[j] - bz[j]);
                    if (!(dl < 1e-4))
                        fail_msg("%s (variant %d, loop %d): t %g point %zu moves %g in dt 1e-6",
                                 mnames[m.kind], i, loop, t, j, dl);
                }
            }
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
        }
    }
    free(q);
}

/* Loop mode: ntime 0 and 1 give the same frame (rgb and value of the fbm
 * scene, and the moved point), even with fractional periods, turns and
 * evolve and with a rise. */
static void test_loop_periodic(void **state)
{
    struct pts *q = calloc(1, sizeof(*q));
    static double r0[NMAX], g0[NMAX], b0[NMAX], v0[NMAX], r1[NMAX], g1[NMAX], b1[NMAX], v1[NMAX];
    struct mp m;
    int i;
    size_t j;
    (void)state;
    assert_non_null(q);
    sample_points(q, 21);
    pts_random(q, 100, 77, -5, 5);
    for (i = 0; timed_variant(i, &m); i++) {
        int loop;
        for (loop = 1; loop >= 0; loop--) {
            ta_scene *s = NULL;
            ta_prog *p = NULL;
            struct ta_scene_settings st;
            double maxd = 0;
            assert_int_equal(ta_scene_create(&s, NULL), 0);
            ta_scene_settings_default(&st);
            st.loop = loop;
            assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
            add_motion(s, &m);
            assert_int_equal(ta_scene_add(s, "fbm", NULL, NULL), 0);
            assert_int_equal(ta_prog_create(&p, s, NULL, NULL), 0);
            assert_int_equal(ta_eval(p, 0, q->n, q->x, q->y, q->z, r0, g0, b0, v0), 0);
            assert_int_equal(ta_eval(p, 1, q->n, q->x, q->y, q->z, r1, g1, b1, v1), 0);
            for (j = 0; j < q->n; j++)
                maxd = fmax(maxd, fabs(v0[j] - v1[j]));
            if (loop) {
                for (j = 0; j < q->n; j++) {
                    /* measured 6.66e-16 */
                    assert_near(r0[j], r1[j], 6e-15);
                    assert_near(g0[j], g1[j], 6e-15);
                    assert_near(b0[j], b1[j], 6e-15);
                    assert_near(v0[j], v1[j], 6e-15);
                }
            } else {
                /* without loop mode these motions do not come back */
                if (!(maxd > 1e-3))
                    fail_msg("%s (variant %d) is periodic without loop mode", mnames[m.kind], i);
            }
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
        }
    }
    /* the moved point itself comes back too */
    for (i = 0; timed_variant(i, &m); i++) {
        static double ox[NMAX], oy[NMAX], oz[NMAX], px[NMAX], py[NMAX], pz[NMAX];
        ta_scene *s = NULL;
        struct ta_scene_settings st;
        struct ta_prog *p;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        ta_scene_settings_default(&st);
        st.loop = 1;
        assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
        add_motion(s, &m);
        p = moved_prog(s);
        eval_moved(p, 0, q, ox, oy, oz);
        eval_moved(p, 1, q, px, py, pz);
        for (j = 0; j < q->n; j++) {
            assert_near(ox[j], px[j], 0);
            assert_near(oy[j], py[j], 1e-16); /* measured 1.39e-17 */
            assert_near(oz[j], pz[j], 2e-16); /* measured 2.78e-17 */
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    /* a time-bound evolve cannot set a constant w period */
    {
        ta_scene *s = NULL;
        ta_prog *p = NULL;
        ta_effect *e;
        struct ta_scene_settings st;
        struct ta_binding b;
        struct ta_error err;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        ta_scene_settings_default(&st);
        st.loop = 1;
        assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
        assert_int_equal(ta_scene_add(s, "perturb", &e, NULL), 0);
        memset(&b, 0, sizeof(b));
        ta_timefn_default(&b.f);
        b.a = 1;
        b.b = 2;
        assert_int_equal(ta_effect_bind(e, "evolve", &b, NULL), 0);
        assert_int_equal(ta_scene_add(s, "fbm", NULL, NULL), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), TA_ERR_UNSUPPORTED);
        assert_null(p);
        assert_non_null(strstr(err.msg, "evolve"));
        ta_scene_destroy(&s);
    }
    free(q);
}

/* ---- stability ---- */

/* Extreme in-range parameter sets and degenerate attractors. */
static int extreme_variant(int i, struct mp *m)
{
    static const char *const shapes[] = { "sphere", "line", "segment", "ring" };
    static const char *const falloffs[] = { "gaussian", "inverse", "constant" };
    int n = 0;
#define V(kind) if (i == n++ && (*m = mp_default(kind), 1))
    V(M_HELIX) { m->radius = 0; m->periods = 0; return 1; }
    V(M_HELIX) { m->radius = 1e6; m->periods = 1e4; m->rise = -1e6; m->phase = 1e3; return 1; }
    V(M_HELIX) { set3(m->axis, 0, 0, 0); m->periods = -1e4; m->phase = -1e3; return 1; }
    V(M_HELIX) { set3(m->axis, 1e-300, 0, 0); return 1; }
    V(M_HELIX) { set3(m->axis, 1e6, -1e6, 1e6); m->radius = 1e3; return 1; }
    V(M_SPIRAL) { m->radius = 1e-6; m->turns = 1e3; m->drift = 10; return 1; }
    V(M_SPIRAL) { m->radius = 1e6; m->turns = -1e3; m->drift = -10; return 1; }
    V(M_SPIRAL) { set3(m->axis, 0, 0, 0); m->turns = 0; return 1; }
    V(M_SPIRAL) { set3(m->axis, 0, 1e-200, 0); set3(m->center, 0.25, 0.25, 0.25); return 1; }
    V(M_CYCLOID) { m->periods = 0; m->radius_x = m->radius_y = 0; m->k = 0; return 1; }
    V(M_CYCLOID) { m->periods = 1e4; m->radius_x = m->radius_y = 1e6; m->k = 1e3; m->phase_y = 1e6; m->rise = 1e6; return 1; }
    V(M_CYCLOID) { set3(m->axis, 0, 0, 0); m->k = -1e3; m->phase_y = -1e6; m->rise = -1e6; return 1; }
    V(M_PERTURB) { m->amplitude = 1e3; m->frequency = 0; return 1; }
    V(M_PERTURB) { m->amplitude = -1e3; m->frequency = 1e6; m->seed = -1000000; m->noise = "vector"; return 1; }
    V(M_PERTURB) { m->noise = "turbulence"; m->octaves = 16; m->seed = 1000000; return 1; }
    V(M_PERTURB) { m->noise = "turbulence"; m->octaves = 0; m->evolve = 256; return 1; }
    V(M_PERTURB) { m->noise = "turbulence"; m->octaves = 0.3; m->evolve = 1e-9; return 1; }
    V(M_PERTURB) { m->evolve = 256; set3(m->offset, 1e6, -1e6, 1e6); return 1; }
    V(M_PERTURB) { m->noise = "vector"; m->evolve = 0.5; return 1; }
    V(M_LENS) { m->radius = 1e-6; m->strength = 100; return 1; }
    V(M_LENS) { m->radius = 1e6; m->strength = -100; return 1; }
    V(M_LENS) { m->radius = 0.25; m->strength = 0; set3(m->center, 0.25, 0.25, 0.25); return 1; }
    {
        /* attractors: 4 shapes x 3 falloffs x 6 parameter sets */
        int j = i - n, s, f, v;
        if (j < 0 || j >= 72)
            return 0;
        s = j / 18;
        f = (j / 6) % 3;
        v = j % 6;
        *m = mp_default(M_ATTRACTOR);
        m->shape = shapes[s];
        m->falloff = falloffs[f];
        set3(m->center, 0.25, 0.25, 0.25);
        switch (v) {
        case 0: m->radius = 0; m->strength = 100; m->width = 1e-6; break;
        case 1: m->radius = 1e6; m->strength = -100; m->width = 1e6; break;
        case 2: m->strength = 0; break;
        case 3: set3(m->direction, 0, 0, 0); m->radius = 0; break;
        case 4: set3(m->direction, 1e-20, 0, 0); m->strength = 100; m->width = 1e-6; break;
        case 5: set3(m->direction, 1e6, 1e6, -1e6); m->radius = 1e-300; m->strength = -100; break;
        }
        return 1;
    }
#undef V
}

static int all_finite(const double *a, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (!isfinite(a[i]))
            return 0;
    return 1;
}

static int all_finitef(const float *a, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if (!isfinite(a[i]))
            return 0;
    return 1;
}

/* No NaN or infinity anywhere on a grid that includes the centres, axes,
 * lines, segments and rings, at times in and out of [0,1], in double and
 * in float, with and without loop mode. */
static void test_finite(void **state)
{
    static const double g[] = { -1e3, -1, -0.25, 0, 0.25, 0.5, 1, 1e3 };
    static const double times[] = { 0, 1e-9, 0.25, 0.5, 0.999, 1, -0.5, 2 };
    struct pts *q = calloc(1, sizeof(*q));
    static double ox[NMAX], oy[NMAX], oz[NMAX];
    static float fx[NMAX], fy[NMAX], fz[NMAX], gx[NMAX], gy[NMAX], gz[NMAX];
    struct mp m;
    size_t a, b, c, j;
    int i, nvar = 0;
    (void)state;
    assert_non_null(q);
    for (a = 0; a < 8; a++)
        for (b = 0; b < 8; b++)
            for (c = 0; c < 8; c++)
                pts_add(q, g[a], g[b], g[c]);
    /* on the attractors of centre (0.25,0.25,0.25), direction (0,1,0) or
     * (1,1,-1), radius 0.25 (segment ends, ring, ring axis) */
    pts_add(q, 0.25, 1.25, 0.25);
    pts_add(q, 0.25, 0.25, 0.5);
    pts_add(q, 0.5, 0.25, 0.25);
    pts_add(q, 0.25, 7, 0.25);
    pts_add(q, 1.25, 1.25, -0.75);
    pts_add(q, 0.25 + 1e-13, 0.25, 0.25);
    pts_add(q, 0.25, 0.25 + 1e-300, 0.25);
    for (j = 0; j < q->n; j++) {
        fx[j] = (float)q->x[j];
        fy[j] = (float)q->y[j];
        fz[j] = (float)q->z[j];
    }
    for (i = 0; extreme_variant(i, &m); i++) {
        int loop;
        nvar++;
        for (loop = 0; loop < 2; loop++) {
            ta_scene *s = NULL;
            struct ta_scene_settings st;
            struct ta_prog *p;
            int ti;
            assert_int_equal(ta_scene_create(&s, NULL), 0);
            ta_scene_settings_default(&st);
            st.loop = loop;
            assert_int_equal(ta_scene_set_settings(s, &st, NULL), 0);
            add_motion(s, &m);
            p = moved_prog(s);
            for (ti = 0; ti < 8; ti++) {
                eval_moved(p, times[ti], q, ox, oy, oz);
                if (!all_finite(ox, q->n) || !all_finite(oy, q->n) || !all_finite(oz, q->n))
                    fail_msg("%s variant %d loop %d t %g: not finite (double)", mnames[m.kind], i,
                             loop, times[ti]);
                assert_int_equal(ta_evalf(p, (float)times[ti], q->n, fx, fy, fz, gx, gy, gz, NULL), 0);
                if (!all_finitef(gx, q->n) || !all_finitef(gy, q->n) || !all_finitef(gz, q->n))
                    fail_msg("%s variant %d loop %d t %g: not finite (float)", mnames[m.kind], i,
                             loop, times[ti]);
            }
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
        }
    }
    assert_true(nvar > 80);
    free(q);
}

/* Exactly at the degenerate points the moves are the documented ones. */
static void test_degenerate_points(void **state)
{
    struct pts q;
    static double ox[NMAX], oy[NMAX], oz[NMAX];
    struct mp m;
    ta_scene *s = NULL;
    struct ta_prog *p;
    (void)state;
    /* ring: a point on the ring and the ring's centre do not move; a point
     * on the axis moves along the axis */
    m = mp_default(M_ATTRACTOR);
    m.shape = "ring";
    m.radius = 0.5;
    set3(m.direction, 0, 0, 2);
    m.strength = 1;
    q.n = 0;
    pts_add(&q, 0.5, 0, 0);
    pts_add(&q, 0, 0, 0);
    pts_add(&q, 0, 0, 0.3);
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    add_motion(s, &m);
    p = moved_prog(s);
    eval_moved(p, 0.5, &q, ox, oy, oz);
    assert_near(ox[0], 0.5, 0);
    assert_near(oy[0], 0, 0);
    assert_near(oz[0], 0, 0);
    assert_true(ox[1] == 0 && oy[1] == 0 && oz[1] == 0);
    assert_true(ox[2] == 0 && oy[2] == 0);
    assert_near(oz[2], 0.3 + 0.3 * exp(-0.09 / 0.25), 0);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    /* sphere: inside the ball nothing moves; radius 0 at the centre */
    m = mp_default(M_ATTRACTOR);
    m.strength = 2;
    q.n = 0;
    pts_add(&q, 0, 0, 0);
    pts_add(&q, 0.1, 0.1, 0.1);
    pts_add(&q, 0.25, 0, 0);
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    add_motion(s, &m);
    m.radius = 0;
    add_motion(s, &m);
    p = moved_prog(s);
    eval_moved(p, 0.5, &q, ox, oy, oz);
    assert_true(ox[0] == 0 && oy[0] == 0 && oz[0] == 0);
    assert_near(ox[1], 0.1 * (1 + 2 * exp(-0.03 / 0.25)), 0);
    assert_near(ox[2], 0.25 * (1 + 2 * exp(-0.0625 / 0.25)), 0);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    /* spiral: the axis does not move, the drift leaves the height alone */
    m = mp_default(M_SPIRAL);
    m.drift = 3;
    q.n = 0;
    pts_add(&q, 0, 0, 0.7);
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    add_motion(s, &m);
    p = moved_prog(s);
    eval_moved(p, 0.6, &q, ox, oy, oz);
    assert_true(ox[0] == 0 && oy[0] == 0 && oz[0] == 0.7);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    /* segment: points beyond either end move away from that end */
    m = mp_default(M_ATTRACTOR);
    m.shape = "segment";
    set3(m.direction, 1, 0, 0);
    m.falloff = "constant";
    m.strength = 1;
    q.n = 0;
    pts_add(&q, -0.5, 0, 0);
    pts_add(&q, 1.5, 0, 0);
    pts_add(&q, 0.5, 0.2, 0);
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    add_motion(s, &m);
    p = moved_prog(s);
    eval_moved(p, 0.6, &q, ox, oy, oz);
    assert_near(ox[0], -1, 0);
    assert_near(ox[1], 2, 0);
    assert_near(ox[2], 0.5, 0);
    assert_near(oy[2], 0.4, 0);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

/* A positive strength moves points away from the attractor (the texture
 * appears pulled towards it); a negative one moves them towards it. */
static void test_attractor_direction(void **state)
{
    struct pts q;
    static double ox[NMAX], oy[NMAX], oz[NMAX];
    struct mp m = mp_default(M_ATTRACTOR);
    ta_scene *s = NULL;
    struct ta_prog *p;
    (void)state;
    q.n = 0;
    pts_add(&q, 0.3, 0, 5);
    m.shape = "line";
    set3(m.direction, 0, 0, 1);
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    add_motion(s, &m);
    p = moved_prog(s);
    eval_moved(p, 0, &q, ox, oy, oz);
    assert_true(ox[0] > 0.3 && oy[0] == 0 && oz[0] == 5);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    m.strength = -0.5;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    add_motion(s, &m);
    p = moved_prog(s);
    eval_moved(p, 0, &q, ox, oy, oz);
    assert_true(ox[0] < 0.3 && ox[0] > 0 && oy[0] == 0 && oz[0] == 5);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

/* ---- stacking ---- */

/* Motions apply in order: A then B is the composition B(A(P)), which
 * differs from A(B(P)). */
static void test_stacking(void **state)
{
    static const double times[] = { 0, 0.3, 0.7, 1 };
    static double ox[NMAX], oy[NMAX], oz[NMAX], px[NMAX], py[NMAX], pz[NMAX];
    struct pts *q = calloc(1, sizeof(*q));
    struct mp ab[4], ba[4];
    ta_scene *s1 = NULL, *s2 = NULL;
    struct ta_prog *p1, *p2;
    double maxd = 0;
    size_t j;
    int i;
    (void)state;
    assert_non_null(q);
    sample_points(q, 23);
    ab[0] = mp_default(M_HELIX);
    ab[0].radius = 0.3;
    ab[1] = mp_default(M_ATTRACTOR);
    ab[1].shape = "ring";
    ab[1].radius = 0.6;
    ab[1].strength = 0.8;
    ab[2] = mp_default(M_PERTURB);
    ab[2].noise = "vector";
    ab[2].amplitude = 0.2;
    ab[3] = mp_default(M_SPIRAL);
    ab[3].turns = 0.7;
    for (i = 0; i < 4; i++)
        ba[i] = ab[3 - i];
    check_stack(ab, 4, 0, q, times, 4);
    check_stack(ba, 4, 0, q, times, 4);
    check_stack(ab, 4, 1, q, times, 4);
    /* the order matters */
    assert_int_equal(ta_scene_create(&s1, NULL), 0);
    assert_int_equal(ta_scene_create(&s2, NULL), 0);
    for (i = 0; i < 4; i++) {
        add_motion(s1, &ab[i]);
        add_motion(s2, &ba[i]);
    }
    p1 = moved_prog(s1);
    p2 = moved_prog(s2);
    eval_moved(p1, 0.6, q, ox, oy, oz);
    eval_moved(p2, 0.6, q, px, py, pz);
    for (j = 0; j < q->n; j++)
        maxd = fmax(maxd, fabs(ox[j] - px[j]) + fabs(oy[j] - py[j]) + fabs(oz[j] - pz[j]));
    assert_true(maxd > 1e-2);
    /* two lenses stack to the composition of two */
    {
        struct mp l2[2] = { mp_default(M_LENS), mp_default(M_LENS) };
        l2[1].center[0] = 0.4;
        l2[1].strength = -0.3;
        check_stack(l2, 2, 0, q, times, 4);
    }
    ta_prog_destroy(&p1);
    ta_prog_destroy(&p2);
    ta_scene_destroy(&s1);
    ta_scene_destroy(&s2);
    free(q);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_helix_formula),
        cmocka_unit_test(test_spiral_formula),
        cmocka_unit_test(test_cycloid_formula),
        cmocka_unit_test(test_perturb_formula),
        cmocka_unit_test(test_attractor_formula),
        cmocka_unit_test(test_lens_formula),
        cmocka_unit_test(test_cycloid_is_papers),
        cmocka_unit_test(test_lens_is_papers),
        cmocka_unit_test(test_defaults),
        cmocka_unit_test(test_ranges),
        cmocka_unit_test(test_time_zero),
        cmocka_unit_test(test_smooth_in_time),
        cmocka_unit_test(test_loop_periodic),
        cmocka_unit_test(test_finite),
        cmocka_unit_test(test_degenerate_points),
        cmocka_unit_test(test_attractor_direction),
        cmocka_unit_test(test_stacking),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
