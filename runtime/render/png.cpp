#include "render/png.h"

#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace tether::render {

std::vector<uint8_t> encode_png(const Image &image) {
    // Trying all five row filters (stb's default) cost three times as long as
    // one fixed filter on our pictures and gave larger files: flat backgrounds
    // and thin lines compress best unfiltered.
    stbi_write_force_png_filter = 0;
    std::vector<uint8_t> bytes;
    stbi_write_png_to_func(
        [](void *context, void *data, int size) {
            auto *out = static_cast<std::vector<uint8_t> *>(context);
            out->insert(out->end(), static_cast<uint8_t *>(data), static_cast<uint8_t *>(data) + size);
        },
        &bytes, image.width, image.height, 4, image.rgba.data(), image.width * 4);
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
