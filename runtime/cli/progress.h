#pragma once
// The progress line of a long run, on stderr when it is a terminal (never in
// a pipe or a log): steps done, speed, time left; rewritten in place a few
// times a second and erased at the end.
#include <chrono>

namespace tether::cli {

class Progress {
public:
    explicit Progress(long long total);
    ~Progress();
    void update(long long done);

private:
    long long total_;
    bool shown_;
    std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace tether::cli
