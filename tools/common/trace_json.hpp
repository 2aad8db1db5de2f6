#pragma once
// The JSON of a pixel trace (raster::PixelTrace, mmm/raster/trace.hpp): one schema for
// `mmm trace --json` and Python's mmm.trace(), documented in docs/trace.md. Header-only, so
// the Python module uses it without linking the command-line flags.
#include <nlohmann/json.hpp>

#include "mmm/raster/trace.hpp"
#include "mmm/scene/names.hpp"
#include "mmm/scene/sources.hpp"

namespace mmm::cli::trace_format {

using Json = nlohmann::ordered_json;

template <typename Vec>
Json vec_json(const Vec& v) {
    Json j = Json::array();
    for (int i = 0; i < Vec::length(); ++i) j.push_back(v[i]);
    return j;
}

/// Places in the model files (scene::find_sources): [{"file", "line" (null: not a text line), "what"}].
inline Json places_json(const std::vector<scene::SourcePlace>& places) {
    Json j = Json::array();
    for (const scene::SourcePlace& p : places)
        j.push_back(Json{{"file", p.file}, {"line", p.line > 0 ? Json(p.line) : Json(nullptr)}, {"what", p.what}});
    return j;
}

/// `sources`: the corner's places in the files, or null when they were not looked up.
inline Json corner_json(const raster::TraceCorner& c, const std::vector<scene::SourcePlace>* sources = nullptr) {
    Json j;
    j["vertex"] = c.vertex;
    if (sources != nullptr) j["sources"] = places_json(*sources);
    j["position"] = vec_json(c.position);
    j["normal"] = c.has_normal ? vec_json(c.normal) : Json(nullptr);
    j["texcoord"] = c.has_texcoord ? vec_json(c.texcoord) : Json(nullptr);
    j["color"] = c.has_color ? vec_json(c.color) : Json(nullptr);
    j["eye"] = vec_json(c.eye);
    j["normal_eye"] = vec_json(c.normal_eye);
    j["clip"] = vec_json(c.clip);
    j["outcode"] = c.outcode;
    j["ndc"] = vec_json(c.ndc);
    j["window"] = {c.window_x, c.image_y, c.window_z};
    j["snapped"] = c.outcode == 0 ? Json{{"x", c.fixed_x}, {"y", c.fixed_y}, {"z", c.z}, {"inv_w", c.inv_w}} : Json(nullptr);
    j["primary"] = vec_json(c.primary);
    j["secondary"] = vec_json(c.secondary);
    if (!c.lit) {
        j["lighting"] = nullptr;
        return j;
    }
    Json lights = Json::array();
    for (const raster::TraceLight& l : c.lights) {
        lights.push_back({{"light", l.light}, {"to_light", vec_json(l.to_light)}, {"distance", l.distance},
                          {"attenuation", l.attenuation}, {"spot", l.spot},
                          {"ambient_diffuse", vec_json(l.ambient_diffuse)}, {"specular", vec_json(l.specular)}});
    }
    j["lighting"] = {{"base", vec_json(c.lighting_base)}, {"lights", std::move(lights)}};
    return j;
}

inline Json raster_vertex_json(const raster::TraceRasterVertex& v) {
    Json j;
    j["vertex"] = v.mesh_vertex ? Json(v.vertex) : Json(nullptr);
    j["x"] = v.fixed_x;
    j["y"] = v.fixed_y;
    j["z"] = v.z;
    j["inv_w"] = v.inv_w;
    j["clip"] = vec_json(v.clip);
    j["primary"] = vec_json(v.primary);
    j["secondary"] = vec_json(v.secondary);
    j["uv"] = vec_json(v.uv);
    j["normal_eye"] = vec_json(v.normal_eye);
    return j;
}

/// "kind" and the primitive's index under its kind's name: "triangle": 12, "line": 3, "point": 0.
inline Json candidate_json(const raster::TraceCandidate& c) {
    Json j;
    j["kind"] = scene::name_of(c.kind);
    j[scene::name_of(c.kind)] = c.primitive;
    j["material"] = c.material;
    j["corners"] = Json::array();
    for (int i = 0; i < c.corner_count; ++i)
        j["corners"].push_back(raster_vertex_json(c.corners[static_cast<std::size_t>(i)]));
    if (c.kind == raster::TracePrimitive::triangle) {
        j["doubled_area"] = c.doubled_area;
        j["edges"] = Json::array();
        for (const raster::TraceEdge& e : c.edges)
            j["edges"].push_back({{"value", e.value}, {"top_left", e.top_left}, {"inside", e.inside}});
    }
    j["covered"] = c.covered;
    j["depth"] = c.covered ? Json(c.depth) : Json(nullptr);
    j["depth_before"] = c.depth_before;
    j["passed"] = c.passed;
    return j;
}

inline Json texture_json(const raster::TraceTextureUnit& u) {
    Json j;
    j["unit"] = u.unit;
    j["texture"] = u.texture;
    j["filter"] = scene::name_of(u.filter);
    j["lambda"] = u.lambda;
    j["levels"] = Json::array();
    for (const raster::TraceLevel& level : u.levels) {
        Json l;
        l["level"] = level.level;
        l["size"] = {level.width, level.height};
        l["weight"] = level.weight;
        l["texels"] = Json::array();
        for (const raster::TraceTexel& t : level.texels)
            l["texels"].push_back({{"i", t.i}, {"j", t.j}, {"weight", t.weight}, {"value", vec_json(t.value)}});
        j["levels"].push_back(std::move(l));
    }
    j["sample"] = vec_json(u.sample);
    return j;
}

inline Json fragment_json(const raster::TraceFragment& f) {
    Json j;
    j["barycentric"] = f.barycentric;
    j["perspective"] = f.perspective;
    j["primary"] = vec_json(f.primary);
    j["secondary"] = vec_json(f.secondary);
    j["uv"] = vec_json(f.uv);
    j["textures"] = Json::array();
    for (const raster::TraceTextureUnit& u : f.textures) j["textures"].push_back(texture_json(u));
    j["blend"] = f.blend;
    j["color"] = vec_json(f.color);
    return j;
}

/// What to look up in the files for a trace: the visible primitive and its corners.
inline scene::SourceQuery winner_query(const raster::PixelTrace& t) {
    scene::SourceQuery q;
    if (t.winner < 0) return q;
    const raster::TraceCandidate& c = t.candidates[static_cast<std::size_t>(t.winner)];
    if (c.kind == raster::TracePrimitive::triangle) q.triangle = c.primitive;
    if (c.kind == raster::TracePrimitive::line) q.line = c.primitive;
    if (c.kind == raster::TracePrimitive::point) q.point = c.primitive;
    for (int i = 0; i < t.winner_corner_count; ++i) q.vertices.push_back(t.winner_corners[static_cast<std::size_t>(i)].vertex);
    return q;
}

/// The object `mmm trace --json` prints and mmm.trace() returns (docs/trace.md, "JSON schema").
/// `sources`: scene::find_sources of winner_query(t), or null to leave the places out.
inline Json trace_json(const raster::PixelTrace& t, const scene::Sources* sources = nullptr) {
    Json j;
    j["pixel"] = {t.x, t.y};
    j["size"] = {t.width, t.height};
    j["centre"] = {t.centre_x, t.centre_y};
    j["debug_view"] = scene::name_of(t.debug_view);
    j["candidates"] = Json::array();
    for (const raster::TraceCandidate& c : t.candidates) j["candidates"].push_back(candidate_json(c));
    j["winner"] = t.winner >= 0 ? Json(t.winner) : Json(nullptr);
    if (t.winner >= 0) {
        const raster::TraceCandidate& c = t.candidates[static_cast<std::size_t>(t.winner)];
        const std::string kind = scene::name_of(c.kind);
        j["kind"] = kind;
        j[kind] = c.primitive;
        if (sources != nullptr) j[kind + "_sources"] = places_json(sources->primitive);
        j["input_corners"] = Json::array();
        for (std::size_t i = 0; i < static_cast<std::size_t>(t.winner_corner_count); ++i) {
            const bool known = sources != nullptr && i < sources->vertices.size();
            j["input_corners"].push_back(corner_json(t.winner_corners[i], known ? &sources->vertices[i] : nullptr));
        }
        j["fragment"] = fragment_json(t.fragment);
    }
    j["coverage_count"] = t.coverage_count;
    j["color"] = vec_json(t.color);
    j["rgba8"] = t.rgba8;
    return j;
}

}  // namespace mmm::cli::trace_format
