/*
 * imgmod.h: the image module, tools/image.h's functions in a shared module
 * (texanim-image.so) that the texanim executable opens with dlopen the
 * first time a command reads or writes an image. OpenImageIO and the ~260
 * libraries its plugins link are then loaded only by the commands that
 * need them, so that list, show, check, emit and --help start in a few
 * milliseconds.
 *
 * The module exports one symbol, TAI_MODULE_SYMBOL, a function returning
 * the table below; the executable checks its abi, size and version before
 * using it, so that a module of another texanim build is refused with a
 * message rather than called with the wrong arguments.
 *
 * In the executable, tools/imgmod_load.c defines image.h's functions as
 * calls through the table (the commands are unchanged); other programs
 * (texanim-bench, the tests) link tools/image.cc directly.
 */
#ifndef TA_TOOLS_IMGMOD_H
#define TA_TOOLS_IMGMOD_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raised when a member changes meaning or type (new members go at the end,
 * with size telling which are there). */
#define TAI_MODULE_ABI 1
#define TAI_MODULE_SYMBOL "texanim_image_module"
/* The module's file name (Meson's install_dir: libdir/texanim). */
#define TAI_MODULE_FILE "texanim-image.so"

struct tai_module {
    unsigned abi;        /* TAI_MODULE_ABI */
    unsigned size;       /* sizeof(struct tai_module) of the module's build */
    unsigned ta_version; /* TA_VERSION_INT of the module's build */
    int (*write)(const char *path, int w, int h, const float *rgb, int depth, int srgb, char *err,
                 size_t errsize);
    int (*write_gif)(const char *path, int w, int h, int n, const float *const *frames, double fps,
                     char *err, size_t errsize);
    int (*read)(const char *path, int sub, int *w, int *h, float **rgb, int *nsub, char *err,
                size_t errsize);
    float (*srgb_encode)(float v);
    float (*srgb_decode)(float v);
};

typedef const struct tai_module *(*tai_module_fn)(void);

/* The module side (tools/imgmod.c). */
const struct tai_module *texanim_image_module(void);

/* The executable side (tools/imgmod_load.c). Loads the module once
 * (thread-safe); 0, or -1 with "cannot load the image module PATH: why"
 * in err. The commands that write or read images call it before any work
 * so that a missing module fails at once; image.h's functions call it too
 * and return that message. */
int tai_module_load(char *err, size_t errsize);

/* tai_module_load, printing "texanim: cannot load the image module PATH:
 * why" on failure: 0 or -1. */
int tai_module_require(void);

#ifdef __cplusplus
}
#endif

#endif /* TA_TOOLS_IMGMOD_H */
