#pragma once
// `mmm info FILE.md2` and `FILE.md3`: what the MD2 and MD3 readers make of a Quake model
// (called by `mmm info`).
#include <string>

namespace mmm::cli {

/// True for a name ending in .md2 (any case): `mmm info` hands such files to info_md2
/// (`mmm render`/`mmm sequence` play the frames of .md2 and .md3 files: scene::is_keyframe_model).
bool is_md2_path(const std::string& path);

/// Prints the model's counts, animations and skins (text, or one JSON object) and returns the exit code.
int info_md2(const std::string& path, bool as_json, const std::string& asset_root = {});

/// `mmm info FILE.md3`: the MD3 reader's frames, surfaces with their shaders, counts and animations.
int info_md3(const std::string& path, bool as_json, const std::string& asset_root = {});

}  // namespace mmm::cli
