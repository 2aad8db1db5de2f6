// The reply of mmm-assimp-read, written and read (assimp_wire.hpp). `transfer` lists the fields
// once; Writer puts each one on the wire, Reader takes it off, checking it as it goes.
#include "assimp_wire.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>

namespace mmm::assimp_wire {

namespace {

constexpr char k_magic[4] = {'m', 'm', 'm', 'A'};
constexpr char k_end[4] = {'e', 'n', 'd', '.'};

enum class Need { required, optional };
enum class Bound { vertices, triangles, materials, shapes, notes };

/// The scene's fields in wire order: the one description both directions follow. `Io` is Writer
/// or Reader; each call moves one field and returns false to stop.
template <class Io>
bool transfer(Io& io, mmm_assimp_scene& s) {
    const auto material = [&io](mmm_assimp_material& m) {
        return io.reals(m.ambient, "material ambient") && io.reals(m.diffuse, "material diffuse") &&
               io.reals(m.specular, "material specular") && io.reals(m.emission, "material emission") &&
               io.real(m.shininess, "material shininess") && io.real(m.opacity, "material opacity") &&
               io.text(m.name, "material name") && io.text(m.diffuse_texture, "material texture");
    };
    const auto shape = [&io, &s](mmm_assimp_shape& b) {
        return io.text(b.name, "shape name") && io.real(b.weight, "shape weight") &&
               io.array(b.positions, s.vertex_count, 3, Need::required, "shape positions") &&
               io.array(b.normals, s.vertex_count, 3, Need::optional, "shape normals");
    };
    const auto note = [&io](mmm_assimp_note& n) {
        return io.integer(n.error, "note severity") && io.integer(n.code, "note code") && io.integer(n.line, "note line") &&
               io.integer(n.column, "note column") && io.text(n.message, "note message");
    };
    return io.integer(s.status, "status") && io.text(s.error, "error") && io.text(s.importer, "importer") &&
           io.count(s.vertex_count, Bound::vertices, "vertex count") &&
           io.count(s.triangle_count, Bound::triangles, "triangle count") &&
           io.count(s.material_count, Bound::materials, "material count") &&
           io.count(s.shape_count, Bound::shapes, "shape count") && io.count(s.note_count, Bound::notes, "note count") &&
           io.integer(s.mesh_count, "mesh count") &&
           io.integer(s.skipped_primitives, "skipped primitives") && io.integer(s.normals_generated, "normals generated") &&
           io.array(s.positions, s.vertex_count, 3, Need::required, "positions") &&
           io.array(s.normals, s.vertex_count, 3, Need::optional, "normals") &&
           io.array(s.texcoords, s.vertex_count, 2, Need::optional, "texcoords") &&
           io.array(s.colors, s.vertex_count, 4, Need::optional, "colors") &&
           io.array(s.indices, s.triangle_count, 3, Need::required, "indices") &&
           io.array(s.triangle_material, s.triangle_count, 1, Need::required, "triangle materials") &&
           io.records(s.materials, s.material_count, material) && io.records(s.shapes, s.shape_count, shape) &&
           io.records(s.notes, s.note_count, note);
}

class Writer {
public:
    explicit Writer(Sink& sink) : sink_(sink) {}

    template <class T>
    bool integer(T& value, const char*) {
        const auto wide = static_cast<std::uint64_t>(value);
        return sink_.write(&wide, sizeof wide);
    }
    bool count(std::size_t& value, Bound, const char* name) { return integer(value, name); }
    bool real(float& value, const char*) { return sink_.write(&value, sizeof value); }
    bool reals(float (&values)[3], const char*) { return sink_.write(values, sizeof values); }
    bool text(const char*& value, const char*) {
        const std::string_view t = value != nullptr ? value : "";
        const std::uint64_t size = t.size();
        return sink_.write(&size, sizeof size) && sink_.write(t.data(), t.size());
    }
    template <class T>
    bool array(const T*& values, std::size_t count, unsigned components, Need need, const char*) {
        const std::uint8_t present = need == Need::required || values != nullptr ? 1 : 0;
        if (present != 0 && values == nullptr && count > 0) return false;  // a scene that breaks its own contract
        return sink_.write(&present, 1) && (present == 0 || count == 0 || sink_.write(values, count * components * sizeof(T)));
    }
    template <class T, class Each>
    bool records(const T*& values, std::size_t count, const Each& each) {
        if (values == nullptr && count > 0) return false;
        for (std::size_t i = 0; i < count; ++i) {
            T record = values[i];  // each takes its fields by reference, as the reader's does
            if (!each(record)) return false;
        }
        return true;
    }
    bool opening(const char* importer) {
        const std::uint32_t version = k_version;
        return sink_.write(k_magic, sizeof k_magic) && sink_.write(&version, sizeof version) && text(importer, "importer");
    }
    bool end() { return sink_.write(k_end, sizeof k_end); }

private:
    Sink& sink_;
};

class Reader {
public:
    Reader(Source& source, const Bounds& bounds, Reply& reply) : source_(source), bounds_(bounds), reply_(reply) {}

    ReadResult result;

    template <class T>
    bool integer(T& value, const char* name) {
        std::uint64_t wide = 0;
        if (!take(&wide, sizeof wide, name)) return false;
        if (wide > static_cast<std::uint64_t>(std::numeric_limits<T>::max()))
            return fail(ReadStatus::malformed, std::string(name) + " is " + std::to_string(wide));
        value = static_cast<T>(wide);
        return true;
    }
    bool count(std::size_t& value, Bound bound, const char* name) {
        std::uint64_t wide = 0;
        if (!take(&wide, sizeof wide, name)) return false;
        const std::uint64_t most = bound_of(bound);
        if (wide > most)
            return fail(ReadStatus::over_limit, std::string(name) + " is " + std::to_string(wide) + ", above the bound of " +
                                                    std::to_string(most));
        value = static_cast<std::size_t>(wide);
        return true;
    }
    bool real(float& value, const char* name) { return take(&value, sizeof value, name); }
    bool reals(float (&values)[3], const char* name) { return take(values, sizeof values, name); }
    bool text(const char*& value, const char* name) {
        std::uint64_t size = 0;
        if (!take(&size, sizeof size, name)) return false;
        if (size > k_max_text_bytes)
            return fail(ReadStatus::malformed, std::string(name) + " is " + std::to_string(size) + " bytes, more than " +
                                                   std::to_string(k_max_text_bytes));
        std::string& t = reply_.texts.emplace_back(static_cast<std::size_t>(size), '\0');
        if (!take(t.data(), t.size(), name)) return false;
        if (t.find('\0') != std::string::npos) return fail(ReadStatus::malformed, std::string(name) + " holds a NUL byte");
        value = t.c_str();
        return true;
    }
    template <class T>
    bool array(const T*& values, std::size_t count, unsigned components, Need need, const char* name) {
        std::uint8_t present = 0;
        if (!take(&present, 1, name)) return false;
        if (present > 1 || (need == Need::required && present == 0))
            return fail(ReadStatus::malformed, std::string(name) + ": presence byte " + std::to_string(present));
        values = nullptr;
        if (present == 0) return true;
        std::vector<T>& v = storage<T>().emplace_back();
        if (!fill(v, count * components, name)) return false;
        static const T k_none{};  // a present array of no entries is present still
        values = v.empty() ? &k_none : v.data();
        return true;
    }
    template <class T, class Each>
    bool records(const T*& values, std::size_t count, const Each& each) {
        std::vector<T>& v = records_of<T>();
        v.assign(count, T{});
        for (T& record : v)
            if (!each(record)) return false;
        values = v.data();
        return true;
    }
    bool opening() {
        char magic[sizeof k_magic] = {};
        std::uint32_t version = 0;
        if (!take(magic, sizeof magic, "the opening")) return false;
        if (std::memcmp(magic, k_magic, sizeof magic) != 0)
            return fail(ReadStatus::malformed, "it does not open with mmmA (not a reply of mmm's assimp reader)");
        if (!take(&version, sizeof version, "version")) return false;
        if (version != k_version)
            return fail(ReadStatus::malformed, "wire version " + std::to_string(version) + ", this mmm reads " + std::to_string(k_version));
        const char* importer = nullptr;
        if (!text(importer, "importer")) return false;
        reply_.importer = importer;
        return true;
    }
    bool end() {
        char end[sizeof k_end] = {};
        if (!take(end, sizeof end, "the end mark")) return false;
        if (std::memcmp(end, k_end, sizeof end) != 0) return fail(ReadStatus::malformed, "the scene does not end with end.");
        if (!source_.at_end()) return fail(ReadStatus::malformed, "bytes follow the end of the scene");
        return true;
    }
    bool fail(ReadStatus status, std::string why) {
        result = {status, std::move(why)};
        return false;
    }

private:
    bool take(void* data, std::size_t size, const char* name) {
        if (size == 0 || source_.read(data, size)) return true;
        return fail(ReadStatus::truncated, std::string("it ends inside ") + name);
    }
    std::uint64_t bound_of(Bound bound) const {
        switch (bound) {
            case Bound::vertices: return bounds_.max_vertices;
            case Bound::triangles: return bounds_.max_triangles;
            case Bound::materials: return bounds_.max_materials;
            case Bound::shapes:  // shapes × vertices within the vertex bound, as the module holds them
                return std::min<std::uint64_t>(k_max_shapes, bounds_.max_vertices / std::max<std::uint64_t>(reply_.scene.vertex_count, 1));
            case Bound::notes: return k_max_notes;
        }
        return 0;
    }
    /// Reads `total` values into `v`, growing it as they arrive (doubling from 1 MiB), so the
    /// memory spent follows the bytes received rather than the count claimed.
    template <class T>
    bool fill(std::vector<T>& v, std::size_t total, const char* name) {
        constexpr std::size_t k_first = (std::size_t{1} << 20) / sizeof(T);
        while (v.size() < total) {
            const std::size_t at = v.size();
            const std::size_t step = std::min(total - at, std::max(k_first, at));
            v.resize(at + step);
            if (!take(v.data() + at, step * sizeof(T), name)) return false;
        }
        return true;
    }
    template <class T>
    std::deque<std::vector<T>>& storage() {
        if constexpr (std::is_same_v<T, float>) return reply_.float_arrays;
        else if constexpr (std::is_same_v<T, std::uint32_t>) return reply_.uint_arrays;
        else return reply_.int_arrays;
    }
    template <class T>
    std::vector<T>& records_of() {
        if constexpr (std::is_same_v<T, mmm_assimp_material>) return reply_.materials;
        else if constexpr (std::is_same_v<T, mmm_assimp_shape>) return reply_.shapes;
        else return reply_.notes;
    }

    Source& source_;
    const Bounds& bounds_;
    Reply& reply_;
};

/// What no writer writes even within the counts: a status or flag of another value, an index past
/// the vertices, a material past the materials.
ReadResult check(const mmm_assimp_scene& s) {
    if (s.status < 0 || s.status > 3) return {ReadStatus::malformed, "status is " + std::to_string(s.status)};
    for (std::size_t i = 0; i < s.note_count; ++i) {
        const mmm_assimp_note& n = s.notes[i];
        if (n.error > 1 || n.code < 0 || n.code > MMM_ASSIMP_NOTE_TOO_LARGE || n.line > 0x7fffffff || n.column > 0x7fffffff)
            return {ReadStatus::malformed, "note " + std::to_string(i) + " has severity " + std::to_string(n.error) + ", code " +
                                               std::to_string(n.code) + ", line " + std::to_string(n.line) + ", column " +
                                               std::to_string(n.column)};
    }
    if (s.normals_generated > 1) return {ReadStatus::malformed, "normals generated is " + std::to_string(s.normals_generated)};
    for (std::size_t i = 0; i < 3 * s.triangle_count; ++i)
        if (s.indices[i] >= s.vertex_count)
            return {ReadStatus::malformed, "index " + std::to_string(i) + " is " + std::to_string(s.indices[i]) + ", past the " +
                                               std::to_string(s.vertex_count) + " vertices"};
    for (std::size_t t = 0; t < s.triangle_count; ++t) {
        const std::int32_t m = s.triangle_material[t];
        if (m < -1 || (m >= 0 && static_cast<std::size_t>(m) >= s.material_count))
            return {ReadStatus::malformed, "triangle " + std::to_string(t) + " has material " + std::to_string(m) + " of " +
                                               std::to_string(s.material_count)};
    }
    return {};
}

}  // namespace

bool StringSink::write(const void* data, std::size_t size) {
    bytes.append(static_cast<const char*>(data), size);
    return true;
}

bool StringSource::read(void* data, std::size_t size) {
    if (size > rest_.size()) {
        rest_ = {};
        return false;
    }
    std::memcpy(data, rest_.data(), size);
    rest_.remove_prefix(size);
    return true;
}

bool write_opening(Sink& sink, const char* importer) { return Writer(sink).opening(importer); }

bool write_scene(Sink& sink, const mmm_assimp_scene& scene) {
    Writer writer(sink);
    mmm_assimp_scene fields = scene;  // transfer takes the fields by reference; the writer only reads them
    return transfer(writer, fields) && writer.end();
}

ReadResult read_opening(Source& source, Reply& reply) {
    const Bounds none;
    Reader reader(source, none, reply);
    reader.opening();
    return reader.result;
}

ReadResult read_scene(Source& source, const Bounds& bounds, Reply& reply) {
    Reader reader(source, bounds, reply);
    try {
        if (!transfer(reader, reply.scene) || !reader.end()) return reader.result;
    } catch (const std::bad_alloc&) {
        return {ReadStatus::over_limit, "its arrays need more memory than this process can allocate"};
    }
    return check(reply.scene);
}

}  // namespace mmm::assimp_wire
