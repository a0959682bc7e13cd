/*
 * glrun.c: the headless OpenGL ES 3.0 render harness (see glrun.h).
 */
/* No X11 types in EGL's platform header: only the surfaceless platform is used. */
#define EGL_NO_X11
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "glrun.h"

struct gl_ctx {
    EGLDisplay dpy;
    EGLContext ctx;
    GLuint vs;             /* the full-screen vertex shader, compiled once */
    GLuint vao;            /* an empty vertex array: the vertices come from gl_VertexID */
    int highp_bits;        /* GL_HIGH_FLOAT precision of the fragment shader */
    int float_target;      /* 1 when EXT_color_buffer_float is offered */
    char renderer[256];
    char version[256];
};

/* Two triangles covering clip space [-1, 1]^2, taken from gl_VertexID so
 * that no vertex buffer is needed. */
static const char vertex_src[] =
    "#version 300 es\n"
    "void main() {\n"
    "    const vec2 corner[6] = vec2[6](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0),\n"
    "                                   vec2(-1.0, 1.0), vec2(1.0, -1.0), vec2(1.0, 1.0));\n"
    "    gl_Position = vec4(corner[gl_VertexID], 0.0, 1.0);\n"
    "}\n";

static void set_err(char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    if (!err || !errlen)
        return;
    va_start(ap, fmt);
    vsnprintf(err, errlen, fmt, ap);
    va_end(ap);
}

/* 1 when the space-separated extension string list holds name. */
static int has_word(const char *list, const char *name)
{
    size_t n = strlen(name);
    const char *s = list;
    while (s && (s = strstr(s, name)) != NULL) {
        if ((s == list || s[-1] == ' ') && (s[n] == ' ' || s[n] == '\0'))
            return 1;
        s += n;
    }
    return 0;
}

/* 1 when the current GL context offers the extension name. */
static int has_gl_extension(const char *name)
{
    GLint n = 0, i;
    glGetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (i = 0; i < n; i++) {
        const char *e = (const char *)glGetStringi(GL_EXTENSIONS, (GLuint)i);
        if (e && !strcmp(e, name))
            return 1;
    }
    return 0;
}

static const char *egl_error_name(EGLint e)
{
    switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "an EGL error";
    }
}

static const char *gl_error_name(GLenum e)
{
    switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "a GL error";
    }
}

/* Empties GL's error flags (there may be several), so that a later
 * glGetError() reports what the following calls did. */
static void clear_gl_errors(void)
{
    int k;
    for (k = 0; k < 16 && glGetError() != GL_NO_ERROR; k++)
        ;
}

/* 0 when no GL error is flagged; otherwise -1 with the error and where. */
static int check_gl(const char *where, char *err, size_t errlen)
{
    GLenum e = glGetError();
    if (e == GL_NO_ERROR)
        return 0;
    set_err(err, errlen, "%s: %s (0x%04x)", where, gl_error_name(e), (unsigned)e);
    clear_gl_errors();
    return -1;
}

/* Copies a shader's or program's info log into err after prefix, without
 * the log's trailing newlines. */
static void copy_log(GLuint obj, int is_program, const char *prefix, char *err, size_t errlen)
{
    GLint len = 0;
    size_t used;
    if (!err || !errlen)
        return;
    set_err(err, errlen, "%s", prefix);
    used = strlen(err);
    if (used + 1 >= errlen)
        return;
    if (is_program)
        glGetProgramInfoLog(obj, (GLsizei)(errlen - used), &len, err + used);
    else
        glGetShaderInfoLog(obj, (GLsizei)(errlen - used), &len, err + used);
    if (len <= 0) {
        set_err(err + used, errlen - used, "(the driver gave no log)");
        return;
    }
    used += (size_t)len;
    err[used] = '\0';
    while (used > 0 && (err[used - 1] == '\n' || err[used - 1] == '\r' || err[used - 1] == ' '))
        err[--used] = '\0';
}

/* Compiles one shader; 0 with a log in err when it does not compile. */
static GLuint compile(GLenum type, const char *src, const char *what, char *err, size_t errlen)
{
    GLuint s = glCreateShader(type);
    GLint ok = GL_FALSE;
    char prefix[96];
    if (!s) {
        check_gl(what, err, errlen);
        return 0;
    }
    glShaderSource(s, 1, &src, NULL);
    glCompileShader(s);
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        snprintf(prefix, sizeof(prefix), "%s did not compile: ", what);
        copy_log(s, 0, prefix, err, errlen);
        glDeleteShader(s);
        return 0;
    }
    return s;
}

/* Chooses the display: the surfaceless platform when EGL offers it (no
 * window system needed), else the default display. */
static EGLDisplay open_display(void)
{
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (client && has_word(client, "EGL_EXT_platform_base") &&
        has_word(client, "EGL_MESA_platform_surfaceless")) {
        PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
            (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
        if (get_platform_display) {
            EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA,
                                                EGL_DEFAULT_DISPLAY, NULL);
            if (d != EGL_NO_DISPLAY)
                return d;
        }
    }
    return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

struct gl_ctx *gl_open(char *err, size_t errlen)
{
    static const EGLint config_attribs[] = {
        /* no surface is ever made: any surface type will do */
        EGL_SURFACE_TYPE, 0,
        EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT,
        EGL_NONE,
    };
    static const EGLint context_attribs[] = {
        EGL_CONTEXT_CLIENT_VERSION, 3,
        EGL_NONE,
    };
    struct gl_ctx *c = calloc(1, sizeof(*c));
    EGLConfig config;
    EGLint major = 0, minor = 0, nconfig = 0;
    GLint range[2] = {0, 0}, precision = 0;
    const char *s;

    if (!c) {
        set_err(err, errlen, "gl_open: out of memory");
        return NULL;
    }
    c->dpy = open_display();
    c->ctx = EGL_NO_CONTEXT;
    if (c->dpy == EGL_NO_DISPLAY) {
        set_err(err, errlen, "gl_open: no EGL display (surfaceless or default)");
        free(c);
        return NULL;
    }
    if (!eglInitialize(c->dpy, &major, &minor)) {
        set_err(err, errlen, "gl_open: eglInitialize failed: %s", egl_error_name(eglGetError()));
        free(c);
        return NULL;
    }
    s = eglQueryString(c->dpy, EGL_EXTENSIONS);
    if (!s || !has_word(s, "EGL_KHR_surfaceless_context")) {
        set_err(err, errlen, "gl_open: EGL %d.%d lacks EGL_KHR_surfaceless_context", major, minor);
        goto fail;
    }
    if (!eglBindAPI(EGL_OPENGL_ES_API)) {
        set_err(err, errlen, "gl_open: eglBindAPI(EGL_OPENGL_ES_API) failed: %s",
                egl_error_name(eglGetError()));
        goto fail;
    }
    if (!eglChooseConfig(c->dpy, config_attribs, &config, 1, &nconfig) || nconfig < 1) {
        set_err(err, errlen, "gl_open: no EGL config renders OpenGL ES 3");
        goto fail;
    }
    c->ctx = eglCreateContext(c->dpy, config, EGL_NO_CONTEXT, context_attribs);
    if (c->ctx == EGL_NO_CONTEXT) {
        set_err(err, errlen, "gl_open: eglCreateContext (OpenGL ES 3.0) failed: %s",
                egl_error_name(eglGetError()));
        goto fail;
    }
    if (!eglMakeCurrent(c->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c->ctx)) {
        set_err(err, errlen, "gl_open: eglMakeCurrent without a surface failed: %s",
                egl_error_name(eglGetError()));
        goto fail;
    }

    s = (const char *)glGetString(GL_RENDERER);
    snprintf(c->renderer, sizeof(c->renderer), "%s", s ? s : "(unknown)");
    s = (const char *)glGetString(GL_VERSION);
    snprintf(c->version, sizeof(c->version), "%s", s ? s : "(unknown)");
    glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_HIGH_FLOAT, range, &precision);
    c->highp_bits = precision;
    c->float_target = has_gl_extension("GL_EXT_color_buffer_float");

    c->vs = compile(GL_VERTEX_SHADER, vertex_src, "gl_open: the built-in vertex shader",
                    err, errlen);
    if (!c->vs)
        goto fail;
    glGenVertexArrays(1, &c->vao);
    if (check_gl("gl_open: setting up the vertex array", err, errlen))
        goto fail;
    return c;

fail:
    gl_close(c);
    return NULL;
}

void gl_close(struct gl_ctx *c)
{
    if (!c)
        return;
    if (c->ctx != EGL_NO_CONTEXT) {
        if (eglGetCurrentContext() == c->ctx) {
            if (c->vao)
                glDeleteVertexArrays(1, &c->vao);
            if (c->vs)
                glDeleteShader(c->vs);
        }
        eglMakeCurrent(c->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(c->dpy, c->ctx);
    }
    eglTerminate(c->dpy);
    /* The thread's EGL state (current API, error) goes too. */
    eglReleaseThread();
    free(c);
}

const char *gl_renderer(struct gl_ctx *c)
{
    return c->renderer;
}

const char *gl_version(struct gl_ctx *c)
{
    return c->version;
}

int gl_highp_bits(struct gl_ctx *c)
{
    return c->highp_bits;
}

/* Reverses the order of the h rows of w RGBA pixels, in place: GL reads
 * the bottom row first, the caller wants the top row first. */
static void flip_rows(float *rgba, int w, int h)
{
    size_t row = 4 * (size_t)w, j, k;
    for (j = 0; j < (size_t)h / 2; j++) {
        float *a = rgba + j * row, *b = rgba + ((size_t)h - 1 - j) * row;
        for (k = 0; k < row; k++) {
            float t = a[k];
            a[k] = b[k];
            b[k] = t;
        }
    }
}

static double now_seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int gl_render(struct gl_ctx *c, const char *frag, int w, int h,
              const struct gl_uniform *u, int n, float *rgba, char *err, size_t errlen)
{
    return gl_render_timed(c, frag, w, h, u, n, 1, NULL, rgba, err, errlen);
}

int gl_render_timed(struct gl_ctx *c, const char *frag, int w, int h,
                    const struct gl_uniform *u, int n, int reps, double *best, float *rgba,
                    char *err, size_t errlen)
{
    GLuint fs = 0, prog = 0, fbo = 0, rb = 0;
    GLint ok = GL_FALSE, max_size = 0;
    GLenum status;
    int i, rc = -1;

    if (!c || !frag || !rgba || n < 0 || (n > 0 && !u)) {
        set_err(err, errlen, "gl_render: a context, a shader and an output are needed");
        return -1;
    }
    if (eglGetCurrentContext() != c->ctx &&
        !eglMakeCurrent(c->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c->ctx)) {
        set_err(err, errlen, "gl_render: eglMakeCurrent failed: %s", egl_error_name(eglGetError()));
        return -1;
    }
    if (!c->float_target) {
        set_err(err, errlen, "gl_render: %s lacks GL_EXT_color_buffer_float "
                "(no RGBA32F render target)", c->renderer);
        return -1;
    }
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (w < 1 || h < 1 || w > max_size || h > max_size) {
        set_err(err, errlen, "gl_render: size %dx%d outside 1..%d", w, h, (int)max_size);
        return -1;
    }
    clear_gl_errors();

    fs = compile(GL_FRAGMENT_SHADER, frag, "gl_render: the fragment shader", err, errlen);
    if (!fs)
        goto done;
    prog = glCreateProgram();
    glAttachShader(prog, c->vs);
    glAttachShader(prog, fs);
    glLinkProgram(prog);
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        copy_log(prog, 1, "gl_render: the program did not link: ", err, errlen);
        goto done;
    }

    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, w, h);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    if (check_gl("gl_render: making the RGBA32F framebuffer", err, errlen))
        goto done;
    status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        set_err(err, errlen, "gl_render: the RGBA32F framebuffer is incomplete (0x%04x)",
                (unsigned)status);
        goto done;
    }

    /* Every fragment written as the shader computed it: no dithering, no
     * blending, no test or culling that could drop one. */
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glViewport(0, 0, w, h);
    glUseProgram(prog);
    if (check_gl("gl_render: using the program", err, errlen))
        goto done;

    for (i = 0; i < n; i++) {
        GLint loc;
        if (!u[i].name) {
            set_err(err, errlen, "gl_render: uniform %d has no name", i);
            goto done;
        }
        loc = glGetUniformLocation(prog, u[i].name);
        if (loc < 0)
            continue; /* not in the program (or dropped as unused) */
        glUniform1f(loc, u[i].value);
        if (glGetError() != GL_NO_ERROR) {
            set_err(err, errlen, "gl_render: uniform %s is not a float", u[i].name);
            clear_gl_errors();
            goto done;
        }
    }

    glBindVertexArray(c->vao);
    if (best)
        *best = 0;
    for (i = 0; i < (reps > 0 ? reps : 1); i++) {
        double t0 = now_seconds(), t;
        glDrawArrays(GL_TRIANGLES, 0, 6);
        glFinish();
        t = now_seconds() - t0;
        if (best && (i == 0 || t < *best))
            *best = t;
    }
    if (check_gl("gl_render: drawing", err, errlen))
        goto done;
    /* Rows of 4 floats a pixel are always 4-byte aligned; set anyway. */
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba);
    if (check_gl("gl_render: reading the pixels (glReadPixels GL_RGBA, GL_FLOAT)", err, errlen))
        goto done;
    flip_rows(rgba, w, h);
    rc = 0;

done:
    glBindVertexArray(0);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    if (fbo)
        glDeleteFramebuffers(1, &fbo);
    if (rb)
        glDeleteRenderbuffers(1, &rb);
    if (prog)
        glDeleteProgram(prog);
    if (fs)
        glDeleteShader(fs);
    return rc;
}
