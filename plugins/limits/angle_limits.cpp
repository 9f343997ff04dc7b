// Angle limits: the bend at joint b between the bones a→b and b→c (0 when
// straight) kept within [min, max]. angle_limit measures it unsigned, in the
// bones' own plane, in [0, π]; hinge_limit measures it signed, about the axis
// from axis_a to axis_b (right-hand rule), in (−π, π], so a knee can bend one
// way only. The axis particles are a reference and are not moved.
#include "limits.h"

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
    uint32_t hinge;            // set by init(): 1 for hinge_limit
    float wa, wb, wc;          // inverse masses, read when the item is added
    uint32_t degenerate;       // projections skipped: no plane to bend in (counter)
};

struct Vec {
    float x, y, z;
};
inline Vec operator+(Vec p, Vec q) { return {p.x + q.x, p.y + q.y, p.z + q.z}; }
inline Vec operator-(Vec p, Vec q) { return {p.x - q.x, p.y - q.y, p.z - q.z}; }
inline Vec operator*(float s, Vec p) { return {s * p.x, s * p.y, s * p.z}; }
inline float dot(Vec p, Vec q) { return p.x * q.x + p.y * q.y + p.z * q.z; }
inline Vec cross(Vec p, Vec q) { return {p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x}; }
inline Vec at(const float *x, const float *y, const float *z, uint32_t i) { return {x[i], y[i], z[i]}; }

constexpr float kPi = std::numbers::pi_v<float>;

// A bone whose part in the bend's plane is under 1% of its length (it points
// along the hinge axis, or the two bones are parallel) gives no reliable
// direction to bend in: a violated item is skipped and counted.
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

// The bend φ from u to v about the unit axis n, both bones taken in the plane
// normal to n (for angle_limit, n = u × v/|u × v|, so that plane is theirs).
struct Measured {
    Vec n, u, v;  // axis, bones in the plane
    float phi;
    bool degenerate;
};

Measured measure(const tether_particles *p, const Bend &c) {
    const float *x = p->x, *y = p->y, *z = p->z;
    const Vec b = at(x, y, z, c.b);
    Vec u = b - at(x, y, z, c.a), v = at(x, y, z, c.c) - b;
    const float uu = dot(u, u), vv = dot(v, v);
    Vec n;
    if (c.hinge) {
        n = at(x, y, z, c.axis_b) - at(x, y, z, c.axis_a);
        const float nn = dot(n, n);
        if (!(nn > 0.0f)) return {n, u, v, 0, true};
        n = (1.0f / std::sqrt(nn)) * n;
        u = u - dot(u, n) * n;
        v = v - dot(v, n) * n;
    } else {
        n = cross(u, v);
        const float nn = dot(n, n);
        if (!(nn > kDegenerateSq * uu * vv)) return {n, u, v, dot(u, v) > 0 ? 0.0f : kPi, true};
        n = (1.0f / std::sqrt(nn)) * n;
    }
    const float uu_plane = dot(u, u), vv_plane = dot(v, v);
    const bool flat = !(uu_plane > kDegenerateSq * uu && vv_plane > kDegenerateSq * vv);
    return {n, u, v, std::atan2(dot(n, cross(u, v)), dot(u, v)), flat};
}

// How far φ is outside [min, max], signed (0 inside); a signed bend that went
// round past ±π is sent back the shorter way.
float violation(const Bend &c, float phi) {
    if (phi >= c.min && phi <= c.max) return 0.0f;
    if (!c.hinge) return phi < c.min ? phi - c.min : phi - c.max;
    const float below = wrap(phi - c.min), above = wrap(phi - c.max);
    return std::fabs(below) < std::fabs(above) ? below : above;
}

// Newton steps on φ toward the bound it broke, mass-weighted: ∇_a φ = n × u/|u|²,
// ∇_c φ = n × v/|v|², ∇_b φ = −∇_a φ − ∇_c φ, and every particle moves by
// λ·w·∇ with λ = −C/Σ w|∇|². The gradients sum to 0 and φ is unchanged by
// turning a, b, c together about n, so Σ m·Δx = 0 and the angular momentum
// about n is kept. A tangent step turns a bone by a little less or more than
// asked (40° off: lands 0.1–0.6° past the bound), so the step is repeated on
// the remaining error, up to kNewtonSteps times: the item lands on its bound
// rather than overshooting into the allowed range.
constexpr int kNewtonSteps = 4;
constexpr float kLanded = 1e-6f;  // radians

void project(tether_particles *p, void *items, uint32_t count, const tether_step *) noexcept {
    Bend *__restrict list = static_cast<Bend *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        Bend &c = list[i];
        Measured m = measure(p, c);
        const float first = violation(c, m.phi);
        if (first == 0.0f) continue;
        if (m.degenerate) {
            ++c.degenerate;
            continue;
        }
        const float bound = m.phi - first;  // the bound it broke (wrapped for a hinge)
        float C = first;
        for (int step = 0; step < kNewtonSteps && std::fabs(C) > kLanded && !m.degenerate; ++step) {
            const float uu = dot(m.u, m.u), vv = dot(m.v, m.v);
            const Vec ga = (1.0f / uu) * cross(m.n, m.u), gc = (1.0f / vv) * cross(m.n, m.v);
            const Vec gb = Vec{0, 0, 0} - (ga + gc);
            const float S = c.wa * dot(ga, ga) + c.wb * dot(gb, gb) + c.wc * dot(gc, gc);
            if (!(S > 0.0f)) break;
            const float lambda = -C / S;
            const Vec da = (lambda * c.wa) * ga, db = (lambda * c.wb) * gb, dc = (lambda * c.wc) * gc;
            p->x[c.a] += da.x, p->y[c.a] += da.y, p->z[c.a] += da.z;
            p->x[c.b] += db.x, p->y[c.b] += db.y, p->z[c.b] += db.z;
            p->x[c.c] += dc.x, p->y[c.c] += dc.y, p->z[c.c] += dc.z;
            m = measure(p, c);
            C = c.hinge ? wrap(m.phi - bound) : m.phi - bound;
        }
    }
}

// The violation in radians (an angle is already relative), 0 inside.
void residual(const tether_particles *p, const void *items, uint32_t count, double *sum_sq,
              double *max) noexcept {
    const Bend *list = static_cast<const Bend *>(items);
    double sum = 0, worst = *max;
    for (uint32_t i = 0; i < count; ++i) {
        const Measured m = measure(p, list[i]);
        const double e = std::fabs(double(violation(list[i], m.phi)));
        sum += e * e;
        worst = std::max(worst, e);
    }
    *sum_sq += sum;
    *max = worst;
}

constexpr const char *kCounterNames[] = {"degenerate", nullptr};

void counters(const void *items, uint32_t count, uint64_t *totals) noexcept {
    const Bend *list = static_cast<const Bend *>(items);
    for (uint32_t i = 0; i < count; ++i) totals[0] += list[i].degenerate;
}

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
};

}  // namespace

namespace limits {

const tether_constraint_kind angle_limit = with_counters(
    kind("angle_limit", "keeps the bend at b between bones a->b and b->c in [min, max] radians (0 = straight)",
         sizeof(Bend), kAngleParams, std::size(kAngleParams), init_angle, project, residual),
    kCounterNames, counters);
const tether_constraint_kind hinge_limit = with_counters(
    kind("hinge_limit",
         "keeps the signed bend at b about the axis axis_a->axis_b in [min, max] radians (right-hand rule)",
         sizeof(Bend), kHingeParams, std::size(kHingeParams), init_hinge, project, residual),
    kCounterNames, counters);

}  // namespace limits
