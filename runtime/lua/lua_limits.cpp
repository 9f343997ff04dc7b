#include "lua/lua_limits.h"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace tether::lua {

namespace {

// Instructions between clock checks: a check costs ~20 ns, 10,000 simple
// instructions take ~50 µs, so the hook costs under 0.1%.
constexpr int kInstructionsPerCheck = 10000;

}  // namespace

Limits::Limits(double timeout_seconds, size_t max_bytes) : timeout_(timeout_seconds), max_bytes_(max_bytes) {}

Limits::~Limits() {
    if (!backstop_.joinable()) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        finished_ = true;
    }
    done_.notify_one();
    backstop_.join();
}

void *Limits::allocate(void *ud, void *ptr, size_t old_size, size_t new_size) noexcept {
    auto *self = static_cast<Limits *>(ud);
    const size_t held = ptr ? old_size : 0;  // without ptr, old_size is a type tag
    if (new_size == 0) {
        std::free(ptr);
        self->bytes_ -= held;
        return nullptr;
    }
    // Lua requires that shrinking never fails; only growth is capped.
    if (self->capped_ && new_size > held && self->bytes_ - held + new_size > self->max_bytes_) {
        self->refused_ = true;
        return nullptr;
    }
    void *block = std::realloc(ptr, new_size);
    if (block) self->bytes_ = self->bytes_ - held + new_size;
    return block;
}

Limits *Limits::of(lua_State *L) {
    void *ud = nullptr;
    return lua_getallocf(L, &ud) == &Limits::allocate ? static_cast<Limits *>(ud) : nullptr;
}

void Limits::start(lua_State *L) {
    refused_ = false;
    capped_ = max_bytes_ > 0;
    if (timeout_ <= 0) return;
    deadline_ = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       std::chrono::duration<double>(timeout_));
    lua_sethook(L, &Limits::hook, LUA_MASKCOUNT, kInstructionsPerCheck);
    backstop_ = std::thread(&Limits::backstop, this);
}

std::string Limits::expired() const {
    if (timeout_ <= 0 || std::chrono::steady_clock::now() < deadline_) return "";
    char text[128];
    std::snprintf(text, sizeof text, "timeout: the script ran longer than its limit of %g s (--timeout)", timeout_);
    return text;
}

void Limits::check(lua_State *L) {
    const Limits *self = of(L);
    if (!self) return;
    const std::string message = self->expired();
    if (!message.empty()) luaL_error(L, "%s", message.c_str());
}

void Limits::hook(lua_State *L, lua_Debug *) {
    const Limits *self = of(L);
    if (!self || self->expired().empty()) return;
    // From now on at every instruction: a script that catches the error and
    // carries on meets it again at once, up to its outermost level.
    lua_sethook(L, &Limits::hook, LUA_MASKCOUNT, 1);
    check(L);
}

std::string Limits::explain(const std::string &message) const {
    if (!refused_ || message.find("not enough memory") == std::string::npos) return message;
    char text[96];
    std::snprintf(text, sizeof text, " (the script reached its limit of %zu MB, --max-memory)", max_bytes_ >> 20);
    return message + text;
}

// What the hook cannot reach: C code running past the deadline. The grace
// lets the hook and check() end the script cleanly first.
void Limits::backstop() {
    const auto grace = std::chrono::seconds(5);
    std::unique_lock<std::mutex> lock(mutex_);
    if (done_.wait_until(lock, deadline_ + grace, [this] { return finished_; })) return;
    const std::string message = expired() + "; stuck in C code, so the process ends here\n";
    std::fputs(("tether: " + message).c_str(), stderr);
    std::fflush(stderr);
    _exit(1);
}

}  // namespace tether::lua
