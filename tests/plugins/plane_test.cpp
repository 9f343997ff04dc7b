// What the plane collider promises: every movable particle ends with
// n·x ≥ offset, projected along the unit normal; particles on the allowed
// side and immovable particles are left exactly as they are.
#include "plugin_fixture.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using tether_test::Items;
using tether_test::Particles;
using tether_test::Plugin;
using Vec3 = std::array<float, 3>;

const Plugin &plugin() {
    static const Plugin p(PLANE_PLUGIN_PATH);
    return p;
}
const tether_collider_kind &plane() { return *plugin().colliders.at(0); }

TEST(Plane, RegistersOneColliderKindThatProjects) {
    EXPECT_EQ(plugin().abi_version, TETHER_ABI_VERSION);
    ASSERT_EQ(plugin().register_result, 0);
    ASSERT_EQ(plugin().kinds(), std::vector<std::string>{"collider plane"});
    EXPECT_NE(plane().project, nullptr);
    EXPECT_EQ(plane().detect, nullptr);
}

TEST(Plane, SchemaIsWellFormed) {
    const auto problems = tether_test::schema_problems(plane().params, plane().param_count, plane().item_size);
    EXPECT_TRUE(problems.empty()) << tether_test::joined(problems);
}

TEST(Plane, DefaultIsTheGroundThroughTheOrigin) {
    Items items(plane());
    ASSERT_EQ(items.init(plane().init, Particles(0).view()), "");
    EXPECT_EQ(items.vec3("normal"), (Vec3{0, 1, 0}));
    EXPECT_EQ(items.number("offset"), 0.0);
}

TEST(Plane, PushesParticlesBelowOntoThePlaneAndLeavesTheRest) {
    Particles p(4);
    p.place(0, {1, -0.5f, 2});  // below the ground
    p.place(1, {1, 0.5f, 2});   // above
    p.place(2, {3, 0, 3});      // on it
    p.place(3, {1, -2, 1}, 0.0f);
    Items items(plane());
    ASSERT_EQ(items.init(plane().init, p.view()), "");
    tether_test::project(plane(), p, items);
    EXPECT_EQ(p.pos(0), (Vec3{1, 0, 2}));
    EXPECT_EQ(p.pos(1), (Vec3{1, 0.5f, 2}));
    EXPECT_EQ(p.pos(2), (Vec3{3, 0, 3}));
    EXPECT_EQ(p.pos(3), (Vec3{1, -2, 1}));
}

// A particle that starts below (x* below too) comes out with x*, so the push
// is no velocity; one that crossed this step (x* above) keeps its x*.
TEST(Plane, AParticleStartedBelowComesOutWithoutGainingVelocity) {
    Particles p(2);
    p.place(0, {1, -40, 2});  // started 40 m below, at rest
    p.place(1, {1, -0.5f, 2});
    p.py[1] = 0.25f;  // came from above
    Items items(plane());
    ASSERT_EQ(items.init(plane().init, p.view()), "");
    tether_test::project(plane(), p, items);
    EXPECT_EQ(p.pos(0), (Vec3{1, 0, 2}));
    EXPECT_EQ(p.py[0], 0.0f);
    EXPECT_EQ(p.pos(1), (Vec3{1, 0, 2}));
    EXPECT_EQ(p.py[1], 0.25f);
}

// The normal is a direction: (1, 1, 0) means the unit diagonal, and the
// offset stays a distance from the origin along it.
TEST(Plane, NormalisesTheNormalAndProjectsAlongIt) {
    Particles p(1);
    p.place(0, {0, 0, 5});
    Items items(plane());
    items.set("normal", Vec3{1, 1, 0}).set("offset", 1.0);
    ASSERT_EQ(items.init(plane().init, p.view()), "");
    const float h = std::sqrt(0.5f);
    EXPECT_NEAR(items.vec3("normal")[0], h, 1e-7f);
    EXPECT_NEAR(items.vec3("normal")[1], h, 1e-7f);
    tether_test::project(plane(), p, items);
    EXPECT_NEAR(p.x[0], h, 1e-6f);  // the nearest point of the plane
    EXPECT_NEAR(p.y[0], h, 1e-6f);
    EXPECT_EQ(p.z[0], 5.0f);         // untouched along the plane
}

TEST(Plane, EveryParticleOfALargeCloudEndsOnTheAllowedSide) {
    const uint32_t n = 1000;
    Particles p(n);
    for (uint32_t i = 0; i < n; ++i) p.place(i, {float(i % 7) - 3, float(i % 11) - 5, float(i % 13) - 6});
    Items items(plane());
    items.set("normal", Vec3{0.2f, 1, -0.3f}).set("offset", -0.5);
    ASSERT_EQ(items.init(plane().init, p.view()), "");
    const Vec3 n_hat = items.vec3("normal");
    tether_test::project(plane(), p, items);
    for (uint32_t i = 0; i < n; ++i)
        ASSERT_GE(n_hat[0] * p.x[i] + n_hat[1] * p.y[i] + n_hat[2] * p.z[i], -0.5f - 1e-5f) << i;
}

TEST(Plane, InitRefusesAZeroNormal) {
    Items items(plane());
    items.set("normal", Vec3{0, 0, 0});
    const std::string err = items.init(plane().init, Particles(0).view());
    EXPECT_NE(err.find("zero length"), std::string::npos) << err;
}

}  // namespace
