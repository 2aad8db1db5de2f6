// mmm_assimp: reads a mesh file with assimp and hands it over as one flat triangle mesh
// (mmm_assimp.h). The node hierarchy is flattened here rather than by assimp's
// aiProcess_PreTransformVertices, so the instances it would create are counted against the
// limits before a byte is spent on them, and every transform is applied in double and rounded
// once to float, in node order (depth first, children in file order).
#include "mmm_assimp.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <sys/stat.h>

#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// The scene handed out (its base), with the storage its pointers point into.
struct Result : mmm_assimp_scene {
    Result() : mmm_assimp_scene{} {}
    std::string error_text, importer_name;
    std::vector<float> position_data, normal_data, texcoord_data, color_data;
    std::vector<std::uint32_t> index_data;
    std::vector<std::int32_t> material_of_triangle;
    std::vector<mmm_assimp_material> material_data;
    std::vector<std::string> material_names, texture_names;

    void fail(int code, std::string message) {
        status = code;
        error_text = std::move(message);
    }
    /// Points the C view at the vectors, once they no longer move.
    void publish() {
        error = error_text.c_str();
        importer = importer_name.c_str();
        if (status != 0) return;
        vertex_count = position_data.size() / 3;
        positions = position_data.data();
        normals = normal_data.empty() ? nullptr : normal_data.data();
        texcoords = texcoord_data.empty() ? nullptr : texcoord_data.data();
        colors = color_data.empty() ? nullptr : color_data.data();
        triangle_count = index_data.size() / 3;
        indices = index_data.data();
        triangle_material = material_of_triangle.data();
        for (std::size_t i = 0; i < material_data.size(); ++i) {
            material_data[i].name = material_names[i].c_str();
            material_data[i].diffuse_texture = texture_names[i].c_str();
        }
        material_count = material_data.size();
        materials = material_data.data();
    }
};

/// assimp's file access, narrowed: the model, and the files it names only inside the root (an
/// MD3's skin, an X3D inline); none larger than the limit, none opened for writing.
class BoundedIOSystem : public Assimp::DefaultIOSystem {
public:
    BoundedIOSystem(fs::path model, fs::path root, std::uint64_t max_bytes)
        : model_(std::move(model)), root_(std::move(root)), max_bytes_(max_bytes) {}
    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (std::strchr(mode, 'w') != nullptr || std::strchr(mode, 'a') != nullptr) return nullptr;
        if (!is_model(file) && !inside_root(file)) {
            refusal = std::string("'") + file + "' lies outside the asset root";
            return nullptr;
        }
        struct stat st {};
        if (::stat(file, &st) == 0 && S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > max_bytes_) {
            refusal = std::string("'") + file + "' is " + std::to_string(st.st_size) + " bytes, over the limit of " +
                      std::to_string(max_bytes_) + " bytes";
            return nullptr;
        }
        return DefaultIOSystem::Open(file, mode);
    }
    std::string refusal;

private:
    bool is_model(const char* file) const {
        std::error_code ec;
        return fs::weakly_canonical(fs::path(file), ec) == model_ && !ec;
    }
    bool inside_root(const char* file) const {
        std::error_code ec;
        const fs::path real = fs::weakly_canonical(fs::path(file), ec);
        if (ec || root_.empty()) return false;
        const auto [end, unused] = std::mismatch(root_.begin(), root_.end(), real.begin(), real.end());
        (void)unused;
        return end == root_.end();
    }
    fs::path model_, root_;
    std::uint64_t max_bytes_;
};

/// A column-major 4x4 transform in double.
using Matrix = std::array<double, 16>;

Matrix to_matrix(const aiMatrix4x4& m) {
    // aiMatrix4x4 is row-major: a1..a4 the first row.
    return {m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2, m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4};
}

Matrix multiply(const Matrix& a, const Matrix& b) {
    Matrix r{};
    for (int c = 0; c < 4; ++c)
        for (int row = 0; row < 4; ++row) {
            double s = 0.0;
            for (int k = 0; k < 4; ++k) s += a[static_cast<std::size_t>(k * 4 + row)] * b[static_cast<std::size_t>(c * 4 + k)];
            r[static_cast<std::size_t>(c * 4 + row)] = s;
        }
    return r;
}

double at(const Matrix& m, int row, int col) { return m[static_cast<std::size_t>(col * 4 + row)]; }

/// The cofactor matrix of the upper 3x3 (the inverse transpose times the determinant): normals
/// transform by it, and its sign does not matter once they are normalised (it is fixed below).
std::array<double, 9> normal_matrix(const Matrix& m, double& determinant) {
    const auto a = [&](int r, int c) { return at(m, r, c); };
    std::array<double, 9> cof{};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
            cof[static_cast<std::size_t>(r * 3 + c)] = a(r1, c1) * a(r2, c2) - a(r1, c2) * a(r2, c1);
        }
    determinant = a(0, 0) * cof[0] + a(0, 1) * cof[1] + a(0, 2) * cof[2];
    return cof;
}

/// One drawn instance: a mesh and the transform of the node that draws it.
struct Instance {
    unsigned mesh;
    Matrix transform;
};

constexpr std::uint64_t k_saturated = ~std::uint64_t{0};

std::uint64_t add_saturated(std::uint64_t a, std::uint64_t b) { return a > k_saturated - b ? k_saturated : a + b; }

/// The instances in node order, or an error when their sizes exceed the limits (counted before
/// any instance is stored).
bool collect_instances(const aiScene& scene, const mmm_assimp_limits& limits, std::vector<Instance>& out, Result& result) {
    struct Pending {
        const aiNode* node;
        Matrix parent;
        unsigned depth;
    };
    constexpr unsigned k_max_depth = 1024;  // deeper hierarchies are garbage, not models
    const Matrix identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    std::vector<Pending> stack{{scene.mRootNode, identity, 0}};
    std::uint64_t vertices = 0, triangles = 0, nodes = 0;
    while (!stack.empty()) {
        const Pending p = stack.back();
        stack.pop_back();
        if (p.node == nullptr) continue;
        if (p.depth > k_max_depth || ++nodes > limits.max_triangles) {
            result.fail(2, "the node hierarchy is deeper than " + std::to_string(k_max_depth) + " or has more than " +
                               std::to_string(limits.max_triangles) + " nodes");
            return false;
        }
        const Matrix world = multiply(p.parent, to_matrix(p.node->mTransformation));
        for (unsigned i = 0; i < p.node->mNumMeshes; ++i) {
            const unsigned m = p.node->mMeshes[i];
            if (m >= scene.mNumMeshes) continue;  // ValidateDataStructure refuses these already
            const aiMesh& mesh = *scene.mMeshes[m];
            vertices = add_saturated(vertices, mesh.mNumVertices);
            std::uint64_t mesh_triangles = 0;
            for (unsigned f = 0; f < mesh.mNumFaces; ++f)
                if (mesh.mFaces[f].mNumIndices >= 3) mesh_triangles += mesh.mFaces[f].mNumIndices - 2;
            triangles = add_saturated(triangles, mesh_triangles);
            if (vertices > limits.max_vertices || triangles > limits.max_triangles) {
                result.fail(2, "the scene draws more than " + std::to_string(limits.max_vertices) + " vertices or " +
                                   std::to_string(limits.max_triangles) + " triangles (meshes counted once per node that draws them)");
                return false;
            }
            out.push_back(Instance{m, world});
        }
        // Children pushed last first, so they are visited in file order.
        for (unsigned c = p.node->mNumChildren; c-- > 0;) stack.push_back({p.node->mChildren[c], world, p.depth + 1});
    }
    return true;
}

void append_instance(const aiMesh& mesh, const Instance& instance, bool with_texcoords, bool with_colors, Result& r) {
    const Matrix& t = instance.transform;
    double det = 0.0;
    const std::array<double, 9> cof = normal_matrix(t, det);
    const auto base = static_cast<std::uint32_t>(r.position_data.size() / 3);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        const aiVector3D& p = mesh.mVertices[v];
        for (int row = 0; row < 3; ++row)
            r.position_data.push_back(static_cast<float>(at(t, row, 0) * p.x + at(t, row, 1) * p.y + at(t, row, 2) * p.z + at(t, row, 3)));
        if (mesh.mNormals != nullptr) {
            const aiVector3D& n = mesh.mNormals[v];
            std::array<double, 3> q{};
            for (int row = 0; row < 3; ++row)
                q[static_cast<std::size_t>(row)] = cof[static_cast<std::size_t>(row * 3)] * n.x +
                                                   cof[static_cast<std::size_t>(row * 3 + 1)] * n.y +
                                                   cof[static_cast<std::size_t>(row * 3 + 2)] * n.z;
            const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
            const double s = len > 0.0 ? (det < 0.0 ? -1.0 : 1.0) / len : 0.0;
            for (double c : q) r.normal_data.push_back(static_cast<float>(c * s));
        } else {
            r.normal_data.insert(r.normal_data.end(), {0.0f, 0.0f, 1.0f});  // only a mesh of no triangles lacks them
        }
        if (with_texcoords) {
            const aiVector3D uv = mesh.mTextureCoords[0] != nullptr ? mesh.mTextureCoords[0][v] : aiVector3D(0.0f);
            r.texcoord_data.insert(r.texcoord_data.end(), {uv.x, uv.y});
        }
        if (with_colors) {
            const aiColor4D c = mesh.mColors[0] != nullptr ? mesh.mColors[0][v] : aiColor4D(1.0f, 1.0f, 1.0f, 1.0f);
            r.color_data.insert(r.color_data.end(), {c.r, c.g, c.b, c.a});
        }
    }
    // A mirroring transform (negative determinant) turns the winding; swapping two corners keeps
    // the front faces counter-clockwise.
    const bool mirrored = det < 0.0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;
        const unsigned a = face.mIndices[0], b = face.mIndices[mirrored ? 2 : 1], c = face.mIndices[mirrored ? 1 : 2];
        if (a >= mesh.mNumVertices || b >= mesh.mNumVertices || c >= mesh.mNumVertices) continue;
        r.index_data.insert(r.index_data.end(), {base + a, base + b, base + c});
        r.material_of_triangle.push_back(static_cast<std::int32_t>(mesh.mMaterialIndex));
    }
}

void read_color(const aiMaterial& m, const char* key, unsigned type, unsigned index, float* out) {
    aiColor4D c;
    if (m.Get(key, type, index, c) == aiReturn_SUCCESS) {
        out[0] = c.r;
        out[1] = c.g;
        out[2] = c.b;
    }
}

void read_materials(const aiScene& scene, Result& r) {
    for (unsigned i = 0; i < scene.mNumMaterials; ++i) {
        const aiMaterial& m = *scene.mMaterials[i];
        mmm_assimp_material out{{0.2f, 0.2f, 0.2f}, {0.8f, 0.8f, 0.8f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, 0.0f, 1.0f, nullptr, nullptr};
        read_color(m, AI_MATKEY_COLOR_AMBIENT, out.ambient);
        read_color(m, AI_MATKEY_COLOR_DIFFUSE, out.diffuse);
        read_color(m, AI_MATKEY_COLOR_SPECULAR, out.specular);
        read_color(m, AI_MATKEY_COLOR_EMISSIVE, out.emission);
        float value = 0.0f;
        if (m.Get(AI_MATKEY_SHININESS, value) == aiReturn_SUCCESS && std::isfinite(value)) out.shininess = value;
        if (m.Get(AI_MATKEY_OPACITY, value) == aiReturn_SUCCESS && std::isfinite(value)) out.opacity = value;
        aiString name, texture;
        m.Get(AI_MATKEY_NAME, name);
        if (m.GetTextureCount(aiTextureType_DIFFUSE) > 0) m.GetTexture(aiTextureType_DIFFUSE, 0, &texture);
        r.material_data.push_back(out);
        r.material_names.emplace_back(name.C_Str(), name.length);
        r.texture_names.emplace_back(texture.C_Str(), texture.length);
    }
}

void build(const aiScene& scene, const std::vector<Instance>& instances, Result& r) {
    bool with_texcoords = false, with_colors = false;
    std::uint64_t vertices = 0, triangles = 0;
    for (const Instance& i : instances) {
        const aiMesh& mesh = *scene.mMeshes[i.mesh];
        if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
        with_texcoords |= mesh.mTextureCoords[0] != nullptr;
        with_colors |= mesh.mColors[0] != nullptr;
        vertices += mesh.mNumVertices;
        triangles += mesh.mNumFaces;
    }
    r.position_data.reserve(vertices * 3);
    r.normal_data.reserve(vertices * 3);
    if (with_texcoords) r.texcoord_data.reserve(vertices * 2);
    if (with_colors) r.color_data.reserve(vertices * 4);
    r.index_data.reserve(triangles * 3);
    r.material_of_triangle.reserve(triangles);
    for (const Instance& i : instances) {
        const aiMesh& mesh = *scene.mMeshes[i.mesh];
        if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
        append_instance(mesh, i, with_texcoords, with_colors, r);
        ++r.mesh_count;
    }
    read_materials(scene, r);
}

std::string lower_extension(const char* path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return ext;
}

void read(const char* path, const mmm_assimp_limits& limits, Result& r) {
    Assimp::Importer importer;
    const std::string ext = lower_extension(path);
    const std::size_t which = importer.GetImporterIndex(ext.c_str());
    if (const aiImporterDesc* desc = which == static_cast<std::size_t>(-1) ? nullptr : importer.GetImporterInfo(which))
        r.importer_name = desc->mName;
    std::error_code ec;
    auto* io = new BoundedIOSystem(fs::weakly_canonical(fs::path(path), ec), fs::weakly_canonical(fs::path(limits.root), ec),
                                   limits.max_file_bytes);
    importer.SetIOHandler(io);  // the importer owns it from here
    // Points and lines are not drawn; SortByPType drops them from the meshes.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // First the importer alone (and assimp's check of its output), so the sizes are known
    // before any post-processing step multiplies them.
    const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
    if (scene == nullptr) {
        r.fail(1, io->refusal.empty() ? importer.GetErrorString() : io->refusal);
        return;
    }
    std::vector<Instance> instances;
    if (!collect_instances(*scene, limits, instances, r)) return;
    instances.clear();
    if (scene->mNumMaterials > limits.max_materials) {
        r.fail(2, "more than " + std::to_string(limits.max_materials) + " materials");
        return;
    }
    // Triangulate keeps every vertex and turns a polygon of n corners into n - 2 triangles, which
    // the limits above counted. Normals are generated only for meshes without any, from positions
    // (smooth across corners at the same place), so the vertex layout is the importer's own:
    // JoinIdenticalVertices is not run, because the vertices it merges depend on their values and
    // two files with the same faces (a morph pair) must keep arrays that correspond one to one.
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh& mesh = *scene->mMeshes[m];
        if (mesh.mNumFaces > 0 && mesh.mNormals == nullptr) r.normals_generated = 1;
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) r.skipped_primitives += mesh.mFaces[f].mNumIndices < 3 ? 1 : 0;
    }
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_GenSmoothNormals);
    if (scene == nullptr) {
        r.fail(1, importer.GetErrorString());
        return;
    }
    // SortByPType may split a mesh (and renumber the meshes): the instances are taken again. A
    // split copies only the vertices each part uses and the points and lines are gone, so the
    // counts stay within what was checked.
    if (!collect_instances(*scene, limits, instances, r)) return;
    build(*scene, instances, r);
}

}  // namespace

/// What a read returns when not even its result can be allocated.
const mmm_assimp_scene k_out_of_memory{2, "out of memory", "", 0, nullptr, nullptr, nullptr, nullptr,
                                       0, nullptr, nullptr, 0, nullptr, 0, 0, 0, 0, nullptr};

extern "C" {

int mmm_assimp_abi_version(void) { return MMM_ASSIMP_ABI_VERSION; }

const mmm_assimp_scene* mmm_assimp_read(const char* path, const mmm_assimp_limits* limits) {
    Result* r = new (std::nothrow) Result();
    if (r == nullptr) return &k_out_of_memory;
    try {
        read(path, *limits, *r);
    } catch (const std::bad_alloc&) {
        r->fail(2, "out of memory");
    } catch (const std::exception& e) {
        r->fail(1, e.what());
    }
    try {
        r->publish();
    } catch (...) {
        delete r;
        return &k_out_of_memory;
    }
    return r;
}

void mmm_assimp_release(const mmm_assimp_scene* scene) {
    if (scene == nullptr || scene == &k_out_of_memory) return;
    delete static_cast<const Result*>(scene);
}

}  // extern "C"
