#pragma once
// All constraints of one kind in one world: item records packed contiguously,
// ordered so that relaxation pass k projects a prefix of them in one call.
//
// A constraint group (a body, a cloth) may ask for more passes than the world.
// Items are kept sorted by their group's pass count, largest first (stable, so
// build order survives within a count), which makes "every item whose group
// still wants pass k" a prefix. Items whose particles are all immovable are
// inert: stored and counted, never projected.
#include <tether/plugin.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tether {

class ConstraintBatch {
public:
    explicit ConstraintBatch(const tether_constraint_kind *kind) : kind_(kind) {}

    const tether_constraint_kind *kind() const { return kind_; }

    // Appends a filled record; returns its id (stable across reordering).
    uint32_t add(const void *record, uint32_t group, bool inert);

    uint32_t size() const { return static_cast<uint32_t>(group_of_slot_.size()); }
    uint32_t inert() const { return inert_; }

    // Reorders for the given per-group pass counts; cheap when nothing changed.
    void prepare(const std::vector<uint32_t> &group_passes, bool groups_changed);

    // Items to project in pass `pass`; valid after prepare().
    uint32_t active_in_pass(uint32_t pass) const {
        return pass < active_in_pass_.size() ? active_in_pass_[pass] : 0;
    }
    void *items() { return bytes_.data(); }
    const void *items() const { return bytes_.data(); }
    uint32_t active() const { return size() - inert_; }

    void *item(uint32_t id) { return bytes_.data() + size_t(slot_of_id_[id]) * kind_->item_size; }

private:
    const tether_constraint_kind *kind_;
    std::vector<std::byte> bytes_;
    std::vector<uint32_t> group_of_slot_;
    std::vector<uint8_t> inert_of_slot_;
    std::vector<uint32_t> slot_of_id_;
    std::vector<uint32_t> id_of_slot_;
    std::vector<uint32_t> active_in_pass_;
    uint32_t inert_ = 0;
    bool dirty_ = false;
};

}  // namespace tether
