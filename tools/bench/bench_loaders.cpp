// Loader throughput: mmm::loaders::parse_obj against tinyobjloader in the same binary, on the
// same bytes in memory (no disk time in either). Whole-process figures (`mmm info` on a 1M-triangle
// OBJ against tinyobjloader's own process) are in tools/bench/edges-results.md.
//
//   bench_loaders                          generated grid (~1M triangles, v/vt/vn) + pizza.obj
//   MMM_BENCH_OBJ=/path/to/file.obj bench_loaders   another real file instead of pizza.obj
//   bench_loaders --keep-heap              warm-heap mode (below)
//   bench_loaders --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//                                          the summary then compares medians
//
// Both sides produce a triangulated indexed mesh. mmm also unifies the (v, vt, vn) triples,
// validates every index and generates normals when the file has none (pizza.obj has none, so a
// second mmm run with generate_normals off is shown for the like-for-like figure). tinyobjloader
// reads a std::istream; it gets one over a zero-copy streambuf on the same string, so neither
// side pays for copying the text.
//
// Two modes, because on a virtual machine a fresh 4 KiB page fault can cost more than the parse
// of the text that touches it:
//   default      cold heap: between two parses (off the clock) malloc_trim(0) hands every free
//                page back to the kernel, so each parse faults in all the memory it touches:
//                what loading one file once costs, as the first parse in a fresh process.
//                The trim is needed because glibc's defaults are not cold in a long run: it
//                raises its mmap and trim thresholds when a big mapped block is freed, and a
//                free hole left in the heap by an earlier benchmark is reused without faults
//                (tinyobjloader on pizza.obj faulted thousands of times per parse when run
//                alone and not at all after the mmm benchmarks).
//   --keep-heap  warm heap: mallopt(M_MMAP_THRESHOLD, 32 MiB), glibc's maximum on 64-bit,
//                mallopt(M_MMAP_MAX, 0) because blocks over 32 MiB would still be mapped afresh
//                each time, and mallopt(M_TRIM_THRESHOLD, INT_MAX); no trimming. Freed memory
//                stays in the heap and the next parse reuses it, so the steady state measures
//                the parsers' own work with (almost) no page faults (a few dozen per parse are
//                left in mmm's two-thread grid run). It replaces GLIBC_TUNABLES=glibc.malloc.*.
// Each benchmark parses its input once off the clock before timing, so the heap has grown to
// the input's peak before the first timed parse.
// Every benchmark reports `faults`, minor page faults per parse (getrusage ru_minflt of the
// whole process), and the summary at the end prints each mmm
// run's throughput over tinyobjloader's on the same input, with faults per parse.
//
// Why these figures: one thread is the fair comparison (tinyobjloader parses on one), the cold
// heap is what a first load meets (page faults count as much as the parse), and "no normals" is
// the like-for-like case (tinyobjloader does not generate normals; mmm still unifies vertices and
// checks every index and byte). The measured results, with date, commit and machine load, are
// in tools/bench/loaders-results.md, which tools/bench/micro.sh loaders writes; this file keeps
// none, so they cannot go stale.
#include <benchmark/benchmark.h>

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <streambuf>
#include <string>
#include <string_view>

#include "mmm/loaders/obj.hpp"

#ifdef MMM_HAVE_TINYOBJLOADER
#include <istream>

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

/// True without --keep-heap: every parse starts from a heap with no free pages mapped.
bool cold_heap = true;

/// Hands every free page of every malloc arena back to the kernel (malloc_trim(0) also cuts
/// free chunks in the middle of the heap, with madvise), so the next parse faults in all the
/// memory it touches, as the first parse in a fresh process does.
void release_free_pages() {
    if (cold_heap) malloc_trim(0);
}

/// The same between two timed parses, off the clock.
void release_free_pages(benchmark::State& state) {
    if (!cold_heap) return;
    state.PauseTiming();
    release_free_pages();
    state.ResumeTiming();
}

/// Minor page faults of the whole process so far (all threads).
long minor_faults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

/// Times `parse_once(text)`, which parses, frees its output and returns the triangle count (or
/// nothing when the parse fails); reports bytes/s, `faults` per parse and `triangles`.
template <class Parse>
void run_parser(benchmark::State& state, const std::string& text, Parse parse_once) {
    if (text.empty()) return state.SkipWithError(("cannot read " + real_obj_path()).c_str());
    // One parse off the clock first: with --keep-heap it grows the heap to this input's peak,
    // or a run of a single iteration (the grid with tinyobjloader) would be the first, cold one.
    std::optional<std::size_t> triangles = parse_once(text);
    if (!triangles) return state.SkipWithError("parse failed");
    release_free_pages();
    const long faults_before = minor_faults();
    for (auto _ : state) {
        triangles = parse_once(text);
        if (!triangles) return state.SkipWithError("parse failed");
        release_free_pages(state);
    }
    state.counters["faults"] =
        benchmark::Counter(static_cast<double>(minor_faults() - faults_before), benchmark::Counter::kAvgIterations);
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
    state.counters["triangles"] = static_cast<double>(*triangles);
}

void run_mmm(benchmark::State& state, const std::string& text, bool generate_normals) {
    mmm::loaders::ObjOptions options;
    options.generate_normals = generate_normals;
    run_parser(state, text, [&](const std::string& bytes) -> std::optional<std::size_t> {
        const mmm::loaders::ObjResult result = mmm::loaders::parse_obj(bytes, "bench.obj", {}, options);
        if (!result.ok()) return std::nullopt;
        benchmark::DoNotOptimize(result.mesh.indices.data());
        return result.mesh.triangle_count();
    });
}

void BM_mmm_grid(benchmark::State& state) { run_mmm(state, grid_obj(), true); }
void BM_mmm_real(benchmark::State& state) { run_mmm(state, real_obj(), true); }
void BM_mmm_real_no_normal_generation(benchmark::State& state) { run_mmm(state, real_obj(), false); }
BENCHMARK(BM_mmm_grid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mmm_real)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mmm_real_no_normal_generation)->Unit(benchmark::kMillisecond);

#ifdef MMM_HAVE_TINYOBJLOADER
/// A read-only stream buffer over bytes someone else owns: the get area is the bytes themselves,
/// so building one costs nothing (std::istringstream would copy the whole text first).
class BytesStreambuf : public std::streambuf {
public:
    explicit BytesStreambuf(std::string_view bytes) {
        // setg takes char*, but nothing writes through it: there is no put area, and the
        // default pbackfail refuses to put back a different character.
        char* begin = const_cast<char*>(bytes.data());
        setg(begin, begin, begin + bytes.size());
    }
};

std::optional<std::size_t> tinyobj_parse(const std::string& text) {
    BytesStreambuf bytes(text);
    std::istream stream(&bytes);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, nullptr, true)) return std::nullopt;
    benchmark::DoNotOptimize(attrib.vertices.data());
    std::size_t triangles = 0;
    for (const auto& shape : shapes) triangles += shape.mesh.num_face_vertices.size();
    return triangles;
}

void run_tinyobj(benchmark::State& state, const std::string& text) { run_parser(state, text, tinyobj_parse); }

void BM_tinyobjloader_grid(benchmark::State& state) { run_tinyobj(state, grid_obj()); }
void BM_tinyobjloader_real(benchmark::State& state) { run_tinyobj(state, real_obj()); }
BENCHMARK(BM_tinyobjloader_grid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_tinyobjloader_real)->Unit(benchmark::kMillisecond);
#endif

/// Console output plus a summary: each mmm run's throughput over tinyobjloader's on the same
/// input (the goal is >= 4x on one thread), and both sides' page faults per parse.
class RatioReporter : public benchmark::ConsoleReporter {
public:
    // A custom reporter does not see --benchmark_color: colours only on a terminal.
    RatioReporter() : ConsoleReporter(isatty(STDOUT_FILENO) != 0 ? OO_Defaults : OO_Tabular) {}

    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            // With --benchmark_repetitions the median is the figure to compare; it replaces the
            // repetitions' own values (as in bench_morph).
            const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
            if (run.run_type == Run::RT_Aggregate && !median) continue;
            const auto rate = run.counters.find("bytes_per_second");
            const auto faults = run.counters.find("faults");
            if (rate == run.counters.end() || faults == run.counters.end()) continue;
            std::string name = run.run_name.str();
            if (const std::size_t suffix = name.find("/real_time"); suffix != std::string::npos) name.erase(suffix);
            const Figures figures{rate->second.value / (1024.0 * 1024.0), faults->second.value};
            if (median || medians_.count(name) == 0) figures_[name] = figures;
            if (median) medians_.insert(name);
        }
        ConsoleReporter::ReportRuns(runs);
    }
    void Finalize() override {
        ConsoleReporter::Finalize();
        std::printf("\nmmm MiB/s over tinyobjloader's on the same input (goal on one thread: >= 4x), "
                    "faults per parse\n");
        for (const auto& [name, mmm] : figures_) {
            if (name.rfind("BM_mmm_", 0) != 0) continue;
            // "BM_mmm_grid" -> "grid"; every real-file run compares with the real file.
            const std::string input = name.find("_grid") != std::string::npos ? "grid" : "real";
            const auto peer = figures_.find("BM_tinyobjloader_" + input);
            if (peer == figures_.end() || peer->second.mib_per_s <= 0) continue;
            std::printf("  %-34s %7.1f MiB/s %8.0f faults   tinyobjloader %7.1f MiB/s %8.0f faults   ratio %.2f\n",
                        name.c_str() + 3, mmm.mib_per_s, mmm.faults, peer->second.mib_per_s, peer->second.faults,
                        mmm.mib_per_s / peer->second.mib_per_s);
        }
    }

private:
    struct Figures {
        double mib_per_s = 0;
        double faults = 0;
    };
    std::map<std::string, Figures> figures_;
    std::set<std::string> medians_;
};

/// Removes `flag` from argv (benchmark::Initialize would reject it); true when it was there.
bool take_flag(int& argc, char** argv, const char* flag) {
    bool found = false;
    int kept = 0;
    for (int i = 0; i < argc; ++i) {
        if (i > 0 && std::strcmp(argv[i], flag) == 0) {
            found = true;
            continue;
        }
        argv[kept++] = argv[i];
    }
    argc = kept;
    return found;
}

/// Warm-heap mode: freed memory stays in the heap for the next parse. Setting M_MMAP_THRESHOLD
/// also turns off glibc's dynamic thresholds; glibc caps it at 4 MiB * sizeof(long) = 32 MiB on
/// 64-bit (mallopt(3)), so M_MMAP_MAX = 0 keeps the larger blocks (tinyobjloader's face list
/// for the grid) in the heap as well. M_TRIM_THRESHOLD is an int: INT_MAX means never trim.
bool keep_heap() {
    constexpr int k_glibc_max_mmap_threshold = 32 * 1024 * 1024;
    return mallopt(M_MMAP_THRESHOLD, k_glibc_max_mmap_threshold) == 1 && mallopt(M_MMAP_MAX, 0) == 1 &&
           mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;
}

}  // namespace

int main(int argc, char** argv) {
    cold_heap = !take_flag(argc, argv, "--keep-heap");
    if (!cold_heap && !keep_heap()) {
        std::fprintf(stderr, "bench_loaders: mallopt refused the --keep-heap thresholds\n");
        return 1;
    }
    benchmark::AddCustomContext("malloc", cold_heap ? "cold: malloc_trim(0) between parses (untimed)"
                                                    : "--keep-heap: warm (no mmap, never trim)");
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}
