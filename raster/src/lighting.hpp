#pragma once
// Per-vertex lighting, the GL 1.5 §2.14.1 equation, evaluated in eye space.
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mmm/raster/raster.hpp"

namespace mmm::raster::detail {

/// A light after GL_POSITION / GL_SPOT_DIRECTION went through the view matrix.
struct EyeLight {
    Light light;                  ///< colours and attenuation as given
    glm::vec4 position_eye;       ///< w = 0: direction towards the light (normalised); w = 1: point
    glm::vec3 spot_direction_eye; ///< normalised
    float spot_cos_cutoff = -1.0f;
};

/// Transforms the scene's lights to eye space (world-space ones through `view`).
std::vector<EyeLight> lights_in_eye_space(const Scene& scene, const glm::mat4& view);

/// Primary (everything but specular, or everything with single_color) and secondary
/// (specular with separate_specular, else zero) colours of one vertex, clamped to 0..1, as GL.
struct VertexColor {
    glm::vec4 primary{1.0f};
    glm::vec4 secondary{0.0f};
};

/// Lights one vertex. `eye_normal` is unit length (the caller normalises: GL_NORMALIZE on);
/// `vertex_color` is used as ambient and diffuse when scene.color_material.
/// With two_sided and a back-facing triangle the caller passes -normal and the back material
/// (mmm uses the same material on both sides).
VertexColor light_vertex(const glm::vec3& eye_position, const glm::vec3& eye_normal,
                         const Material& material, const glm::vec4& vertex_color,
                         const std::vector<EyeLight>& lights, const Scene& scene);

}  // namespace mmm::raster::detail
