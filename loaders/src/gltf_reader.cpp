// read_gltf / parse_gltf: tinygltf parses the JSON and loads the buffers (this file is the one
// that compiles its implementation); everything it trusts is checked here and in
// gltf_accessor.cpp / gltf_mesh.cpp / gltf_animation_read.cpp before it is used.
//
// tinygltf never decodes an image: no stb_image, no external image reads, and the image callback
// only keeps a data URI's decoded bytes. A bufferView image is cut from its buffer here, after
// the range check (tinygltf hands the callback a pointer it has not checked, so the callback
// does not touch it).
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_USE_CPP14
#include "byte_order.hpp"
#include "gltf_internal.hpp"

#include <cstring>

#include <nlohmann/json.hpp>

#include "file_io.hpp"

namespace mmm::loaders {

namespace gltf_detail {
namespace {

constexpr std::uint64_t k_no_index = ~std::uint64_t{0};

/// What the file callbacks need: where external files may come from and how big they may be.
struct FileContext {
    std::filesystem::path base_dir;
    std::uint64_t max_bytes = 0;
};

bool file_exists(const std::string& path, void* user) {
    const auto* context = static_cast<const FileContext*>(user);
    std::error_code ec;
    return !context->base_dir.empty() && std::filesystem::is_regular_file(path, ec);
}

std::string expand_path(const std::string& path, void*) { return path; }  // no ~, no $VAR

bool read_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    const auto* context = static_cast<const FileContext*>(user);
    if (context->base_dir.empty()) {
        *err += "external file " + path + " refused (no base folder)\n";
        return false;
    }
    std::string bytes, message;
    if (detail::read_whole_file(path, context->max_bytes, bytes, message) != detail::ReadStatus::ok) {
        *err += message + "\n";
        return false;
    }
    out->assign(bytes.begin(), bytes.end());
    return true;
}

bool write_file(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

/// Keeps a data URI image's bytes (decoded from base64 by tinygltf); touches nothing else.
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
    if (image->bufferView == -1 && bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
    return true;
}

std::uint32_t read_u32(std::string_view bytes, std::size_t at) { return detail::load_le<std::uint32_t>(bytes.data() + at); }

/// The GLB container (glTF 2.0 §4.4): header, a JSON chunk, an optional BIN chunk. Returns the
/// JSON chunk, or an error message.
bool split_glb(std::string_view bytes, std::string_view& json, std::string& message) {
    if (bytes.size() < 20) {
        message = "GLB: " + std::to_string(bytes.size()) + " bytes is shorter than a header and a chunk header";
        return false;
    }
    const std::uint32_t version = read_u32(bytes, 4), length = read_u32(bytes, 8);
    const std::uint32_t json_length = read_u32(bytes, 12), json_type = read_u32(bytes, 16);
    if (version != 2) message = "GLB: version " + std::to_string(version) + " (only 2 is read)";
    else if (length != bytes.size())
        message = "GLB: header length " + std::to_string(length) + " is not the file size " + std::to_string(bytes.size());
    else if (json_type != 0x4E4F534Au) message = "GLB: the first chunk is not JSON";
    else if (std::uint64_t{json_length} + 20 > bytes.size())
        message = "GLB: JSON chunk length " + std::to_string(json_length) + " exceeds the file";
    else if (const std::uint64_t rest = bytes.size() - 20 - json_length; rest != 0) {
        const std::uint64_t bin_length = rest >= 8 ? read_u32(bytes, 20 + json_length) : 0;
        if (rest < 8 || bin_length + 8 > rest) message = "GLB: the BIN chunk's length exceeds the file";
    }
    if (!message.empty()) return false;
    json = bytes.substr(20, json_length);
    return true;
}

std::uint64_t json_uint(const nlohmann::json& object, const char* key, std::uint64_t fallback) {
    const auto it = object.find(key);
    return it != object.end() && it->is_number_unsigned() ? it->get<std::uint64_t>() : fallback;
}

/// images[].bufferView must lie in its buffer's declared byteLength: tinygltf forms a pointer
/// into the buffer from it unchecked. Checked on the JSON before tinygltf sees the file.
bool check_image_views(const nlohmann::json& doc, std::string& message) {
    if (!doc.is_object() || !doc.contains("images") || !doc["images"].is_array()) return true;
    const nlohmann::json& images = doc["images"];
    const nlohmann::json empty = nlohmann::json::array();
    const nlohmann::json& views = doc.contains("bufferViews") && doc["bufferViews"].is_array() ? doc["bufferViews"] : empty;
    const nlohmann::json& buffers = doc.contains("buffers") && doc["buffers"].is_array() ? doc["buffers"] : empty;
    for (std::size_t i = 0; i < images.size(); ++i) {
        if (!images[i].is_object() || !images[i].contains("bufferView")) continue;
        const std::string name = "images[" + std::to_string(i) + "]";
        const std::uint64_t v = json_uint(images[i], "bufferView", k_no_index);
        if (v >= views.size() || !views[v].is_object()) {
            message = name + ": bufferViews[" + images[i]["bufferView"].dump() + "] does not exist (" +
                      std::to_string(views.size()) + " bufferViews)";
            return false;
        }
        const std::uint64_t b = json_uint(views[v], "buffer", k_no_index);
        const std::uint64_t offset = json_uint(views[v], "byteOffset", 0), length = json_uint(views[v], "byteLength", 0);
        const std::uint64_t size = b < buffers.size() && buffers[b].is_object() ? json_uint(buffers[b], "byteLength", 0) : 0;
        if (length == 0 || offset > size || length > size - offset) {
            message = name + ": bufferViews[" + std::to_string(v) + "] (byteOffset " + std::to_string(offset) +
                      ", byteLength " + std::to_string(length) + ") is not inside its buffer (" + std::to_string(size) +
                      " bytes)";
            return false;
        }
    }
    return true;
}

/// tinygltf's error text: its lines joined by "; ".
std::string one_line(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    for (std::size_t p; (p = text.find('\n')) != std::string::npos;) text.replace(p, 1, "; ");
    return text;
}

bool load_with_tinygltf(std::string_view bytes, bool glb, const std::filesystem::path& base_dir,
                        const GltfOptions& options, tinygltf::Model& model, std::string& err, std::string& warn) {
    tinygltf::TinyGLTF loader;
    FileContext context{base_dir, options.limits.max_file_bytes};
    loader.SetFsCallbacks({&file_exists, &expand_path, &read_file, &write_file, &context});
    loader.SetImageLoader(&keep_image_bytes, nullptr);
    const std::string base = base_dir.empty() ? std::string(".") : base_dir.string();
    if (glb)
        return loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base);
    return loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), base);
}

}  // namespace
}  // namespace gltf_detail

GltfResult parse_gltf(std::string_view bytes, const std::string& file_name, const std::filesystem::path& base_dir,
                      const GltfOptions& options) {
    using namespace gltf_detail;
    GltfResult result;
    auto fail = [&](const std::string& message, DiagCode code) {
        result.diagnostics.push_back(Diagnostic{Severity::error, code, SourceLoc{file_name, 0, 0}, message});
        return result;
    };
    if (bytes.size() > options.limits.max_file_bytes)
        return fail("the file is " + std::to_string(bytes.size()) + " bytes, over the limit of " +
                        std::to_string(options.limits.max_file_bytes),
                    DiagCode::too_large);
    if (bytes.size() > 0xffffffffu)  // tinygltf takes the length as unsigned int
        return fail("the file is " + std::to_string(bytes.size()) + " bytes; glTF files of 4 GiB or more are not read",
                    DiagCode::too_large);
    const bool glb = bytes.size() >= 4 && bytes.substr(0, 4) == "glTF";
    std::string_view json_text = bytes;
    std::string message;
    if (glb && !split_glb(bytes, json_text, message)) return fail(message, DiagCode::malformed_statement);
    const nlohmann::json doc = nlohmann::json::parse(json_text.begin(), json_text.end(), nullptr, false);
    if (doc.is_discarded()) return fail("not valid JSON", DiagCode::malformed_statement);
    if (!check_image_views(doc, message)) return fail(message, DiagCode::index_out_of_range);
    tinygltf::Model model;
    std::string err, warn;
    if (!load_with_tinygltf(bytes, glb, base_dir, options, model, err, warn)) {
        // An external buffer that is missing, refused or over the size limit is a file problem.
        const bool file = err.find("File not found") != std::string::npos || err.find("refused") != std::string::npos ||
                          err.find("limit") != std::string::npos;
        return fail(one_line(err.empty() ? "tinygltf refused the file" : err),
                    file ? DiagCode::file_unreadable : DiagCode::malformed_statement);
    }
    Reader reader(model, file_name, options, result.diagnostics);
    convert_model(reader, base_dir, result.model);
    if (!result.ok()) result.model = {};
    return result;
}

GltfResult read_gltf(const std::filesystem::path& path, const GltfOptions& options) {
    std::string bytes, message;
    const detail::ReadStatus status = detail::read_whole_file(path, options.limits.max_file_bytes, bytes, message);
    if (status != detail::ReadStatus::ok) {
        GltfResult result;
        const DiagCode code = status == detail::ReadStatus::too_large ? DiagCode::too_large : DiagCode::file_unreadable;
        result.diagnostics.push_back(Diagnostic{Severity::error, code, SourceLoc{path.string(), 0, 0}, message});
        return result;
    }
    std::filesystem::path base = path.parent_path();
    if (base.empty()) base = ".";
    return parse_gltf(bytes, path.string(), base, options);
}

}  // namespace mmm::loaders
