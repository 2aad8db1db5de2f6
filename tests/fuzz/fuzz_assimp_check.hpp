#pragma once
// The checks every input of the assimp front door goes through (fuzz_assimp and the corpus
// replay): the first byte picks the extension (so one corpus drives assimp's importers, chosen by
// name as mmm chooses them), the rest is written to a file in a folder of its own and read under
// small limits, by `read`: read_assimp (the reader process) in the replay, the same reader in
// the fuzzing process in fuzz_assimp. A read is one error and no mesh, or a mesh whose arrays and
// indices agree; a violated invariant aborts, so libFuzzer saves the input.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "mmm/loaders/assimp.hpp"

namespace mmm::loaders::fuzz {

/// The formats driven: the ones mmm's tests and users meet most, text and binary.
inline constexpr std::array<const char*, 16> k_assimp_fuzz_extensions = {
    ".3ds", ".dae", ".fbx", ".x", ".ply", ".stl", ".off", ".ase", ".lwo", ".ms3d", ".dxf", ".x3d", ".ac", ".smd", ".nff", ".b3d"};

/// The extension byte `b` stands for (any byte: modulo the list).
inline const char* assimp_fuzz_extension(unsigned char b) { return k_assimp_fuzz_extensions[b % k_assimp_fuzz_extensions.size()]; }

/// A folder of this process's own, made once and removed when the process exits normally (a
/// fork-mode child that crashes or is stopped leaves its folder behind: campaign.sh gives the
/// campaign a TMPDIR of its own and removes it).
inline const std::filesystem::path& assimp_fuzz_folder() {
    struct Folder {
        std::filesystem::path path;
        Folder() : path(std::filesystem::temp_directory_path() / ("mmm_fuzz_assimp_" + std::to_string(::getpid()))) {
            std::filesystem::create_directories(path);
        }
        ~Folder() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    };
    static const Folder folder;
    return folder.path;
}

using AssimpRead = AssimpResult (*)(const std::filesystem::path&, const ObjOptions&);

/// A located diagnostic (only the reader's own reading of a Collada file's morph controllers
/// makes them) points into the file: a line it has, a byte column within that line (at most one
/// past its end), and one of the codes that reading uses.
inline void check_located(std::string_view text, const core::Diagnostic& d) {
    if (d.where.line == 0) return;
    using core::DiagCode;
    require(d.code == DiagCode::malformed_statement || d.code == DiagCode::ignored_value || d.code == DiagCode::too_large,
            "a located assimp diagnostic of another code");
    std::size_t start = 0;
    for (int line = 1; line < d.where.line; ++line) {
        start = text.find('\n', start);
        require(start != std::string_view::npos, "a located assimp diagnostic past the file's last line");
        ++start;
    }
    const std::size_t end = std::min(text.find('\n', start), text.size());
    require(d.where.column >= 1 && static_cast<std::size_t>(d.where.column) <= end - start + 1,
            "a located assimp diagnostic past its line's end");
    require(text.substr(start + static_cast<std::size_t>(d.where.column) - 1, 1) == "<", "a located assimp diagnostic not at a '<'");
}

inline void check_assimp(std::string_view input, AssimpRead read = read_assimp) {
    if (input.empty()) return;
    const std::filesystem::path file = assimp_fuzz_folder() / (std::string("in") + assimp_fuzz_extension(static_cast<unsigned char>(input[0])));
    {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(input.data() + 1, static_cast<std::streamsize>(input.size() - 1));
    }
    ObjOptions options;
    options.limits.max_file_bytes = std::uint64_t{1} << 20;
    options.limits.max_materials = 256;
    options.asset_root = assimp_fuzz_folder();
    const AssimpResult r = read(file, options);
    check_diagnostics(r.diagnostics);
    for (const core::Diagnostic& d : r.diagnostics) check_located(input.substr(1), d);
    const Mesh& m = r.mesh;
    if (!r.ok()) {
        require(m.indices.empty() && m.positions.empty() && r.shapes.empty(), "a failed read returned a mesh");
        return;
    }
    check_mesh_arrays(m);
    for (const std::int32_t k : m.triangle_material)
        require(k == -1 || (k >= 0 && static_cast<std::size_t>(k) < m.materials.size()), "material out of range");
    // A Collada file with morph controllers draws at most as many shapes as it names targets
    // (each <morph> has one IDREF_array at least: a shape costs its file bytes).
    if (std::string_view(assimp_fuzz_extension(static_cast<unsigned char>(input[0]))) == ".dae")
        require(r.shapes.size() <= input.size() / 2, "more shapes than a Collada file could name");
    // Blend shapes: the mesh's layout, finite values, a finite weight.
    for (const AssimpShape& shape : r.shapes) {
        require(shape.positions.size() == m.positions.size(), "a blend shape's positions are not one per vertex");
        require(shape.normals.empty() || shape.normals.size() == m.positions.size(), "a blend shape's normals are not one per vertex");
        require(std::isfinite(shape.weight), "a blend shape's weight is not finite");
        for (const glm::vec3& p : shape.positions)
            require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "a blend shape's position is not finite");
    }
}

}  // namespace mmm::loaders::fuzz
