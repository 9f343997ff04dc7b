#include "bench/problem_run.h"

#include "bench/converged_reference.h"
#include "lua/lua_handles.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace tether::bench {

namespace {

// Knobs that are world settings; the rest go to the problem's build().
constexpr const char *world_keys[] = {"integrator", "substeps", "passes",     "iterations", "solver",
                                       "threads",    "dt",       "relaxation", "chebyshev"};

std::string text_of(lua_State *L, int index) {
    if (lua_type(L, index) == LUA_TNUMBER) {
        // The shortest text that reads back as the same double: 0.9, not 0.90000000000000002.
        char buf[32];
        const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, lua_tonumber(L, index));
        return std::string(buf, r.ptr);
    }
    if (lua_type(L, index) == LUA_TBOOLEAN) return lua_toboolean(L, index) ? "true" : "false";
    return lua_tostring(L, index) ? lua_tostring(L, index) : "";
}

void push_value(lua_State *L, const std::string &v) {
    if (v == "true" || v == "false") lua_pushboolean(L, v == "true");
    else if (lua_stringtonumber(L, v.c_str()) == 0) lua_pushstring(L, v.c_str());
}

// Runs the file and leaves the list of its problem tables on the stack.
bool push_problem_list(lua_State *L, const std::string &file, std::string *error) {
    if (luaL_loadfilex(L, file.c_str(), lua::chunk_mode(L)) != LUA_OK || lua_pcall(L, 0, 1, 0) != LUA_OK) {
        *error = lua_tostring(L, -1);
        lua_pop(L, 1);
        return false;
    }
    if (!lua_istable(L, -1)) {
        *error = file + ": a benchmark file returns a problem table or a list of them";
        lua_pop(L, 1);
        return false;
    }
    if (lua_getfield(L, -1, "name") != LUA_TNIL) {  // a single problem: wrap it
        lua_pop(L, 1);
        lua_createtable(L, 1, 0);
        lua_insert(L, -2);
        lua_seti(L, -2, 1);
    } else {
        lua_pop(L, 1);
    }
    return true;
}

// Leaves the problem named `name` from the list on the stack top.
bool push_problem(lua_State *L, const std::string &name) {
    const lua_Integer n = luaL_len(L, -1);
    for (lua_Integer i = 1; i <= n; ++i) {
        lua_geti(L, -1, i);
        lua_getfield(L, -1, "name");
        const bool found = lua_isstring(L, -1) && name == lua_tostring(L, -1);
        lua_pop(L, 1);
        if (found) return true;
        lua_pop(L, 1);
    }
    return false;
}

double field_number(lua_State *L, int table, const char *key, double fallback) {
    lua_getfield(L, table, key);
    const double v = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : fallback;
    lua_pop(L, 1);
    return v;
}

}  // namespace

lua::Args world_settings(const Config &config) {
    lua::Args out;
    for (const char *key : world_keys)
        if (auto it = config.find(key); it != config.end()) out[key] = it->second;
    return out;
}

std::vector<ProblemInfo> read_problems(PluginCatalog &catalog, const std::string &file, const std::string &sweep,
                                       std::string *error, const lua::ScriptPolicy &policy) {
    lua::LuaHost host(catalog, {}, policy);
    lua_State *L = host.state();
    std::vector<ProblemInfo> problems;
    if (!push_problem_list(L, file, error)) return problems;
    const lua_Integer n = luaL_len(L, -1);
    for (lua_Integer i = 1; i <= n; ++i) {
        lua_geti(L, -1, i);
        const int t = lua_gettop(L);
        ProblemInfo p;
        p.file = file;
        lua_getfield(L, t, "name");
        p.name = text_of(L, -1);
        lua_getfield(L, t, "doc");
        p.doc = text_of(L, -1);
        lua_pop(L, 2);
        if (p.name.empty() || lua_getfield(L, t, "sweep") != LUA_TTABLE || lua_getfield(L, -1, sweep.c_str()) != LUA_TTABLE) {
            *error = file + ": problem " + std::to_string(i) + " needs a name and sweep." + sweep + " (a list of configurations)";
            return {};
        }
        const lua_Integer configs = luaL_len(L, -1);
        for (lua_Integer c = 1; c <= configs; ++c) {
            lua_geti(L, -1, c);
            Config config;
            lua_pushnil(L);
            while (lua_next(L, -2)) {
                config[text_of(L, -2)] = text_of(L, -1);
                lua_pop(L, 1);
            }
            lua_pop(L, 1);
            p.configs.push_back(config);
        }
        lua_settop(L, t - 1);
        problems.push_back(std::move(p));
    }
    return problems;
}

RunResult run_problem(PluginCatalog &catalog, const ProblemInfo &problem, const Config &config,
                      const lua::ScriptPolicy &policy, bool references) {
    RunResult r;
    lua::LuaHost host(catalog, {}, policy);
    host.set_world_overrides(world_settings(config));
    lua_State *L = host.state();
    std::string error;
    if (!push_problem_list(L, problem.file, &error)) return r.failure = error, r;
    if (!push_problem(L, problem.name)) return r.failure = problem.file + ": no problem " + problem.name, r;
    const int t = lua_gettop(L);

    lua_getfield(L, t, "build");
    lua_createtable(L, 0, int(config.size()));
    for (const auto &[key, value] : config) {
        push_value(L, value);
        lua_setfield(L, -2, key.c_str());
    }
    if (lua_pcall(L, 1, 2, 0) != LUA_OK) return r.failure = lua_tostring(L, -1), r;
    const int world_index = t + 1, state_index = t + 2;
    if (!luaL_testudata(L, world_index, lua::world_type))
        return r.failure = problem.name + ": build() must return a world (and optionally a state table)", r;
    World &world = *lua::check_world(L, world_index).world;

    const WorldSettings &ws = world.settings();
    const double dt = ws.dt;
    char dt_text[32];
    std::snprintf(dt_text, sizeof dt_text, "%.6g", dt);
    r.settings = {{"integrator", world.integrator_name()}, {"solver", solver_name(ws.solver)},
                  {"iterations", std::to_string(ws.iterations)}, {"threads", std::to_string(ws.threads)},
                  {"dt", dt_text}};
    const long long steps = std::max(1LL, std::llround(field_number(L, t, "seconds", 10) / dt));
    const long long sample_every = std::llround(field_number(L, t, "sample_every", 0));
    lua_getfield(L, t, "sample");
    const int sample = lua_gettop(L);

    // reference(config) → {scene, n, seconds}: the positions then against a converged run.
    Reference reference;
    long long reference_step = -1;
    double position_error = NAN;
    if (references && lua_getfield(L, t, "reference") == LUA_TFUNCTION) {
        lua_createtable(L, 0, int(config.size()));
        for (const auto &[key, value] : config) {
            push_value(L, value);
            lua_setfield(L, -2, key.c_str());
        }
        if (lua_pcall(L, 1, 1, 0) != LUA_OK) return r.failure = lua_tostring(L, -1), r;
        if (lua_istable(L, -1)) {
            const int spec_index = lua_gettop(L);
            lua_getfield(L, spec_index, "scene");
            ReferenceSpec spec{text_of(L, -1), int(field_number(L, spec_index, "n", 32)),
                               field_number(L, spec_index, "seconds", 1)};
            lua_pop(L, 1);
            reference = converged_reference(spec);
            if (!reference.failure.empty()) return r.failure = problem.name + ": " + reference.failure, r;
            if (reference.positions.size() != 3 * size_t(world.particles().size()))
                return r.failure = problem.name + ": the reference has another particle count than the world", r;
            reference_step = std::llround(spec.seconds / dt);
            char text[256];
            std::snprintf(text, sizeof text, "%s n=%d at %g s: %d substeps, %d iterations, last change %.3g m%s; %s",
                          spec.scene.c_str(), spec.n, spec.seconds, reference.substeps, reference.iterations,
                          reference.change_m, reference.converged ? "" : " (not converged to 1e-6 m)",
                          reference.path.c_str());
            r.reference = text;
        }
    }
    lua_settop(L, sample);

    // Five chunks: their median time is robust to a noisy neighbour on the machine.
    constexpr int chunks = 5;
    std::vector<double> chunk_ms(chunks, 0.0);
    using clock = std::chrono::steady_clock;
    for (long long k = 0; k < steps; ++k) {
        const auto start = clock::now();
        if (!world.step()) {  // diverged: infinitely wrong, whatever its errors() would say
            r.ms_per_sim_s = chunk_ms[0] / (double(std::max(k, 1LL)) * dt);
            r.ms_per_step = r.ms_per_sim_s * dt;
            lua_getfield(L, t, "errors");
            lua_pushvalue(L, world_index);
            lua_pushvalue(L, state_index);
            if (lua_pcall(L, 2, 1, 0) == LUA_OK && lua_istable(L, -1)) {
                lua_pushnil(L);
                while (lua_next(L, -2)) {
                    r.errors[text_of(L, -2)] = INFINITY;
                    lua_pop(L, 1);
                }
            }
            if (r.errors.empty()) r.errors["diverged"] = INFINITY;
            if (reference_step >= 0) r.errors["position_rms_m"] = k < reference_step ? INFINITY : position_error;
            return r;
        }
        chunk_ms[size_t(k * chunks / steps)] += std::chrono::duration<double, std::milli>(clock::now() - start).count();
        if (k + 1 == reference_step) {
            const Particles &p = world.particles();
            double sum = 0;
            for (uint32_t i = 0; i < p.size(); ++i) {
                const double *q = &reference.positions[3 * size_t(i)];
                sum += (p.x[i] - q[0]) * (p.x[i] - q[0]) + (p.y[i] - q[1]) * (p.y[i] - q[1]) +
                       (p.z[i] - q[2]) * (p.z[i] - q[2]);
            }
            position_error = std::sqrt(sum / double(std::max(1u, p.size())));
        }
        if (sample_every > 0 && (k + 1) % sample_every == 0 && lua_isfunction(L, sample)) {
            lua_pushvalue(L, sample);
            lua_pushvalue(L, world_index);
            lua_pushvalue(L, state_index);
            lua_pushnumber(L, double(k + 1) * dt);
            if (lua_pcall(L, 3, 0, 0) != LUA_OK) return r.failure = lua_tostring(L, -1), r;
        }
    }
    std::vector<long long> chunk_steps(chunks, 0);
    for (long long k = 0; k < steps; ++k) ++chunk_steps[size_t(k * chunks / steps)];
    std::vector<double> per_step;
    for (int c = 0; c < chunks; ++c)
        if (chunk_steps[c]) per_step.push_back(chunk_ms[c] / double(chunk_steps[c]));
    std::nth_element(per_step.begin(), per_step.begin() + per_step.size() / 2, per_step.end());
    r.ms_per_step = per_step[per_step.size() / 2];
    r.ms_per_sim_s = r.ms_per_step / dt;

    lua_getfield(L, t, "errors");
    lua_pushvalue(L, world_index);
    lua_pushvalue(L, state_index);
    if (lua_pcall(L, 2, 1, 0) != LUA_OK) return r.failure = lua_tostring(L, -1), r;
    if (!lua_istable(L, -1)) return r.failure = problem.name + ": errors() must return {kind = value}", r;
    lua_pushnil(L);
    while (lua_next(L, -2)) {
        r.errors[text_of(L, -2)] = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : NAN;
        lua_pop(L, 1);
    }
    if (reference_step >= 0) r.errors["position_rms_m"] = std::isnan(position_error) ? INFINITY : position_error;
    return r;
}

}  // namespace tether::bench
