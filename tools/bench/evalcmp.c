/*
 * evalcmp.c: the driver of tools/bench-against.sh. For every built-in
 * preset it times ta_eval over a SIZE x SIZE grid of the preset's view
 * (pixel centres as ta_render_rows places them, z = view.z, one grid row
 * per call, colour outputs, ntime 0.5, one thread) and prints one line per
 * preset:
 *     NAME SECONDS CHECKSUM
 * SECONDS is the thread CPU time of the best of REPS renders (after one
 * untimed render), CHECKSUM a 64-bit FNV-1a hash of the output doubles'
 * bytes, so that two builds can be checked to give the same frame.
 *
 * Uses only the public API, so the same file compiles against any texanim
 * build since the presets were embedded; it is not built by meson (the
 * script compiles it against each build it compares).
 *
 * usage: evalcmp [SIZE [REPS]]   (default 512 1)
 */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <texanim/texanim.h>

static double cpu_s(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0)
        clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static uint64_t fnv1a(uint64_t h, const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++) {
        h ^= c[i];
        h *= UINT64_C(1099511628211);
    }
    return h;
}

/* One frame: every row through ta_eval; returns 0 or the error code and
 * folds the output into *hash when hash is not NULL. */
static int frame(const ta_prog *p, const struct ta_view *v, int size, double *buf,
                 uint64_t *hash)
{
    double *x = buf, *y = buf + size, *z = buf + 2 * size;
    double *r = buf + 3 * size, *g = buf + 4 * size, *b = buf + 5 * size;
    for (int i = 0; i < size; i++) {
        x[i] = v->x0 + (i + 0.5) * (v->x1 - v->x0) / size;
        z[i] = v->z;
    }
    for (int j = 0; j < size; j++) {
        double yy = v->y1 - (j + 0.5) * (v->y1 - v->y0) / size;
        int ret;
        for (int i = 0; i < size; i++)
            y[i] = yy;
        ret = ta_eval(p, 0.5, (size_t)size, x, y, z, r, g, b, NULL);
        if (ret < 0)
            return ret;
        if (hash)
            *hash = fnv1a(fnv1a(fnv1a(*hash, r, size * sizeof(*r)), g, size * sizeof(*g)), b,
                          size * sizeof(*b));
    }
    return 0;
}

int main(int argc, char **argv)
{
    int size = argc > 1 ? atoi(argv[1]) : 512;
    int reps = argc > 2 ? atoi(argv[2]) : 1;
    double *buf;
    if (size < 1 || size > 8192 || reps < 1) {
        fprintf(stderr, "usage: evalcmp [SIZE [REPS]]\n");
        return 2;
    }
    buf = malloc((size_t)size * 6 * sizeof(*buf));
    if (!buf)
        return 1;
    for (size_t k = 0; k < ta_preset_count(); k++) {
        const char *name = ta_preset_name(k);
        ta_scene *s = NULL;
        ta_prog *p = NULL;
        struct ta_error err;
        struct ta_scene_settings st;
        double best = -1;
        uint64_t hash = UINT64_C(14695981039346656037);
        if (ta_scene_load_preset(&s, name, NULL, &err) < 0 ||
            ta_prog_create(&p, s, NULL, &err) < 0) {
            fprintf(stderr, "evalcmp: %s: %s\n", name, err.msg);
            ta_scene_destroy(&s);
            free(buf);
            return 1;
        }
        ta_scene_get_settings(s, &st);
        /* The untimed frame warms caches and gives the checksum. */
        if (frame(p, &st.view, size, buf, &hash) < 0) {
            fprintf(stderr, "evalcmp: %s: ta_eval failed\n", name);
            ta_prog_destroy(&p);
            ta_scene_destroy(&s);
            free(buf);
            return 1;
        }
        for (int r = 0; r < reps; r++) {
            double t0 = cpu_s(), t;
            frame(p, &st.view, size, buf, NULL);
            t = cpu_s() - t0;
            if (best < 0 || t < best)
                best = t;
        }
        printf("%s %.6f %016llx\n", name, best, (unsigned long long)hash);
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    free(buf);
    return 0;
}
