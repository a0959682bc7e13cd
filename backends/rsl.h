/*
 * rsl.h: what the RSL backend shares with its tests.
 */
#ifndef TA_RSL_H
#define TA_RSL_H

#include "expand.h"

/* The expansion the RSL shaders print (exact mode unless `native`). */
void ta_rsl_expand_params(int native, int splines, struct ta_expand_params *xp);

#endif /* TA_RSL_H */
