#pragma once
// Axis-aligned bounding boxes: what the broad phases sort and test.
#include <Eigen/Core>

#include <algorithm>
#include <limits>

namespace tether::shapes {

using Vec3 = Eigen::Vector3d;

struct Aabb {
    Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());

    void grow(const Vec3 &p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    void grow(const Aabb &b) {
        min = min.cwiseMin(b.min);
        max = max.cwiseMax(b.max);
    }
    Aabb inflated(double by) const { return {min.array() - by, max.array() + by}; }
    Vec3 center() const { return 0.5 * (min + max); }
    // Length of the diagonal: the size that tolerances scale with.
    double size() const { return (max - min).norm(); }
    // Touching boxes overlap: a contact at distance zero must not be missed.
    bool overlaps(const Aabb &b) const {
        return (min.array() <= b.max.array()).all() && (b.min.array() <= max.array()).all();
    }
};

}  // namespace tether::shapes
