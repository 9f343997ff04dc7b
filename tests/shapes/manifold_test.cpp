// Contact points along a normal: where they are, and how each is written as a
// blend of the two hulls' vertices (the weights the seed spreads a correction
// by).
#include "geometry/manifold.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace {

using namespace tether::shapes;

Manifold build(const Hull &a, const Hull &b, const Vec3 &n, double band = 1e-3) {
    ManifoldBuilder builder;
    builder.reserve(std::max(a.vertices.size(), b.vertices.size()));
    Manifold m;
    builder.build(a, b, n, band, band, &m);
    return m;
}

double weight_of(const FeaturePoint &f, uint32_t vertex) {
    for (uint32_t k = 0; k < f.count; ++k)
        if (f.vertex[k] == vertex) return f.weight[k];
    return 0;
}

// A unit box resting 0.01 deep on a large slab: its four bottom corners, each
// exactly one of its vertices.
TEST(Manifold, BoxOnASlabTouchesAtItsFourBottomCorners) {
    const auto box = box_corners({0.3, 0.49, -0.2}, {0.5, 0.5, 0.5}), slab = box_corners({0, -1, 0}, {10, 1, 10});
    const Manifold m = build(Hull(box, 0), Hull(slab, 0), {0, 1, 0});
    ASSERT_EQ(m.count, 4u);
    std::vector<uint32_t> corners;
    for (uint32_t k = 0; k < m.count; ++k) {
        const ContactPoint &c = m.point[k];
        ASSERT_EQ(c.a.count, 1u);
        EXPECT_EQ(c.a.weight[0], 1.0);
        corners.push_back(c.a.vertex[0]);
        EXPECT_NEAR(c.separation, -0.01, 1e-12);
        EXPECT_NEAR(c.on_b.y(), 0.0, 1e-12);  // on the slab's top face
        EXPECT_NEAR(c.on_b.x(), c.on_a.x(), 1e-12);
    }
    std::sort(corners.begin(), corners.end());
    EXPECT_EQ(corners, (std::vector<uint32_t>{0, 1, 4, 5}));  // the corners with bit 1 (y) clear
}

// The seed's Figure 4b: a level stick over a bump whose top is a quarter of
// the way from x1 to x2. One point, p = 0.75·x1 + 0.25·x2.
TEST(Manifold, StickAcrossABumpTouchesAQuarterAlong) {
    const std::vector<Vec3> stick = {{-0.25, 0.1, 0}, {0.75, 0.1, 0}};
    const std::vector<Vec3> bump = {{0, 0.12, 0}, {-0.3, -0.2, -0.3}, {0.3, -0.2, -0.3}, {0, -0.2, 0.3}};
    const Manifold m = build(Hull(stick, 0), Hull(bump, 0), {0, 1, 0});
    ASSERT_EQ(m.count, 1u);
    const ContactPoint &c = m.point[0];
    EXPECT_NEAR(weight_of(c.a, 0), 0.75, 1e-12);
    EXPECT_NEAR(weight_of(c.a, 1), 0.25, 1e-12);
    EXPECT_NEAR(weight_of(c.b, 0), 1.0, 1e-12);  // the bump's top vertex
    EXPECT_NEAR(c.separation, -0.02, 1e-12);
    EXPECT_LT((c.on_b - Vec3(0, 0.12, 0)).norm(), 1e-12);
}

// Figure 4a: x1 itself went into the bump: p = x1.
TEST(Manifold, StickWithAnEndInTheBumpTouchesAtThatEnd) {
    const std::vector<Vec3> stick = {{0.05, 0.08, 0}, {1.0, 0.5, 0}};
    const auto bump = box_corners({0, -0.9, 0}, {0.5, 1, 0.5});  // top face at y = 0.1
    const Manifold m = build(Hull(stick, 0), Hull(bump, 0), {0, 1, 0});
    ASSERT_EQ(m.count, 1u);
    EXPECT_EQ(m.point[0].a.count, 1u);
    EXPECT_NEAR(weight_of(m.point[0].a, 0), 1.0, 1e-15);
    EXPECT_NEAR(m.point[0].separation, -0.02, 1e-12);
}

// A box over a triangle that covers only part of its bottom face: the points
// lie inside the triangle, and those off the box's corners blend its bottom
// face's vertices.
TEST(Manifold, BoxBottomClippedToATriangle) {
    const auto box = box_corners({0, 0.49, 0}, {0.5, 0.5, 0.5});
    const std::vector<Vec3> tri = {{0, 0, -2}, {2, 0, 2}, {0, 0, 2}};  // covers x ≥ 0 part of the face, roughly
    const Manifold m = build(Hull(box, 0), Hull(tri, 0), {0, 1, 0});
    ASSERT_GE(m.count, 3u);
    for (uint32_t k = 0; k < m.count; ++k) {
        const ContactPoint &c = m.point[k];
        EXPECT_NEAR(c.separation, -0.01, 1e-12);
        EXPECT_GE(c.on_a.x(), -1e-12);   // inside the triangle's x ≥ 0 half of the box
        double sum = 0;
        for (uint32_t j = 0; j < c.a.count; ++j) {
            EXPECT_GT(c.a.weight[j], 0.0);
            sum += c.a.weight[j];
            EXPECT_NEAR(box[c.a.vertex[j]].y(), -0.01, 1e-12);  // only bottom-face vertices
        }
        EXPECT_NEAR(sum, 1.0, 1e-12);
    }
}

// Two boxes edge to edge, the edges crossed at right angles: one point, on
// both edges, in the middle of each.
TEST(Manifold, CrossedEdgesTouchWhereTheyCross) {
    const Eigen::Matrix3d rx = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d rz = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()).toRotationMatrix();
    const double h = 0.5 * std::sqrt(2.0);
    const auto upper = box_corners({0, 2 * h - 0.01, 0}, {0.5, 0.5, 0.5}, rx);  // lower edge along x
    const auto lower = box_corners({0, 0, 0}, {0.5, 0.5, 0.5}, rz);             // upper edge along z
    const Manifold m = build(Hull(upper, 0), Hull(lower, 0), {0, 1, 0});
    ASSERT_EQ(m.count, 1u);
    const ContactPoint &c = m.point[0];
    EXPECT_EQ(c.a.count, 2u);
    EXPECT_EQ(c.b.count, 2u);
    EXPECT_LT((c.on_a - Vec3(0, h - 0.01, 0)).norm(), 1e-9);
    EXPECT_LT((c.on_b - Vec3(0, h, 0)).norm(), 1e-9);
    EXPECT_NEAR(c.separation, -0.01, 1e-9);
}

TEST(Manifold, SphereOnAFloorIsOnePointBelowItsCentre) {
    const std::vector<Vec3> centre = {{0.2, 0.45, 0.1}};
    const auto floor = box_corners({0, -1, 0}, {5, 1, 5});
    const Manifold m = build(Hull(centre, 0.5), Hull(floor, 0), {0, 1, 0});
    ASSERT_EQ(m.count, 1u);
    EXPECT_NEAR(m.point[0].separation, -0.05, 1e-12);
    EXPECT_NEAR(m.point[0].on_b.x(), 0.2, 1e-12);
    EXPECT_NEAR(m.point[0].on_b.z(), 0.1, 1e-12);
}

// A slightly tilted face within the band still touches at all its corners,
// each at its own depth.
TEST(Manifold, NearlyLevelFaceKeepsAllCornersWithTheirOwnDepths) {
    const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.001, Vec3::UnitX()).toRotationMatrix();
    const auto box = box_corners({0, 0.49, 0}, {0.5, 0.5, 0.5}, tilt), slab = box_corners({0, -1, 0}, {10, 1, 10});
    const Manifold m = build(Hull(box, 0), Hull(slab, 0), {0, 1, 0}, 0.01);
    ASSERT_EQ(m.count, 4u);
    for (uint32_t k = 0; k < m.count; ++k)
        EXPECT_NEAR(m.point[k].separation, m.point[k].on_a.y(), 1e-12);  // the slab's top is y = 0
}

// A many-sided contact patch is cut down to four points that keep its extent.
TEST(Manifold, LargePatchesAreReducedToFourPoints) {
    std::vector<Vec3> disc;
    for (int k = 0; k < 12; ++k) disc.emplace_back(std::cos(k * M_PI / 6), 0.0, std::sin(k * M_PI / 6));
    disc.emplace_back(0.0, 1.0, 0.0);
    const auto slab = box_corners({0, -1, 0}, {10, 1, 10});
    const Manifold m = build(Hull(disc, 0), Hull(slab, 0), {0, 1, 0});
    ASSERT_EQ(m.count, 4u);
    double spread = 0;
    for (uint32_t i = 0; i < 4; ++i)
        for (uint32_t j = 0; j < 4; ++j) spread = std::max(spread, (m.point[i].on_a - m.point[j].on_a).norm());
    EXPECT_NEAR(spread, 2.0, 1e-9);  // a full diameter kept
}

}  // namespace
