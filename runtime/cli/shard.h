#pragma once
// --shard I/N: one of N deterministic pieces of an ordered list of work
// (scene-test files, benchmarks), so a CI matrix or an array job runs the
// pieces on separate machines and together they run everything exactly once.
#include <cstddef>
#include <string>
#include <vector>

namespace tether::cli {

struct Shard {
    size_t index = 0;  // 0 .. count - 1, as array job indices usually are
    size_t count = 1;
};

// Parses "I/N" with 0 <= I < N.
bool parse_shard(const std::string &text, Shard *out, std::string *error);

// Round robin over the list's order: item k (from 0) belongs to shard
// k mod N, so shards differ in size by at most one item.
template <class T>
std::vector<T> take_shard(const std::vector<T> &items, const Shard &shard) {
    std::vector<T> mine;
    for (size_t k = shard.index; k < items.size(); k += shard.count) mine.push_back(items[k]);
    return mine;
}

}  // namespace tether::cli
