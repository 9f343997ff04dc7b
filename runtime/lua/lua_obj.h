#pragma once
// tether.load_obj(path): a Wavefront OBJ mesh for scenes (world pieces, cloth
// from a mesh, a body's hull), read by the shapes library's loader.
#include <lua.hpp>

namespace tether::lua {

// Returns vertices {{x, y, z}, ...} and triangles {{a, b, c}, ...} (1-based);
// a file that cannot be read or parsed is a Lua error naming path, line and reason.
int load_obj(lua_State *L);

}  // namespace tether::lua
