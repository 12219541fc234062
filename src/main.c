/* PLACEHOLDER shell (the command issue replaces it): flange [-e chunk]
 * [script [args...]] with protected calls and Lua's exit conventions. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lua.h>
#include <lauxlib.h>
#include <lualib.h>

int luaopen_flange(lua_State *L);

static int msghandler(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (!msg) msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    luaL_traceback(L, L, msg, 1);
    return 1;
}

static int docall(lua_State *L, int narg)
{
    int base = lua_gettop(L) - narg, st;
    lua_pushcfunction(L, msghandler);
    lua_insert(L, base);
    st = lua_pcall(L, narg, 0, base);
    lua_remove(L, base);
    if (st != LUA_OK) {
        fprintf(stderr, "flange: %s\n", lua_tostring(L, -1));
        lua_pop(L, 1);
    }
    return st;
}

static int pmain(lua_State *L)
{
    int argc = (int)lua_tointeger(L, 1);
    char **argv = lua_touserdata(L, 2);
    int i;
    luaL_openlibs(L);
    if (getenv("FLANGE_PATH")) {
        lua_getglobal(L, "package");
        lua_pushfstring(L, "%s;", getenv("FLANGE_PATH"));
        lua_getfield(L, -2, "path");
        lua_concat(L, 2);
        lua_setfield(L, -2, "path");
        lua_pop(L, 1);
    }
    luaL_requiref(L, "flange", luaopen_flange, 1);
    lua_pop(L, 1);
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-e") == 0 && i + 1 < argc) {
            if (luaL_loadstring(L, argv[++i]) != LUA_OK || docall(L, 0) != LUA_OK) {
                lua_pushboolean(L, 0);
                return 1;
            }
        } else break;
    }
    if (i < argc || argc == 1) {
        const char *script = i < argc ? argv[i] : NULL;
        if (script && strcmp(script, "-") == 0) script = NULL;
        lua_createtable(L, argc - i, i + 1);
        for (int k = 0; k < argc; k++) {
            lua_pushstring(L, argv[k]);
            lua_rawseti(L, -2, k - i);
        }
        lua_setglobal(L, "arg");
        if (luaL_loadfile(L, script) != LUA_OK) {
            fprintf(stderr, "flange: %s\n", lua_tostring(L, -1));
            lua_pushboolean(L, 0);
            return 1;
        }
        for (int k = i + 1; k < argc; k++) lua_pushstring(L, argv[k]);
        if (docall(L, argc > i ? argc - i - 1 : 0) != LUA_OK) {
            lua_pushboolean(L, 0);
            return 1;
        }
    }
    lua_pushboolean(L, 1);
    return 1;
}

int main(int argc, char **argv)
{
    lua_State *L = luaL_newstate();
    int ok;
    if (!L) { fprintf(stderr, "flange: cannot create state\n"); return 1; }
    lua_pushcfunction(L, pmain);
    lua_pushinteger(L, argc);
    lua_pushlightuserdata(L, argv);
    ok = lua_pcall(L, 2, 1, 0) == LUA_OK && lua_toboolean(L, -1);
    if (!ok && lua_type(L, -1) == LUA_TSTRING) fprintf(stderr, "flange: %s\n", lua_tostring(L, -1));
    lua_close(L);
    return ok ? 0 : 1;
}
