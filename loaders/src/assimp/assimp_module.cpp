// Finding and opening the mmm_assimp module (assimp_module.hpp says where it is looked for).
#include "assimp/assimp_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

namespace mmm::loaders::detail {

namespace {

namespace fs = std::filesystem;

constexpr const char* k_module_file = "mmm_assimp.so";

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

struct Loaded {
    AssimpModule module;
    bool ok = false;
    std::string why;
};

Loaded load() {
    Loaded loaded;
    std::string searched;
    for (const fs::path& folder : module_folders()) {
        const fs::path file = folder / k_module_file;
        searched += (searched.empty() ? "" : ", ") + folder.string();
        std::error_code ec;
        if (!fs::exists(file, ec)) continue;
        void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (handle == nullptr) {
            const char* error = ::dlerror();
            loaded.why = std::string(k_module_file) + " cannot be loaded: " + (error != nullptr ? error : "unknown error");
            return loaded;
        }
        const auto version =
            reinterpret_cast<decltype(&mmm_assimp_abi_version)>(::dlsym(handle, "mmm_assimp_abi_version"));
        loaded.module.read = reinterpret_cast<decltype(&mmm_assimp_read)>(::dlsym(handle, "mmm_assimp_read"));
        loaded.module.release = reinterpret_cast<decltype(&mmm_assimp_release)>(::dlsym(handle, "mmm_assimp_release"));
        if (version == nullptr || version() != MMM_ASSIMP_ABI_VERSION || loaded.module.read == nullptr ||
            loaded.module.release == nullptr) {
            loaded.why = file.string() + " is not a module of this version of mmm";
            return loaded;
        }
        loaded.ok = true;
        return loaded;
    }
    loaded.why = std::string(k_module_file) + " was not found in " + searched +
                 "; install mmm with it, or set MMM_MODULE_DIR to its folder";
    return loaded;
}

}  // namespace

const AssimpModule* assimp_module(std::string& why) {
    static std::once_flag once;
    static Loaded loaded;
    std::call_once(once, [] { loaded = load(); });
    why = loaded.why;
    return loaded.ok ? &loaded.module : nullptr;
}

}  // namespace mmm::loaders::detail
