/* The interactive prompt: GNU readline editing and completion, history
 * kept across runs, continuation lines, values printed.  On a terminal
 * readline is used; otherwise lines are read plainly (flange -i < file). */
#ifndef FLANGE_REPL_H
#define FLANGE_REPL_H

#include <lua.h>

/* Read, evaluate and print until end of input (Ctrl-D).  Ctrl-C at the
 * prompt drops the line (and any unfinished chunk); during a chunk it
 * interrupts the chunk.  The history file is chosen by hist_path from
 * FLANGE_HISTORY, XDG_STATE_HOME and HOME. */
void repl_run(lua_State *L);

#endif
