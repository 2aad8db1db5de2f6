// Per-vertex lighting: the GL 1.5 lighting equation (§2.14.1; the sum itself is unnumbered, its
// factors are eqs. 2.2-2.5), in eye space, in float as GL does, with every sum written out in a
// fixed order so the bits do not depend on the compiler (no FMA contraction, no reassociation:
// -ffp-contract=off and no fast-math).
//
//   c = e_cm + a_cm * a_cs
//       + Σ_i att_i * spot_i * [ a_cm * a_cli + (n ⊙ VP_pli) d_cm * d_cli
//                                + f_i (n ⊙ ĥ_i)^s_rm s_cm * s_cli ]
//
// where u ⊙ v = max(u · v, 0), VP_pli is the unit vector from the vertex to light i, f_i = 1
// when n · VP_pli > 0 (else 0: no highlight on a surface facing away from the light), and
// ĥ_i the normalised half vector. The alpha of the result is d_cm's alpha (§2.14.1, "the value
// of A produced by lighting is the alpha value associated with d_cm").
//
// Light model color control (new in GL 1.2; GL 1.5 §2.14.1): with SEPARATE_SPECULAR_COLOR the
// specular sum goes to a secondary colour instead, which is added after texturing (§3.9). mmm
// sets its alpha to 0 (GL says 1, but the colour sum of §3.9 ignores the secondary alpha).
// Both colours are clamped to [0, 1] (§2.14.6).
//
// MTL Ns → GL shininess: shininess_from_ns below treats Ns as the Blinn–Phong exponent itself
// (what three.js's MTLLoader, assimp and tinyobjloader do, and what the Khronos glTF→OBJ
// conversions of the test models assume: their Ns = 2/roughness^4 − 2 is the Blinn–Phong exponent
// matching a GGX roughness, e.g. roughness 0.5 → Ns 30), and clamps it to GL's 0..128
// (§2.14.2: SHININESS outside [0, 128] is an error). Rescaling 0..1000 to 0..128 instead would
// turn that Ns 30 into a shininess of 3.8, a highlight ten times too wide.
#include "lighting.hpp"

#include <cmath>

#include "detmath.hpp"
#include "float4.hpp"

namespace mmm::raster::detail {
namespace {

constexpr double k_degrees_to_radians = 3.14159265358979323846 / 180.0;

// Dot product summed x, then y, then z (spelled out so the order is part of the code).
float dot3(const glm::vec3& a, const glm::vec3& b)
{
    const float xy = a.x * b.x + a.y * b.y;
    return xy + a.z * b.z;
}

// v / |v|, or the zero vector for a zero v (a degenerate half vector, see below).
glm::vec3 normalized(const glm::vec3& v)
{
    const float length = std::sqrt(dot3(v, v));
    if (length == 0.0f)
        return glm::vec3(0.0f);
    return glm::vec3(v.x / length, v.y / length, v.z / length);
}

// Componentwise product of the rgb parts (alpha plays no part in the lighting sums).
glm::vec3 product(const glm::vec4& a, const glm::vec4& b)
{
    return glm::vec3(a.x * b.x, a.y * b.y, a.z * b.z);
}

float max0(float v)
{
    return v > 0.0f ? v : 0.0f;
}

glm::vec3 clamp01(const glm::vec3& c)
{
    return glm::vec3(detail::clamp01(c.x), detail::clamp01(c.y), detail::clamp01(c.z));
}

// Where a light is, seen from the vertex: the unit vector VP_pli and the distance (0 for a
// directional light, whose position_eye already holds the unit direction).
struct LightRay {
    glm::vec3 to_light;
    float distance;
};

LightRay ray_to_light(const EyeLight& light, const glm::vec3& eye_position)
{
    if (light.position_eye.w == 0.0f)
        return {glm::vec3(light.position_eye), 0.0f};
    const glm::vec3 d = glm::vec3(light.position_eye) - eye_position;
    const float distance = std::sqrt(dot3(d, d));
    if (distance == 0.0f)
        return {glm::vec3(0.0f), 0.0f};  // the vertex is at the light: no direction at all
    return {glm::vec3(d.x / distance, d.y / distance, d.z / distance), distance};
}

// att_i = 1 / (k_c + k_l |VP| + k_q |VP|^2) for point lights, 1 for directional ones.
float attenuation(const EyeLight& light, float distance)
{
    if (light.position_eye.w == 0.0f)
        return 1.0f;
    const Light& l = light.light;
    const float linear = l.linear_attenuation * distance;
    const float quadratic = l.quadratic_attenuation * (distance * distance);
    return 1.0f / ((l.constant_attenuation + linear) + quadratic);
}

// spot_i = (P_pli V · ŝ_dli)^s_rli inside the cone, 0 outside, 1 when the cutoff is 180.
// P_pli V, the direction from the light to the vertex, is -VP_pli.
float spot_factor(const EyeLight& light, const glm::vec3& to_light)
{
    if (light.light.spot_cutoff_degrees == 180.0f)
        return 1.0f;
    const float cos_angle = -dot3(to_light, light.spot_direction_eye);
    if (cos_angle < light.spot_cos_cutoff)
        return 0.0f;
    return det_pow(cos_angle, light.light.spot_exponent);
}

// The half vector: VP + (0, 0, 1) for the infinite viewer (GL's default), VP + VP_e with VP_e
// the unit vector from the vertex to the eye at the origin for LIGHT_MODEL_LOCAL_VIEWER.
// When VP points straight away from the viewer the sum is zero and GL leaves ĥ undefined;
// mmm uses the zero vector, so n ⊙ ĥ = 0 there.
glm::vec3 half_vector(const glm::vec3& to_light, const glm::vec3& eye_position, bool local_viewer)
{
    const glm::vec3 to_eye = local_viewer ? normalized(-eye_position) : glm::vec3(0.0f, 0.0f, 1.0f);
    return normalized(to_light + to_eye);
}

// The bracket of the §2.14.1 sum for one light, split in its diffuse part (ambient + diffuse)
// and its specular part, before att_i * spot_i.
struct LightTerms {
    glm::vec3 ambient_diffuse;
    glm::vec3 specular;
};

LightTerms light_terms(const EyeLight& light, const glm::vec3& to_light, const glm::vec3& eye_position,
                       const glm::vec3& n, const glm::vec4& a_cm, const glm::vec4& d_cm,
                       const Material& material, bool local_viewer)
{
    const Light& l = light.light;
    const float n_dot_vp = dot3(n, to_light);
    const float diffuse_weight = max0(n_dot_vp);
    const glm::vec3 ambient = product(a_cm, l.ambient);
    const glm::vec3 diffuse = product(d_cm, l.diffuse) * diffuse_weight;
    glm::vec3 specular(0.0f);
    if (n_dot_vp > 0.0f) {  // f_i
        const float n_dot_h = max0(dot3(n, half_vector(to_light, eye_position, local_viewer)));
        specular = product(material.specular, l.specular) * det_pow(n_dot_h, material.shininess);
    }
    return {ambient + diffuse, specular};
}

}  // namespace

std::vector<EyeLight> lights_in_eye_space(const Scene& scene, const glm::mat4& view)
{
    std::vector<EyeLight> result;
    result.reserve(scene.lights.size());
    for (const Light& light : scene.lights) {
        EyeLight eye;
        eye.light = light;
        // §2.14.2: GL_POSITION and GL_SPOT_DIRECTION are transformed by the model-view matrix
        // current when they are set (the direction by its upper-left 3x3); mmm's world-space
        // lights are set after the view transform, eye-space ones under the identity.
        const glm::vec4 position = light.eye_space ? light.position : view * light.position;
        const glm::vec3 spot = light.eye_space ? light.spot_direction : glm::mat3(view) * light.spot_direction;
        if (position.w == 0.0f) {
            eye.position_eye = glm::vec4(normalized(glm::vec3(position)), 0.0f);
        } else {
            // A homogeneous point: the light is at (x/w, y/w, z/w).
            eye.position_eye = glm::vec4(position.x / position.w, position.y / position.w,
                                         position.z / position.w, 1.0f);
        }
        eye.spot_direction_eye = normalized(spot);
        if (light.spot_cutoff_degrees != 180.0f) {
            // GL accepts cutoffs in [0, 90] (or 180); anything else is an error there and is
            // clamped here. The cosine is taken in double and rounded once to float.
            const double degrees = std::fmin(std::fmax(static_cast<double>(light.spot_cutoff_degrees), 0.0), 90.0);
            eye.spot_cos_cutoff = static_cast<float>(det_cos(degrees * k_degrees_to_radians));
        }
        result.push_back(eye);
    }
    return result;
}

namespace {

// What light_vertex does not report, at no cost: its calls compile away.
struct NoReport {
    void base(const glm::vec3&) {}
    void light(std::size_t, const LightRay&, float, float, const LightTerms*) {}
};

// light_vertex's sums, reporting each term to `report` (NoReport for the render).
template <class Report>
VertexColor light_vertex_reporting(const glm::vec3& eye_position, const glm::vec3& eye_normal, const Material& material,
                                   const glm::vec4& vertex_color, const std::vector<EyeLight>& lights, const Scene& scene,
                                   Report& report)
{
    // GL_COLOR_MATERIAL with GL_AMBIENT_AND_DIFFUSE: the current colour stands in for both.
    const bool color_material = scene.color_material || material.color_material;
    const glm::vec4& a_cm = color_material ? vertex_color : material.ambient;
    const glm::vec4& d_cm = color_material ? vertex_color : material.diffuse;
    const bool separate = scene.color_control == ColorControl::separate_specular;

    glm::vec3 primary = glm::vec3(material.emission) + product(a_cm, scene.global_ambient);
    report.base(primary);
    glm::vec3 secondary(0.0f);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const EyeLight& light = lights[i];
        const LightRay ray = ray_to_light(light, eye_position);
        const float att = attenuation(light, ray.distance);
        const float spot = spot_factor(light, ray.to_light);
        if (spot == 0.0f) {
            report.light(i, ray, att, spot, nullptr);
            continue;  // outside the cone everything, ambient included, is multiplied by 0
        }
        const float weight = att * spot;
        const LightTerms terms =
            light_terms(light, ray.to_light, eye_position, eye_normal, a_cm, d_cm, material, scene.local_viewer);
        report.light(i, ray, att, spot, &terms);
        if (separate) {
            primary += terms.ambient_diffuse * weight;
            secondary += terms.specular * weight;
        } else {
            primary += (terms.ambient_diffuse + terms.specular) * weight;
        }
    }
    VertexColor out;
    out.primary = glm::vec4(clamp01(primary), detail::clamp01(d_cm.w));
    out.secondary = glm::vec4(clamp01(secondary), 0.0f);
    return out;
}

struct CollectReport {
    LightingTrace& trace;
    void base(const glm::vec3& b) { trace.base = b; }
    void light(std::size_t index, const LightRay& ray, float att, float spot, const LightTerms* terms)
    {
        LightContribution c;
        c.light = index;
        c.to_light = ray.to_light;
        c.distance = ray.distance;
        c.attenuation = att;
        c.spot = spot;
        if (terms != nullptr) {
            c.ambient_diffuse = terms->ambient_diffuse;
            c.specular = terms->specular;
        }
        trace.lights.push_back(c);
    }
};

}  // namespace

VertexColor light_vertex(const glm::vec3& eye_position, const glm::vec3& eye_normal,
                         const Material& material, const glm::vec4& vertex_color,
                         const std::vector<EyeLight>& lights, const Scene& scene)
{
    NoReport none;
    return light_vertex_reporting(eye_position, eye_normal, material, vertex_color, lights, scene, none);
}

VertexColor light_vertex_traced(const glm::vec3& eye_position, const glm::vec3& eye_normal, const Material& material,
                                const glm::vec4& vertex_color, const std::vector<EyeLight>& lights, const Scene& scene,
                                LightingTrace& trace)
{
    CollectReport report{trace};
    return light_vertex_reporting(eye_position, eye_normal, material, vertex_color, lights, scene, report);
}

}  // namespace mmm::raster::detail

namespace mmm::raster {

float shininess_from_ns(float ns)
{
    // See the file comment: Ns is already a Blinn–Phong exponent; GL allows 0..128.
    // fmax/fmin also map a NaN to 0 (fmax(NaN, 0) = 0).
    return std::fmin(std::fmax(ns, 0.0f), 128.0f);
}

}  // namespace mmm::raster
