/*
 * cli_util.c: argument parsing, scene loading, safe file writes, progress.
 */
#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"

volatile sig_atomic_t cli_interrupted;

static void on_signal(int sig)
{
    (void)sig;
    cli_interrupted = 1;
}

void cli_install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof(sa));
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}

void cli_error(const char *cmd, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "texanim%s%s: ", cmd ? " " : "", cmd ? cmd : "");
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

int cli_int(const char *s, long lo, long hi, long *out)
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

int cli_double(const char *s, double lo, double hi, double *out)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (errno || end == s || *end || !(v >= lo && v <= hi))
        return -1;
    *out = v;
    return 0;
}

int cli_size(const char *s, int *w, int *h)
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
    if (cli_int(buf, 1, TA_MAX_IMAGE_SIZE, &a) < 0 || cli_int(x + 1, 1, TA_MAX_IMAGE_SIZE, &b) < 0)
        return -1;
    *w = (int)a;
    *h = (int)b;
    return 0;
}

int cli_range(const char *s, int *a, int *b)
{
    char buf[64], *c;
    long x, y;
    if (strlen(s) >= sizeof(buf))
        return -1;
    strcpy(buf, s);
    c = strchr(buf, ':');
    if (!c)
        return -1;
    *c = 0;
    if (cli_int(buf, 0, TA_MAX_FRAMES - 1, &x) < 0 || cli_int(c + 1, 0, TA_MAX_FRAMES - 1, &y) < 0 ||
        y < x)
        return -1;
    *a = (int)x;
    *b = (int)y;
    return 0;
}

static void log_stderr(void *priv, enum ta_log_level level, const char *msg)
{
    /* A warning repeated word for word (one per emitted part or frame of
     * the same program) is printed once. */
    static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;
    static char last[512];
    (void)priv;
    if (level != TA_LOG_WARN)
        return;
    pthread_mutex_lock(&lock);
    if (strncmp(last, msg, sizeof(last) - 1) != 0) {
        snprintf(last, sizeof(last), "%s", msg);
        fprintf(stderr, "texanim: warning: %s\n", msg);
    }
    pthread_mutex_unlock(&lock);
}

void cli_logger(struct ta_logger *log)
{
    log->fn = log_stderr;
    log->priv = NULL;
    log->max_level = TA_LOG_WARN;
}

int cli_load_scene(const char *cmd, const char *arg, ta_scene **out, char *name, size_t size)
{
    struct ta_scene_params sp;
    struct ta_error err;
    const char *base;
    size_t i, n;
    int r;
    ta_scene_params_default(&sp);
    sp.log.fn = log_stderr;
    sp.log.max_level = TA_LOG_WARN;
    memset(&err, 0, sizeof(err));
    if (ta_preset_text(arg)) {
        r = ta_scene_load_preset(out, arg, &sp, &err);
        base = arg;
    } else {
        r = ta_scene_load_file(out, arg, &sp, &err);
        base = strrchr(arg, '/') ? strrchr(arg, '/') + 1 : arg;
    }
    if (r < 0) {
        if (err.line > 0)
            fprintf(stderr, "%s:%d:%d: %s\n", err.file, err.line, err.col, err.msg);
        else if (r == TA_ERR_IO && !strchr(arg, '/') && !strchr(arg, '.'))
            cli_error(cmd, "'%s' is neither a scene file nor a preset (texanim list shows the presets)",
                      arg);
        else if (err.msg[0] && !strstr(err.msg, arg))
            cli_error(cmd, "%s: %s", arg, err.msg);
        else
            cli_error(cmd, "%s", err.msg[0] ? err.msg : ta_strerror(r));
        return -1;
    }
    /* The output base name: the stem with only [A-Za-z0-9_-]. */
    n = strcspn(base, ".");
    if (n == 0)
        n = strlen(base);
    for (i = 0; i < n && i + 1 < size; i++) {
        char c = base[i];
        name[i] = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                          c == '_' || c == '-'
                      ? c
                      : '_';
    }
    name[i] = 0;
    if (!name[0] || name[0] == '-')
        snprintf(name, size, "scene");
    return 0;
}

/* SIGINT and SIGTERM are held (in this thread) while a temporary file
 * exists, so that an interrupt cannot leave one behind: a pending signal is
 * delivered once the file is renamed or removed. */
static void hold_signals(sigset_t *old)
{
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, old);
}

static void release_signals(const sigset_t *old)
{
    pthread_sigmask(SIG_SETMASK, old, NULL);
}

int cli_write_text(const char *path, const char *text, size_t len, char *err, size_t errsize)
{
    char tmp[PATH_MAX + 32];
    sigset_t old;
    FILE *f;
    int ok, e;
    if (snprintf(tmp, sizeof(tmp), "%s.tmp%ld", path, (long)getpid()) >= (int)sizeof(tmp)) {
        snprintf(err, errsize, "%s: path too long", path);
        return -1;
    }
    hold_signals(&old);
    f = fopen(tmp, "wb");
    if (!f) {
        snprintf(err, errsize, "%s: %s", path, strerror(errno));
        release_signals(&old);
        return -1;
    }
    errno = 0;
    ok = fwrite(text, 1, len, f) == len;
    ok &= fflush(f) == 0;
    e = errno;
    if (fclose(f) != 0) {
        ok = 0;
        e = e ? e : errno;
    }
    if (!ok) {
        snprintf(err, errsize, "%s: %s", path, strerror(e ? e : EIO));
        unlink(tmp);
        release_signals(&old);
        return -1;
    }
    if (rename(tmp, path) != 0) {
        snprintf(err, errsize, "%s: %s", path, strerror(errno));
        unlink(tmp);
        release_signals(&old);
        return -1;
    }
    release_signals(&old);
    return 0;
}

int cli_check_new(const char *cmd, const char *path, int force)
{
    struct stat st;
    char dir[PATH_MAX];
    const char *slash = strrchr(path, '/');
    if (stat(path, &st) == 0) {
        if (S_ISDIR(st.st_mode)) {
            cli_error(cmd, "%s is a directory", path);
            return -1;
        }
        if (!force) {
            cli_error(cmd, "%s exists (use --force to overwrite)", path);
            return -1;
        }
        return 0;
    }
    /* The file is written as a temporary beside it and renamed: its
     * directory must exist (checked before anything is written, so that a
     * run does not fail after writing some of its files). */
    if (!slash)
        snprintf(dir, sizeof(dir), ".");
    else if (slash == path)
        snprintf(dir, sizeof(dir), "/");
    else if (snprintf(dir, sizeof(dir), "%.*s", (int)(slash - path), path) >= (int)sizeof(dir)) {
        cli_error(cmd, "%s: path too long", path);
        return -1;
    }
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        cli_error(cmd, "%s: the directory %s does not exist", path, dir);
        return -1;
    }
    if (access(dir, W_OK | X_OK) != 0) {
        cli_error(cmd, "%s: the directory %s is not writable", path, dir);
        return -1;
    }
    return 0;
}

int cli_pattern(const char *pattern, int frame, char *out, size_t size)
{
    const char *p;
    int conv = 0;
    for (p = pattern; *p; p++) {
        if (*p != '%')
            continue;
        if (p[1] == '%') {
            p++;
            continue;
        }
        p++;
        while (*p == '0' || *p == '-' || *p == '+' || *p == ' ')
            p++;
        while (*p >= '0' && *p <= '9')
            p++;
        if (*p != 'd' && *p != 'i' && *p != 'u')
            return -1;
        conv++;
    }
    if (conv != 1)
        return -1;
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
#endif
    /* The pattern was checked above: one integer conversion. */
    if (snprintf(out, size, pattern, frame) >= (int)size)
        return -1;
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
    return 0;
}

int cli_ncpu(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : (n > 256 ? 256 : (int)n);
}

double cli_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

void cli_progress_start(struct cli_progress *p, int total, int quiet)
{
    memset(p, 0, sizeof(*p));
    p->quiet = quiet;
    p->tty = isatty(2);
    p->total = total;
    p->start = p->last = cli_now();
}

void cli_progress_step(struct cli_progress *p, const char *what)
{
    double now = cli_now(), per, left;
    p->done++;
    if (p->quiet)
        return;
    per = (now - p->start) / p->done;
    left = per * (p->total - p->done);
    if (p->tty) {
        int width = 30, fill = p->total ? width * p->done / p->total : width, i;
        fputc('\r', stderr);
        fputc('[', stderr);
        for (i = 0; i < width; i++)
            fputc(i < fill ? '#' : '.', stderr);
        fprintf(stderr, "] %d/%d frames  %.3f s/frame  %.1f s left ", p->done, p->total, per, left);
    } else {
        fprintf(stderr, "frame %d/%d %s (%.3f s/frame, %.1f s left)\n", p->done, p->total,
                what ? what : "done", per, left);
    }
    p->last = now;
}

void cli_progress_end(struct cli_progress *p)
{
    if (!p->quiet && p->tty)
        fputc('\n', stderr);
}

int cli_has_word(const char *list, const char *word)
{
    size_t n = strlen(word);
    while (list && *list) {
        size_t m = strcspn(list, " ");
        if (m == n && !strncmp(list, word, n))
            return 1;
        list += m;
        list += strspn(list, " ");
    }
    return 0;
}
