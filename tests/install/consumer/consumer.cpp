// A program outside the mmm tree that uses all five installed libraries.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <mmm/imagediff/imagediff.hpp>
#include <mmm/imageio/imageio.hpp>
#include <mmm/loaders/obj.hpp>
#include <mmm/morph/morph.hpp>
#include <mmm/raster/raster.hpp>
#include <mmm/scene/scene.hpp>

namespace {

// The example of docs/goldens.md ("Using mmm's images as goldens in your own CI"), word for word.
// `ours` is your engine's framebuffer as RGBA floats, top row first (8-bit values as v / 255).
bool matches_golden(const std::filesystem::path& expected_png, const mmm::core::Image& ours) {
    const mmm::imageio::ImageResult expected = mmm::imageio::read_image(expected_png);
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
    mmm::core::Image image{4, 4, {}};
    for (int i = 0; i < 16 * 4; ++i) image.rgba.push_back(static_cast<float>(i * 4 % 256) / 255.0f);
    for (int i = 3; i < 16 * 4; i += 4) image.rgba[static_cast<std::size_t>(i)] = 1.0f;
    if (!mmm::imageio::write_image(png, image).empty()) return false;
    const bool same_matches = matches_golden(png, image);
    mmm::core::Image changed = image;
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

/// The 8-bit image mmm writes for a framebuffer, as RGBA floats (v / 255).
mmm::core::Image rgba8_image(const mmm::raster::Framebuffer& fb) {
    return mmm::imageio::image_from_rgba8(fb.width, fb.height, fb.to_rgba8());
}

/// Loads `scene_dir`/scene.json with mmm::scene, draws it and compares it with its golden
/// `scene_dir`/expected.png with mmm::imagediff's defaults (an exact match): the render must
/// match, and the render with one blue value changed at (5, 3) must not, at exactly that place.
bool scene_round_trip(const std::filesystem::path& scene_dir) {
    const mmm::scene::SceneSpecResult loaded = mmm::scene::load_scene_json(scene_dir / "scene.json");
    if (!loaded.ok()) return false;
    const mmm::scene::PreparedScene prepared = mmm::scene::prepare_scene(loaded.spec);
    if (!prepared.ok()) return false;
    const mmm::core::Image ours = rgba8_image(mmm::scene::render_scene(prepared, 0));
    const mmm::imageio::ImageResult golden = mmm::imageio::read_image(scene_dir / "expected.png");
    if (!golden.ok() || !mmm::imagediff::size_mismatch(golden.image, "", ours, "").empty()) return false;
    const mmm::imagediff::DiffStats same = mmm::imagediff::compare_images(golden.image, ours);
    mmm::core::Image changed = ours;
    float& blue = changed.rgba[(static_cast<std::size_t>(3 * ours.width) + 5) * 4 + 2];
    blue = blue > 0.5f ? blue - 1.0f / 255.0f : blue + 1.0f / 255.0f;
    const mmm::imagediff::DiffStats one = mmm::imagediff::compare_images(golden.image, changed);
    std::printf("consumer: scene %s %dx%d %s its golden; one value changed: %llu pixel over, at (%d, %d, %d)\n",
                scene_dir.filename().string().c_str(), ours.width, ours.height,
                same.verdict == mmm::imagediff::DiffVerdict::pass && same.over_fail == 0 ? "matches" : "differs from",
                static_cast<unsigned long long>(one.over_fail), one.max_x, one.max_y, one.max_channel);
    return same.verdict == mmm::imagediff::DiffVerdict::pass && same.over_fail == 0 &&
           one.verdict == mmm::imagediff::DiffVerdict::fail && one.over_fail == 1 && one.max_x == 5 &&
           one.max_y == 3 && one.max_channel == 2;
}

}  // namespace

// consumer SCRATCH/tri.obj GOLDEN_SCENE_DIR
int main(int argc, char** argv) {
    if (argc < 3) return 2;
    if (!imagediff_round_trip(std::filesystem::path(argv[1]).replace_filename("expected.png"))) return 1;
    if (!scene_round_trip(argv[2])) return 1;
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
    // The picture as `mmm render` would write it: the framebuffer's 8-bit pixels to a PNG.
    const std::filesystem::path png = std::filesystem::path(argv[1]).replace_filename("tri.png");
    if (const std::string error = mmm::imageio::write_rgba8(png, fb.width, fb.height, fb.to_rgba8()); !error.empty()) {
        std::fprintf(stderr, "consumer: %s\n", error.c_str());
        return 1;
    }
    const mmm::imageio::ImageResult back = mmm::imageio::read_image(png);
    const bool same = back.ok() && back.image.rgba == rgba8_image(fb).rgba;
    std::printf("consumer: loaded %zu triangle, morphed, drew %llu fragments, wrote %s: %s\n",
                obj.mesh.triangle_count(), static_cast<unsigned long long>(stats.fragments),
                png.filename().string().c_str(), same ? "the same pixels read back" : "other pixels read back");
    return stats.fragments > 0 && same ? 0 : 1;
}
