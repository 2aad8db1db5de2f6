// bench_png OUT_DIR PNG...: encodes each PNG's pixels (decoded by imageio) with the PNG writers
// mmm has and the alternatives they were chosen against, and prints one line per file and method:
//
//   NAME WIDTH HEIGHT METHOD BYTES SECONDS CPU_SECONDS MB
//
// SECONDS is the best wall time of 7 encodes, CPU_SECONDS the best CPU time of the process (all
// its threads), MB the image's 8-bit RGBA samples in millions of bytes.
// Methods (every one starts from the 8-bit RGBA rows a render hands over):
//   libpng-L2-sub          libpng + zlib row by row, level 2, SUB (mmm's writer before the bands)
//   mmm-1t, mmm-2t         encode_png: the banded writer on 1 and 2 threads (what mmm writes)
//   stream-1t, stream-2t   PngRowWriter fed 64-row bands, as scene::render_to_file does, with 1
//                          and 2 compressing threads (into memory: no file)
//   zlib-LN-FILTER[-rle]   the whole image filtered then one zlib deflate, level N, Z_FILTERED (the
//                          strategy libpng gives filtered rows; Z_DEFAULT_STRATEGY for none), or
//                          Z_RLE (distance-1 matches only, the cheap strategy of zlib-ng's fast levels)
//   libdeflate-LN-FILTER   the whole filtered image, one libdeflate_zlib_compress (libdeflate has no
//                          streaming interface), when bench_png was built with libdeflate
// The file mmm writes (mmm-2t) goes to OUT_DIR for OpenImageIO's idiff; every method's output is
// decoded by libpng here and must give the same pixels, and PngRowWriter's must be encode_png's
// bytes. Driven by tools/bench/png.sh.
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#if MMM_BENCH_LIBDEFLATE
#include <libdeflate.h>
#endif

#include "codecs.hpp"
#include "mmm/imageio/imageio.hpp"

namespace {

using namespace mmm::imageio::detail;
using Bytes = std::vector<std::uint8_t>;

enum class Filter { none = 0, sub = 1, up = 2, paeth = 4 };
const char* filter_name(Filter f) {
    switch (f) {
        case Filter::none: return "none";
        case Filter::sub: return "sub";
        case Filter::up: return "up";
        case Filter::paeth: return "paeth";
    }
    return "?";
}

std::uint8_t paeth(int a, int b, int c) {
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(a);
    return static_cast<std::uint8_t>(pb <= pc ? b : c);
}

/// The PNG scanlines of 8-bit RGBA rows: a filter byte, then the filtered row (the PNG
/// specification, "Filtering").
void filter_rows(const Bytes& rgba8, int width, int height, Filter f, Bytes& out) {
    const std::size_t n = std::size_t(width) * 4;
    out.resize((n + 1) * std::size_t(height));
    std::uint8_t* d = out.data();
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = rgba8.data() + std::size_t(y) * n;
        const std::uint8_t* up = y > 0 ? row - n : nullptr;
        *d++ = static_cast<std::uint8_t>(f);
        for (std::size_t i = 0; i < n; ++i) {
            const int a = i >= 4 ? row[i - 4] : 0, b = up ? up[i] : 0, c = (up && i >= 4) ? up[i - 4] : 0;
            const int pred = f == Filter::none ? 0 : f == Filter::sub ? a : f == Filter::up ? b : paeth(a, b, c);
            d[i] = static_cast<std::uint8_t>(row[i] - pred);
        }
        d += n;
    }
}

void put_u32(std::string& out, std::uint32_t v) {
    const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    out.append(b, 4);
}

void append_chunk(std::string& out, const char* type, const std::uint8_t* data, std::size_t size) {
    put_u32(out, static_cast<std::uint32_t>(size));
    const std::size_t start = out.size();
    out.append(type, 4);
    out.append(reinterpret_cast<const char*>(data), size);
    put_u32(out, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(out.data() + start), static_cast<uInt>(size + 4))));
}

/// A whole PNG around one zlib stream of scanlines.
std::string png_file(int width, int height, const std::uint8_t* zlib_stream, std::size_t size) {
    std::string png("\x89PNG\r\n\x1a\n", 8);
    std::string ihdr;
    put_u32(ihdr, static_cast<std::uint32_t>(width));
    put_u32(ihdr, static_cast<std::uint32_t>(height));
    ihdr.append("\x08\x06\x00\x00\x00", 5);
    append_chunk(png, "IHDR", reinterpret_cast<const std::uint8_t*>(ihdr.data()), ihdr.size());
    append_chunk(png, "IDAT", zlib_stream, size);
    append_chunk(png, "IEND", nullptr, 0);
    return png;
}

std::string zlib_png(const Bytes& rgba8, int width, int height, int level, Filter f, bool rle) {
    Bytes rows, out;
    filter_rows(rgba8, width, height, f, rows);
    z_stream z{};
    const int strategy = rle ? Z_RLE : f == Filter::none ? Z_DEFAULT_STRATEGY : Z_FILTERED;
    if (deflateInit2(&z, level, Z_DEFLATED, 15, 8, strategy) != Z_OK) return {};
    out.resize(deflateBound(&z, static_cast<uLong>(rows.size())));
    z.next_in = rows.data();
    z.avail_in = static_cast<uInt>(rows.size());
    z.next_out = out.data();
    z.avail_out = static_cast<uInt>(out.size());
    const int status = deflate(&z, Z_FINISH);
    const std::size_t size = out.size() - z.avail_out;
    deflateEnd(&z);
    if (status != Z_STREAM_END) return {};
    return png_file(width, height, out.data(), size);
}

#if MMM_BENCH_LIBDEFLATE
std::string libdeflate_png(const Bytes& rgba8, int width, int height, int level, Filter f) {
    Bytes rows, out;
    filter_rows(rgba8, width, height, f, rows);
    libdeflate_compressor* c = libdeflate_alloc_compressor(level);
    if (c == nullptr) return {};
    out.resize(libdeflate_zlib_compress_bound(c, rows.size()));
    const std::size_t size = libdeflate_zlib_compress(c, rows.data(), rows.size(), out.data(), out.size());
    libdeflate_free_compressor(c);
    if (size == 0) return {};
    return png_file(width, height, out.data(), size);
}
#endif

/// PngRowWriter fed 64-row bands (render_to_file's way) into `path`: the bytes written.
std::size_t stream_rows(const std::filesystem::path& path, const Bytes& rgba8, int width, int height, int threads) {
    mmm::imageio::PngRowWriter writer(path, width, height, -1, {}, threads);
    for (int y = 0; y < height; y += 64)
        if (!writer.add_rows(rgba8.data() + std::size_t(y) * std::size_t(width) * 4, std::min(64, height - y))) return 0;
    return writer.finish().empty() ? writer.encoded_bytes() : 0;
}

/// The same into a file (durable, fsynced: timed into /dev/null instead), read back.
std::string streamed_png(const std::filesystem::path& dir, const Bytes& rgba8, int width, int height, int threads) {
    const std::filesystem::path path = dir / "stream.png";
    if (stream_rows(path, rgba8, width, height, threads) == 0) return {};
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

struct Timed {
    std::string png;
    double seconds = 1e30;  ///< wall
    double cpu = 1e30;      ///< the process's CPU time, every thread's
};

/// The best wall and the best CPU time of 7 encodes. On a loaded machine the wall time of a
/// single-threaded encoder counts the time others had its core; its CPU time does not.
Timed best_of_7(const std::function<std::string()>& encode) {
    Timed t;
    for (int run = 0; run < 7; ++run) {
        const double cpu0 = process_cpu_seconds();
        const auto start = std::chrono::steady_clock::now();
        std::string png = encode();
        const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
        t.cpu = std::min(t.cpu, process_cpu_seconds() - cpu0);
        t.seconds = std::min(t.seconds, took.count());
        t.png = std::move(png);
    }
    return t;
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
        const int w = image.width, h = image.height;
        Bytes rgba8(image.rgba.size());
        for (std::size_t k = 0; k < rgba8.size(); ++k) rgba8[k] = to_unorm8(image.rgba[k]);
        const double mb = double(w) * h * 4 / 1e6;
        const std::string name = std::filesystem::path(argv[i]).parent_path().filename().string() + ".png";
        // `file`, when given, makes the PNG that is checked; the timed `encode` then only has to
        // return something non-empty.
        const auto report = [&](const std::string& method, const std::function<std::string()>& encode,
                                const std::function<std::string()>& make_file = {}) {
            Timed t = best_of_7(encode);
            if (make_file && !t.png.empty()) t.png = make_file();
            if (t.png.empty()) {
                std::fprintf(stderr, "bench_png: %s: %s failed\n", name.c_str(), method.c_str());
                std::exit(1);
            }
            DecodedImage back;
            if (decode_png(t.png, std::uint64_t{1} << 28, back).status != DecodeStatus::ok || back.image.rgba != image.rgba) {
                std::fprintf(stderr, "bench_png: %s: %s does not read back to the same pixels\n", name.c_str(), method.c_str());
                std::exit(1);
            }
            std::printf("%s %d %d %s %zu %.6f %.6f %.3f\n", name.c_str(), w, h, method.c_str(), t.png.size(), t.seconds, t.cpu, mb);
            return t.png;
        };
        const mmm::core::Image from8 = [&] {
            mmm::core::Image copy;
            copy.width = w;
            copy.height = h;
            copy.rgba.resize(rgba8.size());
            for (std::size_t k = 0; k < rgba8.size(); ++k) copy.rgba[k] = float(rgba8[k]) / 255.0f;
            return copy;
        }();
        report("libpng-L2-sub", [&] { std::string b; return encode_png_libpng(from8, 2, b).empty() ? b : std::string(); });
        report("mmm-1t", [&] { std::string b; return encode_png_bands(from8, k_default_png_level, 1, b).empty() ? b : std::string(); });
        const std::string mine = report("mmm-2t", [&] {
            std::string b;
            return encode_png_bands(from8, k_default_png_level, 2, b).empty() ? b : std::string();
        });
        std::ofstream(out_dir / name, std::ios::binary).write(mine.data(), static_cast<std::streamsize>(mine.size()));
        for (int threads : {1, 2}) {
            const std::string streamed = report(
                "stream-" + std::to_string(threads) + "t",
                [&] { return stream_rows("/dev/null", rgba8, w, h, threads) != 0 ? std::string("ok") : std::string(); },
                [&] { return streamed_png(out_dir, rgba8, w, h, threads); });
            if (streamed != mine) {
                std::fprintf(stderr, "bench_png: %s: PngRowWriter on %d threads wrote other bytes than encode_png\n", name.c_str(), threads);
                return 1;
            }
        }
        for (int level = 1; level <= 3; ++level)
            for (Filter f : {Filter::none, Filter::sub, Filter::up, Filter::paeth})
                report("zlib-L" + std::to_string(level) + "-" + filter_name(f), [&] { return zlib_png(rgba8, w, h, level, f, false); });
        for (Filter f : {Filter::sub, Filter::up})
            report(std::string("zlib-L1-") + filter_name(f) + "-rle", [&] { return zlib_png(rgba8, w, h, 1, f, true); });
#if MMM_BENCH_LIBDEFLATE
        for (int level = 1; level <= 6; ++level)
            report("libdeflate-L" + std::to_string(level) + "-sub", [&] { return libdeflate_png(rgba8, w, h, level, Filter::sub); });
        for (Filter f : {Filter::none, Filter::up, Filter::paeth})
            report(std::string("libdeflate-L1-") + filter_name(f), [&] { return libdeflate_png(rgba8, w, h, 1, f); });
#endif
    }
    std::filesystem::remove(out_dir / "stream.png");
    return 0;
}
