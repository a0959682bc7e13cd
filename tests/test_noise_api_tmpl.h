/*
 * test_noise_api_tmpl.h: the layout checks of test_noise_api.c, written
 * once for double and once for float. Included with REAL, SFX, PTS, RUN
 * (ta_noise_points or ta_noise_pointsf), REF (the scalar reference) and
 * CHECK_SAME defined.
 */

#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define FN(name) CAT(name, SFX)

/* Runs p at the n points (px, py, pz, pw) in layout L and compares every
 * result with REF bit for bit, and every output slot that is not a result
 * with the sentinel it was filled with. */
static void FN(check_layout)(const struct ta_noise_params *p, size_t n, const REAL *px,
                             const REAL *py, const REAL *pz, const REAL *pw, int L)
{
    const int nv = p->kind == TA_NOISE_VECTOR_3D ? 3 : 1;
    const REAL sentinel = (REAL)-12345.25;
    size_t cap = 5 * n + 16, i, slots;
    REAL *buf = malloc(cap * sizeof *buf), *ref = malloc((3 * n + 1) * sizeof *ref);
    REAL *obuf = malloc(cap * sizeof *obuf), *out = NULL, *got = NULL;
    PTS pts;
    ptrdiff_t os = 1;
    int c, ret;
    char what[128];
    assert_non_null(buf);
    assert_non_null(ref);
    assert_non_null(obuf);
    for (i = 0; i < n; i++) {
        REAL v[3];
        REF(p, px[i], py[i], pz[i], pw[i], v);
        for (c = 0; c < nv; c++)
            ref[i * nv + c] = v[c];
    }
    for (i = 0; i < cap; i++)
        buf[i] = obuf[i] = sentinel;
    memset(&pts, 0, sizeof pts);
    pts.n = n;
    switch (L) {
    case L_SOA:
    case L_BCAST:
        for (i = 0; i < n; i++) {
            buf[i] = px[i];
            buf[n + i] = py[i];
            buf[2 * n + i] = pz[i];
            buf[3 * n + i] = pw[i];
        }
        pts.x = buf, pts.y = buf + n, pts.z = buf + 2 * n, pts.w = buf + 3 * n;
        pts.x_stride = pts.y_stride = pts.z_stride = pts.w_stride = 1;
        if (L == L_BCAST) {
            /* One w for every point: the reference must see it too. */
            pts.w_stride = 0;
            for (i = 0; i < n; i++) {
                REAL v[3];
                REF(p, px[i], py[i], pz[i], pw[0], v);
                for (c = 0; c < nv; c++)
                    ref[i * nv + c] = v[c];
            }
        }
        out = obuf;
        os = nv;
        break;
    case L_RECORDS:
    case L_GAPS: {
        size_t rs = L == L_RECORDS ? 5 : 4;
        for (i = 0; i < n; i++) {
            buf[rs * i] = px[i];
            buf[rs * i + 1] = py[i];
            buf[rs * i + 2] = pz[i];
            buf[rs * i + 3] = pw[i];
        }
        pts.x = buf, pts.y = buf + 1, pts.z = buf + 2, pts.w = buf + 3;
        pts.x_stride = pts.y_stride = pts.z_stride = pts.w_stride = (ptrdiff_t)rs;
        if (L == L_RECORDS && nv == 1) {
            out = buf + 4;
            os = 5;
        } else {
            out = obuf;
            os = L == L_RECORDS ? 3 : 2 * nv - (nv > 1 ? 2 : 0);
        }
        break;
    }
    case L_REVERSE:
        for (i = 0; i < n; i++) {
            buf[n - 1 - i] = px[i];
            buf[2 * n - 1 - i] = py[i];
            buf[3 * n - 1 - i] = pz[i];
            buf[4 * n - 1 - i] = pw[i];
        }
        pts.x = buf + n - 1, pts.y = buf + 2 * n - 1, pts.z = buf + 3 * n - 1;
        pts.w = buf + 4 * n - 1;
        pts.x_stride = pts.y_stride = pts.z_stride = pts.w_stride = -1;
        os = -nv;
        out = n ? obuf + (n - 1) * nv : obuf;
        break;
    case L_INPLACE:
        if (nv == 1) {
            for (i = 0; i < n; i++) {
                buf[i] = px[i];
                buf[n + i] = py[i];
                buf[2 * n + i] = pz[i];
                buf[3 * n + i] = pw[i];
            }
            pts.x = buf, pts.y = buf + n, pts.z = buf + 2 * n, pts.w = buf + 3 * n;
            pts.x_stride = pts.y_stride = pts.z_stride = pts.w_stride = 1;
        } else {
            for (i = 0; i < n; i++) {
                buf[3 * i] = px[i];
                buf[3 * i + 1] = py[i];
                buf[3 * i + 2] = pz[i];
            }
            pts.x = buf, pts.y = buf + 1, pts.z = buf + 2, pts.w = NULL;
            pts.x_stride = pts.y_stride = pts.z_stride = 3;
            os = 3;
        }
        out = buf;
        break;
    }
    ret = RUN(p, &pts, out, os);
    snprintf(what, sizeof what, "kind %d, %s, n = %zu", (int)p->kind, layout_name[L], n);
    if (ret != 0)
        print_error("%s: returned %d\n", what, ret);
    assert_int_equal(ret, 0);

    /* Collect the results in point order and check the slots in between. */
    got = malloc((3 * n + 1) * sizeof *got);
    assert_non_null(got);
    for (i = 0; i < n; i++)
        for (c = 0; c < nv; c++)
            got[i * nv + c] = out[(ptrdiff_t)i * os + c];
    CHECK_SAME(got, ref, n * nv, what);
    if (out == obuf || (L == L_REVERSE)) {
        /* Every obuf slot not written as a result keeps the sentinel. */
        slots = 0;
        for (i = 0; i < cap; i++)
            if (memcmp(&obuf[i], &sentinel, sizeof sentinel) != 0)
                slots++;
        if (slots != n * (size_t)nv)
            print_error("%s: %zu output slots changed, %zu expected\n", what, slots,
                        n * (size_t)nv);
        assert_int_equal(slots, n * (size_t)nv);
    } else if (L == L_RECORDS) {
        /* The coordinates of the records are untouched. */
        for (i = 0; i < n; i++) {
            assert_memory_equal(&buf[5 * i], &px[i], sizeof(REAL));
            assert_memory_equal(&buf[5 * i + 3], &pw[i], sizeof(REAL));
        }
        assert_memory_equal(&buf[5 * n], &sentinel, sizeof sentinel);
    } else {
        /* In place: nothing after the results was written. */
        assert_memory_equal(&buf[4 * n], &sentinel, sizeof sentinel);
    }
    free(got);
    free(buf);
    free(obuf);
    free(ref);
}

#undef FN
#undef CAT
#undef CAT2
