// Distance limits: min_distance (a stick that only pushes), max_distance (a
// rope: it only pulls) and distance_range, all one item record and one
// kernel, |x_b − x_a| clamped into [min, max]; each kind's schema shows the
// bounds it has and its init() sets the other.
#include "limits.h"

#include "../common/kernel.h"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>

namespace {

struct Range {
    uint32_t a, b;
    float min, max;  // metres; max = +inf for min_distance
    float wa, wb;    // w_a/(w_a+w_b), w_b/(w_a+w_b): each end's share of a correction
};

constexpr float kCoincidentSq = 1e-30f;  // no direction to push along (as stick)

float distance(const tether_particles *p, uint32_t a, uint32_t b) {
    return std::hypot(p->x[b] - p->x[a], p->y[b] - p->y[a], p->z[b] - p->z[a]);
}

// Checks what every distance kind shares and fills the weights; a NaN bound
// (TETHER_DERIVED) becomes the particles' distance now.
int check(const char *kind, const tether_particles *p, Range &c, char *err, size_t err_size) {
    if (c.a >= p->count || c.b >= p->count) {
        std::snprintf(err, err_size, "%s: particle %u out of range (%u particles)", kind, std::max(c.a, c.b),
                      p->count);
        return 1;
    }
    if (c.a == c.b) {
        std::snprintf(err, err_size, "%s: a and b are the same particle (%u)", kind, c.a);
        return 1;
    }
    const float now = distance(p, c.a, c.b);
    if (std::isnan(c.min)) c.min = now;
    if (std::isnan(c.max)) c.max = now;
    if (!(c.min <= c.max)) {
        std::snprintf(err, err_size, "%s: min %g is greater than max %g", kind, double(c.min), double(c.max));
        return 1;
    }
    const float wa = p->inv_mass[c.a], wb = p->inv_mass[c.b], w = wa + wb;
    c.wa = w > 0 ? wa / w : 0.0f;
    c.wb = w > 0 ? wb / w : 0.0f;
    return 0;
}

int init_min(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    Range &c = *static_cast<Range *>(item);
    c.max = std::numeric_limits<float>::infinity();
    return check("min_distance", p, c, err, err_size);
}

int init_max(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    Range &c = *static_cast<Range *>(item);
    c.min = 0.0f;
    return check("max_distance", p, c, err, err_size);
}

int init_range(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    return check("distance_range", p, *static_cast<Range *>(item), err, err_size);
}

// The stick's exact step toward the nearest bound: with l = |δ| and
// t = clamp(l, min, max), s = 1 − t/l is 0 inside the range, so an item that
// holds moves nothing, and a violated one lands exactly on its bound.
inline void project_one(float *__restrict x, float *__restrict y, float *__restrict z, const Range &c) {
    const float dx = x[c.b] - x[c.a], dy = y[c.b] - y[c.a], dz = z[c.b] - z[c.a];
    const float d2 = dx * dx + dy * dy + dz * dz;
    const float l = std::sqrt(d2);
    const float s = 1.0f - std::clamp(l, c.min, c.max) / l;
    // Most limits hold (a long-range attachment nearly always): they write nothing.
    if (!(s != 0.0f && d2 > kCoincidentSq)) return;
    tether_kernel::move_pair(x, y, z, c.a, c.b, c.wa * s, c.wb * s, dx, dy, dz);
}

#if defined(__AVX2__)
#if defined(__AVX512F__)
using Floats = float __attribute__((vector_size(64)));
using Mask = int32_t __attribute__((vector_size(64)));
// Masked, all lanes: GCC 12 warns of the unmasked ones' undefined pass-through.
inline Floats vector_sqrt(Floats v) { return Floats(_mm512_mask_sqrt_ps(__m512(v), 0xFFFF, __m512(v))); }
inline Floats gather(const float *base, Mask at) {
    return Floats(_mm512_mask_i32gather_ps(_mm512_setzero_ps(), 0xFFFF, __m512i(at), base, 4));
}
#else
using Floats = float __attribute__((vector_size(32)));
using Mask = int32_t __attribute__((vector_size(32)));
inline Floats vector_sqrt(Floats v) { return Floats(_mm256_sqrt_ps(__m256(v))); }
inline Floats gather(const float *base, Mask at) { return Floats(_mm256_i32gather_ps(base, __m256i(at), 4)); }
#endif
constexpr uint32_t kLanes = sizeof(Floats) / sizeof(float);

inline bool all(Mask m) {
    int32_t every = -1;
    for (uint32_t k = 0; k < kLanes; ++k) every &= m[k];
    return every != 0;
}

inline bool any(Mask m) {
    int32_t some = 0;
    for (uint32_t k = 0; k < kLanes; ++k) some |= m[k];
    return some != 0;
}

// A vector of independent items whose b ends are a run of consecutive
// particles and whose a ends are one immovable particle (long-range
// attachments to a held corner, coloured) or a run of movable ones: plain
// vector loads and stores, the same operations as project_one() in the same
// order, so the same bits. Returns false (nothing done) for any other vector.
inline bool project_lanes(float *__restrict x, float *__restrict y, float *__restrict z, const Range *c) {
    // The records' fields, lane k from record k (six words apart).
    constexpr uint32_t kWords = sizeof(Range) / sizeof(float);
    static_assert(sizeof(Range) % sizeof(float) == 0);
    Mask lane, words;
    for (uint32_t k = 0; k < kLanes; ++k) lane[k] = int32_t(k), words[k] = int32_t(k * kWords);
    const float *base = reinterpret_cast<const float *>(c);
    const Mask ia = Mask(gather(base + offsetof(Range, a) / 4, words));
    const Mask ib = Mask(gather(base + offsetof(Range, b) / 4, words));
    const Floats wa = gather(base + offsetof(Range, wa) / 4, words), wb = gather(base + offsetof(Range, wb) / 4, words);
    const uint32_t a0 = c[0].a, b0 = c[0].b;
    const bool one_a = c[0].wa == 0.0f;  // an immovable a, shared by every lane, never stored
    const Mask a_ok = one_a ? (ia == int32_t(a0)) & (wa == 0.0f) : (ia == int32_t(a0) + lane) & (wa != 0.0f);
    if (!all(a_ok & (ib == int32_t(b0) + lane) & (wb != 0.0f))) return false;
    const Floats lo = gather(base + offsetof(Range, min) / 4, words);
    const Floats hi = gather(base + offsetof(Range, max) / 4, words);
    const auto load = [](const float *at) {
        Floats v;
        std::memcpy(&v, at, sizeof v);
        return v;
    };
    const auto store = [](float *at, Floats v) { std::memcpy(at, &v, sizeof v); };
    const Floats xb = load(x + b0), yb = load(y + b0), zb = load(z + b0);
    const Floats xa = one_a ? Floats{} + x[a0] : load(x + a0), ya = one_a ? Floats{} + y[a0] : load(y + a0),
                 za = one_a ? Floats{} + z[a0] : load(z + a0);
    const Floats dx = xb - xa, dy = yb - ya, dz = zb - za;
    const Floats d2 = dx * dx + dy * dy + dz * dz;
    const Floats l = vector_sqrt(d2);
    const Floats t = l < lo ? lo : hi < l ? hi : l;  // std::clamp, lane by lane (NaN stays l)
    const Floats s = 1.0f - t / l;
    const Mask moves = (s != 0.0f) & (d2 > kCoincidentSq);
    if (!any(moves)) return true;  // all hold: nothing is stored
    const Floats sa = wa * s, sb = wb * s;
    store(x + b0, moves ? xb + (-sb * dx) : xb), store(y + b0, moves ? yb + (-sb * dy) : yb),
        store(z + b0, moves ? zb + (-sb * dz) : zb);
    if (!one_a)
        store(x + a0, moves ? xa + sa * dx : xa), store(y + a0, moves ? ya + sa * dy : ya),
            store(z + a0, moves ? za + sa * dz : za);
    return true;
}
#endif

void project(tether_particles *p, void *items, uint32_t count, const tether_step *s) noexcept {
    float *__restrict x = p->x;
    float *__restrict y = p->y;
    float *__restrict z = p->z;
    const Range *__restrict list = static_cast<const Range *>(items);
    uint32_t i = 0;
#if !defined(__AVX2__)
    (void)s;
#else
    if (s->independent)
        for (; i + kLanes <= count; i += kLanes)
            if (!project_lanes(x, y, z, list + i))
                for (uint32_t k = i; k < i + kLanes; ++k) project_one(x, y, z, list[k]);
#endif
    for (; i < count; ++i) project_one(x, y, z, list[i]);  // Gauss–Seidel: each sees its predecessors
}

// Relative violation: (min − l)/min below the range, (l − max)/max above it
// (for a zero bound, the distance itself), 0 inside.
void residual(const tether_particles *p, const void *items, uint32_t count, double *sum_sq,
              double *max) noexcept {
    const Range *list = static_cast<const Range *>(items);
    tether_kernel::accumulate_residual(
        count,
        [&](uint32_t i) {
            const Range &c = list[i];
            const double l = distance(p, c.a, c.b);
            if (l < c.min) return (c.min - l) / c.min;
            if (l > c.max) return c.max > 0 ? (l - c.max) / c.max : l;
            return 0.0;
        },
        sum_sq, max);
}

constexpr tether_param kEnds[] = {
    {"a", TETHER_PARTICLE, offsetof(Range, a), TETHER_REQUIRED, 0, 0, 0, "first particle"},
    {"b", TETHER_PARTICLE, offsetof(Range, b), TETHER_REQUIRED, 0, 0, 0, "second particle"},
};
constexpr tether_param kMin = {"min", TETHER_NUMBER, offsetof(Range, min), 0, TETHER_DERIVED, 0, 1e30,
                               "smallest distance, m; default: the distance when the item is added"};
constexpr tether_param kMax = {"max", TETHER_NUMBER, offsetof(Range, max), 0, TETHER_DERIVED, 0, 1e30,
                               "largest distance, m; default: the distance when the item is added"};
constexpr tether_param kMinParams[] = {kEnds[0], kEnds[1], kMin};
constexpr tether_param kMaxParams[] = {kEnds[0], kEnds[1], kMax};
constexpr tether_param kRangeParams[] = {kEnds[0], kEnds[1], {"min", TETHER_NUMBER, offsetof(Range, min),
                                         TETHER_REQUIRED, 0, 0, 1e30, "smallest distance, m"},
                                         {"max", TETHER_NUMBER, offsetof(Range, max), TETHER_REQUIRED, 0, 0,
                                          1e30, "largest distance, m (>= min)"}};

}  // namespace

namespace limits {

const tether_constraint_kind min_distance =
    kind("min_distance", "keeps |b - a| >= min: a stick that only pushes (exact, mass-weighted)", sizeof(Range),
         kMinParams, std::size(kMinParams), init_min, project, residual);
const tether_constraint_kind max_distance =
    kind("max_distance", "keeps |b - a| <= max: a rope that only pulls (exact, mass-weighted)", sizeof(Range),
         kMaxParams, std::size(kMaxParams), init_max, project, residual);
const tether_constraint_kind distance_range =
    kind("distance_range", "keeps min <= |b - a| <= max (exact, mass-weighted)", sizeof(Range),
         kRangeParams, std::size(kRangeParams), init_range, project, residual);

}  // namespace limits
