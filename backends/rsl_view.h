/*
 * rsl_view.h: the RIB that renders the RSL view shader PREFIX_view
 * (backends/rsl_view.c; the shader's camera statements are
 * backends/cview.c). Internal to backends/rsl.c.
 *
 * The RIB draws one bilinear patch exactly on its screen window, so the
 * shaded points are the pixel centres; from P the view shader recovers the
 * pixel's window coordinate, builds the reference ray, meets the scene's
 * plane or sphere and textures the hit point; it lights it (Lambert)
 * itself and gives the background where the ray misses.
 */
#ifndef TA_RSL_VIEW_H
#define TA_RSL_VIEW_H

#include "buf.h"
#include "prog_int.h"
#include "texanim/emit.h"

/* The RIB: a frame block for every frame (ep->frames, else the program's;
 * ntime of each frame as the reference renderer's), the screen window drawn
 * as a bilinear patch exactly on the screen window (so micropolygon
 * vertices are the pixel centres), shaded by PREFIX_view with "uniform
 * float ntime". Images BASENAME.NNNN.tif, float RGBA. */
int ta_rsl_view_rib(struct ta_buf *b, const struct ta_prog *p, const struct ta_emit_params *ep,
                    const char *prefix, struct ta_error *err);

#endif /* TA_RSL_VIEW_H */
