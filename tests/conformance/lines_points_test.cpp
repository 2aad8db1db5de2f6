// Lines and points against Mesa (GL_LINES, GL_POINTS, width and size 1, no smoothing).
//
// GL 1.5 specifies which fragments a width-1 segment makes (§3.4.1, the diamond-exit rule) and
// which one a size-1 point makes (§3.3), so the coverage is compared on its own, pixel by pixel
// (which pixels are not the background), beside the usual colour comparison. The counts are
// printed for the README's table; tolerances.hpp says what is allowed and why.
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "agreement.hpp"
#include "osmesa_render.hpp"
#include "tolerances.hpp"

namespace mmm::conformance {
namespace {

struct LineCase {
    std::string name;
    raster::Scene scene;
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec4> colors;
    std::vector<std::uint32_t> indices, line_indices, point_indices;
    raster::DrawMesh mesh() const {
        raster::DrawMesh m;
        m.positions = positions;
        m.normals = normals;
        m.colors = colors;
        m.indices = indices;
        m.line_indices = line_indices;
        m.point_indices = point_indices;
        return m;
    }
};

raster::Scene unlit_scene() {
    raster::Scene scene;
    scene.width = 256;
    scene.height = 256;
    scene.lighting = false;
    scene.background = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    scene.camera.eye = glm::vec3(0.2f, 0.3f, 3.0f);
    return scene;
}

// Segments of every slope and length at random depths, with random colours (never black), and
// a triangle they cross.
LineCase random_segments() {
    LineCase c{"random_segments", unlit_scene(), {}, {}, {}, {}, {}, {}};
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coordinate(-1.3f, 1.3f), channel(0.2f, 1.0f);
    for (int i = 0; i < 600; ++i) {
        c.positions.emplace_back(coordinate(rng), coordinate(rng), 0.5f * coordinate(rng));
        c.colors.emplace_back(channel(rng), channel(rng), channel(rng), 1.0f);
    }
    for (std::uint32_t i = 0; i + 1 < 600; i += 2) c.line_indices.insert(c.line_indices.end(), {i, i + 1});
    const auto base = static_cast<std::uint32_t>(c.positions.size());
    c.positions.insert(c.positions.end(), {{-0.8f, -0.7f, -0.1f}, {0.9f, -0.5f, 0.0f}, {0.1f, 0.8f, 0.1f}});
    c.colors.insert(c.colors.end(), 3, glm::vec4(0.3f, 0.3f, 0.35f, 1.0f));
    c.indices = {base, base + 1, base + 2};
    return c;
}

// A lit wire sphere: every latitude and longitude segment of a UV sphere, with its normals,
// lit by GL_LIGHT0's defaults (diffuse and ambient, front material).
LineCase lit_wire_sphere() {
    LineCase c{"lit_wire_sphere", unlit_scene(), {}, {}, {}, {}, {}, {}};
    c.scene.lighting = true;
    c.scene.lights = {raster::Light{}};
    const int stacks = 12, slices = 24;
    for (int i = 0; i <= stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            const float theta = 3.14159265f * static_cast<float>(i) / stacks;
            const float phi = 6.2831853f * static_cast<float>(j) / slices;
            const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            c.positions.push_back(1.1f * p);
            c.normals.push_back(p);
        }
    }
    const auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * slices + (j % slices)); };
    for (int i = 0; i <= stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            if (i > 0 && i < stacks) c.line_indices.insert(c.line_indices.end(), {at(i, j), at(i, j + 1)});
            if (i < stacks) c.line_indices.insert(c.line_indices.end(), {at(i, j), at(i + 1, j)});
        }
    }
    return c;
}

// Points at random positions, some exactly on pixel corners' neighbourhood, random colours.
LineCase random_points() {
    LineCase c{"random_points", unlit_scene(), {}, {}, {}, {}, {}, {}};
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> coordinate(-1.4f, 1.4f), channel(0.2f, 1.0f);
    for (std::uint32_t i = 0; i < 2000; ++i) {
        c.positions.emplace_back(coordinate(rng), coordinate(rng), 0.5f * coordinate(rng));
        c.colors.emplace_back(channel(rng), channel(rng), channel(rng), 1.0f);
        c.point_indices.push_back(i);
    }
    return c;
}

// Pixels covered (not the background) in one image and not in the other.
std::size_t coverage_mismatch(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    std::size_t n = 0;
    for (std::size_t p = 0; p + 3 < a.size(); p += 4) {
        const bool covered_a = a[p] != 0 || a[p + 1] != 0 || a[p + 2] != 0;
        const bool covered_b = b[p] != 0 || b[p + 1] != 0 || b[p + 2] != 0;
        n += covered_a != covered_b ? 1 : 0;
    }
    return n;
}

class LinesAndPoints : public ::testing::TestWithParam<int> {};

TEST_P(LinesAndPoints, CoverageAndColoursAgreeWithSoftpipeAndLlvmpipe) {
    if (!osmesa_available()) GTEST_SKIP() << "OSMesa not found when CMake configured (install libosmesa6-dev)";
    const LineCase c = GetParam() == 0 ? random_segments() : GetParam() == 1 ? lit_wire_sphere() : random_points();
    const ThreeWay three = render_three_ways(c.mesh(), c.scene);
    if (!three.skip_reason.empty()) GTEST_SKIP() << three.skip_reason;
    ASSERT_TRUE(three.error.empty()) << three.error;
    print_agreement_row(c.name, three);
    dump_images_if_asked(c.name, three, c.scene.width, c.scene.height);
    std::size_t covered = 0;
    for (std::size_t p = 0; p + 3 < three.mmm.size(); p += 4)
        covered += (three.mmm[p] | three.mmm[p + 1] | three.mmm[p + 2]) != 0 ? 1 : 0;
    const std::size_t vs_softpipe = coverage_mismatch(three.mmm, three.softpipe);
    const std::size_t vs_llvmpipe = coverage_mismatch(three.mmm, three.llvmpipe);
    const std::size_t mesa = coverage_mismatch(three.softpipe, three.llvmpipe);
    std::printf("| %s coverage | %zu pixels covered | %zu vs softpipe | %zu vs llvmpipe | %zu softpipe vs llvmpipe |\n",
                c.name.c_str(), covered, vs_softpipe, vs_llvmpipe, mesa);
    const LineTolerance tolerance = line_tolerance_for(c.name);
    EXPECT_GT(covered, 500u);  // the scene drew something
    EXPECT_LE(vs_softpipe, tolerance.softpipe_coverage_pixels) << c.name << ": " << tolerance.reason;
    EXPECT_LE(vs_llvmpipe, tolerance.llvmpipe_coverage_pixels) << c.name << ": " << tolerance.reason;
    EXPECT_LE(three.mmm_vs_softpipe.over_fail_percent(), tolerance.softpipe_fail_percent) << c.name << ": " << tolerance.reason;
    EXPECT_LE(three.mmm_vs_llvmpipe.over_fail_percent(), tolerance.llvmpipe_fail_percent) << c.name << ": " << tolerance.reason;
}

INSTANTIATE_TEST_SUITE_P(Mesa, LinesAndPoints, ::testing::Values(0, 1, 2),
                         [](const ::testing::TestParamInfo<int>& p) {
                             return std::string(p.param == 0 ? "random_segments" : p.param == 1 ? "lit_wire_sphere" : "random_points");
                         });

}  // namespace
}  // namespace mmm::conformance
