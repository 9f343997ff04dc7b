#pragma once
// A world: particles, constraints batched per kind, colliders, and the
// integrator that owns the step. The step is explicit stages, each entered
// only when it has work: integrate → detect (if a collider detects) →
// relaxation passes over constraint kinds, contacts and colliders.
#include "core/constraint_batch.h"
#include "core/contacts.h"
#include "core/particles.h"

#include <tether/plugin.h>

#include <map>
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
};

struct Stats {
    uint64_t steps = 0;
    uint32_t particles = 0;
    std::map<std::string, uint32_t> constraints;  // count per kind
    std::map<std::string, uint32_t> colliders;
    std::map<std::string, uint64_t> counters;  // "kind.counter" → total
    uint32_t inert_constraints = 0;
    double max_stretch = 0, rms_stretch = 0;
    double kinetic_energy = 0, potential_energy = 0;
    bool has_nan = false;
    size_t contacts = 0;
    double max_penetration = 0;
};

class World : public tether_world {
public:
    World(const tether_integrator_kind *integrator, std::vector<std::byte> integrator_settings,
          const WorldSettings &settings);
    ~World();
    World(const World &) = delete;
    World &operator=(const World &) = delete;

    Particles &particles() { return particles_; }
    const WorldSettings &settings() const { return settings_; }

    uint32_t add_particle(const float pos[3], float inverse_mass);

    // Groups carry their own pass count; group 0 is the world's default.
    uint32_t add_group(uint32_t iterations);
    uint32_t group_count() const { return uint32_t(group_passes_.size()); }
    void set_iterations(uint32_t iterations);

    // Adds a filled item record; the kind must outlive the world.
    uint32_t add_constraint(const tether_constraint_kind *kind, const void *record,
                            const std::vector<uint32_t> &particles, uint32_t group);
    // Returns the collider item's id within its kind.
    uint32_t add_collider(const tether_collider_kind *kind, const void *record);

    // The record of an existing item, to change parameters; call changed() after.
    void *constraint_record(const tether_constraint_kind *kind, uint32_t id);
    void *collider_record(const tether_collider_kind *kind, uint32_t id);
    void collider_changed(const tether_collider_kind *kind);

    void step();
    uint64_t steps() const { return steps_; }

    Stats stats();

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
    void prepare();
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
};

}  // namespace tether
