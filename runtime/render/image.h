#pragma once
// Pixels in memory: 8-bit RGBA, rows top to bottom.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tether::render {

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // width · height · 4 bytes

    const uint8_t *pixel(int x, int y) const { return rgba.data() + (size_t(y) * width + x) * 4; }
    uint8_t *pixel(int x, int y) { return rgba.data() + (size_t(y) * width + x) * 4; }
};

// A rectangle of pixels, [x0, x1) × [y0, y1), y down.
struct Rect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float width() const { return x1 - x0; }
    float height() const { return y1 - y0; }
};

}  // namespace tether::render
