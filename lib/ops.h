/*
 * ops.h: every IR operation and every fact about it, declared once. Each
 * consumer defines OP() and includes this file (lib/ir.h builds the enum
 * and lib/ir.c the table struct ta_opinfo that everything else reads).
 *
 * OP(id, name, nargs, result, args, imm, flags)
 *   nargs  number of arguments, or -1 for a variable count (at least 1)
 *   result F (float) or V (3-vector: point or colour)
 *   args   argument types as a string of F/V; for variable counts the
 *          first letter is the first argument and the second the rest;
 *          lower case (f/v): the C kernel reads the argument's value once
 *          per call when it is uniform (fractal parameters, knots), so the
 *          block evaluator need not broadcast it
 *   imm    what the node's immediates hold (enum ta_imm in lib/ir.h):
 *          NONE; CONST imm[0]; CONSTV imm[0..2]; PARAM i0 = parameter
 *          index; ARG i0 = argument index of a helper function; SEED i0
 *          = noise seed; SEEDW i0 = seed, i1 = w period (0 = 289); BASIS
 *          i0 = spline basis; FN i0 = helper function (enum ta_xhelper)
 *   flags  LEAF   no arguments; set up by the evaluator, never printed
 *                 as an operation
 *          FOLD   the builder computes it when every argument is a
 *                 constant (with the C reference's arithmetic)
 *          UNIF   a shading language computes it in its own uniform
 *                 variables (a plain expression, not a function call)
 *          COMP   composite: lib/expand.c rewrites it into primitive
 *                 ops (the reference algorithm); a backend keeps it only
 *                 to call the renderer's own version (native mode)
 *          Every op without COMP (and without LEAF) is primitive: every
 *          backend has a template for it.
 */

/* leaves */
OP(CONST,      "const",      0, F, "",      CONST,  LEAF | UNIF)
OP(CONSTV,     "constv",     0, V, "",      CONSTV, LEAF | UNIF)
OP(P,          "P",          0, V, "",      NONE,   LEAF)
OP(NTIME,      "ntime",      0, F, "",      NONE,   LEAF | UNIF)
OP(PARAM,      "param",      0, F, "",      PARAM,  LEAF | UNIF)
OP(ARG,        "arg",        0, F, "",      ARG,    LEAF)          /* a helper's argument */
/* float arithmetic */
OP(ADD,        "add",        2, F, "FF",    NONE,   FOLD | UNIF)
OP(SUB,        "sub",        2, F, "FF",    NONE,   FOLD | UNIF)
OP(MUL,        "mul",        2, F, "FF",    NONE,   FOLD | UNIF)
OP(DIV,        "div",        2, F, "FF",    NONE,   FOLD | UNIF)
OP(NEG,        "neg",        1, F, "F",     NONE,   FOLD | UNIF)
OP(MIN,        "min",        2, F, "FF",    NONE,   FOLD | UNIF)
OP(MAX,        "max",        2, F, "FF",    NONE,   FOLD | UNIF)
OP(ABS,        "abs",        1, F, "F",     NONE,   FOLD | UNIF)
OP(FLOOR,      "floor",      1, F, "F",     NONE,   FOLD | UNIF)
OP(MOD,        "mod",        2, F, "FF",    NONE,   FOLD | UNIF)   /* a - b*floor(a/b), as RSL mod */
OP(IMOD,       "imod",       2, F, "FF",    NONE,   FOLD | UNIF)   /* a mod b in [0, b), exact, for
                                                                     * integers |a| < 2^21 (2^51 in
                                                                     * double) and 1 <= b <= 289:
                                                                     * a - b*floor((a + 0.5)/b), or a
                                                                     * target's exact remainder */
OP(REM,        "rem",        2, F, "FF",    NONE,   FOLD | UNIF)   /* the remainder with the sign
                                                                     * of a (C fmod), in (-b, b),
                                                                     * exact for the same integers:
                                                                     * IMOD of |a|, signed */
OP(SQRT,       "sqrt",       1, F, "F",     NONE,   FOLD | UNIF)
OP(POW,        "pow",        2, F, "FF",    NONE,   FOLD | UNIF)
OP(EXP,        "exp",        1, F, "F",     NONE,   FOLD | UNIF)
OP(SIN,        "sin",        1, F, "F",     NONE,   FOLD | UNIF)
OP(COS,        "cos",        1, F, "F",     NONE,   FOLD | UNIF)
OP(ATAN2,      "atan2",      2, F, "FF",    NONE,   FOLD | UNIF)   /* atan2(y, x) */
OP(CLAMP,      "clamp",      3, F, "FFF",   NONE,   FOLD | UNIF)   /* min(max(a, lo), hi) */
OP(MIX,        "mix",        3, F, "FFF",   NONE,   FOLD | UNIF)   /* a*(1-t) + b*t */
OP(STEP,       "step",       2, F, "FF",    NONE,   FOLD | UNIF)   /* x < edge ? 0 : 1 (edge, x) */
OP(SMOOTHSTEP, "smoothstep", 3, F, "FFF",   NONE,   FOLD | UNIF)   /* (lo, hi, x) */
OP(SELLT,      "sellt",      4, F, "FFFF",  NONE,   FOLD | UNIF)   /* a < b ? c : d */
OP(SEL3,       "sel3",       5, F, "FFFFF", NONE,   FOLD | UNIF)   /* a < b ? c : a == b ? d : e */
OP(WMUL,       "wmul",       2, F, "FF",    NONE,   FOLD | UNIF)   /* w * x, w uniform; x need not
                                                                     * be computed where w == 0 */
/* vectors */
OP(VEC,        "vec",        3, V, "FFF",   NONE,   FOLD | UNIF)
OP(VX,         "vx",         1, F, "V",     NONE,   FOLD | UNIF)
OP(VY,         "vy",         1, F, "V",     NONE,   FOLD | UNIF)
OP(VZ,         "vz",         1, F, "V",     NONE,   FOLD | UNIF)
OP(VADD,       "vadd",       2, V, "VV",    NONE,   FOLD | UNIF)
OP(VSUB,       "vsub",       2, V, "VV",    NONE,   FOLD | UNIF)
OP(VMUL,       "vmul",       2, V, "VV",    NONE,   FOLD | UNIF)
OP(VSCALE,     "vscale",     2, V, "VF",    NONE,   FOLD | UNIF)
OP(VMIX,       "vmix",       3, V, "VVF",   NONE,   FOLD | UNIF)
OP(VCLAMP,     "vclamp",     3, V, "VFF",   NONE,   FOLD | UNIF)
OP(DOT,        "dot",        2, F, "VV",    NONE,   FOLD | UNIF)
OP(LENGTH,     "length",     1, F, "V",     NONE,   FOLD | UNIF)
OP(VSELLT,     "vsellt",     4, V, "FFVV",  NONE,   FOLD | UNIF)   /* a < b ? c : d, vectors */
/* helper functions of expanded programs (lib/expand.h) */
OP(CALL,       "call",      -1, F, "FF",    FN,     0)
/* noise */
OP(NOISE3,     "noise3",     1, F, "V",     SEED,   FOLD | COMP)   /* [0,1] */
OP(SNOISE3,    "snoise3",    1, F, "V",     SEED,   FOLD | COMP)   /* [-1,1] */
OP(NOISE4,     "noise4",     2, F, "VF",    SEEDW,  FOLD | COMP)
OP(VNOISE3,    "vnoise3",    1, V, "V",     SEED,   FOLD | COMP)
OP(FBM,        "fbm",        4, F, "Vfff",  SEED,   FOLD | COMP)   /* P, octaves, lacunarity, gain */
OP(TURB,       "turb",       4, F, "Vfff",  SEED,   FOLD | COMP)
OP(FBM4,       "fbm4",       5, F, "VFfff", SEEDW,  FOLD | COMP)   /* P, w, octaves, lacunarity, gain */
OP(TURB4,      "turb4",      5, F, "VFfff", SEEDW,  FOLD | COMP)
/* splines */
OP(SPLINE,     "spline",    -1, F, "Ff",    BASIS,  FOLD | COMP)   /* value, knots... */
OP(SPLINEV,    "splinev",   -1, V, "Fv",    BASIS,  FOLD | COMP)   /* value, colour knots... */
