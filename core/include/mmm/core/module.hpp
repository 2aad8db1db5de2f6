#pragma once
// mmm's loadable modules: the parts that link a large library only some runs need (mmm_oiio.so:
// OpenImageIO; mmm_review.so: the HTTP server of `mmm golden review`), opened with dlopen the
// first time they are needed, so a process that never needs them never maps those libraries.
//
// Where a module is looked for, in order: the folder named by the environment variable
// MMM_MODULE_DIR (only there, when it is set and not empty); the folder of the running executable
// (the build tree puts modules beside the programs); the install's module folder relative to the
// executable (bin/../lib/mmm, as configured); that folder as an absolute path under the prefix.
#include <filesystem>
#include <string>
#include <vector>

namespace mmm::core {

/// The folders a module is looked for in, in the order above.
std::vector<std::filesystem::path> module_folders();

/// An opened module; `handle` is null when it could not be found or opened.
struct Module {
    void* handle = nullptr;
    std::filesystem::path file;  ///< where it was found
    /// The address of the exported symbol `name`, or null.
    [[nodiscard]] void* symbol(const char* name) const;
};

/// Finds `file_name` (e.g. "mmm_oiio.so") in module_folders() and opens it. It is never closed (a
/// module lives as long as the process). On failure the handle is null and `why` is a sentence
/// naming the folders searched or the loader's error.
Module open_module(const char* file_name, std::string& why);

}  // namespace mmm::core
