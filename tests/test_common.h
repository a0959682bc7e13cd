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
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* |a - b| <= tol. The tolerances of the tests are at most ten times the
 * largest difference measured (that figure in a comment beside them), and
 * 0 where the values are measured bit-identical. */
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

/* ------------------------------------------------------------------------
 * Tools a test needs (the same rules as tests/require.sh).
 *
 * A test whose tool is missing reports SKIP (exit 77, Meson's skip code),
 * never OK: it checks for the tool before running the group that needs it
 * (cmocka's skip() would exit 0). The environment switch TA_REQUIRE, a
 * comma-separated list of the names below (e.g. TA_REQUIRE=povray,locale),
 * turns that skip into a failure (exit 1, naming the tool): CI sets it for
 * every tool it installs. A name TA_REQUIRE does not know is a failure too.
 *
 *   povray  POV-Ray 3.7: `povray` on PATH
 *   oiio    OpenImageIO's command-line tools: `iinfo` on PATH
 *   locale  the comma-decimal locale de_DE.UTF-8 (setlocale succeeds)
 *   groff   `groff` on PATH
 *   glslang `glslangValidator` on PATH
 *   gl      an EGL/OpenGL ES 3 driver: gl_open() succeeds (tests/gl/glrun.h)
 *   osl     `oslc` and `testshade` on PATH (tests/osl.sh)
 *   browser Chromium, Node.js and playwright-core (tests/webgl.sh)
 */

/* 1 when the comma-separated list holds name (of length n). */
static inline int test_list_has(const char *list, const char *name, size_t n)
{
    const char *s = list;
    while (s && *s) {
        const char *e = strchr(s, ',');
        size_t len = e ? (size_t)(e - s) : strlen(s);
        if (len == n && !strncmp(s, name, n))
            return 1;
        s = e ? e + 1 : NULL;
    }
    return 0;
}

/* 1 when TA_REQUIRE names the tool. */
static inline int test_required(const char *tool)
{
    return test_list_has(getenv("TA_REQUIRE"), tool, strlen(tool));
}

/* 1 when TA_REQUIRE holds only known names; otherwise prints the first
 * unknown one and returns 0. */
static inline int test_require_valid(void)
{
    static const char tools[] = "povray,oiio,locale,groff,glslang,gl,osl,browser";
    const char *s = getenv("TA_REQUIRE");
    while (s && *s) {
        const char *e = strchr(s, ',');
        size_t len = e ? (size_t)(e - s) : strlen(s);
        if (len && !test_list_has(tools, s, len)) {
            fprintf(stderr, "FAIL: TA_REQUIRE names an unknown tool '%.*s' "
                            "(known: %s)\n", (int)len, s, tools);
            return 0;
        }
        s = e ? e + 1 : NULL;
    }
    return 1;
}

/* 1 when the executable prog is in a directory of PATH. */
static inline int test_have_program(const char *prog)
{
    const char *s = getenv("PATH");
    char buf[4096];
    while (s && *s) {
        const char *e = strchr(s, ':');
        size_t n = e ? (size_t)(e - s) : strlen(s);
        if (n && n + strlen(prog) + 2 <= sizeof(buf)) {
            memcpy(buf, s, n);
            buf[n] = '/';
            strcpy(buf + n + 1, prog);
            if (access(buf, X_OK) == 0)
                return 1;
        }
        s = e ? e + 1 : NULL;
    }
    return 0;
}

/* 1 when the locale can be set (the "C" locale is set again after). */
static inline int test_have_locale(const char *name)
{
    int ok = setlocale(LC_ALL, name) != NULL;
    setlocale(LC_ALL, "C");
    return ok;
}

/* The tool check before a group that needs it: 0 when the tool is there
 * (have != 0) and TA_REQUIRE is valid; otherwise prints why and returns
 * the exit status, 77 (skipped) or 1 (TA_REQUIRE names the tool, or holds
 * an unknown name). */
static inline int test_require(const char *tool, int have)
{
    if (!test_require_valid())
        return 1;
    if (have)
        return 0;
    if (test_required(tool)) {
        fprintf(stderr, "FAIL: %s is missing and TA_REQUIRE names it\n", tool);
        return 1;
    }
    fprintf(stderr, "skip: %s is missing (TA_REQUIRE=%s makes this a failure)\n", tool, tool);
    return 77;
}

/* The exhaustive sweeps' point count: `full` normally, `light` when
 * TA_TEST_LIGHT is set and not "0" (the valgrind test setup and the
 * sanitizer run in .ci/run set it). Those runs look for memory and
 * undefined-behaviour errors, which a fraction of the points reaches; the
 * plain run checks every value at the full count. */
static inline size_t test_count(size_t full, size_t light)
{
    const char *s = getenv("TA_TEST_LIGHT");
    return s && *s && strcmp(s, "0") ? light : full;
}

#endif /* TA_TEST_COMMON_H */
