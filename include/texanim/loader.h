/*
 * loader.h: reading scenes from YAML scene files (the format is
 * texanim(5); the functions are in texanim(3)).
 *
 * A scene file is one YAML document: a mapping with the format version
 * (`texanim: 1`), the scene settings (frames, size, loop, view, camera) and
 * the effects by section (motions, base, shapes, color), each effect with
 * its parameters by key. Effects and parameters are the ones of the
 * registry (scene.h), so a file can say exactly what the C API can.
 *
 * Errors: the functions return 0 or a negative TA_ERR_* code. On failure
 * *out is NULL, and `err` (when not NULL) holds the code, the file (the
 * path, or the `name` given for a string), the 1-based line and column of
 * the offending key or value (0 when there is none, e.g. for a file that
 * cannot be opened) and a sentence saying what was expected; the same
 * message, prefixed "file:line:col: ", goes to the log of `p` (p->log).
 *   TA_ERR_IO       the file cannot be opened or read (with strerror text)
 *   TA_ERR_LIMIT    the file is larger than TA_MAX_SCENE_FILE bytes, or a
 *                   section has more effects than a scene holds
 *   TA_ERR_PARSE    not well-formed YAML (including nesting deeper than
 *                   libfyaml's limit), not one document, an empty file,
 *                   aliases or tags, an unknown or duplicate key, a missing
 *                   or unsupported format version, an effect of the wrong
 *                   kind for its section
 *   TA_ERR_TYPE     a value of the wrong type (text for a number, ...)
 *   TA_ERR_RANGE    a value outside its range, NaN or infinite
 *   TA_ERR_NOTFOUND an unknown effect, choice or time function name
 *   TA_ERR_NOMEM    an allocation failed
 * Unknown keys and names come with the closest known one suggested.
 *
 * Ownership: on success *out is a new scene owned by the caller (destroy it
 * with ta_scene_destroy); it logs through p->log like ta_scene_create.
 * Thread-safety: the functions keep no state; concurrent calls are
 * independent. The loader never prints.
 */
#ifndef TEXANIM_LOADER_H
#define TEXANIM_LOADER_H

#include <stddef.h>

#include "texanim/common.h"
#include "texanim/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Scene files larger than this many bytes are rejected (TA_ERR_LIMIT). */
#define TA_MAX_SCENE_FILE (1 << 20)

/* Loads the scene file at `path`. `p` may be NULL (no logging). */
TA_API int ta_scene_load_file(ta_scene **out, const char *path, const struct ta_scene_params *p,
                              struct ta_error *err);

/* Loads a scene from `len` bytes of YAML text (need not be NUL-terminated;
 * the text is not kept). `name` stands for the file name in messages (NULL
 * gives "<string>"). `p` may be NULL. */
TA_API int ta_scene_load_string(ta_scene **out, const char *text, size_t len, const char *name,
                                const struct ta_scene_params *p, struct ta_error *err);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_LOADER_H */
