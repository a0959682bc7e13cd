/*
 * pov.c: the POV-Ray 3.7 SDL backend: its parts, the scene and the INI.
 * The texture's functions are backends/pov_func.c.
 *
 * Parts:
 *   scene      a complete scene: #version, assumed_gamma 1, the include text
 *              and the C reference renderer's camera (ta_camera_ray() in
 *              lib/eval.c), so POV-Ray traces the same rays through the same
 *              pixel centres; POV-Ray's ray for pixel (i, j) of W x H starts
 *              at location + a right + b up (orthographic) or goes along
 *              normalise(direction + a right + b up) (perspective), with
 *              a = (i + 0.5)/W - 0.5 and b = 0.5 - (j + 0.5)/H:
 *              - orthographic: location at the window's centre, right and up
 *                the window's width and height, direction -z, so the rays go
 *                through x0 + (i + 0.5)(x1 - x0)/W, y1 - (j + 0.5)(y1 - y0)/H;
 *              - perspective: the eye at (0, 0, (plane ? view.z : 0) +
 *                distance), direction -z, right 2 tan(fov/2) x, up
 *                2 tan(fov/2) (H/W) y (no `angle`);
 *              the object is the plane z = view.z or a sphere of `radius` at
 *              the origin, the texture is evaluated at the hit point (object
 *              space = world space) and `background` shows where the sphere
 *              is missed. Unlit: finish { ambient 1 diffuse 0 }, no light,
 *              so a pixel is the pigment's colour. Lit: finish { ambient A
 *              diffuse 1 - A }, brilliance 1, no specular or phong,
 *              ambient_light 1 and one parallel shadowless light of colour 1
 *              along L, so a pixel is colour * (A + (1 - A) max(0, N.L)) as in
 *              the reference (POV-Ray adds nothing for N.L < 1e-10 and keeps
 *              colours in single precision: within one 16-bit step);
 *   include    the texture for the user's own scenes, inside an include
 *              guard (PREFIX__inc): the macros PREFIX_pigment(T),
 *              PREFIX_normal(T), PREFIX_transmit(T), PREFIX_density(T) and
 *              PREFIX_function(T, C), which build it at time T, and the
 *              functions PREFIX_value/_r/_g/_b(x,y,z) at the time of the
 *              #include (backends/pov_func.c; before, PREFIX_pigment and
 *              PREFIX_normal were objects declared at that time, so one
 *              include showed one time);
 *   animation  the scene reading ntime from `clock`, one for every frame;
 *   ini        the settings of that clock-driven animation.
 *
 * Time: a time-folded program contains no time at all. Otherwise the
 * uniform values (everything that depends on time only) are #local floats
 * of the include's macro PREFIX__at(T, K), computed from its argument
 * whenever it is called, with the functions that read them: the scene
 * passes `clock` in the animation and otherwise the scene's `ntime` (0
 * when it declares none); the include's own PREFIX_value/_r/_g/_b take
 * `clock` with option clock, else `ntime` as declared before the #include
 * (0 if not). The only place where the order of ntime and #include
 * matters is those four functions.
 *
 * Pigment: POV-Ray wraps function-pattern values outside [0,1] (and maps
 * through fmod(v, 1.00001)), so each channel is clamped to [0,1] inside
 * its function and the three channels are averaged from pigments with the
 * colour maps [0 rgb 0][1 rgb <3,0,0>] etc.: a channel of exactly 0 or 1
 * comes out exactly (colours are single precision in POV-Ray). The
 * normal's function is the value clamped the same way (wrapped, it drew
 * false cliffs where the value leaves [0,1]). Option color-map evaluates
 * the value once per point under a color_map along the palette spline
 * instead (backends/pov_func.c).
 *
 * The text contains no #fopen/#read/#write, and no #include but
 * "functions.inc" in native mode; the only file names are in the INI.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "pov.h"

/* ------------------------------------------------------------------------
 * Reserved words: the keywords of POV-Ray 3.7 and its predeclared
 * identifiers. Emitted identifiers are PREFIX_stemN or PREFIX_<output>.
 */
static const char *const pov_reserved[] = {
    "aa_level", "aa_threshold", "abs", "absorption", "accuracy", "acos", "acosh", "adaptive",
    "adc_bailout", "agate", "agate_turb", "albedo", "all", "all_intersections", "alpha",
    "altitude", "always_sample", "ambient", "ambient_light", "angle", "anisotropy", "aperture",
    "append", "arc_angle", "area_illumination", "area_light", "array", "asc", "ascii", "asin",
    "asinh", "assumed_gamma", "atan", "atan2", "atanh", "autostop", "average", "b_spline",
    "background", "bezier_spline", "bicubic_patch", "bitwise_and", "bitwise_or", "bitwise_xor",
    "black_hole", "blob", "blue", "blur_samples", "bmp", "bokeh", "bounded_by", "box", "boxed",
    "bozo", "break", "brick", "brick_size", "brilliance", "bump_map", "bump_size", "bumps",
    "camera", "case", "caustics", "ceil", "cells", "charset", "checker", "chr", "clipped_by",
    "clock", "clock_delta", "clock_on", "collect", "color", "color_map", "colour", "colour_map",
    "component", "composite", "concat", "cone", "confidence", "conic_sweep", "conserve_energy",
    "control0", "control1", "cos", "cosh", "crackle", "crand", "cube", "cubic", "cubic_spline",
    "cubic_wave", "cutaway_textures", "cylinder", "cylindrical", "datetime", "debug", "declare",
    "default", "defined", "degrees", "density", "density_file", "density_map", "dents",
    "deprecated", "df3", "difference", "diffuse", "dimension_size", "dimensions", "direction",
    "disc", "dispersion", "dispersion_samples", "dist_exp", "distance", "div",
    "double_illuminate", "dtag", "eccentricity", "else", "elseif", "emission", "end", "error",
    "evaluate", "exp", "expand_thresholds", "exponent", "exr", "exterior", "extinction",
    "f_noise_generator", "face_indices", "facets", "fade_color", "fade_colour", "fade_distance",
    "fade_power", "falloff", "falloff_angle", "false", "fclose", "file_exists", "filter",
    "final_clock", "final_frame", "finish", "fisheye", "flatness", "flip", "floor",
    "focal_point", "fog", "fog_alt", "fog_offset", "fog_type", "fopen", "for", "form",
    "frame_number", "frequency", "fresnel", "function", "gamma", "gather", "gif", "global",
    "global_lights", "global_settings", "gradient", "granite", "gray", "gray_threshold",
    "green", "hdr", "height_field", "hexagon", "hf_gray_16", "hierarchy", "hollow",
    "hypercomplex", "if", "ifdef", "iff", "ifndef", "image_height", "image_map",
    "image_pattern", "image_width", "importance", "include", "initial_clock", "initial_frame",
    "input_file_name", "inside", "inside_vector", "int", "interior", "interior_texture",
    "internal", "interpolate", "intersection", "intervals", "inverse", "ior", "irid",
    "irid_wavelength", "isosurface", "jitter", "jpeg", "julia", "julia_fractal", "lambda",
    "lathe", "leopard", "light_group", "light_source", "linear_spline", "linear_sweep", "ln",
    "load_file", "local", "location", "log", "look_at", "looks_like", "low_error_factor",
    "macro", "magnet", "major_radius", "mandel", "map_type", "marble", "material",
    "material_map", "matrix", "max", "max_extent", "max_gradient", "max_intersections",
    "max_iteration", "max_sample", "max_trace", "max_trace_level", "media",
    "media_attenuation", "media_interaction", "merge", "mesh", "mesh2", "mesh_camera",
    "metallic", "method", "min", "minimum_reuse", "mm_per_unit", "mod", "mortar",
    "natural_spline", "nearest_count", "no", "no_bump_scale", "no_image", "no_radiosity",
    "no_reflection", "no_shadow", "noise_generator", "normal", "normal_indices", "normal_map",
    "normal_vectors", "now", "ntime", "number_of_sides", "number_of_tiles", "number_of_waves",
    "object", "octaves", "off", "offset", "omega", "omnimax", "on", "once", "onion", "open",
    "orientation", "orthographic", "ovus", "panoramic", "parallel", "pass_through", "pattern",
    "pavement", "perspective", "pgm", "phase", "phong", "phong_size", "photons", "pi",
    "pigment", "pigment_map", "planar", "plane", "png", "point_at", "poly", "poly_wave",
    "polygon", "polynomial", "pot", "pow", "ppm", "precision", "pretrace_end",
    "pretrace_start", "prism", "prod", "projected_through", "pwr", "quadratic_spline",
    "quadric", "quartic", "quaternion", "quick_color", "quick_colour", "quilted", "radial",
    "radians", "radiosity", "radius", "rainbow", "ramp_wave", "rand", "range", "ratio", "read",
    "recursion_limit", "red", "reflection", "reflection_exponent", "refraction", "render",
    "repeat", "rgb", "rgbf", "rgbft", "rgbt", "right", "ripples", "rotate", "roughness",
    "samples", "save_file", "sblue", "scale", "scallop_wave", "scattering", "seed", "select",
    "sgreen", "shadowless", "sin", "sine_wave", "sinh", "sint16be", "sint16le", "sint32be",
    "sint32le", "sint8", "sky", "sky_sphere", "slice", "slope_map", "smooth",
    "smooth_triangle", "sor", "spacing", "specular", "sphere", "sphere_sweep", "spherical",
    "spiral1", "spiral2", "spline", "split_union", "spotlight", "spotted", "sqr", "sqrt",
    "square", "sred", "srgb", "srgbf", "srgbft", "srgbt", "statistics", "str", "strcmp",
    "strength", "strlen", "strlwr", "strupr", "sturm", "substr", "subsurface", "sum",
    "superellipsoid", "switch", "sys", "t", "tan", "tanh", "target", "text", "texture",
    "texture_list", "texture_map", "tga", "thickness", "threshold", "tiff", "tightness",
    "tile2", "tiles", "tiling", "tolerance", "toroidal", "torus", "trace", "transform",
    "translate", "translucency", "transmit", "triangle", "triangle_wave", "triangular", "true",
    "ttf", "turb_depth", "turbulence", "type", "u", "u_steps", "uint16be", "uint16le", "uint8",
    "ultra_wide_angle", "undef", "union", "up", "use_alpha", "use_color", "use_colour",
    "use_index", "utf8", "uv_indices", "uv_mapping", "uv_vectors", "v", "v_steps", "val",
    "variance", "vaxis_rotate", "vcross", "vdot", "version", "vertex_vectors", "vlength",
    "vnormalize", "vrotate", "vstr", "vturbulence", "warning", "warp", "water_level", "waves",
    "while", "width", "wood", "wrinkles", "write", "x", "xyz", "y", "yes", "z",
    NULL,
};

static void view_size(const struct pov *P, int *w, int *h, int *frames)
{
    const struct ta_scene_settings *st = &P->p->settings;
    *w = P->ep->width ? P->ep->width : st->width;
    *h = P->ep->height ? P->ep->height : st->height;
    *frames = P->ep->frames ? P->ep->frames : st->frames;
    if (*w < 1)
        *w = 1;
    if (*h < 1)
        *h = 1;
    if (*frames < 1)
        *frames = 1;
}

static void vec3(struct pov *P, struct ta_buf *b, double x, double y, double z)
{
    ta_buf_puts(b, "<");
    pov_lit(P, b, x);
    ta_buf_puts(b, ", ");
    pov_lit(P, b, y);
    ta_buf_puts(b, ", ");
    pov_lit(P, b, z);
    ta_buf_puts(b, ">");
}

/* The camera, the light and the object of the C reference renderer
 * (ta_camera_ray() and ta_render_scene_rows() in lib/eval.c); see the notes at
 * the top of the file. */
static int emit_main(struct pov *P, struct ta_buf *b)
{
    const struct ta_view *v = &P->p->settings.view;
    const struct ta_camera *c = &P->p->settings.camera;
    int sphere = c->kind == TA_CAMERA_SPHERE, persp = c->projection == TA_PROJ_PERSPECTIVE;
    int w, h, frames;
    view_size(P, &w, &h, &frames);
    if (sphere && !(c->radius > 0 && ta_isfinite(c->radius)))
        return pov_fail(P, TA_ERR_INVAL, "the sphere camera needs a radius > 0");
    if (persp && !(c->fov > 0 && c->fov < 180 && c->distance > 0))
        return pov_fail(P, TA_ERR_INVAL, "the perspective camera needs 0 < fov < 180 and distance > 0");
    ta_buf_printf(b,
                  "// texanim scene for POV-Ray 3.7: %s%s at %d x %d pixels%s.\n"
                  "// Render with +W%d +H%d Antialias=Off File_Gamma=1.0 (linear output),\n"
                  "// e.g. +FN16 for 16-bit PNG.%s\n",
                  persp ? "a perspective view of " : "an orthographic view of ",
                  sphere ? "the sphere" : "the plane", w, h, c->lit ? ", lit" : "", w, h,
                  P->clock && pov_uses_time(P) ? " Time is the clock: render it with the animation INI."
                                           : "");
    ta_buf_puts(b, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 ambient_light rgb 1 }\n");
    if (pov_include(P, b) < 0)
        return P->failed;
    if (!P->clock && pov_uses_time(P))
        ta_buf_puts(b, "#ifndef (ntime) #declare ntime = 0; #end\n");
    ta_buf_puts(b, "background { rgb ");
    vec3(P, b, c->background[0], c->background[1], c->background[2]);
    ta_buf_puts(b, " }\n");
    if (!persp) {
        /* POV-Ray: origin = location + ((i + 0.5)/W - 0.5) right +
         * (0.5 - (j + 0.5)/H) up, direction -z: the window's pixel centres.
         * The reference takes the nearer root of the whole line (t may be
         * negative), i.e. the front hemisphere wherever its camera is;
         * POV-Ray takes the first hit beyond a small depth tolerance, so
         * its camera is kept well in front of the sphere. */
        double zc = v->z + (c->distance > 0 ? c->distance : 1);
        if (sphere && !(zc > 2 * c->radius))
            zc = 2 * c->radius + (c->distance > 0 ? c->distance : 1);
        ta_buf_puts(b, "camera {\n  orthographic\n  location ");
        vec3(P, b, 0.5 * (v->x0 + v->x1), 0.5 * (v->y0 + v->y1), zc);
        ta_buf_puts(b, "\n  direction <0, 0, -1>\n  right ");
        vec3(P, b, v->x1 - v->x0, 0, 0);
        ta_buf_puts(b, "\n  up ");
        vec3(P, b, 0, v->y1 - v->y0, 0);
        ta_buf_puts(b, "\n}\n");
    } else {
        /* POV-Ray: direction = normalise(d + ((i + 0.5)/W - 0.5) right +
         * (0.5 - (j + 0.5)/H) up) with d = -z, right = 2 tan(fov/2) x and
         * up = 2 tan(fov/2) H/W y: the reference's
         * ((2(i + 0.5)/W - 1) tan(fov/2), (1 - 2(j + 0.5)/H) tan(fov/2) H/W, -1).
         * (The x components are the same doubles.) `angle` would give the
         * same rays by rescaling the direction to |right| / (2 tan(angle/2));
         * explicit vectors skip that rounding. With the eye inside the
         * sphere (distance < radius) both see the surface in front of the
         * eye, from inside. */
        double tx = tan(c->fov * 3.141592653589793 / 360.0);
        ta_buf_puts(b, "camera {\n  perspective\n  location ");
        vec3(P, b, 0, 0, (sphere ? 0 : v->z) + c->distance);
        ta_buf_puts(b, "\n  direction <0, 0, -1>\n  right ");
        vec3(P, b, 2 * tx, 0, 0);
        ta_buf_puts(b, "\n  up ");
        vec3(P, b, 0, 2 * tx * h / w, 0);
        ta_buf_puts(b, "\n}\n");
    }
    if (c->lit) {
        /* Lambert: POV-Ray adds ambient * ambient_light * pigment and, for a
         * light on the front side (N.L >= 1e-10), N.L * diffuse * pigment *
         * light colour (brilliance 1: no power; no albedo: no rescaling;
         * no specular, phong or shadow test). A parallel light's direction is
         * normalise(location - point_at); the location is L scaled by a power
         * of two to be far away, which changes no bit of that direction. */
        double ll = sqrt(c->light[0] * c->light[0] + c->light[1] * c->light[1] +
                         c->light[2] * c->light[2]);
        double s = 1;
        if (!(ll > 0) || !ta_isfinite(ll))
            return pov_fail(P, TA_ERR_INVAL, "the light direction is zero");
        while (ll * s < 1000)
            s *= 2;
        ta_buf_puts(b, "light_source {\n  ");
        vec3(P, b, c->light[0] * s, c->light[1] * s, c->light[2] * s);
        ta_buf_puts(b, "\n  color rgb 1\n  parallel\n  point_at <0, 0, 0>\n  shadowless\n}\n");
    }
    if (sphere) {
        ta_buf_puts(b, "sphere {\n  <0, 0, 0>, ");
        pov_lit(P, b, c->radius);
    } else {
        ta_buf_puts(b, "plane {\n  z, ");
        pov_lit(P, b, v->z);
    }
    /* the time: the clock, the scene's ntime, or none (folded) */
    ta_buf_printf(b, "\n  texture {\n    pigment { %s_pigment(%s) }\n", P->names->prefix,
                  !pov_uses_time(P) ? "0" : P->clock ? "clock" : "ntime");
    if (c->lit) {
        ta_buf_puts(b, "    finish { ambient ");
        pov_lit(P, b, c->ambient);
        ta_buf_puts(b, " diffuse ");
        pov_lit(P, b, 1 - c->ambient);
        ta_buf_puts(b, " brilliance 1 specular 0 phong 0 }\n  }\n}\n");
    } else {
        ta_buf_puts(b, "    finish { ambient 1 diffuse 0 }\n  }\n}\n");
    }
    return P->failed;
}

static int emit_ini(struct pov *P, struct ta_buf *b)
{
    const char *base = P->ep->basename ? P->ep->basename : "texanim";
    int w, h, frames;
    view_size(P, &w, &h, &frames);
    ta_buf_printf(b,
                  "; texanim: POV-Ray 3.7 animation, %d frame%s%s\n"
                  "Input_File_Name=%s.pov\n"
                  "Output_File_Name=%s.png\n"
                  "Output_File_Type=N\n"
                  "Bits_Per_Color=16\n"
                  "File_Gamma=1.0\n"
                  "Width=%d\n"
                  "Height=%d\n"
                  "Antialias=Off\n"
                  "Initial_Frame=0\n"
                  "Final_Frame=%d\n"
                  "Initial_Clock=0\n"
                  "Final_Clock=",
                  frames, frames == 1 ? "" : "s",
                  P->p->settings.loop ? " (a loop: the clock stops one frame short of 1)" : "",
                  base, base, w, h, frames - 1);
    if (P->p->settings.loop)
        ta_buf_num(b, (double)(frames - 1) / (double)frames);
    else
        ta_buf_puts(b, "1");
    ta_buf_puts(b, "\n");
    if (frames >= 2)
        ta_buf_printf(b,
                      "; To share the frames between machines, give each one a subset on the\n"
                      "; command line after this INI, e.g. +SF0 +EF%d on one and +SF%d +EF%d\n"
                      "; on another (frame numbers; a fraction in (0,1) is a part of the\n"
                      "; animation).\n",
                      frames / 2 - 1, frames / 2, frames - 1);
    return 0;
}

/* ------------------------------------------------------------------------
 * Wrapping: a chain stage is one expression, up to about 1,900 characters
 * on a line. SDL reads any white space between tokens alike, so a long
 * line is broken after a ',' or a '(' (neither is ever inside a number or
 * a name), the continuation indented four more columns; a long comment is
 * broken at spaces into comment lines; lines with a string are left as
 * they are (the generator keeps them short). A stretch with no such place
 * stays long.
 */
static void pad(struct ta_buf *o, size_t n)
{
    while (n--)
        ta_buf_putc(o, ' ');
}

static void wrap_line(struct ta_buf *o, const char *s, size_t n)
{
    size_t ind = 0, start, first = 1;
    while (ind < n && s[ind] == ' ')
        ind++;
    start = 0;
    while (n - start > (first ? POV_WRAP : POV_WRAP - ind - 4)) {
        size_t lim = start + (first ? POV_WRAP : POV_WRAP - ind - 4), i, cut = 0, top;
        /* the last ',' that fits, else the last '(', else the first place */
        top = lim < n - 1 ? lim : n - 1;
        for (i = top; i > start && !cut; i--)
            if (s[i - 1] == ',')
                cut = i;
        for (i = top; i > start && !cut; i--)
            if (s[i - 1] == '(')
                cut = i;
        for (i = lim + 1; !cut && i < n; i++)
            if (s[i - 1] == ',' || s[i - 1] == '(')
                cut = i;
        if (!cut || cut >= n)
            break;
        if (!first)
            pad(o, ind + 4);
        ta_buf_putn(o, s + start, cut - start);
        ta_buf_putc(o, '\n');
        start = cut;
        while (start < n && s[start] == ' ')
            start++;
        first = 0;
    }
    if (!first)
        pad(o, ind + 4);
    ta_buf_putn(o, s + start, n - start);
}

/* A long comment line: broken at spaces, each piece a comment. */
static void wrap_comment(struct ta_buf *o, const char *s, size_t n, size_t k)
{
    size_t start = k + 2, first = 1;
    while (start < n && s[start] == ' ')
        start++;
    while (start < n) {
        size_t room = POV_WRAP - k - 3, cut = n, i;
        if (n - start > room) {
            for (cut = 0, i = start + room; i > start; i--)
                if (s[i] == ' ') {
                    cut = i;
                    break;
                }
            if (!cut)
                cut = n;
        }
        ta_buf_printf(o, "%s%*s// %.*s", first ? "" : "\n", (int)k, "", (int)(cut - start),
                      s + start);
        start = cut;
        while (start < n && s[start] == ' ')
            start++;
        first = 0;
    }
}

/* Whether a line is broken: a long one with no string in it. */
static int wrap_needed(const char *s, size_t n)
{
    return n > POV_WRAP && !memchr(s, '"', n);
}

void pov_wrap(struct ta_buf *b, size_t from)
{
    struct ta_buf o;
    const char *s, *end, *run;
    if (b->failed || !b->data || b->len <= from)
        return;
    s = b->data + from;
    end = b->data + b->len;
    /* the lines before the first one to break stay where they are */
    for (;;) {
        const char *e = memchr(s, '\n', (size_t)(end - s));
        size_t n = e ? (size_t)(e - s) : (size_t)(end - s);
        if (wrap_needed(s, n))
            break;
        if (!e)
            return;
        s = e + 1;
    }
    from = (size_t)(s - b->data);
    ta_buf_init(&o);
    /* from there on the lines kept as they are are copied as runs */
    run = s;
    while (s < end) {
        const char *e = memchr(s, '\n', (size_t)(end - s));
        size_t n = e ? (size_t)(e - s) : (size_t)(end - s), k = 0;
        if (wrap_needed(s, n)) {
            ta_buf_putn(&o, run, (size_t)(s - run));
            while (k < n && s[k] == ' ')
                k++;
            if (n - k >= 2 && s[k] == '/' && s[k + 1] == '/')
                wrap_comment(&o, s, n, k);
            else
                wrap_line(&o, s, n);
            if (e)
                ta_buf_putc(&o, '\n');
            run = e ? e + 1 : end;
        }
        s = e ? e + 1 : end;
    }
    ta_buf_putn(&o, run, (size_t)(end - run));
    if (o.failed) {
        b->failed = o.failed;
        ta_buf_free(&o);
        return;
    }
    b->len = from;
    ta_buf_append(b, &o);
    ta_buf_free(&o);
}

/* The parts, in the order of pov_parts[]. */
enum { PART_SCENE, PART_INCLUDE, PART_ANIMATION, PART_INI };

extern const struct ta_emitter ta_emitter_pov;

static int emit_pov(const struct ta_emit_req *rq, struct ta_buf *b)
{
    const struct ta_prog *p = rq->p;
    struct pov P;
    int r;
    if (!p->out_color || !p->out_value || p->out_color >= p->ir.nnodes ||
        p->out_value >= p->ir.nnodes)
        return ta_fail(rq->err, &p->log, TA_ERR_INVAL, "pov: the program has no outputs");
    memset(&P, 0, sizeof(P));
    P.p = p;
    P.ep = rq->ep;
    P.names = rq->names;
    P.err = rq->err;
    P.native = rq->native;
    P.clock = rq->part == PART_ANIMATION || ta_emit_has(&ta_emitter_pov, rq, "clock");
    P.splines = ta_emit_has(&ta_emitter_pov, rq, "native-splines");
    P.colormap = ta_emit_has(&ta_emitter_pov, rq, "color-map");
    if (rq->part == PART_INI)
        return emit_ini(&P, b);
    if (pov_prepare(&P) == 0) {
        size_t from = b->len;
        if (rq->part == PART_INCLUDE)
            pov_include(&P, b);
        else
            emit_main(&P, b);
        pov_wrap(b, from);
    }
    r = P.failed;
    ta_xprog_free(&P.x);
    free(P.live);
    free(P.uname);
    free(P.shared);
    return r;
}

static const struct ta_emit_part_info pov_parts[] = {
    { "scene", ".pov", "default", 1, "native-splines color-map",
      "a complete scene: the texture's functions, the scene's camera, object and light" },
    { "include", ".inc", "default snippet", 0, "clock native-splines color-map",
      "the texture as functions, a pigment and a normal, for one's own scenes" },
    { "animation", ".pov", "clock", 0, "native-splines color-map",
      "one scene for every frame, timed by POV-Ray's clock" },
    { "ini", ".ini", "clock", 0, "",
      "the INI that renders the animation scene's frames" },
};

static const struct ta_emit_option_info pov_options[] = {
    { "clock", "the include's own functions PREFIX_value/_r/_g/_b read POV-Ray's clock "
               "instead of a declared ntime (its macros take the time as their argument)" },
    { "native-splines", "catmull-rom and linear colour maps as POV-Ray's own cubic_spline and "
                        "linear_spline (slower, equal to rounding)" },
    { "color-map", "the texture value once per point under a color_map along the palette "
                   "spline (within 0.5/255 of it), instead of the texture once per channel" },
};

const struct ta_emitter ta_emitter_pov = {
    .name = "pov",
    .ext = ".pov",
    .reserved = pov_reserved,
    .modes = 1u << TA_EMIT_EXACT | 1u << TA_EMIT_NATIVE,
    .parts = pov_parts,
    .nparts = TA_ARRAY_SIZE(pov_parts),
    .options = pov_options,
    .noptions = TA_ARRAY_SIZE(pov_options),
    .tmpl = ta_pov_tmpl,
    .emit = emit_pov,
};
