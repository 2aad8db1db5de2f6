// libFuzzer target for the MD3 reader (MMM_FUZZ=ON, clang): see fuzz_md3_check.hpp.
#include "fuzz_md3_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mmm::loaders::fuzz::check_md3(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
