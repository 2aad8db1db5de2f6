// mmm_assimp: reads a mesh file with assimp and hands it over as one flat triangle mesh with its
// blend shapes (mmm_assimp.h). The node hierarchy is flattened here rather than by assimp's
// aiProcess_PreTransformVertices, so the instances it would create are counted against the
// limits before a byte is spent on them, and every transform is applied in double and rounded
// once to float, in node order (depth first, children in file order).
#include "mmm_assimp.h"

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/importerdesc.h>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "collada_morph.hpp"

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
    std::vector<mmm_assimp_shape> shape_data;
    std::vector<std::string> shape_names;
    std::vector<std::vector<float>> shape_positions, shape_normals;
    std::vector<mmm_assimp_note> note_data;
    std::vector<std::string> note_messages;

    void fail(int code, std::string message) {
        status = code;
        error_text = std::move(message);
    }
    void add_notes(const std::vector<mmm::collada_morph::Note>& from) {
        for (const mmm::collada_morph::Note& n : from) {
            note_data.push_back(mmm_assimp_note{n.error ? 1 : 0, n.code, n.line, n.column, nullptr});
            note_messages.push_back(n.message);
        }
    }
    /// Points the C view at the vectors, once they no longer move.
    void publish() {
        error = error_text.c_str();
        importer = importer_name.c_str();
        for (std::size_t i = 0; i < note_data.size(); ++i) note_data[i].message = note_messages[i].c_str();
        note_count = note_data.size();
        notes = note_data.empty() ? nullptr : note_data.data();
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
        for (std::size_t i = 0; i < shape_data.size(); ++i) {
            shape_data[i].name = shape_names[i].c_str();
            shape_data[i].positions = shape_positions[i].data();
            shape_data[i].normals = shape_normals[i].empty() ? nullptr : shape_normals[i].data();
        }
        shape_count = shape_data.size();
        shapes = shape_data.empty() ? nullptr : shape_data.data();
    }
};

/// assimp's file access, narrowed: the model, and the files it names only inside the root (an
/// MD3's skin, an X3D inline); none larger than the limit, none opened for writing. The model
/// may be given as a text in memory, read instead of the file (a Collada file's morph
/// controllers rewritten: collada_morph.hpp).
class BoundedIOSystem : public Assimp::DefaultIOSystem {
public:
    BoundedIOSystem(fs::path model, fs::path root, std::uint64_t max_bytes, const std::string& model_text)
        : model_(std::move(model)), root_(std::move(root)), max_bytes_(max_bytes), model_text_(model_text) {}
    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (std::strchr(mode, 'w') != nullptr || std::strchr(mode, 'a') != nullptr) return nullptr;
        if (!model_text_.empty() && is_model(file))
            return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(model_text_.data()), model_text_.size());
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
    const std::string& model_text_;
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

/// An instance's transform as applied to its vertices: the matrix, and for normals its cofactor
/// matrix and the sign of its determinant.
struct Placement {
    Matrix t;
    double determinant = 0.0;  // declared before cofactors, whose initialiser sets it
    std::array<double, 9> cofactors;
    explicit Placement(const Matrix& m) : t(m), cofactors(normal_matrix(m, determinant)) {}

    /// Writes the placed position's 3 floats to `out`.
    void point(const aiVector3D& p, float* out) const {
        for (int row = 0; row < 3; ++row)
            out[row] = static_cast<float>(at(t, row, 0) * p.x + at(t, row, 1) * p.y + at(t, row, 2) * p.z + at(t, row, 3));
    }
    /// Writes the placed unit normal's 3 floats to `out` (0 for a zero normal).
    void normal(const aiVector3D& n, float* out) const {
        std::array<double, 3> q{};
        for (int row = 0; row < 3; ++row)
            q[static_cast<std::size_t>(row)] = cofactors[static_cast<std::size_t>(row * 3)] * n.x +
                                               cofactors[static_cast<std::size_t>(row * 3 + 1)] * n.y +
                                               cofactors[static_cast<std::size_t>(row * 3 + 2)] * n.z;
        const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        const double s = len > 0.0 ? (determinant < 0.0 ? -1.0 : 1.0) / len : 0.0;
        for (std::size_t c = 0; c < 3; ++c) out[c] = static_cast<float>(q[c] * s);
    }
};

void append_instance(const aiMesh& mesh, const Instance& instance, bool with_texcoords, bool with_colors, Result& r) {
    const Placement place(instance.transform);
    const double det = place.determinant;
    const auto base = static_cast<std::uint32_t>(r.position_data.size() / 3);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
        r.position_data.resize(r.position_data.size() + 3);
        place.point(mesh.mVertices[v], &r.position_data[r.position_data.size() - 3]);
        if (mesh.mNormals != nullptr) {
            r.normal_data.resize(r.normal_data.size() + 3);
            place.normal(mesh.mNormals[v], &r.normal_data[r.normal_data.size() - 3]);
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

/// The blend shapes of the flattened scene, and which shape each anim mesh of a mesh feeds.
struct ShapeTable {
    std::vector<std::string> names;
    std::vector<float> weights;
    std::map<unsigned, std::vector<std::size_t>> of_mesh;  ///< mesh index -> shape of each anim mesh
};

/// Groups the anim meshes of the drawn meshes into shapes, in order of first appearance (instance
/// order, then each mesh's anim-mesh order). A shape is known by its name: the k-th anim mesh
/// named N in a mesh joins the k-th shape named N (an FBX channel's in-between shapes share the
/// channel's name), so two meshes moved by one FBX channel or Collada target move together. An
/// unnamed anim mesh joins the unnamed shape of its index within its mesh (SortByPType's split
/// parts carry no names). The weight is that of the shape's first anim mesh.
ShapeTable group_shapes(const aiScene& scene, const std::vector<Instance>& instances) {
    ShapeTable table;
    std::map<std::string, std::size_t> index_of;
    for (const Instance& i : instances) {
        const aiMesh& mesh = *scene.mMeshes[i.mesh];
        if (mesh.mNumAnimMeshes == 0 || mesh.mAnimMeshes == nullptr || table.of_mesh.count(i.mesh) != 0) continue;
        std::vector<std::size_t>& slots = table.of_mesh[i.mesh];
        std::map<std::string, unsigned> seen;  // anim meshes of this name so far in this mesh
        for (unsigned a = 0; a < mesh.mNumAnimMeshes; ++a) {
            const aiAnimMesh& anim = *mesh.mAnimMeshes[a];
            const std::string name(anim.mName.C_Str(), anim.mName.length);
            // Name, NUL, then the occurrence (or an unnamed one's index): a name holds no NUL
            // (aiString is NUL-terminated), so named and unnamed keys never collide.
            std::string key = name;
            key.push_back('\0');
            key += std::to_string(name.empty() ? a : seen[name]++);
            const auto [it, added] = index_of.emplace(key, table.names.size());
            if (added) {
                table.names.push_back(name);
                table.weights.push_back(anim.mWeight);
            }
            slots.push_back(it->second);
        }
    }
    return table;
}

/// Every anim mesh must have its mesh's vertex count (the importers copy the mesh's layout; a
/// Collada target is a mesh of its own and may not): checked on the importer's scene, before a
/// post-processing step indexes an anim mesh by the mesh's vertices.
bool check_anim_meshes(const aiScene& scene, Result& r) {
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[m];
        if (mesh.mAnimMeshes == nullptr) continue;
        for (unsigned a = 0; a < mesh.mNumAnimMeshes; ++a) {
            const aiAnimMesh* anim = mesh.mAnimMeshes[a];
            if (anim != nullptr && anim->mNumVertices == mesh.mNumVertices) continue;
            r.fail(1, "blend shape '" + std::string(anim != nullptr ? anim->mName.C_Str() : "") + "' of mesh '" +
                          mesh.mName.C_Str() + "' has " + std::to_string(anim != nullptr ? anim->mNumVertices : 0) +
                          " vertices; the mesh has " + std::to_string(mesh.mNumVertices));
            return false;
        }
    }
    return true;
}

constexpr std::size_t k_max_shapes = 65536;

/// The shapes over the built base: each a copy of the base's positions and normals, with the
/// vertices of every instance its anim meshes move placed by that instance's transform. Counted
/// first: a shape drawn costs another copy of the vertices and, once mmm makes a key of it, of
/// the indices, so shapes × vertices and shapes × triangles are held to the limits.
bool build_shapes(const aiScene& scene, const std::vector<Instance>& instances, const mmm_assimp_limits& limits, Result& r) {
    const ShapeTable table = group_shapes(scene, instances);
    if (table.names.empty()) return true;
    const std::uint64_t shapes = table.names.size(), vertices = r.position_data.size() / 3, triangles = r.index_data.size() / 3;
    const auto fits = [&](std::uint64_t per_shape, std::uint64_t limit) { return per_shape == 0 || shapes <= limit / per_shape; };
    if (shapes > k_max_shapes || !fits(vertices, limits.max_vertices) || !fits(triangles, limits.max_triangles)) {
        const std::string n = std::to_string(shapes);
        r.fail(2, "the scene's " + n + " blend shapes would hold " + n + " × " + std::to_string(vertices) + " vertices and " + n +
                      " × " + std::to_string(triangles) + " triangles, more than the " + std::to_string(limits.max_vertices) +
                      " vertices or " + std::to_string(limits.max_triangles) + " triangles allowed (and at most " +
                      std::to_string(k_max_shapes) + " shapes)");
        return false;
    }
    r.shape_names = table.names;
    r.shape_positions.assign(table.names.size(), r.position_data);
    r.shape_normals.assign(table.names.size(), r.normal_data);
    std::size_t first = 0;  // the instance's first vertex in the flattened scene
    for (const Instance& i : instances) {
        const aiMesh& mesh = *scene.mMeshes[i.mesh];
        if ((mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
        const auto slots = table.of_mesh.find(i.mesh);
        if (slots != table.of_mesh.end()) {
            const Placement place(i.transform);
            for (unsigned a = 0; a < mesh.mNumAnimMeshes; ++a) {
                const aiAnimMesh& anim = *mesh.mAnimMeshes[a];
                float* positions = r.shape_positions[slots->second[a]].data() + 3 * first;
                float* normals = r.shape_normals[slots->second[a]].data() + 3 * first;
                for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
                    if (anim.mVertices != nullptr) place.point(anim.mVertices[v], positions + 3 * v);
                    if (anim.mNormals != nullptr && mesh.mNormals != nullptr) place.normal(anim.mNormals[v], normals + 3 * v);
                }
            }
        }
        first += mesh.mNumVertices;
    }
    for (std::size_t s = 0; s < table.names.size(); ++s) r.shape_data.push_back(mmm_assimp_shape{nullptr, table.weights[s], nullptr, nullptr});
    return true;
}

void build(const aiScene& scene, const std::vector<Instance>& instances, const mmm_assimp_limits& limits, Result& r) {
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
    if (!build_shapes(scene, instances, limits, r)) return;
    read_materials(scene, r);
}

std::string lower_extension(const char* path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return ext;
}

/// The file's bytes, up to `max_bytes` (false when it cannot be read or is larger).
bool read_text(const char* path, std::uint64_t max_bytes, std::string& out) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(fs::path(path), ec);
    if (!in || ec || size > max_bytes) return false;
    out.resize(static_cast<std::size_t>(size));
    return static_cast<bool>(in.read(out.data(), static_cast<std::streamsize>(out.size())));
}

/// A Collada file's morph controllers, which assimp 5.2 cannot read: checked, and the text
/// assimp reads written, before it reads (collada_morph.hpp). False when the file is refused.
bool prepare_morphs(const char* path, const std::string& ext, const mmm_assimp_limits& limits,
                    mmm::collada_morph::Morphs& morphs, Result& r) {
    std::string text;
    if (ext != ".dae" || !read_text(path, limits.max_file_bytes, text) || text.find("<morph") == std::string::npos) return true;
    const bool ok = morphs.prepare(text, k_max_shapes);
    r.add_notes(morphs.notes());
    if (!ok) r.fail(3, "");
    return ok;
}

void read(const char* path, const mmm_assimp_limits& limits, Result& r) {
    Assimp::Importer importer;
    const std::string ext = lower_extension(path);
    const std::size_t which = importer.GetImporterIndex(ext.c_str());
    if (const aiImporterDesc* desc = which == static_cast<std::size_t>(-1) ? nullptr : importer.GetImporterInfo(which))
        r.importer_name = desc->mName;
    mmm::collada_morph::Morphs morphs;
    if (!prepare_morphs(path, ext, limits, morphs, r)) return;
    std::error_code ec;
    auto* io = new BoundedIOSystem(fs::weakly_canonical(fs::path(path), ec), fs::weakly_canonical(fs::path(limits.root), ec),
                                   limits.max_file_bytes, morphs.rewritten());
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
    if (!morphs.rewritten().empty()) {
        // The importer's scene is this importer's own, not shared: the targets join its meshes
        // before post-processing, so they are split and carried as FBX's anim meshes are.
        const std::size_t before = morphs.notes().size();
        const bool placed = morphs.attach(const_cast<aiScene&>(*scene), limits.max_vertices);
        r.add_notes(std::vector<mmm::collada_morph::Note>(morphs.notes().begin() + static_cast<std::ptrdiff_t>(before), morphs.notes().end()));
        if (!placed) {
            r.fail(3, "");
            return;
        }
    }
    if (!check_anim_meshes(*scene, r)) return;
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
    build(*scene, instances, limits, r);
}

}  // namespace

/// What a read returns when not even its result can be allocated.
const mmm_assimp_scene k_out_of_memory{2, "out of memory", "", 0, nullptr, nullptr, nullptr, nullptr,
                                       0, nullptr, nullptr, 0, nullptr, 0, 0, 0, 0, nullptr, 0, nullptr};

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

const char* mmm_assimp_importer_name(const char* path) {
    static thread_local std::string name;
    name.clear();
    try {
        const Assimp::Importer importer;
        const std::size_t which = importer.GetImporterIndex(lower_extension(path).c_str());
        if (const aiImporterDesc* desc = which == static_cast<std::size_t>(-1) ? nullptr : importer.GetImporterInfo(which))
            name = desc->mName;
    } catch (...) {
        name.clear();
    }
    return name.c_str();
}

void mmm_assimp_release(const mmm_assimp_scene* scene) {
    if (scene == nullptr || scene == &k_out_of_memory) return;
    delete static_cast<const Result*>(scene);
}

}  // extern "C"
