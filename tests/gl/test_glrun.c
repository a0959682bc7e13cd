/*
 * test_glrun.c: the render harness itself (tests/gl/glrun.h). A shader
 * that writes gl_FragCoord and one that writes a uniform are rendered at
 * 5x3 and every float read back is compared exactly: the pixel centres at
 * .5, the rows top first, the uniform's value. A shader that does not
 * compile returns -1 with its log. Without an EGL/OpenGL ES 3 driver the
 * test is skipped (exit 77), or fails with TA_REQUIRE=gl
 * (tests/test_common.h).
 */
#include "../test_common.h"

#include "glrun.h"
#include "gl_test.h"

#define W 5
#define H 3

/* The float at channel k of the pixel in column i, row r counted from the
 * top, is exactly want. */
#define assert_pixel(rgba, i, r, k, want)                                             \
    do {                                                                              \
        float got_ = (rgba)[4 * ((r) * W + (i)) + (k)], want_ = (want);               \
        if (!(got_ == want_)) {                                                       \
            print_error("pixel (%d, %d) from the top-left, channel %d: %.9g, "        \
                        "expected %.9g\n", (int)(i), (int)(r), (int)(k),              \
                        (double)got_, (double)want_);                                 \
            fail();                                                                   \
        }                                                                             \
    } while (0)

/* The exact comparisons below need IEEE single precision in the shader. */
static void test_precision(void **state)
{
    struct gl_ctx *c = *state;
    assert_int_equal(gl_highp_bits(c), 23);
    assert_true(gl_renderer(c)[0] != '\0');
    assert_true(gl_version(c)[0] != '\0');
}

/* gl_FragCoord.xy = (i + 0.5, j + 0.5) with j from the bottom; the output
 * has the top row first, so row r from the top holds y = H - 1 - r + 0.5. */
static void test_fragcoord(void **state)
{
    static const char frag[] =
        "#version 300 es\n"
        "precision highp float;\n"
        "layout(location = 0) out vec4 color;\n"
        "void main() {\n"
        "    color = vec4(gl_FragCoord.xy, 0.25, 1.0);\n"
        "}\n";
    struct gl_ctx *c = *state;
    float rgba[4 * W * H];
    char err[1024] = "";
    int i, r;
    memset(rgba, 0xff, sizeof(rgba)); /* NaNs: a pixel not written cannot pass */
    if (gl_render(c, frag, W, H, NULL, 0, rgba, err, sizeof(err)) != 0) {
        print_error("%s\n", err);
        fail();
    }
    for (r = 0; r < H; r++)
        for (i = 0; i < W; i++) {
            assert_pixel(rgba, i, r, 0, (float)i + 0.5f);
            assert_pixel(rgba, i, r, 1, (float)(H - 1 - r) + 0.5f);
            assert_pixel(rgba, i, r, 2, 0.25f);
            assert_pixel(rgba, i, r, 3, 1.0f);
        }
}

/* Uniforms set by name; a name the program does not have is passed over. */
static void test_uniform(void **state)
{
    static const char frag[] =
        "#version 300 es\n"
        "precision highp float;\n"
        "uniform float u_gain;\n"
        "uniform float u_bias;\n"
        "out vec4 color;\n"
        "void main() {\n"
        "    color = vec4(u_gain, u_gain * gl_FragCoord.x, u_bias, -u_gain);\n"
        "}\n";
    static const struct gl_uniform u[] = {
        {"u_gain", 0.375f},
        {"u_absent", 2.0f},
        {"u_bias", -1.5e-3f},
    };
    struct gl_ctx *c = *state;
    float rgba[4 * W * H];
    char err[1024] = "";
    int i, r;
    memset(rgba, 0xff, sizeof(rgba));
    if (gl_render(c, frag, W, H, u, 3, rgba, err, sizeof(err)) != 0) {
        print_error("%s\n", err);
        fail();
    }
    for (r = 0; r < H; r++)
        for (i = 0; i < W; i++) {
            assert_pixel(rgba, i, r, 0, 0.375f);
            /* 0.375 * (i + 0.5) is exact in single precision */
            assert_pixel(rgba, i, r, 1, 0.375f * ((float)i + 0.5f));
            assert_pixel(rgba, i, r, 2, -1.5e-3f);
            assert_pixel(rgba, i, r, 3, -0.375f);
        }
}

/* A syntax error: -1 and the compiler's log; the context stays usable. */
static void test_compile_error(void **state)
{
    static const char bad[] =
        "#version 300 es\n"
        "precision highp float;\n"
        "out vec4 color;\n"
        "void main() {\n"
        "    color = vec4(1.0 +;\n"
        "}\n";
    static const char good[] =
        "#version 300 es\n"
        "precision highp float;\n"
        "out vec4 color;\n"
        "void main() { color = vec4(0.5); }\n";
    struct gl_ctx *c = *state;
    float rgba[4 * W * H];
    char err[1024] = "";
    assert_int_equal(gl_render(c, bad, W, H, NULL, 0, rgba, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "did not compile: "));
    /* the driver's log follows the prefix */
    assert_true(strlen(strstr(err, "did not compile: ")) > strlen("did not compile: "));
    assert_int_equal(gl_render(c, good, W, H, NULL, 0, rgba, err, sizeof(err)), 0);
    assert_pixel(rgba, 4, 2, 3, 0.5f);
}

/* Arguments that cannot be rendered are errors, not crashes. */
static void test_bad_arguments(void **state)
{
    static const char frag[] =
        "#version 300 es\n"
        "precision highp float;\n"
        "uniform int u_count;\n"
        "out vec4 color;\n"
        "void main() { color = vec4(float(u_count)); }\n";
    static const struct gl_uniform u[] = {{"u_count", 1.0f}};
    struct gl_ctx *c = *state;
    float rgba[4 * W * H];
    char err[1024] = "";
    assert_int_equal(gl_render(c, frag, 0, H, NULL, 0, rgba, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "size 0x3"));
    /* glUniform1f on an int uniform is GL_INVALID_OPERATION */
    assert_int_equal(gl_render(c, frag, W, H, u, 1, rgba, err, sizeof(err)), -1);
    assert_non_null(strstr(err, "u_count"));
}

int main(void)
{
    int code, failed;
    struct gl_ctx *c = gl_test_open(&code);
    if (!c)
        return code;
    fprintf(stderr, "highp float %d bits\n", gl_highp_bits(c));
    {
        const struct CMUnitTest tests[] = {
            cmocka_unit_test_prestate(test_precision, c),
            cmocka_unit_test_prestate(test_fragcoord, c),
            cmocka_unit_test_prestate(test_uniform, c),
            cmocka_unit_test_prestate(test_compile_error, c),
            cmocka_unit_test_prestate(test_bad_arguments, c),
        };
        failed = cmocka_run_group_tests_name("glrun", tests, NULL, NULL);
    }
    gl_close(c);
    return failed ? 1 : 0;
}
