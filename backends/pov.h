/*
 * pov.h: the POV-Ray backend's shared state: backends/pov.c (the
 * descriptor, the scene, the INI) and backends/pov_func.c (the texture as
 * SDL functions).
 */
#ifndef TA_POV_H
#define TA_POV_H

#include "emitter.h"
#include "expand.h"

#define POV_NAME 48

struct pov {
    const struct ta_prog *p;
    const struct ta_emit_params *ep;
    struct ta_names *names;
    struct ta_error *err;
    int native, clock, splines;
    int colormap;                  /* option color-map */
    int failed;                    /* sticky TA_ERR_* */
    /* "#declare" for what the include declares once (the noise helpers),
     * "#local" inside its macro (everything that reads the time or an
     * exposed parameter) */
    const char *decl;
    char tname[POV_NAME];          /* the macro's time parameter */
    struct ta_xprog x;             /* the expanded program */
    const struct ta_ir *ir;        /* the IR being printed: x.ir or a helper's */
    unsigned char *live;           /* per node of x.ir: reaches an output */
    char (*uname)[POV_NAME];       /* per node of x.ir: its #declare'd name */
    char fname[TA_XF_COUNT][POV_NAME];
    char pool[64][POV_NAME];       /* stage parameter names */
    /* per node of x.ir: read by several outputs, so its own function of
     * (x, y, z) that their chains call (the function's name, or "") */
    char (*shared)[POV_NAME];
};

int pov_fail(struct pov *P, int code, const char *msg);
/* A literal: negative ones (and -0) parenthesised; non-finite ones fail. */
void pov_lit(struct pov *P, struct ta_buf *b, double v);
/* Whether the texture reads the time. */
int pov_uses_time(const struct pov *P);
/* Expands the program and marks what the outputs read. */
int pov_prepare(struct pov *P);
/* The include text: the guard, the noise helpers, the macro
 * PREFIX__at(T, K) and the public macros (backends/pov_func.c). */
int pov_include(struct pov *P, struct ta_buf *b);
/* Wraps the lines of b from `from` on at token boundaries (backends/pov.c). */
void pov_wrap(struct ta_buf *b, size_t from);
#define POV_WRAP 120

extern const char *const ta_pov_tmpl[];

/* The current IR's node id and its argument k. */
static inline const struct ta_node *N(const struct pov *P, uint32_t id)
{
    return &P->ir->nodes[id];
}

static inline uint32_t A(const struct pov *P, uint32_t id, uint32_t k)
{
    return ta_ir_args(P->ir, N(P, id))[k];
}

/* A varying leaf: the point's components (x, y, z) or a helper's argument. */
static inline int is_point(const struct pov *P, uint32_t id)
{
    const struct ta_node *n = N(P, id);
    if (n->op == TA_OP_ARG)
        return 1;
    return (n->op == TA_OP_VX || n->op == TA_OP_VY || n->op == TA_OP_VZ) &&
           N(P, A(P, id, 0))->op == TA_OP_P;
}

/* A value of the main program that is its own function, called with the
 * point from the first stage of the chain computing `self`. */
static inline int is_call(const struct pov *P, uint32_t id, uint32_t self)
{
    return P->ir == &P->x.ir && id != self && P->shared[id][0];
}

static inline const char *point_name(const struct pov *P, uint32_t id)
{
    static const char *const xyz[3] = { "x", "y", "z" };
    return xyz[N(P, id)->op - TA_OP_VX];
}

/* Expression context: how the current stage names its parameters. */
struct pov_ectx {
    const char **pname;          /* per node: the parameter name in this stage, or NULL */
    const unsigned char *mat;
    int fn;                      /* 1 inside a function body (guards constant divisors) */
    uint32_t self;               /* the value the chain computes */
};

/* The text of a uniform value: a literal, the time, a parameter or its
 * #declare'd name. */
void pov_uref(struct pov *P, struct ta_buf *b, uint32_t id);
/* A node's expression through its template, its arguments named as the
 * stage of `c` names them or expanded. */
void pov_expr(struct pov *P, struct ta_buf *b, uint32_t id, const struct pov_ectx *c);
/* The chain of functions computing `root` of the current IR (P->ir),
 * entered as `entry`: x, y, z are its point (or, nargs > 0, a helper's
 * arguments in order). With marks (a helper's layers, struct ta_xfn),
 * the marked values are the ones passed between stages; without, the
 * planner chooses them. backends/pov_chain.c. */
int pov_chain(struct pov *P, struct ta_buf *out, uint32_t root, const char *entry,
              uint32_t nargs, const uint32_t *marks, size_t nmarks);

#endif /* TA_POV_H */
