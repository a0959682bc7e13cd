/*
 * rsl_view.h: the RSL backend's view of the scene (backends/rsl_view.c):
 * the statements of the view shader PREFIX_view around the texture, and
 * the RIB that renders it. Internal to backends/rsl.c.
 *
 * The view shader puts the reference renderer's camera (lib/eval.c,
 * ta_camera_ray and ta_render_scene_rows) into the shader: the RIB draws
 * one bilinear patch exactly on its screen window, so the shaded points are
 * the pixel centres; from P the shader recovers the pixel's window
 * coordinate, builds the reference ray, meets the scene's plane or sphere
 * and textures the hit point; it lights it (Lambert) itself and gives the
 * background where the ray misses.
 */
#ifndef TA_RSL_VIEW_H
#define TA_RSL_VIEW_H

#include "buf.h"
#include "prog_int.h"
#include "texanim/emit.h"

#define TA_RSL_VIEW_NAME 48

/* What ta_rsl_view_begin declared for ta_rsl_view_end. */
struct ta_rsl_view {
    char hit[TA_RSL_VIEW_NAME];    /* float, 1 where the ray meets the sphere, 0 where it
                                    * misses; "" when every ray hits (planes) */
    char nrm[3][TA_RSL_VIEW_NAME]; /* floats, the unit normal at the hit (spheres); "" for
                                    * planes, whose normal is (0, 0, 1) */
};

/* The view shader's statements before the texture: declares `point
 * <pname>` = the texture point (the reference camera ray's hit on the
 * scene's plane or sphere, the point ta_camera_ray gives, computed in
 * float) and what ta_rsl_view_end needs (hit flag, normal) into *v.
 * Identifiers come from `names`. Returns 0, or TA_ERR_INVAL (in err) for a
 * camera the reference renderer would refuse. */
int ta_rsl_view_begin(struct ta_buf *b, const struct ta_prog *p, struct ta_names *names,
                      const char *pname, struct ta_rsl_view *v, struct ta_error *err);

/* After the texture: Oi and Ci from the colour variable `color` (a color):
 * the background where the ray missed, Lambert lighting when the scene's
 * camera is lit, the colour otherwise. */
void ta_rsl_view_end(struct ta_buf *b, const struct ta_prog *p, const struct ta_rsl_view *v,
                     const char *color);

/* The RIB: a frame block for every frame (ep->frames, else the program's;
 * ntime of each frame as the reference renderer's), the screen window drawn
 * as a bilinear patch exactly on the screen window (so micropolygon
 * vertices are the pixel centres), shaded by PREFIX_view with "uniform
 * float ntime". Images BASENAME.NNNN.tif, float RGBA. */
int ta_rsl_view_rib(struct ta_buf *b, const struct ta_prog *p, const struct ta_emit_params *ep,
                    const char *prefix, struct ta_error *err);

#endif /* TA_RSL_VIEW_H */
