/*
 * test_limits.c: every resource limit is enforced with a clear error, and
 * deep scenes do not blow up the IR or the emitted code quadratically.
 */
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

#include <texanim/texanim.h>

static void test_limits_enforced(void **state)
{
    ta_scene *s = NULL;
    ta_effect *e;
    struct ta_error err;
    struct ta_scene_settings st;
    double cols[TA_PALETTE_MAX + 1][3];
    char *big;
    int i;
    (void)state;
    memset(cols, 0, sizeof(cols));
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    /* octaves */
    assert_int_equal(ta_scene_add(s, "fbm", &e, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "octaves", TA_MAX_OCTAVES, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "octaves", TA_MAX_OCTAVES + 0.5, &err), TA_ERR_RANGE);
    assert_non_null(strstr(err.msg, "octaves"));
    /* base terms */
    for (i = 1; i < TA_MAX_TERMS; i++)
        assert_int_equal(ta_scene_add(s, "noise", NULL, &err), 0);
    assert_int_equal(ta_scene_add(s, "noise", NULL, &err), TA_ERR_LIMIT);
    assert_non_null(strstr(err.msg, "at most"));
    /* motions and shapes */
    for (i = 0; i < TA_MAX_MOTIONS; i++)
        assert_int_equal(ta_scene_add(s, "helix", NULL, &err), 0);
    assert_int_equal(ta_scene_add(s, "helix", NULL, &err), TA_ERR_LIMIT);
    for (i = 0; i < TA_MAX_SHAPES; i++)
        assert_int_equal(ta_scene_add(s, "scale", NULL, &err), 0);
    assert_int_equal(ta_scene_add(s, "power", NULL, &err), TA_ERR_LIMIT);
    /* palette size */
    assert_int_equal(ta_scene_add(s, "palette", &e, &err), 0);
    assert_int_equal(ta_effect_set_colors(e, "colors", TA_PALETTE_MAX, (const double (*)[3])cols, &err), 0);
    assert_int_equal(ta_effect_set_colors(e, "colors", TA_PALETTE_MAX + 1, (const double (*)[3])cols, &err),
                     TA_ERR_RANGE);
    /* image size and frame count */
    ta_scene_get_settings(s, &st);
    st.width = TA_MAX_IMAGE_SIZE + 1;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), TA_ERR_RANGE);
    st.width = 64;
    st.frames = TA_MAX_FRAMES + 1;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), TA_ERR_RANGE);
    ta_scene_destroy(&s);
    /* scene-file size */
    big = malloc(TA_MAX_SCENE_FILE + 2);
    assert_non_null(big);
    memset(big, ' ', TA_MAX_SCENE_FILE + 1);
    memcpy(big, "texanim: 1\n#", 12);
    big[TA_MAX_SCENE_FILE + 1] = 0;
    assert_int_equal(ta_scene_load_string(&s, big, TA_MAX_SCENE_FILE + 1, "big.yaml", NULL, &err),
                     TA_ERR_LIMIT);
    assert_null(s);
    free(big);
    /* nesting depth of a scene file */
    {
        char deep[4096];
        size_t n = 0;
        n += (size_t)snprintf(deep, sizeof(deep), "texanim: 1\nbase: ");
        for (i = 0; i < 200; i++)
            deep[n++] = '[';
        deep[n] = 0;
        assert_true(ta_scene_load_string(&s, deep, n, "deep.yaml", NULL, &err) < 0);
        assert_null(s);
        assert_true(err.line > 0);
    }
}

/* The IR node count and the emitted code grow linearly with the number of
 * stacked motions and shapes. */
static void test_deep_scene_linear(void **state)
{
    size_t sizes[3][4];
    int depths[3] = { 8, 16, 32 }, d, k;
    (void)state;
    for (d = 0; d < 3; d++) {
        ta_scene *s = NULL;
        ta_prog *p = NULL;
        struct ta_error err;
        const char *be[3] = { "ir", "rsl", "pov" };
        assert_int_equal(ta_scene_create(&s, NULL), 0);
        for (k = 0; k < depths[d]; k++) {
            ta_effect *e;
            assert_int_equal(ta_scene_add(s, k % 2 ? "helix" : "attractor", &e, &err), 0);
            assert_int_equal(ta_effect_set_float(e, k % 2 ? "radius" : "strength", 0.01 * (k + 1), &err), 0);
            assert_int_equal(ta_scene_add(s, "scale", &e, &err), 0);
            assert_int_equal(ta_effect_set_float(e, "factor", 1 + 0.001 * k, &err), 0);
        }
        assert_int_equal(ta_scene_add(s, "fbm", NULL, &err), 0);
        assert_int_equal(ta_scene_add(s, "palette", NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        sizes[d][0] = ta_prog_size(p);
        for (k = 0; k < 3; k++) {
            struct ta_emit_params ep;
            struct ta_text t;
            ta_emit_params_default(&ep);
            ep.backend = be[k];
            assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
            sizes[d][k + 1] = t.len;
            ta_text_free(&t);
        }
        printf("depth %2d: %6zu IR nodes, %8zu bytes IR, %8zu bytes RSL, %8zu bytes SDL\n",
               depths[d], sizes[d][0], sizes[d][1], sizes[d][2], sizes[d][3]);
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
    for (k = 0; k < 4; k++) {
        /* doubling the depth at most a little more than doubles the size */
        assert_true((double)sizes[2][k] < 2.3 * (double)sizes[1][k]);
        assert_true((double)sizes[1][k] < 2.3 * (double)sizes[0][k]);
    }
}

/* An effect switched off (a zero strength or amplitude) leaves no trace:
 * the emitted code equals that of the scene without it, byte for byte. */
static void test_switched_off_leaves_no_trace(void **state)
{
    static const char *const backends[] = { "ir", "rsl", "pov" };
    static const char *const off[][2] = {
        { "perturb", "amplitude" }, { "attractor", "strength" }, { "lens", "strength" },
        { "linear", "speed" }, { "helix", "radius" },
    };
    size_t k, b;
    (void)state;
    for (k = 0; k < sizeof(off) / sizeof(off[0]); k++) {
        ta_scene *s1 = NULL, *s2 = NULL;
        ta_prog *p1 = NULL, *p2 = NULL;
        ta_effect *e;
        struct ta_error err;
        assert_int_equal(ta_scene_create(&s1, NULL), 0);
        assert_int_equal(ta_scene_create(&s2, NULL), 0);
        assert_int_equal(ta_scene_add(s1, off[k][0], &e, &err), 0);
        assert_int_equal(ta_effect_set_float(e, off[k][1], 0, &err), 0);
        if (!strcmp(off[k][0], "helix"))
            assert_int_equal(ta_effect_set_float(e, "rise", 0, &err), 0);
        assert_int_equal(ta_scene_add(s1, "fbm", NULL, &err), 0);
        assert_int_equal(ta_scene_add(s2, "fbm", NULL, &err), 0);
        assert_int_equal(ta_scene_add(s1, "palette", NULL, &err), 0);
        assert_int_equal(ta_scene_add(s2, "palette", NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p1, s1, NULL, &err), 0);
        assert_int_equal(ta_prog_create(&p2, s2, NULL, &err), 0);
        for (b = 0; b < 3; b++) {
            struct ta_emit_params ep;
            struct ta_text t1, t2;
            ta_emit_params_default(&ep);
            ep.backend = backends[b];
            assert_int_equal(ta_emit(p1, &ep, &t1, &err), 0);
            assert_int_equal(ta_emit(p2, &ep, &t2, &err), 0);
            if (t1.len != t2.len || memcmp(t1.data, t2.data, t1.len)) {
                print_error("%s with %s 0 leaves a trace in the %s code\n", off[k][0], off[k][1],
                            backends[b]);
                fail();
            }
            ta_text_free(&t1);
            ta_text_free(&t2);
        }
        ta_prog_destroy(&p1);
        ta_prog_destroy(&p2);
        ta_scene_destroy(&s1);
        ta_scene_destroy(&s2);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_limits_enforced),
        cmocka_unit_test(test_deep_scene_linear),
        cmocka_unit_test(test_switched_off_leaves_no_trace),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
