#include "core/colouring.h"

#include <algorithm>
#include <numeric>

namespace tether {

Colouring colour_items(const std::vector<uint32_t> &particles, uint32_t per_item, const std::vector<float> &inv_mass) {
    const size_t particle_count = inv_mass.size();
    const uint32_t n = per_item ? uint32_t(particles.size() / per_item) : 0;
    auto at = [&](uint32_t item, uint32_t k) { return particles[size_t(item) * per_item + k]; };
    // Visiting order: by family (index distance of the first two particles),
    // then alternating blocks of that distance, then first particle.
    struct Key {
        int64_t family, block_parity, first;
    };
    std::vector<Key> keys(n);
    for (uint32_t i = 0; i < n; ++i) {
        const int64_t a = at(i, 0), b = per_item > 1 ? at(i, 1) : a;
        const int64_t d = b - a, span = d == 0 ? 1 : (d < 0 ? -d : d);
        keys[i] = {d, (std::min(a, b) / span) & 1, a};
    }
    std::vector<uint32_t> visit(n);
    std::iota(visit.begin(), visit.end(), 0u);
    std::stable_sort(visit.begin(), visit.end(), [&](uint32_t l, uint32_t r) {
        const Key &a = keys[l], &b = keys[r];
        if (a.family != b.family) return a.family < b.family;
        if (a.block_parity != b.block_parity) return a.block_parity < b.block_parity;
        return a.first < b.first;
    });

    // Colours used at each particle, 64 per word; rarely more than one word.
    std::vector<std::vector<uint64_t>> used(1, std::vector<uint64_t>(particle_count, 0));
    std::vector<uint32_t> colour(n);
    uint32_t colours = 0;
    for (const uint32_t item : visit) {
        for (uint32_t word = 0;; ++word) {
            if (word == used.size()) used.emplace_back(particle_count, 0);
            uint64_t taken = 0;
            for (uint32_t k = 0; k < per_item; ++k)
                if (inv_mass[at(item, k)] != 0) taken |= used[word][at(item, k)];
            if (taken == ~uint64_t(0)) continue;
            const uint32_t bit = uint32_t(__builtin_ctzll(~taken));
            for (uint32_t k = 0; k < per_item; ++k)
                if (inv_mass[at(item, k)] != 0) used[word][at(item, k)] |= uint64_t(1) << bit;
            colour[item] = word * 64 + bit;
            colours = std::max(colours, colour[item] + 1);
            break;
        }
    }

    // Within a colour, by lowest particle (ties in visiting order). Threads
    // split a colour by count, so each then works on the same stretch of
    // particles colour after colour and keeps it in its own cache; in visiting
    // order the stray items a colour picks up late (a grid's last column)
    // would sit at its end and send one thread across the whole cloth, to
    // fetch lines the other core wrote.
    std::vector<uint32_t> lowest(n);
    for (uint32_t i = 0; i < n; ++i) {
        lowest[i] = at(i, 0);
        for (uint32_t k = 1; k < per_item; ++k) lowest[i] = std::min(lowest[i], at(i, k));
    }
    Colouring c;
    c.begin.assign(colours + 1, 0);
    for (uint32_t i = 0; i < n; ++i) ++c.begin[colour[i] + 1];
    std::partial_sum(c.begin.begin(), c.begin.end(), c.begin.begin());
    c.order = std::move(visit);
    std::stable_sort(c.order.begin(), c.order.end(), [&](uint32_t l, uint32_t r) {
        return colour[l] != colour[r] ? colour[l] < colour[r] : lowest[l] < lowest[r];
    });
    return c;
}

}  // namespace tether
