#pragma once
// Two OBJ results compared field by field, floats bit for bit: what the parallel parse must give
// to equal the one-thread parse (used by the loaders tests and by the fuzz checks).
#include <cstring>
#include <string>
#include <vector>

#include "mmm/loaders/obj.hpp"

namespace mmm::loaders::compare {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

inline bool same_diagnostics(const std::vector<core::Diagnostic>& a, const std::vector<core::Diagnostic>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const core::Diagnostic &x = a[i], &y = b[i];
        if (x.severity != y.severity || x.code != y.code || x.where.file != y.where.file || x.where.line != y.where.line ||
            x.where.column != y.where.column || x.message != y.message)
            return false;
    }
    return true;
}

inline bool same_groups(const std::vector<Group>& a, const std::vector<Group>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].name != b[i].name || a[i].first_triangle != b[i].first_triangle || a[i].triangle_count != b[i].triangle_count)
            return false;
    return true;
}

inline bool same_materials(const std::vector<Material>& a, const std::vector<Material>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].name != b[i].name || a[i].map_Kd.path != b[i].map_Kd.path ||
            std::memcmp(&a[i].diffuse, &b[i].diffuse, sizeof(glm::vec3)) != 0 || a[i].defined_at.line != b[i].defined_at.line)
            return false;
    return true;
}

inline bool same_sources(const ObjSources& a, const ObjSources& b) {
    if (a.vertices.size() != b.vertices.size()) return false;
    for (std::size_t i = 0; i < a.vertices.size(); ++i)
        if (a.vertices[i].v != b.vertices[i].v || a.vertices[i].vt != b.vertices[i].vt || a.vertices[i].vn != b.vertices[i].vn)
            return false;
    return a.position_lines == b.position_lines && a.texcoord_lines == b.texcoord_lines &&
           a.normal_lines == b.normal_lines && a.face_lines == b.face_lines;
}

/// The first field in which `a` and `b` differ, or "" when they are the same result.
inline std::string difference(const ObjResult& a, const ObjResult& b) {
    const Mesh &x = a.mesh, &y = b.mesh;
    if (!same_diagnostics(a.diagnostics, b.diagnostics)) return "diagnostics";
    if (x.position_count != y.position_count || x.texcoord_count != y.texcoord_count || x.normal_count != y.normal_count)
        return "statement counts";
    if (!same_bits(x.positions, y.positions)) return "positions";
    if (!same_bits(x.normals, y.normals)) return "normals";
    if (!same_bits(x.texcoords, y.texcoords)) return "texcoords";
    if (!same_bits(x.colors, y.colors)) return "colors";
    if (x.indices != y.indices) return "indices";
    if (x.triangle_material != y.triangle_material) return "triangle_material";
    if (x.line_indices != y.line_indices || x.line_material != y.line_material) return "lines";
    if (x.point_indices != y.point_indices || x.point_material != y.point_material) return "points";
    if (x.primitive_order != y.primitive_order) return "primitive_order";
    if (!same_materials(x.materials, y.materials)) return "materials";
    if (!same_groups(x.groups, y.groups)) return "groups";
    if (x.normals_generated != y.normals_generated) return "normals_generated";
    if (!same_sources(a.sources, b.sources)) return "sources";
    return {};
}

}  // namespace mmm::loaders::compare
