/*
 * osl_ref.c: the C side of tests/osl.sh.
 *
 *   osl_ref grid SCENE W H FRAMES
 *       prints "SU SV OU OV DZ" for testshade's --scaleuv SU SV --offsetst
 *       OU OV with --center -g W H, which puts P at (OU + SU (x + 0.5) / W,
 *       OV + SV (y + 0.5) / H, 1), the x and y of the reference renderer's
 *       pixel centres of the scene's view, and DZ = view z - 1 that moves
 *       it onto the view's plane; then one line with the ntime of
 *       each of FRAMES frames
 *   osl_ref compare SCENE NTIME MAX
 *       reads lines "Px Py Pz R G B V" (the shader's P, Cout and Fout) and
 *       compares them with the double C reference at each P: prints the
 *       largest difference in linear RGB and value, and in 8-bit sRGB
 *       levels; exits 1 when MAX >= 0 and the largest difference is above
 *       MAX or a level is more than one apart, or when no line was read
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "texanim/texanim.h"

static int load(const char *name, ta_scene **s, ta_prog **p)
{
    struct ta_error err;
    int r = strchr(name, '/') || strstr(name, ".yaml")
                ? ta_scene_load_file(s, name, NULL, &err)
                : ta_scene_load_preset(s, name, NULL, &err);
    if (r < 0 || ta_prog_create(p, *s, NULL, &err) < 0) {
        fprintf(stderr, "osl_ref: %s: %s\n", name, err.msg);
        return -1;
    }
    return 0;
}

static double srgb(double v)
{
    v = v < 0 ? 0 : v > 1 ? 1 : v;
    return v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
}

int main(int argc, char **argv)
{
    ta_scene *s = NULL;
    ta_prog *p = NULL;
    struct ta_scene_settings st;
    if (argc == 6 && !strcmp(argv[1], "grid")) {
        struct ta_error err;
        int i;
        if (load(argv[2], &s, &p) < 0)
            return 1;
        ta_scene_get_settings(s, &st);
        st.frames = atoi(argv[5]);
        if (ta_scene_set_settings(s, &st, &err) < 0) {
            fprintf(stderr, "osl_ref: %s\n", err.msg);
            return 1;
        }
        printf("%.17g %.17g %.17g %.17g %.9e\n", st.view.x1 - st.view.x0, st.view.y0 - st.view.y1,
               st.view.x0, st.view.y1, st.view.z - 1);
        for (i = 0; i < st.frames; i++)
            printf("%s%.17e", i ? " " : "", ta_scene_frame_time(s, i));
        printf("\n");
    } else if (argc == 5 && !strcmp(argv[1], "compare")) {
        double t = atof(argv[3]), lim = atof(argv[4]), worst = 0, wv = 0, wf = 0;
        double x, y, z, c[3], v, r, g, b, rv, sumsq = 0;
        int lev = 0, k;
        long n = 0;
        if (load(argv[2], &s, &p) < 0)
            return 1;
        while (scanf("%lf %lf %lf %lf %lf %lf %lf", &x, &y, &z, &c[0], &c[1], &c[2], &v) == 7) {
            double ref[3];
            float fx = (float)x, fy = (float)y, fz = (float)z, fc[3], fv;
            if (ta_eval(p, t, 1, &x, &y, &z, &r, &g, &b, &rv) < 0 ||
                ta_evalf(p, (float)t, 1, &fx, &fy, &fz, &fc[0], &fc[1], &fc[2], &fv) < 0)
                return 1;
            for (k = 0; k < 3; k++)
                wf = fabs(c[k] - (double)fc[k]) > wf ? fabs(c[k] - (double)fc[k]) : wf;
            ref[0] = r;
            ref[1] = g;
            ref[2] = b;
            for (k = 0; k < 3; k++) {
                double d = fabs(c[k] - ref[k]);
                sumsq += d * d;
                int l = abs((int)floor(srgb(c[k]) * 255 + 0.5) - (int)floor(srgb(ref[k]) * 255 + 0.5));
                worst = d > worst || d != d ? d : worst;
                lev = l > lev ? l : lev;
            }
            wv = fabs(v - rv) > wv || v != v ? fabs(v - rv) : wv;
            n++;
        }
        printf("%ld points: colour max %.3g, rms %.3g, value max %.3g, %d level(s); colour max "
               "%.3g against the C float evaluator\n",
               n, worst, n ? sqrt(sumsq / (3.0 * (double)n)) : 0.0, wv, lev, wf);
        if (!n || (lim >= 0 && (!(worst <= lim) || !(wv <= lim) || lev > 1)))
            return 1;
    } else {
        fprintf(stderr, "usage: osl_ref grid SCENE W H FRAMES | osl_ref compare SCENE NTIME MAX\n");
        return 2;
    }
    ta_prog_destroy(&p);
    ta_scene_destroy(&s);
    return 0;
}
