#pragma once
// Log–log plots, for `tether bench`: error against time for each problem,
// its runs as points and its Pareto front (the runs no other run beats on
// both axes) as a line, with decade grids, labels and a legend; drawn with
// ImGui through the same renderer as snapshots, so no display is needed.
#include "render/image.h"
#include "render/snapshot.h"

#include <string>
#include <vector>

namespace tether::render {

struct PlotSeries {
    std::string label;
    std::vector<double> x, y;  // each > 0 and finite
    bool front = true;         // draw the Pareto front through the points
};

struct Plot {
    std::string title, x_label, y_label;
    std::vector<PlotSeries> series;
};

// The points of (x, y) that no other point beats on both, smaller being
// better on each axis: indices by increasing x (so decreasing y). Of equal
// points the first is kept.
std::vector<size_t> pareto_front(const std::vector<double> &x, const std::vector<double> &y);

// Where the plot's axes are on a picture of `size`, and the whole decades
// they span; maps data to pixels.
struct PlotFrame {
    Rect axes;
    int x_decades[2], y_decades[2];  // [10^lo, 10^hi] on each axis
    float px(double x) const;
    float py(double y) const;
};

// false with *error when a series is empty, its x and y differ in length, or
// a value is not positive and finite (it has no place on a log axis).
bool plot_frame(const Plot &plot, const Size &size, PlotFrame *out, std::string *error);

// The series' colour: the n-th of a fixed palette, as TETHER_RGBA packs it.
uint32_t series_colour(size_t n);

bool render_plot(const Plot &plot, const Size &size, Image *out, std::string *error);
bool write_plot(const Plot &plot, const Size &size, const std::string &path, std::string *error);

}  // namespace tether::render
