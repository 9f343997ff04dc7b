#pragma once
// The `tether` Lua module. One entry point, luaopen_tether, serves both the
// `tether` executable (which hands it the catalog it already has) and the
// stock lua5.4 interpreter (`require "tether"` loads tether.so, which finds
// plugins and the scene library relative to its own file).
#include "plugins/plugin_catalog.h"

#include <lua.hpp>

extern "C" __attribute__((visibility("default"))) int luaopen_tether(lua_State *L);

namespace tether::lua {

// Makes luaopen_tether use `catalog` instead of opening its own; call before
// requiring the module. The catalog must outlive the state.
void use_catalog(lua_State *L, PluginCatalog &catalog);

// A lua_CFunction: runs the scene file named by argument 1 and returns the
// world it returned, with whatever it returned after the world (its bodies,
// for a test), else the last world it created; raises a Lua error otherwise.
int load_scene(lua_State *L);

}  // namespace tether::lua
