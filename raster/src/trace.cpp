// trace_pixel (mmm/raster/trace.hpp): one pixel through the stages render() runs, with the
// values they computed. Nothing here computes a pixel's value by itself: the vertices go
// through transform_vertices and the lighting stage, the triangles through setup_chunk, the coverage and depth test
// through rasterize_triangle on a one-pixel tile, the colour through shade_tile and the debug
// views through debug.cpp's functions; the rest only reads what they left, so the traced colour is
// the rendered one to the bit.
#include "mmm/raster/trace.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>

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

TraceRasterVertex raster_vertex(const detail::FrameContext& frame, const detail::Chunk& chunk, std::uint32_t ref)
{
    const detail::ShadedVertex& shaded = detail::shaded_of(frame, chunk, ref);
    const detail::ScreenVertex& screen = detail::screen_of(frame, chunk, ref);
    TraceRasterVertex r;
    r.mesh_vertex = (ref & detail::k_extra_vertex) == 0;
    r.vertex = r.mesh_vertex ? ref : 0;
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

TraceCandidate candidate_of(const detail::FrameContext& frame, const detail::Chunk& chunk, const detail::SetupTriangle& t,
                            int x, int y)
{
    TraceCandidate c;
    c.triangle = t.triangle_id;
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

TraceFragment fragment_of(const detail::FrameContext& frame, const detail::Chunk& chunk, const detail::SetupTriangle& t,
                          const TraceCandidate& c, int x, int y)
{
    detail::FragmentTrace f;
    detail::trace_fragment(frame, chunk, t, x, y, f);
    TraceFragment out;
    for (std::size_t i = 0; i < 3; ++i) {
        out.barycentric[i] = static_cast<double>(c.edges[i].value) / static_cast<double>(c.doubled_area);
        out.perspective[i] = f.weights[i];
    }
    out.primary = f.primary;
    out.secondary = f.secondary;
    out.uv = f.uv;
    out.blend = frame.scene->blend;
    out.color = f.color;
    const Scene& scene = *frame.scene;
    if (t.material < 0 || static_cast<std::size_t>(t.material) >= scene.materials.size()) return out;
    const Material& material = scene.materials[static_cast<std::size_t>(t.material)];
    const int indices[2] = {material.texture0, material.texture1};
    for (int unit = 0; unit < 2; ++unit) {
        if (f.texture[unit] == nullptr) continue;
        out.textures.push_back(texture_unit(unit, indices[unit], *f.texture[unit], f.sampler[unit], f.st[unit], f.lambda[unit]));
    }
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
    detail::Chunk chunk;
    if (!mesh.positions.empty()) {
        frame.width = trace.width;
        frame.height = trace.height;
        detail::prepare_frame(mesh, scene, frame);
        detail::transform_vertices(frame, 0, mesh.positions.size());
        detail::light_vertices(frame, 0, mesh.positions.size());
        detail::find_relit_combinations(frame);
        detail::light_relit(frame, 0, frame.relit.size());
        // One chunk of every triangle: setup is a pure function of each triangle, so the chunk
        // size of render() changes where the triangles are kept, not what they are.
        detail::setup_chunk(frame, 0, mesh.indices.size() / 3, chunk);
        const detail::SetupTriangle* winner = nullptr;
        for (const detail::SetupTriangle& t : chunk.triangles) {
            if (!box_holds(t, x, y)) continue;
            TraceCandidate c = candidate_of(frame, chunk, t, x, y);
            test_candidate(frame, chunk, t, pixel, c);
            if (c.passed) {
                winner = &t;
                trace.winner = static_cast<int>(trace.candidates.size());
            }
            trace.candidates.push_back(c);
        }
        if (winner != nullptr) {
            const TraceCandidate& c = trace.candidates[static_cast<std::size_t>(trace.winner)];
            trace.fragment = fragment_of(frame, chunk, *winner, c, x, y);
            const std::size_t first = 3 * static_cast<std::size_t>(winner->triangle_id);
            for (std::size_t i = 0; i < 3; ++i) trace.winner_corners[i] = input_corner(frame, mesh.indices[first + i]);
        }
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
