// verlet: position Verlet, the integrator of Jakobsen's paper. Velocity is
// implicit in x − x*, so constraints that move x change it for free.
#include "advance.h"

#include <tether/plugin.h>

#include <cstddef>
#include <iterator>

namespace {

struct Settings {
    float damping;  // fraction of the implicit velocity removed per step
};

void step(const tether_host *host, tether_world *w, tether_particles *p, const void *settings,
          const tether_step *s) noexcept {
    const float keep = 1.0f - static_cast<const Settings *>(settings)->damping;
    const float dt2 = s->dt * s->dt;
    tether_verlet::advance(p, s->gravity, keep, dt2);
    host->detect(w, s);
    host->relax(w, s);
}

constexpr tether_param kParams[] = {
    {"damping", TETHER_NUMBER, offsetof(Settings, damping), 0, 0, 0, 1,
     "fraction of the velocity removed each step: 0 keeps it, 1 leaves only (g + a) dt^2"},
};

constexpr tether_integrator_kind kVerlet = {
    .size = sizeof(tether_integrator_kind),
    .name = "verlet",
    .doc = "position Verlet: x' = x + (x - x*)(1 - damping) + (g + a) dt^2, then detect and relax",
    .settings_size = sizeof(Settings),
    .params = kParams,
    .param_count = std::size(kParams),
    .init = nullptr,
    .step = step,
};

int register_verlet(const tether_registry *r) { return r->integrator(r->host, &kVerlet); }

}  // namespace

TETHER_PLUGIN(register_verlet)
