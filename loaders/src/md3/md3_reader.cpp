// Quake III MD3 reader: validate the whole file first, then decode every frame into a mesh of
// one shared layout. md3.hpp states the conventions.
//
// The file layout (all little-endian): a 108-byte header (ident "IDP3", version 15, name[64],
// flags, num_frames, num_tags, num_surfaces, num_skins, ofs_frames, ofs_tags, ofs_surfaces,
// ofs_eof); frames of 56 bytes (bounds, origin, radius, name[16] at byte 40); surfaces, each a
// 108-byte header (ident, name[64], flags, num_frames, num_shaders, num_verts, num_triangles,
// ofs_triangles, ofs_shaders, ofs_st, ofs_xyznormal, ofs_end, offsets from the surface's start)
// followed by its shaders (name[64], index), triangles (3 int32), st (2 float per vertex) and
// num_frames x num_verts vertices (int16 x, y, z in 1/64 units, uint16 normal: latitude in the
// high byte, longitude in the low byte).
#include <array>
#include <cmath>
#include <string>

#include "io/binary_checks.hpp"
#include "io/mesh_build.hpp"
#include "io/skin_lookup.hpp"
#include "mmm/core/file_io.hpp"
#include "mmm/loaders/asset_path.hpp"
#include "mmm/loaders/md3.hpp"

namespace mmm::loaders {

namespace {

using detail::load_f32;
using detail::load_i16;
using detail::load_u16;
using detail::load_u32;
using detail::name_at;

constexpr std::size_t k_header_bytes = 108;
constexpr std::size_t k_frame_bytes = 56;
constexpr std::size_t k_frame_name_at = 40;
constexpr std::size_t k_name_bytes = 64;
constexpr std::size_t k_frame_name_bytes = 16;
constexpr std::size_t k_surface_header_bytes = 108;
constexpr std::size_t k_shader_bytes = 68;
constexpr std::size_t k_triangle_bytes = 12;
constexpr std::size_t k_st_bytes = 8;
constexpr std::size_t k_vertex_bytes = 8;
/// The vertices (and likewise the triangles) of all frames together, as an MD2's: 4M each.
constexpr std::uint64_t k_max_output_vertices = std::uint64_t{1} << 22;

// Header and surface field offsets.
enum Field : std::size_t {
    f_ident = 0, f_version = 4, f_num_frames = 76, f_num_surfaces = 84, f_ofs_frames = 92, f_ofs_surfaces = 100,
};
enum SurfaceField : std::size_t {
    s_ident = 0, s_name = 4, s_num_frames = 72, s_num_shaders = 76, s_num_verts = 80, s_num_triangles = 84,
    s_ofs_triangles = 88, s_ofs_shaders = 92, s_ofs_st = 96, s_ofs_xyznormal = 100, s_ofs_end = 104,
};

/// One surface's counts and absolute offsets, range-checked.
struct Surface {
    std::size_t start = 0, shaders = 0, verts = 0, triangles = 0;
    std::size_t ofs_triangles = 0, ofs_shaders = 0, ofs_st = 0, ofs_xyznormal = 0;
};

struct Header {
    std::size_t frames = 0, ofs_frames = 0;
    std::vector<Surface> surfaces;
    std::size_t vertices = 0, triangles = 0;  ///< of all surfaces, per frame
};

/// Checks the file and records the first error. Every read of `bytes` below is inside a range
/// the checks before it have proved to be in the file.
class Validator : public detail::BinaryChecks {
public:
    using BinaryChecks::BinaryChecks;

    bool check(Header& h) { return check_magic() && check_header(h) && check_frames(h) && check_surfaces(h); }

private:
    bool check_magic() {
        if (bytes_.size() < k_header_bytes)
            return fail(core::DiagCode::malformed_statement, 0,
                        "the file is shorter than the 108-byte MD3 header (" + file_size() + ")");
        if (bytes_.substr(0, 4) != "IDP3")
            return fail(core::DiagCode::wrong_format, f_ident, "not an MD3 file (the magic number is not \"IDP3\")");
        if (const std::int32_t version = detail::load_i32(bytes_, f_version); version != 15)
            return fail(core::DiagCode::wrong_format, f_version, "MD3 version " + std::to_string(version) + ", expected 15");
        return true;
    }

    // Quake III's maxima (MD3_MAX_FRAMES, MD3_MAX_SURFACES); the output is bounded by
    // k_max_output_vertices once the surfaces are known.
    bool check_header(Header& h) {
        std::size_t surfaces = 0, ofs_surfaces = 0;
        if (!count(f_num_frames, "num_frames", 1, 1024, h.frames) || !count(f_num_surfaces, "num_surfaces", 1, 32, surfaces) ||
            !offset(f_ofs_frames, "ofs_frames", h.ofs_frames) || !offset(f_ofs_surfaces, "ofs_surfaces", ofs_surfaces))
            return false;
        h.surfaces.resize(surfaces);
        h.surfaces[0].start = ofs_surfaces;
        return section(f_num_frames, "num_frames", h.frames, "frames", k_frame_bytes, h.ofs_frames);
    }

    bool check_frames(const Header& h) {
        for (std::size_t f = 0; f < h.frames; ++f)
            if (!name_ends(h.ofs_frames + f * k_frame_bytes + k_frame_name_at, k_frame_name_bytes,
                           "the name of frame " + std::to_string(f)))
                return false;
        return true;
    }

    /// Each surface's header, its arrays and triangles; the next surface starts at ofs_end.
    bool check_surfaces(Header& h) {
        for (std::size_t i = 0; i < h.surfaces.size(); ++i) {
            Surface& s = h.surfaces[i];
            if (!check_surface(s, h.frames, "surface " + std::to_string(i))) return false;
            h.vertices += s.verts;
            h.triangles += s.triangles;
            if (i + 1 == h.surfaces.size()) break;
            std::size_t next = 0;
            if (!offset(s.start + s_ofs_end, "ofs_end", next, s.start)) return false;
            if (next <= s.start)
                return fail(core::DiagCode::malformed_statement, s.start + s_ofs_end,
                            "surface " + std::to_string(i) + ": ofs_end does not lead past the surface's start");
            h.surfaces[i + 1].start = next;
        }
        return true;
    }

    bool check_surface(Surface& s, std::size_t frames, const std::string& what) {
        if (!section(f_ofs_surfaces, "ofs_surfaces", 1, "surface header", k_surface_header_bytes, s.start)) return false;
        const std::size_t at = s.start;
        if (bytes_.substr(at + s_ident, 4) != "IDP3")
            return fail(core::DiagCode::malformed_statement, at + s_ident, what + ": the magic number is not \"IDP3\"");
        std::size_t surface_frames = 0;
        if (!name_ends(at + s_name, k_name_bytes, "the name of " + what) ||
            !count(at + s_num_frames, "num_frames", 1, 1024, surface_frames))
            return false;
        if (surface_frames != frames)
            return fail(core::DiagCode::malformed_statement, at + s_num_frames,
                        what + ": num_frames " + std::to_string(surface_frames) + " differs from the header's " +
                            std::to_string(frames));
        // Quake III's maxima: MD3_MAX_SHADERS, MD3_MAX_VERTS, MD3_MAX_TRIANGLES.
        if (!count(at + s_num_shaders, "num_shaders", 0, 256, s.shaders) || !count(at + s_num_verts, "num_verts", 1, 4096, s.verts) ||
            !count(at + s_num_triangles, "num_triangles", 1, 8192, s.triangles) ||
            !offset(at + s_ofs_triangles, "ofs_triangles", s.ofs_triangles, at) ||
            !offset(at + s_ofs_shaders, "ofs_shaders", s.ofs_shaders, at) || !offset(at + s_ofs_st, "ofs_st", s.ofs_st, at) ||
            !offset(at + s_ofs_xyznormal, "ofs_xyznormal", s.ofs_xyznormal, at))
            return false;
        if (!section(at + s_num_shaders, "num_shaders", s.shaders, "shaders", k_shader_bytes, s.ofs_shaders) ||
            !section(at + s_num_triangles, "num_triangles", s.triangles, "triangles", k_triangle_bytes, s.ofs_triangles) ||
            !section(at + s_num_verts, "num_verts", s.verts, "texture coordinates", k_st_bytes, s.ofs_st) ||
            !section(at + s_num_verts, "num_verts", s.verts * frames, "vertices (num_verts x num_frames)", k_vertex_bytes,
                     s.ofs_xyznormal))
            return false;
        for (std::size_t k = 0; k < s.shaders; ++k)
            if (!name_ends(s.ofs_shaders + k * k_shader_bytes, k_name_bytes, what + ": the name of shader " + std::to_string(k)))
                return false;
        return check_triangles(s, what) && check_texcoords(s, what);
    }

    bool check_triangles(const Surface& s, const std::string& what) {
        for (std::size_t t = 0; t < s.triangles; ++t)
            for (std::size_t k = 0; k < 3; ++k) {
                const std::size_t at = s.ofs_triangles + t * k_triangle_bytes + 4 * k;
                const std::uint32_t index = load_u32(bytes_, at);
                if (index < s.verts) continue;
                return fail(core::DiagCode::index_out_of_range, at,
                            what + ", triangle " + std::to_string(t) + ": vertex index " + std::to_string(index) +
                                " is out of range (num_verts " + std::to_string(s.verts) + ")");
            }
        return true;
    }

    bool check_texcoords(const Surface& s, const std::string& what) {
        for (std::size_t k = 0; k < 2 * s.verts; ++k)
            if (!std::isfinite(load_f32(bytes_, s.ofs_st + 4 * k)))
                return fail(core::DiagCode::non_finite_number, s.ofs_st + 4 * k,
                            what + ", vertex " + std::to_string(k / 2) + ": texture coordinate is not finite");
        return true;
    }
};

constexpr double k_pi = 3.14159265358979323846;

/// sin and cos of 2πk/256 for k = 0..255 (the angles an MD3 normal byte stands for, as Quake
/// III's renderer decodes them), each from its Taylor series to the x^27 term in double after
/// reducing the angle to [-π, π]: basic operations in a fixed order, so the bits are the same
/// wherever IEEE double is (libm's sin and cos are not the same function on every platform).
/// The truncation error is below 1e-13.
struct Turn {
    double sin = 0.0, cos = 1.0;
};

Turn turn_of(int k) {
    const double x = k_pi * (k > 128 ? k - 256 : k) / 128.0;
    const double x2 = x * x;
    double s = x, c = 1.0, term_s = x, term_c = 1.0;
    for (int n = 1; n <= 13; ++n) {
        term_s = -term_s * x2 / ((2.0 * n) * (2.0 * n + 1.0));
        term_c = -term_c * x2 / ((2.0 * n - 1.0) * (2.0 * n));
        s += term_s;
        c += term_c;
    }
    return {s, c};
}

const std::array<Turn, 256>& turns() {
    static const std::array<Turn, 256> table = [] {
        std::array<Turn, 256> t{};
        for (int k = 0; k < 256; ++k) t[static_cast<std::size_t>(k)] = turn_of(k);
        return t;
    }();
    return table;
}

glm::vec3 to_mmm_axes(glm::vec3 p, bool y_up) { return y_up ? glm::vec3(p.x, p.z, -p.y) : p; }

/// The stored normal: latitude (high byte) and longitude (low byte), each k · 2π/256.
glm::vec3 decode_normal(std::uint16_t stored) {
    const Turn& lat = turns()[stored >> 8];
    const Turn& lng = turns()[stored & 0xffu];
    return glm::vec3(static_cast<float>(lat.cos * lng.sin), static_cast<float>(lat.sin * lng.sin),
                     static_cast<float>(lng.cos));
}

/// Frame `f` of every surface, one after another, with the shared triangles.
void decode_frame(std::string_view bytes, const Header& h, std::size_t f, const Md3Options& options, Mesh& mesh) {
    for (const Surface& s : h.surfaces) {
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (std::size_t v = 0; v < s.verts; ++v) {
            const std::size_t at = s.ofs_xyznormal + (f * s.verts + v) * k_vertex_bytes;
            const glm::vec3 p(load_i16(bytes, at) / 64.0f, load_i16(bytes, at + 2) / 64.0f, load_i16(bytes, at + 4) / 64.0f);
            mesh.positions.push_back(to_mmm_axes(p, options.y_up));
            mesh.normals.push_back(to_mmm_axes(decode_normal(load_u16(bytes, at + 6)), options.y_up));
            const double u = load_f32(bytes, s.ofs_st + v * k_st_bytes), t = load_f32(bytes, s.ofs_st + v * k_st_bytes + 4);
            mesh.texcoords.emplace_back(static_cast<float>(u), static_cast<float>(1.0 - t));
        }
        for (std::size_t t = 0; t < s.triangles; ++t) {
            const std::size_t at = s.ofs_triangles + t * k_triangle_bytes;
            for (const std::size_t k : {0, 2, 1}) mesh.indices.push_back(base + load_u32(bytes, at + 4 * k));
        }
    }
}


Md3Model decode(std::string_view bytes, const Header& h, const Md3Options& options) {
    Md3Model model;
    const std::size_t vertices = h.vertices, triangles = h.triangles;
    for (const Surface& s : h.surfaces) {
        model.surfaces.push_back(name_at(bytes, s.start + s_name, k_name_bytes));
        model.shaders.push_back(s.shaders > 0 ? name_at(bytes, s.ofs_shaders, k_name_bytes) : std::string());
        model.surface_triangles.push_back(s.triangles);
    }
    const std::vector<Material> materials = detail::skin_material(options.skin);
    std::vector<std::string> names(h.frames);
    model.frames.resize(h.frames);
    for (std::size_t f = 0; f < h.frames; ++f) {
        Md2Frame& frame = model.frames[f];
        frame.name = names[f] = name_at(bytes, h.ofs_frames + f * k_frame_bytes + k_frame_name_at, k_frame_name_bytes);
        Mesh& mesh = frame.mesh;
        mesh.positions.reserve(vertices);
        mesh.normals.reserve(vertices);
        mesh.texcoords.reserve(vertices);
        mesh.indices.reserve(3 * triangles);
        decode_frame(bytes, h, f, options, mesh);
        mesh.materials = materials;
        mesh.triangle_material.assign(triangles, materials.empty() ? -1 : 0);
        mesh.groups.push_back(Group{frame.name, 0, static_cast<std::uint32_t>(triangles)});
        mesh.position_count = mesh.texcoord_count = mesh.normal_count = vertices;
    }
    model.animations = group_md2_animations(names);
    return model;
}

/// Each surface's first shader as its skin: one material per surface that has one (its colours
/// as painted, as an MD2 skin), GL's default material for the others.
void attach_shader_skins(const std::filesystem::path& path, const std::filesystem::path& root, Md3Result& result) {
    Md3Model& model = result.model;
    std::vector<Material> materials;
    std::vector<std::int32_t> triangle_material;
    for (std::size_t i = 0; i < model.surfaces.size(); ++i) {
        std::int32_t material = -1;
        if (!model.shaders[i].empty()) {
            const detail::SkinChoice skin = detail::stored_skin(path, model.shaders[i], root);
            if (skin.warning) result.diagnostics.push_back(*skin.warning);
            std::vector<Material> one = detail::skin_material(skin.path);
            one.front().name = model.surfaces[i];
            material = static_cast<std::int32_t>(materials.size());
            materials.push_back(std::move(one.front()));
        }
        triangle_material.insert(triangle_material.end(), model.surface_triangles[i], material);
    }
    if (!result.ok()) {
        result.model = {};
        return;
    }
    for (Md2Frame& frame : model.frames) {
        frame.mesh.materials = materials;
        frame.mesh.triangle_material = triangle_material;
    }
}

}  // namespace

Md3Result parse_md3(std::string_view bytes, const std::string& file_name, const Md3Options& options) {
    Md3Result result;
    Header h;
    if (!Validator(bytes, file_name, result.diagnostics).check(h)) return result;
    if (!detail::frames_fit(f_num_frames, h.frames, h.vertices, "vertices", k_max_output_vertices, file_name, result.diagnostics) ||
        !detail::frames_fit(f_num_frames, h.frames, h.triangles, "triangles", k_max_output_vertices, file_name, result.diagnostics))
        return result;
    result.model = decode(bytes, h, options);
    return result;
}

Md3Result read_md3(const std::filesystem::path& path, const Md3Options& options) {
    std::string bytes;
    std::string message;
    const core::ReadStatus status = core::read_whole_file(path, options.limits.max_file_bytes, bytes, message);
    if (status != core::ReadStatus::ok) {
        Md3Result failed;
        failed.diagnostics.push_back(detail::read_failure(path.string(), status, message));
        return failed;
    }
    Md3Result result = parse_md3(bytes, path.string(), options);
    if (result.ok() && options.skin.empty())
        attach_shader_skins(path, effective_asset_root(options.asset_root, path), result);
    return result;
}

}  // namespace mmm::loaders
