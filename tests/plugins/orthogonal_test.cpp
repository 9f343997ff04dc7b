// What the orthogonal plugin promises: one projection makes (a − o)·(b − o)
// zero, mass-weighted, keeping linear and angular momentum; with shake it
// moves along the start-of-step gradient; an immovable particle stays.
#include "plugin_fixture.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using tether_test::Items;
using tether_test::Particles;
using tether_test::Plugin;
using Vec3 = std::array<float, 3>;

const Plugin &plugin() {
    static const Plugin p(ORTHOGONAL_PLUGIN_PATH);
    return p;
}
const tether_constraint_kind &orthogonal() { return *plugin().constraints.at(0); }

std::array<double, 3> edge(const Particles &p, uint32_t from, uint32_t to) {
    return {double(p.x[to]) - p.x[from], double(p.y[to]) - p.y[from], double(p.z[to]) - p.z[from]};
}
double cosine(const Particles &p) {  // of the angle between a − o and b − o; o, a, b = 0, 1, 2
    const auto u = edge(p, 0, 1), v = edge(p, 0, 2);
    const double uv = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    return uv / std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
}

// o, a, b at the given places with inverse masses w; one item.
struct Corner {
    Corner(Vec3 o, Vec3 a, Vec3 b, std::array<float, 3> w = {1, 1, 1}, bool shake = false) {
        p.place(0, o, w[0]);
        p.place(1, a, w[1]);
        p.place(2, b, w[2]);
        items.set("o", 0).set("a", 1).set("b", 2).set("shake", shake);
        error = items.init(orthogonal().init, p.view());
    }
    void project() { tether_test::project(orthogonal(), p, items); }
    // Σ m·x and Σ m x_g × x (x_g: the positions the gradient is taken at).
    std::array<double, 6> momenta(const std::array<Vec3, 3> &g) const {
        std::array<double, 6> m{};
        for (uint32_t i = 0; i < 3; ++i) {
            const double mass = 1.0 / p.inv_mass[i];
            const double x[3] = {p.x[i], p.y[i], p.z[i]};
            for (int k = 0; k < 3; ++k) m[k] += mass * x[k];
            m[3] += mass * (g[i][1] * x[2] - g[i][2] * x[1]);
            m[4] += mass * (g[i][2] * x[0] - g[i][0] * x[2]);
            m[5] += mass * (g[i][0] * x[1] - g[i][1] * x[0]);
        }
        return m;
    }

    Particles p{3};
    Items items{orthogonal()};
    std::string error;
};

TEST(Orthogonal, RegistersOneConstraintKindWithResidualAndCounter) {
    EXPECT_EQ(plugin().abi_version, TETHER_ABI_VERSION);
    ASSERT_EQ(plugin().register_result, 0);
    ASSERT_EQ(plugin().kinds(), std::vector<std::string>{"constraint orthogonal"});
    EXPECT_NE(orthogonal().residual, nullptr);
    EXPECT_EQ(std::string(orthogonal().counter_names[0]), "linear_steps");
}

TEST(Orthogonal, SchemaIsWellFormed) {
    const auto problems =
        tether_test::schema_problems(orthogonal().params, orthogonal().param_count, orthogonal().item_size);
    EXPECT_TRUE(problems.empty()) << tether_test::joined(problems);
}

// 64 placements, with unequal masses: one projection, and the edges are at
// right angles to float precision.
TEST(Orthogonal, OneProjectionMakesTheEdgesPerpendicular) {
    for (int k = 0; k < 64; ++k) {
        SCOPED_TRACE(k);
        const Vec3 o = {0.1f * std::sin(k * 0.3f), 0.2f, -0.1f * k / 64};
        const Vec3 a = {o[0] + 1 + 0.3f * std::cos(k * 1.7f), o[1] + 0.6f * std::sin(k * 0.9f), o[2] + 0.2f};
        const Vec3 b = {o[0] + 0.7f * std::sin(k * 2.1f), o[1] + 1, o[2] + 0.5f * std::cos(k * 1.3f)};
        Corner c(o, a, b, {1.0f + k % 3, 0.5f, 1.0f / (1 + k % 4)});
        ASSERT_EQ(c.error, "");
        c.project();
        EXPECT_LT(std::fabs(cosine(c.p)), 1e-6);
    }
}

TEST(Orthogonal, KeepsLinearAndAngularMomentum) {
    const Vec3 o = {0.2f, -0.1f, 0.3f}, a = {1.3f, 0.4f, 0.2f}, b = {0.6f, 1.1f, -0.2f};
    Corner c(o, a, b, {0.5f, 2.0f, 1.0f});
    const auto before = c.momenta({o, a, b});
    c.project();
    EXPECT_GT(std::fabs(c.p.x[1] - a[0]), 1e-3f);  // it did move
    const auto after = c.momenta({o, a, b});
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(after[k], before[k], 1e-6) << "component " << k;
}

TEST(Orthogonal, AlreadyPerpendicularIsAnExactNoOp) {
    Corner c({0, 0, 0}, {2, 0, 0}, {0, 0.5f, 0});
    c.project();
    EXPECT_EQ(c.p.pos(0), (Vec3{0, 0, 0}));
    EXPECT_EQ(c.p.pos(1), (Vec3{2, 0, 0}));
    EXPECT_EQ(c.p.pos(2), (Vec3{0, 0.5f, 0}));
}

TEST(Orthogonal, ImmovableParticlesStayAndTheOthersTakeTheCorrection) {
    Corner c({0, 0, 0}, {1, 0.3f, 0}, {0.2f, 1, 0.1f}, {0, 1, 0});
    c.project();
    EXPECT_EQ(c.p.pos(0), (Vec3{0, 0, 0}));
    EXPECT_EQ(c.p.pos(2), (Vec3{0.2f, 1, 0.1f}));
    EXPECT_LT(std::fabs(cosine(c.p)), 1e-6);
}

// With shake the gradient comes from x* (here: a perfect corner), so every
// particle moves along it, and Σ m x* × x is what stays.
TEST(Orthogonal, ShakeMovesAlongTheStartGradientAndKeepsItsAngularMomentum) {
    Corner c({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0.5f, 2}, true);
    const std::array<Vec3, 3> start = {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}};
    c.p.x[1] = 1.02f, c.p.y[1] = 0.15f, c.p.z[1] = 0.03f;  // predicted: the corner turned and opened
    c.p.x[2] = -0.1f, c.p.y[2] = 0.98f, c.p.z[2] = -0.02f;
    const auto before = c.momenta(start);
    c.project();
    EXPECT_LT(std::fabs(cosine(c.p)), 1e-6);
    // ∇_a = v* = (0, 1, 0): a moved in y only; ∇_b = u* = (1, 0, 0): b in x only.
    EXPECT_EQ(c.p.x[1], 1.02f);
    EXPECT_EQ(c.p.z[1], 0.03f);
    EXPECT_EQ(c.p.y[2], 0.98f);
    EXPECT_EQ(c.p.z[2], -0.02f);
    const auto after = c.momenta(start);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(after[k], before[k], 1e-6) << "component " << k;
    EXPECT_EQ(tether_test::counters(orthogonal(), c.items), std::vector<uint64_t>{0});
}

// Turned so far since the start of the step that no move along the start
// gradient makes the dot product 0: the linear step is taken and counted.
TEST(Orthogonal, ShakeWithoutARootTakesTheLinearStepAndCountsIt) {
    Corner c({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}, true);
    c.p.x[1] = 0, c.p.y[1] = -1, c.p.z[1] = 0.5f;
    c.p.x[2] = 1, c.p.y[2] = -1, c.p.z[2] = -0.5f;
    c.project();
    EXPECT_EQ(tether_test::counters(orthogonal(), c.items), std::vector<uint64_t>{1});
    for (uint32_t i = 0; i < 3; ++i) {
        const Vec3 x = c.p.pos(i);
        EXPECT_TRUE(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]));
    }
}

TEST(Orthogonal, ZeroLengthEdgeStaysFiniteAndStill) {
    Corner c({0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {1, 2, 3});
    ASSERT_EQ(c.error, "");
    c.project();
    EXPECT_EQ(c.p.pos(0), (Vec3{0.5f, 0.5f, 0.5f}));
    EXPECT_EQ(c.p.pos(2), (Vec3{1, 2, 3}));
}

TEST(Orthogonal, ResidualIsTheCosineOfTheAngleAccumulated) {
    Corner c({0, 0, 0}, {1, 0, 0}, {1, 1, 0});  // 45°
    double sum_sq = 0.25, max = 0.1;
    const tether_particles view = c.p.view();
    orthogonal().residual(&view, c.items.data(), 1, &sum_sq, &max);
    EXPECT_NEAR(max, std::sqrt(0.5), 1e-7);
    EXPECT_NEAR(sum_sq, 0.25 + 0.5, 1e-7);
}

TEST(Orthogonal, InitRefusesRepeatedOrMissingParticles) {
    Particles p(3);
    auto refused = [&](uint32_t o, uint32_t a, uint32_t b) {
        Items items(orthogonal());
        items.set("o", o).set("a", a).set("b", b);
        return items.init(orthogonal().init, p.view());
    };
    EXPECT_NE(refused(0, 0, 1).find("three different particles"), std::string::npos);
    EXPECT_NE(refused(0, 1, 1).find("three different particles"), std::string::npos);
    EXPECT_NE(refused(0, 1, 3).find("out of range"), std::string::npos);
    EXPECT_EQ(refused(2, 0, 1), "");
}

}  // namespace
