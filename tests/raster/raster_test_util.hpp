#pragma once
// Shared helpers of the pipeline tests: meshes, the exact coverage reference, image dumps.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mmm/raster/raster.hpp"

namespace mmm::raster::test {

/// A mesh owned by the test, viewable as a DrawMesh.
struct OwnedMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texcoords;
    std::vector<glm::vec4> colors;
    std::vector<std::uint32_t> indices;
    std::vector<std::int32_t> materials;
    DrawMesh view() const
    {
        DrawMesh m;
        m.positions = positions;
        m.normals = normals;
        m.texcoords = texcoords;
        m.colors = colors;
        m.indices = indices;
        m.triangle_material = materials;
        return m;
    }
};

/// Unit sphere from stacks × slices quads (poles give zero-area triangles, on purpose).
inline OwnedMesh uv_sphere(int stacks, int slices)
{
    OwnedMesh mesh;
    constexpr float k_pi = 3.14159265358979f;
    for (int i = 0; i <= stacks; ++i) {
        for (int j = 0; j <= slices; ++j) {
            const float theta = k_pi * static_cast<float>(i) / static_cast<float>(stacks);
            const float phi = 2.0f * k_pi * static_cast<float>(j) / static_cast<float>(slices);
            // The test's own sin/cos are fine: the inputs only have to be the same within a run.
            const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            mesh.positions.push_back(p);
            mesh.normals.push_back(p);
            mesh.texcoords.emplace_back(static_cast<float>(j) / static_cast<float>(slices),
                                        1.0f - static_cast<float>(i) / static_cast<float>(stacks));
        }
    }
    const auto row = static_cast<std::uint32_t>(slices + 1);
    for (int i = 0; i < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            const std::uint32_t a = static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(j);
            const std::uint32_t b = a + row;
            // Counter-clockwise seen from outside.
            mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    return mesh;
}

/// A grid of (nx+1) × (ny+1) shared vertices on the plane z = `z` spanning [x0, x1] × [y0, y1],
/// CCW seen from +z, each cell split along a random diagonal; interior vertices jittered by up
/// to `jitter` of a cell. Texcoords run 0..1 over the grid.
inline OwnedMesh jittered_grid(int nx, int ny, float x0, float x1, float y0, float y1, float z, float jitter,
                               std::uint32_t seed)
{
    OwnedMesh mesh;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> offset(-jitter, jitter);
    const float cell_x = (x1 - x0) / static_cast<float>(nx);
    const float cell_y = (y1 - y0) / static_cast<float>(ny);
    for (int j = 0; j <= ny; ++j) {
        for (int i = 0; i <= nx; ++i) {
            float x = x0 + cell_x * static_cast<float>(i);
            float y = y0 + cell_y * static_cast<float>(j);
            if (i > 0 && i < nx && j > 0 && j < ny) {
                x += offset(rng) * cell_x;
                y += offset(rng) * cell_y;
            }
            mesh.positions.emplace_back(x, y, z);
            mesh.normals.emplace_back(0.0f, 0.0f, 1.0f);
            mesh.texcoords.emplace_back(static_cast<float>(i) / static_cast<float>(nx),
                                        static_cast<float>(j) / static_cast<float>(ny));
        }
    }
    const auto row = static_cast<std::uint32_t>(nx + 1);
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const std::uint32_t a = static_cast<std::uint32_t>(j) * row + static_cast<std::uint32_t>(i);
            const std::uint32_t b = a + 1, c = a + row, d = a + row + 1;
            if (rng() & 1u) {
                mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
            } else {
                mesh.indices.insert(mesh.indices.end(), {a, b, c, b, d, c});
            }
        }
    }
    return mesh;
}

/// The exact coverage reference, written independently of rasterize.cpp: the fill rule as a
/// symbolic perturbation. A pixel centre p on an edge is decided by moving it to
/// p + (ε, ε²) for an infinitesimal ε > 0 (right, and much less down, in image space) and asking
/// whether that point is strictly inside: sign E(p + (ε, ε²)) = sign of the first non-zero of
/// E(p), ∂E/∂x, ∂E/∂y. Everything is scaled by 512 so vertices (1/256 px) and centres
/// (half pixels) are integers: exact rational arithmetic in int64.
inline bool reference_covers(const std::int64_t (&x)[3], const std::int64_t (&y)[3], int px, int py)
{
    const std::int64_t cx = 512 * std::int64_t{px} + 256;
    const std::int64_t cy = 512 * std::int64_t{py} + 256;
    const std::int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    if (area == 0) return false;
    const int order[3] = {0, area > 0 ? 1 : 2, area > 0 ? 2 : 1};  // interior on the positive side
    for (int k = 0; k < 3; ++k) {
        const int a = order[k], b = order[(k + 1) % 3];
        const std::int64_t ax = 2 * x[a], ay = 2 * y[a], bx = 2 * x[b], by = 2 * y[b];
        const std::int64_t e = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
        const std::int64_t de_dx = -(by - ay);
        const std::int64_t de_dy = bx - ax;
        const std::int64_t sign = e != 0 ? e : (de_dx != 0 ? de_dx : de_dy);
        if (sign <= 0) return false;
    }
    return true;
}

/// How many triangles covered each pixel, read from the overdraw debug view (exact; the
/// background must be black).
inline std::vector<int> overdraw_counts(const Framebuffer& fb)
{
    std::vector<int> counts(fb.color.size());
    for (std::size_t p = 0; p < fb.color.size(); ++p) {
        counts[p] = static_cast<int>(fb.color[p].r * static_cast<float>(k_overdraw_per_unit));
    }
    return counts;
}

/// Writes the framebuffer as a binary PPM into $MMM_TEST_PICTURES (when set), for looking at.
inline void dump_picture(const Framebuffer& fb, const std::string& name)
{
    const char* dir = std::getenv("MMM_TEST_PICTURES");
    if (dir == nullptr) return;
    const std::string path = std::string(dir) + "/" + name + ".ppm";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return;
    const std::vector<std::uint8_t> rgba = fb.to_rgba8();
    std::fprintf(f, "P6 %d %d 255\n", fb.width, fb.height);
    for (std::size_t p = 0; p < rgba.size() / 4; ++p) std::fwrite(&rgba[4 * p], 1, 3, f);
    std::fclose(f);
}

}  // namespace mmm::raster::test
