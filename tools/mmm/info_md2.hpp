#pragma once
// `mmm info FILE.md2`: what the MD2 reader makes of a Quake II model (called by `mmm info`).
#include <string>

namespace mmm::cli {

/// True for a name ending in .md2 (any case): `mmm info` hands such files to info_md2, and
/// `mmm render`/`mmm sequence` play such a model's own frames.
bool is_md2_path(const std::string& path);

/// Prints the model's counts, animations and skins (text, or one JSON object) and returns the exit code.
int info_md2(const std::string& path, bool as_json, const std::string& asset_root = {});

}  // namespace mmm::cli
