// stick: keeps two particles at a fixed distance — Jakobsen's stick
// constraint, mass-weighted, with the optional square-root approximation, and
// optionally projected along the start-of-step direction (SHAKE), which keeps
// a free body's angular momentum.
#include "../common/kernel.h"

#include <tether/plugin.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>

namespace {

struct Stick {
    uint32_t a, b;    // the two particles
    float rest;       // rest length r
    uint32_t approx;  // 1: replace |δ| by its Taylor step around r
    uint32_t shake;   // 1: move along the start-of-step direction (SHAKE)
    // Filled by init(), so project() reads no masses and divides once:
    float rest_sq;    // r²
    float wa, wb;     // w_a/(w_a+w_b), w_b/(w_a+w_b); 0 when both are immovable
    uint32_t fallbacks;  // SHAKE projections that had no solution (counter)
};

// Below this |δ|² (|δ| ≈ 1e-15) the direction a→b is rounding noise; such a
// stick is left alone rather than pushed along a made-up direction.
constexpr float kCoincidentSq = 1e-30f;

// One expression for |δ|² in init() and project(), built without FMA
// contraction (CMakeLists.txt), so a derived rest length reproduces the very
// same float and the first projection is an exact no-op.
inline float length_sq(float dx, float dy, float dz) { return dx * dx + dy * dy + dz * dz; }

inline float distance_sq(const tether_particles *p, uint32_t a, uint32_t b) {
    return length_sq(p->x[b] - p->x[a], p->y[b] - p->y[a], p->z[b] - p->z[a]);
}

int init(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    Stick &c = *static_cast<Stick *>(item);
    if (c.a >= p->count || c.b >= p->count) {
        std::snprintf(err, err_size, "stick: particle %u out of range (%u particles)",
                      std::max(c.a, c.b), p->count);
        return 1;
    }
    if (c.a == c.b) {
        std::snprintf(err, err_size, "stick: a and b are the same particle (%u)", c.a);
        return 1;
    }
    const float d2 = distance_sq(p, c.a, c.b);
    if (std::isnan(c.rest)) {
        c.rest = std::sqrt(d2);
        c.rest_sq = d2;  // not rest·rest, which may round differently: see length_sq
    } else {
        c.rest_sq = c.rest * c.rest;
    }
    if (!std::isfinite(c.rest_sq)) {
        std::snprintf(err, err_size, "stick: rest length %g too large (its square overflows float)",
                      double(c.rest));
        return 1;
    }
    const float wa = p->inv_mass[c.a], wb = p->inv_mass[c.b], w = wa + wb;
    c.wa = w > 0 ? wa / w : 0.0f;
    c.wb = w > 0 ? wb / w : 0.0f;
    c.fallbacks = 0;
    return 0;
}

// SHAKE: move a and b along the direction d = x*_b − x*_a the stick had at the
// start of the step (the integrator has just set x* ← x), so that |δ − μd| = r,
// δ = x_b − x_a. Every correction is then parallel to a line the two particles
// lay on at the step's start, so the discrete angular momentum Σ m x* × x is
// unchanged by it (the seed's current direction δ turns the correction ahead
// of that line and takes ~(ω dt)² of the spin away per step). μ solves
// |d|² μ² − 2(δ·d) μ + (δ·δ − r²) = 0; the root nearest 0 is
// q/(p + √(p² − |d|² q)) with p = δ·d, q = δ·δ − r², written so it does not
// cancel; approx takes the linearised step q/2p, SHAKE's classic iteration,
// with no square root. Returns false when the start direction cannot reach r
// (no real root, or the stick turned by 90° or more in one step): the caller
// then takes the seed's step and counts it.
inline bool project_along_start(float *__restrict x, float *__restrict y, float *__restrict z,
                                const float *__restrict px, const float *__restrict py,
                                const float *__restrict pz, const Stick &c, float dx, float dy, float dz,
                                float d2) {
    const float ex = px[c.b] - px[c.a], ey = py[c.b] - py[c.a], ez = pz[c.b] - pz[c.a];
    const float a = length_sq(ex, ey, ez);
    const float p = dx * ex + dy * ey + dz * ez;
    const float q = d2 - c.rest_sq;
    const float disc = p * p - a * q;
    if (!(a > kCoincidentSq && p > 0.0f && disc >= 0.0f)) return false;
    const float mu = c.approx ? q / (2.0f * p) : q / (p + std::sqrt(disc));
    tether_kernel::move_pair(x, y, z, c.a, c.b, c.wa * mu, c.wb * mu, ex, ey, ez);
    return true;
}

// Gauss–Seidel: each stick sees the positions its predecessors left. With
// δ = x_b − x_a and s = 1 − r/|δ|, moving a by wa·s·δ and b by −wb·s·δ makes
// |δ'| = (1 − s)|δ| = r: a stretched stick (s > 0) shortens, a compressed one
// (s < 0) lengthens, and Σ m·x is kept because m_a·wa = m_b·wb.
void project(tether_particles *p, void *items, uint32_t count, const tether_step *) noexcept {
    float *__restrict x = p->x;
    float *__restrict y = p->y;
    float *__restrict z = p->z;
    Stick *__restrict sticks = static_cast<Stick *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        Stick &c = sticks[i];
        const float dx = x[c.b] - x[c.a], dy = y[c.b] - y[c.a], dz = z[c.b] - z[c.a];
        const float d2 = length_sq(dx, dy, dz);
        // A batch is all one mode in practice (a cloth, a body), so this
        // branch is predicted and the seed's loop below is unchanged.
        if (c.shake) {
            if (project_along_start(x, y, z, p->px, p->py, p->pz, c, dx, dy, dz, d2)) continue;
            ++c.fallbacks;
        }
        // |δ| ≈ (r² + δ·δ)/(2r) turns s into 1 − 2r²/(δ·δ + r²), written here as
        // (δ·δ − r²)/(δ·δ + r²): the same value, without cancelling 1 − (≈1), and
        // exactly 0 at rest. For r = 0 both forms give s = 1, as the exact step does.
        float s = c.approx ? (d2 - c.rest_sq) / (d2 + c.rest_sq) : 1.0f - c.rest / std::sqrt(d2);
        // Coincident particles made s inf or NaN (r/0, 0/0); select it away.
        s = d2 > kCoincidentSq ? s : 0.0f;
        tether_kernel::move_pair(x, y, z, c.a, c.b, c.wa * s, c.wb * s, dx, dy, dz);
    }
}

void residual(const tether_particles *p, const void *items, uint32_t count, double *sum_sq,
              double *max) noexcept {
    const Stick *sticks = static_cast<const Stick *>(items);
    double sum = 0, worst = *max;
    for (uint32_t i = 0; i < count; ++i) {
        const Stick &c = sticks[i];
        const double l = std::sqrt(double(distance_sq(p, c.a, c.b)));
        // A zero-length stick has no scale to be relative to: report its length.
        const double e = c.rest > 0 ? std::fabs(l - c.rest) / c.rest : l;
        sum += e * e;
        worst = std::max(worst, e);
    }
    *sum_sq += sum;
    *max = worst;
}

constexpr tether_param kParams[] = {
    {"a", TETHER_PARTICLE, offsetof(Stick, a), TETHER_REQUIRED, 0, 0, 0, "first particle"},
    {"b", TETHER_PARTICLE, offsetof(Stick, b), TETHER_REQUIRED, 0, 0, 0, "second particle"},
    {"rest", TETHER_NUMBER, offsetof(Stick, rest), 0, TETHER_DERIVED, 0, 1e30,
     "rest length; default: the particles' distance when the stick is added"},
    {"approx", TETHER_BOOL, offsetof(Stick, approx), 0, 0, 0, 1,
     "use the square-root approximation (one division, no square root)"},
    {"shake", TETHER_BOOL, offsetof(Stick, shake), 0, 0, 0, 1,
     "project along the start-of-step direction (SHAKE): keeps a free body's angular momentum"},
};

constexpr const char *kCounterNames[] = {"shake_fallbacks", nullptr};

constexpr tether_constraint_kind kStick = {
    .size = sizeof(tether_constraint_kind),
    .name = "stick",
    .doc = "keeps two particles at a rest length (mass-weighted projection)",
    .item_size = sizeof(Stick),
    .params = kParams,
    .param_count = std::size(kParams),
    .init = init,
    .project = project,
    .residual = residual,
    .counter_names = kCounterNames,
    .counters = tether_kernel::sum_counter<Stick, &Stick::fallbacks>,
};

int register_stick(const tether_registry *r) { return r->constraint(r->host, &kStick); }

}  // namespace

TETHER_PLUGIN(register_stick)
