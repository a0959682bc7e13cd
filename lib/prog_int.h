/*
 * prog_int.h: the program object (shared by lower.c, eval.c and emitters).
 */
#ifndef TA_PROG_INT_H
#define TA_PROG_INT_H

#include "ir.h"
#include "memo.h"
#include "texanim/prog.h"

#define TA_MAX_PARAMS 64

struct ta_prog_param {
    char name[32];
    double def, min, max;
};

/* Evaluation plan: each varying node gets block slots (1 for a float, 3
 * for a vector), reused once the node is dead; uniform nodes read by a
 * varying node get broadcast slots filled once per call. */
struct ta_plan {
    uint32_t *order;    /* varying nodes, in order */
    size_t norder;
    int32_t *slot;      /* per node: first slot, or -1 */
    size_t nslots;      /* block slots (varying) */
    uint32_t *bcast;    /* uniform nodes that need broadcast */
    size_t nbcast;
    int32_t *bslot;     /* per node: first broadcast slot, or -1 */
    size_t nbslots;
    struct ta_eplan *ev; /* what eval precomputes (lib/eval_int.h) */
};

struct ta_prog {
    struct ta_ir ir;
    uint32_t out_color;  /* V */
    uint32_t out_value;  /* F */
    size_t nparams;
    struct ta_prog_param params[TA_MAX_PARAMS];
    struct ta_scene_settings settings;
    int time_folded;
    double folded_ntime;
    struct ta_plan plan;
    struct ta_logger log;
    struct ta_memo *memo; /* shared with the programs folded from this one (memo.h) */
};

/* Builds the evaluation plan of a finished program. */
int ta_prog_plan(struct ta_prog *p);

#endif /* TA_PROG_INT_H */
