// Quake II MD2 reader: validate the whole file first, then decode every frame into a mesh of one
// shared layout. md2.hpp states the conventions; loaders/README.md gives their reasons.
//
// The file layout (all little-endian): a 68-byte header of 17 int32 (ident, version, skinwidth,
// skinheight, framesize, num_skins, num_xyz, num_st, num_tris, num_glcmds, num_frames, ofs_skins,
// ofs_st, ofs_tris, ofs_frames, ofs_glcmds, ofs_end); skins of 64 bytes (NUL-terminated names);
// st pairs of int16; triangles of 3 uint16 vertex and 3 uint16 st indices; frames of
// float scale[3], float translate[3], char name[16], then num_xyz of (uint8 x, y, z, normal).
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <unordered_map>

#include "io/binary_checks.hpp"
#include "io/case_variants.hpp"
#include "io/skin_lookup.hpp"
#include "io/line_cursor.hpp"
#include "io/mesh_build.hpp"
#include "io/text_check.hpp"
#include "mmm/core/file_io.hpp"
#include "mmm/loaders/asset_path.hpp"
#include "mmm/loaders/md2.hpp"

namespace mmm::loaders {

namespace {

using detail::load_f32;
using detail::load_i32;
using detail::load_u16;
using detail::name_at;
using detail::skin_material;
using detail::SkinChoice;
using detail::skin_named_after;
using detail::stored_skin;

constexpr std::size_t k_header_bytes = 68;
constexpr std::size_t k_skin_bytes = 64;
constexpr std::size_t k_st_bytes = 4;
constexpr std::size_t k_triangle_bytes = 12;
constexpr std::size_t k_frame_header_bytes = 40;
constexpr std::size_t k_frame_name_bytes = 16;
constexpr std::size_t k_normal_count = 162;
/// The vertices of all frames together (frames x mmm vertices per frame), and likewise their
/// triangles: 4M each, at most about 200 MB of meshes. A real model has about 10^5 (sydney.md2:
/// 198 x 482 vertices, 198 x 679 triangles); the cap keeps a small hostile file (many frames,
/// many triangles) from asking for gigabytes.
constexpr std::uint64_t k_max_output_vertices = std::uint64_t{1} << 22;

// Header field offsets.
enum Field : std::size_t {
    f_ident = 0, f_version = 4, f_skinwidth = 8, f_skinheight = 12, f_framesize = 16, f_num_skins = 20,
    f_num_xyz = 24, f_num_st = 28, f_num_tris = 32, f_num_glcmds = 36, f_num_frames = 40, f_ofs_skins = 44,
    f_ofs_st = 48, f_ofs_tris = 52, f_ofs_frames = 56, f_ofs_glcmds = 60, f_ofs_end = 64,
};

/// The header's counts and offsets, range-checked (so they fit std::size_t arithmetic).
struct Header {
    std::size_t skin_width = 0, skin_height = 0;
    std::size_t skins = 0, xyz = 0, st = 0, tris = 0, frames = 0, glcmds = 0;
    std::size_t ofs_skins = 0, ofs_st = 0, ofs_tris = 0, ofs_frames = 0, ofs_glcmds = 0;
    std::size_t frame_bytes() const { return k_frame_header_bytes + 4 * xyz; }
};

/// Checks the file and records the first error. Every read of `bytes` below is inside a range
/// the checks before it have proved to be in the file.
class Validator : public detail::BinaryChecks {
public:
    using BinaryChecks::BinaryChecks;

    bool check(Header& h) {
        return check_magic() && check_header(h) && check_sections(h) && check_skins(h) && check_triangles(h) &&
               check_frames(h);
    }

private:
    bool check_magic() {
        if (bytes_.size() < k_header_bytes)
            return fail(core::DiagCode::malformed_statement, 0, "the file is shorter than the 68-byte MD2 header (" +
                                                              file_size() + ")");
        if (bytes_.substr(0, 4) != "IDP2")
            return fail(core::DiagCode::wrong_format, f_ident, "not an MD2 file (the magic number is not \"IDP2\")");
        if (const std::int32_t version = load_i32(bytes_, f_version); version != 8)
            return fail(core::DiagCode::wrong_format, f_version, "MD2 version " + std::to_string(version) + ", expected 8");
        return true;
    }

    // The maxima: skins as in Quake II; vertex and st counts as far as the triangles' 16-bit
    // indices reach; a skin side of 32768 texels. The sizes of the arrays are bounded by the
    // file (check_sections) and the output by k_max_output_vertices.
    bool check_header(Header& h) {
        if (!count(f_skinwidth, "skinwidth", 1, 32768, h.skin_width) ||
            !count(f_skinheight, "skinheight", 1, 32768, h.skin_height) ||
            !count(f_num_skins, "num_skins", 0, 32, h.skins) || !count(f_num_xyz, "num_xyz", 1, 65536, h.xyz) ||
            !count(f_num_st, "num_st", 1, 65536, h.st) || !count(f_num_tris, "num_tris", 1, INT32_MAX, h.tris) ||
            !count(f_num_glcmds, "num_glcmds", 0, INT32_MAX, h.glcmds) ||
            !count(f_num_frames, "num_frames", 1, INT32_MAX, h.frames))
            return false;
        if (const std::int64_t framesize = load_i32(bytes_, f_framesize);
            framesize != static_cast<std::int64_t>(h.frame_bytes()))
            return fail(core::DiagCode::malformed_statement, f_framesize,
                        "framesize " + std::to_string(framesize) + " does not match num_xyz " + std::to_string(h.xyz) +
                            " (40 + 4 * num_xyz = " + std::to_string(h.frame_bytes()) + ")");
        return offset(f_ofs_skins, "ofs_skins", h.ofs_skins) && offset(f_ofs_st, "ofs_st", h.ofs_st) &&
               offset(f_ofs_tris, "ofs_tris", h.ofs_tris) && offset(f_ofs_frames, "ofs_frames", h.ofs_frames) &&
               offset(f_ofs_glcmds, "ofs_glcmds", h.ofs_glcmds);
    }

    bool check_sections(const Header& h) {
        return section(f_num_skins, "num_skins", h.skins, "skins", k_skin_bytes, h.ofs_skins) &&
               section(f_num_st, "num_st", h.st, "texture coordinates", k_st_bytes, h.ofs_st) &&
               section(f_num_tris, "num_tris", h.tris, "triangles", k_triangle_bytes, h.ofs_tris) &&
               section(f_num_frames, "num_frames", h.frames, "frames", h.frame_bytes(), h.ofs_frames) &&
               section(f_num_glcmds, "num_glcmds", h.glcmds, "GL commands", 4, h.ofs_glcmds);
    }

    bool check_skins(const Header& h) {
        for (std::size_t i = 0; i < h.skins; ++i)
            if (!name_ends(h.ofs_skins + i * k_skin_bytes, k_skin_bytes, "the name of skin " + std::to_string(i)))
                return false;
        return true;
    }

    bool check_triangles(const Header& h) {
        for (std::size_t t = 0; t < h.tris; ++t) {
            const std::size_t at = h.ofs_tris + t * k_triangle_bytes;
            for (std::size_t k = 0; k < 6; ++k) {
                const bool is_vertex = k < 3;
                const std::size_t index = load_u16(bytes_, at + 2 * k);
                const std::size_t limit = is_vertex ? h.xyz : h.st;
                if (index < limit) continue;
                return fail(core::DiagCode::index_out_of_range, at + 2 * k,
                            "triangle " + std::to_string(t) + ": " + (is_vertex ? "vertex" : "st") + " index " +
                                std::to_string(index) + " is out of range (" + (is_vertex ? "num_xyz " : "num_st ") +
                                std::to_string(limit) + ")");
            }
        }
        return true;
    }

    bool check_frames(const Header& h) {
        for (std::size_t f = 0; f < h.frames; ++f) {
            const std::size_t at = h.ofs_frames + f * h.frame_bytes();
            for (std::size_t k = 0; k < 6; ++k)
                if (!std::isfinite(load_f32(bytes_, at + 4 * k)))
                    return fail(core::DiagCode::non_finite_number, at + 4 * k,
                                "frame " + std::to_string(f) + ": " + (k < 3 ? "scale" : "translate") + " is not finite");
            for (std::size_t k = 0; k < 3; ++k)  // the largest coordinate, byte 255, must be a float
                if (255.0 * std::abs(double(load_f32(bytes_, at + 4 * k))) + std::abs(double(load_f32(bytes_, at + 12 + 4 * k))) >
                    double(std::numeric_limits<float>::max()))
                    return fail(core::DiagCode::non_finite_number, at + 4 * k,
                                "frame " + std::to_string(f) + ": scale and translate overflow a float");
            if (!name_ends(at + 24, k_frame_name_bytes, "the name of frame " + std::to_string(f))) return false;
            for (std::size_t v = 0; v < h.xyz; ++v) {
                const std::size_t normal_at = at + k_frame_header_bytes + 4 * v + 3;
                const auto normal = static_cast<unsigned char>(bytes_[normal_at]);
                if (normal < k_normal_count) continue;
                return fail(core::DiagCode::index_out_of_range, normal_at,
                            "frame " + std::to_string(f) + ", vertex " + std::to_string(v) + ": normal index " +
                                std::to_string(normal) + " is not in the 162-entry table");
            }
        }
        return true;
    }
};

/// The shared layout: mmm vertex u is the pair (vertex[u], st[u]); `indices` in mmm's winding.
struct Layout {
    std::vector<std::uint16_t> vertex, st;
    std::vector<std::uint32_t> indices;
};

/// Unique (vertex, st) pairs in order of first appearance, each MD2 triangle (a, b, c) visited
/// as (a, c, b): MD2's clockwise front faces become mmm's counter-clockwise ones.
Layout build_layout(std::string_view bytes, const Header& h) {
    Layout layout;
    layout.indices.reserve(3 * h.tris);
    std::unordered_map<std::uint32_t, std::uint32_t> number;
    number.reserve(3 * h.tris);
    for (std::size_t t = 0; t < h.tris; ++t) {
        const std::size_t at = h.ofs_tris + t * k_triangle_bytes;
        constexpr std::size_t order[3] = {0, 2, 1};
        for (const std::size_t k : order) {
            const std::uint16_t v = load_u16(bytes, at + 2 * k), st = load_u16(bytes, at + 6 + 2 * k);
            const auto [it, added] = number.try_emplace(std::uint32_t{v} << 16 | st, std::uint32_t(layout.vertex.size()));
            if (added) {
                layout.vertex.push_back(v);
                layout.st.push_back(st);
            }
            layout.indices.push_back(it->second);
        }
    }
    return layout;
}

glm::vec3 to_mmm_axes(glm::vec3 p, bool y_up) { return y_up ? glm::vec3(p.x, p.z, -p.y) : p; }

struct FrameData {
    std::vector<glm::vec3> positions;  // per MD2 vertex, in mmm's axes
    std::vector<std::uint8_t> normal_index;
};

/// Position = byte * scale + translate, in double, rounded once to float.
FrameData decode_frame(std::string_view bytes, const Header& h, std::size_t f, bool y_up) {
    const std::size_t at = h.ofs_frames + f * h.frame_bytes();
    double scale[3], translate[3];
    for (std::size_t k = 0; k < 3; ++k) {
        scale[k] = load_f32(bytes, at + 4 * k);
        translate[k] = load_f32(bytes, at + 12 + 4 * k);
    }
    FrameData data;
    data.positions.resize(h.xyz);
    data.normal_index.resize(h.xyz);
    for (std::size_t v = 0; v < h.xyz; ++v) {
        const std::size_t p = at + k_frame_header_bytes + 4 * v;
        glm::vec3 q;
        for (int k = 0; k < 3; ++k)
            q[k] = static_cast<float>(static_cast<unsigned char>(bytes[p + std::size_t(k)]) * scale[k] + translate[k]);
        data.positions[v] = to_mmm_axes(q, y_up);
        data.normal_index[v] = static_cast<std::uint8_t>(bytes[p + 3]);
    }
    return data;
}

/// u = s / skinwidth, v = 1 - t / skinheight, in double, rounded once.
std::vector<glm::vec2> decode_texcoords(std::string_view bytes, const Header& h) {
    std::vector<glm::vec2> uv(h.st);
    for (std::size_t i = 0; i < h.st; ++i) {
        const auto s = static_cast<std::int16_t>(load_u16(bytes, h.ofs_st + 4 * i));
        const auto t = static_cast<std::int16_t>(load_u16(bytes, h.ofs_st + 4 * i + 2));
        uv[i] = glm::vec2(static_cast<float>(double(s) / double(h.skin_width)),
                          static_cast<float>(1.0 - double(t) / double(h.skin_height)));
    }
    return uv;
}

/// The mesh of one frame with the table's normals.
void fill_from_table(Mesh& mesh, const Layout& layout, const FrameData& frame, const std::vector<glm::vec2>& uv,
                     bool y_up) {
    const std::span<const glm::vec3, 162> table = md2_normal_table();
    const std::size_t n = layout.vertex.size();
    mesh.positions.resize(n);
    mesh.texcoords.resize(n);
    mesh.normals.resize(n);
    for (std::size_t u = 0; u < n; ++u) {
        mesh.positions[u] = frame.positions[layout.vertex[u]];
        mesh.texcoords[u] = uv[layout.st[u]];
        mesh.normals[u] = to_mmm_axes(table[frame.normal_index[layout.vertex[u]]], y_up);
    }
    mesh.indices = layout.indices;
}

/// The mesh of one frame with area-weighted normals: the OBJ reader's own builder, fed the same
/// corners in the same order, numbers the vertices as build_layout does.
void fill_area_weighted(Mesh& mesh, const Layout& layout, const FrameData& frame, const std::vector<glm::vec2>& uv) {
    detail::MeshBuilder builder;
    builder.reserve(detail::StatementCounts{frame.positions.size(), uv.size(), 0, layout.indices.size() / 3});
    for (const glm::vec3& p : frame.positions) builder.raw.positions_raw.push_back(p);
    for (const glm::vec2& t : uv) builder.raw.texcoords_raw.push_back(t);
    mesh.indices.reserve(layout.indices.size());
    for (const std::uint32_t u : layout.indices)
        mesh.indices.push_back(builder.unify(detail::UnifiedKey{layout.vertex[u], layout.st[u], -1, 0}));
    builder.build(mesh, true);
}

Md2Model decode(std::string_view bytes, const Header& h, const Layout& layout, const Md2Options& options,
                const std::string& skin_override) {
    Md2Model model;
    model.skin_width = static_cast<int>(h.skin_width);
    model.skin_height = static_cast<int>(h.skin_height);
    for (std::size_t i = 0; i < h.skins; ++i) model.skins.push_back(name_at(bytes, h.ofs_skins + i * k_skin_bytes, k_skin_bytes));
    model.skin = !skin_override.empty() ? skin_override : model.skins.empty() ? std::string() : model.skins.front();
    model.md2_vertex_count = h.xyz;
    model.texcoord_count = h.st;
    model.vertex_xyz.assign(layout.vertex.begin(), layout.vertex.end());
    model.vertex_st.assign(layout.st.begin(), layout.st.end());
    const std::vector<glm::vec2> uv = decode_texcoords(bytes, h);
    const std::vector<Material> materials = skin_material(model.skin);
    model.frames.resize(h.frames);
    std::vector<std::string> names(h.frames);
    for (std::size_t f = 0; f < h.frames; ++f) {
        Md2Frame& frame = model.frames[f];
        frame.name = names[f] = name_at(bytes, h.ofs_frames + f * h.frame_bytes() + 24, k_frame_name_bytes);
        const FrameData data = decode_frame(bytes, h, f, options.y_up);
        Mesh& mesh = frame.mesh;
        if (options.normals == Md2Normals::table) fill_from_table(mesh, layout, data, uv, options.y_up);
        else fill_area_weighted(mesh, layout, data, uv);
        mesh.materials = materials;
        mesh.triangle_material.assign(layout.indices.size() / 3, materials.empty() ? -1 : 0);
        mesh.groups.push_back(Group{frame.name, 0, static_cast<std::uint32_t>(layout.indices.size() / 3)});
        mesh.position_count = h.xyz;
        mesh.texcoord_count = h.st;
        mesh.normal_count = options.normals == Md2Normals::table ? h.xyz : 0;
    }
    model.animations = group_md2_animations(names);
    return model;
}


Md2Result parse(std::string_view bytes, const std::string& file_name, const Md2Options& options,
                const std::string& skin) {
    Md2Result result;
    Header h;
    if (!Validator(bytes, file_name, result.diagnostics).check(h)) return result;
    const Layout layout = build_layout(bytes, h);
    if (!detail::frames_fit(f_num_frames, h.frames, layout.vertex.size(), "vertices", k_max_output_vertices, file_name, result.diagnostics) ||
        !detail::frames_fit(f_num_frames, h.frames, h.tris, "triangles", k_max_output_vertices, file_name, result.diagnostics))
        return result;
    result.model = decode(bytes, h, layout, options, skin);
    return result;
}

}  // namespace

const Md2Animation* Md2Model::find_animation(std::string_view name) const {
    const auto it = std::find_if(animations.begin(), animations.end(), [&](const Md2Animation& a) { return a.name == name; });
    return it == animations.end() ? nullptr : &*it;
}

std::vector<const Mesh*> Md2Model::animation_meshes(std::string_view name) const {
    std::vector<const Mesh*> meshes;
    if (const Md2Animation* a = find_animation(name))
        for (std::size_t f = a->first_frame; f < a->first_frame + a->frame_count; ++f) meshes.push_back(&frames[f].mesh);
    return meshes;
}

std::vector<Md2Animation> group_md2_animations(std::span<const std::string> frame_names) {
    std::vector<Md2Animation> animations;
    for (std::size_t f = 0; f < frame_names.size(); ++f) {
        const std::string& full = frame_names[f];
        const std::size_t end = full.find_last_not_of("0123456789");
        // A name of digits only keeps them all: stripping would leave nothing to group by.
        const std::string name = end == std::string::npos ? full : full.substr(0, end + 1);
        if (animations.empty() || animations.back().name != name) animations.push_back(Md2Animation{name, f, 0});
        ++animations.back().frame_count;
    }
    return animations;
}

Md2Result parse_md2(std::string_view bytes, const std::string& file_name, const Md2Options& options) {
    return parse(bytes, file_name, options, options.skin);
}

Md2Result read_md2(const std::filesystem::path& path, const Md2Options& options) {
    std::string bytes;
    std::string message;
    const core::ReadStatus status = core::read_whole_file(path, options.limits.max_file_bytes, bytes, message);
    if (status != core::ReadStatus::ok) {
        Md2Result failed;
        failed.diagnostics.push_back(detail::read_failure(path.string(), status, message));
        return failed;
    }
    // The skin needs the file's folder, so it is resolved here, after the names are validated
    // (an invalid file fails in parse whatever the skin).
    Md2Result result = parse(bytes, path.string(), options, options.skin);
    if (!result.ok() || !options.skin.empty()) return result;
    const SkinChoice skin = result.model.skins.empty()
                                ? skin_named_after(path)
                                : stored_skin(path, result.model.skins.front(), effective_asset_root(options.asset_root, path));
    if (skin.warning) result.diagnostics.push_back(*skin.warning);
    if (!result.ok()) {
        result.model = {};
        return result;
    }
    if (skin.path.empty()) return result;
    result.model.skin = skin.path;
    const std::vector<Material> materials = skin_material(skin.path);
    for (Md2Frame& frame : result.model.frames) {
        frame.mesh.materials = materials;
        frame.mesh.triangle_material.assign(frame.mesh.triangle_count(), 0);
    }
    return result;
}

}  // namespace mmm::loaders
