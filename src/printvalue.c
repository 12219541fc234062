/* Rendering values for the prompt.  Every piece of text is a Lua string on
 * the stack, so an error in a __tostring (or memory) leaks nothing. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <lauxlib.h>

#include "printvalue.h"

struct pv_opts pv_defaults = { 3, 40, 80, 60 };

const char *const pv_keywords[] = {
    "and", "break", "do", "else", "elseif", "end", "false", "for",
    "function", "goto", "if", "in", "local", "nil", "not", "or",
    "repeat", "return", "then", "true", "until", "while", NULL
};

static int is_keyword(const char *s)
{
    for (const char *const *k = pv_keywords; *k; k++)
        if (strcmp(s, *k) == 0) return 1;
    return 0;
}

static int is_name(const char *s, size_t len)
{
    if (len == 0 || strlen(s) != len) return 0;
    if (!(s[0] == '_' || (s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z')))
        return 0;
    for (size_t i = 1; i < len; i++) {
        char c = s[i];
        if (!(c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
              (c >= '0' && c <= '9')))
            return 0;
    }
    return !is_keyword(s);
}

/* Push s quoted with Lua escapes, cut after max bytes (at a UTF-8 start). */
static void push_quoted(lua_State *L, const char *s, size_t len, int max)
{
    luaL_Buffer b;
    size_t n = len;
    if (max > 0 && len > (size_t)max) {
        n = (size_t)max;
        while (n > 0 && ((unsigned char)s[n] & 0xC0) == 0x80) n--;
    }
    luaL_buffinit(L, &b);
    luaL_addchar(&b, '"');
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        char esc[8];
        switch (c) {
        case '"': luaL_addstring(&b, "\\\""); break;
        case '\\': luaL_addstring(&b, "\\\\"); break;
        case '\n': luaL_addstring(&b, "\\n"); break;
        case '\r': luaL_addstring(&b, "\\r"); break;
        case '\t': luaL_addstring(&b, "\\t"); break;
        default:
            if (c < 32 || c == 127) {
                snprintf(esc, sizeof esc, "\\%03d", c);
                luaL_addstring(&b, esc);
            } else {
                luaL_addchar(&b, (char)c);
            }
        }
    }
    if (n < len) {
        char tail[48];
        snprintf(tail, sizeof tail, "...\" (%zu bytes)", len);
        luaL_addstring(&b, tail);
    } else {
        luaL_addchar(&b, '"');
    }
    luaL_pushresult(&b);
}

/* Keep only the first line of a multi-line text (nested __tostring). */
static void first_line(lua_State *L)
{
    size_t len;
    const char *s = lua_tolstring(L, -1, &len);
    const char *nl = memchr(s, '\n', len);
    if (nl) {
        lua_pushlstring(L, s, (size_t)(nl - s));
        lua_pushliteral(L, " ...");
        lua_concat(L, 2);
        lua_remove(L, -2);
    }
}

/* Sort keys: numbers, then strings, then booleans, then the rest. */
struct key {
    int rank;
    lua_Number num;
    const char *s;
    size_t len;
    const void *p;
    int slot;            /* index in the keys table */
};

static int key_cmp(const void *a, const void *b)
{
    const struct key *x = a, *y = b;
    if (x->rank != y->rank) return x->rank - y->rank;
    switch (x->rank) {
    case 0: return (x->num > y->num) - (x->num < y->num);
    case 1: {
        size_t m = x->len < y->len ? x->len : y->len;
        int c = memcmp(x->s, y->s, m);
        return c ? c : (x->len > y->len) - (x->len < y->len);
    }
    case 2: return (x->num > y->num) - (x->num < y->num);
    default: return (x->p > y->p) - (x->p < y->p);
    }
}

static void render(lua_State *L, int idx, const struct pv_opts *o,
                   int depth, int indent, int col, int seen);

/* Push "key = " or "[key] = " for the key at idx. */
static void push_key(lua_State *L, int idx, const struct pv_opts *o)
{
    if (lua_type(L, idx) == LUA_TSTRING) {
        size_t len;
        const char *s = lua_tolstring(L, idx, &len);
        if (is_name(s, len)) {
            lua_pushfstring(L, "%s = ", s);
            return;
        }
        push_quoted(L, s, len, o->strmax);
    } else {
        luaL_tolstring(L, idx, NULL);
        first_line(L);
    }
    lua_pushliteral(L, "[");
    lua_insert(L, -2);
    lua_pushliteral(L, "] = ");
    lua_concat(L, 3);
}

static int has_newline(lua_State *L, int idx)
{
    size_t len;
    const char *s = lua_tolstring(L, idx, &len);
    return memchr(s, '\n', len) != NULL;
}

/* Lay out the parts (array at index parts, nparts strings; the first narr
 * are array items, packed several to a line) as one line or several. */
static void layout(lua_State *L, int parts, int nparts, int narr,
                   const struct pv_opts *o, int indent, int col)
{
    luaL_Buffer b;
    size_t total = 2;
    int multi = 0;
    for (int i = 1; i <= nparts; i++) {
        size_t len;
        lua_rawgeti(L, parts, i);
        lua_tolstring(L, -1, &len);
        total += len + (i > 1 ? 2 : 0);
        if (has_newline(L, -1)) multi = 1;
        lua_pop(L, 1);
    }
    if (nparts == 0) {
        lua_pushliteral(L, "{}");
        return;
    }
    luaL_buffinit(L, &b);
    if (!multi && col + (int)total <= o->width) {
        luaL_addchar(&b, '{');
        for (int i = 1; i <= nparts; i++) {
            if (i > 1) luaL_addstring(&b, ", ");
            lua_rawgeti(L, parts, i);
            luaL_addvalue(&b);
        }
        luaL_addchar(&b, '}');
    } else {
        int linecol = 0;
        luaL_addchar(&b, '{');
        for (int i = 1; i <= nparts; i++) {
            size_t len;
            int multiline;
            lua_rawgeti(L, parts, i);
            lua_tolstring(L, -1, &len);
            multiline = has_newline(L, -1);
            lua_pop(L, 1);
            if (i > 1) luaL_addchar(&b, ',');
            /* an array item joins the line when it fits with the comma
             * that may follow it */
            if (i <= narr && linecol > 0 && !multiline &&
                linecol + 2 + (int)len + 1 <= o->width) {
                luaL_addchar(&b, ' ');
                linecol += 2 + (int)len;
            } else {
                luaL_addchar(&b, '\n');
                for (int k = 0; k < indent + 2; k++) luaL_addchar(&b, ' ');
                linecol = indent + 2 + (int)len;
                if (multiline || i > narr) linecol = 0;   /* nothing joins it */
            }
            lua_rawgeti(L, parts, i);
            luaL_addvalue(&b);
        }
        luaL_addchar(&b, '\n');
        for (int k = 0; k < indent; k++) luaL_addchar(&b, ' ');
        luaL_addchar(&b, '}');
    }
    luaL_pushresult(&b);
}

static void render_table(lua_State *L, int t, const struct pv_opts *o,
                         int depth, int indent, int col, int seen)
{
    lua_Integer n = 0, nkeys = 0, shown = 0;
    int parts, keys, narr;
    struct key *kv;

    lua_pushvalue(L, t);
    if (lua_rawget(L, seen) != LUA_TNIL || depth >= o->depth) {
        lua_pop(L, 1);
        lua_pushnil(L);
        if (lua_next(L, t)) {
            lua_pop(L, 2);
            lua_pushliteral(L, "{...}");
        } else {
            lua_pushliteral(L, "{}");
        }
        return;
    }
    lua_pop(L, 1);
    lua_pushvalue(L, t);
    lua_pushboolean(L, 1);
    lua_rawset(L, seen);

    luaL_checkstack(L, 8, "printing a table");
    while (lua_rawgeti(L, t, n + 1) != LUA_TNIL) { n++; lua_pop(L, 1); }
    lua_pop(L, 1);

    lua_newtable(L);
    keys = lua_gettop(L);
    lua_pushnil(L);
    while (lua_next(L, t)) {
        lua_pop(L, 1);
        if (lua_isinteger(L, -1) && lua_tointeger(L, -1) >= 1 && lua_tointeger(L, -1) <= n)
            continue;
        lua_pushvalue(L, -1);
        lua_rawseti(L, keys, ++nkeys);
    }
    /* sort the other keys in a userdata so an error cannot leak it */
    kv = lua_newuserdatauv(L, (size_t)(nkeys > 0 ? nkeys : 1) * sizeof *kv, 0);
    for (lua_Integer i = 0; i < nkeys; i++) {
        struct key *k = &kv[i];
        memset(k, 0, sizeof *k);
        k->slot = (int)(i + 1);
        switch (lua_rawgeti(L, keys, i + 1)) {
        case LUA_TNUMBER: k->rank = 0; k->num = lua_tonumber(L, -1); break;
        case LUA_TSTRING: k->rank = 1; k->s = lua_tolstring(L, -1, &k->len); break;
        case LUA_TBOOLEAN: k->rank = 2; k->num = lua_toboolean(L, -1); break;
        default: k->rank = 3; k->p = lua_topointer(L, -1); break;
        }
        lua_pop(L, 1);    /* the string stays alive in the keys table */
    }
    qsort(kv, (size_t)nkeys, sizeof *kv, key_cmp);

    lua_newtable(L);
    parts = lua_gettop(L);
    for (lua_Integer i = 1; i <= n && shown < o->items; i++) {
        lua_rawgeti(L, t, i);
        render(L, lua_gettop(L), o, depth + 1, indent + 2, indent + 2, seen);
        lua_rawseti(L, parts, (lua_Integer)++shown);
        lua_pop(L, 1);
    }
    narr = (int)shown;
    for (lua_Integer i = 0; i < nkeys && shown < o->items; i++) {
        size_t klen;
        lua_rawgeti(L, keys, kv[i].slot);
        push_key(L, lua_gettop(L), o);
        lua_tolstring(L, -1, &klen);
        lua_pushvalue(L, -2);
        lua_rawget(L, t);
        render(L, lua_gettop(L), o, depth + 1, indent + 2, indent + 2 + (int)klen, seen);
        lua_remove(L, -2);
        lua_concat(L, 2);
        lua_rawseti(L, parts, (lua_Integer)++shown);
        lua_pop(L, 1);
    }
    if (shown < n + nkeys) {
        lua_pushfstring(L, "... (%I more)", (LUAI_UACINT)(n + nkeys - shown));
        lua_rawseti(L, parts, (lua_Integer)++shown);
    }
    layout(L, parts, (int)shown, narr, o, indent, col);
    lua_replace(L, keys);
    lua_settop(L, keys);

    lua_pushvalue(L, t);
    lua_pushnil(L);
    lua_rawset(L, seen);
}

static void render(lua_State *L, int idx, const struct pv_opts *o,
                   int depth, int indent, int col, int seen)
{
    idx = lua_absindex(L, idx);
    switch (lua_type(L, idx)) {
    case LUA_TSTRING: {
        size_t len;
        const char *s = lua_tolstring(L, idx, &len);
        push_quoted(L, s, len, o->strmax);
        return;
    }
    case LUA_TTABLE:
        if (luaL_getmetafield(L, idx, "__tostring") == LUA_TNIL) {
            render_table(L, idx, o, depth, indent, col, seen);
            return;
        }
        lua_pop(L, 1);
        break;
    default:
        break;
    }
    luaL_tolstring(L, idx, NULL);
    if (depth > 0) first_line(L);
}

void pv_push(lua_State *L, int idx, const struct pv_opts *o)
{
    int seen;
    idx = lua_absindex(L, idx);
    lua_newtable(L);
    seen = lua_gettop(L);
    render(L, idx, o ? o : &pv_defaults, 0, 0, 0, seen);
    lua_remove(L, seen);
}

int pv_print(lua_State *L)
{
    int n = lua_gettop(L);
    for (int i = 1; i <= n; i++) {
        size_t len;
        const char *s;
        if (lua_type(L, i) == LUA_TSTRING) lua_pushvalue(L, i);
        else pv_push(L, i, &pv_defaults);
        s = lua_tolstring(L, -1, &len);
        if (i > 1) fputc('\t', stdout);
        fwrite(s, 1, len, stdout);
        lua_pop(L, 1);
    }
    fputc('\n', stdout);
    fflush(stdout);
    return 0;
}
