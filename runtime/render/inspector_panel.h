#pragma once
// The inspector: an ImGui panel beside the scene view with what `tether run`
// reports — scene, step, simulated time, particles, constraints and
// colliders by kind, plugins, ms per step, stretch, energy, contacts.
#include "core/world.h"
#include "render/image.h"
#include "render/scene_capture.h"

#include <optional>
#include <string>
#include <vector>

namespace tether::render {

// What the world itself does not know.
struct SceneInfo {
    std::string name;                   // the scene, e.g. its file
    std::vector<std::string> plugins;   // plugins loaded
    // Wall time per step when it was measured. It changes from run to run,
    // so a picture shows it only when asked, and is otherwise a function of
    // the scene alone.
    std::optional<double> ms_per_step;
};

// Draws the panel as an ImGui window filling `area`, for the world whose
// statistics and capture these are.
void draw_inspector(const SceneInfo &info, const Stats &stats, const SceneCapture &scene, const Rect &area);

}  // namespace tether::render
