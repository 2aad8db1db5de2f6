// Memory sizes, the address-space cap of --max-memory and the out-of-memory message
// (memory_limit.hpp).
#include "memory_limit.hpp"

#include <sys/resource.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>

namespace mmm::cli {

bool parse_memory_size(std::string_view text, std::uint64_t& bytes, std::string& error) {
    std::uint64_t value = 0;
    const char* end = text.data() + text.size();
    const auto [p, ec] = std::from_chars(text.data(), end, value);
    int shift = 0;
    if (ec == std::errc() && p + 1 == end) {
        const std::string_view units = "KMGT";
        const std::size_t unit = units.find(static_cast<char>(std::toupper(static_cast<unsigned char>(*p))));
        shift = unit == std::string_view::npos ? -1 : 10 * (static_cast<int>(unit) + 1);
    }
    const bool ok = ec == std::errc() && (p == end || shift > 0) && value > 0 && value <= (std::uint64_t{1} << (50 - shift));
    if (!ok) {
        error = "expected a size such as 512M or 4G (K, M, G, T: powers of 1024; no unit: bytes), at most 1024T, got '" +
                std::string(text) + "'";
        return false;
    }
    bytes = value << shift;
    return true;
}

bool apply_memory_limit(std::uint64_t bytes, std::string& error) {
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) != 0) limit.rlim_max = RLIM_INFINITY;
    if (limit.rlim_max != RLIM_INFINITY && bytes > limit.rlim_max) {
        error = "above the hard limit of " + std::to_string(limit.rlim_max >> 20) + " MiB";
        return false;
    }
    limit.rlim_cur = bytes;
    if (setrlimit(RLIMIT_AS, &limit) != 0) {
        error = std::string("cannot set the limit: ") + std::strerror(errno);
        return false;
    }
    return true;
}

std::string out_of_memory_message(const char* doing, int width, int height, std::int64_t bytes_per_pixel) {
    const std::int64_t mib = (std::int64_t{width} * height * bytes_per_pixel + (1 << 20) - 1) >> 20;
    return "out of memory while " + std::string(doing) + " " + std::to_string(width) + "x" + std::to_string(height) +
           " (the image buffers alone need about " + std::to_string(mib) + " MiB)";
}

}  // namespace mmm::cli
