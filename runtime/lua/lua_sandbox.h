#pragma once
// What scene scripts run by the tether command (run, test, bench) may do.
// By default they are sandboxed: no os.execute, io.popen, package.loadlib,
// C modules, debug library, os.exit, os.tmpname or io.tmpfile; chunks load
// as source text only (crafted bytecode can crash the interpreter); and
// files may be written (io.open with w/a/+, io.output, os.remove, os.rename)
// only below the writable directories. Reading is not restricted, and
// `require` still finds the scene library. --unsafe leaves the standard
// libraries whole. The stock-interpreter module is never sandboxed: that
// interpreter is the user's own.
#include <lua.hpp>

#include <filesystem>
#include <vector>

namespace tether::lua {

struct ScriptPolicy {
    bool unsafe = false;
    // Where scripts may write; the current directory when empty.
    std::vector<std::filesystem::path> writable;
    double timeout_seconds = 0;  // 0: no limit (see lua_limits.h)
    size_t max_memory_bytes = 0;
};

// Applies the policy's sandbox to a state that has the standard libraries open.
void apply_sandbox(lua_State *L, const ScriptPolicy &policy);

// The mode for luaL_loadfilex: "t" (source only) in a sandboxed state, else "bt".
const char *chunk_mode(lua_State *L);

}  // namespace tether::lua
