// mmm's raster::render, said again in OpenGL 1.x fixed-function calls and run by Mesa.
//
// Every choice below mirrors one convention of raster.hpp; where GL needs a less obvious setup
// to compute the same thing (the texture combine, the mip chain, row order), the comment says
// why the two are the same maths. Section numbers are the OpenGL 1.5 specification's.
#include "osmesa_render.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <span>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

#if MMM_HAVE_OSMESA
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace mmm::conformance {

#if !MMM_HAVE_OSMESA

bool osmesa_available() { return false; }

OsmesaResult render_osmesa(const raster::DrawMesh&, const raster::Scene&, raster::Framebuffer&,
                           const OsmesaOptions&) {
    return {"built without OSMesa (libosmesa6-dev was not found when CMake configured)", ""};
}

ChildRender render_osmesa_in_child(const std::string&, const raster::DrawMesh&, const raster::Scene&,
                                   const OsmesaOptions&) {
    return {{"built without OSMesa (libosmesa6-dev was not found when CMake configured)", ""}, {}};
}

ChildTiming time_osmesa_in_child(const std::string&, const raster::DrawMesh&, const raster::Scene&, int,
                                 const OsmesaOptions&) {
    return {{"built without OSMesa (libosmesa6-dev was not found when CMake configured)", ""}, {}};
}

#else

bool osmesa_available() { return true; }

namespace {

constexpr int k_max_lights = 8;  // GL_MAX_LIGHTS is at least 8 (§2.14.1); Mesa has exactly 8
constexpr int k_child_timeout_ms = 300000;  // softpipe draws a 1024x1024 textured frame in seconds

/// An OSMesa context bound to an RGBA8 colour buffer of the scene's size.
class Context {
public:
    Context(int width, int height) : pixels_(static_cast<std::size_t>(width) * height * 4) {
        // 32 depth bits when the driver offers them (Z32_UNORM), so fewer depth ties than with
        // 24 bits compare equal where mmm's float depth still tells them apart.
        for (int depth_bits : {32, 24}) {
            const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, depth_bits,
                                      OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
            context_ = OSMesaCreateContextAttribs(attributes, nullptr);
            if (context_) break;
        }
        if (context_ && !OSMesaMakeCurrent(context_, pixels_.data(), GL_UNSIGNED_BYTE, width, height)) {
            OSMesaDestroyContext(context_);
            context_ = nullptr;
        }
    }
    ~Context() {
        if (context_) OSMesaDestroyContext(context_);
    }
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    bool ok() const { return context_ != nullptr; }

private:
    OSMesaContext context_ = nullptr;
    std::vector<std::uint8_t> pixels_;
};

GLenum gl_wrap(raster::Wrap wrap) {
    switch (wrap) {
        case raster::Wrap::repeat: return GL_REPEAT;
        case raster::Wrap::clamp_to_edge: return GL_CLAMP_TO_EDGE;
        case raster::Wrap::mirrored_repeat: return GL_MIRRORED_REPEAT;
    }
    return GL_REPEAT;
}

/// Uploads one level. raster::Texture keeps the top row of the image first, GL's glTexImage2D
/// takes the row at t = 0 first (§3.8.1), and mmm maps v = 0 to the bottom row: so the rows go
/// in reversed, and both then sample the same texel at the same (s, t).
void upload_level(int level, const raster::Texture& texture, GLint internal_format) {
    // Either storage (8-bit or float) as the floats mmm's sampler reads.
    std::vector<float> rows_bottom_up(texture.texel_count() * 4);
    const auto width = static_cast<std::size_t>(texture.width);
    for (int y = 0; y < texture.height; ++y) {
        const std::size_t source_row = static_cast<std::size_t>(texture.height - 1 - y) * width;
        for (std::size_t x = 0; x < width; ++x) {
            const glm::vec4 texel = texture.texel(source_row + x);
            std::memcpy(rows_bottom_up.data() + (static_cast<std::size_t>(y) * width + x) * 4, &texel, sizeof texel);
        }
    }
    glTexImage2D(GL_TEXTURE_2D, level, internal_format, texture.width, texture.height, 0, GL_RGBA, GL_FLOAT,
                 rows_bottom_up.data());
}

/// A GL texture object holding `texture` with `sampler`'s state. GL 1.x keeps the sampler state
/// in the texture object, so a texture used on both units with different samplers gets two.
GLuint make_texture(const raster::Texture& texture, const raster::Sampler& sampler, GLint internal_format) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    upload_level(0, texture, internal_format);
    GLint max_level = 0;
    if (sampler.filter == raster::Filter::trilinear) {
        // mmm's own mip chain (2x2 box, floor-halving sizes) goes in level by level instead of
        // glGenerateMipmap: the texels are then identical by construction and any difference
        // left is in the level selection (λ) and the blend between levels, the part under test.
        raster::Texture with_mips = texture;
        if (with_mips.mips.empty()) raster::prepare_mipmaps(with_mips);
        for (std::size_t i = 0; i < with_mips.mips.size(); ++i)
            upload_level(static_cast<int>(i + 1), with_mips.mips[i], internal_format);
        max_level = static_cast<GLint>(with_mips.mips.size());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, max_level);
    // mmm applies nearest/bilinear at every λ (raster/src/texture.hpp): GL does the same when
    // the minification and magnification filters are equal (§3.8.8, §3.8.9). Trilinear is
    // LINEAR_MIPMAP_LINEAR below λ = 0... above it, LINEAR when magnifying (c = 0, §3.8.9).
    GLint min_filter = GL_LINEAR;
    GLint mag_filter = GL_LINEAR;
    if (sampler.filter == raster::Filter::nearest) min_filter = mag_filter = GL_NEAREST;
    if (sampler.filter == raster::Filter::trilinear) min_filter = GL_LINEAR_MIPMAP_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min_filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag_filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, static_cast<GLint>(gl_wrap(sampler.wrap_s)));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, static_cast<GLint>(gl_wrap(sampler.wrap_t)));
    return name;
}

/// Texture objects made on first use, one per (scene texture, sampler state).
class TextureCache {
public:
    TextureCache(const raster::Scene& scene, GLint internal_format)
        : scene_(scene), internal_format_(internal_format) {}
    ~TextureCache() {
        for (const auto& [key, name] : names_) glDeleteTextures(1, &name);
    }
    TextureCache(const TextureCache&) = delete;
    TextureCache& operator=(const TextureCache&) = delete;

    /// Whether `index` names a texture mmm samples (raster/src/rasterize.cpp, texture_of).
    bool usable(int index) const {
        if (index < 0 || index >= static_cast<int>(scene_.textures.size())) return false;
        const raster::Texture& t = *scene_.textures[static_cast<std::size_t>(index)];
        return t.width > 0 && t.height > 0;
    }

    /// `index` into scene.textures with `sampler` (raster::unit_sampler of the material's unit);
    /// -1: a 1x1 white texture, the neutral element of GL_MODULATE.
    GLuint get(int index, const raster::Sampler& sampler) {
        const Key key{index, static_cast<int>(sampler.filter), static_cast<int>(sampler.wrap_s), static_cast<int>(sampler.wrap_t)};
        if (auto found = names_.find(key); found != names_.end()) return found->second;
        GLuint name = 0;
        if (index < 0) {
            raster::Texture white{1, 1, {glm::vec4(1.0f)}, {}, {}};
            name = make_texture(white, raster::Sampler{raster::Filter::nearest}, internal_format_);
        } else {
            name = make_texture(*scene_.textures[static_cast<std::size_t>(index)], sampler, internal_format_);
        }
        names_.emplace(key, name);
        return name;
    }

private:
    using Key = std::array<int, 4>;  // texture, filter, wrap_s, wrap_t
    const raster::Scene& scene_;
    GLint internal_format_;
    std::map<Key, GLuint> names_;
};

/// Both GL_COMBINE stages for one channel group (`rgb` = the _RGB names, else the _ALPHA ones).
///
/// mmm computes clamp(mix(tex0, tex1, blend) * primary + secondary) (raster/src/texture.hpp).
/// Unit 0: GL_INTERPOLATE, Arg0 * Arg2 + Arg1 * (1 - Arg2) (GL 1.5 §3.8.13, table 3.24) with
///   Arg0 = GL_TEXTURE1 (the crossbar of GL 1.4 lets unit 0 read unit 1's texel), Arg1 = its own
///   texel, Arg2 = the alpha of the constant colour, which holds `blend`: tex1*b + tex0*(1-b).
/// Unit 1: GL_MODULATE of the previous stage and GL_PRIMARY_COLOR (the lit colour).
/// The secondary colour is added after texturing by the colour sum (§3.9) when lighting with
/// GL_SEPARATE_SPECULAR_COLOR. Each stage clamps to 0..1; the intermediate values are in range
/// already, so only the final clamp is visible, as in mmm.
void combine_stages(bool rgb) {
    struct Names {
        GLenum combine, source[3], operand[3];
        GLint own;  // the operand that reads a source as is
    };
    static constexpr Names k_rgb{GL_COMBINE_RGB, {GL_SOURCE0_RGB, GL_SOURCE1_RGB, GL_SOURCE2_RGB},
                                 {GL_OPERAND0_RGB, GL_OPERAND1_RGB, GL_OPERAND2_RGB}, GL_SRC_COLOR};
    static constexpr Names k_alpha{GL_COMBINE_ALPHA, {GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA},
                                   {GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA}, GL_SRC_ALPHA};
    const Names& n = rgb ? k_rgb : k_alpha;
    const GLenum combine = n.combine;
    const GLenum* source = n.source;
    const GLenum* operand = n.operand;
    const GLint own = n.own;

    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, combine, GL_INTERPOLATE);
    glTexEnvi(GL_TEXTURE_ENV, source[0], GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, operand[0], own);
    glTexEnvi(GL_TEXTURE_ENV, source[1], GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, operand[1], own);
    glTexEnvi(GL_TEXTURE_ENV, source[2], GL_CONSTANT);
    glTexEnvi(GL_TEXTURE_ENV, operand[2], GL_SRC_ALPHA);

    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, combine, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, source[0], GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, operand[0], own);
    glTexEnvi(GL_TEXTURE_ENV, source[1], GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, operand[1], own);
}

void set_up_texture_environment() {
    for (GLenum unit : {GL_TEXTURE0, GL_TEXTURE1}) {
        glActiveTexture(unit);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
        glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
        glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
    }
    combine_stages(true);
    combine_stages(false);
}

void set_light(GLenum name, const raster::Light& light) {
    glEnable(name);
    glLightfv(name, GL_AMBIENT, glm::value_ptr(light.ambient));
    glLightfv(name, GL_DIFFUSE, glm::value_ptr(light.diffuse));
    glLightfv(name, GL_SPECULAR, glm::value_ptr(light.specular));
    // GL_POSITION and GL_SPOT_DIRECTION go through the modelview matrix current at this call
    // (§2.14.2): the caller has loaded the view matrix (world-space lights) or the identity.
    glLightfv(name, GL_POSITION, glm::value_ptr(light.position));
    glLightfv(name, GL_SPOT_DIRECTION, glm::value_ptr(light.spot_direction));
    glLightf(name, GL_SPOT_EXPONENT, light.spot_exponent);
    glLightf(name, GL_SPOT_CUTOFF, light.spot_cutoff_degrees);
    glLightf(name, GL_CONSTANT_ATTENUATION, light.constant_attenuation);
    glLightf(name, GL_LINEAR_ATTENUATION, light.linear_attenuation);
    glLightf(name, GL_QUADRATIC_ATTENUATION, light.quadratic_attenuation);
}

/// Camera and lights. mmm's own matrices go in with glLoadMatrixf: the same floats by
/// construction, so a difference cannot come from gluPerspective's libm tan.
void set_up_transforms_and_lights(const raster::Scene& scene, bool lit) {
    const float aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(raster::projection_matrix(scene.camera, aspect)));
    glMatrixMode(GL_MODELVIEW);
    const glm::mat4 view = raster::view_matrix(scene.camera);
    if (lit) {
        for (int pass = 0; pass < 2; ++pass) {  // eye-space lights under the identity, then world ones
            const bool eye_pass = pass == 0;
            if (eye_pass) glLoadIdentity(); else glLoadMatrixf(glm::value_ptr(view));
            for (std::size_t i = 0; i < scene.lights.size(); ++i)
                if (scene.lights[i].eye_space == eye_pass) set_light(GL_LIGHT0 + static_cast<GLenum>(i), scene.lights[i]);
        }
        glEnable(GL_LIGHTING);
        glEnable(GL_NORMALIZE);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(scene.global_ambient));
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, scene.local_viewer ? GL_TRUE : GL_FALSE);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, scene.two_sided ? GL_TRUE : GL_FALSE);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, scene.color_control == raster::ColorControl::separate_specular
                                                        ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    }
    glLoadMatrixf(glm::value_ptr(view));  // the morphed positions are in world space: model = I
}

/// The material and its draw call's state: colour material (the scene's or its own, GL state
/// per draw call as the sides are, set_faces).
void set_material(const raster::Scene& scene, const raster::Material& material) {
    glDisable(GL_COLOR_MATERIAL);  // off while the material is set, so it is not overridden
    // mmm lights both faces with the same material (raster/src/lighting.hpp).
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, glm::value_ptr(material.ambient));
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, glm::value_ptr(material.diffuse));
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, glm::value_ptr(material.specular));
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, glm::value_ptr(material.emission));
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, material.shininess);
    if (scene.color_material || material.color_material) glEnable(GL_COLOR_MATERIAL);
}

/// Culling and two-sided lighting of the material's draw call (raster::face_state).
void set_faces(const raster::Scene& scene, const raster::Material* material, bool lit) {
    const raster::FaceState faces = raster::face_state(scene, material);
    if (faces.cull_back) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
    if (lit) glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, faces.two_sided ? GL_TRUE : GL_FALSE);
}

/// A raster texture matrix (affine 2D on (s, t, 1)) as GL's 4x4 texture matrix on (s, t, r, q).
glm::mat4 gl_texture_matrix(const glm::mat3& m) {
    glm::mat4 out(1.0f);
    out[0][0] = m[0][0];
    out[0][1] = m[0][1];
    out[1][0] = m[1][0];
    out[1][1] = m[1][1];
    out[3][0] = m[2][0];
    out[3][1] = m[2][1];
    return out;
}

/// Unit `unit` reads texcoord set `set` through `matrix` (GL keeps both per unit).
void set_unit_coordinates(const raster::DrawMesh& mesh, int unit, int set, const glm::mat3& matrix) {
    const std::span<const glm::vec2> coords = set == 1 ? mesh.texcoords1 : mesh.texcoords;
    glClientActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    if (coords.size() == mesh.positions.size() && !coords.empty()) {
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glTexCoordPointer(2, GL_FLOAT, 0, coords.data());
    } else {
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);  // GL's current texcoord (0, 0, 0, 1), as mmm's
        glMultiTexCoord4f(GL_TEXTURE0 + static_cast<GLenum>(unit), 0.0f, 0.0f, 0.0f, 1.0f);
    }
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(glm::value_ptr(gl_texture_matrix(matrix)));
    glMatrixMode(GL_MODELVIEW);
}

/// The material's textures on the two units and the blend factor in the constant colour.
/// A material with one texture is drawn by mmm with that texture alone (rasterize.cpp,
/// shade_fragment): here it goes on unit 0 with its own sampler, white on unit 1, blend 0,
/// and GL_INTERPOLATE then returns the unit-0 texel exactly (tex1 * 0 + tex0 * 1).
/// Without texture coordinates both sample at GL's current texture coordinate (0, 0), as mmm.
/// Each unit's sampler, texcoord set and texture matrix are the material's (raster::unit_sampler,
/// Material::texcoordN, texture_matrixN); a unit-1-only texture moves to unit 0 with its state.
void bind_material_textures(const raster::DrawMesh& mesh, const raster::Scene& scene, const raster::Material* material,
                            TextureCache& cache, float blend) {
    const raster::Material none;
    const raster::Material& m = material ? *material : none;
    const bool has0 = cache.usable(m.texture0);
    const bool has1 = cache.usable(m.texture1);
    const bool textured = has0 || has1;
    GLuint names[2] = {0, 0};
    int source[2] = {0, 1};  // the material unit whose state each GL unit takes
    float factor = blend;
    const auto texture_of = [&](int unit) { return unit == 0 ? m.texture0 : m.texture1; };
    if (has0 && has1) {
        names[0] = cache.get(m.texture0, raster::unit_sampler(scene, material, 0));
        names[1] = cache.get(m.texture1, raster::unit_sampler(scene, material, 1));
    } else if (textured) {
        source[0] = has0 ? 0 : 1;
        names[0] = cache.get(texture_of(source[0]), raster::unit_sampler(scene, material, source[0]));
        names[1] = cache.get(-1, raster::Sampler{});
        factor = 0.0f;
    }
    for (int unit = 0; unit < 2; ++unit) {
        const int from = source[unit];
        set_unit_coordinates(mesh, unit, from == 0 ? m.texcoord0 : m.texcoord1,
                             from == 0 ? m.texture_matrix0 : m.texture_matrix1);
    }
    for (int unit = 0; unit < 2; ++unit) {
        glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        if (textured) {
            glBindTexture(GL_TEXTURE_2D, names[unit]);
            glEnable(GL_TEXTURE_2D);
        } else {
            glDisable(GL_TEXTURE_2D);
        }
    }
    glActiveTexture(GL_TEXTURE0);
    const float constant[4] = {0.0f, 0.0f, 0.0f, factor};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
}

void set_up_vertex_arrays(const raster::DrawMesh& mesh) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    if (!mesh.normals.empty()) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
    }
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);  // no colours: white, as mmm
    if (!mesh.colors.empty()) {
        glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, mesh.colors.data());
    }
    // The texcoord arrays are per material and unit (bind_material_textures).
}

std::string validate(const raster::DrawMesh& mesh, const raster::Scene& scene) {
    if (scene.debug_view != raster::DebugView::none) return "debug views have no GL equivalent";
    if (scene.width <= 0 || scene.height <= 0) return "empty framebuffer";
    if (static_cast<int>(scene.lights.size()) > k_max_lights) return "more than 8 lights (GL_MAX_LIGHTS)";
    if (mesh.indices.size() % 3 != 0) return "index count is not a multiple of 3";
    const std::size_t triangles = mesh.indices.size() / 3;
    if (!mesh.triangle_material.empty() && mesh.triangle_material.size() != triangles)
        return "triangle_material has not one entry per triangle";
    for (std::uint32_t index : mesh.indices)
        if (index >= mesh.positions.size()) return "vertex index out of range";
    for (std::int32_t material : mesh.triangle_material)
        if (material >= static_cast<std::int32_t>(scene.materials.size())) return "material index out of range";
    if (mesh.line_indices.size() % 2 != 0) return "line index count is not even";
    for (const auto list : {mesh.line_indices, mesh.point_indices})
        for (std::uint32_t index : list)
            if (index >= mesh.positions.size()) return "line or point vertex index out of range";
    for (const auto list : {mesh.line_material, mesh.point_material})
        for (std::int32_t material : list)
            if (material >= static_cast<std::int32_t>(scene.materials.size())) return "material index out of range";
    return {};
}

/// Draws primitives [first, end) of one kind (`per` indices each, GL `mode`) in runs of
/// consecutive primitives with the same material, in submission order (depth ties are resolved
/// by order under GL_LESS, the same as mmm's in-order tiles).
void draw_runs(const raster::DrawMesh& mesh, GLenum mode, std::size_t per, std::span<const std::uint32_t> indices,
               std::span<const std::int32_t> materials, std::size_t first, std::size_t end,
               const raster::Scene& scene, TextureCache& cache, bool lit) {
    auto material_of = [&](std::size_t t) { return t < materials.size() ? materials[t] : -1; };
    while (first < end) {
        const int material_index = material_of(first);
        std::size_t run_end = first + 1;
        while (run_end < end && material_of(run_end) == material_index) ++run_end;
        const raster::Material* material =
            material_index < 0 ? nullptr : &scene.materials[static_cast<std::size_t>(material_index)];
        if (lit) set_material(scene, material ? *material : raster::Material{});
        set_faces(scene, material, lit);
        bind_material_textures(mesh, scene, material, cache, scene.blend);
        glDrawElements(mode, static_cast<GLsizei>((run_end - first) * per), GL_UNSIGNED_INT, indices.data() + first * per);
        first = run_end;
    }
}

/// Triangles, then lines (GL_LINES, width 1, not smoothed) and points (GL_POINTS, size 1), in
/// the mesh's run order (raster::DrawMesh::order; what the runs do not reach comes after them,
/// triangles, lines, points).
void draw_primitives(const raster::DrawMesh& mesh, const raster::Scene& scene, TextureCache& cache, bool lit) {
    glLineWidth(1.0f);  // GL's defaults, set so the mirror says what it draws (§3.3, §3.4)
    glPointSize(1.0f);
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_POINT_SMOOTH);
    const std::size_t totals[3] = {mesh.indices.size() / 3, mesh.line_indices.size() / 2, mesh.point_indices.size()};
    std::size_t drawn[3] = {0, 0, 0};
    const auto draw_kind = [&](int kind, std::size_t count) {
        const std::size_t first = std::min(drawn[kind], totals[kind]);
        const std::size_t end = std::min(drawn[kind] + count, totals[kind]);
        drawn[kind] += count;
        if (kind == 0) draw_runs(mesh, GL_TRIANGLES, 3, mesh.indices, mesh.triangle_material, first, end, scene, cache, lit);
        if (kind == 1) draw_runs(mesh, GL_LINES, 2, mesh.line_indices, mesh.line_material, first, end, scene, cache, lit);
        if (kind == 2) draw_runs(mesh, GL_POINTS, 1, mesh.point_indices, mesh.point_material, first, end, scene, cache, lit);
    };
    for (const raster::PrimitiveRun& run : mesh.order) draw_kind(static_cast<int>(run.kind) % 3, run.count);
    for (int kind = 0; kind < 3; ++kind) {
        if (drawn[kind] < totals[kind]) draw_kind(kind, totals[kind] - drawn[kind]);
    }
}

/// glReadPixels returns the bottom row first (§4.3.2); raster::Framebuffer keeps the top first.
void read_back(const raster::Scene& scene, raster::Framebuffer& target) {
    const std::size_t width = static_cast<std::size_t>(scene.width);
    const std::size_t height = static_cast<std::size_t>(scene.height);
    std::vector<std::uint8_t> rgba(width * height * 4);
    std::vector<float> depth(width * height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, scene.width, scene.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glReadPixels(0, 0, scene.width, scene.height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    target.width = scene.width;
    target.height = scene.height;
    target.color.assign(width * height, glm::vec4(0.0f));
    target.depth.assign(width * height, 1.0f);
    for (std::size_t y = 0; y < height; ++y) {
        const std::size_t gl_row = height - 1 - y;
        for (std::size_t x = 0; x < width; ++x) {
            const std::uint8_t* p = &rgba[(gl_row * width + x) * 4];
            target.color[y * width + x] = glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
            target.depth[y * width + x] = depth[gl_row * width + x];
        }
    }
}

bool has_extension(const char* name) {
    const char* all = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
    return all && std::strstr(all, name) != nullptr;
}

}  // namespace

OsmesaResult render_osmesa(const raster::DrawMesh& mesh, const raster::Scene& scene, raster::Framebuffer& target,
                           const OsmesaOptions& options) {
    OsmesaResult result;
    result.error = validate(mesh, scene);
    if (!result.ok()) return result;
    Context context(scene.width, scene.height);
    if (!context.ok()) return {"OSMesaCreateContextAttribs/OSMesaMakeCurrent failed", ""};
    const auto start = std::chrono::steady_clock::now();
    result.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const bool float_textures = options.float_textures && has_extension("GL_ARB_texture_float");

    glViewport(0, 0, scene.width, scene.height);
    glDisable(GL_DITHER);  // on by default (§4.1.9); mmm rounds to nearest
    glClearColor(scene.background.r, scene.background.g, scene.background.b, scene.background.a);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);  // enabled per material run (set_faces)
    // raster::render lights whenever scene.lighting, with no lights too (emission + global
    // ambient only): GL with GL_LIGHTING on and every light off gives the same (§2.14.1).
    const bool lit = scene.lighting;
    set_up_transforms_and_lights(scene, lit);
    set_up_texture_environment();
    set_up_vertex_arrays(mesh);
    {
        TextureCache cache(scene, float_textures ? GL_RGBA32F_ARB : GL_RGBA8);
        draw_primitives(mesh, scene, cache, lit);
        glFinish();
        read_back(scene, target);
    }
    result.draw_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
        result.error = "GL error 0x" + std::to_string(error);
    return result;
}

namespace {

bool write_all(int fd, const void* data, std::size_t size) {
    const char* bytes = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, bytes, size);
        if (n <= 0) return false;
        bytes += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

bool write_string(int fd, const std::string& s) {
    const std::uint64_t size = s.size();
    return write_all(fd, &size, sizeof size) && write_all(fd, s.data(), s.size());
}

/// Reads a child's message: error, renderer, pixel bytes, each as (uint64 size, bytes).
bool parse_message(const std::vector<char>& message, ChildRender& out) {
    std::size_t at = 0;
    auto next = [&](std::string& s) {
        std::uint64_t size = 0;
        if (message.size() - at < sizeof size) return false;
        std::memcpy(&size, message.data() + at, sizeof size);
        at += sizeof size;
        if (message.size() - at < size) return false;
        s.assign(message.data() + at, static_cast<std::size_t>(size));
        at += static_cast<std::size_t>(size);
        return true;
    };
    std::string pixels;
    if (!next(out.result.error) || !next(out.result.renderer) || !next(pixels)) return false;
    out.rgba8.assign(pixels.begin(), pixels.end());
    return true;
}


/// Runs `work` in a forked child with GALLIUM_DRIVER = `driver`; `work` returns the payload
/// (error, renderer, bytes) that comes back through a pipe. false: no answer (out says why).
template <typename Work>
bool run_in_child(const std::string& driver, Work work, ChildRender& out) {
    int fds[2];
    if (::pipe(fds) != 0) {
        out.result.error = "pipe() failed";
        return false;
    }
    const pid_t child = ::fork();
    if (child < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        out.result.error = "fork() failed";
        return false;
    }
    if (child == 0) {
        ::close(fds[0]);
        ::setenv("GALLIUM_DRIVER", driver.c_str(), 1);
        std::string error, renderer, bytes;
        work(error, renderer, bytes);
        const bool sent = write_string(fds[1], error) && write_string(fds[1], renderer) && write_string(fds[1], bytes);
        ::close(fds[1]);
        ::_exit(sent ? 0 : 1);
    }
    ::close(fds[1]);
    // A child that hangs (a Mesa that waits for a thread fork() did not copy) must not hang the
    // test: no byte for k_child_timeout_ms and it is killed.
    std::vector<char> message;
    char buffer[1 << 16];
    bool timed_out = false;
    for (;;) {
        pollfd ready{fds[0], POLLIN, 0};
        const int polled = ::poll(&ready, 1, k_child_timeout_ms);
        if (polled == 0) {
            timed_out = true;
            ::kill(child, SIGKILL);
            break;
        }
        if (polled < 0) continue;  // EINTR
        const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
        if (n <= 0) break;
        message.insert(message.end(), buffer, buffer + n);
    }
    ::close(fds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    if (timed_out) {
        out = {};
        out.result.error = "the " + driver + " child did not answer within " + std::to_string(k_child_timeout_ms / 1000) + " s";
        return false;
    }
    if (!parse_message(message, out)) {
        out = {};
        out.result.error = WIFSIGNALED(status) ? "the " + driver + " child died of signal " + std::to_string(WTERMSIG(status))
                                               : "the " + driver + " child sent an incomplete answer";
        return false;
    }
    return true;
}

}  // namespace

ChildRender render_osmesa_in_child(const std::string& driver, const raster::DrawMesh& mesh,
                                   const raster::Scene& scene, const OsmesaOptions& options) {
    ChildRender out;
    run_in_child(driver, [&](std::string& error, std::string& renderer, std::string& bytes) {
        raster::Framebuffer framebuffer;
        const OsmesaResult result = render_osmesa(mesh, scene, framebuffer, options);
        error = result.error;
        renderer = result.renderer;
        // framebuffer.color holds k / 255: back to the bytes Mesa stored
        for (const glm::vec4& c : framebuffer.color)
            for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<char>(std::lround(c[i] * 255.0f)));
    }, out);
    return out;
}

ChildTiming time_osmesa_in_child(const std::string& driver, const raster::DrawMesh& mesh, const raster::Scene& scene,
                                 int frames, const OsmesaOptions& options) {
    ChildRender raw;
    run_in_child(driver, [&](std::string& error, std::string& renderer, std::string& bytes) {
        for (int f = 0; f < frames && error.empty(); ++f) {
            raster::Framebuffer framebuffer;
            const OsmesaResult result = render_osmesa(mesh, scene, framebuffer, options);
            const double seconds = result.draw_seconds;
            error = result.error;
            renderer = result.renderer;
            bytes.append(reinterpret_cast<const char*>(&seconds), sizeof seconds);
        }
    }, raw);
    ChildTiming timing{raw.result, {}};
    for (std::size_t at = 0; at + sizeof(double) <= raw.rgba8.size(); at += sizeof(double)) {
        double seconds = 0.0;
        std::memcpy(&seconds, raw.rgba8.data() + at, sizeof seconds);
        timing.seconds.push_back(seconds);
    }
    return timing;
}

#endif

}  // namespace mmm::conformance
