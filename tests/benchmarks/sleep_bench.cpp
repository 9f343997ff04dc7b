// The cost of a step of fifty resting chains (scripts/resting_chains.lua),
// settled for 15 s, with sleeping off (every stick projected every pass) and
// on (every island asleep): what "skip what a scene doesn't need" saves.
#include "layout/layout.h"
#include "lua/lua_host.h"

#include <benchmark/benchmark.h>

namespace {

void RestingChains(benchmark::State &state) {
    tether::PluginCatalog catalog({BUILTIN_PLUGIN_DIR});
    tether::lua::LuaHost host(catalog, {{"sleep", state.range(0) ? "true" : "false"}});
    std::string error;
    tether::World *world = host.run_scene(RESTING_CHAINS_SCENE, &error);
    if (!world) return state.SkipWithError(error.c_str());
    for (int k = 0; k < 900; ++k) world->step();
    for (auto _ : state) world->step();
    state.counters["sleeping_islands"] = world->stats().sleeping_islands;
}
// Argument: sleeping on (1) or off (0).
BENCHMARK(RestingChains)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
