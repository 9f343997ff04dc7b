#include "layout/layout.h"
#include "bench/baseline.h"

#include "bench/reference_cloth_loop.h"
#include "lua/lua_host.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>

namespace tether::bench {

namespace {

using clock = std::chrono::steady_clock;

double ms_since(clock::time_point start) {
    return std::chrono::duration<double, std::milli>(clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// Times `chunks` chunks of `steps` steps of each stepper, interleaved; medians per step.
std::vector<double> interleaved(const std::vector<std::function<void()>> &steppers, int chunks, int steps) {
    std::vector<std::vector<double>> per_step(steppers.size());
    for (int c = 0; c < chunks; ++c)
        for (size_t s = 0; s < steppers.size(); ++s) {
            const auto start = clock::now();
            for (int k = 0; k < steps; ++k) steppers[s]();
            per_step[s].push_back(ms_since(start) / steps);
        }
    std::vector<double> out;
    for (const auto &v : per_step) out.push_back(median(v));
    return out;
}

struct ClothScene {
    std::unique_ptr<lua::LuaHost> host;
    World *world = nullptr;
};

ClothScene load_cloth(PluginCatalog &catalog, int n, int iterations, bool approx, std::string *error) {
    ClothScene s;
    s.host = std::make_unique<lua::LuaHost>(
        catalog, lua::Args{{"n", std::to_string(n)}, {"iterations", std::to_string(iterations)},
                           {"approx", approx ? "true" : "false"}});
    s.world = s.host->run_scene((layout::script_library_dir().parent_path() / "cloth.lua").string(), error);
    return s;
}

}  // namespace

BaselineReport measure_baseline(PluginCatalog &catalog, bool quick) {
    BaselineReport r{};
    r.n = quick ? 64 : 128;
    r.iterations = 8;
    const int chunks = quick ? 5 : 9, steps = quick ? 6 : 10;
    r.steps = chunks * steps;

    ReferenceClothLoop plain(r.n, r.iterations);
    ClothScene tether = load_cloth(catalog, r.n, r.iterations, true, &r.failure);
    if (!tether.world) return r;
    const std::vector<double> ms = interleaved({[&] { plain.step(); }, [&] { tether.world->step(); }}, chunks, steps);
    r.plain_ms_per_step = ms[0];
    r.tether_ms_per_step = ms[1];
    r.ratio = ms[1] / ms[0];
    r.plain_rms_stretch = plain.rms_stretch();
    r.tether_rms_stretch = tether.world->stats().rms_stretch;

    struct Path {
        const char *name;
        bool approx;
        Solver solver;
        uint32_t threads;
    };
    const Path paths[] = {{"gauss_seidel exact", false, Solver::gauss_seidel, 1},
                          {"gauss_seidel approx", true, Solver::gauss_seidel, 1},
                          {"coloured_scalar approx", true, Solver::coloured_scalar, 1},
                          {"coloured (SIMD) approx", true, Solver::coloured, 1},
                          {"coloured (SIMD) approx x2 threads", true, Solver::coloured, 2}};
    std::vector<ClothScene> scenes;
    std::vector<std::function<void()>> steppers;
    for (const Path &p : paths) {
        scenes.push_back(load_cloth(catalog, r.n, r.iterations, p.approx, &r.failure));
        if (!scenes.back().world) return r;
        scenes.back().world->set_solver(p.solver, p.threads);
        World *w = scenes.back().world;
        steppers.push_back([w] { w->step(); });
    }
    const std::vector<double> path_ms = interleaved(steppers, chunks, steps);
    for (size_t k = 0; k < scenes.size(); ++k) {
        const Stats s = scenes[k].world->stats();
        const double projections = double(r.iterations) * s.constraints.at("stick");
        r.paths.push_back({paths[k].name, path_ms[k], path_ms[k] * 1e6 / projections, s.rms_stretch});
    }
    return r;
}

void print_baseline(const BaselineReport &r) {
    if (!r.failure.empty()) {
        std::printf("\nbaseline: %s\n", r.failure.c_str());
        return;
    }
    std::printf("\nreference cloth N=%d, %d iterations, %d steps (medians of interleaved chunks):\n", r.n, r.iterations,
                r.steps);
    std::printf("  plain hand-written loop   %8.3f ms/step   rms stretch %.4g\n", r.plain_ms_per_step, r.plain_rms_stretch);
    std::printf("  tether (gauss_seidel)     %8.3f ms/step   rms stretch %.4g   ratio %.3f\n", r.tether_ms_per_step,
                r.tether_rms_stretch, r.ratio);
    std::printf("\nsolver paths, same cloth, equal iterations (ns per projection includes integration):\n");
    for (const SolverPath &p : r.paths)
        std::printf("  %-36s %8.3f ms/step %7.2f ns/projection   rms stretch %.4g\n", p.name.c_str(), p.ms_per_step,
                    p.ns_per_projection, p.rms_stretch);
}

void baseline_json(const BaselineReport &r, cli::JsonWriter &j) {
    j.begin().key("n").value(r.n).key("iterations").value(r.iterations).key("steps").value(r.steps);
    j.key("plain_ms_per_step").value(r.plain_ms_per_step).key("tether_ms_per_step").value(r.tether_ms_per_step);
    j.key("ratio").value(r.ratio).key("plain_rms_stretch").value(r.plain_rms_stretch);
    j.key("tether_rms_stretch").value(r.tether_rms_stretch).key("solver_paths").begin_array();
    for (const SolverPath &p : r.paths)
        j.begin().key("path").value(p.name).key("ms_per_step").value(p.ms_per_step).key("ns_per_projection")
            .value(p.ns_per_projection).key("rms_stretch").value(p.rms_stretch).end();
    j.end_array();
    if (!r.failure.empty()) j.key("failure").value(r.failure);
    j.end();
}

}  // namespace tether::bench
