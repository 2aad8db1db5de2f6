// The scene dump (format in scene_dump.hpp). Each struct's field list is written once, as a
// template over the archive, and used by both the writer and the reader: the two cannot drift.
#include "scene_dump.hpp"

// Bits are reinterpreted with __builtin_bit_cast (GCC 11+, Clang 9+), the builtin behind
// std::bit_cast, so standard libraries without std::bit_cast (emscripten 3.1.6) build this too.
#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>

namespace mmm::determinism {
namespace {

constexpr char k_magic[8] = {'M', 'M', 'M', 'D', 'U', 'M', 'P', '\n'};
constexpr std::uint32_t k_version = 3;  // 2: the materials' texture-unit state, texcoords1; 3: lines, points
constexpr std::uint64_t k_max_pixels = std::uint64_t{1} << 24;  // 4096 x 4096
constexpr int k_max_side = 1 << 14;
constexpr std::uintmax_t k_max_file_bytes = std::uintmax_t{1} << 30;

// Texel encodings. Images decoded from 8-bit files hold k / 255 in every channel; storing the
// byte k instead of the float is 4x smaller, and exact because IEEE division is correctly
// rounded: float(k) / 255.0f is the same float on every machine. The writer uses it only when
// that division gives back every stored bit pattern.
enum class TexelEncoding : std::uint8_t { float32, unorm8 };

bool is_unorm8(float v, std::uint8_t& k) {
    if (!(v >= 0.0f && v <= 1.0f)) return false;
    const float scaled = v * 255.0f + 0.5f;
    const auto candidate = static_cast<std::uint8_t>(scaled);
    k = candidate;
    return __builtin_bit_cast(std::uint32_t, static_cast<float>(candidate) / 255.0f) == __builtin_bit_cast(std::uint32_t, v);
}

class Writer {
public:
    std::vector<std::uint8_t> bytes;

    void raw(std::uint64_t v, int size) {
        for (int i = 0; i < size; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    void operator()(const bool& v) { raw(v ? 1 : 0, 1); }
    void operator()(const std::uint8_t& v) { raw(v, 1); }
    void operator()(const std::int32_t& v) { raw(static_cast<std::uint32_t>(v), 4); }
    void operator()(const std::uint32_t& v) { raw(v, 4); }
    void operator()(const std::uint64_t& v) { raw(v, 8); }
    void operator()(const float& v) { raw(__builtin_bit_cast(std::uint32_t, v), 4); }
    template <int N>
    void operator()(const glm::vec<N, float, glm::defaultp>& v) {
        for (int i = 0; i < N; ++i) (*this)(v[i]);
    }
    template <class E>
        requires std::is_enum_v<E>
    void operator()(const E& v) {
        raw(static_cast<std::uint64_t>(v), 1);
    }
    void operator()(const glm::mat3& m) {
        for (int c = 0; c < 3; ++c) (*this)(m[c]);
    }
    template <class T>
    void operator()(const std::optional<T>& v) {
        (*this)(v.has_value());
        if (v) (*this)(*v);
    }
    void operator()(const std::string& s) {
        count(s.size());
        bytes.insert(bytes.end(), s.begin(), s.end());
    }
    template <class T>
    void operator()(const std::vector<T>& v) {
        count(v.size());
        for (const T& item : v) (*this)(item);
    }
    template <class T>
    void operator()(const T& structure)
        requires requires(Writer& w) { fields(w, structure); }
    {
        fields(*this, structure);
    }
    void count(std::size_t n) { raw(n, 8); }
};

class Reader {
public:
    /// Reads `bytes` from `start`; offsets in messages count from the start of `bytes`.
    Reader(std::span<const std::uint8_t> bytes, std::string file_name, std::size_t start)
        : bytes_(bytes), file_name_(std::move(file_name)), offset_(start) {}

    bool failed() const { return !error_.empty(); }
    const std::string& error() const { return error_; }
    std::size_t offset() const { return offset_; }
    std::size_t remaining() const { return bytes_.size() - offset_; }

    void fail(const std::string& message) { fail_at(offset_, message); }
    void fail_at(std::size_t at, const std::string& message) {
        if (error_.empty()) error_ = file_name_ + ": byte " + std::to_string(at) + ": " + message;
    }
    std::uint64_t raw(int size) {
        if (failed()) return 0;
        if (remaining() < static_cast<std::size_t>(size)) {
            fail("unexpected end of file");
            return 0;
        }
        std::uint64_t v = 0;
        for (int i = 0; i < size; ++i) v |= std::uint64_t{bytes_[offset_ + i]} << (8 * i);
        offset_ += static_cast<std::size_t>(size);
        return v;
    }
    void operator()(bool& v) {
        const std::uint64_t b = raw(1);
        if (b > 1) fail_at(offset_ - 1, "a boolean must be 0 or 1");
        v = b == 1;
    }
    void operator()(std::uint8_t& v) { v = static_cast<std::uint8_t>(raw(1)); }
    void operator()(std::int32_t& v) { v = static_cast<std::int32_t>(static_cast<std::uint32_t>(raw(4))); }
    void operator()(std::uint32_t& v) { v = static_cast<std::uint32_t>(raw(4)); }
    void operator()(std::uint64_t& v) { v = raw(8); }
    void operator()(float& v) { v = __builtin_bit_cast(float, static_cast<std::uint32_t>(raw(4))); }
    template <int N>
    void operator()(glm::vec<N, float, glm::defaultp>& v) {
        for (int i = 0; i < N; ++i) (*this)(v[i]);
    }
    template <class E>
        requires std::is_enum_v<E>
    void operator()(E& v) {
        v = static_cast<E>(raw(1));
    }
    void operator()(glm::mat3& m) {
        for (int c = 0; c < 3; ++c) (*this)(m[c]);
    }
    template <class T>
    void operator()(std::optional<T>& v) {
        bool has = false;
        (*this)(has);
        v.reset();
        if (has) (*this)(v.emplace());
    }
    void operator()(std::string& s) {
        const std::size_t n = count(1);
        s.assign(reinterpret_cast<const char*>(bytes_.data() + offset_), failed() ? 0 : n);
        if (!failed()) offset_ += n;
    }
    template <class T>
    void operator()(std::vector<T>& v) {
        // A count larger than the bytes left can hold is a lie and is refused before anything
        // is allocated. Numbers and vectors are stored at their size; anything else takes at
        // least one byte.
        constexpr bool stored_at_size = std::is_arithmetic_v<T> || std::is_same_v<T, glm::vec2> ||
                                        std::is_same_v<T, glm::vec3> || std::is_same_v<T, glm::vec4>;
        const std::size_t n = count(stored_at_size ? sizeof(T) : 1);
        v.assign(failed() ? 0 : n, T{});
        for (T& item : v) {
            if (failed()) break;
            (*this)(item);
        }
    }
    template <class T>
    void operator()(T& structure)
        requires requires(Reader& r) { fields(r, structure); }
    {
        fields(*this, structure);
    }
    /// A count of items of at least `min_item_bytes` each that must fit in the rest of the file.
    std::size_t count(std::size_t min_item_bytes) {
        const std::size_t at = offset_;
        const std::uint64_t n = raw(8);
        if (!failed() && n > remaining() / min_item_bytes) {
            fail_at(at, "count " + std::to_string(n) + " exceeds the " + std::to_string(remaining()) +
                            " bytes left");
            return 0;
        }
        return static_cast<std::size_t>(n);
    }

private:
    std::span<const std::uint8_t> bytes_;
    std::string file_name_;
    std::size_t offset_ = 0;
    std::string error_;
};

// ---- field lists (order = file order) ---------------------------------------------------

template <class A, class C>
void fields(A& ar, C& c)
    requires std::is_same_v<std::remove_const_t<C>, raster::Camera>
{
    ar(c.eye), ar(c.target), ar(c.up), ar(c.fovy_degrees), ar(c.z_near), ar(c.z_far);
}

template <class A, class L>
void fields(A& ar, L& l)
    requires std::is_same_v<std::remove_const_t<L>, raster::Light>
{
    ar(l.position), ar(l.eye_space), ar(l.ambient), ar(l.diffuse), ar(l.specular);
    ar(l.spot_direction), ar(l.spot_exponent), ar(l.spot_cutoff_degrees);
    ar(l.constant_attenuation), ar(l.linear_attenuation), ar(l.quadratic_attenuation);
}

template <class A, class M>
void fields(A& ar, M& m)
    requires std::is_same_v<std::remove_const_t<M>, raster::Material>
{
    ar(m.ambient), ar(m.diffuse), ar(m.specular), ar(m.emission), ar(m.shininess);
    ar(m.texture0), ar(m.texture1);
    ar(m.sampler0), ar(m.sampler1), ar(m.texcoord0), ar(m.texcoord1), ar(m.texture_matrix0), ar(m.texture_matrix1);
    ar(m.color_material), ar(m.double_sided);
}

template <class A, class P>
void fields(A& ar, P& p)
    requires std::is_same_v<std::remove_const_t<P>, raster::SamplerPrecedence>
{
    ar(p.filter), ar(p.wrap);
}

template <class A, class S>
void fields(A& ar, S& s)
    requires std::is_same_v<std::remove_const_t<S>, raster::Sampler>
{
    ar(s.filter), ar(s.wrap_s), ar(s.wrap_t);
}

template <class A, class F>
void fields(A& ar, F& f)
    requires std::is_same_v<std::remove_const_t<F>, morph::Frame>
{
    ar(f.positions), ar(f.normals), ar(f.texcoords), ar(f.colors), ar(f.indices);
}

template <class A, class R>
void fields(A& ar, R& run)
    requires std::is_same_v<std::remove_const_t<R>, raster::PrimitiveRun>
{
    ar(run.kind), ar(run.count);
}

template <class A, class H>
void fields(A& ar, H& h)
    requires std::is_same_v<std::remove_const_t<H>, Hashes>
{
    ar(h.rgba8), ar(h.color), ar(h.depth), ar(h.morph), ar(h.morph_sweep);
}

// Textures are not a plain field list: the texels have two encodings and mips are rebuilt.
void write_texture(Writer& w, const raster::Texture& texture) {
    w(static_cast<std::int32_t>(texture.width)), w(static_cast<std::int32_t>(texture.height));
    w(!texture.mips.empty());
    if (texture.texels.empty()) {  // 8-bit storage: the bytes themselves
        w(TexelEncoding::unorm8);
        w(texture.rgba8);
        return;
    }
    std::vector<std::uint8_t> unorm(texture.texels.size() * 4);
    bool all_unorm = true;
    for (std::size_t i = 0; i < texture.texels.size() && all_unorm; ++i) {
        for (int c = 0; c < 4 && all_unorm; ++c) all_unorm = is_unorm8(texture.texels[i][c], unorm[i * 4 + c]);
    }
    w(all_unorm ? TexelEncoding::unorm8 : TexelEncoding::float32);
    if (all_unorm) {
        w(unorm);
    } else {
        w(texture.texels);
    }
}

void read_texture(Reader& r, raster::Texture& texture) {
    const std::size_t at = r.offset();
    r(texture.width), r(texture.height);
    bool mipmapped = false;
    r(mipmapped);
    TexelEncoding encoding{};
    r(encoding);
    if (r.failed()) return;
    if (texture.width < 0 || texture.height < 0 || texture.width > k_max_side || texture.height > k_max_side) {
        return r.fail_at(at, "texture size " + std::to_string(texture.width) + "x" +
                                 std::to_string(texture.height) + " out of range");
    }
    const std::size_t texel_count = static_cast<std::size_t>(texture.width) * texture.height;
    const std::size_t stored_at = r.offset();
    if (encoding == TexelEncoding::unorm8) {
        std::vector<std::uint8_t> unorm;
        r(unorm);
        if (r.failed()) return;
        if (unorm.size() != texel_count * 4) return r.fail_at(stored_at, "texel count does not match the size");
        texture.rgba8 = std::move(unorm);  // read as v / 255, the floats that were written
    } else if (encoding == TexelEncoding::float32) {
        r(texture.texels);
        if (!r.failed() && texture.texels.size() != texel_count) {
            return r.fail_at(stored_at, "texel count does not match the size");
        }
    } else {
        return r.fail_at(stored_at - 1, "unknown texel encoding");
    }
    if (mipmapped && !r.failed()) raster::prepare_mipmaps(texture);
}

template <class A, class S>
void scene_fields(A& ar, S& s) {
    ar(s.camera), ar(s.width), ar(s.height), ar(s.background), ar(s.lights), ar(s.global_ambient);
    ar(s.local_viewer), ar(s.two_sided), ar(s.color_control), ar(s.color_material), ar(s.lighting);
    ar(s.materials);
}

template <class A, class S>
void scene_tail_fields(A& ar, S& s) {
    ar(s.sampler0), ar(s.sampler1), ar(s.blend), ar(s.cull_back_faces), ar(s.debug_view);
    ar(s.sampler0_wins), ar(s.sampler1_wins), ar(s.material_sides);
}

template <class A, class D>
void morph_fields(A& ar, D& d) {
    ar(d.kind), ar(d.t), ar(d.morph_texcoords), ar(d.renormalize_normals);
    ar(d.a), ar(d.b), ar(d.targets), ar(d.weights), ar(d.triangle_material), ar(d.texcoords1);
    ar(d.line_indices), ar(d.line_material), ar(d.point_indices), ar(d.point_material), ar(d.order);
}

// ---- validation ---------------------------------------------------------------------------

std::string check_enums(const SceneDump& d) {
    const raster::Scene& s = d.scene;
    const auto above = [](auto v, auto last) { return static_cast<int>(v) > static_cast<int>(last); };
    if (above(d.kind, MorphKind::blend_shapes)) return "unknown morph kind";
    for (const raster::PrimitiveRun& run : d.order)
        if (above(run.kind, raster::PrimitiveKind::points)) return "unknown primitive kind";
    if (above(s.color_control, raster::ColorControl::separate_specular)) return "unknown color control";
    if (above(s.debug_view, raster::DebugView::triangle_id)) return "unknown debug view";
    std::vector<raster::Sampler> samplers{s.sampler0, s.sampler1};
    for (const raster::Material& m : s.materials) {
        if (m.sampler0) samplers.push_back(*m.sampler0);
        if (m.sampler1) samplers.push_back(*m.sampler1);
    }
    for (const raster::Sampler& sampler : samplers) {
        if (above(sampler.filter, raster::Filter::trilinear)) return "unknown texture filter";
        if (above(sampler.wrap_s, raster::Wrap::mirrored_repeat) || above(sampler.wrap_t, raster::Wrap::mirrored_repeat)) {
            return "unknown texture wrap mode";
        }
    }
    return {};
}

std::string check_frame(const morph::Frame& f, const std::string& what) {
    const std::size_t n = f.vertex_count();
    const auto sized = [n](std::size_t size) { return size == 0 || size == n; };
    if (!sized(f.normals.size()) || !sized(f.texcoords.size()) || !sized(f.colors.size())) {
        return what + ": an attribute array is neither empty nor one per vertex";
    }
    if (f.indices.size() % 3 != 0) return what + ": index count is not a multiple of 3";
    for (std::size_t i = 0; i < f.indices.size(); ++i) {
        if (f.indices[i] >= n) return what + ": index " + std::to_string(i) + " is out of range";
    }
    return {};
}

/// Lines and points index frame A's vertices and name existing materials, one per primitive.
std::string check_lines_and_points(const SceneDump& d) {
    const std::size_t n = d.a.vertex_count();
    if (d.line_indices.size() % 2 != 0) return "line index count is not even";
    for (const auto* list : {&d.line_indices, &d.point_indices})
        for (const std::uint32_t i : *list)
            if (i >= n) return "a line or point index is out of range";
    if (!d.line_material.empty() && d.line_material.size() != d.line_indices.size() / 2) return "line materials: not one per line";
    if (!d.point_material.empty() && d.point_material.size() != d.point_indices.size()) return "point materials: not one per point";
    for (const auto* list : {&d.line_material, &d.point_material})
        for (const std::int32_t m : *list)
            if (m < -1 || m >= static_cast<std::int32_t>(d.scene.materials.size())) return "a line or point names a material that does not exist";
    return {};
}

std::string check_dump(const SceneDump& d) {
    const raster::Scene& s = d.scene;
    if (std::string e = check_enums(d); !e.empty()) return e;
    if (s.width <= 0 || s.height <= 0 || s.width > k_max_side || s.height > k_max_side ||
        std::uint64_t(s.width) * std::uint64_t(s.height) > k_max_pixels) {
        return "image size " + std::to_string(s.width) + "x" + std::to_string(s.height) + " out of range";
    }
    const auto texture_ok = [&](int index) { return index >= -1 && index < static_cast<int>(s.textures.size()); };
    for (const raster::Material& m : s.materials) {
        if (!texture_ok(m.texture0) || !texture_ok(m.texture1)) return "a material names a texture that does not exist";
    }
    if (std::string e = check_frame(d.a, "frame A"); !e.empty()) return e;
    if (!d.texcoords1.empty() && d.texcoords1.size() != d.a.vertex_count()) return "texcoords1: not one per vertex";
    if (d.kind == MorphKind::lerp) {
        if (std::string e = morph::check_compatible(d.a, d.b, "A", "B"); !e.empty()) return e;
    }
    if (d.kind == MorphKind::blend_shapes) {
        if (d.weights.size() != d.targets.size()) return "blend shapes need one weight per target";
        for (std::size_t i = 0; i < d.targets.size(); ++i) {
            const std::string name = "target " + std::to_string(i);
            if (std::string e = morph::check_compatible(d.a, d.targets[i], "A", name); !e.empty()) return e;
        }
    }
    const std::size_t triangles = d.a.indices.size() / 3;
    if (!d.triangle_material.empty() && d.triangle_material.size() != triangles) {
        return "triangle materials: " + std::to_string(d.triangle_material.size()) + " for " +
               std::to_string(triangles) + " triangles";
    }
    for (std::int32_t m : d.triangle_material) {
        if (m < -1 || m >= static_cast<std::int32_t>(s.materials.size())) return "a triangle names a material that does not exist";
    }
    return check_lines_and_points(d);
}

}  // namespace

std::vector<std::uint8_t> serialize_dump(const SceneDump& dump) {
    Writer w;
    w.bytes.assign(std::begin(k_magic), std::end(k_magic));
    w(k_version), w(dump.name);
    scene_fields(w, dump.scene);
    w.count(dump.scene.textures.size());
    for (const std::shared_ptr<const raster::Texture>& texture : dump.scene.textures) write_texture(w, *texture);
    scene_tail_fields(w, dump.scene);
    morph_fields(w, dump);
    w(dump.reference.has_value());
    if (dump.reference) w(*dump.reference);
    return std::move(w.bytes);
}

DumpResult parse_dump(std::span<const std::uint8_t> bytes, const std::string& file_name) {
    DumpResult result;
    if (bytes.size() < sizeof k_magic || std::memcmp(bytes.data(), k_magic, sizeof k_magic) != 0) {
        result.error = file_name + ": byte 0: not an mmm scene dump (bad magic)";
        return result;
    }
    Reader r(bytes, file_name, sizeof k_magic);
    std::uint32_t version = 0;
    r(version);
    if (!r.failed() && version != k_version) {
        r.fail_at(sizeof k_magic, "dump version " + std::to_string(version) + ", this reader knows " + std::to_string(k_version));
    }
    SceneDump& d = result.dump;
    r(d.name);
    scene_fields(r, d.scene);
    // A texture's header alone is 14 bytes; the count check uses it as the minimum size.
    const std::size_t textures = r.count(14);
    for (std::size_t i = 0; i < textures; ++i) {
        raster::Texture texture;
        if (!r.failed()) read_texture(r, texture);
        d.scene.textures.push_back(std::make_shared<const raster::Texture>(std::move(texture)));
    }
    scene_tail_fields(r, d.scene);
    morph_fields(r, d);
    bool has_reference = false;
    r(has_reference);
    if (has_reference) r(d.reference.emplace());
    if (!r.failed() && r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " bytes after the end of the dump");
    if (!r.failed()) {
        if (std::string e = check_dump(d); !e.empty()) r.fail_at(0, "invalid scene: " + e);
    }
    if (r.failed()) {
        result.error = r.error();
        result.dump = {};
    }
    return result;
}

DumpResult read_dump(const std::filesystem::path& path) {
    DumpResult result;
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) {
        result.error = path.string() + ": cannot read: " + ec.message();
        return result;
    }
    if (size > k_max_file_bytes) {
        result.error = path.string() + ": " + std::to_string(size) + " bytes, more than a dump may have";
        return result;
    }
    std::ifstream in(path, std::ios::binary);
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
    if (!in) {
        result.error = path.string() + ": cannot read the file";
        return result;
    }
    return parse_dump(bytes, path.string());
}

std::string write_dump(const std::filesystem::path& path, const SceneDump& dump) {
    const std::vector<std::uint8_t> bytes = serialize_dump(dump);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) return path.string() + ": cannot write the file";
    return {};
}

}  // namespace mmm::determinism
