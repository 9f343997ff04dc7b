#pragma once
// A small fixed pool for splitting one independent range of items over the
// machine's cores. The caller works too; workers spin briefly between jobs
// (a step hands out dozens of short jobs) and then sleep on the atomic.
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace tether {

class ThreadPool {
public:
    using Job = void (*)(void *context, uint32_t worker, uint32_t workers);

    explicit ThreadPool(uint32_t threads);  // threads in all, the caller included
    ~ThreadPool();
    ThreadPool(const ThreadPool &) = delete;
    ThreadPool &operator=(const ThreadPool &) = delete;

    uint32_t size() const { return uint32_t(workers_.size()) + 1; }

    // Runs job(context, w, size()) for every w, the caller taking w = 0; returns when all are done.
    void run(Job job, void *context);

private:
    void work(uint32_t worker);

    std::vector<std::thread> workers_;
    Job job_ = nullptr;
    void *context_ = nullptr;
    std::atomic<uint64_t> generation_{0};
    std::atomic<uint32_t> running_{0};
    std::atomic<bool> stop_{false};
};

}  // namespace tether
