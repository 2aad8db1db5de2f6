#pragma once
// Internal: running mmm-assimp-read (loaders/assimp_module/mmm_assimp_read.cpp), the process that
// reads a file with assimp under an address-space and a CPU-time cap, and reading its reply
// (assimp_wire.hpp). The program is looked for where the imageio module is (imageio/README.md):
// in $MMM_MODULE_DIR only, when set and not empty; else beside the running executable, in the
// install's module folder relative to it, and in that folder under the configured prefix.
#include <filesystem>
#include <string>

#include "assimp_wire.hpp"
#include "mmm/core/diagnostics.hpp"
#include "mmm/loaders/assimp.hpp"
#include "mmm_assimp.h"

namespace mmm::loaders::detail {

/// Why no reply came: the diagnostic's code and message (without the file, which the caller adds).
struct ReaderFailure {
    core::DiagCode code = core::DiagCode::malformed_statement;
    std::string message;
};

/// Reads `file` as mmm_assimp_read would, with `limits`, in a process capped by `caps`: true with
/// `reply` filled and checked, else false with `failure` saying why (the reader missing, the
/// memory or time cap reached, a crash, a malformed reply).
using AssimpReadFunction = bool (*)(const std::string& file, const mmm_assimp_limits& limits, const AssimpCaps& caps,
                                    assimp_wire::Reply& reply, ReaderFailure& failure);

/// The reader process (assimp_process.cpp; in a build without assimp, the refusal of
/// assimp_process_absent.cpp).
bool run_assimp_reader(const std::string& file, const mmm_assimp_limits& limits, const AssimpCaps& caps,
                       assimp_wire::Reply& reply, ReaderFailure& failure);

/// read_assimp with another way to the reply (the fuzz target reads in its own process, through
/// the same wire).
[[nodiscard]] AssimpResult read_assimp_with(const std::filesystem::path& path, const ObjOptions& options,
                                            AssimpReadFunction read);

}  // namespace mmm::loaders::detail
