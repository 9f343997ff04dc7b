#pragma once
// What a picture shows of a world at one moment, copied out in world
// coordinates: the kinds' drawings (World::draw) and the particles. A copy,
// so a film strip can keep frames and fit one camera to all of them.
#include "core/world.h"
#include "render/camera.h"

#include <array>
#include <cstdint>
#include <vector>

namespace tether::render {

struct SceneCapture {
    struct Line {
        std::array<float, 3> a, b;  // a == b: a dot
        uint32_t rgba;
    };
    struct Triangle {
        std::array<float, 3> a, b, c;
        uint32_t rgba;
    };
    std::vector<Line> lines;
    std::vector<Triangle> triangles;
    Points particles;
    std::vector<uint8_t> immovable;  // per particle: inverse mass 0
    uint64_t step = 0;
    double time = 0;     // simulated seconds
    Vec3 up{0, 1, 0};    // against gravity, for a fitted camera

    // What the camera is fitted to: the particles, the things that move; or,
    // with none, every point drawn. World pieces (a floor) may reach outside.
    Points subject() const;
};

SceneCapture capture_scene(World &world);

}  // namespace tether::render
