/*
 * registry.c: the emitters, in a fixed order. Adding a backend is one line.
 */
#include "emitter.h"

extern const struct ta_emitter ta_emitter_ir;
extern const struct ta_emitter ta_emitter_rsl;
extern const struct ta_emitter ta_emitter_pov;
extern const struct ta_emitter ta_emitter_glsl;
extern const struct ta_emitter ta_emitter_osl;

const struct ta_emitter *const ta_emitters[] = {
    &ta_emitter_ir,
    &ta_emitter_rsl,
    &ta_emitter_pov,
    &ta_emitter_glsl,
    &ta_emitter_osl,
};
const size_t ta_nemitters = sizeof(ta_emitters) / sizeof(ta_emitters[0]);
