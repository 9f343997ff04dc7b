#include "geometry/barycentric.h"

#include <Eigen/LU>

namespace tether::shapes {

namespace {

// Below this, relative to the points' spread, a simplex has lost a dimension:
// a tetrahedron a billionth as thick as it is long is flat, and its weights
// would be noise.
constexpr double kFlat = 1e-9;

// The seed's system for a tetrahedron, solved as it stands.
void tetrahedron(std::span<const Vec3> s, const Vec3 &x, Barycentric *b) {
    Eigen::Matrix4d m;
    for (int k = 0; k < 4; ++k) m.col(k) << s[k], 1.0;
    Eigen::FullPivLU<Eigen::Matrix4d> lu(m);
    lu.setThreshold(kFlat);
    if (lu.rank() < 4) {
        b->degenerate = true;
        return;
    }
    const Eigen::Vector4d c = lu.solve(Eigen::Vector4d(x.x(), x.y(), x.z(), 1.0));
    // Σ c = 1 to rounding only; make it exact by putting the rest on c₁.
    b->weight = {1 - c[1] - c[2] - c[3], c[1], c[2], c[3]};
    b->off = 0;
}

// A segment (K = 1) or triangle (K = 2): least squares over the edges from
// the first point, so Σ c = 1 exactly and x off the line or plane gets its
// projection's weights.
template <int K>
void lower(std::span<const Vec3> s, const Vec3 &x, Barycentric *b) {
    Eigen::Matrix<double, 3, K> edges;
    for (int k = 0; k < K; ++k) edges.col(k) = s[k + 1] - s[0];
    const Eigen::Matrix<double, K, K> gram = edges.transpose() * edges;
    Eigen::FullPivLU<Eigen::Matrix<double, K, K>> lu(gram);
    // The Gram matrix squares lengths, so its threshold is the square.
    lu.setThreshold(kFlat * kFlat);
    if (lu.rank() < K) {
        b->degenerate = true;
        return;
    }
    const Vec3 rhs = x - s[0];
    const Eigen::Matrix<double, K, 1> c = lu.solve(edges.transpose() * rhs);
    b->weight[0] = 1 - c.sum();
    for (int k = 0; k < K; ++k) b->weight[k + 1] = c[k];
    b->off = (edges * c - rhs).norm();
}

}  // namespace

Barycentric barycentric(std::span<const Vec3> simplex, const Vec3 &x) {
    Barycentric b;
    b.weight[0] = 1;
    switch (simplex.size()) {
    case 1: b.off = (x - simplex[0]).norm(); break;
    case 2: lower<1>(simplex, x, &b); break;
    case 3: lower<2>(simplex, x, &b); break;
    case 4: tetrahedron(simplex, x, &b); break;
    default: b.degenerate = true;
    }
    return b;
}

}  // namespace tether::shapes
