/*
 * lower.c: lowering a scene into a program, folding time, and the
 * program's lifetime and evaluation plan.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "effect.h"
#include "eval_int.h"
#include "internal.h"
#include "noise_int.h"
#include "prog_int.h"
#include "texanim/noise.h"

/* The footprint cut (TA_DETAIL_FOOTPRINT): an octave keeps its full weight
 * while its lattice cell spans at least TA_CUT_PIXELS pixels and fades to 0
 * over the next octave (down to 0.75 pixels for lacunarity 2). Chosen
 * against 8x8-supersampled renders of the presets (texanim bench --only
 * octaves): 1.5 gave lower errors than 2 and 1. */
#define TA_CUT_PIXELS 1.5



int ta_lower_fail(struct ta_lower *L, int code, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof(msg), fmt, ap);
    va_end(ap);
    return ta_fail(L->err, L->log, code, "%s", msg);
}

int ta_effect_check(const struct ta_effect *e, int loop, struct ta_error *err,
                    const struct ta_logger *log, int *param)
{
    struct ta_lower L;
    int dummy = -1;
    if (!param)
        param = &dummy;
    *param = -1;
    if (!e)
        return ta_fail(err, log, TA_ERR_INVAL, "ta_effect_check: NULL effect");
    if (!e->def->check)
        return 0;
    memset(&L, 0, sizeof(L));
    L.err = err;
    L.log = log;
    L.loop = loop;
    return e->def->check(&L, e, param);
}

int ta_check_evolve(struct ta_lower *L, const struct ta_effect *e, size_t evolve_idx, int *param)
{
    if (!L->loop || !e->values[evolve_idx].bound)
        return 0;
    *param = (int)evolve_idx;
    return ta_lower_fail(L, TA_ERR_UNSUPPORTED,
                         "%s: %s cannot be bound to time in a looping scene "
                         "(it sets the period of the noise in w)",
                         e->def->info.name, e->def->info.params[evolve_idx].key);
}

double ta_effect_value(const struct ta_effect *e, size_t idx)
{
    return e->values[idx].v[0];
}

/* u = v / |v| (fb when v is zero), without overflow or underflow. */
void ta_unit3(const double v[3], const double fb[3], double u[3])
{
    double m = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2]))), a[3], l;
    int k;
    if (!(m > 0)) {
        for (k = 0; k < 3; k++)
            u[k] = fb[k];
        return;
    }
    for (k = 0; k < 3; k++)
        a[k] = v[k] / m;
    l = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (k = 0; k < 3; k++)
        u[k] = a[k] / l;
}

/* e1, e2 with (e1, e2, a) right-handed orthonormal e1 is the coordinate axis with the smallest |a_k| (the
 * first on a tie) made perpendicular to a, e2 = a x e1. */
void ta_frame3(const double a[3], double e1[3], double e2[3])
{
    int j = 0, k;
    double l;
    if (fabs(a[1]) < fabs(a[j]))
        j = 1;
    if (fabs(a[2]) < fabs(a[j]))
        j = 2;
    for (k = 0; k < 3; k++)
        e1[k] = (k == j) - a[j] * a[k];
    l = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (k = 0; k < 3; k++)
        e1[k] /= l;
    e2[0] = a[1] * e1[2] - a[2] * e1[1];
    e2[1] = a[2] * e1[0] - a[0] * e1[2];
    e2[2] = a[0] * e1[1] - a[1] * e1[0];
}

uint32_t ta_lower_ntime(struct ta_lower *L)
{
    return ta_ir_op(L->ir, TA_OP_NTIME, NULL, 0, 0, 0);
}

uint32_t ta_lower_timefn(struct ta_lower *L, const struct ta_timefn *f)
{
    struct ta_ir *ir = L->ir;
    uint32_t one = ta_ir_const(ir, 1), t;
    if (L->loop)
        t = ta_ir_op2(ir, TA_OP_SUB, ta_ir_const(ir, 0.5),
                      ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 0.5),
                                ta_ir_op1(ir, TA_OP_COS,
                                          ta_ir_op2(ir, TA_OP_MUL, ta_lower_ntime(L),
                                                    ta_ir_const(ir, 6.283185307179586)))));
    else
        t = ta_ir_op3(ir, TA_OP_CLAMP, ta_lower_ntime(L), ta_ir_const(ir, 0), one);
    int k;
    switch (f->kind) {
    case TA_TIMEFN_IDENTITY:
        return t;
    case TA_TIMEFN_INVERSE:
        return ta_ir_op2(ir, TA_OP_SUB, one, t);
    case TA_TIMEFN_POWER:
        return ta_ir_op2(ir, TA_OP_POW, t, ta_ir_const(ir, f->p));
    case TA_TIMEFN_SMOOTHSTEP:
        return ta_ir_op2(ir, TA_OP_MUL, ta_ir_op2(ir, TA_OP_MUL, t, t),
                         ta_ir_op2(ir, TA_OP_SUB, ta_ir_const(ir, 3),
                                   ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, 2), t)));
    case TA_TIMEFN_EASE_IN:
        return ta_ir_op2(ir, TA_OP_SUB, one,
                         ta_ir_op1(ir, TA_OP_COS, ta_ir_op2(ir, TA_OP_MUL, t,
                                                            ta_ir_const(ir, 1.5707963267948966))));
    case TA_TIMEFN_EASE_OUT:
        return ta_ir_op1(ir, TA_OP_SIN,
                         ta_ir_op2(ir, TA_OP_MUL, t, ta_ir_const(ir, 1.5707963267948966)));
    case TA_TIMEFN_EASE_IN_OUT:
        return ta_ir_op2(ir, TA_OP_MUL,
                         ta_ir_op2(ir, TA_OP_SUB, one,
                                   ta_ir_op1(ir, TA_OP_COS,
                                             ta_ir_op2(ir, TA_OP_MUL, t,
                                                       ta_ir_const(ir, 3.141592653589793)))),
                         ta_ir_const(ir, 0.5));
    case TA_TIMEFN_PIECEWISE: {
        uint32_t acc = ta_ir_const(ir, f->y[0]);
        for (k = 0; k + 1 < f->npoints; k++) {
            uint32_t seg = ta_ir_op3(ir, TA_OP_CLAMP,
                                     ta_ir_op2(ir, TA_OP_DIV,
                                               ta_ir_op2(ir, TA_OP_SUB, t,
                                                         ta_ir_const(ir, f->t[k])),
                                               ta_ir_const(ir, f->t[k + 1] - f->t[k])),
                                     ta_ir_const(ir, 0), one);
            acc = ta_ir_op2(ir, TA_OP_ADD, acc,
                            ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, f->y[k + 1] - f->y[k]),
                                      seg));
        }
        return acc;
    }
    default:
        return 0;
    }
}

uint32_t ta_lower_param(struct ta_lower *L, const struct ta_effect *e, size_t idx)
{
    const struct ta_pvalue *pv = &e->values[idx];
    if (pv->exposed[0] && L->prog) {
        struct ta_prog *p = L->prog;
        size_t k;
        for (k = 0; k < p->nparams; k++)
            if (!strcmp(p->params[k].name, pv->exposed))
                break;
        if (k == p->nparams) {
            if (p->nparams == TA_MAX_PARAMS) {
                L->ir->failed = TA_ERR_LIMIT;
                return 0;
            }
            snprintf(p->params[k].name, sizeof(p->params[k].name), "%s", pv->exposed);
            p->params[k].def = pv->v[0];
            p->params[k].min = e->def->info.params[idx].min;
            p->params[k].max = e->def->info.params[idx].max;
            p->nparams++;
        }
        return ta_ir_op(L->ir, TA_OP_PARAM, NULL, 0, (int32_t)k, 0);
    }
    if (!pv->bound)
        return ta_ir_const(L->ir, pv->v[0]);
    return ta_ir_op2(L->ir, TA_OP_ADD, ta_ir_const(L->ir, pv->bind.a),
                     ta_ir_op2(L->ir, TA_OP_MUL, ta_ir_const(L->ir, pv->bind.b),
                               ta_lower_timefn(L, &pv->bind.f)));
}

uint32_t ta_lower_vec3(struct ta_lower *L, const struct ta_effect *e, size_t idx)
{
    const double *v = e->values[idx].v;
    return ta_ir_constv(L->ir, v[0], v[1], v[2]);
}

int ta_lower_evolve(struct ta_lower *L, const struct ta_effect *e, size_t evolve_idx, uint32_t *w,
                    int *wp)
{
    const struct ta_pvalue *pv = &e->values[evolve_idx];
    double r;
    if (!pv->bound && pv->v[0] == 0)
        return 0;
    if (!L->loop) {
        *wp = 0;
        *w = ta_ir_op2(L->ir, TA_OP_MUL, ta_lower_param(L, e, evolve_idx), ta_lower_ntime(L));
        return 1;
    }
    if (pv->bound) {
        int param;
        return ta_check_evolve(L, e, evolve_idx, &param); /* (ta_prog_create checked it) */
    }
    r = floor(pv->v[0] + 0.5);
    if (r < 1)
        r = 1;
    *wp = (int)r;
    *w = ta_ir_op2(L->ir, TA_OP_MUL, ta_ir_const(L->ir, r), ta_lower_ntime(L));
    return 1;
}

uint32_t ta_lower_point(struct ta_lower *L, const struct ta_effect *e, uint32_t in, size_t scale_idx,
                        size_t offset_idx)
{
    struct ta_ir *ir = L->ir;
    return ta_ir_op2(ir, TA_OP_VADD, ta_ir_op2(ir, TA_OP_VSCALE, in, ta_lower_param(L, e, scale_idx)),
                     ta_lower_vec3(L, e, offset_idx));
}

double ta_effect_max_abs(const struct ta_effect *e, size_t idx)
{
    const struct ta_pvalue *pv = &e->values[idx];
    double a, b;
    if (!pv->bound)
        return fabs(pv->v[0]);
    a = fabs(pv->bind.a);
    b = fabs(pv->bind.a + pv->bind.b);
    return a > b ? a : b;
}

/* What the turbulence octaves cut at the footprint add on average: mean
 * times the sum over octaves k of gain^k (clamp(full - k) - clamp(cut - k)),
 * clamp to [0, 1] being an octave's weight in the sum (the last one
 * fractional). Uniform, and a constant when the octave count and gain are. */
static uint32_t cut_mean(struct ta_ir *ir, uint32_t full, uint32_t cut, uint32_t gain,
                         double mean)
{
    uint32_t acc = ta_ir_const(ir, 0), gk = ta_ir_const(ir, 1), zero = ta_ir_const(ir, 0),
             one = ta_ir_const(ir, 1);
    int k;
    for (k = 0; k < TA_MAX_OCTAVES; k++) {
        uint32_t kk = ta_ir_const(ir, k);
        uint32_t d = ta_ir_op2(
            ir, TA_OP_SUB, ta_ir_op3(ir, TA_OP_CLAMP, ta_ir_op2(ir, TA_OP_SUB, full, kk), zero, one),
            ta_ir_op3(ir, TA_OP_CLAMP, ta_ir_op2(ir, TA_OP_SUB, cut, kk), zero, one));
        acc = ta_ir_op2(ir, TA_OP_ADD, acc, ta_ir_op2(ir, TA_OP_MUL, gk, d));
        gk = ta_ir_op2(ir, TA_OP_MUL, gk, gain);
    }
    return ta_ir_op2(ir, TA_OP_MUL, ta_ir_const(ir, mean), acc);
}

uint32_t ta_lower_fractal(struct ta_lower *L, uint32_t q, uint32_t w, int wp, double freq,
                          uint32_t octaves, uint32_t lacunarity, uint32_t gain, int32_t seed,
                          int flags)
{
    struct ta_ir *ir = L->ir;
    int turb = (flags & TA_FRACTAL_TURB) != 0;
    uint32_t full = octaves, sum;
    if (L->pixel > 0 && freq > 0) {
        /* Octave i has lattice cells of 1 / (freq lac^i) units; its weight
         * is clamp(m - i, 0, 1) with m = 1 + log(1 / (TA_CUT_PIXELS pixel
         * freq)) / log(lac). Cut turbulence octaves leave their mean. */
        const struct ta_node *ln = &ir->nodes[lacunarity];
        double lac = ln->op == TA_OP_CONST ? ln->imm[0] : 2;
        if (lac > 1) {
            double m = 1 + log(1 / (TA_CUT_PIXELS * L->pixel * freq)) / log(lac);
            if (m < 0)
                m = 0;
            if (m < TA_MAX_OCTAVES)
                octaves = ta_ir_op2(ir, TA_OP_MIN, octaves, ta_ir_const(ir, m));
        }
    }
    if (w) {
        uint32_t args[5];
        if (L->loop && !(flags & TA_FRACTAL_WHOLE_LAC))
            lacunarity = ta_ir_op1(ir, TA_OP_FLOOR,
                                   ta_ir_op2(ir, TA_OP_ADD, lacunarity, ta_ir_const(ir, 0.5)));
        args[0] = q;
        args[1] = w;
        args[2] = octaves;
        args[3] = lacunarity;
        args[4] = gain;
        sum = ta_ir_op(ir, turb ? TA_OP_TURB4 : TA_OP_FBM4, args, 5, seed, wp);
    } else {
        uint32_t args[4] = { q, octaves, lacunarity, gain };
        sum = ta_ir_op(ir, turb ? TA_OP_TURB : TA_OP_FBM, args, 4, seed, 0);
    }
    if (turb && octaves != full)
        sum = ta_ir_op2(ir, TA_OP_ADD, sum,
                        cut_mean(ir, full, octaves, gain,
                                 w ? TA_SNOISE4_MEAN_ABS : TA_SNOISE3_MEAN_ABS));
    return sum;
}

void ta_prog_params_default(struct ta_prog_params *p)
{
    if (p)
        memset(p, 0, sizeof(*p));
}

static void plan_free(struct ta_plan *pl)
{
    free(pl->order);
    free(pl->slot);
    free(pl->bcast);
    free(pl->bslot);
    ta_eplan_free(&pl->ev);
    memset(pl, 0, sizeof(*pl));
}

void ta_prog_destroy(ta_prog **pp)
{
    if (!pp || !*pp)
        return;
    ta_ir_free(&(*pp)->ir);
    plan_free(&(*pp)->plan);
    ta_memo_unref((*pp)->memo);
    free(*pp);
    *pp = NULL;
}

/* Whether argument k of node n is read as a per-point array (otherwise the
 * kernel reads the uniform value directly: lower case in ops.h). */
static int reads_array(const struct ta_node *n, uint32_t k)
{
    const struct ta_opinfo *oi = &ta_opinfo[n->op];
    char t = oi->nargs >= 0 ? oi->args[k] : oi->args[k ? 1 : 0];
    return t == 'F' || t == 'V';
}

int ta_prog_plan(struct ta_prog *p)
{
    struct ta_ir *ir = &p->ir;
    struct ta_plan *pl = &p->plan;
    size_t nn = ir->nnodes, i;
    size_t *last = NULL;
    int32_t *free1 = NULL, *free3 = NULL;
    size_t nfree1 = 0, nfree3 = 0;
    int r = TA_ERR_NOMEM;
    plan_free(pl);
    pl->order = calloc(nn, sizeof(*pl->order));
    pl->slot = malloc(nn * sizeof(*pl->slot));
    pl->bcast = calloc(nn, sizeof(*pl->bcast));
    pl->bslot = malloc(nn * sizeof(*pl->bslot));
    last = calloc(nn, sizeof(*last));
    free1 = malloc(nn * sizeof(*free1));
    free3 = malloc(nn * sizeof(*free3));
    if (!pl->order || !pl->slot || !pl->bcast || !pl->bslot || !last || !free1 || !free3)
        goto fail;
    for (i = 0; i < nn; i++)
        pl->slot[i] = pl->bslot[i] = -1;
    /* Last use of every node by a varying node; outputs live to the end. */
    for (i = 1; i < nn; i++) {
        const struct ta_node *n = &ir->nodes[i];
        uint32_t k;
        if (n->uniform)
            continue;
        for (k = 0; k < n->nargs; k++) {
            uint32_t a = ta_ir_args(ir, n)[k];
            last[a] = i;
            if (ir->nodes[a].uniform && reads_array(n, k) && pl->bslot[a] < 0) {
                pl->bslot[a] = (int32_t)pl->nbslots;
                pl->nbslots += ir->nodes[a].type == TA_T_V ? 3 : 1;
                pl->bcast[pl->nbcast++] = a;
            }
        }
    }
    last[p->out_color] = last[p->out_value] = nn;
    for (i = 1; i < nn; i++) {
        const struct ta_node *n = &ir->nodes[i];
        uint32_t k;
        if (n->uniform || n->op == TA_OP_P)
            continue;
        /* Free the slots of arguments whose last use is this node: after
         * allocating the result, so a kernel never writes into its input. */
        if (n->type == TA_T_V)
            pl->slot[i] = nfree3 ? free3[--nfree3] : (int32_t)(pl->nslots += 3) - 3;
        else
            pl->slot[i] = nfree1 ? free1[--nfree1] : (int32_t)(pl->nslots += 1) - 1;
        pl->order[pl->norder++] = (uint32_t)i;
        for (k = 0; k < n->nargs; k++) {
            uint32_t a = ta_ir_args(ir, n)[k];
            int dup = 0;
            uint32_t j;
            for (j = 0; j < k; j++)
                dup |= ta_ir_args(ir, n)[j] == a;
            if (dup || last[a] != i || ir->nodes[a].uniform || pl->slot[a] < 0)
                continue;
            if (ir->nodes[a].type == TA_T_V)
                free3[nfree3++] = pl->slot[a];
            else
                free1[nfree1++] = pl->slot[a];
        }
    }
    r = ta_eplan_build(p);
fail:
    free(last);
    free(free1);
    free(free3);
    return r;
}

static int finish(struct ta_prog *p, const struct ta_ir *src, double ntime, int fold_time,
                  struct ta_error *err)
{
    uint32_t roots[2] = { p->out_color, p->out_value };
    double params[TA_MAX_PARAMS];
    size_t i;
    int r;
    for (i = 0; i < p->nparams; i++)
        params[i] = p->params[i].def;
    r = ta_ir_rebuild(&p->ir, src, roots, 2, fold_time, ntime, 0, params);
    if (r < 0)
        return ta_fail(err, &p->log, r, "building the program failed: %s", ta_strerror(r));
    p->out_color = roots[0];
    p->out_value = roots[1];
    if ((r = ta_prog_plan(p)) < 0) {
        ta_ir_free(&p->ir);
        return ta_fail(err, &p->log, r, "planning the program failed: %s", ta_strerror(r));
    }
    return 0;
}

/* The size of a pixel in scene units where the camera sees the texture
 * (the nearest point for perspective views). */
static double footprint(const struct ta_scene_settings *st)
{
    const struct ta_camera *c = &st->camera;
    double px = (st->view.x1 - st->view.x0) / st->width, py = (st->view.y1 - st->view.y0) / st->height;
    if (c->projection == TA_PROJ_PERSPECTIVE) {
        double d = c->kind == TA_CAMERA_SPHERE ? c->distance - c->radius : c->distance;
        if (d < 1e-6)
            d = 1e-6;
        px = 2 * d * tan(c->fov * 3.141592653589793 / 360) / st->width;
        py = px;
    }
    return px < py ? px : py;
}

int ta_prog_create(ta_prog **out, const ta_scene *s, const struct ta_prog_params *pp,
                   struct ta_error *err)
{
    struct ta_prog *p;
    struct ta_ir ir;
    struct ta_lower L;
    memset(&L, 0, sizeof(L));
    const struct ta_logger *log = pp ? &pp->log : NULL;
    uint32_t pt, val, col;
    size_t i;
    int r, k;
    if (!out)
        return ta_fail(err, log, TA_ERR_INVAL, "ta_prog_create: NULL output pointer");
    *out = NULL;
    if (!s)
        return ta_fail(err, log, TA_ERR_INVAL, "ta_prog_create: NULL scene");
    if (!ta_scene_count(s, TA_EFFECT_BASE))
        return ta_fail(err, log, TA_ERR_STATE, "the scene has no base texture");
    p = calloc(1, sizeof(*p));
    if (!p)
        return ta_fail(err, log, TA_ERR_NOMEM, "out of memory");
    if (pp)
        p->log = pp->log;
    p->memo = ta_memo_new(); /* NULL: emitters then work without one */
    ta_scene_get_settings(s, &p->settings);
    if ((r = ta_ir_init(&ir)) < 0) {
        ta_memo_unref(p->memo);
        free(p);
        return ta_fail(err, log, r, "out of memory");
    }
    L.ir = &ir;
    L.err = err;
    L.log = log;
    L.loop = p->settings.loop;
    L.prog = p;
    L.pixel = pp && pp->detail == TA_DETAIL_FOOTPRINT ? footprint(&p->settings) : 0;
    /* Every effect's check first: lowering assumes they passed. */
    for (k = 0; k < TA_EFFECT_KIND_COUNT; k++)
        for (i = 0; i < ta_scene_count(s, (enum ta_effect_kind)k); i++)
            if ((r = ta_effect_check(ta_scene_get(s, (enum ta_effect_kind)k, i), L.loop, err, log,
                                     NULL)) < 0)
                goto fail;
    pt = ta_ir_op(&ir, TA_OP_P, NULL, 0, 0, 0);
    for (i = 0; i < ta_scene_count(s, TA_EFFECT_MOTION); i++) {
        const struct ta_effect *m = ta_scene_get(s, TA_EFFECT_MOTION, i);
        if ((r = m->def->lower(&L, m, pt, &pt)) < 0)
            goto fail;
    }
    val = 0;
    for (i = 0; i < ta_scene_count(s, TA_EFFECT_BASE); i++) {
        const struct ta_effect *b = ta_scene_get(s, TA_EFFECT_BASE, i);
        int wi = ta_effect_param_index(b->def, "weight");
        uint32_t q;
        if ((r = b->def->lower(&L, b, pt, &q)) < 0)
            goto fail;
        if (wi >= 0)
            q = ta_ir_op2(&ir, TA_OP_MUL, ta_lower_param(&L, b, (size_t)wi), q);
        val = val ? ta_ir_op2(&ir, TA_OP_ADD, val, q) : q;
    }
    for (i = 0; i < ta_scene_count(s, TA_EFFECT_SHAPE); i++) {
        const struct ta_effect *sh = ta_scene_get(s, TA_EFFECT_SHAPE, i);
        if ((r = sh->def->lower(&L, sh, val, &val)) < 0)
            goto fail;
    }
    if (ta_scene_count(s, TA_EFFECT_COLOR)) {
        const struct ta_effect *c = ta_scene_get(s, TA_EFFECT_COLOR, 0);
        if ((r = c->def->lower(&L, c, val, &col)) < 0)
            goto fail;
    } else {
        col = ta_ir_op3(&ir, TA_OP_VEC, val, val, val);
    }
    if (ir.failed) {
        r = ta_fail(err, log, ir.failed, "lowering the scene failed: %s", ta_strerror(ir.failed));
        goto fail;
    }
    p->out_color = col;
    p->out_value = val;
    if ((r = finish(p, &ir, 0, 0, err)) < 0)
        goto fail;
    {
        /* Where the noise is sampled (lib/bound.c). A view near the
         * largest doubles, times the scales, would give infinities and NaNs:
         * refused, when the bound is infinite with this view but finite with
         * the unit one (some ops have no finite bound whatever the view).
         * Past 1e9 double keeps too few fraction bits for the backends that
         * evaluate in double (the C renderer, POV-Ray) to agree to 16 bits
         * (the precision chart: 2e-7 up to 1e9): a warning, as the
         * single-precision backends give at their limit (lib/emit.c). */
        double R, R1 = 0;
        if (ta_prog_coord_bound(p, &R) == 0) {
            if (!ta_isfinite(R)) {
                struct ta_view keep = p->settings.view;
                p->settings.view.x0 = p->settings.view.y0 = -1;
                p->settings.view.x1 = p->settings.view.y1 = 1;
                p->settings.view.z = 0;
                if (ta_prog_coord_bound(p, &R1) < 0)
                    R1 = INFINITY;
                p->settings.view = keep;
            }
            if (!ta_isfinite(R) && ta_isfinite(R1)) {
                r = ta_fail(err, log, TA_ERR_RANGE,
                            TA_MSG_COORD_OVERFLOW " (the view times the scales exceeds the "
                            "largest double); bring the view or the scales down");
                goto fail_prog;
            }
            if (ta_isfinite(R) && R > 1e9)
                ta_log(log, TA_LOG_WARN,
                       "the noise is sampled at coordinates up to %.3g, past 1e9, where doubles "
                       "keep about %d fraction bits: expect the C renderer and POV-Ray to differ "
                       "by up to %.2g; bring the texture toward the origin (offsets moved by "
                       "multiples of 289 give the same noise)",
                       R, R < 4503599627370496.0 ? 52 - (int)floor(log2(R)) : 0,
                       R < 4503599627370496.0 ? 3 * R / 9007199254740992.0 : 1.0);
        }
    }
    ta_ir_free(&ir);
    *out = p;
    return 0;
fail_prog:
    ta_ir_free(&ir);
    ta_prog_destroy(&p);
    return r;
fail:
    ta_ir_free(&ir);
    ta_memo_unref(p->memo);
    free(p);
    return r;
}

int ta_prog_fold(ta_prog **out, const ta_prog *in, double ntime, struct ta_error *err)
{
    struct ta_prog *p;
    int r;
    if (!out)
        return ta_fail(err, NULL, TA_ERR_INVAL, "ta_prog_fold: NULL output pointer");
    *out = NULL;
    if (!in || !ta_isfinite(ntime))
        return ta_fail(err, in ? &in->log : NULL, TA_ERR_INVAL,
                       "ta_prog_fold: NULL program or non-finite ntime");
    p = calloc(1, sizeof(*p));
    if (!p)
        return ta_fail(err, &in->log, TA_ERR_NOMEM, "out of memory");
    p->log = in->log;
    p->settings = in->settings;
    p->nparams = in->nparams;
    memcpy(p->params, in->params, sizeof(p->params));
    p->out_color = in->out_color;
    p->out_value = in->out_value;
    p->time_folded = 1;
    p->folded_ntime = ntime;
    p->memo = ta_memo_ref(in->memo);
    if ((r = finish(p, &in->ir, ntime, 1, err)) < 0) {
        ta_memo_unref(p->memo);
        free(p);
        return r;
    }
    *out = p;
    return 0;
}

size_t ta_prog_size(const ta_prog *p)
{
    return p ? p->ir.nnodes - 1 : 0;
}

int ta_prog_uses_time(const ta_prog *p)
{
    size_t i;
    if (!p)
        return 0;
    for (i = 1; i < p->ir.nnodes; i++)
        if (p->ir.nodes[i].op == TA_OP_NTIME)
            return 1;
    return 0;
}

size_t ta_prog_param_count(const ta_prog *p)
{
    return p ? p->nparams : 0;
}

int ta_prog_param_info(const ta_prog *p, size_t index, struct ta_prog_param_info *out)
{
    if (!p || !out || index >= p->nparams)
        return TA_ERR_INVAL;
    out->name = p->params[index].name;
    out->def = p->params[index].def;
    out->min = p->params[index].min;
    out->max = p->params[index].max;
    return 0;
}

void ta_prog_settings(const ta_prog *p, struct ta_scene_settings *st)
{
    if (p && st)
        *st = p->settings;
}
