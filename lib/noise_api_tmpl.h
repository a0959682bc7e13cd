/*
 * noise_api_tmpl.h: the batched public noise calls, written once for
 * double and once for float. Included by noise_api.c with REAL, SFX, LIT(x),
 * PTS (the points struct), SN3B, SN4B and FRACB (the internal kernels of
 * noise_int.h for REAL) defined.
 */

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(name, SFX)

/* noise = 0.5 + 0.5 s, the operation of the scalar forms (0.5 s is exact,
 * so a contracted multiply-add rounds the same). */
static void FN(to_unit)(REAL *r, size_t m)
{
    size_t i;
    for (i = 0; i < m; i++)
        r[i] = LIT(0.5) + LIT(0.5) * r[i];
}

/* Evaluates p->kind at m points given as contiguous arrays into r (3m
 * values, component-major, for the vector kind). */
static void FN(eval_block)(const struct ta_noise_params *p, size_t m, const REAL *x,
                           const REAL *y, const REAL *z, const REAL *w, REAL *r)
{
    const struct ta_fractal_params *f = &p->fractal;
    int s;
    switch (p->kind) {
    case TA_NOISE_3D:
        SN3B(m, x, y, z, p->seed, r);
        FN(to_unit)(r, m);
        break;
    case TA_NOISE_4D:
        SN4B(m, x, y, z, w, p->seed, p->wperiod, r);
        FN(to_unit)(r, m);
        break;
    case TA_NOISE_SIGNED_3D:
        SN3B(m, x, y, z, p->seed, r);
        break;
    case TA_NOISE_SIGNED_4D:
        SN4B(m, x, y, z, w, p->seed, p->wperiod, r);
        break;
    case TA_NOISE_VECTOR_3D:
        /* The seeds of ta_vnoise3. */
        s = ta_seed_reduce(p->seed);
        SN3B(m, x, y, z, s, r);
        SN3B(m, x, y, z, s + 101, r + m);
        SN3B(m, x, y, z, s + 203, r + 2 * m);
        FN(to_unit)(r, 3 * m);
        break;
    case TA_NOISE_FBM_3D:
    case TA_NOISE_TURBULENCE_3D:
        FRACB(m, x, y, z, NULL, 0, (REAL)f->octaves, (REAL)f->lacunarity, (REAL)f->gain,
              f->seed, p->kind == TA_NOISE_TURBULENCE_3D, r);
        break;
    case TA_NOISE_FBM_4D:
    case TA_NOISE_TURBULENCE_4D:
        FRACB(m, x, y, z, w, p->wperiod, (REAL)f->octaves, (REAL)f->lacunarity,
              (REAL)f->gain, f->seed, p->kind == TA_NOISE_TURBULENCE_4D, r);
        break;
    case TA_NOISE_KIND_COUNT:
        break; /* refused by check_params() */
    }
}

/* Block [base, base + m) of one coordinate as a contiguous array: the
 * caller's own when its stride is 1, else gathered into buf. */
static const REAL *FN(gather)(const REAL *v, ptrdiff_t stride, size_t base, size_t m,
                              REAL *buf)
{
    size_t i;
    if (stride == 1)
        return v + base;
    for (i = 0; i < m; i++)
        buf[i] = v[(ptrdiff_t)(base + i) * stride];
    return buf;
}

static int FN(run)(const struct ta_noise_params *p, const PTS *pts, REAL *out,
                   ptrdiff_t os)
{
    REAL bx[BLOCK], by[BLOCK], bz[BLOCK], bw[BLOCK], r[3 * BLOCK];
    const REAL *in[4];
    ptrdiff_t st[4];
    int nin, nv, direct, k, ret;
    size_t n, base;

    if ((ret = check_params(p)) < 0)
        return ret;
    if (!pts)
        return TA_ERR_INVAL;
    n = pts->n;
    nin = kind_is_4d(p->kind) ? 4 : 3;
    nv = p->kind == TA_NOISE_VECTOR_3D ? 3 : 1;
    in[0] = pts->x, in[1] = pts->y, in[2] = pts->z, in[3] = pts->w;
    st[0] = pts->x_stride, st[1] = pts->y_stride, st[2] = pts->z_stride, st[3] = pts->w_stride;
    if ((ret = check_out_stride(os, nv)) < 0)
        return ret;
    for (k = 0; k < nin; k++)
        if (st[k] < -PTRDIFF_MAX)
            return TA_ERR_INVAL;
    if (n == 0)
        return 0;
    if (!out)
        return TA_ERR_INVAL;
    if ((ret = check_extent(n, os, nv, sizeof(REAL))) < 0)
        return ret;
    direct = os == 1;
    for (k = 0; k < nin; k++) {
        int overlap = 0;
        if (!in[k])
            return TA_ERR_INVAL;
        if ((ret = check_extent(n, st[k], 1, sizeof(REAL))) < 0)
            return ret;
        ret = check_alias((uintptr_t)in[k], st[k], (uintptr_t)out, os, nv, n, sizeof(REAL),
                          &overlap);
        if (ret < 0)
            return ret;
        if (overlap || st[k] != 1)
            direct = 0;
    }
    if (nin == 3)
        in[3] = NULL;

    /* Separate contiguous arrays and a contiguous output that touches none
     * of them: one kernel call over all the points, no copies. */
    if (direct) {
        FN(eval_block)(p, n, in[0], in[1], in[2], in[3], out);
        return 0;
    }
    /* Otherwise blocks: a block's inputs are all read (or gathered) before
     * its results are stored, which is what makes the accepted aliasing
     * safe. */
    for (base = 0; base < n; base += BLOCK) {
        size_t m = n - base < BLOCK ? n - base : BLOCK, i;
        const REAL *x = FN(gather)(in[0], st[0], base, m, bx);
        const REAL *y = FN(gather)(in[1], st[1], base, m, by);
        const REAL *z = FN(gather)(in[2], st[2], base, m, bz);
        const REAL *w = nin == 4 ? FN(gather)(in[3], st[3], base, m, bw) : NULL;
        FN(eval_block)(p, m, x, y, z, w, r);
        if (nv == 1) {
            for (i = 0; i < m; i++)
                out[(ptrdiff_t)(base + i) * os] = r[i];
        } else {
            for (i = 0; i < m; i++) {
                REAL *o = out + (ptrdiff_t)(base + i) * os;
                o[0] = r[i];
                o[1] = r[m + i];
                o[2] = r[2 * m + i];
            }
        }
    }
    return 0;
}

#undef FN
#undef CAT
#undef CAT2
