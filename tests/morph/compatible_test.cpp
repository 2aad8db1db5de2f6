// check_compatible names the first difference, with the file names the caller passes.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mmm::morph {
namespace {

Frame quad() {
    Frame f;
    f.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    f.normals.assign(4, glm::vec3(0, 0, 1));
    f.indices = {0, 1, 2, 0, 2, 3};
    return f;
}

std::string check(const Frame& a, const Frame& b) {
    return check_compatible(a, b, "a.obj", "b.obj");
}

TEST(CheckCompatible, IdenticalLayoutIsCompatible) {
    EXPECT_EQ(check(quad(), quad()), "");
}

TEST(CheckCompatible, VertexCountMismatchNamesBothCounts) {
    Frame b = quad();
    b.positions.pop_back();
    b.normals.pop_back();
    b.indices = {0, 1, 2, 0, 2, 1};
    EXPECT_EQ(check(quad(), b), "a.obj has 4 vertices, b.obj has 3");
}

TEST(CheckCompatible, FirstDifferentTriangleIsNamedWithBothIndexTriples) {
    Frame b = quad();
    b.indices = {0, 1, 2, 0, 3, 2};
    EXPECT_EQ(check(quad(), b), "triangle 1: (0, 2, 3) in a.obj, (0, 3, 2) in b.obj");
}

TEST(CheckCompatible, TriangleCountMismatch) {
    Frame b = quad();
    b.indices.resize(3);
    EXPECT_EQ(check(quad(), b), "a.obj has 2 triangles, b.obj has 1");
}

TEST(CheckCompatible, MissingAttributeNamesWhoHasIt) {
    Frame b = quad();
    b.normals.clear();
    EXPECT_EQ(check(quad(), b), "a.obj has normals, b.obj has none");
    Frame a = quad();
    a.colors.assign(4, glm::vec4(1));
    EXPECT_EQ(check(quad(), a), "b.obj has colors, a.obj has none");
}

TEST(CheckCompatible, MalformedFrameIsReportedBeforeComparing) {
    Frame b = quad();
    b.texcoords.assign(3, glm::vec2(0));
    EXPECT_EQ(check(quad(), b), "b.obj has 4 vertices but 3 texcoords");
    Frame c = quad();
    c.indices[4] = 7;
    EXPECT_EQ(check(c, quad()), "triangle 1: (0, 7, 3) in a.obj refers to vertex 7 of 4");
    Frame d = quad();
    d.indices.push_back(0);
    EXPECT_EQ(check(quad(), d), "b.obj has 7 indices, not a multiple of 3");
}

}  // namespace
}  // namespace mmm::morph
