// The scene file writer (mmm/scene/scene_writer.hpp): the keys of SCENE.md, spelled as the
// reader (scene_json.cpp) reads them, enum values from names.hpp. A key is left out only when
// leaving it out reads back as the same value (an optional not given, a default that has no
// key), so read → write → read is the identity (tests/scene/scene_roundtrip_test.cpp).
#include "mmm/scene/scene_writer.hpp"

#include <system_error>
#include <variant>

#include <nlohmann/json.hpp>

#include "mmm/scene/names.hpp"

namespace mmm::scene {

namespace {

using nlohmann::json;

template <typename... F>
struct Overloaded : F... {
    using F::operator()...;
};
// Spelled out: Clang deduces an aggregate's template arguments from its initialisers only from
// version 17.
template <typename... F>
Overloaded(F...) -> Overloaded<F...>;

json vec(glm::vec3 v) { return json::array({v.x, v.y, v.z}); }
json vec(glm::vec4 v) { return json::array({v.x, v.y, v.z, v.w}); }

/// Paths as the reader resolves them: relative to the scene file's folder.
class RelativePaths {
public:
    explicit RelativePaths(const std::filesystem::path& folder)
        : base_(std::filesystem::absolute(folder.empty() ? "." : folder, ec_).lexically_normal()) {}
    std::string operator()(const std::filesystem::path& p) const {
        const std::filesystem::path absolute = std::filesystem::absolute(p, ec_).lexically_normal();
        const std::filesystem::path r = absolute.lexically_relative(base_);
        return (r.empty() ? absolute : r).generic_string();
    }
    json list(const std::vector<std::filesystem::path>& paths) const {
        json j = json::array();
        for (const std::filesystem::path& p : paths) j.push_back((*this)(p));
        return j;
    }

private:
    mutable std::error_code ec_;  // absolute() fails only without a current folder: keep p as it is
    std::filesystem::path base_;
};

json camera_json(const CameraSpec& c) {
    json j;
    if (c.eye) j["eye"] = vec(*c.eye);
    if (c.target) j["target"] = vec(*c.target);
    j["up"] = vec(c.up);
    j["fovy"] = c.fovy_degrees;
    if (c.z_near) j["near"] = *c.z_near;
    if (c.z_far) j["far"] = *c.z_far;
    // Used only without an eye, but kept whenever it is not the default, so nothing is lost.
    if (!c.eye || c.frame_from != CameraSpec{}.frame_from) j["frame_from"] = vec(c.frame_from);
    return j;
}

/// Every field of the light: its GL_POSITION as four numbers, so no default is assumed.
json light_json(const raster::Light& l) {
    return json{{"position", vec(l.position)},
                {"eye_space", l.eye_space},
                {"ambient", vec(l.ambient)},
                {"diffuse", vec(l.diffuse)},
                {"specular", vec(l.specular)},
                {"spot_direction", vec(l.spot_direction)},
                {"spot_exponent", l.spot_exponent},
                {"spot_cutoff", l.spot_cutoff_degrees},
                {"constant_attenuation", l.constant_attenuation},
                {"linear_attenuation", l.linear_attenuation},
                {"quadratic_attenuation", l.quadratic_attenuation}};
}

/// The sampler keys only where they were given or differ from the default: a key read back is
/// "given", and a given sampler replaces a glTF file's own (TextureUnitSpec::filter_given).
json texture_json(const TextureUnitSpec& unit, const RelativePaths& relative) {
    const raster::Sampler defaults;
    json j = json::object();
    if (unit.filter_given || unit.sampler.filter != defaults.filter) j["filter"] = name_of(unit.sampler.filter);
    if (unit.wrap_given || unit.sampler.wrap_s != defaults.wrap_s || unit.sampler.wrap_t != defaults.wrap_t) {
        j["wrap_s"] = name_of(unit.sampler.wrap_s);
        j["wrap_t"] = name_of(unit.sampler.wrap_t);
    }
    if (unit.path) j["path"] = relative(*unit.path);
    return j;
}

json material_json(const MaterialOverride& m) {
    json j{{"name", m.name}};
    if (m.ambient) j["ambient"] = vec(*m.ambient);
    if (m.diffuse) j["diffuse"] = vec(*m.diffuse);
    if (m.specular) j["specular"] = vec(*m.specular);
    if (m.emission) j["emission"] = vec(*m.emission);
    if (m.shininess) j["shininess"] = *m.shininess;
    return j;
}

/// Nothing when nothing is set (the reader's default); the path may be absent, not empty.
json output_json(const OutputSpec& o, const RelativePaths& relative) {
    json j = json::object();
    if (!o.path.empty()) j["path"] = relative(o.path);
    if (o.pixel_type) j["pixel_type"] = name_of(*o.pixel_type);
    if (o.depth) j["depth"] = *o.depth;
    if (o.png_compression) j["png_compression"] = *o.png_compression;
    return j;
}

void write_keyframes(json& root, const Keyframes& k, const RelativePaths& relative) {
    root["keyframes"] = json{{"meshes", relative.list(k.meshes)},
                             {"source_fps", k.source_fps},
                             {"display_fps", k.display_fps},
                             {"frame", k.frame},
                             {"end", name_of(k.end)}};
}

/// The base is mesh_a; t is the texture dissolve's default.
void write_blend_shapes(json& root, const BlendShapes& b, const RelativePaths& relative) {
    root["mesh_a"] = relative(b.base);
    json shapes = json::object();
    if (!b.targets.empty()) shapes["targets"] = relative.list(b.targets);
    if (!b.weights.empty() || !b.targets.empty()) shapes["weights"] = b.weights;
    if (!b.named_weights.empty()) {
        json named = json::object();
        for (const auto& [name, weight] : b.named_weights) named[name] = weight;
        shapes["weights"] = std::move(named);
    }
    root["blend_shapes"] = std::move(shapes);
    root["t"] = b.t;
}

void write_md2(json& root, const Md2Keyframes& m, const RelativePaths& relative) {
    json j{{"file", relative(m.path)},
           {"source_fps", m.source_fps},
           {"display_fps", m.display_fps},
           {"frame", m.frame},
           {"end", name_of(m.end)},
           {"normals", name_of(m.normals)}};
    if (!m.animation.empty()) j["animation"] = m.animation;
    if (!m.palette.empty()) j["palette"] = relative(m.palette);
    root["md2"] = j;
}

/// An animation the file gave by index is held as "#N" and written so; the reader keeps a
/// string as it is, so it reads back as the same "#N".
void write_gltf(json& root, const GltfScene& g, const RelativePaths& relative) {
    json j{{"file", relative(g.path)}, {"display_fps", g.display_fps}, {"camera", g.use_camera}};
    if (g.scene >= 0) j["scene"] = g.scene;
    if (!g.animation.empty()) j["animation"] = g.animation;
    // frame and time are exclusive in a scene file: time, when given, decides the moment.
    if (g.time) {
        j["time"] = *g.time;
    } else {
        j["frame"] = g.frame;
    }
    if (!g.weights.empty()) j["weights"] = g.weights;
    root["gltf"] = j;
}

/// mesh_a, mesh_b and t, or the source's own key (keyframes, blend_shapes, md2, gltf).
void write_source(json& root, const AnimationSource& source, const RelativePaths& relative) {
    std::visit(Overloaded{[&](const SingleMesh& s) {
                              if (!s.path.empty()) root["mesh_a"] = relative(s.path);
                              root["t"] = s.t;
                          },
                          [&](const MorphPair& p) {
                              root["mesh_a"] = relative(p.a);
                              root["mesh_b"] = relative(p.b);
                              root["t"] = p.t;
                          },
                          [&](const Keyframes& k) { write_keyframes(root, k, relative); },
                          [&](const BlendShapes& b) { write_blend_shapes(root, b, relative); },
                          [&](const Md2Keyframes& m) { write_md2(root, m, relative); },
                          [&](const GltfScene& g) { write_gltf(root, g, relative); }},
               source);
}

void write_lighting(json& root, const SceneSpec& spec) {
    if (!spec.lights.empty()) {
        root["lights"] = json::array();
        for (const raster::Light& l : spec.lights) root["lights"].push_back(light_json(l));
    }
    root["global_ambient"] = vec(spec.global_ambient);
    root["lighting"] = spec.lighting;
    root["local_viewer"] = spec.local_viewer;
    root["two_sided"] = spec.two_sided;
    root["color_control"] = name_of(spec.color_control);
    root["color_material"] = spec.color_material;
}

}  // namespace

std::string scene_json_text(const SceneSpec& spec, const std::filesystem::path& folder) {
    const RelativePaths relative(folder);
    json root = json::object();
    write_source(root, spec.source, relative);
    // The saved scene must read the models' references where the writer's spec read them.
    if (!spec.asset_root.empty()) root["asset_root"] = relative(spec.asset_root);
    root["size"] = json::array({spec.width, spec.height});
    root["camera"] = camera_json(spec.camera);
    write_lighting(root, spec);
    root["texture0"] = texture_json(spec.texture0, relative);
    root["texture1"] = texture_json(spec.texture1, relative);
    if (spec.blend) root["blend"] = *spec.blend;
    root["background"] = vec(spec.background);
    // Only when set: the pixels never depend on it, and 0 (all cores) is the default.
    if (spec.threads != 0) root["threads"] = spec.threads;
    root["morph_texcoords"] = spec.morph_texcoords;
    root["cull_back_faces"] = spec.cull_back_faces;
    if (spec.material_sides) root["material_sides"] = true;
    root["debug_view"] = name_of(spec.debug_view);
    if (!spec.material_overrides.empty()) {
        root["materials"] = json::array();
        for (const MaterialOverride& m : spec.material_overrides) root["materials"].push_back(material_json(m));
    }
    if (json output = output_json(spec.output, relative); !output.empty()) root["output"] = std::move(output);
    // Names and paths come from files and may hold bytes that are not UTF-8, which JSON cannot
    // carry: they become U+FFFD (the scene reader then names what no longer matches) instead of
    // nlohmann throwing type_error.316 and the save aborting.
    return root.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace mmm::scene
