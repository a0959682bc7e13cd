/*
 * povsandbox.c: the private POV-Ray directory (see povsandbox.h).
 */
/* nftw() is an XSI function. */
#define _XOPEN_SOURCE 700
#include "povsandbox.h"

#include <errno.h>
#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* snprintf into a path buffer: -1 when the path does not fit. */
static int path_of(char *out, size_t size, const char *dir, const char *name)
{
    int n = snprintf(out, size, "%s%s", dir, name);
    return n < 0 || (size_t)n >= size ? -1 : 0;
}

static int write_text(const char *path, const char *text, char *err, size_t errsize)
{
    FILE *f = fopen(path, "wb");
    size_t len = strlen(text);
    int bad;
    if (!f) {
        snprintf(err, errsize, "%s: %s", path, strerror(errno));
        return -1;
    }
    bad = fwrite(text, 1, len, f) != len;
    if (fclose(f) != 0)
        bad = 1;
    if (bad) {
        snprintf(err, errsize, "%s: cannot write", path);
        return -1;
    }
    return 0;
}

int pov_sandbox_make(char *dir, size_t dirsize, const char *tag, const char *ini, char *err,
                     size_t errsize)
{
    static const char conf[] = "[File I/O Security]\nrestricted\n\n[Shellout Security]\nforbidden\n\n"
                               "[Permitted Paths]\nread* = /usr/share/povray-3.7/include\n";
    const char *tmp = getenv("TMPDIR");
    char path[4200];
    int n = snprintf(dir, dirsize, "%s/%s-XXXXXX", tmp && *tmp ? tmp : "/tmp", tag);
    if (n < 0 || (size_t)n >= dirsize) {
        snprintf(err, errsize, "cannot make a private directory: $TMPDIR is too long");
        dir[0] = 0;
        return -1;
    }
    if (!mkdtemp(dir)) {
        snprintf(err, errsize, "cannot make a private directory: %s", strerror(errno));
        dir[0] = 0;
        return -1;
    }
    if (path_of(path, sizeof(path), dir, "/.povray") < 0 || mkdir(path, 0700) != 0 ||
        path_of(path, sizeof(path), dir, "/.povray/3.7") < 0 || mkdir(path, 0700) != 0 ||
        path_of(path, sizeof(path), dir, "/.povray/3.7/povray.conf") < 0) {
        snprintf(err, errsize, "%s: cannot make the POV-Ray configuration directory", dir);
        return -1;
    }
    if (write_text(path, conf, err, errsize) < 0)
        return -1;
    if (path_of(path, sizeof(path), dir, "/povray.ini") < 0) {
        snprintf(err, errsize, "%s: path too long", dir);
        return -1;
    }
    return write_text(path, ini, err, errsize);
}

static int remove_entry(const char *path, const struct stat *st, int flag, struct FTW *ftw)
{
    (void)st;
    (void)ftw;
    /* Depth first: a directory comes after its entries. A failure is
     * remembered by the caller's final check, not fatal to the walk. */
    if (flag == FTW_DP)
        rmdir(path);
    else
        unlink(path);
    return 0;
}

int pov_sandbox_remove(const char *dir)
{
    struct stat st;
    if (!dir || !dir[0])
        return 0;
    /* In this process (no rm from PATH, which may have none): symbolic
     * links are removed, never followed, and the walk stays on the
     * directory's file system. */
    nftw(dir, remove_entry, 16, FTW_DEPTH | FTW_PHYS | FTW_MOUNT);
    return lstat(dir, &st) == 0 ? -1 : 0;
}
