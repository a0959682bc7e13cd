/*
 * ops_cases.h: the per-op GPU cases, shared by the llvmpipe test
 * (test_glsl_ops.c, through glrun.h) and the browser test (webgl_ops.c,
 * through headless Chromium's WebGL2 on SwiftShader). Include after
 * test_common.h and test_prog.h.
 *
 * One program per op and variant (tests/test_prog.h: the op over the
 * point's coordinates, two exposed parameters and a uniform chain on
 * ntime), its GLSL snippet behind a small main() that evaluates it at the
 * points x, y in [-4, 4] (steps of 1/16, exact in float), z = 0.3125, at
 * ntime = 0.375, on an OPS_S x OPS_S float framebuffer. The check against
 * the C float evaluator of the same expanded program (ta_xevalf with the
 * GLSL backend's expansion):
 *
 *   exp, pow, sin, cos, atan2 and division: the op's own value within 4
 *   ulp of the C float value (the GLSL backend expands all but division
 *   into arithmetic: lib/expand.c's helpers; llvmpipe's own pow is 9 ulp
 *   off on this grid, SwiftShader's 10);
 *   every other op: every output channel within 1e-6 absolute.
 * A NaN or infinity where the C value is finite is a failure.
 */
#ifndef TA_TESTS_OPS_CASES_H
#define TA_TESTS_OPS_CASES_H

#include <math.h>

#include "glsl.h"
#include "texanim/texanim.h"

#define OPS_S 128

/* One case: its program, the fragment shader, its uniforms (ntime and
 * the two exposed parameters, by their emitted names). */
struct ops_case {
    int op, variant;
    struct ta_prog *prog;
    char *frag;
    int nuniform;
    const char *uname[3];
    float uvalue[3];
    char ident[2][64];
};

/* What one case measured. */
struct ops_result {
    double abs; /* largest absolute difference, any channel (non-transcendental ops) */
    double ulp; /* largest difference in ulp of the value (transcendental ops) */
    int fail;
};

static inline int ops_transcendental(int op)
{
    return op == TA_OP_EXP || op == TA_OP_POW || op == TA_OP_SIN || op == TA_OP_COS ||
           op == TA_OP_ATAN2 || op == TA_OP_DIV;
}

/* The difference in ulp of want; infinite when got is not finite and want is. */
static inline double ops_ulps(float got, float want)
{
    double u = want == 0 ? ldexp(1, -149) : ldexp(1, ilogb(want) - 23);
    if (!isfinite(got) && isfinite(want))
        return INFINITY;
    return fabs((double)got - (double)want) / u;
}

/* The absolute difference; infinite when got is not finite and want is. */
static inline double ops_absdiff(float got, float want)
{
    if (!isfinite(got) && isfinite(want))
        return INFINITY;
    return fabs((double)got - (double)want);
}

/* The number of variants of op; 0 for the ops that only expanded
 * programs hold. */
static inline int ops_variants(int op)
{
    if (op == TA_OP_CALL)
        return 0;
    return op == TA_OP_SPLINE || op == TA_OP_SPLINEV ? TA_SPLINE_BASIS_COUNT : 2;
}

/* Builds the case of op and variant: the program, its snippet inside a
 * GLSL ES 3.00 fragment shader writing vec4(color, value). */
static inline void ops_case_build(struct ops_case *c, int op, int variant)
{
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    size_t n;
    int k;
    memset(c, 0, sizeof(*c));
    c->op = op;
    c->variant = variant;
    c->prog = ir_op_prog(op, variant);
    ta_emit_params_default(&ep);
    ep.backend = "glsl";
    ep.part = "snippet";
    if (ta_emit(c->prog, &ep, &t, &err) != 0)
        fail_msg("%s: emit: %s", ta_opinfo[op].name, err.msg);
    n = strlen(t.data) + 512;
    c->frag = malloc(n);
    assert_non_null(c->frag);
    snprintf(c->frag, n,
             "#version 300 es\nprecision highp float;\nuniform highp float ntime;\n"
             "out vec4 t_out;\n%s"
             "void main() {\n"
             "    highp vec3 q = vec3(-4.0 + gl_FragCoord.x * 0.0625, -4.0 + "
             "gl_FragCoord.y * 0.0625, 0.3125);\n"
             "    t_out = vec4(ta_color(q, ntime), ta_value(q, ntime));\n}\n",
             t.data);
    ta_text_free(&t);
    c->nuniform = 3;
    c->uname[0] = "ntime";
    c->uvalue[0] = 0.375f;
    for (k = 0; k < 2; k++) {
        assert_int_equal(ta_emit_param_ident(c->prog, &ep, (size_t)k, c->ident[k],
                                             sizeof(c->ident[k])),
                         0);
        c->uname[1 + k] = c->ident[k];
        c->uvalue[1 + k] = (float)c->prog->params[k].def;
    }
}

static inline void ops_case_free(struct ops_case *c)
{
    ta_prog *q = c->prog;
    ta_prog_destroy(&q);
    free(c->frag);
    c->frag = NULL;
    c->prog = NULL;
}

/* Compares gpu (4 * OPS_S * OPS_S floats, top row first, as gl_render
 * returns them) with the C float evaluator; prints a failing case. */
static inline struct ops_result ops_case_check(const struct ops_case *c, const float *gpu)
{
    static float px[OPS_S * OPS_S], py[OPS_S * OPS_S], pz[OPS_S * OPS_S];
    static float r[OPS_S * OPS_S], g[OPS_S * OPS_S], b[OPS_S * OPS_S], v[OPS_S * OPS_S];
    struct ops_result res = { 0, 0, 0 };
    struct ta_expand_params xp;
    struct ta_xprog x;
    struct ta_error err;
    int i, j, k, op = c->op;
    for (j = 0; j < OPS_S; j++)
        for (i = 0; i < OPS_S; i++) {
            px[j * OPS_S + i] = -4.0f + ((float)i + 0.5f) / 16.0f;
            py[j * OPS_S + i] = -4.0f + ((float)(OPS_S - 1 - j) + 0.5f) / 16.0f;
            pz[j * OPS_S + i] = 0.3125f;
        }
    ta_glsl_expand_params(&xp);
    assert_int_equal(ta_expand(&x, c->prog, &xp, &err), 0);
    assert_int_equal(ta_xevalf(&x, 0.375f, (size_t)OPS_S * OPS_S, px, py, pz, r, g, b, v), 0);
    ta_xprog_free(&x);
    for (k = 0; k < OPS_S * OPS_S; k++) {
        const float want[4] = { r[k], g[k], b[k], v[k] };
        int ch;
        if (ops_transcendental(op)) {
            double d = ops_ulps(gpu[4 * k + 3], want[3]);
            if (!(d <= res.ulp) && want[3] == want[3])
                res.ulp = d;
            continue;
        }
        for (ch = 0; ch < 4; ch++) {
            double d = ops_absdiff(gpu[4 * k + ch], want[ch]);
            if (!(d <= res.abs) && want[ch] == want[ch])
                res.abs = d;
        }
    }
    res.fail = ops_transcendental(op) ? !(res.ulp <= 4) : !(res.abs <= 1e-6);
    if (res.fail)
        print_error("%-10s variant %d: %s %.3g\n", ta_opinfo[op].name, c->variant,
                    ops_transcendental(op) ? "ulp" : "abs",
                    ops_transcendental(op) ? res.ulp : res.abs);
    return res;
}

/* The totals over every case. */
struct ops_totals {
    double abs, ulp, pow_ulp;
    int nprog, nfail;
};

static inline void ops_totals_add(struct ops_totals *t, int op, struct ops_result r)
{
    t->abs = r.abs > t->abs ? r.abs : t->abs;
    if (op == TA_OP_POW)
        t->pow_ulp = r.ulp > t->pow_ulp ? r.ulp : t->pow_ulp;
    else
        t->ulp = r.ulp > t->ulp ? r.ulp : t->ulp;
    t->nprog++;
    t->nfail += r.fail;
}

static inline void ops_totals_print(const struct ops_totals *t, const char *where)
{
    print_message("%s, %d programs: largest difference %.3g absolute (arithmetic, floor, mod, "
                  "selects, noise, fractal sums, splines), %.2f ulp (exp, sin, cos, atan2, "
                  "division), %.2f ulp (pow)\n",
                  where, t->nprog, t->abs, t->ulp, t->pow_ulp);
}

#endif /* TA_TESTS_OPS_CASES_H */
