/*
 * povsandbox.c: the private POV-Ray directory (see povsandbox.h).
 */
#include "povsandbox.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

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
    snprintf(dir, dirsize, "%s/%s-XXXXXX", tmp && *tmp ? tmp : "/tmp", tag);
    if (!mkdtemp(dir)) {
        snprintf(err, errsize, "cannot make a private directory: %s", strerror(errno));
        dir[0] = 0;
        return -1;
    }
    snprintf(path, sizeof(path), "%s/.povray", dir);
    mkdir(path, 0700);
    snprintf(path, sizeof(path), "%s/.povray/3.7", dir);
    mkdir(path, 0700);
    snprintf(path, sizeof(path), "%s/.povray/3.7/povray.conf", dir);
    if (write_text(path, conf, err, errsize) < 0)
        return -1;
    snprintf(path, sizeof(path), "%s/povray.ini", dir);
    return write_text(path, ini, err, errsize);
}
