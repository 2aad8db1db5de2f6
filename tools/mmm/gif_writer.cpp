// GIF89a writer: header, one global palette, the NETSCAPE2.0 loop extension, and per frame a
// graphic control extension (the delay) and an LZW-compressed image. Format: the GIF89a
// specification (W3C/CompuServe, 1990), sections 17-27 and appendix F (LZW).
#include "gif_writer.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace mmm::cli {

namespace {

constexpr int k_levels = 6;  // per channel: 6 × 6 × 6 = 216 palette entries
constexpr int k_bayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

void put_u16(std::string& out, int v) {
    out += static_cast<char>(v & 0xff);
    out += static_cast<char>((v >> 8) & 0xff);
}

void put_header(std::string& out, int width, int height) {
    out += "GIF89a";
    put_u16(out, width);
    put_u16(out, height);
    out += static_cast<char>(0xF7);  // global colour table, 8 bits of colour resolution, 256 entries
    out += '\0';                     // background colour index
    out += '\0';                     // pixel aspect ratio: not given
    for (int i = 0; i < 256; ++i) {
        const int r = i < 216 ? i / 36 : 0, g = i < 216 ? (i / 6) % 6 : 0, b = i < 216 ? i % 6 : 0;
        for (int level : {r, g, b}) out += static_cast<char>(level * 255 / (k_levels - 1));
    }
    // Application extension NETSCAPE2.0: loop count 0 = forever.
    out += "\x21\xFF\x0BNETSCAPE2.0\x03\x01";
    put_u16(out, 0);
    out += '\0';
}

void put_frame_header(std::string& out, int width, int height, int delay_cs) {
    out += "\x21\xF9\x04";
    out += static_cast<char>(0x04);  // disposal 1: leave the frame in place; no transparency
    put_u16(out, delay_cs);
    out += '\0';  // transparent colour index (unused)
    out += '\0';
    out += '\x2C';  // image descriptor: the whole screen, no local palette, not interlaced
    put_u16(out, 0);
    put_u16(out, 0);
    put_u16(out, width);
    put_u16(out, height);
    out += '\0';
}

/// Packs variable-width codes least significant bit first into 255-byte sub-blocks.
class CodeWriter {
public:
    explicit CodeWriter(std::string& out) : out_(out) {}
    void write(unsigned code, int width) {
        bits_ |= static_cast<std::uint64_t>(code) << bit_count_;
        bit_count_ += width;
        while (bit_count_ >= 8) {
            put_byte(static_cast<char>(bits_ & 0xff));
            bits_ >>= 8;
            bit_count_ -= 8;
        }
    }
    void finish() {
        if (bit_count_ > 0) put_byte(static_cast<char>(bits_ & 0xff));
        flush_block();
        out_ += '\0';  // block terminator
    }

private:
    std::string& out_;
    std::string block_;
    std::uint64_t bits_ = 0;
    int bit_count_ = 0;
    void put_byte(char c) {
        block_ += c;
        if (block_.size() == 255) flush_block();
    }
    void flush_block() {
        if (block_.empty()) return;
        out_ += static_cast<char>(block_.size());
        out_ += block_;
        block_.clear();
    }
};

/// LZW as GIF uses it (appendix F): 8-bit symbols, codes of 9..12 bits, 256 = clear, 257 = end.
/// The dictionary maps (prefix code, next symbol) to a code. The code width grows when the
/// newest code no longer fits; at 4095 codes the table is cleared.
void put_lzw(std::string& out, const std::vector<std::uint8_t>& indices) {
    constexpr unsigned k_clear = 256, k_end = 257;
    constexpr int k_min_width = 9;
    out += static_cast<char>(8);  // LZW minimum code size
    CodeWriter writer(out);
    std::unordered_map<std::uint32_t, unsigned> dictionary;
    unsigned newest = k_end;
    int width = k_min_width;
    writer.write(k_clear, width);
    unsigned prefix = indices[0];
    for (std::size_t i = 1; i < indices.size(); ++i) {
        const std::uint32_t key = (prefix << 8) | indices[i];
        if (auto it = dictionary.find(key); it != dictionary.end()) {
            prefix = it->second;
            continue;
        }
        writer.write(prefix, width);
        dictionary.emplace(key, ++newest);
        if (newest >= (1u << width) && width < 12) ++width;
        if (newest == 4095) {
            writer.write(k_clear, width);
            dictionary.clear();
            newest = k_end;
            width = k_min_width;
        }
        prefix = indices[i];
    }
    writer.write(prefix, width);
    // A clear before the end code: the decoder, one entry behind the encoder, may be about to
    // widen its codes; after a clear both sides agree on 9 bits again.
    writer.write(k_clear, width);
    writer.write(k_end, k_min_width);
    writer.finish();
}

std::vector<std::uint8_t> palette_indices(const std::uint8_t* rgba, int width, int height) {
    std::vector<std::uint8_t> indices(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
            indices[i] = gif_palette_index(rgba[i * 4], rgba[i * 4 + 1], rgba[i * 4 + 2], x, y);
        }
    }
    return indices;
}

}  // namespace

std::uint8_t gif_palette_index(std::uint8_t r, std::uint8_t g, std::uint8_t b, int x, int y) {
    // Ordered dither: level = floor((v * 5 + d) / 255) with the threshold d = (2k + 1) * 255 / 32
    // spread over the 4×4 Bayer cell, all in integers (v * 5 * 32 + (2k + 1) * 255) / (255 * 32).
    const int k = k_bayer[y & 3][x & 3];
    auto level = [k](int v) { return std::min(k_levels - 1, (v * (k_levels - 1) * 32 + (2 * k + 1) * 255) / (255 * 32)); };
    return static_cast<std::uint8_t>(level(r) * 36 + level(g) * 6 + level(b));
}

GifEncoder::GifEncoder(int width, int height, double fps) : width_(width), height_(height), fps_(fps) {
    put_header(out_, width, height);
}

void GifEncoder::add(const std::uint8_t* rgba) {
    const long until = std::lround(static_cast<double>(frames_ + 1) * 100.0 / fps_);
    const int delay = static_cast<int>(std::clamp(until - shown_cs_, 1L, 65535L));
    shown_cs_ += delay;
    ++frames_;
    put_frame_header(out_, width_, height_, delay);
    put_lzw(out_, palette_indices(rgba, width_, height_));
}

std::string GifEncoder::finish() {
    out_ += '\x3B';  // trailer
    return std::move(out_);
}

std::string encode_gif(const std::vector<GifFrame>& frames, double fps) {
    GifEncoder encoder(frames.front().width, frames.front().height, fps);
    for (const GifFrame& frame : frames) encoder.add(frame.rgba.data());
    return encoder.finish();
}

}  // namespace mmm::cli
