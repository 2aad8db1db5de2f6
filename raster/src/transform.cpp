// Stage 1: object → eye → clip → window space (GL 1.5 §2.11); stage 2, vertex_lighting.cpp,
// lights the vertices.
//
// mmm has no model matrix: the mesh is in world space, so GL's model-view matrix is the
// camera's view matrix. Both matrices are built in double from the camera and rounded to float
// once, with mmm's own tan, so every platform gets the same 32 floats.
#include <algorithm>
#include <cmath>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "detmath.hpp"
#include "pipeline.hpp"
#include "stages.hpp"

namespace mmm::raster {

namespace {

struct Vec3d {
    double x, y, z;
};
Vec3d operator-(Vec3d a, Vec3d b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(Vec3d a, Vec3d b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3d cross(Vec3d a, Vec3d b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3d normalized(Vec3d a)
{
    const double length = std::sqrt(dot(a, a));
    if (length == 0.0) return a;  // degenerate camera: keep zeros rather than NaN
    return {a.x / length, a.y / length, a.z / length};
}
Vec3d to_double(const glm::vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

glm::mat4 view_matrix(const Camera& camera)
{
    // gluLookAt (GLU 1.3 §4.1): f = normalize(target - eye), s = normalize(f × up),
    // u = s × f; the rows of the rotation are s, u, -f, followed by a translation by -eye.
    const Vec3d eye = to_double(camera.eye);
    const Vec3d f = normalized(to_double(camera.target) - eye);
    const Vec3d s = normalized(cross(f, to_double(camera.up)));
    const Vec3d u = cross(s, f);
    glm::mat4 m(1.0f);  // glm is column-major: m[column][row]
    m[0][0] = static_cast<float>(s.x);
    m[1][0] = static_cast<float>(s.y);
    m[2][0] = static_cast<float>(s.z);
    m[0][1] = static_cast<float>(u.x);
    m[1][1] = static_cast<float>(u.y);
    m[2][1] = static_cast<float>(u.z);
    m[0][2] = static_cast<float>(-f.x);
    m[1][2] = static_cast<float>(-f.y);
    m[2][2] = static_cast<float>(-f.z);
    m[3][0] = static_cast<float>(-dot(s, eye));
    m[3][1] = static_cast<float>(-dot(u, eye));
    m[3][2] = static_cast<float>(dot(f, eye));
    return m;
}

glm::mat4 projection_matrix(const Camera& camera, float aspect)
{
    // gluPerspective (GLU 1.3 §4.1): f = cot(fovy / 2),
    //   | f/aspect  0        0                 0          |
    //   | 0         f        0                 0          |
    //   | 0         0  (far+near)/(near-far)  2·far·near/(near-far) |
    //   | 0         0       -1                 0          |
    constexpr double k_pi = 3.14159265358979323846;
    const double half_fovy = static_cast<double>(camera.fovy_degrees) * (k_pi / 360.0);
    const double f = 1.0 / detail::det_tan(half_fovy);
    const double n = camera.z_near;
    const double far = camera.z_far;
    glm::mat4 m(0.0f);
    m[0][0] = static_cast<float>(f / static_cast<double>(aspect));
    m[1][1] = static_cast<float>(f);
    m[2][2] = static_cast<float>((far + n) / (n - far));
    m[3][2] = static_cast<float>(2.0 * far * n / (n - far));
    m[2][3] = -1.0f;
    return m;
}

namespace detail {

namespace {

// GL_NORMALIZE: n / |n|. A zero normal (an OBJ can have one) stays zero instead of NaN; its
// lighting is then ambient and emission only, which is what GL gives for a zero normal too.
glm::vec3 normalize_or_zero(const glm::vec3& n)
{
    const float length_squared = n.x * n.x + n.y * n.y + n.z * n.z;
    if (!(length_squared > 0.0f)) return glm::vec3(0.0f);
    const float length = std::sqrt(length_squared);
    return glm::vec3(n.x / length, n.y / length, n.z / length);
}

}  // namespace

void transform_vertices(FrameContext& frame, std::size_t begin, std::size_t end)
{
    const DrawMesh& mesh = *frame.mesh;
    const glm::mat4& view = frame.view;
    const glm::mat4& projection = frame.projection;
    const bool has_normals = mesh.normals.size() == mesh.positions.size();
    const bool has_uv = mesh.texcoords.size() == mesh.positions.size();
    const bool has_uv1 = mesh.texcoords1.size() == mesh.positions.size();
    for (std::size_t v = begin; v < end; ++v) {
        // Eye coordinates (§2.11): the view matrix times (x, y, z, 1); its last row is (0,0,0,1).
        const glm::vec4 eye = view * glm::vec4(mesh.positions[v], 1.0f);
        ShadedVertex& out = frame.shaded[v];
        out.clip = projection * eye;
        // Normals go through the inverse transpose of the model-view's upper 3×3 (§2.11.3) and
        // are then normalised (GL_NORMALIZE). GL's current normal, when there is none, is +z.
        const glm::vec3 object_normal = has_normals ? mesh.normals[v] : glm::vec3(0.0f, 0.0f, 1.0f);
        out.normal_eye = normalize_or_zero(frame.normal_matrix * object_normal);
        out.uv = has_uv ? mesh.texcoords[v] : glm::vec2(0.0f);
        out.uv1 = has_uv1 ? mesh.texcoords1[v] : glm::vec2(0.0f);
        frame.eye_positions[v] = glm::vec3(eye);
        // The viewport transform and snapping (setup.cpp) belong to the vertex too: facing
        // (assemble.cpp) is the sign of the snapped triangle's area.
        frame.outcodes[v] = outcode(out.clip, frame.planes);
        // Outside, nothing reads the window position; it is still written, so no byte of the
        // frame is left unset.
        frame.screen[v] = frame.outcodes[v] == 0 ? to_screen(out.clip, frame.width, frame.height) : ScreenVertex{};
    }
}

}  // namespace detail
}  // namespace mmm::raster
