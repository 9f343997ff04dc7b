#pragma once
// What several built-in plugins' kernels share, header-only: a float
// 3-vector, the mass-weighted move of a pair of particles, and the residual
// and counter sums the ABI asks for. A plugin copied out of this tree takes this
// header with it.
#include <tether/plugin.h>

#include <algorithm>
#include <cmath>

namespace tether_kernel {

struct Vec {
    float x, y, z;
};
inline Vec operator+(Vec p, Vec q) { return {p.x + q.x, p.y + q.y, p.z + q.z}; }
inline Vec operator-(Vec p, Vec q) { return {p.x - q.x, p.y - q.y, p.z - q.z}; }
inline Vec operator*(float s, Vec p) { return {s * p.x, s * p.y, s * p.z}; }
inline float dot(Vec p, Vec q) { return p.x * q.x + p.y * q.y + p.z * q.z; }
inline Vec cross(Vec p, Vec q) { return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x}; }
inline Vec unit(Vec p) { return (1.0f / std::sqrt(dot(p, p))) * p; }
inline Vec at(const float *x, const float *y, const float *z, uint32_t i) { return {x[i], y[i], z[i]}; }

// Moves particle i by d when its weight w (its share of a correction,
// 0 for an immovable particle) is not 0. An immovable particle is never
// written, not even with its own value: the host projects items that share
// only immovable particles at the same time, on different threads.
inline void move_particle(float *__restrict x, float *__restrict y, float *__restrict z, uint32_t i, float w,
                          Vec d) {
    if (w == 0.0f) return;
    x[i] += d.x;
    y[i] += d.y;
    z[i] += d.z;
}

// Moves a by +sa·d and b by −sb·d: a stick-like correction, with sa and sb
// each end's share (w/(w_a + w_b)) times the step, so Σ m·Δx = 0.
inline void move_pair(float *__restrict x, float *__restrict y, float *__restrict z, uint32_t a, uint32_t b,
                      float sa, float sb, float dx, float dy, float dz) {
    move_particle(x, y, z, a, sa, {sa * dx, sa * dy, sa * dz});
    move_particle(x, y, z, b, sb, {-sb * dx, -sb * dy, -sb * dz});
}

// A kind's residual as the ABI asks: *sum_sq += Σ e², *max = max(*max, e),
// with e = error(i) for each item i.
template <class Error>
void accumulate_residual(uint32_t count, Error error, double *sum_sq, double *max) {
    double sum = 0, worst = *max;
    for (uint32_t i = 0; i < count; ++i) {
        const double e = error(i);
        sum += e * e;
        worst = std::max(worst, e);
    }
    *sum_sq += sum;
    *max = worst;
}

// A kind's counters() for one counter kept in each item's `Field`.
template <class Item, uint32_t Item::*Field>
void sum_counter(const void *items, uint32_t count, uint64_t *totals) noexcept {
    const Item *list = static_cast<const Item *>(items);
    for (uint32_t i = 0; i < count; ++i) totals[0] += list[i].*Field;
}

}  // namespace tether_kernel
