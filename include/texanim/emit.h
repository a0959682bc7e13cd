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

struct ta_emit_params {
    const char *backend;   /* registered emitter name, e.g. "ir" */
    const char *prefix;    /* identifier prefix: [A-Za-z][A-Za-z0-9_]*, <= 16 chars; default "ta" */
    enum ta_emit_mode mode;
    int snippet;           /* emit the code chunk only, not a whole shader/scene */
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
