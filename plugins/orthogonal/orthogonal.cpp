// orthogonal: keeps two edges from a common particle at right angles — the
// dot-product constraint of the seed's basis body, (a − o)·(b − o) = 0,
// projected mass-weighted and exactly (one projection reaches 0).
#include "../common/kernel.h"

#include <tether/plugin.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>

namespace {

struct Orthogonal {
    uint32_t o, a, b;  // edges u = a − o and v = b − o
    uint32_t shake;    // 1: gradient from the start-of-step positions
    float wo, wa, wb;  // inverse masses, read when the item is added
    uint32_t fallbacks;  // projections that took the linear step (counter)
};

using tether_kernel::at;
using tether_kernel::move_particle;
using tether_kernel::Vec;

int init(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    Orthogonal &c = *static_cast<Orthogonal *>(item);
    const uint32_t top = std::max({c.o, c.a, c.b});
    if (top >= p->count) {
        std::snprintf(err, err_size, "orthogonal: particle %u out of range (%u particles)", top, p->count);
        return 1;
    }
    if (c.o == c.a || c.o == c.b || c.a == c.b) {
        std::snprintf(err, err_size, "orthogonal: o, a and b must be three different particles (%u, %u, %u)",
                      c.o, c.a, c.b);
        return 1;
    }
    c.wo = p->inv_mass[c.o];
    c.wa = p->inv_mass[c.a];
    c.wb = p->inv_mass[c.b];
    c.fallbacks = 0;
    return 0;
}

// C = u·v with gradients ∇_a = v, ∇_b = u, ∇_o = −(u + v), taken at g (the
// current positions, or with shake those at the start of the step). Moving
// each particle by λ·w·∇ changes u by λA and v by λB, A = w_a v_g + w_o(u_g + v_g),
// B = w_b u_g + w_o(u_g + v_g), so C is exactly quadratic along the move:
// C(λ) = C + λ(u·B + v·A) + λ²(A·B), and its root nearest 0 is taken, in the
// form that does not cancel. The gradients sum to 0 and are those of a
// rotation-invariant function, so Σ m·Δx = 0 and Σ m g × Δx = 0: linear and
// (with shake, discrete) angular momentum are kept. When the quadratic has no
// real root the linear step −C/(u·B + v·A) is taken and counted.
void project(tether_particles *p, void *items, uint32_t count, const tether_step *) noexcept {
    float *__restrict x = p->x;
    float *__restrict y = p->y;
    float *__restrict z = p->z;
    Orthogonal *__restrict list = static_cast<Orthogonal *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        Orthogonal &c = list[i];
        const float *gx = c.shake ? p->px : x, *gy = c.shake ? p->py : y, *gz = c.shake ? p->pz : z;
        const Vec go = at(gx, gy, gz, c.o);
        const Vec ug = at(gx, gy, gz, c.a) - go, vg = at(gx, gy, gz, c.b) - go;
        const Vec o = at(x, y, z, c.o);
        const Vec u = at(x, y, z, c.a) - o, v = at(x, y, z, c.b) - o;
        const Vec A = c.wa * vg + c.wo * (ug + vg), B = c.wb * ug + c.wo * (ug + vg);
        const float C = dot(u, v), linear = dot(u, B) + dot(v, A), quadratic = dot(A, B);
        if (!(std::fabs(linear) > 0.0f)) continue;  // a zero edge, or nothing can move
        const float disc = linear * linear - 4.0f * quadratic * C;
        float lambda;
        if (disc >= 0.0f) {
            lambda = -2.0f * C / (linear + std::copysign(std::sqrt(disc), linear));
        } else {
            lambda = -C / linear;
            ++c.fallbacks;
        }
        const Vec da = (lambda * c.wa) * vg, db = (lambda * c.wb) * ug, dO = (-lambda * c.wo) * (ug + vg);
        move_particle(x, y, z, c.a, c.wa, da);
        move_particle(x, y, z, c.b, c.wb, db);
        move_particle(x, y, z, c.o, c.wo, dO);
    }
}

// |cos| of the angle between the edges: 0 when they are at right angles,
// about the angle's error in radians when it is small.
void residual(const tether_particles *p, const void *items, uint32_t count, double *sum_sq,
              double *max) noexcept {
    const Orthogonal *list = static_cast<const Orthogonal *>(items);
    auto edge = [&](uint32_t from, uint32_t to) {
        return std::array<double, 3>{double(p->x[to]) - p->x[from], double(p->y[to]) - p->y[from],
                                     double(p->z[to]) - p->z[from]};
    };
    auto dot3 = [](const std::array<double, 3> &u, const std::array<double, 3> &v) {
        return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    };
    tether_kernel::accumulate_residual(
        count,
        [&](uint32_t i) {
            const auto u = edge(list[i].o, list[i].a), v = edge(list[i].o, list[i].b);
            const double norms = std::sqrt(dot3(u, u) * dot3(v, v));
            return norms > 0 ? std::fabs(dot3(u, v)) / norms : 0.0;
        },
        sum_sq, max);
}

constexpr const char *kCounterNames[] = {"linear_steps", nullptr};

constexpr tether_param kParams[] = {
    {"o", TETHER_PARTICLE, offsetof(Orthogonal, o), TETHER_REQUIRED, 0, 0, 0, "the common particle"},
    {"a", TETHER_PARTICLE, offsetof(Orthogonal, a), TETHER_REQUIRED, 0, 0, 0, "end of the first edge, a − o"},
    {"b", TETHER_PARTICLE, offsetof(Orthogonal, b), TETHER_REQUIRED, 0, 0, 0, "end of the second edge, b − o"},
    {"shake", TETHER_BOOL, offsetof(Orthogonal, shake), 0, 0, 0, 1,
     "move along the start-of-step gradient (SHAKE): keeps a free body's angular momentum"},
};

constexpr tether_constraint_kind kOrthogonal = {
    .size = sizeof(tether_constraint_kind),
    .name = "orthogonal",
    .doc = "keeps (a - o) . (b - o) = 0: two edges at right angles (exact, mass-weighted projection)",
    .item_size = sizeof(Orthogonal),
    .params = kParams,
    .param_count = std::size(kParams),
    .init = init,
    .project = project,
    .residual = residual,
    .counter_names = kCounterNames,
    .counters = tether_kernel::sum_counter<Orthogonal, &Orthogonal::fallbacks>,
};

int register_orthogonal(const tether_registry *r) { return r->constraint(r->host, &kOrthogonal); }

}  // namespace

TETHER_PLUGIN(register_orthogonal)
