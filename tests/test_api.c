/*
 * test_api.c: every error path of the public API, logging, error records,
 * lifetimes and concurrent evaluation of one program.
 */
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

#include <texanim/texanim.h>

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

static void test_strerror_and_version(void **state)
{
    int codes[] = { TA_OK, TA_ERR_INVAL, TA_ERR_NOMEM, TA_ERR_RANGE, TA_ERR_NOTFOUND, TA_ERR_TYPE,
                    TA_ERR_PARSE, TA_ERR_IO, TA_ERR_LIMIT, TA_ERR_STATE, TA_ERR_UNSUPPORTED };
    size_t i, j;
    (void)state;
    for (i = 0; i < sizeof(codes) / sizeof(codes[0]); i++) {
        assert_non_null(ta_strerror(codes[i]));
        for (j = 0; j < i; j++)
            assert_string_not_equal(ta_strerror(codes[i]), ta_strerror(codes[j]));
    }
    assert_string_equal(ta_strerror(-9999), "unknown error");
    assert_int_equal(ta_version(), TA_VERSION_INT);
    assert_non_null(ta_version_string());
}

static void test_scene_errors(void **state)
{
    struct ta_scene_params sp;
    struct ta_scene_settings st;
    struct logbuf lb;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_effect *e = NULL, *m;
    double v3[3] = { 1, 2, 3 }, bad3[3] = { 1, NAN, 3 };
    double cols[2][3] = { { 0, 0, 0 }, { 1, 1, 1 } };
    int i;
    (void)state;
    memset(&lb, 0, sizeof(lb));
    assert_int_equal(ta_scene_create(NULL, NULL), TA_ERR_INVAL);
    ta_scene_params_default(&sp);
    sp.log.fn = log_cb;
    sp.log.priv = &lb;
    sp.log.max_level = TA_LOG_DEBUG;
    assert_int_equal(ta_scene_create(&s, &sp), 0);
    /* unknown effect: error record and log */
    assert_int_equal(ta_scene_add(s, "no-such-effect", &e, &err), TA_ERR_NOTFOUND);
    assert_null(e);
    assert_int_equal(err.code, TA_ERR_NOTFOUND);
    assert_non_null(strstr(err.msg, "no-such-effect"));
    assert_int_equal(lb.count, 1);
    assert_non_null(strstr(lb.last, "no-such-effect"));
    assert_int_equal(ta_scene_add(NULL, "fbm", &e, &err), TA_ERR_INVAL);
    assert_int_equal(ta_scene_add(s, NULL, &e, &err), TA_ERR_INVAL);
    assert_int_equal(ta_scene_add(s, "fbm", &e, NULL), 0); /* err may be NULL */
    assert_non_null(e);
    assert_ptr_equal(ta_scene_get(s, TA_EFFECT_BASE, 0), e);
    /* parameters: unknown key, wrong type, out of range, non-finite */
    assert_int_equal(ta_effect_set_float(e, "nope", 1, &err), TA_ERR_NOTFOUND);
    assert_non_null(strstr(err.msg, "nope"));
    assert_int_equal(ta_effect_set_float(e, "offset", 1, &err), TA_ERR_TYPE);
    assert_int_equal(ta_effect_set_float(e, "octaves", 17, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "octaves"));
    assert_int_equal(ta_effect_set_float(e, "octaves", NAN, &err), TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_float(e, "octaves", INFINITY, &err), TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_float(e, "seed", 1.5, &err), TA_ERR_TYPE);
    assert_int_equal(ta_effect_set_int(e, "seed", 12, &err), 0);
    assert_int_equal(ta_effect_set_vec3(e, "offset", bad3, &err), TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_vec3(e, "offset", NULL, &err), TA_ERR_INVAL);
    assert_int_equal(ta_effect_set_vec3(e, "scale", v3, &err), TA_ERR_TYPE);
    assert_int_equal(ta_effect_set_vec3(e, "offset", v3, &err), 0);
    {
        double got[3], f;
        assert_int_equal(ta_effect_get_vec3(e, "offset", got), 0);
        assert_memory_equal(got, v3, sizeof(got));
        assert_int_equal(ta_effect_get_float(e, "seed", &f), 0);
        assert_true(f == 12);
        assert_int_equal(ta_effect_get_float(e, "zzz", &f), TA_ERR_NOTFOUND);
    }
    assert_int_equal(ta_effect_set_enum(e, "scale", "x", &err), TA_ERR_TYPE);
    assert_int_equal(ta_effect_set_colors(e, "scale", 2, cols, &err), TA_ERR_TYPE);
    /* a failed set leaves the value unchanged */
    {
        double f;
        assert_int_equal(ta_effect_set_float(e, "gain", 0.25, &err), 0);
        assert_int_equal(ta_effect_set_float(e, "gain", 2, &err), TA_ERR_RANGE);
        assert_int_equal(ta_effect_get_float(e, "gain", &f), 0);
        assert_true(f == 0.25);
    }
    /* bindings */
    {
        struct ta_binding b;
        memset(&b, 0, sizeof(b));
        ta_timefn_default(&b.f);
        b.a = 0.5;
        b.b = 0.2;
        assert_int_equal(ta_effect_bind(e, "gain", &b, &err), 0);
        b.b = 0.9; /* a + b = 1.4 > 1 */
        assert_int_equal(ta_effect_bind(e, "gain", &b, &err), TA_ERR_RANGE);
        b.b = 0.2;
        b.f.kind = TA_TIMEFN_POWER;
        b.f.p = -1;
        assert_int_equal(ta_effect_bind(e, "gain", &b, &err), TA_ERR_RANGE);
        b.f.p = 2;
        b.a = NAN;
        assert_int_equal(ta_effect_bind(e, "gain", &b, &err), TA_ERR_RANGE);
        b.a = 0;
        assert_int_equal(ta_effect_bind(e, "seed", &b, &err), TA_ERR_TYPE);
        assert_int_equal(ta_effect_bind(e, "gain", NULL, &err), TA_ERR_INVAL);
    }
    /* colour effect */
    assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
    assert_int_equal(ta_effect_set_colors(e, "colors", 0, cols, &err), TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_colors(e, "colors", 65, cols, &err), TA_ERR_RANGE);
    assert_int_equal(ta_effect_set_colors(e, "colors", 2, NULL, &err), TA_ERR_INVAL);
    cols[1][1] = NAN;
    assert_int_equal(ta_effect_set_colors(e, "colors", 2, cols, &err), TA_ERR_RANGE);
    cols[1][1] = 1;
    assert_int_equal(ta_effect_set_colors(e, "colors", 2, cols, &err), 0);
    assert_int_equal(ta_effect_set_enum(e, "interp", "cubic", &err), TA_ERR_NOTFOUND);
    assert_int_equal(ta_effect_set_enum(e, "interp", NULL, &err), TA_ERR_INVAL);
    assert_int_equal(ta_effect_set_enum(e, "interp", "linear", &err), 0);
    /* motions: a limit */
    for (i = 0; i < TA_MAX_MOTIONS; i++)
        assert_int_equal(ta_scene_add(s, "linear", &m, &err), 0);
    assert_int_equal(ta_scene_add(s, "linear", &m, &err), TA_ERR_LIMIT);
    assert_int_equal(ta_scene_count(s, TA_EFFECT_MOTION), TA_MAX_MOTIONS);
    assert_null(ta_scene_get(s, TA_EFFECT_MOTION, TA_MAX_MOTIONS));
    /* settings */
    assert_int_equal(ta_scene_get_settings(s, &st), 0);
    st.frames = 0;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), TA_ERR_RANGE);
    st.frames = 5;
    st.width = TA_MAX_IMAGE_SIZE + 1;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), TA_ERR_RANGE);
    st.width = 10;
    st.view.x1 = st.view.x0;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), TA_ERR_RANGE);
    st.view.x1 = st.view.x0 + 1;
    st.view.z = NAN;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), TA_ERR_RANGE);
    st.view.z = 0;
    st.loop = 2;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), TA_ERR_RANGE);
    st.loop = 0;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
    assert_true(ta_scene_frame_time(s, 0) == 0);
    assert_true(ta_scene_frame_time(s, 4) == 1);
    st.loop = 1;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
    assert_true(ta_scene_frame_time(s, 4) == 0.8);
    st.loop = 0;
    st.frames = 1;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
    assert_true(ta_scene_frame_time(s, 0) == 0);
    ta_scene_destroy(&s);
    assert_null(s);
    ta_scene_destroy(&s); /* &NULL is fine */
    ta_scene_destroy(NULL);
}

static void test_prog_errors(void **state)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL, *f = NULL;
    struct ta_error err;
    struct ta_view view = { -1, 1, -1, 1, 0 };
    double x = 0.5, y = 0.5, z = 0.5, r, g, b, rgb[12];
    struct ta_emit_params ep;
    struct ta_text t;
    (void)state;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), TA_ERR_STATE);
    assert_non_null(strstr(err.msg, "base"));
    assert_int_equal(ta_prog_create(NULL, s, NULL, &err), TA_ERR_INVAL);
    assert_int_equal(ta_prog_create(&p, NULL, NULL, &err), TA_ERR_INVAL);
    assert_int_equal(ta_scene_add(s, "fbm", NULL, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    /* the program is independent of the scene */
    ta_scene_destroy(&s);
    assert_int_equal(ta_eval(p, 0.5, 1, &x, &y, &z, &r, &g, &b, NULL), 0);
    assert_true(r == g && g == b); /* no colour map: grey */
    assert_int_equal(ta_eval(NULL, 0.5, 1, &x, &y, &z, &r, &g, &b, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_eval(p, NAN, 1, &x, &y, &z, &r, &g, &b, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_eval(p, 0.5, 1, NULL, &y, &z, &r, &g, &b, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_eval(p, 0.5, 0, NULL, NULL, NULL, NULL, NULL, NULL, NULL), 0);
    assert_int_equal(ta_evalf(p, NAN, 0, NULL, NULL, NULL, NULL, NULL, NULL, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_prog_fold(&f, p, INFINITY, &err), TA_ERR_INVAL);
    assert_null(f);
    assert_int_equal(ta_prog_fold(NULL, p, 0, &err), TA_ERR_INVAL);
    assert_int_equal(ta_render_rows(p, 0, &view, 2, 2, 0, 2, rgb), 0);
    assert_int_equal(ta_render_rows(p, 0, &view, 2, 2, 1, 3, rgb), TA_ERR_INVAL);
    assert_int_equal(ta_render_rows(p, 0, &view, 0, 2, 0, 1, rgb), TA_ERR_INVAL);
    assert_int_equal(ta_render_rows(p, 0, NULL, 2, 2, 0, 1, rgb), TA_ERR_INVAL);
    assert_int_equal(ta_render_rows(p, 0, &view, 2, 2, 0, 1, NULL), TA_ERR_INVAL);
    view.x0 = NAN;
    assert_int_equal(ta_render_rows(p, 0, &view, 2, 2, 0, 1, rgb), TA_ERR_INVAL);
    /* emitters */
    assert_true(ta_emitter_count() >= 1);
    assert_string_equal(ta_emitter_name(0), "ir");
    assert_null(ta_emitter_name(ta_emitter_count()));
    assert_string_equal(ta_emitter_extension("ir"), ".ir");
    assert_null(ta_emitter_extension("nope"));
    ta_emit_params_default(&ep);
    ep.backend = "nope";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    ep.backend = "ir";
    ep.prefix = "9bad";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    ep.prefix = "a\"b";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    ep.prefix = "abcdefghijklmnopq";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    ep.prefix = "ok_1";
    ep.mode = (enum ta_emit_mode)7;
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    ep.mode = TA_EMIT_EXACT;
    assert_int_equal(ta_emit(NULL, &ep, &t, &err), TA_ERR_INVAL);
    assert_int_equal(ta_emit(p, &ep, NULL, &err), TA_ERR_INVAL);
    assert_int_equal(ta_emit(p, NULL, &t, &err), TA_ERR_INVAL);
    assert_null(t.data);
    ep.backend = NULL;
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    assert_non_null(strstr(err.msg, "no backend given"));
    ep.backend = "pov";
    ep.part = "surface";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    assert_non_null(strstr(err.msg, "no part 'surface'"));
    ep.part = NULL;
    ep.options = "lit";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    assert_non_null(strstr(err.msg, "no option 'lit'"));
    ep.options = "native-splines, native-splines";
    assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
    ta_text_free(&t);
    assert_null(t.data);
    ta_text_free(NULL);
    ta_prog_destroy(&p);
    assert_null(p);
    ta_prog_destroy(&p);
    ta_prog_destroy(NULL);
}

/* The C API suggests the closest known name (the loader's suggestion,
 * lib/suggest.c) for an unknown effect, parameter, choice, preset, backend
 * or part, and lists the names when none is close. */
static void test_api_suggestions(void **state)
{
    struct ta_error err;
    ta_scene *s = NULL;
    ta_effect *e = NULL;
    ta_prog *p = NULL;
    struct ta_emit_params ep;
    struct ta_text t;
    (void)state;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    assert_int_equal(ta_scene_add(s, "terain", &e, &err), TA_ERR_NOTFOUND);
    assert_string_equal(err.msg, "no effect named 'terain'; did you mean 'terrain'?");
    assert_int_equal(ta_scene_add(s, "zzzzzzzz", &e, &err), TA_ERR_NOTFOUND);
    assert_non_null(strstr(err.msg, "; expected one of: "));
    assert_non_null(strstr(err.msg, "terrain"));
    assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "octave", 3, &err), TA_ERR_NOTFOUND);
    assert_string_equal(err.msg, "effect 'fbm' has no parameter 'octave'; did you mean 'octaves'?");
    assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
    assert_int_equal(ta_effect_set_enum(e, "interp", "linaer", &err), TA_ERR_NOTFOUND);
    assert_string_equal(err.msg, "palette.interp: unknown choice 'linaer'; did you mean 'linear'?");
    ta_scene_destroy(&s);
    assert_int_equal(ta_scene_load_preset(&s, "planett", NULL, &err), TA_ERR_NOTFOUND);
    assert_non_null(strstr(err.msg, "; did you mean 'planet'?"));
    assert_int_equal(ta_scene_load_preset(&s, "planet", NULL, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    ta_scene_destroy(&s);
    ta_emit_params_default(&ep);
    ep.backend = "povray";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    assert_string_equal(err.msg, "no emitter named 'povray'; did you mean 'pov'?");
    ep.backend = "pov";
    ep.part = "includ";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    assert_string_equal(err.msg, "the pov backend has no part 'includ'; did you mean 'include'?");
    /* a message is one line, whatever the name it quotes */
    ep.part = "a\nb\tc";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    assert_non_null(strstr(err.msg, "no part 'a?b?c'"));
    ep.part = NULL;
    ep.backend = "a\nb";
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_NOTFOUND);
    assert_null(strchr(err.msg, '\n'));
    ta_prog_destroy(&p);
}

/* A NULL array with a count is an argument error that says so, not a
 * count outside the range. */
static void test_api_null_arrays(void **state)
{
    struct ta_error err;
    ta_scene *s = NULL;
    ta_effect *e = NULL;
    (void)state;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
    assert_int_equal(ta_effect_set_colors(e, "colors", 3, NULL, &err), TA_ERR_INVAL);
    assert_string_equal(err.msg, "palette.colors: NULL colour array for 3 colours");
    assert_int_equal(ta_scene_add(s, "palettes", &e, &err), 0);
    assert_int_equal(ta_effect_set_floats(e, "weights", 3, NULL, &err), TA_ERR_INVAL);
    assert_string_equal(err.msg, "palettes.weights: NULL number array for 3 numbers");
    assert_int_equal(ta_effect_set_timefns(e, "functions", 3, NULL, &err), TA_ERR_INVAL);
    assert_string_equal(err.msg, "palettes.functions: NULL time function array for 3 functions");
    assert_int_equal(ta_effect_set_floats(e, "weights", 0, NULL, &err), 0);
    assert_int_equal(ta_effect_set_timefns(e, "functions", 0, NULL, &err), 0);
    ta_scene_destroy(&s);
}

/* Every error of ta_scene_load_preset() about a named preset has the file
 * "preset:NAME" (presets.h), the unknown name included. */
static void test_preset_error_file(void **state)
{
    struct ta_error err;
    ta_scene *s = NULL;
    (void)state;
    assert_int_equal(ta_scene_load_preset(&s, "planett", NULL, &err), TA_ERR_NOTFOUND);
    assert_null(s);
    assert_int_equal(err.code, TA_ERR_NOTFOUND);
    assert_string_equal(err.file, "preset:planett");
    assert_int_equal(err.line, 0);
    assert_int_equal(ta_scene_load_preset(&s, NULL, NULL, &err), TA_ERR_INVAL);
    assert_string_equal(err.msg, "ta_scene_load_preset: NULL preset name");
    assert_string_equal(err.file, "");
}

/* ta_emit has no default backend: a NULL ep and a NULL ep->backend are
 * argument errors that say which (emit.h). */
static void test_emit_null_params(void **state)
{
    struct ta_error err;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_emit_params ep;
    struct ta_text t;
    (void)state;
    assert_int_equal(ta_scene_load_preset(&s, "planet", NULL, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    ta_scene_destroy(&s);
    t.data = (char *)"x";
    assert_int_equal(ta_emit(p, NULL, &t, &err), TA_ERR_INVAL);
    assert_null(t.data);
    assert_string_equal(err.msg, "ta_emit: NULL emit parameters (fill them with "
                        "ta_emit_params_default() and set the backend)");
    ta_emit_params_default(&ep);
    ep.backend = NULL;
    assert_int_equal(ta_emit(p, &ep, &t, &err), TA_ERR_INVAL);
    assert_string_equal(err.msg, "ta_emit: no backend given (backend is NULL)");
    ta_prog_destroy(&p);
}

/* ta_prog_stats against facts known without it: the planet preset's scene
 * file (effects/presets/planet.yaml: one terrain of 8 octaves, a linear
 * palette of 9 colours, the gain bound to time) and a scene built here. */
static void test_prog_stats(void **state)
{
    static const double first[3] = { 0.01, 0.02, 0.15 }, last[3] = { 0.95, 0.95, 0.95 };
    ta_scene *s = NULL;
    ta_prog *p = NULL, *f = NULL;
    ta_effect *e = NULL;
    struct ta_error err;
    struct ta_prog_stats st;
    struct ta_binding b;
    size_t k, sum = 0, fbm = (size_t)-1, splinev = (size_t)-1;
    double oct = -1;
    (void)state;
    assert_int_equal(ta_prog_stats(NULL, &st), TA_ERR_INVAL);
    assert_null(ta_prog_op_name(TA_PROG_STATS_MAX_OPS));

    assert_int_equal(ta_scene_load_preset(&s, "planet", NULL, &err), 0);
    assert_int_equal(ta_effect_get_float(ta_scene_get(s, TA_EFFECT_BASE, 0), "octaves", &oct), 0);
    assert_true(oct == 8);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    assert_int_equal(ta_prog_stats(p, NULL), TA_ERR_INVAL);
    assert_int_equal(ta_prog_stats(p, &st), 0);
    assert_int_equal(st.nodes, ta_prog_size(p));
    assert_true(st.varying > 0 && st.varying < st.nodes);
    assert_true(st.nops > 0 && st.nops <= TA_PROG_STATS_MAX_OPS);
    assert_null(ta_prog_op_name(st.nops));
    for (k = 0; k < st.nops; k++) {
        assert_non_null(ta_prog_op_name(k));
        if (!strcmp(ta_prog_op_name(k), "fbm"))
            fbm = k;
        if (!strcmp(ta_prog_op_name(k), "splinev"))
            splinev = k;
        sum += st.ops[k];
    }
    for (; k < TA_PROG_STATS_MAX_OPS; k++)
        assert_int_equal(st.ops[k], 0);
    assert_int_equal(sum, st.nodes);
    assert_string_equal(ta_prog_op_name(0), "const");
    assert_true(fbm < st.nops && splinev < st.nops);
    assert_int_equal(st.ops[fbm], 1);     /* the terrain's fractal sum */
    assert_int_equal(st.ops[splinev], 1); /* the palette */
    assert_true(st.octaves == oct);
    assert_int_equal(st.noise_calls, 8);
    assert_int_equal(st.open_octaves, 0);
    assert_int_equal(st.uses_time, 1);
    assert_int_equal(st.uses_time, ta_prog_uses_time(p));
    /* the palette: its colours with the ends doubled, linear */
    assert_int_equal(st.color_map, TA_SPLINE_LINEAR);
    assert_int_equal(st.color_nknots, 9 + 2);
    for (k = 0; k < 3; k++) {
        assert_true(st.color_knots[0][k] == first[k] && st.color_knots[1][k] == first[k]);
        assert_true(st.color_knots[9][k] == last[k] && st.color_knots[10][k] == last[k]);
    }
    assert_int_equal(ta_spline_check((enum ta_spline_basis)st.color_map, st.color_nknots, NULL), 0);
    /* folded: no time left, the same noise */
    assert_int_equal(ta_prog_fold(&f, p, 0.5, &err), 0);
    assert_int_equal(ta_prog_stats(f, &st), 0);
    assert_int_equal(st.uses_time, 0);
    assert_int_equal(st.noise_calls, 8);
    assert_int_equal(st.color_nknots, 11);
    ta_prog_destroy(&f);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);

    /* A scene built here: a 3-D noise (1), an fBm of 3.5 octaves (4) and a
     * vector-noise perturbation (3); no colour map. */
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    assert_int_equal(ta_scene_add(s, "noise", NULL, &err), 0);
    assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "octaves", 3.5, &err), 0);
    assert_int_equal(ta_scene_add(s, "perturb", NULL, &err), 0);
    assert_int_equal(ta_effect_set_enum(ta_scene_get(s, TA_EFFECT_MOTION, 0), "noise", "vector",
                                        &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    assert_int_equal(ta_prog_stats(p, &st), 0);
    assert_int_equal(st.noise_calls, 1 + 4 + 3);
    assert_true(st.octaves == 3.5);
    assert_int_equal(st.open_octaves, 0);
    assert_int_equal(st.uses_time, 0);
    assert_int_equal(st.color_map, -1);
    assert_int_equal(st.color_nknots, 0);
    ta_prog_destroy(&p);
    /* octaves bound to time (2 + 4 ntime): not a constant until folded */
    memset(&b, 0, sizeof(b));
    ta_timefn_default(&b.f);
    b.a = 2;
    b.b = 4;
    assert_int_equal(ta_effect_bind(e, "octaves", &b, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    assert_int_equal(ta_prog_stats(p, &st), 0);
    assert_int_equal(st.open_octaves, 1);
    assert_int_equal(st.noise_calls, 1 + 3);
    assert_true(st.octaves == 0);
    assert_int_equal(ta_prog_fold(&f, p, 0.3, &err), 0); /* 3.2 octaves */
    assert_int_equal(ta_prog_stats(f, &st), 0);
    assert_int_equal(st.open_octaves, 0);
    assert_int_equal(st.noise_calls, 1 + 4 + 3);
    assert_near(st.octaves, 3.2, 1e-12);
    ta_prog_destroy(&f);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

static void test_registry(void **state)
{
    size_t i, k;
    (void)state;
    assert_true(ta_effect_count() >= 3);
    for (i = 0; i < ta_effect_count(); i++) {
        const struct ta_effect_info *ei = ta_effect_info_get(i);
        assert_non_null(ei);
        assert_ptr_equal(ta_effect_info_find(ei->name), ei);
        assert_non_null(ta_effect_kind_name(ei->kind));
        assert_non_null(ei->doc);
        for (k = 0; k < ei->nparams; k++) {
            const struct ta_param_def *pd = &ei->params[k];
            assert_non_null(pd->key);
            assert_non_null(pd->doc);
            assert_true(pd->min <= pd->max);
            if (pd->type == TA_PARAM_FLOAT || pd->type == TA_PARAM_INT)
                assert_true(pd->def[0] >= pd->min && pd->def[0] <= pd->max);
        }
    }
    assert_null(ta_effect_info_get(ta_effect_count()));
    assert_null(ta_effect_info_find("nope"));
    assert_null(ta_effect_info_find(NULL));
}

/* Every backend describes its parts and options; every part belongs to a
 * set, and names only options the backend has. */
static void test_emitter_registry(void **state)
{
    size_t b, k, q;
    (void)state;
    assert_true(ta_emitter_count() >= 3);
    for (b = 0; b < ta_emitter_count(); b++) {
        const char *name = ta_emitter_name(b);
        size_t np = ta_emitter_part_count(name), no = ta_emitter_option_count(name);
        assert_non_null(name);
        assert_non_null(ta_emitter_extension(name));
        assert_true(ta_emitter_modes(name) & (1u << TA_EMIT_EXACT));
        assert_true(np >= 1);
        for (k = 0; k < np; k++) {
            const struct ta_emit_part_info *pi = ta_emitter_part(name, k);
            const char *s;
            assert_non_null(pi);
            assert_non_null(pi->name);
            assert_non_null(pi->suffix);
            assert_non_null(pi->doc);
            assert_true(strstr(pi->sets, "default") || strstr(pi->sets, "snippet") ||
                        strstr(pi->sets, "clock"));
            for (q = 0; q < k; q++)
                assert_string_not_equal(ta_emitter_part(name, q)->name, pi->name);
            /* each option word of the part is an option of the backend */
            for (s = pi->options; *s;) {
                size_t n = strcspn(s, " "), j;
                int found = 0;
                for (j = 0; j < no; j++)
                    found |= strlen(ta_emitter_option(name, j)->name) == n &&
                             !strncmp(ta_emitter_option(name, j)->name, s, n);
                assert_true(found);
                s += n;
                s += strspn(s, " ");
            }
        }
        assert_null(ta_emitter_part(name, np));
        for (k = 0; k < no; k++)
            assert_non_null(ta_emitter_option(name, k)->doc);
        assert_null(ta_emitter_option(name, no));
    }
    assert_null(ta_emitter_name(ta_emitter_count()));
    assert_int_equal(ta_emitter_part_count("nope"), 0);
    assert_null(ta_emitter_part("nope", 0));
    assert_int_equal(ta_emitter_modes(NULL), 0);
}

struct job {
    const ta_prog *p;
    double *out;
    int ret;
};

static void *worker(void *arg)
{
    struct job *j = arg;
    struct ta_view v = { -1, 1, -1, 1, 0.3 };
    int k;
    for (k = 0; k < 5 && j->ret == 0; k++)
        j->ret = ta_render_rows(j->p, 0.4, &v, 64, 64, 0, 64, j->out);
    return NULL;
}

/* One program evaluated from several threads at once gives the same image
 * as one thread. */
static void test_threads(void **state)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct job jobs[4];
    pthread_t th[4];
    double *ref = malloc(64 * 64 * 3 * sizeof(double));
    int i;
    (void)state;
    assert_non_null(ref);
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    assert_int_equal(ta_scene_add(s, "linear", NULL, NULL), 0);
    assert_int_equal(ta_scene_add(s, "fbm", NULL, NULL), 0);
    assert_int_equal(ta_scene_add(s, "palette", NULL, NULL), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, NULL), 0);
    {
        struct job j = { p, ref, 0 };
        worker(&j);
        assert_int_equal(j.ret, 0);
    }
    for (i = 0; i < 4; i++) {
        jobs[i].p = p;
        jobs[i].out = malloc(64 * 64 * 3 * sizeof(double));
        jobs[i].ret = 0;
        assert_non_null(jobs[i].out);
        assert_int_equal(pthread_create(&th[i], NULL, worker, &jobs[i]), 0);
    }
    for (i = 0; i < 4; i++) {
        pthread_join(th[i], NULL);
        assert_int_equal(jobs[i].ret, 0);
        assert_memory_equal(jobs[i].out, ref, 64 * 64 * 3 * sizeof(double));
        free(jobs[i].out);
    }
    free(ref);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

/* An exposed parameter becomes a program parameter: the emitted shader
 * takes it as an argument, and the C reference evaluates its default. */
static void test_expose(void **state)
{
    ta_scene *s = NULL, *s2 = NULL;
    ta_prog *p = NULL, *p2 = NULL;
    ta_effect *e, *e2;
    struct ta_error err;
    struct ta_binding b;
    struct ta_emit_params ep;
    struct ta_text t;
    double x = 0.3, y = 0.2, z = 0.1, v1, v2;
    (void)state;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "scale", 3, &err), 0);
    assert_int_equal(ta_effect_expose(e, "scale", "9freq", &err), TA_ERR_INVAL);
    assert_int_equal(ta_effect_expose(e, "scale", "fr eq", &err), TA_ERR_INVAL);
    assert_int_equal(ta_effect_expose(e, "scale", "*/ #include", &err), TA_ERR_INVAL);
    assert_int_equal(ta_effect_expose(e, "seed", "s", &err), TA_ERR_TYPE);
    assert_int_equal(ta_effect_expose(e, "scale", "freq", &err), 0);
    memset(&b, 0, sizeof(b));
    ta_timefn_default(&b.f);
    b.a = 1;
    b.b = 1;
    assert_int_equal(ta_effect_bind(e, "scale", &b, &err), TA_ERR_STATE);
    assert_int_equal(ta_effect_bind(e, "gain", &b, &err), TA_ERR_RANGE); /* a + b = 2 > 1 */
    b.a = 0.5;
    b.b = 0.1;
    assert_int_equal(ta_effect_bind(e, "gain", &b, &err), 0);
    assert_int_equal(ta_effect_expose(e, "gain", "g", &err), TA_ERR_STATE);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    /* the same scene without the exposed parameter evaluates the same */
    assert_int_equal(ta_scene_create(&s2, NULL), 0);
    assert_int_equal(ta_scene_add(s2, "fbm", &e2, &err), 0);
    assert_int_equal(ta_effect_set_float(e2, "scale", 3, &err), 0);
    assert_int_equal(ta_effect_bind(e2, "gain", &b, &err), 0);
    assert_int_equal(ta_prog_create(&p2, s2, NULL, &err), 0);
    assert_int_equal(ta_eval(p, 0.4, 1, &x, &y, &z, NULL, NULL, NULL, &v1), 0);
    assert_int_equal(ta_eval(p2, 0.4, 1, &x, &y, &z, NULL, NULL, NULL, &v2), 0);
    assert_true(v1 == v2);
    ta_emit_params_default(&ep);
    ep.backend = "rsl";
    assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
    assert_non_null(strstr(t.data, "float ta_freq_ = 3"));
    ta_text_free(&t);
    ep.backend = "ir";
    assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
    assert_non_null(strstr(t.data, "param #0"));
    ta_text_free(&t);
    ta_prog_destroy(&p);
    ta_prog_destroy(&p2);
    ta_scene_destroy(&s);
    ta_scene_destroy(&s2);
}

/* The coordinate bound, and the warning of single-precision targets. */
static void test_precision_warning(void **state)
{
    struct logbuf lb;
    struct ta_prog_params pp;
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    ta_effect *e;
    double R, off[3] = { 0, 0, 0 };
    int big;
    (void)state;
    for (big = 0; big < 2; big++) {
        memset(&lb, 0, sizeof(lb));
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
        off[0] = big ? 50000 : 0.5;
        assert_int_equal(ta_effect_set_vec3(e, "offset", off, &err), 0);
        ta_prog_params_default(&pp);
        pp.log.fn = log_cb;
        pp.log.priv = &lb;
        pp.log.max_level = TA_LOG_WARN;
        assert_int_equal(ta_prog_create(&p, s, &pp, &err), 0);
        assert_int_equal(ta_prog_coord_bound(p, &R), 0);
        /* view [-1,1], scale 4, offset, 6 octaves of lacunarity 2: 2^5 (measured:
         * the bound is exactly that) */
        assert_true(R == (4 + off[0]) * 32);
        ta_emit_params_default(&ep);
        ep.backend = "pov"; /* double precision: no warning */
        assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
        ta_text_free(&t);
        assert_int_equal(lb.count, 0);
        ep.backend = "rsl";
        assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
        ta_text_free(&t);
        assert_int_equal(lb.count, big);
        if (big)
            assert_non_null(strstr(lb.last, "fraction bits"));
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    assert_true(ta_noise_recentre(289.0 * 1000 + 0.25) == 0.25);
    assert_true(ta_noise3(289.0 * 1000 + 0.25, 1.5, -0.75, 3) == ta_noise3(0.25, 1.5, -0.75, 3));
    assert_int_equal(ta_prog_coord_bound(NULL, &R), TA_ERR_INVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_strerror_and_version),
        cmocka_unit_test(test_scene_errors),
        cmocka_unit_test(test_prog_errors),
        cmocka_unit_test(test_api_suggestions),
        cmocka_unit_test(test_api_null_arrays),
        cmocka_unit_test(test_preset_error_file),
        cmocka_unit_test(test_emit_null_params),
        cmocka_unit_test(test_prog_stats),
        cmocka_unit_test(test_registry),
        cmocka_unit_test(test_emitter_registry),
        cmocka_unit_test(test_threads),
        cmocka_unit_test(test_expose),
        cmocka_unit_test(test_precision_warning),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
