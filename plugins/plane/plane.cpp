// plane: keeps every movable particle on the positive side of a plane,
// n·x ≥ offset, by projecting it onto the plane along n.
#include <tether/plugin.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>

namespace {

struct Plane {
    float normal[3];  // unit after init()
    float offset;     // signed distance of the plane from the origin along normal
};

// A VEC3 default is one value for all three components, so (0, 1, 0) cannot
// be written in the schema: the default is derived here instead.
int init(const tether_particles *, void *item, char *err, size_t err_size) noexcept {
    Plane &plane = *static_cast<Plane *>(item);
    float *n = plane.normal;
    if (std::isnan(n[0])) {
        n[0] = 0.0f;
        n[1] = 1.0f;
        n[2] = 0.0f;
    }
    const double len = std::sqrt(double(n[0]) * n[0] + double(n[1]) * n[1] + double(n[2]) * n[2]);
    if (!(len > 0)) {
        std::snprintf(err, err_size, "plane: normal (%g, %g, %g) has zero length", double(n[0]),
                      double(n[1]), double(n[2]));
        return 1;
    }
    // The offset is a distance, so it is kept as given, not scaled with n.
    for (int k = 0; k < 3; ++k) n[k] = float(n[k] / len);
    return 0;
}

// Branch-free select so the sweep vectorises; a particle on the allowed side
// is left bitwise unchanged.
void push_out(uint32_t count, float *__restrict x, float *__restrict y, float *__restrict z,
              const float *__restrict inv_mass, const Plane &plane) noexcept {
    const float nx = plane.normal[0], ny = plane.normal[1], nz = plane.normal[2];
    const float offset = plane.offset;
    for (uint32_t i = 0; i < count; ++i) {
        const float d = nx * x[i] + ny * y[i] + nz * z[i] - offset;
        const bool push = inv_mass[i] > 0.0f && d < 0.0f;
        x[i] = push ? x[i] - d * nx : x[i];
        y[i] = push ? y[i] - d * ny : y[i];
        z[i] = push ? z[i] - d * nz : z[i];
    }
}

// The previous position x* is pushed out too: it is behind the plane only
// when the particle was put there (a scene starting below the ground), and
// is then moved out without that move becoming velocity. A normal collision
// (x* on the allowed side) is untouched by this.
void project(tether_particles *p, const void *items, uint32_t count, void *, const tether_step *) noexcept {
    const Plane *planes = static_cast<const Plane *>(items);
    for (uint32_t k = 0; k < count; ++k) {
        push_out(p->count, p->x, p->y, p->z, p->inv_mass, planes[k]);
        push_out(p->count, p->px, p->py, p->pz, p->inv_mass, planes[k]);
    }
}

constexpr tether_param kParams[] = {
    {"normal", TETHER_VEC3, offsetof(Plane, normal), 0, TETHER_DERIVED, -1e30, 1e30,
     "direction the allowed side faces (normalised); default (0, 1, 0)"},
    {"offset", TETHER_NUMBER, offsetof(Plane, offset), 0, 0, -1e30, 1e30,
     "signed distance of the plane from the origin along the normal"},
};

constexpr tether_collider_kind kPlane = {
    .size = sizeof(tether_collider_kind),
    .name = "plane",
    .doc = "keeps every movable particle where normal . x >= offset",
    .item_size = sizeof(Plane),
    .params = kParams,
    .param_count = std::size(kParams),
    .init = init,
    .detect = nullptr,
    .project = project,
};

int register_plane(const tether_registry *r) { return r->collider(r->host, &kPlane); }

}  // namespace

TETHER_PLUGIN(register_plane)
