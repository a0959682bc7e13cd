/*
 * cmd_emit.c: `texanim emit`, the emitters' files into a directory, and
 * `texanim compare`, differences between images or frame sequences.
 */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "image.h"
#include "imgmod.h"

struct outfile {
    char path[PATH_MAX];
    struct ta_text text;
};

/* The directories a run made, as prefixes of one path (lengths, deepest
 * last), so that a failure removes exactly these (and nothing that was
 * there before). A path of PATH_MAX bytes has fewer than PATH_MAX / 2
 * names. */
struct madedirs {
    char path[PATH_MAX];
    size_t len[PATH_MAX / 2];
    int n;
};

static int mkdirs(const char *dir, struct madedirs *made)
{
    char *tmp = made->path, *p;
    made->n = 0;
    if (!dir[0]) {
        errno = ENOENT;
        return -1;
    }
    if (cli_fmt(tmp, sizeof(made->path), "%s", dir) < 0) {
        errno = ENAMETOOLONG;
        return -1;
    }
    for (p = tmp + 1;; p++) {
        int last = !*p;
        if (!last && *p != '/')
            continue;
        *p = 0;
        if (mkdir(tmp, 0777) == 0)
            made->len[made->n++] = (size_t)(p - tmp);
        else if (errno != EEXIST)
            return -1;
        if (last)
            break;
        *p = '/';
    }
    return 0;
}

/* Removes the directories the run made, deepest first; rmdir leaves any
 * that is not empty (something else was put there meanwhile). */
static void unmake_dirs(struct madedirs *made)
{
    while (made->n > 0) {
        made->path[made->len[--made->n]] = 0;
        rmdir(made->path);
    }
}

/* Whether path is a regular file (not a link) holding exactly these
 * bytes: --force then leaves it as it is, time included, so that a
 * Makefile does not remake what reads it. */
static int same_file(const char *path, const struct ta_text *t)
{
    struct stat st;
    char buf[4096];
    size_t off = 0;
    int fd, same = 0;
    if (lstat(path, &st) != 0 || !S_ISREG(st.st_mode) || (size_t)st.st_size != t->len)
        return 0;
    if ((fd = open(path, O_RDONLY)) < 0)
        return 0;
    for (;;) {
        ssize_t n = read(fd, buf, sizeof(buf));
        if (n < 0 || (n == 0 && off != t->len) || off + (size_t)n > t->len)
            break;
        if (n == 0) {
            same = 1;
            break;
        }
        if (memcmp(buf, t->data + off, (size_t)n))
            break;
        off += (size_t)n;
    }
    close(fd);
    return same;
}


#define TA_EMIT_MAX_EXPOSE 32

/* --expose SECTION.N.KEY[=NAME]: parameter KEY of effect N (from 1) of the
 * section (base, motions, shapes, color, or the kind's name) made a
 * parameter of the emitted code, named NAME (default EFFECT_KEY). */
static int expose_one(ta_scene *s, const char *arg)
{
    static const char *const sect[][2] = {
        { "base", "base" }, { "motions", "motion" }, { "shapes", "shape" }, { "color", "color" },
    };
    static const enum ta_effect_kind kinds[] = { TA_EFFECT_BASE, TA_EFFECT_MOTION,
                                                 TA_EFFECT_SHAPE, TA_EFFECT_COLOR };
    char buf[160], key[64], nm[160];
    const char *dot1 = strchr(arg, '.'), *dot2 = dot1 ? strchr(dot1 + 1, '.') : NULL;
    const char *eq = strchr(arg, '=');
    size_t k, n1;
    long idx;
    char *end;
    ta_effect *e;
    struct ta_error err;
    if (!dot1 || !dot2 || (eq && eq < dot2) || strlen(arg) >= sizeof(buf)) {
        cli_error("emit", "--expose takes SECTION.N.KEY[=NAME], e.g. base.1.gain, not '%s'", arg);
        return -1;
    }
    n1 = (size_t)(dot1 - arg);
    for (k = 0; k < (sizeof(kinds) / sizeof(kinds[0])); k++)
        if ((strlen(sect[k][0]) == n1 && !strncmp(arg, sect[k][0], n1)) ||
            (strlen(sect[k][1]) == n1 && !strncmp(arg, sect[k][1], n1)))
            break;
    if (k == (sizeof(kinds) / sizeof(kinds[0]))) {
        cli_error("emit", "--expose %s: the section is base, motions, shapes or color", arg);
        return -1;
    }
    idx = strtol(dot1 + 1, &end, 10);
    if (end != dot2 || idx < 1 || (size_t)idx > ta_scene_count(s, kinds[k])) {
        cli_error("emit", "--expose %s: the scene's %s has %zu effect(s), numbered from 1", arg,
                  sect[k][0], ta_scene_count(s, kinds[k]));
        return -1;
    }
    e = ta_scene_get(s, kinds[k], (size_t)idx - 1);
    /* a key or name cut short would expose another parameter, or under
     * another name, than the one asked for */
    if (cli_fmt(key, sizeof(key), "%.*s", (int)(eq ? (size_t)(eq - dot2 - 1) : strlen(dot2 + 1)),
                dot2 + 1) < 0 ||
        (eq ? cli_fmt(nm, sizeof(nm), "%s", eq + 1)
            : cli_fmt(nm, sizeof(nm), "%s_%s", ta_effect_info_of(e)->name, key)) < 0) {
        cli_error("emit", "--expose %s: the key or the name is too long", arg);
        return -1;
    }
    memset(&err, 0, sizeof(err));
    if (ta_effect_expose(e, key, nm, &err) < 0) {
        cli_error("emit", "--expose %s: %s", arg, err.msg);
        return -1;
    }
    return 0;
}

/* ------------------------------------------------------------------------
 * The outputs are made as jobs (a part, once or at one frame), the first
 * alone and the rest on several threads: the frames of an animation are
 * independent, and after the first they reuse what it planned (the
 * program's memo). Each job keeps its error and the warnings its program
 * logs; they are reported in job order up to the first failed job, so the
 * messages and the files are those of one job after another.
 */

struct emit_job {
    const ta_prog *p;
    const ta_scene *s;
    struct ta_emit_params ep;
    char opts[64];
    int frame;           /* -1: made once */
    struct outfile *of;
    int force;           /* --force: a file with the same bytes is kept */
    int stored;          /* 1: written to its temporary name, 2: kept as it is */
    int failed;
    char *msg;           /* the error (malloc'ed) */
    char *log;           /* messages logged meanwhile: a level digit, the text, '\n' */
    size_t nlog;
};

struct emit_pool {
    struct emit_job *jobs;
    size_t *order;       /* the jobs in the order they are started */
    size_t njobs, next;
    pthread_mutex_t lock;
};

/* The program's logger while jobs run: a job's thread keeps what its
 * program logs with the job; any other thread passes it on. */
static pthread_key_t job_key;
static pthread_once_t job_key_once = PTHREAD_ONCE_INIT;
static int job_key_ok;

static void job_key_make(void)
{
    job_key_ok = pthread_key_create(&job_key, NULL) == 0;
}

static void emit_log(void *priv, enum ta_log_level level, const char *msg)
{
    struct emit_job *j = job_key_ok ? pthread_getspecific(job_key) : NULL;
    struct ta_logger base;
    (void)priv;
    cli_logger(&base);
    if (level > base.max_level)
        return;
    if (j) {
        size_t n = strlen(msg);
        char *nl = realloc(j->log, j->nlog + n + 3);
        if (nl) {
            nl[j->nlog] = (char)('0' + (int)level);
            memcpy(nl + j->nlog + 1, msg, n);
            nl[j->nlog + n + 1] = '\n';
            nl[j->nlog + n + 2] = 0;
            j->log = nl;
            j->nlog += n + 2;
        }
        return;
    }
    base.fn(base.priv, level, msg);
}

/* The job's error: "frame N: MSG" or "frame PATH" MSG, as given. */
static void job_fail(struct emit_job *j, const char *a, const char *b)
{
    size_t n = strlen(a) + strlen(b) + 1;
    j->failed = 1;
    if ((j->msg = malloc(n))) {
        memcpy(j->msg, a, strlen(a));
        memcpy(j->msg + strlen(a), b, strlen(b) + 1);
    }
}

/* Puts the text at the output's temporary name, or finds the file already
 * holding it (--force), and frees it: an animation's texts need not all be
 * in memory at once, and the files are written while the next are made. */
static void job_store(struct emit_job *j)
{
    struct outfile *of = j->of;
    char tmp[PATH_MAX + 32];
    size_t off = 0;
    int fd, e = 0;
    if (j->force && same_file(of->path, &of->text)) {
        j->stored = 2;
        ta_text_free(&of->text);
        return;
    }
    if (cli_temp_name(of->path, "e", tmp, sizeof(tmp)) < 0) {
        job_fail(j, of->path, ": path too long");
        ta_text_free(&of->text);
        return;
    }
    fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) {
        e = errno;
    } else {
        j->stored = 1; /* removed on failure from here on */
        while (off < of->text.len && !e) {
            ssize_t n = write(fd, of->text.data + off, of->text.len - off);
            if (n < 0 && errno != EINTR)
                e = errno;
            else if (n > 0)
                off += (size_t)n;
        }
        if (close(fd) != 0 && !e)
            e = errno;
    }
    if (e) {
        char msg[160];
        snprintf(msg, sizeof(msg), ": %s", strerror(e));
        job_fail(j, of->path, msg);
    }
    ta_text_free(&of->text);
}

static void job_run(struct emit_job *j)
{
    ta_prog *folded = NULL;
    const ta_prog *use = j->p;
    struct ta_error err;
    char head[64];
    if (job_key_ok)
        pthread_setspecific(job_key, j);
    if (j->frame >= 0) {
        if (ta_prog_fold(&folded, j->p, ta_scene_frame_time(j->s, j->frame), &err) < 0) {
            snprintf(head, sizeof(head), "frame %d: ", j->frame);
            job_fail(j, head, err.msg);
            goto out;
        }
        use = folded;
    }
    if (ta_emit(use, &j->ep, &j->of->text, &err) == 0) {
        job_store(j);
    } else {
        if (j->frame >= 0) {
            char *fp = malloc(strlen(j->of->path) + 7);
            if (fp) {
                memcpy(fp, "frame ", 6);
                memcpy(fp + 6, j->of->path, strlen(j->of->path) + 1);
                job_fail(j, fp, err.msg);
                free(fp);
            } else {
                job_fail(j, "", err.msg);
            }
        } else {
            job_fail(j, "", err.msg);
        }
    }
out:
    ta_prog_destroy(&folded);
    if (job_key_ok)
        pthread_setspecific(job_key, NULL);
}

static void *pool_worker(void *arg)
{
    struct emit_pool *pl = arg;
    for (;;) {
        size_t k;
        if (cli_signal_pending()) /* held while jobs run: start no more */
            return NULL;
        pthread_mutex_lock(&pl->lock);
        k = pl->next < pl->njobs ? pl->next++ : pl->njobs;
        pthread_mutex_unlock(&pl->lock);
        if (k == pl->njobs)
            return NULL;
        job_run(&pl->jobs[pl->order ? pl->order[k] : k]);
    }
}

/* Runs the jobs (job 0 first, alone) on up to nth threads, this one
 * among them; returns the index of the first failed job, or njobs. */
static size_t jobs_run(struct emit_job *jobs, size_t njobs, int nth)
{
    struct emit_pool pl;
    pthread_t tid[16];
    int t, started = 0;
    size_t k;
    pthread_once(&job_key_once, job_key_make);
    if (njobs)
        job_run(&jobs[0]);
    pl.jobs = jobs;
    pl.njobs = njobs;
    pl.next = 1;
    /* the parts made once (an include of the unfolded program costs many
     * frames) start before the frames, so no thread is left with one at
     * the end while the others wait */
    if ((pl.order = malloc((njobs ? njobs : 1) * sizeof(*pl.order)))) {
        size_t n = 0;
        int pass;
        for (pass = 0; pass < 2; pass++)
            for (k = 0; k < njobs; k++)
                if (k == 0 ? pass == 0 : (jobs[k].frame < 0) == (pass == 0))
                    pl.order[n++] = k;
    }
    if (pthread_mutex_init(&pl.lock, NULL) != 0) {
        /* no lock, so no threads: one after another */
        for (k = 1; k < njobs; k++)
            job_run(&jobs[pl.order ? pl.order[k] : k]);
    } else {
        if (nth > 16)
            nth = 16;
        if (njobs <= 1)
            nth = 1;
        else if ((size_t)nth > njobs - 1)
            nth = (int)(njobs - 1);
        /* this thread is one of the nth */
        for (t = 0; t + 1 < nth; t++) {
            if (pthread_create(&tid[t], NULL, pool_worker, &pl) != 0)
                break;
            started++;
        }
        pool_worker(&pl);
        for (t = 0; t < started; t++)
            pthread_join(tid[t], NULL);
        pthread_mutex_destroy(&pl.lock);
    }
    free(pl.order);
    for (k = 0; k < njobs; k++)
        if (jobs[k].failed)
            break;
    return k;
}

/* The jobs' files are at their temporary names when every job is done
 * (job_store), so that a failure leaves none of them written and no
 * temporary file: these are renamed in turn (signals are held meanwhile).
 * Without --force no file is replaced, even one that appeared after the
 * check: the files of this run renamed before such a collision are removed
 * again (they are new files of this run). With --force a file that
 * already held the bytes was left as it is. */
static void remove_temps(const struct emit_job *jobs, size_t n)
{
    char tmp[PATH_MAX + 32];
    size_t k;
    for (k = 0; k < n; k++)
        if (jobs[k].stored == 1 && cli_temp_name(jobs[k].of->path, "e", tmp, sizeof(tmp)) == 0)
            unlink(tmp);
}

static int rename_all(const struct emit_job *jobs, size_t n, int force, char *err,
                      size_t errsize)
{
    char tmp[PATH_MAX + 32];
    size_t k, j;
    for (k = 0; k < n; k++) {
        if (jobs[k].stored != 1)
            continue;
        cli_temp_name(jobs[k].of->path, "e", tmp, sizeof(tmp));
        if (cli_rename_new(tmp, jobs[k].of->path, force, err, errsize) < 0) {
            /* drop the rest; without --force the ones renamed are this
             * run's own new files: remove them too */
            remove_temps(jobs + k + 1, n - k - 1);
            for (j = 0; !force && j < k; j++)
                unlink(jobs[j].of->path);
            return -1;
        }
    }
    return 0;
}

int cmd_emit(int argc, char **argv)
{
    static const struct option opts[] = {
        { "backend", required_argument, NULL, 'b' }, { "mode", required_argument, NULL, 'm' },
        { "snippet", no_argument, NULL, 'S' },      { "clock", no_argument, NULL, 'C' },
        { "prefix", required_argument, NULL, 'p' }, { "lit", no_argument, NULL, 'l' },
        { "frames", required_argument, NULL, 'n' }, { "size", required_argument, NULL, 's' },
        { "output", required_argument, NULL, 'o' }, { "force", no_argument, NULL, 'f' },
        { "help", no_argument, NULL, 'h' },         { "detail", required_argument, NULL, 'D' },
        { "native-splines", no_argument, NULL, 'N' }, { "color-map", no_argument, NULL, 'M' },
        { "glsl-version", required_argument, NULL, 'G' },
        { "expose", required_argument, NULL, 'E' }, { "threads", required_argument, NULL, 'j' },
        { NULL, 0, NULL, 0 },
    };
    enum ta_detail detail = TA_DETAIL_FULL;
    const char *backend = NULL, *dir = NULL, *prefix = NULL;
    enum ta_emit_mode mode = TA_EMIT_EXACT;
    int snippet = 0, clock = 0, lit = 0, force = 0, native_splines = 0, color_map = 0, w = 0, h = 0, c, ret = CLI_FAIL, i, made_dir = 0;
    int glsl330 = 0, nexpose = 0;
    const char *expose[TA_EMIT_MAX_EXPOSE];
    long frames = 0, threads = 0;
    struct outfile *out = NULL;
    struct emit_job *jobs = NULL;
    sigset_t sigs, oldsigs;
    int blocked = 0;
    size_t nout = 0, k, nopt;
    const char *set, *opt[5];
    struct ta_scene_settings st;
    struct ta_error err;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    char name[128], e2[1024], defprefix[32];
    static struct madedirs madedirs;
    optind = 1;
    madedirs.n = 0;
    while ((c = getopt_long(argc, argv, "b:m:p:n:s:o:fh", opts, NULL)) != -1) {
        switch (c) {
        case 'b': backend = optarg; break;
        case 'm':
            if (!strcmp(optarg, "exact"))
                mode = TA_EMIT_EXACT;
            else if (!strcmp(optarg, "native"))
                mode = TA_EMIT_NATIVE;
            else {
                cli_error("emit", "--mode takes exact or native, not '%s'", optarg);
                return CLI_USAGE;
            }
            break;
        case 'S': snippet = 1; break;
        case 'C': clock = 1; break;
        case 'N': native_splines = 1; break;
        case 'M': color_map = 1; break;
        case 'E':
            if (nexpose == TA_EMIT_MAX_EXPOSE) {
                cli_error("emit", "--expose is given more than %d times", TA_EMIT_MAX_EXPOSE);
                return CLI_USAGE;
            }
            expose[nexpose++] = optarg;
            break;
        case 'G':
            if (!strcmp(optarg, "300es"))
                glsl330 = 0;
            else if (!strcmp(optarg, "330"))
                glsl330 = 1;
            else {
                cli_error("emit", "--glsl-version takes 300es or 330, not '%s'", optarg);
                return CLI_USAGE;
            }
            break;
        case 'p': prefix = optarg; break;
        case 'l': lit = 1; break;
        case 'n':
            if (cli_int(optarg, 1, TA_MAX_FRAMES, &frames) < 0) {
                cli_error("emit", "--frames takes a whole number in 1..%d", TA_MAX_FRAMES);
                return CLI_USAGE;
            }
            break;
        case 'j':
            if (cli_int(optarg, 1, 256, &threads) < 0) {
                cli_error("emit", "--threads takes a whole number in 1..256");
                return CLI_USAGE;
            }
            break;
        case 's':
            if (cli_size(optarg, &w, &h) < 0) {
                cli_error("emit", "--size takes WxH, e.g. 256x256");
                return CLI_USAGE;
            }
            break;
        case 'D':
            if (!strcmp(optarg, "full"))
                detail = TA_DETAIL_FULL;
            else if (!strcmp(optarg, "footprint"))
                detail = TA_DETAIL_FOOTPRINT;
            else {
                cli_error("emit", "--detail takes full or footprint, not '%s'", optarg);
                return CLI_USAGE;
            }
            break;
        case 'o': dir = optarg; break;
        case 'f': force = 1; break;
        case 'h':
            printf("usage: texanim emit --backend NAME [--mode exact|native] [--snippet] "
                   "[--clock] [--prefix ID]\n       [--lit] [--frames N] [--size WxH] "
                   "[--detail full|footprint] [--native-splines] [--color-map]\n       [--glsl-version 300es|330] "
                   "[--expose SECTION.N.KEY[=NAME]]... [--threads N] [--force] SCENE -o DIR\n");
            return CLI_OK;
        default:
            fprintf(stderr, "usage: texanim emit --backend NAME [options] SCENE -o DIR\n");
            return CLI_USAGE;
        }
    }
    if (!backend || !ta_emitter_extension(backend)) {
        char list[256] = "";
        size_t j;
        for (j = 0; j < ta_emitter_count(); j++) {
            strncat(list, j ? ", " : "", sizeof(list) - strlen(list) - 1);
            strncat(list, ta_emitter_name(j), sizeof(list) - strlen(list) - 1);
        }
        cli_error("emit", "--backend takes one of: %s", list);
        return CLI_USAGE;
    }
    if (optind + 1 != argc || !dir) {
        cli_error("emit", "give one SCENE and -o DIR");
        return CLI_USAGE;
    }
    set = snippet ? "snippet" : clock ? "clock" : "default";
    /* the options given; each must apply to a part of the chosen set */
    nopt = 0;
    if (lit)
        opt[nopt++] = "lit";
    if (clock)
        opt[nopt++] = "clock";
    if (native_splines)
        opt[nopt++] = "native-splines";
    if (color_map)
        opt[nopt++] = "color-map";
    if (glsl330)
        opt[nopt++] = "glsl330";
    {
        size_t j, q, nparts = ta_emitter_part_count(backend);
        int inset = 0;
        for (j = 0; j < nparts; j++)
            inset |= cli_has_word(ta_emitter_part(backend, j)->sets, set);
        if (!inset) {
            cli_error("emit", "the %s backend has no %s outputs (--%s)", backend, set,
                      snippet ? "snippet" : "clock");
            return CLI_USAGE;
        }
        for (q = 0; q < nopt; q++) {
            int used = 0;
            for (j = 0; j < nparts; j++) {
                const struct ta_emit_part_info *pi = ta_emitter_part(backend, j);
                used |= cli_has_word(pi->sets, set) && cli_has_word(pi->options, opt[q]);
            }
            /* --clock selects the clock set; as an option it only reaches the include */
            if (!used && !(clock && !strcmp(opt[q], "clock"))) {
                cli_error("emit", "--%s is not an option of the %s backend's %s outputs", opt[q],
                          backend, set);
                return CLI_USAGE;
            }
        }
    }
    if (cli_load_scene("emit", argv[optind], &s, name, sizeof(name)) < 0)
        return CLI_FAIL;
    {
        /* The names come from the scene's or preset's own name (the file
         * name up to its first '.'), by the library's rule for every
         * backend: two scenes' outputs share no identifier, and a long name
         * is cut and hashed rather than refused. */
        const char *arg = argv[optind], *base = arg;
        char stem[PATH_MAX];
        size_t n;
        if (!ta_preset_text(arg) && strrchr(arg, '/'))
            base = strrchr(arg, '/') + 1;
        n = strcspn(base, ".");
        if (n == 0)
            n = strlen(base);
        snprintf(stem, sizeof(stem), "%.*s", (int)(n < sizeof(stem) ? n : sizeof(stem) - 1), base);
        if (ta_emit_default_basename(stem, name, sizeof(name)) < 0 ||
            (!prefix && ta_emit_default_prefix(stem, defprefix, sizeof(defprefix)) < 0)) {
            cli_error("emit", "%s: no default names for this scene name", arg);
            goto done;
        }
        if (!prefix)
            prefix = defprefix;
    }
    for (i = 0; i < nexpose; i++)
        if (expose_one(s, expose[i]) < 0)
            goto done;
    ta_scene_get_settings(s, &st);
    if (frames)
        st.frames = (int)frames;
    if (w) {
        st.width = w;
        st.height = h;
    }
    {
        struct ta_prog_params pp;
        ta_prog_params_default(&pp);
        cli_logger(&pp.log);
        pp.log.fn = emit_log; /* the jobs' warnings in job order (jobs_run) */
        pp.detail = detail;
        if (ta_scene_set_settings(s, &st, &err) < 0 || ta_prog_create(&p, s, &pp, &err) < 0) {
            cli_error("emit", "%s", err.msg);
            goto done;
        }
    }
    {
        /* one output per part of the set, or per frame of a per-frame part */
        size_t j, count = 0;
        for (j = 0; j < ta_emitter_part_count(backend); j++) {
            const struct ta_emit_part_info *pi = ta_emitter_part(backend, j);
            if (cli_has_word(pi->sets, set))
                count += pi->per_frame ? (size_t)st.frames : 1;
        }
        out = calloc(count ? count : 1, sizeof(*out));
        jobs = calloc(count ? count : 1, sizeof(*jobs));
    }
    if (!out || !jobs) {
        cli_error("emit", "out of memory");
        goto done;
    }
    {
        struct ta_emit_params ep;
        size_t j, nparts = ta_emitter_part_count(backend), njobs = 0, bad, q2;
        ta_emit_params_default(&ep);
        ep.backend = backend;
        ep.mode = mode;
        ep.prefix = prefix;
        ep.basename = name;
        ep.width = st.width;
        ep.height = st.height;
        ep.frames = st.frames;
        for (j = 0; j < nparts; j++) {
            const struct ta_emit_part_info *pi = ta_emitter_part(backend, j);
            char optbuf[64] = "";
            size_t q;
            int f0, f1;
            if (!cli_has_word(pi->sets, set))
                continue;
            for (q = 0; q < nopt; q++) {
                if (!cli_has_word(pi->options, opt[q]))
                    continue;
                strncat(optbuf, *optbuf ? "," : "", sizeof(optbuf) - strlen(optbuf) - 1);
                strncat(optbuf, opt[q], sizeof(optbuf) - strlen(optbuf) - 1);
            }
            f0 = pi->per_frame ? 0 : -1;
            f1 = pi->per_frame ? st.frames : 0;
            for (i = f0; i < f1 || (f0 < 0 && i == -1); i++) {
                struct emit_job *jb = &jobs[njobs];
                struct outfile *of = &out[njobs];
                jb->p = p;
                jb->s = s;
                jb->ep = ep;
                jb->ep.part = pi->name;
                memcpy(jb->opts, optbuf, sizeof(jb->opts));
                jb->ep.options = jb->opts;
                jb->frame = i;
                jb->of = of;
                if (i >= 0)
                    snprintf(of->path, sizeof(of->path), "%s/%s-%04d%s", dir, name, i, pi->suffix);
                else
                    snprintf(of->path, sizeof(of->path), "%s/%s%s", dir, name, pi->suffix);
                njobs++;
                if (i == -1)
                    break;
            }
        }
        nout = njobs;
        /* A path that fills its buffer was cut short when it was made. */
        for (k = 0; k < nout; k++)
            if (strlen(out[k].path) + 1 >= sizeof(out[k].path)) {
                cli_error("emit", "%s/...: the output file names are too long", dir);
                goto done;
            }
        made_dir = 1;
        if (mkdirs(dir, &madedirs) < 0) {
            cli_error("emit", "%s: %s", dir, strerror(errno));
            goto done;
        }
        for (k = 0; k < nout; k++)
            if (cli_check_new("emit", out[k].path, force) < 0)
                goto done;
        {
            struct cli_outputs outs;
            int clash = 0;
            cli_outputs_init(&outs);
            for (k = 0; k < nout && !clash; k++)
                if (cli_outputs_add(&outs, out[k].path, out[k].path) < 0) {
                    cli_error("emit", "%s: %s", out[k].path, strerror(errno ? errno : ENOMEM));
                    clash = 1;
                }
            clash = clash || cli_outputs_check(&outs, "emit") < 0;
            cli_outputs_free(&outs);
            if (clash)
                goto done;
        }
        for (k = 0; k < njobs; k++)
            jobs[k].force = force;
        /* by default a thread per 64 outputs, up to one per CPU: a frame
         * takes a fraction of a millisecond, and a thread's own heap costs
         * more than that in fresh pages (measured: 16 frames of flame are
         * no faster on 2 threads, 256 are 1.38x) */
        if (!threads) {
            threads = 1 + (long)(njobs / 64);
            if (threads > cli_ncpu())
                threads = cli_ncpu();
        }
        /* SIGINT, SIGTERM and SIGHUP wait while files are written (the
         * jobs start none once one is waiting) and come when the
         * temporary files are gone */
        cli_signal_set(&sigs);
        sigprocmask(SIG_BLOCK, &sigs, &oldsigs);
        blocked = 1;
        bad = jobs_run(jobs, njobs, (int)threads);
        /* as one job after another: the warnings up to the first failure */
        for (q2 = 0; q2 < njobs && q2 <= bad; q2++) {
            char *l = jobs[q2].log, *e;
            struct ta_logger base;
            cli_logger(&base);
            while (l && (e = strchr(l, '\n'))) {
                *e = 0;
                base.fn(base.priv, (enum ta_log_level)(l[0] - '0'), l + 1);
                l = e + 1;
            }
        }
        if (bad < njobs || cli_signal_pending()) {
            if (bad < njobs)
                cli_error("emit", "%s", jobs[bad].msg ? jobs[bad].msg : "out of memory");
            remove_temps(jobs, njobs);
            goto done;
        }
    }
    if (rename_all(jobs, nout, force, e2, sizeof(e2)) < 0) {
        cli_error("emit", "%s", e2);
        goto done;
    }
    printf("texanim emit: %zu file%s in %s\n", nout, nout == 1 ? "" : "s", dir);
    ret = CLI_OK;
done:
    if (ret != CLI_OK && made_dir)
        unmake_dirs(&madedirs); /* only those this run made, if still empty */
    if (blocked)
        sigprocmask(SIG_SETMASK, &oldsigs, NULL); /* a waiting signal comes now */
    for (k = 0; out && k < nout; k++)
        ta_text_free(&out[k].text);
    for (k = 0; jobs && k < nout; k++) {
        free(jobs[k].log);
        free(jobs[k].msg);
    }
    free(jobs);
    free(out);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    return ret;
}

/* ---- compare ----------------------------------------------------------- */

struct stats {
    double max, sum2;
    size_t n;
};

static int compare_one(const char *a, const char *b, struct stats *S, float **diff, int *dw, int *dh)
{
    float *pa = NULL, *pb = NULL;
    int wa, ha, wb, hb;
    size_t i, n;
    char err[512];
    if (tai_read(a, 0, &wa, &ha, &pa, NULL, err, sizeof(err)) < 0 ||
        tai_read(b, 0, &wb, &hb, &pb, NULL, err, sizeof(err)) < 0) {
        cli_error("compare", "%s", err);
        free(pa);
        free(pb);
        return -1;
    }
    if (wa != wb || ha != hb) {
        cli_error("compare", "%s is %dx%d but %s is %dx%d", a, wa, ha, b, wb, hb);
        free(pa);
        free(pb);
        return -1;
    }
    n = (size_t)wa * ha * 3;
    if (diff && !*diff) {
        *diff = calloc(n, sizeof(float));
        if (!*diff) {
            /* no silent compare without the asked-for difference image */
            cli_error("compare", "%s: out of memory (difference image)", a);
            free(pa);
            free(pb);
            return -1;
        }
        *dw = wa;
        *dh = ha;
    }
    for (i = 0; i < n; i++) {
        double d = fabs((double)pa[i] - (double)pb[i]);
        S->max = d > S->max ? d : S->max;
        S->sum2 += d * d;
        if (diff && *diff && *dw == wa && *dh == ha && d > (double)(*diff)[i])
            (*diff)[i] = (float)d;
    }
    S->n += n;
    free(pa);
    free(pb);
    return 0;
}

int cmd_compare(int argc, char **argv)
{
    static const struct option opts[] = {
        { "diff", required_argument, NULL, 'd' },      { "scale", required_argument, NULL, 'x' },
        { "tolerance", required_argument, NULL, 't' }, { "frames", required_argument, NULL, 'n' },
        { "force", no_argument, NULL, 'f' },           { "help", no_argument, NULL, 'h' },
        { NULL, 0, NULL, 0 },
    };
    const char *diffpath = NULL;
    double scale = 16, tol = -1, rms, psnr;
    long frames = 0;
    int force = 0, c, seq, dw = 0, dh = 0;
    struct stats S = { 0, 0, 0 };
    float *diff = NULL;
    char pa[PATH_MAX], pb[PATH_MAX], err[512];
    optind = 1;
    while ((c = getopt_long(argc, argv, "d:t:n:fh", opts, NULL)) != -1) {
        switch (c) {
        case 'd': diffpath = optarg; break;
        case 'x':
            if (cli_double(optarg, 1e-6, 1e6, &scale) < 0) {
                cli_error("compare", "--scale takes a positive number");
                return CLI_USAGE;
            }
            break;
        case 't':
            if (cli_double(optarg, 0, 1e9, &tol) < 0) {
                cli_error("compare", "--tolerance takes a number >= 0");
                return CLI_USAGE;
            }
            break;
        case 'n':
            if (cli_int(optarg, 1, TA_MAX_FRAMES, &frames) < 0) {
                cli_error("compare", "--frames takes a whole number");
                return CLI_USAGE;
            }
            break;
        case 'f': force = 1; break;
        case 'h':
            printf("usage: texanim compare [--diff FILE [--scale S]] [--tolerance T] [--frames N] A B\n");
            return CLI_OK;
        default:
            fprintf(stderr, "usage: texanim compare [options] A B\n");
            return CLI_USAGE;
        }
    }
    if (optind + 2 != argc) {
        cli_error("compare", "give two images, or two frame patterns such as a-%%04d.png");
        return CLI_USAGE;
    }
    if (diffpath && cli_check_new("compare", diffpath, force) < 0)
        return CLI_FAIL;
    if (tai_module_require() < 0) /* before any work */
        return CLI_FAIL;
    seq = cli_pattern(argv[optind], 0, pa, sizeof(pa)) == 0;
    if (seq != (cli_pattern(argv[optind + 1], 0, pb, sizeof(pb)) == 0)) {
        cli_error("compare", "compare two images or two frame patterns, not one of each");
        return CLI_USAGE;
    }
    if (!seq) {
        if (compare_one(argv[optind], argv[optind + 1], &S, diffpath ? &diff : NULL, &dw, &dh) < 0)
            return CLI_FAIL;
    } else {
        int i;
        for (i = 0; frames ? i < frames : 1; i++) {
            cli_pattern(argv[optind], i, pa, sizeof(pa));
            cli_pattern(argv[optind + 1], i, pb, sizeof(pb));
            if (!frames && access(pa, F_OK) != 0)
                break;
            if (compare_one(pa, pb, &S, diffpath ? &diff : NULL, &dw, &dh) < 0) {
                free(diff);
                return CLI_FAIL;
            }
        }
        if (!i) {
            cli_error("compare", "no frames: %s does not exist", pa);
            return CLI_FAIL;
        }
        printf("frames: %d\n", i);
    }
    rms = S.n ? sqrt(S.sum2 / (double)S.n) : 0;
    psnr = rms > 0 ? 20 * log10(1.0 / rms) : (double)INFINITY;
    if (isinf(psnr))
        printf("max: %.9g\nrms: %.9g\npsnr: inf (identical)\n", S.max, rms);
    else
        printf("max: %.9g\nrms: %.9g\npsnr: %.3f dB\n", S.max, rms, psnr);
    if (diffpath && diff) {
        size_t i, n = (size_t)dw * dh * 3;
        sigset_t set, old;
        char tmp[PATH_MAX + 64];
        int r;
        for (i = 0; i < n; i++)
            diff[i] = (float)((double)diff[i] * scale > 1 ? 1 : (double)diff[i] * scale);
        cli_signal_set(&set);
        /* no temporary file left by an interrupt; no file replaced without
         * --force, even one made since the check */
        sigprocmask(SIG_BLOCK, &set, &old);
        if (cli_temp_name(diffpath, "d", tmp, sizeof(tmp)) < 0) {
            cli_msg(err, sizeof(err), "%s: path too long", diffpath);
            r = -1;
        } else if ((r = tai_write(tmp, dw, dh, diff, 8, 0, err, sizeof(err))) < 0) {
            /* the writer's message names the temporary file */
            char e2[sizeof(err)];
            size_t tn = strlen(tmp);
            cli_msg(e2, sizeof(e2), "%s%s", diffpath,
                    !strncmp(err, tmp, tn) ? err + tn : ": cannot write");
            cli_msg(err, sizeof(err), "%s", e2);
            unlink(tmp);
        } else {
            r = cli_rename_new(tmp, diffpath, force, err, sizeof(err));
        }
        sigprocmask(SIG_SETMASK, &old, NULL);
        if (r < 0) {
            cli_error("compare", "%s", err);
            free(diff);
            return CLI_FAIL;
        }
    }
    free(diff);
    if (tol >= 0 && S.max > tol) {
        cli_error("compare", "max difference %.9g exceeds the tolerance %.9g", S.max, tol);
        return CLI_FAIL;
    }
    return CLI_OK;
}
