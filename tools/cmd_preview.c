/*
 * cmd_preview.c: `texanim preview`, the designer page in the browser.
 *
 * The HTTP layer over tools/preview/server.c: libmicrohttpd on 127.0.0.1
 * (a thread per connection), one lock around every call into the server
 * state, server-sent events from a condition variable, and inotify on the
 * scene file's directory in the main thread. Built only with the Meson
 * feature `preview` (libmicrohttpd); without it the command says so.
 */
/* realpath() is X/Open in this C library's headers */
#define _XOPEN_SOURCE 700

#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "preview.h"

#if TA_PREVIEW

#include <arpa/inet.h>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <microhttpd.h>
#include "mhd_lazy.h"
#include <netinet/in.h>
#include <poll.h>
#include <pthread.h>
#include <spawn.h>
#include <sys/inotify.h>
#include <sys/random.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <time.h>

extern char **environ;

#define MAX_QUERY 16
/* An idle event stream gets a comment this often (seconds), so that a
 * closed page is noticed and proxies keep it open. */
#define KEEPALIVE_S 15

struct glue {
    pthread_mutex_t lock;
    pthread_cond_t changed;  /* the file changed on disk, a render moved, or stopping */
    pv_server *s;            /* NULL until the port is known */
    int stopping;
    pid_t render;            /* the running texanim render, or 0 */
};

/* One request while its body arrives. */
struct conn {
    char *body;
    size_t len;
    int rejected;
};

struct events {
    struct glue *g;
    unsigned long seen, seen_render;
    int started;
};

struct query_acc {
    struct pv_query q[MAX_QUERY];
    size_t n;
};

static enum MHD_Result collect_query(void *cls, enum MHD_ValueKind kind, const char *key,
                                     const char *value)
{
    struct query_acc *a = cls;
    (void)kind;
    if (a->n < MAX_QUERY) {
        a->q[a->n].key = key;
        a->q[a->n].value = value;
        a->n++;
    }
    return MHD_YES;
}

static void fill_request(struct MHD_Connection *c, const char *url, const char *method,
                         struct query_acc *qa, struct pv_request *rq)
{
    memset(rq, 0, sizeof(*rq));
    qa->n = 0;
    MHD_get_connection_values(c, MHD_GET_ARGUMENT_KIND, collect_query, qa);
    rq->method = method;
    rq->path = url;
    rq->query = qa->q;
    rq->nquery = qa->n;
    rq->host = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_HOST);
    rq->origin = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Origin");
    rq->token = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "X-Texanim-Token");
}

/* The stream of server-sent events: blocks (in its connection's thread)
 * until the file changes, a keep-alive is due, or the server stops. */
static ssize_t events_read(void *cls, uint64_t pos, char *buf, size_t max)
{
    struct events *ev = cls;
    struct glue *g = ev->g;
    struct timespec until;
    ssize_t n = 0;
    (void)pos;
    pthread_mutex_lock(&g->lock);
    if (!ev->started) {
        ev->started = 1;
        ev->seen = pv_version(g->s);
        ev->seen_render = pv_render_version(g->s);
        n = snprintf(buf, max, "retry: 1000\nevent: hello\ndata: {\"version\":%lu}\n\n", ev->seen);
        goto done;
    }
    clock_gettime(CLOCK_REALTIME, &until);
    until.tv_sec += KEEPALIVE_S;
    while (!g->stopping && pv_version(g->s) == ev->seen &&
           pv_render_version(g->s) == ev->seen_render)
        if (pthread_cond_timedwait(&g->changed, &g->lock, &until) == ETIMEDOUT)
            break;
    if (g->stopping) {
        n = MHD_CONTENT_READER_END_OF_STREAM;
    } else if (pv_render_version(g->s) != ev->seen_render) {
        ev->seen_render = pv_render_version(g->s);
        if (pv_render_event_text(g->s, buf, max) < 0)
            n = MHD_CONTENT_READER_END_WITH_ERROR;
        else
            n = (ssize_t)strlen(buf);
    } else if (pv_version(g->s) != ev->seen) {
        ev->seen = pv_version(g->s);
        if (pv_event_text(g->s, ev->seen, buf, max) < 0)
            n = MHD_CONTENT_READER_END_WITH_ERROR;
        else
            n = (ssize_t)strlen(buf);
    } else {
        n = snprintf(buf, max, ": keep-alive\n\n");
    }
done:
    pthread_mutex_unlock(&g->lock);
    return n;
}

static void events_free(void *cls)
{
    free(cls);
}

static enum MHD_Result send_response(struct MHD_Connection *c, struct glue *g,
                                     struct pv_response *r)
{
    struct MHD_Response *resp;
    enum MHD_Result ret;
    if (r->kind == PV_EVENTS) {
        struct events *ev = calloc(1, sizeof(*ev));
        if (!ev)
            return MHD_NO;
        ev->g = g;
        resp = MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 4096, events_read, ev,
                                                 events_free);
        if (!resp) {
            free(ev);
            return MHD_NO;
        }
    } else {
        resp = MHD_create_response_from_buffer(r->len, r->body ? r->body : (void *)"",
                                               r->body ? MHD_RESPMEM_MUST_FREE
                                                       : MHD_RESPMEM_PERSISTENT);
        if (!resp) {
            pv_response_free(r);
            return MHD_NO;
        }
        r->body = NULL; /* libmicrohttpd frees it */
    }
    MHD_add_response_header(resp, MHD_HTTP_HEADER_CONTENT_TYPE, r->type);
    if (r->filename[0]) {
        char cd[128];
        snprintf(cd, sizeof(cd), "attachment; filename=\"%s\"", r->filename);
        MHD_add_response_header(resp, "Content-Disposition", cd);
    }
    MHD_add_response_header(resp, MHD_HTTP_HEADER_CACHE_CONTROL, "no-store");
    MHD_add_response_header(resp, "X-Content-Type-Options", "nosniff");
    MHD_add_response_header(resp, "Referrer-Policy", "no-referrer");
    MHD_add_response_header(resp, "X-Frame-Options", "DENY");
    MHD_add_response_header(resp, "Content-Security-Policy",
                            "default-src 'none'; script-src 'self'; style-src 'self'; "
                            "connect-src 'self'; img-src 'self' blob: data:; "
                            "frame-ancestors 'none'; base-uri 'none'; form-action 'none'");
    ret = MHD_queue_response(c, (unsigned)r->status, resp);
    MHD_destroy_response(resp);
    return ret;
}

static enum MHD_Result on_request(void *cls, struct MHD_Connection *c, const char *url,
                                  const char *method, const char *version,
                                  const char *upload_data, size_t *upload_size, void **con_cls)
{
    struct glue *g = cls;
    struct conn *cn = *con_cls;
    struct query_acc qa;
    struct pv_request rq;
    struct pv_response r;
    (void)version;
    if (!cn) {
        /* the headers: check them before any body is read */
        const char *cl = MHD_lookup_connection_value(c, MHD_HEADER_KIND,
                                                     MHD_HTTP_HEADER_CONTENT_LENGTH);
        size_t declared = 0;
        int bad;
        if (cl) {
            char *end;
            unsigned long long v;
            errno = 0;
            v = strtoull(cl, &end, 10);
            declared = errno || *end || v > (unsigned long long)PV_BODY_MAX ? (size_t)PV_BODY_MAX + 1
                                                                             : (size_t)v;
        }
        if (!(cn = calloc(1, sizeof(*cn))))
            return MHD_NO;
        *con_cls = cn;
        fill_request(c, url, method, &qa, &rq);
        memset(&r, 0, sizeof(r));
        pthread_mutex_lock(&g->lock);
        if (!g->s) {
            r.status = 503;
            r.type = "text/plain; charset=utf-8";
            bad = 1;
        } else {
            bad = pv_check(g->s, &rq, declared, &r) < 0;
        }
        pthread_mutex_unlock(&g->lock);
        if (bad) {
            cn->rejected = 1;
            return send_response(c, g, &r);
        }
        return MHD_YES;
    }
    if (cn->rejected) {
        *upload_size = 0; /* the answer is sent; the body is dropped */
        return MHD_YES;
    }
    if (*upload_size) {
        /* keep at most one byte past the limit: enough to answer 413 */
        size_t room = PV_BODY_MAX + 1 - cn->len, take = *upload_size < room ? *upload_size : room;
        if (take) {
            char *nb = realloc(cn->body, cn->len + take + 1);
            if (!nb)
                return MHD_NO;
            memcpy(nb + cn->len, upload_data, take);
            cn->body = nb;
            cn->len += take;
            cn->body[cn->len] = 0;
        }
        *upload_size = 0;
        return MHD_YES;
    }
    fill_request(c, url, method, &qa, &rq);
    rq.body = cn->body;
    rq.len = cn->len;
    pthread_mutex_lock(&g->lock);
    {
        unsigned long rv = pv_render_version(g->s);
        pv_handle(g->s, &rq, &r);
        if (pv_render_version(g->s) != rv) /* a render started */
            pthread_cond_broadcast(&g->changed);
    }
    pthread_mutex_unlock(&g->lock);
    return send_response(c, g, &r);
}

static void on_completed(void *cls, struct MHD_Connection *c, void **con_cls,
                         enum MHD_RequestTerminationCode toe)
{
    struct conn *cn = *con_cls;
    (void)cls;
    (void)c;
    (void)toe;
    if (cn) {
        free(cn->body);
        free(cn);
        *con_cls = NULL;
    }
}

/* 128 random bits from the kernel as 32 hex digits. */
static int make_token(char out[PV_TOKEN_LEN + 1])
{
    unsigned char b[PV_TOKEN_LEN / 2];
    size_t got = 0, i;
    while (got < sizeof(b)) {
        ssize_t n = getrandom(b + got, sizeof(b) - got, 0);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return -1;
        }
        got += (size_t)n;
    }
    for (i = 0; i < sizeof(b); i++)
        snprintf(out + 2 * i, 3, "%02x", b[i]);
    return 0;
}

static void open_browser(const char *url)
{
    char *const args[] = { (char *)"xdg-open", (char *)url, NULL };
    posix_spawn_file_actions_t fa;
    pid_t pid;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    if (posix_spawnp(&pid, "xdg-open", &fa, NULL, args, environ) != 0)
        fprintf(stderr, "texanim preview: could not start xdg-open; open the URL yourself\n");
    posix_spawn_file_actions_destroy(&fa);
}

/* Starts `texanim render` (this executable) for the server (the lock is
 * held): its output to `log`. */
static int spawn_render(void *ctx, char *const argv[], const char *log, char *err, size_t errsize)
{
    struct glue *g = ctx;
    posix_spawn_file_actions_t fa;
    pid_t pid;
    int rc;
    if (g->render) {
        snprintf(err, errsize, "a render is running");
        return -1;
    }
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, log, O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    rc = posix_spawn(&pid, "/proc/self/exe", &fa, NULL, argv, environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        snprintf(err, errsize, "cannot start texanim render: %s", strerror(rc));
        return -1;
    }
    g->render = pid;
    return 0;
}

/* Removes the private folder and what the server put in it (nothing else
 * can be there: it is made by mkdtemp, mode 0700). */
static void remove_workdir(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char path[PATH_MAX];
    if (d) {
        while ((e = readdir(d)) != NULL) {
            if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
                continue;
            if (cli_fmt(path, sizeof(path), "%s/%s", dir, e->d_name) == 0)
                unlink(path);
        }
        closedir(d);
    }
    rmdir(dir);
}

/* Serves the scene until SIGINT or SIGTERM. */
static int serve(const char *text, size_t len, const char *name, const char *file,
                 const char *save, long port, int no_open)
{
    char token[PV_TOKEN_LEN + 1], dir[PATH_MAX], url[128], err[PATH_MAX + 256],
        work[PATH_MAX];
    const char *tmpdir = getenv("TMPDIR");
    int ret = CLI_FAIL, ifd = -1;
    struct sockaddr_in addr;
    struct MHD_Daemon *d = NULL;
    const union MHD_DaemonInfo *info;
    struct pv_config cfg;
    struct glue g;
    pv_server *s = NULL;
    work[0] = 0;
    if (mhd_lazy_load(err, sizeof(err)) < 0) {
        cli_error("preview", "%s", err);
        return CLI_FAIL;
    }
    if (make_token(token) < 0) {
        cli_error("preview", "no random numbers for the access token: %s", strerror(errno));
        return CLI_FAIL;
    }
    memset(&g, 0, sizeof(g));
    pthread_mutex_init(&g.lock, NULL);
    pthread_cond_init(&g.changed, NULL);
    memset(&addr, 0, sizeof(addr));
    addr.sin_family = AF_INET;
    addr.sin_port = htons((unsigned short)port);
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    d = MHD_start_daemon(MHD_USE_THREAD_PER_CONNECTION | MHD_USE_INTERNAL_POLLING_THREAD |
                             MHD_USE_POLL,
                         0, NULL, NULL, on_request, &g, MHD_OPTION_SOCK_ADDR, &addr,
                         MHD_OPTION_NOTIFY_COMPLETED, on_completed, NULL,
                         MHD_OPTION_CONNECTION_LIMIT, (unsigned)64,
                         MHD_OPTION_CONNECTION_TIMEOUT, (unsigned)(4 * KEEPALIVE_S),
                         MHD_OPTION_END);
    if (!d) {
        cli_error("preview", "cannot listen on 127.0.0.1:%ld: %s", port,
                  port ? "the port is taken or not allowed" : strerror(errno));
        goto destroy_sync;
    }
    info = MHD_get_daemon_info(d, MHD_DAEMON_INFO_BIND_PORT);
    if (!info || !info->port) {
        cli_error("preview", "cannot tell which port the server listens on");
        goto stop;
    }
    /* the private folder of renders */
    if (cli_fmt(work, sizeof(work), "%s/texanim-preview.XXXXXX",
                tmpdir && *tmpdir ? tmpdir : "/tmp") < 0 ||
        !mkdtemp(work)) {
        fprintf(stderr, "texanim preview: warning: no private folder for renders (%s): render "
                        "is off\n", work[0] ? strerror(errno) : "$TMPDIR is too long");
        work[0] = 0;
    }
    memset(&cfg, 0, sizeof(cfg));
    if (work[0]) {
        cfg.workdir = work;
        cfg.spawn = spawn_render;
        cfg.spawn_ctx = &g;
    }
    cfg.token = token;
    cfg.port = info->port;
    cfg.text = text;
    cfg.len = len;
    cfg.name = name;
    cfg.file = file;
    cfg.save = save;
    pthread_mutex_lock(&g.lock);
    if (pv_create(&s, &cfg, err, sizeof(err)) < 0) {
        pthread_mutex_unlock(&g.lock);
        cli_error("preview", "%s", err);
        goto stop;
    }
    g.s = s;
    pthread_mutex_unlock(&g.lock);
    /* the scene file's directory: editors often write a new file and rename it */
    if (file) {
        char *slash;
        cli_fmt(dir, sizeof(dir), "%s", file); /* file is an absolute path that fits */
        slash = strrchr(dir, '/');
        if (slash == dir)
            slash[1] = 0;
        else if (slash)
            *slash = 0;
        ifd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
        if (ifd < 0 || inotify_add_watch(ifd, dir, IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE |
                                                       IN_DELETE | IN_MOVED_FROM | IN_ATTRIB) < 0)
            fprintf(stderr, "texanim preview: warning: changes of %s on disk will not be "
                            "noticed: %s\n", file, strerror(errno));
    }
    snprintf(url, sizeof(url), "http://127.0.0.1:%u/?token=%s", (unsigned)info->port, token);
    printf("texanim preview: %s%s\n%s\n", file ? "" : "preset ", file ? file : name, url);
    if (save)
        printf("(saves go to %s; Ctrl-C stops the server)\n", save);
    else
        printf("(read-only; Ctrl-C stops the server)\n");
    fflush(stdout);
    if (!no_open)
        open_browser(url);
    cli_install_signals();
    while (!cli_interrupted) {
        struct pollfd pf = { ifd, POLLIN, 0 };
        int n = poll(&pf, ifd >= 0 ? 1 : 0, 250), st;
        pid_t pid;
        unsigned long rv;
        pthread_mutex_lock(&g.lock);
        rv = pv_render_version(s);
        while ((pid = waitpid(-1, &st, WNOHANG)) > 0) {
            if (pid == g.render) { /* else xdg-open */
                g.render = 0;
                pv_render_finished(s, st);
            }
        }
        pv_render_poll(s);
        if (pv_render_version(s) != rv)
            pthread_cond_broadcast(&g.changed);
        pthread_mutex_unlock(&g.lock);
        if (n > 0 && (pf.revents & POLLIN)) {
            char buf[4096];
            while (read(ifd, buf, sizeof(buf)) > 0)
                ;
            pthread_mutex_lock(&g.lock);
            if (pv_file_changed(s))
                pthread_cond_broadcast(&g.changed);
            pthread_mutex_unlock(&g.lock);
        }
    }
    ret = CLI_OK;
stop:
    pthread_mutex_lock(&g.lock);
    g.stopping = 1;
    pthread_cond_broadcast(&g.changed);
    pthread_mutex_unlock(&g.lock);
    MHD_stop_daemon(d);
    if (g.render > 0) {
        kill(g.render, SIGTERM);
        waitpid(g.render, NULL, 0);
        g.render = 0;
    }
    if (work[0])
        remove_workdir(work);
destroy_sync:
    pthread_cond_destroy(&g.changed);
    pthread_mutex_destroy(&g.lock);
    if (ifd >= 0)
        close(ifd);
    pv_destroy(&s);
    return ret;
}

#endif /* TA_PREVIEW */

/* An absolute path for `in`, whose directory must exist (the file need
 * not): symbolic links resolved, so a save writes the file they name. */
static int abs_path(const char *in, char *out, size_t size)
{
    char dir[PATH_MAX], rdir[PATH_MAX];
    const char *slash = strrchr(in, '/'), *base;
    if (realpath(in, rdir)) {
        return cli_fmt(out, size, "%s", rdir);
    }
    if (slash) {
        if ((size_t)(slash - in) >= sizeof(dir))
            return -1;
        memcpy(dir, in, (size_t)(slash - in));
        dir[slash - in] = 0;
        if (!dir[0])
            strcpy(dir, "/");
        base = slash + 1;
    } else {
        strcpy(dir, ".");
        base = in;
    }
    if (!*base || !realpath(dir, rdir))
        return -1;
    return cli_fmt(out, size, "%s/%s", strcmp(rdir, "/") ? rdir : "", base);
}

static void usage(FILE *f)
{
    fprintf(f, "usage: texanim preview [SCENE|PRESET] [--port N] [--no-open] [--save FILE]\n");
}

int cmd_preview(int argc, char **argv)
{
    static const struct option opts[] = {
        { "port", required_argument, NULL, 'p' }, { "no-open", no_argument, NULL, 'n' },
        { "save", required_argument, NULL, 's' }, { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    const char *arg = "flame", *save_arg = NULL;
    char file[PATH_MAX], save[PATH_MAX], err[PATH_MAX + 256], name[128], *text = NULL;
    size_t len = 0;
    long port = 0;
    int no_open = 0, c, ret = CLI_FAIL, preset;
    optind = 1;
    while ((c = getopt_long(argc, argv, "p:h", opts, NULL)) != -1) {
        switch (c) {
        case 'p':
            if (cli_int(optarg, 0, 65535, &port) < 0) {
                cli_error("preview", "--port takes 0..65535 (0: a free port), not '%s'", optarg);
                return CLI_USAGE;
            }
            break;
        case 'n': no_open = 1; break;
        case 's': save_arg = optarg; break;
        case 'h':
            usage(stdout);
            printf("Serves the designer page on 127.0.0.1 and prints its URL (with its access "
                   "token).\nA preset opens read-only unless --save names a file.\n");
            return CLI_OK;
        default: usage(stderr); return CLI_USAGE;
        }
    }
    if (optind < argc)
        arg = argv[optind++];
    if (optind < argc) {
        cli_error("preview", "unexpected argument '%s'", argv[optind]);
        return CLI_USAGE;
    }
    /* the scene: a preset's text, or a file's */
    preset = ta_preset_text(arg) != NULL;
    file[0] = save[0] = 0;
    if (preset) {
        const char *t = ta_preset_text(arg);
        len = strlen(t);
        if (!(text = malloc(len + 1))) {
            cli_error("preview", "out of memory");
            return CLI_FAIL;
        }
        memcpy(text, t, len + 1);
        snprintf(name, sizeof(name), "%s", arg);
    } else {
        ta_scene *sc = NULL;
        if (abs_path(arg, file, sizeof(file)) < 0 || access(file, F_OK) != 0) {
            cli_error("preview", "'%s' is neither a scene file nor a preset (texanim list shows "
                      "the presets)", arg);
            return CLI_FAIL;
        }
        /* the file loads (the errors as texanim check prints them), and its name */
        if (cli_load_scene("preview", arg, &sc, name, sizeof(name)) < 0)
            return CLI_FAIL;
        ta_scene_destroy(&sc);
        if (pv_read_file(file, &text, &len, err, sizeof(err)) < 0) {
            cli_error("preview", "%s", err);
            return CLI_FAIL;
        }
        if (cli_fmt(save, sizeof(save), "%s", file) < 0) {
            cli_error("preview", "%s: path too long", file);
            goto done;
        }
    }
    if (save_arg) {
        struct stat sb;
        if (abs_path(save_arg, save, sizeof(save)) < 0) {
            cli_error("preview", "--save %s: its directory does not exist", save_arg);
            goto done;
        }
        if (stat(save, &sb) == 0 && !S_ISREG(sb.st_mode)) {
            cli_error("preview", "--save %s: not a regular file", save_arg);
            goto done;
        }
    }
#if TA_PREVIEW
    ret = serve(text, len, name, preset ? NULL : file, save[0] ? save : NULL, port, no_open);
#else
    (void)port;
    (void)no_open;
    cli_error("preview", "this texanim was built without the preview server: install "
                         "libmicrohttpd (Debian: libmicrohttpd-dev) and build with -Dpreview=enabled");
#endif
done:
    free(text);
    return ret;
}
