/*
 * emitter.h: the interface every backend fills (backends/<name>.c) and
 * the registry (backends/registry.c).
 */
#ifndef TA_EMITTER_H
#define TA_EMITTER_H

#include "buf.h"
#include "prog_int.h"
#include "texanim/emit.h"

struct ta_emitter {
    const char *name;
    const char *ext;               /* main output's file extension */
    const char *const *reserved;   /* NULL-terminated words no identifier may equal */
    int single_precision;          /* the target evaluates in 32-bit floats */
    /* Prints the program; `names` is initialised with the caller's prefix. */
    int (*emit)(const struct ta_prog *p, const struct ta_emit_params *ep,
                struct ta_names *names, struct ta_buf *out, struct ta_error *err);
};

extern const struct ta_emitter *const ta_emitters[];
extern const size_t ta_nemitters;

#endif /* TA_EMITTER_H */
