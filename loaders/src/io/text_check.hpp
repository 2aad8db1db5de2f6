#pragma once
// Internal: is this file text mmm can parse? NUL bytes and invalid UTF-8 are found 16 or 32
// bytes at a time, and the lines that start statements are counted in the same pass.
#include <cstddef>
#include <string_view>

#include "io/line_cursor.hpp"
#include "mmm/core/input_file.hpp"

namespace mmm::loaders::detail {

/// Counts of the statements in a file, judged by the first two bytes of each line, used only to
/// reserve memory (never trusted: the arrays still grow if the guess is short).
struct StatementCounts {
    std::size_t v = 0, vt = 0, vn = 0, f = 0;
};

/// Byte offset of the first NUL or invalid UTF-8 sequence, or npos when the text is clean. In the
/// same pass, adds the lines that start with v, vt, vn and f to `counts` (when given).
std::size_t find_invalid_text(std::string_view text, StatementCounts* counts = nullptr);

/// Which block loop find_invalid_text runs: `widest` is the 32-byte AVX2 loop where the CPU has
/// AVX2 and MMM_MAX_ISA (as for the morph kernels) does not cap below it, else the 16-byte loop.
/// The results are the same; tests run both.
enum class TextScanPath { widest, portable };
std::size_t find_invalid_text(std::string_view text, StatementCounts* counts, TextScanPath path);

/// The 1-based line and byte column of `offset` in `text` (slow; for error reports only).
Location locate_offset(std::string_view text, std::size_t offset);

/// Checks the start of a file: strips a UTF-8 byte-order mark, rejects UTF-16 and anything that
/// is not UTF-8 text. Returns false (after reporting not_text) when the text cannot be parsed.
/// `counts`, when given, gets the statement counts of find_invalid_text. The check stops at the
/// first bad byte. With `pages` (the file holding `text`) it goes window by window and hands
/// each window's pages back when it is done, so checking costs a window of memory.
bool check_text(std::string_view& text, DiagSink& sink, StatementCounts* counts = nullptr, core::InputFile* pages = nullptr);

/// check_text's first step: UTF-16 is reported (false), a UTF-8 byte-order mark is stripped.
bool check_text_start(std::string_view& text, DiagSink& sink);

/// check_text after check_text_start.
bool check_text_rest(std::string_view text, DiagSink& sink, StatementCounts* counts, core::InputFile* pages);

/// check_text's report of the bad byte at `offset` of `text` (as find_invalid_text found it).
void report_not_text(std::string_view text, std::size_t offset, DiagSink& sink);

}  // namespace mmm::loaders::detail
