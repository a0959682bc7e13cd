/*
 * test_glsl_ops.c: every op of lib/ops.h through the GLSL backend on the
 * GPU (Mesa's llvmpipe, tests/gl/glrun.h), against the C float evaluator
 * of the same expanded program (ta_xevalf with the GLSL backend's
 * expansion). One program per op and variant (tests/test_prog.h: the op
 * over the point's coordinates, two exposed parameters and a uniform chain
 * on ntime), its snippet rendered at 128 x 128 points of the grid
 * x, y in [-4, 4] (steps of 1/16, exact in float), z = 0.3125, ntime =
 * 0.375, checked as tests/gl/ops_cases.h says (4 ulp for the
 * transcendental ops, 1e-6 absolute for the rest).
 *
 * The largest differences are printed. Skipped (77) without an EGL/OpenGL
 * ES 3 driver unless TA_REQUIRE names gl.
 */
#include "../test_common.h"
#include "../test_prog.h"

#include "glrun.h"
#include "gl_test.h"
#include "ops_cases.h"

static void test_ops(void **state)
{
    struct gl_ctx *gc = *state;
    static float gpu[4 * OPS_S * OPS_S];
    struct ops_totals tot = { 0 };
    int op, var;
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++)
        for (var = 0; var < ops_variants(op); var++) {
            struct ops_case c;
            struct gl_uniform u[3];
            char e[4096];
            int k;
            ops_case_build(&c, op, var);
            for (k = 0; k < c.nuniform; k++) {
                u[k].name = c.uname[k];
                u[k].value = c.uvalue[k];
            }
            if (gl_render(gc, c.frag, OPS_S, OPS_S, u, c.nuniform, gpu, e, sizeof(e)) != 0)
                fail_msg("%s (variant %d): %s", ta_opinfo[op].name, var, e);
            ops_totals_add(&tot, op, ops_case_check(&c, gpu));
            ops_case_free(&c);
        }
    ops_totals_print(&tot, gl_renderer(gc));
    assert_int_equal(tot.nfail, 0);
}

int main(void)
{
    int code, failed;
    struct gl_ctx *c = gl_test_open(&code);
    if (!c)
        return code;
    {
        const struct CMUnitTest tests[] = {
            cmocka_unit_test_prestate(test_ops, c),
        };
        failed = cmocka_run_group_tests_name("glsl ops", tests, NULL, NULL);
    }
    gl_close(c);
    return failed ? 1 : 0;
}
