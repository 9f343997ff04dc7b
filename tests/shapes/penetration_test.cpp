// Depth and direction against the analytic answers. libccd itself (both
// methods) on polytopes: box–box shallow and deep, segment–box; then
// separation(), which the collider uses, on everything else: sphere–sphere,
// point–triangle (a sphere on a triangle), touching, deep, and degenerate
// shapes (flat, collinear, coincident points), with no NaN anywhere.
#include "geometry/penetration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace tether::shapes;

class Penetrate : public ::testing::TestWithParam<Method> {};
class Separate : public ::testing::TestWithParam<Method> {};

Eigen::Matrix3d rotation_z(double degrees) {
    return Eigen::AngleAxisd(degrees * M_PI / 180, Vec3::UnitZ()).toRotationMatrix();
}

void expect_unit_and_finite(const Vec3 &n, double value) {
    EXPECT_TRUE(n.allFinite());
    EXPECT_TRUE(std::isfinite(value));
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
}

// libccd's normal and depth, and a witness whose depth agrees and whose q
// lands a depth away from p along n.
void expect_penetration(const Hull &a, const Hull &b, Method m, const Vec3 &normal, double depth, double tol) {
    const auto pen = penetrate(a, b, m);
    ASSERT_TRUE(pen.has_value());
    expect_unit_and_finite(pen->normal, pen->depth);
    EXPECT_LT((pen->normal - normal).norm(), tol) << pen->normal.transpose();
    EXPECT_NEAR(pen->depth, depth, tol);
    const Witness w = witness(a, b, pen->normal);
    EXPECT_NEAR(w.depth, depth, tol);
    EXPECT_LT((w.q - w.p - w.depth * pen->normal).norm(), 1e-12);
}

// Within a margin of 1, so touching and separated pairs are reported too.
void expect_separation(const Hull &a, const Hull &b, Method m, const Vec3 &normal, double gap, double tol) {
    const auto s = separation(a, b, 1.0, m);
    ASSERT_TRUE(s.has_value());
    expect_unit_and_finite(s->normal, s->separation);
    EXPECT_LT((s->normal - normal).norm(), tol) << s->normal.transpose();
    EXPECT_NEAR(s->separation, gap, tol);
}

TEST_P(Penetrate, AxisAlignedBoxesOverlappingAlongX) {
    const auto ca = box_corners({0, 0, 0}, {1, 1, 1}), cb = box_corners({1.8, 0.1, 0}, {1, 1, 1});
    const Hull a(ca, 0), b(cb, 0);
    expect_penetration(a, b, GetParam(), {-1, 0, 0}, 0.2, 1e-9);
    // p is on a's face x = 1; q on b's face x = 0.8.
    const Witness w = witness(a, b, {-1, 0, 0});
    EXPECT_NEAR(w.p.x(), 1.0, 1e-15);
    EXPECT_NEAR(w.q.x(), 0.8, 1e-15);
}

// A box turned 45° about z rests its lower edge 0.05 deep in a's top face.
TEST_P(Penetrate, RotatedBoxEdgeShallowInAFace) {
    const double drop = 0.5 * std::sqrt(2.0);
    const auto ca = box_corners({0, 0, 0}, {1, 1, 1}), cb = box_corners({0.1, 1 + drop - 0.05, 0.2}, {0.5, 0.5, 0.5}, rotation_z(45));
    const Hull a(ca, 0), b(cb, 0);
    expect_penetration(b, a, GetParam(), {0, 1, 0}, 0.05, 1e-9);
    const Witness w = witness(b, a, {0, 1, 0});
    EXPECT_NEAR(w.p.y(), 0.95, 1e-12);  // the edge's depth
    EXPECT_NEAR(w.q.y(), 1.0, 1e-12);   // a's top face
}

// b sits 0.9 deep in a's top: the shortest way out is up (down takes 2.1,
// sideways 1.5). EPA finds it exactly; MPR, for a deep overlap, a direction
// within 25° and a depth within 0.1 (measured: 0.87, (0.30, 0.95, 0)).
TEST_P(Penetrate, DeepBoxInsideABox) {
    const auto ca = box_corners({0, 0, 0}, {1, 1, 1}), cb = box_corners({0, 0.6, 0}, {0.5, 0.5, 0.5});
    const Hull a(ca, 0), b(cb, 0);
    const auto pen = penetrate(b, a, GetParam());
    ASSERT_TRUE(pen.has_value());
    expect_unit_and_finite(pen->normal, pen->depth);
    const bool epa = GetParam() == Method::gjk_epa;
    EXPECT_NEAR(pen->depth, 0.9, epa ? 1e-9 : 0.1);
    EXPECT_GT(pen->normal.y(), epa ? 1 - 1e-12 : std::cos(25 * M_PI / 180));
    // Whatever the direction, the witness depth along it really separates them.
    EXPECT_GE(witness(b, a, pen->normal).depth, 0.9 - 1e-12);
}

TEST_P(Penetrate, HorizontalSegmentThroughTheTopOfABox) {
    const std::vector<Vec3> seg = {{-2, 0.9, 0.3}, {2, 0.9, 0.3}};
    const auto cb = box_corners({0, 0, 0}, {1, 1, 1});
    expect_penetration(Hull(seg, 0), Hull(cb, 0), GetParam(), {0, 1, 0}, 0.1, 1e-9);
}

TEST_P(Penetrate, SegmentPokingDownIntoABox) {
    const std::vector<Vec3> seg = {{0.3, 0.8, 0.2}, {0.3, 3, 0.2}};
    const auto cb = box_corners({0, 0, 0}, {1, 1, 1});
    const Hull a(seg, 0), b(cb, 0);
    expect_penetration(a, b, GetParam(), {0, 1, 0}, 0.2, 1e-9);
    EXPECT_NEAR(witness(a, b, {0, 1, 0}).p.y(), 0.8, 1e-15);  // the lower end
}

TEST_P(Penetrate, SeparatedShapesReportNothing) {
    const auto ca = box_corners({0, 0, 0}, {1, 1, 1}), cb = box_corners({2.5, 0, 0}, {1, 1, 1});
    EXPECT_FALSE(penetrate(Hull(ca, 0), Hull(cb, 0), GetParam()).has_value());
}

TEST_P(Separate, SpheresAlongTheLineOfCentres) {
    const std::vector<Vec3> ca = {{0, 0, 0}}, cb = {{0.9, 1.2, 0}};  // 1.5 apart
    expect_separation(Hull(ca, 1), Hull(cb, 1), GetParam(), -Vec3(0.6, 0.8, 0), -0.5, 1e-12);
}

TEST_P(Separate, TouchingSpheresHaveZeroGap) {
    const std::vector<Vec3> ca = {{0, 0, 0}}, cb = {{2, 0, 0}};
    expect_separation(Hull(ca, 1), Hull(cb, 1), GetParam(), {-1, 0, 0}, 0, 1e-12);
}

TEST_P(Separate, ConcentricSpheresOverlapByBothRadii) {
    const std::vector<Vec3> ca = {{0.3, 0.3, 0.3}}, cb = {{0.3, 0.3, 0.3}};
    const auto s = separation(Hull(ca, 0.5), Hull(cb, 0.25), 0.0, GetParam());
    ASSERT_TRUE(s.has_value());
    expect_unit_and_finite(s->normal, s->separation);
    EXPECT_NEAR(s->separation, -0.75, 1e-12);
}

TEST_P(Separate, SpheresFartherThanTheMarginAreNotReported) {
    const std::vector<Vec3> ca = {{0, 0, 0}}, cb = {{2.5, 0, 0}};
    EXPECT_FALSE(separation(Hull(ca, 1), Hull(cb, 1), 0.4, GetParam()).has_value());
    const auto s = separation(Hull(ca, 1), Hull(cb, 1), 0.6, GetParam());
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->separation, 0.5, 1e-12);
}

const std::vector<Vec3> kTriangle = {{-1, 0, -1}, {1, 0, -1}, {0, 0, 1}};

TEST_P(Separate, SphereJustIntoATriangle) {
    const std::vector<Vec3> point = {{0.1, 0.05, 0}};
    expect_separation(Hull(point, 0.1), Hull(kTriangle, 0), GetParam(), {0, 1, 0}, -0.05, 1e-12);
}

TEST_P(Separate, SphereTouchingATriangle) {
    const std::vector<Vec3> point = {{0.1, 0.1, 0}};
    expect_separation(Hull(point, 0.1), Hull(kTriangle, 0), GetParam(), {0, 1, 0}, 0, 1e-12);
}

// Beside the triangle the nearest feature is its edge z = −1.
TEST_P(Separate, SphereBesideATrianglesEdge) {
    const std::vector<Vec3> point = {{0.2, 0.06, -1.08}};
    expect_separation(Hull(point, 0.1), Hull(kTriangle, 0), GetParam(), Vec3(0, 0.6, -0.8), 0.0, 1e-12);
}

// A shape whose core lies in the triangle's plane y = 0: either face is as
// near, so the normal is ±y, and the overlap is the radius.
void expect_out_of_the_plane(const Hull &a, Method m, double gap) {
    const auto s = separation(a, Hull(kTriangle, 0), 0.0, m);
    ASSERT_TRUE(s.has_value());
    expect_unit_and_finite(s->normal, s->separation);
    EXPECT_NEAR(std::abs(s->normal.y()), 1.0, 1e-12);
    EXPECT_NEAR(s->separation, gap, 1e-12);
}

TEST_P(Separate, SphereCentredInATrianglesPlane) {
    const std::vector<Vec3> point = {{0.1, 0, 0}};
    expect_out_of_the_plane(Hull(point, 0.1), GetParam(), -0.1);
}

// A bare point exactly on a triangle: cores touch, nothing has volume.
TEST_P(Separate, PointOnATriangle) {
    const std::vector<Vec3> point = {{0.1, 0, 0}};
    const auto s = separation(Hull(point, 0), Hull(kTriangle, 0), 0.0, GetParam());
    ASSERT_TRUE(s.has_value());
    expect_unit_and_finite(s->normal, s->separation);
    EXPECT_NEAR(s->separation, 0, 1e-12);
}

// A triangle whose corners are collinear is a segment; a sphere above its
// middle is pushed straight off it.
TEST_P(Separate, SphereOnACollinearTriangle) {
    const std::vector<Vec3> flat = {{-1, 0, 0}, {0, 0, 0}, {1, 0, 0}}, point = {{0.2, 0.05, 0}};
    expect_separation(Hull(point, 0.1), Hull(flat, 0), GetParam(), {0, 1, 0}, -0.05, 1e-12);
}

// A box of zero height (four coplanar corners) is a square.
TEST_P(Separate, SphereOnAFlatBox) {
    const auto flat = box_corners({0, 0, 0}, {1, 0, 1});
    const std::vector<Vec3> point = {{0.3, 0.08, 0.1}};
    expect_separation(Hull(point, 0.1), Hull(flat, 0), GetParam(), {0, 1, 0}, -0.02, 1e-12);
}

// Three coincident points are one point.
TEST_P(Separate, SphereOnCoincidentPoints) {
    const std::vector<Vec3> same = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, point = {{0.05, 0, 0}};
    expect_separation(Hull(point, 0.1), Hull(same, 0), GetParam(), {1, 0, 0}, -0.05, 1e-12);
}

// A level stick lying in a triangle's plane, across it.
TEST_P(Separate, StickLyingInATrianglesPlane) {
    const std::vector<Vec3> stick = {{-2, 0, 0.2}, {2, 0, 0.2}};
    expect_out_of_the_plane(Hull(stick, 0.02), GetParam(), -0.02);
}

// A tetrahedron standing on a box with a vertex exactly on its top face: the
// cores touch, libccd gives depth 0 with no direction (MPR) or an arbitrary
// one (EPA); the answer is the face's normal, gap 0. (A resting body's start
// of step, every step.)
TEST_P(Separate, VertexExactlyOnAFace) {
    const double s = 0.3 / std::sqrt(8.0);
    const std::vector<Vec3> tetra = {{0.5 + s, 2 * s, 0.05 + s}, {0.5 + s, 0, 0.05 - s}, {0.5 - s, 2 * s, 0.05 - s}, {0.5 - s, 0, 0.05 + s}};
    const auto box = box_corners({0, -0.5, 0}, {4, 0.5, 4});
    const auto sep = separation(Hull(tetra, 0), Hull(box, 0), 0.003, GetParam());
    ASSERT_TRUE(sep.has_value());
    expect_unit_and_finite(sep->normal, sep->separation);
    EXPECT_GT(sep->normal.y(), 1 - 1e-9);
    EXPECT_NEAR(sep->separation, 0, 2e-6);  // EPA on the grown shape: 1e-6
}

// Overlapping polytope cores: libccd's depth, with the radii added.
TEST_P(Separate, RoundedBoxesOverlappingAddTheirRadii) {
    const auto ca = box_corners({0, 0, 0}, {1, 1, 1}), cb = box_corners({1.8, 0.1, 0}, {1, 1, 1});
    expect_separation(Hull(ca, 0.05), Hull(cb, 0.05), GetParam(), {-1, 0, 0}, -0.3, 1e-9);
}

TEST_P(Separate, SeparatedBoxesReportTheirGap) {
    const auto ca = box_corners({0, 0, 0}, {1, 1, 1}), cb = box_corners({2.5, 0.3, 0}, {1, 1, 1});
    EXPECT_FALSE(separation(Hull(ca, 0), Hull(cb, 0), 0.4, GetParam()).has_value());
    expect_separation(Hull(ca, 0), Hull(cb, 0), GetParam(), {-1, 0, 0}, 0.5, 1e-12);
}

const auto kNames = [](const auto &info) { return info.param == Method::mpr ? "mpr" : "gjk_epa"; };
INSTANTIATE_TEST_SUITE_P(Methods, Penetrate, ::testing::Values(Method::mpr, Method::gjk_epa), kNames);
INSTANTIATE_TEST_SUITE_P(Methods, Separate, ::testing::Values(Method::mpr, Method::gjk_epa), kNames);

TEST(Hull, SupportAddsTheRadiusAlongTheDirection) {
    const std::vector<Vec3> seg = {{0, 0, 0}, {2, 0, 0}};
    const Hull capsule(seg, 0.5);
    EXPECT_LT((capsule.support({1, 1, 0}) - Vec3(2 + 0.5 / std::sqrt(2.0), 0.5 / std::sqrt(2.0), 0)).norm(), 1e-15);
    EXPECT_EQ(capsule.support_vertex({-1, 0, 0}), 0u);
    const Aabb box = capsule.bounds();
    EXPECT_EQ(box.min, Vec3(-0.5, -0.5, -0.5));
    EXPECT_EQ(box.max, Vec3(2.5, 0.5, 0.5));
}

}  // namespace
