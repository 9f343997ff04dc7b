// What a picture costs: a snapshot of the 128×128 reference cloth (16,384
// particles, 48,641 sticks; 32 iterations, half a second of hanging, so it
// spreads over the view and its strain colours vary) at
// the default 960×540 — whole, as `tether run --snapshot` and
// tether.snapshot pay it (capture, draw lists, llvmpipe render, read back,
// PNG, file), and by stage. Wall time: llvmpipe renders on its own threads.
//   snapshot_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include "render/png.h"
#include "render/scene_capture.h"
#include "render/snapshot.h"
#include "render_fixture.h"

#include <benchmark/benchmark.h>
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
BENCHMARK(BM_SnapshotToFile)->Unit(benchmark::kMillisecond)->UseRealTime();

// Stages: World::draw and the particles copied out...
void BM_Capture(benchmark::State &state) {
    for (auto _ : state) benchmark::DoNotOptimize(capture_scene(cloth().world()));
}
BENCHMARK(BM_Capture)->Unit(benchmark::kMillisecond)->UseRealTime();

// ...then projected into draw lists, rendered and read back (capture included)...
void BM_Render(benchmark::State &state) {
    Snapshot shot;
    std::string error;
    for (auto _ : state)
        if (!take_snapshot(cloth().world(), kInfo, SnapshotOptions{}, &shot, &error)) state.SkipWithError(error.c_str());
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond)->UseRealTime();

const Image &cloth_image() {
    static const Image image = [] {
        Snapshot shot;
        std::string error;
        take_snapshot(cloth().world(), kInfo, SnapshotOptions{}, &shot, &error);
        return shot.image;
    }();
    return image;
}

// ...then encoded, with no row filter at compression level 5 as encode_png does...
void BM_EncodePng(benchmark::State &state) {
    size_t bytes = 0;
    for (auto _ : state) bytes = encode_png(cloth_image()).size();
    state.counters["bytes"] = double(bytes);
}
BENCHMARK(BM_EncodePng)->Unit(benchmark::kMillisecond)->UseRealTime();

// ...against stb's defaults: all five filters tried on every row, level 8.
void BM_EncodePngEveryFilter(benchmark::State &state) {
    const Image &image = cloth_image();
    size_t bytes = 0;
    for (auto _ : state) {
        stbi_write_force_png_filter = -1;
        stbi_write_png_compression_level = 8;
        bytes = 0;
        stbi_write_png_to_func([](void *n, void *, int size) { *static_cast<size_t *>(n) += size_t(size); }, &bytes,
                               image.width, image.height, 4, image.rgba.data(), image.width * 4);
    }
    state.counters["bytes"] = double(bytes);
}
BENCHMARK(BM_EncodePngEveryFilter)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
