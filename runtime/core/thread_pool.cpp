#include "core/thread_pool.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define TETHER_PAUSE() _mm_pause()
#else
#define TETHER_PAUSE() ((void)0)
#endif

namespace tether {

namespace {
constexpr int kSpins = 2000;  // tens of microseconds: the gap between two ranges of a pass
}

ThreadPool::ThreadPool(uint32_t threads) {
    for (uint32_t w = 1; w < threads; ++w) workers_.emplace_back([this, w] { work(w); });
}

ThreadPool::~ThreadPool() {
    stop_.store(true);
    generation_.fetch_add(1);
    generation_.notify_all();
    for (std::thread &t : workers_) t.join();
}

void ThreadPool::run(Job job, void *context) {
    job_ = job;
    context_ = context;
    running_.store(uint32_t(workers_.size()), std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    job(context, 0, size());
    for (int spin = 0; running_.load(std::memory_order_acquire) != 0; ++spin)
        if (spin < kSpins) TETHER_PAUSE();
        else std::this_thread::yield();
}

void ThreadPool::work(uint32_t worker) {
    uint64_t seen = 0;
    for (;;) {
        uint64_t now = generation_.load(std::memory_order_acquire);
        for (int spin = 0; now == seen && spin < kSpins; ++spin) {
            TETHER_PAUSE();
            now = generation_.load(std::memory_order_acquire);
        }
        if (now == seen) {
            generation_.wait(seen, std::memory_order_acquire);
            continue;
        }
        seen = now;
        if (stop_.load()) return;
        job_(context_, worker, size());
        running_.fetch_sub(1, std::memory_order_release);
    }
}

}  // namespace tether
