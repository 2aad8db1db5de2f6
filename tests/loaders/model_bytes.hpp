#pragma once
// Little-endian bytes for the tests of the binary model readers (MD3, MDL): the fields a builder
// appends (md3_builder.hpp, mdl_builder.hpp), a file with one 32-bit field changed, and the one
// error a reader must give for a broken file.
#include <cstdint>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "mmm/core/diagnostics.hpp"

namespace mmm::test {

/// The low 32 bits of `v`, least significant byte first (negative values as two's complement).
inline void append_i32(std::string& b, std::int64_t v) {
    const auto u = static_cast<std::uint32_t>(v);
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((u >> (8 * i)) & 0xffu));
}

inline void append_u16(std::string& b, std::uint16_t v) {
    b.push_back(static_cast<char>(v & 0xffu));
    b.push_back(static_cast<char>(v >> 8));
}

inline void append_f32(std::string& b, float f) {
    std::uint32_t u = 0;
    std::memcpy(&u, &f, 4);
    append_i32(b, u);
}

/// A name field of `size` bytes: the name, then NULs.
inline void append_name(std::string& b, const std::string& name, std::size_t size) {
    std::string field = name;
    field.resize(size, '\0');
    b += field;
}

/// `bytes` with the 32-bit field at byte `at` set to `value`. Precondition: the field is inside.
inline std::string with_u32(std::string bytes, std::size_t at, std::uint32_t value) {
    for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((value >> (8 * i)) & 0xffu);
    return bytes;
}

/// The error of a reader's result for a broken file, formatted ("" when there is none). The
/// result must have failed and hold no frames.
template <class Result>
std::string the_error(const Result& r) {
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.model.frames.empty());
    return r.diagnostics.empty() ? "" : core::format_diagnostic(r.diagnostics.front());
}

}  // namespace mmm::test
