// libFuzzer target for the assimp module's front door (MMM_FUZZ=ON, clang): see fuzz_assimp_check.hpp.
// assimp itself (in the dlopen'd module) is not instrumented: its crashes and hangs are caught,
// its silent memory errors are not.
#include "fuzz_assimp_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mmm::loaders::fuzz::check_assimp(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
