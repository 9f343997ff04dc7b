#include "geometry/manifold.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tether::shapes {

namespace {

using P2 = ManifoldBuilder::Point2;
constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();

double cross(const P2 &o, const P2 &a, const P2 &b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
double dot(const P2 &o, const P2 &a, const P2 &b) { return (a.x - o.x) * (b.x - o.x) + (a.y - o.y) * (b.y - o.y); }
double dist2(const P2 &a, const P2 &b) { return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y); }
P2 lerp(const P2 &a, const P2 &b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), kNoVertex}; }

// Two unit vectors completing n to an orthonormal basis, taken from the world
// axis least aligned with n so they are well conditioned.
void plane_basis(const Vec3 &n, Vec3 *t1, Vec3 *t2) {
    int k = 0;
    n.cwiseAbs().minCoeff(&k);
    *t1 = n.cross(Vec3::Unit(k)).normalized();
    *t2 = n.cross(*t1);
}

// The vertices of h within band of its extreme along d, projected on (t1, t2).
void touching_feature(const Hull &h, const Vec3 &d, double band, const Vec3 &t1, const Vec3 &t2,
                      std::vector<P2> *out) {
    double extreme = -std::numeric_limits<double>::infinity();
    for (const Vec3 &v : h.vertices) extreme = std::max(extreme, v.dot(d));
    out->clear();
    for (uint32_t k = 0; k < h.vertices.size(); ++k)
        if (h.vertices[k].dot(d) >= extreme - band) out->push_back({t1.dot(h.vertices[k]), t2.dot(h.vertices[k]), k});
}

// Drops points within eps of their cyclic predecessor (a polygon's repeats).
void drop_repeats(std::vector<P2> *p, double eps) {
    const double eps2 = eps * eps;
    size_t kept = 0;
    for (size_t i = 0; i < p->size(); ++i)
        if (kept == 0 || dist2((*p)[i], (*p)[kept - 1]) > eps2) (*p)[kept++] = (*p)[i];
    while (kept > 1 && dist2((*p)[kept - 1], (*p)[0]) <= eps2) --kept;
    p->resize(kept);
}

// Andrew's monotone chain, in place: the convex hull counter-clockwise with
// collinear points dropped, so a segment comes back as 2 points and a point as 1.
void convex_hull(std::vector<P2> *p, std::vector<P2> *h, double eps) {
    std::sort(p->begin(), p->end(), [](const P2 &a, const P2 &b) {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.vertex < b.vertex;
    });
    const size_t n = p->size();
    if (n >= 3) {
        const double area_eps = eps * eps;
        h->clear();
        for (size_t i = 0; i < n; ++i) {
            while (h->size() >= 2 && cross((*h)[h->size() - 2], h->back(), (*p)[i]) <= area_eps) h->pop_back();
            h->push_back((*p)[i]);
        }
        for (size_t i = n - 1, lower = h->size() + 1; i-- > 0;) {
            while (h->size() >= lower && cross((*h)[h->size() - 2], h->back(), (*p)[i]) <= area_eps) h->pop_back();
            h->push_back((*p)[i]);
        }
        h->pop_back();
        p->assign(h->begin(), h->end());
    }
    drop_repeats(p, eps);
}

// Signed distance of q from the directed line a→b; positive on the left
// (inside a counter-clockwise polygon).
double side(const P2 &a, const P2 &b, const P2 &q) { return cross(a, b, q) / std::sqrt(dist2(a, b)); }

// Sutherland–Hodgman: *subject (a polygon, a segment or a point) clipped to
// the convex counter-clockwise polygon `clip`; points within eps outside count
// as inside, so features that touch along an edge keep that edge.
void clip_to(const std::vector<P2> &clip, std::vector<P2> *subject, std::vector<P2> *tmp, double eps) {
    for (size_t i = 0; i < clip.size() && !subject->empty(); ++i) {
        const P2 &a = clip[i], &b = clip[(i + 1) % clip.size()];
        tmp->clear();
        const size_t n = subject->size();
        for (size_t j = 0; j < n; ++j) {
            const P2 &cur = (*subject)[j], &prev = (*subject)[(j + n - 1) % n];
            const double dc = side(a, b, cur), dp = side(a, b, prev);
            const bool in_cur = dc >= -eps, in_prev = dp >= -eps;
            if (in_cur != in_prev && n > 1) tmp->push_back(lerp(prev, cur, dp / (dp - dc)));
            if (in_cur) tmp->push_back(cur);
        }
        subject->swap(*tmp);
        drop_repeats(subject, eps);
    }
}

// Where segment a0→a1 is nearest to q, as a parameter in [0, 1].
double nearest_on(const P2 &a0, const P2 &a1, const P2 &q) {
    const double len2 = dist2(a0, a1);
    return len2 > 0 ? std::clamp(dot(a0, a1, q) / len2, 0.0, 1.0) : 0.0;
}

// A point and a segment, or two segments, whose projections do not cover each
// other: the patch is where they cross, or, for collinear segments, the
// stretch they share.
void cross_points(const std::vector<P2> &a, const std::vector<P2> &b, std::vector<P2> *patch, double eps) {
    patch->clear();
    const P2 &a0 = a[0], &a1 = a.back(), &b0 = b[0], &b1 = b.back();
    if (a.size() == 2 && b.size() == 2) {
        // Parallel to a millionth of a radian and on one line: they share a stretch.
        const double c = (a1.x - a0.x) * (b1.y - b0.y) - (a1.y - a0.y) * (b1.x - b0.x);
        if (std::abs(c) <= 1e-6 * std::sqrt(dist2(a0, a1) * dist2(b0, b1)) && std::abs(side(a0, a1, b0)) <= eps) {
            const double t0 = nearest_on(a0, a1, b0), t1 = nearest_on(a0, a1, b1);
            patch->push_back(lerp(a0, a1, std::min(t0, t1)));
            patch->push_back(lerp(a0, a1, std::max(t0, t1)));
            drop_repeats(patch, eps);
            return;
        }
        const double sa0 = side(b0, b1, a0), sa1 = side(b0, b1, a1);
        const double sb0 = side(a0, a1, b0), sb1 = side(a0, a1, b1);
        if (sa0 * sa1 <= 0 && sb0 * sb1 <= 0 && sa0 != sa1) patch->push_back(lerp(a0, a1, sa0 / (sa0 - sa1)));
        return;
    }
    // A point (or a point and a segment): it is the patch if it lies on the other.
    const std::vector<P2> &point = a.size() == 1 ? a : b, &other = a.size() == 1 ? b : a;
    const P2 on = lerp(other[0], other.back(), nearest_on(other[0], other.back(), point[0]));
    if (dist2(on, point[0]) <= eps * eps) patch->push_back(point[0]);
}

// The point of a convex polygon (or segment, or point) nearest to q: its
// boundary point when q is outside, q itself when inside.
P2 nearest_in(const std::vector<P2> &h, const P2 &q) {
    if (h.size() == 1) return h[0];
    bool inside = h.size() >= 3;
    P2 best = h[0];
    double best_d = std::numeric_limits<double>::infinity();
    const size_t edges = h.size() == 2 ? 1 : h.size();
    for (size_t i = 0; i < edges; ++i) {
        const P2 &a = h[i], &b = h[(i + 1) % h.size()];
        if (h.size() >= 3 && cross(a, b, q) < 0) inside = false;
        const P2 on = lerp(a, b, nearest_on(a, b, q));
        if (const double d = dist2(on, q); d < best_d) best_d = d, best = on;
    }
    return inside ? q : best;
}

// q as a blend of the feature's vertices: on a point, a segment's two ends, or
// the triangle of a fan over the polygon that holds it (the one it is most
// inside, so a point on a shared diagonal gets one answer); weights clamped
// to ≥ 0, so a point a rounding error outside lands on the boundary.
FeaturePoint locate(const std::vector<P2> &h, const P2 &q) {
    FeaturePoint f;
    if (h.size() == 1) {
        f.count = 1, f.vertex[0] = h[0].vertex, f.weight[0] = 1;
        return f;
    }
    if (h.size() == 2) {
        const double t = nearest_on(h[0], h[1], q);
        f.count = 2, f.vertex = {h[0].vertex, h[1].vertex, 0}, f.weight = {1 - t, t, 0};
    } else {
        double best = -std::numeric_limits<double>::infinity();
        for (size_t i = 1; i + 1 < h.size(); ++i) {
            const double area = cross(h[0], h[i], h[i + 1]);
            if (!(area > 0)) continue;
            const double u = cross(q, h[i], h[i + 1]) / area, v = cross(h[0], q, h[i + 1]) / area, w = 1 - u - v;
            const double inside = std::min({u, v, w});
            if (inside > best) {
                best = inside;
                f.count = 3, f.vertex = {h[0].vertex, h[i].vertex, h[i + 1].vertex};
                f.weight = {std::max(u, 0.0), std::max(v, 0.0), std::max(w, 0.0)};
            }
        }
        const double sum = f.weight[0] + f.weight[1] + f.weight[2];
        for (double &w : f.weight) w /= sum;
    }
    // Vertices that carry nothing are left out.
    uint32_t kept = 0;
    for (uint32_t k = 0; k < f.count; ++k)
        if (f.weight[k] > 0) f.vertex[kept] = f.vertex[k], f.weight[kept++] = f.weight[k];
    f.count = kept;
    return f;
}

Vec3 blend(const Hull &h, const FeaturePoint &f) {
    Vec3 p = Vec3::Zero();
    for (uint32_t k = 0; k < f.count; ++k) p += f.weight[k] * h.vertices[f.vertex[k]];
    return p;
}

ContactPoint contact_at(const Hull &a, const Hull &b, const Vec3 &n, const std::vector<P2> &fa,
                        const std::vector<P2> &fb, const P2 &at_a, const P2 &at_b) {
    ContactPoint c;
    c.a = locate(fa, at_a);
    c.b = locate(fb, at_b);
    c.on_a = blend(a, c.a);
    c.on_b = blend(b, c.b);
    c.separation = n.dot(c.on_a - c.on_b) - a.radius - b.radius;
    return c;
}

}  // namespace

void ManifoldBuilder::reserve(size_t max_vertices) {
    for (std::vector<P2> *v : {&feature_a_, &feature_b_, &patch_, &scratch_}) v->reserve(2 * max_vertices + 8);
}

void ManifoldBuilder::build(const Hull &a, const Hull &b, const Vec3 &n, double band_a, double band_b,
                            Manifold *out) {
    out->normal = n;
    out->count = 0;
    Vec3 t1, t2;
    plane_basis(n, &t1, &t2);
    touching_feature(a, -n, band_a, t1, t2, &feature_a_);
    touching_feature(b, n, band_b, t1, t2, &feature_b_);
    // Lengths below a billionth of the shapes' size are rounding noise.
    const double eps = 1e-9 * std::max({a.bounds().size(), b.bounds().size(), 1e-30});
    convex_hull(&feature_a_, &scratch_, eps);
    convex_hull(&feature_b_, &scratch_, eps);

    if (feature_b_.size() >= 3) {
        patch_.assign(feature_a_.begin(), feature_a_.end());
        clip_to(feature_b_, &patch_, &scratch_, eps);
    } else if (feature_a_.size() >= 3) {
        patch_.assign(feature_b_.begin(), feature_b_.end());
        clip_to(feature_a_, &patch_, &scratch_, eps);
    } else {
        cross_points(feature_a_, feature_b_, &patch_, eps);
    }

    if (patch_.empty()) {
        // The projections miss each other: take the nearest pair of points.
        P2 on_a = feature_a_[0], on_b = nearest_in(feature_b_, on_a);
        double best = dist2(on_a, on_b);
        for (const P2 &q : feature_b_) {
            const P2 p = nearest_in(feature_a_, q);
            if (const double d = dist2(p, q); d < best) best = d, on_a = p, on_b = q;
        }
        for (const P2 &p : feature_a_) {
            const P2 q = nearest_in(feature_b_, p);
            if (const double d = dist2(p, q); d < best) best = d, on_a = p, on_b = q;
        }
        out->point[0] = contact_at(a, b, n, feature_a_, feature_b_, on_a, on_b);
        out->count = 1;
        return;
    }

    if (patch_.size() <= 4) {
        for (const P2 &s : patch_) out->point[out->count++] = contact_at(a, b, n, feature_a_, feature_b_, s, s);
        return;
    }
    // More than four corners: keep the deepest, the one farthest from it, and
    // the two that span the largest area on either side of that line.
    size_t deepest = 0;
    double deepest_sep = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < patch_.size(); ++i) {
        const ContactPoint c = contact_at(a, b, n, feature_a_, feature_b_, patch_[i], patch_[i]);
        if (c.separation < deepest_sep) deepest_sep = c.separation, deepest = i;
    }
    size_t far = deepest, left = deepest, right = deepest;
    double far_d = 0, left_area = 0, right_area = 0;
    for (size_t i = 0; i < patch_.size(); ++i)
        if (const double d = dist2(patch_[i], patch_[deepest]); d > far_d) far_d = d, far = i;
    for (size_t i = 0; i < patch_.size(); ++i) {
        const double area = cross(patch_[deepest], patch_[far], patch_[i]);
        if (area > left_area) left_area = area, left = i;
        if (area < right_area) right_area = area, right = i;
    }
    const size_t chosen[4] = {deepest, far, left, right};
    for (size_t k = 0; k < 4; ++k)
        if (std::find(chosen, chosen + k, chosen[k]) == chosen + k)
            out->point[out->count++] = contact_at(a, b, n, feature_a_, feature_b_, patch_[chosen[k]], patch_[chosen[k]]);
}

}  // namespace tether::shapes
