#pragma once
// The one convex shape: the convex hull of a few vertices grown by a radius,
// in libccd's support-mapping form. It spans every shape the collision code
// needs without a type switch: a point, segment, triangle, tetrahedron, box
// (its 8 corners) or point cloud is a hull of 1, 2, 3, 4, 8 or n vertices with
// radius 0; a sphere is one vertex and a capsule two, with a radius. The hull
// is never built: support() takes the farthest vertex, so any set of points
// will do (repeated, collinear or coplanar ones included).
#include "geometry/aabb.h"

#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <span>

namespace tether::shapes {

struct Hull {
    std::span<const Vec3> vertices;  // at least one; not owned
    double radius = 0;
    Vec3 center = Vec3::Zero();      // an interior point (the vertices' mean), for MPR

    Hull() = default;
    Hull(std::span<const Vec3> v, double r);

    // The vertex farthest along d (the first on ties, so results do not depend
    // on rounding noise between equal vertices).
    uint32_t support_vertex(const Vec3 &d) const;
    // The hull's farthest point along d: that vertex plus radius·d/|d|.
    Vec3 support(const Vec3 &d) const;
    Aabb bounds() const;
};

// The 8 corners of a box of half extents `half`, rotated, centred at `center`:
// corner k takes +half on axis i when bit i of k is set.
std::array<Vec3, 8> box_corners(const Vec3 &center, const Vec3 &half,
                                const Eigen::Matrix3d &rotation = Eigen::Matrix3d::Identity());

}  // namespace tether::shapes
