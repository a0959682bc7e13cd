/*
 * ops.h: every IR operation, declared once. Each consumer defines OP() and
 * includes this file: the enum, the name table, the evaluator, the folder
 * and every emitter's table.
 *
 * OP(id, name, nargs, result, args)
 *   nargs  number of arguments, or -1 for a variable count (at least 1)
 *   result F (float) or V (3-vector: point or colour)
 *   args   argument types as a string of F/V; for variable counts the
 *          first letter is the first argument and the second the rest
 *
 * Integer immediates: i0 is a seed (noise), a basis (splines) or a parameter
 * index (PARAM); i1 is a w period (4-D noise, 0 = 289).
 */

/* leaves */
OP(CONST,      "const",      0, F, "")
OP(CONSTV,     "constv",     0, V, "")
OP(P,          "P",          0, V, "")
OP(NTIME,      "ntime",      0, F, "")
OP(PARAM,      "param",      0, F, "")
/* float arithmetic */
OP(ADD,        "add",        2, F, "FF")
OP(SUB,        "sub",        2, F, "FF")
OP(MUL,        "mul",        2, F, "FF")
OP(DIV,        "div",        2, F, "FF")
OP(NEG,        "neg",        1, F, "F")
OP(MIN,        "min",        2, F, "FF")
OP(MAX,        "max",        2, F, "FF")
OP(ABS,        "abs",        1, F, "F")
OP(FLOOR,      "floor",      1, F, "F")
OP(MOD,        "mod",        2, F, "FF")   /* a - b*floor(a/b), as RSL mod */
OP(SQRT,       "sqrt",       1, F, "F")
OP(POW,        "pow",        2, F, "FF")
OP(EXP,        "exp",        1, F, "F")
OP(SIN,        "sin",        1, F, "F")
OP(COS,        "cos",        1, F, "F")
OP(ATAN2,      "atan2",      2, F, "FF")   /* atan2(y, x) */
OP(CLAMP,      "clamp",      3, F, "FFF")  /* min(max(a, lo), hi) */
OP(MIX,        "mix",        3, F, "FFF")  /* a*(1-t) + b*t */
OP(STEP,       "step",       2, F, "FF")   /* x < edge ? 0 : 1 (edge, x) */
OP(SMOOTHSTEP, "smoothstep", 3, F, "FFF")  /* (lo, hi, x) */
OP(SELLT,      "sellt",      4, F, "FFFF") /* a < b ? c : d */
/* vectors */
OP(VEC,        "vec",        3, V, "FFF")
OP(VX,         "vx",         1, F, "V")
OP(VY,         "vy",         1, F, "V")
OP(VZ,         "vz",         1, F, "V")
OP(VADD,       "vadd",       2, V, "VV")
OP(VSUB,       "vsub",       2, V, "VV")
OP(VMUL,       "vmul",       2, V, "VV")
OP(VSCALE,     "vscale",     2, V, "VF")
OP(VMIX,       "vmix",       3, V, "VVF")
OP(VCLAMP,     "vclamp",     3, V, "VFF")
OP(DOT,        "dot",        2, F, "VV")
OP(LENGTH,     "length",     1, F, "V")
/* noise */
OP(NOISE3,     "noise3",     1, F, "V")    /* [0,1] */
OP(SNOISE3,    "snoise3",    1, F, "V")    /* [-1,1] */
OP(NOISE4,     "noise4",     2, F, "VF")
OP(VNOISE3,    "vnoise3",    1, V, "V")
OP(FBM,        "fbm",        4, F, "VFFF") /* P, octaves, lacunarity, gain (uniform) */
OP(TURB,       "turb",       4, F, "VFFF")
OP(FBM4,       "fbm4",       5, F, "VFFFF") /* P, w, octaves, lacunarity, gain */
OP(TURB4,      "turb4",      5, F, "VFFFF")
/* splines */
OP(SPLINE,     "spline",    -1, F, "FF")   /* value, knots... */
OP(SPLINEV,    "splinev",   -1, V, "FV")   /* value, colour knots... */
