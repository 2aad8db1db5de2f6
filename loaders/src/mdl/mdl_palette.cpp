// Quake I MDL palettes (mdl.hpp): Quake's 768-byte .lmp, or any image of 256 pixels. Apart from
// the reader so that the reader alone needs no image decoder (the fuzz target builds it alone).
#include <algorithm>
#include <cmath>

#include "io/binary_checks.hpp"
#include "mmm/core/file_io.hpp"
#include "mmm/imageio/imageio.hpp"
#include "mmm/loaders/mdl.hpp"

namespace mmm::loaders {

MdlPaletteResult read_mdl_palette(const std::filesystem::path& path, const core::Limits& limits) {
    MdlPaletteResult result;
    const auto error = [&](core::DiagCode code, std::string message) {
        result.diagnostics.push_back(
            core::Diagnostic{core::Severity::error, code, core::SourceLoc{path.string(), 0, 0}, std::move(message)});
        return result;
    };
    std::string extension = path.extension().string();
    for (char& c : extension) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    if (extension == ".lmp") {
        std::string bytes, message;
        const core::ReadStatus status = core::read_whole_file(path, limits.max_file_bytes, bytes, message);
        if (status != core::ReadStatus::ok) {
            result.diagnostics.push_back(detail::read_failure(path.string(), status, message));
            return result;
        }
        if (bytes.size() != 768)
            return error(core::DiagCode::malformed_statement,
                         "a palette .lmp has 768 bytes (256 x R, G, B); this one has " + std::to_string(bytes.size()));
        for (std::size_t i = 0; i < 768; ++i) result.palette[i / 3][i % 3] = static_cast<std::uint8_t>(bytes[i]);
        return result;
    }
    imageio::ImageResult image = imageio::read_image(path, limits);
    if (!image.ok()) {
        result.diagnostics = std::move(image.diagnostics);
        return result;
    }
    const std::int64_t pixels = std::int64_t{image.image.width} * image.image.height;
    if (pixels != 256)
        return error(core::DiagCode::malformed_statement,
                     "a palette image has 256 pixels (16 x 16, 256 x 1, ...); this one is " + std::to_string(image.image.width) +
                         " x " + std::to_string(image.image.height));
    for (std::size_t i = 0; i < 256; ++i)
        for (std::size_t k = 0; k < 3; ++k) {
            const float v = std::clamp(image.image.rgba[4 * i + k], 0.0f, 1.0f);
            result.palette[i][k] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
        }
    return result;
}

}  // namespace mmm::loaders
