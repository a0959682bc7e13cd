/*
 * registry.c: every effect, in a fixed order (this order is the order of
 * `texanim list` and of the man page). Adding an effect is one line.
 */
#include "effect.h"

extern const struct ta_effect_def ta_effect_fbm;
extern const struct ta_effect_def ta_effect_linear;
extern const struct ta_effect_def ta_effect_palette;
extern const struct ta_effect_def ta_effect_palettes;
extern const struct ta_effect_def ta_effect_hermite;

const struct ta_effect_def *const ta_effect_defs[] = {
    &ta_effect_fbm,
    &ta_effect_linear,
    &ta_effect_palette,
    &ta_effect_palettes,
    &ta_effect_hermite,
};
const size_t ta_effect_ndefs = sizeof(ta_effect_defs) / sizeof(ta_effect_defs[0]);
