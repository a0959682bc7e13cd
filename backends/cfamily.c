/*
 * cfamily.c: the printer of expanded programs shared by the C-like
 * shading languages (see cfamily.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cfamily.h"
#include "internal.h"

/* The shared templates: the semantics of lib/ops.h in C-like syntax.
 * Languages override what they spell differently (vector components,
 * constructors, atan2). Composite ops have none: they are expanded, or
 * printed by the language's native hook. */
const char *const ta_cfamily_tmpl[TA_OP_COUNT] = {
    [TA_OP_ADD] = "%0 + %1",
    [TA_OP_SUB] = "%0 - %1",
    [TA_OP_MUL] = "%0 * %1",
    [TA_OP_DIV] = "%0 / %1",
    [TA_OP_NEG] = "-%0",
    [TA_OP_MIN] = "min(%0, %1)",
    [TA_OP_MAX] = "max(%0, %1)",
    [TA_OP_ABS] = "abs(%0)",
    [TA_OP_FLOOR] = "floor(%0)",
    [TA_OP_MOD] = "%0 - %1 * floor(%0 / %1)",
    [TA_OP_IMOD] = "%0 - %1 * floor((%0 + 0.5) / %1)",
    [TA_OP_REM] = "%0 < 0 ? %0 + %1 * floor((0.5 - %0) / %1) : %0 - %1 * floor((%0 + 0.5) / %1)",
    [TA_OP_SQRT] = "sqrt(%0)",
    [TA_OP_POW] = "pow(%0, %1)",
    [TA_OP_EXP] = "exp(%0)",
    [TA_OP_SIN] = "sin(%0)",
    [TA_OP_COS] = "cos(%0)",
    [TA_OP_ATAN2] = "atan(%0, %1)",
    /* min(max(a, lo), hi): a built-in clamp may give hi when lo > hi */
    [TA_OP_CLAMP] = "min(max(%0, %1), %2)",
    [TA_OP_MIX] = "%0 * (1 - %2) + %1 * %2",
    [TA_OP_STEP] = "step(%0, %1)",
    [TA_OP_SMOOTHSTEP] = "smoothstep(%0, %1, %2)",
    [TA_OP_SELLT] = "%0 < %1 ? %2 : %3",
    [TA_OP_SEL3] = "%0 < %1 ? %2 : (%0 == %1 ? %3 : %4)",
    [TA_OP_WMUL] = "%0 != 0 ? %0 * %1 : 0",
    [TA_OP_VEC] = "vec3(%0, %1, %2)",
    [TA_OP_VX] = "%0.x",
    [TA_OP_VY] = "%0.y",
    [TA_OP_VZ] = "%0.z",
    [TA_OP_VADD] = "%0 + %1",
    [TA_OP_VSUB] = "%0 - %1",
    [TA_OP_VMUL] = "%0 * %1",
    [TA_OP_VSCALE] = "%0 * %1",
    [TA_OP_VMIX] = "%0 * (1 - %2) + %1 * %2",
    [TA_OP_VCLAMP] = "min(max(%0, %1), %2)",
    [TA_OP_DOT] = "%0.x * %1.x + %0.y * %1.y + %0.z * %1.z",
    [TA_OP_LENGTH] = "sqrt(%0.x * %0.x + %0.y * %0.y + %0.z * %0.z)",
    [TA_OP_VSELLT] = "%0 < %1 ? %2 : %3",
    [TA_OP_CALL] = "%f(%*0)",
};

enum { PR_NONE = 0, PR_TERN, PR_REL, PR_ADD, PR_MUL, PR_UNARY, PR_ATOM };

/* A binary operator's precedence from its text (between spaces). */
static int bin_prec(const char *s, size_t n)
{
    if (n == 1 && (*s == '?' || *s == ':'))
        return PR_TERN;
    if ((n == 1 && (*s == '<' || *s == '>')) || (n == 2 && s[1] == '='))
        return PR_REL;
    if (n == 1 && (*s == '+' || *s == '-'))
        return PR_ADD;
    if (n == 1 && (*s == '*' || *s == '/'))
        return PR_MUL;
    return PR_NONE;
}

/* The operator " OP " that starts at s (a space), or PR_NONE. */
static int op_at(const char *s, size_t *len)
{
    size_t n;
    if (s[0] != ' ')
        return PR_NONE;
    n = strcspn(s + 1, " ");
    if (s[1 + n] != ' ')
        return PR_NONE;
    *len = n + 2;
    return bin_prec(s + 1, n);
}

/* The precedence of a whole template: its loosest top-level operator. */
static int tmpl_prec(const char *t)
{
    int depth = 0, best = PR_ATOM;
    const char *s;
    for (s = t; *s; s++) {
        size_t n;
        int p;
        if (*s == '(')
            depth++;
        else if (*s == ')')
            depth--;
        else if (!depth && (p = op_at(s, &n)) != PR_NONE && p < best)
            best = p;
    }
    if (best == PR_ATOM && t[0] == '-')
        return PR_UNARY;
    return best;
}

/* The precedence an argument needs at position `at` of template t (the
 * placeholder spans at..end). */
static int slot_prec(const char *t, const char *at, const char *end)
{
    int need = PR_NONE, p;
    size_t n;
    /* left: " OP " just before, or a unary minus */
    if (at > t && at[-1] == '-' && (at - 1 == t || strchr("(, ", at[-2])))
        need = PR_ATOM;
    else if (at - t >= 3 && at[-1] == ' ') {
        const char *s = at - 2;
        while (s > t && s[-1] != ' ')
            s--;
        if (s > t && (p = op_at(s - 1, &n)) != PR_NONE)
            need = p + 1;
    }
    /* right: " OP " just after, or a member access or index */
    if (*end == '.' || *end == '[')
        return PR_ATOM;
    if ((p = op_at(end, &n)) != PR_NONE) {
        int q = p == PR_REL ? PR_ADD : p == PR_TERN ? PR_REL : p;
        need = q > need ? q : need;
    }
    return need;
}

void ta_cprint_lit(const struct ta_clang *L, struct ta_buf *b, double v)
{
    char t[40];
    ta_fmt_double(t, sizeof(t), v == 0 ? 0.0 : v); /* no "-0" */
    if (L->float_lits && !strpbrk(t, ".en"))
        strcat(t, ".0");
    ta_buf_puts(b, v < 0 ? "(" : "");
    ta_buf_puts(b, t);
    ta_buf_puts(b, v < 0 ? ")" : "");
}

static int is_leaf(const struct ta_ir *ir, uint32_t id)
{
    return (ta_opinfo[ir->nodes[id].op].flags & TA_OPF_LEAF) != 0;
}

static void expr(struct ta_cprint *c, struct ta_buf *b, uint32_t id);

/* A leaf or a named value. */
static void leaf_text(struct ta_cprint *c, struct ta_buf *b, uint32_t id)
{
    const struct ta_node *n = &c->ir->nodes[id];
    const char *s;
    if (c->name[id][0])
        ta_buf_puts(b, c->name[id]);
    else if (n->op == TA_OP_CONST)
        ta_cprint_lit(c->L, b, n->imm[0]);
    else if (n->op == TA_OP_CONSTV) {
        /* the VEC template over three literals */
        for (s = c->tmpl[TA_OP_VEC]; *s; s++) {
            if (s[0] == '%' && s[1] >= '0' && s[1] <= '2') {
                ta_cprint_lit(c->L, b, n->imm[s[1] - '0']);
                s++;
            } else {
                ta_buf_putc(b, *s);
            }
        }
    } else if (n->op == TA_OP_P)
        ta_buf_puts(b, c->pname);
    else if (n->op == TA_OP_NTIME)
        ta_buf_puts(b, "ntime");
    else if (n->op == TA_OP_PARAM)
        ta_buf_puts(b, c->param[n->i0]);
    else if (n->op == TA_OP_ARG)
        ta_buf_puts(b, c->argname[n->i0]);
}

static int node_prec(const struct ta_cprint *c, uint32_t id)
{
    if (is_leaf(c->ir, id) || c->name[id][0])
        return PR_ATOM;
    return tmpl_prec(c->tmpl[c->ir->nodes[id].op]);
}

/* An argument where precedence `need` is required. */
static void arg(struct ta_cprint *c, struct ta_buf *b, uint32_t id, int need)
{
    int paren = node_prec(c, id) < need;
    if (paren)
        ta_buf_puts(b, "(");
    expr(c, b, id);
    if (paren)
        ta_buf_puts(b, ")");
}

void ta_cprint_atom(struct ta_cprint *c, struct ta_buf *b, uint32_t id)
{
    arg(c, b, id, PR_ATOM);
}

/* The expression of a node: a leaf, its name, or its template. */
static void expr(struct ta_cprint *c, struct ta_buf *b, uint32_t id)
{
    const struct ta_node *n = &c->ir->nodes[id];
    const uint32_t *a = ta_ir_args(c->ir, n);
    const char *t = c->tmpl[n->op], *s;
    if (is_leaf(c->ir, id) || c->name[id][0]) {
        leaf_text(c, b, id);
        return;
    }
    if (!t) {
        if (!c->failed)
            c->failed = TA_ERR_UNSUPPORTED;
        ta_buf_puts(b, "0");
        return;
    }
    for (s = t; *s; s++) {
        if (s[0] == '%' && s[1] >= '0' && s[1] <= '9' && s[2] == '[' && s[3] >= '0' &&
            s[3] <= '2' && s[4] == ']' && c->ir->nodes[a[s[1] - '0']].op == TA_OP_CONSTV &&
            !c->name[a[s[1] - '0']][0]) {
            /* a constant vector's component: the literal (OSL cannot index
             * a constructor) */
            ta_cprint_lit(c->L, b, c->ir->nodes[a[s[1] - '0']].imm[s[3] - '0']);
            s += 4;
        } else if (s[0] == '%' && s[1] >= '0' && s[1] <= '9') {
            arg(c, b, a[s[1] - '0'], slot_prec(t, s, s + 2));
            s++;
        } else if (s[0] == '%' && s[1] == '*') {
            uint32_t k;
            for (k = (uint32_t)(s[2] - '0'); k < n->nargs; k++) {
                if (k > (uint32_t)(s[2] - '0'))
                    ta_buf_puts(b, ", ");
                arg(c, b, a[k], PR_NONE);
            }
            s += 2;
        } else if (s[0] == '%' && s[1] == 'f') {
            ta_buf_puts(b, c->fname[n->i0]);
            s++;
        } else {
            ta_buf_putc(b, *s);
        }
    }
}

/* How often a template reads placeholder k (%*N counts once). */
static int reads(const char *t, int k)
{
    int n = 0;
    for (; t && *t; t++)
        if (t[0] == '%' && t[1] == '0' + k)
            n++;
    return n;
}

/* Decides which nodes of the current IR reaching `roots` get a local. */
#define INLINE_MAX 14
static int plan(struct ta_cprint *c, const uint32_t *roots, int nroots, unsigned char **livep)
{
    const struct ta_ir *ir = c->ir;
    size_t nn = ir->nnodes, i;
    unsigned char *live = calloc(nn, 1);
    uint32_t *uses = calloc(nn, sizeof(*uses)), *size = calloc(nn, sizeof(*size));
    unsigned char *unif = calloc(nn, 1);
    int k;
    c->name = calloc(nn, sizeof(*c->name));
    c->udecl = calloc(nn, 1);
    if (!live || !uses || !size || !unif || !c->name || !c->udecl) {
        free(live);
        free(uses);
        free(size);
        free(unif);
        return c->failed = TA_ERR_NOMEM;
    }
    for (k = 0; k < nroots; k++)
        live[roots[k]] = 1;
    for (i = nn; i-- > 1;) {
        const struct ta_node *n = &ir->nodes[i];
        uint32_t q;
        if (!live[i])
            continue;
        for (q = 0; q < n->nargs; q++) {
            uint32_t a = ta_ir_args(ir, n)[q];
            live[a] = 1;
            uses[a] += (uint32_t)(reads(c->tmpl[n->op], (int)q) > 1 ? 2 : 1);
            if (c->L->flat_vsel && n->op == TA_OP_VSELLT && ir->nodes[a].op == TA_OP_VSELLT)
                uses[a] += 1; /* a local of its own */
            if (c->L->flat_knots && q > 0 && (n->op == TA_OP_SPLINE || n->op == TA_OP_SPLINEV))
                uses[a] += 1;
        }
    }
    for (i = 1; i < nn; i++) {
        const struct ta_node *n = &ir->nodes[i];
        uint32_t q, z = 1;
        int named;
        if (!live[i] || is_leaf(ir, i))
            continue;
        for (q = 0; q < n->nargs; q++)
            z += size[ta_ir_args(ir, n)[q]];
        named = uses[i] > 1 || z > INLINE_MAX || (ta_opinfo[n->op].flags & TA_OPF_COMP);
        for (k = 0; k < nroots; k++)
            named |= roots[k] == i;
        if (named) {
            char stem[16];
            const char *s = ta_opinfo[n->op].name;
            size_t j = 0;
            for (; *s && j + 1 < sizeof(stem); s++)
                if ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z'))
                    stem[j++] = *s;
            stem[j] = 0;
            ta_names_fresh(c->names, n->op == TA_OP_CALL ? ta_xhelper_stem(n->i0) : stem,
                           c->name[i], TA_CNAME);
            z = 0;
        }
        size[i] = z;
        /* a uniform local: computed from uniform leaves by plain expressions */
        if (c->L->uniform && !c->argname && n->uniform && (ta_opinfo[n->op].flags & TA_OPF_UNIF)) {
            int u = 1;
            for (q = 0; q < n->nargs && u; q++) {
                uint32_t a = ta_ir_args(ir, n)[q];
                u = is_leaf(ir, a) ? ir->nodes[a].uniform : unif[a];
            }
            unif[i] = (unsigned char)u;
            c->udecl[i] = (unsigned char)(u && named);
        }
    }
    free(uses);
    free(size);
    free(unif);
    *livep = live;
    return 0;
}

static void statement(struct ta_cprint *c, struct ta_buf *b, uint32_t i, const char *indent)
{
    const struct ta_node *n = &c->ir->nodes[i];
    ta_buf_printf(b, "%s%s%s %s = ", indent, c->udecl[i] ? c->L->uniform : "",
                  n->type == TA_T_V ? c->L->tvec : c->L->tfloat, c->name[i]);
    if ((ta_opinfo[n->op].flags & TA_OPF_COMP) && c->L->native) {
        int r = c->L->native(c, b, i);
        if (r < 0 && !c->failed)
            c->failed = r;
    } else {
        char keep[TA_CNAME];
        memcpy(keep, c->name[i], TA_CNAME);
        c->name[i][0] = 0; /* its own expression, not its name */
        expr(c, b, i);
        memcpy(c->name[i], keep, TA_CNAME);
    }
    ta_buf_puts(b, ";\n");
}

static void release(struct ta_cprint *c, unsigned char *live)
{
    free(live);
    free(c->name);
    free(c->udecl);
    c->name = NULL;
    c->udecl = NULL;
}

void ta_cprint_body(struct ta_cprint *c, struct ta_buf *b, const uint32_t *roots,
                    const char *const *rname, int nroots, const char *indent)
{
    unsigned char *live, done[8] = { 0 };
    size_t i;
    int k, j;
    c->ir = &c->x->ir;
    c->argname = NULL;
    if (nroots > 8 || plan(c, roots, nroots, &live) < 0)
        return;
    /* a root's local takes the caller's name */
    for (k = 0; k < nroots; k++) {
        for (j = 0; j < k; j++)
            if (roots[j] == roots[k])
                break;
        if (j == k && !is_leaf(c->ir, roots[k])) {
            snprintf(c->name[roots[k]], TA_CNAME, "%s", rname[k]);
            done[k] = 1;
        }
    }
    for (i = 1; i < c->ir->nnodes; i++)
        if (live[i] && c->name[i][0])
            statement(c, b, (uint32_t)i, indent);
    for (k = 0; k < nroots; k++) {
        const struct ta_node *n = &c->ir->nodes[roots[k]];
        if (done[k])
            continue;
        ta_buf_printf(b, "%s%s %s = ", indent, n->type == TA_T_V ? c->L->tvec : c->L->tfloat,
                      rname[k]);
        expr(c, b, roots[k]);
        ta_buf_puts(b, ";\n");
    }
    release(c, live);
}

void ta_cprint_functions(struct ta_cprint *c, struct ta_buf *b)
{
    int h;
    for (h = 0; h < TA_XF_COUNT; h++) {
        const struct ta_xfn *f = &c->x->fn[h];
        char an[8][TA_CNAME];
        const char *ap[8];
        unsigned char *live;
        uint32_t k;
        size_t i;
        if (!((c->x->used >> h) & 1))
            continue;
        for (k = 0; k < f->nargs && k < 8; k++) {
            ta_names_fresh(c->names, ta_xhelper_arg((enum ta_xhelper)h, k), an[k], TA_CNAME);
            ap[k] = an[k];
        }
        c->ir = &f->ir;
        c->argname = ap;
        if (plan(c, &f->root, 1, &live) < 0)
            return;
        c->name[f->root][0] = 0; /* returned, not stored */
        ta_buf_printf(b, "/* %s */\n%s %s(", ta_xhelper_doc((enum ta_xhelper)h), c->L->tfloat,
                      c->fname[h]);
        for (k = 0; k < f->nargs; k++)
            ta_buf_printf(b, "%s%s %s", k ? c->L->psep : "", c->L->tfloat, an[k]);
        ta_buf_puts(b, ")\n{\n");
        for (i = 1; i < f->ir.nnodes; i++)
            if (live[i] && c->name[i][0])
                statement(c, b, (uint32_t)i, "    ");
        ta_buf_puts(b, "    return ");
        expr(c, b, f->root);
        ta_buf_puts(b, ";\n}\n\n");
        release(c, live);
    }
    c->argname = NULL;
}

void ta_cprint_param_block(struct ta_cprint *c, struct ta_buf *b)
{
    if (!c->p->nparams)
        return;
    ta_buf_puts(b, "/*\n");
    ta_emit_param_lines(c->p, c->names->prefix, " * ", b);
    ta_buf_puts(b, " */\n\n");
}

int ta_cprint_init(struct ta_cprint *c, const struct ta_clang *L, const struct ta_xprog *x,
                   struct ta_names *names)
{
    size_t i;
    int h;
    memset(c, 0, sizeof(*c));
    c->L = L;
    c->x = x;
    c->p = x->src;
    c->names = names;
    for (i = 0; i < TA_OP_COUNT; i++)
        c->tmpl[i] = ta_emitter_tmpl(L->e, (unsigned)i);
    for (i = 0; i < x->src->nparams; i++)
        ta_emit_ident(names->prefix, x->src->params[i].name, c->param[i], TA_CNAME);
    for (h = 0; h < TA_XF_COUNT; h++)
        if ((x->used >> h) & 1)
            ta_names_fresh(names, ta_xhelper_stem((enum ta_xhelper)h), c->fname[h], TA_CNAME);
    return 0;
}
