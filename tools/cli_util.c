/*
 * cli_util.c: argument parsing, scene loading, safe file writes, progress.
 */
/* renameat2() and RENAME_NOREPLACE (glibc 2.28 and later) are GNU
 * extensions; without them the no-replace rename falls back to link(). */
#define _GNU_SOURCE 1
#include <errno.h>
#include <fcntl.h>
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

/* The child processes running now (POV-Ray), 0 in free slots: the handler
 * forwards the signal to them, so that a signal sent to texanim alone stops
 * the frame being rendered instead of waiting for it. */
static volatile sig_atomic_t children[CLI_MAX_CHILDREN];

/* The signals the handler takes (cli_install_signals, cli_signal_set,
 * cli_signal_pending). */
static const int handled[] = { SIGINT, SIGTERM, SIGHUP };
#define NHANDLED (sizeof(handled) / sizeof(handled[0]))

static void on_signal(int sig)
{
    int k, e = errno;
    if (!cli_interrupted)
        cli_interrupted = sig;
    for (k = 0; k < CLI_MAX_CHILDREN; k++)
        if (children[k] > 0)
            kill((pid_t)children[k], sig);
    errno = e;
}

void cli_install_signals(void)
{
    struct sigaction sa;
    size_t k;
    memset(&sa, 0, sizeof(sa));
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    for (k = 0; k < NHANDLED; k++)
        sigaction(handled[k], &sa, NULL);
}

int cli_exit_status_signal(void)
{
    int sig = cli_interrupted;
    return sig > 0 && sig < 64 ? 128 + sig : 130;
}

void cli_signal_set(sigset_t *set)
{
    size_t k;
    sigemptyset(set);
    for (k = 0; k < NHANDLED; k++)
        sigaddset(set, handled[k]);
}

int cli_signal_pending(void)
{
    sigset_t pend;
    size_t k;
    if (sigpending(&pend) != 0)
        return 0;
    for (k = 0; k < NHANDLED; k++) {
        struct sigaction sa;
        /* a blocked signal stays pending even when it is ignored (a
         * shell's background job ignores SIGINT): that one stops nothing */
        if (sigismember(&pend, handled[k]) == 1 && sigaction(handled[k], NULL, &sa) == 0 &&
            sa.sa_handler != SIG_IGN)
            return handled[k];
    }
    return 0;
}

int cli_child_add(int slot, pid_t pid)
{
    if (slot < 0 || slot >= CLI_MAX_CHILDREN || pid <= 0)
        return -1;
    children[slot] = (sig_atomic_t)pid;
    /* A signal handled before the slot was filled was not forwarded to
     * this child: forward it now (twice does no harm). */
    if (cli_interrupted)
        kill(pid, cli_interrupted);
    return 0;
}

void cli_child_remove(int slot)
{
    if (slot >= 0 && slot < CLI_MAX_CHILDREN)
        children[slot] = 0;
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

/* SIGINT, SIGTERM and SIGHUP are held (in this thread) while a temporary file
 * exists, so that an interrupt cannot leave one behind: a pending signal is
 * delivered once the file is renamed or removed. */
static void hold_signals(sigset_t *old)
{
    sigset_t set;
    cli_signal_set(&set);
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
    if (cli_fmt(tmp, sizeof(tmp), "%s.tmp%ld", path, (long)getpid()) < 0) {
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
        cli_fmt(dir, sizeof(dir), ".");
    else if (slash == path)
        cli_fmt(dir, sizeof(dir), "/");
    else if (cli_fmt(dir, sizeof(dir), "%.*s", (int)(slash - path), path) < 0) {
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
    int conv = 0, n, width;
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
        /* The width is bounded before snprintf sees it: a huge one made
         * snprintf build gigabytes of padding (or fail with -1) before the
         * name was found too long. */
        for (width = 0; *p >= '0' && *p <= '9'; p++)
            if ((width = width * 10 + (*p - '0')) > CLI_PATTERN_MAX_WIDTH)
                return -2;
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
    n = snprintf(out, size, pattern, frame);
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
    if (n < 0 || (size_t)n >= size)
        return -3;
    return 0;
}

int cli_fmt(char *out, size_t size, const char *fmt, ...)
{
    va_list ap;
    int n;
    if (!out || !size || !fmt)
        return -1;
    va_start(ap, fmt);
    n = vsnprintf(out, size, fmt, ap);
    va_end(ap);
    if (n < 0 || (size_t)n >= size) {
        out[0] = 0;
        return -1;
    }
    return 0;
}

void cli_msg(char *err, size_t size, const char *fmt, ...)
{
    va_list ap;
    if (!err || !size || !fmt)
        return;
    va_start(ap, fmt);
    if (vsnprintf(err, size, fmt, ap) < 0)
        err[0] = 0;
    va_end(ap);
}

int cli_ext_is(const char *path, const char *ext)
{
    size_t n = strlen(path), m = strlen(ext), i;
    if (n < m)
        return 0;
    for (i = 0; i < m; i++) {
        char c = path[n - m + i];
        if (c >= 'A' && c <= 'Z')
            c = (char)(c - 'A' + 'a');
        if (c != ext[i])
            return 0;
    }
    return 1;
}

int cli_temp_name(const char *path, const char *tag, char *out, size_t size)
{
    const char *slash, *base, *dot;
    if (!path || !tag || !out || !size)
        return -1;
    slash = strrchr(path, '/');
    base = slash ? slash + 1 : path;
    dot = strrchr(base, '.');
    /* Hidden, in the same directory (the rename stays on one file system),
     * with the real extension last (the image writer picks the format by
     * it). */
    return cli_fmt(out, size, "%.*s.%s.tmp%ld%s%s", (int)(base - path), path, base, (long)getpid(),
                   tag, dot ? dot : "");
}

int cli_rename_new_from(const char *tmp, const char *path, int force, int way, char *err,
                        size_t errsize)
{
    int e, fd;
    if (!tmp || !path || !err || !errsize || way < 0 || way > 2)
        return -1;
    if (force) {
        if (rename(tmp, path) == 0)
            return 0;
        e = errno;
        goto fail;
    }
    /* Without --force the check that the file is new must hold when the
     * file appears, not only when the run started: another run may have
     * written the same name meanwhile. */
#ifdef RENAME_NOREPLACE
    if (way == 0) {
        if (renameat2(AT_FDCWD, tmp, AT_FDCWD, path, RENAME_NOREPLACE) == 0)
            return 0;
        e = errno;
        if (e != EINVAL && e != ENOSYS)
            goto fail;
    }
#endif
    /* A file system without the flag: link() never replaces either. */
    if (way <= 1) {
        if (link(tmp, path) == 0) {
            unlink(tmp);
            return 0;
        }
        e = errno;
        if (e != EPERM && e != ENOTSUP && e != EOPNOTSUPP && e != ENOSYS)
            goto fail;
    }
    /* No hard links (FAT): the name is taken with O_EXCL, then the file is
     * renamed over that empty file of our own. */
    fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd < 0) {
        e = errno;
        goto fail;
    }
    close(fd);
    if (rename(tmp, path) == 0)
        return 0;
    e = errno;
    unlink(path);
fail:
    unlink(tmp);
    if (e == EEXIST || e == ENOTEMPTY)
        snprintf(err, errsize,
                 "%s exists: it appeared while this run was working (another run writing the same "
                 "files?); use --force to overwrite",
                 path);
    else
        snprintf(err, errsize, "%s: %s", path, strerror(e));
    return -1;
}

int cli_rename_new(const char *tmp, const char *path, int force, char *err, size_t errsize)
{
    return cli_rename_new_from(tmp, path, force, 0, err, errsize);
}

int cli_resolve(const char *path, char *out, size_t size)
{
    char dir[PATH_MAX], real[PATH_MAX];
    const char *slash, *base;
    if (!path || !out || !size)
        return -1;
    slash = strrchr(path, '/');
    base = slash ? slash + 1 : path;
    if (!slash) {
        if (cli_fmt(dir, sizeof(dir), ".") < 0)
            return -1;
    } else if (slash == path) {
        if (cli_fmt(dir, sizeof(dir), "/") < 0)
            return -1;
    } else if (cli_fmt(dir, sizeof(dir), "%.*s", (int)(slash - path), path) < 0) {
        return -1;
    }
    /* The directory resolved (symbolic links, '.', '..'), the name kept:
     * the rename replaces the name itself, never what a link points to. */
    if (!realpath(dir, real))
        return -1;
    return cli_fmt(out, size, "%s/%s", strcmp(real, "/") ? real : "", base);
}

struct outname {
    char *real, *what; /* one allocation: the resolved path, then the label */
    int index;
};

static int cmp_outname(const void *a, const void *b)
{
    const struct outname *x = a, *y = b;
    int c = strcmp(x->real, y->real);
    return c ? c : (x->index > y->index) - (x->index < y->index);
}

void cli_outputs_init(struct cli_outputs *o)
{
    memset(o, 0, sizeof(*o));
}

int cli_outputs_add(struct cli_outputs *o, const char *path, const char *what)
{
    char real[PATH_MAX];
    struct outname *n;
    if (!o || !path || !what)
        return -1;
    if (cli_resolve(path, real, sizeof(real)) < 0)
        return -1;
    if (o->n == o->cap) {
        size_t cap = o->cap ? 2 * o->cap : 16;
        void *p = realloc(o->v, cap * sizeof(struct outname));
        if (!p)
            return -1;
        o->v = p;
        o->cap = cap;
    }
    n = (struct outname *)o->v + o->n;
    n->real = malloc(strlen(real) + strlen(what) + 2);
    if (!n->real)
        return -1;
    strcpy(n->real, real);
    n->what = n->real + strlen(real) + 1;
    strcpy(n->what, what);
    n->index = (int)o->n;
    o->n++;
    return 0;
}

int cli_outputs_check(struct cli_outputs *o, const char *cmd)
{
    struct outname *v;
    size_t k;
    if (!o || o->n < 2)
        return 0;
    v = o->v;
    qsort(v, o->n, sizeof(*v), cmp_outname);
    for (k = 1; k < o->n; k++)
        if (!strcmp(v[k - 1].real, v[k].real)) {
            cli_error(cmd, "%s and %s are the same file (%s): one output would replace the other",
                      v[k - 1].what, v[k].what, v[k].real);
            return -1;
        }
    return 0;
}

void cli_outputs_free(struct cli_outputs *o)
{
    size_t k;
    if (!o)
        return;
    for (k = 0; k < o->n; k++)
        free(((struct outname *)o->v)[k].real);
    free(o->v);
    memset(o, 0, sizeof(*o));
}

int cli_close_stdout(void)
{
    int failed = ferror(stdout), e = 0;
    errno = 0;
    if (fflush(stdout) != 0) {
        failed = 1;
        e = errno;
    }
    /* Like coreutils' close_stdout: a closed stdout (EBADF) is an error
     * only when something was to be written to it. */
    if (fclose(stdout) != 0 && errno != EBADF) {
        failed = 1;
        e = e ? e : errno;
    }
    if (failed) {
        if (e)
            cli_error(NULL, "write error on standard output: %s", strerror(e));
        else
            cli_error(NULL, "write error on standard output");
        return -1;
    }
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
