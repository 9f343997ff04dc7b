#include "geometry/distance.h"

#include <cmath>
#include <limits>

namespace tether::shapes {

namespace {

// A point of the Minkowski difference a − b, with the vertices it came from.
struct Vertex {
    Vec3 w, a, b;
};

// The simplex's point closest to the origin as weights over its points; the
// points that carry weight are kept, in order, the rest dropped. Voronoi
// regions as in Ericson's Real-Time Collision Detection, 5.1.
struct Simplex {
    Vertex v[4];
    double weight[4];
    int n = 0;

    void keep(std::initializer_list<std::pair<int, double>> kept) {
        Vertex old[4] = {v[0], v[1], v[2], v[3]};
        n = 0;
        for (auto [i, w] : kept) v[n] = old[i], weight[n++] = w;
    }

    void segment(int i, int j) {
        const Vec3 &a = v[i].w, ab = v[j].w - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? -a.dot(ab) / len2 : 0;
        if (t <= 0) keep({{i, 1.0}});
        else if (t >= 1) keep({{j, 1.0}});
        else keep({{i, 1 - t}, {j, t}});
    }

    void triangle(int ia, int ib, int ic) {
        const Vec3 &a = v[ia].w, &b = v[ib].w, &c = v[ic].w;
        const Vec3 ab = b - a, ac = c - a, ap = -a;
        const double d1 = ab.dot(ap), d2 = ac.dot(ap);
        if (d1 <= 0 && d2 <= 0) return keep({{ia, 1.0}});
        const Vec3 bp = -b;
        const double d3 = ab.dot(bp), d4 = ac.dot(bp);
        if (d3 >= 0 && d4 <= d3) return keep({{ib, 1.0}});
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0) {
            const double t = d1 / (d1 - d3);
            return keep({{ia, 1 - t}, {ib, t}});
        }
        const Vec3 cp = -c;
        const double d5 = ab.dot(cp), d6 = ac.dot(cp);
        if (d6 >= 0 && d5 <= d6) return keep({{ic, 1.0}});
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0) {
            const double t = d2 / (d2 - d6);
            return keep({{ia, 1 - t}, {ic, t}});
        }
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
            const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
            return keep({{ib, 1 - t}, {ic, t}});
        }
        const double denom = va + vb + vc;
        if (!(denom > 0)) return segment(ia, ib);  // a sliver: the rounding decides
        keep({{ia, va / denom}, {ib, vb / denom}, {ic, vc / denom}});
    }

    // Returns true when the origin is inside the tetrahedron. A flat one has
    // no inside: its nearest face is kept.
    bool tetrahedron(double scale) {
        const Vec3 &a = v[0].w, &b = v[1].w, &c = v[2].w, &d = v[3].w;
        const bool flat = std::abs((b - a).dot((c - a).cross(d - a))) <= 1e-12 * scale * scale * scale;
        // Faces seen from the origin: it lies beyond a face's plane, on the far
        // side from the fourth point.
        const int faces[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
        const Vec3 *p[4] = {&a, &b, &c, &d};
        double best = std::numeric_limits<double>::infinity();
        Simplex best_simplex = *this;
        bool outside_any = false;
        for (const auto &f : faces) {
            const Vec3 normal = (*p[f[1]] - *p[f[0]]).cross(*p[f[2]] - *p[f[0]]);
            const double origin_side = -normal.dot(*p[f[0]]), other_side = normal.dot(*p[f[3]] - *p[f[0]]);
            if (!flat && origin_side * other_side >= 0) continue;
            outside_any = true;
            Simplex s = *this;
            s.triangle(f[0], f[1], f[2]);
            const double d2 = s.point().squaredNorm();
            if (d2 < best) best = d2, best_simplex = s;
        }
        if (!outside_any) return true;
        *this = best_simplex;
        return false;
    }

    Vec3 point() const {
        Vec3 p = Vec3::Zero();
        for (int k = 0; k < n; ++k) p += weight[k] * v[k].w;
        return p;
    }
};

Vertex support(const Hull &a, const Hull &b, const Vec3 &shift, const Vec3 &d) {
    const Vec3 pa = a.vertices[a.support_vertex(d)] + shift, &pb = b.vertices[b.support_vertex(-d)];
    return {pa - pb, pa, pb};
}

// GJK converges in a handful of iterations on these hulls; the cap only
// bounds a degenerate case that cycles on rounding.
constexpr int kMaxIterations = 64;

}  // namespace

Distance core_distance(const Hull &a, const Hull &b, const Vec3 &shift) {
    Distance out;
    // Distances below this fraction of the shapes' size are rounding noise:
    // such cores touch, and their normal is not defined by the distance.
    const double scale = std::max(a.bounds().size(), b.bounds().size());
    const double tiny = 1e-12 * scale;
    Simplex s;
    Vec3 d = a.center + shift - b.center;
    if (!(d.squaredNorm() > 0)) d = Vec3::UnitX();
    s.v[0] = support(a, b, shift, d);
    s.weight[0] = 1;
    s.n = 1;
    Vec3 v = s.v[0].w;
    for (int iter = 0; iter < kMaxIterations; ++iter) {
        const double v2 = v.squaredNorm();
        if (v2 <= tiny * tiny) {
            out.overlap = true;
            return out;
        }
        const Vertex w = support(a, b, shift, -v);
        // No support point lies nearer the origin than v by more than rounding: v is closest.
        if (v2 - v.dot(w.w) <= 1e-12 * v2) break;
        bool repeated = false;
        for (int k = 0; k < s.n; ++k) repeated |= s.v[k].w == w.w;
        if (repeated) break;
        const Simplex before = s;
        s.v[s.n++] = w;
        switch (s.n) {
        case 2: s.segment(0, 1); break;
        case 3: s.triangle(0, 1, 2); break;
        default:
            if (s.tetrahedron(scale)) {
                out.overlap = true;
                return out;
            }
        }
        const Vec3 next = s.point();
        if (next.squaredNorm() >= v2) {  // no progress: rounding has the last word
            s = before;
            break;
        }
        v = next;
    }
    out.on_a = out.on_b = Vec3::Zero();
    for (int k = 0; k < s.n; ++k) out.on_a += s.weight[k] * s.v[k].a, out.on_b += s.weight[k] * s.v[k].b;
    out.distance = v.norm();
    out.overlap = out.distance <= tiny;
    return out;
}

}  // namespace tether::shapes
