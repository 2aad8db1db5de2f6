// The glTF accessor decoder: every accessor, bufferView, buffer and sparse range is checked
// against what exists before a byte of it is read, and the decoded floats are charged to a
// budget so that accessors shared by many references cannot multiply the memory a file costs.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "gltf/gltf_internal.hpp"
#include "mmm/core/byte_order.hpp"

namespace mmm::loaders::gltf_detail {

namespace {

using core::load_le;

constexpr std::uint64_t k_max = std::numeric_limits<std::uint64_t>::max();

/// a + b × c, or k_max when it overflows (every bound it is compared with is smaller).
std::uint64_t span_end(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
    std::uint64_t product = 0, sum = 0;
    if (__builtin_mul_overflow(b, c, &product) || __builtin_add_overflow(a, product, &sum)) return k_max;
    return sum;
}

int component_bytes(int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

int type_components(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        // A skin's inverse bind matrices (float, so no column padding). MAT2 and MAT3, whose
        // 1- and 2-byte columns are padded to 4 bytes, no accessor mmm reads has.
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

const char* type_name(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "unknown";
    }
}

/// One component as float, as glTF 2.0 §3.11 (normalized) and KHR_mesh_quantization say.
/// A component's word from the buffer, which glTF stores little-endian. A loaders build with
/// MMM_LOADERS_BREAK_BYTE_ORDER reads it in the CPU's own order instead (the reader as it was
/// before it ran on a big-endian CPU): only the determinism matrix's byte-swap test builds that,
/// to show that its s390x leg catches a reader that assumes the host's byte order.
template <class Word>
Word component_word(const unsigned char* p) {
#ifdef MMM_LOADERS_BREAK_BYTE_ORDER
    Word v;
    std::memcpy(&v, p, sizeof v);
    return v;
#else
    return core::load_le<Word>(p);
#endif
}

float decode_component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto c = static_cast<float>(static_cast<std::int8_t>(p[0]));
            return normalized ? std::max(c / 127.0f, -1.0f) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const auto c = static_cast<float>(p[0]);
            return normalized ? c / 255.0f : c;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const auto c = static_cast<float>(static_cast<std::int16_t>(component_word<std::uint16_t>(p)));
            return normalized ? std::max(c / 32767.0f, -1.0f) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const auto c = static_cast<float>(component_word<std::uint16_t>(p));
            return normalized ? c / 65535.0f : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return static_cast<float>(component_word<std::uint32_t>(p));
        default:
            // (the builtin behind std::bit_cast, which emscripten 3.1.6's library lacks)
            return __builtin_bit_cast(float, component_word<std::uint32_t>(p));
    }
}

std::uint32_t decode_index(const unsigned char* p, int type) {
    if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return p[0];
    if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) return component_word<std::uint16_t>(p);
    return component_word<std::uint32_t>(p);
}

std::uint64_t buffer_bytes(const tinygltf::Model& model) {
    std::uint64_t total = 0;
    for (const tinygltf::Buffer& b : model.buffers) total += b.data.size();
    return total;
}

}  // namespace

/// Where an accessor's elements are: `data` is null for an accessor without a bufferView.
struct Reader::Layout {
    const unsigned char* data = nullptr;
    std::uint64_t stride = 0;
    int component_type = 0;
    int components = 0;
    std::uint64_t element_bytes = 0;
    std::uint64_t count = 0;
};

Reader::Reader(const tinygltf::Model& m, const std::string& file, const GltfOptions& options,
               std::vector<core::Diagnostic>& diagnostics)
    : model(m), file_(file), options_(options), diagnostics_(diagnostics) {
    // Each byte of buffer data may be decoded to a float up to 16 times over (shared accessors
    // are real: primitives sharing positions, samplers sharing times), plus the unbacked limit.
    budget_ = span_end(options.max_unbacked_floats, buffer_bytes(m), 16);
}

void Reader::error(const std::string& message, core::DiagCode code) {
    diagnostics_.push_back(core::Diagnostic{core::Severity::error, code, core::SourceLoc{file_, 0, 0}, message});
    failed_ = true;
}

void Reader::warning(const std::string& message, core::DiagCode code) {
    diagnostics_.push_back(core::Diagnostic{core::Severity::warning, code, core::SourceLoc{file_, 0, 0}, message});
}

std::uint64_t Reader::count_of(int index) const {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) return 0;
    return model.accessors[static_cast<std::size_t>(index)].count;
}

bool Reader::check_view(int view, const std::string& owner, std::uint64_t offset, std::uint64_t bytes) {
    if (view < 0 || static_cast<std::size_t>(view) >= model.bufferViews.size()) {
        error(owner + ": bufferViews[" + std::to_string(view) + "] does not exist (" +
              std::to_string(model.bufferViews.size()) + " bufferViews)");
        return false;
    }
    const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(view)];
    const std::string name = "bufferViews[" + std::to_string(view) + "]";
    if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= model.buffers.size()) {
        error(name + ": buffers[" + std::to_string(v.buffer) + "] does not exist (" +
              std::to_string(model.buffers.size()) + " buffers)");
        return false;
    }
    const std::uint64_t size = model.buffers[static_cast<std::size_t>(v.buffer)].data.size();
    if (span_end(v.byteOffset, v.byteLength, 1) > size) {
        error(name + ": byteOffset " + std::to_string(v.byteOffset) + " + byteLength " +
              std::to_string(v.byteLength) + " exceeds buffers[" + std::to_string(v.buffer) + "] (" +
              std::to_string(size) + " bytes)");
        return false;
    }
    if (span_end(offset, bytes, 1) > v.byteLength) {
        error(owner + ": byteOffset " + std::to_string(offset) + " + " + std::to_string(bytes) +
              " bytes exceeds " + name + " (byteLength " + std::to_string(v.byteLength) + ")");
        return false;
    }
    return true;
}

bool Reader::check_accessor(int index, const std::string& where, Layout& layout) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
        error(where + ": accessors[" + std::to_string(index) + "] does not exist (" +
              std::to_string(model.accessors.size()) + " accessors)");
        return false;
    }
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    const std::string name = "accessors[" + std::to_string(index) + "]";
    layout.component_type = a.componentType;
    layout.components = type_components(a.type);
    layout.count = a.count;
    const int bytes = component_bytes(a.componentType);
    if (bytes == 0) {
        error(name + ": componentType " + std::to_string(a.componentType) + " is not a glTF component type");
        return false;
    }
    if (a.normalized && (bytes == 4)) {
        error(name + ": normalized is only for BYTE, UNSIGNED_BYTE, SHORT and UNSIGNED_SHORT");
        return false;
    }
    if (a.count == 0) {
        error(name + ": count is 0 (at least 1 element)");
        return false;
    }
    layout.element_bytes = static_cast<std::uint64_t>(bytes) * static_cast<std::uint64_t>(std::max(layout.components, 1));
    if (a.bufferView < 0) {
        if (span_end(0, a.count, static_cast<std::uint64_t>(std::max(layout.components, 1))) > options_.max_unbacked_floats) {
            error(name + ": count " + std::to_string(a.count) + " without a bufferView exceeds the limit of " +
                      std::to_string(options_.max_unbacked_floats) + " floats",
                  core::DiagCode::too_large);
            return false;
        }
        return true;
    }
    if (a.bufferView >= 0 && static_cast<std::size_t>(a.bufferView) < model.bufferViews.size()) {
        const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
        layout.stride = v.byteStride > 0 ? static_cast<std::uint64_t>(v.byteStride) : layout.element_bytes;
        if (v.byteStride > 0 && layout.stride < layout.element_bytes) {
            error(name + ": bufferViews[" + std::to_string(a.bufferView) + "] byteStride " +
                  std::to_string(v.byteStride) + " is smaller than the element (" +
                  std::to_string(layout.element_bytes) + " bytes)");
            return false;
        }
        const std::uint64_t end = span_end(layout.element_bytes, a.count - 1, layout.stride);
        if (span_end(a.byteOffset, end, 1) > v.byteLength) {
            error(name + ": byteOffset " + std::to_string(a.byteOffset) + " + count " + std::to_string(a.count) +
                  " × stride " + std::to_string(layout.stride) + " exceeds bufferViews[" +
                  std::to_string(a.bufferView) + "] (byteLength " + std::to_string(v.byteLength) + ")");
            return false;
        }
    }
    if (!check_view(a.bufferView, name, a.byteOffset, span_end(layout.element_bytes, a.count - 1, layout.stride)))
        return false;
    const tinygltf::BufferView& v = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
    layout.data = model.buffers[static_cast<std::size_t>(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
    return true;
}

bool Reader::charge(std::uint64_t floats, int index) {
    if (floats > budget_) {
        error("accessors[" + std::to_string(index) + "]: decoding it would exceed the file's budget of decoded " +
                  "floats (16 per buffer byte + " + std::to_string(options_.max_unbacked_floats) + ")",
              core::DiagCode::too_large);
        return false;
    }
    budget_ -= floats;
    return true;
}

bool Reader::check_sparse(int index, const Layout& layout) {
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    const std::string name = "accessors[" + std::to_string(index) + "].sparse";
    const auto& s = a.sparse;
    if (s.count < 1 || static_cast<std::uint64_t>(s.count) > layout.count) {
        error(name + ": count " + std::to_string(s.count) + " is not in 1.." + std::to_string(layout.count));
        return false;
    }
    const int ibytes = component_bytes(s.indices.componentType);
    if (ibytes == 0 || s.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        s.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT || s.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        error(name + ".indices: componentType " + std::to_string(s.indices.componentType) +
              " is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
        return false;
    }
    if (s.indices.byteOffset < 0 || s.values.byteOffset < 0) {
        error(name + ": a negative byteOffset");
        return false;
    }
    const auto count = static_cast<std::uint64_t>(s.count);
    return check_view(s.indices.bufferView, name + ".indices", static_cast<std::uint64_t>(s.indices.byteOffset),
                      count * static_cast<std::uint64_t>(ibytes)) &&
           check_view(s.values.bufferView, name + ".values", static_cast<std::uint64_t>(s.values.byteOffset),
                      span_end(0, count, layout.element_bytes));
}

bool Reader::read_floats(int index, const std::string& where, std::initializer_list<int> types,
                         std::vector<float>& out, int& components) {
    Layout layout;
    if (!check_accessor(index, where, layout)) return false;
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    const std::string name = "accessors[" + std::to_string(index) + "]";
    if (std::find(types.begin(), types.end(), a.type) == types.end()) {
        error(where + ": " + name + " has type " + type_name(a.type) + ", which it cannot be here", core::DiagCode::malformed_statement);
        return false;
    }
    if (a.sparse.isSparse && !check_sparse(index, layout)) return false;
    const auto n = static_cast<std::uint64_t>(layout.components);
    if (!charge(layout.count * n, index)) return false;
    components = layout.components;
    out.assign(layout.count * n, 0.0f);
    const int bytes = component_bytes(layout.component_type);
    if (layout.data != nullptr)
        for (std::uint64_t i = 0; i < layout.count; ++i)
            for (std::uint64_t c = 0; c < n; ++c)
                out[i * n + c] = decode_component(layout.data + i * layout.stride + c * static_cast<std::uint64_t>(bytes),
                                                  layout.component_type, a.normalized);
    if (a.sparse.isSparse) {
        const auto& s = a.sparse;
        const tinygltf::BufferView& iv = model.bufferViews[static_cast<std::size_t>(s.indices.bufferView)];
        const tinygltf::BufferView& vv = model.bufferViews[static_cast<std::size_t>(s.values.bufferView)];
        const unsigned char* idx = model.buffers[static_cast<std::size_t>(iv.buffer)].data.data() + iv.byteOffset +
                                   static_cast<std::size_t>(s.indices.byteOffset);
        const unsigned char* val = model.buffers[static_cast<std::size_t>(vv.buffer)].data.data() + vv.byteOffset +
                                   static_cast<std::size_t>(s.values.byteOffset);
        const auto ibytes = static_cast<std::uint64_t>(component_bytes(s.indices.componentType));
        std::uint64_t previous = 0;
        for (std::uint64_t k = 0; k < static_cast<std::uint64_t>(s.count); ++k) {
            const std::uint64_t target = decode_index(idx + k * ibytes, s.indices.componentType);
            if (target >= layout.count || (k > 0 && target <= previous)) {
                error(name + ".sparse.indices[" + std::to_string(k) + "]: " + std::to_string(target) +
                      (target >= layout.count ? " is not below count " + std::to_string(layout.count)
                                              : " does not increase strictly"));
                out.clear();
                return false;
            }
            previous = target;
            for (std::uint64_t c = 0; c < n; ++c)
                out[target * n + c] = decode_component(val + k * layout.element_bytes + c * static_cast<std::uint64_t>(bytes),
                                                       layout.component_type, a.normalized);
        }
    }
    for (std::size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i])) {
            error(name + ": element " + std::to_string(i / n) + " is not finite", core::DiagCode::non_finite_number);
            out.clear();
            return false;
        }
    return true;
}

bool Reader::read_indices(int index, const std::string& where, std::uint64_t bound, std::vector<std::uint32_t>& out) {
    Layout layout;
    if (!check_accessor(index, where, layout)) return false;
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    const std::string name = "accessors[" + std::to_string(index) + "]";
    const int t = a.componentType;
    if (a.type != TINYGLTF_TYPE_SCALAR || a.normalized || a.sparse.isSparse || layout.data == nullptr ||
        (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
        error(where + ": " + name + " is not a SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT in a bufferView",
              core::DiagCode::malformed_statement);
        return false;
    }
    if (!charge(layout.count, index)) return false;
    out.resize(layout.count);
    for (std::uint64_t i = 0; i < layout.count; ++i) {
        out[i] = decode_index(layout.data + i * layout.stride, t);
        if (out[i] >= bound) {
            error(name + ": index " + std::to_string(out[i]) + " at element " + std::to_string(i) +
                  " is not below the vertex count " + std::to_string(bound));
            out.clear();
            return false;
        }
    }
    return true;
}

}  // namespace mmm::loaders::gltf_detail
