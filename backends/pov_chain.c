/*
 * pov_chain.c: planning SDL function chains (see backends/pov_func.c for
 * why): which values become parameters of which stage, and the text of
 * each stage.
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "memo.h"
#include "pov.h"

#define POV_MAX_PARAMS 56
#define POV_MAX_DEPTH 40
#define POV_MAX_SIZE 1500

/* ------------------------------------------------------------------------
 * Chains of functions.
 */

/* What a node of a chain should be: as the rules decide, recomputed where
 * read, passed from the stage before its first reader, or passed from the
 * earliest stage its inputs allow. */
enum { PREF_AUTO = 0, PREF_INLINE, PREF_MAT, PREF_MAT_EARLY };

struct chain {
    uint32_t root;
    uint32_t *list;       /* varying nodes reachable from the root, ascending */
    size_t nlist;
    uint32_t *uses;       /* per node: references from the list */
    unsigned char *in;    /* per node: in the list */
    unsigned char *force; /* per node: always recomputed, never a parameter */
    unsigned char *mat;   /* per node: passed as a parameter */
    int *depth, *size;    /* per node: of its expansion */
    int *level;           /* per node: stage that receives it (mat) */
    int *lvlin;           /* per node: highest level its expansion reads */
    int *last;            /* per node: last stage that reads it (mat) */
    int *need;            /* per node: first stage that reads it */
    int *cnt;             /* scratch: parameters per stage */
    unsigned char *armonly; /* per node: read only inside select() branches */
    unsigned char *pref;  /* per node: PREF_* (what the search below chose) */
    const char **pname;   /* per node: name in the current stage */
    uint32_t *params, *nparams; /* scratch: a stage's parameters */
    int K;                /* the last stage */
    int staged;           /* the passed values are the marked ones */
};

static int cmp_u32(const void *x, const void *y)
{
    uint32_t a = *(const uint32_t *)x, b = *(const uint32_t *)y;
    return a < b ? -1 : a > b;
}

/* Records, for the expression of `id` evaluated at stage `st`, the last
 * use of every parameter it reads. */
static void note_uses(struct pov *P, struct chain *c, uint32_t id, int st, int top)
{
    const struct ta_node *n = N(P, id);
    uint32_t k;
    if (n->uniform)
        return;
    if (!top && c->mat[id]) {
        if (c->last[id] < st)
            c->last[id] = st;
        return;
    }
    for (k = 0; k < n->nargs; k++)
        note_uses(P, c, A(P, id, k), st, 0);
}

/* The parameters of stage k + 1 (the values of level <= k + 1 read at
 * stage k + 1 or later), ascending; returns their number. */
static size_t stage_params(const struct chain *c, int k, uint32_t *out)
{
    size_t i, n = 0;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i];
        if (c->mat[id] && c->level[id] <= k + 1 && c->last[id] >= k + 1)
            out[n++] = id;
    }
    return n;
}

/* Decides which values become parameters and at which stage. Returns 0,
 * or the number of a stage with more than POV_MAX_PARAMS parameters
 * (their ids in c->nparams, *np of them). */
static int chain_plan(struct pov *P, struct chain *c, size_t *np)
{
    size_t i;
    int k;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i], k2;
        const struct ta_node *n = N(P, id);
        int d = 0, z = 1, li = 0;
        c->mat[id] = 0;
        c->level[id] = 0;
        if (is_point(P, id) || is_call(P, id, c->root)) {
            /* a call reads the point: computed in the first stage */
            c->mat[id] = 1;
            c->level[id] = is_point(P, id) ? 0 : 1;
            c->depth[id] = 0;
            c->size[id] = 1;
            c->lvlin[id] = 0;
            continue;
        }
        for (k2 = 0; k2 < n->nargs; k2++) {
            uint32_t a = A(P, id, k2);
            if (N(P, a)->uniform) {
                z++;
                continue;
            }
            if (c->mat[a]) {
                z++;
                if (c->level[a] > li)
                    li = c->level[a];
            } else {
                if (c->depth[a] > d)
                    d = c->depth[a];
                z += c->size[a];
                if (c->lvlin[a] > li)
                    li = c->lvlin[a];
            }
        }
        c->depth[id] = d + 1;
        c->size[id] = z;
        c->lvlin[id] = li;
        /* vectors are not values a function can pass; one operation on
         * passed values is cheaper recomputed than passed; a cheap value
         * read only by select() branches is computed only where its branch
         * is taken, as a parameter it would be computed always */
        if (id != c->root && !c->force[id] && n->type == TA_T_F &&
            (c->pref[id] >= PREF_MAT || d + 1 > POV_MAX_DEPTH || z > POV_MAX_SIZE ||
             (!c->staged && !c->pref[id] && z > 3 && !(c->armonly[id] && z <= 24) &&
              c->uses[id] > 1))) {
            c->mat[id] = 1;
            c->level[id] = li + 1;
        }
    }
    c->K = c->mat[c->root] ? 0 : c->lvlin[c->root];
    /* each passed value is computed as late as its first reader allows:
     * in the stage before it, where its inputs are passed anyway (users
     * come after their inputs in the list); in a staged helper the layer
     * read from the arguments alone (fractions, cells) stays in the first
     * stage, which POV-Ray runs faster than passing the arguments on
     * (lava's Trace Time 1.02x against 1.06x) */
    for (i = 0; i < c->nlist; i++)
        c->need[c->list[i]] = INT_MAX;
    c->need[c->root] = c->K;
    for (i = c->nlist; i-- > 0;) {
        uint32_t id = c->list[i], k2;
        int at;
        if (c->need[id] == INT_MAX || is_point(P, id) || is_call(P, id, c->root))
            continue;
        if (c->mat[id] && id != c->root) {
            if (c->need[id] > c->level[id] && c->pref[id] != PREF_MAT_EARLY &&
                !(c->staged && c->lvlin[id] == 0))
                c->level[id] = c->need[id];
            at = c->level[id] - 1;
        } else {
            at = c->need[id];
        }
        for (k2 = 0; k2 < N(P, id)->nargs; k2++) {
            uint32_t a = A(P, id, k2);
            if (!N(P, a)->uniform && at < c->need[a])
                c->need[a] = at;
        }
    }
    for (i = 0; i < c->nlist; i++)
        c->last[c->list[i]] = -1;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i];
        if (c->mat[id] && !is_point(P, id) && !is_call(P, id, c->root))
            note_uses(P, c, id, c->level[id] - 1, 1);
    }
    if (c->mat[c->root])
        c->last[c->root] = 0;
    else
        note_uses(P, c, c->root, c->K, 1);
    /* stage s = k + 1 receives the values with level <= s <= last:
     * count them per stage at once, list them only for the first stage
     * over the limit */
    for (k = 0; k <= c->K + 1; k++)
        c->cnt[k] = 0;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i];
        int lo, hi;
        if (!c->mat[id])
            continue;
        lo = c->level[id] > 1 ? c->level[id] : 1;
        hi = c->last[id] < c->K ? c->last[id] : c->K;
        if (lo <= hi) {
            c->cnt[lo]++;
            c->cnt[hi + 1]--;
        }
    }
    for (k = 1; k <= c->K; k++) {
        c->cnt[k] += c->cnt[k - 1];
        if (c->cnt[k] > POV_MAX_PARAMS) {
            *np = stage_params(c, k - 1, c->nparams);
            return k;
        }
    }
    *np = 0;
    return 0;
}

/* Too many live values: recompute the cheapest ones where they are used
 * instead of passing them on. Returns 1 when something changed. */
static int chain_demote(struct pov *P, struct chain *c, size_t np)
{
    size_t i, j, n = 0, want = np - POV_MAX_PARAMS;
    uint32_t *cand = c->params;
    for (i = 0; i < np; i++) {
        uint32_t id = c->nparams[i];
        if (!is_point(P, id) && c->size[id] <= 64 && c->depth[id] <= POV_MAX_DEPTH / 2)
            cand[n++] = id;
    }
    /* insertion sort by size, then id (small lists) */
    for (i = 1; i < n; i++)
        for (j = i; j > 0 && (c->size[cand[j - 1]] > c->size[cand[j]] ||
                              (c->size[cand[j - 1]] == c->size[cand[j]] && cand[j - 1] > cand[j]));
             j--) {
            uint32_t t = cand[j];
            cand[j] = cand[j - 1];
            cand[j - 1] = t;
        }
    for (i = 0; i < n && i < want; i++)
        c->force[cand[i]] = 1;
    return n > 0;
}

/* The cost of a plan in VM instructions, roughly: a parameter costs 2 in
 * each stage it is passed to, a stage call 17, and a value recomputed where
 * it is read costs its size at each further reader. */
static long plan_cost(struct pov *P, struct chain *c)
{
    size_t np, i;
    long cost;
    if (chain_plan(P, c, &np))
        return LONG_MAX;
    cost = 17L * c->K;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i];
        if (c->mat[id]) {
            /* a parameter of stages max(level, 1) .. min(last, K) */
            int lo = c->level[id] > 1 ? c->level[id] : 1, hi = c->last[id] < c->K ? c->last[id] : c->K;
            if (hi >= lo)
                cost += 2L * (hi - lo + 1);
        } else if (!is_point(P, id) && c->uses[id] > 1 && !c->armonly[id]) {
            cost += (long)c->size[id] * ((long)c->uses[id] - 1);
        }
    }
    return cost;
}

/* Improves the plan one node at a time: each value that is worth a
 * parameter is tried recomputed, passed late and passed early, and keeps
 * what makes the chain cheapest (a few passes, a bounded number of plans). */
static void chain_search(struct pov *P, struct chain *c)
{
    long best = plan_cost(P, c);
    int pass, budget = 400000 / (int)(c->nlist + 1);
    size_t i;
    if (best == LONG_MAX)
        return;
    for (pass = 0; pass < 4 && budget > 0; pass++) {
        int improved = 0;
        for (i = 0; i < c->nlist && budget > 0; i++) {
            uint32_t id = c->list[i];
            unsigned char cur = c->pref[id], s;
            if (is_point(P, id) || is_call(P, id, c->root) || id == c->root ||
                N(P, id)->type != TA_T_F || c->size[id] <= 3)
                continue;
            for (s = PREF_INLINE; s <= PREF_MAT_EARLY; s++) {
                long cost;
                if (s == cur)
                    continue;
                c->pref[id] = s;
                c->force[id] = s == PREF_INLINE;
                cost = plan_cost(P, c);
                budget--;
                if (cost < best) {
                    best = cost;
                    cur = s;
                    improved = 1;
                }
            }
            c->pref[id] = cur;
            c->force[id] = cur == PREF_INLINE;
        }
        if (!improved)
            break;
    }
    plan_cost(P, c);
}

static void fn_head(struct pov *P, struct ta_buf *b, const char *name, size_t nparams)
{
    size_t k;
    ta_buf_puts(b, P->decl);
    ta_buf_putc(b, ' ');
    ta_buf_puts(b, name);
    ta_buf_puts(b, " = function(");
    for (k = 0; k < nparams; k++) {
        if (k)
            ta_buf_puts(b, ", ");
        ta_buf_puts(b, P->pool[k]);
    }
    ta_buf_puts(b, ") {\n  ");
}

/* The memo key of a chain's plan: everything the planning above reads.
 * The list in id order, each node's op, type and flags (a point, a call,
 * the preference a mark gives) and its varying arguments as positions in
 * the list; structurally equal chains (the same texture folded at two
 * frames' times) get the same key and so the same plan. */
static uint32_t *plan_key(struct pov *P, const struct chain *c, uint32_t *pos, size_t *klen)
{
    size_t i, n = 4;
    uint32_t *key, *w;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i];
        pos[id] = (uint32_t)i;
        n += 4;
        if (!is_point(P, id) && !is_call(P, id, c->root))
            n += N(P, id)->nargs;
    }
    key = malloc(n * sizeof(*key));
    if (!key)
        return NULL;
    w = key;
    *w++ = 1;
    *w++ = (uint32_t)c->nlist;
    *w++ = pos[c->root];
    *w++ = (uint32_t)c->staged;
    for (i = 0; i < c->nlist; i++) {
        uint32_t id = c->list[i], k;
        const struct ta_node *nd = N(P, id);
        int pt = is_point(P, id), call = is_call(P, id, c->root);
        *w++ = (uint32_t)nd->op;
        *w++ = (uint32_t)nd->type;
        *w++ = nd->nargs;
        *w++ = (uint32_t)pt | (uint32_t)call << 1 | (uint32_t)c->pref[id] << 2;
        if (pt || call)
            continue;
        for (k = 0; k < nd->nargs; k++) {
            uint32_t a = A(P, id, k);
            *w++ = N(P, a)->uniform ? UINT32_MAX : pos[a];
        }
    }
    *klen = n * sizeof(*key);
    return key;
}

/* A plan as the memo keeps it: per position in the list, the preference
 * and whether the value is always recomputed. */
static void plan_save(const struct chain *c, unsigned char *v)
{
    size_t i;
    for (i = 0; i < c->nlist; i++) {
        v[2 * i] = c->pref[c->list[i]];
        v[2 * i + 1] = c->force[c->list[i]];
    }
}

static void plan_load(struct chain *c, const unsigned char *v)
{
    size_t i;
    for (i = 0; i < c->nlist; i++) {
        c->pref[c->list[i]] = v[2 * i];
        c->force[c->list[i]] = v[2 * i + 1];
    }
}

/* The chain of functions computing `root` of the current IR, entered as
 * `entry`; the points are x, y, z (or a helper's arguments in order). */
int pov_chain(struct pov *P, struct ta_buf *out, uint32_t root, const char *entry,
              uint32_t nargs, const uint32_t *marks, size_t nmarks)
{
    struct chain c;
    uint32_t *stack = NULL, *key = NULL;
    unsigned char *saved = NULL;
    size_t sp = 0, i, np = 0, nnp = 0, nn = P->ir->nnodes, klen = 0;
    int K = 0, k, r = 0, tries, hit = 0;
    char (*stname)[POV_NAME] = NULL;
    struct ta_buf *stages = NULL;
    struct pov_ectx ec;
    memset(&c, 0, sizeof(c));
    if (N(P, root)->uniform) {
        ta_buf_printf(out, "%s %s = function(x, y, z) { ", P->decl, entry);
        pov_uref(P, out, root);
        ta_buf_puts(out, " }\n");
        return P->failed;
    }
    c.root = root;
    c.list = malloc(nn * sizeof(*c.list));
    c.uses = calloc(nn, sizeof(*c.uses));
    c.in = calloc(nn, 1);
    c.force = calloc(nn, 1);
    c.mat = calloc(nn, 1);
    c.depth = calloc(nn, sizeof(int));
    c.size = calloc(nn, sizeof(int));
    c.level = calloc(nn, sizeof(int));
    c.lvlin = calloc(nn, sizeof(int));
    c.last = calloc(nn, sizeof(int));
    c.need = calloc(nn, sizeof(int));
    c.cnt = calloc(nn + 2, sizeof(int));
    c.armonly = malloc(nn);
    c.pref = calloc(nn, 1);
    c.pname = calloc(nn, sizeof(*c.pname));
    c.params = malloc(nn * sizeof(*c.params));
    c.nparams = malloc(nn * sizeof(*c.nparams));
    stack = malloc(nn * sizeof(*stack));
    if (!c.list || !c.uses || !c.in || !c.force || !c.mat || !c.depth || !c.size || !c.level ||
        !c.lvlin || !c.last || !c.need || !c.cnt || !c.armonly || !c.pref || !c.pname || !c.params || !c.nparams || !stack) {
        r = pov_fail(P, TA_ERR_NOMEM, "out of memory");
        goto done;
    }
    /* the varying nodes the root reads (points are leaves here) */
    memset(c.armonly, 1, nn);
    c.in[root] = 1;
    stack[sp++] = root;
    while (sp) {
        uint32_t id = stack[--sp], k2;
        c.list[c.nlist++] = id;
        if (is_point(P, id) || is_call(P, id, root))
            continue;
        for (k2 = 0; k2 < N(P, id)->nargs; k2++) {
            uint32_t a = A(P, id, k2);
            if (N(P, a)->uniform)
                continue;
            c.uses[a]++;
            if (!c.in[a]) {
                c.in[a] = 1;
                stack[sp++] = a;
            }
        }
    }
    /* ascending ids: collected from the marks when the chain holds a good
     * part of the IR (a helper's), sorted when it is a few nodes of many */
    if (c.nlist * 8 >= nn) {
        size_t n = 0;
        for (i = 0; i < nn; i++)
            if (c.in[i])
                c.list[n++] = (uint32_t)i;
    } else {
        qsort(c.list, c.nlist, sizeof(*c.list), cmp_u32);
    }
    /* read only where a select() branch is taken: every reader is a
     * select's branch or itself read only so (readers come after) */
    c.armonly[root] = 0;
    for (i = c.nlist; i-- > 0;) {
        uint32_t id = c.list[i], k2;
        if (is_point(P, id) || is_call(P, id, root))
            continue;
        for (k2 = 0; k2 < N(P, id)->nargs; k2++)
            if (!c.armonly[id] && !((N(P, id)->op == TA_OP_SELLT || N(P, id)->op == TA_OP_SEL3) && k2 >= 2))
                c.armonly[A(P, id, k2)] = 0;
    }
    /* a helper's layers are its stages: each marked value is passed from
     * the stage that computes it to its last reader, the rest recomputed
     * where it is read */
    c.staged = nmarks > 0;
    for (i = 0; i < nmarks; i++)
        if (c.in[marks[i]] && marks[i] != root && !is_point(P, marks[i]))
            c.pref[marks[i]] = PREF_MAT;
    /* the same chain in an earlier frame: its plan (the search below
     * would find the same one) */
    key = plan_key(P, &c, stack, &klen);
    saved = malloc(4 * c.nlist + 1);
    if (key && saved && ta_memo_get(P->p->memo, TA_MEMO_POV_CHAIN, key, klen, saved, 2 * c.nlist)) {
        if (!ta_memo_verify(P->p->memo)) {
            /* the state before (the marks' preferences) in the second half */
            plan_save(&c, saved + 2 * c.nlist);
            plan_load(&c, saved);
            if (!chain_plan(P, &c, &np))
                goto planned;
            plan_load(&c, saved + 2 * c.nlist);
        }
        hit = 1;
    }
    for (tries = 0;; tries++) {
        if (!chain_plan(P, &c, &np)) {
            if (!c.staged)
                chain_search(P, &c);
            if (hit) {
                /* verifying (tests): the plan reused must be this one */
                plan_save(&c, saved + 2 * c.nlist);
                if (memcmp(saved, saved + 2 * c.nlist, 2 * c.nlist)) {
                    r = pov_fail(P, TA_ERR_INVAL, "internal: a reused chain plan is not the one "
                                                  "the search finds (its memo key misses an input)");
                    goto done;
                }
            } else if (key && saved) {
                plan_save(&c, saved);
                ta_memo_put(P->p->memo, TA_MEMO_POV_CHAIN, key, klen, saved, 2 * c.nlist);
            }
            break;
        }
        if (tries == 64 || !chain_demote(P, &c, np)) {
            r = pov_fail(P, TA_ERR_LIMIT,
                         "more than 56 values are live at once: the texture is too complex "
                         "for one chain of POV-Ray functions");
            goto done;
        }
    }
planned:
    K = c.K;
    stname = calloc((size_t)K + 1, sizeof(*stname));
    stages = calloc((size_t)K + 1, sizeof(*stages));
    if (!stname || !stages) {
        r = pov_fail(P, TA_ERR_NOMEM, "out of memory");
        goto done;
    }
    snprintf(stname[0], sizeof(stname[0]), "%s", entry);
    for (k = 1; k <= K; k++)
        ta_names_fresh(P->names, "_c", stname[k], sizeof(stname[k]));
    ec.pname = c.pname;
    ec.mat = c.mat;
    ec.fn = 1;
    ec.self = root;
    /* stage k reads its parameters and computes the next stage's */
    for (k = 0; k <= K && !P->failed; k++) {
        struct ta_buf *b = &stages[k];
        size_t j;
        ta_buf_init(b);
        if (k == 0) {
            np = 0;
            for (i = 0; i < c.nlist; i++) {
                uint32_t id = c.list[i];
                if (!is_point(P, id))
                    continue;
                c.pname[id] = N(P, id)->op == TA_OP_ARG ? P->pool[N(P, id)->i0] : point_name(P, id);
                c.params[np++] = id;
            }
            if (nargs)
                fn_head(P, b, stname[0], nargs);
            else
                ta_buf_printf(b, "%s %s = function(x, y, z) {\n  ", P->decl, stname[0]);
        } else {
            for (j = 0; j < np; j++)
                c.pname[c.params[j]] = P->pool[j];
            fn_head(P, b, stname[k], np);
        }
        if (k == K) {
            if (c.mat[root])
                ta_buf_puts(b, c.pname[root]);
            else
                pov_expr(P, b, root, &ec);
            ta_buf_puts(b, "\n}\n");
        } else {
            nnp = stage_params(&c, k, c.nparams);
            ta_buf_puts(b, stname[k + 1]);
            ta_buf_putc(b, '(');
            for (j = 0; j < nnp; j++) {
                uint32_t id = c.nparams[j];
                if (j)
                    ta_buf_puts(b, ",\n  ");
                if (c.level[id] <= k) {
                    if (!c.pname[id]) {
                        r = pov_fail(P, TA_ERR_INVAL, "internal: lost a live value");
                        goto done;
                    }
                    ta_buf_puts(b, c.pname[id]);
                } else {
                    pov_expr(P, b, id, &ec);
                }
            }
            ta_buf_puts(b, ")\n}\n");
        }
        for (j = 0; j < np; j++)
            c.pname[c.params[j]] = NULL;
        if (k < K) {
            memcpy(c.params, c.nparams, nnp * sizeof(*c.params));
            np = nnp;
        }
    }
    /* callees first */
    for (k = K; k >= 0; k--)
        ta_buf_append(out, &stages[k]);
    r = P->failed;
done:
    if (stages)
        for (k = 0; k <= K; k++)
            ta_buf_free(&stages[k]);
    free(stages);
    free(stname);
    free(c.list);
    free(c.uses);
    free(c.in);
    free(c.force);
    free(c.mat);
    free(c.depth);
    free(c.size);
    free(c.level);
    free(c.lvlin);
    free(c.last);
    free(c.need);
    free(c.cnt);
    free(c.armonly);
    free(c.pref);
    free(c.pname);
    free(c.params);
    free(c.nparams);
    free(stack);
    free(key);
    free(saved);
    return r ? r : P->failed;
}

