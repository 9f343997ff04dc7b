#include "cli/shard.h"

#include "cli/options.h"

namespace tether::cli {

bool parse_shard(const std::string &text, Shard *out, std::string *error) {
    const size_t slash = text.find('/');
    long long index = 0, count = 0;
    if (slash == std::string::npos || !parse_whole(text.substr(0, slash), 1, 1LL << 30, &index) ||
        !parse_whole(text.substr(slash + 1), 1, 1LL << 30, &count))
        return *error = "expected I/N, whole numbers with 1 <= I <= N (shard I of N)", false;
    if (index > count) return *error = "shard index " + std::to_string(index) + " is past the shard count", false;
    *out = {size_t(index), size_t(count)};
    return true;
}

}  // namespace tether::cli
