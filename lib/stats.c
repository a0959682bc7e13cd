/*
 * stats.c: facts about a program for tools (ta_prog_stats): node counts
 * per op, the noise evaluations per point and the colour map's knots,
 * read from the IR itself (a tool need not parse the "ir" emitter's text).
 *
 * It reads struct ta_node, ta_opinfo[].name and the ops named below, and
 * nothing of the other columns of ops.h: ops added there are counted in
 * ops[] with no change here.
 */
#include <limits.h>
#include <math.h>
#include <string.h>

#include "internal.h"
#include "ir.h"
#include "prog_int.h"

/* ops[] has room for every op (a negative array size otherwise). */
typedef char ta_prog_stats_ops_fit[TA_OP_COUNT <= TA_PROG_STATS_MAX_OPS ? 1 : -1];

/* The noise evaluations of a fractal sum of `o` octaves, as the evaluator
 * runs it: the whole octaves, and one more for a fraction. */
static size_t octave_calls(double o)
{
    if (!(o > 0))
        return 0;
    if (o >= (double)INT_MAX)
        return INT_MAX;
    return (size_t)ceil(o);
}

/* Adds the noise evaluations of varying node n. */
static void count_noise(const struct ta_ir *ir, const struct ta_node *n, struct ta_prog_stats *st)
{
    const struct ta_node *o;
    uint32_t oarg = 0;
    switch ((enum ta_op)n->op) {
    case TA_OP_NOISE3:
    case TA_OP_SNOISE3:
    case TA_OP_NOISE4:
        st->noise_calls += 1;
        return;
    case TA_OP_VNOISE3:
        st->noise_calls += 3;
        return;
    case TA_OP_FBM:
    case TA_OP_TURB:
        oarg = 1; /* P, octaves, lacunarity, gain */
        break;
    case TA_OP_FBM4:
    case TA_OP_TURB4:
        oarg = 2; /* P, w, octaves, lacunarity, gain */
        break;
    case TA_OP_CONST: case TA_OP_CONSTV: case TA_OP_P: case TA_OP_NTIME: case TA_OP_PARAM:
    case TA_OP_ARG: case TA_OP_ADD: case TA_OP_SUB: case TA_OP_MUL: case TA_OP_DIV:
    case TA_OP_NEG: case TA_OP_MIN: case TA_OP_MAX: case TA_OP_ABS: case TA_OP_FLOOR:
    case TA_OP_MOD: case TA_OP_IMOD: case TA_OP_REM: case TA_OP_SQRT: case TA_OP_POW: case TA_OP_EXP:
    case TA_OP_SIN: case TA_OP_COS: case TA_OP_ATAN2: case TA_OP_CLAMP: case TA_OP_MIX:
    case TA_OP_STEP: case TA_OP_SMOOTHSTEP: case TA_OP_SELLT: case TA_OP_SEL3: case TA_OP_WMUL:
    case TA_OP_VEC: case TA_OP_VX: case TA_OP_VY: case TA_OP_VZ: case TA_OP_VADD:
    case TA_OP_VSUB: case TA_OP_VMUL: case TA_OP_VSCALE: case TA_OP_VMIX: case TA_OP_VCLAMP:
    case TA_OP_DOT: case TA_OP_LENGTH: case TA_OP_VSELLT: case TA_OP_CALL:
    case TA_OP_SPLINE: case TA_OP_SPLINEV: case TA_OP_COUNT:
        return;
    }
    if (n->nargs <= oarg)
        return;
    o = &ir->nodes[ta_ir_args(ir, n)[oarg]];
    if (o->op != TA_OP_CONST) {
        st->open_octaves++;
        return;
    }
    st->noise_calls += octave_calls(o->imm[0]);
    if (o->imm[0] > st->octaves)
        st->octaves = o->imm[0];
}

/* The colour map: the colour output as one colour spline of the value
 * output over constant knots. */
static void colour_map(const struct ta_prog *p, struct ta_prog_stats *st)
{
    const struct ta_ir *ir = &p->ir;
    const struct ta_node *c;
    const uint32_t *args;
    uint32_t k;
    st->color_map = -1;
    if (!p->out_color || p->out_color >= ir->nnodes)
        return;
    c = &ir->nodes[p->out_color];
    if (c->op != TA_OP_SPLINEV || c->nargs < 2 || c->nargs - 1 > TA_SPLINE_MAX_KNOTS)
        return;
    args = ta_ir_args(ir, c);
    if (args[0] != p->out_value)
        return;
    for (k = 1; k < c->nargs; k++)
        if (ir->nodes[args[k]].op != TA_OP_CONSTV)
            return;
    for (k = 1; k < c->nargs; k++)
        memcpy(st->color_knots[k - 1], ir->nodes[args[k]].imm, sizeof(st->color_knots[0]));
    st->color_nknots = c->nargs - 1;
    st->color_map = (int)c->i0;
}

int ta_prog_stats(const ta_prog *p, struct ta_prog_stats *st)
{
    const struct ta_ir *ir;
    size_t i;
    if (!p || !st)
        return TA_ERR_INVAL;
    ir = &p->ir;
    memset(st, 0, sizeof(*st));
    st->nodes = ir->nnodes - 1;
    st->nops = TA_OP_COUNT;
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *n = &ir->nodes[i];
        st->ops[n->op]++;
        if (n->uniform)
            continue;
        st->varying++;
        count_noise(ir, n, st);
    }
    st->uses_time = ta_prog_uses_time(p);
    colour_map(p, st);
    return 0;
}

const char *ta_prog_op_name(size_t k)
{
    return k < TA_OP_COUNT ? ta_opinfo[k].name : NULL;
}
