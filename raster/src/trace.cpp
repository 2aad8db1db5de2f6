// trace_pixel (mmm/raster/trace.hpp): one pixel through the stages render() runs, with the
// values they computed. Nothing here computes a pixel's value by itself: the vertices go
// through transform_vertices and the lighting stage, the triangles through setup_chunk, the coverage and depth test
// through rasterize_triangle on a one-pixel tile, the colour through shade_tile and the debug
// views through debug.cpp's functions; the rest only reads what they left, so the traced colour is
// the rendered one to the bit.
#include "mmm/raster/trace.hpp"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <span>
#include <limits>
#include <utility>

#include "lines_points.hpp"
#include "stages.hpp"
#include "texture.hpp"
#include "unorm8.hpp"

namespace mmm::raster {

namespace {

TraceCorner input_corner(const detail::FrameContext& frame, std::uint32_t v)
{
    const DrawMesh& mesh = *frame.mesh;
    TraceCorner c;
    c.vertex = v;
    c.position = mesh.positions[v];
    c.has_normal = mesh.normals.size() == mesh.positions.size();
    c.has_texcoord = mesh.texcoords.size() == mesh.positions.size();
    c.has_color = mesh.colors.size() == mesh.positions.size();
    if (c.has_normal) c.normal = mesh.normals[v];
    if (c.has_texcoord) c.texcoord = mesh.texcoords[v];
    if (c.has_color) c.color = mesh.colors[v];
    const detail::ShadedVertex& shaded = frame.shaded[v];
    c.eye = frame.eye_positions[v];
    c.normal_eye = shaded.normal_eye;
    c.clip = shaded.clip;
    c.primary = shaded.primary;
    c.secondary = shaded.secondary;
    detail::LightingTrace lighting;
    c.lit = detail::trace_lighting(frame, v, lighting);
    c.lighting_base = lighting.base;
    for (const detail::LightContribution& l : lighting.lights) {
        c.lights.push_back({static_cast<int>(l.light), l.to_light, l.distance, l.attenuation, l.spot, l.ambient_diffuse,
                            l.specular});
    }
    c.outcode = frame.outcodes[v];
    const detail::WindowPosition p = detail::window_position(shaded.clip, frame.width, frame.height);
    c.ndc = glm::dvec3(p.x_ndc, p.y_ndc, p.z_ndc);
    c.window_x = p.x_window;
    c.image_y = p.y_image;
    c.window_z = p.z_window;
    if (c.outcode == 0) {
        const detail::ScreenVertex& s = frame.screen[v];
        c.fixed_x = s.x;
        c.fixed_y = s.y;
        c.z = s.z;
        c.inv_w = s.inv_w;
    }
    return c;
}

// A corner as the rasterizer has it: its snapped position and its (possibly clipped or relit)
// shaded values; `vertex` is kept only for a mesh vertex.
TraceRasterVertex raster_corner(const detail::ShadedVertex& shaded, const detail::ScreenVertex& screen, bool mesh_vertex,
                                std::uint32_t vertex)
{
    TraceRasterVertex r;
    r.mesh_vertex = mesh_vertex;
    r.vertex = mesh_vertex ? vertex : 0;
    r.fixed_x = screen.x;
    r.fixed_y = screen.y;
    r.z = screen.z;
    r.inv_w = screen.inv_w;
    r.clip = shaded.clip;
    r.primary = shaded.primary;
    r.secondary = shaded.secondary;
    r.uv = shaded.uv;
    r.uv1 = shaded.uv1;
    r.normal_eye = shaded.normal_eye;
    return r;
}

TraceRasterVertex raster_vertex(const detail::FrameContext& frame, const detail::Chunk& chunk, std::uint32_t ref)
{
    return raster_corner(detail::shaded_of(frame, chunk, ref), detail::screen_of(frame, chunk, ref),
                         (ref & detail::k_extra_vertex) == 0, ref);
}

TraceCandidate candidate_of(const detail::FrameContext& frame, const detail::Chunk& chunk, const detail::SetupTriangle& t,
                            int x, int y)
{
    TraceCandidate c;
    c.primitive = t.triangle_id;
    c.material = t.material;
    for (int i = 0; i < 3; ++i) c.corners[static_cast<std::size_t>(i)] = raster_vertex(frame, chunk, t.vertex[i]);
    detail::EdgeTrace edges[3];
    detail::trace_edges(t, x, y, edges, c.doubled_area);
    for (int i = 0; i < 3; ++i) c.edges[static_cast<std::size_t>(i)] = {edges[i].value, edges[i].top_left, edges[i].inside};
    return c;
}

TraceTextureUnit texture_unit(int unit, int index, const Texture& texture, const Sampler& sampler, glm::vec2 uv,
                              float lambda)
{
    TraceTextureUnit u;
    u.unit = unit;
    u.texture = index;
    u.filter = sampler.filter;
    u.st = uv;
    u.lambda = lambda;
    u.sample = detail::sample(texture, sampler, uv, lambda);
    const detail::SampleFootprint footprint = detail::sample_footprint(texture, sampler, uv, lambda);
    for (int l = 0; l < footprint.count; ++l) {
        const detail::FootprintLevel& level = footprint.levels[l];
        TraceLevel out;
        out.level = level.level;
        out.width = level.width;
        out.height = level.height;
        out.weight = level.weight;
        for (int k = 0; k < level.count; ++k) {
            const detail::FootprintTexel& texel = level.texels[k];
            out.texels.push_back({texel.i, texel.j, texel.weight, texel.value});
        }
        u.levels.push_back(std::move(out));
    }
    return u;
}

// The texture units a fragment of `material` sampled, from what the shading functions used.
void add_texture_units(const detail::FrameContext& frame, std::int32_t material_index, const detail::FragmentTrace& f,
                       TraceFragment& out)
{
    const Scene& scene = *frame.scene;
    if (material_index < 0 || static_cast<std::size_t>(material_index) >= scene.materials.size()) return;
    const Material& material = scene.materials[static_cast<std::size_t>(material_index)];
    const int indices[2] = {material.texture0, material.texture1};
    for (int unit = 0; unit < 2; ++unit) {
        if (f.texture[unit] == nullptr) continue;
        out.textures.push_back(texture_unit(unit, indices[unit], *f.texture[unit], f.sampler[unit], f.st[unit], f.lambda[unit]));
    }
}

TraceFragment fragment_from(const detail::FrameContext& frame, const detail::FragmentTrace& f)
{
    TraceFragment out;
    for (std::size_t i = 0; i < 3; ++i) out.perspective[i] = f.weights[i];
    out.primary = f.primary;
    out.secondary = f.secondary;
    out.uv = f.uv;
    out.blend = frame.scene->blend;
    out.color = f.color;
    return out;
}

TraceFragment fragment_of(const detail::FrameContext& frame, const detail::Chunk& chunk, const detail::SetupTriangle& t,
                          const TraceCandidate& c, int x, int y)
{
    detail::FragmentTrace f;
    detail::trace_fragment(frame, chunk, t, x, y, f);
    TraceFragment out = fragment_from(frame, f);
    for (std::size_t i = 0; i < 3; ++i)
        out.barycentric[i] = static_cast<double>(c.edges[i].value) / static_cast<double>(c.doubled_area);
    add_texture_units(frame, t.material, f, out);
    return out;
}

// The pixel's tile reduced to the pixel itself: rasterize_triangle and shade_tile clip their
// work to the tile's rectangle, so they touch this one pixel and nothing else (one-entry
// buffers, stride 1).
struct OnePixel {
    int x = 0, y = 0;
    glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
    float depth = 1.0f;
    float scratch_depth = 1.0f;  ///< +inf before each triangle: its z lands there
    std::uint32_t overdraw = 0;
    std::vector<detail::Visible> visible = std::vector<detail::Visible>(detail::k_tile_size * detail::k_tile_size);
    std::vector<glm::vec4> preshaded = std::vector<glm::vec4>(detail::k_tile_size * detail::k_tile_size);

    detail::TileTarget tile(float* z)
    {
        detail::TileTarget t;
        t.x0 = x;
        t.y0 = y;
        t.x1 = x + 1;
        t.y1 = y + 1;
        t.stride = 1;
        t.color = &color;
        t.depth = z;
        t.overdraw = &overdraw;
        t.visible = visible.data();
        t.preshaded = preshaded.data();
        return t;
    }
};

// Coverage and depth test of one triangle at the pixel, by rasterize_triangle itself: once into
// a scratch depth of +inf (every covered fragment passes, leaving its z), then for real.
void test_candidate(const detail::FrameContext& frame, const detail::Chunk& chunk, const detail::SetupTriangle& t,
                    OnePixel& pixel, TraceCandidate& c)
{
    pixel.scratch_depth = std::numeric_limits<float>::infinity();
    detail::TileTarget probe = pixel.tile(&pixel.scratch_depth);
    const detail::Visible saved = pixel.visible[0];
    const std::uint32_t count = pixel.overdraw;
    detail::rasterize_triangle(frame, chunk, t, probe);
    pixel.visible[0] = saved;
    pixel.overdraw = count;
    c.covered = probe.fragments > 0;
    c.depth = pixel.scratch_depth;
    c.depth_before = pixel.depth;
    detail::TileTarget real = pixel.tile(&pixel.depth);
    detail::rasterize_triangle(frame, chunk, t, real);
    c.passed = pixel.visible[0].triangle == &t;
}

bool box_holds(const detail::SetupTriangle& t, int x, int y)
{
    return x >= t.min_px && x <= t.max_px && y >= t.min_py && y <= t.max_py;
}

// A segment's end or a point as the rasterizer has it; a mesh vertex when it was not clipped and
// keeps the vertex's own colours (lit_for_material's condition).
TraceRasterVertex raster_end(const detail::FrameContext& frame, const detail::ShadedVertex& shaded,
                             const detail::ScreenVertex& screen, std::uint32_t vertex, bool clipped, std::int32_t material)
{
    const bool own_colours = !frame.scene->lighting || material == frame.material_of_vertex(vertex);
    return raster_corner(shaded, screen, !clipped && own_colours, vertex);
}

// The candidate's coverage and depth test by the drawing function itself (`draw(tile)`): once
// into a scratch depth of +inf (a covered fragment passes, leaving its z), then for real. A line
// or point that wins marks the pixel preshaded; one that loses leaves the winner as it was.
template <class Draw>
void test_fragment(OnePixel& pixel, TraceCandidate& c, const Draw& draw)
{
    pixel.scratch_depth = std::numeric_limits<float>::infinity();
    detail::TileTarget probe = pixel.tile(&pixel.scratch_depth);
    const detail::Visible saved = pixel.visible[0];
    const glm::vec4 saved_color = pixel.preshaded[0];
    const std::uint32_t count = pixel.overdraw;
    draw(probe);
    pixel.overdraw = count;
    c.covered = probe.fragments > 0;
    c.depth = pixel.scratch_depth;
    c.depth_before = pixel.depth;
    pixel.visible[0] = detail::Visible{};
    pixel.preshaded[0] = saved_color;
    detail::TileTarget real = pixel.tile(&pixel.depth);
    draw(real);
    c.passed = pixel.visible[0].triangle != nullptr;
    if (!c.passed) pixel.visible[0] = saved;
}

TraceCandidate line_candidate(const detail::FrameContext& frame, const detail::SetupLine& line)
{
    const DrawMesh& mesh = *frame.mesh;
    TraceCandidate c;
    c.kind = TracePrimitive::line;
    c.primitive = line.line_id;
    c.material = line.material;
    c.corner_count = 2;
    const std::uint32_t va = mesh.line_indices[2 * std::size_t{line.line_id}];
    const std::uint32_t vb = mesh.line_indices[2 * std::size_t{line.line_id} + 1];
    const bool clipped = (frame.outcodes[va] | frame.outcodes[vb]) != 0;
    c.corners[0] = raster_end(frame, line.a, line.screen_a, va, clipped, line.material);
    c.corners[1] = raster_end(frame, line.b, line.screen_b, vb, clipped, line.material);
    return c;
}

TraceCandidate point_candidate(const detail::FrameContext& frame, const detail::SetupPoint& point)
{
    const std::uint32_t v = frame.mesh->point_indices[point.point_id];
    TraceCandidate c;
    c.kind = TracePrimitive::point;
    c.primitive = point.point_id;
    c.material = point.material;
    c.corner_count = 1;
    c.corners[0] = raster_end(frame, point.v, frame.screen[v], v, false, point.material);
    return c;
}

TraceFragment line_fragment(const detail::FrameContext& frame, const detail::SetupLine& line, int x, int y)
{
    double depth_t = 0.0;
    const int gl_row = frame.height - 1 - y;
    const detail::FragmentAttributes a = detail::line_fragment_attributes(frame, line, x, gl_row, depth_t);
    detail::FragmentTrace f;
    detail::line_point_color(frame, line.material, a, &f);
    TraceFragment out = fragment_from(frame, f);
    out.barycentric = {1.0 - depth_t, depth_t, 0.0};
    add_texture_units(frame, line.material, f, out);
    return out;
}

TraceFragment point_fragment(const detail::FrameContext& frame, const detail::SetupPoint& point)
{
    detail::FragmentTrace f;
    detail::line_point_color(frame, point.material, detail::point_fragment_attributes(point), &f);
    TraceFragment out = fragment_from(frame, f);
    out.barycentric = {1.0, 0.0, 0.0};
    add_texture_units(frame, point.material, f, out);
    return out;
}

// Every primitive of the mesh set up once (setup is a pure function of each primitive, so
// render()'s chunk sizes change where they are kept, not what they are), walked at one pixel
// in submission order: the runs of DrawMesh::order, completed as render() completes them.
struct TracedFrame {
    detail::Chunk triangles;
    detail::LinePointWork work;
    detail::LineChunk lines;
    detail::PointChunk points;
};

void set_up_everything(detail::FrameContext& frame, const DrawMesh& mesh, TracedFrame& traced)
{
    detail::transform_vertices(frame, 0, mesh.positions.size());
    detail::light_vertices(frame, 0, mesh.positions.size());
    detail::find_relit_combinations(frame);
    detail::light_relit(frame, 0, frame.relit.size());
    detail::setup_chunk(frame, 0, mesh.indices.size() / 3, traced.triangles);
    detail::prepare_lines_and_points(mesh, traced.work);
    detail::setup_line_chunk(frame, 0, mesh.line_indices.size() / 2, traced.lines);
    detail::setup_point_chunk(frame, 0, mesh.point_indices.size(), traced.points);
}

// The candidates at (x, y) in submission order, tested; the winner's fragment and corners.
void walk_candidates(const detail::FrameContext& frame, const TracedFrame& traced, int x, int y, OnePixel& pixel,
                     PixelTrace& trace)
{
    const DrawMesh& mesh = *frame.mesh;
    std::function<TraceFragment()> winner_fragment;
    const auto add = [&](TraceCandidate c, const std::function<TraceFragment()>& fragment) {
        if (c.passed) {
            trace.winner = static_cast<int>(trace.candidates.size());
            winner_fragment = fragment;
        }
        trace.candidates.push_back(std::move(c));
    };
    std::size_t next[3] = {0, 0, 0};       // per kind: the next set-up item
    std::uint64_t drawn[3] = {0, 0, 0};    // per kind: input ids passed
    for (const PrimitiveRun& run : traced.work.order) {
        const int kind = static_cast<int>(run.kind) % 3;
        const std::uint64_t end = drawn[kind] += run.count;
        if (kind == 0) {
            const auto& items = traced.triangles.triangles;
            for (; next[0] < items.size() && items[next[0]].triangle_id < end; ++next[0]) {
                const detail::SetupTriangle& t = items[next[0]];
                if (!box_holds(t, x, y)) continue;
                TraceCandidate c = candidate_of(frame, traced.triangles, t, x, y);
                test_candidate(frame, traced.triangles, t, pixel, c);
                add(c, [&frame, &traced, &t, c, x, y] { return fragment_of(frame, traced.triangles, t, c, x, y); });
            }
        } else if (kind == 1) {
            const auto& items = traced.lines.lines;
            for (; next[1] < items.size() && items[next[1]].line_id < end; ++next[1]) {
                const detail::SetupLine& l = items[next[1]];
                if (x < l.min_px || x > l.max_px || y < l.min_py || y > l.max_py) continue;
                TraceCandidate c = line_candidate(frame, l);
                test_fragment(pixel, c, [&](detail::TileTarget& tile) { detail::rasterize_line(frame, l, tile); });
                add(c, [&frame, &l, x, y] { return line_fragment(frame, l, x, y); });
            }
        } else {
            const auto& items = traced.points.points;
            for (; next[2] < items.size() && items[next[2]].point_id < end; ++next[2]) {
                const detail::SetupPoint& p = items[next[2]];
                if (x != p.px || y != p.py) continue;
                TraceCandidate c = point_candidate(frame, p);
                test_fragment(pixel, c, [&](detail::TileTarget& tile) { detail::draw_point(frame, p, tile); });
                add(c, [&frame, &p] { return point_fragment(frame, p); });
            }
        }
    }
    if (trace.winner < 0) return;
    const TraceCandidate& c = trace.candidates[static_cast<std::size_t>(trace.winner)];
    trace.fragment = winner_fragment();
    trace.winner_corner_count = c.corner_count;
    const std::size_t n = static_cast<std::size_t>(c.corner_count);
    const std::span<const std::uint32_t> indices =
        c.kind == TracePrimitive::triangle ? mesh.indices : c.kind == TracePrimitive::line ? mesh.line_indices : mesh.point_indices;
    for (std::size_t i = 0; i < n; ++i) trace.winner_corners[i] = input_corner(frame, indices[n * c.primitive + i]);
}

}  // namespace

PixelTrace trace_pixel(const DrawMesh& mesh, const Scene& scene, int x, int y)
{
    PixelTrace trace;
    trace.x = x;
    trace.y = y;
    trace.width = std::clamp(scene.width, 0, detail::k_max_viewport_size);
    trace.height = std::clamp(scene.height, 0, detail::k_max_viewport_size);
    trace.debug_view = scene.debug_view;
    trace.inside = x >= 0 && y >= 0 && x < trace.width && y < trace.height;
    if (!trace.inside) return trace;
    trace.centre_x = std::int64_t{x} * detail::k_subpixel_one + detail::k_subpixel_half;
    trace.centre_y = std::int64_t{y} * detail::k_subpixel_one + detail::k_subpixel_half;

    OnePixel pixel;
    pixel.x = x;
    pixel.y = y;
    pixel.color = scene.background;

    detail::FrameContext frame;
    if (!mesh.positions.empty()) {
        frame.width = trace.width;
        frame.height = trace.height;
        detail::prepare_frame(mesh, scene, frame);
        TracedFrame traced;
        set_up_everything(frame, mesh, traced);
        walk_candidates(frame, traced, x, y, pixel, trace);
        detail::TileTarget shade = pixel.tile(&pixel.depth);
        detail::shade_tile(frame, shade);
    }
    trace.coverage_count = pixel.overdraw;
    trace.color = detail::count_view_color(scene.debug_view, pixel.overdraw, pixel.color);
    if (scene.debug_view == DebugView::depth) {
        // The grey level stretches the whole image's depth range: that needs every pixel's depth.
        Framebuffer full;
        full.keep = Planes{false, false, true};
        render(mesh, scene, DrawOptions{}, full);
        const std::size_t index = static_cast<std::size_t>(y) * static_cast<std::size_t>(trace.width) + static_cast<std::size_t>(x);
        trace.color = detail::depth_view_color(full.depth[index], detail::depth_range(full.depth.data(), full.depth.size()),
                                               trace.color);
    }
    std::array<std::uint8_t, 4> bytes{};
    detail::store_rgba8(trace.color, bytes.data());
    std::copy(bytes.begin(), bytes.end(), trace.rgba8.begin());
    return trace;
}

TraceCorner trace_vertex(const DrawMesh& mesh, const Scene& scene, std::uint32_t vertex)
{
    detail::FrameContext frame;
    frame.width = std::clamp(scene.width, 0, detail::k_max_viewport_size);
    frame.height = std::clamp(scene.height, 0, detail::k_max_viewport_size);
    detail::prepare_frame(mesh, scene, frame);
    detail::transform_vertices(frame, vertex, vertex + std::size_t{1});
    detail::light_vertices(frame, vertex, vertex + std::size_t{1});
    return input_corner(frame, vertex);
}

}  // namespace mmm::raster
