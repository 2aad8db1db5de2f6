// bench_png OUT_DIR PNG...: encodes each PNG's pixels (decoded by imageio) with today's two
// writers at the default level: libpng + zlib row by row (SUB filter), and the banded writer
// (imageio/src/png_bands.cpp) on 1 and 2 threads. Prints one line per file and writer: bytes and
// the best encode time of 5; writes the banded file to OUT_DIR (for OpenImageIO's idiff). Driven
// by tools/bench/png.sh.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "codecs.hpp"

namespace {

using namespace mmm::imageio::detail;

template <class Encode>
double best_seconds(Encode encode, std::string& bytes) {
    double best = 1e30;
    for (int run = 0; run < 5; ++run) {
        const auto start = std::chrono::steady_clock::now();
        const std::string error = encode(bytes);
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
        if (!error.empty()) {
            std::fprintf(stderr, "bench_png: %s\n", error.c_str());
            std::exit(1);
        }
        best = std::min(best, took.count());
    }
    return best;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fputs("usage: bench_png OUT_DIR PNG...\n", stderr);
        return 2;
    }
    const std::filesystem::path out_dir = argv[1];
    for (int i = 2; i < argc; ++i) {
        std::ifstream in(argv[i], std::ios::binary);
        const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        DecodedImage decoded;
        if (decode_png(file, std::uint64_t{1} << 28, decoded).status != DecodeStatus::ok) {
            std::fprintf(stderr, "bench_png: %s: cannot decode\n", argv[i]);
            return 1;
        }
        const mmm::core::Image& image = decoded.image;
        const double mb = double(image.width) * image.height * 4 / 1e6;  // 8-bit RGBA samples
        std::string bytes;
        const double zlib_s = best_seconds([&](std::string& b) { return encode_png_libpng(image, k_default_png_level, b); }, bytes);
        const std::size_t zlib_bytes = bytes.size();
        const double band1_s = best_seconds([&](std::string& b) { return encode_png_bands(image, k_default_png_level, 1, b); }, bytes);
        const double band2_s = best_seconds([&](std::string& b) { return encode_png_bands(image, k_default_png_level, 2, b); }, bytes);
        const std::filesystem::path name = std::filesystem::path(argv[i]).parent_path().filename().string() + ".png";
        std::ofstream(out_dir / name, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        std::printf("%s %d %d %.6f %zu %.6f %.6f %zu %.3f\n", name.string().c_str(), image.width, image.height, zlib_s,
                    zlib_bytes, band1_s, band2_s, bytes.size(), mb);
    }
    return 0;
}
