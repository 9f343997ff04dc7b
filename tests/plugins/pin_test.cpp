// What the pin plugin promises: a movable particle is put back at its point
// every projection, or with a compliance pulled toward it by an XPBD spring;
// an immovable one is never touched.
#include "plugin_fixture.h"

#include <gtest/gtest.h>

namespace {

using tether_test::Items;
using tether_test::Particles;
using tether_test::Plugin;
using Vec3 = std::array<float, 3>;

const Plugin &plugin() {
    static const Plugin p(PIN_PLUGIN_PATH);
    return p;
}
const tether_constraint_kind &pin() { return *plugin().constraints.at(0); }

TEST(Pin, RegistersOneConstraintKindWithoutResidual) {
    EXPECT_EQ(plugin().abi_version, TETHER_ABI_VERSION);
    ASSERT_EQ(plugin().register_result, 0);
    ASSERT_EQ(plugin().kinds(), std::vector<std::string>{"constraint pin"});
    EXPECT_NE(pin().project, nullptr);
    EXPECT_EQ(pin().residual, nullptr);  // a pin's error is a distance, not a relative length
}

TEST(Pin, SchemaIsWellFormed) {
    const auto problems = tether_test::schema_problems(pin().params, pin().param_count, pin().item_size);
    EXPECT_TRUE(problems.empty()) << tether_test::joined(problems);
}

TEST(Pin, HoldsAParticleAtTheGivenPoint) {
    Particles p(2);
    p.place(0, {0, 0, 0});
    p.place(1, {5, 5, 5});
    Items items(pin());
    items.set("p", 1).set("at", Vec3{1, 2, 3});
    ASSERT_EQ(items.init(pin().init, p.view()), "");
    for (int pass = 0; pass < 3; ++pass) {
        tether_test::project(pin(), p, items);
        EXPECT_EQ(p.pos(1), (Vec3{1, 2, 3}));
        p.x[1] += 0.5f;  // something else pulls it away again
    }
    EXPECT_EQ(p.pos(0), (Vec3{0, 0, 0}));  // the other particle is not its business
}

TEST(Pin, DefaultPointIsWhereTheParticleIsWhenAdded) {
    Particles p(1);
    p.place(0, {0.25f, -1, 4});
    Items items(pin());
    items.set("p", 0);
    ASSERT_EQ(items.init(pin().init, p.view()), "");
    EXPECT_EQ(items.vec3("at"), (Vec3{0.25f, -1, 4}));
    p.y[0] = -3;
    tether_test::project(pin(), p, items);
    EXPECT_EQ(p.pos(0), (Vec3{0.25f, -1, 4}));
}

TEST(Pin, LeavesAnImmovableParticleWhereItIs) {
    Particles p(1);
    p.place(0, {1, 1, 1}, 0.0f);
    Items items(pin());
    items.set("p", 0).set("at", Vec3{0, 0, 0});
    ASSERT_EQ(items.init(pin().init, p.view()), "");
    tether_test::project(pin(), p, items);
    EXPECT_EQ(p.pos(0), (Vec3{1, 1, 1}));
}

TEST(Pin, InitRefusesAParticleOutOfRange) {
    Particles p(2);
    Items items(pin());
    items.set("p", 2);
    EXPECT_NE(items.init(pin().init, p.view()).find("out of range"), std::string::npos);
}

// A soft pin on particle 0 (inverse mass w) at the origin, the particle 1 m
// off along x, in a step of dt = 0.1 s.
struct SoftPin {
    SoftPin(float compliance, float w = 1) {
        p.place(0, {1, 0, 0}, w);
        items.set("p", 0).set("at", Vec3{0, 0, 0}).set("compliance", compliance);
        error = items.init(pin().init, p.view());
    }
    void project(uint32_t pass) {
        tether_step s{};
        s.dt = 0.1f;
        s.pass = pass;
        s.passes = 4;
        tether_test::project(pin(), p, items, s);
    }
    Particles p{1};
    Items items{pin()};
    std::string error;
};

// XPBD's first pass moves w/(w + α/dt²) of the way: α = 0.01 m/N, dt = 0.1 s,
// w = 1/2 kg⁻¹ gives 1/3.
TEST(SoftPin, FirstPassClosesTheFractionWOverWPlusAlphaTilde) {
    SoftPin s(0.01f, 0.5f);
    ASSERT_EQ(s.error, "");
    s.project(0);
    EXPECT_NEAR(s.p.x[0], 1.0f - 1.0f / 3, 1e-6f);
    EXPECT_EQ(s.p.y[0], 0.0f);
}

// The multiplier remembers the pull already applied in this step, so later
// passes add less and the step converges to x = at·w/(w+α̃)·… — the spring's
// implicit step — instead of to the target; pass 0 of the next step starts
// the multiplier again.
TEST(SoftPin, LaterPassesConvergeToTheSpringsStepAndPassZeroStartsAgain) {
    SoftPin s(0.01f);  // α̃ = 1, w = 1
    for (uint32_t pass = 0; pass < 4; ++pass) s.project(pass);
    // Converged: C + α̃λ = 0 with x = 1 + wλ ⇒ x = 1/(1 + w/α̃) = 0.5.
    EXPECT_NEAR(s.p.x[0], 0.5f, 1e-6f);
    s.p.x[0] = 1;
    s.project(0);
    EXPECT_NEAR(s.p.x[0], 0.5f, 1e-6f);  // a fresh step: the full first-pass fraction again
}

TEST(SoftPin, ZeroComplianceIsTheHardPinAndImmovableStays) {
    SoftPin hard(0.0f);
    hard.project(2);
    EXPECT_EQ(hard.p.pos(0), (Vec3{0, 0, 0}));
    SoftPin fixed(0.01f, 0.0f);
    fixed.project(0);
    EXPECT_EQ(fixed.p.pos(0), (Vec3{1, 0, 0}));
}

// draw(): the anchor as a dot (a line from a point to itself); a particle
// pulled off it hangs from it by a line.
TEST(Pin, DrawsItsAnchorAsADotAndALineToAParticlePulledOff) {
    Particles p(1);
    p.place(0, {1, 2, 3});
    Items items(pin());
    items.set("p", 0);
    ASSERT_EQ(items.init(pin().init, p.view()), "");
    tether_test::Drawing d = tether_test::draw(pin(), p, items);
    ASSERT_EQ(d.lines.size(), 1u);
    EXPECT_EQ(d.lines[0].a, (Vec3{1, 2, 3}));
    EXPECT_EQ(d.lines[0].b, (Vec3{1, 2, 3}));
    p.y[0] = 1.5f;
    d = tether_test::draw(pin(), p, items);
    ASSERT_EQ(d.lines.size(), 2u);
    EXPECT_EQ(d.lines[1].a, (Vec3{1, 1.5f, 3}));
    EXPECT_EQ(d.lines[1].b, (Vec3{1, 2, 3}));
}

}  // namespace
