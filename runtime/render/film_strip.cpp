#include "render/film_strip.h"

#include "render/frame_renderer.h"
#include "render/png.h"
#include "render/scene_mesh.h"
#include "render/scene_pass.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>

namespace tether::render {

namespace {

// Below this a tile's caption covers its picture.
constexpr int kMinTileWidth = 64, kMinTileHeight = 48;
constexpr ImU32 kCaption = IM_COL32(230, 230, 235, 255);
constexpr ImU32 kCaptionShadow = IM_COL32(0, 0, 0, 200);
constexpr ImU32 kTileEdge = IM_COL32(70, 74, 86, 255);

}  // namespace

Grid grid_for(size_t frames) {
    const int columns = std::max(1, int(std::ceil(std::sqrt(double(frames)))));
    return {columns, int((frames + columns - 1) / columns)};
}

bool film_frame_due(long long done, long long steps, long long every) { return done % every == 0 || done == steps; }

bool FilmStrip::render(const Size &sheet, const std::optional<Camera> &camera, Image *out, std::string *error) const {
    if (frames_.empty()) return *error = "the film strip has no frames", false;
    if (camera && !check_camera(*camera, error)) return *error = "camera: " + *error, false;
    const Grid grid = grid_for(frames_.size());
    const int tw = sheet.width / grid.columns, th = sheet.height / grid.rows;
    if (tw < kMinTileWidth || th < kMinTileHeight) {
        char text[200];
        std::snprintf(text, sizeof text,
                      "%zu frames on a %dx%d sheet would be %dx%d pixels each (at least %dx%d needed): "
                      "take fewer frames or a larger size",
                      frames_.size(), sheet.width, sheet.height, tw, th, kMinTileWidth, kMinTileHeight);
        return *error = text, false;
    }
    FrameRenderer *renderer = FrameRenderer::get(error);
    if (!renderer) return false;
    Points all;
    for (const SceneCapture &f : frames_) {
        const Points subject = f.subject();
        all.insert(all.end(), subject.begin(), subject.end());
    }
    const Camera shared = camera ? *camera : fit_camera(all, double(tw) / th, frames_.front().up);
    // Leftover pixels (sheet not a multiple of the grid) are split around the tiles.
    const float left = float(sheet.width - tw * grid.columns) / 2, top = float(sheet.height - th * grid.rows) / 2;
    std::vector<SceneMesh> tiles;
    for (size_t i = 0; i < frames_.size(); ++i) {
        const float x = left + float(int(i) % grid.columns * tw), y = top + float(int(i) / grid.columns * th);
        tiles.push_back(build_scene_mesh(frames_[i], shared, {x, y, x + float(tw), y + float(th)}));
    }
    return renderer->render(
        sheet.width, sheet.height,
        [&] {
            ImDrawList &list = *ImGui::GetBackgroundDrawList();
            for (size_t i = 0; i < frames_.size(); ++i) {
                const Rect &tile = tiles[i].viewport;
                const float x = tile.x0, y = tile.y0;
                add_scene_pass(list, tiles[i]);
                list.AddRect(ImVec2(tile.x0, tile.y0), ImVec2(tile.x1, tile.y1), kTileEdge);
                char caption[64];
                std::snprintf(caption, sizeof caption, "step %llu  %.2f s", (unsigned long long)frames_[i].step,
                              frames_[i].time);
                list.AddText(ImVec2(x + 5, y + 4), kCaptionShadow, caption);
                list.AddText(ImVec2(x + 4, y + 3), kCaption, caption);
            }
        },
        out, error);
}

bool FilmStrip::write(const Size &sheet, const std::optional<Camera> &camera, const std::string &path,
                      std::string *error) const {
    Image image;
    return render(sheet, camera, &image, error) && write_png(image, path, error);
}

}  // namespace tether::render
