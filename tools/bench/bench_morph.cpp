// Morph kernel throughput, next to its bound: the kernel streams two frames in and one out, so
// it is memory-bound, and the peer it is measured against is a plain memcpy in the same binary.
//
// Bytes counted = bytes read + bytes written. A vertex with position, normal, texcoord and color
// is 48 bytes, so morph moves 3 · 48 = 144 bytes per vertex and memcpy of one frame moves
// 2 · 48 = 96. The summary at the end prints morph GB/s ÷ memcpy GB/s for each size.
//
// Run: build/release/bin/bench_morph --benchmark_repetitions=8 --benchmark_report_aggregates_only=true
// (the summary then compares medians; single runs of a large copy vary a lot on a shared VM).
// tools/bench/micro.sh morph runs it so and writes tools/bench/morph-results.md.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <thread>

#include "mmm/morph/morph.hpp"

namespace {

using mmm::morph::Frame;

constexpr double k_bytes_per_vertex = 48.0;  // 3 + 3 + 2 + 4 floats

Frame make_frame(std::size_t vertices, float phase) {
    Frame f;
    f.positions.resize(vertices);
    f.normals.resize(vertices);
    f.texcoords.resize(vertices);
    f.colors.resize(vertices);
    for (std::size_t i = 0; i < vertices; ++i) {
        const float x = static_cast<float>(i % 1000) * 0.001f + phase;
        f.positions[i] = {x, x * 0.5f, 1.0f - x};
        f.normals[i] = {0.0f, 0.6f + phase * 0.1f, 0.8f};
        f.texcoords[i] = {x, 1.0f - x};
        f.colors[i] = {x, 0.5f, phase, 1.0f};
    }
    return f;
}

struct Pair {
    Frame a, b, out;
};

const Pair& pair_of(std::size_t vertices) {
    static std::map<std::size_t, Pair> cache;
    auto [it, inserted] = cache.try_emplace(vertices);
    if (inserted) {
        it->second.a = make_frame(vertices, 0.0f);
        it->second.b = make_frame(vertices, 0.25f);
        mmm::morph::morph_into(it->second.a, it->second.b, 0.5f, {}, it->second.out);  // fault the pages in
    }
    return it->second;
}

void set_counters(benchmark::State& state, std::size_t vertices, double bytes_per_vertex) {
    const auto iterations = static_cast<double>(state.iterations());
    state.counters["vertices/s"] =
        benchmark::Counter(iterations * static_cast<double>(vertices), benchmark::Counter::kIsRate);
    state.counters["GB/s"] = benchmark::Counter(
        iterations * static_cast<double>(vertices) * bytes_per_vertex * 1e-9, benchmark::Counter::kIsRate);
}

/// morph_into at an interior t (the double-evaluated exact lerp) with `options`, over and over.
void run_morph(benchmark::State& state, const mmm::morph::MorphOptions& options) {
    const auto vertices = static_cast<std::size_t>(state.range(0));
    Pair& p = const_cast<Pair&>(pair_of(vertices));
    for (auto _ : state) {
        mmm::morph::morph_into(p.a, p.b, 0.37f, options, p.out);
        benchmark::DoNotOptimize(p.out.positions.data());
        benchmark::ClobberMemory();
    }
    set_counters(state, vertices, 3 * k_bytes_per_vertex);
}

/// The reference path, on range(1) threads.
void BM_Morph(benchmark::State& state) { run_morph(state, {.threads = static_cast<int>(state.range(1))}); }

/// The same without renormalising the normals, one thread: what the renormalisation costs.
void BM_MorphNoRenormalize(benchmark::State& state) { run_morph(state, {.renormalize_normals = false, .threads = 1}); }

/// The seed's fast mode: base + delta · t in float (one delta array instead of b).
void BM_DeltaEvaluate(benchmark::State& state) {
    const auto vertices = static_cast<std::size_t>(state.range(0));
    const Pair& p = pair_of(vertices);
    const mmm::morph::DeltaMorph deltas(p.a, p.b);
    Frame out;
    deltas.evaluate(0.5f, out);
    for (auto _ : state) {
        deltas.evaluate(0.37f, out);
        benchmark::DoNotOptimize(out.positions.data());
        benchmark::ClobberMemory();
    }
    set_counters(state, vertices, 3 * k_bytes_per_vertex);
}

/// Eight blend-shape targets (MorphStressTest has eight): reads base + 8 targets, writes one frame.
void BM_BlendShapes8(benchmark::State& state) {
    const auto vertices = static_cast<std::size_t>(state.range(0));
    const Pair& p = pair_of(vertices);
    std::vector<Frame> targets;
    for (int i = 0; i < 8; ++i) targets.push_back(make_frame(vertices, 0.1f * static_cast<float>(i + 1)));
    const std::vector<float> weights = {0.5f, -0.25f, 0.75f, 1.0f, 0.125f, 0.3f, 0.6f, 0.05f};
    Frame out;
    const mmm::morph::MorphOptions one_thread{.threads = 1};
    mmm::morph::blend_shapes_into(p.a, targets, weights, one_thread, out);
    for (auto _ : state) {
        mmm::morph::blend_shapes_into(p.a, targets, weights, one_thread, out);
        benchmark::DoNotOptimize(out.positions.data());
        benchmark::ClobberMemory();
    }
    set_counters(state, vertices, 10 * k_bytes_per_vertex);
}

/// The bound: copying one frame's attribute bytes with memcpy.
void BM_Memcpy(benchmark::State& state) {
    const auto vertices = static_cast<std::size_t>(state.range(0));
    const std::size_t bytes = vertices * static_cast<std::size_t>(k_bytes_per_vertex);
    std::vector<char> from(bytes, 1), to(bytes, 2);
    for (auto _ : state) {
        std::memcpy(to.data(), from.data(), bytes);
        benchmark::DoNotOptimize(to.data());
        benchmark::ClobberMemory();
    }
    set_counters(state, vertices, 2 * k_bytes_per_vertex);
}

/// The bound for the two-thread morph: the same copy split in two halves, one per thread
/// (a thread started per iteration, as morph_into does, so both pay the same start-up cost).
void BM_Memcpy2Threads(benchmark::State& state) {
    const auto vertices = static_cast<std::size_t>(state.range(0));
    const std::size_t bytes = vertices * static_cast<std::size_t>(k_bytes_per_vertex);
    const std::size_t half = bytes / 2;
    std::vector<char> from(bytes, 1), to(bytes, 2);
    for (auto _ : state) {
        std::thread second([&] { std::memcpy(to.data() + half, from.data() + half, bytes - half); });
        std::memcpy(to.data(), from.data(), half);
        second.join();
        benchmark::DoNotOptimize(to.data());
        benchmark::ClobberMemory();
    }
    set_counters(state, vertices, 2 * k_bytes_per_vertex);
}

// Wall-clock time: the morph's worker threads do not show in the main thread's CPU time.
BENCHMARK(BM_Memcpy)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->UseRealTime();
BENCHMARK(BM_Memcpy2Threads)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->UseRealTime();
BENCHMARK(BM_Morph)
    ->ArgsProduct({{10'000, 100'000, 1'000'000}, {1, 2}})
    ->ArgNames({"vertices", "threads"})
    ->UseRealTime();
BENCHMARK(BM_MorphNoRenormalize)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->UseRealTime();
BENCHMARK(BM_BlendShapes8)->Arg(10'000)->Arg(100'000)->UseRealTime();
BENCHMARK(BM_DeltaEvaluate)->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->UseRealTime();

/// Console output plus a summary: each morph's GB/s over memcpy's at the same vertex count.
class RatioReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            // With --benchmark_repetitions the median is the figure to compare (single runs of a
            // large copy vary a lot on a shared VM); it replaces the repetitions' own values.
            const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
            if (run.run_type == Run::RT_Aggregate && !median) continue;
            const auto gbps = run.counters.find("GB/s");
            if (gbps == run.counters.end()) continue;
            std::string name = run.run_name.str();
            if (const std::size_t suffix = name.find("/real_time"); suffix != std::string::npos)
                name.erase(suffix);
            if (median || medians_.count(name) == 0) rates_[name] = gbps->second.value;
            if (median) medians_.insert(name);
        }
        ConsoleReporter::ReportRuns(runs);
    }
    void Finalize() override {
        ConsoleReporter::Finalize();
        std::printf("\nGB/s relative to memcpy of the same vertex count (goal at 1M vertices: >= 0.80)\n");
        for (const auto& [name, rate] : rates_) {
            if (name.rfind("BM_Memcpy", 0) == 0) continue;
            const std::string vertices = vertex_count_of(name);
            // A two-thread morph is measured against the two-thread copy, everything else
            // against the one-thread copy.
            const bool two_threads = name.find("threads:2") != std::string::npos;
            const std::string peer_name = two_threads ? "BM_Memcpy2Threads/" : "BM_Memcpy/";
            const auto peer = rates_.find(peer_name + vertices);
            if (peer == rates_.end() || peer->second <= 0) continue;
            std::printf("  %-40s %6.2f GB/s  %s %6.2f GB/s  ratio %.2f\n", name.c_str(), rate,
                        two_threads ? "memcpy, 2 threads" : "memcpy           ", peer->second,
                        rate / peer->second);
        }
    }

private:
    static std::string vertex_count_of(const std::string& name) {
        const std::size_t slash = name.find('/');
        std::string rest = name.substr(slash + 1);
        if (rest.rfind("vertices:", 0) == 0) rest = rest.substr(9);
        return rest.substr(0, rest.find('/'));
    }
    std::map<std::string, double> rates_;
    std::set<std::string> medians_;
};

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}
