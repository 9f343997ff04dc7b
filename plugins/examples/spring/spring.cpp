// spring: a compliant distance constraint — a spring of stiffness k = 1/α
// between two particles, solved the XPBD way (Macklin, Müller, Chentanez
// 2016) inside Jakobsen's relaxation loop. A stick is the limit α = 0.
//
// The template for out-of-tree plugins: one item record, a parameter schema
// the host fills it from, init() to derive and refuse, one batched project().
// See docs/plugin-abi.md, which walks through this file.
#include <tether/plugin.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>

namespace {

// One item. The host owns the records and fills a, b, rest and compliance
// from the scene; lambda is the spring's own state within a step. The host
// may move records (it sorts them by pass count), so nothing points at one.
struct Spring {
    uint32_t a, b;     // the two particles
    float rest;        // rest length, m
    float compliance;  // α = 1/k, m/N; 0 = rigid
    float lambda;      // Σ Δλ over this step's passes: the impulse so far
};

int init(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    Spring &s = *static_cast<Spring *>(item);
    if (s.a == s.b) {
        std::snprintf(err, err_size, "spring: a and b are the same particle (%u)", s.a);
        return 1;
    }
    // rest is TETHER_DERIVED: NaN when the scene left it out. init() also
    // runs again on w:set, when rest already holds what it derived here.
    if (std::isnan(s.rest)) {
        const float dx = p->x[s.b] - p->x[s.a], dy = p->y[s.b] - p->y[s.a], dz = p->z[s.b] - p->z[s.a];
        s.rest = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    s.lambda = 0;
    return 0;
}

// XPBD: with C = |x_b − x_a| − rest and α̃ = α/dt², each pass takes
//   Δλ = (−C − α̃λ) / (w_a + w_b + α̃),  x_a −= w_a Δλ n,  x_b += w_b Δλ n.
// At rest under a load this balances exactly where C = α·(force), i.e.
// Hooke's law, whatever the pass count; α = 0 is the stick's projection.
void project(tether_particles *p, void *items, uint32_t count, const tether_step *step) noexcept {
    const float alpha_tilde = 1.0f / (step->dt * step->dt);
    Spring *springs = static_cast<Spring *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        Spring &s = springs[i];
        if (step->pass == 0) s.lambda = 0;  // pass 0 starts a fresh (sub)step
        const float wa = p->inv_mass[s.a], wb = p->inv_mass[s.b];
        const float dx = p->x[s.b] - p->x[s.a], dy = p->y[s.b] - p->y[s.a], dz = p->z[s.b] - p->z[s.a];
        const float length = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (!(length > 1e-12f)) continue;  // coincident: no direction to pull along
        const float at = s.compliance * alpha_tilde;
        const float dlambda = (-(length - s.rest) - at * s.lambda) / (wa + wb + at);
        s.lambda += dlambda;
        const float k = dlambda / length;  // Δλ·n = Δλ·δ/|δ|
        // An immovable end (w = 0) is not stored to: other threads may be
        // projecting springs that share it (docs/plugin-abi.md, Threading).
        if (wa > 0) p->x[s.a] -= wa * k * dx, p->y[s.a] -= wa * k * dy, p->z[s.a] -= wa * k * dz;
        if (wb > 0) p->x[s.b] += wb * k * dx, p->y[s.b] += wb * k * dy, p->z[s.b] += wb * k * dz;
    }
}

constexpr tether_param kParams[] = {
    {"a", TETHER_PARTICLE, offsetof(Spring, a), TETHER_REQUIRED, 0, 0, 0, "first particle"},
    {"b", TETHER_PARTICLE, offsetof(Spring, b), TETHER_REQUIRED, 0, 0, 0, "second particle"},
    {"rest", TETHER_NUMBER, offsetof(Spring, rest), 0, TETHER_DERIVED, 0, 1e30,
     "rest length, m; default: the particles' distance when the spring is added"},
    {"compliance", TETHER_NUMBER, offsetof(Spring, compliance), 0, 1e-3, 0, 1e30,
     "1/stiffness, m/N (0: rigid, like a stick)"},
};

// Optional fields left out (residual, counters, draw) are null: the spring's
// stretch is what it is for, not an error to report.
constexpr tether_constraint_kind kSpring = {
    .size = sizeof(tether_constraint_kind),
    .name = "spring",
    .doc = "a compliant spring between two particles (XPBD): stretches by force x compliance",
    .item_size = sizeof(Spring),
    .params = kParams,
    .param_count = std::size(kParams),
    .init = init,
    .project = project,
};

int register_spring(const tether_registry *r) { return r->constraint(r->host, &kSpring); }

}  // namespace

TETHER_PLUGIN(register_spring)
