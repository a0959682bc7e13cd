/*
 * fy_util.h: libfyaml pieces shared by the loader (lib/loader.c) and the
 * preview's in-place edits (tools/preview/yedit.c): a quiet diag that
 * collects its reports, and where libfyaml says a node starts. Header
 * only: the library exports no libfyaml helpers.
 */
#ifndef TA_FY_UTIL_H
#define TA_FY_UTIL_H

#include <stdbool.h>
#include <stddef.h>

#include <libfyaml.h>

/* A diag that prints nothing itself (each message goes to output_fn with
 * user) and collects its errors, for ta_fy_report_pos(); NULL when out of
 * memory. */
static inline struct fy_diag *ta_fy_diag_create(void (*output_fn)(struct fy_diag *, void *,
                                                                  const char *, size_t),
                                                void *user)
{
    struct fy_diag_cfg dc;
    struct fy_diag *d;
    fy_diag_cfg_default(&dc);
    dc.fp = NULL;
    dc.output_fn = output_fn;
    dc.user = user;
    dc.level = FYET_ERROR;
    dc.colorize = false;
    dc.show_source = false;
    dc.show_position = false;
    dc.show_type = false;
    dc.show_module = false;
    d = fy_diag_create(&dc);
    if (d)
        fy_diag_set_collect_errors(d, true);
    return d;
}

/* The 1-based line:col of a collection node's first token ('[', '{', '-'
 * or its first key), from a report about the node that `diag` (collecting
 * its errors) records: libfyaml has no direct call for it. 1 with *line
 * and *col set, or 0 when the report carries no position (libfyaml gives
 * none for a block mapping whose only value is empty). */
static inline int ta_fy_report_pos(struct fy_diag *diag, struct fy_node *n, int *line, int *col)
{
    struct fy_diag_error *e, *last = NULL;
    void *it = NULL;
    size_t before = 0, after = 0;
    while ((e = fy_diag_errors_iterate(diag, &it)) != NULL)
        before++;
    fy_diag_node_report(diag, n, FYET_ERROR, "position");
    it = NULL;
    while ((e = fy_diag_errors_iterate(diag, &it)) != NULL) {
        after++;
        last = e;
    }
    if (after > before && last && last->line > 0 && last->column > 0) {
        *line = last->line;
        *col = last->column;
        return 1;
    }
    return 0;
}

#endif /* TA_FY_UTIL_H */
