#pragma once
// Builds Quake I MDL files byte by byte for the tests (the MDL reader's, the CLI's and the fuzz
// seeds'): skins (single or grouped), texture coordinates with their seam flags, triangles with
// facesfront, and frames (single or grouped, with intervals), laid out as mdl_reader.cpp
// describes. Where each section starts is returned so a test can break a field and expect its
// message.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model_bytes.hpp"

namespace mmm::test {

struct MdlVertex {
    std::uint8_t x = 0, y = 0, z = 0, normal = 0;  ///< bytes in MDL's Z-up axes; normal: table index
};

struct MdlPose {
    std::string name;
    std::vector<MdlVertex> vertices;
};

struct MdlFrame {
    bool group = false;
    std::vector<float> intervals;  ///< a group's
    std::vector<MdlPose> poses;    ///< one for a single frame
};

struct MdlSkinSpec {
    bool group = false;
    std::vector<float> intervals;
    std::vector<std::vector<std::uint8_t>> pictures;  ///< skin_width x skin_height each
};

struct MdlTexcoord {
    std::int32_t onseam = 0, s = 0, t = 0;
};

struct MdlTriangle {
    std::int32_t faces_front = 1;
    std::array<std::int32_t, 3> vertex{};
};

struct MdlSpec {
    std::array<float, 3> scale{1.0f, 1.0f, 1.0f}, translate{0.0f, 0.0f, 0.0f};
    std::int32_t skin_width = 8, skin_height = 4;
    std::vector<MdlSkinSpec> skins;
    std::vector<MdlTexcoord> texcoords;  ///< one per vertex
    std::vector<MdlTriangle> triangles;
    std::vector<MdlFrame> frames;
};

struct MdlFile {
    std::string bytes;
    std::size_t ofs_st = 0, ofs_tris = 0, ofs_frames = 0;
};

namespace mdl_detail {
/// The pose's bounding box bytes (min and max of each axis, normal byte 0) then name and vertices.
inline void put_pose(std::string& b, const MdlPose& pose) {
    std::array<std::uint8_t, 3> lo{255, 255, 255}, hi{0, 0, 0};
    for (const MdlVertex& v : pose.vertices)
        for (int k = 0; k < 3; ++k) {
            const std::uint8_t c = k == 0 ? v.x : k == 1 ? v.y : v.z;
            lo[k] = std::min(lo[k], c);
            hi[k] = std::max(hi[k], c);
        }
    for (const auto& box : {lo, hi}) {
        for (const std::uint8_t c : box) b.push_back(static_cast<char>(c));
        b.push_back('\0');
    }
    append_name(b, pose.name, 16);
    for (const MdlVertex& v : pose.vertices)
        for (const std::uint8_t c : {v.x, v.y, v.z, v.normal}) b.push_back(static_cast<char>(c));
}
}  // namespace mdl_detail

inline MdlFile build_mdl(const MdlSpec& spec) {
    using namespace mdl_detail;
    MdlFile out;
    std::string& b = out.bytes;
    b = "IDPO";
    append_i32(b, 6);
    for (const float f : spec.scale) append_f32(b, f);
    for (const float f : spec.translate) append_f32(b, f);
    append_f32(b, 2.5f);  // boundingradius
    for (const float f : {0.0f, 0.0f, 0.75f}) append_f32(b, f);  // eyeposition
    for (const std::size_t v : {spec.skins.size(), std::size_t(spec.skin_width), std::size_t(spec.skin_height),
                                spec.texcoords.size(), spec.triangles.size(), spec.frames.size()})
        append_i32(b, static_cast<std::int64_t>(v));
    append_i32(b, 0);     // synctype
    append_i32(b, 8);     // flags
    append_f32(b, 1.5f);  // size
    for (const MdlSkinSpec& skin : spec.skins) {
        append_i32(b, skin.group ? 1 : 0);
        if (skin.group) {
            append_i32(b, static_cast<std::int64_t>(skin.pictures.size()));
            for (const float f : skin.intervals) append_f32(b, f);
        }
        for (const auto& picture : skin.pictures) b.append(picture.begin(), picture.end());
    }
    out.ofs_st = b.size();
    for (const MdlTexcoord& st : spec.texcoords)
        for (const std::int32_t v : {st.onseam, st.s, st.t}) append_i32(b, v);
    out.ofs_tris = b.size();
    for (const MdlTriangle& t : spec.triangles) {
        append_i32(b, t.faces_front);
        for (const std::int32_t v : t.vertex) append_i32(b, v);
    }
    out.ofs_frames = b.size();
    for (const MdlFrame& frame : spec.frames) {
        append_i32(b, frame.group ? 1 : 0);
        if (frame.group) {
            append_i32(b, static_cast<std::int64_t>(frame.poses.size()));
            b += std::string("\0\0\0\0\xff\xff\xff\0", 8);  // the group's box: 0..255
            for (const float f : frame.intervals) append_f32(b, f);
        }
        for (const MdlPose& pose : frame.poses) put_pose(b, pose);
    }
    return out;
}

/// A flag: a quad of 4 vertices in MDL's x-z plane (y = 0), facing -y (mmm's +z, towards a
/// default camera), its 2 triangles clockwise seen from the front. Corners 0 (0,0,0), 1 (2,0,0),
/// 2 (2,0,2), 3 (0,0,2) in bytes; each pose's top edge (corners 2 and 3) rises by rise[f] bytes.
/// Corner 2 is on the seam and triangle 1 (0, 2, 1) faces back, so corner 2 splits in two.
/// Normals: table index 104, (0, -1, 0). Skin 8 x 4, one picture of indices 0..31.
inline MdlSpec flag_spec(const std::vector<std::uint8_t>& rise) {
    MdlSpec spec;
    MdlSkinSpec skin;
    skin.pictures.emplace_back();
    for (int i = 0; i < 32; ++i) skin.pictures.back().push_back(static_cast<std::uint8_t>(i));
    spec.skins.push_back(skin);
    spec.texcoords = {{0, 0, 3}, {0, 3, 3}, {32, 3, 0}, {0, 0, 0}};
    spec.triangles = {{1, {0, 3, 2}}, {0, {0, 2, 1}}};
    const std::array<std::array<std::uint8_t, 3>, 4> corners = {{{0, 0, 0}, {2, 0, 0}, {2, 0, 2}, {0, 0, 2}}};
    for (std::size_t f = 0; f < rise.size(); ++f) {
        MdlPose pose{"wave" + std::to_string(f + 1), {}};
        for (std::size_t c = 0; c < 4; ++c) {
            const std::uint8_t z = static_cast<std::uint8_t>(corners[c][2] + (c >= 2 ? rise[f] : 0));
            pose.vertices.push_back(MdlVertex{corners[c][0], corners[c][1], z, 104});
        }
        spec.frames.push_back(MdlFrame{false, {}, {pose}});
    }
    return spec;
}

/// Turns the last `names.size()` single frames of `spec` into one frame group with `intervals`,
/// its poses renamed `names` (their vertices kept).
inline void group_last_frames(MdlSpec& spec, const std::vector<float>& intervals, const std::vector<std::string>& names) {
    MdlFrame group{true, intervals, {}};
    const std::size_t first = spec.frames.size() - names.size();
    for (std::size_t i = 0; i < names.size(); ++i) {
        group.poses.push_back(spec.frames[first + i].poses[0]);
        group.poses.back().name = names[i];
    }
    spec.frames.resize(first);
    spec.frames.push_back(group);
}

}  // namespace mmm::test
