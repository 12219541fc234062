/* Option parsing: the order of actions, joined and separate arguments, the
 * script index that the arg table is built from, and every usage error. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <string.h>

#include "cli.h"

#define ARGV(...) char *argv[] = { "flange", __VA_ARGS__, NULL }; \
                  int argc = (int)(sizeof argv / sizeof *argv) - 1

static int parse(struct cli *c, int argc, char **argv, char *err)
{
    return cli_parse(c, argc, argv, err, 128);
}

static void no_arguments(void **state)
{
    char *argv[] = { "flange", NULL };
    struct cli c;
    char err[128];
    (void)state;
    assert_int_equal(parse(&c, 1, argv, err), CLI_OK);
    assert_int_equal(c.script, 0);
    assert_int_equal(c.nactions, 0);
    assert_false(c.interactive || c.quiet || c.version || c.script_stdin);
    assert_null(c.terminal);
    assert_null(c.outdir);
    cli_free(&c);
}

static void actions_in_order_then_script(void **state)
{
    ARGV("-e", "x=1", "-l", "m", "-ey=2", "-lg=mod", "run.lua", "a", "-e", "b");
    struct cli c;
    char err[128];
    (void)state;
    assert_int_equal(parse(&c, argc, argv, err), CLI_OK);
    assert_int_equal(c.nactions, 4);
    assert_int_equal(c.actions[0].kind, CLI_CHUNK);
    assert_string_equal(c.actions[0].arg, "x=1");
    assert_int_equal(c.actions[1].kind, CLI_MODULE);
    assert_string_equal(c.actions[1].arg, "m");
    assert_string_equal(c.actions[2].arg, "y=2");
    assert_int_equal(c.actions[3].kind, CLI_MODULE);
    assert_string_equal(c.actions[3].arg, "g=mod");
    /* the script, and what follows it is the script's, options or not */
    assert_int_equal(c.script, 7);
    assert_string_equal(argv[c.script], "run.lua");
    assert_false(c.script_stdin);
    cli_free(&c);
}

static void flags_grouped_and_valued(void **state)
{
    ARGV("-iq", "-v", "-t", "png", "-o/tmp/out");
    struct cli c;
    char err[128];
    (void)state;
    assert_int_equal(parse(&c, argc, argv, err), CLI_OK);
    assert_true(c.interactive);
    assert_true(c.quiet);
    assert_true(c.version);
    assert_string_equal(c.terminal, "png");
    assert_string_equal(c.outdir, "/tmp/out");
    assert_int_equal(c.script, 0);
    cli_free(&c);
}

static void dash_is_stdin_and_double_dash_ends_options(void **state)
{
    struct cli c;
    char err[128];
    (void)state;
    {
        ARGV("-q", "-", "x");
        assert_int_equal(parse(&c, argc, argv, err), CLI_OK);
        assert_int_equal(c.script, 2);
        assert_true(c.script_stdin);
        cli_free(&c);
    }
    {   /* after --, "-" is a file of that name */
        ARGV("--", "-", "x");
        assert_int_equal(parse(&c, argc, argv, err), CLI_OK);
        assert_int_equal(c.script, 2);
        assert_false(c.script_stdin);
        cli_free(&c);
    }
    {
        ARGV("--", "-e");
        assert_int_equal(parse(&c, argc, argv, err), CLI_OK);
        assert_int_equal(c.script, 2);
        assert_int_equal(c.nactions, 0);
        cli_free(&c);
    }
    {   /* -- at the end: no script */
        ARGV("-e", "x", "--");
        assert_int_equal(parse(&c, argc, argv, err), CLI_OK);
        assert_int_equal(c.script, 0);
        assert_int_equal(c.nactions, 1);
        cli_free(&c);
    }
}

static void help_wins(void **state)
{
    ARGV("-q", "-h", "-x");
    struct cli c;
    char err[128];
    (void)state;
    assert_int_equal(parse(&c, argc, argv, err), CLI_HELP);
    cli_free(&c);
}

static void expect_usage(char **argv, int argc, const char *reason)
{
    struct cli c;
    char err[128];
    assert_int_equal(cli_parse(&c, argc, argv, err, sizeof err), CLI_USAGE_ERROR);
    if (!strstr(err, reason)) fail_msg("message '%s' lacks '%s'", err, reason);
    cli_free(&c);
}

static void usage_errors(void **state)
{
    (void)state;
    { ARGV("-x"); expect_usage(argv, argc, "unknown option '-x'"); }
    { ARGV("-iz"); expect_usage(argv, argc, "unknown option '-iz'"); }
    { ARGV("--x"); expect_usage(argv, argc, "unknown option '--x'"); }
    { ARGV("-e"); expect_usage(argv, argc, "option '-e' needs an argument"); }
    { ARGV("-q", "-o"); expect_usage(argv, argc, "option '-o' needs an argument"); }
    { ARGV("-t", "jpeg"); expect_usage(argv, argc, "unknown terminal 'jpeg'"); }
    { ARGV("-tPNG"); expect_usage(argv, argc, "unknown terminal 'PNG'"); }
    { ARGV("-l", "=m"); expect_usage(argv, argc, "bad module name '=m'"); }
    { ARGV("-l", "g="); expect_usage(argv, argc, "bad module name 'g='"); }
    { ARGV("-o", ""); expect_usage(argv, argc, "empty directory"); }
    /* an error is found even when a script follows */
    { ARGV("-x", "s.lua"); expect_usage(argv, argc, "'-x'"); }
}

static void terminals(void **state)
{
    (void)state;
    assert_true(cli_terminal_ok("dumb"));
    assert_true(cli_terminal_ok("png"));
    assert_true(cli_terminal_ok("svg"));
    assert_true(cli_terminal_ok("pdf"));
    assert_true(cli_terminal_ok("none"));
    assert_false(cli_terminal_ok(""));
    assert_false(cli_terminal_ok("x11"));
    assert_false(cli_terminal_ok("pngx"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(no_arguments),
        cmocka_unit_test(actions_in_order_then_script),
        cmocka_unit_test(flags_grouped_and_valued),
        cmocka_unit_test(dash_is_stdin_and_double_dash_ends_options),
        cmocka_unit_test(help_wins),
        cmocka_unit_test(usage_errors),
        cmocka_unit_test(terminals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
