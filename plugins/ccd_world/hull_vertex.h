#pragma once
// The item record of the `hull_vertex` kind: one vertex of a body's collision
// hull, a fixed blend Σ cᵢxᵢ of up to four particles. Vertices sharing a body
// number make one convex hull; a body whose particles are all immovable is
// part of the static world.
#include <tether/plugin.h>

#include <cstdint>

namespace ccd_world {

struct HullVertex {
    uint32_t particle[4];  // a, b, c, d; repeat one for a vertex on fewer particles
    float weight[4];       // wa .. wd: cᵢ, summing to 1; derived from `at` when that is given
    float at[3];           // where the vertex is when added (its weights are then derived); NaN after
    float body;            // whole number: the hull this vertex belongs to
    float radius;          // the hull is grown by this (a sphere, a capsule, a cloth's thickness)
    float friction_static, friction_kinetic;
    float family;          // whole number: bodies of one non-zero family never collide with each other
    uint32_t epa;          // 1: GJK+EPA for this body's overlaps; 0: MPR
};

extern const tether_param kParams[];
extern const uint32_t kParamCount;

// Checks a record and derives its weights from `at`.
int init(const tether_particles *p, void *item, char *err, size_t err_size) noexcept;

}  // namespace ccd_world
