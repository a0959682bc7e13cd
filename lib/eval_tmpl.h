/*
 * eval_tmpl.h: a ta_eval call's set-up (the time-dependent uniforms, their
 * broadcast blocks, the work buffer) before the chosen path's block loop
 * (lib/eval_kern.c), and the evaluation of expanded programs; written once
 * for double and float. Included by eval.c with REAL and SFX defined.
 */

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(name, SFX)

/* Stack room per call: programs whose work buffer and time-dependent
 * uniforms fit need no allocation (a call on few points uses a narrower
 * block stride, so even large programs fit for small n). */
#define EV_STACK_WORK (16384 / sizeof(REAL))
#define EV_STACK_TIME 64

static int FN(eval)(const struct ta_prog *p, enum ta_simd path, double ntime, size_t n,
                    const REAL *x, const REAL *y, const REAL *z, REAL *r, REAL *g, REAL *b,
                    REAL *value)
{
    const struct ta_ir *ir = &p->ir;
    const struct ta_eplan *ep = p->plan.ev;
    REAL wstack[EV_STACK_WORK];
    double tstack[3 * EV_STACK_TIME], *tval = tstack;
    void *heap = NULL;
    struct CAT(ta_ecall, SFX) c;
    size_t st, nw, k, i;
    if (!n)
        return 0;
    if (!ep)
        return TA_ERR_STATE;
    /* the block stride: TA_BLOCK, or n rounded up to a multiple of 16 */
    st = n >= TA_BLOCK ? TA_BLOCK : (n + 15) & ~(size_t)15;
    nw = ep->nwork * st;
    c.work = wstack;
    if (nw > EV_STACK_WORK || ep->ntnodes > EV_STACK_TIME) {
        heap = malloc(3 * ep->ntnodes * sizeof(double) + nw * sizeof(REAL));
        if (!heap)
            return TA_ERR_NOMEM;
        tval = heap;
        c.work = (REAL *)(tval + 3 * ep->ntnodes);
    }
    /* the uniforms that depend on ntime, with the scalar double code */
    for (k = 0; k < ep->ntnodes; k++) {
        const struct ta_node *nd = &ir->nodes[ep->tnodes[k]];
        double argv[TA_SPLINE_MAX_KNOTS + 1][3];
        uint32_t q;
        for (q = 0; q < nd->nargs; q++)
            memcpy(argv[q], ta_eplan_uget(ep, tval, ta_ir_args(ir, nd)[q]), sizeof(argv[q]));
        ta_ir_eval_node(ir, nd, (const double (*)[3])argv, ntime, ep->params, tval + 3 * k);
    }
    for (k = 0; k < ep->ntbc; k++) {
        uint32_t u = ep->tbc[k];
        const double *uv = ta_eplan_uget(ep, tval, u);
        int q, nc = ir->nodes[u].type == TA_T_V ? 3 : 1;
        for (q = 0; q < nc; q++) {
            REAL *dst = c.work + ((size_t)ep->tbc_slot[k] + q) * st, v = (REAL)uv[q];
            for (i = 0; i < st; i++)
                dst[i] = v;
        }
    }
    c.p = p;
    c.n = n;
    c.stride = st;
    c.x = x;
    c.y = y;
    c.z = z;
    c.out[0] = r;
    c.out[1] = g;
    c.out[2] = b;
    c.out[3] = value;
    c.tval = tval;
    for (k = 0; k < 4; k++)
        c.oval[k] = ep->out_src[k] == TA_ESRC_NONE
                        ? (REAL)ta_eplan_uget(ep, tval, ep->out_node[k])[k < 3 ? k : 0]
                        : 0;
    switch (path) {
#if defined(TA_HAVE_X86_PATHS)
    case TA_SIMD_AVX512: CAT(ta_erun, CAT(SFX, _avx512))(&c); break;
    case TA_SIMD_AVX2: CAT(ta_erun, CAT(SFX, _avx2))(&c); break;
#endif
    default: CAT(ta_erun, CAT(SFX, _portable))(&c); break;
    }
    free(heap);
    return 0;
}
#undef EV_STACK_WORK
#undef EV_STACK_TIME

/* ------------------------------------------------------------------ */
/* Expanded programs (lib/expand.h): every node in REAL, block by block. */

struct FN(xctx) {
    const struct ta_xprog *x;
    REAL ntime;
    REAL params[TA_MAX_PARAMS];
    const double *uval; /* the main IR's uniform values, for kept composite ops */
};

static void FN(xcall)(const struct FN(xctx) *c, const struct ta_node *n, size_t m,
                      REAL *const (*a)[3], REAL *out);

/* Runs `ir` over m points into vals (3 m per node); args[k] is ARG k. */
static int FN(xrun)(const struct FN(xctx) *c, const struct ta_ir *ir, size_t m,
                    REAL *const *args, REAL *const *P, REAL *vals, REAL **cp,
                    const double *uval)
{
    size_t i, j;
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *nd = &ir->nodes[i];
        REAL *o = vals + 3 * i * m;
        int k;
        for (k = 0; k < 3; k++)
            cp[3 * i + k] = o + k * m;
        if (ta_opinfo[nd->op].flags & TA_OPF_LEAF) {
            for (k = 0; k < 3; k++) {
                REAL v = 0;
                if (nd->op == TA_OP_P || nd->op == TA_OP_ARG) {
                    cp[3 * i + k] = nd->op == TA_OP_P ? P[k] : args[nd->i0];
                    continue;
                }
                if (nd->op == TA_OP_CONST || nd->op == TA_OP_CONSTV)
                    v = (REAL)nd->imm[nd->op == TA_OP_CONST ? 0 : k];
                else if (nd->op == TA_OP_NTIME)
                    v = c->ntime;
                else if (nd->op == TA_OP_PARAM)
                    v = c->params[nd->i0];
                for (j = 0; j < m; j++)
                    o[k * m + j] = v;
            }
            continue;
        }
        {
            REAL *av[TA_SPLINE_MAX_KNOTS + 1][3];
            const double *u[TA_SPLINE_MAX_KNOTS + 1];
            uint32_t q;
            for (q = 0; q < nd->nargs; q++) {
                uint32_t an = ta_ir_args(ir, nd)[q];
                av[q][0] = cp[3 * an];
                av[q][1] = cp[3 * an + 1];
                av[q][2] = cp[3 * an + 2];
                u[q] = uval ? uval + 3 * an : NULL;
            }
            if (nd->op == TA_OP_CALL)
                FN(xcall)(c, nd, m, (REAL *const (*)[3])av, cp[3 * i]);
            else
                CAT(ta_ekernel, SFX)(ir, nd, m, cp + 3 * i, (REAL *const (*)[3])av, u);
        }
    }
    return 0;
}

static void FN(xcall)(const struct FN(xctx) *c, const struct ta_node *n, size_t m,
                      REAL *const (*a)[3], REAL *out)
{
    const struct ta_xfn *f = &c->x->fn[n->i0];
    REAL *args[8], *vals, **cp;
    uint32_t k;
    size_t j;
    vals = malloc(f->ir.nnodes * 3 * m * sizeof(*vals));
    cp = malloc(f->ir.nnodes * 3 * sizeof(*cp));
    if (!vals || !cp || n->nargs > 8 || (unsigned)n->i0 >= TA_XF_COUNT) {
        for (j = 0; j < m; j++)
            out[j] = (REAL)NAN;
        free(vals);
        free(cp);
        return;
    }
    for (k = 0; k < n->nargs; k++)
        args[k] = a[k][0];
    FN(xrun)(c, &f->ir, m, args, NULL, vals, cp, NULL);
    memcpy(out, cp[3 * f->root], m * sizeof(*out));
    free(vals);
    free(cp);
}

static int FN(xeval)(const struct ta_xprog *x, double ntime, size_t n, const REAL *px,
                     const REAL *py, const REAL *pz, REAL *r, REAL *g, REAL *b, REAL *value)
{
    const struct ta_ir *ir = &x->ir;
    struct FN(xctx) c;
    double params[TA_MAX_PARAMS], *uval;
    REAL *vals, **cp, *outs[4] = { r, g, b, value };
    uint32_t outn[4] = { x->out_color, x->out_color, x->out_color, x->out_value };
    size_t i, base;
    int k;
    memset(&c, 0, sizeof(c));
    c.x = x;
    c.ntime = (REAL)ntime;
    for (i = 0; i < x->src->nparams; i++) {
        params[i] = x->src->params[i].def;
        c.params[i] = (REAL)params[i];
    }
    uval = calloc(ir->nnodes * 3, sizeof(*uval));
    vals = malloc(ir->nnodes * 3 * TA_BLOCK * sizeof(*vals));
    cp = malloc(ir->nnodes * 3 * sizeof(*cp));
    if (!uval || !vals || !cp) {
        free(uval);
        free(vals);
        free(cp);
        return TA_ERR_NOMEM;
    }
    /* uniform values in double, for what the C reference computes */
    for (i = 1; i < ir->nnodes; i++) {
        const struct ta_node *nd = &ir->nodes[i];
        double argv[TA_SPLINE_MAX_KNOTS + 1][3];
        uint32_t q;
        if (!nd->uniform)
            continue;
        for (q = 0; q < nd->nargs; q++)
            memcpy(argv[q], uval + 3 * ta_ir_args(ir, nd)[q], sizeof(argv[q]));
        ta_ir_eval_node(ir, nd, (const double (*)[3])argv, ntime, params, uval + 3 * i);
    }
    c.uval = uval;
    for (base = 0; base < n; base += TA_BLOCK) {
        size_t m = n - base < TA_BLOCK ? n - base : TA_BLOCK;
        REAL *P[3];
        P[0] = (REAL *)(px + base);
        P[1] = (REAL *)(py + base);
        P[2] = (REAL *)(pz + base);
        FN(xrun)(&c, ir, m, NULL, P, vals, cp, uval);
        for (k = 0; k < 4; k++)
            if (outs[k])
                memcpy(outs[k] + base, cp[3 * outn[k] + (k < 3 ? k : 0)], m * sizeof(REAL));
    }
    free(uval);
    free(vals);
    free(cp);
    return 0;
}

#undef FN
#undef CAT
#undef CAT2
