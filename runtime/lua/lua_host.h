#pragma once
// One Lua state with the `tether` module: runs scene scripts and scene tests.
#include "core/world.h"
#include "plugins/plugin_catalog.h"

#include <lua.hpp>

#include <map>
#include <string>

namespace tether::lua {

// `--set key=value` pairs; values that parse as numbers become numbers.
using Args = std::map<std::string, std::string>;

class LuaHost {
public:
    LuaHost(PluginCatalog &catalog, const Args &args);
    ~LuaHost();
    LuaHost(const LuaHost &) = delete;
    LuaHost &operator=(const LuaHost &) = delete;

    lua_State *state() { return L_; }

    // Runs a scene file; returns the world it returned, else the last one it
    // created; nullptr with *error set (file, line and message) on failure.
    // The world lives as long as this host.
    World *run_scene(const std::string &path, std::string *error);

    // Runs the scene tests in a file; prints one line per case; adds to the counts.
    void run_tests(const std::string &path, int *passed, int *failed);

private:
    lua_State *L_;
    PluginCatalog &catalog_;
};

}  // namespace tether::lua
