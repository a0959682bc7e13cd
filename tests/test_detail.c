/*
 * test_detail.c: the pixel-footprint octave cut (TA_DETAIL_FOOTPRINT).
 *
 * At a coarse image size the footprint program keeps fewer octaves than the
 * scene asks for, and its pixels are closer to the pixel averages of the
 * full program (8x8 supersampled) than the full program's own pixel-centre
 * values are: for fBm, for turbulence (the cut octaves are replaced by
 * their mean, which is not 0 for |noise|) and for the 4-D (evolving) forms.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_common.h"

#include <texanim/texanim.h>

enum { W = 64, SS = 8 };

/* The view of the last scene made (every scene here has the default view). */
static struct ta_scene_settings made;

static ta_prog *make(const char *base, double evolve, double scale, enum ta_detail detail)
{
    ta_scene *s = NULL;
    ta_effect *e;
    ta_prog *p = NULL;
    struct ta_error err;
    struct ta_scene_settings st;
    struct ta_prog_params pp;
    assert_int_equal(ta_scene_create(&s, NULL), 0);
    ta_scene_get_settings(s, &st);
    st.width = st.height = W;
    assert_int_equal(ta_scene_set_settings(s, &st, &err), 0);
    made = st;
    assert_int_equal(ta_scene_add(s, base, &e, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "scale", scale, &err), 0);
    assert_int_equal(ta_effect_set_float(e, "octaves", 10, &err), 0);
    /* off the lattice planes (on z = integer planes |noise| averages 7%
     * below its mean over space) */
    {
        static const double off[3] = { 0.21, 0.37, 0.43 };
        assert_int_equal(ta_effect_set_vec3(e, "offset", off, &err), 0);
    }
    if (evolve > 0)
        assert_int_equal(ta_effect_set_float(e, "evolve", evolve, &err), 0);
    ta_prog_params_default(&pp);
    pp.detail = detail;
    assert_int_equal(ta_prog_create(&p, s, &pp, &err), 0);
    ta_scene_destroy(&s);
    return p;
}

/* The octave count of the program's fractal node, read from its IR text
 * ("%N = turb %P %OCT ..." with "%OCT = const V"); -1 when not a constant. */
static double ir_octaves(const ta_prog *p)
{
    struct ta_emit_params ep;
    struct ta_text t;
    struct ta_error err;
    const char *ops[4] = { "= fbm ", "= turb ", "= fbm4 ", "= turb4 " };
    char *line = NULL, want[32];
    const char *c;
    double v = -1;
    int k, id = 0;
    ta_emit_params_default(&ep);
    ep.backend = "ir";
    assert_int_equal(ta_emit(p, &ep, &t, &err), 0);
    for (k = 0; k < 4 && !line; k++) {
        line = strstr(t.data, ops[k]);
        if (line) {
            /* skip the point (and w for the 4-D forms) */
            c = line + strlen(ops[k]);
            for (int a = 0; a < (k >= 2 ? 2 : 1); a++)
                c = strchr(c, ' ') + 1;
            assert_int_equal(sscanf(c, "%%%d", &id), 1);
        }
    }
    assert_non_null(line);
    snprintf(want, sizeof(want), "%%%d = const ", id);
    if ((c = strstr(t.data, want)) != NULL)
        v = strtod(c + strlen(want), NULL);
    ta_text_free(&t);
    return v;
}

/* The value at the pixel centres (ss = 1) or averaged over ss x ss
 * samples per pixel, over the scene's view, rows from the top. */
static void render(const ta_prog *p, double t, int ss, double *out)
{
    const struct ta_scene_settings st = made;
    size_t n = (size_t)W * ss * ss, q;
    double *x = malloc(n * 6 * sizeof(double)), *y = x + n, *z = y + n, *r = z + n, *g = r + n,
           *v = g + n;
    int i, j, a, b;
    assert_non_null(x);
    for (j = 0; j < W; j++) {
        q = 0;
        for (i = 0; i < W; i++)
            for (b = 0; b < ss; b++)
                for (a = 0; a < ss; a++, q++) {
                    x[q] = st.view.x0 + (i + (a + 0.5) / ss) * (st.view.x1 - st.view.x0) / W;
                    y[q] = st.view.y1 - (j + (b + 0.5) / ss) * (st.view.y1 - st.view.y0) / W;
                    z[q] = st.view.z;
                }
        assert_int_equal(ta_eval(p, t, n, x, y, z, r, g, r, v), 0);
        for (i = 0; i < W; i++) {
            double s = 0;
            for (q = 0; q < (size_t)(ss * ss); q++)
                s += v[(size_t)i * ss * ss + q];
            out[(size_t)j * W + i] = s / (ss * ss);
        }
    }
    free(x);
}

static void check(const char *base, double evolve)
{
    const double t = 0.3;
    ta_prog *full = make(base, evolve, 11.37, TA_DETAIL_FULL);
    ta_prog *foot = make(base, evolve, 11.37, TA_DETAIL_FOOTPRINT);
    size_t np = (size_t)W * W, i;
    double *ref = malloc(np * 3 * sizeof(double)), *vf = ref + np, *vc = vf + np;
    double ef = 0, ec = 0, mr = 0, mc = 0, mf = 0, oc;
    assert_non_null(ref);
    oc = ir_octaves(foot);
    print_message("%s%s: %g of 10 octaves at %d px\n", base, evolve > 0 ? " (4-D)" : "", oc, W);
    assert_true(oc >= 1 && oc < 5);
    assert_true(ir_octaves(full) == 10);
    render(full, t, SS, ref);
    render(full, t, 1, vf);
    render(foot, t, 1, vc);
    for (i = 0; i < np; i++) {
        ef += (vf[i] - ref[i]) * (vf[i] - ref[i]);
        ec += (vc[i] - ref[i]) * (vc[i] - ref[i]);
        mr += ref[i];
        mf += vf[i];
        mc += vc[i];
    }
    ef = sqrt(ef / np);
    ec = sqrt(ec / np);
    mr /= np;
    mf /= np;
    mc /= np;
    print_message("  rms against the supersampled full render: full %.4f, footprint %.4f; "
                  "means %.4f (supersampled), %.4f (full), %.4f (footprint)\n",
                  ef, ec, mr, mf, mc);
    assert_true(ec <= ef);
    /* the cut octaves' mean is kept (for turbulence about 0.1 here): the
     * footprint image's mean stays within 0.01 of the supersampled one */
    assert_true(fabs(mc - mr) < 0.01);
    free(ref);
    ta_prog_destroy(&full);
    ta_prog_destroy(&foot);
}

static void test_fbm(void **state)
{
    (void)state;
    check("fbm", 0);
}

static void test_turbulence(void **state)
{
    (void)state;
    check("turbulence", 0);
}

static void test_turbulence_4d(void **state)
{
    (void)state;
    check("turbulence", 3);
}

static void test_fbm_4d(void **state)
{
    (void)state;
    check("fbm", 3);
}

/* Full detail at a size where every octave is wider than two pixels: the
 * footprint program is the full one. */
static void test_fine_image_keeps_all(void **state)
{
    ta_prog *foot = make("turbulence", 0, 0.001, TA_DETAIL_FOOTPRINT);
    (void)state;
    assert_true(ir_octaves(foot) == 10);
    ta_prog_destroy(&foot);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fbm),
        cmocka_unit_test(test_turbulence),
        cmocka_unit_test(test_fbm_4d),
        cmocka_unit_test(test_turbulence_4d),
        cmocka_unit_test(test_fine_image_keeps_all),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
