// The assimp module of a loaders build without it (no libassimp found, or
// MMM_LOADERS_ASSIMP_MODULE=OFF): the formats of the module are a clear error.
#include "assimp/assimp_module.hpp"

namespace mmm::loaders::detail {

const AssimpModule* assimp_module(std::string& why) {
    why = "this build of mmm has no assimp module (built without libassimp, or with MMM_LOADERS_ASSIMP_MODULE=OFF)";
    return nullptr;
}

}  // namespace mmm::loaders::detail
