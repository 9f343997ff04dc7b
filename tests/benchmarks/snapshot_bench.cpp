// What a picture costs: a snapshot of the 128×128 reference cloth (16,384
// particles, 48,641 sticks; 32 iterations, half a second of hanging, so it
// spreads over the view and its strain colours vary) at
// the default 960×540 — whole, as `tether run --snapshot` and
// tether.snapshot pay it (capture, draw lists, llvmpipe render, read back,
// PNG, file), and by stage. Wall time, and CPU time of all threads (llvmpipe
// renders on its own), which is the work when other processes share the cores.
//   snapshot_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include "render/frame_renderer.h"
#include "render/png.h"
#include "render/scene_capture.h"
#include "render/scene_mesh.h"
#include "render/scene_pass.h"
#include "render/snapshot.h"
#include "render_fixture.h"

#include <benchmark/benchmark.h>
#include <imgui.h>
#include <stb_image_write.h>

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

namespace {

using namespace tether::render;

tether_test::Scene &cloth() {
    static tether_test::Scene scene("local w = tether.load('" TETHER_SOURCE_DIR
                                    "/scripts/cloth.lua', { n = 128, iterations = 32 })\nw:step(30)");
    return scene;
}

const SceneInfo kInfo{"scripts/cloth.lua", {"stick", "verlet"}, {}};

void BM_SnapshotToFile(benchmark::State &state) {
    char path[] = "/tmp/snapshot_bench_XXXXXX";
    close(mkstemp(path));
    std::string error;
    for (auto _ : state)
        if (!write_snapshot(cloth().world(), kInfo, SnapshotOptions{}, path, &error)) state.SkipWithError(error.c_str());
    std::remove(path);
    state.counters["particles"] = double(cloth().world().particles().size());
}
BENCHMARK(BM_SnapshotToFile)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// Stages: World::draw and the particles copied out...
void BM_Capture(benchmark::State &state) {
    for (auto _ : state) benchmark::DoNotOptimize(capture_scene(cloth().world()));
}
BENCHMARK(BM_Capture)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// ...then projected into draw lists, rendered and read back (capture included)...
void BM_Render(benchmark::State &state) {
    Snapshot shot;
    std::string error;
    for (auto _ : state)
        if (!take_snapshot(cloth().world(), kInfo, SnapshotOptions{}, &shot, &error)) state.SkipWithError(error.c_str());
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// Why the scene is drawn by its own GL pass and not as ImGui shapes: the
// cloth's sticks, as GL_LINES in a depth-tested pass...
const SceneMesh &cloth_mesh() {
    static const SceneMesh mesh = [] {
        const SceneCapture scene = capture_scene(cloth().world());
        return build_scene_mesh(scene, fit_camera(scene.subject(), 670.0 / 540), {290, 0, 960, 540});
    }();
    return mesh;
}

void BM_SticksAsGlLines(benchmark::State &state) {
    SceneMesh lines_only;
    lines_only.lines = cloth_mesh().lines;
    lines_only.view_projection = cloth_mesh().view_projection;
    lines_only.viewport = cloth_mesh().viewport;
    std::string error;
    FrameRenderer *renderer = FrameRenderer::get(&error);
    Image image;
    for (auto _ : state)
        if (!renderer || !renderer->render(960, 540, [&] { add_scene_pass(*ImGui::GetBackgroundDrawList(), lines_only); },
                                           &image, &error))
            state.SkipWithError(error.c_str());
}
BENCHMARK(BM_SticksAsGlLines)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// ...against the same sticks, projected by the same matrix, as ImGui lines
// (a quad each, without antialiasing).
void BM_SticksAsImGuiLines(benchmark::State &state) {
    const SceneMesh &mesh = cloth_mesh();
    const auto &m = mesh.view_projection;
    std::vector<ImVec2> ends;
    for (const MeshVertex &v : mesh.lines) {
        double clip[4];
        for (int row = 0; row < 4; ++row) clip[row] = m[row] * v.x + m[4 + row] * v.y + m[8 + row] * v.z + m[12 + row];
        const Rect &r = mesh.viewport;
        ends.push_back(ImVec2(float(r.x0 + (clip[0] / clip[3] + 1) / 2 * r.width()),
                              float(r.y1 - (clip[1] / clip[3] + 1) / 2 * r.height())));
    }
    std::string error;
    FrameRenderer *renderer = FrameRenderer::get(&error);
    Image image;
    for (auto _ : state) {
        const bool ok = renderer && renderer->render(
                                        960, 540,
                                        [&] {
                                            ImDrawList &list = *ImGui::GetBackgroundDrawList();
                                            list.Flags &= ~ImDrawListFlags_AntiAliasedLines;
                                            for (size_t i = 0; i + 1 < ends.size(); i += 2)
                                                list.AddLine(ends[i], ends[i + 1], mesh.lines[i].rgba);
                                        },
                                        &image, &error);
        if (!ok) state.SkipWithError(error.c_str());
    }
}
BENCHMARK(BM_SticksAsImGuiLines)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

const Image &cloth_image() {
    static const Image image = [] {
        Snapshot shot;
        std::string error;
        take_snapshot(cloth().world(), kInfo, SnapshotOptions{}, &shot, &error);
        return shot.image;
    }();
    return image;
}

// ...then encoded as encode_png does: no row filter, zlib at level 1, the
// two halves of the picture on two threads...
void BM_EncodePng(benchmark::State &state) {
    size_t bytes = 0;
    for (auto _ : state) bytes = encode_png(cloth_image()).size();
    state.counters["bytes"] = double(bytes);
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// ...against stb_image_write's own deflate: /0 with no filter at the lowest
// level it honours (5), as encode_png was; /1 its defaults, all five filters
// tried on every row at level 8.
void BM_EncodePngStb(benchmark::State &state) {
    const Image &image = cloth_image();
    std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
    for (size_t i = 0, n = rgb.size() / 3; i < n; ++i)
        for (int k = 0; k < 3; ++k) rgb[3 * i + k] = image.rgba[4 * i + k];
    size_t bytes = 0;
    for (auto _ : state) {
        stbi_write_force_png_filter = state.range(0) ? -1 : 0;
        stbi_write_png_compression_level = state.range(0) ? 8 : 5;
        bytes = 0;
        stbi_write_png_to_func([](void *n, void *, int size) { *static_cast<size_t *>(n) += size_t(size); }, &bytes,
                               image.width, image.height, 3, rgb.data(), image.width * 3);
    }
    state.counters["bytes"] = double(bytes);
}
BENCHMARK(BM_EncodePngStb)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
