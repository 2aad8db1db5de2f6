#pragma once
// The C interface of mmm_assimp, the code through which mmm reads the mesh formats it does not
// parse itself (3DS, Collada, FBX, LWO, DirectX .X, MD3, ASE, DXF, X3D, ...). It is the only part
// of mmm that links assimp, and it runs in a process of its own: mmm-assimp-read
// (mmm_assimp_read.cpp) calls it under an address-space and a CPU-time cap and writes the scene
// to a pipe (assimp_wire.hpp), which mmm::loaders reads (src/assimp/assimp_process.cpp). So
// assimp's memory, time and crashes stay in that process, and mmm never maps libassimp. Only
// C types cross, as when this was a dlopened module; the fuzz target calls it in its own process.
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/// Bumped whenever a declaration below changes; the loader refuses a module of another version.
#define MMM_ASSIMP_ABI_VERSION 3

/// Returns MMM_ASSIMP_ABI_VERSION.
int mmm_assimp_abi_version(void);

/// What a read may produce and open. Checked before the mesh is built: a scene whose meshes,
/// counted once per node that draws them, exceed a bound is refused (status 2) with nothing
/// allocated for it; a file assimp opens (the model or one it names) larger than `max_file_bytes`
/// or outside `root` is not opened.
typedef struct {
    uint64_t max_file_bytes;
    uint64_t max_vertices;
    uint64_t max_triangles;
    uint64_t max_materials;
    const char* root;  ///< folder every opened file must lie in (NUL-terminated)
} mmm_assimp_limits;

/// A material, values as assimp reports them (defaults: OpenGL's default material).
typedef struct {
    float ambient[3], diffuse[3], specular[3], emission[3];
    float shininess;  ///< assimp's AI_MATKEY_SHININESS (the exponent; 0 when absent)
    float opacity;    ///< AI_MATKEY_OPACITY
    const char* name;             ///< UTF-8, NUL-terminated
    const char* diffuse_texture;  ///< the first diffuse texture's path as the file wrote it; "" when none
} mmm_assimp_material;

/// A blend shape (an FBX blend-shape channel, a Collada morph target: assimp's aiAnimMesh) over
/// the whole flattened scene: the target's positions (and normals, or NULL) for every vertex,
/// vertices of meshes the shape does not move holding the base's values, in the base's layout.
typedef struct {
    const char* name;        ///< UTF-8, NUL-terminated; "" when the file names none
    float weight;            ///< the weight assimp reports (aiAnimMesh::mWeight; not always the file's: loaders/README.md)
    const float* positions;  ///< vertex_count * 3, the node transforms applied as for the base
    const float* normals;    ///< vertex_count * 3, or NULL when the base has no normals
} mmm_assimp_shape;

/// What a note is about, as mmm's diagnostic codes name it.
enum {
    MMM_ASSIMP_NOTE_MALFORMED = 0,  ///< malformed-statement
    MMM_ASSIMP_NOTE_IGNORED = 1,    ///< ignored-value
    MMM_ASSIMP_NOTE_TOO_LARGE = 2,  ///< too-large
};

/// A located message of mmm's own reading inside the reader (a Collada file's morph
/// controllers: collada_morph.hpp), in the file's bytes: line and byte column 1-based.
typedef struct {
    int error;           ///< 1 an error, 0 a warning
    int code;            ///< MMM_ASSIMP_NOTE_*
    uint64_t line;       ///< 0 when about the whole file
    uint64_t column;     ///< 0 when unknown
    const char* message; ///< UTF-8, NUL-terminated
} mmm_assimp_note;

/// The whole scene as one triangle mesh, in the file's units, every node's transform applied.
/// Arrays hold vertex_count entries (positions 3 floats each, normals 3, texcoords 2, colors 4)
/// or are NULL when the file has no such attribute; indices 3 per triangle; triangle_material
/// one per triangle (an index into materials).
typedef struct {
    int status;              ///< 0 ok; 1 assimp refused the file (error says why); 2 over a limit;
                             ///< 3 mmm's own reading refused it (the error notes say where)
    const char* error;       ///< "" when status is 0
    const char* importer;    ///< the name of assimp's importer that read the file ("" if none)
    size_t vertex_count;
    const float* positions;
    const float* normals;
    const float* texcoords;
    const float* colors;
    size_t triangle_count;
    const uint32_t* indices;
    const int32_t* triangle_material;
    size_t material_count;
    const mmm_assimp_material* materials;
    size_t mesh_count;       ///< assimp meshes drawn (each node's instance counted)
    size_t skipped_primitives;  ///< point and line primitives left out
    int normals_generated;   ///< 1 when assimp generated the normals (the file had none)
    size_t shape_count;      ///< blend shapes, in the order the file gives them
    const mmm_assimp_shape* shapes;
    size_t note_count;       ///< located errors and warnings of mmm's own reading, in file order
    const mmm_assimp_note* notes;
} mmm_assimp_scene;

/// Reads the mesh file `path` (its extension picks assimp's importer). Never NULL: even a failed
/// read gives a scene whose status and error say why. Release it with mmm_assimp_release.
const mmm_assimp_scene* mmm_assimp_read(const char* path, const mmm_assimp_limits* limits);

void mmm_assimp_release(const mmm_assimp_scene* scene);

/// The name of the importer mmm_assimp_read would read `path` with (chosen by its extension, as
/// there), "" if none; valid until the next call on this thread. The reader process sends it
/// before it reads, so that a read that dies can still be told apart by importer.
const char* mmm_assimp_importer_name(const char* path);

#ifdef __cplusplus
}
#endif
