// Meshes and textures of the self-test (see builders.hpp). Every float is either a literal or
// the result of + − × ÷ √ in float, so the inputs are the same bits on every build.
#include "builders.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <tuple>
#include <vector>

namespace mmm::selftest::detail {
namespace {

/// One OBJ face corner: 1-based v, vt, vn.
using Corner = std::array<int, 3>;

// The demo cube's face lines (front, right, back, left, top, bottom), shared by both shapes.
constexpr std::array<std::array<Corner, 3>, 12> k_demo_faces = {{
    {{{1, 1, 1}, {2, 2, 1}, {3, 3, 1}}}, {{{1, 1, 1}, {3, 3, 1}, {4, 4, 1}}},
    {{{2, 1, 2}, {6, 2, 2}, {7, 3, 2}}}, {{{2, 1, 2}, {7, 3, 2}, {3, 4, 2}}},
    {{{6, 1, 3}, {5, 2, 3}, {8, 3, 3}}}, {{{6, 1, 3}, {8, 3, 3}, {7, 4, 3}}},
    {{{5, 1, 4}, {1, 2, 4}, {4, 3, 4}}}, {{{5, 1, 4}, {4, 3, 4}, {8, 4, 4}}},
    {{{4, 1, 5}, {3, 2, 5}, {7, 3, 5}}}, {{{4, 1, 5}, {7, 3, 5}, {8, 4, 5}}},
    {{{5, 1, 6}, {6, 2, 6}, {2, 3, 6}}}, {{{5, 1, 6}, {2, 3, 6}, {1, 4, 6}}},
}};
constexpr std::array<glm::vec2, 4> k_demo_texcoords = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};

/// The unified vertex arrays of an OBJ with these v, vt, vn and the demo's face lines.
morph::Frame unify(const std::array<glm::vec3, 8>& v, const std::array<glm::vec3, 6>& vn) {
    morph::Frame frame;
    std::map<Corner, std::uint32_t> seen;
    for (const auto& face : k_demo_faces) {
        for (const Corner& c : face) {
            const auto [it, inserted] = seen.try_emplace(c, static_cast<std::uint32_t>(frame.positions.size()));
            if (inserted) {
                frame.positions.push_back(v[static_cast<std::size_t>(c[0] - 1)]);
                frame.texcoords.push_back(k_demo_texcoords[static_cast<std::size_t>(c[1] - 1)]);
                frame.normals.push_back(vn[static_cast<std::size_t>(c[2] - 1)]);
            }
            frame.indices.push_back(it->second);
        }
    }
    return frame;
}

float ratio(int i, int n) { return static_cast<float>(i) / static_cast<float>(n); }

/// The indices of an (nu + 1) × (nv + 1) vertex grid starting at `base`, two CCW triangles per
/// cell (in the grid's own u, v orientation).
void grid_indices(int nu, int nv, std::uint32_t base, std::vector<std::uint32_t>& out) {
    const auto row = static_cast<std::uint32_t>(nu + 1);
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            const std::uint32_t a = base + static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
            const std::uint32_t b = a + 1, c = a + row + 1, d = a + row;
            out.insert(out.end(), {a, b, c, a, c, d});
        }
    }
}

std::shared_ptr<raster::Texture> blank(int w, int h) {
    auto texture = std::make_shared<raster::Texture>();
    texture->width = w;
    texture->height = h;
    texture->texels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
    return texture;
}

glm::vec4& texel(raster::Texture& t, int x, int y) {
    return t.texels[static_cast<std::size_t>(y) * static_cast<std::size_t>(t.width) + static_cast<std::size_t>(x)];
}

}  // namespace

glm::vec3 normalized(glm::vec3 v) {
    const float length = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return {v.x / length, v.y / length, v.z / length};
}

morph::Frame demo_cube() {
    return unify({{{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}}},
                 {{{0, 0, 1}, {1, 0, 0}, {0, 0, -1}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}}});
}

morph::Frame demo_twisted() {
    return unify({{{-0.597672f, -1, 1.281713f},
                   {1.281713f, -1, 0.597672f},
                   {0.061628f, 1.25f, 0.704416f},
                   {-0.704416f, 1.25f, 0.061628f},
                   {-1.281713f, -1, -0.597672f},
                   {0.597672f, -1, -1.281713f},
                   {0.704416f, 1.25f, -0.061628f},
                   {-0.061628f, 1.25f, -0.704416f}}},
                 {{{0.015119f, 0.244339f, 0.969572f},
                   {0.969572f, 0.244339f, -0.015119f},
                   {-0.015119f, 0.244339f, -0.969572f},
                   {-0.969572f, 0.244339f, 0.015119f},
                   {0, 1, 0},
                   {0, -1, 0}}});
}

morph::Frame cube_sphere(int n) {
    // Each face: its outward normal and two axes u, v with u × v = normal, so the grid's CCW
    // cells are CCW from outside.
    struct Face {
        glm::vec3 normal, u, v;
    };
    constexpr std::array<Face, 6> k_faces = {{
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    }};
    morph::Frame frame;
    for (const Face& face : k_faces) {
        const auto base = static_cast<std::uint32_t>(frame.positions.size());
        for (int j = 0; j <= n; ++j) {
            for (int i = 0; i <= n; ++i) {
                const float s = 2.0f * ratio(i, n) - 1.0f, t = 2.0f * ratio(j, n) - 1.0f;
                const glm::vec3 on_cube{face.normal.x + s * face.u.x + t * face.v.x,
                                        face.normal.y + s * face.u.y + t * face.v.y,
                                        face.normal.z + s * face.u.z + t * face.v.z};
                const glm::vec3 p = normalized(on_cube);
                frame.positions.push_back(p);
                frame.normals.push_back(p);
                frame.texcoords.emplace_back(ratio(i, n), ratio(j, n));
            }
        }
        grid_indices(n, n, base, frame.indices);
    }
    return frame;
}

morph::Frame grid(int nu, int nv, glm::vec3 origin, glm::vec3 edge_u, glm::vec3 edge_v, glm::vec2 uv0, glm::vec2 uv1) {
    morph::Frame frame;
    const glm::vec3 normal = normalized({edge_u.y * edge_v.z - edge_u.z * edge_v.y, edge_u.z * edge_v.x - edge_u.x * edge_v.z,
                                         edge_u.x * edge_v.y - edge_u.y * edge_v.x});
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
            const float s = ratio(i, nu), t = ratio(j, nv);
            frame.positions.emplace_back(origin.x + s * edge_u.x + t * edge_v.x, origin.y + s * edge_u.y + t * edge_v.y,
                                         origin.z + s * edge_u.z + t * edge_v.z);
            frame.normals.push_back(normal);
            frame.texcoords.emplace_back(uv0.x + s * (uv1.x - uv0.x), uv0.y + t * (uv1.y - uv0.y));
        }
    }
    grid_indices(nu, nv, 0, frame.indices);
    return frame;
}

morph::Frame trough(int nu, int nv) {
    morph::Frame frame;
    for (int j = 0; j <= nv; ++j) {
        for (int i = 0; i <= nu; ++i) {
            const float x = 2.0f * ratio(i, nu) - 1.0f, y = 1.6f * ratio(j, nv) - 0.8f;
            frame.positions.emplace_back(x, y, x * x);
            frame.normals.push_back(normalized({-2.0f * x, 0.0f, 1.0f}));  // the gradient of z − x²
            frame.texcoords.emplace_back(ratio(i, nu), ratio(j, nv));
        }
    }
    grid_indices(nu, nv, 0, frame.indices);
    return frame;
}

morph::Frame transformed(const morph::Frame& frame, glm::vec3 scale, glm::vec3 offset) {
    morph::Frame out = frame;
    for (glm::vec3& p : out.positions) p = {p.x * scale.x + offset.x, p.y * scale.y + offset.y, p.z * scale.z + offset.z};
    for (glm::vec3& n : out.normals) n = normalized({n.x / scale.x, n.y / scale.y, n.z / scale.z});
    return out;
}

std::shared_ptr<const raster::Texture> checker(int size, int cells, glm::vec4 a, glm::vec4 b) {
    auto texture = blank(size, size);
    const int cell = size / cells;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) texel(*texture, x, y) = ((x / cell + y / cell) % 2 == 0) ? a : b;
    }
    return texture;
}

std::shared_ptr<const raster::Texture> gradient(int w, int h) {
    auto texture = blank(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            texel(*texture, x, y) = {ratio(x, w - 1), ratio(y, h - 1), ratio((3 * x + 2 * y) % 5, 4), 1.0f};
        }
    }
    return texture;
}

std::shared_ptr<const raster::Texture> fine_detail(int w, int h) {
    auto texture = blank(w, h);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            texel(*texture, x, y) = {ratio((x * x + y) % 17, 16), ratio((x + 3 * y) % 13, 12), ratio((x ^ y) & 3, 3), 1.0f};
        }
    }
    return texture;
}

}  // namespace mmm::selftest::detail
