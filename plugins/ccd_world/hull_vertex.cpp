#include "hull_vertex.h"

#include "geometry/barycentric.h"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>

namespace ccd_world {

using tether::shapes::Vec3;

constexpr double kWhole = 16777215;  // the largest whole number a float holds exactly

const tether_param kParams[] = {
    {"a", TETHER_PARTICLE, offsetof(HullVertex, particle[0]), 0, 0, 0, 0, "first particle of the blend"},
    {"b", TETHER_PARTICLE, offsetof(HullVertex, particle[1]), 0, 0, 0, 0, "second particle (repeat a for fewer)"},
    {"c", TETHER_PARTICLE, offsetof(HullVertex, particle[2]), 0, 0, 0, 0, "third particle (repeat one for fewer)"},
    {"d", TETHER_PARTICLE, offsetof(HullVertex, particle[3]), 0, 0, 0, 0, "fourth particle (repeat one for fewer)"},
    {"wa", TETHER_NUMBER, offsetof(HullVertex, weight[0]), 0, TETHER_DERIVED, -1e6, 1e6,
     "weight of a; weights sum to 1; default: from 'at', else 1 on a"},
    {"wb", TETHER_NUMBER, offsetof(HullVertex, weight[1]), 0, TETHER_DERIVED, -1e6, 1e6, "weight of b (default 0)"},
    {"wc", TETHER_NUMBER, offsetof(HullVertex, weight[2]), 0, TETHER_DERIVED, -1e6, 1e6, "weight of c (default 0)"},
    {"wd", TETHER_NUMBER, offsetof(HullVertex, weight[3]), 0, TETHER_DERIVED, -1e6, 1e6, "weight of d (default 0)"},
    {"at", TETHER_VEC3, offsetof(HullVertex, at), 0, TETHER_DERIVED, -1e30, 1e30,
     "the vertex's position now; its weights are derived from the particles' positions (instead of wa..wd)"},
    {"body", TETHER_NUMBER, offsetof(HullVertex, body), TETHER_REQUIRED, 0, 0, kWhole,
     "whole number: vertices with one body number form one convex hull"},
    {"radius", TETHER_NUMBER, offsetof(HullVertex, radius), 0, 0, 0, 1e6, "the hull grown by this, m"},
    {"friction_static", TETHER_NUMBER, offsetof(HullVertex, friction_static), 0, 0.5, 0, 100,
     "static Coulomb coefficient (a pair uses the geometric mean of its bodies')"},
    {"friction_kinetic", TETHER_NUMBER, offsetof(HullVertex, friction_kinetic), 0, 0.4, 0, 100,
     "kinetic Coulomb coefficient"},
    {"family", TETHER_NUMBER, offsetof(HullVertex, family), 0, 0, 0, kWhole,
     "whole number; bodies of one non-zero family never collide with each other"},
    {"epa", TETHER_BOOL, offsetof(HullVertex, epa), 0, 0, 0, 1,
     "use libccd's GJK+EPA instead of MPR where this body's core overlaps another's"},
};
const uint32_t kParamCount = std::size(kParams);

namespace {

int refuse(char *err, size_t size, const char *text) {
    std::snprintf(err, size, "hull_vertex: %s", text);
    return 1;
}

// Weights from `at`: over the different particles among a..d (a point,
// segment, triangle or tetrahedron), solved as barycentric coordinates; a
// repeated particle's weight goes to its first slot.
int derive_weights(const tether_particles &p, HullVertex &v, char *err, size_t err_size) {
    uint32_t distinct[4], slot_of[4], n = 0;
    for (uint32_t k = 0; k < 4; ++k) {
        uint32_t j = 0;
        while (j < n && distinct[j] != v.particle[k]) ++j;
        if (j == n) distinct[n++] = v.particle[k];
        slot_of[k] = j;
    }
    Vec3 simplex[4];
    double extent = 0;
    const Vec3 at(v.at[0], v.at[1], v.at[2]);
    for (uint32_t j = 0; j < n; ++j) {
        const uint32_t i = distinct[j];
        simplex[j] = Vec3(p.x[i], p.y[i], p.z[i]);
        extent = std::max(extent, (simplex[j] - at).norm());
    }
    const auto b = tether::shapes::barycentric(std::span<const Vec3>(simplex, n), at);
    static const char *what[] = {"", "point", "line", "plane", "space"};
    char text[200];
    if (b.degenerate) {
        std::snprintf(text, sizeof text, "its %u different particles %s, so 'at' cannot be written as their blend",
                      n, n == 2 ? "coincide" : n == 3 ? "are collinear" : "are coplanar");
        return refuse(err, err_size, text);
    }
    // Particles and `at` are floats: allow their rounding, no more.
    if (b.off > 1e-5 * std::max(1.0, extent)) {
        std::snprintf(text, sizeof text,
                      "'at' (%g, %g, %g) is %.3g m off the %s of its %u different particles; it must lie on it",
                      at.x(), at.y(), at.z(), b.off, what[n], n);
        return refuse(err, err_size, text);
    }
    bool first[4] = {};
    for (uint32_t k = 0; k < 4; ++k) {
        v.weight[k] = first[slot_of[k]] ? 0.0f : float(b.weight[slot_of[k]]);
        first[slot_of[k]] = true;
    }
    v.at[0] = v.at[1] = v.at[2] = NAN;
    return 0;
}

}  // namespace

int init(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    HullVertex &v = *static_cast<HullVertex *>(item);
    char text[200];
    for (uint32_t k = 0; k < 4; ++k)
        if (v.particle[k] >= p->count) {
            std::snprintf(text, sizeof text, "particle %u out of range (%u particles)", v.particle[k], p->count);
            return refuse(err, err_size, text);
        }
    for (const auto &[name, value] : {std::pair{"body", v.body}, std::pair{"family", v.family}})
        if (value != std::floor(value)) {
            std::snprintf(text, sizeof text, "%s = %g: must be a whole number", name, double(value));
            return refuse(err, err_size, text);
        }
    int given = 0;
    for (float w : v.weight) given += !std::isnan(w);
    if (!std::isnan(v.at[0])) {
        if (given)
            return refuse(err, err_size,
                          "give 'at' or the weights wa..wd, not both (once added, a vertex keeps its weights and "
                          "forgets 'at')");
        return derive_weights(*p, v, err, err_size);
    }
    if (given == 0) v.weight[0] = 1;
    double sum = 0;
    for (float &w : v.weight) sum += w = std::isnan(w) ? 0.0f : w;
    if (std::abs(sum - 1) > 1e-5) {
        std::snprintf(text, sizeof text, "weights wa..wd sum to %g; they must sum to 1", sum);
        return refuse(err, err_size, text);
    }
    return 0;
}

}  // namespace ccd_world
