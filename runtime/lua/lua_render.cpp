#include "lua/lua_render.h"

#include "lua/lua_handles.h"
#include "lua/lua_schema.h"
#include "render/snapshot.h"

#include <cmath>
#include <cstring>
#include <iterator>
#include <new>

namespace tether::lua {

namespace {

constexpr const char *camera_key = "tether.camera";

struct CameraRecord {
    float eye[3], target[3], up[3];
    float fov;
};
constexpr tether_param camera_params[] = {
    {"eye", TETHER_VEC3, offsetof(CameraRecord, eye), TETHER_REQUIRED, 0, -1e30, 1e30, "where the camera is"},
    {"target", TETHER_VEC3, offsetof(CameraRecord, target), TETHER_REQUIRED, 0, -1e30, 1e30, "what it looks at"},
    {"up", TETHER_VEC3, offsetof(CameraRecord, up), 0, TETHER_DERIVED, -1e30, 1e30,
     "which way is up in the picture; default {0, 1, 0}"},
    {"fov", TETHER_NUMBER, offsetof(CameraRecord, fov), 0, 40, 1, 179, "vertical field of view, degrees"},
};

render::Camera read_camera(lua_State *L, int table, const char *what) {
    CameraRecord r;
    read_schema(L, table, {what, {{camera_params, std::size(camera_params), reinterpret_cast<std::byte *>(&r)}}});
    render::Camera c;
    c.eye = {r.eye[0], r.eye[1], r.eye[2]};
    c.target = {r.target[0], r.target[1], r.target[2]};
    if (!std::isnan(r.up[0])) c.up = {r.up[0], r.up[1], r.up[2]};
    c.fov_degrees = r.fov;
    std::string error;
    if (!render::check_camera(c, &error)) luaL_error(L, "%s: %s", what, error.c_str());
    return c;
}

// tether.camera{eye=, target=, up=, fov=}: the camera of every later
// snapshot; tether.camera() goes back to fitting the scene.
int tether_camera(lua_State *L) {
    if (lua_isnoneornil(L, 1)) {
        lua_pushnil(L);
    } else {
        const render::Camera c = read_camera(L, 1, "tether.camera");
        new (lua_newuserdatauv(L, sizeof(render::Camera), 0)) render::Camera(c);
    }
    lua_setfield(L, LUA_REGISTRYINDEX, camera_key);
    return 0;
}

struct SnapshotRecord {
    uint32_t panel;
    float ms_per_step;
};
constexpr tether_param snapshot_params[] = {
    {"panel", TETHER_BOOL, offsetof(SnapshotRecord, panel), 0, 1, 0, 1, "draw the inspector beside the scene"},
    {"ms_per_step", TETHER_NUMBER, offsetof(SnapshotRecord, ms_per_step), 0, TETHER_DERIVED, 0, 1e9,
     "a wall time per step to show (the scene measured it)"},
};

// The option `key` of the table at `options`, pushed; false (nothing pushed) when absent.
bool push_option(lua_State *L, int options, const char *key) {
    if (!lua_istable(L, options)) return false;
    if (lua_getfield(L, options, key) != LUA_TNIL) return true;
    lua_pop(L, 1);
    return false;
}

std::string string_option(lua_State *L, int options, const char *key, std::string fallback) {
    if (!push_option(L, options, key)) return fallback;
    if (lua_type(L, -1) != LUA_TSTRING) {
        const std::string v = describe_value(L, -1);
        luaL_error(L, "tether.snapshot: parameter '%s' = %s: expected a string", key, v.c_str());
    }
    std::string s = lua_tostring(L, -1);
    lua_pop(L, 1);
    return s;
}

// The script that called: the default name of its pictures.
std::string caller(lua_State *L) {
    lua_Debug ar;
    if (!lua_getstack(L, 1, &ar) || !lua_getinfo(L, "S", &ar)) return "scene";
    return ar.source[0] == '@' ? ar.source + 1 : ar.short_src;
}

// tether.snapshot(path [, {world=, size="WxH", camera={...}, panel=, name=, ms_per_step=}])
int tether_snapshot(lua_State *L) {
    const std::string path = luaL_checkstring(L, 1);
    lua_settop(L, 2);
    SnapshotRecord r;
    read_schema(L, 2, {"tether.snapshot",
                       {{snapshot_params, std::size(snapshot_params), reinterpret_cast<std::byte *>(&r)}},
                       {"world", "size", "camera", "name"}});
    render::SnapshotOptions options;
    options.panel = r.panel != 0;
    options.camera = scene_camera(L);

    if (!push_option(L, 2, "world") && lua_getfield(L, LUA_REGISTRYINDEX, "tether.last_world") == LUA_TNIL)
        luaL_error(L, "tether.snapshot: no world to show (create one with tether.world{...}, or pass world = w)");
    if (!luaL_testudata(L, -1, world_type)) {
        const std::string v = describe_value(L, -1);
        luaL_error(L, "tether.snapshot: parameter 'world' = %s: expected a world from tether.world{...}", v.c_str());
    }
    LuaWorld &w = check_world(L, -1);

    std::string why;
    const std::string size = string_option(L, 2, "size", "");
    if (!size.empty() && !render::parse_size(size, &options.size, &why))
        luaL_error(L, "tether.snapshot: parameter 'size' = \"%s\": %s", size.c_str(), why.c_str());
    if (push_option(L, 2, "camera")) options.camera = read_camera(L, -1, "tether.snapshot: camera");

    render::SceneInfo info{string_option(L, 2, "name", caller(L)), w.catalog->loaded(), {}};
    if (!std::isnan(r.ms_per_step)) info.ms_per_step = r.ms_per_step;
    std::string error;
    if (!render::write_snapshot(*w.world, info, options, path, &error))
        luaL_error(L, "tether.snapshot: %s", error.c_str());
    return 0;
}

}  // namespace

void register_render(lua_State *L) {
    lua_pushcfunction(L, tether_snapshot);
    lua_setfield(L, -2, "snapshot");
    lua_pushcfunction(L, tether_camera);
    lua_setfield(L, -2, "camera");
}

std::optional<render::Camera> scene_camera(lua_State *L) {
    std::optional<render::Camera> c;
    if (lua_getfield(L, LUA_REGISTRYINDEX, camera_key) == LUA_TUSERDATA)
        c = *static_cast<const render::Camera *>(lua_touserdata(L, -1));
    lua_pop(L, 1);
    return c;
}

}  // namespace tether::lua
