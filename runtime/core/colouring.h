#pragma once
// Graph colouring of a kind's items: items of one colour share no particle,
// so they may be projected in any order, in SIMD lanes or on several threads
// with the same result. The order of colours is fixed, so results do not
// depend on the thread count.
//
// Items are visited family by family (items whose two particles are the same
// index distance apart: a grid's horizontal, vertical, diagonal sticks), in
// alternating blocks of that distance, and greedily given the first colour
// free at all their particles. On a grid this yields two colours per family,
// each colour a run of consecutive particle indices, which a kernel can load
// without gathers. Within a colour, items are ordered by their lowest
// particle, so threads that split a colour by count each keep to one stretch
// of particles from colour to colour.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tether {

struct Colouring {
    std::vector<uint32_t> order;    // item indices, colour by colour
    std::vector<uint32_t> begin;    // begin[c] .. begin[c+1] in `order`: colour c
    uint32_t colours() const { return begin.empty() ? 0 : uint32_t(begin.size() - 1); }
};

// particles[i * per_item + k] is the k-th particle of item i. Items that
// share only immovable particles (inv_mass 0, never written) do not conflict:
// a thousand attachments to one held corner can share a colour.
Colouring colour_items(const std::vector<uint32_t> &particles, uint32_t per_item, const std::vector<float> &inv_mass);

}  // namespace tether
