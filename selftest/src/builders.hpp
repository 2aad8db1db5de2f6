#pragma once
// The self-test's meshes and textures, made with + − × ÷ √ only (correctly rounded IEEE
// operations), so every build and CPU starts from the same input bits: no sin, cos or pow here.
#include <cstdint>
#include <memory>

#include "mmm/morph/morph.hpp"
#include "mmm/raster/raster.hpp"

namespace mmm::selftest::detail {

/// The demo's classic cube (tools/mmm/demo_assets.cpp, cube.obj) as the OBJ reader unifies it:
/// one vertex per distinct v/vt/vn triple in order of first appearance, 24 in all, 12 CCW
/// triangles.
[[nodiscard]] morph::Frame demo_cube();
/// The demo's twisted, tapered cube (twisted.obj): the same face lines, so it morphs with demo_cube.
[[nodiscard]] morph::Frame demo_twisted();

/// A sphere of radius 1 from a cube whose faces are n × n grids, each point pushed out to the
/// sphere (p / √(p·p)); normals are the positions, texcoords run 0..1 over each face. CCW seen
/// from outside.
[[nodiscard]] morph::Frame cube_sphere(int n);

/// A parallelogram origin + s·edge_u + t·edge_v (s, t in 0..1) as an nu × nv grid of shared
/// vertices, CCW seen from the side edge_u × edge_v points to, with that normal (normalised) and
/// texcoords uv0 + (s, t)·(uv1 − uv0).
[[nodiscard]] morph::Frame grid(int nu, int nv, glm::vec3 origin, glm::vec3 edge_u, glm::vec3 edge_v, glm::vec2 uv0,
                                glm::vec2 uv1);

/// An open, curved sheet z = x² over x in −1..1, y in −0.8..0.8 (a trough opening towards +z),
/// front faces on its inner side: seen from beside it both sides show.
[[nodiscard]] morph::Frame trough(int nu, int nv);

/// `frame` with every position scaled by `scale` and moved by `offset`; normals transformed by
/// the inverse scale and renormalised.
[[nodiscard]] morph::Frame transformed(const morph::Frame& frame, glm::vec3 scale, glm::vec3 offset);

/// v / √(v·v), each step in float.
[[nodiscard]] glm::vec3 normalized(glm::vec3 v);

/// Two colours in `cells` × `cells` squares of a `size`² texture.
[[nodiscard]] std::shared_ptr<const raster::Texture> checker(int size, int cells, glm::vec4 a, glm::vec4 b);
/// A w × h texture whose every texel differs (red across, green down, blue a pattern), for the
/// wrap modes and the filters at the edges.
[[nodiscard]] std::shared_ptr<const raster::Texture> gradient(int w, int h);
/// A w × h texture of one-texel detail (w, h need not be powers of two), so that every mip level
/// (GL's floor-halving sizes) averages different values.
[[nodiscard]] std::shared_ptr<const raster::Texture> fine_detail(int w, int h);

}  // namespace mmm::selftest::detail
