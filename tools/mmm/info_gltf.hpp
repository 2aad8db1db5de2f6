#pragma once
// `mmm info FILE.gltf|FILE.glb`: the glTF half of `mmm info` (info.cpp hands such files here).
#include <filesystem>
#include <string>

namespace mmm::cli {

/// True for a path whose extension is .gltf or .glb (any case).
bool is_gltf_path(const std::filesystem::path& path);

/// Prints the counts of one glTF file (text, or one JSON object with as_json) and its
/// diagnostics on stderr; returns the exit code.
int info_gltf(const std::string& path, bool as_json, const std::string& asset_root = {});

}  // namespace mmm::cli
