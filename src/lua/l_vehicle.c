/* Placeholder: replaced by the module's own implementation. */
#include "lua/l_common.h"

void l_vehicle_open(lua_State *L) { (void)L; }

const vehicle_t *l_vehicle_check(lua_State *L, int idx, const char *fn, const char *field)
{ (void)idx; luaL_error(L, "%s: field %s: vehicles are not implemented yet", fn, field); return NULL; }
