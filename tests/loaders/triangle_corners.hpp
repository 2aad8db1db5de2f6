#pragma once
// The corners of every triangle in order, so that two meshes with different vertex layouts (an
// importer's one vertex per corner, the OBJ reader's unified vertices) compare triangle by
// triangle.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace mmm::test {

inline std::vector<glm::vec3> corners(const std::vector<glm::vec3>& attribute, const std::vector<std::uint32_t>& indices) {
    std::vector<glm::vec3> out;
    out.reserve(indices.size());
    for (const std::uint32_t i : indices) out.push_back(attribute[i]);
    return out;
}

}  // namespace mmm::test
