/*
 * osl.c: the Open Shading Language backend (OSL 1.x).
 *
 * Parts:
 *   shader        shader PREFIX(float ntime = 0, params..., string space =
 *                 "object", output color Cout = 0, output float Fout = 0):
 *                 the texture's linear colour and value at
 *                 transform(space, P); Blender's Script node and RenderMan's
 *                 PxrOSL take it as it is
 *   displacement  displacement PREFIX_displace(float ntime = 0, float Km =
 *                 0.1, params..., string space = "object"): P moved along N
 *                 by Km * (value - 0.5)
 *   include       the helper functions with PREFIX_value(P, ntime, params...)
 *                 and PREFIX_color(P, ntime, params...), for one's own shaders
 *
 * Exact mode: the expansion of lib/expand.c in its float form (every hash
 * intermediate an integer below 2^23, exact in IEEE single precision),
 * every helper a function, printed by the C-family printer
 * (backends/cfamily.c) through the shared templates and the overrides
 * below: the same operations in the same order as ta_xevalf. IR vectors
 * are points; components are p[0], p[1], p[2].
 *
 * Native mode keeps OSL's noise: NOISE3 = noise("uperlin", p), NOISE4 =
 * noise("uperlin", p, w) (pnoise with a w period when one is asked for),
 * VNOISE3 = the vector form; seeds as point offsets; signed noise and the
 * fractal sums are built from them by the expansion.
 *
 * Literals always carry a '.' (in OSL 1 / 2 is an integer division).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cfamily.h"
#include "internal.h"
#include "texanim/noise.h"

extern const struct ta_emitter ta_emitter_osl;

/* The parts, in the order of osl_parts[]. */
enum { PART_SHADER, PART_DISPLACEMENT, PART_INCLUDE };

/* Native-mode seed offsets (as RSL's: binary fractions, short in print). */
static const double seed_offset[3] = { 1.75, 2.375, 3.125 };
/* pnoise's period along the point axes (native NOISE4 with a w period). */
#define NATIVE_PPERIOD 256

static const struct ta_tmpl_over osl_over[] = {
    { TA_OP_VEC, "point(%0, %1, %2)" },
    { TA_OP_VX, "%0[0]" },
    { TA_OP_VY, "%0[1]" },
    { TA_OP_VZ, "%0[2]" },
    { TA_OP_ATAN2, "atan2(%0, %1)" },
    { TA_OP_VCLAMP, "point(min(max(%0[0], %1), %2), min(max(%0[1], %1), %2), "
                    "min(max(%0[2], %1), %2))" },
    { TA_OP_DOT, "%0[0] * %1[0] + %0[1] * %1[1] + %0[2] * %1[2]" },
    { TA_OP_LENGTH, "sqrt(%0[0] * %0[0] + %0[1] * %0[1] + %0[2] * %0[2])" },
};

/* OSL's noise (native mode). */
static int osl_native(struct ta_cprint *c, struct ta_buf *b, uint32_t id)
{
    const struct ta_node *n = &c->ir->nodes[id];
    const uint32_t *a = ta_ir_args(c->ir, n);
    int wp = n->i1 <= 0 || n->i1 > TA_NOISE_PERIOD ? TA_NOISE_PERIOD : n->i1;
    switch ((enum ta_op)n->op) {
    case TA_OP_NOISE3:
    case TA_OP_VNOISE3:
        ta_buf_puts(b, "noise(\"uperlin\", ");
        ta_cprint_atom(c, b, a[0]);
        break;
    case TA_OP_NOISE4:
        ta_buf_puts(b, wp < TA_NOISE_PERIOD ? "pnoise(\"uperlin\", " : "noise(\"uperlin\", ");
        ta_cprint_atom(c, b, a[0]);
        ta_buf_puts(b, ", ");
        ta_cprint_atom(c, b, a[1]);
        if (wp < TA_NOISE_PERIOD)
            ta_buf_printf(b, ", point(%d.0, %d.0, %d.0), %d.0", NATIVE_PPERIOD, NATIVE_PPERIOD,
                          NATIVE_PPERIOD, wp);
        break;
    case TA_OP_SNOISE3: case TA_OP_FBM: case TA_OP_TURB: case TA_OP_FBM4: case TA_OP_TURB4:
    case TA_OP_SPLINE: case TA_OP_SPLINEV:
    case TA_OP_CONST: case TA_OP_CONSTV: case TA_OP_P: case TA_OP_NTIME: case TA_OP_PARAM:
    case TA_OP_ARG: case TA_OP_ADD: case TA_OP_SUB: case TA_OP_MUL: case TA_OP_DIV:
    case TA_OP_NEG: case TA_OP_MIN: case TA_OP_MAX: case TA_OP_ABS: case TA_OP_FLOOR:
    case TA_OP_MOD: case TA_OP_IMOD: case TA_OP_REM: case TA_OP_SQRT: case TA_OP_POW:
    case TA_OP_EXP: case TA_OP_SIN: case TA_OP_COS: case TA_OP_ATAN2: case TA_OP_CLAMP:
    case TA_OP_MIX: case TA_OP_STEP: case TA_OP_SMOOTHSTEP: case TA_OP_SELLT: case TA_OP_SEL3:
    case TA_OP_WMUL: case TA_OP_VEC: case TA_OP_VX: case TA_OP_VY: case TA_OP_VZ:
    case TA_OP_VADD: case TA_OP_VSUB: case TA_OP_VMUL: case TA_OP_VSCALE: case TA_OP_VMIX:
    case TA_OP_VCLAMP: case TA_OP_DOT: case TA_OP_LENGTH: case TA_OP_VSELLT: case TA_OP_CALL:
    case TA_OP_COUNT:
        return TA_ERR_UNSUPPORTED;
    }
    ta_buf_puts(b, ")");
    return 0;
}

static const struct ta_clang osl_lang = {
    .e = &ta_emitter_osl,
    .tfloat = "float",
    .tvec = "point",
    .uniform = NULL,
    .psep = ", ",
    .float_lits = 1,
    .native = osl_native,
};

/* The parameters: shader parameters with their metadata, or a function's
 * (",\n    float NAME" each). */
static void print_params(struct ta_cprint *c, struct ta_buf *b, int shader)
{
    size_t i;
    for (i = 0; i < c->p->nparams; i++) {
        const struct ta_prog_param *pp = &c->p->params[i];
        ta_buf_printf(b, ",\n    float %s", c->param[i]);
        if (!shader)
            continue;
        ta_buf_puts(b, " = ");
        ta_cprint_lit(c->L, b, pp->def);
        ta_buf_puts(b, "\n        [[ float min = ");
        ta_cprint_lit(c->L, b, pp->min);
        ta_buf_puts(b, ", float max = ");
        ta_cprint_lit(c->L, b, pp->max);
        ta_buf_puts(b, ", string help = \"");
        ta_buf_puts(b, pp->name); /* an identifier (ta_emit checks) */
        ta_buf_puts(b, "\" ]]");
    }
}

static void expand_params(int native, struct ta_expand_params *xp)
{
    memset(xp, 0, sizeof(*xp));
    xp->single = 1;
    xp->functions = (1u << TA_XF_COUNT) - 1;
    xp->keep = native ? 1ull << TA_OP_NOISE3 | 1ull << TA_OP_NOISE4 | 1ull << TA_OP_VNOISE3 : 0;
    memcpy(xp->seed_offset, seed_offset, sizeof(seed_offset));
    xp->trig_poly = 1; /* OSL's sin and cos are 15 and 80 ulp off */
}

/* "TYPE NAME(point P, float ntime, params...) { ... return R; }" */
static void texture_fn(struct ta_cprint *c, struct ta_buf *b, uint32_t root, const char *fname,
                       const char *rname, const char *cname)
{
    const char *rn[1] = { rname };
    int vec = c->x->ir.nodes[root].type == TA_T_V;
    ta_buf_printf(b, "%s %s(\n    point %s,\n    float ntime", vec ? "color" : "float", fname,
                  c->pname);
    print_params(c, b, 0);
    ta_buf_puts(b, ")\n{\n");
    ta_cprint_body(c, b, &root, rn, 1, "    ");
    if (vec)
        ta_buf_printf(b, "    color %s = color(%s[0], %s[1], %s[2]);\n    return %s;\n}\n\n", cname,
                      rname, rname, rname, cname);
    else
        ta_buf_printf(b, "    return %s;\n}\n\n", rname);
}

static int emit_osl(const struct ta_emit_req *rq, struct ta_buf *out)
{
    const struct ta_prog *p = rq->p;
    struct ta_names *names = rq->names;
    const char *prefix = names->prefix;
    const char *mode = rq->native ? "native mode: OSL's noise" : "exact mode: the reference noise";
    struct ta_expand_params xp;
    struct ta_xprog x;
    struct ta_cprint c;
    char vn[TA_CNAME], rn[TA_CNAME], cn[TA_CNAME], vf[TA_CNAME], cf[TA_CNAME];
    const char *rname[2];
    uint32_t roots[2];
    int res, nr = 0;
    expand_params(rq->native, &xp);
    xp.outputs = rq->part == PART_DISPLACEMENT ? TA_XOUT_VALUE : 0;
    if ((res = ta_expand(&x, p, &xp, rq->err)) < 0) {
        ta_xprog_free(&x);
        return res;
    }
    ta_cprint_init(&c, &osl_lang, &x, names);
    snprintf(c.pname, sizeof(c.pname), "%s_P", prefix);
    snprintf(vn, sizeof(vn), "%s_value", prefix);
    snprintf(rn, sizeof(rn), "%s_rgb", prefix);
    snprintf(cn, sizeof(cn), "%s_color", prefix);
    snprintf(vf, sizeof(vf), "%s_value", prefix);
    snprintf(cf, sizeof(cf), "%s_color", prefix);
    if (rq->part == PART_INCLUDE) {
        ta_buf_printf(out,
                      "/* texanim OSL include %s (%s): generated, do not edit.\n"
                      " * #include it in a shader, then call\n"
                      " *   float %s(point P, float ntime, ...)  the texture value\n"
                      " *   color %s(point P, float ntime, ...)  its linear colour\n"
                      " * with ntime the normalised time in [0,1] and P in the texture's space\n"
                      " * (e.g. transform(\"object\", P)); the exposed parameters follow ntime. "
                      "Every\n * name starts with %s_. */\n\n",
                      prefix, mode, vf, cf, prefix);
        ta_cprint_param_block(&c, out);
        ta_cprint_functions(&c, out);
        /* locals apart from the functions' names */
        ta_names_fresh(names, "v", vn, sizeof(vn));
        ta_names_fresh(names, "rgb", rn, sizeof(rn));
        ta_names_fresh(names, "c", cn, sizeof(cn));
        texture_fn(&c, out, x.out_value, vf, vn, NULL);
        texture_fn(&c, out, x.out_color, cf, rn, cn);
        ta_xprog_free(&x);
        goto check;
    }
    ta_buf_printf(out,
                  "/* texanim %s (%s): generated, do not edit.\n"
                  " * ntime is the normalised time in [0,1]: drive it from the host's frame\n"
                  " * number, frame / (N - 1) for N frames (a Blender driver, a RenderMan\n"
                  " * expression). P is read in `space` (\"object\" by default). */\n\n",
                  rq->part == PART_SHADER ? "OSL shader" : "OSL displacement shader", mode);
    ta_cprint_param_block(&c, out);
    ta_cprint_functions(&c, out);
    if (rq->part == PART_SHADER) {
        ta_buf_printf(out, "shader %s(\n    float ntime = 0.0\n        [[ float min = 0.0, "
                           "float max = 1.0, string help = \"normalised time\" ]]",
                      prefix);
        print_params(&c, out, 1);
        ta_buf_puts(out, ",\n    string space = \"object\",\n    output color Cout = 0.0,\n"
                         "    output float Fout = 0.0)\n{\n");
        roots[nr] = x.out_value;
        rname[nr++] = vn;
        roots[nr] = x.out_color;
        rname[nr++] = rn;
    } else {
        ta_buf_printf(out, "displacement %s_displace(\n    float ntime = 0.0,\n"
                           "    float Km = 0.1",
                      prefix);
        print_params(&c, out, 1);
        ta_buf_puts(out, ",\n    string space = \"object\")\n{\n");
        roots[nr] = x.out_value;
        rname[nr++] = vn;
    }
    ta_buf_printf(out, "    point %s = transform(space, P);\n", c.pname);
    ta_cprint_body(&c, out, roots, rname, nr, "    ");
    if (rq->part == PART_SHADER)
        ta_buf_printf(out, "    Fout = %s;\n    Cout = color(%s[0], %s[1], %s[2]);\n}\n", vn, rn,
                      rn, rn);
    else
        ta_buf_printf(out, "    P += Km * (%s - 0.5) * normalize(N);\n"
                           "    N = calculatenormal(P);\n}\n",
                      vn);
    ta_xprog_free(&x);
check:
    if (c.failed)
        return ta_fail(rq->err, &p->log, c.failed,
                       "osl: the program uses an op OSL cannot express (%s)",
                       ta_strerror(c.failed));
    return 0;
}

/* OSL's keywords, reserved words, global variables and standard library
 * functions, and the generated shaders' own fixed names. */
static const char *const osl_reserved[] = {
    "and", "break", "closure", "color", "continue", "do", "else", "emit", "float", "for", "if",
    "illuminance", "illuminate", "int", "matrix", "normal", "not", "or", "output", "point",
    "public", "return", "string", "struct", "vector", "void", "while", "shader", "surface",
    "displacement", "volume", "light",
    /* reserved for future use */
    "bool", "case", "catch", "char", "class", "const", "delete", "default", "double", "enum",
    "extern", "false", "friend", "goto", "inline", "long", "new", "operator", "private",
    "protected", "short", "signed", "sizeof", "static", "switch", "template", "this", "throw",
    "true", "try", "typedef", "uniform", "union", "unsigned", "varying", "virtual", "volatile",
    /* global variables */
    "P", "I", "N", "Ng", "dPdu", "dPdv", "Ps", "u", "v", "time", "dtime", "dPdtime", "Ci",
    /* standard library */
    "M_PI", "M_PI_2", "M_PI_4", "M_2_PI", "M_2PI", "M_4PI", "M_2_SQRTPI", "M_E", "M_LN2",
    "M_LN10", "M_LOG2E", "M_LOG10E", "M_SQRT2", "M_SQRT1_2", "radians", "degrees", "cos",
    "sin", "tan", "sincos", "acos", "asin", "atan", "atan2", "cosh", "sinh", "tanh", "pow",
    "exp", "exp2", "expm1", "log", "log2", "log10", "logb", "sqrt", "inversesqrt", "cbrt",
    "hypot", "abs", "fabs", "sign", "floor", "ceil", "round", "trunc", "fmod", "mod", "min",
    "max", "clamp", "mix", "select", "isnan", "isinf", "isfinite", "erf", "erfc", "dot",
    "cross", "length", "distance", "normalize", "faceforward", "reflect", "refract", "fresnel",
    "rotate", "transform", "transformu", "luminance", "blackbody", "wavelength_color",
    "transformc", "determinant", "transpose", "step", "linearstep", "smoothstep",
    "smooth_linearstep", "noise", "pnoise", "snoise", "psnoise", "cellnoise", "hashnoise",
    "spline", "splineinverse", "Dx", "Dy", "Dz", "filterwidth", "area", "calculatenormal",
    "aastep", "displace", "bump", "printf", "format", "error", "warning", "fprintf",
    "concat", "strlen", "startswith", "endswith", "stoi", "stof", "split", "substr", "getchar",
    "hash", "regex_search", "regex_match", "texture", "texture3d", "environment", "gettextureinfo",
    "pointcloud_search", "pointcloud_get", "pointcloud_write", "getattribute", "setmessage",
    "getmessage", "surfacearea", "raytype", "backfacing", "isconnected", "isconstant",
    "trace", "diffuse", "oren_nayar", "phong", "ward", "microfacet", "reflection",
    "refraction", "transparent", "translucent", "isotropic", "henyey_greenstein",
    "absorption", "emission", "background", "holdout", "debug", "exit",
    /* the generated shaders' own names */
    "ntime", "Km", "space", "Cout", "Fout",
    NULL,
};

static const struct ta_emit_part_info osl_parts[] = {
    { "shader", ".osl", "default", 0, "",
      "the shader PREFIX(float ntime, ..., string space, output color Cout, output float "
      "Fout): the texture's linear colour and value" },
    { "displacement", "_displace.osl", "default", 0, "",
      "the displacement shader PREFIX_displace(float ntime, float Km, ...): P moved along N "
      "by Km (value - 0.5)" },
    { "include", ".h", "default snippet", 0, "",
      "the helper functions with PREFIX_value(P, ntime, ...) and PREFIX_color(P, ntime, ...), "
      "to #include in one's own shader" },
};

const struct ta_emitter ta_emitter_osl = {
    .name = "osl",
    .ext = ".osl",
    .single_precision = 1,
    .reserved = osl_reserved,
    .modes = 1u << TA_EMIT_EXACT | 1u << TA_EMIT_NATIVE,
    .parts = osl_parts,
    .nparts = TA_ARRAY_SIZE(osl_parts),
    .options = NULL,
    .noptions = 0,
    .tmpl = ta_cfamily_tmpl,
    .over = osl_over,
    .nover = TA_ARRAY_SIZE(osl_over),
    .emit = emit_osl,
};
