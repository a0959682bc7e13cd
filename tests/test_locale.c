/*
 * test_locale.c: output does not depend on the C locale. A program that
 * sets a comma-decimal locale (de_DE.UTF-8) gets the same scene, the same
 * emitted bytes and the same values as one in the "C" locale; and the same
 * scene gives identical code and values run after run. Without the
 * de_DE.UTF-8 locale the test is skipped (exit 77) once the run-after-run
 * check has passed, or fails with TA_REQUIRE=locale (tests/test_common.h).
 */
#include <locale.h>
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

#include <texanim/texanim.h>


/* Everything a preset produces, concatenated: every backend's every part,
 * exact and native, and the colours at a few points. */
static char *produce(const char *preset, size_t *len)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_error err;
    size_t cap = 1 << 16, n = 0, b, k;
    char *all = malloc(cap);
    int mode;
    assert_non_null(all);
    assert_int_equal(ta_scene_load_preset(&s, preset, NULL, &err), 0);
    assert_int_equal(ta_prog_create(&p, s, NULL, &err), 0);
    for (b = 0; b < ta_emitter_count(); b++)
        for (k = 0; k < ta_emitter_part_count(ta_emitter_name(b)); k++)
            for (mode = 0; mode < 2; mode++) {
                struct ta_emit_params ep;
                struct ta_text t;
                ta_emit_params_default(&ep);
                ep.backend = ta_emitter_name(b);
                ep.part = ta_emitter_part(ep.backend, k)->name;
                ep.mode = mode ? TA_EMIT_NATIVE : TA_EMIT_EXACT;
                ep.frames = 3;
                if (ta_emit(p, &ep, &t, &err) < 0)
                    continue;
                while (n + t.len + 1 > cap) {
                    cap *= 2;
                    all = realloc(all, cap);
                    assert_non_null(all);
                }
                memcpy(all + n, t.data, t.len);
                n += t.len;
                ta_text_free(&t);
            }
    {
        double x[4] = { -0.3, 0.1, 0.7, 0.2 }, y[4] = { 0.4, -0.8, 0.2, 0.9 }, z[4] = { 0, 0, 0.3, -0.1 };
        double r[4], g[4], bl[4];
        assert_int_equal(ta_eval(p, 0.37, 4, x, y, z, r, g, bl, NULL), 0);
        while (n + sizeof(r) * 3 > cap) {
            cap *= 2;
            all = realloc(all, cap);
            assert_non_null(all);
        }
        memcpy(all + n, r, sizeof(r));
        memcpy(all + n + sizeof(r), g, sizeof(g));
        memcpy(all + n + 2 * sizeof(r), bl, sizeof(bl));
        n += 3 * sizeof(r);
    }
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    *len = n;
    return all;
}

/* The same scene gives the same bytes and values run after run. */
static void test_repeatable(void **state)
{
    size_t i;
    (void)state;
    setlocale(LC_ALL, "C");
    for (i = 0; i < ta_preset_count(); i++) {
        size_t la, lb;
        char *a = produce(ta_preset_name(i), &la), *b = produce(ta_preset_name(i), &lb);
        assert_int_equal(la, lb);
        assert_memory_equal(a, b, la);
        free(a);
        free(b);
    }
}

/* The same in de_DE.UTF-8 as in "C". */
static void test_locale_independent(void **state)
{
    size_t i;
    (void)state;
    for (i = 0; i < ta_preset_count(); i++) {
        const char *name = ta_preset_name(i);
        size_t la, lc;
        char *a, *c;
        setlocale(LC_ALL, "C");
        a = produce(name, &la);
        assert_non_null(setlocale(LC_ALL, "de_DE.UTF-8"));
        {
            char buf[32];
            snprintf(buf, sizeof(buf), "%.1f", 0.5);
            assert_string_equal(buf, "0,5"); /* the locale really is comma-decimal */
        }
        c = produce(name, &lc);
        setlocale(LC_ALL, "C");
        if (lc != la || memcmp(a, c, la)) {
            print_error("preset %s: output differs under de_DE.UTF-8\n", name);
            fail();
        }
        free(a);
        free(c);
    }
}

/* A scene file with decimals loads the same in a comma-decimal locale. */
static void test_loader_locale(void **state)
{
    static const char text[] = "texanim: 1\nbase:\n  - fbm: {scale: 2.5, gain: 0.25}\n";
    ta_scene *s = NULL;
    struct ta_error err;
    double v;
    (void)state;
    assert_non_null(setlocale(LC_ALL, "de_DE.UTF-8"));
    assert_int_equal(ta_scene_load_string(&s, text, sizeof(text) - 1, "t.yaml", NULL, &err), 0);
    setlocale(LC_ALL, "C");
    assert_int_equal(ta_effect_get_float(ta_scene_get(s, TA_EFFECT_BASE, 0), "scale", &v), 0);
    assert_true(v == 2.5);
    assert_int_equal(ta_effect_get_float(ta_scene_get(s, TA_EFFECT_BASE, 0), "gain", &v), 0);
    assert_true(v == 0.25);
    ta_scene_destroy(&s);
}

/* The first group needs no locale; the second needs de_DE.UTF-8 and,
 * when it is not installed, makes the test exit 77 (skipped) or 1
 * (TA_REQUIRE=locale) after the first group passed. */
int main(void)
{
    const struct CMUnitTest c_tests[] = {
        cmocka_unit_test(test_repeatable),
    };
    const struct CMUnitTest de_tests[] = {
        cmocka_unit_test(test_locale_independent),
        cmocka_unit_test(test_loader_locale),
    };
    int failed = cmocka_run_group_tests_name("C locale", c_tests, NULL, NULL), need;
    need = test_require("locale", test_have_locale("de_DE.UTF-8"));
    if (need)
        return failed ? 1 : need;
    failed += cmocka_run_group_tests_name("de_DE.UTF-8", de_tests, NULL, NULL);
    return failed ? 1 : 0;
}
