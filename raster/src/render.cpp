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
//   4. each finished tile stored into the kept planes (8-bit or float rows of its band); a band
//      whose tiles are all stored goes to the caller's BandOutput while later bands are drawn;
//      the depth view, whose grey levels need the whole frame's depth, last (debug.cpp)
//
// Why the pixels never depend on the thread count: every vertex and every triangle setup is a
// pure function of its inputs; chunks have a fixed size, so chunk c always holds the same
// triangles; a tile walks the chunks in order and each chunk's bin in order, so the triangles
// touching a pixel reach it in submission order, whatever thread draws the tile; and tiles are
// disjoint, so no two threads ever write the same pixel. Nothing is reduced in floating point.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include <glm/matrix.hpp>

#include "lines_points.hpp"
#include "stages.hpp"
#include "unorm8.hpp"

namespace mmm::raster {

namespace detail {

namespace {

// Which textures some unit samples with a trilinear sampler: every one when a scene sampler is
// trilinear (as before materials had their own), else those bound with a trilinear own sampler.
std::vector<bool> trilinear_textures(const Scene& scene)
{
    const bool scene_trilinear = scene.sampler0.filter == Filter::trilinear || scene.sampler1.filter == Filter::trilinear;
    std::vector<bool> trilinear(scene.textures.size(), scene_trilinear);
    const auto mark = [&](int index, const Sampler& sampler) {
        if (index >= 0 && static_cast<std::size_t>(index) < trilinear.size() && sampler.filter == Filter::trilinear)
            trilinear[static_cast<std::size_t>(index)] = true;
    };
    for (const Material& m : scene.materials) {
        mark(m.texture0, unit_sampler(scene, &m, 0));
        mark(m.texture1, unit_sampler(scene, &m, 1));
    }
    return trilinear;
}

// Textures sampled with a trilinear sampler need their mip chain; textures the caller did not
// prepare are copied and prepared here (the scene is const; prepare them once to avoid this).
void gather_textures(const Scene& scene, FrameContext& frame)
{
    const std::vector<bool> trilinear = trilinear_textures(scene);
    frame.prepared_textures.reserve(scene.textures.size());
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        const Texture& texture = *scene.textures[i];
        const bool needs_mips = trilinear[i] && texture.mips.empty() && (texture.width > 1 || texture.height > 1);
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
    frame.any_two_sided = scene.two_sided || std::any_of(scene.materials.begin(), scene.materials.end(), [&](const Material& m) {
                              return face_state(scene, &m).two_sided;
                          });
    const std::size_t vertices = mesh.positions.size();
    // Each is written whole by transform_vertices and light_vertices before it is read.
    frame.shaded.resize_for_overwrite(vertices);
    frame.screen.resize_for_overwrite(vertices);
    frame.outcodes.resize_for_overwrite(vertices);
    frame.eye_positions.resize_for_overwrite(vertices);
    assign_vertex_materials(frame);
}

}  // namespace detail

namespace {

static_assert(k_band_rows == detail::k_tile_size, "a band is one row of tiles");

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

// The frame's rows of one band of tiles in every kept plane (row stride = frame width); null for
// the planes not kept.
struct BandRows {
    std::uint8_t* rgba8 = nullptr;
    glm::vec4* color = nullptr;
    float* depth = nullptr;
};

// Where finished tiles go. Each band of k_band_rows rows has its rows in the kept planes: the
// framebuffer's own rows, or one of a few band buffers reused in turn, each handed to the
// caller's BandOutput once all of its tiles are stored (then its buffer takes a later band).
class FrameOutput {
public:
    // The framebuffer's planes: every band has its place, nothing is handed out.
    FrameOutput(Framebuffer& target, int tiles_y) : width_(target.width), height_(target.height), tiles_y_(tiles_y)
    {
        planes_ = target.keep;
        whole_ = {planes_.rgba8 ? target.rgba8.data() : nullptr, planes_.color ? target.color.data() : nullptr,
                  planes_.depth ? target.depth.data() : nullptr};
    }
    // `slots` band buffers for `output`.
    FrameOutput(const BandOutput& output, int width, int height, int tiles_x, int tiles_y, int slots)
        : output_(&output), width_(width), height_(height), tiles_y_(tiles_y), slots_(std::min(slots, tiles_y))
    {
        planes_ = output.planes;
        const std::size_t band_pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(k_band_rows);
        const std::size_t slots_size = static_cast<std::size_t>(std::max(slots_, 0));
        if (planes_.rgba8) rgba8_.resize(band_pixels * 4 * slots_size);
        if (planes_.color) color_.resize(band_pixels * slots_size);
        if (planes_.depth) depth_.resize(band_pixels * slots_size);
        tiles_left_.assign(static_cast<std::size_t>(tiles_y), tiles_x);
    }

    const Planes& planes() const { return planes_; }
    int width() const { return width_; }

    // The rows of band `band`; for a stream, waits until a buffer is free for it (the bands
    // before it in the buffers have been handed out). None once the stream has stopped.
    std::optional<BandRows> rows(int band)
    {
        const std::size_t band_offset = static_cast<std::size_t>(band) * k_band_rows * static_cast<std::size_t>(width_);
        if (output_ == nullptr) {
            return BandRows{whole_.rgba8 ? whole_.rgba8 + 4 * band_offset : nullptr,
                            whole_.color ? whole_.color + band_offset : nullptr,
                            whole_.depth ? whole_.depth + band_offset : nullptr};
        }
        std::unique_lock lock(mutex_);
        room_.wait(lock, [&] { return stopped_ || band < next_band_ + slots_; });
        if (stopped_) return std::nullopt;
        const std::size_t slot = static_cast<std::size_t>(band % slots_) * k_band_rows * static_cast<std::size_t>(width_);
        return BandRows{planes_.rgba8 ? rgba8_.data() + 4 * slot : nullptr, planes_.color ? color_.data() + slot : nullptr,
                        planes_.depth ? depth_.data() + slot : nullptr};
    }

    // One tile of band `band` is stored; the band's last one hands out the bands that are complete
    // (on this thread, while the others go on drawing), unless another thread is doing so.
    void tile_stored(int band) { stored(band, false); }
    // Band `band` was filled whole.
    void band_stored(int band) { stored(band, true); }

    // Stops the stream (a cancelled draw): a thread waiting for a buffer gives up.
    void stop()
    {
        if (output_ == nullptr) return;
        const std::lock_guard lock(mutex_);
        stopped_ = true;
        room_.notify_all();
    }

    // The writer refused a band, or the draw was cancelled: nothing more is drawn.
    bool stopped()
    {
        if (output_ == nullptr) return false;
        const std::lock_guard lock(mutex_);
        return stopped_;
    }

private:
    void stored(int band, bool whole)
    {
        if (output_ == nullptr) return;
        std::unique_lock lock(mutex_);
        int& left = tiles_left_[static_cast<std::size_t>(band)];
        left = whole ? 0 : left - 1;
        if (left > 0 || writing_) return;
        writing_ = true;
        while (!stopped_ && next_band_ < tiles_y_ && tiles_left_[static_cast<std::size_t>(next_band_)] == 0) {
            const int b = next_band_;
            lock.unlock();
            const bool ok = write_band(b);
            lock.lock();
            ++next_band_;
            if (!ok) stopped_ = true;
            room_.notify_all();
        }
        writing_ = false;
    }

    bool write_band(int band)
    {
        const std::size_t slot = static_cast<std::size_t>(band % slots_) * k_band_rows * static_cast<std::size_t>(width_);
        FrameBand rows;
        rows.y0 = band * k_band_rows;
        rows.rows = std::min(k_band_rows, height_ - rows.y0);
        rows.width = width_;
        if (planes_.rgba8) rows.rgba8 = rgba8_.data() + 4 * slot;
        if (planes_.color) rows.color = color_.data() + slot;
        if (planes_.depth) rows.depth = depth_.data() + slot;
        return output_->write(rows);
    }

    const BandOutput* output_ = nullptr;
    Planes planes_;
    int width_ = 0;
    int height_ = 0;
    int tiles_y_ = 0;
    int slots_ = 0;
    BandRows whole_;
    std::vector<std::uint8_t> rgba8_;
    std::vector<glm::vec4> color_;
    std::vector<float> depth_;
    std::mutex mutex_;
    std::condition_variable room_;
    std::vector<int> tiles_left_;  // per band, guarded by mutex_
    int next_band_ = 0;            // the first band not handed out yet
    bool writing_ = false;         // a thread is handing out bands
    bool stopped_ = false;
};

// Stores the finished tile (its own buffers, rectangle [x0, x1) × [y0, y1)) into the band's rows
// of the kept planes: the colour as it is, or rounded to 8 bits, and the depth.
void store_tile(const detail::TileTarget& t, int band_y0, int width, const Planes& planes, const BandRows& rows)
{
    const std::size_t stride = static_cast<std::size_t>(width);
    for (int y = t.y0; y < t.y1; ++y) {
        const std::size_t from = static_cast<std::size_t>((y - t.y0) * t.stride);
        const std::size_t to = static_cast<std::size_t>(y - band_y0) * stride + static_cast<std::size_t>(t.x0);
        const std::size_t n = static_cast<std::size_t>(t.x1 - t.x0);
        if (planes.color) std::copy_n(t.color + from, n, rows.color + to);
        if (planes.depth) std::copy_n(t.depth + from, n, rows.depth + to);
        if (planes.rgba8) {
            for (std::size_t i = 0; i < n; ++i) detail::store_rgba8(t.color[from + i], rows.rgba8 + 4 * (to + i));
        }
    }
}

// Clears the tile's depth to 1, draws the chunks' triangles binned to it in submission order
// (coverage and depth only), then writes every pixel's colour once: its winner's, or the
// background; the coverage and overdraw views then colour the counts. All in the calling
// thread's tile buffers, which the caller stores.
void draw_tile(const detail::FrameContext& frame, const std::vector<detail::Chunk>& chunks,
               const detail::LinePointWork& lines_points, std::size_t tile, bool counts, detail::TileTarget& t)
{
    constexpr std::size_t k_tile_pixels = static_cast<std::size_t>(detail::k_tile_size * detail::k_tile_size);
    // All null between tiles: shade_tile resets the entries it reads.
    thread_local std::vector<detail::Visible> visible(k_tile_pixels);
    thread_local std::vector<glm::vec4> preshaded(k_tile_pixels);
    thread_local std::vector<glm::vec4> color(k_tile_pixels);
    thread_local std::vector<float> depth(k_tile_pixels);
    thread_local std::vector<std::uint32_t> overdraw(k_tile_pixels);
    const int tx = static_cast<int>(tile % static_cast<std::size_t>(frame.tiles_x));
    const int ty = static_cast<int>(tile / static_cast<std::size_t>(frame.tiles_x));
    t.x0 = tx * detail::k_tile_size;
    t.y0 = ty * detail::k_tile_size;
    t.x1 = std::min(t.x0 + detail::k_tile_size, frame.width);
    t.y1 = std::min(t.y0 + detail::k_tile_size, frame.height);
    t.stride = detail::k_tile_size;
    t.color = color.data();
    t.depth = depth.data();
    t.overdraw = counts ? overdraw.data() : nullptr;
    t.visible = visible.data();
    t.preshaded = preshaded.data();
    t.fragments = 0;
    std::fill(depth.begin(), depth.end(), 1.0f);
    if (counts) std::fill(overdraw.begin(), overdraw.end(), 0u);
    detail::rasterize_tile(frame, chunks, lines_points, tile, t);
    detail::shade_tile(frame, t);
    if (!counts) return;
    const DebugView view = frame.scene->debug_view;
    for (int y = 0; y < t.y1 - t.y0; ++y) {
        for (int x = 0; x < t.x1 - t.x0; ++x) {
            const std::size_t p = static_cast<std::size_t>(y * t.stride + x);
            t.color[p] = detail::count_view_color(view, overdraw[p], t.color[p]);
        }
    }
}

// Fills every band from whole-frame values, top band first: pixel i of the frame (row-major)
// gets colour and depth pixel(i, z, colour) (z, colour out-parameters).
template <class Pixel>
void fill_bands(int width, int height, FrameOutput& out, const Pixel& pixel)
{
    const Planes& planes = out.planes();
    const std::size_t stride = static_cast<std::size_t>(width);
    for (int band = 0; band * k_band_rows < height; ++band) {
        const std::optional<BandRows> band_rows = out.rows(band);
        if (!band_rows) return;  // the stream stopped
        const BandRows& rows = *band_rows;
        const int y0 = band * k_band_rows;
        const std::size_t first = static_cast<std::size_t>(y0) * stride;
        const std::size_t count = static_cast<std::size_t>(std::min(k_band_rows, height - y0)) * stride;
        for (std::size_t i = 0; i < count; ++i) {
            float z = 1.0f;
            glm::vec4 c;
            pixel(first + i, z, c);
            if (planes.color) rows.color[i] = c;
            if (planes.depth) rows.depth[i] = z;
            if (planes.rgba8) detail::store_rgba8(c, rows.rgba8 + 4 * i);
        }
        out.band_stored(band);
    }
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


// The depth view: the grey levels from the whole frame's depth (drawn first into `depth`).
void finish_depth_view(const Scene& scene, const std::vector<float>& depth, int width, int height, FrameOutput& out)
{
    const detail::DepthRange range = detail::depth_range(depth.data(), depth.size());
    fill_bands(width, height, out, [&](std::size_t p, float& z, glm::vec4& c) {
        z = depth[p];
        c = detail::depth_view_color(z, range, scene.background);
    });
}

// Nothing to draw: the background, depth 1.
void clear_frame(const Scene& scene, int width, int height, FrameOutput& out)
{
    fill_bands(width, height, out, [&](std::size_t, float& z, glm::vec4& c) {
        z = 1.0f;
        c = scene.background;
    });
}

// The draw of render() and render_bands(): the finished tiles go to `out`.
DrawStats draw_frame(const DrawMesh& mesh, const Scene& scene, const DrawOptions& options, int width, int height,
                     FrameOutput& out)
{
    DrawStats stats;
    stats.triangles_in = mesh.indices.size() / 3;
    stats.lines_in = mesh.line_indices.size() / 2;
    stats.points_in = mesh.point_indices.size();
    if (width == 0 || height == 0) return stats;
    if (mesh.positions.empty()) {
        clear_frame(scene, width, height, out);
        stats.cancelled = out.stopped();
        return stats;
    }

    // The per-frame arrays live on in the calling thread between calls, so an animation does not
    // allocate (and page-fault) tens of megabytes per frame. They hold no state that reaches
    // the pixels: every array is rewritten before it is read.
    // (Named through references: a lambda running on a worker thread that named a thread_local
    // directly would get the worker's own, empty, instance.)
    thread_local detail::FrameContext frame_storage;
    thread_local std::vector<detail::Chunk> chunk_storage;
    thread_local detail::FrameArray<detail::SetupTriangle> triangle_storage;  // the chunks' room
    thread_local detail::LinePointWork line_point_storage;
    detail::FrameContext& frame = frame_storage;
    std::vector<detail::Chunk>& chunks = chunk_storage;
    detail::FrameArray<detail::SetupTriangle>& triangle_room = triangle_storage;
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
    triangle_room.resize_for_overwrite(triangles);
    parallel_for(chunks.size(), threads, [&](std::size_t c) {
        if (cancelled()) return;
        const std::size_t first = c * k_chunk_triangles;
        detail::setup_chunk(frame, first, std::min(first + k_chunk_triangles, triangles), chunks[c],
                            triangle_room.data() + first);
    });
    setup_lines_and_points(frame, threads, cancelled, lines_points);

    // 3. Tiles, in row-major order: a band's tiles are drawn together, so its rows are soon
    // complete. The depth view draws depth alone into a whole-frame plane first.
    const bool counts = scene.debug_view == DebugView::coverage || scene.debug_view == DebugView::overdraw;
    const bool depth_view = scene.debug_view == DebugView::depth;
    Framebuffer depth_frame;
    depth_frame.keep = Planes{false, false, true};
    if (depth_view) depth_frame.resize(width, height);
    FrameOutput depth_out(depth_frame, frame.tiles_y);
    FrameOutput& tiles_out = depth_view ? depth_out : out;
    const std::size_t tiles = static_cast<std::size_t>(frame.tiles_x) * static_cast<std::size_t>(frame.tiles_y);
    std::vector<std::uint64_t> tile_fragments(tiles, 0);
    if (cancelled()) {  // the chunks may be half set up: no tile may read them
        stats.cancelled = true;
        return stats;
    }
    parallel_for(tiles, threads, [&](std::size_t tile) {
        const int band = static_cast<int>(tile / static_cast<std::size_t>(frame.tiles_x));
        // A skipped tile never completes its band: a thread waiting for a band buffer must not
        // wait for it.
        if (cancelled()) return tiles_out.stop();
        const std::optional<BandRows> rows = tiles_out.rows(band);
        if (!rows) return;  // the stream stopped
        detail::TileTarget t;
        draw_tile(frame, chunks, lines_points, tile, counts, t);
        store_tile(t, band * k_band_rows, width, tiles_out.planes(), *rows);
        tile_fragments[tile] = t.fragments;
        tiles_out.tile_stored(band);
    });

    for (const detail::Chunk& chunk : chunks) {
        stats.triangles_culled += chunk.culled;
        stats.triangles_clipped += chunk.clipped;
        stats.triangles_drawn += chunk.triangles.size();
    }
    for (std::uint64_t f : tile_fragments) stats.fragments += f;
    for (const detail::LineChunk& chunk : lines_points.lines) stats.lines_drawn += chunk.lines.size();
    for (const detail::PointChunk& chunk : lines_points.points) stats.points_drawn += chunk.points.size();
    if (depth_view && !cancelled()) finish_depth_view(scene, depth_frame.depth, width, height, out);
    stats.cancelled = cancelled() || out.stopped();
    return stats;
}

int clamped_side(int side) { return std::clamp(side, 0, detail::k_max_viewport_size); }

}  // namespace

DrawStats render(const DrawMesh& mesh, const Scene& scene, const DrawOptions& options, Framebuffer& target)
{
    const int width = clamped_side(scene.width);
    const int height = clamped_side(scene.height);
    const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    const Planes& keep = target.keep;
    const bool sized = target.width == width && target.height == height &&
                       target.color.size() == (keep.color ? pixels : 0) && target.depth.size() == (keep.depth ? pixels : 0) &&
                       target.rgba8.size() == (keep.rgba8 ? 4 * pixels : 0);
    if (!sized) target.resize(width, height);
    FrameOutput out(target, (height + detail::k_tile_size - 1) / detail::k_tile_size);
    return draw_frame(mesh, scene, options, width, height, out);
}

DrawStats render_bands(const DrawMesh& mesh, const Scene& scene, const DrawOptions& options, const BandOutput& output)
{
    const int width = clamped_side(scene.width);
    const int height = clamped_side(scene.height);
    const int tiles_x = (width + detail::k_tile_size - 1) / detail::k_tile_size;
    const int tiles_y = (height + detail::k_tile_size - 1) / detail::k_tile_size;
    // A band for each drawing thread, one being written and one to spare: the threads seldom wait.
    FrameOutput out(output, width, height, tiles_x, tiles_y, thread_count(options) + 2);
    return draw_frame(mesh, scene, options, width, height, out);
}

}  // namespace mmm::raster
