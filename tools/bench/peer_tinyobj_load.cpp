// peer-tinyobj-load FILE.obj: tinyobjloader loading one OBJ (and its MTL) once in its own process,
// printing the counts; the whole-process peer of `mmm info` in tools/bench/edges.sh.
#include <cstdio>
#include <string>

#include <tiny_obj_loader.h>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fputs("usage: peer-tinyobj-load FILE.obj\n", stderr);
        return 2;
    }
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(argv[1], config)) {
        std::fprintf(stderr, "%s: error: %s\n", argv[1], reader.Error().c_str());
        return 1;
    }
    std::size_t triangles = 0;
    for (const auto& shape : reader.GetShapes()) triangles += shape.mesh.num_face_vertices.size();
    const auto& attrib = reader.GetAttrib();
    std::printf("positions %zu texcoords %zu normals %zu triangles %zu materials %zu\n", attrib.vertices.size() / 3,
                attrib.texcoords.size() / 2, attrib.normals.size() / 3, triangles, reader.GetMaterials().size());
    return 0;
}
