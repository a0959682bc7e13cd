/*
 * emit.h: printing a program as code through a registered emitter
 * ("ir" text dump; "rsl", "pov", "glsl" and "osl" backends).
 *
 * Each backend describes itself: the files it writes (its parts, with
 * their suffixes and the output sets they belong to), the options it
 * takes and the modes it has. Callers ask the registry instead of knowing
 * backends by name.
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

/* One output of a backend: a file of what `texanim emit` writes. */
struct ta_emit_part_info {
    const char *name;    /* e.g. "surface", "include" */
    const char *suffix;  /* appended to the base name (".sl", "_displace.sl"); for a
                          * per-frame part "-NNNN" (the frame number) goes before it */
    const char *sets;    /* the output sets it belongs to, space-separated:
                          * "default" (what emit writes), "snippet" (the code to paste
                          * into one's own shader or scene), "clock" (one scene for
                          * every frame, timed by the renderer) */
    int per_frame;       /* written once per frame, from the program folded to that
                          * frame's time (ta_prog_fold) */
    const char *options; /* the backend options that apply to it, space-separated */
    const char *doc;     /* one sentence */
};

/* One backend option (see struct ta_emit_params.options). */
struct ta_emit_option_info {
    const char *name;    /* e.g. "lit" */
    const char *doc;     /* one sentence */
};

struct ta_emit_params {
    const char *backend;   /* registered emitter name, e.g. "rsl"; default "ir". Required:
                            * NULL is TA_ERR_INVAL (there is no implicit backend) */
    const char *part;      /* one of the backend's part names; NULL: its first part */
    const char *prefix;    /* identifier prefix: [A-Za-z][A-Za-z0-9_]*, <= 16 chars; default "ta" */
    enum ta_emit_mode mode;
    /* Backend options that apply to the part, as names separated by commas
     * or spaces (e.g. "lit" or "clock,native-splines"); NULL or "" for none.
     * An unknown option, or one that does not apply to the part, is an
     * error (TA_ERR_INVAL). */
    const char *options;
    /* File names one output uses to name another (pov scene and animation
     * parts include nothing but name their images; the INI names
     * "BASENAME.pov" and its output; the RIB names the images
     * "BASENAME.NNNN.tif" and the shader PREFIX_surface). Letters, digits,
     * '_', '-' and '.', 1..64 characters, not starting with '.' or '-';
     * default "texanim". */
    const char *basename;
    int width, height;     /* image size for scenes, RIB and INI; 0 = the program's settings */
    int frames;            /* INI and RIB: the number of frames; 0 = the program's settings */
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
/* The file extension of an emitter's main output (".ir", ".sl", ".pov"),
 * or NULL when there is no emitter of that name. */
TA_API const char *ta_emitter_extension(const char *name);
/* The modes a backend has, as a bit mask of 1 << enum ta_emit_mode (0 when
 * there is no emitter of that name). */
TA_API unsigned ta_emitter_modes(const char *name);
/* A backend's parts and options, in a fixed order: the count (0 for an
 * unknown backend) and entry `index` (NULL past the end). The entries are
 * static and owned by the library. */
TA_API size_t ta_emitter_part_count(const char *name);
TA_API const struct ta_emit_part_info *ta_emitter_part(const char *name, size_t index);
TA_API size_t ta_emitter_option_count(const char *name);
TA_API const struct ta_emit_option_info *ta_emitter_option(const char *name, size_t index);

/* The identifier emitted code gives exposed parameter `index` of `p`
 * (ta_prog_param_info()): PREFIX_NAME with the prefix of `ep` (NULL:
 * "ta"), and a trailing '_' when NAME has no '_' of its own (so it never
 * meets a generated name). The same in every backend: a GLSL uniform, an
 * OSL or RSL shader parameter, a POV-Ray #declare that a scene may set
 * before the #include (or before calling its macros). Returns 0, TA_ERR_INVAL (NULL arguments, index past
 * the end, a malformed prefix) or TA_ERR_RANGE (size too small). */
TA_API int ta_emit_param_ident(const ta_prog *p, const struct ta_emit_params *ep, size_t index,
                               char *buf, size_t size);

/* The default names of the outputs of a scene or preset called `name`
 * (a preset's name, or a scene file's name without its directory and
 * extension), the same rule for every backend; `texanim emit` uses them.
 *
 * ta_emit_default_prefix(): the identifier prefix. It keeps the letters,
 * digits and '_' of `name` (runs of '_' as one, none at the end, since
 * GLSL reserves "__"), puts 't' first unless it starts with a letter
 * ("01-fire" gives "t01fire", "" gives "t"), adds "_t" when the result is a
 * reserved word of any registered backend ("color" gives "color_t"), and
 * when it is longer than 16 characters keeps its first 10, then '_' and 5
 * base-36 digits of the FNV-1a hash of the whole of `name`. Names that
 * differ only in dropped characters ("a-b" and "ab") get the same prefix
 * unless they are cut. ta_emit_default_basename(): the file base name:
 * characters other than letters, digits, '_', '-' and '.' become '_',
 * "scene" for an empty name or one starting with '-' or '.', and a name
 * longer than 64 characters becomes its first 58, '_' and the same hash.
 * Both write a NUL-terminated string into buf and return 0, TA_ERR_INVAL
 * (NULL name or buf, size 0) or TA_ERR_RANGE (size too small: 17 and 65
 * bytes always suffice). */
TA_API int ta_emit_default_prefix(const char *name, char *buf, size_t size);
TA_API int ta_emit_default_basename(const char *name, char *buf, size_t size);

/* Prints part ep->part of `p` with the chosen emitter into *out. `ep` is
 * required: a NULL ep, like a NULL ep->backend, is TA_ERR_INVAL with a
 * message saying so (no backend is chosen for the caller; fill ep with
 * ta_emit_params_default(), whose backend is "ir"). Errors: TA_ERR_INVAL
 * (NULL p, ep, ep->backend or out, a malformed prefix or base name, an
 * unknown or inapplicable option), TA_ERR_NOTFOUND (no such backend or
 * part; the message suggests the closest name), TA_ERR_UNSUPPORTED (the
 * program uses something the target cannot express), TA_ERR_RANGE,
 * TA_ERR_LIMIT, TA_ERR_NOMEM. On failure out->data is NULL. */
TA_API int ta_emit(const ta_prog *p, const struct ta_emit_params *ep, struct ta_text *out,
                   struct ta_error *err);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_EMIT_H */
