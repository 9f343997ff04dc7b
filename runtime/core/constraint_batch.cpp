#include "core/constraint_batch.h"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace tether {

uint32_t ConstraintBatch::add(const void *record, uint32_t group, bool inert) {
    const uint32_t id = size();
    const auto *bytes = static_cast<const std::byte *>(record);
    bytes_.insert(bytes_.end(), bytes, bytes + kind_->item_size);
    group_of_slot_.push_back(group);
    inert_of_slot_.push_back(inert);
    slot_of_id_.push_back(id);
    id_of_slot_.push_back(id);
    inert_ += inert;
    dirty_ = true;
    return id;
}

void ConstraintBatch::prepare(const std::vector<uint32_t> &group_passes, bool groups_changed) {
    if (!dirty_ && !groups_changed) return;
    dirty_ = false;
    const uint32_t n = size();
    auto passes_of = [&](uint32_t slot) {
        return inert_of_slot_[slot] ? 0u : group_passes[group_of_slot_[slot]];
    };
    std::vector<uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return passes_of(a) > passes_of(b); });

    const size_t size = kind_->item_size;
    std::vector<std::byte> bytes(bytes_.size());
    std::vector<uint32_t> group(n), id(n);
    std::vector<uint8_t> inert(n);
    for (uint32_t slot = 0; slot < n; ++slot) {
        const uint32_t from = order[slot];
        std::memcpy(bytes.data() + slot * size, bytes_.data() + from * size, size);
        group[slot] = group_of_slot_[from];
        inert[slot] = inert_of_slot_[from];
        id[slot] = id_of_slot_[from];
        slot_of_id_[id[slot]] = slot;
    }
    bytes_.swap(bytes);
    group_of_slot_.swap(group);
    inert_of_slot_.swap(inert);
    id_of_slot_.swap(id);

    const uint32_t max_passes = n ? passes_of(0) : 0;
    active_in_pass_.assign(max_passes, 0);
    for (uint32_t slot = 0; slot < n; ++slot)
        for (uint32_t pass = 0; pass < passes_of(slot); ++pass) ++active_in_pass_[pass];
}

}  // namespace tether
