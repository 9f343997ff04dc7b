// PNG encoding: the picture's halves are deflated apart and joined, so every
// height (one row, an odd count) must decode to the very pixels, and the
// same pixels must give the same bytes.
#include "render/png.h"

#include <stb_image.h>
#include <zlib.h>

#include <gtest/gtest.h>

#include <string>

namespace {

using tether::render::Image;

// A pattern that differs pixel to pixel, so a row out of place shows.
Image pattern(int width, int height) {
    Image image{width, height, std::vector<uint8_t>(size_t(width) * height * 4)};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            uint8_t *p = image.pixel(x, y);
            p[0] = uint8_t(x * 37 + y), p[1] = uint8_t(y * 11), p[2] = uint8_t(x ^ y), p[3] = 255;
        }
    return image;
}

// The IDAT stream inflated by zlib itself, which checks its Adler-32 (stb's
// decoder does not); empty when it is not a valid zlib stream.
std::vector<uint8_t> inflate_idat(const std::vector<uint8_t> &png, size_t raw_size) {
    std::vector<uint8_t> stream;
    for (size_t at = 8; at + 12 <= png.size();) {
        const size_t length = size_t(png[at]) << 24 | size_t(png[at + 1]) << 16 | size_t(png[at + 2]) << 8 | png[at + 3];
        if (std::string(png.begin() + long(at) + 4, png.begin() + long(at) + 8) == "IDAT")
            stream.insert(stream.end(), png.begin() + long(at) + 8, png.begin() + long(at + 8 + length));
        at += 12 + length;
    }
    std::vector<uint8_t> raw(raw_size);
    uLongf size = uLongf(raw_size);
    if (uncompress(raw.data(), &size, stream.data(), uLong(stream.size())) != Z_OK || size != raw_size) return {};
    return raw;
}

TEST(Png, EveryHeightDecodesToTheSamePixels) {
    for (auto [w, h] : {std::pair{1, 1}, {3, 1}, {1, 2}, {5, 7}, {16, 17}, {640, 361}}) {
        const Image image = pattern(w, h);
        const std::vector<uint8_t> png = tether::render::encode_png(image);
        int dw = 0, dh = 0, channels = 0;
        uint8_t *decoded = stbi_load_from_memory(png.data(), int(png.size()), &dw, &dh, &channels, 4);
        ASSERT_NE(decoded, nullptr) << w << "x" << h << ": " << stbi_failure_reason();
        EXPECT_EQ(dw, w);
        EXPECT_EQ(dh, h);
        EXPECT_TRUE(std::equal(image.rgba.begin(), image.rgba.end(), decoded)) << w << "x" << h;
        stbi_image_free(decoded);
        // Rows of a filter byte and RGB.
        EXPECT_EQ(inflate_idat(png, size_t(h) * (1 + 3 * size_t(w))).size(), size_t(h) * (1 + 3 * size_t(w)))
            << w << "x" << h << ": not one valid zlib stream";
    }
}

TEST(Png, SamePixelsGiveTheSameBytes) {
    EXPECT_EQ(tether::render::encode_png(pattern(200, 101)), tether::render::encode_png(pattern(200, 101)));
}

}  // namespace
