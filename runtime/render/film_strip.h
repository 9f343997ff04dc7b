#pragma once
// A film strip: frames of a world captured as it runs, laid out in order on
// one contact sheet, each captioned with its step and time. All frames share
// one camera, fitted to every frame, so motion reads from tile to tile.
#include "core/world.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/scene_capture.h"
#include "render/snapshot.h"

#include <optional>
#include <string>
#include <vector>

namespace tether::render {

// Columns and rows for n tiles: as square as n allows.
struct Grid {
    int columns, rows;
};
Grid grid_for(size_t frames);

// Whether a film of a run of `steps` steps takes a frame after `done` of
// them: at 0, every, 2·every, … and at the last step, whatever `every`.
bool film_frame_due(long long done, long long steps, long long every);

class FilmStrip {
public:
    void add(World &world) { frames_.push_back(capture_scene(world)); }
    size_t frames() const { return frames_.size(); }

    // false with *error when there are no frames, they would not fit the
    // sheet legibly, or there is no OpenGL.
    bool render(const Size &sheet, const std::optional<Camera> &camera, Image *out, std::string *error) const;
    bool write(const Size &sheet, const std::optional<Camera> &camera, const std::string &path,
               std::string *error) const;

private:
    std::vector<SceneCapture> frames_;
};

}  // namespace tether::render
