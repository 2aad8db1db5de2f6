#pragma once
// The input limits of the readers, in one place. Every reader checks its limit before it does
// the work the limit bounds: a file's size from fstat before it is mapped or read, an image's
// pixel count from its header before any pixel is allocated. A file over a limit is a
// `too_large` error whose message names the limit; a caller that trusts its inputs raises the
// field (e.g. `ObjOptions options; options.limits.max_file_bytes = std::uint64_t{8} << 30;`).
//
// The defaults are sized for one mmm run on an ordinary machine: the real models mmm is used on
// are a few megabytes (pizza.obj 3.5 MB), a 1M-triangle OBJ is about 100 MB, and a texture of
// 64 Mpixel (8192 x 8192) already takes 1 GiB as float RGBA.
#include <cstdint>

namespace mmm::core {

struct Limits {
    /// An OBJ file: 2 GiB. The text is mapped, not copied, and released as the parse passes, so
    /// this bounds time more than memory; the mesh built from it is about a third of its size.
    static constexpr std::uint64_t k_default_file_bytes = std::uint64_t{1} << 31;
    /// An MTL file: 16 MiB (real libraries are kilobytes; each material is about a kilobyte of
    /// output, so a file of nothing but `newmtl` lines must stay small).
    static constexpr std::uint64_t k_default_mtl_bytes = std::uint64_t{1} << 24;
    /// Materials in one MTL file: 65536.
    static constexpr std::uint64_t k_default_materials = std::uint64_t{1} << 16;
    /// A texture: 2^26 = 64 Mpixel, 1 GiB of float RGBA (width x height from the header).
    static constexpr std::uint64_t k_default_texture_pixels = std::uint64_t{1} << 26;

    /// A glTF document's objects (nodes, accessors, meshes, ...) once parsed: at most 16 bytes per
    /// byte of its JSON, estimated from the object counts before they are built, with 64 MiB
    /// allowed whatever the size. tinygltf's structures are large (a node is about 1 KB with its
    /// JSON tree) while `{}` is 3 bytes of text, so without this a file of empty nodes would
    /// take hundreds of times its size; real files spend 50 to 500 bytes of JSON per object.
    static constexpr std::uint64_t k_default_gltf_graph_bytes_per_json_byte = 16;
    static constexpr std::uint64_t k_default_min_gltf_graph_bytes = std::uint64_t{64} << 20;
    /// JSON text (glTF's JSON, scene files, tolerances.json) nests at most 64 arrays and objects:
    /// the deepest real file mmm is used on nests 7 (the Khronos glTF samples), scenes 4; more
    /// is garbage that would only feed the recursive walks of tinygltf and nlohmann's dump.
    static constexpr int k_default_json_depth = 64;
    /// JSON values: at most 4096 plus one per 4 bytes of text. The densest real glTF has one
    /// value per 16 bytes (the Khronos samples); a tree node costs tens of bytes in nlohmann's
    /// and tinygltf's trees, so the bound keeps their memory a small multiple of the file's size
    /// where `[[],[],...]` (one value per 3 bytes) or `[0,0,...]` (per 2) would not.
    static constexpr std::uint64_t k_default_json_values_base = 4096;
    static constexpr std::uint64_t k_default_json_bytes_per_value = 4;

    /// Image containers, before the decoder reads the body: how many pixels (or samples) one
    /// byte of the file can hold at the format's best compression. A header claiming more than
    /// its file could hold is refused before anything is allocated for it.
    /// PNG and OpenEXR's lossless codecs: deflate expands at most 1032 times (zlib's bound), per
    /// byte of the packed rows.
    static constexpr std::uint64_t k_deflate_bytes_per_byte = 1032;
    /// A PNG file is at most twice its rows' packed bytes (deflate's stored blocks, chunk framing,
    /// Adam7's extra filter bytes) plus 16 MiB of other chunks: a valid header followed by
    /// hundreds of megabytes is refused before they are read.
    static constexpr std::uint64_t k_png_extra_bytes = std::uint64_t{1} << 24;
    /// PCX run-length coding: at most 63 bytes from a 2-byte run, so 32 per file byte.
    static constexpr std::uint64_t k_pcx_bytes_per_byte = 32;
    /// Softimage PIC: a long run repeats one pixel 65535 times from at least 4 bytes.
    static constexpr std::uint64_t k_pic_pixels_per_byte = 16384;
    /// Formats read through OpenImageIO (JPEG, TIFF, TGA, HDR, ...): 4096 pixels per file byte,
    /// above the best ratio of their codecs on flat images (JPEG's 8 x 8 blocks of one colour,
    /// TIFF's LZW, TGA's and HDR's runs).
    static constexpr std::uint64_t k_module_pixels_per_byte = 4096;

    /// Mesh formats read by assimp (3DS, Collada, FBX, ...) are parsed in a process of its own,
    /// mmm-assimp-read, whose address space and CPU time are capped (loaders/README.md, "Other
    /// formats through assimp"): assimp's memory is its own, not bounded by the limits above. The
    /// default address-space cap is what the limits let the file become, with room for assimp:
    /// 512 MiB for the reader's libraries and stacks, 96 bytes per vertex of the bound on the
    /// flat mesh (48 of attributes, 16 of a triangle's indices and material, 24 of a blend shape;
    /// the bound counts vertices and triangles alike, see read_assimp) and 32 bytes per byte of
    /// the file (assimp's own structures take 10 to 20 times the file's size on the test meshes).
    static constexpr std::uint64_t k_assimp_memory_base = std::uint64_t{512} << 20;
    static constexpr std::uint64_t k_assimp_memory_per_vertex = 96;
    static constexpr std::uint64_t k_assimp_memory_per_file_byte = 32;
    /// The default CPU cap: 20 s plus 1 s per MiB of the file, many times what assimp takes on the
    /// test meshes, so it stops only a reader that does not end. The reader is also stopped when
    /// it has not finished after four times its CPU cap in wall time (a read that blocks).
    static constexpr std::uint64_t k_assimp_cpu_seconds_base = 20;
    static constexpr std::uint64_t k_assimp_cpu_seconds_per_mib = 1;

    std::uint64_t max_file_bytes = k_default_file_bytes;
    std::uint64_t max_mtl_bytes = k_default_mtl_bytes;
    std::uint64_t max_materials = k_default_materials;
    std::uint64_t max_texture_pixels = k_default_texture_pixels;
    std::uint64_t max_gltf_graph_bytes_per_json_byte = k_default_gltf_graph_bytes_per_json_byte;
    std::uint64_t min_gltf_graph_bytes = k_default_min_gltf_graph_bytes;
    int max_json_depth = k_default_json_depth;
    std::uint64_t json_values_base = k_default_json_values_base;
    std::uint64_t json_bytes_per_value = k_default_json_bytes_per_value;
    /// The assimp reader's address-space cap in bytes; 0: the process's own RLIMIT_AS when it has
    /// one (mmm --max-memory), else the default above.
    std::uint64_t max_assimp_memory_bytes = 0;
    /// The assimp reader's CPU-time cap in seconds; 0: the default above.
    std::uint64_t max_assimp_cpu_seconds = 0;
};

}  // namespace mmm::core
