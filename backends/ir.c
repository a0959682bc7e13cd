/*
 * ir.c: the IR text dump, one line per node:
 *     %N = op %a %b ... [seed=..] [basis=..]    ; type class
 * followed by the outputs. Constants print so they read back exactly.
 */
#include "emitter.h"
#include "internal.h"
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
        if (n->op == TA_OP_CONST) {
            ta_buf_puts(b, " ");
            ta_buf_num(b, n->imm[0]);
        } else if (n->op == TA_OP_CONSTV) {
            for (k = 0; k < 3; k++) {
                ta_buf_puts(b, " ");
                ta_buf_num(b, n->imm[k]);
            }
        } else if (n->op == TA_OP_PARAM) {
            ta_buf_printf(b, " #%d", (int)n->i0);
        }
        for (k = 0; k < n->nargs; k++)
            ta_buf_printf(b, " %%%u", (unsigned)args[k]);
        switch (n->op) {
        case TA_OP_NOISE3: case TA_OP_SNOISE3: case TA_OP_VNOISE3:
        case TA_OP_FBM: case TA_OP_TURB:
            ta_buf_printf(b, " seed=%d", (int)n->i0);
            break;
        case TA_OP_NOISE4: case TA_OP_FBM4: case TA_OP_TURB4:
            ta_buf_printf(b, " seed=%d wperiod=%d", (int)n->i0, (int)(n->i1 ? n->i1 : 289));
            break;
        case TA_OP_SPLINE: case TA_OP_SPLINEV:
            ta_buf_printf(b, " basis=%s", ta_spline_basis_name((enum ta_spline_basis)n->i0));
            break;
        default:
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
