/*
 * ir.h: the intermediate representation.
 *
 * A program is a flat array of nodes referenced by uint32_t index; index 0
 * is "none". Arguments always refer to earlier nodes, so the array is in
 * topological order. A node is uniform when it does not depend on P (its
 * value is the same for every point of a frame) and varying otherwise.
 *
 * The builder folds eagerly: an operation whose arguments are all constants
 * becomes a constant, computed by the same scalar code the evaluator runs
 * for uniform nodes; identical nodes are shared (hash-consing), so the IR of
 * a deep scene grows linearly.
 */
#ifndef TA_IR_H
#define TA_IR_H

#include <stddef.h>
#include <stdint.h>

#include "texanim/common.h"

enum ta_op {
#define OP(id, name, nargs, res, args, imm, flags) TA_OP_##id,
#include "ops.h"
#undef OP
    TA_OP_COUNT
};

enum ta_type { TA_T_F = 1, TA_T_V = 2 };

/* What a node's immediates hold (the imm column of ops.h). */
enum ta_imm {
    TA_IMM_NONE = 0,
    TA_IMM_CONST,  /* imm[0] */
    TA_IMM_CONSTV, /* imm[0..2] */
    TA_IMM_PARAM,  /* i0: parameter index */
    TA_IMM_ARG,    /* i0: argument index of a helper function */
    TA_IMM_SEED,   /* i0: noise seed */
    TA_IMM_SEEDW,  /* i0: seed, i1: w period (0 = 289) */
    TA_IMM_BASIS,  /* i0: enum ta_spline_basis */
    TA_IMM_FN,     /* i0: helper function (enum ta_xhelper) */
};

/* The flags column of ops.h. */
#define TA_OPF_LEAF 1u
#define TA_OPF_FOLD 2u
#define TA_OPF_UNIF 4u
#define TA_OPF_COMP 8u

struct ta_opinfo {
    const char *name;
    int nargs;
    enum ta_type result;
    const char *args;
    enum ta_imm imm;
    unsigned flags;
};

/* A primitive op: one every backend has a template for. */
static inline int ta_op_primitive(unsigned op)
{
    extern const struct ta_opinfo ta_opinfo[];
    return !(ta_opinfo[op].flags & (TA_OPF_LEAF | TA_OPF_COMP));
}
extern const struct ta_opinfo ta_opinfo[TA_OP_COUNT];

struct ta_node {
    uint16_t op;
    uint8_t type;     /* enum ta_type */
    uint8_t uniform;  /* 1 when the value is the same for every point */
    uint32_t nargs;
    uint32_t args;    /* index of the first argument in ir->args */
    int32_t i0, i1;
    double imm[3];    /* constants */
};

#define TA_IR_MAX_NODES (1u << 22)

struct ta_ir {
    struct ta_node *nodes; /* nodes[0] is "none" */
    size_t nnodes, cap;
    uint32_t *args;
    size_t nargs, acap;
    uint64_t *hash;        /* hash-consing table: 32-bit node hash << 32 | node index, 0 = empty */
    size_t hcap;
    int failed;            /* sticky: an allocation failed or a limit was hit */
};

int ta_ir_init(struct ta_ir *ir);
void ta_ir_free(struct ta_ir *ir);

/* Appends (or finds) a node; returns its index, or 0 once the IR failed. */
uint32_t ta_ir_op(struct ta_ir *ir, enum ta_op op, const uint32_t *args, uint32_t nargs,
                  int32_t i0, int32_t i1);
uint32_t ta_ir_const(struct ta_ir *ir, double v);
uint32_t ta_ir_constv(struct ta_ir *ir, double x, double y, double z);

/* Shorthands. */
uint32_t ta_ir_op1(struct ta_ir *ir, enum ta_op op, uint32_t a);
uint32_t ta_ir_op2(struct ta_ir *ir, enum ta_op op, uint32_t a, uint32_t b);
uint32_t ta_ir_op3(struct ta_ir *ir, enum ta_op op, uint32_t a, uint32_t b, uint32_t c);

static inline const uint32_t *ta_ir_args(const struct ta_ir *ir, const struct ta_node *n)
{
    return ir->args + n->args;
}

/* Evaluates one node from its argument values (scalar, double). `argv[k]`
 * holds argument k (floats in [0]). `params` supplies PARAM values and
 * `ntime` NTIME. Returns 0, or -1 for P (which has no scalar value). */
int ta_ir_eval_node(const struct ta_ir *ir, const struct ta_node *n, const double (*argv)[3],
                    double ntime, const double *params, double out[3]);

/* Rebuilds `in` into `out` keeping only what reaches the roots, with NTIME
 * replaced by the constant `ntime` when fold_time is set and PARAM by its
 * value in `params` when fold_params is set. roots[] are updated to their
 * new indices. */
int ta_ir_rebuild(struct ta_ir *out, const struct ta_ir *in, uint32_t *roots, size_t nroots,
                  int fold_time, double ntime, int fold_params, const double *params);

#endif /* TA_IR_H */
