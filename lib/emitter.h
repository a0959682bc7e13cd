/*
 * emitter.h: the interface every backend fills (backends/<name>.c) and
 * the registry (backends/registry.c).
 */
#ifndef TA_EMITTER_H
#define TA_EMITTER_H

#include "buf.h"
#include "prog_int.h"
#include "texanim/emit.h"

/* What ta_emit() hands a backend after validating the request. */
struct ta_emit_req {
    const struct ta_prog *p;
    const struct ta_emit_params *ep;
    int part;              /* index into the backend's parts */
    unsigned opts;         /* bit k: the backend's option k was given */
    int native;            /* ep->mode == TA_EMIT_NATIVE */
    struct ta_names *names;
    struct ta_error *err;
};

/* A language's own template for one op, over a shared table. */
struct ta_tmpl_over {
    unsigned op;
    const char *fmt;
};

struct ta_emitter {
    const char *name;
    const char *ext;               /* main output's file extension */
    const char *const *reserved;   /* NULL-terminated words no identifier may equal */
    int single_precision;          /* the target evaluates in 32-bit floats */
    unsigned modes;                /* bit per enum ta_emit_mode */
    const struct ta_emit_part_info *parts;
    size_t nparts;
    const struct ta_emit_option_info *options;
    size_t noptions;
    /* Per-op templates (NULL for the text dump), with the language's
     * overrides of a shared table: every primitive op of lib/ops.h has one
     * (tests/test_expand.c checks). */
    const char *const *tmpl;
    const struct ta_tmpl_over *over;
    size_t nover;
    /* Prints the requested part into `out`. */
    int (*emit)(const struct ta_emit_req *rq, struct ta_buf *out);
};

/* The template of `op`: the override, else the table's entry (NULL: none). */
const char *ta_emitter_tmpl(const struct ta_emitter *e, unsigned op);

/* The identifier of an exposed parameter: PREFIX_NAME, and a trailing '_'
 * when NAME has no '_' (generated names never hold one after the prefix's
 * nor end in one). */
void ta_emit_ident(const char *prefix, const char *name, char *out, size_t size);

/* The header lines that list the exposed parameters, each starting with
 * `lead` (e.g. " * " or "// "); nothing when there are none. */
void ta_emit_param_lines(const struct ta_prog *p, const char *prefix, const char *lead,
                         struct ta_buf *b);

/* Whether the request has option `name` of its backend. */
int ta_emit_has(const struct ta_emitter *e, const struct ta_emit_req *rq, const char *name);

extern const struct ta_emitter *const ta_emitters[];
extern const size_t ta_nemitters;

#endif /* TA_EMITTER_H */
