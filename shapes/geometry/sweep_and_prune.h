#pragma once
// Overlapping pairs among boxes that move every step (the bodies): the boxes
// are sorted by their lower x, and each is compared only with those that start
// before it ends along x. The sort breaks ties by index, so the pairs come in
// an order that depends on the boxes alone.
#include "geometry/aabb.h"

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace tether::shapes {

class SweepAndPrune {
public:
    // Room for n boxes, so that pairs() does not allocate.
    void reserve(size_t n) { order_.reserve(n); }

    // Calls visit(i, j), i < j, for every pair of overlapping boxes.
    template <class Visit>
    void pairs(std::span<const Aabb> boxes, Visit &&visit);

private:
    std::vector<uint32_t> order_;
};

template <class Visit>
void SweepAndPrune::pairs(std::span<const Aabb> boxes, Visit &&visit) {
    order_.resize(boxes.size());
    for (uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
    std::sort(order_.begin(), order_.end(), [&](uint32_t i, uint32_t j) {
        return boxes[i].min.x() != boxes[j].min.x() ? boxes[i].min.x() < boxes[j].min.x() : i < j;
    });
    for (size_t s = 0; s < order_.size(); ++s) {
        const Aabb &a = boxes[order_[s]];
        for (size_t t = s + 1; t < order_.size() && boxes[order_[t]].min.x() <= a.max.x(); ++t)
            if (a.overlaps(boxes[order_[t]])) visit(std::min(order_[s], order_[t]), std::max(order_[s], order_[t]));
    }
}

}  // namespace tether::shapes
