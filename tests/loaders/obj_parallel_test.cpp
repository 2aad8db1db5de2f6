// The parallel OBJ parse (obj_chunks.hpp) against the one-thread parse: the same mesh arrays bit
// for bit, counts, groups, materials, sources and diagnostics in the same order, for every chunk
// size from one byte up (so every line end of the text is a split point once), on texts with
// negative indices, state that changes between chunks, errors in several chunks, CRLF and `\`
// continuations, bad text, and files smaller than a chunk.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../fuzz/obj_compare.hpp"
#include "obj/obj_chunks.hpp"
#include "obj/obj_parse.hpp"

namespace mmm::loaders::detail {
namespace {

ObjResult parse_serial(std::string_view text, ObjOptions options = {}, const std::filesystem::path& base = {}) {
    options.threads = 1;
    return parse_obj_text(text, "t.obj", base, options, nullptr);
}

ObjResult parse_chunked(std::string_view text, std::size_t chunk_bytes, int threads, ParseStats& stats,
                        ObjOptions options = {}, const std::filesystem::path& base = {}, core::InputFile* file = nullptr) {
    options.threads = threads;
    ParseTuning tuning;
    tuning.chunk_bytes = chunk_bytes;
    tuning.chunks_on_one_thread = threads == 1;
    return parse_obj_text(text, "t.obj", base, options, file, &stats, tuning);
}

/// `text` in a file of its own, mapped as read_obj maps its input.
class MappedText {
public:
    explicit MappedText(std::string_view text) {
        // Named after the test: ctest runs the tests of this file in processes side by side.
        static int count = 0;
        const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::path(::testing::TempDir()) /
                ("obj_parallel_" + std::string(test != nullptr ? test->name() : "none") + "_" + std::to_string(++count) + ".obj");
        std::ofstream(path_, std::ios::binary).write(text.data(), static_cast<std::streamsize>(text.size()));
        std::string why;
        EXPECT_EQ(file_.open(path_, std::uint64_t{1} << 30, "limit", why), core::InputStatus::ok) << why;
    }
    ~MappedText() {
        file_.close();
        std::error_code ec;
        std::filesystem::remove(path_, ec);
    }
    core::InputFile& file() { return file_; }

private:
    std::filesystem::path path_;
    core::InputFile file_;
};

/// Parses `text` alone and in chunks of 1 .. max_chunk bytes on 1 (the chunked path on the calling
/// thread alone), 2 and 3 threads, from memory and from a mapped file (whose windows and chunks
/// are read from copies, InputFile::copy_text): every result must equal the one-thread one.
/// Returns how many of the chunked parses from memory some chunk of which was read again alone
/// (a wrong guess of the counts).
std::size_t expect_same_for_every_split(std::string_view text, std::size_t max_chunk, ObjOptions options = {},
                                        const std::filesystem::path& base = {}) {
    const ObjResult serial = parse_serial(text, options, base);
    MappedText mapped(text);
    std::size_t read_alone = 0;
    for (std::size_t chunk = 1; chunk <= max_chunk; ++chunk) {
        for (int threads : {1, 2, 3}) {
            ParseStats stats;
            const ObjResult parallel = parse_chunked(text, chunk, threads, stats, options, base);
            EXPECT_EQ(compare::difference(serial, parallel), "") << "chunks of " << chunk << " bytes, " << threads << " threads";
            EXPECT_GT(stats.chunks, 1u) << "chunks of " << chunk << " bytes: the text was not cut";
            read_alone += stats.chunks_read_alone > 0;
            ParseStats file_stats;
            const ObjResult from_file = parse_chunked(mapped.file().text(), chunk, threads, file_stats, options, base, &mapped.file());
            EXPECT_EQ(compare::difference(serial, from_file), "") << "from a file, chunks of " << chunk << " bytes, " << threads << " threads";
            EXPECT_EQ(file_stats.chunks, stats.chunks);
            EXPECT_EQ(file_stats.chunks_read_alone, stats.chunks_read_alone);
        }
    }
    return read_alone;
}

std::string codes(const ObjResult& r) {
    std::string out;
    for (const core::Diagnostic& d : r.diagnostics)
        out += std::to_string(d.where.line) + ":" + std::to_string(d.where.column) + " " + std::string(core::code_name(d.code)) + "\n";
    return out;
}

TEST(ObjParallel, SplitPointsOnlyAtLineEndsThatEndALogicalLine) {
    const std::string text = "v 1 2 3\nf 1 \\\n2 3\r\nvn 0 0 1 \\\r\n\nx\n";
    const std::vector<TextChunk> chunks = split_chunks(text, 4);
    ASSERT_GE(chunks.size(), 3u);
    std::size_t at = 0;
    for (const TextChunk& c : chunks) {
        EXPECT_EQ(c.begin, at);
        at = c.end;
        if (c.end == text.size()) continue;
        EXPECT_EQ(text[c.end - 1], '\n');
        std::size_t i = c.end - 1;
        if (i > 0 && text[i - 1] == '\r') --i;
        EXPECT_NE(text[i - 1], '\\') << "a chunk ends inside a continued line, at byte " << c.end;
    }
    EXPECT_EQ(at, text.size());
}

TEST(ObjParallel, NegativeIndicesAcrossChunks) {
    std::string text;
    for (int i = 0; i < 12; ++i) {
        text += "v " + std::to_string(i) + " " + std::to_string(i * 0.5) + " 1.25\nvt 0." + std::to_string(i) + " 0.5\nvn 0 0 1\n";
        if (i >= 2) text += "f -3/-3/-1 -2/-2/-2 -1/-1/-3\nf " + std::to_string(i - 1) + "/-2 -1/-1 " + std::to_string(i + 1) + "/1\n";
    }
    EXPECT_EQ(expect_same_for_every_split(text, 64), 0u);
    EXPECT_TRUE(parse_serial(text).ok());
}

TEST(ObjParallel, GroupsMaterialsSmoothingAndPolygonsAcrossChunks) {
    std::string text = "# a comment\nmtllib none.mtl\no first\n";
    for (int i = 0; i < 10; ++i) {
        text += "v " + std::to_string(i % 3) + " " + std::to_string(i / 3) + " 0\nv 1 " + std::to_string(i) + " 2 0.5 0.5 0.5\n";
        if (i % 3 == 0) text += "usemtl m" + std::to_string(i % 2) + "\ng part " + std::to_string(i) + "\n";
        if (i % 4 == 1) text += "s " + std::to_string(i) + "\n";
        if (i % 4 == 3) text += "s off\n";
        if (i >= 2) text += "f -1 -2 -3 -4\nf 1 2 -1\nl 1 2 -1\np -1 1\n";
    }
    text += "g\nf 1 2 3\n";
    EXPECT_EQ(expect_same_for_every_split(text, 80), 0u);
    const ObjResult r = parse_serial(text);
    ASSERT_TRUE(r.ok()) << codes(r);
    EXPECT_GT(r.mesh.groups.size(), 3u);
}

TEST(ObjParallel, MaterialLibrariesAndTheirDiagnosticsInOrder) {
    const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "obj_parallel_mtl";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "a.mtl") << "newmtl red\nKd 1 0 0\nbogus 1\nnewmtl blue\nKd 0 0 1\n";
    std::ofstream(dir / "b.mtl") << "newmtl red\nKd 0 1 0\nmap_Kd missing.png\n";
    std::string text = "mtllib a.mtl\n";
    for (int i = 0; i < 8; ++i) {
        text += "v " + std::to_string(i) + " 0 0\nv 0 " + std::to_string(i) + " 1\nv 1 1 " + std::to_string(i) + "\n";
        text += i % 2 ? "usemtl red\n" : "usemtl unknown" + std::to_string(i) + "\n";
        text += "f -1 -2 -3\n";
        if (i == 4) text += "mtllib b.mtl gone.mtl\n";
    }
    EXPECT_EQ(expect_same_for_every_split(text, 40, {}, dir), 0u);
    const ObjResult r = parse_serial(text, {}, dir);
    EXPECT_NE(codes(r).find("mtl-missing"), std::string::npos) << codes(r);
    EXPECT_NE(codes(r).find("material-unknown"), std::string::npos) << codes(r);
}

TEST(ObjParallel, ErrorsInSeveralChunksInFileOrder) {
    std::string text;
    for (int i = 0; i < 6; ++i) text += "v " + std::to_string(i) + " 0 0\n";
    text += "f 1 2 9\n";       // out of range, early
    text += "v 1 2 nan\n";     // not finite
    text += "f 1 2 3\nf 0 1 2\n";  // index 0
    for (int i = 0; i < 6; ++i) text += "vt 0." + std::to_string(i) + "\n";
    text += "f 1/7 2/1 3/1\nvn 1 2\ns x\nf -9 1 2\n";
    EXPECT_EQ(expect_same_for_every_split(text, 48), 0u);
    const ObjResult r = parse_serial(text);
    EXPECT_EQ(codes(r), "7:7 index-out-of-range\n8:7 non-finite-number\n10:3 index-zero\n17:5 index-out-of-range\n"
                        "18:1 malformed-statement\n19:3 malformed-number\n20:3 index-out-of-range\n");
}

TEST(ObjParallel, StopsAfterFiftyErrorsWhereTheOneThreadParseStops) {
    std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 140; ++i) text += i % 2 ? "f 1 2 4\nv 1 1 1\n" : "vt\nvn 0 0 1\n";
    EXPECT_EQ(expect_same_for_every_split(text, 64), 0u);
    const ObjResult r = parse_serial(text);
    EXPECT_EQ(r.diagnostics.size(), 50u);
    EXPECT_GT(r.mesh.position_count, 3u);  // the counts up to the stop are kept
}

TEST(ObjParallel, CrlfAndContinuationsAcrossSplitPoints) {
    std::string text;
    for (int i = 0; i < 6; ++i) {
        text += "v " + std::to_string(i) + " \\\r\n 0 \\\n0\r\n";
        text += "vt 0.5 \\\n0.25\r\n";
        text += "# comment \\\r\n";
        text += "vn 0 0 1\r\n";
        if (i >= 2) text += "f 1/1/1 \\\r\n-1/-1/-1 \\\n" + std::to_string(i) + "/1/1\r\nf -1 -2 -3\r\n";
    }
    text += "f 1 2 3 \\";  // a backslash at the very end
    EXPECT_EQ(expect_same_for_every_split(text, 64), 0u);
    const ObjResult r = parse_serial(text);
    ASSERT_TRUE(r.ok()) << codes(r);
    EXPECT_EQ(r.mesh.triangle_count(), 9u);
}

TEST(ObjParallel, WrongCountGuessesAreReadAgainAlone) {
    // Lines the text check's counts misjudge: an indented v, a continued line whose second half
    // starts like a v, a keyword that starts like vt. The workers' guesses are then wrong, and
    // the applying thread parses those chunks itself.
    std::string text = "v 0 0 0\nv 1 0 0\n  v 0 1 0\nf 1 2 \\\nv 3\nvtx 1\nvt 0 0\n";
    for (int i = 0; i < 5; ++i) text += "v " + std::to_string(i) + " 1 1\nvt 1 1\nf -1/-1 -2/-1 -3/-2\n";
    EXPECT_GT(expect_same_for_every_split(text, 48), 0u);
    const ObjResult r = parse_serial(text);
    EXPECT_EQ(r.mesh.position_count, 8u) << codes(r);
}

TEST(ObjParallel, SourcesAreKeptTheSame) {
    std::string text;
    for (int i = 0; i < 8; ++i)
        text += "v " + std::to_string(i) + " 0 1\nvt 0 1\nvn 1 0 0\n\n" + (i >= 2 ? "f -1/-1/-1 -2/-2/-2 -3/-1/-3 1/1/1\n" : "");
    ObjOptions options;
    options.record_sources = true;
    EXPECT_EQ(expect_same_for_every_split(text, 48, options), 0u);
    EXPECT_FALSE(parse_serial(text, options).sources.empty());
}

TEST(ObjParallel, BadTextIsReportedAtItsFirstByteOnly) {
    std::string text;
    for (int i = 0; i < 10; ++i) text += "v " + std::to_string(i) + " 0 0\n";
    text += "f 1 2 99\n";                 // a parse error before the bad bytes: not reported
    text += "g caf\xC3\xA9\n";            // valid UTF-8
    text += "# bad \xC3(\n";              // invalid UTF-8
    text += std::string("v 1 2 3\nx\0y\n", 13);  // a NUL after it
    EXPECT_EQ(expect_same_for_every_split(text, 40), 0u);
    EXPECT_EQ(codes(parse_serial(text)), "13:7 not-text\n");
    // A byte-order mark: columns on line 1 count from after it, in chunks too.
    const std::string bom = "\xEF\xBB\xBFv 1 2 3\nv 0 1 \xFF\n";
    EXPECT_EQ(expect_same_for_every_split(bom, 8), 0u);
    EXPECT_EQ(codes(parse_serial(bom)), "2:7 not-text\n");
}

TEST(ObjParallel, FileSmallerThanAChunkIsParsedOnOneThread) {
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    ParseStats stats;
    const ObjResult r = parse_chunked(text, text.size(), 2, stats);
    EXPECT_EQ(stats.chunks, 0u);
    EXPECT_EQ(compare::difference(parse_serial(text), r), "");
    EXPECT_EQ(r.mesh.triangle_count(), 1u);
}

/// A text of many default-sized chunks, with state lines, negative indices and polygons; with
/// `errors`, two errors in the middle.
std::string many_chunks_text(bool errors) {
    std::string text = "mtllib none.mtl\n";
    for (int i = 0; i < 9000; ++i) {
        text += "v " + std::to_string(i % 97) + ".25 " + std::to_string(i / 97) + " -0.5\nvt 0." + std::to_string(i % 10) + " 1\n";
        if (i % 1000 == 999) text += "g part" + std::to_string(i) + "\nusemtl m" + std::to_string(i % 3) + "\ns " + std::to_string(i % 2) + "\n";
        if (i >= 3) text += "f -1/-1 -2/-2 -3/-3 " + std::to_string(i) + "/1\n";
        if (errors && i == 5000) text += "f 1 2 0\nv 1 2 nan\n";
    }
    return text;
}

TEST(ObjParallel, ReadObjOnAFileOfManyChunksOnAnyThreads) {
    // read_obj's way, with the default chunk size: a file larger than one chunk goes in chunks
    // read from copies on every thread count, one included, with the result of the one-thread
    // line-by-line parse of the same text in memory.
    for (bool errors : {false, true}) {
        const std::string text = many_chunks_text(errors);
        ASSERT_GT(text.size(), std::size_t{3} * ParseTuning{}.chunk_bytes);
        const ObjResult serial = parse_serial(text);
        if (errors) {
            EXPECT_EQ(codes(serial), "15017:7 index-zero\n15018:7 non-finite-number\n");
        } else {
            ASSERT_TRUE(serial.ok()) << codes(serial);
            EXPECT_EQ(serial.mesh.triangle_count(), 2u * 8997u);
            EXPECT_EQ(serial.mesh.groups.size(), 10u);
        }
        MappedText mapped(text);
        for (int threads : {1, 2, 3}) {
            ObjOptions options;
            options.threads = threads;
            ParseStats stats;
            const ObjResult r = parse_obj_text(mapped.file().text(), "t.obj", {}, options, &mapped.file(), &stats);
            EXPECT_GT(stats.chunks, 3u) << threads << " threads";
            EXPECT_EQ(compare::difference(serial, r), "") << threads << " threads";
        }
    }
}

TEST(ObjParallel, EveryTestFileInChunks) {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(MMM_LOADERS_TEST_DATA)) {
        if (entry.path().extension() != ".obj") continue;
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const ObjResult serial = parse_serial(text, {}, entry.path().parent_path());
        for (std::size_t chunk : {std::size_t{97}, text.size() / 3 + 1}) {
            ParseStats stats;
            const ObjResult parallel = parse_chunked(text, chunk, 2, stats, {}, entry.path().parent_path());
            EXPECT_EQ(compare::difference(serial, parallel), "") << entry.path() << ", chunks of " << chunk;
        }
        ++files;
    }
    EXPECT_GT(files, 50u);
}

TEST(ObjParallel, AMappedFileIsCutWhereItsTextIsCut) {
    // split_file_text reads the file 4 KiB at a time: lines longer than that, continuations whose
    // backslash and '\r' lie in the block before their '\n', a text without any line end, and
    // cuts found after the target as well as before it.
    std::string text;
    for (int i = 0; i < 300; ++i) {
        text += "v " + std::to_string(i) + " 0 0\n";
        if (i % 7 == 0) text += "# " + std::string(static_cast<std::size_t>(i) * 61 % 9000, 'x') + "\n";
        if (i % 11 == 0) text += "f 1 2 \\\r\n3\n";
        if (i % 13 == 0) text += "vt 0.5 \\\n0.25\n";
    }
    for (std::size_t at = 4095; at < text.size(); at += 4096) text.insert(at, "\\\r\n");
    for (const std::string& t : {text, std::string(20000, 'x'), std::string("v 1 2 3\n") + std::string(70000, 'y')}) {
        MappedText mapped(t);
        for (std::size_t target : {1u, 5u, 100u, 4093u, 4096u, 4099u, 9000u, 65536u}) {
            const std::vector<TextChunk> in_memory = split_chunks(t, target);
            const std::vector<TextChunk> from_file = split_file_text(mapped.file().text(), target, mapped.file());
            ASSERT_EQ(from_file.size(), in_memory.size()) << "target " << target;
            for (std::size_t i = 0; i < in_memory.size(); ++i) {
                EXPECT_EQ(from_file[i].begin, in_memory[i].begin) << "target " << target << ", chunk " << i;
                EXPECT_EQ(from_file[i].end, in_memory[i].end) << "target " << target << ", chunk " << i;
            }
        }
    }
}

}  // namespace
}  // namespace mmm::loaders::detail
