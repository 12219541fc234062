/* Running chunks as lua.c does: one docall with a traceback message
 * handler and a SIGINT handler that only sets a hook (and l_interrupted
 * for long C loops), and one way of reporting errors. */
#ifndef FLANGE_RUN_H
#define FLANGE_RUN_H

#include <lua.h>

/* Prefix of error messages: "flange" in batch use, NULL at the prompt. */
extern const char *run_progname;

/* Call the function below narg arguments in protected mode with a
 * traceback; Ctrl-C during the call raises "interrupted!".  The SIGINT
 * disposition in force before the call is restored after it. */
int run_docall(lua_State *L, int narg, int nres);

/* Non-zero if the last run_docall saw a SIGINT. */
extern int run_interrupted;

/* If status is not LUA_OK, print the message on top of the stack to
 * stderr (prefixed with run_progname) and pop it.  Returns status. */
int run_report(lua_State *L, int status);

/* Print "progname: msg" (or just msg) to stderr. */
void run_message(const char *progname, const char *msg);

/* When standard output is a pipe whose reader has gone (flange x | head),
 * end the process as SIGPIPE would, silently.  Called before an error is
 * reported and at exit. */
void run_quit_if_stdout_gone(void);

#endif
