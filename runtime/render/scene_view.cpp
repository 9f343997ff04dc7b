#include "render/scene_view.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace tether::render {

namespace {

constexpr ImU32 kParticle = IM_COL32(190, 196, 210, 255);
constexpr ImU32 kImmovable = IM_COL32(235, 70, 70, 255);
constexpr ImU32 kDotOutline = IM_COL32(15, 15, 20, 255);
constexpr float kDotRadius = 3.5f;

// Far to near; equal depths keep their order, so a picture is a function of
// the scene alone.
struct Layer {
    std::vector<std::pair<float, uint32_t>> order;  // (depth, index)
    void add(float depth, uint32_t index) { order.push_back({depth, index}); }
    void sort() {
        std::sort(order.begin(), order.end(),
                  [](const auto &a, const auto &b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
    }
};

ImVec2 at(const Seen &s) { return ImVec2(s.x, s.y); }

ImU32 shaded(uint32_t rgba, double light) {
    auto channel = [&](int shift) { return ImU32(std::lround(double(rgba >> shift & 255) * light)) << shift; };
    return channel(0) | channel(8) | channel(16) | (rgba & 0xff000000u);
}

bool finite(const Vec3 &c) { return std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]); }

// Whether a point in camera coordinates can be drawn: finite (a diverged
// scene has NaN) and in front of the near plane.
bool visible(const Vec3 &c, double near) { return finite(c) && c[2] >= near; }

// The part of a line in front of the near plane, in camera coordinates;
// false when none of it is, or it is not finite.
bool clip_to_front(Vec3 &a, Vec3 &b, double near) {
    if (!finite(a) || !finite(b) || (a[2] < near && b[2] < near)) return false;
    if (a[2] < near || b[2] < near) {
        Vec3 &behind = a[2] < near ? a : b;
        const Vec3 &front = a[2] < near ? b : a;
        const double t = (near - front[2]) / (behind[2] - front[2]);
        for (int k = 0; k < 3; ++k) behind[k] = front[k] + t * (behind[k] - front[k]);
    }
    return true;
}

struct Dot {
    Seen where;
    ImU32 colour;
};

void draw_surfaces(ImDrawList &list, const SceneCapture &scene, const Projection &view) {
    std::vector<std::array<Seen, 3>> seen(scene.triangles.size());
    Layer layer;
    for (uint32_t i = 0; i < scene.triangles.size(); ++i) {
        const SceneCapture::Triangle &t = scene.triangles[i];
        const Vec3 c[3] = {view.to_camera(t.a.data()), view.to_camera(t.b.data()), view.to_camera(t.c.data())};
        if (!visible(c[0], view.near()) || !visible(c[1], view.near()) || !visible(c[2], view.near())) continue;
        for (int k = 0; k < 3; ++k) seen[i][k] = view.to_pixels(c[k]);
        layer.add(float((c[0][2] + c[1][2] + c[2][2]) / 3), i);
    }
    layer.sort();
    for (const auto &[depth, i] : layer.order) {
        const SceneCapture::Triangle &t = scene.triangles[i];
        const Vec3 e1 = {t.b[0] - t.a[0], t.b[1] - t.a[1], t.b[2] - t.a[2]};
        const Vec3 e2 = {t.c[0] - t.a[0], t.c[1] - t.a[1], t.c[2] - t.a[2]};
        const Vec3 n = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
        const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const float middle[3] = {(t.a[0] + t.b[0] + t.c[0]) / 3, (t.a[1] + t.b[1] + t.c[1]) / 3,
                                 (t.a[2] + t.b[2] + t.c[2]) / 3};
        const Vec3 r = view.ray(middle);
        const double facing = nl > 0 ? std::fabs(n[0] * r[0] + n[1] * r[1] + n[2] * r[2]) / nl : 0;
        list.AddTriangleFilled(at(seen[i][0]), at(seen[i][1]), at(seen[i][2]), shaded(t.rgba, 0.35 + 0.65 * facing));
    }
}

void draw_particles(ImDrawList &list, const SceneCapture &scene, const Projection &view, std::vector<Dot> &dots) {
    for (size_t i = 0; i < scene.particles.size(); ++i) {
        const Vec3 c = view.to_camera(scene.particles[i].data());
        if (!visible(c, view.near())) continue;
        const Seen s = view.to_pixels(c);
        if (scene.immovable[i]) dots.push_back({s, kImmovable});
        else list.AddRectFilled(ImVec2(s.x - 1, s.y - 1), ImVec2(s.x + 1, s.y + 1), kParticle);
    }
}

void draw_lines(ImDrawList &list, const SceneCapture &scene, const Projection &view, std::vector<Dot> &dots) {
    std::vector<std::array<Seen, 2>> seen(scene.lines.size());
    Layer layer;
    for (uint32_t i = 0; i < scene.lines.size(); ++i) {
        const SceneCapture::Line &l = scene.lines[i];
        Vec3 a = view.to_camera(l.a.data()), b = view.to_camera(l.b.data());
        if (l.a == l.b) {
            if (visible(a, view.near())) dots.push_back({view.to_pixels(a), l.rgba});
            continue;
        }
        if (!clip_to_front(a, b, view.near())) continue;
        seen[i] = {view.to_pixels(a), view.to_pixels(b)};
        layer.add(float((a[2] + b[2]) / 2), i);
    }
    layer.sort();
    // Without antialiasing a stick keeps its strain colour instead of fading
    // into the background at its edges, and the PNG is half the size.
    const ImDrawListFlags flags = list.Flags;
    list.Flags &= ~ImDrawListFlags_AntiAliasedLines;
    for (const auto &[depth, i] : layer.order) list.AddLine(at(seen[i][0]), at(seen[i][1]), scene.lines[i].rgba);
    list.Flags = flags;
}

void draw_dots(ImDrawList &list, std::vector<Dot> &dots) {
    std::stable_sort(dots.begin(), dots.end(), [](const Dot &a, const Dot &b) { return a.where.depth > b.where.depth; });
    for (const Dot &d : dots) {
        list.AddCircleFilled(at(d.where), kDotRadius, d.colour, 12);
        list.AddCircle(at(d.where), kDotRadius, kDotOutline, 12);
    }
}

}  // namespace

void draw_scene(ImDrawList &list, const SceneCapture &scene, const Camera &camera, const Rect &viewport) {
    const Projection view(camera, viewport);
    list.PushClipRect(ImVec2(viewport.x0, viewport.y0), ImVec2(viewport.x1, viewport.y1), true);
    std::vector<Dot> dots;
    draw_surfaces(list, scene, view);
    draw_particles(list, scene, view, dots);
    draw_lines(list, scene, view, dots);
    draw_dots(list, dots);
    list.PopClipRect();
}

}  // namespace tether::render
