#pragma once
// One Lua state with the `tether` module: runs scene scripts and scene tests.
#include "core/world.h"
#include "lua/lua_limits.h"
#include "lua/lua_sandbox.h"
#include "plugins/plugin_catalog.h"

#include <lua.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tether::lua {

// `--set key=value` pairs; values that parse as numbers become numbers.
using Args = std::map<std::string, std::string>;

// One scene-test case's outcome. A file that fails as a whole (it does not
// load, raises outside any case, or declares none) gives one result with an
// empty name.
struct CaseResult {
    std::string name;
    bool passed = false;
    std::string message;  // why it failed
    double ms = 0;        // CPU time of the case
};

class LuaHost {
public:
    // Scripts run under the policy: sandboxed unless policy.unsafe, within
    // its time and memory limits (lua_sandbox.h, lua_limits.h); the clock
    // starts here.
    LuaHost(PluginCatalog &catalog, const Args &args, const ScriptPolicy &policy = {});
    ~LuaHost();
    LuaHost(const LuaHost &) = delete;
    LuaHost &operator=(const LuaHost &) = delete;

    lua_State *state() { return L_; }

    // Settings applied to every world the scenes create, over their own
    // (values converted like Args).
    void set_world_overrides(const Args &overrides);

    // Runs a scene file; returns the world it returned, else the last one it
    // created; nullptr with *error set (file, line and message) on failure.
    // The world lives as long as this host.
    World *run_scene(const std::string &path, std::string *error);

    // Runs the scene tests in a file, printing one line per case as it ends.
    std::vector<CaseResult> run_tests(const std::string &path);

    // False, with *error set, once the policy's time is up (for loops the
    // host runs itself, such as tether run's steps).
    bool within_limits(std::string *error) const;

private:
    std::unique_ptr<Limits> limits_;  // before L_: its allocator
    lua_State *L_;
    PluginCatalog &catalog_;
};

}  // namespace tether::lua
