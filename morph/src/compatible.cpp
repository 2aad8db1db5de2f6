// check_compatible: the morph pairs vertex i of a with vertex i of b, so both frames must have
// the same vertex count, the same attributes and the same triangles. The message names the
// first difference, in the order a reader would check by hand.
#include <sstream>

#include "mmm/morph/morph.hpp"

namespace mmm::morph {
namespace {

std::string triangle_text(const std::vector<std::uint32_t>& indices, std::size_t triangle) {
    std::ostringstream text;
    text << '(' << indices[3 * triangle] << ", " << indices[3 * triangle + 1] << ", "
         << indices[3 * triangle + 2] << ')';
    return text.str();
}

/// A frame on its own: every attribute empty or one per vertex, whole triangles, indices in range.
std::string check_well_formed(const Frame& f, const std::string& name) {
    const std::size_t n = f.vertex_count();
    auto per_vertex = [&](std::size_t size, const char* what) -> std::string {
        if (size == 0 || size == n) return "";
        std::ostringstream text;
        text << name << " has " << n << " vertices but " << size << ' ' << what;
        return text.str();
    };
    for (const std::string& problem :
         {per_vertex(f.normals.size(), "normals"), per_vertex(f.texcoords.size(), "texcoords"),
          per_vertex(f.colors.size(), "colors")}) {
        if (!problem.empty()) return problem;
    }
    std::ostringstream text;
    if (f.indices.size() % 3 != 0) {
        text << name << " has " << f.indices.size() << " indices, not a multiple of 3";
        return text.str();
    }
    for (std::size_t i = 0; i < f.indices.size(); ++i) {
        if (f.indices[i] >= n) {
            text << "triangle " << i / 3 << ": " << triangle_text(f.indices, i / 3) << " in " << name
                 << " refers to vertex " << f.indices[i] << " of " << n;
            return text.str();
        }
    }
    return "";
}

std::string check_attribute_set(const Frame& a, const Frame& b, const std::string& a_name,
                                const std::string& b_name) {
    struct Attribute {
        const char* name;
        bool in_a, in_b;
    };
    const Attribute attributes[] = {
        {"normals", !a.normals.empty(), !b.normals.empty()},
        {"texcoords", !a.texcoords.empty(), !b.texcoords.empty()},
        {"colors", !a.colors.empty(), !b.colors.empty()},
    };
    for (const Attribute& attribute : attributes) {
        if (attribute.in_a == attribute.in_b) continue;
        const std::string& has = attribute.in_a ? a_name : b_name;
        const std::string& lacks = attribute.in_a ? b_name : a_name;
        return has + " has " + attribute.name + ", " + lacks + " has none";
    }
    return "";
}

}  // namespace

std::string check_compatible(const Frame& a, const Frame& b, const std::string& a_name,
                             const std::string& b_name) {
    std::ostringstream text;
    if (a.vertex_count() != b.vertex_count()) {
        text << a_name << " has " << a.vertex_count() << " vertices, " << b_name << " has "
             << b.vertex_count();
        return text.str();
    }
    for (const std::string& problem : {check_well_formed(a, a_name), check_well_formed(b, b_name),
                                       check_attribute_set(a, b, a_name, b_name)}) {
        if (!problem.empty()) return problem;
    }
    const std::size_t a_triangles = a.indices.size() / 3, b_triangles = b.indices.size() / 3;
    if (a_triangles != b_triangles) {
        text << a_name << " has " << a_triangles << " triangles, " << b_name << " has " << b_triangles;
        return text.str();
    }
    for (std::size_t tri = 0; tri < a_triangles; ++tri) {
        const bool same = a.indices[3 * tri] == b.indices[3 * tri] &&
                          a.indices[3 * tri + 1] == b.indices[3 * tri + 1] &&
                          a.indices[3 * tri + 2] == b.indices[3 * tri + 2];
        if (same) continue;
        text << "triangle " << tri << ": " << triangle_text(a.indices, tri) << " in " << a_name << ", "
             << triangle_text(b.indices, tri) << " in " << b_name;
        return text.str();
    }
    return "";
}

}  // namespace mmm::morph
