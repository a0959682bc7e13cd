/*
 * emit.h: printing a program as code through a registered emitter
 * ("ir" text dump; "rsl" and "pov" backends).
 *
 * Output is deterministic: the same program and parameters give the same
 * bytes, in every locale. Identifiers come from a fresh-name allocator and
 * start with the caller's prefix, so several outputs can share one file.
 */
#ifndef TEXANIM_EMIT_H
#define TEXANIM_EMIT_H

#include <stddef.h>

#include "texanim/common.h"
#include "texanim/prog.h"

#ifdef __cplusplus
extern "C" {
#endif

enum ta_emit_mode {
    TA_EMIT_EXACT = 0, /* the reference noise and splines, written out */
    TA_EMIT_NATIVE,    /* the target's own noise (faster, different values) */
};

/* Which file of a backend's output to print. Backends that have no such
 * part fail with TA_ERR_UNSUPPORTED.
 *   MAIN          rsl: the surface shader (.sl); pov: the scene (.pov);
 *                 ir: the dump
 *   INCLUDE       pov: the include file (.inc) with the texture's functions,
 *                 pigment and normal, for the user's own scenes
 *   DISPLACEMENT  rsl: the scalar texture as a displacement shader
 *   RIB           rsl: the RIB that renders the reference view
 *   INI           pov: the INI of a clock-driven animation */
enum ta_emit_part {
    TA_PART_MAIN = 0,
    TA_PART_INCLUDE,
    TA_PART_DISPLACEMENT,
    TA_PART_RIB,
    TA_PART_INI,
};

struct ta_emit_params {
    const char *backend;   /* registered emitter name, e.g. "ir" */
    const char *prefix;    /* identifier prefix: [A-Za-z][A-Za-z0-9_]*, <= 16 chars; default "ta" */
    enum ta_emit_mode mode;
    enum ta_emit_part part;
    int snippet;           /* MAIN only: the code chunk alone, to paste into a shader/scene */
    int lit;               /* rsl MAIN: plastic lighting instead of the unlit colour */
    int clock;             /* pov: read ntime from `clock` (one scene for every frame) */
    /* File names one output uses to name another (pov MAIN includes
     * "BASENAME.inc"; INI names "BASENAME.pov" and its output; RIB names
     * the images "BASENAME.NNNN.tif" and the shader PREFIX_surface). Letters, digits,
     * '_', '-' and '.', 1..64 characters, not starting with '.' or '-';
     * default "texanim". */
    const char *basename;
    int width, height;     /* image size for scenes, RIB and INI; 0 = the program's settings */
    int frames;            /* INI and RIB: the number of frames; 0 = the program's settings */
    /* pov: catmull-rom and linear splines with constant-over-the-image knots
     * as POV-Ray's cubic_spline / linear_spline (one `function { spline {} }`
     * each) instead of the expanded polynomial: slower, and equal only to
     * rounding. rsl always uses the built-in spline() for these two. */
    int native_splines;
};
TA_API void ta_emit_params_default(struct ta_emit_params *p);

/* A block of text owned by the caller; free with ta_text_free(). */
struct ta_text {
    char *data;  /* NUL-terminated */
    size_t len;
};
TA_API void ta_text_free(struct ta_text *t);

/* The registry of emitters, in a fixed order. */
TA_API size_t ta_emitter_count(void);
TA_API const char *ta_emitter_name(size_t index);
/* The file extension of an emitter's main output (".ir", ".sl", ".pov"). */
TA_API const char *ta_emitter_extension(const char *name);

/* Prints `p` with the chosen emitter into *out. */
TA_API int ta_emit(const ta_prog *p, const struct ta_emit_params *ep, struct ta_text *out,
                   struct ta_error *err);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_EMIT_H */
