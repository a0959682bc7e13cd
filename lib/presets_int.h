/*
 * presets_int.h: the built-in preset scene files, embedded at build time.
 */
#ifndef TA_PRESETS_INT_H
#define TA_PRESETS_INT_H

#include <stddef.h>

struct ta_preset_src {
    const char *name;
    const char *text;
};

extern const struct ta_preset_src ta_preset_srcs[];
extern const size_t ta_npresets;

#endif /* TA_PRESETS_INT_H */
