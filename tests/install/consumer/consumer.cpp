// A program outside the mmm tree that uses all three installed libraries.
#include <cstdio>
#include <fstream>

#include <mmm/loaders/obj.hpp>
#include <mmm/morph/morph.hpp>
#include <mmm/raster/raster.hpp>

int main(int argc, char** argv) {
    if (argc < 2) return 2;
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
