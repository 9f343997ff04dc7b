#include "geometry/penetration.h"

#include <ccd/ccd.h>

#include <algorithm>
#include <cmath>

namespace tether::shapes {

namespace {

static_assert(sizeof(ccd_real_t) == sizeof(double), "Tether expects libccd built in double precision");

void hull_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *out) {
    const Vec3 s = static_cast<const Hull *>(obj)->support(Vec3(dir->v[0], dir->v[1], dir->v[2]));
    out->v[0] = s.x(), out->v[1] = s.y(), out->v[2] = s.z();
}

void hull_center(const void *obj, ccd_vec3_t *out) {
    const Vec3 &c = static_cast<const Hull *>(obj)->center;
    out->v[0] = c.x(), out->v[1] = c.y(), out->v[2] = c.z();
}

// libccd's iteration cap: MPR and EPA converge in a few dozen on these shapes;
// the cap only bounds the time spent on a degenerate pair.
constexpr unsigned long kMaxIterations = 100;
// Measured: at libccd's default 1e-4, MPR's normal for a sphere just into a
// triangle is off by 4e-5; at 1e-8 it is exact to rounding, for 10% more time.
constexpr double kTolerance = 1e-8;

}  // namespace

std::optional<Penetration> penetrate(const Hull &a, const Hull &b, Method method) {
    ccd_t ccd;
    CCD_INIT(&ccd);
    ccd.support1 = ccd.support2 = hull_support;
    ccd.center1 = ccd.center2 = hull_center;
    ccd.max_iterations = kMaxIterations;
    ccd.mpr_tolerance = ccd.epa_tolerance = kTolerance;
    ccd_real_t depth = 0;
    ccd_vec3_t dir{}, pos{};
    const int r = method == Method::mpr ? ccdMPRPenetration(&a, &b, &ccd, &depth, &dir, &pos)
                                        : ccdGJKPenetration(&a, &b, &ccd, &depth, &dir, &pos);
    const Vec3 n = -Vec3(dir.v[0], dir.v[1], dir.v[2]);
    if (r != 0 || !std::isfinite(depth) || !n.allFinite() || !(n.norm() > 0.5)) return std::nullopt;
    return Penetration{n.normalized(), depth};
}

Witness witness(const Hull &a, const Hull &b, const Vec3 &n) {
    const Vec3 p = a.support(-n);
    const double depth = n.dot(b.support(n) - p);
    return {p, p + depth * n, depth};
}

namespace {

// The normal of the plane a flat set of points lies in; zero when the points
// span a volume, or only a line or a point.
Vec3 flat_normal(std::span<const Vec3> v, double eps) {
    size_t far = 0, wide = 0;
    for (size_t k = 1; k < v.size(); ++k)
        if ((v[k] - v[0]).squaredNorm() > (v[far] - v[0]).squaredNorm()) far = k;
    const Vec3 axis = v[far] - v[0];
    for (size_t k = 1; k < v.size(); ++k)
        if (axis.cross(v[k] - v[0]).squaredNorm() > axis.cross(v[wide] - v[0]).squaredNorm()) wide = k;
    const Vec3 n = axis.cross(v[wide] - v[0]);
    if (!(n.norm() > eps * eps)) return Vec3::Zero();
    const Vec3 unit = n.normalized();
    for (const Vec3 &p : v)
        if (std::abs(unit.dot(p - v[0])) > eps) return Vec3::Zero();
    return unit;
}

}  // namespace

Separation separation_apart(const Distance &d, const Hull &a, const Hull &b) {
    return {(d.on_a - d.on_b) / d.distance, d.distance - a.radius - b.radius};
}

std::optional<Separation> separation(const Hull &a, const Hull &b, double margin, Method method,
                                     const Vec3 &prefer) {
    const Distance d = core_distance(a, b);
    if (!d.overlap) {
        const Separation apart = separation_apart(d, a, b);
        if (apart.separation > margin) return std::nullopt;
        return apart;
    }
    // The witness depth along any direction is at least the true depth, so
    // the shallowest of a few candidates is the best answer among them. First
    // libccd's normal for the cores, or, when the cores only touch (libccd
    // then finds nothing, or depth 0 in any direction), for the cores grown by
    // the margin. Either is only an estimate near a large flat contact (MPR's
    // is the face its ray from the centres happens to pierce), so a is backed
    // off along it until the cores are apart and GJK names the features that
    // touch: their normal is exact for a touching or shallow overlap. Then
    // either side of a flat core's plane (a point or a stick in a triangle's
    // plane, where the Minkowski difference has no volume), and the line
    // between the centres.
    const double scale = std::max(a.bounds().size(), b.bounds().size());
    const double grow = std::max(margin, 1e-6 * scale);
    Vec3 candidates[7];
    int n = 0;
    const auto core = penetrate(Hull(a.vertices, 0), Hull(b.vertices, 0), method);
    std::optional<Penetration> estimate;
    if (core && core->depth > 1e-9 * scale) estimate = core;
    else estimate = penetrate(Hull(a.vertices, a.radius + grow), b, method);
    if (estimate) {
        candidates[n++] = estimate->normal;
        const Vec3 shift = (estimate->depth + grow) * estimate->normal;
        if (const Distance apart = core_distance(a, b, shift); !apart.overlap)
            candidates[n++] = (apart.on_a - apart.on_b) / apart.distance;
    }
    for (const Hull *h : {&a, &b})
        if (const Vec3 f = flat_normal(h->vertices, 1e-9 * scale); f != Vec3::Zero()) candidates[n++] = f, candidates[n++] = -f;
    const Vec3 c = a.center - b.center;
    candidates[n++] = c.norm() > 0 ? Vec3(c.normalized()) : Vec3::UnitZ();
    // Shallower by more than rounding wins; as shallow, more along `prefer`.
    const double tie = 1e-12 * scale;
    Separation best{candidates[0], -witness(a, b, candidates[0]).depth};
    for (int k = 1; k < n; ++k) {
        const double s = -witness(a, b, candidates[k]).depth;
        if (s > best.separation + tie || (s >= best.separation - tie && candidates[k].dot(prefer) > best.normal.dot(prefer)))
            best = {candidates[k], s};
    }
    return best;
}

}  // namespace tether::shapes
