/*
 * rsl_view.c: the RIB of the RSL backend, which renders its view shader.
 *
 * The RIB's own camera is always orthographic and looks at one bilinear
 * patch laid exactly on its screen window: with the sizes of REFERENCE §9
 * (64, 128, 256, ...) the micropolygon vertices Aqsis shades are then the
 * pixel centres. What the patch's point P means is the view shader's
 * business (PREFIX_view):
 *
 *   orthographic  the screen window is the view window and the patch lies
 *                 on z = view.z: P = (px, py, view.z), the pixel centre of
 *                 the reference, x = x0 + (i + 0.5) (x1 - x0) / W and
 *                 y = y1 - (j + 0.5) (y1 - y0) / H;
 *   perspective   the screen window is [-1,1] x [-H/W, H/W]: P's x and y
 *                 are (2 (i + 0.5) / W - 1, (1 - 2 (j + 0.5) / H) H / W),
 *                 which times tan(fov / 2) are the reference's ray
 *                 direction (sx, sy, -1) before normalising.
 *
 * From there the shader follows the reference camera (backends/cview.c).
 */
#include <math.h>
#include <stdio.h>

#include "internal.h"
#include "cview.h"
#include "rsl_view.h"

/* ------------------------------------------------------------------ */
/* The RIB. */

static double frame_time(int i, int frames, int loop)
{
    if (loop)
        return (double)i / frames;
    return frames > 1 ? (double)i / (frames - 1) : 0.0;
}

static void nums(struct ta_buf *b, const double *v, int n, const char *sep)
{
    int k;
    for (k = 0; k < n; k++) {
        if (k)
            ta_buf_puts(b, sep);
        ta_buf_num(b, v[k]);
    }
}

int ta_rsl_view_rib(struct ta_buf *b, const struct ta_prog *p, const struct ta_emit_params *ep,
                    const char *prefix, struct ta_error *err)
{
    const struct ta_scene_settings *st = &p->settings;
    const struct ta_view *v = &st->view;
    const char *base = ep->basename ? ep->basename : "texanim";
    int w = ep->width ? ep->width : st->width;
    int h = ep->height ? ep->height : st->height;
    int frames = ep->frames ? ep->frames : st->frames;
    int persp = st->camera.projection == TA_PROJ_PERSPECTIVE, i;
    double win[4], corner[12], d;
    int ret = ta_cview_check(p, err);
    if (ret < 0)
        return ret; /* the view shader would refuse it */
    if (w < 1 || h < 1 || frames < 1 || w > TA_MAX_IMAGE_SIZE || h > TA_MAX_IMAGE_SIZE ||
        frames > TA_MAX_FRAMES)
        return ta_fail(err, &p->log, TA_ERR_RANGE, "image size or frame count out of range");
    if (persp) {
        /* the window coordinate of the view shader (see the top of this file) */
        win[0] = -1;
        win[1] = 1;
        win[2] = -(double)h / w;
        win[3] = (double)h / w;
    } else {
        win[0] = v->x0;
        win[1] = v->x1;
        win[2] = v->y0;
        win[3] = v->y1;
    }
    /* u along +x, v from the top row down */
    for (i = 0; i < 4; i++) {
        corner[3 * i] = win[i & 1];
        corner[3 * i + 1] = win[i < 2 ? 3 : 2];
        corner[3 * i + 2] = v->z;
    }
    /* Camera space is left-handed, looking down +z: world (x, y, z) maps to
     * camera (x, y, d - z), so the plane z = view.z lies at depth 1 and world
     * x and y are screen x and y, unflipped. */
    d = v->z + 1;
    ta_buf_printf(b,
                  "##RenderMan RIB\n"
                  "# texanim: %d frame%s of %d x %d, the scene's %s %s camera%s, shader %s_view\n"
                  "# (compile the view part, %s_view.sl, to %s_view.slx first). The\n"
                  "# patch is exactly the screen window, so the pixel centres are the micropolygon\n"
                  "# vertices; the view shader casts the reference camera's ray from each one%s.\n",
                  frames, frames == 1 ? "" : "s", w, h,
                  persp ? "perspective" : "orthographic",
                  st->camera.kind == TA_CAMERA_SPHERE ? "sphere" : "plane",
                  st->camera.lit ? " (lit)" : "", prefix, base, prefix,
                  st->camera.lit ? " and lights\n# the hit itself (Lambert): no light sources" : "");
    ta_buf_puts(b, "Option \"searchpath\" \"shader\" [\".:&\"]\n"
                   "Declare \"ntime\" \"uniform float\"\n");
    for (i = 0; i < frames; i++) {
        ta_buf_printf(b, "FrameBegin %d\n", i);
        ta_buf_printf(b, "    Display \"%s.%04d.tif\" \"file\" \"rgba\"\n", base, i);
        ta_buf_printf(b, "    Format %d %d 1\n", w, h);
        ta_buf_puts(b, "    PixelSamples 1 1\n"
                       "    PixelFilter \"box\" 1 1\n"
                       "    Hider \"hidden\" \"jitter\" [0]\n"
                       "    Quantize \"rgba\" 0 0 0 0\n"
                       "    Projection \"orthographic\"\n"
                       "    ScreenWindow ");
        nums(b, win, 4, " ");
        ta_buf_puts(b, "\n    Translate 0 0 ");
        ta_buf_num(b, d);
        ta_buf_puts(b, "\n    Scale 1 1 -1\n    WorldBegin\n"
                       "        ShadingRate 0.25\n"
                       "        ShadingInterpolation \"smooth\"\n"
                       "        Color [1 1 1]\n"
                       "        Opacity [1 1 1]\n");
        ta_buf_printf(b, "        Surface \"%s_view\" \"uniform float ntime\" [", prefix);
        ta_buf_num(b, frame_time(i, frames, st->loop));
        ta_buf_puts(b, "]\n        Patch \"bilinear\" \"P\" [");
        nums(b, corner, 3, " ");
        ta_buf_puts(b, "  ");
        nums(b, corner + 3, 3, " ");
        ta_buf_puts(b, "  ");
        nums(b, corner + 6, 3, " ");
        ta_buf_puts(b, "  ");
        nums(b, corner + 9, 3, " ");
        ta_buf_puts(b, "]\n    WorldEnd\nFrameEnd\n");
    }
    return 0;
}
