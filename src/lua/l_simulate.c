/* Placeholder: replaced by the module's own implementation. */
#include "lua/l_common.h"

void l_simulate_open(lua_State *L) { (void)L; }

result_t *l_result_check(lua_State *L, int idx, const char *fn)
{ (void)idx; luaL_error(L, "%s: results are not implemented yet", fn); return NULL; }
void l_result_push(lua_State *L, result_t *r) { (void)r; luaL_error(L, "results are not implemented yet"); }
