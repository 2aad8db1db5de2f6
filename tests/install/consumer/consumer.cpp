// A program outside the mmm tree that uses all four installed libraries.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include <mmm/imagediff/imagediff.hpp>
#include <mmm/loaders/image.hpp>
#include <mmm/loaders/obj.hpp>
#include <mmm/morph/morph.hpp>
#include <mmm/raster/raster.hpp>

namespace {

// The example of README.md ("Using mmm's images as goldens in your own CI"), word for word.
// `ours` is your engine's framebuffer as RGBA floats, top row first (8-bit values as v / 255).
bool matches_golden(const std::filesystem::path& expected_png, const mmm::loaders::Image& ours) {
    const mmm::loaders::ImageResult expected = mmm::loaders::read_image(expected_png);
    if (!expected.ok() || !mmm::imagediff::size_mismatch(expected.image, "", ours, "").empty()) return false;
    mmm::imagediff::DiffOptions tolerance;
    tolerance.fail = 0.004;        // a value may be off by 1/255 ...
    tolerance.fail_percent = 2.0;  // ... in 2 % of the pixels ...
    tolerance.hard_fail = 0.25;    // ... and no value by more than a quarter
    const mmm::imagediff::DiffStats stats = mmm::imagediff::compare_images(expected.image, ours, tolerance);
    return stats.verdict != mmm::imagediff::DiffVerdict::fail;
}

/// Writes a 4x4 PNG, compares it with the same pixels (must match) and with one green value
/// raised by 10/255 at (2, 1) (must fail: 1 of 16 pixels is 6.25 %), and prints what it found.
bool imagediff_round_trip(const std::filesystem::path& png) {
    mmm::loaders::Image image{4, 4, {}};
    for (int i = 0; i < 16 * 4; ++i) image.rgba.push_back(static_cast<float>(i * 4 % 256) / 255.0f);
    for (int i = 3; i < 16 * 4; i += 4) image.rgba[static_cast<std::size_t>(i)] = 1.0f;
    if (!mmm::loaders::write_image(png, image).empty()) return false;
    const bool same_matches = matches_golden(png, image);
    mmm::loaders::Image changed = image;
    changed.rgba[(1 * 4 + 2) * 4 + 1] += 10.0f / 255.0f;
    const bool changed_matches = matches_golden(png, changed);
    const mmm::imagediff::DiffStats stats = mmm::imagediff::compare_images(image, changed);
    std::printf("consumer: imagediff same %s, one pixel changed %s: %llu of %llu pixels over, max at (%d, %d, %d)\n",
                same_matches ? "matches" : "differs", changed_matches ? "matches" : "differs",
                static_cast<unsigned long long>(stats.over_fail), static_cast<unsigned long long>(stats.pixels),
                stats.max_x, stats.max_y, stats.max_channel);
    return same_matches && !changed_matches && stats.over_fail == 1 && stats.max_x == 2 && stats.max_y == 1 &&
           stats.max_channel == 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return 2;
    if (!imagediff_round_trip(std::filesystem::path(argv[1]).replace_filename("expected.png"))) return 1;
    std::ofstream(argv[1]) << "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n";
    const mmm::loaders::ObjResult obj = mmm::loaders::read_obj(argv[1]);
    if (!obj.ok()) return 1;
    mmm::morph::Frame a;
    a.positions = obj.mesh.positions;
    a.normals = obj.mesh.normals;
    a.indices = obj.mesh.indices;
    mmm::morph::Frame b = a;
    for (auto& p : b.positions) p *= 0.5f;
    const mmm::morph::Frame m = mmm::morph::morph(a, b, 0.5f);
    mmm::raster::Scene scene;
    scene.width = scene.height = 32;
    mmm::raster::Light light;
    light.eye_space = true;
    scene.lights.push_back(light);
    mmm::raster::DrawMesh mesh;
    mesh.positions = m.positions;
    mesh.normals = m.normals;
    mesh.indices = m.indices;
    mmm::raster::Framebuffer fb;
    const mmm::raster::DrawStats stats = mmm::raster::render(mesh, scene, {}, fb);
    std::printf("consumer: loaded %zu triangle, morphed, drew %llu fragments\n", obj.mesh.triangle_count(),
                static_cast<unsigned long long>(stats.fragments));
    return stats.fragments > 0 ? 0 : 1;
}
