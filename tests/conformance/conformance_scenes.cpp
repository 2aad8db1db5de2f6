// The hand-built conformance scenes. Geometry uses only +, -, *, / and sqrt (no libm sin/cos),
// so the inputs are the same bits on every machine, like mmm's own reference paths.
#include "conformance_scenes.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace mmm::conformance {

raster::DrawMesh ConformanceCase::mesh() const {
    return {positions, normals, texcoords, colors, indices, triangle_material, {}};
}

namespace {

/// Appends a (cells+1)² grid of vertices from `vertex(i, j)` and its 2·cells² CCW triangles
/// (CCW seen from the side `u × v` points to, with i along u and j along v).
template <typename Vertex>
void add_grid(ConformanceCase& c, int cells, Vertex vertex) {
    const auto first = static_cast<std::uint32_t>(c.positions.size());
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) vertex(i, j);
    const auto row = static_cast<std::uint32_t>(cells + 1);
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(cells); ++j) {
        for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(cells); ++i) {
            const std::uint32_t a = first + j * row + i, b = a + 1, d = a + row, e = d + 1;
            c.indices.insert(c.indices.end(), {a, b, e, a, e, d});
        }
    }
}

/// A unit sphere as a cube whose faces are pushed out to radius 1 ("cube sphere"): normals are
/// the positions, each face carries its own 0..1 UVs.
void add_cube_sphere(ConformanceCase& c, int cells) {
    const glm::vec3 centres[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 firsts[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
    for (int f = 0; f < 6; ++f) {
        const glm::vec3 centre = centres[f], u = firsts[f], v = glm::cross(centre, u);  // u × v = centre
        add_grid(c, cells, [&](int i, int j) {
            const float s = static_cast<float>(i) / static_cast<float>(cells);
            const float t = static_cast<float>(j) / static_cast<float>(cells);
            const glm::vec3 p = glm::normalize(centre + (2.0f * s - 1.0f) * u + (2.0f * t - 1.0f) * v);
            c.positions.push_back(p);
            c.normals.push_back(p);
            c.texcoords.push_back({s, t});
        });
    }
}

/// The plane y = 0, x in -1..1, z from 1 to 1 - 2 * depth, UVs 0..uv_repeat across it: seen
/// from above at a grazing angle it shows magnification near and heavy minification far.
void add_floor(ConformanceCase& c, int cells, float depth, float uv_repeat, float uv_offset = 0.0f) {
    add_grid(c, cells, [&](int i, int j) {
        const float s = static_cast<float>(i) / static_cast<float>(cells);
        const float t = static_cast<float>(j) / static_cast<float>(cells);
        c.positions.push_back({2.0f * s - 1.0f, 0.0f, 1.0f - 2.0f * depth * t});
        c.normals.push_back({0.0f, 1.0f, 0.0f});
        c.texcoords.push_back({s * uv_repeat + uv_offset, t * uv_repeat + uv_offset});
    });
}

/// The saddle y = k (x² - z²) over -1..1², normals from its gradient: both faces are seen.
void add_saddle(ConformanceCase& c, int cells, float k) {
    add_grid(c, cells, [&](int i, int j) {
        const float x = 2.0f * static_cast<float>(i) / static_cast<float>(cells) - 1.0f;
        const float z = 1.0f - 2.0f * static_cast<float>(j) / static_cast<float>(cells);
        c.positions.push_back({x, k * (x * x - z * z), z});
        c.normals.push_back(glm::normalize(glm::vec3(-2.0f * k * x, 1.0f, 2.0f * k * z)));
        c.texcoords.push_back({0.5f * (x + 1.0f), 0.5f * (z + 1.0f)});
    });
}

/// A checkerboard with one odd cell in the image's top-left corner (row 0), so a flipped V or
/// a mirrored U shows as a moved marker, not as an invisible symmetric change.
raster::Texture checker(int width, int height, int cell, glm::vec4 a, glm::vec4 b) {
    raster::Texture t{width, height, {}, {}, {}};
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            glm::vec4 colour = ((x / cell + y / cell) % 2 == 0) ? a : b;
            if (x < cell && y < cell) colour = {1.0f, 0.1f, 0.1f, 1.0f};
            t.texels.push_back(colour);
        }
    }
    return t;
}

/// Smooth ramps: red grows to the right, green grows downwards in the image (so towards v = 0),
/// alpha falls to the right. Every texel differs from its neighbours: texel-centre and filter
/// offsets show at once.
raster::Texture ramps(int width, int height) {
    raster::Texture t{width, height, {}, {}, {}};
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const float fx = (static_cast<float>(x) + 0.5f) / static_cast<float>(width);
            const float fy = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
            t.texels.push_back({fx, fy, 0.5f * (1.0f - fx) + 0.25f, 1.0f - 0.5f * fx});
        }
    }
    return t;
}

ConformanceCase make_case(std::string name, std::string what) {
    ConformanceCase c;
    c.name = std::move(name);
    c.what = std::move(what);
    return c;
}

raster::Light directional(glm::vec3 towards) { return raster::Light{glm::vec4(towards, 0.0f)}; }

ConformanceCase lit_sphere() {
    ConformanceCase c = make_case("lit_sphere", "directional world-space light, specular highlight, single colour");
    add_cube_sphere(c, 24);
    c.scene.width = c.scene.height = 256;
    c.scene.lights = {directional({1.0f, 1.0f, 1.0f})};
    c.scene.materials = {raster::Material{}};
    c.scene.materials[0].specular = {0.9f, 0.9f, 0.9f, 1.0f};
    c.scene.materials[0].shininess = 40.0f;
    c.triangle_material.assign(c.indices.size() / 3, 0);
    return c;
}

ConformanceCase point_and_spot() {
    ConformanceCase c = make_case("point_and_spot", "point light with attenuation, spot light, local viewer, separate specular");
    add_cube_sphere(c, 32);
    c.scene.width = c.scene.height = 256;
    c.scene.background = {0.1f, 0.1f, 0.2f, 1.0f};
    raster::Light point{{2.0f, 1.0f, 2.0f, 1.0f}};
    point.diffuse = {1.0f, 0.8f, 0.6f, 1.0f};
    point.linear_attenuation = 0.2f;
    point.quadratic_attenuation = 0.05f;
    raster::Light spot{{-1.5f, 2.0f, 1.5f, 1.0f}};
    spot.spot_direction = glm::vec3(1.5f, -2.0f, -1.5f);
    spot.spot_cutoff_degrees = 25.0f;
    spot.spot_exponent = 8.0f;
    spot.diffuse = {0.3f, 0.6f, 1.0f, 1.0f};
    spot.ambient = {0.05f, 0.05f, 0.1f, 1.0f};
    c.scene.lights = {point, spot};
    c.scene.local_viewer = true;
    c.scene.color_control = raster::ColorControl::separate_specular;
    raster::Material m;
    m.diffuse = {0.7f, 0.7f, 0.7f, 0.8f};
    m.specular = {1.0f, 1.0f, 1.0f, 1.0f};
    m.emission = {0.05f, 0.0f, 0.0f, 1.0f};
    m.shininess = 90.0f;
    c.scene.materials = {m};
    c.triangle_material.assign(c.indices.size() / 3, 0);
    return c;
}

ConformanceCase two_sided_saddle() {
    ConformanceCase c = make_case("two_sided_saddle", "two-sided lighting, eye-space light, back faces lit with -N");
    add_saddle(c, 40, 0.6f);
    c.scene.width = c.scene.height = 256;
    c.scene.camera.eye = {0.6f, 1.6f, 2.4f};
    c.scene.two_sided = true;
    raster::Light head{{0.0f, 0.0f, 1.0f, 0.0f}};
    head.eye_space = true;
    raster::Light side = directional({-1.0f, -0.5f, 0.2f});
    side.diffuse = {0.2f, 0.9f, 0.3f, 1.0f};
    c.scene.lights = {head, side};
    c.scene.materials = {raster::Material{}};
    c.scene.materials[0].specular = {0.5f, 0.5f, 0.5f, 1.0f};
    c.scene.materials[0].shininess = 12.0f;
    c.triangle_material.assign(c.indices.size() / 3, 0);
    return c;
}

ConformanceCase color_material_culled() {
    ConformanceCase c = make_case("color_material_culled", "GL_COLOR_MATERIAL from vertex colours, back-face culling");
    add_cube_sphere(c, 12);
    for (const glm::vec3& p : c.positions) c.colors.push_back({0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, 0.5f + 0.5f * p.z, 1.0f});
    c.scene.width = 200;
    c.scene.height = 160;
    c.scene.camera.eye = {1.5f, 1.2f, 2.5f};
    c.scene.lights = {directional({0.3f, 1.0f, 0.8f})};
    c.scene.color_material = true;
    c.scene.cull_back_faces = true;
    return c;
}

ConformanceCase unlit_colours() {
    ConformanceCase c = make_case("unlit_colours", "lighting off: interpolated vertex colours only");
    add_cube_sphere(c, 8);
    for (const glm::vec3& p : c.positions) c.colors.push_back({p.x * p.x, p.y * p.y, p.z * p.z, 1.0f});
    c.scene.width = c.scene.height = 128;
    c.scene.lighting = false;
    return c;
}

ConformanceCase floor_case(std::string name, std::string what, raster::Sampler sampler, raster::Texture texture,
                           float uv_repeat, float uv_offset = 0.0f) {
    ConformanceCase c = make_case(std::move(name), std::move(what));
    add_floor(c, 8, 4.0f, uv_repeat, uv_offset);
    c.scene.width = c.scene.height = 256;
    c.scene.camera.eye = {0.0f, 0.7f, 1.6f};
    c.scene.camera.target = {0.0f, 0.0f, -2.0f};
    c.scene.camera.fovy_degrees = 55.0f;
    c.scene.lighting = false;
    c.scene.textures = {std::make_shared<const raster::Texture>(std::move(texture))};
    c.scene.sampler0 = sampler;
    c.scene.sampler1 = sampler;
    raster::Material m;
    m.texture0 = 0;
    c.scene.materials = {m};
    c.triangle_material.assign(c.indices.size() / 3, 0);
    return c;
}

ConformanceCase two_textures() {
    ConformanceCase c = make_case("two_textures", "GL_INTERPOLATE of two textures at blend 0.35, modulated by the lit colour");
    add_cube_sphere(c, 16);
    c.scene.width = c.scene.height = 256;
    c.scene.camera.eye = {1.2f, 0.9f, 2.6f};
    raster::Light light = directional({0.5f, 0.8f, 1.0f});
    c.scene.lights = {light};
    c.scene.color_control = raster::ColorControl::separate_specular;
    c.scene.textures = {std::make_shared<const raster::Texture>(checker(32, 32, 4, {0.9f, 0.9f, 0.2f, 1.0f}, {0.1f, 0.3f, 0.8f, 1.0f})),
                        std::make_shared<const raster::Texture>(ramps(20, 12))};
    c.scene.blend = 0.35f;
    raster::Material m;
    m.specular = {0.6f, 0.6f, 0.6f, 1.0f};
    m.shininess = 20.0f;
    m.texture0 = 0;
    m.texture1 = 1;
    c.scene.materials = {m};
    c.triangle_material.assign(c.indices.size() / 3, 0);
    return c;
}

ConformanceCase material_bands() {
    ConformanceCase c = make_case("material_bands", "per-triangle materials in runs, default material (-1) among them");
    add_cube_sphere(c, 10);
    c.scene.width = c.scene.height = 160;
    c.scene.lights = {directional({-0.4f, 0.6f, 1.0f})};
    const glm::vec4 colours[3] = {{0.9f, 0.2f, 0.2f, 1.0f}, {0.2f, 0.8f, 0.3f, 1.0f}, {0.3f, 0.3f, 0.9f, 0.5f}};
    for (const glm::vec4& colour : colours) {
        raster::Material m;
        m.diffuse = colour;
        m.ambient = colour * 0.3f;
        m.specular = {0.4f, 0.4f, 0.4f, 1.0f};
        m.shininess = 5.0f;
        c.scene.materials.push_back(m);
    }
    const std::size_t triangles = c.indices.size() / 3;
    for (std::size_t t = 0; t < triangles; ++t) c.triangle_material.push_back(static_cast<std::int32_t>((t / 50) % 4) - 1);
    return c;
}

}  // namespace

std::vector<ConformanceCase> conformance_cases() {
    std::vector<ConformanceCase> cases;
    cases.push_back(lit_sphere());
    cases.push_back(point_and_spot());
    cases.push_back(two_sided_saddle());
    cases.push_back(color_material_culled());
    cases.push_back(unlit_colours());
    cases.push_back(material_bands());
    const raster::Texture board = checker(16, 16, 2, {0.95f, 0.95f, 0.95f, 1.0f}, {0.05f, 0.2f, 0.1f, 1.0f});
    cases.push_back(floor_case("texture_nearest_repeat", "GL_NEAREST, GL_REPEAT: texel centres and the V direction",
                               {raster::Filter::nearest, raster::Wrap::repeat, raster::Wrap::repeat}, board, 3.0f));
    cases.push_back(floor_case("texture_bilinear_clamp_mirror", "GL_LINEAR, CLAMP_TO_EDGE in s, MIRRORED_REPEAT in t",
                               {raster::Filter::bilinear, raster::Wrap::clamp_to_edge, raster::Wrap::mirrored_repeat},
                               ramps(12, 10), 3.0f, -1.0f));
    cases.push_back(floor_case("texture_trilinear", "GL_LINEAR_MIPMAP_LINEAR on a receding floor: mip selection",
                               {raster::Filter::trilinear, raster::Wrap::repeat, raster::Wrap::repeat},
                               checker(64, 64, 4, {0.9f, 0.9f, 0.9f, 1.0f}, {0.1f, 0.1f, 0.4f, 1.0f}), 8.0f));
    cases.push_back(floor_case("texture_trilinear_npot", "trilinear on a 48x20 texture: floor-halving mip sizes",
                               {raster::Filter::trilinear, raster::Wrap::repeat, raster::Wrap::repeat}, ramps(48, 20), 6.0f));
    cases.push_back(two_textures());
    return cases;
}

}  // namespace mmm::conformance
