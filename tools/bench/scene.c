/*
 * scene.c: presets and programs for the studies (a preset at another size,
 * YAML section surgery, program creation) and the reference renderer on
 * several threads.
 */
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"

const char *const bench_scene_names[NSCENES] = { "flame", "lens", "planet", "absorption", "apple" };

/* A copy of YAML text without the named top-level sections (a section runs
 * from its key at column 0 to the next key at column 0). */
char *bench_strip_sections(const char *text, const char *const *keys, size_t nkeys)
{
    size_t len = strlen(text), o = 0;
    char *out = bench_xmalloc(len + 1);
    const char *p = text;
    int skipping = 0;
    while (*p) {
        const char *eol = strchr(p, '\n');
        size_t n = eol ? (size_t)(eol - p) + 1 : strlen(p);
        if ((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || *p == '_') {
            size_t k, kl = strcspn(p, ":\n");
            skipping = 0;
            for (k = 0; k < nkeys; k++)
                if (kl == strlen(keys[k]) && !strncmp(p, keys[k], kl))
                    skipping = 1;
        }
        if (!skipping) {
            memcpy(out + o, p, n);
            o += n;
        }
        p += n;
    }
    out[o] = 0;
    return out;
}

int bench_load_text(ta_scene **s, const char *text, const char *name,
                    const struct ta_scene_settings *st)
{
    struct ta_error err;
    if (ta_scene_load_string(s, text, strlen(text), name, NULL, &err) < 0) {
        fprintf(stderr, PROG ": %s: %s\n", name, err.msg);
        return -1;
    }
    if (st && ta_scene_set_settings(*s, st, &err) < 0) {
        fprintf(stderr, PROG ": %s: %s\n", name, err.msg);
        ta_scene_destroy(s);
        return -1;
    }
    return 0;
}

/* Loads a preset with its size and frame count replaced. */
int bench_load_preset(ta_scene **s, const char *name, int w, int h, int frames,
                      struct ta_scene_settings *st)
{
    struct ta_error err;
    struct ta_scene_settings tmp;
    if (!st)
        st = &tmp;
    if (ta_scene_load_preset(s, name, NULL, &err) < 0) {
        fprintf(stderr, PROG ": preset %s: %s\n", name, err.msg);
        return -1;
    }
    ta_scene_get_settings(*s, st);
    st->width = w;
    st->height = h;
    st->frames = frames;
    if (ta_scene_set_settings(*s, st, &err) < 0) {
        fprintf(stderr, PROG ": preset %s: %s\n", name, err.msg);
        ta_scene_destroy(s);
        return -1;
    }
    return 0;
}

ta_prog *bench_make_prog(const ta_scene *s, enum ta_detail detail, const char *what)
{
    struct ta_prog_params pp;
    struct ta_error err;
    ta_prog *p = NULL;
    ta_prog_params_default(&pp);
    pp.detail = detail;
    if (ta_prog_create(&p, s, &pp, &err) < 0) {
        fprintf(stderr, PROG ": %s: %s\n", what, err.msg);
        return NULL;
    }
    return p;
}

/* Multi-threaded frame rendering: rows in chunks of 8, dealt out in turn.
 * Each thread's CPU time is recorded: the largest is the critical path, the
 * frame's time on otherwise idle cores. */
#define MAX_THREADS 16

struct tjob {
    const ta_prog *p;
    double t;
    const struct ta_scene_settings *st;
    double *rgb;
    int failed;
    double cpu[MAX_THREADS];
    pthread_mutex_t mu;
};

struct targ {
    struct tjob *J;
    int idx, n;
};

#define ROW_CHUNK 8

static void *tworker(void *arg)
{
    struct targ *A = arg;
    struct tjob *J = A->J;
    const int h = J->st->height;
    double c0 = bench_cpu_s();
    /* A fixed share: chunks idx, idx + n, ... (interleaved, so that sphere
     * views split evenly), so that each thread's CPU time does not depend
     * on how the system schedules the threads. */
    for (int r0 = A->idx * ROW_CHUNK; r0 < h; r0 += A->n * ROW_CHUNK) {
        int r1 = r0 + ROW_CHUNK < h ? r0 + ROW_CHUNK : h;
        if (ta_render_scene_rows(J->p, J->t, J->st, r0, r1,
                                 J->rgb + (size_t)r0 * 3 * J->st->width) < 0) {
            pthread_mutex_lock(&J->mu);
            J->failed = 1;
            pthread_mutex_unlock(&J->mu);
        }
    }
    J->cpu[A->idx] = bench_cpu_s() - c0;
    return NULL;
}

/* Renders a frame with `nthreads` threads (the caller's included); returns
 * 0 or -1, and the largest per-thread CPU time in *cpu_max (may be NULL). */
int bench_render_threads(const ta_prog *p, double t, const struct ta_scene_settings *st,
                         double *rgb, int nthreads, double *cpu_max)
{
    struct tjob J;
    struct targ args[MAX_THREADS];
    pthread_t th[MAX_THREADS];
    int started[MAX_THREADS], i;
    if (nthreads > MAX_THREADS)
        nthreads = MAX_THREADS;
    if (nthreads <= 1) {
        double c0 = bench_cpu_s();
        int r = ta_render_scene_rows(p, t, st, 0, st->height, rgb);
        if (cpu_max)
            *cpu_max = bench_cpu_s() - c0;
        return r;
    }
    memset(&J, 0, sizeof(J));
    J.p = p;
    J.t = t;
    J.st = st;
    J.rgb = rgb;
    pthread_mutex_init(&J.mu, NULL);
    for (i = 0; i < nthreads; i++) {
        args[i].J = &J;
        args[i].idx = i;
        args[i].n = nthreads;
        started[i] = 0;
    }
    for (i = 1; i < nthreads; i++)
        started[i] = pthread_create(&th[i], NULL, tworker, &args[i]) == 0;
    tworker(&args[0]);
    for (i = 1; i < nthreads; i++) {
        if (started[i])
            pthread_join(th[i], NULL);
        else
            tworker(&args[i]); /* no thread: its share in this one */
    }
    pthread_mutex_destroy(&J.mu);
    if (cpu_max) {
        *cpu_max = 0;
        for (i = 0; i < nthreads; i++)
            if (J.cpu[i] > *cpu_max)
                *cpu_max = J.cpu[i];
    }
    return J.failed ? -1 : 0;
}
