#pragma once
// The limits plugin's kinds: inequality constraints, each projected only
// while it is violated. distance_limits.cpp: a distance kept within bounds;
// angle_limits.cpp: the bend between two bones kept within bounds.
#include <tether/plugin.h>

namespace limits {

// A kind of this plugin: every one has init, project and residual.
constexpr tether_constraint_kind kind(const char *name, const char *doc, uint32_t item_size,
                                      const tether_param *params, uint32_t param_count, tether_init_fn init,
                                      decltype(tether_constraint_kind::project) project,
                                      decltype(tether_constraint_kind::residual) residual) {
    return {.size = sizeof(tether_constraint_kind),
            .name = name,
            .doc = doc,
            .item_size = item_size,
            .params = params,
            .param_count = param_count,
            .init = init,
            .project = project,
            .residual = residual};
}

constexpr tether_constraint_kind with_counters(tether_constraint_kind k, const char *const *names,
                                               decltype(tether_constraint_kind::counters) counters) {
    k.counter_names = names;
    k.counters = counters;
    return k;
}

extern const tether_constraint_kind min_distance;
extern const tether_constraint_kind max_distance;
extern const tether_constraint_kind distance_range;
extern const tether_constraint_kind angle_limit;
extern const tether_constraint_kind hinge_limit;

}  // namespace limits
