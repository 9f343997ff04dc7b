#include "core/constraint_batch.h"

#include "core/colouring.h"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace tether {

ConstraintBatch::ConstraintBatch(const tether_constraint_kind *kind) : kind_(kind), per_item_(0) {
    for (uint32_t i = 0; i < kind->param_count; ++i) per_item_ += kind->params[i].type == TETHER_PARTICLE;
}

uint32_t ConstraintBatch::add(const void *record, const std::vector<uint32_t> &particles, uint32_t group,
                              bool inert) {
    const uint32_t id = size();
    const auto *bytes = static_cast<const std::byte *>(record);
    bytes_.insert(bytes_.end(), bytes, bytes + kind_->item_size);
    particles_.insert(particles_.end(), particles.begin(), particles.begin() + per_item_);
    group_of_slot_.push_back(group);
    inert_of_slot_.push_back(inert);
    slot_of_id_.push_back(id);
    id_of_slot_.push_back(id);
    inert_ += inert;
    dirty_ = true;
    return id;
}

void ConstraintBatch::refresh_inert(const std::vector<float> &inv_mass) {
    for (uint32_t slot = 0; slot < size(); ++slot) {
        bool inert = per_item_ > 0;
        for (uint32_t k = 0; k < per_item_; ++k) inert &= inv_mass[particles_[size_t(slot) * per_item_ + k]] == 0;
        if (inert != bool(inert_of_slot_[slot])) {
            inert_ += inert ? 1 : uint32_t(-1);
            inert_of_slot_[slot] = inert;
            dirty_ = true;
        }
    }
}

void ConstraintBatch::reorder(const std::vector<uint32_t> &order) {
    const size_t size = kind_->item_size, n = order.size();
    std::vector<std::byte> bytes(bytes_.size());
    std::vector<uint32_t> particles(particles_.size()), group(n), id(n);
    std::vector<uint8_t> inert(n);
    for (size_t slot = 0; slot < n; ++slot) {
        const uint32_t from = order[slot];
        std::memcpy(bytes.data() + slot * size, bytes_.data() + from * size, size);
        std::copy_n(particles_.begin() + size_t(from) * per_item_, per_item_, particles.begin() + slot * per_item_);
        group[slot] = group_of_slot_[from];
        inert[slot] = inert_of_slot_[from];
        id[slot] = id_of_slot_[from];
        slot_of_id_[id[slot]] = uint32_t(slot);
    }
    bytes_.swap(bytes);
    particles_.swap(particles);
    group_of_slot_.swap(group);
    inert_of_slot_.swap(inert);
    id_of_slot_.swap(id);
}

void ConstraintBatch::prepare(const std::vector<uint32_t> &group_passes, bool groups_changed, Solver solver,
                              const std::vector<float> &inv_mass) {
    if (!dirty_ && !groups_changed && solver == solver_) return;
    dirty_ = false;
    solver_ = solver;
    const uint32_t n = size();
    auto passes_of = [&](uint32_t slot) { return inert_of_slot_[slot] ? 0u : group_passes[group_of_slot_[slot]]; };

    // Build order is the id order: start from it, so a re-prepare after a
    // solver change gives the same ranges as a first prepare.
    std::vector<uint32_t> order(slot_of_id_.begin(), slot_of_id_.end());
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return passes_of(a) > passes_of(b); });
    reorder(order);

    ranges_.clear();
    colours_ = 0;
    for (uint32_t begin = 0; begin < n;) {
        const uint32_t passes = passes_of(begin);
        uint32_t end = begin;
        while (end < n && passes_of(end) == passes) ++end;
        if (passes == 0) break;  // inert items, last
        if (solver == Solver::gauss_seidel || per_item_ == 0) {
            ranges_.push_back({begin, end, passes, false, kNoDomain, kNoDomain});
        } else {
            colour_domains(begin, end, passes, solver == Solver::coloured, inv_mass);
        }
        begin = end;
    }
}

void ConstraintBatch::colour_domains(uint32_t begin, uint32_t end, uint32_t passes, bool independent,
                                     const std::vector<float> &inv_mass) {
    static_assert((kDomains & (kDomains - 1)) == 0, "cells are aligned blocks: a power of two");
    const uint32_t count = end - begin, particle_count = uint32_t(inv_mass.size());
    const bool cut = count >= kDomainItems;
    const uint32_t domains = cut ? kDomains : 1;
    // Cells in their order: size 1 (the domains), 2, 4, ..., each left to right.
    struct Cell {
        uint32_t first, size;
        std::vector<uint32_t> members;
    };
    std::vector<Cell> cells;
    for (uint32_t size = 1; size <= domains; size *= 2)
        for (uint32_t first = 0; first < domains; first += size) cells.push_back({first, size, {}});
    // Each item to the cell of its movable particles (immovable ones are never
    // written, so any cell may share them; an item with none goes to the first).
    for (uint32_t i = begin; i < end; ++i) {
        uint32_t lo = domains, hi = 0;
        for (uint32_t k = 0; k < per_item_ && cut; ++k) {
            const uint32_t q = particles_[size_t(i) * per_item_ + k];
            if (inv_mass[q] == 0) continue;
            const uint32_t d = uint32_t(uint64_t(q) * domains / particle_count);
            lo = std::min(lo, d), hi = std::max(hi, d);
        }
        uint32_t cell = 0;
        if (lo < domains)
            for (uint32_t size = 1, offset = 0; size <= domains; offset += domains / size, size *= 2)
                if (lo / size == hi / size) {
                    cell = offset + lo / size;
                    break;
                }
        cells[cell].members.push_back(i);
    }
    std::vector<uint32_t> whole(size());
    std::iota(whole.begin(), whole.end(), 0u);
    uint32_t placed = begin;
    for (const Cell &cell : cells) {
        std::vector<uint32_t> block;
        for (const uint32_t i : cell.members)
            block.insert(block.end(), particles_.begin() + size_t(i) * per_item_,
                         particles_.begin() + size_t(i + 1) * per_item_);
        const Colouring c = colour_items(block, per_item_, inv_mass);
        for (uint32_t k = 0; k < c.order.size(); ++k) whole[placed + k] = cell.members[c.order[k]];
        for (uint32_t colour = 0; colour < c.colours(); ++colour)
            ranges_.push_back({placed + c.begin[colour], placed + c.begin[colour + 1], passes, independent,
                               cut ? cell.first : kNoDomain, cut ? cell.first + cell.size - 1 : kNoDomain});
        colours_ = std::max(colours_, c.colours());
        placed += uint32_t(cell.members.size());
    }
    reorder(whole);
}

uint32_t ConstraintBatch::active_in_pass(uint32_t pass) const {
    uint32_t n = 0;
    for (const Range &r : ranges_) n += r.passes > pass ? r.end - r.begin : 0;
    return n;
}

}  // namespace tether
