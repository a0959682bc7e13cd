/*
 * ir.c: the IR builder (eager folding, hash-consing), scalar evaluation of
 * one node, and rebuilding (pruning and folding of time and parameters).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "ir.h"
#include "noise_int.h"
#include "texanim/spline.h"

const struct ta_opinfo ta_opinfo[TA_OP_COUNT] = {
#define F TA_T_F
#define V TA_T_V
#define LEAF TA_OPF_LEAF
#define FOLD TA_OPF_FOLD
#define UNIF TA_OPF_UNIF
#define COMP TA_OPF_COMP
#define OP(id, name, nargs, res, args, imm, flags) \
    { name, nargs, res, args, TA_IMM_##imm, flags },
#include "ops.h"
#undef OP
#undef F
#undef V
#undef LEAF
#undef FOLD
#undef UNIF
#undef COMP
};

int ta_ir_init(struct ta_ir *ir)
{
    memset(ir, 0, sizeof(*ir));
    ir->cap = 64;
    ir->nodes = calloc(ir->cap, sizeof(*ir->nodes));
    ir->acap = 128;
    ir->args = calloc(ir->acap, sizeof(*ir->args));
    ir->hcap = 256;
    ir->hash = calloc(ir->hcap, sizeof(*ir->hash));
    if (!ir->nodes || !ir->args || !ir->hash) {
        ta_ir_free(ir);
        return TA_ERR_NOMEM;
    }
    ir->nnodes = 1; /* node 0 is "none" */
    ir->nargs = 0;
    return 0;
}

void ta_ir_free(struct ta_ir *ir)
{
    free(ir->nodes);
    free(ir->args);
    free(ir->hash);
    memset(ir, 0, sizeof(*ir));
}

/* Multiply-xor over the fields, two arguments a step, then a finaliser:
 * the table takes the low bits, which must depend on every input. */
static uint64_t node_hash(const struct ta_node *n, const uint32_t *args)
{
    const uint64_t m = 0x9e3779b97f4a7c15u;
    uint64_t h = 1469598103934665603u;
    uint32_t k;
    h = (h ^ ((uint64_t)n->op | (uint64_t)n->type << 16 | (uint64_t)n->nargs << 32)) * m;
    h = (h ^ ((uint64_t)(uint32_t)n->i0 | (uint64_t)(uint32_t)n->i1 << 32)) * m;
    h = (h ^ ta_hash_dbits(n->imm[0])) * m;
    h = (h ^ ta_hash_dbits(n->imm[1])) * m;
    h = (h ^ ta_hash_dbits(n->imm[2])) * m;
    for (k = 0; k + 1 < n->nargs; k += 2)
        h = (h ^ ((uint64_t)args[k] | (uint64_t)args[k + 1] << 32)) * m;
    if (k < n->nargs)
        h = (h ^ args[k]) * m;
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdu;
    h ^= h >> 33;
    return h;
}

static int node_equal(const struct ta_ir *ir, const struct ta_node *a, const struct ta_node *b,
                      const uint32_t *bargs)
{
    if (a->op != b->op || a->type != b->type || a->nargs != b->nargs || a->i0 != b->i0 ||
        a->i1 != b->i1)
        return 0;
    if (ta_hash_dbits(a->imm[0]) != ta_hash_dbits(b->imm[0]) ||
        ta_hash_dbits(a->imm[1]) != ta_hash_dbits(b->imm[1]) ||
        ta_hash_dbits(a->imm[2]) != ta_hash_dbits(b->imm[2]))
        return 0;
    return !a->nargs || !memcmp(ir->args + a->args, bargs, a->nargs * sizeof(*bargs));
}

/* Table entries: the node's 32-bit hash above its index (0: empty), so
 * growing moves entries without hashing nodes again and a probe compares
 * hashes before nodes. */
static int grow_hash(struct ta_ir *ir)
{
    size_t ncap = ir->hcap * 2, i;
    uint64_t *nh = calloc(ncap, sizeof(*nh));
    if (!nh)
        return TA_ERR_NOMEM;
    for (i = 0; i < ir->hcap; i++) {
        uint64_t e = ir->hash[i];
        size_t j;
        if (!e)
            continue;
        for (j = (size_t)(e >> 32) & (ncap - 1); nh[j]; j = (j + 1) & (ncap - 1))
            ;
        nh[j] = e;
    }
    free(ir->hash);
    ir->hash = nh;
    ir->hcap = ncap;
    return 0;
}

static uint32_t intern(struct ta_ir *ir, const struct ta_node *tmpl, const uint32_t *args)
{
    uint64_t h;
    size_t j;
    struct ta_node *n;
    if (ir->failed)
        return 0;
    h = node_hash(tmpl, args) & 0xffffffffu;
    for (j = (size_t)h & (ir->hcap - 1); ir->hash[j]; j = (j + 1) & (ir->hcap - 1)) {
        uint64_t e = ir->hash[j];
        if (e >> 32 == h && node_equal(ir, &ir->nodes[(uint32_t)e], tmpl, args))
            return (uint32_t)e;
    }
    if (ir->nnodes >= TA_IR_MAX_NODES) {
        ir->failed = TA_ERR_LIMIT;
        return 0;
    }
    if (ir->nnodes == ir->cap) {
        struct ta_node *nn = realloc(ir->nodes, ir->cap * 2 * sizeof(*nn));
        if (!nn) {
            ir->failed = TA_ERR_NOMEM;
            return 0;
        }
        ir->nodes = nn;
        ir->cap *= 2;
    }
    if (ir->nargs + tmpl->nargs > ir->acap) {
        size_t ncap = ir->acap * 2 + tmpl->nargs;
        uint32_t *na = realloc(ir->args, ncap * sizeof(*na));
        if (!na) {
            ir->failed = TA_ERR_NOMEM;
            return 0;
        }
        ir->args = na;
        ir->acap = ncap;
    }
    n = &ir->nodes[ir->nnodes];
    *n = *tmpl;
    n->args = (uint32_t)ir->nargs;
    if (tmpl->nargs)
        memcpy(ir->args + ir->nargs, args, tmpl->nargs * sizeof(*args));
    ir->nargs += tmpl->nargs;
    ir->hash[j] = h << 32 | (uint64_t)ir->nnodes;
    ir->nnodes++;
    if (ir->nnodes * 2 > ir->hcap && grow_hash(ir) < 0) {
        ir->failed = TA_ERR_NOMEM;
        return 0;
    }
    return (uint32_t)(ir->nnodes - 1);
}

uint32_t ta_ir_const(struct ta_ir *ir, double v)
{
    struct ta_node n;
    memset(&n, 0, sizeof(n));
    n.op = TA_OP_CONST;
    n.type = TA_T_F;
    n.uniform = 1;
    n.imm[0] = v;
    return intern(ir, &n, NULL);
}

uint32_t ta_ir_constv(struct ta_ir *ir, double x, double y, double z)
{
    struct ta_node n;
    memset(&n, 0, sizeof(n));
    n.op = TA_OP_CONSTV;
    n.type = TA_T_V;
    n.uniform = 1;
    n.imm[0] = x;
    n.imm[1] = y;
    n.imm[2] = z;
    return intern(ir, &n, NULL);
}

static int is_const(const struct ta_ir *ir, uint32_t a)
{
    int op = ir->nodes[a].op;
    return op == TA_OP_CONST || op == TA_OP_CONSTV;
}

static int is_constval(const struct ta_ir *ir, uint32_t a, double v)
{
    const struct ta_node *n = &ir->nodes[a];
    if (n->op == TA_OP_CONST)
        return n->imm[0] == v;
    if (n->op == TA_OP_CONSTV)
        return n->imm[0] == v && n->imm[1] == v && n->imm[2] == v;
    return 0;
}

#define MAXARGS (TA_SPLINE_MAX_KNOTS + 1)

uint32_t ta_ir_op(struct ta_ir *ir, enum ta_op op, const uint32_t *args, uint32_t nargs,
                  int32_t i0, int32_t i1)
{
    const struct ta_opinfo *oi;
    struct ta_node n;
    uint32_t k;
    int allconst = 1;
    if (ir->failed)
        return 0;
    if ((unsigned)op >= TA_OP_COUNT) {
        ir->failed = TA_ERR_INVAL;
        return 0;
    }
    oi = &ta_opinfo[op];
    /* variable counts: at least one argument; a spline has a value and knots */
    if (oi->nargs >= 0 ? nargs != (uint32_t)oi->nargs
                       : (nargs < (oi->imm == TA_IMM_BASIS ? 2u : 1u) || nargs > MAXARGS)) {
        ir->failed = TA_ERR_INVAL;
        return 0;
    }
    memset(&n, 0, sizeof(n));
    n.op = (uint16_t)op;
    n.type = (uint8_t)oi->result;
    n.nargs = nargs;
    n.i0 = i0;
    n.i1 = i1;
    n.uniform = op != TA_OP_P && op != TA_OP_ARG;
    for (k = 0; k < nargs; k++) {
        char want = oi->nargs >= 0 ? oi->args[k] : oi->args[k ? 1 : 0];
        uint32_t a = args[k];
        if (!a || a >= ir->nnodes ||
            ir->nodes[a].type != (want == 'V' || want == 'v' ? TA_T_V : TA_T_F)) {
            ir->failed = TA_ERR_INVAL;
            return 0;
        }
        if (!ir->nodes[a].uniform)
            n.uniform = 0;
        if (!is_const(ir, a))
            allconst = 0;
    }
    if (!(oi->flags & TA_OPF_FOLD))
        allconst = 0;
    /* Identities that leave nothing to compute. */
    if (op == TA_OP_MUL && is_constval(ir, args[1], 1.0))
        return args[0];
    if (op == TA_OP_MUL && is_constval(ir, args[0], 1.0))
        return args[1];
    if ((op == TA_OP_ADD || op == TA_OP_SUB) && is_constval(ir, args[1], 0.0))
        return args[0];
    if (op == TA_OP_ADD && is_constval(ir, args[0], 0.0))
        return args[1];
    if (op == TA_OP_VSCALE && is_constval(ir, args[1], 1.0))
        return args[0];
    /* A factor of zero removes its operand: effects keep every value
     * finite, so 0 * x is 0, and an effect switched off (a strength or an
     * amplitude of 0) leaves no trace in the program or the emitted code. */
    if (op == TA_OP_MUL && (is_constval(ir, args[0], 0.0) || is_constval(ir, args[1], 0.0)))
        return ta_ir_const(ir, 0);
    if ((op == TA_OP_VSCALE || op == TA_OP_VMUL) &&
        (is_constval(ir, args[0], 0.0) || is_constval(ir, args[1], 0.0)))
        return ta_ir_constv(ir, 0, 0, 0);
    if (op == TA_OP_DOT && (is_constval(ir, args[0], 0.0) || is_constval(ir, args[1], 0.0)))
        return ta_ir_const(ir, 0);
    if ((op == TA_OP_VADD || op == TA_OP_VSUB) && is_constval(ir, args[1], 0.0))
        return args[0];
    if (op == TA_OP_VADD && is_constval(ir, args[0], 0.0))
        return args[1];
    /* A known weight needs no guard. */
    if (op == TA_OP_WMUL && is_const(ir, args[0]))
        return ta_ir_op2(ir, TA_OP_MUL, args[0], args[1]);
    if (allconst) {
        double argv[MAXARGS][3], out[3];
        for (k = 0; k < nargs; k++)
            memcpy(argv[k], ir->nodes[args[k]].imm, sizeof(argv[k]));
        n.args = 0;
        if (ta_ir_eval_node(ir, &n, (const double (*)[3])argv, 0, NULL, out) == 0 ||
            (n.op == TA_OP_SPLINE || n.op == TA_OP_SPLINEV)) {
            /* Splines read their argument values from argv too. */
            if (oi->result == TA_T_V)
                return ta_ir_constv(ir, out[0], out[1], out[2]);
            return ta_ir_const(ir, out[0]);
        }
    }
    return intern(ir, &n, args);
}

uint32_t ta_ir_op1(struct ta_ir *ir, enum ta_op op, uint32_t a)
{
    return ta_ir_op(ir, op, &a, 1, 0, 0);
}

uint32_t ta_ir_op2(struct ta_ir *ir, enum ta_op op, uint32_t a, uint32_t b)
{
    uint32_t v[2] = { a, b };
    return ta_ir_op(ir, op, v, 2, 0, 0);
}

uint32_t ta_ir_op3(struct ta_ir *ir, enum ta_op op, uint32_t a, uint32_t b, uint32_t c)
{
    uint32_t v[3] = { a, b, c };
    return ta_ir_op(ir, op, v, 3, 0, 0);
}

int ta_ir_eval_node(const struct ta_ir *ir, const struct ta_node *n, const double (*a)[3],
                    double ntime, const double *params, double o[3])
{
    double t;
    int k;
    (void)ir;
    o[0] = o[1] = o[2] = 0;
    switch ((enum ta_op)n->op) {
    case TA_OP_CONST: o[0] = n->imm[0]; break;
    case TA_OP_CONSTV: memcpy(o, n->imm, sizeof(n->imm)); break;
    case TA_OP_P: return -1;
    case TA_OP_ARG: return -1;   /* helper bodies: evaluated by lib/expand.c */
    case TA_OP_CALL: return -1;
    case TA_OP_NTIME: o[0] = ntime; break;
    case TA_OP_PARAM: o[0] = params ? params[n->i0] : 0; break;
    case TA_OP_ADD: o[0] = a[0][0] + a[1][0]; break;
    case TA_OP_SUB: o[0] = a[0][0] - a[1][0]; break;
    case TA_OP_MUL: o[0] = a[0][0] * a[1][0]; break;
    case TA_OP_DIV: o[0] = a[0][0] / a[1][0]; break;
    case TA_OP_NEG: o[0] = -a[0][0]; break;
    case TA_OP_MIN: o[0] = a[0][0] < a[1][0] ? a[0][0] : a[1][0]; break;
    case TA_OP_MAX: o[0] = a[0][0] > a[1][0] ? a[0][0] : a[1][0]; break;
    case TA_OP_ABS: o[0] = a[0][0] < 0 ? -a[0][0] : a[0][0]; break;
    case TA_OP_FLOOR: o[0] = floor(a[0][0]); break;
    case TA_OP_MOD: o[0] = a[0][0] - a[1][0] * floor(a[0][0] / a[1][0]); break;
    case TA_OP_IMOD: o[0] = a[0][0] - a[1][0] * floor((a[0][0] + 0.5) / a[1][0]); break;
    case TA_OP_REM:
        o[0] = a[0][0] < 0 ? a[0][0] + a[1][0] * floor((0.5 - a[0][0]) / a[1][0])
                           : a[0][0] - a[1][0] * floor((a[0][0] + 0.5) / a[1][0]);
        break;
    case TA_OP_SQRT: o[0] = sqrt(a[0][0]); break;
    case TA_OP_POW: o[0] = pow(a[0][0], a[1][0]); break;
    case TA_OP_EXP: o[0] = exp(a[0][0]); break;
    case TA_OP_SIN: o[0] = sin(a[0][0]); break;
    case TA_OP_COS: o[0] = cos(a[0][0]); break;
    case TA_OP_ATAN2: o[0] = atan2(a[0][0], a[1][0]); break;
    case TA_OP_CLAMP:
        t = a[0][0] > a[1][0] ? a[0][0] : a[1][0];
        o[0] = t < a[2][0] ? t : a[2][0];
        break;
    case TA_OP_MIX: o[0] = a[0][0] * (1 - a[2][0]) + a[1][0] * a[2][0]; break;
    case TA_OP_STEP: o[0] = a[1][0] < a[0][0] ? 0 : 1; break;
    case TA_OP_SMOOTHSTEP: o[0] = ta_smoothstep(a[0][0], a[1][0], a[2][0]); break;
    case TA_OP_SELLT: o[0] = a[0][0] < a[1][0] ? a[2][0] : a[3][0]; break;
    case TA_OP_SEL3:
        o[0] = a[0][0] < a[1][0] ? a[2][0] : a[0][0] == a[1][0] ? a[3][0] : a[4][0];
        break;
    case TA_OP_WMUL: o[0] = a[0][0] * a[1][0]; break;
    case TA_OP_VEC: o[0] = a[0][0]; o[1] = a[1][0]; o[2] = a[2][0]; break;
    case TA_OP_VX: o[0] = a[0][0]; break;
    case TA_OP_VY: o[0] = a[0][1]; break;
    case TA_OP_VZ: o[0] = a[0][2]; break;
    case TA_OP_VADD: for (k = 0; k < 3; k++) o[k] = a[0][k] + a[1][k]; break;
    case TA_OP_VSUB: for (k = 0; k < 3; k++) o[k] = a[0][k] - a[1][k]; break;
    case TA_OP_VMUL: for (k = 0; k < 3; k++) o[k] = a[0][k] * a[1][k]; break;
    case TA_OP_VSCALE: for (k = 0; k < 3; k++) o[k] = a[0][k] * a[1][0]; break;
    case TA_OP_VMIX:
        for (k = 0; k < 3; k++) o[k] = a[0][k] * (1 - a[2][0]) + a[1][k] * a[2][0];
        break;
    case TA_OP_VCLAMP:
        for (k = 0; k < 3; k++) {
            t = a[0][k] > a[1][0] ? a[0][k] : a[1][0];
            o[k] = t < a[2][0] ? t : a[2][0];
        }
        break;
    case TA_OP_DOT: o[0] = a[0][0] * a[1][0] + a[0][1] * a[1][1] + a[0][2] * a[1][2]; break;
    case TA_OP_VSELLT: memcpy(o, a[0][0] < a[1][0] ? a[2] : a[3], 3 * sizeof(*o)); break;
    case TA_OP_LENGTH:
        o[0] = sqrt(a[0][0] * a[0][0] + a[0][1] * a[0][1] + a[0][2] * a[0][2]);
        break;
    case TA_OP_NOISE3: o[0] = ta_noise3(a[0][0], a[0][1], a[0][2], n->i0); break;
    case TA_OP_SNOISE3: o[0] = ta_snoise3(a[0][0], a[0][1], a[0][2], n->i0); break;
    case TA_OP_NOISE4: o[0] = ta_noise4(a[0][0], a[0][1], a[0][2], a[1][0], n->i0, n->i1); break;
    case TA_OP_VNOISE3: ta_vnoise3(a[0][0], a[0][1], a[0][2], n->i0, o); break;
    case TA_OP_FBM:
    case TA_OP_TURB:
        ta_fractal_batch(1, &a[0][0], &a[0][1], &a[0][2], NULL, 0, a[1][0], a[2][0], a[3][0],
                         n->i0, n->op == TA_OP_TURB, o);
        break;
    case TA_OP_FBM4:
    case TA_OP_TURB4:
        ta_fractal_batch(1, &a[0][0], &a[0][1], &a[0][2], &a[1][0], n->i1, a[2][0], a[3][0],
                         a[4][0], n->i0, n->op == TA_OP_TURB4, o);
        break;
    case TA_OP_SPLINE: {
        double knots[TA_SPLINE_MAX_KNOTS];
        for (k = 1; k < (int)n->nargs; k++)
            knots[k - 1] = a[k][0];
        if (ta_spline_eval((enum ta_spline_basis)n->i0, a[0][0], n->nargs - 1, knots, o) < 0)
            o[0] = NAN;
        break;
    }
    case TA_OP_SPLINEV: {
        double knots[TA_SPLINE_MAX_KNOTS][3];
        for (k = 1; k < (int)n->nargs; k++)
            memcpy(knots[k - 1], a[k], sizeof(knots[0]));
        if (ta_spline_eval_color((enum ta_spline_basis)n->i0, a[0][0], n->nargs - 1,
                                 (const double (*)[3])knots, o) < 0)
            o[0] = o[1] = o[2] = NAN;
        break;
    }
    case TA_OP_COUNT: return -1;
    }
    return 0;
}

/* Rebuilds in post-order from the roots (arguments in order), so the
 * result depends only on what reaches the outputs: nodes that were created
 * and then left unused (an effect switched off) leave no trace, not even in
 * the numbering. */
int ta_ir_rebuild(struct ta_ir *out, const struct ta_ir *in, uint32_t *roots, size_t nroots,
                  int fold_time, double ntime, int fold_params, const double *params)
{
    unsigned char *state;
    uint32_t *map, *stack, *next;
    size_t i, sp;
    int r;
    if ((r = ta_ir_init(out)) < 0)
        return r;
    state = calloc(in->nnodes, 1);
    map = calloc(in->nnodes, sizeof(*map));
    stack = malloc(in->nnodes * sizeof(*stack));
    next = calloc(in->nnodes, sizeof(*next));
    if (!state || !map || !stack || !next) {
        free(state);
        free(map);
        free(stack);
        free(next);
        ta_ir_free(out);
        return TA_ERR_NOMEM;
    }
    for (i = 0; i < nroots; i++) {
        if (roots[i] == 0 || roots[i] >= in->nnodes || state[roots[i]])
            continue;
        sp = 0;
        stack[sp++] = roots[i];
        state[roots[i]] = 1;
        while (sp) {
            uint32_t t = stack[sp - 1];
            const struct ta_node *n = &in->nodes[t];
            if (next[t] < n->nargs) {
                uint32_t a = in->args[n->args + next[t]++];
                if (!state[a]) {
                    state[a] = 1;
                    stack[sp++] = a;
                }
                continue;
            }
            sp--;
            state[t] = 2;
            if (n->op == TA_OP_CONST) {
                map[t] = ta_ir_const(out, n->imm[0]);
            } else if (n->op == TA_OP_CONSTV) {
                map[t] = ta_ir_constv(out, n->imm[0], n->imm[1], n->imm[2]);
            } else if (n->op == TA_OP_NTIME && fold_time) {
                map[t] = ta_ir_const(out, ntime);
            } else if (n->op == TA_OP_PARAM && fold_params) {
                map[t] = ta_ir_const(out, params[n->i0]);
            } else {
                uint32_t args[MAXARGS], k;
                for (k = 0; k < n->nargs; k++)
                    args[k] = map[in->args[n->args + k]];
                map[t] = ta_ir_op(out, (enum ta_op)n->op, args, n->nargs, n->i0, n->i1);
            }
        }
    }
    for (i = 0; i < nroots; i++)
        roots[i] = roots[i] < in->nnodes ? map[roots[i]] : 0;
    free(state);
    free(map);
    free(stack);
    free(next);
    if (out->failed) {
        r = out->failed;
        ta_ir_free(out);
        return r;
    }
    return 0;
}
