/*
 * rsl_view.c: the RSL backend's view shader statements and its RIB.
 *
 * The RIB's own camera is always orthographic and looks at one bilinear
 * patch laid exactly on its screen window: with the sizes of REFERENCE §9
 * (64, 128, 256, ...) the micropolygon vertices Aqsis shades are then the
 * pixel centres. What the patch's point P means is the view shader's
 * business (PREFIX_view, begun by ta_rsl_view_begin):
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
 * From there the shader does what ta_camera_ray (lib/eval.c) does, in
 * float, with the algebra rearranged so that float loses nothing the
 * double reference keeps:
 *
 *   plane, orthographic  the hit is P itself;
 *   plane, perspective   eye (0, 0, z + D): the hit is (D sx, D sy, z) (the
 *                        reference's t = D |(sx, sy, -1)| times the
 *                        normalised direction);
 *   sphere, orthographic origin (x, y, oz = z + D), direction -z: the
 *                        reference's b^2 - c is r^2 - x^2 - y^2 (exact in
 *                        float for the usual windows, with r^2 as a float
 *                        plus the rest, where the literal form would cancel
 *                        oz^2); the nearer root t = oz - sqrt
 *                        unless it is behind the origin (eye inside: the
 *                        farther one, oz + sqrt), a miss when that is behind
 *                        too; the hit's z is +-sqrt;
 *   sphere, perspective  eye (0, 0, D), unnormalised direction e = (sx, sy,
 *                        -1), q = sx^2 + sy^2: |o + s e|^2 = r^2 has
 *                        (1 + q) s^2 - 2 D s + (D^2 - r^2) = 0, whose
 *                        discriminant r^2 - q (D^2 - r^2) is (1 + q) times
 *                        the reference's b^2 - c (a miss where negative);
 *                        with the eye outside (D >= r) the nearer root
 *                        s = (D^2 - r^2) / (D + sqrt), hit z = D - s =
 *                        (D sqrt + r^2) / (D + sqrt) (no cancellation); with
 *                        the eye inside the reference's nearer root is behind
 *                        the eye for every ray and it takes the farther,
 *                        s = (D + sqrt) / (1 + q), z = (D q - sqrt) / (1 + q).
 *
 * The normal is hit / radius (planes: (0, 0, 1)). ta_rsl_view_end lights
 * the colour as ta_render_scene_rows does, colour * (ambient + (1 - ambient)
 * max(0, N . L)) with L the normalised light, so the RIB needs no light
 * sources; a ray that misses the sphere gives the background (the texture
 * is still computed there, at a point on the sphere's outline plane, and
 * then not used).
 */
#include <math.h>
#include <stdio.h>

#include "internal.h"
#include "rsl_view.h"

/* A literal: negative numbers in parentheses, so a literal is an atom. */
static void lit(struct ta_buf *b, double v)
{
    if (v < 0) {
        ta_buf_puts(b, "(");
        ta_buf_num(b, v);
        ta_buf_puts(b, ")");
    } else {
        ta_buf_num(b, v == 0 ? 0.0 : v); /* no "-0" */
    }
}

static void fresh(struct ta_names *n, const char *stem, char *out)
{
    ta_names_fresh(n, stem, out, TA_RSL_VIEW_NAME);
}

static int finite3(const double v[3])
{
    return ta_isfinite(v[0]) && ta_isfinite(v[1]) && ta_isfinite(v[2]);
}

/* The cameras the reference renderer draws (the scene's own checks are
 * stricter); NaN fails every test. */
static int check_camera(const struct ta_prog *p, struct ta_error *err)
{
    const struct ta_camera *c = &p->settings.camera;
    const struct ta_view *v = &p->settings.view;
    if ((c->kind != TA_CAMERA_PLANE && c->kind != TA_CAMERA_SPHERE) ||
        (c->projection != TA_PROJ_ORTHOGRAPHIC && c->projection != TA_PROJ_PERSPECTIVE))
        return ta_fail(err, &p->log, TA_ERR_INVAL, "unknown camera kind or projection");
    if (!ta_isfinite(v->z) || !(c->distance > 0 && ta_isfinite(c->distance)))
        return ta_fail(err, &p->log, TA_ERR_INVAL,
                       "the camera needs a finite view z and a distance > 0");
    if (c->kind == TA_CAMERA_SPHERE && !(c->radius > 0 && ta_isfinite(c->radius)))
        return ta_fail(err, &p->log, TA_ERR_INVAL, "the sphere camera needs a radius > 0");
    if (c->projection == TA_PROJ_PERSPECTIVE && !(c->fov > 0 && c->fov < 180))
        return ta_fail(err, &p->log, TA_ERR_INVAL,
                       "the perspective camera needs 0 < fov < 180");
    if (c->lit) {
        double ll = sqrt(c->light[0] * c->light[0] + c->light[1] * c->light[1] +
                         c->light[2] * c->light[2]);
        if (!(ll > 0) || !ta_isfinite(ll) || !ta_isfinite(c->ambient))
            return ta_fail(err, &p->log, TA_ERR_INVAL,
                           "the lit camera needs a non-zero light direction");
    }
    if (c->kind == TA_CAMERA_SPHERE && !finite3(c->background))
        return ta_fail(err, &p->log, TA_ERR_INVAL, "the background is not finite");
    return 0;
}

/* "point W = transform("shader", P);" and, for perspective, the ray
 * direction's sx and sy. */
static void window_point(struct ta_buf *b, struct ta_names *names, char *w)
{
    fresh(names, "w", w);
    ta_buf_printf(b, "    point %s = transform(\"shader\", P);\n", w);
}

static void persp_dir(struct ta_buf *b, struct ta_names *names, const struct ta_camera *c,
                      const char *w, char *sx, char *sy)
{
    double tx = tan(c->fov * 3.141592653589793 / 360.0);
    fresh(names, "sx", sx);
    fresh(names, "sy", sy);
    ta_buf_printf(b, "    float %s = xcomp(%s) * ", sx, w);
    lit(b, tx);
    ta_buf_printf(b, ";\n    float %s = ycomp(%s) * ", sy, w);
    lit(b, tx);
    ta_buf_puts(b, ";\n");
}

int ta_rsl_view_begin(struct ta_buf *b, const struct ta_prog *p, struct ta_names *names,
                      const char *pname, struct ta_rsl_view *v, struct ta_error *err)
{
    const struct ta_camera *c = &p->settings.camera;
    const double z = p->settings.view.z, D = c->distance, r = c->radius;
    char w[TA_RSL_VIEW_NAME], sx[TA_RSL_VIEW_NAME], sy[TA_RSL_VIEW_NAME];
    char x[TA_RSL_VIEW_NAME], y[TA_RSL_VIEW_NAME], q[TA_RSL_VIEW_NAME];
    char disc[TA_RSL_VIEW_NAME], sq[TA_RSL_VIEW_NAME], s[TA_RSL_VIEW_NAME];
    int persp = c->projection == TA_PROJ_PERSPECTIVE, k;
    int ret = check_camera(p, err);
    v->hit[0] = 0;
    for (k = 0; k < 3; k++)
        v->nrm[k][0] = 0;
    if (ret < 0)
        return ret;
    if (c->kind == TA_CAMERA_PLANE && !persp) {
        ta_buf_puts(b, "    /* The reference camera: orthographic, down -z onto the plane z = ");
        ta_buf_num(b, z);
        ta_buf_puts(b, ";\n     * P lies on the view window there: the texture point is P. */\n");
        window_point(b, names, w);
        ta_buf_printf(b, "    point %s = point(xcomp(%s), ycomp(%s), ", pname, w, w);
        lit(b, z);
        ta_buf_puts(b, ");\n");
        return 0;
    }
    if (c->kind == TA_CAMERA_PLANE) {
        ta_buf_puts(b, "    /* The reference camera: perspective, eye (0, 0, ");
        ta_buf_num(b, z + D);
        ta_buf_puts(b, "), fov ");
        ta_buf_num(b, c->fov);
        ta_buf_puts(b, ", onto the plane z = ");
        ta_buf_num(b, z);
        ta_buf_puts(b, ".\n     * P is the window coordinate; the ray (sx, sy, -1) meets the plane "
                       "at\n     * distance D along -z. */\n");
        window_point(b, names, w);
        persp_dir(b, names, c, w, sx, sy);
        ta_buf_printf(b, "    point %s = point(", pname);
        lit(b, D);
        ta_buf_printf(b, " * %s, ", sx);
        lit(b, D);
        ta_buf_printf(b, " * %s, ", sy);
        lit(b, z);
        ta_buf_puts(b, ");\n");
        return 0;
    }
    if (!persp) {
        double oz = z + D, r2lo;
        float r2hi;
        ta_buf_puts(b, "    /* The reference camera: orthographic, down -z from z = ");
        ta_buf_num(b, oz);
        ta_buf_puts(b, " onto the sphere of radius ");
        ta_buf_num(b, r);
        ta_buf_puts(b, ".\n     * b^2 - c = r^2 - x^2 - y^2; the nearer root oz - sqrt if it is "
                       "not\n     * behind the origin, else the farther oz + sqrt, else a miss. */\n");
        window_point(b, names, w);
        fresh(names, "x", x);
        fresh(names, "y", y);
        fresh(names, "disc", disc);
        fresh(names, "sq", sq);
        fresh(names, "z", q);
        fresh(names, "hit", v->hit);
        ta_buf_printf(b, "    float %s = xcomp(%s);\n    float %s = ycomp(%s);\n", x, w, y, w);
        /* r^2 as a float and the rest: for the usual windows x^2 + y^2 is exact
         * in float, and so is the difference near the outline (where sqrt
         * magnifies errors) */
        r2hi = (float)(r * r);
        r2lo = r * r - (double)r2hi;
        ta_buf_printf(b, "    float %s = ", disc);
        if (r2lo != 0)
            ta_buf_puts(b, "(");
        lit(b, (double)r2hi);
        ta_buf_printf(b, " - (%s * %s + %s * %s)", x, x, y, y);
        if (r2lo != 0) {
            ta_buf_puts(b, ") + ");
            lit(b, r2lo);
        }
        ta_buf_puts(b, ";\n");
        ta_buf_printf(b, "    float %s = sqrt(max(%s, 0));\n", sq, disc);
        ta_buf_printf(b, "    float %s = ", q);
        lit(b, oz);
        ta_buf_printf(b, " < %s ? -%s : %s;\n", sq, sq, sq);
        ta_buf_printf(b, "    float %s = %s < 0 ? 0 : (", v->hit, disc);
        lit(b, oz);
        ta_buf_printf(b, " + %s < 0 ? 0 : 1);\n", sq);
        ta_buf_printf(b, "    point %s = point(%s, %s, %s);\n", pname, x, y, q);
    } else {
        double dd = D * D - r * r;
        ta_buf_puts(b, "    /* The reference camera: perspective, eye (0, 0, ");
        ta_buf_num(b, D);
        ta_buf_puts(b, "), fov ");
        ta_buf_num(b, c->fov);
        ta_buf_puts(b, ", onto the sphere of radius ");
        ta_buf_num(b, r);
        ta_buf_puts(b, ".\n     * P is the window coordinate; along (sx, sy, -1), with q = sx^2 + "
                       "sy^2,\n     * (1 + q) s^2 - 2 D s + D^2 - r^2 = 0 and its discriminant "
                       "r^2 - q (D^2 - r^2)\n     * (a miss where negative); ");
        ta_buf_puts(b, dd >= 0 ? "the eye is outside: the nearer root\n"
                                 "     * s = (D^2 - r^2) / (D + sqrt), z = (D sqrt + r^2) / "
                                 "(D + sqrt). */\n"
                               : "the eye is inside: the farther root\n"
                                 "     * s = (D + sqrt) / (1 + q), z = (D q - sqrt) / (1 + q). */\n");
        window_point(b, names, w);
        persp_dir(b, names, c, w, sx, sy);
        fresh(names, "q", q);
        fresh(names, "disc", disc);
        fresh(names, "sq", sq);
        fresh(names, "s", s);
        fresh(names, "hit", v->hit);
        ta_buf_printf(b, "    float %s = %s * %s + %s * %s;\n", q, sx, sx, sy, sy);
        ta_buf_printf(b, "    float %s = ", disc);
        lit(b, r * r);
        ta_buf_printf(b, " - %s * ", q);
        lit(b, dd);
        ta_buf_printf(b, ";\n    float %s = sqrt(max(%s, 0));\n", sq, disc);
        if (dd >= 0) {
            ta_buf_printf(b, "    float %s = ", s);
            lit(b, dd);
            ta_buf_puts(b, " / (");
            lit(b, D);
            ta_buf_printf(b, " + %s);\n", sq);
            ta_buf_printf(b, "    point %s = point(%s * %s, %s * %s, (", pname, s, sx, s, sy);
            lit(b, D);
            ta_buf_printf(b, " * %s + ", sq);
            lit(b, r * r);
            ta_buf_puts(b, ") / (");
            lit(b, D);
            ta_buf_printf(b, " + %s));\n", sq);
        } else {
            ta_buf_printf(b, "    float %s = (", s);
            lit(b, D);
            ta_buf_printf(b, " + %s) / (1 + %s);\n", sq, q);
            ta_buf_printf(b, "    point %s = point(%s * %s, %s * %s, (", pname, s, sx, s, sy);
            lit(b, D);
            ta_buf_printf(b, " * %s - %s) / (1 + %s));\n", q, sq, q);
        }
        ta_buf_printf(b, "    float %s = %s < 0 ? 0 : 1;\n", v->hit, disc);
    }
    {
        static const char *const comp[3] = { "xcomp", "ycomp", "zcomp" };
        static const char *const stem[3] = { "nx", "ny", "nz" };
        for (k = 0; k < 3; k++) {
            fresh(names, stem[k], v->nrm[k]);
            ta_buf_printf(b, "    float %s = %s(%s) / ", v->nrm[k], comp[k], pname);
            lit(b, r);
            ta_buf_puts(b, ";\n");
        }
    }
    return 0;
}

void ta_rsl_view_end(struct ta_buf *b, const struct ta_prog *p, const struct ta_rsl_view *v,
                     const char *color)
{
    const struct ta_camera *c = &p->settings.camera;
    const char *ind = v->hit[0] ? "        " : "    ";
    double L[3] = { 0, 0, 0 };
    int k;
    if (c->lit) {
        double ll = sqrt(c->light[0] * c->light[0] + c->light[1] * c->light[1] +
                         c->light[2] * c->light[2]);
        for (k = 0; k < 3; k++)
            L[k] = c->light[k] / ll;
    }
    ta_buf_puts(b, "    Oi = Os;\n");
    if (v->hit[0])
        ta_buf_printf(b, "    if (%s > 0.5) {\n", v->hit);
    if (!c->lit) {
        ta_buf_printf(b, "%sCi = Os * %s;\n", ind, color);
    } else if (!v->nrm[0][0]) {
        /* a plane: N . L is the light's z, the factor a constant */
        double f = c->ambient + (1 - c->ambient) * (L[2] > 0 ? L[2] : 0);
        ta_buf_printf(b, "%s/* Lambert: ambient + (1 - ambient) max(0, N . L), N = (0, 0, 1) */\n",
                      ind);
        ta_buf_printf(b, "%sCi = Os * (%s * ", ind, color);
        lit(b, f);
        ta_buf_puts(b, ");\n");
    } else {
        ta_buf_printf(b, "%s/* Lambert: ambient + (1 - ambient) max(0, N . L) */\n", ind);
        ta_buf_printf(b, "%sCi = Os * (%s * (", ind, color);
        lit(b, c->ambient);
        ta_buf_puts(b, " + ");
        lit(b, 1 - c->ambient);
        ta_buf_puts(b, " * max(0, ");
        for (k = 0; k < 3; k++) {
            if (k)
                ta_buf_puts(b, " + ");
            ta_buf_printf(b, "%s * ", v->nrm[k]);
            lit(b, L[k]);
        }
        ta_buf_puts(b, ")));\n");
    }
    if (v->hit[0]) {
        ta_buf_puts(b, "    } else {\n        Ci = Os * color(");
        for (k = 0; k < 3; k++) {
            if (k)
                ta_buf_puts(b, ", ");
            lit(b, c->background[k]);
        }
        ta_buf_puts(b, ");\n    }\n");
    }
}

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
    int ret = check_camera(p, err);
    if (ret < 0)
        return ret; /* the view shader would refuse it */
    if (w < 1 || h < 1 || frames < 1 || w > TA_MAX_IMAGE_SIZE || h > TA_MAX_IMAGE_SIZE ||
        frames > TA_MAX_FRAMES)
        return ta_fail(err, &p->log, TA_ERR_RANGE, "image size or frame count out of range");
    if (!ta_isfinite(v->x0) || !ta_isfinite(v->x1) || !ta_isfinite(v->y0) ||
        !ta_isfinite(v->y1) || !ta_isfinite(v->z) || !(v->x0 < v->x1) || !(v->y0 < v->y1))
        return ta_fail(err, &p->log, TA_ERR_INVAL, "the program's view is not a window");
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
