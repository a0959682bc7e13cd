/*
 * texanim.c: the command-line tool (public API only).
 *
 *   texanim demo [-o DIR] [--frames N] [--size WxH] [--force]
 *       the main job on the built-in preset: evaluates every frame with the
 *       C reference renderer and prints per-frame statistics of the colour.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <texanim/texanim.h>

static void log_stderr(void *priv, enum ta_log_level level, const char *msg)
{
    (void)priv;
    fprintf(stderr, "texanim: %s%s\n", level == TA_LOG_WARN ? "warning: " : "", msg);
}

static int parse_int(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int parse_size(const char *s, int *w, int *h)
{
    char buf[64], *x;
    long a, b;
    if (strlen(s) >= sizeof(buf))
        return -1;
    strcpy(buf, s);
    x = strchr(buf, 'x');
    if (!x)
        return -1;
    *x = 0;
    if (parse_int(buf, 1, TA_MAX_IMAGE_SIZE, &a) < 0 || parse_int(x + 1, 1, TA_MAX_IMAGE_SIZE, &b) < 0)
        return -1;
    *w = (int)a;
    *h = (int)b;
    return 0;
}

/* The built-in preset: fBm drifting along a line through a fire palette. */
static int build_preset(ta_scene *s, struct ta_error *err)
{
    static const double fire[5][3] = {
        { 0.02, 0.0, 0.0 }, { 0.4, 0.02, 0.0 }, { 0.9, 0.25, 0.02 }, { 1.0, 0.7, 0.2 }, { 1.0, 1.0, 0.85 },
    };
    const double up[3] = { 0, -1, 0 };
    ta_effect *e;
    int r;
    if ((r = ta_scene_add(s, "fbm", &e, err)) < 0 || (r = ta_effect_set_float(e, "scale", 3, err)) < 0 ||
        (r = ta_effect_set_float(e, "amplitude", 1.6, err)) < 0)
        return r;
    if ((r = ta_scene_add(s, "linear", &e, err)) < 0 || (r = ta_effect_set_vec3(e, "direction", up, err)) < 0 ||
        (r = ta_effect_set_float(e, "speed", 1, err)) < 0)
        return r;
    if ((r = ta_scene_add(s, "palette", &e, err)) < 0 ||
        (r = ta_effect_set_colors(e, "colors", 5, fire, err)) < 0)
        return r;
    return 0;
}

static int usage(FILE *f)
{
    fprintf(f,
            "usage: texanim demo [--frames N] [--size WxH] [-o DIR] [--force]\n"
            "       texanim --version | --help\n");
    return f == stdout ? 0 : 2;
}

static int cmd_demo(int argc, char **argv)
{
    static const struct option opts[] = {
        { "frames", required_argument, NULL, 'n' }, { "size", required_argument, NULL, 's' },
        { "output", required_argument, NULL, 'o' }, { "force", no_argument, NULL, 'f' },
        { "help", no_argument, NULL, 'h' },         { NULL, 0, NULL, 0 },
    };
    struct ta_scene_params sp;
    struct ta_scene_settings st;
    struct ta_prog_params pp;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    double *rgb = NULL;
    long frames = 8;
    int w = 128, h = 128, c, i, ret = 1;
    optind = 1;
    while ((c = getopt_long(argc, argv, "o:n:s:fh", opts, NULL)) != -1) {
        long v;
        switch (c) {
        case 'n':
            if (parse_int(optarg, 1, TA_MAX_FRAMES, &v) < 0) {
                fprintf(stderr, "texanim demo: --frames takes a whole number in 1..%d, got '%s'\n",
                        TA_MAX_FRAMES, optarg);
                return 2;
            }
            frames = v;
            break;
        case 's':
            if (parse_size(optarg, &w, &h) < 0) {
                fprintf(stderr, "texanim demo: --size takes WxH (e.g. 256x256), got '%s'\n", optarg);
                return 2;
            }
            break;
        case 'o':
        case 'f':
            break;
        case 'h':
            return usage(stdout);
        default:
            return usage(stderr);
        }
    }
    ta_scene_params_default(&sp);
    sp.log.fn = log_stderr;
    sp.log.max_level = TA_LOG_WARN;
    if (ta_scene_create(&s, &sp) < 0 || build_preset(s, &err) < 0) {
        fprintf(stderr, "texanim demo: %s\n", s ? err.msg : "out of memory");
        goto done;
    }
    ta_scene_get_settings(s, &st);
    st.frames = (int)frames;
    st.width = w;
    st.height = h;
    if (ta_scene_set_settings(s, &st, &err) < 0) {
        fprintf(stderr, "texanim demo: %s\n", err.msg);
        goto done;
    }
    ta_prog_params_default(&pp);
    if (ta_prog_create(&p, s, &pp, &err) < 0) {
        fprintf(stderr, "texanim demo: %s\n", err.msg);
        goto done;
    }
    rgb = malloc((size_t)w * h * 3 * sizeof(*rgb));
    if (!rgb) {
        fprintf(stderr, "texanim demo: out of memory\n");
        goto done;
    }
    printf("texanim %s: built-in preset, %ld frames of %dx%d, %zu IR nodes\n", ta_version_string(),
           frames, w, h, ta_prog_size(p));
    printf("frame  ntime     mean_r    mean_g    mean_b    min_lum   max_lum\n");
    for (i = 0; i < frames; i++) {
        double t = ta_scene_frame_time(s, i), sum[3] = { 0, 0, 0 }, lmin = INFINITY, lmax = -INFINITY;
        size_t k, np = (size_t)w * h;
        if (ta_render_rows(p, t, &st.view, w, h, 0, h, rgb) < 0) {
            fprintf(stderr, "texanim demo: frame %d: evaluation failed\n", i);
            goto done;
        }
        for (k = 0; k < np; k++) {
            double l = 0.2126 * rgb[3 * k] + 0.7152 * rgb[3 * k + 1] + 0.0722 * rgb[3 * k + 2];
            sum[0] += rgb[3 * k];
            sum[1] += rgb[3 * k + 1];
            sum[2] += rgb[3 * k + 2];
            if (!(l == l)) {
                fprintf(stderr, "texanim demo: frame %d: NaN at pixel %zu\n", i, k);
                goto done;
            }
            lmin = l < lmin ? l : lmin;
            lmax = l > lmax ? l : lmax;
        }
        printf("%5d  %.6f  %.6f  %.6f  %.6f  %.6f  %.6f\n", i, t, sum[0] / np, sum[1] / np, sum[2] / np,
               lmin, lmax);
    }
    ret = 0;
done:
    free(rgb);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    return ret;
}

int main(int argc, char **argv)
{
    if (argc < 2)
        return usage(stderr);
    if (!strcmp(argv[1], "--version")) {
        printf("texanim %s\n", ta_version_string());
        if (ta_version() != TA_VERSION_INT) {
            fprintf(stderr, "texanim: library version %s does not match the headers\n",
                    ta_version_string());
            return 1;
        }
        return 0;
    }
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))
        return usage(stdout);
    if (!strcmp(argv[1], "demo"))
        return cmd_demo(argc - 1, argv + 1);
    fprintf(stderr, "texanim: unknown command '%s'\n", argv[1]);
    return usage(stderr);
}
