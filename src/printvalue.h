/* How the prompt shows values: tables pretty-printed to a bounded depth and
 * number of items, strings inside tables quoted and shortened, userdata
 * through __tostring.  No terminal here: the caller gives the width. */
#ifndef FLANGE_PRINTVALUE_H
#define FLANGE_PRINTVALUE_H

#include <lua.h>

struct pv_opts {
    int depth;    /* tables nested deeper than this show as {...} */
    int items;    /* entries shown per table; the rest are counted */
    int width;    /* a table fits on one line if it ends before this column */
    int strmax;   /* bytes of a string shown inside a table */
};

/* depth 3, items 40, width 80, strmax 60; pv_print uses these, and the
 * prompt sets width to the terminal's. */
extern struct pv_opts pv_defaults;

/* Lua's reserved words, NULL-terminated (also offered by completion). */
extern const char *const pv_keywords[];

/* Push the rendering of the value at idx, as a value inside a table would
 * be shown (strings quoted).  May call __tostring, so run it protected. */
void pv_push(lua_State *L, int idx, const struct pv_opts *o);

/* A lua_CFunction like print: writes its arguments to stdout separated by
 * tabs, strings as they are and every other value through pv_push. */
int pv_print(lua_State *L);

#endif
