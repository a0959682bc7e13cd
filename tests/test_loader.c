/*
 * test_loader.c: the YAML scene loader through the public API: a full scene
 * loads with its settings, effects and parameters; a file and the same
 * scene built with the C API give byte-identical programs; every error
 * path gives its code, message and exact file:line:col, logs it once, and
 * leaves *out NULL.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "test_common.h"
#include "effect.h"
#include "ir.h"
#include "prog_int.h"
#include "ir_walk.h"

#include <texanim/texanim.h>
#include <texanim/loader.h>

#if defined(__GNUC__)
#  define TA_TEST_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#  define TA_TEST_PRINTF(a, b)
#endif

struct logbuf {
    int count;
    char last[768];
};

static void log_cb(void *priv, enum ta_log_level level, const char *msg)
{
    struct logbuf *lb = priv;
    (void)level;
    lb->count++;
    snprintf(lb->last, sizeof(lb->last), "%s", msg);
}

static void params_with_log(struct ta_scene_params *sp, struct logbuf *lb)
{
    memset(lb, 0, sizeof(*lb));
    ta_scene_params_default(sp);
    sp->log.fn = log_cb;
    sp->log.priv = lb;
    sp->log.max_level = TA_LOG_DEBUG;
}

/* ---- scenes --------------------------------------------------------------- */

static const char full_scene[] =
    "# a scene with every section\n"
    "texanim: 1\n"
    "frames: 24\n"
    "size: [320, 200]\n"
    "loop: true\n"
    "view: {x: [-2, 2], y: [-1.25, 1.25], z: 0.5}\n"
    "camera: {type: sphere, projection: perspective, fov: 35, distance: 5, radius: 1.5,\n"
    "         lit: true, light: [-1, 1, 1], ambient: 0.2, background: [0.1, 0.1, 0.2]}\n"
    "motions:\n"
    "  - linear: {direction: [1, 0.5, 0], speed: 2}\n"
    "  - linear: {speed: {a: 0, b: 1.5, f: smoothstep}}\n"
    "base:\n"
    "  - fbm: {scale: 3, offset: [0.5, 0.25, 0], octaves: 5, lacunarity: 2.5, gain: 0.6,\n"
    "          seed: 7, weight: {a: 1, b: -0.5, f: {kind: power, p: 2}}}\n"
    "  - fbm:\n"
    "      scale: 8\n"
    "      amplitude: {b: 2, f: {kind: piecewise, points: [[0, 0], [0.5, 1], [1, 0]]}}\n"
    "      weight: 0.25\n"
    "color:\n"
    "  palette: {colors: [[0, 0, 0], [1, 0.5, 0], [1, 1, 1]], interp: linear}\n";

/* The same scene through the C API. */
static ta_scene *build_full_c(void)
{
    static const double cols[3][3] = { { 0, 0, 0 }, { 1, 0.5, 0 }, { 1, 1, 1 } };
    const double dir[3] = { 1, 0.5, 0 }, off[3] = { 0.5, 0.25, 0 };
    struct ta_scene_settings st;
    struct ta_binding b;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_effect *e = NULL;

    assert_int_equal(ta_scene_create(&s, NULL), 0);
    ta_scene_settings_default(&st);
    st.frames = 24;
    st.width = 320;
    st.height = 200;
    st.loop = 1;
    st.view.x0 = -2;
    st.view.x1 = 2;
    st.view.y0 = -1.25;
    st.view.y1 = 1.25;
    st.view.z = 0.5;
    st.camera.kind = TA_CAMERA_SPHERE;
    st.camera.projection = TA_PROJ_PERSPECTIVE;
    st.camera.fov = 35;
    st.camera.distance = 5;
    st.camera.radius = 1.5;
    st.camera.lit = 1;
    st.camera.light[0] = -1;
    st.camera.light[1] = 1;
    st.camera.light[2] = 1;
    st.camera.ambient = 0.2;
    st.camera.background[0] = 0.1;
    st.camera.background[1] = 0.1;
    st.camera.background[2] = 0.2;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);

    assert_int_equal(ta_scene_add(s, "linear", &e, &err), 0);
    assert_int_equal(ta_effect_set_vec3(e, "direction", dir, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "speed", 2, &err), 0);
    assert_int_equal(ta_scene_add(s, "linear", &e, &err), 0);
    b.a = 0;
    b.b = 1.5;
    ta_timefn_default(&b.f);
    b.f.kind = TA_TIMEFN_SMOOTHSTEP;
    assert_int_equal(ta_effect_bind(e, "speed", &b, &err), 0);

    assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "scale", 3, &err), 0);
    assert_int_equal(ta_effect_set_vec3(e, "offset", off, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "octaves", 5, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "lacunarity", 2.5, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "gain", 0.6, &err), 0);
    assert_int_equal(ta_effect_set_int(e, "seed", 7, &err), 0);
    b.a = 1;
    b.b = -0.5;
    ta_timefn_default(&b.f);
    b.f.kind = TA_TIMEFN_POWER;
    b.f.p = 2;
    assert_int_equal(ta_effect_bind(e, "weight", &b, &err), 0);

    assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "scale", 8, &err), 0);
    b.a = 0;
    b.b = 2;
    ta_timefn_default(&b.f);
    b.f.kind = TA_TIMEFN_PIECEWISE;
    b.f.npoints = 3;
    b.f.t[0] = 0;
    b.f.y[0] = 0;
    b.f.t[1] = 0.5;
    b.f.y[1] = 1;
    b.f.t[2] = 1;
    b.f.y[2] = 0;
    assert_int_equal(ta_effect_bind(e, "amplitude", &b, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "weight", 0.25, &err), 0);

    assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
    assert_int_equal(ta_effect_set_colors(e, "colors", 3, cols, &err), 0);
    assert_int_equal(ta_effect_set_enum(e, "interp", "linear", &err), 0);
    return s;
}

/* The "ir" text of a scene's program (caller frees). */
static struct ta_text ir_text(const ta_scene *s)
{
    struct ta_emit_params ep;
    struct ta_text t = { NULL, 0 };
    struct ta_error err;
    ta_prog *p = NULL;
    int r = ta_prog_create(&p, s, NULL, &err);
    if (r < 0)
        print_error("ta_prog_create: %s\n", err.msg);
    assert_int_equal(r, 0);
    ta_emit_params_default(&ep);
    ep.backend = "ir";
    assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
    assert_non_null(t.data);
    ta_prog_destroy(&p);
    return t;
}

static void assert_same_program(const ta_scene *a, const ta_scene *b)
{
    struct ta_text ta = ir_text(a), tb = ir_text(b);
    assert_true(ta.len > 0);
    assert_int_equal(ta.len, tb.len);
    assert_memory_equal(ta.data, tb.data, ta.len);
    /* the bindings made it into the program */
    assert_non_null(strstr(ta.data, "ntime"));
    ta_text_free(&ta);
    ta_text_free(&tb);
}

static void assert_same_settings(const ta_scene *a, const ta_scene *b)
{
    struct ta_scene_settings x, y;
    assert_int_equal(ta_scene_get_settings(a, &x), 0);
    assert_int_equal(ta_scene_get_settings(b, &y), 0);
    assert_memory_equal(&x, &y, sizeof(x));
}

/* Writes `text` to a new temporary file, loads it and removes the file
 * before checking anything, so a failing test leaves nothing behind. The
 * file's name is left in `path`. */
static int load_temp(const char *text, size_t len, char path[64], ta_scene **out,
                     const struct ta_scene_params *sp, struct ta_error *err)
{
    ssize_t n;
    int fd, closed, r;
    snprintf(path, 64, "/tmp/test_loader_XXXXXX");
    fd = mkstemp(path);
    assert_true(fd >= 0);
    n = write(fd, text, len);
    closed = close(fd);
    r = n == (ssize_t)len && closed == 0 ? ta_scene_load_file(out, path, sp, err) : -1000;
    assert_int_equal(unlink(path), 0);
    assert_int_not_equal(r, -1000);
    return r;
}

/* ---- valid scenes ---------------------------------------------------------- */

static void test_full_scene(void **state)
{
    struct ta_scene_params sp;
    struct ta_scene_settings st;
    struct logbuf lb;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_effect *e;
    double v, v3[3];
    (void)state;
    params_with_log(&sp, &lb);
    assert_int_equal(ta_scene_load_string(&s, full_scene, strlen(full_scene), "full.yaml", &sp,
                                          &err), 0);
    assert_non_null(s);
    assert_int_equal(lb.count, 0);

    assert_int_equal(ta_scene_get_settings(s, &st), 0);
    assert_int_equal(st.frames, 24);
    assert_int_equal(st.width, 320);
    assert_int_equal(st.height, 200);
    assert_int_equal(st.loop, 1);
    assert_near(st.view.x0, -2, 0);
    assert_near(st.view.x1, 2, 0);
    assert_near(st.view.y0, -1.25, 0);
    assert_near(st.view.y1, 1.25, 0);
    assert_near(st.view.z, 0.5, 0);
    assert_int_equal(st.camera.kind, TA_CAMERA_SPHERE);
    assert_int_equal(st.camera.projection, TA_PROJ_PERSPECTIVE);
    assert_near(st.camera.fov, 35, 0);
    assert_near(st.camera.distance, 5, 0);
    assert_near(st.camera.radius, 1.5, 0);
    assert_int_equal(st.camera.lit, 1);
    assert_near(st.camera.light[0], -1, 0);
    assert_near(st.camera.light[1], 1, 0);
    assert_near(st.camera.light[2], 1, 0);
    assert_near(st.camera.ambient, 0.2, 0);
    assert_near(st.camera.background[0], 0.1, 0);
    assert_near(st.camera.background[2], 0.2, 0);

    assert_int_equal(ta_scene_count(s, TA_EFFECT_MOTION), 2);
    assert_int_equal(ta_scene_count(s, TA_EFFECT_BASE), 2);
    assert_int_equal(ta_scene_count(s, TA_EFFECT_SHAPE), 0);
    assert_int_equal(ta_scene_count(s, TA_EFFECT_COLOR), 1);

    e = ta_scene_get(s, TA_EFFECT_MOTION, 0);
    assert_string_equal(ta_effect_info_of(e)->name, "linear");
    assert_int_equal(ta_effect_get_vec3(e, "direction", v3), 0);
    assert_near(v3[0], 1, 0);
    assert_near(v3[1], 0.5, 0);
    assert_near(v3[2], 0, 0);
    assert_int_equal(ta_effect_get_float(e, "speed", &v), 0);
    assert_near(v, 2, 0);
    e = ta_scene_get(s, TA_EFFECT_MOTION, 1);
    assert_int_equal(ta_effect_get_float(e, "speed", &v), 0);
    assert_near(v, 0, 0); /* bound: 0 + 1.5 * smoothstep(0) */

    e = ta_scene_get(s, TA_EFFECT_BASE, 0);
    assert_string_equal(ta_effect_info_of(e)->name, "fbm");
    assert_int_equal(ta_effect_get_float(e, "scale", &v), 0);
    assert_near(v, 3, 0);
    assert_int_equal(ta_effect_get_vec3(e, "offset", v3), 0);
    assert_near(v3[0], 0.5, 0);
    assert_near(v3[1], 0.25, 0);
    assert_int_equal(ta_effect_get_float(e, "octaves", &v), 0);
    assert_near(v, 5, 0);
    assert_int_equal(ta_effect_get_float(e, "lacunarity", &v), 0);
    assert_near(v, 2.5, 0);
    assert_int_equal(ta_effect_get_float(e, "gain", &v), 0);
    assert_near(v, 0.6, 0);
    assert_int_equal(ta_effect_get_float(e, "seed", &v), 0);
    assert_near(v, 7, 0);
    assert_int_equal(ta_effect_get_float(e, "weight", &v), 0);
    assert_near(v, 1, 0); /* 1 - 0.5 * 0^2 */
    assert_int_equal(ta_effect_get_float(e, "amplitude", &v), 0);
    assert_near(v, 1, 0); /* default */
    e = ta_scene_get(s, TA_EFFECT_BASE, 1);
    assert_int_equal(ta_effect_get_float(e, "scale", &v), 0);
    assert_near(v, 8, 0);
    assert_int_equal(ta_effect_get_float(e, "weight", &v), 0);
    assert_near(v, 0.25, 0);
    assert_int_equal(ta_effect_get_float(e, "amplitude", &v), 0);
    assert_near(v, 0, 0); /* 0 + 2 * y0 */
    assert_int_equal(ta_effect_get_float(e, "octaves", &v), 0);
    assert_near(v, 6, 0); /* default */

    e = ta_scene_get(s, TA_EFFECT_COLOR, 0);
    assert_string_equal(ta_effect_info_of(e)->name, "palette");
    assert_int_equal(ta_effect_get_float(e, "interp", &v), 0);
    assert_near(v, 1, 0); /* "linear" is choice 1 */
    ta_scene_destroy(&s);
    assert_null(s);
}

/* A file and the C API give the same program, byte for byte. */
static void test_file_equals_c_api(void **state)
{
    struct ta_error err;
    ta_scene *a = NULL, *b;
    char path[64];
    (void)state;
    assert_int_equal(load_temp(full_scene, strlen(full_scene), path, &a, NULL, &err), 0);
    assert_non_null(a);
    b = build_full_c();
    assert_same_settings(a, b);
    assert_same_program(a, b);
    ta_scene_destroy(&a);
    ta_scene_destroy(&b);
}

/* Minimal scenes, single items, bare names, quoted names, empty sections. */
static void test_variants(void **state)
{
    static const char *const ok[] = {
        "texanim: 1\nbase: fbm\n",
        "texanim: 1.0\nframes: 1\nsize: [1, 1]\nbase: noise\n",
        "texanim: 1\nbase: fbm\ncolor: palette\n",
        "texanim: 1\nbase: {fbm: {scale: 2}}\n",
        "texanim: 1\nbase:\n  - fbm:\n  - 'fbm': {}\nmotions: []\nshapes:\n",
        "texanim: 1\nbase: [{fbm: {\"scale\": 0x10, weight: -1e-1}}]\n",
        "texanim: 1\nloop: 0\ncamera: {lit: 1, type: \"plane\"}\nbase: fbm\n",
        "%YAML 1.2\n---\ntexanim: 1\nbase: fbm\n...\n",
    };
    struct ta_error err;
    ta_scene *s = NULL;
    size_t i;
    double v;
    (void)state;
    for (i = 0; i < sizeof(ok) / sizeof(ok[0]); i++) {
        int r = ta_scene_load_string(&s, ok[i], strlen(ok[i]), "v.yaml", NULL, &err);
        if (r != 0)
            print_error("case %zu: %s:%d:%d: %s\n", i, err.file, err.line, err.col, err.msg);
        assert_int_equal(r, 0);
        assert_non_null(s);
        ta_scene_destroy(&s);
    }
    /* hexadecimal and exponent numbers */
    assert_int_equal(ta_scene_load_string(&s, ok[5], strlen(ok[5]), NULL, NULL, &err), 0);
    assert_int_equal(ta_effect_get_float(ta_scene_get(s, TA_EFFECT_BASE, 0), "scale", &v), 0);
    assert_near(v, 16, 0);
    assert_int_equal(ta_effect_get_float(ta_scene_get(s, TA_EFFECT_BASE, 0), "weight", &v), 0);
    assert_near(v, -0.1, 0);
    ta_scene_destroy(&s);
    /* the text need not be NUL-terminated: only len bytes are read */
    {
        const char text[] = "texanim: 1\nbase: fbm\nframes: 5!!!!";
        struct ta_scene_settings st;
        assert_int_equal(ta_scene_load_string(&s, text, strlen(text) - 4, "n.yaml", NULL, &err), 0);
        assert_int_equal(ta_scene_get_settings(s, &st), 0);
        assert_int_equal(st.frames, 5);
        ta_scene_destroy(&s);
    }
}

/* ---- every parameter of every registered effect ---------------------------- */

/* An in-range value of a number parameter, away from its default. */
static double pick_value(const struct ta_param_def *pd)
{
    double lo = pd->min, hi = pd->max, v;
    if (lo < -100)
        lo = -100;
    if (hi > 100)
        hi = 100;
    v = lo + 0.375 * (hi - lo);
    if (pd->type == TA_PARAM_INT || pd->type == TA_PARAM_BOOL)
        v = ceil(v);
    if (v == pd->def[0] && v + 1 <= pd->max)
        v += 1;
    return v;
}

static void append(char *buf, size_t size, size_t *o, const char *fmt, ...) TA_TEST_PRINTF(4, 5);
static void append(char *buf, size_t size, size_t *o, const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsnprintf(buf + *o, size - *o, fmt, ap);
    va_end(ap);
    assert_true(n >= 0 && (size_t)n < size - *o);
    *o += (size_t)n;
}

/* Writes `key: value` for a parameter into buf and sets the same value
 * through the C API on `e`. */
static void param_both(const struct ta_param_def *pd, int bind, char *buf, size_t size, size_t *o,
                       ta_effect *e)
{
    struct ta_error err;
    double v = pick_value(pd);
    size_t k, n;
    append(buf, size, o, "%s: ", pd->key);
    switch (pd->type) {
    case TA_PARAM_FLOAT:
        if (bind) {
            struct ta_binding b;
            b.a = v;
            b.b = 0;
            ta_timefn_default(&b.f);
            b.f.kind = TA_TIMEFN_EASE_IN;
            append(buf, size, o, "{a: %.17g, b: 0, f: ease-in}", v);
            assert_int_equal(ta_effect_bind(e, pd->key, &b, &err), 0);
            break;
        }
        /* fall through */
    case TA_PARAM_INT:
        append(buf, size, o, "%.17g", v);
        assert_int_equal(ta_effect_set_float(e, pd->key, v, &err), 0);
        break;
    case TA_PARAM_BOOL:
        append(buf, size, o, "%s", pd->def[0] ? "false" : "true");
        assert_int_equal(ta_effect_set_int(e, pd->key, pd->def[0] ? 0 : 1, &err), 0);
        break;
    case TA_PARAM_VEC3: {
        double v3[3];
        v3[0] = v;
        v3[1] = pick_value(pd) * 0.5;
        v3[2] = pd->min > 0 ? pd->min : 0;
        append(buf, size, o, "[%.17g, %.17g, %.17g]", v3[0], v3[1], v3[2]);
        assert_int_equal(ta_effect_set_vec3(e, pd->key, v3, &err), 0);
        break;
    }
    case TA_PARAM_ENUM:
        for (n = 0; pd->enums[n]; n++)
            ;
        append(buf, size, o, "'%s'", pd->enums[n - 1]);
        assert_int_equal(ta_effect_set_enum(e, pd->key, pd->enums[n - 1], &err), 0);
        break;
    case TA_PARAM_COLORS: {
        double cols[TA_PALETTE_MAX][3];
        n = pd->min > 2 ? (size_t)pd->min : (pd->max >= 2 ? 2 : 1);
        append(buf, size, o, "[");
        for (k = 0; k < n; k++) {
            cols[k][0] = n > 1 ? (double)k / (double)(n - 1) : 0.5;
            cols[k][1] = 0.5;
            cols[k][2] = 0.25;
            append(buf, size, o, "%s[%.17g, 0.5, 0.25]", k ? ", " : "", cols[k][0]);
        }
        append(buf, size, o, "]");
        assert_int_equal(ta_effect_set_colors(e, pd->key, n, (const double(*)[3])cols, &err), 0);
        break;
    }
    case TA_PARAM_FLOATS: {
        /* one per colour: the lists that go with a palette (palettes.weights,
         * hermite.tangents) must match its 2 colours (the COLORS case) */
        double list[2];
        list[0] = pick_value(pd);
        list[1] = pd->min;
        append(buf, size, o, "[%.17g, %.17g]", list[0], list[1]);
        assert_int_equal(ta_effect_set_floats(e, pd->key, 2, list, &err), 0);
        break;
    }
    case TA_PARAM_TIMEFN: {
        struct ta_timefn f;
        ta_timefn_default(&f);
        f.kind = TA_TIMEFN_POWER;
        f.p = 2;
        append(buf, size, o, "{kind: power, p: 2}");
        assert_int_equal(ta_effect_set_timefn(e, pd->key, &f, &err), 0);
        break;
    }
    case TA_PARAM_TIMEFNS: {
        struct ta_timefn f[2];
        ta_timefn_default(&f[0]);
        ta_timefn_default(&f[1]);
        f[0].kind = TA_TIMEFN_SMOOTHSTEP;
        f[1].kind = TA_TIMEFN_PIECEWISE;
        f[1].npoints = 3;
        f[1].t[1] = 0.25;
        f[1].y[1] = 0.75;
        f[1].t[2] = 1;
        f[1].y[2] = 1;
        append(buf, size, o, "[smoothstep, {kind: piecewise, points: [[0, 0], [0.25, 0.75], [1, 1]]}]");
        assert_int_equal(ta_effect_set_timefns(e, pd->key, 2, f, &err), 0);
        break;
    }
    default:
        fail();
    }
}

static int prog_text(const ta_scene *s, struct ta_text *t)
{
    struct ta_emit_params ep;
    struct ta_error err;
    ta_prog *p = NULL;
    int r = ta_prog_create(&p, s, NULL, &err);
    t->data = NULL;
    t->len = 0;
    if (r < 0)
        return r;
    ta_emit_params_default(&ep);
    ep.backend = "ir";
    r = ta_emit(p, &ep, t, &err);
    ta_prog_destroy(&p);
    return r;
}

/* For each registered effect, a scene file setting every parameter (plain
 * and, for FLOAT, as a binding) gives the same program as the C setters. */
static void test_every_parameter(void **state)
{
    static const char *const section[TA_EFFECT_KIND_COUNT] = {
        [TA_EFFECT_BASE] = "base", [TA_EFFECT_MOTION] = "motions",
        [TA_EFFECT_SHAPE] = "shapes", [TA_EFFECT_COLOR] = "color",
    };
    char *buf = malloc(65536);
    size_t i, j;
    int bind;
    (void)state;
    assert_non_null(buf);
    assert_true(ta_effect_count() >= 3);
    for (i = 0; i < ta_effect_count(); i++) {
        const struct ta_effect_info *info = ta_effect_info_get(i);
        for (bind = 0; bind <= 1; bind++) {
            struct ta_error err;
            struct ta_text ta, tb;
            ta_scene *a = NULL, *b = NULL;
            ta_effect *e = NULL;
            size_t o = 0;
            int ra, rb;
            assert_int_equal(ta_scene_create(&b, NULL), 0);
            if (info->kind != TA_EFFECT_BASE)
                assert_int_equal(ta_scene_add(b, "fbm", NULL, &err), 0);
            assert_int_equal(ta_scene_add(b, info->name, &e, &err), 0);
            append(buf, 65536, &o, "texanim: 1\n%s%s:\n  - %s: {",
                   info->kind != TA_EFFECT_BASE ? "base: fbm\n" : "", section[info->kind],
                   info->name);
            for (j = 0; j < info->nparams; j++) {
                if (j)
                    append(buf, 65536, &o, ", ");
                param_both(&info->params[j], bind, buf, 65536, &o, e);
            }
            append(buf, 65536, &o, "}\n");
            ra = ta_scene_load_string(&a, buf, o, "every.yaml", NULL, &err);
            if (ra != 0 && err.line > 0 && ra == TA_ERR_RANGE) {
                /* A combination the effect's check refuses (remap with lo
                 * = hi): the loader says so at a place, ta_prog_create on
                 * the same scene built through the C API the same words. */
                struct ta_error perr;
                ta_prog *p = NULL;
                assert_int_equal(ta_prog_create(&p, b, NULL, &perr), ra);
                assert_string_equal(perr.msg, err.msg);
                ta_scene_destroy(&b);
                continue;
            }
            if (ra != 0)
                print_error("%s\n%s:%d:%d: %s\n", buf, err.file, err.line, err.col, err.msg);
            assert_int_equal(ra, 0);
            for (j = 0; j < info->nparams; j++) {
                const struct ta_param_def *pd = &info->params[j];
                double va, vb, a3[3], b3[3];
                ta_effect *ea = ta_scene_get(a, info->kind, 0); /* the only one of its kind */
                if (pd->type == TA_PARAM_VEC3) {
                    assert_int_equal(ta_effect_get_vec3(ea, pd->key, a3), 0);
                    assert_int_equal(ta_effect_get_vec3(e, pd->key, b3), 0);
                    assert_memory_equal(a3, b3, sizeof(a3));
                } else if (pd->type <= TA_PARAM_ENUM) {
                    assert_int_equal(ta_effect_get_float(ea, pd->key, &va), 0);
                    assert_int_equal(ta_effect_get_float(e, pd->key, &vb), 0);
                    assert_near(va, vb, 0);
                }
            }
            ra = prog_text(a, &ta);
            rb = prog_text(b, &tb);
            assert_int_equal(ra, rb);
            if (ra == 0) {
                assert_int_equal(ta.len, tb.len);
                assert_memory_equal(ta.data, tb.data, ta.len);
            }
            ta_text_free(&ta);
            ta_text_free(&tb);
            ta_scene_destroy(&a);
            ta_scene_destroy(&b);
        }
    }
    free(buf);
}

/* ---- hermite: a tangent per knot, bound to time ---------------------------- */

/* The colour of hermite at value v (clamped to [0,1]) written out: knots
 * c_k at k/(n-1), segment tangents T_k = s_k (c_hi - c_lo) / (hi - lo)
 * (one-sided at the ends), s_k the knot's scale at this time. */
static void hermite_knots_ref(size_t n, const double (*c)[3], const double *s, double v,
                              double out[3])
{
    double u = (v < 0 ? 0 : (v > 1 ? 1 : v)) * (double)(n - 1), t;
    size_t seg = (size_t)u, e;
    int ch;
    if (seg > n - 2)
        seg = n - 2;
    t = u - (double)seg;
    for (ch = 0; ch < 3; ch++) {
        double T[2];
        for (e = 0; e < 2; e++) {
            size_t k = seg + e, lo = k ? k - 1 : 0, hi = k + 1 < n ? k + 1 : n - 1;
            T[e] = s[k] * (c[hi][ch] - c[lo][ch]) / (double)(hi - lo);
        }
        out[ch] = (2 * t * t * t - 3 * t * t + 1) * c[seg][ch] + (t * t * t - 2 * t * t + t) * T[0] +
                  (-2 * t * t * t + 3 * t * t) * c[seg + 1][ch] + (t * t * t - t * t) * T[1];
    }
}

/* The paper animates the interpolating function "by changing tangent
 * vectors in all points": each knot's tangent scale s_k(t) = a_k + (e_k -
 * a_k) f_k(t), on its own. The colour follows the curve written out at
 * every time, changes over time only where a knot's scale does, keeps
 * passing through the colours, equals the IR walked node by node, and is
 * the one-tension curve when the scales are the tension's. */
static void test_hermite_tangents(void **state)
{
    static const char text[] =
        "texanim: 1\n"
        "base: {fbm: {octaves: 0, amplitude: 1}}\n"
        "color:\n"
        "  hermite:\n"
        "    colors: [[0, 0, 0], [0.9, 0.1, 0.2], [0.3, 0.8, 0.1], [1, 1, 0.5]]\n"
        "    tangents: [1, 0.5, 2, 1]\n"
        "    tangents_end: [1, 3, 0, 1]\n"
        "    tangent_functions: [identity, smoothstep, ease-in, identity]\n";
    static const double c[4][3] = { { 0, 0, 0 }, { 0.9, 0.1, 0.2 }, { 0.3, 0.8, 0.1 },
                                    { 1, 1, 0.5 } };
    static const double a[4] = { 1, 0.5, 2, 1 }, e[4] = { 1, 3, 0, 1 };
    struct ta_timefn f[4];
    struct ta_error err;
    ta_scene *s = NULL;
    ta_effect *base, *col;
    int ti, vi, k;
    (void)state;
    for (k = 0; k < 4; k++)
        ta_timefn_default(&f[k]);
    f[1].kind = TA_TIMEFN_SMOOTHSTEP;
    f[2].kind = TA_TIMEFN_EASE_IN;
    assert_int_equal(ta_scene_load_string(&s, text, strlen(text), "h.yaml", NULL, &err), 0);
    base = ta_scene_get(s, TA_EFFECT_BASE, 0);
    col = ta_scene_get(s, TA_EFFECT_COLOR, 0);
    for (vi = 0; vi <= 12; vi++) {
        /* 0 octaves: the fBm is 0, the term 0.5, the value the weight / 2 */
        double v = vi / 12.0, first[3] = { 0, 0, 0 };
        ta_prog *p = NULL;
        assert_int_equal(ta_effect_set_float(base, "weight", 2 * v, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        assert_int_equal(ta_prog_uses_time(p), 1);
        for (ti = 0; ti <= 8; ti++) {
            double t = ti / 8.0, sk[4], ref[3], got[3], walked[3], x = 0.25, y = -0.5, z = 0.125, val;
            for (k = 0; k < 4; k++)
                sk[k] = a[k] + (e[k] - a[k]) * ta_timefn_eval(&f[k], t);
            hermite_knots_ref(4, c, sk, v, ref);
            assert_int_equal(ta_eval(p, t, 1, &x, &y, &z, &got[0], &got[1], &got[2], &val), 0);
            for (k = 0; k < 3; k++)
                assert_near(got[k], ref[k], 1e-14);
            ir_walk(p, x, y, z, t, walked, NULL);
            assert_memory_equal(walked, got, sizeof(got));
            if (ti == 0)
                memcpy(first, got, sizeof(first));
            /* at a knot the colour is the knot's, whatever the tangents */
            if (vi % 4 == 0)
                for (k = 0; k < 3; k++)
                    assert_near(got[k], c[vi / 4][k], 1e-15);
        }
        /* v in (1/3, 1): segments touching the animated knots 1 and 2 change
         * between ntime 0 and 1; the knots themselves do not */
        if (vi % 4 != 0) {
            double last[3], x = 0.25, y = -0.5, z = 0.125, val;
            assert_int_equal(ta_eval(p, 1, 1, &x, &y, &z, &last[0], &last[1], &last[2], &val), 0);
            assert_true(fabs(last[0] - first[0]) + fabs(last[1] - first[1]) +
                        fabs(last[2] - first[2]) > 1e-3);
        }
        ta_prog_destroy(&p);
    }
    /* tangents all equal to the tension and no change: the one-tension
     * program, text for text */
    {
        static const char one[] = "texanim: 1\nbase: fbm\ncolor:\n  hermite: {colors: "
                                  "[[0, 0, 0], [0.9, 0.1, 0.2], [1, 1, 0.5]], tension: 0.75}\n";
        static const char per[] = "texanim: 1\nbase: fbm\ncolor:\n  hermite: {colors: "
                                  "[[0, 0, 0], [0.9, 0.1, 0.2], [1, 1, 0.5]], tension: 0.75, "
                                  "tangents: [0.75, 0.75, 0.75]}\n";
        ta_scene *s1 = NULL, *s2 = NULL;
        struct ta_text t1, t2;
        assert_int_equal(ta_scene_load_string(&s1, one, strlen(one), "one.yaml", NULL, &err), 0);
        assert_int_equal(ta_scene_load_string(&s2, per, strlen(per), "per.yaml", NULL, &err), 0);
        assert_int_equal(prog_text(s1, &t1), 0);
        assert_int_equal(prog_text(s2, &t2), 0);
        assert_true(t1.len > 0);
        assert_int_equal(t1.len, t2.len);
        assert_memory_equal(t1.data, t2.data, t1.len);
        ta_text_free(&t1);
        ta_text_free(&t2);
        ta_scene_destroy(&s1);
        ta_scene_destroy(&s2);
    }
    /* every backend prints it (the IR is shared; the op set is unchanged) */
    {
        ta_prog *p = NULL;
        size_t b;
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        for (b = 0; b < ta_emitter_count(); b++) {
            struct ta_emit_params ep;
            struct ta_text t;
            ta_emit_params_default(&ep);
            ep.backend = ta_emitter_name(b);
            if (!(ta_emitter_modes(ep.backend) & (1u << TA_EMIT_EXACT)))
                continue;
            ep.mode = TA_EMIT_EXACT;
            if (ta_emit(p, &ep, &t, &err) != 0)
                print_error("%s: %s\n", ep.backend, err.msg);
            assert_true(t.len > 0);
            ta_text_free(&t);
        }
        ta_prog_destroy(&p);
    }
    (void)col;
    ta_scene_destroy(&s);
}

/* The facts texanim(5) states under "Parameter values" and "Values and
 * colours": the colour lists' defaults, fbm's bound A for 6 octaves of gain
 * 0.5, and the two catmull-rom palettes that leave the colours' range. */
static void test_documented_facts(void **state)
{
    static const char *const black_white[][2] = { { "palette", "colors" },
                                                  { "palettes", "palette1" },
                                                  { "palettes", "palette2" },
                                                  { "hermite", "colors" } };
    static const double p1[4][3] = { { 1, 1, 1 }, { 0, 0, 0 }, { 0, 0, 0 }, { 1, 1, 1 } };
    static const double p2[3][3] = { { 0, 0, 0 }, { 1, 1, 1 }, { 0.2, 0.2, 0.2 } };
    struct ta_fractal_params fp;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_effect *e;
    double o[3], lo = 1, hi = 0;
    size_t i;
    int k;
    (void)state;
    for (i = 0; i < sizeof(black_white) / sizeof(black_white[0]); i++) {
        const struct ta_pvalue *v;
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        assert_int_equal(ta_scene_add(s, black_white[i][0], &e, &err), 0);
        v = &e->values[ta_effect_param_index(e->def, black_white[i][1])];
        assert_int_equal(v->ncolors, 2);
        for (k = 0; k < 3; k++) {
            assert_near(v->colors[0][k], 0, 0);
            assert_near(v->colors[1][k], 1, 0);
        }
        if (!strcmp(black_white[i][0], "palettes")) {
            assert_int_equal(e->values[ta_effect_param_index(e->def, "palette3")].ncolors, 0);
            assert_int_equal(e->values[ta_effect_param_index(e->def, "palette4")].ncolors, 0);
        }
        ta_scene_destroy(&s);
    }
    ta_fractal_params_default(&fp);
    fp.octaves = 6;
    fp.gain = 0.5;
    assert_near(ta_fractal_amplitude(&fp), 1.96875, 0);
    assert_int_equal(ta_palette_eval(TA_PALETTE_CATMULL_ROM, 0.5, 4, p1, o), 0);
    assert_near(o[0], -0.125, 1e-15);
    for (k = 0; k <= 1000; k++) {
        assert_int_equal(ta_palette_eval(TA_PALETTE_CATMULL_ROM, k / 1000.0, 3, p2, o), 0);
        hi = fmax(hi, o[0]);
        lo = fmin(lo, o[0]);
    }
    assert_near(hi, 1.00115, 5e-6);
    assert_near(lo, 0, 0);
}

/* ---- errors --------------------------------------------------------------- */

/* Loads `text` as "t.yaml" and checks the error code, location, message,
 * the single log line and *out. */
static void check_error_named(const char *text, size_t len, const char *name, int code,
                              int line, int col, const char *substr)
{
    struct ta_scene_params sp;
    struct logbuf lb;
    struct ta_error err;
    ta_scene *s = (ta_scene *)&lb; /* not NULL: the loader must clear it */
    char prefix[300];
    int r;
    params_with_log(&sp, &lb);
    memset(&err, 0, sizeof(err));
    r = ta_scene_load_string(&s, text, len, name, &sp, &err);
    snprintf(prefix, sizeof(prefix), "%s:%d:%d: ", name, line, col);
    if (r != code || err.code != code || err.line != line || err.col != col ||
        !strstr(err.msg, substr) || strcmp(err.file, name) != 0 || lb.count != 1 ||
        (line > 0 && strncmp(lb.last, prefix, strlen(prefix)) != 0) || !strstr(lb.last, substr)) {
        print_error("scene:\n%.*s\nexpected %d at %d:%d with '%s'\n"
                    "got      %d (err.code %d) at %s:%d:%d: %s\nlog (%d): %s\n",
                    (int)(len < 400 ? len : 400), text, code, line, col, substr, r, err.code,
                    err.file, err.line, err.col, err.msg, lb.count, lb.last);
        fail();
    }
    assert_null(s);
}

static void check_error(const char *text, int code, int line, int col, const char *substr)
{
    check_error_named(text, strlen(text), "t.yaml", code, line, col, substr);
}

static void test_err_syntax(void **state)
{
    (void)state;
    check_error("texanim: 1\nsize: [1, 2]]\n", TA_ERR_PARSE, 2, 13, "YAML syntax error");
    check_error("texanim: 1\nbase: {fbm: [1, 2}\n", TA_ERR_PARSE, 2, 18,
                "YAML syntax error: mismatched flow mapping end");
    check_error("texanim: 1\n- 3\n", TA_ERR_PARSE, 2, 1, "YAML syntax error");
    /* more than one document */
    check_error("texanim: 1\n---\ntexanim: 1\n", TA_ERR_PARSE, 2, 1, "one YAML document");
    /* the top level is not a mapping */
    check_error("- texanim\n", TA_ERR_PARSE, 1, 1, "a scene file is a mapping");
    /* YAML tags */
    check_error("texanim: 1\nframes: !!int 3\n", TA_ERR_PARSE, 2, 9, "tags (here !!int)");
}

static void test_err_wrong_type(void **state)
{
    (void)state;
    /* a string for a number */
    check_error("texanim: 1\nbase:\n  - fbm: {scale: abc}\n", TA_ERR_TYPE, 3, 18,
                "fbm.scale: expected a number, got 'abc'");
    check_error("texanim: 1\nframes: abc\n", TA_ERR_TYPE, 2, 9, "expected a number, got 'abc'");
    check_error("texanim: 1\nbase:\n  - fbm: {scale: 4x}\n", TA_ERR_TYPE, 3, 18,
                "expected a number, got '4x'");
    check_error("texanim: 1\nbase:\n  - fbm: {scale: \"4\"}\n", TA_ERR_TYPE, 3, 18,
                "expected a number, got the quoted string '4'");
    /* a mapping for a vec3, a wrong count */
    check_error("texanim: 1\nbase:\n  - fbm: {offset: {x: 1}}\n", TA_ERR_TYPE, 3, 19,
                "fbm.offset: expected [x, y, z], got a mapping");
    check_error("texanim: 1\nbase:\n  - fbm: {offset: [1, 2]}\n", TA_ERR_TYPE, 3, 19,
                "expected [x, y, z] (3 numbers), got 2");
    check_error("texanim: 1\nbase:\n  - fbm: {offset: [1, two, 3]}\n", TA_ERR_TYPE, 3, 23,
                "fbm.offset[1]: expected a number, got 'two'");
    /* a sequence for a number; a fraction for an integer */
    check_error("texanim: 1\nbase:\n  - fbm: {scale: [1]}\n", TA_ERR_TYPE, 3, 18,
                "expected a number, got a sequence");
    check_error("texanim: 1\nbase:\n  - fbm: {seed: 2.5}\n", TA_ERR_TYPE, 3, 17,
                "fbm.seed: expected an integer, got '2.5'");
    /* an empty value: located at its key */
    check_error("texanim: 1\nframes:\n", TA_ERR_TYPE, 2, 1, "expected a number, got nothing");
    /* booleans are true/false */
    check_error("texanim: 1\nloop: yes\n", TA_ERR_TYPE, 2, 7, "loop: expected true or false, got 'yes'");
    check_error("texanim: 1\nsize: [1]\n", TA_ERR_TYPE, 2, 7, "expected [width, height]");
    check_error("texanim: 1\ncamera: 3\n", TA_ERR_TYPE, 2, 9, "camera: expected a mapping, got '3'");
    check_error("texanim: 1\nbase:\n  - fbm: 3\n", TA_ERR_TYPE, 3, 10,
                "parameters of fbm: expected a mapping");
    check_error("texanim: 1\ncolor:\n  palette: {colors: [[0, 0, 0], 1]}\n", TA_ERR_TYPE, 3, 33,
                "palette.colors[1]: expected [r, g, b], got '1'");
    check_error("texanim: 1\nbase:\n  - [fbm]\n", TA_ERR_TYPE, 3, 5,
                "each item of base is an effect");
}

static void test_err_range(void **state)
{
    (void)state;
    check_error("texanim: 1\nbase:\n  - fbm: {octaves: 17}\n", TA_ERR_RANGE, 3, 20,
                "fbm.octaves must lie in [0, 16]");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {a: 10, b: 10}}\n", TA_ERR_RANGE, 3, 19,
                "fbm.weight must lie in [-16, 16]");
    check_error("texanim: 1\nframes: 0\n", TA_ERR_RANGE, 2, 9, "frames must lie in 1..100000");
    check_error("texanim: 1\nsize: [16, 100000]\n", TA_ERR_RANGE, 2, 12, "size (height) must lie in");
    check_error("texanim: 1\nview: {x: [1, -1]}\n", TA_ERR_RANGE, 2, 11, "x0 < x1");
    check_error("texanim: 1\ncamera: {fov: 180}\n", TA_ERR_RANGE, 2, 15, "camera.fov must lie in (0, 170)");
    check_error("texanim: 1\ncamera:\n  ambient: 1.5\n", TA_ERR_RANGE, 3, 12, "camera.ambient");
    check_error("texanim: 1\ncolor:\n  palette: {colors: [[0, 0, 0], [2, -1, 0]]}\n", TA_ERR_RANGE,
                3, 21, "palette.colors: colour 1");
    /* checked by ta_scene_set_settings: located at the top-level mapping */
    check_error("# lit needs a light\ntexanim: 1\ncamera: {lit: true, light: [0, 0, 0]}\n",
                TA_ERR_RANGE, 2, 1, "light a non-zero finite direction");
    /* too many effects in a section */
    check_error("texanim: 1\nbase: [fbm, fbm, fbm, fbm, fbm, fbm, fbm, fbm, fbm]\n", TA_ERR_LIMIT,
                2, 48, "base holds at most 8 effects");
    check_error("texanim: 1\ncolor: [palette, palette]\n", TA_ERR_LIMIT, 2, 18, "at most 1 effect");
}

static void test_err_nonfinite(void **state)
{
    (void)state;
    check_error("texanim: 1\nbase:\n  - fbm: {scale: .nan}\n", TA_ERR_RANGE, 3, 18,
                "fbm.scale: expected a finite number, got '.nan'");
    check_error("texanim: 1\nbase:\n  - fbm: {scale: .NaN}\n", TA_ERR_RANGE, 3, 18, "finite");
    check_error("texanim: 1\nbase:\n  - fbm: {scale: nan}\n", TA_ERR_RANGE, 3, 18, "finite");
    check_error("texanim: 1\nbase:\n  - fbm: {scale: .inf}\n", TA_ERR_RANGE, 3, 18,
                "expected a finite number, got '.inf'");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: -.Inf}\n", TA_ERR_RANGE, 3, 19, "finite");
    check_error("texanim: 1\nbase:\n  - fbm: {scale: 1e999}\n", TA_ERR_RANGE, 3, 18, "finite");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {a: 0, b: .nan}}\n", TA_ERR_RANGE, 3, 29,
                "fbm.weight.b: expected a finite number");
    check_error("texanim: 1\nframes: inf\n", TA_ERR_RANGE, 2, 9, "finite");
}

static void test_err_unknown_keys(void **state)
{
    (void)state;
    check_error("texanim: 1\nframe: 3\n", TA_ERR_PARSE, 2, 1,
                "unknown key 'frame' in the scene (top level); did you mean 'frames'?");
    check_error("texanim: 1\nbsae: []\n", TA_ERR_PARSE, 2, 1, "did you mean 'base'?");
    check_error("texanim: 1\nzzzz: 1\n", TA_ERR_PARSE, 2, 1,
                "unknown key 'zzzz' in the scene (top level); expected one of: texanim, frames");
    check_error("texanim: 1\nbase:\n  - fbm: {octave: 3}\n", TA_ERR_PARSE, 3, 11,
                "unknown key 'octave' in fbm; did you mean 'octaves'?");
    check_error("texanim: 1\nbase:\n  - fbm: {lac: 3}\n", TA_ERR_PARSE, 3, 11,
                "did you mean 'lacunarity'?"); /* a prefix */
    check_error("texanim: 1\ncamera: {fovv: 3}\n", TA_ERR_PARSE, 2, 10,
                "unknown key 'fovv' in camera; did you mean 'fov'?");
    check_error("texanim: 1\nview: {x: [-1, 1], zz: 0}\n", TA_ERR_PARSE, 2, 20,
                "unknown key 'zz' in view; did you mean 'z'?");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {a: 1, bb: 3}}\n", TA_ERR_PARSE, 3, 26,
                "unknown key 'bb' in binding of fbm.weight; did you mean 'b'?");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {f: {kind: power, pp: 2}}}\n", TA_ERR_PARSE,
                3, 37, "unknown key 'pp' in time function of fbm.weight.f; did you mean 'p'?");
    /* keys must be names */
    check_error("texanim: 1\n[a]: 1\n", TA_ERR_PARSE, 2, 1, "keys in the scene (top level) must be names");
}

static void test_err_duplicate_key(void **state)
{
    (void)state;
    check_error("texanim: 1\nframes: 2\nframes: 3\n", TA_ERR_PARSE, 3, 1,
                "duplicate key 'frames' in the scene (top level) (first given at line 2, column 1)");
    check_error("texanim: 1\nbase:\n  - fbm: {scale: 2, scale: 3}\n", TA_ERR_PARSE, 3, 21,
                "duplicate key 'scale' in fbm");
    check_error("texanim: 1\ncamera:\n  fov: 20\n  lit: true\n  fov: 30\n", TA_ERR_PARSE, 5, 3,
                "duplicate key 'fov' in camera (first given at line 3, column 3)");
}

static void test_err_effects(void **state)
{
    struct ta_error err;
    ta_scene *s = NULL;
    (void)state;
    check_error("texanim: 1\nbase:\n  - fbn: {}\n", TA_ERR_NOTFOUND, 3, 5,
                "unknown effect 'fbn' in base; did you mean 'fbm'?");
    check_error("texanim: 1\ncolor: {palete: {}}\n", TA_ERR_NOTFOUND, 2, 9,
                "unknown effect 'palete' in color; did you mean 'palette'?");
    /* no close name: the effects of the section's kind are listed */
    check_error("texanim: 1\nbase: [qqqqqqq]\n", TA_ERR_NOTFOUND, 2, 8,
                "unknown effect 'qqqqqqq' in base; expected one of: ");
    check_error("texanim: 1\ncolor: qqqqqqq\n", TA_ERR_NOTFOUND, 2, 8,
                "unknown effect 'qqqqqqq' in color; expected one of: ");
    assert_int_equal(ta_scene_load_string(&s, "texanim: 1\ncolor: qqqqqqq\n", 25, NULL, NULL,
                                          &err), TA_ERR_NOTFOUND);
    assert_non_null(strstr(err.msg, "palette"));
    assert_null(strstr(err.msg, "fbm"));
    assert_null(strstr(err.msg, "linear"));
    /* a close name of another kind says so */
    check_error("texanim: 1\nbase: [linaer]\n", TA_ERR_NOTFOUND, 2, 8,
                "did you mean 'linear' (a motion effect)?");
    /* the wrong kind for the section */
    check_error("texanim: 1\nbase:\n  - linear: {}\n", TA_ERR_PARSE, 3, 5,
                "effect 'linear' is a motion effect and cannot be used in base");
    check_error("texanim: 1\nmotions: [fbm]\n", TA_ERR_PARSE, 2, 11,
                "effect 'fbm' is a base effect and cannot be used in motions");
    check_error("texanim: 1\ncolor: linear\n", TA_ERR_PARSE, 2, 8, "cannot be used in color");
    /* an item with two keys: a parameter indented wrongly */
    check_error("texanim: 1\nbase:\n  - fbm:\n      scale: 4\n    weight: 2\n", TA_ERR_PARSE, 5, 5,
                "found a second key 'weight'");
}

/* expose: and id: inside an effect's parameters: the exposed names are
 * STEM_key (STEM the id, else the effect's name), and the emitted
 * identifiers PREFIX_STEM_key. */
static void test_expose(void **state)
{
    static const char text[] =
        "texanim: 1\n"
        "base:\n"
        "  - fbm: {id: hills, expose: [gain, lacunarity], gain: 0.6}\n"
        "  - fbm: {expose: gain, gain: 0.3}\n";
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    struct ta_prog_param_info pi;
    struct ta_emit_params ep;
    const char *want[3] = { "fbm_gain", "hills_gain", "hills_lacunarity" };
    int seen[3] = { 0, 0, 0 }, k;
    char id[64];
    size_t i;
    (void)state;
    assert_int_equal(ta_scene_load_string(&s, text, strlen(text), "e.yaml", NULL, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    assert_int_equal(ta_prog_param_count(p), 3);
    for (i = 0; i < 3; i++) {
        assert_int_equal(ta_prog_param_info(p, i, &pi), 0);
        for (k = 0; k < 3; k++)
            if (!strcmp(pi.name, want[k]))
                seen[k]++;
        if (!strcmp(pi.name, "hills_gain"))
            assert_true(pi.def == 0.6 && pi.min == 0 && pi.max == 1);
        if (!strcmp(pi.name, "fbm_gain"))
            assert_true(pi.def == 0.3);
    }
    assert_true(seen[0] == 1 && seen[1] == 1 && seen[2] == 1);
    assert_int_equal(ta_prog_param_info(p, 3, &pi), TA_ERR_INVAL);
    ta_emit_params_default(&ep);
    ep.prefix = "tex";
    for (i = 0; i < 3; i++) {
        assert_int_equal(ta_prog_param_info(p, i, &pi), 0);
        assert_int_equal(ta_emit_param_ident(p, &ep, i, id, sizeof(id)), 0);
        assert_true(!strncmp(id, "tex_", 4) && !strcmp(id + 4, pi.name));
    }
    assert_int_equal(ta_emit_param_ident(p, &ep, 0, id, 5), TA_ERR_RANGE);
    assert_int_equal(ta_emit_param_ident(p, &ep, 3, id, sizeof(id)), TA_ERR_INVAL);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    /* errors name the place */
    check_error("texanim: 1\nbase:\n  - fbm: {expose: [gian]}\n", TA_ERR_NOTFOUND, 3, 20,
                "fbm has no parameter 'gian' to expose");
    check_error("texanim: 1\nbase:\n  - fbm: {expose: [seed]}\n", TA_ERR_TYPE, 3, 20,
                "fbm.seed is not a number parameter");
    check_error("texanim: 1\nbase:\n  - fbm: {expose: gain}\n  - fbm: {expose: gain}\n",
                TA_ERR_PARSE, 4, 19, "'fbm_gain' is exposed twice: give one of the fbm effects an id");
    check_error("texanim: 1\nbase:\n  - fbm: {id: Hills}\n", TA_ERR_PARSE, 3, 15,
                "an id is a name of 1 to 15 lower-case letters and digits");
    check_error("texanim: 1\nbase:\n  - fbm: {id: a}\n  - fbm: {id: a}\n", TA_ERR_PARSE, 4, 15,
                "the id 'a' is already used");
    check_error("texanim: 1\nbase:\n  - fbm: {expose: {gain: 1}}\n", TA_ERR_TYPE, 3, 19,
                "expose takes a parameter name or a list of them");
    check_error("texanim: 1\nbase:\n  - fbm: {expose: [gain], gain: {a: 0.2, b: 0.5}}\n",
                TA_ERR_STATE, 3, 20, "changes over time and cannot be exposed");
}

static void test_err_version(void **state)
{
    (void)state;
    check_error("frames: 2\n", TA_ERR_PARSE, 1, 1, "missing format version");
    check_error("# comment\n\nframes: 2\nsize: [4, 4]\n", TA_ERR_PARSE, 3, 1,
                "a scene file needs 'texanim: 1'");
    check_error("texanim: 2\n", TA_ERR_PARSE, 1, 10, "unsupported format version 2");
    check_error("frames: 2\ntexanim: 1.5\n", TA_ERR_PARSE, 2, 10, "unsupported format version 1.5");
    check_error("texanim: one\n", TA_ERR_TYPE, 1, 10, "expected a number, got 'one'");
    /* a typo of the version key is an unknown key with a suggestion */
    check_error("texanum: 1\n", TA_ERR_PARSE, 1, 1, "did you mean 'texanim'?");
}

static void test_err_empty(void **state)
{
    (void)state;
    check_error("", TA_ERR_PARSE, 1, 1, "empty scene file");
    check_error("\n\n   \n", TA_ERR_PARSE, 1, 1, "empty scene file");
    check_error("# only a comment\n", TA_ERR_PARSE, 1, 1, "empty scene file");
    check_error("---\n", TA_ERR_PARSE, 1, 1, "empty scene file");
    check_error("--- ~\n", TA_ERR_PARSE, 1, 5, "a scene file is a mapping");
}

static void test_err_timefn(void **state)
{
    (void)state;
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {a: 1, f: smoothstop}}\n", TA_ERR_NOTFOUND,
                3, 29, "unknown time function 'smoothstop' for fbm.weight.f; did you mean 'smoothstep'?");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {f: {kind: cubic}}}\n", TA_ERR_NOTFOUND, 3,
                30, "unknown time function 'cubic' for fbm.weight.f.kind; expected one of: identity");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {f: {p: 2}}}\n", TA_ERR_PARSE, 3, 23,
                "fbm.weight.f: a time function mapping needs a 'kind'");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {f: {kind: power, p: -1}}}\n", TA_ERR_RANGE,
                3, 23, "exponent p = -1 must be finite and > 0");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {f: {kind: smoothstep, p: 2}}}\n",
                TA_ERR_PARSE, 3, 42, "key 'p' applies only to time functions of kind power");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {f: {kind: piecewise}}}\n", TA_ERR_PARSE, 3,
                23, "a piecewise time function needs 'points'");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {f: {kind: piecewise, points: [[0, 0]]}}}\n",
                TA_ERR_RANGE, 3, 49, "needs 2 to 16 points, got 1");
    check_error("texanim: 1\nbase:\n"
                "  - fbm: {weight: {f: {kind: piecewise, points: [[0, 0], [0.5, 2], [1, 1]]}}}\n",
                TA_ERR_RANGE, 3, 23, "y[1] = 2 is outside [0,1]");
    check_error("texanim: 1\nbase:\n"
                "  - fbm: {weight: {f: {kind: piecewise, points: [[0, 0], [1]]}}}\n",
                TA_ERR_TYPE, 3, 58, "fbm.weight.f.points[1]: expected [t, y] (2 numbers), got 1");
    check_error("texanim: 1\nbase:\n  - fbm: {weight: {f: [smoothstep]}}\n", TA_ERR_TYPE, 3, 23,
                "fbm.weight.f: expected a time function");
}

static void test_err_enum(void **state)
{
    (void)state;
    check_error("texanim: 1\ncolor:\n  palette: {interp: cubic}\n", TA_ERR_NOTFOUND, 3, 21,
                "unknown choice 'cubic' for palette.interp; expected one of: catmull-rom, linear");
    check_error("texanim: 1\ncolor:\n  palette: {interp: linaer}\n", TA_ERR_NOTFOUND, 3, 21,
                "did you mean 'linear'?");
    check_error("texanim: 1\ncolor:\n  palette: {interp: [linear]}\n", TA_ERR_TYPE, 3, 21,
                "palette.interp: expected the name of a choice, got a sequence");
    check_error("texanim: 1\ncamera: {type: sphear}\n", TA_ERR_NOTFOUND, 2, 16,
                "unknown camera type 'sphear' for camera.type; did you mean 'sphere'?");
    check_error("texanim: 1\ncamera: {projection: ortho}\n", TA_ERR_NOTFOUND, 2, 22,
                "did you mean 'orthographic'?");
}

static void test_err_alias(void **state)
{
    static const char bomb[] =
        "texanim: 1\n"
        "a: &a [x, x, x, x, x, x, x, x, x, x]\n"
        "b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
        "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\n"
        "d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n";
    size_t i, n = 45000, len = 0;
    char *big;
    (void)state;
    /* Anchors are refused where they stand, before any alias uses them
     * (and alone: a document of many costs the square of their number to
     * free), at the '&'. */
    check_error("texanim: 1\nframes: &f 3\nsize: [*f, 2]\n", TA_ERR_PARSE, 2, 9,
                "YAML anchors (here &f) are not allowed");
    check_error(bomb, TA_ERR_PARSE, 2, 4, "YAML anchors (here &a) are not allowed");
    check_error("texanim: 1\nframes: &unused 3\nbase: fbm\n", TA_ERR_PARSE, 2, 9,
                "YAML anchors (here &unused) are not allowed");
    check_error("texanim: 1\nbase: [{fbm: &p {scale: 2}}]\n", TA_ERR_PARSE, 2, 14,
                "YAML anchors (here &p)");
    check_error("texanim: 1\nbase: &s\n  - fbm\n", TA_ERR_PARSE, 2, 7, "YAML anchors (here &s)");
    /* aliases without an anchor: where an alias would be a key, or point
     * nowhere */
    check_error("texanim: 1\n*k : 1\n", TA_ERR_PARSE, 2, 1, "aliases (here *k)");
    check_error("texanim: 1\nframes: *nowhere\n", TA_ERR_PARSE, 2, 9, "aliases (here *nowhere)");
    /* 45,000 anchors in 0.5 MB: the error names the first one, at line 3
     * (the event pass stopped there; a built document would cost seconds
     * to free) */
    big = malloc(16 * n + 64);
    assert_non_null(big);
    len += (size_t)sprintf(big, "texanim: 1\njunk:\n");
    for (i = 0; i < n; i++)
        len += (size_t)sprintf(big + len, "- &a%zu %zu\n", i, i);
    check_error_named(big, len, "anchors.yaml", TA_ERR_PARSE, 3, 3, "YAML anchors (here &a0)");
    free(big);
}

/* Scalars libfyaml would have to unescape or fold (it leaked 512 bytes on
 * the first one, through fy_node_get_scalar, and gave eight quotes for
 * it): no scene value needs that, so they are read as written, matching no
 * name and no number. Run under valgrind and ASan, the cases also check
 * that nothing leaks. */
static void test_err_escaped_scalars(void **state)
{
    (void)state;
    check_error("texanim: 1\nbase:\n  - fbm:\n      scale: '''''''''''''''*'\n", TA_ERR_TYPE, 4,
                14, "fbm.scale: expected a number, got the quoted string '''''''''''''''*'");
    check_error("texanim: 1\nbase:\n  - fbm:\n      scale: 'it''s ''quoted'' and ''more'' here'\n",
                TA_ERR_TYPE, 4, 14,
                "got the quoted string 'it''s ''quoted'' and ''more'' here'");
    check_error("texanim: 1\nbase:\n  - \"fb\\x6d\"\n", TA_ERR_NOTFOUND, 3, 5,
                "unknown effect 'fb\\x6d' in base");
    check_error("texanim: 1\nbase: fbm\ncamera: {type: 'pla\n  ne'}\n", TA_ERR_NOTFOUND, 3, 16,
                "unknown camera type 'pla?  ne'");
    check_error("texanim: 1\n'fr''ames': 2\nbase: fbm\n", TA_ERR_PARSE, 2, 1,
                "unknown key 'fr''ames' in the scene (top level)");
}

static void check_ok(const char *text)
{
    struct ta_error err;
    ta_scene *s = NULL;
    int r = ta_scene_load_string(&s, text, strlen(text), "ok.yaml", NULL, &err);
    if (r != 0)
        print_error("%s\n-> %s:%d:%d: %s\n", text, err.file, err.line, err.col, err.msg);
    assert_int_equal(r, 0);
    ta_scene_destroy(&s);
}

/* Views and cameras whose derived numbers overflow, and cameras too near
 * degenerate for POV-Ray and the C renderer to agree: refused at the
 * number at fault (they passed check and render, and pov failed with "a
 * constant is not finite" or rendered differently). */
static void test_err_view_camera(void **state)
{
    struct ta_scene_settings st;
    struct ta_error err;
    ta_scene *s = NULL;
    (void)state;
    /* overflow: the window's width, its centre, the sphere's squares, the
     * noise's coordinates (the view times the scales) */
    check_error("texanim: 1\nview: {x: [-1e308, 1e308]}\nbase: fbm\n", TA_ERR_RANGE, 2, 11,
                "view.x: the window [-1e+308, 1e+308] overflows");
    check_error("texanim: 1\nview: {y: [1e308, 1.7e308]}\nbase: fbm\n", TA_ERR_RANGE, 2, 11,
                "view.y: the window [1e+308, 1.7e+308] overflows");
    check_error("texanim: 1\nview: {x: [-1e300, 1e300], z: 1e308}\nbase: fbm\n", TA_ERR_RANGE,
                2, 31, "view: the noise would be sampled at coordinates that overflow");
    check_error("texanim: 1\nview: {z: -1e308}\ncamera: {distance: 999999}\nbase: fbm\n",
                TA_ERR_RANGE, 2, 11, "coordinates that overflow");
    check_error("texanim: 1\nview: {x: [-1e200, 1e200], y: [0, 1e200]}\n"
                "camera: {type: sphere, distance: 1e5}\nbase: fbm\n",
                TA_ERR_RANGE, 2, 11, "the sphere camera's rays start up to 1e+200");
    /* near-degenerate cameras */
    check_error("texanim: 1\ncamera: {projection: perspective, distance: 1e-5}\nbase: fbm\n",
                TA_ERR_RANGE, 2, 45,
                "camera.distance 1e-05 is below 1e-3 of the view's extent 2");
    check_error("texanim: 1\nview: {x: [0, 1e4]}\ncamera: {projection: perspective, distance: 9}\n"
                "base: fbm\n",
                TA_ERR_RANGE, 3, 45, "below 1e-3 of the view's extent 10000");
    check_error("texanim: 1\nview: {z: 1e17}\ncamera: {projection: perspective}\nbase: fbm\n",
                TA_ERR_RANGE, 2, 11, "view.z 1e+17 is so large that the camera distance 4 is lost");
    check_error("texanim: 1\ncamera: {type: sphere, projection: perspective, distance: 1}\n"
                "base: fbm\n",
                TA_ERR_RANGE, 2, 59, "camera.distance 1 puts the eye on or inside the sphere");
    check_error("texanim: 1\ncamera: {type: sphere, projection: perspective, radius: 4}\n"
                "base: fbm\n",
                TA_ERR_RANGE, 2, 57, "camera.distance 4 puts the eye on or inside the sphere of "
                                     "radius 4");
    check_error("texanim: 1\nview: {z: -3}\ncamera: {type: sphere}\nbase: fbm\n", TA_ERR_RANGE,
                2, 11, "the orthographic sphere camera's rays start at z = view.z + distance = 1");
    /* the edges pass */
    check_ok("texanim: 1\ncamera: {projection: perspective, distance: 0.002}\nbase: fbm\n");
    check_ok("texanim: 1\ncamera: {type: sphere, projection: perspective, distance: 1.001}\n"
             "base: fbm\n");
    check_ok("texanim: 1\nview: {x: [-1e300, 1e300]}\nbase: fbm\n");
    /* and the settings call refuses them too (no place there) */
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    ta_scene_settings_default(&st);
    st.view.x0 = -1e308;
    st.view.x1 = 1e308;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "view.x: the window"));
    ta_scene_settings_default(&st);
    st.camera.kind = TA_CAMERA_SPHERE;
    st.camera.projection = TA_PROJ_PERSPECTIVE;
    st.camera.distance = 0.5;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "inside the sphere"));
    ta_scene_destroy(&s);
}

/* Coordinates reaching the noise past 1e9: the double backends (the C
 * renderer, POV-Ray) no longer agree to 16 bits, and ta_prog_create says so
 * (as the single-precision backends do at their limit); not below. */
static void test_precision_warning(void **state)
{
    static const char far[] = "texanim: 1\nview: {x: [1e12, 1.000001e12]}\nbase: fbm\n";
    static const char near[] = "texanim: 1\nview: {x: [1e5, 1.000001e5]}\nbase: fbm\n";
    struct ta_prog_params pp;
    struct logbuf lb;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    (void)state;
    memset(&lb, 0, sizeof(lb));
    ta_prog_params_default(&pp);
    pp.log.fn = log_cb;
    pp.log.priv = &lb;
    pp.log.max_level = TA_LOG_WARN;
    assert_int_equal(ta_scene_load_string(&s, far, strlen(far), "far.yaml", NULL, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, &pp, &err), 0);
    assert_int_equal(lb.count, 1);
    assert_non_null(strstr(lb.last, "past 1e9"));
    assert_non_null(strstr(lb.last, "the C renderer and POV-Ray"));
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    memset(&lb, 0, sizeof(lb));
    assert_int_equal(ta_scene_load_string(&s, near, strlen(near), "near.yaml", NULL, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, &pp, &err), 0);
    assert_int_equal(lb.count, 0);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    /* An infinite bound (an op with no finite one, as in the whirlpool
     * preset) says nothing of the coordinates: no warning from the
     * double check nor from the single-precision backends (rsl said "up to
     * inf"). */
    {
        struct ta_emit_params ep;
        struct ta_text t = { NULL, 0 };
        double R = 0;
        memset(&lb, 0, sizeof(lb));
        assert_int_equal(ta_scene_load_preset(&s, "whirlpool", NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, &pp, &err), 0);
        assert_int_equal(ta_prog_coord_bound(p, &R), 0);
        assert_false(isfinite(R));
        ta_emit_params_default(&ep);
        ep.backend = "rsl";
        assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
        ta_text_free(&t);
        assert_int_equal(lb.count, 0);
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
}

static void test_err_files(void **state)
{
    struct ta_scene_params sp;
    struct logbuf lb;
    struct ta_error err;
    ta_scene *s = (ta_scene *)&lb;
    static const char bad[] = "texanim: 1\nbase:\n  - fbm: {octave: 3}\n";
    char path[64], *big, msg[300];
    int r;
    (void)state;

    /* an error in a real file names the path */
    params_with_log(&sp, &lb);
    r = load_temp(bad, strlen(bad), path, &s, &sp, &err);
    assert_int_equal(r, TA_ERR_PARSE);
    assert_null(s);
    assert_string_equal(err.file, path);
    assert_int_equal(err.line, 3);
    assert_int_equal(err.col, 11);
    assert_non_null(strstr(err.msg, "did you mean 'octaves'?"));
    assert_int_equal(lb.count, 1);
    snprintf(msg, sizeof(msg), "%s:3:11: unknown key 'octave'", path);
    assert_non_null(strstr(lb.last, msg));

    /* a missing file (the one just removed): TA_ERR_IO with the strerror
     * text, no position */
    s = (ta_scene *)&lb;
    params_with_log(&sp, &lb);
    r = ta_scene_load_file(&s, path, &sp, &err);
    assert_int_equal(r, TA_ERR_IO);
    assert_int_equal(err.code, TA_ERR_IO);
    assert_null(s);
    assert_string_equal(err.file, path);
    assert_int_equal(err.line, 0);
    assert_int_equal(err.col, 0);
    assert_non_null(strstr(err.msg, strerror(ENOENT)));
    assert_int_equal(lb.count, 1);
    assert_non_null(strstr(lb.last, strerror(ENOENT)));

    /* a directory cannot be read */
    assert_int_equal(ta_scene_load_file(&s, "/tmp", NULL, &err), TA_ERR_IO);
    assert_null(s);

    /* too large: checked before parsing, for files and strings */
    big = malloc((size_t)TA_MAX_SCENE_FILE + 2);
    assert_non_null(big);
    memcpy(big, "texanim: 1\nbase: fbm\n", 21);
    memset(big + 21, '#', (size_t)TA_MAX_SCENE_FILE - 21);
    big[TA_MAX_SCENE_FILE] = '\n'; /* TA_MAX_SCENE_FILE + 1 bytes */
    params_with_log(&sp, &lb);
    r = load_temp(big, (size_t)TA_MAX_SCENE_FILE + 1, path, &s, &sp, &err);
    assert_int_equal(r, TA_ERR_LIMIT);
    assert_null(s);
    assert_string_equal(err.file, path);
    assert_int_equal(err.line, 0);
    assert_non_null(strstr(err.msg, "too large"));
    assert_int_equal(lb.count, 1);
    assert_int_equal(ta_scene_load_string(&s, big, (size_t)TA_MAX_SCENE_FILE + 1, "big", NULL,
                                          &err), TA_ERR_LIMIT);
    assert_null(s);
    assert_non_null(strstr(err.msg, "too large"));
    /* exactly the limit is fine */
    big[TA_MAX_SCENE_FILE - 1] = '\n';
    r = load_temp(big, (size_t)TA_MAX_SCENE_FILE, path, &s, NULL, &err);
    free(big);
    assert_int_equal(r, 0);
    ta_scene_destroy(&s);
}

/* Parameters that do not go together (each effect's check hook), and a
 * scene with no base texture: reported by the loader at the parameter at
 * fault (the effect's name when it was left at its default), not later by
 * ta_prog_create without a place. */
static void test_err_checks(void **state)
{
    (void)state;
    check_error("texanim: 1\nbase: fbm\nshapes:\n  - remap: {lo: 0.8, hi: 0.2}\n",
                TA_ERR_RANGE, 4, 26, "remap: lo must be below hi at every time");
    /* bound: lo 0..1 and hi 0.5 cross */
    check_error("texanim: 1\nbase: fbm\nshapes:\n  - remap:\n      lo: {a: 0, b: 1}\n"
                "      hi: 0.5\n", TA_ERR_RANGE, 6, 11, "(lo 0..1, hi 0.5..0.5)");
    /* hi left at its default (1): the effect's name */
    check_error("texanim: 1\nbase: fbm\nshapes: {remap: {lo: 2}}\n", TA_ERR_RANGE, 3, 10,
                "remap: lo must be below hi");
    check_error("texanim: 1\nbase: fbm\ncolor:\n  palettes:\n"
                "    palette1: [[0, 0, 0], [1, 1, 1]]\n    palette2: [[1, 0, 0]]\n",
                TA_ERR_RANGE, 6, 15, "palettes.palette2 has 1 colours but palette1 has 2");
    check_error("texanim: 1\nbase: fbm\ncolor:\n  palettes:\n"
                "    palette4: [[0, 0, 0], [1, 1, 1]]\n", TA_ERR_RANGE, 5, 15,
                "palette4 is set but palette3 is empty");
    check_error("texanim: 1\nbase: fbm\ncolor:\n  palettes: {weights: [1, 0.5, 0]}\n",
                TA_ERR_RANGE, 4, 23, "palettes.weights holds 3 numbers");
    check_error("texanim: 1\nbase: fbm\ncolor:\n  palettes:\n    functions:\n      - identity\n"
                "      - {kind: piecewise, points: [[0, 0], [0.5, 1], [1, 0]]}\n",
                TA_ERR_RANGE, 6, 7, "palettes.functions[1]: the time function of knot 1 must");
    check_error("texanim: 1\nbase:\n  - wood: {axis: [0, 0, 0]}\n", TA_ERR_RANGE, 3, 18,
                "wood: axis must not be the zero vector");
    check_error("texanim: 1\nloop: true\nbase:\n  - turbulence: {evolve: {a: 1, b: 1}}\n",
                TA_ERR_UNSUPPORTED, 4, 26, "turbulence: evolve cannot be bound to time");
    /* the same evolve is fine when the scene does not loop */
    check_error("texanim: 1\nbase:\n  - turbulence: {evolve: {a: 1, b: 1}}\nshapes: {remap: {lo: 3}}\n",
                TA_ERR_RANGE, 4, 10, "remap: lo must be below hi");
    check_error("texanim: 1\nbase: fbm\ncolor:\n  hermite: {tangents: [1, 2, 3]}\n",
                TA_ERR_RANGE, 4, 23, "hermite.tangents holds 3 numbers");
    check_error("texanim: 1\nbase: fbm\ncolor:\n  hermite: {tangents_end: [1, 2]}\n",
                TA_ERR_RANGE, 4, 27, "tangents_end is set but tangents is empty");
    check_error("texanim: 1\nbase: fbm\ncolor:\n  hermite: {tangents: [1, 2], "
                "tangent_functions: [smoothstep, identity]}\n", TA_ERR_RANGE, 4, 50,
                "tangent_functions is set but tangents_end is empty");
    /* no base texture: at the top, or at an empty base section */
    check_error("texanim: 1\nframes: 3\n", TA_ERR_STATE, 1, 1, "the scene has no base texture");
    check_error("texanim: 1\nbase: []\n", TA_ERR_STATE, 2, 7, "the scene has no base texture");
    check_error("texanim: 1\nbase:\ncolor: palette\n", TA_ERR_STATE, 2, 1,
                "the scene has no base texture");
}

static void test_bad_arguments(void **state)
{
    struct ta_error err;
    ta_scene *s = NULL;
    (void)state;
    assert_int_equal(ta_scene_load_string(NULL, "texanim: 1\n", 11, "x", NULL, &err), TA_ERR_INVAL);
    assert_int_equal(ta_scene_load_string(&s, NULL, 5, "x", NULL, &err), TA_ERR_INVAL);
    assert_null(s);
    assert_int_equal(ta_scene_load_file(NULL, "/tmp/x", NULL, &err), TA_ERR_INVAL);
    assert_int_equal(ta_scene_load_file(&s, NULL, NULL, &err), TA_ERR_INVAL);
    /* err may be NULL */
    assert_int_equal(ta_scene_load_string(&s, "frames: 1\n", 10, NULL, NULL, NULL), TA_ERR_PARSE);
    assert_null(s);
    /* a NULL name stands as "<string>" */
    check_error_named("texanim: 3\n", 11, "<string>", TA_ERR_PARSE, 1, 10, "version 3");
    assert_int_equal(ta_scene_load_string(&s, "texanim: 3\n", 11, NULL, NULL, &err), TA_ERR_PARSE);
    assert_string_equal(err.file, "<string>");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_full_scene),
        cmocka_unit_test(test_file_equals_c_api),
        cmocka_unit_test(test_variants),
        cmocka_unit_test(test_every_parameter),
        cmocka_unit_test(test_err_syntax),
        cmocka_unit_test(test_err_wrong_type),
        cmocka_unit_test(test_err_range),
        cmocka_unit_test(test_err_nonfinite),
        cmocka_unit_test(test_err_unknown_keys),
        cmocka_unit_test(test_err_duplicate_key),
        cmocka_unit_test(test_err_effects),
        cmocka_unit_test(test_expose),
        cmocka_unit_test(test_err_version),
        cmocka_unit_test(test_err_empty),
        cmocka_unit_test(test_err_timefn),
        cmocka_unit_test(test_err_enum),
        cmocka_unit_test(test_err_alias),
        cmocka_unit_test(test_err_escaped_scalars),
        cmocka_unit_test(test_err_view_camera),
        cmocka_unit_test(test_precision_warning),
        cmocka_unit_test(test_err_files),
        cmocka_unit_test(test_hermite_tangents),
        cmocka_unit_test(test_documented_facts),
        cmocka_unit_test(test_err_checks),
        cmocka_unit_test(test_bad_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
