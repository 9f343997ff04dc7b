// Cost per stick projection on the 128×128 reference cloth: the stick
// plugin's project() (loaded with dlopen, as the host calls it) against a
// plain hand-written AoS loop of the same algorithm, the seed's mass-weighted
// projection with the square-root approximation. Both sweep all sticks once
// per iteration, in build order (Gauss–Seidel). The plugin runs in its four
// modes: exact or approx, along the current direction (the seed's) or the
// start-of-step one (shake).
#include "plugin_fixture.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using tether_test::Items;
using tether_test::Particles;
using tether_test::Plugin;

constexpr uint32_t kN = 128;

struct Edge {
    uint32_t a, b;
};

// Particle (i, j) is j·N + i at (i·h, −j·h, 0), h = 1/(N − 1). Per particle,
// in order: the stick to its right neighbour, to its lower one, and the
// diagonal (i, j)–(i+1, j+1) of the quad below-right. 48,641 sticks at N = 128.
std::vector<Edge> cloth_edges(uint32_t n) {
    std::vector<Edge> edges;
    for (uint32_t j = 0; j < n; ++j) {
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t p = j * n + i;
            if (i + 1 < n) edges.push_back({p, p + 1});
            if (j + 1 < n) edges.push_back({p, p + n});
            if (i + 1 < n && j + 1 < n) edges.push_back({p, p + n + 1});
        }
    }
    return edges;
}

// The flat cloth, top corners held, with rest lengths taken flat; then every
// particle is nudged out of the plane so the sticks have work to do.
Particles cloth_particles(uint32_t n) {
    Particles p(n * n);
    const float h = 1.0f / float(n - 1);
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i)
            p.place(j * n + i, {float(i) * h, -float(j) * h, 0.0f}, (j == 0 && (i == 0 || i == n - 1)) ? 0.0f : 1.0f);
    return p;
}

void nudge(std::vector<float> &z, float h) {
    for (size_t k = 0; k < z.size(); ++k) z[k] = 0.1f * h * std::sin(float(k) * 0.37f);
}

// Seconds per projection: an inverted rate counter is elapsed time divided by
// (value × iterations); the console shows it with an SI prefix, e.g. "9.6ns".
void report_time_per_projection(benchmark::State &state, size_t sticks) {
    state.counters["per_projection"] = benchmark::Counter(
        double(sticks), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

const Plugin &stick_plugin() {
    static const Plugin plugin(STICK_PLUGIN_PATH);
    return plugin;
}

// (a) The plugin's kernel; approx: 1 = square-root approximation, 0 = exact;
// shake: 1 = along the start-of-step direction (x* is the flat cloth).
void BM_StickPlugin(benchmark::State &state) {
    if (stick_plugin().constraints.empty()) {
        state.SkipWithError("stick plugin did not register its kind");
        return;
    }
    const tether_constraint_kind &stick = *stick_plugin().constraints[0];
    const std::vector<Edge> edges = cloth_edges(kN);
    Particles p = cloth_particles(kN);
    Items items(stick, uint32_t(edges.size()));
    for (uint32_t k = 0; k < edges.size(); ++k)
        items.set("a", edges[k].a, k)
            .set("b", edges[k].b, k)
            .set("approx", double(state.range(0)), k)
            .set("shake", double(state.range(1)), k);
    if (const std::string err = items.init(stick.init, p.view()); !err.empty()) {
        state.SkipWithError(err.c_str());
        return;
    }
    nudge(p.z, 1.0f / (kN - 1));
    tether_particles view = p.view();
    const tether_step step{};
    for (auto _ : state) {
        stick.project(&view, items.data(), items.count(), &step);
        benchmark::ClobberMemory();
    }
    report_time_per_projection(state, edges.size());
}
BENCHMARK(BM_StickPlugin)
    ->ArgNames({"approx", "shake"})
    ->Args({1, 0})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Unit(benchmark::kMicrosecond);

// (b) What one would write by hand: the seed's struct with r² precomputed,
// particle positions as an array of Vec3, inverse masses read per stick.
struct Vec3 {
    float x, y, z;
};
struct Constraint {
    uint32_t a, b;
    float rest_sq;
};

// The seed's diff = (|δ| − r)/(|δ|·(w1 + w2)) with |δ| ≈ (r² + δ·δ)/(2r),
// i.e. (δ·δ − r²)/((δ·δ + r²)(w1 + w2)): one division. With δ = x2 − x1 a
// stretched stick has diff > 0 and x1 moves toward x2.
void satisfy_constraints(Vec3 *x, const float *inv_mass, const Constraint *c, size_t count) {
    for (size_t i = 0; i < count; ++i) {
        Vec3 &x1 = x[c[i].a];
        Vec3 &x2 = x[c[i].b];
        const float w1 = inv_mass[c[i].a], w2 = inv_mass[c[i].b];
        const float dx = x2.x - x1.x, dy = x2.y - x1.y, dz = x2.z - x1.z;
        const float d2 = dx * dx + dy * dy + dz * dz;
        const float diff = (d2 - c[i].rest_sq) / ((d2 + c[i].rest_sq) * (w1 + w2));
        x1.x += w1 * diff * dx;
        x1.y += w1 * diff * dy;
        x1.z += w1 * diff * dz;
        x2.x -= w2 * diff * dx;
        x2.y -= w2 * diff * dy;
        x2.z -= w2 * diff * dz;
    }
}

void BM_PlainAosLoop(benchmark::State &state) {
    const std::vector<Edge> edges = cloth_edges(kN);
    Particles p = cloth_particles(kN);
    std::vector<Vec3> x(p.count());
    for (uint32_t i = 0; i < p.count(); ++i) x[i] = {p.x[i], p.y[i], p.z[i]};
    std::vector<Constraint> sticks;
    for (const Edge &e : edges) {
        const float dx = x[e.b].x - x[e.a].x, dy = x[e.b].y - x[e.a].y, dz = x[e.b].z - x[e.a].z;
        sticks.push_back({e.a, e.b, dx * dx + dy * dy + dz * dz});
    }
    nudge(p.z, 1.0f / (kN - 1));
    for (uint32_t i = 0; i < p.count(); ++i) x[i].z = p.z[i];
    for (auto _ : state) {
        satisfy_constraints(x.data(), p.inv_mass.data(), sticks.data(), sticks.size());
        benchmark::ClobberMemory();
    }
    report_time_per_projection(state, sticks.size());
}
BENCHMARK(BM_PlainAosLoop)->Unit(benchmark::kMicrosecond);

}  // namespace
