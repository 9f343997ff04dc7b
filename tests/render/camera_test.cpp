// The camera: a pinhole with a vertical field of view, projecting into a
// viewport; a fitted camera frames every point tightly; bad cameras are
// refused with the reason.
#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using tether::render::Camera;
using tether::render::Projection;
using tether::render::Rect;

constexpr double kPi = 3.14159265358979323846;

// How far from the viewport's centre a point lands, as a fraction of the
// half-width or half-height, whichever is larger.
double reach(const Projection &view, const Rect &r, const std::array<float, 3> &p) {
    const tether::render::Seen s = view.to_pixels(view.to_camera(p.data()));
    return std::max(std::fabs(s.x - (r.x0 + r.x1) / 2) / (r.width() / 2),
                    std::fabs(s.y - (r.y0 + r.y1) / 2) / (r.height() / 2));
}

TEST(Camera, ProjectsByTheFieldOfViewIntoTheViewport) {
    Camera c;  // at (0, 0, 5) looking at the origin, y up, 40°
    const Rect r{100, 50, 500, 350};  // 400 × 300, centre (300, 200)
    const Projection view(c, r);
    const float origin[3] = {0, 0, 0}, right_up[3] = {1, 0.5f, 0};
    const tether::render::Seen o = view.to_pixels(view.to_camera(origin));
    EXPECT_FLOAT_EQ(o.x, 300);
    EXPECT_FLOAT_EQ(o.y, 200);
    EXPECT_FLOAT_EQ(o.depth, 5);
    const double focal = 150 / std::tan(20 * kPi / 180);
    const tether::render::Seen p = view.to_pixels(view.to_camera(right_up));
    EXPECT_NEAR(p.x, 300 + focal * 1 / 5, 1e-3);
    EXPECT_NEAR(p.y, 200 - focal * 0.5 / 5, 1e-3);  // up in the world is up in the picture
}

TEST(Camera, FittedCameraKeepsEveryPointInsideNinetyPercentAndTouchesIt) {
    tether::render::Points cloth;
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 20; ++i) cloth.push_back({float(i) / 19 + 3, -float(j) / 19, 0.3f * std::sin(float(i))});
    for (double aspect : {0.5, 1.0, 16.0 / 9}) {
        const Camera c = tether::render::fit_camera(cloth, aspect);
        const Rect r{0, 0, float(300 * aspect), 300};
        const Projection view(c, r);
        double worst = 0;
        for (const auto &p : cloth) worst = std::max(worst, reach(view, r, p));
        EXPECT_LE(worst, 0.9 + 1e-6) << "aspect " << aspect;
        EXPECT_GE(worst, 0.85) << "aspect " << aspect;  // tight, not framed from afar
    }
}

TEST(Camera, FittedCameraLooksFromTheFrontAboveAndRight) {
    const tether::render::Points points = {{-1, -1, -1}, {1, 1, 1}};
    const Camera c = tether::render::fit_camera(points, 1.0);
    EXPECT_EQ(c.target, (tether::render::Vec3{0, 0, 0}));
    EXPECT_GT(c.eye[2], 0);
    EXPECT_GT(c.eye[0], 0);
    EXPECT_GT(c.eye[1], 0);
    EXPECT_GT(c.eye[2], c.eye[0]);  // mostly from the front
}

// Half a metre from the centre reaches 90% of the half-height.
TEST(Camera, NothingOrOnePointIsFramedAsAMetreAroundIt) {
    const double expected = 0.5 / (0.9 * std::tan(20 * kPi / 180));
    const std::pair<tether::render::Points, tether::render::Vec3> cases[] = {
        {{}, {0, 0, 0}}, {{{2, 3, 4}}, {2, 3, 4}}, {{{NAN, 0, 0}, {2, 3, 4}}, {2, 3, 4}}};
    for (const auto &[points, centre] : cases) {
        const Camera c = tether::render::fit_camera(points, 1.5);
        std::string error;
        ASSERT_TRUE(tether::render::check_camera(c, &error)) << error;
        EXPECT_EQ(c.target, centre);
        EXPECT_NEAR(std::hypot(c.eye[0] - centre[0], c.eye[1] - centre[1], c.eye[2] - centre[2]), expected, 1e-9);
    }
}

TEST(Camera, RefusesCamerasThatCannotSee) {
    std::string error;
    Camera c;
    c.eye = c.target;
    EXPECT_FALSE(tether::render::check_camera(c, &error));
    EXPECT_EQ(error, "the eye is at the target");
    c = Camera{};
    c.up = {0, 0, 2};  // along the view
    EXPECT_FALSE(tether::render::check_camera(c, &error));
    EXPECT_EQ(error, "up is along the view direction");
    c = Camera{};
    c.fov_degrees = 180;
    EXPECT_FALSE(tether::render::check_camera(c, &error));
    EXPECT_EQ(error, "the field of view must be in (0, 180) degrees");
}

}  // namespace
