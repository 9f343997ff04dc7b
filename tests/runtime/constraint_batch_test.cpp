// A kind's items are ordered so that each relaxation pass projects a prefix:
// groups wanting more passes first, build order kept within a pass count,
// inert items (all particles immovable) last and never projected.
#include "core/constraint_batch.h"

#include <gtest/gtest.h>

#include <cstring>

namespace {

struct Item {
    uint32_t tag;
};
const tether_constraint_kind kind = {sizeof(tether_constraint_kind), "tagged", "", sizeof(Item), nullptr, 0,
                                     nullptr, nullptr, nullptr, nullptr, nullptr};

uint32_t tag_at(tether::ConstraintBatch &b, uint32_t slot) {
    return static_cast<Item *>(b.items())[slot].tag;
}

}  // namespace

TEST(ConstraintBatch, PassesProjectAPrefixOrderedByGroupPassCount) {
    tether::ConstraintBatch b(&kind);
    const std::vector<uint32_t> passes = {2, 5, 1};  // groups 0, 1, 2
    const uint32_t groups[] = {0, 1, 2, 1, 0, 0};
    for (uint32_t i = 0; i < 6; ++i) {
        const Item item{i};
        b.add(&item, {}, groups[i], false);
    }
    b.prepare(passes, true, tether::Solver::gauss_seidel, {});
    // group 1 (5 passes): items 1, 3; group 0 (2): 0, 4, 5; group 2 (1): 2.
    const uint32_t expected[] = {1, 3, 0, 4, 5, 2};
    for (uint32_t slot = 0; slot < 6; ++slot) EXPECT_EQ(tag_at(b, slot), expected[slot]) << slot;
    EXPECT_EQ(b.active_in_pass(0), 6u);
    EXPECT_EQ(b.active_in_pass(1), 5u);
    EXPECT_EQ(b.active_in_pass(2), 2u);
    EXPECT_EQ(b.active_in_pass(4), 2u);
    EXPECT_EQ(b.active_in_pass(5), 0u);
}

TEST(ConstraintBatch, InertItemsAreKeptButNeverProjected) {
    tether::ConstraintBatch b(&kind);
    for (uint32_t i = 0; i < 4; ++i) {
        const Item item{i};
        b.add(&item, {}, 0, i == 1);
    }
    b.prepare({3}, true, tether::Solver::gauss_seidel, {});
    EXPECT_EQ(b.size(), 4u);
    EXPECT_EQ(b.inert(), 1u);
    EXPECT_EQ(b.active_in_pass(0), 3u);
    EXPECT_EQ(b.active_in_pass(2), 3u);
    EXPECT_EQ(tag_at(b, 3), 1u);
}

TEST(ConstraintBatch, IdsFindTheirRecordAfterReordering) {
    tether::ConstraintBatch b(&kind);
    std::vector<uint32_t> ids;
    for (uint32_t i = 0; i < 5; ++i) {
        const Item item{100 + i};
        ids.push_back(b.add(&item, {}, i % 2, false));
    }
    b.prepare({1, 4}, true, tether::Solver::gauss_seidel, {});
    for (uint32_t i = 0; i < 5; ++i) EXPECT_EQ(static_cast<Item *>(b.item(ids[i]))->tag, 100 + i);
}
