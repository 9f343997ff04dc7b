#pragma once
// A snapshot: the world as it is now — the scene view, and beside it the
// inspector — as an image or a PNG file. The same scene gives the same bytes.
#include "core/world.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/inspector_panel.h"

#include <optional>
#include <string>

namespace tether::render {

struct Size {
    int width = 960, height = 540;
};

// Reads "WxH" (e.g. "960x540"), each side 16 … 8192 pixels.
bool parse_size(const std::string &text, Size *out, std::string *why);

struct SnapshotOptions {
    Size size;
    std::optional<Camera> camera;  // default: fitted to the scene's particles
    bool panel = true;             // the inspector, at the left
};

struct Snapshot {
    Image image;
    Rect view;   // where the scene is drawn
    Rect panel;  // where the inspector is (empty without one)
};

// false with *error when there is no OpenGL or the camera cannot see.
bool take_snapshot(World &world, const SceneInfo &info, const SnapshotOptions &options, Snapshot *out,
                   std::string *error);
bool write_snapshot(World &world, const SceneInfo &info, const SnapshotOptions &options, const std::string &path,
                    std::string *error);

}  // namespace tether::render
