#include "core/particles.h"

namespace tether {

uint32_t Particles::add(float x_, float y_, float z_, float inverse_mass) {
    const uint32_t index = size();
    x.push_back(x_), y.push_back(y_), z.push_back(z_);
    px.push_back(x_), py.push_back(y_), pz.push_back(z_);
    ax.push_back(0), ay.push_back(0), az.push_back(0);
    inv_mass.push_back(inverse_mass);
    return index;
}

tether_particles Particles::view() {
    return {size(),       x.data(),  y.data(),  z.data(),  px.data(), py.data(),
            pz.data(),    ax.data(), ay.data(), az.data(), inv_mass.data()};
}

}  // namespace tether
