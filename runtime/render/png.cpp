#include "render/png.h"

#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace tether::render {

std::vector<uint8_t> encode_png(const Image &image) {
    // stb's defaults (every row tried with all five filters, compression
    // level 8) took three to four times as long on a snapshot of the 128×128
    // cloth as no filter at the lowest level stb honours (5), and made a file
    // 40% larger: flat backgrounds and thin lines want no filter (snapshot_bench).
    stbi_write_force_png_filter = 0;
    stbi_write_png_compression_level = 5;
    std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
    for (size_t i = 0, n = rgb.size() / 3; i < n; ++i)
        for (int k = 0; k < 3; ++k) rgb[3 * i + k] = image.rgba[4 * i + k];
    std::vector<uint8_t> bytes;
    stbi_write_png_to_func(
        [](void *context, void *data, int size) {
            auto *out = static_cast<std::vector<uint8_t> *>(context);
            out->insert(out->end(), static_cast<uint8_t *>(data), static_cast<uint8_t *>(data) + size);
        },
        &bytes, image.width, image.height, 3, rgb.data(), image.width * 3);
    return bytes;
}

bool write_png(const Image &image, const std::string &path, std::string *error) {
    const std::vector<uint8_t> bytes = encode_png(image);
    FILE *file = std::fopen(path.c_str(), "wb");
    // A full disk may only show when the buffer is flushed, at fclose.
    bool written = file && std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    written = file && std::fclose(file) == 0 && written;
    if (!written) *error = "cannot write '" + path + "': " + std::strerror(errno);
    return written;
}

}  // namespace tether::render
