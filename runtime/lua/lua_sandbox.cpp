#include "lua/lua_sandbox.h"

#include <algorithm>
#include <cstring>
#include <new>
#include <string>

namespace fs = std::filesystem;

namespace tether::lua {

namespace {

constexpr const char *sandbox_key = "tether.sandbox";
constexpr const char *lifted_by = "the tether command sandboxes scene scripts; --unsafe lifts this";

// The canonical directories scripts may write below; a userdata in the
// registry, which also marks the state as sandboxed.
struct Sandbox {
    std::vector<fs::path> roots;
};

Sandbox &sandbox_of(lua_State *L) {
    lua_getfield(L, LUA_REGISTRYINDEX, sandbox_key);
    auto *s = static_cast<Sandbox *>(lua_touserdata(L, -1));
    lua_pop(L, 1);
    return *s;
}

// With symbolic links and ".." resolved as far as the path exists, so a link
// inside a writable directory pointing out of it leads out of it.
fs::path resolved(const fs::path &p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec).lexically_normal();
    if (!r.empty() && r.filename().empty()) r = r.parent_path();  // "/tmp/" → "/tmp"
    return r;
}

bool inside(const fs::path &target, const fs::path &root) {
    auto t = target.begin();
    for (auto r = root.begin(); r != root.end(); ++r, ++t)
        if (t == target.end() || *t != *r) return false;
    return true;
}

void check_writable(lua_State *L, int arg, const char *function) {
    const char *path = luaL_checkstring(L, arg);
    const fs::path target = resolved(path);
    const Sandbox &s = sandbox_of(L);
    for (const fs::path &root : s.roots)
        if (inside(target, root)) return;
    std::string allowed;
    for (const fs::path &root : s.roots) allowed += (allowed.empty() ? "" : ", ") + root.string();
    luaL_error(L, "%s: writing '%s' is refused: scripts may write only below %s (add a directory with --allow-write DIR; %s)",
               function, path, allowed.c_str(), lifted_by);
}

// Calls the original function (upvalue 1) with the same arguments.
int call_original(lua_State *L) {
    lua_pushvalue(L, lua_upvalueindex(1));
    lua_insert(L, 1);
    lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
    return lua_gettop(L);
}

int guarded_open(lua_State *L) {
    const char *mode = luaL_optstring(L, 2, "r");
    if (std::strpbrk(mode, "wa+")) check_writable(L, 1, "io.open");
    return call_original(L);
}

int guarded_output(lua_State *L) {
    if (lua_type(L, 1) == LUA_TSTRING) check_writable(L, 1, "io.output");
    return call_original(L);
}

int guarded_remove(lua_State *L) {
    check_writable(L, 1, "os.remove");
    return call_original(L);
}

int guarded_rename(lua_State *L) {
    check_writable(L, 1, "os.rename");
    check_writable(L, 2, "os.rename");
    return call_original(L);
}

int refused(lua_State *L) {
    return luaL_error(L, "%s is not available to scene scripts (%s)", lua_tostring(L, lua_upvalueindex(1)), lifted_by);
}

// load(chunk, name, mode, env) with mode "t": crafted bytecode is not checked
// by Lua and can crash it.
int text_load(lua_State *L) {
    lua_settop(L, std::max(lua_gettop(L), 3));
    lua_pushliteral(L, "t");
    lua_replace(L, 3);
    return call_original(L);
}

int text_loadfile(lua_State *L) {
    lua_settop(L, std::max(lua_gettop(L), 2));
    lua_pushliteral(L, "t");
    lua_replace(L, 2);
    return call_original(L);
}

int text_dofile(lua_State *L) {
    const char *name = luaL_optstring(L, 1, nullptr);
    lua_settop(L, 1);
    if (luaL_loadfilex(L, name, "t") != LUA_OK) return lua_error(L);
    lua_call(L, 0, LUA_MULTRET);
    return lua_gettop(L) - 1;
}

// package.searchers' Lua-file searcher, loading source text only
// (upvalue 1: the package table).
int search_lua_text(lua_State *L) {
    const char *name = luaL_checkstring(L, 1);
    lua_getfield(L, lua_upvalueindex(1), "searchpath");
    lua_pushstring(L, name);
    lua_getfield(L, lua_upvalueindex(1), "path");
    lua_call(L, 2, 2);
    if (lua_isnil(L, -2)) return 1;  // the list of places tried
    const char *file = lua_tostring(L, -2);
    if (luaL_loadfilex(L, file, "t") != LUA_OK)
        return luaL_error(L, "error loading module '%s' from file '%s':\n\t%s", name, file, lua_tostring(L, -1));
    lua_pushstring(L, file);
    return 2;
}

void wrap(lua_State *L, int table, const char *name, lua_CFunction wrapper) {
    lua_getfield(L, table, name);
    lua_pushcclosure(L, wrapper, 1);
    lua_setfield(L, table, name);
}

void refuse(lua_State *L, int table, const char *library, const char *name) {
    lua_pushfstring(L, "%s%s%s", library, *library ? "." : "", name);
    lua_pushcclosure(L, refused, 1);
    lua_setfield(L, table, name);
}

int debug_index(lua_State *L) {
    return luaL_error(L, "debug.%s is not available to scene scripts (%s)", luaL_optstring(L, 2, "?"), lifted_by);
}

// `debug` stays a table, so scripts get a message saying why rather than
// "attempt to index a nil value".
void remove_debug(lua_State *L) {
    lua_newtable(L);
    lua_createtable(L, 0, 1);
    lua_pushcfunction(L, debug_index);
    lua_setfield(L, -2, "__index");
    lua_setmetatable(L, -2);
    lua_pushvalue(L, -1);
    lua_setglobal(L, "debug");
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
    lua_insert(L, -2);
    lua_setfield(L, -2, "debug");
    lua_pop(L, 1);
}

void restrict_package(lua_State *L) {
    lua_getglobal(L, "package");
    const int package = lua_gettop(L);
    refuse(L, package, "package", "loadlib");
    lua_pushliteral(L, "");
    lua_setfield(L, package, "cpath");
    // searchers: preload, Lua files (as text), and no C loaders.
    lua_getfield(L, package, "searchers");
    lua_pushvalue(L, package);
    lua_pushcclosure(L, search_lua_text, 1);
    lua_rawseti(L, -2, 2);
    for (lua_Integer i = luaL_len(L, -1); i > 2; --i) {
        lua_pushnil(L);
        lua_rawseti(L, -2, i);
    }
    lua_pop(L, 2);
}

}  // namespace

void apply_sandbox(lua_State *L, const ScriptPolicy &policy) {
    if (policy.unsafe) return;
    auto *s = static_cast<Sandbox *>(lua_newuserdatauv(L, sizeof(Sandbox), 0));
    new (s) Sandbox;
    for (const fs::path &dir : policy.writable.empty() ? std::vector<fs::path>{fs::current_path()} : policy.writable)
        s->roots.push_back(resolved(dir));
    lua_createtable(L, 0, 1);
    lua_pushcfunction(L, [](lua_State *L) {
        static_cast<Sandbox *>(lua_touserdata(L, 1))->~Sandbox();
        return 0;
    });
    lua_setfield(L, -2, "__gc");
    lua_setmetatable(L, -2);
    lua_setfield(L, LUA_REGISTRYINDEX, sandbox_key);

    lua_getglobal(L, "os");
    const int os = lua_gettop(L);
    for (const char *name : {"execute", "exit", "tmpname"}) refuse(L, os, "os", name);
    wrap(L, os, "remove", guarded_remove);
    wrap(L, os, "rename", guarded_rename);
    lua_getglobal(L, "io");
    const int io = lua_gettop(L);
    for (const char *name : {"popen", "tmpfile"}) refuse(L, io, "io", name);
    wrap(L, io, "open", guarded_open);
    wrap(L, io, "output", guarded_output);
    lua_pop(L, 2);

    lua_pushglobaltable(L);
    wrap(L, lua_gettop(L), "load", text_load);
    wrap(L, lua_gettop(L), "loadfile", text_loadfile);
    lua_pushcfunction(L, text_dofile);
    lua_setfield(L, -2, "dofile");
    lua_pop(L, 1);
    remove_debug(L);
    restrict_package(L);
}

const char *chunk_mode(lua_State *L) {
    const bool sandboxed = lua_getfield(L, LUA_REGISTRYINDEX, sandbox_key) != LUA_TNIL;
    lua_pop(L, 1);
    return sandboxed ? "t" : "bt";
}

}  // namespace tether::lua
