/* The history file's place (FLANGE_HISTORY, XDG_STATE_HOME, HOME) and the
 * creation of its directories. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "history.h"

static void flange_history_first(void **state)
{
    char buf[256];
    (void)state;
    assert_int_equal(hist_path("/tmp/h", "/state", "/home/u", buf, sizeof buf), 0);
    assert_string_equal(buf, "/tmp/h");
    /* relative is taken as given: it is the user's explicit choice */
    assert_int_equal(hist_path("rel/h", NULL, NULL, buf, sizeof buf), 0);
    assert_string_equal(buf, "rel/h");
}

static void xdg_state_home_next(void **state)
{
    char buf[256];
    (void)state;
    assert_int_equal(hist_path(NULL, "/state", "/home/u", buf, sizeof buf), 0);
    assert_string_equal(buf, "/state/flange/history");
    /* empty FLANGE_HISTORY counts as unset */
    assert_int_equal(hist_path("", "/state", "/home/u", buf, sizeof buf), 0);
    assert_string_equal(buf, "/state/flange/history");
}

static void home_default(void **state)
{
    char buf[256];
    (void)state;
    assert_int_equal(hist_path(NULL, NULL, "/home/u", buf, sizeof buf), 0);
    assert_string_equal(buf, "/home/u/.local/state/flange/history");
    /* the XDG rules ignore empty and relative values */
    assert_int_equal(hist_path(NULL, "", "/home/u", buf, sizeof buf), 0);
    assert_string_equal(buf, "/home/u/.local/state/flange/history");
    assert_int_equal(hist_path(NULL, "state", "/home/u", buf, sizeof buf), 0);
    assert_string_equal(buf, "/home/u/.local/state/flange/history");
}

static void nowhere(void **state)
{
    char buf[16];
    (void)state;
    assert_int_equal(hist_path(NULL, NULL, NULL, buf, sizeof buf), -1);
    assert_int_equal(hist_path(NULL, NULL, "", buf, sizeof buf), -1);
    /* "/home/u/.local/state/flange/history" needs 36 bytes */
    assert_int_equal(hist_path(NULL, NULL, "/home/u", buf, sizeof buf), -2);
}

static void mkdirs(void **state)
{
    char tmpl[] = "/tmp/flange-test-hist-XXXXXX", path[256], file[256];
    struct stat st;
    FILE *f;
    (void)state;
    assert_non_null(mkdtemp(tmpl));
    snprintf(path, sizeof path, "%s/a/b/c/history", tmpl);
    assert_int_equal(hist_mkdirs(path), 0);
    snprintf(file, sizeof file, "%s/a/b/c", tmpl);
    assert_int_equal(stat(file, &st), 0);
    assert_true(S_ISDIR(st.st_mode));
    assert_int_equal(st.st_mode & 0777, 0700);
    /* again: the directories exist, nothing to do */
    assert_int_equal(hist_mkdirs(path), 0);
    /* a plain file where a directory should be */
    snprintf(file, sizeof file, "%s/plain", tmpl);
    f = fopen(file, "w");
    assert_non_null(f);
    fclose(f);
    snprintf(path, sizeof path, "%s/plain/x/history", tmpl);
    assert_int_equal(hist_mkdirs(path), ENOTDIR);
    /* a bare file name needs no directory */
    assert_int_equal(hist_mkdirs("history"), 0);
    assert_int_equal(hist_mkdirs("/history"), 0);
    snprintf(path, sizeof path, "rm -rf '%s'", tmpl);
    assert_int_equal(system(path), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(flange_history_first),
        cmocka_unit_test(xdg_state_home_next),
        cmocka_unit_test(home_default),
        cmocka_unit_test(nowhere),
        cmocka_unit_test(mkdirs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
