// What the box_world collider promises: every movable particle ends inside
// the box, moved to the nearest point of it; particles already inside and
// immovable particles are left exactly as they are.
#include "plugin_fixture.h"

#include <gtest/gtest.h>

namespace {

using tether_test::Items;
using tether_test::Particles;
using tether_test::Plugin;
using Vec3 = std::array<float, 3>;

const Plugin &plugin() {
    static const Plugin p(BOX_WORLD_PLUGIN_PATH);
    return p;
}
const tether_collider_kind &box_world() { return *plugin().colliders.at(0); }

TEST(BoxWorld, RegistersOneColliderKindThatProjects) {
    EXPECT_EQ(plugin().abi_version, TETHER_ABI_VERSION);
    ASSERT_EQ(plugin().register_result, 0);
    ASSERT_EQ(plugin().kinds(), std::vector<std::string>{"collider box_world"});
    EXPECT_NE(box_world().project, nullptr);
    EXPECT_EQ(box_world().detect, nullptr);
}

TEST(BoxWorld, SchemaIsWellFormed) {
    const auto problems =
        tether_test::schema_problems(box_world().params, box_world().param_count, box_world().item_size);
    EXPECT_TRUE(problems.empty()) << tether_test::joined(problems);
}

TEST(BoxWorld, DefaultIsTheTwentyMetreCube) {
    Items items(box_world());
    ASSERT_EQ(items.init(box_world().init, Particles(0).view()), "");
    EXPECT_EQ(items.vec3("min"), (Vec3{-10, -10, -10}));
    EXPECT_EQ(items.vec3("max"), (Vec3{10, 10, 10}));
}

TEST(BoxWorld, ClampsMovableParticlesIntoTheBoxAndLeavesTheRest) {
    Particles p(5);
    p.place(0, {0.5f, 0.25f, 0.75f});  // inside
    p.place(1, {-3, 0.5f, 0.5f});      // left of it
    p.place(2, {2, 5, -1});            // beyond a corner
    p.place(3, {1, 0, 1});             // on the boundary
    p.place(4, {9, 9, 9}, 0.0f);       // outside but immovable
    Items items(box_world());
    items.set("min", Vec3{0, 0, 0}).set("max", Vec3{1, 1, 1});
    ASSERT_EQ(items.init(box_world().init, p.view()), "");
    tether_test::project(box_world(), p, items);
    EXPECT_EQ(p.pos(0), (Vec3{0.5f, 0.25f, 0.75f}));
    EXPECT_EQ(p.pos(1), (Vec3{0, 0.5f, 0.5f}));
    EXPECT_EQ(p.pos(2), (Vec3{1, 1, 0}));
    EXPECT_EQ(p.pos(3), (Vec3{1, 0, 1}));
    EXPECT_EQ(p.pos(4), (Vec3{9, 9, 9}));
}

// A particle that starts outside (x* outside too) is moved in with x*, so the
// move is no velocity; one that crossed the wall this step (x* inside) keeps
// its x* and bounces as Verlet makes it.
TEST(BoxWorld, AParticleStartedOutsideIsMovedInWithoutGainingVelocity) {
    Particles p(2);
    p.place(0, {50, 0.5f, 0.5f});  // started 49 m outside, at rest
    p.place(1, {1.5f, 0.5f, 0.5f});
    p.px[1] = 0.75f;  // came from inside
    Items items(box_world());
    items.set("min", Vec3{0, 0, 0}).set("max", Vec3{1, 1, 1});
    ASSERT_EQ(items.init(box_world().init, p.view()), "");
    tether_test::project(box_world(), p, items);
    EXPECT_EQ(p.pos(0), (Vec3{1, 0.5f, 0.5f}));
    EXPECT_EQ(p.px[0], 1.0f);   // at rest still
    EXPECT_EQ(p.pos(1), (Vec3{1, 0.5f, 0.5f}));
    EXPECT_EQ(p.px[1], 0.75f);  // untouched: the collision's velocity is Verlet's
}

// Enough particles for the vectorised body and its scalar tail to both run.
TEST(BoxWorld, EveryParticleOfALargeCloudEndsInside) {
    const uint32_t n = 1000;
    Particles p(n);
    for (uint32_t i = 0; i < n; ++i)
        p.place(i, {float(i % 7) - 3, float(i % 11) - 5, float(i % 13) - 6});
    Items items(box_world());
    items.set("min", Vec3{-2, -1, -4}).set("max", Vec3{2, 3, 4});
    ASSERT_EQ(items.init(box_world().init, p.view()), "");
    tether_test::project(box_world(), p, items);
    for (uint32_t i = 0; i < n; ++i) {
        ASSERT_GE(p.x[i], -2.0f) << i;
        ASSERT_LE(p.x[i], 2.0f) << i;
        ASSERT_GE(p.y[i], -1.0f) << i;
        ASSERT_LE(p.y[i], 3.0f) << i;
        ASSERT_GE(p.z[i], -4.0f) << i;
        ASSERT_LE(p.z[i], 4.0f) << i;
    }
}

TEST(BoxWorld, InitRefusesMinGreaterThanMax) {
    Items items(box_world());
    items.set("min", Vec3{0, 2, 0}).set("max", Vec3{1, 1, 1});
    const std::string err = items.init(box_world().init, Particles(0).view());
    EXPECT_NE(err.find("min.y"), std::string::npos) << err;
    EXPECT_NE(err.find("max.y"), std::string::npos) << err;
}

// draw(): the twelve edges, each along one axis, between two corners.
TEST(BoxWorld, DrawsTheTwelveEdgesOfTheBox) {
    Particles p(0);
    Items items(box_world());
    items.set("min", Vec3{-1, 0, -2}).set("max", Vec3{1, 3, 2});
    ASSERT_EQ(items.init(box_world().init, p.view()), "");
    const tether_test::Drawing d = tether_test::draw(box_world(), p, items);
    ASSERT_EQ(d.lines.size(), 12u);
    EXPECT_TRUE(d.triangles.empty());
    int along[3] = {0, 0, 0};
    for (const auto &l : d.lines) {
        int differ = 0;
        for (int k = 0; k < 3; ++k) {
            const float lo = k == 0 ? -1 : k == 1 ? 0 : -2, hi = k == 0 ? 1 : k == 1 ? 3 : 2;
            EXPECT_TRUE(l.a[k] == lo || l.a[k] == hi);
            EXPECT_TRUE(l.b[k] == lo || l.b[k] == hi);
            if (l.a[k] != l.b[k]) ++differ, ++along[k];
        }
        EXPECT_EQ(differ, 1);
    }
    EXPECT_EQ(along[0], 4);
    EXPECT_EQ(along[1], 4);
    EXPECT_EQ(along[2], 4);
}

}  // namespace
