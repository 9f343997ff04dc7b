#pragma once
// Particle state as structure of arrays: each field contiguous, so the
// integrator and every constraint kernel stream through memory.
#include <tether/plugin.h>

#include <cstdint>
#include <vector>

namespace tether {

struct Particles {
    std::vector<float> x, y, z;
    std::vector<float> px, py, pz;
    std::vector<float> ax, ay, az;
    std::vector<float> inv_mass;

    uint32_t size() const { return static_cast<uint32_t>(x.size()); }

    uint32_t add(float px_, float py_, float pz_, float inverse_mass);

    // Pointers into the arrays; valid until the next add().
    tether_particles view();
};

}  // namespace tether
