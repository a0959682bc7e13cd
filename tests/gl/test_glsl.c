/*
 * test_glsl.c: the GLSL backend on a GPU (Mesa's llvmpipe through the
 * headless harness of tests/gl/glrun.h), every preset at 128x128, 2 frames:
 *
 *   snippet    PREFIX_color at the points of a flat grid that the test
 *              computes in C with the same float operations as the shader
 *              (x0 + px dx, y0 + py dy, z), against the C float evaluator
 *              (ta_evalf) at those points: max |difference| <= SNIPPET_MAX
 *              in linear RGB (whirlpool, whose vortex goes through exp,
 *              measured 1.3e-5 with llvmpipe's exp and 7.9e-6 with the
 *              expansion's, which GLSL now uses);
 *   fragment   the scene's view (camera, light, background) against the C
 *              reference renderer (ta_render_scene_rows, double): no pixel
 *              more than one 8-bit sRGB level apart (what texanim render
 *              writes as PNG); the linear error against double is reported;
 *   shadertoy  mainImage at iResolution = 128 x 128 and iTime = i / 24
 *              (frame i), sRGB-encoded: no pixel more than one 8-bit level
 *              from the reference's PNG levels.
 *
 * Skipped (77) without an EGL/OpenGL ES 3 driver unless TA_REQUIRE names gl.
 */
#include <math.h>

#include "../test_common.h"

#include "glrun.h"
#include "gl_test.h"
#include "texanim/texanim.h"

#define S 128
#define FRAMES 2
#define FPS 24
#define SNIPPET_MAX 1e-5

static float srgb(float v)
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    return v <= 0.0031308f ? 12.92f * v : 1.055f * powf(v, 1.0f / 2.4f) - 0.055f;
}

static int level(float v)
{
    return (int)floorf(v * 255.0f + 0.5f);
}

static char *emit_part(const ta_prog *p, const char *part, struct ta_emit_params *ep)
{
    struct ta_text t;
    struct ta_error err;
    ep->backend = "glsl";
    ep->part = part;
    if (ta_emit(p, ep, &t, &err) != 0) {
        print_error("emit glsl %s: %s\n", part, err.msg);
        return NULL;
    }
    return t.data;
}

/* prelude + body + main, into one string */
static char *join3(const char *a, const char *b, const char *c)
{
    size_t n = strlen(a) + strlen(b) + strlen(c) + 1;
    char *s = malloc(n);
    if (s)
        snprintf(s, n, "%s%s%s", a, b, c);
    return s;
}

struct stats {
    double snippet_max, view_max;
    int view_levels, toy_levels;
};

static void run_preset(struct gl_ctx *gc, const char *name, struct stats *all)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    struct ta_scene_settings st;
    struct ta_emit_params ep;
    char *snip, *frag, *toy, *src, e[4096];
    float *gpu = malloc(sizeof(float) * 4 * S * S);
    float *x = malloc(sizeof(float) * S * S), *y = malloc(sizeof(float) * S * S);
    float *z = malloc(sizeof(float) * S * S), *r = malloc(sizeof(float) * S * S);
    float *g = malloc(sizeof(float) * S * S), *b = malloc(sizeof(float) * S * S);
    double *ref = malloc(sizeof(double) * 3 * S * S);
    double smax = 0, vmax = 0;
    int f, i, j, k, vlev = 0, tlev = 0;
    assert_true(gpu && x && y && z && r && g && b && ref);
    assert_int_equal(ta_scene_load_preset(&s, name, NULL, &err), 0);
    ta_scene_get_settings(s, &st);
    st.width = st.height = S;
    st.frames = FRAMES;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    ta_emit_params_default(&ep);
    ep.width = ep.height = S;
    ep.frames = FRAMES;
    snip = emit_part(p, "snippet", &ep);
    frag = emit_part(p, "fragment", &ep);
    toy = emit_part(p, "shadertoy", &ep);
    assert_true(snip && frag && toy);
    for (f = 0; f < FRAMES; f++) {
        double t = ta_scene_frame_time(s, f);
        struct gl_uniform u = { "ntime", (float)t };
        struct gl_uniform ut = { "iTime", (float)f / FPS };
        const struct ta_view *v = &st.view;
        float dx = (float)((v->x1 - v->x0) / S), dy = (float)((v->y1 - v->y0) / S);
        char main_s[1024];
        /* snippet: the flat grid, the same float operations in C */
        snprintf(main_s, sizeof(main_s),
                 "out vec4 t_out;\nuniform highp float ntime;\nvoid main() {\n"
                 "    highp vec3 q = vec3(%.9e + gl_FragCoord.x * %.9e, %.9e + gl_FragCoord.y * "
                 "%.9e, %.9e);\n"
                 "    t_out = vec4(ta_color(q, ntime), 1.0);\n}\n",
                 (double)(float)v->x0, (double)dx, (double)(float)v->y0, (double)dy,
                 (double)(float)v->z);
        src = join3("#version 300 es\nprecision highp float;\n", snip, main_s);
        assert_non_null(src);
        if (gl_render(gc, src, S, S, &u, 1, gpu, e, sizeof(e)) != 0) {
            print_error("%s snippet: %s\n", name, e);
            fail();
        }
        free(src);
        for (j = 0; j < S; j++)
            for (i = 0; i < S; i++) {
                float px = (float)i + 0.5f, py = (float)(S - 1 - j) + 0.5f;
                x[j * S + i] = (float)v->x0 + px * dx;
                y[j * S + i] = (float)v->y0 + py * dy;
                z[j * S + i] = (float)v->z;
            }
        assert_int_equal(ta_evalf(p, (float)t, (size_t)S * S, x, y, z, r, g, b, NULL), 0);
        for (k = 0; k < S * S; k++) {
            double d = fabs((double)gpu[4 * k] - (double)r[k]);
            d = fmax(d, fabs((double)gpu[4 * k + 1] - (double)g[k]));
            d = fmax(d, fabs((double)gpu[4 * k + 2] - (double)b[k]));
            if (!(d <= smax))
                smax = d == d ? d : (double)INFINITY;
        }
        /* fragment: the view against the double reference */
        assert_int_equal(ta_render_scene_rows(p, t, &st, 0, S, ref), 0);
        if (gl_render(gc, frag, S, S, &u, 1, gpu, e, sizeof(e)) != 0) {
            print_error("%s fragment: %s\n", name, e);
            fail();
        }
        for (k = 0; k < S * S; k++)
            for (i = 0; i < 3; i++) {
                double d = fabs((double)gpu[4 * k + i] - ref[3 * k + i]);
                int l = abs(level(srgb(gpu[4 * k + i])) - level(srgb((float)ref[3 * k + i])));
                vmax = d > vmax || d != d ? d : vmax;
                vlev = l > vlev ? l : vlev;
            }
        /* shadertoy: sRGB levels at iResolution = S x S */
        src = join3("#version 300 es\nprecision highp float;\n"
                    "const vec3 iResolution = vec3(128.0, 128.0, 1.0);\n"
                    "uniform float iTime;\nout vec4 t_out;\n",
                    toy, "void main() { mainImage(t_out, gl_FragCoord.xy); }\n");
        assert_non_null(src);
        if (gl_render(gc, src, S, S, &ut, 1, gpu, e, sizeof(e)) != 0) {
            print_error("%s shadertoy: %s\n", name, e);
            fail();
        }
        free(src);
        for (k = 0; k < S * S; k++)
            for (i = 0; i < 3; i++) {
                int l = abs(level(gpu[4 * k + i]) - level(srgb((float)ref[3 * k + i])));
                tlev = l > tlev ? l : tlev;
            }
    }
    print_message("%-11s snippet max %.3g vs C float; fragment max %.3g vs C double, %d "
                  "level(s); shadertoy %d level(s)\n",
                  name, smax, vmax, vlev, tlev);
    all->snippet_max = fmax(all->snippet_max, smax);
    all->view_max = fmax(all->view_max, vmax);
    all->view_levels = vlev > all->view_levels ? vlev : all->view_levels;
    all->toy_levels = tlev > all->toy_levels ? tlev : all->toy_levels;
    if (!(smax <= SNIPPET_MAX) || vlev > 1 || tlev > 1) {
        print_error("%s: out of bounds (snippet <= %g, views <= 1 level)\n", name,
                    SNIPPET_MAX);
        fail();
    }
    ta_text_free(&(struct ta_text){ snip, strlen(snip) });
    ta_text_free(&(struct ta_text){ frag, strlen(frag) });
    ta_text_free(&(struct ta_text){ toy, strlen(toy) });
    free(gpu);
    free(x);
    free(y);
    free(z);
    free(r);
    free(g);
    free(b);
    free(ref);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

static void test_presets(void **state)
{
    struct gl_ctx *gc = *state;
    struct stats all = { 0, 0, 0, 0 };
    size_t i;
    for (i = 0; i < ta_preset_count(); i++)
        run_preset(gc, ta_preset_name(i), &all);
    print_message("all presets: snippet max %.3g vs C float; fragment max %.3g vs C double, "
                  "%d level(s); shadertoy %d level(s)\n",
                  all.snippet_max, all.view_max, all.view_levels, all.toy_levels);
}

/* An exposed parameter is a uniform: rendered with the uniform at another
 * value, the fragment shader draws what the C reference draws for a scene
 * with that value (within one 8-bit level), and not what it draws with the
 * default. */
static void render_gain(struct gl_ctx *gc, const char *frag, double gain, int set,
                        float *gpu)
{
    struct gl_uniform u[2] = { { "ntime", 0.5f }, { "ta_hills_gain", (float)gain } };
    char e[4096];
    if (gl_render(gc, frag, S, S, u, set ? 2 : 1, gpu, e, sizeof(e)) != 0) {
        print_error("exposed: %s\n", e);
        fail();
    }
}

static int levels_apart(const float *gpu, const double *ref)
{
    int k, l = 0;
    for (k = 0; k < 3 * S * S; k++) {
        int d = abs(level(srgb(gpu[4 * (k / 3) + k % 3])) - level(srgb((float)ref[k])));
        l = d > l ? d : l;
    }
    return l;
}

static void c_render(const char *text, double *ref)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    struct ta_scene_settings st;
    assert_int_equal(ta_scene_load_string(&s, text, strlen(text), "g.yaml", NULL, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    ta_scene_get_settings(s, &st);
    assert_int_equal(ta_render_scene_rows(p, 0.5, &st, 0, S, ref), 0);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

static void test_exposed(void **state)
{
    static const char fmt[] =
        "texanim: 1\nsize: [128, 128]\nbase:\n  - fbm: {id: hills, %sgain: %s, octaves: 5}\n"
        "color:\n  palette:\n    colors: [[0, 0, 0.2], [0.2, 0.6, 0.2], [1, 1, 0.9]]\n";
    struct gl_ctx *gc = *state;
    char text[512];
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    struct ta_emit_params ep;
    float *gpu = malloc(sizeof(float) * 4 * S * S);
    double *ref = malloc(sizeof(double) * 3 * S * S);
    char *frag;
    int l_def, l_set, l_cross;
    assert_true(gpu && ref);
    snprintf(text, sizeof(text), fmt, "expose: [gain], ", "0.6");
    assert_int_equal(ta_scene_load_string(&s, text, strlen(text), "g.yaml", NULL, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    ta_emit_params_default(&ep);
    frag = emit_part(p, "fragment", &ep);
    assert_non_null(frag);
    assert_non_null(strstr(frag, "uniform highp float ta_hills_gain;"));
    render_gain(gc, frag, 0.6, 1, gpu);
    snprintf(text, sizeof(text), fmt, "", "0.6");
    c_render(text, ref);
    l_def = levels_apart(gpu, ref);
    render_gain(gc, frag, 0.35, 1, gpu);
    l_cross = levels_apart(gpu, ref);
    snprintf(text, sizeof(text), fmt, "", "0.35");
    c_render(text, ref);
    l_set = levels_apart(gpu, ref);
    print_message("exposed gain: at 0.6 %d level(s) from the C reference; set to 0.35, %d "
                  "level(s) from the C reference at 0.35 and %d from the one at 0.6\n",
                  l_def, l_set, l_cross);
    assert_true(l_def <= 1 && l_set <= 1 && l_cross > 8);
    ta_text_free(&(struct ta_text){ frag, strlen(frag) });
    free(gpu);
    free(ref);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

int main(void)
{
    int code, failed;
    struct gl_ctx *c = gl_test_open(&code);
    if (!c)
        return code;
    {
        const struct CMUnitTest tests[] = {
            cmocka_unit_test_prestate(test_presets, c),
            cmocka_unit_test_prestate(test_exposed, c),
        };
        failed = cmocka_run_group_tests_name("glsl", tests, NULL, NULL);
    }
    gl_close(c);
    return failed ? 1 : 0;
}
