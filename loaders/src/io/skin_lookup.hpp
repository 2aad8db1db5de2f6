#pragma once
// Where a Quake model's skin is found (MD2's skin names, MD3's shader names): Quake paths such as
// models/players/male/grunt.pcx are relative to a game folder and rarely exist relative to the
// model, so the file name alone next to the model is tried too, and other letter cases.
#include <filesystem>
#include <optional>
#include <string>

#include "mmm/core/diagnostics.hpp"

namespace mmm::loaders::detail {

/// The skin a reader uses when the caller gives none, and the warning that says how it was found.
struct SkinChoice {
    std::string path;  ///< "" when the model names no skin and no image is named after it
    std::optional<core::Diagnostic> warning;
};

/// The stored skin name `stored`, under its path relative to the model's folder (which must stay
/// inside `root`: a refusal is an error), else by its file name alone next to the model, else in
/// another letter case there (with a warning naming both). Not found: the stored path, with a
/// warning.
SkinChoice stored_skin(const std::filesystem::path& model, const std::string& stored, const std::filesystem::path& root);

/// A model naming no skin: the first image next to it with its stem and one of .pcx, .png, .bmp,
/// .jpg, .tga, in that order (each also in another letter case), with a warning saying which;
/// "" when there is none.
SkinChoice skin_named_after(const std::filesystem::path& model);

}  // namespace mmm::loaders::detail
