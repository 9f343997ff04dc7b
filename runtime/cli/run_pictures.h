#pragma once
// What `tether run` draws: --snapshot FILE.png (the last frame), --film
// FILE.png --every K (a contact sheet of frames), --size WxH, --timing. The
// run loop asks how far to step before the next frame and reports each stop.
#include "cli/options.h"
#include "core/world.h"
#include "render/camera.h"
#include "render/film_strip.h"
#include "render/inspector_panel.h"
#include "render/snapshot.h"

#include <optional>
#include <string>
#include <vector>

namespace tether::cli {

struct PictureOptions {
    std::string snapshot, film;
    long long every = 0;  // 0: an eighth of the run, so the sheet has 9 frames
    std::optional<render::Size> size;
    bool timing = false;  // show ms/step in the snapshot (then it differs run to run)
};

std::vector<Option> picture_options(PictureOptions *o);

class RunPictures {
public:
    // false with *error when the options do not go together.
    bool start(const PictureOptions &o, long long steps, std::string *error);

    // Steps to take from `done` before the next film frame is due.
    long long steps_to_next_stop(long long done) const;
    // Called at step 0 and after each stop: keeps a film frame when one is due.
    void stopped(World &world, long long done);

    // Writes the pictures asked for; false with *error when one cannot be.
    bool finish(World &world, const render::SceneInfo &info, const std::optional<render::Camera> &camera,
                std::string *error) const;

private:
    PictureOptions options_;
    long long steps_ = 0;
    render::FilmStrip film_;
};

}  // namespace tether::cli
