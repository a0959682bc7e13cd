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
    int failed;                    /* sticky TA_ERR_* */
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
/* The include text: the texture's functions, pigment and normal. */
int pov_include(struct pov *P, struct ta_buf *b);

extern const char *const ta_pov_tmpl[];

#endif /* TA_POV_H */
