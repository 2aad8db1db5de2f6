#pragma once
// Internal: the mmm_assimp module (loaders/assimp_module), opened with dlopen the first time a
// mesh format of the module is read. Looked for where the imageio module is (imageio/README.md):
// in $MMM_MODULE_DIR only, when set and not empty; else beside the running executable, in the
// install's module folder relative to it, and in that folder under the configured prefix.
#include <string>

#include "mmm_assimp.h"

namespace mmm::loaders::detail {

struct AssimpModule {
    decltype(&mmm_assimp_read) read = nullptr;
    decltype(&mmm_assimp_release) release = nullptr;
};

/// The module, loaded once per process; null when it cannot be found or loaded, with `why` set
/// to a sentence naming the folders that were searched.
const AssimpModule* assimp_module(std::string& why);

}  // namespace mmm::loaders::detail
