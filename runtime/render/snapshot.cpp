#include "render/snapshot.h"

#include "render/frame_renderer.h"
#include "render/png.h"
#include "render/scene_mesh.h"
#include "render/scene_pass.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace tether::render {

bool parse_size(const std::string &text, Size *out, std::string *why) {
    const size_t x = text.find('x');
    const auto digits = [](const std::string &s) {
        return !s.empty() && s.size() <= 5 && s.find_first_not_of("0123456789") == std::string::npos;
    };
    if (x == std::string::npos || !digits(text.substr(0, x)) || !digits(text.substr(x + 1))) {
        *why = "expected WIDTHxHEIGHT, e.g. 960x540";
        return false;
    }
    const int w = std::stoi(text.substr(0, x)), h = std::stoi(text.substr(x + 1));
    if (w < 16 || h < 16 || w > 8192 || h > 8192) {
        *why = "each side must be 16 to 8192 pixels";
        return false;
    }
    *out = {w, h};
    return true;
}

bool take_snapshot(World &world, const SceneInfo &info, const SnapshotOptions &options, Snapshot *out,
                   std::string *error) {
    if (options.camera && !check_camera(*options.camera, error)) return *error = "camera: " + *error, false;
    FrameRenderer *renderer = FrameRenderer::get(error);
    if (!renderer) return false;
    const SceneCapture scene = capture_scene(world);
    const Stats stats = world.stats();
    const float w = float(options.size.width), h = float(options.size.height);
    // A fixed width keeps the view's place a function of the picture's size.
    const float panel_width = options.panel ? std::min(290.0f, std::floor(w / 2)) : 0;
    out->panel = options.panel ? Rect{0, 0, panel_width, h} : Rect{};
    out->view = {panel_width, 0, w, h};
    const Camera camera =
        options.camera ? *options.camera : fit_camera(scene.subject(), out->view.width() / h, scene.up);
    const SceneMesh mesh = build_scene_mesh(scene, camera, out->view);
    return renderer->render(
        options.size.width, options.size.height,
        [&] {
            add_scene_pass(*ImGui::GetBackgroundDrawList(), mesh);
            if (options.panel) draw_inspector(info, stats, scene, out->panel);
        },
        &out->image, error);
}

bool write_snapshot(World &world, const SceneInfo &info, const SnapshotOptions &options, const std::string &path,
                    std::string *error) {
    Snapshot shot;
    return take_snapshot(world, info, options, &shot, error) && write_png(shot.image, path, error);
}

}  // namespace tether::render
