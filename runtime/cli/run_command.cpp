#include "cli/commands.h"
#include "cli/json_writer.h"
#include "cli/options.h"
#include "cli/policy_options.h"
#include "cli/progress.h"
#include "cli/recorder.h"
#include "cli/run_pictures.h"
#include "lua/lua_host.h"
#include "lua/lua_render.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

namespace tether::cli {

namespace {

struct RunOptions {
    std::string scene;
    std::optional<Solver> solver;
    std::optional<uint32_t> threads;
    long long steps = 600;
    bool json = false;
    lua::Args set;
    lua::Args world;
    bool profile = false;
    RecordOptions record;
    PictureOptions pictures;
    lua::ScriptPolicy policy;
};

struct ProfileRow {
    std::string stage, plugin;
    double ms_total, ms_per_step, share;  // share of the whole step's time
};

// The step's stages as timed, with integration as what the others leave and
// the plugin each stage belongs to.
std::vector<ProfileRow> profile_rows(const World &world, PluginCatalog &catalog) {
    std::vector<ProfileRow> rows;
    const Profile *p = world.profile();
    if (!p || world.steps() == 0) return rows;
    double step_ms = 0, staged = 0;
    for (const Profile::Stage &s : p->stages())
        if (s.name == "step") step_ms = s.ms;
        else staged += s.ms;
    const double steps = double(world.steps());
    auto plugin_of = [&](const std::string &kind) {
        std::string error;
        const Kind *k = catalog.find(kind, &error);
        return k ? k->plugin : std::string("-");
    };
    rows.push_back({"integration", plugin_of(world.integrator_name()), step_ms - staged, 0, 0});
    for (const Profile::Stage &s : p->stages()) {
        if (s.name == "step") continue;
        const size_t space = s.name.find(' ');
        rows.push_back({s.name, space == std::string::npos ? "host" : plugin_of(s.name.substr(space + 1)), s.ms, 0, 0});
    }
    for (ProfileRow &r : rows) {
        r.ms_per_step = r.ms_total / steps;
        r.share = step_ms > 0 ? r.ms_total / step_ms : 0;
    }
    return rows;
}

bool take_pair(const std::string &v, lua::Args *into, std::string *why) {
    const size_t eq = v.find('=');
    if (eq == std::string::npos || eq == 0) return *why = "expected key=value", false;
    (*into)[v.substr(0, eq)] = v.substr(eq + 1);
    return true;
}

std::vector<Option> run_options(RunOptions *o) {
    std::vector<Option> options = {
        {"--steps", "N", "steps to run after the scene is built (default 600)",
         [o](const std::string &v, std::string *why) {
             return parse_whole(v, 0, 1LL << 40, &o->steps) || (*why = "expected a whole number >= 0", false);
         }},
        {"--set", "KEY=VALUE", "tether.args.KEY = VALUE for the scene (numbers converted); repeatable",
         [o](const std::string &v, std::string *why) { return take_pair(v, &o->set, why); }},
        {"--world", "KEY=VALUE", "a tether.world{...} setting for every world the scene makes, over its own "
                                 "(integrator=xpbd, substeps=8, iterations=4, ...); repeatable",
         [o](const std::string &v, std::string *why) { return take_pair(v, &o->world, why); }},
        {"--solver", "NAME", "override the scene's solver: gauss_seidel or coloured",
         [o](const std::string &v, std::string *why) {
             Solver s;
             if (!parse_solver(v, &s)) return *why = std::string("expected ") + solver_names, false;
             o->solver = s;
             return true;
         }},
        {"--threads", "K", "override the scene's thread count (coloured solver)",
         [o](const std::string &v, std::string *why) {
             long long k;
             if (!parse_whole(v, 1, 256, &k)) return *why = "expected a whole number in 1..256", false;
             o->threads = uint32_t(k);
             return true;
         }},
        {"--profile", nullptr, "time each stage of the step (integration, each kind, contacts) and report it",
         [o](const std::string &, std::string *) { return o->profile = true; }},
        {"--json", nullptr, "print one JSON object of results instead of a summary",
         [o](const std::string &, std::string *) { return o->json = true; }},
    };
    for (Option &r : record_options(&o->record)) options.push_back(std::move(r));
    for (Option &p : picture_options(&o->pictures)) options.push_back(std::move(p));
    for (Option &r : policy_options(&o->policy)) options.push_back(std::move(r));
    return options;
}

bool parse(const Arguments &args, RunOptions *o, std::string *error) {
    std::vector<std::string> positional;
    if (!parse_options(args, run_options(o), &positional, error)) return false;
    if (positional.empty()) return *error = "no scene given (tether run SCENE.lua)", false;
    if (positional.size() > 1) return *error = "more than one scene given: " + positional[0] + " and " + positional[1], false;
    o->scene = positional[0];
    if (o->record.file.empty() && (!o->record.particles.empty() || o->record.every != 1))
        return *error = "--record-particles and --record-every need --record FILE", false;
    return true;
}

void print_json(const RunOptions &o, const std::string &divergence, const std::vector<ProfileRow> &profile,
                const WorldSettings &settings, const Stats &s, const std::vector<std::string> &plugins,
                double ms_per_step, const std::string &state_hash) {
    JsonWriter j;
    j.begin().key("scene").value(o.scene).key("steps").value(s.steps).key("particles").value(s.particles);
    j.key("constraints").begin();
    for (const auto &[kind, n] : s.constraints) j.key(kind).value(n);
    j.end().key("colliders").begin();
    for (const auto &[kind, n] : s.colliders) j.key(kind).value(n);
    j.end().key("inert_constraints").value(s.inert_constraints);
    j.key("solver").value(solver_name(settings.solver)).key("threads").value(settings.threads);
    j.key("colours").value(s.colours);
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
    j.key("islands").value(s.islands).key("sleeping_islands").value(s.sleeping_islands);
    j.key("island_steps_skipped").value((unsigned long long)s.island_steps_skipped);
    j.key("state_hash").value(state_hash);
    j.key("diverged");
    if (divergence.empty()) j.raw_null();
    else j.value(divergence);
    if (o.profile) {
        j.key("profile").begin_array();
        for (const ProfileRow &r : profile)
            j.begin().key("stage").value(r.stage).key("plugin").value(r.plugin).key("ms_total").value(r.ms_total)
                .key("ms_per_step").value(r.ms_per_step).key("share").value(r.share).end();
        j.end_array();
    }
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
    lua::LuaHost host(catalog, o.set, o.policy);
    host.set_world_overrides(o.world);
    World *world = host.run_scene(o.scene, &error);
    if (!world) {
        std::cerr << "tether run: " << error << "\n";
        return 1;
    }
    if (o.solver || o.threads)
        world->set_solver(o.solver.value_or(world->settings().solver), o.threads.value_or(world->settings().threads));
    if (o.profile) world->enable_profile();
    Recorder recorder;
    if (!o.record.file.empty() && !recorder.open(o.record, *world, &error)) {
        std::cerr << "tether run: " << error << "\n";
        return 2;
    }
    // Only stepping is timed, not recording or the film frames taken between.
    std::chrono::duration<double, std::milli> elapsed{0};
    long long taken = 0;
    bool running = true;
    pictures.stopped(*world, 0);
    {
        Progress progress(o.steps);
        while (running && taken < o.steps) {
            const long long n = pictures.steps_to_next_stop(taken);
            for (long long i = 0; i < n; ++i) {
                if (!host.within_limits(&error)) {  // --timeout or --max-memory
                    running = false;
                    break;
                }
                const auto start = std::chrono::steady_clock::now();
                running = world->step();
                elapsed += std::chrono::steady_clock::now() - start;
                if (!running) break;  // the watchdog stopped it
                ++taken;
                if (recorder.active()) recorder.stepped(*world);
                progress.update(taken);
            }
            pictures.stopped(*world, taken);
        }
    }
    if (!error.empty()) {
        std::cerr << "tether run: " << o.scene << ": " << error << " (after " << taken << " steps)\n";
        return 1;
    }
    if (recorder.active() && !recorder.close(*world, &error)) {
        std::cerr << "tether run: " << error << "\n";
        return 1;
    }
    const double ms_per_step = taken ? elapsed.count() / double(taken) : 0;
    const std::optional<double> shown = o.pictures.timing ? std::optional(ms_per_step) : std::nullopt;
    if (!pictures.finish(*world, {o.scene, catalog.loaded(), shown}, lua::scene_camera(host.state()), &error)) {
        std::cerr << "tether run: " << error << "\n";
        return 1;
    }

    const Stats s = world->stats();
    const std::vector<ProfileRow> profile = profile_rows(*world, catalog);
    if (!o.json && o.profile) {
        std::printf("profile (%llu steps):\n  %-28s %-12s %12s %12s %7s\n", (unsigned long long)world->steps(), "stage",
                    "plugin", "total ms", "ms/step", "share");
        for (const ProfileRow &r : profile)
            std::printf("  %-28s %-12s %12.3f %12.4f %6.1f%%\n", r.stage.c_str(), r.plugin.c_str(), r.ms_total,
                        r.ms_per_step, 100 * r.share);
    }
    const std::string divergence = world->divergence_message();
    if (!divergence.empty()) std::cerr << "tether run: " << o.scene << ": " << divergence << "\n";
    if (o.json) {
        char hash[17];  // as w:state_hash() writes it
        std::snprintf(hash, sizeof hash, "%016llx", (unsigned long long)world->state_hash());
        print_json(o, divergence, profile, world->settings(), s, catalog.loaded(), ms_per_step, hash);
    }
    else print_summary(o, s, catalog.loaded(), ms_per_step);
    return s.has_nan || !divergence.empty() ? 1 : 0;
}

}  // namespace tether::cli
