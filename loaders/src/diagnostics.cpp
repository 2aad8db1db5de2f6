// Diagnostic names and formatting. The names are part of the contract: tests and scripts match
// on them, so they never change once published.
#include "mmm/loaders/diagnostics.hpp"

#include <algorithm>

namespace mmm::loaders {

std::string_view code_name(DiagCode code) {
    switch (code) {
        case DiagCode::file_unreadable: return "file-unreadable";
        case DiagCode::not_text: return "not-text";
        case DiagCode::malformed_number: return "malformed-number";
        case DiagCode::non_finite_number: return "non-finite-number";
        case DiagCode::index_zero: return "index-zero";
        case DiagCode::index_out_of_range: return "index-out-of-range";
        case DiagCode::index_too_large: return "index-too-large";
        case DiagCode::face_too_few_vertices: return "face-too-few-vertices";
        case DiagCode::malformed_statement: return "malformed-statement";
        case DiagCode::too_large: return "too-large";
        case DiagCode::image_unreadable: return "image-unreadable";
        case DiagCode::polygon_triangulated: return "polygon-triangulated";
        case DiagCode::unsupported_statement: return "unsupported-statement";
        case DiagCode::mtl_missing: return "mtl-missing";
        case DiagCode::material_unknown: return "material-unknown";
        case DiagCode::texture_missing: return "texture-missing";
        case DiagCode::mixed_face_forms: return "mixed-face-forms";
        case DiagCode::degenerate_polygon: return "degenerate-polygon";
        case DiagCode::normals_generated: return "normals-generated";
        case DiagCode::ignored_value: return "ignored-value";
        case DiagCode::vertex_colors_partial: return "vertex-colors-partial";
        case DiagCode::invalid_scene: return "invalid-scene";
        case DiagCode::mesh_mismatch: return "mesh-mismatch";
        case DiagCode::wrong_format: return "wrong-format";
        case DiagCode::format_unavailable: return "format-unavailable";
        case DiagCode::texture_case_mismatch: return "texture-case-mismatch";
        case DiagCode::skin_inferred: return "skin-inferred";
        case DiagCode::asset_refused: return "asset-refused";
        case DiagCode::schema_violation: return "schema-violation";
    }
    return "unknown";
}

std::string format_diagnostic(const Diagnostic& d) {
    std::string out = d.where.file;
    if (d.where.line > 0) {
        out += ':' + std::to_string(d.where.line);
        if (d.where.column > 0) out += ':' + std::to_string(d.where.column);
    }
    out += d.severity == Severity::error ? ": error: " : ": warning: ";
    out += d.message;
    out += " [";
    out += code_name(d.code);
    out += ']';
    return out;
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::error; });
}

}  // namespace mmm::loaders
