// limits: inequality constraints — distances kept within bounds (a stick
// that only pushes, a rope that only pulls, a range) and the bend at a joint
// kept within an angle range — for joint limits of articulated bodies.
#include "limits.h"

#include <initializer_list>

namespace {

int register_limits(const tether_registry *r) {
    for (const tether_constraint_kind *k : {&limits::min_distance, &limits::max_distance, &limits::distance_range,
                                            &limits::angle_limit, &limits::hinge_limit})
        if (r->constraint(r->host, k) != 0) return 1;
    return 0;
}

}  // namespace

TETHER_PLUGIN(register_limits)
