// stick: keeps two particles at a fixed distance — Jakobsen's stick
// constraint, mass-weighted, with the optional square-root approximation,
// and optionally compliant (XPBD: stiffness independent of iterations and dt).
// Every correction is scaled by the host's over-relaxation ω = 1 +
// s->over_relaxation (SOR); at ω = 1 the hot loops are instantiated without
// the multiply, the code and bits of the plain kernel.
#include "../common/kernel.h"

#include <tether/plugin.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>
#include <utility>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace {

// 32 bytes, two to a cache line: the 128×128 cloth's sticks then fit a
// core's L2 cache when split over two threads. The first 16 bytes are what
// the hot loop reads, so eight sticks' worth is eight 16-byte loads and a
// transpose; then the parameters. The rare scalar-path sticks keep their
// state in the third word, which the hot loop never uses for them, and
// derive their mass weights from the particles.
struct Stick {
    uint32_t a, b;  // the two particles
    union {         // one meaning per stick, fixed by init()
        float rest_sq;       // rigid: r² for the approximation; −r (sign bit set) for the exact projection
        float lambda;        // compliant: the accumulated multiplier, reset each (sub)step
        uint32_t fallbacks;  // SHAKE: steps refused by the safeguard, projected classically
    };
    float wa;             // w_a/(w_a+w_b); −1 marks a stick for the scalar path:
                          // compliant, SHAKE, or both ends immovable
    float rest;           // rest length r (parameter)
    uint32_t approx;      // 1: replace |δ| by its Taylor step around r (parameter)
    float compliance;     // m/N; 0 = rigid (parameter)
    uint32_t shake;       // 1: project along the start-of-step direction (parameter)
};
static_assert(sizeof(Stick) == 32);

// The ends' mass weights w/(w_a+w_b), as init() and the SIMD path derive
// them (the second as 1 − the first); 0 when both are immovable.
struct Weights {
    float a, b;
};
inline Weights weights(const tether_particles *p, const Stick &c) {
    const float wa = p->inv_mass[c.a], w = wa + p->inv_mass[c.b];
    const float a = w > 0 ? wa / w : 0.0f;
    return {a, w > 0 ? 1.0f - a : 0.0f};
}

// Below this |δ|² (|δ| ≈ 1e-15) the direction a→b is rounding noise, so a
// stick whose ends meet is not projected along it (see separate()).
constexpr float kCoincidentSq = 1e-30f;

// One expression for |δ|² in init() and project(), built without FMA
// contraction (CMakeLists.txt), so a derived rest length reproduces the very
// same float and the first projection is an exact no-op. The SIMD path below
// uses the same operations in the same order, so both give identical bits:
// results do not depend on how a call is split between them or over threads.
// A template, so the SIMD kernels use it on whole vectors (GCC and clang give
// __m256 and __m512 arithmetic operators).
template <class T>
inline T length_sq(T dx, T dy, T dz) {
    return dx * dx + dy * dy + dz * dz;
}

inline float distance_sq(const tether_particles *p, uint32_t a, uint32_t b) {
    return length_sq(p->x[b] - p->x[a], p->y[b] - p->y[a], p->z[b] - p->z[a]);
}

int init(const tether_particles *p, void *item, char *err, size_t err_size) noexcept {
    Stick &c = *static_cast<Stick *>(item);
    if (c.a >= p->count || c.b >= p->count) {
        std::snprintf(err, err_size, "stick: particle %u out of range (%u particles)",
                      std::max(c.a, c.b) + 1, p->count);
        return 1;
    }
    if (c.a == c.b) {
        std::snprintf(err, err_size, "stick: a and b are the same particle (#%u)", c.a + 1);
        return 1;
    }
    if (c.shake && c.compliance > 0) {
        std::snprintf(err, err_size, "stick: shake and compliance cannot be combined (choose one)");
        return 1;
    }
    float rest_sq;
    if (std::isnan(c.rest)) {
        rest_sq = distance_sq(p, c.a, c.b);
        c.rest = std::sqrt(rest_sq);  // r² stays |δ|², not r·r, which may round differently
    } else {
        rest_sq = c.rest * c.rest;
    }
    if (!std::isfinite(rest_sq)) {
        std::snprintf(err, err_size, "stick: rest length %g too large (its square overflows float)",
                      double(c.rest));
        return 1;
    }
    // The second end's weight is derived as 1 − the first's, which is accurate
    // only when it is the larger weight: the first end is made the heavier
    // (a 1:10⁶ stick the other way round would lose 5% of the heavy end's
    // weight to rounding, and momentum with it). Swapping ends changes nothing else.
    if (p->inv_mass[c.a] > p->inv_mass[c.b]) std::swap(c.a, c.b);
    const bool movable = p->inv_mass[c.a] + p->inv_mass[c.b] > 0;
    const bool rigid = movable && c.compliance == 0 && !c.shake;
    c.wa = rigid ? weights(p, c).a : -1.0f;
    if (rigid) c.rest_sq = c.approx ? rest_sq : -c.rest;
    else if (c.shake) c.fallbacks = 0;
    else c.lambda = 0;
    return 0;
}

// The correction factor s: δ' = (1 − s)·δ has length r. Exact: s = 1 − r/|δ|.
// Approximate (|δ| ≈ (r² + δ·δ)/(2r)): s = (δ·δ − r²)/(δ·δ + r²), which is
// 1 − 2r²/(δ·δ + r²) without cancelling 1 − (≈1), and exactly 0 at rest.
// `rest` is the item's hot field: r² (approximate) or −r (exact). Only for
// ends apart (|δ|² > kCoincidentSq): the callers deal with coincident ones.
inline float factor(float d2, float rest) {
    if (std::signbit(rest)) return 1.0f - std::fabs(rest) / std::sqrt(d2);
    return (d2 - rest) / (d2 + rest);
}

// Coincident ends (|δ|² ≤ kCoincidentSq) give no direction to project along,
// and left alone a stick of r > 0 would stay violated for good. They are
// pushed apart along the stick's direction at the start of the (sub)step (x*,
// which Verlet keeps), or along +x when the ends met then too: a fixed,
// deterministic choice. a moves by −ka·u, b by +kb·u.
inline void move_apart(tether_particles *p, const Stick &c, float ka, float kb) {
    float u[3] = {p->px[c.b] - p->px[c.a], p->py[c.b] - p->py[c.a], p->pz[c.b] - p->pz[c.a]};
    const float u2 = length_sq(u[0], u[1], u[2]);
    if (u2 > kCoincidentSq) {
        const float k = 1.0f / std::sqrt(u2);
        u[0] *= k, u[1] *= k, u[2] *= k;
    } else {
        u[0] = 1.0f, u[1] = 0.0f, u[2] = 0.0f;
    }
    tether_kernel::move_particle(p->x, p->y, p->z, c.a, ka, {-ka * u[0], -ka * u[1], -ka * u[2]});
    tether_kernel::move_particle(p->x, p->y, p->z, c.b, kb, {kb * u[0], kb * u[1], kb * u[2]});
}

// A rigid stick: the ends go r apart in one projection, mass-weighted.
inline void separate(tether_particles *p, const Stick &c) {
    const Weights w = weights(p, c);
    move_apart(p, c, w.a * c.rest, w.b * c.rest);
}

// XPBD (Macklin et al. 2016): C = |δ| − r, Δλ = (−C − α̃λ)/(w_a + w_b + α̃),
// α̃ = compliance/dt²; x_a moves by −w_a·∇C·Δλ... along δ/|δ|.
inline void project_compliant(tether_particles *p, Stick &c, const tether_step *s, float omega) {
    float *x = p->x, *y = p->y, *z = p->z;
    if (s->pass == 0) c.lambda = 0;
    const float dx = x[c.b] - x[c.a], dy = y[c.b] - y[c.a], dz = z[c.b] - z[c.a];
    const float d2 = length_sq(dx, dy, dz);
    const float alpha = c.compliance / (s->dt * s->dt);
    const float inv_mass_sum = p->inv_mass[c.a] + p->inv_mass[c.b];
    if (d2 <= kCoincidentSq) {  // C = −r along move_apart()'s direction
        if (c.rest == 0) return;
        const float dlambda = omega * (c.rest - alpha * c.lambda) / (inv_mass_sum + alpha);
        c.lambda += dlambda;
        return move_apart(p, c, p->inv_mass[c.a] * dlambda, p->inv_mass[c.b] * dlambda);
    }
    const float len = std::sqrt(d2);
    const float dlambda = omega * (-(len - c.rest) - alpha * c.lambda) / (inv_mass_sum + alpha);
    c.lambda += dlambda;
    const float k = -dlambda / len;  // per unit δ
    const float ka = p->inv_mass[c.a] * k, kb = p->inv_mass[c.b] * k;
    tether_kernel::move_particle(x, y, z, c.a, ka, {ka * dx, ka * dy, ka * dz});
    tether_kernel::move_particle(x, y, z, c.b, kb, {-kb * dx, -kb * dy, -kb * dz});
}

// The classic projection along the current direction, exact.
inline void project_classic(tether_particles *p, const Stick &c, float omega) {
    float *x = p->x, *y = p->y, *z = p->z;
    const float dx = x[c.b] - x[c.a], dy = y[c.b] - y[c.a], dz = z[c.b] - z[c.a];
    const float d2 = length_sq(dx, dy, dz);
    if (d2 <= kCoincidentSq) [[unlikely]] {  // at rest when r = 0
        if (c.rest > 0) separate(p, c);
        return;
    }
    const float f = factor(d2, -c.rest) * omega;
    const Weights w = weights(p, c);
    const float sa = w.a * f, sb = w.b * f;
    tether_kernel::move_particle(x, y, z, c.a, w.a, {sa * dx, sa * dy, sa * dz});
    tether_kernel::move_particle(x, y, z, c.b, w.b, {-sb * dx, -sb * dy, -sb * dz});
}

// SHAKE (Ryckaert, Ciccotti, Berendsen 1977): correct along d, the stick's
// direction at the start of the (sub)step (x*, which Verlet keeps), not the
// current one. Then position Verlet with constraints is symplectic and
// time-reversible: energy and angular momentum do not drain away. With
// δ' = δ + g·d, |δ'|² = r² is solved by Newton steps on g. The linearisation
// is only safe near the constraint: when d and δ are far from parallel, the
// correction is large against r, or Newton does not settle, the stick takes
// the classic projection instead, and the fallback is counted.
constexpr float kShakeMinCos = 0.5f;      // d and δ within 60°
constexpr float kShakeMaxMove = 0.5f;     // |g·d| at most half the rest length
constexpr int kShakeNewtonSteps = 4;
constexpr float kShakeTolerance = 1e-6f;  // on |δ'|²/r² − 1

inline void project_shake(tether_particles *p, Stick &c, float omega) {
    float *x = p->x, *y = p->y, *z = p->z;
    const float dxo = p->px[c.b] - p->px[c.a], dyo = p->py[c.b] - p->py[c.a], dzo = p->pz[c.b] - p->pz[c.a];
    const float dx = x[c.b] - x[c.a], dy = y[c.b] - y[c.a], dz = z[c.b] - z[c.a];
    const float r2 = c.rest * c.rest;
    const float d_d = length_sq(dxo, dyo, dzo), delta_d = dx * dxo + dy * dyo + dz * dzo;
    const float delta2 = length_sq(dx, dy, dz);
    bool safe = delta_d > kShakeMinCos * std::sqrt(d_d * delta2) && r2 > 0;
    float g = 0;
    for (int k = 0; safe && k < kShakeNewtonSteps; ++k) {
        const float ex = dx + g * dxo, ey = dy + g * dyo, ez = dz + g * dzo;
        const float e2 = length_sq(ex, ey, ez);
        if (std::fabs(e2 / r2 - 1.0f) < kShakeTolerance) break;
        const float slope = 2.0f * (ex * dxo + ey * dyo + ez * dzo);  // d|δ + g·d|²/dg
        if (!(slope > 0)) safe = false;
        else g += (r2 - e2) / slope;
    }
    if (safe) {
        const float ex = dx + g * dxo, ey = dy + g * dyo, ez = dz + g * dzo;
        safe = std::fabs(length_sq(ex, ey, ez) / r2 - 1.0f) < 1e-3f && g * g * d_d < kShakeMaxMove * kShakeMaxMove * r2;
    }
    if (!safe) {
        ++c.fallbacks;
        return project_classic(p, c, omega);
    }
    g *= omega;
    // δ' = δ + g·d: a moves by −w_a/(w_a+w_b)·g·d, b by +w_b/(w_a+w_b)·g·d.
    const Weights w = weights(p, c);
    const float ga = w.a * g, gb = w.b * g;
    tether_kernel::move_particle(x, y, z, c.a, ga, {-ga * dxo, -ga * dyo, -ga * dzo});
    tether_kernel::move_particle(x, y, z, c.b, gb, {gb * dxo, gb * dyo, gb * dzo});
}

// With δ = x_b − x_a, moving a by wa·s·δ and b by −wb·s·δ makes |δ'| = r: a
// stretched stick (s > 0) shortens, a compressed one (s < 0) lengthens, and
// Σ m·x is kept because m_a·wa = m_b·wb.
// The position arrays, read from the view once per call: the rare paths
// take the view by pointer, so inside the loop the compiler would reload
// them after every stick.
struct Positions {
    float *__restrict x;
    float *__restrict y;
    float *__restrict z;
};

template <bool Relaxed>
inline void project_one(tether_particles *p, Positions q, Stick &c, const tether_step *s, float omega) {
    if (c.wa < 0) {
        if (c.shake) return project_shake(p, c, omega);
        if (p->inv_mass[c.a] + p->inv_mass[c.b] > 0) return project_compliant(p, c, s, omega);
        return;  // both ends immovable
    }
    float *__restrict x = q.x;
    float *__restrict y = q.y;
    float *__restrict z = q.z;
    const float dx = x[c.b] - x[c.a], dy = y[c.b] - y[c.a], dz = z[c.b] - z[c.a];
    const float d2 = length_sq(dx, dy, dz);
    if (d2 <= kCoincidentSq) [[unlikely]] {  // at rest when r = 0
        if (c.rest_sq != 0) separate(p, c);
        return;
    }
    float f = factor(d2, c.rest_sq);
    if constexpr (Relaxed) f *= omega;  // off the plain path's dependency chain
    const float sa = c.wa * f, sb = (1.0f - c.wa) * f;
    // a is the heavier end, so the one that may be immovable (wa = 0): never written then.
    if (c.wa != 0.0f) x[c.a] += sa * dx, y[c.a] += sa * dy, z[c.a] += sa * dz;
    x[c.b] -= sb * dx, y[c.b] -= sb * dy, z[c.b] -= sb * dz;
}

#if defined(__AVX2__)
// The ends' moves for a whole vector of sticks, as project_one() makes them
// per stick: the same operations in the same order at any width.
template <class V>
inline void move_ends(V wa, V f, V dx, V dy, V dz, V *xa, V *ya, V *za, V *xb, V *yb, V *zb) {
    const V sa = wa * f, sb = (1.0f - wa) * f;
    *xa += sa * dx, *ya += sa * dy, *za += sa * dz;
    *xb -= sb * dx, *yb -= sb * dy, *zb -= sb * dz;
}

// Eight independent sticks at once. Where their ends are runs of consecutive
// particles (a grid's vertical and diagonal sticks, coloured) or consecutive
// pairs (its horizontal ones), positions are plain vector loads and stores;
// otherwise lanes are gathered and scattered.
// Returns false (nothing done) when a stick of the eight needs the scalar path.
// Relaxed: scale f by omega; the plain instantiation is the kernel without
// the multiply, so ω = 1 costs nothing.
template <bool Relaxed>
inline bool project_eight(tether_particles *p, Stick *c, __m256 omega) {
    // Transpose the eight 16-byte heads into a, b, r², wa vectors.
    __m128 h[8];
    for (int k = 0; k < 8; ++k) h[k] = _mm_loadu_ps(reinterpret_cast<const float *>(c + k));
    const __m256 q0 = _mm256_set_m128(h[4], h[0]), q1 = _mm256_set_m128(h[5], h[1]);
    const __m256 q2 = _mm256_set_m128(h[6], h[2]), q3 = _mm256_set_m128(h[7], h[3]);
    const __m256 t0 = _mm256_unpacklo_ps(q0, q1), t1 = _mm256_unpackhi_ps(q0, q1);
    const __m256 t2 = _mm256_unpacklo_ps(q2, q3), t3 = _mm256_unpackhi_ps(q2, q3);
    const __m256i ia = _mm256_castps_si256(_mm256_shuffle_ps(t0, t2, 0x44));
    const __m256i ib = _mm256_castps_si256(_mm256_shuffle_ps(t0, t2, 0xEE));
    const __m256 rest_sq = _mm256_shuffle_ps(t1, t3, 0x44);
    const __m256 wa = _mm256_shuffle_ps(t1, t3, 0xEE);
    // wa < 0 (compliant, SHAKE) or 0 (a is immovable, and must not be stored to): the scalar path.
    if (_mm256_movemask_ps(_mm256_cmp_ps(wa, _mm256_setzero_ps(), _CMP_GT_OQ)) != 0xFF) return false;

    const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const uint32_t a0 = c[0].a, b0 = c[0].b;
    const __m256i run_a = _mm256_add_epi32(_mm256_set1_epi32(int(a0)), lanes);
    const __m256i run_b = _mm256_add_epi32(_mm256_set1_epi32(int(b0)), lanes);
    const bool runs = _mm256_movemask_epi8(_mm256_and_si256(_mm256_cmpeq_epi32(ia, run_a),
                                                            _mm256_cmpeq_epi32(ib, run_b))) == -1;
    // A grid's horizontal sticks, coloured: (a0, a0+1), (a0+2, a0+3), ... —
    // sixteen consecutive particles, a in the even lanes and b in the odd.
    const __m256i pairs_a = _mm256_add_epi32(_mm256_set1_epi32(int(a0)), _mm256_add_epi32(lanes, lanes));
    const bool pairs = !runs && b0 == a0 + 1 &&
                       _mm256_movemask_epi8(_mm256_and_si256(
                           _mm256_cmpeq_epi32(ia, pairs_a),
                           _mm256_cmpeq_epi32(ib, _mm256_add_epi32(pairs_a, _mm256_set1_epi32(1))))) == -1;
    float *x = p->x, *y = p->y, *z = p->z;
    __m256 xa, ya, za, xb, yb, zb;
    // Even and odd elements of x[a0 .. a0+15], in stick order: the shuffle
    // takes them per 128-bit half, the permute puts the halves in order.
    auto split = [a0](const float *v, __m256 *even, __m256 *odd) {
        const __m256 lo = _mm256_loadu_ps(v + a0), hi = _mm256_loadu_ps(v + a0 + 8);
        *even = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(lo, hi, 0x88)), 0xD8));
        *odd = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(_mm256_shuffle_ps(lo, hi, 0xDD)), 0xD8));
    };
    auto join = [a0](float *v, __m256 even, __m256 odd) {
        const __m256 e = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(even), 0xD8));
        const __m256 o = _mm256_castpd_ps(_mm256_permute4x64_pd(_mm256_castps_pd(odd), 0xD8));
        _mm256_storeu_ps(v + a0, _mm256_unpacklo_ps(e, o));
        _mm256_storeu_ps(v + a0 + 8, _mm256_unpackhi_ps(e, o));
    };
    if (runs) {
        xa = _mm256_loadu_ps(x + a0), ya = _mm256_loadu_ps(y + a0), za = _mm256_loadu_ps(z + a0);
        xb = _mm256_loadu_ps(x + b0), yb = _mm256_loadu_ps(y + b0), zb = _mm256_loadu_ps(z + b0);
    } else if (pairs) {
        split(x, &xa, &xb), split(y, &ya, &yb), split(z, &za, &zb);
    } else {
        xa = _mm256_i32gather_ps(x, ia, 4), ya = _mm256_i32gather_ps(y, ia, 4), za = _mm256_i32gather_ps(z, ia, 4);
        xb = _mm256_i32gather_ps(x, ib, 4), yb = _mm256_i32gather_ps(y, ib, 4), zb = _mm256_i32gather_ps(z, ib, 4);
    }
    const __m256 dx = xb - xa, dy = yb - ya, dz = zb - za;
    const __m256 d2 = length_sq(dx, dy, dz);
    const __m256 sign = _mm256_set1_ps(-0.0f);
    const __m256 r2 = _mm256_andnot_ps(sign, rest_sq);
    const __m256 approx = _mm256_div_ps(_mm256_sub_ps(d2, r2), _mm256_add_ps(d2, r2));
    __m256 f = approx;
    if (const int exact_lanes = _mm256_movemask_ps(rest_sq)) {
        // r2 holds |−r| = r in these lanes: s = 1 − r/|δ|, as the scalar path.
        const __m256 exact = _mm256_sub_ps(_mm256_set1_ps(1.0f), _mm256_div_ps(r2, _mm256_sqrt_ps(d2)));
        f = exact_lanes == 0xFF ? exact : _mm256_blendv_ps(approx, exact, rest_sq);
    }
    const __m256 apart = _mm256_cmp_ps(d2, _mm256_set1_ps(kCoincidentSq), _CMP_GT_OQ);
    // Coincident ends of a stick with r > 0 are separated by the scalar path
    // (nothing is stored yet); with r = 0 they are at rest, f = 0.
    const __m256 coincident = _mm256_cmp_ps(d2, _mm256_set1_ps(kCoincidentSq), _CMP_LE_OQ);
    if (_mm256_movemask_ps(_mm256_and_ps(coincident, _mm256_cmp_ps(r2, _mm256_setzero_ps(), _CMP_GT_OQ))))
        return false;
    f = _mm256_and_ps(f, apart);
    if constexpr (Relaxed) f = f * omega;
    move_ends(wa, f, dx, dy, dz, &xa, &ya, &za, &xb, &yb, &zb);
    if (runs) {
        _mm256_storeu_ps(x + a0, xa), _mm256_storeu_ps(y + a0, ya), _mm256_storeu_ps(z + a0, za);
        _mm256_storeu_ps(x + b0, xb), _mm256_storeu_ps(y + b0, yb), _mm256_storeu_ps(z + b0, zb);
    } else if (pairs) {
        join(x, xa, xb), join(y, ya, yb), join(z, za, zb);
    } else {
#if defined(__AVX512VL__)
        // AVX-512's scatter (8 lanes) writes back in a tenth less time than
        // a spill and 48 scalar stores (128² cloth, one thread).
        _mm256_i32scatter_ps(x, ia, xa, 4), _mm256_i32scatter_ps(y, ia, ya, 4), _mm256_i32scatter_ps(z, ia, za, 4);
        _mm256_i32scatter_ps(x, ib, xb, 4), _mm256_i32scatter_ps(y, ib, yb, 4), _mm256_i32scatter_ps(z, ib, zb, 4);
#else
        alignas(32) float v[6][8];
        _mm256_store_ps(v[0], xa), _mm256_store_ps(v[1], ya), _mm256_store_ps(v[2], za);
        _mm256_store_ps(v[3], xb), _mm256_store_ps(v[4], yb), _mm256_store_ps(v[5], zb);
        for (int k = 0; k < 8; ++k) {
            x[c[k].a] = v[0][k], y[c[k].a] = v[1][k], z[c[k].a] = v[2][k];
            x[c[k].b] = v[3][k], y[c[k].b] = v[4][k], z[c[k].b] = v[5][k];
        }
#endif
    }
    return true;
}
#endif

#if defined(__AVX512F__)
// Sixteen independent sticks whose ends are runs of consecutive particles
// (a grid's vertical and diagonal sticks, coloured) or sixteen consecutive
// pairs (its horizontal ones): the same operations as project_eight(), in
// the same order, on twice the lanes. Returns false (nothing done) for any
// other sixteen, or when one needs the scalar path; project_eight() then
// takes them as two eights.
template <bool Relaxed>
inline bool project_sixteen(tether_particles *p, Stick *c, __m512 omega) {
    // The sixteen 16-byte heads, two sticks to a register, deinterleaved
    // into a, b, r², wa: first four sticks' fields each, then eight, then sixteen.
    const __m512i fours = _mm512_setr_epi32(0, 8, 16, 24, 1, 9, 17, 25, 2, 10, 18, 26, 3, 11, 19, 27);
    __m512 h[4];
    for (int k = 0; k < 4; ++k)
        h[k] = _mm512_permutex2var_ps(_mm512_loadu_ps(c + 4 * k), fours, _mm512_loadu_ps(c + 4 * k + 2));
    const __m512i first = _mm512_setr_epi32(0, 1, 2, 3, 16, 17, 18, 19, 4, 5, 6, 7, 20, 21, 22, 23);
    const __m512i second = _mm512_add_epi32(first, _mm512_set1_epi32(8));
    const __m512 ab01 = _mm512_permutex2var_ps(h[0], first, h[1]), rw01 = _mm512_permutex2var_ps(h[0], second, h[1]);
    const __m512 ab23 = _mm512_permutex2var_ps(h[2], first, h[3]), rw23 = _mm512_permutex2var_ps(h[2], second, h[3]);
    const __m512i low_halves = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 16, 17, 18, 19, 20, 21, 22, 23);
    const __m512i high_halves = _mm512_add_epi32(low_halves, _mm512_set1_epi32(8));
    const __m512i ia = _mm512_castps_si512(_mm512_permutex2var_ps(ab01, low_halves, ab23));
    const __m512i ib = _mm512_castps_si512(_mm512_permutex2var_ps(ab01, high_halves, ab23));
    const __m512 rest_sq = _mm512_permutex2var_ps(rw01, low_halves, rw23);
    const __m512 wa = _mm512_permutex2var_ps(rw01, high_halves, rw23);
    const __m512i zero = _mm512_setzero_si512();
    // wa < 0 (compliant, SHAKE) or 0 (a is immovable, and must not be stored to): the scalar path.
    if (_mm512_cmp_ps_mask(wa, _mm512_setzero_ps(), _CMP_GT_OQ) != 0xFFFF) return false;

    const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    const uint32_t a0 = c[0].a, b0 = c[0].b;
    const bool runs = _mm512_cmpeq_epi32_mask(ia, _mm512_add_epi32(_mm512_set1_epi32(int(a0)), lanes)) == 0xFFFF &&
                      _mm512_cmpeq_epi32_mask(ib, _mm512_add_epi32(_mm512_set1_epi32(int(b0)), lanes)) == 0xFFFF;
    const __m512i pairs_a = _mm512_add_epi32(_mm512_set1_epi32(int(a0)), _mm512_add_epi32(lanes, lanes));
    const bool pairs = !runs && _mm512_cmpeq_epi32_mask(ia, pairs_a) == 0xFFFF &&
                       _mm512_cmpeq_epi32_mask(ib, _mm512_add_epi32(pairs_a, _mm512_set1_epi32(1))) == 0xFFFF;
    if (!runs && !pairs) return false;

    float *x = p->x, *y = p->y, *z = p->z;
    // Pairs: x[a0 .. a0+31], a in the even elements and b in the odd.
    const __m512i even = _mm512_add_epi32(lanes, lanes), odd = _mm512_add_epi32(even, _mm512_set1_epi32(1));
    __m512 xa, ya, za, xb, yb, zb;
    auto load = [&](const float *v, __m512 *at_a, __m512 *at_b) {
        if (runs) {
            *at_a = _mm512_loadu_ps(v + a0), *at_b = _mm512_loadu_ps(v + b0);
        } else {
            const __m512 lo = _mm512_loadu_ps(v + a0), hi = _mm512_loadu_ps(v + a0 + 16);
            *at_a = _mm512_permutex2var_ps(lo, even, hi), *at_b = _mm512_permutex2var_ps(lo, odd, hi);
        }
    };
    load(x, &xa, &xb), load(y, &ya, &yb), load(z, &za, &zb);
    const __m512 dx = xb - xa, dy = yb - ya, dz = zb - za;
    const __m512 d2 = length_sq(dx, dy, dz);
    const __m512 r2 = _mm512_abs_ps(rest_sq);
    __m512 f = _mm512_div_ps(_mm512_sub_ps(d2, r2), _mm512_add_ps(d2, r2));
    if (const __mmask16 exact = _mm512_cmplt_epi32_mask(_mm512_castps_si512(rest_sq), zero)) {
        // r2 holds |−r| = r in these lanes: s = 1 − r/|δ|, as the scalar path.
        // (The masked square root: GCC 12 warns of the unmasked one's undefined pass-through.)
        f = _mm512_mask_sub_ps(f, exact, _mm512_set1_ps(1.0f), _mm512_div_ps(r2, _mm512_mask_sqrt_ps(d2, exact, d2)));
    }
    const __mmask16 apart = _mm512_cmp_ps_mask(d2, _mm512_set1_ps(kCoincidentSq), _CMP_GT_OQ);
    const __mmask16 coincident = _mm512_cmp_ps_mask(d2, _mm512_set1_ps(kCoincidentSq), _CMP_LE_OQ);
    if (coincident & _mm512_cmp_ps_mask(r2, _mm512_setzero_ps(), _CMP_GT_OQ)) return false;
    f = _mm512_maskz_mov_ps(apart, f);
    if constexpr (Relaxed) f = f * omega;
    move_ends(wa, f, dx, dy, dz, &xa, &ya, &za, &xb, &yb, &zb);
    // Pairs go back interleaved: a_k, b_k at a0 + 2k, a0 + 2k + 1.
    const __m512i first_eight = _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
    const __m512i last_eight = _mm512_add_epi32(first_eight, _mm512_set1_epi32(8));
    auto store = [&](float *v, __m512 at_a, __m512 at_b) {
        if (runs) {
            _mm512_storeu_ps(v + a0, at_a), _mm512_storeu_ps(v + b0, at_b);
        } else {
            _mm512_storeu_ps(v + a0, _mm512_permutex2var_ps(at_a, first_eight, at_b));
            _mm512_storeu_ps(v + a0 + 16, _mm512_permutex2var_ps(at_a, last_eight, at_b));
        }
    };
    store(x, xa, xb), store(y, ya, yb), store(z, za, zb);
    return true;
}
#endif

template <bool Relaxed>
void project_all(tether_particles *p, Stick *sticks, uint32_t count, const tether_step *s, float omega) noexcept {
    const Positions q{p->x, p->y, p->z};
    uint32_t i = 0;
#if defined(__AVX2__)
    if (s->independent) {
        const __m256 omega8 = _mm256_set1_ps(omega);
        auto eight = [&](uint32_t at) {
            if (!project_eight<Relaxed>(p, sticks + at, omega8))
                for (uint32_t k = at; k < at + 8; ++k) project_one<Relaxed>(p, q, sticks[k], s, omega);
        };
#if defined(__AVX512F__)
        const __m512 omega16 = _mm512_set1_ps(omega);
        for (; i + 16 <= count; i += 16)
            if (!project_sixteen<Relaxed>(p, sticks + i, omega16)) eight(i), eight(i + 8);
#endif
        for (; i + 8 <= count; i += 8) eight(i);
    }
#endif
    for (; i < count; ++i) project_one<Relaxed>(p, q, sticks[i], s, omega);  // Gauss–Seidel: each sees its predecessors
}

void project(tether_particles *p, void *items, uint32_t count, const tether_step *s) noexcept {
    Stick *sticks = static_cast<Stick *>(items);
    const float omega = 1.0f + s->over_relaxation;
    if (omega == 1.0f) project_all<false>(p, sticks, count, s, omega);
    else project_all<true>(p, sticks, count, s, omega);
}

constexpr const char *kCounterNames[] = {"shake_fallbacks", nullptr};

void counters(const void *items, uint32_t count, uint64_t *totals) noexcept {
    const Stick *sticks = static_cast<const Stick *>(items);
    for (uint32_t i = 0; i < count; ++i)
        if (sticks[i].shake) totals[0] += sticks[i].fallbacks;  // other sticks keep r² or λ in that word
}

void residual(const tether_particles *p, const void *items, uint32_t count, double *sum_sq,
              double *max) noexcept {
    const Stick *sticks = static_cast<const Stick *>(items);
    double sum = 0, worst = *max;
    for (uint32_t i = 0; i < count; ++i) {
        const Stick &c = sticks[i];
        // In double: a float |δ|² overflows beyond 1.8e19 m, and a measurement
        // must stay finite wherever the positions are.
        const double l = std::hypot(double(p->x[c.b]) - p->x[c.a], double(p->y[c.b]) - p->y[c.a],
                                    double(p->z[c.b]) - p->z[c.a]);
        // A zero-length stick has no scale to be relative to: report its length.
        const double e = c.rest > 0 ? std::fabs(l - c.rest) / c.rest : l;
        sum += e * e;
        worst = std::max(worst, e);
    }
    *sum_sq += sum;
    *max = worst;
}

// White at the rest length, shading to red at kFullStrain stretched and to
// blue at kFullStrain compressed: a hanging cloth shows where it stretches.
constexpr float kFullStrain = 0.2f;

uint32_t strain_colour(float strain) noexcept {
    // NaN (an end not finite: a line pictures leave out) as fully stretched.
    const float t = std::isnan(strain) ? 1.0f : std::clamp(strain / kFullStrain, -1.0f, 1.0f);
    const float rest[3] = {225, 225, 225};
    const float far[3] = {t > 0 ? 235.0f : 50.0f, t > 0 ? 50.0f : 110.0f, t > 0 ? 40.0f : 235.0f};
    const float f = std::fabs(t);
    auto mix = [&](int k) { return uint32_t(rest[k] + (far[k] - rest[k]) * f + 0.5f); };  // ≥ 0: rounds
    return TETHER_RGBA(mix(0), mix(1), mix(2), 255);
}

void draw(const tether_particles *p, const void *items, uint32_t count, const tether_draw *out) noexcept {
    const Stick *sticks = static_cast<const Stick *>(items);
    for (uint32_t i = 0; i < count; ++i) {
        const Stick &c = sticks[i];
        const float a[3] = {p->x[c.a], p->y[c.a], p->z[c.a]};
        const float b[3] = {p->x[c.b], p->y[c.b], p->z[c.b]};
        const float l = std::sqrt(distance_sq(p, c.a, c.b));
        // A zero-length stick has no scale: any length is full strain.
        const float strain = c.rest > 0 ? (l - c.rest) / c.rest : (l > 0 ? kFullStrain : 0.0f);
        out->line(out->host, a, b, strain_colour(strain));
    }
}

constexpr tether_param kParams[] = {
    {"a", TETHER_PARTICLE, offsetof(Stick, a), TETHER_REQUIRED, 0, 0, 0, "first particle"},
    {"b", TETHER_PARTICLE, offsetof(Stick, b), TETHER_REQUIRED, 0, 0, 0, "second particle"},
    {"rest", TETHER_NUMBER, offsetof(Stick, rest), 0, TETHER_DERIVED, 0, 1e30,
     "rest length; default: the particles' distance when the stick is added"},
    {"approx", TETHER_BOOL, offsetof(Stick, approx), 0, 0, 0, 1,
     "use the square-root approximation (one division, no square root)"},
    {"compliance", TETHER_NUMBER, offsetof(Stick, compliance), 0, 0, 0, 1e10,
     "inverse stiffness, m/N (XPBD); 0 = rigid. A compliant stick uses the exact length"},
    {"shake", TETHER_BOOL, offsetof(Stick, shake), 0, 0, 0, 1,
     "project along the start-of-step direction (SHAKE: keeps energy), with a classic fallback"},
};

constexpr tether_constraint_kind kStick = {
    .size = sizeof(tether_constraint_kind),
    .name = "stick",
    .doc = "keeps two particles at a rest length (mass-weighted projection)",
    .item_size = sizeof(Stick),
    .params = kParams,
    .param_count = std::size(kParams),
    .init = init,
    .project = project,
    .residual = residual,
    .counter_names = kCounterNames,
    .counters = counters,
    .draw = draw,
};

int register_stick(const tether_registry *r) { return r->constraint(r->host, &kStick); }

}  // namespace

TETHER_PLUGIN(register_stick)
