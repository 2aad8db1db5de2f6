// peer-fast-obj-load FILE.obj: fast_obj loading one OBJ (and its MTL) once in its own process,
// printing the counts; the whole-process peer of `mmm info` in tools/bench/loader_memory.sh.
// fast_obj is not packaged by Debian: the program is built only when MMM_FAST_OBJ_DIR names a
// folder holding its fast_obj.h and fast_obj.c (see tools/bench/CMakeLists.txt).
#include <cstdio>

#define FAST_OBJ_IMPLEMENTATION
#include "fast_obj.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fputs("usage: peer-fast-obj-load FILE.obj\n", stderr);
        return 2;
    }
    fastObjMesh* mesh = fast_obj_read(argv[1]);
    if (mesh == nullptr) {
        std::fprintf(stderr, "%s: error: fast_obj could not read it\n", argv[1]);
        return 1;
    }
    unsigned triangles = 0;
    for (unsigned f = 0; f < mesh->face_count; ++f) triangles += mesh->face_vertices[f] - 2;
    // fast_obj counts a dummy element 0 in each list (OBJ indices are 1-based).
    std::printf("positions %u texcoords %u normals %u triangles %u materials %u\n", mesh->position_count - 1,
                mesh->texcoord_count - 1, mesh->normal_count - 1, triangles, mesh->material_count);
    fast_obj_destroy(mesh);
    return 0;
}
