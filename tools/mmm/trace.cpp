// `mmm trace --pixel X,Y [A.obj [B.obj]]`: how one pixel was made, stage by stage (or with
// --vertex N, one vertex's way to window space). The values
// come from raster::trace_pixel (mmm/raster/trace.hpp); this file only formats them, as text
// for people or as JSON (--json, docs/trace.md) for programs.
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <system_error>
#include <variant>

#include "arguments.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "json_output.hpp"
#include "mesh_arguments.hpp"
#include "messages.hpp"
#include "mmm/raster/trace.hpp"
#include "mmm/scene/names.hpp"
#include "mmm/scene/scene.hpp"
#include "mmm/scene/sources.hpp"
#include "render_flags.hpp"
#include "trace_json.hpp"

namespace mmm::cli {

namespace {

using trace_format::trace_json;

// The shortest text that reads back as the same float (or double): the exact value used.
template <typename T>
std::string number(T v) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

template <typename Vec>
std::string vec(const Vec& v) {
    std::string s = "(";
    for (int i = 0; i < Vec::length(); ++i) s += (i > 0 ? ", " : "") + number(v[i]);
    return s + ")";
}

std::string fixed(std::int32_t x, std::int32_t y) {
    return "(" + std::to_string(x) + ", " + std::to_string(y) + ") = (" + number(x / 256.0) + ", " + number(y / 256.0) +
           ") px";
}

// ---- text ----

// "triangle 12", "line 3", "point 0".
std::string primitive_name(const raster::TraceCandidate& c) {
    return std::string(scene::name_of(c.kind)) + " " + std::to_string(c.primitive);
}

void print_candidates(const raster::PixelTrace& t) {
    const bool triangles_only = std::all_of(t.candidates.begin(), t.candidates.end(), [](const raster::TraceCandidate& c) {
        return c.kind == raster::TracePrimitive::triangle;
    });
    std::printf("%s whose bounding box holds the centre, in drawing order: %zu\n",
                triangles_only ? "triangles" : "primitives", t.candidates.size());
    for (std::size_t k = 0; k < t.candidates.size(); ++k) {
        const raster::TraceCandidate& c = t.candidates[k];
        std::printf("  [%zu] %s: ", k, primitive_name(c).c_str());
        if (c.kind == raster::TracePrimitive::triangle) {
            for (std::size_t i = 0; i < 3; ++i)
                std::printf("E%zu = %lld%s  ", i, static_cast<long long>(c.edges[i].value), c.edges[i].inside ? "" : " (outside)");
        }
        if (!c.covered) {
            std::printf("-> not covered\n");
            continue;
        }
        std::printf("-> covered, depth %s %s %s: %s\n", number(c.depth).c_str(), c.passed ? "<" : ">=",
                    number(c.depth_before).c_str(), c.passed ? "passes GL_LESS" : "hidden");
    }
}

void print_lighting(const raster::TraceCorner& c) {
    if (!c.lit) {
        std::printf("    unlit       primary %s (lighting off: the vertex colour)\n", vec(c.primary).c_str());
        return;
    }
    std::printf("    lighting    emission + ambient x global ambient %s\n", vec(c.lighting_base).c_str());
    for (const raster::TraceLight& l : c.lights) {
        if (l.spot == 0.0f) {
            std::printf("      light %d: outside its spot cone, adds nothing\n", l.light);
            continue;
        }
        std::printf("      light %d: towards %s, distance %s, attenuation %s, spot %s\n", l.light, vec(l.to_light).c_str(),
                    number(l.distance).c_str(), number(l.attenuation).c_str(), number(l.spot).c_str());
        std::printf("               ambient + diffuse %s, specular %s\n", vec(l.ambient_diffuse).c_str(),
                    vec(l.specular).c_str());
    }
    std::printf("    lit         primary %s  secondary %s (sums clamped to 0..1)\n", vec(c.primary).c_str(),
                vec(c.secondary).c_str());
}

// "cube.obj:34 (f)" for a line of a text file, "model.gltf: nodes[2], ..." otherwise.
std::string place_text(const scene::SourcePlace& p) {
    if (p.line > 0) return p.file + ":" + std::to_string(p.line) + " (" + p.what + ")";
    return p.file + ": " + p.what;
}

void print_places(const char* indent, const std::vector<scene::SourcePlace>& places) {
    for (std::size_t i = 0; i < places.size(); ++i)
        std::printf("%s%s%s\n", indent, i == 0 ? "written at  " : "            ", place_text(places[i]).c_str());
}

void print_input_corner(const std::string& label, const raster::TraceCorner& c,
                        const std::vector<scene::SourcePlace>& places) {
    std::printf("  %smesh vertex %u\n", label.c_str(), c.vertex);
    print_places("    ", places);
    std::printf("    position    %s\n", vec(c.position).c_str());
    std::printf("    normal      %s\n", c.has_normal ? vec(c.normal).c_str() : "none (GL's current normal, +z)");
    std::printf("    texcoord    %s\n", c.has_texcoord ? vec(c.texcoord).c_str() : "none");
    std::printf("    colour      %s\n", c.has_color ? vec(c.color).c_str() : "none (white)");
    std::printf("    eye         %s   eye normal %s\n", vec(c.eye).c_str(), vec(c.normal_eye).c_str());
    print_lighting(c);
    std::printf("    clip        %s\n", vec(c.clip).c_str());
    std::printf("    NDC         %s\n", vec(c.ndc).c_str());
    std::printf("    window      x %s, y (down) %s, z %s\n", number(c.window_x).c_str(), number(c.image_y).c_str(),
                number(c.window_z).c_str());
    if (c.outcode == 0) {
        std::printf("    snapped     %s, z %s, 1/w %s\n", fixed(c.fixed_x, c.fixed_y).c_str(), number(c.z).c_str(),
                    number(c.inv_w).c_str());
    } else {
        std::printf("    outside clip planes (outcode %u): the triangle was clipped\n", c.outcode);
    }
}

void print_raster_corners(const raster::TraceCandidate& c) {
    if (c.kind == raster::TracePrimitive::triangle)
        std::printf("as rasterized (after clipping, ordered so the area is positive; material %d):\n", c.material);
    else
        std::printf("as rasterized (after clipping; material %d, front colours):\n", c.material);
    for (std::size_t i = 0; i < static_cast<std::size_t>(c.corner_count); ++i) {
        const raster::TraceRasterVertex& v = c.corners[i];
        const std::string source = v.mesh_vertex ? "mesh vertex " + std::to_string(v.vertex) : "clipped or relit vertex";
        std::printf("  v%zu: %s, %s, z %s, 1/w %s\n", i, source.c_str(), fixed(v.fixed_x, v.fixed_y).c_str(),
                    number(v.z).c_str(), number(v.inv_w).c_str());
        std::printf("      primary %s  secondary %s  uv %s\n", vec(v.primary).c_str(), vec(v.secondary).c_str(),
                    vec(v.uv).c_str());
    }
}

// A segment's fragment (GL 1.5 §3.4.1) or a point's (§3.3).
void print_line_point_coverage(const raster::PixelTrace& t, const raster::TraceCandidate& c) {
    const raster::TraceFragment& f = t.fragment;
    if (c.kind == raster::TracePrimitive::point) {
        std::printf("coverage: the pixel holds the point's snapped window position (size 1)\n");
    } else {
        std::printf("coverage at the centre (%lld, %lld) (1/256 px): the diamond-exit rule makes this fragment\n",
                    static_cast<long long>(t.centre_x), static_cast<long long>(t.centre_y));
        std::printf("  t along v0 -> v1 (depth) %s\n", number(f.barycentric[1]).c_str());
        std::printf("  perspective weights (%s, %s)\n", number(f.perspective[0]).c_str(), number(f.perspective[1]).c_str());
    }
    std::printf("  depth %s\n", number(c.depth).c_str());
}

void print_coverage(const raster::PixelTrace& t, const raster::TraceCandidate& c) {
    if (c.kind != raster::TracePrimitive::triangle) return print_line_point_coverage(t, c);
    std::printf("coverage at the centre (%lld, %lld) (1/256 px), twice the area %lld:\n",
                static_cast<long long>(t.centre_x), static_cast<long long>(t.centre_y),
                static_cast<long long>(c.doubled_area));
    for (std::size_t i = 0; i < 3; ++i) {
        const raster::TraceEdge& e = c.edges[i];
        std::printf("  E%zu (v%zu -> v%zu) = %lld, %s, %s\n", i, (i + 1) % 3, (i + 2) % 3, static_cast<long long>(e.value),
                    e.top_left ? "top-left edge (E = 0 counts)" : "not top-left (E must be > 0)",
                    e.inside ? "inside" : "outside");
    }
    const raster::TraceFragment& f = t.fragment;
    std::printf("  barycentric E/area  (%s, %s, %s)\n", number(f.barycentric[0]).c_str(), number(f.barycentric[1]).c_str(),
                number(f.barycentric[2]).c_str());
    std::printf("  perspective weights (%s, %s, %s)\n", number(f.perspective[0]).c_str(), number(f.perspective[1]).c_str(),
                number(f.perspective[2]).c_str());
    std::printf("  depth %s\n", number(c.depth).c_str());
}

void print_texture(const raster::TraceTextureUnit& u) {
    std::printf("  texture unit %d: texture %d, %s", u.unit, u.texture, scene::name_of(u.filter));
    if (u.filter == raster::Filter::trilinear) std::printf(", lambda %s", number(u.lambda).c_str());
    std::printf("\n");
    for (const raster::TraceLevel& level : u.levels) {
        std::printf("    level %d (%dx%d), weight %s:\n", level.level, level.width, level.height, number(level.weight).c_str());
        for (const raster::TraceTexel& texel : level.texels)
            std::printf("      texel (%d, %d) x %s: %s\n", texel.i, texel.j, number(texel.weight).c_str(), vec(texel.value).c_str());
    }
    std::printf("    sample %s\n", vec(u.sample).c_str());
}

void print_shading(const raster::PixelTrace& t) {
    const raster::TraceFragment& f = t.fragment;
    std::printf("shading (perspective-correct):\n");
    std::printf("  primary   %s\n  secondary %s\n  uv        %s\n", vec(f.primary).c_str(), vec(f.secondary).c_str(),
                vec(f.uv).c_str());
    for (const raster::TraceTextureUnit& u : f.textures) print_texture(u);
    if (f.textures.size() == 2) std::printf("  blend %s (texture 1's share)\n", number(f.blend).c_str());
    std::printf("  fragment colour %s\n", vec(f.color).c_str());
    const raster::DebugView view = t.debug_view;
    if (view == raster::DebugView::depth || view == raster::DebugView::coverage || view == raster::DebugView::overdraw)
        std::printf("  (the %s view writes its own value instead)\n", scene::name_of(view));
}

void print_text(const raster::PixelTrace& t, const scene::Sources& sources) {
    std::printf("pixel (%d, %d) of %dx%d, debug view %s\n", t.x, t.y, t.width, t.height, scene::name_of(t.debug_view));
    print_candidates(t);
    if (t.winner < 0) {
        std::printf("nothing is visible here: the background\n");
    } else {
        const raster::TraceCandidate& c = t.candidates[static_cast<std::size_t>(t.winner)];
        std::printf("visible: [%d], %s\n", t.winner, primitive_name(c).c_str());
        print_places("  ", sources.primitive);
        std::printf("\ninput %s (transform and lighting, viewport, snapping):\n", primitive_name(c).c_str());
        for (std::size_t i = 0; i < static_cast<std::size_t>(t.winner_corner_count); ++i) {
            const std::vector<scene::SourcePlace> none;
            print_input_corner("corner " + std::to_string(i) + ": ", t.winner_corners[i],
                               i < sources.vertices.size() ? sources.vertices[i] : none);
        }
        print_raster_corners(c);
        print_coverage(t, c);
        print_shading(t);
    }
    if (t.debug_view == raster::DebugView::coverage || t.debug_view == raster::DebugView::overdraw)
        std::printf("fragments at this pixel: %u\n", t.coverage_count);
    std::printf("framebuffer %s -> 8-bit (%d, %d, %d, %d) = round(clamp(c, 0, 1) * 255)\n", vec(t.color).c_str(), t.rgba8[0],
                t.rgba8[1], t.rgba8[2], t.rgba8[3]);
}

// "X,Y" with two non-negative decimal integers.
bool parse_pixel(const std::string& text, int& x, int& y) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos) return false;
    const auto parse = [](const char* first, const char* last, int& out) {
        const auto result = std::from_chars(first, last, out);
        return result.ec == std::errc{} && result.ptr == last && first != last;
    };
    const char* begin = text.data();
    return parse(begin, begin + comma, x) && parse(begin + comma + 1, begin + text.size(), y);
}

int trace_one_vertex(const CLI::App& app, const scene::SceneSpec& spec, const scene::PreparedScene& prepared,
                     std::uint32_t vertex, bool json) {
    const raster::DrawMesh mesh = prepared.mesh();
    if (vertex >= mesh.positions.size()) {
        return usage_error(app, "vertex " + std::to_string(vertex) + " is outside the mesh's " +
                                    std::to_string(mesh.positions.size()) + " vertices");
    }
    const raster::TraceCorner corner = raster::trace_vertex(mesh, prepared.scene, vertex);
    const scene::Sources sources = scene::find_sources(spec, scene::SourceQuery{std::nullopt, {vertex}, {}, {}});
    print_diagnostics(sources.diagnostics);
    if (json) {
        std::printf("%s\n", dump_json(trace_format::corner_json(corner, &sources.vertices[0])).c_str());
    } else {
        std::printf("vertex %u of %zu (transform and lighting, viewport, snapping in a %dx%d image):\n", vertex,
                    mesh.positions.size(), prepared.scene.width, prepared.scene.height);
        print_input_corner("", corner, sources.vertices[0]);
    }
    return k_exit_ok;
}

}  // namespace

int cmd_trace(int argc, char** argv) {
    CLI::App app{"Follow one pixel through the pipeline: the triangles that cover it, the one that wins the\n"
                 "depth test, its corners from mesh to window space, the edge functions, the weights, the\n"
                 "texels, and the colour written (docs/trace.md). Every render flag applies as in mmm render.",
                 "mmm trace"};
    std::string path_a, path_b, pixel;
    std::uint32_t vertex = 0;
    bool json = false;
    RenderFlags flags;
    app.add_option("A", path_a, "mesh to draw (t = 0); may come from --scene instead");
    app.add_option("B", path_b, "mesh to morph towards (t = 1), same face list as A");
    CLI::Option* pixel_option = app.add_option("--pixel", pixel, "the pixel X,Y (column, row; row 0 is the top of the image)");
    CLI::Option* vertex_option =
        app.add_option("--vertex", vertex, "instead of a pixel: mesh vertex N from mesh to window space")->excludes(pixel_option);
    app.add_flag("--json", json, "print the trace as JSON (docs/trace.md)");
    flags.add_to(app);
    if (const int code = parse_arguments(app, argc, argv); code >= 0) return code;
    const bool by_vertex = vertex_option->count() > 0;
    if (!by_vertex && pixel_option->count() == 0) return usage_error(app, "give --pixel X,Y (or --vertex N)");

    scene::SceneSpec spec;
    if (const int code = build_mesh_spec(app, flags, path_a, path_b, spec); code >= 0) return code;
    int x = 0, y = 0;
    if (!by_vertex) {
        if (!parse_pixel(pixel, x, y)) return usage_error(app, "--pixel wants X,Y (two whole numbers), not '" + pixel + "'");
        if (x < 0 || y < 0 || x >= spec.width || y >= spec.height) {
            return usage_error(app, "pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                                        std::to_string(spec.width) + "x" + std::to_string(spec.height) + " image");
        }
    }

    const scene::PreparedScene prepared = scene::prepare_scene(spec);
    print_diagnostics(prepared.diagnostics);
    if (!prepared.ok()) return k_exit_failed;
    if (by_vertex) return trace_one_vertex(app, spec, prepared, vertex, json);
    const raster::PixelTrace trace = raster::trace_pixel(prepared.mesh(), prepared.scene, x, y);
    const scene::Sources sources = scene::find_sources(spec, trace_format::winner_query(trace));
    print_diagnostics(sources.diagnostics);
    if (json) {
        std::printf("%s\n", dump_json(trace_json(trace, &sources)).c_str());
    } else {
        print_text(trace, sources);
    }
    return k_exit_ok;
}

}  // namespace mmm::cli
