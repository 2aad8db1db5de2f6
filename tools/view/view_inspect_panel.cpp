// The inspector's sections of the panel (view_inspect_panel.hpp). The numbers are shown with 5
// significant digits to fit the panel; `inspect X Y FILE` writes them exactly (docs/trace.md).
#include "view_inspect_panel.hpp"

#include <cstdint>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "mmm/scene/names.hpp"

namespace mmm::view {

namespace {

constexpr ImGuiTreeNodeFlags k_open = ImGuiTreeNodeFlags_DefaultOpen;

template <typename Vec>
std::string vec_text(const Vec& v) {
    std::string text = "(";
    for (int i = 0; i < Vec::length(); ++i) {
        char number[32];
        std::snprintf(number, sizeof number, "%s%.5g", i > 0 ? ", " : "", static_cast<double>(v[i]));
        text += number;
    }
    return text + ")";
}

/// "x, y" of a point in 1/256 px, and in pixels.
std::string fixed_text(std::int32_t x, std::int32_t y) {
    char text[96];
    std::snprintf(text, sizeof text, "(%d, %d) = (%.4f, %.4f) px", x, y, x / 256.0, y / 256.0);
    return text;
}

void label_line(const char* label, const std::string& value) { ImGui::Text("%-10s %s", label, value.c_str()); }

void draw_summary(const raster::PixelTrace& t) {
    const ImVec4 colour(t.rgba8[0] / 255.0f, t.rgba8[1] / 255.0f, t.rgba8[2] / 255.0f, 1.0f);
    ImGui::ColorButton("##pixel", colour, ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoAlpha, ImVec2(14.0f, 14.0f));
    ImGui::SameLine();
    ImGui::Text("pixel (%d, %d): 8-bit (%d, %d, %d, %d)", t.x, t.y, t.rgba8[0], t.rgba8[1], t.rgba8[2], t.rgba8[3]);
    label_line("value", vec_text(t.color));
    if (t.debug_view != raster::DebugView::none) ImGui::Text("debug view %s", scene::name_of(t.debug_view));
    if (t.winner < 0) {
        ImGui::TextUnformatted("background: nothing covers the centre");
        return;
    }
    const raster::TraceCandidate& c = t.candidates[static_cast<std::size_t>(t.winner)];
    ImGui::Text("visible: %s %u, material %d", scene::name_of(c.kind), c.primitive, c.material);
}

void draw_candidates(const raster::PixelTrace& t) {
    if (!ImGui::TreeNodeEx("candidates", k_open, "candidates: %zu (boxes holding the centre)", t.candidates.size())) return;
    for (std::size_t k = 0; k < t.candidates.size(); ++k) {
        const raster::TraceCandidate& c = t.candidates[k];
        if (!c.covered) {
            ImGui::TextDisabled("[%zu] %s %u: not covered", k, scene::name_of(c.kind), c.primitive);
            continue;
        }
        // The visible one in the outline's colour (the last to pass the depth test).
        const bool visible = static_cast<int>(k) == t.winner;
        if (visible) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 1.0f, 1.0f));
        ImGui::Text("[%zu] %s %u: depth %.6g %s %.6g%s", k, scene::name_of(c.kind), c.primitive, static_cast<double>(c.depth),
                    c.passed ? "<" : ">=",
                    static_cast<double>(c.depth_before), visible ? " visible" : c.passed ? " passed" : " hidden");
        if (visible) ImGui::PopStyleColor();
    }
    ImGui::TreePop();
}

void draw_lighting(const raster::TraceCorner& c) {
    if (!c.lit) {
        label_line("unlit", vec_text(c.primary));
        return;
    }
    label_line("emit+amb", vec_text(c.lighting_base));  // emission + ambient x global ambient
    for (const raster::TraceLight& l : c.lights) {
        ImGui::Text("light %d: att %.5g spot %.5g dist %.5g", l.light, static_cast<double>(l.attenuation),
                    static_cast<double>(l.spot), static_cast<double>(l.distance));
        label_line("  amb+dif", vec_text(l.ambient_diffuse));
        label_line("  specular", vec_text(l.specular));
    }
    label_line("primary", vec_text(c.primary));
    label_line("secondary", vec_text(c.secondary));
}

void draw_input_corner(std::size_t i, const raster::TraceCorner& c) {
    if (!ImGui::TreeNodeEx(reinterpret_cast<void*>(i), 0, "corner %zu: vertex %u", i, c.vertex)) return;
    label_line("position", vec_text(c.position));
    label_line("eye", vec_text(c.eye));
    label_line("clip", vec_text(c.clip));
    char window[96];
    std::snprintf(window, sizeof window, "(%.4f, %.4f, %.6g)", c.window_x, c.image_y, c.window_z);
    label_line("window", window);
    label_line("24.8", c.outcode == 0 ? fixed_text(c.fixed_x, c.fixed_y) : "clipped (outside a clip plane)");
    draw_lighting(c);
    ImGui::TreePop();
}

void draw_corners(const raster::PixelTrace& t) {
    if (!ImGui::TreeNodeEx("corners", k_open, "the corners (mesh to window)")) return;
    for (std::size_t i = 0; i < static_cast<std::size_t>(t.winner_corner_count); ++i) draw_input_corner(i, t.winner_corners[i]);
    ImGui::TreePop();
}

void draw_rasterized(const raster::TraceCandidate& c) {
    if (!ImGui::TreeNodeEx("rasterized", 0, "as rasterized (after clipping)")) return;
    for (std::size_t i = 0; i < static_cast<std::size_t>(c.corner_count); ++i) {
        const raster::TraceRasterVertex& v = c.corners[i];
        if (v.mesh_vertex) {
            ImGui::Text("v%zu: vertex %u", i, v.vertex);
        } else {
            ImGui::Text("v%zu: clipped or relit", i);
        }
        label_line("  24.8", fixed_text(v.fixed_x, v.fixed_y));
        ImGui::Text("  z %.7g, 1/w %.5g", static_cast<double>(v.z), static_cast<double>(v.inv_w));
    }
    ImGui::TreePop();
}

void draw_weights(const raster::PixelTrace& t, const raster::TraceCandidate& c) {
    if (!ImGui::TreeNodeEx("weights", k_open, "coverage and weights")) return;
    if (c.kind == raster::TracePrimitive::line) ImGui::TextUnformatted("the diamond-exit rule makes this fragment");
    if (c.kind == raster::TracePrimitive::point) ImGui::TextUnformatted("the pixel holds the point");
    for (std::size_t i = 0; c.kind == raster::TracePrimitive::triangle && i < 3; ++i) {
        const raster::TraceEdge& e = c.edges[i];
        ImGui::Text("E%zu = %lld%s%s", i, static_cast<long long>(e.value), e.top_left ? " (top-left)" : "", e.inside ? "" : " outside");
    }
    label_line("barycent.", vec_text(glm::dvec3(t.fragment.barycentric[0], t.fragment.barycentric[1], t.fragment.barycentric[2])));
    label_line("perspect.", vec_text(glm::vec3(t.fragment.perspective[0], t.fragment.perspective[1], t.fragment.perspective[2])));
    ImGui::Text("depth %.7g", static_cast<double>(c.depth));
    ImGui::TreePop();
}

void draw_texture_unit(const raster::TraceTextureUnit& u) {
    if (!ImGui::TreeNodeEx(reinterpret_cast<void*>(static_cast<std::size_t>(u.unit)), k_open, "unit %d: texture %d, %s", u.unit, u.texture,
                           scene::name_of(u.filter))) {
        return;
    }
    if (u.filter == raster::Filter::trilinear) ImGui::Text("lambda %.5g", static_cast<double>(u.lambda));
    for (const raster::TraceLevel& level : u.levels) {
        ImGui::Text("level %d (%dx%d) x %.4g", level.level, level.width, level.height, static_cast<double>(level.weight));
        for (const raster::TraceTexel& texel : level.texels) {
            ImGui::Text("  (%d, %d) x %.4f %s", texel.i, texel.j, static_cast<double>(texel.weight), vec_text(texel.value).c_str());
        }
    }
    label_line("sample", vec_text(u.sample));
    ImGui::TreePop();
}

void draw_fragment(const raster::TraceFragment& f) {
    if (!ImGui::TreeNodeEx("fragment", k_open, "shading")) return;
    label_line("primary", vec_text(f.primary));
    label_line("secondary", vec_text(f.secondary));
    label_line("uv", vec_text(f.uv));
    for (const raster::TraceTextureUnit& u : f.textures) draw_texture_unit(u);
    if (f.textures.size() == 2) ImGui::Text("blend %.5g (texture 1's share)", static_cast<double>(f.blend));
    label_line("fragment", vec_text(f.color));
    ImGui::TreePop();
}

}  // namespace

/// Where the visible triangle was written, one line per file ("cube.obj:34 (f)").
void draw_places(const std::vector<scene::SourcePlace>& places) {
    for (const scene::SourcePlace& p : places) {
        if (p.line > 0) ImGui::Text("  written at %s:%u (%s)", p.file.c_str(), p.line, p.what.c_str());
        else ImGui::Text("  written at %s: %s", p.file.c_str(), p.what.c_str());
    }
}

void draw_trace(const raster::PixelTrace& trace, const scene::Sources& sources) {
    draw_summary(trace);
    if (trace.winner >= 0) draw_places(sources.primitive);
    draw_candidates(trace);
    if (trace.winner < 0) return;
    const raster::TraceCandidate& visible = trace.candidates[static_cast<std::size_t>(trace.winner)];
    draw_corners(trace);
    draw_rasterized(visible);
    draw_weights(trace, visible);
    draw_fragment(trace.fragment);
}

}  // namespace mmm::view
