#pragma once
// Little-endian fields of the binary model formats (MD2, MD3) and the checks their readers make
// before reading them: counts in a range, offsets and arrays inside the file, names ending in a
// NUL. Each failed check records one error naming the byte offset of the field at fault,
// `FILE: error: byte 40: num_frames 70000 is not in 1..1024 [malformed-statement]`.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "mmm/core/diagnostics.hpp"
#include "mmm/core/file_io.hpp"

namespace mmm::loaders::detail {

inline std::uint32_t load_u32(std::string_view b, std::size_t at) {
    const auto byte = [&](std::size_t i) { return std::uint32_t(static_cast<unsigned char>(b[at + i])); };
    return byte(0) | byte(1) << 8 | byte(2) << 16 | byte(3) << 24;
}
inline std::int32_t load_i32(std::string_view b, std::size_t at) { return static_cast<std::int32_t>(load_u32(b, at)); }
inline std::uint16_t load_u16(std::string_view b, std::size_t at) {
    return static_cast<std::uint16_t>(static_cast<unsigned char>(b[at]) | static_cast<unsigned char>(b[at + 1]) << 8);
}
inline std::int16_t load_i16(std::string_view b, std::size_t at) { return static_cast<std::int16_t>(load_u16(b, at)); }
// __builtin_bit_cast: the builtin behind std::bit_cast, which emscripten 3.1.6's library lacks.
inline float load_f32(std::string_view b, std::size_t at) { return __builtin_bit_cast(float, load_u32(b, at)); }

/// The NUL-terminated name in the `size` bytes at `at` (checked by BinaryChecks::name_ends).
inline std::string name_at(std::string_view bytes, std::size_t at, std::size_t size) {
    const std::string_view field = bytes.substr(at, size);
    return std::string(field.substr(0, field.find('\0')));
}

/// The checks, over one file's bytes; the first failure is recorded and every check returns
/// false from then on only through its own result (callers chain them with &&).
class BinaryChecks {
public:
    BinaryChecks(std::string_view bytes, const std::string& file, std::vector<core::Diagnostic>& diagnostics)
        : bytes_(bytes), file_(file), diagnostics_(diagnostics) {}

    bool fail(core::DiagCode code, std::size_t at, const std::string& message) {
        diagnostics_.push_back(core::Diagnostic{core::Severity::error, code, core::SourceLoc{file_, 0, 0},
                                                "byte " + std::to_string(at) + ": " + message});
        return false;
    }
    std::string file_size() const { return "the file has " + std::to_string(bytes_.size()) + " bytes"; }

    /// The int32 at `at` in `min`..`max`, else an error naming the field.
    bool count(std::size_t at, const char* name, std::int64_t min, std::int64_t max, std::size_t& out) {
        const std::int64_t v = load_i32(bytes_, at);
        if (v < min || v > max)
            return fail(core::DiagCode::malformed_statement, at,
                        std::string(name) + " " + std::to_string(v) + " is not in " + std::to_string(min) + ".." +
                            std::to_string(max));
        out = static_cast<std::size_t>(v);
        return true;
    }

    /// The int32 at `at` plus `base` (the start of the record it is relative to) inside the file.
    bool offset(std::size_t at, const char* name, std::size_t& out, std::size_t base = 0) {
        const std::int64_t v = load_i32(bytes_, at);
        if (v < 0 || static_cast<std::uint64_t>(v) + base > bytes_.size())
            return fail(core::DiagCode::malformed_statement, at,
                        std::string(name) + " " + std::to_string(v) + " is outside the file (" + file_size() + ")");
        out = base + static_cast<std::size_t>(v);
        return true;
    }

    /// `n` records of `size` bytes from `start` must end inside the file (n < 2^31, size < 2^31).
    bool section(std::size_t count_at, const char* count_name, std::size_t n, const char* what, std::size_t size,
                 std::size_t start) {
        const std::uint64_t end = std::uint64_t{start} + std::uint64_t{n} * size;
        if (end <= bytes_.size()) return true;
        return fail(core::DiagCode::malformed_statement, count_at,
                    std::string(count_name) + " " + std::to_string(n) + " exceeds the file (" + std::to_string(n) + " " +
                        what + " of " + std::to_string(size) + " bytes from byte " + std::to_string(start) +
                        " end at byte " + std::to_string(end) + ", " + file_size() + ")");
    }

    bool name_ends(std::size_t at, std::size_t size, const std::string& what) {
        if (std::memchr(bytes_.data() + at, 0, size) != nullptr) return true;
        return fail(core::DiagCode::malformed_statement, at, what + " has no NUL within its " + std::to_string(size) + " bytes");
    }

protected:
    std::string_view bytes_;

private:
    const std::string& file_;
    std::vector<core::Diagnostic>& diagnostics_;
};

/// A model's frames x `per_frame` (vertices or triangles) within `limit`, else a too-large error
/// at the num_frames field (`frames_at`).
inline bool frames_fit(std::size_t frames_at, std::size_t frames, std::size_t per_frame, const char* what, std::uint64_t limit,
                       const std::string& file, std::vector<core::Diagnostic>& diagnostics) {
    const std::uint64_t output = std::uint64_t{frames} * per_frame;
    if (output <= limit) return true;
    diagnostics.push_back(core::Diagnostic{core::Severity::error, core::DiagCode::too_large, core::SourceLoc{file, 0, 0},
                                           "byte " + std::to_string(frames_at) + ": num_frames " + std::to_string(frames) +
                                               " x " + std::to_string(per_frame) + " " + what + " per frame = " +
                                               std::to_string(output) + " " + what + ", over the reader's limit of " +
                                               std::to_string(limit)});
    return false;
}

/// The error of a model file that could not be read whole (core::read_whole_file's status).
inline core::Diagnostic read_failure(const std::string& file, core::ReadStatus status, const std::string& message) {
    return core::Diagnostic{core::Severity::error,
                            status == core::ReadStatus::too_large ? core::DiagCode::too_large : core::DiagCode::file_unreadable,
                            core::SourceLoc{file, 0, 0}, message};
}

}  // namespace mmm::loaders::detail
