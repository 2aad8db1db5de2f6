#pragma once
// FNV-1a 64 (Fowler, Noll, Vo; http://www.isthe.com/chongo/tech/comp/fnv/): a hash of the exact
// bytes, so two buffers hash alike only if (barring a collision) every bit is the same. Floats
// are fed as their IEEE 754 bit patterns, least significant byte first, so the hash of a buffer
// does not depend on the byte order of the machine that computed it.
// Bits are reinterpreted with __builtin_bit_cast (GCC 11+, Clang 9+), the builtin behind
// std::bit_cast, so standard libraries without std::bit_cast (emscripten 3.1.6) build this too.
#include <cstdint>
#include <span>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mmm/morph/morph.hpp"

namespace mmm::determinism {

class Fnv1a64 {
public:
    static constexpr std::uint64_t k_offset_basis = 14695981039346656037ull;
    static constexpr std::uint64_t k_prime = 1099511628211ull;

    void byte(std::uint8_t b) {
        state_ ^= b;
        state_ *= k_prime;
    }
    void u32(std::uint32_t v) {
        for (int shift = 0; shift < 32; shift += 8) byte(static_cast<std::uint8_t>(v >> shift));
    }
    void u64(std::uint64_t v) {
        for (int shift = 0; shift < 64; shift += 8) byte(static_cast<std::uint8_t>(v >> shift));
    }
    void f32(float v) { u32(__builtin_bit_cast(std::uint32_t, v)); }
    void bytes(std::span<const std::uint8_t> data) {
        for (std::uint8_t b : data) byte(b);
    }
    void floats(std::span<const float> data) {
        for (float v : data) f32(v);
    }
    void vec2s(std::span<const glm::vec2> data) {
        for (const glm::vec2& v : data) {
            f32(v.x);
            f32(v.y);
        }
    }
    void vec3s(std::span<const glm::vec3> data) {
        for (const glm::vec3& v : data) {
            f32(v.x);
            f32(v.y);
            f32(v.z);
        }
    }
    void vec4s(std::span<const glm::vec4> data) {
        for (const glm::vec4& v : data) {
            f32(v.x);
            f32(v.y);
            f32(v.z);
            f32(v.w);
        }
    }
    std::uint64_t value() const { return state_; }

private:
    std::uint64_t state_ = k_offset_basis;
};

/// A morphed frame's arrays into `h`, each preceded by its length: the layout the determinism
/// matrix and the self-test both hash, so their hashes of a frame mean the same thing.
inline void add_frame(Fnv1a64& h, const morph::Frame& frame) {
    h.u64(frame.positions.size());
    h.vec3s(frame.positions);
    h.u64(frame.normals.size());
    h.vec3s(frame.normals);
    h.u64(frame.texcoords.size());
    h.vec2s(frame.texcoords);
    h.u64(frame.colors.size());
    h.vec4s(frame.colors);
    h.u64(frame.indices.size());
    for (std::uint32_t i : frame.indices) h.u32(i);
}

}  // namespace mmm::determinism
