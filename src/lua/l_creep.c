/* Placeholder: replaced by the module's own implementation. */
#include "lua/l_common.h"

void l_creep_open(lua_State *L) { (void)L; }

creep_t *l_creep_check(lua_State *L, int idx, const char *fn, const char *field)
{ (void)idx; luaL_error(L, "%s: field %s: creep laws are not implemented yet", fn, field); return NULL; }
