/*
 * test_cli.c: the command-line tool's file helpers (tools/cli_util.c).
 *
 * cli_rename_new puts a finished temporary file at its name without ever
 * replacing a file there; it tries renameat2(RENAME_NOREPLACE), then
 * link(), then an O_EXCL file renamed over, as the file system allows.
 * Every file system here has the first, so each way is forced in turn:
 * a new name gets the file, an existing one is kept with the message, and
 * the temporary file is gone either way.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "test_common.h"

#include "cli.h"

static char dir[64];

static void put(const char *path, const char *text)
{
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    assert_int_equal(fputs(text, fp) >= 0, 1);
    assert_int_equal(fclose(fp), 0);
}

static void expect_text(const char *path, const char *text)
{
    char buf[64] = "";
    FILE *fp = fopen(path, "rb");
    size_t n;
    assert_non_null(fp);
    n = fread(buf, 1, sizeof(buf) - 1, fp);
    buf[n] = 0;
    fclose(fp);
    assert_string_equal(buf, text);
}

static void test_rename_ways(void **state)
{
    char tmp[128], path[128], err[512];
    struct stat st;
    int way;
    (void)state;
    for (way = 0; way < 3; way++) {
        snprintf(tmp, sizeof(tmp), "%s/.new.tmp%d", dir, way);
        snprintf(path, sizeof(path), "%s/out%d.txt", dir, way);
        /* a new name: the file moves there */
        put(tmp, "first");
        err[0] = 0;
        assert_int_equal(cli_rename_new_from(tmp, path, 0, way, err, sizeof(err)), 0);
        expect_text(path, "first");
        assert_int_equal(stat(tmp, &st), -1);
        assert_int_equal(errno, ENOENT);
        /* a name taken meanwhile: kept, the temporary file removed */
        put(tmp, "second");
        assert_int_equal(cli_rename_new_from(tmp, path, 0, way, err, sizeof(err)), -1);
        assert_non_null(strstr(err, "exists: it appeared while this run was working"));
        assert_non_null(strstr(err, path));
        expect_text(path, "first");
        assert_int_equal(stat(tmp, &st), -1);
        /* --force replaces */
        put(tmp, "third");
        assert_int_equal(cli_rename_new_from(tmp, path, 1, way, err, sizeof(err)), 0);
        expect_text(path, "third");
        assert_int_equal(stat(tmp, &st), -1);
        unlink(path);
    }
    /* a missing temporary file: the error names the path */
    snprintf(path, sizeof(path), "%s/none.txt", dir);
    assert_int_equal(cli_rename_new_from(tmp, path, 0, 2, err, sizeof(err)), -1);
    assert_non_null(strstr(err, path));
    assert_int_equal(stat(path, &st), -1);
    assert_int_equal(cli_rename_new_from(tmp, path, 0, 3, err, sizeof(err)), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rename_ways),
    };
    const char *t = getenv("TMPDIR");
    int r;
    snprintf(dir, sizeof(dir), "%s/ta-cli-XXXXXX", t && strlen(t) < 40 ? t : "/tmp");
    if (!mkdtemp(dir))
        return 1;
    r = cmocka_run_group_tests(tests, NULL, NULL);
    rmdir(dir);
    return r;
}
