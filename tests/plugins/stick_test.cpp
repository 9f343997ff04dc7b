// What the stick plugin promises: a mass-weighted projection toward the rest
// length, exact or with the square-root approximation, that never makes NaN
// and never moves an immovable particle; with shake, along the direction the
// stick had at the start of the step, which keeps angular momentum.
#include "plugin_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>

namespace {

using tether_test::distance;
using tether_test::Items;
using tether_test::Particles;
using tether_test::Plugin;
using Vec3 = std::array<float, 3>;

constexpr double kDerived = std::numeric_limits<double>::quiet_NaN();

const Plugin &plugin() {
    static const Plugin p(STICK_PLUGIN_PATH);
    return p;
}
const tether_constraint_kind &stick() { return *plugin().constraints.at(0); }

// Two particles joined by one stick, initialised as the host would.
struct OneStick {
    OneStick(Vec3 a, Vec3 b, bool approx, double rest = kDerived, float wa = 1, float wb = 1) {
        p.place(0, a, wa);
        p.place(1, b, wb);
        items.set("a", 0).set("b", 1).set("approx", approx);
        if (!std::isnan(rest)) items.set("rest", rest);
        error = items.init(stick().init, p.view());
    }
    void project() { tether_test::project(stick(), p, items); }
    float length() const { return distance(p, 0, 1); }

    Particles p{2};
    Items items{stick()};
    std::string error;
};

float dot(Vec3 u, Vec3 v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }
Vec3 sub(Vec3 u, Vec3 v) { return {u[0] - v[0], u[1] - v[1], u[2] - v[2]}; }
bool finite(Vec3 v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

// b = a + l·u along a unit direction u, with the rest length 1.
const Vec3 kA = {0.25f, -0.5f, 0.125f};
Vec3 along(float l) { return {kA[0] + l / 3, kA[1] + 2 * l / 3, kA[2] + 2 * l / 3}; }

TEST(Stick, RegistersOneConstraintKind) {
    EXPECT_EQ(plugin().abi_version, TETHER_ABI_VERSION);
    ASSERT_EQ(plugin().register_result, 0);
    ASSERT_EQ(plugin().kinds(), std::vector<std::string>{"constraint stick"});
    EXPECT_NE(stick().init, nullptr);
    EXPECT_NE(stick().project, nullptr);
    EXPECT_NE(stick().residual, nullptr);
}

TEST(Stick, SchemaIsWellFormed) {
    const auto problems = tether_test::schema_problems(stick().params, stick().param_count, stick().item_size);
    EXPECT_TRUE(problems.empty()) << tether_test::joined(problems);
    const auto *rest = tether_test::find_param(stick().params, stick().param_count, "rest");
    ASSERT_NE(rest, nullptr);
    EXPECT_EQ(rest->type, TETHER_NUMBER);
    EXPECT_TRUE(std::isnan(rest->default_value));
    EXPECT_EQ(rest->min, 0.0);
    const auto *approx = tether_test::find_param(stick().params, stick().param_count, "approx");
    ASSERT_NE(approx, nullptr);
    EXPECT_EQ(approx->type, TETHER_BOOL);
    EXPECT_EQ(approx->default_value, 0.0);
    for (const char *name : {"a", "b"}) {
        const auto *p = tether_test::find_param(stick().params, stick().param_count, name);
        ASSERT_NE(p, nullptr) << name;
        EXPECT_EQ(p->type, TETHER_PARTICLE) << name;
    }
}

// Over many arbitrary placements, so that r·r rounding away from |δ|² in
// some of them would show: the derived stick must not move on its first pass.
TEST(Stick, DerivedRestIsTheDistanceAtCreationAndHoldsExactly) {
    for (bool approx : {false, true}) {
        for (int k = 0; k < 64; ++k) {
            SCOPED_TRACE(testing::Message() << (approx ? "approx" : "exact") << " k=" << k);
            const Vec3 a = {std::sin(k * 1.1f), std::cos(k * 0.7f), 0.3f * k};
            const Vec3 b = {a[0] + std::cos(k * 2.3f), a[1] - 0.01f * k, a[2] + std::sin(k * 0.9f)};
            OneStick s(a, b, approx);
            ASSERT_EQ(s.error, "");
            EXPECT_FLOAT_EQ(float(s.items.number("rest")), s.length());
            s.project();
            EXPECT_EQ(s.p.pos(0), a);  // bitwise: s is exactly 0 at the initial positions
            EXPECT_EQ(s.p.pos(1), b);
        }
    }
}

TEST(Stick, ApproximationIsAnExactNoOpAtRestLength) {
    OneStick s({0, 0, 0}, {3, 4, 0}, true, 5.0);  // |δ|² = r² = 25 exactly in float
    ASSERT_EQ(s.error, "");
    s.project();
    EXPECT_EQ(s.p.pos(0), (Vec3{0, 0, 0}));
    EXPECT_EQ(s.p.pos(1), (Vec3{3, 4, 0}));
}

// At length l = r(1 + ε) the exact step lands on r, and the approximation on
// r(1 − ε²/(2 + 2ε + ε²)): it agrees to second order, always a little short.
TEST(Stick, ExactAndApproximateAgreeToSecondOrderNearRestLength) {
    for (float eps : {0.01f, -0.01f, 0.03f, -0.03f}) {
        SCOPED_TRACE(eps);
        OneStick exact(kA, along(1 + eps), false, 1.0);
        OneStick approx(kA, along(1 + eps), true, 1.0);
        exact.project();
        approx.project();
        EXPECT_NEAR(exact.length(), 1.0f, 1e-6f);
        EXPECT_NEAR(approx.length(), exact.length(), eps * eps);
        EXPECT_NEAR(approx.length(), 1 - eps * eps / (2 + 2 * eps + eps * eps), 1e-6f);
    }
}

TEST(Stick, OverstretchedShortensAndCompressedLengthens) {
    for (bool approx : {false, true}) {
        for (float l : {1.2f, 3.0f, 0.8f, 0.3f}) {
            SCOPED_TRACE(testing::Message() << (approx ? "approx" : "exact") << " l=" << l);
            OneStick s(kA, along(l), approx, 1.0);
            const Vec3 delta = sub(s.p.pos(1), s.p.pos(0));
            s.project();
            if (l > 1) {
                EXPECT_LT(s.length(), l);
                EXPECT_GT(dot(sub(s.p.pos(0), kA), delta), 0);  // a moved toward b
            } else {
                EXPECT_GT(s.length(), l);
                EXPECT_LT(dot(sub(s.p.pos(0), kA), delta), 0);  // a moved away from b
            }
            EXPECT_LT(std::fabs(s.length() - 1), std::fabs(l - 1));
            if (!approx) {
                EXPECT_NEAR(s.length(), 1.0f, 1e-6f);
            }
        }
    }
}

TEST(Stick, ImmovableParticleStaysExactlyStill) {
    for (bool approx : {false, true}) {
        SCOPED_TRACE(approx ? "approx" : "exact");
        OneStick a_fixed(kA, along(1.5f), approx, 1.0, 0.0f, 1.0f);
        OneStick b_fixed(kA, along(1.5f), approx, 1.0, 1.0f, 0.0f);
        a_fixed.project();
        b_fixed.project();
        EXPECT_EQ(a_fixed.p.pos(0), kA);
        EXPECT_EQ(b_fixed.p.pos(1), along(1.5f));
        EXPECT_LT(a_fixed.length(), 1.5f);  // the movable end took the whole correction
        EXPECT_LT(b_fixed.length(), 1.5f);
        if (!approx) {
            EXPECT_NEAR(a_fixed.length(), 1.0f, 1e-6f);
        }
    }
}

TEST(Stick, BothImmovableNeverMove) {
    OneStick s(kA, along(2), false, 1.0, 0.0f, 0.0f);
    ASSERT_EQ(s.error, "");
    s.project();
    EXPECT_EQ(s.p.pos(0), kA);
    EXPECT_EQ(s.p.pos(1), along(2));
}

TEST(Stick, OneToThreeMassRatioMovesParticlesInTheInverseRatio) {
    for (bool approx : {false, true}) {
        SCOPED_TRACE(approx ? "approx" : "exact");
        OneStick s(kA, along(1.2f), approx, 1.0, 1.0f, 1.0f / 3);  // m_a = 1, m_b = 3
        s.project();
        const float moved_a = std::sqrt(dot(sub(s.p.pos(0), kA), sub(s.p.pos(0), kA)));
        const float moved_b = std::sqrt(dot(sub(s.p.pos(1), along(1.2f)), sub(s.p.pos(1), along(1.2f))));
        ASSERT_GT(moved_b, 0);
        EXPECT_NEAR(moved_a / moved_b, 3.0f, 1e-4f);
    }
}

// A tetrahedron of unequal masses, every stick off its rest length: each
// projection moves the two ends by opposite momenta, so Σ m·x is unchanged.
TEST(Stick, ProjectionConservesLinearMomentum) {
    const Vec3 at[4] = {{0, 0, 0}, {1.3f, 0.1f, 0}, {0.2f, 0.9f, -0.1f}, {0.4f, 0.3f, 1.7f}};
    const float w[4] = {1.0f, 0.5f, 2.0f, 0.25f};
    const uint32_t ends[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (bool approx : {false, true}) {
        SCOPED_TRACE(approx ? "approx" : "exact");
        Particles p(4);
        for (uint32_t i = 0; i < 4; ++i) p.place(i, at[i], w[i]);
        Items items(stick(), 6);
        for (uint32_t k = 0; k < 6; ++k)
            items.set("a", ends[k][0], k).set("b", ends[k][1], k).set("rest", 1.0, k).set("approx", approx, k);
        ASSERT_EQ(items.init(stick().init, p.view()), "");
        auto momentum = [&](const std::vector<float> &x) {
            double sum = 0;
            for (uint32_t i = 0; i < 4; ++i) sum += x[i] / w[i];
            return sum;
        };
        const double before[3] = {momentum(p.x), momentum(p.y), momentum(p.z)};
        tether_test::project(stick(), p, items);
        EXPECT_NE(p.pos(0), at[0]);  // the projection did move things
        EXPECT_NEAR(momentum(p.x), before[0], 1e-5);
        EXPECT_NEAR(momentum(p.y), before[1], 1e-5);
        EXPECT_NEAR(momentum(p.z), before[2], 1e-5);
    }
}

// Coincident ends give no direction: a stick at rest length 0 leaves them,
// one of r > 0 pushes them r apart along where they came from (x*), or along
// +x when they met there too — never NaN, never left violated.
TEST(Stick, CoincidentParticlesStayAtRestLengthZero) {
    const Vec3 c = {0.5f, 0.5f, 0.5f};
    for (bool approx : {false, true}) {
        for (double rest : {kDerived, 0.0}) {
            SCOPED_TRACE(testing::Message() << (approx ? "approx" : "exact") << " rest=" << rest);
            OneStick s(c, c, approx, rest);
            ASSERT_EQ(s.error, "");
            s.project();
            EXPECT_EQ(s.p.pos(0), c);
            EXPECT_EQ(s.p.pos(1), c);
        }
    }
}

TEST(Stick, CoincidentParticlesSeparateAlongTheirStartOfStepDirection) {
    const Vec3 c = {0.5f, 0.5f, 0.5f};
    for (bool approx : {false, true}) {
        SCOPED_TRACE(approx ? "approx" : "exact");
        OneStick s(c, c, approx, 2.0, 1.0f, 1.0f / 3);  // m_a = 1, m_b = 3
        s.p.py[1] = c[1] + 1;                            // b came from above a
        s.project();
        EXPECT_NEAR(s.length(), 2.0f, 1e-6f);
        EXPECT_NEAR(s.p.pos(0)[1], c[1] - 1.5f, 1e-6f);  // a takes 3/4 of the move, down
        EXPECT_NEAR(s.p.pos(1)[1], c[1] + 0.5f, 1e-6f);
        EXPECT_EQ(s.p.pos(0)[0], c[0]);
    }
}

TEST(Stick, CoincidentEverywhereSeparatesAlongX) {
    const Vec3 c = {0.5f, 0.5f, 0.5f};
    OneStick s(c, c, false, 1.0);
    s.project();
    EXPECT_EQ(s.p.pos(0), (Vec3{0.0f, 0.5f, 0.5f}));
    EXPECT_EQ(s.p.pos(1), (Vec3{1.0f, 0.5f, 0.5f}));
}

// The SIMD path hands a group of eight with a coincident stick to the scalar
// one, so independent calls separate them too.
TEST(Stick, CoincidentParticlesSeparateInIndependentCalls) {
    Particles p(16);
    Items items(stick(), 8);
    for (uint32_t k = 0; k < 8; ++k) {
        const Vec3 at = {float(k), 0, 0};
        p.place(2 * k, at);
        p.place(2 * k + 1, k == 5 ? at : Vec3{float(k), 0.5f, 0});
        items.set("a", 2 * k, k).set("b", 2 * k + 1, k).set("rest", 0.5, k);
    }
    ASSERT_EQ(items.init(stick().init, p.view()), "");
    tether_particles view = p.view();
    tether_step step{};
    step.independent = 1;
    stick().project(&view, items.data(), items.count(), &step);
    for (uint32_t k = 0; k < 8; ++k) EXPECT_NEAR(distance(p, 2 * k, 2 * k + 1), 0.5f, 1e-6f) << k;
}

// With the lighter end first, 1 − (its weight) would round the heavy end's
// small weight (by 5% at 1:10⁶): init puts the heavier end first, so momentum
// holds either way round. The heavy particle sits at the origin, where float
// resolves its tiny move (near 1.5 m it would be 4 ulps: see the stress suite).
TEST(Stick, ExtremeMassRatioConservesMomentumEitherWayRound) {
    for (bool heavy_first : {true, false}) {
        SCOPED_TRACE(heavy_first ? "heavy first" : "light first");
        const float w_heavy = 1e-6f;
        const Vec3 heavy_at = {0, 0, 0}, light_at = {0, 1.5f, 0};
        OneStick s(heavy_first ? heavy_at : light_at, heavy_first ? light_at : heavy_at, false, 1.0,
                   heavy_first ? w_heavy : 1.0f, heavy_first ? 1.0f : w_heavy);
        ASSERT_EQ(s.error, "");
        const uint32_t heavy = heavy_first ? 0 : 1, light = 1 - heavy;
        s.project();
        const double moved_heavy = s.p.y[heavy] - heavy_at[1], moved_light = light_at[1] - s.p.y[light];
        EXPECT_NEAR(moved_heavy / w_heavy, moved_light, 1e-6 * moved_light);  // equal and opposite momenta
        EXPECT_NEAR(s.length(), 1.0f, 1e-6f);
    }
}

// r = 0 makes the approximation's 0/0 only when the particles already meet;
// apart, both modes pull them to their mass-weighted centre in one step.
TEST(Stick, ZeroRestLengthMeetsAtTheMassWeightedCentre) {
    const Vec3 b = {1, 2, 3};
    for (bool approx : {false, true}) {
        SCOPED_TRACE(approx ? "approx" : "exact");
        OneStick s(kA, b, approx, 0.0, 1.0f, 1.0f / 3);  // m_a = 1, m_b = 3
        s.project();
        ASSERT_TRUE(finite(s.p.pos(0)) && finite(s.p.pos(1)));
        for (int k = 0; k < 3; ++k) {
            const float centre = (kA[k] + 3 * b[k]) / 4;
            EXPECT_NEAR(s.p.pos(0)[k], centre, 1e-6f);
            EXPECT_NEAR(s.p.pos(1)[k], centre, 1e-6f);
        }
    }
}

TEST(Stick, ResidualIsRelativeLengthErrorAccumulated) {
    Particles p(4);
    p.place(0, {0, 0, 0});
    p.place(1, {1.1f, 0, 0});
    p.place(2, {0, 0, 0});
    p.place(3, {0, 2, 0});
    Items items(stick(), 2);
    items.set("a", 0, 0).set("b", 1, 0).set("rest", 1.0, 0);
    items.set("a", 2, 1).set("b", 3, 1).set("rest", 0.0, 1);  // r = 0: the length itself
    ASSERT_EQ(items.init(stick().init, p.view()), "");
    double sum_sq = 1.0, max = 0.5;  // accumulated onto what is there
    const tether_particles view = p.view();
    stick().residual(&view, items.data(), items.count(), &sum_sq, &max);
    EXPECT_NEAR(sum_sq, 1.0 + 0.1 * 0.1 + 2.0 * 2.0, 1e-6);
    EXPECT_NEAR(max, 2.0, 1e-6);
}

// Far apart (1e30 m, where float's |δ|² overflows), the residual is still
// measured: it is computed in double (found by scene_fuzz).
TEST(Stick, ResidualStaysFiniteFarBeyondFloatsSquaredRange) {
    Particles p(2);
    p.place(0, {-1e30f, 0, 0});
    p.place(1, {0, 0, 0});
    Items items(stick(), 1);
    items.set("a", 0, 0).set("b", 1, 0).set("rest", 0.0, 0);
    ASSERT_EQ(items.init(stick().init, p.view()), "");
    double sum_sq = 0, max = 0;
    const tether_particles view = p.view();
    stick().residual(&view, items.data(), items.count(), &sum_sq, &max);
    EXPECT_NEAR(max, 1e30, 1e23);
    EXPECT_TRUE(std::isfinite(sum_sq));
}

TEST(Stick, InitRefusesBadItemsWithAMessage) {
    Particles p(2);
    auto refused = [&](uint32_t a, uint32_t b, double rest, bool approx) {
        Items items(stick());
        items.set("a", a).set("b", b).set("approx", approx);
        if (!std::isnan(rest)) items.set("rest", rest);
        return items.init(stick().init, p.view());
    };
    EXPECT_NE(refused(0, 2, kDerived, false).find("out of range"), std::string::npos);
    EXPECT_NE(refused(1, 1, kDerived, false).find("same particle"), std::string::npos);
    EXPECT_NE(refused(0, 1, 1e20, true).find("too large"), std::string::npos);
    EXPECT_EQ(refused(0, 1, 1e19, true), "");
}

// ---- shake: along the start-of-step direction ----------------------------

// A stick of rest length 1 that lay along x at the start of the step (x*)
// and has since turned and stretched (x), with masses 1 and 1/w_b.
struct TurnedStick {
    explicit TurnedStick(bool shake = true, float wb = 1) {
        p.place(0, {0, 0, 0});
        p.place(1, {1, 0, 0}, wb);
        items.set("a", 0).set("b", 1).set("shake", shake);
        error = items.init(stick().init, p.view());
        p.x[0] = -0.02f, p.y[0] = -0.05f, p.z[0] = 0.01f;  // the integrator's prediction
        p.x[1] = 1.03f, p.y[1] = 0.12f, p.z[1] = -0.02f;
    }
    void project() { tether_test::project(stick(), p, items); }
    // Σ m x* × x: the discrete angular momentum (times dt) that Verlet keeps.
    std::array<double, 3> momentum() const {
        std::array<double, 3> l{};
        for (uint32_t i = 0; i < 2; ++i) {
            const double m = 1.0 / p.inv_mass[i];
            l[0] += m * (double(p.py[i]) * p.z[i] - double(p.pz[i]) * p.y[i]);
            l[1] += m * (double(p.pz[i]) * p.x[i] - double(p.px[i]) * p.z[i]);
            l[2] += m * (double(p.px[i]) * p.y[i] - double(p.py[i]) * p.x[i]);
        }
        return l;
    }

    Particles p{2};
    Items items{stick()};
    std::string error;
};

TEST(StickShake, ReachesTheRestLengthMovingOnlyAlongTheStartDirection) {
    TurnedStick s;
    ASSERT_EQ(s.error, "");
    const Vec3 a = s.p.pos(0), b = s.p.pos(1);
    s.project();
    EXPECT_NEAR(distance(s.p, 0, 1), 1.0f, 1e-6f);
    // The start direction is x, so y and z are not touched at all.
    EXPECT_EQ(s.p.y[0], a[1]);
    EXPECT_EQ(s.p.z[0], a[2]);
    EXPECT_EQ(s.p.y[1], b[1]);
    EXPECT_EQ(s.p.z[1], b[2]);
    EXPECT_EQ(tether_test::counters(stick(), s.items), std::vector<uint64_t>{0});
}

TEST(StickShake, KeepsTheDiscreteAngularMomentumWhereTheSeedsStepDoesNot) {
    TurnedStick shake(true, 1.0f / 3);  // m_b = 3
    const auto before = shake.momentum();
    shake.project();
    const auto after = shake.momentum();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(after[k], before[k], 1e-7) << "axis " << k;

    TurnedStick seed(false, 1.0f / 3);
    seed.project();
    const auto changed = seed.momentum();
    EXPECT_GT(std::fabs(changed[2] - before[2]), 1e-3);  // the seed's step turns the stick back
}

TEST(StickShake, DerivedStickAtRestIsAnExactNoOp) {
    Particles p(2);
    p.place(0, {0.3f, -0.2f, 0.9f});
    p.place(1, {1.1f, 0.4f, -0.3f});
    Items items(stick());
    items.set("a", 0).set("b", 1).set("shake", true);
    ASSERT_EQ(items.init(stick().init, p.view()), "");
    tether_test::project(stick(), p, items);
    EXPECT_EQ(p.pos(0), (Vec3{0.3f, -0.2f, 0.9f}));
    EXPECT_EQ(p.pos(1), (Vec3{1.1f, 0.4f, -0.3f}));
}

// Turned by more than 90° in one step: no move along x reaches the rest
// length, so the seed's step is taken (and still lands on it) and counted.
TEST(StickShake, FallsBackToTheSeedsStepWhenTheStartDirectionCannotReachAndCountsIt) {
    TurnedStick s;
    s.p.x[1] = -0.5f, s.p.y[1] = 1.5f, s.p.z[1] = 0;
    s.project();
    EXPECT_NEAR(distance(s.p, 0, 1), 1.0f, 1e-6f);
    EXPECT_EQ(tether_test::counters(stick(), s.items), std::vector<uint64_t>{1});
    EXPECT_EQ(std::string(stick().counter_names[0]), "shake_fallbacks");
}

// The counter's word holds other state in sticks that are not SHAKE (r² or
// the compliant multiplier): only SHAKE sticks count.
TEST(StickShake, OnlyShakeSticksCountFallbacks) {
    Particles p(4);
    for (uint32_t i = 0; i < 4; ++i) p.place(i, {float(i), 0.5f * float(i), 0});
    Items items(stick(), 3);
    items.set("a", 0, 0).set("b", 1, 0);  // rigid, exact
    items.set("a", 1, 1).set("b", 2, 1).set("approx", true, 1);
    items.set("a", 2, 2).set("b", 3, 2).set("compliance", 1e-3, 2);
    ASSERT_EQ(items.init(stick().init, p.view()), "");
    tether_test::project(stick(), p, items);
    EXPECT_EQ(tether_test::counters(stick(), items), std::vector<uint64_t>{0});
}

// draw(): one line per stick between its ends, white at rest, redder the
// more it is stretched and bluer the more it is compressed, saturating at 20%.
TEST(Stick, DrawsEachStickColouredByItsStrain) {
    std::vector<std::array<int, 3>> colours;
    for (float l : {1.0f, 1.1f, 1.2f, 1.5f, 0.9f, 0.8f}) {
        OneStick s(kA, along(l), false, 1.0);
        ASSERT_EQ(s.error, "");
        const tether_test::Drawing d = tether_test::draw(stick(), s.p, s.items);
        ASSERT_EQ(d.lines.size(), 1u);
        EXPECT_EQ(d.lines[0].a, kA);
        EXPECT_EQ(d.lines[0].b, along(l));
        EXPECT_EQ(d.lines[0].rgba >> 24, 255u);
        colours.push_back(tether_test::rgb(d.lines[0].rgba));
    }
    EXPECT_EQ(colours[0], (std::array<int, 3>{225, 225, 225}));
    EXPECT_GT(colours[1][0], colours[1][2]);  // stretched: red over blue
    EXPECT_EQ(colours[2], (std::array<int, 3>{235, 50, 40}));
    EXPECT_EQ(colours[3], colours[2]);  // saturated
    EXPECT_LT(colours[4][0], colours[4][2]);  // compressed: blue over red
    EXPECT_EQ(colours[5], (std::array<int, 3>{50, 110, 235}));
}

}  // namespace

// Over-relaxation (tether_step::over_relaxation = ω − 1) on a chain of 40
// sticks hanging from one held end, each stretched by 2%: Gauss–Seidel
// passes in build order, the residual after each count of passes.
struct StretchedChain {
    static constexpr uint32_t kLinks = 40;
    explicit StretchedChain(bool approx) {
        for (uint32_t k = 0; k <= kLinks; ++k) p.place(k, {0, -1.02f * float(k) / kLinks, 0}, k == 0 ? 0.0f : 1.0f);
        for (uint32_t k = 0; k < kLinks; ++k)
            items.set("a", k, k).set("b", k + 1, k).set("rest", 1.0 / kLinks, k).set("approx", approx, k);
        error = items.init(stick().init, p.view());
    }
    double rms_after(uint32_t passes, float omega) {
        tether_step step{};
        step.over_relaxation = omega - 1;
        for (uint32_t k = 0; k < passes; ++k) tether_test::project(stick(), p, items, step);
        double sum = 0, max = 0;
        const tether_particles view = p.view();
        stick().residual(&view, items.data(), items.count(), &sum, &max);
        return std::sqrt(sum / kLinks);
    }
    Particles p{kLinks + 1};
    Items items{stick(), kLinks};
    std::string error;
};

TEST(StickRelaxation, OmegaOneIsBitIdenticalToThePlainProjection) {
    for (bool approx : {false, true}) {
        StretchedChain plain(approx), relaxed(approx);
        ASSERT_EQ(plain.error, "");
        tether_step step{};
        step.over_relaxation = 0;  // ω = 1, set explicitly
        for (int k = 0; k < 5; ++k) {
            tether_test::project(stick(), plain.p, plain.items);
            tether_test::project(stick(), relaxed.p, relaxed.items, step);
        }
        for (uint32_t i = 0; i <= StretchedChain::kLinks; ++i) EXPECT_EQ(plain.p.pos(i), relaxed.p.pos(i)) << i;
    }
}

// The exact projection: over-relaxed, the approximate one overshoots into
// compression, where its factor is poor, and converges slower (README).
TEST(StickRelaxation, OverRelaxedPassesConvergeAChainFaster) {
    for (uint32_t passes : {80u, 160u}) {
        StretchedChain plain(false), sor(false);
        const double e1 = plain.rms_after(passes, 1.0f), e18 = sor.rms_after(passes, 1.8f);
        std::printf("      exact chain of %u, %u passes: rms stretch %.3g at omega 1, %.3g at omega 1.8\n",
                    StretchedChain::kLinks, passes, e1, e18);
        EXPECT_LT(e18, 0.75 * e1);
    }
}

// Thirty-two independent sticks in each arrangement the SIMD kernels load
// differently (runs of consecutive ends, consecutive pairs, runs broken in
// the middle of a sixteen, scattered ends), exact and approximate mixed, plain
// and over-relaxed: one independent call and the sticks one by one give the
// same bits.
TEST(StickRelaxation, EveryLayoutOfIndependentSticksAgreesWithScalarBitForBit) {
    constexpr uint32_t kSticks = 32, kParticles = 96;
    auto runs = [](uint32_t k) { return std::pair<uint32_t, uint32_t>{k, 40 + k}; };
    auto pairs = [](uint32_t k) { return std::pair<uint32_t, uint32_t>{2 * k, 2 * k + 1}; };
    auto broken = [](uint32_t k) { return std::pair<uint32_t, uint32_t>{k + (k >= 5 ? 3 : 0), 50 + k}; };
    auto scattered = [](uint32_t k) { return std::pair<uint32_t, uint32_t>{(k * 7) % kSticks, 95 - k}; };
    const std::function<std::pair<uint32_t, uint32_t>(uint32_t)> layouts[] = {runs, pairs, broken, scattered};
    const char *names[] = {"runs", "pairs", "broken runs", "scattered"};
    for (int layout = 0; layout < 4; ++layout)
        for (float over : {0.0f, 0.7f}) {
            SCOPED_TRACE(std::string(names[layout]) + (over > 0 ? ", over-relaxed" : ""));
            Particles a(kParticles), b(kParticles);
            Items ia(stick(), kSticks), ib(stick(), kSticks);
            for (uint32_t q = 0; q < kParticles; ++q)
                for (Particles *p : {&a, &b}) p->place(q, {float(q % 7) * 0.3f, float(q % 5) * 0.2f, float(q) * 0.01f});
            for (uint32_t k = 0; k < kSticks; ++k) {
                const auto [pa, pb] = layouts[layout](k);
                for (Items *i : {&ia, &ib})
                    i->set("a", pa, k).set("b", pb, k).set("rest", 0.5 + 0.01 * k, k).set("approx", k % 3 != 0, k);
            }
            ASSERT_EQ(ia.init(stick().init, a.view()), "");
            ASSERT_EQ(ib.init(stick().init, b.view()), "");
            tether_step together{}, alone{};
            together.independent = 1;
            together.over_relaxation = alone.over_relaxation = over;
            tether_particles va = a.view(), vb = b.view();
            stick().project(&va, ia.data(), kSticks, &together);
            for (uint32_t k = 0; k < kSticks; ++k)
                stick().project(&vb, static_cast<unsigned char *>(ib.data()) + k * stick().item_size, 1, &alone);
            for (uint32_t q = 0; q < kParticles; ++q) EXPECT_EQ(a.pos(q), b.pos(q)) << q;
        }
}

// Eight independent sticks (the AVX2 path when built with it) and the same
// sticks projected one by one give the same bits, over-relaxed too.
TEST(StickRelaxation, SimdAndScalarAgreeBitForBitOverRelaxed) {
    Particles a(16), b(16);
    Items ia(stick(), 8), ib(stick(), 8);
    for (uint32_t k = 0; k < 8; ++k) {
        for (Particles *p : {&a, &b}) {
            p->place(2 * k, {float(k), 0, 0});
            p->place(2 * k + 1, {float(k) + 0.1f * float(k), 0.7f, 0.2f});
        }
        for (Items *i : {&ia, &ib}) i->set("a", 2 * k, k).set("b", 2 * k + 1, k).set("rest", 0.5, k).set("approx", k % 2 == 0, k);
    }
    ASSERT_EQ(ia.init(stick().init, a.view()), "");
    ASSERT_EQ(ib.init(stick().init, b.view()), "");
    tether_step together{}, alone{};
    together.independent = 1;
    together.over_relaxation = alone.over_relaxation = 0.7f;
    tether_particles va = a.view(), vb = b.view();
    stick().project(&va, ia.data(), 8, &together);
    for (uint32_t k = 0; k < 8; ++k) stick().project(&vb, static_cast<unsigned char *>(ib.data()) + k * stick().item_size, 1, &alone);
    for (uint32_t i = 0; i < 16; ++i) EXPECT_EQ(a.pos(i), b.pos(i)) << i;
}
