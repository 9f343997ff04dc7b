#pragma once
// How long and how much memory a Lua state's scripts may take (--timeout,
// --max-memory), so a runaway scene fails with a message instead of hanging
// a CI machine or exhausting its memory.
//
// Memory: the state's allocator counts every byte Lua holds and refuses to
// grow past the cap; Lua then raises its "not enough memory", which
// explain() names the limit in. Time: a count hook checks the wall clock
// every few thousand instructions and raises "timeout: ..."; once the time
// is up it raises at every instruction, so a script that catches the error
// in a loop still ends. C code the hook cannot interrupt (one huge step, a
// pathological string pattern) is covered by check() between steps and, as
// a last resort, by a watchdog thread that ends the process with the
// message and exit status 1 when the time is up by a grace period.
#include <lua.hpp>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace tether::lua {

class Limits {
public:
    // 0 means no limit. The state must be created with lua_newstate(allocate, this).
    Limits(double timeout_seconds, size_t max_bytes);
    ~Limits();
    Limits(const Limits &) = delete;
    Limits &operator=(const Limits &) = delete;

    static void *allocate(void *ud, void *ptr, size_t old_size, size_t new_size) noexcept;
    // The limits of a state made with allocate(), else nullptr (the stock interpreter's).
    static Limits *of(lua_State *L);

    // Starts the clock and the cap, once: after the state's own set-up,
    // before scripts run.
    void start(lua_State *L);
    // Raises the timeout error in L if the time is up (for long loops in C).
    static void check(lua_State *L);
    // The timeout message once the time is up, else empty.
    std::string expired() const;
    // Lua's "not enough memory" with the limit named, when the cap was what refused.
    std::string explain(const std::string &message) const;

    size_t bytes() const { return bytes_; }

private:
    static void hook(lua_State *L, lua_Debug *);
    void backstop();

    const double timeout_;
    const size_t max_bytes_;
    size_t bytes_ = 0;
    bool capped_ = false, refused_ = false;
    std::chrono::steady_clock::time_point deadline_{};
    std::mutex mutex_;
    std::condition_variable done_;
    bool finished_ = false;
    std::thread backstop_;
};

}  // namespace tether::lua
