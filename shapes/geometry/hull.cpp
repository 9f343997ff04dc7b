#include "geometry/hull.h"

namespace tether::shapes {

Hull::Hull(std::span<const Vec3> v, double r) : vertices(v), radius(r) {
    for (const Vec3 &p : v) center += p;
    center /= double(v.size());
}

uint32_t Hull::support_vertex(const Vec3 &d) const {
    uint32_t best = 0;
    double best_dot = vertices[0].dot(d);
    for (uint32_t k = 1; k < vertices.size(); ++k) {
        const double s = vertices[k].dot(d);
        if (s > best_dot) best_dot = s, best = k;
    }
    return best;
}

Vec3 Hull::support(const Vec3 &d) const {
    const Vec3 &v = vertices[support_vertex(d)];
    const double len = d.norm();
    return radius > 0 && len > 0 ? Vec3(v + (radius / len) * d) : v;
}

Aabb Hull::bounds() const {
    Aabb box;
    for (const Vec3 &p : vertices) box.grow(p);
    return box.inflated(radius);
}

std::array<Vec3, 8> box_corners(const Vec3 &center, const Vec3 &half, const Eigen::Matrix3d &rotation) {
    std::array<Vec3, 8> corners;
    for (int k = 0; k < 8; ++k) {
        const Vec3 local((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(), (k & 4) ? half.z() : -half.z());
        corners[k] = center + rotation * local;
    }
    return corners;
}

}  // namespace tether::shapes
