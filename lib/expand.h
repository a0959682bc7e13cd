/*
 * expand.h: the expansion of composite ops into primitive IR.
 *
 * The reference algorithms (lattice noise, its 4-D form, fractal sums,
 * splines) are written once, in lib/expand.c, as IR built from primitive
 * ops: arithmetic, floor, comparisons and selects. The C kernels of
 * lib/noise_tmpl.h and lib/spline.c compute the same values (the tests tie
 * them together bit for bit), and every backend prints the expanded
 * program through its table of op templates, so no backend holds a copy
 * of an algorithm.
 *
 * Small pieces that recur (a hash stage, the fade, a lerp, a lattice
 * cell, a gradient, a whole noise) can be helper functions: each is
 * expanded once into its own IR, whose leaves are ARG nodes, and called
 * through CALL nodes; a backend chooses which helpers it prints as
 * functions and which it inlines.
 *
 * Exactness. The hash and the lattice cells are integers computed exactly:
 * remainders are taken as x - n floor(x * (1/n)) with a correction by n
 * where the quotient's rounding can miss by one, and the two-stage hash of
 * a float target keeps every intermediate below 2^23. An expanded program
 * therefore equals the C reference for finite coordinates below 2^53 in
 * double and below 2^24 - 289 in float; the C reference also reduces
 * larger and non-finite ones, which the expansion does not reproduce.
 */
#ifndef TA_EXPAND_H
#define TA_EXPAND_H

#include <stdint.h>

#include "ir.h"
#include "prog_int.h"

/* Helper functions, in the order they are printed (callees first). */
enum ta_xhelper {
    TA_XF_PERM,    /* one hash stage: perm(v) for v in 0..577 */
    TA_XF_FADE,    /* the quintic fade */
    TA_XF_LERP,    /* a + t (b - a) */
    TA_XF_CELL,    /* lattice cell of v, mod 289, plus the reduced seed */
    TA_XF_CELLW,   /* the w cell mod the w period, plus the seed mod the period */
    TA_XF_GRAD3,   /* gradient h dotted with (x, y, z) */
    TA_XF_GRAD4,   /* 4-D gradient h dotted with (x, y, z, w) */
    TA_XF_SNOISE3, /* signed 3-D noise of (x, y, z) with a reduced seed */
    TA_XF_SNOISE4, /* signed 4-D noise of (x, y, z, w), seed, w period */
    TA_XF_SLICE4,  /* native 4-D noise from two slices of the target's 3-D noise */
    TA_XF_ATAN2,   /* atan2(y, x) by octant reduction and a polynomial */
    TA_XF_SIN,     /* sin(x) by quadrant reduction and polynomials */
    TA_XF_COS,     /* cos(x), the same */
    TA_XF_EXP,     /* exp(x) by reduction to [-ln2/2, ln2/2], a polynomial and 2^k */
    TA_XF_POW,     /* pow(x, y) as 2^(y log2 x) with the exponent of x split off exactly */
    TA_XF_COUNT
};

/* How a target wants its program. */
/* Every field is part of the key under which expand.c keeps helper
 * bodies in the program's memo (fn_key): a new field goes there too. */
struct ta_expand_params {
    int single;         /* the target computes in 32-bit floats: the two-stage hash */
    int grad_select;    /* gradients as a select tree over h mod 16 (mod 32) instead of
                         * sign-bit arithmetic; a target whose selects run one branch
                         * (POV-Ray) pays for one leaf */
    int scalar;         /* the target has no vectors or compound ops: vectors become
                         * their components, and mix, clamp, mod, step, smoothstep, dot
                         * and length become arithmetic and selects */
    unsigned functions; /* bit (1 << enum ta_xhelper): printed as a function and called */
    uint64_t keep;      /* bit (1 << op): composite ops the target computes itself
                         * (native noise); the rest are expanded */
    int keep_splines;   /* catmull-rom and linear splines with uniform knots are kept
                         * (the target's own spline) */
    double seed_offset[3]; /* kept noise: seed s moves the point by s * this */
    int outputs;        /* TA_XOUT_* bits: the outputs to keep (0: both) */
    int stage_marks;    /* record each helper function's layers (struct ta_xfn) */
    int atan2_poly;     /* ATAN2 as helper TA_XF_ATAN2 (arithmetic and selects), for a
                         * target whose atan is not accurate (llvmpipe's is 50 ulp off
                         * near 45 degrees) */
    int trig_poly;      /* SIN, COS and EXP as helpers TA_XF_SIN, TA_XF_COS and TA_XF_EXP,
                         * for a target whose own are approximations (OSL's: 15, 80 and
                         * 90 ulp) */
    int pow_poly;       /* POW as helper TA_XF_POW, for a target whose pow is
                         * exp2(y log2 x) in float (llvmpipe and SwiftShader: 9 and 10 ulp
                         * on |x| <= 4, |y| <= 4) */
};

#define TA_XOUT_COLOR 1
#define TA_XOUT_VALUE 2

/* A helper function: its body, whose ARG nodes are its arguments. With
 * stage_marks, `marks` lists the values that end a layer of the algorithm
 * (the fractions and cells, each hash level, the gradients and fades, each
 * level of lerps): a target that computes a function in stages (POV-Ray's
 * chains) passes these from one stage to the next and recomputes the rest
 * where it is read. */
struct ta_xfn {
    struct ta_ir ir;
    uint32_t root;
    uint32_t nargs;
    int built;
    uint32_t *marks;
    size_t nmarks;
};

struct ta_xprog {
    struct ta_ir ir;
    uint32_t out_color, out_value;
    struct ta_xfn fn[TA_XF_COUNT];
    unsigned used;                 /* bit per helper the program calls */
    const struct ta_prog *src;
};

/* The stem (for the name allocator) and a one-line description of a helper. */
const char *ta_xhelper_stem(enum ta_xhelper h);
const char *ta_xhelper_doc(enum ta_xhelper h);
/* The name stem of argument k of a helper (NULL past its last). */
const char *ta_xhelper_arg(enum ta_xhelper h, unsigned k);

/* Expands `p` into `x` (which the caller frees with ta_xprog_free, also
 * after a failure). Returns 0, TA_ERR_NOMEM, TA_ERR_LIMIT, or
 * TA_ERR_UNSUPPORTED (fractal parameters that depend on the point). */
int ta_expand(struct ta_xprog *x, const struct ta_prog *p, const struct ta_expand_params *ep,
              struct ta_error *err);
void ta_xprog_free(struct ta_xprog *x);

/* Evaluates an expanded program at n points, every node in the
 * evaluation type (the uniform ones too, as a float shading language
 * does); composite ops kept for a target are computed by the C
 * reference. For the tests: ta_eval keeps its fast composite kernels.
 * Output arrays may be NULL. */
int ta_xeval(const struct ta_xprog *x, double ntime, size_t n, const double *px,
             const double *py, const double *pz, double *r, double *g, double *b,
             double *value);
int ta_xevalf(const struct ta_xprog *x, float ntime, size_t n, const float *px, const float *py,
              const float *pz, float *r, float *g, float *b, float *value);

#endif /* TA_EXPAND_H */
