/*
 * presets.c: lookup of the embedded presets.
 */
#include <stdio.h>
#include <string.h>

#include "internal.h"
#include "presets_int.h"
#include "texanim/loader.h"
#include "texanim/presets.h"

size_t ta_preset_count(void)
{
    return ta_npresets;
}

const char *ta_preset_name(size_t index)
{
    return index < ta_npresets ? ta_preset_srcs[index].name : NULL;
}

const char *ta_preset_text(const char *name)
{
    size_t i;
    if (!name)
        return NULL;
    for (i = 0; i < ta_npresets; i++)
        if (!strcmp(ta_preset_srcs[i].name, name))
            return ta_preset_srcs[i].text;
    return NULL;
}

static const char *preset_name_at(const void *ctx, size_t i)
{
    (void)ctx;
    return ta_preset_srcs[i].name;
}

int ta_scene_load_preset(ta_scene **out, const char *name, const struct ta_scene_params *p,
                         struct ta_error *err)
{
    const char *text = ta_preset_text(name);
    const struct ta_logger *log = p ? &p->log : NULL;
    char label[96], h[320];
    if (out)
        *out = NULL;
    if (!out || !name)
        return ta_fail(err, log, TA_ERR_INVAL, "ta_scene_load_preset: NULL %s",
                       out ? "preset name" : "output pointer");
    /* The file is "preset:NAME" for every error about a named preset,
     * as presets.h says, the unknown one included. */
    snprintf(label, sizeof(label), "preset:%.80s", name);
    if (!text) {
        ta_suggest_hint(preset_name_at, NULL, ta_npresets, name, h, sizeof(h));
        return ta_fail_at(err, log, TA_ERR_NOTFOUND, label, 0, 0, "no preset named '%.64s'%s",
                          name, h);
    }
    return ta_scene_load_string(out, text, strlen(text), label, p, err);
}
