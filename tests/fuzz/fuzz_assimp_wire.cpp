// libFuzzer target for the reply reader of mmm-assimp-read (assimp_wire.cpp) and the conversion
// of what it accepts (MMM_FUZZ=ON, clang): see fuzz_assimp_wire_check.hpp. Seeds: the replies
// of the reader to tests/data/assimp (make_assimp_wire_seeds.sh).
#include "fuzz_assimp_wire_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mmm::loaders::fuzz::check_assimp_wire(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
