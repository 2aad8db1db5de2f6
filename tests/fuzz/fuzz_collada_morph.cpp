// libFuzzer target for the first pass of mmm's reading of Collada morph controllers
// (loaders/assimp_module/collada_morph.hpp: Morphs::prepare), the reader process's own code on
// the untrusted XML before assimp sees it, without assimp: thousands of texts a second where the
// whole front door (fuzz_assimp) runs a few hundred. The checks: fuzz_collada_morph_check.hpp.
// The inputs: corpus/collada_morph (the golden's cube_morph.dae and the three.js skin-and-morph
// file, and every input that once broke it).
#include <cstdint>
#include <string_view>

#include "fuzz_collada_morph_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    mmm::collada_morph::fuzz::check_prepare(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
