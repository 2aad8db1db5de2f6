// glTF points and lines (glTF 2.0 §3.7.2.1 "Topology"): modes 0 to 3 as GL_POINTS and GL_LINES.
//   POINTS:     each vertex a point;
//   LINES:      segments (v_0, v_1), (v_2, v_3), ... (an even count);
//   LINE_STRIP: (v_i, v_{i+1}) for i = 0 .. n-2 (at least 2 vertices);
//   LINE_LOOP:  the strip and the closing (v_{n-1}, v_0) (at least 2 vertices).
// Drawn with width and size 1 (GL's defaults; glTF defines no width or size).
#include "gltf/gltf_internal.hpp"

namespace mmm::loaders::gltf_detail {

bool is_line_or_point_mode(int mode)
{
    return mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
           mode == TINYGLTF_MODE_LINE_STRIP;
}

bool read_lines_or_points(Reader& r, std::vector<std::uint32_t> v, int mode, const std::string& what, Mesh& mesh)
{
    if (mode == TINYGLTF_MODE_POINTS) {
        mesh.point_indices = std::move(v);
        add_primitive_run(mesh, PrimitiveKind::points, static_cast<std::uint32_t>(mesh.point_count()));
        return true;
    }
    if (mode == TINYGLTF_MODE_LINE) {
        if (v.size() % 2 != 0) {
            r.error(what + " is not a whole number of lines", core::DiagCode::face_too_few_vertices);
            return false;
        }
        mesh.line_indices = std::move(v);
    } else {
        if (v.size() < 2) {
            r.error(what + " make no line (a strip or loop needs at least 2)", core::DiagCode::face_too_few_vertices);
            return false;
        }
        const bool loop = mode == TINYGLTF_MODE_LINE_LOOP;
        mesh.line_indices.reserve(2 * v.size());
        for (std::size_t i = 0; i + 1 < v.size(); ++i) mesh.line_indices.insert(mesh.line_indices.end(), {v[i], v[i + 1]});
        if (loop) mesh.line_indices.insert(mesh.line_indices.end(), {v.back(), v.front()});
    }
    add_primitive_run(mesh, PrimitiveKind::lines, static_cast<std::uint32_t>(mesh.line_count()));
    return true;
}

}  // namespace mmm::loaders::gltf_detail
