#pragma once
// The reply of mmm-assimp-read (the process that runs assimp, mmm_assimp_read.cpp) to
// mmm::loaders: the flat scene of mmm_assimp.h as length-prefixed bytes on a pipe. One
// description of the fields (`transfer` in assimp_wire.cpp) drives both directions, so the writer
// and the reader cannot disagree on the layout.
//
// The reader treats the bytes as untrusted: every count is checked against the limits before
// anything is allocated for it (and an array's storage grows with the bytes that arrive, so a
// reply that claims much and sends little costs little), every index against the counts;
// truncated, oversized or inconsistent bytes are an error that names the field, never a crash.
//
// Layout, in the byte order of the machine (both ends are one build on one machine):
//   opening  "mmmA", u32 version, text importer     (sent before assimp reads, so that a reader
//                                                    that dies has still named its importer)
//   scene    the fields of mmm_assimp_scene in transfer's order, then "end."
//   integer  u64;  float  4 bytes;  text  u64 length, then the bytes (no NUL)
//   array    u8 present (0 or 1; 1 for a required array), then count × components values
//   records  (materials, shapes, notes) their fields, one record after the other
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "mmm_assimp.h"

namespace mmm::assimp_wire {

/// Bumped whenever the layout changes; mmm passes it to the reader, which refuses another.
inline constexpr std::uint32_t k_version = 2;
/// mmm-assimp-read's exit status when its arguments are wrong (e.g. another version of mmm's).
inline constexpr int k_exit_usage = 2;
/// mmm-assimp-read's exit status when an allocation failed: its address-space cap was reached.
inline constexpr int k_exit_out_of_memory = 3;
/// ... when its reply could not be written (mmm closed the pipe).
inline constexpr int k_exit_write_failed = 4;
/// The longest text accepted: a name, a path, assimp's message.
inline constexpr std::uint64_t k_max_text_bytes = std::uint64_t{1} << 16;
/// The most blend shapes accepted, as the module's own bound.
inline constexpr std::uint64_t k_max_shapes = 65536;
/// The most notes accepted (the module writes at most 32).
inline constexpr std::uint64_t k_max_notes = 64;

/// Where the writer puts bytes; write returns false when they could not all be written.
class Sink {
public:
    virtual ~Sink() = default;
    virtual bool write(const void* data, std::size_t size) = 0;
};

/// Where the reader takes bytes: read returns false when fewer than `size` arrive; at_end is
/// true when no byte is left.
class Source {
public:
    virtual ~Source() = default;
    virtual bool read(void* data, std::size_t size) = 0;
    virtual bool at_end() = 0;
};

class StringSink final : public Sink {
public:
    std::string bytes;
    bool write(const void* data, std::size_t size) override;
};

class StringSource final : public Source {
public:
    explicit StringSource(std::string_view bytes) : rest_(bytes) {}
    bool read(void* data, std::size_t size) override;
    bool at_end() override { return rest_.empty(); }

private:
    std::string_view rest_;
};

bool write_opening(Sink& sink, const char* importer);
/// False when the sink failed, or the scene lacks a required array it counts entries of.
bool write_scene(Sink& sink, const mmm_assimp_scene& scene);

/// What a reply may hold: the bounds mmm gave the reader (mmm_assimp_limits).
struct Bounds {
    std::uint64_t max_vertices = 0;
    std::uint64_t max_triangles = 0;
    std::uint64_t max_materials = 0;
};

/// A scene read from the wire and the storage its pointers point into. Neither copied nor moved,
/// since the pointers point into it.
struct Reply {
    std::string importer;  ///< from the opening
    mmm_assimp_scene scene{};
    std::deque<std::string> texts;
    std::deque<std::vector<float>> float_arrays;
    std::deque<std::vector<std::uint32_t>> uint_arrays;
    std::deque<std::vector<std::int32_t>> int_arrays;
    std::vector<mmm_assimp_material> materials;
    std::vector<mmm_assimp_shape> shapes;
    std::vector<mmm_assimp_note> notes;

    Reply() = default;
    Reply(const Reply&) = delete;
    Reply& operator=(const Reply&) = delete;
};

enum class ReadStatus {
    ok,
    truncated,   ///< the bytes ended inside a field
    malformed,   ///< a field that no writer writes: bad magic, flag, index, status; bytes after the end
    over_limit,  ///< a count above the bounds (or more than this process can allocate)
};

struct ReadResult {
    ReadStatus status = ReadStatus::ok;
    std::string why;  ///< which field, and what was wrong with it; "" when ok
    bool ok() const { return status == ReadStatus::ok; }
};

/// Reads the opening into reply.importer.
[[nodiscard]] ReadResult read_opening(Source& source, Reply& reply);
/// Reads the scene into reply.scene, checks it (indices within the vertices, materials within
/// the materials, status and flags of their values) and that nothing follows it.
[[nodiscard]] ReadResult read_scene(Source& source, const Bounds& bounds, Reply& reply);

}  // namespace mmm::assimp_wire
