#pragma once
// Memory: the sizes flags give ("512M"), the address-space cap of --max-memory, and what an
// out-of-memory message says a render needs.
#include <cstdint>
#include <string>
#include <string_view>

namespace mmm::cli {

/// "512M", "4G", "1048576" → bytes (K, M, G, T are powers of 1024).
bool parse_memory_size(std::string_view text, std::uint64_t& bytes, std::string& error);
/// Sets the soft RLIMIT_AS of this process to `bytes`: allocations beyond it fail (std::bad_alloc,
/// reported as "out of memory") instead of the machine swapping.
bool apply_memory_limit(std::uint64_t bytes, std::string& error);

/// Peak memory of `mmm render` per output pixel, beyond the meshes and textures, for the
/// out-of-memory message: an estimate with a margin. The measured peak is 32 B: the colour
/// buffer (16 B) and the float image the writer takes (16 B) while the image is copied; depth
/// (4 B) is freed first and the PNG/EXR encoders add only rows and the compressed bytes
/// (docs/commands.md, "Memory").
constexpr std::int64_t k_peak_bytes_per_pixel = 36;
/// The same for a PNG, which is streamed to its encoder band by band (scene::render_to_file):
/// the compressed file, up to twice its size while its buffer grows (a render compresses to
/// below a byte a pixel), plus a few bands.
constexpr std::int64_t k_streamed_png_bytes_per_pixel = 2;
/// "out of memory while rendering 8192x8192 (the image buffers alone need about 2304 MiB)".
std::string out_of_memory_message(const char* doing, int width, int height,
                                  std::int64_t bytes_per_pixel = k_peak_bytes_per_pixel);

}  // namespace mmm::cli
