#include "lua/lua_host.h"

#include "lua/lua_handles.h"
#include "lua/lua_obj.h"

#include <cstring>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace tether::lua {

extern const char *const scene_test_source;

std::string script_library_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return (exe.parent_path() / ".." / "share" / "tether" / "scripts" / "lib").lexically_normal().string();
}

namespace {

void push_args(lua_State *L, const Args &args) {
    lua_createtable(L, 0, int(args.size()));
    for (const auto &[key, value] : args) {
        if (value == "true" || value == "false") lua_pushboolean(L, value == "true");
        else if (lua_stringtonumber(L, value.c_str()) == 0) lua_pushstring(L, value.c_str());
        lua_setfield(L, -2, key.c_str());
    }
}

// Runs the chunk on the stack top with its error turned into "file:line: message".
bool call(lua_State *L, int nargs, int nresults, std::string *error) {
    if (lua_pcall(L, nargs, nresults, 0) == LUA_OK) return true;
    *error = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "error object is not a string";
    lua_pop(L, 1);
    return false;
}

// Runs a scene file and leaves its world on the stack (or raises).
void push_scene_world(lua_State *L, const char *path) {
    const int base = lua_gettop(L);
    lua_pushnil(L);
    lua_setfield(L, LUA_REGISTRYINDEX, "tether.last_world");
    if (luaL_loadfile(L, path) != LUA_OK) lua_error(L);
    lua_call(L, 0, 1);
    if (!luaL_testudata(L, -1, world_type)) {
        lua_pop(L, 1);
        if (lua_getfield(L, LUA_REGISTRYINDEX, "tether.last_world") == LUA_TNIL)
            luaL_error(L, "%s: the scene created no world (call tether.world{...})", path);
    }
    lua_settop(L, base + 1);
}

// tether.load(path [, args]): runs a scene file with tether.args replaced; returns its world.
int tether_load(lua_State *L) {
    const char *path = luaL_checkstring(L, 1);
    lua_settop(L, 2);
    if (!lua_isnil(L, 2)) luaL_checktype(L, 2, LUA_TTABLE);
    else lua_newtable(L), lua_replace(L, 2);
    lua_getglobal(L, "tether");
    lua_getfield(L, -1, "args");  // saved, restored below
    lua_pushvalue(L, 2);
    lua_setfield(L, 3, "args");
    lua_pushcfunction(L, [](lua_State *L) {
        push_scene_world(L, lua_tostring(L, 1));
        return 1;
    });
    lua_pushvalue(L, 1);
    const int status = lua_pcall(L, 1, 1, 0);
    lua_pushvalue(L, 4);
    lua_setfield(L, 3, "args");
    if (status != LUA_OK) return lua_error(L);
    return 1;
}

}  // namespace

LuaHost::LuaHost(PluginCatalog &catalog, const Args &args) : L_(luaL_newstate()), catalog_(catalog) {
    luaL_openlibs(L_);
    register_world_types(L_);

    lua_createtable(L_, 0, 4);
    lua_pushlightuserdata(L_, &catalog_);
    lua_pushcclosure(L_, new_world, 1);
    lua_setfield(L_, -2, "world");
    lua_pushcfunction(L_, tether_load);
    lua_setfield(L_, -2, "load");
    lua_pushcfunction(L_, load_obj);
    lua_setfield(L_, -2, "load_obj");
    push_args(L_, args);
    lua_setfield(L_, -2, "args");
    lua_pushstring(L_, "0.1.0");
    lua_setfield(L_, -2, "version");
    lua_pushvalue(L_, -1);
    lua_setglobal(L_, "tether");
    luaL_getsubtable(L_, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
    lua_insert(L_, -2);
    lua_setfield(L_, -2, "tether");
    lua_pop(L_, 1);

    lua_getglobal(L_, "package");
    lua_getfield(L_, -1, "path");
    const std::string path = script_library_dir() + "/?.lua;" + lua_tostring(L_, -1);
    lua_pop(L_, 1);
    lua_pushstring(L_, path.c_str());
    lua_setfield(L_, -2, "path");
    lua_pop(L_, 1);
}

LuaHost::~LuaHost() { lua_close(L_); }

World *LuaHost::run_scene(const std::string &path, std::string *error) {
    lua_pushcfunction(L_, [](lua_State *L) {
        push_scene_world(L, lua_tostring(L, 1));
        return 1;
    });
    lua_pushstring(L_, path.c_str());
    if (!call(L_, 1, 1, error)) return nullptr;
    lua_setfield(L_, LUA_REGISTRYINDEX, "tether.scene_world");  // keeps it alive
    lua_getfield(L_, LUA_REGISTRYINDEX, "tether.scene_world");
    World *w = check_world(L_, -1).world.get();
    lua_pop(L_, 1);
    return w;
}

void LuaHost::run_tests(const std::string &path, int *passed, int *failed) {
    std::string error;
    if (luaL_loadbuffer(L_, scene_test_source, std::strlen(scene_test_source), "=scene_test") != LUA_OK ||
        !call(L_, 0, 1, &error)) {
        std::cout << "FAIL  " << path << ": the test library failed: " << error << "\n";
        ++*failed;
        return;
    }
    const int runner = lua_gettop(L_);
    if (luaL_loadfile(L_, path.c_str()) != LUA_OK || !call(L_, 0, 0, &error)) {
        if (error.empty()) error = lua_tostring(L_, -1), lua_pop(L_, 1);
        std::cout << "FAIL  " << path << ": " << error << "\n";
        ++*failed;
        lua_settop(L_, runner - 1);
        return;
    }
    lua_pushvalue(L_, runner);
    lua_pushstring(L_, path.c_str());
    if (!call(L_, 1, 2, &error)) {
        std::cout << "FAIL  " << path << ": " << error << "\n";
        ++*failed;
    } else {
        *passed += int(lua_tointeger(L_, -2));
        *failed += int(lua_tointeger(L_, -1));
        lua_pop(L_, 2);
    }
    lua_settop(L_, runner - 1);
}

}  // namespace tether::lua
