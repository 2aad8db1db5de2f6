#pragma once
// `mmm info FILE.md2`, `FILE.md3` and `FILE.mdl`: what the MD2, MD3 and MDL readers make of a Quake model
// (called by `mmm info`).
#include <string>

namespace mmm::cli {

/// True for a name ending in .md2 (any case): `mmm info` hands such files to info_md2
/// (`mmm render`/`mmm sequence` play the frames of .md2, .md3 and .mdl files: scene::is_keyframe_model).
bool is_md2_path(const std::string& path);

/// Prints the model's counts, animations and skins (text, or one JSON object) and returns the exit code.
int info_md2(const std::string& path, bool as_json, const std::string& asset_root = {});

/// `mmm info FILE.md3`: the MD3 reader's frames, surfaces with their shaders, counts and animations.
int info_md3(const std::string& path, bool as_json, const std::string& asset_root = {});

/// True for a name ending in .mdl (any case).
bool is_mdl_path(const std::string& path);

/// `mmm info FILE.mdl`: the MDL reader's frames (groups expanded), vertices with the seam's
/// copies, triangles, skins, frame groups, the header's values and animations.
int info_mdl(const std::string& path, bool as_json);

}  // namespace mmm::cli
