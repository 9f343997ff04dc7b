// pin: holds a particle at a point — the seed's m_x[0] = Vector3(0,0,0),
// applied in every relaxation pass so the other constraints pull against it.
#include <tether/plugin.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>

namespace {

struct Pin {
    uint32_t p;   // the pinned particle
    float at[3];  // where it is held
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
    return 0;
}

// An immovable particle is never moved, by the contract; it already stays
// where it is, so a pin on it does nothing.
void project(tether_particles *p, void *items, uint32_t count, const tether_step *) noexcept {
    const Pin *pins = static_cast<const Pin *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        const Pin &pin = pins[i];
        if (p->inv_mass[pin.p] > 0.0f) {
            p->x[pin.p] = pin.at[0];
            p->y[pin.p] = pin.at[1];
            p->z[pin.p] = pin.at[2];
        }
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
};

constexpr tether_constraint_kind kPin = {
    .size = sizeof(tether_constraint_kind),
    .name = "pin",
    .doc = "holds a movable particle at a fixed point",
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
