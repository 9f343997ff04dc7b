#pragma once
// All constraints of one kind in one world: item records packed contiguously,
// cut into ranges that relaxation projects one call each.
//
// A constraint group (a body, a cloth) may ask for more passes than the world.
// Items are kept sorted by their group's pass count, largest first (stable, so
// build order survives within a count), which makes "every item whose group
// still wants pass k" a prefix of the ranges. With the coloured solver, each
// pass count's items are further ordered by colour, one range per colour, and
// a range's items share no particle. A large pass count's items are first cut
// into domains: contiguous stretches of particle indices. An item goes to the
// cell of its movable particles: the smallest aligned block of 1, 2, 4 or 8
// domains they all lie in (a single domain, or the boundary between two
// halves of a block). Cells are ordered by size, then position: the domains,
// then the boundaries inside pairs, then inside fours, then the middle. Cells
// of one size share no particle, and a cell follows every cell it contains,
// so a thread that owns a block's domains projects the block's cells too, in
// this order, with no barrier, while the data is in its cache; only cells
// spanning two threads' domains wait for the others. The number of domains is
// fixed by the items, never by the thread count, so every thread count
// projects in the same order. Items whose particles are all immovable are
// inert: stored and counted, never projected.
#include <tether/plugin.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tether {

// gauss_seidel: build order. coloured: colour by colour, each colour's items
// independent (SIMD, threads). coloured_scalar: the coloured order projected
// as plain Gauss–Seidel calls, to measure what SIMD and threads add.
enum class Solver { gauss_seidel, coloured, coloured_scalar };

class ConstraintBatch {
public:
    struct Range {
        uint32_t begin, end;  // slots
        uint32_t passes;      // projected in passes 0 .. passes-1
        bool independent;     // no two items share a particle
        // Its cell: the domains first_domain .. last_domain its items lie in;
        // kNoDomain in both when the pass count is not cut into domains.
        uint32_t first_domain, last_domain;
        bool in_cell() const { return first_domain != kNoDomain; }
    };
    static constexpr uint32_t kNoDomain = UINT32_MAX;
    // Domains a pass count's items are cut into, when there are at least
    // kDomainItems of them (fewer: one stretch, no boundary).
    static constexpr uint32_t kDomains = 8, kDomainItems = 16384;

    explicit ConstraintBatch(const tether_constraint_kind *kind);

    const tether_constraint_kind *kind() const { return kind_; }

    // Appends a filled record and its particles; returns its id (stable across reordering).
    uint32_t add(const void *record, const std::vector<uint32_t> &particles, uint32_t group, bool inert);

    uint32_t size() const { return static_cast<uint32_t>(group_of_slot_.size()); }
    uint32_t inert() const { return inert_; }
    uint32_t active() const { return size() - inert_; }

    // Recomputes which items are inert from the particles' inverse masses now
    // (sleeping islands come and go); reorders at the next prepare() if any changed.
    void refresh_inert(const std::vector<float> &inv_mass);

    // Each slot's particles, per_item() of them, in slot order.
    const std::vector<uint32_t> &particles() const { return particles_; }
    uint32_t per_item() const { return per_item_; }

    // Reorders for the given per-group pass counts and solver; cheap when nothing changed.
    void prepare(const std::vector<uint32_t> &group_passes, bool groups_changed, Solver solver,
                 const std::vector<float> &inv_mass);

    // Valid after prepare(), ordered by passes, largest first.
    const std::vector<Range> &ranges() const { return ranges_; }
    uint32_t active_in_pass(uint32_t pass) const;
    uint32_t colours() const { return colours_; }

    void *items() { return bytes_.data(); }
    const void *items() const { return bytes_.data(); }
    std::byte *slot(uint32_t s) { return bytes_.data() + size_t(s) * kind_->item_size; }
    void *item(uint32_t id) { return slot(slot_of_id_[id]); }

private:
    void reorder(const std::vector<uint32_t> &order);
    // Orders one pass count's items [begin, end) cell by cell, each coloured,
    // and appends their ranges.
    void colour_domains(uint32_t begin, uint32_t end, uint32_t passes, bool independent,
                        const std::vector<float> &inv_mass);

    const tether_constraint_kind *kind_;
    uint32_t per_item_;  // particles per item: the kind's TETHER_PARTICLE parameters
    std::vector<std::byte> bytes_;
    std::vector<uint32_t> particles_;  // per_item_ per slot
    std::vector<uint32_t> group_of_slot_;
    std::vector<uint8_t> inert_of_slot_;
    std::vector<uint32_t> slot_of_id_;
    std::vector<uint32_t> id_of_slot_;
    std::vector<Range> ranges_;
    uint32_t inert_ = 0, colours_ = 0;
    bool dirty_ = false;
    Solver solver_ = Solver::gauss_seidel;
};

}  // namespace tether
