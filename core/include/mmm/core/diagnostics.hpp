#pragma once
// Diagnostics shared by every library and program: a stable code, a severity, a location and a message.
// Loaders never print and never throw on bad input; they return these. Tests assert codes
// and lines, not wording. The CLI formats them as `file:line:col: error: message [code]`.
#include <string>
#include <string_view>
#include <vector>

namespace mmm::core {

enum class Severity { warning, error };

/// Stable diagnostic codes. Never renumber; add new codes at the end of their group.
enum class DiagCode {
    // errors
    file_unreadable,        ///< the file cannot be opened or read
    not_text,               ///< NUL byte or invalid UTF-8
    malformed_number,       ///< a number that does not parse
    non_finite_number,      ///< nan or inf
    index_zero,             ///< OBJ indices start at 1
    index_out_of_range,     ///< refers to an element that does not exist (yet)
    index_too_large,        ///< does not fit the index type
    face_too_few_vertices,  ///< a face with fewer than 3 vertices (a line with fewer than 2, no point)
    malformed_statement,    ///< wrong number of fields, unparsable face vertex, ...
    too_large,              ///< the file exceeds a stated size limit
    image_unreadable,       ///< an image file that cannot be decoded
    // warnings
    polygon_triangulated,   ///< faces with more than 3 vertices were triangulated (once per file)
    unsupported_statement,  ///< vp, cstype ... end, and anything unknown: skipped
    mtl_missing,            ///< an mtllib file that does not exist
    material_unknown,       ///< usemtl names a material no MTL defines
    texture_missing,        ///< a map_* file that does not exist: rendered as white
    mixed_face_forms,       ///< faces disagree on whether they have vt or vn
    degenerate_polygon,     ///< a polygon that could not be ear-clipped cleanly (fan used)
    normals_generated,      ///< the file has no normals; they were generated
    ignored_value,          ///< a value that was read but cannot be used (e.g. v w component)
    vertex_colors_partial,  ///< only some `v` lines have r g b; the others were given white
    // errors of the tools' inputs (appended here so no earlier value changes)
    invalid_scene,          ///< a scene file that is not valid JSON or breaks the scene format
    mesh_mismatch,          ///< two meshes that cannot be morphed (vertex count, attributes, faces)
    wrong_format,           ///< the content is not the format the file's name says
    format_unavailable,     ///< the format needs an optional module that is not installed
    texture_case_mismatch,  ///< a map_* file found only under another letter case: that file is used
    skin_inferred,          ///< an MD2 model naming no skin: the image named after it, next to it, is used
    asset_refused,          ///< a reference outside the asset root, absolute, or of a URI scheme (asset_path.hpp)
    schema_violation,       ///< a glTF property of the wrong type, out of its range, or missing (glTF 2.0 schema)
    // the commands' own errors and warnings (appended here so no earlier value changes)
    usage,                  ///< a command line that cannot be run: unknown flag, bad value (exit 2)
    output_unwritable,      ///< an output that cannot be written: missing folder, read-only file, full disk
    out_of_memory,          ///< memory ran out (or the --max-memory cap was reached)
    image_missing,          ///< an image a comparison needs does not exist
    image_mismatch,         ///< two images that cannot be compared (their sizes differ)
    invalid_script,         ///< a viewer --script line that is no command, or has wrong arguments
    viewer_unavailable,     ///< no display, or an mmm built without its window
    stale_temporary,        ///< a hidden temporary of an mmm write whose process is gone (removed by --clean)
    stale_output,           ///< frames of an earlier, longer sequence remain (removed by --clean)
    diagnostics_truncated,  ///< more warnings than are shown, or a reader that stopped at its error cap
    channels_expanded,      ///< an image with fewer channels than the other, compared as RGBA
    render_failed,          ///< a golden scene that could not be rendered
    golden_refused,         ///< a golden update refused (under CI, or without the scenes named)
    scene_unknown,          ///< a golden scene name or suite folder that does not exist
    invalid_tolerances,     ///< a golden tolerances.json that is not valid JSON or breaks its format
    invalid_results,        ///< a results folder's summary.json or JUnit file that does not parse or breaks its format
    results_conflict,       ///< the same comparison in two results folders given to `mmm golden merge`
    shard_empty,            ///< warning: a shard (or a results folder) with no scene in it
};

/// The stable name of a code, e.g. "index-out-of-range"; "unknown" for a value no code has.
std::string_view code_name(DiagCode code);

/// Every code, in the enum's order (for tables of codes and checks of printed messages).
std::vector<DiagCode> all_codes();

/// True when `name` is the name of a code (code_name of one of all_codes()).
bool is_code_name(std::string_view name);

struct SourceLoc {
    std::string file;  ///< the path as given to the loader
    int line = 0;      ///< 1-based; 0 when the diagnostic is about the whole file
    int column = 0;    ///< 1-based byte column; 0 when unknown
};

struct Diagnostic {
    Severity severity = Severity::error;
    DiagCode code = DiagCode::malformed_statement;
    SourceLoc where;
    std::string message;
};

/// `file:line:col: error: message [code]` (line and column omitted when 0). The one form of
/// every message mmm prints; `file` is the file at fault, or `mmm COMMAND` when no file is.
/// Binary files (MD2, images) have no lines: their messages say `file: error: byte N: ...`.
/// The file and the message are passed through printable().
std::string format_diagnostic(const Diagnostic& d);

/// format_diagnostic of an error (or warning) about a whole file or a command, without a place.
std::string format_error(std::string_view where, DiagCode code, std::string_view message);
std::string format_warning(std::string_view where, DiagCode code, std::string_view message);

/// `text` made safe to show on a terminal: bytes from a file are data, never terminal control.
/// Valid UTF-8 is kept as it is, except control characters (C0 including NUL, TAB, CR and LF,
/// DEL, and C1 U+0080..U+009F), whose bytes become `\xHH`; every byte that is not part of valid
/// UTF-8 (a Latin-1 `é` is `\xe9`) becomes `\xHH` too. A backslash is kept, so the form is for
/// reading, not for decoding back. Lowercase hex, two digits per byte.
std::string printable(std::string_view text);

/// A field echoed in a message, at most `max_bytes` of it: a longer one is cut (at a UTF-8
/// character boundary) and ends in "…(N bytes)", N its whole length, so that a 10 MB data URI
/// or name never fills a terminal.
std::string bounded(std::string_view field, std::size_t max_bytes = 80);

/// True if any diagnostic is an error.
bool has_errors(const std::vector<Diagnostic>& diagnostics);

}  // namespace mmm::core
