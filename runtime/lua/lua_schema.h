#pragma once
// Fills item records from a scene's Lua table by the kinds' parameter schemas:
// every key must be known, every value of the right type, finite and in range;
// errors name the key and the value.
#include "lua/lua_handles.h"

#include <tether/plugin.h>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

namespace tether::lua {

struct SchemaTarget {
    const tether_param *params;
    uint32_t count;
    std::byte *record;
};

struct SchemaRead {
    const char *what;                         // e.g. "w:add('stick')", prefixed to errors
    std::vector<SchemaTarget> targets;        // schemas whose keys the table may use
    std::vector<const char *> host_keys;      // keys the caller reads itself
    const LuaWorld *world = nullptr;          // for TETHER_PARTICLE values
    std::vector<uint32_t> *particles = nullptr;  // particle indices read, if wanted
    bool update = false;  // change an existing record: no defaults, nothing required
};

// Writes defaults, then the table's values; raises a Lua error on bad input.
void read_schema(lua_State *L, int table, const SchemaRead &read);

// Defaults only (for a kind given no table).
void write_defaults(const tether_param *params, uint32_t count, std::byte *record);

// Calls the kind's init(); raises a Lua error with its message on refusal.
void run_init(lua_State *L, const char *what, tether_init_fn init, const tether_particles &p, std::byte *record);

std::string describe_value(lua_State *L, int index);

}  // namespace tether::lua
