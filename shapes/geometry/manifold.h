#pragma once
// Contact points between two hulls that touch along a known normal n (the
// direction that moves a out of b): up to four points, each written on both
// hulls as blends of at most three of their vertices, so a caller can spread a
// correction over whatever the vertices are made of (the seed's p = Σ cᵢxᵢ).
//
// Each hull's touching feature is the set of its vertices within `band` of its
// extreme plane along n (a vertex, an edge, a face, or a band of near-coplanar
// vertices). Both features are projected onto the plane ⊥ n and made convex;
// the patch where they overlap is found by clipping one against the other, and
// its corners become the contact points: a box resting on a face gets its four
// corners, a stick across an edge the point where it crosses, and a stick
// falling across a bump the point above the bump's top (a quarter along it,
// in the seed's Figure 4b). Where the projections miss each other (rounding on
// touching edges) the two nearest points are used, so a penetrating pair always
// yields at least one point.
#include "geometry/hull.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tether::shapes {

struct FeaturePoint {
    uint32_t count = 0;              // vertices blended, 1..3
    std::array<uint32_t, 3> vertex{};
    std::array<double, 3> weight{};  // ≥ 0, summing to 1
};

struct ContactPoint {
    FeaturePoint a, b;
    Vec3 on_a, on_b;    // the blends of the vertices (radii not added)
    double separation;  // n·(on_a − on_b) − r_a − r_b; negative where they overlap
};

struct Manifold {
    Vec3 normal = Vec3::UnitZ();
    uint32_t count = 0;
    std::array<ContactPoint, 4> point;
};

class ManifoldBuilder {
public:
    // Sizes the scratch space for hulls of up to `max_vertices` vertices, so
    // that build() does not allocate.
    void reserve(size_t max_vertices);

    void build(const Hull &a, const Hull &b, const Vec3 &n, double band_a, double band_b, Manifold *out);

    struct Point2 {
        double x, y;
        uint32_t vertex;  // index in its hull, for feature points
    };

private:
    std::vector<Point2> feature_a_, feature_b_, patch_, scratch_;
};

}  // namespace tether::shapes
