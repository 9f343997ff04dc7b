#pragma once
// A captured scene drawn into an ImGui draw list as a camera sees it, inside
// a viewport rectangle. ImGui draws in 2D without a depth buffer, so depth is
// the painter's: each layer is sorted far to near, and the layers go
// surfaces (shaded by how squarely they face the eye), particles, lines,
// then dots and immovable particles on top, where they stay visible.
#include "render/camera.h"
#include "render/image.h"
#include "render/scene_capture.h"

struct ImDrawList;

namespace tether::render {

void draw_scene(ImDrawList &list, const SceneCapture &scene, const Camera &camera, const Rect &viewport);

}  // namespace tether::render
