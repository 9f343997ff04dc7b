// The step's stages: the integrator drives detection and relaxation; a stage
// with no work is not entered; groups get their own pass counts.
#include "core/world.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

struct Calls {
    std::vector<std::pair<uint32_t, uint32_t>> projected;  // (pass, count)
    int detects = 0;
} calls;

struct Pair {
    uint32_t a, b;
};

void record_project(tether_particles *, void *, uint32_t count, const tether_step *s) {
    calls.projected.push_back({s->pass, count});
}
const tether_constraint_kind counting = {sizeof(tether_constraint_kind), "counting", "", sizeof(Pair), nullptr, 0,
                                         nullptr, record_project, nullptr, nullptr, nullptr};

void integrate(const tether_host *host, tether_world *w, tether_particles *, const void *, const tether_step *s) {
    host->detect(w, s);
    host->relax(w, s);
}
const tether_integrator_kind stepper = {sizeof(tether_integrator_kind), "stepper", "", 0, nullptr, 0, nullptr,
                                        integrate};

void count_detect(const tether_particles *, const void *, uint32_t, void *, const tether_step *,
                  const tether_contacts *) {
    ++calls.detects;
}
const tether_collider_kind detector = {sizeof(tether_collider_kind), "detector", "", 4, nullptr, 0, nullptr,
                                       count_detect, nullptr, nullptr, nullptr};

tether::World make_world(uint32_t iterations) {
    tether::WorldSettings settings;
    settings.iterations = iterations;
    return tether::World(&stepper, {}, settings);
}

}  // namespace

TEST(World, EachPassProjectsEveryActiveConstraintOfAKindInOneCall) {
    calls = {};
    tether::World w = make_world(3);
    const float at[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i) w.add_particle(at, 1);
    for (uint32_t i = 0; i < 3; ++i) {
        const Pair p{i, i + 1};
        w.add_constraint(&counting, &p, {i, i + 1}, 0);
    }
    w.step();
    const std::vector<std::pair<uint32_t, uint32_t>> expected = {{0, 3}, {1, 3}, {2, 3}};
    EXPECT_EQ(calls.projected, expected);
}

TEST(World, GroupsAskForMorePassesThanTheWorld) {
    calls = {};
    tether::World w = make_world(1);
    const float at[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i) w.add_particle(at, 1);
    const uint32_t body = w.add_group(4);
    const Pair p{0, 1}, q{2, 3};
    w.add_constraint(&counting, &p, {0, 1}, 0);
    w.add_constraint(&counting, &q, {2, 3}, body);
    w.step();
    const std::vector<std::pair<uint32_t, uint32_t>> expected = {{0, 2}, {1, 1}, {2, 1}, {3, 1}};
    EXPECT_EQ(calls.projected, expected);
}

TEST(World, ConstraintBetweenImmovableParticlesIsNeverProjected) {
    calls = {};
    tether::World w = make_world(2);
    const float at[3] = {0, 0, 0};
    w.add_particle(at, 0);
    w.add_particle(at, 0);
    const Pair p{0, 1};
    w.add_constraint(&counting, &p, {0, 1}, 0);
    w.step();
    EXPECT_TRUE(calls.projected.empty());
    EXPECT_EQ(w.stats().inert_constraints, 1u);
}

TEST(World, NoColliderMeansNoDetection) {
    calls = {};
    tether::World w = make_world(2);
    w.step();
    EXPECT_EQ(calls.detects, 0);
    const uint32_t box = 0;
    w.add_collider(&detector, &box);
    w.step();
    w.step();
    EXPECT_EQ(calls.detects, 2);
}

TEST(World, StatsMeasureEnergyFromPositions) {
    tether::WorldSettings settings;
    settings.dt = 0.5f;
    tether::World w(&stepper, {}, settings);
    const float at[3] = {0, 2, 0};
    const uint32_t i = w.add_particle(at, 0.5f);  // 2 kg
    w.particles().px[i] = -1;                     // moving +x at 1 m / 0.5 s = 2 m/s
    const tether::Stats s = w.stats();
    EXPECT_NEAR(s.kinetic_energy, 0.5 * 2 * 2 * 2, 1e-6);
    EXPECT_NEAR(s.potential_energy, 2 * 9.81 * 2, 1e-4);
    EXPECT_FALSE(s.has_nan);
}
