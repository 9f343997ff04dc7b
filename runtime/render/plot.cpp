#include "render/plot.h"

#include "render/frame_renderer.h"
#include "render/png.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace tether::render {

namespace {

// Room for the title above, tick labels and the x label below, tick labels left.
constexpr float kLeft = 64, kRight = 24, kTop = 44, kBottom = 48;
constexpr ImU32 kAxesFill = IM_COL32(34, 37, 46, 255);
constexpr ImU32 kDecadeLine = IM_COL32(72, 76, 90, 255);
constexpr ImU32 kMinorLine = IM_COL32(46, 49, 60, 255);
constexpr ImU32 kText = IM_COL32(225, 228, 235, 255);
constexpr ImU32 kDimText = IM_COL32(160, 165, 178, 255);
constexpr float kPointRadius = 3.5f;

std::string check_series(const PlotSeries &s) {
    if (s.x.empty()) return "series '" + s.label + "' has no points";
    if (s.x.size() != s.y.size())
        return "series '" + s.label + "' has " + std::to_string(s.x.size()) + " x values and " +
               std::to_string(s.y.size()) + " y values";
    for (size_t i = 0; i < s.x.size(); ++i)
        for (const auto &[axis, v] : {std::pair{"x", s.x[i]}, std::pair{"y", s.y[i]}})
            if (!(v > 0 && std::isfinite(v))) {
                char text[160];
                std::snprintf(text, sizeof text, "series '%s' point %zu: %s = %g has no place on a log axis (must be "
                              "> 0 and finite)", s.label.c_str(), i + 1, axis, v);
                return text;
            }
    return "";
}

void decades(double lo, double hi, int out[2]) {
    out[0] = int(std::floor(std::log10(lo)));
    out[1] = int(std::ceil(std::log10(hi)));
    if (out[1] == out[0]) ++out[1];  // one value: a decade around it
}

void decade_label(int k, char *text, size_t size) {
    if (k >= -2 && k <= 3) std::snprintf(text, size, "%g", std::pow(10.0, k));
    else std::snprintf(text, size, "1e%d", k);
}

void draw_grid(ImDrawList &list, const PlotFrame &f) {
    const Rect &a = f.axes;
    list.AddRectFilled(ImVec2(a.x0, a.y0), ImVec2(a.x1, a.y1), kAxesFill);
    // Label every decade, or every other when they would crowd.
    const int x_every = (f.x_decades[1] - f.x_decades[0]) * 48 > a.width() ? 2 : 1;
    const int y_every = (f.y_decades[1] - f.y_decades[0]) * 20 > a.height() ? 2 : 1;
    char text[32];
    for (int k = f.x_decades[0]; k <= f.x_decades[1]; ++k) {
        for (int m = 2; m <= 9 && k < f.x_decades[1]; ++m) {
            const float x = f.px(m * std::pow(10.0, k));
            list.AddLine(ImVec2(x, a.y0), ImVec2(x, a.y1), kMinorLine);
        }
        const float x = f.px(std::pow(10.0, k));
        list.AddLine(ImVec2(x, a.y0), ImVec2(x, a.y1), kDecadeLine);
        if ((k - f.x_decades[0]) % x_every) continue;
        decade_label(k, text, sizeof text);
        list.AddText(ImVec2(x - ImGui::CalcTextSize(text).x / 2, a.y1 + 4), kDimText, text);
    }
    for (int k = f.y_decades[0]; k <= f.y_decades[1]; ++k) {
        for (int m = 2; m <= 9 && k < f.y_decades[1]; ++m) {
            const float y = f.py(m * std::pow(10.0, k));
            list.AddLine(ImVec2(a.x0, y), ImVec2(a.x1, y), kMinorLine);
        }
        const float y = f.py(std::pow(10.0, k));
        list.AddLine(ImVec2(a.x0, y), ImVec2(a.x1, y), kDecadeLine);
        if ((k - f.y_decades[0]) % y_every) continue;
        decade_label(k, text, sizeof text);
        const ImVec2 size = ImGui::CalcTextSize(text);
        list.AddText(ImVec2(a.x0 - 6 - size.x, y - size.y / 2), kDimText, text);
    }
    list.AddRect(ImVec2(a.x0, a.y0), ImVec2(a.x1, a.y1), kDecadeLine);
}

void draw_series(ImDrawList &list, const PlotFrame &f, const PlotSeries &s, ImU32 colour) {
    if (s.front) {
        std::vector<ImVec2> line;
        for (size_t i : pareto_front(s.x, s.y)) line.push_back(ImVec2(f.px(s.x[i]), f.py(s.y[i])));
        list.AddPolyline(line.data(), int(line.size()), colour, ImDrawFlags_None, 2.0f);
    }
    for (size_t i = 0; i < s.x.size(); ++i) list.AddCircleFilled(ImVec2(f.px(s.x[i]), f.py(s.y[i])), kPointRadius, colour, 12);
}

void draw_labels(ImDrawList &list, const Plot &plot, const PlotFrame &f, const Size &size) {
    const Rect &a = f.axes;
    const ImVec2 title = ImGui::CalcTextSize(plot.title.c_str());
    list.AddText(ImVec2((float(size.width) - title.x) / 2, 8), kText, plot.title.c_str());
    list.AddText(ImVec2(a.x0, a.y0 - 18), kText, plot.y_label.c_str());  // above its axis: ImGui text is upright
    const ImVec2 xl = ImGui::CalcTextSize(plot.x_label.c_str());
    list.AddText(ImVec2((a.x0 + a.x1 - xl.x) / 2, a.y1 + 24), kText, plot.x_label.c_str());
    // Legend, top right inside the axes.
    float widest = 0;
    for (const PlotSeries &s : plot.series) widest = std::max(widest, ImGui::CalcTextSize(s.label.c_str()).x);
    const float line = ImGui::GetTextLineHeight() + 4, x = a.x1 - widest - 30;
    list.AddRectFilled(ImVec2(x - 6, a.y0 + 6), ImVec2(a.x1 - 6, a.y0 + 10 + line * float(plot.series.size())),
                       IM_COL32(20, 22, 28, 220));
    for (size_t n = 0; n < plot.series.size(); ++n) {
        const float y = a.y0 + 10 + line * float(n);
        list.AddRectFilled(ImVec2(x, y + 2), ImVec2(x + 12, y + line - 4), series_colour(n));
        list.AddText(ImVec2(x + 18, y), kText, plot.series[n].label.c_str());
    }
}

}  // namespace

std::vector<size_t> pareto_front(const std::vector<double> &x, const std::vector<double> &y) {
    std::vector<size_t> order(x.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return x[a] != x[b] ? x[a] < x[b] : y[a] < y[b]; });
    // By increasing x, a point is on the front when it beats every y before it.
    std::vector<size_t> front;
    for (size_t i : order)
        if (front.empty() || y[i] < y[front.back()]) front.push_back(i);
    return front;
}

float PlotFrame::px(double x) const {
    return float(axes.x0 + (std::log10(x) - x_decades[0]) / (x_decades[1] - x_decades[0]) * axes.width());
}

float PlotFrame::py(double y) const {
    return float(axes.y1 - (std::log10(y) - y_decades[0]) / (y_decades[1] - y_decades[0]) * axes.height());
}

uint32_t series_colour(size_t n) {
    static constexpr ImU32 palette[] = {IM_COL32(90, 170, 255, 255), IM_COL32(255, 150, 60, 255),
                                        IM_COL32(110, 210, 120, 255), IM_COL32(240, 90, 100, 255),
                                        IM_COL32(190, 140, 255, 255), IM_COL32(240, 210, 80, 255),
                                        IM_COL32(90, 220, 220, 255), IM_COL32(250, 140, 200, 255)};
    return palette[n % std::size(palette)];
}

bool plot_frame(const Plot &plot, const Size &size, PlotFrame *out, std::string *error) {
    if (plot.series.empty()) return *error = "the plot has no series", false;
    double lo[2] = {1e300, 1e300}, hi[2] = {0, 0};
    for (const PlotSeries &s : plot.series) {
        if (std::string why = check_series(s); !why.empty()) return *error = why, false;
        for (size_t i = 0; i < s.x.size(); ++i) {
            lo[0] = std::min(lo[0], s.x[i]), hi[0] = std::max(hi[0], s.x[i]);
            lo[1] = std::min(lo[1], s.y[i]), hi[1] = std::max(hi[1], s.y[i]);
        }
    }
    out->axes = {kLeft, kTop, float(size.width) - kRight, float(size.height) - kBottom};
    if (out->axes.width() < 64 || out->axes.height() < 48) return *error = "the picture is too small for a plot", false;
    decades(lo[0], hi[0], out->x_decades);
    decades(lo[1], hi[1], out->y_decades);
    return true;
}

bool render_plot(const Plot &plot, const Size &size, Image *out, std::string *error) {
    PlotFrame frame;
    if (!plot_frame(plot, size, &frame, error)) return false;
    FrameRenderer *renderer = FrameRenderer::get(error);
    if (!renderer) return false;
    return renderer->render(
        size.width, size.height,
        [&] {
            ImDrawList &list = *ImGui::GetBackgroundDrawList();
            draw_grid(list, frame);
            list.PushClipRect(ImVec2(frame.axes.x0, frame.axes.y0), ImVec2(frame.axes.x1, frame.axes.y1), true);
            for (size_t n = 0; n < plot.series.size(); ++n) draw_series(list, frame, plot.series[n], series_colour(n));
            list.PopClipRect();
            draw_labels(list, plot, frame, size);
        },
        out, error);
}

bool write_plot(const Plot &plot, const Size &size, const std::string &path, std::string *error) {
    Image image;
    return render_plot(plot, size, &image, error) && write_png(image, path, error);
}

}  // namespace tether::render
