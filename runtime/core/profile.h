#pragma once
// Time per stage of the step, when asked for: the clock is read around each
// stage's call (once per kind and pass), never inside a kernel. Off, a stage
// costs one null-pointer test.
#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tether {

class Profile {
public:
    struct Stage {
        std::string name;  // "integration", "constraint stick", "detect ccd_world", ...
        double ms = 0;
        uint64_t calls = 0;
    };
    using clock = std::chrono::steady_clock;

    // The stage for a kind (or for a fixed name, key = nullptr), created on first use.
    size_t stage(const void *key, const std::string &name);
    void add(size_t stage, clock::time_point since) {
        stages_[stage].ms += std::chrono::duration<double, std::milli>(clock::now() - since).count();
        ++stages_[stage].calls;
    }
    const std::vector<Stage> &stages() const { return stages_; }

private:
    std::vector<Stage> stages_;
    std::map<std::pair<const void *, std::string>, size_t> index_;
};

// Times a scope into a stage when there is a profile.
class StageTimer {
public:
    StageTimer(Profile *p, const void *key, const char *what, const char *name)
        : p_(p), stage_(p ? p->stage(key, std::string(what) + name) : 0), start_(p ? Profile::clock::now()
                                                                                  : Profile::clock::time_point{}) {}
    ~StageTimer() {
        if (p_) p_->add(stage_, start_);
    }
    StageTimer(const StageTimer &) = delete;
    StageTimer &operator=(const StageTimer &) = delete;

private:
    Profile *p_;
    size_t stage_;
    Profile::clock::time_point start_;
};

}  // namespace tether
