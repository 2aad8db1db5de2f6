#pragma once
// Internal: the mmm_oiio module (loaders/oiio_module), opened with dlopen the first time a format
// other than PNG, EXR and Softimage PIC is read or written; where it is looked for is
// core::module_folders() (mmm/core/module.hpp).
#include <cstdint>
#include <string>

#include "mmm_oiio.h"

namespace mmm::imageio::detail {

struct OiioModule {
    decltype(&mmm_oiio_read) read = nullptr;
    decltype(&mmm_oiio_read_memory) read_memory = nullptr;
    decltype(&mmm_oiio_write) write = nullptr;
};

/// The module, loaded once per process; null when it cannot be found or loaded, with `why` set
/// to a sentence naming the folders that were searched.
const OiioModule* oiio_module(std::string& why);

}  // namespace mmm::imageio::detail
