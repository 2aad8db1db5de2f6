// Opening the mmm_oiio module and checking it is this version's (core/module.hpp finds it).
#include "oiio_module.hpp"

#include <mutex>

#include "mmm/core/module.hpp"

namespace mmm::imageio::detail {

namespace {

constexpr const char* k_module_file = "mmm_oiio.so";

struct Loaded {
    OiioModule module;
    bool ok = false;
    std::string why;
};

Loaded load() {
    Loaded loaded;
    const core::Module found = core::open_module(k_module_file, loaded.why);
    if (found.handle == nullptr) return loaded;
    const auto version = reinterpret_cast<decltype(&mmm_oiio_abi_version)>(found.symbol("mmm_oiio_abi_version"));
    loaded.module.read = reinterpret_cast<decltype(&mmm_oiio_read)>(found.symbol("mmm_oiio_read"));
    loaded.module.read_memory = reinterpret_cast<decltype(&mmm_oiio_read_memory)>(found.symbol("mmm_oiio_read_memory"));
    loaded.module.write = reinterpret_cast<decltype(&mmm_oiio_write)>(found.symbol("mmm_oiio_write"));
    if (version == nullptr || version() != MMM_OIIO_ABI_VERSION || loaded.module.read == nullptr ||
        loaded.module.read_memory == nullptr || loaded.module.write == nullptr) {
        loaded.why = found.file.string() + " is not a module of this version of mmm";
        return loaded;
    }
    loaded.ok = true;
    return loaded;
}

}  // namespace

const OiioModule* oiio_module(std::string& why) {
    static std::once_flag once;
    static Loaded loaded;
    std::call_once(once, [] { loaded = load(); });
    why = loaded.why;
    return loaded.ok ? &loaded.module : nullptr;
}

}  // namespace mmm::imageio::detail
