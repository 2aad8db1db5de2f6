// glTF nodes, scenes, cameras, materials and images: tinygltf's parse, checked and converted.
#include <algorithm>
#include <cmath>

#include "gltf/gltf_internal.hpp"

namespace mmm::loaders::gltf_detail {

namespace {

std::string at(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

bool in_range(int index, std::size_t size) { return index >= 0 && static_cast<std::size_t>(index) < size; }

/// Each index field of node i refers to something that exists.
bool check_node_refs(Reader& r, std::size_t i, const tinygltf::Node& n, const GltfModel& out) {
    const std::string name = at("nodes", i);
    if (n.mesh != -1 && !in_range(n.mesh, r.model.meshes.size()))
        r.error(name + ": meshes[" + std::to_string(n.mesh) + "] does not exist (" + std::to_string(r.model.meshes.size()) + " meshes)");
    else if (n.camera != -1 && !in_range(n.camera, r.model.cameras.size()))
        r.error(name + ": cameras[" + std::to_string(n.camera) + "] does not exist (" + std::to_string(r.model.cameras.size()) + " cameras)");
    else if (!n.weights.empty() && n.mesh != -1 && n.weights.size() != out.meshes[static_cast<std::size_t>(n.mesh)].target_count())
        r.error(name + ": " + std::to_string(n.weights.size()) + " weights for a mesh with " +
                    std::to_string(out.meshes[static_cast<std::size_t>(n.mesh)].target_count()) + " morph targets",
                core::DiagCode::mesh_mismatch);
    else if ((!n.translation.empty() && n.translation.size() != 3) || (!n.rotation.empty() && n.rotation.size() != 4) ||
             (!n.scale.empty() && n.scale.size() != 3) || (!n.matrix.empty() && n.matrix.size() != 16))
        r.error(name + ": translation, rotation, scale or matrix has the wrong number of elements", core::DiagCode::malformed_statement);
    else if (!n.matrix.empty() && (!n.translation.empty() || !n.rotation.empty() || !n.scale.empty()))
        r.error(name + ": matrix together with translation, rotation or scale", core::DiagCode::malformed_statement);
    else if (n.skin != -1 && !in_range(n.skin, r.model.skins.size()))
        r.error(name + ": skins[" + std::to_string(n.skin) + "] does not exist (" + std::to_string(r.model.skins.size()) + " skins)");
    else
        return true;
    return false;
}

bool finite_all(const std::vector<double>& values) {
    for (const double v : values)
        if (!std::isfinite(static_cast<float>(v))) return false;
    return true;
}

GltfTransform node_transform(const tinygltf::Node& n) {
    GltfTransform t;
    if (n.translation.size() == 3) t.translation = {float(n.translation[0]), float(n.translation[1]), float(n.translation[2])};
    if (n.rotation.size() == 4) t.rotation = glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2]));
    if (n.scale.size() == 3) t.scale = {float(n.scale[0]), float(n.scale[1]), float(n.scale[2])};
    if (n.matrix.size() == 16) {
        t.has_matrix = true;
        for (int c = 0; c < 4; ++c)  // column-major in the file, as in glm
            for (int k = 0; k < 4; ++k) t.matrix[c][k] = float(n.matrix[static_cast<std::size_t>(c * 4 + k)]);
    }
    return t;
}

/// parent of every node; each child named once, by one parent, never itself.
void link_children(Reader& r, GltfModel& out) {
    for (std::size_t i = 0; i < out.nodes.size() && !r.failed(); ++i)
        for (std::size_t k = 0; k < out.nodes[i].children.size(); ++k) {
            const int c = out.nodes[i].children[k];
            const std::string name = at("nodes", i) + ".children[" + std::to_string(k) + "]";
            if (!in_range(c, out.nodes.size())) {
                r.error(name + ": nodes[" + std::to_string(c) + "] does not exist (" + std::to_string(out.nodes.size()) + " nodes)");
                return;
            }
            GltfNode& child = out.nodes[static_cast<std::size_t>(c)];
            if (child.parent != -1 || static_cast<std::size_t>(c) == i) {
                r.error(name + ": nodes[" + std::to_string(c) + "] already has a parent (" +
                            (static_cast<std::size_t>(c) == i ? std::string("itself") : at("nodes", static_cast<std::size_t>(child.parent))) +
                            "); the node hierarchy must be a forest",
                        core::DiagCode::malformed_statement);
                return;
            }
            child.parent = static_cast<std::int32_t>(i);
        }
}

/// With one parent per node, a node no root reaches lies on (or below) a cycle. Iterative walk.
void check_cycles(Reader& r, const GltfModel& out) {
    std::vector<char> reached(out.nodes.size(), 0);
    std::vector<std::int32_t> stack;
    for (std::size_t i = 0; i < out.nodes.size(); ++i)
        if (out.nodes[i].parent == -1) stack.push_back(static_cast<std::int32_t>(i));
    while (!stack.empty()) {
        const auto n = static_cast<std::size_t>(stack.back());
        stack.pop_back();
        reached[n] = 1;
        for (const std::int32_t c : out.nodes[n].children) stack.push_back(c);
    }
    for (std::size_t i = 0; i < out.nodes.size(); ++i)
        if (!reached[i]) {
            r.error(at("nodes", i) + ": the node hierarchy has a cycle through this node", core::DiagCode::malformed_statement);
            return;
        }
}

void convert_nodes(Reader& r, GltfModel& out) {
    const auto& nodes = r.model.nodes;
    out.nodes.resize(nodes.size());
    for (std::size_t i = 0; i < nodes.size() && !r.failed(); ++i) {
        const tinygltf::Node& n = nodes[i];
        if (!check_node_refs(r, i, n, out)) return;
        if (!finite_all(n.translation) || !finite_all(n.rotation) || !finite_all(n.scale) || !finite_all(n.matrix) ||
            !finite_all(n.weights)) {
            r.error(at("nodes", i) + ": a transform or weight is not a finite float", core::DiagCode::non_finite_number);
            return;
        }
        GltfNode& g = out.nodes[i];
        g.name = n.name;
        g.mesh = n.mesh;
        g.camera = n.camera;
        g.children.assign(n.children.begin(), n.children.end());
        g.transform = node_transform(n);
        g.weights.assign(n.weights.begin(), n.weights.end());
        g.skin = n.skin;
    }
    if (!r.failed()) link_children(r, out);
    if (!r.failed()) check_cycles(r, out);
}

/// One skin: its joints (existing nodes) and inverse bind matrices (a MAT4 accessor with at
/// least one matrix per joint; none: identities).
void convert_skin(Reader& r, std::size_t i, GltfModel& out) {
    const tinygltf::Skin& skin = r.model.skins[i];
    const std::string name = at("skins", i);
    GltfSkin g;
    g.name = skin.name;
    for (std::size_t k = 0; k < skin.joints.size(); ++k) {
        if (!in_range(skin.joints[k], out.nodes.size()))
            return r.error(name + ".joints[" + std::to_string(k) + "]: nodes[" + std::to_string(skin.joints[k]) +
                           "] does not exist (" + std::to_string(out.nodes.size()) + " nodes)");
        g.joints.push_back(skin.joints[k]);
    }
    if (g.joints.size() > 65536) return r.error(name + ".joints: more than 65536 joints", core::DiagCode::too_large);
    g.inverse_bind.assign(g.joints.size(), glm::mat4(1.0f));
    if (skin.inverseBindMatrices != -1) {
        std::vector<float> m;
        int components = 0;
        if (!r.read_floats(skin.inverseBindMatrices, name + ".inverseBindMatrices", {TINYGLTF_TYPE_MAT4}, m, components)) return;
        if (m.size() / 16 < g.joints.size())
            return r.error(name + ".inverseBindMatrices: " + std::to_string(m.size() / 16) + " matrices for " +
                           std::to_string(g.joints.size()) + " joints", core::DiagCode::mesh_mismatch);
        for (std::size_t k = 0; k < g.joints.size(); ++k)
            for (int c = 0; c < 4; ++c)
                for (int e = 0; e < 4; ++e) g.inverse_bind[k][c][e] = m[16 * k + std::size_t(4 * c + e)];  // column-major
    }
    out.skins.push_back(std::move(g));
}

/// Every joint index of a skinned node's primitives names one of its skin's joints.
void check_skinned_meshes(Reader& r, const GltfModel& out) {
    for (std::size_t n = 0; n < out.nodes.size() && !r.failed(); ++n) {
        const GltfNode& node = out.nodes[n];
        if (node.skin < 0 || node.mesh < 0) continue;
        const std::size_t joints = out.skins[static_cast<std::size_t>(node.skin)].joints.size();
        const GltfMesh& mesh = out.meshes[static_cast<std::size_t>(node.mesh)];
        for (const GltfPrimitive& p : mesh.primitives) {
            const auto bad = std::find_if(p.joints.begin(), p.joints.end(), [&](std::uint16_t j) { return j >= joints; });
            if (bad == p.joints.end()) continue;
            return r.error(at("nodes", n) + ": meshes[" + std::to_string(node.mesh) + "].primitives[" +
                           std::to_string(p.file_index) + "] uses joint " + std::to_string(*bad) + " of skins[" +
                           std::to_string(node.skin) + "], which has " + std::to_string(joints));
        }
    }
}

void convert_skins(Reader& r, GltfModel& out) {
    for (std::size_t i = 0; i < r.model.skins.size() && !r.failed(); ++i) convert_skin(r, i, out);
    if (!r.failed()) check_skinned_meshes(r, out);
}

void convert_scenes(Reader& r, GltfModel& out) {
    for (std::size_t i = 0; i < r.model.scenes.size() && !r.failed(); ++i) {
        GltfScene scene{r.model.scenes[i].name, {}};
        for (std::size_t k = 0; k < r.model.scenes[i].nodes.size(); ++k) {
            const int n = r.model.scenes[i].nodes[k];
            const std::string name = at("scenes", i) + ".nodes[" + std::to_string(k) + "]";
            if (!in_range(n, out.nodes.size()))
                return r.error(name + ": nodes[" + std::to_string(n) + "] does not exist (" + std::to_string(out.nodes.size()) + " nodes)");
            if (out.nodes[static_cast<std::size_t>(n)].parent != -1)
                return r.error(name + ": nodes[" + std::to_string(n) + "] is not a root (its parent is nodes[" +
                                   std::to_string(out.nodes[static_cast<std::size_t>(n)].parent) + "])",
                               core::DiagCode::malformed_statement);
            scene.nodes.push_back(n);
        }
        out.scenes.push_back(std::move(scene));
    }
    const int d = r.model.defaultScene;
    if (d != -1 && !in_range(d, out.scenes.size()))
        return r.error("scene: scenes[" + std::to_string(d) + "] does not exist (" + std::to_string(out.scenes.size()) + " scenes)");
    out.default_scene = d != -1 ? d : (out.scenes.empty() ? -1 : 0);
}

void convert_cameras(Reader& r, GltfModel& out) {
    for (std::size_t i = 0; i < r.model.cameras.size() && !r.failed(); ++i) {
        const tinygltf::Camera& c = r.model.cameras[i];
        GltfCamera g;
        g.name = c.name;
        g.perspective = c.type != "orthographic";
        if (g.perspective) {
            g.yfov = float(c.perspective.yfov);
            g.aspect = float(c.perspective.aspectRatio);
            g.znear = float(c.perspective.znear);
            g.zfar = float(c.perspective.zfar);
        } else {
            g.xmag = float(c.orthographic.xmag);
            g.ymag = float(c.orthographic.ymag);
            g.znear = float(c.orthographic.znear);
            g.zfar = float(c.orthographic.zfar);
        }
        const bool finite = std::isfinite(g.yfov) && std::isfinite(g.aspect) && std::isfinite(g.znear) &&
                            std::isfinite(g.zfar) && std::isfinite(g.xmag) && std::isfinite(g.ymag);
        if (!finite || (g.perspective && (!(g.yfov > 0.0f) || !(g.znear > 0.0f) || g.aspect < 0.0f ||
                                          (g.zfar != 0.0f && !(g.zfar > g.znear)))))
            return r.error(at("cameras", i) + ": yfov and znear must be > 0, zfar > znear (or absent), aspectRatio > 0",
                           core::DiagCode::malformed_statement);
        out.cameras.push_back(std::move(g));
    }
}

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/// A URI reference's %XX escapes as bytes (a '%' not followed by two hex digits is kept).
std::string percent_decoded(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && hex_digit(uri[i + 1]) >= 0 && hex_digit(uri[i + 2]) >= 0) {
            out += static_cast<char>(hex_digit(uri[i + 1]) * 16 + hex_digit(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

/// An image's bytes: a data URI's (kept by the image callback), a bufferView's (range checked
/// before tinygltf ran), or a path relative to the glTF file's folder (percent-escapes decoded).
void convert_images(Reader& r, const std::filesystem::path& base_dir, GltfModel& out) {
    for (const tinygltf::Image& image : r.model.images) {
        GltfImage g;
        g.mime_type = image.mimeType;
        if (image.bufferView >= 0) {
            const tinygltf::BufferView& v = r.model.bufferViews[static_cast<std::size_t>(image.bufferView)];
            const auto& data = r.model.buffers[static_cast<std::size_t>(v.buffer)].data;
            if (v.byteOffset + v.byteLength <= data.size())
                g.bytes.assign(data.begin() + static_cast<std::ptrdiff_t>(v.byteOffset),
                               data.begin() + static_cast<std::ptrdiff_t>(v.byteOffset + v.byteLength));
        } else if (!image.image.empty()) {
            g.bytes.assign(image.image.begin(), image.image.end());
        } else {
            g.path = (base_dir / percent_decoded(image.uri)).lexically_normal().string();
        }
        out.images.push_back(std::move(g));
    }
}

/// textures[t].sampler's state; none given: nullopt (glTF's defaults).
std::optional<GltfSamplerState> texture_sampler(const Reader& r, int t) {
    const int index = r.model.textures[static_cast<std::size_t>(t)].sampler;
    if (!in_range(index, r.model.samplers.size())) return std::nullopt;
    const tinygltf::Sampler& s = r.model.samplers[static_cast<std::size_t>(index)];
    GltfSamplerState out;
    out.mag_filter = s.magFilter > 0 ? s.magFilter : 0;
    out.min_filter = s.minFilter > 0 ? s.minFilter : 0;
    out.wrap_s = s.wrapS;
    out.wrap_t = s.wrapT;
    return out;
}

/// `key` of a KHR_texture_transform object as `count` finite numbers; false (and `out` kept)
/// when absent, an error when malformed.
bool transform_numbers(Reader& r, const tinygltf::Value& ext, const char* key, std::size_t count, const std::string& name,
                       float* out) {
    if (!ext.Has(key)) return false;
    const tinygltf::Value& v = ext.Get(key);
    const bool array = count > 1;
    if (array ? !(v.IsArray() && v.ArrayLen() == count) : !v.IsNumber()) {
        r.error(name + "." + key + ": not " + (array ? std::to_string(count) + " numbers" : std::string("a number")),
                core::DiagCode::malformed_statement);
        return false;
    }
    for (std::size_t i = 0; i < count; ++i) {
        const tinygltf::Value& e = array ? v.Get(static_cast<int>(i)) : v;
        const float f = e.IsNumber() ? static_cast<float>(e.GetNumberAsDouble()) : NAN;
        if (!std::isfinite(f)) {
            r.error(name + "." + key + ": not finite numbers", core::DiagCode::malformed_statement);
            return false;
        }
        out[i] = f;
    }
    return true;
}

/// KHR_texture_transform of a textureInfo (its texCoord overrides `texcoord`).
std::optional<GltfTextureTransform> texture_transform(Reader& r, const tinygltf::ExtensionMap& extensions,
                                                      const std::string& owner, std::int32_t& texcoord) {
    const auto it = extensions.find("KHR_texture_transform");
    if (it == extensions.end() || !it->second.IsObject()) return std::nullopt;
    const std::string name = owner + ".extensions.KHR_texture_transform";
    const tinygltf::Value& ext = it->second;
    GltfTextureTransform t;
    transform_numbers(r, ext, "offset", 2, name, &t.offset.x);
    transform_numbers(r, ext, "rotation", 1, name, &t.rotation);
    transform_numbers(r, ext, "scale", 2, name, &t.scale.x);
    if (ext.Has("texCoord")) {
        const tinygltf::Value& v = ext.Get("texCoord");
        if (!v.IsInt() || v.GetNumberAsInt() < 0)
            r.error(name + ".texCoord: not an index", core::DiagCode::malformed_statement);
        else
            texcoord = v.GetNumberAsInt();
    }
    return t;
}

/// A textureInfo's texture, image, set, sampler and transform. False after an error.
bool texture_ref(Reader& r, const GltfModel& out, int t, int texcoord, const tinygltf::ExtensionMap& extensions,
                 const std::string& name, GltfTextureRef& ref) {
    if (t == -1) return true;
    if (!in_range(t, r.model.textures.size())) {
        r.error(name + ": textures[" + std::to_string(t) + "] does not exist (" + std::to_string(r.model.textures.size()) +
                " textures)");
        return false;
    }
    const int source = r.model.textures[static_cast<std::size_t>(t)].source;
    if (!in_range(source, out.images.size())) {
        r.error(at("textures", static_cast<std::size_t>(t)) + ": images[" + std::to_string(source) + "] does not exist (" +
                std::to_string(out.images.size()) + " images)");
        return false;
    }
    ref.image = source;
    ref.texcoord = texcoord;
    ref.sampler = texture_sampler(r, t);
    ref.transform = texture_transform(r, extensions, name, ref.texcoord);
    if (ref.texcoord > 1) r.warning(name + ": texCoord " + std::to_string(ref.texcoord) + " (only TEXCOORD_0 and TEXCOORD_1 are read; TEXCOORD_0 is used)");
    return !r.failed();
}

/// What glTF materials say that GL 1.x's fixed function cannot show (GltfModel::undrawn_material_terms).
std::vector<std::string> undrawn_terms(const Reader& r) {
    std::vector<std::string> terms;
    // metallicFactor and roughnessFactor alone are not listed: every PBR file has them, and
    // without their textures they only tune the look mmm leaves to GL's material.
    bool metallic_roughness = false, normal = false, occlusion = false, blend = false;
    for (const tinygltf::Material& m : r.model.materials) {
        metallic_roughness = metallic_roughness || m.pbrMetallicRoughness.metallicRoughnessTexture.index != -1;
        normal = normal || m.normalTexture.index != -1;
        occlusion = occlusion || m.occlusionTexture.index != -1;
        blend = blend || m.alphaMode != "OPAQUE";
    }
    if (metallic_roughness) terms.push_back("metallicRoughnessTexture");
    if (normal) terms.push_back("normalTexture");
    if (occlusion) terms.push_back("occlusionTexture");
    if (blend) terms.push_back("alphaMode MASK/BLEND");
    for (const std::string& e : r.model.extensionsUsed)
        if (e != "KHR_texture_transform" && e != "KHR_mesh_quantization") terms.push_back("extension " + e);
    return terms;
}

void convert_materials(Reader& r, GltfModel& out) {
    out.undrawn_material_terms = undrawn_terms(r);
    for (std::size_t i = 0; i < r.model.materials.size() && !r.failed(); ++i) {
        const tinygltf::Material& m = r.model.materials[i];
        const auto& pbr = m.pbrMetallicRoughness;
        GltfMaterial g;
        g.name = m.name;
        if (pbr.baseColorFactor.size() != 4 || !finite_all(pbr.baseColorFactor))
            return r.error(at("materials", i) + ": baseColorFactor is not 4 finite numbers", core::DiagCode::malformed_statement);
        g.base_color_factor = {float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]), float(pbr.baseColorFactor[2]),
                               float(pbr.baseColorFactor[3])};
        g.metallic_factor = float(pbr.metallicFactor);
        g.roughness_factor = float(pbr.roughnessFactor);
        g.double_sided = m.doubleSided;
        const std::string base = at("materials", i) + ".pbrMetallicRoughness.baseColorTexture";
        if (!texture_ref(r, out, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions,
                         base, g.base_color_texture))
            return;
        const std::string emissive = at("materials", i) + ".emissiveTexture";
        if (!texture_ref(r, out, m.emissiveTexture.index, m.emissiveTexture.texCoord, m.emissiveTexture.extensions, emissive,
                         g.emissive_texture))
            return;
        out.materials.push_back(std::move(g));
    }
}

void check_extensions(Reader& r) {
    for (const std::string& e : r.model.extensionsRequired)
        if (e != "KHR_mesh_quantization" && e != "KHR_texture_transform")
            r.error("extensionsRequired: " + e + " is not supported", core::DiagCode::format_unavailable);
}

}  // namespace

void convert_model(Reader& r, const std::filesystem::path& base_dir, GltfModel& out) {
    check_extensions(r);
    if (!r.failed()) convert_images(r, base_dir, out);
    if (!r.failed()) convert_materials(r, out);
    if (!r.failed()) convert_meshes(r, out);
    if (!r.failed()) convert_nodes(r, out);
    if (!r.failed()) convert_skins(r, out);
    if (!r.failed()) convert_scenes(r, out);
    if (!r.failed()) convert_cameras(r, out);
    if (!r.failed()) convert_animations(r, out);
}

}  // namespace mmm::loaders::gltf_detail
