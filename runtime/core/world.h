#pragma once
// A world: particles, constraints batched per kind, colliders, and the
// integrator that owns the step. The step is explicit stages, each entered
// only when it has work: integrate → detect (if a collider detects) →
// relaxation passes over constraint kinds, contacts and colliders.
#include "core/acceleration.h"
#include "core/constraint_batch.h"
#include "core/contacts.h"
#include "core/islands.h"
#include "core/particles.h"
#include "core/profile.h"
#include "core/thread_pool.h"
#include "core/watchdog.h"

#include <tether/plugin.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct tether_world {};  // opaque to plugins; a World is one

namespace tether {

struct ColliderBatch {
    const tether_collider_kind *kind;
    std::vector<std::byte> items;
    uint32_t count = 0;
    void *state = nullptr;  // from kind->prepare, rebuilt when items change
    bool dirty = true;
};

struct WorldSettings {
    float gravity[3] = {0, -9.81f, 0};
    float dt = 1.f / 60;
    uint32_t iterations = 8;  // relaxation passes of the default group
    Solver solver = Solver::gauss_seidel;
    uint32_t threads = 1;     // used by the coloured solver
    bool watchdog = true;     // stop and report when the state diverges
    SleepSettings sleep;
    AccelerationSettings acceleration;  // over-relaxation, Chebyshev (core/acceleration.h)
};

// A solver by name (see solver_names); false for anything else.
bool parse_solver(const std::string &name, Solver *out);
const char *solver_name(Solver s);
inline constexpr const char *solver_names = "\"gauss_seidel\", \"coloured\" or \"coloured_scalar\"";

struct Stats {
    uint64_t steps = 0;
    uint32_t particles = 0;
    std::map<std::string, uint32_t> constraints;  // count per kind
    std::map<std::string, uint32_t> colliders;
    std::map<std::string, uint64_t> counters;  // "kind.counter" → total; "acceleration.restarts" when on
    uint32_t inert_constraints = 0;
    uint32_t colours = 0;  // most colours of any kind, with the coloured solver
    double max_stretch = 0, rms_stretch = 0;
    double kinetic_energy = 0, potential_energy = 0;
    bool has_nan = false;
    size_t contacts = 0;
    double max_penetration = 0;
    uint32_t islands = 0, sleeping_islands = 0;
    uint64_t island_steps_skipped = 0;
};

class World : public tether_world {
public:
    World(const tether_integrator_kind *integrator, std::vector<std::byte> integrator_settings,
          const WorldSettings &settings);
    ~World();
    World(const World &) = delete;
    World &operator=(const World &) = delete;

    Particles &particles() { return particles_; }

    // A script moved a particle or changed a constraint on it: its island wakes.
    void wake(uint32_t particle);
    void wake_all();  // a world piece moved: anything may be touched
    // Inverse mass as the scene gave it, whether or not its island sleeps.
    float inv_mass(uint32_t particle) const { return islands_.awake_inv_mass(particles_, particle); }
    const WorldSettings &settings() const { return settings_; }
    const char *integrator_name() const { return integrator_->name; }

    uint32_t add_particle(const float pos[3], float inverse_mass);

    // Groups carry their own pass count; group 0 is the world's default.
    uint32_t add_group(uint32_t iterations);
    uint32_t group_count() const { return uint32_t(group_passes_.size()); }
    void set_iterations(uint32_t iterations);
    void set_solver(Solver solver, uint32_t threads);
    void set_watchdog(bool on) { settings_.watchdog = on; }
    // The scene moved particles or changed items itself (w:set_pos, w:set):
    // the watchdog takes the scene's energy scale again before the next step,
    // so a kick the scene gives is not mistaken for a divergence. Adding
    // particles, constraints and colliders does this by itself.
    void state_edited() { watchdog_.disarm(); }

    // Adds a filled item record; the kind must outlive the world.
    uint32_t add_constraint(const tether_constraint_kind *kind, const void *record,
                            const std::vector<uint32_t> &particles, uint32_t group);
    // Returns the collider item's id within its kind.
    uint32_t add_collider(const tether_collider_kind *kind, const void *record);

    // The record of an existing item, to change parameters; call changed() after.
    void *constraint_record(const tether_constraint_kind *kind, uint32_t id);
    void *collider_record(const tether_collider_kind *kind, uint32_t id);
    void collider_changed(const tether_collider_kind *kind);

    // One step; false once the watchdog has found the state diverged (the
    // world then stays as it was when that was found and steps no more).
    bool step();
    uint64_t steps() const { return steps_; }
    // Set when the watchdog stopped the world: what, where, and the constraint
    // kind with the largest error then.
    const std::optional<Divergence> &divergence() const { return divergence_; }
    std::string divergence_message() const;

    // Starts timing the step's stages (tether run --profile); nullptr when off.
    void enable_profile();
    const Profile *profile() const { return profile_.get(); }

    Stats stats();

    // FNV-1a over the bits of every position and previous position: equal
    // hashes mean bit-identical states.
    uint64_t state_hash() const;
    // Shows the world without changing it (world_draw.cpp): each constraint
    // kind's draw(), or lines between its items' particles; each collider
    // kind's draw(); each contact as a dot and its penetration vector.
    void draw(const tether_draw &out);

private:
    static const tether_host host_calls_;
    static void host_detect(tether_world *w, const tether_step *s);
    static void host_relax(tether_world *w, const tether_step *s);
    void detect(const tether_step &s);
    void relax(const tether_step &s);
    void project(ConstraintBatch &b, const ConstraintBatch::Range &r, const tether_step &s);
    void project_cells(ConstraintBatch &b, const ConstraintBatch::Range *ranges, uint32_t count,
                       const tether_step &s);
    void prepare();
    // Records the watchdog's verdict and the kind with the largest error; returns false.
    bool stop(const Divergence &d);
    ConstraintBatch &batch_for(const tether_constraint_kind *kind);

    Particles particles_;
    tether_particles view_{};
    WorldSettings settings_;
    const tether_integrator_kind *integrator_;
    std::vector<std::byte> integrator_settings_;
    std::vector<ConstraintBatch> constraints_;
    std::vector<ColliderBatch> colliders_;
    bool any_detect_ = false, any_collider_project_ = false;
    Contacts contacts_;
    std::vector<uint32_t> group_passes_;
    bool groups_changed_ = true;
    uint32_t passes_ = 0;
    uint64_t steps_ = 0;
    std::unique_ptr<ThreadPool> pool_;
    std::unique_ptr<Profile> profile_;
    Acceleration acceleration_;
    void refresh_inert();
    void wake_touched();

    Islands islands_;
    bool islands_dirty_ = true;
    Watchdog watchdog_;
    std::optional<Divergence> divergence_;
    std::string divergence_kind_;
};

}  // namespace tether
