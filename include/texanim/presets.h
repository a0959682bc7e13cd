/*
 * presets.h: the built-in presets. Each is a scene file (texanim(5))
 * embedded in the library when it is built; ta_preset_text() gives its
 * text and ta_scene_load_preset() loads it.
 */
#ifndef TEXANIM_PRESETS_H
#define TEXANIM_PRESETS_H

#include <stddef.h>

#include "texanim/common.h"
#include "texanim/scene.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The presets, in alphabetical order. */
TA_API size_t ta_preset_count(void);
TA_API const char *ta_preset_name(size_t index);
/* The scene-file text of a preset, or NULL when there is none of that name. */
TA_API const char *ta_preset_text(const char *name);
/* Loads a preset as a scene. Errors about a named preset, an unknown name
 * (TA_ERR_NOTFOUND, with the closest name suggested) included, have the
 * file "preset:NAME"; a NULL out or name is TA_ERR_INVAL. */
TA_API int ta_scene_load_preset(ta_scene **out, const char *name, const struct ta_scene_params *p,
                                struct ta_error *err);

#ifdef __cplusplus
}
#endif

#endif /* TEXANIM_PRESETS_H */
