/*
 * bench_glsl.c: GLSL on Mesa's llvmpipe against the C reference, in one
 * process (meson benchmark 'glsl llvmpipe'): for the benchmark's presets
 * (flame, lens, planet, absorption, apple) at 256 x 256, ntime 0.5, the
 * fragment shader's draw (wall clock, the shortest of REPS, llvmpipe
 * restricted to one thread with LP_NUM_THREADS=1 unless the environment
 * sets it) against ta_render_scene_rows in double (thread CPU time, the
 * shortest of REPS), as ns per pixel and their ratio, with the GPU's
 * largest difference from the double reference. Prints a table; exit 77
 * without a driver.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "glrun.h"
#include "texanim/texanim.h"

#define S 256
#define REPS 5

static double cpu_seconds(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void)
{
    static const char *const scenes[] = { "flame", "lens", "planet", "absorption", "apple" };
    static float gpu[4 * S * S];
    static double ref[3 * S * S];
    char err[4096] = "";
    struct gl_ctx *c;
    double lg = 0;
    size_t i;
    int k, r;
    setenv("LP_NUM_THREADS", "1", 0);
    c = gl_open(err, sizeof(err));
    if (!c) {
        fprintf(stderr, "bench_glsl: %s\n", err);
        return 77;
    }
    printf("GLSL (fragment shader) on %s, LP_NUM_THREADS=%s, %dx%d, ntime 0.5, min of %d\n",
           gl_renderer(c), getenv("LP_NUM_THREADS"), S, S, REPS);
    printf("  %-11s %12s %12s %8s %12s\n", "preset", "GLSL ns/px", "C ns/px", "ratio",
           "max vs C");
    for (i = 0; i < sizeof(scenes) / sizeof(scenes[0]); i++) {
        ta_scene *s = NULL;
        ta_prog *p = NULL;
        struct ta_error e;
        struct ta_scene_settings st;
        struct ta_emit_params ep;
        struct ta_text t;
        struct gl_uniform u = { "ntime", 0.5f };
        double best_c = 0, best_g = 0, dmax = 0;
        if (ta_scene_load_preset(&s, scenes[i], NULL, &e) < 0) {
            fprintf(stderr, "bench_glsl: %s\n", e.msg);
            return 1;
        }
        ta_scene_get_settings(s, &st);
        st.width = st.height = S;
        if (ta_scene_set_settings(s, &st, &e) < 0 || ta_prog_create(&p, s, NULL, &e) < 0) {
            fprintf(stderr, "bench_glsl: %s: %s\n", scenes[i], e.msg);
            return 1;
        }
        ta_emit_params_default(&ep);
        ep.backend = "glsl";
        ep.part = "fragment";
        ep.width = ep.height = S;
        if (ta_emit(p, &ep, &t, &e) < 0) {
            fprintf(stderr, "bench_glsl: %s: %s\n", scenes[i], e.msg);
            return 1;
        }
        if (gl_render_timed(c, t.data, S, S, &u, 1, REPS, &best_g, gpu, err, sizeof(err)) != 0) {
            fprintf(stderr, "bench_glsl: %s: %s\n", scenes[i], err);
            return 1;
        }
        for (r = 0; r < REPS; r++) {
            double t0 = cpu_seconds(), dt;
            ta_render_scene_rows(p, 0.5, &st, 0, S, ref);
            dt = cpu_seconds() - t0;
            if (r == 0 || dt < best_c)
                best_c = dt;
        }
        for (k = 0; k < 3 * S * S; k++) {
            double d = fabs((double)gpu[4 * (k / 3) + k % 3] - ref[k]);
            dmax = d > dmax ? d : dmax;
        }
        printf("  %-11s %12.1f %12.1f %7.2fx %12.3g\n", scenes[i], 1e9 * best_g / (S * S),
               1e9 * best_c / (S * S), best_g / best_c, dmax);
        lg += log(best_g / best_c);
        ta_text_free(&t);
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    printf("  geometric mean ratio GLSL/C: %.2fx\n",
           exp(lg / (double)(sizeof(scenes) / sizeof(scenes[0]))));
    gl_close(c);
    return 0;
}
