/*
 * test_presets.c: every built-in preset loads, evaluates to finite colours
 * over a grid of points at 16 times, changes over time, and (for looping
 * presets) comes back to its first frame; and the paper's five figures
 * keep what makes each that figure (the effect tree of the loaded preset
 * and what the program computes), so that a change cannot quietly turn one
 * into another texture.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_common.h"
#include "effect.h"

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

/* ---- the paper's figures ------------------------------------------------- */

static ta_scene *preset(const char *name)
{
    struct ta_error err;
    ta_scene *s = NULL;
    if (ta_scene_load_preset(&s, name, NULL, &err) < 0) {
        print_error("preset %s: %s\n", name, err.msg);
        fail();
    }
    return s;
}

static ta_prog *prog(const ta_scene *s)
{
    struct ta_error err;
    ta_prog *p = NULL;
    if (ta_prog_create(&p, s, NULL, &err) < 0) {
        print_error("ta_prog_create: %s\n", err.msg);
        fail();
    }
    return p;
}

/* The only effect (index i) of a kind, checked by name. */
static const struct ta_effect *fx(const ta_scene *s, enum ta_effect_kind kind, size_t i,
                                  const char *name)
{
    const struct ta_effect *e = ta_scene_get(s, kind, i);
    assert_non_null(e);
    assert_string_equal(e->def->info.name, name);
    return e;
}

static const struct ta_pvalue *pv(const struct ta_effect *e, const char *key)
{
    int i = ta_effect_param_index(e->def, key);
    assert_true(i >= 0);
    return &e->values[i];
}

/* No parameter of e is bound to time, except those named in `except`
 * (NULL-terminated). */
static void unbound_except(const struct ta_effect *e, const char *const *except)
{
    size_t i, k;
    for (i = 0; i < e->def->info.nparams; i++) {
        int allowed = 0;
        for (k = 0; except && except[k]; k++)
            allowed |= !strcmp(except[k], e->def->info.params[i].key);
        if (!allowed && e->values[i].bound) {
            print_error("%s.%s is bound to time\n", e->def->info.name, e->def->info.params[i].key);
            fail();
        }
    }
}

/* Fig. 4, absorption: "the only thing changing is the colour palette of 10
 * colours". No motion and no shape; the base textures' parameters are
 * constant; the value is the same at every time, bit for bit, while the
 * colour changes; the colour map runs between two palettes of 10 colours. */
static void test_fig4_absorption(void **state)
{
    static double x[NP], y[NP], z[NP], r[NP], g[NP], b[NP], v[NP], v0[NP], r0[NP];
    ta_scene *s = preset("absorption");
    const struct ta_effect *c;
    ta_prog *p;
    double change = 0;
    size_t i;
    int f;
    (void)state;
    assert_int_equal(ta_scene_count(s, TA_EFFECT_MOTION), 0);
    assert_int_equal(ta_scene_count(s, TA_EFFECT_SHAPE), 0);
    for (i = 0; i < ta_scene_count(s, TA_EFFECT_BASE); i++)
        unbound_except(ta_scene_get(s, TA_EFFECT_BASE, i), NULL);
    c = fx(s, TA_EFFECT_COLOR, 0, "palettes");
    assert_int_equal(pv(c, "palette1")->ncolors, 10);
    assert_int_equal(pv(c, "palette2")->ncolors, 10);
    assert_int_equal(pv(c, "palette3")->ncolors, 0);
    p = prog(s);
    grid(x, y, z);
    for (f = 0; f < 16; f++) {
        assert_int_equal(ta_eval(p, f / 15.0, NP, x, y, z, r, g, b, v), 0);
        for (i = 0; i < NP; i++) {
            if (f == 0) {
                v0[i] = v[i];
                r0[i] = r[i];
                continue;
            }
            assert_memory_equal(&v[i], &v0[i], sizeof(double));
            change = fmax(change, fabs(r[i] - r0[i]));
        }
    }
    assert_true(change > 0.1);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

/* Fig. 5, apple: "linear interpolation between colour palettes of four
 * colours only". Palettes of 4 colours (three: green, yellow, red), mixed
 * (not smoothstepped or splined) over time with identity time functions
 * and interp linear within a palette; the value does not depend on time;
 * so the colour at a point is linear in ntime on each half:
 * c(1/8) = (c(0) + c(1/4)) / 2 and c(5/8) = (c(1/2) + c(3/4)) / 2. */
static void test_fig5_apple(void **state)
{
    static double x[NP], y[NP], z[NP], r[5][NP], g[5][NP], b[5][NP], v[5][NP];
    static const double ts[5] = { 0, 0.125, 0.25, 0.5, 0.625 };
    ta_scene *s = preset("apple");
    const struct ta_effect *c;
    ta_prog *p;
    size_t i, k;
    (void)state;
    assert_int_equal(ta_scene_count(s, TA_EFFECT_MOTION), 0);
    for (i = 0; i < ta_scene_count(s, TA_EFFECT_BASE); i++)
        unbound_except(ta_scene_get(s, TA_EFFECT_BASE, i), NULL);
    for (i = 0; i < ta_scene_count(s, TA_EFFECT_SHAPE); i++)
        unbound_except(ta_scene_get(s, TA_EFFECT_SHAPE, i), NULL);
    c = fx(s, TA_EFFECT_COLOR, 0, "palettes");
    for (k = 1; k <= 3; k++) {
        char key[16];
        snprintf(key, sizeof(key), "palette%zu", k);
        assert_int_equal(pv(c, key)->ncolors, 4);
    }
    assert_int_equal(pv(c, "palette4")->ncolors, 0);
    assert_near(pv(c, "between")->v[0], 0, 0); /* mix */
    assert_near(pv(c, "interp")->v[0], 1, 0);  /* linear */
    assert_int_equal(pv(c, "functions")->nlist, 0);
    assert_int_equal(pv(c, "weights")->nlist, 0);
    p = prog(s);
    grid(x, y, z);
    for (k = 0; k < 5; k++)
        assert_int_equal(ta_eval(p, ts[k], NP, x, y, z, r[k], g[k], b[k], v[k]), 0);
    for (i = 0; i < NP; i++) {
        assert_memory_equal(&v[0][i], &v[4][i], sizeof(double));
        assert_near(r[1][i], 0.5 * (r[0][i] + r[2][i]), 1e-12);
        assert_near(g[1][i], 0.5 * (g[0][i] + g[2][i]), 1e-12);
        assert_near(b[1][i], 0.5 * (b[0][i] + b[2][i]), 1e-12);
    }
    /* the second half runs from c(1/2) to c(1): c(5/8) = 3/4 c(1/2) + 1/4 c(1) */
    {
        static double r1[NP], g1[NP], b1[NP];
        assert_int_equal(ta_eval(p, 1, NP, x, y, z, r1, g1, b1, NULL), 0);
        for (i = 0; i < NP; i++) {
            assert_near(r[4][i], 0.75 * r[3][i] + 0.25 * r1[i], 1e-12);
            assert_near(g[4][i], 0.75 * g[3][i] + 0.25 * g1[i], 1e-12);
            assert_near(b[4][i], 0.75 * b[3][i] + 0.25 * b1[i], 1e-12);
        }
    }
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

/* Fig. 3, planet: "two quantities are being regulated": the amplitude
 * multiplier of the fractal loop (terrain.gain) increases linearly, 0.5 +
 * 0.2 ntime, and the altitude is evened out by a quadratic time function,
 * 2.5 (1 - ntime^2/2). Nothing else changes over time: no motion, every
 * other parameter constant, a fixed palette; the octave count stays a
 * constant (no open octaves after lowering). */
static void test_fig3_planet(void **state)
{
    static const char *const regulated[] = { "gain", "altitude", NULL };
    ta_scene *s = preset("planet");
    const struct ta_effect *t;
    const struct ta_pvalue *gain, *alt;
    struct ta_prog_stats st;
    ta_prog *p;
    (void)state;
    assert_int_equal(ta_scene_count(s, TA_EFFECT_MOTION), 0);
    assert_int_equal(ta_scene_count(s, TA_EFFECT_SHAPE), 0);
    assert_int_equal(ta_scene_count(s, TA_EFFECT_BASE), 1);
    t = fx(s, TA_EFFECT_BASE, 0, "terrain");
    unbound_except(t, regulated);
    gain = pv(t, "gain");
    alt = pv(t, "altitude");
    assert_true(gain->bound);
    assert_near(gain->bind.a, 0.5, 0);
    assert_near(gain->bind.b, 0.2, 0);
    assert_int_equal(gain->bind.f.kind, TA_TIMEFN_IDENTITY);
    assert_true(alt->bound);
    assert_near(alt->bind.a, 2.5, 0);
    assert_near(alt->bind.b, -1.25, 0);
    assert_int_equal(alt->bind.f.kind, TA_TIMEFN_POWER);
    assert_near(alt->bind.f.p, 2, 0);
    fx(s, TA_EFFECT_COLOR, 0, "palette");
    p = prog(s);
    assert_int_equal(ta_prog_uses_time(p), 1);
    assert_int_equal(ta_prog_stats(p, &st), 0);
    assert_int_equal(st.open_octaves, 0);
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
}

/* Fig. 1, flame: points moved along a vertical cycloid (three periods, the
 * paper's sample), then perturbed. With the perturbation at amplitude 0
 * and the flame's envelope not anchored to the unmoved point, the value at P and ntime t is the value of the same scene without the
 * path (radii and rise 0) at P minus the cycloid's offset written out:
 * a = (0,-1,0), e1 = (1,0,0), e2 = a x e1 = (0,0,1),
 *     P' = P - (rx (1 - k cos w) e1 + ry (phase_y - k sin w) e2 - rise t a),
 * w = 2 pi periods t. */
static void test_fig1_flame(void **state)
{
    static double x[NP], y[NP], z[NP], x2[NP], y2[NP], z2[NP], v[NP], v2[NP];
    ta_scene *s = preset("flame"), *still = preset("flame");
    const struct ta_effect *cy;
    double rx, ry, k, ph, rise, periods, maxd = 0;
    ta_prog *p, *q;
    size_t i;
    int f;
    (void)state;
    assert_int_equal(ta_scene_count(s, TA_EFFECT_MOTION), 2);
    cy = fx(s, TA_EFFECT_MOTION, 0, "cycloid");
    fx(s, TA_EFFECT_MOTION, 1, "perturb");
    fx(s, TA_EFFECT_BASE, 0, "flame");
    unbound_except(cy, NULL);
    assert_near(pv(cy, "periods")->v[0], 3, 0);
    assert_near(pv(cy, "axis")->v[0], 0, 0);
    assert_near(pv(cy, "axis")->v[1], -1, 0);
    assert_near(pv(cy, "axis")->v[2], 0, 0);
    periods = pv(cy, "periods")->v[0];
    rx = pv(cy, "radius_x")->v[0];
    ry = pv(cy, "radius_y")->v[0];
    k = pv(cy, "k")->v[0];
    ph = pv(cy, "phase_y")->v[0];
    rise = pv(cy, "rise")->v[0];
    assert_true(rise > 0 && rx > 0 && k > 0);
    assert_int_equal(ta_effect_set_float(ta_scene_get(s, TA_EFFECT_MOTION, 1), "amplitude", 0, NULL), 0);
    assert_int_equal(ta_effect_set_float(ta_scene_get(still, TA_EFFECT_MOTION, 1), "amplitude", 0, NULL), 0);
    assert_int_equal(ta_effect_set_float(ta_scene_get(still, TA_EFFECT_MOTION, 0), "radius_x", 0, NULL), 0);
    assert_int_equal(ta_effect_set_float(ta_scene_get(still, TA_EFFECT_MOTION, 0), "radius_y", 0, NULL), 0);
    assert_int_equal(ta_effect_set_float(ta_scene_get(still, TA_EFFECT_MOTION, 0), "rise", 0, NULL), 0);
    assert_int_equal(ta_effect_set_int(ta_scene_get(s, TA_EFFECT_BASE, 0), "anchored", 0, NULL), 0);
    assert_int_equal(ta_effect_set_int(ta_scene_get(still, TA_EFFECT_BASE, 0), "anchored", 0, NULL), 0);
    p = prog(s);
    q = prog(still);
    grid(x, y, z);
    for (f = 0; f < 8; f++) {
        double t = f / 7.0, w = 2 * 3.141592653589793 * periods * t;
        for (i = 0; i < NP; i++) {
            x2[i] = x[i] - rx * (1 - k * cos(w));
            y2[i] = y[i] - rise * t; /* - (-rise t a), a = (0,-1,0) */
            z2[i] = z[i] - ry * (ph - k * sin(w));
        }
        assert_int_equal(ta_eval(p, t, NP, x, y, z, NULL, NULL, NULL, v), 0);
        assert_int_equal(ta_eval(q, t, NP, x2, y2, z2, NULL, NULL, NULL, v2), 0);
        for (i = 0; i < NP; i++)
            maxd = fmax(maxd, fabs(v[i] - v2[i]));
    }
    printf("flame: the cycloid written out, largest value difference %.3g\n", maxd);
    assert_true(maxd < 1e-9);
    ta_prog_destroy(&p);
    ta_prog_destroy(&q);
    ta_scene_destroy(&s);
    ta_scene_destroy(&still);
}

/* Fig. 2, lens: the paper's code
 *     away = P - centre; if (length(away) < radius) away *= 2;
 *     P2 = P + ntime * away;
 * (strength 1) over a static marble: the value at P and ntime t is the
 * value of the same scene with strength 0 at P2 written out here. */
static void test_fig2_lens(void **state)
{
    static double x[NP], y[NP], z[NP], x2[NP], y2[NP], z2[NP], v[NP], v2[NP];
    ta_scene *s = preset("lens"), *still = preset("lens");
    const struct ta_effect *le;
    double c[3], rad, maxd = 0;
    ta_prog *p, *q;
    size_t i;
    int f, inside = 0, outside = 0;
    (void)state;
    assert_int_equal(ta_scene_count(s, TA_EFFECT_MOTION), 1);
    le = fx(s, TA_EFFECT_MOTION, 0, "lens");
    fx(s, TA_EFFECT_BASE, 0, "marble");
    unbound_except(le, NULL);
    unbound_except(ta_scene_get(s, TA_EFFECT_BASE, 0), NULL);
    assert_near(pv(le, "strength")->v[0], 1, 0);
    memcpy(c, pv(le, "center")->v, sizeof(c));
    rad = pv(le, "radius")->v[0];
    assert_int_equal(ta_effect_set_float(ta_scene_get(still, TA_EFFECT_MOTION, 0), "strength", 0, NULL), 0);
    p = prog(s);
    q = prog(still);
    grid(x, y, z);
    for (f = 0; f < 8; f++) {
        double t = f / 7.0;
        for (i = 0; i < NP; i++) {
            double a[3] = { x[i] - c[0], y[i] - c[1], z[i] - c[2] };
            double l = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), m = l < rad ? 2 : 1;
            if (f == 0 && l < rad)
                inside++;
            else if (f == 0)
                outside++;
            x2[i] = x[i] + t * (m * a[0]);
            y2[i] = y[i] + t * (m * a[1]);
            z2[i] = z[i] + t * (m * a[2]);
        }
        assert_int_equal(ta_eval(p, t, NP, x, y, z, NULL, NULL, NULL, v), 0);
        assert_int_equal(ta_eval(q, t, NP, x2, y2, z2, NULL, NULL, NULL, v2), 0);
        for (i = 0; i < NP; i++)
            maxd = fmax(maxd, fabs(v[i] - v2[i]));
    }
    printf("lens: the paper's code written out, largest value difference %.3g "
           "(%d points inside the radius, %d outside)\n", maxd, inside, outside);
    assert_true(inside > 0 && outside > 0);
    assert_true(maxd < 1e-9);
    ta_prog_destroy(&p);
    ta_prog_destroy(&q);
    ta_scene_destroy(&s);
    ta_scene_destroy(&still);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_registry),
        cmocka_unit_test(test_every_preset),
        cmocka_unit_test(test_fig1_flame),
        cmocka_unit_test(test_fig2_lens),
        cmocka_unit_test(test_fig3_planet),
        cmocka_unit_test(test_fig4_absorption),
        cmocka_unit_test(test_fig5_apple),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
