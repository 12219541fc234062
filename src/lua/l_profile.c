/* Placeholder: replaced by the module's own implementation. */
#include "lua/l_common.h"

void l_profile_open(lua_State *L) { (void)L; }

profile_t *l_profile_check(lua_State *L, int idx, const char *fn, const char *field)
{ (void)idx; luaL_error(L, "%s: field %s: profiles are not implemented yet", fn, field); return NULL; }
void l_profile_push(lua_State *L, profile_t *p) { (void)p; luaL_error(L, "profiles are not implemented yet"); }
