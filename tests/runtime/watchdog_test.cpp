// The watchdog stops a world whose state has really diverged — not finite,
// out of float's range, or with runaway kinetic energy — and names the worst
// particle; a float overflow of its own fast sums on a legitimate state is
// confirmed in double and is no divergence.
#include "core/watchdog.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using tether::Divergence;
using tether::Particles;
using tether::Watchdog;

constexpr double kDt = 1.0 / 60;
constexpr float kGravity[3] = {0, -9.81f, 0};

// n particles of mass m along x, each moving at v m/s along y.
Particles moving(uint32_t n, float m, double v, float spacing = 1) {
    Particles p;
    for (uint32_t i = 0; i < n; ++i) {
        p.add(spacing * float(i), 0, 0, 1 / m);
        p.py[i] = float(-v * kDt);
    }
    return p;
}

Watchdog armed(const Particles &p) {
    Watchdog w;
    Divergence d;
    EXPECT_TRUE(w.arm(p, kGravity, kDt, 0, &d)) << d.reason;
    return w;
}

TEST(Watchdog, AStateAsEnergeticAsItsStartIsNotDiverged) {
    const Particles p = moving(10, 2, 3);
    Divergence d;
    EXPECT_TRUE(armed(p).check(p, kDt, 1, &d));
}

// 10 bodies of 1e30 kg at 6e6 m/s: m·dx² = 1e40 overflows the float sum,
// but the kinetic energy is what the scene started with.
TEST(Watchdog, FloatOverflowOfTheKineticSumIsConfirmedInDouble) {
    const Particles p = moving(10, 1e30f, 6e6);
    const Watchdog w = armed(p);
    Divergence d;
    EXPECT_TRUE(w.check(p, kDt, 1, &d)) << d.reason;
}

// 1000 particles at 1e17 m: their squared positions sum past float's range
// though each one is within range.
TEST(Watchdog, FloatOverflowOfTheSquaredPositionsIsConfirmedInDouble) {
    Particles p = moving(1000, 1, 0, 0);
    for (uint32_t i = 0; i < p.size(); ++i) p.x[i] = p.px[i] = 1e17f;
    const Watchdog w = armed(p);
    Divergence d;
    EXPECT_TRUE(w.check(p, kDt, 1, &d)) << d.reason;
}

TEST(Watchdog, RunawayKineticEnergyNamesTheMostEnergeticParticle) {
    Particles p = moving(5, 1, 1);
    const Watchdog w = armed(p);
    p.y[3] = 1e3f;  // a 60 km/s jump in one step
    Divergence d;
    ASSERT_FALSE(w.check(p, kDt, 7, &d));
    EXPECT_EQ(d.reason, "runaway kinetic energy");
    EXPECT_EQ(d.particle, 3u);
    EXPECT_EQ(d.step, 7u);
    EXPECT_GT(d.kinetic_energy, Watchdog::kRunawayFactor * d.energy_scale);
}

TEST(Watchdog, NonFinitePositionsComeFirst) {
    Particles p = moving(5, 1, 1);
    const Watchdog w = armed(p);
    p.y[2] = 1e3f;
    p.z[4] = NAN;
    Divergence d;
    ASSERT_FALSE(w.check(p, kDt, 1, &d));
    EXPECT_EQ(d.reason, "positions are not finite");
    EXPECT_EQ(d.particle, 4u);
}

// Beyond 1e18 m a stick's squared length may overflow into NaN: stopped
// while the state is still finite.
TEST(Watchdog, PositionsBeyondFloatsSafeRangeAreStoppedWhileFinite) {
    Particles p = moving(5, 1, 0);
    const Watchdog w = armed(p);
    p.x[1] = p.px[1] = -2e18f;
    Divergence d;
    ASSERT_FALSE(w.check(p, kDt, 1, &d));
    EXPECT_NE(d.reason.find("out of range"), std::string::npos) << d.reason;
    EXPECT_EQ(d.particle, 1u);
}

// A velocity of 1e30 m/s puts x* 1.7e28 m away: refused before any step.
TEST(Watchdog, AStartOutOfRangeIsRefusedBeforeTheFirstStep) {
    const Particles p = moving(3, 1, 1e30);
    Watchdog w;
    Divergence d;
    EXPECT_FALSE(w.arm(p, kGravity, kDt, 0, &d));
    EXPECT_NE(d.reason.find("out of range"), std::string::npos) << d.reason;
    EXPECT_EQ(d.step, 0u);
}

TEST(Watchdog, AStartThatIsNotFiniteIsRefused) {
    Particles p = moving(3, 1, 0);
    p.px[0] = INFINITY;
    Watchdog w;
    Divergence d;
    EXPECT_FALSE(w.arm(p, kGravity, kDt, 0, &d));
    EXPECT_EQ(d.reason, "positions are not finite");
    EXPECT_EQ(d.particle, 0u);
}

// A particle that has fallen freely for a minute has 1.7e5 J against a
// scale of 10 J: what gravity gives in the time run is no runaway.
TEST(Watchdog, ALongFreeFallIsNoRunaway) {
    Particles p = moving(1, 1, 0);
    const Watchdog w = armed(p);
    const uint64_t steps = 3600;  // 60 s
    p.py[0] = float(9.81 * 60 * kDt);  // falling at 589 m/s
    Divergence d;
    EXPECT_TRUE(w.check(p, kDt, steps, &d)) << d.reason;
    EXPECT_FALSE(w.check(p, kDt, 60, &d)) << "the same speed after 1 s is a runaway";
}

// Without gravity a scene at rest would have no scale at all; its mass
// crossing its size in a second gives it one: 16 kg over 7 m → 392 J.
TEST(Watchdog, AWorldWithoutGravityHasAScaleFromItsSize) {
    Particles p = moving(16, 1, 0, 7.0f / 15);
    Watchdog w;
    Divergence d;
    const float none[3] = {0, 0, 0};
    ASSERT_TRUE(w.arm(p, none, kDt, 0, &d));
    for (uint32_t i = 0; i < p.size(); ++i) p.py[i] = float(-6 * kDt);  // all at 6 m/s: 288 J
    EXPECT_TRUE(w.check(p, kDt, 1, &d)) << d.reason;
}

}  // namespace
