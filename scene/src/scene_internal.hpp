#pragma once
// Internal to mmm::scene: the helpers scene.cpp and gltf_source.cpp share (diagnostics,
// textures, materials, lights, camera checks). Not installed.
#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mmm/imageio/imageio.hpp"
#include "mmm/scene/scene.hpp"

namespace mmm::scene::detail {

core::Diagnostic make_error(core::DiagCode code, const std::string& file, std::string message);
core::Diagnostic make_warning(core::DiagCode code, const std::string& file, std::string message);
void append(std::vector<core::Diagnostic>& to, const std::vector<core::Diagnostic>& from);
std::string lower_extension(const std::filesystem::path& path);
/// A camera gluLookAt/gluPerspective cannot build: "" when it is fine.
std::string camera_problem(const raster::Camera& camera);
bool file_exists(const std::filesystem::path& path);
raster::Texture texture_from_image(const core::Image& image);
/// The texture of what read_texture / decode_texture read: its 8-bit bytes taken (moved out of
/// `image`), else texture_from_image of its floats.
raster::Texture texture_from_read(imageio::ImageResult& image);
/// The overrides whose name is "" or `name`, in order, written into `m`.
void apply_overrides(const std::vector<MaterialOverride>& overrides, const std::string& name, raster::Material& m);
bool needs_sampler_mipmaps(const SceneSpec& spec);
/// A texture a source's reader painted itself (an MDL skin with its palette): the materials'
/// map_Kd names it by `key`.
struct PaintedImage {
    std::string key;
    core::Image image;
};
/// The spec's lights, or GL_LIGHT0's defaults when it has none.
void fill_lights(const SceneSpec& spec, raster::Scene& scene);

/// Loads each texture file once and hands out its index in Scene::textures. A missing file named
/// by an MTL is a warning and becomes a 1×1 white texture (what GL_MODULATE with "no texture"
/// looks like); a missing file the user named explicitly is an error.
class TextureTable {
public:
    TextureTable(raster::Scene& scene, std::vector<core::Diagnostic>& diagnostics, bool mipmaps,
                 const core::Limits& limits)
        : scene_(scene), diagnostics_(diagnostics), mipmaps_(mipmaps), limits_(limits) {}

    int index_of(const std::filesystem::path& path, bool named_by_user, const std::string& named_in) {
        const std::string key = path.generic_string();
        if (auto it = indices_.find(key); it != indices_.end()) return it->second;
        const int index = load(path, named_by_user, named_in);
        indices_.emplace(key, index);
        return index;
    }

    /// An image a reader painted itself (an MDL's skin with its palette), known by `key`: a
    /// texture path equal to `key` samples it.
    void preload(const std::string& key, const core::Image& image) { indices_.emplace(key, add(texture_from_image(image))); }

    /// An image held in memory (a glTF file's embedded image), known by `key` (e.g. "images[2]").
    /// A format that cannot be decoded from memory is a warning and samples as white; a corrupt
    /// image is an error.
    int index_of_bytes(const std::string& key, std::string_view bytes, const std::string& named_in) {
        if (auto it = indices_.find(key); it != indices_.end()) return it->second;
        imageio::ImageResult image = imageio::decode_texture(bytes, named_in, limits_);
        for (core::Diagnostic& d : image.diagnostics) d.message = key + ": " + d.message;
        int index = -1;
        if (!image.ok() && image.diagnostics.size() == 1 && image.diagnostics[0].code == core::DiagCode::format_unavailable) {
            image.diagnostics[0].severity = core::Severity::warning;
            image.diagnostics[0].message += ": sampled as white";
            index = white();
        } else if (image.ok()) {
            index = add(texture_from_read(image));
        }
        append(diagnostics_, image.diagnostics);
        indices_.emplace(key, index);
        return index;
    }

private:
    raster::Scene& scene_;
    std::vector<core::Diagnostic>& diagnostics_;
    bool mipmaps_;
    core::Limits limits_;
    std::map<std::string, int> indices_;
    int white_ = -1;

    int add(raster::Texture texture) {
        if (mipmaps_) raster::prepare_mipmaps(texture);
        scene_.textures.push_back(std::make_shared<const raster::Texture>(std::move(texture)));
        return static_cast<int>(scene_.textures.size()) - 1;
    }

    int white() {
        if (white_ < 0) {
            raster::Texture texture;
            texture.width = texture.height = 1;
            texture.texels.assign(1, glm::vec4(1.0f));
            white_ = add(std::move(texture));
        }
        return white_;
    }

    int load(const std::filesystem::path& path, bool named_by_user, const std::string& named_in) {
        if (!file_exists(path)) {
            if (named_by_user) {
                diagnostics_.push_back(make_error(core::DiagCode::file_unreadable, path.string(),
                                                  "cannot open texture file"));
                return -1;
            }
            if (!already_warned(path)) {
                diagnostics_.push_back(make_warning(core::DiagCode::texture_missing, named_in,
                                                    "texture '" + path.string() + "' not found: sampled as white"));
            }
            return white();
        }
        imageio::ImageResult image = imageio::read_texture(path, limits_);
        append(diagnostics_, image.diagnostics);
        if (!image.ok()) return -1;
        return add(texture_from_read(image));
    }

    /// The OBJ loader may already have reported the missing map_Kd; say it once.
    bool already_warned(const std::filesystem::path& path) const {
        const std::string name = path.filename().string();
        return std::any_of(diagnostics_.begin(), diagnostics_.end(), [&](const core::Diagnostic& d) {
            return d.code == core::DiagCode::texture_missing && d.message.find(name) != std::string::npos;
        });
    }
};

}  // namespace mmm::scene::detail
