/* Completion candidates for the prompt, apart from readline so they can be
 * tested: global names and keywords, fields of tables after '.', methods of
 * flange objects (their metatable's "methods" table) after ':'. */
#ifndef FLANGE_COMPLETE_H
#define FLANGE_COMPLETE_H

#include <stddef.h>
#include <lua.h>

struct cmpl {
    char **words;   /* sorted, unique, NULL-terminated, each a whole word */
    size_t n;
    char append;    /* for a single candidate: what to type after it:
                     * '(' a function, '.' a table, ' ' other, 0 nothing */
};

/* Candidates for word, the text before the cursor back to a separator:
 * "pri", "flange.profile.co", "res:pl".  Runs no Lua code (raw reads,
 * __index chains of tables, metatable "methods" only).  Names starting
 * with '_' are offered only when the typed part starts with '_'.  Returns
 * 0, or -1 when out of memory; c is then empty.  cmpl_free releases it. */
int cmpl_candidates(lua_State *L, const char *word, struct cmpl *c);
void cmpl_free(struct cmpl *c);

#endif
