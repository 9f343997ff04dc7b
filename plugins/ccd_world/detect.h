#pragma once
// One step's collision detection: which bodies may touch (a tree over the
// static world, sweep-and-prune among moving bodies), how (separation and
// contact points from the shapes library, at the step's start), and the
// contacts the host then projects in every relaxation pass.
#include "bodies.h"

namespace ccd_world {

void detect(const tether_particles &p, State &s, const tether_contacts &out);

}  // namespace ccd_world
