#pragma once
// The divergence watchdog: after every step, one pass over the particles
// checks that positions are finite and that the kinetic energy has not run
// away. It tells divergence from inaccuracy by scale, not by error: a run is
// diverged when its kinetic energy exceeds a thousand times the scene's own
// energy scale (what it started with, plus what gravity could give its mass
// across its size, plus its mass moving its size in a second — so a scene
// without gravity has a scale too — plus what a free fall of the time run
// since gives it, so a long fall is no runaway), which an inaccurate but
// bounded run never reaches. The scale is taken again when the scene edits
// itself. It
// also stops a state that leaves float's safe range (|x| > kMaxPosition),
// before a squared distance overflows into NaN, and refuses to start from one.
// The per-step pass runs in float for speed; whatever it flags is confirmed
// in double, so a float overflow of a legitimate sum is no divergence.
#include "core/particles.h"

#include <cstdint>
#include <string>

namespace tether {

struct Divergence {
    uint64_t step = 0;
    uint32_t particle = 0;  // 0-based; the worst one
    std::string reason;     // "positions are not finite", "runaway kinetic energy", ...
    double kinetic_energy = 0, energy_scale = 0;
};

class Watchdog {
public:
    // Sets the energy scale from the state before the first step; false, with
    // *out filled, when that state is already not finite or out of range.
    bool arm(const Particles &p, const float gravity[3], double dt, uint64_t step, Divergence *out);
    bool armed() const { return armed_; }
    // The scene changed the state itself (added particles, set a velocity):
    // the scale is taken again before the next check.
    void disarm() { armed_ = false; }
    // False, with *out filled, when the state has diverged.
    bool check(const Particles &p, double dt, uint64_t step, Divergence *out) const;

    static constexpr double kRunawayFactor = 1e3;
    // Beyond this (m) two positions' squared distance may overflow float.
    static constexpr double kMaxPosition = 1e18;

private:
    // The kinetic energy that trips it `steps` steps after arming.
    double limit(double dt, uint64_t steps) const;

    bool armed_ = false;
    double energy_scale_ = 0;
    double mass_ = 0, gravity_ = 0;  // |g|
    uint64_t armed_step_ = 0;
};

}  // namespace tether
