/*
 * test_locale.c: output does not depend on the C locale. A program that
 * sets a comma-decimal locale (de_DE.UTF-8) gets the same scene, the same
 * emitted bytes and the same values as one in the "C" locale; and the same
 * scene gives identical code and values run after run.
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

static void test_locale_independent(void **state)
{
    size_t i;
    (void)state;
    for (i = 0; i < ta_preset_count(); i++) {
        const char *name = ta_preset_name(i);
        size_t la, lb, lc;
        char *a, *b, *c;
        setlocale(LC_ALL, "C");
        a = produce(name, &la);
        b = produce(name, &lb);
        assert_int_equal(la, lb);
        assert_memory_equal(a, b, la); /* run after run */
        if (!setlocale(LC_ALL, "de_DE.UTF-8")) {
            free(a);
            free(b);
            setlocale(LC_ALL, "C");
            skip(); /* the locale is not installed (CI installs it) */
        }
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
        free(b);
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
    if (!setlocale(LC_ALL, "de_DE.UTF-8"))
        skip();
    assert_int_equal(ta_scene_load_string(&s, text, sizeof(text) - 1, "t.yaml", NULL, &err), 0);
    setlocale(LC_ALL, "C");
    assert_int_equal(ta_effect_get_float(ta_scene_get(s, TA_EFFECT_BASE, 0), "scale", &v), 0);
    assert_true(v == 2.5);
    assert_int_equal(ta_effect_get_float(ta_scene_get(s, TA_EFFECT_BASE, 0), "gain", &v), 0);
    assert_true(v == 0.25);
    ta_scene_destroy(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_locale_independent),
        cmocka_unit_test(test_loader_locale),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
