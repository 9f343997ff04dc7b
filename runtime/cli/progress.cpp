#include "cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace tether::cli {

Progress::Progress(long long total)
    : total_(total), shown_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()), last_() {}

Progress::~Progress() {
    if (shown_) std::fputs("\r\033[K", stderr);
}

void Progress::update(long long done) {
    if (!shown_ || total_ <= 0) return;
    const auto now = std::chrono::steady_clock::now();
    // The first step shows at once; then five updates a second are plenty.
    if (done > 1 && done < total_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double seconds = std::chrono::duration<double>(now - start_).count();
    const double ms_per_step = 1000 * seconds / double(done);
    std::fprintf(stderr, "\rtether run: step %lld/%lld (%.0f%%), %.3g ms/step, %.0f s left\033[K", done, total_,
                 100.0 * double(done) / double(total_), ms_per_step, ms_per_step * double(total_ - done) / 1000);
    std::fflush(stderr);
}

}  // namespace tether::cli
