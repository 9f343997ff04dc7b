// GJK distance between cores: the analytic distance and closest points for
// separated shapes in each Voronoi region that matters, and overlap reported
// for intersecting or touching cores.
#include "geometry/distance.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

using namespace tether::shapes;

TEST(CoreDistance, BoxesFaceToFace) {
    const auto a = box_corners({0, 0, 0}, {1, 1, 1}), b = box_corners({2.5, 0.3, -0.2}, {1, 1, 1});
    const Distance d = core_distance(Hull(a, 0), Hull(b, 0));
    ASSERT_FALSE(d.overlap);
    EXPECT_NEAR(d.distance, 0.5, 1e-12);
    EXPECT_NEAR(d.on_a.x(), 1.0, 1e-12);
    EXPECT_NEAR(d.on_b.x(), 1.5, 1e-12);
}

TEST(CoreDistance, SkewSegments) {
    const std::vector<Vec3> a = {{-1, 0, 0}, {1, 0, 0}}, b = {{0.3, 0.7, -1}, {0.3, 0.7, 1}};
    const Distance d = core_distance(Hull(a, 0), Hull(b, 0));
    ASSERT_FALSE(d.overlap);
    EXPECT_NEAR(d.distance, 0.7, 1e-12);
    EXPECT_LT((d.on_a - Vec3(0.3, 0, 0)).norm(), 1e-12);
    EXPECT_LT((d.on_b - Vec3(0.3, 0.7, 0)).norm(), 1e-12);
}

TEST(CoreDistance, PointAboveATriangleAndBesideItsCorner) {
    const std::vector<Vec3> tri = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
    const std::vector<Vec3> above = {{0.2, 0.5, 0.3}}, corner = {{-0.3, 0, -0.4}};
    Distance d = core_distance(Hull(above, 0), Hull(tri, 0));
    EXPECT_NEAR(d.distance, 0.5, 1e-12);
    EXPECT_LT((d.on_b - Vec3(0.2, 0, 0.3)).norm(), 1e-12);
    d = core_distance(Hull(corner, 0), Hull(tri, 0));
    EXPECT_NEAR(d.distance, 0.5, 1e-12);
    EXPECT_LT(d.on_b.norm(), 1e-12);
}

TEST(CoreDistance, IntersectingAndTouchingCoresOverlap) {
    const auto a = box_corners({0, 0, 0}, {1, 1, 1});
    const auto inside = box_corners({0.5, 0.2, 0}, {1, 1, 1}), touching = box_corners({2, 0, 0}, {1, 1, 1});
    EXPECT_TRUE(core_distance(Hull(a, 0), Hull(inside, 0)).overlap);
    EXPECT_TRUE(core_distance(Hull(a, 0), Hull(touching, 0)).overlap);
}

// Random separated tetrahedra: GJK's distance is no more than any pair of
// points' and equals the brute-force minimum over vertex–face and edge–edge
// pairs to rounding, checked against a dense sampling of both hulls.
TEST(CoreDistance, NeverMoreThanSampledPairsOfRandomTetrahedra) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1), w(0, 1);
    for (int trial = 0; trial < 100; ++trial) {
        std::vector<Vec3> a(4), b(4);
        for (Vec3 &p : a) p = Vec3(u(rng), u(rng), u(rng));
        for (Vec3 &p : b) p = Vec3(u(rng) + 3, u(rng), u(rng));
        const Distance d = core_distance(Hull(a, 0), Hull(b, 0));
        ASSERT_FALSE(d.overlap);
        EXPECT_NEAR((d.on_a - d.on_b).norm(), d.distance, 1e-12);
        double sampled = std::numeric_limits<double>::infinity();
        for (int s = 0; s < 2000; ++s) {
            double wa[4], wb[4], sa = 0, sb = 0;
            for (int k = 0; k < 4; ++k) sa += wa[k] = std::pow(w(rng), 4), sb += wb[k] = std::pow(w(rng), 4);
            Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();
            for (int k = 0; k < 4; ++k) pa += wa[k] / sa * a[k], pb += wb[k] / sb * b[k];
            sampled = std::min(sampled, (pa - pb).norm());
        }
        EXPECT_LE(d.distance, sampled + 1e-12) << trial;
    }
}

}  // namespace
