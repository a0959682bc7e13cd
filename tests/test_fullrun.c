/*
 * test_fullrun.c: one full render and emit through the library, so that the
 * valgrind setup and the sanitizer build check the whole path's memory: a
 * preset loaded, every frame rendered with the scene's camera (double and
 * float), and every backend's every part emitted, exact and native, for
 * the unfolded program and for one folded frame.
 */
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

#include <texanim/texanim.h>

static void run_preset(const char *name)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL, *f = NULL;
    struct ta_error err;
    struct ta_scene_settings st;
    double *rgb;
    float *rgbf;
    size_t b, part;
    int i, mode, emitted = 0;
    assert_int_equal(ta_scene_load_preset(&s, name, NULL, &err), 0);
    ta_scene_get_settings(s, &st);
    st.width = 24;
    st.height = 16;
    st.frames = 3;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    rgb = malloc(sizeof(double) * 3 * st.width * st.height);
    rgbf = malloc(sizeof(float) * 3 * st.width * st.height);
    assert_non_null(rgb);
    assert_non_null(rgbf);
    for (i = 0; i < st.frames; i++) {
        assert_int_equal(ta_render_scene_rows(p, ta_scene_frame_time(s, i), &st, 0, st.height, rgb), 0);
        assert_int_equal(ta_render_rowsf(p, ta_scene_frame_time(s, i), &st.view, st.width, st.height,
                                         0, st.height, rgbf), 0);
    }
    assert_int_equal(ta_prog_fold(&f, p, ta_scene_frame_time(s, 1), &err), 0);
    for (b = 0; b < ta_emitter_count(); b++)
        for (part = 0; part < ta_emitter_part_count(ta_emitter_name(b)); part++)
            for (mode = 0; mode < 2; mode++) {
                struct ta_emit_params ep;
                struct ta_text t;
                int k;
                if (!(ta_emitter_modes(ta_emitter_name(b)) & (1u << (mode ? TA_EMIT_NATIVE
                                                                         : TA_EMIT_EXACT))))
                    continue; /* the backend has no such mode */
                for (k = 0; k < 2; k++) {
                    ta_emit_params_default(&ep);
                    ep.backend = ta_emitter_name(b);
                    ep.part = ta_emitter_part(ep.backend, part)->name;
                    ep.mode = mode ? TA_EMIT_NATIVE : TA_EMIT_EXACT;
                    if (ta_emit(k ? f : p, &ep, &t, &err) == 0) {
                        assert_true(t.len > 0 && strlen(t.data) == t.len);
                        ta_text_free(&t);
                        emitted++;
                    } else {
                        fail_msg("%s %s: %s", ep.backend, ep.part, err.msg);
                    }
                }
            }
    assert_true(emitted >= 12);
    free(rgb);
    free(rgbf);
    ta_prog_destroy(&f);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

static void test_fullrun(void **state)
{
    (void)state;
    run_preset("flame");
    run_preset("planet");
    run_preset("absorption");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fullrun),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
