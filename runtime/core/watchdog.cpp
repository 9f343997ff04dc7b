#include "core/watchdog.h"

#include <algorithm>
#include <cmath>

namespace tether {

void Watchdog::arm(const Particles &p, const float gravity[3], double dt) {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    double mass = 0, kinetic = 0;
    for (uint32_t i = 0; i < p.size(); ++i) {
        const double xs[3] = {p.x[i], p.y[i], p.z[i]};
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], xs[k]), hi[k] = std::max(hi[k], xs[k]);
        if (p.inv_mass[i] == 0) continue;
        const double m = 1.0 / p.inv_mass[i];
        const double vx = (p.x[i] - p.px[i]) / dt, vy = (p.y[i] - p.py[i]) / dt, vz = (p.z[i] - p.pz[i]) / dt;
        mass += m;
        kinetic += 0.5 * m * (vx * vx + vy * vy + vz * vz);
    }
    const double size = p.size() ? std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                             (hi[2] - lo[2]) * (hi[2] - lo[2]))
                                 : 0;
    const double g = std::sqrt(double(gravity[0]) * gravity[0] + double(gravity[1]) * gravity[1] +
                               double(gravity[2]) * gravity[2]);
    // Gravity acting over at least a metre (a scene of one particle has no size).
    energy_scale_ = kinetic + mass * g * std::max(size, 1.0) + 1e-6;
    armed_ = true;
}

bool Watchdog::check(const Particles &p, double dt, uint64_t step, Divergence *out) const {
    const uint32_t n = p.size();
    const float *x = p.x.data(), *y = p.y.data(), *z = p.z.data();
    const float *px = p.px.data(), *py = p.py.data(), *pz = p.pz.data(), *w = p.inv_mass.data();
    // Branch-free float sums in SIMD lanes first (a NaN or inf anywhere makes
    // the position sum non-finite); the slow search below runs only on a trip.
    float position_sum = 0, twice_kinetic = 0;
#pragma omp simd reduction(+ : position_sum, twice_kinetic)
    for (uint32_t i = 0; i < n; ++i) {
        position_sum += x[i] + y[i] + z[i];
        const float dx = x[i] - px[i], dy = y[i] - py[i], dz = z[i] - pz[i];
        // Mass without a branch, so the loop vectorises: 0 for immovable (w = 0).
        const float m = float(w[i] > 0) * (1.0f / std::max(w[i], 1e-30f));
        twice_kinetic += m * (dx * dx + dy * dy + dz * dz);
    }
    const double kinetic = 0.5 * double(twice_kinetic) / (dt * dt);
    const bool finite = std::isfinite(position_sum) && std::isfinite(kinetic);
    if (finite && kinetic <= kRunawayFactor * energy_scale_) return true;

    Divergence d;
    d.step = step;
    d.kinetic_energy = kinetic;
    d.energy_scale = energy_scale_;
    double worst = -1;
    for (uint32_t i = 0; i < n; ++i) {
        const bool bad = !(std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(z[i]));
        const double dx = double(x[i]) - px[i], dy = double(y[i]) - py[i], dz = double(z[i]) - pz[i];
        const double score = bad ? INFINITY : (w[i] > 0 ? (dx * dx + dy * dy + dz * dz) / w[i] : 0);
        if (score > worst) worst = score, d.particle = i;
    }
    d.reason = finite ? "runaway kinetic energy" : "positions are not finite";
    *out = d;
    return false;
}

}  // namespace tether
