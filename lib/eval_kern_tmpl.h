/*
 * eval_kern_tmpl.h: the op kernels and the block loop, written once for
 * double and float. Included by eval_kern.c with REAL, SFX, LIT(x), ECALL,
 * the math names M_FLOOR, M_SQRT, M_POW, M_EXP, M_SIN, M_COS, M_ATAN2 and
 * the noise entry points SNOISE3_B, SNOISE4_B, FRACTAL_B defined.
 *
 * Every loop reads its arguments and writes its result through restrict
 * pointers: the plan (lib/lower.c, ta_prog_plan) gives a node's result
 * slots before it frees the slots of the arguments it reads last, so a
 * result never shares memory with an argument; the kernels that finish in
 * place (noise scaled to [0,1]) read and write only their own result.
 * Arguments may share memory with each other (add(x, x)): they are only
 * read.
 */

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(name, SFX)

/* A spline whose knots are all uniform: the coefficients of every segment
 * once per block (each as lib/spline.c's eval_core computes them), then
 * per point the clamp, the segment and the cubic, with the same
 * operations in the same order as eval_core, so the same bits. */
#if defined(__GNUC__)
__attribute__((noinline)) /* its tables stay out of the block loop's frame */
#endif
static void FN(spline_uniform)(int basis, int nch, size_t m, REAL *const *o,
                               const REAL *restrict val, const double *const *kn, uint32_t nk)
{
    double mt[16], cf[3][4][TA_SPLINE_MAX_KNOTS];
    double nsegd, last;
    size_t nseg, s, i;
    int step, ch, j;
    if (!spline_knots_ok(basis, nk) ||
        ta_spline_basis_matrix((enum ta_spline_basis)basis, mt, &step) < 0) {
        for (ch = 0; ch < nch; ch++)
            for (i = 0; i < m; i++)
                o[ch][i] = (REAL)NAN;
        return;
    }
    nseg = (nk - 4) / (size_t)step + 1;
    for (s = 0; s < nseg; s++) {
        size_t q = s * (size_t)step;
        for (ch = 0; ch < nch; ch++) {
            double k0 = kn[q][ch], k1 = kn[q + 1][ch], k2 = kn[q + 2][ch], k3 = kn[q + 3][ch];
            for (j = 0; j < 4; j++)
                cf[ch][j][s] = ((mt[4 * j + 0] * k0 + mt[4 * j + 1] * k1) + mt[4 * j + 2] * k2) +
                               mt[4 * j + 3] * k3;
        }
    }
    nsegd = (double)nseg;
    last = (double)(nseg - 1);
    for (ch = 0; ch < nch; ch++) {
        REAL *restrict out = o[ch];
        const double *restrict c0 = cf[ch][0], *restrict c1 = cf[ch][1];
        const double *restrict c2 = cf[ch][2], *restrict c3 = cf[ch][3];
        for (i = 0; i < m; i++) {
            double value = (double)val[i];
            double v = value < 0 ? 0 : value, u, fseg, t, r;
            v = v > 1 ? 1 : v;
            u = nsegd * v;
            fseg = floor(u);
            int ok = value == value, sg;
            fseg = fseg > last ? last : fseg;
            t = u - fseg;
            /* a NaN value gives NaN, as ta_spline_eval's error did (segment
             * 0 read meanwhile: no branch, so the loop vectorises) */
            sg = (int)(ok ? fseg : 0);
            r = ((c0[sg] * t + c1[sg]) * t + c2[sg]) * t + c3[sg];
            out[i] = ok ? (REAL)r : (REAL)NAN;
        }
    }
}

/* A spline with varying knots: each point's knots through lib/spline.c. */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static void FN(spline_varying)(const struct ta_ir *ir, const struct ta_node *n, size_t m,
                               REAL *const *o, REAL *const (*a)[3], const double *const *u)
{
    const uint32_t *args = ta_ir_args(ir, n);
    double knots[TA_SPLINE_MAX_KNOTS][3], res[3];
    uint32_t k, nk = n->nargs - 1;
    size_t i;
    int c;
    for (i = 0; i < m; i++) {
        for (k = 0; k < nk; k++) {
            const struct ta_node *kn = &ir->nodes[args[k + 1]];
            for (c = 0; c < 3; c++)
                knots[k][c] = kn->uniform ? u[k + 1][c]
                            : (c < (kn->type == TA_T_V ? 3 : 1) ? (double)a[k + 1][c][i] : 0);
        }
        if (n->op == TA_OP_SPLINE) {
            double kf[TA_SPLINE_MAX_KNOTS];
            for (k = 0; k < nk; k++)
                kf[k] = knots[k][0];
            if (ta_spline_eval((enum ta_spline_basis)n->i0, (double)a[0][0][i], nk, kf, res) < 0)
                res[0] = NAN;
            o[0][i] = (REAL)res[0];
        } else {
            if (ta_spline_eval_color((enum ta_spline_basis)n->i0, (double)a[0][0][i], nk,
                                     (const double (*)[3])knots, res) < 0)
                res[0] = res[1] = res[2] = NAN;
            for (c = 0; c < 3; c++)
                o[c][i] = (REAL)res[c];
        }
    }
}

/* One node over m points. u[k] is argument k's uniform value (3 doubles)
 * for the ops that read it directly, else unused. */
static void FN(kernel)(const struct ta_ir *ir, const struct ta_node *n, size_t m,
                       REAL *const *o, REAL *const (*a)[3], const double *const *u)
{
    const uint32_t *args = ta_ir_args(ir, n);
    REAL *restrict o0 = o[0];
    size_t i;
    int c;
#define LOOP for (i = 0; i < m; i++)
/* p0..p4: argument k's first component */
#define ARGS1 const REAL *restrict p0 = a[0][0]
#define ARGS2 ARGS1; const REAL *restrict p1 = a[1][0]
#define ARGS3 ARGS2; const REAL *restrict p2 = a[2][0]
#define ARGS4 ARGS3; const REAL *restrict p3 = a[3][0]
#define ARGS5 ARGS4; const REAL *restrict p4 = a[4][0]
#define F1(e) do { ARGS1; LOOP o0[i] = (e); } while (0)
#define F2(e) do { ARGS2; LOOP o0[i] = (e); } while (0)
#define F3(e) do { ARGS3; LOOP o0[i] = (e); } while (0)
#define F4(e) do { ARGS4; LOOP o0[i] = (e); } while (0)
#define F5(e) do { ARGS5; LOOP o0[i] = (e); } while (0)
#define X0 p0[i]
#define X1 p1[i]
#define X2 p2[i]
#define X3 p3[i]
#define X4 p4[i]
/* vector ops: q0..q3 are component c of arguments 0..3, s1, s2 the first
 * component of float arguments 1 and 2 */
#define VLOOP(decl, e)                                                                   \
    for (c = 0; c < 3; c++) {                                                            \
        REAL *restrict oc = o[c];                                                        \
        decl;                                                                            \
        LOOP oc[i] = (e);                                                                \
    }
    switch ((enum ta_op)n->op) {
    case TA_OP_ADD: F2(X0 + X1); break;
    case TA_OP_SUB: F2(X0 - X1); break;
    case TA_OP_MUL: F2(X0 * X1); break;
    case TA_OP_DIV: F2(X0 / X1); break;
    case TA_OP_NEG: F1(-X0); break;
    case TA_OP_MIN: F2(X0 < X1 ? X0 : X1); break;
    case TA_OP_MAX: F2(X0 > X1 ? X0 : X1); break;
    case TA_OP_ABS: F1(X0 < 0 ? -X0 : X0); break;
    case TA_OP_FLOOR: F1(M_FLOOR(X0)); break;
    case TA_OP_MOD: F2(X0 - X1 * M_FLOOR(X0 / X1)); break;
    case TA_OP_IMOD: F2(X0 - X1 * M_FLOOR((X0 + LIT(0.5)) / X1)); break;
    case TA_OP_REM:
        F2(X0 < 0 ? X0 + X1 * M_FLOOR((LIT(0.5) - X0) / X1)
                  : X0 - X1 * M_FLOOR((X0 + LIT(0.5)) / X1));
        break;
    case TA_OP_SQRT: F1(M_SQRT(X0)); break;
    case TA_OP_POW: F2(M_POW(X0, X1)); break;
    case TA_OP_EXP: F1(M_EXP(X0)); break;
    case TA_OP_SIN: F1(M_SIN(X0)); break;
    case TA_OP_COS: F1(M_COS(X0)); break;
    case TA_OP_ATAN2: F2(M_ATAN2(X0, X1)); break;
    case TA_OP_CLAMP: {
        ARGS3;
        LOOP {
            REAL t = X0 > X1 ? X0 : X1;
            o0[i] = t < X2 ? t : X2;
        }
        break;
    }
    case TA_OP_MIX: F3(X0 * (1 - X2) + X1 * X2); break;
    case TA_OP_STEP: F2(X1 < X0 ? 0 : 1); break;
    case TA_OP_SMOOTHSTEP: {
        ARGS3;
        LOOP {
            REAL lo = X0, hi = X1, x = X2, v = (x - lo) / (hi - lo);
            o0[i] = x < lo ? 0 : (x >= hi ? 1 : v * v * (3 - 2 * v));
        }
        break;
    }
    case TA_OP_SELLT: F4(X0 < X1 ? X2 : X3); break;
    case TA_OP_SEL3: F5(X0 < X1 ? X2 : X0 == X1 ? X3 : X4); break;
    case TA_OP_WMUL: F2(X0 * X1); break;
    case TA_OP_CALL: LOOP o0[i] = (REAL)NAN; break;
    case TA_OP_VEC: VLOOP(const REAL *restrict q0 = a[c][0], q0[i]); break;
    case TA_OP_VX: F1(X0); break;
    case TA_OP_VY: { const REAL *restrict q = a[0][1]; LOOP o0[i] = q[i]; break; }
    case TA_OP_VZ: { const REAL *restrict q = a[0][2]; LOOP o0[i] = q[i]; break; }
    case TA_OP_VADD:
        VLOOP(const REAL *restrict q0 = a[0][c]; const REAL *restrict q1 = a[1][c],
              q0[i] + q1[i]);
        break;
    case TA_OP_VSUB:
        VLOOP(const REAL *restrict q0 = a[0][c]; const REAL *restrict q1 = a[1][c],
              q0[i] - q1[i]);
        break;
    case TA_OP_VMUL:
        VLOOP(const REAL *restrict q0 = a[0][c]; const REAL *restrict q1 = a[1][c],
              q0[i] * q1[i]);
        break;
    case TA_OP_VSCALE:
        VLOOP(const REAL *restrict q0 = a[0][c]; const REAL *restrict s1 = a[1][0],
              q0[i] * s1[i]);
        break;
    case TA_OP_VMIX:
        VLOOP(const REAL *restrict q0 = a[0][c]; const REAL *restrict q1 = a[1][c];
              const REAL *restrict s2 = a[2][0],
              q0[i] * (1 - s2[i]) + q1[i] * s2[i]);
        break;
    case TA_OP_VCLAMP:
        for (c = 0; c < 3; c++) {
            REAL *restrict oc = o[c];
            const REAL *restrict q0 = a[0][c], *restrict s1 = a[1][0], *restrict s2 = a[2][0];
            LOOP {
                REAL t = q0[i] > s1[i] ? q0[i] : s1[i];
                oc[i] = t < s2[i] ? t : s2[i];
            }
        }
        break;
    case TA_OP_VSELLT:
        VLOOP(const REAL *restrict s0 = a[0][0]; const REAL *restrict s1 = a[1][0];
              const REAL *restrict q2 = a[2][c]; const REAL *restrict q3 = a[3][c],
              s0[i] < s1[i] ? q2[i] : q3[i]);
        break;
    case TA_OP_DOT: {
        const REAL *restrict x0 = a[0][0], *restrict y0 = a[0][1], *restrict z0 = a[0][2];
        const REAL *restrict x1 = a[1][0], *restrict y1 = a[1][1], *restrict z1 = a[1][2];
        LOOP o0[i] = x0[i] * x1[i] + y0[i] * y1[i] + z0[i] * z1[i];
        break;
    }
    case TA_OP_LENGTH: {
        const REAL *restrict x0 = a[0][0], *restrict y0 = a[0][1], *restrict z0 = a[0][2];
        LOOP o0[i] = M_SQRT(x0[i] * x0[i] + y0[i] * y0[i] + z0[i] * z0[i]);
        break;
    }
    case TA_OP_NOISE3:
        SNOISE3_B(m, a[0][0], a[0][1], a[0][2], n->i0, o0);
        LOOP o0[i] = LIT(0.5) + LIT(0.5) * o0[i];
        break;
    case TA_OP_SNOISE3: SNOISE3_B(m, a[0][0], a[0][1], a[0][2], n->i0, o0); break;
    case TA_OP_NOISE4:
        SNOISE4_B(m, a[0][0], a[0][1], a[0][2], a[1][0], n->i0, n->i1, o0);
        LOOP o0[i] = LIT(0.5) + LIT(0.5) * o0[i];
        break;
    case TA_OP_VNOISE3:
        for (c = 0; c < 3; c++) {
            REAL *restrict oc = o[c];
            SNOISE3_B(m, a[0][0], a[0][1], a[0][2],
                      ta_seed_reduce(n->i0) + (c == 0 ? 0 : c == 1 ? 101 : 203), oc);
            LOOP oc[i] = LIT(0.5) + LIT(0.5) * oc[i];
        }
        break;
    case TA_OP_FBM:
    case TA_OP_TURB:
        FRACTAL_B(m, a[0][0], a[0][1], a[0][2], NULL, 0, (REAL)u[1][0], (REAL)u[2][0],
                  (REAL)u[3][0], n->i0, n->op == TA_OP_TURB, o0);
        break;
    case TA_OP_FBM4:
    case TA_OP_TURB4:
        FRACTAL_B(m, a[0][0], a[0][1], a[0][2], a[1][0], n->i1, (REAL)u[2][0], (REAL)u[3][0],
                  (REAL)u[4][0], n->i0, n->op == TA_OP_TURB4, o0);
        break;
    case TA_OP_SPLINE:
    case TA_OP_SPLINEV: {
        /* Knots are uniform in every effect; varying knots are read per point. */
        uint32_t k;
        int uni = 1;
        for (k = 1; k < n->nargs; k++)
            uni &= ir->nodes[args[k]].uniform;
        if (uni)
            FN(spline_uniform)(n->i0, n->op == TA_OP_SPLINE ? 1 : 3, m, o, a[0][0], u + 1,
                               n->nargs - 1);
        else
            FN(spline_varying)(ir, n, m, o, a, u);
        break;
    }
    case TA_OP_CONST: case TA_OP_CONSTV: case TA_OP_P: case TA_OP_NTIME: case TA_OP_PARAM:
    case TA_OP_ARG:
        /* leaves: their values are set up by the caller */
        break;
    case TA_OP_COUNT:
        break;
    }
#undef LOOP
#undef ARGS1
#undef ARGS2
#undef ARGS3
#undef ARGS4
#undef ARGS5
#undef F1
#undef F2
#undef F3
#undef F4
#undef F5
#undef X0
#undef X1
#undef X2
#undef X3
#undef X4
#undef VLOOP
}

/* The block loop: every varying node of the plan over each block, then
 * the outputs. Outputs are copied after the block (memmove), so they may
 * be the caller's point arrays (evaluation in place). */
void EV_PATH(CAT(ta_erun, CAT(SFX, _)))(const ECALL *c)
{
    const struct ta_prog *p = c->p;
    const struct ta_ir *ir = &p->ir;
    const struct ta_eplan *ep = p->plan.ev;
    const REAL *cb = (const REAL *)(sizeof(REAL) == sizeof(double) ? (const void *)ep->cbd
                                                                   : (const void *)ep->cbf);
    size_t st = c->stride, base, k, i;
    for (base = 0; base < c->n; base += TA_BLOCK) {
        size_t m = c->n - base < TA_BLOCK ? c->n - base : TA_BLOCK;
        const REAL *P[3];
        P[0] = c->x + base;
        P[1] = c->y + base;
        P[2] = c->z + base;
#define RESOLVE_SOME(s)                                                                    \
    (TA_ESRC_KIND(s) == TA_ESRC_WORK ? c->work + (size_t)TA_ESRC_IDX(s) * st               \
     : TA_ESRC_KIND(s) == TA_ESRC_P  ? (REAL *)P[TA_ESRC_IDX(s)]                           \
                                     : (REAL *)cb + (size_t)TA_ESRC_IDX(s) * TA_BLOCK)
#define RESOLVE(s) ((s) == TA_ESRC_NONE ? (REAL *)NULL : RESOLVE_SOME(s))
        for (k = 0; k < ep->nins; k++) {
            const struct ta_eins *in = &ep->ins[k];
            const struct ta_node *nd = &ir->nodes[in->node];
            const uint32_t *src = ep->src + in->src;
            REAL *o[3], *av[TA_SPLINE_MAX_KNOTS + 1][3];
            const double *u[TA_SPLINE_MAX_KNOTS + 1];
            uint32_t j;
            int q, nc = nd->type == TA_T_V ? 3 : 1;
            for (q = 0; q < 3; q++)
                o[q] = q < nc ? c->work + ((size_t)in->out + q) * st : NULL;
            for (j = 0; j < nd->nargs; j++)
                for (q = 0; q < 3; q++)
                    av[j][q] = RESOLVE(src[3 * j + q]);
            if (in->uni) {
                for (j = 0; j < nd->nargs; j++) {
                    uint32_t an = ta_ir_args(ir, nd)[j];
                    u[j] = ir->nodes[an].uniform ? ta_eplan_uget(ep, c->tval, an) : NULL;
                }
            }
            FN(kernel)(ir, nd, m, o, (REAL *const (*)[3])av, u);
        }
        for (k = 0; k < 4; k++) {
            REAL *dst = c->out[k];
            uint32_t s = ep->out_src[k];
            if (!dst)
                continue;
            dst += base;
            if (s == TA_ESRC_NONE) {
                REAL v = c->oval[k];
                for (i = 0; i < m; i++)
                    dst[i] = v;
            } else if (m < 16) {
                /* (a call costs more than the copy; forward, so dst == src
                 * is fine) */
                const REAL *sp = RESOLVE_SOME(s);
                for (i = 0; i < m; i++)
                    dst[i] = sp[i];
            } else {
                memmove(dst, RESOLVE_SOME(s), m * sizeof(REAL));
            }
        }
#undef RESOLVE
#undef RESOLVE_SOME
    }
}

#if defined(TA_EVAL_PORTABLE)
void FN(ta_ekernel)(const struct ta_ir *ir, const struct ta_node *n, size_t m, REAL *const *o,
                    REAL *const (*a)[3], const double *const *u)
{
    FN(kernel)(ir, n, m, o, a, u);
}
#endif

#undef FN
#undef CAT
#undef CAT2
