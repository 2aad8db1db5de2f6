// A Collada file's morph controllers (collada_morph.hpp): checked and rewritten before assimp
// reads the file, placed on assimp's meshes after. What assimp 5.2 does, read in its source
// (code/AssetLib/Collada/ColladaParser.cpp, ColladaLoader.cpp), and what this file mirrors:
//
// - ColladaParser::ReadPrimitives makes one vertex per corner of each primitive element of a
//   <mesh>, in document order: <triangles>, <lines>, <polylist> (vcount corners each) as their
//   <p> lists them; <polygons> and <trifans> one face per <p>; <tristrips> one triangle per
//   index after the second, every odd one's first two corners swapped; <linestrips> one segment
//   per index after the first. Each corner's attributes come from the accessors through its
//   indices; its position from the <vertices> POSITION source at the corner's VERTEX index.
// - ColladaLoader::BuildMeshesForNode makes an aiMesh of each primitive element that has faces,
//   its vertices the element's corners in order, named after the geometry's id.
// - Triangulate and SortByPType keep those vertices (and carry anim meshes along), so an
//   aiAnimMesh built in the importer's vertex order stays in the drawn mesh's order.
//
// The morph itself, COLLADA 1.4.1 and 1.5 <morph method>: NORMALIZED (the default) is
// (1 - Σw) Base + Σ w Target, targets absolute, which is mmm's blend shapes' base + Σ w (T - B);
// RELATIVE is Base + Σ w Target, targets offsets, so a RELATIVE target's absolute shape is
// Base + Target.
#include "collada_morph.hpp"

#include <assimp/fast_atof.h>
#include <assimp/ParsingUtils.h>
#include <assimp/StringUtils.h>
#include <assimp/anim.h>
#include <assimp/mesh.h>
#include <assimp/scene.h>

#include <pugixml.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <exception>
#include <map>
#include <stdexcept>
#include <set>
#include <utility>

#include "mmm_assimp.h"

namespace mmm::collada_morph {

namespace {
constexpr std::size_t k_max_notes = 32;
}  // namespace

/// A morph target: its shape's name, default weight and geometry.
struct Target {
    std::string name;
    float weight = 0.0f;
    pugi::xml_node geometry;
};

/// A morph controller whose targets are placed after assimp's read.
struct Controller {
    std::string id, stand_in;
    pugi::xml_node base;  ///< the base <geometry>
    bool relative = false;
    std::vector<Target> targets;
    std::uint64_t line = 0, column = 0;  ///< of its <morph>
};

struct Morphs::State {
    pugi::xml_document doc;
    std::string_view text;  ///< the file's text, during prepare only (for locations)
    std::map<std::string, pugi::xml_node> geometries, controllers, sources, arrays;
    std::set<std::string> ids;
    std::vector<Controller> controllers_read;
    std::map<std::string, std::vector<float>> floats;  ///< float_array id -> values, parsed once
};

namespace {

/// `s` in single quotes, at most 200 bytes of it.
std::string q(std::string_view s) {
    std::string out(1, '\'');
    out.append(s.substr(0, 200));
    out.append(s.size() > 200 ? "…'" : "'");
    return out;
}

bool starts_with_hash(const char* uri) { return uri != nullptr && uri[0] == '#'; }

/// One element after another in document order, without recursion (a hostile file nests deep).
template <class Visit>
void walk(pugi::xml_node root, const Visit& visit) {
    for (pugi::xml_node n = root.first_child(); n;) {
        if (n.type() == pugi::node_element) visit(n);
        if (n.first_child()) {
            n = n.first_child();
            continue;
        }
        while (n && !n.next_sibling() && n != root) n = n.parent();
        if (!n || n == root) break;
        n = n.next_sibling();
    }
}

// ---- the accessors and arrays, read as assimp reads them ---------------------------------

/// A <source>'s accessor over its float array (ColladaParser::ReadAccessor): value i, component
/// c is values[offset + i * stride + sub[c]], the sub-offsets those of the params named X, Y, Z.
struct Accessor {
    const std::vector<float>* values = nullptr;
    std::uint64_t offset = 0, stride = 1, count = 0;
    std::array<std::uint64_t, 3> sub{0, 0, 0};

    bool get(std::uint64_t i, aiVector3D& out) const {
        if (values == nullptr || i >= count) return false;
        const std::uint64_t first = offset + i * stride;
        float v[3];
        for (std::size_t c = 0; c < 3; ++c) {
            const std::uint64_t at = first + sub[c];
            if (at >= values->size()) return false;
            v[c] = (*values)[static_cast<std::size_t>(at)];
        }
        out = aiVector3D(v[0], v[1], v[2]);
        return true;
    }
};

/// What assimp's number reader throws here (its own DeadlyImportError is not exported by the
/// shared library): the reader's arguments describe the text, which is not repeated.
struct NumberError : std::runtime_error {
    template <class... Parts>
    explicit NumberError(Parts&&...) : std::runtime_error("a number too long or malformed") {}
};

/// A float_array's values as ColladaParser::ReadDataArray reads them: `count` numbers by assimp's
/// own fast_atoreal_move from the trimmed text (so they are the very floats of assimp's meshes).
/// False when the array cannot be read, also where assimp's reader throws (a number too long or
/// malformed): the callers turn that into a located note.
bool read_floats(pugi::xml_node array, std::vector<float>& out) {
    const unsigned count = array.attribute("count").as_uint();
    std::string raw = array.text().as_string();
    const std::string text = ai_trim(raw);
    if (count > text.size()) return false;  // every value takes a byte at least: assimp refuses it too
    out.reserve(count);
    const char* c = text.c_str();
    try {
        for (unsigned i = 0; i < count; ++i) {
            if (*c == 0) return false;
            ai_real value = 0;
            c = Assimp::fast_atoreal_move<ai_real, NumberError>(c, value);
            out.push_back(static_cast<float>(value));
            Assimp::SkipSpacesAndLineEnd(&c);
        }
    } catch (const NumberError&) {
        return false;
    }
    return true;
}

bool accessor_of(Morphs::State& st, const char* uri, Accessor& acc) {
    if (!starts_with_hash(uri)) return false;
    const auto source = st.sources.find(uri + 1);
    if (source == st.sources.end()) return false;
    const pugi::xml_node accessor = source->second.child("technique_common").child("accessor");
    if (!accessor || !starts_with_hash(accessor.attribute("source").value())) return false;
    const std::string array_id = accessor.attribute("source").value() + 1;
    auto cached = st.floats.find(array_id);
    if (cached == st.floats.end()) {
        const auto array = st.arrays.find(array_id);
        if (array == st.arrays.end() || std::strcmp(array->second.name(), "float_array") != 0) return false;
        std::vector<float> values;
        if (!read_floats(array->second, values)) return false;
        cached = st.floats.emplace(array_id, std::move(values)).first;
    }
    const int count = accessor.attribute("count").as_int();
    if (count < 0) return false;
    acc.values = &cached->second;
    acc.count = static_cast<std::uint64_t>(count);
    acc.offset = accessor.attribute("offset").as_uint(0);
    acc.stride = accessor.attribute("stride").as_uint(1);
    std::size_t param = 0;
    for (pugi::xml_node p = accessor.child("param"); p; p = p.next_sibling("param"), ++param) {
        const std::string_view n = p.attribute("name").value();
        if (n == "X" || n == "R" || n == "S" || n == "U") acc.sub[0] = param;
        if (n == "Y" || n == "G" || n == "T" || n == "V") acc.sub[1] = param;
        if (n == "Z" || n == "B" || n == "P") acc.sub[2] = param;
    }
    return true;
}

/// The accessor of the POSITION input of a geometry's <vertices> (false when it has none).
bool positions_of(Morphs::State& st, pugi::xml_node geometry, Accessor& acc) {
    for (pugi::xml_node in : geometry.child("mesh").child("vertices").children("input"))
        if (std::string_view(in.attribute("semantic").value()) == "POSITION") return accessor_of(st, in.attribute("source").value(), acc);
    return false;
}

// ---- the corners assimp makes of a <mesh> -------------------------------------------------

/// The vertices ColladaParser makes of a geometry: per corner, its position index (and normal,
/// when the geometry has normals at every corner); the primitive elements with faces, each one
/// aiMesh, as ranges of corners.
struct Corners {
    std::vector<std::uint32_t> position;
    std::vector<aiVector3D> normal;
    std::vector<std::pair<std::size_t, std::size_t>> meshes;  ///< first corner, corner count
    Accessor positions;
};

bool valid_semantic(std::string_view s) {
    return s == "POSITION" || s == "TEXCOORD" || s == "NORMAL" || s == "COLOR" || s == "VERTEX" || s == "BINORMAL" ||
           s == "TEXBINORMAL" || s == "TANGENT" || s == "TEXTANGENT";
}

enum class Kind { none, lines, linestrips, polygons, polylist, triangles, trifans, tristrips };

Kind kind_of(std::string_view n) {
    if (n == "lines") return Kind::lines;
    if (n == "linestrips") return Kind::linestrips;
    if (n == "polygons") return Kind::polygons;
    if (n == "polylist") return Kind::polylist;
    if (n == "triangles") return Kind::triangles;
    if (n == "trifans") return Kind::trifans;
    if (n == "tristrips") return Kind::tristrips;
    return Kind::none;
}

/// Whitespace-separated unsigned numbers as assimp reads them (strtoul10 / strtol10, negative
/// ones as 0); false at anything else (a byte that would not advance assimp's reader).
bool read_indices(const char* c, std::size_t limit, std::vector<std::uint64_t>& out, bool signed_values) {
    Assimp::SkipSpacesAndLineEnd(&c);
    while (*c != 0) {
        if (out.size() >= limit) return false;
        const char* before = c;
        if (signed_values) {
            const int v = Assimp::strtol10(c, &c);
            out.push_back(static_cast<std::uint64_t>(std::max(0, v)));
        } else {
            out.push_back(Assimp::strtoul10(c, &c));
        }
        if (c == before || (*c != 0 && !Assimp::IsSpaceOrNewLine(*c))) return false;
        Assimp::SkipSpacesAndLineEnd(&c);
    }
    return true;
}

class CornerBuilder {
public:
    CornerBuilder(Morphs::State& st, std::uint64_t max_corners) : st_(st), max_corners_(max_corners) {}

    /// False (and `why`) where assimp would refuse the file or mmm cannot follow it.
    bool build(pugi::xml_node geometry, Corners& out, std::string& why) {
        const pugi::xml_node mesh = geometry.child("mesh");
        const pugi::xml_node vertices = mesh.child("vertices");
        if (!mesh || !vertices) return no(why, "it has no <mesh> with <vertices>");
        vertex_id_ = vertices.attribute("id").value();
        bool have_position = false;
        for (pugi::xml_node in : vertices.children("input")) {
            const std::string_view s = in.attribute("semantic").value();
            if (s == "POSITION") {
                if (have_position || !accessor_of(st_, in.attribute("source").value(), out.positions))
                    return no(why, "its <vertices> POSITION input cannot be read");
                have_position = true;
            } else if (s == "NORMAL") {
                if (vertex_normals_.values != nullptr || !accessor_of(st_, in.attribute("source").value(), vertex_normals_))
                    return no(why, "its <vertices> NORMAL input cannot be read");
            }
        }
        if (!have_position) return no(why, "its <vertices> has no POSITION input");
        out_ = &out;
        all_normals_ = true;
        for (pugi::xml_node e = mesh.first_child(); e; e = e.next_sibling()) {
            const Kind kind = kind_of(e.name());
            if (kind == Kind::none) continue;
            const std::size_t first = out.position.size();
            std::uint64_t faces = 0;
            if (!element(e, kind, faces, why)) return false;
            if (faces > 0) out.meshes.emplace_back(first, out.position.size() - first);
        }
        if (!all_normals_) out.normal.clear();
        return true;
    }

private:
    static bool no(std::string& why, const char* what) {
        why = what;
        return false;
    }

    bool element(pugi::xml_node e, Kind kind, std::uint64_t& faces, std::string& why) {
        const unsigned count = e.attribute("count").as_uint();
        std::uint64_t offsets = 1, vertex_offset = ~std::uint64_t{0}, normal_offset = ~std::uint64_t{0};
        Accessor normals;
        for (pugi::xml_node in : e.children("input")) {
            const std::string_view s = in.attribute("semantic").value();
            if (!valid_semantic(s)) continue;  // assimp drops such an input, and its offset with it
            const std::uint64_t offset = in.attribute("offset").as_uint();
            offsets = std::max(offsets, offset + 1);
            if (s == "VERTEX") {
                const char* uri = in.attribute("source").value();
                if (!starts_with_hash(uri) || vertex_id_ != uri + 1) return no(why, "a VERTEX input names other <vertices>");
                vertex_offset = offset;
            } else if (s == "NORMAL") {
                if (normals.values != nullptr || vertex_normals_.values != nullptr ||
                    !accessor_of(st_, in.attribute("source").value(), normals))
                    return no(why, "a primitive's NORMAL input cannot be read");
                normal_offset = offset;
            }
        }
        if (vertex_offset == ~std::uint64_t{0}) return no(why, "a primitive element has no VERTEX input");
        std::vector<std::uint64_t> vcount;
        if (const pugi::xml_node v = e.child("vcount"); v && count > 0) {
            if (!read_indices(v.text().as_string(), count, vcount, false) || vcount.size() < count)
                return no(why, "a <vcount> does not hold count numbers");
            vcount.resize(count);
        }
        if (kind == Kind::polylist && vcount.size() != count) return no(why, "a <polylist> has no <vcount> of count numbers");
        if (e.child("ph")) return no(why, "a polygon has holes (<ph>)");
        for (pugi::xml_node p = e.child("p"); p; p = p.next_sibling("p")) {
            std::vector<std::uint64_t> indices;
            const std::string_view text = p.text().as_string();
            if (count > 0 && !read_indices(text.data(), text.size() + 1, indices, true)) return no(why, "a <p> holds more than numbers");
            if (!primitive(kind, count, vcount, indices, offsets, vertex_offset, normal_offset, normals, faces, why)) return false;
        }
        return true;
    }

    bool primitive(Kind kind, std::uint64_t count, const std::vector<std::uint64_t>& vcount, const std::vector<std::uint64_t>& indices,
                   std::uint64_t offsets, std::uint64_t vertex_offset, std::uint64_t normal_offset, const Accessor& normals,
                   std::uint64_t& faces, std::string& why) {
        // The index count assimp expects (ColladaParser::ReadPrimitives), else it refuses the file.
        if (offsets > indices.size() + 1) return no(why, "a primitive's input offsets exceed its indices");
        std::uint64_t expected = 0;
        if (kind == Kind::polylist)
            for (const std::uint64_t n : vcount) expected += n;
        if (kind == Kind::lines) expected = 2 * count;
        if (kind == Kind::triangles) expected = 3 * count;
        if ((expected > 0 && indices.size() != expected * offsets) || (expected == 0 && indices.size() % offsets != 0))
            return no(why, "a <p> holds another number of indices than its element says");
        const std::uint64_t points = indices.size() / offsets;
        const auto corner = [&](std::uint64_t at) {  // `at`: the corner's first index in `indices`
            if (at + vertex_offset >= indices.size() || out_->position.size() >= max_corners_) return false;
            const std::uint64_t position = indices[at + vertex_offset];
            aiVector3D unused;
            if (!out_->positions.get(position, unused)) return false;
            out_->position.push_back(static_cast<std::uint32_t>(position));
            aiVector3D n;
            const bool has = normals.values != nullptr ? at + normal_offset < indices.size() && normals.get(indices[at + normal_offset], n)
                                                       : vertex_normals_.values != nullptr && vertex_normals_.get(position, n);
            all_normals_ = all_normals_ && has;
            out_->normal.push_back(n);
            return true;
        };
        bool ok = true;
        switch (kind) {
            case Kind::lines:
            case Kind::triangles: {
                const std::uint64_t n = kind == Kind::lines ? 2 : 3;
                for (std::uint64_t f = 0; f < count && ok; ++f, ++faces)
                    for (std::uint64_t v = 0; v < n && ok; ++v) ok = corner((f * n + v) * offsets);
                break;
            }
            case Kind::polylist: {
                std::uint64_t start = 0;
                for (std::uint64_t f = 0; f < count && ok; ++f, ++faces) {
                    for (std::uint64_t v = 0; v < vcount[f] && ok; ++v) ok = corner((start + v) * offsets);
                    start += vcount[f];
                }
                break;
            }
            case Kind::polygons:
            case Kind::trifans:
                for (std::uint64_t v = 0; v < points && ok; ++v) ok = corner(v * offsets);
                ++faces;
                break;
            case Kind::tristrips:
                if (points < 2) return no(why, "a <tristrips> strip has fewer than 2 corners");
                for (std::uint64_t t = 0; t + 2 < points && ok; ++t, ++faces) {
                    const std::uint64_t a = t % 2 == 0 ? t : t + 1, b = t % 2 == 0 ? t + 1 : t;
                    ok = corner(a * offsets) && corner(b * offsets) && corner((t + 2) * offsets);
                }
                break;
            case Kind::linestrips:
                if (points < 1) return no(why, "a <linestrips> strip has no corner");
                for (std::uint64_t t = 0; t + 1 < points && ok; ++t, ++faces) ok = corner(t * offsets) && corner((t + 1) * offsets);
                break;
            case Kind::none: break;
        }
        return ok || no(why, "a corner's index lies outside its source, or the corners are too many");
    }

    Morphs::State& st_;
    std::uint64_t max_corners_;
    std::string vertex_id_;
    Accessor vertex_normals_;
    Corners* out_ = nullptr;
    bool all_normals_ = true;
};

bool same_bits(const aiVector3D& a, const aiVector3D& b) {
    return std::memcmp(&a.x, &b.x, sizeof(float)) == 0 && std::memcmp(&a.y, &b.y, sizeof(float)) == 0 &&
           std::memcmp(&a.z, &b.z, sizeof(float)) == 0;
}

aiVector3D unit(const aiVector3D& v, const aiVector3D& otherwise) {
    const float len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    return len > 0.0f && std::isfinite(len) ? aiVector3D(v.x / len, v.y / len, v.z / len) : otherwise;
}

}  // namespace

Morphs::Morphs() : state_(std::make_unique<State>()) {}
Morphs::~Morphs() = default;

namespace {

/// Locations and notes of one prepare or attach.
class Reporter {
public:
    Reporter(std::string_view text, std::vector<Note>& notes) : text_(text), notes_(notes) {}

    /// Line and byte column of an element's '<' (0, 0 when pugixml does not know it).
    std::pair<std::uint64_t, std::uint64_t> where(pugi::xml_node n) const {
        const std::ptrdiff_t name = n.offset_debug();
        if (name <= 0 || static_cast<std::size_t>(name) > text_.size()) return {0, 0};
        const std::size_t at = static_cast<std::size_t>(name) - 1;
        const std::string_view before = text_.substr(0, at);
        const std::size_t line_start = before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1;
        return {1 + static_cast<std::uint64_t>(std::count(before.begin(), before.end(), '\n')), at - line_start + 1};
    }
    void note(bool error, int code, std::pair<std::uint64_t, std::uint64_t> at, std::string message) {
        if (notes_.size() < k_max_notes) notes_.push_back(Note{error, code, at.first, at.second, std::move(message)});
    }
    bool error(pugi::xml_node n, std::string message) {
        note(true, MMM_ASSIMP_NOTE_MALFORMED, where(n), std::move(message));
        return false;
    }

private:
    std::string_view text_;
    std::vector<Note>& notes_;
};

/// Where a morph controller's base leads: a geometry (the targets are read), or a skin whose
/// chain of sources ends in a geometry (drawn, its targets not read).
struct Base {
    pugi::xml_node geometry;
    std::string skin;  ///< the skin controller the morph's source names, when it is one
};

bool resolve_base(Morphs::State& st, Reporter& report, const std::string& id, pugi::xml_node morph, Base& out) {
    const std::string who = "morph controller " + q(id);
    const char* uri = morph.attribute("source").value();
    if (!starts_with_hash(uri)) return report.error(morph, who + " has no source=\"#id\" naming its base mesh");
    std::string ref = uri + 1;
    if (ref == id) return report.error(morph, who + " names itself as its base (source=\"#" + ref + "\")");
    std::string path = id;
    for (std::size_t step = 0; step <= st.controllers.size(); ++step) {
        if (const auto g = st.geometries.find(ref); g != st.geometries.end()) {
            out.geometry = g->second;
            return true;
        }
        const auto c = st.controllers.find(ref);
        if (c == st.controllers.end()) return report.error(morph, who + ": its source '#" + ref + "' names no geometry or controller");
        path += " → " + ref;
        if (c->second.child("morph"))
            return report.error(morph, who + ": its base " + q(ref) + " is a morph controller (a morph's base is a mesh or a skin of one)");
        const char* next = c->second.child("skin").attribute("source").value();
        if (!starts_with_hash(next)) return report.error(morph, who + ": its base " + q(ref) + " is a controller with no skin source");
        if (out.skin.empty()) out.skin = ref;
        ref = next + 1;
        if (ref == id || path.find(" → " + ref + " →") != std::string::npos || path.ends_with(" → " + ref))
            return report.error(morph, who + ": its base leads back to it, a cycle (" + path + " → " + ref + ")");
    }
    return report.error(morph, who + ": its base's skin sources do not end");
}

/// The whitespace-separated words of an array's text, checked against its count attribute.
bool words_of(Reporter& report, const std::string& who, pugi::xml_node array, std::vector<std::string>& out) {
    const std::string_view text = array.text().as_string();
    for (std::size_t i = 0; i < text.size();) {
        while (i < text.size() && Assimp::IsSpaceOrNewLine(text[i])) ++i;
        std::size_t j = i;
        while (j < text.size() && !Assimp::IsSpaceOrNewLine(text[j])) ++j;
        if (j > i) out.emplace_back(text.substr(i, j - i));
        i = j;
    }
    const pugi::xml_attribute count = array.attribute("count");
    if (count && count.as_ullong() != out.size())
        return report.error(array, who + ": " + array.name() + " " + q(array.attribute("id").value()) + " has count=\"" +
                                       count.value() + "\" but holds " + std::to_string(out.size()) + " values");
    return true;
}

/// The array of the source a <targets> input names.
pugi::xml_node input_array(Morphs::State& st, Reporter& report, const std::string& who, pugi::xml_node input, const char* kind,
                           std::initializer_list<const char*> array_names) {
    const char* uri = input.attribute("source").value();
    const auto source = starts_with_hash(uri) ? st.sources.find(uri + 1) : st.sources.end();
    if (source == st.sources.end()) {
        report.error(input, who + ": its " + kind + " input's source " + q(uri) + " names no <source>");
        return {};
    }
    for (const char* name : array_names)
        if (const pugi::xml_node a = source->second.child(name)) return a;
    report.error(source->second, who + ": its " + kind + " source " + q(uri + 1) + " has no " + *array_names.begin());
    return {};
}

bool read_controller(Morphs::State& st, Reporter& report, const std::string& id, pugi::xml_node morph, Base& base, Controller& out) {
    const std::string who = "morph controller " + q(id);
    if (!resolve_base(st, report, id, morph, base)) return false;
    const std::string_view method = morph.attribute("method").value();
    if (!method.empty() && method != "NORMALIZED" && method != "RELATIVE")
        return report.error(morph, who + ": method " + q(method) + " is neither NORMALIZED nor RELATIVE");
    out.relative = method == "RELATIVE";
    const pugi::xml_node targets = morph.child("targets");
    if (!targets) return report.error(morph, who + " has no <targets>");
    pugi::xml_node target_input, weight_input;
    for (pugi::xml_node in : targets.children("input")) {
        const std::string_view s = in.attribute("semantic").value();
        if (s != "MORPH_TARGET" && s != "MORPH_WEIGHT") continue;
        pugi::xml_node& slot = s == "MORPH_TARGET" ? target_input : weight_input;
        if (slot) return report.error(in, who + ": <targets> has two " + std::string(s) + " inputs");
        slot = in;
    }
    if (!target_input) return report.error(targets, who + ": <targets> has no MORPH_TARGET input");
    if (!weight_input) return report.error(targets, who + ": <targets> has no MORPH_WEIGHT input");
    const pugi::xml_node ids = input_array(st, report, who, target_input, "MORPH_TARGET", {"IDREF_array", "Name_array"});
    if (!ids) return false;
    const pugi::xml_node weights = input_array(st, report, who, weight_input, "MORPH_WEIGHT", {"float_array"});
    if (!weights) return false;
    std::vector<std::string> target_ids, weight_words;
    if (!words_of(report, who, ids, target_ids) || !words_of(report, who, weights, weight_words)) return false;
    if (target_ids.size() != weight_words.size())
        return report.error(targets, who + " has " + std::to_string(target_ids.size()) + " targets (MORPH_TARGET) and " +
                                         std::to_string(weight_words.size()) + " weights (MORPH_WEIGHT)");
    Accessor base_positions;
    const bool base_counted = base.geometry && positions_of(st, base.geometry, base_positions);
    for (std::size_t i = 0; i < target_ids.size(); ++i) {
        Target t;
        const std::string& w = weight_words[i];
        const std::size_t sign = w.size() > 1 && w[0] == '+' ? 1 : 0;  // xs:double allows a '+', from_chars does not
        const auto parsed = std::from_chars(w.data() + sign, w.data() + w.size(), t.weight);
        if (parsed.ec != std::errc() || parsed.ptr != w.data() + w.size() || (sign == 1 && (w[1] == '-' || w[1] == '+')))
            return report.error(weights, who + ": weight " + std::to_string(i) + " " + q(w) + " is not a number");
        const auto g = st.geometries.find(target_ids[i]);
        if (g == st.geometries.end()) {
            const bool controller = st.controllers.count(target_ids[i]) != 0;
            return report.error(ids, who + ": target " + q(target_ids[i]) +
                                         (controller ? " is a controller, not a geometry" : " names no geometry"));
        }
        t.geometry = g->second;
        t.name = g->second.attribute("name").value();
        if (t.name.empty()) t.name = target_ids[i];
        if (t.name.size() >= MAXLEN) return report.error(g->second, who + ": target " + q(target_ids[i]) + "'s name is too long");
        Accessor target_positions;
        if (!positions_of(st, t.geometry, target_positions))
            return report.error(g->second, who + ": target " + q(target_ids[i]) + " has no POSITION input in its <vertices>");
        if (base_counted && target_positions.count != base_positions.count)
            return report.error(g->second, who + ": target " + q(t.name) + " has " + std::to_string(target_positions.count) +
                                               " vertices; its base " + q(base.geometry.attribute("id").value()) + " has " +
                                               std::to_string(base_positions.count));
        out.targets.push_back(std::move(t));
    }
    return true;
}

std::string fresh_id(std::set<std::string>& ids, const std::string& from) {
    std::string id = from + "-mmm-base";
    for (unsigned n = 2; ids.count(id) != 0; ++n) id = from + "-mmm-base-" + std::to_string(n);
    ids.insert(id);
    return id;
}

/// The bytes of a geometry's primitives (what a stand-in copies: its sources stay shared).
std::uint64_t primitive_bytes(pugi::xml_node geometry) {
    std::uint64_t bytes = 0;
    for (pugi::xml_node e = geometry.child("mesh").first_child(); e; e = e.next_sibling())
        for (pugi::xml_node c = e.first_child(); c; c = c.next_sibling()) bytes += std::strlen(c.text().as_string()) + 16;
    return bytes;
}

struct StringWriter final : pugi::xml_writer {
    std::string& out;
    explicit StringWriter(std::string& o) : out(o) {}
    void write(const void* data, std::size_t size) override { out.append(static_cast<const char*>(data), size); }
};

}  // namespace

bool Morphs::prepare(std::string_view text, std::uint64_t max_shapes) {
    State& st = *state_;
    // As assimp's XmlParser reads it: the text up to its first NUL, as UTF-8, parse_full.
    const std::size_t length = std::min(text.size(), static_cast<std::size_t>(std::find(text.begin(), text.end(), '\0') - text.begin()));
    if (!st.doc.load_buffer(text.data(), length, pugi::parse_full, pugi::encoding_utf8)) return true;  // assimp says why
    st.text = text.substr(0, length);
    Reporter report(st.text, notes_);
    const pugi::xml_node root = st.doc.child("COLLADA");
    std::vector<std::pair<std::string, pugi::xml_node>> morphs;  // controller id, <controller>
    walk(st.doc, [&](pugi::xml_node n) {
        const char* id = n.attribute("id").value();
        if (*id != 0) st.ids.insert(id);
        const std::string_view name = n.name();
        if (name == "source" && *id != 0) st.sources[id] = n;
        if ((name == "float_array" || name == "IDREF_array" || name == "Name_array") && *id != 0) st.arrays[id] = n;
    });
    for (pugi::xml_node lib : root.children("library_geometries"))
        for (pugi::xml_node g : lib.children("geometry")) st.geometries.emplace(g.attribute("id").value(), g);
    for (pugi::xml_node lib : root.children("library_controllers"))
        for (pugi::xml_node c : lib.children("controller")) {
            const char* id = c.attribute("id").value();
            if (*id == 0) continue;  // assimp reads no controller without an id; nothing can instance it
            st.controllers[id] = c;
            if (c.child("morph")) morphs.emplace_back(id, c);
        }
    if (morphs.empty()) return true;
    // Check every controller; an error in any refuses the file.
    std::vector<Base> bases(morphs.size());
    std::uint64_t shapes = 0, copied = 0;
    bool ok = true;
    for (std::size_t i = 0; i < morphs.size(); ++i) {
        Controller c;
        c.id = morphs[i].first;
        const pugi::xml_node morph = morphs[i].second.child("morph");
        std::tie(c.line, c.column) = report.where(morph);
        if (!read_controller(st, report, c.id, morph, bases[i], c)) {
            ok = false;
            continue;
        }
        shapes += c.targets.size();
        if (bases[i].skin.empty()) copied += primitive_bytes(bases[i].geometry);
        if (!bases[i].skin.empty()) {
            report.note(false, MMM_ASSIMP_NOTE_IGNORED, {c.line, c.column},
                        "morph controller " + q(c.id) + ": its base is the skin controller " + q(bases[i].skin) +
                            "; mmm reads the targets of morphs over meshes only: the skin's mesh is drawn without them");
            c.targets.clear();
        } else {
            c.base = bases[i].geometry;
        }
        st.controllers_read.push_back(std::move(c));
    }
    if (ok && shapes > max_shapes) {
        report.note(true, MMM_ASSIMP_NOTE_TOO_LARGE, {0, 0},
                    "the file's morph controllers have " + std::to_string(shapes) + " targets, more than " + std::to_string(max_shapes));
        ok = false;
    }
    if (ok && copied > text.size()) {
        report.note(true, MMM_ASSIMP_NOTE_TOO_LARGE, {0, 0},
                    "the file's morph controllers would copy " + std::to_string(copied) +
                        " bytes of their base meshes' primitives, more than the file's " + std::to_string(text.size()));
        ok = false;
    }
    if (!ok) return false;
    // Rewrite: each morph controller becomes a stand-in copy of its base (or, over a skin, the
    // skin itself), every reference to it a reference to that, and the controller goes.
    std::map<std::string, std::string> replacement;  // "#controller" -> "#stand-in"
    for (std::size_t i = 0; i < morphs.size(); ++i) {
        Controller& c = st.controllers_read[i];
        if (c.base) {
            c.stand_in = fresh_id(st.ids, c.id);
            pugi::xml_node copy = c.base.parent().insert_copy_after(c.base, c.base);
            copy.attribute("id").set_value(c.stand_in.c_str());
            pugi::xml_node mesh = copy.child("mesh");
            while (pugi::xml_node s = mesh.child("source")) mesh.remove_child(s);
            replacement["#" + c.id] = "#" + c.stand_in;
        } else {
            replacement["#" + c.id] = "#" + bases[i].skin;
        }
    }
    walk(st.doc, [&](pugi::xml_node n) {
        const std::string_view name = n.name();
        pugi::xml_attribute a = name == "instance_controller" ? n.attribute("url") : name == "skin" ? n.attribute("source") : pugi::xml_attribute();
        if (!a) return;
        if (const auto r = replacement.find(a.value()); r != replacement.end()) a.set_value(r->second.c_str());
    });
    for (const auto& [id, controller] : morphs) controller.parent().remove_child(controller);
    StringWriter writer(rewritten_);
    st.doc.save(writer, "", pugi::format_raw | pugi::format_no_declaration, pugi::encoding_utf8);
    st.text = {};
    return true;
}

namespace {

/// One controller's anim meshes, built in full before any is handed to assimp's scene.
struct Pending {
    aiMesh* mesh;
    std::vector<std::vector<aiVector3D>> positions, normals;  ///< per target
};

}  // namespace

bool Morphs::attach(aiScene& scene, std::uint64_t max_vertices) {
    State& st = *state_;
    Reporter report({}, notes_);
    std::uint64_t placed = 0;
    for (const Controller& c : st.controllers_read) {
        if (c.stand_in.empty() || c.targets.empty()) continue;
        std::vector<aiMesh*> meshes;
        for (unsigned m = 0; m < scene.mNumMeshes; ++m)
            if (scene.mMeshes[m] != nullptr && std::string_view(scene.mMeshes[m]->mName.C_Str()) == c.stand_in) meshes.push_back(scene.mMeshes[m]);
        if (meshes.empty()) continue;  // not instanced: nothing to move
        const std::string who = "morph controller " + q(c.id);
        const std::string base_id = c.base.attribute("id").value();
        const auto drop = [&](const std::string& why) {
            report.note(false, MMM_ASSIMP_NOTE_IGNORED, {c.line, c.column},
                        who + ": " + why + ": its base " + q(base_id) + " is drawn without blend shapes");
        };
        std::vector<Pending> pending;
        try {
            Corners base;
            std::string why;
            if (!CornerBuilder(st, max_vertices).build(c.base, base, why)) {
                drop("mmm cannot follow its base mesh (" + why + ")");
                continue;
            }
            // Each mesh assimp made of the stand-in must be the corners rebuilt here, bit for bit.
            bool same = !base.meshes.empty();
            for (std::size_t k = 0; k < meshes.size() && same; ++k) {
                const auto [first, corners] = base.meshes[k % base.meshes.size()];
                same = meshes[k]->mNumVertices == corners && meshes[k]->mVertices != nullptr;
                for (std::size_t v = 0; v < corners && same; ++v) {
                    aiVector3D p;
                    same = base.positions.get(base.position[first + v], p) && same_bits(p, meshes[k]->mVertices[v]);
                }
            }
            if (!same) {
                drop("the vertices assimp made of its base are not those mmm rebuilt from the file");
                continue;
            }
            for (aiMesh* m : meshes) {
                if (placed + c.targets.size() * std::uint64_t{m->mNumVertices} > max_vertices) {
                    report.note(true, MMM_ASSIMP_NOTE_TOO_LARGE, {c.line, c.column},
                                "the file's morph targets would hold more than the " + std::to_string(max_vertices) + " vertices allowed");
                    return false;
                }
                placed += c.targets.size() * std::uint64_t{m->mNumVertices};
            }
            std::vector<Corners> target_corners(c.targets.size());
            bool readable = true;
            for (std::size_t t = 0; t < c.targets.size() && readable; ++t) {
                Accessor positions;
                readable = positions_of(st, c.targets[t].geometry, positions) && positions.count == base.positions.count;
                std::string unused;
                Corners& tc = target_corners[t];
                // Normals come from a target whose primitives are the base's, corner for corner.
                if (!CornerBuilder(st, max_vertices).build(c.targets[t].geometry, tc, unused) || tc.position != base.position) tc.normal.clear();
                tc.positions = positions;
            }
            for (std::size_t k = 0; k < meshes.size() && readable; ++k) {
                aiMesh* m = meshes[k];
                const auto [first, corners] = base.meshes[k % base.meshes.size()];
                Pending p{m, {}, {}};
                for (std::size_t t = 0; t < c.targets.size() && readable; ++t) {
                    const Corners& tc = target_corners[t];
                    std::vector<aiVector3D>& pos = p.positions.emplace_back(corners);
                    std::vector<aiVector3D>& nor = p.normals.emplace_back();
                    const bool with_normals = m->mNormals != nullptr && !tc.normal.empty();
                    if (with_normals) nor.resize(corners);
                    for (std::size_t v = 0; v < corners && readable; ++v) {
                        readable = tc.positions.get(base.position[first + v], pos[v]);
                        if (c.relative) pos[v] = m->mVertices[v] + pos[v];
                        if (with_normals)
                            nor[v] = c.relative ? unit(m->mNormals[v] + tc.normal[first + v], m->mNormals[v]) : tc.normal[first + v];
                    }
                }
                pending.push_back(std::move(p));
            }
            if (!readable) {
                drop("a target's positions cannot be read");
                continue;
            }
        } catch (const std::exception& e) {  // assimp's number reader throws on what it cannot read
            drop(std::string("a number cannot be read (") + e.what() + ")");
            continue;
        }
        // Hand the anim meshes over: each mesh keeps any it had, then one per target.
        for (Pending& p : pending) {
            aiMesh& m = *p.mesh;
            const unsigned had = m.mAnimMeshes != nullptr ? m.mNumAnimMeshes : 0;
            auto** all = new aiAnimMesh*[had + c.targets.size()];
            std::copy(m.mAnimMeshes, m.mAnimMeshes + had, all);
            for (std::size_t t = 0; t < c.targets.size(); ++t) {
                auto* a = new aiAnimMesh();
                a->mName.Set(c.targets[t].name);
                a->mWeight = c.targets[t].weight;
                a->mNumVertices = m.mNumVertices;
                a->mVertices = new aiVector3D[m.mNumVertices];
                std::copy(p.positions[t].begin(), p.positions[t].end(), a->mVertices);
                if (!p.normals[t].empty()) {
                    a->mNormals = new aiVector3D[m.mNumVertices];
                    std::copy(p.normals[t].begin(), p.normals[t].end(), a->mNormals);
                }
                all[had + t] = a;
            }
            delete[] m.mAnimMeshes;
            m.mAnimMeshes = all;
            m.mNumAnimMeshes = had + static_cast<unsigned>(c.targets.size());
        }
    }
    return true;
}

}  // namespace mmm::collada_morph
