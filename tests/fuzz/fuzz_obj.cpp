// libFuzzer target for the OBJ parser (MMM_FUZZ=ON, clang): see fuzz_check.hpp for the checks.
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mmm::loaders::fuzz::check_obj(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
