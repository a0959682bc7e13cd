/*
 * glsl.c: the GLSL backend: GLSL ES 3.00 (WebGL2) and desktop GLSL 3.30
 * core, one body for both.
 *
 * Parts:
 *   snippet    the helper functions, PREFIX_value(P, ntime) and
 *              PREFIX_color(P, ntime), exposed parameters as uniforms: to
 *              paste into one's own shader
 *   fragment   a complete fragment shader that draws the scene's own view
 *              (plane or sphere, orthographic or perspective, Lambert light,
 *              background) as texanim render does, at the scene's size, in
 *              linear colour; uniform float ntime
 *   shadertoy  the same view as Shadertoy's mainImage, fitted to
 *              iResolution, sRGB-encoded as the 8-bit PNGs of texanim
 *              render; ntime from iTime (frame i at i / fps, the last frame
 *              held after the end unless the scene loops); exposed
 *              parameters as #defines
 *
 * Exact mode only (GLSL has no usable noise): the expansion of
 * lib/expand.c in its float form (every hash intermediate an integer below
 * 2^23, exact in IEEE single precision), every helper a function, printed
 * by the C-family printer (backends/cfamily.c) through the shared
 * templates: the same operations in the same order as ta_xevalf. Nothing
 * exact depends on a correctly rounded division (WebGL's SwiftShader
 * computes a / b as a * (1 / b)): the lattice cells take the quotient by
 * the reciprocal and correct the remainder. Every float is declared highp,
 * so a shader whose default precision is mediump cannot lower it; a GLSL
 * ES implementation without highp in fragment shaders (which ES 3.00
 * requires) stops with #error. atan2, sin, cos and exp come from the
 * expansion (lib/expand.c), since GLSL bounds their error loosely and
 * llvmpipe's atan and exp are tens of ulp off.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cfamily.h"
#include "cview.h"
#include "glsl.h"
#include "internal.h"

extern const struct ta_emitter ta_emitter_glsl;

/* The parts, in the order of glsl_parts[]. */
enum { PART_SNIPPET, PART_FRAGMENT, PART_SHADERTOY };

/* Shadertoy's frame rate: frame i shows at iTime = i / GLSL_FPS. */
#define GLSL_FPS 24

/* The shared templates with float literals (GLSL ES converts no int to
 * float); vec3, .x and atan(y, x) are GLSL's own. */
static const struct ta_tmpl_over glsl_over[] = {
    { TA_OP_REM, "%0 < 0.0 ? %0 + %1 * floor((0.5 - %0) / %1) : %0 - %1 * floor((%0 + 0.5) / %1)" },
    { TA_OP_MIX, "%0 * (1.0 - %2) + %1 * %2" },
    { TA_OP_VMIX, "%0 * (1.0 - %2) + %1 * %2" },
    { TA_OP_WMUL, "%0 != 0.0 ? %0 * %1 : 0.0" },
    /* GLSL leaves smoothstep undefined for lo >= hi; the IR's: 0 below lo,
     * else 1 from hi on, else the Hermite of v = (x - lo) / (hi - lo) */
    { TA_OP_SMOOTHSTEP, "%2 < %0 ? 0.0 : (%2 >= %1 ? 1.0 : (%2 - %0) / (%1 - %0) * ((%2 - %0) / "
                        "(%1 - %0)) * (3.0 - 2.0 * ((%2 - %0) / (%1 - %0))))" },
};

static const struct ta_clang glsl_lang = {
    .e = &ta_emitter_glsl,
    .tfloat = "highp float",
    .tvec = "highp vec3",
    .uniform = NULL,
    .psep = ", ",
    .float_lits = 1,
};

/* The exposed parameters: uniforms (GLSL ES has no initialisers: the
 * defaults are in the parameter block above) or #defines (Shadertoy). */
static void print_params(struct ta_cprint *c, struct ta_buf *b, int defines)
{
    size_t i;
    for (i = 0; i < c->p->nparams; i++) {
        if (defines) {
            ta_buf_printf(b, "#define %s ", c->param[i]);
            ta_cprint_lit(c->L, b, c->p->params[i].def);
            ta_buf_puts(b, "\n");
        } else {
            ta_buf_printf(b, "uniform highp float %s;\n", c->param[i]);
        }
    }
    if (c->p->nparams)
        ta_buf_puts(b, "\n");
}

void ta_glsl_expand_params(struct ta_expand_params *xp)
{
    memset(xp, 0, sizeof(*xp));
    xp->single = 1;
    xp->functions = (1u << TA_XF_COUNT) - 1;
    xp->atan2_poly = 1; /* llvmpipe's atan(y, x) is 50 ulp off near 45 degrees */
    xp->trig_poly = 1;  /* and its exp: whirlpool 1.3e-5 from the C float evaluator
                         * with it, 7.9e-6 with the expansion's */
    xp->pow_poly = 1;   /* and its pow is exp2(y log2 x): 9 ulp on |x|, |y| <= 4 */
}

/* "highp float NAME(highp vec3 P, highp float ntime) { ... return R; }" */
static void texture_fn(struct ta_cprint *c, struct ta_buf *b, uint32_t root, const char *fname,
                       const char *rname)
{
    const char *rn[1] = { rname };
    int vec = c->x->ir.nodes[root].type == TA_T_V;
    ta_buf_printf(b, "%s %s(highp vec3 %s, highp float ntime)\n{\n",
                  vec ? c->L->tvec : c->L->tfloat, fname, c->pname);
    ta_cprint_body(c, b, &root, rn, 1, "    ");
    ta_buf_printf(b, "    return %s;\n}\n\n", rname);
}

static const char *const highp_check =
    "#if defined(GL_ES) && !defined(GL_FRAGMENT_PRECISION_HIGH)\n"
    "#error \"texanim needs highp floats in fragment shaders\"\n"
    "#endif\n";

/* The view, from the pixel coordinate (px, py) of a width x height image:
 * the statements declaring vec3 `out` (linear colour). */
static int view_body(struct ta_cprint *c, struct ta_buf *b, const struct ta_prog *p,
                     struct ta_names *names, const char *colorfn, const char *px,
                     const char *py, int w, int h, const char *out, struct ta_error *err)
{
    struct ta_cview_src src = { NULL, px, py, w, h };
    struct ta_cview view;
    char pt[TA_CNAME], col[TA_CNAME], lhs[TA_CNAME + 8];
    int res;
    ta_names_fresh(names, "P", pt, sizeof(pt));
    ta_names_fresh(names, "c", col, sizeof(col));
    if ((res = ta_cview_begin(b, c->L, p, names, pt, &src, &view, err)) < 0)
        return res;
    ta_buf_printf(b, "    highp vec3 %s = %s(%s, ntime);\n", col, colorfn, pt);
    ta_buf_printf(b, "    highp vec3 %s;\n", out);
    snprintf(lhs, sizeof(lhs), "%s = ", out);
    ta_cview_end(b, c->L, p, &view, col, lhs, "vec3");
    return 0;
}

static int emit_glsl(const struct ta_emit_req *rq, struct ta_buf *out)
{
    const struct ta_prog *p = rq->p;
    const struct ta_emit_params *ep = rq->ep;
    struct ta_names *names = rq->names;
    const char *prefix = names->prefix;
    const struct ta_scene_settings *st = &p->settings;
    int w = ep->width ? ep->width : st->width;
    int h = ep->height ? ep->height : st->height;
    int frames = ep->frames ? ep->frames : st->frames;
    struct ta_expand_params xp;
    struct ta_xprog x;
    struct ta_cprint c;
    char vf[TA_CNAME], cf[TA_CNAME], vn[TA_CNAME], cn[TA_CNAME], o[TA_CNAME];
    int res = 0;
    /* ("gl" is in the reserved words: gl_ names are GLSL's) */
    if (prefix[strlen(prefix) - 1] == '_')
        return ta_fail(rq->err, &p->log, TA_ERR_INVAL,
                       "glsl: the prefix '%s' would make names with '__', which GLSL reserves",
                       prefix);
    if (w < 1 || h < 1 || frames < 1 || w > TA_MAX_IMAGE_SIZE || h > TA_MAX_IMAGE_SIZE ||
        frames > TA_MAX_FRAMES)
        return ta_fail(rq->err, &p->log, TA_ERR_RANGE, "image size or frame count out of range");
    ta_glsl_expand_params(&xp);
    xp.outputs = rq->part == PART_SNIPPET ? 0 : TA_XOUT_COLOR;
    if ((res = ta_expand(&x, p, &xp, rq->err)) < 0) {
        ta_xprog_free(&x);
        return res;
    }
    ta_cprint_init(&c, &glsl_lang, &x, names);
    snprintf(c.pname, sizeof(c.pname), "%s_P", prefix);
    snprintf(vf, sizeof(vf), "%s_value", prefix);
    snprintf(cf, sizeof(cf), "%s_color", prefix);
    ta_names_fresh(names, "v", vn, sizeof(vn));
    ta_names_fresh(names, "rgb", cn, sizeof(cn));
    ta_names_fresh(names, "out", o, sizeof(o));
    if (rq->part == PART_SNIPPET) {
        ta_buf_printf(out,
                      "/* texanim GLSL snippet %s (exact mode: the reference noise): generated, do "
                      "not edit.\n"
                      " * GLSL ES 3.00 or GLSL 3.30: paste at file scope, then call\n"
                      " *   highp float %s(highp vec3 P, highp float ntime)  the texture value\n"
                      " *   highp vec3  %s(highp vec3 P, highp float ntime)  its linear RGB colour\n"
                      " * with ntime the normalised time in [0,1]. Every name starts with %s_; the\n"
                      " * exposed parameters are uniforms the host sets. Needs highp floats. */\n\n",
                      prefix, vf, cf, prefix);
        ta_buf_puts(out, highp_check);
        ta_buf_puts(out, "\n");
        ta_cprint_param_block(&c, out);
        print_params(&c, out, 0);
        ta_cprint_functions(&c, out);
        texture_fn(&c, out, x.out_value, vf, vn);
        texture_fn(&c, out, x.out_color, cf, cn);
    } else if (rq->part == PART_FRAGMENT) {
        int v330 = ta_emit_has(&ta_emitter_glsl, rq, "glsl330");
        ta_buf_puts(out, v330 ? "#version 330 core\n" : "#version 300 es\n");
        ta_buf_printf(out,
                      "/* texanim fragment shader %s (exact mode: the reference noise): generated, "
                      "do not edit.\n"
                      " * Draws the scene's view at %d x %d pixels (gl_FragCoord) in linear RGB,\n"
                      " * as texanim render does; set the uniform ntime (frame i of %d: ntime = ",
                      prefix, w, h, frames);
        ta_buf_puts(out, st->loop ? "i / N" : "i / (N - 1)");
        ta_buf_puts(out, "). */\n");
        ta_buf_puts(out, "precision highp float;\nprecision highp int;\n");
        ta_buf_puts(out, highp_check);
        ta_buf_puts(out, "\nuniform highp float ntime;\n");
        ta_cprint_param_block(&c, out);
        print_params(&c, out, 0);
        ta_buf_printf(out, "out highp vec4 %s_frag;\n\n", prefix);
        ta_cprint_functions(&c, out);
        texture_fn(&c, out, x.out_color, cf, cn);
        ta_buf_puts(out, "void main()\n{\n");
        if ((res = view_body(&c, out, p, names, cf, "gl_FragCoord.x", "gl_FragCoord.y", w, h, o,
                             rq->err)) < 0)
            goto done;
        ta_buf_printf(out, "    %s_frag = vec4(%s, 1.0);\n}\n", prefix, o);
    } else {
        char fi[TA_CNAME], sc[TA_CNAME], px[TA_CNAME], in[TA_CNAME], e[TA_CNAME], k;
        ta_names_fresh(names, "frame", fi, sizeof(fi));
        ta_names_fresh(names, "scale", sc, sizeof(sc));
        ta_names_fresh(names, "px", px, sizeof(px));
        ta_names_fresh(names, "inside", in, sizeof(in));
        ta_names_fresh(names, "srgb", e, sizeof(e));
        ta_buf_printf(out,
                      "/* texanim Shadertoy form %s (exact mode: the reference noise): generated, "
                      "do not edit.\n"
                      " * Paste into Shadertoy's Image tab as it is. The scene's %d x %d view is\n"
                      " * fitted to iResolution; frame i of %d shows from iTime = i / %d s",
                      prefix, w, h, frames, GLSL_FPS);
        ta_buf_puts(out, st->loop ? " and the\n * animation loops.\n"
                                  : ", the last\n * one held after the end.\n");
        ta_buf_puts(out, " * Colour is sRGB-encoded, as the 8-bit PNGs of texanim render. */\n\n");
        ta_cprint_param_block(&c, out);
        print_params(&c, out, 1);
        ta_cprint_functions(&c, out);
        texture_fn(&c, out, x.out_color, cf, cn);
        ta_buf_printf(out, "highp float %s(highp float v)\n{\n"
                           "    v = min(max(v, 0.0), 1.0);\n"
                           "    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1.0 / 2.4) - "
                           "0.055;\n}\n\n",
                      e);
        ta_buf_puts(out, "void mainImage(out vec4 fragColor, in vec2 fragCoord)\n{\n");
        ta_buf_printf(out, "    highp float %s = floor(iTime * ", fi);
        ta_cprint_lit(&glsl_lang, out, GLSL_FPS);
        ta_buf_puts(out, ");\n");
        if (st->loop) {
            ta_buf_printf(out, "    highp float ntime = mod(%s, ", fi);
            ta_cprint_lit(&glsl_lang, out, frames);
            ta_buf_puts(out, ") / ");
            ta_cprint_lit(&glsl_lang, out, frames);
            ta_buf_puts(out, ";\n");
        } else if (frames > 1) {
            ta_buf_printf(out, "    highp float ntime = min(max(%s, 0.0), ", fi);
            ta_cprint_lit(&glsl_lang, out, frames - 1);
            ta_buf_puts(out, ") / ");
            ta_cprint_lit(&glsl_lang, out, frames - 1);
            ta_buf_puts(out, ";\n");
        } else {
            ta_buf_puts(out, "    highp float ntime = 0.0;\n");
        }
        /* the scene's pixels at a whole or fractional scale, centred */
        ta_buf_printf(out, "    highp float %s = min(iResolution.x / ", sc);
        ta_cprint_lit(&glsl_lang, out, w);
        ta_buf_puts(out, ", iResolution.y / ");
        ta_cprint_lit(&glsl_lang, out, h);
        ta_buf_puts(out, ");\n");
        ta_buf_printf(out, "    highp vec2 %s = (fragCoord - 0.5 * (iResolution.xy - %s * vec2(", px,
                      sc);
        ta_cprint_lit(&glsl_lang, out, w);
        ta_buf_puts(out, ", ");
        ta_cprint_lit(&glsl_lang, out, h);
        ta_buf_printf(out, "))) / %s;\n", sc);
        ta_buf_printf(out, "    bool %s = %s.x >= 0.0 && %s.y >= 0.0 && %s.x <= ", in, px, px, px);
        ta_cprint_lit(&glsl_lang, out, w);
        ta_buf_printf(out, " && %s.y <= ", px);
        ta_cprint_lit(&glsl_lang, out, h);
        ta_buf_puts(out, ";\n");
        {
            char pxx[TA_CNAME + 2], pxy[TA_CNAME + 2];
            snprintf(pxx, sizeof(pxx), "%s.x", px);
            snprintf(pxy, sizeof(pxy), "%s.y", px);
            if ((res = view_body(&c, out, p, names, cf, pxx, pxy, w, h, o, rq->err)) < 0)
                goto done;
        }
        ta_buf_printf(out, "    if (!%s)\n        %s = vec3(0.0);\n", in, o);
        ta_buf_puts(out, "    fragColor = vec4(");
        for (k = 0; k < 3; k++)
            ta_buf_printf(out, "%s%s(%s.%c)", k ? ", " : "", e, o, "xyz"[(int)k]);
        ta_buf_puts(out, ", 1.0);\n}\n");
    }
done:
    ta_xprog_free(&x);
    if (res < 0)
        return res;
    if (c.failed)
        return ta_fail(rq->err, &p->log, c.failed,
                       "glsl: the program uses an op GLSL cannot express (%s)",
                       ta_strerror(c.failed));
    return 0;
}

/* GLSL ES 3.00 and GLSL 3.30 keywords, reserved words, built-in functions
 * and variables, and the names the generated code uses itself. */
static const char *const glsl_reserved[] = {
    "attribute", "const", "uniform", "varying", "layout", "centroid", "flat", "smooth",
    "noperspective", "break", "continue", "do", "for", "while", "switch", "case", "default",
    "if", "else", "in", "out", "inout", "float", "int", "void", "bool", "true", "false",
    "invariant", "discard", "return", "mat2", "mat3", "mat4", "mat2x2", "mat2x3", "mat2x4",
    "mat3x2", "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4", "vec2", "vec3", "vec4", "ivec2",
    "ivec3", "ivec4", "bvec2", "bvec3", "bvec4", "uint", "uvec2", "uvec3", "uvec4", "lowp",
    "mediump", "highp", "precision", "sampler1D", "sampler2D", "sampler3D", "samplerCube",
    "sampler1DShadow", "sampler2DShadow", "samplerCubeShadow", "sampler1DArray",
    "sampler2DArray", "sampler1DArrayShadow", "sampler2DArrayShadow", "isampler1D",
    "isampler2D", "isampler3D", "isamplerCube", "isampler1DArray", "isampler2DArray",
    "usampler1D", "usampler2D", "usampler3D", "usamplerCube", "usampler1DArray",
    "usampler2DArray", "sampler2DRect", "sampler2DRectShadow", "isampler2DRect",
    "usampler2DRect", "samplerBuffer", "isamplerBuffer", "usamplerBuffer", "sampler2DMS",
    "isampler2DMS", "usampler2DMS", "sampler2DMSArray", "isampler2DMSArray",
    "usampler2DMSArray", "struct",
    /* reserved for future use */
    "common", "partition", "active", "asm", "class", "union", "enum", "typedef", "template",
    "this", "packed", "resource", "goto", "inline", "noinline", "volatile", "public", "static",
    "extern", "external", "interface", "long", "short", "double", "half", "fixed", "unsigned",
    "superp", "input", "output", "hvec2", "hvec3", "hvec4", "dvec2", "dvec3", "dvec4", "fvec2",
    "fvec3", "fvec4", "sampler3DRect", "filter", "image1D", "image2D", "image3D", "imageCube",
    "iimage1D", "iimage2D", "iimage3D", "iimageCube", "uimage1D", "uimage2D", "uimage3D",
    "uimageCube", "image1DArray", "image2DArray", "iimage1DArray", "iimage2DArray",
    "uimage1DArray", "uimage2DArray", "image1DShadow", "image2DShadow", "image1DArrayShadow",
    "image2DArrayShadow", "imageBuffer", "iimageBuffer", "uimageBuffer", "sizeof", "cast",
    "namespace", "using", "row_major",
    /* built-in functions */
    "radians", "degrees", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh",
    "asinh", "acosh", "atanh", "pow", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt",
    "abs", "sign", "floor", "trunc", "round", "roundEven", "ceil", "fract", "mod", "modf",
    "min", "max", "clamp", "mix", "step", "smoothstep", "isnan", "isinf", "floatBitsToInt",
    "floatBitsToUint", "intBitsToFloat", "uintBitsToFloat", "packSnorm2x16",
    "unpackSnorm2x16", "packUnorm2x16", "unpackUnorm2x16", "packHalf2x16", "unpackHalf2x16",
    "length", "distance", "dot", "cross", "normalize", "faceforward", "reflect", "refract",
    "matrixCompMult", "outerProduct", "transpose", "determinant", "inverse", "lessThan",
    "lessThanEqual", "greaterThan", "greaterThanEqual", "equal", "notEqual", "any", "all",
    "not", "textureSize", "texture", "textureProj", "textureLod", "textureOffset", "texelFetch",
    "texelFetchOffset", "textureProjOffset", "textureLodOffset", "textureProjLod",
    "textureProjLodOffset", "textureGrad", "textureGradOffset", "textureProjGrad",
    "textureProjGradOffset", "dFdx", "dFdy", "fwidth", "main",
    /* the prefix of GLSL's own names (gl_...); the generated code's own
     * names; Shadertoy's */
    "gl", "ntime", "mainImage", "fragColor", "fragCoord", "iResolution", "iTime", "iTimeDelta",
    "iFrame", "iMouse", "iDate", "iChannel0", "iChannel1", "iChannel2", "iChannel3",
    "iChannelTime", "iChannelResolution", "iSampleRate", "iFrameRate",
    NULL,
};

static const struct ta_emit_part_info glsl_parts[] = {
    { "snippet", "_snippet.glsl", "default snippet", 0, "",
      "the helper functions with PREFIX_value(P, ntime) and PREFIX_color(P, ntime), to paste "
      "into one's own GLSL ES 3.00 or 3.30 shader" },
    { "fragment", ".frag", "default", 0, "glsl330",
      "a fragment shader drawing the scene's view (camera, light, background) in linear RGB at "
      "the scene's size, with uniform float ntime" },
    { "shadertoy", "_shadertoy.glsl", "default", 0, "",
      "the scene's view as Shadertoy's mainImage, fitted to iResolution, sRGB-encoded, ntime "
      "from iTime at 24 frames per second" },
};

static const struct ta_emit_option_info glsl_options[] = {
    { "glsl330", "desktop GLSL 3.30 core instead of GLSL ES 3.00 (the same body)" },
};

const struct ta_emitter ta_emitter_glsl = {
    .name = "glsl",
    .ext = ".frag",
    .single_precision = 1,
    .reserved = glsl_reserved,
    .modes = 1u << TA_EMIT_EXACT,
    .parts = glsl_parts,
    .nparts = TA_ARRAY_SIZE(glsl_parts),
    .options = glsl_options,
    .noptions = TA_ARRAY_SIZE(glsl_options),
    .tmpl = ta_cfamily_tmpl,
    .over = glsl_over,
    .nover = TA_ARRAY_SIZE(glsl_over),
    .emit = emit_glsl,
};
