#pragma once
// The path policy for a model's references: glTF buffer and image URIs, MD2 skins, OBJ `mtllib`
// and MTL texture maps. Every reader resolves them here, so one rule holds for all of them:
//  - a reference resolves against the folder of the file that names it;
//  - the result must lie inside the *asset root*: by default the folder of the model file the
//    caller asked for (the OBJ, glTF or MD2), or the root the caller names (`--asset-root DIR`,
//    the scene key `asset_root`);
//  - refused, with a reason: an absolute path, a `..` that climbs out of the root (glTF URIs after
//    percent-decoding, so `%2e%2e/` is `../`), a URI with a scheme other than `data:` (`file:`,
//    `http:`, ...), a NUL byte, and a file that lies inside the root only by name but is a
//    symbolic link to a place outside it.
// A refusal is an `asset-refused` error: the reader does not open the file. The reasons and the
// choice for OBJ's common `../textures/` are in loaders/README.md, "Paths".
#include <filesystem>
#include <string>
#include <string_view>

namespace mmm::loaders {

/// How the file wrote the reference: a glTF URI reference (RFC 3986: percent-escapes decoded,
/// schemes recognised) or a plain path (OBJ, MTL, MD2: backslashes are folder separators).
enum class ReferenceSyntax { uri, path };

struct AssetPath {
    std::filesystem::path path;  ///< the file to open (lexically normal); empty when refused
    std::string refusal;         ///< why it was refused, for a message; empty when accepted
    bool ok() const { return refusal.empty(); }
};

/// Resolves `reference` written by a file in `folder`; the result must lie inside `root` (a
/// folder; relative paths count from the working folder). The refusal text quotes the reference
/// only up to a bounded length and never names bytes of any other file.
[[nodiscard]] AssetPath resolve_asset_path(std::string_view reference, ReferenceSyntax syntax,
                                           const std::filesystem::path& folder, const std::filesystem::path& root);

/// The root a reader applies to the references of `model_file`: `asset_root` when not empty,
/// else the model's own folder ("." for a bare file name).
[[nodiscard]] std::filesystem::path effective_asset_root(const std::filesystem::path& asset_root,
                                                         const std::filesystem::path& model_file);

}  // namespace mmm::loaders
