/*
 * eval_tmpl.h: the block evaluator, written once for double and float.
 * Included by eval.c with REAL, SFX, LIT(x) and the math names M_FLOOR,
 * M_SQRT, M_POW, M_EXP, M_SIN, M_COS, M_ATAN2, and the noise entry points
 * SNOISE3_B, SNOISE4_B, FRACTAL_B defined.
 */

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(name, SFX)

struct FN(xctx);
static void FN(xcall)(const struct FN(xctx) *c, const struct ta_node *n, size_t m,
                      REAL *const (*a)[3], REAL *out);

/* One node over m points. `xc` is the expanded program a CALL refers to
 * (NULL for programs from ta_prog_create, which have none). */
static void FN(kernel)(const struct ta_ir *ir, const struct ta_node *n, size_t m,
                       REAL *const *o, REAL *const (*a)[3], const double *uval,
                       const struct FN(xctx) *xc)
{
    const uint32_t *args = ta_ir_args(ir, n);
    size_t i;
    int c;
#define A(k) a[k][0]
#define LOOP for (i = 0; i < m; i++)
    switch ((enum ta_op)n->op) {
    case TA_OP_ADD: LOOP o[0][i] = A(0)[i] + A(1)[i]; break;
    case TA_OP_SUB: LOOP o[0][i] = A(0)[i] - A(1)[i]; break;
    case TA_OP_MUL: LOOP o[0][i] = A(0)[i] * A(1)[i]; break;
    case TA_OP_DIV: LOOP o[0][i] = A(0)[i] / A(1)[i]; break;
    case TA_OP_NEG: LOOP o[0][i] = -A(0)[i]; break;
    case TA_OP_MIN: LOOP o[0][i] = A(0)[i] < A(1)[i] ? A(0)[i] : A(1)[i]; break;
    case TA_OP_MAX: LOOP o[0][i] = A(0)[i] > A(1)[i] ? A(0)[i] : A(1)[i]; break;
    case TA_OP_ABS: LOOP o[0][i] = A(0)[i] < 0 ? -A(0)[i] : A(0)[i]; break;
    case TA_OP_FLOOR: LOOP o[0][i] = M_FLOOR(A(0)[i]); break;
    case TA_OP_MOD: LOOP o[0][i] = A(0)[i] - A(1)[i] * M_FLOOR(A(0)[i] / A(1)[i]); break;
    case TA_OP_IMOD:
        LOOP o[0][i] = A(0)[i] - A(1)[i] * M_FLOOR((A(0)[i] + LIT(0.5)) / A(1)[i]);
        break;
    case TA_OP_REM:
        LOOP o[0][i] = A(0)[i] < 0 ? A(0)[i] + A(1)[i] * M_FLOOR((LIT(0.5) - A(0)[i]) / A(1)[i])
                                   : A(0)[i] - A(1)[i] * M_FLOOR((A(0)[i] + LIT(0.5)) / A(1)[i]);
        break;
    case TA_OP_SQRT: LOOP o[0][i] = M_SQRT(A(0)[i]); break;
    case TA_OP_POW: LOOP o[0][i] = M_POW(A(0)[i], A(1)[i]); break;
    case TA_OP_EXP: LOOP o[0][i] = M_EXP(A(0)[i]); break;
    case TA_OP_SIN: LOOP o[0][i] = M_SIN(A(0)[i]); break;
    case TA_OP_COS: LOOP o[0][i] = M_COS(A(0)[i]); break;
    case TA_OP_ATAN2: LOOP o[0][i] = M_ATAN2(A(0)[i], A(1)[i]); break;
    case TA_OP_CLAMP:
        LOOP {
            REAL t = A(0)[i] > A(1)[i] ? A(0)[i] : A(1)[i];
            o[0][i] = t < A(2)[i] ? t : A(2)[i];
        }
        break;
    case TA_OP_MIX: LOOP o[0][i] = A(0)[i] * (1 - A(2)[i]) + A(1)[i] * A(2)[i]; break;
    case TA_OP_STEP: LOOP o[0][i] = A(1)[i] < A(0)[i] ? 0 : 1; break;
    case TA_OP_SMOOTHSTEP:
        LOOP {
            REAL lo = A(0)[i], hi = A(1)[i], x = A(2)[i], v = (x - lo) / (hi - lo);
            o[0][i] = x < lo ? 0 : (x >= hi ? 1 : v * v * (3 - 2 * v));
        }
        break;
    case TA_OP_SELLT: LOOP o[0][i] = A(0)[i] < A(1)[i] ? A(2)[i] : A(3)[i]; break;
    case TA_OP_SEL3:
        LOOP o[0][i] = A(0)[i] < A(1)[i] ? A(2)[i] : A(0)[i] == A(1)[i] ? A(3)[i] : A(4)[i];
        break;
    case TA_OP_WMUL: LOOP o[0][i] = A(0)[i] * A(1)[i]; break;
    case TA_OP_CALL:
        if (xc)
            FN(xcall)(xc, n, m, a, o[0]);
        else
            LOOP o[0][i] = (REAL)NAN;
        break;
    case TA_OP_VEC:
        for (c = 0; c < 3; c++)
            LOOP o[c][i] = a[c][0][i];
        break;
    case TA_OP_VX: LOOP o[0][i] = a[0][0][i]; break;
    case TA_OP_VY: LOOP o[0][i] = a[0][1][i]; break;
    case TA_OP_VZ: LOOP o[0][i] = a[0][2][i]; break;
    case TA_OP_VADD: for (c = 0; c < 3; c++) LOOP o[c][i] = a[0][c][i] + a[1][c][i]; break;
    case TA_OP_VSUB: for (c = 0; c < 3; c++) LOOP o[c][i] = a[0][c][i] - a[1][c][i]; break;
    case TA_OP_VMUL: for (c = 0; c < 3; c++) LOOP o[c][i] = a[0][c][i] * a[1][c][i]; break;
    case TA_OP_VSCALE: for (c = 0; c < 3; c++) LOOP o[c][i] = a[0][c][i] * a[1][0][i]; break;
    case TA_OP_VMIX:
        for (c = 0; c < 3; c++)
            LOOP o[c][i] = a[0][c][i] * (1 - a[2][0][i]) + a[1][c][i] * a[2][0][i];
        break;
    case TA_OP_VCLAMP:
        for (c = 0; c < 3; c++)
            LOOP {
                REAL t = a[0][c][i] > a[1][0][i] ? a[0][c][i] : a[1][0][i];
                o[c][i] = t < a[2][0][i] ? t : a[2][0][i];
            }
        break;
    case TA_OP_VSELLT:
        for (c = 0; c < 3; c++)
            LOOP o[c][i] = a[0][0][i] < a[1][0][i] ? a[2][c][i] : a[3][c][i];
        break;
    case TA_OP_DOT:
        LOOP o[0][i] = a[0][0][i] * a[1][0][i] + a[0][1][i] * a[1][1][i] + a[0][2][i] * a[1][2][i];
        break;
    case TA_OP_LENGTH:
        LOOP o[0][i] = M_SQRT(a[0][0][i] * a[0][0][i] + a[0][1][i] * a[0][1][i] +
                              a[0][2][i] * a[0][2][i]);
        break;
    case TA_OP_NOISE3:
        SNOISE3_B(m, a[0][0], a[0][1], a[0][2], n->i0, o[0]);
        LOOP o[0][i] = LIT(0.5) + LIT(0.5) * o[0][i];
        break;
    case TA_OP_SNOISE3: SNOISE3_B(m, a[0][0], a[0][1], a[0][2], n->i0, o[0]); break;
    case TA_OP_NOISE4:
        SNOISE4_B(m, a[0][0], a[0][1], a[0][2], a[1][0], n->i0, n->i1, o[0]);
        LOOP o[0][i] = LIT(0.5) + LIT(0.5) * o[0][i];
        break;
    case TA_OP_VNOISE3:
        for (c = 0; c < 3; c++) {
            SNOISE3_B(m, a[0][0], a[0][1], a[0][2], ta_seed_reduce(n->i0) + (c == 0 ? 0 : c == 1 ? 101 : 203),
                      o[c]);
            LOOP o[c][i] = LIT(0.5) + LIT(0.5) * o[c][i];
        }
        break;
    case TA_OP_FBM:
    case TA_OP_TURB:
        FRACTAL_B(m, a[0][0], a[0][1], a[0][2], NULL, 0, (REAL)uval[3 * args[1]],
                  (REAL)uval[3 * args[2]], (REAL)uval[3 * args[3]], n->i0, n->op == TA_OP_TURB,
                  o[0]);
        break;
    case TA_OP_FBM4:
    case TA_OP_TURB4:
        FRACTAL_B(m, a[0][0], a[0][1], a[0][2], a[1][0], n->i1, (REAL)uval[3 * args[2]],
                  (REAL)uval[3 * args[3]], (REAL)uval[3 * args[4]], n->i0,
                  n->op == TA_OP_TURB4, o[0]);
        break;
    case TA_OP_SPLINE:
    case TA_OP_SPLINEV: {
        /* Knots are uniform in every effect; varying knots are read per point. */
        double knots[TA_SPLINE_MAX_KNOTS][3], res[3];
        uint32_t k, nk = n->nargs - 1;
        int uni = 1;
        for (k = 1; k < n->nargs; k++)
            uni &= ir->nodes[args[k]].uniform;
        for (k = 0; k < nk && uni; k++)
            memcpy(knots[k], uval + 3 * args[k + 1], sizeof(knots[k]));
        LOOP {
            if (!uni) {
                for (k = 0; k < nk; k++) {
                    const struct ta_node *kn = &ir->nodes[args[k + 1]];
                    for (c = 0; c < 3; c++)
                        knots[k][c] = kn->uniform ? uval[3 * args[k + 1] + c]
                                    : (c < (kn->type == TA_T_V ? 3 : 1) ? (double)a[k + 1][c][i] : 0);
                }
            }
            if (n->op == TA_OP_SPLINE) {
                double kf[TA_SPLINE_MAX_KNOTS];
                for (k = 0; k < nk; k++)
                    kf[k] = knots[k][0];
                if (ta_spline_eval((enum ta_spline_basis)n->i0, (double)a[0][0][i], nk, kf,
                                   res) < 0)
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
        break;
    }
    case TA_OP_CONST: case TA_OP_CONSTV: case TA_OP_P: case TA_OP_NTIME: case TA_OP_PARAM:
    case TA_OP_ARG:
        /* leaves: their values are set up by the caller */
        break;
    case TA_OP_COUNT:
        break;
    }
#undef A
#undef LOOP
}

static int FN(eval)(const struct ta_prog *p, double ntime, size_t n, const REAL *x,
                    const REAL *y, const REAL *z, REAL *r, REAL *g, REAL *b, REAL *value)
{
    const struct ta_ir *ir = &p->ir;
    const struct ta_plan *pl = &p->plan;
    size_t nn = ir->nnodes, base, i, k;
    double *uval;
    REAL *work, *bwork, **cp;
    REAL *outs[4] = { r, g, b, value };
    uint32_t outn[4] = { p->out_color, p->out_color, p->out_color, p->out_value };
    int outc[4] = { 0, 1, 2, 0 };
    int ret;
    if (!n)
        return 0;
    uval = malloc(nn * 3 * sizeof(*uval));
    work = malloc((pl->nslots + pl->nbslots + 1) * TA_BLOCK * sizeof(*work));
    cp = calloc(nn * 3, sizeof(*cp));
    if (!uval || !work || !cp) {
        ret = TA_ERR_NOMEM;
        goto done;
    }
    if ((ret = ta_eval_uniforms(p, ntime, uval)) < 0)
        goto done;
    bwork = work + pl->nslots * TA_BLOCK;
    for (k = 0; k < pl->nbcast; k++) {
        uint32_t u = pl->bcast[k];
        int c, nc = ir->nodes[u].type == TA_T_V ? 3 : 1;
        for (c = 0; c < nc; c++) {
            REAL *dst = bwork + (pl->bslot[u] + c) * TA_BLOCK;
            REAL v = (REAL)uval[3 * u + c];
            for (i = 0; i < TA_BLOCK; i++)
                dst[i] = v;
            cp[3 * u + c] = dst;
        }
    }
    for (k = 0; k < pl->norder; k++) {
        uint32_t v = pl->order[k];
        int c;
        for (c = 0; c < (ir->nodes[v].type == TA_T_V ? 3 : 1); c++)
            cp[3 * v + c] = work + (pl->slot[v] + c) * TA_BLOCK;
    }
    for (base = 0; base < n; base += TA_BLOCK) {
        size_t m = n - base < TA_BLOCK ? n - base : TA_BLOCK;
        for (i = 1; i < nn; i++) {
            if (ir->nodes[i].op == TA_OP_P) {
                cp[3 * i + 0] = (REAL *)(x + base);
                cp[3 * i + 1] = (REAL *)(y + base);
                cp[3 * i + 2] = (REAL *)(z + base);
            }
        }
        for (k = 0; k < pl->norder; k++) {
            const struct ta_node *nd = &ir->nodes[pl->order[k]];
            REAL *const *o = cp + 3 * pl->order[k];
            REAL *av[TA_SPLINE_MAX_KNOTS + 1][3];
            uint32_t j;
            for (j = 0; j < nd->nargs; j++) {
                uint32_t an = ta_ir_args(ir, nd)[j];
                av[j][0] = cp[3 * an];
                av[j][1] = cp[3 * an + 1];
                av[j][2] = cp[3 * an + 2];
            }
            FN(kernel)(ir, nd, m, o, (REAL *const (*)[3])av, uval, NULL);
        }
        for (k = 0; k < 4; k++) {
            uint32_t on = outn[k];
            if (!outs[k])
                continue;
            if (ir->nodes[on].uniform) {
                REAL v = (REAL)uval[3 * on + outc[k]];
                for (i = 0; i < m; i++)
                    outs[k][base + i] = v;
            } else {
                memcpy(outs[k] + base, cp[3 * on + outc[k]], m * sizeof(REAL));
            }
        }
    }
    ret = 0;
done:
    free(uval);
    free(work);
    free(cp);
    return ret;
}


/* ------------------------------------------------------------------ */
/* Expanded programs (lib/expand.h): every node in REAL, block by block. */

struct FN(xctx) {
    const struct ta_xprog *x;
    REAL ntime;
    REAL params[TA_MAX_PARAMS];
    const double *uval; /* the main IR's uniform values, for kept composite ops */
};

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
            uint32_t q;
            for (q = 0; q < nd->nargs; q++) {
                uint32_t an = ta_ir_args(ir, nd)[q];
                av[q][0] = cp[3 * an];
                av[q][1] = cp[3 * an + 1];
                av[q][2] = cp[3 * an + 2];
            }
            FN(kernel)(ir, nd, m, cp + 3 * i, (REAL *const (*)[3])av, uval, c);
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
