#pragma once
// The userdata a scene holds: worlds own their World; particles, groups and
// items are small (world serial, index) handles, so a handle from another
// world or past the end is caught instead of followed.
#include "core/world.h"
#include "plugins/plugin_catalog.h"

#include <lua.hpp>

#include <memory>

namespace tether::lua {

inline constexpr const char *world_type = "tether.world";
inline constexpr const char *particle_type = "tether.particle";
inline constexpr const char *group_type = "tether.group";
inline constexpr const char *item_type = "tether.item";
// Registry table of world settings that override every tether.world{...}.
inline constexpr const char *world_overrides_key = "tether.world_overrides";

struct LuaWorld {
    std::unique_ptr<World> world;
    uint32_t serial;
    PluginCatalog *catalog;
};

struct ParticleHandle {
    uint32_t world;
    uint32_t index;
};

struct GroupHandle {
    uint32_t world;
    uint32_t index;
};

struct ItemHandle {
    uint32_t world;
    const Kind *kind;  // a constraint or collider kind
    uint32_t id;
};

LuaWorld &check_world(lua_State *L, int index);
// Checks that the value at `index` is a particle of `w`; `what` names it in errors.
uint32_t check_particle(lua_State *L, int index, const LuaWorld &w, const char *what);
void push_particle(lua_State *L, const LuaWorld &w, uint32_t index);

// Registers the metatables and the world's methods.
void register_world_types(lua_State *L);
// tether.world{...}
int new_world(lua_State *L);

}  // namespace tether::lua
