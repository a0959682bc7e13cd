/*
 * glrun_main.c: the command-line front end of the render harness.
 *
 *   glrun [--size WxH] [--uniform NAME=VALUE]... [--info] SHADER.frag OUT.raw
 *   glrun --info
 *
 * Renders the fragment shader SHADER.frag (GLSL ES 3.00) over a W x H float
 * framebuffer (default 64x64) and writes OUT.raw: W * H pixels of four
 * little-endian float32 (R, G, B, A), the top row first, each row left to
 * right; no header. OUT.raw is written to a temporary file beside it and
 * renamed, so it is either complete or not there. --info prints GL_RENDERER,
 * GL_VERSION and the fragment shader's highp float precision.
 *
 * Exit status: 0 done; 77 no EGL/OpenGL ES 3 driver (a test's skip);
 * 1 any other error (bad arguments, unreadable shader, compile or link
 * error, output not written).
 */
#include <errno.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "glrun.h"

#define EXIT_NO_DRIVER 77

static void usage(FILE *f)
{
    fputs("usage: glrun [--size WxH] [--uniform NAME=VALUE]... [--info] SHADER.frag OUT.raw\n"
          "       glrun --info\n"
          "Renders SHADER.frag (GLSL ES 3.00) into OUT.raw: W*H RGBA little-endian\n"
          "float32, top row first. Exit 77 when no EGL/OpenGL ES 3 driver opens.\n", f);
}

/* Parses a positive int that is the whole of [s, end) or up to end char. */
static int parse_dim(const char *s, char **end, int *out)
{
    long v;
    if (*s < '0' || *s > '9')
        return -1;
    errno = 0;
    v = strtol(s, end, 10);
    if (errno || v < 1 || v > INT_MAX)
        return -1;
    *out = (int)v;
    return 0;
}

/* "WxH" into w and h; -1 when it is not two positive integers. */
static int parse_size(const char *s, int *w, int *h)
{
    char *end;
    if (parse_dim(s, &end, w) || *end != 'x')
        return -1;
    if (parse_dim(end + 1, &end, h) || *end)
        return -1;
    return 0;
}

/* "NAME=VALUE" into u (u->name points into s, which is modified). */
static int parse_uniform(char *s, struct gl_uniform *u)
{
    char *eq = strchr(s, '='), *end;
    double v;
    if (!eq || eq == s || !eq[1])
        return -1;
    *eq = '\0';
    errno = 0;
    v = strtod(eq + 1, &end);
    if (*end || errno == ERANGE)
        return -1;
    u->name = s;
    u->value = (float)v;
    return 0;
}

/* The whole file as a NUL-terminated string; NULL with errno set. */
static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL, *p;
    size_t len = 0, cap = 0, got;
    int e;
    if (!f)
        return NULL;
    for (;;) {
        if (cap - len < 4096) {
            cap = cap ? 2 * cap : 8192;
            p = realloc(buf, cap);
            if (!p) {
                free(buf);
                fclose(f);
                errno = ENOMEM;
                return NULL;
            }
            buf = p;
        }
        got = fread(buf + len, 1, cap - len - 1, f);
        len += got;
        if (got == 0)
            break;
    }
    e = ferror(f) ? (errno ? errno : EIO) : 0;
    fclose(f);
    if (e) {
        free(buf);
        errno = e;
        return NULL;
    }
    if (memchr(buf, '\0', len)) {
        free(buf);
        errno = EINVAL;
        return NULL;
    }
    buf[len] = '\0';
    return buf;
}

/* Writes n floats as little-endian float32 to path through path.tmpPID and
 * rename(); 0, or -1 with errno set and no file left. */
static int write_raw(const char *path, const float *v, size_t n)
{
    char tmp[PATH_MAX + 32];
    unsigned char b[4 * 256];
    size_t i = 0, k;
    FILE *f;
    int ok = 1, e = 0;
    if (snprintf(tmp, sizeof(tmp), "%s.tmp%ld", path, (long)getpid()) >= (int)sizeof(tmp)) {
        errno = ENAMETOOLONG;
        return -1;
    }
    f = fopen(tmp, "wb");
    if (!f)
        return -1;
    while (ok && i < n) {
        size_t m = n - i < 256 ? n - i : 256;
        for (k = 0; k < m; k++) {
            uint32_t x;
            memcpy(&x, &v[i + k], 4);
            b[4 * k] = (unsigned char)(x & 0xff);
            b[4 * k + 1] = (unsigned char)(x >> 8 & 0xff);
            b[4 * k + 2] = (unsigned char)(x >> 16 & 0xff);
            b[4 * k + 3] = (unsigned char)(x >> 24);
        }
        errno = 0;
        ok = fwrite(b, 4, m, f) == m;
        i += m;
    }
    ok = ok && fflush(f) == 0;
    e = ok ? 0 : (errno ? errno : EIO);
    if (fclose(f) != 0 && ok) {
        ok = 0;
        e = errno ? errno : EIO;
    }
    if (ok && rename(tmp, path) != 0) {
        ok = 0;
        e = errno;
    }
    if (!ok) {
        unlink(tmp);
        errno = e;
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *shader = NULL, *out = NULL;
    struct gl_uniform *u;
    struct gl_ctx *c;
    char err[4096];
    char *src;
    float *rgba;
    int w = 64, h = 64, n = 0, info = 0, nfile = 0, i, rc = 1;

    u = malloc(sizeof(*u) * (size_t)(argc > 0 ? argc : 1));
    if (!u) {
        fputs("glrun: out of memory\n", stderr);
        return 1;
    }
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--size") || !strcmp(a, "--uniform")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "glrun: %s needs a value\n", a);
                goto usage_error;
            }
            if (a[2] == 's' && parse_size(argv[i + 1], &w, &h)) {
                fprintf(stderr, "glrun: --size '%s' is not WxH (positive integers)\n", argv[i + 1]);
                goto usage_error;
            }
            if (a[2] == 'u' && parse_uniform(argv[i + 1], &u[n++])) {
                fprintf(stderr, "glrun: --uniform '%s' is not NAME=VALUE (a number)\n",
                        argv[i + 1]);
                goto usage_error;
            }
            i++;
        } else if (!strcmp(a, "--info")) {
            info = 1;
        } else if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            free(u);
            return 0;
        } else if (a[0] == '-' && a[1] && strcmp(a, "--")) {
            fprintf(stderr, "glrun: unknown option '%s'\n", a);
            goto usage_error;
        } else {
            if (!strcmp(a, "--")) {
                if (++i >= argc)
                    break;
                a = argv[i];
            }
            if (nfile == 0)
                shader = a;
            else if (nfile == 1)
                out = a;
            nfile++;
        }
    }
    if (!(nfile == 2 || (nfile == 0 && info))) {
        fprintf(stderr, "glrun: %s\n", nfile > 2 ? "too many arguments"
                                                 : "a shader and an output file are needed");
        goto usage_error;
    }
    if ((size_t)w > SIZE_MAX / 16 / (size_t)h) {
        fprintf(stderr, "glrun: --size %dx%d is too large\n", w, h);
        free(u);
        return 1;
    }

    src = NULL;
    if (shader && !(src = read_text(shader))) {
        fprintf(stderr, "glrun: %s: %s\n", shader,
                errno == EINVAL ? "holds a NUL byte, not shader text" : strerror(errno));
        free(u);
        return 1;
    }
    c = gl_open(err, sizeof(err));
    if (!c) {
        if (shader)
            fprintf(stderr, "glrun: %s: not rendered: %s\n", shader, err);
        else
            fprintf(stderr, "%s\n", err);
        free(src);
        free(u);
        return EXIT_NO_DRIVER;
    }
    if (info)
        printf("renderer: %s\nversion: %s\nhighp float bits: %d\n", gl_renderer(c),
               gl_version(c), gl_highp_bits(c));
    if (!shader) {
        rc = 0;
        goto done;
    }

    rgba = malloc(sizeof(float) * 4 * (size_t)w * (size_t)h);
    if (!rgba) {
        fprintf(stderr, "glrun: %s: out of memory for %dx%d pixels\n", shader, w, h);
        goto done;
    }
    if (gl_render(c, src, w, h, u, n, rgba, err, sizeof(err)) != 0) {
        fprintf(stderr, "glrun: %s: %s\n", shader, err);
    } else if (write_raw(out, rgba, 4 * (size_t)w * (size_t)h) != 0) {
        fprintf(stderr, "glrun: %s: %s (rendering %s)\n", out, strerror(errno), shader);
    } else {
        rc = 0;
    }
    free(rgba);

done:
    gl_close(c);
    free(src);
    free(u);
    return rc;

usage_error:
    usage(stderr);
    free(u);
    return 1;
}
