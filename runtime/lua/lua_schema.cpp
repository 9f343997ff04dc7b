#include "lua/lua_schema.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace tether::lua {

namespace {

// Tables nest to this depth in messages, then read "{...}": a table that
// contains itself would otherwise recurse until the C stack overflows.
constexpr int kDescribeDepth = 2;

std::string describe_nested(lua_State *L, int index, int depth) {
    index = lua_absindex(L, index);
    std::string s;
    if (lua_type(L, index) == LUA_TTABLE && lua_rawlen(L, index) <= 4) {  // a short list: {0, nan, 1}
        if (depth >= kDescribeDepth) return "{...}";
        const lua_Integer n = lua_Integer(lua_rawlen(L, index));
        s = "{";
        // Raw reads: describing a value must not run its metamethods.
        for (lua_Integer k = 1; k <= n; ++k) {
            lua_rawgeti(L, index, k);
            s += (k > 1 ? ", " : "") + describe_nested(L, -1, depth + 1);
            lua_pop(L, 1);
        }
        if (n == 0)
            for (const char *key : {"x", "y", "z"}) {
                lua_pushstring(L, key);
                lua_rawget(L, index);
                if (!lua_isnil(L, -1))
                    s += std::string(s.size() > 1 ? ", " : "") + key + " = " + describe_nested(L, -1, depth + 1);
                lua_pop(L, 1);
            }
        return s + "}";
    }
    if (lua_type(L, index) == LUA_TNUMBER && std::isnan(lua_tonumber(L, index))) return "nan";
    if (lua_type(L, index) == LUA_TSTRING) {
        s = "\"" + std::string(lua_tostring(L, index)) + "\"";
    } else {
        s = luaL_tolstring(L, index, nullptr);
        lua_pop(L, 1);
    }
    return s;
}

}  // namespace

std::string describe_value(lua_State *L, int index) { return describe_nested(L, index, 0); }

void write_defaults(const tether_param *params, uint32_t count, std::byte *record) {
    for (uint32_t i = 0; i < count; ++i) {
        const tether_param &p = params[i];
        std::byte *at = record + p.offset;
        const float f = float(p.default_value);
        const uint32_t u = p.type == TETHER_PARTICLE ? std::numeric_limits<uint32_t>::max()
                                                     : uint32_t(p.default_value != 0);
        switch (p.type) {
        case TETHER_NUMBER: std::memcpy(at, &f, 4); break;
        case TETHER_VEC3:
            for (int k = 0; k < 3; ++k) std::memcpy(at + 4 * k, &f, 4);
            break;
        case TETHER_BOOL:
        case TETHER_PARTICLE: std::memcpy(at, &u, 4); break;
        }
    }
}

namespace {

[[noreturn]] void bad_value(lua_State *L, const char *what, const char *key, int value, const std::string &why) {
    const std::string v = describe_value(L, value);
    luaL_error(L, "%s: parameter '%s' = %s: %s", what, key, v.c_str(), why.c_str());
    std::abort();  // luaL_error does not return
}

std::string range_text(const tether_param &p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "must be in [%g, %g]", p.min, p.max);
    return buf;
}

float read_number(lua_State *L, const char *what, const tether_param &p, int value, const char *key) {
    if (lua_type(L, value) != LUA_TNUMBER) bad_value(L, what, key, value, "expected a number");
    const double d = lua_tonumber(L, value);
    if (!std::isfinite(d)) bad_value(L, what, key, value, "must be finite");
    if (d < p.min || d > p.max) bad_value(L, what, key, value, range_text(p));
    return float(d);
}

void read_vec3(lua_State *L, const char *what, const tether_param &p, int value, float out[3]) {
    if (lua_type(L, value) != LUA_TTABLE) bad_value(L, what, p.name, value, "expected {x, y, z}");
    const bool named = lua_getfield(L, value, "x") != LUA_TNIL;
    lua_pop(L, 1);
    static const char *names[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        if (named) lua_getfield(L, value, names[k]);
        else lua_geti(L, value, k + 1);
        const int top = lua_gettop(L);
        if (lua_type(L, top) != LUA_TNUMBER) {
            lua_pop(L, 1);
            bad_value(L, what, p.name, value, std::string("component ") + names[k] + " is not a number");
        }
        const double d = lua_tonumber(L, top);
        lua_pop(L, 1);
        if (!std::isfinite(d)) bad_value(L, what, p.name, value, std::string("component ") + names[k] + " is not finite");
        if (d < p.min || d > p.max) bad_value(L, what, p.name, value, "components " + range_text(p));
        out[k] = float(d);
    }
    if (!named && lua_rawlen(L, value) != 3) bad_value(L, what, p.name, value, "expected exactly 3 numbers");
}

}  // namespace

void read_schema(lua_State *L, int table, const SchemaRead &read) {
    table = lua_absindex(L, table);
    if (!read.update)
        for (const SchemaTarget &t : read.targets) write_defaults(t.params, t.count, t.record);
    std::vector<const tether_param *> given;

    if (!lua_isnoneornil(L, table)) {
        if (lua_type(L, table) != LUA_TTABLE)
            luaL_error(L, "%s: expected a table of parameters, got %s", read.what, luaL_typename(L, table));
        lua_pushnil(L);
        while (lua_next(L, table)) {
            const int value = lua_gettop(L);
            if (lua_type(L, value - 1) != LUA_TSTRING) {
                const std::string k = describe_value(L, value - 1);
                luaL_error(L, "%s: parameter names are strings, got key %s", read.what, k.c_str());
            }
            const char *key = lua_tostring(L, value - 1);
            bool host_key = false;
            for (const char *h : read.host_keys) host_key |= std::strcmp(h, key) == 0;
            if (host_key) {
                lua_pop(L, 1);
                continue;
            }
            const tether_param *param = nullptr;
            std::byte *record = nullptr;
            for (const SchemaTarget &t : read.targets)
                for (uint32_t i = 0; i < t.count && !param; ++i)
                    if (std::strcmp(t.params[i].name, key) == 0) param = &t.params[i], record = t.record;
            if (!param) {
                std::string known;
                for (const SchemaTarget &t : read.targets)
                    for (uint32_t i = 0; i < t.count; ++i) known += std::string(known.empty() ? "" : ", ") + t.params[i].name;
                for (const char *h : read.host_keys) known += std::string(known.empty() ? "" : ", ") + h;
                bad_value(L, read.what, key, value, "unknown parameter (known: " + (known.empty() ? "none" : known) + ")");
            }
            std::byte *at = record + param->offset;
            switch (param->type) {
            case TETHER_NUMBER: {
                const float f = read_number(L, read.what, *param, value, key);
                std::memcpy(at, &f, 4);
                break;
            }
            case TETHER_BOOL: {
                if (lua_type(L, value) != LUA_TBOOLEAN) bad_value(L, read.what, key, value, "expected true or false");
                const uint32_t u = lua_toboolean(L, value);
                std::memcpy(at, &u, 4);
                break;
            }
            case TETHER_VEC3: {
                float v[3];
                read_vec3(L, read.what, *param, value, v);
                std::memcpy(at, v, sizeof v);
                break;
            }
            case TETHER_PARTICLE: {
                if (read.update) bad_value(L, read.what, key, value, "an item's particles cannot change; add a new item");
                const std::string what = std::string(read.what) + ": parameter '" + key + "'";
                const uint32_t i = check_particle(L, value, *read.world, what.c_str());
                std::memcpy(at, &i, 4);
                break;
            }
            }
            given.push_back(param);
            lua_pop(L, 1);
        }
    }

    for (const SchemaTarget &t : read.targets)
        for (uint32_t i = 0; i < t.count; ++i) {
            const tether_param &p = t.params[i];
            const bool required = p.type == TETHER_PARTICLE || (p.flags & TETHER_REQUIRED);
            const bool was_given = std::find(given.begin(), given.end(), &p) != given.end();
            if (required && !was_given && !read.update) luaL_error(L, "%s: missing parameter '%s' (%s)", read.what, p.name, p.doc);
            if (p.type == TETHER_PARTICLE && read.particles) {
                uint32_t idx;
                std::memcpy(&idx, t.record + p.offset, 4);
                read.particles->push_back(idx);
            }
        }
}

void run_init(lua_State *L, const char *what, tether_init_fn init, const tether_particles &p, std::byte *record) {
    if (!init) return;
    char err[256] = {0};
    if (init(&p, record, err, sizeof err) != 0) luaL_error(L, "%s: %s", what, err[0] ? err : "refused by its plugin");
}

}  // namespace tether::lua
