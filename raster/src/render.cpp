// The draw loop, in the order of GL's pipeline:
//
//   1. vertices: transform (transform.cpp), then lighting (vertex_lighting.cpp): each vertex's
//      own colours, then the other (material, side) combinations the triangles use
//                                           (parallel over blocks of vertices / combinations)
//   2. primitive assembly, facing and culling (assemble.cpp), clipping (clip.cpp), setup and
//      binning (setup.cpp)                  (parallel over chunks of k_chunk_triangles)
//      lines and points likewise (lines.cpp, points.cpp), in chunks of their own
//   3. per 64×64 tile (parallel over tiles): coverage and depth of every triangle, line and
//      point binned to it, in submission order (rasterize.cpp, lines.cpp, points.cpp,
//      submission.cpp), then one shading pass over the tile's visible fragments (fragment.cpp)
//   4. the debug views made from whole buffers (debug.cpp)
//
// Why the pixels never depend on the thread count: every vertex and every triangle setup is a
// pure function of its inputs; chunks have a fixed size, so chunk c always holds the same
// triangles; a tile walks the chunks in order and each chunk's bin in order, so the triangles
// touching a pixel reach it in submission order, whatever thread draws the tile; and tiles are
// disjoint, so no two threads ever write the same pixel. Nothing is reduced in floating point.
#include <algorithm>
#include <atomic>
#include <thread>

#include <glm/matrix.hpp>

#include "lines_points.hpp"
#include "stages.hpp"

namespace mmm::raster {

namespace detail {

namespace {

// Textures sampled with a trilinear sampler need their mip chain; textures the caller did not
// prepare are copied and prepared here (the scene is const; prepare them once to avoid this).
void gather_textures(const Scene& scene, FrameContext& frame)
{
    const bool trilinear = scene.sampler0.filter == Filter::trilinear || scene.sampler1.filter == Filter::trilinear;
    frame.prepared_textures.reserve(scene.textures.size());
    for (const std::shared_ptr<const Texture>& shared : scene.textures) {
        const Texture& texture = *shared;
        const bool needs_mips = trilinear && texture.mips.empty() && (texture.width > 1 || texture.height > 1);
        if (!needs_mips) {
            frame.textures.push_back(&texture);
            continue;
        }
        frame.prepared_textures.push_back(texture);
        prepare_mipmaps(frame.prepared_textures.back());
        frame.textures.push_back(&frame.prepared_textures.back());
    }
}
}  // namespace

void prepare_frame(const DrawMesh& mesh, const Scene& scene, FrameContext& frame)
{
    frame.mesh = &mesh;
    frame.scene = &scene;
    frame.tiles_x = (frame.width + k_tile_size - 1) / k_tile_size;
    frame.tiles_y = (frame.height + k_tile_size - 1) / k_tile_size;
    frame.view = view_matrix(scene.camera);
    frame.projection = projection_matrix(scene.camera, static_cast<float>(frame.width) / static_cast<float>(frame.height));
    // GL 1.5 §2.11.3: normals transform by the inverse transpose of the model-view's upper 3×3.
    frame.normal_matrix = glm::transpose(glm::inverse(glm::mat3(frame.view)));
    frame.lights.clear();
    if (scene.lighting) frame.lights = lights_in_eye_space(scene, frame.view);
    frame.planes.guard_x = static_cast<float>(k_guard_pixels / (0.5 * frame.width));
    frame.planes.guard_y = static_cast<float>(k_guard_pixels / (0.5 * frame.height));
    frame.textures.clear();
    frame.prepared_textures.clear();
    gather_textures(scene, frame);
    const std::size_t vertices = mesh.positions.size();
    frame.shaded.resize(vertices);
    frame.screen.resize(vertices);
    frame.outcodes.resize(vertices);
    frame.eye_positions.resize(vertices);
    assign_vertex_materials(frame);
}

}  // namespace detail

namespace {

constexpr std::size_t k_vertex_block = 4096;
constexpr std::size_t k_chunk_triangles = 4096;

// Runs task(i) for i in [0, count) on `threads` threads; which thread runs which i is left to
// chance, so tasks must not depend on it (each writes only its own outputs).
template <class Task>
void parallel_for(std::size_t count, int threads, const Task& task)
{
    const std::size_t workers = std::min(static_cast<std::size_t>(std::max(threads, 1)), count);
    if (workers <= 1) {
        for (std::size_t i = 0; i < count; ++i) task(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
        for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) task(i);
    };
    std::vector<std::thread> pool;
    pool.reserve(workers - 1);
    for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
}

int thread_count(const DrawOptions& options)
{
    if (options.threads > 0) return options.threads;
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Clears the tile's depth to 1, draws the chunks' triangles binned to it in submission order
// (coverage and depth only), then writes every pixel's colour once: its winner's, or the
// background.
void draw_tile(const detail::FrameContext& frame, const std::vector<detail::Chunk>& chunks,
               const detail::LinePointWork& lines_points, std::size_t tile, std::vector<std::uint32_t>& overdraw,
               Framebuffer& target, std::uint64_t& fragments)
{
    // All null between tiles: shade_tile resets the entries it reads.
    thread_local std::vector<detail::Visible> visible(static_cast<std::size_t>(detail::k_tile_size * detail::k_tile_size));
    thread_local std::vector<glm::vec4> preshaded(static_cast<std::size_t>(detail::k_tile_size * detail::k_tile_size));
    const int tx = static_cast<int>(tile % static_cast<std::size_t>(frame.tiles_x));
    const int ty = static_cast<int>(tile / static_cast<std::size_t>(frame.tiles_x));
    detail::TileTarget t;
    t.x0 = tx * detail::k_tile_size;
    t.y0 = ty * detail::k_tile_size;
    t.x1 = std::min(t.x0 + detail::k_tile_size, frame.width);
    t.y1 = std::min(t.y0 + detail::k_tile_size, frame.height);
    t.color = target.color.data();
    t.depth = target.depth.data();
    t.overdraw = overdraw.empty() ? nullptr : overdraw.data();
    t.visible = visible.data();
    t.preshaded = preshaded.data();
    const std::size_t stride = static_cast<std::size_t>(frame.width);
    for (int y = t.y0; y < t.y1; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * stride;
        std::fill(target.depth.begin() + static_cast<std::ptrdiff_t>(row + static_cast<std::size_t>(t.x0)),
                  target.depth.begin() + static_cast<std::ptrdiff_t>(row + static_cast<std::size_t>(t.x1)), 1.0f);
    }
    detail::rasterize_tile(frame, chunks, lines_points, tile, t);
    detail::shade_tile(frame, t);
    fragments = t.fragments;
}

// Lines and points (lines_points.hpp), in fixed chunks like the triangles.
template <class Cancelled>
void setup_lines_and_points(const detail::FrameContext& frame, int threads, const Cancelled& cancelled,
                            detail::LinePointWork& work)
{
    const DrawMesh& mesh = *frame.mesh;
    detail::prepare_lines_and_points(mesh, work);
    const std::size_t lines = mesh.line_indices.size() / 2, points = mesh.point_indices.size();
    parallel_for(work.lines.size() + work.points.size(), threads, [&](std::size_t c) {
        if (cancelled()) return;
        if (c < work.lines.size()) {
            const std::size_t first = c * detail::k_chunk_lines;
            detail::setup_line_chunk(frame, first, std::min(first + detail::k_chunk_lines, lines), work.lines[c]);
            return;
        }
        const std::size_t first = (c - work.lines.size()) * detail::k_chunk_points;
        detail::setup_point_chunk(frame, first, std::min(first + detail::k_chunk_points, points),
                                  work.points[c - work.lines.size()]);
    });
}

}  // namespace

DrawStats render(const DrawMesh& mesh, const Scene& scene, const DrawOptions& options, Framebuffer& target)
{
    DrawStats stats;
    const int width = std::clamp(scene.width, 0, detail::k_max_viewport_size);
    const int height = std::clamp(scene.height, 0, detail::k_max_viewport_size);
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (target.width != width || target.height != height || target.color.size() != pixels || target.depth.size() != pixels) {
        target.resize(width, height);
    }
    stats.triangles_in = mesh.indices.size() / 3;
    stats.lines_in = mesh.line_indices.size() / 2;
    stats.points_in = mesh.point_indices.size();
    if (width == 0 || height == 0 || mesh.positions.empty()) {
        std::fill(target.color.begin(), target.color.end(), scene.background);
        std::fill(target.depth.begin(), target.depth.end(), 1.0f);
        return stats;
    }

    // The per-frame arrays live on in the calling thread between calls, so an animation does not
    // allocate (and page-fault) tens of megabytes per frame. They hold no state that reaches
    // the pixels: every array is rewritten before it is read.
    // (Named through references: a lambda running on a worker thread that named a thread_local
    // directly would get the worker's own, empty, instance.)
    thread_local detail::FrameContext frame_storage;
    thread_local std::vector<detail::Chunk> chunk_storage;
    thread_local detail::LinePointWork line_point_storage;
    detail::FrameContext& frame = frame_storage;
    std::vector<detail::Chunk>& chunks = chunk_storage;
    detail::LinePointWork& lines_points = line_point_storage;
    frame.width = width;
    frame.height = height;
    detail::prepare_frame(mesh, scene, frame);
    const int threads = thread_count(options);
    // A cancelled draw skips the rest of its work items; the ones already drawn stay as drawn.
    const auto cancelled = [&options] { return options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed); };

    // 1. Vertices: transformed and lit with their own material, front side; then the other
    // combinations of (vertex, material, side) the triangles use, found in submission order
    // (find_relit_combinations needs every vertex's window position for the facing).
    const std::size_t vertices = mesh.positions.size();
    parallel_for((vertices + k_vertex_block - 1) / k_vertex_block, threads, [&](std::size_t block) {
        if (cancelled()) return;
        const std::size_t begin = block * k_vertex_block;
        const std::size_t end = std::min(begin + k_vertex_block, vertices);
        detail::transform_vertices(frame, begin, end);
        detail::light_vertices(frame, begin, end);
    });
    if (cancelled()) {  // the vertices may be half transformed: nothing may read them
        stats.cancelled = true;
        return stats;
    }
    detail::find_relit_combinations(frame);
    const std::size_t relit = frame.relit.size();
    parallel_for((relit + k_vertex_block - 1) / k_vertex_block, threads, [&](std::size_t block) {
        if (cancelled()) return;
        const std::size_t begin = block * k_vertex_block;
        detail::light_relit(frame, begin, std::min(begin + k_vertex_block, relit));
    });

    // 2. Triangles, in chunks of a fixed size (never dependent on the thread count).
    const std::size_t triangles = stats.triangles_in;
    chunks.resize((triangles + k_chunk_triangles - 1) / k_chunk_triangles);
    parallel_for(chunks.size(), threads, [&](std::size_t c) {
        if (cancelled()) return;
        const std::size_t first = c * k_chunk_triangles;
        detail::setup_chunk(frame, first, std::min(first + k_chunk_triangles, triangles), chunks[c]);
    });
    setup_lines_and_points(frame, threads, cancelled, lines_points);

    // 3. Tiles.
    const bool counts = scene.debug_view == DebugView::coverage || scene.debug_view == DebugView::overdraw;
    std::vector<std::uint32_t> overdraw(counts ? target.color.size() : 0, 0u);
    const std::size_t tiles = static_cast<std::size_t>(frame.tiles_x) * static_cast<std::size_t>(frame.tiles_y);
    std::vector<std::uint64_t> tile_fragments(tiles, 0);
    if (cancelled()) {  // the chunks may be half set up: no tile may read them
        stats.cancelled = true;
        return stats;
    }
    parallel_for(tiles, threads, [&](std::size_t tile) {
        if (cancelled()) return;
        draw_tile(frame, chunks, lines_points, tile, overdraw, target, tile_fragments[tile]);
    });

    for (const detail::Chunk& chunk : chunks) {
        stats.triangles_culled += chunk.culled;
        stats.triangles_clipped += chunk.clipped;
        stats.triangles_drawn += chunk.triangles.size();
    }
    for (std::uint64_t f : tile_fragments) stats.fragments += f;
    for (const detail::LineChunk& chunk : lines_points.lines) stats.lines_drawn += chunk.lines.size();
    for (const detail::PointChunk& chunk : lines_points.points) stats.points_drawn += chunk.points.size();
    stats.cancelled = cancelled();
    detail::finish_debug_view(scene, overdraw, target);
    return stats;
}

}  // namespace mmm::raster
