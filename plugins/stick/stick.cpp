// stick: keeps two particles at a fixed distance — Jakobsen's stick
// constraint, mass-weighted, with the optional square-root approximation.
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
    // Filled by init(), so project() reads no masses and divides once:
    float rest_sq;    // r²
    float wa, wb;     // w_a/(w_a+w_b), w_b/(w_a+w_b); 0 when both are immovable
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
    return 0;
}

// Gauss–Seidel: each stick sees the positions its predecessors left. With
// δ = x_b − x_a and s = 1 − r/|δ|, moving a by wa·s·δ and b by −wb·s·δ makes
// |δ'| = (1 − s)|δ| = r: a stretched stick (s > 0) shortens, a compressed one
// (s < 0) lengthens, and Σ m·x is kept because m_a·wa = m_b·wb.
void project(tether_particles *p, void *items, uint32_t count, const tether_step *) noexcept {
    float *__restrict x = p->x;
    float *__restrict y = p->y;
    float *__restrict z = p->z;
    const Stick *__restrict sticks = static_cast<const Stick *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        const Stick &c = sticks[i];
        const float dx = x[c.b] - x[c.a], dy = y[c.b] - y[c.a], dz = z[c.b] - z[c.a];
        const float d2 = length_sq(dx, dy, dz);
        // |δ| ≈ (r² + δ·δ)/(2r) turns s into 1 − 2r²/(δ·δ + r²), written here as
        // (δ·δ − r²)/(δ·δ + r²): the same value, without cancelling 1 − (≈1), and
        // exactly 0 at rest. For r = 0 both forms give s = 1, as the exact step does.
        float s = c.approx ? (d2 - c.rest_sq) / (d2 + c.rest_sq) : 1.0f - c.rest / std::sqrt(d2);
        // Coincident particles made s inf or NaN (r/0, 0/0); select it away.
        s = d2 > kCoincidentSq ? s : 0.0f;
        const float sa = c.wa * s, sb = c.wb * s;
        x[c.a] += sa * dx;
        y[c.a] += sa * dy;
        z[c.a] += sa * dz;
        x[c.b] -= sb * dx;
        y[c.b] -= sb * dy;
        z[c.b] -= sb * dz;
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

// White at the rest length, shading to red at kFullStrain stretched and to
// blue at kFullStrain compressed: a hanging cloth shows where it stretches.
constexpr float kFullStrain = 0.2f;

uint32_t strain_colour(float strain) noexcept {
    const float t = std::clamp(strain / kFullStrain, -1.0f, 1.0f);
    const float rest[3] = {225, 225, 225};
    const float far[3] = {t > 0 ? 235.0f : 50.0f, t > 0 ? 50.0f : 110.0f, t > 0 ? 40.0f : 235.0f};
    const float f = std::fabs(t);
    auto mix = [&](int k) { return uint32_t(std::lround(rest[k] + (far[k] - rest[k]) * f)); };
    return TETHER_RGBA(mix(0), mix(1), mix(2), 255);
}

void draw(const tether_particles *p, const void *items, uint32_t count, const tether_draw *out) noexcept {
    const Stick *sticks = static_cast<const Stick *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        const Stick &c = sticks[i];
        const float a[3] = {p->x[c.a], p->y[c.a], p->z[c.a]};
        const float b[3] = {p->x[c.b], p->y[c.b], p->z[c.b]};
        const float l = std::sqrt(distance_sq(p, c.a, c.b));
        // A zero-length stick has no scale: any length is full strain.
        const float strain = c.rest > 0 ? (l - c.rest) / c.rest : (l > 0 ? kFullStrain : 0.0f);
        out->line(out->host, a, b, strain_colour(strain));
    }
}

constexpr tether_param kParams[] = {
    {"a", TETHER_PARTICLE, offsetof(Stick, a), TETHER_REQUIRED, 0, 0, 0, "first particle"},
    {"b", TETHER_PARTICLE, offsetof(Stick, b), TETHER_REQUIRED, 0, 0, 0, "second particle"},
    {"rest", TETHER_NUMBER, offsetof(Stick, rest), 0, TETHER_DERIVED, 0, 1e30,
     "rest length; default: the particles' distance when the stick is added"},
    {"approx", TETHER_BOOL, offsetof(Stick, approx), 0, 0, 0, 1,
     "use the square-root approximation (one division, no square root)"},
};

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
    .draw = draw,
};

int register_stick(const tether_registry *r) { return r->constraint(r->host, &kStick); }

}  // namespace

TETHER_PLUGIN(register_stick)
