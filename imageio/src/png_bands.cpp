// The PNG writer of the fast levels: row bands deflated in parallel as one zlib stream.
//
// Why: at the default level, deflate is most of the time a render spends writing its PNG, and
// zlib compresses on one thread. The image's rows are cut into bands of a fixed size that
// depends on the width alone (never on the thread count), each band is deflated on its own as a
// raw deflate stream that ends with a sync flush (an empty stored block: the stream is byte
// aligned and the next band's blocks can follow it, pigz's way), and the bands are joined behind
// one zlib header and ahead of the Adler-32 of all the scanlines (adler32_combine). The result is
// one valid zlib stream, and the same bytes whatever the number of threads: each band's bytes
// depend only on its own rows. A band does not see the 32 KiB window of the band before it,
// which costs a little ratio at each band's start (tools/bench/png-results.md).
#include <zlib.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "codecs.hpp"

namespace mmm::imageio::detail {

namespace {

/// The least scanline bytes per band (unless a row is longer): big enough that the window lost at
/// each band's start costs little, small enough that a 1024 x 1024 render has bands for two
/// threads.
constexpr std::size_t k_band_bytes = std::size_t{256} << 10;
/// The largest IDAT written; PNG allows 2^31 - 1.
constexpr std::size_t k_max_chunk = std::size_t{1} << 30;

struct Band {
    std::string deflated;
    std::uint32_t adler = 1;
    std::size_t raw_bytes = 0;
    bool ok = false;
};

void put_u32(std::string& out, std::uint32_t v) {
    const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
    out.append(b, 4);
}

void append_chunk(std::string& out, const char type[4], const char* data, std::size_t size) {
    put_u32(out, static_cast<std::uint32_t>(size));
    const std::size_t start = out.size();
    out.append(type, 4);
    out.append(data, size);
    const auto* crc_from = reinterpret_cast<const Bytef*>(out.data() + start);
    put_u32(out, static_cast<std::uint32_t>(crc32(0, crc_from, static_cast<uInt>(size + 4))));
}

/// Rows [first, first + count) as PNG scanlines: filter byte 1 (SUB, every row) then each byte
/// minus the one 4 bytes (one RGBA pixel) before it.
void sub_filtered_rows(const core::Image& image, int first, int count, std::vector<std::uint8_t>& out) {
    const std::size_t values = std::size_t(image.width) * 4;
    out.resize((values + 1) * std::size_t(count));
    std::uint8_t* dst = out.data();
    for (int y = first; y < first + count; ++y) {
        const float* src = image.rgba.data() + std::size_t(y) * values;
        *dst++ = 1;
        for (std::size_t i = 0; i < values; ++i) dst[i] = to_unorm8(src[i]);
        // Backwards, in place: dst[i - 4] is still the value when dst[i] is filtered.
        for (std::size_t i = values; i-- > 4;) dst[i] = static_cast<std::uint8_t>(dst[i] - dst[i - 4]);
        dst += values;
    }
}

/// One thread's deflate state and buffers, made once and reused for each band it takes: fresh
/// quarter-megabyte buffers per band would each be mapped, faulted in and zeroed anew, which
/// costs more than deflating the band.
class BandDeflater {
public:
    explicit BandDeflater(int level) {
        // Raw deflate (negative window bits), libpng's memory level and its strategy for filtered rows.
        ok_ = deflateInit2(&z_, level, Z_DEFLATED, -15, 8, Z_FILTERED) == Z_OK;
    }
    BandDeflater(const BandDeflater&) = delete;
    BandDeflater& operator=(const BandDeflater&) = delete;
    ~BandDeflater() {
        if (ok_) deflateEnd(&z_);
    }

    /// Deflates band `index` (rows_per_band rows from index * rows_per_band) as raw deflate
    /// ending in a sync flush, or, for the last band, in the final block.
    void run(const core::Image& image, int rows_per_band, std::size_t index, bool last, Band& band) {
        if (!ok_ || deflateReset(&z_) != Z_OK) return;
        const int first = static_cast<int>(index) * rows_per_band;
        sub_filtered_rows(image, first, std::min(rows_per_band, image.height - first), raw_);
        band.raw_bytes = raw_.size();
        band.adler = static_cast<std::uint32_t>(adler32(1, raw_.data(), static_cast<uInt>(raw_.size())));
        out_.resize(deflateBound(&z_, static_cast<uLong>(raw_.size())) + 16);
        z_.next_in = raw_.data();
        z_.avail_in = static_cast<uInt>(raw_.size());
        z_.next_out = out_.data();
        z_.avail_out = static_cast<uInt>(out_.size());
        const int status = deflate(&z_, last ? Z_FINISH : Z_SYNC_FLUSH);
        band.ok = (last ? status == Z_STREAM_END : status == Z_OK) && z_.avail_in == 0 && z_.avail_out > 0;
        band.deflated.assign(reinterpret_cast<const char*>(out_.data()), out_.size() - z_.avail_out);
    }

private:
    z_stream z_{};
    bool ok_ = false;
    std::vector<std::uint8_t> raw_, out_;
};

/// Runs work() on up to `threads` threads (this one included), each taking the next task of a
/// shared counter. A thread that cannot be started leaves its share to the others: the result is
/// the same.
template <class Work>
void run_workers(std::size_t tasks, int threads, Work work) {
    std::vector<std::thread> pool;
    const std::size_t helpers = std::min(tasks, static_cast<std::size_t>(std::max(threads, 1))) - 1;
    for (std::size_t t = 0; t < helpers; ++t) {
        try {
            pool.emplace_back(work);
        } catch (const std::system_error&) {
            break;
        }
    }
    work();
    for (std::thread& t : pool) t.join();
}

/// zlib's header for a 32 KiB window at `level` (FLEVEL as zlib writes it; FCHECK makes the
/// 16-bit value a multiple of 31).
std::array<char, 2> zlib_header(int level) {
    const unsigned cmf = 0x78;
    const unsigned flevel = level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3;
    unsigned flg = flevel << 6;
    flg += 31 - (cmf * 256 + flg) % 31;
    return {char(cmf), char(flg)};
}

}  // namespace

int png_band_rows(int width, int height) {
    const std::size_t row = std::size_t(width) * 4 + 1;
    const std::size_t rows = static_cast<std::size_t>(std::max(height, 1));
    const std::size_t bands = std::clamp<std::size_t>(row * rows / k_band_bytes, 1, rows);
    return static_cast<int>((rows + bands - 1) / bands);
}

std::string encode_png_bands(const core::Image& image, int level, int threads, std::string& bytes) {
    bytes.clear();
    const int rows_per_band = png_band_rows(image.width, image.height);
    const auto band_count = static_cast<std::size_t>((image.height + rows_per_band - 1) / rows_per_band);
    std::vector<Band> bands(band_count);
    std::atomic<std::size_t> next{0};
    run_workers(band_count, threads, [&] {
        try {
            BandDeflater deflater(level);
            for (std::size_t i = next.fetch_add(1); i < band_count; i = next.fetch_add(1))
                deflater.run(image, rows_per_band, i, i + 1 == band_count, bands[i]);
        } catch (const std::bad_alloc&) {
            // The bands this thread did not finish stay !ok: the encode fails as a whole.
        }
    });
    std::size_t total = 8 + 25 + 12 + 2 + 4;
    for (const Band& band : bands) {
        if (!band.ok) return "cannot encode PNG: zlib failed (out of memory?)";
        total += band.deflated.size() + 12 * (band.deflated.size() / k_max_chunk + 1);
    }
    bytes.reserve(total);
    bytes.append("\x89PNG\r\n\x1a\n", 8);
    std::string ihdr;
    put_u32(ihdr, static_cast<std::uint32_t>(image.width));
    put_u32(ihdr, static_cast<std::uint32_t>(image.height));
    ihdr.append("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, adaptive filtering, no interlace
    append_chunk(bytes, "IHDR", ihdr.data(), ihdr.size());
    // The zlib stream: header, the bands' deflate data, the Adler-32 of all the scanlines.
    std::uint32_t adler = 1;
    for (std::size_t i = 0; i < band_count; ++i) {
        std::string& data = bands[i].deflated;
        adler = i == 0 ? bands[i].adler
                       : static_cast<std::uint32_t>(adler32_combine(adler, bands[i].adler, static_cast<z_off_t>(bands[i].raw_bytes)));
        if (i == 0) {
            const std::array<char, 2> header = zlib_header(level);
            data.insert(data.begin(), header.begin(), header.end());
        }
        if (i + 1 == band_count) put_u32(data, adler);
        for (std::size_t at = 0; at < data.size(); at += k_max_chunk)
            append_chunk(bytes, "IDAT", data.data() + at, std::min(k_max_chunk, data.size() - at));
        std::string().swap(data);  // the file grows as the bands go
    }
    append_chunk(bytes, "IEND", nullptr, 0);
    return {};
}

}  // namespace mmm::imageio::detail
