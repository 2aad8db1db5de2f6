// OBJ writer. Floats are printed with std::to_chars' shortest form, the shortest decimal that
// parses back (correctly rounded) to the same float, so write → read is lossless.
//
// Lines and points are written as `l` and `p` statements in the mesh's primitive order. OBJ's
// `l` corner is `v` or `v/vt` and its `p` corner `v` (the forms the reader accepts, as the
// specification gives them), so what such a corner cannot hold is reported by
// obj_write_warnings() rather than written in a form no reader takes.
#include <algorithm>
#include <charconv>
#include <cstring>
#include <string>
#include <vector>

#include "mmm/loaders/float_chars.hpp"
#include "mmm/loaders/obj.hpp"

namespace mmm::loaders {

namespace {

/// Corners of one `l` or `p` statement at most: a chain of segments or a run of points longer
/// than this continues in the next statement, which reads back as the same primitives and
/// keeps the lines short for people and diff tools.
constexpr std::size_t k_corners_per_statement = 16;

void append_float(std::string& out, float value) {
    char buffer[32];
    const auto result = float_to_chars(buffer, buffer + sizeof buffer, value);
    out.push_back(' ');
    out.append(buffer, result.ptr);
}

void append_vec(std::string& out, const char* keyword, const float* values, int count) {
    out += keyword;
    for (int i = 0; i < count; ++i) append_float(out, values[i]);
    out += '\n';
}

void append_index(std::string& out, std::uint32_t zero_based) {
    char buffer[16];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, std::uint64_t{zero_based} + 1);
    out.append(buffer, result.ptr);
}

/// Face corner "i", "i/i", "i//i" or "i/i/i": every array is indexed by the unified vertex.
void append_corner(std::string& out, std::uint32_t u, bool texcoords, bool normals) {
    out.push_back(' ');
    append_index(out, u);
    if (!texcoords && !normals) return;
    out.push_back('/');
    if (texcoords) append_index(out, u);
    if (!normals) return;
    out.push_back('/');
    append_index(out, u);
}

/// "keyword name\n". A name that ends in a backslash gets a blank after it: a line ending in a
/// backslash would continue onto the next one when read back (the reader trims the blank).
void append_name_line(std::string& out, const char* keyword, const std::string& name) {
    out += keyword;
    out += ' ';
    out += name;
    if (!name.empty() && name.back() == '\\') out += ' ';
    out += '\n';
}

std::int32_t material_at(const std::vector<std::int32_t>& materials, std::size_t i) {
    return i < materials.size() ? materials[i] : -1;
}

/// The statements of one mesh, written in order; `material` is the one the last `usemtl` set.
class ObjStatements {
public:
    ObjStatements(const Mesh& mesh, std::string& out)
        : mesh_(mesh), out_(out), texcoords_(!mesh.texcoords.empty()), normals_(!mesh.normals.empty()) {}

    void triangles(std::size_t first, std::size_t count) {
        for (std::size_t t = first; t < first + count; ++t) {
            while (next_group_ < mesh_.groups.size() && mesh_.groups[next_group_].first_triangle == t) {
                append_name_line(out_, "g", mesh_.groups[next_group_++].name);
            }
            use_material(material_at(mesh_.triangle_material, t));
            out_ += 'f';
            for (std::size_t k = 0; k < 3; ++k) append_corner(out_, mesh_.indices[3 * t + k], texcoords_, normals_);
            out_ += '\n';
        }
    }

    /// Segments as `l a b c ...` chains: a segment that starts where the previous one ended, in
    /// the same material, continues its statement (the reader splits it into the same segments).
    void lines(std::size_t first, std::size_t count) {
        std::size_t corners = 0;  // of the open statement; 0: none is open
        for (std::size_t s = first; s < first + count; ++s) {
            const std::uint32_t a = mesh_.line_indices[2 * s], b = mesh_.line_indices[2 * s + 1];
            const std::int32_t m = material_at(mesh_.line_material, s);
            const bool continues = corners > 0 && corners < k_corners_per_statement && a == last_corner_ && !changes_material(m);
            if (!continues) {
                end_statement(corners);
                use_material(m);
                out_ += 'l';
                append_corner(out_, a, texcoords_, false);
                corners = 1;
            }
            append_corner(out_, b, texcoords_, false);
            ++corners;
            last_corner_ = b;
        }
        end_statement(corners);
    }

    /// Points as `p a b c ...`, one statement per run of the same material.
    void points(std::size_t first, std::size_t count) {
        std::size_t corners = 0;
        for (std::size_t i = first; i < first + count; ++i) {
            const std::int32_t m = material_at(mesh_.point_material, i);
            if (corners == 0 || corners == k_corners_per_statement || changes_material(m)) {
                end_statement(corners);
                use_material(m);
                out_ += 'p';
            }
            append_corner(out_, mesh_.point_indices[i], false, false);
            ++corners;
        }
        end_statement(corners);
    }

private:
    /// A material the next primitive needs that the last `usemtl` did not set. A return to the
    /// default material (-1) cannot be written in OBJ; it keeps the previous one.
    bool changes_material(std::int32_t m) const {
        return m >= 0 && m != material_ && static_cast<std::size_t>(m) < mesh_.materials.size();
    }
    void use_material(std::int32_t m) {
        if (!changes_material(m)) return;
        append_name_line(out_, "usemtl", mesh_.materials[static_cast<std::size_t>(m)].name);
        material_ = m;
    }
    void end_statement(std::size_t& corners) {
        if (corners > 0) out_ += '\n';
        corners = 0;
    }

    const Mesh& mesh_;
    std::string& out_;
    const bool texcoords_, normals_;
    std::size_t next_group_ = 0;
    std::int32_t material_ = -1;
    std::uint32_t last_corner_ = 0;
};

/// The primitives in the mesh's order: its runs (each cut to what its kind has left), then
/// whatever the runs did not cover, triangles, lines, points (all of them when there are no runs).
void append_primitives(const Mesh& mesh, std::string& out) {
    ObjStatements statements(mesh, out);
    std::size_t done[3] = {0, 0, 0};
    const std::size_t total[3] = {mesh.triangle_count(), mesh.line_count(), mesh.point_count()};
    const auto write = [&](PrimitiveKind kind, std::size_t count) {
        const auto k = static_cast<std::size_t>(kind);
        count = std::min(count, total[k] - done[k]);
        if (kind == PrimitiveKind::triangles) statements.triangles(done[k], count);
        else if (kind == PrimitiveKind::lines) statements.lines(done[k], count);
        else statements.points(done[k], count);
        done[k] += count;
    };
    for (const PrimitiveRun& run : mesh.primitive_order) write(run.kind, run.count);
    for (const PrimitiveKind kind : {PrimitiveKind::triangles, PrimitiveKind::lines, PrimitiveKind::points})
        write(kind, total[static_cast<std::size_t>(kind)]);
}

template <typename T>
bool same_bits(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

core::Diagnostic not_written(const std::string& file_name, std::string message) {
    core::Diagnostic d;
    d.severity = core::Severity::warning;
    d.code = core::DiagCode::ignored_value;
    d.where.file = file_name;
    d.message = std::move(message);
    return d;
}

std::string vertices_text(std::size_t n) { return std::to_string(n) + (n == 1 ? " vertex" : " vertices"); }

}  // namespace

std::string format_obj(const Mesh& mesh, const std::string& mtllib) {
    std::string out = "# written by mmm\n";
    if (!mtllib.empty()) out += "mtllib " + mtllib + "\n";
    const bool colors = mesh.colors.size() == mesh.positions.size() && !mesh.colors.empty();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        const float values[6] = {p.x, p.y, p.z, colors ? mesh.colors[i].r : 0.0f, colors ? mesh.colors[i].g : 0.0f,
                                 colors ? mesh.colors[i].b : 0.0f};
        append_vec(out, "v", values, colors ? 6 : 3);
    }
    for (const glm::vec2& t : mesh.texcoords) {
        const float values[2] = {t.x, t.y};
        append_vec(out, "vt", values, 2);
    }
    for (const glm::vec3& n : mesh.normals) {
        const float values[3] = {n.x, n.y, n.z};
        append_vec(out, "vn", values, 3);
    }
    append_primitives(mesh, out);
    return out;
}

std::vector<core::Diagnostic> obj_write_warnings(const Mesh& mesh, const std::string& file_name) {
    // What the reader gives a line or point corner it has no value for: the normal of a vertex
    // no face uses is GL's current normal, a missing texture coordinate is (0, 0).
    const glm::vec3 read_back_normal(0.0f, 0.0f, 1.0f);
    const glm::vec2 read_back_texcoord(0.0f);
    std::vector<std::uint8_t> on_line_or_point(mesh.positions.size(), 0), on_point(mesh.positions.size(), 0);
    for (const std::uint32_t u : mesh.line_indices)
        if (u < on_line_or_point.size()) on_line_or_point[u] = 1;
    for (const std::uint32_t u : mesh.point_indices)
        if (u < on_point.size()) on_line_or_point[u] = on_point[u] = 1;
    std::size_t normals = 0, texcoords = 0;
    for (std::size_t u = 0; u < mesh.positions.size(); ++u) {
        if (on_line_or_point[u] && u < mesh.normals.size() && !same_bits(mesh.normals[u], read_back_normal)) ++normals;
        if (on_point[u] && u < mesh.texcoords.size() && !same_bits(mesh.texcoords[u], read_back_texcoord)) ++texcoords;
    }
    std::vector<core::Diagnostic> warnings;
    if (normals > 0)
        warnings.push_back(not_written(file_name, "the normals of " + vertices_text(normals) +
                                                      " of lines and points are not written: OBJ's 'l' and 'p' have no "
                                                      "normal slot, so they read back as GL's current normal (0, 0, 1)"));
    if (texcoords > 0)
        warnings.push_back(not_written(file_name, "the texture coordinates of " + vertices_text(texcoords) +
                                                      " of points are not written: OBJ's 'p' has no texture slot, so they "
                                                      "read back as (0, 0)"));
    return warnings;
}

}  // namespace mmm::loaders
