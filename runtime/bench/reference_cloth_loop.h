#pragma once
// The reference cloth (scripts/cloth.lua) as a plain hand-written loop: no
// runtime, no plugins, no Lua. The baseline that Tether's own step is timed
// against, in the same process.
#include <cstdint>
#include <vector>

namespace tether::bench {

class ReferenceClothLoop {
public:
    ReferenceClothLoop(int n, int iterations);
    void step();  // Verlet, then `iterations` Gauss–Seidel passes in build order
    double rms_stretch() const;
    uint32_t sticks() const { return uint32_t(sticks_.size()); }

private:
    struct Stick {
        uint32_t a, b;
        float rest2, wa, wb;
    };
    int iterations_;
    float dt_ = 1.f / 60;
    std::vector<float> x_, y_, z_, px_, py_, pz_, w_;
    std::vector<Stick> sticks_;
};

}  // namespace tether::bench
