/*
 * eval_int.h: the block evaluator's precomputed plan and its per-path
 * kernels (lib/eval.c, lib/eval_plan.c, lib/eval_kern.c).
 *
 * Everything about a program that does not depend on ntime is computed once
 * when the program is planned (ta_eplan_build): the uniform values that do
 * not depend on time, the broadcast blocks of those values, and for every
 * varying node where each argument's block comes from. A ta_eval call then
 * evaluates only the time-dependent uniforms, fills only their broadcast
 * blocks and runs the blocks. The plan is never written after it is built,
 * so one program can be evaluated from many threads at once.
 *
 * lib/eval_kern.c (the op kernels and the block loop) is compiled once per
 * SIMD path (lib/cpu.h) with its own flags; lib/eval.c picks the path.
 */
#ifndef TA_EVAL_INT_H
#define TA_EVAL_INT_H

#include <stddef.h>
#include <stdint.h>

#include "cpu.h"
#include "ir.h"
#include "prog_int.h"

/* Points per block: large enough to amortise the per-node dispatch, small
 * enough for the live slots to stay in cache. */
#define TA_BLOCK 128

/* Where an argument's block comes from: a kind in the top 4 bits and an
 * index below. WORK: slot `index` of the call's work buffer (stride points
 * each); P: component `index` of the caller's points; CONST: broadcast
 * block `index` of the plan (TA_BLOCK points each). */
#define TA_ESRC_NONE 0xffffffffu
#define TA_ESRC_WORK 0u
#define TA_ESRC_P 1u
#define TA_ESRC_CONST 2u
#define TA_ESRC(kind, idx) (((uint32_t)(kind) << 28) | (uint32_t)(idx))
#define TA_ESRC_KIND(s) ((s) >> 28)
#define TA_ESRC_IDX(s) ((s) & 0x0fffffffu)

/* One varying node, in evaluation order. */
struct ta_eins {
    uint32_t node;
    uint32_t src;  /* first of 3 * nargs sources in ta_eplan.src */
    uint32_t out;  /* first work slot of the result */
    uint32_t uni;  /* the kernel reads uniform argument values (fractal
                    * parameters, spline knots) */
};

struct ta_eplan {
    struct ta_eins *ins;
    size_t nins;
    uint32_t *src;
    size_t nwork;       /* work slots: the varying slots, then the time broadcasts */
    double *uval;       /* 3 per node: uniform values that do not depend on ntime */
    int32_t *tidx;      /* per node: index among the time-dependent uniforms, or -1 */
    uint32_t *tnodes;   /* the time-dependent uniform nodes, in order */
    size_t ntnodes;
    uint32_t *tbc;      /* time-dependent uniforms read as blocks */
    uint32_t *tbc_slot; /* their first work slot */
    size_t ntbc;
    double *cbd;        /* constant broadcast blocks, TA_BLOCK points each */
    float *cbf;
    size_t ncb;
    uint32_t out_node[4]; /* r, g, b, value */
    uint32_t out_src[4];  /* their source, or TA_ESRC_NONE when uniform */
    double params[TA_MAX_PARAMS];
};

/* Builds p->plan.ev from p->ir and p->plan; frees a previous one. */
int ta_eplan_build(struct ta_prog *p);
void ta_eplan_free(struct ta_eplan **ep);

/* The value of uniform node `node` (3 doubles): time-dependent ones from
 * tval (3 per time-dependent node), the others from the plan. */
static inline const double *ta_eplan_uget(const struct ta_eplan *ep, const double *tval,
                                          uint32_t node)
{
    return ep->tidx[node] >= 0 ? tval + 3 * (size_t)ep->tidx[node] : ep->uval + 3 * (size_t)node;
}

/* One call's state for the block loop. */
struct ta_ecall_d {
    const struct ta_prog *p;
    size_t n, stride;             /* points; work slot stride (<= TA_BLOCK) */
    const double *x, *y, *z;
    double *out[4];               /* r, g, b, value (NULL: not wanted) */
    double oval[4];               /* values of the uniform outputs */
    double *work;                 /* ep->nwork slots of `stride` points */
    const double *tval;
};
struct ta_ecall_f {
    const struct ta_prog *p;
    size_t n, stride;
    const float *x, *y, *z;
    float *out[4];
    float oval[4];
    float *work;
    const double *tval;
};

/* The block loop of each path. */
void ta_erun_d_portable(const struct ta_ecall_d *c);
void ta_erun_f_portable(const struct ta_ecall_f *c);
#if defined(TA_HAVE_X86_PATHS)
void ta_erun_d_avx2(const struct ta_ecall_d *c);
void ta_erun_f_avx2(const struct ta_ecall_f *c);
void ta_erun_d_avx512(const struct ta_ecall_d *c);
void ta_erun_f_avx512(const struct ta_ecall_f *c);
#endif

/* One node over m points (the portable kernel), for the expanded programs
 * of lib/expand.h. u[k] is argument k's uniform value when the op reads it
 * directly (lower case in ops.h). TA_OP_CALL gives NaN: the caller runs
 * helper calls itself. */
void ta_ekernel_d(const struct ta_ir *ir, const struct ta_node *n, size_t m, double *const *o,
                  double *const (*a)[3], const double *const *u);
void ta_ekernel_f(const struct ta_ir *ir, const struct ta_node *n, size_t m, float *const *o,
                  float *const (*a)[3], const double *const *u);

/* ta_eval and ta_evalf on a given path (for tests: every path must give the
 * same bits). The arguments as ta_eval's; TA_ERR_INVAL for a path this
 * build or CPU lacks. */
int ta_eval_path(const ta_prog *p, enum ta_simd path, double ntime, size_t n, const double *x,
                 const double *y, const double *z, double *r, double *g, double *b,
                 double *value);
int ta_evalf_path(const ta_prog *p, enum ta_simd path, float ntime, size_t n, const float *x,
                  const float *y, const float *z, float *r, float *g, float *b, float *value);

#endif /* TA_EVAL_INT_H */
