#pragma once
// Helpers shared by the morph tests: float bits, a portable random source, FNV-1a hashing and a
// tiny OBJ reader for the test meshes (the morph tests must not depend on the loaders library).
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mmm/morph/morph.hpp"

namespace mmm::morph::test {

inline std::uint32_t bits(float f) {
    return std::bit_cast<std::uint32_t>(f);
}
inline float from_bits(std::uint32_t u) {
    return std::bit_cast<float>(u);
}

/// splitmix64: a fixed, fully specified sequence (std:: distributions differ between standard
/// libraries, and the tests assert exact counts).
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>(next() % n); }
    /// A float uniform in [0, 1), with full precision near 0 (a 53-bit uniform double rounded to
    /// float; the rare rounding up to 1 is redrawn).
    float unit() {
        for (;;) {
            const auto f = static_cast<float>(static_cast<double>(next() >> 11) * 0x1p-53);
            if (f < 1.0f) return f;
        }
    }
    /// A float uniform in [lo, hi), rounded once from double.
    float uniform(double lo, double hi) {
        return static_cast<float>(lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1p-53));
    }
    /// Any finite float: random sign, exponent and mantissa bits (zeros, denormals and values
    /// near FLT_MAX included, each binade equally likely).
    float any_finite() {
        for (;;) {
            const float f = from_bits(static_cast<std::uint32_t>(next()));
            if (std::isfinite(f)) return f;
        }
    }

private:
    std::uint64_t state_;
};

/// FNV-1a 64 over the bit patterns of `floats`, each fed least significant byte first, so the
/// hash is the same on any byte order.
inline std::uint64_t fnv1a(const std::vector<float>& floats) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (float f : floats) {
        std::uint32_t u = bits(f);
        for (int byte = 0; byte < 4; ++byte, u >>= 8) {
            hash ^= u & 0xffu;
            hash *= 0x100000001b3ull;
        }
    }
    return hash;
}
inline std::uint64_t fnv1a(const Frame& frame) {
    return fnv1a(flatten_attributes(frame));
}

inline std::string data_path(const std::string& relative) {
    return std::string(MMM_MORPH_TEST_DATA) + "/" + relative;
}

/// The 1-based indices of one face corner "v", "v/vt", "v//vn" or "v/vt/vn" (0 = absent).
inline std::vector<unsigned long> corner_indices(const std::string& corner) {
    std::vector<unsigned long> indices;
    std::istringstream parts(corner);
    for (std::string part; std::getline(parts, part, '/');) indices.push_back(part.empty() ? 0 : std::stoul(part));
    return indices;
}

/// Reads `v x y z`, `vn`, `vt u v` and `f` lines of the test OBJ sets, in which every face corner
/// is i, i//i or i/i/i, so the position, texcoord and normal arrays correspond one to one in file
/// order. With `read_texcoords = false` the vt indices may differ (MD2 frames) and are ignored.
/// Faces are fanned into triangles. A corner that breaks the rule throws: a test's input must be
/// what it says.
inline Frame read_test_obj(const std::string& relative, bool read_texcoords = true) {
    std::ifstream file(data_path(relative));
    if (!file) throw std::runtime_error("cannot open " + relative);
    Frame frame;
    std::string line;
    while (std::getline(file, line)) {
        std::istringstream in(line);
        std::string tag;
        in >> tag;
        glm::vec3 v{};
        if (tag == "v" && in >> v.x >> v.y >> v.z) {
            frame.positions.push_back(v);
        } else if (tag == "vn" && in >> v.x >> v.y >> v.z) {
            frame.normals.push_back(v);
        } else if (tag == "vt" && read_texcoords && in >> v.x >> v.y) {
            frame.texcoords.push_back({v.x, v.y});
        } else if (tag == "f") {
            std::vector<std::uint32_t> corners;
            for (std::string corner; in >> corner;) {
                const std::vector<unsigned long> index = corner_indices(corner);
                for (std::size_t k = 1; k < index.size(); ++k) {
                    const bool checked = k == 2 || read_texcoords;
                    if (checked && index[k] != 0 && index[k] != index[0])
                        throw std::runtime_error(relative + ": corner " + corner + " is not i/i/i");
                }
                corners.push_back(static_cast<std::uint32_t>(index[0] - 1));
            }
            for (std::size_t i = 2; i < corners.size(); ++i)
                frame.indices.insert(frame.indices.end(), {corners[0], corners[i - 1], corners[i]});
        }
    }
    return frame;
}

}  // namespace mmm::morph::test
