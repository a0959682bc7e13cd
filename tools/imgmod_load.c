/*
 * imgmod_load.c: image.h's functions in the texanim executable, as calls
 * into the image module (imgmod.h), which is opened on the first call.
 *
 * Where the module is looked for, first found wins:
 *   $TEXANIM_IMAGE_MODULE (a file path; then nowhere else, so that a test
 *     or a user naming a module never gets another one silently);
 *   the executable's directory (the build tree: Meson puts the module next
 *     to tools/texanim);
 *   TAI_MODULE_REL below the executable's directory (an installed texanim
 *     moved with its prefix, or installed with DESTDIR: bin/../lib/...);
 *   TAI_MODULE_DIR, the install prefix's libdir/texanim.
 * The executable is found through /proc/self/exe (Linux); without it only
 * the environment and the prefix are tried.
 */
#define _XOPEN_SOURCE 700

#include <dlfcn.h>
#include <limits.h>
#include <pthread.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <texanim/version.h>

#include "cli.h"
#include "image.h"
#include "imgmod.h"

#ifndef TAI_MODULE_DIR
#error "TAI_MODULE_DIR (the installed module's directory) comes from tools/meson.build"
#endif
#ifndef TAI_MODULE_REL
#define TAI_MODULE_REL ""
#endif

static pthread_once_t load_once = PTHREAD_ONCE_INIT;
static const struct tai_module *mod;
static char load_err[PATH_MAX + 512];

/* The directory of the running executable in dir; 0 or -1. */
static int exe_dir(char *dir, size_t size)
{
    ssize_t n = readlink("/proc/self/exe", dir, size - 1);
    char *slash;
    if (n <= 0 || (size_t)n >= size - 1)
        return -1;
    dir[n] = 0;
    slash = strrchr(dir, '/');
    if (!slash)
        return -1;
    *slash = 0;
    return 0;
}

/* Whether the file `cand` exists; then its canonical path (no "bin/..",
 * for the messages) is in path (PATH_MAX bytes). */
static int found(const char *cand, char *path)
{
    return access(cand, F_OK) == 0 && realpath(cand, path) != NULL;
}

/* The path to open (PATH_MAX bytes): the first candidate that exists,
 * else the last one (the install prefix), whose dlopen error then says
 * what is missing. */
static void module_path(char *path)
{
    const char *env = getenv("TEXANIM_IMAGE_MODULE");
    char dir[PATH_MAX], cand[PATH_MAX];
    if (env && *env) {
        snprintf(path, PATH_MAX, "%s", env);
        return;
    }
    if (exe_dir(dir, sizeof(dir)) == 0) {
        if (snprintf(cand, sizeof(cand), "%s/%s", dir, TAI_MODULE_FILE) < (int)sizeof(cand) &&
            found(cand, path))
            return;
        if (TAI_MODULE_REL[0] &&
            snprintf(cand, sizeof(cand), "%s/%s/%s", dir, TAI_MODULE_REL, TAI_MODULE_FILE) <
                (int)sizeof(cand) &&
            found(cand, path))
            return;
    }
    snprintf(path, PATH_MAX, "%s/%s", TAI_MODULE_DIR, TAI_MODULE_FILE);
}

static void load(void)
{
    char path[PATH_MAX];
    const char *why;
    void *h;
    tai_module_fn fn;
    const struct tai_module *t;
    module_path(path);
    h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        /* dlerror() usually starts with the path again */
        size_t n = strlen(path);
        why = dlerror();
        if (!why)
            why = "unknown error";
        if (!strncmp(why, path, n) && !strncmp(why + n, ": ", 2))
            why += n + 2;
        snprintf(load_err, sizeof(load_err), "cannot load the image module %s: %s", path, why);
        return;
    }
    /* POSIX's way from a data pointer to a function pointer */
    *(void **)&fn = dlsym(h, TAI_MODULE_SYMBOL);
    if (!fn) {
        snprintf(load_err, sizeof(load_err),
                 "cannot load the image module %s: it has no symbol " TAI_MODULE_SYMBOL, path);
        dlclose(h);
        return;
    }
    t = fn();
    if (!t || t->abi != TAI_MODULE_ABI || t->size < sizeof(struct tai_module) ||
        t->ta_version != TA_VERSION_INT) {
        snprintf(load_err, sizeof(load_err),
                 "cannot load the image module %s: it belongs to another texanim build "
                 "(interface %u, version %06x; this texanim: interface %u, version %06x)",
                 path, t ? t->abi : 0u, t ? t->ta_version : 0u, (unsigned)TAI_MODULE_ABI,
                 (unsigned)TA_VERSION_INT);
        dlclose(h);
        return;
    }
    /* never closed: OpenImageIO keeps threads and static objects */
    mod = t;
}

int tai_module_load(char *err, size_t errsize)
{
    pthread_once(&load_once, load);
    if (mod)
        return 0;
    if (err && errsize)
        snprintf(err, errsize, "%s", load_err);
    return -1;
}

int tai_module_require(void)
{
    char err[sizeof(load_err)];
    if (tai_module_load(err, sizeof(err)) == 0)
        return 0;
    cli_error(NULL, "%s", err);
    return -1;
}

int tai_write(const char *path, int w, int h, const float *rgb, int depth, int srgb, char *err,
              size_t errsize)
{
    if (tai_module_load(err, errsize) < 0)
        return -1;
    return mod->write(path, w, h, rgb, depth, srgb, err, errsize);
}

int tai_write_gif(const char *path, int w, int h, int n, const float *const *frames, double fps,
                  char *err, size_t errsize)
{
    if (tai_module_load(err, errsize) < 0)
        return -1;
    return mod->write_gif(path, w, h, n, frames, fps, err, errsize);
}

int tai_read(const char *path, int sub, int *w, int *h, float **rgb, int *nsub, char *err,
             size_t errsize)
{
    if (tai_module_load(err, errsize) < 0)
        return -1;
    return mod->read(path, sub, w, h, rgb, nsub, err, errsize);
}
