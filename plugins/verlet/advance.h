#pragma once
// The Verlet position update, shared by the verlet and xpbd integrators.
#include <tether/plugin.h>

namespace tether_verlet {

// x' = x + (x − x*)·keep + (g + a)·dt², then x* ← x, along one axis.
// For constant acceleration this is exact at the steps: x(t+dt) − 2x(t) +
// x(t−dt) = g·dt² holds for every quadratic, so only the start x* and float
// rounding can put it off. Every particle is computed and an immovable one is
// selected back, so the loop has no branch and vectorises (one axis per call:
// GCC honours restrict on these parameters, but did not vectorise the same
// loop over ten restrict locals). x* ← x for all: an immovable particle ends
// with x* = x, i.e. at rest.
inline void advance_axis(uint32_t n, float *__restrict x, float *__restrict px, const float *__restrict a,
                         const float *__restrict inv_mass, float g, float keep, float dt2) noexcept {
    for (uint32_t i = 0; i < n; ++i) {
        const float xi = x[i];
        const float next = xi + (xi - px[i]) * keep + (g + a[i]) * dt2;
        px[i] = xi;
        x[i] = inv_mass[i] > 0.0f ? next : xi;
    }
}

inline void advance(tether_particles *p, const float gravity[3], float keep, float dt2) noexcept {
    advance_axis(p->count, p->x, p->px, p->ax, p->inv_mass, gravity[0], keep, dt2);
    advance_axis(p->count, p->y, p->py, p->ay, p->inv_mass, gravity[1], keep, dt2);
    advance_axis(p->count, p->z, p->pz, p->az, p->inv_mass, gravity[2], keep, dt2);
}

}  // namespace tether_verlet
