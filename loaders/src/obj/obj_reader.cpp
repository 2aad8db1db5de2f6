// Wavefront OBJ reader: one pass over the text, building unified vertices as faces arrive.
// Plain `v` / `vt` / `vn` / `f` lines are read in place, straight from the text; every other
// line goes through the general LineCursor / FieldCursor path (see parse_lines). A large text on
// several threads: chunks whose plain lines workers read, applied here in file order with the
// same state and the same general path for the rest (run_chunked, obj_chunks.hpp).
//
// Reference: "Object Files (.obj)", Wavefront Advanced Visualizer manual, Appendix B1 (the
// de-facto OBJ spec). Where real exporters disagree with it, the choice is stated here.
//
// Unified vertices: each distinct (v, vt, vn) index triple of the face list becomes one vertex,
// numbered in order of first appearance. The lookup is a chained table keyed by the position
// index (a perfect hash: every `v` owns one chain head), so a corner costs one array load plus a
// walk over the few vertices that share its position (typically 1-4 at UV or normal seams).
//
// Generated normals (only for corners without vn): a corner that has no normal is also keyed by
// its smoothing group, so the same position in two groups, or in an `s off` face, gives two
// vertices. Files with no `s` statement at all are treated as one smooth group (the SMPL bodies
// and most scans have no `s` and are meant to look smooth); `s off` / `s 0` make faces faceted.
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <system_error>
#include <unordered_map>

#include "io/line_cursor.hpp"
#include "io/mesh_build.hpp"
#include "io/text_check.hpp"
#include "mmm/core/byte_order.hpp"
#include "mmm/core/input_file.hpp"
#include "mmm/loaders/asset_path.hpp"
#include "mmm/loaders/obj.hpp"
#include "obj/obj_chunks.hpp"
#include "obj/obj_parse.hpp"
#include "obj/obj_plain.hpp"
#include "obj/polygon.hpp"

namespace mmm::loaders {

namespace {

using detail::DiagSink;
using detail::FieldCursor;
using detail::Location;
using detail::OnceWarning;
using detail::UnifiedKey;
using detail::CornerRef;
using detail::ListCounts;
using detail::k_absent;
using detail::plain_floats;

/// How far the parse moves between two hand-backs of the text's pages behind it: few enough
/// system calls (a hundred for a 100 MB file), little enough memory.
constexpr std::ptrdiff_t k_release_step = std::ptrdiff_t{1} << 20;

/// Smoothing keys: 0 is the implicit group of a file without `s`, N is `s N` (N < 2^31, larger
/// numbers are rejected), and faceted faces (`s off`) get a key of their own with the top bit
/// set, unique per face (up to 2^31 faces, far beyond the 4 GiB file limit).
constexpr std::uint32_t k_faceted_bit = std::uint32_t{1} << 31;

class ObjParser {
public:
    /// `pages`, when given, holds `text` and is told which of it has been read (may be null).
    ObjParser(std::string_view text, const std::string& file_name, const std::filesystem::path& base_dir,
              const ObjOptions& options, core::InputFile* pages, const detail::ParseTuning& tuning, ObjResult& result)
        : text_(text), base_dir_(base_dir), asset_root_(options.asset_root.empty() ? base_dir : options.asset_root),
          options_(options), pages_(pages), chunk_bytes_(tuning.chunk_bytes),
          chunks_on_one_thread_(tuning.chunks_on_one_thread), result_(result), sink_(result.diagnostics, file_name),
          cursor_(text), sources_(options.record_sources ? &result.sources : nullptr) {}

    void run() {
        if (!detail::check_text_start(text_, sink_)) return finish_failed();
        const int threads = detail::thread_count(options_.threads);
        // A mapped file goes in chunks even on one thread: the chunks are read from copies
        // (obj_chunks.hpp), which costs less than faulting the mapping in twice.
        const bool in_chunks = threads > 1 || chunks_on_one_thread_ || pages_ != nullptr;
        if (in_chunks && text_.size() > chunk_bytes_) return run_chunked(threads);
        detail::StatementCounts counts;
        if (!detail::check_text_rest(text_, sink_, &counts, pages_)) return finish_failed();
        if (pages_ != nullptr) pages_->reread();
        reserve_memory(counts);
        parse_lines(text_, 1);
        finish_parse();
    }

    /// How many chunks the text was read in on several threads (0: one thread read it line by
    /// line), and of those how many this thread read again alone (the counts guessed for them
    /// were wrong).
    std::size_t chunks() const { return chunk_count_; }
    std::size_t chunks_read_alone() const { return chunks_read_alone_; }

    /// The size of the scratch arena the tables lived in (0: plain vectors held them).
    std::size_t arena_bytes() const { return builder_.arena_bytes(); }

private:

    /// The big arrays are allocated once from the line counts of the text check, instead of
    /// grown by doubling (which copies them and touches twice the memory).
    void reserve_memory(const detail::StatementCounts& counts) {
        builder_.reserve(counts);
        detail::reserve_in_huge_pages(result_.mesh.indices, 3 * counts.f);
        detail::reserve_in_huge_pages(result_.mesh.triangle_material, counts.f);
    }

    /// After the last line: the mesh, or the failure.
    void finish_parse() {
        // The text is not read again: its pages go before the output arrays are filled.
        if (pages_ != nullptr) pages_->release_before(text_.data() + text_.size());
        if (sink_.failed()) return finish_failed();
        finish();
        if (core::has_errors(result_.diagnostics)) finish_failed();  // an error in a material library
    }

    // ---- the parallel parse ------------------------------------------------------------------
    /// The text in chunks, read on `threads` threads (obj_chunks.hpp): the text check and the
    /// statement counts chunk by chunk, then the chunks' plain lines by the workers while this
    /// thread applies each chunk in file order (apply_chunk). The result is the one-thread
    /// parse's, bit for bit, with the same diagnostics in the same order.
    void run_chunked(int threads) {
        std::vector<detail::TextChunk> chunks;
        std::vector<detail::StatementCounts> counts;
        const std::size_t bad = detail::check_text_in_chunks(text_, chunk_bytes_, threads, chunks, counts, pages_);
        chunk_count_ = chunks.size();
        if (bad != std::string_view::npos) {
            detail::report_not_text(text_, bad, sink_);
            return finish_failed();
        }
        if (pages_ != nullptr) pages_->reread();
        // The counts before each chunk, as the line starts tell them: the workers' guess.
        detail::StatementCounts total;
        std::vector<ListCounts> bases;
        bases.reserve(chunks.size());
        for (const detail::StatementCounts& c : counts) {
            bases.push_back(ListCounts{total.v, total.vt, total.vn});
            total.v += c.v, total.vt += c.vt, total.vn += c.vn, total.f += c.f;
        }
        reserve_memory(total);
        next_chunk_line_ = 1;
        released_ = text_.data();
        detail::read_chunks_in_order(text_, chunks, bases, sources_ != nullptr, threads, pages_,
                                     [&](std::size_t i, const detail::ChunkOutput& out) {
                                         apply_chunk(chunks[i], bases[i], out);
                                         return !sink_.must_stop();
                                     });
        finish_parse();
    }

    /// Where apply_plain has got to in a chunk's output.
    struct PlainMark {
        std::size_t positions = 0, texcoords = 0, normals = 0, faces = 0, corners = 0;
    };

    /// Applies one chunk's output, in file order: its plain lines and, between them, its escapes
    /// parsed here by the general path. When the counts before the chunk, or after an escape, are
    /// not those the worker resolved its faces against, the rest of the chunk is parsed here line
    /// by line instead, as the one-thread parse does.
    void apply_chunk(const detail::TextChunk& chunk, const ListCounts& base, const detail::ChunkOutput& out) {
        const int line0 = next_chunk_line_;
        next_chunk_line_ += static_cast<int>(out.line_count);
        // The chunk's bytes where the worker read them (a copy, or the text): a logical line
        // never runs past a chunk's end.
        const char* const begin = out.text.data();
        const char* const end = begin + out.text.size();
        if (list_counts() != base) {
            ++chunks_read_alone_;
            return parse_lines(out.text, line0);
        }
        PlainMark mark;
        for (const detail::ChunkEscape& e : out.escapes) {
            apply_plain(out, PlainMark{e.positions, e.texcoords, e.normals, e.faces, 0}, line0, mark);
            const char* p = begin + e.offset;
            cursor_.restart(std::string_view(p, static_cast<std::size_t>(end - p)), line0 + static_cast<int>(e.line));
            std::string_view logical;
            cursor_.next(logical);
            parse_line(logical);
            if (sink_.must_stop()) return;
            const ListCounts expected{base.v + e.after.v, base.vt + e.after.vt, base.vn + e.after.vn};
            if (list_counts() != expected) {
                ++chunks_read_alone_;
                const char* rest = cursor_.rest_begin();
                return parse_lines(std::string_view(rest, static_cast<std::size_t>(end - rest)), cursor_.next_line_number());
            }
        }
        apply_plain(out, PlainMark{out.positions.size(), out.texcoords.size(), out.normals.size(), out.faces.size(), 0},
                    line0, mark);
        // Nothing before this chunk's end is read again (the workers read later chunks).
        const char* const text_at_end = text_.data() + chunk.end;
        if (pages_ != nullptr && text_at_end - released_ >= k_release_step) {
            pages_->release_before(text_at_end);
            released_ = text_at_end;
        }
    }

    /// The plain lines of `out` from `mark` up to `upto` (its corners field unused), as the
    /// one-thread parse's plain_position, plain_texcoord, plain_normal and plain_face do them. The
    /// order between the lists within one run between escapes does not matter: faces there were
    /// resolved already, and each list keeps its own order.
    /// Entries [from, to) of a chunk's list appended to the mesh's raw list, counted, with their
    /// lines (chunk-relative, so + line0) when sources are kept; `from` becomes `to`.
    template <class Raw, class Values, class Count>
    static void append_plain_run(Raw& raw, Count& count, const Values& values,
                                 const std::vector<std::uint32_t>& value_lines, std::vector<std::uint32_t>* source_lines,
                                 std::size_t& from, std::size_t to, int line0) {
        raw.insert(raw.end(), values.begin() + static_cast<std::ptrdiff_t>(from), values.begin() + static_cast<std::ptrdiff_t>(to));
        count += to - from;
        if (source_lines != nullptr)
            for (std::size_t i = from; i < to; ++i) source_lines->push_back(static_cast<std::uint32_t>(line0) + value_lines[i]);
        from = to;
    }

    void apply_plain(const detail::ChunkOutput& out, const PlainMark& upto, int line0, PlainMark& mark) {
        append_positions(out, mark.positions, upto.positions, line0);
        mark.positions = upto.positions;
        detail::RawMesh& raw = mesh();
        append_plain_run(raw.texcoords_raw, result_.mesh.texcoord_count, out.texcoords, out.texcoord_lines,
                         sources_ != nullptr ? &sources_->texcoord_lines : nullptr, mark.texcoords, upto.texcoords, line0);
        append_plain_run(raw.normals_raw, result_.mesh.normal_count, out.normals, out.normal_lines,
                         sources_ != nullptr ? &sources_->normal_lines : nullptr, mark.normals, upto.normals, line0);
        constexpr std::size_t k_prefetch_ahead = 12;  // corners: about four triangles
        for (std::size_t f = mark.faces; f < upto.faces; ++f) {
            const detail::ChunkFace& face = out.faces[f];
            if (mark.corners + k_prefetch_ahead < out.corners.size()) {
                const CornerRef& ahead = out.corners[mark.corners + k_prefetch_ahead];
                builder_.prefetch(ahead.v, ahead.vt);
            }
            add_face(out.corners.data() + mark.corners, face.corners, Location{line0 + static_cast<int>(face.line), 1});
            mark.corners += face.corners;
        }
        mark.faces = upto.faces;
    }

    /// Plain `v` lines [from, to) of `out`: plain_position's work, in one append when no colour
    /// state has to be followed line by line.
    void append_positions(const detail::ChunkOutput& out, std::size_t from, std::size_t to, int line0) {
        if (from == to) return;
        detail::RawMesh& raw = mesh();
        const auto line_of = [&](std::size_t i) { return static_cast<std::uint32_t>(line0) + out.position_lines[i]; };
        if (raw.colors_raw.empty() && (raw.positions_raw.empty() || !first_v_has_color_)) {
            if (raw.positions_raw.empty()) first_v_has_color_ = false;  // note_color of the first v
            raw.positions_raw.insert(raw.positions_raw.end(), out.positions.begin() + static_cast<std::ptrdiff_t>(from),
                                     out.positions.begin() + static_cast<std::ptrdiff_t>(to));
            result_.mesh.position_count += to - from;
            if (sources_ != nullptr)
                for (std::size_t i = from; i < to; ++i) sources_->position_lines.push_back(line_of(i));
            return;
        }
        for (std::size_t i = from; i < to; ++i) {
            raw.positions_raw.push_back(out.positions[i]);
            ++result_.mesh.position_count;
            note_color(nullptr, Location{static_cast<int>(line_of(i)), 1});
            if (sources_ != nullptr) sources_->position_lines.push_back(line_of(i));
        }
    }

    // ---- the line loop ----------------------------------------------------------------------
    /// Parses `text`, whose first line is physical line `first_line` of the file. Most lines of
    /// real files are plain `v`, `vt`, `vn` and `f` statements, comments and blank lines: those are
    /// read in place, straight from the text, without finding the line end first (plain_line).
    /// Every other line, and any line that turns out not to be plain halfway through, is read
    /// again from its start by the general path (LineCursor + FieldCursor + parse_line), which
    /// handles continuation lines and reports errors with their columns. Both paths give the same
    /// result for a plain line; the plain path only ever *declines*, it never reports.
    void parse_lines(std::string_view text, int first_line) {
        const char* p = text.data();
        const char* const end = p + text.size();
        int line = first_line;
        const char* released = p;
        while (p != end && !sink_.must_stop()) {
            if (pages_ != nullptr && p - released >= k_release_step) {  // between lines: nothing before p is read again
                pages_->release_before(p);
                released = p;
            }
            if (const char* next = plain_line(p, end, line)) {
                p = next;
                ++line;
                continue;
            }
            cursor_.restart(std::string_view(p, static_cast<std::size_t>(end - p)), line);
            std::string_view logical;
            cursor_.next(logical);
            parse_line(logical);
            p = cursor_.rest_begin();
            line = cursor_.next_line_number();
        }
    }

    /// The line at `p` (physical line `line`) when it is plain, and then the start of the next
    /// line; nullptr, with nothing changed, for every other line.
    const char* plain_line(const char* p, const char* end, int line) {
        if (*p == '#') {  // a comment line is never continued
            const void* newline = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
            return newline != nullptr ? static_cast<const char*>(newline) + 1 : end;
        }
        if (*p == '\n') return p + 1;
        if (end - p < 3) return nullptr;
        const Location at{line, 1};
        const char* stop = nullptr;
        if (p[0] == 'v' && detail::is_blank(p[1])) stop = plain_position(p + 2, end, at);
        else if (p[0] == 'f' && detail::is_blank(p[1])) stop = plain_face(p + 2, end, at);
        else if (p[0] == 'v' && p[1] == 't' && detail::is_blank(p[2])) stop = plain_texcoord(p + 3, end, line);
        else if (p[0] == 'v' && p[1] == 'n' && detail::is_blank(p[2])) stop = plain_normal(p + 3, end, line);
        if (stop == nullptr) return nullptr;
        return stop == end ? end : stop + 1;  // stop is at the '\n' or the end
    }

    const char* plain_position(const char* p, const char* end, Location at) {
        float x[3];
        if (plain_floats(p, end, x, 3) != 3) return nullptr;  // w, colors, errors: the general path
        mesh().positions_raw.emplace_back(x[0], x[1], x[2]);
        ++result_.mesh.position_count;
        note_color(nullptr, at);
        if (sources_ != nullptr) sources_->position_lines.push_back(static_cast<std::uint32_t>(at.line));
        return p;
    }

    const char* plain_texcoord(const char* p, const char* end, int line) {
        float x[3] = {0.0f, 0.0f, 0.0f};
        if (plain_floats(p, end, x, 3) < 1) return nullptr;
        mesh().texcoords_raw.emplace_back(x[0], x[1]);
        ++result_.mesh.texcoord_count;
        if (sources_ != nullptr) sources_->texcoord_lines.push_back(static_cast<std::uint32_t>(line));
        return p;
    }

    const char* plain_normal(const char* p, const char* end, int line) {
        float x[3];
        if (plain_floats(p, end, x, 3) != 3) return nullptr;
        mesh().normals_raw.emplace_back(x[0], x[1], x[2]);
        ++result_.mesh.normal_count;
        if (sources_ != nullptr) sources_->normal_lines.push_back(static_cast<std::uint32_t>(line));
        return p;
    }

    const char* plain_face(const char* p, const char* end, Location at) {
        const char* stop = parse_face_fast(p, end);
        // A comment after the corners may end in a backslash that continues the line: the
        // general path decides.
        if (stop == nullptr || (stop != end && *stop == '#')) return nullptr;
        add_face(at);
        return stop;
    }

    // ---- statements -----------------------------------------------------------------------
    void parse_line(std::string_view line) {
        FieldCursor fields(line);
        std::string_view keyword;
        if (!fields.next(keyword)) return;  // blank or comment
        const std::size_t k = keyword.size();
        const char c0 = keyword[0];
        if (k == 1 && c0 == 'v') return parse_position(fields, keyword);
        if (k == 1 && c0 == 'f') return parse_face(fields, keyword);
        if (k == 2 && c0 == 'v' && keyword[1] == 't') return parse_texcoord(fields, keyword);
        if (k == 2 && c0 == 'v' && keyword[1] == 'n') return parse_normal(fields, keyword);
        if (keyword == "fo") return parse_face(fields, keyword);  // old spelling of f
        if (k == 1 && c0 == 'l') return parse_polyline(fields, keyword);
        if (k == 1 && c0 == 'p') return parse_points(fields, keyword);
        if (keyword == "g") return parse_group(fields);
        if (keyword == "o") return parse_object(fields);
        if (keyword == "s") return parse_smoothing(fields, keyword);
        if (keyword == "usemtl") return parse_usemtl(fields);
        if (keyword == "mtllib") return parse_mtllib(fields);
        note_unsupported(keyword);
    }

    void parse_position(FieldCursor& fields, std::string_view keyword) {
        note_line(sources_ != nullptr ? &sources_->position_lines : nullptr, keyword);
        float x[7];
        const int n = read_floats(fields, keyword, x, 7);
        // A bad statement still takes its place in the list, so the indices after it do not
        // shift and report a cascade of out-of-range errors (the parse has failed anyway).
        const bool good = n == 3 || n == 4 || n == 6;
        if (n >= 0 && !good) bad_count(keyword, n, "3 (x y z), 4 (x y z w) or 6 (x y z r g b)");
        if (!good) {
            mesh().positions_raw.emplace_back(0.0f);
            ++result_.mesh.position_count;
            return;
        }
        mesh().positions_raw.emplace_back(x[0], x[1], x[2]);
        ++result_.mesh.position_count;
        if (n == 4 && x[3] != 1.0f) vertex_w_.note(where(keyword.data()));
        note_color(n == 6 ? &x[3] : nullptr, where(keyword.data()));
    }

    void parse_texcoord(FieldCursor& fields, std::string_view keyword) {
        note_line(sources_ != nullptr ? &sources_->texcoord_lines : nullptr, keyword);
        float x[3] = {0, 0, 0};
        const int n = read_floats(fields, keyword, x, 3);
        // vt u [v [w]]: w (3D textures) is dropped silently, as many exporters write w = 0.
        if (n == 0) bad_count(keyword, n, "1 to 3 (u [v [w]])");
        if (n < 1) x[0] = x[1] = 0.0f;  // a placeholder keeps the later indices right
        mesh().texcoords_raw.emplace_back(x[0], x[1]);
        ++result_.mesh.texcoord_count;
    }

    void parse_normal(FieldCursor& fields, std::string_view keyword) {
        note_line(sources_ != nullptr ? &sources_->normal_lines : nullptr, keyword);
        float x[3] = {0, 0, 0};
        const int n = read_floats(fields, keyword, x, 3);
        if (n >= 0 && n != 3) bad_count(keyword, n, "3 (x y z)");
        if (n != 3) x[0] = x[1] = x[2] = 0.0f;  // a placeholder keeps the later indices right
        mesh().normals_raw.emplace_back(x[0], x[1], x[2]);
        ++result_.mesh.normal_count;
    }

    void parse_face(FieldCursor& fields, std::string_view keyword) {
        if (parse_face_fast(fields.position(), fields.line_end()) != nullptr) return add_face(where(keyword.data()));
        polygon_corners_.clear();
        std::string_view field;
        bool ok = true;
        while (fields.next(field)) {
            CornerRef corner;
            const bool parsed = parse_corner_fast(field, corner) || (corner = CornerRef{}, parse_corner(field, corner));
            if (parsed) polygon_corners_.push_back(corner);
            else ok = false;  // keep checking the other corners: report every bad index at once
        }
        if (!ok) return;
        if (polygon_corners_.size() < 3) {
            sink_.error(core::DiagCode::face_too_few_vertices, where(keyword.data()),
                        "a face needs at least 3 vertices, this one has " + std::to_string(polygon_corners_.size()));
            return;
        }
        add_face(where(keyword.data()));
    }

    /// `l v1[/vt1] v2[/vt2] ...`: the segments (v1, v2), (v2, v3), ... (GL_LINES, width 1). A
    /// line vertex has no normal slot (the OBJ specification's form); it is lit with the
    /// normal of the face vertex it shares a (v, vt) with, else GL's current normal (0, 0, 1).
    void parse_polyline(FieldCursor& fields, std::string_view keyword) {
        if (!read_corners(fields, true)) return;
        if (polygon_corners_.size() < 2) {
            sink_.error(core::DiagCode::face_too_few_vertices, where(keyword.data()),
                        "a line needs at least 2 vertices, this one has " + std::to_string(polygon_corners_.size()));
            return;
        }
        Mesh& out = result_.mesh;
        std::uint32_t previous = unify_loose(polygon_corners_[0]);
        for (std::size_t i = 1; i < polygon_corners_.size(); ++i) {
            const std::uint32_t next = unify_loose(polygon_corners_[i]);
            out.line_indices.insert(out.line_indices.end(), {previous, next});
            out.line_material.push_back(current_material_);
            previous = next;
        }
        if (sources_ != nullptr) sources_->segment_lines.resize(out.line_material.size(), static_cast<std::uint32_t>(where(keyword.data()).line));
        add_primitive_run(out, PrimitiveKind::lines, static_cast<std::uint32_t>(polygon_corners_.size() - 1));
    }

    /// `p v1 v2 ...`: one point (GL_POINTS, size 1) per vertex.
    void parse_points(FieldCursor& fields, std::string_view keyword) {
        if (!read_corners(fields, false)) return;
        if (polygon_corners_.empty()) {
            sink_.error(core::DiagCode::face_too_few_vertices, where(keyword.data()), "'p' needs at least 1 vertex");
            return;
        }
        Mesh& out = result_.mesh;
        for (const CornerRef& corner : polygon_corners_) {
            out.point_indices.push_back(unify_loose(corner));
            out.point_material.push_back(current_material_);
        }
        if (sources_ != nullptr) sources_->point_lines.resize(out.point_material.size(), static_cast<std::uint32_t>(where(keyword.data()).line));
        add_primitive_run(out, PrimitiveKind::points, static_cast<std::uint32_t>(polygon_corners_.size()));
    }

    /// The vertices of an `l` (v or v/vt) or `p` (v) statement into polygon_corners_; false
    /// after reporting every bad one.
    bool read_corners(FieldCursor& fields, bool texcoords_allowed) {
        polygon_corners_.clear();
        std::string_view field;
        bool ok = true;
        while (fields.next(field)) {
            CornerRef corner;
            if (!parse_corner(field, corner)) {
                ok = false;
                continue;
            }
            if (corner.vn != k_absent || (!texcoords_allowed && corner.vt != k_absent) ||
                field.find("//") != std::string_view::npos) {
                sink_.error(core::DiagCode::malformed_statement, where(field.data()),
                            (texcoords_allowed ? "line vertex " : "point vertex ") + detail::quote(field) +
                                (texcoords_allowed ? " is not v or v/vt" : " is not v"));
                ok = false;
                continue;
            }
            polygon_corners_.push_back(corner);
        }
        return ok;
    }

    /// The unified vertex of a line or point corner: the key a face corner of the same (v, vt)
    /// in the current smoothing group has, so a wireframe drawn over its faces shares their
    /// vertices (and generated normals).
    std::uint32_t unify_loose(const CornerRef& corner) {
        const std::uint32_t smooth = faceted_ ? 0u : smoothing_group_;
        return builder_.unify(UnifiedKey{corner.v, corner.vt, corner.vn, smooth});
    }

    /// The face of polygon_corners_ (resolved, at least 3), whose keyword is at `at`.
    void add_face(Location at) { add_face(polygon_corners_.data(), polygon_corners_.size(), at); }

    /// The face of the `n` (at least 3) resolved corners at `corners`, whose keyword is at `at`.
    void add_face(const CornerRef* corners, std::size_t n, Location at) {
        ++face_count_;
        face_line_ = static_cast<std::uint32_t>(at.line);
        const std::uint32_t smooth =
            faceted_ ? (k_faceted_bit | static_cast<std::uint32_t>(face_count_ & 0x7fffffffu)) : smoothing_group_;
        const auto unify = [&](const CornerRef& corner) {
            note_face_form(corner, at);
            return builder_.unify(UnifiedKey{corner.v, corner.vt, corner.vn, smooth});
        };
        if (n == 3) {  // most faces: no polygon buffers
            const std::uint32_t a = unify(corners[0]);
            const std::uint32_t b = unify(corners[1]);
            return emit_triangle(a, b, unify(corners[2]));
        }
        polygon_.clear();
        for (std::size_t i = 0; i < n; ++i) polygon_.push_back(unify(corners[i]));
        emit_polygon(corners, at);
    }

    void parse_group(FieldCursor& fields) {
        // g a b c: a face may belong to several groups; we keep them as one name "a b c".
        std::string name;
        std::string_view field;
        while (fields.next(field)) {
            if (!name.empty()) name += ' ';
            name.append(field);
        }
        start_group(name.empty() ? std::string("default") : name);
    }

    void parse_object(FieldCursor& fields) { start_group(std::string(fields.rest())); }

    void parse_smoothing(FieldCursor& fields, std::string_view keyword) {
        std::string_view field;
        if (!fields.next(field)) {
            sink_.error(core::DiagCode::malformed_statement, where(keyword.data()),
                        "'s' needs a smoothing group number or 'off'");
            return;
        }
        std::int64_t group = 0;
        if (field == "off") {
            group = 0;
        } else if (detail::parse_index(field, group) != detail::IndexStatus::ok || group < 0) {
            sink_.error(core::DiagCode::malformed_number, where(field.data()),
                        "smoothing group " + detail::quote(field) + " is not a number or 'off'");
            return;
        }
        faceted_ = group == 0;
        smoothing_group_ = static_cast<std::uint32_t>(group);
        expect_end(fields, "s");
    }

    void parse_usemtl(FieldCursor& fields) {
        const char* at = fields.position();
        // `usemtl` alone names the material "" (Blender writes "newmtl " / "usemtl " for an
        // unnamed material); when no library defines "", it means the default material.
        const std::string_view name = fields.rest();
        const auto [it, inserted] = material_ids_.try_emplace(std::string(name), static_cast<std::int32_t>(used_materials_.size()));
        if (inserted) used_materials_.push_back(UsedMaterial{std::string(name), where(name.empty() ? at : name.data())});
        // The triangles before the first usemtl have the default material (emit_triangle).
        if (used_materials_.size() == 1) result_.mesh.triangle_material.resize(result_.mesh.triangle_count(), -1);
        current_material_ = it->second;
    }

    void parse_mtllib(FieldCursor& fields);
    void load_mtl(const std::filesystem::path& given);

    // ---- pieces -----------------------------------------------------------------------------
    /// Reads up to `capacity` float fields; returns how many, or -1 after reporting an error.
    int read_floats(FieldCursor& fields, std::string_view keyword, float* out, int capacity) {
        std::string_view field;
        detail::NumberStatus status;
        float value;
        int n = 0;
        while (fields.next_float(field, value, status)) {
            if (n == capacity) {
                sink_.error(core::DiagCode::malformed_statement, where(field.data()),
                            "too many values after '" + std::string(keyword) + "'");
                return -1;
            }
            switch (status) {
                case detail::NumberStatus::ok: break;
                case detail::NumberStatus::malformed:
                    sink_.error(core::DiagCode::malformed_number, where(field.data()), detail::quote(field) + " is not a number");
                    return -1;
                case detail::NumberStatus::non_finite:
                    sink_.error(core::DiagCode::non_finite_number, where(field.data()),
                                detail::quote(field) + " is not a finite float (nan, inf or out of range)");
                    return -1;
            }
            out[n++] = value;
        }
        return n;
    }

    void bad_count(std::string_view keyword, int n, const char* expected) {
        sink_.error(core::DiagCode::malformed_statement, where(keyword.data()),
                    "'" + std::string(keyword) + "' has " + std::to_string(n) + " values, expected " + expected);
    }

    void expect_end(FieldCursor& fields, const char* keyword) {
        std::string_view extra;
        if (fields.next(extra))
            sink_.error(core::DiagCode::malformed_statement, where(extra.data()),
                        std::string("unexpected ") + detail::quote(extra) + " after '" + keyword + "'");
    }

    /// The whole face in one pass over its text (detail::read_plain_face) into polygon_corners_,
    /// with a prefetch of each corner's vertex-table entry while the rest is parsed: where the
    /// face ends, or nullptr (parse_face then goes corner by corner and says what is wrong).
    const char* parse_face_fast(const char* p, const char* end) {
        polygon_corners_.clear();
        return detail::read_plain_face(p, end, list_counts(), polygon_corners_,
                                       [&](const CornerRef& c) { builder_.prefetch(c.v, c.vt); });
    }

    ListCounts list_counts() const {
        const Mesh& m = result_.mesh;
        return ListCounts{m.position_count, m.texcoord_count, m.normal_count};
    }

    /// The fast path of parse_corner: a well-formed v, v/t, v//n or v/t/n with valid indices,
    /// read in one pass without diagnostics.
    bool parse_corner_fast(std::string_view field, CornerRef& corner) {
        const char* p = field.data();
        const char* end = p + field.size();
        const Mesh& counts = result_.mesh;
        if (!detail::index_fast(p, end, counts.position_count, corner.v)) return false;
        if (p == end) return true;                     // v
        if (*p++ != '/' || p == end) return false;
        if (*p != '/') {
            if (!detail::index_fast(p, end, counts.texcoord_count, corner.vt)) return false;
            if (p == end) return true;                 // v/t
            if (*p != '/') return false;
        }
        ++p;                                           // v//n or v/t/n
        return detail::index_fast(p, end, counts.normal_count, corner.vn) && p == end;
    }

    /// Splits "v", "v/t", "v//n" or "v/t/n" and resolves each index. A texture or normal slot
    /// may be left empty, meaning the attribute is absent: "v/" and "v//" are "v", "v/t/" is
    /// "v/t" (exporters that always write both slashes print "1//" for a bare position). The
    /// position slot may not be empty and there are at most three slots.
    bool parse_corner(std::string_view field, CornerRef& corner) {
        const std::size_t slash1 = field.find('/');
        const std::string_view v = field.substr(0, slash1);
        std::string_view t, n;
        bool has_n_slot = false;
        if (slash1 != std::string_view::npos) {
            const std::string_view rest = field.substr(slash1 + 1);
            const std::size_t slash2 = rest.find('/');
            t = rest.substr(0, slash2);
            if (slash2 != std::string_view::npos) {
                n = rest.substr(slash2 + 1);
                has_n_slot = true;
            }
        }
        if (has_n_slot && n.find('/') != std::string_view::npos) {
            sink_.error(core::DiagCode::malformed_statement, where(field.data()),
                        "face vertex " + detail::quote(field) + " is not v, v/t, v//n or v/t/n");
            return false;
        }
        const bool has_t = !t.empty(), has_n = !n.empty();
        const Mesh& counts = result_.mesh;
        bool ok = resolve(v, counts.position_count, corner.v, "vertex");
        if (has_t) ok = resolve(t, counts.texcoord_count, corner.vt, "texture coordinate") && ok;
        if (has_n) ok = resolve(n, counts.normal_count, corner.vn, "normal") && ok;
        return ok;
    }

    /// 1-based or negative (relative to the end of the list so far) index → 0-based.
    bool resolve(std::string_view digits, std::size_t count, std::int32_t& out, const char* what) {
        std::int64_t value = 0;
        const Location at = where(digits.data());
        switch (detail::parse_index(digits, value)) {
            case detail::IndexStatus::ok: break;
            case detail::IndexStatus::malformed:
                sink_.error(core::DiagCode::malformed_statement, at,
                            std::string(what) + " index " + detail::quote(digits) + " is not an integer");
                return false;
            case detail::IndexStatus::too_large:
                sink_.error(core::DiagCode::index_too_large, at,
                            std::string(what) + " index " + detail::quote(digits) + " does not fit 32 bits");
                return false;
        }
        if (value == 0) {
            sink_.error(core::DiagCode::index_zero, at, std::string(what) + " index 0: OBJ indices start at 1");
            return false;
        }
        const std::int64_t resolved = value > 0 ? value - 1 : static_cast<std::int64_t>(count) + value;
        if (resolved < 0 || resolved >= static_cast<std::int64_t>(count)) {
            sink_.error(core::DiagCode::index_out_of_range, at,
                        std::string(what) + " index " + std::to_string(value) + " is out of range: " +
                            std::to_string(count) + " defined so far");
            return false;
        }
        out = static_cast<std::int32_t>(resolved);
        return true;
    }

    void emit_polygon(const CornerRef* corners, Location at) {
        if (polygon_.size() > 3) {
            polygon_points_.clear();
            for (std::size_t i = 0; i < polygon_.size(); ++i)
                polygon_points_.push_back(mesh().positions_raw[static_cast<std::size_t>(corners[i].v)]);
            triangulated_.note(at);
            local_triangles_.clear();
            if (!detail::triangulate_polygon(polygon_points_, scratch_, local_triangles_))
                degenerate_.note(at);
            for (std::size_t i = 0; i < local_triangles_.size(); i += 3)
                emit_triangle(polygon_[local_triangles_[i]], polygon_[local_triangles_[i + 1]],
                              polygon_[local_triangles_[i + 2]]);
            return;
        }
        emit_triangle(polygon_[0], polygon_[1], polygon_[2]);
    }

    [[gnu::always_inline]] void emit_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        Mesh& out = result_.mesh;
        if (out.groups.empty()) out.groups.push_back(Group{"default", 0, 0});
        // One append of three (GCC does not inline three push_backs into this large parser).
        const std::uint32_t triangle[3] = {a, b, c};
        out.indices.insert(out.indices.end(), triangle, triangle + 3);
        // A used_materials_ index until the end; none are written before the first usemtl (the
        // -1s of those triangles are filled in once the tables are gone: less memory at the peak).
        if (!used_materials_.empty()) out.triangle_material.push_back(current_material_);
        ++out.groups.back().triangle_count;
        if (sources_ != nullptr) sources_->face_lines.push_back(face_line_);
        if (!out.primitive_order.empty()) add_primitive_run(out, PrimitiveKind::triangles, 1);
    }

    /// Records the line of the statement whose keyword is `keyword` (when sources are kept).
    void note_line(std::vector<std::uint32_t>* lines, std::string_view keyword) const {
        if (lines != nullptr) lines->push_back(static_cast<std::uint32_t>(where(keyword.data()).line));
    }

    void start_group(std::string name) {
        std::vector<Group>& groups = result_.mesh.groups;
        if (!groups.empty() && groups.back().triangle_count == 0) {
            groups.back().name = std::move(name);  // an empty group is renamed, never kept
            return;
        }
        groups.push_back(Group{std::move(name), static_cast<std::uint32_t>(result_.mesh.triangle_count()), 0});
    }

    void note_color(const float* rgb, Location at) {
        detail::RawMesh& raw = mesh();
        const bool has = rgb != nullptr;
        if (raw.positions_raw.size() == 1) first_v_has_color_ = has;
        else if (has != first_v_has_color_) colors_partial_.note(at);
        if (has && raw.colors_raw.empty()) raw.colors_raw.assign(raw.positions_raw.size() - 1, glm::vec3(1.0f));
        if (has) raw.colors_raw.emplace_back(rgb[0], rgb[1], rgb[2]);
        else if (!raw.colors_raw.empty()) raw.colors_raw.emplace_back(1.0f);
    }

    /// Counts the corners that differ from the file's first in having vt or vn.
    void note_face_form(const CornerRef& corner, Location at) {
        const int form = (corner.vt != k_absent ? 1 : 0) | (corner.vn != k_absent ? 2 : 0);
        if (form == first_form_) return;
        if (first_form_ < 0) first_form_ = form;
        else mixed_forms_.note(at);
    }

    void note_unsupported(std::string_view keyword) {
        for (auto& [name, once] : unsupported_) {
            if (name == keyword) return once.note(where(keyword.data()));
        }
        unsupported_.emplace_back(std::string(keyword), OnceWarning{});
        unsupported_.back().second.note(where(keyword.data()));
    }

    void finish();
    void finish_failed() {
        Mesh empty;
        empty.position_count = result_.mesh.position_count;
        empty.texcoord_count = result_.mesh.texcoord_count;
        empty.normal_count = result_.mesh.normal_count;
        result_.mesh = std::move(empty);
        result_.sources = ObjSources{};
    }
    void report_once_warnings();
    void resolve_materials();
    void give_loose_vertices_the_current_normal(Mesh& out);

    int line() const { return cursor_.line_number(); }
    Location where(const char* p) const { return cursor_.locate(p); }
    detail::RawMesh& mesh() { return builder_.raw; }

    struct UsedMaterial {
        std::string name;
        Location at;
    };

    std::string_view text_;
    std::filesystem::path base_dir_;
    std::filesystem::path asset_root_;  ///< where mtllib files and their maps must lie
    const ObjOptions& options_;
    core::InputFile* pages_;
    std::size_t chunk_bytes_;  ///< the parallel parse's chunk size (obj_chunks.hpp)
    bool chunks_on_one_thread_;
    ObjResult& result_;
    DiagSink sink_;
    detail::LineCursor cursor_;
    ObjSources* sources_;  ///< where statements were written, or null when they are not kept
    detail::MeshBuilder builder_;

    std::size_t chunk_count_ = 0, chunks_read_alone_ = 0;
    int next_chunk_line_ = 1;           ///< the first physical line of the next chunk to apply
    const char* released_ = nullptr;    ///< the text's pages before it are handed back

    std::vector<CornerRef> polygon_corners_;
    std::vector<std::uint32_t> polygon_;     // unified indices of the current face
    std::vector<glm::vec3> polygon_points_;  // their positions, for ear clipping
    std::vector<std::uint32_t> local_triangles_;
    detail::EarClipScratch scratch_;

    std::uint64_t face_count_ = 0;
    std::uint32_t face_line_ = 0;  ///< the line of the face being added
    std::uint32_t smoothing_group_ = 0;
    bool faceted_ = false;
    bool first_v_has_color_ = false;
    int first_form_ = -1;  // of the first face corner: 1 = has vt, 2 = has vn; -1 before any

    std::int32_t current_material_ = -1;  // index into used_materials_
    std::vector<UsedMaterial> used_materials_;
    std::unordered_map<std::string, std::int32_t> material_ids_;
    std::vector<std::string> loaded_mtl_files_;

    OnceWarning triangulated_, degenerate_, vertex_w_, colors_partial_, mixed_forms_;
    std::vector<std::pair<std::string, OnceWarning>> unsupported_;
};

void ObjParser::parse_mtllib(FieldCursor& fields) {
    if (base_dir_.empty() || !options_.load_materials) return;
    const std::string_view rest = fields.rest();
    // "mtllib a b c" names several files, but names with spaces exist too: the whole rest of the
    // line wins when it names an existing file.
    std::error_code ec;
    if (rest.find_first_of(" \t") != std::string_view::npos) {
        const AssetPath whole = resolve_asset_path(rest, ReferenceSyntax::path, base_dir_, asset_root_);
        if (whole.ok() && std::filesystem::is_regular_file(whole.path, ec)) return load_mtl(whole.path);
    }
    // Otherwise blank-separated names, where "\ " is an escaped blank (tinyobjloader's issue 46).
    std::size_t i = 0;
    while (i < rest.size()) {
        while (i < rest.size() && detail::is_blank(rest[i])) ++i;
        if (i == rest.size()) break;
        const std::size_t begin = i;
        std::string file;
        for (; i < rest.size() && !detail::is_blank(rest[i]); ++i) {
            if (rest[i] == '\\' && i + 1 < rest.size() && detail::is_blank(rest[i + 1])) {
                file += rest[++i];
            } else {
                file += rest[i] == '\\' ? '/' : rest[i];
            }
        }
        const AssetPath resolved = resolve_asset_path(file, ReferenceSyntax::path, base_dir_, asset_root_);
        if (!resolved.ok()) {
            sink_.error(core::DiagCode::asset_refused, where(rest.data() + begin), "material library " + resolved.refusal);
        } else if (std::filesystem::is_regular_file(resolved.path, ec)) {
            load_mtl(resolved.path);
        } else {
            sink_.warning(core::DiagCode::mtl_missing, where(rest.data() + begin),
                          "material library " + detail::quote(file) + " not found; default material used");
        }
    }
}

void ObjParser::load_mtl(const std::filesystem::path& given) {
    const std::filesystem::path path = given.lexically_normal();  // "./a.mtl" is reported as "a.mtl"
    const std::string key = path.generic_string();
    for (const std::string& done : loaded_mtl_files_) {
        if (done == key) return;  // the same library named twice
    }
    loaded_mtl_files_.push_back(key);
    core::InputFile file;
    std::string why;
    const core::InputStatus status =
        file.open(path, options_.limits.max_mtl_bytes, "ObjOptions::limits.max_mtl_bytes", why);
    if (status == core::InputStatus::too_large) {  // a limit is an error, as for the OBJ itself
        sink_.error(core::DiagCode::too_large, line(), 0, "material library " + path.generic_string() + ": " + why);
        return;
    }
    if (status != core::InputStatus::ok) {
        sink_.warning(core::DiagCode::mtl_missing, line(), 0, "material library " + path.generic_string() + ": " + why);
        return;
    }
    // A library in the working folder has no parent path, but its textures must still be
    // resolved and checked (parse_mtl skips both for an empty folder).
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    MtlResult mtl = parse_mtl(file.text(), path.generic_string(), folder, options_.limits, asset_root_);
    for (core::Diagnostic& d : mtl.diagnostics) result_.diagnostics.push_back(std::move(d));
    for (Material& m : mtl.materials) result_.mesh.materials.push_back(std::move(m));
}

void ObjParser::finish() {
    Mesh& out = result_.mesh;
    const bool generate = options_.generate_normals;
    // The triangles before any usemtl get the default material, beside the positions' gather:
    // the fill of a big mesh's list is as long as one of the vertex arrays.
    builder_.build(out, generate, detail::thread_count(options_.threads),
                   [&out] { out.triangle_material.resize(out.triangle_count(), -1); });
    if (out.normals_generated && out.indices.empty()) {  // lines and points only: nothing to generate from
        out.normals.clear();
        out.normals_generated = false;
    }
    give_loose_vertices_the_current_normal(out);
    if (sources_ != nullptr) {
        sources_->vertices.reserve(builder_.keys().size());
        for (const UnifiedKey& key : builder_.keys()) sources_->vertices.push_back(ObjSources::Corner{key.v, key.vt, key.vn});
    }
    if (out.normals_generated)
        sink_.warning(core::DiagCode::normals_generated, 0, 0,
                      std::string(out.normal_count == 0 ? "the file has no normals" : "some faces have no normals") +
                          "; generated area-weighted per smoothing group");
    while (!out.groups.empty() && out.groups.back().triangle_count == 0) out.groups.pop_back();
    resolve_materials();
    report_once_warnings();
}

void ObjParser::give_loose_vertices_the_current_normal(Mesh& out) {
    // A vertex only lines and points use, written without vn, has no face to take a normal
    // from: GL lights it with the current normal, (0, 0, 1) unless set.
    if (out.normals.empty() || (out.line_indices.empty() && out.point_indices.empty())) return;
    std::vector<std::uint8_t> on_face(out.positions.size(), 0);
    for (const std::uint32_t v : out.indices) on_face[v] = 1;
    const auto& keys = builder_.keys();
    bool face_corner_generated = false;
    for (std::size_t v = 0; v < out.positions.size(); ++v) {
        if (keys[v].vn >= 0) continue;
        if (on_face[v] != 0) face_corner_generated = true;
        else out.normals[v] = glm::vec3(0.0f, 0.0f, 1.0f);
    }
    // Only line and point vertices lacked vn: no face had its normals generated.
    if (!face_corner_generated) out.normals_generated = false;
}

void ObjParser::resolve_materials() {
    Mesh& out = result_.mesh;
    // usemtl may come before the mtllib that defines it, so names are resolved at the end. The
    // first material of a name wins when several libraries define it.
    std::vector<std::int32_t> material_of_name(used_materials_.size(), -1);
    for (std::size_t i = 0; i < used_materials_.size(); ++i) {
        for (std::size_t m = 0; m < out.materials.size(); ++m) {
            if (out.materials[m].name == used_materials_[i].name) {
                material_of_name[i] = static_cast<std::int32_t>(m);
                break;
            }
        }
        const bool quiet = used_materials_[i].name.empty() || !options_.load_materials || base_dir_.empty();
        if (material_of_name[i] < 0 && !quiet)
            sink_.warning(core::DiagCode::material_unknown, used_materials_[i].at,
                          "material " + detail::quote(used_materials_[i].name) +
                              " is not defined by any material library; default material used");
    }
    for (auto* list : {&out.triangle_material, &out.line_material, &out.point_material}) {
        for (std::int32_t& material : *list)  // used_materials_ index -> material
            material = material < 0 ? -1 : material_of_name[static_cast<std::size_t>(material)];
    }
}

void ObjParser::report_once_warnings() {
    const auto times = [](const OnceWarning& w) { return std::to_string(w.count); };
    if (triangulated_.count)
        sink_.warning(core::DiagCode::polygon_triangulated, triangulated_.line, triangulated_.column,
                      times(triangulated_) + " face(s) with more than 3 vertices were triangulated by ear clipping (first here)");
    if (degenerate_.count)
        sink_.warning(core::DiagCode::degenerate_polygon, degenerate_.line, degenerate_.column,
                      times(degenerate_) + " polygon(s) are not simple or not flat enough to ear-clip; fanned instead (first here)");
    if (vertex_w_.count)
        sink_.warning(core::DiagCode::ignored_value, vertex_w_.line, vertex_w_.column,
                      times(vertex_w_) + " vertex weight(s) w != 1 ignored (rational curves are not supported; first here)");
    if (colors_partial_.count)
        sink_.warning(core::DiagCode::vertex_colors_partial, colors_partial_.line, colors_partial_.column,
                      "only some 'v' lines have colors; the others are white (" + times(colors_partial_) +
                          " lines differ from the first, first here)");
    if (mixed_forms_.count)
        sink_.warning(core::DiagCode::mixed_face_forms, mixed_forms_.line, mixed_forms_.column,
                      times(mixed_forms_) + " face corner(s) differ from the first in having vt or vn; missing texcoords are (0,0), missing normals generated (first here)");
    for (const auto& [keyword, once] : unsupported_)
        sink_.warning(core::DiagCode::unsupported_statement, once.line, once.column,
                      "statement " + detail::quote(keyword) + " is not supported and was skipped (" + times(once) +
                          " line(s), first here)");
}

}  // namespace

namespace detail {

ObjResult parse_obj_text(std::string_view text, const std::string& file_name, const std::filesystem::path& base_dir,
                         const ObjOptions& options, core::InputFile* pages, ParseStats* stats, const ParseTuning& tuning) {
    ObjResult result;
    ObjParser parser(text, file_name, base_dir, options, pages, tuning, result);
    parser.run();
    if (stats != nullptr) {
        stats->arena_bytes = parser.arena_bytes();
        stats->chunks = parser.chunks();
        stats->chunks_read_alone = parser.chunks_read_alone();
    }
    return result;
}

}  // namespace detail

ObjResult parse_obj(std::string_view text, const std::string& file_name, const std::filesystem::path& base_dir,
                    const ObjOptions& options) {
    return detail::parse_obj_text(text, file_name, base_dir, options, nullptr);
}

ObjResult read_obj(const std::filesystem::path& path, const ObjOptions& options) {
    core::InputFile file;
    std::string why;
    const core::InputStatus status =
        file.open(path, options.limits.max_file_bytes, "ObjOptions::limits.max_file_bytes", why);
    if (status != core::InputStatus::ok) {
        ObjResult result;
        const core::DiagCode code = status == core::InputStatus::too_large ? core::DiagCode::too_large : core::DiagCode::file_unreadable;
        result.diagnostics.push_back(core::Diagnostic{core::Severity::error, code, core::SourceLoc{path.string(), 0, 0}, "cannot read: " + why});
        return result;
    }
    std::filesystem::path base = path.parent_path();
    if (base.empty()) base = ".";
    ObjResult result = detail::parse_obj_text(file.text(), path.string(), base, options, &file);
    if (file.changed()) {
        result = ObjResult{};
        result.diagnostics.push_back(core::Diagnostic{core::Severity::error, core::DiagCode::file_unreadable, core::SourceLoc{path.string(), 0, 0},
                                                "cannot read: the file changed size while it was read"});
    }
    return result;
}

}  // namespace mmm::loaders
