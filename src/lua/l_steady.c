/* Placeholder: replaced by the module's own implementation. */
#include "lua/l_common.h"

void l_steady_open(lua_State *L) { (void)L; }

