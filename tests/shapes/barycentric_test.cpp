// What barycentric() promises: weights that sum to 1 and reproduce the point
// on a tetrahedron, the projection's weights and the distance off for a
// segment or triangle, and "degenerate" for flat or coincident simplices.
#include "geometry/barycentric.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

using tether::shapes::barycentric;
using tether::shapes::Vec3;

Vec3 blend(const std::vector<Vec3> &s, const tether::shapes::Barycentric &b) {
    Vec3 p = Vec3::Zero();
    for (size_t k = 0; k < s.size(); ++k) p += b.weight[k] * s[k];
    return p;
}

TEST(Barycentric, TetrahedronWeightsSumToOneAndReproduceThePoint) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<Vec3> s(4);
        for (Vec3 &p : s) p = {u(rng), u(rng), u(rng)};
        const Vec3 x(u(rng), u(rng), u(rng));  // inside or outside: weights may be negative
        const auto b = barycentric(s, x);
        if (b.degenerate) continue;
        EXPECT_NEAR(b.weight[0] + b.weight[1] + b.weight[2] + b.weight[3], 1.0, 1e-12);
        EXPECT_LT((blend(s, b) - x).norm(), 1e-9) << trial;
        EXPECT_LT(b.off, 1e-9);
    }
}

TEST(Barycentric, VerticesAndCentroidOfATetrahedron) {
    const std::vector<Vec3> s = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int k = 0; k < 4; ++k) {
        const auto b = barycentric(s, s[k]);
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(b.weight[j], j == k ? 1.0 : 0.0, 1e-15);
    }
    const auto c = barycentric(s, Vec3(0.25, 0.25, 0.25));
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(c.weight[j], 0.25, 1e-15);
}

// The seed's stick: p a quarter along from x1 is 0.75·x1 + 0.25·x2.
TEST(Barycentric, AQuarterAlongAStick) {
    const std::vector<Vec3> s = {{-1, 2, 0}, {3, 2, 0}};
    const auto b = barycentric(s, Vec3(0, 2, 0));
    EXPECT_NEAR(b.weight[0], 0.75, 1e-15);
    EXPECT_NEAR(b.weight[1], 0.25, 1e-15);
    EXPECT_NEAR(b.off, 0, 1e-15);
}

TEST(Barycentric, APointOffASegmentGetsItsProjectionAndTheDistance) {
    const std::vector<Vec3> s = {{0, 0, 0}, {2, 0, 0}};
    const auto b = barycentric(s, Vec3(0.5, 0.3, -0.4));
    EXPECT_NEAR(b.weight[0], 0.75, 1e-15);
    EXPECT_NEAR(b.weight[1], 0.25, 1e-15);
    EXPECT_NEAR(b.off, 0.5, 1e-15);
}

TEST(Barycentric, APointAboveATriangle) {
    const std::vector<Vec3> s = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
    const auto b = barycentric(s, Vec3(0.2, 0.7, 0.3));
    EXPECT_NEAR(b.weight[0], 0.5, 1e-15);
    EXPECT_NEAR(b.weight[1], 0.2, 1e-15);
    EXPECT_NEAR(b.weight[2], 0.3, 1e-15);
    EXPECT_NEAR(b.off, 0.7, 1e-15);
}

TEST(Barycentric, FlatOrCoincidentSimplicesAreDegenerate) {
    EXPECT_TRUE(barycentric(std::vector<Vec3>{{0, 0, 0}, {0, 0, 0}}, Vec3(1, 0, 0)).degenerate);
    EXPECT_TRUE(barycentric(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, Vec3(1, 0, 0)).degenerate);
    EXPECT_TRUE(barycentric(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-12}}, Vec3(0, 0, 0)).degenerate);
    EXPECT_FALSE(barycentric(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-3}}, Vec3(0, 0, 0)).degenerate);
}

TEST(Barycentric, OnePointIsWeightOneAtItsDistance) {
    const auto b = barycentric(std::vector<Vec3>{{1, 1, 1}}, Vec3(1, 4, 5));
    EXPECT_EQ(b.weight[0], 1.0);
    EXPECT_NEAR(b.off, 5.0, 1e-15);
    EXPECT_FALSE(b.degenerate);
}

}  // namespace
