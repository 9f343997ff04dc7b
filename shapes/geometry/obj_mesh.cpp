#include "geometry/obj_mesh.h"

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tether::shapes {

namespace {

// Statements that carry nothing a collision mesh uses.
constexpr std::string_view kSkipped[] = {"vt", "vn", "vp", "o", "g", "s", "usemtl", "mtllib", "l", "p"};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<std::string_view> tokens(std::string_view line) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        const size_t start = i;
        while (i < line.size() && !is_space(line[i])) ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

bool parse_number(std::string_view s, double *out) {
    const char *end = s.data() + s.size();
    const auto [ptr, ec] = std::from_chars(s.data(), end, *out);
    return ec == std::errc() && ptr == end && std::isfinite(*out);
}

struct Reader {
    const std::string &name;
    Mesh *mesh;
    std::string *error;
    size_t line = 0;

    bool fail(const std::string &why) {
        *error = name + ":" + std::to_string(line) + ": " + why;
        return false;
    }

    bool vertex(const std::vector<std::string_view> &t) {
        if (t.size() != 4 && t.size() != 5)
            return fail("'v' needs x y z (and an optional w), got " + std::to_string(t.size() - 1) + " values");
        double c[3];
        for (int k = 0; k < 3; ++k)
            if (!parse_number(t[k + 1], &c[k])) return fail("'v' coordinate '" + std::string(t[k + 1]) + "' is not a finite number");
        double w;
        if (t.size() == 5 && !parse_number(t[4], &w)) return fail("'v' weight '" + std::string(t[4]) + "' is not a finite number");
        mesh->vertices.emplace_back(c[0], c[1], c[2]);
        return true;
    }

    // A face reference's vertex index, 0-based; the texture and normal parts are not used.
    bool reference(std::string_view ref, uint32_t *index) {
        const std::string_view head = ref.substr(0, ref.find('/'));
        long long i = 0;
        const auto [ptr, ec] = std::from_chars(head.data(), head.data() + head.size(), i);
        const size_t n = mesh->vertices.size();
        if (ec == std::errc::result_out_of_range)
            return fail("face reference '" + std::string(ref) + "': vertex index out of range");
        if (head.empty() || ec != std::errc() || ptr != head.data() + head.size())
            return fail("face reference '" + std::string(ref) + "' does not start with a vertex index");
        if (i == 0) return fail("face reference '" + std::string(ref) + "': vertex index 0 (OBJ counts from 1)");
        // Negative indices count back from the last vertex read so far.
        const long long absolute = i > 0 ? i - 1 : (long long)n + i;
        if (absolute < 0 || absolute >= (long long)n)
            return fail("face reference '" + std::string(ref) + "': vertex " + std::to_string(i) + " is out of range (" +
                        std::to_string(n) + " vertices read so far)");
        *index = uint32_t(absolute);
        return true;
    }

    bool face(const std::vector<std::string_view> &t) {
        if (t.size() < 4) return fail("'f' needs at least 3 vertices, got " + std::to_string(t.size() - 1));
        std::vector<uint32_t> corners(t.size() - 1);
        for (size_t k = 0; k < corners.size(); ++k) {
            if (!reference(t[k + 1], &corners[k])) return false;
            for (size_t j = 0; j < k; ++j)
                if (corners[j] == corners[k])
                    return fail("'f' uses vertex " + std::to_string(corners[k] + 1) + " twice");
        }
        for (size_t k = 1; k + 1 < corners.size(); ++k) mesh->triangles.push_back({corners[0], corners[k], corners[k + 1]});
        return true;
    }

    bool statement(std::string_view text) {
        text = text.substr(0, text.find('#'));
        const std::vector<std::string_view> t = tokens(text);
        if (t.empty()) return true;
        if (t[0] == "v") return vertex(t);
        if (t[0] == "f") return face(t);
        for (std::string_view skipped : kSkipped)
            if (t[0] == skipped) return true;
        std::string shown(t[0].substr(0, 40));
        for (char &c : shown)
            if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
        return fail("unknown statement '" + shown + "'");
    }
};

}  // namespace

bool parse_obj(std::string_view text, const std::string &name, Mesh *mesh, std::string *error) {
    *mesh = {};
    Reader r{name, mesh, error};
    for (size_t start = 0; start <= text.size();) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        ++r.line;
        if (!r.statement(text.substr(start, end - start))) return false;
        start = end + 1;
    }
    if (mesh->triangles.empty()) {
        *error = name + ": no faces (a mesh needs at least one 'f' line)";
        return false;
    }
    return true;
}

bool load_obj(const std::string &path, Mesh *mesh, std::string *error) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
        *error = path + ": not a regular file";
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        *error = path + ": cannot open: " + std::strerror(errno);
        return false;
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        *error = path + ": read error";
        return false;
    }
    return parse_obj(text.str(), path, mesh, error);
}

}  // namespace tether::shapes
