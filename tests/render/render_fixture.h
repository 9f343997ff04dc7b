// render_fixture.h — what the picture tests share: worlds built by Lua
// scene text through the real host and plugins, and pixel questions.
#pragma once

#include "lua/lua_handles.h"
#include "lua/lua_host.h"
#include "render/frame_renderer.h"
#include "render/image.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace tether_test {

// A world made by running `lua` (which must create one) in a fresh host.
class Scene {
public:
    explicit Scene(const std::string &lua)
        : catalog_(tether::PluginCatalog::default_directories()), host_(catalog_, {}) {
        lua_State *L = host_.state();
        if (luaL_dostring(L, lua.c_str()) != LUA_OK) throw std::runtime_error(lua_tostring(L, -1));
        lua_getfield(L, LUA_REGISTRYINDEX, "tether.last_world");
        auto *w = static_cast<tether::lua::LuaWorld *>(luaL_testudata(L, -1, tether::lua::world_type));
        if (!w) throw std::runtime_error("the scene made no world");
        world_ = w->world.get();
        lua_pop(L, 1);
    }
    tether::World &world() { return *world_; }
    std::vector<std::string> plugins() const { return catalog_.loaded(); }

private:
    tether::PluginCatalog catalog_;
    tether::lua::LuaHost host_;
    tether::World *world_ = nullptr;
};

inline uint32_t rgba_at(const tether::render::Image &image, int x, int y) {
    const uint8_t *p = image.pixel(x, y);
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

inline bool is_background(const tether::render::Image &image, int x, int y) {
    return rgba_at(image, x, y) == tether::render::kBackground;
}

// The largest per-channel difference between the pixel and a colour.
inline int distance(const tether::render::Image &image, int x, int y, uint32_t rgba) {
    const uint8_t *p = image.pixel(x, y);
    int worst = 0;
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(p[k]) - int(rgba >> (8 * k) & 255)));
    return worst;
}

}  // namespace tether_test
