// Where a Quake model's skin is found: the stored name next to the model (skin_lookup.hpp).
#include "io/skin_lookup.hpp"

#include <array>

#include "io/case_variants.hpp"
#include "io/line_cursor.hpp"
#include "io/text_check.hpp"
#include "mmm/loaders/asset_path.hpp"

namespace mmm::loaders::detail {

namespace {

/// The image extensions tried, in this order, for a model that names no skin: Quake II's own
/// PCX first, then the formats skins are usually converted to.
constexpr std::array<const char*, 5> k_skin_extensions = {".pcx", ".png", ".bmp", ".jpg", ".tga"};

/// The file called `name` in `folder` ("" = the working folder): that file, else the first of its
/// letter-case variants in byte order (`variants` lists them all), else nothing.
std::optional<std::filesystem::path> find_next_to(const std::filesystem::path& folder, const std::string& name,
                                                  std::vector<std::string>& variants) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(folder / name, ec)) return folder / name;
    variants = detail::case_variants(folder.empty() ? std::filesystem::path(".") : folder, name);
    if (variants.empty()) return std::nullopt;
    return folder / variants.front();
}

/// " (the first in byte order of 'A.pcx' 'a.pcx')" when there were several, else "".
std::string variants_note(const std::vector<std::string>& variants) {
    if (variants.size() < 2) return {};
    std::string note = " (the first in byte order of";
    for (const std::string& v : variants) note += " " + detail::quote(v);
    return note + ")";
}

core::Diagnostic warning(core::DiagCode code, const std::filesystem::path& model, std::string message) {
    return core::Diagnostic{core::Severity::warning, code, core::SourceLoc{model.string(), 0, 0}, std::move(message)};
}

}  // namespace

/// The header's first skin name, under its stored path relative to the model's folder (which must
/// stay inside `root`: a refusal is an error), else by its file name alone next to the model (a Quake path such as models/players/male/grunt.pcx is
/// relative to a game folder and rarely exists relative to the model), else in another letter
/// case there (with a warning naming both). Not found: the stored path, with a warning.
SkinChoice stored_skin(const std::filesystem::path& model, const std::string& stored, const std::filesystem::path& root) {
    const std::filesystem::path folder = model.parent_path();
    const AssetPath checked =
        resolve_asset_path(stored, ReferenceSyntax::path, folder.empty() ? std::filesystem::path(".") : folder, root);
    if (!checked.ok())
        return {{}, core::Diagnostic{core::Severity::error, core::DiagCode::asset_refused, core::SourceLoc{model.string(), 0, 0},
                               "skin " + checked.refusal}};
    std::error_code ec;
    if (std::filesystem::is_regular_file(folder / stored, ec)) return {(folder / stored).string(), std::nullopt};
    const std::string name = std::filesystem::path(stored).filename().string();
    std::vector<std::string> variants;
    if (const std::optional<std::filesystem::path> found = find_next_to(folder, name, variants)) {
        if (variants.empty()) return {found->string(), std::nullopt};
        return {found->string(), warning(core::DiagCode::texture_case_mismatch, model,
                                         "skin " + detail::quote(stored) + " not found; using " +
                                             detail::quote(variants.front()) + " next to the model, whose name "
                                             "differs only in letter case" + variants_note(variants))};
    }
    const std::string where =
        name == stored ? " next to the model" : ", nor " + detail::quote(name) + " next to the model";
    return {(folder / stored).string(), warning(core::DiagCode::texture_missing, model,
                                                "skin " + detail::quote(stored) + " not found" + where +
                                                    "; it renders as white")};
}

/// A model naming no skin: the first image next to it with its stem and one of
/// k_skin_extensions, in that order (each also in another letter case), with a warning saying
/// which; "" when there is none.
SkinChoice skin_named_after(const std::filesystem::path& model) {
    const std::string stem = model.stem().string();
    for (const char* extension : k_skin_extensions) {
        std::vector<std::string> variants;
        const std::optional<std::filesystem::path> found =
            find_next_to(model.parent_path(), stem + extension, variants);
        if (!found) continue;
        std::string tried;
        for (const char* e : k_skin_extensions) tried += (tried.empty() ? stem : ", ") + std::string(e);
        return {found->string(), warning(core::DiagCode::skin_inferred, model,
                                         "names no skin; using " + detail::quote(found->filename().string()) +
                                             " next to it, the first image named after the model (" + tried +
                                             ", in that order)" + variants_note(variants))};
    }
    return {};
}

}  // namespace mmm::loaders::detail
