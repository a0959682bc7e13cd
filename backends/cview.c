/*
 * cview.c: the scene's view in a C-family shading language (cview.h).
 *
 * The window coordinate: from the language's point (RSL: the RIB's patch,
 * backends/rsl_view.c), or from the pixel coordinate (GLSL: gl_FragCoord),
 * the reference's pixel centre i + 0.5, j + 0.5 (j from the top) being
 * px = i + 0.5, py = height - (j + 0.5):
 *
 *   orthographic  the view window: x = x0 + px (x1 - x0) / W,
 *                 y = y0 + py (y1 - y0) / H (= y1 - (j + 0.5) (y1 - y0) / H);
 *   perspective   (2 px / W - 1, (2 py / H - 1) H / W), which times
 *                 tan(fov / 2) are the reference's ray direction (sx, sy,
 *                 -1) before normalising.
 *
 * From the window coordinate the shader does what ta_camera_ray
 * (lib/eval.c) does, in float, with the algebra rearranged so that float loses nothing the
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
 * The normal is hit / radius (planes: (0, 0, 1)). ta_cview_end lights
 * the colour as ta_render_scene_rows does, colour * (ambient + (1 - ambient)
 * max(0, N . L)) with L the normalised light, so no light source is
 * needed; a ray that misses the sphere gives the background (the texture
 * is still computed there, at a point on the sphere's outline plane, and
 * then not used).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cview.h"
#include "internal.h"

/* The printing context: the language and the buffer. */
struct vw {
    struct ta_buf *b;
    const struct ta_clang *L;
    const char *zero, *one; /* the literals 0 and 1 */
};

static void lit(struct vw *w, double v)
{
    ta_cprint_lit(w->L, w->b, v);
}

static void fresh(struct ta_names *n, const char *stem, char *out)
{
    ta_names_fresh(n, stem, out, TA_CVIEW_NAME);
}

/* A template with %0..%2 replaced by the given texts. */
static void fill(struct vw *w, const char *t, const char *const *a)
{
    for (; *t; t++) {
        if (t[0] == '%' && t[1] >= '0' && t[1] <= '2') {
            ta_buf_puts(w->b, a[t[1] - '0']);
            t++;
        } else {
            ta_buf_putc(w->b, *t);
        }
    }
}

/* Component k of the vector named v. */
static void comp(struct vw *w, const char *v, int k)
{
    static const enum ta_op op[3] = { TA_OP_VX, TA_OP_VY, TA_OP_VZ };
    const char *a[3] = { v, v, v };
    fill(w, ta_emitter_tmpl(w->L->e, op[k]), a);
}

/* "    <tvec> name = <VEC>(x, y, z);" */
static void vec_decl(struct vw *w, const char *name, const char *x, const char *y, const char *z)
{
    const char *a[3] = { x, y, z };
    ta_buf_printf(w->b, "    %s %s = ", w->L->tvec, name);
    fill(w, ta_emitter_tmpl(w->L->e, TA_OP_VEC), a);
    ta_buf_puts(w->b, ";\n");
}

static int finite3(const double v[3])
{
    return ta_isfinite(v[0]) && ta_isfinite(v[1]) && ta_isfinite(v[2]);
}

/* The cameras the reference renderer draws (the scene's own checks are
 * stricter); NaN fails every test. */
int ta_cview_check(const struct ta_prog *p, struct ta_error *err)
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
    if (!ta_isfinite(v->x0) || !ta_isfinite(v->x1) || !ta_isfinite(v->y0) ||
        !ta_isfinite(v->y1) || !(v->x0 < v->x1) || !(v->y0 < v->y1))
        return ta_fail(err, &p->log, TA_ERR_INVAL, "the program's view is not a window");
    return 0;
}

/* The window point W: the language's point, or from the pixel. */
static void window_point(struct vw *w, const struct ta_prog *p, const struct ta_cview_src *src,
                         struct ta_names *names, char *out)
{
    const struct ta_view *v = &p->settings.view;
    int persp = p->settings.camera.projection == TA_PROJ_PERSPECTIVE;
    double W = src->width, H = src->height;
    fresh(names, "w", out);
    if (src->point) {
        ta_buf_printf(w->b, "    %s %s = %s;\n", w->L->tvec, out, src->point);
        return;
    }
    ta_buf_printf(w->b, "    %s %s = ", w->L->tvec, out);
    {
        /* the constructor around two computed parts and 0 */
        const char *t = ta_emitter_tmpl(w->L->e, TA_OP_VEC);
        for (; *t; t++) {
            if (t[0] == '%' && t[1] >= '0' && t[1] <= '2') {
                int k = t[1] - '0';
                t++;
                if (k == 2) {
                    ta_buf_puts(w->b, w->zero);
                } else if (!persp) {
                    lit(w, k ? v->y0 : v->x0);
                    ta_buf_printf(w->b, " + %s * ", k ? src->py : src->px);
                    lit(w, k ? (v->y1 - v->y0) / H : (v->x1 - v->x0) / W);
                } else if (k == 0) {
                    ta_buf_printf(w->b, "%s * ", src->px);
                    lit(w, 2 / W);
                    ta_buf_printf(w->b, " - %s", w->one);
                } else {
                    ta_buf_printf(w->b, "(%s * ", src->py);
                    lit(w, 2 / H);
                    ta_buf_printf(w->b, " - %s) * ", w->one);
                    lit(w, H / W);
                }
            } else {
                ta_buf_putc(w->b, *t);
            }
        }
    }
    ta_buf_puts(w->b, ";\n");
}

static void persp_dir(struct vw *w, struct ta_names *names, const struct ta_camera *c,
                      const char *win, char *sx, char *sy)
{
    double tx = tan(c->fov * 3.141592653589793 / 360.0);
    fresh(names, "sx", sx);
    fresh(names, "sy", sy);
    ta_buf_printf(w->b, "    %s %s = ", w->L->tfloat, sx);
    comp(w, win, 0);
    ta_buf_puts(w->b, " * ");
    lit(w, tx);
    ta_buf_printf(w->b, ";\n    %s %s = ", w->L->tfloat, sy);
    comp(w, win, 1);
    ta_buf_puts(w->b, " * ");
    lit(w, tx);
    ta_buf_puts(w->b, ";\n");
}

/* A text that holds one literal (for the parts of a constructor). */
static void lit_text(const struct ta_clang *L, char *out, size_t size, double v)
{
    struct ta_buf t;
    ta_buf_init(&t);
    ta_cprint_lit(L, &t, v);
    snprintf(out, size, "%s", t.data ? t.data : "0");
    ta_buf_free(&t);
}

/* Component k of the vector named v, as text. */
static void comp_text(const struct ta_clang *L, const char *v, int k, char *out, size_t size)
{
    struct ta_buf t;
    struct vw w = { &t, L, "0", "1" };
    ta_buf_init(&t);
    comp(&w, v, k);
    snprintf(out, size, "%s", t.data ? t.data : "");
    ta_buf_free(&t);
}

int ta_cview_begin(struct ta_buf *b, const struct ta_clang *L, const struct ta_prog *p,
                   struct ta_names *names, const char *pname, const struct ta_cview_src *src,
                   struct ta_cview *v, struct ta_error *err)
{
    const struct ta_camera *c = &p->settings.camera;
    const double z = p->settings.view.z, D = c->distance, r = c->radius;
    char win[TA_CVIEW_NAME], sx[TA_CVIEW_NAME], sy[TA_CVIEW_NAME];
    char x[TA_CVIEW_NAME], y[TA_CVIEW_NAME], q[TA_CVIEW_NAME];
    char disc[TA_CVIEW_NAME], sq[TA_CVIEW_NAME], s[TA_CVIEW_NAME];
    char e0[256], e1[256], e2[320];
    const char *tf = L->tfloat;
    struct vw w = { b, L, L->float_lits ? "0.0" : "0", L->float_lits ? "1.0" : "1" };
    int persp = c->projection == TA_PROJ_PERSPECTIVE, k;
    int ret = ta_cview_check(p, err);
    v->hit[0] = 0;
    for (k = 0; k < 3; k++)
        v->nrm[k][0] = 0;
    if (ret < 0)
        return ret;
    if (!src->point && (src->width < 1 || src->height < 1))
        return ta_fail(err, &p->log, TA_ERR_RANGE, "the view needs an image size");
    if (c->kind == TA_CAMERA_PLANE && !persp) {
        char zt[40];
        ta_buf_puts(b, "    /* The reference camera: orthographic, down -z onto the plane z = ");
        ta_buf_num(b, z);
        ta_buf_puts(b, src->point ? ";\n     * P lies on the view window there: the texture point "
                                    "is P. */\n"
                                  : ";\n     * the texture point is the pixel centre on the view "
                                    "window. */\n");
        window_point(&w, p, src, names, win);
        comp_text(L, win, 0, e0, sizeof(e0));
        comp_text(L, win, 1, e1, sizeof(e1));
        lit_text(L, zt, sizeof(zt), z);
        vec_decl(&w, pname, e0, e1, zt);
        return 0;
    }
    if (c->kind == TA_CAMERA_PLANE) {
        char d[40];
        ta_buf_puts(b, "    /* The reference camera: perspective, eye (0, 0, ");
        ta_buf_num(b, z + D);
        ta_buf_puts(b, "), fov ");
        ta_buf_num(b, c->fov);
        ta_buf_puts(b, ", onto the plane z = ");
        ta_buf_num(b, z);
        ta_buf_puts(b, src->point ? ".\n     * P is" : ".\n     * W is");
        ta_buf_puts(b, " the window coordinate; the ray (sx, sy, -1) meets the plane "
                       "at\n     * distance D along -z. */\n");
        window_point(&w, p, src, names, win);
        persp_dir(&w, names, c, win, sx, sy);
        lit_text(L, d, sizeof(d), D);
        snprintf(e0, sizeof(e0), "%s * %s", d, sx);
        snprintf(e1, sizeof(e1), "%s * %s", d, sy);
        lit_text(L, e2, sizeof(e2), z);
        vec_decl(&w, pname, e0, e1, e2);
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
        window_point(&w, p, src, names, win);
        fresh(names, "x", x);
        fresh(names, "y", y);
        fresh(names, "disc", disc);
        fresh(names, "sq", sq);
        fresh(names, "z", q);
        fresh(names, "hit", v->hit);
        ta_buf_printf(b, "    %s %s = ", tf, x);
        comp(&w, win, 0);
        ta_buf_printf(b, ";\n    %s %s = ", tf, y);
        comp(&w, win, 1);
        ta_buf_puts(b, ";\n");
        /* r^2 as a float and the rest: for the usual windows x^2 + y^2 is exact
         * in float, and so is the difference near the outline (where sqrt
         * magnifies errors) */
        r2hi = (float)(r * r);
        r2lo = r * r - (double)r2hi;
        ta_buf_printf(b, "    %s %s = ", tf, disc);
        if (r2lo != 0)
            ta_buf_puts(b, "(");
        lit(&w, (double)r2hi);
        ta_buf_printf(b, " - (%s * %s + %s * %s)", x, x, y, y);
        if (r2lo != 0) {
            ta_buf_puts(b, ") + ");
            lit(&w, r2lo);
        }
        ta_buf_puts(b, ";\n");
        ta_buf_printf(b, "    %s %s = sqrt(max(%s, %s));\n", tf, sq, disc, w.zero);
        ta_buf_printf(b, "    %s %s = ", tf, q);
        lit(&w, oz);
        ta_buf_printf(b, " < %s ? -%s : %s;\n", sq, sq, sq);
        ta_buf_printf(b, "    %s %s = %s < %s ? %s : (", tf, v->hit, disc, w.zero, w.zero);
        lit(&w, oz);
        ta_buf_printf(b, " + %s < %s ? %s : %s);\n", sq, w.zero, w.zero, w.one);
        vec_decl(&w, pname, x, y, q);
    } else {
        double dd = D * D - r * r;
        char dt[40], r2t[40], ddt[40];
        lit_text(L, dt, sizeof(dt), D);
        lit_text(L, r2t, sizeof(r2t), r * r);
        lit_text(L, ddt, sizeof(ddt), dd);
        ta_buf_puts(b, "    /* The reference camera: perspective, eye (0, 0, ");
        ta_buf_num(b, D);
        ta_buf_puts(b, "), fov ");
        ta_buf_num(b, c->fov);
        ta_buf_puts(b, ", onto the sphere of radius ");
        ta_buf_num(b, r);
        ta_buf_puts(b, src->point ? ".\n     * P is" : ".\n     * W is");
        ta_buf_puts(b, " the window coordinate; along (sx, sy, -1), with q = sx^2 + "
                       "sy^2,\n     * (1 + q) s^2 - 2 D s + D^2 - r^2 = 0 and its discriminant "
                       "r^2 - q (D^2 - r^2)\n     * (a miss where negative); ");
        ta_buf_puts(b, dd >= 0 ? "the eye is outside: the nearer root\n"
                                 "     * s = (D^2 - r^2) / (D + sqrt), z = (D sqrt + r^2) / "
                                 "(D + sqrt). */\n"
                               : "the eye is inside: the farther root\n"
                                 "     * s = (D + sqrt) / (1 + q), z = (D q - sqrt) / (1 + q). */\n");
        window_point(&w, p, src, names, win);
        persp_dir(&w, names, c, win, sx, sy);
        fresh(names, "q", q);
        fresh(names, "disc", disc);
        fresh(names, "sq", sq);
        fresh(names, "s", s);
        fresh(names, "hit", v->hit);
        ta_buf_printf(b, "    %s %s = %s * %s + %s * %s;\n", tf, q, sx, sx, sy, sy);
        ta_buf_printf(b, "    %s %s = %s - %s * %s;\n", tf, disc, r2t, q, ddt);
        ta_buf_printf(b, "    %s %s = sqrt(max(%s, %s));\n", tf, sq, disc, w.zero);
        snprintf(e0, sizeof(e0), "%s * %s", s, sx);
        snprintf(e1, sizeof(e1), "%s * %s", s, sy);
        if (dd >= 0) {
            ta_buf_printf(b, "    %s %s = %s / (%s + %s);\n", tf, s, ddt, dt, sq);
            snprintf(e2, sizeof(e2), "(%s * %s + %s) / (%s + %s)", dt, sq, r2t, dt, sq);
        } else {
            ta_buf_printf(b, "    %s %s = (%s + %s) / (%s + %s);\n", tf, s, dt, sq, w.one, q);
            snprintf(e2, sizeof(e2), "(%s * %s - %s) / (%s + %s)", dt, q, sq, w.one, q);
        }
        vec_decl(&w, pname, e0, e1, e2);
        ta_buf_printf(b, "    %s %s = %s < %s ? %s : %s;\n", tf, v->hit, disc, w.zero, w.zero,
                      w.one);
    }
    {
        static const char *const stem[3] = { "nx", "ny", "nz" };
        for (k = 0; k < 3; k++) {
            fresh(names, stem[k], v->nrm[k]);
            ta_buf_printf(b, "    %s %s = ", tf, v->nrm[k]);
            comp(&w, pname, k);
            ta_buf_puts(b, " / ");
            lit(&w, r);
            ta_buf_puts(b, ";\n");
        }
    }
    return 0;
}

void ta_cview_end(struct ta_buf *b, const struct ta_clang *L, const struct ta_prog *p,
                  const struct ta_cview *v, const char *color, const char *lhs,
                  const char *ctor)
{
    const struct ta_camera *c = &p->settings.camera;
    const char *ind = v->hit[0] ? "        " : "    ";
    struct vw w = { b, L, L->float_lits ? "0.0" : "0", L->float_lits ? "1.0" : "1" };
    double Ld[3] = { 0, 0, 0 };
    int k;
    if (c->lit) {
        double ll = sqrt(c->light[0] * c->light[0] + c->light[1] * c->light[1] +
                         c->light[2] * c->light[2]);
        for (k = 0; k < 3; k++)
            Ld[k] = c->light[k] / ll;
    }
    if (v->hit[0])
        ta_buf_printf(b, "    if (%s > 0.5) {\n", v->hit);
    if (!c->lit) {
        ta_buf_printf(b, "%s%s%s;\n", ind, lhs, color);
    } else if (!v->nrm[0][0]) {
        /* a plane: N . L is the light's z, the factor a constant */
        double f = c->ambient + (1 - c->ambient) * (Ld[2] > 0 ? Ld[2] : 0);
        ta_buf_printf(b, "%s/* Lambert: ambient + (1 - ambient) max(0, N . L), N = (0, 0, 1) */\n",
                      ind);
        ta_buf_printf(b, "%s%s(%s * ", ind, lhs, color);
        lit(&w, f);
        ta_buf_puts(b, ");\n");
    } else {
        ta_buf_printf(b, "%s/* Lambert: ambient + (1 - ambient) max(0, N . L) */\n", ind);
        ta_buf_printf(b, "%s%s(%s * (", ind, lhs, color);
        lit(&w, c->ambient);
        ta_buf_puts(b, " + ");
        lit(&w, 1 - c->ambient);
        ta_buf_printf(b, " * max(%s, ", w.zero);
        for (k = 0; k < 3; k++) {
            if (k)
                ta_buf_puts(b, " + ");
            ta_buf_printf(b, "%s * ", v->nrm[k]);
            lit(&w, Ld[k]);
        }
        ta_buf_puts(b, ")));\n");
    }
    if (v->hit[0]) {
        ta_buf_printf(b, "    } else {\n        %s%s(", lhs, ctor);
        for (k = 0; k < 3; k++) {
            if (k)
                ta_buf_puts(b, ", ");
            lit(&w, c->background[k]);
        }
        ta_buf_puts(b, ");\n    }\n");
    }
}
