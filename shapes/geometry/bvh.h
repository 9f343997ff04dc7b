#pragma once
// A static bounding-volume hierarchy over boxes (the world's pieces): built
// once, then asked which boxes overlap a query box. Each node's children split
// its boxes at the median centre along the longest axis, leaves hold a few
// boxes, so a query visits O(log n) nodes plus the boxes it finds: a world of
// 10,000 pieces answers about as fast as one of 100.
#include "geometry/aabb.h"

#include <cstdint>
#include <span>
#include <vector>

namespace tether::shapes {

class Bvh {
public:
    // Item i is boxes[i]; the order the tree visits them is fixed by the boxes.
    void build(std::span<const Aabb> boxes);

    // Calls visit(item) for every box that overlaps `box`.
    template <class Visit>
    void query(const Aabb &box, Visit &&visit) const;

    size_t node_count() const { return nodes_.size(); }

private:
    struct Node {
        Aabb box;
        uint32_t first;  // leaf: its items start at items_[first]; inner: children at nodes_[first], [first + 1]
        uint32_t count;  // items in a leaf; 0 for an inner node
    };
    void split(std::span<const Aabb> boxes, uint32_t node, uint32_t begin, uint32_t end);

    std::vector<Node> nodes_;
    std::vector<uint32_t> items_;
    std::vector<Aabb> boxes_;  // boxes_[k] is the box of items_[k], in leaf order
};

template <class Visit>
void Bvh::query(const Aabb &box, Visit &&visit) const {
    if (nodes_.empty()) return;
    // Depth is about log2(n / leaf size); 64 levels would take 2^64 boxes.
    uint32_t stack[64];
    uint32_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node &node = nodes_[stack[--top]];
        if (!node.box.overlaps(box)) continue;
        if (node.count > 0) {
            for (uint32_t k = node.first; k < node.first + node.count; ++k)
                if (boxes_[k].overlaps(box)) visit(items_[k]);
        } else {
            stack[top++] = node.first + 1;
            stack[top++] = node.first;
        }
    }
}

}  // namespace tether::shapes
