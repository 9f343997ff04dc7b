#pragma once
// Triangle meshes from Wavefront OBJ files: `v x y z [w]` and `f` lines whose
// references are `i`, `i/t`, `i//n` or `i/t/n` (1-based, or negative: relative
// to the vertices read so far); polygons are split into a fan of triangles.
// Texture coordinates, normals, groups, objects, materials, smoothing, lines
// and points are skipped. Anything else, or a malformed or out-of-range
// number, is refused with "path:line: reason"; a file without faces too.
#include "geometry/aabb.h"

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tether::shapes {

struct Mesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<uint32_t, 3>> triangles;  // 0-based vertex indices
};

// Parses OBJ text; `name` (the path) starts every error message.
bool parse_obj(std::string_view text, const std::string &name, Mesh *mesh, std::string *error);

// Reads and parses a file.
bool load_obj(const std::string &path, Mesh *mesh, std::string *error);

}  // namespace tether::shapes
