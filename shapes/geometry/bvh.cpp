#include "geometry/bvh.h"

#include <algorithm>
#include <numeric>

namespace tether::shapes {

namespace {
constexpr uint32_t kLeafSize = 4;
}

void Bvh::build(std::span<const Aabb> boxes) {
    nodes_.clear();
    boxes_.clear();
    items_.resize(boxes.size());
    std::iota(items_.begin(), items_.end(), 0u);
    if (boxes.empty()) return;
    nodes_.reserve(2 * (boxes.size() / kLeafSize + 1));
    nodes_.push_back({});
    split(boxes, 0, 0, uint32_t(boxes.size()));
    boxes_.clear();
    for (uint32_t i : items_) boxes_.push_back(boxes[i]);
}

void Bvh::split(std::span<const Aabb> boxes, uint32_t node, uint32_t begin, uint32_t end) {
    Aabb bounds, centres;
    for (uint32_t k = begin; k < end; ++k) {
        bounds.grow(boxes[items_[k]]);
        centres.grow(boxes[items_[k]].center());
    }
    nodes_[node].box = bounds;
    if (end - begin <= kLeafSize) {
        nodes_[node].first = begin;
        nodes_[node].count = end - begin;
        return;
    }
    int axis = 0;
    (centres.max - centres.min).maxCoeff(&axis);
    const uint32_t mid = begin + (end - begin) / 2;
    // Ties broken by index, so the tree depends on the boxes only.
    std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end, [&](uint32_t i, uint32_t j) {
        const double ci = boxes[i].center()[axis], cj = boxes[j].center()[axis];
        return ci != cj ? ci < cj : i < j;
    });
    const uint32_t children = uint32_t(nodes_.size());
    nodes_[node].first = children;
    nodes_[node].count = 0;
    nodes_.push_back({});
    nodes_.push_back({});
    split(boxes, children, begin, mid);
    split(boxes, children + 1, mid, end);
}

}  // namespace tether::shapes
