#include "render/png.h"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <thread>

namespace tether::render {

namespace {

void put32(std::vector<uint8_t> &out, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(uint8_t(v >> shift));
}

// A chunk: length, type, data, and the CRC of type and data.
void chunk(std::vector<uint8_t> &out, const char type[4], const uint8_t *data, size_t size) {
    put32(out, uint32_t(size));
    const size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + size);
    put32(out, uint32_t(crc32(0, out.data() + start, uInt(size + 4))));
}

// Rows [y0, y1) as PNG scanlines, deflated on their own: RGB, each row after
// its filter byte 0 (none), since flat backgrounds and thin lines want no
// filter. zlib at level 1 took a quarter of the time of stb_image_write's own
// deflate at its lowest level (5), and made a smaller file; no row filter and
// level 1 also beat the sub and up filters, RLE and Huffman-only
// (snapshot_bench). All but the last piece end with a full flush: on a byte
// boundary, not final, so the pieces join into one deflate stream.
struct Piece {
    std::vector<uint8_t> deflated;
    uLong adler = 0, raw_size = 0;
};

Piece deflate_rows(const Image &image, int y0, int y1, bool last) {
    const size_t row = size_t(image.width) * 3 + 1;
    std::vector<uint8_t> raw(row * size_t(y1 - y0));
    for (int y = y0; y < y1; ++y) {
        uint8_t *out = raw.data() + row * size_t(y - y0);
        *out++ = 0;
        const uint8_t *in = image.pixel(0, y);
        for (int x = 0; x < image.width; ++x, in += 4, out += 3) std::memcpy(out, in, 3);
    }
    Piece piece;
    piece.raw_size = uLong(raw.size());
    piece.adler = adler32(adler32(0, nullptr, 0), raw.data(), uInt(raw.size()));
    z_stream z{};
    deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY);  // raw deflate: the header is the caller's
    piece.deflated.resize(deflateBound(&z, uLong(raw.size())) + 16);  // + a flush's empty block
    z.next_in = raw.data();
    z.avail_in = uInt(raw.size());
    z.next_out = piece.deflated.data();
    z.avail_out = uInt(piece.deflated.size());
    deflate(&z, last ? Z_FINISH : Z_FULL_FLUSH);
    piece.deflated.resize(z.total_out);
    deflateEnd(&z);
    return piece;
}

}  // namespace

std::vector<uint8_t> encode_png(const Image &image) {
    // Two halves at once, as pigz does: on two cores the 960×540 cloth
    // snapshot encodes in 0.55 of the time, 1% larger.
    const int half = image.height / 2;
    Piece top;
    std::thread top_thread([&] { top = deflate_rows(image, 0, half, false); });
    const Piece bottom = deflate_rows(image, half, image.height, true);
    top_thread.join();

    std::vector<uint8_t> zlib = {0x78, 0x01};  // deflate, 32 KiB window, fastest
    zlib.insert(zlib.end(), top.deflated.begin(), top.deflated.end());
    zlib.insert(zlib.end(), bottom.deflated.begin(), bottom.deflated.end());
    put32(zlib, uint32_t(adler32_combine(top.adler, bottom.adler, z_off_t(bottom.raw_size))));

    std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<uint8_t> header;
    put32(header, uint32_t(image.width));
    put32(header, uint32_t(image.height));
    header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, no filter choice, no interlace
    chunk(png, "IHDR", header.data(), header.size());
    chunk(png, "IDAT", zlib.data(), zlib.size());
    chunk(png, "IEND", nullptr, 0);
    return png;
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
