// libFuzzer target for the PNG codec (MMM_FUZZ=ON, clang): see fuzz_image_check.hpp.
#include "fuzz_image_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mmm::loaders::fuzz::check_png(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
