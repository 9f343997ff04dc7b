// What World::draw shows: each kind through its own draw(), a constraint
// kind without one as lines between its items' particles, and contacts as a
// dot with the vector that would push them out.
#include "core/world.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace {

using Vec3 = std::array<float, 3>;

struct Line {
    Vec3 a, b;
    uint32_t rgba;
};

struct Drawn {
    std::vector<Line> lines;
    int triangles = 0;
    tether_draw sink() {
        return {this,
                [](void *h, const float a[3], const float b[3], uint32_t rgba) {
                    static_cast<Drawn *>(h)->lines.push_back({{a[0], a[1], a[2]}, {b[0], b[1], b[2]}, rgba});
                },
                [](void *h, const float *, const float *, const float *, uint32_t) {
                    ++static_cast<Drawn *>(h)->triangles;
                }};
    }
};

void detect_only(const tether_host *host, tether_world *w, tether_particles *, const void *, const tether_step *s) {
    host->detect(w, s);
}
const tether_integrator_kind detector_only = {sizeof(tether_integrator_kind), "detect_only", "", 0, nullptr, 0,
                                              nullptr, detect_only};

tether::World make_world() { return tether::World(&detector_only, {}, tether::WorldSettings{}); }

// A kind with three particles and a number between them, and no draw().
struct Triple {
    uint32_t a;
    float weight;
    uint32_t b, c;
};
const tether_param triple_params[] = {
    {"a", TETHER_PARTICLE, offsetof(Triple, a), TETHER_REQUIRED, 0, 0, 0, "a"},
    {"weight", TETHER_NUMBER, offsetof(Triple, weight), 0, 1, 0, 1, "not a particle"},
    {"b", TETHER_PARTICLE, offsetof(Triple, b), TETHER_REQUIRED, 0, 0, 0, "b"},
    {"c", TETHER_PARTICLE, offsetof(Triple, c), TETHER_REQUIRED, 0, 0, 0, "c"},
};
const tether_constraint_kind triple = {sizeof(tether_constraint_kind), "triple", "", sizeof(Triple), triple_params, 4,
                                       nullptr, [](tether_particles *, void *, uint32_t, const tether_step *) {}};

TEST(WorldDraw, KindWithoutDrawIsLinesBetweenEachPairOfItsParticles) {
    tether::World w = make_world();
    const float p0[3] = {0, 0, 0}, p1[3] = {1, 0, 0}, p2[3] = {0, 2, 0};
    w.add_particle(p0, 1), w.add_particle(p1, 1), w.add_particle(p2, 1);
    const Triple t{0, 0.5f, 1, 2};
    w.add_constraint(&triple, &t, {0, 1, 2}, 0);
    Drawn d;
    w.draw(d.sink());
    ASSERT_EQ(d.lines.size(), 3u);
    EXPECT_EQ(d.lines[0].a, (Vec3{0, 0, 0}));
    EXPECT_EQ(d.lines[0].b, (Vec3{1, 0, 0}));
    EXPECT_EQ(d.lines[1].b, (Vec3{0, 2, 0}));
    EXPECT_EQ(d.lines[2].a, (Vec3{1, 0, 0}));
    EXPECT_EQ(d.lines[2].b, (Vec3{0, 2, 0}));
    EXPECT_EQ(d.triangles, 0);
}

uint32_t drawn_items = 0;
const tether_constraint_kind self_drawn = {
    sizeof(tether_constraint_kind), "self_drawn", "", 4, nullptr, 0, nullptr,
    [](tether_particles *, void *, uint32_t, const tether_step *) {}, nullptr, nullptr, nullptr,
    [](const tether_particles *, const void *, uint32_t count, const tether_draw *) { drawn_items += count; }};

TEST(WorldDraw, KindWithDrawIsAskedForEveryItemInertOnesToo) {
    drawn_items = 0;
    tether::World w = make_world();
    const float at[3] = {0, 0, 0};
    w.add_particle(at, 0);
    w.add_particle(at, 1);
    const uint32_t item = 0;
    w.add_constraint(&self_drawn, &item, {0}, 0);     // inert: its only particle is immovable
    w.add_constraint(&self_drawn, &item, {0, 1}, 0);
    Drawn d;
    w.draw(d.sink());
    EXPECT_EQ(drawn_items, 2u);
    EXPECT_TRUE(d.lines.empty());
}

int prepared_state = 42;
void *seen_state = nullptr;
const tether_collider_kind drawn_collider = {
    sizeof(tether_collider_kind), "drawn_collider", "", 4, nullptr, 0, nullptr, nullptr, nullptr,
    [](const tether_particles *, const void *, uint32_t) -> void * { return &prepared_state; }, nullptr,
    [](const tether_particles *, const void *, uint32_t, void *state, const tether_draw *out) {
        seen_state = state;
        const float a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0};
        out->triangle(out->host, a, b, c, 0xffffffffu);
    }};

TEST(WorldDraw, ColliderDrawsWithItsPreparedState) {
    seen_state = nullptr;
    tether::World w = make_world();
    const uint32_t item = 0;
    w.add_collider(&drawn_collider, &item);
    Drawn d;
    w.draw(d.sink());
    EXPECT_EQ(seen_state, &prepared_state);
    EXPECT_EQ(d.triangles, 1);
}

// A floor at y = 0 that reports a contact for every particle; nothing
// relaxes in this world, so the contacts stay as detected.
const tether_collider_kind floor_contacts = {
    sizeof(tether_collider_kind), "floor_contacts", "", 4, nullptr, 0, nullptr,
    [](const tether_particles *p, const void *, uint32_t, void *, const tether_step *, const tether_contacts *out) {
        for (uint32_t i = 0; i < p->count; ++i) {
            tether_contact c{};
            c.count = 1;
            c.particle[0] = i;
            c.weight[0] = 1;
            c.normal[1] = 1;
            out->emit(out->host, &c);
        }
    }};

TEST(WorldDraw, ContactIsADotAndItsPenetrationVector) {
    tether::WorldSettings settings;
    settings.gravity[1] = 0;
    tether::World w(&detector_only, {}, settings);
    const float below[3] = {2, -0.25f, 1}, above[3] = {5, 1, 0};
    w.add_particle(below, 1);
    w.add_particle(above, 1);
    const uint32_t item = 0;
    w.add_collider(&floor_contacts, &item);
    w.step();
    Drawn d;
    w.draw(d.sink());
    ASSERT_EQ(d.lines.size(), 3u);
    EXPECT_EQ(d.lines[0].a, (Vec3{2, -0.25f, 1}));  // the dot
    EXPECT_EQ(d.lines[0].b, d.lines[0].a);
    EXPECT_EQ(d.lines[1].a, (Vec3{2, -0.25f, 1}));  // out onto the floor
    EXPECT_EQ(d.lines[1].b, (Vec3{2, 0, 1}));
    EXPECT_NE(d.lines[1].rgba, d.lines[0].rgba);
    EXPECT_EQ(d.lines[2].a, (Vec3{5, 1, 0}));  // not inside: a dot only
    EXPECT_EQ(d.lines[2].b, d.lines[2].a);
}

}  // namespace
