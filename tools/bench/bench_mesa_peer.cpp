// mmm against Mesa, timed: every hand-built conformance scene and every golden scene drawn by
// mmm (all threads and one thread) and by softpipe and llvmpipe, in one run; tools/bench/micro.sh
// mesa runs it and writes tools/bench/mesa-results.md. Never a test: it gates nothing.
//
//   bench_mesa_peer [--benchmark_filter=...]     (run from anywhere; scene paths are absolute)
#include <algorithm>
#include <filesystem>
#include <list>
#include <string>

#include <benchmark/benchmark.h>

#include "bench_mesa_peer.hpp"
#include "conformance_scenes.hpp"
#include "mmm/scene/scene.hpp"

namespace {

namespace fs = std::filesystem;

void register_mmm(const std::string& name, const mmm::raster::DrawMesh& mesh, const mmm::raster::Scene& scene,
                  int threads) {
    auto run = [&mesh, &scene, threads](benchmark::State& state) {
        mmm::raster::Framebuffer framebuffer;
        mmm::raster::DrawOptions options;
        options.threads = threads;
        for (auto _ : state) {
            mmm::raster::render(mesh, scene, options, framebuffer);
            benchmark::DoNotOptimize(framebuffer.color.data());
        }
    };
    const std::string label = threads == 1 ? "/mmm_1_thread" : "/mmm_all_threads";
    benchmark::RegisterBenchmark((name + label).c_str(), run)->UseRealTime()->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
    // Registered benchmarks hold references: both lists live until the end of main.
    static const std::vector<mmm::conformance::ConformanceCase> cases = mmm::conformance::conformance_cases();
    static std::list<mmm::scene::PreparedScene> prepared;
    static std::list<mmm::raster::DrawMesh> meshes;
    for (const auto& c : cases) {
        meshes.push_back(c.mesh());
        register_mmm(c.name, meshes.back(), c.scene, 0);
        register_mmm(c.name, meshes.back(), c.scene, 1);
        mmm::bench::register_mesa_peer(c.name, meshes.back(), c.scene);
    }
    std::vector<fs::path> files;
    std::error_code ec;
    for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(MMM_SOURCE_DIR) / "golden", ec))
        if (fs::exists(entry.path() / "scene.json")) files.push_back(entry.path() / "scene.json");
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        const mmm::scene::SceneSpecResult loaded = mmm::scene::load_scene_json(file);
        if (!loaded.ok() || loaded.spec.debug_view != mmm::raster::DebugView::none) continue;
        prepared.push_back(mmm::scene::prepare_scene(loaded.spec));
        if (!prepared.back().ok()) continue;
        const std::string name = file.parent_path().filename().string();
        meshes.push_back(prepared.back().mesh());
        register_mmm(name, meshes.back(), prepared.back().scene, 0);
        register_mmm(name, meshes.back(), prepared.back().scene, 1);
        mmm::bench::register_mesa_peer(name, meshes.back(), prepared.back().scene);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
