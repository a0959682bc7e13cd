/*
 * test_presets.c: every built-in preset loads, evaluates to finite colours
 * over a grid of points at 16 times, changes over time, and (for looping
 * presets) comes back to its first frame.
 */
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

#include <texanim/texanim.h>

enum { G = 24, NP = G * G * 2 };

static void grid(double *x, double *y, double *z)
{
    int i, j, k, n = 0;
    for (k = 0; k < 2; k++)
        for (j = 0; j < G; j++)
            for (i = 0; i < G; i++, n++) {
                x[n] = -1 + (i + 0.5) * 2.0 / G;
                y[n] = -1 + (j + 0.5) * 2.0 / G;
                z[n] = k ? 0.61 : 0;
            }
}

static void test_registry(void **state)
{
    const char *expect[] = { "absorption", "apple", "clouds", "flame", "lava", "lens", "planet",
                             "ripples", "smoke", "whirlpool" };
    size_t i;
    ta_scene *s = NULL;
    struct ta_error err;
    (void)state;
    assert_int_equal(ta_preset_count(), sizeof(expect) / sizeof(expect[0]));
    for (i = 0; i < ta_preset_count(); i++) {
        assert_string_equal(ta_preset_name(i), expect[i]);
        assert_non_null(ta_preset_text(expect[i]));
    }
    assert_null(ta_preset_name(ta_preset_count()));
    assert_null(ta_preset_text("nope"));
    assert_int_equal(ta_scene_load_preset(&s, "nope", NULL, &err), TA_ERR_NOTFOUND);
    assert_null(s);
    assert_int_equal(ta_scene_load_preset(NULL, "flame", NULL, &err), TA_ERR_INVAL);
}

static void test_every_preset(void **state)
{
    static double x[NP], y[NP], z[NP], r[NP], g[NP], b[NP], r0[NP], g0[NP], b0[NP];
    size_t pi;
    (void)state;
    grid(x, y, z);
    for (pi = 0; pi < ta_preset_count(); pi++) {
        const char *name = ta_preset_name(pi);
        struct ta_scene_settings st;
        struct ta_error err;
        ta_scene *s = NULL;
        ta_prog *p = NULL;
        double maxchange = 0;
        int f, i;
        if (ta_scene_load_preset(&s, name, NULL, &err) < 0) {
            print_error("preset %s: %s:%d:%d: %s\n", name, err.file, err.line, err.col, err.msg);
            fail();
        }
        assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
        ta_scene_get_settings(s, &st);
        for (f = 0; f < 16; f++) {
            double t = f / 15.0;
            assert_int_equal(ta_eval(p, t, NP, x, y, z, r, g, b, NULL), 0);
            for (i = 0; i < NP; i++) {
                if (!(isfinite(r[i]) && isfinite(g[i]) && isfinite(b[i]))) {
                    print_error("preset %s: non-finite colour at t %g point %d\n", name, t, i);
                    fail();
                }
                if (f == 0) {
                    r0[i] = r[i];
                    g0[i] = g[i];
                    b0[i] = b[i];
                } else {
                    double d = fabs(r[i] - r0[i]) + fabs(g[i] - g0[i]) + fabs(b[i] - b0[i]);
                    maxchange = d > maxchange ? d : maxchange;
                }
            }
            if (f == 15 && st.loop) {
                /* frame N (ntime 1) equals frame 0 */
                for (i = 0; i < NP; i++) {
                    assert_near(r[i], r0[i], 0);
                    assert_near(g[i], g0[i], 0);
                    assert_near(b[i], b0[i], 0);
                }
            }
        }
        if (st.loop) {
            /* a looping preset changes in between */
            assert_int_equal(ta_eval(p, 0.5, NP, x, y, z, r, g, b, NULL), 0);
            maxchange = 0;
            for (i = 0; i < NP; i++) {
                double d = fabs(r[i] - r0[i]) + fabs(g[i] - g0[i]) + fabs(b[i] - b0[i]);
                maxchange = d > maxchange ? d : maxchange;
            }
        }
        printf("preset %-10s %zu IR nodes, largest colour change %.3f\n", name, ta_prog_size(p),
               maxchange);
        if (!(maxchange > 0.05)) {
            print_error("preset %s does not change over time\n", name);
            fail();
        }
        ta_prog_destroy(&p);
        ta_scene_destroy(&s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_registry),
        cmocka_unit_test(test_every_preset),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
