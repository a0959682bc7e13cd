/*
 * rsl.c: the RenderMan Shading Language backend (RISpec 3.2).
 *
 * Parts:
 *   surface       PREFIX_surface(float ntime = 0; params...; [lighting
 *                 params]): the program's colour at transform("shader", P),
 *                 unlit (Ci = Os * colour) or, with option `lit`, the
 *                 plastic model
 *   displacement  PREFIX_displace(float ntime = 0; float Km = 0.1;
 *                 params...): P moved along N by Km * (value - 0.5)
 *   view          PREFIX_view(float ntime = 0; params...): the scene's view
 *                 as the reference renderer draws it (plane or sphere,
 *                 orthographic or perspective, Lambert light, background),
 *                 for the patch of the RIB (backends/rsl_view.c)
 *   rib           the scene's view, one frame block per frame, binding ntime
 *                 on the Surface line (backends/rsl_view.c)
 *   snippet       the helper functions and a block that computes
 *                 PREFIX_value and PREFIX_color from PREFIX_P and ntime, to
 *                 paste into one's own shader
 *
 * The program is the expansion of lib/expand.c in its float form (every
 * hash intermediate an integer below 2^23, exact in IEEE single
 * precision), with every helper a function, printed by the C-family
 * printer (backends/cfamily.c) through the shared templates and the
 * overrides below: the same operations in the same order as ta_xevalf,
 * which the tests run in CI. IR vectors are points; the colour is
 * converted at the end. Values that depend only on ntime and the
 * parameters are uniform locals.
 *
 * Native mode keeps the renderer's noise: NOISE3 = noise(p), NOISE4 =
 * noise(p, w) (pnoise with a w period when one is asked for), VNOISE3 =
 * point noise(p), seeds as point offsets; signed noise and fractal sums
 * are built from them by the expansion. Native mode, and option
 * `native-splines` in exact mode, keep catmull-rom and linear splines with
 * uniform knots as the built-in spline() (the same end behaviour as ours,
 * equal only to rounding).
 *
 * RSL rules kept: booleans only from relations (the templates' ?:
 * conditions are relations), exactly one return per function, no
 * recursion (functions are printed before their callers), no arrays.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cfamily.h"
#include "internal.h"
#include "rsl.h"
#include "cview.h"
#include "rsl_view.h"
#include "texanim/noise.h"
#include "texanim/spline.h"

extern const struct ta_emitter ta_emitter_rsl;

/* The parts, in the order of rsl_parts[]. */
enum { PART_SURFACE, PART_DISPLACEMENT, PART_VIEW, PART_RIB, PART_SNIPPET };

struct rsl {
    const struct ta_prog *p;
    const struct ta_emit_params *ep;
    struct ta_names *names;
    int native, lit, splines;
};

/* Native-mode seed offsets: seed s moves the point by s * these (binary
 * fractions, so s times them prints short). */
static const double seed_offset[3] = { 1.75, 2.375, 3.125 };
/* pnoise's period along the point axes (native NOISE4 with a w period). */
#define NATIVE_PPERIOD 256

/* RSL spells vectors as points and their parts with xcomp() etc. */
static const struct ta_tmpl_over rsl_over[] = {
    { TA_OP_VEC, "point(%0, %1, %2)" },
    { TA_OP_VX, "xcomp(%0)" },
    { TA_OP_VY, "ycomp(%0)" },
    { TA_OP_VZ, "zcomp(%0)" },
    { TA_OP_VMUL, "point(xcomp(%0) * xcomp(%1), ycomp(%0) * ycomp(%1), zcomp(%0) * zcomp(%1))" },
    { TA_OP_VCLAMP, "point(min(max(xcomp(%0), %1), %2), min(max(ycomp(%0), %1), %2), "
                    "min(max(zcomp(%0), %1), %2))" },
    { TA_OP_DOT, "xcomp(%0) * xcomp(%1) + ycomp(%0) * ycomp(%1) + zcomp(%0) * zcomp(%1)" },
    { TA_OP_LENGTH, "sqrt(xcomp(%0) * xcomp(%0) + ycomp(%0) * ycomp(%0) + zcomp(%0) * zcomp(%0))" },
};

/* The renderer's noise and spline (native mode, native-splines). */
static int rsl_native(struct ta_cprint *c, struct ta_buf *b, uint32_t id)
{
    const struct ta_node *n = &c->ir->nodes[id];
    const uint32_t *a = ta_ir_args(c->ir, n);
    uint32_t k;
    int wp = n->i1 <= 0 || n->i1 > TA_NOISE_PERIOD ? TA_NOISE_PERIOD : n->i1;
    switch ((enum ta_op)n->op) {
    case TA_OP_NOISE3:
    case TA_OP_VNOISE3:
        ta_buf_puts(b, n->op == TA_OP_NOISE3 ? "float noise(" : "point noise(");
        ta_cprint_atom(c, b, a[0]);
        break;
    case TA_OP_NOISE4:
        ta_buf_puts(b, wp < TA_NOISE_PERIOD ? "float pnoise(" : "float noise(");
        ta_cprint_atom(c, b, a[0]);
        ta_buf_puts(b, ", ");
        ta_cprint_atom(c, b, a[1]);
        if (wp < TA_NOISE_PERIOD)
            ta_buf_printf(b, ", point(%d, %d, %d), %d", NATIVE_PPERIOD, NATIVE_PPERIOD,
                          NATIVE_PPERIOD, wp);
        break;
    case TA_OP_SPLINE:
    case TA_OP_SPLINEV:
        ta_buf_printf(b, "spline(\"%s\"", ta_spline_basis_name((enum ta_spline_basis)n->i0));
        for (k = 0; k < n->nargs; k++) {
            ta_buf_puts(b, ", ");
            ta_cprint_atom(c, b, a[k]);
        }
        break;
    case TA_OP_SNOISE3: case TA_OP_FBM: case TA_OP_TURB: case TA_OP_FBM4: case TA_OP_TURB4:
    case TA_OP_CONST: case TA_OP_CONSTV: case TA_OP_P: case TA_OP_NTIME: case TA_OP_PARAM:
    case TA_OP_ARG: case TA_OP_ADD: case TA_OP_SUB: case TA_OP_MUL: case TA_OP_DIV:
    case TA_OP_NEG: case TA_OP_MIN: case TA_OP_MAX: case TA_OP_ABS: case TA_OP_FLOOR:
    case TA_OP_MOD: case TA_OP_IMOD: case TA_OP_REM: case TA_OP_SQRT: case TA_OP_POW: case TA_OP_EXP: case TA_OP_SIN:
    case TA_OP_COS: case TA_OP_ATAN2: case TA_OP_CLAMP: case TA_OP_MIX: case TA_OP_STEP:
    case TA_OP_SMOOTHSTEP: case TA_OP_SELLT: case TA_OP_SEL3: case TA_OP_WMUL: case TA_OP_VEC: case TA_OP_VX:
    case TA_OP_VY: case TA_OP_VZ: case TA_OP_VADD: case TA_OP_VSUB: case TA_OP_VMUL:
    case TA_OP_VSCALE: case TA_OP_VMIX: case TA_OP_VCLAMP: case TA_OP_DOT: case TA_OP_LENGTH: case TA_OP_VSELLT:
    case TA_OP_CALL: case TA_OP_COUNT:
        return TA_ERR_UNSUPPORTED;
    }
    ta_buf_puts(b, ")");
    return 0;
}

static const struct ta_clang rsl_lang = {
    .e = &ta_emitter_rsl,
    .tfloat = "float",
    .tvec = "point",
    .uniform = "uniform ",
    .psep = "; ",
    .flat_vsel = 1,
    .flat_knots = 1,
    .native = rsl_native,
};

/* The parameters: as shader parameters (sep ";\n    ") or as uniform
 * locals of a snippet block. */
static void print_params(struct ta_cprint *c, struct ta_buf *b, int locals)
{
    size_t i;
    for (i = 0; i < c->p->nparams; i++) {
        ta_buf_printf(b, locals ? "    uniform float %s = " : ";\n    float %s = ", c->param[i]);
        ta_buf_num(b, c->p->params[i].def);
        ta_buf_puts(b, locals ? "; /* " : " /* ");
        ta_buf_puts(b, c->p->params[i].name); /* an identifier (ta_emit checks) */
        ta_buf_puts(b, locals ? " */\n" : " */");
    }
}

static void color_of(struct ta_buf *b, const char *name, const char *pt)
{
    ta_buf_printf(b, "    color %s = color(xcomp(%s), ycomp(%s), zcomp(%s));\n", name, pt, pt, pt);
}

void ta_rsl_expand_params(int native, int splines, struct ta_expand_params *xp)
{
    memset(xp, 0, sizeof(*xp));
    xp->single = 1;
    xp->functions = (1u << TA_XF_COUNT) - 1;
    xp->keep = native ? 1ull << TA_OP_NOISE3 | 1ull << TA_OP_NOISE4 | 1ull << TA_OP_VNOISE3 : 0;
    xp->keep_splines = splines || native; /* native: the renderer's spline() too */
    memcpy(xp->seed_offset, seed_offset, sizeof(seed_offset));
}

static int emit_shader(struct rsl *r, struct ta_buf *out, int part, struct ta_error *err)
{
    const char *prefix = r->names->prefix;
    const char *mode = r->native ? "native mode: the renderer's noise"
                                 : "exact mode: the reference noise";
    struct ta_expand_params xp;
    struct ta_xprog x;
    struct ta_cprint c;
    struct ta_cview view;
    char vn[TA_CNAME], cn[TA_CNAME], pn[TA_CNAME];
    const char *rn[2];
    uint32_t roots[2];
    int res, nr = 0;
    ta_rsl_expand_params(r->native, r->splines, &xp);
    xp.outputs = part == PART_SURFACE || part == PART_VIEW ? TA_XOUT_COLOR
               : part == PART_DISPLACEMENT ? TA_XOUT_VALUE : 0;
    if ((res = ta_expand(&x, r->p, &xp, err)) < 0) {
        ta_xprog_free(&x);
        return res;
    }
    ta_cprint_init(&c, &rsl_lang, &x, r->names);
    snprintf(c.pname, sizeof(c.pname), "%s_P", prefix);
    snprintf(vn, sizeof(vn), "%s_value", prefix);
    snprintf(cn, sizeof(cn), "%s_color", prefix);
    snprintf(pn, sizeof(pn), "%s_rgb", prefix);
    if (part == PART_DISPLACEMENT || part == PART_SNIPPET) {
        roots[nr] = x.out_value;
        rn[nr++] = vn;
    }
    if (part != PART_DISPLACEMENT) {
        roots[nr] = x.out_color;
        rn[nr++] = pn;
    }
    if (part == PART_SNIPPET)
        ta_buf_printf(out,
                      "/* texanim snippet %s (%s): generated, do not edit.\n"
                      " * 1. Paste the helper functions below at file scope, before your shader.\n"
                      " * 2. Paste the block between the BEGIN and END lines into the shader\n"
                      " *    body, where these are defined:\n"
                      " *      point %s   the texture-space point, e.g. transform(\"shader\", P)\n"
                      " *      float ntime  the normalised time in [0,1] (a uniform shader parameter)\n"
                      " *    The block declares float %s (the texture value) and\n"
                      " *    color %s (its colour), and only names starting with %s_. */\n\n",
                      prefix, mode, c.pname, vn, cn, prefix);
    else
        ta_buf_printf(out,
                      "/* texanim %s (%s): generated, do not edit.\n"
                      " * ntime is the normalised time in [0,1]; IR vectors are points. */\n\n",
                      part == PART_SURFACE ? "surface shader"
                      : part == PART_VIEW ? "view shader" : "displacement shader", mode);
    ta_cprint_param_block(&c, out);
    ta_cprint_functions(&c, out);
    if (part == PART_SNIPPET) {
        ta_buf_printf(out, "/* ---- BEGIN %s block ---- */\n", prefix);
        print_params(&c, out, 1);
    } else if (part == PART_VIEW) {
        ta_buf_printf(out, "surface %s_view(\n    float ntime = 0", prefix);
        print_params(&c, out, 0);
        ta_buf_puts(out, ")\n{\n");
        struct ta_cview_src src = { "transform(\"shader\", P)", NULL, NULL, 0, 0 };
        if ((res = ta_cview_begin(out, &rsl_lang, r->p, r->names, c.pname, &src, &view,
                                  err)) < 0) {
            ta_xprog_free(&x);
            return res;
        }
    } else if (part == PART_SURFACE) {
        ta_buf_printf(out, "surface %s_surface(\n    float ntime = 0", prefix);
        print_params(&c, out, 0);
        if (r->lit)
            ta_buf_puts(out, ";\n    float Ka = 1;\n    float Kd = 0.5;\n    float Ks = 0.5;\n"
                             "    float roughness = 0.1;\n    color specularcolor = 1");
        ta_buf_printf(out, ")\n{\n    point %s = transform(\"shader\", P);\n", c.pname);
    } else {
        ta_buf_printf(out, "displacement %s_displace(\n    float ntime = 0;\n    float Km = 0.1",
                      prefix);
        print_params(&c, out, 0);
        ta_buf_printf(out, ")\n{\n    point %s = transform(\"shader\", P);\n", c.pname);
    }
    ta_cprint_body(&c, out, roots, rn, nr, "    ");
    if (part != PART_DISPLACEMENT)
        color_of(out, cn, pn);
    if (part == PART_SNIPPET) {
        ta_buf_printf(out, "/* ---- END %s block ---- */\n", prefix);
    } else if (part == PART_VIEW) {
        ta_buf_puts(out, "    Oi = Os;\n");
        ta_cview_end(out, &rsl_lang, r->p, &view, cn, "Ci = Os * ", "color");
        ta_buf_puts(out, "}\n");
    } else if (part == PART_SURFACE && r->lit) {
        char nf[TA_CNAME];
        ta_names_fresh(r->names, "Nf", nf, sizeof(nf));
        ta_buf_printf(out,
                      "    normal %s = faceforward(normalize(N), I);\n"
                      "    Oi = Os;\n"
                      "    Ci = Os * (%s * (Ka * ambient() + Kd * diffuse(%s))\n"
                      "               + specularcolor * Ks * specular(%s, -normalize(I), "
                      "roughness));\n}\n",
                      nf, cn, nf, nf);
    } else if (part == PART_SURFACE) {
        ta_buf_printf(out, "    Oi = Os;\n    Ci = Os * %s;\n}\n", cn);
    } else {
        ta_buf_printf(out,
                      "    P = P + Km * (%s - 0.5) * normalize(N);\n"
                      "    N = calculatenormal(P);\n}\n",
                      vn);
    }
    ta_xprog_free(&x);
    if (c.failed)
        return ta_fail(err, &r->p->log, c.failed, "rsl: the program uses an op RSL cannot "
                                                  "express (%s)", ta_strerror(c.failed));
    return 0;
}

static int emit_rsl(const struct ta_emit_req *rq, struct ta_buf *out)
{
    struct rsl r;
    memset(&r, 0, sizeof(r));
    r.p = rq->p;
    r.ep = rq->ep;
    r.names = rq->names;
    r.native = rq->native;
    r.lit = ta_emit_has(&ta_emitter_rsl, rq, "lit");
    r.splines = ta_emit_has(&ta_emitter_rsl, rq, "native-splines");
    if (rq->part == PART_RIB)
        return ta_rsl_view_rib(out, r.p, r.ep, r.names->prefix, rq->err);
    return emit_shader(&r, out, rq->part, rq->err);
}

/* The aqsis lexer's keywords, the predefined variables and the built-in
 * functions a generated name could meet. */
static const char *const rsl_reserved[] = {
    /* keywords (aqsis scanner.ll) */
    "break", "continue", "else", "float", "point", "vector", "normal", "string", "void",
    "matrix", "color", "for", "if", "return", "while", "uniform", "varying", "output",
    "extern", "atmosphere", "surface", "volume", "displacement", "imager", "attribute",
    "option", "rendererinfo", "incident", "opposite", "transformation", "light",
    "lightsource", "illuminate", "illuminance", "solar", "gather", "texture", "environment",
    "bump", "shadow", "occlusion", "textureinfo", "rayinfo",
    /* predefined variables */
    "Cs", "Os", "P", "dPdu", "dPdv", "N", "Ng", "u", "v", "du", "dv", "s", "t", "L", "Cl",
    "Ol", "E", "I", "ncomps", "time", "dtime", "dPdtime", "Ci", "Oi", "PI", "Ps", "alpha",
    /* built-in functions */
    "radians", "degrees", "sin", "asin", "cos", "acos", "tan", "atan", "pow", "exp", "sqrt",
    "inversesqrt", "log", "mod", "abs", "sign", "min", "max", "clamp", "mix", "floor", "ceil",
    "round", "step", "smoothstep", "filterstep", "spline", "Du", "Dv", "Deriv", "random",
    "noise", "pnoise", "cellnoise", "xcomp", "ycomp", "zcomp", "setxcomp", "setycomp",
    "setzcomp", "length", "normalize", "distance", "ptlined", "rotate", "area", "faceforward",
    "reflect", "refract", "fresnel", "transform", "vtransform", "ntransform", "ctransform",
    "depth", "calculatenormal", "comp", "setcomp", "concat", "printf", "format", "match",
    "ambient", "diffuse", "specular", "specularbrdf", "phong", "trace", "determinant",
    "translate", "scale", "textureinfo", "atmosphere", "displacement", "lightsource",
    /* the generated shaders' own fixed names */
    "ntime", "Ka", "Kd", "Ks", "Km", "roughness", "specularcolor",
    NULL,
};

static const struct ta_emit_part_info rsl_parts[] = {
    { "surface", ".sl", "default", 0, "lit native-splines",
      "the surface shader PREFIX_surface(float ntime; ...): the texture's colour, unlit or lit" },
    { "displacement", "_displace.sl", "default", 0, "native-splines",
      "the displacement shader PREFIX_displace(float ntime; float Km; ...): P moved along N by "
      "Km (value - 0.5)" },
    { "view", "_view.sl", "default", 0, "native-splines",
      "the view shader PREFIX_view(float ntime; ...): the scene's camera (plane or sphere, "
      "orthographic or perspective), light and background as the reference renderer draws "
      "them, for the RIB's patch" },
    { "rib", ".rib", "default", 0, "",
      "a RIB that renders the scene's view with PREFIX_view, one frame block per frame" },
    { "snippet", "_snippet.sl", "snippet", 0, "native-splines",
      "the helper functions and a block computing PREFIX_value and PREFIX_color, to paste into "
      "one's own shader" },
};

static const struct ta_emit_option_info rsl_options[] = {
    { "lit", "the surface shader lights the texture (the plastic model)" },
    { "native-splines", "catmull-rom and linear splines through the built-in spline()" },
};

const struct ta_emitter ta_emitter_rsl = {
    .name = "rsl",
    .ext = ".sl",
    .single_precision = 1,
    .reserved = rsl_reserved,
    .modes = 1u << TA_EMIT_EXACT | 1u << TA_EMIT_NATIVE,
    .parts = rsl_parts,
    .nparts = TA_ARRAY_SIZE(rsl_parts),
    .options = rsl_options,
    .noptions = TA_ARRAY_SIZE(rsl_options),
    .tmpl = ta_cfamily_tmpl,
    .over = rsl_over,
    .nover = TA_ARRAY_SIZE(rsl_over),
    .emit = emit_rsl,
};
