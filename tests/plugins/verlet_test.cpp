// What the verlet integrator promises: position Verlet, exact at the steps
// for constant acceleration, damping that removes velocity, immovable
// particles left alone, and one detect and one relax per step.
#include "plugin_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

// The test is the host here, so it defines the world the integrator passes
// back: a record of what the integrator asked for.
struct tether_world {
    const tether_step *expected_step = nullptr;
    const tether_particles *particles = nullptr;
    std::string calls;        // "d" per detect, "r" per relax, in order
    bool wrong_step = false;  // a callback saw a step other than the one given
    float x0_at_detect = 0;   // particle 0's x when detect ran
};

namespace {

using tether_test::Items;
using tether_test::Particles;
using tether_test::Plugin;
using Vec3 = std::array<float, 3>;

const Plugin &plugin() {
    static const Plugin p(VERLET_PLUGIN_PATH);
    return p;
}
const tether_integrator_kind &verlet() { return *plugin().integrators.at(0); }

void detect(tether_world *w, const tether_step *s) {
    w->calls += 'd';
    w->wrong_step |= s != w->expected_step;
    w->x0_at_detect = w->particles->x[0];
}
void relax(tether_world *w, const tether_step *s) {
    w->calls += 'r';
    w->wrong_step |= s != w->expected_step;
}
const tether_host kHost = {detect, relax};

// Runs verlet's step on p, with the settings from the schema plus damping.
struct Stepper {
    explicit Stepper(float damping = 0) { settings.set("damping", damping); }
    void step(Particles &p, const tether_step &s) {
        tether_particles view = p.view();
        world.expected_step = &s;
        world.particles = &view;
        verlet().step(&kHost, &world, &view, settings.data(), &s);
    }
    Items settings{verlet()};
    tether_world world;
};

tether_step make_step(float dt, Vec3 g) { return {dt, {g[0], g[1], g[2]}, 0, 1, 0}; }

TEST(Verlet, RegistersOneIntegratorKind) {
    EXPECT_EQ(plugin().abi_version, TETHER_ABI_VERSION);
    ASSERT_EQ(plugin().register_result, 0);
    ASSERT_EQ(plugin().kinds(), std::vector<std::string>{"integrator verlet"});
    EXPECT_NE(verlet().step, nullptr);
}

TEST(Verlet, SchemaIsWellFormed) {
    const auto problems =
        tether_test::schema_problems(verlet().params, verlet().param_count, verlet().settings_size);
    EXPECT_TRUE(problems.empty()) << tether_test::joined(problems);
    const auto *damping = tether_test::find_param(verlet().params, verlet().param_count, "damping");
    ASSERT_NE(damping, nullptr);
    EXPECT_EQ(damping->type, TETHER_NUMBER);
    EXPECT_EQ(damping->default_value, 0.0);
    EXPECT_EQ(damping->min, 0.0);
    EXPECT_EQ(damping->max, 1.0);
}

// Verlet's x_{n+1} = 2x_n − x_{n−1} + A·dt² holds exactly for every quadratic
// x(t) = x_0 + v_0·t + ½·A·t², since x(t+dt) + x(t−dt) − 2x(t) = A·dt². So if
// the start x* is the trajectory's own x(−dt) = x_0 − v_0·dt + ½·A·dt², every
// step lands on x(n·dt); only float rounding separates them. A = g + a_i.
// Returns the largest |x_n − x(n·dt)| over 120 steps of two particles.
double worst_error_against_parabola(float dt, Vec3 g, bool trajectory_start) {
    const Vec3 x0[2] = {{0.5f, 2, -1}, {-1, 0, 0}};
    const Vec3 v0[2] = {{1, 3, -0.5f}, {0, 0, 2}};
    const Vec3 a[2] = {{0, 0, 0}, {2, 0, -1}};  // per particle, on top of gravity
    Particles p(2);
    for (uint32_t i = 0; i < 2; ++i) {
        p.place(i, x0[i]);
        float *start[3] = {&p.px[i], &p.py[i], &p.pz[i]};
        for (int k = 0; k < 3; ++k) {
            const double A = double(g[k]) + a[i][k];
            const double half = trajectory_start ? 0.5 : 0.0;
            *start[k] = float(x0[i][k] - double(v0[i][k]) * dt + half * A * dt * dt);
        }
        p.ax[i] = a[i][0];
        p.ay[i] = a[i][1];
        p.az[i] = a[i][2];
    }
    Stepper verlet;
    const tether_step s = make_step(dt, g);
    double worst = 0;
    for (int n = 1; n <= 120; ++n) {
        verlet.step(p, s);
        const double t = n * double(dt);
        for (uint32_t i = 0; i < 2; ++i) {
            for (int k = 0; k < 3; ++k) {
                const double A = double(g[k]) + a[i][k];
                const double exact = x0[i][k] + v0[i][k] * t + 0.5 * A * t * t;
                worst = std::max(worst, std::fabs(p.pos(i)[k] - exact));
            }
        }
    }
    return worst;
}

// With dt = 1/64 and g = −9.75 every value on the way is a short binary
// fraction, so float arithmetic is exact and so must the trajectory be.
TEST(Verlet, ReproducesConstantAccelerationExactlyAtTheSteps) {
    EXPECT_EQ(worst_error_against_parabola(1.0f / 64, {0, -9.75f, 0}, true), 0.0);
}

TEST(Verlet, ReproducesConstantAccelerationToFloatRoundingAtSixtyHertz) {
    // Positions reach |x| ≈ 12, where a float ulp is 1e-6; rounding enters the
    // implicit velocity and accumulates like n^1.5 ulp (measured: 5e-4).
    EXPECT_LT(worst_error_against_parabola(1.0f / 60, {0, -9.81f, 0}, true), 2e-3);
    // The start matters: the naive x* = x_0 − v_0·dt misses ½·A·dt² and
    // drifts by that much per step, ½·9.81/3600·120 ≈ 0.16 by the end.
    EXPECT_GT(worst_error_against_parabola(1.0f / 60, {0, -9.81f, 0}, false), 0.1);
}

TEST(Verlet, FullDampingStopsMotion) {
    Particles p(1);
    p.place(0, {1, 2, 3});
    p.px[0] = 0.5f;  // moving in x
    p.pz[0] = 3.5f;  // and in z
    Stepper verlet(1.0f);
    verlet.step(p, make_step(0.01f, {0, 0, 0}));
    EXPECT_EQ(p.pos(0), (Vec3{1, 2, 3}));

    // Under gravity only the step's own g·dt² remains: no velocity builds up.
    const tether_step s = make_step(0.01f, {0, -10, 0});
    for (int n = 0; n < 5; ++n) {
        const float y = p.y[0];
        verlet.step(p, s);
        EXPECT_NEAR(p.y[0] - y, -10 * 0.01f * 0.01f, 1e-6f);  // 1e-6: an ulp of y
    }
}

TEST(Verlet, DampingScalesTheImplicitVelocity) {
    Particles p(1);
    p.place(0, {1, 0, 0});
    p.px[0] = 0.9f;  // moved +0.1 last step
    Stepper verlet(0.25f);
    verlet.step(p, make_step(0.01f, {0, 0, 0}));
    EXPECT_FLOAT_EQ(p.x[0], 1.075f);
    EXPECT_EQ(p.px[0], 1.0f);
}

TEST(Verlet, ImmovableParticlesDoNotMove) {
    Particles p(3);
    p.place(0, {0, 0, 0});
    p.place(1, {1, 2, 3}, 0.0f);
    p.place(2, {4, 5, 6});
    p.px[1] = 0.5f;  // would be moving, if it could
    p.ax[1] = 7.0f;
    Stepper verlet;
    for (int n = 0; n < 3; ++n) verlet.step(p, make_step(0.01f, {0, -9.81f, 0}));
    EXPECT_EQ(p.pos(1), (Vec3{1, 2, 3}));
    EXPECT_EQ(p.px[1], 1.0f);  // x* = x: at rest
    EXPECT_EQ(p.py[1], 2.0f);
    EXPECT_EQ(p.pz[1], 3.0f);
    EXPECT_LT(p.y[0], 0.0f);  // its neighbours fell
    EXPECT_LT(p.y[2], 5.0f);
}

TEST(Verlet, CallsDetectThenRelaxOncePerStepAfterMoving) {
    Particles p(1);
    p.place(0, {0, 0, 0});
    p.px[0] = -1.0f;
    Stepper verlet;
    const tether_step s = make_step(0.01f, {0, 0, 0});
    verlet.step(p, s);
    EXPECT_EQ(verlet.world.calls, "dr");
    EXPECT_EQ(verlet.world.x0_at_detect, 1.0f);  // detect sees the moved particles
    verlet.step(p, s);
    verlet.step(p, s);
    EXPECT_EQ(verlet.world.calls, "drdrdr");
    EXPECT_FALSE(verlet.world.wrong_step);
}

}  // namespace
