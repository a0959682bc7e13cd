/*
 * cmd_render.c: `texanim render` (the C reference renderer) and `texanim
 * pov` (per-frame POV-Ray scenes rendered by POV-Ray), with the same
 * outputs, options and encoding: frame files, an animated GIF, a contact
 * sheet.
 */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli.h"
#include "frames.h"
#include "povsandbox.h"
#include "image.h"
#include "imgmod.h"

struct ropts {
    const char *cmd;
    int pov;
    const char *scene_arg;
    long frames;          /* 0: the scene's */
    int w, h;             /* 0: the scene's */
    long threads;         /* 0: all cores */
    int ra, rb, has_range;
    long depth;           /* 0: by extension */
    int srgb;             /* -1: default (linear above 8 bits) */
    const char *pattern, *gif, *sheet;
    double fps;
    long sheet_cols;
    int force, quiet;
    int missing;          /* --missing: only the frames not on disk */
    enum ta_emit_mode mode;
    enum ta_detail detail;
};

struct rjob {
    const struct ropts *o;
    const ta_prog *prog;
    struct ta_scene_settings st;
    int nframes;          /* frames in the animation */
    int first, count;     /* the frames produced: first .. first + count - 1 */
    int depth, srgb;
    float **keep;         /* per produced frame, when a GIF or sheet is wanted */
    char tmpdir[PATH_MAX];
    pthread_mutex_t lock;
    int next;             /* next frame to take (index into the produced frames) */
    int *todo, ntodo;     /* --missing: the frames to render (NULL: all) */
    int failed;
    char errmsg[1024];
    struct cli_progress prog_bar;
};

/* A worker thread: its job and its slot among the child processes the
 * signal handler forwards to. */
struct rworker {
    struct rjob *J;
    int slot;
};

static void usage(FILE *f, const char *cmd)
{
    fprintf(f,
            "usage: texanim %s %s[--frames N] [--size WxH] [--threads N] [--range A:B]\n"
            "       [--depth 8|16|32] [--linear|--srgb] [--gif FILE [--fps F]] [--sheet FILE]\n"
            "       [--sheet-cols N] [--detail full|footprint] %s[--force|--missing] [--quiet]\n"
            "       -o PATTERN\n",
            cmd, !strcmp(cmd, "render") ? "[SCENE] " : "SCENE ",
            !strcmp(cmd, "pov") ? "[--mode exact|native] " : "");
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void fail_job(struct rjob *J, const char *fmt, ...)
{
    va_list ap;
    pthread_mutex_lock(&J->lock);
    if (!J->failed) {
        J->failed = 1;
        va_start(ap, fmt);
        vsnprintf(J->errmsg, sizeof(J->errmsg), fmt, ap);
        va_end(ap);
    }
    pthread_mutex_unlock(&J->lock);
}

/* POV-Ray in a private directory: HOME and the working directory are the
 * directory, POVINI our INI, and the user povray.conf forbids shell-outs. */
static int pov_setup(struct rjob *J)
{
    static const char ini[] = "; texanim: POV-Ray settings for its frame renders\nDisplay=Off\n"
                              "Verbose=Off\nPause_When_Done=Off\n"
                              "Library_Path=/usr/share/povray-3.7/include\n"
                              "Library_Path=/usr/local/share/povray-3.7/include\n";
    return pov_sandbox_make(J->tmpdir, sizeof(J->tmpdir), "texanim-pov", ini, J->errmsg,
                            sizeof(J->errmsg));
}

/* POV-Ray's exit status, 128 + the signal when a signal ended it, 126 when
 * it could not be started in its directory, 127 when not found, -1 when the
 * process could not be made. */
static int run_povray(struct rjob *J, int slot, const char *scene, const char *png, const char *log)
{
    char wopt[32], hopt[32], inopt[PATH_MAX + 80], outopt[PATH_MAX + 80], home[PATH_MAX + 16],
        ini[PATH_MAX + 32];
    sigset_t set, old;
    int status;
    pid_t pid;
    /* Names relative to the private directory, POV-Ray's working
     * directory: POV-Ray splits options at spaces, which $TMPDIR may hold. */
    if (cli_fmt(wopt, sizeof(wopt), "+W%d", J->st.width) < 0 ||
        cli_fmt(hopt, sizeof(hopt), "+H%d", J->st.height) < 0 ||
        cli_fmt(inopt, sizeof(inopt), "+I%s", strrchr(scene, '/') ? strrchr(scene, '/') + 1 : scene) < 0 ||
        cli_fmt(outopt, sizeof(outopt), "+O%s", strrchr(png, '/') ? strrchr(png, '/') + 1 : png) < 0 ||
        cli_fmt(home, sizeof(home), "%s", J->tmpdir) < 0 ||
        cli_fmt(ini, sizeof(ini), "%s/povray.ini", J->tmpdir) < 0)
        return -1;
    /* The signals wait while the child is made and registered: a signal
     * then reaches either the child's default action (once it has left our
     * handler behind) or our handler, which forwards it. */
    cli_signal_set(&set);
    pthread_sigmask(SIG_BLOCK, &set, &old);
    pid = fork();
    if (pid < 0) {
        pthread_sigmask(SIG_SETMASK, &old, NULL);
        return -1;
    }
    if (pid == 0) {
        int fd;
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        signal(SIGHUP, SIG_DFL);
        pthread_sigmask(SIG_SETMASK, &old, NULL);
        fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        if (chdir(home) != 0)
            _exit(126);
        setenv("HOME", home, 1);
        setenv("POVINI", ini, 1);
        execlp("povray", "povray", inopt, outopt, wopt, hopt, "+FN16", "-D", "+WT1", "Antialias=Off",
               "File_Gamma=1.0", "Verbose=Off", (char *)NULL);
        _exit(127);
    }
    cli_child_add(slot, pid);
    pthread_sigmask(SIG_SETMASK, &old, NULL);
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) {
            cli_child_remove(slot);
            return -1;
        }
    cli_child_remove(slot);
    return WIFEXITED(status) ? WEXITSTATUS(status)
                             : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

static void log_tail(const char *log, char *out, size_t size)
{
    FILE *f = fopen(log, "r");
    char line[512], last[4][512];
    int n = 0, i;
    out[0] = 0;
    if (!f)
        return;
    while (fgets(line, sizeof(line), f)) {
        line[strcspn(line, "\n")] = 0;
        if (line[0])
            snprintf(last[n++ % 4], sizeof(last[0]), "%s", line);
    }
    fclose(f);
    for (i = n > 4 ? n - 4 : 0; i < n; i++) {
        size_t l = strlen(out);
        snprintf(out + l, size - l, "%s%s", l ? " | " : "", last[i % 4]);
    }
}

/* Renders one frame into a new linear RGB float buffer; NULL on failure
 * (the job failed) or when POV-Ray stopped for a signal (the run is
 * interrupted). */
static float *render_frame(struct rjob *J, int slot, int frame)
{
    double t = J->st.loop ? (double)frame / J->nframes
                          : (J->nframes <= 1 ? 0.0 : (double)frame / (J->nframes - 1));
    size_t np = (size_t)J->st.width * J->st.height, i;
    float *img = malloc(np * 3 * sizeof(float));
    char fstr[32];
    snprintf(fstr, sizeof(fstr), "%d", frame);
    if (!img) {
        fail_job(J, "frame %s: out of memory%s", fstr, "");
        return NULL;
    }
    if (!J->o->pov) {
        double *rgb = malloc(np * 3 * sizeof(double));
        int r = rgb ? ta_render_scene_rows(J->prog, t, &J->st, 0, J->st.height, rgb)
                    : TA_ERR_NOMEM;
        if (r < 0) {
            /* An allocation failure says what every other one says. */
            fail_job(J, "frame %s: %s", fstr,
                     r == TA_ERR_NOMEM ? "out of memory" : "rendering failed");
            free(rgb);
            free(img);
            return NULL;
        }
        for (i = 0; i < np * 3; i++)
            img[i] = (float)rgb[i];
        free(rgb);
    } else {
        struct ta_emit_params ep;
        struct ta_text text = { NULL, 0 };
        struct ta_error err;
        ta_prog *folded = NULL;
        char scene[PATH_MAX + 64], png[PATH_MAX + 64], log[PATH_MAX + 64], msg[1024], e2[256];
        float *px = NULL;
        int w, h, st;
        if (cli_fmt(scene, sizeof(scene), "%s/f%d.pov", J->tmpdir, frame) < 0 ||
            cli_fmt(png, sizeof(png), "%s/f%d.png", J->tmpdir, frame) < 0 ||
            cli_fmt(log, sizeof(log), "%s/f%d.log", J->tmpdir, frame) < 0) {
            fail_job(J, "frame %s: the private directory's path is too long%s", fstr, "");
            free(img);
            return NULL;
        }
        ta_emit_params_default(&ep);
        ep.backend = "pov";
        ep.mode = J->o->mode;
        ep.width = J->st.width;
        ep.height = J->st.height;
        if (ta_prog_fold(&folded, J->prog, t, &err) < 0 || ta_emit(folded, &ep, &text, &err) < 0) {
            fail_job(J, "frame %s: %s", fstr, err.msg);
            ta_prog_destroy(&folded);
            free(img);
            return NULL;
        }
        ta_prog_destroy(&folded);
        if (cli_write_text(scene, text.data, text.len, e2, sizeof(e2)) < 0) {
            ta_text_free(&text);
            fail_job(J, "frame %s: %s", fstr, e2);
            free(img);
            return NULL;
        }
        ta_text_free(&text);
        st = run_povray(J, slot, scene, png, log);
        if (st != 0 && !cli_interrupted) {
            /* A signal to the process group reaches POV-Ray and us at once:
             * POV-Ray may have ended ("Render cancelled by user") before our
             * handler ran, with the signal still pending here. */
            int sig = cli_signal_pending();
            if (sig && !cli_interrupted)
                cli_interrupted = sig;
        }
        if (st != 0 && cli_interrupted) {
            free(img);
            return NULL;
        }
        if (st != 0 || tai_read(png, 0, &w, &h, &px, NULL, e2, sizeof(e2)) < 0) {
            log_tail(log, msg, sizeof(msg));
            if (st == 127)
                fail_job(J, "frame %s: povray could not be run (is it installed?)%s", fstr, "");
            else
                fail_job(J, "frame %s: POV-Ray failed: %s", fstr, msg[0] ? msg : e2);
            free(px);
            free(img);
            return NULL;
        }
        if (w != J->st.width || h != J->st.height) {
            fail_job(J, "frame %s: POV-Ray wrote an image of the wrong size%s", fstr, "");
            free(px);
            free(img);
            return NULL;
        }
        memcpy(img, px, np * 3 * sizeof(float));
        free(px);
        unlink(scene);
        unlink(png);
        unlink(log);
    }
    return img;
}

static void *worker(void *arg)
{
    struct rworker *Wk = arg;
    struct rjob *J = Wk->J;
    for (;;) {
        int k, frame;
        float *img;
        char path[PATH_MAX], err[1024];
        pthread_mutex_lock(&J->lock);
        k = J->failed || cli_interrupted || J->next >= (J->todo ? J->ntodo : J->count)
                ? -1
                : J->next++;
        pthread_mutex_unlock(&J->lock);
        if (k < 0)
            break;
        if (J->todo)
            k = J->todo[k] - J->first;
        frame = J->first + k;
        img = render_frame(J, Wk->slot, frame);
        if (!img)
            break;
        if (J->o->pattern) {
            cli_pattern(J->o->pattern, frame, path, sizeof(path));
            if (frames_write_image(path, J->o->force, J->st.width, J->st.height, img, J->depth,
                                   J->srgb, err, sizeof(err)) < 0) {
                char fstr[32];
                snprintf(fstr, sizeof(fstr), "%d", frame);
                fail_job(J, "frame %s: %s", fstr, err);
                free(img);
                break;
            }
        }
        pthread_mutex_lock(&J->lock);
        if (J->keep)
            J->keep[k] = img;
        else
            free(img);
        cli_progress_step(&J->prog_bar, J->o->pattern ? path : "rendered");
        pthread_mutex_unlock(&J->lock);
    }
    return NULL;
}

static int write_sheet(struct rjob *J, char *err, size_t errsize)
{
    return frames_write_sheet(J->o->sheet, J->o->force, J->st.width, J->st.height, J->count, J->keep,
                              J->o->sheet_cols, err, errsize);
}

/* --missing: the frames of the range whose file exists and decodes at the
 * animation's size are done (kept for the GIF and sheet); the temporary
 * files that killed writers left beside them are removed; the others go
 * into J->todo, and must be new files. A file that exists but does not
 * decode is an error, since nothing is replaced. */
static int plan_missing(struct rjob *J)
{
    const struct ropts *o = J->o;
    char path[PATH_MAX], e2[PATH_MAX + 256];
    int k, removed, srgb = frames_encoded_srgb(o->pattern, J->depth, J->srgb);
    if (frames_remove_stale(o->pattern, J->first, J->count, &removed, e2, sizeof(e2)) < 0) {
        cli_error(o->cmd, "%s", e2);
        return -1;
    }
    if (removed && !o->quiet)
        fprintf(stderr, "texanim %s: removed %d stale temporary file%s\n", o->cmd, removed,
                removed == 1 ? "" : "s");
    J->todo = malloc((size_t)J->count * sizeof(*J->todo));
    if (!J->todo) {
        cli_error(o->cmd, "out of memory");
        return -1;
    }
    J->ntodo = 0;
    for (k = 0; k < J->count; k++) {
        struct stat sb;
        float *img = NULL;
        int w = J->st.width, h = J->st.height;
        cli_pattern(o->pattern, J->first + k, path, sizeof(path));
        if (stat(path, &sb) != 0 && errno == ENOENT) {
            if (cli_check_new(o->cmd, path, 0) < 0)
                return -1;
            J->todo[J->ntodo++] = J->first + k;
            continue;
        }
        if (frames_load(path, &w, &h, srgb, &img, e2, sizeof(e2)) < 0) {
            cli_error(o->cmd, "--missing: %s (the file is not replaced: remove it)", e2);
            return -1;
        }
        if (J->keep)
            J->keep[k] = img;
        else
            free(img);
    }
    if (!o->quiet && J->ntodo < J->count)
        fprintf(stderr, "texanim %s: %d of %d frames on disk, %d to render\n", o->cmd,
                J->count - J->ntodo, J->count, J->ntodo);
    return 0;
}

static int run(struct ropts *o)
{
    struct ta_scene_settings st;
    struct ta_error err;
    struct rjob J;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    pthread_t th[256];
    struct rworker wk[256];
    struct cli_outputs outs;
    char name[128], path[PATH_MAX], e2[1024], what[64];
    int nth, i, ret = CLI_FAIL, started = 0, r_create;
    memset(&J, 0, sizeof(J));
    cli_outputs_init(&outs);
    pthread_mutex_init(&J.lock, NULL);
    if (cli_load_scene(o->cmd, o->scene_arg, &s, name, sizeof(name)) < 0)
        goto done;
    ta_scene_get_settings(s, &st);
    if (o->frames)
        st.frames = (int)o->frames;
    if (o->w) {
        st.width = o->w;
        st.height = o->h;
    }
    if (ta_scene_set_settings(s, &st, &err) < 0) {
        cli_error(o->cmd, "%s", err.msg);
        goto done;
    }
    {
        struct ta_prog_params pp;
        ta_prog_params_default(&pp);
        cli_logger(&pp.log);
        pp.detail = o->detail;
        r_create = ta_prog_create(&p, s, &pp, &err);
    }
    if (r_create < 0) {
        if (err.line > 0)
            fprintf(stderr, "%s:%d:%d: %s\n", err.file, err.line, err.col, err.msg);
        else
            cli_error(o->cmd, "%s: %s", o->scene_arg, err.msg);
        goto done;
    }
    J.o = o;
    J.prog = p;
    J.st = st;
    J.nframes = st.frames;
    J.first = o->has_range ? o->ra : 0;
    J.count = o->has_range ? o->rb - o->ra + 1 : st.frames;
    if (o->has_range && o->rb >= st.frames) {
        cli_error(o->cmd, "--range %d:%d lies outside the %d frames of the animation", o->ra, o->rb,
                  st.frames);
        ret = CLI_USAGE;
        goto done;
    }
    /* Encoding. */
    J.depth = (int)o->depth;
    if (o->pattern) {
        int png = cli_ext_is(o->pattern, ".png"), exr = cli_ext_is(o->pattern, ".exr"),
            tif = cli_ext_is(o->pattern, ".tif") || cli_ext_is(o->pattern, ".tiff");
        if (!png && !exr && !tif) {
            cli_error(o->cmd, "the output pattern must end in .png, .exr, .tif or .tiff");
            ret = CLI_USAGE;
            goto done;
        }
        if (!J.depth)
            J.depth = png ? 8 : exr ? 32 : 16;
        if ((png && J.depth == 32) || (exr && J.depth == 8)) {
            cli_error(o->cmd, "--depth %d does not fit %s", J.depth, png ? "PNG" : "EXR");
            ret = CLI_USAGE;
            goto done;
        }
    }
    J.srgb = J.depth == 8 ? 1 : (o->srgb < 0 ? 0 : o->srgb);
    /* Outputs must be new unless --force. */
    for (i = 0; o->pattern && !o->missing && i < J.count; i++) {
        cli_pattern(o->pattern, J.first + i, path, sizeof(path));
        if (cli_check_new(o->cmd, path, o->force) < 0)
            goto done;
    }
    if ((o->gif && cli_check_new(o->cmd, o->gif, o->force) < 0) ||
        (o->sheet && cli_check_new(o->cmd, o->sheet, o->force) < 0))
        goto done;
    /* No output may be another of the same run (a --sheet naming one of the
     * frames would replace it), whatever the spelling of its directory. */
    for (i = 0; o->pattern && i < J.count; i++) {
        cli_pattern(o->pattern, J.first + i, path, sizeof(path));
        snprintf(what, sizeof(what), "frame %d (-o)", J.first + i);
        if (cli_outputs_add(&outs, path, what) < 0) {
            cli_error(o->cmd, "%s: %s", path, strerror(errno ? errno : ENOMEM));
            goto done;
        }
    }
    if ((o->gif && cli_outputs_add(&outs, o->gif, "--gif") < 0) ||
        (o->sheet && cli_outputs_add(&outs, o->sheet, "--sheet") < 0)) {
        cli_error(o->cmd, "%s: %s", o->gif ? o->gif : o->sheet, strerror(errno ? errno : ENOMEM));
        goto done;
    }
    if (cli_outputs_check(&outs, o->cmd) < 0) {
        ret = CLI_USAGE;
        goto done;
    }
    cli_outputs_free(&outs);
    if (o->gif || o->sheet) {
        J.keep = calloc((size_t)J.count, sizeof(*J.keep));
        if (!J.keep) {
            cli_error(o->cmd, "out of memory");
            goto done;
        }
    }
    if (o->missing && plan_missing(&J) < 0)
        goto done;
    /* From here a signal only stops the run (at the next frame, POV-Ray's
     * frames at once): the private directory is removed on every path. */
    cli_install_signals();
    if (o->pov && (!J.todo || J.ntodo) && pov_setup(&J) < 0) {
        cli_error(o->cmd, "%s", J.errmsg);
        goto done;
    }
    nth = (int)(o->threads ? o->threads : cli_ncpu());
    if (nth > (J.todo ? J.ntodo : J.count))
        nth = J.todo ? J.ntodo : J.count;
    cli_progress_start(&J.prog_bar, J.todo ? J.ntodo : J.count, o->quiet);
    for (i = 0; i < nth; i++) {
        wk[started].J = &J;
        wk[started].slot = started;
        if (pthread_create(&th[started], NULL, worker, &wk[started]) == 0)
            started++;
    }
    if (!started) {
        wk[0].J = &J;
        wk[0].slot = 0;
        worker(&wk[0]);
    }
    for (i = 0; i < started; i++)
        pthread_join(th[i], NULL);
    cli_progress_end(&J.prog_bar);
    /* An interrupt first: a frame that failed because of it (POV-Ray got
     * the signal too) is no failure of its own. */
    if (cli_interrupted) {
        cli_error(o->cmd, "interrupted after %d of %d frames (every file written is complete)",
                  J.prog_bar.done, J.todo ? J.ntodo : J.count);
        ret = cli_exit_status_signal();
        goto done;
    }
    if (J.failed) {
        cli_error(o->cmd, "%s", J.errmsg);
        goto done;
    }
    if (o->gif && frames_write_gif(o->gif, o->force, st.width, st.height, J.count,
                                   (const float *const *)J.keep, o->fps, e2, sizeof(e2)) < 0) {
        cli_error(o->cmd, "%s", e2);
        goto done;
    }
    if (o->sheet && write_sheet(&J, e2, sizeof(e2)) < 0) {
        cli_error(o->cmd, "%s", e2);
        goto done;
    }
    ret = CLI_OK;
done:
    if (J.keep) {
        for (i = 0; i < J.count; i++)
            free(J.keep[i]);
        free(J.keep);
    }
    free(J.todo);
    cli_outputs_free(&outs);
    if (J.tmpdir[0] && pov_sandbox_remove(J.tmpdir) < 0)
        cli_error(o->cmd, "could not remove the private directory %s", J.tmpdir);
    pthread_mutex_destroy(&J.lock);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    return ret;
}

static int parse(int argc, char **argv, struct ropts *o)
{
    static const struct option opts[] = {
        { "frames", required_argument, NULL, 'n' },  { "size", required_argument, NULL, 's' },
        { "threads", required_argument, NULL, 'j' }, { "range", required_argument, NULL, 'r' },
        { "depth", required_argument, NULL, 'd' },   { "linear", no_argument, NULL, 'L' },
        { "srgb", no_argument, NULL, 'S' },          { "gif", required_argument, NULL, 'g' },
        { "fps", required_argument, NULL, 'F' },     { "sheet", required_argument, NULL, 'k' },
        { "sheet-cols", required_argument, NULL, 'c' }, { "mode", required_argument, NULL, 'm' },
        { "output", required_argument, NULL, 'o' },  { "force", no_argument, NULL, 'f' },
        { "quiet", no_argument, NULL, 'q' },         { "help", no_argument, NULL, 'h' },
        { "detail", required_argument, NULL, 'D' },  { "missing", no_argument, NULL, 'M' },
        { NULL, 0, NULL, 0 },
    };
    int c;
    char tmp[PATH_MAX];
    o->srgb = -1;
    o->fps = 12;
    o->mode = TA_EMIT_EXACT;
    optind = 1;
    while ((c = getopt_long(argc, argv, "n:s:j:r:d:o:fqh", opts, NULL)) != -1) {
        switch (c) {
        case 'n':
            if (cli_int(optarg, 1, TA_MAX_FRAMES, &o->frames) < 0)
                goto bad;
            break;
        case 's':
            if (cli_size(optarg, &o->w, &o->h) < 0)
                goto bad;
            break;
        case 'j':
            if (cli_int(optarg, 1, 256, &o->threads) < 0)
                goto bad;
            break;
        case 'r':
            if (cli_range(optarg, &o->ra, &o->rb) < 0)
                goto bad;
            o->has_range = 1;
            break;
        case 'd':
            if (cli_int(optarg, 8, 32, &o->depth) < 0 ||
                (o->depth != 8 && o->depth != 16 && o->depth != 32))
                goto bad;
            break;
        case 'L': o->srgb = 0; break;
        case 'S': o->srgb = 1; break;
        case 'g': o->gif = optarg; break;
        case 'F':
            if (cli_double(optarg, 0.1, 100, &o->fps) < 0)
                goto bad;
            break;
        case 'k': o->sheet = optarg; break;
        case 'c':
            if (cli_int(optarg, 1, 64, &o->sheet_cols) < 0)
                goto bad;
            break;
        case 'm':
            if (!o->pov) {
                cli_error(o->cmd, "--mode is for texanim pov (render always uses the reference noise)");
                return -1;
            }
            if (!strcmp(optarg, "exact"))
                o->mode = TA_EMIT_EXACT;
            else if (!strcmp(optarg, "native"))
                o->mode = TA_EMIT_NATIVE;
            else
                goto bad;
            break;
        case 'D':
            if (!strcmp(optarg, "full"))
                o->detail = TA_DETAIL_FULL;
            else if (!strcmp(optarg, "footprint"))
                o->detail = TA_DETAIL_FOOTPRINT;
            else
                goto bad;
            break;
        case 'o': o->pattern = optarg; break;
        case 'f': o->force = 1; break;
        case 'M': o->missing = 1; break;
        case 'q': o->quiet = 1; break;
        case 'h': usage(stdout, o->cmd); return 1;
        default: usage(stderr, o->cmd); return -1;
        }
        continue;
    bad:
        cli_error(o->cmd, "invalid value '%s' for --%s", optarg,
                  c == 'n' ? "frames" : c == 's' ? "size (WxH)" : c == 'j' ? "threads (1..256)"
                  : c == 'r' ? "range (A:B, 0-based, A <= B)" : c == 'd' ? "depth (8, 16 or 32)"
                  : c == 'F' ? "fps (0.1..100)" : c == 'c' ? "sheet-cols (1..64)"
                  : c == 'D' ? "detail (full or footprint)" : "mode (exact or native)");
        return -1;
    }
    if (optind < argc)
        o->scene_arg = argv[optind++];
    if (optind < argc) {
        cli_error(o->cmd, "unexpected argument '%s'", argv[optind]);
        return -1;
    }
    if (!o->scene_arg) {
        if (o->pov) {
            cli_error(o->cmd, "a scene file or preset name is required");
            return -1;
        }
        o->scene_arg = "flame";
    }
    if (!o->pattern && !o->gif && !o->sheet) {
        cli_error(o->cmd, "nothing to write: give -o PATTERN, --gif FILE or --sheet FILE");
        return -1;
    }
    if (o->missing && (o->force || !o->pattern)) {
        cli_error(o->cmd, o->force ? "--missing replaces nothing: it excludes --force"
                                   : "--missing needs the frames' -o PATTERN");
        return -1;
    }
    if (o->pattern) {
        /* the last frame possible: the longest number, so every name fits */
        int r = cli_pattern(o->pattern, TA_MAX_FRAMES - 1, tmp, sizeof(tmp));
        if (r == -2) {
            cli_error(o->cmd, "-o %s: the field width of the frame number is at most %d", o->pattern,
                      CLI_PATTERN_MAX_WIDTH);
            return -1;
        }
        if (r == -3) {
            cli_error(o->cmd, "-o: the file names are too long (%zu characters in the pattern)",
                      strlen(o->pattern));
            return -1;
        }
        if (r < 0) {
            cli_error(o->cmd, "-o takes a pattern with one integer conversion, e.g. frame-%%04d.png");
            return -1;
        }
    }
    if (o->gif && !cli_ext_is(o->gif, ".gif")) {
        cli_error(o->cmd, "--gif needs a file name ending in .gif");
        return -1;
    }
    if (o->sheet && !cli_ext_is(o->sheet, ".png")) {
        cli_error(o->cmd, "--sheet needs a file name ending in .png");
        return -1;
    }
    return 0;
}

int cmd_render(int argc, char **argv)
{
    struct ropts o;
    int r;
    memset(&o, 0, sizeof(o));
    o.cmd = "render";
    if ((r = parse(argc, argv, &o)) != 0)
        return r > 0 ? CLI_OK : CLI_USAGE;
    /* the image module before any work (a missing one fails at once) */
    if ((o.pattern || o.gif || o.sheet) && tai_module_require() < 0)
        return CLI_FAIL;
    return run(&o);
}

int cmd_pov(int argc, char **argv)
{
    struct ropts o;
    int r;
    memset(&o, 0, sizeof(o));
    o.cmd = "pov";
    o.pov = 1;
    if ((r = parse(argc, argv, &o)) != 0)
        return r > 0 ? CLI_OK : CLI_USAGE;
    if (tai_module_require() < 0) /* POV-Ray's images are read back */
        return CLI_FAIL;
    return run(&o);
}
