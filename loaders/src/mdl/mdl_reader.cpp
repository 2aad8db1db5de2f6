// Quake I MDL reader: validate the whole file first, then decode every pose into a mesh of one
// shared layout. mdl.hpp states the conventions.
//
// The file layout (all little-endian; no offsets, each section follows the one before): an
// 84-byte header (ident "IDPO", version 6, float scale[3], translate[3], boundingradius,
// eyeposition[3], int32 numskins, skinwidth, skinheight, numverts, numtris, numframes, synctype,
// flags, float size); numskins skins, each int32 type then (0) skinwidth x skinheight bytes or
// (1) int32 n, float intervals[n], n pictures; numverts texture coordinates (int32 onseam, s, t);
// numtris triangles (int32 facesfront, vertex[3]); numframes frames, each int32 type then (0) a
// pose or (1) int32 n, bytes bboxmin[4], bboxmax[4], float intervals[n], n poses. A pose is
// bboxmin[4], bboxmax[4], char name[16], then numverts of (uint8 x, y, z, lightnormalindex).
#include <cmath>
#include <limits>
#include <span>

#include "io/binary_checks.hpp"
#include "io/mesh_build.hpp"
#include "io/skin_lookup.hpp"
#include "mmm/core/file_io.hpp"
#include "mmm/loaders/mdl.hpp"

namespace mmm::loaders {

namespace {

using detail::load_f32;
using detail::load_i32;
using detail::name_at;

constexpr std::size_t k_header_bytes = 84;
constexpr std::size_t k_st_bytes = 12;
constexpr std::size_t k_triangle_bytes = 16;
constexpr std::size_t k_pose_header_bytes = 24;  // bboxmin, bboxmax, name[16]
constexpr std::size_t k_pose_name_at = 8;
constexpr std::size_t k_name_bytes = 16;
constexpr std::size_t k_normal_count = 162;
/// The vertices (and likewise the triangles) of all poses together, as an MD2's: 4M each.
constexpr std::uint64_t k_max_output_vertices = std::uint64_t{1} << 22;
// mmm's maxima, above Quake's (1024 vertices, 2048 triangles, 256 frames) and its successors'.
constexpr std::int64_t k_max_verts = 65536, k_max_tris = std::int64_t{1} << 20, k_max_frames = 65536;

// Header field offsets.
enum Field : std::size_t {
    f_ident = 0, f_version = 4, f_scale = 8, f_translate = 20, f_radius = 32, f_eye = 36, f_num_skins = 48,
    f_skinwidth = 52, f_skinheight = 56, f_num_verts = 60, f_num_tris = 64, f_num_frames = 68, f_synctype = 72,
    f_flags = 76, f_size = 80,
};

struct SkinAt {
    bool group = false;
    std::size_t count = 1, intervals_at = 0, pictures_at = 0;
};

struct EntryAt {
    bool group = false;
    std::size_t first_pose = 0, count = 1, intervals_at = 0, bounds_at = 0;
};

/// The header's counts and where each section is, range-checked.
struct Header {
    std::size_t skin_width = 0, skin_height = 0, verts = 0, tris = 0, frames = 0;
    std::size_t ofs_st = 0, ofs_tris = 0;
    std::vector<SkinAt> skins;
    std::vector<EntryAt> entries;
    std::vector<std::size_t> poses;  ///< where each pose starts
    std::size_t skin_bytes() const { return skin_width * skin_height; }
    std::size_t pose_bytes() const { return k_pose_header_bytes + 4 * verts; }
};

/// What the magic number says a file is, when it is not Quake's MDL.
std::string other_format(std::string_view magic) {
    if (magic == "IDST" || magic == "IDSQ")
        return "a Half-Life MDL (magic \"" + std::string(magic) + "\"), not Quake I's";
    if (magic.substr(0, 3) == "MDL" && magic[3] >= '2' && magic[3] <= '7')
        return "a 3D GameStudio MDL (magic \"" + std::string(magic) + "\"), not Quake I's";
    return "not a Quake I MDL file (the magic number is not \"IDPO\")";
}

/// Checks the file and records the first error. Every read of `bytes` below is inside a range
/// the checks before it have proved to be in the file.
class Validator : public detail::BinaryChecks {
public:
    using BinaryChecks::BinaryChecks;

    bool check(Header& h) {
        return check_magic() && check_header(h) && check_skins(h) && check_texcoords(h) && check_triangles(h) &&
               check_frames(h);
    }

private:
    std::size_t at_ = k_header_bytes;  // the next section's start

    /// `n` bytes from at_ (the section `what`, counted by the field at `count_at`, `n` being
    /// `how` when that is not "") in the file.
    bool take(std::size_t count_at, std::uint64_t n, const std::string& what, std::size_t& start, const char* how = "") {
        const std::uint64_t end = std::uint64_t{at_} + n;
        if (end > bytes_.size())
            return fail(core::DiagCode::malformed_statement, count_at,
                        what + " (" + how + (*how ? " = " : "") + std::to_string(n) + " bytes from byte " + std::to_string(at_) +
                            ") ends at byte " + std::to_string(end) + ", past the end of the file (" + file_size() + ")");
        start = at_;
        at_ = static_cast<std::size_t>(end);
        return true;
    }

    bool check_magic() {
        if (bytes_.size() < k_header_bytes)
            return fail(core::DiagCode::malformed_statement, 0,
                        "the file is shorter than the 84-byte MDL header (" + file_size() + ")");
        if (const std::string_view magic = bytes_.substr(0, 4); magic != "IDPO")
            return fail(core::DiagCode::wrong_format, f_ident, other_format(magic));
        if (const std::int32_t version = load_i32(bytes_, f_version); version != 6)
            return fail(core::DiagCode::wrong_format, f_version, "MDL version " + std::to_string(version) + ", expected 6");
        return true;
    }

    bool check_header(Header& h) {
        for (std::size_t k = 0; k < 6; ++k)
            if (!std::isfinite(load_f32(bytes_, f_scale + 4 * k)))
                return fail(core::DiagCode::non_finite_number, f_scale + 4 * k,
                            std::string(k < 3 ? "scale" : "translate") + " is not finite");
        for (std::size_t k = 0; k < 3; ++k)  // the largest coordinate, byte 255, must be a float
            if (255.0 * std::abs(double(load_f32(bytes_, f_scale + 4 * k))) +
                    std::abs(double(load_f32(bytes_, f_translate + 4 * k))) >
                double(std::numeric_limits<float>::max()))
                return fail(core::DiagCode::non_finite_number, f_scale + 4 * k, "scale and translate overflow a float");
        std::size_t skins = 0;
        // Quake's MAX_SKINS; a skin side of 32768 texels.
        if (!count(f_num_skins, "numskins", 1, 32, skins) || !count(f_skinwidth, "skinwidth", 1, 32768, h.skin_width) ||
            !count(f_skinheight, "skinheight", 1, 32768, h.skin_height) ||
            !count(f_num_verts, "numverts", 1, k_max_verts, h.verts) || !count(f_num_tris, "numtris", 1, k_max_tris, h.tris) ||
            !count(f_num_frames, "numframes", 1, k_max_frames, h.frames))
            return false;
        h.skins.resize(skins);
        return true;
    }

    /// `n` intervals from `start`: Quake's end times, each positive and finite.
    bool check_intervals(std::size_t start, std::size_t n, const std::string& what) {
        for (std::size_t i = 0; i < n; ++i) {
            const float interval = load_f32(bytes_, start + 4 * i);
            if (!std::isfinite(interval) || !(interval > 0.0f))
                return fail(core::DiagCode::malformed_statement, start + 4 * i,
                            what + ": interval " + std::to_string(i) + " is not a positive finite number");
        }
        return true;
    }

    /// The int32 type at at_: 0 (single) or 1 (group).
    bool type(const std::string& what, bool& group) {
        std::size_t at = 0;
        if (!take(at_, 4, what + "'s type", at)) return false;
        const std::int32_t t = load_i32(bytes_, at);
        if (t != 0 && t != 1)
            return fail(core::DiagCode::malformed_statement, at,
                        what + ": type " + std::to_string(t) + " is neither 0 (single) nor 1 (group)");
        group = t == 1;
        return true;
    }

    bool check_skins(Header& h) {
        for (std::size_t i = 0; i < h.skins.size(); ++i) {
            SkinAt& s = h.skins[i];
            const std::string what = "skin " + std::to_string(i);
            if (!type(what, s.group)) return false;
            if (s.group) {
                std::size_t count_at = 0;
                if (!take(at_, 4, what + "'s picture count", count_at) ||
                    !count(count_at, "the skin group's picture count", 1, INT32_MAX, s.count) ||
                    !take(count_at, std::uint64_t{4} * s.count, what + "'s intervals", s.intervals_at) ||
                    !check_intervals(s.intervals_at, s.count, what))
                    return false;
                if (!take(count_at, std::uint64_t{s.count} * h.skin_bytes(), what + "'s pictures", s.pictures_at, "count x skinwidth x skinheight")) return false;
            } else if (!take(f_skinwidth, h.skin_bytes(), what, s.pictures_at, "skinwidth x skinheight")) {
                return false;
            }
        }
        return true;
    }

    bool check_texcoords(Header& h) {
        return take(f_num_verts, std::uint64_t{h.verts} * k_st_bytes, "the texture coordinates", h.ofs_st, "numverts x 12");
    }

    bool check_triangles(Header& h) {
        if (!take(f_num_tris, std::uint64_t{h.tris} * k_triangle_bytes, "the triangles", h.ofs_tris, "numtris x 16"))
            return false;
        for (std::size_t t = 0; t < h.tris; ++t)
            for (std::size_t k = 0; k < 3; ++k) {
                const std::size_t at = h.ofs_tris + t * k_triangle_bytes + 4 + 4 * k;
                const std::int64_t index = load_i32(bytes_, at);
                if (index >= 0 && index < static_cast<std::int64_t>(h.verts)) continue;
                return fail(core::DiagCode::index_out_of_range, at,
                            "triangle " + std::to_string(t) + ": vertex index " + std::to_string(index) +
                                " is out of range (numverts " + std::to_string(h.verts) + ")");
            }
        return true;
    }

    bool check_pose(Header& h, std::size_t count_at, const std::string& what) {
        std::size_t at = 0;
        if (!take(count_at, h.pose_bytes(), what, at, "24 + 4 x numverts") ||
            !name_ends(at + k_pose_name_at, k_name_bytes, "the name of " + what))
            return false;
        for (std::size_t v = 0; v < h.verts; ++v) {
            const std::size_t normal_at = at + k_pose_header_bytes + 4 * v + 3;
            const auto normal = static_cast<unsigned char>(bytes_[normal_at]);
            if (normal < k_normal_count) continue;
            return fail(core::DiagCode::index_out_of_range, normal_at,
                        what + ", vertex " + std::to_string(v) + ": normal index " + std::to_string(normal) +
                            " is not in the 162-entry table");
        }
        h.poses.push_back(at);
        return true;
    }

    bool check_frames(Header& h) {
        for (std::size_t i = 0; i < h.frames; ++i) {
            EntryAt e;
            e.first_pose = h.poses.size();
            const std::string what = "frame " + std::to_string(i);
            if (!type(what, e.group)) return false;
            if (!e.group) {
                if (!check_pose(h, f_num_frames, what)) return false;
            } else {
                std::size_t count_at = 0;
                if (!take(at_, 12, what + "'s group header", count_at) ||
                    !count(count_at, "the frame group's pose count", 1, k_max_frames, e.count) ||
                    !take(count_at, std::uint64_t{4} * e.count, what + "'s intervals", e.intervals_at) ||
                    !check_intervals(e.intervals_at, e.count, what))
                    return false;
                e.bounds_at = count_at + 4;
                for (std::size_t p = 0; p < e.count; ++p)
                    if (!check_pose(h, count_at, what + ", pose " + std::to_string(p))) return false;
            }
            h.entries.push_back(e);
        }
        return true;
    }
};

glm::vec3 to_mmm_axes(glm::vec3 p, bool y_up) { return y_up ? glm::vec3(p.x, p.z, -p.y) : p; }

glm::vec3 load_vec3(std::string_view bytes, std::size_t at) {
    return glm::vec3(load_f32(bytes, at), load_f32(bytes, at + 4), load_f32(bytes, at + 8));
}

/// A stored vertex's position: byte * scale + translate, in double, rounded once (Z-up).
glm::vec3 decode_point(std::string_view bytes, std::size_t at, glm::dvec3 scale, glm::dvec3 translate) {
    glm::vec3 q;
    for (int k = 0; k < 3; ++k)
        q[k] = static_cast<float>(static_cast<unsigned char>(bytes[at + std::size_t(k)]) * scale[k] + translate[k]);
    return q;
}

/// The shared layout: mmm vertex u is MDL vertex `vertex[u]` on side `back[u]`.
struct Layout {
    std::vector<std::uint32_t> vertex;
    std::vector<std::uint8_t> back;
    std::vector<std::uint32_t> indices;
};

/// Unique (vertex, back side) pairs in order of first appearance, each MDL triangle (a, b, c)
/// visited as (a, c, b): MDL's clockwise front faces become mmm's counter-clockwise ones. A
/// corner is on the back side when its triangle does not face front and its vertex is on the seam.
Layout build_layout(std::string_view bytes, const Header& h) {
    Layout layout;
    layout.indices.reserve(3 * h.tris);
    std::vector<std::int32_t> number(2 * h.verts, -1);
    for (std::size_t t = 0; t < h.tris; ++t) {
        const std::size_t at = h.ofs_tris + t * k_triangle_bytes;
        const bool faces_front = load_i32(bytes, at) != 0;
        for (const std::size_t k : {0, 2, 1}) {
            const auto v = static_cast<std::uint32_t>(load_i32(bytes, at + 4 + 4 * k));
            const bool on_seam = load_i32(bytes, h.ofs_st + v * k_st_bytes) != 0;
            const std::uint8_t back = !faces_front && on_seam ? 1 : 0;
            std::int32_t& u = number[2 * v + back];
            if (u < 0) {
                u = static_cast<std::int32_t>(layout.vertex.size());
                layout.vertex.push_back(v);
                layout.back.push_back(back);
            }
            layout.indices.push_back(static_cast<std::uint32_t>(u));
        }
    }
    return layout;
}

/// GLQuake's texel centres: u = (s [+ skinwidth / 2] + 0.5) / skinwidth, v = 1 - (t + 0.5) / skinheight.
std::vector<glm::vec2> decode_texcoords(std::string_view bytes, const Header& h, const Layout& layout) {
    std::vector<glm::vec2> uv(layout.vertex.size());
    const double width = double(h.skin_width), height = double(h.skin_height);
    const double half = double(h.skin_width / 2);  // Quake's integer division
    for (std::size_t u = 0; u < uv.size(); ++u) {
        const std::size_t at = h.ofs_st + layout.vertex[u] * k_st_bytes;
        const double s = double(load_i32(bytes, at + 4)) + (layout.back[u] ? half : 0.0);
        const double t = double(load_i32(bytes, at + 8));
        uv[u] = glm::vec2(static_cast<float>((s + 0.5) / width), static_cast<float>(1.0 - (t + 0.5) / height));
    }
    return uv;
}

MdlBounds decode_bounds(std::string_view bytes, std::size_t at, glm::dvec3 scale, glm::dvec3 translate) {
    return MdlBounds{decode_point(bytes, at, scale, translate), decode_point(bytes, at + 4, scale, translate)};
}

std::vector<float> load_intervals(std::string_view bytes, std::size_t at, std::size_t n) {
    std::vector<float> intervals(n);
    for (std::size_t i = 0; i < n; ++i) intervals[i] = load_f32(bytes, at + 4 * i);
    return intervals;
}

void decode_header(std::string_view bytes, const Header& h, MdlModel& model) {
    model.scale = load_vec3(bytes, f_scale);
    model.translate = load_vec3(bytes, f_translate);
    model.bounding_radius = load_f32(bytes, f_radius);
    model.eye_position = load_vec3(bytes, f_eye);
    model.skin_width = static_cast<int>(h.skin_width);
    model.skin_height = static_cast<int>(h.skin_height);
    model.synctype = load_i32(bytes, f_synctype);
    model.flags = load_i32(bytes, f_flags);
    model.size = load_f32(bytes, f_size);
    model.mdl_vertex_count = h.verts;
    for (const SkinAt& s : h.skins) {
        MdlSkin skin;
        skin.group = s.group;
        if (s.group) skin.intervals = load_intervals(bytes, s.intervals_at, s.count);
        for (std::size_t p = 0; p < s.count; ++p) {
            const std::string_view picture = bytes.substr(s.pictures_at + p * h.skin_bytes(), h.skin_bytes());
            skin.pictures.emplace_back(picture.begin(), picture.end());
        }
        model.skins.push_back(std::move(skin));
    }
}

/// Pose `at` as a mesh of the layout, with the table's normals.
void decode_pose(std::string_view bytes, const Header& h, std::size_t at, const Layout& layout, const std::vector<glm::vec2>& uv,
                 glm::dvec3 scale, glm::dvec3 translate, bool y_up, Mesh& mesh) {
    const std::span<const glm::vec3, 162> table = md2_normal_table();
    const std::size_t n = layout.vertex.size();
    mesh.positions.resize(n);
    mesh.normals.resize(n);
    mesh.texcoords = uv;
    for (std::size_t u = 0; u < n; ++u) {
        const std::size_t p = at + k_pose_header_bytes + 4 * std::size_t{layout.vertex[u]};
        mesh.positions[u] = to_mmm_axes(decode_point(bytes, p, scale, translate), y_up);
        mesh.normals[u] = to_mmm_axes(table[static_cast<unsigned char>(bytes[p + 3])], y_up);
    }
    mesh.indices = layout.indices;
    mesh.position_count = h.verts;
    mesh.texcoord_count = h.verts;
    mesh.normal_count = h.verts;
}

MdlModel decode(std::string_view bytes, const Header& h, const Layout& layout, const MdlOptions& options) {
    MdlModel model;
    decode_header(bytes, h, model);
    const glm::dvec3 scale(model.scale), translate(model.translate);
    model.vertex_mdl = layout.vertex;
    model.vertex_back = layout.back;
    model.skin = options.skin;
    const std::vector<glm::vec2> uv = decode_texcoords(bytes, h, layout);
    const std::vector<Material> materials = detail::skin_material(options.skin);
    const std::size_t triangles = layout.indices.size() / 3;
    std::vector<std::string> names(h.poses.size());
    model.frames.resize(h.poses.size());
    for (std::size_t f = 0; f < h.poses.size(); ++f) {
        Md2Frame& frame = model.frames[f];
        frame.name = names[f] = name_at(bytes, h.poses[f] + k_pose_name_at, k_name_bytes);
        decode_pose(bytes, h, h.poses[f], layout, uv, scale, translate, options.y_up, frame.mesh);
        frame.mesh.materials = materials;
        frame.mesh.triangle_material.assign(triangles, materials.empty() ? -1 : 0);
        frame.mesh.groups.push_back(Group{frame.name, 0, static_cast<std::uint32_t>(triangles)});
        model.pose_bounds.push_back(decode_bounds(bytes, h.poses[f], scale, translate));
    }
    for (const EntryAt& e : h.entries) {
        MdlFrameEntry entry{e.group, e.first_pose, e.count, {}, {}};
        if (e.group) {
            entry.intervals = load_intervals(bytes, e.intervals_at, e.count);
            entry.bounds = decode_bounds(bytes, e.bounds_at, scale, translate);
        } else {
            entry.bounds = model.pose_bounds[e.first_pose];
        }
        model.frame_entries.push_back(std::move(entry));
    }
    model.animations = group_md2_animations(names);
    return model;
}

}  // namespace

MdlResult parse_mdl(std::string_view bytes, const std::string& file_name, const MdlOptions& options) {
    MdlResult result;
    Header h;
    if (!Validator(bytes, file_name, result.diagnostics).check(h)) return result;
    const Layout layout = build_layout(bytes, h);
    if (!detail::frames_fit(f_num_frames, h.poses.size(), layout.vertex.size(), "vertices", k_max_output_vertices, file_name,
                            result.diagnostics) ||
        !detail::frames_fit(f_num_frames, h.poses.size(), h.tris, "triangles", k_max_output_vertices, file_name,
                            result.diagnostics))
        return result;
    result.model = decode(bytes, h, layout, options);
    return result;
}

MdlResult read_mdl(const std::filesystem::path& path, const MdlOptions& options) {
    std::string bytes;
    std::string message;
    const core::ReadStatus status = core::read_whole_file(path, options.limits.max_file_bytes, bytes, message);
    if (status != core::ReadStatus::ok) {
        MdlResult failed;
        failed.diagnostics.push_back(detail::read_failure(path.string(), status, message));
        return failed;
    }
    MdlResult result = parse_mdl(bytes, path.string(), options);
    if (!result.ok() || !options.skin.empty() || !options.find_skin) return result;
    const detail::SkinChoice skin = detail::skin_named_after(path);
    if (skin.warning) result.diagnostics.push_back(*skin.warning);
    if (skin.path.empty()) return result;
    result.model.skin = skin.path;
    const std::vector<Material> materials = detail::skin_material(skin.path);
    for (Md2Frame& frame : result.model.frames) {
        frame.mesh.materials = materials;
        frame.mesh.triangle_material.assign(frame.mesh.triangle_count(), 0);
    }
    return result;
}

core::Image mdl_skin_image(const MdlModel& model, std::size_t skin, std::size_t picture, const MdlPalette& palette) {
    core::Image image;
    image.width = model.skin_width;
    image.height = model.skin_height;
    const std::vector<std::uint8_t>& indices = model.skins[skin].pictures[picture];
    image.rgba.resize(4 * indices.size());
    for (std::size_t i = 0; i < indices.size(); ++i) {
        const std::array<std::uint8_t, 3>& colour = palette[indices[i]];
        for (std::size_t k = 0; k < 3; ++k) image.rgba[4 * i + k] = float(colour[k]) / 255.0f;
        image.rgba[4 * i + 3] = 1.0f;
    }
    return image;
}

}  // namespace mmm::loaders
