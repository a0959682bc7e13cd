/*
 * test_prog.h: programs built directly on the IR, for the tests that check
 * one op at a time (include after test_common.h; needs lib/ on the path).
 */
#ifndef TA_TEST_PROG_H
#define TA_TEST_PROG_H

#include <stdlib.h>

#include "ir.h"
#include "prog_int.h"

static inline struct ta_prog *prog_new(void)
{
    struct ta_prog *p = calloc(1, sizeof(*p));
    assert_non_null(p);
    assert_int_equal(ta_ir_init(&p->ir), 0);
    ta_scene_settings_default(&p->settings);
    return p;
}

static inline void prog_finish(struct ta_prog *p, uint32_t color, uint32_t value)
{
    assert_int_equal(p->ir.failed, 0);
    assert_true(color != 0 && value != 0);
    p->out_color = color;
    p->out_value = value;
    assert_int_equal(ta_prog_plan(p), 0);
}

#endif /* TA_TEST_PROG_H */
