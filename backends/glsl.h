/*
 * glsl.h: what the GLSL backend shares with its tests.
 */
#ifndef TA_GLSL_H
#define TA_GLSL_H

#include "expand.h"

/* The expansion the GLSL outputs print. */
void ta_glsl_expand_params(struct ta_expand_params *xp);

#endif /* TA_GLSL_H */
