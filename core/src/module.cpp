// Finding and opening mmm's loadable modules (module.hpp says where they are looked for).
#include "mmm/core/module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

namespace mmm::core {

namespace fs = std::filesystem;

std::vector<fs::path> module_folders() {
    const char* override_dir = std::getenv("MMM_MODULE_DIR");
    if (override_dir != nullptr && *override_dir != '\0') return {fs::path(override_dir)};
    std::vector<fs::path> folders;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        folders.push_back(exe.parent_path());
        folders.push_back((exe.parent_path() / MMM_MODULE_DIR_FROM_BINDIR).lexically_normal());
    }
    folders.emplace_back(MMM_MODULE_INSTALL_DIR);
    return folders;
}

void* Module::symbol(const char* name) const { return handle == nullptr ? nullptr : ::dlsym(handle, name); }

Module open_module(const char* file_name, std::string& why) {
    std::string searched;
    for (const fs::path& folder : module_folders()) {
        const fs::path file = folder / file_name;
        searched += (searched.empty() ? "" : ", ") + folder.string();
        std::error_code ec;
        if (!fs::exists(file, ec)) continue;
        void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
            const char* error = ::dlerror();
            why = std::string(file_name) + " cannot be loaded: " + (error != nullptr ? error : "unknown error");
            return {};
        }
        return Module{handle, file};
    }
    why = std::string(file_name) + " was not found in " + searched +
          "; install mmm with it, or set MMM_MODULE_DIR to its folder";
    return {};
}

}  // namespace mmm::core
