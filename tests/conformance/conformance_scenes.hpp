#pragma once
// Hand-built scenes for the Mesa cross-check: generated meshes and textures, each scene aimed at
// one part of the pipeline (a light type, a light-model switch, a sampler setting, the combine),
// so a systematic difference points at its cause. No files: the golden scenes cover those.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mmm/raster/raster.hpp"

namespace mmm::conformance {

struct ConformanceCase {
    std::string name;
    std::string what;  ///< the part of the pipeline it aims at
    raster::Scene scene;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texcoords;
    std::vector<glm::vec4> colors;
    std::vector<std::uint32_t> indices;
    std::vector<std::int32_t> triangle_material;

    /// Spans into this case's arrays: valid while it lives unchanged.
    raster::DrawMesh mesh() const;
};

/// Every hand-built scene, in a fixed order.
std::vector<ConformanceCase> conformance_cases();

}  // namespace mmm::conformance
