// verlet: position Verlet, the integrator of Jakobsen's paper. Velocity is
// implicit in x − x*, so constraints that move x change it for free.
#include <tether/plugin.h>

#include <cstddef>
#include <iterator>

namespace {

struct Settings {
    float damping;  // fraction of the implicit velocity removed per step
};

// x' = x + (x − x*)(1 − damping) + (g + a)·dt², then x* ← x, along one axis.
// For constant acceleration this is exact at the steps: x(t+dt) − 2x(t) +
// x(t−dt) = g·dt² holds for every quadratic, so only the start x* and float
// rounding can put it off. Every particle is computed and an immovable one is
// selected back, so the loop has no branch and vectorises (one axis per call:
// GCC honours restrict on these parameters, but did not vectorise the same
// loop over ten restrict locals). x* ← x for all: an immovable particle ends
// with x* = x, i.e. at rest.
void advance_axis(uint32_t n, float *__restrict x, float *__restrict px,
                  const float *__restrict a, const float *__restrict inv_mass, float g,
                  float keep, float dt2) noexcept {
    for (uint32_t i = 0; i < n; ++i) {
        const float xi = x[i];
        const float next = xi + (xi - px[i]) * keep + (g + a[i]) * dt2;
        px[i] = xi;
        x[i] = inv_mass[i] > 0.0f ? next : xi;
    }
}

void step(const tether_host *host, tether_world *w, tether_particles *p, const void *settings,
          const tether_step *s) noexcept {
    const float keep = 1.0f - static_cast<const Settings *>(settings)->damping;
    const float dt2 = s->dt * s->dt;
    advance_axis(p->count, p->x, p->px, p->ax, p->inv_mass, s->gravity[0], keep, dt2);
    advance_axis(p->count, p->y, p->py, p->ay, p->inv_mass, s->gravity[1], keep, dt2);
    advance_axis(p->count, p->z, p->pz, p->az, p->inv_mass, s->gravity[2], keep, dt2);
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
