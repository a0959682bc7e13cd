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
#include "povsandbox.h"
#include "image.h"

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
    int failed;
    char errmsg[1024];
    struct cli_progress prog_bar;
};

static void usage(FILE *f, const char *cmd)
{
    fprintf(f,
            "usage: texanim %s %s[--frames N] [--size WxH] [--threads N] [--range A:B]\n"
            "       [--depth 8|16|32] [--linear|--srgb] [--gif FILE [--fps F]] [--sheet FILE]\n"
            "       [--sheet-cols N] [--detail full|footprint] %s[--force] [--quiet] -o PATTERN\n",
            cmd, !strcmp(cmd, "render") ? "[SCENE] " : "SCENE ",
            !strcmp(cmd, "pov") ? "[--mode exact|native] " : "");
}

static int ext_is(const char *path, const char *ext)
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

static void remove_tree(const char *dir)
{
    /* Only the files we create: frame scenes, images, logs and the config. */
    char path[PATH_MAX + 64];
    pid_t pid;
    if (!dir[0])
        return;
    pid = fork();
    if (pid == 0) {
        execlp("rm", "rm", "-rf", "--", dir, (char *)NULL);
        _exit(127);
    }
    if (pid > 0)
        waitpid(pid, NULL, 0);
    (void)path;
}

static int run_povray(struct rjob *J, int frame, const char *scene, const char *png, const char *log)
{
    char wopt[32], hopt[32], inopt[PATH_MAX + 80], outopt[PATH_MAX + 80], home[PATH_MAX + 16],
        ini[PATH_MAX + 32];
    int status;
    pid_t pid;
    snprintf(wopt, sizeof(wopt), "+W%d", J->st.width);
    snprintf(hopt, sizeof(hopt), "+H%d", J->st.height);
    snprintf(inopt, sizeof(inopt), "+I%s", scene);
    snprintf(outopt, sizeof(outopt), "+O%s", png);
    snprintf(home, sizeof(home), "%s", J->tmpdir);
    snprintf(ini, sizeof(ini), "%s/povray.ini", J->tmpdir);
    (void)frame;
    pid = fork();
    if (pid < 0)
        return -1;
    if (pid == 0) {
        int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0600);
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
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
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

/* Renders one frame into a new linear RGB float buffer. */
static float *render_frame(struct rjob *J, int frame)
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
        snprintf(scene, sizeof(scene), "%s/f%d.pov", J->tmpdir, frame);
        snprintf(png, sizeof(png), "%s/f%d.png", J->tmpdir, frame);
        snprintf(log, sizeof(log), "%s/f%d.log", J->tmpdir, frame);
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
        st = run_povray(J, frame, scene, png, log);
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
    struct rjob *J = arg;
    for (;;) {
        int k, frame;
        float *img;
        char path[PATH_MAX], err[512];
        pthread_mutex_lock(&J->lock);
        k = J->failed || cli_interrupted || J->next >= J->count ? -1 : J->next++;
        pthread_mutex_unlock(&J->lock);
        if (k < 0)
            break;
        frame = J->first + k;
        img = render_frame(J, frame);
        if (!img)
            break;
        if (J->o->pattern) {
            cli_pattern(J->o->pattern, frame, path, sizeof(path));
            if (tai_write(path, J->st.width, J->st.height, img, J->depth, J->srgb, err,
                          sizeof(err)) < 0) {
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
    int cols = (int)(J->o->sheet_cols > 0 ? J->o->sheet_cols : (J->count < 4 ? J->count : 4));
    int rows = (J->count + cols - 1) / cols, gap = 2, W = J->st.width, H = J->st.height;
    int SW = cols * W + (cols + 1) * gap, SH = rows * H + (rows + 1) * gap, k, j, i, c, r;
    float *sheet = calloc((size_t)SW * SH * 3, sizeof(float));
    if (!sheet) {
        snprintf(err, errsize, "%s: out of memory", J->o->sheet);
        return -1;
    }
    for (k = 0; k < J->count; k++) {
        int ox = gap + (k % cols) * (W + gap), oy = gap + (k / cols) * (H + gap);
        for (j = 0; j < H; j++)
            for (i = 0; i < W; i++)
                for (c = 0; c < 3; c++)
                    sheet[((size_t)(oy + j) * SW + ox + i) * 3 + c] =
                        J->keep[k][((size_t)j * W + i) * 3 + c];
    }
    r = tai_write(J->o->sheet, SW, SH, sheet, 8, 1, err, errsize);
    free(sheet);
    return r;
}

static int run(struct ropts *o)
{
    struct ta_scene_settings st;
    struct ta_error err;
    struct rjob J;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    pthread_t th[256];
    char name[128], path[PATH_MAX], e2[512];
    int nth, i, ret = CLI_FAIL, started = 0, r_create;
    memset(&J, 0, sizeof(J));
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
        int png = ext_is(o->pattern, ".png"), exr = ext_is(o->pattern, ".exr"),
            tif = ext_is(o->pattern, ".tif") || ext_is(o->pattern, ".tiff");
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
    for (i = 0; o->pattern && i < J.count; i++) {
        cli_pattern(o->pattern, J.first + i, path, sizeof(path));
        if (cli_check_new(o->cmd, path, o->force) < 0)
            goto done;
    }
    if ((o->gif && cli_check_new(o->cmd, o->gif, o->force) < 0) ||
        (o->sheet && cli_check_new(o->cmd, o->sheet, o->force) < 0))
        goto done;
    if (o->gif || o->sheet) {
        J.keep = calloc((size_t)J.count, sizeof(*J.keep));
        if (!J.keep) {
            cli_error(o->cmd, "out of memory");
            goto done;
        }
    }
    if (o->pov && pov_setup(&J) < 0) {
        cli_error(o->cmd, "%s", J.errmsg);
        goto done;
    }
    nth = (int)(o->threads ? o->threads : cli_ncpu());
    if (nth > J.count)
        nth = J.count;
    cli_install_signals();
    cli_progress_start(&J.prog_bar, J.count, o->quiet);
    for (i = 0; i < nth; i++)
        if (pthread_create(&th[started], NULL, worker, &J) == 0)
            started++;
    if (!started)
        worker(&J);
    for (i = 0; i < started; i++)
        pthread_join(th[i], NULL);
    cli_progress_end(&J.prog_bar);
    if (J.failed) {
        cli_error(o->cmd, "%s", J.errmsg);
        goto done;
    }
    if (cli_interrupted) {
        cli_error(o->cmd, "interrupted after %d of %d frames (every file written is complete)",
                  J.prog_bar.done, J.count);
        ret = 130;
        goto done;
    }
    if (o->gif && tai_write_gif(o->gif, st.width, st.height, J.count, (const float *const *)J.keep,
                                o->fps, e2, sizeof(e2)) < 0) {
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
    if (J.tmpdir[0])
        remove_tree(J.tmpdir);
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
        { "detail", required_argument, NULL, 'D' },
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
    if (o->pattern && cli_pattern(o->pattern, 0, tmp, sizeof(tmp)) < 0) {
        cli_error(o->cmd, "-o takes a pattern with one integer conversion, e.g. frame-%%04d.png");
        return -1;
    }
    if (o->gif && !ext_is(o->gif, ".gif")) {
        cli_error(o->cmd, "--gif needs a file name ending in .gif");
        return -1;
    }
    if (o->sheet && !ext_is(o->sheet, ".png")) {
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
    return run(&o);
}
