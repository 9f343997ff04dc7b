#include "cli/shard.h"

#include "cli/options.h"

namespace tether::cli {

bool parse_shard(const std::string &text, Shard *out, std::string *error) {
    const size_t slash = text.find('/');
    long long index = 0, count = 0;
    if (slash == std::string::npos || !parse_whole(text.substr(0, slash), 0, 1LL << 30, &index) ||
        !parse_whole(text.substr(slash + 1), 1, 1LL << 30, &count))
        return *error = "expected I/N, whole numbers with 0 <= I < N (shard I of N, from 0)", false;
    if (index >= count)
        return *error = "shard index " + std::to_string(index) + " is not below the shard count (shards count from 0)", false;
    *out = {size_t(index), size_t(count)};
    return true;
}

}  // namespace tether::cli
