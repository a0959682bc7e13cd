/*
 * cfamily.h: printing expanded programs in a C-like shading language
 * (RenderMan SL today; OSL and GLSL share it), from one table of op
 * templates with each language's overrides.
 *
 * Templates: %0..%9 are the arguments, %*N the arguments from N on joined
 * by ", ", %f the function a CALL names. Binary operators are written with
 * a space on each side and a unary minus directly before its operand; the
 * printer derives from that where an argument needs parentheses, so that
 * the language evaluates exactly the IR's operations in the IR's order.
 * An argument that a template reads twice is always a named local.
 *
 * Output: one statement per value that is read more than once (or that
 * would make a long expression), everything else inlined; helper
 * functions with one return each, callees first.
 */
#ifndef TA_CFAMILY_H
#define TA_CFAMILY_H

#include "emitter.h"
#include "expand.h"

#define TA_CNAME 48

struct ta_cprint;

struct ta_clang {
    const struct ta_emitter *e;  /* its templates (ta_emitter_tmpl) and name */
    const char *tfloat, *tvec;   /* type names */
    const char *uniform;         /* keyword of uniform locals ("uniform "), or NULL */
    const char *psep;            /* between function parameters: "; " or ", " */
    int flat_vsel;               /* a vector select's arms are never vector selects
                                  * themselves (Aqsis evaluates nested ?: of points
                                  * wrongly: tests/aqsis.sh) */
    int float_lits;              /* literals always carry a '.' or an exponent (GLSL ES
                                  * has no implicit int to float conversion; OSL's
                                  * 1 / 2 is an integer division) */
    int flat_knots;              /* the knots of a kept spline are locals or
                                  * constants (Aqsis 1.8.4 reports "Accessing
                                  * float as point" for a spline() call with
                                  * four or more computed knots) */
    /* Prints a kept composite op (native mode) as a statement's expression;
     * returns TA_ERR_UNSUPPORTED when the language has no such op. */
    int (*native)(struct ta_cprint *c, struct ta_buf *b, uint32_t id);
};

extern const char *const ta_cfamily_tmpl[];

struct ta_cprint {
    const struct ta_clang *L;
    const char *tmpl[TA_OP_COUNT];
    const struct ta_xprog *x;
    struct ta_names *names;
    const struct ta_prog *p;
    int failed;               /* sticky TA_ERR_* */
    char pname[TA_CNAME];     /* the texture point P */
    char param[TA_MAX_PARAMS][TA_CNAME];
    char fname[TA_XF_COUNT][TA_CNAME];
    /* the IR being printed */
    const struct ta_ir *ir;
    char (*name)[TA_CNAME];   /* per node: its local's name ("" inline) */
    const char *(*argname);   /* per ARG index inside a function */
    unsigned char *udecl;
};

/* Prepares printing `x` (names: the point PREFIX_P, the parameters). */
int ta_cprint_init(struct ta_cprint *c, const struct ta_clang *L, const struct ta_xprog *x,
                   struct ta_names *names);
/* A comment listing the exposed parameters (identifier, default, range);
 * nothing when there are none. */
void ta_cprint_param_block(struct ta_cprint *c, struct ta_buf *b);
/* The helper functions the program calls, callees first. */
void ta_cprint_functions(struct ta_cprint *c, struct ta_buf *b);
/* Statements (each line starting with `indent`) that compute the roots
 * into locals named rname[k] of the roots' types. */
void ta_cprint_body(struct ta_cprint *c, struct ta_buf *b, const uint32_t *roots,
                    const char *const *rname, int nroots, const char *indent);
/* A literal in the language (negative ones parenthesised). */
void ta_cprint_lit(const struct ta_clang *L, struct ta_buf *b, double v);
/* An argument as an atom: a name, a literal or a parenthesised expression. */
void ta_cprint_atom(struct ta_cprint *c, struct ta_buf *b, uint32_t id);

#endif /* TA_CFAMILY_H */
