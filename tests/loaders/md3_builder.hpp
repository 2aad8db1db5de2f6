#pragma once
// Builds Quake III MD3 files byte by byte for the tests (the MD3 reader's and the CLI's): frames,
// surfaces with one shader each (or none), triangles, texture coordinates and per-frame vertices,
// laid out as md3_reader.cpp describes. Byte offsets of the fields are returned so a test can
// break one and expect its message.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model_bytes.hpp"

namespace mmm::test {

struct Md3Vertex {
    std::int16_t x = 0, y = 0, z = 0;  ///< 1/64 units, MD3's Z-up axes
    std::uint16_t normal = 0;          ///< latitude << 8 | longitude
};

struct Md3Surface {
    std::string name = "body";
    std::string shader;  ///< "" = no shader
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::array<float, 2>> st;       ///< one per vertex
    std::vector<std::vector<Md3Vertex>> frames;  ///< frames[f][v]
};

struct Md3File {
    std::string bytes;
    std::vector<std::size_t> surface_starts;  ///< where each surface header begins
};

/// The file: header, frames (bounds zero, names given), no tags, the surfaces.
inline Md3File build_md3(const std::vector<std::string>& frame_names, const std::vector<Md3Surface>& surfaces) {
    Md3File out;
    std::string& b = out.bytes;
    const std::size_t frames = frame_names.size();
    const std::size_t ofs_frames = 108, ofs_surfaces = ofs_frames + 56 * frames;
    std::string body;
    for (const Md3Surface& s : surfaces) {
        out.surface_starts.push_back(ofs_surfaces + body.size());
        const std::size_t shaders = s.shader.empty() ? 0 : 1, verts = s.st.size();
        const std::size_t ofs_shaders = 108, ofs_triangles = ofs_shaders + 68 * shaders;
        const std::size_t ofs_st = ofs_triangles + 12 * s.triangles.size(), ofs_xyz = ofs_st + 8 * verts;
        const std::size_t ofs_end = ofs_xyz + 8 * verts * s.frames.size();
        std::string h = "IDP3";
        append_name(h, s.name, 64);
        for (const std::size_t v : {std::size_t{0}, s.frames.size(), shaders, verts, s.triangles.size(), ofs_triangles,
                                    ofs_shaders, ofs_st, ofs_xyz, ofs_end})
            append_i32(h, static_cast<std::int64_t>(v));
        if (shaders) {
            append_name(h, s.shader, 64);
            append_i32(h, 0);
        }
        for (const auto& t : s.triangles)
            for (const std::uint32_t i : t) append_i32(h, i);
        for (const auto& st : s.st) {
            append_f32(h, st[0]);
            append_f32(h, st[1]);
        }
        for (const auto& frame : s.frames)
            for (const Md3Vertex& v : frame) {
                append_u16(h, static_cast<std::uint16_t>(v.x));
                append_u16(h, static_cast<std::uint16_t>(v.y));
                append_u16(h, static_cast<std::uint16_t>(v.z));
                append_u16(h, v.normal);
            }
        body += h;
    }
    b = "IDP3";
    append_i32(b, 15);
    append_name(b, "test", 64);
    const std::size_t eof = ofs_surfaces + body.size();
    for (const std::size_t v : {std::size_t{0}, frames, std::size_t{0}, surfaces.size(), std::size_t{0}, ofs_frames,
                                ofs_surfaces, ofs_surfaces, eof})
        append_i32(b, static_cast<std::int64_t>(v));
    for (const std::string& name : frame_names) {
        b += std::string(40, '\0');  // bounds, origin, radius
        append_name(b, name, 16);
    }
    b += body;
    return out;
}

/// A box 2 wide (±1, in 1/64 units ±64) of 8 vertices and 12 triangles, clockwise seen from
/// outside in MD3's Z-up axes, whose top rises by `rise[f]` units in frame f; normals all
/// stored as 0 (straight up in MD3's axes).
inline Md3Surface rising_box(const std::vector<std::int16_t>& rise, const std::string& shader = {}) {
    Md3Surface s;
    s.shader = shader;
    // Corners: bit 0 = +x, bit 1 = +y, bit 2 = +z (the top).
    s.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 7, 5}, {4, 6, 7}, {0, 4, 5}, {0, 5, 1},
                   {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
    for (int c = 0; c < 8; ++c) s.st.push_back({(c & 1) ? 1.0f : 0.0f, (c & 2) ? 0.25f : 0.75f});
    for (const std::int16_t r : rise) {
        std::vector<Md3Vertex> frame;
        for (int c = 0; c < 8; ++c) {
            const auto side = [&](int bit) { return static_cast<std::int16_t>((c & bit) ? 64 : -64); };
            frame.push_back(Md3Vertex{side(1), side(2), static_cast<std::int16_t>((c & 4) ? 64 + r : -64), 0});
        }
        s.frames.push_back(frame);
    }
    return s;
}

}  // namespace mmm::test
