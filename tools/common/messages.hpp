#pragma once
// Printing to stderr in the one message form of docs/commands.md, "Messages": "WHERE: error: MESSAGE
// [code]" (or warning), WHERE being the file at fault or "mmm COMMAND".
#include <string>
#include <string_view>
#include <vector>

#include "mmm/core/diagnostics.hpp"

namespace mmm::cli {

/// Prints each diagnostic on its own line to stderr (core::format_diagnostic), at most
/// k_max_warnings_shown warnings per file and then "FILE: warning: N more warnings not shown
/// [diagnostics-truncated]";
/// a file with k_reader_error_cap errors (where the OBJ/MTL reader stops) gets a line saying so.
void print_diagnostics(const std::vector<core::Diagnostic>& diagnostics);
constexpr int k_max_warnings_shown = 50;
constexpr int k_reader_error_cap = 50;

/// Prints "FILE: error: MESSAGE [code]" to stderr (by default an output that could not be written).
void print_file_error(const std::string& file, const std::string& message,
                      core::DiagCode code = core::DiagCode::output_unwritable);

/// Prints "WHERE: error: MESSAGE [code]" (or warning) to stderr: core::format_error's one
/// form. WHERE is the file at fault, or "mmm COMMAND" when the fault is no file's.
void print_error(std::string_view where, core::DiagCode code, std::string_view message);
void print_warning(std::string_view where, core::DiagCode code, std::string_view message);

}  // namespace mmm::cli
