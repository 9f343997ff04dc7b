#include "render/scene_capture.h"

namespace tether::render {

namespace {

void add_line(void *host, const float a[3], const float b[3], uint32_t rgba) {
    static_cast<SceneCapture *>(host)->lines.push_back({{a[0], a[1], a[2]}, {b[0], b[1], b[2]}, rgba});
}

void add_triangle(void *host, const float a[3], const float b[3], const float c[3], uint32_t rgba) {
    static_cast<SceneCapture *>(host)->triangles.push_back(
        {{a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]}, rgba});
}

}  // namespace

SceneCapture capture_scene(World &world) {
    SceneCapture scene;
    world.draw({&scene, add_line, add_triangle});
    const Particles &p = world.particles();
    scene.particles.resize(p.size());
    scene.immovable.resize(p.size());
    for (uint32_t i = 0; i < p.size(); ++i) {
        scene.particles[i] = {p.x[i], p.y[i], p.z[i]};
        scene.immovable[i] = p.inv_mass[i] == 0;
    }
    scene.step = world.steps();
    scene.time = double(world.steps()) * world.settings().dt;
    const float *g = world.settings().gravity;
    if (g[0] != 0 || g[1] != 0 || g[2] != 0) scene.up = {-g[0], -g[1], -g[2]};
    return scene;
}

Points SceneCapture::subject() const {
    if (!particles.empty()) return particles;
    Points drawn;
    for (const Line &l : lines) drawn.push_back(l.a), drawn.push_back(l.b);
    for (const Triangle &t : triangles) drawn.push_back(t.a), drawn.push_back(t.b), drawn.push_back(t.c);
    return drawn;
}

}  // namespace tether::render
