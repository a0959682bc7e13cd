/*
 * eval_plan.c: what the block evaluator precomputes when a program is
 * planned (see eval_int.h).
 */
#include <stdlib.h>
#include <string.h>

#include "eval_int.h"
#include "texanim/spline.h"

void ta_eplan_free(struct ta_eplan **pp)
{
    struct ta_eplan *ep;
    if (!pp || !*pp)
        return;
    ep = *pp;
    free(ep->ins);
    free(ep->src);
    free(ep->uval);
    free(ep->tidx);
    free(ep->tnodes);
    free(ep->tbc);
    free(ep->tbc_slot);
    free(ep->cbd);
    free(ep->cbf);
    free(ep);
    *pp = NULL;
}

/* Whether op reads some argument's uniform value directly (a lower-case
 * letter in ops.h's argument types). */
static int reads_uniform(unsigned op)
{
    const char *t;
    for (t = ta_opinfo[op].args; *t; t++)
        if (*t == 'f' || *t == 'v')
            return 1;
    return 0;
}

/* The source of component c of node v's block. */
static uint32_t src_of(const struct ta_prog *p, const int32_t *cbi, const int32_t *tbi, uint32_t v,
                       int c)
{
    const struct ta_node *n = &p->ir.nodes[v];
    if (c >= (n->type == TA_T_V ? 3 : 1))
        return TA_ESRC_NONE;
    if (!n->uniform) {
        if (n->op == TA_OP_P)
            return TA_ESRC(TA_ESRC_P, c);
        return p->plan.slot[v] >= 0 ? TA_ESRC(TA_ESRC_WORK, (uint32_t)p->plan.slot[v] + c)
                                    : TA_ESRC_NONE;
    }
    if (tbi[v] >= 0)
        return TA_ESRC(TA_ESRC_WORK, (uint32_t)tbi[v] + c);
    if (cbi[v] >= 0)
        return TA_ESRC(TA_ESRC_CONST, (uint32_t)cbi[v] + c);
    return TA_ESRC_NONE;
}

int ta_eplan_build(struct ta_prog *p)
{
    const struct ta_ir *ir = &p->ir;
    const struct ta_plan *pl = &p->plan;
    struct ta_eplan *ep;
    size_t nn = ir->nnodes, i, k, nsrc = 0, ntb = 0;
    int32_t *cbi = NULL, *tbi = NULL;
    uint32_t outn[4] = { p->out_color, p->out_color, p->out_color, p->out_value };
    int r = TA_ERR_NOMEM;
    ta_eplan_free(&p->plan.ev);
    ep = calloc(1, sizeof(*ep));
    if (!ep)
        return TA_ERR_NOMEM;
    for (k = 0; k < pl->norder; k++)
        nsrc += 3 * (size_t)ir->nodes[pl->order[k]].nargs;
    ep->ins = calloc(pl->norder ? pl->norder : 1, sizeof(*ep->ins));
    ep->src = calloc(nsrc ? nsrc : 1, sizeof(*ep->src));
    ep->uval = calloc(3 * nn, sizeof(*ep->uval));
    ep->tidx = malloc(nn * sizeof(*ep->tidx));
    ep->tnodes = calloc(nn, sizeof(*ep->tnodes));
    ep->tbc = calloc(pl->nbcast ? pl->nbcast : 1, sizeof(*ep->tbc));
    ep->tbc_slot = calloc(pl->nbcast ? pl->nbcast : 1, sizeof(*ep->tbc_slot));
    cbi = malloc(nn * sizeof(*cbi));
    tbi = malloc(nn * sizeof(*tbi));
    if (!ep->ins || !ep->src || !ep->uval || !ep->tidx || !ep->tnodes || !ep->tbc ||
        !ep->tbc_slot || !cbi || !tbi)
        goto fail;
    for (i = 0; i < p->nparams && i < TA_MAX_PARAMS; i++)
        ep->params[i] = p->params[i].def;
    /* Uniform values: those that do not depend on ntime now, with the same
     * scalar code and parameter values a call would use; the others are
     * listed for the call. */
    for (i = 0; i < nn; i++)
        ep->tidx[i] = cbi[i] = tbi[i] = -1;
    for (i = 1; i < nn; i++) {
        const struct ta_node *n = &ir->nodes[i];
        double argv[TA_SPLINE_MAX_KNOTS + 1][3];
        int tdep = n->op == TA_OP_NTIME;
        uint32_t a;
        if (!n->uniform)
            continue;
        for (a = 0; a < n->nargs; a++)
            tdep |= ep->tidx[ta_ir_args(ir, n)[a]] >= 0;
        if (tdep) {
            ep->tidx[i] = (int32_t)ep->ntnodes;
            ep->tnodes[ep->ntnodes++] = (uint32_t)i;
            continue;
        }
        for (a = 0; a < n->nargs && a <= TA_SPLINE_MAX_KNOTS; a++)
            memcpy(argv[a], ep->uval + 3 * ta_ir_args(ir, n)[a], sizeof(argv[a]));
        ta_ir_eval_node(ir, n, (const double (*)[3])argv, 0, ep->params, ep->uval + 3 * i);
    }
    /* Broadcast blocks: constant ones filled now, time-dependent ones
     * after the varying slots of the work buffer. */
    for (k = 0; k < pl->nbcast; k++) {
        uint32_t u = pl->bcast[k];
        size_t nc = ir->nodes[u].type == TA_T_V ? 3 : 1;
        if (ep->tidx[u] >= 0) {
            tbi[u] = (int32_t)(pl->nslots + ntb);
            ep->tbc[ep->ntbc] = u;
            ep->tbc_slot[ep->ntbc++] = (uint32_t)tbi[u];
            ntb += nc;
        } else {
            cbi[u] = (int32_t)ep->ncb;
            ep->ncb += nc;
        }
    }
    ep->nwork = pl->nslots + ntb;
    ep->cbd = malloc((ep->ncb ? ep->ncb : 1) * TA_BLOCK * sizeof(*ep->cbd));
    ep->cbf = malloc((ep->ncb ? ep->ncb : 1) * TA_BLOCK * sizeof(*ep->cbf));
    if (!ep->cbd || !ep->cbf)
        goto fail;
    for (k = 0; k < pl->nbcast; k++) {
        uint32_t u = pl->bcast[k];
        size_t c, j, nc = ir->nodes[u].type == TA_T_V ? 3 : 1;
        if (cbi[u] < 0)
            continue;
        for (c = 0; c < nc; c++) {
            double v = ep->uval[3 * u + c];
            double *dd = ep->cbd + ((size_t)cbi[u] + c) * TA_BLOCK;
            float *df = ep->cbf + ((size_t)cbi[u] + c) * TA_BLOCK;
            for (j = 0; j < TA_BLOCK; j++) {
                dd[j] = v;
                df[j] = (float)v;
            }
        }
    }
    /* The varying nodes and where their arguments come from. */
    nsrc = 0;
    for (k = 0; k < pl->norder; k++) {
        uint32_t v = pl->order[k], a;
        const struct ta_node *n = &ir->nodes[v];
        struct ta_eins *in = &ep->ins[ep->nins++];
        int c;
        in->node = v;
        in->src = (uint32_t)nsrc;
        in->out = (uint32_t)pl->slot[v];
        in->uni = (uint32_t)reads_uniform(n->op);
        for (a = 0; a < n->nargs; a++)
            for (c = 0; c < 3; c++)
                ep->src[nsrc++] = src_of(p, cbi, tbi, ta_ir_args(ir, n)[a], c);
    }
    for (k = 0; k < 4; k++) {
        ep->out_node[k] = outn[k];
        ep->out_src[k] = ir->nodes[outn[k]].uniform
                             ? TA_ESRC_NONE
                             : src_of(p, cbi, tbi, outn[k], k < 3 ? (int)k : 0);
    }
    p->plan.ev = ep;
    ep = NULL;
    r = 0;
fail:
    ta_eplan_free(&ep);
    free(cbi);
    free(tbi);
    return r;
}
