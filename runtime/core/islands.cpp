#include "core/islands.h"

#include <numeric>

namespace tether {

namespace {
constexpr uint32_t kNone = UINT32_MAX;

uint32_t find(std::vector<uint32_t> &parent, uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}
}  // namespace

void Islands::rebuild(const Particles &p, const std::vector<std::pair<const uint32_t *, size_t>> &items_particles,
                      const std::vector<uint32_t> &per_item) {
    const uint32_t n = p.size();
    std::vector<uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    for (size_t k = 0; k < items_particles.size(); ++k) {
        const auto [list, count] = items_particles[k];
        const uint32_t m = per_item[k];
        for (size_t item = 0; m > 1 && item < count; ++item) {
            const uint32_t *q = list + item * m;
            uint32_t first = kNone;
            for (uint32_t j = 0; j < m; ++j) {
                if (p.inv_mass[q[j]] == 0) continue;  // anchors join nothing
                if (first == kNone) first = find(parent, q[j]);
                else parent[find(parent, q[j])] = first;
            }
        }
    }
    islands_.clear();
    island_of_.assign(n, kNone);
    std::vector<uint32_t> index_of_root(n, kNone);
    for (uint32_t i = 0; i < n; ++i) {
        if (p.inv_mass[i] == 0) continue;
        const uint32_t root = find(parent, i);
        if (index_of_root[root] == kNone) index_of_root[root] = uint32_t(islands_.size()), islands_.emplace_back();
        island_of_[i] = index_of_root[root];
        islands_[island_of_[i]].particles.push_back(i);
    }
}

void Islands::put_to_sleep(Particles &p, Island &island) {
    island.asleep = true;
    island.inv_mass.clear();
    for (const uint32_t i : island.particles) {
        island.inv_mass.push_back(p.inv_mass[i]);
        p.inv_mass[i] = 0;
        p.px[i] = p.x[i], p.py[i] = p.y[i], p.pz[i] = p.z[i];
    }
}

void Islands::wake(Particles &p, Island &island) {
    island.asleep = false;
    island.calm = 0;
    for (size_t k = 0; k < island.particles.size(); ++k) p.inv_mass[island.particles[k]] = island.inv_mass[k];
}

bool Islands::settle(Particles &p, const SleepSettings &s, double dt) {
    const float limit = float(s.speed * dt) * float(s.speed * dt);
    bool fell_asleep = false;
    for (Island &island : islands_) {
        if (island.asleep) {
            ++skipped_;
            continue;
        }
        bool calm = true;
        for (const uint32_t i : island.particles) {
            const float dx = p.x[i] - p.px[i], dy = p.y[i] - p.py[i], dz = p.z[i] - p.pz[i];
            if (dx * dx + dy * dy + dz * dz > limit) {
                calm = false;
                break;
            }
        }
        island.calm = calm ? island.calm + 1 : 0;
        if (island.calm >= s.steps) {
            put_to_sleep(p, island);
            fell_asleep = true;
        }
    }
    return fell_asleep;
}

bool Islands::wake(Particles &p, uint32_t particle) {
    if (particle >= island_of_.size() || island_of_[particle] == kNone) return false;
    Island &island = islands_[island_of_[particle]];
    island.calm = 0;
    if (!island.asleep) return false;
    wake(p, island);
    return true;
}

bool Islands::wake_all(Particles &p) {
    bool any = false;
    for (Island &island : islands_)
        if (island.asleep) wake(p, island), any = true;
    return any;
}

uint32_t Islands::sleeping() const {
    uint32_t n = 0;
    for (const Island &island : islands_) n += island.asleep;
    return n;
}

bool Islands::asleep(uint32_t particle) const {
    return particle < island_of_.size() && island_of_[particle] != kNone && islands_[island_of_[particle]].asleep;
}

float Islands::awake_inv_mass(const Particles &p, uint32_t particle) const {
    if (!asleep(particle)) return p.inv_mass[particle];
    const Island &island = islands_[island_of_[particle]];
    for (size_t k = 0; k < island.particles.size(); ++k)
        if (island.particles[k] == particle) return island.inv_mass[k];
    return p.inv_mass[particle];
}

}  // namespace tether
