#include "lua/lua_obj.h"

#include "geometry/obj_mesh.h"

#include <string>

namespace tether::lua {

int load_obj(lua_State *L) {
    const char *path = luaL_checkstring(L, 1);
    shapes::Mesh mesh;
    std::string error;
    if (!shapes::load_obj(path, &mesh, &error)) return luaL_error(L, "tether.load_obj: %s", error.c_str());
    lua_createtable(L, int(mesh.vertices.size()), 0);
    for (size_t k = 0; k < mesh.vertices.size(); ++k) {
        lua_createtable(L, 3, 0);
        for (int c = 0; c < 3; ++c) {
            lua_pushnumber(L, mesh.vertices[k][c]);
            lua_rawseti(L, -2, c + 1);
        }
        lua_rawseti(L, -2, lua_Integer(k + 1));
    }
    lua_createtable(L, int(mesh.triangles.size()), 0);
    for (size_t k = 0; k < mesh.triangles.size(); ++k) {
        lua_createtable(L, 3, 0);
        for (int c = 0; c < 3; ++c) {
            lua_pushinteger(L, lua_Integer(mesh.triangles[k][c]) + 1);
            lua_rawseti(L, -2, c + 1);
        }
        lua_rawseti(L, -2, lua_Integer(k + 1));
    }
    return 2;
}

}  // namespace tether::lua
