// What the plane collider promises: every movable particle ends with
// n·x ≥ offset, projected along the unit normal; particles on the allowed
// side and immovable particles are left exactly as they are.
#include "plugin_fixture.h"

#include <gtest/gtest.h>

#include <algorithm>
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

float height(const tether_test::Drawing::Line &l, Vec3 n, bool end) {
    const Vec3 &x = end ? l.b : l.a;
    return n[0] * x[0] + n[1] * x[1] + n[2] * x[2];
}

// draw(): a square of the plane under the particles, as two triangles and a
// grid of 9 + 9 lines, every point on the plane; the square's side is a power
// of two at least 2.5 times the particles' spread.
TEST(Plane, DrawsASquareOfItselfUnderTheParticles) {
    Particles p(2);
    p.place(0, {10, 5, 0});
    p.place(1, {12, 5, 0});  // spread 1 m around (11, 5, 0): side 4 m
    Items items(plane());
    items.set("normal", Vec3{0, 2, 0}).set("offset", -1);
    ASSERT_EQ(items.init(plane().init, p.view()), "");
    const tether_test::Drawing d = tether_test::draw(plane(), p, items);
    ASSERT_EQ(d.triangles.size(), 2u);
    ASSERT_EQ(d.lines.size(), 18u);
    float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
    for (const auto &l : d.lines) {
        EXPECT_FLOAT_EQ(height(l, {0, 1, 0}, false), -1);
        EXPECT_FLOAT_EQ(height(l, {0, 1, 0}, true), -1);
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min({lo[k], l.a[k], l.b[k]});
            hi[k] = std::max({hi[k], l.a[k], l.b[k]});
        }
    }
    EXPECT_FLOAT_EQ(hi[0] - lo[0], 4);
    EXPECT_FLOAT_EQ(hi[2] - lo[2], 4);
    EXPECT_FLOAT_EQ((hi[0] + lo[0]) / 2, 11);  // snapped to the 0.5 m grid
    EXPECT_FLOAT_EQ((hi[2] + lo[2]) / 2, 0);
}

TEST(Plane, SquareStaysPutWhileTheParticlesMoveWithinAGridCell) {
    Particles p(2);
    p.place(0, {0, 1, 0});
    p.place(1, {1, 1, 0});
    Items items(plane());
    ASSERT_EQ(items.init(plane().init, p.view()), "");
    const tether_test::Drawing before = tether_test::draw(plane(), p, items);
    p.x[0] += 0.05f, p.x[1] += 0.05f, p.z[0] -= 0.1f;
    const tether_test::Drawing after = tether_test::draw(plane(), p, items);
    ASSERT_EQ(before.lines.size(), after.lines.size());
    for (size_t i = 0; i < before.lines.size(); ++i) {
        EXPECT_EQ(before.lines[i].a, after.lines[i].a);
        EXPECT_EQ(before.lines[i].b, after.lines[i].b);
    }
}

}  // namespace
