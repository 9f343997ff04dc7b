#include "render/scene_mesh.h"

#include <algorithm>
#include <cmath>

namespace tether::render {

namespace {

constexpr uint32_t kParticle = 0xffd2c4beu;   // (190, 196, 210)
constexpr uint32_t kImmovable = 0xff4646ebu;  // (235, 70, 70)
constexpr float kParticleSize = 2, kMarkerSize = 7;
constexpr double kCrowded = 8 * 8;  // pixels of view per movable particle below which none is drawn

bool finite(const std::array<float, 3> &p) {
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

MeshVertex vertex(const std::array<float, 3> &p, uint32_t rgba, float size = 1) {
    return {p[0], p[1], p[2], rgba, size};
}

uint32_t shaded(uint32_t rgba, double light) {
    auto channel = [&](int shift) { return uint32_t(std::lround(double(rgba >> shift & 255) * light)) << shift; };
    return channel(0) | channel(8) | channel(16) | (rgba & 0xff000000u);
}

// Lit from the eye, at each corner (so the two halves of a flat quad meet
// without a seam): facing it squarely is full colour, edge-on is 35%.
uint32_t surface_colour(const SceneCapture::Triangle &t, const std::array<float, 3> &corner, const CameraFrame &view) {
    const Vec3 e1 = {t.b[0] - t.a[0], t.b[1] - t.a[1], t.b[2] - t.a[2]};
    const Vec3 e2 = {t.c[0] - t.a[0], t.c[1] - t.a[1], t.c[2] - t.a[2]};
    const Vec3 n = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const Vec3 r = view.ray(corner.data());
    const double facing = nl > 0 ? std::fabs(n[0] * r[0] + n[1] * r[1] + n[2] * r[2]) / nl : 0;
    return shaded(t.rgba, 0.35 + 0.65 * facing);
}

// Perspective with the camera's vertical field of view, depth from near to
// far mapped onto [-1, 1], as OpenGL expects: a point at camera coordinates
// (x, y, d) lands at pixel (cx + s·x/d, cy − s·y/d) of the viewport, centre
// (cx, cy), with s = (height/2)/tan(fov/2).
std::array<float, 16> view_projection(const Camera &c, const Rect &viewport, double near, double far) {
    const CameraFrame axes(c);
    const double f = 1 / std::tan(c.fov_degrees * 3.14159265358979323846 / 360);
    const double aspect = viewport.width() / viewport.height();
    const double a = (far + near) / (far - near), b = 2 * far * near / (far - near);
    const Vec3 &r = axes.right(), &u = axes.up(), &w = axes.forward(), &e = c.eye;
    const auto dot = [](const Vec3 &p, const Vec3 &q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; };
    // Rows: x = f/aspect·(r·(p − e)), y = f·(u·(p − e)), z = a·d − b, w = d with d = w·(p − e).
    const double rows[4][4] = {{f / aspect * r[0], f / aspect * r[1], f / aspect * r[2], -f / aspect * dot(r, e)},
                               {f * u[0], f * u[1], f * u[2], -f * dot(u, e)},
                               {a * w[0], a * w[1], a * w[2], -a * dot(w, e) - b},
                               {w[0], w[1], w[2], -dot(w, e)}};
    std::array<float, 16> m;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) m[col * 4 + row] = float(rows[row][col]);
    return m;
}

}  // namespace

SceneMesh build_scene_mesh(const SceneCapture &scene, const Camera &camera, const Rect &viewport) {
    SceneMesh mesh;
    mesh.viewport = viewport;
    const CameraFrame view(camera);
    double farthest = 0;
    auto seen = [&](const std::array<float, 3> &p) {
        if (!finite(p)) return false;
        farthest = std::max(farthest, view.to_camera(p.data())[2]);
        return true;
    };
    mesh.surfaces.reserve(3 * scene.triangles.size());
    mesh.lines.reserve(2 * scene.lines.size());
    mesh.particles.reserve(scene.particles.size());
    for (const SceneCapture::Triangle &t : scene.triangles) {
        if (!seen(t.a) || !seen(t.b) || !seen(t.c)) continue;
        for (const auto &p : {t.a, t.b, t.c}) mesh.surfaces.push_back(vertex(p, surface_colour(t, p, view)));
    }
    for (const SceneCapture::Line &l : scene.lines) {
        if (!seen(l.a) || !seen(l.b)) continue;
        if (l.a == l.b) {
            mesh.markers.push_back(vertex(l.a, l.rgba, kMarkerSize));
            continue;
        }
        mesh.lines.push_back(vertex(l.a, l.rgba));
        mesh.lines.push_back(vertex(l.b, l.rgba));
    }
    // An immovable particle at a surface's corner is a world piece's vertex
    // (a mesh, a floor): the surface shows it, and a red dot on every vertex
    // of a terrain would hide it. The others (pins) are marked.
    std::vector<std::array<float, 3>> corners;
    for (const SceneCapture::Triangle &t : scene.triangles) corners.insert(corners.end(), {t.a, t.b, t.c});
    std::sort(corners.begin(), corners.end());
    for (size_t i = 0; i < scene.particles.size(); ++i) {
        if (!seen(scene.particles[i])) continue;
        if (scene.immovable[i] && std::binary_search(corners.begin(), corners.end(), scene.particles[i])) continue;
        if (scene.immovable[i]) mesh.markers.push_back(vertex(scene.particles[i], kImmovable, kMarkerSize));
        else mesh.particles.push_back(vertex(scene.particles[i], kParticle, kParticleSize));
    }
    // Crowded, the grey squares would cover the sticks between them and their
    // strain colours (a 128×128 cloth in the default view: 4.7 px apart), so
    // the sticks alone show the particles.
    if (double(mesh.particles.size()) * kCrowded > viewport.width() * viewport.height()) mesh.particles.clear();
    // The far plane just behind the farthest point, so depth keeps its
    // precision for what is there.
    mesh.view_projection = view_projection(camera, viewport, view.near(), std::max(2 * view.near(), farthest * 1.01));
    return mesh;
}

}  // namespace tether::render
