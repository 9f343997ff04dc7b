// xpbd: "small steps" (Macklin et al. 2019): the step is cut into substeps,
// each a Verlet update followed by collision detection and few (by default
// one) relaxation passes. Compliant constraints (a stick's `compliance`) then
// have a stiffness independent of the iteration count and time step, and
// stiff ones converge far better than by more passes at the same cost.
#include "../verlet/advance.h"

#include <tether/plugin.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>

namespace {

struct Settings {
    float substeps;
    float passes;      // relaxation passes per substep
    float damping;     // fraction of the velocity removed per whole step
};

int init(const tether_particles *, void *item, char *err, size_t err_size) noexcept {
    const Settings &s = *static_cast<const Settings *>(item);
    for (const auto &[name, v] : {std::pair{"substeps", s.substeps}, std::pair{"passes", s.passes}})
        if (v != std::floor(v)) {
            std::snprintf(err, err_size, "xpbd: %s = %g: must be a whole number", name, double(v));
            return 1;
        }
    return 0;
}

// Between steps x* is one whole step behind (the world's velocity is
// (x − x*)/dt); within them one substep behind. Rescaling the difference keeps
// the velocity, so stats and the next step see what Verlet would.
void rescale_previous(tether_particles *p, float factor) noexcept {
    for (float *x : {p->x, p->y, p->z}) {
        float *px = x == p->x ? p->px : x == p->y ? p->py : p->pz;
        for (uint32_t i = 0; i < p->count; ++i) px[i] = x[i] - (x[i] - px[i]) * factor;
    }
}

void step(const tether_host *host, tether_world *w, tether_particles *p, const void *settings,
          const tether_step *s) noexcept {
    const Settings &set = *static_cast<const Settings *>(settings);
    const uint32_t n = uint32_t(set.substeps);
    tether_step sub = *s;
    sub.dt = s->dt / float(n);
    sub.passes = uint32_t(set.passes);
    const float keep = std::pow(1.0f - set.damping, 1.0f / float(n));
    rescale_previous(p, 1.0f / float(n));
    for (uint32_t k = 0; k < n; ++k) {
        tether_verlet::advance(p, s->gravity, keep, sub.dt * sub.dt);
        host->detect(w, &sub);
        host->relax(w, &sub);
    }
    rescale_previous(p, float(n));
}

constexpr tether_param kParams[] = {
    {"substeps", TETHER_NUMBER, offsetof(Settings, substeps), 0, 8, 1, 10000,
     "substeps per step, each with its own detection and relaxation (a whole number)"},
    {"passes", TETHER_NUMBER, offsetof(Settings, passes), 0, 1, 1, 10000,
     "relaxation passes per substep (a whole number), in place of the world's iterations"},
    {"damping", TETHER_NUMBER, offsetof(Settings, damping), 0, 0, 0, 1,
     "fraction of the velocity removed per step, spread over its substeps"},
};

constexpr tether_integrator_kind kXpbd = {
    .size = sizeof(tether_integrator_kind),
    .name = "xpbd",
    .doc = "substepped Verlet with few passes per substep (XPBD small steps); compliance-aware",
    .settings_size = sizeof(Settings),
    .params = kParams,
    .param_count = std::size(kParams),
    .init = init,
    .step = step,
};

int register_xpbd(const tether_registry *r) { return r->integrator(r->host, &kXpbd); }

}  // namespace

TETHER_PLUGIN(register_xpbd)
