// World::draw: what a picture shows of the world, in world coordinates,
// through the kinds' own draw() callbacks where they have one.
#include "core/world.h"

#include <cstring>

namespace tether {

namespace {

constexpr uint32_t kPlainItemColour = TETHER_RGBA(170, 180, 190, 255);
constexpr uint32_t kContactColour = TETHER_RGBA(255, 220, 40, 255);
constexpr uint32_t kPenetrationColour = TETHER_RGBA(255, 60, 200, 255);

// A kind without draw() is shown by what the host knows of every item: its
// TETHER_PARTICLE parameters, joined pairwise (a stick is one line, a
// triangle three, a tetrahedron six).
void draw_plain(const tether_constraint_kind &kind, const void *items, uint32_t count, const Particles &p,
                const tether_draw &out) {
    std::vector<uint32_t> offsets;
    for (uint32_t k = 0; k < kind.param_count; ++k)
        if (kind.params[k].type == TETHER_PARTICLE) offsets.push_back(kind.params[k].offset);
    if (offsets.size() < 2) return;
    std::vector<uint32_t> ends(offsets.size());
    for (uint32_t i = 0; i < count; ++i) {
        const auto *record = static_cast<const std::byte *>(items) + size_t(i) * kind.item_size;
        for (size_t k = 0; k < offsets.size(); ++k) std::memcpy(&ends[k], record + offsets[k], sizeof(uint32_t));
        for (size_t a = 0; a < ends.size(); ++a)
            for (size_t b = a + 1; b < ends.size(); ++b) {
                if (ends[a] >= p.size() || ends[b] >= p.size()) continue;
                const float from[3] = {p.x[ends[a]], p.y[ends[a]], p.z[ends[a]]};
                const float to[3] = {p.x[ends[b]], p.y[ends[b]], p.z[ends[b]]};
                out.line(out.host, from, to, kPlainItemColour);
            }
    }
}

// The contact point is the weighted point of the side with positive weights
// (the whole contact for a body–world one); the penetration vector is how
// far along the normal it is still inside, now.
void draw_contact(const tether_contact &c, const tether_particles &p, const tether_draw &out) {
    float at[3] = {0, 0, 0}, total = 0, value = -c.target;
    for (uint32_t k = 0; k < c.count; ++k) {
        const uint32_t i = c.particle[k];
        if (i >= p.count) return;
        const float x[3] = {p.x[i], p.y[i], p.z[i]};
        value += c.weight[k] * (c.normal[0] * x[0] + c.normal[1] * x[1] + c.normal[2] * x[2]);
        if (c.weight[k] <= 0) continue;
        total += c.weight[k];
        for (int a = 0; a < 3; ++a) at[a] += c.weight[k] * x[a];
    }
    if (!(total > 0)) return;
    for (float &a : at) a /= total;
    out.line(out.host, at, at, kContactColour);
    if (value >= 0) return;
    const float pushed[3] = {at[0] - value * c.normal[0], at[1] - value * c.normal[1], at[2] - value * c.normal[2]};
    out.line(out.host, at, pushed, kPenetrationColour);
}

}  // namespace

void World::draw(const tether_draw &out) {
    prepare();  // colliders' state, as detect() and project() would see it
    view_ = particles_.view();
    for (const ConstraintBatch &b : constraints_) {
        const tether_constraint_kind &k = *b.kind();
        if (b.size() == 0) continue;
        if (k.draw) k.draw(&view_, b.items(), b.size(), &out);
        else draw_plain(k, b.items(), b.size(), particles_, out);
    }
    for (const ColliderBatch &c : colliders_)
        if (c.kind->draw && c.count > 0) c.kind->draw(&view_, c.items.data(), c.count, c.state, &out);
    for (const tether_contact &c : contacts_.list()) draw_contact(c, view_, out);
}

}  // namespace tether
