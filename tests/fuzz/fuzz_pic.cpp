// libFuzzer target for mmm's Softimage PIC decoder (MMM_FUZZ=ON, clang): see fuzz_pic_check.hpp.
#include "fuzz_pic_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mmm::loaders::fuzz::check_pic(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
