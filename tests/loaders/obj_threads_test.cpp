// Multi-threaded OBJ parsing gives the one-thread result bit for bit, diagnostics included:
// every OBJ of the loader tests and the fuzz corpus, and generated texts, with 1, 2, 3 and 7
// threads. The chunked path is forced on small texts (min size 0) so it really runs here.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mmm/loaders/obj.hpp"
#include "obj_chunk.hpp"

namespace mmm::loaders {
namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

std::string describe(const std::vector<Diagnostic>& diagnostics) {
    std::string out;
    for (const Diagnostic& d : diagnostics)
        out += d.where.file + ":" + std::to_string(d.where.line) + ":" + std::to_string(d.where.column) + " " +
               std::string(code_name(d.code)) + " " + std::to_string(int(d.severity)) + " " + d.message + "\n";
    return out;
}

void expect_identical(const ObjResult& a, const ObjResult& b, const std::string& what) {
    const Mesh& x = a.mesh;
    const Mesh& y = b.mesh;
    EXPECT_TRUE(same_bytes(x.positions, y.positions)) << what;
    EXPECT_TRUE(same_bytes(x.normals, y.normals)) << what;
    EXPECT_TRUE(same_bytes(x.texcoords, y.texcoords)) << what;
    EXPECT_TRUE(same_bytes(x.colors, y.colors)) << what;
    EXPECT_TRUE(same_bytes(x.indices, y.indices)) << what;
    EXPECT_TRUE(same_bytes(x.triangle_material, y.triangle_material)) << what;
    EXPECT_EQ(x.normals_generated, y.normals_generated) << what;
    EXPECT_EQ(x.position_count, y.position_count) << what;
    EXPECT_EQ(x.texcoord_count, y.texcoord_count) << what;
    EXPECT_EQ(x.normal_count, y.normal_count) << what;
    ASSERT_EQ(x.groups.size(), y.groups.size()) << what;
    for (std::size_t i = 0; i < x.groups.size(); ++i) {
        EXPECT_EQ(x.groups[i].name, y.groups[i].name) << what;
        EXPECT_EQ(x.groups[i].first_triangle, y.groups[i].first_triangle) << what;
        EXPECT_EQ(x.groups[i].triangle_count, y.groups[i].triangle_count) << what;
    }
    ASSERT_EQ(x.materials.size(), y.materials.size()) << what;
    for (std::size_t i = 0; i < x.materials.size(); ++i) EXPECT_EQ(x.materials[i].name, y.materials[i].name) << what;
    EXPECT_EQ(describe(a.diagnostics), describe(b.diagnostics)) << what;
}

struct Outcome {
    int chunked = 0;  ///< how many of the multi-thread parses took the chunked path
};

/// Parses `text` with 1 thread (the reference) and with 2, 3 and 7, generating normals or not.
Outcome check_all_thread_counts(const std::string& text, const std::string& name, const std::filesystem::path& dir) {
    Outcome outcome;
    for (const bool generate : {true, false}) {
        ObjOptions options;
        options.generate_normals = generate;
        const ObjResult reference = parse_obj(text, name, dir, options);
        for (const int threads : {1, 2, 3, 7}) {
            options.threads = threads;
            detail::ParseStats stats;
            const ObjResult result = detail::parse_obj_chunked(text, name, dir, options, 0, &stats);
            outcome.chunked += stats.chunked ? 1 : 0;
            EXPECT_EQ(stats.chunked && threads == 1, false) << name;
            expect_identical(reference, result, name + " threads=" + std::to_string(threads));
        }
    }
    return outcome;
}

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

TEST(ObjThreads, EveryTestFileGivesTheOneThreadResult) {
    std::size_t files = 0;
    int chunked = 0;
    for (const std::filesystem::path& root : {std::filesystem::path(MMM_LOADERS_TEST_DATA), std::filesystem::path(MMM_FUZZ_CORPUS)}) {
        for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
            if (!entry.is_regular_file() || entry.path().extension() != ".obj") continue;
            chunked += check_all_thread_counts(read_text(entry.path()), entry.path().filename().string(),
                                               entry.path().parent_path())
                           .chunked;
            ++files;
        }
    }
    EXPECT_GT(files, 60u);
    // Plain files (the SMPL bodies, Spot, the cubes) go through the chunked path; files with
    // anything unusual fall back to one thread. Both kinds are in the corpus.
    EXPECT_GT(chunked, 100);
    EXPECT_LT(chunked, static_cast<int>(files) * 6);
}

/// A grid with v/vt/vn and groups, materials, smoothing groups, quads, negative indices and
/// comments: everything the chunked path handles, at random places.
std::string make_plain_text(std::uint64_t seed, const char* newline) {
    std::mt19937_64 random(seed);
    std::string text = "# generated\n";
    char line[200];
    int v = 0;
    for (int block = 0; block < 60; ++block) {
        const char* statements[] = {"g part", "o object", "s off", "s 1", "s 2", "usemtl red", "usemtl", "g"};
        std::snprintf(line, sizeof line, "%s%s", statements[random() % 8], newline);
        text += line;
        for (int i = 0; i < 30; ++i, ++v) {
            std::snprintf(line, sizeof line, "v %.6f %g %e%svt %.4f %.7f%svn 0 %.3f 1%s", double(random() % 2000) / 1000 - 1,
                          double(random() % 100) / 7, double(random() % 5000) * 1e-7, newline,
                          double(random() % 1000) / 1000, double(random() % 1000) / 999, newline,
                          double(random() % 100) / 100, newline);
            text += line;
        }
        for (int i = 0; i < 40; ++i) {
            const int a = 1 + int(random() % unsigned(v)), b = 1 + int(random() % unsigned(v)), c = 1 + int(random() % unsigned(v));
            switch (random() % 5) {
                case 0: std::snprintf(line, sizeof line, "f %d %d %d%s", a, b, c, newline); break;
                case 1: std::snprintf(line, sizeof line, "f %d/%d %d/%d %d/%d%s", a, b, b, c, c, a, newline); break;
                case 2: std::snprintf(line, sizeof line, "f %d//%d %d//%d %d//%d # note%s", a, a, b, b, c, c, newline); break;
                case 3: std::snprintf(line, sizeof line, "  f -1/-1/-1 %d/%d/%d -%d/-%d/-%d%s", a, a, a, v, v, v, newline); break;
                default:
                    std::snprintf(line, sizeof line, "f %d/%d/%d %d/%d/%d %d/%d/%d %d/%d/%d%s", a, a, a, b, b, b, c, c, c,
                                  1 + (a + b) % v, 1, 1, newline);
            }
            text += line;
        }
        if (random() % 4 == 0) text += newline;  // blank lines
    }
    return text;
}

TEST(ObjThreads, GeneratedPlainTextsTakeTheChunkedPathAndAgree) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        for (const char* newline : {"\n", "\r\n"}) {
            const std::string text = make_plain_text(seed, newline);
            const Outcome outcome = check_all_thread_counts(text, "plain.obj", {});
            EXPECT_EQ(outcome.chunked, 6) << "seed " << seed;  // 2, 3, 7 threads x normals on/off
        }
    }
}

TEST(ObjThreads, UnusualTextsFallBackToOneThreadAndAgree) {
    const std::string plain = make_plain_text(9, "\n");
    const std::size_t middle = plain.find('\n', plain.size() / 2) + 1;
    const std::string insertions[] = {
        "f 1/1/1 2/2/2 99999/1/1\n",       // index out of range
        "f 0 1 2\n",                        // index zero
        "v 1 2 \\\n 3\n",                   // line continuation
        "v 1 2 3 0.5 0.5 0.5\n",            // a vertex colour
        "v 1 2 3 2\n",                      // w
        "l 1 2\n",                          // unsupported statement
        "vt\n",                             // too few values
        "v 1 nan 2\n",                      // not finite
        "s banana\n",                       // an error in a replayed statement
        "f 1 2\n",                          // too few corners
        "f +1 2 3\n",                       // a sign the fast scan leaves alone
        "v 1e-60 1e39 0\n",                 // underflow and overflow
        "mtllib none.mtl\n",                // a missing library (a warning, still chunked)
    };
    for (const std::string& insertion : insertions) {
        const std::string text = plain.substr(0, middle) + insertion + plain.substr(middle);
        check_all_thread_counts(text, "unusual.obj", ".");
        check_all_thread_counts("\xEF\xBB\xBF" + text, "bom.obj", ".");
        check_all_thread_counts(text + insertion, "end.obj", ".");
    }
    // A last line without its newline, a UTF-8 error, and text that is not OBJ at all.
    check_all_thread_counts(plain + "f 1 2 3", "no_newline.obj", {});
    check_all_thread_counts(plain + "g caf\xC3\n", "bad_utf8.obj", {});
    check_all_thread_counts("hello\nworld\n", "words.obj", {});
    check_all_thread_counts("", "empty.obj", {});
}

TEST(ObjThreads, PublicOptionOnALargeFileGivesTheSameMesh) {
    std::string text;
    while (text.size() < (std::size_t{3} << 20)) text += make_plain_text(text.size(), "\n");  // several concatenated
    ObjOptions one, all;
    all.threads = 0;
    const ObjResult a = parse_obj(text, "big.obj", {}, one);
    const ObjResult b = parse_obj(text, "big.obj", {}, all);
    ASSERT_TRUE(a.ok());
    EXPECT_GT(a.mesh.triangle_count(), 40000u);
    expect_identical(a, b, "big.obj");
}

}  // namespace
}  // namespace mmm::loaders
