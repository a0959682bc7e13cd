/*
 * test_glsl_ops.c: every op of lib/ops.h through the GLSL backend on the
 * GPU (Mesa's llvmpipe, tests/gl/glrun.h), against the C float evaluator
 * of the same expanded program (ta_xevalf with the GLSL backend's
 * expansion). One program per op and variant (tests/test_prog.h: the op
 * over the point's coordinates, two exposed parameters and a uniform chain
 * on ntime), its snippet rendered at 128 x 128 points of the grid
 * x, y in [-4, 4] (steps of 1/16, exact in float), z = 0.3125, ntime =
 * 0.375:
 *
 *   exp, sin, cos, atan2 and division: the op's own value within 4 ulp of
 *   the C float value (the GLSL ES bounds are looser; llvmpipe's atan and
 *   exp are not within them, so these four come from the expansion); pow within
 *   POW_ULP: llvmpipe computes it as exp2(y log2 x) and measures 9 ulp on
 *   this grid (|x| <= 4, |y| <= 4), short of the 4 ulp target;
 *   every other op: every output channel within 1e-6 absolute.
 *
 * The largest differences are printed. Skipped (77) without an EGL/OpenGL
 * ES 3 driver unless TA_REQUIRE names gl.
 */
#include <math.h>

#include "../test_common.h"
#include "../test_prog.h"

#include "glrun.h"
#include "gl_test.h"
#include "glsl.h"
#include "texanim/texanim.h"

#define S 128
#define POW_ULP 16

static int transcendental(int op)
{
    return op == TA_OP_EXP || op == TA_OP_POW || op == TA_OP_SIN || op == TA_OP_COS ||
           op == TA_OP_ATAN2 || op == TA_OP_DIV;
}

static double ulps(float got, float want)
{
    double u = want == 0 ? ldexp(1, -149) : ldexp(1, ilogb(want) - 23);
    return fabs((double)got - (double)want) / u;
}

static void test_ops(void **state)
{
    struct gl_ctx *gc = *state;
    static float px[S * S], py[S * S], pz[S * S], r[S * S], g[S * S], b[S * S], v[S * S];
    static float gpu[4 * S * S];
    double worst_abs = 0, worst_ulp = 0, worst_pow = 0;
    int op, nfail = 0, nprog = 0, i, j, k;
    for (j = 0; j < S; j++)
        for (i = 0; i < S; i++) {
            px[j * S + i] = -4.0f + ((float)i + 0.5f) / 16.0f;
            py[j * S + i] = -4.0f + ((float)(S - 1 - j) + 0.5f) / 16.0f;
            pz[j * S + i] = 0.3125f;
        }
    for (op = TA_OP_ADD; op < TA_OP_COUNT; op++) {
        int nvar = op == TA_OP_SPLINE || op == TA_OP_SPLINEV ? TA_SPLINE_BASIS_COUNT : 2, var;
        if (op == TA_OP_CALL) /* only in expanded programs */
            continue;
        for (var = 0; var < nvar; var++) {
            struct ta_prog *p = ir_op_prog(op, var);
            ta_prog *q = p;
            struct ta_expand_params xp;
            struct ta_xprog x;
            struct ta_emit_params ep;
            struct ta_text t;
            struct ta_error err;
            struct gl_uniform u[3];
            char e[4096], idb[2][64], *src;
            double op_abs = 0, op_ulp = 0;
            size_t n;
            ta_emit_params_default(&ep);
            ep.backend = "glsl";
            ep.part = "snippet";
            if (ta_emit(p, &ep, &t, &err) != 0)
                fail_msg("%s: emit: %s", ta_opinfo[op].name, err.msg);
            n = strlen(t.data) + 512;
            src = malloc(n);
            assert_non_null(src);
            snprintf(src, n,
                     "#version 300 es\nprecision highp float;\nuniform highp float ntime;\n"
                     "out vec4 t_out;\n%s"
                     "void main() {\n"
                     "    highp vec3 q = vec3(-4.0 + gl_FragCoord.x * 0.0625, -4.0 + "
                     "gl_FragCoord.y * 0.0625, 0.3125);\n"
                     "    t_out = vec4(ta_color(q, ntime), ta_value(q, ntime));\n}\n",
                     t.data);
            ta_text_free(&t);
            u[0].name = "ntime";
            u[0].value = 0.375f;
            for (k = 0; k < 2; k++) {
                assert_int_equal(ta_emit_param_ident(p, &ep, (size_t)k, idb[k], sizeof(idb[k])), 0);
                u[1 + k].name = idb[k];
                u[1 + k].value = (float)p->params[k].def;
            }
            if (gl_render(gc, src, S, S, u, 3, gpu, e, sizeof(e)) != 0)
                fail_msg("%s (variant %d): %s", ta_opinfo[op].name, var, e);
            free(src);
            ta_glsl_expand_params(&xp);
            assert_int_equal(ta_expand(&x, p, &xp, &err), 0);
            assert_int_equal(ta_xevalf(&x, 0.375f, (size_t)S * S, px, py, pz, r, g, b, v), 0);
            ta_xprog_free(&x);
            for (k = 0; k < S * S; k++) {
                const float want[4] = { r[k], g[k], b[k], v[k] };
                int c;
                if (transcendental(op)) {
                    double d = ulps(gpu[4 * k + 3], want[3]);
                    if (!(d <= op_ulp) && want[3] == want[3])
                        op_ulp = d;
                    continue;
                }
                for (c = 0; c < 4; c++) {
                    double d = fabs((double)gpu[4 * k + c] - (double)want[c]);
                    if (!(d <= op_abs) && want[c] == want[c])
                        op_abs = d;
                }
            }
            if (transcendental(op) ? op_ulp > (op == TA_OP_POW ? POW_ULP : 4) : op_abs > 1e-6) {
                print_error("%-10s variant %d: %s %.3g\n", ta_opinfo[op].name, var,
                            transcendental(op) ? "ulp" : "abs", transcendental(op) ? op_ulp : op_abs);
                nfail++;
            }
            worst_abs = op_abs > worst_abs ? op_abs : worst_abs;
            if (op == TA_OP_POW)
                worst_pow = op_ulp > worst_pow ? op_ulp : worst_pow;
            else
                worst_ulp = op_ulp > worst_ulp ? op_ulp : worst_ulp;
            nprog++;
            ta_prog_destroy(&q);
        }
    }
    print_message("%d programs: largest difference %.3g absolute (arithmetic, floor, mod, "
                  "selects, noise, fractal sums, splines), %.2f ulp (exp, sin, cos, atan2, "
                  "division), %.2f ulp (pow)\n",
                  nprog, worst_abs, worst_ulp, worst_pow);
    assert_int_equal(nfail, 0);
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
