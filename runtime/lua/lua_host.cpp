#include "lua/lua_host.h"

#include "lua/lua_handles.h"
#include "lua/lua_module.h"

#include <cstring>
#include <iostream>

namespace tether::lua {

extern const char *const scene_test_source;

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

}  // namespace

LuaHost::LuaHost(PluginCatalog &catalog, const Args &args) : L_(luaL_newstate()), catalog_(catalog) {
    luaL_openlibs(L_);
    use_catalog(L_, catalog_);
    luaL_requiref(L_, "tether", luaopen_tether, 0);
    push_args(L_, args);
    lua_setfield(L_, -2, "args");
    lua_pop(L_, 1);
}

LuaHost::~LuaHost() { lua_close(L_); }

World *LuaHost::run_scene(const std::string &path, std::string *error) {
    lua_pushcfunction(L_, load_scene);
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
