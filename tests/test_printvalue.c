/* How the prompt shows values: exact renderings worked out by hand from
 * the rules in printvalue.h (quoting, key order, depth, item and width
 * bounds, __tostring). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <lua.h>
#include <lauxlib.h>
#include <lualib.h>

#include "printvalue.h"

static int setup(void **state)
{
    lua_State *L = luaL_newstate();
    if (!L) return -1;
    luaL_openlibs(L);
    *state = L;
    return 0;
}

static int teardown(void **state)
{
    lua_close(*state);
    return 0;
}

/* Render the value of the Lua expression with options o. */
static const char *show(lua_State *L, const char *expr, const struct pv_opts *o)
{
    static char out[4096];
    char chunk[1024];
    snprintf(chunk, sizeof chunk, "return %s", expr);
    if (luaL_dostring(L, chunk) != LUA_OK) fail_msg("%s", lua_tostring(L, -1));
    pv_push(L, -1, o ? o : &pv_defaults);
    snprintf(out, sizeof out, "%s", lua_tostring(L, -1));
    lua_settop(L, 0);
    return out;
}

static void scalars(void **state)
{
    lua_State *L = *state;
    assert_string_equal(show(L, "42", NULL), "42");
    assert_string_equal(show(L, "1.5", NULL), "1.5");
    assert_string_equal(show(L, "2^63", NULL), "9.2233720368548e+18");
    assert_string_equal(show(L, "true", NULL), "true");
    assert_string_equal(show(L, "nil", NULL), "nil");
    /* strings are quoted with Lua's escapes */
    assert_string_equal(show(L, "'a\"b\\n\\t\\\\'", NULL), "\"a\\\"b\\n\\t\\\\\"");
    assert_string_equal(show(L, "'\\1\\127x'", NULL), "\"\\001\\127x\"");
}

static void tables_on_one_line(void **state)
{
    lua_State *L = *state;
    assert_string_equal(show(L, "{}", NULL), "{}");
    assert_string_equal(show(L, "{1, 2, 3}", NULL), "{1, 2, 3}");
    /* array part first, then numbers, then strings in byte order */
    assert_string_equal(show(L, "{10, 20, x = 1, ['a b'] = 2, [7] = 3, [0.5] = 4, B = 5}", NULL),
                        "{10, 20, [0.5] = 4, [7] = 3, B = 5, [\"a b\"] = 2, x = 1}");
    /* a keyword is not a name */
    assert_string_equal(show(L, "{['end'] = 1}", NULL), "{[\"end\"] = 1}");
    assert_string_equal(show(L, "{[true] = 1}", NULL), "{[true] = 1}");
    /* a hole ends the array part */
    assert_string_equal(show(L, "{1, nil, 3}", NULL), "{1, [3] = 3}");
}

static void depth_and_cycles(void **state)
{
    lua_State *L = *state;
    struct pv_opts o = pv_defaults;
    o.depth = 3;
    assert_string_equal(show(L, "{a = {b = {c = {d = 1}}}}", &o), "{a = {b = {c = {...}}}}");
    assert_string_equal(show(L, "{a = {b = {c = {}}}}", &o), "{a = {b = {c = {}}}}");
    /* a table inside itself, and a shared table that is not a cycle */
    assert_string_equal(show(L, "(function() local t = {1}; t.self = t; return t end)()", &o),
                        "{1, self = {...}}");
    assert_string_equal(show(L, "(function() local s = {1}; return {s, s} end)()", &o),
                        "{{1}, {1}}");
}

static void item_bound(void **state)
{
    lua_State *L = *state;
    struct pv_opts o = pv_defaults;
    o.items = 3;
    o.width = 200;
    assert_string_equal(show(L, "{1, 2, 3, 4, 5, x = 1}", &o), "{1, 2, 3, ... (3 more)}");
    assert_string_equal(show(L, "{a = 1, b = 2, c = 3, d = 4}", &o),
                        "{a = 1, b = 2, c = 3, ... (1 more)}");
}

static void string_bound(void **state)
{
    lua_State *L = *state;
    struct pv_opts o = pv_defaults;
    o.strmax = 10;
    assert_string_equal(show(L, "string.rep('x', 25)", &o), "\"xxxxxxxxxx...\" (25 bytes)");
    /* the cut does not split a UTF-8 sequence: 9 bytes + 'é' (2 bytes) */
    assert_string_equal(show(L, "'123456789\\u{e9}abc'", &o), "\"123456789...\" (14 bytes)");
    assert_string_equal(show(L, "'0123456789'", &o), "\"0123456789\"");
}

/* Every line of s is at most width columns. */
static void check_width(const char *s, int width)
{
    const char *p = s;
    while (*p) {
        const char *nl = strchr(p, '\n');
        size_t len = nl ? (size_t)(nl - p) : strlen(p);
        if ((int)len > width) fail_msg("line of %zu > %d: %.*s", len, width, (int)len, p);
        if (!nl) break;
        p = nl + 1;
    }
}

static void width_wraps(void **state)
{
    lua_State *L = *state;
    struct pv_opts o = pv_defaults;
    const char *s;
    o.width = 30;
    o.items = 100;
    /* 20 numbers of 3 characters: "{100, 101, ...}" is 101 columns, so it
     * breaks; the items pack as many to a line as fit in 30 columns with
     * their commas: "  100, 101, 102, 103, 104, 105," is 2 + 6*5 - 1 = 31
     * columns > 30, so 5 per line, 4 lines. */
    s = show(L, "(function() local t = {} for i = 100, 119 do t[#t+1] = i end return t end)()", &o);
    assert_string_equal(s, "{\n"
                           "  100, 101, 102, 103, 104,\n"
                           "  105, 106, 107, 108, 109,\n"
                           "  110, 111, 112, 113, 114,\n"
                           "  115, 116, 117, 118, 119\n"
                           "}");
    check_width(s, 30);
    /* named entries go one to a line, nested tables indent by two */
    s = show(L, "{alpha = {1, 2, 3}, beta = 'a long enough string value'}", &o);
    assert_string_equal(s, "{\n"
                           "  alpha = {1, 2, 3},\n"
                           "  beta = \"a long enough string value\"\n"
                           "}");
}

static void tostring_metamethods(void **state)
{
    lua_State *L = *state;
    assert_string_equal(show(L, "setmetatable({}, {__tostring = function() return 'T!' end})", NULL), "T!");
    /* a top-level object shows all its lines, one inside a table its first */
    assert_string_equal(show(L, "setmetatable({}, {__tostring = function() return 'a\\nb' end})", NULL),
                        "a\nb");
    assert_string_equal(show(L, "{setmetatable({}, {__tostring = function() return 'a\\nb' end})}", NULL),
                        "{a ...}");
    assert_string_equal(show(L, "setmetatable({}, {__name = 'My.Type', __tostring = function() return 'mine' end})", NULL),
                        "mine");
}

static void tostring_error_is_a_lua_error(void **state)
{
    lua_State *L = *state;
    int st;
    (void)luaL_dostring(L, "return {setmetatable({}, {__tostring = function() error('bad tostring') end})}");
    lua_pushcfunction(L, pv_print);
    lua_insert(L, 1);
    st = lua_pcall(L, 1, 0, 0);
    assert_int_not_equal(st, LUA_OK);
    assert_non_null(strstr(lua_tostring(L, -1), "bad tostring"));
    lua_settop(L, 0);
}

static void print_like_print(void **state)
{
    lua_State *L = *state;
    char tmpl[] = "/tmp/flange-pv-XXXXXX", buf[256] = { 0 };
    int fd = mkstemp(tmpl), saved = dup(STDOUT_FILENO);
    FILE *f;
    assert_true(fd >= 0);
    fflush(stdout);
    dup2(fd, STDOUT_FILENO);
    lua_pushcfunction(L, pv_print);
    (void)luaL_dostring(L, "return 'raw\\nstring', 3, {x = 'q'}");
    assert_int_equal(lua_pcall(L, 3, 0, 0), LUA_OK);
    fflush(stdout);
    dup2(saved, STDOUT_FILENO);
    close(saved);
    f = fdopen(fd, "r");
    rewind(f);
    assert_true(fread(buf, 1, sizeof buf - 1, f) > 0);
    fclose(f);
    unlink(tmpl);
    /* strings as they are, others rendered, tab-separated, one newline */
    assert_string_equal(buf, "raw\nstring\t3\t{x = \"q\"}\n");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(scalars),
        cmocka_unit_test(tables_on_one_line),
        cmocka_unit_test(depth_and_cycles),
        cmocka_unit_test(item_bound),
        cmocka_unit_test(string_bound),
        cmocka_unit_test(width_wraps),
        cmocka_unit_test(tostring_metamethods),
        cmocka_unit_test(tostring_error_is_a_lua_error),
        cmocka_unit_test(print_like_print),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
