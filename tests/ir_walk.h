/*
 * ir_walk.h: a program evaluated at one point by walking its IR node by
 * node with the scalar node evaluator (ta_ir_eval_node), a path apart from
 * the block kernels, for tests that compare the two. Include after
 * test_common.h, ir.h and prog_int.h.
 */
#ifndef TA_TEST_IR_WALK_H
#define TA_TEST_IR_WALK_H

#include <stdlib.h>
#include <string.h>

/* The colour at (x, y, z) and time t into rgb, and the value into *value
 * when value is not NULL. */
static void ir_walk(const struct ta_prog *p, double x, double y, double z, double t,
                    double rgb[3], double *value)
{
    const struct ta_ir *ir = &p->ir;
    double (*val)[3] = calloc(ir->nnodes, sizeof(*val));
    double argv[TA_SPLINE_MAX_KNOTS + 1][3];
    size_t i;
    assert_non_null(val);
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *n = &ir->nodes[i];
        uint32_t k;
        if (n->op == TA_OP_P) {
            val[i][0] = x;
            val[i][1] = y;
            val[i][2] = z;
            continue;
        }
        for (k = 0; k < n->nargs; k++)
            memcpy(argv[k], val[ta_ir_args(ir, n)[k]], sizeof(argv[k]));
        assert_int_equal(ta_ir_eval_node(ir, n, (const double (*)[3])argv, t, NULL, val[i]), 0);
    }
    memcpy(rgb, val[p->out_color], 3 * sizeof(double));
    if (value)
        *value = val[p->out_value][0];
    free(val);
}

#endif /* TA_TEST_IR_WALK_H */
