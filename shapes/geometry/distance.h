#pragma once
// Distance between the cores of two hulls (their vertices' convex hulls, radii
// left out) by GJK, with the closest points. libccd 2.1 has no distance query,
// and speculative contacts need one: a pair a step's motion apart must be
// found before it overlaps. Radii are added by the caller, exactly, which is
// also what keeps spheres, capsules and inflated shapes accurate (libccd's
// MPR and EPA are not, on curved shapes: see penetration.h).
#include "geometry/hull.h"

namespace tether::shapes {

struct Distance {
    bool overlap = false;  // the cores intersect or touch; nothing else is meaningful
    double distance = 0;
    Vec3 on_a, on_b;       // closest points of the cores; n = (on_a − on_b)/distance moves a away from b
};

// `shift` moves a's core before measuring (on_a is then on the moved core).
Distance core_distance(const Hull &a, const Hull &b, const Vec3 &shift = Vec3::Zero());

}  // namespace tether::shapes
