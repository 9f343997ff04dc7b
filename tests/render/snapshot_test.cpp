// Snapshots: a PNG of the size asked for; particles land on the pixels the
// camera puts them on, unless crowded; the inspector's text lights its panel;
// sticks show their strain; the same scene gives the same bytes.
#include "render/png.h"
#include "render/snapshot.h"
#include "render_fixture.h"

#include <stb_image.h>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using tether::render::Camera;
using tether::render::Image;
using tether::render::SceneInfo;
using tether::render::Snapshot;
using tether::render::SnapshotOptions;
using tether_test::Scene;

constexpr double kPi = 3.14159265358979323846;

// An immovable particle at (1, 0.5, 0) and a movable one at the origin.
const char *const kTwoParticles = R"(
    local w = tether.world { gravity = { 0, 0, 0 } }
    w:particle { pos = { 1, 0.5, 0 }, mass = 0 }
    w:particle { pos = { 0, 0, 0 } }
)";

// The camera 10 m in front of the origin, 40° vertical field of view.
SnapshotOptions facing_origin(int width, int height) {
    SnapshotOptions o;
    o.size = {width, height};
    o.panel = false;
    o.camera = Camera{{0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 40};
    return o;
}

Snapshot take(tether::World &world, const SnapshotOptions &options, const SceneInfo &info = {"test", {}, {}}) {
    Snapshot shot;
    std::string error;
    EXPECT_TRUE(tether::render::take_snapshot(world, info, options, &shot, &error)) << error;
    return shot;
}

std::string cloth_scene(int steps) {
    return "local w = tether.load('" TETHER_SOURCE_DIR "/scripts/cloth.lua', { n = 16 })\nw:step(" +
           std::to_string(steps) + ")";
}

TEST(Snapshot, IsAnOpaqueRgbPngOfTheSizeAskedFor) {
    Scene scene(kTwoParticles);
    const Snapshot shot = take(scene.world(), facing_origin(320, 200));
    ASSERT_EQ(shot.image.width, 320);
    ASSERT_EQ(shot.image.height, 200);
    ASSERT_EQ(shot.image.rgba.size(), 320u * 200 * 4);
    for (size_t i = 3; i < shot.image.rgba.size(); i += 4) ASSERT_EQ(shot.image.rgba[i], 255) << "pixel " << i / 4;
    const std::vector<uint8_t> png = tether::render::encode_png(shot.image);
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(std::string(png.begin(), png.begin() + 8), "\x89PNG\r\n\x1a\n");
    int w = 0, h = 0, channels = 0;
    uint8_t *decoded = stbi_load_from_memory(png.data(), int(png.size()), &w, &h, &channels, 4);
    ASSERT_NE(decoded, nullptr);
    EXPECT_EQ(w, 320);
    EXPECT_EQ(h, 200);
    EXPECT_EQ(channels, 3);  // the file's own: RGB, 8 bits each
    EXPECT_TRUE(std::equal(shot.image.rgba.begin(), shot.image.rgba.end(), decoded));  // lossless
    stbi_image_free(decoded);
}

TEST(Snapshot, ParticlesLightThePixelsTheCameraPutsThemOn) {
    Scene scene(kTwoParticles);
    const Image image = take(scene.world(), facing_origin(400, 300)).image;
    const double focal = 150 / std::tan(20 * kPi / 180);  // pixels per unit at unit depth
    // The immovable particle, marked by a red dot 3.5 px in radius.
    const int x = int(200 + focal * 1 / 10), y = int(150 - focal * 0.5 / 10);
    const uint8_t *red = image.pixel(x, y);
    EXPECT_GT(red[0], 200);
    EXPECT_LT(red[1], 100);
    EXPECT_LT(red[2], 100);
    EXPECT_TRUE(tether_test::is_background(image, x + 8, y));
    EXPECT_TRUE(tether_test::is_background(image, x, y + 8));
    // The movable particle at the origin: a 2 × 2 square centred on (200, 150).
    for (int px : {199, 200})
        for (int py : {149, 150}) EXPECT_FALSE(tether_test::is_background(image, px, py)) << px << ", " << py;
    EXPECT_TRUE(tether_test::is_background(image, 203, 150));
    EXPECT_TRUE(tether_test::is_background(image, 200, 153));
}

TEST(Snapshot, InspectorTextLightsItsPanelAndOnlyItsPanel) {
    Scene scene(kTwoParticles);
    SnapshotOptions options = facing_origin(640, 360);
    options.panel = true;
    const Snapshot a = take(scene.world(), options, {"a", {}, {}});
    const Snapshot b = take(scene.world(), options, {"a scene with a much longer name", {}, {}});
    ASSERT_GT(a.panel.width(), 100);
    EXPECT_EQ(a.panel.x0, 0);
    EXPECT_EQ(a.view.x0, a.panel.x1);
    int text = 0, changed = 0, changed_outside = 0;
    for (int y = 0; y < 360; ++y)
        for (int x = 0; x < 640; ++x) {
            const bool inside = x < a.panel.x1;
            const uint8_t *p = a.image.pixel(x, y);
            text += inside && p[0] > 150 && p[1] > 150 && p[2] > 150;
            const bool differs = tether_test::rgba_at(a.image, x, y) != tether_test::rgba_at(b.image, x, y);
            changed += inside && differs;
            changed_outside += !inside && differs;
        }
    EXPECT_GT(text, 800);     // a dozen rows of light text on the dark panel
    EXPECT_GT(changed, 100);  // the longer name drew more text
    EXPECT_EQ(changed_outside, 0);
}

TEST(Snapshot, SticksAreColouredByStrain) {
    // Two immovable particles 2 m apart: a stick of rest 1 is stretched 100%
    // (full red), one of rest 2 is at rest (white).
    auto middle = [](const char *rest) {
        Scene scene(std::string(R"(
            local w = tether.world { gravity = { 0, 0, 0 } }
            local a = w:particle { pos = { -1, 0, 0 }, mass = 0 }
            local b = w:particle { pos = { 1, 0, 0 }, mass = 0 }
            w:stick(a, b, { rest = )") + rest + " })");
        const Image image = take(scene.world(), facing_origin(400, 300)).image;
        // The brightest pixel across the line at x = 180, away from the dots.
        const uint8_t *best = image.pixel(180, 148);
        for (int y = 148; y <= 152; ++y)
            if (image.pixel(180, y)[1] + image.pixel(180, y)[0] > best[1] + best[0]) best = image.pixel(180, y);
        return std::array<int, 3>{best[0], best[1], best[2]};
    };
    const std::array<int, 3> stretched = middle("1"), at_rest = middle("2");
    EXPECT_GT(stretched[0], 180);
    EXPECT_LT(stretched[2], 100);
    EXPECT_GT(at_rest[2], 180);
    EXPECT_NEAR(at_rest[0], at_rest[2], 10);
}

// A grid of free particles, columns × 25, 0.1 m apart, around the origin.
std::string particle_grid(int columns) {
    return "local w = tether.world { gravity = { 0, 0, 0 } }\nfor i = 1, " + std::to_string(columns) +
           " do for j = 1, 25 do w:particle { pos = { (i - 20) / 10, (j - 12) / 10, 0 } } end end";
}

int lit_pixels(const Image &image) {
    int lit = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) lit += !tether_test::is_background(image, x, y);
    return lit;
}

TEST(Snapshot, CrowdedParticlesAreNotDrawn) {
    // A 320×200 view has room for 1000 particles at 64 pixels each.
    Scene roomy(particle_grid(40)), crowded(particle_grid(41));
    EXPECT_GE(lit_pixels(take(roomy.world(), facing_origin(320, 200)).image), 1000 * 2);
    EXPECT_EQ(lit_pixels(take(crowded.world(), facing_origin(320, 200)).image), 0);
}

TEST(Snapshot, SameSceneGivesTheSameBytes) {
    Scene first(cloth_scene(30)), second(cloth_scene(30)), later(cloth_scene(31));
    SnapshotOptions options;
    options.size = {480, 270};
    const SceneInfo info{"cloth", first.plugins(), {}};
    const std::vector<uint8_t> a = tether::render::encode_png(take(first.world(), options, info).image);
    const std::vector<uint8_t> again = tether::render::encode_png(take(first.world(), options, info).image);
    const std::vector<uint8_t> b = tether::render::encode_png(take(second.world(), options, info).image);
    const std::vector<uint8_t> c = tether::render::encode_png(take(later.world(), options, info).image);
    EXPECT_EQ(a, again);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);  // one step on, the cloth has moved
}

TEST(Snapshot, NonFiniteParticlesAreLeftOutNotFollowed) {
    Scene scene(cloth_scene(1));
    scene.world().particles().x[5] = NAN;
    scene.world().particles().y[9] = INFINITY;
    SnapshotOptions options;
    options.size = {320, 180};
    const Snapshot shot = take(scene.world(), options);
    int lit = 0;
    for (int y = 0; y < 180; ++y)
        for (int x = int(shot.view.x0); x < 320; ++x) lit += !tether_test::is_background(shot.image, x, y);
    EXPECT_GT(lit, 1000);  // the rest of the cloth is still there
}

TEST(Snapshot, RefusesACameraThatCannotSee) {
    Scene scene(kTwoParticles);
    SnapshotOptions options = facing_origin(100, 100);
    options.camera->eye = options.camera->target;
    Snapshot shot;
    std::string error;
    EXPECT_FALSE(tether::render::take_snapshot(scene.world(), {}, options, &shot, &error));
    EXPECT_EQ(error, "camera: the eye is at the target");
}

TEST(Snapshot, SizeIsWidthByHeightWithinLimits) {
    tether::render::Size size;
    std::string why;
    EXPECT_TRUE(tether::render::parse_size("640x360", &size, &why));
    EXPECT_EQ(size.width, 640);
    EXPECT_EQ(size.height, 360);
    for (const char *bad : {"640", "640x", "x360", "640x360x2", "640 x 360", "640x 360", " 640x360", "+640x360", "-5x10", "15x100", "8193x100"})
        EXPECT_FALSE(tether::render::parse_size(bad, &size, &why)) << bad;
    EXPECT_FALSE(tether::render::parse_size("10x10", &size, &why));
    EXPECT_EQ(why, "each side must be 16 to 8192 pixels");
}

}  // namespace
