#include "cli/run_pictures.h"

#include <algorithm>

namespace tether::cli {

std::vector<Option> picture_options(PictureOptions *o) {
    return {
        {"--snapshot", "FILE.png", "write a picture of the last frame, with the inspector",
         [o](const std::string &v, std::string *) { return o->snapshot = v, true; }},
        {"--film", "FILE.png", "write a contact sheet of frames taken as the scene runs",
         [o](const std::string &v, std::string *) { return o->film = v, true; }},
        {"--every", "K", "a film frame every K steps (default: an eighth of the run)",
         [o](const std::string &v, std::string *why) {
             return parse_whole(v, 1, 1LL << 40, &o->every) || (*why = "expected a whole number >= 1", false);
         }},
        {"--size", "WxH", "picture size in pixels (default 960x540); for --film the whole sheet",
         [o](const std::string &v, std::string *why) { return render::parse_size(v, &o->size.emplace(), why); }},
        {"--timing", nullptr, "show the measured ms/step in the snapshot (it varies, so the bytes do)",
         [o](const std::string &, std::string *) { return o->timing = true; }},
    };
}

bool RunPictures::start(const PictureOptions &o, long long steps, std::string *error) {
    if (o.every && o.film.empty()) return *error = "--every needs --film", false;
    if ((o.size || o.timing) && o.snapshot.empty() && o.film.empty())
        return *error = std::string(o.size ? "--size" : "--timing") + " needs --snapshot or --film", false;
    options_ = o;
    steps_ = steps;
    if (!options_.every) options_.every = std::max(1LL, steps / 8);
    return true;
}

long long RunPictures::steps_to_next_stop(long long done) const {
    if (options_.film.empty()) return steps_ - done;
    return std::min(steps_ - done, options_.every - done % options_.every);
}

void RunPictures::stopped(World &world, long long done) {
    if (!options_.film.empty() && render::film_frame_due(done, steps_, options_.every)) film_.add(world);
}

bool RunPictures::finish(World &world, const render::SceneInfo &info, const std::optional<render::Camera> &camera,
                         std::string *error) const {
    const render::Size size = options_.size.value_or(render::Size{});
    if (!options_.snapshot.empty()) {
        render::SnapshotOptions o{size, camera, true};
        if (!render::write_snapshot(world, info, o, options_.snapshot, error)) return false;
    }
    return options_.film.empty() || film_.write(size, camera, options_.film, error);
}

}  // namespace tether::cli
