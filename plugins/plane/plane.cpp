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

// A plane is unbounded; a picture shows a square of it under the particles,
// with a grid. The square's side is a power of two at least 2.5 times the
// particles' spread (1 m at least) and its grid is snapped to multiples of
// side/8, so a moving scene keeps the same floor from frame to frame.
struct Patch {
    double centre[3], u[3], v[3];  // u, v: unit, in the plane
    double half;
};

Patch patch_under(const tether_particles *p, const Plane &plane) noexcept {
    const double n[3] = {plane.normal[0], plane.normal[1], plane.normal[2]};
    double mean[3] = {0, 0, 0};
    uint32_t finite = 0;
    for (uint32_t i = 0; i < p->count; ++i) {
        if (!std::isfinite(p->x[i] + p->y[i] + p->z[i])) continue;
        mean[0] += p->x[i], mean[1] += p->y[i], mean[2] += p->z[i];
        ++finite;
    }
    for (double &m : mean) m = finite ? m / finite : 0.0;
    double spread = 0;
    for (uint32_t i = 0; i < p->count; ++i) {
        const double d[3] = {p->x[i] - mean[0], p->y[i] - mean[1], p->z[i] - mean[2]};
        const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (std::isfinite(r)) spread = std::fmax(spread, r);
    }
    Patch patch{};
    patch.half = std::exp2(std::ceil(std::log2(std::fmax(1.0, 2.5 * spread)))) / 2;
    // u: n × (the axis least along n), so it is never degenerate.
    const int least = std::fabs(n[0]) <= std::fabs(n[1]) && std::fabs(n[0]) <= std::fabs(n[2]) ? 0
                      : std::fabs(n[1]) <= std::fabs(n[2])                                   ? 1
                                                                                              : 2;
    double axis[3] = {0, 0, 0};
    axis[least] = 1;
    double *u = patch.u, *v = patch.v;
    u[0] = n[1] * axis[2] - n[2] * axis[1], u[1] = n[2] * axis[0] - n[0] * axis[2], u[2] = n[0] * axis[1] - n[1] * axis[0];
    const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (int k = 0; k < 3; ++k) u[k] /= ul;
    v[0] = n[1] * u[2] - n[2] * u[1], v[1] = n[2] * u[0] - n[0] * u[2], v[2] = n[0] * u[1] - n[1] * u[0];
    const double step = patch.half / 4;
    const double su = std::round((mean[0] * u[0] + mean[1] * u[1] + mean[2] * u[2]) / step) * step;
    const double sv = std::round((mean[0] * v[0] + mean[1] * v[1] + mean[2] * v[2]) / step) * step;
    for (int k = 0; k < 3; ++k) patch.centre[k] = plane.offset * n[k] + su * u[k] + sv * v[k];
    return patch;
}

void draw(const tether_particles *p, const void *items, uint32_t count, void *, const tether_draw *out) noexcept {
    constexpr uint32_t kFloor = TETHER_RGBA(70, 90, 80, 160);
    constexpr uint32_t kGrid = TETHER_RGBA(110, 140, 120, 255);
    constexpr int kCells = 8;
    const Plane *planes = static_cast<const Plane *>(items);
    for (uint32_t k = 0; k < count; ++k) {
        const Patch q = patch_under(p, planes[k]);
        auto at = [&](double a, double b, float out3[3]) {  // a, b in [-1, 1]
            for (int i = 0; i < 3; ++i) out3[i] = float(q.centre[i] + q.half * (a * q.u[i] + b * q.v[i]));
        };
        float c00[3], c10[3], c11[3], c01[3];
        at(-1, -1, c00), at(1, -1, c10), at(1, 1, c11), at(-1, 1, c01);
        out->triangle(out->host, c00, c10, c11, kFloor);
        out->triangle(out->host, c00, c11, c01, kFloor);
        for (int i = 0; i <= kCells; ++i) {
            const double s = -1 + 2.0 * i / kCells;
            float a[3], b[3];
            at(s, -1, a), at(s, 1, b);
            out->line(out->host, a, b, kGrid);
            at(-1, s, a), at(1, s, b);
            out->line(out->host, a, b, kGrid);
        }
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
    .prepare = nullptr,
    .release = nullptr,
    .draw = draw,
};

int register_plane(const tether_registry *r) { return r->collider(r->host, &kPlane); }

}  // namespace

TETHER_PLUGIN(register_plane)
