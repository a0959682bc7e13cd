/*
 * test_prog.h: programs built directly on the IR, for the tests that check
 * one op at a time (include after test_common.h; needs lib/ on the path).
 */
#ifndef TA_TEST_PROG_H
#define TA_TEST_PROG_H

#include <stdio.h>
#include <ctype.h>
#include <stdlib.h>

#include "ir.h"
#include "prog_int.h"
#include "texanim/spline.h"

static inline struct ta_prog *prog_new(void)
{
    struct ta_prog *p = calloc(1, sizeof(*p));
    assert_non_null(p);
    assert_int_equal(ta_ir_init(&p->ir), 0);
    ta_scene_settings_default(&p->settings);
    return p;
}

static inline void prog_finish(struct ta_prog *p, uint32_t color, uint32_t value)
{
    assert_int_equal(p->ir.failed, 0);
    assert_true(color != 0 && value != 0);
    p->out_color = color;
    p->out_value = value;
    assert_int_equal(ta_prog_plan(p), 0);
}

static inline size_t spline_knots(enum ta_spline_basis b)
{
    return b == TA_SPLINE_HERMITE ? 8 : 7;
}

/* One program per op (as tests/test_ir.c builds them): variant 0 and 1 for
 * most ops (fractal lacunarity a parameter, 4-D period 289 instead of 5),
 * the spline basis for splines (knots constant for variant 1); with two
 * parameters and a uniform chain on ntime. */
static inline struct ta_prog *ir_op_prog(int op, int variant)
{
    struct ta_prog *p = prog_new();
    struct ta_ir *ir = &p->ir;
    const struct ta_opinfo *oi = &ta_opinfo[op];
    uint32_t P = ta_ir_op(ir, TA_OP_P, NULL, 0, 0, 0);
    uint32_t X = ta_ir_op1(ir, TA_OP_VX, P), Y = ta_ir_op1(ir, TA_OP_VY, P);
    uint32_t Z = ta_ir_op1(ir, TA_OP_VZ, P);
    uint32_t T = ta_ir_op(ir, TA_OP_NTIME, NULL, 0, 0, 0);
    uint32_t A = ta_ir_op(ir, TA_OP_PARAM, NULL, 0, 0, 0);
    uint32_t B = ta_ir_op(ir, TA_OP_PARAM, NULL, 0, 1, 0);
    uint32_t U = ta_ir_op2(ir, TA_OP_ADD, ta_ir_op1(ir, TA_OP_SIN, T), A); /* uniform */
    uint32_t fargs[5] = { X, Y, Z, ta_ir_op2(ir, TA_OP_ADD, X, Y), U };
    uint32_t args[TA_SPLINE_MAX_KNOTS + 1], res, color, value;
    int nargs = oi->nargs, k;
    int32_t i0 = 3, i1 = 0;
    p->nparams = 2;
    snprintf(p->params[0].name, sizeof(p->params[0].name), "fbm_scale");
    p->params[0].def = 0.25;
    snprintf(p->params[1].name, sizeof(p->params[1].name), "weird");
    p->params[1].def = -2;
    if (op == TA_OP_SPLINE || op == TA_OP_SPLINEV) {
        i0 = variant;
        nargs = 1 + (int)spline_knots((enum ta_spline_basis)variant);
    }
    for (k = 0; k < nargs; k++) {
        char want = (char)toupper((unsigned char)(oi->nargs >= 0 ? oi->args[k] : oi->args[k ? 1 : 0]));
        if (want == 'V')
            args[k] = k == 0 ? P : ta_ir_op3(ir, TA_OP_VEC, fargs[(k + 1) % 4], fargs[k % 4], T);
        else
            args[k] = fargs[k % 5];
    }
    if (op == TA_OP_FBM || op == TA_OP_TURB) {
        args[1] = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 2.5), T);
        args[2] = variant ? B : ta_ir_const(ir, 2);
        args[3] = ta_ir_const(ir, 0.5);
    }
    if (op == TA_OP_FBM4 || op == TA_OP_TURB4) {
        args[2] = ta_ir_op2(ir, TA_OP_ADD, ta_ir_const(ir, 2.5), T);
        args[3] = ta_ir_const(ir, 2);
        args[4] = ta_ir_const(ir, 0.5);
    }
    if (op == TA_OP_NOISE4 || op == TA_OP_FBM4 || op == TA_OP_TURB4)
        i1 = variant ? 0 : 5;
    if (op == TA_OP_SPLINE || op == TA_OP_SPLINEV) {
        args[0] = ta_ir_op1(ir, TA_OP_NOISE3, P);
        if (variant == 1) /* constant knots */
            for (k = 1; k < nargs; k++)
                args[k] = op == TA_OP_SPLINE ? ta_ir_const(ir, k * 0.25 - 1)
                                             : ta_ir_constv(ir, k * 0.1, 1 - k * 0.1, -0.5);
    }
    if (op == TA_OP_SQRT || op == TA_OP_POW)
        args[0] = ta_ir_op1(ir, TA_OP_ABS, args[0]);
    if (op == TA_OP_IMOD || op == TA_OP_REM) {
        /* integer remainders: an integer of either sign by 17 */
        args[0] = ta_ir_op1(ir, TA_OP_FLOOR, ta_ir_op2(ir, TA_OP_MUL, args[0], ta_ir_const(ir, 37)));
        args[1] = ta_ir_const(ir, 17);
    }
    res = ta_ir_op(ir, (enum ta_op)op, args, (uint32_t)nargs, i0, i1);
    assert_int_not_equal(res, 0);
    if (oi->result == TA_T_V) {
        color = res;
        value = ta_ir_op1(ir, TA_OP_VX, res);
    } else {
        color = ta_ir_op3(ir, TA_OP_VEC, res, X, ta_ir_op2(ir, TA_OP_MUL, U, res));
        value = res;
    }
    prog_finish(p, color, value);
    return p;
}

#endif /* TA_TEST_PROG_H */
