// The PNG writer of the fast levels: row bands deflated in parallel as one zlib stream.
//
// Why: at the default level, deflate is most of the time a render spends writing its PNG, and
// zlib compresses on one thread. The image's rows are cut into bands of a fixed size that
// depends on the image's size alone (never on the thread count), each band is deflated on its
// own as a raw deflate stream that ends with a sync flush (an empty stored block: the stream is
// byte aligned and the next band's blocks can follow it, pigz's way), and the bands are joined
// behind one zlib header and ahead of the Adler-32 of all the scanlines (adler32_combine). The
// result is one valid zlib stream, and the same bytes whatever the number of threads: each band's
// bytes depend only on its own rows. A band does not see the 32 KiB window of the band before
// it, which costs a little ratio at each band's start (tools/bench/png-results.md).
//
// Two drivers share the bands: encode_png_bands (a whole float image, write_image) and
// PngBandStream (8-bit rows as a render hands them over, PngRowWriter); they write one file.
#include <zlib.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <new>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "codecs.hpp"

namespace mmm::imageio::detail {

namespace {

/// The least scanline bytes per band (unless a row is longer): big enough that the window lost at
/// each band's start costs little, small enough that a 1024 x 1024 render has bands for two
/// threads (and its bands are the renderer's 64-row bands).
constexpr std::size_t k_band_bytes = std::size_t{256} << 10;
/// The largest IDAT written; PNG allows 2^31 - 1.
constexpr std::size_t k_max_chunk = std::size_t{1} << 30;
/// The file's bytes a stream holds before handing them to its sink: few write(2) calls.
constexpr std::size_t k_flush_bytes = std::size_t{256} << 10;

const char* const k_zlib_failed = "cannot encode PNG: zlib failed (out of memory?)";

/// One band: its scanlines (filter byte + filtered row, each row), then its deflated bytes.
struct Band {
    std::size_t index = 0;
    std::vector<std::uint8_t> scanlines;
    std::string deflated;
    std::size_t raw_bytes = 0;  ///< the scanlines' size, kept when they are freed
    std::uint32_t adler = 1;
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

/// One 8-bit RGBA row as a PNG scanline: filter byte 1 (SUB) then each byte minus the one 4 bytes
/// (one RGBA pixel) before it (the PNG specification, "Filter types").
void sub_filter_row(const std::uint8_t* row, std::size_t values, std::uint8_t* out) {
    *out++ = 1;
    for (std::size_t i = 0; i < std::min<std::size_t>(4, values); ++i) out[i] = row[i];
    for (std::size_t i = 4; i < values; ++i) out[i] = static_cast<std::uint8_t>(row[i] - row[i - 4]);
}

/// Float rows [first, first + count) of `image` as SUB scanlines.
void sub_filtered_rows(const core::Image& image, int first, int count, std::vector<std::uint8_t>& row8,
                       std::vector<std::uint8_t>& out) {
    const std::size_t values = std::size_t(image.width) * 4;
    row8.resize(values);
    out.resize((values + 1) * std::size_t(count));
    for (int y = 0; y < count; ++y) {
        const float* src = image.rgba.data() + std::size_t(first + y) * values;
        for (std::size_t i = 0; i < values; ++i) row8[i] = to_unorm8(src[i]);
        sub_filter_row(row8.data(), values, out.data() + std::size_t(y) * (values + 1));
    }
}

/// One thread's deflate state, made once and reused for each band it takes (deflateReset):
/// a fresh state per band would map, fault in and zero its quarter megabyte anew.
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

    /// Deflates the band's scanlines as raw deflate ending in a sync flush, or, for the last
    /// band, in the final block; sets band.ok.
    void run(bool last, Band& band) {
        band.ok = false;
        if (!ok_ || deflateReset(&z_) != Z_OK) return;
        const std::vector<std::uint8_t>& raw = band.scanlines;
        band.raw_bytes = raw.size();
        band.adler = static_cast<std::uint32_t>(adler32(1, raw.data(), static_cast<uInt>(raw.size())));
        band.deflated.resize(deflateBound(&z_, static_cast<uLong>(raw.size())) + 16);
        z_.next_in = const_cast<Bytef*>(raw.data());
        z_.avail_in = static_cast<uInt>(raw.size());
        z_.next_out = reinterpret_cast<Bytef*>(band.deflated.data());
        z_.avail_out = static_cast<uInt>(band.deflated.size());
        const int status = deflate(&z_, last ? Z_FINISH : Z_SYNC_FLUSH);
        band.ok = (last ? status == Z_STREAM_END : status == Z_OK) && z_.avail_in == 0 && z_.avail_out > 0;
        band.deflated.resize(band.deflated.size() - z_.avail_out);
    }

private:
    z_stream z_{};
    bool ok_ = false;
};

/// zlib's header for a 32 KiB window at `level` (FLEVEL as zlib writes it; FCHECK makes the
/// 16-bit value a multiple of 31).
std::array<char, 2> zlib_header(int level) {
    const unsigned cmf = 0x78;
    const unsigned flevel = level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3;
    unsigned flg = flevel << 6;
    flg += 31 - (cmf * 256 + flg) % 31;
    return {char(cmf), char(flg)};
}

/// The signature and IHDR of an 8-bit RGBA PNG.
void append_png_head(std::string& out, int width, int height) {
    out.append("\x89PNG\r\n\x1a\n", 8);
    std::string ihdr;
    put_u32(ihdr, static_cast<std::uint32_t>(width));
    put_u32(ihdr, static_cast<std::uint32_t>(height));
    ihdr.append("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, adaptive filtering, no interlace
    append_chunk(out, "IHDR", ihdr.data(), ihdr.size());
}

/// The joining, in band order: band 0 gets the zlib header, the last one the Adler-32 of all the
/// scanlines (`adler` carries it from band to band), and each band becomes IDAT chunks.
void append_band(std::string& out, Band& band, std::size_t count, int level, std::uint32_t& adler) {
    const std::size_t raw = band.raw_bytes;
    adler = band.index == 0 ? band.adler
                            : static_cast<std::uint32_t>(adler32_combine(adler, band.adler, static_cast<z_off_t>(raw)));
    std::string& data = band.deflated;
    if (band.index == 0) {
        const std::array<char, 2> header = zlib_header(level);
        data.insert(data.begin(), header.begin(), header.end());
    }
    if (band.index + 1 == count) put_u32(data, adler);
    for (std::size_t at = 0; at < data.size(); at += k_max_chunk)
        append_chunk(out, "IDAT", data.data() + at, std::min(k_max_chunk, data.size() - at));
}

std::size_t band_count(int height, int rows_per_band) {
    return static_cast<std::size_t>((std::max(height, 0) + rows_per_band - 1) / rows_per_band);
}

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

}  // namespace

int png_threads() {
    const unsigned cores = std::thread::hardware_concurrency();
    return static_cast<int>(std::clamp(cores, 1u, 4u));
}

int png_band_rows(int width, int height) {
    const std::size_t row = std::size_t(width) * 4 + 1;
    const std::size_t rows = static_cast<std::size_t>(std::max(height, 1));
    const std::size_t bands = std::clamp<std::size_t>(row * rows / k_band_bytes, 1, rows);
    return static_cast<int>((rows + bands - 1) / bands);
}

std::string encode_png_bands(const core::Image& image, int level, int threads, std::string& bytes) {
    bytes.clear();
    const int rows_per_band = png_band_rows(image.width, image.height);
    const std::size_t count = band_count(image.height, rows_per_band);
    std::vector<Band> bands(count);
    std::atomic<std::size_t> next{0};
    run_workers(count, threads, [&] {
        try {
            BandDeflater deflater(level);
            std::vector<std::uint8_t> row8;
            for (std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
                Band& band = bands[i];
                band.index = i;
                const int first = static_cast<int>(i) * rows_per_band;
                sub_filtered_rows(image, first, std::min(rows_per_band, image.height - first), row8, band.scanlines);
                deflater.run(i + 1 == count, band);
                std::vector<std::uint8_t>().swap(band.scanlines);
            }
        } catch (const std::bad_alloc&) {
            // The bands this thread did not finish stay !ok: the encode fails as a whole.
        }
    });
    std::size_t total = 8 + 25 + 12 + 2 + 4;
    for (const Band& band : bands) {
        if (!band.ok) return k_zlib_failed;
        total += band.deflated.size() + 12 * (band.deflated.size() / k_max_chunk + 1);
    }
    bytes.reserve(total);
    append_png_head(bytes, image.width, image.height);
    std::uint32_t adler = 1;
    for (std::size_t i = 0; i < count; ++i) {
        append_band(bytes, bands[i], count, level, adler);
        bands[i] = Band{};  // the file grows as the bands go
    }
    append_chunk(bytes, "IEND", nullptr, 0);
    return {};
}

// PngBandStream: the caller fills bands row by row; a full band waits in `todo` for a deflater
// (a helper thread, or the caller when more bands wait than there are helpers); a deflated band
// waits in `deflated` until every band before it has gone to the sink. Whoever finishes the band
// that is next in order becomes the writer (`writing`) and hands over every band that is ready.
struct PngBandStream::Shared {
    int width = 0, height = 0, level = 0;
    int rows_per_band = 1;
    std::size_t bands = 0;
    std::size_t row_values = 0;  ///< width × 4
    Sink sink;

    // The caller's alone.
    std::unique_ptr<Band> filling;
    int filled_rows = 0;
    std::size_t next_band = 0;  ///< the index the next band to fill gets
    std::unique_ptr<BandDeflater> own_deflater;

    std::mutex mutex;
    std::condition_variable work;  ///< helpers: a band to deflate, or stop
    std::condition_variable done;  ///< the caller: a band went to the sink, or failed
    std::deque<std::unique_ptr<Band>> todo;
    std::vector<std::unique_ptr<Band>> deflated;  ///< out of order, few
    std::vector<std::unique_ptr<Band>> spare;     ///< buffers to fill again
    std::size_t next_written = 0;
    bool writing = false;
    bool stopping = false;
    std::string error;
    bool zlib_error = false;
    std::atomic<std::size_t> encoded{0};  ///< handed to the sink or held
    std::atomic<std::size_t> held{0};
    std::vector<std::thread> helpers;

    // Written only by the thread that is `writing`.
    std::string out;
    std::uint32_t adler = 1;

    int rows_of(std::size_t band) const {
        return std::min(rows_per_band, height - static_cast<int>(band) * rows_per_band);
    }

    std::unique_ptr<Band> take_spare() {
        std::unique_ptr<Band> band;
        {
            const std::lock_guard lock(mutex);
            if (!spare.empty()) {
                band = std::move(spare.back());
                spare.pop_back();
            }
        }
        return band ? std::move(band) : std::make_unique<Band>();
    }

    void fail(std::unique_lock<std::mutex>&, std::string what, bool zlib) {
        if (!error.empty()) return;
        error = std::move(what);
        zlib_error = zlib;
        done.notify_all();
    }

    /// Deflates `band` (on the calling thread) and passes it on.
    void deflate_band(BandDeflater* deflater, std::unique_ptr<Band> band) {
        bool ok = false;
        try {
            if (deflater != nullptr) {
                deflater->run(band->index + 1 == bands, *band);
                ok = band->ok;
            }
        } catch (const std::bad_alloc&) {
        }
        std::unique_lock lock(mutex);
        if (!ok) return fail(lock, k_zlib_failed, true);
        deflated.push_back(std::move(band));
        if (writing) return;  // that thread will find this band
        writing = true;
        write_ready(lock);
        writing = false;
        done.notify_all();
    }

    /// Hands every band that is next in order to the sink (the lock is released while it writes).
    void write_ready(std::unique_lock<std::mutex>& lock) {
        for (;;) {
            if (!error.empty()) return;
            const auto next = std::find_if(deflated.begin(), deflated.end(), [&](const auto& b) { return b->index == next_written; });
            if (next == deflated.end()) return;
            std::unique_ptr<Band> band = std::move(*next);
            deflated.erase(next);
            lock.unlock();
            std::string failed;
            try {
                append_band(out, *band, bands, level, adler);
                if (band->index + 1 == bands) append_chunk(out, "IEND", nullptr, 0);
                failed = flush(band->index + 1 == bands);
            } catch (const std::bad_alloc&) {
                failed = k_zlib_failed;
            }
            band->deflated.clear();
            lock.lock();
            if (!failed.empty()) return fail(lock, failed, failed == k_zlib_failed);
            spare.push_back(std::move(band));
            ++next_written;
        }
    }

    /// The held bytes to the sink once there are enough of them (or at the end).
    std::string flush(bool end) {
        encoded = encoded_before_out + out.size();
        held = out.size();
        if (out.empty() || (!end && out.size() < k_flush_bytes)) return {};
        std::string failed = sink(out);
        encoded_before_out += out.size();
        out.clear();
        held = 0;
        return failed;
    }
    std::size_t encoded_before_out = 0;  // the writer's

    void helper() {
        BandDeflater deflater(level);
        std::unique_lock lock(mutex);
        for (;;) {
            work.wait(lock, [&] { return stopping || !todo.empty(); });
            if (stopping) return;
            std::unique_ptr<Band> band = std::move(todo.front());
            todo.pop_front();
            lock.unlock();
            deflate_band(&deflater, std::move(band));
            lock.lock();
        }
    }

    BandDeflater* caller_deflater() {
        try {
            if (!own_deflater) own_deflater = std::make_unique<BandDeflater>(level);
        } catch (const std::bad_alloc&) {
            return nullptr;
        }
        return own_deflater.get();
    }

    /// A full band: to a helper, or deflated here when no helper is free for it.
    void submit(std::unique_ptr<Band> band) {
        std::unique_lock lock(mutex);
        todo.push_back(std::move(band));
        if (todo.size() <= helpers.size()) {
            work.notify_one();
            return;
        }
        std::unique_ptr<Band> oldest = std::move(todo.front());
        todo.pop_front();
        lock.unlock();
        deflate_band(caller_deflater(), std::move(oldest));
    }

    void stop_helpers() {
        {
            const std::lock_guard lock(mutex);
            stopping = true;
        }
        work.notify_all();
        for (std::thread& t : helpers) t.join();
        helpers.clear();
    }
};

PngBandStream::PngBandStream(int width, int height, int level, int threads, Sink sink) : shared_(std::make_unique<Shared>()) {
    Shared& s = *shared_;
    s.width = width;
    s.height = height;
    s.level = level;
    s.rows_per_band = png_band_rows(width, height);
    s.bands = band_count(height, s.rows_per_band);
    s.row_values = std::size_t(width) * 4;
    s.sink = std::move(sink);
    append_png_head(s.out, width, height);
    s.encoded = s.out.size();
    s.held = s.out.size();
    // No more helpers than bands that could use them; one that cannot start leaves its bands to
    // the others (the bytes are the same).
    const std::size_t helpers = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)) - 1, s.bands > 0 ? s.bands - 1 : 0);
    for (std::size_t t = 0; t < helpers; ++t) {
        try {
            s.helpers.emplace_back([&s] { s.helper(); });
        } catch (const std::system_error&) {
            break;
        }
    }
}

PngBandStream::~PngBandStream() { shared_->stop_helpers(); }

void PngBandStream::stop() { shared_->stop_helpers(); }

bool PngBandStream::add_rows(const std::uint8_t* rgba8, int rows) {
    Shared& s = *shared_;
    for (int y = 0; y < rows; ++y) {
        if (!s.filling) {
            if (!error().empty()) return false;
            s.filling = s.take_spare();
            s.filling->index = s.next_band++;
            s.filling->scanlines.resize(std::size_t(s.rows_of(s.filling->index)) * (s.row_values + 1));
            s.filled_rows = 0;
        }
        sub_filter_row(rgba8 + std::size_t(y) * s.row_values, s.row_values,
                       s.filling->scanlines.data() + std::size_t(s.filled_rows) * (s.row_values + 1));
        if (++s.filled_rows == s.rows_of(s.filling->index)) s.submit(std::move(s.filling));
    }
    return error().empty();
}

bool PngBandStream::finish() {
    Shared& s = *shared_;
    // The caller deflates what waits, beside the helpers, then waits for the last band's writer.
    for (;;) {
        std::unique_lock lock(s.mutex);
        if (s.todo.empty() || !s.error.empty()) break;
        std::unique_ptr<Band> band = std::move(s.todo.front());
        s.todo.pop_front();
        lock.unlock();
        s.deflate_band(s.caller_deflater(), std::move(band));
    }
    {
        std::unique_lock lock(s.mutex);
        s.done.wait(lock, [&] { return !s.error.empty() || (s.next_written == s.bands && !s.writing); });
    }
    s.stop_helpers();
    if (!error().empty()) return false;
    if (s.bands == 0) {  // no rows: the head and the end alone
        append_chunk(s.out, "IEND", nullptr, 0);
        if (std::string failed = s.flush(true); !failed.empty()) {
            std::unique_lock lock(s.mutex);
            s.fail(lock, failed, false);
        }
    }
    return error().empty();
}

std::string PngBandStream::error() const {
    const std::lock_guard lock(shared_->mutex);
    return shared_->error;
}

bool PngBandStream::encoder_failed() const {
    const std::lock_guard lock(shared_->mutex);
    return shared_->zlib_error;
}

std::size_t PngBandStream::encoded_bytes() const { return shared_->encoded; }
std::size_t PngBandStream::held_bytes() const { return shared_->held; }

}  // namespace mmm::imageio::detail
