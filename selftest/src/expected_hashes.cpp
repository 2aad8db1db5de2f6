// The hashes the built-in scenes must have (FNV-1a 64, see selftest.hpp), made by
//     mmm selftest --print-table > selftest/src/expected_hashes.cpp
// on a build whose pictures are known to be right (the release build, confirmed by the
// golden suite and the determinism matrix). Changing any pixel means raising the pixel
// contract version (core/include/mmm/core/version.hpp.in) and regenerating this file.
#include "mmm/selftest/selftest.hpp"

namespace mmm::selftest {
namespace {

constexpr int k_contract_version = 2;

constexpr ExpectedHash k_table[] = {
    {"demo_t000", 0x274bd32b0e83854eull},
    {"demo_t025", 0xf32e948628f6038dull},
    {"demo_t040", 0x149fa79250c5b8f4ull},
    {"demo_t075", 0x6459312e442a3d3full},
    {"demo_t100", 0xc4f2fad0a03b99a6ull},
    {"demo_t125", 0xa07335a1503a1cfcull},
    {"debug_depth", 0xce05c4501d2950c5ull},
    {"debug_normals", 0x1beaedf01904a47bull},
    {"debug_uv", 0x0ac2889c9a7b0636ull},
    {"debug_coverage", 0x6ea4469739e25f53ull},
    {"debug_overdraw", 0x13786f67cf982723ull},
    {"debug_wireframe", 0x88f062b8add5361aull},
    {"debug_triangle_id", 0xc298a238f5d4ab6bull},
    {"keyframes_f04", 0xb0cfe1a5988db9beull},
    {"keyframes_f09", 0xefc5b589eaf5c1fdull},
    {"keyframes_f17", 0x36f291dcdbf6279full},
    {"keyframes_fm5", 0x5d61b1ee81a0fe65ull},
    {"blend_shapes", 0xbdf327cc24e61835ull},
    {"filter_nearest", 0xb22d465bae06fd5aull},
    {"filter_bilinear", 0x78968f8470140bc0ull},
    {"filter_trilinear", 0xbeeaafede6c8dcddull},
    {"wrap_repeat", 0x9698784024a6b143ull},
    {"wrap_clamp_to_edge", 0x288c3a3ee0197b13ull},
    {"wrap_mirrored_repeat", 0xc5f81ed50eaf4135ull},
    {"wrap_mixed_nearest", 0xaa0780410b8c6556ull},
    {"two_textures", 0xfb6c6522e19c2a18ull},
    {"light_directional", 0x8a559ac0a3005618ull},
    {"light_point_attenuation", 0x0fd062017755abfcull},
    {"light_spot", 0xa72a492b752daa3eull},
    {"light_at_viewer", 0x241a39f1859139b8ull},
    {"separate_specular", 0xdcad40fd414d62a1ull},
    {"color_material", 0xf0adfc9a0d7b28feull},
    {"unlit_vertex_colors", 0xc3fcffdc84eb6a6eull},
    {"two_sided", 0xddc60fdb0310bb0full},
    {"one_sided", 0x9f1fc7319298cf22ull},
    {"cull_back_faces", 0x258888d8f9d8dfa7ull},
    {"clip_near_plane", 0x9b1ce97baa72858bull},
    {"fill_rule", 0x6caaebe8eb8bb4eeull},
};

}  // namespace

std::span<const ExpectedHash> expected_hashes() { return k_table; }
int table_contract_version() { return k_contract_version; }

}  // namespace mmm::selftest
