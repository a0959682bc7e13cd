/*
 * registry.c: every effect, in a fixed order (this order is the order of
 * `texanim list` and of the man page). Adding an effect is one line.
 */
#include "effect.h"

extern const struct ta_effect_def ta_effect_fbm;
extern const struct ta_effect_def ta_effect_noise;
extern const struct ta_effect_def ta_effect_turbulence;
extern const struct ta_effect_def ta_effect_terrain;
extern const struct ta_effect_def ta_effect_flame;
extern const struct ta_effect_def ta_effect_marble;
extern const struct ta_effect_def ta_effect_wood;
extern const struct ta_effect_def ta_effect_scale;
extern const struct ta_effect_def ta_effect_power;
extern const struct ta_effect_def ta_effect_remap;
extern const struct ta_effect_def ta_effect_linear;
extern const struct ta_effect_def ta_effect_helix;
extern const struct ta_effect_def ta_effect_spiral;
extern const struct ta_effect_def ta_effect_cycloid;
extern const struct ta_effect_def ta_effect_perturb;
extern const struct ta_effect_def ta_effect_attractor;
extern const struct ta_effect_def ta_effect_lens;
extern const struct ta_effect_def ta_effect_palette;
extern const struct ta_effect_def ta_effect_palettes;
extern const struct ta_effect_def ta_effect_hermite;

const struct ta_effect_def *const ta_effect_defs[] = {
    &ta_effect_noise,
    &ta_effect_fbm,
    &ta_effect_turbulence,
    &ta_effect_terrain,
    &ta_effect_flame,
    &ta_effect_marble,
    &ta_effect_wood,
    &ta_effect_linear,
    &ta_effect_helix,
    &ta_effect_spiral,
    &ta_effect_cycloid,
    &ta_effect_perturb,
    &ta_effect_attractor,
    &ta_effect_lens,
    &ta_effect_palette,
    &ta_effect_palettes,
    &ta_effect_hermite,
    &ta_effect_scale,
    &ta_effect_power,
    &ta_effect_remap,
};
const size_t ta_effect_ndefs = sizeof(ta_effect_defs) / sizeof(ta_effect_defs[0]);
