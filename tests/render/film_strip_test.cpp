// Film strips: frames in order on one sheet of the size asked for, as square
// a grid as the count allows, one camera for all, so motion shows.
#include "render/film_strip.h"
#include "render_fixture.h"

#include <gtest/gtest.h>

namespace {

using tether::render::FilmStrip;
using tether::render::Image;

TEST(FilmStrip, GridIsAsSquareAsTheCountAllows) {
    const std::pair<size_t, std::pair<int, int>> cases[] = {
        {1, {1, 1}}, {2, {2, 1}}, {4, {2, 2}}, {5, {3, 2}}, {9, {3, 3}}, {10, {4, 3}}};
    for (const auto &[n, expected] : cases) {
        const tether::render::Grid g = tether::render::grid_for(n);
        EXPECT_EQ(std::pair(g.columns, g.rows), expected) << n << " frames";
    }
}

TEST(FilmStrip, FramesAreTakenEveryKStepsAndAtTheLast) {
    std::vector<long long> due;
    for (long long done = 0; done <= 20; ++done)
        if (tether::render::film_frame_due(done, 20, 7)) due.push_back(done);
    EXPECT_EQ(due, (std::vector<long long>{0, 7, 14, 20}));
    due.clear();
    for (long long done = 0; done <= 600; ++done)
        if (tether::render::film_frame_due(done, 600, 75)) due.push_back(done);
    EXPECT_EQ(due.size(), 9u);  // 0, 75, …, 600
}

// The row of the immovable particle's red dot within a tile (-1 if none).
int red_row(const Image &image, int x0, int y0, int w, int h) {
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) {
            const uint8_t *p = image.pixel(x, y);
            if (p[0] > 200 && p[1] < 100 && p[2] < 100) return y - y0;
        }
    return -1;
}

TEST(FilmStrip, FramesLieInOrderOnOneSheetWithOneCamera) {
    // An immovable particle for reference and a ball falling past it.
    tether_test::Scene scene(R"(
        local w = tether.world { gravity = { 0, -9.81, 0 }, dt = 0.05 }
        w:particle { pos = { -0.5, 0, 0 }, mass = 0 }
        w:particle { pos = { 0.5, 0, 0 } }
    )");
    FilmStrip film;
    std::vector<float> heights;
    for (int frame = 0; frame < 4; ++frame) {
        film.add(scene.world());
        heights.push_back(scene.world().particles().y[1]);
        for (int i = 0; i < 5; ++i) scene.world().step();
    }
    ASSERT_EQ(film.frames(), 4u);
    Image sheet;
    std::string error;
    ASSERT_TRUE(film.render({640, 400}, std::nullopt, &sheet, &error)) << error;
    ASSERT_EQ(sheet.width, 640);
    ASSERT_EQ(sheet.height, 400);
    // 2 × 2 tiles of 320 × 200. The reference particle never moves, and the
    // camera is shared: it is on the same row of every tile.
    const int rows[4] = {red_row(sheet, 0, 0, 320, 200), red_row(sheet, 320, 0, 320, 200),
                         red_row(sheet, 0, 200, 320, 200), red_row(sheet, 320, 200, 320, 200)};
    EXPECT_GE(rows[0], 0);
    for (int r : rows) EXPECT_EQ(r, rows[0]);
    // The falling particle is lower in each later tile: find its lowest lit
    // pixel in the right half of each tile (the caption is at the left).
    int previous = -1;
    for (int t = 0; t < 4; ++t) {
        const int x0 = (t % 2) * 320 + 160, y0 = (t / 2) * 200 + 1;  // inside the tile's edge
        int lowest = -1;
        for (int y = y0; y < y0 + 198; ++y)
            for (int x = x0; x < x0 + 159; ++x)
                if (!tether_test::is_background(sheet, x, y)) lowest = y - y0;
        EXPECT_GT(lowest, previous) << "tile " << t;
        previous = lowest;
    }
    EXPECT_LT(heights[3], heights[0]);
}

TEST(FilmStrip, RefusesTilesTooSmallToReadAndAnEmptyStrip) {
    tether_test::Scene scene("tether.world {}");
    FilmStrip film;
    Image sheet;
    std::string error;
    EXPECT_FALSE(film.render({640, 400}, std::nullopt, &sheet, &error));
    EXPECT_EQ(error, "the film strip has no frames");
    for (int i = 0; i < 100; ++i) film.add(scene.world());
    EXPECT_FALSE(film.render({320, 200}, std::nullopt, &sheet, &error));
    EXPECT_EQ(error, "100 frames on a 320x200 sheet would be 32x20 pixels each (at least 64x48 needed): "
                     "take fewer frames or a larger size");
}

}  // namespace
