// pin: holds a particle at a point — the seed's m_x[0] = Vector3(0,0,0),
// applied in every relaxation pass so the other constraints pull against it —
// or, with a compliance, pulls it there by a spring (XPBD), for driving a
// particle or a body toward a target.
#include <tether/plugin.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>

namespace {

struct Pin {
    uint32_t p;         // the pinned particle
    float at[3];        // where it is held
    float compliance;   // m/N: 1/stiffness of the spring; 0 = held exactly
    float lambda[3];    // XPBD multiplier of this (sub)step, per axis
};

int init(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    Pin &pin = *static_cast<Pin *>(item);
    if (pin.p >= p->count) {
        std::snprintf(err, err_size, "pin: particle %u out of range (%u particles)", pin.p,
                      p->count);
        return 1;
    }
    const float here[3] = {p->x[pin.p], p->y[pin.p], p->z[pin.p]};
    for (int k = 0; k < 3; ++k)
        if (std::isnan(pin.at[k])) pin.at[k] = here[k];
    for (float &l : pin.lambda) l = 0.0f;
    return 0;
}

// XPBD (Macklin et al. 2016) for C = x − at, one equation per axis: with
// α̃ = compliance/dt², Δλ = (−C − α̃λ)/(w + α̃) and x += w·Δλ. λ sums a
// (sub)step's corrections, so the spring's pull does not grow with the number
// of passes: at rest under a force f the particle sits at at + compliance·f
// whatever the pass count, and it oscillates with ω = 1/√(m·compliance).
inline void pull(float &x, float target, float &lambda, float w, float alpha) {
    const float delta = (target - x - alpha * lambda) / (w + alpha);
    lambda += delta;
    x += w * delta;
}

// An immovable particle is never moved, by the contract; it already stays
// where it is, so a pin on it does nothing. Pass 0 starts a (sub)step, so the
// springs' multipliers start again from 0.
void project(tether_particles *p, void *items, uint32_t count, const tether_step *s) noexcept {
    Pin *pins = static_cast<Pin *>(items);
    const float per_dt2 = 1.0f / (s->dt * s->dt);
    for (uint32_t i = 0; i < count; ++i) {
        Pin &pin = pins[i];
        const float w = p->inv_mass[pin.p];
        if (!(w > 0.0f)) continue;
        if (pin.compliance == 0.0f) {
            p->x[pin.p] = pin.at[0];
            p->y[pin.p] = pin.at[1];
            p->z[pin.p] = pin.at[2];
            continue;
        }
        if (s->pass == 0)
            for (float &l : pin.lambda) l = 0.0f;
        const float alpha = pin.compliance * per_dt2;
        pull(p->x[pin.p], pin.at[0], pin.lambda[0], w, alpha);
        pull(p->y[pin.p], pin.at[1], pin.lambda[1], w, alpha);
        pull(p->z[pin.p], pin.at[2], pin.lambda[2], w, alpha);
    }
}

// The anchor as a dot; a particle pulled off it (by constraints projected
// after the pin) hangs from it by a line.
void draw(const tether_particles *p, const void *items, uint32_t count, const tether_draw *out) noexcept {
    constexpr uint32_t kColour = TETHER_RGBA(255, 160, 30, 255);
    const Pin *pins = static_cast<const Pin *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        const Pin &pin = pins[i];
        const float here[3] = {p->x[pin.p], p->y[pin.p], p->z[pin.p]};
        out->line(out->host, pin.at, pin.at, kColour);
        if (here[0] != pin.at[0] || here[1] != pin.at[1] || here[2] != pin.at[2])
            out->line(out->host, here, pin.at, kColour);
    }
}

constexpr tether_param kParams[] = {
    {"p", TETHER_PARTICLE, offsetof(Pin, p), TETHER_REQUIRED, 0, 0, 0, "the pinned particle"},
    {"at", TETHER_VEC3, offsetof(Pin, at), 0, TETHER_DERIVED, -1e30, 1e30,
     "where to hold it; default: where it is when the pin is added"},
    {"compliance", TETHER_NUMBER, offsetof(Pin, compliance), 0, 0, 0, 1e30,
     "m/N, 1/stiffness: 0 holds it exactly, > 0 pulls it toward at by a spring (XPBD)"},
};

constexpr tether_constraint_kind kPin = {
    .size = sizeof(tether_constraint_kind),
    .name = "pin",
    .doc = "holds a movable particle at a point, exactly or by a spring of the given compliance",
    .item_size = sizeof(Pin),
    .params = kParams,
    .param_count = std::size(kParams),
    .init = init,
    .project = project,
    .residual = nullptr,  // a distance in metres, not a relative error
    .draw = draw,
};

int register_pin(const tether_registry *r) { return r->constraint(r->host, &kPin); }

}  // namespace

TETHER_PLUGIN(register_pin)
