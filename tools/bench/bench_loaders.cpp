// Loader throughput: mmm::loaders::parse_obj against tinyobjloader in the same binary, on the
// same bytes in memory (no disk time in either); mmm on one thread and on two (wall time).
//
//   bench_loaders                          generated grid (~1M triangles, v/vt/vn) + pizza.obj
//   MMM_BENCH_OBJ=/path/to/file.obj bench_loaders   another real file instead of pizza.obj
//
// Both sides produce a triangulated indexed mesh. mmm also unifies the (v, vt, vn) triples,
// validates every index and generates normals when the file has none (pizza.obj has none, so a
// second mmm run with generate_normals off is shown for the like-for-like figure).
//
// Measured 2026-12-13 on the shared 2-core machine (--benchmark_repetitions=3, medians, two
// runs a minute apart, load average 3 to 4 from other builds; details in loaders/README.md):
//   grid       mmm 1 thread 280-286 MB/s, 2 threads 258-267, tinyobjloader 64-86: 3.3-4.5x, 3.1-4.0x
//   pizza.obj  mmm 1 thread 420 MB/s,     2 threads 218-272, tinyobjloader 111-161: 2.6-3.8x, 1.7-2.0x
// and on the idle machine at the end of the session (run C):
//   grid       mmm 1 thread 276 MB/s, 2 threads 316, tinyobjloader 81: 3.4x, 3.9x
//   pizza.obj  mmm 1 thread 406 MB/s, 2 threads 464, tinyobjloader 151: 2.7x, 3.1x
// Before the float fast path, SWAR face indices and the memory work: grid 5.3x, pizza.obj 2.1x
// (idle machine); 4.8x and 1.75x on the same loaded machine in the morning. The 4x goal on pizza.obj is not reliably reached, and two threads only help
// when the second core is free (about 10 % on pizza.obj).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "mmm/loaders/obj.hpp"

#ifdef MMM_HAVE_TINYOBJLOADER
#include <tiny_obj_loader.h>
#endif

namespace {

/// A (n+1) x (n+1) grid of vertices with v, vt, vn and 2 n^2 triangles "f a/a/a b/b/b c/c/c",
/// numbers printed the way exporters print them ("%.6f").
std::string make_grid_obj(int n) {
    std::string text;
    text.reserve(static_cast<std::size_t>(n + 1) * (n + 1) * 110 + static_cast<std::size_t>(n) * n * 90);
    char line[160];
    for (int y = 0; y <= n; ++y) {
        for (int x = 0; x <= n; ++x) {
            const double u = double(x) / n, v = double(y) / n;
            const double height = 0.05 * ((x * 7919 + y * 104729) % 1000) / 1000.0;
            std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\nvt %.6f %.6f\nvn %.6f %.6f %.6f\n", u * 2 - 1,
                          height, v * 2 - 1, u, v, height - 0.025, 0.998, 0.031);
            text += line;
        }
    }
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            const int a = y * (n + 1) + x + 1, b = a + 1, c = a + n + 1, d = c + 1;
            std::snprintf(line, sizeof line, "f %d/%d/%d %d/%d/%d %d/%d/%d\nf %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a, a, b,
                          b, b, d, d, d, a, a, a, d, d, d, c, c, c);
            text += line;
        }
    }
    return text;
}

const std::string& grid_obj() {
    static const std::string text = make_grid_obj(707);  // 2 * 707^2 = 999,698 triangles
    return text;
}

const std::string& real_obj_path() {
    static const std::string path = [] {
        const char* env = std::getenv("MMM_BENCH_OBJ");
        if (env != nullptr) return std::string(env);
        // The team's shared model folder sits beside the repository (this file is tools/bench/).
        const std::filesystem::path repo = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
        return (repo.parent_path() / "shared/models/odedstein-meshes/pizza/pizza.obj").string();
    }();
    return path;
}

const std::string& real_obj() {
    static const std::string text = [] {
        std::ifstream in(real_obj_path(), std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }();
    return text;
}

void run_mmm(benchmark::State& state, const std::string& text, bool generate_normals, int threads = 1) {
    if (text.empty()) return state.SkipWithError(("cannot read " + real_obj_path()).c_str());
    mmm::loaders::ObjOptions options;
    options.generate_normals = generate_normals;
    options.threads = threads;
    std::size_t triangles = 0;
    for (auto _ : state) {
        const mmm::loaders::ObjResult result = mmm::loaders::parse_obj(text, "bench.obj", {}, options);
        if (!result.ok()) return state.SkipWithError("parse failed");
        triangles = result.mesh.triangle_count();
        benchmark::DoNotOptimize(result.mesh.indices.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_mmm_grid(benchmark::State& state) { run_mmm(state, grid_obj(), true); }
void BM_mmm_real(benchmark::State& state) { run_mmm(state, real_obj(), true); }
void BM_mmm_real_no_normal_generation(benchmark::State& state) { run_mmm(state, real_obj(), false); }
BENCHMARK(BM_mmm_grid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mmm_real)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mmm_real_no_normal_generation)->Unit(benchmark::kMillisecond);

// Two threads: wall-clock time (CPU time would add up both threads' work).
void BM_mmm_grid_2_threads(benchmark::State& state) { run_mmm(state, grid_obj(), true, 2); }
void BM_mmm_real_2_threads(benchmark::State& state) { run_mmm(state, real_obj(), true, 2); }
BENCHMARK(BM_mmm_grid_2_threads)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_mmm_real_2_threads)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef MMM_HAVE_TINYOBJLOADER
void run_tinyobj(benchmark::State& state, const std::string& text) {
    if (text.empty()) return state.SkipWithError(("cannot read " + real_obj_path()).c_str());
    std::size_t triangles = 0;
    for (auto _ : state) {
        std::istringstream stream(text);
        tinyobj::attrib_t attrib;
        std::vector<tinyobj::shape_t> shapes;
        std::vector<tinyobj::material_t> materials;
        std::string warn, err;
        if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, nullptr, true))
            return state.SkipWithError("tinyobjloader failed");
        triangles = 0;
        for (const auto& shape : shapes) triangles += shape.mesh.num_face_vertices.size();
        benchmark::DoNotOptimize(attrib.vertices.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_tinyobjloader_grid(benchmark::State& state) { run_tinyobj(state, grid_obj()); }
void BM_tinyobjloader_real(benchmark::State& state) { run_tinyobj(state, real_obj()); }
BENCHMARK(BM_tinyobjloader_grid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_tinyobjloader_real)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK_MAIN();
