#pragma once
// Barycentric weights: x = Σ cᵢ pᵢ with Σ cᵢ = 1 over a simplex of 1–4 points
// (a point, segment, triangle or tetrahedron). For a tetrahedron this is the
// seed's 4×4 system [p₁ p₂ p₃ p₄; 1 1 1 1]·c = [x; 1]; for fewer points it is
// solved in the least-squares sense over the edges pᵢ − p₁, so a point off a
// segment's line or a triangle's plane gets the weights of its projection and
// the distance it is off.
#include "geometry/aabb.h"

#include <array>
#include <span>

namespace tether::shapes {

struct Barycentric {
    std::array<double, 4> weight{};  // the first simplex.size() are used
    double off = 0;                  // distance from x to the simplex's line, plane or space
    bool degenerate = false;         // points coincide, or are collinear or coplanar where they must not be
};

Barycentric barycentric(std::span<const Vec3> simplex, const Vec3 &x);

}  // namespace tether::shapes
