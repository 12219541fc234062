/* Completion candidates on a state set up by hand: globals and keywords,
 * fields after '.', methods of a flange-like object after ':', the
 * hidden '_' names, and paths that must give nothing (without running any
 * Lua code). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <string.h>
#include <lua.h>
#include <lauxlib.h>
#include <lualib.h>

#include "complete.h"

static int method(lua_State *L) { (void)L; return 0; }

static int setup(void **state)
{
    static const luaL_Reg methods[] = {
        { "plot", method }, { "print_summary", method }, { "write", method },
        { "max", method }, { NULL, NULL }
    };
    lua_State *L = luaL_newstate();
    if (!L) return -1;
    luaL_openlibs(L);
    if (luaL_dostring(L,
            "flange = { version = '0.1.0', _modules = function() end,"
            "  profile = { conical = function() end, poly = function() end },"
            "  units = { ft = 12, mile = 63360 } }\n"
            "s = 'text'\n"
            "obj = setmetatable({ own = 1 }, { __index = { inherited = function() end } })\n"
            "trap = setmetatable({}, { __index = function() error('ran code') end })\n"
            "funnel = 1\n") != LUA_OK)
        return -1;
    /* a userdata like a flange.Result: metatable with methods and __index */
    lua_newuserdatauv(L, 1, 0);
    luaL_newmetatable(L, "flange.Result");
    luaL_newlib(L, methods);
    lua_pushvalue(L, -1);
    lua_setfield(L, -3, "methods");
    lua_setfield(L, -2, "__index");
    lua_setmetatable(L, -2);
    lua_setglobal(L, "res");
    *state = L;
    return 0;
}

static int teardown(void **state)
{
    lua_close(*state);
    return 0;
}

/* The candidates as one string "a b c" and the append character. */
static const char *cands(lua_State *L, const char *word, char *append)
{
    static char out[2048];
    struct cmpl c;
    int top = lua_gettop(L);
    assert_int_equal(cmpl_candidates(L, word, &c), 0);
    assert_int_equal(lua_gettop(L), top);
    out[0] = '\0';
    for (size_t i = 0; i < c.n; i++) {
        if (i) strcat(out, " ");
        strncat(out, c.words[i], sizeof out - strlen(out) - 2);
    }
    assert_null(c.words[c.n]);
    if (append) *append = c.append;
    cmpl_free(&c);
    return out;
}

static void globals_and_keywords(void **state)
{
    lua_State *L = *state;
    char a;
    assert_string_equal(cands(L, "pri", &a), "print");
    assert_int_equal(a, '(');
    assert_string_equal(cands(L, "fl", &a), "flange");
    assert_int_equal(a, '.');
    /* a keyword and a global share the prefix: sorted, no append */
    assert_string_equal(cands(L, "fun", &a), "function funnel");
    assert_int_equal(a, 0);
    assert_string_equal(cands(L, "whil", &a), "while");
    assert_int_equal(a, ' ');
    assert_string_equal(cands(L, "re", &a), "repeat require res return");
    assert_string_equal(cands(L, "nothing_here", &a), "");
}

static void fields_after_dot(void **state)
{
    lua_State *L = *state;
    char a;
    assert_string_equal(cands(L, "flange.pro", &a), "flange.profile");
    assert_int_equal(a, '.');
    assert_string_equal(cands(L, "flange.profile.", &a), "flange.profile.conical flange.profile.poly");
    assert_string_equal(cands(L, "flange.profile.co", &a), "flange.profile.conical");
    assert_int_equal(a, '(');
    assert_string_equal(cands(L, "flange.units.m", &a), "flange.units.mile");
    assert_int_equal(a, ' ');
    /* fields reached through an __index table */
    assert_string_equal(cands(L, "obj.", &a), "obj.inherited obj.own");
    /* an __index function is never called */
    assert_string_equal(cands(L, "trap.", &a), "");
    assert_string_equal(cands(L, "trap.x.", &a), "");
}

static void hidden_names(void **state)
{
    lua_State *L = *state;
    assert_null(strstr(cands(L, "flange.", NULL), "_modules"));
    assert_string_equal(cands(L, "flange._", NULL), "flange._modules");
    assert_null(strstr(cands(L, "", NULL), "_G"));
    assert_non_null(strstr(cands(L, "_", NULL), "_G"));
}

static void methods_after_colon(void **state)
{
    lua_State *L = *state;
    char a;
    assert_string_equal(cands(L, "res:", &a), "res:max res:plot res:print_summary res:write");
    assert_string_equal(cands(L, "res:pl", &a), "res:plot");
    assert_int_equal(a, '(');
    /* fields of a userdata are not offered after '.' */
    assert_string_equal(cands(L, "res.", &a), "");
    /* a string's methods are the string library */
    assert_string_equal(cands(L, "s:up", &a), "s:upper");
    /* a table's methods are its function fields */
    assert_string_equal(cands(L, "obj:", &a), "obj:inherited");
    assert_string_equal(cands(L, "flange.profile:c", &a), "flange.profile:conical");
}

static void paths_that_give_nothing(void **state)
{
    lua_State *L = *state;
    assert_string_equal(cands(L, "res:plot.", NULL), "");
    assert_string_equal(cands(L, "res:x:", NULL), "");
    assert_string_equal(cands(L, "1.5", NULL), "");
    assert_string_equal(cands(L, "flange..x", NULL), "");
    assert_string_equal(cands(L, "nope.x", NULL), "");
    assert_string_equal(cands(L, "flange.version.", NULL), "");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(globals_and_keywords),
        cmocka_unit_test(fields_after_dot),
        cmocka_unit_test(hidden_names),
        cmocka_unit_test(methods_after_colon),
        cmocka_unit_test(paths_that_give_nothing),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
