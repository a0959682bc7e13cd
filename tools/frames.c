/*
 * frames.c: frame files on disk (see frames.h).
 */
#include "frames.h"

#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#include "cli.h"
#include "image.h"

int frames_encoded_srgb(const char *pattern, int depth, int srgb)
{
    /* tai_write stores floats (32 bits, and EXR's half at 16) as they are. */
    if (depth == 32 || cli_ext_is(pattern, ".exr"))
        return 0;
    return srgb;
}

int frames_load(const char *path, int *w, int *h, int srgb, float **rgb, char *err,
                size_t errsize)
{
    float *px = NULL;
    int fw, fh;
    size_t i, n;
    *rgb = NULL;
    if (tai_read(path, 0, &fw, &fh, &px, NULL, err, errsize) < 0)
        return -1;
    if (*w > 0 && *h > 0 && (fw != *w || fh != *h)) {
        snprintf(err, errsize, "%s is %dx%d, not %dx%d", path, fw, fh, *w, *h);
        free(px);
        return -1;
    }
    *w = fw;
    *h = fh;
    n = (size_t)fw * fh * 3;
    /* An 8-bit value v/255 decoded here and encoded again by the writers
     * (sRGB, then rounding to 8 bits) gives v back, so that a GIF or sheet
     * made from frames on disk has the bytes of one made while rendering. */
    if (srgb)
        for (i = 0; i < n; i++)
            px[i] = tai_srgb_decode(px[i]);
    *rgb = px;
    return 0;
}

/* The image writers name the file they were given, our temporary one: the
 * message names the output instead. Then the temporary file becomes the
 * output: a new file (never replacing one that appeared meanwhile) unless
 * force. */
static int publish(int r, const char *tmp, const char *path, int force, char *err, size_t errsize)
{
    size_t n = strlen(tmp);
    if (r < 0) {
        char e2[1024];
        cli_msg(e2, sizeof(e2), "%s%s", path, !strncmp(err, tmp, n) ? err + n : ": cannot write");
        cli_msg(err, errsize, "%s", e2);
        unlink(tmp);
        return -1;
    }
    return cli_rename_new(tmp, path, force, err, errsize);
}

int frames_write_image(const char *path, int force, int w, int h, const float *rgb, int depth,
                       int srgb, char *err, size_t errsize)
{
    char tmp[PATH_MAX + 64];
    if (cli_temp_name(path, "n", tmp, sizeof(tmp)) < 0) {
        cli_msg(err, errsize, "%s: path too long", path);
        return -1;
    }
    return publish(tai_write(tmp, w, h, rgb, depth, srgb, err, errsize), tmp, path, force, err,
                   errsize);
}

int frames_write_gif(const char *path, int force, int w, int h, int n, const float *const *frames,
                     double fps, char *err, size_t errsize)
{
    char tmp[PATH_MAX + 64];
    if (cli_temp_name(path, "n", tmp, sizeof(tmp)) < 0) {
        cli_msg(err, errsize, "%s: path too long", path);
        return -1;
    }
    return publish(tai_write_gif(tmp, w, h, n, frames, fps, err, errsize), tmp, path, force, err,
                   errsize);
}

int frames_write_sheet(const char *path, int force, int w, int h, int n, float *const *frames, long cols_opt,
                       char *err, size_t errsize)
{
    int cols = (int)(cols_opt > 0 ? cols_opt : (n < 4 ? n : 4));
    int rows = (n + cols - 1) / cols, gap = 2;
    int SW = cols * w + (cols + 1) * gap, SH = rows * h + (rows + 1) * gap, k, j, i, c, r;
    float *sheet = calloc((size_t)SW * SH * 3, sizeof(float));
    if (!sheet) {
        cli_msg(err, errsize, "%s: out of memory", path);
        return -1;
    }
    for (k = 0; k < n; k++) {
        int ox = gap + (k % cols) * (w + gap), oy = gap + (k / cols) * (h + gap);
        for (j = 0; j < h; j++)
            for (i = 0; i < w; i++)
                for (c = 0; c < 3; c++)
                    sheet[((size_t)(oy + j) * SW + ox + i) * 3 + c] =
                        frames[k][((size_t)j * w + i) * 3 + c];
    }
    r = frames_write_image(path, force, SW, SH, sheet, 8, 1, err, errsize);
    free(sheet);
    return r;
}

/* One frame file: its directory ("." when the pattern has none) and name. */
struct fname {
    char *dir, *base;
};

static int fname_cmp(const void *a, const void *b)
{
    const struct fname *x = a, *y = b;
    int d = strcmp(x->dir, y->dir);
    return d ? d : strcmp(x->base, y->base);
}

/* The frame name a temporary file ".BASE.tmpPIDTAG.EXT" (cli_temp_name())
 * belongs to (BASE, in
 * out), and its PID; 0 when `ent` is not such a name. */
static int parse_temp(const char *ent, char *out, size_t size, long *pid)
{
    const char *p;
    if (ent[0] != '.')
        return 0;
    for (p = strstr(ent + 1, ".tmp"); p; p = strstr(p + 1, ".tmp")) {
        const char *d = p + 4, *ext, *dot;
        size_t blen = (size_t)(p - (ent + 1));
        long v = 0;
        if (*d < '0' || *d > '9')
            continue;
        while (*d >= '0' && *d <= '9' && v < 100000000L)
            v = v * 10 + (*d++ - '0');
        /* cli_temp_name()'s tag: letters after the PID */
        while (*d >= 'a' && *d <= 'z')
            d++;
        ext = d;
        if (blen == 0 || blen >= size)
            continue;
        memcpy(out, ent + 1, blen);
        out[blen] = 0;
        /* The writers put the frame's own extension last. */
        dot = strrchr(out, '.');
        if (strcmp(dot ? dot : "", ext))
            continue;
        *pid = v;
        return 1;
    }
    return 0;
}

static int pid_alive_here(long pid)
{
    if (pid <= 0 || (pid_t)pid == getpid())
        return 1;
    return kill((pid_t)pid, 0) == 0 || errno == EPERM;
}

int frames_remove_stale(const char *pattern, int first, int count, int *removed, char *err,
                        size_t errsize)
{
    struct fname *names = NULL;
    char path[PATH_MAX], base[PATH_MAX];
    int k, ret = -1;
    size_t i, n = 0;
    *removed = 0;
    if (count < 1)
        return 0;
    names = calloc((size_t)count, sizeof(*names));
    if (!names) {
        snprintf(err, errsize, "out of memory");
        return -1;
    }
    for (k = 0; k < count; k++) {
        const char *slash;
        if (cli_pattern(pattern, first + k, path, sizeof(path)) < 0) {
            snprintf(err, errsize, "%s: path too long", pattern);
            goto done;
        }
        slash = strrchr(path, '/');
        names[n].dir = slash ? strndup(path, slash == path ? 1 : (size_t)(slash - path))
                             : strdup(".");
        names[n].base = strdup(slash ? slash + 1 : path);
        if (!names[n].dir || !names[n].base) {
            free(names[n].dir);
            free(names[n].base);
            snprintf(err, errsize, "out of memory");
            goto done;
        }
        n++;
    }
    qsort(names, n, sizeof(*names), fname_cmp);
    /* Each directory once (a pattern may put frames in several). */
    for (i = 0; i < n; i++) {
        DIR *d;
        struct dirent *e;
        if (i && !strcmp(names[i].dir, names[i - 1].dir))
            continue;
        d = opendir(names[i].dir);
        if (!d)
            continue; /* no directory: no temporary file either */
        while ((e = readdir(d))) {
            struct fname key, *hit;
            long pid;
            if (!parse_temp(e->d_name, base, sizeof(base), &pid))
                continue;
            key.dir = names[i].dir;
            key.base = base;
            hit = bsearch(&key, names, n, sizeof(*names), fname_cmp);
            if (!hit || pid_alive_here(pid))
                continue;
            if (snprintf(path, sizeof(path), "%s/%s", names[i].dir, e->d_name) >=
                (int)sizeof(path))
                continue;
            if (unlink(path) == 0)
                (*removed)++;
            else if (errno != ENOENT) {
                snprintf(err, errsize, "%s: %s", path, strerror(errno));
                closedir(d);
                goto done;
            }
        }
        closedir(d);
    }
    ret = 0;
done:
    for (i = 0; i < n; i++) {
        free(names[i].dir);
        free(names[i].base);
    }
    free(names);
    return ret;
}
