/*
 * glrun.h: a headless OpenGL ES 3.0 render harness for the tests.
 *
 * gl_open() opens EGL without a display (Mesa's surfaceless platform, so
 * llvmpipe runs on a machine with no X server or GPU) and an OpenGL ES 3.0
 * context with no surface; gl_render() runs one fragment shader over a
 * w x h float framebuffer and hands back every pixel as RGBA floats.
 *
 * The fragment shader sees gl_FragCoord.xy at the pixel centres: (i + 0.5,
 * j + 0.5) for column i counted from the left and row j counted from the
 * BOTTOM, as GL has it. The floats gl_render() returns are in image order
 * instead: the top row first, each row left to right, so the pixel with
 * gl_FragCoord.xy = (i + 0.5, j + 0.5) is at rgba[4 * ((h - 1 - j) * w + i)].
 *
 * A context is current on the thread that opened it, and one gl_ctx at a
 * time per process: EGL keeps one display per platform and process, and
 * gl_close() terminates it.
 */
#ifndef TA_TESTS_GLRUN_H
#define TA_TESTS_GLRUN_H

#include <stddef.h>

struct gl_ctx; /* opaque: the EGL display, the context and what was queried */

/* Opens EGL on the surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA
 * through eglGetPlatformDisplayEXT; EGL_DEFAULT_DISPLAY when that platform
 * is not offered) and makes an OpenGL ES 3.0 context current with no
 * surface (EGL_KHR_surfaceless_context). Returns NULL and writes a one-line
 * reason into err (errlen bytes) when there is no such driver. */
struct gl_ctx *gl_open(char *err, size_t errlen);

/* Releases the context and terminates the display; NULL is ignored. */
void gl_close(struct gl_ctx *c);

/* The GL_RENDERER string (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"). */
const char *gl_renderer(struct gl_ctx *c);

/* The GL_VERSION string (e.g. "OpenGL ES 3.2 Mesa 22.3.6"). */
const char *gl_version(struct gl_ctx *c);

/* The precision in bits of the fragment shader's highp float
 * (glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_HIGH_FLOAT)): 23 for
 * IEEE single precision, which exact comparisons with C floats need. */
int gl_highp_bits(struct gl_ctx *c);

/* A float uniform set before drawing. */
struct gl_uniform {
    const char *name;
    float value;
};

/* Compiles frag, a complete GLSL ES 3.00 fragment shader ("#version 300 es"
 * first, writing an `out vec4` at location 0), links it with a vertex
 * shader whose two triangles cover the viewport, draws it into a w x h
 * RGBA32F framebuffer (EXT_color_buffer_float) and reads it back into rgba
 * (4 * w * h floats, top row first: see above). The n uniforms u (u may be
 * NULL when n is 0) are set first; a name the program does not use is not
 * an error (the compiler may drop an unused uniform). Returns 0, or -1 with
 * the compile or link log, or the GL error and where it happened, in err;
 * rgba is then left in an unspecified state. */
int gl_render(struct gl_ctx *c, const char *frag, int w, int h,
              const struct gl_uniform *u, int n, float *rgba, char *err, size_t errlen);

/* The same, drawing reps times (at least once), each draw followed by
 * glFinish; *best (when not NULL) receives the shortest draw in seconds
 * (wall clock, compiling and reading back not counted). */
int gl_render_timed(struct gl_ctx *c, const char *frag, int w, int h,
                    const struct gl_uniform *u, int n, int reps, double *best, float *rgba,
                    char *err, size_t errlen);

#endif /* TA_TESTS_GLRUN_H */
