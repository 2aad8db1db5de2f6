// The OpenEXR codec of a loaders build without OpenEXR (MMM_LOADERS_OPENEXR=OFF, for the cross
// builds of the determinism matrix, whose targets have no OpenEXR package): EXR files are still
// recognised, so reading one is a clear error instead of "unknown format".
#include "codecs.hpp"

namespace mmm::loaders::detail {

namespace {
constexpr const char* k_absent = "this build of mmm has no OpenEXR support (built with MMM_LOADERS_OPENEXR=OFF)";
}

bool is_exr(std::string_view bytes) { return bytes.size() >= 4 && bytes.substr(0, 4) == std::string_view("\x76\x2f\x31\x01", 4); }

DecodeResult decode_exr(std::string_view, std::uint64_t, DecodedImage&) { return {DecodeStatus::corrupt, k_absent}; }

std::string encode_exr(const Image&, bool, const float*, const std::string&, std::string&) { return k_absent; }

}  // namespace mmm::loaders::detail
