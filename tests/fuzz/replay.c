/*
 * replay.c: a main() that runs the fuzz target (fuzz_scene.c) over corpus
 * files, for builds without libFuzzer (any C99 compiler; the suite 'fuzz'
 * runs it under ASan+UBSan).
 *
 *   fuzz_replay [-v] PATH...
 *
 * Each PATH is a file, or a directory whose regular files (not starting
 * with '.') are run in name order. Exits 0 when every input ran (a crash,
 * a sanitizer report or a broken contract aborts), 2 on a usage or read
 * error, or when no input was found.
 */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif
#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Inputs larger than this are not read (the loader rejects anything over
 * 1 MiB anyway: 2 MiB lets a corpus hold an over-limit case). */
#define REPLAY_MAX (2u << 20)

static int verbose;
static size_t nrun;

static int run_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf;
    size_t len;
    if (!f) {
        fprintf(stderr, "fuzz_replay: %s: %s\n", path, strerror(errno));
        return -1;
    }
    buf = malloc(REPLAY_MAX + 1);
    if (!buf) {
        fclose(f);
        fprintf(stderr, "fuzz_replay: out of memory\n");
        return -1;
    }
    len = fread(buf, 1, REPLAY_MAX + 1, f);
    if (ferror(f) || len > REPLAY_MAX) {
        fprintf(stderr, "fuzz_replay: %s: %s\n", path,
                ferror(f) ? "read error" : "larger than 2 MiB");
        fclose(f);
        free(buf);
        return -1;
    }
    fclose(f);
    if (verbose)
        fprintf(stderr, "fuzz_replay: %s (%zu bytes)\n", path, len);
    /* A copy of exactly len bytes, so ASan sees reads past the end. */
    {
        uint8_t *exact = malloc(len ? len : 1);
        if (!exact) {
            free(buf);
            fprintf(stderr, "fuzz_replay: out of memory\n");
            return -1;
        }
        memcpy(exact, buf, len);
        free(buf);
        LLVMFuzzerTestOneInput(exact, len);
        free(exact);
    }
    nrun++;
    return 0;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static int run_dir(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char **names = NULL;
    size_t n = 0, cap = 0, i;
    int r = 0;
    if (!d) {
        fprintf(stderr, "fuzz_replay: %s: %s\n", dir, strerror(errno));
        return -1;
    }
    while ((e = readdir(d)) != NULL) {
        size_t l;
        char *p;
        struct stat sb;
        if (e->d_name[0] == '.')
            continue;
        l = strlen(dir) + strlen(e->d_name) + 2;
        p = malloc(l);
        if (!p) {
            r = -1;
            break;
        }
        snprintf(p, l, "%s/%s", dir, e->d_name);
        if (stat(p, &sb) != 0 || !S_ISREG(sb.st_mode)) {
            free(p);
            continue;
        }
        if (n == cap) {
            char **nn = realloc(names, (cap ? cap * 2 : 64) * sizeof(*names));
            if (!nn) {
                free(p);
                r = -1;
                break;
            }
            names = nn;
            cap = cap ? cap * 2 : 64;
        }
        names[n++] = p;
    }
    closedir(d);
    if (n)
        qsort(names, n, sizeof(*names), cmp_str);
    for (i = 0; i < n; i++) {
        if (r == 0 && run_file(names[i]) < 0)
            r = -1;
        free(names[i]);
    }
    free(names);
    return r;
}

int main(int argc, char **argv)
{
    int i, r = 0, paths = 0;
    for (i = 1; i < argc; i++) {
        struct stat sb;
        if (!strcmp(argv[i], "-v")) {
            verbose = 1;
            continue;
        }
        paths++;
        if (stat(argv[i], &sb) != 0) {
            fprintf(stderr, "fuzz_replay: %s: %s\n", argv[i], strerror(errno));
            r = -1;
        } else if (S_ISDIR(sb.st_mode)) {
            if (run_dir(argv[i]) < 0)
                r = -1;
        } else if (run_file(argv[i]) < 0) {
            r = -1;
        }
    }
    if (!paths) {
        fprintf(stderr, "usage: fuzz_replay [-v] FILE|DIR...\n");
        return 2;
    }
    if (r < 0)
        return 2;
    if (!nrun) {
        fprintf(stderr, "fuzz_replay: no input found\n");
        return 2;
    }
    printf("fuzz_replay: %zu inputs ran without a crash, a leak or a broken contract\n", nrun);
    return 0;
}
