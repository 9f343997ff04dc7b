// The coloured solver's partition: within a colour no two items share a
// particle, every item is in exactly one colour, and a grid cloth gets two
// colours per stick direction, each a run of consecutive particles.
#include "core/colouring.h"
#include "core/constraint_batch.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

namespace {

// The reference cloth's sticks: right, lower and diagonal neighbours.
std::vector<uint32_t> grid_sticks(uint32_t n) {
    std::vector<uint32_t> p;
    for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t a = j * n + i;
            if (i + 1 < n) p.insert(p.end(), {a, a + 1});
            if (j + 1 < n) p.insert(p.end(), {a, a + n});
            if (i + 1 < n && j + 1 < n) p.insert(p.end(), {a, a + n + 1});
        }
    return p;
}

// Every item in exactly one colour, no particle but `shared` twice in one colour.
void expect_partition_ignoring(const tether::Colouring &c, const std::vector<uint32_t> &p, uint32_t per_item,
                               uint32_t shared) {
    const uint32_t items = uint32_t(p.size() / per_item);
    ASSERT_EQ(c.order.size(), items);
    std::vector<int> seen(items, 0);
    for (uint32_t colour = 0; colour < c.colours(); ++colour) {
        std::set<uint32_t> touched;
        for (uint32_t k = c.begin[colour]; k < c.begin[colour + 1]; ++k) {
            const uint32_t item = c.order[k];
            ++seen[item];
            for (uint32_t q = 0; q < per_item; ++q)
                EXPECT_TRUE(p[item * per_item + q] == shared || touched.insert(p[item * per_item + q]).second)
                    << "colour " << colour << " has particle " << p[item * per_item + q] << " twice";
        }
    }
    for (uint32_t i = 0; i < items; ++i) EXPECT_EQ(seen[i], 1) << "item " << i;
}

void expect_partition(const tether::Colouring &c, const std::vector<uint32_t> &p, uint32_t per_item) {
    expect_partition_ignoring(c, p, per_item, UINT32_MAX);
}

// A kind of two-particle items, for batches of the grid's sticks.
struct Item {
    uint32_t a, b;
};
constexpr tether_param kItemParams[] = {{"a", TETHER_PARTICLE, 0, 0, 0, 0, 0, ""},
                                        {"b", TETHER_PARTICLE, 4, 0, 0, 0, 0, ""}};
const tether_constraint_kind kItemKind = {sizeof(tether_constraint_kind), "pair", "", sizeof(Item), kItemParams, 2};

// Adds an n×n grid's sticks, stick i to group group_of(i); returns their count.
template <class GroupOf>
uint32_t add_grid(tether::ConstraintBatch &batch, uint32_t n, GroupOf group_of) {
    const std::vector<uint32_t> p = grid_sticks(n);
    for (size_t i = 0; i < p.size(); i += 2) {
        const Item item{p[i], p[i + 1]};
        batch.add(&item, {p[i], p[i + 1]}, group_of(i / 2), false);
    }
    return uint32_t(p.size() / 2);
}

}  // namespace

TEST(Colouring, GridClothGetsTwoColoursPerDirectionInRuns) {
    const uint32_t n = 32;
    const std::vector<uint32_t> p = grid_sticks(n);
    const tether::Colouring c = tether::colour_items(p, 2, std::vector<float>(n * n, 1.0f));
    expect_partition(c, p, 2);
    EXPECT_EQ(c.colours(), 6u);
    // Vertical and diagonal colours are runs of consecutive first particles.
    uint32_t unit_steps = 0, steps = 0;
    for (uint32_t colour = 0; colour < c.colours(); ++colour)
        for (uint32_t k = c.begin[colour] + 1; k < c.begin[colour + 1]; ++k, ++steps)
            unit_steps += p[c.order[k] * 2] == p[c.order[k - 1] * 2] + 1;
    EXPECT_GT(double(unit_steps) / steps, 0.6);
}

TEST(Colouring, EachColourIsOrderedByLowestParticleSoHalvesKeepApart) {
    // Two threads split a colour by count. Each colour's first half must stay
    // in the same stretch of the cloth from colour to colour: the halves'
    // particles overlap by at most a row (n + 1), not across the whole cloth.
    const uint32_t n = 32;
    const std::vector<uint32_t> p = grid_sticks(n);
    const tether::Colouring c = tether::colour_items(p, 2, std::vector<float>(n * n, 1.0f));
    for (uint32_t colour = 0; colour < c.colours(); ++colour) {
        const uint32_t begin = c.begin[colour], end = c.begin[colour + 1], half = (begin + end) / 2;
        uint32_t first_max = 0, second_min = UINT32_MAX, previous_lowest = 0;
        for (uint32_t k = begin; k < end; ++k) {
            const uint32_t a = p[c.order[k] * 2], b = p[c.order[k] * 2 + 1];
            EXPECT_GE(std::min(a, b), previous_lowest) << "colour " << colour << " position " << k - begin;
            previous_lowest = std::min(a, b);
            if (k < half) first_max = std::max(first_max, std::max(a, b));
            else second_min = std::min(second_min, std::min(a, b));
        }
        EXPECT_LE(first_max, second_min + n + 1) << "colour " << colour;
    }
}

TEST(Colouring, RandomTrianglesArePartitioned) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<uint32_t> pick(0, 199);
    std::vector<uint32_t> p;
    for (int i = 0; i < 3000; ++i) {
        uint32_t a = pick(rng), b = pick(rng), c = pick(rng);
        while (b == a) b = pick(rng);
        while (c == a || c == b) c = pick(rng);
        p.insert(p.end(), {a, b, c});
    }
    const tether::Colouring c = tether::colour_items(p, 3, std::vector<float>(200, 1.0f));
    expect_partition(c, p, 3);
    EXPECT_GT(c.colours(), 64u);  // dense enough to need a second word of colours
}

TEST(Colouring, ItemsSharingOnlyAnImmovableParticleShareAColour) {
    // A hundred attachments to one held particle 0, each to its own particle.
    std::vector<uint32_t> p;
    for (uint32_t i = 1; i <= 100; ++i) p.insert(p.end(), {0, i});
    std::vector<float> inv_mass(101, 1.0f);
    inv_mass[0] = 0;
    const tether::Colouring c = tether::colour_items(p, 2, inv_mass);
    expect_partition_ignoring(c, p, 2, 0);
    EXPECT_EQ(c.colours(), 1u);
    inv_mass[0] = 1;  // movable, every item conflicts with every other
    EXPECT_EQ(tether::colour_items(p, 2, inv_mass).colours(), 100u);
}

TEST(Colouring, BatchRangesAreIndependentAndCoverEveryActiveItem) {
    tether::ConstraintBatch batch(&kItemKind);
    const uint32_t items = add_grid(batch, 16, [](uint32_t i) { return i % 3 == 0 ? 1u : 0u; });
    batch.prepare({2, 4}, true, tether::Solver::coloured, std::vector<float>(256, 1.0f));
    uint32_t covered = 0;
    for (const auto &r : batch.ranges()) {
        EXPECT_TRUE(r.independent);
        std::set<uint32_t> touched;
        for (uint32_t s = r.begin; s < r.end; ++s) {
            const Item &item = *reinterpret_cast<const Item *>(batch.slot(s));
            EXPECT_TRUE(touched.insert(item.a).second);
            EXPECT_TRUE(touched.insert(item.b).second);
        }
        covered += r.end - r.begin;
    }
    EXPECT_EQ(covered, items);
    EXPECT_EQ(batch.active_in_pass(3), (items + 2) / 3);  // group 1's items
}

TEST(Colouring, LargeBatchesAreCutIntoNestedCellsSmallestFirst) {
    using tether::ConstraintBatch;
    auto prepared = [](uint32_t n, ConstraintBatch &batch) {
        const uint32_t items = add_grid(batch, n, [](uint32_t) { return 0u; });
        batch.prepare({4}, true, tether::Solver::coloured, std::vector<float>(n * n, 1.0f));
        return items;
    };
    const uint32_t n = 128, particles = n * n;
    ConstraintBatch batch(&kItemKind);
    const uint32_t items = prepared(n, batch);
    ASSERT_GE(items, ConstraintBatch::kDomainItems);
    auto domain = [&](uint32_t q) { return uint32_t(uint64_t(q) * ConstraintBatch::kDomains / particles); };
    uint32_t covered = 0;
    std::map<uint32_t, uint32_t> items_in_cells_of_size;
    std::pair<uint32_t, uint32_t> previous{1, 0};  // (size, first) of the last cell
    for (const ConstraintBatch::Range &r : batch.ranges()) {
        EXPECT_TRUE(r.independent);
        ASSERT_TRUE(r.in_cell());
        const uint32_t size = r.last_domain - r.first_domain + 1;
        // An aligned block: 1, 2, 4 or 8 domains starting at a multiple of its size.
        EXPECT_EQ(size & (size - 1), 0u);
        EXPECT_EQ(r.first_domain % size, 0u);
        EXPECT_LE(r.last_domain, ConstraintBatch::kDomains - 1);
        // Smaller cells first, each size left to right: a cell follows every cell inside it.
        const std::pair<uint32_t, uint32_t> cell{size, r.first_domain};
        EXPECT_GE(cell, previous);
        previous = cell;
        std::set<uint32_t> touched;
        for (uint32_t s = r.begin; s < r.end; ++s) {
            const Item &item = *reinterpret_cast<const Item *>(batch.slot(s));
            EXPECT_TRUE(touched.insert(item.a).second && touched.insert(item.b).second);
            const uint32_t lo = std::min(domain(item.a), domain(item.b)), hi = std::max(domain(item.a), domain(item.b));
            EXPECT_GE(lo, r.first_domain);
            EXPECT_LE(hi, r.last_domain);
            // The smallest such cell: the item straddles its two halves.
            if (size > 1) {
                EXPECT_LT(lo, r.first_domain + size / 2) << "fits the cell's right half";
                EXPECT_GE(hi, r.first_domain + size / 2) << "fits the cell's left half";
            }
            ++items_in_cells_of_size[size];
        }
        covered += r.end - r.begin;
    }
    EXPECT_EQ(covered, items);
    // The reference cloth's domains are stretches of 16 rows; each of the 7
    // cuts between them is crossed by a row's vertical and diagonal sticks:
    // 4 cuts inside pairs, 2 inside fours, 1 in the middle.
    EXPECT_EQ(items_in_cells_of_size[2], 4 * (2 * n - 1));
    EXPECT_EQ(items_in_cells_of_size[4], 2 * (2 * n - 1));
    EXPECT_EQ(items_in_cells_of_size[8], 1 * (2 * n - 1));
    EXPECT_EQ(items_in_cells_of_size[1], items - 7 * (2 * n - 1));

    ConstraintBatch small(&kItemKind);
    ASSERT_LT(prepared(32, small), ConstraintBatch::kDomainItems);
    for (const ConstraintBatch::Range &r : small.ranges()) EXPECT_FALSE(r.in_cell());
}
