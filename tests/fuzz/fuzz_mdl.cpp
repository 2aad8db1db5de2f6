// libFuzzer target for the Quake I MDL reader (MMM_FUZZ=ON, clang): see fuzz_mdl_check.hpp.
#include "fuzz_mdl_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mmm::loaders::fuzz::check_mdl(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
