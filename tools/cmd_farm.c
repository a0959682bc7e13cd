/*
 * cmd_farm.c: `texanim farm slurm`: writes a ready Slurm job that renders an
 * animation as a job array (one chunk of frames per task, `texanim render`
 * or `texanim pov --range ... --missing`) and a dependent job that
 * assembles the GIF and the contact sheet and checks every frame.
 *
 * Every string that reaches a script and did not come from this program
 * (the directory, the binary's path, sbatch options) is single-quoted for
 * the shell; the #SBATCH lines, which sbatch reads itself, hold only
 * numbers and names made of [A-Za-z0-9_-].
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"

static const char *const cmd = "farm";

/* Per-frame cost used for the default chunk, in seconds of CPU time per
 * pixel (the flame preset on the x86-64 development machine, one thread:
 * 1.8 us for the C reference at 256x256, 55 us for POV-Ray exact mode at
 * 128x128 and 6.5 us for native mode at 384x384, POV-Ray's start-up
 * included): a chunk is about a minute of this. */
#define FARM_COST_C 1.5e-6
#define FARM_COST_POV_EXACT 50e-6
#define FARM_COST_POV_NATIVE 5e-6
#define FARM_CHUNK_SECONDS 60.0

/* A growing text; failure is sticky and checked once at the end. */
struct sbuf {
    char *p;
    size_t n, cap;
    int failed;
};

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void sb_printf(struct sbuf *b, const char *fmt, ...)
{
    va_list ap;
    int k;
    if (b->failed)
        return;
    for (;;) {
        size_t room = b->cap - b->n;
        va_start(ap, fmt);
        k = vsnprintf(b->p ? b->p + b->n : NULL, room, fmt, ap);
        va_end(ap);
        if (k < 0) {
            b->failed = 1;
            return;
        }
        if ((size_t)k < room) {
            b->n += (size_t)k;
            return;
        }
        {
            size_t cap = b->cap * 2 + (size_t)k + 256;
            char *q = realloc(b->p, cap);
            if (!q) {
                b->failed = 1;
                return;
            }
            b->p = q;
            b->cap = cap;
        }
    }
}

/* s in single quotes, each ' as '\'': the shell takes every other byte,
 * newlines, $(...) and backticks included, literally. */
static void sb_quote(struct sbuf *b, const char *s)
{
    sb_printf(b, "'");
    for (; *s; s++) {
        if (*s == '\'')
            sb_printf(b, "'\\''");
        else
            sb_printf(b, "%c", *s);
    }
    sb_printf(b, "'");
}

static int write_script(const char *dir, const char *file, struct sbuf *b, int exec)
{
    char path[PATH_MAX], err[PATH_MAX + 256];
    if (b->failed) {
        cli_error(cmd, "out of memory");
        return -1;
    }
    snprintf(path, sizeof(path), "%s/%s", dir, file);
    if (cli_write_text(path, b->p, b->n, err, sizeof(err)) < 0) {
        cli_error(cmd, "%s", err);
        return -1;
    }
    if (chmod(path, exec ? 0755 : 0644) != 0) {
        cli_error(cmd, "%s: %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

static int make_dir(const char *path)
{
    struct stat st;
    if (mkdir(path, 0777) == 0 || (errno == EEXIST && stat(path, &st) == 0 && S_ISDIR(st.st_mode)))
        return 0;
    cli_error(cmd, "%s: %s", path, errno == EEXIST ? "exists and is not a directory"
                                                    : strerror(errno));
    return -1;
}

/* The texanim binary that runs now, by absolute path (the tasks run it,
 * whatever their PATH). */
static int self_path(char *out, size_t size)
{
    ssize_t n = readlink("/proc/self/exe", out, size - 1);
    if (n <= 0 || (size_t)n >= size - 1)
        return -1;
    out[n] = 0;
    return 0;
}

static void usage(FILE *f)
{
    fprintf(f, "usage: texanim farm slurm SCENE [--frames N] [--size WxH] [--chunk K]\n"
               "       [--renderer c|pov] [--mode exact|native] [--fps F] [--no-gif] [--no-sheet]\n"
               "       [--sbatch ARG]... [--force] -o DIR\n"
               "Writes into DIR a Slurm job: DIR/submit.sh submits a job array rendering K\n"
               "frames per task into DIR/frames/ and a job that assembles the GIF and sheet.\n");
}

int cmd_farm(int argc, char **argv)
{
    static const struct option opts[] = {
        { "frames", required_argument, NULL, 'n' },   { "size", required_argument, NULL, 's' },
        { "chunk", required_argument, NULL, 'k' },    { "renderer", required_argument, NULL, 'R' },
        { "mode", required_argument, NULL, 'm' },     { "fps", required_argument, NULL, 'F' },
        { "sbatch", required_argument, NULL, 'B' },   { "output", required_argument, NULL, 'o' },
        { "force", no_argument, NULL, 'f' },          { "help", no_argument, NULL, 'h' },
        { "no-gif", no_argument, NULL, 'G' },         { "no-sheet", no_argument, NULL, 'K' },
        { NULL, 0, NULL, 0 },
    };
    const char *dir = NULL, *scene_arg = NULL, **sb_args = NULL, *mode = "exact";
    long frames = 0, chunk = 0;
    int w = 0, h = 0, pov = 0, force = 0, c, i, nsb = 0, ret = CLI_FAIL, ntasks, preset;
    int gif = 1, sheet = 1;
    double fps = 12, cost;
    char name[128], adir[PATH_MAX], self[PATH_MAX], path[PATH_MAX + 64], err[PATH_MAX + 256];
    struct sbuf rs = { NULL, 0, 0, 0 }, as = { NULL, 0, 0, 0 }, ss = { NULL, 0, 0, 0 };
    struct ta_scene_settings st;
    struct ta_error terr;
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct stat sb;

    if (argc >= 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        usage(stdout);
        return CLI_OK;
    }
    if (argc < 2 || strcmp(argv[1], "slurm")) {
        cli_error(cmd, "give the farm manager: texanim farm slurm SCENE ... -o DIR (the only one "
                       "so far; texanim(1) maps the job to others)");
        return CLI_USAGE;
    }
    argc--;
    argv++;
    sb_args = calloc((size_t)argc, sizeof(*sb_args));
    if (!sb_args) {
        cli_error(cmd, "out of memory");
        return CLI_FAIL;
    }
    optind = 1;
    while ((c = getopt_long(argc, argv, "n:s:o:fh", opts, NULL)) != -1) {
        switch (c) {
        case 'n':
            if (cli_int(optarg, 1, TA_MAX_FRAMES, &frames) < 0)
                goto badval;
            break;
        case 's':
            if (cli_size(optarg, &w, &h) < 0)
                goto badval;
            break;
        case 'k':
            if (cli_int(optarg, 1, TA_MAX_FRAMES, &chunk) < 0)
                goto badval;
            break;
        case 'R':
            if (strcmp(optarg, "c") && strcmp(optarg, "pov"))
                goto badval;
            pov = !strcmp(optarg, "pov");
            break;
        case 'm':
            if (strcmp(optarg, "exact") && strcmp(optarg, "native"))
                goto badval;
            mode = !strcmp(optarg, "exact") ? "exact" : "native";
            break;
        case 'F':
            if (cli_double(optarg, 0.1, 100, &fps) < 0)
                goto badval;
            break;
        case 'B': sb_args[nsb++] = optarg; break;
        case 'o': dir = optarg; break;
        case 'f': force = 1; break;
        case 'G': gif = 0; break;
        case 'K': sheet = 0; break;
        case 'h': usage(stdout); ret = CLI_OK; goto done;
        default: usage(stderr); ret = CLI_USAGE; goto done;
        }
        continue;
    badval:
        cli_error(cmd, "invalid value '%s' for --%s", optarg,
                  c == 'n' ? "frames" : c == 's' ? "size (WxH)" : c == 'k' ? "chunk (frames per task)"
                  : c == 'R' ? "renderer (c or pov)" : c == 'm' ? "mode (exact or native)"
                  : "fps (0.1..100)");
        ret = CLI_USAGE;
        goto done;
    }
    if (optind < argc)
        scene_arg = argv[optind++];
    if (optind < argc || !scene_arg || !dir) {
        if (optind < argc)
            cli_error(cmd, "unexpected argument '%s'", argv[optind]);
        else
            cli_error(cmd, "give a scene file or preset and -o DIR");
        ret = CLI_USAGE;
        goto done;
    }
    if (!pov && strcmp(mode, "exact")) {
        cli_error(cmd, "--mode is for --renderer pov");
        ret = CLI_USAGE;
        goto done;
    }
    /* The scene is checked here, once, rather than by every task. */
    if (cli_load_scene(cmd, scene_arg, &s, name, sizeof(name)) < 0)
        goto done;
    preset = ta_preset_text(scene_arg) != NULL;
    ta_scene_get_settings(s, &st);
    if (frames)
        st.frames = (int)frames;
    if (w) {
        st.width = w;
        st.height = h;
    }
    if (ta_scene_set_settings(s, &st, &terr) < 0) {
        cli_error(cmd, "%s", terr.msg);
        goto done;
    }
    if (ta_prog_create(&p, s, NULL, &terr) < 0) {
        if (terr.line > 0)
            fprintf(stderr, "%s:%d:%d: %s\n", terr.file, terr.line, terr.col, terr.msg);
        else
            cli_error(cmd, "%s: %s", scene_arg, terr.msg);
        goto done;
    }
    if (!chunk) {
        cost = (double)st.width * st.height *
               (!pov ? FARM_COST_C : !strcmp(mode, "exact") ? FARM_COST_POV_EXACT
                                                           : FARM_COST_POV_NATIVE);
        chunk = (long)(FARM_CHUNK_SECONDS / cost + 0.5);
        if (chunk < 1)
            chunk = 1;
    }
    if (chunk > st.frames)
        chunk = st.frames;
    ntasks = (int)((st.frames + chunk - 1) / chunk);
    if (ntasks > 1001)
        fprintf(stderr, "texanim farm: warning: %d tasks; Slurm's default MaxArraySize allows "
                        "1001 (a larger --chunk makes fewer)\n", ntasks);

    /* The directory: new, or (--force) one whose job files are rewritten;
     * frames already in DIR/frames are kept and reused by --missing. */
    if (stat(dir, &sb) == 0 && !force) {
        cli_error(cmd, "%s exists (use --force to rewrite its job files; its frames are kept)", dir);
        goto done;
    }
    if (make_dir(dir) < 0)
        goto done;
    if (!realpath(dir, adir)) {
        cli_error(cmd, "%s: %s", dir, strerror(errno));
        goto done;
    }
    if (self_path(self, sizeof(self)) < 0) {
        cli_error(cmd, "cannot find the path of the texanim binary (/proc/self/exe)");
        goto done;
    }
    snprintf(path, sizeof(path), "%s/frames", adir);
    if (make_dir(path) < 0)
        goto done;
    snprintf(path, sizeof(path), "%s/logs", adir);
    if (make_dir(path) < 0)
        goto done;
    if (!preset) {
        /* A copy of the scene as it is now, so that editing the original
         * while the job waits changes nothing. */
        size_t len = 0;
        char *text = NULL;
        FILE *f = fopen(scene_arg, "rb");
        if (f) {
            size_t cap = 0, k;
            for (;;) {
                if (len == cap) {
                    char *q = realloc(text, cap = cap * 2 + 65536);
                    if (!q)
                        break;
                    text = q;
                }
                k = fread(text + len, 1, cap - len, f);
                if (!k)
                    break;
                len += k;
            }
            if (ferror(f) || !feof(f)) {
                free(text);
                text = NULL;
            }
            fclose(f);
        }
        if (!text) {
            cli_error(cmd, "%s: cannot read the scene file", scene_arg);
            goto done;
        }
        snprintf(path, sizeof(path), "%s/scene.yaml", adir);
        i = cli_write_text(path, text, len, err, sizeof(err));
        free(text);
        if (i < 0) {
            cli_error(cmd, "%s", err);
            goto done;
        }
    }

    /* render.sbatch: one task, its chunk. */
    sb_printf(&rs, "#!/bin/sh\n"
                   "# texanim farm slurm: one task of the job array renders its chunk of %ld\n"
                   "# frames into frames/, skipping the frames already there (--missing).\n"
                   "# Submit it with submit.sh (which also submits the assembly).\n"
                   "#SBATCH --array=0-%d\n#SBATCH --job-name=texanim-%s\n"
                   "#SBATCH --output=logs/render-%%A_%%a.log\n"
                   "set -eu\n",
              chunk, ntasks - 1, name);
    sb_printf(&rs, "texanim=");
    sb_quote(&rs, self);
    sb_printf(&rs, "\ndir=");
    sb_quote(&rs, adir);
    sb_printf(&rs, "\nframes=%d\nchunk=%ld\n", st.frames, chunk);
    sb_printf(&rs, "case ${SLURM_ARRAY_TASK_ID:-} in\n"
                   "''|*[!0-9]*) echo 'render.sbatch: no array index (submit it with sbatch)' >&2; "
                   "exit 2 ;;\nesac\n"
                   "# The CPUs Slurm gave the task (--cpus-per-task), one when it says nothing.\n"
                   "case ${SLURM_CPUS_PER_TASK:-} in\n"
                   "''|0|*[!0-9]*) threads=1 ;;\n"
                   "*) threads=$SLURM_CPUS_PER_TASK; [ \"$threads\" -le 256 ] || threads=256 ;;\n"
                   "esac\n"
                   "first=$((SLURM_ARRAY_TASK_ID * chunk))\n"
                   "last=$((first + chunk - 1))\n"
                   "[ \"$last\" -lt \"$frames\" ] || last=$((frames - 1))\n"
                   "[ \"$first\" -le \"$last\" ] || exit 0\n"
                   "cd \"$dir\"\n"
                   "# POV-Ray's private directories go under the job, where the next attempt\n"
                   "# of this index removes what a killed one left.\n"
                   "TMPDIR=\"$dir/tmp/$SLURM_ARRAY_TASK_ID\"\nexport TMPDIR\n"
                   "rm -rf -- \"$TMPDIR\"\nmkdir -p -- \"$TMPDIR\"\n"
                   "\"$texanim\" %s ",
              pov ? "pov" : "render");
    sb_quote(&rs, preset ? scene_arg : "scene.yaml");
    sb_printf(&rs, " --frames %d --size %dx%d", st.frames, st.width, st.height);
    if (pov)
        sb_printf(&rs, " --mode %s", mode);
    sb_printf(&rs, " \\\n    --range \"$first:$last\" --threads \"$threads\" --missing "
                   "-o 'frames/%s-%%04d.png'\n"
                   "rm -rf -- \"$TMPDIR\"\n",
              name);
    if (write_script(adir, "render.sbatch", &rs, 1) < 0)
        goto done;

    /* assemble.sbatch: after every task succeeded. */
    sb_printf(&as, "#!/bin/sh\n"
                   "# texanim farm slurm: after the whole array succeeded, checks that every\n"
                   "# frame exists and decodes and writes the GIF and the contact sheet.\n"
                   "#SBATCH --job-name=texanim-%s-assemble\n"
                   "#SBATCH --output=logs/assemble-%%j.log\n"
                   "set -eu\n",
              name);
    sb_printf(&as, "texanim=");
    sb_quote(&as, self);
    sb_printf(&as, "\ndir=");
    sb_quote(&as, adir);
    sb_printf(&as, "\ncd \"$dir\"\n"
                   "\"$texanim\" assemble 'frames/%s-%%04d.png' --frames %d",
              name, st.frames);
    /* The GIF and the sheet hold every frame in memory; without them the
     * frames are only checked, one at a time. */
    if (gif)
        sb_printf(&as, " --fps %g --gif '%s.gif'", fps, name);
    if (sheet)
        sb_printf(&as, " --sheet '%s-sheet.png'", name);
    sb_printf(&as, " --force\n"
                   "rm -rf -- tmp\n"
                   "for f in frames/.*.tmp*; do\n"
                   "    [ ! -e \"$f\" ] || { echo \"assemble.sbatch: temporary file left: $f\" >&2; "
                   "exit 1; }\n"
                   "done\n");
    if (write_script(adir, "assemble.sbatch", &as, 1) < 0)
        goto done;

    /* submit.sh: both jobs; run again after a failed task. */
    sb_printf(&ss, "#!/bin/sh\n"
                   "# texanim farm slurm: submits the render array and, once it has succeeded,\n"
                   "# the assembly. After a failed task, run it again: only the missing frames\n"
                   "# are rendered (the old assembly job is cancelled by Slurm, its dependency\n"
                   "# can no longer be met).\n"
                   "set -eu\n"
                   "cd ");
    sb_quote(&ss, adir);
    sb_printf(&ss, "\nmkdir -p logs\n");
    for (i = 0; i < 2; i++) {
        int k;
        sb_printf(&ss, "%s=$(sbatch --parsable", i ? "final" : "array");
        if (i)
            sb_printf(&ss, " --dependency=\"afterok:$array\" --kill-on-invalid-dep=yes");
        for (k = 0; k < nsb; k++) {
            sb_printf(&ss, " ");
            sb_quote(&ss, sb_args[k]);
        }
        sb_printf(&ss, " %s)\n"
                       "%s=${%s%%%%;*}\n"
                       "case $%s in ''|*[!0-9]*) echo \"submit.sh: sbatch gave no job id\" >&2; "
                       "exit 1 ;; esac\n",
                  i ? "assemble.sbatch" : "render.sbatch", i ? "final" : "array",
                  i ? "final" : "array", i ? "final" : "array");
    }
    sb_printf(&ss, "echo \"texanim farm: render job $array (%d tasks), assemble job $final\"\n",
              ntasks);
    if (write_script(adir, "submit.sh", &ss, 1) < 0)
        goto done;
    printf("texanim farm: %s/submit.sh submits %d task%s of %ld frame%s (%d frames of %dx%d, "
           "%s)\n",
           adir, ntasks, ntasks == 1 ? "" : "s", chunk, chunk == 1 ? "" : "s", st.frames, st.width,
           st.height, pov ? "POV-Ray" : "C reference");
    ret = CLI_OK;
done:
    free(rs.p);
    free(as.p);
    free(ss.p);
    free(sb_args);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    return ret;
}
