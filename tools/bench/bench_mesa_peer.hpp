#pragma once
// Mesa as the peer of mmm's raster benchmark: the same mesh and scene drawn by softpipe and
// llvmpipe (OSMesa, fixed-function GL), timed in the same run. Header-only so bench_raster can
// use it by linking the mmm_osmesa target (tests/conformance) when that target exists:
//
//   target_link_libraries(bench_raster PRIVATE $<TARGET_NAME_IF_EXISTS:mmm_osmesa>)
//   target_compile_definitions(bench_raster PRIVATE $<$<TARGET_EXISTS:mmm_osmesa>:MMM_HAVE_MESA_PEER=1>)
//
// Each driver runs in a forked child (Mesa picks its driver once per process). The child draws
// k_peer_frames + 1 frames; the first pays for llvmpipe's shader compilation and is reported as
// the counter first_frame_s; the iterations replay the other frames' times (manual time). A
// frame's time starts with a current context and ends with the pixels read back: state, texture
// upload, draw, glFinish, glReadPixels (OsmesaResult::draw_seconds).
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "osmesa_render.hpp"

namespace mmm::bench {

inline constexpr int k_peer_frames = 5;

/// Registers "<name>/softpipe" and "<name>/llvmpipe". `mesh` and `scene` must outlive
/// benchmark::RunSpecifiedBenchmarks (their spans and textures are read when the bench runs).
inline void register_mesa_peer(const std::string& name, const raster::DrawMesh& mesh, const raster::Scene& scene) {
    for (const char* driver : {"softpipe", "llvmpipe"}) {
        auto run = [driver, &mesh, &scene](benchmark::State& state) {
            const conformance::ChildTiming timing =
                conformance::time_osmesa_in_child(driver, mesh, scene, k_peer_frames + 1);
            if (!timing.result.ok() || timing.seconds.size() < 2) {
                state.SkipWithError(("Mesa " + std::string(driver) + ": " + timing.result.error).c_str());
                return;
            }
            std::size_t next = 1;
            for (auto _ : state) {
                state.SetIterationTime(timing.seconds[next]);
                next = next + 1 < timing.seconds.size() ? next + 1 : 1;
            }
            state.counters["first_frame_s"] = timing.seconds[0];
            state.SetLabel(timing.result.renderer);
        };
        benchmark::RegisterBenchmark((name + "/" + driver).c_str(), run)->UseManualTime()->Unit(benchmark::kMillisecond);
    }
}

}  // namespace mmm::bench
