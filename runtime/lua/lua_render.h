#pragma once
// Pictures from Lua: tether.snapshot(path [, options]) and tether.camera{...}.
#include "render/camera.h"

#include <lua.hpp>

#include <optional>

namespace tether::lua {

// Adds snapshot and camera to the table on the top of the stack (`tether`).
void register_render(lua_State *L);

// The camera the scene chose with tether.camera{...}; none: fit to the scene.
std::optional<render::Camera> scene_camera(lua_State *L);

}  // namespace tether::lua
