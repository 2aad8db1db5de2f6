// Scene files: JSON → SceneSpec, strictly. Every key is known, every value has its type and
// range checked, and every complaint names the JSON path and the line and column it is on.
// nlohmann::json does the parsing; it keeps no positions, so json_text::KeyLocator re-reads the
// (already valid) text once and records where each path starts.
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "mmm/loaders/json_bounds.hpp"
#include "mmm/scene/json_positions.hpp"
#include "mmm/scene/names.hpp"
#include "mmm/scene/spec.hpp"

namespace mmm::scene {

namespace {

using nlohmann::json;

constexpr int k_max_depth = core::Limits::k_default_json_depth;  // scenes nest 4 levels
constexpr std::uintmax_t k_max_scene_bytes = 16u << 20;   // a scene is a few hundred bytes

using json_text::Position;

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string index_path(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

/// Positions under the path spelling the errors use: `lights[1].colour`.
json_text::KeyLocator locate_keys(std::string_view text) {
    return json_text::KeyLocator(text, json_text::PathSpelling{join, index_path}, k_max_depth);
}

/// Reads one scene document into a SceneSpec, collecting errors rather than stopping at the first.
class SceneReader {
public:
    SceneReader(std::string_view text, std::string file, std::filesystem::path base_dir,
                std::vector<core::Diagnostic>& diagnostics)
        : locator_(locate_keys(text)), file_(std::move(file)), base_dir_(std::move(base_dir)),
          diagnostics_(diagnostics) {}

    void read(const json& root, SceneSpec& spec, const std::vector<std::string>& ignored_keys) {
        for (const json_text::KeyLocator::Duplicate& d : locator_.duplicates()) {
            error_at(d.at, d.path + ": duplicate key (first at line " + std::to_string(d.first.line) + ", column " +
                               std::to_string(d.first.column) + ")");
        }
        if (!root.is_object()) return error("", "expected an object");
        check_keys(root, "",
                   {"mesh_a", "mesh_b", "t", "size", "camera", "lights", "global_ambient", "lighting",
                    "local_viewer", "two_sided", "color_control", "color_material", "texture0", "texture1",
                    "blend", "background", "threads", "morph_texcoords", "cull_back_faces", "material_sides", "debug_view",
                    "materials", "output", "description", "blend_shapes", "keyframes", "md2", "gltf", "asset_root"},
                   ignored_keys);
        read_morph_pair(root, spec.source);
        if (root.contains("blend_shapes") && root.contains("mesh_b"))
            error("blend_shapes", "give either mesh_b (a morph) or blend_shapes, not both");
        read_size(root, spec);
        if (root.contains("camera")) read_camera(root["camera"], "camera", spec.camera);
        if (root.contains("lights")) read_lights(root["lights"], spec.lights);
        read_color(root, "", "global_ambient", spec.global_ambient);
        read_bool(root, "", "lighting", spec.lighting);
        read_bool(root, "", "local_viewer", spec.local_viewer);
        read_bool(root, "", "two_sided", spec.two_sided);
        read_enum(root, "", "color_control", spec.color_control);
        read_bool(root, "", "color_material", spec.color_material);
        if (root.contains("texture0")) read_texture_unit(root["texture0"], "texture0", spec.texture0);
        if (root.contains("texture1")) read_texture_unit(root["texture1"], "texture1", spec.texture1);
        if (root.contains("blend")) {
            float blend = 0.0f;
            if (read_float(root, "", "blend", blend, 0.0f, 1.0f)) spec.blend = blend;
        }
        read_color(root, "", "background", spec.background);
        read_int(root, "", "threads", spec.threads, 0, 1024);
        read_bool(root, "", "morph_texcoords", spec.morph_texcoords);
        read_bool(root, "", "cull_back_faces", spec.cull_back_faces);
        read_bool(root, "", "material_sides", spec.material_sides);
        read_enum(root, "", "debug_view", spec.debug_view);
        if (root.contains("materials")) read_materials(root["materials"], spec.material_overrides);
        if (root.contains("blend_shapes")) read_blend_shapes(root["blend_shapes"], spec.source);
        if (root.contains("keyframes")) read_keyframes(root, spec.source);
        if (root.contains("md2")) read_md2(root, spec.source);
        if (root.contains("gltf")) read_gltf(root, spec.source);
        if (root.contains("output")) read_output(root["output"], spec.output);
        if (root.contains("description") && !root["description"].is_string()) error("description", "expected a string");
        read_path(root, "asset_root", spec.asset_root);
    }

private:
    json_text::KeyLocator locator_;
    std::string file_;
    std::filesystem::path base_dir_;
    std::vector<core::Diagnostic>& diagnostics_;

    void error(const std::string& path, const std::string& message) {
        error_at(locator_.find(path), path.empty() ? message : path + ": " + message);
    }
    void error_at(Position p, std::string message) {
        core::Diagnostic d;
        d.severity = core::Severity::error;
        d.code = core::DiagCode::invalid_scene;
        d.where.file = file_;
        d.where.line = p.line;
        d.where.column = p.column;
        d.message = std::move(message);
        diagnostics_.push_back(std::move(d));
    }
    /// "lights[0].direction is the zero vector", placed at the key.
    void sentence(const std::string& path, const std::string& rest) { error_at(locator_.find(path), path + " " + rest); }

    void check_keys(const json& object, const std::string& path, std::initializer_list<std::string_view> known,
                    const std::vector<std::string>& ignored = {}) {
        for (const auto& item : object.items()) {
            const std::string& key = item.key();
            bool ok = std::find(known.begin(), known.end(), key) != known.end() ||
                      std::find(ignored.begin(), ignored.end(), key) != ignored.end();
            if (!ok) error(join(path, key), "unknown key");
        }
    }

    bool number(const json& j, const std::string& path, float lo, float hi, float& out) {
        if (!j.is_number()) {
            error(path, "expected a number");
            return false;
        }
        const double v = j.get<double>();
        if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi))) {
            std::ostringstream message;
            message << "must be between " << lo << " and " << hi;
            error(path, message.str());
            return false;
        }
        out = static_cast<float>(v);
        return true;
    }

    bool read_float(const json& object, const std::string& path, const char* key, float& out, float lo, float hi) {
        if (!object.contains(key)) return false;
        return number(object[key], join(path, key), lo, hi, out);
    }

    void read_int(const json& object, const std::string& path, const char* key, int& out, int lo, int hi) {
        if (!object.contains(key)) return;
        const std::string p = join(path, key);
        const json& j = object[key];
        if (!j.is_number_integer()) return error(p, "expected an integer");
        if (j.is_number_unsigned() ? j.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)
                                   : (j.get<std::int64_t>() < lo || j.get<std::int64_t>() > hi)) {
            return error(p, "must be between " + std::to_string(lo) + " and " + std::to_string(hi));
        }
        out = j.get<int>();
    }

    void read_bool(const json& object, const std::string& path, const char* key, bool& out) {
        if (!object.contains(key)) return;
        if (!object[key].is_boolean()) return error(join(path, key), "expected true or false");
        out = object[key].get<bool>();
    }

    bool read_string(const json& object, const std::string& path, const char* key, std::string& out) {
        if (!object.contains(key)) return false;
        if (!object[key].is_string()) {
            error(join(path, key), "expected a string");
            return false;
        }
        out = object[key].get<std::string>();
        return true;
    }

    /// `s` relative to the scene's folder. A NUL byte (JSON's \u0000) would cut the name the
    /// system opens short of what the file says, so such a path is an error at `at`.
    std::filesystem::path resolve(const std::string& s, const std::string& at) {
        if (s.find('\0') != std::string::npos) {
            error(at, "the path holds a NUL byte (\\u0000), which no file name can");
            return {};
        }
        const std::filesystem::path p(s);
        return p.is_relative() ? base_dir_ / p : p;
    }

    void read_path(const json& object, const char* key, std::filesystem::path& out, const std::string& path = "") {
        std::string s;
        if (!read_string(object, path, key, s)) return;
        if (s.empty()) return error(join(path, key), "empty path");
        out = resolve(s, join(path, key));
    }

    /// A name from the enum's table (mmm/scene/names.hpp), the one the writer and the flags use.
    template <typename Enum>
    void read_enum(const json& object, const std::string& path, const char* key, Enum& out) {
        std::string s;
        if (!read_string(object, path, key, s)) return;
        if (const std::optional<Enum> value = value_of<Enum>(s)) {
            out = *value;
            return;
        }
        error(join(path, key), "unknown value '" + s + "' (expected " + name_list<Enum>() + ")");
    }

    /// An array of `min_n`..`max_n` numbers in lo..hi; the rest of `out` keeps `fill`.
    template <int N>
    bool read_numbers(const json& j, const std::string& path, std::size_t min_n, float lo, float hi,
                      glm::vec<N, float>& out) {
        if (!j.is_array() || j.size() < min_n || j.size() > static_cast<std::size_t>(N)) {
            error(path, min_n == static_cast<std::size_t>(N)
                            ? "expected an array of " + std::to_string(N) + " numbers"
                            : "expected an array of " + std::to_string(min_n) + " to " + std::to_string(N) + " numbers");
            return false;
        }
        glm::vec<N, float> v = out;
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (!number(j[i], index_path(path, i), lo, hi, v[static_cast<glm::length_t>(i)])) return false;
        }
        out = v;
        return true;
    }

    static constexpr float k_big = 1e30f;

    void read_vec3(const json& object, const std::string& path, const char* key, glm::vec3& out) {
        if (object.contains(key)) read_numbers<3>(object[key], join(path, key), 3, -k_big, k_big, out);
    }

    /// Colours: [r, g, b] or [r, g, b, a]; alpha defaults to 1. GL allows any value for light
    /// and material colours (negative lights darken); only finiteness is required.
    void read_color(const json& object, const std::string& path, const char* key, glm::vec4& out) {
        if (!object.contains(key)) return;
        glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
        if (read_numbers<4>(object[key], join(path, key), 3, -k_big, k_big, c)) out = c;
    }

    void read_size(const json& root, SceneSpec& spec) {
        if (!root.contains("size")) return;
        const json& j = root["size"];
        if (!j.is_array() || j.size() != 2 || !j[0].is_number_integer() || !j[1].is_number_integer()) {
            return error("size", "expected [width, height] in pixels");
        }
        const std::int64_t w = j[0].get<std::int64_t>(), h = j[1].get<std::int64_t>();
        if (w < 1 || h < 1 || w > 16384 || h > 16384) return error("size", "width and height must be 1 to 16384");
        static_assert(std::int64_t{16384} * 16384 <= k_max_pixels, "every size the sides allow can be drawn");
        spec.width = static_cast<int>(w);
        spec.height = static_cast<int>(h);
    }

    void read_camera(const json& j, const std::string& path, CameraSpec& camera) {
        if (!j.is_object()) return error(path, "expected an object");
        check_keys(j, path, {"eye", "target", "up", "fovy", "near", "far", "frame_from"});
        glm::vec3 v(0.0f);
        if (j.contains("eye") && read_numbers<3>(j["eye"], join(path, "eye"), 3, -k_big, k_big, v)) camera.eye = v;
        if (j.contains("target") && read_numbers<3>(j["target"], join(path, "target"), 3, -k_big, k_big, v)) camera.target = v;
        read_vec3(j, path, "up", camera.up);
        read_vec3(j, path, "frame_from", camera.frame_from);
        read_float(j, path, "fovy", camera.fovy_degrees, 0.001f, 179.0f);
        float f = 0.0f;
        if (read_float(j, path, "near", f, 1e-30f, k_big)) camera.z_near = f;
        if (read_float(j, path, "far", f, 1e-30f, k_big)) camera.z_far = f;
        if (camera.z_near && camera.z_far && !(*camera.z_near < *camera.z_far)) error(join(path, "far"), "must be greater than near");
        check_view(j, path, camera);
    }

    /// A camera gluLookAt cannot orient: zero up or frame_from, eye on target, up parallel to
    /// the view direction. (With an eye but no target the target is the mesh's centre, which
    /// load_assets checks.)
    void check_view(const json& j, const std::string& path, const CameraSpec& camera) {
        if (j.contains("up") && camera.up == glm::vec3(0.0f)) return sentence(join(path, "up"), "is the zero vector");
        if (j.contains("frame_from") && camera.frame_from == glm::vec3(0.0f)) {
            return sentence(join(path, "frame_from"), "is the zero vector");
        }
        glm::vec3 view(0.0f);
        std::string from;
        if (camera.eye && camera.target) {
            if (*camera.eye == *camera.target) return sentence(join(path, "target"), "equals " + join(path, "eye"));
            view = *camera.target - *camera.eye;
            from = join(path, "eye") + " → " + join(path, "target");
        } else if (!camera.eye) {
            view = -camera.frame_from;
            from = "from " + join(path, "frame_from");
        } else {
            return;
        }
        if (!vectors_parallel(camera.up, view)) return;
        if (j.contains("up")) return sentence(join(path, "up"), "is parallel to the view direction (" + from + ")");
        error(path, "the default up [0, 1, 0] is parallel to the view direction (" + from + "); give " + join(path, "up"));
    }

    void read_lights(const json& j, std::vector<raster::Light>& lights) {
        if (!j.is_array()) return error("lights", "expected an array of lights");
        lights.clear();
        for (std::size_t i = 0; i < j.size(); ++i) lights.push_back(read_light(j[i], index_path("lights", i)));
    }

    raster::Light read_light(const json& j, const std::string& path) {
        raster::Light light;  // white diffuse and specular, black ambient, world space
        light.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        light.diffuse = light.specular = glm::vec4(1.0f);
        if (!j.is_object()) {
            error(path, "expected an object");
            return light;
        }
        check_keys(j, path,
                   {"direction", "position", "eye_space", "ambient", "diffuse", "specular", "spot_direction",
                    "spot_exponent", "spot_cutoff", "constant_attenuation", "linear_attenuation",
                    "quadratic_attenuation"});
        if (j.contains("direction") && j.contains("position")) error(join(path, "position"), "give direction or position, not both");
        glm::vec3 v(0.0f);
        if (j.contains("direction") && read_numbers<3>(j["direction"], join(path, "direction"), 3, -k_big, k_big, v)) {
            light.position = glm::vec4(v, 0.0f);
            if (v == glm::vec3(0.0f)) sentence(join(path, "direction"), "is the zero vector");
        }
        if (j.contains("position")) {
            glm::vec4 p(0.0f, 0.0f, 0.0f, 1.0f);  // [x, y, z] is a point light; [x, y, z, w] as GL_POSITION
            if (read_numbers<4>(j["position"], join(path, "position"), 3, -k_big, k_big, p)) light.position = p;
            if (p == glm::vec4(0.0f)) sentence(join(path, "position"), "is a direction (w = 0) of zero length");
        }
        read_bool(j, path, "eye_space", light.eye_space);
        read_color(j, path, "ambient", light.ambient);
        read_color(j, path, "diffuse", light.diffuse);
        read_color(j, path, "specular", light.specular);
        read_vec3(j, path, "spot_direction", light.spot_direction);
        read_float(j, path, "spot_exponent", light.spot_exponent, 0.0f, 128.0f);  // GL 1.5 table 2.10
        if (j.contains("spot_cutoff")) {
            float cutoff = 0.0f;
            if (number(j["spot_cutoff"], join(path, "spot_cutoff"), 0.0f, 180.0f, cutoff)) {
                if (cutoff > 90.0f && cutoff != 180.0f) error(join(path, "spot_cutoff"), "must be 0 to 90, or 180 (GL)");
                else light.spot_cutoff_degrees = cutoff;
            }
        }
        read_float(j, path, "constant_attenuation", light.constant_attenuation, 0.0f, k_big);
        read_float(j, path, "linear_attenuation", light.linear_attenuation, 0.0f, k_big);
        read_float(j, path, "quadratic_attenuation", light.quadratic_attenuation, 0.0f, k_big);
        return light;
    }

    void read_texture_unit(const json& j, const std::string& path, TextureUnitSpec& unit) {
        if (j.is_string()) {
            unit.path = resolve(j.get<std::string>(), path);
            return;
        }
        if (!j.is_object()) return error(path, "expected a file name or an object");
        check_keys(j, path, {"path", "filter", "wrap", "wrap_s", "wrap_t"});
        std::filesystem::path p;
        read_path(j, "path", p, path);
        if (!p.empty()) unit.path = p;
        read_enum(j, path, "filter", unit.sampler.filter);
        unit.filter_given = unit.filter_given || j.contains("filter");
        unit.wrap_given = unit.wrap_given || j.contains("wrap") || j.contains("wrap_s") || j.contains("wrap_t");
        read_enum(j, path, "wrap", unit.sampler.wrap_s);
        unit.sampler.wrap_t = unit.sampler.wrap_s;
        read_enum(j, path, "wrap_s", unit.sampler.wrap_s);
        read_enum(j, path, "wrap_t", unit.sampler.wrap_t);
    }

    /// mesh_a, mesh_b and t, each laid over the source the spec had (see set_mesh_a).
    void read_morph_pair(const json& root, AnimationSource& source) {
        std::filesystem::path a, b;
        read_path(root, "mesh_a", a);
        read_path(root, "mesh_b", b);
        if (!a.empty()) set_mesh_a(source, a);
        if (!b.empty()) set_mesh_b(source, b);
        if (float t = 0.0f; read_float(root, "", "t", t, -1e6f, 1e6f)) set_t(source, t);
    }

    /// "blend_shapes": {"targets": [paths], "weights": [numbers]}, one weight per target; or,
    /// without targets, the base file's own shapes: "weights" by the file's order, an object of
    /// shape names and weights, or absent (the file's weights). The base is the first mesh
    /// (mesh_a); t stays the dissolve's default. The file's shape count and names are checked
    /// when it is read.
    void read_blend_shapes(const json& j, AnimationSource& source) {
        const std::string path = "blend_shapes";
        if (!j.is_object()) return error(path, "expected an object with targets and weights");
        check_keys(j, path, {"targets", "weights"});
        const std::size_t errors_before = diagnostics_.size();
        BlendShapes shapes{first_mesh(source), {}, {}, source_t(source), {}};
        if (!j.contains("targets")) {
            if (j.contains("weights")) read_file_shape_weights(j["weights"], join(path, "weights"), shapes);
            if (diagnostics_.size() == errors_before) source = std::move(shapes);
            return;
        }
        if (!j["targets"].is_array() || j["targets"].empty())
            return error(join(path, "targets"), "expected a non-empty array of mesh paths");
        if (!j.contains("weights") || !j["weights"].is_array())
            return error(join(path, "weights"), "expected an array of numbers");
        const json& targets = j["targets"];
        const json& weights = j["weights"];
        if (weights.size() != targets.size())
            return error(join(path, "weights"), std::to_string(weights.size()) + " weights for " +
                                                    std::to_string(targets.size()) + " targets: give one weight per target");
        for (std::size_t i = 0; i < targets.size(); ++i) {
            const std::string at = index_path(join(path, "targets"), i);
            if (!targets[i].is_string() || targets[i].get<std::string>().empty()) {
                error(at, "expected a mesh path");
                continue;
            }
            shapes.targets.push_back(resolve(targets[i].get<std::string>(), at));
        }
        read_weight_list(weights, join(path, "weights"), shapes.weights);
        if (diagnostics_.size() == errors_before) source = std::move(shapes);
    }

    /// A blend-shape weight: a finite number within ±1e6.
    bool read_weight(const json& w, const std::string& at, float& out) {
        if (!w.is_number() || !std::isfinite(w.get<double>()) || std::fabs(w.get<double>()) > 1e6) {
            error(at, "expected a finite number");
            return false;
        }
        out = static_cast<float>(w.get<double>());
        return true;
    }

    void read_weight_list(const json& weights, const std::string& path, std::vector<float>& out) {
        for (std::size_t i = 0; i < weights.size(); ++i) {
            if (float w = 0.0f; read_weight(weights[i], index_path(path, i), w)) out.push_back(w);
        }
    }

    /// The weights of the file's own shapes: an array (the file's order) or an object (names).
    void read_file_shape_weights(const json& weights, const std::string& path, BlendShapes& shapes) {
        if (weights.is_array()) return read_weight_list(weights, path, shapes.weights);
        if (!weights.is_object())
            return error(path, "expected an array of numbers (the file's shapes in order) or an object of shape names and numbers");
        for (const auto& [name, value] : weights.items()) {
            if (float w = 0.0f; read_weight(value, join(path, name), w)) shapes.named_weights.emplace_back(name, w);
        }
    }

    /// "keyframes": {"meshes": [paths], "source_fps": S, "display_fps": D, "frame": f, "end":
    /// "clamp" | "loop"}. The keys and t come from the frame, so mesh_a, mesh_b, t and
    /// blend_shapes, which would say the same thing a second way, are refused beside it.
    void read_keyframes(const json& root, AnimationSource& source) {
        const std::string path = "keyframes";
        const json& j = root["keyframes"];
        if (!j.is_object()) return error(path, "expected an object with meshes, source_fps and display_fps");
        const std::size_t errors_before = diagnostics_.size();
        for (const char* key : {"mesh_a", "mesh_b", "t"}) {
            if (root.contains(key)) error(key, "not allowed with keyframes (keyframes.meshes and frame choose the keys and t)");
        }
        if (root.contains("blend_shapes")) error("blend_shapes", "give either keyframes or blend_shapes, not both");
        check_keys(j, path, {"meshes", "source_fps", "display_fps", "frame", "end"});
        Keyframes keyframes;
        read_keyframe_meshes(j, path, keyframes.meshes);
        read_rate(j, path, "source_fps", keyframes.source_fps);
        read_rate(j, path, "display_fps", keyframes.display_fps);
        int frame = 0;
        read_int(j, path, "frame", frame, -k_max_frame, k_max_frame);
        keyframes.frame = frame;
        read_enum(j, path, "end", keyframes.end);
        if (diagnostics_.size() != errors_before) return;
        source = std::move(keyframes);
    }

    /// "md2": {"file": path, "animation": name, "source_fps": S, "display_fps": D, "frame": f,
    /// "end": "clamp" | "loop", "normals": "table" | "area_weighted", "palette": path}: the model's own frames
    /// are the keys, so the other ways of naming meshes and t are refused beside it.
    void read_md2(const json& root, AnimationSource& source) {
        const std::string path = "md2";
        const json& j = root["md2"];
        if (!j.is_object()) return error(path, "expected an object with file");
        const std::size_t errors_before = diagnostics_.size();
        for (const char* key : {"mesh_a", "mesh_b", "t"}) {
            if (root.contains(key)) error(key, "not allowed with md2 (md2.file and frame choose the keys and t)");
        }
        for (const char* key : {"blend_shapes", "keyframes"}) {
            if (root.contains(key)) error(key, std::string("give either md2 or ") + key + ", not both");
        }
        check_keys(j, path, {"file", "animation", "source_fps", "display_fps", "frame", "end", "normals", "palette"});
        Md2Keyframes md2;
        if (!j.contains("file")) error(path, "file is required (an MD2 model path)");
        read_path(j, "file", md2.path, path);
        read_string(j, path, "animation", md2.animation);
        if (j.contains("source_fps")) read_rate(j, path, "source_fps", md2.source_fps);
        if (j.contains("display_fps")) read_rate(j, path, "display_fps", md2.display_fps);
        int frame = 0;
        read_int(j, path, "frame", frame, -k_max_frame, k_max_frame);
        md2.frame = frame;
        read_enum(j, path, "end", md2.end);
        read_enum(j, path, "normals", md2.normals);
        read_path(j, "palette", md2.palette, path);
        if (diagnostics_.size() != errors_before) return;
        source = std::move(md2);
    }

    /// "gltf": {"file": path, "scene": i, "animation": name or index, "frame": f, "display_fps": D,
    /// "time": seconds, "weights": [w...], "camera": bool}: the file says what is drawn and how
    /// it moves, so the other sources are refused beside it.
    void read_gltf(const json& root, AnimationSource& source) {
        const std::string path = "gltf";
        const json& j = root["gltf"];
        if (!j.is_object()) return error(path, "expected an object with file");
        const std::size_t errors_before = diagnostics_.size();
        for (const char* key : {"mesh_a", "mesh_b", "t"}) {
            if (root.contains(key)) error(key, "not allowed with gltf (gltf.file and its animation say what is drawn)");
        }
        for (const char* key : {"blend_shapes", "keyframes", "md2"}) {
            if (root.contains(key)) error(key, std::string("give either gltf or ") + key + ", not both");
        }
        check_keys(j, path, {"file", "scene", "animation", "frame", "display_fps", "time", "weights", "camera"});
        GltfScene gltf;
        if (!j.contains("file")) error(path, "file is required (a .gltf or .glb path)");
        read_path(j, "file", gltf.path, path);
        int scene = -1;
        read_int(j, path, "scene", scene, 0, 1000000);
        gltf.scene = scene;
        if (j.contains("animation")) read_gltf_animation(j["animation"], join(path, "animation"), gltf);
        int frame = 0;
        read_int(j, path, "frame", frame, 0, k_max_frame);
        gltf.frame = frame;
        if (j.contains("display_fps")) read_rate(j, path, "display_fps", gltf.display_fps);
        float time = 0.0f;
        if (read_float(j, path, "time", time, 0.0f, 1e6f)) gltf.time = j["time"].get<double>();
        if (j.contains("time") && j.contains("frame")) error(join(path, "time"), "give either frame or time, not both");
        if (j.contains("weights")) read_weights(j["weights"], join(path, "weights"), gltf.weights);
        read_bool(j, path, "camera", gltf.use_camera);
        if (diagnostics_.size() != errors_before) return;
        source = std::move(gltf);
    }

    void read_gltf_animation(const json& j, const std::string& at, GltfScene& gltf) {
        if (j.is_string() && !j.get<std::string>().empty()) {
            gltf.animation = j.get<std::string>();
        } else if (j.is_number_integer() && j.get<std::int64_t>() >= 0 && j.get<std::int64_t>() <= 1000000) {
            gltf.animation = "#" + std::to_string(j.get<std::int64_t>());
        } else {
            error(at, "expected an animation name or index");
        }
    }

    void read_weights(const json& j, const std::string& at, std::vector<float>& weights) {
        if (!j.is_array() || j.empty()) return error(at, "expected a non-empty array of numbers");
        for (std::size_t i = 0; i < j.size(); ++i) {
            if (!j[i].is_number() || !std::isfinite(j[i].get<double>()) || std::fabs(j[i].get<double>()) > 1e6) {
                error(index_path(at, i), "expected a finite number");
                continue;
            }
            weights.push_back(static_cast<float>(j[i].get<double>()));
        }
    }

    static constexpr int k_max_frame = 1000000000;  // a billion frames: 193 days at 60 FPS

    void read_keyframe_meshes(const json& j, const std::string& path, std::vector<std::filesystem::path>& meshes) {
        const std::string at = join(path, "meshes");
        if (!j.contains("meshes")) return error(path, "meshes is required (at least 2 mesh paths)");
        const json& list = j["meshes"];
        if (!list.is_array() || list.size() < 2) return error(at, "expected an array of at least 2 mesh paths");
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (!list[i].is_string() || list[i].get<std::string>().empty()) {
                error(index_path(at, i), "expected a mesh path");
                continue;
            }
            meshes.push_back(resolve(list[i].get<std::string>(), index_path(at, i)));
        }
    }

    /// A frame rate: required, 0.001..10000 per second (the range of `mmm sequence`'s flags).
    void read_rate(const json& j, const std::string& path, const char* key, double& out) {
        if (!j.contains(key)) return error(path, std::string(key) + " is required (frames per second)");
        float rate = 0.0f;
        if (number(j[key], join(path, key), 0.001f, 10000.0f, rate)) out = j[key].get<double>();
    }

    void read_materials(const json& j, std::vector<MaterialOverride>& overrides) {
        if (!j.is_array()) return error("materials", "expected an array of material overrides");
        overrides.clear();
        for (std::size_t i = 0; i < j.size(); ++i) {
            const std::string path = index_path("materials", i);
            const json& m = j[i];
            if (!m.is_object()) {
                error(path, "expected an object");
                continue;
            }
            check_keys(m, path, {"name", "ambient", "diffuse", "specular", "emission", "shininess"});
            MaterialOverride o;
            read_string(m, path, "name", o.name);
            glm::vec4 c(0.0f);
            auto color = [&](const char* key, std::optional<glm::vec4>& out) {
                c = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
                if (m.contains(key) && read_numbers<4>(m[key], join(path, key), 3, -k_big, k_big, c)) out = c;
            };
            color("ambient", o.ambient);
            color("diffuse", o.diffuse);
            color("specular", o.specular);
            color("emission", o.emission);
            float s = 0.0f;
            if (read_float(m, path, "shininess", s, 0.0f, 128.0f)) o.shininess = s;
            overrides.push_back(o);
        }
    }

    void read_output(const json& j, OutputSpec& output) {
        if (j.is_string()) {
            output.path = resolve(j.get<std::string>(), "output");
            return;
        }
        if (!j.is_object()) return error("output", "expected a file name or an object");
        check_keys(j, "output", {"path", "pixel_type", "depth", "png_compression"});
        read_path(j, "path", output.path, "output");
        if (j.contains("pixel_type")) {
            core::PixelType type = core::PixelType::uint8;
            const std::size_t before = diagnostics_.size();
            read_enum(j, "output", "pixel_type", type);
            if (diagnostics_.size() == before) output.pixel_type = type;
        }
        if (j.contains("depth")) {
            bool depth = false;
            read_bool(j, "output", "depth", depth);
            if (j["depth"].is_boolean()) output.depth = depth;
        }
        if (j.contains("png_compression")) {
            int level = -1;
            const std::size_t before = diagnostics_.size();
            read_int(j, "output", "png_compression", level, 0, 9);
            if (diagnostics_.size() == before) output.png_compression = level;
        }
    }
};

core::Diagnostic file_error(core::DiagCode code, const std::string& file, Position at, std::string message) {
    core::Diagnostic d;
    d.severity = core::Severity::error;
    d.code = code;
    d.where = core::SourceLoc{file, at.line, at.column};
    d.message = std::move(message);
    return d;
}

/// "[json.exception.out_of_range.406] number overflow parsing '1e999'" → an error at the literal.
core::Diagnostic number_overflow(std::string_view text, const std::string& file, std::string what) {
    Position at;
    const std::size_t open = what.find(" '"), close = what.rfind('\'');
    if (open != std::string::npos && close > open + 2) {
        const std::string literal = what.substr(open + 2, close - open - 2);
        const std::size_t offset = text.find(literal);
        if (offset != std::string_view::npos) at = core::position_in_text(text, offset);
    }
    if (auto colon = what.find("] "); colon != std::string::npos) what = what.substr(colon + 2);
    return file_error(core::DiagCode::invalid_scene, file, at, "invalid JSON: " + what);
}

}  // namespace

// Here rather than in scene.cpp: the reader uses them, and its fuzz target links only this file.
std::string input_file_problem(const std::filesystem::path& path) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (!std::filesystem::exists(status)) return "not found";
    if (std::filesystem::is_directory(status)) return "is a directory";
    if (!std::filesystem::is_regular_file(status)) return "is not a regular file";
    return {};
}

bool vectors_parallel(glm::vec3 a, glm::vec3 b) {
    // |a × b| = |a| |b| sin(angle); double, so the squares of large coordinates do not overflow.
    const glm::dvec3 da(a), db(b);
    const glm::dvec3 c = glm::cross(da, db);
    return glm::dot(c, c) <= 1e-12 * glm::dot(da, da) * glm::dot(db, db);
}

SceneSpecResult parse_scene_json(std::string_view text, const std::string& file_name,
                                 const std::filesystem::path& base_dir, const SceneSpec& base,
                                 const std::vector<std::string>& ignored_keys) {
    SceneSpecResult result;
    result.spec = base;
    // Checked before parsing, so that no recursive step (ours or a library's) sees absurd depth
    // and the tree stays in proportion to the text.
    if (auto bound = loaders::check_json_bounds(text, file_name)) {
        result.diagnostics.push_back(std::move(*bound));
        return result;
    }
    json root;
    try {
        root = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        // nlohmann's message starts "[json.exception.parse_error.101] parse error at line 3,
        // column 5: "; we give the place our way and keep only the explanation after it.
        std::string what = e.what();
        if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
        result.diagnostics.push_back(file_error(core::DiagCode::invalid_scene, file_name,
                                                core::position_in_text(text, offset), "invalid JSON: " + what));
        return result;
    } catch (const json::out_of_range& e) {
        // A number beyond double ("1e999"): nlohmann throws out_of_range.406 with the literal in
        // the message but no offset; the first occurrence of the literal is the place.
        result.diagnostics.push_back(number_overflow(text, file_name, e.what()));
        return result;
    }
    SceneReader reader(text, file_name, base_dir, result.diagnostics);
    reader.read(root, result.spec, ignored_keys);
    return result;
}

SceneSpecResult load_scene_json(const std::filesystem::path& path, const SceneSpec& base,
                                const std::vector<std::string>& ignored_keys) {
    const std::string name = path.string();
    if (const std::string problem = input_file_problem(path); !problem.empty() && problem != "not found") {
        SceneSpecResult result;
        result.spec = base;
        result.diagnostics.push_back(file_error(core::DiagCode::file_unreadable, name, {}, problem));
        return result;
    }
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    std::ifstream in(path, std::ios::binary);
    if (ec || !in) {
        SceneSpecResult result;
        result.spec = base;
        result.diagnostics.push_back(file_error(core::DiagCode::file_unreadable, name, {}, "cannot open scene file"));
        return result;
    }
    if (size > k_max_scene_bytes) {
        SceneSpecResult result;
        result.spec = base;
        result.diagnostics.push_back(file_error(core::DiagCode::too_large, name, {},
                                                "scene file is larger than 16 MiB"));
        return result;
    }
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), static_cast<std::streamsize>(size));
    text.resize(static_cast<std::size_t>(in.gcount()));
    return parse_scene_json(text, name, path.parent_path(), base, ignored_keys);
}

}  // namespace mmm::scene
