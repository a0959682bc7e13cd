/*
 * gl_test.h: the start of the GL tests (after test_common.h and glrun.h).
 */
#ifndef TA_TESTS_GL_TEST_H
#define TA_TESTS_GL_TEST_H

/* The test's GL context, its renderer and version printed; or NULL when
 * there is none, after printing why, with *code the exit code: 77
 * (skipped), or 1 when TA_REQUIRE names gl or holds an unknown name. */
static inline struct gl_ctx *gl_test_open(int *code)
{
    char err[512] = "";
    struct gl_ctx *c = gl_open(err, sizeof(err));
    if (!c)
        fprintf(stderr, "%s\n", err);
    *code = test_require("gl", c != NULL);
    if (*code) {
        gl_close(c);
        return NULL;
    }
    fprintf(stderr, "GL_RENDERER %s, GL_VERSION %s\n", gl_renderer(c), gl_version(c));
    return c;
}

#endif /* TA_TESTS_GL_TEST_H */
