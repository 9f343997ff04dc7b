// box_world: the seed's cube world — every movable particle is kept inside an
// axis-aligned box by clamping its position, in every relaxation pass.
#include <tether/plugin.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <iterator>

namespace {

struct Box {
    float min[3], max[3];
};

int init(const tether_particles *, void *item, char *err, size_t err_size) noexcept {
    const Box &box = *static_cast<const Box *>(item);
    for (int k = 0; k < 3; ++k) {
        if (box.min[k] > box.max[k]) {
            std::snprintf(err, err_size, "box_world: min.%c = %g is greater than max.%c = %g",
                          "xyz"[k], double(box.min[k]), "xyz"[k], double(box.max[k]));
            return 1;
        }
    }
    return 0;
}

// Clamping is the projection onto a convex box: a particle inside is left
// bitwise unchanged. Branch-free per particle so the sweep vectorises.
void clamp_axis(float *__restrict x, const float *__restrict inv_mass, uint32_t n, float lo,
                float hi) noexcept {
    for (uint32_t i = 0; i < n; ++i) {
        const float c = std::min(std::max(x[i], lo), hi);
        x[i] = inv_mass[i] > 0.0f ? c : x[i];
    }
}

// The previous position x* is clamped too. After any step every particle is
// inside, so x* is outside only when the particle was put there (a scene
// starting inside a wall, w:set_pos): it is moved in without that move
// becoming velocity — a body started 50 m inside a wall would otherwise
// leave it at 3 km/s. A normal collision (x* inside) is untouched by this.
void project(tether_particles *p, const void *items, uint32_t count, void *, const tether_step *) noexcept {
    const Box *boxes = static_cast<const Box *>(items);
    for (uint32_t b = 0; b < count; ++b)
        for (int k = 0; k < 3; ++k) {
            float *x = k == 0 ? p->x : k == 1 ? p->y : p->z, *px = k == 0 ? p->px : k == 1 ? p->py : p->pz;
            clamp_axis(x, p->inv_mass, p->count, boxes[b].min[k], boxes[b].max[k]);
            clamp_axis(px, p->inv_mass, p->count, boxes[b].min[k], boxes[b].max[k]);
        }
}

// The box's twelve edges: corner k has x from bit 0, y from bit 1, z from
// bit 2 (0: min, 1: max); an edge joins corners one bit apart.
void draw(const tether_particles *, const void *items, uint32_t count, void *, const tether_draw *out) noexcept {
    constexpr uint32_t kColour = TETHER_RGBA(120, 150, 200, 255);
    const Box *boxes = static_cast<const Box *>(items);
    for (uint32_t b = 0; b < count; ++b) {
        float corner[8][3];
        for (int k = 0; k < 8; ++k)
            for (int axis = 0; axis < 3; ++axis)
                corner[k][axis] = (k >> axis) & 1 ? boxes[b].max[axis] : boxes[b].min[axis];
        for (int k = 0; k < 8; ++k)
            for (int axis = 0; axis < 3; ++axis)
                if (!((k >> axis) & 1)) out->line(out->host, corner[k], corner[k | (1 << axis)], kColour);
    }
}

constexpr tether_param kParams[] = {
    {"min", TETHER_VEC3, offsetof(Box, min), 0, -10, -1e30, 1e30, "lower corner; default (-10, -10, -10)"},
    {"max", TETHER_VEC3, offsetof(Box, max), 0, 10, -1e30, 1e30, "upper corner; default (10, 10, 10)"},
};

constexpr tether_collider_kind kBoxWorld = {
    .size = sizeof(tether_collider_kind),
    .name = "box_world",
    .doc = "keeps every movable particle inside an axis-aligned box",
    .item_size = sizeof(Box),
    .params = kParams,
    .param_count = std::size(kParams),
    .init = init,
    .detect = nullptr,
    .project = project,
    .prepare = nullptr,
    .release = nullptr,
    .draw = draw,
};

int register_box_world(const tether_registry *r) { return r->collider(r->host, &kBoxWorld); }

}  // namespace

TETHER_PLUGIN(register_box_world)
