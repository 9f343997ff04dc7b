#include "cli/commands.h"
#include "cli/json_writer.h"
#include "cli/options.h"
#include "cli/run_pictures.h"
#include "lua/lua_host.h"
#include "lua/lua_render.h"

#include <chrono>
#include <cstdio>
#include <iostream>

namespace tether::cli {

namespace {

struct RunOptions {
    std::string scene;
    long long steps = 600;
    bool json = false;
    lua::Args set;
    PictureOptions pictures;
};

std::vector<Option> run_options(RunOptions *o) {
    std::vector<Option> options = {
        {"--steps", "N", "steps to run after the scene is built (default 600)",
         [o](const std::string &v, std::string *why) {
             return parse_whole(v, 0, 1LL << 40, &o->steps) || (*why = "expected a whole number >= 0", false);
         }},
        {"--set", "KEY=VALUE", "tether.args.KEY = VALUE for the scene (numbers converted); repeatable",
         [o](const std::string &v, std::string *why) {
             const size_t eq = v.find('=');
             if (eq == std::string::npos || eq == 0) return *why = "expected key=value", false;
             o->set[v.substr(0, eq)] = v.substr(eq + 1);
             return true;
         }},
        {"--json", nullptr, "print one JSON object of results instead of a summary",
         [o](const std::string &, std::string *) { return o->json = true; }},
    };
    for (Option &p : picture_options(&o->pictures)) options.push_back(std::move(p));
    return options;
}

bool parse(const Arguments &args, RunOptions *o, std::string *error) {
    std::vector<std::string> positional;
    if (!parse_options(args, run_options(o), &positional, error)) return false;
    if (positional.empty()) return *error = "no scene given (tether run SCENE.lua)", false;
    if (positional.size() > 1) return *error = "more than one scene given: " + positional[0] + " and " + positional[1], false;
    o->scene = positional[0];
    return true;
}

void print_json(const RunOptions &o, const Stats &s, const std::vector<std::string> &plugins, double ms_per_step) {
    JsonWriter j;
    j.begin().key("scene").value(o.scene).key("steps").value(s.steps).key("particles").value(s.particles);
    j.key("constraints").begin();
    for (const auto &[kind, n] : s.constraints) j.key(kind).value(n);
    j.end().key("colliders").begin();
    for (const auto &[kind, n] : s.colliders) j.key(kind).value(n);
    j.end().key("inert_constraints").value(s.inert_constraints);
    j.key("plugins_loaded").begin_array();
    for (const std::string &p : plugins) j.value(p);
    j.end_array();
    j.key("ms_per_step").value(ms_per_step).key("max_stretch").value(s.max_stretch);
    j.key("rms_stretch").value(s.rms_stretch).key("kinetic_energy").value(s.kinetic_energy);
    j.key("potential_energy").value(s.potential_energy).key("has_nan").value(s.has_nan);
    j.key("counters").begin();
    for (const auto &[name, n] : s.counters) j.key(name).value((unsigned long long)n);
    j.end();
    j.key("contacts").value(s.contacts).key("max_penetration").value(s.max_penetration);
    j.end();
    std::cout << j.str() << "\n";
}

void print_summary(const RunOptions &o, const Stats &s, const std::vector<std::string> &plugins, double ms_per_step) {
    std::printf("%s: %llu steps, %u particles, constraints:", o.scene.c_str(), (unsigned long long)s.steps, s.particles);
    for (const auto &[kind, n] : s.constraints) std::printf(" %s %u", kind.c_str(), n);
    if (s.inert_constraints) std::printf(" (%u between immovable particles, never projected)", s.inert_constraints);
    std::printf("\n  %.3f ms/step; stretch rms %.4g max %.4g; energy kinetic %.6g J potential %.6g J%s\n", ms_per_step,
                s.rms_stretch, s.max_stretch, s.kinetic_energy, s.potential_energy, s.has_nan ? "; NaN found" : "");
    if (!s.colliders.empty()) std::printf("  contacts %zu, max penetration %.4g m\n", s.contacts, s.max_penetration);
    std::printf("  plugins loaded:");
    for (const std::string &p : plugins) std::printf(" %s", p.c_str());
    std::printf("\n");
}

}  // namespace

int run_command(const Arguments &args) {
    RunOptions o;
    std::string error;
    RunPictures pictures;
    if (!parse(args, &o, &error) || !pictures.start(o.pictures, o.steps, &error)) {
        std::cerr << "tether run: " << error << "\n";
        return 2;
    }
    PluginCatalog catalog(PluginCatalog::default_directories());
    lua::LuaHost host(catalog, o.set);
    World *world = host.run_scene(o.scene, &error);
    if (!world) {
        std::cerr << "tether run: " << error << "\n";
        return 1;
    }
    // Only stepping is timed, not the film frames taken between.
    std::chrono::duration<double, std::milli> elapsed{0};
    pictures.stopped(*world, 0);
    for (long long done = 0; done < o.steps;) {
        const long long n = pictures.steps_to_next_stop(done);
        const auto start = std::chrono::steady_clock::now();
        for (long long i = 0; i < n; ++i) world->step();
        elapsed += std::chrono::steady_clock::now() - start;
        pictures.stopped(*world, done += n);
    }
    const double ms_per_step = o.steps ? elapsed.count() / double(o.steps) : 0;
    const std::optional<double> shown = o.pictures.timing ? std::optional(ms_per_step) : std::nullopt;
    if (!pictures.finish(*world, {o.scene, catalog.loaded(), shown}, lua::scene_camera(host.state()), &error)) {
        std::cerr << "tether run: " << error << "\n";
        return 1;
    }

    const Stats s = world->stats();
    if (o.json) print_json(o, s, catalog.loaded(), ms_per_step);
    else print_summary(o, s, catalog.loaded(), ms_per_step);
    return s.has_nan ? 1 : 0;
}

}  // namespace tether::cli
