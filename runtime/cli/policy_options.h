#pragma once
// --unsafe, --allow-write, --timeout and --max-memory: the rows every command
// that runs scene scripts (run, test, bench) shares.
#include "cli/options.h"
#include "lua/lua_sandbox.h"

#include <vector>

namespace tether::cli {

std::vector<Option> policy_options(lua::ScriptPolicy *policy);

// The limits `tether test` applies unless told otherwise: scene tests run in
// other people's CI, where a runaway file must fail, not hang.
inline constexpr double kTestTimeoutSeconds = 300;      // per file
inline constexpr size_t kTestMaxMemoryBytes = size_t(1) << 30;  // 1024 MB

}  // namespace tether::cli
