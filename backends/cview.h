/*
 * cview.h: the scene's view in a C-family shading language: the
 * statements that turn a shaded point or a pixel into the reference
 * renderer's texture point (lib/eval.c, ta_camera_ray and
 * ta_render_scene_rows: plane or sphere, orthographic or perspective), and
 * the lighting and background after the texture. RSL's view shader
 * (backends/rsl.c) and GLSL's fragment and Shadertoy forms
 * (backends/glsl.c) print it; the spelling comes from the language's
 * templates (vector constructor, components, literals).
 */
#ifndef TA_CVIEW_H
#define TA_CVIEW_H

#include "cfamily.h"

#define TA_CVIEW_NAME 48

/* Where the view window's coordinate comes from. */
struct ta_cview_src {
    /* An expression of the window point as a vector (RSL:
     * transform("shader", P) on the RIB's patch, see backends/rsl_view.c);
     * its x and y are read. NULL: from px and py. */
    const char *point;
    /* Otherwise expressions of the pixel coordinate, x to the right and y
     * up from the bottom-left corner, pixel centres at +0.5 (GLSL's
     * gl_FragCoord.x and .y), in an image of width x height pixels. */
    const char *px, *py;
    int width, height;
};

/* What ta_cview_begin declared for ta_cview_end. */
struct ta_cview {
    char hit[TA_CVIEW_NAME];    /* float, 1 where the ray meets the sphere, 0 where it
                                 * misses; "" when every ray hits (planes) */
    char nrm[3][TA_CVIEW_NAME]; /* floats, the unit normal at the hit (spheres); "" for
                                 * planes, whose normal is (0, 0, 1) */
};

/* 0, or TA_ERR_INVAL (in err) for a camera the reference renderer would
 * refuse. */
int ta_cview_check(const struct ta_prog *p, struct ta_error *err);

/* The statements before the texture (each indented by four spaces):
 * declares the vector `pname` = the texture point (the reference camera
 * ray's hit on the scene's plane or sphere, computed in float) and what
 * ta_cview_end needs (hit flag, normal) into *v. Identifiers come from
 * `names`. */
int ta_cview_begin(struct ta_buf *b, const struct ta_clang *L, const struct ta_prog *p,
                   struct ta_names *names, const char *pname, const struct ta_cview_src *src,
                   struct ta_cview *v, struct ta_error *err);

/* After the texture: statements `<lhs><value>;` where value is the
 * background where the ray missed (as `<ctor>(r, g, b)`), the Lambert-lit
 * colour when the scene's camera is lit, the colour variable `color`
 * otherwise. RSL: lhs "Ci = Os * ", ctor "color"; GLSL: a vec3 local. */
void ta_cview_end(struct ta_buf *b, const struct ta_clang *L, const struct ta_prog *p,
                  const struct ta_cview *v, const char *color, const char *lhs,
                  const char *ctor);

#endif /* TA_CVIEW_H */
