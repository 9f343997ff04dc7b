// Angle limits: the bend at joint b between the bones a→b and b→c (0 when
// in line) kept within [min, max]. angle_limit measures it unsigned, in the
// bones' own plane, in [0, π]. hinge_limit is a hinge, so a knee bends one
// way only: its axis is the line from axis_a to axis_b made normal to the
// first bone; the bend is signed about it (right-hand rule), in (−π, π], and
// the second bone may lean out of the hinge's plane by at most `lean`. The
// axis particles are a reference and are not moved.
#include "limits.h"

#include "../common/kernel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>
#include <numbers>

namespace {

struct Bend {
    uint32_t a, b, c;          // the bones u = b − a and v = c − b
    uint32_t axis_a, axis_b;   // hinge_limit only
    float min, max;            // radians
    float lean;                // hinge_limit: largest lean of v out of the hinge's plane, radians
    uint32_t hinge;            // set by init(): 1 for hinge_limit
    float wa, wb, wc;          // inverse masses, read when the item is added
    uint32_t degenerate;       // projections skipped: no plane to bend in (counter)
};

using tether_kernel::at;
using tether_kernel::move_particle;
using tether_kernel::unit;
using tether_kernel::Vec;

constexpr float kPi = std::numbers::pi_v<float>;

// A direction built from less than 1% of a bone's length (a bone along the
// hinge axis, two bones in line) is not reliable: a violated item that needs
// it is skipped and counted.
constexpr float kDegenerateSq = 1e-4f;

int check(const char *kind, const tether_particles *p, Bend &c, uint32_t hinge, char *err, size_t err_size) {
    const uint32_t top = hinge ? std::max({c.a, c.b, c.c, c.axis_a, c.axis_b}) : std::max({c.a, c.b, c.c});
    if (top >= p->count) {
        std::snprintf(err, err_size, "%s: particle %u out of range (%u particles)", kind, top, p->count);
        return 1;
    }
    if (c.a == c.b || c.b == c.c || c.a == c.c) {
        std::snprintf(err, err_size, "%s: a, b and c must be three different particles (%u, %u, %u)", kind, c.a,
                      c.b, c.c);
        return 1;
    }
    if (hinge && c.axis_a == c.axis_b) {
        std::snprintf(err, err_size, "%s: axis_a and axis_b are the same particle (%u)", kind, c.axis_a);
        return 1;
    }
    if (!(c.min <= c.max)) {
        std::snprintf(err, err_size, "%s: min %g is greater than max %g (radians)", kind, double(c.min),
                      double(c.max));
        return 1;
    }
    if (!hinge) c.lean = kPi / 2;
    c.hinge = hinge;
    c.wa = p->inv_mass[c.a];
    c.wb = p->inv_mass[c.b];
    c.wc = p->inv_mass[c.c];
    c.degenerate = 0;
    return 0;
}

int init_angle(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    return check("angle_limit", p, *static_cast<Bend *>(item), 0, err, err_size);
}

int init_hinge(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    return check("hinge_limit", p, *static_cast<Bend *>(item), 1, err, err_size);
}

inline float wrap(float angle) {  // into (−π, π]
    return angle > kPi ? angle - 2 * kPi : angle <= -kPi ? angle + 2 * kPi : angle;
}

// The joint as the limit sees it: the unit axis n, the first bone u (normal
// to n), the second bone v and its part v_plane in the plane normal to n, the
// bend φ from u to v_plane about n and the lean ψ of v toward n. For
// angle_limit n = u × v/|u × v|, so v is in the plane and ψ = 0.
struct Joint {
    Vec axis, q;      // hinge: the axis particles' line N, and q = N made normal to u (n = q/|q|)
    Vec n, u, v, v_plane;
    float phi, psi;
    bool axis_ok;   // n is reliable: the lean can be measured and corrected
    bool plane_ok;  // u and v_plane are long enough to measure the bend
};

Joint measure(const tether_particles *p, const Bend &c) {
    const float *x = p->x, *y = p->y, *z = p->z;
    const Vec b = at(x, y, z, c.b);
    Joint j{};
    j.u = b - at(x, y, z, c.a);
    j.v = at(x, y, z, c.c) - b;
    const float uu = dot(j.u, j.u), vv = dot(j.v, j.v);
    if (c.hinge) {
        j.axis = at(x, y, z, c.axis_b) - at(x, y, z, c.axis_a);
        const float aa = dot(j.axis, j.axis);
        j.q = j.axis - (dot(j.axis, j.u) / uu) * j.u;
        j.axis_ok = aa > 0.0f && uu > 0.0f && dot(j.q, j.q) > kDegenerateSq * aa;
        if (!j.axis_ok) return j;
        j.n = unit(j.q);
        j.v_plane = j.v - dot(j.v, j.n) * j.n;
        const float vp = dot(j.v_plane, j.v_plane);
        j.psi = std::atan2(dot(j.v, j.n), std::sqrt(vp));
        j.plane_ok = vp > kDegenerateSq * vv;
    } else {
        j.n = cross(j.u, j.v);
        const float nn = dot(j.n, j.n);
        j.axis_ok = j.plane_ok = nn > kDegenerateSq * uu * vv;
        j.v_plane = j.v;
        if (!j.plane_ok) {  // in line or folded back: φ is known, its plane is not
            j.phi = dot(j.u, j.v) > 0 ? 0.0f : kPi;
            return j;
        }
        j.n = unit(j.n);
    }
    j.phi = std::atan2(dot(j.n, cross(j.u, j.v_plane)), dot(j.u, j.v_plane));
    return j;
}

// How far φ is outside [min, max], signed (0 inside); a signed bend that went
// round past ±π is sent back the shorter way.
float bend_violation(const Bend &c, float phi) {
    if (phi >= c.min && phi <= c.max) return 0.0f;
    if (!c.hinge) return phi < c.min ? phi - c.min : phi - c.max;
    const float below = wrap(phi - c.min), above = wrap(phi - c.max);
    return std::fabs(below) < std::fabs(above) ? below : above;
}

float lean_violation(const Bend &c, float psi) { return psi - std::clamp(psi, -c.lean, c.lean); }

// One mass-weighted step of C along the gradients g_a, g_b, g_c (which sum to
// 0, so Σ m·Δx = 0): every particle moves by λ·w·g, λ = −C/Σ w|g|².
void step(tether_particles *p, const Bend &c, float C, Vec ga, Vec gb, Vec gc) {
    const float S = c.wa * dot(ga, ga) + c.wb * dot(gb, gb) + c.wc * dot(gc, gc);
    if (!(S > 0.0f)) return;
    const float lambda = -C / S;
    const Vec da = (lambda * c.wa) * ga, db = (lambda * c.wb) * gb, dc = (lambda * c.wc) * gc;
    move_particle(p->x, p->y, p->z, c.a, c.wa, da);
    move_particle(p->x, p->y, p->z, c.b, c.wb, db);
    move_particle(p->x, p->y, p->z, c.c, c.wc, dc);
}

// Newton steps toward the bound a violation broke, repeated on the remaining
// error (up to kNewtonSteps), so an item lands on its bound rather than
// overshooting into the allowed range: a tangent step turns a bone by a
// little less or more than asked (0.1–0.6° past the bound from 40° off).
constexpr int kNewtonSteps = 4;
constexpr float kLanded = 1e-6f;  // radians

// The lean ψ = asin(v̂·n) grows as v turns toward n: ∂ψ/∂v = t/(|v||t|) with
// t = n − (v̂·n)v̂. n = q/|q|, q = N − (N·û)û for the axis N, turns with u:
// ∂ψ/∂u = −[(û·N)(v̂ − (û·v̂)û − (v̂·n)n) + (û·v̂)q]/(|u||q| cos ψ).
// ∇_a ψ = −∂ψ/∂u, ∇_b ψ = ∂ψ/∂u − ∂ψ/∂v, ∇_c ψ = ∂ψ/∂v (the axis particles,
// a reference, are held fixed).
void correct_lean(tether_particles *p, Bend &c, Joint &j) {
    const float first = lean_violation(c, j.psi);
    if (first == 0.0f) return;
    const float bound = j.psi - first;
    float C = first;
    for (int k = 0; k < kNewtonSteps && std::fabs(C) > kLanded; ++k) {
        const float lv = std::sqrt(dot(j.v, j.v)), lu = std::sqrt(dot(j.u, j.u)), lq = std::sqrt(dot(j.q, j.q));
        const Vec vh = (1.0f / lv) * j.v, uh = (1.0f / lu) * j.u;
        const float sin_psi = dot(vh, j.n), cos_psi = std::cos(j.psi);
        const Vec t = j.n - sin_psi * vh;
        const float tt = dot(t, t);
        if (!(tt > kDegenerateSq)) {  // v along the axis: no direction back to the plane
            ++c.degenerate;
            return;
        }
        const Vec dv = (1.0f / (lv * std::sqrt(tt))) * t;
        const float uv = dot(uh, vh);
        const Vec du = (-1.0f / (lu * lq * cos_psi)) * (dot(uh, j.axis) * (vh - uv * uh - sin_psi * j.n) + uv * j.q);
        step(p, c, C, Vec{0, 0, 0} - du, du - dv, dv);
        j = measure(p, c);
        if (!j.axis_ok) return;
        C = j.psi - bound;
    }
}

// The bend: ∇_a φ = n × u/|u|², ∇_c φ = n × v_plane/|v_plane|², ∇_b φ = −∇_a φ − ∇_c φ.
// φ is unchanged by turning a, b and c together about n, so each step also
// keeps the angular momentum about n (for angle_limit: about every axis).
void correct_bend(tether_particles *p, Bend &c, Joint &j) {
    const float first = bend_violation(c, j.phi);
    if (first == 0.0f) return;
    if (!j.plane_ok) {
        ++c.degenerate;
        return;
    }
    const float bound = j.phi - first;  // the bound it broke (wrapped for a hinge)
    float C = first;
    for (int k = 0; k < kNewtonSteps && std::fabs(C) > kLanded && j.plane_ok; ++k) {
        const Vec ga = (1.0f / dot(j.u, j.u)) * cross(j.n, j.u);
        const Vec gc = (1.0f / dot(j.v_plane, j.v_plane)) * cross(j.n, j.v_plane);
        step(p, c, C, ga, Vec{0, 0, 0} - (ga + gc), gc);
        j = measure(p, c);
        C = c.hinge ? wrap(j.phi - bound) : j.phi - bound;
    }
}

void project(tether_particles *p, void *items, uint32_t count, const tether_step *) noexcept {
    Bend *__restrict list = static_cast<Bend *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        Bend &c = list[i];
        Joint j = measure(p, c);
        if (c.hinge) {
            if (!j.axis_ok) {
                ++c.degenerate;
                continue;
            }
            correct_lean(p, c, j);
        }
        correct_bend(p, c, j);
    }
}

// The violation in radians (an angle is already relative), 0 inside: the
// larger of the bend's and the lean's.
void residual(const tether_particles *p, const void *items, uint32_t count, double *sum_sq,
              double *max) noexcept {
    const Bend *list = static_cast<const Bend *>(items);
    tether_kernel::accumulate_residual(
        count,
        [&](uint32_t i) {
            const Joint j = measure(p, list[i]);
            return std::max(std::fabs(double(bend_violation(list[i], j.phi))),
                            std::fabs(double(lean_violation(list[i], j.psi))));
        },
        sum_sq, max);
}

constexpr const char *kCounterNames[] = {"degenerate", nullptr};

constexpr tether_param kA = {"a", TETHER_PARTICLE, offsetof(Bend, a), TETHER_REQUIRED, 0, 0, 0, "start of the first bone"};
constexpr tether_param kB = {"b", TETHER_PARTICLE, offsetof(Bend, b), TETHER_REQUIRED, 0, 0, 0, "the joint"};
constexpr tether_param kC = {"c", TETHER_PARTICLE, offsetof(Bend, c), TETHER_REQUIRED, 0, 0, 0, "end of the second bone"};

constexpr tether_param kAngleParams[] = {
    kA, kB, kC,
    {"min", TETHER_NUMBER, offsetof(Bend, min), 0, 0, 0, std::numbers::pi, "smallest bend, radians (0 = straight)"},
    {"max", TETHER_NUMBER, offsetof(Bend, max), 0, std::numbers::pi, 0, std::numbers::pi,
     "largest bend, radians (pi = folded back)"},
};

constexpr tether_param kHingeParams[] = {
    kA, kB, kC,
    {"axis_a", TETHER_PARTICLE, offsetof(Bend, axis_a), TETHER_REQUIRED, 0, 0, 0, "start of the hinge axis"},
    {"axis_b", TETHER_PARTICLE, offsetof(Bend, axis_b), TETHER_REQUIRED, 0, 0, 0, "end of the hinge axis"},
    {"min", TETHER_NUMBER, offsetof(Bend, min), 0, -std::numbers::pi, -std::numbers::pi, std::numbers::pi,
     "smallest signed bend about the axis, radians"},
    {"max", TETHER_NUMBER, offsetof(Bend, max), 0, std::numbers::pi, -std::numbers::pi, std::numbers::pi,
     "largest signed bend about the axis, radians"},
    {"lean", TETHER_NUMBER, offsetof(Bend, lean), 0, std::numbers::pi / 2, 0, std::numbers::pi / 2,
     "largest lean of the second bone out of the hinge's plane, radians (pi/2: any)"},
};

}  // namespace

namespace limits {

const tether_constraint_kind angle_limit = with_counters(
    kind("angle_limit", "keeps the bend at b between bones a->b and b->c in [min, max] radians (0 = straight)",
         sizeof(Bend), kAngleParams, std::size(kAngleParams), init_angle, project, residual),
    kCounterNames, tether_kernel::sum_counter<Bend, &Bend::degenerate>);
const tether_constraint_kind hinge_limit = with_counters(
    kind("hinge_limit",
         "a hinge at b: signed bend about axis_a->axis_b (made normal to a->b) in [min, max], lean <= lean",
         sizeof(Bend), kHingeParams, std::size(kHingeParams), init_hinge, project, residual),
    kCounterNames, tether_kernel::sum_counter<Bend, &Bend::degenerate>);

}  // namespace limits
