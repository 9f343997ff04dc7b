// The broad phases find exactly the overlapping boxes a brute-force check
// finds, in an order fixed by the boxes.
#include "geometry/bvh.h"
#include "geometry/sweep_and_prune.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

namespace {

using namespace tether::shapes;

std::vector<Aabb> random_boxes(size_t n, uint32_t seed, double extent, double size) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> at(-extent, extent), side(0.0, size);
    std::vector<Aabb> boxes(n);
    for (Aabb &b : boxes) {
        b.min = Vec3(at(rng), at(rng), at(rng));
        b.max = b.min + Vec3(side(rng), side(rng), side(rng));
    }
    return boxes;
}

TEST(Bvh, QueriesFindExactlyTheOverlappingBoxes) {
    const std::vector<Aabb> boxes = random_boxes(2000, 1, 10, 0.8);
    Bvh tree;
    tree.build(boxes);
    for (const Aabb &q : random_boxes(200, 2, 10, 2)) {
        std::vector<uint32_t> found, expected;
        tree.query(q, [&](uint32_t i) { found.push_back(i); });
        for (uint32_t i = 0; i < boxes.size(); ++i)
            if (boxes[i].overlaps(q)) expected.push_back(i);
        std::sort(found.begin(), found.end());
        EXPECT_EQ(found, expected);
    }
}

TEST(Bvh, TouchingBoxesOverlapAndAnEmptyTreeFindsNothing) {
    const std::vector<Aabb> boxes = {{Vec3(0, 0, 0), Vec3(1, 1, 1)}};
    Bvh tree;
    tree.build(boxes);
    int hits = 0;
    tree.query({Vec3(1, 1, 1), Vec3(2, 2, 2)}, [&](uint32_t) { ++hits; });
    EXPECT_EQ(hits, 1);
    Bvh empty;
    empty.build({});
    empty.query({Vec3(0, 0, 0), Vec3(1, 1, 1)}, [&](uint32_t) { ++hits; });
    EXPECT_EQ(hits, 1);
}

TEST(SweepAndPrune, FindsExactlyTheOverlappingPairsInAFixedOrder) {
    const std::vector<Aabb> boxes = random_boxes(500, 3, 5, 1);
    SweepAndPrune sap;
    sap.reserve(boxes.size());
    std::vector<std::pair<uint32_t, uint32_t>> found, again, expected;
    sap.pairs(boxes, [&](uint32_t i, uint32_t j) { found.emplace_back(i, j); });
    sap.pairs(boxes, [&](uint32_t i, uint32_t j) { again.emplace_back(i, j); });
    EXPECT_EQ(found, again);
    for (uint32_t i = 0; i < boxes.size(); ++i)
        for (uint32_t j = i + 1; j < boxes.size(); ++j)
            if (boxes[i].overlaps(boxes[j])) expected.emplace_back(i, j);
    for (const auto &[i, j] : found) EXPECT_LT(i, j);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected);
}

}  // namespace
