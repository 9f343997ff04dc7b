#include "lua/lua_module.h"

#include "layout/layout.h"
#include "lua/lua_handles.h"
#include "lua/lua_obj.h"
#include "lua/lua_render.h"
#include "lua/lua_sandbox.h"

#include <filesystem>
#include <new>
#include <string>

namespace tether::lua {

namespace {

constexpr const char *catalog_key = "tether.catalog";

// The catalog of this Lua state: the host's, or one owned by the state and
// destroyed with it. Lua runs finalizers in the reverse order objects were
// marked for them, so worlds, made later, are finalized before the catalog
// whose kinds they use.
PluginCatalog *state_catalog(lua_State *L) {
    if (lua_getfield(L, LUA_REGISTRYINDEX, catalog_key) != LUA_TNIL) {
        auto *catalog = static_cast<PluginCatalog *>(lua_touserdata(L, -1));
        lua_pop(L, 1);
        return catalog;
    }
    lua_pop(L, 1);
    auto *catalog = static_cast<PluginCatalog *>(lua_newuserdatauv(L, sizeof(PluginCatalog), 0));
    new (catalog) PluginCatalog(PluginCatalog::default_directories());
    lua_createtable(L, 0, 1);
    lua_pushcfunction(L, [](lua_State *L) {
        static_cast<PluginCatalog *>(lua_touserdata(L, 1))->~PluginCatalog();
        return 0;
    });
    lua_setfield(L, -2, "__gc");
    lua_setmetatable(L, -2);
    lua_setfield(L, LUA_REGISTRYINDEX, catalog_key);
    return catalog;
}

// A scene path as given, else relative to the installed scripts directory
// or its parent (so "scripts/cloth.lua" is found from anywhere).
std::string resolve_scene(const std::string &path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::exists(path, ec) || fs::path(path).is_absolute()) return path;
    const fs::path scripts = layout::script_library_dir().parent_path();
    for (const fs::path &base : {scripts, scripts.parent_path()})
        if (fs::exists(base / path, ec)) return (base / path).string();
    return path;
}

// Scenes loading scenes, deeper than this, are loading themselves: said so,
// rather than left to end in Lua's bare "C stack overflow".
constexpr lua_Integer kMaxLoadDepth = 64;
constexpr const char *load_depth_key = "tether.load_depth";

lua_Integer add_load_depth(lua_State *L, lua_Integer change) {
    lua_getfield(L, LUA_REGISTRYINDEX, load_depth_key);
    const lua_Integer depth = lua_tointeger(L, -1) + change;
    lua_pop(L, 1);
    lua_pushinteger(L, depth);
    lua_setfield(L, LUA_REGISTRYINDEX, load_depth_key);
    return depth;
}

// tether.load(path [, args]): runs a scene file with tether.args replaced;
// returns its world and what the scene returned after it.
int tether_load(lua_State *L) {
    const std::string path = resolve_scene(luaL_checkstring(L, 1));
    if (add_load_depth(L, 0) >= kMaxLoadDepth)
        luaL_error(L, "tether.load: %s: scenes load each other more than %d deep (does one load itself?)", path.c_str(),
                   int(kMaxLoadDepth));
    lua_settop(L, 2);
    if (!lua_isnil(L, 2)) luaL_checktype(L, 2, LUA_TTABLE);
    else lua_newtable(L), lua_replace(L, 2);
    lua_getglobal(L, "tether");
    lua_getfield(L, -1, "args");  // saved, restored below
    lua_pushvalue(L, 2);
    lua_setfield(L, 3, "args");
    lua_pushcfunction(L, load_scene);
    lua_pushstring(L, path.c_str());
    add_load_depth(L, 1);
    const int status = lua_pcall(L, 1, LUA_MULTRET, 0);
    add_load_depth(L, -1);
    lua_pushvalue(L, 4);
    lua_setfield(L, 3, "args");
    if (status != LUA_OK) {  // "caller.lua:7: tether.load: <the scene's own message>"
        luaL_where(L, 1);
        lua_pushliteral(L, "tether.load: ");
        lua_rotate(L, -3, -1);
        lua_concat(L, 3);
        return lua_error(L);
    }
    return lua_gettop(L) - 4;
}

// `require "cloth"` finds the scene library first.
void prepend_library_path(lua_State *L) {
    lua_getglobal(L, "package");
    lua_getfield(L, -1, "path");
    const std::string path = layout::script_library_dir().string() + "/?.lua;" + lua_tostring(L, -1);
    lua_pop(L, 1);
    lua_pushstring(L, path.c_str());
    lua_setfield(L, -2, "path");
    lua_pop(L, 1);
}

}  // namespace

void use_catalog(lua_State *L, PluginCatalog &catalog) {
    lua_pushlightuserdata(L, &catalog);
    lua_setfield(L, LUA_REGISTRYINDEX, catalog_key);
}

int load_scene(lua_State *L) {
    const char *path = luaL_checkstring(L, 1);
    lua_settop(L, 1);
    lua_pushnil(L);
    lua_setfield(L, LUA_REGISTRYINDEX, "tether.last_world");
    if (luaL_loadfilex(L, path, chunk_mode(L)) != LUA_OK) lua_error(L);
    lua_call(L, 0, LUA_MULTRET);
    const int results = lua_gettop(L) - 1;
    if (results > 0 && luaL_testudata(L, 2, world_type)) return results;
    lua_settop(L, 1);
    if (lua_getfield(L, LUA_REGISTRYINDEX, "tether.last_world") == LUA_TNIL)
        luaL_error(L, "%s: the scene created no world (call tether.world{...})", path);
    return 1;
}

}  // namespace tether::lua

// Also sets the global `tether`: scene files use it, and tether.load runs
// them unchanged under the stock interpreter.
extern "C" int luaopen_tether(lua_State *L) {
    using namespace tether::lua;
    luaL_checkversion(L);
    tether::PluginCatalog *catalog = state_catalog(L);
    register_world_types(L);
    prepend_library_path(L);

    lua_createtable(L, 0, 4);
    lua_pushlightuserdata(L, catalog);
    lua_pushcclosure(L, new_world, 1);
    lua_setfield(L, -2, "world");
    lua_pushcfunction(L, tether_load);
    lua_setfield(L, -2, "load");
    lua_pushcfunction(L, load_obj);
    lua_setfield(L, -2, "load_obj");
    lua_newtable(L);
    lua_setfield(L, -2, "args");
    lua_pushstring(L, TETHER_VERSION);
    lua_setfield(L, -2, "version");
    register_render(L);  // tether.snapshot, tether.camera
    lua_pushvalue(L, -1);
    lua_setglobal(L, "tether");
    return 1;
}
