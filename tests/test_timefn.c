/*
 * test_timefn.c: time functions f: [0,1] -> [0,1] (timefn.h).
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "texanim/timefn.h"

/* |a - b| <= tol, printing both values on failure. */
#define assert_near(a, b, tol)                                                               \
    do {                                                                                     \
        double a_ = (a), b_ = (b), tol_ = (tol);                                             \
        if (!(fabs(a_ - b_) <= tol_)) {                                                      \
            print_error("%s = %.17g, %s = %.17g, |diff| = %.3g > %.3g\n", #a, a_, #b, b_,    \
                        fabs(a_ - b_), tol_);                                                \
            fail();                                                                          \
        }                                                                                    \
    } while (0)

/* Equal doubles (NaN never equal), printing on failure. */
#define assert_same(a, b)                                                                    \
    do {                                                                                     \
        double a_ = (a), b_ = (b);                                                           \
        if (!(a_ == b_)) {                                                                   \
            print_error("%s = %.17g != %s = %.17g\n", #a, a_, #b, b_);                       \
            fail();                                                                          \
        }                                                                                    \
    } while (0)

static const double PI_D = 3.14159265358979323846;

static struct ta_timefn make(enum ta_timefn_kind k)
{
    struct ta_timefn f;
    ta_timefn_default(&f);
    f.kind = k;
    return f;
}

static struct ta_timefn make_power(double p)
{
    struct ta_timefn f = make(TA_TIMEFN_POWER);
    f.p = p;
    return f;
}

static struct ta_timefn make_piecewise(int n, const double *t, const double *y)
{
    struct ta_timefn f = make(TA_TIMEFN_PIECEWISE);
    int i;
    f.npoints = n;
    for (i = 0; i < n; i++) {
        f.t[i] = t[i];
        f.y[i] = y[i];
    }
    return f;
}

/* Increasing bijective functions of every kind (inverse excluded). */
static int increasing_set(struct ta_timefn *fs)
{
    static const double pt[5] = { 0, 0.1, 0.45, 0.7, 1 };
    static const double py[5] = { 0, 0.3, 0.35, 0.9, 1 };
    int n = 0;
    fs[n++] = make(TA_TIMEFN_IDENTITY);
    fs[n++] = make_power(0.5);
    fs[n++] = make_power(1);
    fs[n++] = make_power(2.5);
    fs[n++] = make_power(7);
    fs[n++] = make(TA_TIMEFN_SMOOTHSTEP);
    fs[n++] = make(TA_TIMEFN_EASE_IN);
    fs[n++] = make(TA_TIMEFN_EASE_OUT);
    fs[n++] = make(TA_TIMEFN_EASE_IN_OUT);
    fs[n++] = make_piecewise(5, pt, py);
    return n;
}

/* Every kind, including inverse and a non-monotone piecewise function. */
static int all_set(struct ta_timefn *fs)
{
    static const double pt[4] = { 0, 0.25, 0.5, 1 };
    static const double py[4] = { 0.2, 1, 0, 0.6 };
    int n = increasing_set(fs);
    fs[n++] = make(TA_TIMEFN_INVERSE);
    fs[n++] = make_piecewise(4, pt, py);
    return n;
}

/* An independent formula for f(t), t already in [0,1]. */
static double ref_value(const struct ta_timefn *f, double t)
{
    int k;
    switch (f->kind) {
    case TA_TIMEFN_IDENTITY: return t;
    case TA_TIMEFN_INVERSE: return -(t - 1);
    case TA_TIMEFN_POWER: return t == 0 ? 0 : exp(f->p * log(t));
    case TA_TIMEFN_SMOOTHSTEP: return 3 * t * t - 2 * t * t * t;
    case TA_TIMEFN_EASE_IN: {
        double s = sin(t * PI_D / 4);
        return 2 * s * s;
    }
    case TA_TIMEFN_EASE_OUT: return cos((1 - t) * PI_D / 2);
    case TA_TIMEFN_EASE_IN_OUT: {
        double s = sin(t * PI_D / 2);
        return s * s;
    }
    case TA_TIMEFN_PIECEWISE:
        for (k = 0; k + 1 < f->npoints; k++) {
            if (t <= f->t[k + 1]) {
                double a = (t - f->t[k]) / (f->t[k + 1] - f->t[k]);
                return f->y[k] * (1 - a) + f->y[k + 1] * a;
            }
        }
        return f->y[f->npoints - 1];
    default: return NAN;
    }
}

/* ---- tests ---- */

static void test_names(void **state)
{
    static const char *const names[TA_TIMEFN_KIND_COUNT] = {
        "identity", "inverse", "power", "smoothstep",
        "ease-in", "ease-out", "ease-in-out", "piecewise",
    };
    static const char *const unknown[] = { "", "Identity", "ease_in", "easein", "linear",
                                           "power ", "smooth" };
    enum ta_timefn_kind out;
    size_t i;
    int k;
    (void)state;
    for (k = 0; k < TA_TIMEFN_KIND_COUNT; k++) {
        const char *name = ta_timefn_kind_name((enum ta_timefn_kind)k);
        assert_non_null(name);
        assert_string_equal(name, names[k]);
        out = TA_TIMEFN_KIND_COUNT;
        assert_int_equal(ta_timefn_kind_from_name(name, &out), 0);
        assert_int_equal(out, k);
    }
    assert_null(ta_timefn_kind_name(TA_TIMEFN_KIND_COUNT));
    assert_null(ta_timefn_kind_name((enum ta_timefn_kind)-1));
    for (i = 0; i < sizeof(unknown) / sizeof(unknown[0]); i++) {
        out = TA_TIMEFN_POWER;
        assert_int_equal(ta_timefn_kind_from_name(unknown[i], &out), TA_ERR_NOTFOUND);
        assert_int_equal(out, TA_TIMEFN_POWER);
    }
    assert_int_equal(ta_timefn_kind_from_name(NULL, &out), TA_ERR_INVAL);
    assert_int_equal(ta_timefn_kind_from_name("identity", NULL), TA_ERR_INVAL);
}

static void test_default(void **state)
{
    struct ta_timefn f;
    (void)state;
    memset(&f, 0xff, sizeof(f));
    ta_timefn_default(&f);
    assert_int_equal(f.kind, TA_TIMEFN_IDENTITY);
    assert_int_equal(ta_timefn_check(&f, NULL), 0);
    assert_int_equal(ta_timefn_check_bijective(&f, NULL), 0);
    assert_same(ta_timefn_eval(&f, 0.3), 0.3);
    ta_timefn_default(NULL); /* no crash */
}

static void test_endpoints(void **state)
{
    struct ta_timefn fs[16];
    int n = increasing_set(fs), i;
    struct ta_timefn inv = make(TA_TIMEFN_INVERSE);
    (void)state;
    for (i = 0; i < n; i++) {
        assert_same(ta_timefn_eval(&fs[i], 0.0), 0.0);
        /* ease-in: 1 - cos(1.5707963267948966) is 1 - 2^-53, not 1 (mandated op order) */
        assert_near(ta_timefn_eval(&fs[i], 1.0), 1.0, 2e-16);
    }
    assert_same(ta_timefn_eval(&inv, 0.0), 1.0);
    assert_same(ta_timefn_eval(&inv, 1.0), 0.0);
}

static void test_monotone_and_range(void **state)
{
    struct ta_timefn fs[16];
    int n = increasing_set(fs), i, j;
    struct ta_timefn inv = make(TA_TIMEFN_INVERSE);
    (void)state;
    for (i = 0; i < n; i++) {
        double prev = ta_timefn_eval(&fs[i], 0.0);
        for (j = 1; j <= 1000; j++) {
            double v = ta_timefn_eval(&fs[i], (double)j / 1000.0);
            if (!(v >= prev)) {
                print_error("kind %d not monotone at t = %g: %.17g < %.17g\n", (int)fs[i].kind,
                            (double)j / 1000.0, v, prev);
                fail();
            }
            prev = v;
        }
    }
    {
        double prev = ta_timefn_eval(&inv, 0.0);
        for (j = 1; j <= 1000; j++) {
            double v = ta_timefn_eval(&inv, (double)j / 1000.0);
            assert_true(v <= prev);
            prev = v;
        }
    }
    n = all_set(fs);
    for (i = 0; i < n; i++) {
        for (j = 0; j <= 1000; j++) {
            double v = ta_timefn_eval(&fs[i], (double)j / 1000.0);
            if (!(v >= 0 && v <= 1)) {
                print_error("kind %d: f(%g) = %.17g outside [0,1]\n", (int)fs[i].kind,
                            (double)j / 1000.0, v);
                fail();
            }
        }
    }
}

static void test_clamping(void **state)
{
    static const double below[] = { -1e-300, -0.001, -0.5, -3, -1e300, -HUGE_VAL };
    static const double above[] = { 1 + 1e-15, 1.001, 1.5, 4, 1e300, HUGE_VAL };
    struct ta_timefn fs[16];
    int n = all_set(fs), i;
    size_t j;
    (void)state;
    for (i = 0; i < n; i++) {
        double f0 = ta_timefn_eval(&fs[i], 0.0), f1 = ta_timefn_eval(&fs[i], 1.0);
        for (j = 0; j < sizeof(below) / sizeof(below[0]); j++) {
            assert_same(ta_timefn_eval(&fs[i], below[j]), f0);
            assert_same(ta_timefn_eval(&fs[i], above[j]), f1);
        }
    }
}

static void test_formulas(void **state)
{
    struct ta_timefn fs[16];
    int n = all_set(fs), i, j;
    (void)state;
    for (i = 0; i < n; i++) {
        for (j = 0; j <= 200; j++) {
            double t = (double)j / 200.0;
            /* measured 4.44e-16 */
            assert_near(ta_timefn_eval(&fs[i], t), ref_value(&fs[i], t), 4e-15);
        }
        /* measured 1.94e-16 */
        assert_near(ta_timefn_eval(&fs[i], 0.123456789), ref_value(&fs[i], 0.123456789), 1e-15);
        /* measured 1.11e-16 */
        assert_near(ta_timefn_eval(&fs[i], 0.987654321), ref_value(&fs[i], 0.987654321), 1e-15);
    }
    {
        /* a few values by hand */
        struct ta_timefn f = make(TA_TIMEFN_SMOOTHSTEP);
        assert_near(ta_timefn_eval(&f, 0.5), 0.5, 0);
        assert_near(ta_timefn_eval(&f, 0.25), 0.15625, 0);
        f = make(TA_TIMEFN_EASE_IN_OUT);
        assert_near(ta_timefn_eval(&f, 0.5), 0.5, 5e-16); /* measured 5.55e-17 */
        f = make(TA_TIMEFN_EASE_OUT);
        assert_near(ta_timefn_eval(&f, 1.0 / 3.0), 0.5, 5e-16); /* measured 5.55e-17 */
        f = make(TA_TIMEFN_EASE_IN);
        assert_near(ta_timefn_eval(&f, 2.0 / 3.0), 0.5, 1e-15);
        f = make_power(2);
        assert_near(ta_timefn_eval(&f, 0.3), 0.09, 0);
    }
}

/* The operation order of timefn.h written literally: bit-identical. */
static void test_op_order_exact(void **state)
{
    struct ta_timefn fs[16];
    int n = all_set(fs), i, j, k;
    (void)state;
    for (i = 0; i < n; i++) {
        const struct ta_timefn *f = &fs[i];
        for (j = -10; j <= 1010; j++) {
            double t = (double)j / 1000.0 + 1e-4, want = NAN;
            t = t < 0 ? 0 : (t > 1 ? 1 : t);
            switch (f->kind) {
            case TA_TIMEFN_IDENTITY: want = t; break;
            case TA_TIMEFN_INVERSE: want = 1 - t; break;
            case TA_TIMEFN_POWER: want = pow(t, f->p); break;
            case TA_TIMEFN_SMOOTHSTEP: want = t * t * (3 - 2 * t); break;
            case TA_TIMEFN_EASE_IN: want = 1 - cos(t * (3.141592653589793 / 2)); break;
            case TA_TIMEFN_EASE_OUT: want = sin(t * 1.5707963267948966); break;
            case TA_TIMEFN_EASE_IN_OUT: want = (1 - cos(t * 3.141592653589793)) * 0.5; break;
            case TA_TIMEFN_PIECEWISE:
                want = f->y[0];
                for (k = 0; k + 1 < f->npoints; k++) {
                    double x = (t - f->t[k]) / (f->t[k + 1] - f->t[k]);
                    want += (f->y[k + 1] - f->y[k]) * (x < 0 ? 0 : (x > 1 ? 1 : x));
                }
                break;
            default: break;
            }
            assert_same(ta_timefn_eval(f, (double)j / 1000.0 + 1e-4), want);
        }
    }
}

static void test_piecewise_points(void **state)
{
    /* dyadic values: the telescoping sum is exact, so the points are hit exactly */
    static const double t1[5] = { 0, 0.125, 0.5, 0.75, 1 };
    static const double y1[5] = { 0, 0.5, 0.25, 1, 0.75 };
    /* arbitrary values: hit to rounding */
    static const double t2[6] = { 0, 0.1, 0.3, 0.35, 0.8, 1 };
    static const double y2[6] = { 0.7, 0.1, 0.3, 0.95, 0.2, 0.4 };
    struct ta_timefn f;
    int k;
    (void)state;
    f = make_piecewise(5, t1, y1);
    assert_int_equal(ta_timefn_check(&f, NULL), 0);
    for (k = 0; k < 5; k++)
        assert_same(ta_timefn_eval(&f, t1[k]), y1[k]);
    /* linear in between */
    assert_same(ta_timefn_eval(&f, 0.0625), 0.25);
    assert_same(ta_timefn_eval(&f, 0.3125), 0.375);
    assert_same(ta_timefn_eval(&f, 0.875), 0.875);

    f = make_piecewise(6, t2, y2);
    assert_int_equal(ta_timefn_check(&f, NULL), 0);
    for (k = 0; k < 6; k++)
        assert_near(ta_timefn_eval(&f, t2[k]), y2[k], 1e-15);
    for (k = 0; k < 5; k++) {
        double tm = (t2[k] + t2[k + 1]) / 2;
        assert_near(ta_timefn_eval(&f, tm), (y2[k] + y2[k + 1]) / 2, 1e-15);
    }

    /* the largest number of points */
    {
        double t[TA_TIMEFN_MAX_POINTS], y[TA_TIMEFN_MAX_POINTS];
        for (k = 0; k < TA_TIMEFN_MAX_POINTS; k++) {
            t[k] = (double)k / (TA_TIMEFN_MAX_POINTS - 1);
            y[k] = (k % 2) ? 1.0 : 0.0;
        }
        f = make_piecewise(TA_TIMEFN_MAX_POINTS, t, y);
        assert_int_equal(ta_timefn_check(&f, NULL), 0);
        for (k = 0; k < TA_TIMEFN_MAX_POINTS; k++)
            assert_near(ta_timefn_eval(&f, t[k]), y[k], 0);
    }
    /* two points: the identity and the inverse */
    {
        static const double tt[2] = { 0, 1 }, yu[2] = { 0, 1 }, yd[2] = { 1, 0 };
        f = make_piecewise(2, tt, yu);
        assert_same(ta_timefn_eval(&f, 0.375), 0.375);
        assert_int_equal(ta_timefn_check_bijective(&f, NULL), 0);
        f = make_piecewise(2, tt, yd);
        assert_same(ta_timefn_eval(&f, 0.375), 0.625);
        assert_int_equal(ta_timefn_check_bijective(&f, NULL), 0);
    }
}

/* f must fail ta_timefn_check (and so check_bijective and eval). */
static void expect_bad(const struct ta_timefn *f, const char *needle)
{
    struct ta_error err;
    memset(&err, 0, sizeof(err));
    assert_int_equal(ta_timefn_check(f, &err), TA_ERR_RANGE);
    assert_int_equal(err.code, TA_ERR_RANGE);
    assert_true(err.msg[0] != '\0');
    if (needle && !strstr(err.msg, needle)) {
        print_error("message \"%s\" lacks \"%s\"\n", err.msg, needle);
        fail();
    }
    assert_int_equal(ta_timefn_check(f, NULL), TA_ERR_RANGE);
    memset(&err, 0, sizeof(err));
    assert_int_equal(ta_timefn_check_bijective(f, &err), TA_ERR_RANGE);
    assert_true(err.msg[0] != '\0');
    assert_true(isnan(ta_timefn_eval(f, 0.5)));
    assert_true(isnan(ta_timefn_eval(f, 0.0)));
    assert_true(isnan(ta_timefn_eval(f, 1.0)));
}

/* f passes ta_timefn_check but not ta_timefn_check_bijective. */
static void expect_not_bijective(const struct ta_timefn *f)
{
    struct ta_error err;
    memset(&err, 0, sizeof(err));
    assert_int_equal(ta_timefn_check(f, NULL), 0);
    assert_false(isnan(ta_timefn_eval(f, 0.5)));
    assert_int_equal(ta_timefn_check_bijective(f, &err), TA_ERR_RANGE);
    assert_int_equal(err.code, TA_ERR_RANGE);
    assert_true(err.msg[0] != '\0');
    assert_int_equal(ta_timefn_check_bijective(f, NULL), TA_ERR_RANGE);
}

static void test_check_errors(void **state)
{
    static const double t3[3] = { 0, 0.5, 1 };
    static const double y3[3] = { 0, 0.5, 1 };
    struct ta_timefn f;
    struct ta_error err;
    (void)state;

    /* power exponent */
    f = make_power(0);
    expect_bad(&f, "p");
    f = make_power(-1);
    expect_bad(&f, "p");
    f = make_power(NAN);
    expect_bad(&f, "p");
    f = make_power(HUGE_VAL);
    expect_bad(&f, "p");
    f = make_power(1e-300); /* tiny but valid */
    assert_int_equal(ta_timefn_check(&f, NULL), 0);

    /* kind out of range */
    f = make(TA_TIMEFN_KIND_COUNT);
    expect_bad(&f, NULL);
    f = make((enum ta_timefn_kind)-1);
    expect_bad(&f, NULL);

    /* point counts */
    f = make_piecewise(3, t3, y3);
    assert_int_equal(ta_timefn_check(&f, NULL), 0);
    f.npoints = 1;
    expect_bad(&f, "points");
    f.npoints = 0;
    expect_bad(&f, "points");
    f.npoints = -3;
    expect_bad(&f, "points");
    f.npoints = TA_TIMEFN_MAX_POINTS + 1;
    expect_bad(&f, "points");

    /* unsorted, repeated, t0 != 0, t_last != 1, non-finite t */
    f = make_piecewise(3, t3, y3);
    f.t[1] = 1;
    expect_bad(&f, "increase");
    {
        static const double tu[4] = { 0, 0.5, 0.3, 1 }, yu[4] = { 0, 0.2, 0.4, 1 };
        f = make_piecewise(4, tu, yu);
        memset(&err, 0, sizeof(err));
        assert_int_equal(ta_timefn_check(&f, &err), TA_ERR_RANGE);
        assert_string_equal(err.msg, "piecewise time function: t must increase strictly "
                                     "(t[2] = 0.3 after t[1] = 0.5)");
    }
    f = make_piecewise(3, t3, y3);
    f.t[0] = 0.1;
    expect_bad(&f, "t[0]");
    f.t[0] = -0.1;
    expect_bad(&f, "t[0]");
    f = make_piecewise(3, t3, y3);
    f.t[2] = 0.9;
    expect_bad(&f, "t[2]");
    f.t[2] = 1.5;
    expect_bad(&f, "t[2]");
    f = make_piecewise(3, t3, y3);
    f.t[1] = NAN;
    expect_bad(&f, "t[1]");
    f.t[1] = HUGE_VAL;
    expect_bad(&f, "t[1]");

    /* y out of range or not finite */
    f = make_piecewise(3, t3, y3);
    f.y[1] = 1.0000001;
    expect_bad(&f, "y[1]");
    f.y[1] = -1e-9;
    expect_bad(&f, "y[1]");
    f.y[1] = NAN;
    expect_bad(&f, "y[1]");
    f = make_piecewise(3, t3, y3);
    f.y[2] = 2;
    expect_bad(&f, "y[2]");

    /* NULL */
    memset(&err, 0, sizeof(err));
    assert_int_equal(ta_timefn_check(NULL, &err), TA_ERR_INVAL);
    assert_true(err.msg[0] != '\0');
    assert_int_equal(ta_timefn_check_bijective(NULL, NULL), TA_ERR_INVAL);
    assert_true(isnan(ta_timefn_eval(NULL, 0.5)));
}

static void test_bijective(void **state)
{
    struct ta_timefn fs[16];
    int n = increasing_set(fs), i;
    struct ta_timefn f;
    (void)state;
    for (i = 0; i < n; i++)
        assert_int_equal(ta_timefn_check_bijective(&fs[i], NULL), 0);
    f = make(TA_TIMEFN_INVERSE);
    assert_int_equal(ta_timefn_check_bijective(&f, NULL), 0);
    {
        static const double t[4] = { 0, 0.2, 0.6, 1 };
        static const double down[4] = { 1, 0.7, 0.1, 0 };
        static const double bump[4] = { 0, 0.7, 0.6, 1 };     /* not monotone */
        static const double flat[4] = { 0, 0.5, 0.5, 1 };     /* not strict */
        static const double short_[4] = { 0, 0.3, 0.6, 0.9 }; /* ends not {0,1} */
        static const double same[4] = { 0, 0.5, 0.2, 0 };     /* ends both 0 */
        static const double vee[4] = { 1, 0, 0.5, 1 };        /* ends both 1 */
        f = make_piecewise(4, t, down);
        assert_int_equal(ta_timefn_check_bijective(&f, NULL), 0);
        f = make_piecewise(4, t, bump);
        expect_not_bijective(&f);
        f = make_piecewise(4, t, flat);
        expect_not_bijective(&f);
        f = make_piecewise(4, t, short_);
        expect_not_bijective(&f);
        f = make_piecewise(4, t, same);
        expect_not_bijective(&f);
        f = make_piecewise(4, t, vee);
        expect_not_bijective(&f);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names),
        cmocka_unit_test(test_default),
        cmocka_unit_test(test_endpoints),
        cmocka_unit_test(test_monotone_and_range),
        cmocka_unit_test(test_clamping),
        cmocka_unit_test(test_formulas),
        cmocka_unit_test(test_op_order_exact),
        cmocka_unit_test(test_piecewise_points),
        cmocka_unit_test(test_check_errors),
        cmocka_unit_test(test_bijective),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
