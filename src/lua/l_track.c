/* PLACEHOLDER for the schedule issue: flange.track{radius = R [, length = L]}. */
#include <math.h>
#include "lua/l_common.h"

static int l_track_gc(lua_State *L)
{
    track_t **p = luaL_checkudata(L, 1, L_TRACK_MT);
    track_free(*p);
    *p = NULL;
    return 0;
}

track_t *l_track_check(lua_State *L, int idx, const char *fn, const char *field)
{
    track_t **p = luaL_testudata(L, idx, L_TRACK_MT);
    if (!p || !*p)
        l_field_error(L, fn, field, "a track (flange.track{...})", idx);
    return *p;
}

static int l_track_new(lua_State *L)
{
    static const char *const fields[] = { "radius", "length", NULL };
    const char *fn = "flange.track";
    double R, len;
    track_t **p;
    l_check_table(L, 1, fn, NULL);
    l_check_fields(L, 1, fn, fields, 0);
    R = l_get_number(L, 1, fn, "radius", L_REQUIRED | L_NONZERO, 0);
    len = l_get_number(L, 1, fn, "length", L_POSITIVE, 63360);
    p = lua_newuserdatauv(L, sizeof *p, 1);
    *p = NULL;
    luaL_setmetatable(L, L_TRACK_MT);
    *p = track_constant(1.0 / R, len);
    if (!*p) return luaL_error(L, "%s: out of memory", fn);
    return 1;
}

#define GETTER(name, expr) \
    static int l_track_##name(lua_State *L) { \
        track_t *t = l_track_check(L, 1, "Track:" #name, "self"); \
        double s = luaL_optnumber(L, 2, 0); (void)s; \
        lua_pushnumber(L, expr); return 1; }
GETTER(curvature, track_curvature(t, s))
GETTER(heading, track_heading(t, s))
GETTER(cant, track_cant(t, s))
GETTER(length, track_length(t))

void l_track_open(lua_State *L)
{
    static const luaL_Reg methods[] = {
        { "curvature", l_track_curvature }, { "heading", l_track_heading },
        { "cant", l_track_cant }, { "length", l_track_length }, { NULL, NULL }
    };
    if (luaL_newmetatable(L, L_TRACK_MT)) {
        lua_pushcfunction(L, l_track_gc);
        lua_setfield(L, -2, "__gc");
        luaL_newlib(L, methods);
        lua_setfield(L, -2, "__index");
    }
    lua_pop(L, 1);
    lua_pushcfunction(L, l_track_new);
    lua_setfield(L, -2, "track");
}
