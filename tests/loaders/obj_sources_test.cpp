// ObjOptions::record_sources: the line of every statement and the statements of every vertex,
// on both of the reader's paths (plain lines read in place, and the general path that handles
// continuations, colours and errors), for triangles and triangulated polygons.
#include <gtest/gtest.h>

#include "mmm/loaders/obj.hpp"

namespace {

using mmm::loaders::ObjOptions;
using mmm::loaders::ObjSources;
using mmm::loaders::parse_obj;

ObjOptions recording() {
    ObjOptions options;
    options.record_sources = true;
    return options;
}

bool operator==(const ObjSources::Corner& a, const ObjSources::Corner& b) {
    return a.v == b.v && a.vt == b.vt && a.vn == b.vn;
}

TEST(ObjSources, LinesOfStatementsOnBothPaths) {
    const std::string text =
        "# a comment\n"             // 1
        "v 0 0 0\n"                 // 2 plain
        "v 1 0 0 0.5 0.5 0.5\n"     // 3 general (colour)
        "\n"                        // 4
        "v 1 \\\n1 0\n"             // 5-6 general (continued)
        "v 0 1 0\n"                 // 7
        "vt 0 0\n"                  // 8 plain
        "vt 1 0 # a note\n"         // 9 general (comment)
        "vt 1 1\n"                  // 10
        "vn 0 0 1\n"                // 11
        "f 1/1/1 2/2/1 3/3/1\n"     // 12 plain
        "f 1/1/1 3/3/1 \\\n 4/1/1\n"  // 13-14 general (continued)
        "f 1/1/1 2/2/1 3/3/1 4/1/1\n";  // 15 a quad: two triangles, one f
    const mmm::loaders::ObjResult r = parse_obj(text, "t.obj", {}, recording());
    ASSERT_TRUE(r.ok());
    const ObjSources& s = r.sources;
    EXPECT_EQ(s.position_lines, (std::vector<std::uint32_t>{2, 3, 5, 7}));
    EXPECT_EQ(s.texcoord_lines, (std::vector<std::uint32_t>{8, 9, 10}));
    EXPECT_EQ(s.normal_lines, (std::vector<std::uint32_t>{11}));
    EXPECT_EQ(s.face_lines, (std::vector<std::uint32_t>{12, 13, 15, 15}));
    ASSERT_EQ(s.vertices.size(), r.mesh.vertex_count());
    // Unified vertices in order of first appearance: (1/1/1), (2/2/1), (3/3/1), (4/1/1).
    const std::vector<ObjSources::Corner> expected{{0, 0, 0}, {1, 1, 0}, {2, 2, 0}, {3, 0, 0}};
    ASSERT_EQ(s.vertices.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_TRUE(s.vertices[i] == expected[i]) << "vertex " << i;
}

TEST(ObjSources, AbsentAttributesAreMinusOne) {
    const mmm::loaders::ObjResult r = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "t.obj", {}, recording());
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.sources.vertices.size(), 3u);
    EXPECT_TRUE(r.sources.vertices[2] == (ObjSources::Corner{2, -1, -1}));
    EXPECT_EQ(r.sources.face_lines, (std::vector<std::uint32_t>{4}));
}

TEST(ObjSources, NotKeptUnlessAskedOrWhenTheParseFails) {
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    EXPECT_TRUE(parse_obj(text, "t.obj", {}).sources.empty());
    const mmm::loaders::ObjResult bad = parse_obj(text + "f 1 2 9\n", "t.obj", {}, recording());
    ASSERT_FALSE(bad.ok());
    EXPECT_TRUE(bad.sources.empty());
    EXPECT_TRUE(bad.sources.position_lines.empty());
}

}  // namespace
