/*
 * noise_fractal_tmpl.h: the fractal sums, written once for the reference
 * (noise_tmpl.h) and for each SIMD path (noise_simd_path.c). Included with
 * REAL, FN(name) and TA_NB defined and TA_FRACTAL_N3 / TA_FRACTAL_N4 naming
 * the batched 3-D and 4-D signed noise of the includer, so every path sums
 * the octaves in the same order with the same factors.
 */

/* Fractal sum over blocks: octave i at P * lac^i (the factor built by
 * repeated multiplication), seed + i, weight gain^i; the fraction of a
 * non-integral octave count weights one more octave. */
static void FN(fractal_b)(size_t n, const REAL *x, const REAL *y, const REAL *z, const REAL *w,
                          int wp, REAL octaves, REAL lac, REAL gain, int seed, int turb,
                          REAL *out)
{
    REAL px[TA_NB], py[TA_NB], pz[TA_NB], pw[TA_NB], s[TA_NB];
    int full = (int)octaves;
    REAL frac = octaves - (REAL)full;
    int nb = full + (frac > 0);
    size_t base;
    for (base = 0; base < n; base += TA_NB) {
        size_t m = n - base < TA_NB ? n - base : TA_NB, i;
        REAL f = 1, a = 1;
        int k;
        for (i = 0; i < m; i++)
            out[base + i] = 0;
        for (k = 0; k < nb; k++) {
            REAL wk = k < full ? a : frac * a;
            int sm = ta_seed_reduce(ta_seed_reduce(seed) + k);
            for (i = 0; i < m; i++) {
                px[i] = x[base + i] * f;
                py[i] = y[base + i] * f;
                pz[i] = z[base + i] * f;
            }
            if (w) {
                for (i = 0; i < m; i++)
                    pw[i] = w[base + i] * f;
                TA_FRACTAL_N4(m, px, py, pz, pw, sm, wp, s);
            } else {
                TA_FRACTAL_N3(m, px, py, pz, sm, s);
            }
            if (turb) {
                for (i = 0; i < m; i++)
                    out[base + i] = out[base + i] + wk * (s[i] < 0 ? -s[i] : s[i]);
            } else {
                for (i = 0; i < m; i++)
                    out[base + i] = out[base + i] + wk * s[i];
            }
            f = f * lac;
            a = a * gain;
        }
    }
}

