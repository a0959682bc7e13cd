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

int ta_scene_load_preset(ta_scene **out, const char *name, const struct ta_scene_params *p,
                         struct ta_error *err)
{
    const char *text = ta_preset_text(name);
    char label[96];
    if (out)
        *out = NULL;
    if (!out || !name)
        return ta_fail(err, p ? &p->log : NULL, TA_ERR_INVAL, "ta_scene_load_preset: NULL argument");
    if (!text)
        return ta_fail(err, p ? &p->log : NULL, TA_ERR_NOTFOUND, "no preset named '%s'", name);
    snprintf(label, sizeof(label), "preset:%s", name);
    return ta_scene_load_string(out, text, strlen(text), label, p, err);
}
