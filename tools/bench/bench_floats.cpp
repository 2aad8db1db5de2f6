// The loader's float fast path (loaders/src/io/float_parse.hpp parse_float_fast) against
// std::from_chars on the same numbers in the same run.
//
//   bench_floats                     generated "%.6f" numbers only
//   MMM_BENCH_OBJ=/path/to/file.obj bench_floats    also a real OBJ's numbers (e.g. pizza.obj)
//
// Inputs: every field of the `v`, `vt` and `vn` lines of the OBJ (pizza.obj: 171,972 numbers
// like "-0.510865"), and 999,999 generated numbers printed "%.6f" in [-1, 1] and [-100, 100],
// laid out as `v` lines. Each number is parsed in place in the file's text, as the OBJ reader
// does, in two ways:
//   to_text_end  `end` is the end of the whole text: every number ends at a blank or '\n' with
//                8 bytes or more behind it, so the 8-byte (SWAR) digit reads always apply;
//   to_line_end  `end` is the end of the number's line, as the reader passes it while it still
//                splits lines: the last number of a line has fewer than 8 bytes from its
//                fraction to `end`, so its last read is the 8 bytes that end at `end` (and a
//                number shorter than 8 bytes in all goes to the out-of-line route).
// BM_FromChars is the peer: std::from_chars<float> (libstdc++ 12, correctly rounded) on the
// same numbers, `end` = end of the text. Each value is stored to an array, as the reader
// stores it (no dependency chain through the values). Counters: sec_per_number (shown as e.g.
// "3.1n", i.e. ns), accepted = the fraction the fast path takes (the rest would go to the
// general path and are not timed here).
//
// BM_FastPathChained walks each line as the reader does: a number starts where the previous one
// stopped, so it also pays for the dependency of one number's start on the last one's end.
//
// The figures, with the date, the commit, the machine and its load, are in
// tools/bench/floats-results.md, which tools/bench/micro.sh floats writes; this file keeps none.
// The fast path replaced an earlier one (Clinger in float, digit by digit: significand below
// 2^24, |e| <= 10, ending at a blank or `end` only), which declined every "%.6f" number with 8
// digits ("-73.123456" is over 2^24) and, with `end` at the end of the text, every number before
// a '\n'; the new one takes them all, as fast on short numbers and faster in the chained walk.
#include <benchmark/benchmark.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/float_parse.hpp"

namespace {

/// A text of OBJ lines and where each number in it starts and where its line ends.
struct Numbers {
    std::string text;
    std::vector<std::size_t> starts;
    std::vector<std::size_t> line_ends;
};

/// Records the fields of every `v`, `vt` and `vn` line of `text`.
Numbers collect_vertex_numbers(std::string text) {
    Numbers numbers;
    numbers.text = std::move(text);
    const std::string& t = numbers.text;
    std::size_t line = 0;
    while (line < t.size()) {
        std::size_t line_end = t.find('\n', line);
        if (line_end == std::string::npos) line_end = t.size();
        const bool vertex = t.compare(line, 2, "v ") == 0 || t.compare(line, 3, "vt ") == 0 ||
                            t.compare(line, 3, "vn ") == 0;
        if (vertex) {
            std::size_t p = t.find(' ', line);
            while (p < line_end) {
                while (p < line_end && (t[p] == ' ' || t[p] == '\t' || t[p] == '\r')) ++p;
                if (p == line_end) break;
                numbers.starts.push_back(p);
                numbers.line_ends.push_back(line_end);
                while (p < line_end && t[p] != ' ' && t[p] != '\t' && t[p] != '\r') ++p;
            }
        }
        line = line_end + 1;
    }
    return numbers;
}

const Numbers* obj_numbers() {
    static const Numbers* numbers = [] {
        const char* env = std::getenv("MMM_BENCH_OBJ");
        // MMM_BENCH_OBJ names a large real OBJ (e.g. odedstein-meshes' pizza.obj); without it
        // the OBJ benchmarks have no input and skip.
        if (env == nullptr) return static_cast<Numbers*>(nullptr);
        std::ifstream in(env, std::ios::binary);
        if (!in) return static_cast<Numbers*>(nullptr);
        std::ostringstream text;
        text << in.rdbuf();
        return new Numbers(collect_vertex_numbers(text.str()));
    }();
    return numbers;
}

/// `v x y z` lines of "%.6f" numbers, the way most exporters print.
const Numbers* generated_numbers() {
    static const Numbers* numbers = [] {
        std::mt19937_64 random(2026);  // fixed seed: the same numbers every run
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        std::string text;
        char line[96];
        for (int i = 0; i < 1000000 / 3; ++i) {
            const double scale = i % 2 ? 1.0 : 100.0;
            std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", unit(random) * scale, unit(random) * scale,
                          unit(random) * scale);
            text += line;
        }
        return new Numbers(collect_vertex_numbers(std::move(text)));
    }();
    return numbers;
}

const Numbers* input(benchmark::State& state, bool from_file) {
    const Numbers* numbers = from_file ? obj_numbers() : generated_numbers();
    if (numbers == nullptr || numbers->starts.empty()) {
        state.SkipWithError("OBJ file not found or without v/vt/vn numbers (set MMM_BENCH_OBJ)");
        return nullptr;
    }
    return numbers;
}

void report(benchmark::State& state, const Numbers& numbers, std::size_t accepted) {
    const double count = static_cast<double>(numbers.starts.size());
    state.counters["sec_per_number"] =
        benchmark::Counter(count, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["accepted"] = static_cast<double>(accepted) / count;
}

/// range(0): 1 = the OBJ file's numbers, 0 = generated; range(1): 1 = end at the line's end.
void BM_FastPath(benchmark::State& state) {
    const Numbers* numbers = input(state, state.range(0) == 1);
    if (numbers == nullptr) return;
    const bool to_line_end = state.range(1) == 1;
    const char* text = numbers->text.data();
    const char* text_end = text + numbers->text.size();
    std::vector<float> values(numbers->starts.size());
    std::size_t accepted = 0;
    for (auto _ : state) {
        accepted = 0;
        for (std::size_t i = 0; i < numbers->starts.size(); ++i) {
            const char* end = to_line_end ? text + numbers->line_ends[i] : text_end;
            const char* stop = nullptr;
            accepted += mmm::loaders::detail::parse_float_fast(text + numbers->starts[i], end, stop, values[i]) ? 1 : 0;
        }
        benchmark::DoNotOptimize(values.data());
        benchmark::ClobberMemory();
    }
    report(state, *numbers, accepted);
}
BENCHMARK(BM_FastPath)
    ->ArgNames({"pizza_obj", "to_line_end"})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond);

/// As the reader walks a line: each number starts where the previous one stopped (after the
/// blanks), so the time includes the dependency of one number's start on the last one's end.
/// range(0), range(1) as above.
void BM_FastPathChained(benchmark::State& state) {
    const Numbers* numbers = input(state, state.range(0) == 1);
    if (numbers == nullptr) return;
    const bool to_line_end = state.range(1) == 1;
    const char* text = numbers->text.data();
    const char* text_end = text + numbers->text.size();
    std::vector<float> values(numbers->starts.size());
    std::size_t accepted = 0;
    for (auto _ : state) {
        accepted = 0;
        const char* stop = text;
        for (std::size_t i = 0; i < numbers->starts.size(); ++i) {
            const bool same_line = i > 0 && numbers->line_ends[i] == numbers->line_ends[i - 1];
            const char* p = same_line ? stop : text + numbers->starts[i];
            while (*p == ' ') ++p;
            const char* end = to_line_end ? text + numbers->line_ends[i] : text_end;
            if (!mmm::loaders::detail::parse_float_fast(p, end, stop, values[i])) {
                stop = text + numbers->starts[i];  // not taken here: resume at the next field
                while (*stop != ' ' && *stop != '\n') ++stop;
                continue;
            }
            ++accepted;
        }
        benchmark::DoNotOptimize(values.data());
        benchmark::ClobberMemory();
    }
    report(state, *numbers, accepted);
}
BENCHMARK(BM_FastPathChained)
    ->ArgNames({"pizza_obj", "to_line_end"})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond);

/// The peer: std::from_chars on the same numbers; range(0) as above.
void BM_FromChars(benchmark::State& state) {
    const Numbers* numbers = input(state, state.range(0) == 1);
    if (numbers == nullptr) return;
    const char* text = numbers->text.data();
    const char* text_end = text + numbers->text.size();
    std::vector<float> values(numbers->starts.size());
    std::size_t accepted = 0;
    for (auto _ : state) {
        accepted = 0;
        for (std::size_t i = 0; i < numbers->starts.size(); ++i) {
            accepted += std::from_chars(text + numbers->starts[i], text_end, values[i]).ec == std::errc{} ? 1 : 0;
        }
        benchmark::DoNotOptimize(values.data());
        benchmark::ClobberMemory();
    }
    report(state, *numbers, accepted);
}
BENCHMARK(BM_FromChars)->ArgNames({"pizza_obj"})->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
