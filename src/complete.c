/* Completion candidates.  The Lua work runs under lua_pcall so that a
 * memory error cannot jump out through readline. */
#include <stdlib.h>
#include <string.h>
#include <lauxlib.h>

#include "complete.h"
#include "printvalue.h"

#define MAX_HOPS 16   /* __index chains followed */

static int is_ident(const char *s, size_t len)
{
    if (len == 0) return 0;
    for (size_t i = 0; i < len; i++) {
        char ch = s[i];
        int alpha = ch == '_' || (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z');
        if (!alpha && !(i > 0 && ch >= '0' && ch <= '9')) return 0;
    }
    return 1;
}

static char append_for(int type)
{
    switch (type) {
    case LUA_TFUNCTION: return '(';
    case LUA_TTABLE: return '.';
    case LUA_TUSERDATA: return 0;
    default: return ' ';
    }
}

/* Push the metatable's "methods" or "__index" (raw) if it is a table, else
 * nothing; returns 1 if pushed. */
static int push_meta_table(lua_State *L, int idx, const char *field)
{
    if (!lua_getmetatable(L, idx)) return 0;
    lua_pushstring(L, field);
    if (lua_rawget(L, -2) == LUA_TTABLE) {
        lua_remove(L, -2);
        return 1;
    }
    lua_pop(L, 2);
    return 0;
}

/* Replace the value on top by its field name: raw, then through __index
 * tables; nil when absent or not reachable without running code. */
static void get_field(lua_State *L, const char *name, size_t len)
{
    for (int hops = 0; hops < MAX_HOPS; hops++) {
        if (lua_type(L, -1) == LUA_TTABLE) {
            lua_pushlstring(L, name, len);
            if (lua_rawget(L, -2) != LUA_TNIL) {
                lua_remove(L, -2);
                return;
            }
            lua_pop(L, 1);
        }
        if (!push_meta_table(L, -1, "__index")) break;
        lua_remove(L, -2);
    }
    lua_pop(L, 1);
    lua_pushnil(L);
}

/* Add to set (a table name -> append char) the keys of the table on top
 * matching prefix; only_functions for methods.  Pops the table. */
static void add_keys(lua_State *L, int set, const char *prefix, size_t plen,
                     int only_functions, int method)
{
    int t = lua_gettop(L);
    lua_pushnil(L);
    while (lua_next(L, t)) {
        size_t klen;
        const char *k;
        int vtype = lua_type(L, -1);
        lua_pop(L, 1);
        if (lua_type(L, -1) != LUA_TSTRING) continue;
        k = lua_tolstring(L, -1, &klen);
        if (!is_ident(k, klen) || klen < plen || memcmp(k, prefix, plen) != 0) continue;
        if (k[0] == '_' && (plen == 0 || prefix[0] != '_')) continue;
        if (only_functions && vtype != LUA_TFUNCTION) continue;
        lua_pushvalue(L, -1);
        lua_pushinteger(L, method ? '(' : append_for(vtype));
        lua_rawset(L, set);
    }
    lua_pop(L, 1);
}

/* The fields of a table and of its __index tables. */
static void add_fields(lua_State *L, int obj, int set, const char *prefix,
                       size_t plen, int only_functions, int method)
{
    lua_pushvalue(L, obj);
    for (int hops = 0; hops < MAX_HOPS; hops++) {
        if (lua_type(L, -1) == LUA_TTABLE) {
            lua_pushvalue(L, -1);
            add_keys(L, set, prefix, plen, only_functions, method);
        }
        if (!push_meta_table(L, -1, "__index")) break;
        lua_remove(L, -2);
    }
    lua_pop(L, 1);
}

struct job {
    const char *word;
};

/* Leaves on the stack: the set, and the length of the part before the
 * typed prefix (an integer). */
static int collect(lua_State *L)
{
    const struct job *j = lua_touserdata(L, 1);
    const char *w = j->word;
    const char *sep = NULL, *prefix;
    size_t plen;
    int set, obj;

    for (const char *p = w; *p; p++)
        if (*p == '.' || *p == ':') sep = p;
    prefix = sep ? sep + 1 : w;
    plen = strlen(prefix);
    lua_newtable(L);
    set = lua_gettop(L);
    if (!sep) {
        lua_pushglobaltable(L);
        obj = lua_gettop(L);
        add_fields(L, obj, set, prefix, plen, 0, 0);
        for (const char *const *k = pv_keywords; *k; k++)
            if (strncmp(*k, prefix, plen) == 0) {
                lua_pushinteger(L, ' ');
                lua_setfield(L, set, *k);
            }
        lua_settop(L, set);
        lua_pushinteger(L, 0);
        return 2;
    }
    /* resolve the path before the separator: names joined by '.' */
    lua_pushglobaltable(L);
    for (const char *p = w; p < sep; ) {
        const char *e = p;
        while (e < sep && *e != '.' && *e != ':') e++;
        if ((e < sep && *e == ':') || !is_ident(p, (size_t)(e - p))) {
            lua_settop(L, set);
            lua_pushinteger(L, 0);
            return 2;
        }
        get_field(L, p, (size_t)(e - p));
        p = e + 1;
    }
    obj = lua_gettop(L);
    if (*sep == '.') {
        if (lua_type(L, obj) == LUA_TTABLE) add_fields(L, obj, set, prefix, plen, 0, 0);
    } else if (lua_type(L, obj) == LUA_TUSERDATA || lua_type(L, obj) == LUA_TTABLE ||
               lua_type(L, obj) == LUA_TSTRING) {
        if (push_meta_table(L, obj, "methods")) add_keys(L, set, prefix, plen, 1, 1);
        add_fields(L, obj, set, prefix, plen, 1, 1);
    }
    lua_settop(L, set);
    lua_pushinteger(L, (lua_Integer)(prefix - w));
    return 2;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

void cmpl_free(struct cmpl *c)
{
    if (!c) return;
    if (c->words)
        for (size_t i = 0; i < c->n; i++) free(c->words[i]);
    free(c->words);
    c->words = NULL;
    c->n = 0;
    c->append = 0;
}

int cmpl_candidates(lua_State *L, const char *word, struct cmpl *c)
{
    struct job j = { word };
    int top = lua_gettop(L), set;
    size_t n = 0, head;
    memset(c, 0, sizeof *c);
    lua_pushcfunction(L, collect);
    lua_pushlightuserdata(L, &j);
    if (lua_pcall(L, 1, 2, 0) != LUA_OK) {
        lua_settop(L, top);
        return -1;
    }
    set = top + 1;
    head = (size_t)lua_tointeger(L, top + 2);
    lua_pushnil(L);
    while (lua_next(L, set)) { n++; lua_pop(L, 1); }
    c->words = calloc(n + 1, sizeof *c->words);
    if (!c->words) { lua_settop(L, top); return -1; }
    lua_pushnil(L);
    while (lua_next(L, set)) {
        size_t klen;
        const char *k = lua_tolstring(L, -2, &klen);
        char *s = malloc(head + klen + 1);
        if (!s) { lua_settop(L, top); cmpl_free(c); return -1; }
        memcpy(s, word, head);
        memcpy(s + head, k, klen + 1);
        c->append = (char)lua_tointeger(L, -1);
        c->words[c->n++] = s;
        lua_pop(L, 1);
    }
    lua_settop(L, top);
    qsort(c->words, c->n, sizeof *c->words, cmp_str);
    if (c->n != 1) c->append = 0;
    return 0;
}
