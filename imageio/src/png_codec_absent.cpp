// The PNG codec of a build without libpng (MMM_IMAGEIO_PNG=OFF): a PNG file is still recognised
// by its signature, so reading or writing one says why it cannot be done. Used by the legs of the
// determinism matrix whose targets Debian ships no libpng for (riscv64, WebAssembly): they still
// read the OBJ, MD2 and glTF files and decode PIC and PCX textures themselves, and the scenes
// with a PNG texture are named as not read.
#include <cstring>

#include "codecs.hpp"

namespace mmm::imageio::detail {

namespace {
constexpr const char* k_why = "this mmm was built without libpng (CMake option MMM_IMAGEIO_PNG)";
}

bool is_png(std::string_view bytes) {
    return bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0;
}

DecodeResult check_png_head(std::string_view, std::uint64_t, std::uint64_t) {
    return {DecodeStatus::unavailable, std::string("cannot read PNG: ") + k_why};
}

DecodeResult decode_png(std::string_view, std::uint64_t, DecodedImage& out) {
    out = {};
    return {DecodeStatus::unavailable, std::string("cannot read PNG: ") + k_why};
}

DecodeResult decode_png_8bit(std::string_view bytes, std::uint64_t max_pixels, DecodedImage& out) {
    return decode_png(bytes, max_pixels, out);
}

std::string encode_png(const core::Image&, int, std::string& bytes) {
    bytes.clear();
    return std::string("cannot write PNG: ") + k_why;
}

std::string encode_png_libpng(const core::Image& image, int level, std::string& bytes) {
    return encode_png(image, level, bytes);
}

int png_threads() { return 1; }

int png_band_rows(int, int) { return 1; }

std::string encode_png_bands(const core::Image& image, int level, int, std::string& bytes) {
    return encode_png(image, level, bytes);
}

}  // namespace mmm::imageio::detail

namespace mmm::imageio {

struct PngRowWriter::State {
    std::string error = std::string("cannot write PNG: ") + detail::k_why;
};

PngRowWriter::PngRowWriter(const std::filesystem::path&, int, int, int, const core::OutputOptions&, int)
    : state_(std::make_unique<State>()) {}
PngRowWriter::~PngRowWriter() = default;
bool PngRowWriter::add_rows(const std::uint8_t*, int) { return false; }
std::string PngRowWriter::finish() { return state_->error; }
const std::string& PngRowWriter::error() const { return state_->error; }
std::size_t PngRowWriter::encoded_bytes() const { return 0; }
std::size_t PngRowWriter::held_bytes() const { return 0; }

}  // namespace mmm::imageio
