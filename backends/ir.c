/*
 * ir.c: the IR text dump, one line per node:
 *     %N = op %a %b ... [seed=..] [basis=..]    ; type class
 * followed by the outputs. Constants print so they read back exactly.
 */
#include "emitter.h"
#include "internal.h"
#include "texanim/noise.h"
#include "texanim/spline.h"

static int emit_ir(const struct ta_emit_req *rq, struct ta_buf *b)
{
    const struct ta_prog *p = rq->p;
    const struct ta_ir *ir = &p->ir;
    size_t i;
    ta_buf_printf(b, "# texanim IR: %zu nodes", ir->nnodes - 1);
    if (p->time_folded) {
        ta_buf_puts(b, ", ntime folded to ");
        ta_buf_num(b, p->folded_ntime);
    }
    ta_buf_puts(b, "\n");
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *n = &ir->nodes[i];
        const uint32_t *args = ta_ir_args(ir, n);
        uint32_t k;
        ta_buf_printf(b, "%%%zu = %s", i, ta_opinfo[n->op].name);
        /* immediates before the arguments (constants, parameters) or after */
        switch (ta_opinfo[n->op].imm) {
        case TA_IMM_CONST:
        case TA_IMM_CONSTV:
            for (k = 0; k < (ta_opinfo[n->op].imm == TA_IMM_CONST ? 1u : 3u); k++) {
                ta_buf_puts(b, " ");
                ta_buf_num(b, n->imm[k]);
            }
            break;
        case TA_IMM_PARAM: ta_buf_printf(b, " #%d", (int)n->i0); break;
        case TA_IMM_ARG: ta_buf_printf(b, " arg%d", (int)n->i0); break;
        case TA_IMM_NONE: case TA_IMM_SEED: case TA_IMM_SEEDW: case TA_IMM_BASIS: case TA_IMM_FN:
            break;
        }
        for (k = 0; k < n->nargs; k++)
            ta_buf_printf(b, " %%%u", (unsigned)args[k]);
        switch (ta_opinfo[n->op].imm) {
        case TA_IMM_SEED: ta_buf_printf(b, " seed=%d", (int)n->i0); break;
        case TA_IMM_SEEDW:
            ta_buf_printf(b, " seed=%d wperiod=%d", (int)n->i0, (int)(n->i1 ? n->i1 : TA_NOISE_PERIOD));
            break;
        case TA_IMM_BASIS:
            ta_buf_printf(b, " basis=%s", ta_spline_basis_name((enum ta_spline_basis)n->i0));
            break;
        case TA_IMM_FN: ta_buf_printf(b, " fn=%d", (int)n->i0); break;
        case TA_IMM_NONE: case TA_IMM_CONST: case TA_IMM_CONSTV: case TA_IMM_PARAM: case TA_IMM_ARG:
            break;
        }
        ta_buf_printf(b, "    ; %s %s\n", n->type == TA_T_V ? "vec" : "float",
                      n->uniform ? "uniform" : "varying");
    }
    ta_buf_printf(b, "out color %%%u\nout value %%%u\n", (unsigned)p->out_color,
                  (unsigned)p->out_value);
    return 0;
}

static const struct ta_emit_part_info ir_parts[] = {
    { "dump", ".ir", "default", 0, "", "the program's IR, one line per node, and its outputs" },
};

const struct ta_emitter ta_emitter_ir = {
    .name = "ir",
    .ext = ".ir",
    .reserved = NULL,
    .modes = 1u << TA_EMIT_EXACT | 1u << TA_EMIT_NATIVE,
    .parts = ir_parts,
    .nparts = TA_ARRAY_SIZE(ir_parts),
    .emit = emit_ir,
};
