#pragma once
// What `mmm --version` prints: the program's version and the version of the pixel contract.
namespace mmm::cli {

#ifndef MMM_VERSION
#define MMM_VERSION "unknown"
#endif
constexpr const char* k_version = MMM_VERSION;  ///< the CMake project version

/// The pixel contract: for the same inputs, the decoded pixels (RGBA8, float colour, depth) and
/// the morphed vertex arrays are the same bits on every supported build (README.md, "The
/// determinism promise"). Golden images made by one mmm are valid for every mmm with the same
/// contract version. It is raised whenever a change alters any such bit (a fixed rasterization
/// rule, lighting or sampling formula, the morph's arithmetic), i.e. whenever goldens must be
/// re-rendered.
constexpr int k_pixel_contract_version = 1;

}  // namespace mmm::cli
