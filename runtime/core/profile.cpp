#include "core/profile.h"

namespace tether {

size_t Profile::stage(const void *key, const std::string &name) {
    auto [it, added] = index_.try_emplace({key, name}, stages_.size());
    if (added) stages_.push_back({name});
    return it->second;
}

}  // namespace tether
