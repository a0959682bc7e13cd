/*
 * test_common.h: shared helpers for the cmocka tests.
 */
#ifndef TA_TEST_COMMON_H
#define TA_TEST_COMMON_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>

#define assert_near(a, b, tol)                                                         \
    do {                                                                               \
        double a_ = (a), b_ = (b), t_ = (tol);                                         \
        if (!(fabs(a_ - b_) <= t_)) {                                                  \
            print_error("%s = %.17g, %s = %.17g, |diff| %.3g > %.3g\n", #a, a_, #b, b_, \
                        fabs(a_ - b_), t_);                                            \
            fail();                                                                    \
        }                                                                              \
    } while (0)

/* Deterministic xorshift generator. */
static inline uint64_t test_rng_next(uint64_t *s)
{
    uint64_t x = *s;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    *s = x;
    return x;
}

/* Uniform in [lo, hi). */
static inline double test_rng_range(uint64_t *s, double lo, double hi)
{
    return lo + (hi - lo) * ((double)(test_rng_next(s) >> 11) / 9007199254740992.0);
}

#endif /* TA_TEST_COMMON_H */
