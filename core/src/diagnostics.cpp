// Diagnostic names and formatting. The names are part of the contract: tests and scripts match
// on them, so they never change once published.
#include "mmm/core/diagnostics.hpp"

#include <algorithm>
#include <string>

namespace mmm::core {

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
        case DiagCode::usage: return "usage";
        case DiagCode::output_unwritable: return "output-unwritable";
        case DiagCode::out_of_memory: return "out-of-memory";
        case DiagCode::image_missing: return "image-missing";
        case DiagCode::image_mismatch: return "image-mismatch";
        case DiagCode::invalid_script: return "invalid-script";
        case DiagCode::viewer_unavailable: return "viewer-unavailable";
        case DiagCode::stale_temporary: return "stale-temporary";
        case DiagCode::stale_output: return "stale-output";
        case DiagCode::diagnostics_truncated: return "diagnostics-truncated";
        case DiagCode::channels_expanded: return "channels-expanded";
        case DiagCode::render_failed: return "render-failed";
        case DiagCode::golden_refused: return "golden-refused";
        case DiagCode::scene_unknown: return "scene-unknown";
        case DiagCode::invalid_tolerances: return "invalid-tolerances";
        case DiagCode::invalid_results: return "invalid-results";
        case DiagCode::results_conflict: return "results-conflict";
        case DiagCode::shard_empty: return "shard-empty";
    }
    return "unknown";
}

namespace {

/// The length of the well-formed UTF-8 sequence at `text[i]` (RFC 3629: no overlong forms, no
/// surrogates, nothing past U+10FFFF), or 0 when the byte there does not start one.
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b = byte(i);
    if (b < 0x80) return 1;
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xbf;  // the range of the second byte
    if (b >= 0xc2 && b <= 0xdf) length = 2;
    else if (b >= 0xe0 && b <= 0xef) {
        length = 3;
        if (b == 0xe0) low = 0xa0;       // overlong
        else if (b == 0xed) high = 0x9f;  // surrogates
    } else if (b >= 0xf0 && b <= 0xf4) {
        length = 4;
        if (b == 0xf0) low = 0x90;       // overlong
        else if (b == 0xf4) high = 0x8f;  // past U+10FFFF
    } else {
        return 0;
    }
    if (i + length > text.size() || byte(i + 1) < low || byte(i + 1) > high) return 0;
    for (std::size_t k = 2; k < length; ++k)
        if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
    return length;
}

bool is_control(std::string_view text, std::size_t i, std::size_t length) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (length == 1) return b < 0x20 || b == 0x7f;
    return length == 2 && b == 0xc2 && static_cast<unsigned char>(text[i + 1]) < 0xa0;  // C1
}

void append_hex(std::string& out, unsigned char b) {
    constexpr char k_digits[] = "0123456789abcdef";
    out += "\\x";
    out += k_digits[b >> 4];
    out += k_digits[b & 0xf];
}

}  // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t length = utf8_sequence_length(text, i);
        if (length == 0 || is_control(text, i, length)) {
            for (std::size_t k = 0; k < std::max<std::size_t>(length, 1); ++k)
                append_hex(out, static_cast<unsigned char>(text[i + k]));
            i += std::max<std::size_t>(length, 1);
        } else {
            out.append(text.substr(i, length));
            i += length;
        }
    }
    return out;
}

std::string bounded(std::string_view field, std::size_t max_bytes) {
    if (field.size() <= max_bytes) return std::string(field);
    std::size_t cut = max_bytes;
    while (cut > 0 && (static_cast<unsigned char>(field[cut]) & 0xc0) == 0x80) --cut;  // not inside a character
    return std::string(field.substr(0, cut)) + "\xe2\x80\xa6(" + std::to_string(field.size()) + " bytes)";
}

std::string format_diagnostic(const Diagnostic& d) {
    std::string out = printable(d.where.file);
    if (d.where.line > 0) {
        out += ':' + std::to_string(d.where.line);
        if (d.where.column > 0) out += ':' + std::to_string(d.where.column);
    }
    out += d.severity == Severity::error ? ": error: " : ": warning: ";
    out += printable(d.message);
    out += " [";
    out += code_name(d.code);
    out += ']';
    return out;
}

std::vector<DiagCode> all_codes() {
    // The enum's values are consecutive from 0 and code_name names each of them, so the first
    // value it has no name for is the end (codes appended later are found without a list here).
    std::vector<DiagCode> codes;
    for (int value = 0; code_name(static_cast<DiagCode>(value)) != "unknown"; ++value) {
        codes.push_back(static_cast<DiagCode>(value));
    }
    return codes;
}

bool is_code_name(std::string_view name) {
    const std::vector<DiagCode> codes = all_codes();
    return std::any_of(codes.begin(), codes.end(), [&](DiagCode c) { return code_name(c) == name; });
}

namespace {

std::string format_unplaced(std::string_view where, Severity severity, DiagCode code, std::string_view message) {
    Diagnostic d;
    d.severity = severity;
    d.code = code;
    d.where.file = std::string(where);
    d.message = std::string(message);
    return format_diagnostic(d);
}

}  // namespace

std::string format_error(std::string_view where, DiagCode code, std::string_view message) {
    return format_unplaced(where, Severity::error, code, message);
}

std::string format_warning(std::string_view where, DiagCode code, std::string_view message) {
    return format_unplaced(where, Severity::warning, code, message);
}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::error; });
}

}  // namespace mmm::core
