/*
 * pov.c: the POV-Ray 3.7 SDL emitter.
 *
 * Parts:
 *   INCLUDE  the texture as #declare'd functions for the user's own scenes:
 *            PREFIX_value(x,y,z), PREFIX_r/_g/_b(x,y,z), PREFIX_pigment and
 *            PREFIX_normal (see emit_include for the layout);
 *   MAIN     a complete scene: #version, assumed_gamma 1, the include text
 *            and the C reference renderer's camera (ta_camera_ray() in
 *            lib/eval.c), so POV-Ray traces the same rays through the same
 *            pixel centres; POV-Ray's ray for pixel (i, j) of W x H starts
 *            at location + a right + b up (orthographic) or goes along
 *            normalise(direction + a right + b up) (perspective), with
 *            a = (i + 0.5)/W - 0.5 and b = 0.5 - (j + 0.5)/H:
 *            - orthographic: location at the window's centre, right and up
 *              the window's width and height, direction -z, so the rays go
 *              through x0 + (i + 0.5)(x1 - x0)/W, y1 - (j + 0.5)(y1 - y0)/H;
 *            - perspective: the eye at (0, 0, (plane ? view.z : 0) +
 *              distance), direction -z, right 2 tan(fov/2) x, up
 *              2 tan(fov/2) (H/W) y (no `angle`);
 *            the object is the plane z = view.z or a sphere of `radius` at
 *            the origin, the texture is evaluated at the hit point (object
 *            space = world space) and `background` shows where the sphere
 *            is missed. Unlit: finish { ambient 1 diffuse 0 }, no light,
 *            so a pixel is the pigment's colour. Lit: finish { ambient A
 *            diffuse 1 - A }, brilliance 1, no specular or phong,
 *            ambient_light 1 and one parallel shadowless light of colour 1
 *            along L, so a pixel is colour * (A + (1 - A) max(0, N.L)) as in
 *            the reference (POV-Ray adds nothing for N.L < 1e-10 and keeps
 *            colours in single precision: within one 16-bit step). With
 *            `snippet` the include text alone;
 *   INI      the settings of a clock-driven animation of BASENAME.pov.
 *
 * Time: a time-folded program contains no time at all. Otherwise the
 * uniform values (everything that depends on time only) are #declare'd
 * floats computed when the scene is parsed, from `clock` in clock mode and
 * otherwise from the user's `ntime` (0 when the scene does not declare it).
 * POV-Ray copies #declare'd floats into a function when the function is
 * parsed, so one parse is one frame.
 *
 * Values: SDL functions are single expressions without local variables.
 * The IR is first split into a DAG of scalar operations (a vector is three
 * scalars), hash-consed and folded where C and POV-Ray compute the same
 * double (+ - * / min max abs floor sqrt select and the libm functions).
 * A value read more than once (or a very deep one) is computed once and
 * passed on as a parameter: the texture becomes a chain of functions, each
 * stage computing from its parameters the values the next stage needs:
 *     #declare ta_c75 = function(ta_a0, ta_a1) { select((ta_a0-1), ...ta_a1..., ...) }
 *     #declare ta_c74 = function(ta_a0, ta_a1) { ta_c75(ta_a1, (ta_a0-ta_a1)) }
 *     #declare ta_c73 = function(ta_a0) { ta_c74(ta_a0, min(floor(ta_a0),2)) }
 *     #declare ta_r = function(x, y, z) { ta_c73((3*min(max(...,0),1))) }
 * (a palette: u = 3 clamp(v), the segment s = min(floor(u), 2), t = u - s,
 * then a select() tree over s). Parameter names come from the allocator, so
 * they never equal a keyword or a #declare'd name. When more than 56
 * values would be live at once, the cheapest are recomputed where they are
 * read instead (TA_ERR_LIMIT if that is not enough).
 * POV-Ray's function compiler turns a division by a constant into a
 * multiplication by its reciprocal and pow(x, 2..8) into products, which
 * round differently; a uniform divisor or exponent is therefore written as
 * max(c, c), which the compiler does not fold.
 *
 * Noise (exact mode): the reference noise of lib/noise_tmpl.h written in
 * SDL with the same operations in the same order, so the values are the
 * C double values bit for bit: a coordinate v splits into the fraction
 * v - floor(v) and the cell mod(floor(mod(v, 289)) + 289 + seed, 289)
 * (exact for every finite v, which covers the reference's large-coordinate
 * branch too; NaN and infinite coordinates are not reproduced), the hash
 * perm(v) = mod((34v + 10)v, 289) in exact integer doubles, the gradient
 * chosen by a select() tree over mod(h, 16) (mod(h, 32) in 4-D), the
 * quintic fade, a + t(b - a) lerps and the 0.96 (0.64) scale. Native mode
 * uses POV-Ray's f_noise_generator(x, y, z, 2) instead (needs
 * functions.inc; values differ from the reference): seeds offset the
 * point, and 4-D noise blends two 3-D slices over the w cell (periodic in w
 * with the node's period).
 *
 * Fractal sums (FBM, TURB, FBM4, TURB4) become one function per node:
 * octave k samples the point times lacunarity^k (built by repeated
 * multiplication) with the reduced seed + k, weighted gain^k, the fraction
 * of a non-integral octave count weighting one more octave, summed in
 * order.
 * When the octave count is a constant the octaves are unrolled; when it
 * depends on time (an unfolded program) TA_MAX_OCTAVES terms are written,
 * each behind a parse-time #if on the octave count of the frame (so more
 * than TA_MAX_OCTAVES octaves are cut to TA_MAX_OCTAVES there). Octaves,
 * lacunarity and gain must not depend on the point (TA_ERR_UNSUPPORTED).
 *
 * Splines use the reference's clamp, segment and Horner order (the
 * expanded polynomial, not POV-Ray's slower cubic_spline); the select()
 * tree over the segment picks coefficients precomputed in C (constant
 * knots) or at parse time (knots that depend on time).
 *
 * Pigment: POV-Ray wraps function-pattern values outside [0,1] (and maps
 * through fmod(v, 1.00001)), so each channel is clamped to [0,1] inside
 * its function and the three channels are averaged from pigments with the
 * colour maps [0 rgb 0][1 rgb <3,0,0>] etc.: a channel of exactly 0 or 1
 * comes out exactly (colours are single precision in POV-Ray).
 *
 * The text contains no #fopen/#read/#write, and no #include but
 * "functions.inc" in native mode; the only file names are in the INI.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "emitter.h"
#include "internal.h"
#include "noise_int.h"
#include "texanim/noise.h"
#include "texanim/spline.h"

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

/* ------------------------------------------------------------------------
 * The scalar DAG.
 */
enum sop {
    S_X, S_Y, S_Z,   /* the point: varying leaves */
    S_NUM,           /* a literal */
    S_TIME,          /* ntime (or clock) */
    S_PARAM,         /* program parameter aux */
    S_ADD, S_SUB, S_MUL, S_DIV, S_NEG, S_MIN, S_MAX, S_ABS, S_FLOOR, S_INT, S_SQRT, S_POW,
    S_EXP, S_SIN, S_COS, S_ATAN2,
    S_SEL,           /* select(a, b, c): a < 0 ? b : c */
    S_CALL,          /* helper aux (fixed helper, FH_COUNT + dynamic helper, or
                      * SPL_AUX + spline with the component in num) */
};

/* Calls of a POV-Ray spline (ep->native_splines) have aux SPL_AUX + index. */
#define SPL_AUX (1 << 24)

/* Fixed helpers, printed once each in this order when used. */
enum fixed_helper { FH_MOD, FH_SMOOTH, FH_SN3, FH_SN4, FH_NN3, FH_NN4, FH_COUNT };

struct snode {
    uint8_t op;
    uint8_t uniform;
    uint16_t nargs;
    uint32_t args;
    int32_t aux;
    double num;
};

/* A fractal sum: one helper function per node. */
#define POV_MAX_UNROLL 64
struct dhelper {
    int turb, four;
    int32_t seed;
    int wp;
    uint32_t nb;                /* octaves to sum (sdag id, uniform) */
    int nterms;                 /* terms written */
    int guarded;                /* terms behind #if (nb > k) */
    uint32_t w[POV_MAX_UNROLL]; /* weights */
    uint32_t f[POV_MAX_UNROLL]; /* point factors */
    size_t pos;                 /* sdag size when created: its ids are below */
    int used;
    char name[48];
};

/* A catmull-rom or linear spline written as POV-Ray's own spline. */
struct pspline {
    int linear, vec, nk;
    uint32_t knot[3][TA_SPLINE_MAX_KNOTS]; /* uniform sdag ids per channel */
    size_t pos;                            /* sdag size when created */
    int used;
    char name[48];
};

struct pov {
    const struct ta_prog *p;
    const struct ta_emit_params *ep;
    struct ta_names *names;
    struct ta_error *err;
    int native, clock, native_splines;
    int failed; /* sticky TA_ERR_* */

    /* scalar DAG */
    struct snode *n;
    size_t nn, ncap;
    uint32_t *a;
    size_t na, acap;
    uint32_t *hash;
    size_t hcap;

    struct dhelper *dh;
    size_t ndh, dhcap;
    struct pspline *spl;
    size_t nspl, splcap;

    uint32_t (*comp)[3]; /* IR node -> scalar ids */

    /* emission */
    unsigned char *mark;
    char (*uname)[48];   /* names of declared uniform nodes */
    int fixed_used[FH_COUNT];
    char fixed_name[FH_COUNT][48];
    char pool[64][48];   /* parameter names */
    uint32_t roots[4];   /* value, r, g, b */
};

#define POV_MAX_PARAMS 56
#define POV_MAX_DEPTH 40
#define POV_MAX_SIZE 1500

static int pov_fail(struct pov *P, int code, const char *msg)
{
    if (!P->failed) {
        P->failed = code;
        ta_fail(P->err, &P->p->log, code, "pov: %s", msg);
    }
    return code;
}

static uint64_t shash(int op, int32_t aux, double num, const uint32_t *args, uint32_t nargs)
{
    uint64_t h = 1469598103934665603u;
    uint32_t k;
    h = ta_hash_mix(h, (uint64_t)op);
    h = ta_hash_mix(h, (uint32_t)aux);
    h = ta_hash_mix(h, ta_hash_dbits(num));
    h = ta_hash_mix(h, nargs);
    for (k = 0; k < nargs; k++)
        h = ta_hash_mix(h, args[k]);
    return h;
}

static int grow_shash(struct pov *P)
{
    size_t ncap = P->hcap ? P->hcap * 2 : 1024, i;
    uint32_t *nh = calloc(ncap, sizeof(*nh));
    if (!nh)
        return pov_fail(P, TA_ERR_NOMEM, "out of memory");
    for (i = 1; i < P->nn; i++) {
        const struct snode *s = &P->n[i];
        size_t j = (size_t)shash(s->op, s->aux, s->num, P->a + s->args, s->nargs) & (ncap - 1);
        while (nh[j])
            j = (j + 1) & (ncap - 1);
        nh[j] = (uint32_t)i;
    }
    free(P->hash);
    P->hash = nh;
    P->hcap = ncap;
    return 0;
}

/* Finds or appends a scalar node (no folding). */
static uint32_t sintern(struct pov *P, int op, int32_t aux, double num, const uint32_t *args,
                        uint32_t nargs)
{
    uint64_t h;
    size_t j;
    uint32_t k;
    struct snode *s;
    int uniform = op != S_X && op != S_Y && op != S_Z;
    if (P->failed)
        return 0;
    for (k = 0; k < nargs; k++) {
        if (!args[k] || args[k] >= P->nn) {
            pov_fail(P, TA_ERR_INVAL, "internal: bad scalar argument");
            return 0;
        }
        if (!P->n[args[k]].uniform)
            uniform = 0;
    }
    if ((P->nn + 1) * 2 > P->hcap && grow_shash(P) < 0)
        return 0;
    h = shash(op, aux, num, args, nargs);
    for (j = (size_t)h & (P->hcap - 1); P->hash[j]; j = (j + 1) & (P->hcap - 1)) {
        const struct snode *o = &P->n[P->hash[j]];
        if (o->op == op && o->aux == aux && ta_hash_dbits(o->num) == ta_hash_dbits(num) &&
            o->nargs == nargs && (!nargs || !memcmp(P->a + o->args, args, nargs * sizeof(*args))))
            return P->hash[j];
    }
    if (P->nn >= (1u << 26)) {
        pov_fail(P, TA_ERR_LIMIT, "program too large");
        return 0;
    }
    if (P->nn == P->ncap) {
        size_t nc = P->ncap ? P->ncap * 2 : 256;
        struct snode *nb = realloc(P->n, nc * sizeof(*nb));
        if (!nb) {
            pov_fail(P, TA_ERR_NOMEM, "out of memory");
            return 0;
        }
        P->n = nb;
        P->ncap = nc;
    }
    if (P->na + nargs > P->acap) {
        size_t nc = P->acap * 2 + nargs + 256;
        uint32_t *nb = realloc(P->a, nc * sizeof(*nb));
        if (!nb) {
            pov_fail(P, TA_ERR_NOMEM, "out of memory");
            return 0;
        }
        P->a = nb;
        P->acap = nc;
    }
    s = &P->n[P->nn];
    s->op = (uint8_t)op;
    s->uniform = (uint8_t)uniform;
    s->nargs = (uint16_t)nargs;
    s->args = (uint32_t)P->na;
    s->aux = aux;
    s->num = num;
    if (nargs)
        memcpy(P->a + P->na, args, nargs * sizeof(*args));
    P->na += nargs;
    P->hash[j] = (uint32_t)P->nn;
    return (uint32_t)P->nn++;
}

static uint32_t snum(struct pov *P, double v)
{
    return sintern(P, S_NUM, 0, v, NULL, 0);
}

static int isnum(const struct pov *P, uint32_t a)
{
    return a && P->n[a].op == S_NUM;
}

static int isnumv(const struct pov *P, uint32_t a, double v)
{
    return isnum(P, a) && P->n[a].num == v;
}

/* An operation, folded when C computes exactly what POV-Ray would. */
static uint32_t sop(struct pov *P, int op, const uint32_t *args, uint32_t nargs)
{
    uint32_t k;
    int allnum = 1;
    double v[3] = { 0, 0, 0 }, r;
    if (P->failed)
        return 0;
    for (k = 0; k < nargs; k++) {
        if (!isnum(P, args[k]))
            allnum = 0;
        else if (k < 3)
            v[k] = P->n[args[k]].num;
    }
    /* identities the IR builder applies too */
    if (op == S_MUL && isnumv(P, args[1], 1.0))
        return args[0];
    if (op == S_MUL && isnumv(P, args[0], 1.0))
        return args[1];
    if ((op == S_ADD || op == S_SUB) && isnumv(P, args[1], 0.0))
        return args[0];
    if (op == S_ADD && isnumv(P, args[0], 0.0))
        return args[1];
    if (op == S_SEL && args[1] == args[2])
        return args[1];
    if (allnum && nargs) {
        switch (op) {
        case S_ADD: r = v[0] + v[1]; break;
        case S_SUB: r = v[0] - v[1]; break;
        case S_MUL: r = v[0] * v[1]; break;
        case S_DIV: r = v[0] / v[1]; break;
        case S_NEG: r = -v[0]; break;
        case S_MIN: r = v[0] < v[1] ? v[0] : v[1]; break;
        case S_MAX: r = v[0] > v[1] ? v[0] : v[1]; break;
        case S_ABS: r = v[0] < 0 ? -v[0] : v[0]; break;
        case S_FLOOR: r = floor(v[0]); break;
        case S_INT:
            if (!(v[0] > -2147483648.0 && v[0] < 2147483648.0))
                return sintern(P, op, 0, 0, args, nargs);
            r = (double)(int)v[0];
            break;
        case S_SQRT: r = sqrt(v[0]); break;
        case S_POW: r = pow(v[0], v[1]); break;
        case S_EXP: r = exp(v[0]); break;
        case S_SIN: r = sin(v[0]); break;
        case S_COS: r = cos(v[0]); break;
        case S_ATAN2: r = atan2(v[0], v[1]); break;
        case S_SEL: r = v[0] < 0 ? v[1] : v[2]; break;
        default: return sintern(P, op, 0, 0, args, nargs);
        }
        return snum(P, r);
    }
    return sintern(P, op, 0, 0, args, nargs);
}

static uint32_t s1(struct pov *P, int op, uint32_t a)
{
    return sop(P, op, &a, 1);
}

static uint32_t s2(struct pov *P, int op, uint32_t a, uint32_t b)
{
    uint32_t v[2];
    v[0] = a;
    v[1] = b;
    return sop(P, op, v, 2);
}

static uint32_t s3(struct pov *P, int op, uint32_t a, uint32_t b, uint32_t c)
{
    uint32_t v[3];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    return sop(P, op, v, 3);
}

/* A helper call; fixed helpers with literal arguments fold where the
 * helper is plain arithmetic. */
static uint32_t scall(struct pov *P, int helper, const uint32_t *args, uint32_t nargs)
{
    uint32_t k;
    int allnum = 1;
    for (k = 0; k < nargs; k++)
        if (!isnum(P, args[k]))
            allnum = 0;
    if (allnum && helper == FH_MOD) {
        double a = P->n[args[0]].num, b = P->n[args[1]].num;
        return snum(P, a - b * floor(a / b));
    }
    if (allnum && helper == FH_SMOOTH)
        return snum(P, ta_smoothstep(P->n[args[0]].num, P->n[args[1]].num, P->n[args[2]].num));
    return sintern(P, S_CALL, helper, 0, args, nargs);
}

/* ------------------------------------------------------------------------
 * IR -> scalar DAG.
 */

static int seedm(long long seed)
{
    long long s = seed % 289;
    return (int)(s < 0 ? s + 289 : s);
}

static int wperiod(int wp)
{
    return wp <= 0 || wp > 289 ? 289 : wp;
}

/* Signed 3-D noise at (x, y, z) with a reduced seed. */
static uint32_t snoise3(struct pov *P, const uint32_t *pt, int sm)
{
    uint32_t args[4];
    memcpy(args, pt, 3 * sizeof(*args));
    if (P->native) {
        args[3] = snum(P, sm);
        return s2(P, S_SUB, s2(P, S_MUL, snum(P, 2), scall(P, FH_NN3, args, 4)), snum(P, 1));
    }
    args[3] = snum(P, 289 + sm);
    return scall(P, FH_SN3, args, 4);
}

static uint32_t noise3(struct pov *P, const uint32_t *pt, int sm)
{
    uint32_t args[4];
    if (P->native) {
        memcpy(args, pt, 3 * sizeof(*args));
        args[3] = snum(P, sm);
        return scall(P, FH_NN3, args, 4);
    }
    return s2(P, S_ADD, snum(P, 0.5), s2(P, S_MUL, snum(P, 0.5), snoise3(P, pt, sm)));
}

static uint32_t snoise4(struct pov *P, const uint32_t *pt, uint32_t w, int sm, int wp)
{
    uint32_t args[7];
    memcpy(args, pt, 3 * sizeof(*args));
    args[3] = w;
    if (P->native) {
        args[4] = snum(P, wp);
        args[5] = snum(P, wp + sm % wp);
        return s2(P, S_SUB, s2(P, S_MUL, snum(P, 2), scall(P, FH_NN4, args, 6)), snum(P, 1));
    }
    args[4] = snum(P, 289 + sm);
    args[5] = snum(P, wp);
    args[6] = snum(P, wp + sm % wp);
    return scall(P, FH_SN4, args, 7);
}

static uint32_t noise4(struct pov *P, const uint32_t *pt, uint32_t w, int sm, int wp)
{
    if (P->native) {
        uint32_t args[6];
        memcpy(args, pt, 3 * sizeof(*args));
        args[3] = w;
        args[4] = snum(P, wp);
        args[5] = snum(P, wp + sm % wp);
        return scall(P, FH_NN4, args, 6);
    }
    return s2(P, S_ADD, snum(P, 0.5), s2(P, S_MUL, snum(P, 0.5), snoise4(P, pt, w, sm, wp)));
}

/* A fractal sum (lib/noise_tmpl.h fractal_b) as a per-node helper. */
static uint32_t fractal(struct pov *P, const uint32_t *pt, uint32_t w, uint32_t oct,
                        uint32_t lac, uint32_t gain, int32_t seed, int wp, int turb)
{
    struct dhelper *d;
    uint32_t full, frac, nb, f, a, args[4];
    int k, n, guarded;
    if (!P->n[oct].uniform || !P->n[lac].uniform || !P->n[gain].uniform) {
        pov_fail(P, TA_ERR_UNSUPPORTED,
                 "fractal octaves, lacunarity and gain must not depend on the point");
        return 0;
    }
    full = s1(P, S_INT, oct);
    frac = s2(P, S_SUB, oct, full);
    nb = s2(P, S_ADD, full, s3(P, S_SEL, s1(P, S_NEG, frac), snum(P, 1), snum(P, 0)));
    if (P->failed)
        return 0;
    if (isnum(P, nb)) {
        double v = P->n[nb].num;
        if (!(v <= POV_MAX_UNROLL)) {
            pov_fail(P, TA_ERR_LIMIT, "too many fractal octaves to unroll");
            return 0;
        }
        n = v > 0 ? (int)v : 0;
        guarded = 0;
    } else {
        n = TA_MAX_OCTAVES;
        guarded = 1;
    }
    if (P->ndh == P->dhcap) {
        size_t nc = P->dhcap ? P->dhcap * 2 : 8;
        struct dhelper *nd = realloc(P->dh, nc * sizeof(*nd));
        if (!nd) {
            pov_fail(P, TA_ERR_NOMEM, "out of memory");
            return 0;
        }
        P->dh = nd;
        P->dhcap = nc;
    }
    d = &P->dh[P->ndh];
    memset(d, 0, sizeof(*d));
    d->turb = turb;
    d->four = w != 0;
    d->seed = seed;
    d->wp = wp;
    d->nb = nb;
    d->nterms = n;
    d->guarded = guarded;
    f = snum(P, 1);
    a = snum(P, 1);
    for (k = 0; k < n; k++) {
        d->w[k] = s3(P, S_SEL, s2(P, S_SUB, snum(P, k), full), a, s2(P, S_MUL, frac, a));
        d->f[k] = f;
        f = s2(P, S_MUL, f, lac);
        a = s2(P, S_MUL, a, gain);
    }
    if (P->failed)
        return 0;
    d->pos = P->nn;
    P->ndh++;
    memcpy(args, pt, 3 * sizeof(*args));
    args[3] = w;
    return sintern(P, S_CALL, FH_COUNT + (int32_t)(P->ndh - 1), 0, args, w ? 4 : 3);
}

/* One coefficient c_j of a spline segment: ((m0 k0 + m1 k1) + m2 k2) + m3 k3
 * with the zero terms left out. */
static uint32_t spline_coef(struct pov *P, const double *m, const uint32_t *k)
{
    uint32_t acc = 0, t;
    int q;
    for (q = 0; q < 4; q++) {
        if (m[q] == 0)
            continue;
        if (m[q] == 1)
            t = k[q];
        else if (m[q] == -1)
            t = s1(P, S_NEG, k[q]);
        else
            t = s2(P, S_MUL, snum(P, m[q]), k[q]);
        acc = acc ? s2(P, S_ADD, acc, t) : t;
    }
    return acc ? acc : snum(P, 0);
}

static uint32_t spline_tree(struct pov *P, uint32_t fs, const uint32_t *leaf, int lo, int hi)
{
    int mid;
    if (lo == hi)
        return leaf[lo];
    mid = (lo + hi + 1) / 2;
    return s3(P, S_SEL, s2(P, S_SUB, fs, snum(P, mid)), spline_tree(P, fs, leaf, lo, mid - 1),
              spline_tree(P, fs, leaf, mid, hi));
}

/* The spline as a call of POV-Ray's cubic_spline or linear_spline over
 * knots at (j - 1) / (nk - 3), j = 0 .. nk - 1 (the ends outside [0, 1],
 * which the clamped v never reaches past). Returns 0 when a knot depends
 * on the point (then the polynomial is written). */
static int native_spline(struct pov *P, const struct ta_node *nd, const uint32_t *iargs, int vec,
                         uint32_t v, uint32_t out[3])
{
    struct pspline *sp;
    int nk = (int)nd->nargs - 1, ch, j;
    for (j = 0; j < nk; j++)
        for (ch = 0; ch < (vec ? 3 : 1); ch++)
            if (!P->n[P->comp[iargs[1 + j]][vec ? ch : 0]].uniform)
                return 0;
    if (P->nspl == P->splcap) {
        size_t nc = P->splcap ? P->splcap * 2 : 4;
        struct pspline *ns = realloc(P->spl, nc * sizeof(*ns));
        if (!ns) {
            pov_fail(P, TA_ERR_NOMEM, "out of memory");
            return 1;
        }
        P->spl = ns;
        P->splcap = nc;
    }
    sp = &P->spl[P->nspl];
    memset(sp, 0, sizeof(*sp));
    sp->linear = nd->i0 == TA_SPLINE_LINEAR;
    sp->vec = vec;
    sp->nk = nk;
    for (j = 0; j < nk; j++)
        for (ch = 0; ch < 3; ch++)
            sp->knot[ch][j] = P->comp[iargs[1 + j]][vec ? ch : 0];
    sp->pos = P->nn;
    P->nspl++;
    for (ch = 0; ch < 3; ch++)
        out[ch] = sintern(P, S_CALL, SPL_AUX + (int32_t)(P->nspl - 1), vec ? ch : 0, &v, 1);
    return 1;
}

static int spline(struct pov *P, const struct ta_node *nd, const uint32_t *iargs, int vec,
                  uint32_t out[3])
{
    double m[16];
    int step, nseg, nk = (int)nd->nargs - 1, ch, s, j;
    uint32_t v, u, fs, t, leaf[TA_SPLINE_MAX_KNOTS];
    if (ta_spline_basis_matrix((enum ta_spline_basis)nd->i0, m, &step) < 0 ||
        ta_spline_check((enum ta_spline_basis)nd->i0, (size_t)nk, NULL) < 0)
        return pov_fail(P, TA_ERR_INVAL, "invalid spline");
    nseg = (nk - 4) / step + 1;
    v = s2(P, S_MIN, s2(P, S_MAX, P->comp[iargs[0]][0], snum(P, 0)), snum(P, 1));
    if (P->native_splines && (nd->i0 == TA_SPLINE_CATMULL_ROM || nd->i0 == TA_SPLINE_LINEAR))
        if (native_spline(P, nd, iargs, vec, v, out))
            return P->failed;
    u = s2(P, S_MUL, snum(P, nseg), v);
    fs = s2(P, S_MIN, s1(P, S_FLOOR, u), snum(P, nseg - 1));
    t = s2(P, S_SUB, u, fs);
    for (ch = 0; ch < (vec ? 3 : 1); ch++) {
        for (s = 0; s < nseg; s++) {
            uint32_t kn[4], c[4], acc = 0;
            int q;
            for (q = 0; q < 4; q++)
                kn[q] = P->comp[iargs[1 + s * step + q]][vec ? ch : 0];
            for (j = 0; j < 4; j++)
                c[j] = spline_coef(P, m + 4 * j, kn);
            for (j = 0; j < 4; j++) {
                if (!acc) {
                    if (!isnumv(P, c[j], 0.0))
                        acc = c[j];
                } else {
                    acc = s2(P, S_MUL, acc, t);
                    if (!isnumv(P, c[j], 0.0))
                        acc = s2(P, S_ADD, acc, c[j]);
                }
            }
            leaf[s] = acc ? acc : snum(P, 0);
        }
        out[ch] = spline_tree(P, fs, leaf, 0, nseg - 1);
    }
    if (!vec)
        out[1] = out[2] = out[0];
    return P->failed;
}

static int build(struct pov *P)
{
    const struct ta_ir *ir = &P->p->ir;
    size_t i;
    P->comp = calloc(ir->nnodes, sizeof(*P->comp));
    if (!P->comp)
        return pov_fail(P, TA_ERR_NOMEM, "out of memory");
    for (i = 1; i < ir->nnodes && !P->failed; i++) {
        const struct ta_node *nd = &ir->nodes[i];
        const uint32_t *ia = ta_ir_args(ir, nd);
        uint32_t (*A)[3] = P->comp, *o = P->comp[i], pt[3], t, k;
        switch ((enum ta_op)nd->op) {
        case TA_OP_CONST: o[0] = snum(P, nd->imm[0]); break;
        case TA_OP_CONSTV:
            for (k = 0; k < 3; k++)
                o[k] = snum(P, nd->imm[k]);
            break;
        case TA_OP_P:
            o[0] = sintern(P, S_X, 0, 0, NULL, 0);
            o[1] = sintern(P, S_Y, 0, 0, NULL, 0);
            o[2] = sintern(P, S_Z, 0, 0, NULL, 0);
            break;
        case TA_OP_NTIME: o[0] = sintern(P, S_TIME, 0, 0, NULL, 0); break;
        case TA_OP_PARAM:
            if (nd->i0 < 0 || (size_t)nd->i0 >= P->p->nparams)
                return pov_fail(P, TA_ERR_INVAL, "parameter index out of range");
            o[0] = sintern(P, S_PARAM, nd->i0, 0, NULL, 0);
            break;
        case TA_OP_ADD: o[0] = s2(P, S_ADD, A[ia[0]][0], A[ia[1]][0]); break;
        case TA_OP_SUB: o[0] = s2(P, S_SUB, A[ia[0]][0], A[ia[1]][0]); break;
        case TA_OP_MUL: o[0] = s2(P, S_MUL, A[ia[0]][0], A[ia[1]][0]); break;
        case TA_OP_DIV: o[0] = s2(P, S_DIV, A[ia[0]][0], A[ia[1]][0]); break;
        case TA_OP_NEG: o[0] = s1(P, S_NEG, A[ia[0]][0]); break;
        case TA_OP_MIN: o[0] = s2(P, S_MIN, A[ia[0]][0], A[ia[1]][0]); break;
        case TA_OP_MAX: o[0] = s2(P, S_MAX, A[ia[0]][0], A[ia[1]][0]); break;
        case TA_OP_ABS: o[0] = s1(P, S_ABS, A[ia[0]][0]); break;
        case TA_OP_FLOOR: o[0] = s1(P, S_FLOOR, A[ia[0]][0]); break;
        case TA_OP_MOD: {
            uint32_t v[2];
            v[0] = A[ia[0]][0];
            v[1] = A[ia[1]][0];
            o[0] = scall(P, FH_MOD, v, 2);
            break;
        }
        case TA_OP_SQRT: o[0] = s1(P, S_SQRT, A[ia[0]][0]); break;
        case TA_OP_POW: o[0] = s2(P, S_POW, A[ia[0]][0], A[ia[1]][0]); break;
        case TA_OP_EXP: o[0] = s1(P, S_EXP, A[ia[0]][0]); break;
        case TA_OP_SIN: o[0] = s1(P, S_SIN, A[ia[0]][0]); break;
        case TA_OP_COS: o[0] = s1(P, S_COS, A[ia[0]][0]); break;
        case TA_OP_ATAN2: o[0] = s2(P, S_ATAN2, A[ia[0]][0], A[ia[1]][0]); break;
        case TA_OP_CLAMP:
            o[0] = s2(P, S_MIN, s2(P, S_MAX, A[ia[0]][0], A[ia[1]][0]), A[ia[2]][0]);
            break;
        case TA_OP_MIX:
            t = A[ia[2]][0];
            o[0] = s2(P, S_ADD, s2(P, S_MUL, A[ia[0]][0], s2(P, S_SUB, snum(P, 1), t)),
                      s2(P, S_MUL, A[ia[1]][0], t));
            break;
        case TA_OP_STEP:
            o[0] = s3(P, S_SEL, s2(P, S_SUB, A[ia[1]][0], A[ia[0]][0]), snum(P, 0), snum(P, 1));
            break;
        case TA_OP_SMOOTHSTEP: {
            uint32_t v[3];
            v[0] = A[ia[0]][0];
            v[1] = A[ia[1]][0];
            v[2] = A[ia[2]][0];
            o[0] = scall(P, FH_SMOOTH, v, 3);
            break;
        }
        case TA_OP_SELLT:
            o[0] = s3(P, S_SEL, s2(P, S_SUB, A[ia[0]][0], A[ia[1]][0]), A[ia[2]][0], A[ia[3]][0]);
            break;
        case TA_OP_VEC:
            for (k = 0; k < 3; k++)
                o[k] = A[ia[k]][0];
            break;
        case TA_OP_VX: o[0] = A[ia[0]][0]; break;
        case TA_OP_VY: o[0] = A[ia[0]][1]; break;
        case TA_OP_VZ: o[0] = A[ia[0]][2]; break;
        case TA_OP_VADD:
            for (k = 0; k < 3; k++)
                o[k] = s2(P, S_ADD, A[ia[0]][k], A[ia[1]][k]);
            break;
        case TA_OP_VSUB:
            for (k = 0; k < 3; k++)
                o[k] = s2(P, S_SUB, A[ia[0]][k], A[ia[1]][k]);
            break;
        case TA_OP_VMUL:
            for (k = 0; k < 3; k++)
                o[k] = s2(P, S_MUL, A[ia[0]][k], A[ia[1]][k]);
            break;
        case TA_OP_VSCALE:
            for (k = 0; k < 3; k++)
                o[k] = s2(P, S_MUL, A[ia[0]][k], A[ia[1]][0]);
            break;
        case TA_OP_VMIX:
            t = A[ia[2]][0];
            for (k = 0; k < 3; k++)
                o[k] = s2(P, S_ADD, s2(P, S_MUL, A[ia[0]][k], s2(P, S_SUB, snum(P, 1), t)),
                          s2(P, S_MUL, A[ia[1]][k], t));
            break;
        case TA_OP_VCLAMP:
            for (k = 0; k < 3; k++)
                o[k] = s2(P, S_MIN, s2(P, S_MAX, A[ia[0]][k], A[ia[1]][0]), A[ia[2]][0]);
            break;
        case TA_OP_DOT:
            o[0] = s2(P, S_ADD,
                      s2(P, S_ADD, s2(P, S_MUL, A[ia[0]][0], A[ia[1]][0]),
                         s2(P, S_MUL, A[ia[0]][1], A[ia[1]][1])),
                      s2(P, S_MUL, A[ia[0]][2], A[ia[1]][2]));
            break;
        case TA_OP_LENGTH:
            o[0] = s1(P, S_SQRT,
                      s2(P, S_ADD,
                         s2(P, S_ADD, s2(P, S_MUL, A[ia[0]][0], A[ia[0]][0]),
                            s2(P, S_MUL, A[ia[0]][1], A[ia[0]][1])),
                         s2(P, S_MUL, A[ia[0]][2], A[ia[0]][2])));
            break;
        case TA_OP_NOISE3: o[0] = noise3(P, A[ia[0]], seedm(nd->i0)); break;
        case TA_OP_SNOISE3: o[0] = snoise3(P, A[ia[0]], seedm(nd->i0)); break;
        case TA_OP_NOISE4:
            o[0] = noise4(P, A[ia[0]], A[ia[1]][0], seedm(nd->i0), wperiod(nd->i1));
            break;
        case TA_OP_VNOISE3:
            memcpy(pt, A[ia[0]], sizeof(pt));
            o[0] = noise3(P, pt, seedm(nd->i0));
            o[1] = noise3(P, pt, seedm(seedm(nd->i0) + 101));
            o[2] = noise3(P, pt, seedm(seedm(nd->i0) + 203));
            break;
        case TA_OP_FBM:
        case TA_OP_TURB:
            o[0] = fractal(P, A[ia[0]], 0, A[ia[1]][0], A[ia[2]][0], A[ia[3]][0], nd->i0, 289,
                           nd->op == TA_OP_TURB);
            break;
        case TA_OP_FBM4:
        case TA_OP_TURB4:
            o[0] = fractal(P, A[ia[0]], A[ia[1]][0], A[ia[2]][0], A[ia[3]][0], A[ia[4]][0],
                           nd->i0, wperiod(nd->i1), nd->op == TA_OP_TURB4);
            break;
        case TA_OP_SPLINE: spline(P, nd, ia, 0, o); break;
        case TA_OP_SPLINEV: spline(P, nd, ia, 1, o); break;
        case TA_OP_ARG: case TA_OP_CALL: case TA_OP_WMUL:
        case TA_OP_COUNT: return pov_fail(P, TA_ERR_INVAL, "unknown IR op");
        }
        if (nd->type == TA_T_F)
            o[1] = o[2] = o[0];
    }
    return P->failed;
}

/* ------------------------------------------------------------------------
 * Text.
 */

static void lit(struct pov *P, struct ta_buf *b, double v)
{
    if (!ta_isfinite(v)) {
        pov_fail(P, TA_ERR_UNSUPPORTED, "a constant is not finite");
        ta_buf_puts(b, "0");
        return;
    }
    if (v < 0 || (v == 0 && signbit(v))) {
        ta_buf_puts(b, "(");
        ta_buf_num(b, v);
        ta_buf_puts(b, ")");
    } else {
        ta_buf_num(b, v);
    }
}

static const char *helper_name(const struct pov *P, int32_t aux)
{
    if (aux >= SPL_AUX)
        return P->spl[aux - SPL_AUX].name;
    return aux < FH_COUNT ? P->fixed_name[aux] : P->dh[aux - FH_COUNT].name;
}

/* Text of a uniform node: a literal, the time, a parameter or a declared
 * name. */
static void uref(struct pov *P, struct ta_buf *b, uint32_t id)
{
    const struct snode *s = &P->n[id];
    if (s->op == S_NUM)
        lit(P, b, s->num);
    else if (s->op == S_TIME)
        ta_buf_puts(b, P->clock ? "clock" : "ntime");
    else if (P->uname[id][0])
        ta_buf_puts(b, P->uname[id]);
    else
        pov_fail(P, TA_ERR_INVAL, "internal: undeclared uniform value");
}

/* Expression context: how the current stage names its parameters. */
struct ectx {
    const char **pname; /* per node: the parameter name in this stage, or NULL */
    const unsigned char *mat;
    int fn;             /* 1 inside a function body (guards constant divisors) */
};

static void expr(struct pov *P, struct ta_buf *b, uint32_t id, const struct ectx *c);

static void arg_text(struct pov *P, struct ta_buf *b, uint32_t id, const struct ectx *c)
{
    if (P->n[id].uniform)
        uref(P, b, id);
    else if (c->pname && c->pname[id])
        ta_buf_puts(b, c->pname[id]);
    else if (c->mat && c->mat[id])
        pov_fail(P, TA_ERR_INVAL, "internal: value not passed to its stage");
    else
        expr(P, b, id, c);
}

/* The expression of a node with its arguments referenced or expanded. */
static void expr(struct pov *P, struct ta_buf *b, uint32_t id, const struct ectx *c)
{
    const struct snode *s = &P->n[id];
    const uint32_t *a = P->a + s->args;
    static const char *const bin[] = { "+", "-", "*", "/" };
    static const char *const fn1[] = { "floor", "int", "sqrt" };
    static const char *const fn1b[] = { "exp", "sin", "cos" };
    uint32_t k;
    switch ((enum sop)s->op) {
    case S_X: case S_Y: case S_Z:
        pov_fail(P, TA_ERR_INVAL, "internal: point not passed to its stage");
        break;
    case S_NUM: case S_TIME: case S_PARAM: uref(P, b, id); break;
    case S_ADD: case S_SUB: case S_MUL: case S_DIV:
        ta_buf_puts(b, "(");
        arg_text(P, b, a[0], c);
        ta_buf_puts(b, bin[s->op - S_ADD]);
        if (s->op == S_DIV && c->fn && P->n[a[1]].uniform) {
            /* a constant divisor would become a multiplication by its
             * reciprocal: hide it from the function compiler */
            ta_buf_puts(b, "max(");
            uref(P, b, a[1]);
            ta_buf_puts(b, ",");
            uref(P, b, a[1]);
            ta_buf_puts(b, ")");
        } else {
            arg_text(P, b, a[1], c);
        }
        ta_buf_puts(b, ")");
        break;
    case S_NEG:
        ta_buf_puts(b, "(-");
        arg_text(P, b, a[0], c);
        ta_buf_puts(b, ")");
        break;
    case S_MIN: case S_MAX: case S_ATAN2:
        ta_buf_puts(b, s->op == S_MIN ? "min(" : s->op == S_MAX ? "max(" : "atan2(");
        arg_text(P, b, a[0], c);
        ta_buf_puts(b, ",");
        arg_text(P, b, a[1], c);
        ta_buf_puts(b, ")");
        break;
    case S_ABS:
        ta_buf_puts(b, "abs(");
        arg_text(P, b, a[0], c);
        ta_buf_puts(b, ")");
        break;
    case S_FLOOR: case S_INT: case S_SQRT:
        ta_buf_printf(b, "%s(", fn1[s->op - S_FLOOR]);
        arg_text(P, b, a[0], c);
        ta_buf_puts(b, ")");
        break;
    case S_EXP: case S_SIN: case S_COS:
        ta_buf_printf(b, "%s(", fn1b[s->op - S_EXP]);
        arg_text(P, b, a[0], c);
        ta_buf_puts(b, ")");
        break;
    case S_POW:
        ta_buf_puts(b, "pow(");
        arg_text(P, b, a[0], c);
        ta_buf_puts(b, ",");
        if (c->fn && P->n[a[1]].uniform) {
            /* pow(x, 2..5) would become products */
            ta_buf_puts(b, "max(");
            uref(P, b, a[1]);
            ta_buf_puts(b, ",");
            uref(P, b, a[1]);
            ta_buf_puts(b, ")");
        } else {
            arg_text(P, b, a[1], c);
        }
        ta_buf_puts(b, ")");
        break;
    case S_SEL:
        ta_buf_puts(b, "select(");
        for (k = 0; k < 3; k++) {
            if (k)
                ta_buf_puts(b, ",");
            arg_text(P, b, a[k], c);
        }
        ta_buf_puts(b, ")");
        break;
    case S_CALL:
        ta_buf_printf(b, "%s(", helper_name(P, s->aux));
        for (k = 0; k < s->nargs; k++) {
            if (k)
                ta_buf_puts(b, ",");
            arg_text(P, b, a[k], c);
        }
        ta_buf_puts(b, ")");
        if (s->aux >= SPL_AUX)
            ta_buf_puts(b, s->num == 0 ? ".x" : s->num == 1 ? ".y" : ".z");
        break;
    }
}

/* ------------------------------------------------------------------------
 * Fixed helpers.
 */

static void fn_head(struct pov *P, struct ta_buf *b, const char *name, int nparams)
{
    int k;
    ta_buf_printf(b, "#declare %s = function(", name);
    for (k = 0; k < nparams; k++)
        ta_buf_printf(b, "%s%s", k ? ", " : "", P->pool[k]);
    ta_buf_puts(b, ") {\n  ");
}

static void t_perm(struct ta_buf *b, const char *v)
{
    ta_buf_printf(b, "mod((((34*%s)+10)*%s),289)", v, v);
}

/* perm(v + 1), in exact integers */
static void t_perm1(struct ta_buf *b, const char *v)
{
    ta_buf_printf(b, "mod((((34*%s)+44)*(%s+1)),289)", v, v);
}

static void t_fade(struct ta_buf *b, const char *t)
{
    ta_buf_printf(b, "(((%s*%s)*%s)*((%s*((%s*6)-15))+10))", t, t, t, t, t);
}

static void t_lerp(struct ta_buf *b, const char *t, const char *a, const char *c)
{
    ta_buf_printf(b, "(%s+(%s*(%s-%s)))", a, t, c, a);
}

/* The gradient tables of lib/noise_tmpl.h: Perlin's improved-noise set
 * (3-D, h mod 16) and the 32 edge directions of the 4-cube (h mod 32: a
 * zero on axis g >> 3, the signs of bits 0, 1, 2 on the other axes). */
static const signed char grad3_tab[16][3] = {
    { 1, 1, 0 }, { -1, 1, 0 }, { 1, -1, 0 }, { -1, -1, 0 },
    { 1, 0, 1 }, { -1, 0, 1 }, { 1, 0, -1 }, { -1, 0, -1 },
    { 0, 1, 1 }, { 0, -1, 1 }, { 0, 1, -1 }, { 0, -1, -1 },
    { 1, 1, 0 }, { 0, -1, 1 }, { -1, 1, 0 }, { 0, -1, -1 },
};

static void grad4_entry(int g, signed char out[4])
{
    int z = g >> 3, s = g & 7;
    out[0] = (signed char)(z == 0 ? 0 : ((s & 1) ? -1 : 1));
    out[1] = (signed char)(z == 1 ? 0 : (((s >> (z < 1 ? 0 : 1)) & 1) ? -1 : 1));
    out[2] = (signed char)(z == 2 ? 0 : (((s >> (z < 2 ? 1 : 2)) & 1) ? -1 : 1));
    out[3] = (signed char)(z == 3 ? 0 : (((s >> 2) & 1) ? -1 : 1));
}

/* The dot product with a gradient of +-1/0 components, in the order
 * ((g0 x + g1 y) + g2 z) + g3 w with the zero terms left out. */
static void t_dot(struct ta_buf *b, const signed char *g, const char *const *d, int dim)
{
    int k, n = 0, first = 1;
    for (k = 0; k < dim; k++)
        n += g[k] != 0;
    for (k = 1; k < n; k++)
        ta_buf_puts(b, "(");
    for (k = 0; k < dim; k++) {
        if (!g[k])
            continue;
        if (first) {
            if (g[k] < 0)
                ta_buf_printf(b, "(-%s)", d[k]);
            else
                ta_buf_puts(b, d[k]);
            first = 0;
        } else {
            ta_buf_printf(b, "%s%s)", g[k] < 0 ? "-" : "+", d[k]);
        }
    }
    if (first)
        ta_buf_puts(b, "0");
}

static void t_grad_leaf(struct ta_buf *b, int g, const char *const *d, int dim)
{
    signed char e[4];
    if (dim == 3) {
        memcpy(e, grad3_tab[g], 3);
        e[3] = 0;
    } else {
        grad4_entry(g, e);
    }
    t_dot(b, e, d, dim);
}

/* A select() tree over the gradient index h in lo..hi. */
static void t_grad(struct ta_buf *b, const char *h, int lo, int hi, const char *const *d, int dim)
{
    int mid;
    if (lo == hi) {
        t_grad_leaf(b, lo, d, dim);
        return;
    }
    if (hi == lo + 1) {
        ta_buf_printf(b, "select((%s-%d),", h, hi);
        t_grad_leaf(b, lo, d, dim);
        ta_buf_puts(b, ",");
        t_grad_leaf(b, hi, d, dim);
        ta_buf_puts(b, ")");
        return;
    }
    mid = (lo + hi) / 2;
    ta_buf_printf(b, "select((%s-%d),", h, mid);
    t_grad(b, h, lo, mid - 1, d, dim);
    ta_buf_puts(b, ",");
    t_grad_leaf(b, mid, d, dim);
    ta_buf_puts(b, ",");
    t_grad(b, h, mid + 1, hi, d, dim);
    ta_buf_puts(b, ")");
}

static void t_cell(struct ta_buf *b, const char *v, const char *t)
{
    ta_buf_printf(b, "mod((floor(mod(%s,289))+%s),289)", v, t);
}

/* The last stage of the noise chains: function(t, a, b) = scale * lerp. */
static void t_last_stage(struct pov *P, struct ta_buf *b, const char *name, const char *scale)
{
    char (*q)[48] = P->pool;
    fn_head(P, b, name, 3);
    ta_buf_printf(b, "(%s*", scale);
    t_lerp(b, q[0], q[1], q[2]);
    ta_buf_puts(b, ")\n}\n");
}

/* A lerp stage of the noise chains: function(t, p1 .. p_npass, a0, b0, a1,
 * b1, ...) calling next(p1 .. p_npass, lerp(t, a0, b0), ...). */
static void t_lerp_stage(struct pov *P, struct ta_buf *b, const char *name, const char *next,
                         int npass, int nlerps)
{
    char (*q)[48] = P->pool;
    int k;
    fn_head(P, b, name, 1 + npass + 2 * nlerps);
    ta_buf_printf(b, "%s(", next);
    for (k = 0; k < npass; k++)
        ta_buf_printf(b, "%s,", q[1 + k]);
    for (k = 0; k < nlerps; k++) {
        if (k)
            ta_buf_puts(b, ",");
        t_lerp(b, q[0], q[1 + npass + 2 * k], q[2 + npass + 2 * k]);
    }
    ta_buf_puts(b, ")\n}\n");
}

/* The gradient stage: function(f_1 .. f_dim, h over the 2^dim corners)
 * calling next(the fades, each corner's gradient dot its offsets), with
 * the corner bits in axis order (bit k: f_k - 1 instead of f_k). */
static void t_grad_stage(struct pov *P, struct ta_buf *b, const char *name, const char *next,
                         int dim)
{
    char (*q)[48] = P->pool;
    char g[4][64];
    int k, s, nc = 1 << dim;
    fn_head(P, b, name, dim + nc);
    for (k = 0; k < dim; k++)
        snprintf(g[k], sizeof(g[k]), "(%s-1)", q[k]);
    ta_buf_printf(b, "%s(", next);
    for (k = 0; k < dim; k++) {
        t_fade(b, q[k]);
        ta_buf_puts(b, ",");
    }
    for (s = 0; s < nc; s++) {
        const char *d[4];
        for (k = 0; k < dim; k++)
            d[k] = (s >> k) & 1 ? g[k] : q[k];
        ta_buf_puts(b, "\n  ");
        t_grad(b, q[dim + s], 0, dim == 3 ? 15 : 31, d, dim);
        ta_buf_puts(b, s < nc - 1 ? "," : ")\n}\n");
    }
}

/* Exact signed 3-D noise: function(x, y, z, 289 + seed) in 8 stages. */
static void helper_sn3(struct pov *P, struct ta_buf *b, const char *entry)
{
    char nm[8][48];
    char (*q)[48] = P->pool;
    int k, s;
    snprintf(nm[0], sizeof(nm[0]), "%s", entry);
    for (k = 1; k < 8; k++)
        ta_names_fresh(P->names, "n", nm[k], sizeof(nm[k]));
    ta_buf_puts(b, "// exact signed 3-D noise (lib/noise_tmpl.h): function(x, y, z, 289 + seed)\n");
    /* stage 7: (w, e, f) -> 0.96 lerp; 6: (v, w, a, b, c, d); 5: (u, v, w,
     * n000, n100, n010, n110, n001, n101, n011, n111) */
    t_last_stage(P, b, nm[7], "0.96");
    t_lerp_stage(P, b, nm[6], nm[7], 1, 2);
    t_lerp_stage(P, b, nm[5], nm[6], 2, 4);
    /* stage 4: (fx, fy, fz, h000 .. h111) -> fades and gradients */
    t_grad_stage(P, b, nm[4], nm[5], 3);
    /* stage 3: (fx, fy, fz, aa+Z, ab+Z, ba+Z, bb+Z) -> hashes mod 16 in the
     * order 000 100 010 110 001 101 011 111 */
    fn_head(P, b, nm[3], 7);
    ta_buf_printf(b, "%s(%s,%s,%s", nm[4], q[0], q[1], q[2]);
    {
        static const int order[4] = { 3, 5, 4, 6 };
        for (s = 0; s < 8; s++) {
            ta_buf_puts(b, ",mod(");
            if (s < 4)
                t_perm(b, q[order[s]]);
            else
                t_perm1(b, q[order[s - 4]]);
            ta_buf_puts(b, ",16)");
        }
    }
    ta_buf_puts(b, ")\n}\n");
    /* stage 2: (fx, fy, fz, Z, a+Y, b+Y) */
    fn_head(P, b, nm[2], 6);
    ta_buf_printf(b, "%s(%s,%s,%s", nm[3], q[0], q[1], q[2]);
    for (k = 0; k < 2; k++) {
        ta_buf_puts(b, ",(");
        t_perm(b, q[4 + k]);
        ta_buf_printf(b, "+%s),(", q[3]);
        t_perm1(b, q[4 + k]);
        ta_buf_printf(b, "+%s)", q[3]);
    }
    ta_buf_puts(b, ")\n}\n");
    /* stage 1: (fx, fy, fz, X, Y, Z) */
    fn_head(P, b, nm[1], 6);
    ta_buf_printf(b, "%s(%s,%s,%s,%s,(", nm[2], q[0], q[1], q[2], q[5]);
    t_perm(b, q[3]);
    ta_buf_printf(b, "+%s),(", q[4]);
    t_perm1(b, q[3]);
    ta_buf_printf(b, "+%s))\n}\n", q[4]);
    /* stage 0: (x, y, z, 289 + seed) */
    fn_head(P, b, nm[0], 4);
    ta_buf_printf(b, "%s((%s-floor(%s)),(%s-floor(%s)),(%s-floor(%s)),", nm[1], q[0], q[0], q[1],
                  q[1], q[2], q[2]);
    for (k = 0; k < 3; k++) {
        t_cell(b, q[k], q[3]);
        ta_buf_puts(b, k < 2 ? "," : ")\n}\n");
    }
}

/* Exact signed 4-D noise: function(x, y, z, w, 289 + seed, wp, wp + seed % wp). */
static void helper_sn4(struct pov *P, struct ta_buf *b, const char *entry)
{
    char nm[10][48];
    char (*q)[48] = P->pool;
    int k, s;
    snprintf(nm[0], sizeof(nm[0]), "%s", entry);
    for (k = 1; k < 10; k++)
        ta_names_fresh(P->names, "n", nm[k], sizeof(nm[k]));
    ta_buf_puts(b, "// exact signed 4-D noise (lib/noise_tmpl.h): function(x, y, z, w, 289 + seed,"
                   " wperiod, wperiod + seed % wperiod)\n");
    /* stage 9: (t, r0, r1) -> 0.64 lerp; 8: (s, t, y0a, y1a, y0b, y1b); 7:
     * (v, s, t, A0, B0, C0, D0, A1, B1, C1, D1); 6: (u, v, s, t, n x 16) */
    t_last_stage(P, b, nm[9], "0.64");
    t_lerp_stage(P, b, nm[8], nm[9], 1, 2);
    t_lerp_stage(P, b, nm[7], nm[8], 2, 4);
    t_lerp_stage(P, b, nm[6], nm[7], 3, 8);
    /* stage 5: (fx, fy, fz, fw, h x 16) -> fades and gradients */
    t_grad_stage(P, b, nm[5], nm[6], 4);
    /* stage 4: (fx, fy, fz, fw, W, W1, aaa, aba, baa, bba, aab, abb, bab, bbb)
     * -> hashes mod 32, for W then W1, in the order 000 100 010 110 001 101
     * 011 111 (aaa baa aba bba aab bab abb bbb) */
    fn_head(P, b, nm[4], 14);
    ta_buf_printf(b, "%s(%s,%s,%s,%s", nm[5], q[0], q[1], q[2], q[3]);
    {
        static const int order[8] = { 6, 8, 7, 9, 10, 12, 11, 13 };
        for (k = 0; k < 2; k++)
            for (s = 0; s < 8; s++) {
                char v[112];
                snprintf(v, sizeof(v), "(%s+%s)", q[order[s]], q[4 + k]);
                ta_buf_puts(b, ",mod(");
                t_perm(b, v);
                ta_buf_puts(b, ",32)");
            }
    }
    ta_buf_puts(b, ")\n}\n");
    /* stage 3: (fx, fy, fz, fw, W, W1, aa+Z, ab+Z, ba+Z, bb+Z) */
    fn_head(P, b, nm[3], 10);
    ta_buf_printf(b, "%s(%s,%s,%s,%s,%s,%s", nm[4], q[0], q[1], q[2], q[3], q[4], q[5]);
    for (k = 0; k < 4; k++) {
        ta_buf_puts(b, ",");
        t_perm(b, q[6 + k]);
    }
    for (k = 0; k < 4; k++) {
        ta_buf_puts(b, ",");
        t_perm1(b, q[6 + k]);
    }
    ta_buf_puts(b, ")\n}\n");
    /* stage 2: (fx, fy, fz, fw, Z, W, W1, a+Y, b+Y) */
    fn_head(P, b, nm[2], 9);
    ta_buf_printf(b, "%s(%s,%s,%s,%s,%s,%s", nm[3], q[0], q[1], q[2], q[3], q[5], q[6]);
    for (k = 0; k < 2; k++) {
        ta_buf_puts(b, ",(");
        t_perm(b, q[7 + k]);
        ta_buf_printf(b, "+%s),(", q[4]);
        t_perm1(b, q[7 + k]);
        ta_buf_printf(b, "+%s)", q[4]);
    }
    ta_buf_puts(b, ")\n}\n");
    /* stage 1: (fx, fy, fz, fw, X, Y, Z, W, wp) */
    fn_head(P, b, nm[1], 9);
    ta_buf_printf(b, "%s(%s,%s,%s,%s,%s,%s,mod((%s+1),%s),(", nm[2], q[0], q[1], q[2], q[3],
                  q[6], q[7], q[7], q[8]);
    t_perm(b, q[4]);
    ta_buf_printf(b, "+%s),(", q[5]);
    t_perm1(b, q[4]);
    ta_buf_printf(b, "+%s))\n}\n", q[5]);
    /* stage 0: (x, y, z, w, 289 + seed, wp, wp + seed % wp) */
    fn_head(P, b, nm[0], 7);
    ta_buf_printf(b, "%s(", nm[1]);
    for (k = 0; k < 4; k++)
        ta_buf_printf(b, "(%s-floor(%s)),", q[k], q[k]);
    for (k = 0; k < 3; k++) {
        t_cell(b, q[k], q[4]);
        ta_buf_puts(b, ",");
    }
    ta_buf_printf(b, "mod((floor(mod(%s,%s))+%s),%s),%s)\n}\n", q[3], q[5], q[6], q[5], q[5]);
}

static void emit_fixed(struct pov *P, struct ta_buf *b, int h)
{
    char (*q)[48] = P->pool;
    char nm[4][48];
    switch (h) {
    case FH_MOD:
        ta_names_fresh(P->names, "mod", P->fixed_name[h], sizeof(P->fixed_name[h]));
        ta_buf_puts(b, "// RSL mod: a - b*floor(a/b)\n");
        fn_head(P, b, P->fixed_name[h], 2);
        ta_buf_printf(b, "(%s-(%s*floor((%s/%s))))\n}\n", q[0], q[1], q[0], q[1]);
        break;
    case FH_SMOOTH:
        ta_names_fresh(P->names, "ssp", nm[0], sizeof(nm[0]));
        ta_names_fresh(P->names, "ss", P->fixed_name[h], sizeof(P->fixed_name[h]));
        ta_buf_puts(b, "// smoothstep(lo, hi, x)\n");
        fn_head(P, b, nm[0], 1);
        ta_buf_printf(b, "((%s*%s)*(3-(2*%s)))\n}\n", q[0], q[0], q[0]);
        fn_head(P, b, P->fixed_name[h], 3);
        ta_buf_printf(b, "select((%s-%s),0,select((%s-%s),%s(((%s-%s)/(%s-%s))),1))\n}\n", q[2],
                      q[0], q[2], q[1], nm[0], q[2], q[0], q[1], q[0]);
        break;
    case FH_SN3:
        ta_names_fresh(P->names, "sn", P->fixed_name[h], sizeof(P->fixed_name[h]));
        helper_sn3(P, b, P->fixed_name[h]);
        break;
    case FH_SN4:
        ta_names_fresh(P->names, "sn", P->fixed_name[h], sizeof(P->fixed_name[h]));
        helper_sn4(P, b, P->fixed_name[h]);
        break;
    case FH_NN3:
        ta_names_fresh(P->names, "nn", P->fixed_name[h], sizeof(P->fixed_name[h]));
        ta_buf_puts(b, "// native noise in [0,1]: function(x, y, z, seed), POV-Ray's generator 2"
                       " (values differ from texanim's reference noise)\n");
        fn_head(P, b, P->fixed_name[h], 4);
        ta_buf_printf(b, "f_noise_generator((%s+(%s*1.7)),(%s+(%s*3.1)),(%s+(%s*2.3)),2)\n}\n",
                      q[0], q[3], q[1], q[3], q[2], q[3]);
        break;
    case FH_NN4:
        ta_names_fresh(P->names, "nn", P->fixed_name[h], sizeof(P->fixed_name[h]));
        ta_names_fresh(P->names, "nn", nm[0], sizeof(nm[0]));
        ta_names_fresh(P->names, "nn", nm[1], sizeof(nm[1]));
        ta_buf_puts(b, "// native 4-D noise in [0,1]: function(x, y, z, w, wperiod, wperiod + seed %"
                       " wperiod), two 3-D slices blended over the w cell\n");
        fn_head(P, b, nm[1], 3);
        t_lerp(b, q[0], q[1], q[2]);
        ta_buf_puts(b, "\n}\n");
        fn_head(P, b, nm[0], 6);
        ta_buf_printf(b, "%s(", nm[1]);
        t_fade(b, q[3]);
        ta_buf_printf(b, ",%s(%s,%s,%s,%s),%s(%s,%s,%s,mod((%s+1),%s)))\n}\n",
                      P->fixed_name[FH_NN3], q[0], q[1], q[2], q[4], P->fixed_name[FH_NN3], q[0],
                      q[1], q[2], q[4], q[5]);
        fn_head(P, b, P->fixed_name[h], 6);
        ta_buf_printf(b, "%s(%s,%s,%s,(%s-floor(%s)),mod((floor(mod(%s,%s))+%s),%s),%s)\n}\n",
                      nm[0], q[0], q[1], q[2], q[3], q[3], q[3], q[4], q[5], q[4], q[4]);
        break;
    default:
        break;
    }
}

/* A spline as a function of one parameter returning a vector (3 channels,
 * or the value in .x). */
static void emit_spline(struct pov *P, struct ta_buf *b, struct pspline *sp)
{
    int j, ch;
    ta_names_fresh(P->names, "sp", sp->name, sizeof(sp->name));
    ta_buf_printf(b, "// %s spline over %d knots (POV-Ray's own)\n",
                  sp->linear ? "linear" : "catmull-rom", sp->nk);
    ta_buf_printf(b, "#declare %s = function { spline { %s\n", sp->name,
                  sp->linear ? "linear_spline" : "cubic_spline");
    for (j = 0; j < sp->nk; j++) {
        ta_buf_puts(b, "  ");
        lit(P, b, (double)(j - 1) / (double)(sp->nk - 3));
        ta_buf_puts(b, ", <");
        for (ch = 0; ch < (sp->vec ? 3 : 2); ch++) {
            if (ch)
                ta_buf_puts(b, ", ");
            if (sp->vec || ch == 0)
                uref(P, b, sp->knot[ch][j]);
            else
                ta_buf_puts(b, "0");
        }
        ta_buf_puts(b, ">\n");
    }
    ta_buf_puts(b, "} }\n");
}

/* A fractal sum helper: function(x, y, z[, w]). */
static void emit_dhelper(struct pov *P, struct ta_buf *b, struct dhelper *d)
{
    char (*q)[48] = P->pool;
    int k, np = d->four ? 4 : 3;
    ta_names_fresh(P->names, "fb", d->name, sizeof(d->name));
    ta_buf_printf(b, "// %s%s, seed %d%s\n", d->turb ? "turbulence" : "fbm", d->four ? " 4-D" : "",
                  (int)d->seed, d->guarded ? ": octaves chosen at parse time" : "");
    fn_head(P, b, d->name, np);
    if (d->guarded) {
        for (k = 0; k < d->nterms; k++)
            ta_buf_puts(b, "(");
        ta_buf_puts(b, "0");
    } else {
        if (d->nterms == 0)
            ta_buf_puts(b, "0");
        for (k = 1; k < d->nterms; k++)
            ta_buf_puts(b, "(");
    }
    for (k = 0; k < d->nterms; k++) {
        int sm = seedm(seedm(d->seed) + k), c;
        if (d->guarded) {
            ta_buf_printf(b, "\n#if (");
            uref(P, b, d->nb);
            ta_buf_printf(b, " > %d)\n  +", k);
        } else if (k) {
            ta_buf_puts(b, "\n  +");
        }
        ta_buf_puts(b, "(");
        if (!isnumv(P, d->w[k], 1.0)) {
            uref(P, b, d->w[k]);
            ta_buf_puts(b, "*");
        }
        ta_buf_puts(b, d->turb ? "abs(" : "");
        if (P->native)
            ta_buf_printf(b, "((2*%s(", P->fixed_name[d->four ? FH_NN4 : FH_NN3]);
        else
            ta_buf_printf(b, "%s(", P->fixed_name[d->four ? FH_SN4 : FH_SN3]);
        for (c = 0; c < np; c++) {
            if (isnumv(P, d->f[k], 1.0)) {
                ta_buf_printf(b, "%s,", q[c]);
                continue;
            }
            ta_buf_printf(b, "(%s*", q[c]);
            uref(P, b, d->f[k]);
            ta_buf_puts(b, "),");
        }
        if (P->native) {
            if (d->four)
                ta_buf_printf(b, "%d,%d))-1)", d->wp, d->wp + sm % d->wp);
            else
                ta_buf_printf(b, "%d))-1)", sm);
        } else {
            if (d->four)
                ta_buf_printf(b, "%d,%d,%d)", 289 + sm, d->wp, d->wp + sm % d->wp);
            else
                ta_buf_printf(b, "%d)", 289 + sm);
        }
        ta_buf_puts(b, d->turb ? "))" : ")");
        if (d->guarded)
            ta_buf_puts(b, "\n#end\n  )");
        else if (k)
            ta_buf_puts(b, ")");
    }
    ta_buf_puts(b, "\n}\n");
}

/* ------------------------------------------------------------------------
 * Marking what is used.
 */

static int mark_all(struct pov *P)
{
    uint32_t *stack;
    size_t sp = 0, cap = P->nn + 16, i;
    stack = malloc(cap * sizeof(*stack));
    if (!stack)
        return pov_fail(P, TA_ERR_NOMEM, "out of memory");
    for (i = 0; i < 4; i++) {
        if (!P->mark[P->roots[i]]) {
            P->mark[P->roots[i]] = 1;
            stack[sp++] = P->roots[i];
        }
    }
    while (sp) {
        uint32_t id = stack[--sp], k;
        const struct snode *s = &P->n[id];
        uint32_t deps[3 * TA_SPLINE_MAX_KNOTS + 2 * POV_MAX_UNROLL + 16];
        uint32_t nd = 0;
        if (s->op == S_CALL && s->aux >= SPL_AUX) {
            struct pspline *ps = &P->spl[s->aux - SPL_AUX];
            if (!ps->used) {
                int j, ch;
                ps->used = 1;
                for (j = 0; j < ps->nk; j++)
                    for (ch = 0; ch < (ps->vec ? 3 : 1); ch++)
                        deps[nd++] = ps->knot[ch][j];
            }
        } else if (s->op == S_CALL) {
            if (s->aux < FH_COUNT) {
                P->fixed_used[s->aux] = 1;
            } else {
                struct dhelper *d = &P->dh[s->aux - FH_COUNT];
                if (!d->used) {
                    int j;
                    d->used = 1;
                    P->fixed_used[P->native ? (d->four ? FH_NN4 : FH_NN3)
                                            : (d->four ? FH_SN4 : FH_SN3)] = 1;
                    if (d->guarded)
                        deps[nd++] = d->nb;
                    for (j = 0; j < d->nterms; j++) {
                        deps[nd++] = d->w[j];
                        deps[nd++] = d->f[j];
                    }
                }
            }
        }
        for (k = 0; k < s->nargs; k++)
            deps[nd++] = P->a[s->args + k];
        for (k = 0; k < nd; k++) {
            uint32_t a = deps[k];
            if (P->mark[a])
                continue;
            P->mark[a] = 1;
            if (sp == cap) {
                size_t nc = cap * 2;
                uint32_t *ns = realloc(stack, nc * sizeof(*ns));
                if (!ns) {
                    free(stack);
                    return pov_fail(P, TA_ERR_NOMEM, "out of memory");
                }
                stack = ns;
                cap = nc;
            }
            stack[sp++] = a;
        }
    }
    free(stack);
    if (P->fixed_used[FH_NN4])
        P->fixed_used[FH_NN3] = 1;
    return 0;
}

/* ------------------------------------------------------------------------
 * Chains of functions.
 */

struct chain {
    uint32_t root;
    uint32_t *list;       /* varying nodes reachable from the root, ascending */
    size_t nlist;
    uint32_t *uses;       /* per node: references from the list */
    unsigned char *in;    /* per node: in the list */
    unsigned char *force; /* per node: always recomputed, never a parameter */
    unsigned char *mat;   /* per node: passed as a parameter */
    int *depth, *size;    /* per node: of its expansion */
    int *level;           /* per node: stage that receives it (mat) */
    int *lvlin;           /* per node: highest level its expansion reads */
    int *last;            /* per node: last stage that reads it (mat) */
    const char **pname;   /* per node: name in the current stage */
    uint32_t *params, *nparams; /* scratch: a stage's parameters */
    int K;                /* the last stage */
};

static int cmp_u32(const void *x, const void *y)
{
    uint32_t a = *(const uint32_t *)x, b = *(const uint32_t *)y;
    return a < b ? -1 : a > b;
}

static int is_point(const struct pov *P, uint32_t id)
{
    int op = P->n[id].op;
    return op == S_X || op == S_Y || op == S_Z;
}

/* Records, for the expression of `id` evaluated at stage `st`, the last
 * use of every parameter it reads. */
static void note_uses(struct pov *P, struct chain *c, uint32_t id, int st, int top)
{
    const struct snode *s = &P->n[id];
    uint32_t k;
    if (s->uniform)
        return;
    if (!top && c->mat[id]) {
        if (c->last[id] < st)
            c->last[id] = st;
        return;
    }
    for (k = 0; k < s->nargs; k++)
        note_uses(P, c, P->a[s->args + k], st, 0);
}

/* The parameters of stage k + 1 (the values of level <= k + 1 read at
 * stage k + 1 or later), ascending; returns their number. */
static size_t stage_params(const struct chain *c, int k, uint32_t *out)
{
    size_t i, n = 0;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i];
        if (c->mat[id] && c->level[id] <= k + 1 && c->last[id] >= k + 1)
            out[n++] = id;
    }
    return n;
}

/* Decides which values become parameters and at which stage. Returns 0,
 * or the number of a stage with more than POV_MAX_PARAMS parameters
 * (their ids in c->nparams, *np of them). */
static int chain_plan(struct pov *P, struct chain *c, size_t *np)
{
    size_t i;
    int k;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i], k2;
        const struct snode *s = &P->n[id];
        int d = 0, z = 1, li = 0;
        c->mat[id] = 0;
        c->level[id] = 0;
        if (is_point(P, id)) {
            c->mat[id] = 1;
            c->depth[id] = 0;
            c->size[id] = 1;
            c->lvlin[id] = 0;
            continue;
        }
        for (k2 = 0; k2 < s->nargs; k2++) {
            uint32_t a = P->a[s->args + k2];
            if (P->n[a].uniform) {
                z++;
                continue;
            }
            if (c->mat[a]) {
                z++;
                if (c->level[a] > li)
                    li = c->level[a];
            } else {
                if (c->depth[a] > d)
                    d = c->depth[a];
                z += c->size[a];
                if (c->lvlin[a] > li)
                    li = c->lvlin[a];
            }
        }
        c->depth[id] = d + 1;
        c->size[id] = z;
        c->lvlin[id] = li;
        if (id != c->root && !c->force[id] &&
            (c->uses[id] > 1 || d + 1 > POV_MAX_DEPTH || z > POV_MAX_SIZE)) {
            c->mat[id] = 1;
            c->level[id] = li + 1;
        }
    }
    c->K = c->mat[c->root] ? 0 : c->lvlin[c->root];
    for (i = 0; i < c->nlist; i++)
        c->last[c->list[i]] = -1;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i];
        if (c->mat[id] && !is_point(P, id))
            note_uses(P, c, id, c->level[id] - 1, 1);
    }
    if (c->mat[c->root])
        c->last[c->root] = 0;
    else
        note_uses(P, c, c->root, c->K, 1);
    for (k = 0; k < c->K; k++) {
        *np = stage_params(c, k, c->nparams);
        if (*np > POV_MAX_PARAMS)
            return k + 1;
    }
    return 0;
}

static int cmp_size(const void *x, const void *y, const int *size)
{
    uint32_t a = *(const uint32_t *)x, b = *(const uint32_t *)y;
    if (size[a] != size[b])
        return size[a] < size[b] ? -1 : 1;
    return a < b ? -1 : a > b;
}

/* Too many live values: recompute the cheapest ones where they are used
 * instead of passing them on. Returns 1 when something changed. */
static int chain_demote(struct pov *P, struct chain *c, size_t np)
{
    size_t i, j, n = 0, want = np - POV_MAX_PARAMS;
    uint32_t *cand = c->params;
    for (i = 0; i < np; i++) {
        uint32_t id = c->nparams[i];
        if (!is_point(P, id) && c->size[id] <= 64 && c->depth[id] <= POV_MAX_DEPTH / 2)
            cand[n++] = id;
    }
    /* insertion sort by size (small lists) */
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && cmp_size(&cand[j - 1], &cand[j], c->size) > 0; j--) {
            uint32_t t = cand[j];
            cand[j] = cand[j - 1];
            cand[j - 1] = t;
        }
    for (i = 0; i < n && i < want; i++)
        c->force[cand[i]] = 1;
    return n > 0;
}

static int emit_chain(struct pov *P, struct ta_buf *out, uint32_t root, const char *entry)
{
    struct chain c;
    uint32_t *stack = NULL;
    size_t sp = 0, i, np = 0, nnp = 0;
    int K = 0, k, r = 0, tries;
    char (*stname)[48] = NULL;
    struct ta_buf *stages = NULL;
    struct ectx ec;
    memset(&c, 0, sizeof(c));
    if (P->n[root].uniform) {
        ta_buf_printf(out, "#declare %s = function(x, y, z) { ", entry);
        uref(P, out, root);
        ta_buf_puts(out, " }\n");
        return P->failed;
    }
    c.root = root;
    c.list = malloc(P->nn * sizeof(*c.list));
    c.uses = calloc(P->nn, sizeof(*c.uses));
    c.in = calloc(P->nn, 1);
    c.force = calloc(P->nn, 1);
    c.mat = calloc(P->nn, 1);
    c.depth = calloc(P->nn, sizeof(int));
    c.size = calloc(P->nn, sizeof(int));
    c.level = calloc(P->nn, sizeof(int));
    c.lvlin = calloc(P->nn, sizeof(int));
    c.last = calloc(P->nn, sizeof(int));
    c.pname = calloc(P->nn, sizeof(*c.pname));
    c.params = malloc(P->nn * sizeof(*c.params));
    c.nparams = malloc(P->nn * sizeof(*c.nparams));
    stack = malloc(P->nn * sizeof(*stack));
    if (!c.list || !c.uses || !c.in || !c.force || !c.mat || !c.depth || !c.size || !c.level ||
        !c.lvlin || !c.last || !c.pname || !c.params || !c.nparams || !stack) {
        r = pov_fail(P, TA_ERR_NOMEM, "out of memory");
        goto done;
    }
    /* the varying nodes the root reads */
    c.in[root] = 1;
    stack[sp++] = root;
    while (sp) {
        uint32_t id = stack[--sp], k2;
        const struct snode *s = &P->n[id];
        c.list[c.nlist++] = id;
        for (k2 = 0; k2 < s->nargs; k2++) {
            uint32_t a = P->a[s->args + k2];
            if (P->n[a].uniform)
                continue;
            c.uses[a]++;
            if (!c.in[a]) {
                c.in[a] = 1;
                stack[sp++] = a;
            }
        }
    }
    qsort(c.list, c.nlist, sizeof(*c.list), cmp_u32);
    for (tries = 0;; tries++) {
        if (!chain_plan(P, &c, &np))
            break;
        if (tries == 64 || !chain_demote(P, &c, np)) {
            r = pov_fail(P, TA_ERR_LIMIT,
                         "more than 56 values are live at once: the texture is too complex "
                         "for one chain of POV-Ray functions");
            goto done;
        }
    }
    K = c.K;
    stname = calloc((size_t)K + 1, sizeof(*stname));
    stages = calloc((size_t)K + 1, sizeof(*stages));
    if (!stname || !stages) {
        r = pov_fail(P, TA_ERR_NOMEM, "out of memory");
        goto done;
    }
    snprintf(stname[0], sizeof(stname[0]), "%s", entry);
    for (k = 1; k <= K; k++)
        ta_names_fresh(P->names, "c", stname[k], sizeof(stname[k]));
    ec.pname = c.pname;
    ec.mat = c.mat;
    ec.fn = 1;
    /* stage k reads its parameters and computes the next stage's */
    for (k = 0; k <= K && !P->failed; k++) {
        struct ta_buf *b = &stages[k];
        size_t j;
        ta_buf_init(b);
        if (k == 0) {
            np = 0;
            for (i = 0; i < c.nlist; i++) {
                uint32_t id = c.list[i];
                int op = P->n[id].op;
                if (!is_point(P, id))
                    continue;
                c.pname[id] = op == S_X ? "x" : op == S_Y ? "y" : "z";
                c.params[np++] = id;
            }
            ta_buf_printf(b, "#declare %s = function(x, y, z) {\n  ", stname[0]);
        } else {
            for (j = 0; j < np; j++)
                c.pname[c.params[j]] = P->pool[j];
            fn_head(P, b, stname[k], (int)np);
        }
        if (k == K) {
            if (c.mat[root])
                ta_buf_puts(b, c.pname[root]);
            else
                expr(P, b, root, &ec);
            ta_buf_puts(b, "\n}\n");
        } else {
            nnp = stage_params(&c, k, c.nparams);
            ta_buf_printf(b, "%s(", stname[k + 1]);
            for (j = 0; j < nnp; j++) {
                uint32_t id = c.nparams[j];
                if (j)
                    ta_buf_puts(b, ",\n  ");
                if (c.level[id] <= k) {
                    if (!c.pname[id]) {
                        r = pov_fail(P, TA_ERR_INVAL, "internal: lost a live value");
                        goto done;
                    }
                    ta_buf_puts(b, c.pname[id]);
                } else {
                    expr(P, b, id, &ec);
                }
            }
            ta_buf_puts(b, ")\n}\n");
        }
        for (j = 0; j < np; j++)
            c.pname[c.params[j]] = NULL;
        if (k < K) {
            memcpy(c.params, c.nparams, nnp * sizeof(*c.params));
            np = nnp;
        }
    }
    /* callees first */
    for (k = K; k >= 0; k--)
        ta_buf_append(out, &stages[k]);
    r = P->failed;
done:
    if (stages)
        for (k = 0; k <= K; k++)
            ta_buf_free(&stages[k]);
    free(stages);
    free(stname);
    free(c.list);
    free(c.uses);
    free(c.in);
    free(c.force);
    free(c.mat);
    free(c.depth);
    free(c.size);
    free(c.level);
    free(c.lvlin);
    free(c.last);
    free(c.pname);
    free(c.params);
    free(c.nparams);
    free(stack);
    return r ? r : P->failed;
}

/* ------------------------------------------------------------------------
 * The parts.
 */

static const char *const out_names[4] = { "value", "r", "g", "b" };

static int uses_time(const struct pov *P)
{
    size_t i;
    for (i = 1; i < P->nn; i++)
        if (P->mark[i] && P->n[i].op == S_TIME)
            return 1;
    return 0;
}

static int emit_include(struct pov *P, struct ta_buf *b)
{
    const char *pre = P->names->prefix;
    struct ectx ec;
    size_t i, hd, hs;
    int h, k;
    ta_buf_printf(b,
                  "// texanim: texture functions for POV-Ray 3.7 (%s noise)\n"
                  "//   %s_value(x,y,z): the texture value; %s_r/_g/_b(x,y,z): its colour\n"
                  "//   %s_pigment: that colour as a pigment; %s_normal: the value as bumps\n",
                  P->native ? "native" : "exact", pre, pre, pre, pre);
    if (P->p->time_folded) {
        ta_buf_puts(b, "// time folded: the frame at t = ");
        ta_buf_num(b, P->p->folded_ntime);
        ta_buf_puts(b, "\n");
    }
    if (P->native) {
        ta_buf_puts(b, "// native mode: POV-Ray's noise; values differ from texanim's reference\n");
        if (P->fixed_used[FH_NN3] || P->fixed_used[FH_NN4])
            ta_buf_puts(b, "#include \"functions.inc\"\n");
    }
    if (!P->clock && uses_time(P))
        ta_buf_puts(b, "#ifndef (ntime) #declare ntime = 0; #end\n");
    for (i = 1; i < P->nn; i++) {
        const struct snode *s = &P->n[i];
        if (!P->mark[i] || s->op != S_PARAM)
            continue;
        ta_names_fresh(P->names, "par", P->uname[i], sizeof(P->uname[i]));
        ta_buf_printf(b, "#ifndef (%s) #declare %s = ", P->uname[i], P->uname[i]);
        lit(P, b, P->p->params[s->aux].def);
        ta_buf_puts(b, "; #end\n");
    }
    for (h = 0; h < FH_COUNT; h++)
        if (P->fixed_used[h])
            emit_fixed(P, b, h);
    /* uniform values and fractal helpers, in dependency order */
    ec.pname = NULL;
    ec.mat = NULL;
    ec.fn = 0;
    hd = 0;
    hs = 0;
    for (i = 1; i <= P->nn && !P->failed; i++) {
        const struct snode *s;
        while (hd < P->ndh && P->dh[hd].pos <= i) {
            if (P->dh[hd].used)
                emit_dhelper(P, b, &P->dh[hd]);
            hd++;
        }
        while (hs < P->nspl && P->spl[hs].pos <= i) {
            if (P->spl[hs].used)
                emit_spline(P, b, &P->spl[hs]);
            hs++;
        }
        if (i == P->nn)
            break;
        s = &P->n[i];
        if (!P->mark[i] || !s->uniform || s->op == S_NUM || s->op == S_TIME ||
            s->op == S_PARAM)
            continue;
        ta_names_fresh(P->names, "u", P->uname[i], sizeof(P->uname[i]));
        ta_buf_printf(b, "#declare %s = ", P->uname[i]);
        expr(P, b, (uint32_t)i, &ec);
        ta_buf_puts(b, ";\n");
    }
    /* the outputs */
    for (k = 0; k < 4 && !P->failed; k++) {
        char name[48];
        int j;
        snprintf(name, sizeof(name), "%s_%s", pre, out_names[k]);
        for (j = 0; j < k; j++)
            if (P->roots[j] == P->roots[k])
                break;
        if (j < k) {
            ta_buf_printf(b, "#declare %s = function(x, y, z) { %s_%s(x, y, z) }\n", name, pre,
                          out_names[j]);
            continue;
        }
        ta_buf_printf(b, "// %s\n", k ? "colour channel" : "texture value");
        emit_chain(P, b, P->roots[k], name);
    }
    if (P->roots[1] == P->roots[2] && P->roots[2] == P->roots[3]) {
        /* grey: one function instead of three */
        ta_buf_printf(b,
                      "// the colour, exactly: grey, clamped to [0,1] inside the function\n"
                      "// (a function pattern wraps values outside [0,1])\n"
                      "#declare %s_pigment = pigment {\n"
                      "  function { max(0, min(1, %s_r(x, y, z))) }\n"
                      "  color_map { [0 rgb 0] [1 rgb 1] }\n"
                      "}\n"
                      "#declare %s_normal = normal { function { %s_value(x, y, z) } }\n",
                      pre, pre, pre, pre);
        return P->failed;
    }
    ta_buf_printf(b,
                  "// the colour, exactly: each channel clamped to [0,1] inside its function\n"
                  "// (a function pattern wraps values outside [0,1])\n"
                  "#declare %s_pigment = pigment {\n"
                  "  average\n"
                  "  pigment_map {\n"
                  "    [1 function { max(0, min(1, %s_r(x, y, z))) } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]\n"
                  "    [1 function { max(0, min(1, %s_g(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }]\n"
                  "    [1 function { max(0, min(1, %s_b(x, y, z))) } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }]\n"
                  "  }\n"
                  "}\n"
                  "#declare %s_normal = normal { function { %s_value(x, y, z) } }\n",
                  pre, pre, pre, pre, pre, pre);
    return P->failed;
}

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
    lit(P, b, x);
    ta_buf_puts(b, ", ");
    lit(P, b, y);
    ta_buf_puts(b, ", ");
    lit(P, b, z);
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
                  P->clock && uses_time(P) ? " Time is the clock: render it with the animation INI."
                                           : "");
    ta_buf_puts(b, "#version 3.7;\nglobal_settings { assumed_gamma 1.0 ambient_light rgb 1 }\n");
    if (emit_include(P, b) < 0)
        return P->failed;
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
        lit(P, b, c->radius);
    } else {
        ta_buf_puts(b, "plane {\n  z, ");
        lit(P, b, v->z);
    }
    ta_buf_printf(b, "\n  texture {\n    pigment { %s_pigment }\n", P->names->prefix);
    if (c->lit) {
        ta_buf_puts(b, "    finish { ambient ");
        lit(P, b, c->ambient);
        ta_buf_puts(b, " diffuse ");
        lit(P, b, 1 - c->ambient);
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

/* The parts, in the order of pov_parts[]. */
enum { PART_SCENE, PART_INCLUDE, PART_ANIMATION, PART_INI };

extern const struct ta_emitter ta_emitter_pov;

static int emit_pov(const struct ta_emit_req *rq, struct ta_buf *b)
{
    const struct ta_prog *p = rq->p;
    const struct ta_emit_params *ep = rq->ep;
    struct ta_names *names = rq->names;
    struct ta_error *err = rq->err;
    struct pov P;
    int r, k;
    if (!p->out_color || !p->out_value || p->out_color >= p->ir.nnodes ||
        p->out_value >= p->ir.nnodes)
        return ta_fail(err, &p->log, TA_ERR_INVAL, "pov: the program has no outputs");
    memset(&P, 0, sizeof(P));
    P.p = p;
    P.ep = ep;
    P.names = names;
    P.err = err;
    P.native = rq->native;
    P.clock = rq->part == PART_ANIMATION || ta_emit_has(&ta_emitter_pov, rq, "clock");
    P.native_splines = ta_emit_has(&ta_emitter_pov, rq, "native-splines");
    if (rq->part == PART_INI)
        return emit_ini(&P, b);
    for (k = 0; k < 64; k++)
        ta_names_fresh(names, "a", P.pool[k], sizeof(P.pool[k]));
    P.nn = 1; /* id 0 is "none" */
    P.ncap = 256;
    P.n = calloc(P.ncap, sizeof(*P.n));
    if (!P.n) {
        r = ta_fail(err, &p->log, TA_ERR_NOMEM, "out of memory");
        goto done;
    }
    if (build(&P) < 0)
        goto fail;
    P.roots[0] = P.comp[p->out_value][0];
    for (k = 0; k < 3; k++)
        P.roots[1 + k] = P.comp[p->out_color][k];
    P.mark = calloc(P.nn, 1);
    P.uname = calloc(P.nn, sizeof(*P.uname));
    if (!P.mark || !P.uname) {
        pov_fail(&P, TA_ERR_NOMEM, "out of memory");
        goto fail;
    }
    if (mark_all(&P) < 0)
        goto fail;
    if (rq->part == PART_SCENE || rq->part == PART_ANIMATION)
        emit_main(&P, b);
    else
        emit_include(&P, b);
fail:
    r = P.failed;
done:
    free(P.n);
    free(P.a);
    free(P.hash);
    free(P.dh);
    free(P.spl);
    free(P.comp);
    free(P.mark);
    free(P.uname);
    return r;
}

static const struct ta_emit_part_info pov_parts[] = {
    { "scene", ".pov", "default", 1, "native-splines",
      "a complete scene: the texture's functions, the scene's camera, object and light" },
    { "include", ".inc", "default snippet", 0, "clock native-splines",
      "the texture as functions, a pigment and a normal, for one's own scenes" },
    { "animation", ".pov", "clock", 0, "native-splines",
      "one scene for every frame, timed by POV-Ray's clock" },
    { "ini", ".ini", "clock", 0, "",
      "the INI that renders the animation scene's frames" },
};

static const struct ta_emit_option_info pov_options[] = {
    { "clock", "the include reads ntime from POV-Ray's clock instead of a declared ntime" },
    { "native-splines", "catmull-rom and linear colour maps as POV-Ray's own cubic_spline and "
                        "linear_spline (slower, equal to rounding)" },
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
    .emit = emit_pov,
};
