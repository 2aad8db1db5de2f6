// The assimp reader of a loaders build without it (no libassimp found, or
// MMM_LOADERS_ASSIMP_MODULE=OFF): the formats it reads are a clear error.
#include "assimp/assimp_process.hpp"

namespace mmm::loaders::detail {

bool run_assimp_reader(const std::string&, const mmm_assimp_limits&, const AssimpCaps&, assimp_wire::Reply&,
                       ReaderFailure& failure) {
    failure = {core::DiagCode::format_unavailable,
               "this build of mmm has no assimp reader (built without libassimp, or with MMM_LOADERS_ASSIMP_MODULE=OFF)"};
    return false;
}

}  // namespace mmm::loaders::detail
