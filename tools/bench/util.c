/*
 * util.c: the benchmark's small utilities: clocks, allocation, the load
 * average, PATH look-up, error statistics, result rows and notes, files
 * and child processes.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench.h"

double bench_wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU time of the calling thread (falls back to wall time). */
double bench_cpu_s(void)
{
    struct timespec ts;
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0)
        return bench_wall_s();
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void *bench_xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) {
        fprintf(stderr, PROG ": out of memory\n");
        exit(1);
    }
    return p;
}

/* The 1-minute load average (Linux /proc/loadavg), or -1. */
double bench_load_average(void)
{
    FILE *f = fopen("/proc/loadavg", "r");
    double v = -1;
    if (f) {
        if (fscanf(f, "%lf", &v) != 1)
            v = -1;
        fclose(f);
    }
    return v;
}

/* Whether an executable of that name is on PATH. */
int bench_on_path(const char *exe)
{
    const char *path = getenv("PATH");
    char buf[4096];
    if (!path)
        return 0;
    while (*path) {
        size_t n = strcspn(path, ":");
        if (n > 0 && n + strlen(exe) + 2 < sizeof(buf)) {
            memcpy(buf, path, n);
            buf[n] = '/';
            strcpy(buf + n + 1, exe);
            if (access(buf, X_OK) == 0)
                return 1;
        }
        path += n;
        if (*path == ':')
            path++;
    }
    return 0;
}

/* Adds the differences of n values a[] from ref[] (NaN counts as infinite). */
void bench_err_add(struct err_acc *e, const double *a, const double *ref, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        double d = fabs(a[i] - ref[i]);
        if (d != d)
            d = INFINITY;
        if (d > e->max)
            e->max = d;
        e->sumsq += d * d;
    }
    e->n += (double)n;
}

double bench_err_rms(const struct err_acc *e)
{
    return e->n > 0 ? sqrt(e->sumsq / e->n) : 0.0;
}

/* A new result row of the run (timings and ratio -1: none). */
struct row *bench_row(struct bench *ctx, const char *study, const char *method, const char *scene)
{
    struct row *r;
    if (ctx->nrows == ctx->caprows) {
        ctx->caprows = ctx->caprows ? 2 * ctx->caprows : 64;
        ctx->rows = realloc(ctx->rows, ctx->caprows * sizeof(*ctx->rows));
        if (!ctx->rows) {
            fprintf(stderr, PROG ": out of memory\n");
            exit(1);
        }
    }
    r = &ctx->rows[ctx->nrows++];
    memset(r, 0, sizeof(*r));
    snprintf(r->study, sizeof(r->study), "%s", study);
    snprintf(r->method, sizeof(r->method), "%s", method);
    snprintf(r->scene, sizeof(r->scene), "%s", scene);
    r->spf = r->nsps = r->ratio = -1.0;
    return r;
}

struct row *bench_row_timed(struct bench *ctx, const char *study, const char *method,
                            const char *scene, double spf, int w, int h, int frames)
{
    struct row *r = bench_row(ctx, study, method, scene);
    r->spf = spf;
    r->nsps = spf / ((double)w * h) * 1e9;
    r->w = w;
    r->h = h;
    r->frames = frames;
    return r;
}

/* A note printed at the end (skips, substitutions); past BENCH_MAX_NOTES
 * they are dropped. */
void bench_note(struct bench *ctx, const char *fmt, ...)
{
    va_list ap;
    if (ctx->nnotes >= BENCH_MAX_NOTES)
        return;
    va_start(ap, fmt);
    vsnprintf(ctx->notes[ctx->nnotes++], sizeof(ctx->notes[0]), fmt, ap);
    va_end(ap);
}

/* Writes len bytes of text to path; 0 or -1. */
int bench_write_file(const char *path, const char *text, size_t len)
{
    FILE *f = fopen(path, "wb");
    int bad;
    if (!f)
        return -1;
    bad = fwrite(text, 1, len, f) != len;
    if (fclose(f) != 0)
        bad = 1;
    return bad ? -1 : 0;
}

/* Runs argv[0] (from PATH) in dir with HOME = dir (and POVINI = povini when
 * set), its stdout and stderr into logp, and waits for it. Returns 0 and
 * its wait status, or -1 with a message. A child that cannot open the log
 * or enter dir exits 126, one that cannot run argv[0] 127. */
int bench_run_logged(const char *dir, const char *logp, const char *povini,
                     const char *const argv[], int *status, char *err, size_t errsize)
{
    pid_t pid = fork();
    if (pid < 0) {
        snprintf(err, errsize, "fork: %s", strerror(errno));
        return -1;
    }
    if (pid == 0) {
        int fd = open(logp, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fd < 0)
            _exit(126);
        dup2(fd, 1);
        dup2(fd, 2);
        close(fd);
        if (chdir(dir) != 0)
            _exit(126);
        setenv("HOME", dir, 1);
        if (povini)
            setenv("POVINI", povini, 1);
        /* execvp does not write to argv; its prototype predates const */
        execvp(argv[0], (char *const *)argv);
        _exit(127);
    }
    while (waitpid(pid, status, 0) < 0)
        if (errno != EINTR) {
            snprintf(err, errsize, "waitpid: %s", strerror(errno));
            return -1;
        }
    return 0;
}
