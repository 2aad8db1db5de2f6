#pragma once
// The checks every input of the first pass of mmm's reading of Collada morph controllers goes
// through (loaders/assimp_module/collada_morph.hpp: Morphs::prepare), in fuzz_collada_morph and
// in the corpus replay. For any text:
//   - prepare returns without a crash, a leak or an exception;
//   - a refusal says why: at least one error note;
//   - every located note points at a '<' of the text (a line it has, a column within it);
//   - a text it rewrote holds no morph controller any more: reading the rewrite again changes
//     nothing (the stand-ins are plain geometries, the nodes instance them).
// A violated invariant aborts, so libFuzzer saves the input.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "collada_morph.hpp"

namespace mmm::collada_morph::fuzz {

inline void require(bool condition, const char* what) {
    if (condition) return;
    std::fprintf(stderr, "collada morph check: %s\n", what);
    std::abort();
}

/// The note's line and byte column are inside `text`, at a '<'.
inline void require_located(std::string_view text, const Note& note) {
    if (note.line == 0) return;
    std::size_t start = 0;
    for (std::uint64_t line = 1; line < note.line; ++line) {
        start = text.find('\n', start);
        require(start != std::string_view::npos, "a located note past the text's last line");
        ++start;
    }
    const std::size_t end = std::min(text.find('\n', start), text.size());
    require(note.column >= 1 && note.column <= end - start + 1, "a located note past its line's end");
    require(text.substr(start + note.column - 1, 1) == "<", "a located note not at a '<'");
}

inline constexpr std::uint64_t k_max_shapes = 64;

inline void check_prepare(std::string_view text) {
    Morphs morphs;
    const bool ok = morphs.prepare(text, k_max_shapes);
    bool any_error = false;
    for (const Note& note : morphs.notes()) {
        require_located(text, note);
        any_error = any_error || note.error;
    }
    require(ok || any_error, "a refused text without an error note");
    if (ok && !morphs.rewritten().empty()) {
        Morphs again;
        require(again.prepare(morphs.rewritten(), k_max_shapes), "the rewritten text is refused");
        require(again.rewritten().empty(), "the rewritten text still has a morph controller");
    }
}

}  // namespace mmm::collada_morph::fuzz
