#include "lua/lua_host.h"

#include "lua/lua_handles.h"
#include "lua/lua_module.h"

#include <cstring>
#include <iostream>

namespace tether::lua {

extern const char *const scene_test_source;

namespace {

void push_args(lua_State *L, const Args &args) {
    lua_createtable(L, 0, int(args.size()));
    for (const auto &[key, value] : args) {
        if (value == "true" || value == "false") lua_pushboolean(L, value == "true");
        else if (lua_stringtonumber(L, value.c_str()) == 0) lua_pushstring(L, value.c_str());
        lua_setfield(L, -2, key.c_str());
    }
}

// Runs the chunk on the stack top with its error turned into "file:line: message"
// (and a memory error naming the limit that caused it).
bool call(lua_State *L, int nargs, int nresults, std::string *error) {
    if (lua_pcall(L, nargs, nresults, 0) == LUA_OK) return true;
    *error = lua_type(L, -1) == LUA_TSTRING ? lua_tostring(L, -1) : "error object is not a string";
    *error = Limits::of(L)->explain(*error);
    lua_pop(L, 1);
    return false;
}

// Every call into Lua here is protected; this says so should one not be.
int panic(lua_State *L) {
    std::cerr << "tether: unprotected Lua error: " << (lua_tostring(L, -1) ? lua_tostring(L, -1) : "?") << "\n";
    return 0;  // Lua aborts
}

// explain(message) for the scene-test runner: memory errors name the limit.
int explain(lua_State *L) {
    lua_pushstring(L, Limits::of(L)->explain(luaL_checkstring(L, 1)).c_str());
    return 1;
}

}  // namespace

LuaHost::LuaHost(PluginCatalog &catalog, const Args &args, const ScriptPolicy &policy)
    : limits_(std::make_unique<Limits>(policy.timeout_seconds, policy.max_memory_bytes)),
      L_(lua_newstate(&Limits::allocate, limits_.get())), catalog_(catalog) {
    lua_atpanic(L_, panic);
    luaL_openlibs(L_);
    use_catalog(L_, catalog_);
    luaL_requiref(L_, "tether", luaopen_tether, 0);
    push_args(L_, args);
    lua_setfield(L_, -2, "args");
    lua_pop(L_, 1);
    apply_sandbox(L_, policy);
    limits_->start(L_);
}

bool LuaHost::within_limits(std::string *error) const {
    *error = limits_->expired();
    return error->empty();
}

LuaHost::~LuaHost() { lua_close(L_); }

void LuaHost::set_world_overrides(const Args &overrides) {
    if (overrides.empty()) return;
    push_args(L_, overrides);
    lua_setfield(L_, LUA_REGISTRYINDEX, world_overrides_key);
}

World *LuaHost::run_scene(const std::string &path, std::string *error) {
    lua_pushcfunction(L_, load_scene);
    lua_pushstring(L_, path.c_str());
    if (!call(L_, 1, 1, error)) return nullptr;
    lua_setfield(L_, LUA_REGISTRYINDEX, "tether.scene_world");  // keeps it alive
    lua_getfield(L_, LUA_REGISTRYINDEX, "tether.scene_world");
    auto *scene = static_cast<LuaWorld *>(luaL_testudata(L_, -1, world_type));  // load_scene made sure
    World *w = scene ? scene->world.get() : nullptr;
    lua_pop(L_, 1);
    if (!w) *error = path + ": the scene closed its world (called its __gc)";
    return w;
}

namespace {

// Reads the runner's results table from the stack top.
std::vector<CaseResult> read_results(lua_State *L) {
    std::vector<CaseResult> results;
    const lua_Integer n = luaL_len(L, -1);
    for (lua_Integer i = 1; i <= n; ++i) {
        lua_geti(L, -1, i);
        CaseResult r;
        lua_getfield(L, -1, "name");
        lua_getfield(L, -2, "ok");
        lua_getfield(L, -3, "message");
        lua_getfield(L, -4, "ms");
        if (lua_isstring(L, -4)) r.name = lua_tostring(L, -4);
        r.passed = lua_toboolean(L, -3);
        if (lua_isstring(L, -2)) r.message = lua_tostring(L, -2);
        r.ms = lua_tonumber(L, -1);
        lua_pop(L, 5);
        results.push_back(std::move(r));
    }
    return results;
}

std::vector<CaseResult> file_failed(const std::string &path, const std::string &why) {
    std::cout << "FAIL  " << path << ": " << why << "\n";
    return {CaseResult{"", false, why, 0}};
}

}  // namespace

std::vector<CaseResult> LuaHost::run_tests(const std::string &path) {
    std::string error;
    if (luaL_loadbuffer(L_, scene_test_source, std::strlen(scene_test_source), "=scene_test") != LUA_OK ||
        !call(L_, 0, 1, &error))
        return file_failed(path, "the test library failed: " + error);
    const int runner = lua_gettop(L_);
    if (luaL_loadfilex(L_, path.c_str(), chunk_mode(L_)) != LUA_OK || !call(L_, 0, 0, &error)) {
        if (error.empty()) error = lua_tostring(L_, -1), lua_pop(L_, 1);
        lua_settop(L_, runner - 1);
        return file_failed(path, error);
    }
    lua_pushvalue(L_, runner);
    lua_pushstring(L_, path.c_str());
    lua_pushcfunction(L_, explain);
    std::vector<CaseResult> results = call(L_, 2, 1, &error) ? read_results(L_) : file_failed(path, error);
    lua_settop(L_, runner - 1);
    return results;
}

}  // namespace tether::lua
